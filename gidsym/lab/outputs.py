"""What users read out of a processed trial (docs/method.md §7).

Joint forces and moments in the ICS, in the proximal or the distal SCS, or in the joint
coordinate system (JCS) with the non-orthogonal or the orthogonal projection; normalisation
by body mass or body weight × height; joint power; time normalisation to 0–100 % of a gait
cycle found from the foot-strike events.

Array-level functions come first (numpy, frames on the first axis, vectors on the last, no
other gidsym module needed), then the Result-level functions used by
``gidsym.process(...).joint_wrench()``, ``.power()`` and by the CLI, on a
:class:`gidsym.lab.process.Result`.

**Which wrench, which sign.** ``F_i``, ``M_i`` is the wrench exerted BY the proximal segment
(the parent, ``i + 1`` in a serial chain) ON the distal segment ``i``, at the joint point
``P_i`` (the distal segment's SCS origin). It is the *net internal* joint force and moment as
it acts on the distal segment — the resultant of the muscles, ligaments and contact forces
crossing the joint, the convention of Winter's textbook and of Dumas's toolbox. The *external*
moment convention used in some clinical reports (e.g. "external knee adduction moment", the
moment of the ground reaction and inertia about the joint), and the action of the distal
segment on the proximal one, are both ``−M``: negate to read them. A positive JCS component
``M_k`` turns the distal segment in the positive sense about ``e_k`` (right-hand rule);
what that is anatomically (flexion, adduction, ...) depends on the joint and the side:
:mod:`gidsym.lab.conventions` names it, and gives the moments in named sign conventions
(``Result.joint_moments(convention=...)``).

**NaN.** A NaN frame stays NaN in its frame only, and so does a frame where a JCS is
degenerate (``e1`` parallel to ``e3``: the floating axis is undefined); nothing warns.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Dict, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from ..errors import InputError
from .arrays import unit
from .events import Cycle, event_kind, event_times, foot_strikes, gait_cycles  # noqa: F401  (re-exported: gidsym.lab.outputs.gait_cycles)
from .trial import SEQUENCES, default_sequence  # noqa: F401  (re-exported: gidsym.lab.outputs.default_sequence)

if TYPE_CHECKING:  # the Result-level functions take the Result whose methods call them
    from .process import Result

Array = np.ndarray

FRAMES = ("jcs", "ics", "proximal", "distal")
PROJECTIONS = ("non-orthogonal", "orthogonal")
NORMALISATIONS = ("mass", "weight", "weight-height")

#: |e1 × e3| (unit axes) below which the floating axis is undefined and the frame is NaN.
DEGENERATE = 1e-9


# --------------------------------------------------------------------------------------------
# array level
# --------------------------------------------------------------------------------------------
def _vec3(name: str, v: object) -> Array:
    a = np.asarray(v, dtype=float)
    if a.ndim < 1 or a.shape[-1] != 3:
        raise InputError(f"{name}: expected an array of 3-vectors (..., 3), got shape {a.shape}")
    return a


def _mat3(name: str, R: object) -> Array:
    a = np.asarray(R, dtype=float)
    if a.ndim < 2 or a.shape[-2:] != (3, 3):
        raise InputError(f"{name}: expected rotation matrices (..., 3, 3), got shape {a.shape}")
    return a


def _dot(a: Array, b: Array) -> Array:
    return np.einsum("...k,...k->...", a, b)


def to_frame(v: Array, R: Array) -> Array:
    """Components in a segment's SCS of ICS vectors: ``Rᵀ v``.

    ``v`` (..., 3) ICS; ``R`` (..., 3, 3) SCS → ICS (its columns are the SCS axes in the ICS).
    """
    v, R = _vec3("v", v), _mat3("R", R)
    return np.einsum("...ji,...j->...i", R, v)


def jcs_axes(R_proximal: Array, R_distal: Array, sequence: str,
             w_proximal: Optional[Array] = None) -> Tuple[Array, Array, Array]:
    """The JCS axes ``(e1, e2, e3)`` of the joint between a distal and a proximal segment.

    docs/method.md §7: ``e1`` is the flexion axis of the proximal segment, its Z axis
    (``R_proximal[..., :, 2]``), or its natural-coordinate ``w`` vector when ``w_proximal`` is
    given (made unit); ``e3`` is the distal segment's X axis for ``sequence="zyx"`` (ankle,
    wrist), its Y axis for ``"zxy"`` (knee, hip, elbow, shoulder); ``e2`` is the floating axis,
    ``unit(e1 × e3)`` for ``"zyx"``, ``unit(e3 × e1)`` for ``"zxy"``. ``e1`` and ``e3`` are unit
    and in general not orthogonal; ``e2`` is orthogonal to both.

    ``R_proximal``, ``R_distal`` (T, 3, 3) SCS → ICS; ``w_proximal`` (T, 3) ICS. Returns three
    (T, 3) arrays in the ICS. Frames where ``e1 ∥ e3`` (``|e1 × e3| < 1e-9``) are NaN.
    """
    Rp, Rd = _mat3("R_proximal", R_proximal), _mat3("R_distal", R_distal)
    if sequence not in SEQUENCES:
        raise InputError(f"JCS sequence {sequence!r}: expected one of {SEQUENCES} "
                         "('zyx' at the ankle and the wrist, 'zxy' elsewhere)")
    if w_proximal is None:
        e1 = Rp[..., :, 2]
    else:
        e1 = unit(_vec3("w_proximal", w_proximal))
    e3 = Rd[..., :, 0] if sequence == "zyx" else Rd[..., :, 1]
    e2 = unit(np.cross(e1, e3) if sequence == "zyx" else np.cross(e3, e1), tiny=DEGENERATE)
    e1, e3 = np.broadcast_arrays(e1, e3)
    return np.array(e1), e2, np.array(e3)


def projection_matrix(e1: Array, e2: Array, e3: Array, projection: str = "non-orthogonal") -> Array:
    """The (..., 3, 3) matrix ``A`` giving JCS components ``c = A v`` of an ICS vector ``v``.

    ``"non-orthogonal"``: the rows are the dual basis of ``(e1, e2, e3)``, from the mixed
    products of docs/method.md §7: ``A_1 = (e2 × e3) / ((e1 × e2)·e3)``, ``A_2 = (e3 × e1) / (...)``,
    ``A_3 = (e1 × e2) / (...)``, so that ``v = c_1 e1 + c_2 e2 + c_3 e3`` exactly.
    ``"orthogonal"``: the rows are ``e1, e2, e3`` (``c_k = v·e_k``). NaN where the axes are
    coplanar (``|(e1 × e2)·e3| < 1e-9``) or NaN.
    """
    e1, e2, e3 = _vec3("e1", e1), _vec3("e2", e2), _vec3("e3", e3)
    if projection == "orthogonal":
        return np.stack(np.broadcast_arrays(e1, e2, e3), axis=-2)
    if projection != "non-orthogonal":
        raise InputError(f"projection {projection!r}: expected one of {PROJECTIONS}")
    c12, c23, c31 = np.cross(e1, e2), np.cross(e2, e3), np.cross(e3, e1)
    det = _dot(c12, e3)[..., None]
    ok = np.abs(det) >= DEGENERATE
    with np.errstate(invalid="ignore", divide="ignore"):
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), np.nan)
    return np.stack(np.broadcast_arrays(c23 * inv, c31 * inv, c12 * inv), axis=-2)


def project(v: Array, e1: Array, e2: Array, e3: Array, projection: str = "non-orthogonal") -> Array:
    """Components ``(c1, c2, c3)`` (..., 3) of ICS vectors ``v`` (..., 3) on the axes ``e1, e2, e3``.

    ``"non-orthogonal"``: ``v = c1 e1 + c2 e2 + c3 e3`` (mixed products, docs/method.md §7);
    ``"orthogonal"``: ``c_k = v·e_k``. The two agree when the axes are orthonormal.
    """
    v = _vec3("v", v)
    return np.einsum("...kj,...j->...k", projection_matrix(e1, e2, e3, projection), v)


def project_cov(cov: Array, A: Array) -> Array:
    """Standard deviations (..., 3) of the components ``c = A v`` of a vector ``v`` whose ICS
    components have the covariance ``cov`` (..., 3, 3): ``σ_c,k = sqrt((A Σ Aᵀ)_kk)``. The
    components of a wrench are correlated (one uncertain parameter moves all three), so the
    full covariance is needed, not the three deviations alone."""
    C = _mat3("cov", cov)
    var = np.einsum("...kj,...jl,...kl->...k", np.asarray(A, dtype=float), C, np.asarray(A, dtype=float))
    return np.sqrt(np.maximum(var, 0.0))


def coincident_velocity(pdot_body: Array, omega_body: Array, p_body: Array, point: Array) -> Array:
    """Velocity (ICS, m/s) of the material point of a rigid body that is at ``point`` now:
    ``ṗ + ω × (point − p)``, with ``p`` the body's SCS origin and ``ṗ`` its velocity."""
    return _vec3("pdot", pdot_body) + np.cross(_vec3("omega", omega_body),
                                               _vec3("point", point) - _vec3("p", p_body))


