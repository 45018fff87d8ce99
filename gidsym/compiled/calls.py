"""Cheap calls of a compiled solver: the plain call's fast path and the bound call.

.. code-block:: python

    out = solver(**arrays)             # T = 1: a few microseconds when the arrays are ready
    call = solver.bind(**arrays)       # validates once, binds the arrays
    for t in frames:
        arrays["q"][...] = ...         # update the bound input arrays IN PLACE
        call()                         # evaluates on them: call.out["F"], call.out["M"]

*Fast path* (:meth:`CallSpec.ready`): when every per-frame input is already what the C code
reads (an exact ``numpy.ndarray``, float64, C-contiguous, aligned, of the expected trailing
shape, all with the same ``T >= 1`` frames), no BSP override is given (``mass``, ``com``,
``inertia``) and ``gravity`` is 3 finite numbers, the solver skips
:func:`gidsym.backends.batch.prepare` (whose checks cost ~100 µs per call): the swing-phase cop
rule and the quaternion check run in C as for every call, and a bad quaternion raises the batch
interface's own message. With ``out=`` the fast paths (both) write into the given arrays when
each is an exact writeable C-contiguous aligned float64 ``numpy.ndarray`` of shape ``(T, n,
3)`` whose bytes overlap no other output's, no per-frame input's and not gravity's
(:meth:`CallSpec.outputs`; in C, ``NAME_run_objects``); through the validating path such a
call cost ~210 µs for the lower limb, ~290 µs for the full body, more than a fresh call up to
~20000 frames (benchmarks/RESULTS.md). Anything else takes the validating path (same errors as
before).

*C object path* (:meth:`CallSpec.call`, tried first): the same checks made in C. The per-frame
arrays go to ``NAME_run_objects`` as one tuple of the numpy array objects themselves (and one
tuple of gravity and the fresh outputs), and the C code reads each array's type, dtype
descriptor, dimensions, flags and data pointer from the array object at byte offsets probed at
import (:data:`LAYOUT`, :data:`TUPLE_LAYOUT`: checked against what numpy reports on arrays of
several kinds, contiguous or not, aligned or not, other dtypes, a subclass; when anything does
not read back, the path is off). It accepts only exact ``numpy.ndarray`` objects whose dtype
is numpy's own float64 descriptor; for anything else it runs nothing and steps aside, and the
Python fast path or the validating path takes the call. It makes the single-frame plain call
about 3x cheaper than the Python fast path (one foreign call with five arguments instead of
per-array checks in Python: benchmarks/RESULTS.md).

*Bound call* (:class:`BoundCall`, ``solver.bind(**arrays)``): the arrays are validated by the
batch interface once; the call then evaluates on the very same arrays (zero copy), with the
quaternion check and the NaN semantics of the plain call. Its contract:

* the per-frame input arrays are read IN PLACE at every call: update their values, never
  rebind them (``arrays["q"] = new`` is not seen: the call keeps reading the bound array), and
  each must be a C-contiguous aligned float64 ``numpy.ndarray`` (else :meth:`Solver.bind
  <gidsym.compiled.solver.Solver.bind>` raises :class:`~gidsym.errors.InputError`: a copy would
  not see the updates);
* their dtypes must not change: ``a.dtype = ...`` (which reinterprets the bytes) is detected at
  the next call (:class:`~gidsym.errors.InputError`, nothing is read). A shape set in place
  (``a.shape = ...``) keeps the same bytes in the same C order, so the call goes on reading the
  values it bound (checking it would cost 0.7 µs per call, a third of a single-frame call:
  it is not an error). The arrays are kept alive
  by the call (deleting them is harmless; numpy refuses to ``resize`` an array with other
  references). Not checked, at each call's cost: strides set in place (deprecated by numpy 2.4)
  and ``resize(..., refcheck=False)`` (which numpy documents as unsafe for an array referenced
  elsewhere): the call would read the memory bound at ``bind``;
* ``gravity`` and the BSPs (``mass``, ``com``, ``inertia``) are taken at ``bind`` time (copied):
  to change them, bind again;
* the outputs ``call.out["F"]``, ``call.out["M"]`` (and ``"F_scs"``, ``"M_scs"`` with
  ``scs=True``) are allocated once and overwritten by every call (copy them to keep them);
  ``call.out`` is a read-only mapping and the call keeps the arrays (the C code writes into
  them: they cannot be removed, replaced or resized);
* a call is not re-entrant: one thread at a time per bound call (``threads=k`` splits the frames
  of one call in C as the plain call does).

The data pointer of an array is read from numpy's array object (:func:`data_pointer`), its
offset checked once against ``ndarray.ctypes.data``; without that (another layout), the
ordinary ``ctypes.data`` (slower) is used.
"""

