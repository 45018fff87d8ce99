"""The optional blocked layout of the compiled solver: frames stored in vectors, so the SIMD
kernels of :mod:`gidsym.codegen.simd` read and write contiguous vectors (no gathers).

.. code-block:: python

    solver = gidsym.compile(chain, march="native")    # W = solver.lanes frames per vector
    blocked = solver.pack(**arrays)                   # once: validated, laid out per block
    res = solver.run_blocked(blocked, threads=2)      # Blocked outputs "F", "M" (+ "F_scs", ...)
    res = solver.run_blocked(blocked, out=res)        # reuse the output memory
    out = solver.unpack(res)                          # {"F", "M"}: (T, n, 3), ICS

Layout: every per-frame slot of ``S`` values per frame (e.g. ``q``: ``S = 4 n``) is an array
``(B, S, W)``: block ``b`` holds frames ``b W .. b W + W - 1``, entry ``e`` (the index in the
frame-major ``(T, n, rows)`` array's frame, flattened) of frame ``b W + l`` is ``[b, e, l]``.
``T`` is padded to ``B W`` frames by repeating the last frame (the padding's results are dropped
by :func:`unpack`); constant slots (mass, com, inertia, gravity) are kept as they are. Outputs
are ``(B, 3 n, W)``, 64-byte aligned (the kernels store them with cache-bypassing stores).
With ``W = 1`` (no vectors in this build) the layout is the frame-major one.

Results are bitwise identical to ``solver(**arrays)``: the same kernels on the same operands
(the default call runs the last ``T mod W`` frames through the whole-chain code, itself bitwise
identical to the kernels). ``threads`` splits the blocks (at least 1024 frames per thread);
any number of threads gives the same bits.
"""

from __future__ import annotations

import ctypes
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import TYPE_CHECKING, Dict, List, Optional

import numpy as np

from ..backends.batch import Batch
from ..errors import InputError

if TYPE_CHECKING:  # pragma: no cover
    from .solver import Solver

#: alignment (bytes) of every array of a Blocked (one AVX-512 vector, one cache line)
ALIGN = 64
#: fewest frames a thread is started for (as the frame-major runner)
MIN_FRAMES_PER_THREAD = 1024


