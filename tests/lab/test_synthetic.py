"""Synthetic trials with known answers through gidsym.process: a pendulum swinging freely under
gravity, a static stance, a lab rotated from Y up to Z up, a foot on two plates, marker gaps."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import gidsym
from gidsym import Chain, DataError, Load, Segment, Trial
from gidsym.lab.synthetic import gait, gait_result, gait_trial

ORDERS = ("differentiate-then-filter", "filter-then-differentiate")


def _rz(theta):
    c, s = np.cos(theta), np.sin(theta)
    R = np.zeros(theta.shape + (3, 3))
    R[..., 0, 0], R[..., 0, 1], R[..., 1, 0], R[..., 1, 1], R[..., 2, 2] = c, -s, s, c, 1.0
    return R


# -- a rigid segment swinging under gravity ---------------------------------------------------------------
M_ROD, D_ROD, I_ZZ = 2.0, 0.3, 0.02  # kg, m (pivot to CoM), kg·m² about the CoM
G = 9.81


def _pendulum(rate=1000.0, duration=2.0, theta0=1.0):
    """Free swing about a fixed pivot, integrated to 1e-13: θ'' = −m g d sin θ / I_P."""
    IP = I_ZZ + M_ROD * D_ROD**2
    f = lambda t, y: [y[1], -M_ROD * G * D_ROD * np.sin(y[0]) / IP]  # noqa: E731
    t = np.arange(int(duration * rate) + 1) / rate
    sol = solve_ivp(f, (0, duration), [theta0, 0.0], t_eval=t, method="DOP853", rtol=1e-13, atol=1e-13)
    th, thd = sol.y
    thdd = -M_ROD * G * D_ROD * np.sin(th) / IP
    chain = Chain([Segment("rod", mass=M_ROD, com=(0.0, -D_ROD, 0.0),
                           inertia=((0.02, 0, 0), (0, 0.003, 0), (0, 0, I_ZZ)), loads=())], name="pendulum")
    T = len(t)
    trial = Trial(name="pendulum", rate=rate, segments=("rod",), p=np.tile([0.0, 1.0, 0.0], (T, 1, 1)),
                  R=_rz(th)[:, None], gravity=np.array([0.0, -G, 0.0]), chain=chain,
                  joint_names=("pivot",), joint_sequences=("zxy",))
    # the pivot force, analytic: m (a_c − g), c = R (0, −d, 0)
    c = np.stack([D_ROD * np.sin(th), -D_ROD * np.cos(th), 0 * th], 1)
    a = np.stack([D_ROD * (thdd * np.cos(th) - thd**2 * np.sin(th)),
                  D_ROD * (thdd * np.sin(th) + thd**2 * np.cos(th)), 0 * th], 1)
    return trial, M_ROD * (a - np.array([0.0, -G, 0.0])), c


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("differentiator", ["central", "spline"])
def test_pendulum_free_swing(order, differentiator):
    """Swinging freely, the pivot transmits no moment and the analytic force. Unfiltered
    derivatives at 1 kHz: central differences err by h²/12 |θ''''| ≈ 1e-7 · 900 rad/s², i.e.
    |M| ≈ I_P · 1e-4 ≈ 2e-5 N·m against m g d = 5.9 N·m. Excluded: the one-sided ends of
    central differences (3 frames), and for the cubic smoothing spline the 10 frames where its
    natural end conditions (zero second derivative) act."""
    trial, F_ref, _ = _pendulum()
    res = gidsym.process(trial, derivatives=order, cutoff_hz=None, differentiator=differentiator,
                         spline_lam=1e-15)
    inner = slice(3, -3) if differentiator == "central" else slice(10, -10)
    mgd = M_ROD * G * D_ROD
    assert np.max(np.abs(res.M[inner, 0])) < 1e-4 * mgd
    assert np.max(np.abs(res.F[inner, 0] - F_ref[inner])) < 1e-4 * M_ROD * G
    # the test can fail: a wrong BSP gives a moment of the order of m g d
    wrong = Chain([Segment("rod", mass=M_ROD, com=(0.0, -0.9 * D_ROD, 0.0),
                           inertia=((0.02, 0, 0), (0, 0.003, 0), (0, 0, I_ZZ)), loads=())], name="wrong")
    bad = gidsym.process(trial, chain=wrong, derivatives=order, cutoff_hz=None)
    assert np.max(np.abs(bad.M[inner, 0])) > 0.05 * mgd


def test_pendulum_filtered_matches_away_from_the_ends():
    """With a 20 Hz zero-lag filter (the swing is at 0.9 Hz) both orders stay within 1e-3 of the
    analytic answer except in the first and last 0.2 s. There the odd reflection that pads the
    signal (MATLAB's and scipy's filtfilt) keeps value and slope but flips the curvature, and
    the second derivatives are wrong: at the first frame by half of m g d."""
    trial, F_ref, _ = _pendulum()
    mgd = M_ROD * G * D_ROD
    for order in ORDERS:
        res = gidsym.process(trial, derivatives=order, cutoff_hz=20.0)
        inner = slice(200, -200)
        assert np.max(np.abs(res.M[inner, 0])) < 1e-3 * mgd
        assert np.max(np.abs(res.F[inner, 0] - F_ref[inner])) < 1e-3 * M_ROD * G
        assert np.max(np.abs(res.M[:5, 0])) > 0.1 * mgd  # the edge artefact is real


# -- a static stance ---------------------------------------------------------------------------------------
def _stance(frames=100, gravity=(0.0, -G, 0.0)):
    chain = gidsym.lower_limb(75.0)
    L = {"thigh": 0.43, "shank": 0.43}
    ang = {"thigh": 0.15, "shank": -0.10, "foot": 0.05}  # about Z, Y-up lab
    R = {k: _rz(np.array(v)) for k, v in ang.items()}
    hip = np.array([0.0, 0.9, 0.1])
    knee = hip + R["thigh"] @ [0, -L["thigh"], 0]
    ankle = knee + R["shank"] @ [0, -L["shank"], 0]
    p = np.tile(np.stack([ankle, knee, hip]), (frames, 1, 1))
    Rs = np.tile(np.stack([R["foot"], R["shank"], R["thigh"]]), (frames, 1, 1, 1))
    cop = ankle + np.array([0.05, -ankle[1], 0.01])
    grf, grm = np.array([15.0, 620.0, -8.0]), np.array([0.0, 2.5, 0.0])
    load = Load(cop=np.tile(cop, (frames, 1)), grf=np.tile(grf, (frames, 1)), grm=np.tile(grm, (frames, 1)),
                segment="foot")
    trial = Trial(name="stance", rate=100.0, segments=("foot", "shank", "thigh"), p=p, R=Rs,
                  loads={"ground": load}, gravity=np.array(gravity), chain=chain,
                  joint_names=("ankle", "knee", "hip"), joint_sequences=("zyx", "zxy", "zxy"))
    return trial, chain


@pytest.mark.parametrize("order", ORDERS)
def test_static_stance_balances_every_sub_chain(order):
    """Statics of the whole sub-chain below each joint (not the recursion): the proximal wrench
    on segment i balances the ground reaction and the weights of segments 1..i."""
    trial, chain = _stance()
    res = gidsym.process(trial, derivatives=order, cutoff_hz=6.0)
    g = trial.gravity
    b = chain.bsp_arrays()
    ld = trial.loads["ground"]
    for i in range(3):
        p_i = trial.p[0, i]
        F = -ld.grf[0] - g * b["mass"][: i + 1].sum()
        M = -ld.grm[0] - np.cross(ld.cop[0] - p_i, ld.grf[0])
        for j in range(i + 1):
            r_j = trial.p[0, j] + trial.R[0, j] @ b["com"][j]
            M = M - np.cross(r_j - p_i, b["mass"][j] * g)
        assert np.max(np.abs(res.F[:, i] - F)) < 1e-9 * np.abs(F).max()
        assert np.max(np.abs(res.M[:, i] - M)) < 1e-9 * np.abs(M).max()


# -- a trial rotated into another lab frame -----------------------------------------------------------------
def _gait_trial(**kw):
    """The synthetic gait trial (gidsym.lab.synthetic.gait) without its own BSPs (the preset is
    scaled by gidsym.process) and its exact batch inputs."""
    return dataclasses.replace(gait(**kw), chain=None, notes=[]), gait_trial(**kw)


def _rotated(trial, Q):
    loads = {k: Load(cop=ld.cop @ Q.T, grf=ld.grf @ Q.T, grm=ld.grm @ Q.T, segment=ld.segment)
             for k, ld in trial.loads.items()}
    return Trial(name=trial.name + " (Z up)", rate=trial.rate, segments=trial.segments, p=trial.p @ Q.T,
                 R=np.einsum("ij,tnjk->tnik", Q, trial.R), loads=loads, gravity=Q @ trial.gravity,
                 body_mass=trial.body_mass, joint_names=trial.joint_names, joint_sequences=trial.joint_sequences)


@pytest.mark.parametrize("order", ORDERS)
def test_y_up_and_z_up_labs_give_the_same_scs_moments(order):
    trial, _ = _gait_trial()
    Q = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])  # +90° about X: lab Y (up) → Z
    assert np.allclose(Q @ trial.gravity, [0, 0, -G])
    a = gidsym.process(trial, derivatives=order)
    b = gidsym.process(_rotated(trial, Q), derivatives=order)
    scs = lambda r, X: np.einsum("tnji,tnj->tni", r.R, X)  # noqa: E731  Rᵀ X
    for k in ("F", "M"):
        A, B = scs(a, getattr(a, k)), scs(b, getattr(b, k))
        assert np.max(np.abs(A - B)) < 1e-10 * np.abs(A).max()
    # and in the ICS they differ by the rotation
    assert np.max(np.abs(b.M - a.M @ Q.T)) < 1e-10 * np.abs(a.M).max()
    assert np.max(np.abs(b.M - a.M)) > 1.0  # the test can fail: the frames really differ


def test_synthetic_gait_matches_exact_derivatives():
    """Unfiltered central differences at 100 Hz against the trial's analytic derivatives: the
    difference is the O(h²) truncation error (here < 2 % of the peak moment, ends excluded)."""
    trial, _ = _gait_trial()
    res = gidsym.process(trial, cutoff_hz=None)
    exact = gait_result(chain=res.chain)
    inner = slice(2, -2)
    err = np.max(np.abs(res.M[inner] - exact.M[inner])) / np.abs(exact.M).max()
    assert err < 0.02
    assert np.max(np.abs(res.M[inner] - exact.M[inner])) > 1e-8  # a finite-difference result, not the exact one


def test_synthetic_gait_filtered_the_toolbox_way_within_its_cycle():
    """The demo's trial: one cycle recorded with 0.5 s before and after. Differentiated then
    filtered at 6 Hz (the toolbox), the JCS moments over the cycle stay within 5 % of each
    joint's peak of the exact ones (the filter's edge effects fall outside the cycle; what is
    left is the filter's attenuation of the normative curves' 4th to 6th harmonics, 4 to 6 Hz
    at a 1 s cycle: 3.9 % at the hip, 3.0 % at the knee, 0.3 % at the ankle, measured); the
    whole trial's first frames do not (the test can fail)."""
    trial = gait(margin_s=0.5)
    res, exact = gidsym.process(trial), gait_result(margin_s=0.5)
    a, b = res.joint_wrench()["M"], exact.joint_wrench()["M"]
    cyc = slice(50, 151)
    for i in range(3):
        assert np.max(np.abs(a[cyc, i] - b[cyc, i])) < 0.05 * np.abs(b[cyc, i]).max()
    assert np.max(np.abs(a[:3] - b[:3])) > 0.01 * np.abs(b).max()


# -- a foot on two plates -----------------------------------------------------------------------------------
def test_foot_on_two_plates_equals_the_combined_load():
    trial, _ = _gait_trial()
    one = trial.loads["ground"]
    d = np.array([0.05, 0.0, 0.02])
    a = Load(cop=one.cop + d, grf=0.4 * one.grf, grm=0.4 * one.grm, segment="foot")
    b = Load(cop=one.cop - (0.4 / 0.6) * d, grf=0.6 * one.grf, grm=0.6 * one.grm, segment="foot")
    two = Trial(**{**trial.__dict__, "loads": {"plate1": a, "plate2": b}, "notes": []})
    r1, r2 = gidsym.process(trial), gidsym.process(two)
    assert r2.chain.segment("foot").loads == ("plate1", "plate2")
    assert np.max(np.abs(r1.M - r2.M)) < 1e-10 * np.abs(r1.M).max()
    assert np.max(np.abs(r1.F - r2.F)) < 1e-10 * np.abs(r1.F).max()


# -- marker gaps, mismatched rates ----------------------------------------------------------------------------
def test_marker_gaps_stay_nan_and_are_reported():
    trial, _ = _gait_trial()
    p, R = trial.p.copy(), trial.R.copy()
    p[40:45, 1] = np.nan  # shank lost for 5 frames
    R[60:62, 0] = np.nan  # foot lost for 2 frames
    gap = Trial(**{**trial.__dict__, "p": p, "R": R, "notes": []})
    res = gidsym.process(gap)
    nanF = ~np.all(np.isfinite(res.M), axis=2)
    assert np.array_equal(np.flatnonzero(nanF[:, 0]), np.arange(60, 62))  # foot: its own gap only
    assert np.array_equal(np.flatnonzero(nanF[:, 1]), np.r_[40:45, 60:62])  # shank: its gap and the foot's
    assert np.array_equal(np.flatnonzero(nanF[:, 2]), np.r_[40:45, 60:62])  # thigh: every distal gap
    assert list(res.missing) == ["foot", "shank", "thigh"]
    assert any("'shank'" in n.text and "40–44" in n.text for n in res.notes)
    # each run of finite frames is filtered on its own: 35+ frames before the first gap the
    # backward pass's response to the run's end has decayed below 1e-3 of the peak moment
    full = gidsym.process(trial)
    assert np.max(np.abs(res.M[:5] - full.M[:5])) < 1e-3 * np.abs(full.M).max()


def test_mismatched_rates_are_refused():
    trial, g = _gait_trial()
    long = np.repeat(g["grf"], 20, axis=0)  # a plate at 20 × the kinematic rate
    with pytest.raises(DataError, match=r"load 'ground' field 'cop' has 2020 frames, the kinematics 101 at 100 Hz: "
                                        r"resample"):
        Trial(**{**trial.__dict__, "loads": {"ground": Load(cop=long, grf=long, grm=long, segment="foot")}})


def test_bad_trial_fields_are_named():
    trial, _ = _gait_trial()
    d = trial.__dict__
    with pytest.raises(DataError, match=r"field 'R', segment 'shank', frame 7: not a rotation"):
        R = trial.R.copy()
        R[7, 1] *= 1.1
        Trial(**{**d, "R": R})
    with pytest.raises(DataError, match=r"field 'p': expected shape \(T, 3, 3\)"):
        Trial(**{**d, "p": trial.p[:, :2]})
    with pytest.raises(DataError, match="acts on 'toe'"):
        Trial(**{**d, "loads": {"x": Load(cop=trial.p[:, 0], grf=trial.p[:, 0], grm=trial.p[:, 0], segment="toe")}})
    with pytest.raises(DataError, match="no body mass"):
        gidsym.process(Trial(**{**d, "body_mass": None}))
    with pytest.raises(DataError, match="derivatives 'smooth'"):
        gidsym.process(trial, derivatives="smooth")


# -- the synthetic gait looks like walking -------------------------------------------------------------------
def test_synthetic_angles_and_ground_reaction_are_the_normative_tables():
    """Joint angles read back from the trial's attitudes (relative rotations about the common
    flexion axis, the pelvis's mean tilt added back at the hip) within 1.1° of the tables (6
    harmonics of 20 samples); the ground reaction at the tables' phases equals the tables (one
    cycle of 101 frames: frame k at k % of the cycle)."""
    from gidsym.lab.normative import ANGLES_DEG, GRF_BW, GRF_PHASES
    from gidsym.lab.synthetic import LEG_ADDUCTION, PELVIS_TILT

    t = gait()
    R = t.R  # foot, shank, thigh

    def flexion(Rp, Rd):  # rotation of the distal frame from the proximal one about their common Z
        rel = np.einsum("tji,tjk->tik", Rp, Rd)
        assert np.allclose(rel[:, 2, 2], 1.0, atol=1e-12)  # one axis: the leg's adduction is common
        return np.degrees(np.arctan2(rel[:, 1, 0], rel[:, 0, 0]))

    knee = -flexion(R[:, 2], R[:, 1])
    ankle = flexion(R[:, 1], R[:, 0])
    thigh_about_z = np.degrees(np.arctan2(R[:, 2, 1, 0] / np.cos(LEG_ADDUCTION), R[:, 2, 0, 0]))
    hip = thigh_about_z - np.degrees(PELVIS_TILT)
    frames = np.arange(0, 100, 5)
    for name, curve in (("hip", hip), ("knee", knee), ("ankle", ankle)):
        assert np.max(np.abs(curve[frames] - np.array(ANGLES_DEG[name]))) < 1.1, name
    bw = t.body_mass * 9.81
    g = t.loads["ground"].grf / bw
    k = GRF_PHASES.astype(int)
    np.testing.assert_allclose(g[k], np.stack([GRF_BW["anterior"], GRF_BW["vertical"], GRF_BW["lateral"]], 1), atol=1e-12)
    assert np.all(g[61:] == 0)  # swing


@pytest.mark.parametrize("processed", [False, True], ids=["exact", "processed"])
def test_synthetic_peaks_are_those_of_walking(processed):
    """The demo's trial, exact and as ``gidsym demo --synthetic`` processes it: ankle push-off
    power 3.8–3.9 W/kg at 54 %, knee |e1| 0.70–0.71 N·m/kg at 13 %, hip |e2| 0.91 N·m/kg at
    12 % (measured), within the normative ranges and phases of tests/test_demo.py."""
    from tests.test_demo import assert_walking, walking_peaks

    res = gidsym.process(gait(margin_s=0.5)) if processed else gait_result(margin_s=0.5)
    peaks = walking_peaks(res, 0.0, 1.0)
    assert_walking(peaks)
    assert peaks["ankle"][0] > 0  # generation, not absorption
