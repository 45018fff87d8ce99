"""Reduced kernels (jvp, vjp, value_and_gradient; CasADi path) against the full Jacobians,
the numpy reference and central differences; their shapes, frames and bad input."""

import numpy as np
import pytest

import gidsym
from gidsym import InputError
from gidsym.derivatives import jacobians as dv
from gidsym.derivatives import reduced as rd
from gidsym.reference.cases import batch_inputs, random_chain, random_tree, smooth_motion
from tests.helpers.fd import fd_objective_gradient, wrench_rows

ALL = ["bsp", "kinematics", "loads", "gravity"]
CONSTANT = ["bsp", "gravity"]  # one value per batch: gradient summed over frames
PER_FRAME = ["kinematics", "loads"]  # one value per frame: gradient per frame

CHAINS = {"chain1": lambda r: random_chain(1, r), "chain4": lambda r: random_chain(4, r), "tree7": random_tree}


def rel(a, b):
    """max |a − b| / max |b|: the relative error of the tests (1e-12 below)."""
    return np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(np.asarray(b)))


def case(make, rng, T=4):
    chain = make(rng)
    inp = batch_inputs(smooth_motion(chain, T, rng))
    W = wrench_rows(gidsym.evaluate(chain, "numpy", **inp))  # the independent numpy reference
    return chain, inp, W


@pytest.mark.parametrize("make", list(CHAINS.values()), ids=list(CHAINS))
def test_jvp_and_vjp_equal_the_full_jacobian(make, rng):
    """J v and Jᵀ r per frame equal the products with gidsym.jacobian's J to 1e-12, per frame
    tangents and one tangent for all frames; W (value=True) equals the numpy reference."""
    chain, inp, W = case(make, rng)
    J = gidsym.jacobian(chain, ALL, **inp)["J"]
    T, n6, k = J.shape
    v, r = rng.normal(size=(T, k)), rng.normal(size=(T, n6))
    a = gidsym.jvp(chain, ALL, v, value=True, **inp)
    assert a["Jv"].shape == (T, n6) and a["columns"] == [c.name for c in dv.columns(chain, ALL)]
    assert a["rows"] == dv.row_names(chain)
    assert rel(a["Jv"], np.einsum("tij,tj->ti", J, v)) < 1e-12
    assert rel(a["W"], W) < 1e-12
    b = gidsym.vjp(chain, ALL, r, value=True, **inp)
    assert b["JTr"].shape == (T, k)
    assert rel(b["JTr"], np.einsum("tij,ti->tj", J, r)) < 1e-12
    assert rel(b["W"], W) < 1e-12
    one = gidsym.jvp(chain, ALL, v[0], **inp)
    assert set(one) == {"Jv", "rows", "columns"}  # no W unless asked
    assert rel(one["Jv"], np.einsum("tij,j->ti", J, v[0])) < 1e-12
    assert rel(gidsym.vjp(chain, ALL, r[1], **inp)["JTr"], np.einsum("tij,i->tj", J, r[1])) < 1e-12


@pytest.mark.parametrize("make", list(CHAINS.values()), ids=list(CHAINS))
def test_value_and_gradient_equal_the_full_jacobian(make, rng):
    """value = ½ Σ ‖W − W_meas‖² from the numpy wrench; gradient = Σ_t J_tᵀ (W_t − W_meas,t) for
    constants of the batch, its frame terms for per-frame inputs, to 1e-12."""
    chain, inp, W = case(make, rng)
    W_meas = W + rng.normal(size=W.shape) * np.abs(W).max(axis=0)
    e = W - W_meas
    for wrt, summed in ((CONSTANT, True), (PER_FRAME, False), ("mass", True), ("q", False)):
        J = gidsym.jacobian(chain, wrt, **inp)["J"]
        res = gidsym.value_and_gradient(chain, wrt, W_meas, **inp)
        terms = np.einsum("tij,ti->tj", J, e)
        assert abs(res["value"] - 0.5 * np.sum(e ** 2)) <= 1e-12 * 0.5 * np.sum(e ** 2)
        assert res["gradient"].shape == ((J.shape[2],) if summed else J.shape[::2])
        assert rel(res["gradient"], terms.sum(axis=0) if summed else terms) < 1e-12
        assert res["frames_used"] == W.shape[0] and res["nan_frames"].tolist() == []
    F, M = W_meas.reshape(-1, chain.n, 2, 3).transpose(2, 0, 1, 3)  # the mapping form, as evaluate returns
    same = gidsym.value_and_gradient(chain, "bsp", {"F": F, "M": M}, **inp)
    assert np.array_equal(same["gradient"], gidsym.value_and_gradient(chain, "bsp", W_meas, **inp)["gradient"])


