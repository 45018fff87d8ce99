"""The loaded batch library: ctypes bindings of a built library and the calls over batches.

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
  ``lib.ports(fname)`` the :class:`~gidsym.codegen.library.Port` descriptions.
* ``threads``: frames split in ``threads`` contiguous blocks run concurrently (POSIX threads
  of the library's ``NAME_run``, GIL released); results are bitwise identical to one thread.
  It is an upper bound: a thread is started per 1024 frames at most (``lib.last_threads``
  says how many ran). The split is decided in C only (``NAME_threads.c``, also for
  :meth:`CompiledLibrary.run_blocked`).
* ``unit_quaternions``: the name of a per-frame input made of quaternions (groups of 4); the
  C code checks ``| |q| − 1 | ≤ gidsym.backends.batch.QUAT_NORM_TOL`` block by block while
  evaluating and an :class:`InputError` names the first frame that fails (NaN quaternions pass).

Outputs are fresh arrays; :meth:`CompiledLibrary.call_arrays` is the zero-allocation form (the
caller passes the output arrays). :func:`functions_manifest` is what the cache stores beside a
library for this module to call it without CasADi objects (ports with their shapes, sparsity
patterns); :func:`load` loads a library once per process and :func:`load_or_rebuild` is the
one place a cached library that does not load is rebuilt (once; one just built that does not
load is a :class:`~gidsym.errors.CompilerError`).
"""

from __future__ import annotations

import array
import ctypes
import logging
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, List, Mapping, Optional, Sequence, Tuple

import casadi as ca
import numpy as np

from ..backends.batch import QUAT_NORM_TOL as _QUAT_NORM_TOL
from ..backends.batch import check_threads
from ..codegen.library import CFunction, Port
from ..core.signature import Slot
from ..errors import CompilerError, InputError
from .cache import BuiltLibrary
from .toolchain import INSTALL_HINT

log = logging.getLogger("gidsym.cache")


def _port_json(p: Port) -> Dict[str, object]:
    s = p.slot
    return {"name": s.name, "rows": p.rows, "cols": p.cols, "nnz": p.nnz, "per_frame": s.per_frame,
            "per_segment": s.per_segment, "group": s.group, "frame": s.frame, "unit": s.unit,
            "description": s.description, "load": s.load}


def _port(d: Mapping[str, object]) -> Port:
    slot = Slot(str(d["name"]), int(d["rows"]), bool(d["per_segment"]), bool(d["per_frame"]),  # type: ignore[call-overload]
                str(d["group"]), str(d["frame"]), str(d["unit"]), str(d["description"]),
                None if d["load"] is None else str(d["load"]))
    return Port(slot, int(d["rows"]), int(d["cols"]), int(d["nnz"]))  # type: ignore[call-overload]


