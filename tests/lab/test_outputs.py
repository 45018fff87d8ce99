"""gidsym.lab.outputs: JCS axes and projections against hand cases, frames, rotated-lab invariance,
joint power against the energy balance, normalisations, time normalisation and gait cycles."""

from __future__ import annotations

import numpy as np
import pytest
from gidsym.reference.cases import batch_inputs, random_chain, smooth_motion

import gidsym
from gidsym.lab import outputs
from gidsym.reference.conventional import rotation_xyz, rotation_xyz_derivatives
from gidsym.errors import InputError
from gidsym.lab.synthetic import Z_UP, gait_result
from tests.helpers.results import result_of


def Rz(a):
    a = np.asarray(a, float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)


def Rx(a):
    a = np.asarray(a, float)
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1), np.stack([z, s, c], -1)], -2)


def random_rotations(rng, T):
    return rotation_xyz(rng.uniform(-1.2, 1.2, (T, 3)))


# ---------------------------------------------------------------------------------- JCS axes
def test_jcs_axes_hand_case_flexion():
    th = np.array([0.0, 0.4, -1.0])
    I = np.broadcast_to(np.eye(3), (3, 3, 3))
    c, s = np.cos(th), np.sin(th)
    # zxy (knee): e1 = proximal Z, e3 = distal Y = (−s, c, 0), e2 = unit(e3 × e1) = (c, s, 0)
    e1, e2, e3 = outputs.jcs_axes(I, Rz(th), "zxy")
    np.testing.assert_allclose(e1, np.tile([0, 0, 1.0], (3, 1)), atol=1e-15)
    np.testing.assert_allclose(e3, np.stack([-s, c, 0 * c], 1), atol=1e-15)
    np.testing.assert_allclose(e2, np.stack([c, s, 0 * c], 1), atol=1e-15)
    # zyx (ankle): e3 = distal X = (c, s, 0), e2 = unit(e1 × e3) = (−s, c, 0)
    e1, e2, e3 = outputs.jcs_axes(I, Rz(th), "zyx")
    np.testing.assert_allclose(e3, np.stack([c, s, 0 * c], 1), atol=1e-15)
    np.testing.assert_allclose(e2, np.stack([-s, c, 0 * c], 1), atol=1e-15)


def test_jcs_axes_w_replaces_proximal_z_and_is_made_unit():
    I = np.eye(3)[None]
    w = np.array([[0.0, 2.0, 2.0]])  # not unit, not the Z axis
    e1, e2, e3 = outputs.jcs_axes(I, I, "zxy", w_proximal=w)
    np.testing.assert_allclose(e1, [[0, 2 ** -0.5, 2 ** -0.5]], atol=1e-15)
    np.testing.assert_allclose(e3, [[0, 1.0, 0]])
    np.testing.assert_allclose(np.linalg.norm(e2), 1.0)
    assert abs(e2 @ e1[0]) < 1e-15 and abs(e2 @ e3[0]) < 1e-15


def test_jcs_axes_degenerate_and_nan_frames_are_nan_without_warning():
    R = np.broadcast_to(np.eye(3), (3, 3, 3)).copy()
    Rd = R.copy()
    Rd[1] = Rx(np.pi / 2)  # distal Y along proximal Z: e1 ∥ e3, no floating axis
    Rd[2, 0, 1] = np.nan  # in the distal Y axis
    e1, e2, e3 = outputs.jcs_axes(R, Rd, "zxy")
    assert np.all(np.isfinite(e2[0])) and np.all(np.isnan(e2[1])) and np.all(np.isnan(e2[2]))
    c = outputs.project(np.ones((3, 3)), e1, e2, e3)
    assert np.all(np.isfinite(c[0])) and np.all(np.isnan(c[1:]))


def test_bad_sequence_and_projection_raise():
    I = np.eye(3)[None]
    with pytest.raises(InputError, match="sequence 'xyz'"):
        outputs.jcs_axes(I, I, "xyz")
    with pytest.raises(InputError, match="projection 'oblique'"):
        outputs.project(np.ones((1, 3)), *outputs.jcs_axes(I, I, "zxy"), projection="oblique")
    with pytest.raises(InputError, match=r"\(\.\.\., 3, 3\)"):
        outputs.jcs_axes(np.eye(2), I, "zxy")


