"""Compiled derivatives (backend "c") against CasADi's virtual machine, and their header."""


import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import batch_inputs, random_tree, smooth_motion
from gidsym.derivatives import jacobians as dv
from gidsym.compiled import derivatives as c_derivatives
from gidsym.codegen import casadi_c
from tests.helpers.cc import NEEDS_CC

pytestmark = [NEEDS_CC, pytest.mark.usefixtures("private_cache")]


def _last_threads(fname):
    """Threads used by the last call of the compiled function ``fname`` (this process)."""
    (lib,) = {id(c.library): c.library for c in c_derivatives._CACHE.values() if c.name == fname}.values()
    return lib.last_threads


def _close(a, b):
    """Compiled == virtual machine to 1e-12 of the largest entry (both are CasADi's
    instruction sequence; gcc in ISO C99 mode does not contract into FMAs)."""
    return np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b))


@pytest.mark.parametrize("wrt", ["bsp", "kinematics", "loads", "gravity"])
def test_compiled_jacobians_equal_casadi(wrt, rng):
    chain = gidsym.lower_limb()
    inp = batch_inputs(smooth_motion(chain, 37, rng))
    vm = gidsym.jacobian(chain, wrt, **inp)
    c1 = gidsym.jacobian(chain, wrt, backend="c", **inp)
    assert c1["columns"] == vm["columns"] and np.array_equal(c1["pattern"], vm["pattern"])
    assert _close(c1["J"], vm["J"])
    big = batch_inputs(smooth_motion(chain, 2100, rng))  # > 2048 frames: two threads really run
    one = gidsym.jacobian(chain, wrt, backend="c", **big)["J"]
    two = gidsym.jacobian(chain, wrt, backend="c", threads=2, **big)["J"]
    assert _last_threads(f"{chain.name}_jac_{wrt}") == 2
    assert np.array_equal(one, two)  # threads split frames, nothing else
    sparse = gidsym.jacobian(chain, wrt, backend="c", layout="sparse", **inp)
    assert np.array_equal(sparse["values"], c1["J"][:, sparse["row"], sparse["col"]])


def test_compiled_tree_nan_frames_and_regressor(rng):
    tree = random_tree(rng)
    inp = batch_inputs(smooth_motion(tree, 9, rng))
    p = inp["p"].copy()
    p[4, 2, 1] = np.nan
    vm = gidsym.jacobian(tree, "bsp", **dict(inp, p=p))["J"]
    c = gidsym.jacobian(tree, "bsp", backend="c", **dict(inp, p=p))["J"]
    ok = np.delete(np.arange(9), 4)
    assert _close(c[ok], vm[ok]) and np.isnan(c[4]).any() and not np.isnan(c[ok]).any()
    assert np.array_equal(np.isnan(c[4]), np.isnan(vm[4]))
    chain = gidsym.lower_limb()
    inp = batch_inputs(smooth_motion(chain, 11, rng))
    a, b = gidsym.regressor(chain, backend="c", **inp), gidsym.regressor(chain, **inp)
    assert _close(a["Y"], b["Y"]) and _close(a["W_loads"], b["W_loads"])
    big = batch_inputs(smooth_motion(chain, 2100, rng))
    one = gidsym.regressor(chain, backend="c", **big)
    two = gidsym.regressor(chain, backend="c", threads=2, **big)
    assert _last_threads(f"{chain.name}_regressor") == 2
    assert np.array_equal(one["Y"], two["Y"]) and np.array_equal(one["W_loads"], two["W_loads"])
    a = gidsym.propagate(chain, std={"mass": "10%", "cop": 0.01}, backend="c", **inp)
    b = gidsym.propagate(chain, std={"mass": "10%", "cop": 0.01}, **inp)
    assert _close(a["M_std"], b["M_std"]) and _close(a["M"], b["M"]) and _close(a["F"], b["F"])


def test_header_documents_the_layout(rng):
    chain = gidsym.lower_limb()
    cols = dv.columns(chain, "bsp")
    f = dv.jacobian_function(chain, "bsp")
    lib = c_derivatives.compiled(f, chain, dv.jacobian_description(chain, cols, "quaternion", "lean"))
    header = (lib.folder / "lower_limb_jac_bsp_c.h").read_text()
    text = " ".join(line.strip(" */") for line in header.splitlines())
    assert "row 6i+a is F_i[a], row 6i+3+a is M_i[a]" in text
    assert "foot.mass foot.com.x foot.com.y foot.com.z foot.inertia.xx" in text
    assert "change of I_xy moves both I[0][1] and I[1][0]" in text
    assert "compressed-column order" in text and f"J             18x30       {f.nnz_out('J')}" in header
    assert lib.opt_level == c_derivatives.opt_level_for(lib.operations) == 3


def test_optimisation_level_by_size():
    assert [c_derivatives.opt_level_for(n) for n in (1000, 15_000, 15_001, 30_000, 30_001, 10**6)] == [3, 3, 2, 2, 1, 1]


def test_repeated_calls_do_not_reserialise_the_function(rng, monkeypatch):
    """A cached jacobian(backend="c") call must not serialise the (large) function again to
    find its library: the hash is memoised per Function object."""
    chain = gidsym.lower_limb()
    inp = batch_inputs(smooth_motion(chain, 3, rng))
    first = gidsym.jacobian(chain, "gravity", backend="c", **inp)["J"]
    calls = []
    real = casadi_c.source_hash
    monkeypatch.setattr(casadi_c, "source_hash", lambda fs: calls.append(fs) or real(fs))
    again = gidsym.jacobian(chain, "gravity", backend="c", **inp)["J"]
    assert calls == [] and np.array_equal(first, again)
