"""First-order uncertainty bands: Monte Carlo, directional differences, names, errors, plots."""

import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import batch_inputs, random_chain, rel_err, smooth_motion
from tests.helpers.fd import wrench_rows
from gidsym import InputError
from gidsym.backends import numpy_ref
from gidsym.backends.batch import prepare
from gidsym.core.dynamics import tree_wrenches
from gidsym.core.signature import segment_inputs
from gidsym.core.spatial import sym6_from_matrix


def _sd(res):
    """(T, 6n) standard deviations in the row order of the Jacobians."""
    return wrench_rows({"F": res["F_std"], "M": res["M_std"]})


def evaluate_samples(chain, inputs, mass, com, inertia6):
    """Wrenches (S, T, 6n) for S BSP samples (mass (S, n), com (S, n, 3), inertia6 (S, n, 6)),
    all in one vectorised numpy run: the frames are replicated S times and the BSP accessors
    return one value per replicated frame (the numpy backend's model code, fed per-frame BSPs,
    which ``gidsym.evaluate`` cannot take)."""
    S = mass.shape[0]
    T = np.asarray(inputs["q"]).shape[0]
    tiled = {k: (np.concatenate([np.asarray(v)] * S) if k != "gravity" else v) for k, v in inputs.items()}
    batch = prepare(chain, tiled)
    get = numpy_ref.accessors(batch)
    m, c, I = (np.repeat(a, T, axis=0) for a in (mass, com, inertia6))
    get["mass"] = lambda r, k: m[:, k]
    get["com"] = lambda r, k: c[:, k, r]
    get["inertia"] = lambda r, k: I[:, k, r]
    segs, loads, g = segment_inputs(batch.signature, get)
    w = tree_wrenches(chain.topology, segs, loads, g)
    F = numpy_ref.stack([F for F, _ in w], S * T)
    M = numpy_ref.stack([M for _, M in w], S * T)
    return wrench_rows({"F": F, "M": M}).reshape(S, T, -1)


def test_bsp_bands_agree_with_monte_carlo():
    """Lower limb, ±10 % mass, ±2 cm centre of mass (each axis), ±10 % inertia elements, all
    independent Gaussian. Compared: the first-order standard deviation of every force and
    moment component at every frame against the sample standard deviation of 20,000 exact
    nonlinear evaluations; agreement within 5 % of the component's largest band over the trial
    (the model is bilinear in mass and centre of mass and quadratic in the centre of mass, so
    the first order is not exact, but nearly), and within 5 % frame by frame where the band is
    at least a fifth of that largest one. The sampling error of a standard deviation from
    20,000 samples is 0.5 %."""
    chain = gidsym.lower_limb()
    rng = np.random.default_rng(7)
    inp = batch_inputs(smooth_motion(chain, 20, rng, gravity=(0.0, -9.81, 0.0)))
    res = gidsym.propagate(chain, std={"mass": "10%", "com": 0.02, "inertia": "10%"}, **inp)
    assert len(res["params"]) == 30
    S = 20000
    b = chain.bsp_arrays()
    I6 = sym6_from_matrix(b["inertia"])
    mass = b["mass"] * (1 + 0.1 * rng.standard_normal((S, 3)))
    com = b["com"] + 0.02 * rng.standard_normal((S, 3, 3))
    inertia6 = I6 * (1 + 0.1 * rng.standard_normal((S, 3, 6)))
    W = evaluate_samples(chain, inp, mass, com, inertia6)
    mc = W.std(axis=0, ddof=1)
    lin = _sd(res)
    scale = lin.max(axis=0)
    assert np.all(scale > 0)
    assert np.max(np.abs(mc - lin) / scale) < 0.05
    big = lin > 0.2 * scale
    assert np.max(np.abs(mc - lin)[big] / lin[big]) < 0.05
    # (the sample mean is not compared: its second-order bias, m σ_c² (ω² + α) ≈ 0.4 N·m, is
    # what first order neglects, and is of the order of 5 % of these bands)


