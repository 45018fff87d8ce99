"""Force plates: channels → force, moment, centre of pressure, free moment; resampling; which
foot is on which plate.

Conventions (C3D types 1–4; docs/method.md §2, §6):

* The plate frame comes from its four corners (lab coordinates, in the order of
  ``FORCE_PLATFORM:CORNERS``): ``x`` along corner 2 → corner 1, ``y`` along corner 4 → corner 1
  made orthogonal, ``z = x × y`` (into the plate for the usual corner order); its origin on the
  working surface is the mean of the corners.
* ``FORCE_PLATFORM:ORIGIN`` is the position of that surface centre relative to the measurement
  origin of the transducer, in the plate frame; the surface lies above the transducer, so its
  ``z`` (the depth of the plate origin) is ≤ 0. A file storing the opposite vector (``z > 0``)
  is read with the vector negated: the rule ezc3d and BTK apply. Type 3 (Kistler) is the
  exception: its ORIGIN holds the sensor offsets ``a``, ``b`` (distances from the plate's
  y and x axes, c3d.org "TYPE-3") and the depth ``az0``; only ``az0`` is negated (ezc3d
  negates all three, which mirrors the CoP). Moments are moved from the
  transducer origin to the surface centre: ``M_c = M_o − origin × F``.
* Channels hold the action of the plate ON the subject (the ground reaction), as C3D files,
  ezc3d and BTK take them: its vertical component points up (``F_z < 0`` in the usual z-down
  plate frame; checked on ``walk.c3d`` against the lab's own ``GroundReactionForce``). A plate
  whose vertical force points down over its contact frames is taken to store the opposite
  action: it is negated and noted (:func:`orient_reaction`). Type 1: ``Fx Fy Fz Px Py Tz``
  (the centre of pressure directly, from the surface centre); type 2: ``Fx Fy Fz Mx My Mz``;
  type 3 (Kistler): ``fx12 fx34 fy14 fy23 fz1 fz2 fz3 fz4``, sensor offsets ``a, b`` and depth
  ``az0`` in ORIGIN; type 4: type 2 after the 6 × 6 ``CAL_MATRIX``.
* Centre of pressure on the surface, plate frame: ``(−M_y / F_z, M_x / F_z, 0)`` with the
  moments at the surface centre; undefined where ``|F_z|`` is below the contact threshold
  (default 20 N): there the force and moment are set to zero ("no contact"). Free moment:
  the moment about the CoP, ``M_c − CoP × F``, which is along the plate normal.
* The trial takes the ground reaction ON the foot as measured: ``grf = F``, ``grm`` = the free
  moment, at the CoP.
* Resampling to the kinematic rate: force and moment at the surface centre (linear in the
  channels) are resampled with ``scipy.signal.resample_poly`` (a zero-phase FIR anti-aliasing
  filter, Kaiser window β = 10), and only then the CoP and free moment computed: the CoP is a
  ratio and is not resampled itself.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Dict, List, Mapping, Sequence, Tuple

import numpy as np

from ..errors import DataError
from .arrays import finite_runs
from .notes import Note, info, warning
from .trial import Load

PLATE_TYPES = (1, 2, 3, 4)
CHANNELS = {1: 6, 2: 6, 3: 8, 4: 6}
DEFAULT_THRESHOLD_N = 20.0
#: Kaiser window of the resampling FIR: β = 10 keeps the passband within ~1e-6 and the
#: stopband below −90 dB (scipy's default β = 5: ~5e-4 ripple, measured in the tests).
KAISER_BETA = 10.0


#: A plate's corners may depart from a rectangle by this much (m), or this fraction of its
#: diagonal if larger: measured or rounded corners, never a moved one.
RECTANGLE_TOL_M = 0.005
RECTANGLE_TOL_REL = 0.01


class PlateGeometryError(DataError):
    """A plate's ``FORCE_PLATFORM:CORNERS`` do not form a rectangle."""