def functions_manifest(functions: Sequence[CFunction], lanes: bool = False) -> Dict[str, object]:
    """What :class:`CompiledLibrary` needs to call the functions without CasADi objects: per
    function its name, its ports (slot, shape) and the sparsity of its sparse outputs; ``lanes``:
    the library has the lane drivers of :mod:`gidsym.codegen.simd` (``NAME_lanes.c``)."""
    out = []
    for fn in functions:
        sparsity = {}
        for i, p in enumerate(fn.outputs):
            if not p.dense:
                s = fn.function.sparsity_out(i)
                sparsity[p.name] = {"colind": list(s.colind()), "row": list(s.row())}
        out.append({"name": fn.name, "inputs": [_port_json(p) for p in fn.inputs],
                    "outputs": [_port_json(p) for p in fn.outputs], "sparsity_out": sparsity})
    return {"functions": out, "lanes": lanes}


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
        self._fns: Dict[str, _Fn] = {}
        try:
            self.name = str(man["name"])
            functions = man["functions"]
            if not isinstance(functions, list) or not functions:
                raise TypeError("'functions' is not a list of functions")
            for i, f in enumerate(functions):
                self._fns[str(f["name"])] = _Fn(i, str(f["name"]), tuple(_port(p) for p in f["inputs"]),
                                                tuple(_port(p) for p in f["outputs"]), dict(f["sparsity_out"]))
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise LibraryDamaged(f"{built.folder / 'manifest.json'}: not a manifest of this library ({e!r})") from None
        if man.get("lanes"):
            check_lanes_isa()
        self._lib = ctypes.CDLL(str(self.path))
        try:
            run = getattr(self._lib, f"{self.name}_run")
            packed = getattr(self._lib, f"{self.name}_run_packed")
        except AttributeError:
            _unload(self._lib)
            raise LibraryDamaged(f"{self.path} has no function {self.name}_run (another library?)") from None
        run.restype = ctypes.c_int
        run.argtypes = [ctypes.c_int, ctypes.c_longlong, ctypes.POINTER(_c_ptrs), ctypes.POINTER(_c_ptrs),
                        ctypes.c_int, ctypes.c_int, _c_ptrs, ctypes.c_longlong, ctypes.c_double,
                        ctypes.POINTER(ctypes.c_longlong), ctypes.POINTER(ctypes.c_longlong),
                        ctypes.POINTER(ctypes.c_int)]
        self._run = run
        packed.restype = ctypes.c_int
        packed.argtypes = [ctypes.c_void_p, ctypes.c_double]
        self._run_packed = packed
        lanes = getattr(self._lib, f"{self.name}_lanes", None) if man.get("lanes") else None
        if lanes is not None:
            lanes.restype = ctypes.c_int
            lanes.argtypes = []
        #: frames per vector of the library's lane drivers (1: none, one frame at a time)
        self.lanes = max(1, int(lanes())) if lanes is not None else 1
        blocked = getattr(self._lib, f"{self.name}_run_blocked", None) if lanes is not None else None
        if blocked is not None:
            blocked.restype = ctypes.c_int
            blocked.argtypes = [ctypes.c_int, ctypes.c_longlong, ctypes.POINTER(_c_ptrs), ctypes.POINTER(_c_ptrs),
                                ctypes.c_int, ctypes.POINTER(ctypes.c_int)]
        self._run_blocked = blocked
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
        stream: bool = False,
    ) -> Tuple[int, int]:
        """Low level: ``inputs``/``outputs`` in the function's slot order, each None (zeros /
        skipped) or a C-contiguous float64 array of exactly ``T × nnz`` (per frame) or ``nnz``
        (constant) values, unchecked beyond that. ``quaternions``: an input array whose
        groups of 4 are checked. ``stream``: the outputs are fresh arrays, written with stores
        that bypass the cache where the library's lane drivers can. Returns ``(first bad frame
        or -1, number of bad quaternions)``."""
        f = self._fn(fname)
        check_threads(threads)
        if len(inputs) != len(f.inputs) or len(outputs) != len(f.outputs):
            raise ValueError(f"function {fname!r}: expected {len(f.inputs)} inputs and {len(f.outputs)} outputs")
        ptrs_in, ptrs_out = [], []
        for p, a in zip(f.inputs, inputs):
            size = T * p.nnz if p.per_frame else p.nnz
            if a is not None and (a.dtype != np.float64 or not a.flags.c_contiguous or a.size != size):
                raise ValueError(f"function {fname!r} input {p.name!r}: expected a C-contiguous float64 array of "
                                 f"{size} values")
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
        # an upper bound: more threads than frames never run (and a C int holds the count)
        status = self._run(f.index, T, in_ptr, out_ptr, min(int(threads), max(T, 1)), int(bool(stream)), q_ptr, q_size,
                           _QUAT_NORM_TOL,
                           ctypes.byref(bad), ctypes.byref(n_bad), ctypes.byref(used))
        self.last_threads = int(used.value)
        if status == 2:
            raise MemoryError(f"{self.name}: out of memory for the work arrays")
        if status != 0:
            raise RuntimeError(f"{self.name}: function {fname!r} failed (status {status})")
        return int(bad.value), int(n_bad.value)

    def function_index(self, fname: str) -> int:
        """The number of function ``fname`` in ``NAME_run``'s table."""
        return self._fn(fname).index

    def packed_args(self, fn: int, T: int, inputs: Sequence[int], outputs: Sequence[int], threads: int,
                    stream: bool, q_ptr: int, q_size: int) -> "array.array[int]":
        """Lowest level: the argument block of ``NAME_run_packed`` (one ``NAME_run`` call), for
        :meth:`run_packed` (the fast paths of :mod:`gidsym.compiled.calls`). ``inputs``,
        ``outputs``: data addresses in slot order, unchecked; ``q_ptr`` the quaternions checked
        (``q_size`` values per frame, 0: none)."""
        return array.array("q", [fn, T, threads, int(stream), q_ptr, q_size, len(inputs), len(outputs), -1, 0, 0,
                                 *inputs, *outputs])

    def run_packed(self, block: "array.array[int]", address: int) -> int:
        """Run ``NAME_run_packed`` on a :meth:`packed_args` block (``address``: its data,
        ``block.buffer_info()[0]``); the first frame with a bad quaternion, or -1."""
        status = self._run_packed(address, _QUAT_NORM_TOL)
        if status:
            self._status_error(status, self.functions[block[0]])
        self.last_threads = block[10]
        return block[8]

    def _status_error(self, status: int, fname: str) -> None:
        if status == -1:
            raise ValueError(f"{self.name}: bad function number or too many arrays for {fname!r}")
        if status == 2:
            raise MemoryError(f"{self.name}: out of memory for the work arrays")
        raise RuntimeError(f"{self.name}: function {fname!r} failed (status {status})")

    def run_blocked(self, scs: bool, frames: int, inputs: Sequence[np.ndarray], outputs: Sequence[np.ndarray],
                    threads: int = 1) -> None:
        """Low level: a model library's lane drivers over the blocked layout
        (:mod:`gidsym.compiled.blocked`), ``frames`` (a multiple of :attr:`lanes`) padded frames,
        ``inputs`` in slot order, ``outputs`` F, M (and F_scs, M_scs when ``scs``), each a
        C-contiguous float64 array, unchecked. Blocks are split over ``threads`` threads by the
        library's own runner, as :meth:`call_arrays` splits frames; :class:`RuntimeError` when
        this library has no blocked drivers."""
        check_threads(threads)
        if self._run_blocked is None:
            raise RuntimeError(f"{self.name}: the blocked kernels are not in this build")
        ptr_in = (_c_ptrs * max(1, len(inputs)))(*[a.ctypes.data for a in inputs])
        ptr_out = (_c_ptrs * 4)(*([a.ctypes.data for a in outputs] + [None] * (4 - len(outputs))))
        used = ctypes.c_int(0)
        status = self._run_blocked(int(scs), frames, ptr_in, ptr_out, min(int(threads), max(frames, 1)),
                                   ctypes.byref(used))
        self.last_threads = int(used.value)
        if status == 2:
            raise MemoryError(f"{self.name}: out of memory for the work arrays")
        if status != 0:
            raise RuntimeError(f"{self.name}: the blocked kernels are not in this build")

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
        for p, o in zip(f.outputs, outs):
            if o is None:
                continue
            if dense and not p.dense:
                full = np.zeros((T, p.rows * p.cols))
                s = f.sparsity[p.name]
                idx = [r + p.rows * c for c in range(p.cols) for r in s["row"][s["colind"][c]:s["colind"][c + 1]]]
                full[:, idx] = o
                result[p.name] = full
            else:
                result[p.name] = o
        return result


