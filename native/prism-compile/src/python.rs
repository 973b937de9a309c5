//! The fallback: the Python CLI, exactly as `./prism compile ARGS...` runs it.

use std::ffi::OsString;
use std::os::unix::process::CommandExt;
use std::process::Command;

const MAIN: &str = "from toolchain.cli import run; run()";

/// Replace this process with `PRISM_PY -S -c MAIN compile ARGS...` (PYTHONPATH led by the install root).
pub fn exec(args: &[OsString]) -> ! {
    let (python, root) = match crate::install::Install::find() {
        Some(i) => (i.python, Some(i.root)),
        None => (std::env::var_os("PRISM_PY").unwrap_or_else(|| OsString::from("python3")), None),
    };
    let mut cmd = Command::new(&python);
    cmd.arg("-S").arg("-c").arg(MAIN).arg("compile").args(args);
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
