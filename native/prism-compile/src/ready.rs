//! Whether this checkout is still set up as ci/bootstrap left it (ci/ready's facts), checked here so that
//! `./prism compile` pays no shell function and no `stat` process before it starts.
//!
//! ci/bootstrap records in `.prism-ready` the interpreter it set up, its site-packages directory, then
//! the facts ci/ready names: `python $PYTHON`, and one `PATH SIZE MTIME CTIME INODE` line per file
//! (`stat -L -c '%n %s %.9Y %.9Z %i'`; the directories whose files ci/ready globs are among them, so
//! a file added there changes a fact too). `./prism compile` execs this binary at once with
//! `PRISM_READY_CHECK=1`; `holds` re-states every recorded path: all the same, and the compile goes on
//! with the recorded interpreter. Any difference, a line this cannot read (a missing file's message) or
//! no record at all, and `./prism` runs again with `PRISM_LAUNCHER_CHECKED=1`: ci/ready's own check,
//! ci/bootstrap when it fails.

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
use std::os::unix::fs::MetadataExt;
use std::path::Path;

/// The interpreter `.prism-ready` records under `root`, when every recorded fact still holds.
pub fn holds(root: &Path) -> Option<OsString> {
    let text = std::fs::read(root.join(".prism-ready")).ok()?;
    let text = String::from_utf8(text).ok()?;
    let mut lines = text.split('\n');
    let python = lines.next().filter(|l| !l.is_empty())?;
    lines.next()?; // site-packages (a fact below covers it)
    let facts: Vec<&str> = lines.filter(|l| !l.is_empty()).collect();
    let want_python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_owned());
    if facts.first() != Some(&format!("python {want_python}").as_str()) || facts.len() < 2 {
        return None;
    }
    if !facts[1..].iter().all(|f| fact_holds(f)) {
        return None;
    }
    let md = std::fs::metadata(python).ok()?;
    (md.is_file() && md.mode() & 0o111 != 0).then(|| OsString::from_vec(python.as_bytes().to_vec()))
}

/// One `PATH SIZE MTIME CTIME INODE` line, against the file's stats now (symbolic links followed).
fn fact_holds(line: &str) -> bool {
    let mut parts = line.rsplitn(5, ' ');
    let (Some(inode), Some(ctime), Some(mtime), Some(size), Some(path)) =
        (parts.next(), parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return false;
    };
    let Ok(md) = std::fs::metadata(path) else {
        return false;
    };
    size == md.size().to_string()
        && mtime == format!("{}.{:09}", md.mtime(), md.mtime_nsec())
        && ctime == format!("{}.{:09}", md.ctime(), md.ctime_nsec())
        && inode == md.ino().to_string()
}
