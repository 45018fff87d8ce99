"""Central finite differences of ``gidsym.evaluate`` (numpy backend), the reference of the
Jacobian tests.

BSPs and gravity are per batch: two calls of the public ``gidsym.evaluate`` per column.
Per-frame inputs (kinematics, loads) are perturbed in replicated frames, so one numpy
evaluation gives every such column: the replicated inputs are validated once by
``gidsym.backends.batch.prepare`` and the perturbations applied to the validated batch, which
``gidsym.backends.numpy_ref.evaluate`` then runs (``gidsym.evaluate`` is exactly these two
steps). Going below the validation is needed for the quaternion components: the model is
defined for any 4-vector, but a step that keeps | |q| − 1 | ≤ 1e-6 (the batch tolerance) would
be ≤ 1e-7, whose rounding error eps·|W|/h reaches 1e-6 of the small columns (a hand's q seen in
the pelvis rows).

Steps follow each input's scale, ``h = s × max|x|`` over the column's owner (the segment's
entries of that slot, the load's, gravity's; floor 1e-3 of the unit). The model is linear in
mass, inertia, pddot, qddot, p, grf, grm, gravity, cop (for a given grf), quadratic in com and
qdot: their central differences are exact but for rounding, so they take a large step,
``s = 1e-3``, which keeps the rounding error eps·|W|/h small even for the small columns (a
hand's inertia seen in the pelvis rows). The quaternion components take ``s = 1e-5``
(truncation error ~s² ≈ 1e-10).
Off-diagonal inertia columns move both tensor entries ``I[r, c]`` and ``I[c, r]`` (the
Jacobian is with respect to the six independent elements) and keep the tensor valid.
"""

from __future__ import annotations

from typing import Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

import gidsym
from gidsym.backends import numpy_ref
from gidsym.backends.batch import prepare
from gidsym.core.spatial import SYM6_INDEX
STEP = 1e-3  # inputs the model is at most quadratic in: central differences are exact
Q_STEP = 1e-5  # the quaternion components: truncation error ~1e-10
OBJECTIVE_SCALES = {"com": 0.05, "qdot": 0.05}  # fd_objective_gradient: where the objective is quartic


def wrench_rows(out: Dict[str, np.ndarray]) -> np.ndarray:
    """``F``, ``M`` (T, n, 3) → (T, 6n): segment by segment, F x y z then M x y z."""
    T = out["F"].shape[0]
    return np.stack([out["F"], out["M"]], axis=2).reshape(T, -1)


def _step(c, values: np.ndarray) -> float:
    """Step for column ``c`` from the scale of its owner's entries."""
    rel = Q_STEP if c.slot == "q" else STEP
    if c.slot in ("mass", "com", "inertia"):
        owner = values[c.col]
    elif values.ndim == 3:  # per segment, per frame (T, n, rows)
        owner = values[:, c.col]
    else:  # a load (T, 3) or gravity (3,)
        owner = values
    return rel * max(float(np.max(np.abs(owner))), 1e-3)