# ---------------------------------------------------------------------------------- projections
def test_orthogonal_jcs_both_projections_equal_and_match_distal_scs(rng):
    """Pure flexion keeps e1 ⟂ e3: the JCS is orthonormal (Z, X, Y of the distal segment)."""
    T = 20
    Q = random_rotations(rng, T)  # arbitrary proximal attitude
    Rd = Q @ Rz(rng.uniform(-2, 2, T))
    v = rng.normal(size=(T, 3)) * 50
    e = outputs.jcs_axes(Q, Rd, "zxy")
    a = outputs.project(v, *e, projection="non-orthogonal")
    b = outputs.project(v, *e, projection="orthogonal")
    np.testing.assert_allclose(a, b, atol=1e-12)
    d = outputs.to_frame(v, Rd)
    np.testing.assert_allclose(a, d[:, [2, 0, 1]], atol=1e-12)


def test_non_orthogonal_hand_case():
    """e1 = Z, e3 = (0, cos a, sin a) (distal Y abducted by a about X), e2 = X: the
    non-orthogonal projection of e1 is (1, 0, 0), the orthogonal one (1, 0, sin a)."""
    a = 0.5
    I, Rd = np.eye(3)[None], Rx(np.array([a]))
    e1, e2, e3 = outputs.jcs_axes(I, Rd, "zxy")
    np.testing.assert_allclose(e2, [[1.0, 0, 0]], atol=1e-15)
    np.testing.assert_allclose(outputs.project(e1, e1, e2, e3), [[1, 0, 0]], atol=1e-15)
    np.testing.assert_allclose(outputs.project(e1, e1, e2, e3, "orthogonal"), [[1, 0, np.sin(a)]], atol=1e-15)
    np.testing.assert_allclose(outputs.project(e3, e1, e2, e3), [[0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(outputs.project(e3, e1, e2, e3, "orthogonal"), [[np.sin(a), 0, 1]], atol=1e-15)
    v = np.array([[3.0, -2.0, 5.0]])  # = 3 e2 + (−2/cos a) e3 + (5 + 2 tan a) e1
    np.testing.assert_allclose(outputs.project(v, e1, e2, e3), [[5 + 2 * np.tan(a), 3, -2 / np.cos(a)]], rtol=1e-14)


@pytest.mark.parametrize("sequence", ["zyx", "zxy"])
def test_non_orthogonal_reconstructs_exactly(rng, sequence):
    T = 50
    Rp, Rd = random_rotations(rng, T), random_rotations(rng, T)
    v = rng.normal(size=(T, 3)) * 80
    e1, e2, e3 = outputs.jcs_axes(Rp, Rd, sequence)
    assert np.max(np.abs(np.einsum("ti,ti->t", e1, e3))) > 0.3  # really non-orthogonal
    c = outputs.project(v, e1, e2, e3)
    np.testing.assert_allclose(c[:, :1] * e1 + c[:, 1:2] * e2 + c[:, 2:] * e3, v, atol=1e-11)
    o = outputs.project(v, e1, e2, e3, "orthogonal")
    np.testing.assert_allclose(o, np.stack([np.einsum("ti,ti->t", v, e) for e in (e1, e2, e3)], 1))
    assert np.max(np.abs(o - c)) > 1.0  # the two projections differ on a skew frame


def test_jcs_components_invariant_under_lab_rotation(rng):
    T = 30
    Rp, Rd = random_rotations(rng, T), random_rotations(rng, T)
    v = rng.normal(size=(T, 3))
    Q = rotation_xyz(np.array([0.3, -1.1, 2.0]))
    for seq in ("zyx", "zxy"):
        for proj in ("non-orthogonal", "orthogonal"):
            a = outputs.project(v, *outputs.jcs_axes(Rp, Rd, seq), projection=proj)
            b = outputs.project(v @ Q.T, *outputs.jcs_axes(Q @ Rp, Q @ Rd, seq), projection=proj)
            np.testing.assert_allclose(a, b, atol=1e-12)


def test_project_cov_matches_sampling(rng):
    """σ of the components of A v for correlated components of v (covariance Σ), against a
    Monte Carlo sample (200,000 draws: sampling error of σ ≈ 0.16 %)."""
    A = rng.normal(size=(3, 3))
    L = rng.normal(size=(3, 3))
    cov = L @ L.T
    x = rng.normal(size=(200000, 3)) @ L.T
    np.testing.assert_allclose(outputs.project_cov(cov, A), (x @ A.T).std(0), rtol=0.01)
    diag = np.sqrt(np.einsum("kj,j->k", A**2, np.diag(cov)))  # what independence would give
    assert np.max(np.abs(diag / outputs.project_cov(cov, A) - 1)) > 0.05


# ---------------------------------------------------------------------------------- Result level
def test_synthetic_result_frames_and_sign():
    r = gait_result()
    ics = outputs.joint_wrench(r, "ics")
    np.testing.assert_array_equal(ics["M"], r.M)
    d = outputs.joint_wrench(r, "distal")
    np.testing.assert_allclose(d["M"], np.einsum("tnji,tnj->tni", r.R, r.M), atol=1e-12)
    p = outputs.joint_wrench(r, "proximal")
    np.testing.assert_allclose(p["F"][:, 0], np.einsum("tji,tj->ti", r.R[:, 1], r.F[:, 0]), atol=1e-12)
    np.testing.assert_allclose(p["F"][:, 2], np.einsum("tji,tj->ti", r.trial.R_above, r.F[:, 2]), atol=1e-12)
    j = r.joint_wrench("jcs")
    # sagittal legs: the ankle and knee JCS are orthonormal (Z, Y, X / Z, X, Y of the distal
    # segment), so their JCS components are permuted distal-SCS components
    np.testing.assert_allclose(j["M"][:, 0], d["M"][:, 0][:, [2, 1, 0]], atol=1e-9)
    np.testing.assert_allclose(j["M"][:, 1], d["M"][:, 1][:, [2, 0, 1]], atol=1e-9)
    o = r.joint_wrench("jcs", "orthogonal")
    np.testing.assert_allclose(o["M"][:, :2], j["M"][:, :2], atol=1e-9)
    assert np.max(np.abs(o["M"][:, 2] - j["M"][:, 2])) > 0.05  # the 3D pelvis tilts the hip JCS


def test_missing_segment_above_is_a_clear_error():
    r = gait_result()
    r.trial.R_above = None
    for frame in ("jcs", "proximal"):
        with pytest.raises(InputError, match=r"joint 'hip'.*R_above.*'ics' or 'distal'"):
            outputs.joint_wrench(r, frame)
    outputs.joint_wrench(r, "distal")  # the other frames do not need it
    with pytest.raises(InputError, match="frame 'scs'"):
        outputs.joint_wrench(r, "scs")


def test_w_vectors_give_e1():
    r = gait_result()
    T, n = r.F.shape[:2]
    rng = np.random.default_rng(3)
    w = rng.normal(size=(T, n + 1, 3))
    r.trial.w = w
    e1, _, _ = outputs.joint_axes(r)
    for i in range(n):
        np.testing.assert_allclose(e1[:, i], w[:, i + 1] / np.linalg.norm(w[:, i + 1], axis=1)[:, None])
    r.trial.w = w[:, :n]
    with pytest.raises(InputError, match="trial.w"):
        outputs.joint_axes(r)


def test_lab_y_up_vs_z_up_same_anatomical_outputs():
    """The same trial expressed in a Z-up laboratory (dynamics re-run with gravity along −Z):
    JCS and SCS components and powers are unchanged; ICS vectors are rotated."""
    a, b = gait_result(), gait_result(lab_quaternion=Z_UP)
    np.testing.assert_allclose(b.trial.gravity, [0, 0, -9.81], atol=1e-12)
    scale = np.max(np.abs(a.M))
    for frame in ("jcs", "proximal", "distal"):
        for proj in ("non-orthogonal", "orthogonal"):
            wa, wb = a.joint_wrench(frame, proj), b.joint_wrench(frame, proj)
            np.testing.assert_allclose(wb["M"], wa["M"], atol=1e-10 * scale)
            np.testing.assert_allclose(wb["F"], wa["F"], atol=1e-10 * np.max(np.abs(a.F)))
    np.testing.assert_allclose(b.power(), a.power(), atol=1e-10 * np.max(np.abs(a.power())))
    Q = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0.0]])
    np.testing.assert_allclose(b.M, a.M @ Q.T, atol=1e-10 * scale)
    assert np.max(np.abs(b.M - a.M)) > 10


