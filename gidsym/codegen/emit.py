"""Emission of C sources: per-frame functions, batch drivers, headers, the standalone folder.

Text only: nothing here compiles (:mod:`gidsym.compiled.build` does) or runs anything.

A *kernel* is one per-frame ``casadi.Function`` plus, for each input, whether it is given per
frame or once for the whole batch (a constant), and the documentation of every slot (shape,
frame, unit). From a list of kernels :func:`library_sources` writes

* ``NAME.c`` (or one ``NAME_<function>.c`` per kernel when ``split``): CasADi's
  ``CodeGenerator`` output, its version line normalised and its unused parameters marked, so
  that it builds with ``-std=c99 -Wall -Wextra -Werror -pedantic`` and is byte-identical run
  after run;
* ``NAME_batch.c``: per kernel ``F_batch(t0, t1, in, out, iw, w)``, a loop over the frames
  ``t0 <= t < t1`` of arrays laid out frame outermost (per-frame slot ``i`` of ``S_i`` values
  per frame at ``in[i] + t * S_i``, constants at ``in[i]``), and ``F_batch_work``;
* ``NAME.h``: the slot tables (name, shape, size, per-frame or constant, frame, unit,
  meaning), index/size enums and the declarations.

:func:`threads_source` adds ``NAME_threads.c`` (POSIX threads, contiguous frame blocks, an
optional unit-quaternion check) for the library Python loads. :func:`folder_sources` is the
standalone folder of a chain: the above for the chain's model (functions ``NAME`` → F, M and
``NAME_scs`` → F, M, F_scs, M_scs), ``example.c`` with ``example_input.csv``, a ``Makefile``
and a ``CMakeLists.txt``, a ``README.md``. Every file comes from a template of ``templates/``
and says so in its first lines, with the chain file hash.
"""

from __future__ import annotations

import hashlib
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import casadi as ca
import numpy as np

from ..core import spatial as sp
from ..errors import ChainError, InputError
from .._fs import write_atomic
from ..model.chain import Chain
from ..core.signature import Signature, Slot
from .templates import render
from ..backends.casadi_model import SymbolicModel, count_operations

#: Names that cannot be C identifiers of the emitted code.
C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto if "
    "inline int long register restrict return short signed sizeof static struct switch typedef "
    "union unsigned void volatile while _Bool _Complex _Imaginary main".split()
)
_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")