def test_load_bands_agree_with_monte_carlo():
    """Lower limb, CoP ±1 cm (x, z) and GRF ±20 N (each axis), Gaussian, through the public
    gidsym.evaluate on replicated frames: first-order vs sample standard deviations of 4,000
    samples, within 5 % of each component's largest band (the wrench is bilinear in CoP and
    GRF: the neglected term is 0.01 m × 20 N against bands of several N·m)."""
    chain = gidsym.lower_limb()
    rng = np.random.default_rng(8)
    inp = batch_inputs(smooth_motion(chain, 10, rng))
    std = {"ground.cop.x": 0.01, "ground.cop.z": 0.01, "grf": 20.0}
    res = gidsym.propagate(chain, std=std, **inp)
    S, T = 4000, 10
    noisy = {k: (np.concatenate([np.asarray(v)] * S) if k != "gravity" else v) for k, v in inp.items()}
    noisy["cop_ground"] = noisy["cop_ground"] + rng.standard_normal((S * T, 3)) * [0.01, 0.0, 0.01]
    noisy["grf_ground"] = noisy["grf_ground"] + 20.0 * rng.standard_normal((S * T, 3))
    W = wrench_rows(gidsym.evaluate(chain, **noisy)).reshape(S, T, -1)
    lin = _sd(res)
    mc = W.std(axis=0, ddof=1)
    assert np.max(np.abs(mc - lin) / lin.max(axis=0)) < 0.05


def test_std_is_the_jacobian_combination(rng):
    """σ² = Σ_j J_j² s_j², with relative stds resolved per frame; names by slot, owner, group."""
    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 5, rng))
    res = gidsym.propagate(chain, std={"s1.com": 0.01, "cop.y": "5%", "gravity.z": 0.1}, **inp)
    assert res["params"] == ["s1.com.x", "s1.com.y", "s1.com.z", "ground.cop.y", "gravity.z"]
    J = gidsym.jacobian(chain, ["com", "cop", "gravity"], **inp)
    idx = [J["columns"].index(p) for p in res["params"]]
    s = np.stack([np.full(5, 0.01)] * 3 + [0.05 * np.abs(inp["cop_ground"][:, 1]), np.full(5, 0.1)], 1)
    expect = np.sqrt(np.einsum("trj,tj->tr", J["J"][:, :, idx] ** 2, s ** 2))
    assert rel_err(_sd(res), expect) < 1e-14
    assert rel_err(res["M"], gidsym.evaluate(chain, **inp)["M"]) < 1e-13
    assert res["segments"] == ["s0", "s1", "s2"]
    assert len(gidsym.propagate(chain, std={"bsp": "1%"}, **inp)["params"]) == 30


def test_covariance_along_one_direction_is_a_directional_derivative(rng):
    """A rank-one covariance v vᵀ gives σ = |∂W/∂v|, which a central difference of evaluate
    along v gives independently (masses and centres of mass move together: correlated)."""
    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 5, rng))
    params = ["s0.mass", "s1.mass", "s0.com.y", "s2.com.x"]
    v = np.array([0.2, -0.3, 0.01, 0.02])
    res = gidsym.propagate(chain, cov=np.outer(v, v), params=params, **inp)
    b = chain.bsp_arrays()
    h = 1e-3
    outs = []
    for sgn in (1, -1):
        m, c = b["mass"].copy(), b["com"].copy()
        m[0] += sgn * h * v[0]
        m[1] += sgn * h * v[1]
        c[0, 1] += sgn * h * v[2]
        c[2, 0] += sgn * h * v[3]
        outs.append(wrench_rows(gidsym.evaluate(chain, mass=m, com=c, **inp)))
    assert rel_err(_sd(res), np.abs(outs[0] - outs[1]) / (2 * h)) < 1e-8
    # a diagonal covariance is the std= route
    d = np.array([0.1, 0.2, 0.01, 0.03])
    a = gidsym.propagate(chain, cov=np.diag(d ** 2), params=params, **inp)
    b2 = gidsym.propagate(chain, std=dict(zip(params, d)), **inp)
    assert rel_err(_sd(a), _sd(b2)) < 1e-13
    both = gidsym.propagate(chain, std={"s2.mass": 0.1}, cov=np.diag(d ** 2), params=params, **inp)
    alone = gidsym.propagate(chain, std={"s2.mass": 0.1}, **inp)
    assert rel_err(_sd(both) ** 2, _sd(a) ** 2 + _sd(alone) ** 2) < 1e-13


