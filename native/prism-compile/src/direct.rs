//! An unchanged compile answered from the result cache's direct entries, with no Python at all.
//!
//! The Python CLI (`toolchain/build/compile_cache.py`, `remember_direct`) writes, for each compile the
//! result cache stores or answers, `CACHE/direct/KK/DKEY.json`: the stats of the installed toolchain's
//! files, `[path, sha256]` of every file the compile read, the content key of the pack holding its
//! outputs, the output directory, the depfile and its text, and exactly what the CLI printed. DKEY is the
//! sha256 of `key_material` (the install root, the command line, working directory, relevant environment
//! and terminals; `compile_cache.direct_key_material`: the parts, the variables and the tags come from the
//! one definition both sides read, `toolchain/native_format.json`, through `crate::format`).
//!
//! This side answers only when every check holds: the toolchain's stats match, every dependency still
//! has its recorded sha256, the pack passes its checksum, and the output directory may be replaced
//! exactly as `toolchain.atomic.check_replaceable` allows (missing, empty, or marked as Prism's); the
//! depfile is acceptable as `build_one.check_outputs` requires. It then writes the tree as
//! `build_one.write_files` does (a temporary sibling holding the marker and the files, created with the
//! umask's modes, swapped into place), the depfile as `atomic.write_file_atomic` does, prints the recorded
//! text and exits 0. On any doubt it returns None having replaced nothing, and the Python CLI runs (and
//! reports whatever is wrong in its own words).

use serde_json::{Map, Value};
use sha2::{Digest, Sha256};
use crate::install::hex;
use std::ffi::{OsStr, OsString};
use std::fs;
use std::io::{Read, Write};
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};

type Miss = String;

/// The exit status when this compile was answered from the cache, else None (nothing replaced).
pub fn answer(inst: &crate::install::Install, args: &[OsString]) -> Option<i32> {
    match try_answer(inst, args) {
        Ok(code) => Some(code),
        Err(why) => {
            crate::explain(&format!("direct: miss ({why})"));
            None
        }
    }
}

fn try_answer(inst: &crate::install::Install, args: &[OsString]) -> Result<i32, Miss> {
    let f = crate::format::get();
    if let Some(why) = crate::install::switched_off(&f.cache_off_env, &f.cache_off_flag, args) {
        return Err(why.into());
    }
    let cache = cache_dir().ok_or("no cache directory (HOME is unset)")?;
    let cwd = std::env::current_dir().map_err(|e| format!("no working directory: {e}"))?;
    let root = inst.root.canonicalize().map_err(|e| format!("{}: {e}", inst.root.display()))?;
    let (root, dir) = (root.as_os_str().as_bytes(), cwd.as_os_str().as_bytes());
    let material = key_material(root, dir, args, &key_env(), (isatty(1), isatty(2)));
    let dkey = hex(&Sha256::digest(&material));
    if crate::explaining() {
        crate::explain(&format!("key {dkey} of material {}", hex(&material)));
    }
    let path = cache.join(&f.direct_dir).join(&dkey[..2]).join(format!("{dkey}.json"));
    let entry = read_entry(&path).map_err(|why| format!("{why}; key {dkey}"))?;
    if !crate::install::stats_match(&entry.stats) {
        return Err(format!("the toolchain's files changed since the entry was written; key {dkey}"));
    }
    for (dep, want) in &entry.deps {
        if sha256_file(Path::new(dep)).as_deref() != Some(want.as_str()) {
            return Err(format!("{dep} changed; key {dkey}"));
        }
    }
    let pack_path = cache.join(&f.pack_dir).join(&entry.pack[..2]).join(format!("{}{}", entry.pack, f.pack_suffix));
    let data = fs::read(&pack_path).map_err(|e| format!("pack {}: {e}; key {dkey}", pack_path.display()))?;
    let files = parse_pack(&data).ok_or_else(|| format!("pack {} is damaged; key {dkey}", pack_path.display()))?;
    let out = pathlib(&entry.out).ok_or_else(|| format!("output path '{}' needs Python's reading", entry.out))?;
    check_replaceable(&out)?;
    if let Some((depfile, _)) = &entry.depfile {
        check_depfile(&cwd, &out, depfile)?;
    }
    write_tree(&out, &files)?;
    if let Some((depfile, text)) = &entry.depfile {
        write_file_atomic(depfile, text.as_bytes()).map_err(|e| format!("depfile {}: {e}", depfile.display()))?;
    }
    crate::explain(&format!("direct: hit; key {dkey}"));
    let printed = std::io::stdout().write_all(entry.stdout.as_bytes()).and_then(|_| std::io::stdout().flush())
        .and_then(|_| std::io::stderr().write_all(entry.stderr.as_bytes()));
    Ok(if printed.is_ok() { 0 } else { 1 })
}