#: Identifiers of the C library the emitted code includes (C99 math.h, stdio.h, stdlib.h,
#: string.h; POSIX pthread.h with the sched.h and time.h it brings: glibc's declarations under
#: ``-std=c99``, listed with ``gcc -aux-info``, plus their macros, types and objects). A function
#: or library of that name would redefine them ("conflicting types for 'sqrt'").
C_LIBRARY = frozenset("""
    BUFSIZ CLOCKS_PER_SEC CLOCK_MONOTONIC CLOCK_REALTIME EOF EXIT_FAILURE EXIT_SUCCESS FILE
    FILENAME_MAX FOPEN_MAX FP_ILOGB0 FP_ILOGBNAN FP_INFINITE FP_NAN FP_NORMAL FP_SUBNORMAL FP_ZERO
    HUGE_VAL HUGE_VALF HUGE_VALL INFINITY L_tmpnam MATH_ERREXCEPT MATH_ERRNO MB_CUR_MAX NAN NULL
    RAND_MAX SEEK_CUR SEEK_END SEEK_SET TMP_MAX abort abs acos acosf acosh acoshf acoshl acosl
    asctime asctime_r asin asinf asinh asinhf asinhl asinl assert atan atan2 atan2f atan2l atanf
    atanh atanhf atanhl atanl atexit atof atoi atol atoll bsearch calloc cbrt cbrtf cbrtl ceil ceilf
    ceill clearerr clock clock_getres clock_gettime clock_settime clock_t clockid_t copysign
    copysignf copysignl cos cosf cosh coshf coshl cosl ctermid ctime ctime_r daylight difftime div
    div_t double_t erf erfc erfcf erfcl erff erfl errno exit exp exp2 exp2f exp2l expf expl expm1
    expm1f expm1l fabs fabsf fabsl fclose fdim fdimf fdiml fdopen feof ferror fflush fgetc fgetpos
    fgets fileno float_t flockfile floor floorf floorl fma fmaf fmal fmax fmaxf fmaxl fmin fminf
    fminl fmod fmodf fmodl fopen fpclassify fpos_t fprintf fputc fputs fread free freopen frexp
    frexpf frexpl fscanf fseek fsetpos ftell ftrylockfile funlockfile fwrite getc getc_unlocked
    getchar getchar_unlocked getenv gets gmtime gmtime_r hypot hypotf hypotl ilogb ilogbf ilogbl
    isfinite isgreater isgreaterequal isinf isless islessequal islessgreater isnan isnormal
    isunordered labs ldexp ldexpf ldexpl ldiv ldiv_t lgamma lgammaf lgammal llabs lldiv lldiv_t
    llrint llrintf llrintl llround llroundf llroundl localtime localtime_r log log10 log10f log10l
    log1p log1pf log1pl log2 log2f log2l logb logbf logbl logf logl lrint lrintf lrintl lround
    lroundf lroundl main malloc math_errhandling mblen mbstowcs mbtowc memchr memcmp memcpy memmove
    memset mktime modf modff modfl nan nanf nanl nanosleep nearbyint nearbyintf nearbyintl nextafter
    nextafterf nextafterl nexttoward nexttowardf nexttowardl offsetof pclose perror pid_t popen pow
    powf powl printf ptrdiff_t putc putc_unlocked putchar putchar_unlocked puts qsort rand rand_r
    realloc remainder remainderf remainderl remove remquo remquof remquol rename rewind rint rintf
    rintl round roundf roundl scalbln scalblnf scalblnl scalbn scalbnf scalbnl scanf
    sched_get_priority_max sched_get_priority_min sched_getparam sched_getscheduler sched_param
    sched_rr_get_interval sched_setparam sched_setscheduler sched_yield setbuf setvbuf sigevent
    signbit signgam sin sinf sinh sinhf sinhl sinl size_t snprintf sprintf sqrt sqrtf sqrtl srand
    sscanf stderr stdin stdout strcat strchr strcmp strcoll strcpy strcspn strerror strftime strlen
    strncat strncmp strncpy strpbrk strrchr strspn strstr strtod strtof strtok strtok_r strtol
    strtold strtoll strtoul strtoull strxfrm system tan tanf tanh tanhf tanhl tanl tgamma tgammaf
    tgammal time time_t timer_create timer_delete timer_getoverrun timer_gettime timer_settime
    timer_t timespec timezone tm tmpfile tmpnam trunc truncf truncl tzname tzset ungetc va_list
    vfprintf vfscanf vprintf vscanf vsnprintf vsprintf vsscanf wchar_t wcstombs wctomb
""".split())
#: Identifiers of the templates' own C code that a function of that name would collide with or
#: be shadowed by (the locals of the batch drivers, the example program's helpers, its file).
C_TEMPLATE_NAMES = frozenset("main read_line segment_names expected_header N_COLUMNS arg res t t0 t1 in out "
                             "iw w mem example".split())
#: Prefixes of identifiers of CasADi's runtime, gidsym's templates and POSIX threads.
C_RESERVED_PREFIXES = ("casadi_", "gidsym_", "pthread_", "PTHREAD_", "__")

#: Number of frames in the example input of a standalone folder.
EXAMPLE_FRAMES = 4


@dataclass(frozen=True)
class Port:
    """One input or output slot of a kernel: ``rows × cols`` with ``nnz`` stored values."""

    name: str
    rows: int
    cols: int
    nnz: int
    per_frame: bool
    frame: str = "-"
    unit: str = "-"
    description: str = ""

    @property
    def shape(self) -> str:
        return f"{self.rows}x{self.cols}"

    @property
    def dense(self) -> bool:
        return self.nnz == self.rows * self.cols


@dataclass(frozen=True)
class Kernel:
    """A per-frame function and the layout of its slots in a batch."""

    function: ca.Function
    inputs: Tuple[Port, ...]
    outputs: Tuple[Port, ...]
    doc: str = ""

    @property
    def name(self) -> str:
        return str(self.function.name())