#: Values of the environment variable ``GIDSYM_LANES_ISA`` read by the default build's lane
#: drivers at their first call (gidsym.codegen.simd.lanes_sources): unset, empty or ``auto``
#: (the widest variant the CPU supports: AVX2 where it has it) or ``baseline`` (SSE2 on x86-64).
LANES_ISA_VALUES = ("", "auto", "baseline")


def check_lanes_isa() -> None:
    """:class:`~gidsym.errors.InputError` when ``GIDSYM_LANES_ISA`` has a value the C code would
    not understand (it would take it as ``auto``: not silently)."""
    value = os.environ.get("GIDSYM_LANES_ISA")
    if value is not None and value not in LANES_ISA_VALUES:
        raise InputError(f"environment variable GIDSYM_LANES_ISA={value!r}: expected 'auto' (or unset: AVX2 lanes "
                         "where the CPU has them) or 'baseline' (SSE2 lanes on x86-64)")


def _tol() -> float:
    return _QUAT_NORM_TOL


class LibraryDamaged(Exception):
    """A library or its manifest is not what :class:`CompiledLibrary` expects (a cache miss)."""


def _unload(lib: ctypes.CDLL) -> None:
    """dlclose a library that will not be used: a rebuilt file at the same path is then
    loaded afresh (dlopen reuses a loaded library of the same path)."""
    try:
        import _ctypes

        _ctypes.dlclose(lib._handle)
    except (ImportError, AttributeError, OSError):  # pragma: no cover - not POSIX
        pass


_LOADED: Dict[Path, CompiledLibrary] = {}


def load(built: BuiltLibrary) -> CompiledLibrary:
    """Load a built library once per process."""
    if built.library not in _LOADED:
        _LOADED[built.library] = CompiledLibrary(built)
    return _LOADED[built.library]


def load_or_rebuild(build: Callable[[bool], BuiltLibrary]) -> CompiledLibrary:
    """:func:`load` the library ``build(force=False)`` gives; a cached library that fails to
    load (a file or manifest damaged in a way its checksums did not show) is a cache miss:
    ``build(force=True)`` rebuilds it, once, with a warning. A library just built that does not
    load raises :class:`~gidsym.errors.CompilerError` naming the compiler and the file."""
    built = build(False)
    try:
        return load(built)
    except (OSError, LibraryDamaged) as e:
        if not built.cached:
            raise _not_loadable(built, e) from None
        log.warning("gidsym cache: %s does not load (%s): rebuilding it", built.library, e)
    built = build(True)
    try:
        return load(built)
    except (OSError, LibraryDamaged) as e:
        raise _not_loadable(built, e) from None


def _not_loadable(built: BuiltLibrary, err: Exception) -> CompilerError:
    compiler = built.manifest.get("compiler", "?")
    return CompilerError(
        f"the library {str(built.library)!r} that C compiler {compiler!r} just built does not load ({err}); "
        f"is it a C compiler for this machine (CC={os.environ.get('CC', '<unset>')})? {INSTALL_HINT}"
    )