# ---------------------------------------------------------------------------------- power
def _kinematics(case, chain):
    """Exact R, ω, α (from Ṙ Rᵀ, independent of quaternions) and CoM v, a of a case."""
    R, Rd, Rdd = rotation_xyz_derivatives(case["angles"], case["angles_dot"], case["angles_ddot"])
    W = np.einsum("tnij,tnkj->tnik", Rd, R)
    A = np.einsum("tnij,tnkj->tnik", Rdd, R) + np.einsum("tnij,tnkj->tnik", Rd, Rd)
    vee = lambda S: np.stack([S[..., 2, 1], S[..., 0, 2], S[..., 1, 0]], -1)  # noqa: E731
    b = chain.bsp_arrays()
    cs = b["com"]
    rc = case["p"] + np.einsum("tnij,nj->tni", R, cs)
    vc = case["pdot"] + np.einsum("tnij,nj->tni", Rd, cs)
    ac = case["pddot"] + np.einsum("tnij,nj->tni", Rdd, cs)
    return R, vee(W), vee(A), rc, vc, ac, b


def _result(chain, case, out, R, omega, T, **given):
    """The Result of a case hanging from a fixed base (the segment above at rest)."""
    given.setdefault("p_above", np.tile([0.3, -0.2, 1.4], (T, 1)))
    return result_of(chain, out["F"], out["M"], R, omega, case["p"], case["pdot"], omega_above=np.zeros((T, 3)),
                     pdot_above=np.zeros((T, 3)), time=np.linspace(0, 1, T), **given)


