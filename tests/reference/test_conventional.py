"""Tests of gidsym.reference.conventional: the three-step Cardan-angle inverse dynamics (numpy only).

Independent references used here:
- rotations: products of elementary matrices written out in this file;
- rates: high-order central finite differences of R(t) along smooth analytic trajectories;
- quaternions: R(q) by METHOD Eq. 24 and omega/alpha by Eqs. 22-23, written in this file;
- dynamics: hand statics equations, and a one-step Newton-Euler recursion at P_i in the ICS
  (METHOD Section 4, quaternion kinematics Eqs. 18-23) written in this file.
"""

from __future__ import annotations

import numpy as np
import pytest

from gidsym.reference.conventional import (
    angles_from_quaternion,
    angular_acceleration_xyz,
    angular_velocity_xyz,
    inverse_dynamics_conventional,
    quaternion_from_xyz,
    rotation_xyz,
    rotation_xyz_derivatives,
)

RTOL = 1e-10
G = np.array([0.0, -9.81, 0.0])


# ------------------------------------------------------------------------------ helpers


def close(a: np.ndarray, b: np.ndarray, rtol: float = RTOL) -> None:
    """Relative closeness w.r.t. the overall magnitude of the reference."""
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape
    scale = max(1.0, float(np.max(np.abs(b))))
    err = float(np.max(np.abs(a - b)))
    assert err <= rtol * scale, f"max abs err {err:.3e} > {rtol:.1e} * {scale:.3e}"


def rx(t: float) -> np.ndarray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(t: float) -> np.ndarray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rz(t: float) -> np.ndarray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def unskew(w: np.ndarray) -> np.ndarray:
    return np.stack([w[..., 2, 1], w[..., 0, 2], w[..., 1, 0]], axis=-1)


def qmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    sa, va, sb, vb = a[..., 0], a[..., 1:], b[..., 0], b[..., 1:]
    s = sa * sb - np.sum(va * vb, axis=-1)
    v = sa[..., None] * vb + sb[..., None] * va + np.cross(va, vb)
    return np.concatenate([s[..., None], v], axis=-1)


def qconj(q: np.ndarray) -> np.ndarray:
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def rot_q(q: np.ndarray) -> np.ndarray:
    """METHOD Eq. 24 written component by component."""
    s, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack(
        [
            np.stack([s*s + x*x - y*y - z*z, 2*(x*y - s*z), 2*(x*z + s*y)], -1),
            np.stack([2*(x*y + s*z), s*s - x*x + y*y - z*z, 2*(y*z - s*x)], -1),
            np.stack([2*(x*z - s*y), 2*(y*z + s*x), s*s - x*x - y*y + z*z], -1),
        ],
        -2,
    )


# Smooth analytic angle trajectories t(tau) = a0 + a1 sin(w tau + phi), exact derivatives.
def trajectory(rng: np.random.Generator, shape: tuple[int, ...], tau: np.ndarray,
               amp: float = 0.6):
    a0 = rng.uniform(-1.0, 1.0, shape)
    a0[..., 1] *= 0.6  # keep t2 away from +-pi/2
    a1 = rng.uniform(-amp, amp, shape)
    w = rng.uniform(0.5, 3.0, shape)
    ph = rng.uniform(0, 2 * np.pi, shape)

    def ang(t):
        t = np.asarray(t)
        t = t.reshape(t.shape + (1,) * len(shape))
        return a0 + a1 * np.sin(w * t + ph)

    def dang(t):
        t = np.asarray(t)
        t = t.reshape(t.shape + (1,) * len(shape))
        return a1 * w * np.cos(w * t + ph)

    def ddang(t):
        t = np.asarray(t)
        t = t.reshape(t.shape + (1,) * len(shape))
        return -a1 * w**2 * np.sin(w * t + ph)

    return ang(tau), dang(tau), ddang(tau), ang, dang


# Finite differences: 5-point central stencils with step H = 1e-3 s. Truncation error is
# O(H^4) ~ 1e-12 for these O(1)-frequency trajectories, round-off ~ eps/H ~ 1e-13 (first
# derivative) and eps/H^2 ~ 1e-10 (second), so 1e-9 is a safe, still meaningful, tolerance.
H = 1e-3
FD_TOL = 1e-9


def d1(f, t):
    return (f(t - 2*H) - 8*f(t - H) + 8*f(t + H) - f(t + 2*H)) / (12*H)


def d2(f, t):
    return (-f(t - 2*H) + 16*f(t - H) - 30*f(t) + 16*f(t + H) - f(t + 2*H)) / (12*H*H)