def test_bad_parameters_and_covariances(rng):
    chain = random_chain(2, rng)
    inp = batch_inputs(smooth_motion(chain, 2, rng))
    with pytest.raises(InputError, match=r"unknown parameter 'foot.mass' for chain 'random2'.*segments: s0, s1"):
        gidsym.propagate(chain, std={"foot.mass": 0.1}, **inp)
    with pytest.raises(InputError, match=r"parameter 's0.mass' named twice in std \(by 'mass' and 's0.mass'\)"):
        gidsym.propagate(chain, std={"mass": 0.1, "s0.mass": 0.2}, **inp)
    with pytest.raises(InputError, match=r"std\['mass'\] = -0.1: expected a finite number ≥ 0"):
        gidsym.propagate(chain, std={"mass": -0.1}, **inp)
    with pytest.raises(InputError, match=r"std\['mass'\] = 'ten%'"):
        gidsym.propagate(chain, std={"mass": "ten%"}, **inp)
    params = ["s0.mass", "s1.mass"]
    not_symmetric = r"cov is not symmetric: cov\['s0.mass', 's1.mass'\] = 0.1 but cov\['s1.mass', 's0.mass'\] = 0"
    with pytest.raises(InputError, match=not_symmetric):
        gidsym.propagate(chain, cov=np.array([[1.0, 0.1], [0.0, 1.0]]), params=params, **inp)
    not_psd = r"cov is not positive semi-definite: smallest eigenvalue of its correlation matrix .* is -1 "
    with pytest.raises(InputError, match=not_psd):
        gidsym.propagate(chain, cov=np.array([[1.0, 2.0], [2.0, 1.0]]), params=params, **inp)
    with pytest.raises(InputError, match=r"cov: expected shape \(2, 2\)"):
        gidsym.propagate(chain, cov=np.eye(3), params=params, **inp)
    with pytest.raises(InputError, match=r"cov params: 'mass' names 2 inputs"):
        gidsym.propagate(chain, cov=np.eye(1), params=["mass"], **inp)
    with pytest.raises(InputError, match=r"'s0.mass' named twice \(in std by 's0.mass', and in cov params\)"):
        gidsym.propagate(chain, std={"s0.mass": 1.0}, cov=np.eye(2), params=params, **inp)
    with pytest.raises(InputError, match="give std="):
        gidsym.propagate(chain, **inp)
    with pytest.raises(InputError, match="params= names the rows of cov=, which is missing"):
        gidsym.propagate(chain, std={"mass": 0.1}, params=params, **inp)
    # a PSD covariance with a zero eigenvalue is accepted
    gidsym.propagate(chain, cov=np.ones((2, 2)), params=params, **inp)


def test_plot_band_draws_mean_and_band(rng, tmp_path):
    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 8, rng))
    res = gidsym.propagate(chain, std={"mass": "10%"}, **inp)
    t = np.linspace(0, 1, 8)
    ax = gidsym.plot_band(res, "s1", "y", "M", k=2.0, time=t)
    (line,) = ax.get_lines()
    assert np.array_equal(line.get_ydata(), res["M"][:, 1, 1]) and np.array_equal(line.get_xdata(), t)
    verts = ax.collections[0].get_paths()[0].vertices
    lo, hi = res["M"][:, 1, 1] - 2 * res["M_std"][:, 1, 1], res["M"][:, 1, 1] + 2 * res["M_std"][:, 1, 1]
    for tk, l, h in zip(t, lo, hi):
        ys = verts[np.isclose(verts[:, 0], tk), 1]
        assert np.isclose(ys.min(), l, rtol=1e-12, atol=0) and np.isclose(ys.max(), h, rtol=1e-12, atol=0)
    assert "N·m" in ax.get_ylabel()
    fig = gidsym.plot_bands(res, "F")
    assert len(fig.axes) == 9
    fig.savefig(tmp_path / "bands.png")
    assert (tmp_path / "bands.png").stat().st_size > 1000
    with pytest.raises(ValueError, match="segment 'knee'"):
        gidsym.plot_band(res, "knee")
    with pytest.raises(ValueError, match="axis 'w'"):
        gidsym.plot_band(res, "s0", "w")


def test_nan_frames_and_kinematic_noise(rng):
    """A NaN input frame gives NaN bands in that frame only; kinematic noise by slot name."""
    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 5, rng))
    ref = gidsym.propagate(chain, std={"q": 1e-3, "pddot": 0.1, "grf.z": 5.0}, **inp)
    assert len(ref["params"]) == 12 + 9 + 1
    cop = inp["cop_ground"].copy()
    cop[3, 0] = np.nan
    res = gidsym.propagate(chain, std={"q": 1e-3, "pddot": 0.1, "grf.z": 5.0}, **dict(inp, cop_ground=cop))
    for k in ("M", "M_std"):
        assert np.isnan(res[k][3]).any() and not np.isnan(np.delete(res[k], 3, 0)).any()
        assert np.array_equal(np.delete(res[k], 3, 0), np.delete(ref[k], 3, 0))