@pytest.mark.parametrize("wrt", ["bsp", "gravity", "kinematics", "loads"])
def test_value_and_gradient_central_differences(wrt, rng):
    """The gradient equals central differences of the numpy objective (tests/helpers/fd.py) on a
    tree, per column relative to its largest entry: 2e-7 for com and qdot (the objective is
    quartic there; the differences' own error reached 6e-8 over three seeds), 5e-8 elsewhere
    (seen: 2e-8)."""
    chain, inp, W = case(random_tree, rng, T=3)
    W_meas = W + 0.1 * rng.normal(size=W.shape) * np.abs(W).max(axis=0)
    cols = dv.columns(chain, wrt)
    ref = fd_objective_gradient(chain, inp, cols, W_meas)
    res = gidsym.value_and_gradient(chain, wrt, W_meas, **inp)["gradient"]
    if wrt in CONSTANT:
        ref = ref.sum(axis=0)
    err = np.max(np.abs(res - ref).reshape(-1, len(cols)), axis=0) / np.max(np.abs(ref).reshape(-1, len(cols)), axis=0)
    tol = np.array([2e-7 if c.slot in ("com", "qdot") else 5e-8 for c in cols])
    worst = int(np.argmax(err / tol))
    assert err[worst] < tol[worst], (cols[worst].name, err[worst])


def test_nan_frames_stay_local(rng):
    """A NaN input gives NaN in its frame only; value_and_gradient leaves out a frame whose
    input or W_meas has a NaN and reports it: value and summed gradient are those of the other
    frames, a per-frame gradient row is NaN."""
    chain, inp, W = case(lambda r: random_chain(3, r), rng, T=5)
    W_meas = W + rng.normal(size=W.shape)
    q = inp["q"].copy()
    q[1, 2, 0] = np.nan
    bad = dict(inp, q=q)
    Wm = W_meas.copy()
    Wm[3, 4] = np.nan  # one missing measured component: frame 3 left out
    ok = [0, 2, 4]
    v = rng.normal(size=(5, len(dv.columns(chain, "bsp"))))
    Jv = gidsym.jvp(chain, "bsp", v, **bad)["Jv"]
    assert np.isnan(Jv[1]).any() and not np.isnan(np.delete(Jv, 1, 0)).any()
    JTr = gidsym.vjp(chain, "kinematics", W_meas, **bad)["JTr"]
    assert np.isnan(JTr[1]).any() and not np.isnan(np.delete(JTr, 1, 0)).any()
    for wrt in ("bsp", "kinematics"):
        res = gidsym.value_and_gradient(chain, wrt, Wm, **bad)
        sub = {k: (a[ok] if np.ndim(a) and k not in ("mass", "com", "inertia", "gravity") else a) for k, a in inp.items()}
        ref = gidsym.value_and_gradient(chain, wrt, W_meas[ok], **sub)
        assert res["frames_used"] == 3 and res["nan_frames"].tolist() == [1, 3]
        assert res["value"] == pytest.approx(ref["value"], rel=1e-14)
        if wrt == "bsp":
            assert rel(res["gradient"], ref["gradient"]) < 1e-13
        else:
            assert np.all(np.isnan(res["gradient"][[1, 3]]))
            assert np.array_equal(res["gradient"][ok], ref["gradient"])
    none = gidsym.value_and_gradient(chain, "bsp", np.full_like(W, np.nan), **inp)  # nothing measured
    assert none["frames_used"] == 0 and np.isnan(none["value"]) and np.all(np.isnan(none["gradient"]))
    assert none["gradient"].shape == (30,) and none["nan_frames"].tolist() == [0, 1, 2, 3, 4]


def test_bad_input(rng):
    chain, inp, W = case(lambda r: random_chain(2, r), rng, T=3)
    with pytest.raises(InputError, match=r"v: expected shape \(3, 20\) \(frames, one tangent entry per column of wrt "
                                         r"'bsp'\) or \(20,\).*got \(3, 19\)"):
        gidsym.jvp(chain, "bsp", np.zeros((3, 19)), **inp)
    with pytest.raises(InputError, match=r"r: expected shape \(3, 12\) \(frames, one entry per wrench row.*got \(12, 3\)"):
        gidsym.vjp(chain, "bsp", np.zeros((12, 3)), **inp)
    with pytest.raises(InputError, match=r"W_meas: expected shape \(3, 12\) \(frames, rows.*got \(2, 12\)"):
        gidsym.value_and_gradient(chain, "bsp", W[:2], **inp)
    with pytest.raises(InputError, match=r"W_meas\['M'\]: expected shape \(3, 2, 3\)"):
        gidsym.value_and_gradient(chain, "bsp", {"F": np.zeros((3, 2, 3)), "M": np.zeros((3, 3))}, **inp)
    with pytest.raises(InputError, match=r"W_meas: a mapping needs 'F' and 'M'.*missing \['M'\]"):
        gidsym.value_and_gradient(chain, "bsp", {"F": np.zeros((3, 2, 3))}, **inp)
    with pytest.raises(InputError, match=r"input 'v': expected a float array"):
        gidsym.jvp(chain, "gravity", np.array(["a", "b", "c"]), **inp)
    with pytest.raises(InputError, match=r"wrt \['bsp', 'q'\] mixes constants of the batch \(com, inertia, mass.*"
                                         r"per-frame inputs \(q.*once for each kind"):
        gidsym.value_and_gradient(chain, ["bsp", "q"], W, **inp)
    with pytest.raises(InputError, match=r"wrt 'bsps': not an input"):
        gidsym.jvp(chain, "bsps", np.zeros(3), **inp)
    with pytest.raises(ValueError, match=r"backend 'numpy'"):
        gidsym.vjp(chain, "bsp", W, backend="numpy", **inp)
    with pytest.raises(InputError, match=r"value 1: expected True"):
        gidsym.vjp(chain, "bsp", W, value=1, **inp)