/// `compile_cache.cache_dir()`: `$PRISM_COMPILE_CACHE`, else `back/msl/clang.cache_root()` + `compile`
/// (`$PRISM_CACHE_DIR`, else `${XDG_CACHE_HOME:-$HOME/.cache}/prism`); an empty variable is unset.
fn cache_dir() -> Option<PathBuf> {
    let f = crate::format::get();
    let var = |name: &str| std::env::var_os(name).filter(|v| !v.is_empty()).map(PathBuf::from);
    if let Some(dir) = var(&f.cache_dir_env) {
        return Some(dir);
    }
    let root = match (var(&f.cache_root_env), var("XDG_CACHE_HOME")) {
        (Some(root), _) => root,
        (None, Some(xdg)) => xdg.join("prism"),
        (None, None) => var("HOME")?.join(".cache").join("prism"),
    };
    Some(root.join(&f.cache_subdir))
}

/// Whether an environment variable is part of the key (`compile_cache.direct_env_relevant`).
fn relevant(name: &[u8]) -> bool {
    let f = crate::format::get();
    if name.starts_with(f.key_env_prefix.as_bytes()) {
        return !f.key_env_ignored.iter().any(|n| n.as_bytes() == name);
    }
    f.key_env.iter().any(|n| n.as_bytes() == name)
}

/// The relevant variables that are set, sorted by name (an empty PYTHONPATH counts as unset, and so does
/// an LC_CTYPE Python's locale coercion would have set: `compile_cache._coerced_lc_ctype`).
fn key_env() -> Vec<(Vec<u8>, Vec<u8>)> {
    let f = crate::format::get();
    let var = |name: &str| std::env::var_os(name).unwrap_or_default();
    let legacy = var("LC_ALL").is_empty() && f.legacy_locales.iter().any(|l| var("LANG") == l.as_str());
    let coerced = |k: &[u8], v: &[u8]| k == b"LC_CTYPE" && legacy && f.coerced_lc_ctype.iter().any(|c| c.as_bytes() == v);
    let mut env: Vec<(Vec<u8>, Vec<u8>)> = std::env::vars_os()
        .map(|(k, v)| (k.as_bytes().to_vec(), v.as_bytes().to_vec()))
        .filter(|(k, v)| relevant(k) && !(k == b"PYTHONPATH" && v.is_empty()) && !coerced(k, v))
        .collect();
    env.sort();
    env
}

/// `compile_cache.direct_key_material`: the definition's `key_parts` in its order, each followed by NUL:
/// `FORMAT ROOT CWD ARGC ARG* NAME=VALUE* "tty"OE` (ROOT: the install root's real path).
fn key_material(root: &[u8], cwd: &[u8], args: &[OsString], env: &[(Vec<u8>, Vec<u8>)], ttys: (bool, bool)) -> Vec<u8> {
    let f = crate::format::get();
    let bit = |t: bool| if t { b"1" } else { b"0" };
    let mut out = Vec::new();
    for part in &f.key_parts {
        let items: Vec<Vec<u8>> = match part.as_str() {
            "format" => vec![f.direct.as_bytes().to_vec()],
            "root" => vec![root.to_vec()],
            "cwd" => vec![cwd.to_vec()],
            "argc" => vec![args.len().to_string().into_bytes()],
            "args" => args.iter().map(|a| a.as_bytes().to_vec()).collect(),
            "env" => env.iter().map(|(k, v)| [k.as_slice(), b"=", v.as_slice()].concat()).collect(),
            "ttys" => vec![[f.tty_tag.as_bytes(), bit(ttys.0), bit(ttys.1)].concat()],
            other => panic!("native_format.json: unknown key part {other}"),
        };
        for item in items {
            out.extend_from_slice(&item);
            out.push(0);
        }
    }
    out
}

