"""Plausibility of marker trajectories: samples no body could have reached, found before any
filtering (docs/method.md §6).

One corrupt sample (a marker at 10⁸ mm for one frame, a label swapped for a few frames) goes
through the zero-lag filter into every frame of the trial, and nothing says so. The check here
looks at each point's trajectory on its own, as the file stores it (markers and the model
points a system computes from them alike, and any other point the file stores as a position:
the limit is a human body's, not a ball's or a club head's):

* a *jump* is a step between two consecutive finite samples (across a gap too: the frames
  apart count) faster than :data:`MAX_SPEED` m/s;
* an infinite coordinate is implausible (a NaN one is missing already);
* a point whose typical step (the median step speed over its finite steps) is faster than
  :data:`MAX_SPEED` is left as it is, with a warning: its scale is wrong (``POINT:UNITS`` m
  over millimetre data makes every step 1000 times too long) or it is no position. Spikes and
  blocks do not move the median (a spike makes two fast steps, whatever the track's length);
* the jumps of any other point cut its trajectory into pieces; the piece with the most
  samples (the first of equal ones) is trusted, then every other piece, longest first, is
  kept when it joins the nearest trusted samples before and after it without a jump, or when
  it has more than :data:`MAX_PIECE_FRACTION` (a quarter) of the trusted piece's samples;
  else its samples are implausible. A fast step left between kept samples (a track cut into
  two long pieces by one step just above the limit, a fast object, a long label swap) is not
  corrected: a warning names the point and the frame after the step.

A one-frame spike is then that frame (the samples on either side join each other), a block of
frames moved away is that block, a label swap the shorter side of it when that side is short
(at most a quarter of the other). The implausible samples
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
100 Hz, 4 cm at 1 kHz): within a body's reach in one frame; nor a wrong scale on a point that
hardly moves (its typical step, noise × 1000, may stay below the limit: the leg's segment
lengths catch the unit, :func:`gidsym.lab.c3d.check_lengths`).
"""

from __future__ import annotations

from typing import Dict, Mapping, Tuple

import numpy as np

#: A point moving faster than this (m/s) between two consecutive samples has jumped: faster than
#: any point of a human body moves (a ball, a club head or a marker on a bat can: module docstring).
MAX_SPEED = 40.0


#: A piece of a trajectory cut off by jumps is implausible only if it has at most this fraction
#: of the samples of the trusted (longest) piece; a longer one is left as it is, with a warning
#: naming the fast step (:func:`check_point`).
MAX_PIECE_FRACTION = 0.25


def jumps(x: np.ndarray, rate: float, max_speed: float = MAX_SPEED) -> Tuple[np.ndarray, np.ndarray]:
    """``(idx, jump)``: the frames of the finite samples of ``x`` (T, 3) (m) and, for each
    step between consecutive ones, True when its speed exceeds ``max_speed`` (m/s)."""
    idx, speed = step_speeds(x, rate)
    return idx, ~(speed <= max_speed)  # an overflowing step (inf) jumps too


def step_speeds(x: np.ndarray, rate: float) -> Tuple[np.ndarray, np.ndarray]:
    """``(idx, speed)``: the frames of the finite samples of ``x`` (T, 3) (m) and the speed
    (m/s) of each step between consecutive ones (across a gap: over the frames apart)."""
    idx = np.flatnonzero(np.all(np.isfinite(x), axis=1))
    if idx.size < 2:
        return idx, np.zeros(0)
    with np.errstate(over="ignore", invalid="ignore"):
        step = np.linalg.norm(np.diff(x[idx], axis=0), axis=1)
        return idx, step * rate / np.diff(idx)