def _perturbed_rows(chain: gidsym.Chain, inputs: Dict[str, object], cols: Sequence, entry: str,
                    scales: Optional[Mapping[str, float]] = None) -> List[Tuple[np.ndarray, np.ndarray, float]]:
    """Per column of ``cols``: the wrench rows ``(T, 6n)`` at ``x + h e_c`` and ``x − h e_c``
    and ``h`` (the module docstring's step, times ``scales[slot]`` when given)."""
    scales = scales or {}
    base = dict(inputs)
    bsp = chain.bsp_arrays()
    for f in ("mass", "com", "inertia"):
        base.setdefault(f, bsp[f])
    T = np.asarray(base["q"]).shape[0]
    n6 = 6 * chain.n
    out: List[Tuple[np.ndarray, np.ndarray, float]] = [(np.empty(0), np.empty(0), 0.0)] * len(cols)
    frame_cols: List[int] = []
    for j, c in enumerate(cols):
        if c.slot in ("mass", "com", "inertia", "gravity"):
            arr = np.asarray(base[c.slot], dtype=float)
            h = scales.get(c.slot, 1.0) * _step(c, arr)
            outs = []
            for sgn in (1.0, -1.0):
                a = arr.copy()
                if c.slot == "mass":
                    a[c.col] += sgn * h
                elif c.slot == "com":
                    a[c.col, c.row] += sgn * h
                elif c.slot == "gravity":
                    a[c.row] += sgn * h
                else:
                    r, k = SYM6_INDEX[c.row]
                    a[c.col, r, k] += sgn * h
                    if r != k:
                        a[c.col, k, r] += sgn * h
                outs.append(wrench_rows(gidsym.evaluate(chain, "numpy", entry=entry, **dict(base, **{c.slot: a}))))
            out[j] = (outs[0], outs[1], h)
        else:
            frame_cols.append(j)
    if frame_cols:
        k = len(frame_cols)
        stacked = {}
        for name, v in base.items():
            v = np.asarray(v, dtype=float)
            per_frame = name not in ("mass", "com", "inertia", "gravity")
            stacked[name] = np.concatenate([v] * (2 * k)) if per_frame else v
        batch = prepare(chain, stacked, entry=entry)  # validated once, unperturbed
        steps = []
        for b, j in enumerate(frame_cols):
            c = cols[j]
            h = scales.get(c.slot, 1.0) * _step(c, np.asarray(base[c.slot], dtype=float))
            steps.append(h)
            frames = batch.slot(c.slot)  # (T·2k, cols, rows): per segment or (.., 1, 3) loads
            for s, sgn in enumerate((1.0, -1.0)):
                sl = slice((2 * b + s) * T, (2 * b + s + 1) * T)
                frames[sl, c.col, c.row] += sgn * h
        W = wrench_rows(numpy_ref.evaluate(batch)).reshape(k, 2, T, n6)
        for b, j in enumerate(frame_cols):
            out[j] = (W[b, 0], W[b, 1], steps[b])
    return out


def fd_jacobian(chain: gidsym.Chain, inputs: Dict[str, object], cols: Sequence, entry: str = "quaternion") -> np.ndarray:
    """(T, 6n, k) central differences for the columns ``cols`` (:class:`gidsym.derivatives.jacobians.Column`)."""
    rows = _perturbed_rows(chain, inputs, cols, entry)
    return np.stack([(plus - minus) / (2 * h) for plus, minus, h in rows], axis=-1)


def fd_objective_gradient(chain: gidsym.Chain, inputs: Dict[str, object], cols: Sequence, W_meas: np.ndarray,
                          entry: str = "quaternion") -> np.ndarray:
    """(T, k) central differences of each frame's ``½ ‖W_t − W_meas,t‖²`` (W: the numpy
    reference) for the columns ``cols``; a BSP or gravity column's frame terms sum to the
    gradient of the whole objective. Where the model is linear the objective is quadratic and
    its central differences exact but for rounding: the steps of :func:`fd_jacobian`. Where the
    model is quadratic (com, qdot) the objective is quartic: a step of 1/20 of those, truncation
    ~(5e-5)² relative, rounding ~eps/5e-5; the quaternion keeps its step (already small)."""
    rows = _perturbed_rows(chain, inputs, cols, entry, OBJECTIVE_SCALES)
    f = [(0.5 * np.sum((plus - W_meas) ** 2, axis=1) - 0.5 * np.sum((minus - W_meas) ** 2, axis=1)) / (2 * h)
         for plus, minus, h in rows]
    return np.stack(f, axis=-1)


def column_rel_err(J: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Per column: max |J − ref| / max |ref| (columns of zeros: the absolute error)."""
    scale = np.max(np.abs(ref), axis=(0, 1))
    return np.max(np.abs(J - ref), axis=(0, 1)) / np.where(scale > 0, scale, 1.0)
