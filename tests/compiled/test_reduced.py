"""Compiled reduced kernels (backend "c") against the full Jacobians and the CasADi path."""


import numpy as np
import pytest

import gidsym
from gidsym.compiled import derivatives as c_derivatives
from gidsym.reference.cases import batch_inputs, random_tree, smooth_motion
from tests.helpers.fd import wrench_rows
from tests.helpers.cc import NEEDS_CC

pytestmark = [NEEDS_CC, pytest.mark.usefixtures("private_cache")]


def rel(a, b):
    return np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(np.asarray(b)))


#: per chain: (jvp wrt, vjp wrt, value_and_gradient wrt, its gradient summed over frames); the
#: CasADi tests (tests/derivatives/test_reduced.py) cover every group, these the compiled path
#: on a chain and a tree with few builds
PLAN = {"lower_limb": (["bsp", "kinematics"], "kinematics", "bsp", True),
        "tree7": ("q", ["loads", "gravity"], "qdot", False)}


@pytest.mark.parametrize("name", list(PLAN))
def test_compiled_kernels_equal_the_full_jacobian(name, rng):
    """backend="c": J v, Jᵀ r, the value and the gradient equal the products with
    gidsym.jacobian's J (CasADi) and the numpy wrench to 1e-12; a NaN frame stays local."""
    chain = gidsym.lower_limb() if name == "lower_limb" else random_tree(rng)
    jvp_wrt, vjp_wrt, grad_wrt, summed = PLAN[name]
    T = 9
    inp = batch_inputs(smooth_motion(chain, T, rng))
    W = wrench_rows(gidsym.evaluate(chain, "numpy", **inp))
    J = gidsym.jacobian(chain, jvp_wrt, **inp)["J"]
    v = rng.normal(size=(T, J.shape[2]))
    a = gidsym.jvp(chain, jvp_wrt, v, backend="c", value=True, **inp)
    assert rel(a["Jv"], np.einsum("tij,tj->ti", J, v)) < 1e-12 and rel(a["W"], W) < 1e-12
    J = gidsym.jacobian(chain, vjp_wrt, **inp)["J"]
    r = rng.normal(size=(T, J.shape[1]))
    b = gidsym.vjp(chain, vjp_wrt, r, backend="c", **inp)
    assert rel(b["JTr"], np.einsum("tij,ti->tj", J, r)) < 1e-12 and "W" not in b
    W_meas = W + rng.normal(size=W.shape)
    e = W - W_meas
    J = gidsym.jacobian(chain, grad_wrt, **inp)["J"]
    terms = np.einsum("tij,ti->tj", J, e)
    res = gidsym.value_and_gradient(chain, grad_wrt, W_meas, backend="c", **inp)
    assert abs(res["value"] - 0.5 * np.sum(e ** 2)) <= 1e-12 * 0.5 * np.sum(e ** 2)
    assert rel(res["gradient"], terms.sum(axis=0) if summed else terms) < 1e-12
    p = inp["p"].copy()
    p[4, 1, 2] = np.nan
    Jv = gidsym.jvp(chain, jvp_wrt, v, backend="c", **dict(inp, p=p))["Jv"]
    assert np.isnan(Jv[4]).any() and not np.isnan(np.delete(Jv, 4, 0)).any()
    res = gidsym.value_and_gradient(chain, grad_wrt, W_meas, backend="c", **dict(inp, p=p))
    ok = np.delete(np.arange(T), 4)
    assert res["nan_frames"].tolist() == [4] and res["frames_used"] == T - 1
    assert res["value"] == pytest.approx(0.5 * np.sum(e[ok] ** 2), rel=1e-12)
    if summed:
        assert rel(res["gradient"], terms[ok].sum(axis=0)) < 1e-12
    else:
        assert np.all(np.isnan(res["gradient"][4])) and rel(res["gradient"][ok], terms[ok]) < 1e-12


def test_compiled_threads_and_header(rng):
    """Two threads split the frames only (bitwise equal); the header documents the seeds."""
    chain = gidsym.lower_limb()
    big = batch_inputs(smooth_motion(chain, 2100, rng))  # > 2048 frames: two threads really run
    r = rng.normal(size=(2100, 18))
    one = gidsym.vjp(chain, "kinematics", r, backend="c", **big)["JTr"]
    two = gidsym.vjp(chain, "kinematics", r, backend="c", threads=2, **big)["JTr"]
    assert np.array_equal(one, two)
    (comp,) = [c for c in c_derivatives._CACHE.values() if c.name == "lower_limb_vjp_kinematics"]
    assert comp.library.last_threads == 2
    header = (comp.folder / "lower_limb_vjp_kinematics_c.h").read_text()
    assert "JTr = J^T r (reverse mode)" in header and "foot.p.x foot.p.y" in header
    assert "cotangent: one value per wrench row" in header
