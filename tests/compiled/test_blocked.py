"""The optional blocked layout (gidsym.compiled.blocked): solver.pack / run_blocked / unpack
give bitwise the results of the default call solver(**arrays), for chains of 1-15 segments and
a tree, both vector widths (default build: 2 frames per vector; march="native": up to 8), NaN
frames, T not a multiple of the width, 1 and 2 threads."""

import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import batch_inputs, random_chain, random_tree, rel_err, smooth_motion
from gidsym.compiled.blocked import ALIGN, Blocked
from gidsym.errors import InputError


def _check(solver, chain, T, seed, nan_frames=()):
    inp = batch_inputs(smooth_motion(chain, T, np.random.default_rng(seed)))
    for t in nan_frames:
        inp["pddot"][t, chain.n - 1, 0] = np.nan
    ref = solver(scs=True, **inp)
    blocked = solver.pack(**inp)
    P = blocked.blocks * solver.lanes  # the default call on the padded frames runs every frame in vectors
    padded = {k: v if k == "gravity" else np.concatenate([v, np.repeat(np.asarray(v)[-1:], P - T, axis=0)])
              for k, v in inp.items()}
    ref_padded = {k: v[:T] for k, v in solver(scs=True, **padded).items()}
    assert blocked.T == T and blocked.lanes == solver.lanes and blocked.blocks * solver.lanes >= T
    for threads in (1, 2):
        res = solver.run_blocked(blocked, threads=threads, scs=True)
        if T >= 2 * 1024:
            assert solver.library.last_threads == threads
        for a in res.arrays.values():
            assert a.shape == (blocked.blocks, 3 * chain.n, solver.lanes) and a.ctypes.data % ALIGN == 0
        out = solver.unpack(res)
        assert sorted(out) == sorted(ref)
        for k in ref:
            assert out[k].shape == (T, chain.n, 3) and out[k].flags.c_contiguous
            assert np.array_equal(out[k], ref_padded[k], equal_nan=True), (chain.n, solver.lanes, threads, k)
            # the default call runs the last T mod W frames through the whole-chain code, which
            # rounds like the vector step functions in every build (toolchain: -fno-tree-slp-vectorize)
            assert np.array_equal(out[k], ref[k], equal_nan=True), (chain.n, solver.lanes, threads, k)
    for t in nan_frames:  # NaN in that frame only
        assert np.isnan(ref["F"][t, chain.n - 1, 0])
    good = np.setdiff1d(np.arange(T), list(nan_frames))
    assert np.all(np.isfinite(out["F"][good])) and np.all(np.isfinite(out["M"][good]))
    return inp, out


CHAINS = [random_chain(n, np.random.default_rng(300 + n)) for n in range(1, 16)]


@pytest.mark.parametrize("chain", CHAINS, ids=lambda c: f"n{c.n}")
def test_chains_bitwise_equal_to_default_call(chain):
    solver = gidsym.compile(chain)
    W = solver.lanes
    T = 2 * 1024 + 3 * W + 1 if W > 1 else 2 * 1024 + 1  # > 2048 frames: two threads; a partial last block
    _check(solver, chain, T, chain.n, nan_frames=(0, T // 2, T - 1))
    if chain.n in (1, 5, 15):
        native = gidsym.compile(chain, march="native")
        T = 2 * 1024 + 3 * native.lanes - 1 if native.lanes > 1 else 2049
        _check(native, chain, T, chain.n + 50, nan_frames=(3, T - 2))


@pytest.mark.parametrize("march", [None, "native"])
def test_tree_and_short_batches(march):
    tree = random_tree(np.random.default_rng(31))
    solver = gidsym.compile(tree, march=march)
    for T in sorted({1, max(1, solver.lanes - 1), solver.lanes, solver.lanes + 1, 2 * 1024 + solver.lanes + 3}):
        inp, out = _check(solver, tree, T, 40 + T, nan_frames=(T - 1,))
    good = np.arange(T - 1)
    num = gidsym.evaluate(tree, "numpy", **inp)  # an independent implementation (vectorised numpy)
    assert rel_err(out["M"][good], num["M"][good]) <= 1e-12
    assert rel_err(out["F"][good], num["F"][good]) <= 1e-12


def test_layout_out_reuse_and_errors():
    chain = CHAINS[3]
    solver = gidsym.compile(chain)
    W, T = solver.lanes, 2 * solver.lanes + 1
    inp = batch_inputs(smooth_motion(chain, T, np.random.default_rng(7)))
    blocked = solver.pack(**inp)
    q = np.asarray(inp["q"]).reshape(T, -1)
    b = blocked.arrays["q"]
    assert b.shape == (blocked.blocks, 4 * chain.n, W)
    for t in range(blocked.blocks * W):  # frame t, entry e at [t // W, e, t % W]; padding repeats the last frame
        assert np.array_equal(b[t // W, :, t % W], q[min(t, T - 1)])
    res = solver.run_blocked(blocked)
    again = solver.run_blocked(blocked, out=res)
    assert again.arrays["M"] is res.arrays["M"]
    assert np.array_equal(solver.unpack(again)["M"], solver(**inp)["M"])
    with pytest.raises(InputError, match="out\\['F'\\]"):
        solver.run_blocked(blocked, out=Blocked(T, W, {"F": np.zeros((1, 3, W))}))
    with pytest.raises(InputError, match="frames per vector"):
        solver.run_blocked(Blocked(T, W + 1, blocked.arrays))
    with pytest.raises(InputError, match="blocked\\['p'\\]"):
        solver.run_blocked(Blocked(T, W, {**blocked.arrays, "p": blocked.arrays["p"][:1]}))
    with pytest.raises(InputError, match="solver.pack"):
        solver.run_blocked(inp)  # type: ignore[arg-type]
    bad = dict(inp, q=np.asarray(inp["q"]) * 1.5)
    with pytest.raises(InputError, match="unit quaternion"):  # pack validates as the batch interface does
        solver.pack(**bad)
    with pytest.raises(ValueError, match="threads"):
        solver.run_blocked(blocked, threads=0)


def test_one_frame_per_vector_is_the_frame_major_layout():
    chain = CHAINS[2]
    solver = gidsym.compile(chain, simd=False)  # the whole-chain functions, W = 1
    assert solver.lanes == 1
    inp = batch_inputs(smooth_motion(chain, 2100, np.random.default_rng(8)))
    blocked = solver.pack(**inp)
    assert np.array_equal(blocked.arrays["q"][:, :, 0], np.asarray(inp["q"]).reshape(2100, -1))
    ref = solver(scs=True, **inp)
    for threads in (1, 2):
        out = solver.unpack(solver.run_blocked(blocked, threads=threads, scs=True))
        assert all(np.array_equal(out[k], ref[k]) for k in ref) and sorted(out) == sorted(ref)
