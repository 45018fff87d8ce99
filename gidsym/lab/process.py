"""A trial through the dynamics: :func:`process` → :class:`Result`.

The steps, each named by an argument (docs/method.md §6):

1. the chain: the trial's own (BSPs stored with it), else a preset (``lower_limb`` for
   foot/shank/thigh, ``upper_limb`` for hand/forearm/arm) scaled by the trial's body mass and
   its measured segment lengths, mirrored for the left side; its loads are the trial's loads;
2. quaternions from the rotation matrices (Shepperd, sign continuity, residual checked);
3. derivatives in the named order, ``"differentiate-then-filter"`` (the Dumas toolbox, through
   ``entry="motion"``) or ``"filter-then-differentiate"`` (``entry="quaternion"``), central
   differences or splines, zero-lag Butterworth of ``order`` at ``cutoff_hz``
   (``None``: no filter), see :mod:`gidsym.lab.kinematics`;
4. the dynamics on the chosen backend (``"numpy"`` reference, ``"casadi"``, ``"c"``).

Missing frames stay NaN (a segment's missing frames make its own and every proximal wrench
NaN there, never the others' frames); they are listed in ``Result.missing`` and ``notes``.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any, Callable, Dict, List, Mapping, Sequence, Tuple

import numpy as np

from ..api import evaluate
from ..derivatives.uncertainty import propagate
from ..errors import DataError
from ..model.bsp import lower_limb, upper_limb
from ..model.chain import Chain
from .arrays import frame_ranges
from .conventions import DEFAULT as DEFAULT_CONVENTION, JointMoments, joint_moments
from .forceplate import filtered_loads
from .kinematics import (DERIVATIVES, Differentiator, check_quaternion_residual, differentiate_then_filter,
                         filter_padlen, filter_then_differentiate, matrix_from_quaternion, quaternion_continuity,
                         quaternion_from_matrix, quaternion_residual)
from .notes import WRENCH_NAN, Note, info, warning
from .outputs import CycleSpec, cycle_curves, joint_power, joint_wrench
from .trial import Load, Trial, ignored_value

log = logging.getLogger("gidsym")

#: The preset matching a trial's segments (terminal first).
PRESET_FOR: Dict[Tuple[str, ...], Callable[..., Chain]] = {("foot", "shank", "thigh"): lower_limb,
                                                          ("hand", "forearm", "arm"): upper_limb}


@dataclass
class Result:
    """The joint wrenches of a processed trial, and the kinematics that produced them.

    ``F``, ``M`` (T, n, 3): the wrench ON each segment AT its proximal point BY its proximal
    neighbour (N, N·m, ICS), segments in chain order (for foot, shank, thigh: ankle, knee,
    hip); ``q`` (T, n, 4), ``R`` (T, n, 3, 3) the attitudes used; ``omega`` (T, n, 3) angular
    velocities (rad/s, ICS, filtered as the derivatives were); ``p``, ``pdot`` (T, n, 3)
    proximal points and their velocities (ICS); ``omega_above``, ``pdot_above`` (T, 3) of the
    segment above the chain (or ``None``); ``time`` (T,) s. ``missing``: segment → frames where
    its wrench is NaN; ``notes``: what was done and found (:class:`gidsym.lab.notes.Note`, each
    with its level: the reader's, then the processing's); ``settings``: the choices made.

    ``entry`` and ``inputs``: the batch the dynamics were evaluated on
    (``gidsym.evaluate(chain, entry=entry, **inputs)`` gives ``F``, ``M`` again): ``p``, ``q``,
    ``omega``, ``alpha``, ``acom`` for ``"motion"`` (the toolbox order), ``p``, ``pddot``, ``q``,
    ``qdot``, ``qddot`` for ``"quaternion"``, then ``gravity`` and ``cop_L``, ``grf_L``,
    ``grm_L`` per load. ``acom_com`` (T, n, 3, 3): ``∂acom/∂c^s`` for the motion entry (the
    centre-of-mass acceleration is an input there, computed from the centre of mass), else
    ``None``; :meth:`propagate` uses it.

    ``R_above`` (T, 3, 3), ``p_above`` (T, 3) and ``w`` (T, n + 1, 3): the attitude and
    proximal point of the segment above and the natural-coordinate ``w`` axes the outputs use
    (the top joint's proximal frame, the JCS ``e1``, the top joint's power) when they differ
    from the trial's: with ``"filter-then-differentiate"`` they are filtered like ``R`` and
    ``p`` (the quaternion of ``R_above`` and each ``w`` filtered and renormalised), so the
    JCS never mixes filtered and raw attitudes. ``None`` (the toolbox order, which uses the
    poses as given): the trial's own. :attr:`attitude_above`, :attr:`origin_above` and
    :attr:`w_axes` give the ones the outputs use, whichever holds them.

    Built by :func:`process` (and :func:`gidsym.lab.synthetic.gait_result`); every function
    of :mod:`gidsym.lab.outputs` takes one.
    """

    trial: Trial
    chain: Chain
    F: np.ndarray
    M: np.ndarray
    q: np.ndarray
    R: np.ndarray
    omega: np.ndarray
    p: np.ndarray
    pdot: np.ndarray
    omega_above: np.ndarray | None
    pdot_above: np.ndarray | None
    time: np.ndarray
    missing: Dict[str, np.ndarray] = field(default_factory=dict)
    notes: List[Note] = field(default_factory=list)
    settings: Dict[str, Any] = field(default_factory=dict)
    entry: str = "quaternion"
    inputs: Dict[str, np.ndarray] = field(default_factory=dict)
    acom_com: np.ndarray | None = None
    R_above: np.ndarray | None = None
    p_above: np.ndarray | None = None
    w: np.ndarray | None = None

    # -- what the outputs read -------------------------------------------------------------------
    @property
    def T(self) -> int:
        """Number of frames."""
        return int(self.F.shape[0])

    @property
    def n(self) -> int:
        """Number of segments (and of joints: joint i is the proximal joint of segment i)."""
        return int(self.F.shape[1])

    @property
    def segments(self) -> Tuple[str, ...]:
        """The segment names (n,), chain order (terminal segment first)."""
        return tuple(self.chain.names)

    @property
    def parents(self) -> Tuple[int, ...]:
        """(n,) index of each segment's proximal neighbour (−1: the segment above the chain)."""
        return tuple(int(j) for j in self.chain.parent_index)

    @property
    def attitude_above(self) -> np.ndarray | None:
        """(T, 3, 3) SCS → ICS of the segment above the chain as the outputs use it:
        :attr:`R_above` (filtered) else the trial's; ``None`` when the trial has none."""
        return self.R_above if self.R_above is not None else self.trial.R_above

    @property
    def origin_above(self) -> np.ndarray | None:
        """(T, 3) ICS, the proximal point of the segment above as the outputs use it:
        :attr:`p_above` (filtered) else the trial's; ``None`` when the trial has none."""
        return self.p_above if self.p_above is not None else self.trial.p_above

    @property
    def w_axes(self) -> np.ndarray | None:
        """(T, n + 1, 3) ICS, the natural-coordinate ``w`` axes the JCS takes as ``e1`` (index n:
        the segment above): :attr:`w` (filtered) else the trial's; ``None`` when it has none."""
        return self.w if self.w is not None else self.trial.w

    # -- outputs ----------------------------------------------------------------------------------
    def joint_wrench(self, frame: str = "jcs", projection: str = "non-orthogonal") -> Dict[str, np.ndarray]:
        """Joint forces and moments in ``frame`` (``"ics"``, ``"proximal"``, ``"distal"``,
        ``"jcs"``): ``{"F", "M"}`` (T, n, 3), JCS components in the order (e1, e2, e3)
        (see :func:`gidsym.lab.outputs.joint_wrench`)."""
        return joint_wrench(self, frame=frame, projection=projection)

    def joint_moments(self, convention: str = DEFAULT_CONVENTION, frame: str | None = None,
                      projection: str | None = None) -> JointMoments:
        """Joint moments and forces in a named sign convention (``"axes"``, ``"plug-in-gait"``,
        ``"isb-internal"``), components by plane (sagittal, frontal, transverse): ``.M``, ``.F``
        (T, n, 3), their units and what ``+`` means per joint (:func:`gidsym.lab.conventions.joint_moments`)."""
        return joint_moments(self, convention, frame, projection)

    def power(self) -> np.ndarray:
        """Joint powers (T, n), W (see :func:`gidsym.lab.outputs.joint_power`)."""
        return joint_power(self)

    def normalised(self, quantity: str = "M", frame: str = "jcs", projection: str = "non-orthogonal",
                   cycle: CycleSpec = None, points: int = 101, by: str | None = None) -> np.ndarray:
        """A quantity over one gait cycle, resampled to ``points`` instants from 0 to 100 %.

        ``quantity``: ``"M"``, ``"F"`` ((points, n, 3), components in ``frame``, as
        :meth:`joint_wrench`) or ``"power"`` ((points, n), :meth:`power`); ``cycle``: ``None``
        (the first complete cycle of the trial's events, of its side), an index into
        :func:`gidsym.lab.outputs.gait_cycles` of the events, a :class:`gidsym.lab.outputs.Cycle` or a
        ``(start, end)`` pair in s; ``by``: ``None`` (SI units) or a normalisation of
        :func:`gidsym.lab.outputs.normalise` (``"mass"``: per kg of body mass, ``"weight"``,
        ``"weight-height"``). See :func:`gidsym.lab.outputs.cycle_curves`."""
        return cycle_curves(self, quantity, frame, projection, cycle, points, by)

    def propagate(self, std: Mapping[str, Any] | None = None, cov: object = None,
                  params: Sequence[str] | None = None, backend: str = "casadi",
                  threads: int = 1) -> Dict[str, Any]:
        """First-order uncertainty of ``F``, ``M`` (:func:`gidsym.propagate` on :attr:`inputs`,
        same ``std``, ``cov``, ``params`` names, e.g. ``{"mass": "10%", "com": 0.02}``).

        With the motion entry the centre-of-mass acceleration ``acom`` is an input computed
        from the centre of mass: each ``seg.com.k`` parameter then carries its effect on
        ``seg.acom`` (:attr:`acom_com`, the ``derived`` argument of :func:`gidsym.propagate`),
        so the result is the derivative of the whole processing, not of the model alone.
        Returns :func:`gidsym.propagate`'s dict (``F_std``, ``M_std``, ``F_cov``, ``M_cov``...)."""
        arrays: Dict[str, Any] = dict(self.inputs)
        if not arrays:
            raise DataError("this Result holds no batch inputs (Result.inputs): it was not made by "
                            "gidsym.process; call gidsym.propagate with the arrays instead")
        derived = None
        if self.acom_com is not None:
            derived = {f"{seg}.com.{'xyz'[k]}": {f"{seg}.acom.{'xyz'[j]}": self.acom_com[:, i, j, k] for j in range(3)}
                       for i, seg in enumerate(self.chain.names) for k in range(3)}
        return propagate(self.chain, std, cov, params, backend, entry=self.entry, threads=threads,
                         derived=derived, **arrays)


