"""Jacobians: finite differences, linearity, structure, names, bad input."""

import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import batch_inputs, random_chain, random_tree, smooth_motion
from tests.helpers.fd import column_rel_err, fd_jacobian
from gidsym import InputError
from gidsym.derivatives import jacobians as dv

ALL = ["bsp", "kinematics", "loads", "gravity"]


def _subtree(chain, i):
    out, stack = set(), [i]
    while stack:
        j = stack.pop()
        out.add(j)
        stack += [k for k, p in enumerate(chain.parent_index) if p == j]
    return out


# -- names and layout -------------------------------------------------------------------------
def test_column_and_row_names_lower_limb():
    ch = gidsym.lower_limb()
    cols = dv.columns(ch, "bsp")
    foot = ["foot.mass", "foot.com.x", "foot.com.y", "foot.com.z", "foot.inertia.xx", "foot.inertia.yy",
            "foot.inertia.zz", "foot.inertia.xy", "foot.inertia.xz", "foot.inertia.yz"]
    assert [c.name for c in cols[:10]] == foot
    assert [c.name for c in cols[10:12]] == ["shank.mass", "shank.com.x"] and len(cols) == 30
    kin = [c.name for c in dv.columns(ch, "kinematics")]
    assert kin[:7] == ["foot.p.x", "foot.p.y", "foot.p.z", "foot.pddot.x", "foot.pddot.y", "foot.pddot.z", "foot.q.s"]
    assert kin[18] == "shank.p.x" and len(kin) == 54  # 3 + 3 + 4 + 4 + 4 per segment
    assert [c.name for c in dv.columns(ch, "loads")] == [
        f"ground.{s}.{a}" for s in ("cop", "grf", "grm") for a in "xyz"]
    assert [c.name for c in dv.columns(ch, "gravity")] == ["gravity.x", "gravity.y", "gravity.z"]
    # one block per wrt entry, in the order given
    assert [c.name for c in dv.columns(ch, ["com", "mass"])][-4:] == ["thigh.com.z", "foot.mass", "shank.mass", "thigh.mass"]
    assert [c.name for c in dv.columns(ch, ["cop"])] == ["ground.cop.x", "ground.cop.y", "ground.cop.z"]
    assert dv.row_names(ch)[:7] == ["foot.F.x", "foot.F.y", "foot.F.z", "foot.M.x", "foot.M.y", "foot.M.z", "shank.F.x"]


def test_load_names_with_underscores():
    """Load names may contain '_' (plate_r): its slots are cop_plate_r, named plate_r.cop.x."""
    names = [c.name for c in dv.columns(gidsym.full_body(), ["plate_r", "grm_plate_l"])]
    assert names[:3] == ["plate_r.cop.x", "plate_r.cop.y", "plate_r.cop.z"]
    assert names[-3:] == ["plate_l.grm.x", "plate_l.grm.y", "plate_l.grm.z"] and len(names) == 12


def test_bad_wrt_names():
    ch = gidsym.lower_limb()
    with pytest.raises(InputError, match=r"wrt 'bsps': not an input of chain 'lower_limb'.*group \(kinematics, bsp"):
        dv.columns(ch, "bsps")
    with pytest.raises(InputError, match=r"column 'foot.mass' is named twice \(by 'bsp' and 'mass'\)"):
        gidsym.jacobian(ch, ["bsp", "mass"])
    with pytest.raises(InputError, match="wrt is empty"):
        dv.columns(ch, [])
    with pytest.raises(InputError, match=r"wrt 'omega'"):  # a motion-entry slot, not in this entry
        dv.columns(ch, "omega")


# -- against finite differences -----------------------------------------------------------------
@pytest.mark.parametrize("make", [lambda r: random_chain(1, r), lambda r: random_chain(4, r), random_tree,
                                  lambda r: gidsym.full_body()], ids=["chain1", "chain4", "tree7", "full_body"])
def test_jacobian_equals_central_differences(make, rng):
    """Every column (BSPs, kinematics, loads, gravity) equals central differences of the numpy
    evaluation to 1e-6 of the column's largest entry (tests/fd.py: steps and why)."""
    chain = make(rng)
    inp = batch_inputs(smooth_motion(chain, 3, rng))
    res = gidsym.jacobian(chain, ALL, **inp)
    cols = dv.columns(chain, ALL)
    assert res["columns"] == [c.name for c in cols] and res["J"].shape == (3, 6 * chain.n, len(cols))
    ref = fd_jacobian(chain, inp, cols)
    err = column_rel_err(res["J"], ref)
    worst = int(np.argmax(err))
    assert err[worst] < 1e-6, (cols[worst].name, err[worst])
    assert np.all(np.max(np.abs(ref), axis=(0, 1)) > 0)  # no column is trivially zero