def rectangle_fault(corners: np.ndarray) -> Tuple[List[int], float, float] | None:
    """``None`` when the four corners (4, 3, in order round the plate) form a rectangle within
    :data:`RECTANGLE_TOL_M` or :data:`RECTANGLE_TOL_REL` of the diagonal; else ``(ks, d,
    tol)``: the corner(s) ``ks`` (0-based) that depart, by ``d`` m from the rectangle the other
    three make. One corner moved leaves a right angle at the opposite corner (and, moved along
    a side, at a neighbour too: then two corners explain the shape equally, both named)."""
    c = np.asarray(corners, float)
    diag = max(float(np.linalg.norm(c[0] - c[2])), float(np.linalg.norm(c[1] - c[3])))
    tol = max(RECTANGLE_TOL_M, RECTANGLE_TOL_REL * diag)
    devs = []
    for j in range(4):  # the rectangle of the three corners around j: corner j + 2 predicted
        u, v = c[j - 1] - c[j], c[(j + 1) % 4] - c[j]
        nu, nv = float(np.linalg.norm(u)), float(np.linalg.norm(v))
        square = abs(float(u @ v)) / max(nu, nv) if nu > 0 and nv > 0 else np.inf  # off-square (m)
        k = (j + 2) % 4
        dev = float(np.linalg.norm(c[k] - (c[j - 1] + c[(j + 1) % 4] - c[j])))
        devs.append((dev if square <= tol else dev + square, k))  # no right angle at j: a worse explanation
    best = min(d for d, _ in devs)
    if best <= tol:
        return None
    return sorted(k for d, k in devs if d <= best + 0.1 * tol), best, tol


@dataclass
class Plate:
    """Geometry of one plate, SI: ``corners`` (4, 3) lab (m); ``origin`` (3,) plate frame (m,
    the surface centre relative to the transducer origin, z ≤ 0); ``type`` 1–4;
    ``cal_matrix`` (6, 6) for type 4, applied to the raw channels, its output in N and
    ``moment_scale`` N·m per moment unit (C3D: N × the point unit, e.g. 1e-3 for N·mm).
    ``frame`` (3, 3) columns = plate axes in the lab; ``centre`` (3,) lab."""

    index: int
    type: int
    corners: np.ndarray
    origin: np.ndarray
    cal_matrix: np.ndarray | None = None
    moment_scale: float = 1.0

    def __post_init__(self) -> None:
        name = f"force plate {self.index}"
        if self.type not in PLATE_TYPES:
            raise DataError(f"{name}: type {self.type}: only types {PLATE_TYPES} are supported")
        c = np.asarray(self.corners, float)
        if c.shape != (4, 3) or not np.all(np.isfinite(c)):
            raise DataError(f"{name}: CORNERS: expected 4 finite lab points, got {c.tolist()}")
        x, y = c[0] - c[1], c[0] - c[3]
        z = np.cross(x, y)
        if not (np.linalg.norm(x) > 0 and np.linalg.norm(z) > 0):
            raise DataError(f"{name}: CORNERS {c.tolist()} do not span a plate")
        fault = rectangle_fault(c)
        if fault is not None:
            ks, dev, tol = fault
            which = " or ".join(f"corner {k + 1} {np.round(c[k], 4).tolist()} m" for k in ks)
            raise PlateGeometryError(
                f"{name}: CORNERS are not a rectangle: {which} is {dev * 1000:.1f} mm from where the other "
                f"three corners put it (tolerance {tol * 1000:.1f} mm)")
        y = np.cross(z, x)
        self.frame = np.stack([v / np.linalg.norm(v) for v in (x, y, z)], axis=1)
        self.centre = c.mean(axis=0)
        o = np.asarray(self.origin, float)
        if o.shape != (3,) or not np.all(np.isfinite(o)):
            raise DataError(f"{name}: ORIGIN: expected 3 finite numbers, got {o.tolist()}")
        if self.type == 1:
            o = np.array([0.0, 0.0, o[2]])
        if o[2] > 0:  # the opposite vector stored: flipped (type 3: a, b are distances, only az0 flips)
            o = np.array([o[0], o[1], -o[2]]) if self.type == 3 else -o
        self.origin = o
        self.corners = c
        if self.type == 4:
            C = None if self.cal_matrix is None else np.asarray(self.cal_matrix, float)
            if C is None or C.shape != (6, 6) or not np.all(np.isfinite(C)):
                raise DataError(f"{name}: type 4 needs a 6 × 6 FORCE_PLATFORM:CAL_MATRIX, got "
                                f"{None if C is None else C.shape}")
            self.cal_matrix = C


