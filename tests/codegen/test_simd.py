"""SIMD over frames (gidsym.codegen.simd): per-segment kernels over vectors of frames and the
whole-chain kernel of the plain call (the default build: 2 frames per vector with SSE2;
march="native": 8 with AVX-512), bitwise identical to the whole-chain code (simd=False),
whatever the number of threads, block tails and NaN frames."""

import platform
import re
from pathlib import Path

import numpy as np
import pytest

import gidsym
from gidsym.reference.cases import batch_inputs, random_chain, random_tree, rel_err, smooth_motion
from gidsym.codegen import function_lanes, simd
from gidsym.codegen.function_lanes import whole_chain_walk
from gidsym.core.signature import Signature
from tests.helpers.isa import PREFETCH_CHECK_C, forced_width, run_baseline


def _cpuinfo():
    try:
        return Path("/proc/cpuinfo").read_text()
    except OSError:
        return ""


def _flags():
    info = _cpuinfo()
    found = re.findall(r"^flags\s*:(.*)$", info, re.M)
    return set(found[0].split()) if found else set()


def _assert_bitwise_every_way(solvers, ref, inp, monkeypatch, threads, what=()):
    """Each of ``solvers`` on ``inp``, the plain call (F, M: the whole-chain kernel over lanes,
    gidsym.codegen.function_lanes.WHOLE_CHAIN_MAX_OPERATIONS) and with scs=True (the step walker), with
    and without streaming stores (gidsym.compiled.calls.STREAM_FRAMES: the walker) and on each
    of ``threads``: bitwise ``ref`` (scs=True) on every frame, NaN included. Returns the last
    outputs (scs=True)."""
    from gidsym.compiled import calls

    for stream_frames in (None, 1):
        monkeypatch.setattr(calls, "STREAM_FRAMES", stream_frames)
        for solver in solvers:
            for th in threads:
                for scs in (False, True):
                    out = solver(scs=scs, threads=th, **inp)
                    for k in out:
                        assert np.array_equal(out[k], ref[k], equal_nan=True), (*what, k, th, scs, solver.lanes,
                                                                               stream_frames)
    return out


@pytest.fixture(scope="module")
def pairs():
    rng = np.random.default_rng(21)
    chains = {"chain4": random_chain(4, rng), "tree": random_tree(rng)}
    return {k: (c, gidsym.compile(c, simd=False), gidsym.compile(c), gidsym.compile(c, march="native"))
            for k, c in chains.items()}


@pytest.mark.parametrize("key", ["chain4", "tree"])
def test_lanes_bitwise_equal_to_whole_chain(key, pairs):
    chain, scalar, default, lanes = pairs[key]
    assert scalar.lanes == 1
    if platform.machine() in ("x86_64", "AMD64"):
        flags = _flags()
        # the default build: SSE2 (the x86-64 baseline, 2 frames a vector), dispatched at run
        # time to its AVX2 variant (4) on a CPU that has AVX2
        assert default.lanes == (4 if "avx2" in flags else 2) if flags else default.lanes in (2, 4)
        if flags:  # -march=native: the widest vectors this CPU has
            assert lanes.lanes == (8 if "avx512f" in flags else 4 if "avx" in flags else 2), flags & {"avx", "avx512f"}
    else:
        assert default.lanes in (1, 2) and lanes.lanes in (1, 2, 4, 8)
    T = 3 * 1024 + 61  # three threads, and a tail after the vector blocks
    inp = batch_inputs(smooth_motion(chain, T, np.random.default_rng(22)))
    inp["q"][7, 2] = np.nan  # a NaN frame inside a vector block
    ref = scalar(scs=True, **inp)
    num = gidsym.evaluate(chain, "numpy", scs=True, **inp)
    for threads in (1, 2, 3):
        for solver in (default, lanes):
            out = solver(scs=True, threads=threads, **inp)
            assert solver.library.last_threads == threads
            for k in ref:
                assert np.array_equal(out[k], ref[k], equal_nan=True), (k, threads, solver.lanes)
    good = np.setdiff1d(np.arange(T), [7])
    assert np.all(np.isnan(out["M"][7, 2])) and np.all(np.isfinite(out["M"][good]))
    assert rel_err(out["M"][good], num["M"][good]) <= 1e-12
    plain = lanes(**inp)
    assert np.array_equal(plain["F"], ref["F"], equal_nan=True)