def joint_power_terms(F: Array, M: Array, omega_distal: Array, omega_proximal: Array,
                      pdot_distal: Array, pdot_proximal: Array, p_distal: Array,
                      p_proximal: Array) -> Tuple[Array, Array]:
    """Rotational and translational joint power (W), (...) each.

    The joint wrench ``(F, M)`` (ICS) acts ON the distal segment at its origin ``P`` = ``p_distal``
    BY the proximal segment, whose material point at ``P`` receives the reaction ``(−F, −M)``.
    The power of the pair (what the joint's structures deliver to the two segments, > 0 when
    generating energy, < 0 when absorbing it) is

    ``M·ω_d + F·ṗ_d − M·ω_p − F·(ṗ_p + ω_p × (p_d − p_p))``
    ``= M·(ω_d − ω_p)`` (rotational, docs/method.md §7) ``+ F·v_rel`` (translational),

    ``v_rel`` the velocity of ``P`` relative to the proximal segment. When the joint centre is
    fixed in both segments, ``v_rel = 0`` and only the rotational term remains.
    """
    F, M = _vec3("F", F), _vec3("M", M)
    rot = _dot(M, _vec3("omega_distal", omega_distal) - _vec3("omega_proximal", omega_proximal))
    v_rel = _vec3("pdot_distal", pdot_distal) - coincident_velocity(pdot_proximal, omega_proximal,
                                                                    p_proximal, p_distal)
    return rot, _dot(F, v_rel)


