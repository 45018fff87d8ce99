"""The compiled reduced kernels over SIMD lanes (gidsym.codegen.function_lanes, the default
build of gidsym.compiled.derivatives.compiled): bitwise the scalar build (simd=False) for every
kind, wrt group, frame count (tails that do not fill a vector), thread count, NaN frame and
swing phase; the public functions (backend "c") equal the CasADi backend to 1e-12 relative."""

import platform
import re
import subprocess
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import gidsym
from gidsym.backends.batch import prepare
from gidsym.codegen.function_lanes import function_lanes_source, lane_kernels
from gidsym.codegen.library import c_function
from gidsym.compiled import derivatives as c_derivatives
from gidsym.compiled.functions import build_functions
from gidsym.compiled.toolchain import find_compiler
from gidsym.derivatives.jacobians import columns
from gidsym.derivatives.reduced import reduced_function
from gidsym.reference.cases import batch_inputs, random_tree, rel_err, smooth_motion
from tests.helpers.cc import NEEDS_CC
from tests.helpers.isa import PREFETCH_CHECK_C, forced_width, has_avx2, run_baseline

pytestmark = [NEEDS_CC, pytest.mark.usefixtures("private_cache")]

X86 = platform.machine() in ("x86_64", "AMD64")


CHAINS = {"lower_limb": gidsym.lower_limb, "tree7": lambda: random_tree(np.random.default_rng(7))}
#: (kind, wrt, value): every kind on every group; jvp and vjp with and without W
PLAN = [("jvp", "bsp", True), ("jvp", "kinematics", False), ("jvp", "loads", True), ("jvp", "gravity", False),
        ("vjp", "bsp", False), ("vjp", "kinematics", True), ("vjp", "loads", False), ("vjp", "gravity", True),
        ("value_and_gradient", "bsp", False), ("value_and_gradient", "kinematics", False),
        ("value_and_gradient", "loads", False), ("value_and_gradient", "gravity", False)]


def _swing(chain, inp, frames):
    """Swing phase in ``frames`` for every load: cop NaN, grf = grm = 0 exactly."""
    inp = {k: (np.array(v, dtype=float) if isinstance(v, np.ndarray) else v) for k, v in inp.items()}
    for ld in chain.loads:
        for k, val in (("cop", np.nan), ("grf", 0.0), ("grm", 0.0)):
            inp[f"{k}_{ld}"][frames] = val
    return inp


@pytest.mark.parametrize("cname", list(CHAINS))
def test_lanes_bitwise_equal_to_scalar(cname):
    """Per kernel: the lanes build equals the scalar build bitwise (NaN positions included) for
    T = 1, 3, 17, 1001 (T mod W frames in the scalar tail) with one thread and T = 2051 with two
    (split at a multiple of the width); a NaN frame and a NaN seed reach only their own frame;
    in swing-phase frames (cop NaN, grf = grm = 0, the cops NOT placed by Python) the lanes apply
    the scalar drivers' rule (finite outputs, equal to the cops placed by prepare)."""
    chain = CHAINS[cname]()
    rng = np.random.default_rng(12)
    cases = {}
    for T in (1, 3, 17, 1001, 2051):
        inp = batch_inputs(smooth_motion(chain, T, rng))
        if T >= 17:
            inp["p"][5, 1, 2] = np.nan  # frame 5, inside a vector of frames
            inp = _swing(chain, inp, [8, 9, 13])
        cases[T] = inp
    for kind, wrt, value in PLAN:
        f = reduced_function(chain, wrt, kind, value=value)
        lanes = c_derivatives.compiled(f, chain)
        scalar = c_derivatives.compiled(f, chain, simd=False)
        assert scalar.library.lanes == 1
        if X86:  # SSE2, the x86-64 baseline (2 frames a vector), or its AVX2 variant (4), chosen at run time
            assert lanes.library.lanes == (4 if has_avx2() else 2)
            assert (lanes.folder / f"{f.name()}_c_lanes_avx2.c").is_file()
        assert "gidsym_kernel_0(" in (lanes.folder / f"{f.name()}_c_lanes.c").read_text()
        extra = f.name_in()[-1]
        for T, inp in cases.items():
            threads = 2 if T > 2048 else 1
            seed = rng.normal(size=(T, f.size1_in(extra)))
            if T >= 17:
                seed[11, 0] = np.nan
            batch = prepare(chain, inp, place_unloaded_cops=False)
            a = lanes.run(batch, threads, extra={extra: seed})
            assert lanes.library.last_threads == threads
            b = scalar.run(batch, 1, extra={extra: seed})
            assert set(a) == set(b) == set(f.name_out())
            for k in a:
                assert np.array_equal(a[k], b[k], equal_nan=True), (f.name(), T, k)
            if T >= 17:  # NaN only in the frames of the NaN input (5) and the NaN seed (11)
                rows = set().union(*[np.flatnonzero(np.isnan(a[k]).any(axis=1)) for k in a])
                assert rows and rows <= {5, 11}, (f.name(), rows)
                placed = lanes.run(prepare(chain, inp), 1, extra={extra: seed})  # cops placed in Python
                for k in a:
                    assert np.array_equal(a[k], placed[k], equal_nan=True), (f.name(), T, k)


