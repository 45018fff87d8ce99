"""Cheap calls (issue 11 item 2, gidsym.compiled.calls): the plain call's fast path (arrays
already what the C code reads skip the Python validation) and the bound call
``solver.bind(**arrays)``. Both give bitwise the validating path's results, the batch
interface's errors, NaN in the NaN frames only."""

from pathlib import Path

import numpy as np
import pytest

import gidsym
from gidsym import InputError
from gidsym.backends.batch import prepare
from gidsym.compiled import calls
from gidsym.reference.cases import batch_inputs, rel_err, smooth_motion


@pytest.fixture(scope="module")
def setup():
    chain = gidsym.lower_limb()  # a load named "ground": the cop/grf/grm aliases
    solver = gidsym.compile(chain)
    inp = batch_inputs(smooth_motion(chain, 40, np.random.default_rng(11)))
    inp = {k: v if k == "gravity" else np.ascontiguousarray(v, dtype=np.float64) for k, v in inp.items()}
    return chain, solver, inp


def _slow(solver, inp, scs=False):
    """The validating path (gidsym.backends.batch.prepare, then the C drivers)."""
    batch = prepare(solver.chain, inp, entry=solver.entry, check_quaternions=False, place_unloaded_cops=False)
    return solver.evaluate_batch(batch, scs=scs)


@pytest.mark.parametrize("T", [1, 2, 3, 40])
def test_fast_path_is_taken_and_bitwise_the_validating_path(setup, T, monkeypatch):
    chain, solver, inp = setup
    sub = {k: v if k == "gravity" else v[:T] for k, v in inp.items()}
    taken = []  # calls that took a fast path: the C object path, else the Python one
    real, real_call = calls.run, calls.CallSpec.call
    monkeypatch.setattr(calls, "run", lambda *a: taken.append("python") or real(*a))

    def spy(self, *a):
        res = real_call(self, *a)
        if res is not None:
            taken.append("c")
        return res

    monkeypatch.setattr(calls.CallSpec, "call", spy)
    for scs in (False, True):
        fast = solver(scs=scs, **sub)
        ref = _slow(solver, sub, scs)
        assert sorted(fast) == sorted(ref)
        for k in ref:
            assert fast[k].shape == (T, chain.n, 3) and np.array_equal(fast[k], ref[k]), (T, scs, k)
    assert taken == ["c", "c"]
    num = gidsym.evaluate(chain, "numpy", **sub)
    assert rel_err(fast["M"], num["M"]) <= 1e-12
    # the aliases, gravity as a tuple of floats: fast; lists, integers, overrides: the validating path
    alias = {("cop" if k == "cop_ground" else "grf" if k == "grf_ground" else "grm" if k == "grm_ground" else k): v
             for k, v in sub.items()}
    g = tuple(float(x) for x in np.asarray(sub["gravity"]))
    assert np.array_equal(solver(**dict(alias, gravity=g))["M"], fast["M"])
    assert taken == ["c"] * 3
    mis = np.frombuffer(b"\0" + sub["p"].tobytes(), dtype=np.float64, offset=1).reshape(sub["p"].shape)
    slow_variants = [dict(sub, p=mis), dict(sub, p=sub["p"].tolist()),
                     dict(sub, gravity=[int(x) if x == int(x) else x for x in g]),
                     dict(sub, mass=chain.bsp_arrays()["mass"]), dict(sub, q=np.asfortranarray(sub["q"]))]
    for v in slow_variants:
        assert np.array_equal(solver(**v)["M"], fast["M"])
    assert taken == ["c"] * 3
    # what the C object path refuses (it returns -1 and runs nothing) goes through the Python
    # fast path or the validating one, with the same results
    sub_class = sub["p"].view(np.recarray)
    big_endian = sub["q"].astype(">f8")
    strided = np.concatenate([sub["qdot"], sub["qdot"]], axis=2)[..., :4]  # not C-contiguous
    for v in (dict(sub, p=sub_class), dict(sub, q=big_endian), dict(sub, qdot=strided)):
        assert np.array_equal(solver(**v)["M"], fast["M"])
    assert taken == ["c"] * 3