def test_jacobian_motion_entry(rng):
    """Entry "motion": omega, alpha, acom are inputs (any values: no consistency needed here)."""
    chain = random_chain(3, rng)
    inp = {k: v for k, v in batch_inputs(smooth_motion(chain, 3, rng)).items() if k not in ("pddot", "qdot", "qddot")}
    inp.update(omega=rng.normal(size=(3, 3, 3)) * 3, alpha=rng.normal(size=(3, 3, 3)) * 30,
               acom=rng.normal(size=(3, 3, 3)) * 5)
    res = gidsym.jacobian(chain, ALL, entry="motion", **inp)
    cols = dv.columns(chain, ALL, entry="motion")
    kin = [c.name for c in dv.columns(chain, "kinematics", entry="motion")]
    assert kin[3:9] == ["s0.q.s", "s0.q.x", "s0.q.y", "s0.q.z", "s0.omega.x", "s0.omega.y"] and len(kin) == 48
    assert np.max(column_rel_err(res["J"], fd_jacobian(chain, inp, cols, entry="motion"))) < 1e-6


# -- structure and layout -----------------------------------------------------------------------
def test_pattern_follows_the_subtrees(rng):
    """Segment i's rows depend only on the inputs of its subtree (a test of the stated
    structure, from the topology alone), and the finite differences find no dependence outside
    the pattern."""
    for chain in (gidsym.lower_limb(), random_tree(rng)):
        inp = batch_inputs(smooth_motion(chain, 2, rng))
        res = gidsym.jacobian(chain, ["bsp", "kinematics"], **inp)
        cols = dv.columns(chain, ["bsp", "kinematics"])
        P = res["pattern"]
        for i in range(chain.n):
            sub = _subtree(chain, i)
            outside = [k for k, c in enumerate(cols) if c.col not in sub]
            assert not P[6 * i:6 * i + 6, outside].any()
        ref = fd_jacobian(chain, inp, cols)
        assert not np.any(np.abs(ref[:, ~P]) > 1e-9 * np.max(np.abs(ref)))
        assert np.all(res["J"][:, ~P] == 0)
    # serial chain, bsp columns segment by segment: block lower triangular (10 columns a block)
    P = gidsym.jacobian(gidsym.lower_limb(), "bsp", **batch_inputs(smooth_motion(gidsym.lower_limb(), 1, rng)))["pattern"]
    blocks = np.array([[P[6 * i:6 * i + 6, 10 * j:10 * j + 10].any() for j in range(3)] for i in range(3)])
    assert np.array_equal(blocks, np.tril(np.ones((3, 3), bool)))


def test_sparse_layout_equals_dense(rng):
    chain = random_tree(rng)
    inp = batch_inputs(smooth_motion(chain, 4, rng))
    dense = gidsym.jacobian(chain, "kinematics", **inp)
    sparse = gidsym.jacobian(chain, "kinematics", layout="sparse", **inp)
    assert sparse["values"].shape == (4, dense["pattern"].sum())
    J = np.zeros_like(dense["J"])
    J[:, sparse["row"], sparse["col"]] = sparse["values"]
    assert np.array_equal(J, dense["J"])
    order = np.lexsort((sparse["row"], sparse["col"]))  # column-major (CCS) order
    assert np.array_equal(order, np.arange(len(order)))


def test_nan_frame_stays_in_its_frame(rng):
    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 4, rng))
    ref = gidsym.jacobian(chain, ALL, **inp)["J"]
    q = inp["q"].copy()
    q[2, 1, 0] = np.nan
    J = gidsym.jacobian(chain, ALL, **dict(inp, q=q))["J"]
    assert np.isnan(J[2]).any() and not np.isnan(np.delete(J, 2, 0)).any()
    assert np.array_equal(np.delete(J, 2, 0), np.delete(ref, 2, 0))


def test_jacobian_function_is_named(rng):
    f = dv.jacobian_function(gidsym.lower_limb(), ["bsp", "gravity"])
    assert f.name() == "lower_limb_jac_bsp_gravity" and f.name_out() == ["J"]
    assert f.size_out("J") == (18, 33) and f.name_in()[:2] == ["p", "pddot"]
    with pytest.raises(ValueError, match="backend 'numpy'"):
        gidsym.jacobian(gidsym.lower_limb(), "bsp", backend="numpy")


