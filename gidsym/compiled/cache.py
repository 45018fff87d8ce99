"""The build cache: libraries built once per content key, shared by processes.

* :func:`cache_root`: ``cache_dir``, else ``$GIDSYM_CACHE_DIR``, else the user cache
  (``$XDG_CACHE_HOME/gidsym``, ``~/.cache/gidsym``), else (no home folder: ``HOME`` unset and
  no passwd entry) a private temporary cache ``<tmp>/gidsym-cache-<uid>``, with a warning;
* :func:`toolchain_key`: the one list of what a build depends on besides its sources (compiler
  path, arguments and version, flags, the CPU under ``march="native"``), in the key of every
  library and every recipe;
* :func:`build_library`: compile translation units into ``lib<name>.so`` under
  ``<root>/lib/<key>/``, ``key`` the SHA-256 of (:data:`CACHE_FORMAT`, name, toolchain key,
  units, sources), with a ``manifest.json`` beside it; or reuse the verified folder of that key;
* :func:`recipe_lookup` / :func:`recipe_record`: a *recipe* (a text naming everything some
  sources are a function of) → the library built from them, so that a fresh process skips
  generating the sources.

A build happens in a temporary folder renamed into place (readers never see half a library)
under an exclusive lock file, so several processes building the same sources at once give one
good library. The manifest records the library's size and SHA-256 and its own SHA-256; a
cached folder is used only when all of them match (:func:`check_entry`), so a truncated,
bit-flipped or foreign library is never loaded: any damaged folder (or recipe) is a cache miss,
rebuilt and replaced under the lock with a warning on the ``gidsym.cache`` logger
(``force=True`` replaces a verified one, a library that does not load: see
:func:`gidsym.compiled.library.load_or_rebuild`). Translation units compile in parallel (one
``gcc -c`` each, at most one per core), then link with ``-lm``. A failing build, or a compiler
that exits 0 without writing a shared library, raises :class:`~gidsym.errors.CompilerError`; a
cache that cannot be written (read-only, a file in its place) :class:`~gidsym.errors.CacheError`
naming the path and :data:`ENV_CACHE_DIR`.

A process waiting for another's build of the same library says so after
:data:`LOCK_NOTE_SECONDS` (naming the lock and the process holding it) and gives up with a
:class:`CompilerError` after ``$GIDSYM_LOCK_TIMEOUT`` seconds (default
:data:`DEFAULT_LOCK_TIMEOUT`). Build folders left by a killed build (``lib/.build-*``) are
removed by the next build of their key, and by any build once older than
:data:`STALE_BUILD_SECONDS` when no process holds their lock.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import shutil
import socket
import stat
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Dict, Iterator, List, Mapping, Optional, Sequence, Set, Tuple, Union

from .._fs import file_sha256, write_atomic
from ..errors import CacheError, CompilerError
from .toolchain import DEFAULT_OPTIONS, INSTALL_HINT, BuildOptions, Compiler, cpu_identity, find_compiler, run_compiler

log = logging.getLogger("gidsym.cache")

#: Bumped when the layout of the cache or of the built library (its manifest) changes.
CACHE_FORMAT = 2
ENV_CACHE_DIR = "GIDSYM_CACHE_DIR"
#: Seconds a process waits for another's build of the same library before giving up.
ENV_LOCK_TIMEOUT = "GIDSYM_LOCK_TIMEOUT"
DEFAULT_LOCK_TIMEOUT = 1800.0
#: A process waiting this long for a build lock says so (the lock, the process holding it).
LOCK_NOTE_SECONDS = 5.0
#: A build folder (``lib/.build-*``) this old whose lock nobody holds is a leftover: removed.
STALE_BUILD_SECONDS = 3600.0

_CHOOSE = (f"choose another cache folder (a writable folder of your own) with the {ENV_CACHE_DIR} "
           "environment variable or the cache_dir argument")


def _unusable(root: Path, what: str, err: Optional[OSError] = None) -> CacheError:
    """The :class:`CacheError` of a cache that cannot be used: what failed, why, what to do."""
    why = ""
    if err is not None:
        named = err.filename is not None and str(err.filename) not in what
        why = f" ({err.strerror or err}{': ' + str(err.filename) if named else ''})"
    env = os.environ.get(ENV_CACHE_DIR)
    where = f" ({ENV_CACHE_DIR}={env})" if env and Path(env) == root else ""
    return CacheError(f"the compiled-library cache {str(root)!r}{where} cannot be used: {what}{why}; {_CHOOSE}")


_WARNED: Set[Path] = set()


def _temporary_root() -> Path:
    """``<tmp>/gidsym-cache-<uid>``: the cache of a user without a home folder, created private
    (0700); one that is not a private folder of this user is refused (another user could have
    put libraries there)."""
    uid = os.getuid() if hasattr(os, "getuid") else 0
    path = Path(tempfile.gettempdir()) / f"gidsym-cache-{uid}"
    no_home = "there is no home folder for the user cache (HOME unset and no passwd entry for this user)"
    try:
        os.mkdir(path, 0o700)
    except FileExistsError:
        pass
    except OSError as e:
        raise _unusable(path, f"{no_home} and the temporary cache cannot be created", e) from None
    st = os.lstat(path)
    if not stat.S_ISDIR(st.st_mode) or (hasattr(os, "getuid") and st.st_uid != uid) or st.st_mode & 0o022:
        raise _unusable(path, f"{no_home} and the temporary cache is not a private folder of this user "
                              f"(owner uid {st.st_uid}, mode {stat.filemode(st.st_mode)})")
    if path not in _WARNED:
        _WARNED.add(path)
        log.warning("gidsym: %s: compiled libraries are cached in the temporary folder %s (lost when it is "
                    "cleaned); set %s to keep them", no_home, path, ENV_CACHE_DIR)
    return path


def cache_root(cache_dir: Union[str, Path, None] = None) -> Path:
    """The cache folder: ``cache_dir``, else ``$GIDSYM_CACHE_DIR``, else the user cache, else
    (no home folder) a private temporary one, with a warning (see the module docstring)."""
    if cache_dir is not None:
        return Path(cache_dir)
    env = os.environ.get(ENV_CACHE_DIR)
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    if xdg and os.path.isabs(xdg):
        return Path(xdg) / "gidsym"
    try:
        home: Optional[Path] = Path.home()
    except (RuntimeError, KeyError, OSError):  # HOME unset and no passwd entry
        home = None
    if home is None or not home.is_absolute():
        return _temporary_root()
    return home / ".cache" / "gidsym"


def toolchain_key(comp: Compiler, options: BuildOptions) -> List[str]:
    """What a build depends on besides its sources: the compiler (path, arguments, version),
    the compile and link flags, and the CPU when ``march="native"``."""
    parts = [comp.path, " ".join(comp.args), comp.version, " ".join(options.cflags()), " ".join(options.ldflags())]
    if options.march == "native":
        parts.append(cpu_identity())
    return parts


def _ensure_dir(path: Path, root: Path) -> None:
    """Make ``path``, a folder of the cache ``root`` (or the root itself). Something else in
    the way inside the cache (``lib`` or ``locks`` being a file) is damage: moved aside to
    ``.damaged-NAME-*`` (it is not deleted: it may be a file of the user's) with a warning.
    :class:`CacheError` when the folder cannot be made."""
    for attempt in range(3):
        try:
            if path.is_dir():
                return
            if path == root:
                path.mkdir(parents=True, exist_ok=True)
            else:
                path.mkdir()
            return
        except FileExistsError:
            if path.is_dir():  # made by another process meanwhile
                return
            if path == root or attempt == 2:
                raise _unusable(root, f"{str(path)!r} exists and is not a folder") from None
        except OSError as e:
            raise _unusable(root, f"cannot create the folder {str(path)!r}", e) from None
        aside = path.with_name(f".damaged-{path.name}-{os.getpid()}-{time.time_ns()}")
        try:
            os.rename(path, aside)
        except FileNotFoundError:
            continue  # moved by another process
        except OSError as e:
            raise _unusable(root, f"{str(path)!r} is not a folder and cannot be moved aside", e) from None
        log.warning("gidsym cache %s: %s was not a folder: moved aside to %s", root, path, aside.name)


def _remove_damaged(path: Path) -> None:
    """Remove what is in the way of a cache file of ours (a folder where the lock or a recipe
    belongs: their names are content hashes, nobody else's)."""
    if path.is_dir() and not path.is_symlink():
        log.warning("gidsym cache: %s was a folder: removed", path)
        shutil.rmtree(path, ignore_errors=True)


def lock_timeout() -> float:
    """``$GIDSYM_LOCK_TIMEOUT`` (seconds, > 0), default :data:`DEFAULT_LOCK_TIMEOUT`."""
    text = os.environ.get(ENV_LOCK_TIMEOUT, "").strip()
    if not text:
        return DEFAULT_LOCK_TIMEOUT
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not value > 0:
        raise CompilerError(f"{ENV_LOCK_TIMEOUT}={text!r}: expected a number of seconds > 0 (the longest wait for "
                            f"another process's build of the same library)")
    return value


def _holder(fh: IO[str]) -> str:
    """Who holds the lock of ``fh``, as written in it by the holder (pid, host, since when)."""
    try:
        fh.seek(0)
        words = fh.read(200).split()
        pid, host, since = int(words[0]), words[1], float(words[2])
    except (OSError, ValueError, IndexError):
        return "a process that did not say which"
    alive = ""
    if host == socket.gethostname():
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            alive = ", no longer running"
        except OSError:
            pass
    return f"process {pid} on {host}, since {time.strftime('%H:%M:%S', time.localtime(since))}{alive}"


def _try_lock(fh: IO[str]) -> bool:
    """Take the lock of ``fh`` if nobody holds it (True), without waiting."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        return True
    try:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except (BlockingIOError, PermissionError):
        return False
    except OSError as e:
        import errno

        if e.errno in (errno.EAGAIN, errno.EACCES):
            return False
        raise
    return True


@contextlib.contextmanager
def _locked(path: Path, root: Path) -> Iterator[None]:
    """An exclusive advisory lock on ``path`` (POSIX ``flock``; a no-op where unavailable),
    the holder's pid written in it. A wait longer than :data:`LOCK_NOTE_SECONDS` is reported
    (warning), one longer than :func:`lock_timeout` raises :class:`CompilerError`."""
    _ensure_dir(path.parent, root)
    _remove_damaged(path)
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX: the atomic rename still protects readers
        yield
        return
    try:
        fh = open(path, "a+")
    except OSError as e:
        raise _unusable(root, f"cannot open the lock file {str(path)!r}", e) from None
    with fh:
        t0 = time.monotonic()
        timeout, noted, delay = lock_timeout(), False, 0.005
        while not _try_lock(fh):
            waited = time.monotonic() - t0
            if waited >= timeout:
                raise CompilerError(
                    f"gave up after {waited:.0f} s waiting for the build lock {str(path)!r}, held by {_holder(fh)}: "
                    f"another build of the same library is running or stuck (a stalled compiler?); stop it if it "
                    f"is stuck, or wait longer with {ENV_LOCK_TIMEOUT}=SECONDS (now {timeout:g})"
                )
            if not noted and waited >= LOCK_NOTE_SECONDS:
                noted = True
                log.warning("gidsym: waiting for the build lock %s, held by %s (another build of the same library); "
                            "giving up after %g s (%s)", path, _holder(fh), timeout, ENV_LOCK_TIMEOUT)
            time.sleep(delay)
            delay = min(2 * delay, 0.25)
        if noted:
            log.warning("gidsym: got the build lock %s after %.1f s", path, time.monotonic() - t0)
        try:
            fh.seek(0)
            fh.truncate()
            fh.write(f"{os.getpid()} {socket.gethostname()} {time.time():.3f}\n")
            fh.flush()
        except OSError:
            pass  # the pid is only for the message of a waiting process
        try:
            yield
        finally:
            fcntl.flock(fh.fileno(), fcntl.LOCK_UN)


@dataclass
class BuiltLibrary:
    """A built library in the cache: its folder, the ``.so`` and the manifest."""

    folder: Path
    library: Path
    manifest: Dict[str, object]
    seconds: float = 0.0  # build time (0 when it came from the cache)
    cached: bool = True


#: The manifest's own checksum: SHA-256 of the rest of it (:func:`_manifest_digest`).
_SELF = "manifest_sha256"
#: What a shared library starts with: ELF, Mach-O (32, 64 bits, either byte order, fat), PE.
_LIBRARY_MAGIC = (b"\x7fELF", b"\xfe\xed\xfa\xce", b"\xce\xfa\xed\xfe", b"\xfe\xed\xfa\xcf", b"\xcf\xfa\xed\xfe",
                  b"\xca\xfe\xba\xbe", b"MZ")


def _manifest_digest(man: Mapping[str, object]) -> str:
    rest = {k: v for k, v in man.items() if k != _SELF}
    return hashlib.sha256(json.dumps(rest, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def check_entry(folder: Path, lib: Path, expected: Optional[Mapping[str, object]] = None,
                ) -> Tuple[Optional[Dict[str, object]], str]:
    """``(manifest, "")`` when the cache folder ``folder`` holds the library ``lib`` as its
    manifest records it (the manifest's own checksum, key = folder name, library name, size
    and SHA-256 of the library; and, given ``expected``, the same value for each of its keys),
    else ``(None, why)``; ``why`` is ``""`` when the folder is simply absent."""
    if not folder.is_dir() and not os.path.lexists(folder):
        return None, ""
    try:
        text = (folder / "manifest.json").read_text()
    except FileNotFoundError:
        return None, "no manifest.json"
    except (OSError, UnicodeDecodeError) as e:
        return None, f"manifest.json unreadable ({e})"
    try:
        man = json.loads(text)
    except ValueError as e:
        return None, f"manifest.json is not JSON ({e})"
    if not isinstance(man, dict):
        return None, f"manifest.json holds a {type(man).__name__}, not an object"
    if _SELF not in man or "library_sha256" not in man or "library_size" not in man:
        return None, "the manifest records no size and SHA-256 of the library (an older or damaged entry)"
    if man[_SELF] != _manifest_digest(man):
        return None, "the manifest does not match its own checksum (edited or damaged)"
    if man.get("key") != folder.name or man.get("library") != lib.name:
        return None, f"the manifest describes another library ({man.get('library')!r}, key {man.get('key')!r})"
    try:
        st = os.stat(lib)
        if not stat.S_ISREG(st.st_mode):
            return None, f"{lib.name} is not a file"
        if st.st_size != man["library_size"]:
            return None, f"{lib.name} has {st.st_size} bytes, {man['library_size']} when built (truncated or replaced)"
        if file_sha256(lib) != man["library_sha256"]:
            return None, f"{lib.name} does not match its SHA-256 recorded when built (damaged or replaced)"
    except FileNotFoundError:
        return None, f"no {lib.name}"
    except OSError as e:
        return None, f"{lib.name} unreadable ({e})"
    if expected is not None:
        want = json.loads(json.dumps(expected))
        diff = sorted(k for k in want if man.get(k) != want[k])
        if diff:
            return None, f"the manifest's {', '.join(diff)} differ from what is being built"
    return man, ""


def complete(folder: Path, lib: Path, expected: Optional[Mapping[str, object]] = None,
             note: bool = False) -> Optional[Dict[str, object]]:
    """The manifest of a verified cache folder (:func:`check_entry`), else None; ``note``:
    say why (a warning) when the folder exists but is damaged."""
    man, why = check_entry(folder, lib, expected)
    if man is None and why and note:
        log.warning("gidsym cache: %s is damaged (%s): rebuilding it", folder, why)
    return man


def _lock_of(root: Path, key: str) -> Path:
    return root / "locks" / f"{key}.lock"


def _clean_leftovers(root: Path, key: str) -> None:
    """Remove the build folders a killed build left in ``root/lib``: those of ``key`` (whose
    lock the caller holds), and any other ``.build-*`` or ``.stale-*`` older than
    :data:`STALE_BUILD_SECONDS` whose lock nobody holds."""
    try:
        entries = list(os.scandir(root / "lib"))
    except OSError:
        return
    now = time.time()
    for e in entries:
        if not (e.name.startswith(".build-") or e.name.startswith(".stale-")):
            continue
        other = e.name.split("-")[1] if e.name.count("-") >= 2 else ""
        try:
            old = now - e.stat(follow_symlinks=False).st_mtime > STALE_BUILD_SECONDS
        except OSError:
            continue
        if other == key:
            shutil.rmtree(e.path, ignore_errors=True)
        elif old:
            if len(other) == 64 and all(c in "0123456789abcdef" for c in other):
                try:
                    fh = open(_lock_of(root, other), "a+")
                except OSError:
                    continue
                with fh:
                    if not _try_lock(fh):
                        continue  # being built now
                    shutil.rmtree(e.path, ignore_errors=True)
            else:  # an older gidsym's name (a key prefix): by age only
                shutil.rmtree(e.path, ignore_errors=True)
        else:
            continue
        log.warning("gidsym cache: removed %s, left by a build that did not finish", e.path)


def _check_library_file(path: Path, comp: Compiler, link: Sequence[str], tmp: Path) -> None:
    """:class:`CompilerError` unless the compiler wrote a shared library at ``path``."""
    what = f"C compiler {' '.join(comp.command)!r} exited 0 but"
    if not path.is_file():
        raise CompilerError(f"{what} wrote no library {path.name}:\n  {' '.join(link)}\n(in {tmp}); "
                            f"is it a C compiler? {INSTALL_HINT}")
    with open(path, "rb") as fh:
        head = fh.read(16)
    if not head.startswith(_LIBRARY_MAGIC):
        raise CompilerError(f"{what} the {path.name} it wrote ({path.stat().st_size} bytes, starting {head[:8]!r}) is "
                            f"not a shared library:\n  {' '.join(link)}\n(in {tmp}); is it a C compiler? {INSTALL_HINT}")


def build_library(
    sources: Mapping[str, str],
    name: str,
    units: Sequence[str],
    manifest: Mapping[str, object],
    options: BuildOptions = DEFAULT_OPTIONS,
    cache_dir: Union[str, Path, None] = None,
    cc: Optional[str] = None,
    force: bool = False,
) -> BuiltLibrary:
    """Compile ``units`` (file names among ``sources``) into ``lib<name>.so``, or reuse the
    cached library of the same content key. ``manifest`` (JSON) is stored beside it. A cache
    folder that fails :func:`check_entry` is rebuilt (replaced under the lock, with a
    warning); ``force`` rebuilds even a verified one (a library that does not load)."""
    comp = find_compiler(cc)
    h = hashlib.sha256()
    for p in [f"format {CACHE_FORMAT}", name, *toolchain_key(comp, options), " ".join(units)]:
        h.update(p.encode() + b"\0")
    for fname in sorted(sources):
        h.update(fname.encode() + b"\0" + sources[fname].encode() + b"\0")
    key = h.hexdigest()
    root = cache_root(cache_dir)
    folder = root / "lib" / key
    lib = folder / f"lib{name}.so"
    if not force:
        man = complete(folder, lib, manifest)
        if man is not None:
            return BuiltLibrary(folder, lib, man)
    _ensure_dir(root, root)
    with _locked(_lock_of(root, key), root):
        if not force:
            man = complete(folder, lib, manifest, note=True)
            if man is not None:  # built while we waited
                return BuiltLibrary(folder, lib, man)
        t0 = time.perf_counter()
        _ensure_dir(root / "lib", root)
        _clean_leftovers(root, key)
        try:
            tmp = Path(tempfile.mkdtemp(prefix=f".build-{key}-", dir=root / "lib"))
        except OSError as e:
            raise _unusable(root, "cannot create a build folder", e) from None
        try:
            try:
                for fname, text in sources.items():
                    (tmp / fname).write_text(text)
            except OSError as e:
                raise _unusable(root, "cannot write the sources", e) from None
            cflags = options.cflags()
            cmds = [[*comp.command, *cflags, "-c", u, "-o", u[:-2] + ".o"] for u in units]
            with ThreadPoolExecutor(max_workers=max(1, min(len(cmds), os.cpu_count() or 1))) as ex:
                list(ex.map(lambda c: run_compiler(c, tmp, f"{c[-3]} ({name})"), cmds))
            link = [*comp.command, *options.ldflags(), *cflags, "-o", lib.name, *[u[:-2] + ".o" for u in units], "-lm"]
            run_compiler(link, tmp, f"lib{name}.so")
            _check_library_file(tmp / lib.name, comp, link, tmp)
            full: Dict[str, object] = dict(
                manifest, name=name, key=key, compiler=" ".join(comp.command),
                compiler_version=comp.version.splitlines()[0], cflags=cflags, ldflags=options.ldflags(),
                build_seconds=round(time.perf_counter() - t0, 3), library=lib.name,
                library_size=(tmp / lib.name).stat().st_size, library_sha256=file_sha256(tmp / lib.name))
            full[_SELF] = _manifest_digest(full)
            try:
                (tmp / "manifest.json").write_text(json.dumps(full, indent=1, sort_keys=True))
                if os.path.lexists(folder):
                    # damaged (a deleted .so, an interrupted copy) or unloadable: under the lock
                    # nobody else writes it; move it aside (readers holding its files keep them)
                    stale = Path(tempfile.mkdtemp(prefix=f".stale-{key}-", dir=root / "lib"))
                    os.rename(folder, stale / "old")
                    shutil.rmtree(stale, ignore_errors=True)
            except OSError as e:
                raise _unusable(root, "cannot write the library's folder", e) from None
            try:
                os.rename(tmp, folder)  # atomic: the folder appears complete or not at all
            except OSError as e:
                if complete(folder, lib, manifest) is None:  # not a concurrent identical build (no flock)
                    raise _unusable(root, f"cannot move the built library into {str(folder)!r}", e) from None
                shutil.rmtree(tmp, ignore_errors=True)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        return BuiltLibrary(folder, lib, full, seconds=time.perf_counter() - t0, cached=False)


def recipe(parts: Sequence[str], options: BuildOptions, cc: Optional[str] = None) -> str:
    """The text of a recipe: ``parts`` (everything the sources are a function of, e.g. a code
    fingerprint, a chain, an entry point), :data:`CACHE_FORMAT` and :func:`toolchain_key`."""
    return "\n".join([f"format {CACHE_FORMAT}", *parts, *toolchain_key(find_compiler(cc), options)])


def _recipe_id(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def _recipe_path(text: str, cache_dir: Union[str, Path, None]) -> Path:
    return cache_root(cache_dir) / "recipes" / (_recipe_id(text) + ".json")


def recipe_lookup(text: str, cache_dir: Union[str, Path, None] = None) -> Optional[BuiltLibrary]:
    """The library recorded for the recipe ``text`` (:func:`recipe`), if it is still in the
    cache and verified (:func:`check_entry`): lets a fresh process skip generating its sources.
    A damaged recipe (not one written for ``text``, unreadable) is absent."""
    try:
        rec = json.loads(_recipe_path(text, cache_dir).read_text())
        if rec["recipe"] != _recipe_id(text):
            return None
        key, library = str(rec["key"]), str(rec["library"])
        if "/" in key or "/" in library or key in ("", ".", "..") or library in ("", ".", ".."):
            return None
        folder = cache_root(cache_dir) / "lib" / key
        lib = folder / library
    except (OSError, ValueError, KeyError, TypeError):
        return None
    man = complete(folder, lib)
    return None if man is None else BuiltLibrary(folder, lib, man)


def recipe_record(text: str, built: BuiltLibrary, cache_dir: Union[str, Path, None] = None) -> None:
    """Record that the recipe ``text`` gives ``built`` (what is in the way is replaced; a
    recipe that cannot be written is only a warning: the next process regenerates the sources)."""
    path = _recipe_path(text, cache_dir)
    root = cache_root(cache_dir)
    data = json.dumps({"recipe": _recipe_id(text), "key": built.folder.name, "library": built.library.name})
    try:
        _ensure_dir(path.parent, root)
        _remove_damaged(path)
        write_atomic(path, data)
    except (OSError, CacheError) as e:
        log.warning("gidsym cache: cannot record the recipe %s (%s): the next process generates the library's "
                    "sources again", path, e)