def test_power_balances_mechanical_energy_of_a_chain_with_translating_joints(rng):
    """dE/dt of the chain (kinetic + potential) = Σ joint powers + power of the ground load,
    for a 3-segment chain hanging from a fixed base, driven in 3D, every joint translating."""
    chain = random_chain(3, rng)
    T = 2001
    case = smooth_motion(chain, T, rng, translate=0.05)
    out = gidsym.evaluate(chain, "numpy", **batch_inputs(case))
    R, om, al, rc, vc, ac, b = _kinematics(case, chain)
    g = case["gravity"]
    m, Is = b["mass"], b["inertia"]
    Iw = np.einsum("tnij,njk,tnlk->tnil", R, Is, R)
    E = (0.5 * m * np.einsum("tni,tni->tn", vc, vc) + 0.5 * np.einsum("tni,tnij,tnj->tn", om, Iw, om)
         - m * np.einsum("tni,i->tn", rc, g)).sum(1)
    dE = (m * np.einsum("tni,tni->tn", vc, ac - g) + np.einsum("tni,tnij,tnj->tn", om, Iw, al)).sum(1)
    t = np.linspace(0, 1, T)
    fd = np.gradient(E, t)
    np.testing.assert_allclose(dE[5:-5], fd[5:-5], atol=1e-4 * np.max(np.abs(dE)))  # dE/dt itself
    r = _result(chain, case, out, R, om, T)
    P = outputs.joint_power(r)
    cop, grf, grm = case["cop_ground"], case["grf_ground"], case["grm_ground"]
    P_ground = np.einsum("ti,ti->t", grf, outputs.coincident_velocity(case["pdot"][:, 0], om[:, 0],
                                                                      case["p"][:, 0], cop)) \
        + np.einsum("ti,ti->t", grm, om[:, 0])
    scale = np.max(np.abs(dE))
    np.testing.assert_allclose(P.sum(1) + P_ground, dE, atol=1e-9 * scale)
    # the translational terms matter here: the balance fails without them
    parent_om = np.concatenate([om[:, 1:], np.zeros((T, 1, 3))], axis=1)
    P_rot = np.einsum("tni,tni->t", out["M"], om - parent_om)
    assert np.max(np.abs(P_rot + P_ground - dE)) > 1e3 * 1e-9 * scale


