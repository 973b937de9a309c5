//! A compile handed to the warm compile server (`toolchain/daemon.py`), without Python.
//!
//! The server writes an address record `native-KEY.json` into its per-user directory
//! (`$XDG_RUNTIME_DIR/prism-UID`, else the temporary directory's): KEY is the first 20 hex digits of
//! sha256("ROOT\nPYTHON") (`daemon.record_path`), the record names the socket, the server's time budget,
//! the environment variables it read at start and the stats of every file it runs. This client uses it
//! only while those stats all match (`install::stats_match`), the directory is this user's own and
//! closed to others, the variables are the same here, and the peer on the socket is this user.
//!
//! It then sends the server its stdin, stdout and stderr (SCM_RIGHTS) and the request
//! `{"argv", "cwd", "umask", "env"}`; the server's fork answers one byte (`ACCEPTED`) when it took
//! them, runs `prism compile ARGV` on them and answers `{"status": "exit", "code": N}`.
//! Anything unexpected before `ACCEPTED` → None: nothing was written, the Python CLI runs instead.
//! After it, the fork may have written already, so there is no second compile: an exit status is this
//! process's; any other answer (a crash or time-out the server reports, or none) is reported by the
//! Python CLI exactly as its own client reports it (`PRISM_COMPILE_SERVER_ANSWER`, compiling nothing).

use serde_json::{json, Map, Value};
use sha2::{Digest, Sha256};
use std::ffi::{OsStr, OsString};
use std::io::{Read, Write};
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::MetadataExt;
use std::os::unix::io::AsRawFd;
use std::os::unix::net::UnixStream;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// How much longer than the server's time budget per request (from its record) the client waits.
const MARGIN_SECONDS: f64 = 10.0;
const MAX_RECORD: u64 = 16 << 20;
const MAX_ANSWER: u64 = 1 << 20;

/// The compile's exit status when a warm server answered it, else None (nothing done).
pub fn answer(inst: &crate::install::Install, args: &[OsString]) -> Option<i32> {
    if !enabled(args) {
        crate::explain("server: off (PRISM_NO_DAEMON or --no-daemon)");
        return None;
    }
    let (mut sock, budget, where_) = match connect(inst) {
        Ok(found) => found,
        Err(why) => {
            crate::explain(&format!("server: none ({why})"));
            return None;
        }
    };
    let Some(request) = request_bytes(args) else {
        crate::explain("server: not asked (an argument, the directory or the environment is not UTF-8)");
        return None;
    };
    let sent = send_with_fds(&sock, &request).and_then(|_| sock.shutdown(std::net::Shutdown::Write));
    let timeout = sock.set_read_timeout(Some(Duration::from_secs_f64(budget + MARGIN_SECONDS)));
    let mut first = [0u8; 1];
    let accepted = crate::format::get().accepted; // `daemon.ACCEPTED`
    let taken = sent.is_ok() && timeout.is_ok() && matches!(sock.read(&mut first), Ok(1) if first[0] == accepted);
    if !taken {
        crate::explain("server: did not take the request"); // nothing was done with our fds
        return None;
    }
    crate::explain(&format!("server ({})", where_.display()));
    // From here on the fork may have written to our stdout/stderr: no fallback compile.
    let line = answer_line(&mut sock).unwrap_or_default(); // timed out or broken: no answer
    if let Some(code) = exit_code(&line) {
        return Some(code);
    }
    std::env::set_var(&crate::format::get().answer_env, OsStr::from_bytes(&line)); // reported, compiling nothing
    crate::python::exec(args)
}

/// The answer: one line of JSON (`daemon._line`), read up to its newline — not to the connection's end,
/// which would wait for the fork to exit and the server to close its side.
fn answer_line(sock: &mut UnixStream) -> std::io::Result<Vec<u8>> {
    let mut data = Vec::new();
    let mut buf = [0u8; 8192];
    while !data.contains(&b'\n') {
        let n = sock.read(&mut buf)?;
        if n == 0 {
            return Ok(data);
        }
        data.extend_from_slice(&buf[..n]);
        if data.len() as u64 > MAX_ANSWER {
            return Err(std::io::Error::new(std::io::ErrorKind::InvalidData, "answer too large"));
        }
    }
    data.truncate(data.iter().position(|b| *b == b'\n').unwrap_or(data.len()));
    Ok(data)
}