def test_short_batches_and_offsets(pairs):
    chain, scalar, default, lanes = pairs["chain4"]
    inp = batch_inputs(smooth_motion(chain, 3077, np.random.default_rng(23)))
    for T in (1, 2, 3, 7, 8, 9, 17, 2049, 3077):
        sub = {k: (v[:T] if k != "gravity" else v) for k, v in inp.items()}
        for threads in (1, 2, 3):
            assert np.array_equal(lanes(threads=threads, **sub)["M"], scalar(**sub)["M"])
            assert np.array_equal(default(threads=threads, **sub)["M"], scalar(**sub)["M"])


def test_kernels_are_printed_from_the_model():
    fns = simd.step_functions("quaternion", "lean")
    assert [str(x) for x in fns["step"].name_in()] == ["p", "pddot", "q", "qdot", "qddot", "bsp", "gravity", "FdMd"]
    code = simd.lane_code(fns["step"], "k")
    assert code.count("r[") == 6 and "static void k(" in code
    motion = simd.step_functions("motion", "lean")["step"]
    assert "omega" in motion.name_in()
    import casadi as ca

    x = ca.SX.sym("x")
    with pytest.raises(NotImplementedError, match="not printed over lanes"):
        simd.lane_code(ca.Function("g", [x], [ca.sin(x)]), "g")
    with pytest.raises(ValueError, match="reload .* does not combine with pointers"):
        simd.lane_code(fns["step"], "k", pointers=True, reload=8)


def test_reload_reads_inputs_again_and_keeps_slot_reuse():
    """lane_code(reload=R): no input copied into a work value, every use of an input reads it
    from the buffer, an asm every R statements, and a work value that held an input and is then
    overwritten (CasADi reuses work values) reads as the new value: the same algorithm as without
    reload, statement for statement, once inputs are substituted (checked on the step function,
    whose 270 statements reuse work values)."""
    import re as _re

    f = simd.step_functions("quaternion", "lean")["step"]
    plain = simd.lane_code(f, "k").splitlines()
    reloaded = simd.lane_code(f, "k", reload=8).splitlines()
    assert not any(_re.match(r"\s*w\d+ = a\[\d+\];", line) for line in reloaded)
    body = [line for line in reloaded[1:-1] if not line.lstrip().startswith(("gidsym_v ", "__asm__"))]
    asm = [line for line in reloaded if "__asm__" in line]
    assert len(asm) == len(body) // 8 and asm[0] == '  __asm__("" : "+r"(a));'
    # substitute the inputs into the plain code by hand, in order, and compare
    held, expect = {}, []
    for line in plain[1:-1]:
        if line.lstrip().startswith("gidsym_v "):
            continue
        m = _re.match(r"\s*(w\d+) = (a\[\d+\]);$", line)
        if m:
            held[m[1]] = m[2]
            continue
        lhs, _, rhs = line.partition(" = ")
        rhs = _re.sub(r"\bw\d+\b", lambda w: held.get(w[0], w[0]), rhs)
        held.pop(lhs.strip(), None)
        expect.append(f"{lhs} = {rhs}")
    assert body == expect


@pytest.mark.parametrize("entry, form", [("motion", "lean"), ("quaternion", "paper")])
def test_other_entry_and_form_lanes(pairs, entry, form):
    """The motion entry and the paper form over lanes, default and native builds, the plain call
    (whole-chain kernel) and scs=True (the step walker), two threads: bitwise simd=False, and
    the numpy reference to 1e-12."""
    chain = pairs["tree"][0]
    rng = np.random.default_rng(24)
    T = 203
    inp = batch_inputs(smooth_motion(chain, T, rng))
    if entry == "motion":
        inp = {k: v for k, v in inp.items() if k not in ("pddot", "qdot", "qddot")}
        inp.update(omega=rng.normal(size=(T, chain.n, 3)), alpha=rng.normal(size=(T, chain.n, 3)),
                   acom=rng.normal(size=(T, chain.n, 3)))
    opts = dict(entry=entry, form=form)
    ref = gidsym.compile(chain, simd=False, **opts)(scs=True, **inp)
    num = gidsym.evaluate(chain, "numpy", scs=True, **opts, **inp)
    for k in ref:
        assert rel_err(ref[k], num[k]) <= 1e-12
    for solver in (gidsym.compile(chain, **opts), gidsym.compile(chain, march="native", **opts)):
        assert solver.lanes > 1
        for scs in (False, True):
            out = solver(scs=scs, threads=2, **inp)
            for k in out:
                assert np.array_equal(out[k], ref[k]), (entry, form, solver.lanes, scs, k)