fn isatty(fd: i32) -> bool {
    // SAFETY: isatty only inspects the descriptor.
    unsafe { libc::isatty(fd) == 1 }
}

fn is_key(s: &str) -> bool {
    s.len() == 64 && s.bytes().all(|b| b.is_ascii_hexdigit() && !b.is_ascii_uppercase())
}

/// A direct entry, as `compile_cache.remember_direct` writes it.
struct Entry {
    stats: Value,
    deps: Vec<(String, String)>,
    pack: String,
    out: String,
    depfile: Option<(PathBuf, String)>,
    stdout: String,
    stderr: String,
}

fn read_entry(path: &Path) -> Result<Entry, Miss> {
    let file = fs::File::open(path).map_err(|_| "no entry".to_string())?;
    let mut data = Vec::new();
    file.take(crate::format::get().max_entry_bytes + 1).read_to_end(&mut data).map_err(|e| format!("entry unreadable: {e}"))?;
    let value: Value = serde_json::from_slice(&data).map_err(|_| "entry is not JSON".to_string())?;
    entry_from(value.as_object().ok_or("entry is not an object")?).ok_or_else(|| "entry has the wrong shape".into())
}

fn entry_from(obj: &Map<String, Value>) -> Option<Entry> {
    let f = crate::format::get();
    if obj.len() != f.entry_fields.len() || !f.entry_fields.iter().all(|k| obj.contains_key(k)) {
        return None;
    }
    if obj.get("format")?.as_str()? != f.direct {
        return None;
    }
    let text = |k: &str| obj.get(k).and_then(Value::as_str).map(str::to_string);
    let mut deps = Vec::new();
    for d in obj.get("deps")?.as_array()? {
        let pair = d.as_array()?;
        let (path, hash) = (pair.first()?.as_str()?, pair.get(1)?.as_str()?);
        if pair.len() != 2 || !path.starts_with('/') || path.contains('\0') || !is_key(hash) {
            return None;
        }
        deps.push((path.to_string(), hash.to_string()));
    }
    let depfile = match obj.get("depfile")? {
        Value::Null => None,
        Value::String(p) if !p.is_empty() && !p.contains('\0') => Some((PathBuf::from(p), text("depfile_text")?)),
        _ => return None,
    };
    let (pack, out) = (text("pack")?, text("out")?);
    if deps.is_empty() || !is_key(&pack) || out.is_empty() || out.contains('\0') {
        return None;
    }
    Some(Entry { stats: obj.get("stats")?.clone(), deps, pack, out, depfile, stdout: text("stdout")?, stderr: text("stderr")? })
}

/// `build/fsutil.sha256_file`: the sha256 of a regular file (None for anything else or one too large).
fn sha256_file(path: &Path) -> Option<String> {
    let max = crate::format::get().max_source_bytes;
    let file = fs::OpenOptions::new().read(true).custom_flags(libc::O_NONBLOCK | libc::O_CLOEXEC).open(path).ok()?;
    let md = file.metadata().ok()?;
    if !md.file_type().is_file() || md.len() > max {
        return None;
    }
    let mut data = Vec::new();
    file.take(max + 1).read_to_end(&mut data).ok()?;
    Some(hex(&Sha256::digest(&data)))
}

/// `build/fsutil.safe_relpath`: relative, no backslash or NUL, no empty, `.` or `..` part.
fn safe_relpath(rel: &str) -> bool {
    !rel.is_empty() && !rel.starts_with('/') && !rel.contains('\\') && !rel.contains('\0')
        && rel.split('/').all(|p| !p.is_empty() && p != "." && p != "..")
}

/// `Cache.get`: [(relative path, bytes)] of a pack, or None when it is damaged in any way.
fn parse_pack(data: &[u8]) -> Option<Vec<(String, &[u8])>> {
    let rest = data.strip_prefix(crate::format::get().pack_magic.as_slice())?;
    let nl = rest.iter().position(|&b| b == b'\n')?;
    let header: Value = serde_json::from_slice(&rest[..nl]).ok()?;
    let body = &rest[nl + 1..];
    let header = header.as_object()?;
    if !header.get("meta").is_none_or(Value::is_object) || header.get("sha256")?.as_str()? != hex(&Sha256::digest(body)) {
        return None;
    }
    let mut files: Vec<(String, &[u8])> = Vec::new();
    let mut pos = 0usize;
    for f in header.get("files")?.as_array()? {
        let pair = f.as_array()?;
        let (rel, size) = (pair.first()?.as_str()?, usize::try_from(pair.get(1)?.as_u64()?).ok()?);
        if pair.len() != 2 || !safe_relpath(rel) || files.iter().any(|(r, _)| r == rel) {
            return None;
        }
        let end = pos.checked_add(size).filter(|&e| e <= body.len())?;
        files.push((rel.to_string(), &body[pos..end]));
        pos = end;
    }
    (pos == body.len()).then_some(files)
}

