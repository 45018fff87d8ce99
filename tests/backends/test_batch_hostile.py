"""Hostile batch inputs (issue 10): odd array types are refused with the input's name, huge
values give IEEE results without warnings on every backend, the CasADi backend evaluates in
chunks with bitwise the same results."""

import warnings

import numpy as np
import pytest

import gidsym
from gidsym import InputError
from gidsym.backends import casadi_batch
from gidsym.reference.cases import batch_inputs, random_chain, smooth_motion


@pytest.fixture
def setup(rng):
    chain = random_chain(3, rng)
    return chain, batch_inputs(smooth_motion(chain, 10, rng))


def _odd(p):
    """Variants of the input ``p`` (T, n, 3) that numpy would silently convert to float."""
    return {
        "complex": (p.astype(complex), "expected a float array, got dtype complex128"),
        "complex items": ([row.astype(complex) for row in p], "expected a float array, got an item of dtype complex128"),
        "object": (p.astype(object), "expected a float array, got dtype object"),
        "bool": (p > 0, "expected a float array, got dtype bool"),
        "bool items": ([row > 0 if t == 0 else row for t, row in enumerate(p)], "got an item of dtype bool"),
        "python bool": ([[[True, 0.0, 0.0]] * p.shape[1]] + p[1:].tolist(), "got the item True"),
        "strings": (p.astype(str), "expected a float array, got dtype <U"),
        "masked": (np.ma.masked_array(p, mask=p > 0), "masked arrays are not accepted"),
        "masked, no mask": (np.ma.masked_array(p), "masked arrays are not accepted"),
        "masked items": ([np.ma.masked_array(row) for row in p], "masked arrays are not accepted"),
        "ragged": ([p[0], p[1, :2]] + list(p[2:]), "input 'p': expected"),
    }


@pytest.mark.parametrize("backend", ["numpy", "casadi"])
@pytest.mark.parametrize("kind", list(_odd(np.zeros((2, 3, 3)))))
def test_odd_array_types_are_refused(setup, backend, kind):
    chain, inp = setup
    value, message = _odd(inp["p"])[kind]
    with pytest.raises(InputError, match="input 'p': ") as e:
        gidsym.evaluate(chain, backend, **dict(inp, p=value))
    assert message in str(e.value) and "\n" not in str(e.value)


@pytest.mark.parametrize("name, value, message", [
    ("mass", np.array([1.0, 2.0, 3.0], dtype=complex), "input 'mass': expected a float array, got dtype complex128"),
    ("mass", [1.0, 2.0 + 0j, 3.0], "input 'mass': expected real numbers, got the item (2+0j)"),
    ("mass", np.ma.masked_array([1.0, 2.0, 3.0], mask=[0, 1, 0]), "input 'mass': masked arrays are not accepted"),
    ("mass", [True, 1.0, 1.0], "input 'mass': expected real numbers, got the item True"),
    ("com", np.zeros((3, 3), dtype=complex), "input 'com': expected a float array, got dtype complex128"),
    ("inertia", np.ma.masked_array(np.stack([np.eye(3)] * 3)), "input 'inertia': masked arrays are not accepted"),
    ("inertia", np.stack([np.eye(3)] * 3).astype(object), "input 'inertia': expected a float array, got dtype object"),
    ("gravity", np.array([0, -9.81, 0], dtype=complex), "input 'gravity': expected a float array, got dtype complex128"),
    ("gravity", [0, -9.81, "0"], "input 'gravity': expected real numbers, got the item '0'"),
    ("gravity", [False, -9.81, 0], "input 'gravity': expected real numbers, got the item False"),
])
def test_odd_constant_inputs_are_refused(setup, name, value, message):
    chain, inp = setup
    with pytest.raises(InputError) as e:
        gidsym.evaluate(chain, **dict(inp, **{name: value}))
    assert message in str(e.value) and "\n" not in str(e.value)


def test_plain_lists_and_integer_arrays_are_accepted(setup):
    chain, inp = setup
    ref = gidsym.evaluate(chain, **inp)
    listed = dict(inp, p=inp["p"].tolist(), gravity=[0, -9.81, 0], mass=np.array([1, 2, 3]))
    r = gidsym.evaluate(chain, **listed)
    assert np.array_equal(gidsym.evaluate(chain, **dict(inp, gravity=np.array([0, -9.81, 0]),
                                                        mass=np.array([1.0, 2.0, 3.0])))["M"], r["M"])
    assert ref["M"].shape == r["M"].shape


@pytest.mark.parametrize("backend", ["numpy", "casadi", "c"])
def test_huge_inputs_give_ieee_results_without_warnings(setup, backend):
    """1e300 in the positions, accelerations and loads overflows to inf/NaN in the frames where it
    is given, silently on every backend (the numpy one warned; pytest turns warnings into errors)."""
    chain, inp = setup
    big = {k: v.copy() if isinstance(v, np.ndarray) else v for k, v in inp.items()}
    big["p"][3:6] = 1e300
    big["pddot"][4] = -1e300
    big["grf_ground"][5] = 1e300
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = gidsym.evaluate(chain, backend, **big)
    ok = [t for t in range(10) if t not in (3, 4, 5)]
    ref = gidsym.evaluate(chain, "numpy", **inp)
    assert np.allclose(r["M"][ok], ref["M"][ok], rtol=1e-9, atol=1e-9)
    assert not np.all(np.isfinite(r["M"][3:6]))


def test_huge_quaternions_are_refused_without_warnings(setup):
    chain, inp = setup
    q = inp["q"].copy()
    q[2, 1] = 1e300
    for backend in ("numpy", "casadi"):
        # |(1e300, 1e300, 1e300, 1e300)| = 2e300, computed without overflow (was: inf)
        with pytest.raises(InputError, match=r"input 'q', segment 's1', frame 2: quaternion norm 2e\+300;"):
            gidsym.evaluate(chain, backend, **dict(inp, q=q))


@pytest.mark.parametrize("entry, scs", [("quaternion", False), ("quaternion", True), ("motion", False)])
def test_casadi_chunks_are_bitwise_the_single_map(setup, monkeypatch, rng, entry, scs):
    """10 frames in chunks of 3 (3, 3, 3, 1) and of 1 equal one map over all frames, bitwise."""
    chain, inp = setup
    if entry == "motion":
        inp = {k: v for k, v in inp.items() if k not in ("pddot", "qdot", "qddot")}
        inp.update({k: rng.normal(size=(10, chain.n, 3)) for k in ("omega", "alpha", "acom")})
    monkeypatch.setattr(casadi_batch, "CHUNK_FRAMES", 10**9)
    whole = gidsym.evaluate(chain, "casadi", entry=entry, scs=scs, **inp)
    for chunk in (3, 1):
        monkeypatch.setattr(casadi_batch, "CHUNK_FRAMES", chunk)
        parts = gidsym.evaluate(chain, "casadi", entry=entry, scs=scs, **inp)
        assert parts.keys() == whole.keys()
        for k in whole:
            assert parts[k].shape == whole[k].shape and parts[k].tobytes() == whole[k].tobytes(), (chunk, k)
