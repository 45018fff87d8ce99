"""Jacobians and the regressor: finite differences, linearity, structure, names, bad input."""

import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import batch_inputs, random_chain, random_inertia, random_tree, rel_err, smooth_motion
from tests.helpers.fd import column_rel_err, fd_jacobian, wrench_rows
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


# -- the regressor ------------------------------------------------------------------------------
def _random_bsp(chain, rng, massless=None):
    mass = rng.uniform(0.5, 12.0, chain.n)
    com = rng.uniform(-0.2, 0.2, (chain.n, 3))
    inertia = np.stack([random_inertia(rng, 0.1) for _ in range(chain.n)])
    inertia = 0.5 * (inertia + np.swapaxes(inertia, 1, 2))
    if massless is not None:
        mass[massless] = 0.0
    return {"mass": mass, "com": com, "inertia": inertia}


@pytest.mark.parametrize("make", [lambda r: random_chain(5, r), random_tree, lambda r: gidsym.full_body()],
                         ids=["chain5", "tree7", "full_body"])
def test_regressor_reproduces_the_wrench(make, rng):
    """Y π + W_loads == evaluate() to 1e-12 relative, for the chain's BSPs and for other BSPs
    (one Y for all: Y does not depend on π), a massless segment included."""
    chain = make(rng)
    inp = batch_inputs(smooth_motion(chain, 6, rng))
    reg = gidsym.regressor(chain, **inp)
    n = chain.n
    assert reg["Y"].shape == (6, 6 * n, 10 * n) and reg["W_loads"].shape == (6, 6 * n)
    assert reg["columns"][:5] == [f"{chain.names[0]}.mass", f"{chain.names[0]}.mcom.x",
                                  f"{chain.names[0]}.mcom.y", f"{chain.names[0]}.mcom.z",
                                  f"{chain.names[0]}.inertia_P.xx"]
    W = wrench_rows(gidsym.evaluate(chain, **inp))
    assert rel_err(reg["Y"] @ reg["pi"] + reg["W_loads"], W) < 1e-12
    for massless in (None, 1):
        bsp = _random_bsp(chain, rng, massless)
        pi = dv.bsp_to_pi(**bsp).ravel()
        W = wrench_rows(gidsym.evaluate(chain, **inp, **bsp))
        assert rel_err(reg["Y"] @ pi + reg["W_loads"], W) < 1e-12
        # and Y π alone is the wrench of a chain without loads (loads zero: W_loads = 0)
    no_loads = {k: (np.zeros_like(v) if k.startswith(("grf", "grm")) else v) for k, v in inp.items()}
    reg0 = gidsym.regressor(chain, **no_loads)
    assert np.array_equal(reg0["W_loads"], np.zeros_like(reg0["W_loads"]))
    assert rel_err(reg0["Y"] @ reg["pi"], wrench_rows(gidsym.evaluate(chain, **no_loads))) < 1e-12


def test_regressor_does_not_depend_on_the_derivation_point(rng):
    """Y is ∂W/∂π; the model being affine in π, the derivative taken at another point π⁰
    (masses, first moments, inertias all non-zero: the quadratic terms then cancel only
    numerically) is the same matrix."""
    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 3, rng))
    from gidsym.backends.casadi_batch import slot_args
    from gidsym.backends.batch import prepare

    args = slot_args(prepare(chain, inp))
    at = dv.bsp_to_pi(**_random_bsp(chain, rng))
    fa, fb = dv.regressor_function(chain), dv.regressor_function(chain, at=at)
    assert fa.name_in() == ["p", "pddot", "q", "qdot", "qddot", "gravity", "cop_ground", "grf_ground", "grm_ground"]
    Ya = np.array(fa.map(3)(**{k: args[k] for k in fa.name_in()})["Y"])
    Yb = np.array(fb.map(3)(**{k: args[k] for k in fb.name_in()})["Y"])
    assert rel_err(Yb, Ya) < 1e-12
    with pytest.raises(ValueError, match="non-zero masses"):
        dv.regressor_function(chain, at=np.zeros((3, 10)))


