"""Build generated C into a shared library with gcc, cache it, load it, call it over batches.

The generic entry point, for any per-frame CasADi functions (the chain's model, its Jacobians):

.. code-block:: python

    lib = compile_functions([f, g], {"f": {"x"}, "g": {"x", "v"}}, name="mylib")
    out = lib.call("f", T, {"x": X, "p": P}, threads=2)      # {"y": (T, nnz_y) array, ...}

``compile_functions(functions, per_frame_inputs, name, opt_level=None, march=None,
cache_dir=None, cc=None) -> CompiledLibrary``

* ``functions``: ``casadi.Function`` objects evaluating ONE frame (SX functions are the ones
  tested; MX ones work if CasADi can generate them without external calls). Names must be C
  identifiers, distinct; their inputs and outputs are named (``f.name_in()``).
* ``per_frame_inputs[fname]``: the names of the inputs of ``fname`` given once per frame; every
  other input is a constant of the whole batch (a function missing from the mapping has only
  constant inputs).
* ``name``: the library name (a C identifier; prefixes its symbols and files).
* ``opt_level`` (default 3) and ``march`` (e.g. ``"native"``; default none) pick the gcc flags;
  ``cc`` the compiler (default ``$CC`` or ``gcc``; it may carry arguments, ``"ccache gcc"``);
  ``cache_dir`` the cache (below).

``CompiledLibrary.call(fname, T, inputs, threads=1, dense=False, outputs=None,
unit_quaternions=None) -> dict[str, np.ndarray]``

* ``inputs[name]``: a per-frame input as an array of ``T × nnz`` values, frame first (shape
  ``(T, nnz)`` or any ``(T, ...)`` whose trailing size is ``nnz``), a constant as ``nnz``
  values (any shape of that size). ``nnz`` is the number of structural nonzeros of the input,
  i.e. ``rows × cols`` for the usual dense inputs; the values of one frame are in CasADi's
  column-major order. Every input must be given (one :class:`~gidsym.errors.InputError`
  lists the missing, unknown or mis-shaped ones). C-contiguous float64 arrays are passed
  without a copy; anything else is converted (a copy).
* Result: ``{output name: (T, nnz_out) float64 array}``, each row the output's **structural
  nonzeros in CasADi's compressed-column order** (for a dense output: all ``rows × cols``
  entries, column-major). With ``dense=True`` sparse outputs are scattered into
  ``(T, rows * cols)`` column-major arrays with zeros elsewhere. ``outputs``: compute only
  those (others are skipped by the generated code, which still evaluates the shared
  expressions). ``lib.sparsity_out(fname, oname)`` gives the ``casadi.Sparsity``;
  ``lib.ports(fname)`` the :class:`~gidsym.codegen.emit.Port` descriptions.
* ``threads``: frames split in ``threads`` contiguous blocks run concurrently (POSIX threads,
  GIL released); results are bitwise identical to one thread. It is an upper bound: a thread
  is started per 1024 frames at most (``lib.last_threads`` says how many ran).
* ``unit_quaternions``: the name of a per-frame input made of quaternions (groups of 4); the
  C code checks ``| |q| − 1 | ≤ gidsym.backends.batch.QUAT_NORM_TOL`` block by block while evaluating
  and an :class:`InputError` names the first frame that fails (NaN quaternions pass).

Outputs are fresh arrays; :meth:`CompiledLibrary.call_arrays` is the zero-allocation form (the
caller passes the output arrays).

Building and caching: sources are written by :mod:`gidsym.codegen.emit`, compiled with
``-std=c99 -O<level> -fPIC`` (one ``gcc -c`` per translation unit, in parallel) and linked
into ``lib<name>.so``. The library is cached under the SHA-256 of (sources, flags, compiler
identity and version, CPU flags when ``march="native"``) in ``$GIDSYM_CACHE_DIR`` or the user
cache directory (``$XDG_CACHE_HOME/gidsym``, ``~/.cache/gidsym``). A build happens in a
temporary folder renamed into place (readers never see half a library) under an exclusive
lock file, so several processes building the same sources at once give one good library. A
cache folder missing its library (or whose library does not load) is a cache miss: it is
rebuilt and replaced under the lock. A missing compiler, a failing build or a compiler that
exits 0 without writing the library raises :class:`~gidsym.errors.CompilerError` saying what
to install, with the compiler's own message.
"""