/// The server path is off with `PRISM_NO_DAEMON` (anything but unset, "" or "0") or `--no-daemon`.
fn enabled(args: &[OsString]) -> bool {
    let f = crate::format::get();
    crate::install::switched_off(&f.server_off_env, &f.server_off_flag, args).is_none()
}

/// `daemon._runtime_root`: `$XDG_RUNTIME_DIR`, else Python's `tempfile.gettempdir()`.
fn runtime_root() -> Option<PathBuf> {
    if let Some(x) = std::env::var_os("XDG_RUNTIME_DIR").filter(|x| !x.is_empty()) {
        return Some(PathBuf::from(x));
    }
    // tempfile's candidates: $TMPDIR, $TEMP, $TMP, then /tmp, /var/tmp, /usr/tmp (the first usable one)
    let cwd = std::env::current_dir().ok()?;
    let mut candidates: Vec<PathBuf> = ["TMPDIR", "TEMP", "TMP"]
        .iter()
        .filter_map(|k| std::env::var_os(k).filter(|v| !v.is_empty()).map(|v| cwd.join(v)))
        .collect();
    candidates.extend(["/tmp", "/var/tmp", "/usr/tmp"].iter().map(PathBuf::from));
    candidates.into_iter().find(|d| writable_dir(d))
}

fn writable_dir(d: &Path) -> bool {
    let Ok(c) = std::ffi::CString::new(d.as_os_str().as_bytes()) else { return false };
    d.is_dir() && unsafe { libc::access(c.as_ptr(), libc::W_OK | libc::X_OK) } == 0
}

fn uid() -> u32 {
    unsafe { libc::getuid() }
}

/// `daemon._dir_is_safe`: a real directory (not a link) of this user, closed to everyone else.
fn dir_is_safe(d: &Path) -> bool {
    match std::fs::symlink_metadata(d) {
        Ok(md) => md.is_dir() && md.uid() == uid() && md.mode() & 0o077 == 0,
        Err(_) => false,
    }
}

/// `daemon.record_path`: sha256 of the resolved package root and the interpreter exactly as given.
fn record_path(inst: &crate::install::Install) -> Option<PathBuf> {
    let root = inst.root.canonicalize().ok()?;
    let mut h = Sha256::new();
    h.update(root.as_os_str().as_bytes());
    h.update(b"\n");
    h.update(inst.python.as_bytes());
    let key = crate::install::hex(&h.finalize());
    let f = crate::format::get();
    let name = format!("{}{}.json", f.record_prefix, key.get(..f.record_key_digits)?);
    Some(runtime_root()?.join(format!("{}{}", f.user_dir_prefix, uid())).join(name))
}

/// Why a record is not used (the `PRISM_COMPILE_EXPLAIN` line).
fn or_why<T>(found: Option<T>, why: &str) -> Result<T, String> {
    found.ok_or_else(|| why.to_owned())
}

/// The server's socket, its time budget per request and the socket's path — when its record holds.
fn connect(inst: &crate::install::Install) -> Result<(UnixStream, f64, PathBuf), String> {
    let record = or_why(record_path(inst), "no runtime directory or install root")?;
    if !dir_is_safe(record.parent().unwrap_or(Path::new("/"))) {
        return Err("its directory is not this user's own, mode 0700".into());
    }
    let mut text = Vec::new();
    let read = std::fs::File::open(&record).and_then(|f| f.take(MAX_RECORD).read_to_end(&mut text));
    or_why(read.ok(), "no address record")?;
    let doc: Value = or_why(serde_json::from_slice(&text).ok(), "a malformed address record")?;
    let sock_path = PathBuf::from(or_why(doc.get("socket").and_then(Value::as_str), "a malformed address record")?);
    let budget = doc.get("request_seconds").and_then(Value::as_f64).filter(|b| b.is_finite() && *b > 0.0);
    let budget = or_why(budget, "a malformed address record")?;
    for (name, value) in or_why(doc.get("env").and_then(Value::as_object), "a malformed address record")? {
        let here = std::env::var_os(name);
        let same = match value {
            Value::Null => here.is_none(),
            Value::String(s) => here.as_deref() == Some(OsStr::new(s)),
            _ => false,
        };
        if !same {
            return Err(format!("the server started with another {name}"));
        }
    }
    if !doc.get("stats").is_some_and(crate::install::stats_match) {
        return Err("the toolchain's files changed since the server started".into());
    }
    if !dir_is_safe(sock_path.parent().unwrap_or(Path::new("/"))) {
        return Err("the socket's directory is not this user's own, mode 0700".into());
    }
    let sock = UnixStream::connect(&sock_path).map_err(|e| format!("cannot connect: {e}"))?;
    sock.set_write_timeout(Some(Duration::from_secs(2))).map_err(|e| e.to_string())?;
    if peer_uid(&sock) != Some(uid()) {
        return Err("the socket's peer is another user".into());
    }
    Ok((sock, budget, sock_path))
}

