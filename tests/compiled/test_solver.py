"""The compiled solver (gidsym.compile) against the numpy reference and CasADi's virtual
machine, its batch interface (bad arrays, NaN frames, threads) and its compiler errors.

One library per chain for the whole module (module-scoped fixtures and the cache)."""

import os
import subprocess
import sys

import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import batch_inputs, random_chain, random_tree, rel_err, smooth_motion
from gidsym import CompilerError, InputError
from gidsym.backends import casadi_batch
from gidsym.backends.batch import prepare

CHAIN_SIZES = (1, 2, 5, 15)


@pytest.fixture(scope="module")
def chains():
    rng = np.random.default_rng(3)
    out = {f"chain{n}": random_chain(n, rng) for n in CHAIN_SIZES}
    out["tree"] = random_tree(rng)
    out["lower_limb"] = gidsym.lower_limb()
    return out


@pytest.fixture(scope="module")
def solvers(chains):
    return {k: gidsym.compile(c) for k, c in chains.items()}


@pytest.fixture(scope="module")
def motions(chains):
    rng = np.random.default_rng(4)
    return {k: batch_inputs(smooth_motion(c, 64, rng)) for k, c in chains.items()}


@pytest.mark.parametrize("key", [f"chain{n}" for n in CHAIN_SIZES] + ["tree"])
def test_compiled_equals_numpy_and_casadi(key, chains, solvers, motions):
    chain, inp = chains[key], motions[key]
    out = solvers[key](scs=True, **inp)
    ref = gidsym.evaluate(chain, "numpy", scs=True, **inp)
    vm = casadi_batch.evaluate(prepare(chain, inp), scs=True)
    for k in ("F", "M", "F_scs", "M_scs"):
        assert out[k].shape == (64, chain.n, 3)
        assert rel_err(out[k], ref[k]) <= 1e-12, k
        # CasADi's recipe: compiled == virtual machine to 15 digits (on the output's scale)
        np.testing.assert_allclose(out[k], vm[k], rtol=0, atol=1e-15 * np.abs(vm[k]).max())
    plain = solvers[key](**inp)
    assert sorted(plain) == ["F", "M"]
    assert np.array_equal(plain["F"], out["F"]) and np.array_equal(plain["M"], out["M"])


def test_evaluate_backend_c_uses_the_solver(chains, motions):
    chain, inp = chains["lower_limb"], batch_inputs(smooth_motion(chains["lower_limb"], 10, np.random.default_rng(5)))
    out = gidsym.evaluate(chain, "c", **inp)
    ref = gidsym.evaluate(chain, "numpy", **inp)
    assert rel_err(out["M"], ref["M"]) <= 1e-12 and rel_err(out["F"], ref["F"]) <= 1e-12


def test_motion_entry(chains):
    """entry='motion' takes omega, alpha (ICS) and acom; checked against the numpy reference."""
    chain = chains["tree"]
    rng = np.random.default_rng(6)
    case = batch_inputs(smooth_motion(chain, 20, rng))
    inp = {k: v for k, v in case.items() if k not in ("pddot", "qdot", "qddot")}
    inp["omega"] = rng.normal(size=(20, chain.n, 3))
    inp["alpha"] = rng.normal(size=(20, chain.n, 3)) * 10
    inp["acom"] = rng.normal(size=(20, chain.n, 3)) * 5
    solver = gidsym.compile(chain, entry="motion")
    out = solver(scs=True, **inp)
    ref = gidsym.evaluate(chain, "numpy", entry="motion", scs=True, **inp)
    for k in out:
        assert rel_err(out[k], ref[k]) <= 1e-12
    with pytest.raises(InputError, match=r"unknown input\(s\) \['pddot', 'qddot', 'qdot'\]"):
        solver(**case)


def test_threads_are_bitwise_identical(chains, solvers):
    chain = chains["chain5"]
    inp = batch_inputs(smooth_motion(chain, 3 * 1024 + 5, np.random.default_rng(7)))
    one = solvers["chain5"](scs=True, **inp)
    for k in (2, 3, 8):
        many = solvers["chain5"](threads=k, scs=True, **inp)
        assert solvers["chain5"].library.last_threads == min(k, 3)
        for name in one:
            assert np.array_equal(one[name], many[name]), (k, name)
    with pytest.raises(ValueError, match="threads"):
        solvers["chain5"](threads=0, **inp)