@pytest.mark.parametrize("cname", list(CHAINS))
def test_public_functions_compiled_lanes_equal_casadi(cname):
    """gidsym.jvp / vjp (with and without value) / value_and_gradient, backend "c" (the lanes
    build) against backend "casadi" to 1e-12 relative, T = 17 (a tail of T mod W frames)."""
    chain = CHAINS[cname]()
    rng = np.random.default_rng(3)
    T = 17
    inp = batch_inputs(smooth_motion(chain, T, rng))
    for kind, wrt, value in PLAN:
        if kind == "value_and_gradient":
            W_meas = rng.normal(size=(T, 6 * chain.n))
            c = gidsym.value_and_gradient(chain, wrt, W_meas, backend="c", **inp)
            ref = gidsym.value_and_gradient(chain, wrt, W_meas, **inp)
            assert abs(c["value"] - ref["value"]) <= 1e-12 * abs(ref["value"])
            assert rel_err(c["gradient"], ref["gradient"]) < 1e-12, wrt
            continue
        fn = gidsym.jvp if kind == "jvp" else gidsym.vjp
        k = len(columns(chain, wrt, "quaternion")) if kind == "jvp" else 6 * chain.n
        seed = rng.normal(size=(T, k))
        c = fn(chain, wrt, seed, backend="c", value=value, **inp)
        ref = fn(chain, wrt, seed, value=value, **inp)
        out = "Jv" if kind == "jvp" else "JTr"
        assert rel_err(c[out], ref[out]) < 1e-12, (kind, wrt)
        assert ("W" in c) == value
        if value:
            assert rel_err(c["W"], ref["W"]) < 1e-12


def test_march_native_lanes_equal_scalar():
    """march="native" (4 frames a vector with AVX, 8 with AVX-512) equals the default scalar
    build bitwise, on T = 1001 frames with a NaN frame."""
    chain = gidsym.lower_limb()
    rng = np.random.default_rng(5)
    T = 1001
    inp = batch_inputs(smooth_motion(chain, T, rng))
    inp["q"][6, 0, 1] = np.nan
    batch = prepare(chain, inp)
    for kind, wrt in (("vjp", "kinematics"), ("value_and_gradient", "bsp")):
        f = reduced_function(chain, wrt, kind, value=True)
        native = c_derivatives.compiled(f, chain, march="native")
        scalar = c_derivatives.compiled(f, chain, simd=False)
        flags = re.findall(r"^flags\s*:(.*)$", Path("/proc/cpuinfo").read_text(), re.M) if X86 else []
        if flags:
            fl = set(flags[0].split())
            assert native.library.lanes == (8 if "avx512f" in fl else 4 if "avx" in fl else 2)
        extra = f.name_in()[-1]
        seed = rng.normal(size=(T, f.size1_in(extra)))
        a = native.run(batch, 1, extra={extra: seed})
        b = scalar.run(batch, 1, extra={extra: seed})
        for k in a:
            assert np.array_equal(a[k], b[k], equal_nan=True), (f.name(), k)
        assert np.isnan(a[f.name_out()[-1]][6]).any() and not np.isnan(np.delete(a[f.name_out()[-1]], 6, 0)).any()


