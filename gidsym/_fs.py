"""Files that are never seen half written: atomic writes and file-set transactions.

:func:`write_atomic` replaces one file through a temporary file and a rename; :func:`write_files`
writes a set of files so that the folder holds the whole new set or the old files as they were,
even when the process is killed at any step (a journal, below). Temporary files are hidden
(``.NAME.xxxx``) beside their target and get the mode a plain ``open`` would give
(``0o666 & ~umask``).

**The journal of a file set.** :func:`write_files` takes an exclusive lock on the folder itself
(``flock`` on the folder, no lock file; the kernel drops it when a process dies), writes every
new file to a temporary, then writes ``.gidsym-journal-ID.json`` atomically, listing each file's
name, temporary and backup name (``.NAME.old.ID``, for the files that exist). Then, file by file,
the old file is hard-linked to its backup (renamed when the file system has no hard links) and
the temporary renamed over it: with hard links no file of the old set is ever missing. The
journal is then rewritten as committed (the commit point), the backups removed, the journal
removed. A process killed anywhere leaves either no journal (the old set, maybe hidden
temporaries of new content, removed by the next write of those names) or a journal, which the
next :func:`write_files` into that folder, or :func:`recover` (``gidsym run`` calls it on its
output folder first), settles: an uncommitted one is rolled back (each backup renamed over its
file, each file that had none and was placed removed), a committed one completed (its backups
removed). Until then the folder may show some new files beside old ones; never a missing one.
On a file system without ``flock`` a journal found by :func:`write_files` may be another
process's live write: it is left to :func:`recover`.
"""

from __future__ import annotations

import hashlib
import json
import os
import secrets
import tempfile
from contextlib import contextmanager
from glob import escape as glob_escape
from pathlib import Path
from typing import Any, Callable, Dict, Iterator, List, Optional, Union

from .errors import GidsymError