def _spy_paths(monkeypatch):
    """Record which path each plain call takes: "c" (the C object path), "python" (the Python
    fast path), "validating" (gidsym.backends.batch.prepare)."""
    import gidsym.compiled.solver as solver_module

    taken = []
    real_run, real_call, real_prepare = calls.run, calls.CallSpec.call, solver_module.prepare

    def call(self, *a):
        res = real_call(self, *a)
        if res is not None:
            taken.append("c")
        return res

    def prepare_(*a, **kw):
        taken.append("validating")
        return real_prepare(*a, **kw)

    monkeypatch.setattr(calls, "run", lambda *a: taken.append("python") or real_run(*a))
    monkeypatch.setattr(calls.CallSpec, "call", call)
    monkeypatch.setattr(solver_module, "prepare", prepare_)
    return taken


@pytest.mark.parametrize("path", ["c", "python"])
@pytest.mark.parametrize("T", [1, 40])
def test_out_arrays_take_a_fast_path(setup, T, path, monkeypatch):
    """solver(out=..., **arrays) on ready arrays skips the validation (it cost ~210 us a call for
    the lower limb, ~290 us for the full body, more than a fresh call up to ~20000 frames), in C
    (the object path) or, where that steps aside, in Python: the given arrays are written in
    place, bitwise the validating path's results, fresh arrays for the outputs not given; a NaN
    frame stays local; a bad quaternion raises the batch interface's message."""
    chain, solver, inp = setup
    n = chain.n
    sub = {k: v if k == "gravity" else v[:T].copy() for k, v in inp.items()}
    spec = solver._calls()
    if path == "python":
        monkeypatch.setattr(spec, "_run_objects", None)
    elif spec._run_objects is None:
        pytest.fail("the C object path is not available on this build (see test_the_c_object_path_is_available...)")
    cases = ((False, ("F",)), (False, ("F", "M")), (True, ("M", "F_scs")), (True, ("F", "M", "F_scs", "M_scs")))
    refs = [_slow(solver, sub, scs) for scs, _ in cases]
    ref_plain = _slow(solver, sub)
    taken = _spy_paths(monkeypatch)
    for (scs, names), ref in zip(cases, refs):
        out = {k: np.full((T, n, 3), -7.0) for k in names}
        res = solver(scs=scs, out=out, **sub)
        assert sorted(res) == sorted(ref)
        for k in ref:
            assert np.array_equal(res[k], ref[k]), (scs, names, k)
            if k in out:
                assert res[k] is out[k]
    assert taken == [path] * 4
    # a NaN frame: NaN in that frame's outputs only
    nan = dict(sub, p=sub["p"].copy())
    nan["p"][T // 2, 1, 0] = np.nan
    res = solver(out={k: np.zeros((T, n, 3)) for k in ("F", "M")}, **nan)
    bad = np.isnan(res["M"]).any(axis=(1, 2))
    assert bad[T // 2] and bad.sum() == 1
    keep = np.arange(T) != T // 2
    assert np.array_equal(res["F"][keep], ref_plain["F"][keep])
    q = sub["q"].copy()
    q[0, 1] *= 1.01
    with pytest.raises(InputError) as fast_err:
        solver(out={k: np.zeros((T, n, 3)) for k in ("F", "M")}, **dict(sub, q=q))
    assert set(taken) == {path}  # the bad quaternion: the fast path ran, then raised
    with pytest.raises(InputError) as np_err:
        gidsym.evaluate(chain, "numpy", **dict(sub, q=q))
    assert str(fast_err.value) == str(np_err.value)


@pytest.mark.parametrize("path", ["c", "python"])
def test_out_arrays_the_fast_paths_cannot_take_get_the_validating_path(setup, path, monkeypatch):
    """Outputs that overlap each other or an input (gravity too), of another shape, dtype or
    order, read-only, or misaligned, and unknown names: neither fast path runs; the validating
    path's errors, or its results (bitwise)."""
    chain, solver, inp = setup
    n, T = chain.n, 12
    sub = {k: v if k == "gravity" else v[:T].copy() for k, v in inp.items()}
    spec = solver._calls()
    if path == "python":
        monkeypatch.setattr(spec, "_run_objects", None)
    ref = _slow(solver, sub, True)
    taken = _spy_paths(monkeypatch)
    A = np.empty((T, n, 3))
    with pytest.raises(InputError, match=r"out\['M'\] and out\['F'\] share memory"):
        solver(out={"F": A, "M": A}, **sub)
    big = np.empty((T + 1, n, 3))
    with pytest.raises(InputError, match=r"out\['M'\] and out\['F'\] share memory"):
        solver(out={"F": big[:T], "M": big[1:]}, **sub)
    with pytest.raises(InputError, match=r"out\['F_scs'\] and out\['M'\] share memory"):
        solver(scs=True, out={"M": big[:T], "F_scs": big[1:]}, **sub)
    with pytest.raises(InputError, match=r"out\['F'\] shares memory with input 'p'"):
        solver(out={"F": sub["p"]}, **sub)
    both = np.empty(4 * n * T + 3 * n * T)  # an output whose first value is qddot's last
    qddot = both[:4 * n * T].reshape(T, n, 4)
    qddot[...] = sub["qddot"]
    with pytest.raises(InputError, match=r"out\['M'\] shares memory with input 'qddot'"):
        solver(out={"M": both[4 * n * T - 1:][:3 * n * T].reshape(T, n, 3)}, **dict(sub, qddot=qddot))
    g = np.empty(3 * n * T)  # gravity is the output's first three values
    g[:3] = np.asarray(sub["gravity"], dtype=float)
    with pytest.raises(InputError, match=r"out\['F'\] shares memory with input 'gravity'"):
        solver(out={"F": g.reshape(T, n, 3)}, **dict(sub, gravity=g[:3]))
    with pytest.raises(InputError, match=r"out\['M'\]: expected a writeable C-contiguous float64 array of shape"):
        solver(out={"M": np.empty((T, n, 4))}, **sub)
    with pytest.raises(InputError, match=r"out\['M'\]: expected a writeable C-contiguous float64 array of shape"):
        solver(out={"M": np.empty((T + 1, n, 3))}, **sub)
    with pytest.raises(InputError, match=r"out\['M'\]: expected a writeable C-contiguous float64"):
        solver(out={"M": np.empty((T, n, 3), dtype=np.float32)}, **sub)
    with pytest.raises(InputError, match=r"out\['M'\]: expected a writeable C-contiguous float64"):
        solver(out={"M": np.asfortranarray(np.empty((T, n, 3)))}, **sub)
    ro = np.empty((T, n, 3))
    ro.flags.writeable = False
    with pytest.raises(InputError, match=r"out\['F'\]: expected a writeable C-contiguous float64"):
        solver(out={"F": ro}, **sub)
    with pytest.raises(InputError, match=r"out: unknown output\(s\) \['F_scs'\]"):
        solver(out={"F_scs": np.empty((T, n, 3))}, **sub)
    assert "c" not in taken and "python" not in taken
    del taken[:]
    # disjoint halves of one buffer: a fast path; a misaligned output: the validating path,
    # written through an aligned buffer; the same bits
    buf = np.empty((2, T, n, 3))
    F, M = buf[0], buf[1]
    res = solver(scs=True, out={"F": F, "M": M}, **sub)
    assert res["F"] is F and res["M"] is M
    assert all(np.array_equal(res[k], ref[k]) for k in ref)
    assert taken == [path]
    raw = bytearray(8 * 3 * n * T + 1)
    mis = np.frombuffer(raw, dtype=np.float64, offset=1, count=3 * n * T).reshape(T, n, 3)
    assert not mis.flags.aligned and mis.flags.writeable
    res = solver(scs=True, out={"M_scs": mis}, **sub)
    assert res["M_scs"] is mis and all(np.array_equal(res[k], ref[k]) for k in ref)
    assert taken == [path, "validating"]


@pytest.mark.parametrize("path", ["c", "python"])
def test_a_gravity_differing_only_in_the_sign_of_a_zero_is_not_taken_for_the_cached_one(setup, path, monkeypatch):
    """Both fast paths cache gravity given as 3 floats (a tuple or a list); 0.0 == -0.0 (and
    hash alike) but they are different inputs, whose results can differ in the sign of a zero:
    each call gets bitwise the validating path's results for the gravity it passes, whichever
    of the two was cached first, with fresh outputs or out=."""
    chain, solver, _ = setup
    n, T = chain.n, 16
    q = np.tile([1.0, 0.0, 0.0, 0.0], (T, n, 1))
    q[:, 0] = [0.6, -0.8, 0.0, 0.0]  # a static pose, one zero acceleration of sign -
    arrays = {"p": np.zeros((T, n, 3)), "pddot": np.zeros((T, n, 3)), "q": q, "qdot": np.zeros((T, n, 4)),
              "qddot": np.zeros((T, n, 4)), "cop": np.zeros((T, 3)), "grf": np.zeros((T, 3)), "grm": np.zeros((T, 3))}
    arrays["pddot"][:, 0, 2] = -0.0
    plus, minus = (0.0, -9.81, 0.0), (-0.0, -9.81, -0.0)
    assert plus == minus and hash(plus) == hash(minus)  # one key of a dict
    ref = [_slow(solver, dict(arrays, gravity=g)) for g in (plus, minus)]
    assert ref[0]["F"].tobytes() != ref[1]["F"].tobytes()  # the sign of the zero shows in F
    monkeypatch.setattr(solver, "_spec", None)  # a fresh cache of gravities
    spec = solver._calls()
    if path == "python":
        monkeypatch.setattr(spec, "_run_objects", None)
    taken = _spy_paths(monkeypatch)
    for g, want in ((plus, ref[0]), (minus, ref[1]), (list(plus), ref[0]), (list(minus), ref[1]), (minus, ref[1]),
                    (plus, ref[0])):
        for out in (None, {"F": np.empty((T, n, 3))}):
            res = solver(out=out, gravity=g, **arrays)
            assert res["F"].tobytes() == want["F"].tobytes() and res["M"].tobytes() == want["M"].tobytes(), (g, out)
    assert set(taken) == {path}


def test_stream_frames_is_honoured_on_ready_arrays(setup, monkeypatch):
    """STREAM_FRAMES (streaming stores for fresh outputs of long batches) reaches the ready
    arrays' calls: the C object path, which runs without streaming, steps aside from T >=
    STREAM_FRAMES for the Python fast path, which passes the flag; same bits."""
    chain, solver, inp = setup
    ref = _slow(solver, inp)
    taken = _spy_paths(monkeypatch)
    flags = []
    real = solver.library.run_packed
    monkeypatch.setattr(solver.library, "run_packed", lambda block, addr: flags.append(block[3]) or real(block, addr))
    monkeypatch.setattr(calls, "STREAM_FRAMES", 16)
    res = solver(**inp)  # 40 frames
    assert all(np.array_equal(res[k], ref[k]) for k in ref)
    short = {k: v if k == "gravity" else v[:8] for k, v in inp.items()}
    assert np.array_equal(solver(**short)["M"], ref["M"][:8])
    out = {k: np.empty((40, chain.n, 3)) for k in ("F", "M")}
    assert np.array_equal(solver(out=out, **inp)["M"], ref["M"])  # given outputs: no streaming
    assert taken == ["python", "c", "c"] and flags == [1]


def test_the_c_object_path_is_available_and_checks_every_array(setup):
    """On 64-bit CPython with numpy's usual layout the probes succeed and the plain call checks
    its arrays in C (NAME_run_objects): each array not as the C code reads it makes it step aside
    (None), whatever its position."""
    import platform
    import sys

    chain, solver, inp = setup
    if sys.implementation.name != "cpython" or platform.architecture()[0] != "64bit":
        pytest.skip("the object layouts are probed on 64-bit CPython")
    assert calls.LAYOUT is not None and calls.TUPLE_LAYOUT is not None
    spec = solver._calls()
    one = {k: v if k == "gravity" else v[1:2] for k, v in inp.items()}
    got = spec.call(one, 1, False)
    ref = _slow(solver, one)
    assert got is not None and all(np.array_equal(got[k], ref[k]) for k in ref)
    assert sorted(spec.call(one, 2, True)) == ["F", "F_scs", "M", "M_scs"]
    for name in [k for k in one if k != "gravity"]:
        a = one[name]
        for bad in (a.astype(np.float32), np.asfortranarray(np.repeat(a, 2, axis=0))[:1], a.view(np.recarray),
                    a[..., :-1], np.concatenate([a, a]), a[0]):
            assert spec.call(dict(one, **{name: bad}), 1, False) is None, (name, bad.dtype, bad.shape)
    for g in (np.array([0.0, np.nan, -9.81]), np.array([0.0, np.inf, -9.81]), np.zeros(4), np.zeros((1, 3)),
              np.array([0.0, 0.0, -9.81], dtype=np.float32)):
        assert spec.call(dict(one, gravity=g), 1, False) is None, g
    assert spec.call({k: v for k, v in one.items() if k != "p"}, 1, False) is None
    assert spec.call(dict(one, extra=one["p"]), 1, False) is None


def test_fast_path_keeps_the_batch_interface_errors(setup):
    chain, solver, inp = setup
    one = {k: v if k == "gravity" else v[:1] for k, v in inp.items()}
    with pytest.raises(InputError, match=r"input 'p': expected shape \(T, 3, 3\)"):
        solver(**dict(one, p=one["p"][:, :2]))
    with pytest.raises(InputError, match="has 2 frames"):
        solver(**dict(one, pddot=inp["pddot"][:2]))
    with pytest.raises(InputError, match=r"given twice"):
        solver(**dict(one, cop=one["cop_ground"]))
    with pytest.raises(InputError, match="expected 3 finite numbers"):
        solver(**dict(one, gravity=(0.0, float("nan"), 0.0)))
    with pytest.raises(InputError, match="no frames"):
        solver(**{k: v if k == "gravity" else v[:0] for k, v in inp.items()})
    q = one["q"].copy()
    q[0, 1] *= 1.01
    with pytest.raises(InputError) as fast_err:
        solver(**dict(one, q=q))
    with pytest.raises(InputError) as np_err:
        gidsym.evaluate(chain, "numpy", **dict(one, q=q))
    assert str(fast_err.value) == str(np_err.value) and "segment 'shank', frame 0" in str(fast_err.value)


def test_bound_call_in_place_updates_nan_and_quaternions(setup):
    chain, solver, inp = setup
    arrays = {k: v if k == "gravity" else v[:1].copy() for k, v in inp.items()}
    call = solver.bind(scs=True, **arrays)
    out = call()
    assert out is call.out and sorted(out) == ["F", "F_scs", "M", "M_scs"]
    ref = solver(scs=True, **arrays)
    for k in ref:
        assert np.array_equal(out[k], ref[k]), k
    F_first = out["F"].copy()
    for t in (5, 17, 39):  # the user updates the bound arrays in place
        for k, v in arrays.items():
            if k != "gravity":
                v[...] = inp[k][t:t + 1]
        res = call()
        assert res["F"] is call.out["F"]
        ref = solver(scs=True, **{k: v if k == "gravity" else inp[k][t:t + 1] for k, v in arrays.items()})
        for k in ref:
            assert np.array_equal(res[k], ref[k]), (t, k)
    assert not np.array_equal(call.out["F"], F_first)
    arrays["pddot"][0, 2, 0] = np.nan  # NaN: that frame's outputs, as the plain call
    res = call()
    assert np.isnan(res["F"][0, 2]).any() and np.array_equal(res["M"], solver(**arrays)["M"], equal_nan=True)
    arrays["pddot"][...] = inp["pddot"][39:40]
    good = arrays["q"].copy()
    arrays["q"][0, 1] *= 1.01
    with pytest.raises(InputError) as bound_err:
        call()
    with pytest.raises(InputError) as plain_err:
        solver(**arrays)
    assert str(bound_err.value) == str(plain_err.value) and "quaternion norm" in str(bound_err.value)
    arrays["q"][...] = good
    assert np.array_equal(call()["M"], solver(**arrays)["M"])


def test_bound_call_many_frames_threads_and_swing_phase(setup):
    chain, solver, _ = setup
    T = 2 * 1024 + 13
    inp = batch_inputs(smooth_motion(chain, T, np.random.default_rng(12)))
    inp = {k: v if k == "gravity" else np.ascontiguousarray(v, dtype=np.float64) for k, v in inp.items()}
    call = solver.bind(threads=2, **inp)
    inp["cop_ground"][100:200] = np.nan  # a swing phase written after bind
    inp["grf_ground"][100:200] = 0.0
    inp["grm_ground"][100:200] = 0.0
    res = call()
    assert solver.library.last_threads == 2
    ref = gidsym.compile(chain, simd=False)(**inp)  # the whole-chain code, validated
    assert np.array_equal(res["M"], ref["M"]) and np.all(np.isfinite(res["M"]))


def test_bind_contract_errors(setup):
    chain, solver, inp = setup
    arrays = {k: v if k == "gravity" else v[:4].copy() for k, v in inp.items()}
    with pytest.raises(InputError, match=r"bind: input 'q' is an array of dtype float32.*in place"):
        solver.bind(**dict(arrays, q=arrays["q"].astype(np.float32)))
    with pytest.raises(InputError, match=r"bind: input 'p' is an array of dtype float64, not C-contiguous"):
        solver.bind(**dict(arrays, p=np.asfortranarray(arrays["p"])))
    with pytest.raises(InputError, match=r"bind: input 'pddot' is a list"):
        solver.bind(**dict(arrays, pddot=arrays["pddot"].tolist()))
    with pytest.raises(InputError, match="unknown input"):  # the batch interface's checks first
        solver.bind(**dict(arrays, omega=arrays["p"]))
    call = solver.bind(**arrays)
    before = call()["M"].copy()
    bound_gravity = arrays["gravity"]
    arrays["gravity"] = (0.0, -9.81, 0.0) if np.asarray(arrays["gravity"])[1] == 0 else (0.0, 0.0, -9.81)
    # constants are taken at bind time: not seen
    assert np.array_equal(call()["M"], before)
    # a shape set in place keeps the bytes in C order: the call reads the same values, and sees
    # values written through the new shape
    p = arrays["p"]
    p.shape = (4, 9)
    assert np.array_equal(call()["M"], before)
    p[2, 4] += 0.01
    fresh = solver(**dict(arrays, p=p.reshape(4, 3, 3).copy(), gravity=bound_gravity))["M"]
    assert not np.array_equal(fresh, before) and np.array_equal(call()["M"], fresh)


def _four(inp):
    return {k: v if k == "gravity" else v[:4].copy() for k, v in inp.items()}


@pytest.mark.parametrize("dtype", [np.int64, ">f8"])
def test_bound_call_detects_a_dtype_changed_in_place(setup, dtype):
    """The same shape and memory read as another type: refused, never read as float64."""
    chain, solver, inp = setup
    arrays = _four(inp)
    call = solver.bind(**arrays)
    arrays["p"].dtype = dtype
    with pytest.raises(InputError, match=r"bound call: input 'p' changed dtype from float64 to .* since bind\(\)"):
        call()


def test_bound_call_keeps_its_outputs(setup):
    """The outputs are the call's own: not removable or replaceable, not resizable (the C code
    writes into them at every call)."""
    chain, solver, inp = setup
    arrays = _four(inp)
    ref = gidsym.evaluate(chain, "numpy", **arrays)
    call = solver.bind(**arrays)
    F = call.out["F"]
    with pytest.raises(TypeError):
        del call.out["F"]  # type: ignore[attr-defined]
    with pytest.raises(TypeError):
        call.out["M"] = np.empty((4, chain.n, 3))  # type: ignore[index]
    with pytest.raises(ValueError):  # referenced by the call: numpy refuses
        F.resize((1, 3, 3))
    del F
    with pytest.raises(ValueError):
        call.out["F"].resize((1, 3, 3))
    out = call()
    assert rel_err(out["M"], ref["M"]) <= 1e-12 and rel_err(out["F"], ref["F"]) <= 1e-12


def test_a_huge_thread_count_is_an_upper_bound_on_every_path(setup):
    """``threads`` is an upper bound (one thread per 1024 frames at most): 2**63 or 10**30 runs as
    the largest useful count on the fast path, the validating path and the bound call alike."""
    chain, solver, inp = setup
    ref = solver(**inp)
    for th in (2**31, 2**63, 10**30):
        out = {"F": np.empty_like(ref["F"])}
        for res in (solver(threads=th, **inp), solver(threads=th, out=out, **inp), solver.bind(threads=th, **inp)()):
            assert np.array_equal(res["F"], ref["F"]) and np.array_equal(res["M"], ref["M"]), th


def test_a_view_claiming_many_frames_gets_the_validating_error(setup):
    """A broadcast view of one frame may claim 2**44 frames at no memory: the C object path
    must not allocate outputs for that many frames before its checks (a MemoryError there
    hid the batch interface's error naming the mismatched input)."""
    chain, solver, inp = setup
    one = {k: v if k == "gravity" else v[:1] for k, v in inp.items()}
    huge = np.broadcast_to(one["q"], (2**44, chain.n, 4))  # outputs of this T: > the 64-bit address space
    assert solver._calls().call(dict(one, q=huge), 1, False) is None
    for scs in (False, True):
        with pytest.raises(InputError, match=rf"input 'q' has {2**44} frames, 'p' has 1"):
            solver(scs=scs, **dict(one, q=huge))


def test_a_truthy_scs_on_the_python_fast_path(setup):
    """``scs`` is taken for its truth value on every path: arrays of a float64 dtype that is
    not numpy's own descriptor object (here with metadata) step aside from the C object path
    to the Python fast path, which looked ``scs`` up as a dict key (KeyError for 2)."""
    chain, solver, inp = setup
    f8 = np.dtype(np.float64, metadata={"unit": "m"})
    meta = {k: v if k == "gravity" else v.astype(f8) for k, v in inp.items()}
    spec = solver._calls()
    assert meta["p"].dtype is not np.dtype(np.float64)
    assert spec.call(meta, 1, True) is None and spec.ready(meta) is not None
    ref = solver(scs=True, **inp)
    for scs in (2, np.True_, "yes"):
        out = solver(scs=scs, **meta)
        assert sorted(out) == sorted(ref) and all(np.array_equal(out[k], ref[k]) for k in ref), scs


def test_a_quaternion_at_the_tolerance_boundary_is_refused_as_numpy_refuses_it(setup):
    """q = (1 - tol, 0, 0, 0), e.g. 0.999999 written with 6 decimals: gidsym.evaluate(numpy)
    refuses it (|0.999999 - 1| is 1.00000000003e-06 > 1e-06 in doubles); the compiled solver
    must too: the C check compared |q|^2 with (1 +- tol)^2, which let it pass, on every path of
    the solver (plain call, bound call, validating path) and in ``library.call``."""
    from gidsym.backends.batch import QUAT_NORM_TOL

    chain, solver, inp = setup
    one = {k: v if k == "gravity" else v[:1].copy() for k, v in inp.items()}
    one["q"][0, 1] = (1.0 - QUAT_NORM_TOL, 0.0, 0.0, 0.0)
    with pytest.raises(InputError) as np_err:
        gidsym.evaluate(chain, "numpy", **one)
    with pytest.raises(InputError) as c_err:
        solver(**one)
    assert str(c_err.value) == str(np_err.value)
    with pytest.raises(InputError, match="frame 0: quaternion norm 0.999999"):
        solver.bind(**one)()
    with pytest.raises(InputError, match="frame 0: quaternion norm 0.999999"):
        solver(**{k: v.tolist() if k == "p" else v for k, v in one.items()})  # the validating path
    # library.call: the C test itself names the frame (no numpy check after it)
    lib = solver.library
    ins = {s.name: np.ascontiguousarray(b) for s, b in zip(solver.signature.inputs, _slots(solver, one))}
    with pytest.raises(InputError, match=r"frame 0: a quaternion is not of unit norm .*; 1 such"):
        lib.call(solver.name, 1, ins, unit_quaternions="q")
    ins["q"] = ins["q"] / np.linalg.norm(ins["q"].reshape(-1, 4), axis=-1).repeat(4).reshape(ins["q"].shape)
    lib.call(solver.name, 1, ins, unit_quaternions="q")  # unit norm: no error


def test_the_vectorised_quaternion_prefilter_flags_every_position(setup, tmp_path):
    """NAME_q_candidates (NAME_lanes.c: four quaternions at a time, then one by one), called
    directly: its SSE2 baseline (in a process with GIDSYM_LANES_ISA=baseline) and, where the CPU
    has it, its AVX2 variant: a quaternion just outside [lo, hi] at every position of the groups
    of four and of the tail is flagged, one just inside, a NaN one or none are not
    (tests.helpers.isa.prefilter_flags). Then through the plain call: a quaternion 2e-6 off unit
    norm in any frame and segment of a 70-frame call (one block of 64 frames, one of 6) is
    refused naming that frame."""
    from tests.helpers.isa import has_avx2, prefilter_flags, run_baseline

    chain, solver, inp = setup
    lib = solver.library
    lo, hi = 0.998 ** 2, 1.002 ** 2
    root = str(Path(__file__).resolve().parents[2])
    script = (f"import ctypes, sys\nsys.path.insert(0, {root!r})\nimport numpy as np\n"
              f"from tests.helpers.isa import prefilter_flags\n"
              f"lib = ctypes.CDLL({str(lib.path)!r})\n"
              f"got, want = prefilter_flags(lib.{lib.name}_q_candidates, {lo!r}, {hi!r})\n"
              f"np.savez(sys.argv[1], lanes=lib.{lib.name}_lanes(), got=got, want=want)\n")
    base = run_baseline(script, tmp_path)
    assert int(base["lanes"]) in (0, 2) and len(base["want"]) > 1000  # the baseline's width, not AVX2's
    assert np.array_equal(base["got"], base["want"]), np.flatnonzero(base["got"] != base["want"])
    if has_avx2():
        got, want = prefilter_flags(getattr(lib._lib, f"{lib.name}_q_candidates_avx2"), lo, hi)
        assert np.array_equal(got, want), np.flatnonzero(got != want)
    T = 70
    sub = {k: v if k == "gravity" else np.ascontiguousarray(np.resize(v, (T,) + v.shape[1:])) for k, v in inp.items()}
    solver(**sub)  # unit norm: no error
    for f in range(T):
        for i in range(chain.n):
            bad = dict(sub, q=sub["q"].copy())
            bad["q"][f, i] *= 1 + 2e-6
            with pytest.raises(InputError, match=rf"frame {f}: quaternion norm"):
                solver(**bad)


def _slots(solver, arrays):
    """The function's inputs in slot order (CasADi's column-major values per frame)."""
    batch = prepare(solver.chain, arrays, entry=solver.entry, check_quaternions=False)
    return [batch.slot(s.name) for s in solver.signature.inputs]