def test_native_build_rounds_like_the_default_on_every_frame():
    """march="native" (8-frame vectors on AVX-512) and simd=False (the whole-chain code) give
    the same bits on every frame, the tail frames of the vector path included. This case hit a
    1-ulp difference in F_scs when gcc's SLP vectoriser fused operations of the scalar
    whole-chain code under -march (gidsym.compiled.toolchain adds -fno-tree-slp-vectorize there)."""
    from gidsym.reference.cases import batch_inputs, random_chain, smooth_motion

    chain = random_chain(1, np.random.default_rng(301))
    inp = batch_inputs(smooth_motion(chain, 2071, np.random.default_rng(5)))
    native = gidsym.compile(chain, march="native")(scs=True, **inp)
    scalar = gidsym.compile(chain, simd=False)(scs=True, **inp)
    for k in ("F", "M", "F_scs", "M_scs"):
        assert np.array_equal(native[k], scalar[k]), k


@pytest.mark.parametrize("key", ["chain4", "tree"])
def test_frame_major_tiles_swing_phase_and_streaming(key, pairs, monkeypatch):
    """issue 11 item 1: frame-major arrays are transposed tile by tile inside the C code (no
    packing pass), fresh outputs written with streaming stores. Bitwise the whole-chain code on
    every frame, tail frames (T not a multiple of the tile or the vector) included, with and
    without streaming, 1-3 threads; a swing phase (cop NaN, grf = grm = 0) now placed by the C
    drivers themselves (Python's pass removed) gives the numpy reference's finite wrenches, a
    NaN cop under a load stays NaN in that frame only."""

    chain, scalar, default, lanes = pairs[key]
    T = 3 * 1024 + 8 * 3 + 5  # tiles of 8 frames, a partial tile and a scalar tail
    inp = batch_inputs(smooth_motion(chain, T, np.random.default_rng(25)))
    loads = sorted(chain.loads)
    assert loads, "the chain needs a load for this test"
    L = loads[0]
    swing = np.r_[3:40, 1030:1041, T - 3:T]  # inside tiles, across a thread split, in the scalar tail
    inp[f"cop_{L}"][swing] = np.nan
    inp[f"grf_{L}"][swing] = 0.0
    inp[f"grm_{L}"][swing] = 0.0
    inp[f"cop_{L}"][100] = np.nan  # loaded: missing data
    num = gidsym.evaluate(chain, "numpy", scs=True, **inp)
    ref = scalar(scs=True, **inp)
    good = np.setdiff1d(np.arange(T), [100])
    assert np.all(np.isfinite(ref["M"][good])) and np.any(np.isnan(ref["M"][100]))
    assert rel_err(ref["M"][good], num["M"][good]) <= 1e-12
    _assert_bitwise_every_way((default, lanes), ref, inp, monkeypatch, threads=(1, 3))


def test_small_tiles_of_a_long_chain_and_the_prefetch(monkeypatch):
    """A chain whose 8-frame tile would not fit the L1 budget runs in tiles of 4 frames
    (gidsym.codegen.simd.tile_frames) with the next tile prefetched during each tile: bitwise
    the whole-chain code on every frame (whole tiles, the last one not prefetched, a partial
    tile where the vectors are narrower than the tile, the scalar tail), streaming or not, one
    and two threads, a NaN frame local. With 4 lanes (this build on an AVX2 CPU) a tile of 4
    frames is one vector and never partial: every width is run by
    test_tile_prefetch_and_buffers_stay_in_bounds_for_every_width."""

    chain = random_chain(9, np.random.default_rng(31))
    per_frame = sum(s.size(chain.n) for s in Signature(chain, entry="quaternion").inputs if s.per_frame)
    assert simd.tile_frames(per_frame) == 4 and simd.tile_frames(72) == 8  # the case this test is for
    assert "GIDSYM_TILE (4 > GIDSYM_LANES" in simd.lanes_source(chain, "quaternion", "lean", "c9", "test")
    scalar, default = gidsym.compile(chain, simd=False), gidsym.compile(chain)
    for T in (2 * 1024 + 4 * 3 + 2 + 1, 8, 12, 13):
        inp = batch_inputs(smooth_motion(chain, T, np.random.default_rng(32 + T)))
        bad = min(5, T - 1)
        inp["qddot"][bad, 4] = np.nan
        ref = scalar(scs=True, **inp)
        out = _assert_bitwise_every_way((default,), ref, inp, monkeypatch, threads=(1, 2), what=(T,))
        assert np.all(np.isnan(out["M"][bad, 4])) and np.all(np.isfinite(np.delete(out["M"], bad, axis=0)))