def test_unprintable_function_keeps_the_scalar_driver(rng):
    """A function with an operation lane_code does not print (sin) keeps its scalar driver
    (no kernel in NAME_lanes.c) and gives the scalar results; a printable one beside it in the
    same library runs over lanes, bitwise its scalar build and the numpy values to 1e-15: a
    constant input splatted, an input of which it reads 1 value of 6 copied value by value (a
    NaN in a value it does not read changes nothing, as in the scalar code)."""
    x, c, z = ca.SX.sym("x", 3), ca.SX.sym("c", 2), ca.SX.sym("z", 6)
    g = ca.Function("g_sin", [x, c], [ca.sin(x) * c[0]], ["x", "c"], ["y"])
    h = ca.Function("h_poly", [x, c, z], [ca.vertcat(x[0] * x[1] - c[1], x[2] / c[0] + x[0] ** 2 * z[4])],
                    ["x", "c", "z"], ["y"])
    fns = [c_function(g, {"x"}), c_function(h, {"x", "z"})]
    kernels = lane_kernels(fns)
    assert kernels["g_sin"] is None and kernels["h_poly"] is not None
    assert kernels["h_poly"].values_read[2] == (4,)
    T = 13
    X, C, Z = rng.normal(size=(T, 3)), np.array([1.7, -0.3]), rng.normal(size=(T, 6))
    X[4, 1] = np.nan
    Z[9, 0] = np.nan  # not read
    libs = {simd: build_functions(fns, "lanesmix", "test", simd=simd) for simd in (True, False)}
    src = (libs[True].built.folder / "lanesmix_lanes.c").read_text()
    assert "gidsym_kernel_1(" in src and "gidsym_kernel_0(" not in src and "gidsym_pick_1_2[1] = {4}" in src
    args = {"g_sin": {"x": X, "c": C}, "h_poly": {"x": X, "c": C, "z": Z}}
    for fname in ("g_sin", "h_poly"):
        a = libs[True].call(fname, T, args[fname])["y"]
        b = libs[False].call(fname, T, args[fname])["y"]
        assert np.array_equal(a, b, equal_nan=True), fname
        assert np.isnan(a[4]).any() and not np.isnan(np.delete(a, 4, 0)).any()
    expect = np.stack([X[:, 0] * X[:, 1] - C[1], X[:, 2] / C[0] + X[:, 0] ** 2 * Z[:, 4]], axis=1)
    assert rel_err(np.delete(libs[True].call("h_poly", T, args["h_poly"])["y"], 4, 0), np.delete(expect, 4, 0)) < 1e-15


def test_exported_names_carry_the_isa_suffix(tmp_path):
    """Rendered with isa_suffix, the lanes source's only external definitions end with it (the
    rest is static), and it compiles warning-free under -Wall -Wextra -Werror, with and without
    AVX (-march=native)."""
    chain = gidsym.lower_limb()
    f = reduced_function(chain, "gravity", "jvp")
    fn = c_function(f, [s for s in f.name_in() if s not in ("mass", "com", "inertia", "gravity")])
    (tmp_path / "k_lanes.c").write_text(function_lanes_source([fn], "k", "test", isa_suffix="_avx2"))
    cc = find_compiler()
    for march in ([], ["-march=native"]):
        obj = tmp_path / "k_lanes.o"
        subprocess.run([*cc.command, "-std=c99", "-O1", "-Wall", "-Wextra", "-Werror", *march, "-c", "k_lanes.c",
                        "-o", obj.name], cwd=tmp_path, check=True, capture_output=True, text=True)
        nm = subprocess.run(["nm", "-g", "--defined-only", str(obj)], capture_output=True, text=True, check=True)
        names = [line.split()[-1] for line in nm.stdout.splitlines() if line.strip()]
        assert sorted(names) == sorted(["k_lanes_avx2", "k_q_candidates_avx2", f"{f.name()}_batch_lanes_avx2"]), names


def test_dispatched_function_lanes_sources():
    """The default build's lanes of a derivative library: the baseline and its AVX2 variant (the
    same kernels under GCC's target pragma, every exported name suffixed _avx2); a -march build:
    the baseline alone, without dispatch."""
    from gidsym.codegen.function_lanes import function_lanes_sources

    chain = gidsym.lower_limb()
    f = reduced_function(chain, "gravity", "jvp")
    fn = c_function(f, [s for s in f.name_in() if s not in ("mass", "com", "inertia", "gravity")])
    files = function_lanes_sources([fn], "k", "test", dispatch=True)
    assert sorted(files) == ["k_lanes.c", "k_lanes_avx2.c"]
    assert '#pragma GCC target("avx2")' in files["k_lanes_avx2.c"]
    assert f"int {f.name()}_batch_lanes_avx2(" in files["k_lanes_avx2.c"]
    assert "gidsym_use_avx2()" in files["k_lanes.c"] and "#pragma GCC target" not in files["k_lanes.c"]
    one = function_lanes_sources([fn], "k", "test", dispatch=False)
    assert list(one) == ["k_lanes.c"] and "avx2" not in one["k_lanes.c"]