def normalise(x: Array, body_mass: Optional[float], by: str = "mass", height: Optional[float] = None,
              gravity: float = 9.81) -> Array:
    """``x`` divided by body mass (``by="mass"``: N/kg, N·m/kg, W/kg), body weight
    (``"weight"``: ``x / (m g)``) or body weight × height (``"weight-height"``:
    ``x / (m g h)``, dimensionless for a moment; ×100 gives the usual %BW·h)."""
    if by not in NORMALISATIONS:
        raise InputError(f"normalisation {by!r}: expected one of {NORMALISATIONS}")
    m = float(body_mass) if body_mass is not None else float("nan")
    if not (np.isfinite(m) and m > 0):
        raise InputError(f"body mass {body_mass!r}: expected a finite mass > 0 (kg) to normalise")
    scale = m
    if by in ("weight", "weight-height"):
        if not (np.isfinite(gravity) and gravity > 0):
            raise InputError(f"gravity {gravity!r}: expected |g| > 0 (m/s²)")
        scale *= gravity
    if by == "weight-height":
        h = float(height) if height is not None else float("nan")
        if not (np.isfinite(h) and h > 0):
            raise InputError(f"height {height!r}: expected a finite height > 0 (m) to normalise "
                             "by body weight × height")
        scale *= h
    return np.asarray(x, dtype=float) / scale


def time_normalise(x: Array, time: Array, start: float, end: float, points: int = 101) -> Array:
    """Resample ``x`` (T, ...) between ``start`` and ``end`` (s) on ``points`` instants equally
    spaced from 0 to 100 % (linear interpolation in time). Returns (points, ...).

    ``time`` (T,) strictly increasing. ``start`` and ``end`` may lie up to half a frame outside
    the recorded times (events are not sampled on frames): the value is then the nearest
    frame's. A NaN sample makes the interpolated instants that depend on it NaN.
    """
    x = np.asarray(x, dtype=float)
    t = np.asarray(time, dtype=float)
    if t.ndim != 1 or t.size < 2 or x.shape[:1] != t.shape:
        raise InputError(f"time_normalise: time must be (T,) with T ≥ 2 matching x (T, ...); got "
                         f"time {t.shape}, x {x.shape}")
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise InputError("time_normalise: time must be finite and strictly increasing")
    if int(points) != points or points < 2:
        raise InputError(f"time_normalise: points={points!r}, expected an integer ≥ 2")
    start, end = float(start), float(end)
    half = 0.5 * float(np.min(np.diff(t)))
    if not (np.isfinite(start) and np.isfinite(end) and start < end):
        raise InputError(f"time_normalise: cycle [{start}, {end}] s: expected start < end")
    if start < t[0] - half or end > t[-1] + half:
        raise InputError(f"time_normalise: cycle [{start:.4f}, {end:.4f}] s lies outside the "
                         f"recorded times [{t[0]:.4f}, {t[-1]:.4f}] s")
    ts = np.linspace(start, end, int(points))
    flat = x.reshape(len(t), -1)
    out = np.empty((len(ts), flat.shape[1]))
    for k in range(flat.shape[1]):
        out[:, k] = np.interp(ts, t, flat[:, k])
    return out.reshape((len(ts),) + x.shape[1:])