def plate_wrench(plate: Plate, channels: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Channels (N, k) in SI (N, N·m, m; type 4: raw, calibrated here) → force and moment at
    the surface centre, plate frame, (N, 3) each, with the channels' sign (the ground
    reaction, module docstring)."""
    ch = np.asarray(channels, float)
    k = CHANNELS[plate.type]
    if ch.ndim != 2 or ch.shape[1] != k:
        raise DataError(f"force plate {plate.index} (type {plate.type}): expected {k} channels, got {ch.shape}")
    o = plate.origin
    if plate.type == 1:
        F = ch[:, 0:3]
        cop = np.stack([ch[:, 3], ch[:, 4], np.zeros(len(ch))], axis=1)
        M = np.cross(cop, F) + np.stack([np.zeros(len(ch)), np.zeros(len(ch)), ch[:, 5]], axis=1)
        return F, M
    if plate.type == 3:
        fx12, fx34, fy14, fy23, fz1, fz2, fz3, fz4 = ch.T
        a, b = o[0], o[1]
        F = np.stack([fx12 + fx34, fy14 + fy23, fz1 + fz2 + fz3 + fz4], axis=1)
        M = np.stack([b * (fz1 + fz2 - fz3 - fz4), a * (-fz1 + fz2 + fz3 - fz4),
                      b * (-fx12 + fx34) + a * (fy14 - fy23)], axis=1)
        return F, M - np.cross(np.array([0.0, 0.0, o[2]]), F)
    data = ch @ plate.cal_matrix.T if plate.type == 4 else ch  # type: ignore[union-attr]
    F, M = data[:, :3], data[:, 3:] * (plate.moment_scale if plate.type == 4 else 1.0)
    return F, M - np.cross(o, F)


def centre_of_pressure(F: np.ndarray, M: np.ndarray, threshold_n: float = DEFAULT_THRESHOLD_N
                       ) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Plate frame, moments at the surface centre: ``(cop, free_moment, contact)``; ``cop``
    (N, 3) on the surface (z = 0) and ``free_moment`` (N, 3) along the normal, NaN where
    ``|F_z| < threshold_n`` (``contact`` (N,) False there)."""
    F, M = np.asarray(F, float), np.asarray(M, float)
    contact = np.abs(F[:, 2]) >= threshold_n
    with np.errstate(invalid="ignore", divide="ignore"):
        cop = np.stack([-M[:, 1] / F[:, 2], M[:, 0] / F[:, 2], np.zeros(len(F))], axis=1)
    cop[~contact] = np.nan
    free = M - np.cross(cop, F)
    free[:, :2] = 0.0  # exactly zero by construction of the CoP; rounding removed
    free[~contact] = np.nan
    return cop, free, contact