def check_identifier(kind: str, name: str, symbol: bool = True, error: type = ValueError) -> str:
    """``name`` if it is a C identifier and, for a ``symbol`` (a function or library prefix),
    none of the C library's or the emitted code's own identifiers; else ``error`` naming
    ``kind`` (e.g. the chain file field it comes from) and why."""
    if not isinstance(name, str) or not _IDENT.match(name) or name in C_KEYWORDS:
        raise error(f"{kind} {name!r}: expected a C identifier (letters, digits, _; not a C keyword)")
    if symbol:
        why = None
        if name in C_LIBRARY:
            why = "is an identifier of the C library the generated code includes (math.h, stdio.h, stdlib.h, string.h, pthread.h)"
        elif name in C_TEMPLATE_NAMES:
            why = "is a name of the generated code itself (batch drivers, example program)"
        elif name.startswith(C_RESERVED_PREFIXES):
            why = f"starts with a prefix reserved for CasADi's, gidsym's and POSIX threads' symbols ({', '.join(C_RESERVED_PREFIXES)})"
        if why:
            raise error(f"{kind} {name!r} {why}: the C code would not build; choose another name")
    return name


def check_c_name(chain: Chain, name: Optional[str]) -> str:
    """The C symbol prefix of a chain's generated code: ``name``, else the chain's name;
    :class:`~gidsym.errors.ChainError` naming where it comes from when it cannot be one."""
    if name is None:
        return check_identifier(
            "chain name (the chain file's 'name' field; pass name= / --name to use another C prefix)",
            chain.name, error=ChainError)
    return check_identifier("C name (name= / --name)", name, error=ChainError)


def make_kernel(
    f: ca.Function,
    per_frame: Iterable[str],
    slots: Optional[Mapping[str, Slot]] = None,
    doc: str = "",
) -> Kernel:
    """Describe ``f`` as a kernel. ``per_frame``: names of its inputs given once per frame (the
    others are constants); ``slots``: optional documentation (frame, unit, meaning) by name."""
    check_identifier("function name", f.name())
    names_in = list(f.name_in())
    per_frame = set(per_frame)
    unknown = sorted(per_frame - set(names_in))
    if unknown:
        raise ValueError(f"function {f.name()!r}: per-frame input(s) {unknown} are not inputs (inputs: {names_in})")
    slots = slots or {}

    def port(name: str, sp_: ca.Sparsity, pf: bool) -> Port:
        check_identifier(f"slot of function {f.name()!r}", name, symbol=False)
        s = slots.get(name)
        return Port(name, sp_.size1(), sp_.size2(), sp_.nnz(), pf,
                    s.frame if s else "-", s.unit if s else "-", s.description if s else "")

    ins = tuple(port(nm, f.sparsity_in(i), nm in per_frame) for i, nm in enumerate(names_in))
    outs = tuple(port(nm, f.sparsity_out(i), True) for i, nm in enumerate(f.name_out()))
    return Kernel(f, ins, outs, doc)


# -- CasADi's code generator, normalised -------------------------------------------------------

_VERSION_LINE = re.compile(r"^/\* This file was automatically generated by CasADi [0-9][^\s]*\.", re.M)
_FUNC_DEF = re.compile(r"^(?:static |CASADI_SYMBOL_EXPORT )*[A-Za-z_][\w \*]*?\b\w+\((?P<params>[^()]*)\)\s*\{\s*$")


_HELPER_DEF = re.compile(r"^casadi_real (casadi_\w+)\(casadi_real x\) \{", re.M)


def normalise_casadi(code: str) -> str:
    """CasADi's output made deterministic and warning-free: the version banner line loses the
    version number, every function parameter the body does not use gets ``(void)p;``, and
    CasADi's one-line helpers (``casadi_sq``: exported as ``NAME__sq`` otherwise) are made
    ``static``, so that the file also builds with ``-Wmissing-prototypes``."""
    code = _VERSION_LINE.sub("/* This file was automatically generated by CasADi.", code)
    code = _HELPER_DEF.sub(r"static casadi_real \1(casadi_real x) {", code)
    lines = code.split("\n")
    out: List[str] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        m = _FUNC_DEF.match(line)
        if m:
            params = []
            for p in m.group("params").split(","):
                words = re.findall(r"\w+", p)
                if words and words != ["void"]:
                    params.append(words[-1])
            # the body ends at the first line "}" (CasADi puts it in column 0)
            j = i + 1
            while j < len(lines) and lines[j] != "}":
                j += 1
            body = "\n".join(lines[i + 1:j])
            unused = [p for p in params if not re.search(rf"\b{p}\b", body)]
            if unused:
                out.append("  " + " ".join(f"(void){p};" for p in unused))
        i += 1
    return "\n".join(out)