def test_nan_frames_stay_in_their_frame(chains, solvers, motions):
    chain, inp = chains["tree"], dict(motions["tree"])
    for name, t in (("q", 3), ("pddot", 10), ("grf_hand", 20), ("p", 30)):
        a = np.array(inp[name], dtype=float)
        a[t] = np.nan
        inp[name] = a
    out = solvers["tree"](scs=True, **inp)
    ref = gidsym.evaluate(chain, "numpy", scs=True, **inp)
    bad = [3, 10, 20, 30]
    good = np.setdiff1d(np.arange(64), bad)
    for k in out:
        assert np.array_equal(np.isnan(out[k]), np.isnan(ref[k])), k  # the same entries are NaN
        assert np.all(np.isfinite(out[k][good]))
        assert rel_err(out[k][good], ref[k][good]) <= 1e-12
    for t in bad:  # F does not depend on p (frame 30): M always does
        assert np.any(np.isnan(out["M"][t])) and np.any(np.isnan(out["M_scs"][t]))


def test_non_contiguous_and_integer_inputs(chains, solvers, motions):
    chain, inp = chains["chain2"], motions["chain2"]
    ref = solvers["chain2"](**inp)
    odd = dict(inp)
    odd["p"] = np.asfortranarray(inp["p"])
    odd["pddot"] = np.repeat(inp["pddot"], 2, axis=0)[::2]  # a strided view
    odd["gravity"] = [0, 0, -9]  # integers
    out = solvers["chain2"](**odd)
    ref2 = gidsym.evaluate(chain, "numpy", **odd)
    assert rel_err(out["M"], ref2["M"]) <= 1e-12
    assert np.array_equal(solvers["chain2"](**dict(odd, gravity=inp["gravity"]))["M"], ref["M"])


def test_bad_arrays_raise_one_clear_error(chains, solvers, motions):
    solver, inp = solvers["chain5"], motions["chain5"]
    with pytest.raises(InputError, match=r"input 'p': expected shape \(T, 5, 3\)"):
        solver(**dict(inp, p=inp["p"][:, :4]))
    with pytest.raises(InputError, match="expected a float array"):
        solver(**dict(inp, q=inp["q"].astype(str)))
    with pytest.raises(InputError, match=r"missing input\(s\) \['qddot'\]"):
        solver(**{k: v for k, v in inp.items() if k != "qddot"})
    with pytest.raises(InputError, match=r"unknown input\(s\) \['omega'\]"):
        solver(**dict(inp, omega=inp["p"]))
    with pytest.raises(InputError, match="has 3 frames"):
        solver(**dict(inp, grf_ground=inp["grf_ground"][:3]))


def test_quaternion_errors_match_the_batch_interface(chains, solvers, motions):
    chain = chains["chain5"]
    inp = batch_inputs(smooth_motion(chain, 2100, np.random.default_rng(12)))  # > 2048: two threads
    for bad in ((40, 1500), (1500, 2000)):  # first bad frame in either thread's block
        q = inp["q"].copy()
        q[bad[0], 3] *= 1 + 1e-5
        q[bad[1], 1] *= 1 - 1e-4
        with pytest.raises(InputError) as c_err:
            solvers["chain5"](threads=2, **dict(inp, q=q))
        assert solvers["chain5"].library.last_threads == 2
        with pytest.raises(InputError) as np_err:
            gidsym.evaluate(chain, "numpy", **dict(inp, q=q))
        assert str(c_err.value) == str(np_err.value)
        assert f"segment 's3', frame {bad[0]}" in str(c_err.value)
    inp = motions["chain5"]
    q = inp["q"].copy()
    q[40, 3] *= 1 + 1e-8  # within the tolerance: accepted
    solvers["chain5"](**dict(inp, q=q))


def test_bsp_overrides(chains, solvers, motions):
    chain, inp = chains["chain2"], motions["chain2"]
    b = chain.bsp_arrays()
    over = dict(inp, mass=b["mass"] * 2, com=b["com"] * 0.5, inertia=b["inertia"] * 3)
    out = solvers["chain2"](**over)
    ref = gidsym.evaluate(chain, "numpy", **over)
    assert rel_err(out["M"], ref["M"]) <= 1e-12
    assert not np.allclose(out["M"], solvers["chain2"](**inp)["M"])