def check_point(x: np.ndarray, rate: float, max_speed: float = MAX_SPEED) -> Tuple[np.ndarray, np.ndarray]:
    """``(bad, fast)`` for the trajectory ``x`` (T, 3) (m, frames at ``rate`` Hz): ``bad`` (T,)
    True at the samples the rule of the module docstring rejects; ``fast``, the frames (sorted
    ints, the frame after the step) of the steps faster than ``max_speed`` that remain between
    the samples kept (pieces too long to be corrupt samples), left as they are."""
    out = np.any(np.isinf(x), axis=1)  # an infinite coordinate: no position at all (NaN: missing already)
    idx, jump = jumps(x, rate, max_speed)
    if not jump.any():
        return out, np.zeros(0, int)
    cuts = np.flatnonzero(jump) + 1  # piece boundaries, in positions of idx
    bounds = list(zip(np.concatenate([[0], cuts]), np.concatenate([cuts, [idx.size]])))
    order = sorted(range(len(bounds)), key=lambda k: (-(bounds[k][1] - bounds[k][0]), k))
    trusted = np.zeros(idx.size, bool)
    a, b = bounds[order[0]]
    trusted[a:b] = True
    longest = b - a

    def joins(i: int, j: int) -> bool:  # samples idx[i], idx[j] (positions) within reach of each other
        with np.errstate(over="ignore", invalid="ignore"):
            d = float(np.linalg.norm(x[idx[j]] - x[idx[i]]))
        return d * rate / abs(int(idx[j]) - int(idx[i])) <= max_speed

    for k in order[1:]:
        a, b = bounds[k]
        before = np.flatnonzero(trusted[:a])
        after = np.flatnonzero(trusted[b:]) + b
        ok = (before.size == 0 or joins(int(before[-1]), a)) and (after.size == 0 or joins(b - 1, int(after[0])))
        if ok or b - a > MAX_PIECE_FRACTION * longest:  # joins, or too long to be a corrupt stretch: kept
            trusted[a:b] = True
    out[idx[~trusted]] = True
    kept = x.copy()
    kept[out] = np.nan
    k_idx, k_jump = jumps(kept, rate, max_speed)
    return out, k_idx[1:][k_jump]


def implausible(x: np.ndarray, rate: float, max_speed: float = MAX_SPEED) -> np.ndarray:
    """(T,) True at the samples of the trajectory ``x`` (T, 3) (m, frames at ``rate`` Hz) that
    the rule of the module docstring rejects (:func:`check_point`)."""
    return check_point(x, rate, max_speed)[0]


def implausible_samples(points: Mapping[str, np.ndarray], rate: float, max_speed: float = MAX_SPEED
                        ) -> Tuple[Dict[str, np.ndarray], Dict[str, float], Dict[str, np.ndarray]]:
    """``(flagged, erratic, fast)`` for the points of ``points`` (name → (T, 3), m):
    ``flagged``, point name → the frames (sorted ints) of its implausible samples
    (:func:`check_point`), made missing by the caller; ``erratic``, point name → the median
    speed (m/s) of its steps, for the points whose typical step is faster than ``max_speed``:
    not corrected, since that is no trajectory with a few corrupt samples but a wrong scale
    (``POINT:UNITS`` m over millimetre data: every step 1000 times too long;
    :func:`gidsym.lab.c3d.check_lengths` names it for the leg) or a point that is not a
    position; ``fast``, point name → the frames of the fast steps left as they are (the pieces
    on both sides too long to be corrupt samples)."""
    flagged: Dict[str, np.ndarray] = {}
    erratic: Dict[str, float] = {}
    fast: Dict[str, np.ndarray] = {}
    for name, x in points.items():
        x = np.asarray(x, float)
        _, speed = step_speeds(x, rate)
        with np.errstate(invalid="ignore"):
            typical = float(np.median(speed)) if speed.size else 0.0
        if not typical <= max_speed:  # NaN (inf - inf steps) too
            erratic[name] = typical
            continue
        bad, left = check_point(x, rate, max_speed)
        if bad.any():
            flagged[name] = np.flatnonzero(bad)
        if left.size:
            fast[name] = left
    return flagged, erratic, fast
