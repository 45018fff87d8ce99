"""The physics: numpy reference, CasADi and the paper's literal form against Pinocchio's RNEA,
the conventional three-step method and analytic identities.

Tolerances: 1e-10 relative to the largest reference value (the arithmetic reaches ~1e-15);
the conventional method 1e-9 (its angle/rate inversions lose a few digits near large angles).
"""

import numpy as np
import pytest

import gidsym
from gidsym.reference import pinocchio as pr
from gidsym.reference.cases import batch_inputs, bsp, loads_dict, random_chain, random_tree, rel_err, smooth_motion
from gidsym.reference.conventional import inverse_dynamics_conventional

TOL = 1e-10


def _pinocchio(chain, case):
    m, c, I, par = bsp(chain)
    return pr.wrenches_from_absolute(m, c, I, par, case["p"], case["pdot"], case["pddot"], case["q"],
                                     case["qdot"], case["qddot"], loads_dict(chain, case), case["gravity"])


def _chains():
    rng = np.random.default_rng(7)
    return [random_chain(n, rng) for n in (1, 3, 7, 15)] + [random_tree(rng), gidsym.full_body()]


@pytest.mark.parametrize("chain", _chains(), ids=lambda c: c.name)
def test_against_pinocchio_and_conventional(chain):
    rng = np.random.default_rng(chain.n)
    case = smooth_motion(chain, 40, rng, gravity=(0.0, -9.81, 0.0))
    F_pin, M_pin = _pinocchio(chain, case)
    inputs = batch_inputs(case)
    for backend in ("numpy", "casadi"):
        for form in ("lean", "paper"):
            r = gidsym.evaluate(chain, backend, form=form, **inputs)
            assert rel_err(r["F"], F_pin) < TOL, (backend, form)
            assert rel_err(r["M"], M_pin) < TOL, (backend, form)
    m, c, I, par = bsp(chain)
    F_c, M_c = inverse_dynamics_conventional(m, c, I, par, case["p"], case["pddot"], case["angles"],
                                             case["angles_dot"], case["angles_ddot"], loads_dict(chain, case),
                                             case["gravity"], inertia_formula="full")
    assert rel_err(F_c, F_pin) < 1e-9 and rel_err(M_c, M_pin) < 1e-9


def test_pinocchio_random_states(rng):
    """Random (non-smooth) states drawn by Pinocchio itself, with its forward kinematics."""
    chain = random_tree(rng)
    m, c, I, par = bsp(chain)
    case = pr.random_case(m, c, I, par, dict(chain.loads), 30, rng)
    inputs = dict(p=case["p"], pddot=case["pddot"], q=case["q"], qdot=case["qdot"], qddot=case["qddot"],
                  gravity=case["gravity"])
    for ld, (_, cop, grf, grm) in case["loads"].items():
        inputs.update({f"cop_{ld}": cop, f"grf_{ld}": grf, f"grm_{ld}": grm})
    r = gidsym.evaluate(chain, "numpy", **inputs)
    assert rel_err(r["F"], case["F"]) < TOL and rel_err(r["M"], case["M"]) < TOL


def test_principal_axis_formula_differs_by_products_of_inertia(rng):
    """Eq. 3 (diagonal inertia) vs the full tensor: the difference is exactly what the products
    of inertia contribute; with them zeroed both agree with gidsym."""
    chain = random_chain(3, rng)
    case = smooth_motion(chain, 30, rng)
    m, c, I, par = bsp(chain)
    args = (m, c, I, par, case["p"], case["pddot"], case["angles"], case["angles_dot"], case["angles_ddot"],
            loads_dict(chain, case), case["gravity"])
    _, M_full = inverse_dynamics_conventional(*args, inertia_formula="full")
    _, M_princ = inverse_dynamics_conventional(*args, inertia_formula="principal")
    r = gidsym.evaluate(chain, "numpy", **batch_inputs(case))
    assert rel_err(M_full, r["M"]) < 1e-9
    assert rel_err(M_princ, r["M"]) > 1e-3  # products of inertia matter: a result, not a bug
    I_diag = np.stack([np.diag(np.diag(x)) for x in I])
    r_diag = gidsym.evaluate(chain, "numpy", inertia=I_diag, **batch_inputs(case))
    assert rel_err(M_princ, r_diag["M"]) < 1e-9