_SZ_MACRO = re.compile(r"#define (\w+)_SZ_(ARG|RES|IW|W) (\d+)")


def casadi_code(functions: Sequence[ca.Function], prefix: str, basename: str) -> Tuple[str, str, Dict[str, Dict[str, int]]]:
    """CasADi's C and header for ``functions`` in one translation unit (internal symbols
    prefixed), normalised; and the work sizes ``{function: {ARG, RES, IW, W}}`` it declares."""
    cg = ca.CodeGenerator(f"{basename}.c", {"with_header": True, "prefix": prefix})
    for f in functions:
        cg.add(f)
    with tempfile.TemporaryDirectory(prefix="gidsym-cg-") as tmp:
        cg.generate(tmp + "/")
        code = Path(tmp, f"{basename}.c").read_text()
        header = Path(tmp, f"{basename}.h").read_text()
    sizes: Dict[str, Dict[str, int]] = {}
    for fname, what, value in _SZ_MACRO.findall(header):
        sizes.setdefault(fname, {})[what] = int(value)
    for f in functions:
        if set(sizes.get(f.name(), {})) != {"ARG", "RES", "IW", "W"}:
            raise RuntimeError(f"CasADi's header does not declare the work sizes of {f.name()!r}")
    return normalise_casadi(code).rstrip() + "\n", normalise_casadi(header).rstrip() + "\n", sizes


# -- library sources -----------------------------------------------------------------------------


def _unloaded(k: Kernel, chain: Optional[Mapping[str, object]]) -> List[Dict[str, object]]:
    """The loads of ``k`` whose cop the batch driver moves to the proximal point of the loaded
    segment in a frame where it has a NaN and grf = grm = 0 exactly (a swing phase: the rule
    of :func:`gidsym.backends.batch.prepare`), with the slot indices it needs."""
    if not chain:
        return []
    idx = {p.name: i for i, p in enumerate(k.inputs) if p.per_frame}
    out = []
    for load in chain.get("loads", ()):  # type: ignore[union-attr]
        names = [f"cop_{load['name']}", f"grf_{load['name']}", f"grm_{load['name']}", "p"]
        if all(nm in idx for nm in names):
            out.append({"load": load["name"], "segment": load["segment"], "segment_name": load["segment_name"],
                        "cop": idx[names[0]], "grf": idx[names[1]], "grm": idx[names[2]], "p": idx["p"]})
    return out


def _kernel_context(k: Kernel, sizes: Mapping[str, int], chain: Optional[Mapping[str, object]] = None) -> Dict[str, object]:
    return {
        "unloaded": _unloaded(k, chain),
        "name": k.name,
        "doc": k.doc or f"CasADi function {k.name}",
        "inputs": k.inputs,
        "outputs": k.outputs,
        "sparse_outputs": [p.name for p in k.outputs if not p.dense],
        "operations": count_operations(k.function) if k.function.is_a("SXFunction") else "n/a (not an SX function)",
        "sz_arg": sizes["ARG"],
        "sz_res": sizes["RES"],
        "sz_iw": sizes["IW"],
        "sz_w": sizes["W"],
    }


def _check_kernels(kernels: Sequence[Kernel], name: str) -> None:
    check_identifier("library name", name)
    seen = set()
    for k in kernels:
        if k.name in seen:
            raise ValueError(f"two functions named {k.name!r}")
        seen.add(k.name)
    reserved = {f"{name}_run"} | {f"{k.name}_batch" for k in kernels} | {f"{k.name}_batch_work" for k in kernels}
    clash = sorted(seen & reserved)
    if clash:
        raise ValueError(f"function name(s) {clash} clash with the batch drivers' symbols")
    if not kernels:
        raise ValueError("no functions to emit")