def axis_labels(frame: str) -> Tuple[str, str, str]:
    """Component names of a frame: ``e1 e2 e3`` (JCS), ``X Y Z`` (ICS), ``x y z`` (SCS)."""
    return {"jcs": ("e1", "e2", "e3"), "ics": ("X", "Y", "Z")}.get(frame, ("x", "y", "z"))


# --------------------------------------------------------------------------------------------
# Result level
# --------------------------------------------------------------------------------------------
#: What a cycle argument may be: ``None`` (the first complete cycle of the events), an index
#: into the complete cycles, a :class:`Cycle`, or a ``(start, end)`` pair in s.
CycleSpec = Union[None, int, Cycle, Tuple[float, float]]


def _wrench_shape(result: Result) -> Tuple[int, int]:
    """``(T, n)`` of ``result.F`` (T, n, 3), checked."""
    F = np.asarray(result.F)
    if F.ndim != 3 or F.shape[2] != 3:
        raise InputError(f"result.F: expected (T, n, 3), got {F.shape}")
    return F.shape[0], F.shape[1]


def _parents(result: Result, n: int) -> Tuple[int, ...]:
    """Index of each segment's proximal neighbour (−1: the segment above the chain)."""
    parents = result.parents
    if len(parents) != n:
        raise InputError(f"result.chain has {len(parents)} segments, result.F {n}")
    return parents


def joint_names(result: Result) -> Tuple[str, ...]:
    """One name per joint, in chain order (joint i is the proximal joint of segment i):
    ``result.trial.joint_names`` (by default ``"<segment>_<parent>"``,
    :func:`gidsym.lab.trial.default_joint_names`)."""
    _, n = _wrench_shape(result)
    names = tuple(str(s) for s in result.trial.joint_names)
    if len(names) != n:
        raise InputError(f"trial.joint_names has {len(names)} names for {n} segments: "
                         "expected one joint per segment, in chain order")
    return names


def joint_sequences(result: Result) -> Tuple[str, ...]:
    """The JCS sequence of each joint: ``result.trial.joint_sequences`` (aligned with the
    joints; by default :func:`default_sequence` of each joint's name)."""
    names = joint_names(result)
    out = tuple(str(s) for s in result.trial.joint_sequences)
    if len(out) != len(names):
        raise InputError(f"trial.joint_sequences has {len(out)} entries for joints {names}")
    for j, s in zip(names, out):
        if s not in SEQUENCES:
            raise InputError(f"joint {j!r}: JCS sequence {s!r}, expected one of {SEQUENCES}")
    return out


def _attitudes(result: Result, T: int, n: int) -> Array:
    """``result.R`` (T, n, 3, 3) SCS → ICS, checked."""
    R = _mat3("result.R", result.R)
    if R.shape != (T, n, 3, 3):
        raise InputError(f"result.R: expected (T, n, 3, 3) = {(T, n, 3, 3)}, got {R.shape}")
    return R


def _shaped(name: str, value: Array, shape: Tuple[int, ...]) -> Array:
    """``value`` as a float array of ``shape``, checked."""
    a = np.asarray(value, dtype=float)
    if a.shape != shape:
        raise InputError(f"{name}: expected shape {shape}, got {a.shape}")
    return a


def _optional(name: str, value: Optional[Array], shape: Tuple[int, ...]) -> Optional[Array]:
    """:func:`_shaped`, None staying None (data the trial may not have)."""
    return None if value is None else _shaped(name, value, shape)


