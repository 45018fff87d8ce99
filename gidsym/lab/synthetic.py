"""A deterministic synthetic gait trial for the lower-limb preset, with exact derivatives.

:func:`gait` is a :class:`gidsym.Trial` like any the readers return (poses sampled at the lab
rate, a force plate's load on the foot, gait events, the pelvis above the hip), so
``gidsym.process(gait())`` runs the whole lab path on it; :func:`gait_result` is the
:class:`gidsym.Result` of the same trial from its analytic derivatives, the answer the
numerical path is checked against (``gidsym demo --synthetic`` prints the difference).
:func:`gait_trial` is the same motion as the batch inputs of :func:`gidsym.evaluate`.

It is made to look like walking: the hip, knee and ankle angles and the ground reaction are
the normative curves of :mod:`gidsym.lab.normative` (Kadaba et al. 1990; Winter 2009; Perry &
Burnfield 2010), so the inverse dynamics gives the usual peaks at the usual phases (an ankle
push-off power of about 3.8 W/kg at 54 % of the cycle, a knee extensor moment of about
0.7 N·m/kg in loading response, a hip abductor moment of about 0.9 N·m/kg; tests/lab/
test_synthetic.py checks them against the normative ranges).

Motion in a Y-up laboratory (ISB, gravity ``(0, −9.81, 0)``): the hip moves forward at walking
speed with a small vertical oscillation; thigh, shank and foot rotate about the lab Z axis
(flexion) by the normative angles (a truncated Fourier series of the tables, so derivatives are
analytic), the whole leg adducted by a constant :data:`LEG_ADDUCTION` about the forward axis;
the proximal point of each segment is the distal end of the next one (exact joints). The foot
is not held on the floor (it slides a little in stance): the ground reaction is prescribed, not
a consequence of the motion; its centre of pressure rolls from heel to toe under the ankle.
The trial is exact to rounding: it tests and demonstrates, it is not a subject.
"""

from __future__ import annotations

from typing import Any, Dict, List, Sequence, Tuple

import numpy as np

from ..api import evaluate
from ..model.bsp import DEFAULT_LENGTHS, lower_limb
from ..reference.conventional import rotation_xyz_derivatives
from ..model.chain import Chain
from .kinematics import angular_velocity, matrix_from_quaternion, quaternion_product
from .process import Result, chain_for, load_inputs
from .normative import ANGLES_DEG, fourier, ground_reaction
from .notes import info
from .trial import GRAVITY_Y_UP, Load, Trial


