//! The fallback: the Python CLI, exactly as `./prism compile ARGS...` runs it.

use std::ffi::OsString;
use std::os::unix::process::CommandExt;
use std::process::Command;

const MAIN: &str = "from toolchain.cli import run; run()";

/// Replace this process with `PRISM_PY -S -P -c MAIN compile ARGS...` (PYTHONPATH led by the install root;
/// -P: the working directory is not on sys.path, so a `toolchain/` there is never the one run).
pub fn exec(args: &[OsString]) -> ! {
    let (python, root) = match crate::install::Install::find() {
        Some(i) => (i.python, Some(i.root)),
        None => (std::env::var_os("PRISM_PY").unwrap_or_else(|| OsString::from("python3")), None),
    };
    let mut cmd = Command::new(&python);
    cmd.arg("-S").arg("-P").arg("-c").arg(MAIN).arg("compile").args(args);
    if let Some(root) = root {
        let mut path = root.into_os_string();
        if let Some(old) = std::env::var_os("PYTHONPATH").filter(|p| !p.is_empty()) {
            path.push(":");
            path.push(old);
        }
        cmd.env("PYTHONPATH", path);
    }
    let err = cmd.exec();
    eprintln!("prism: error: cannot run {}: {err}", python.to_string_lossy());
    std::process::exit(2)
}

/// Replace this process with `ROOT/prism compile ARGS...` told the fast check failed
/// (`PRISM_LAUNCHER_CHECKED=1`: it checks the set-up as ci/ready does and runs ci/bootstrap if needed).
pub fn relaunch(root: &std::path::Path, args: &[OsString]) -> ! {
    let launcher = root.join("prism");
    let err = Command::new(&launcher).arg("compile").args(args).env("PRISM_LAUNCHER_CHECKED", "1").exec();
    eprintln!("prism: error: cannot run {}: {err}", launcher.display());
    std::process::exit(2)
}
