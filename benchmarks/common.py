"""Helpers shared by the benchmarks: the chains measured, timing, frame tiling."""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Callable, Dict, List

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import gidsym  # noqa: E402
from gidsym.reference.cases import random_chain  # noqa: E402


def chain_for(n: int) -> gidsym.Chain:
    """The chain measured for n segments: the presets for 3 and 15, a random chain otherwise."""
    if n == 3:
        return gidsym.lower_limb()
    if n == 15:
        return gidsym.full_body()
    return random_chain(n, np.random.default_rng(n))


def best(fn: Callable[[], object], repeat: int, min_seconds: float = 0.0, warmup: bool = False) -> float:
    """The best of at least ``repeat`` runs and of at least ``min_seconds`` of running (short
    calls are repeated more), after one warm-up run when ``warmup``."""
    if warmup:
        fn()  # first touch of the output pages, the library's code
    times: List[float] = []
    while len(times) < repeat or sum(times) < min_seconds:
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def tiled(base: Dict[str, object], N: int) -> Dict[str, np.ndarray]:
    """Batch arrays of N frames by repeating the frames of ``base`` (gravity kept as is)."""
    out: Dict[str, np.ndarray] = {}
    for k, v in base.items():
        a = np.asarray(v, dtype=float)
        if k == "gravity":
            out[k] = a
            continue
        reps = -(-N // a.shape[0])
        out[k] = np.ascontiguousarray(np.concatenate([a] * reps, axis=0)[:N])
    return out
