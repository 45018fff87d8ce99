"""The sympy build: same numbers as CasADi, and LaTeX of one segment's equations."""

import numpy as np
import pytest

sympy = pytest.importorskip("sympy")

import gidsym  # noqa: E402  (after the skip: the backend imports sympy)
from gidsym.backends import sympy_model  # noqa: E402
from gidsym.backends.batch import prepare  # noqa: E402
from gidsym.backends.casadi_batch import slot_args  # noqa: E402
from gidsym.reference.cases import batch_inputs, random_chain, random_tree, smooth_motion  # noqa: E402


@pytest.mark.parametrize("make", [lambda r: random_chain(2, r), random_tree], ids=["chain2", "tree7"])
def test_sympy_equals_casadi(rng, make):
    chain = make(rng)
    inp = batch_inputs(smooth_motion(chain, 1, rng))
    args = slot_args(prepare(chain, inp))
    res = gidsym.build(chain).function()(**args)
    sym, w = sympy_model.wrenches(chain)
    subs = {}
    for name, cols in sym.items():
        vals = np.asarray(args[name], float).reshape(len(cols[0]), len(cols), order="F") if name in args else None
        for c, col in enumerate(cols):
            for r, s in enumerate(col):
                subs[s] = float(vals[r, c])
    for i, (F, M) in enumerate(w):
        for k in range(3):
            assert float(F[k].xreplace(subs)) == pytest.approx(float(res["F"][k, i]), rel=1e-12, abs=1e-9)
            assert float(M[k].xreplace(subs)) == pytest.approx(float(res["M"][k, i]), rel=1e-12, abs=1e-9)


def test_latex_of_a_segment():
    tex = sympy_model.latex(gidsym.lower_limb(), "foot")
    assert tex.startswith("\\begin{aligned}") and "F_{1,x} &=" in tex and "M_{1,z} &=" in tex
    assert r"\ddot{q}_{1,s}" in tex and "m_{1}" in tex
    with pytest.raises(gidsym.ChainError, match="unknown segment 'toe'"):
        sympy_model.latex(gidsym.lower_limb(), "toe")
