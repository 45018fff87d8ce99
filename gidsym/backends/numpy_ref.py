"""The numpy reference: the model's own code run on (T,) arrays, vectorised over frames."""

from __future__ import annotations

from typing import Dict, List, Tuple

import numpy as np

from .batch import Batch
from ..core.dynamics import to_scs, tree_wrenches
from ..core.signature import segment_inputs


def accessors(batch: Batch) -> Dict[str, object]:
    """Slot accessors ``(row, col) -> (T,) array or float`` over a validated batch."""
    get: Dict[str, object] = {}
    for name, arr in batch.frames.items():
        get[name] = (lambda a: (lambda r, c: a[:, c, r]))(arr)
    get["mass"] = lambda r, c: float(batch.mass[c])
    get["com"] = lambda r, c: float(batch.com[c, r])
    get["inertia"] = lambda r, c: float(batch.inertia6[c, r])
    get["gravity"] = lambda r, c: float(batch.gravity[r])
    return get


def stack(vectors: List[Tuple], T: int) -> np.ndarray:
    """Per-segment 3-tuples of (T,) arrays or floats → (T, n, 3)."""
    out = np.empty((T, len(vectors), 3))
    for i, v in enumerate(vectors):
        for k in range(3):
            out[:, i, k] = v[k]  # a float (structural zero) broadcasts over frames
    return out


def evaluate(batch: Batch, form: str = "lean", scs: bool = False) -> Dict[str, np.ndarray]:
    """Wrenches ``F``, ``M`` (T, n, 3), ICS (and ``F_scs``, ``M_scs`` in each SCS)."""
    chain = batch.signature.chain
    segs, loads, gravity = segment_inputs(batch.signature, accessors(batch))
    with np.errstate(invalid="ignore"):
        w = tree_wrenches(chain.order, chain.children, chain.segment_loads, segs, loads, gravity, form)
        out = {"F": stack([F for F, _ in w], batch.T), "M": stack([M for _, M in w], batch.T)}
        if scs:
            out["F_scs"] = stack([to_scs(s.q, F) for s, (F, _) in zip(segs, w)], batch.T)
            out["M_scs"] = stack([to_scs(s.q, M) for s, (_, M) in zip(segs, w)], batch.T)
    return out