def resample(x: np.ndarray, rate_from: float, rate_to: float, what: str = "resampling") -> np.ndarray:
    """Resample along axis 0 from ``rate_from`` to ``rate_to`` (Hz) with anti-aliasing
    (``resample_poly``, rational ratio ``up/down``); output sample ``k`` is at time
    ``k / rate_to`` on the input's clock (sample 0 stays sample 0). Samples with a NaN (in any
    column) split the signal into runs of finite samples, each resampled on its own from its
    first sample on the output grid (a multiple of ``down``) to its last: the output samples
    not covered by a run are NaN, so a gap never spreads beyond its own time span."""
    x = np.asarray(x, float)
    if not (rate_from > 0 and rate_to > 0):
        raise DataError(f"{what} from {rate_from} Hz to {rate_to} Hz: rates must be positive")
    ratio = Fraction(rate_to / rate_from).limit_denominator(1000)
    if abs(float(ratio) - rate_to / rate_from) > 1e-9 * rate_to / rate_from:
        raise DataError(f"{what}: rates {rate_from:g} Hz → {rate_to:g} Hz: not a rational ratio with a "
                        "denominator ≤ 1000; resample the data before")
    if ratio == 1:
        return x.copy()
    from scipy import signal  # lazy: scipy.signal is slow to import (benchmarks/RESULTS.md)

    up, down = ratio.numerator, ratio.denominator
    rs = lambda v: signal.resample_poly(v, up, down, axis=0, padtype="line", window=("kaiser", KAISER_BETA))  # noqa: E731
    ok = np.all(np.isfinite(x.reshape(len(x), -1)), axis=1)
    if ok.all():
        return rs(x)
    n_out = -(-len(x) * up // down)
    out = np.full((n_out,) + x.shape[1:], np.nan)
    for a, b in finite_runs(ok):
        a0 = -(-a // down) * down  # first input sample on the output grid
        if a0 >= b:
            continue
        y = rs(x[a0:b])
        k0, k1 = a0 * up // down, (b - 1) * up // down + 1  # output samples within the run's span
        m = min(k1 - k0, len(y), n_out - k0)
        out[k0:k0 + m] = y[:m]
    return out


@dataclass
class PlateData:
    """One plate's wrench at the kinematic rate, lab frame, SI: ``F``, ``M`` (T, 3) the ground
    reaction at the plate's surface centre; ``cop``, ``free`` (T, 3) the CoP and the free
    moment (NaN without contact); ``contact`` (T,); ``notes``."""

    plate: Plate
    F: np.ndarray
    M: np.ndarray
    cop: np.ndarray
    free: np.ndarray
    contact: np.ndarray
    notes: List[Note] = field(default_factory=list)

    @property
    def name(self) -> str:
        return f"plate{self.plate.index}"


def process_plate(plate: Plate, channels: np.ndarray, analog_rate: float, rate: float, frames: int,
                  threshold_n: float = DEFAULT_THRESHOLD_N) -> PlateData:
    """Channels (N, k) SI at ``analog_rate`` → :class:`PlateData` at ``rate`` over ``frames``
    frames (the plate wrench resampled first, then the CoP; lab frame)."""
    F, M = plate_wrench(plate, channels)
    nan = ~np.all(np.isfinite(np.asarray(channels, float)), axis=0)
    notes: List[Note] = []
    if nan.any():
        bad = ~np.all(np.isfinite(np.asarray(channels, float)), axis=1)
        notes.append(warning(f"force plate {plate.index}: {int(bad.sum())} analog sample(s) missing (NaN) in its "
                             f"channel(s) {[int(j) + 1 for j in np.flatnonzero(nan)]} (of {len(nan)}): its wrench "
                             "is NaN over those times"))
    FM = resample(np.concatenate([F, M], axis=1), analog_rate, rate, f"force plate {plate.index}")
    if FM.shape[0] < frames:
        raise DataError(f"force plate {plate.index}: {channels.shape[0]} samples at {analog_rate:g} Hz "
                        f"cover {FM.shape[0]} frames at {rate:g} Hz, the kinematics {frames}")
    F, M = FM[:frames, :3], FM[:frames, 3:]
    cop, free, contact = centre_of_pressure(F, M, threshold_n)
    R, c = plate.frame, plate.centre
    out = PlateData(plate, F @ R.T, M @ R.T, cop @ R.T + c, free @ R.T, contact, notes)
    return orient_reaction(out)


def orient_reaction(d: PlateData) -> PlateData:
    """Make the plate's wrench the ground reaction: the vertical (−plate z, out of the floor)
    force during contact must push up; if its median points down the plate stored the action
    ON the plate, and the wrench is negated (noted)."""
    up = -d.plate.frame[:, 2]
    if d.contact.any() and np.median(d.F[d.contact] @ up) < 0:
        d.F, d.M, d.free = -d.F, -d.M, -d.free
        d.notes.append(info(f"{d.name}: vertical force points into the floor: the channels hold the action ON "
                            "the plate; negated to the ground reaction"))
    return d


# -- which foot is on which plate ------------------------------------------------------------------------
@dataclass
class Assignment:
    """``frames[foot]``: (T,) bool, frames where this plate's load acts on ``foot``;
    ``ambiguous`` (T,) contact frames with more than one foot on the plate (the load cannot be
    split between them); ``unassigned`` (T,) contact frames with no foot near; ``notes``."""

    frames: Dict[str, np.ndarray]
    ambiguous: np.ndarray
    unassigned: np.ndarray
    notes: List[Note]


def foot_distance(cop: np.ndarray, heel: np.ndarray, toe: np.ndarray, up: np.ndarray) -> np.ndarray:
    """Horizontal distance (T,) from the CoP to the heel–toe segment of a foot (lab, m)."""
    up = up / np.linalg.norm(up)
    flat = lambda v: v - (v @ up)[:, None] * up  # noqa: E731
    a, b, c = flat(heel), flat(toe), flat(cop)
    ab = b - a
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.clip(np.einsum("ij,ij->i", c - a, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    return np.linalg.norm(c - (a + s[:, None] * ab), axis=1)


def on_plate(plate: Plate, point: np.ndarray, up: np.ndarray, rate: float, stance: np.ndarray | None = None,
             height: float = 0.08, speed: float = 0.5, margin: float = 0.0) -> np.ndarray:
    """(T,) True where a foot point (T, 3) stands on the plate: its horizontal projection inside
    the plate outline (grown by ``margin`` m), and the foot in stance: ``stance`` (T,) when
    known (from gait events), else the point less than ``height`` m above the surface and
    slower than ``speed`` m/s (central differences)."""
    R = plate.frame
    local = (point - plate.centre) @ R
    half = np.max(np.abs((plate.corners - plate.centre) @ R), axis=0)
    with np.errstate(invalid="ignore"):
        inside = (np.abs(local[:, 0]) <= half[0] + margin) & (np.abs(local[:, 1]) <= half[1] + margin)
    if stance is not None:
        return inside & np.asarray(stance, bool)
    u = up / np.linalg.norm(up)
    return inside & grounded(point, u, float(plate.centre @ u), rate, height, speed)


def grounded(point: np.ndarray, up: np.ndarray, level: float, rate: float, height: float = 0.08,
             speed: float = 0.5) -> np.ndarray:
    """(T,) True where a foot point (T, 3, lab, m) is on the ground: less than ``height`` m
    above the floor at ``level`` (m along the unit vector ``up``) and slower than ``speed``
    m/s (central differences); False where the point is missing."""
    up = up / np.linalg.norm(up)
    with np.errstate(invalid="ignore"):
        low = point @ up - level < height
        v = np.linalg.norm(np.gradient(point, 1.0 / rate, axis=0), axis=1) if len(point) > 1 else np.zeros(len(point))
        return low & (v < speed)


@dataclass
class Foot:
    """A foot for the plate assignment: ``heel``, ``toe`` (T, 3) lab points (m); ``stance``
    (T,) bool from gait events, or ``None`` (then judged from the heel and toe motion)."""

    heel: np.ndarray
    toe: np.ndarray
    stance: np.ndarray | None = None


def assign_feet(data: PlateData, feet: Dict[str, Foot], up: np.ndarray, rate: float,
                radius: float = 0.08, margin: float = 0.0) -> Assignment:
    """Decide frame by frame which foot a plate's load acts on. At a contact frame
    (``|F_z| ≥`` threshold): the feet standing on the plate (:func:`on_plate`: heel or toe
    inside its outline ``FORCE_PLATFORM:CORNERS`` grown by ``margin`` m, in stance); exactly
    one, with the CoP under it (within ``radius`` m of its heel–toe segment, horizontally) →
    that foot; one with the CoP not under it → in doubt: the load is NaN on that foot
    (``ambiguous``); several → ambiguous (the wrench of two feet cannot be split: NaN for
    them); none → unassigned (no foot gets the load, whatever the CoP's distance to a foot off
    the plate). Each contact interval is summarised in ``notes``, naming the plate and the frames."""
    T = len(data.contact)
    names = list(feet)
    frames = {f: np.zeros(T, bool) for f in names}
    ambiguous = np.zeros(T, bool)
    doubt = np.zeros(T, bool)
    unassigned = np.zeros(T, bool)
    stand = {f: on_plate(data.plate, ft.heel, up, rate, ft.stance, margin=margin)
             | on_plate(data.plate, ft.toe, up, rate, ft.stance, margin=margin) for f, ft in feet.items()}
    dist = {f: foot_distance(data.cop, ft.heel, ft.toe, up) for f, ft in feet.items()}
    notes: List[Note] = []
    for a, b in finite_runs(data.contact):
        for k in range(a, b):
            on = [f for f in names if stand[f][k]]
            if len(on) == 1:
                frames[on[0]][k] = True
                if not dist[on[0]][k] <= radius:  # NaN distance (a marker missing): in doubt too
                    ambiguous[k] = doubt[k] = True
            elif len(on) > 1:
                ambiguous[k] = True
                for f in on:
                    frames[f][k] = True
            else:
                unassigned[k] = True
        span = f"{data.name} contact frames {a}–{b - 1}"
        parts = [f"{f} {int((frames[f][a:b] & ~ambiguous[a:b]).sum())}" for f in names if frames[f][a:b].any()]
        msg = f"{span}: " + (", ".join(parts) + " frame(s)" if parts else "no foot")
        left_out = bool(ambiguous[a:b].any() or unassigned[a:b].any())  # frames whose load is NaN or not applied
        two = ambiguous[a:b] & ~doubt[a:b]
        if two.any():
            both = " and ".join(f for f in names if (frames[f][a:b] & two).any())
            msg += (f"; {int(two.sum())} frame(s) with {both} both on the plate: the load cannot be "
                    "split, NaN there")
        if doubt[a:b].any():
            who = " and ".join(f for f in names if (frames[f][a:b] & doubt[a:b]).any())
            ks = np.flatnonzero(doubt[a:b]) + a
            msg += (f"; {len(ks)} frame(s) ({frame_list(ks)}) with the {who} foot over the plate but the CoP not "
                    f"under it (more than {radius:g} m from its heel–toe line): NaN there")
        if unassigned[a:b].any():
            ks = np.flatnonzero(unassigned[a:b]) + a
            msg += f"; {len(ks)} frame(s) ({frame_list(ks)}) with no foot on the plate: load not applied"
        notes.append(warning(msg) if left_out else info(msg))
    return Assignment(frames, ambiguous, unassigned, notes)


def frame_list(ks: np.ndarray) -> str:
    """Frames (sorted ints) as runs: ``"15–28, 40"``."""
    runs: List[str] = []
    start = prev = int(ks[0])
    for k in [int(x) for x in ks[1:]] + [None]:
        if k is not None and k == prev + 1:
            prev = k
            continue
        runs.append(f"{start}–{prev}" if prev > start else f"{start}")
        if k is not None:
            start = prev = k
    return "frames " + ", ".join(runs)


class UnitError(DataError):
    """A plate channel's unit label is not a unit of its kind (force, moment, length)."""


def plate_channels(plate_index: int, channel_numbers: Sequence[int], analogs: np.ndarray,
                   labels: Sequence[str], units: Sequence[str], position_scale: float, ptype: int,
                   assume: Dict[str, float] | None = None) -> np.ndarray:
    """Pick a plate's analog channels (1-based numbers) and bring them to SI using each
    channel's unit (N; N·mm or N·m; mm or m; the aliases of :data:`UNIT_ALIASES`): (N, k).
    ``assume``: kind (``"force"``, ``"moment"``, ``"length"``) → SI factor used instead of the
    labels (the labels are not units, or the user overrides them); else a label that is not a
    unit of its kind raises :class:`UnitError`. Type 4 channels are returned raw (often
    volts): its calibration matrix applies to them (:func:`plate_wrench`)."""
    k = CHANNELS[ptype]
    nums = list(channel_numbers)[:k]
    if len(nums) < k or any(c < 1 or c > analogs.shape[0] for c in nums):
        raise DataError(f"force plate {plate_index}: FORCE_PLATFORM:CHANNEL {list(channel_numbers)} does not "
                        f"name {k} of the {analogs.shape[0]} analog channels")
    if ptype == 4:
        return np.asarray(analogs[[c - 1 for c in nums]], float).T
    out = np.empty((analogs.shape[1], k))
    for j, c in enumerate(nums):
        unit = (units[c - 1] if c - 1 < len(units) else "").strip()
        label = labels[c - 1] if c - 1 < len(labels) else "?"
        kind = _channel_kind(ptype, j)
        scale = assume[kind] if assume is not None else _unit_scale(
            unit, kind, position_scale, f"force plate {plate_index} channel {c} ({label})")
        out[:, j] = analogs[c - 1] * scale
    return out


def channel_units(channel_numbers: Sequence[int], units: Sequence[str], ptype: int) -> List[Tuple[str, str]]:
    """``[(kind, unit label), ...]`` of a plate's channels (1-based numbers)."""
    return [(_channel_kind(ptype, j), (units[c - 1] if 0 < c <= len(units) else "").strip())
            for j, c in enumerate(list(channel_numbers)[:CHANNELS[ptype]])]


def _channel_kind(ptype: int, j: int) -> str:
    if ptype == 1:
        return ("force", "force", "force", "length", "length", "moment")[j]
    if ptype == 3:
        return "force"
    return "force" if j < 3 else "moment"


_SCALES = {
    "force": {"N": 1.0, "kN": 1e3, "": 1.0},
    "moment": {"Nmm": 1e-3, "N.mm": 1e-3, "N*mm": 1e-3, "Nm": 1.0, "N.m": 1.0, "N*m": 1.0, "Nmm.": 1e-3},
    "length": {"mm": 1e-3, "m": 1.0, "cm": 1e-2},
}
#: Unit labels that name a unit in other words (lower case; c3d.org samples: ``nt``, ``ntmm``).
UNIT_ALIASES = {"n": "N", "nt": "N", "newton": "N", "newtons": "N", "kn": "kN",
                "ntmm": "Nmm", "nmm": "Nmm", "n-mm": "Nmm", "n mm": "Nmm", "n·mm": "Nmm",
                "ntm": "Nm", "nm": "Nm", "n-m": "Nm", "n m": "Nm", "n·m": "Nm"}


def _unit_scale(unit: str, kind: str, position_scale: float, what: str) -> float:
    if kind == "moment" and unit == "":
        return position_scale  # N × the point unit, as C3D readers assume
    if kind == "length" and unit == "":
        return position_scale
    table = _SCALES[kind]
    u = unit if unit in table else UNIT_ALIASES.get(unit.lower(), unit)
    if u not in table:
        raise UnitError(f"{what}: unit {unit!r}: expected a {kind} unit among {sorted(k for k in table if k)}")
    return table[u]


def known_unit(unit: str, kind: str) -> bool:
    """``unit`` is a unit of ``kind`` as :func:`plate_channels` reads it (aliases included)."""
    table = _SCALES[kind]
    return unit == "" or unit in table or UNIT_ALIASES.get(unit.lower(), unit) in table


def unit_alias(unit: str, kind: str) -> str | None:
    """The unit an alias label names (``"nt"`` → ``"N"``), else None (a unit as written, or none)."""
    if unit in _SCALES[kind]:
        return None
    u = UNIT_ALIASES.get(unit.lower())
    return u if u in _SCALES[kind] else None


def parse_plate_units(spec: str, position_scale: float) -> Dict[str, float]:
    """``--plate-units``: ``"N"`` (forces in N, moments in N × the point unit, lengths in the
    point unit: what ``ANALOG:SCALE`` gives in a C3D file), ``"N,Nmm"``, ``"N,Nm"``,
    ``"kN,Nm"``… (force, moment) → SI factors per channel kind."""
    parts = [p.strip() for p in str(spec).split(",")]
    try:
        force = _SCALES["force"][UNIT_ALIASES.get(parts[0].lower(), parts[0])]
        moment = (position_scale if len(parts) == 1
                  else _SCALES["moment"][UNIT_ALIASES.get(parts[1].lower(), parts[1])])
        if len(parts) > 2 or not parts[0]:
            raise KeyError(spec)
    except KeyError:
        raise DataError(f"plate units {spec!r}: expected FORCE or FORCE,MOMENT among N, kN and Nmm, Nm "
                        "(e.g. 'N' = N and N × the point unit, 'N,Nmm')") from None
    return {"force": force, "moment": moment, "length": position_scale}


# -- filtering the loads as the kinematics -----------------------------------------------------------------
def filtered_load(load: Load, low_pass: Callable[[np.ndarray, str], np.ndarray], up: np.ndarray, name: str,
                  threshold_n: float = DEFAULT_THRESHOLD_N) -> Load:
    """``load`` (a :class:`gidsym.lab.trial.Load`) low-passed by ``low_pass`` (the trial's
    kinematic filter, :meth:`gidsym.lab.kinematics.Differentiator.filter`: the same Butterworth,
    order and cut-off, zero lag, run by run of finite frames), ``--filter-loads``
    (docs/method.md §12).

    What is filtered is the wrench at a point ``O`` fixed in the laboratory (the median point of
    application of the loaded frames): the force ``F`` and ``M_O = grm + (cop − O) × F``, both
    linear in the plate's channels, so this is the filter applied to the plate signals (any
    fixed point gives the same filtered wrench). The CoP is not filtered (a ratio, undefined
    off the plate): the point of application of the filtered wrench is its centre of pressure
    on the horizontal plane through ``O``, ``O + (up × M_O) / (F·up)``, where ``|F·up| ≥
    threshold_n``, with the free moment ``M_O − (cop − O) × F`` there; elsewhere ``O`` and
    ``M_O`` (the same wrench). Missing (NaN) frames stay NaN."""
    cop, grf, grm = (np.asarray(a, float) for a in (load.cop, load.grf, load.grm))
    loaded = np.all(np.isfinite(cop), axis=1) & (np.linalg.norm(np.nan_to_num(grf), axis=1) > 0)
    pts = cop[loaded] if loaded.any() else cop[np.all(np.isfinite(cop), axis=1)]
    O = np.median(pts, axis=0) if len(pts) else np.zeros(3)
    M_O = grm + np.cross(cop - O, grf)
    FM = low_pass(np.concatenate([grf, M_O], axis=1), f"load {name!r}")
    F, M = FM[:, :3], FM[:, 3:]
    up = np.asarray(up, float) / np.linalg.norm(up)
    Fv = F @ up
    with np.errstate(invalid="ignore"):
        on = np.abs(Fv) >= threshold_n
    r = np.zeros_like(F)
    r[on] = np.cross(up, M[on]) / Fv[on, None]
    new_cop = O + r
    new_grm = M - np.cross(r, F)
    nan = ~np.all(np.isfinite(FM), axis=1)
    new_cop[nan] = np.nan
    return Load(cop=new_cop, grf=F, grm=new_grm, segment=load.segment)


def filtered_loads(loads: Mapping[str, Load], low_pass: Callable[[np.ndarray, str], np.ndarray],
                   gravity: np.ndarray, threshold_n: float = DEFAULT_THRESHOLD_N) -> Dict[str, Load]:
    """Every load of a trial through :func:`filtered_load`, ``up`` = ``−gravity``."""
    up = -np.asarray(gravity, float)
    return {k: filtered_load(ld, low_pass, up, k, threshold_n) for k, ld in loads.items()}
