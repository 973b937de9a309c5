//! Where Prism is installed and whether its files are still the ones the Python side recorded.
//!
//! The Python side (`toolchain.identity.identity_stats`) records each file that shapes a compile as
//! `[path, size, mtime_ns, ctime_ns, inode]`; `stats_match` is true only when every file still has exactly
//! those stats (ctime changes on every write and cannot be set back, so an edited or replaced file
//! never matches).

use serde_json::Value;
use std::ffi::OsString;
use std::os::unix::fs::MetadataExt;
use std::path::PathBuf;

/// The checkout (or install root) holding `toolchain/`, and the interpreter that runs it.
pub struct Install {
    /// The directory that holds the `toolchain` package (`$PRISM_ROOT`, else found from this binary).
    pub root: PathBuf,
    /// The interpreter (`$PRISM_PY`, as `./prism` recorded it, else `python3`).
    pub python: OsString,
}

impl Install {
    /// `$PRISM_ROOT`/`$PRISM_PY` as `./prism` sets them; else the first ancestor of this binary that holds
    /// `toolchain/__init__.py`.
    pub fn find() -> Option<Install> {
        let python = std::env::var_os("PRISM_PY").unwrap_or_else(|| OsString::from("python3"));
        if let Some(root) = std::env::var_os("PRISM_ROOT") {
            let root = PathBuf::from(root);
            return root.join("toolchain/__init__.py").is_file().then_some(Install { root, python });
        }
        let exe = std::env::current_exe().ok()?.canonicalize().ok()?;
        let root = exe.ancestors().skip(1).find(|d| d.join("toolchain/__init__.py").is_file())?.to_path_buf();
        Some(Install { root, python })
    }
}

/// One recorded file: `[path, size, mtime_ns, ctime_ns, inode]`.
fn stat_matches(entry: &Value) -> Option<bool> {
    let e = entry.as_array()?;
    if e.len() != crate::format::get().stat_fields {
        return None;
    }
    let path = e[0].as_str()?;
    let want: Vec<i64> = e[1..].iter().map(|v| v.as_i64()).collect::<Option<_>>()?;
    let md = std::fs::metadata(path).ok()?;
    let got = [
        md.size() as i64,
        md.mtime() * 1_000_000_000 + md.mtime_nsec(),
        md.ctime() * 1_000_000_000 + md.ctime_nsec(),
        md.ino() as i64,
    ];
    Some(got[..] == want[..])
}

/// True when `stats` (a JSON list of recorded files) is non-empty and every file is unchanged.
pub fn stats_match(stats: &Value) -> bool {
    match stats.as_array() {
        Some(list) if !list.is_empty() => list.iter().all(|e| stat_matches(e) == Some(true)),
        _ => false,
    }
}

/// Lower-case hex of `bytes` (how the Python side spells its sha256 digests).
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Whether a native path is switched off: by the environment variable `var` (anything but unset, "" or
/// "0", as the Python side reads it) or by `flag` among the arguments.
pub fn switched_off(var: &str, flag: &str, args: &[OsString]) -> Option<String> {
    if std::env::var_os(var).is_some_and(|v| !v.is_empty() && v != "0") {
        return Some(format!("{var} is set"));
    }
    args.iter().any(|a| a == flag).then(|| flag.to_owned())
}