_BASELINE_RUN = """
import sys, numpy as np, gidsym
from gidsym.compiled import derivatives as c_derivatives
from gidsym.derivatives.reduced import reduced_function
from gidsym.reference.cases import batch_inputs, smooth_motion
from gidsym.backends.batch import prepare
chain = gidsym.lower_limb()
f = reduced_function(chain, "kinematics", "vjp", value=True)
lib = c_derivatives.compiled(f, chain)
batch = prepare(chain, batch_inputs(smooth_motion(chain, 1003, np.random.default_rng(31))))
r = np.random.default_rng(32).normal(size=(1003, f.size1_in("r")))
out = lib.run(batch, threads=1, extra={"r": r})
np.savez(sys.argv[1], lanes=lib.library.lanes, **out)
"""


@pytest.mark.skipif(not X86, reason="runtime dispatch is an x86-64 feature")
def test_dispatched_variants_bitwise_equal_scalar(tmp_path):
    """One derivative library, both variants: the AVX2 one in this process (on an AVX2 CPU) and
    the SSE2 baseline in a process started with GIDSYM_LANES_ISA=baseline, each bitwise equal
    to the scalar build."""
    chain = gidsym.lower_limb()
    f = reduced_function(chain, "kinematics", "vjp", value=True)
    batch = prepare(chain, batch_inputs(smooth_motion(chain, 1003, np.random.default_rng(31))))
    r = np.random.default_rng(32).normal(size=(1003, f.size1_in("r")))
    here = c_derivatives.compiled(f, chain).run(batch, threads=1, extra={"r": r})
    ref = c_derivatives.compiled(f, chain, simd=False).run(batch, threads=1, extra={"r": r})
    base = run_baseline(_BASELINE_RUN, tmp_path)
    assert int(base["lanes"]) == 2
    for k in ref:
        assert np.array_equal(here[k], ref[k], equal_nan=True), k
        assert np.array_equal(base[k], ref[k], equal_nan=True), k


# A C program driving one function library's frame-major lanes driver on exact-size heap arrays
# (AddressSanitizer sees any access past them), every prefetch checked against the frames of the
# calling range of the arrays it reads and writes.
_FN_HARNESS = "#define PF_RANGES (NIN + NOUT)\n" + PREFETCH_CHECK_C + r"""
@LANES@
int FN_batch_work(casadi_int*, casadi_int*);
int main(void) {
  static const casadi_int SI[NIN] = {@SIN@}, SO[NOUT] = {@SOUT@};
  static const int PF[NIN] = {@PERFRAME@};
  static const casadi_int Ts[] = {1, 2, 3, 5, 8, 9, 15, 16, 17, 24, 31, 33, 40};
  casadi_int sz_iw, sz_w;
  casadi_int* iw;
  casadi_real* w;
  int iT, k, c, j, i;
  FN_batch_work(&sz_iw, &sz_w);
  iw = malloc(sizeof(casadi_int) * (sz_iw + 1));
  w = malloc(sizeof(casadi_real) * (sz_w + 1));
  for (iT = 0; iT < (int)(sizeof Ts / sizeof Ts[0]); ++iT) {
    casadi_int T = Ts[iT], f, len, cut[4];
    casadi_real* in[NIN];
    casadi_real* ref[NOUT];
    casadi_real* out[NOUT];
    for (i = 0; i < NIN; ++i) {
      len = PF[i] ? T * SI[i] : SI[i];
      in[i] = malloc(sizeof(casadi_real) * len);
      for (f = 0; f < len; ++f) in[i][f] = uniform();
    }
    for (j = 0; j < NOUT; ++j) {
      ref[j] = malloc(sizeof(casadi_real) * T * SO[j]);
      out[j] = malloc(sizeof(casadi_real) * T * SO[j]);
    }
    if (FN_batch(0, T, (const casadi_real* const*)in, ref, iw, w)) return 2;
    for (k = 1; k <= 3; ++k) { /* k threads' ranges, split at multiples of the vector width */
      for (j = 0; j < NOUT; ++j) memset(out[j], 0x5a, sizeof(casadi_real) * T * SO[j]);
      cut[0] = 0;
      cut[k] = T;
      for (c = 1; c < k; ++c) cut[c] = T * c / k / GIDSYM_LANES * GIDSYM_LANES;
      for (c = 0; c < k; ++c) {
        casadi_int a0 = (cut[c] + GIDSYM_LANES - 1) / GIDSYM_LANES * GIDSYM_LANES;
        casadi_int a1 = cut[c + 1] / GIDSYM_LANES * GIDSYM_LANES;
        for (i = 0; i < NIN; ++i) {
          pf_lo[i] = PF[i] ? (const char*)(in[i] + a0 * SI[i]) : 0;
          pf_hi[i] = PF[i] ? (const char*)(in[i] + a1 * SI[i]) : 0;
        }
        for (j = 0; j < NOUT; ++j) {
          pf_lo[NIN + j] = (const char*)(out[j] + a0 * SO[j]);
          pf_hi[NIN + j] = (const char*)(out[j] + a1 * SO[j]);
        }
        if (FN_batch_lanes(cut[c], cut[c + 1], (const casadi_real* const*)in, out, iw, w)) return 3;
      }
      for (j = 0; j < NOUT; ++j)
        if (memcmp(out[j], ref[j], sizeof(casadi_real) * T * SO[j])) {
          printf("differs: T=%ld ranges=%d output=%d\n", (long)T, k, j);
          return 4;
        }
    }
    for (i = 0; i < NIN; ++i) free(in[i]);
    for (j = 0; j < NOUT; ++j) {
      free(ref[j]);
      free(out[j]);
    }
  }
  free(iw);
  free(w);
  printf("ok lanes=%d prefetches=%ld\n", GIDSYM_LANES, pf_count);
  return 0;
}
"""