def library_sources(
    kernels: Sequence[Kernel],
    name: str,
    origin: str,
    chain: Optional[Mapping[str, object]] = None,
    title: str = "",
    description: Sequence[str] = (),
    split: bool = False,
) -> Dict[str, str]:
    """``{filename: text}`` of ``NAME.h``, the per-frame C (``NAME.c``, or ``NAME_<f>.c`` per
    kernel when ``split``, so that they compile in parallel) and ``NAME_batch.c``.

    ``origin`` names what the code was generated for (it goes into every banner); ``chain``:
    the template context of a chain (segments, default BSPs) or None for generic functions.
    """
    _check_kernels(kernels, name)
    groups = [[k] for k in kernels] if split else [list(kernels)]
    files: Dict[str, str] = {}
    headers: List[str] = []
    sizes: Dict[str, Dict[str, int]] = {}
    for group in groups:
        base = f"{name}_{group[0].name}" if split else name
        prefix = f"{base}_"
        code, header, sz = casadi_code([k.function for k in group], prefix, base)
        sizes.update(sz)
        files[f"{base}.c"] = render(
            "functions.c.j2", origin=origin, function_names=[k.name for k in group], casadi_code=code,
            header=f"{name}.h",
        )
        headers.append(header)
    ctx = dict(
        origin=origin,
        name=name,
        kernels=[_kernel_context(k, sizes[k.name], chain) for k in kernels],
        chain=chain,
    )
    files[f"{name}.h"] = render(
        "header.h.j2",
        guard=f"GIDSYM_{name.upper()}_H",
        title=title or f"{name}: batch evaluation of {', '.join(k.name for k in kernels)}",
        description=list(description),
        casadi_header="\n".join(h.rstrip() for h in headers),
        **ctx,
    )
    files[f"{name}_batch.c"] = render("batch.c.j2", **ctx)
    return files


def threads_source(kernels: Sequence[Kernel], name: str, origin: str, lanes: bool = False) -> str:
    """``NAME_threads.c``: ``NAME_run(fn, T, in, out, threads, q, q_size, q_tol, &bad, &n_bad)``.
    ``lanes``: run the ``F_batch_lanes`` drivers of ``NAME_lanes.c`` (frames split at
    multiples of their vector width)."""
    return render(
        "threads.c.j2", origin=origin, name=name,
        kernels=[{"name": k.name, "batch": f"{k.name}_batch_lanes" if lanes else f"{k.name}_batch"} for k in kernels],
        lanes_fn=f"{name}_lanes" if lanes else None,
    )


def source_hash(functions: Sequence[ca.Function]) -> str:
    """SHA-256 of CasADi's serialisation of ``functions`` (the origin of generic libraries)."""
    h = hashlib.sha256()
    for f in functions:
        h.update(f.serialize().encode() + b"\0")
    return h.hexdigest()


# -- the model of a chain ------------------------------------------------------------------------


def model_kernels(chain: Chain, entry: str = "quaternion", form: str = "lean", name: Optional[str] = None) -> List[Kernel]:
    """The chain's two per-frame functions: ``NAME`` (F, M) and ``NAME_scs`` (F, M, F_scs, M_scs),
    BSPs and gravity as constant inputs, kinematics and loads per frame."""
    name = check_c_name(chain, name)
    model = SymbolicModel(chain, form=form, entry=entry)
    kernels = []
    for scs, fname in ((False, name), (True, f"{name}_scs")):
        sig = model.signature(bsp="input", scs=scs)
        f = model.function(bsp="input", scs=scs, name=fname)
        slots = {s.name: s for s in sig.inputs + sig.outputs}
        outs = "F, M" + (", F_scs, M_scs" if scs else "")
        doc = (f"proximal wrenches {outs} of the {chain.n} segments of chain {chain.name!r} "
               f"(entry {entry!r}, form {form!r})")
        kernels.append(make_kernel(f, [s.name for s in sig.inputs if s.per_frame], slots, doc))
    return kernels


def _c_double(x: float) -> str:
    if np.isnan(x):
        return "NAN"
    return repr(float(x))


def chain_context(chain: Chain) -> Dict[str, object]:
    """Template context of a chain: segments (name, parent, loads) and default BSPs as C text."""
    b = chain.bsp_arrays()
    I = b["inertia"]
    inertia6 = np.stack([I[:, 0, 0], I[:, 1, 1], I[:, 2, 2], I[:, 0, 1], I[:, 0, 2], I[:, 1, 2]], axis=1)
    return {
        "n": chain.n,
        "name": chain.name,
        "segments": [
            {"name": nm, "parent": chain.parent_name(i) or "(root)", "loads": ", ".join(chain.segment_loads[i]) or "-"}
            for i, nm in enumerate(chain.names)
        ],
        "mass": [_c_double(x) for x in b["mass"]],
        "com": [[_c_double(x) for x in row] for row in b["com"]],
        "inertia": [[_c_double(x) for x in row] for row in inertia6],
        "free": chain.free_fields(),
        "loads": [{"name": ld, "segment": i, "segment_name": chain.names[i]} for ld, i in chain.loads.items()],
    }