from __future__ import annotations

import array
import ctypes
import operator
import struct
from types import MappingProxyType
from typing import TYPE_CHECKING, Dict, List, Mapping, Optional, Tuple

import numpy as np

from ..backends.batch import QUAT_NORM_TOL, Batch, check_quaternions, check_threads
from ..errors import InputError

if TYPE_CHECKING:  # pragma: no cover
    from .solver import Solver

#: Fewest frames for which fresh output arrays are written with stores that bypass the cache
#: (streaming stores), None: never. Off by default: on the project's machine (Linux, AMD EPYC
#: with AVX-512) they measured 2-25 % SLOWER than plain stores on fresh outputs at 1e6 frames
#: (the kernel zeroes a fresh page through the cache at first touch, and a streaming store then
#: has to evict the line); benchmarks/RESULTS.md. ``1 << 15`` turns them on for long batches.
STREAM_FRAMES: Optional[int] = None

_F8 = np.dtype(np.float64)
#: 3 floats as the bytes of a (3,) float64 array (the key of a cached gravity: exact, unlike
#: a tuple's, for which 0.0 == -0.0)
_PACK3 = struct.Struct("=3d").pack
_dtype = operator.attrgetter("dtype")
_VOID_P = ctypes.c_void_p


def _probe_offset() -> Optional[int]:
    """The byte offset of the data pointer in numpy's array object (after the Python object
    header), checked on two arrays; None when it does not match (then ``ctypes.data``)."""
    off = object.__basicsize__
    try:
        for a in (np.zeros(3), np.arange(5.0)[1:]):
            if _VOID_P.from_address(id(a) + off).value != a.ctypes.data:
                return None
    except (ValueError, OverflowError):  # pragma: no cover - exotic builds
        return None
    return off


_OFFSET = _probe_offset()
_from_address = _VOID_P.from_address

#: numpy's flags of a C-contiguous (NPY_ARRAY_C_CONTIGUOUS), aligned (NPY_ARRAY_ALIGNED) and
#: writeable (NPY_ARRAY_WRITEABLE) array
_C_CONTIGUOUS, _ALIGNED, _WRITEABLE = 0x1, 0x100, 0x400


def _probe_layout() -> Optional[Tuple[int, int, int, int, int, int]]:
    """Byte offsets of (type, data, nd, dimensions, descriptor, flags) in numpy's array object
    (numpy's ``PyArrayObject_fields`` after the Python object header), checked on arrays of
    several kinds (contiguous or not, aligned or not, another dtype, a subclass): None when any
    field does not read back as numpy reports it (then the C object path is not used)."""
    if _OFFSET is None:
        return None
    word = ctypes.sizeof(ctypes.c_void_p)
    if word != 8 or ctypes.sizeof(ctypes.c_longlong) != np.dtype(np.intp).itemsize:
        return None
    data = _OFFSET
    layout = (data - word, data, data + word, data + 2 * word, data + 5 * word, data + 6 * word)
    off_type, off_data, off_nd, off_dims, off_descr, off_flags = layout
    raw = np.zeros(8 * 9 + 1, dtype=np.uint8)
    read_only = np.zeros(3)
    read_only.flags.writeable = False
    samples: List[np.ndarray] = [np.zeros((2, 3, 4)), np.zeros((5, 3))[:, :2], np.zeros((4, 3)).T, raw[1:].view(np.float64),
               np.zeros((3, 2), dtype=np.float32), np.zeros(3).view(np.recarray), np.zeros(0), read_only]
    try:
        for a in samples:
            addr = id(a)
            ok = (_VOID_P.from_address(addr + off_type).value == id(type(a))
                  and (_VOID_P.from_address(addr + off_data).value or 0) == a.__array_interface__["data"][0]
                  and ctypes.c_int.from_address(addr + off_nd).value == a.ndim
                  and _VOID_P.from_address(addr + off_descr).value == id(a.dtype))
            dims = _VOID_P.from_address(addr + off_dims).value
            if a.ndim:
                ok = ok and dims is not None and tuple(
                    ctypes.c_longlong.from_address(dims + 8 * k).value for k in range(a.ndim)) == a.shape
            flags = ctypes.c_int.from_address(addr + off_flags).value
            ok = (ok and bool(flags & _C_CONTIGUOUS) == a.flags.c_contiguous and bool(flags & _ALIGNED) == a.flags.aligned
                  and bool(flags & _WRITEABLE) == a.flags.writeable)
            if not ok:
                return None
    except (ValueError, OverflowError, TypeError):  # pragma: no cover - exotic builds
        return None
    return layout