def test_static_chain_carries_weight_and_load(rng):
    """At rest: F_i = weight of segments 1..i − GRF; M_i from the lever arms, by hand."""
    chain = random_chain(3, rng)
    T = 4
    q = rng.normal(size=(1, 3, 4))
    q = np.tile(q / np.linalg.norm(q, axis=-1, keepdims=True), (T, 1, 1))
    p = np.tile(np.array([[0.0, 0.1, 0], [0, 0.5, 0], [0, 0.9, 0]]), (T, 1, 1))
    g = np.array([0.0, -9.81, 0.0])
    cop = np.tile([0.05, 0.0, 0.02], (T, 1))
    grf = np.tile([3.0, 300.0, -2.0], (T, 1))
    grm = np.tile([0, 1.5, 0.0], (T, 1))
    r = gidsym.evaluate(chain, "numpy", p=p, pddot=0 * p, q=q, qdot=0 * q, qddot=0 * q, cop=cop, grf=grf, grm=grm, gravity=g)
    b = chain.bsp_arrays()
    for i in range(3):
        F = -sum(b["mass"][k] for k in range(i + 1)) * g - grf[0]
        M = -grm[0] - np.cross(cop[0] - p[0, i], grf[0])
        for k in range(i + 1):
            c_ics = pr.quat_to_matrix(q[0, k]) @ b["com"][k]
            M = M + np.cross(p[0, k] + c_ics - p[0, i], -b["mass"][k] * g)
        assert np.allclose(r["F"][:, i], F, rtol=1e-13, atol=1e-12)
        assert np.allclose(r["M"][:, i], M, rtol=1e-13, atol=1e-12)


def test_global_balance(rng):
    """F_n = Σ m_i (a_i − g) − GRF, with a_i from finite differences of the CoM trajectory."""
    chain = random_chain(4, rng)
    case = smooth_motion(chain, 2001, rng, duration=1.0)
    r = gidsym.evaluate(chain, "numpy", **batch_inputs(case))
    b = chain.bsp_arrays()
    from gidsym.reference.conventional import rotation_xyz
    R = rotation_xyz(case["angles"])
    com_ics = case["p"] + np.einsum("tnij,nj->tni", R, b["com"])
    dt = 1.0 / 2000
    a = (com_ics[2:] - 2 * com_ics[1:-1] + com_ics[:-2]) / dt**2
    F_expected = np.einsum("n,tni->ti", b["mass"], a - case["gravity"]) - case["grf_ground"][1:-1]
    # second difference: truncation ~ dt² |x''''| / 12, about 1e-5 of the force scale here
    assert rel_err(r["F"][1:-1, -1], F_expected) < 1e-5


def test_invariance_under_rotation_of_the_laboratory(rng):
    """Rotating every ICS input by Q (and translating) rotates every output by Q."""
    chain = random_tree(rng)
    case = smooth_motion(chain, 20, rng)
    Qm, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    if np.linalg.det(Qm) < 0:
        Qm[:, 0] *= -1
    from gidsym.reference.conventional import angles_from_quaternion  # noqa: F401  (q from Q below)
    w = np.sqrt(1 + np.trace(Qm)) / 2
    qQ = np.array([w, (Qm[2, 1] - Qm[1, 2]) / (4 * w), (Qm[0, 2] - Qm[2, 0]) / (4 * w), (Qm[1, 0] - Qm[0, 1]) / (4 * w)])
    shift = np.array([1.0, -2.0, 0.5])
    rot = lambda v: v @ Qm.T  # noqa: E731
    qmul = pr.quat_mul
    inp = batch_inputs(case)
    moved = dict(inp)
    moved["p"] = rot(inp["p"]) + shift
    moved["pddot"] = rot(inp["pddot"])
    for k in ("q", "qdot", "qddot"):
        moved[k] = qmul(np.broadcast_to(qQ, inp[k].shape), inp[k])
    moved["gravity"] = rot(inp["gravity"])
    for ld in chain.loads:
        moved[f"cop_{ld}"] = rot(inp[f"cop_{ld}"]) + shift
        moved[f"grf_{ld}"] = rot(inp[f"grf_{ld}"])
        moved[f"grm_{ld}"] = rot(inp[f"grm_{ld}"])
    r0 = gidsym.evaluate(chain, "numpy", scs=True, **inp)
    r1 = gidsym.evaluate(chain, "numpy", scs=True, **moved)
    assert rel_err(r1["F"], rot(r0["F"])) < TOL and rel_err(r1["M"], rot(r0["M"])) < TOL
    assert rel_err(r1["M_scs"], r0["M_scs"]) < TOL  # in the SCS nothing changes


def test_massless_segment_only_transports(rng):
    """A segment of zero mass and inertia passes its distal wrench to its proximal point."""
    chain = random_chain(3, rng)
    case = smooth_motion(chain, 10, rng)
    b = chain.bsp_arrays()
    b["mass"][1] = 0.0
    b["inertia"][1] = 0.0
    r = gidsym.evaluate(chain, "numpy", mass=b["mass"], inertia=b["inertia"], **batch_inputs(case))
    F1, M1 = r["F"][:, 0], r["M"][:, 0]
    d = case["p"][:, 0] - case["p"][:, 1]
    assert rel_err(r["F"][:, 1], F1) < TOL
    assert rel_err(r["M"][:, 1], M1 + np.cross(d, F1)) < TOL


