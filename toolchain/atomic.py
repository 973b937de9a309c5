"""Atomic outputs: build in a temporary sibling, then rename into place — replacing only what Prism made.

Each output directory Prism writes holds a marker file (`MARKER`). An existing path is replaced only
when it is such a directory, or an empty one: a regular file, a device, a symlink or a directory with
files of someone else's is refused with a located error, so `-o` can never delete what Prism did not
create. New files and directories get the permissions the umask gives (not mkstemp's 0600/0700)."""
from __future__ import annotations

import os
import stat
from contextlib import contextmanager

from collections.abc import Iterator
from pathlib import Path

from .errors import error
from .native_format import MARKER, MARKER_TEXT, OLD_TAG, TMP_TAG  # (shared with native/prism-compile)


def current_umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def is_owned(path: str | os.PathLike) -> bool:
    """Whether `path` is a real directory (not a symlink) that Prism marked as its output (or, written
    before markers existed, one holding Prism's manifest.json)."""
    try:
        st = os.lstat(path)
        if not stat.S_ISDIR(st.st_mode):
            return False
        return stat.S_ISREG(os.lstat(os.path.join(path, MARKER)).st_mode)
    except OSError:
        pass
    return _legacy_output(path)


def _legacy_output(path) -> bool:
    import json

    manifest = os.path.join(path, "manifest.json")
    try:
        if not stat.S_ISREG(os.lstat(manifest).st_mode) or os.lstat(manifest).st_size > 1 << 20:
            return False
        with open(manifest, "rb") as f:
            doc = json.loads(f.read())
    except (OSError, ValueError):
        return False
    return isinstance(doc, dict) and doc.get("schema") == "prism-manifest/1"


def check_replaceable(target: str | os.PathLike) -> None:
    """Raise a PrismError unless `target` is missing, empty, or a directory Prism marked as its own."""
    try:
        st = os.lstat(target)
    except FileNotFoundError:
        return
    except OSError as exc:
        raise error(str(target), 0, 0, f"cannot write output: {exc.strerror}") from None
    if stat.S_ISLNK(st.st_mode) or not stat.S_ISDIR(st.st_mode):
        kind = "a symlink" if stat.S_ISLNK(st.st_mode) else "a file" if stat.S_ISREG(st.st_mode) else \
            "not a directory"
        raise error(str(target), 0, 0, f"output '{target}' exists and is {kind}: Prism replaces only "
                                       f"directories it wrote")
    if is_owned(target):
        return
    try:
        empty = not os.listdir(target)
    except OSError as exc:
        raise error(str(target), 0, 0, f"cannot write output: {exc.strerror}") from None
    if not empty:
        raise error(str(target), 0, 0, f"output directory '{target}' holds files Prism did not write (no {MARKER} "
                                       f"marker): choose a new or empty directory")


def posix_path(path: str | os.PathLike) -> str:
    """`str(PurePosixPath(path))`: repeated slashes and `.` parts dropped, `..` kept."""
    from pathlib import PurePosixPath

    return str(PurePosixPath(os.fspath(path)))


def _split(path: str) -> tuple[str, str]:
    """(parent, name) of a `posix_path`, as PurePosixPath's `parent` and `name`."""
    from pathlib import PurePosixPath

    p = PurePosixPath(path)
    return str(p.parent), p.name


def _mkdtemp_beside(target: str, prefix: str) -> str:
    parent = _split(target)[0]
    os.makedirs(parent, exist_ok=True)
    import tempfile

    tmp = tempfile.mkdtemp(prefix=prefix, dir=parent)
    os.chmod(tmp, 0o777 & ~current_umask())
    return tmp


def mkdtemp_beside(target: Path, prefix: str) -> Path:
    """A new directory beside `target`, with the umask's permissions."""
    return Path(_mkdtemp_beside(posix_path(target), prefix))


def mark(directory: str | os.PathLike) -> None:
    """Write the marker that makes `directory` Prism's to replace."""
    with open(os.path.join(directory, MARKER), "wb") as f:
        f.write(MARKER_TEXT)


@contextmanager
def atomic_dir(target: str | os.PathLike) -> Iterator[Path]:
    """Yield a fresh temporary directory beside `target`; on success it replaces `target`
    (an existing directory is swapped out and removed), on failure it is deleted and `target`
    is untouched. `target` must be replaceable (`check_replaceable`)."""
    with atomic_dir_path(target) as tmp:
        yield Path(tmp)


@contextmanager
def atomic_dir_path(target: str | os.PathLike) -> Iterator[str]:
    """`atomic_dir`, the temporary directory as a str (no pathlib)."""
    import shutil

    target = posix_path(target)
    check_replaceable(target)
    parent, name = _split(target)
    tmp = _mkdtemp_beside(target, f".{name}{TMP_TAG}")
    try:
        mark(tmp)
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    try:
        check_replaceable(target)  # again: the compile took a while
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if os.path.lexists(target):
        old = os.path.join(parent, f".{name}{OLD_TAG}{os.getpid()}")
        os.replace(target, old)
    try:
        os.replace(tmp, target)
    except BaseException:
        if old is not None:
            os.replace(old, target)
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def write_file_atomic(path: str | os.PathLike, data: bytes | str) -> None:
    """Write one file via a temporary file and rename (with the umask's permissions)."""
    import tempfile
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        os.fchmod(fd, 0o666 & ~current_umask())
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
