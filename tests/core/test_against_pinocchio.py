"""Checks of the Pinocchio reference (tests/pinocchio_ref.py) against independent facts.

No gidsym import. The hand computations below use only numpy and the
Newton-Euler equations of METHOD.md section 4 written directly.
"""

import numpy as np
import pytest

from gidsym.reference import pinocchio as pr

RTOL = 1e-10


def assert_close(actual, expected, rtol=RTOL):
    expected = np.asarray(expected, float)
    scale = max(np.max(np.abs(expected)), 1e-300)
    err = np.max(np.abs(np.asarray(actual, float) - expected))
    assert err <= rtol * scale, f"max abs err {err:.3e} > {rtol:.0e} * {scale:.3e}"


# ----------------------------------------------------------------- helpers


def qmul(a, b):
    """Scalar-first quaternion product, written independently of pinocchio_ref."""
    s1, v1 = a[..., 0], a[..., 1:]
    s2, v2 = b[..., 0], b[..., 1:]
    s = s1 * s2 - np.einsum("...i,...i->...", v1, v2)
    v = s1[..., None] * v2 + s2[..., None] * v1 + np.cross(v1, v2)
    return np.concatenate([s[..., None], v], axis=-1)


def qconj(a):
    return a * np.array([1.0, -1.0, -1.0, -1.0])


def rotate(q, v):
    """vec(q ⊗ [0; v] ⊗ q*) for (..., 4) q and (..., 3) v."""
    v4 = np.concatenate([np.zeros(v.shape[:-1] + (1,)), v], axis=-1)
    return qmul(qmul(q, v4), qconj(q))[..., 1:]


def random_bsp(rng, n):
    mass = rng.uniform(1.0, 12.0, n)
    com = rng.normal(0.0, 0.15, (n, 3))
    inertia = np.zeros((n, 3, 3))
    for i in range(n):
        A = rng.normal(0.0, 1.0, (3, 3))
        Q, _ = np.linalg.qr(A)
        d = rng.uniform(0.01, 0.2, 3)
        # principal moments obeying the triangle inequality
        d = np.array([d[1] + d[2], d[0] + d[2], d[0] + d[1]]) * 0.5
        inertia[i] = Q @ np.diag(d) @ Q.T
    return mass, com, inertia


def newton_euler_terms(case, mass, com, inertia, i):
    """Per frame: lever c (T,3), m(a_com - g) (T,3), I alpha + w x I w (T,3), all ICS, by Eqs. 18-25."""
    q, qd, qdd = case["q"][:, i], case["qdot"][:, i], case["qddot"][:, i]
    g = case["gravity"]
    cs = np.concatenate([[0.0], com[i]])
    c = qmul(qmul(q, cs), qconj(q))[:, 1:]  # Eq. 18
    a = case["pddot"][:, i] + (
        qmul(qmul(qdd, cs), qconj(q)) + 2 * qmul(qmul(qd, cs), qconj(qd)) + qmul(qmul(q, cs), qconj(qdd))
    )[:, 1:]  # Eq. 21
    w = 2 * qmul(qd, qconj(q))[:, 1:]  # Eq. 22
    al = 2 * (qmul(qdd, qconj(q)) + qmul(qd, qconj(qd)))[:, 1:]  # Eq. 23
    T = q.shape[0]
    Iw = np.zeros((T, 3))
    Ia = np.zeros((T, 3))
    for t in range(T):
        R = np.column_stack([rotate(q[t], e) for e in np.eye(3)])
        I = R @ inertia[i] @ R.T  # Eq. 25
        Iw[t], Ia[t] = I @ w[t], I @ al[t]
    return c, mass[i] * (a - g), Ia + np.cross(w, Iw)


def load_at(load, point):
    """Force and moment about `point` of a load (seg, cop, grf, grm)."""
    _, cop, grf, grm = load
    return grf, grm + np.cross(cop - point, grf)


# ------------------------------------------------------------------- tests


def test_topological_order_any_numbering():
    parent = [3, 0, -1, 2, 3]
    order = pr.topological_order(parent)
    pos = {s: k for k, s in enumerate(order)}
    assert sorted(order) == list(range(5))
    for i, pa in enumerate(parent):
        if pa >= 0:
            assert pos[pa] < pos[i]
    with pytest.raises(ValueError):
        pr.topological_order([1, 0])  # no root / cycle
    with pytest.raises(ValueError):
        pr.topological_order([-1, -1])


def test_random_case_kinematics_consistent():
    rng = np.random.default_rng(1)
    parent = [2, 0, -1]
    mass, com, inertia = random_bsp(rng, 3)
    case = pr.random_case(mass, com, inertia, parent, {"fp": 0}, 5, rng)
    q, qd, qdd = case["q"], case["qdot"], case["qddot"]
    assert_close(np.linalg.norm(q, axis=-1), np.ones(q.shape[:-1]))
    # derivatives of a unit quaternion: q . qdot = 0, q . qddot = -|qdot|^2
    assert_close(np.sum(q * qd, axis=-1) + 1.0, np.ones(q.shape[:-1]))
    assert_close(np.sum(q * qdd, axis=-1), -np.sum(qd * qd, axis=-1), rtol=1e-9)
    assert_close(2 * qmul(qd, qconj(q))[..., 1:], case["omega"])
    assert_close(2 * qmul(qdd, qconj(q))[..., 1:], case["alpha"])
    # relative placement of child 0 in parent 2 is the joint translation: |p0 - p2| ~ 0.4 m
    d = np.linalg.norm(case["p"][:, 0] - case["p"][:, 2], axis=-1)
    assert np.all(np.abs(d - 0.4) < 0.2)