def test_free_bsp_chain(tmp_path):
    chain = gidsym.Chain([gidsym.Segment("a", mass="free", com=(0, -0.1, 0), inertia=np.eye(3) * 0.01),
                          gidsym.Segment("b", mass=2.0, com="free", inertia=np.eye(3) * 0.02)], name="freeleg")
    inp = batch_inputs(smooth_motion(chain, 8, np.random.default_rng(8)))
    solver = gidsym.compile(chain, cache_dir=tmp_path)
    with pytest.raises(InputError, match="declared free"):
        solver(**inp)
    over = dict(inp, mass=np.array([1.5, 2.0]), com=np.array([[0, -0.1, 0], [0.01, -0.2, 0.0]]))
    assert rel_err(solver(**over)["M"], gidsym.evaluate(chain, "numpy", **over)["M"]) <= 1e-12


def test_compile_is_cached_in_process_and_on_disk(chains, tmp_path):
    chain = chains["chain1"]
    a = gidsym.compile(chain, cache_dir=tmp_path)
    assert not a.library.built.cached
    assert gidsym.compile(chain, cache_dir=tmp_path) is a
    # a fresh process would find the recipe: simulate it by forgetting the in-process memo
    from gidsym.compiled import solver as c_solver

    c_solver._SOLVERS.clear()
    b = gidsym.compile(chain, cache_dir=tmp_path)
    assert b is not a and b.library.path == a.library.path
    other = gidsym.Chain([gidsym.Segment("s0", mass=9.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)], name="random1")
    c = gidsym.compile(other, cache_dir=tmp_path)
    assert c.library.path != a.library.path  # a changed chain rebuilds


_REUSE = """
import sys, numpy as np, gidsym
chain = gidsym.Chain([gidsym.Segment("s0", mass=3.0, com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)], name="heal")
s = gidsym.compile(chain, cache_dir=sys.argv[1])
inp = dict(p=np.zeros((1, 1, 3)), pddot=np.ones((1, 1, 3)), q=np.array([[[1.0, 0, 0, 0]]]), qdot=np.zeros((1, 1, 4)),
           qddot=np.zeros((1, 1, 4)), gravity=(0, 0, -10.0), cop_ground=np.zeros((1, 3)), grf_ground=np.zeros((1, 3)),
           grm_ground=np.zeros((1, 3)))
F = s(**inp)["F"]
assert np.allclose(F, [[[3.0, 3.0, 33.0]]]), F
print(s.library.path, s.library.built.cached)
"""


def test_compile_repairs_a_broken_cache(tmp_path):
    script = tmp_path / "heal.py"
    script.write_text(_REUSE)
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))

    def fresh_process():
        res = subprocess.run([sys.executable, str(script), str(tmp_path / "cache")], capture_output=True, text=True,
                             env=env, timeout=300)
        assert res.returncode == 0, res.stderr
        path, cached = res.stdout.split()
        return path, cached == "True"

    path, _ = fresh_process()
    assert fresh_process() == (path, True)
    os.remove(path)  # the cache folder lost its library
    assert fresh_process() == (path, False)
    with open(path, "wb") as fh:  # present but does not load: a cache miss, rebuilt once
        fh.write(b"\x7fELF truncated")
    assert fresh_process() == (path, False)
    assert fresh_process() == (path, True)


def test_missing_compiler(chains, tmp_path, monkeypatch):
    monkeypatch.setenv("CC", "/nonexistent/cc")
    with pytest.raises(CompilerError, match=r"C compiler '/nonexistent/cc' not found.*install"):
        gidsym.compile(chains["chain1"], cache_dir=tmp_path)
    with pytest.raises(CompilerError):
        gidsym.evaluate(chains["chain1"], "c", **batch_inputs(smooth_motion(chains["chain1"], 2, np.random.default_rng(0))))


def test_out_arrays_are_written_in_place(chains, solvers, motions):
    solver, inp, n = solvers["chain2"], motions["chain2"], chains["chain2"].n
    ref = solver(scs=True, **inp)
    F, Ms = np.full((64, n, 3), np.nan), np.full((64, n, 3), np.nan)
    res = solver(scs=True, out={"F": F, "M_scs": Ms}, **inp)
    assert res["F"] is F and res["M_scs"] is Ms
    for k in ref:
        assert np.array_equal(res[k], ref[k])
    with pytest.raises(InputError, match=r"out\['M'\]: expected a writeable C-contiguous float64 array of shape \(64, 2, 3\)"):
        solver(out={"M": np.empty((64, 3, 2))}, **inp)
    with pytest.raises(InputError, match=r"out: unknown output\(s\) \['F_scs'\]"):
        solver(out={"F_scs": F}, **inp)


