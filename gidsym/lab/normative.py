"""Normative walking curves of healthy adults at natural cadence, the shapes of the synthetic gait.

Values every 5 % of the gait cycle (right foot strike = 0 %, foot off = 60 %), mean curves of
healthy adults walking at their natural speed, as published in:

- Kadaba, M. P., Ramakrishnan, H. K. & Wootten, M. E. (1990). Measurement of lower extremity
  kinematics during level walking. *Journal of Orthopaedic Research* 8(3), 383–392: the hip
  (thigh from the pelvis) and knee flexion curves of the Helen Hayes (Plug-in Gait) marker set
  (hip about 30° flexed at foot strike, about 8° extended at 55 %; knee about 20° flexed in
  loading response, about 60° in swing);
- Winter, D. A. (2009). *Biomechanics and Motor Control of Human Movement*, 4th ed., Wiley (after
  Winter, D. A. (1991). *The Biomechanics and Motor Control of Human Gait: Normal, Elderly and
  Pathological*, 2nd ed., University of Waterloo Press): the ankle angle and the ground reaction
  forces of normal walking at natural cadence;
- Perry, J. & Burnfield, J. M. (2010). *Gait Analysis: Normal and Pathological Function*, 2nd
  ed., SLACK: the same phases (loading response 0–12 %, terminal stance 30–50 %, pre-swing
  50–60 %) and peak values.

They are rounded readings of those mean curves (degrees to the nearest degree, forces to 0.01
body weight), enough for the synthetic trial to look like walking: peaks of the right size at
the right phase. They are not a reference data set (and were not re-digitised from the figures
for this table): use the published tables for that.

Angles in degrees: hip flexion (+) of the thigh from the pelvis, knee flexion (+), ankle
dorsiflexion (+) of the foot from the neutral (foot at 90° to the shank). Ground reaction on
the right foot in body weights, stance only: vertical (up +), anterior–posterior (forward +;
braking then propulsion), medio-lateral (lateral +; mostly medial).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Dict, Tuple

import numpy as np

from . import outputs

if TYPE_CHECKING:
    from .process import Result

#: Phases of the tables below (% of the gait cycle), 0 to 95 (100 is 0 again).
PHASES = np.arange(0, 100, 5)

#: Joint angles (deg) at :data:`PHASES`: hip and knee after Kadaba et al. (1990), ankle after Winter (2009).
ANGLES_DEG: Dict[str, Tuple[float, ...]] = {
    #        0    5   10   15   20   25   30   35   40   45   50   55   60   65   70   75   80   85   90   95
    "hip": (32, 31, 29, 26, 22, 17, 12, 7, 2, -3, -7, -8, -3, 6, 16, 25, 31, 34, 34, 33),
    "knee": (7, 13, 18, 20, 18, 14, 10, 7, 6, 7, 12, 22, 37, 52, 61, 62, 55, 40, 22, 9),
    "ankle": (0, -5, -2, 2, 5, 7, 8, 9, 10, 10, 8, 2, -10, -17, -12, -5, -1, 0, 1, 1),
}

#: Phases (% of the gait cycle) of the ground reaction table: stance, 0 to 60 %.
GRF_PHASES = np.array([0, 2, 5, 8, 12, 15, 20, 25, 30, 35, 40, 45, 48, 50, 53, 56, 58, 60], dtype=float)

#: Ground reaction on the right foot (body weights) at :data:`GRF_PHASES`: Winter (2009),
#: Perry & Burnfield (2010). Vertical double hump (1.15 BW at 12 %, 0.78 at 30 %, 1.12 at
#: 48 %), braking then propulsion of about 0.2 BW, a medial force of about 0.05 BW.
GRF_BW: Dict[str, Tuple[float, ...]] = {
    #            0     2     5     8    12    15    20    25    30    35    40    45    48    50    53    56    58   60
    "vertical": (0.0, 0.45, 0.85, 1.05, 1.15, 1.12, 1.00, 0.86, 0.78, 0.80, 0.92, 1.06, 1.10, 1.02, 0.75, 0.38, 0.13, 0.0),
    "anterior": (0.0, -0.05, -0.11, -0.15, -0.15, -0.13, -0.08, -0.04, 0.0, 0.04, 0.09, 0.16, 0.19, 0.19, 0.16, 0.09, 0.03, 0.0),
    "lateral": (0.0, 0.02, -0.03, -0.05, -0.06, -0.06, -0.05, -0.04, -0.04, -0.04, -0.05, -0.05, -0.05, -0.05, -0.04, -0.02,
                -0.01, 0.0),
}


#: Centre of pressure along the foot (m, forward of the ankle joint centre) at
#: :data:`GRF_PHASES`: a heel-to-toe progression of the usual shape (quick under the heel to
#: foot flat, slow in mid-stance, quick again over the forefoot at push-off), from 5 cm behind
#: the ankle at heel strike to 17 cm ahead of it at toe off. A plausible path for a 26 cm foot,
#: not a value of the cited tables.
COP_M = (-0.05, -0.04, -0.02, 0.0, 0.02, 0.03, 0.045, 0.06, 0.07, 0.085, 0.10, 0.12, 0.13, 0.14, 0.15, 0.16, 0.165, 0.17)


def fourier(values: Tuple[float, ...], harmonics: int) -> Tuple[float, np.ndarray]:
    """``(mean, coeffs)``: the trigonometric interpolant of ``values`` sampled at equal phases
    over one period (the discrete Fourier transform), truncated to ``harmonics`` harmonics;
    ``coeffs`` (harmonics, 2) the ``(a_k, b_k)`` of ``a_k cos(k ω t) + b_k sin(k ω t)``, t from
    the first sample."""
    v = np.asarray(values, dtype=float)
    n = len(v)
    if not 0 < harmonics < n / 2:
        raise ValueError(f"fourier: {harmonics} harmonics of {n} samples (1 to {(n - 1) // 2})")
    c = np.fft.rfft(v) / n
    k = np.arange(1, harmonics + 1)
    return float(c[0].real), np.stack([2 * c[k].real, -2 * c[k].imag], axis=1)


def ground_reaction(phase: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """``(grf, cop)`` at gait-cycle ``phase`` (T,) in [0, 1): the ground reaction (T, 3) in body
    weights, (anterior, vertical, lateral), and the centre of pressure (T,) in m forward of the
    ankle (:data:`COP_M`), the tables' shape-preserving (PCHIP) interpolation in stance; in
    swing the force is zero and the centre of pressure stays at the toe."""
    from scipy.interpolate import PchipInterpolator

    x = np.asarray(phase, dtype=float) * 100
    grf = np.zeros(x.shape + (3,))
    stance = (x >= 0) & (x <= GRF_PHASES[-1])
    for j, k in enumerate(("anterior", "vertical", "lateral")):
        grf[stance, j] = PchipInterpolator(GRF_PHASES, GRF_BW[k])(x[stance])
    cop = PchipInterpolator(GRF_PHASES, COP_M)(np.clip(x, 0, GRF_PHASES[-1]))
    return grf, cop


# --------------------------------------------------------------------------------------------
# Peaks of a processed gait cycle against normative ranges
# --------------------------------------------------------------------------------------------
#: Normative peaks of healthy adult walking at natural speed (Winter 2009; Perry & Burnfield
#: 2010): ``name → (low, high, phase_low %, phase_high %)``: the ankle's push-off power
#: generation (W/kg), the knee's flexion–extension moment peak (N·m/kg, its largest magnitude,
#: the extensor moment of loading response) and the hip's frontal (abductor) moment peak (N·m/kg).
NORMATIVE_PEAKS: Dict[str, Tuple[float, float, float, float]] = {
    "ankle push-off power": (3.0, 4.0, 45.0, 62.0),
    "knee sagittal moment": (0.4, 0.9, 5.0, 25.0),
    "hip frontal moment": (0.8, 1.0, 5.0, 30.0),
}


def gait_peaks(result: Result) -> Dict[str, Tuple[float, float]]:
    """``name → (value, phase %)`` of :data:`NORMATIVE_PEAKS` for ``result``'s first gait cycle
    (:func:`gidsym.lab.outputs.cycle_frames`), per kg of body mass: the ankle's largest joint
    power, the largest |JCS e1 moment| at the knee and |e2 moment| at the hip (non-orthogonal
    projection), phases from the cycle's first frame (0 %) to its last (100 %)."""
    mass = outputs.body_mass(result) or 1.0
    sel = outputs.cycle_frames(result)
    names = outputs.joint_names(result)
    M = result.joint_wrench("jcs")["M"][sel] / mass
    P = outputs.joint_power(result)[sel] / mass
    phase = np.linspace(0.0, 100.0, len(M))
    curves = {"ankle push-off power": P[:, names.index("ankle")],
              "knee sagittal moment": np.abs(M[:, names.index("knee"), 0]),
              "hip frontal moment": np.abs(M[:, names.index("hip"), 1])}
    out = {}
    for k, v in curves.items():
        i = int(np.nanargmax(v))
        out[k] = (float(v[i]), float(phase[i]))
    return out