def _probe_tuple() -> Optional[Tuple[int, int]]:
    """Byte offsets of (size, items) in a tuple object (CPython's ``PyTupleObject``), checked;
    None when they do not read back."""
    word = ctypes.sizeof(ctypes.c_void_p)
    # the items at tuple.__basicsize__, not necessarily right after the size (CPython 3.14
    # caches the hash between them): checked by reading them back below
    size_off, items_off = object.__basicsize__, tuple.__basicsize__
    if tuple.__itemsize__ != word or items_off < size_off + word:
        return None
    try:
        for t in ((1.0, "a", None), tuple(range(300, 309)), (np.zeros(2),)):
            if ctypes.c_ssize_t.from_address(id(t) + size_off).value != len(t):
                return None
            if any(_VOID_P.from_address(id(t) + items_off + word * k).value != id(x) for k, x in enumerate(t)):
                return None
    except (ValueError, OverflowError):  # pragma: no cover - exotic builds
        return None
    return size_off, items_off


#: the layouts of numpy's array object and of a tuple (:func:`_probe_layout`,
#: :func:`_probe_tuple`); None: the C object path is off (the Python fast path remains)
LAYOUT = _probe_layout()
TUPLE_LAYOUT = _probe_tuple()


def data_pointer(a: np.ndarray) -> int:
    """The address of ``a``'s first value (an exact ``numpy.ndarray``)."""
    if _OFFSET is not None:
        return int(_VOID_P.from_address(id(a) + _OFFSET).value or 0)
    return int(a.ctypes.data)