fn peer_uid(sock: &UnixStream) -> Option<u32> {
    let mut cred = libc::ucred { pid: 0, uid: u32::MAX, gid: u32::MAX };
    let mut len = std::mem::size_of::<libc::ucred>() as libc::socklen_t;
    let rc = unsafe {
        libc::getsockopt(
            sock.as_raw_fd(),
            libc::SOL_SOCKET,
            libc::SO_PEERCRED,
            &mut cred as *mut libc::ucred as *mut libc::c_void,
            &mut len,
        )
    };
    (rc == 0 && len as usize == std::mem::size_of::<libc::ucred>()).then_some(cred.uid)
}

/// `{"argv", "cwd", "umask", "env"}`; None when an argument, the directory or the environment is not
/// text (the Python CLI then decides what that means).
fn request_bytes(args: &[OsString]) -> Option<Vec<u8>> {
    let text = |s: &OsStr| s.to_str().map(|t| Value::String(t.to_owned()));
    let argv: Vec<Value> = args.iter().map(|a| text(a)).collect::<Option<_>>()?;
    let cwd = text(std::env::current_dir().ok()?.as_os_str())?;
    let mut env = Map::new();
    for (k, v) in std::env::vars_os() {
        env.insert(k.into_string().ok()?, text(&v)?);
    }
    let umask = unsafe {
        let m = libc::umask(0o022);
        libc::umask(m);
        m
    };
    let mut known = json!({"argv": argv, "cwd": cwd, "umask": umask, "env": env});
    let mut request = Map::new();
    for field in &crate::format::get().request_fields {
        // the definition's fields (a field this binary does not know: the Python CLI asks the server)
        request.insert(field.clone(), known.get_mut(field)?.take());
    }
    serde_json::to_vec(&Value::Object(request)).ok()
}

/// Write `data` with this process's fds 0, 1 and 2 attached to its first bytes.
fn send_with_fds(sock: &UnixStream, data: &[u8]) -> std::io::Result<()> {
    let fds: [libc::c_int; 3] = [0, 1, 2];
    let fd_bytes = std::mem::size_of_val(&fds) as u32;
    let space = unsafe { libc::CMSG_SPACE(fd_bytes) } as usize;
    let mut control = vec![0u8; space];
    let mut iov = libc::iovec { iov_base: data.as_ptr() as *mut libc::c_void, iov_len: data.len() };
    let mut msg: libc::msghdr = unsafe { std::mem::zeroed() };
    msg.msg_iov = &mut iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control.as_mut_ptr() as *mut libc::c_void;
    msg.msg_controllen = space as _;
    let sent = unsafe {
        let cmsg = libc::CMSG_FIRSTHDR(&msg);
        (*cmsg).cmsg_level = libc::SOL_SOCKET;
        (*cmsg).cmsg_type = libc::SCM_RIGHTS;
        (*cmsg).cmsg_len = libc::CMSG_LEN(fd_bytes) as _;
        std::ptr::copy_nonoverlapping(fds.as_ptr() as *const u8, libc::CMSG_DATA(cmsg), fd_bytes as usize);
        libc::sendmsg(sock.as_raw_fd(), &msg, libc::MSG_NOSIGNAL)
    };
    if sent < 0 {
        return Err(std::io::Error::last_os_error());
    }
    (&*sock).write_all(&data[sent as usize..])
}

/// The exit status in `{"status": "exit", "code": N}` (exactly that shape, 0..=255), else None.
fn exit_code(data: &[u8]) -> Option<i32> {
    let doc: Value = serde_json::from_slice(data).ok()?;
    let obj = doc.as_object()?;
    if obj.len() != 2 || obj.get("status")?.as_str()? != "exit" {
        return None;
    }
    let code = obj.get("code")?.as_u64().filter(|c| *c <= 255)?;
    Some(code as i32)
}