def segment_lengths(trial: Trial) -> Dict[str, float]:
    """Lengths (m) of the trial's segments: the trial's own ``lengths``, else for every
    non-terminal segment the median distance between its proximal point and the next distal
    one (``p_i − p_{i−1}``)."""
    out: Dict[str, float] = {}
    for i in range(1, trial.n):
        with np.errstate(invalid="ignore"):
            d = np.linalg.norm(trial.p[:, i] - trial.p[:, i - 1], axis=1)
        if np.isfinite(d).any():
            out[trial.segments[i]] = float(np.nanmedian(d))
    out.update(trial.lengths or {})
    return out


def scaled_preset(trial: Trial, name: str | None = None) -> Chain:
    """The preset ``name`` (``"lower_limb"`` or ``"upper_limb"``; default: the one whose
    segments are the trial's) scaled by the trial's body mass and measured segment lengths
    (:func:`segment_lengths`), for the trial's side (mirrored for the left)."""
    maker = PRESET_FOR.get(tuple(trial.segments))
    segments_of = {f.__name__: "/".join(k) for k, f in PRESET_FOR.items()}
    if name is not None and (maker is None or maker.__name__ != name):
        fits = f"; they fit the {maker.__name__!r} preset" if maker is not None else "; they fit no preset"
        what = (f"is for the segments {segments_of[name]}" if name in segments_of else
                f"is not a preset a trial can be scaled to (those are {', '.join(map(repr, segments_of))})")
        raise DataError(f"trial {trial.name!r}: preset {name!r} was asked for, which {what}, but the trial has "
                        f"the segments {'/'.join(trial.segments)}{fits}: ask for that one or give a chain "
                        "(chain=, or a chain file)")
    if maker is None:
        raise DataError(f"trial {trial.name!r}: segments {'/'.join(trial.segments)} match no preset "
                        f"({', '.join(f'{k}: {v}' for k, v in segments_of.items())}): "
                        "give a chain (chain=, or a chain file)")
    if trial.body_mass is None:
        raise DataError(f"trial {trial.name!r}: no body mass in the trial to scale the "
                        f"{maker.__name__} preset: give it (read_c3d(..., body_mass=KG), gidsym run --body-mass KG, "
                        "or a static trial that has it: --static FILE), set trial.body_mass, or give a chain"
                        f"{ignored_value(trial.notes, 'body_mass')}")
    lengths = {k: v for k, v in segment_lengths(trial).items() if k in trial.segments}
    return _preset(maker, trial.body_mass, tuple(lengths.items()), trial.side or "right")