@pytest.mark.parametrize("kind, wrt, value", [("vjp", "kinematics", True), ("jvp", "loads", False)])
def test_prefetch_and_buffers_stay_in_bounds_for_every_width(kind, wrt, value, tmp_path):
    """The lanes driver of a function library (its kernel prefetching the next vector's frames,
    spread through its code: gidsym.codegen.simd.prefetch_slots) compiled for 2, 4 and 8 frames
    per vector whatever this CPU has, with AddressSanitizer and UBSan, on exact-size heap arrays:
    every prefetched address lies in the frames of the calling range of an array the driver reads
    or writes (one to three ranges, split as the threads split), no access past an array, the
    outputs bitwise the scalar driver's (T = 1..40, tails and partial ranges). vjp + W of the
    kinematics: 14 streams, a line's prefetch dropped for the narrower widths; jvp of the loads:
    inputs of which the kernel reads a few values (copied one by one) and inputs it does not read
    (not prefetched)."""
    chain = gidsym.lower_limb()
    f = reduced_function(chain, wrt, kind, value=value)
    lib = c_derivatives.compiled(f, chain, march="native")  # one lanes unit, no runtime dispatch
    folder = lib.library.built.folder
    name = next(folder.glob("*_lanes.c")).name[:-len("_lanes.c")]
    fname = str(f.name())
    ins, outs = lib.library.ports(fname)
    lanes = (folder / f"{name}_lanes.c").read_text()
    assert lanes.count("__builtin_prefetch(pf[") > 0
    main = (_FN_HARNESS.replace("FN", fname).replace("@SIN@", ", ".join(str(p.nnz) for p in ins))
            .replace("@SOUT@", ", ".join(str(p.nnz) for p in outs))
            .replace("@PERFRAME@", ", ".join(str(int(p.per_frame)) for p in ins)))
    scalar = [p.name for p in folder.glob("*.c") if not p.name.endswith(("_lanes.c", "_threads.c"))]
    cc = find_compiler()
    flags = ["-std=c99", "-O0", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
    for W in (2, 4, 8):
        src = f"#define NIN {len(ins)}\n#define NOUT {len(outs)}\n" + main.replace("@LANES@", forced_width(lanes, W))
        (tmp_path / f"h{W}.c").write_text(src)
        res = subprocess.run([*cc.command, *flags, f"-I{folder}", f"h{W}.c", *[str(folder / s) for s in scalar],
                              "-o", f"h{W}", "-lm"], cwd=tmp_path, capture_output=True, text=True)
        assert res.returncode == 0, res.stderr[-3000:]
        res = subprocess.run([f"./h{W}"], cwd=tmp_path, capture_output=True, text=True)
        assert res.returncode == 0 and f"ok lanes={W} prefetches=" in res.stdout, (W, res.stdout, res.stderr[-3000:])
        assert int(res.stdout.split("prefetches=")[1]) > 0, res.stdout
