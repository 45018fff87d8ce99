"""Small numpy helpers shared by the lab modules (numpy only, no other gidsym module): unit
vectors, runs of finite frames, frame indices written as ranges for the notes."""

from __future__ import annotations

from typing import List, Tuple

import numpy as np


def unit(v: np.ndarray, tiny: float = 0.0) -> np.ndarray:
    """``v / |v|`` along the last axis; NaN (no warning) where ``|v| <= tiny`` or ``v`` is NaN."""
    v = np.asarray(v, dtype=float)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    ok = n > tiny
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(ok, v / np.where(ok, n, 1.0), np.nan)


def finite_runs(mask: np.ndarray) -> List[Tuple[int, int]]:
    """``[(start, stop), ...]`` half-open runs where ``mask`` (T,) is True."""
    m = np.concatenate([[False], np.asarray(mask, bool), [False]])
    d = np.diff(m.astype(int))
    return [(int(a), int(b)) for a, b in zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1))]


def frame_ranges(frames: np.ndarray, most: int = 6) -> str:
    """Frame indices as runs: ``[3, 4, 5, 9]`` → ``"3–5, 9"`` (at most ``most`` runs shown)."""
    frames = np.asarray(frames, int)
    if frames.size == 0:
        return "none"
    mask = np.zeros(int(frames.max()) + 1, bool)
    mask[frames] = True
    parts = [f"{a}" if b - a == 1 else f"{a}–{b - 1}" for a, b in finite_runs(mask)]
    return ", ".join(parts[:most]) + (f", … ({len(parts)} ranges)" if len(parts) > most else "")