# ------------------------------------------------------------------------------ rotations


def test_rotation_xyz_is_product_of_elementary_rotations():
    rng = np.random.default_rng(0)
    angs = rng.uniform(-np.pi, np.pi, (7, 3))
    R = rotation_xyz(angs)
    assert R.shape == (7, 3, 3)
    for a, r in zip(angs, R):
        close(r, rx(a[0]) @ ry(a[1]) @ rz(a[2]), 1e-14)
        close(r @ r.T, np.eye(3), 1e-14)
        assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-14)
    # broadcasting over leading axes and a single angle triple
    assert rotation_xyz(angs.reshape(7, 1, 3)).shape == (7, 1, 3, 3)
    close(rotation_xyz([0.3, 0, 0]), rx(0.3), 1e-15)


def test_rotation_derivatives_match_finite_differences():
    rng = np.random.default_rng(1)
    tau = np.linspace(0.0, 2.0, 9)
    a, ad, add, ang, _ = trajectory(rng, (2, 3), tau)
    R, Rd, Rdd = rotation_xyz_derivatives(a, ad, add)
    close(R, rotation_xyz(a), 1e-15)
    fR = lambda t: rotation_xyz(ang(t))  # noqa: E731
    close(Rd, d1(fR, tau), FD_TOL)
    close(Rdd, d2(fR, tau), FD_TOL)


def test_angular_velocity_matches_finite_differences_of_R():
    rng = np.random.default_rng(2)
    tau = np.linspace(0.0, 3.0, 11)
    a, ad, _, ang, _ = trajectory(rng, (3,), tau)
    w_ics, w_scs = angular_velocity_xyz(a, ad)
    R = rotation_xyz(a)
    Rdot = d1(lambda t: rotation_xyz(ang(t)), tau)
    close(w_ics, unskew(Rdot @ np.swapaxes(R, -1, -2)), FD_TOL)  # omega~_ics = Rdot R^T
    close(w_scs, unskew(np.swapaxes(R, -1, -2) @ Rdot), FD_TOL)  # omega~_scs = R^T Rdot
    close(w_scs, np.einsum("tji,tj->ti", R, w_ics), 1e-14)
    # the paper's Eqs. 8-10 written out
    t2, t3 = a[:, 1], a[:, 2]
    e8 = ad[:, 0] * np.cos(t2) * np.cos(t3) + ad[:, 1] * np.sin(t3)
    e9 = -ad[:, 0] * np.cos(t2) * np.sin(t3) + ad[:, 1] * np.cos(t3)
    e10 = ad[:, 0] * np.sin(t2) + ad[:, 2]
    close(w_scs, np.stack([e8, e9, e10], -1), 1e-15)


def test_angular_acceleration_matches_finite_differences_of_omega():
    rng = np.random.default_rng(3)
    tau = np.linspace(0.0, 3.0, 11)
    a, ad, add, ang, dang = trajectory(rng, (3,), tau)
    al_ics, al_scs = angular_acceleration_xyz(a, ad, add)
    close(al_ics, d1(lambda t: angular_velocity_xyz(ang(t), dang(t))[0], tau), FD_TOL)
    close(al_scs, d1(lambda t: angular_velocity_xyz(ang(t), dang(t))[1], tau), FD_TOL)
    R = rotation_xyz(a)
    close(al_scs, np.einsum("tji,tj->ti", R, al_ics), 1e-14)


# ------------------------------------------------------------------------------ quaternions


def test_quaternion_from_xyz_matches_rotation_and_finite_differences():
    rng = np.random.default_rng(4)
    tau = np.linspace(0.0, 2.0, 9)
    a, ad, add, ang, _ = trajectory(rng, (4, 3), tau)
    q, qd, qdd = quaternion_from_xyz(a, ad, add)
    assert q.shape == (9, 4, 4)
    close(np.linalg.norm(q, axis=-1), np.ones((9, 4)), 1e-15)
    close(rot_q(q), rotation_xyz(a), 1e-14)
    fq = lambda t: quaternion_from_xyz(ang(t), ang(t) * 0, ang(t) * 0)[0]  # noqa: E731
    close(qd, d1(fq, tau), FD_TOL)
    close(qdd, d2(fq, tau), FD_TOL)
    # omega and alpha from the quaternion (Eqs. 22-23) equal the Cardan rate relations
    w_ics, _ = angular_velocity_xyz(a, ad)
    al_ics, _ = angular_acceleration_xyz(a, ad, add)
    close(2 * qmul(qd, qconj(q))[..., 1:], w_ics)
    close(2 * (qmul(qdd, qconj(q)) + qmul(qd, qconj(qd)))[..., 1:], al_ics)
    close(np.sum(q * qd, axis=-1), np.zeros((9, 4)), 1e-15)  # unit-norm constraint