def _proximal_attitudes(result: Result, R: Array, parents: Sequence[int], frame: str) -> Array:
    """(T, n, 3, 3): the attitude of each joint's proximal segment (the parent's ``R``, the
    segment above's for the top joint)."""
    T = R.shape[0]
    R_proximal = np.empty_like(R)
    R_above = None
    for i, j in enumerate(parents):
        if j >= 0:
            R_proximal[:, i] = R[:, j]
            continue
        if R_above is None:
            R_above = _optional("R_above", result.attitude_above, (T, 3, 3))
        if R_above is None:
            seg = result.segments[i]
            raise InputError(
                f"frame {frame!r}: joint {joint_names(result)[i]!r}, between segment {seg!r} (the "
                "top of the chain) and the segment above it, needs the attitude of that segment "
                "(trial.R_above, e.g. the pelvis for the hip), and the trial has none: add that "
                "segment to the trial or ask for frame 'ics' or 'distal'")
        R_proximal[:, i] = R_above
    return R_proximal


def joint_axes(result: Result) -> Tuple[Array, Array, Array]:
    """JCS axes ``(e1, e2, e3)``, each (T, n, 3) ICS, of every joint (see :func:`jcs_axes`).

    Joint i joins segment i (distal) and its parent (proximal; the segment above,
    ``result.attitude_above``, for the top of the chain). ``e1`` is the proximal segment's
    ``w`` when ``result.w_axes`` (T, n + 1, 3; index n is the segment above) is given (the
    axes filtered as ``result.R`` was, else the trial's, see :class:`gidsym.lab.process.Result`).
    """
    T, n = _wrench_shape(result)
    R = _attitudes(result, T, n)
    parents = _parents(result, n)
    R_proximal = _proximal_attitudes(result, R, parents, "jcs")
    w = result.w_axes
    if w is not None:
        where = "result.w" if result.w is not None else "trial.w"
        w = np.asarray(w, dtype=float)
        if w.shape != (T, n + 1, 3):
            raise InputError(f"{where}: expected (T, n + 1, 3) = {(T, n + 1, 3)} (the segments, then "
                             f"the one above), got {w.shape}")
    seqs = joint_sequences(result)
    e = [np.empty((T, n, 3)) for _ in range(3)]
    for i, j in enumerate(parents):
        w_proximal = None if w is None else w[:, j if j >= 0 else n]
        for k, ek in enumerate(jcs_axes(R_proximal[:, i], R[:, i], seqs[i], w_proximal)):
            e[k][:, i] = ek
    return e[0], e[1], e[2]


def frame_matrices(result: Result, frame: str = "jcs", projection: str = "non-orthogonal") -> Array:
    """The (T, n, 3, 3) matrices ``A`` giving each joint's components ``A v`` of an ICS vector
    in ``frame`` (identity for ``"ics"``, ``Rᵀ`` of the distal or proximal segment, the JCS
    :func:`projection_matrix`)."""
    if frame not in FRAMES:
        raise InputError(f"frame {frame!r}: expected one of {FRAMES}")
    if projection not in PROJECTIONS:
        raise InputError(f"projection {projection!r}: expected one of {PROJECTIONS}")
    T, n = _wrench_shape(result)
    if frame == "ics":
        return np.broadcast_to(np.eye(3), (T, n, 3, 3)).copy()
    R = _attitudes(result, T, n)
    if frame == "distal":
        return np.swapaxes(R, -1, -2).copy()
    if frame == "proximal":
        return np.swapaxes(_proximal_attitudes(result, R, _parents(result, n), frame), -1, -2).copy()
    return projection_matrix(*joint_axes(result), projection=projection)


def joint_wrench(result: Result, frame: str = "jcs", projection: str = "non-orthogonal") -> Dict[str, Array]:
    """Joint forces ``F`` (N) and moments ``M`` (N·m), (T, n, 3), in ``frame``.

    ``frame``: ``"ics"`` (as computed), ``"distal"`` (segment i's own SCS, ``R_iᵀ``),
    ``"proximal"`` (the parent's SCS; the segment above for the top joint), ``"jcs"`` (the
    joint coordinate system, components in the order ``(e1, e2, e3)``, by ``projection``
    ``"non-orthogonal"`` or ``"orthogonal"``; ignored for the other frames). The wrench is the
    one exerted BY the proximal segment ON the distal one (the net internal joint wrench; the
    module docstring names the other conventions).
    """
    A = frame_matrices(result, frame, projection)
    F, M = np.asarray(result.F, dtype=float), np.asarray(result.M, dtype=float)
    if M.shape != F.shape:
        raise InputError(f"result.M {M.shape} and result.F {F.shape} differ")
    return {"F": np.einsum("tnkj,tnj->tnk", A, F), "M": np.einsum("tnkj,tnj->tnk", A, M)}