@lru_cache(maxsize=64)
def _preset(maker: Callable[..., Chain], body_mass: float, lengths: Tuple[Tuple[str, float], ...], side: str) -> Chain:
    """``maker(body_mass, lengths, side)``, built once per trial (a chain is immutable)."""
    return maker(body_mass=body_mass, lengths=dict(lengths), side=side)


def chain_for(trial: Trial, chain: Chain | None = None) -> Chain:
    """The chain a trial is processed with (module docstring, step 1), its loads the trial's."""
    base = chain if chain is not None else trial.chain
    if base is None:
        base = scaled_preset(trial)
    if tuple(base.names) != tuple(trial.segments):
        raise DataError(f"chain {base.name!r} has segments {base.names}, trial {trial.name!r} has "
                        f"{trial.segments}: they must match in order (terminal segment first)")
    if not base.is_serial or any(p != (i + 1 if i + 1 < base.n else -1) for i, p in enumerate(base.parent_index)):
        raise DataError(f"chain {base.name!r}: process() needs a serial chain listed terminal segment first")
    loads = tuple(tuple(k for k, ld in trial.loads.items() if ld.segment == s) for s in trial.segments)
    return _with_loads(base, loads)


@lru_cache(maxsize=64)
def _with_loads(base: Chain, loads: Tuple[Tuple[str, ...], ...]) -> Chain:
    """``base`` with ``loads[i]`` on its segment ``i``, built (and validated) once per chain and loads."""
    return Chain([replace(s, loads=ld) for s, ld in zip(base.segments, loads)], name=base.name)