/// The path as Python's `pathlib.Path` spells it (no empty or `.` parts, no trailing slash), or None
/// when that is not plain (`//`, or nothing left but `.`, `/` or `..` as the last part).
fn pathlib(p: &str) -> Option<PathBuf> {
    if p.starts_with("//") && !p.starts_with("///") {
        return None;
    }
    let parts: Vec<&str> = p.split('/').filter(|s| !s.is_empty() && *s != ".").collect();
    let last = *parts.last()?;
    if last == ".." {
        return None;
    }
    let joined = parts.join("/");
    Some(PathBuf::from(if p.starts_with('/') { format!("/{joined}") } else { joined }))
}

/// `os.path.abspath`: joined to the working directory and normalised lexically (`..` pops a part).
fn abspath(cwd: &Path, p: &Path) -> PathBuf {
    let joined = cwd.join(p);
    let mut out: Vec<&OsStr> = Vec::new();
    for part in joined.iter().skip(1) {
        match part.as_bytes() {
            b"." => {}
            b".." => {
                out.pop();
            }
            _ => out.push(part),
        }
    }
    let mut abs = PathBuf::from("/");
    abs.extend(out);
    abs
}

/// `atomic.check_replaceable`, answering only what the native side can prove: the output is missing,
/// a real directory holding Prism's marker, or an empty directory. Anything else (a file, a symlink,
/// someone's files, a directory only a manifest marks) is Python's to report or to judge.
fn check_replaceable(target: &Path) -> Result<(), Miss> {
    let md = match fs::symlink_metadata(target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(format!("output {}: {e}", target.display())),
        Ok(md) => md,
    };
    if !md.file_type().is_dir() {
        return Err(format!("output {} exists and is not a directory", target.display()));
    }
    if fs::symlink_metadata(target.join(&crate::format::get().marker)).is_ok_and(|m| m.file_type().is_file()) {
        return Ok(());
    }
    let empty = fs::read_dir(target).map_err(|e| format!("output {}: {e}", target.display()))?.next().is_none();
    if empty {
        Ok(())
    } else {
        Err(format!("output {} holds files without Prism's marker", target.display()))
    }
}

/// `build_one.check_outputs`' depfile rules: not a directory nor anything but a (link to a) regular
/// file, and not inside the output directory.
fn check_depfile(cwd: &Path, out: &Path, depfile: &Path) -> Result<(), Miss> {
    let followed = fs::metadata(depfile);
    if followed.as_ref().is_ok_and(|m| m.is_dir())
        || (fs::symlink_metadata(depfile).is_ok() && !followed.as_ref().is_ok_and(|m| m.is_file()))
    {
        return Err(format!("depfile {} is not a regular file", depfile.display()));
    }
    let (out_abs, dep_abs) = (abspath(cwd, out), abspath(cwd, depfile));
    if dep_abs.starts_with(&out_abs) {
        return Err(format!("depfile {} is inside the output directory", depfile.display()));
    }
    Ok(())
}