def test_plain_call_runs_the_whole_chain_kernel_up_to_the_operation_limit(monkeypatch, tmp_path):
    """The plain call's frame-major driver is the whole-chain function over lanes for a model
    of at most WHOLE_CHAIN_MAX_OPERATIONS operations and the step walker above it: both bitwise
    the whole-chain code (simd=False) on every frame, a NaN frame local, a swing phase, one and
    three threads (each solver built in its own cache: the limit is not part of the recipe)."""
    from gidsym.backends.casadi_model import count_operations
    from gidsym.codegen.library import model_functions

    chain = random_tree(np.random.default_rng(41))  # 7 segments, three loads
    assert chain.loads
    ops = count_operations(model_functions(chain)[0].function)
    scalar = gidsym.compile(chain, simd=False)
    T = 1024 + 4 * 7 + 3
    inp = batch_inputs(smooth_motion(chain, T, np.random.default_rng(42)))
    inp["qdot"][13, 1] = np.nan
    for ld in chain.loads:  # a swing phase: no force, no moment, cop unknown
        inp[f"cop_{ld}"][20:30] = np.nan
        inp[f"grf_{ld}"][20:30] = 0.0
        inp[f"grm_{ld}"][20:30] = 0.0
    ref = scalar(**inp)
    assert np.any(np.isnan(ref["M"][13])) and np.all(np.isfinite(np.delete(ref["M"], 13, axis=0)))
    for limit, whole in ((ops, True), (ops - 1, False)):
        monkeypatch.setattr(function_lanes, "WHOLE_CHAIN_MAX_OPERATIONS", limit)
        assert (whole_chain_walk(chain, "quaternion", "lean", chain.name) is not None) == whole
        solver = gidsym.compile(chain, cache_dir=tmp_path / str(limit))
        src = (Path(solver.library.path).parent / f"{chain.name}_lanes.c").read_text()
        assert ("static void gidsym_lanes_0(" in src) == whole, limit
        for th in (1, 3):
            out = solver(threads=th, **inp)
            for k in ("F", "M"):
                assert np.array_equal(out[k], ref[k], equal_nan=True), (limit, th, k)


def test_tile_transposes_are_exact():
    """The W x W register transposes of the tiles (gidsym.codegen.simd.transpose_code),
    interpreted on index arrays: r[i][j] becomes r[j][i] for every width."""
    for W in (2, 4, 8):
        r = [np.arange(W) + 10 * i for i in range(W)]
        tmp = {}
        for line in simd.transpose_code(W).splitlines()[1:]:
            m = re.match(r"\s*(lo|hi) = GIDSYM_SHUF\(r\[(\d+)\], r\[(\d+)\], (.*)\);", line)
            if m:
                both = np.concatenate([r[int(m[2])], r[int(m[3])]])
                tmp[m[1]] = both[[int(x) for x in m[4].split(",")]]
            else:
                m = re.match(r"\s*r\[(\d+)\] = (lo|hi);", line)
                r[int(m[1])] = tmp[m[2]]
        assert np.array_equal(np.array(r), np.arange(W)[:, None] + 10 * np.arange(W)[None, :]), W
    with pytest.raises(ValueError, match="power of two"):
        simd.transpose_code(3)


