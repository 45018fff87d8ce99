"""Batch evaluation through the CasADi virtual machine (``Function.map`` over frames)."""

from __future__ import annotations

from typing import Dict, Mapping

import casadi as ca
import numpy as np

from .batch import Batch
from .casadi_model import cached_function

#: Frames per call of the CasADi virtual machine: its arguments and results are copied into
#: CasADi matrices, so one call over 10⁶ frames held several GB; chunks bound that memory (at
#: 10⁶ frames of the lower limb, beyond the outputs: ~3 GB unchunked, ~200 MB with chunks of
#: 65536 frames, ~55 MB with 16384, and no slower: benchmarks/RESULTS.md)
CHUNK_FRAMES = 16384


def slot_args(batch: Batch) -> Dict[str, np.ndarray]:
    """The batch as ``map(T)`` arguments: per-frame slots (rows, cols·T), constants (rows, cols)."""
    args: Dict[str, np.ndarray] = {}
    for slot in batch.signature.inputs:
        blocks = batch.slot_blocks(slot.name)  # (T, cols, rows) or (cols, rows)
        args[slot.name] = blocks.reshape(-1, slot.rows).T
    return args


def evaluate(batch: Batch, form: str = "lean", scs: bool = False) -> Dict[str, np.ndarray]:
    """Wrenches ``F``, ``M`` (T, n, 3), ICS (and ``F_scs``, ``M_scs`` in each SCS).

    Frames are evaluated :data:`CHUNK_FRAMES` at a time (each frame is independent: the result
    is bitwise the one of a single ``map(T)``, at a bounded memory)."""
    sig = batch.signature
    f = cached_function(sig.chain, form, sig.entry, "input", scs)
    n, T = sig.chain.n, batch.T
    args = slot_args(batch)
    cols = {slot.name: slot.cols(n) for slot in sig.inputs if slot.per_frame}
    out = {name: np.empty((T, n, 3)) for name in f.name_out()}
    run_in_chunks(f, args, cols, T, out)
    return out


def run_in_chunks(f: ca.Function, args: Mapping[str, np.ndarray], cols: Mapping[str, int], T: int,
                  out: Mapping[str, np.ndarray]) -> None:
    """Evaluate the per-frame function ``f`` on ``T`` frames, :data:`CHUNK_FRAMES` at a time
    (``f.map(k)``: bitwise a single ``map(T)``, at a bounded memory). ``args``: its inputs,
    a per-frame one (``name`` in ``cols``) as ``(size, T * cols[name])`` columns, frame after
    frame (:func:`slot_args`), the others as they are; ``out[name]`` ``(T, ...)`` receives the
    output ``name``, each frame's values reshaped to ``out[name].shape[1:]``."""
    maps: Dict[int, ca.Function] = {}
    step = max(1, int(CHUNK_FRAMES))
    for t0 in range(0, T, step):
        k = min(step, T - t0)
        if k not in maps:
            maps[k] = f.map(k)
        chunk = {name: a[:, t0 * cols[name]:(t0 + k) * cols[name]] if name in cols else a for name, a in args.items()}
        for name, v in maps[k](**chunk).items():
            dst = out[name]
            dst[t0:t0 + k] = np.asarray(v).T.reshape((k,) + dst.shape[1:])
