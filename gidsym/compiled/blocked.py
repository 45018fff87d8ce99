"""The optional blocked layout of the compiled solver: frames stored in vectors, so the SIMD
step functions of :mod:`gidsym.codegen.simd` read and write contiguous vectors (no gathers).
A layer below :class:`~gidsym.compiled.solver.Solver`, which calls it: :func:`pack_batch`,
:func:`run` and :func:`unpack` take the library, the model's slots and sizes, not the Solver.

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
are ``(B, 3 n, W)``, 64-byte aligned (the blocked driver stores them with cache-bypassing stores).
With ``W = 1`` (no vectors in this build) the layout is the frame-major one.

Results are bitwise identical to ``solver(**arrays)``: both are bitwise the whole-chain code
(the blocked driver runs the step functions, the same operations on the same operands; the
default call runs the whole-chain function over lanes, or the step functions for a model
above :data:`gidsym.codegen.function_lanes.WHOLE_CHAIN_MAX_OPERATIONS` operations, and the last
``T mod W`` frames through the whole-chain code). ``threads`` splits the blocks in the library's C runner, as
the default call splits frames (:meth:`~gidsym.compiled.library.CompiledLibrary.run_blocked`:
at least 1024 frames per thread); any number of threads gives the same bits.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..backends.batch import Batch, check_threads
from ..core.signature import Slot
from ..errors import InputError
from .library import CompiledLibrary

#: alignment (bytes) of every array of a Blocked (one AVX-512 vector, one cache line)
ALIGN = 64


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


def aligned_empty(shape: Tuple[int, ...]) -> np.ndarray:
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


def pack_batch(batch: Batch, lanes: int) -> Blocked:
    """A validated batch in the blocked layout of ``lanes`` (``W``) frames per vector: its
    per-frame slots ``(B, S, W)``, its constant slots as 1-D arrays."""
    T = batch.T
    arrays: Dict[str, np.ndarray] = {}
    for name, a in batch.slot_arrays().items():
        if name in batch.frames:
            arrays[name] = _to_blocks(a, T, lanes)
        else:
            arrays[name] = np.require(a, np.float64, ["C", "A"]).ravel()  # "A": C reads aligned doubles
    return Blocked(T, lanes, arrays)


def output_names(scs: bool) -> List[str]:
    return ["F", "M"] + (["F_scs", "M_scs"] if scs else [])


def run(library: CompiledLibrary, name: str, slots: Sequence[Slot], n: int, blocked: Blocked, threads: int = 1,
        scs: bool = False, out: Optional[Blocked] = None) -> Blocked:
    """Evaluate packed inputs with the model library ``library`` (functions ``name`` and
    ``name_scs``; ``slots``: its inputs, ``n`` segments); outputs ``(B, 3 n, W)``, written into
    ``out``'s arrays when given."""
    if not isinstance(blocked, Blocked):
        raise InputError(f"blocked: expected a Blocked from solver.pack(), got {type(blocked).__name__}")
    check_threads(threads)
    W, T, B = library.lanes, blocked.T, blocked.blocks
    if blocked.lanes != W:
        raise InputError(f"blocked: packed for {blocked.lanes} frames per vector, this solver has {W}")
    ins: List[np.ndarray] = []
    for s in slots:
        a = blocked.arrays.get(s.name)
        size = B * W * s.size(n) if s.per_frame else s.size(n)
        if not (isinstance(a, np.ndarray) and a.dtype == np.float64 and a.flags.c_contiguous and a.size == size):
            raise InputError(f"blocked[{s.name!r}]: expected a C-contiguous float64 array of {size} values "
                             "(use solver.pack)")
        ins.append(np.require(a, requirements=["A"]))  # misaligned data (hand-made Blocked): copied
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
        library.call_arrays(name + ("_scs" if scs else ""), T, ins, outs, threads)
    else:
        library.run_blocked(scs, B * W, ins, outs, threads)
    return Blocked(T, W, dict(zip(names, outs)))


def unpack(n: int, result: Blocked) -> Dict[str, np.ndarray]:
    """Blocked outputs of a model of ``n`` segments → ``{name: (T, n, 3)}`` C-contiguous arrays
    (the padding dropped)."""
    if not isinstance(result, Blocked):
        raise InputError(f"result: expected a Blocked from solver.run_blocked(), got {type(result).__name__}")
    T, W = result.T, result.lanes
    res: Dict[str, np.ndarray] = {}
    for nm, a in result.arrays.items():
        if a.ndim != 3 or a.shape[1:] != (3 * n, W) or a.shape[0] * W < T:
            raise InputError(f"result[{nm!r}]: expected an array of shape ({result.blocks}, {3 * n}, {W}), got {a.shape}")
        res[nm] = np.ascontiguousarray(a.transpose(0, 2, 1).reshape(-1, n, 3)[:T])
    return res