def test_four_lane_build_bitwise_equal(pairs, monkeypatch):
    """The 4-frame vectors (AVX, here march="haswell") and their 4 x 4 tile transposes: bitwise
    the whole-chain code, tails, streaming and threads included (the 2- and 8-lane builds are
    the fixture's)."""

    if platform.machine() not in ("x86_64", "AMD64") or "avx2" not in _flags():
        pytest.skip("needs an x86-64 CPU with AVX2 to run a march=haswell build")
    chain, scalar, _, _ = pairs["tree"]
    four = gidsym.compile(chain, march="haswell")
    assert four.lanes == 4
    T = 2 * 1024 + 8 * 5 + 7
    inp = batch_inputs(smooth_motion(chain, T, np.random.default_rng(26)))
    inp["qdot"][9, 1] = np.nan
    ref = scalar(scs=True, **inp)
    _assert_bitwise_every_way((four,), ref, inp, monkeypatch, threads=(1, 2))


_BASELINE_RUN = """
import sys, numpy as np, gidsym
from gidsym.reference.cases import batch_inputs, random_chain, smooth_motion
chain = random_chain(4, np.random.default_rng(21))
s = gidsym.compile(chain)
inp = batch_inputs(smooth_motion(chain, 1037, np.random.default_rng(24)))
inp["q"][9, 1] = np.nan
out = s(scs=True, threads=2, **inp)
np.savez(sys.argv[1], lanes=s.lanes, **out)
"""


@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"), reason="runtime dispatch is an x86-64 feature")
def test_dispatched_variants_are_bitwise_equal(pairs, tmp_path):
    """The default build's baseline (SSE2) and AVX2 variants of the lanes, one library: the
    AVX2 one in this process (on an AVX2 CPU), the baseline one in a process started with
    GIDSYM_LANES_ISA=baseline; both bitwise equal to the whole-chain code, NaN frame included."""
    chain, scalar, default, _ = pairs["chain4"]
    inp = batch_inputs(smooth_motion(chain, 1037, np.random.default_rng(24)))
    inp["q"][9, 1] = np.nan
    ref = scalar(scs=True, **inp)
    here = default(scs=True, threads=2, **inp)
    base = run_baseline(_BASELINE_RUN, tmp_path)
    assert int(base["lanes"]) == 2
    for k in ref:
        assert np.array_equal(here[k], ref[k], equal_nan=True), k
        assert np.array_equal(base[k], ref[k], equal_nan=True), k
    assert np.isnan(ref["M"][9, 1]).all() and np.isfinite(np.delete(ref["M"], 9, axis=0)).all()


def test_dispatch_sources():
    """The default build has the AVX2 variant beside the baseline; a -march build and the
    standalone folder's SIMD source have no dispatch."""
    chain = gidsym.lower_limb()
    files = simd.lanes_sources(chain, "quaternion", "lean", "leg", "test", dispatch=True)
    assert sorted(files) == ["leg_lanes.c", "leg_lanes_avx2.c"]
    assert '#pragma GCC target("avx2")' in files["leg_lanes_avx2.c"]
    assert "int leg_batch_lanes_avx2(" in files["leg_lanes_avx2.c"]
    assert "gidsym_use_avx2()" in files["leg_lanes.c"] and "#pragma GCC target" not in files["leg_lanes.c"]
    one = simd.lanes_sources(chain, "quaternion", "lean", "leg", "test", dispatch=False)
    assert list(one) == ["leg_lanes.c"] and "avx2" not in one["leg_lanes.c"]


def test_unknown_lanes_isa_is_refused(pairs, monkeypatch):
    from gidsym.compiled.library import CompiledLibrary
    from gidsym.errors import InputError

    built = pairs["chain4"][2].library.built
    monkeypatch.setenv("GIDSYM_LANES_ISA", "avx512")
    with pytest.raises(InputError, match=r"GIDSYM_LANES_ISA='avx512'.*'baseline'"):
        CompiledLibrary(built)
    monkeypatch.setenv("GIDSYM_LANES_ISA", "baseline")
    assert CompiledLibrary(built).lanes >= 1  # accepted (this process's variant is already chosen)


# A C program driving the frame-major lanes drivers on exact-size heap arrays (AddressSanitizer
# sees any access past them), the prefetches checked against the thread's range of every input.
_PREFETCH_HARNESS_HEAD = r"""
#if defined(__x86_64__)
#include <xmmintrin.h> /* _mm_sfence */
#endif
#define PF_RANGES (NIN + 4)
""" + PREFETCH_CHECK_C

