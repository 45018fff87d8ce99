"""The build cache: libraries built once per content key, shared by processes.

* :func:`cache_root`: ``cache_dir``, else ``$GIDSYM_CACHE_DIR``, else the user cache
  (``$XDG_CACHE_HOME/gidsym``, ``~/.cache/gidsym``);
* :func:`toolchain_key`: the one list of what a build depends on besides its sources (compiler
  path, arguments and version, flags, the CPU under ``march="native"``), in the key of every
  library and every recipe;
* :func:`build_library`: compile translation units into ``lib<name>.so`` under
  ``<root>/lib/<key>/``, ``key`` the SHA-256 of (:data:`CACHE_FORMAT`, name, toolchain key,
  units, sources), with a ``manifest.json`` beside it; or reuse the complete folder of that key;
* :func:`recipe_lookup` / :func:`recipe_record`: a *recipe* (a text naming everything some
  sources are a function of) → the library built from them, so that a fresh process skips
  generating the sources.

A build happens in a temporary folder renamed into place (readers never see half a library)
under an exclusive lock file, so several processes building the same sources at once give one
good library. A cache folder missing its library or manifest is a cache miss: it is rebuilt and
replaced under the lock (``force=True`` replaces a complete one, a library that does not load:
see :func:`gidsym.compiled.library.load_or_rebuild`). Translation units compile in parallel (one
``gcc -c`` each, at most one per core), then link with ``-lm``. A failing build or a compiler
that exits 0 without writing the library raises :class:`~gidsym.errors.CompilerError`.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Iterator, List, Mapping, Optional, Sequence, Union

from .._fs import write_atomic
from ..errors import CompilerError
from .toolchain import DEFAULT_OPTIONS, INSTALL_HINT, BuildOptions, Compiler, cpu_identity, find_compiler, run_compiler

#: Bumped when the layout of the cache or of the built library (its manifest) changes.
CACHE_FORMAT = 2
ENV_CACHE_DIR = "GIDSYM_CACHE_DIR"


def cache_root(cache_dir: Union[str, Path, None] = None) -> Path:
    """The cache folder: ``cache_dir``, else ``$GIDSYM_CACHE_DIR``, else the user cache."""
    if cache_dir is not None:
        return Path(cache_dir)
    env = os.environ.get(ENV_CACHE_DIR)
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "gidsym"


def toolchain_key(comp: Compiler, options: BuildOptions) -> List[str]:
    """What a build depends on besides its sources: the compiler (path, arguments, version),
    the compile and link flags, and the CPU when ``march="native"``."""
    parts = [comp.path, " ".join(comp.args), comp.version, " ".join(options.cflags()), " ".join(options.ldflags())]
    if options.march == "native":
        parts.append(cpu_identity())
    return parts


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    """An exclusive advisory lock on ``path`` (POSIX ``flock``; a no-op where unavailable)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX: the atomic rename still protects readers
        yield
        return
    with open(path, "a+") as fh:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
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


def complete(folder: Path, lib: Path) -> Optional[Dict[str, object]]:
    """The manifest of a complete cache folder (manifest and library present), else None."""
    try:
        if not lib.is_file():
            return None
        man = json.loads((folder / "manifest.json").read_text())
    except (OSError, ValueError):
        return None
    return man if isinstance(man, dict) else None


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
    folder missing its library or manifest is rebuilt (replaced under the lock); ``force``
    rebuilds even a complete one (a library that exists but does not load)."""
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
        man = complete(folder, lib)
        if man is not None:
            return BuiltLibrary(folder, lib, man)
    with _locked(root / "locks" / f"{key}.lock"):
        if not force:
            man = complete(folder, lib)
            if man is not None:  # built while we waited
                return BuiltLibrary(folder, lib, man)
        t0 = time.perf_counter()
        (root / "lib").mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".build-{key[:12]}-", dir=root / "lib"))
        try:
            for fname, text in sources.items():
                (tmp / fname).write_text(text)
            cflags = options.cflags()
            cmds = [[*comp.command, *cflags, "-c", u, "-o", u[:-2] + ".o"] for u in units]
            with ThreadPoolExecutor(max_workers=max(1, min(len(cmds), os.cpu_count() or 1))) as ex:
                list(ex.map(lambda c: run_compiler(c, tmp, f"{c[-3]} ({name})"), cmds))
            link = [*comp.command, *options.ldflags(), *cflags, "-o", lib.name, *[u[:-2] + ".o" for u in units], "-lm"]
            run_compiler(link, tmp, f"lib{name}.so")
            if not (tmp / lib.name).is_file():
                raise CompilerError(
                    f"C compiler {comp.path!r} exited 0 but wrote no library lib{name}.so:\n  {' '.join(link)}\n"
                    f"(in {tmp}); is it a C compiler? {INSTALL_HINT}"
                )
            full = dict(manifest, name=name, key=key, compiler=" ".join(comp.command),
                        compiler_version=comp.version.splitlines()[0], cflags=cflags, ldflags=options.ldflags(),
                        build_seconds=round(time.perf_counter() - t0, 3))
            (tmp / "manifest.json").write_text(json.dumps(full, indent=1, sort_keys=True))
            if folder.exists():
                # incomplete (a deleted .so, an interrupted copy) or unloadable: under the lock
                # nobody else writes it; move it aside (readers holding its files keep them)
                stale = Path(tempfile.mkdtemp(prefix=f".stale-{key[:12]}-", dir=root / "lib"))
                os.rename(folder, stale / "old")
                shutil.rmtree(stale, ignore_errors=True)
            try:
                os.rename(tmp, folder)  # atomic: the folder appears complete or not at all
            except OSError:
                if complete(folder, lib) is None:  # not a concurrent identical build (no flock)
                    raise
                shutil.rmtree(tmp, ignore_errors=True)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        return BuiltLibrary(folder, lib, full, seconds=time.perf_counter() - t0, cached=False)


def recipe(parts: Sequence[str], options: BuildOptions, cc: Optional[str] = None) -> str:
    """The text of a recipe: ``parts`` (everything the sources are a function of, e.g. a code
    fingerprint, a chain, an entry point), :data:`CACHE_FORMAT` and :func:`toolchain_key`."""
    return "\n".join([f"format {CACHE_FORMAT}", *parts, *toolchain_key(find_compiler(cc), options)])


def _recipe_path(text: str, cache_dir: Union[str, Path, None]) -> Path:
    return cache_root(cache_dir) / "recipes" / (hashlib.sha256(text.encode()).hexdigest() + ".json")


def recipe_lookup(text: str, cache_dir: Union[str, Path, None] = None) -> Optional[BuiltLibrary]:
    """The library recorded for the recipe ``text`` (:func:`recipe`), if it is still in the
    cache and complete: lets a fresh process skip generating its sources."""
    try:
        rec = json.loads(_recipe_path(text, cache_dir).read_text())
        folder = cache_root(cache_dir) / "lib" / rec["key"]
        lib = folder / rec["library"]
    except (OSError, ValueError, KeyError, TypeError):
        return None
    man = complete(folder, lib)
    return None if man is None else BuiltLibrary(folder, lib, man)


def recipe_record(text: str, built: BuiltLibrary, cache_dir: Union[str, Path, None] = None) -> None:
    """Record that the recipe ``text`` gives ``built``."""
    write_atomic(_recipe_path(text, cache_dir), json.dumps({"key": built.folder.name, "library": built.library.name}))