def joint_wrench_std(result: Result, uncertainty: Mapping[str, Any], frame: str = "jcs",
                     projection: str = "non-orthogonal") -> Dict[str, Array]:
    """Per-frame standard deviations ``F``, ``M`` (T, n, 3) of the components of
    :func:`joint_wrench` in ``frame``, from ``uncertainty``: the output of
    :func:`gidsym.propagate` (or ``Result.propagate``), whose ``F_cov``, ``M_cov``
    (T, n, 3, 3) are the covariances of the ICS components (:func:`project_cov`). The frame
    axes themselves are taken as exact (they depend on the attitudes only, not on the body
    segment parameters or the loads)."""
    A = frame_matrices(result, frame, projection)
    out = {}
    for k in ("F", "M"):
        C = np.asarray(uncertainty[f"{k}_cov"], dtype=float)
        if C.shape != A.shape:
            raise InputError(f"uncertainty {k}_cov: expected (T, n, 3, 3) = {A.shape}, got {C.shape}")
        out[k] = project_cov(C, A)
    return out


def joint_power(result: Result) -> Array:
    """Joint power (T, n), W, of every joint (:func:`joint_power_terms`, both terms).

    Uses ``result.M``, ``result.F``, ``result.omega``, ``result.p``, ``result.pdot`` (ICS) and, for
    the top joint, ``result.omega_above``, ``result.pdot_above`` and ``result.origin_above``.
    The top joint's power is NaN when any of those three is missing (the motion of the segment
    above is unknown). > 0: the joint generates energy, < 0: it absorbs it.
    """
    T, n = _wrench_shape(result)
    F, M = np.asarray(result.F, dtype=float), np.asarray(result.M, dtype=float)
    shape = (T, n, 3)
    omega = _shaped("result.omega", result.omega, shape)
    p = _shaped("result.p", result.p, shape)
    pdot = _shaped("result.pdot", result.pdot, shape)
    above = (_optional("omega_above", result.omega_above, (T, 3)), _optional("pdot_above", result.pdot_above, (T, 3)),
             _optional("p_above", result.origin_above, (T, 3)))
    P = np.full((T, n), np.nan)
    for i, j in enumerate(_parents(result, n)):
        if j >= 0:
            omega_prox, pdot_prox, p_prox = omega[:, j], pdot[:, j], p[:, j]
        else:
            omega_above, pdot_above, p_above = above
            if omega_above is None or pdot_above is None or p_above is None:
                continue
            omega_prox, pdot_prox, p_prox = omega_above, pdot_above, p_above
        rot, tr = joint_power_terms(F[:, i], M[:, i], omega[:, i], omega_prox, pdot[:, i], pdot_prox, p[:, i], p_prox)
        P[:, i] = rot + tr
    return P


def body_mass(result: Result) -> Optional[float]:
    """``result.trial.body_mass`` if finite and > 0, else None."""
    m = result.trial.body_mass
    if m is None:
        return None
    m = float(m)
    return m if np.isfinite(m) and m > 0 else None


def _half_frame(time: Array) -> float:
    return 0.5 * float(np.min(np.diff(time))) if time.size > 1 else 0.0


def result_cycle(result: Result, side: Optional[str] = None, index: int = 0, plated: bool = True) -> Optional[Cycle]:
    """The ``index``-th complete gait cycle of ``result.trial.events`` lying within the
    recorded times (of ``side``, or of ``result.trial.side`` when it has one, else of any
    side); with ``plated`` (the default), among the cycles whose stance has a plate under it
    (:func:`plate_cycles`) when there is one; None if there is none."""
    time = np.asarray(result.time, dtype=float)
    side = side or result.trial.side
    half = _half_frame(time)
    ok = [c for c in gait_cycles(result.trial.events or {}, side)
          if c.start >= time[0] - half and c.end <= time[-1] + half]
    if plated:
        ok = [c for c in ok if cycle_on_plate(result, c)] or ok
    return ok[index] if len(ok) > index else None


