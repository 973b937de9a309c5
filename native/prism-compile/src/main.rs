//! `prism-compile ARGS...` is `prism compile ARGS...` with a native front door.
//!
//! A one-shot `prism compile` costs a Python interpreter and Prism's imports (~40 ms) before it can
//! even look at the result cache or the warm compile server. This binary answers the two cases that
//! need neither, and hands everything else to the Python CLI unchanged:
//!
//! 1. `direct`: an unchanged compile, answered from the result cache's direct entries (written by the
//!    Python CLI: the exact argv, working directory and environment of a compile, the installed
//!    toolchain by file stats, the sources by sha256, the pack of outputs);
//! 2. `server`: a compile handed to the warm compile server (`toolchain/daemon.py`) over its Unix
//!    socket, with this process's stdin/stdout/stderr passed along, so the server's fork writes its
//!    summary and diagnostics straight to the caller;
//! 3. `python`: otherwise (or on anything unexpected) it execs the Python CLI with the same arguments.
//!
//! `./prism compile` execs it first thing (`PRISM_READY_CHECK=1`): it checks the checkout's set-up itself
//! (`ready`), and hands back to `./prism` (ci/ready, ci/bootstrap) when that does not hold.
//!
//! The formats this shares with the Python side (the cache's entries and packs, the output tree, the server
//! handshake) come from their one definition, `toolchain/native_format.json` (`format`).
//!
//! Every path gives the same outputs, output text and exit status as the Python CLI would: the native
//! paths only answer when they can prove it (`install` checks the toolchain's files are the ones the
//! Python side recorded).

mod direct;
mod format;
mod install;
mod python;
mod ready;
mod server;

use std::ffi::OsString;

/// `PRISM_COMPILE_EXPLAIN=1`: one line on stderr saying which path answered, or why a native one missed
/// (a debugging aid; the variable is not part of any key).
pub(crate) fn explain(line: &str) {
    if explaining() {
        eprintln!("prism-compile: {line}");
    }
}

pub(crate) fn explaining() -> bool {
    std::env::var_os("PRISM_COMPILE_EXPLAIN").is_some_and(|v| v == "1")
}

fn main() {
    let args: Vec<OsString> = std::env::args_os().skip(1).collect();
    if std::env::var_os("PRISM_READY_CHECK").is_some_and(|v| v == "1") {
        // `./prism compile` came here first: the set-up's facts checked here (ready.rs), not by ci/ready
        std::env::remove_var("PRISM_READY_CHECK");
        let root = std::path::PathBuf::from(std::env::var_os("PRISM_ROOT").unwrap_or_default());
        match ready::holds(&root) {
            Some(python) => std::env::set_var("PRISM_PY", python),
            None => python::relaunch(&root, &args),
        }
    }
    let answered = std::panic::catch_unwind(|| {
        let inst = install::Install::find()?;
        if let Some(code) = direct::answer(&inst, &args) {
            return Some(code);
        }
        server::answer(&inst, &args)
    });
    match answered {
        Ok(Some(code)) => std::process::exit(code),
        _ => python::exec(&args),
    }
}