def test_angles_from_quaternion_round_trip():
    rng = np.random.default_rng(5)
    a = np.stack(
        [rng.uniform(-3.0, 3.0, 200), rng.uniform(-1.5, 1.5, 200), rng.uniform(-3.0, 3.0, 200)],
        -1,
    )
    ad = rng.normal(size=(200, 3))
    add = rng.normal(size=(200, 3))
    q, qd, qdd = quaternion_from_xyz(a, ad, add)
    b, bd, bdd = angles_from_quaternion(q, qd, qdd)
    close(b, a, 1e-12)
    # rate inversion conditioning scales like 1/cos t2 (<= ~14 here)
    close(bd, ad, 1e-11)
    close(bdd, add, 1e-10)
    # q and -q are the same attitude
    b2, bd2, bdd2 = angles_from_quaternion(-q, -qd, -qdd)
    close(b2, a, 1e-12)
    close(bd2, ad, 1e-11)
    close(bdd2, add, 1e-10)


def test_angles_from_quaternion_errors():
    q, qd, qdd = quaternion_from_xyz([0.2, np.pi / 2, 0.1], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="gimbal lock"):
        angles_from_quaternion(q, qd, qdd)
    with pytest.raises(ValueError, match="unit"):
        angles_from_quaternion(2 * q, qd, qdd)
    with pytest.raises(ValueError, match=r"\(\.\.\., 4\)"):
        angles_from_quaternion(q[:3], qd[:3], qdd[:3])
    with pytest.raises(ValueError, match="same shape"):
        angles_from_quaternion(q, qd[None], qdd)


# ------------------------------------------------------------------------------ dynamics


def random_inertia(rng: np.random.Generator, n: int, products: bool = True) -> np.ndarray:
    out = np.zeros((n, 3, 3))
    for i in range(n):
        Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        lam = rng.uniform(0.02, 0.2, 3)
        out[i] = Q @ np.diag(lam) @ Q.T if products else np.diag(lam)
    return out


def random_model(rng, parent, T, products=True):
    n = len(parent)
    tau = np.linspace(0.0, 1.0, T)
    a, ad, add, _, _ = trajectory(rng, (n, 3), tau, amp=0.8)
    mass = rng.uniform(1.0, 10.0, n)
    com = rng.normal(scale=0.2, size=(n, 3))
    inertia = random_inertia(rng, n, products)
    p = rng.normal(size=(T, n, 3))
    pdd = rng.normal(scale=3.0, size=(T, n, 3))
    return dict(mass=mass, com=com, inertia=inertia, parent=parent, p=p, pddot=pdd,
                angles=a, angles_dot=ad, angles_ddot=add)


def random_load(rng, seg, T):
    return (seg, rng.normal(size=(T, 3)), rng.normal(scale=300.0, size=(T, 3)),
            rng.normal(scale=5.0, size=(T, 3)))


def one_step_reference(mass, com, inertia, parent, p, pddot, angles, angles_dot,
                       angles_ddot, loads, gravity):
    """METHOD Section 4 in the ICS with quaternion kinematics (Eqs. 18-23, 25)."""
    q, qd, qdd = quaternion_from_xyz(angles, angles_dot, angles_ddot)
    R = rot_q(q)
    T, n, _ = p.shape
    chat = np.concatenate([np.zeros((n, 1)), com], -1)[None].repeat(T, 0)
    c = qmul(qmul(q, chat), qconj(q))[..., 1:]
    a = pddot + (qmul(qmul(qdd, chat), qconj(q)) + 2 * qmul(qmul(qd, chat), qconj(qd))
                 + qmul(qmul(q, chat), qconj(qdd)))[..., 1:]
    w = 2 * qmul(qd, qconj(q))[..., 1:]
    al = 2 * qmul(qdd, qconj(q))[..., 1:]
    I = R @ inertia[None] @ np.swapaxes(R, -1, -2)
    F = np.full((T, n, 3), np.nan)
    M = np.full((T, n, 3), np.nan)
    done = [False] * n
    while not all(done):
        for i in range(n):
            kids = [j for j in range(n) if parent[j] == i]
            if done[i] or not all(done[j] for j in kids):
                continue
            f = mass[i] * (a[:, i] - gravity)
            m = (np.einsum("tij,tj->ti", I[:, i], al[:, i])
                 + np.cross(w[:, i], np.einsum("tij,tj->ti", I[:, i], w[:, i]))
                 + np.cross(c[:, i], mass[i] * (a[:, i] - gravity)))
            for j in kids:  # wrench ON child j BY i at P_j is [F_j; M_j]
                f = f + F[:, j]
                m = m + M[:, j] + np.cross(p[:, j] - p[:, i], F[:, j])
            for seg, cop, grf, grm in loads.values():
                if seg == i:  # wrench ON the environment BY i is [-grf; -grm] at cop
                    f = f - grf
                    m = m - grm + np.cross(cop - p[:, i], -grf)
            F[:, i], M[:, i] = f, m
            done[i] = True
    return F, M