def test_pendulum_swinging_under_gravity():
    """A rigid segment hinged at a fixed pivot, θ(t) = A sin Ωt about Z (Y-up lab): flexion
    moment I_P θ̈ + m g l sin θ, no other component, power M θ̇ = d/dt (½ I_P θ̇² − m g l cos θ)."""
    m, l, Izz = 3.0, 0.25, 0.04
    chain = gidsym.Chain([gidsym.Segment("bob", mass=m, com=(0, -l, 0), inertia=np.diag([0.03, 0.01, Izz]))])
    T = 201
    t = np.linspace(0, 2, T)
    A, W = 0.8, 3.0
    th, thd, thdd = A * np.sin(W * t), A * W * np.cos(W * t), -A * W * W * np.sin(W * t)
    q = np.zeros((T, 1, 4))
    qd = np.zeros_like(q)
    qdd = np.zeros_like(q)
    c, s = np.cos(th / 2), np.sin(th / 2)
    q[:, 0, 0], q[:, 0, 3] = c, s
    qd[:, 0, 0], qd[:, 0, 3] = -s * thd / 2, c * thd / 2
    qdd[:, 0, 0], qdd[:, 0, 3] = -c * thd**2 / 4 - s * thdd / 2, -s * thd**2 / 4 + c * thdd / 2
    z = np.zeros((T, 3))
    g = np.array([0, -9.81, 0])
    out = gidsym.evaluate(chain, "numpy", p=np.zeros((T, 1, 3)), pddot=np.zeros((T, 1, 3)), q=q, qdot=qd,
                          qddot=qdd, cop=z, grf=z, grm=z, gravity=g)
    omega = np.zeros((T, 1, 3))
    omega[:, 0, 2] = thd
    r = result_of(chain, out["F"], out["M"], Rz(th)[:, None], omega, np.zeros((T, 1, 3)), np.zeros((T, 1, 3)),
                  omega_above=z, pdot_above=z, time=t, R_above=np.broadcast_to(np.eye(3), (T, 3, 3)), p_above=z,
                  joint_names=("pivot",), joint_sequences=("zxy",), gravity=g)
    Ip = Izz + m * l * l
    M1 = Ip * thdd + m * 9.81 * l * np.sin(th)
    jcs = outputs.joint_wrench(r, "jcs")["M"][:, 0]
    np.testing.assert_allclose(jcs[:, 0], M1, atol=1e-12 * np.max(np.abs(M1)))
    np.testing.assert_allclose(jcs[:, 1:], 0, atol=1e-12)
    P = outputs.joint_power(r)[:, 0]
    dE = Ip * thd * thdd + m * 9.81 * l * np.sin(th) * thd
    np.testing.assert_allclose(P, dE, atol=1e-12 * np.max(np.abs(dE)))


def test_static_stance_hand_statics():
    """Quiet standing, segments aligned with the lab (Y up), the ground reaction under the
    foot: each joint moment is minus the moment about the joint of the loads below it."""
    chain = gidsym.lower_limb(body_mass=70.0)
    T = 4
    b = chain.bsp_arrays()
    P = np.array([[0, 0.08, 0.1], [0, 0.51, 0.1], [0, 0.93, 0.1]])  # ankle, knee, hip
    cop = np.array([0.06, 0.0, 0.11])
    grf = np.array([8.0, 0.45 * 70 * 9.81, -5.0])
    g = np.array([0, -9.81, 0])
    q = np.zeros((T, 3, 4))
    q[..., 0] = 1
    out = gidsym.evaluate(chain, "numpy", p=np.broadcast_to(P, (T, 3, 3)), pddot=np.zeros((T, 3, 3)), q=q,
                          qdot=np.zeros_like(q), qddot=np.zeros_like(q), cop=np.tile(cop, (T, 1)),
                          grf=np.tile(grf, (T, 1)), grm=np.zeros((T, 3)), gravity=g)
    I3 = np.broadcast_to(np.eye(3), (T, 3, 3, 3))
    r = result_of(chain, out["F"], out["M"], I3, np.zeros((T, 3, 3)), np.broadcast_to(P, (T, 3, 3)),
                  np.zeros((T, 3, 3)), omega_above=np.zeros((T, 3)), pdot_above=np.zeros((T, 3)),
                  time=np.arange(T) / 100.0, R_above=I3[:, 0], p_above=np.zeros((T, 3)),
                  joint_names=("ankle", "knee", "hip"), gravity=g)
    jcs = outputs.joint_wrench(r, "jcs")["M"][0]
    for i in range(3):
        Mi = -np.cross(cop - P[i], grf) - sum(np.cross(P[k] + b["com"][k] - P[i], b["mass"][k] * g) for k in range(i + 1))
        expect = Mi[[2, 1, 0]] if i == 0 else Mi[[2, 0, 1]]  # ankle (Z, Y, X), knee/hip (Z, X, Y)
        np.testing.assert_allclose(jcs[i], expect, atol=1e-10)
    np.testing.assert_allclose(outputs.joint_power(r), 0, atol=1e-12)


