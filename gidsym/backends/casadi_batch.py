"""Batch evaluation through the CasADi virtual machine (``Function.map`` over frames)."""

from __future__ import annotations

from typing import Dict

import numpy as np

from .batch import Batch
from .casadi_model import cached_function


def slot_args(batch: Batch) -> Dict[str, np.ndarray]:
    """The batch as ``map(T)`` arguments: per-frame slots (rows, cols·T), constants (rows, cols)."""
    args: Dict[str, np.ndarray] = {}
    for slot in batch.signature.inputs:
        blocks = batch.slot_blocks(slot.name)  # (T, cols, rows) or (cols, rows)
        args[slot.name] = blocks.reshape(-1, slot.rows).T
    return args


def evaluate(batch: Batch, form: str = "lean", scs: bool = False) -> Dict[str, np.ndarray]:
    """Wrenches ``F``, ``M`` (T, n, 3), ICS (and ``F_scs``, ``M_scs`` in each SCS)."""
    sig = batch.signature
    f = cached_function(sig.chain, form, sig.entry, "input", scs)
    res = f.map(batch.T)(**slot_args(batch))
    n = sig.chain.n
    return {k: np.asarray(v).T.reshape(batch.T, n, 3).copy() for k, v in res.items()}