def chain_origin(chain: Chain, entry: str, form: str) -> str:
    """What generated code is for, in every banner. The hash is :meth:`Chain.content_hash`: the
    SHA-256 of the chain's canonical text (``chain.to_toml()``), not of the file it was read
    from (comments, layout and number formatting do not change it; ``sha256sum`` of the file
    differs unless the file is ``chain.save``'s output)."""
    return (f"chain {chain.name!r} (canonical chain sha256 {chain.content_hash()}), "
            f"entry {entry!r}, form {form!r}")


def _description(chain: Chain, entry: str) -> List[str]:
    return [
        "The generic 3D inverse dynamic method (Dumas, Aissaoui & de Guise 2004) for chain",
        f"{chain.name!r}, entry point {entry!r}: the wrench [F; M] exerted ON each segment AT its",
        "proximal point P_i BY its proximal neighbour, in the ICS (and in the segment's SCS).",
        "Loads (cop, grf, grm) are the measured action ON the segment BY the environment.",
    ]


def model_library_sources(chain: Chain, entry: str = "quaternion", form: str = "lean",
                          name: Optional[str] = None) -> Tuple[List[Kernel], Dict[str, str]]:
    """Kernels and ``{NAME.h, NAME.c, NAME_batch.c}`` of a chain's model."""
    kernels = model_kernels(chain, entry, form, name)
    name = check_c_name(chain, name)
    files = library_sources(
        kernels, name, chain_origin(chain, entry, form), chain=chain_context(chain),
        title=f"{name}: inverse dynamics of chain {chain.name!r} over batches of frames",
        description=_description(chain, entry),
    )
    return kernels, files


# -- the standalone folder -------------------------------------------------------------------------