class CallSpec:
    """What the fast path of one solver checks and passes: input names (the ``ground`` aliases
    ``cop``, ``grf``, ``grm`` included), expected trailing shapes, the chain's constant slots."""

    def __init__(self, solver: "Solver") -> None:
        chain = solver.chain
        self.solver = solver
        self.n = chain.n
        inputs = solver.signature.inputs
        self.n_in = len(inputs)
        #: accepted name -> (slot index, trailing shape) of every per-frame input
        self.frame_inputs: Dict[str, Tuple[int, Tuple[int, ...]]] = {}
        for i, s in enumerate(inputs):
            if s.per_frame:
                self.frame_inputs[s.name] = (i, (chain.n, s.rows) if s.per_segment else (s.rows,))
        self.aliases = {k: f"{k}_ground" for k in ("cop", "grf", "grm")} if "ground" in chain.loads else {}
        self.q_index = [s.name for s in inputs].index("q")
        b = chain.bsp_arrays()
        self.constants: Optional[Dict[int, np.ndarray]] = None
        if not any(np.isnan(b[k]).any() for k in ("mass", "com", "inertia")):  # no free BSP
            from ..core.spatial import sym6_from_matrix

            idx = {s.name: i for i, s in enumerate(inputs)}
            self.constants = {idx["mass"]: np.ascontiguousarray(b["mass"], dtype=np.float64),
                              idx["com"]: np.ascontiguousarray(b["com"], dtype=np.float64),
                              idx["inertia"]: np.ascontiguousarray(sym6_from_matrix(b["inertia"]), dtype=np.float64)}
        self.gravity_index = [s.name for s in inputs].index("gravity")
        self._gravity: Dict[object, Tuple[np.ndarray, int]] = {}
        #: every accepted per-frame name (aliases included) -> (slot index, trailing shape)
        self.accepted = dict(self.frame_inputs)
        self.accepted.update({k: self.frame_inputs[v] for k, v in self.aliases.items()})
        #: the input addresses with the chain's constants filled in (None: a BSP is free)
        self.template: Optional[List[int]] = None
        if self.constants is not None:
            self.template = [0] * self.n_in
            for i, c in self.constants.items():
                self.template[i] = data_pointer(c)
        self.n_frame = len(self.frame_inputs)
        #: (slot index, values per frame) of every per-frame input
        self.frame_sizes: List[Tuple[int, int]] = [(i, int(np.prod(tail))) for i, tail in self.frame_inputs.values()]
        self.fn = solver.library.function_index(solver.name)
        self.fn_scs = solver.library.function_index(solver.name + "_scs")
        self._objects_setup(solver)

    def _objects_setup(self, solver: "Solver") -> None:
        """The C object path (:meth:`call`): the spec blocks ``NAME_run_objects`` reads (one
        per ``scs``), the getter of the per-frame arrays in their order, the foreign function
        (None: not available: a BSP is free, numpy's or the tuple's layout is not the probed
        one, or an older library)."""
        self._run_objects = None
        lib = solver.library
        c = getattr(lib._lib, f"{lib.name}_run_objects", None)
        if c is None or LAYOUT is None or TUPLE_LAYOUT is None or self.template is None:
            return
        names = list(self.frame_inputs)  # the per-frame slots, in the signature's order
        per: List[int] = []
        for i, tail in (self.frame_inputs[k] for k in names):
            per += [i, 1 + len(tail), tail[0], tail[1] if len(tail) > 1 else 0]
        per += [0, self.n, 3]
        self._specs = {}
        for scs, fn, n_out in ((False, self.fn, 2), (True, self.fn_scs, 4)):
            spec = array.array("q", [self.n_in, len(names), self.q_index, 4 * self.n, *LAYOUT, id(np.ndarray),
                                     id(_F8), _C_CONTIGUOUS | _ALIGNED, self.gravity_index, fn, n_out, id(tuple),
                                     *TUPLE_LAYOUT, _WRITEABLE, *self.template, *per])
            self._specs[scs] = (spec, spec.buffer_info()[0])  # read only from now on (concurrent calls share it)
        self._get = operator.itemgetter(*names)
        alias_of = {v: k for k, v in self.aliases.items()}  # cop_ground -> cop
        self._get_alias = operator.itemgetter(*[alias_of.get(k, k) for k in names]) if alias_of else None
        c.restype = ctypes.c_int
        c.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.py_object, ctypes.py_object]
        self._lib = lib
        self._address = {scs: a for scs, (_, a) in self._specs.items()}
        self._run_objects = c

    def call(self, arrays: Mapping[str, object], threads: int, scs: bool,
             out: Optional[Mapping[str, object]] = None) -> Optional[Dict[str, np.ndarray]]:
        """The plain call on ``arrays`` checked and evaluated in C (``NAME_run_objects``): the
        results, or None when the arrays are not what the C code reads as they are (module
        docstring; the caller then validates with the batch interface). ``out``: the arrays to
        write into (the other outputs fresh), checked in C as :meth:`outputs` checks them in
        Python. Same results and errors as the validating path."""
        c = self._run_objects
        if c is None or len(arrays) != self.n_frame + 1:
            return None
        try:
            vals = self._get(arrays)
            g = arrays["gravity"]
        except KeyError:
            if self._get_alias is None:
                return None
            try:
                vals = self._get_alias(arrays)
                g = arrays["gravity"]
            except KeyError:
                return None
        q = arrays.get("q")
        if type(q) is not np.ndarray or q.ndim != 3:
            return None
        if type(g) is not np.ndarray:
            g = self._gravity_array(g)
            if g is None:
                return None
        T = q.shape[0]
        if not out and STREAM_FRAMES is not None and T >= STREAM_FRAMES:
            return None  # streaming stores for fresh outputs: the Python fast path passes the flag
        n = self.n
        th = threads if threads < 1 << 16 else 1 << 16
        names = _NAMES[bool(scs)]
        given = [out.get(k) for k in names] if out else [None] * len(names)
        if out and len(out) != sum(a is not None for a in given):
            return None  # an unknown output name: the validating path says so
        try:  # q's T, not yet checked (a broadcast view may claim any number of frames)
            outs = tuple(np.empty((T, n, 3)) if a is None else a for a in given)
        except MemoryError:
            return None  # the validating path names the input (or runs out of memory itself)
        r = c(self._address[bool(scs)], th, QUAT_NORM_TOL, vals, (g, *outs))
        if r == -1:
            return None
        if r <= -1000:  # a quaternion not of unit norm, after -1000 - r threads ran
            self._lib.last_threads = -1000 - r
            check_quaternions(self.solver.chain, q)  # raises the batch interface's message
        elif r < 0:
            self._lib._status_error(-100 - r, self.solver.name + ("_scs" if scs else ""))
        else:
            self._lib.last_threads = r
        return dict(zip(names, outs))  # type: ignore[arg-type]

    def _gravity_array(self, g: object) -> Optional[np.ndarray]:
        """``g`` as the cached validated (3,) float64 array of :meth:`_gravity_entry`, or None."""
        hit = self._gravity_entry(g)
        return None if hit is None else hit[0]

    def _gravity_pointer(self, g: object) -> int:
        """The address of :meth:`_gravity_entry`'s array for ``g``, or 0."""
        hit = self._gravity_entry(g)
        return 0 if hit is None else hit[1]

    def _gravity_entry(self, g: object) -> Optional[Tuple[np.ndarray, int]]:
        """``(array, address)`` of ``g`` as a cached validated (3,) float64 array when it is
        plainly 3 finite floats (a float64 array or a tuple or list of Python floats), else
        None (the validating path decides). Keyed by the values' bytes: -0.0 is not 0.0 (the
        sign of a zero can show in the results)."""
        if type(g) is np.ndarray:
            if g.dtype != _F8 or g.shape != (3,):
                return None
            key: object = g.tobytes()
        elif type(g) in (tuple, list) and len(g) == 3:  # type: ignore[arg-type]
            if not (type(g[0]) is float and type(g[1]) is float and type(g[2]) is float):  # type: ignore[index]
                return None  # integers, bools, strings...: the validating path decides
            key = _PACK3(*g)  # type: ignore[misc]
        else:
            return None
        hit = self._gravity.get(key)
        if hit is None:
            # entries are never dropped (a pointer handed out stays valid while another thread
            # uses it); past 64 distinct gravities the validating path takes the new ones
            arr = np.array(g, dtype=np.float64)
            if not np.all(np.isfinite(arr)) or len(self._gravity) >= 64:
                return None
            hit = self._gravity.setdefault(key, (arr, data_pointer(arr)))
        return hit

    def ready(self, arrays: Mapping[str, object]) -> Optional[Tuple[int, List[int], np.ndarray]]:
        """``(T, input pointers, q)`` when ``arrays`` can go to C as they are (module
        docstring), else None (the caller validates with the batch interface)."""
        if self.template is None or len(arrays) != self.n_frame + 1:
            return None
        ptrs = self.template.copy()
        T = -1
        q = None
        accepted = self.accepted
        f8, ndarray, address, off = _F8, np.ndarray, _from_address, _OFFSET
        for name, a in arrays.items():
            spec = accepted.get(name)
            if spec is None:
                if name != "gravity":
                    return None
                g = self._gravity_pointer(a)
                if not g:
                    return None
                ptrs[self.gravity_index] = g
                continue
            if type(a) is not ndarray or a.dtype is not f8 and a.dtype != f8:
                return None
            i, tail = spec
            shape = a.shape
            if shape[1:] != tail or not a.flags.c_contiguous:
                return None
            if T != shape[0]:
                if T >= 0:
                    return None
                T = shape[0]
            if ptrs[i]:  # a name given twice (cop and cop_ground)
                return None
            p = address(id(a) + off).value if off is not None else a.ctypes.data
            if not p or p % 8:
                return None
            ptrs[i] = p
            if i == self.q_index:
                q = a
        if T < 1 or q is None:
            return None
        return T, ptrs, q


    def outputs(self, out: Mapping[str, object], T: int, ptrs: List[int], gravity: object, scs: bool
                ) -> Optional[List[np.ndarray]]:
        """The output arrays of a fast-path call with ``out=``, in the order of the outputs, a
        fresh array for each output ``out`` does not give; ``T``, ``ptrs``: :meth:`ready`'s
        frames and input addresses, ``gravity``: the call's. None when ``out`` is not plainly
        what the C code writes (an unknown name, an array that is not an exact writeable
        C-contiguous aligned float64 numpy array of shape ``(T, n, 3)``) or an output's bytes
        overlap another output's or a per-frame input's (the fast path's inputs and these
        outputs are C-contiguous: each is the interval of its bytes from its first value, an
        exact test) or may overlap a gravity array (numpy's bounds): the validating path then
        decides, with its errors."""
        names = _NAMES[bool(scs)]
        for k in out:
            if k not in names:
                return None
        shape = (T, self.n, 3)
        spans = [(ptrs[i], ptrs[i] + 8 * T * size) for i, size in self.frame_sizes]
        outs: List[np.ndarray] = []
        for nm in names:
            a = out.get(nm)
            if a is None:
                outs.append(np.empty(shape))
                continue
            if type(a) is not np.ndarray or a.dtype != _F8 or a.shape != shape:
                return None
            flags = a.flags
            if not (flags.c_contiguous and flags.aligned and flags.writeable):
                return None
            p = data_pointer(a)
            e = p + a.nbytes
            for s0, s1 in spans:
                if p < s1 and s0 < e:
                    return None
            if type(gravity) is np.ndarray and np.may_share_memory(a, gravity):
                return None
            spans.append((p, e))
            outs.append(a)
        return outs