def test_top_power_nan_without_segment_above():
    r = gait_result()
    r.omega_above = None
    P = outputs.joint_power(r)
    assert np.all(np.isnan(P[:, 2])) and np.all(np.isfinite(P[:, :2]))


def test_nan_frame_stays_in_its_frame():
    r = gait_result()
    r.M = r.M.copy()
    r.M[7, 1] = np.nan
    r.R = r.R.copy()
    r.R[12, 0, 0, 0] = np.nan
    j = outputs.joint_wrench(r, "jcs")["M"]
    bad = np.isnan(j).any(axis=2)
    assert bad[7, 1] and bad[12, 0] and bad.sum() == 2  # the foot is the distal segment of the ankle only
    P = outputs.joint_power(r)
    assert np.isnan(P[7, 1]) and np.isfinite(np.delete(P[:, 1], 7)).all()


# ---------------------------------------------------------------------------------- normalisation
def test_normalise():
    x = np.array([150.0, -75.0])
    np.testing.assert_allclose(outputs.normalise(x, 75.0), [2.0, -1.0])
    np.testing.assert_allclose(outputs.normalise(x, 75.0, "weight", gravity=10.0), [0.2, -0.1])
    np.testing.assert_allclose(outputs.normalise(x, 75.0, "weight-height", height=2.0, gravity=10.0), [0.1, -0.05])
    with pytest.raises(InputError, match="body mass"):
        outputs.normalise(x, 0.0)
    with pytest.raises(InputError, match="height"):
        outputs.normalise(x, 75.0, "weight-height")


def test_time_normalise_linear_exact_and_shapes():
    t = 1.3 + np.arange(50) / 100.0
    x = np.stack([2 + 3 * t, -t], 1)[:, None, :] * np.ones((1, 4, 1))  # (T, 4, 2)
    y = outputs.time_normalise(x, t, 1.4, 1.7, points=31)
    ts = np.linspace(1.4, 1.7, 31)
    assert y.shape == (31, 4, 2)
    np.testing.assert_allclose(y[:, 2, 0], 2 + 3 * ts, rtol=1e-14)
    np.testing.assert_allclose(y[:, 0, 1], -ts, rtol=1e-14)


def test_time_normalise_sine_within_interpolation_error():
    t = np.arange(201) / 100.0
    w = 2 * np.pi * 1.5
    y = outputs.time_normalise(np.sin(w * t), t, 0.233, 1.5667, points=101)
    ts = np.linspace(0.233, 1.5667, 101)
    assert np.max(np.abs(y - np.sin(w * ts))) <= w * w * 0.01**2 / 8 + 1e-15


def test_time_normalise_bad_input():
    t = np.arange(10) / 100.0
    with pytest.raises(InputError, match="outside the recorded times"):
        outputs.time_normalise(t, t, 0.0, 0.2)
    with pytest.raises(InputError, match="start < end"):
        outputs.time_normalise(t, t, 0.05, 0.02)
    with pytest.raises(InputError, match="strictly increasing"):
        outputs.time_normalise(t, t[::-1], 0.0, 0.05)
    y = outputs.time_normalise(np.where(np.arange(10) == 5, np.nan, t), t, 0.0, 0.09, points=10)
    assert np.isnan(y[5]) and np.isfinite(np.delete(y, 5)).all()


