"""``threads=``: every public entry point that takes it checks it with the one helper
(gidsym.backends.batch.check_threads) on every backend, the same InputError (a ValueError)
and message; the numpy and CasADi backends accept every valid value and give the same result."""

import numpy as np
import pytest

import gidsym
from gidsym.backends.batch import check_threads
from gidsym.codegen import folder as c_folder
from gidsym.errors import InputError

BAD = [  # (threads, the message it gives)
    (0, "threads 0: expected an integer >= 1"),
    (-1, "threads -1: expected an integer >= 1"),
    (1.5, "threads 1.5: expected an integer >= 1, got float"),
    (True, "threads True: expected an integer >= 1, got bool"),
    ("2", "threads '2': expected an integer >= 1, got str"),
    (None, "threads None: expected an integer >= 1, got NoneType"),
    (np.float64(2.0), "threads np.float64(2.0): expected an integer >= 1, got float64"),
]


def _message(threads, msg):
    """The expected message; NumPy < 2 writes np.float64(2.0) as 2.0."""
    return msg.replace("np.float64(2.0)", repr(threads)) if isinstance(threads, np.floating) else msg


@pytest.fixture(scope="module")
def case():
    chain = gidsym.lower_limb()
    return chain, c_folder.example_inputs(chain, T=3)


def _calls(chain, arrays, backend, threads):
    """Every public entry point taking threads, as (name, thunk) on ``backend``."""
    W = np.zeros((3, 6 * chain.n))
    return [
        ("evaluate", lambda: gidsym.evaluate(chain, backend, threads=threads, **arrays)),
        ("jacobian", lambda: gidsym.jacobian(chain, "bsp", backend, threads=threads, **arrays)),
        ("regressor", lambda: gidsym.regressor(chain, backend, threads=threads, **arrays)),
        ("jvp", lambda: gidsym.jvp(chain, "gravity", np.ones(3), backend=backend, threads=threads, **arrays)),
        ("vjp", lambda: gidsym.vjp(chain, "gravity", W, backend=backend, threads=threads, **arrays)),
        ("value_and_gradient", lambda: gidsym.value_and_gradient(chain, "gravity", W, backend=backend,
                                                                 threads=threads, **arrays)),
        ("propagate", lambda: gidsym.propagate(chain, {"mass": "10%"}, backend=backend, threads=threads, **arrays)),
    ]


@pytest.mark.parametrize("threads,msg", BAD, ids=[repr(t) for t, _ in BAD])
@pytest.mark.parametrize("backend", ["numpy", "casadi", "c"])
def test_bad_threads_is_the_same_error_on_every_backend(case, backend, threads, msg):
    """The check runs before any compilation, so the C backend's case costs nothing; numpy has
    only evaluate (the derivatives are CasADi or C)."""
    chain, arrays = case
    calls = _calls(chain, arrays, backend, threads)
    if backend == "numpy":
        calls = calls[:1]
    for name, call in calls:
        with pytest.raises(InputError) as e:
            call()
        assert str(e.value) == _message(threads, msg), (name, backend)
        assert isinstance(e.value, ValueError)


@pytest.mark.parametrize("threads,msg", BAD, ids=[repr(t) for t, _ in BAD])
def test_check_threads_is_the_compiled_solver_check(threads, msg):
    """The compiled solver's own entry points (call, bind) raise the same error as the helper."""
    with pytest.raises(InputError) as helper:
        check_threads(threads)
    assert str(helper.value) == _message(threads, msg)
    chain = gidsym.Chain([gidsym.Segment("a", mass=2.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)], name="one")
    solver = gidsym.compile(chain)
    arrays = c_folder.example_inputs(chain, T=2)
    for call in (lambda: solver(threads=threads, **arrays), lambda: solver.bind(threads=threads, **arrays)):
        with pytest.raises(InputError) as e:
            call()
        assert str(e.value) == str(helper.value)


def test_good_threads_accepted_and_ignored_on_casadi(case):
    """A NumPy integer and a count above T are valid; the CasADi backend's results do not
    depend on them (it runs on one thread): equal bit for bit."""
    chain, arrays = case
    assert check_threads(np.int64(3)) == 3 and type(check_threads(np.int32(2))) is int
    one = gidsym.evaluate(chain, "casadi", **arrays)
    J1 = gidsym.jacobian(chain, "bsp", **arrays)["J"]
    for threads in (np.int64(2), 64):
        many = gidsym.evaluate(chain, "casadi", threads=threads, **arrays)
        assert all(np.array_equal(one[k], many[k]) for k in one)
        assert np.array_equal(gidsym.jacobian(chain, "bsp", threads=threads, **arrays)["J"], J1)