def run(solver: "Solver", T: int, ptrs: List[int], q: np.ndarray, threads: int, scs: bool,
        outs: Optional[List[np.ndarray]] = None) -> Dict[str, np.ndarray]:
    """Evaluate on validated input pointers (:meth:`CallSpec.ready`) into ``outs``
    (:meth:`CallSpec.outputs`, in the order of the outputs), fresh outputs when None."""
    spec = solver._spec
    assert spec is not None
    n = spec.n
    names = _NAMES[bool(scs)]
    fresh = outs is None
    if outs is None:
        outs = [np.empty((T, n, 3)) for _ in names]
    off = _OFFSET
    if off is not None:
        out_ptrs: List[int] = [_from_address(id(o) + off).value or 0 for o in outs]
        q_ptr: int = _from_address(id(q) + off).value or 0
    else:  # pragma: no cover - another array layout
        out_ptrs = [o.ctypes.data for o in outs]
        q_ptr = q.ctypes.data
    stream = fresh and STREAM_FRAMES is not None and T >= STREAM_FRAMES
    # threads: an upper bound, more than T never run (a huge count fits the block)
    block = array.array("q", [spec.fn_scs if scs else spec.fn, T, min(threads, T), stream, q_ptr, 4 * n,
                              spec.n_in, len(outs), -1, 0, 0, *ptrs, *out_ptrs])
    if solver.library.run_packed(block, block.buffer_info()[0]) >= 0:
        check_quaternions(solver.chain, q)  # raises the batch interface's message
    return dict(zip(names, outs))


