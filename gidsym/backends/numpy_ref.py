"""The numpy reference: the model's own code run on (T,) arrays, vectorised over frames."""

from __future__ import annotations

from typing import Dict, Sequence

import numpy as np

from .batch import Batch
from ..core.dynamics import to_scs, tree_wrenches
from ..core.signature import Accessor, segment_inputs
from ..core.spatial import Vec3


def accessors(batch: Batch) -> Dict[str, Accessor]:
    """Slot accessors ``(row, col) -> (T,) array`` (per-frame slots) or ``float`` (the others)
    over a validated batch."""
    return {
        slot.name: _accessor(batch.slot_blocks(slot.name), slot.per_frame) for slot in batch.signature.inputs
    }


def _accessor(blocks: np.ndarray, per_frame: bool) -> Accessor:
    """``(row, col)`` → ``blocks[:, col, row]`` ((T,), per-frame ``(T, cols, rows)``) or
    ``float(blocks[col, row])`` (constant ``(cols, rows)``)."""
    if per_frame:
        return lambda r, c: blocks[:, c, r]
    return lambda r, c: float(blocks[c, r])


def stack(vectors: Sequence[Vec3], T: int) -> np.ndarray:
    """Per-segment 3-tuples of (T,) arrays or floats → (T, n, 3)."""
    out = np.empty((T, len(vectors), 3))
    for i, v in enumerate(vectors):
        for k in range(3):
            out[:, i, k] = v[k]  # a float (structural zero) broadcasts over frames
    return out


def evaluate(batch: Batch, form: str = "lean", scs: bool = False) -> Dict[str, np.ndarray]:
    """Wrenches ``F``, ``M`` (T, n, 3), ICS (and ``F_scs``, ``M_scs`` in each SCS)."""
    segs, loads, gravity = segment_inputs(batch.signature, accessors(batch))
    # IEEE results (inf, NaN) without warnings, as the C and CasADi backends give them
    with np.errstate(all="ignore"):
        wrenches = tree_wrenches(batch.signature.chain.topology, segs, loads, gravity, form)
        out = {"F": stack([F for F, _ in wrenches], batch.T), "M": stack([M for _, M in wrenches], batch.T)}
        if scs:
            out["F_scs"] = stack([to_scs(s.q, F) for s, (F, _) in zip(segs, wrenches)], batch.T)
            out["M_scs"] = stack([to_scs(s.q, M) for s, (_, M) in zip(segs, wrenches)], batch.T)
    return out