def _fourier(t: np.ndarray, period: float, mean: float,
             coeffs: Sequence[Tuple[float, float]]) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Angle curve mean + Σ a_k cos(kωt) + b_k sin(kωt), with first and second derivatives."""
    w = 2 * np.pi / period
    x, xd, xdd = np.full_like(t, mean), np.zeros_like(t), np.zeros_like(t)
    for k, (a, b) in enumerate(coeffs, 1):
        c, s = np.cos(k * w * t), np.sin(k * w * t)
        x += a * c + b * s
        xd += k * w * (-a * s + b * c)
        xdd += -((k * w) ** 2) * (a * c + b * s)
    return x, xd, xdd


#: What :func:`gait` records: foot strikes at the multiples of the period, foot off at 60 %.
FOOT_OFF = 0.6

#: Harmonics kept of the normative joint-angle curves (gidsym.lab.normative): 6 of the 9 that
#: 20 samples a cycle carry, a smooth curve within 1.1° of the table's values (up to 6 Hz at a 1 s cycle).
HARMONICS = 6

#: Mean angle of the pelvis (rad) about the lab Z axis in :func:`gait`: −0.17 rad, an anterior
#: tilt of about 10° (a clinical pelvis of a healthy adult); the thigh's absolute angle is the
#: hip flexion plus this angle, so that the hip angle (thigh from the pelvis) is the normative one.
PELVIS_TILT = -0.17

#: Adduction of the whole leg (rad): every segment is tilted by this angle about the lab's
#: forward (X) axis through the hip, the foot ending ~5 cm medial of the hip as in walking, so
#: that the vertical ground reaction passes medial of the hip and knee (their frontal-plane
#: moments). The tilt is common to all segments: the ankle and knee still rotate about one
#: axis (their JCS stay orthonormal).
LEG_ADDUCTION = 0.04


def _joint_fourier(joint: str) -> Tuple[float, np.ndarray]:
    """Mean (rad) and Fourier coefficients (rad) of a normative joint angle curve."""
    mean, c = fourier(ANGLES_DEG[joint], HARMONICS)
    return float(np.radians(mean)), np.radians(c)


def segment_angles() -> Dict[str, Tuple[float, List[Tuple[float, float]]]]:
    """Absolute sagittal angles (rad, counter-clockwise about the lab Z axis, the X axis
    forward) of thigh, shank and foot over one cycle, as ``(mean, [(a_k, b_k), ...])``:
    thigh = hip flexion + :data:`PELVIS_TILT`, shank = thigh − knee flexion, foot = shank +
    ankle dorsiflexion, from the normative curves of :mod:`gidsym.lab.normative` (Winter 2009)."""
    (mh, ch), (mk, ck), (ma, ca) = (_joint_fourier(j) for j in ("hip", "knee", "ankle"))
    thigh = (mh + PELVIS_TILT, ch)
    shank = (thigh[0] - mk, thigh[1] - ck)
    foot = (shank[0] + ma, shank[1] + ca)
    return {k: (float(m), [(float(a), float(b)) for a, b in c]) for k, (m, c) in
            (("thigh", thigh), ("shank", shank), ("foot", foot))}


def gait_trial(frames: int = 101, rate_hz: float = 100.0, body_mass: float = 75.0,
               lengths: Dict[str, float] | None = None, *, period: float | None = None,
               t0: float = 0.0) -> Dict[str, np.ndarray]:
    """Batch inputs (foot, shank, thigh) of the synthetic gait: ``p``, ``pdot``, ``pddot``
    (T, 3, 3) ICS, ``q``, ``qdot``, ``qddot`` (T, 3, 4), ``cop``, ``grf``, ``grm`` (T, 3) (load
    ``ground``), ``gravity`` (3,), ``time`` (T,) s, at ``t0 + k / rate_hz``.

    ``period`` (s): the gait cycle, right foot strike at every multiple of it (phase 0), foot
    off at phase 0.6; default: one cycle over the ``frames`` (``t0`` must then be 0)."""
    L = dict(DEFAULT_LENGTHS, **(lengths or {}))
    t = t0 + np.arange(frames) / rate_hz
    if period is None:
        if t0 != 0:
            raise ValueError("gait_trial: give the period when the trial does not start at a foot strike (t0 ≠ 0)")
        period = (frames - 1) / rate_hz
        phase = t / period  # one cycle: 0 at the first frame, 1 at the last
    else:
        phase = np.mod(t / period, 1.0)
    names = ("foot", "shank", "thigh")
    angles = segment_angles()
    th = {k: _fourier(t, period, *angles[k]) for k in names}
    # the leg's adduction: a constant rotation about the lab X axis, before the sagittal one
    tilt = np.array([np.cos(LEG_ADDUCTION / 2), np.sin(LEG_ADDUCTION / 2), 0.0, 0.0])
    Rx = matrix_from_quaternion(tilt)
    q = np.zeros((frames, 3, 4))
    qd = np.zeros_like(q)
    qdd = np.zeros_like(q)
    for i, k in enumerate(names):
        a, ad, add = th[k]
        c, s = np.cos(a / 2), np.sin(a / 2)
        q[:, i, 0], q[:, i, 3] = c, s
        qd[:, i, 0], qd[:, i, 3] = -s * ad / 2, c * ad / 2
        qdd[:, i, 0] = -c * ad**2 / 4 - s * add / 2
        qdd[:, i, 3] = -s * ad**2 / 4 + c * add / 2
    q, qd, qdd = (quaternion_product(tilt, x) for x in (q, qd, qdd))
    speed = 1.3
    hip_y, hip_yd, hip_ydd = _fourier(t, period / 2, 0.92, [(0.02, 0.0)])
    p = np.zeros((frames, 3, 3))
    pd = np.zeros_like(p)
    pdd = np.zeros_like(p)
    p[:, 2] = np.stack([speed * t, hip_y, np.full_like(t, 0.09)], axis=1)
    pd[:, 2] = np.stack([np.full_like(t, speed), hip_yd, np.zeros_like(t)], axis=1)
    pdd[:, 2] = np.stack([np.zeros_like(t), hip_ydd, np.zeros_like(t)], axis=1)
    for i, parent in ((1, "thigh"), (0, "shank")):  # distal end of the parent: (0, −L, 0) in its SCS
        a, ad, add = th[parent]
        Lp = L[parent]
        d = np.stack([Lp * np.sin(a), -Lp * np.cos(a), 0 * a], axis=1) @ Rx.T  # Rx R(a) (0, −L, 0)
        dd = np.stack([Lp * np.cos(a), Lp * np.sin(a), 0 * a], axis=1) @ Rx.T
        p[:, i] = p[:, i + 1] + d
        pd[:, i] = pd[:, i + 1] + ad[:, None] * dd
        pdd[:, i] = pdd[:, i + 1] + add[:, None] * dd - (ad**2)[:, None] * d
    # ground reaction in stance (0-60 %): the normative curves (gidsym.lab.normative), the CoP
    # rolling from 5 cm behind the ankle to 17 cm ahead of it (heel to toe), under the ankle
    stance = phase <= FOOT_OFF
    u = np.clip(phase / FOOT_OFF, 0, 1)
    bw = body_mass * 9.81
    grf_bw, cop_x = ground_reaction(phase)
    grf = grf_bw * bw * stance[:, None]
    ankle = p[:, 0]
    cop = np.stack([ankle[:, 0] + cop_x, np.zeros_like(t), ankle[:, 2]], axis=1)
    grm = np.zeros((frames, 3))
    grm[:, 1] = 2.0 * np.sin(np.pi * u) * stance
    return dict(p=p, pdot=pd, pddot=pdd, q=q, qdot=qd, qddot=qdd, cop=cop, grf=grf, grm=grm,
                gravity=GRAVITY_Y_UP.copy(), time=t)


# --------------------------------------------------------------------------------------------
# The same motion as a trial, and its exact inverse dynamics
# --------------------------------------------------------------------------------------------
#: Quaternion of the rotation taking the Y-up laboratory to a Z-up one (+90° about X: Y → Z).
Z_UP = (float(np.cos(np.pi / 4)), float(np.sin(np.pi / 4)), 0.0, 0.0)

#: Right hip joint centre in the pelvis SCS (m), the pelvis SCS origin being mid-pelvis.
HIP_IN_PELVIS = np.array([-0.03, -0.08, 0.09])


def _gait(rate_hz: float = 100.0, body_mass: float = 75.0, height: float = 1.75,
          lengths: Dict[str, float] | None = None, lab_quaternion: Sequence[float] | None = None, *,
          cycles: int = 1, period_s: float = 1.0, margin_s: float = 0.0) -> Tuple[Trial, Dict[str, np.ndarray]]:
    """The trial of :func:`gait` and its exact motion: ``p``, ``pdot``, ``pddot`` (T, 3, 3),
    ``q``, ``qdot``, ``qddot`` (T, 3, 4), ``omega_above``, ``pdot_above`` (T, 3), in its lab."""
    if int(cycles) != cycles or cycles < 1 or not period_s > 0 or not margin_s >= 0:
        raise ValueError(f"gait: cycles {cycles!r} (≥ 1), period_s {period_s!r} (> 0), margin_s {margin_s!r} (≥ 0)")
    frames = int(round((cycles * period_s + 2 * margin_s) * rate_hz)) + 1
    t0 = -float(margin_s) if margin_s else 0.0
    base = (gait_trial(frames, rate_hz, body_mass, lengths) if margin_s == 0 and cycles == 1
            and abs((frames - 1) / rate_hz - period_s) < 1e-12
            else gait_trial(frames, rate_hz, body_mass, lengths, period=period_s, t0=t0))
    t = base["time"]
    w = 2 * np.pi / period_s
    # the pelvis: a small 3D tilt, obliquity and rotation, the hip fixed in it
    ang = np.stack([0.05 * np.sin(w * t), 0.08 * np.sin(w * t + 0.5), PELVIS_TILT + 0.03 * np.sin(2 * w * t)], axis=1)
    angd = np.stack([0.05 * w * np.cos(w * t), 0.08 * w * np.cos(w * t + 0.5), 0.06 * w * np.cos(2 * w * t)], axis=1)
    Rp, Rpd, _ = rotation_xyz_derivatives(ang, angd, np.zeros_like(angd))  # second derivatives unused
    Wt = np.einsum("tij,tkj->tik", Rpd, Rp)  # ω̃ = Ṙ Rᵀ
    motion = {k: base[k] for k in ("p", "pdot", "pddot", "q", "qdot", "qddot")}
    motion["omega_above"] = np.stack([Wt[:, 2, 1], Wt[:, 0, 2], Wt[:, 1, 0]], axis=1)
    motion["pdot_above"] = base["pdot"][:, 2] - Rpd @ HIP_IN_PELVIS
    p_pel = base["p"][:, 2] - Rp @ HIP_IN_PELVIS
    cop, grf, grm, g = base["cop"], base["grf"], base["grm"], base["gravity"]
    if lab_quaternion is not None:
        lq = np.asarray(lab_quaternion, dtype=float)
        if lq.shape != (4,) or abs(np.linalg.norm(lq) - 1) > 1e-9:
            raise ValueError(f"lab_quaternion: expected a unit quaternion (4,), got {lab_quaternion!r}")
        Q = matrix_from_quaternion(lq)
        rot = lambda v: v @ Q.T  # noqa: E731  (ICS vectors on the last axis)
        for k in ("p", "pdot", "pddot", "omega_above", "pdot_above"):
            motion[k] = rot(motion[k])
        for k in ("q", "qdot", "qddot"):
            motion[k] = quaternion_product(lq, motion[k])
        p_pel, cop, grf, grm, g = map(rot, (p_pel, cop, grf, grm, g))
        Rp = Q @ Rp
    events: Dict[str, List[float]] = {"Right Foot Strike": [], "Right Foot Off": []}
    for c in range(-int(np.ceil(margin_s / period_s)) - 1, cycles + int(np.ceil(margin_s / period_s)) + 1):
        for label, at in (("Right Foot Strike", c * period_s), ("Right Foot Off", (c + FOOT_OFF) * period_s)):
            if t[0] - 1e-9 <= at <= t[-1] + 1e-9:
                events[label].append(float(at))
    trial = Trial(
        name="synthetic_gait", rate=float(rate_hz), segments=("foot", "shank", "thigh"), p=motion["p"],
        R=matrix_from_quaternion(motion["q"]), R_above=Rp, p_above=p_pel,
        loads={"ground": Load(cop=cop, grf=grf, grm=grm, segment="foot")}, gravity=g,
        body_mass=float(body_mass), height=float(height), chain=lower_limb(body_mass=body_mass, lengths=lengths),
        events={k: v for k, v in events.items() if v}, joint_names=("ankle", "knee", "hip"),
        joint_sequences=("zyx", "zxy", "zxy"), t0=t0, side="right",
        notes=[info(f"synthetic gait: {cycles} cycle(s) of {period_s:g} s, {margin_s:g} s recorded before and after")])
    return trial, motion


def gait(rate_hz: float = 100.0, body_mass: float = 75.0, height: float = 1.75,
         lengths: Dict[str, float] | None = None, lab_quaternion: Sequence[float] | None = None, *,
         cycles: int = 1, period_s: float = 1.0, margin_s: float = 0.0) -> Trial:
    """The synthetic gait as a :class:`gidsym.Trial`: foot, shank, thigh of a right lower
    limb with the BSPs of :func:`gidsym.lower_limb` (``body_mass``, ``lengths``), poses sampled
    at ``rate_hz``, the pelvis above the hip (a small 3D tilt, obliquity and rotation, the hip
    fixed at :data:`HIP_IN_PELVIS` in it), load ``ground`` on the foot, right foot strikes at
    the multiples of ``period_s`` and foot offs at 60 % of each cycle (the events recorded),
    ``cycles`` cycles and ``margin_s`` seconds recorded before the first strike and after the
    last (``t0 = −margin_s``). The default: one cycle of 101 frames, strike to strike.

    ``lab_quaternion`` (4,), scalar first: the whole trial (positions, attitudes, loads,
    gravity) is expressed in a laboratory rotated by it (e.g. :data:`Z_UP`); the motion and the
    subject are the same, so every anatomical output must be too.
    """
    return _gait(rate_hz, body_mass, height, lengths, lab_quaternion, cycles=cycles, period_s=period_s,
                 margin_s=margin_s)[0]


def gait_result(backend: str = "numpy", chain: Chain | None = None, **gait_args: object) -> Result:
    """The inverse dynamics of :func:`gait` (``gait_args``) from its analytic derivatives: a
    :class:`gidsym.Result` as :func:`gidsym.process` returns, its ``inputs`` the exact batch
    (entry ``"quaternion"``), evaluated by :func:`gidsym.evaluate` on ``backend``; ``chain``:
    default the trial's. What ``gidsym.process(gait(...))`` approximates."""
    trial, x = _gait(**gait_args)  # type: ignore[arg-type]
    chain = chain_for(trial, chain)
    inputs: Dict[str, Any] = dict(p=x["p"], pddot=x["pddot"], q=x["q"], qdot=x["qdot"], qddot=x["qddot"], gravity=trial.gravity,
                  **load_inputs(trial))
    out = evaluate(chain, backend, **inputs)
    return Result(trial=trial, chain=chain, F=out["F"], M=out["M"], q=x["q"], R=trial.R,
                  omega=angular_velocity(x["q"], x["qdot"]), p=x["p"], pdot=x["pdot"],
                  omega_above=x["omega_above"], pdot_above=x["pdot_above"], time=trial.time,
                  notes=list(trial.notes) + [info("exact (analytic) derivatives")],
                  settings=dict(derivatives="exact", backend=backend),
                  entry="quaternion", inputs=inputs)