from __future__ import annotations

import contextlib
import ctypes
import hashlib
import json
import os
import shlex
import shutil
import subprocess
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Iterator, List, Mapping, Optional, Sequence, Set, Tuple, Union

import casadi as ca
import numpy as np

from ..backends.batch import QUAT_NORM_TOL as _QUAT_NORM_TOL
from ..errors import CompilerError, InputError
from .._fs import write_atomic
from ..codegen import emit as c_emit
from ..codegen.emit import Kernel, Port

#: Bumped when the layout of the cache or of the built library changes.
CACHE_FORMAT = 1
ENV_CACHE_DIR = "GIDSYM_CACHE_DIR"
DEFAULT_OPT_LEVEL = 3

INSTALL_HINT = (
    "gidsym compiles generated C with gcc: install it (Debian/Ubuntu: sudo apt-get install gcc; "
    "Fedora/RHEL: sudo dnf install gcc; Alpine: apk add build-base; macOS: xcode-select --install) "
    "or point the CC environment variable at a C99 compiler"
)


# -- where, with what -------------------------------------------------------------------------------


def cache_root(cache_dir: Union[str, Path, None] = None) -> Path:
    """The cache folder: ``cache_dir``, else ``$GIDSYM_CACHE_DIR``, else the user cache."""
    if cache_dir is not None:
        return Path(cache_dir)
    env = os.environ.get(ENV_CACHE_DIR)
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "gidsym"


@dataclass(frozen=True)
class Compiler:
    path: str
    version: str
    args: Tuple[str, ...] = ()  # arguments given with it (CC="gcc -m64")

    @property
    def command(self) -> List[str]:
        """The compiler's command line before the build's own arguments."""
        return [self.path, *self.args]


_COMPILERS: Dict[Tuple[str, Tuple[str, ...], float], Compiler] = {}


def find_compiler(cc: Optional[str] = None) -> Compiler:
    """The C compiler ``cc`` (default ``$CC``, else ``gcc``) and its version text; raises
    :class:`CompilerError` with installation advice when it cannot be run. Like ``make``,
    ``cc``/``$CC`` may carry arguments (``"ccache gcc"``, ``"gcc -m64"``: split as a shell would)."""
    name = cc or os.environ.get("CC") or "gcc"
    try:
        words = shlex.split(name)
    except ValueError as e:
        raise CompilerError(f"C compiler {name!r}: cannot split it into words ({e}). {INSTALL_HINT}") from None
    if not words:
        raise CompilerError(f"C compiler {name!r}: empty. {INSTALL_HINT}")
    path = shutil.which(words[0])
    if path is None:
        raise CompilerError(f"C compiler {words[0]!r} not found (CC={os.environ.get('CC', '<unset>')}). {INSTALL_HINT}")
    args = tuple(words[1:])
    try:
        mtime = os.stat(path).st_mtime
    except OSError:
        mtime = 0.0
    key = (path, args, mtime)
    if key not in _COMPILERS:
        try:
            res = subprocess.run([path, *args, "--version"], capture_output=True, text=True, timeout=60)
        except OSError as e:
            raise CompilerError(f"C compiler {path!r} cannot be run ({e}). {INSTALL_HINT}") from None
        if res.returncode != 0:
            raise CompilerError(
                f"C compiler {' '.join([path, *args])!r} failed on --version (exit {res.returncode}): "
                f"{(res.stderr or res.stdout).strip()[-2000:]}. {INSTALL_HINT}"
            )
        _COMPILERS[key] = Compiler(path, res.stdout.strip(), args)
    return _COMPILERS[key]