_NAMES = {False: ("F", "M"), True: ("F", "M", "F_scs", "M_scs")}


class BoundCall:
    """``solver.bind(**arrays)``: evaluate again and again on the same arrays (module docstring).
    ``call()`` returns ``call.out``; ``call.T`` frames, ``call.threads``."""

    def __init__(self, solver: "Solver", batch: Batch, given: Mapping[str, object], threads: int, scs: bool) -> None:
        check_threads(threads)
        self.solver = solver
        self.T = batch.T
        self.threads = min(int(threads), batch.T)  # an upper bound: more than T never run
        n = solver.chain.n
        spec = solver._calls()
        ptrs: List[int] = [0] * spec.n_in
        keep: List[np.ndarray] = []
        self._bound: List[Tuple[str, np.ndarray, Tuple[int, ...]]] = []
        for name, a in given.items():
            slot = spec.frame_inputs.get(name) or spec.frame_inputs.get(spec.aliases.get(name, ""))
            if slot is None:
                continue  # a constant: taken from the batch below
            i, _ = slot
            if not (type(a) is np.ndarray and a.dtype == _F8 and a.flags.c_contiguous and a.flags.aligned):
                what = (f"a {type(a).__name__}" if type(a) is not np.ndarray else
                        f"an array of dtype {a.dtype}" + ("" if a.flags.c_contiguous else ", not C-contiguous")
                        + ("" if a.flags.aligned else ", not aligned"))
                raise InputError(f"bind: input {name!r} is {what}; a bound call reads its arrays in place at every "
                                 "call, so each per-frame input must be a C-contiguous aligned float64 numpy array "
                                 "(e.g. np.ascontiguousarray(x, dtype=float)), updated in place")
            ptrs[i] = data_pointer(a)
            self._bound.append((name, a, a.shape))
        for i, s in enumerate(solver.signature.inputs):
            if not s.per_frame:
                c = np.array(batch.slot(s.name), dtype=np.float64, order="C")  # a copy: taken at bind time
                keep.append(c)
                ptrs[i] = data_pointer(c)
        self._q = next(a for nm, a, _ in self._bound
                       if spec.frame_inputs.get(nm, spec.frame_inputs.get(spec.aliases.get(nm, ""), (-1,)))[0]
                       == spec.q_index)
        names = ("F", "M", "F_scs", "M_scs") if scs else ("F", "M")
        outs = {k: np.empty((self.T, n, 3)) for k in names}
        #: the outputs, (T, n, 3) each, overwritten by every call (a read-only mapping: the C
        #: code writes into these very arrays, which the call keeps)
        self.out: Mapping[str, np.ndarray] = MappingProxyType(outs)
        self._keep = keep
        lib = solver.library
        self._block = lib.packed_args(spec.fn_scs if scs else spec.fn, self.T, ptrs,
                                      [data_pointer(o) for o in outs.values()], self.threads, False,
                                      data_pointer(self._q), 4 * n)
        self._address = self._block.buffer_info()[0]
        self._c = lib._run_packed  # NAME_run_packed itself: the call's one foreign call
        self._lib = lib
        # every array the C code reads or writes is kept alive here (numpy then refuses to
        # resize it); what is checked at each call: the inputs' dtypes (a shape set in place
        # keeps the bytes and their C order; an output changed in place is the same memory)
        self._outs = tuple(outs.values())
        self._inputs = tuple(a for _, a, _ in self._bound)
        self._dtypes = tuple(map(_dtype, self._inputs))

    def _changed(self) -> None:
        for (name, a, _), dtype in zip(self._bound, self._dtypes):
            if a.dtype != dtype:
                raise InputError(f"bound call: input {name!r} changed dtype from {dtype} to {a.dtype} since "
                                 "bind(); bind the arrays again")

    def __call__(self) -> Mapping[str, np.ndarray]:
        """Evaluate on the bound arrays' current values: ``self.out``. A quaternion not of unit
        norm raises the plain call's :class:`~gidsym.errors.InputError`."""
        if tuple(map(_dtype, self._inputs)) != self._dtypes:
            self._changed()
        status = self._c(self._address, QUAT_NORM_TOL)
        block = self._block
        if status:
            self._lib._status_error(status, self._lib.functions[block[0]])
        self._lib.last_threads = block[10]
        if block[8] >= 0:
            check_quaternions(self.solver.chain, self._q)
        return self.out