/// The parent a sibling goes in (`.` for a bare name, as `atomic.mkdtemp_beside`).
fn parent_of(target: &Path) -> PathBuf {
    match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A fresh name beside `target`: `.NAME` + the definition's `tmp_tag` + `PID-N` (created by the caller
/// with create_new / create_dir).
fn sibling(parent: &Path, name: &OsStr, n: u32) -> PathBuf {
    let mut s = OsString::from(".");
    s.push(name);
    s.push(format!("{}{}-{n}", crate::format::get().tmp_tag, std::process::id()));
    parent.join(s)
}

/// `build_one.write_files` + `atomic.atomic_dir`: the marker and the files in a temporary sibling
/// (modes from the umask), checked again, then swapped into place (the old tree removed afterwards).
fn write_tree(target: &Path, files: &[(String, &[u8])]) -> Result<(), Miss> {
    let f = crate::format::get();
    let name = target.file_name().ok_or("output has no name")?;
    let parent = parent_of(target);
    fs::create_dir_all(&parent).map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
    let mut tmp = None;
    for n in 0..100 {
        let candidate = sibling(&parent, name, n);
        match fs::create_dir(&candidate) {
            Ok(()) => {
                tmp = Some(candidate);
                break;
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(format!("cannot create a directory beside {}: {e}", target.display())),
        }
    }
    let tmp = tmp.ok_or("no free temporary name")?;
    let filled = (|| -> std::io::Result<()> {
        fs::write(tmp.join(&f.marker), &f.marker_text)?;
        for (rel, data) in files {
            let path = tmp.join(rel);
            if let Some(dir) = path.parent() {
                fs::create_dir_all(dir)?;
            }
            fs::write(&path, data)?;
        }
        Ok(())
    })();
    if let Err(e) = filled {
        let _ = fs::remove_dir_all(&tmp);
        return Err(format!("cannot write the outputs: {e}"));
    }
    if let Err(why) = check_replaceable(target) {
        let _ = fs::remove_dir_all(&tmp);
        return Err(why);
    }
    let old = if fs::symlink_metadata(target).is_ok() {
        let mut old = OsString::from(".");  // `.NAME` + `old_tag` + `PID`, as atomic_dir names it
        old.push(name);
        old.push(format!("{}{}", f.old_tag, std::process::id()));
        let old = parent.join(old);
        if let Err(e) = fs::rename(target, &old) {
            let _ = fs::remove_dir_all(&tmp);
            return Err(format!("cannot move {} aside: {e}", target.display()));
        }
        Some(old)
    } else {
        None
    };
    if let Err(e) = fs::rename(&tmp, target) {
        if let Some(old) = &old {
            let _ = fs::rename(old, target);
        }
        let _ = fs::remove_dir_all(&tmp);
        return Err(format!("cannot move the outputs into {}: {e}", target.display()));
    }
    if let Some(old) = old {
        let _ = fs::remove_dir_all(old);
    }
    Ok(())
}

/// `atomic.write_file_atomic`: a temporary file beside `path` (mode 0666 under the umask), renamed over it.
fn write_file_atomic(path: &Path, data: &[u8]) -> std::io::Result<()> {
    let name = path.file_name().ok_or_else(|| std::io::Error::other("no file name"))?;
    let parent = parent_of(path);
    fs::create_dir_all(&parent)?;
    for n in 0..100 {
        let tmp = sibling(&parent, name, n);
        let mut file = match fs::OpenOptions::new().write(true).create_new(true).mode(0o666).open(&tmp) {
            Ok(f) => f,
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        };
        let written = file.write_all(data).and_then(|_| fs::rename(&tmp, path));
        if written.is_err() {
            let _ = fs::remove_file(&tmp);
        }
        return written;
    }
    Err(std::io::Error::other("no free temporary name"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_material_layout() {
        let args = [OsString::from("a.glsl"), OsString::from("-q")];
        let env = vec![(b"PATH".to_vec(), b"/bin".to_vec())];
        let format = &crate::format::get().direct;
        let want = [format.as_bytes(), b"\0/r\0/w\x002\0a.glsl\0-q\0PATH=/bin\0tty01\0"].concat();
        assert_eq!(key_material(b"/r", b"/w", &args, &env, (false, true)), want);
    }

    #[test]
    fn paths_read_as_python_reads_them() {
        assert_eq!(pathlib("build/cube/"), Some(PathBuf::from("build/cube")));
        assert_eq!(pathlib("./a//b/."), Some(PathBuf::from("a/b")));
        assert_eq!(pathlib("/x/y"), Some(PathBuf::from("/x/y")));
        assert_eq!(pathlib("."), None);
        assert_eq!(pathlib("a/.."), None);
        assert_eq!(abspath(Path::new("/w/d"), Path::new("../x/./y")), PathBuf::from("/w/x/y"));
        assert!(safe_relpath("a/b.spv") && !safe_relpath("../a") && !safe_relpath("a//b") && !safe_relpath("/a"));
    }
}