def test_single_segment_statics_against_hand_equations():
    rng = np.random.default_rng(6)
    T = 5
    mass = np.array([1.3])
    com = np.array([[0.1, -0.05, 0.02]])
    inertia = random_inertia(rng, 1)
    angles = rng.uniform(-1, 1, (T, 1, 3))
    zero = np.zeros((T, 1, 3))
    p = rng.normal(size=(T, 1, 3))
    cop, grf, grm = rng.normal(size=(T, 3)), rng.normal(scale=20, size=(T, 3)), \
        rng.normal(size=(T, 3))
    loads = {"plate": (0, cop, grf, grm)}
    for formula in ("full", "principal"):
        F, M = inverse_dynamics_conventional(mass, com, inertia, [-1], p, zero, angles, zero,
                                             zero, loads, G, inertia_formula=formula)
        c_ics = np.einsum("tij,j->ti", rotation_xyz(angles[:, 0]), com[0])
        F_hand = -mass[0] * G - grf
        M_hand = np.cross(c_ics, -mass[0] * G) - grm - np.cross(cop - p[:, 0], grf)
        assert F.shape == M.shape == (T, 1, 3)
        close(F[:, 0], F_hand)
        close(M[:, 0], M_hand)


def test_serial_chain_foot_shank_thigh_matches_one_step_recursion():
    rng = np.random.default_rng(7)
    parent = [1, 2, -1]
    T = 20
    model = random_model(rng, parent, T)
    loads = {"plate": random_load(rng, 0, T)}
    F, M = inverse_dynamics_conventional(**model, loads=loads, gravity=G)
    F_ref, M_ref = one_step_reference(**model, loads=loads, gravity=G)
    close(F, F_ref)
    close(M, M_ref)


def test_tree_with_several_loads_any_order_matches_one_step_recursion():
    # 0 pelvis (root) <- 3 right thigh <- 1 right shank; 0 <- 4 left thigh <- 2 left shank;
    # 5 trunk also on the pelvis. Two plates on segment 1, a hand load on 5, none on 2.
    rng = np.random.default_rng(8)
    parent = [-1, 3, 4, 0, 0, 0]
    T = 15
    model = random_model(rng, parent, T)
    loads = {"fp1": random_load(rng, 1, T), "fp2": random_load(rng, 1, T),
             "hand": random_load(rng, 5, T)}
    F, M = inverse_dynamics_conventional(**model, loads=loads, gravity=np.array([0, 0, -9.81]))
    F_ref, M_ref = one_step_reference(**model, loads=loads, gravity=np.array([0, 0, -9.81]))
    close(F, F_ref)
    close(M, M_ref)
    # forest: two independent roots
    parent2 = [-1, 0, -1, 2]
    model2 = random_model(rng, parent2, T)
    loads2 = {"a": random_load(rng, 1, T), "b": random_load(rng, 3, T)}
    F, M = inverse_dynamics_conventional(**model2, loads=loads2, gravity=G)
    F_ref, M_ref = one_step_reference(**model2, loads=loads2, gravity=G)
    close(F, F_ref)
    close(M, M_ref)


def test_no_loads_and_global_balance():
    # The root wrench balances the whole body: sum of m(a - g) and of the moments about P_root.
    rng = np.random.default_rng(9)
    parent = [1, 2, -1]
    T = 6
    model = random_model(rng, parent, T)
    F, M = inverse_dynamics_conventional(**model, loads=None, gravity=G)
    R, _, Rdd = rotation_xyz_derivatives(model["angles"], model["angles_dot"],
                                         model["angles_ddot"])
    a = model["pddot"] + np.einsum("tnij,nj->tni", Rdd, model["com"])
    close(F[:, 2], np.einsum("n,tni->ti", model["mass"], a - G))
    F0, M0 = inverse_dynamics_conventional(**model, loads={}, gravity=G)
    close(F0, F, 0.0)
    close(M0, M, 0.0)


