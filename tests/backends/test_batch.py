"""Bad batch inputs: one clear error each."""

import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import batch_inputs, random_chain, smooth_motion
from gidsym import InputError


@pytest.fixture
def setup(rng):
    chain = random_chain(3, rng)
    return chain, batch_inputs(smooth_motion(chain, 5, rng))


def _raise(chain, inputs, match, backend="numpy"):
    with pytest.raises(InputError, match=match):
        gidsym.evaluate(chain, backend, **inputs)


def test_ground_aliases(setup):
    chain, inp = setup
    short = dict(inp)
    for k in ("cop", "grf", "grm"):
        short[k] = short.pop(f"{k}_ground")
    assert np.array_equal(gidsym.evaluate(chain, **short)["M"], gidsym.evaluate(chain, **inp)["M"])
    short["cop_ground"] = short["cop"]
    _raise(chain, short, "given twice")


@pytest.mark.parametrize("backend", ["numpy", "casadi"])
def test_shape_errors(setup, backend):
    chain, inp = setup
    _raise(chain, dict(inp, p=inp["p"][:, :2]), r"input 'p': expected shape \(T, 3, 3\)", backend)
    _raise(chain, dict(inp, q=inp["q"][..., :3]), r"input 'q': expected shape \(T, 3, 4\)", backend)
    _raise(chain, dict(inp, cop_ground=inp["cop_ground"][:4]), "has 4 frames", backend)
    _raise(chain, dict(inp, gravity=[0, -9.81]), "input 'gravity': expected 3 finite numbers", backend)
    _raise(chain, dict(inp, mass=np.ones(2)), r"input 'mass': expected shape \(3,\)", backend)
    _raise(chain, dict(inp, inertia=np.ones((3, 3))), r"input 'inertia': expected shape \(3, 3, 3\)", backend)
    _raise(chain, dict(inp, p=inp["p"].astype(str)), "expected a float array", backend)
    _raise(chain, dict(inp, p=inp["p"][:0], pddot=inp["pddot"][:0], q=inp["q"][:0], qdot=inp["qdot"][:0],
                       qddot=inp["qddot"][:0], cop_ground=inp["cop_ground"][:0], grf_ground=inp["grf_ground"][:0],
                       grm_ground=inp["grm_ground"][:0]), "no frames", backend)


def test_name_errors(setup):
    chain, inp = setup
    _raise(chain, {k: v for k, v in inp.items() if k != "qddot"}, r"missing input\(s\) \['qddot'\]")
    _raise(chain, dict(inp, cop_plate=inp["cop_ground"]), r"unknown input\(s\) \['cop_plate'\]")
    tree = gidsym.full_body()
    with pytest.raises(InputError, match="has no load named 'ground' .*plate_r, plate_l"):
        gidsym.evaluate(tree, cop=inp["cop_ground"])


def test_non_unit_quaternion(setup):
    chain, inp = setup
    q = inp["q"].copy()
    q[2, 1] *= 1 + 1e-5
    _raise(chain, dict(inp, q=q), r"input 'q', segment 's1', frame 2: quaternion norm 1\.00001")
    q = inp["q"].copy()
    q[2, 1] *= 1 + 1e-8  # within the stated tolerance: accepted
    gidsym.evaluate(chain, **dict(inp, q=q))


def test_bad_bsp_overrides(setup):
    chain, inp = setup
    I = np.stack([np.eye(3)] * 3)
    I[1, 0, 1] = 0.5
    _raise(chain, dict(inp, inertia=I), "input 'inertia', segment 's1': the tensor is not symmetric")
    _raise(chain, dict(inp, mass=np.array([1.0, -1.0, 1.0])), "input 'mass', segment 's1'")
    _raise(chain, dict(inp, com=np.full((3, 3), np.nan)), "input 'com', segment 's0': expected finite values")


def test_unknown_backend(setup):
    chain, inp = setup
    with pytest.raises(ValueError, match="backend 'gpu'"):
        gidsym.evaluate(chain, "gpu", **inp)


def test_masked_arrays_and_bad_form(setup):
    chain, inp = setup
    _raise(chain, dict(inp, p=np.ma.masked_invalid(inp["p"])), "masked arrays are not accepted")
    with pytest.raises(ValueError, match="form 'bogus'"):
        gidsym.evaluate(chain, "numpy", entry="quaternion", form="bogus", **inp)


@pytest.mark.parametrize("backend", ["numpy", "casadi"])
def test_swing_phase_nan_cop_with_zero_load(setup, backend):
    """A plate reports NaN CoP without contact: with zero force and moment the frame is computed
    (the load contributes nothing); with a non-zero force a NaN CoP stays missing data."""
    chain, inp = setup
    swing = dict(inp)
    for k in ("cop_ground", "grf_ground", "grm_ground"):
        swing[k] = inp[k].copy()
    swing["grf_ground"][1:3] = 0.0
    swing["grm_ground"][1:3] = 0.0
    no_load = dict(swing)
    swing["cop_ground"][1:3] = np.nan
    swing["cop_ground"][4] = np.nan  # force present: missing data
    r = gidsym.evaluate(chain, backend, **swing)
    ref = gidsym.evaluate(chain, backend, **no_load)
    assert np.allclose(r["M"][1:3], ref["M"][1:3], rtol=1e-14, atol=1e-12)
    assert np.isnan(r["M"][4]).all() and not np.isnan(r["M"][[0, 1, 2, 3]]).any()
    assert np.isnan(swing["cop_ground"][1]).all()  # the caller's array is not modified