def test_wrt_type_errors_and_full_names(rng):
    ch = gidsym.lower_limb()
    for bad in (None, 5, {"bsp"}):
        with pytest.raises(InputError, match=r"wrt .*: expected a name \(e.g. 'bsp', 'mass', 'foot.mass'\) or a list"):
            dv.columns(ch, bad)
    # the names of gidsym.propagate: a full name, an owner's slot, a slot component for all owners
    assert [c.name for c in dv.columns(ch, "foot.mass")] == ["foot.mass"]
    assert [c.name for c in dv.columns(ch, ["shank.com", "grf.z"])] == ["shank.com.x", "shank.com.y", "shank.com.z",
                                                                         "ground.grf.z"]
    assert [c.name for c in dv.columns(ch, "com.y")] == [f"{s}.com.y" for s in ch.names]
    with pytest.raises(InputError, match=r"column 'shank.com.y' is named twice"):
        dv.columns(ch, ["shank.com", "com.y"])
    inp = batch_inputs(smooth_motion(ch, 3, rng))
    one = gidsym.jacobian(ch, ["foot.mass", "ground.grf.z"], **inp)
    full = gidsym.jacobian(ch, ["bsp", "loads"], **inp)
    idx = [full["columns"].index("foot.mass"), full["columns"].index("ground.grf.z")]
    assert one["columns"] == ["foot.mass", "ground.grf.z"] and np.array_equal(one["J"], full["J"][:, :, idx])
    with pytest.raises(InputError, match=r"wrt 'foot.masss'.*or an input entry's name"):
        dv.columns(ch, "foot.masss")


def test_lean_and_paper_forms_agree_along_a_consistent_direction_only():
    """The docstring said projecting the q columns on the unit sphere's tangent space gives a
    physical perturbation; the lean and paper forms then differed by 52 % (seen). Along a
    direction that keeps the whole state on the manifold (q.dq = 0, dq.qdot + q.dqdot = 0,
    dq.qddot + q.dqddot + 2 qdot.dqdot = 0) at a state on it, the forms' J v agree to rounding;
    along dq tangent only they differ (the forms are equal on the manifold only)."""
    from gidsym.codegen.folder import example_inputs

    chain = gidsym.lower_limb()
    a = example_inputs(chain, T=4)
    q, qd, qdd = a["q"], a["qdot"], a["qddot"]
    q /= np.linalg.norm(q, axis=-1, keepdims=True)  # the state on the manifold (rounded example)
    qd -= (q * qd).sum(-1, keepdims=True) * q
    qdd -= ((q * qdd).sum(-1, keepdims=True) + (qd * qd).sum(-1, keepdims=True)) * q
    lean, paper = (gidsym.jacobian(chain, "kinematics", form=f, **a) for f in ("lean", "paper"))
    cols = lean["columns"]
    rng = np.random.default_rng(5)

    def dot(x, y):
        return (x * y).sum(-1, keepdims=True)

    def direction(consistent):
        v = np.zeros((4, len(cols)))
        for i, seg in enumerate(chain.names):
            Q, Qd, Qdd = q[:, i], qd[:, i], qdd[:, i]
            dq, dqd, dqdd = rng.normal(size=(3, 4, 4))
            dq -= dot(dq, Q) * Q  # tangent to the unit sphere
            if consistent:
                dqd -= (dot(Q, dqd) + dot(dq, Qd)) * Q
                dqdd -= (dot(Q, dqdd) + dot(dq, Qdd) + 2 * dot(Qd, dqd)) * Q
                assert np.abs(dot(dq, Qd) + dot(Q, dqd)).max() < 1e-12
                assert np.abs(dot(dq, Qdd) + dot(Q, dqdd) + 2 * dot(Qd, dqd)).max() < 1e-10
            else:
                dqd[:] = dqdd[:] = 0.0
            for slot, d in (("q", dq), ("qdot", dqd), ("qddot", dqdd)):
                v[:, [cols.index(f"{seg}.{slot}.{c}") for c in "sxyz"]] = d
        return v

    for consistent in (True, False):
        v = direction(consistent)
        x, y = (np.einsum("tij,tj->ti", r["J"], v) for r in (lean, paper))
        rel = np.abs(x - y).max() / np.abs(x).max()
        if consistent:
            assert rel < 1e-9, rel
        else:
            assert rel > 1e-2, rel  # seen 0.4-0.5