_PREFETCH_HARNESS_MAIN = r"""
int main(void) {
  static const casadi_int S[NIN] = {@SIZES@};
  static const int PF[NIN] = {@PERFRAME@};
  static const int LOADS[][3] = {@LOADS@};
  static const casadi_int Ts[] = {@TS@};
  int iT, scs, nt, k, c, j, i;
  for (iT = 0; iT < (int)(sizeof Ts / sizeof Ts[0]); ++iT) {
    casadi_int T = Ts[iT], f, len, cut[4];
    casadi_real* in[NIN];
    casadi_real* ref[4];
    casadi_real* out[4];
    for (i = 0; i < NIN; ++i) {
      len = PF[i] ? T * S[i] : S[i];
      in[i] = malloc(sizeof(casadi_real) * len);
      for (f = 0; f < len; ++f) in[i][f] = uniform();
    }
    for (i = 0; i < (int)(sizeof LOADS / sizeof LOADS[0]); ++i) { /* a swing phase frame per load */
      f = (3 * i + 5) % T;
      for (j = 0; j < 3; ++j) {
        in[LOADS[i][0]][f * 3 + j] = j == 1 ? strtod("nan", 0) : 0.5;
        in[LOADS[i][1]][f * 3 + j] = in[LOADS[i][2]][f * 3 + j] = 0;
      }
    }
    for (j = 0; j < 4; ++j) {
      ref[j] = malloc(sizeof(casadi_real) * T * 3 * N);
      out[j] = malloc(sizeof(casadi_real) * T * 3 * N);
    }
    for (scs = 0; scs < 2; ++scs) {
      if ((scs ? NAME_scs_batch : NAME_batch)(0, T, (const casadi_real* const*)in, ref, 0, 0)) return 2;
      for (nt = 0; nt < 2; ++nt)
        for (k = 1; k <= 3; ++k) { /* k threads' ranges, split at multiples of the vector width */
          for (j = 0; j < 4; ++j) memset(out[j], 0x5a, sizeof(casadi_real) * T * 3 * N);
          cut[0] = 0;
          cut[k] = T;
          for (c = 1; c < k; ++c) cut[c] = T * c / k / GIDSYM_LANES * GIDSYM_LANES;
          for (c = 0; c < k; ++c) {
            casadi_int a0 = (cut[c] + GIDSYM_LANES - 1) / GIDSYM_LANES * GIDSYM_LANES;
            casadi_int a1 = cut[c + 1] / GIDSYM_LANES * GIDSYM_LANES;
            int (*fn)(casadi_int, casadi_int, const casadi_real* const*, casadi_real* const*, casadi_int*,
                casadi_real*) = scs ? (nt ? NAME_scs_batch_lanes_nt : NAME_scs_batch_lanes)
                                    : (nt ? NAME_batch_lanes_nt : NAME_batch_lanes);
            for (i = 0; i < NIN; ++i) {
              pf_lo[i] = PF[i] ? (const char*)(in[i] + a0 * S[i]) : 0;
              pf_hi[i] = PF[i] ? (const char*)(in[i] + a1 * S[i]) : 0;
            }
            for (j = 0; j < 4; ++j) { /* the outputs' rows of the range (prefetched to be written) */
              pf_lo[NIN + j] = (const char*)(out[j] + a0 * 3 * N);
              pf_hi[NIN + j] = (const char*)(out[j] + a1 * 3 * N);
            }
            if (fn(cut[c], cut[c + 1], (const casadi_real* const*)in, out, 0, 0)) return 3;
          }
          for (j = 0; j < (scs ? 4 : 2); ++j)
            if (memcmp(out[j], ref[j], sizeof(casadi_real) * T * 3 * N)) {
              printf("differs: T=%ld scs=%d nt=%d ranges=%d output=%d\n", (long)T, scs, nt, k, j);
              return 4;
            }
        }
    }
    for (i = 0; i < NIN; ++i) free(in[i]);
    for (j = 0; j < 4; ++j) {
      free(ref[j]);
      free(out[j]);
    }
  }
  printf("ok lanes=%d tile=%d prefetches=%ld\n", GIDSYM_LANES, (int)GIDSYM_TILE, pf_count);
  return 0;
}
"""