@pytest.mark.parametrize("translate", [0.0, 0.02])
def test_round_trip_absolute_vs_relative(translate):
    """(a) random_case (relative state -> rnea) vs wrenches_from_absolute (absolute -> relative -> rnea)."""
    rng = np.random.default_rng(7)
    # a tree numbered out of order: root 3 (pelvis), two 3-segment legs, one load on each foot
    # plus a second load on foot 4
    parent = [5, 3, 1, -1, 6, 3, 5]
    n = len(parent)
    mass, com, inertia = random_bsp(rng, n)
    loads = {"fp1": 2, "fp2": 4, "hand": 4, "push": 3}
    case = pr.random_case(mass, com, inertia, parent, loads, 6, rng, translate=translate)
    F, M = pr.wrenches_from_absolute(
        mass, com, inertia, parent,
        case["p"], case["pdot"], case["pddot"], case["q"], case["qdot"], case["qddot"],
        case["loads"], case["gravity"],
    )
    assert_close(F, case["F"])
    assert_close(M, case["M"])
    # the relative state itself is recovered (quaternion up to sign)
    qpin, vpin, apin = pr.relative_state(
        case["model"], parent, case["p"], case["pdot"], case["pddot"], case["q"], case["qdot"], case["qddot"]
    )
    assert_close(vpin, case["vpin"])
    assert_close(apin, case["apin"])
    model = case["model"]
    for j in range(1, model.njoints):
        k = model.joints[j].idx_q
        assert_close(qpin[:, k : k + 3], case["qpin"][:, k : k + 3])
        dots = np.abs(np.sum(qpin[:, k + 3 : k + 7] * case["qpin"][:, k + 3 : k + 7], axis=1))
        assert_close(dots, np.ones_like(dots))


def test_single_segment_at_rest():
    """(b) static equilibrium: F = -m g - grf, M = c x (-m g) - (grm + (cop - p) x grf)."""
    rng = np.random.default_rng(3)
    T = 4
    mass, com, inertia = random_bsp(rng, 1)
    q = rng.normal(size=(T, 1, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    p = rng.normal(size=(T, 1, 3))
    z3, z4 = np.zeros((T, 1, 3)), np.zeros((T, 1, 4))
    g = np.array([0.0, -9.81, 0.0])
    cop = p[:, 0] + rng.normal(0, 0.1, (T, 3))
    grf = np.array([10.0, 300.0, -20.0]) + rng.normal(0, 30, (T, 3))
    grm = rng.normal(0, 2, (T, 3))
    loads = {"plate": (0, cop, grf, grm)}
    F, M = pr.wrenches_from_absolute(mass, com, inertia, [-1], p, z3, z3, q, z4, z4, loads, g)
    c = rotate(q[:, 0], np.broadcast_to(com[0], (T, 3)))
    F_exp = -mass[0] * g - grf
    M_exp = np.cross(c, -mass[0] * g) - (grm + np.cross(cop - p[:, 0], grf))
    assert_close(F[:, 0], F_exp)
    assert_close(M[:, 0], M_exp)
    # no load, no gravity, at rest: nothing
    F0, M0 = pr.wrenches_from_absolute(mass, com, inertia, [-1], p, z3, z3, q, z4, z4, {}, np.zeros(3))
    assert np.max(np.abs(F0)) < 1e-12 and np.max(np.abs(M0)) < 1e-12


def test_single_body_free_motion():
    """(c) F = m (a_com - g), M_P = I alpha + w x I w + c x m (a_com - g), Eqs. 18-25 by hand."""
    rng = np.random.default_rng(11)
    mass, com, inertia = random_bsp(rng, 1)
    case = pr.random_case(mass, com, inertia, [-1], {}, 8, rng, gravity=[0.0, 0.0, -9.81])
    c, ma, H = newton_euler_terms(case, mass, com, inertia, 0)
    assert_close(case["F"][:, 0], ma)
    assert_close(case["M"][:, 0], H + np.cross(c, ma))


def test_two_segment_chain_by_hand():
    """(d) child 0 on root 1, loads on both: the wrench recursion of METHOD.md Eq. 11-16 by hand."""
    rng = np.random.default_rng(5)
    parent = [1, -1]
    mass, com, inertia = random_bsp(rng, 2)
    case = pr.random_case(mass, com, inertia, parent, {"ground": 0, "hand": 1}, 8, rng, translate=0.03)
    p0, p1 = case["p"][:, 0], case["p"][:, 1]
    # child: its only distal "neighbour" is the ground load
    c0, ma0, H0 = newton_euler_terms(case, mass, com, inertia, 0)
    f0, m0 = load_at(case["loads"]["ground"], p0)
    F0 = ma0 - f0
    M0 = H0 + np.cross(c0, ma0) - m0
    assert_close(case["F"][:, 0], F0)
    assert_close(case["M"][:, 0], M0)
    # parent: receives -F0, -M0 at p0 from the child, and the hand load
    c1, ma1, H1 = newton_euler_terms(case, mass, com, inertia, 1)
    f1, m1 = load_at(case["loads"]["hand"], p1)
    F1 = ma1 + F0 - f1
    M1 = H1 + np.cross(c1, ma1) + M0 + np.cross(p0 - p1, F0) - m1
    assert_close(case["F"][:, 1], F1)
    assert_close(case["M"][:, 1], M1)