def test_regressor_with_free_bsps(rng):
    """Identification: BSPs declared free need no value; their π is NaN."""
    base = random_chain(3, rng)
    segs = [base.segments[0].__class__(s.name, mass="free" if i == 1 else s.mass, com=s.com, inertia=s.inertia)
            for i, s in enumerate(base.segments)]
    chain = gidsym.Chain(segs, name="freechain")
    inp = batch_inputs(smooth_motion(chain, 2, rng))
    reg = gidsym.regressor(chain, **inp)
    assert np.isnan(reg["pi"][10:20]).all() and not np.isnan(reg["pi"][:10]).any()
    ref = gidsym.regressor(base, **inp)
    assert np.array_equal(reg["Y"], ref["Y"])


# -- π ↔ BSPs ---------------------------------------------------------------------------------------
def test_pi_of_a_point_cloud(rng):
    """I_P from the conversion equals the inertia of point masses summed about the origin
    directly, Σ m_k (|r_k|² E − r_k r_kᵀ) (the parallel-axis theorem, checked independently)."""
    for _ in range(5):
        m_k = rng.uniform(0.1, 2.0, 40)
        r_k = rng.normal(size=(40, 3)) * 0.1 + rng.uniform(-0.3, 0.3, 3)
        m = m_k.sum()
        c = (m_k[:, None] * r_k).sum(0) / m
        d = r_k - c
        inertia = sum(mk * (dk @ dk * np.eye(3) - np.outer(dk, dk)) for mk, dk in zip(m_k, d))
        IP = sum(mk * (rk @ rk * np.eye(3) - np.outer(rk, rk)) for mk, rk in zip(m_k, r_k))
        pi = dv.bsp_to_pi(m, c, inertia)
        assert np.allclose(pi[:4], [m, *(m * c)], rtol=1e-14, atol=0)
        expect = [IP[0, 0], IP[1, 1], IP[2, 2], IP[0, 1], IP[0, 2], IP[1, 2]]
        assert rel_err(pi[4:], np.array(expect)) < 1e-13


def test_pi_round_trips(rng):
    bsp = _random_bsp(random_chain(6, rng), rng)
    pi = dv.bsp_to_pi(**bsp)
    assert pi.shape == (6, 10)
    back = dv.pi_to_bsp(pi)
    for k in ("mass", "com", "inertia"):
        assert rel_err(back[k], bsp[k]) < 1e-12
    assert rel_err(dv.bsp_to_pi(**back), pi) < 1e-12
    # batched over samples too: (S, n, 10)
    stacked = dv.bsp_to_pi(np.stack([bsp["mass"]] * 2), np.stack([bsp["com"]] * 2), np.stack([bsp["inertia"]] * 2))
    assert stacked.shape == (2, 6, 10) and np.array_equal(stacked[1], pi)


def test_pi_massless_segment():
    pi = np.array([0.0, 0, 0, 0, 0.1, 0.2, 0.25, 0.01, 0.0, 0.02])
    b = dv.pi_to_bsp(pi)
    assert b["mass"] == 0 and np.array_equal(b["com"], np.zeros(3))
    assert np.array_equal(b["inertia"], np.array([[0.1, 0.01, 0.0], [0.01, 0.2, 0.02], [0.0, 0.02, 0.25]]))
    with pytest.raises(ValueError, match=r"m = 0 with m c = \[0.0, 0.1, 0.0\]"):
        dv.pi_to_bsp(np.array([0.0, 0, 0.1, 0, 0.1, 0.2, 0.25, 0, 0, 0]))
    with pytest.raises(ValueError, match="inertia: not symmetric"):
        dv.bsp_to_pi(1.0, np.zeros(3), np.array([[1.0, 0.1, 0], [0, 1, 0], [0, 0, 1]]))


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