def cycle_on_plate(result: Result, cycle: Cycle, share: float = 0.5) -> bool:
    """The stance of ``cycle`` (its foot strike to the next foot off of its side, else its end)
    has a plate under it: a measured, non-zero plate load on the trial at ``share`` of its
    frames or more."""
    t = result.trial
    time = np.asarray(result.time, dtype=float)
    offs = [x for x in np.atleast_1d(_offs(t.events, cycle.side)) if cycle.start < x < cycle.end]
    stance = (time >= cycle.start) & (time <= (min(offs) if offs else cycle.end))
    if not stance.any():
        return False
    measured = np.zeros(len(time), bool)
    for name, ld in t.loads.items():
        if name == "unmeasured":
            continue
        g = np.asarray(ld.grf, float)
        measured |= np.all(np.isfinite(g), axis=1) & (np.linalg.norm(np.nan_to_num(g), axis=1) > 0)
    return bool(measured[stance].mean() >= share)


def _offs(events: Any, side: str) -> np.ndarray:
    return event_times(events or {}, "off", side).get(side, np.zeros(0))


def plate_cycles(result: Result, side: Optional[str] = None) -> Sequence[Cycle]:
    """The complete gait cycles (of ``side``, default the trial's) whose stance has a plate
    under it (:func:`cycle_on_plate`)."""
    time = np.asarray(result.time, dtype=float)
    half = _half_frame(time)
    return [c for c in gait_cycles(result.trial.events or {}, side or result.trial.side)
            if c.start >= time[0] - half and c.end <= time[-1] + half and cycle_on_plate(result, c)]


def cycle_window(result: Result, cycle: CycleSpec = None, strict: bool = False) -> Tuple[float, float, Optional[Cycle]]:
    """``(start, end, cycle)`` (s) of the gait cycle to normalise ``result`` to.

    ``cycle``: ``None`` (the first complete cycle of the events whose stance has a plate under
    it, else the first, :func:`result_cycle`; the
    whole trial when there is none, or an :class:`InputError` when ``strict``), an ``int``
    (the k-th complete cycle), a :class:`Cycle`, or a ``(start, end)`` pair (s)."""
    t = np.asarray(result.time, dtype=float)
    if isinstance(cycle, Cycle):
        return cycle.start, cycle.end, cycle
    if cycle is None or isinstance(cycle, (int, np.integer)):
        c = result_cycle(result, index=int(cycle or 0), plated=cycle is None)
        if c is not None:
            return c.start, c.end, c
        if strict or cycle is not None:
            events = result.trial.events or {}
            raise InputError(f"no complete gait cycle{'' if cycle is None else f' #{int(cycle)}'} within the "
                             f"recorded times [{t[0]:.3f}, {t[-1]:.3f}] s in the events {sorted(events)}: "
                             "give cycle=(start, end) in s")
        return float(t[0]), float(t[-1]), None
    try:
        a, b = (float(v) for v in cycle)
    except (TypeError, ValueError):
        raise InputError(f"cycle {cycle!r}: expected None, an index, a gidsym.lab.outputs.Cycle or (start, end) in s") from None
    return a, b, None


def cycle_frames(result: Result, cycle: CycleSpec = None) -> Array:
    """(T,) True at the frames of ``result`` within the cycle of :func:`cycle_window` (the
    whole trial when the events hold no complete cycle)."""
    a, b, _ = cycle_window(result, cycle)
    t = np.asarray(result.time, dtype=float)
    half = _half_frame(t)
    return (t >= a - 1e-9 * half) & (t <= b + 1e-9 * half)


def cycle_curves(result: Result, quantity: str = "M", frame: str = "jcs", projection: str = "non-orthogonal",
                 cycle: CycleSpec = None, points: int = 101, by: Optional[str] = None) -> Array:
    """``quantity`` over one gait cycle at ``points`` instants from 0 to 100 %: ``"M"``, ``"F"``
    ((points, n, 3), components in ``frame``, :func:`joint_wrench`) or ``"power"``
    ((points, n), :func:`joint_power`); ``cycle`` as :func:`cycle_window` (strict: a cycle
    must be found); ``by``: ``None`` or a :func:`normalise` (``"mass"``, ``"weight"``,
    ``"weight-height"``) with the trial's body mass and height."""
    if quantity in ("F", "M"):
        x = joint_wrench(result, frame, projection)[quantity]
    elif quantity == "power":
        x = joint_power(result)
    else:
        raise InputError(f"quantity {quantity!r}: expected 'F', 'M' or 'power'")
    if by is not None:
        x = normalise(x, result.trial.body_mass, by, result.trial.height)
    a, b, _ = cycle_window(result, cycle, strict=True)
    return time_normalise(x, result.time, a, b, points)
