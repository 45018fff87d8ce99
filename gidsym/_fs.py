"""Files that are never seen half written: atomic writes and file-set transactions.

:func:`write_atomic` replaces one file through a temporary file and a rename; :func:`write_files`
writes a set of files so that the folder holds the whole new set or the old files as they were.
Temporary files are hidden (``.NAME.xxxx``) beside their target and get the mode a plain ``open``
would give (``0o666 & ~umask``).
"""

from __future__ import annotations

import os
import tempfile
from glob import escape as glob_escape
from pathlib import Path
from typing import Dict, List, Union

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


def write_temp(path: Path, data: Union[str, bytes]) -> Path:
    """Write ``data`` to a new hidden temporary file beside ``path`` (``.NAME.xxxx``), with the
    mode a plain ``open`` would give (``0o666 & ~umask``, not mkstemp's 0600); returns it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
        os.chmod(tmp, 0o666 & ~_umask())
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return Path(tmp)


def write_atomic(path: Path, data: Union[str, bytes]) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and a rename,
    so that a reader never sees a half-written file (mode ``0o666 & ~umask``)."""
    tmp = write_temp(path, data)
    try:
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def write_files(out_dir: Union[str, Path], files: Dict[str, bytes]) -> List[Path]:
    """Write ``files`` (name → bytes) into ``out_dir`` (created if needed) as one set: every
    file is first written to a temporary name (:func:`gidsym._fs.write_temp`), then all are
    renamed into place, the files they replace kept aside until the end. On any failure the
    temporary files are removed and the replaced files restored, so the folder holds either
    the whole new set or the old files as they were (temporary files of these names left by
    a write killed midway, ``.NAME.*``, are removed first); raises a :class:`GidsymError` naming
    the file, the folder and the reason."""
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise GidsymError(f"cannot create the output folder {str(out)!r}: {e.strerror or e}") from e
    if not out.is_dir():
        raise GidsymError(f"output path {str(out)!r} exists and is not a folder")
    for name in files:  # temporary files of an earlier write of these outputs killed midway
        for stale in out.glob(f".{glob_escape(name)}.*"):
            _unlink(stale)
    temps: Dict[str, Path] = {}
    backups: Dict[str, Path] = {}  # name → the old file, moved aside
    placed: List[str] = []
    name = ""
    try:
        for name, data in files.items():
            temps[name] = write_temp(out / name, data)
        for name in files:
            path = out / name
            if path.exists():
                backups[name] = Path(tempfile.mkstemp(prefix=f".{name}.old.", dir=out)[1])
                os.replace(path, backups[name])
            os.replace(temps[name], path)
            del temps[name]
            placed.append(name)
    except OSError as e:
        for tmp in temps.values():
            _unlink(tmp)
        for nm in placed:
            _unlink(out / nm)
        for nm, old in backups.items():
            try:
                os.replace(old, out / nm)
            except OSError:
                pass
        raise GidsymError(f"cannot write {name!r} in the output folder {str(out)!r}: {e.strerror or e}; "
                          "no output of this trial was left half written (earlier files restored)") from e
    for old in backups.values():
        _unlink(old)
    return [out / n for n in files]


def _unlink(path: Path) -> None:
    try:
        path.unlink()
    except OSError:
        pass