def _umask() -> int:
    """The process's umask (read from /proc when it can be, without changing it)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_temp(path: Path, data: Union[str, bytes], sync: bool = False) -> Path:
    """Write ``data`` to a new hidden temporary file beside ``path`` (``.NAME.xxxx``), with the
    mode a plain ``open`` would give (``0o666 & ~umask``, not mkstemp's 0600); returns it.
    ``sync``: flushed to the disk (``fsync``) before it returns."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
            if sync:
                f.flush()
                os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
    except BaseException:
        _unlink(Path(tmp))
        raise
    return Path(tmp)


def write_atomic(path: Path, data: Union[str, bytes]) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename,
    so that a reader never sees a half-written file (mode ``0o666 & ~umask``)."""
    tmp = write_temp(path, data)
    try:
        os.replace(tmp, path)
    except BaseException:
        _unlink(tmp)
        raise


#: Journals of file sets being written (:func:`write_files`): ``.gidsym-journal-ID.json``.
JOURNAL_PREFIX, JOURNAL_SUFFIX = ".gidsym-journal-", ".json"
_JOURNAL_KEY = "gidsym_file_set"


def write_files(out_dir: Union[str, Path], files: Dict[str, bytes],
                unless: Optional[Callable[[Path], bool]] = None) -> List[Path]:
    """Write ``files`` (plain file name → bytes) into ``out_dir`` (created if needed) as one
    set: the folder holds either the whole new set or the old files as they were, also when
    the process is killed at any step (the journal: module docstring). First settles what an
    interrupted write left in the folder (:func:`recover`) and removes temporaries of these
    names (``.NAME.*``) that no journal lists (both only when the folder could be locked: on a
    file system without ``flock`` they are left to :func:`recover`, which ``gidsym run`` calls
    before its writes begin). On a failure (a full disk, a rename refused) the
    old files are restored and a :class:`GidsymError` names the file, the folder and the
    reason. ``unless``: called with the folder under its lock, after the recovery; when it
    returns True nothing is written (the set is there already: another attempt of the same
    task wrote it, :mod:`gidsym.lab.cohort`). Returns the paths of the set."""
    out = Path(out_dir)
    for name in files:
        _check_name(name, out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise GidsymError(f"cannot create the output folder {str(out)!r}: {e.strerror or e}") from e
    if not out.is_dir():
        raise GidsymError(f"output path {str(out)!r} exists and is not a folder")
    with _folder_lock(out) as lock:
        if lock.locked:  # without the lock, a journal may be a live write of another process: left alone
            _recover_locked(out, lock.fd)
        for name in files:
            if (out / name).is_dir() and not (out / name).is_symlink():
                raise GidsymError(f"cannot write {name!r} in the output folder {str(out)!r}: it is a folder")
            if lock.locked:
                _clean_stale(out, name)
        if unless is None or not unless(out):
            _write_set(out, files, lock.fd)
    return [out / n for n in files]


def recover(out_dir: Union[str, Path]) -> List[str]:
    """Settle every interrupted :func:`write_files` of ``out_dir`` (its journals): roll back an
    uncommitted one (the old files as they were), complete a committed one; one line per
    journal saying which files and what was done (empty: nothing to do, or no such folder).
    A journal that cannot be read raises :class:`GidsymError` naming it."""
    out = Path(out_dir)
    if not out.is_dir() or not any(out.glob(f"{glob_escape(JOURNAL_PREFIX)}*")) and not any(
            out.glob(f".{glob_escape(JOURNAL_PREFIX)}*")):
        return []
    with _folder_lock(out) as lock:  # settled even without a lock (a file system without flock)
        return _recover_locked(out, lock.fd)


def _check_name(name: str, out: Path) -> None:
    if not isinstance(name, str) or name in ("", ".", "..") or "/" in name or os.sep in name or "\0" in name:
        raise GidsymError(f"output {name!r} in the folder {str(out)!r}: expected a plain file name "
                          "(no folder part)")


class _Lock:
    """The folder's descriptor (``fd``, for ``fsync``; None if it cannot be opened) and whether
    the exclusive lock is held (``locked``)."""

    def __init__(self, fd: Optional[int], locked: bool) -> None:
        self.fd, self.locked = fd, locked


@contextmanager
def _folder_lock(out: Path) -> Iterator[_Lock]:
    """An exclusive ``flock`` on the folder itself (writes and recoveries of one folder take
    turns, across processes; released when the process dies)."""
    try:
        import fcntl
    except ImportError:  # not a POSIX system
        yield _Lock(None, False)
        return
    try:
        fd = os.open(out, os.O_RDONLY)
    except OSError:
        yield _Lock(None, False)
        return
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
            locked = True
        except OSError:  # a file system without flock
            locked = False
        yield _Lock(fd, locked)
    finally:
        os.close(fd)


def _sync_dir(dir_fd: Optional[int]) -> None:
    if dir_fd is not None:
        try:
            os.fsync(dir_fd)
        except OSError:
            pass


def _write_journal(out: Path, journal: Path, state: Dict[str, Any], dir_fd: Optional[int]) -> None:
    tmp = write_temp(journal, json.dumps(state, indent=1), sync=True)
    try:
        os.replace(tmp, journal)
    except BaseException:
        _unlink(tmp)
        raise
    _sync_dir(dir_fd)


def _write_set(out: Path, files: Dict[str, bytes], dir_fd: Optional[int]) -> None:
    txid = secrets.token_hex(6)
    journal = out / f"{JOURNAL_PREFIX}{txid}{JOURNAL_SUFFIX}"
    temps: Dict[str, Path] = {}
    state: Dict[str, Any] = {}
    name = ""
    try:
        for name, data in files.items():
            temps[name] = write_temp(out / name, data, sync=True)
        name = ""
        entries: List[Dict[str, Optional[str]]] = [
            {"name": n, "temp": temps[n].name, "backup": f".{n}.old.{txid}" if os.path.lexists(out / n) else None}
            for n in files]
        state = {_JOURNAL_KEY: 1, "committed": False, "files": entries}
        _write_journal(out, journal, state, dir_fd)
        for e in entries:
            name, backup = str(e["name"]), e["backup"]
            if backup:
                _set_aside(out / name, out / backup)
            os.replace(temps[name], out / name)
        name = ""
        state["committed"] = True
        _write_journal(out, journal, state, dir_fd)
    except OSError as e:
        what = f"cannot write {name!r} in" if name else "cannot write the outputs into"
        try:
            if state and journal.exists():
                _settle(out, state)
                _unlink(journal)
                _sync_dir(dir_fd)
            else:
                for tmp in temps.values():
                    _unlink(tmp)
        except OSError as e2:
            raise GidsymError(f"{what} the output folder {str(out)!r}: {e.strerror or e}; restoring the earlier "
                              f"files failed too ({e2.strerror or e2}): the next write into this folder (or gidsym "
                              f"run) restores them from {journal.name}") from e
        raise GidsymError(f"{what} the output folder {str(out)!r}: {e.strerror or e}; "
                          "no output of this trial was left half written (earlier files restored)") from e
    _settle(out, state)
    _unlink(journal)
    _sync_dir(dir_fd)


def _set_aside(path: Path, backup: Path) -> None:
    """The old file kept as ``backup``: a hard link (the file stays in place), else a rename."""
    try:
        os.link(path, backup, follow_symlinks=False)
    except (OSError, NotImplementedError):
        os.replace(path, backup)


def _settle(out: Path, state: Dict[str, Any]) -> None:
    """Complete (committed) or roll back (not) the file set of a journal; safe to repeat
    after a kill at any step of it."""
    for e in state["files"]:
        target = out / e["name"]
        temp = out / e["temp"] if e["temp"] else None
        backup = out / e["backup"] if e["backup"] else None
        if state["committed"]:
            if backup is not None and os.path.lexists(backup):
                os.unlink(backup)
        elif backup is not None:
            if os.path.lexists(backup):
                if _same_file(backup, target):  # linked, not yet replaced (rename would do nothing)
                    os.unlink(backup)
                else:
                    os.replace(backup, target)  # the old file back (over the new one, or where it was moved from)
        elif (temp is None or not os.path.lexists(temp)) and os.path.lexists(target):
            os.unlink(target)  # there was no old file: the new one had been placed
        if temp is not None and os.path.lexists(temp):
            os.unlink(temp)


def _same_file(a: Path, b: Path) -> bool:
    try:
        sa, sb = os.lstat(a), os.lstat(b)
    except OSError:
        return False
    return (sa.st_dev, sa.st_ino) == (sb.st_dev, sb.st_ino)


def _read_journal(path: Path) -> Dict[str, Any]:
    """A journal's content, checked: every name a plain file name of the folder."""
    try:
        state = json.loads(path.read_text())
        ok = (isinstance(state, dict) and state.get(_JOURNAL_KEY) == 1 and isinstance(state.get("committed"), bool)
              and isinstance(state.get("files"), list))
        for e in state["files"] if ok else ():
            ok = ok and isinstance(e, dict) and set(e) == {"name", "temp", "backup"} and all(
                v is None or (isinstance(v, str) and v not in ("", ".", "..") and "/" not in v and os.sep not in v)
                for v in e.values()) and e["name"] is not None
    except (OSError, ValueError) as exc:
        raise GidsymError(f"{path}: the journal of an interrupted write of outputs is damaged ({exc}); the earlier "
                          "files may be in the hidden .NAME.old.* files beside it: check them, then remove the "
                          "journal") from exc
    if not ok:
        raise GidsymError(f"{path}: the journal of an interrupted write of outputs is damaged (not a gidsym file "
                          "set); the earlier files may be in the hidden .NAME.old.* files beside it: check them, "
                          "then remove the journal")
    return state


def _recover_locked(out: Path, dir_fd: Optional[int]) -> List[str]:
    notes = []
    for path in sorted(out.glob(f"{glob_escape(JOURNAL_PREFIX)}*{JOURNAL_SUFFIX}")):
        state = _read_journal(path)
        try:
            _settle(out, state)
            _unlink(path)
        except OSError as e:
            raise GidsymError(f"{path}: cannot settle this interrupted write of outputs ({e.strerror or e}); "
                              "the earlier files are in the hidden .NAME.old.* files beside it") from e
        names = ", ".join(e["name"] for e in state["files"])
        notes.append(f"{out}: completed an interrupted write of {names} (the new files were all in place)"
                     if state["committed"] else
                     f"{out}: rolled back an interrupted write of {names} (the earlier files restored as they were)")
    for stale in out.glob(f".{glob_escape(JOURNAL_PREFIX)}*"):  # a journal's temporaries, ``..gidsym-journal-ID.json.xxxx``
        _unlink(stale)
    if notes:
        _sync_dir(dir_fd)
    return notes


def _clean_stale(out: Path, name: str) -> None:
    """Remove the temporaries of ``name`` (``.NAME.*``) that no journal lists (the lock is held
    and every journal settled): left by a write killed before its journal, or by gidsym before
    the journals; a backup ``.NAME.old.*`` of such an older write whose file is missing is put
    back first (the newest), not removed."""
    stale = list(out.glob(f".{glob_escape(name)}.*"))
    if not os.path.lexists(out / name):
        try:
            backups = [p for p in stale if p.name.startswith(f".{name}.old.") and p.is_file() and p.stat().st_size]
            if backups:
                newest = max(backups, key=lambda p: p.stat().st_mtime)
                os.replace(newest, out / name)
                stale.remove(newest)
        except OSError:
            return  # leave them all: the write that follows reports what fails
    for p in stale:
        _unlink(p)


def _unlink(path: Path) -> None:
    try:
        path.unlink()
    except OSError:
        pass


def file_sha256(path: Union[str, Path]) -> str:
    """The SHA-256 of a file's bytes (hex), read 1 MiB at a time."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()