def test_casadi_recipe_external_and_symbol_prefix(chains, solvers, motions):
    """CasADi's check_codegen: the library loads with casadi.external, gives the virtual
    machine's results to 15 digits, and every symbol it exports carries the prefix."""
    import shutil
    import subprocess

    import casadi as ca

    chain, solver = chains["tree"], solvers["tree"]
    f = gidsym.build(chain).function(name=solver.name)
    ext = ca.external(solver.name, str(solver.library.path))
    args = casadi_batch.slot_args(prepare(chain, {k: (v[:1] if k != "gravity" else v) for k, v in motions["tree"].items()}))
    for a, b in zip(ext.call(args).values(), f.call(args).values()):
        a, b = np.array(a), np.array(b)
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-15 * np.abs(b).max())
    if shutil.which("nm") is None:
        pytest.fail("nm (binutils) is needed to list the library's symbols")
    out = subprocess.run(["nm", "-D", "--defined-only", str(solver.library.path)], capture_output=True, text=True, check=True)
    symbols = [line.split()[-1] for line in out.stdout.splitlines() if line.split()[-2] in "TDRB"]
    assert symbols and all(s.startswith(solver.name) for s in symbols), [s for s in symbols if not s.startswith(solver.name)]


def test_evaluate_c_honours_form(rng):
    """evaluate(backend="c", form="paper") builds the paper-form solver (same numbers to
    rounding, a different operation sequence: not bitwise the lean one on random inputs)."""
    from gidsym.reference.cases import batch_inputs, random_chain, rel_err, smooth_motion

    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 50, rng))
    lean = gidsym.evaluate(chain, "c", form="lean", **inp)
    paper = gidsym.evaluate(chain, "c", form="paper", **inp)
    ref = gidsym.evaluate(chain, "numpy", form="paper", **inp)
    assert rel_err(paper["M"], ref["M"]) < 1e-12
    assert not np.array_equal(paper["M"], lean["M"])


def test_aliased_outputs_are_refused(chains, solvers, motions):
    """issue 10 item 7: an output array shared by two outputs, overlapping views, or an output
    that is (or overlaps) an input gave wrong results silently; now an InputError naming both."""
    solver, inp, n = solvers["chain2"], motions["chain2"], chains["chain2"].n
    ref = solver(scs=True, **inp)
    A = np.empty((64, n, 3))
    with pytest.raises(InputError, match=r"out\['M'\] and out\['F'\] share memory"):
        solver(out={"F": A, "M": A}, **inp)
    big = np.empty((65, n, 3))  # two views one frame apart
    with pytest.raises(InputError, match=r"out\['M'\] and out\['F'\] share memory"):
        solver(out={"F": big[:64], "M": big[1:]}, **inp)
    with pytest.raises(InputError, match=r"out\['F_scs'\] and out\['M'\] share memory"):
        solver(scs=True, out={"M": big[:64], "F_scs": big[1:]}, **inp)
    p = inp["p"].copy()
    with pytest.raises(InputError, match=r"out\['F'\] shares memory with input 'p'"):
        solver(out={"F": p}, **dict(inp, p=p))
    both = np.concatenate([inp["pddot"], np.empty((64, n, 3))], axis=0)  # an output right after an input
    with pytest.raises(InputError, match=r"out\['M'\] shares memory with input 'pddot'"):
        solver(out={"M": both[32:96]}, **dict(inp, pddot=both[:64]))
    # disjoint halves of one buffer are fine, and give the same bits
    buf = np.empty((2, 64, n, 3))
    res = solver(scs=True, out={"F": buf[0], "M": buf[1]}, **inp)
    assert np.array_equal(res["F"], ref["F"]) and np.array_equal(res["M"], ref["M"])


def _misaligned(a):
    """A copy of ``a`` whose data starts 1 byte past an 8-byte boundary (read-only, as
    np.frombuffer on bytes gives it), and a writeable misaligned array of the same shape."""
    a = np.ascontiguousarray(a, dtype=np.float64)
    raw = b"\0" + a.tobytes()
    out = np.frombuffer(raw, dtype=np.float64, offset=1).reshape(a.shape)
    assert not out.flags.aligned
    return out