def _cpu_identity() -> str:
    """What ``-march=native`` depends on: the CPU model and its feature flags."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        import platform

        return platform.machine() + " " + platform.processor()
    keep = []
    for line in text.splitlines():
        k = line.split(":", 1)[0].strip()
        if k in ("model name", "flags", "Features", "CPU part") and line not in keep:
            keep.append(line)
    return "\n".join(keep)


@dataclass(frozen=True)
class BuildOptions:
    """gcc options: ``opt_level`` 0-3 (``-O``), ``march`` (``-march=``, e.g. ``"native"``)."""

    opt_level: int = DEFAULT_OPT_LEVEL
    march: Optional[str] = None

    def __post_init__(self) -> None:
        if self.opt_level not in (0, 1, 2, 3):
            raise ValueError(f"opt_level {self.opt_level!r}: expected 0, 1, 2 or 3")
        if self.march is not None and not (isinstance(self.march, str) and self.march.replace("-", "").replace("_", "").isalnum()):
            raise ValueError(f"march {self.march!r}: expected a gcc -march value such as 'native'")

    def cflags(self) -> List[str]:
        # -std=c99 also keeps gcc from contracting a*b+c into FMAs (ISO mode): the compiled
        # code rounds like CasADi's virtual machine. -fno-math-errno only lets sqrt inline.
        flags = ["-std=c99", f"-O{self.opt_level}", "-fPIC", "-pthread", "-fno-math-errno"]
        if self.march:
            # -fno-tree-slp-vectorize: with -march, gcc 12's SLP vectoriser pairs operations of
            # the scalar whole-chain code into fmaddsub-like instructions that round differently
            # (1 ulp in F_scs); without it every build and every path rounds alike (bitwise).
            flags += [f"-march={self.march}", "-fno-tree-slp-vectorize"]
        return flags

    def ldflags(self) -> List[str]:
        # -Bsymbolic: calls inside the library bind to its own functions, even if another
        # loaded library exports the same names (two chains both named "leg").
        return ["-shared", "-pthread", "-Wl,-Bsymbolic"]


# -- the cache ------------------------------------------------------------------------------------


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


def _run_compiler(cmd: List[str], cwd: Path, what: str) -> None:
    try:
        res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    except OSError as e:
        raise CompilerError(f"C compiler {cmd[0]!r} cannot be run ({e}). {INSTALL_HINT}") from None
    if res.returncode != 0:
        log = (res.stderr + res.stdout).strip()
        if len(log) > 6000:
            log = log[:3000] + "\n[...]\n" + log[-3000:]
        raise CompilerError(
            f"compiling {what} failed (exit {res.returncode}):\n  {' '.join(cmd)}\n(in {cwd})\n"
            f"compiler output:\n{log}\nIf the compiler itself is broken: {INSTALL_HINT}"
        )


@dataclass
class BuiltLibrary:
    """A built library in the cache: its folder, the ``.so`` and the manifest."""

    folder: Path
    library: Path
    manifest: Dict[str, object]
    seconds: float = 0.0  # build time (0 when it came from the cache)
    cached: bool = True


def build_library(
    sources: Mapping[str, str],
    name: str,
    units: Sequence[str],
    manifest: Mapping[str, object],
    options: BuildOptions = BuildOptions(),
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
    parts: List[str] = [f"format {CACHE_FORMAT}", name, comp.path, " ".join(comp.args), comp.version,
                        " ".join(options.cflags()), " ".join(options.ldflags()), " ".join(units)]
    if options.march == "native":
        parts.append(_cpu_identity())
    for p in parts:
        h.update(p.encode() + b"\0")
    for fname in sorted(sources):
        h.update(fname.encode() + b"\0" + sources[fname].encode() + b"\0")
    key = h.hexdigest()
    root = cache_root(cache_dir)
    folder = root / "lib" / key
    lib = folder / f"lib{name}.so"
    if not force:
        man = _complete(folder, lib)
        if man is not None:
            return BuiltLibrary(folder, lib, man)
    with _locked(root / "locks" / f"{key}.lock"):
        if not force:
            man = _complete(folder, lib)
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
                list(ex.map(lambda c: _run_compiler(c, tmp, f"{c[-3]} ({name})"), cmds))
            link = [*comp.command, *options.ldflags(), *cflags, "-o", lib.name, *[u[:-2] + ".o" for u in units], "-lm"]
            _run_compiler(link, tmp, f"lib{name}.so")
            if not (tmp / lib.name).is_file():
                raise CompilerError(
                    f"C compiler {comp.path!r} exited 0 but wrote no library lib{name}.so:\n  {' '.join(link)}\n"
                    f"(in {tmp}); is it a C compiler? {INSTALL_HINT}"
                )
            full = dict(manifest, name=name, key=key, compiler=" ".join(comp.command), compiler_version=comp.version.splitlines()[0],
                        cflags=cflags, ldflags=options.ldflags(), build_seconds=round(time.perf_counter() - t0, 3))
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
                if _complete(folder, lib) is None:  # not a concurrent identical build (no flock)
                    raise
                shutil.rmtree(tmp, ignore_errors=True)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        return BuiltLibrary(folder, lib, full, seconds=time.perf_counter() - t0, cached=False)


def _complete(folder: Path, lib: Path) -> Optional[Dict[str, object]]:
    """The manifest of a complete cache folder (manifest and library present), else None."""
    try:
        if not lib.is_file():
            return None
        man = json.loads((folder / "manifest.json").read_text())
    except (OSError, ValueError):
        return None
    return man if isinstance(man, dict) else None


def build_and_load(
    sources: Mapping[str, str],
    name: str,
    units: Sequence[str],
    manifest: Mapping[str, object],
    options: BuildOptions = BuildOptions(),
    cache_dir: Union[str, Path, None] = None,
    cc: Optional[str] = None,
) -> "CompiledLibrary":
    """:func:`build_library` then :func:`load`; a cached library that fails to load (a
    truncated or foreign file) is a cache miss: it is rebuilt once."""
    built = build_library(sources, name, units, manifest, options, cache_dir, cc)
    try:
        return load(built)
    except OSError:
        if not built.cached:
            raise
    return load(build_library(sources, name, units, manifest, options, cache_dir, cc, force=True))


def recipe_lookup(recipe: str, cache_dir: Union[str, Path, None] = None) -> Optional[BuiltLibrary]:
    """The library recorded for ``recipe`` (a text naming everything the sources are a
    function of), if it is still in the cache: lets a fresh process skip generating them."""
    root = cache_root(cache_dir)
    path = root / "recipes" / (hashlib.sha256(recipe.encode()).hexdigest() + ".json")
    try:
        rec = json.loads(path.read_text())
        folder = root / "lib" / rec["key"]
        lib = folder / rec["library"]
        if lib.is_file():
            return BuiltLibrary(folder, lib, json.loads((folder / "manifest.json").read_text()))
    except (OSError, ValueError, KeyError):
        return None
    return None


def recipe_record(recipe: str, built: BuiltLibrary, cache_dir: Union[str, Path, None] = None) -> None:
    root = cache_root(cache_dir)
    path = root / "recipes" / (hashlib.sha256(recipe.encode()).hexdigest() + ".json")
    write_atomic(path, json.dumps({"key": built.folder.name, "library": built.library.name}))


# -- the loaded library ---------------------------------------------------------------------------


def _port_json(p: Port) -> Dict[str, object]:
    return {"name": p.name, "rows": p.rows, "cols": p.cols, "nnz": p.nnz, "per_frame": p.per_frame,
            "frame": p.frame, "unit": p.unit, "description": p.description}


def kernels_manifest(kernels: Sequence[Kernel]) -> Dict[str, object]:
    """What :class:`CompiledLibrary` needs to call the functions without CasADi objects."""
    out = []
    for k in kernels:
        sparsity = {}
        for i, p in enumerate(k.outputs):
            if not p.dense:
                s = k.function.sparsity_out(i)
                sparsity[p.name] = {"colind": list(s.colind()), "row": list(s.row())}
        out.append({"name": k.name, "inputs": [_port_json(p) for p in k.inputs],
                    "outputs": [_port_json(p) for p in k.outputs], "sparsity_out": sparsity})
    return {"functions": out}


_c_ptrs = ctypes.c_void_p


@dataclass
class _Fn:
    index: int
    name: str
    inputs: Tuple[Port, ...]
    outputs: Tuple[Port, ...]
    sparsity: Dict[str, Dict[str, List[int]]]


class CompiledLibrary:
    """A loaded batch library (see the module docstring for :meth:`call`)."""

    def __init__(self, built: BuiltLibrary) -> None:
        self.built = built
        self.path = built.library
        man = built.manifest
        self.name = str(man["name"])
        self._fns: Dict[str, _Fn] = {}
        for i, f in enumerate(man["functions"]):  # type: ignore[arg-type]
            ports = lambda lst: tuple(Port(**p) for p in lst)  # noqa: E731
            self._fns[f["name"]] = _Fn(i, f["name"], ports(f["inputs"]), ports(f["outputs"]), f["sparsity_out"])
        self._lib = ctypes.CDLL(str(self.path))
        run = getattr(self._lib, f"{self.name}_run")
        run.restype = ctypes.c_int
        run.argtypes = [ctypes.c_int, ctypes.c_longlong, ctypes.POINTER(_c_ptrs), ctypes.POINTER(_c_ptrs),
                        ctypes.c_int, _c_ptrs, ctypes.c_longlong, ctypes.c_double,
                        ctypes.POINTER(ctypes.c_longlong), ctypes.POINTER(ctypes.c_longlong),
                        ctypes.POINTER(ctypes.c_int)]
        self._run = run
        #: threads used by the last call (``threads`` is an upper bound: one thread per 1024 frames)
        self.last_threads = 0

    @property
    def functions(self) -> List[str]:
        return list(self._fns)

    def ports(self, fname: str) -> Tuple[Tuple[Port, ...], Tuple[Port, ...]]:
        """``(inputs, outputs)`` of function ``fname``."""
        f = self._fn(fname)
        return f.inputs, f.outputs

    def sparsity_out(self, fname: str, oname: str) -> ca.Sparsity:
        f = self._fn(fname)
        for p in f.outputs:
            if p.name == oname:
                if p.dense:
                    return ca.Sparsity.dense(p.rows, p.cols)
                s = f.sparsity[oname]
                return ca.Sparsity(p.rows, p.cols, s["colind"], s["row"])
        raise KeyError(f"function {fname!r} has no output {oname!r} (outputs: {[p.name for p in f.outputs]})")

    def _fn(self, fname: str) -> _Fn:
        try:
            return self._fns[fname]
        except KeyError:
            raise KeyError(f"library {self.name!r} has no function {fname!r} (functions: {self.functions})") from None

    def call_arrays(
        self,
        fname: str,
        T: int,
        inputs: Sequence[Optional[np.ndarray]],
        outputs: Sequence[Optional[np.ndarray]],
        threads: int = 1,
        quaternions: Optional[np.ndarray] = None,
    ) -> Tuple[int, int]:
        """Low level: ``inputs``/``outputs`` in the function's slot order, each None (zeros /
        skipped) or a C-contiguous float64 array of exactly ``T × nnz`` (per frame) or ``nnz``
        (constant) values, unchecked beyond that. ``quaternions``: an input array whose
        groups of 4 are checked. Returns ``(first bad frame or -1, number of bad quaternions)``."""
        f = self._fn(fname)
        if not isinstance(threads, (int, np.integer)) or isinstance(threads, bool) or threads < 1:
            raise ValueError(f"threads {threads!r}: expected an integer >= 1")
        if len(inputs) != len(f.inputs) or len(outputs) != len(f.outputs):
            raise ValueError(f"function {fname!r}: expected {len(f.inputs)} inputs and {len(f.outputs)} outputs")
        ptrs_in, ptrs_out = [], []
        for p, a in zip(f.inputs, inputs):
            if a is not None and (a.dtype != np.float64 or not a.flags.c_contiguous or a.size != (T * p.nnz if p.per_frame else p.nnz)):
                raise ValueError(f"function {fname!r} input {p.name!r}: expected a C-contiguous float64 array of "
                                 f"{T * p.nnz if p.per_frame else p.nnz} values")
            ptrs_in.append(None if a is None else a.ctypes.data)
        for p, a in zip(f.outputs, outputs):
            if a is not None and (a.dtype != np.float64 or not a.flags.c_contiguous or a.size != T * p.nnz
                                  or not a.flags.writeable):
                raise ValueError(f"function {fname!r} output {p.name!r}: expected a writeable C-contiguous float64 "
                                 f"array of {T * p.nnz} values")
            ptrs_out.append(None if a is None else a.ctypes.data)
        in_ptr = (_c_ptrs * max(1, len(ptrs_in)))(*ptrs_in)
        out_ptr = (_c_ptrs * max(1, len(ptrs_out)))(*ptrs_out)
        bad, n_bad, used = ctypes.c_longlong(-1), ctypes.c_longlong(0), ctypes.c_int(0)
        q_ptr, q_size = None, 0
        if quaternions is not None:
            q_size = quaternions.size // max(T, 1)
            if q_size % 4 or quaternions.size != q_size * T or not quaternions.flags.c_contiguous:
                raise ValueError("quaternions: expected a C-contiguous array of T groups of 4k values")
            q_ptr = quaternions.ctypes.data
        status = self._run(f.index, T, in_ptr, out_ptr, int(threads), q_ptr, q_size, _QUAT_NORM_TOL,
                           ctypes.byref(bad), ctypes.byref(n_bad), ctypes.byref(used))
        self.last_threads = int(used.value)
        if status == 2:
            raise MemoryError(f"{self.name}: out of memory for the work arrays")
        if status != 0:
            raise RuntimeError(f"{self.name}: function {fname!r} failed (status {status})")
        return int(bad.value), int(n_bad.value)

    def call(
        self,
        fname: str,
        T: int,
        inputs: Mapping[str, object],
        threads: int = 1,
        dense: bool = False,
        outputs: Optional[Sequence[str]] = None,
        unit_quaternions: Optional[str] = None,
    ) -> Dict[str, np.ndarray]:
        """Evaluate ``fname`` on ``T`` frames (see the module docstring)."""
        f = self._fn(fname)
        if not isinstance(T, (int, np.integer)) or isinstance(T, bool) or T < 1:
            raise InputError(f"T {T!r}: expected a number of frames >= 1")
        T = int(T)
        names = [p.name for p in f.inputs]
        missing = [n for n in names if n not in inputs]
        unknown = sorted(set(inputs) - set(names))
        if missing or unknown:
            raise InputError(
                f"function {fname!r}: "
                + (f"missing input(s) {missing}" if missing else "")
                + ("; " if missing and unknown else "")
                + (f"unknown input(s) {unknown}" if unknown else "")
                + f"; expected {names}"
            )
        arrays: List[Optional[np.ndarray]] = []
        for p in f.inputs:
            a = np.asarray(inputs[p.name])
            if a.dtype.kind not in "iuf":
                raise InputError(f"function {fname!r} input {p.name!r}: expected a float array, got dtype {a.dtype}")
            a = np.ascontiguousarray(a, dtype=np.float64)
            if p.per_frame:
                if a.ndim < 1 or a.shape[0] != T or a.size != T * p.nnz:
                    raise InputError(
                        f"function {fname!r} input {p.name!r}: expected {T} frames of {p.nnz} values "
                        f"(shape ({T}, {p.nnz}) or ({T}, ...)), got shape {a.shape}"
                    )
            elif a.size != p.nnz:
                raise InputError(
                    f"function {fname!r} input {p.name!r} (constant): expected {p.nnz} values, got shape {a.shape}"
                )
            arrays.append(a)
        want = [p.name for p in f.outputs] if outputs is None else list(outputs)
        bad_out = sorted(set(want) - {p.name for p in f.outputs})
        if bad_out:
            raise InputError(f"function {fname!r}: unknown output(s) {bad_out}; outputs are {[p.name for p in f.outputs]}")
        outs = [np.empty((T, p.nnz)) if p.name in want else None for p in f.outputs]
        q = None
        if unit_quaternions is not None:
            if unit_quaternions not in names or not f.inputs[names.index(unit_quaternions)].per_frame:
                raise InputError(f"unit_quaternions {unit_quaternions!r}: expected a per-frame input of {fname!r}")
            q = arrays[names.index(unit_quaternions)]
        bad, n_bad = self.call_arrays(fname, T, arrays, outs, threads, q)
        if bad >= 0:
            raise InputError(
                f"function {fname!r} input {unit_quaternions!r}, frame {bad}: a quaternion is not of unit norm "
                f"(| |q| - 1 | > {_tol()}); {n_bad} such quaternions in all"
            )
        result: Dict[str, np.ndarray] = {}
        for p, a in zip(f.outputs, outs):
            if a is None:
                continue
            if dense and not p.dense:
                full = np.zeros((T, p.rows * p.cols))
                s = f.sparsity[p.name]
                idx = [r + p.rows * c for c in range(p.cols) for r in s["row"][s["colind"][c]:s["colind"][c + 1]]]
                full[:, idx] = a
                a = full
            result[p.name] = a
        return result


def _tol() -> float:
    return _QUAT_NORM_TOL


_LOADED: Dict[Path, CompiledLibrary] = {}


def load(built: BuiltLibrary) -> CompiledLibrary:
    """Load a built library once per process."""
    if built.library not in _LOADED:
        _LOADED[built.library] = CompiledLibrary(built)
    return _LOADED[built.library]


def library_units(kernels: Sequence[Kernel], name: str, origin: str, files: Dict[str, str],
                  lanes: bool = False) -> Tuple[Dict[str, str], List[str]]:
    """Add ``NAME_threads.c`` to library sources; return them with their translation units.
    ``lanes``: the sources include ``NAME_lanes.c`` (see :mod:`gidsym.codegen.simd`)."""
    files = dict(files)
    files[f"{name}_threads.c"] = c_emit.threads_source(kernels, name, origin, lanes=lanes)
    return files, [f for f in sorted(files) if f.endswith(".c")]


def compile_functions(
    functions: Sequence[ca.Function],
    per_frame_inputs: Mapping[str, Set[str]],
    name: str,
    opt_level: Optional[int] = None,
    march: Optional[str] = None,
    cache_dir: Union[str, Path, None] = None,
    cc: Optional[str] = None,
) -> CompiledLibrary:
    """Compile per-frame CasADi functions into one batch library (see the module docstring)."""
    functions = list(functions)
    fnames = [str(f.name()) for f in functions]
    extra = sorted(set(per_frame_inputs) - set(fnames))
    if extra:
        raise ValueError(f"per_frame_inputs names unknown function(s) {extra} (functions: {fnames})")
    kernels = [c_emit.make_kernel(f, per_frame_inputs.get(f.name(), set())) for f in functions]
    c_emit.check_identifier("library name", name)
    origin = f"CasADi functions {', '.join(fnames)} (code sha256 {c_emit.source_hash(functions)})"
    files = c_emit.library_sources(kernels, name, origin, split=True)
    files, units = library_units(kernels, name, origin, files)
    options = BuildOptions(DEFAULT_OPT_LEVEL if opt_level is None else opt_level, march)
    return build_and_load(files, name, units, kernels_manifest(kernels), options, cache_dir, cc)
