"""Plausibility of marker trajectories: samples no body could have reached, found before any
filtering (docs/method.md §6).

One corrupt sample (a marker at 10⁸ mm for one frame, a label swapped for a few frames) goes
through the zero-lag filter into every frame of the trial, and nothing says so. The check here
looks at each point's trajectory on its own, as the file stores it (markers and the model
points a system computes from them alike):

* a *jump* is a step between two consecutive finite samples (across a gap too: the frames
  apart count) faster than :data:`MAX_SPEED` m/s;
* an infinite coordinate is implausible (a NaN one is missing already);
* the jumps cut the trajectory into pieces; the piece with the most samples (the first of
  equal ones) is trusted, then
  every other piece, longest first, is kept when it joins the nearest trusted samples before and
  after it without a jump, else its samples are implausible.

A one-frame spike is then that frame (the samples on either side join each other), a block of
frames moved away is that block, a label swap the shorter side of it. A point with more than
5 % of its steps jumps is left as it is, with a warning: its scale is wrong (``POINT:UNITS``),
not a few of its samples. The implausible samples
become missing (NaN) and the gap handling of :mod:`gidsym.lab.kinematics` takes over: the
frames are NaN in the outputs and reported, the rest of the trial unchanged by them.

Why a speed and why 40 m/s: a threshold on a step between samples is one comparison per sample,
with no model of which markers form a rigid segment (the marker set may be any) and no
smoothing that real motion could trip. Human body points stay far below it: the feet in
sprinting reach ~20 m/s, the hand in overarm throwing ~25 m/s; the fastest position of the
trials in the project's data (``tests.helpers.DATA``: walk.c3d, 4.1 m/s, RTIL; the four c3d.org sample01
encodings ezc3d reads, 3.7 m/s, RSK1) is ten times slower (tests/lab/test_plausibility.py
reads every file and flags no sample). The points a system stores that are no positions
(``POINT:ANGLES``, ``FORCES``, ``MOMENTS``, ``POWERS``: walk.c3d's hip moment steps at 94
"m/s") are not checked (:class:`gidsym.lab.c3d.C3DFile`). Noise adds ``√2 σ · rate`` to a
step: 1 mm of noise at 1000 Hz is 1.4 m/s. A sample moved by 10 m at 100 Hz steps at 1000
m/s. What the check cannot see is a corruption smaller than ``MAX_SPEED / rate`` (0.4 m at
100 Hz, 4 cm at 1 kHz): within a body's reach in one frame.
"""

from __future__ import annotations

from typing import Dict, List, Mapping, Tuple

import numpy as np

#: A point moving faster than this (m/s) between two consecutive samples has jumped: no body
#: point does (module docstring).
MAX_SPEED = 40.0


#: A point with more of its steps jumps than this fraction is not corrected (a wrong scale, not
#: a few corrupt samples: :func:`implausible_samples`).
MAX_JUMP_FRACTION = 0.05


def jumps(x: np.ndarray, rate: float, max_speed: float = MAX_SPEED) -> Tuple[np.ndarray, np.ndarray]:
    """``(idx, jump)``: the frames of the finite samples of ``x`` (T, 3) (m) and, for each
    step between consecutive ones, True when its speed exceeds ``max_speed`` (m/s)."""
    idx = np.flatnonzero(np.all(np.isfinite(x), axis=1))
    if idx.size < 2:
        return idx, np.zeros(0, bool)
    with np.errstate(over="ignore", invalid="ignore"):
        step = np.linalg.norm(np.diff(x[idx], axis=0), axis=1)
        speed = step * rate / np.diff(idx)
    return idx, ~(speed <= max_speed)  # an overflowing step (inf) jumps too


def implausible(x: np.ndarray, rate: float, max_speed: float = MAX_SPEED) -> np.ndarray:
    """(T,) True at the samples of the trajectory ``x`` (T, 3) (m, frames at ``rate`` Hz) that
    the jump rule of the module docstring rejects."""
    out = np.any(np.isinf(x), axis=1)  # an infinite coordinate: no position at all (NaN: missing already)
    idx, jump = jumps(x, rate, max_speed)
    if not jump.any():
        return out
    cuts = np.flatnonzero(jump) + 1  # piece boundaries, in positions of idx
    bounds = list(zip(np.concatenate([[0], cuts]), np.concatenate([cuts, [idx.size]])))
    order = sorted(range(len(bounds)), key=lambda k: (-(bounds[k][1] - bounds[k][0]), k))
    trusted = np.zeros(idx.size, bool)
    a, b = bounds[order[0]]
    trusted[a:b] = True

    def joins(i: int, j: int) -> bool:  # samples idx[i], idx[j] (positions) within reach of each other
        with np.errstate(over="ignore", invalid="ignore"):
            d = float(np.linalg.norm(x[idx[j]] - x[idx[i]]))
        return d * rate / abs(int(idx[j]) - int(idx[i])) <= max_speed

    for k in order[1:]:
        a, b = bounds[k]
        before = np.flatnonzero(trusted[:a])
        after = np.flatnonzero(trusted[b:]) + b
        ok = (before.size == 0 or joins(int(before[-1]), a)) and (after.size == 0 or joins(b - 1, int(after[0])))
        if ok:
            trusted[a:b] = True
    out[idx[~trusted]] = True
    return out


def implausible_samples(points: Mapping[str, np.ndarray], rate: float, max_speed: float = MAX_SPEED
                        ) -> Tuple[Dict[str, np.ndarray], Dict[str, Tuple[int, int]]]:
    """``(flagged, erratic)`` for the points of ``points`` (name → (T, 3), m): ``flagged``, point
    name → the frames (sorted ints) of its implausible samples (:func:`implausible`);
    ``erratic``, point name → (jumps, steps) for the points with more than
    :data:`MAX_JUMP_FRACTION` of their steps jumps, which are not corrected: that is no
    trajectory with a few corrupt samples but a wrong scale (``POINT:UNITS`` m over millimetre
    data: every step 1000 times too long; :func:`gidsym.lab.c3d.check_lengths` names it) or a
    point that is not a position."""
    flagged: Dict[str, np.ndarray] = {}
    erratic: Dict[str, Tuple[int, int]] = {}
    for name, x in points.items():
        x = np.asarray(x, float)
        _, jump = jumps(x, rate, max_speed)
        if jump.sum() > MAX_JUMP_FRACTION * max(jump.size, 1):
            erratic[name] = (int(jump.sum()), int(jump.size))
            continue
        bad = implausible(x, rate, max_speed)
        if bad.any():
            flagged[name] = np.flatnonzero(bad)
    return flagged, erratic


def max_speeds(points: Mapping[str, np.ndarray], rate: float) -> List[Tuple[float, str]]:
    """``[(speed m/s, name)]``, fastest first: each point's largest step speed (a check of
    :data:`MAX_SPEED` against real data)."""
    out = []
    for name, x in points.items():
        idx = np.flatnonzero(np.all(np.isfinite(x), axis=1))
        if idx.size >= 2:
            s = np.linalg.norm(np.diff(x[idx], axis=0), axis=1) * rate / np.diff(idx)
            out.append((float(np.max(s)), name))
    return sorted(out, reverse=True)