def example_inputs(chain: Chain, entry: str = "quaternion", T: int = EXAMPLE_FRAMES) -> Dict[str, np.ndarray]:
    """Deterministic batch inputs for the example program (not a motion: random but valid
    states, unit quaternions with consistent derivatives), rounded to 9 significant digits."""
    rng = np.random.default_rng(2004)
    n = chain.n
    q = rng.normal(size=(T, n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    omega = rng.uniform(-3, 3, (T, n, 3))
    alpha = rng.uniform(-20, 20, (T, n, 3))
    Q = tuple(q[..., k] for k in range(4))
    W = (0.0 * omega[..., 0],) + tuple(omega[..., k] for k in range(3))
    A = (0.0 * alpha[..., 0],) + tuple(alpha[..., k] for k in range(3))
    qd = tuple(0.5 * x for x in sp.quat_mul(W, Q))
    qdd = tuple(0.5 * (a + b) for a, b in zip(sp.quat_mul(A, Q), sp.quat_mul(W, qd)))
    arrays: Dict[str, np.ndarray] = {
        "p": rng.uniform(-1, 1, (T, n, 3)),
        "q": q,
    }
    if entry == "quaternion":
        arrays.update(pddot=rng.uniform(-10, 10, (T, n, 3)), qdot=np.stack(qd, -1), qddot=np.stack(qdd, -1))
    else:
        arrays.update(omega=omega, alpha=alpha, acom=rng.uniform(-10, 10, (T, n, 3)))
    for load in chain.loads:
        arrays[f"cop_{load}"] = rng.uniform(-0.5, 0.5, (T, 3))
        arrays[f"grf_{load}"] = rng.uniform(-100, 100, (T, 3)) + np.array([0.0, 0.0, 700.0])
        arrays[f"grm_{load}"] = rng.uniform(-5, 5, (T, 3))
    out = {k: np.array([[float(f"{x:.9g}") for x in row] for row in v.reshape(T, -1)]).reshape(v.shape)
           for k, v in arrays.items()}
    out["gravity"] = np.array([0.0, 0.0, -9.81])
    return out


def example_csv(chain: Chain, entry: str, origin: str) -> Tuple[str, List[str]]:
    """The example input as CSV text (a ``#`` banner, a header, one row per frame: the per-frame
    slots in slot order, then the gravity) and its column names."""
    sig = Signature(chain, entry=entry)
    data = example_inputs(chain, entry)
    cols: List[str] = []
    blocks = []
    for s in sig.inputs:
        if s.per_frame:
            cols += s.component_names(chain)
            blocks.append(data[s.name].reshape(EXAMPLE_FRAMES, -1))
    cols += ["gravity.x", "gravity.y", "gravity.z"]
    blocks.append(np.tile(data["gravity"], (EXAMPLE_FRAMES, 1)))
    table = np.concatenate(blocks, axis=1)
    lines = [
        "# GENERATED FILE: DO NOT EDIT. Written by gidsym (gidsym/backends/c_emit.py, example_csv)",
        f"# for {origin}.",
        "# One row per frame: the per-frame inputs in the batch layout of the header, then gravity.",
        ",".join(cols),
    ]
    lines += [",".join(f"{x:.9g}" for x in row) for row in table]
    return "\n".join(lines) + "\n", cols


def folder_sources(chain: Chain, entry: str = "quaternion", form: str = "lean",
                   name: Optional[str] = None) -> Dict[str, str]:
    """``{filename: text}`` of the standalone folder of a chain (see the module docstring)."""
    name = check_c_name(chain, name)
    kernels, files = model_library_sources(chain, entry, form, name)
    origin = chain_origin(chain, entry, form)
    csv, cols = example_csv(chain, entry, origin)
    sig = Signature(chain, entry=entry)
    per_frame = [{"name": s.name, "size": s.size(chain.n)} for s in sig.inputs if s.per_frame]
    k0 = kernels[0]
    ctx = dict(origin=origin, name=name, chain=chain_context(chain), entry=entry,
               columns=",".join(cols), n_columns=len(cols), per_frame=per_frame,
               inputs=[p.name for p in k0.inputs], sources=[f"{name}.c", f"{name}_batch.c"])
    files["example.c"] = render("example.c.j2", **ctx)
    files["example_input.csv"] = csv
    files["Makefile"] = render("Makefile.j2", **ctx)
    files["CMakeLists.txt"] = render("CMakeLists.txt.j2", **ctx)
    files["README.md"] = render("README.md.j2", kernels=[{"name": k.name, "doc": k.doc} for k in kernels], **ctx)
    return dict(sorted(files.items()))


#: What the first lines of every file gidsym generates say (the banners of ``templates/``).
GENERATED_MARK = "GENERATED FILE: DO NOT EDIT. Written by gidsym"


def is_generated(path: Path) -> bool:
    """Whether ``path`` is a file gidsym generated (its banner in the first lines)."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(512).decode("utf-8", "replace")
    except OSError:
        return False
    return GENERATED_MARK in head


def emit(chain: Chain, out_dir: Union[str, Path], entry: str = "quaternion", form: str = "lean",
         name: Optional[str] = None) -> List[Path]:
    """Write the standalone folder of ``chain`` into ``out_dir`` (each file atomically).

    ``out_dir`` is created if needed. An existing folder must be empty or one gidsym wrote (it
    holds files with gidsym's banner): files gidsym generated there before and that this chain
    does not have (another name, another chain) are removed; other files (build products, the
    user's) are left alone. A folder of other files only, or a path that is a file, raises
    :class:`~gidsym.errors.InputError`."""
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"output folder {out}: exists and is not a folder; give a new or empty folder")
    files = folder_sources(chain, entry, form, name)
    stale: List[Path] = []
    if out.is_dir():
        entries = list(out.iterdir())
        ours = [p for p in entries if p.is_file() and is_generated(p)]
        if entries and not ours:
            raise InputError(
                f"output folder {out} is not empty and holds no file generated by gidsym "
                f"({', '.join(sorted(p.name for p in entries)[:5])}{', ...' if len(entries) > 5 else ''}): "
                f"refusing to write into it; give a new or empty folder"
            )
        stale = [p for p in ours if p.name not in files]
    paths = []
    for fname, text in files.items():
        write_atomic(out / fname, text)
        paths.append(out / fname)
    for p in stale:  # generated for another chain or name: would mislead (and break make)
        p.unlink()
    return paths