# ---------------------------------------------------------------------------------- events
def test_gait_cycles_from_c3d_like_events():
    ev = {"Right Foot Strike": [2.74, 1.66], "Right Foot Off": [2.364, 3.5],
          "Left_Foot_Strike": [2.2235, 3.33], "Left Foot Off": [1.81, 2.892], "Other": [1.0]}
    cyc = outputs.gait_cycles(ev)
    assert [(c.side, c.start, c.end) for c in cyc] == [("right", 1.66, 2.74), ("left", 2.2235, 3.33)]
    assert outputs.gait_cycles(ev, "left") == [outputs.Cycle("left", 2.2235, 3.33)]
    assert outputs.gait_cycles({"RHS": [0.1, 1.2, 2.3]}) == [outputs.Cycle("right", 0.1, 1.2),
                                                              outputs.Cycle("right", 1.2, 2.3)]
    assert outputs.gait_cycles({"Right Foot Strike": [1.0]}) == []
    assert outputs.event_kind("right:heel strike") == ("right", "strike")
    assert outputs.event_kind("Left Initial Contact") == ("left", "strike")


def test_result_cycle_within_recorded_times():
    r = gait_result()
    c = outputs.result_cycle(r)
    assert (c.side, c.start, c.end) == ("right", 0.0, 1.0)
    r.trial.events = {"Right Foot Strike": [0.5, 1.5]}
    assert outputs.result_cycle(r) is None


def test_top_joint_through_the_segment_above_equals_the_same_joint_inside_a_chain(rng):
    """Cut a 3-segment chain below its root: the root becomes the segment above; the new top
    joint's JCS wrench and power (from R_above, omega_above, pdot_above, p_above) are those of
    the same joint in the full chain (from the parent's R, ω, ṗ, p)."""
    chain = random_chain(3, rng)
    T = 40
    case = smooth_motion(chain, T, rng, translate=0.05)
    out = gidsym.evaluate(chain, "numpy", **batch_inputs(case))
    R, om, _, _, _, _, _ = _kinematics(case, chain)
    full = _result(chain, case, out, R, om, T, joint_names=("ankle", "knee", "hip"),
                   R_above=np.broadcast_to(np.eye(3), (T, 3, 3)))
    sub_chain = gidsym.Chain(list(chain.segments[:2]), name="sub")
    sub = result_of(sub_chain, out["F"][:, :2], out["M"][:, :2], R[:, :2], om[:, :2], case["p"][:, :2],
                    case["pdot"][:, :2], omega_above=om[:, 2], pdot_above=case["pdot"][:, 2], R_above=R[:, 2],
                    p_above=case["p"][:, 2], joint_names=("ankle", "knee"), time=full.time)
    for proj in ("non-orthogonal", "orthogonal"):
        a, b = outputs.joint_wrench(full, "jcs", proj), outputs.joint_wrench(sub, "jcs", proj)
        np.testing.assert_allclose(b["M"], a["M"][:, :2], rtol=1e-13, atol=1e-12)
    np.testing.assert_allclose(outputs.joint_power(sub), outputs.joint_power(full)[:, :2], rtol=1e-13, atol=1e-12)
    assert outputs.joint_names(_result(chain, case, out, R, om, T)) == ("s0_s1", "s1_s2", "s2_above")  # the default


def test_stance_from_events_of_any_naming():
    """The readers' stance phases and the outputs' gait cycles read events through one parser."""
    from gidsym.lab.events import stance_mask

    t = np.arange(0, 3.0, 0.5)
    for ev in ({"Right Foot Strike": [0.5, 2.5], "Right Foot Off": [1.5]},
               {"RHS": [0.5, 2.5], "RTO": [1.5]}, {"right:heel strike": [0.5, 2.5], "right:toe off": [1.5]}):
        assert stance_mask(ev, "right", t).tolist() == [False, True, True, True, False, True]
        assert outputs.gait_cycles(ev) == [outputs.Cycle("right", 0.5, 2.5)]
        assert stance_mask(ev, "left", t) is None
    assert stance_mask({"Left Foot Off": [1.0]}, "left", t).tolist() == [True, True, True, False, False, False]
    assert outputs.event_kind("Right Hand Release") == ("right", "off")


def test_cycle_names_its_events():
    hand = outputs.gait_cycles({"Right Hand Contact": [0.0, 0.78]})
    assert hand == [outputs.Cycle("right", 0.0, 0.78)] and hand[0].describe() == "right cycle (Right Hand Contact to the next)"
    assert outputs.gait_cycles({"LHS": [1.0, 2.0]})[0].describe() == "left gait cycle"