@dataclass(frozen=True)
class Blocked:
    """Arrays in the blocked layout (see the module docstring). ``T``: frames (unpadded);
    ``lanes``: ``W``; ``arrays``: per-frame slots ``(B, S, W)`` (and, for inputs, the constant
    slots as 1-D arrays), keyed by slot or output name."""

    T: int
    lanes: int
    arrays: Dict[str, np.ndarray]

    @property
    def blocks(self) -> int:
        """``B = ceil(T / W)``."""
        return -(-self.T // self.lanes)


def aligned_empty(shape: tuple) -> np.ndarray:
    """An uninitialised float64 C-contiguous array whose data starts at a multiple of ALIGN bytes."""
    m = int(np.prod(shape))
    raw = np.empty(m + ALIGN // 8)
    k = (-raw.ctypes.data % ALIGN) // 8
    return raw[k:k + m].reshape(shape)


def _to_blocks(a: np.ndarray, T: int, W: int) -> np.ndarray:
    """Frame-major ``(T, ...)`` → ``(B, S, W)``, padded with the last frame."""
    a = np.asarray(a, dtype=np.float64).reshape(T, -1)
    B, S = -(-T // W), a.shape[1]
    out = aligned_empty((B, S, W))
    full = T // W
    out[:full] = a[:full * W].reshape(full, W, S).transpose(0, 2, 1)
    if full < B:
        tail = np.concatenate([a[full * W:], np.repeat(a[-1:], B * W - T, axis=0)])
        out[full] = tail.T
    return out


def pack_batch(solver: "Solver", batch: Batch) -> Blocked:
    """A validated batch in the blocked layout of ``solver`` (``W = solver.lanes``)."""
    W, T = solver.lanes, batch.T
    arrays: Dict[str, np.ndarray] = {}
    for s in solver.signature.inputs:
        if s.per_frame:
            arrays[s.name] = _to_blocks(batch.frames[s.name], T, W)
        else:
            a = batch.gravity if s.name == "gravity" else batch.inertia6 if s.name == "inertia" else getattr(batch, s.name)
            arrays[s.name] = np.ascontiguousarray(a, dtype=np.float64).ravel()
    return Blocked(T, W, arrays)


def output_names(scs: bool) -> List[str]:
    return ["F", "M"] + (["F_scs", "M_scs"] if scs else [])


def run(solver: "Solver", blocked: Blocked, threads: int = 1, scs: bool = False,
        out: Optional[Blocked] = None) -> Blocked:
    """Evaluate packed inputs; outputs ``(B, 3 n, W)`` (written into ``out``'s arrays when given)."""
    if not isinstance(blocked, Blocked):
        raise InputError(f"blocked: expected a Blocked from solver.pack(), got {type(blocked).__name__}")
    if not isinstance(threads, (int, np.integer)) or isinstance(threads, bool) or threads < 1:
        raise ValueError(f"threads {threads!r}: expected an integer >= 1")
    W, T, B, n = solver.lanes, blocked.T, blocked.blocks, solver.chain.n
    if blocked.lanes != W:
        raise InputError(f"blocked: packed for {blocked.lanes} frames per vector, this solver has {W}")
    ins: List[np.ndarray] = []
    for s in solver.signature.inputs:
        a = blocked.arrays.get(s.name)
        size = B * W * s.size(n) if s.per_frame else s.size(n)
        if not (isinstance(a, np.ndarray) and a.dtype == np.float64 and a.flags.c_contiguous and a.size == size):
            raise InputError(f"blocked[{s.name!r}]: expected a C-contiguous float64 array of {size} values "
                             "(use solver.pack)")
        ins.append(a)
    names = output_names(scs)
    given = dict(out.arrays) if out is not None else {}
    outs: List[np.ndarray] = []
    for nm in names:
        a = given.get(nm)
        if a is None:
            a = aligned_empty((B, 3 * n, W))
        elif not (isinstance(a, np.ndarray) and a.shape == (B, 3 * n, W) and a.dtype == np.float64
                  and a.flags.c_contiguous and a.flags.writeable and a.ctypes.data % ALIGN == 0):
            raise InputError(f"out[{nm!r}]: expected a writeable C-contiguous float64 array of shape ({B}, {3 * n}, {W}) "
                             f"aligned to {ALIGN} bytes (e.g. a previous run_blocked result)")
        outs.append(a)
    if W == 1:  # the frame-major layout: the ordinary runner
        fname = solver.name + ("_scs" if scs else "")
        solver.library.call_arrays(fname, T, ins, outs, threads)
        return Blocked(T, W, dict(zip(names, outs)))
    fn = getattr(solver.library._lib, f"{solver.name}_run_blocked_range")
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_int, ctypes.c_longlong, ctypes.c_longlong, ctypes.POINTER(ctypes.c_void_p),
                   ctypes.POINTER(ctypes.c_void_p)]
    ptr_in = (ctypes.c_void_p * len(ins))(*[a.ctypes.data for a in ins])
    ptr_out = (ctypes.c_void_p * 4)(*([a.ctypes.data for a in outs] + [None] * (4 - len(outs))))
    k = max(1, min(int(threads), B * W // MIN_FRAMES_PER_THREAD))
    cuts = [B * j // k * W for j in range(k + 1)]  # block boundaries, in frames
    if k == 1:
        status = [fn(int(scs), 0, B * W, ptr_in, ptr_out)]
    else:  # ctypes releases the GIL during the call
        with ThreadPoolExecutor(k) as ex:
            status = list(ex.map(lambda j: fn(int(scs), cuts[j], cuts[j + 1], ptr_in, ptr_out), range(k)))
    solver.library.last_threads = k
    if any(status):
        raise RuntimeError(f"{solver.name}: the blocked kernels are not in this build")
    return Blocked(T, W, dict(zip(names, outs)))


def unpack(solver: "Solver", result: Blocked) -> Dict[str, np.ndarray]:
    """Blocked outputs → ``{name: (T, n, 3)}`` C-contiguous arrays (the padding dropped)."""
    if not isinstance(result, Blocked):
        raise InputError(f"result: expected a Blocked from solver.run_blocked(), got {type(result).__name__}")
    n, T, W = solver.chain.n, result.T, result.lanes
    res: Dict[str, np.ndarray] = {}
    for nm, a in result.arrays.items():
        if a.ndim != 3 or a.shape[1:] != (3 * n, W) or a.shape[0] * W < T:
            raise InputError(f"result[{nm!r}]: expected an array of shape ({result.blocks}, {3 * n}, {W}), got {a.shape}")
        res[nm] = np.ascontiguousarray(a.transpose(0, 2, 1).reshape(-1, n, 3)[:T])
    return res

