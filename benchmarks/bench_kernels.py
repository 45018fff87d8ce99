"""Benchmark: the plain call's whole-chain kernel alone, in L1, per operation: the full body's in
chunks (gidsym.codegen.lane_schedule, as the library builds it), the same printed as one
function in CasADi's order (as before the chunks), and the lower limb's kernel five times over
(five kernels of about 1000 instructions: as many operations as the full body's).

    python benchmarks/bench_kernels.py            # AVX2 (x86-64 gcc): the default build's variant

Each kernel is called on one block of inputs that stays in L1 (values 0.3-0.4, its prefetches
pointing into the same block), in 40 rounds alternating the three, best of each: ns per vector
of 4 frames and ns per operation (CasADi's operation count). What it tells: how fast the
kernel's instructions run once the driver's transposes and memory are taken away, and whether
one long straight-line function costs more per operation than short ones
(benchmarks/RESULTS.md, 2026-12-24 08:40-09:30).

Then the full body's chunks (five functions of three segments: the right leg, the left leg,
the right arm, the left arm, head-trunk-pelvis), each called again and again, the five in
turn, and chunks 0, 0, 2, 2, 4 in turn (what sharing one function between the two legs and one
between the two arms would run: the library does not do it), per chunk call, on one block of
inputs and one array of the values passed between chunks: how much the amount of distinct
straight-line code executed per vector costs.
"""

from __future__ import annotations

import platform
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import gidsym  # noqa: E402
from gidsym.backends.casadi_model import count_operations  # noqa: E402
from gidsym.codegen.function_lanes import functions_context  # noqa: E402
from gidsym.codegen.library import chain_context, model_functions  # noqa: E402

MAIN = r"""
#include <stdio.h>
#include <time.h>
void bench_fb_chunked(const double* a, double* r, const double* const* pf);
void bench_fb_mono(const double* a, double* r, const double* const* pf);
void bench_ll(const double* a, double* r, const double* const* pf);
void bench_chunk(int c, const double* a, double* r, const double* const* pf, double* s);
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
static double a15[%(in15)d * 4] __attribute__((aligned(64))), r15[%(out15)d * 4] __attribute__((aligned(64)));
static double a3[5][%(in3)d * 4] __attribute__((aligned(64))), r3[5][%(out3)d * 4] __attribute__((aligned(64)));
int main(void) {
  const double* pf[64];
  double b[3] = {1e9, 1e9, 1e9}, t0, d;
  int i, j, k, R = 20000;
  for (i = 0; i < %(in15)d * 4; ++i) a15[i] = 0.3 + 0.001 * (i %% 97);
  for (j = 0; j < 5; ++j) for (i = 0; i < %(in3)d * 4; ++i) a3[j][i] = 0.3 + 0.001 * (i %% 97) + 0.01 * j;
  for (k = 0; k < 64; ++k) pf[k] = a15;
  for (k = 0; k < 40; ++k) {
    t0 = now(); for (i = 0; i < R; ++i) bench_fb_chunked(a15, r15, pf); d = (now() - t0) / R; if (d < b[0]) b[0] = d;
    t0 = now(); for (i = 0; i < R; ++i) bench_fb_mono(a15, r15, pf); d = (now() - t0) / R; if (d < b[1]) b[1] = d;
    t0 = now(); for (i = 0; i < R; ++i) for (j = 0; j < 5; ++j) bench_ll(a3[j], r3[j], pf);
    d = (now() - t0) / R; if (d < b[2]) b[2] = d;
  }
  printf("%%-55s %%8.0f ns/vector  %%.3f ns/operation\n", "full body, in chunks (%(ops15)d operations)",
         1e9 * b[0], 1e9 * b[0] / %(ops15)d);
  printf("%%-55s %%8.0f ns/vector  %%.3f ns/operation\n", "full body, one function, CasADi's order",
         1e9 * b[1], 1e9 * b[1] / %(ops15)d);
  printf("%%-55s %%8.0f ns/vector  %%.3f ns/operation\n", "lower limb x 5 (5 x %(ops3)d operations)",
         1e9 * b[2], 1e9 * b[2] / (5.0 * %(ops3)d));
  printf("chunked / one function: %%.2f; one function / lower limb x 5, per operation: %%.2f\n",
         b[0] / b[1], (b[1] / %(ops15)d) / (b[2] / (5.0 * %(ops3)d)));
  if (%(chunks)d == 5) {
    static double s[256 * 4] __attribute__((aligned(64)));
    const char* seq[] = {"0", "1", "2", "3", "4", "01234", "00224"};
    double c[7] = {1e9, 1e9, 1e9, 1e9, 1e9, 1e9, 1e9};
    int q, L;
    for (k = 0; k < 25; ++k)
      for (q = 0; q < 7; ++q) {
        for (L = 0; seq[q][L]; ++L) {}
        t0 = now();
        for (i = 0; i < R; ++i) for (j = 0; j < L; ++j) bench_chunk(seq[q][j] - '0', a15, r15, pf, s);
        d = (now() - t0) / R / L; if (d < c[q]) c[q] = d;
      }
    printf("full body chunks, ns a call: each alone %%.0f %%.0f %%.0f %%.0f %%.0f; the five in turn %%.0f; "
           "0 0 2 2 4 in turn (legs and arms sharing code) %%.0f\n",
           1e9 * c[0], 1e9 * c[1], 1e9 * c[2], 1e9 * c[3], 1e9 * c[4], 1e9 * c[5], 1e9 * c[6]);
  }
  return 0;
}
"""