def test_kernel_functions_are_named_and_chunked(rng, monkeypatch):
    """The kernels' names and slots; the CasADi path evaluates in chunks of CHUNK_FRAMES with
    the result of one call."""
    chain = gidsym.lower_limb()
    f = rd.reduced_function(chain, ["bsp", "gravity"], "vjp", value=True)
    assert f.name() == "lower_limb_vjp_W_bsp_gravity" and f.name_out() == ["JTr", "W"]  # the derivative first (fewer live values)
    assert f.name_in()[-1] == "r" and f.size_out("JTr") == (33, 1)
    g = rd.reduced_function(chain, "kinematics", "value_and_gradient")
    assert g.name() == "lower_limb_vgrad_kinematics" and g.name_out() == ["value", "gradient"]
    inp = batch_inputs(smooth_motion(chain, 7, rng))
    v = rng.normal(size=(7, 54))
    whole = gidsym.jvp(chain, "kinematics", v, **inp)["Jv"]
    from gidsym.backends import casadi_batch

    monkeypatch.setattr(casadi_batch, "CHUNK_FRAMES", 3)  # the one chunk loop (casadi_batch.run_in_chunks)
    assert np.array_equal(gidsym.jvp(chain, "kinematics", v, **inp)["Jv"], whole)


def test_motion_entry(rng):
    """Entry "motion" (omega, alpha, acom inputs): the kernels follow its columns."""
    chain = random_chain(3, rng)
    inp = {k: v for k, v in batch_inputs(smooth_motion(chain, 3, rng)).items() if k not in ("pddot", "qdot", "qddot")}
    inp.update(omega=rng.normal(size=(3, 3, 3)), alpha=rng.normal(size=(3, 3, 3)), acom=rng.normal(size=(3, 3, 3)))
    jac = gidsym.jacobian(chain, "kinematics", entry="motion", **inp)
    J = jac["J"]
    v, W_meas = rng.normal(size=(3, J.shape[2])), rng.normal(size=(3, 18))
    assert rel(gidsym.jvp(chain, "kinematics", v, entry="motion", **inp)["Jv"], np.einsum("tij,tj->ti", J, v)) < 1e-12
    res = gidsym.value_and_gradient(chain, "kinematics", W_meas, entry="motion", **inp)
    W = wrench_rows(gidsym.evaluate(chain, "numpy", entry="motion", **inp))
    assert rel(res["gradient"], np.einsum("tij,ti->tj", J, W - W_meas)) < 1e-12
    assert res["columns"] == jac["columns"] and "s0.omega.x" in res["columns"] and res["gradient"].shape == (3, 48)


def test_identification_recovers_mass_and_com(rng):
    """End to end, against known truth: wrenches computed (numpy) with the preset's masses and
    centres of mass are fitted from a start 20 % off with value_and_gradient's objective and
    gradient (scipy L-BFGS-B); the fit returns the preset's values to 1e-9 of the largest."""
    from scipy.optimize import minimize

    chain = gidsym.lower_limb()
    n = chain.n
    inp = batch_inputs(smooth_motion(chain, 8, rng))
    bsp = chain.bsp_arrays()
    W_meas = wrench_rows(gidsym.evaluate(chain, "numpy", **inp))
    truth = np.concatenate([bsp["mass"], bsp["com"].ravel()])  # the columns' order: masses, then com per segment

    def objective(x):
        res = gidsym.value_and_gradient(chain, ["mass", "com"], W_meas, mass=x[:n], com=x[n:].reshape(n, 3), **inp)
        return res["value"], res["gradient"]

    start = truth * (1 + 0.2 * rng.normal(size=truth.shape))
    sol = minimize(objective, start, jac=True, method="L-BFGS-B", bounds=[(0, None)] * n + [(None, None)] * 3 * n,
                   options={"gtol": 1e-12, "ftol": 1e-300, "maxiter": 500})
    assert np.max(np.abs(sol.x - truth)) < 1e-9 * np.max(np.abs(truth)), (sol.message, sol.x - truth)