@pytest.mark.parametrize("whole", [True, False], ids=["whole-chain plain call", "walker only"])
@pytest.mark.parametrize("n", [2, 9])
def test_tile_prefetch_and_buffers_stay_in_bounds_for_every_width(n, whole, tmp_path):
    """The frame-major drivers (the plain call's whole-chain kernel over lanes, one vector at a
    time, and the next vector's prefetch, when ``whole``; the step walker's tiles, the next
    tile's prefetch, partial tiles; the scalar tail) compiled for 2, 4 and 8 frames per vector
    whatever this CPU has (GNU C vectors), with
    AddressSanitizer and UBSan, on exact-size heap arrays: every prefetched address (the next
    tile's inputs, and its output rows prefetched to be written) lies in the frames of the
    calling range of its array (one to three ranges split at multiples of the width, as the
    threads split), no access past an array, and the outputs bitwise the whole-chain driver's
    (streaming or not, scs or not, T = 1..100, a swing-phase frame per load). n = 2: tiles of 8
    frames, fewer segments than lanes; n = 9: tiles of 4 (8 with 8 lanes). The check of the
    prefetches fails on the unclamped slices (the last tile prefetching past its range)."""
    import shutil
    import subprocess

    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        pytest.fail("a C compiler (gcc) is needed")
    chain = random_chain(n, np.random.default_rng(31))
    sig = Signature(chain, entry="quaternion")
    per_frame = sum(s.size(n) for s in sig.inputs if s.per_frame)
    assert simd.tile_frames(per_frame) == (8 if n == 2 else 4)
    folder = Path(gidsym.compile(chain, simd=False).library.path).parent
    for p in folder.glob(f"{chain.name}*.[ch]"):
        shutil.copy(p, tmp_path)
    idx = {s.name: i for i, s in enumerate(sig.inputs)}
    main = (_PREFETCH_HARNESS_MAIN.replace("NAME", chain.name)
            .replace("@SIZES@", ", ".join(str(s.size(n)) for s in sig.inputs))
            .replace("@PERFRAME@", ", ".join(str(int(s.per_frame)) for s in sig.inputs))
            .replace("@LOADS@", ", ".join(f"{{{idx['cop_' + ld]}, {idx['grf_' + ld]}, {idx['grm_' + ld]}}}"
                                         for ld in chain.loads))
            .replace("@TS@", ", ".join(map(str, [1, 2, 3, 4, 7, 8, 9, 12, 16, 17, 24, 31, 32, 33, 40, 64, 65, 100]))))
    lanes = simd.lanes_source(chain, "quaternion", "lean", chain.name, "test",
                              whole=whole_chain_walk(chain, "quaternion", "lean", chain.name) if whole else None)
    assert ("gidsym_lanes_0(a0, a1, in, out);" in lanes) == whole  # the plain call's driver
    # ISO C as the library is built (no contraction into FMAs); -O0 to keep the build short
    flags = ["-std=c99", "-O0", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
    res = subprocess.run([cc, *flags, "-c", f"{chain.name}.c", f"{chain.name}_batch.c"], cwd=tmp_path,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr[-3000:]
    for W in (2, 4, 8):
        src = f"#define NIN {len(sig.inputs)}\n#define N {n}\n" + _PREFETCH_HARNESS_HEAD + forced_width(lanes, W) + main
        (tmp_path / f"h{W}.c").write_text(src)
        res = subprocess.run([cc, *flags, "-I.", f"h{W}.c", f"{chain.name}.o", f"{chain.name}_batch.o", "-o", f"h{W}",
                              "-lm"], cwd=tmp_path, capture_output=True, text=True)
        assert res.returncode == 0, res.stderr[-3000:]
        res = subprocess.run([f"./h{W}"], cwd=tmp_path, capture_output=True, text=True)
        tile = 8 if n == 2 or W == 8 else 4
        assert res.returncode == 0 and f"ok lanes={W} tile={tile} prefetches=" in res.stdout, (W, res.stdout,
                                                                                               res.stderr[-3000:])
        assert int(res.stdout.split("prefetches=")[1]) > 0, res.stdout