def process(
    trial: Trial,
    chain: Chain | None = None,
    derivatives: str = "differentiate-then-filter",
    cutoff_hz: float | None = 6.0,
    order: int = 4,
    backend: str = "numpy",
    differentiator: str = "central",
    spline_lam: float | None = None,
    filter_loads: bool = False,
) -> Result:
    """Joint forces and moments of a trial (module docstring).

    ``derivatives``: ``"differentiate-then-filter"`` (Dumas toolbox: gradient of q twice, ω,
    α, centre-of-mass acceleration formed, then filtered) or ``"filter-then-differentiate"``;
    ``cutoff_hz``, ``order``: the zero-lag Butterworth (``None``: unfiltered);
    ``differentiator``: ``"central"`` (MATLAB gradient) or ``"spline"`` (smoothing spline,
    ``spline_lam`` or GCV); ``backend``: ``"numpy"``, ``"casadi"`` or ``"c"``; ``filter_loads``:
    the loads low-passed by the same filter as the kinematics
    (:func:`gidsym.lab.forceplate.filtered_loads`, docs/method.md §12).
    """
    if derivatives not in DERIVATIVES:
        raise DataError(f"derivatives {derivatives!r}: expected one of {DERIVATIVES}")
    trial.validate()
    chain = chain_for(trial, chain)
    notes: List[Note] = []
    missing_in = trial.missing()
    for s, frames in missing_in.items():
        notes.append(warning(f"segment {s!r}: pose missing at {len(frames)} frame(s) ({frame_ranges(frames)}): NaN there"))
    notes += _missing_frame_notes(trial)
    diff = Differentiator(trial.rate, cutoff_hz, order, differentiator, spline_lam, notes)
    if cutoff_hz is not None and trial.T <= filter_padlen(diff.order):
        raise DataError(f"order {order!r}: the zero-lag filter pads {filter_padlen(diff.order)} frames at each end "
                        f"(3 × order, MATLAB filtfilt), more than trial {trial.name!r} has ({trial.T} frames): "
                        f"expected order < {trial.T / 3:g} (or cutoff_hz=None, no filter)")
    # the chain's and the segment above's attitudes in one extraction, checked in that order
    R_top, p_top = trial.R_above, trial.p_above
    above = R_top is not None and p_top is not None
    R_all = np.concatenate([trial.R, R_top[:, None]], axis=1) if R_top is not None and above else trial.R
    q_all = quaternion_continuity(quaternion_from_matrix(R_all))
    res = quaternion_residual(q_all, R_all)
    check_quaternion_residual(res[:, :trial.n], f"trial {trial.name!r} R", trial.segments)
    q = np.ascontiguousarray(q_all[:, :trial.n])
    loads = load_inputs(trial, filtered_loads(trial.loads, diff.filter, trial.gravity) if filter_loads else None)
    if filter_loads:
        notes.append(info("loads filtered as the kinematics (" + (f"Butterworth order {order} at {cutoff_hz:g} Hz, zero lag)"
                                                                  if cutoff_hz is not None else "no cut-off: unfiltered)")))
    for name, ld in trial.loads.items():
        bad = ~np.all(np.isfinite(np.concatenate([ld.cop, ld.grf, ld.grm], axis=1)), axis=1)
        if bad.any():
            notes.append(warning(f"load {name!r}: unknown at {int(bad.sum())} frame(s) "
                                 f"({frame_ranges(np.flatnonzero(bad))}): NaN there"))
    acom_com = None
    com = chain.bsp_arrays()["com"]
    if derivatives == "differentiate-then-filter" and np.isnan(com).any():
        raise DataError(f"chain {chain.name!r}: 'com' is free; differentiate-then-filter needs the "
                        "centre of mass to form its acceleration: give the chain its values")
    # the segment above the chain (kinematics only) goes through the same calls as the chain's
    # segments, as one more segment (its centre of mass unused): one filter call for all
    n = trial.n
    p_all, com_all, names = trial.p, com, tuple(trial.segments)
    if above:
        check_quaternion_residual(res[:, n:], f"trial {trial.name!r} R_above", ("above",))
        p_all = np.concatenate([trial.p, p_top[:, None]], axis=1)  # type: ignore[index]
        com_all = np.concatenate([com, np.zeros((1, 3))])
        names += ("above",)
    if derivatives == "differentiate-then-filter":
        kin = differentiate_then_filter(diff, p_all, q_all, com_all, names)
        inputs: Dict[str, Any] = dict(p=trial.p, q=q, **{k: np.ascontiguousarray(kin[k][:, :n])
                                                         for k in ("omega", "alpha", "acom")})
        entry = "motion"
        p_used, q_used, omega, pdot = trial.p, q, inputs["omega"], kin["pdot"][:, :n]
        acom_com = np.ascontiguousarray(kin["acom_com"][:, :n])
    else:
        kin = filter_then_differentiate(diff, p_all, q_all, names)
        inputs = {k: np.ascontiguousarray(kin[k][:, :n]) for k in ("p", "pddot", "q", "qdot", "qddot")}
        entry = "quaternion"
        p_used, q_used, omega, pdot = inputs["p"], inputs["q"], kin["omega"][:, :n], kin["pdot"][:, :n]
    inputs.update(gravity=trial.gravity, **loads)
    out = evaluate(chain, backend, entry=entry, **inputs)
    omega_above = pdot_above = R_above = p_above = w_used = None
    if above:
        if derivatives == "filter-then-differentiate":
            R_above, p_above = matrix_from_quaternion(kin["q"][:, n]), kin["p"][:, n]
        omega_above, pdot_above = kin["omega"][:, n], kin["pdot"][:, n]
    if derivatives == "filter-then-differentiate" and trial.w is not None:
        w_used = filtered_directions(diff, trial.w, tuple(trial.segments) + ("above",))
    R_used = trial.R if derivatives == "differentiate-then-filter" else matrix_from_quaternion(q_used)
    nan = ~np.all(np.isfinite(np.concatenate([out["F"], out["M"]], axis=2)), axis=2)
    missing = {s: np.flatnonzero(nan[:, i]) for i, s in enumerate(trial.segments) if nan[:, i].any()}
    for s, frames in missing.items():
        notes.append(warning(f"joint wrench of {s!r}: NaN at {len(frames)} frame(s) ({frame_ranges(frames)})",
                             topic=WRENCH_NAN))
    for note in notes:
        log.info("%s: %s", trial.name, note.text)
    settings = dict(derivatives=derivatives, cutoff_hz=cutoff_hz, order=order, backend=backend,
                    differentiator=differentiator, spline_lam=spline_lam, filter_loads=filter_loads)
    return Result(trial=trial, chain=chain, F=out["F"], M=out["M"], q=q_used, R=R_used, omega=omega,
                  p=p_used, pdot=pdot, omega_above=omega_above, pdot_above=pdot_above, time=trial.time,
                  missing=missing, notes=list(trial.notes) + notes, settings=settings, entry=entry,
                  inputs=inputs, acom_com=acom_com, R_above=R_above, p_above=p_above, w=w_used)