WRAP = """
#include "%(lanes)s"
%(mono)s
void bench_%(tag)s(const double* a, double* r, const double* const* pf) {
  gidsym_kernel_0((const gidsym_va*)a, (gidsym_va*)r, (const double* volatile const*)pf);
}
%(mono_wrap)s
%(chunk_wrap)s
"""


def main() -> None:
    if platform.machine() not in ("x86_64", "AMD64"):
        print("bench_kernels: the AVX2 variant exists on x86-64 only; skipped")
        return
    with tempfile.TemporaryDirectory(prefix="gidsym-kernels-") as tmp:
        work = Path(tmp)
        info = {}
        n_chunks = 0
        for tag, chain in (("fb", gidsym.full_body()), ("ll", gidsym.lower_limb())):
            solver = gidsym.compile(chain, cache_dir=str(work / "cache"))
            folder = Path(solver.library.built.folder)
            lanes = next(folder.glob("*_lanes_avx2.c"))
            fn = model_functions(chain, "quaternion", "lean", chain.name)[0]
            ctx = functions_context([fn], chain_context(chain))[0]  # CasADi's order, one function
            mono = str(ctx["kernel"]).replace("gidsym_kernel_0", "gidsym_kernel_mono") if tag == "fb" else ""
            mono_wrap = ("void bench_fb_mono(const double* a, double* r, const double* const* pf) {\n"
                         "  gidsym_kernel_mono((const gidsym_va*)a, (gidsym_va*)r, (const double* volatile const*)pf);\n}"
                         if tag == "fb" else "")
            chunks = len(re.findall(r"static void gidsym_kernel_0_c\d+\(", lanes.read_text()))
            chunk_wrap = ""
            if tag == "fb" and chunks:
                calls = "\n".join(f"  case {c}: gidsym_kernel_0_c{c}((const gidsym_va*)a, (gidsym_va*)r, "
                                  f"(const double* volatile const*)pf, (gidsym_v*)s); break;" for c in range(chunks))
                chunk_wrap = ("void bench_chunk(int c, const double* a, double* r, const double* const* pf, double* s) {\n"
                              f"  switch (c) {{\n{calls}\n  default: break;\n  }}\n}}")
            if tag == "fb":
                n_chunks = chunks
            src = work / f"wrap_{tag}.c"
            src.write_text(WRAP % {"lanes": lanes, "mono": mono, "tag": "fb_chunked" if tag == "fb" else "ll",
                                   "mono_wrap": mono_wrap, "chunk_wrap": chunk_wrap})
            objs = [str(p) for p in folder.glob("*.o") if "lanes" not in p.name and "threads" not in p.name]
            subprocess.run(["gcc", "-std=gnu99", "-O3", "-fno-math-errno", "-c", str(src), "-o", str(work / f"{tag}.o")],
                           check=True)
            info[tag] = (int(ctx["in_size"]), int(ctx["out_size"]), count_operations(fn.function), objs)
        (work / "main.c").write_text(MAIN % {"in15": info["fb"][0], "out15": info["fb"][1], "ops15": info["fb"][2],
                                             "in3": info["ll"][0], "out3": info["ll"][1], "ops3": info["ll"][2],
                                             "chunks": n_chunks})
        exe = work / "bench"
        subprocess.run(["gcc", "-O2", str(work / "main.c"), str(work / "fb.o"), str(work / "ll.o"),
                        *info["fb"][3], *info["ll"][3], "-o", str(exe), "-lm", "-pthread"], check=True)
        print("# the plain call's kernel alone, in L1, AVX2 (4 frames a vector), one thread; best of 40 rounds")
        print(subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout, end="")


if __name__ == "__main__":
    main()