def test_misaligned_inputs_and_outputs_give_the_aligned_bits(chains, solvers, motions, monkeypatch):
    """issue 10 item 21: misaligned float64 inputs were passed zero-copy to the SIMD lanes
    (a misaligned load, UBSan); now they are copied, and a misaligned out= array is filled
    through an aligned buffer. Results equal the aligned call bitwise (x86-64 tolerates the
    misaligned loads: the pointers reaching C are checked too)."""
    seen = []
    for key in ("chain5", "lower_limb"):
        lib = solvers[key].library
        real = lib.call_arrays

        def spy(fname, T, inputs, outputs, *args, _real=real, **kw):
            seen.append([a.ctypes.data % 8 for a in list(inputs) + list(outputs) if a is not None])
            return _real(fname, T, inputs, outputs, *args, **kw)

        monkeypatch.setattr(lib, "call_arrays", spy)
    for key in ("chain5", "lower_limb"):
        solver, inp, n = solvers[key], motions[key], chains[key].n
        ref = solver(scs=True, **inp)
        mis = {k: _misaligned(v) if isinstance(v, np.ndarray) and v.dtype == np.float64 else v for k, v in inp.items()}
        res = solver(scs=True, **mis)
        for k in ref:
            assert np.array_equal(res[k], ref[k]), (key, k)
        buf = bytearray(64 * n * 3 * 8 + 1)
        F = np.frombuffer(buf, dtype=np.float64, offset=1, count=64 * n * 3).reshape(64, n, 3)
        assert not F.flags.aligned and F.flags.writeable
        res = solver(out={"F": F}, **mis)
        assert res["F"] is F and np.array_equal(F, ref["F"]) and np.array_equal(res["M"], ref["M"])
    # the aligned reference calls take the fast path (gidsym.compiled.calls, which leaves
    # misaligned data to this validating path): the 4 misaligned calls come here
    assert len(seen) == 4 and all(off == 0 for call in seen for off in call), seen


def test_out_must_be_a_mapping_of_output_names(chains, solvers, motions):
    # a list or one array is not a mapping: the message says what out is (was: AttributeError /
    # numpy's ambiguous truth value), with and without scs; bind has no out and says where its
    # results go
    solver, inp, n = solvers["chain2"], motions["chain2"], chains["chain2"].n
    F, M = np.empty((64, n, 3)), np.empty((64, n, 3))
    for scs, names in ((False, r"\(F, M\)"), (True, r"\(F, M, F_scs, M_scs\)")):
        for out in ([F, M], (F, M), F, "F"):
            with pytest.raises(InputError, match=r"out: expected a mapping of output names " + names):
                solver(scs=scs, out=out, **inp)
    with pytest.raises(InputError, match=r"out: keys \[0\]: expected output names"):
        solver(out={0: F}, **inp)
    with pytest.raises(InputError, match=r"bind: 'out' is not an argument of bind.*call\.out\['F'\]"):
        solver.bind(out={"F": F}, **inp)


def test_a_solver_refuses_pickling_with_how_to_rebuild_it(chains, solvers, motions):
    import pickle

    for obj in (solvers["chain2"], solvers["chain2"].bind(**motions["chain2"])):  # the bound call holds the solver
        with pytest.raises(TypeError, match=r"compiled gidsym solver .* cannot be pickled.*gidsym\.compile\(chain\)"):
            pickle.dumps(obj)


def test_quaternion_norm_in_the_message_does_not_overflow(chains, solvers, motions):
    # |q| of (qs, qx, 1e155, qz) is 1e155 to 16 digits (the other components are ≤ 1); squaring
    # overflows to inf, which the message printed before. Every path gives the same message.
    chain, inp = chains["chain2"], motions["chain2"]
    q = inp["q"].copy()
    q[5, 1, 2] = 1e155
    msgs = []
    for run in (lambda: solvers["chain2"](**dict(inp, q=q)), lambda: gidsym.evaluate(chain, "numpy", **dict(inp, q=q)),
                lambda: solvers["chain2"].bind(**dict(inp, q=q))()):
        with pytest.raises(InputError) as err:
            run()
        msgs.append(str(err.value))
    assert len(set(msgs)) == 1 and "frame 5: quaternion norm 1e+155;" in msgs[0], msgs
    q[5, 1] = [np.inf, 0.0, 0.0, 0.0]  # a real infinity stays inf
    with pytest.raises(InputError, match="quaternion norm inf;"):
        gidsym.evaluate(chain, "numpy", **dict(inp, q=q))