def test_principal_equals_full_for_diagonal_inertia():
    rng = np.random.default_rng(10)
    model = random_model(rng, [1, 2, -1], 12, products=False)
    loads = {"plate": random_load(rng, 0, 12)}
    Ff, Mf = inverse_dynamics_conventional(**model, loads=loads, gravity=G,
                                           inertia_formula="full")
    Fp, Mp = inverse_dynamics_conventional(**model, loads=loads, gravity=G,
                                           inertia_formula="principal")
    close(Fp, Ff, 0.0)
    close(Mp, Mf)


def test_principal_differs_by_the_products_of_inertia_terms():
    rng = np.random.default_rng(11)
    parent = [1, 2, -1]
    T = 12
    model = random_model(rng, parent, T, products=True)
    loads = {"plate": random_load(rng, 0, T)}
    Ff, Mf = inverse_dynamics_conventional(**model, loads=loads, gravity=G,
                                           inertia_formula="full")
    Fp, Mp = inverse_dynamics_conventional(**model, loads=loads, gravity=G,
                                           inertia_formula="principal")
    close(Fp, Ff, 0.0)  # forces do not depend on the inertia tensor
    # Missing terms of segment k, computed in the ICS from quaternion kinematics:
    # R_k (J_k alpha^s + omega^s x J_k omega^s) = J_k^ics alpha + omega x J_k^ics omega with
    # J_k the off-diagonal part of I_k^s. A couple: it reaches every ancestor unchanged.
    q, qd, qdd = quaternion_from_xyz(model["angles"], model["angles_dot"], model["angles_ddot"])
    R = rot_q(q)
    w = 2 * qmul(qd, qconj(q))[..., 1:]
    al = 2 * qmul(qdd, qconj(q))[..., 1:]
    J = model["inertia"] - np.eye(3) * np.diagonal(model["inertia"], axis1=1, axis2=2)[:, None]
    J_ics = R @ J[None] @ np.swapaxes(R, -1, -2)
    delta = (np.einsum("tnij,tnj->tni", J_ics, al)
             + np.cross(w, np.einsum("tnij,tnj->tni", J_ics, w)))
    expected = np.cumsum(delta, axis=1)  # subtree of i in the chain [1, 2, -1] is {0..i}
    close(Mf - Mp, expected)
    assert np.max(np.abs(expected)) > 1e-3  # the case does exercise the difference


def test_input_validation():
    rng = np.random.default_rng(12)
    T = 4
    model = random_model(rng, [1, 2, -1], T)
    loads = {"plate": random_load(rng, 0, T)}

    def run(**kw):
        args = dict(model, loads=loads, gravity=G)
        args.update(kw)
        return inverse_dynamics_conventional(**args)

    with pytest.raises(ValueError, match="inertia_formula"):
        run(inertia_formula="diag")
    with pytest.raises(ValueError, match="mass"):
        run(mass=np.ones((3, 1)))
    with pytest.raises(ValueError, match="com"):
        run(com=np.zeros((2, 3)))
    with pytest.raises(ValueError, match="inertia"):
        run(inertia=np.zeros((3, 3)))
    bad = model["inertia"].copy()
    bad[0, 0, 1] += 1.0
    with pytest.raises(ValueError, match="symmetric"):
        run(inertia=bad)
    with pytest.raises(ValueError, match="parent"):
        run(parent=[1, 2])
    with pytest.raises(ValueError, match="parent"):
        run(parent=[1, 5, -1])
    with pytest.raises(ValueError, match="own parent"):
        run(parent=[0, 2, -1])
    with pytest.raises(ValueError, match="cycle"):
        run(parent=[1, 0, -1])
    with pytest.raises(ValueError, match="p must"):
        run(p=np.zeros((T, 2, 3)))
    with pytest.raises(ValueError, match="same shape"):
        run(angles_ddot=np.zeros((T + 1, 3, 3)))
    with pytest.raises(ValueError, match="gravity"):
        run(gravity=np.zeros(2))
    with pytest.raises(ValueError, match="segment"):
        run(loads={"x": random_load(rng, 3, T)})
    with pytest.raises(ValueError, match="cop"):
        run(loads={"x": (0, np.zeros((T + 1, 3)), np.zeros((T, 3)), np.zeros((T, 3)))})
    with pytest.raises(ValueError, match="tuple"):
        run(loads={"x": (0, np.zeros((T, 3)))})