def test_lean_and_paper_forms_agree_and_lean_is_leaner(rng):
    """Same mathematics for unit quaternions with consistent derivatives: equal to rounding
    (1e-12 relative); the lean form needs at least 20 % fewer operations."""
    chain = random_tree(rng)
    inp = batch_inputs(smooth_motion(chain, 25, rng))
    lean = gidsym.evaluate(chain, "numpy", form="lean", **inp)
    paper = gidsym.evaluate(chain, "numpy", form="paper", **inp)
    assert rel_err(lean["F"], paper["F"]) < 1e-12 and rel_err(lean["M"], paper["M"]) < 1e-12
    ch = gidsym.lower_limb()
    assert gidsym.build(ch, form="lean").operation_count() < 0.8 * gidsym.build(ch, form="paper").operation_count()


def test_scs_outputs_are_rotated_ics_outputs(rng):
    chain = random_chain(3, rng)
    case = smooth_motion(chain, 10, rng)
    r = gidsym.evaluate(chain, "casadi", scs=True, **batch_inputs(case))
    R = pr.quat_to_matrix(case["q"])
    assert rel_err(np.einsum("tnji,tnj->tni", R, r["F"]), r["F_scs"]) < TOL
    assert rel_err(np.einsum("tnji,tnj->tni", R, r["M"]), r["M_scs"]) < TOL


def test_nan_frames_stay_in_their_frames(rng):
    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 12, rng))
    inp["q"] = inp["q"].copy()
    inp["q"][3, 1] = np.nan
    inp["cop_ground"] = inp["cop_ground"].copy()
    inp["cop_ground"][7] = np.nan
    for backend in ("numpy", "casadi"):
        r = gidsym.evaluate(chain, backend, **inp)
        bad = np.isnan(r["M"]).any(axis=(1, 2))
        assert bad.tolist() == [t in (3, 7) for t in range(12)]
        # segment 0 (the foot) does not depend on the shank's attitude
        assert not np.isnan(r["M"][3, 0]).any() and np.isnan(r["M"][3, 1]).all()


def test_motion_entry_matches_quaternion_entry(rng):
    """ω, α and the CoM acceleration given directly reproduce the quaternion entry point."""
    chain = random_tree(rng)
    case = smooth_motion(chain, 15, rng)
    inp = batch_inputs(case)
    r = gidsym.evaluate(chain, "numpy", **inp)
    q, qd, qdd = inp["q"], inp["qdot"], inp["qddot"]
    omega = 2 * pr.quat_mul(qd, pr.quat_conj(q))[..., 1:]
    alpha = 2 * pr.quat_mul(qdd, pr.quat_conj(q))[..., 1:]
    com = chain.bsp_arrays()["com"]
    c = np.einsum("tnij,nj->tni", pr.quat_to_matrix(q), com)
    acom = inp["pddot"] + np.cross(alpha, c) + np.cross(omega, np.cross(omega, c))
    motion = {k: v for k, v in inp.items() if k not in ("pddot", "qdot", "qddot")}
    for backend in ("numpy", "casadi"):
        r2 = gidsym.evaluate(chain, backend, entry="motion", omega=omega, alpha=alpha, acom=acom, **motion)
        assert rel_err(r2["F"], r["F"]) < TOL and rel_err(r2["M"], r["M"]) < TOL


def test_each_entry_has_one_complete_input_type():
    """The kinematic slots of each entry point and the BSP slots are exactly the fields of its
    input type: every field required, none left for another entry."""
    from dataclasses import MISSING, fields

    from gidsym.core.dynamics import SEGMENT_INPUTS
    from gidsym.core.signature import BSP_SLOTS, ENTRIES, KINEMATIC_SLOTS

    assert set(SEGMENT_INPUTS) == set(ENTRIES) == set(KINEMATIC_SLOTS)
    for entry, cls in SEGMENT_INPUTS.items():
        names = {f.name for f in fields(cls)}
        assert names == {s.name for s in KINEMATIC_SLOTS[entry]} | {s.name for s in BSP_SLOTS}, entry
        assert all(f.default is MISSING and f.default_factory is MISSING for f in fields(cls)), entry
    with pytest.raises(TypeError):
        SEGMENT_INPUTS["quaternion"](p=(0, 0, 0), q=(1, 0, 0, 0), mass=1.0, com=(0, 0, 0), inertia=(0,) * 6)


def test_chain_topology_is_what_the_recursion_walks():
    """Chain's topology attributes are those of its :class:`Topology`; every child precedes its
    parent in ``order``, which visits each segment once."""
    chain = gidsym.full_body()
    topo = chain.topology
    assert (chain.order, chain.children, chain.parent_index, chain.segment_loads, chain.loads) == (
        topo.order, topo.children, topo.parent, topo.segment_loads, topo.loads)
    assert sorted(topo.order) == list(range(chain.n)) and topo.order[-1] == topo.root
    for i, p in enumerate(topo.parent):
        assert p < 0 or topo.order.index(i) < topo.order.index(p)
        assert p < 0 or i in topo.children[p]
