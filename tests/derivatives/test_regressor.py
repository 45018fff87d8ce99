"""The regressor (Y π + W_loads is the wrench, Y independent of π) and π ↔ BSPs."""

import numpy as np
import pytest

import gidsym
from gidsym.backends.batch import prepare
from gidsym.backends.casadi_batch import slot_args
from gidsym.core.spatial import SYM6_INDEX
from gidsym.derivatives import regressor as rg
from gidsym.reference.cases import batch_inputs, random_chain, random_inertia, random_tree, rel_err, smooth_motion
from tests.helpers.fd import wrench_rows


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
        pi = rg.bsp_to_pi(**bsp).ravel()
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
    args = slot_args(prepare(chain, inp))
    at = rg.bsp_to_pi(**_random_bsp(chain, rng))
    fa, fb = rg.regressor_function(chain), rg.regressor_function(chain, at=at)
    assert fa.name_in() == ["p", "pddot", "q", "qdot", "qddot", "gravity", "cop_ground", "grf_ground", "grm_ground"]
    Ya = np.array(fa.map(3)(**{k: args[k] for k in fa.name_in()})["Y"])
    Yb = np.array(fb.map(3)(**{k: args[k] for k in fb.name_in()})["Y"])
    assert rel_err(Yb, Ya) < 1e-12
    with pytest.raises(ValueError, match="non-zero masses"):
        rg.regressor_function(chain, at=np.zeros((3, 10)))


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
    # the segments without a free field keep the chain's π (not the placeholder of the free one)
    keep = [0, 2]
    b = base.bsp_arrays()
    expected = rg.bsp_to_pi(b["mass"][keep], b["com"][keep], b["inertia"][keep])
    assert np.array_equal(reg["pi"].reshape(3, 10)[keep], expected)


def test_regressor_pi_of_a_free_inertia_keeps_the_other_segments(rng):
    """A field free in one segment only: the other segments' π is the chain's, exactly; the
    identity Y π + W_loads = W holds for the free segment's π given afterwards."""
    base = random_chain(3, rng)
    segs = [base.segments[0].__class__(s.name, mass=s.mass, com="free" if i == 0 else s.com,
                                       inertia="free" if i == 0 else s.inertia)
            for i, s in enumerate(base.segments)]
    chain = gidsym.Chain(segs, name="freeinertia")
    inp = batch_inputs(smooth_motion(chain, 2, rng))
    reg = gidsym.regressor(chain, **inp)
    pi = reg["pi"].reshape(3, 10)
    assert np.isnan(pi[0]).all()
    b = base.bsp_arrays()
    assert np.array_equal(pi[1:], rg.bsp_to_pi(b["mass"][1:], b["com"][1:], b["inertia"][1:]))
    full = gidsym.regressor(base, **inp)["pi"].reshape(3, 10)
    pi[0] = full[0]
    W = wrench_rows(gidsym.evaluate(base, **inp))
    assert rel_err(reg["Y"] @ pi.ravel() + reg["W_loads"], W) < 1e-12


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
        pi = rg.bsp_to_pi(m, c, inertia)
        assert np.allclose(pi[:4], [m, *(m * c)], rtol=1e-14, atol=0)
        expect = [IP[r, c] for r, c in SYM6_INDEX]
        assert rel_err(pi[4:], np.array(expect)) < 1e-13


def test_pi_round_trips(rng):
    bsp = _random_bsp(random_chain(6, rng), rng)
    pi = rg.bsp_to_pi(**bsp)
    assert pi.shape == (6, 10)
    back = rg.pi_to_bsp(pi)
    for k in ("mass", "com", "inertia"):
        assert rel_err(back[k], bsp[k]) < 1e-12
    assert rel_err(rg.bsp_to_pi(**back), pi) < 1e-12
    # batched over samples too: (S, n, 10)
    stacked = rg.bsp_to_pi(np.stack([bsp["mass"]] * 2), np.stack([bsp["com"]] * 2), np.stack([bsp["inertia"]] * 2))
    assert stacked.shape == (2, 6, 10) and np.array_equal(stacked[1], pi)


def test_pi_massless_segment():
    pi = np.array([0.0, 0, 0, 0, 0.1, 0.2, 0.25, 0.01, 0.0, 0.02])
    b = rg.pi_to_bsp(pi)
    assert b["mass"] == 0 and np.array_equal(b["com"], np.zeros(3))
    assert np.array_equal(b["inertia"], np.array([[0.1, 0.01, 0.0], [0.01, 0.2, 0.02], [0.0, 0.02, 0.25]]))
    with pytest.raises(ValueError, match=r"m = 0 with m c = \[0.0, 0.1, 0.0\]"):
        rg.pi_to_bsp(np.array([0.0, 0, 0.1, 0, 0.1, 0.2, 0.25, 0, 0, 0]))
    with pytest.raises(ValueError, match="inertia: not symmetric"):
        rg.bsp_to_pi(1.0, np.zeros(3), np.array([[1.0, 0.1, 0], [0, 1, 0], [0, 0, 1]]))