def filtered_directions(diff: Differentiator, w: np.ndarray, names: Sequence[str]) -> np.ndarray:
    """Unit axes ``w`` (T, m, 3) ICS filtered as the poses are (run by run, the components
    low-passed, then renormalised); ``names`` (m,) name them in the notes."""
    f = np.stack(diff.filter_blocks([w[:, i] for i in range(len(names))], [f"segment {s!r} w axis" for s in names]),
                 axis=1)
    with np.errstate(invalid="ignore"):
        return f / np.linalg.norm(f, axis=2, keepdims=True)


def _missing_frame_notes(trial: Trial) -> List[Note]:
    """Notes on the missing frames of what the outputs use besides the chain's poses: the
    segment above (``R_above``, ``p_above``: the last joint's proximal frame, JCS and power)
    and the natural-coordinate ``w`` axes (the JCS flexion axes)."""
    out: List[Note] = []
    top = trial.joint_names[-1] if trial.joint_names else f"{trial.segments[-1]}'s proximal joint"
    for name, arr, axes in (("R_above", trial.R_above, (1, 2)), ("p_above", trial.p_above, (1,))):
        if arr is None:
            continue
        bad = np.flatnonzero(~np.all(np.isfinite(arr), axis=axes))
        if bad.size:
            out.append(warning(f"segment above the chain: {name} missing at {bad.size} frame(s) ({frame_ranges(bad)}): "
                               f"the {top} joint's proximal-frame/JCS components and power are NaN there"))
    if trial.w is not None:
        names = list(trial.segments) + ["above"]
        for i, s in enumerate(names):
            bad = np.flatnonzero(~np.all(np.isfinite(trial.w[:, i]), axis=1))
            if bad.size:
                out.append(warning(f"segment {s!r}: w axis missing at {bad.size} frame(s) ({frame_ranges(bad)}): "
                                   "JCS components using it are NaN there"))
    return out


def load_inputs(trial: Trial, loads: Mapping[str, Load] | None = None) -> Dict[str, np.ndarray]:
    """The trial's loads (or ``loads``, e.g. filtered) as batch inputs of :func:`gidsym.evaluate`:
    ``cop_L``, ``grf_L``, ``grm_L`` (T, 3) ICS for each load ``L``."""
    out: Dict[str, np.ndarray] = {}
    for name, ld in (trial.loads if loads is None else loads).items():
        out[f"cop_{name}"], out[f"grf_{name}"], out[f"grm_{name}"] = ld.cop, ld.grf, ld.grm
    return out