def test_covariance_checks_do_not_depend_on_units(rng):
    """PSD and symmetry are judged on the correlation matrix: kg and m together are fine."""
    chain = gidsym.lower_limb()
    inp = batch_inputs(smooth_motion(chain, 3, rng))
    P = ["foot.mass", "foot.com.x"]
    sa, sb = 10.0, 1e-4  # 10 kg and 0.1 mm: eigenvalues 1e2 and ~1e-8 apart
    for r in (1.01, 1.5):  # |correlation| > 1: invalid whatever the units
        C = np.array([[sa * sa, r * sa * sb], [r * sa * sb, sb * sb]])
        with pytest.raises(InputError, match=r"not positive semi-definite: smallest eigenvalue of its correlation matrix"):
            gidsym.propagate(chain, cov=C, params=P, **inp)
    with pytest.raises(InputError, match=r"cov\['foot.com.x', 'foot.com.x'\] = -1e-12: a variance is ≥ 0"):
        gidsym.propagate(chain, cov=np.diag([1.0, -1e-12]), params=P, **inp)
    with pytest.raises(InputError, match=r"cov\['foot.com.x', 'foot.mass'\] = 0.1 but the variance of 'foot.com.x' is 0"):
        gidsym.propagate(chain, cov=np.array([[1.0, 0.1], [0.1, 0.0]]), params=P, **inp)
    with pytest.raises(InputError, match="cov is not symmetric"):  # 1e-9 of sqrt(var var), tiny in kg²
        gidsym.propagate(chain, cov=np.array([[sa * sa, 1e-9 * sa * sb], [0.0, sb * sb]]), params=P, **inp)
    ok = np.array([[sa * sa, 0.999 * sa * sb], [0.999 * sa * sb, sb * sb]])  # valid, badly scaled
    res = gidsym.propagate(chain, cov=ok, params=P, **inp)
    assert np.all(np.isfinite(res["M_std"]))
    gidsym.propagate(chain, cov=np.diag([1.0, 0.0]), params=P, **inp)  # a zero variance is fine


def test_bad_propagate_inputs_raise_input_errors(rng):
    chain = gidsym.lower_limb()
    inp = batch_inputs(smooth_motion(chain, 3, rng))
    P = ["foot.mass", "shank.mass"]
    with pytest.raises(InputError, match=r"cov: expected a matrix of real numbers, got dtype complex"):
        gidsym.propagate(chain, cov=np.array([[1, 0j], [0, 1]]), params=P, **inp)
    with pytest.raises(InputError, match=r"cov: expected a matrix of real numbers"):
        gidsym.propagate(chain, cov=[["a", "b"], ["c", "d"]], params=P, **inp)
    with pytest.raises(InputError, match=r"params: expected a list of full input names.*'foot.mass'"):
        gidsym.propagate(chain, cov=np.eye(1), params="foot.mass", **inp)
    with pytest.raises(InputError, match="std= is empty and there is no cov=: nothing to propagate"):
        gidsym.propagate(chain, std={}, **inp)
    for flag in (True, np.bool_(True)):
        with pytest.raises(InputError, match=r"std\['mass'\] = (np\.)?True.*not a boolean"):
            gidsym.propagate(chain, std={"mass": flag}, **inp)


def test_std_is_nan_where_the_wrench_is_nan(rng):
    """A NaN attitude makes M NaN; the loads Jacobian is finite there, the band must not be."""
    chain = gidsym.lower_limb()
    inp = batch_inputs(smooth_motion(chain, 4, rng))
    q = inp["q"].copy()
    q[2, 1] = np.nan
    res = gidsym.propagate(chain, std={"cop": 0.01, "grf": 5.0}, **dict(inp, q=q))
    for k in ("F", "M"):
        assert np.array_equal(np.isnan(res[f"{k}_std"]), np.isnan(res[k])), k
        assert np.all(np.isnan(res[f"{k}_cov"][np.isnan(res[k])]))
        assert np.all(np.isfinite(np.delete(res[f"{k}_std"], 2, 0)))
    assert np.isnan(res["M"][2]).any()
