"""The compiled solver: a chain's model as generated C, built once, called on numpy batches.

.. code-block:: python

    solver = gidsym.compile(chain)                    # entry="quaternion" | "motion", march="native"
    out = solver(p=p, pddot=pddot, q=q, qdot=qdot, qddot=qddot, cop=cop, grf=grf, grm=grm,
                 gravity=(0, -9.81, 0), threads=2)    # {"F", "M"}: (T, n, 3), ICS
    out = solver(..., scs=True)                       # also "F_scs", "M_scs" (each SCS)

The inputs are the batch interface of :func:`gidsym.evaluate` (validated by
:func:`gidsym.backends.batch.prepare`, same errors). The library is built from the very sources of the
standalone folder (:func:`gidsym.codegen.library.model_library_sources`, as
:func:`gidsym.codegen.folder.folder_sources` has them: ``NAME.c``, ``NAME_batch.c``: the
whole-chain functions, the reference) plus the SIMD kernels of :mod:`gidsym.codegen.simd`
(the plain call's whole-chain kernel and the per-segment step functions; vectors of 2 frames
with SSE2, or 4 with the AVX2 variant the
default build picks at run time where the CPU has it; 8 with AVX-512 under ``march="native"``;
bitwise identical to the whole-chain functions, ``simd=False`` leaves them out) and the
threaded runner, built by :mod:`gidsym.compiled.cache` (gcc, content-hash cache) and loaded by
:mod:`gidsym.compiled.library`.

Zero copy: per-frame batch arrays ``(T, n, rows)`` that are C-contiguous float64 are exactly
the ``T`` column-major ``rows × n`` blocks the C code reads; anything else (another dtype or
layout, or data not aligned to 8 bytes, e.g. ``np.frombuffer`` at an odd offset) is converted once.
Outputs are written by the C code straight into the returned ``(T, n, 3)`` arrays. The
quaternion norm check of the batch interface runs in C, block by block while the frames are
in cache (numpy's check alone would cost several times the evaluation); when it finds a bad
quaternion the message is the batch interface's own. ``threads`` splits the frames into
contiguous blocks (at multiples of the vector width): every frame is computed by the same
code, so any number of threads gives bitwise identical results. A frame with a NaN input gives NaN in that frame's outputs only.

The C code reads the frame-major arrays transposed into its vector lanes, the next frames
prefetched while it computes: for the plain call of a model of at most
:data:`gidsym.codegen.function_lanes.WHOLE_CHAIN_MAX_OPERATIONS` operations, one vector of
frames at a time through the whole-chain kernel; otherwise (and for ``scs=True``) tiles of 8
or 4 frames through the per-segment step functions (:mod:`gidsym.codegen.simd`; streaming
stores for fresh outputs: ``gidsym.compiled.calls.STREAM_FRAMES``, off by default). Arrays already as
the C code reads them skip the Python validation, and ``call = solver.bind(**arrays)``
validates once then evaluates on the same arrays, updated in place (:mod:`gidsym.compiled.calls`:
the fast path and the bound call's contract).

Optional blocked layout (:mod:`gidsym.compiled.blocked`, a layer below this one):
``solver.pack(**arrays)``, ``solver.run_blocked(blocked, threads=k)``, ``solver.unpack(result)``:
the same step functions reading contiguous vectors of frames instead of gathering them.

A fresh process finds a cached library without generating any code: the cache records it
under a *recipe* (the chain file, entry, form, flags, compiler and a fingerprint of gidsym's
code generating modules and templates), so ``compile`` is fast when cached (no code generation,
no compiler run).
"""

from __future__ import annotations

import hashlib
import os
import re
import subprocess
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any, Dict, FrozenSet, List, Mapping, Optional, Tuple, Union

import numpy as np

from ..backends.batch import Batch, check_quaternions, check_threads, prepare
from ..backends.casadi_model import CASADI_VERSION
from ..codegen.library import c_name_field, chain_origin, check_c_name, library_units, model_library_sources
from ..codegen.function_lanes import whole_chain_walk
from ..codegen.simd import lanes_sources
from ..codegen.templates import templates_dir
from ..core.signature import Signature
from ..errors import ChainError, InputError
from ..model.chain import Chain
from . import blocked as blocked_layout
from . import calls
from .blocked import Blocked
from .cache import BuiltLibrary, build_library, cache_root, recipe, recipe_lookup, recipe_record
from .library import CompiledLibrary, functions_manifest, load_or_rebuild
from .toolchain import DEFAULT_OPT_LEVEL, DEFAULT_OPTIONS, BuildOptions, find_compiler


@lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """SHA-256 of everything generated code depends on: gidsym's Python sources (the model,
    the emitter), the templates and CasADi's version."""
    import casadi

    version = casadi.__version__  # type: ignore[attr-defined]  # set at run time by casadi/__init__.py, unknown to mypy
    h = hashlib.sha256(f"casadi {version} pinned {CASADI_VERSION}".encode())
    pkg = Path(__file__).resolve().parents[1]
    files = sorted(pkg.rglob("*.py")) + sorted(templates_dir().glob("*.j2"))
    for f in files:
        h.update(str(f.relative_to(f.parents[1])).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


class Solver:
    """A compiled chain model (build it with :func:`compile`)."""

    def __init__(self, chain: Chain, entry: str, form: str, name: str, library: CompiledLibrary,
                 simd: bool = True) -> None:
        self.chain = chain
        self.entry = entry
        self.form = form
        self.name = name
        self.library = library
        self.signature = Signature(chain, entry=entry, bsp="input")
        self._inputs = self.signature.inputs
        self._q_index = [s.name for s in self._inputs].index("q")
        #: frames per vector of the compiled code (1: the whole-chain functions, one frame at a time)
        self.lanes = library.lanes if simd else 1
        self._spec: Optional[calls.CallSpec] = None

    def _calls(self) -> "calls.CallSpec":
        """The fast path's checks (:mod:`gidsym.compiled.calls`), made at the first call."""
        if self._spec is None:
            self._spec = calls.CallSpec(self)
        return self._spec

    def __reduce__(self) -> Any:
        """A solver holds a loaded shared library (its handle and function pointers belong to this
        process): it cannot be pickled. Send the chain (picklable, or ``chain.to_toml()``) and
        call ``gidsym.compile(chain)`` in the other process: the library is then found in the
        cache, not built again."""
        raise TypeError(f"a compiled gidsym solver ({self.name!r}) cannot be pickled: it holds a shared library "
                        "loaded in this process; send the chain instead and rebuild the solver there with "
                        "gidsym.compile(chain) (the compiled library is taken from the cache)")

    def __repr__(self) -> str:
        return (f"<gidsym.Solver {self.name!r}: chain {self.chain.name!r}, {self.chain.n} segments, entry {self.entry!r}, "
                f"{self.lanes} frame(s) per vector, {self.library.path}>")

    def __call__(
        self,
        *,
        threads: int = 1,
        scs: bool = False,
        out: Optional[Mapping[str, np.ndarray]] = None,
        **arrays: object,
    ) -> Dict[str, np.ndarray]:
        """Wrenches ``F``, ``M`` (T, n, 3), ICS (and ``F_scs``, ``M_scs`` when ``scs``): the
        wrench ON each segment AT its proximal point BY its proximal neighbour. ``arrays``: the
        batch interface (see :func:`gidsym.evaluate`). ``threads``: an integer >= 1
        (:func:`gidsym.backends.batch.check_threads`: an :class:`~gidsym.errors.InputError`
        otherwise). ``out``:
        arrays to write the results into (C-contiguous float64 (T, n, 3), e.g. reused from the
        previous call of a stream of equal-length batches: it saves allocating and the
        operating system's zeroing of fresh memory); results not in ``out`` are allocated. An
        ``out`` array that shares memory with another output or with an input raises
        :class:`~gidsym.errors.InputError` naming both. Arrays that are already what the C
        code reads skip the Python validation, ``out=`` arrays included (:mod:`gidsym.compiled.calls`:
        same results and errors, microseconds for one frame)."""
        if out is not None:
            check_out(out, scs)
        if type(threads) is int and threads >= 1:
            spec = self._calls()
            done = spec.call(arrays, threads, scs, out)  # checked in C (gidsym.compiled.calls)
            if done is not None:
                return done
            ready = spec.ready(arrays)
            if ready is not None:
                if not out:
                    return calls.run(self, ready[0], ready[1], ready[2], threads, scs)
                outs = spec.outputs(out, ready[0], ready[1], arrays.get("gravity"), scs)
                if outs is not None:
                    return calls.run(self, ready[0], ready[1], ready[2], threads, scs, outs)
        check_threads(threads)
        # the swing-phase cop rule and the quaternion check run in C, frame by frame
        batch = prepare(self.chain, arrays, entry=self.entry, check_quaternions=False, place_unloaded_cops=False)
        if out:
            given = {k: v for k, v in arrays.items() if isinstance(v, np.ndarray)}
            for nm, a in out.items():
                for k, v in given.items():
                    if isinstance(a, np.ndarray) and _overlap(a, v):
                        raise InputError(f"out[{nm!r}] shares memory with input {k!r}: an output must not overlap "
                                         "an input (it would be overwritten while it is read); pass a separate array")
        return self.evaluate_batch(batch, threads=threads, scs=scs, out=out)

    def evaluate_batch(
        self, batch: Batch, threads: int = 1, scs: bool = False, out: Optional[Mapping[str, np.ndarray]] = None
    ) -> Dict[str, np.ndarray]:
        """Evaluate a validated :class:`~gidsym.backends.batch.Batch` (quaternions checked here)."""
        n, T = self.chain.n, batch.T
        # "A": the C code (and its SIMD lanes) reads doubles at their natural alignment; a
        # misaligned view (np.frombuffer at an odd offset...) is copied, anything aligned is not
        inputs: List[Optional[np.ndarray]] = [np.require(batch.slot(s.name), np.float64, ["C", "A"])
                                              for s in self._inputs]
        names = ["F", "M"] + (["F_scs", "M_scs"] if scs else [])
        out = dict(out or {})
        unknown = sorted(set(out) - set(names))
        if unknown:
            raise InputError(f"out: unknown output(s) {unknown}; the outputs are {names}")
        outputs: List[Optional[np.ndarray]] = []
        results: List[np.ndarray] = []
        fresh = True
        for nm in names:
            a = out.get(nm)
            if a is None:
                a = np.empty((T, n, 3))
            elif not (isinstance(a, np.ndarray) and a.shape == (T, n, 3) and a.dtype == np.float64
                      and a.flags.c_contiguous and a.flags.writeable):
                raise InputError(f"out[{nm!r}]: expected a writeable C-contiguous float64 array of shape ({T}, {n}, 3)")
            else:
                fresh = False
            for other, b in zip(names, results):
                if _overlap(a, b):
                    raise InputError(f"out[{nm!r}] and out[{other!r}] share memory: each output needs its own array")
            for s, c in zip(self._inputs, inputs):
                if c is not None and _overlap(a, c):
                    raise InputError(f"out[{nm!r}] shares memory with input {s.name!r}: an output must not overlap "
                                     "an input (it would be overwritten while it is read); pass a separate array")
            results.append(a)
            # a misaligned output is written through an aligned buffer, copied into it afterwards
            outputs.append(a if a.flags.aligned else np.empty((T, n, 3)))
        fname = self.name + ("_scs" if scs else "")
        limit = calls.STREAM_FRAMES
        bad, _ = self.library.call_arrays(fname, T, inputs, outputs, threads, quaternions=inputs[self._q_index],
                                          stream=fresh and limit is not None and T >= limit)
        if bad >= 0:
            check_quaternions(self.chain, batch.frames["q"])  # raises the batch interface's message
        for r, o in zip(results, outputs):
            if o is not None and r is not o:
                r[...] = o
        return dict(zip(names, results))

    def bind(self, *, threads: int = 1, scs: bool = False, **arrays: object) -> "calls.BoundCall":
        """Validate ``arrays`` (the batch interface, as :meth:`__call__`) once and bind them:
        ``call = solver.bind(**arrays)``; ``call()`` evaluates on the arrays' current values
        (update them in place) into ``call.out["F"]``, ``call.out["M"]`` (and ``"F_scs"``,
        ``"M_scs"`` when ``scs``), with the quaternion check and NaN semantics of the plain
        call. The per-frame inputs must be C-contiguous aligned float64 numpy arrays (they are
        read in place); gravity and BSPs are taken now. The contract:
        :mod:`gidsym.compiled.calls`."""
        if "out" in arrays:
            raise InputError("bind: 'out' is not an argument of bind: the bound call writes into its own arrays, "
                             "call.out['F'], call.out['M'] (overwritten each call); to write into your arrays call "
                             "solver(out={'F': F, 'M': M}, **arrays)")
        batch = prepare(self.chain, arrays, entry=self.entry, check_quaternions=True, place_unloaded_cops=False)
        return calls.BoundCall(self, batch, arrays, threads, scs)

    def pack(self, **arrays: object) -> Blocked:
        """The batch interface's ``arrays`` (validated as :meth:`__call__` does, quaternions
        included) in the optional blocked layout of :mod:`gidsym.compiled.blocked`:
        per-frame slots ``(B, S, W)``, ``W = self.lanes``, ``B = ceil(T / W)``. Done once;
        then :meth:`run_blocked` reads contiguous vectors of frames."""
        batch = prepare(self.chain, arrays, entry=self.entry, check_quaternions=True)
        return blocked_layout.pack_batch(batch, self.lanes)

    def run_blocked(self, blocked: Blocked, threads: int = 1, scs: bool = False,
                    out: Optional[Blocked] = None) -> Blocked:
        """Evaluate packed inputs (:meth:`pack`): a :class:`~gidsym.compiled.blocked.Blocked`
        of ``F``, ``M`` (and ``F_scs``, ``M_scs`` when ``scs``), each ``(B, 3 n, W)``, ICS (SCS),
        bitwise identical to :meth:`__call__`'s. ``out``: a previous result to write into."""
        return blocked_layout.run(self.library, self.name, self._inputs, self.chain.n, blocked, threads=threads, scs=scs,
                             out=out)

    def unpack(self, result: Blocked) -> Dict[str, np.ndarray]:
        """:meth:`run_blocked`'s result as ``{name: (T, n, 3)}`` arrays, as :meth:`__call__` returns."""
        return blocked_layout.unpack(self.chain.n, result)


def check_out(out: object, scs: bool) -> None:
    """``out=`` of a solver call: ``None`` or a mapping of output names (``"F"``, ``"M"``, and
    ``"F_scs"``, ``"M_scs"`` with ``scs``) to arrays (their shapes and dtypes are checked by
    :meth:`Solver.evaluate_batch`); anything else (a list of arrays, one array) is an
    :class:`~gidsym.errors.InputError` saying so."""
    names = ["F", "M"] + (["F_scs", "M_scs"] if scs else [])
    if not isinstance(out, Mapping):
        raise InputError(f"out: expected a mapping of output names ({', '.join(names)}) to arrays, e.g. "
                         f"out={{'F': F, 'M': M}}, got {type(out).__name__}")
    bad = [k for k in out if not isinstance(k, str)]
    if bad:
        raise InputError(f"out: keys {bad!r}: expected output names ({', '.join(names)}) mapped to arrays")


#: numpy's "too hard to decide" error of shares_memory (np.exceptions since numpy 1.25)
_TOO_HARD = getattr(np, "exceptions", np).TooHardError


def _overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two arrays share memory (exactly; too hard to tell counts as sharing)."""
    if not np.may_share_memory(a, b):
        return False
    try:
        return bool(np.shares_memory(a, b, max_work=10**6))  # type: ignore[arg-type]  # numpy's stubs: -1 or 0 only
    except _TOO_HARD:
        return True


_TOKEN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_COMMENT_OR_STRING = re.compile(r'/\*.*?\*/|//[^\n]*|"(?:\\.|[^"\\\n])*"', re.S)
_LOCAL_INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)


def _identifiers(code: str) -> FrozenSet[str]:
    """The identifiers of C text, comments and string literals left out."""
    return frozenset(_TOKEN.findall(_COMMENT_OR_STRING.sub(" ", code)))


@lru_cache(maxsize=1)
def _template_identifiers() -> FrozenSet[str]:
    """Identifiers written literally in the templates (``size_t``...): names the emitted code
    uses, whatever the chain's name (never one it derives from the name)."""
    text = "\n".join(p.read_text() for p in sorted(templates_dir().glob("*.j2")))
    return _identifiers(re.sub(r"\{\{.*?\}\}|\{%.*?%\}|\{#.*?#\}", " ", text, flags=re.S))


@lru_cache(maxsize=64)
def _header_identifiers(command: Tuple[str, ...], probe: str) -> FrozenSet[str]:
    """Every identifier the system headers of ``probe`` (a source's preprocessor lines)
    declare or define, as the compiler ``command`` (with the build's flags) sees them: its
    macros' names (``-dM``; not their parameters) and the preprocessed text. Empty when the probe does not preprocess (the
    build then reports the compiler's error itself)."""
    with tempfile.TemporaryDirectory(prefix="gidsym-probe-") as tmp:
        Path(tmp, "probe.c").write_text(probe)
        found: set = set()
        for extra in (["-E", "-dM"], ["-E", "-P"]):
            try:
                res = subprocess.run([*command, *extra, "probe.c"], cwd=tmp, capture_output=True, text=True, timeout=120)
            except (OSError, subprocess.SubprocessError):
                return frozenset()
            if res.returncode != 0:
                return frozenset()
            if "-dM" in extra:  # the macros' names (their parameters and bodies declare nothing)
                found |= set(re.findall(r"^\s*#\s*define\s+([A-Za-z_][A-Za-z0-9_]*)", res.stdout, re.M))
            else:
                found |= _identifiers(res.stdout)
    return frozenset(found)


def check_header_names(files: Mapping[str, str], name: str, kind: str, options: BuildOptions,
                       cc: Optional[str] = None) -> None:
    """Refuse, before the build, a C name whose exported symbols (``name``, ``name_<suffix>``:
    the emitted code's own names carry the prefix ``gidsym_``) are identifiers of the system
    headers that the same source includes, as this compiler has them (``setenv`` beside
    ``<stdlib.h>`` under POSIX, ``posix_memalign`` beside ``<immintrin.h>``...):
    :class:`~gidsym.errors.ChainError` naming ``kind`` (the field the name comes from). Each
    source's preprocessor lines are preprocessed once per compiler and flags (cached)."""
    command = tuple(find_compiler(cc).command) + tuple(options.cflags())
    fixed = _template_identifiers()
    for fname, text in sorted(files.items()):
        if not fname.endswith(".c"):
            continue
        local = text + "".join(files.get(h, "") for h in _LOCAL_INCLUDE.findall(text))
        # a template's literal identifier (size_t beside a chain 'size') is not derived from the
        # name, but the name itself always is (the exported function NAME)
        ours = {t for t in _identifiers(local) if t == name or (t.startswith(name + "_") and t not in fixed)}
        if not ours:
            continue
        lines = re.sub(r"\\\n", " ", text).splitlines()  # continued directives on one line

        def derived(ln: str) -> bool:
            return any(t == name or t.startswith(name + "_") for t in _TOKEN.findall(ln))

        probe = "\n".join(ln for ln in lines if ln.lstrip().startswith("#") and not _LOCAL_INCLUDE.match(ln)
                          and not (re.match(r"\s*#\s*(define|undef)\b", ln) and derived(ln))) + "\n"
        clash = sorted(ours & _header_identifiers(command, probe))
        if clash:
            headers = ", ".join(re.findall(r"#\s*include\s*(<[^>]+>)", text))
            raise ChainError(
                f"{kind} {name!r}: the generated symbol(s) {', '.join(clash[:5])} of {fname} are also identifiers "
                f"of the C library headers it includes ({headers}, as {command[0]} has them): the C code would not "
                f"build; choose another name"
            )


def build_solver_library(
    chain: Chain,
    entry: str = "quaternion",
    form: str = "lean",
    name: Optional[str] = None,
    options: BuildOptions = DEFAULT_OPTIONS,
    cache_dir: Union[str, Path, None] = None,
    cc: Optional[str] = None,
    simd: bool = True,
    force: bool = False,
) -> BuiltLibrary:
    """Generate (unless the recipe is cached) and build the solver library of a chain.
    ``force``: rebuild even a cached library (one that does not load)."""
    name = check_c_name(chain, name)
    Signature(chain, entry=entry)  # validates entry
    text = recipe(["gidsym solver", code_fingerprint(), chain.to_toml(), entry, form, name, f"simd {simd}"], options, cc)
    built = None if force else recipe_lookup(text, cache_dir)
    if built is not None:
        return built
    functions, files = model_library_sources(chain, entry, form, name)
    origin = chain_origin(chain, entry, form)
    if simd:
        # the default build (no -march) dispatches at run time to AVX2 lanes where the CPU has them
        # the plain call's whole-chain driver (gidsym.codegen.function_lanes.whole_chain_walk), printed once
        whole = whole_chain_walk(chain, entry, form, name, functions[0])
        files.update(lanes_sources(chain, entry, form, name, origin, dispatch=options.march is None, whole=whole))
    per_frame = sum(1 for s in Signature(chain, entry=entry, bsp="input").inputs if s.per_frame)
    files, units = library_units(functions, name, origin, files, lanes=simd, objects=per_frame)
    check_header_names(files, name, c_name_field(chain, None if name == chain.name else name), options, cc)
    built = build_library(files, name, units, functions_manifest(functions, lanes=simd), options, cache_dir, cc,
                          force=force)
    recipe_record(text, built, cache_dir)
    return built


_SOLVERS: Dict[Tuple[object, ...], Solver] = {}


def compile(  # noqa: A001 - gidsym.compile, as the issue names it
    chain: Chain,
    *,
    entry: str = "quaternion",
    form: str = "lean",
    opt_level: Optional[int] = None,
    march: Optional[str] = None,
    name: Optional[str] = None,
    cache_dir: Union[str, Path, None] = None,
    cc: Optional[str] = None,
    simd: bool = True,
) -> Solver:
    """Compile ``chain``'s model to a shared library and return its :class:`Solver`.

    ``entry``: ``"quaternion"`` (p, pddot, q, qdot, qddot) or ``"motion"`` (p, q, omega,
    alpha, acom); ``form``: ``"lean"`` or ``"paper"``; ``opt_level``: gcc ``-O`` level
    (default 3); ``march``: e.g. ``"native"`` (the library then only runs on this CPU type);
    ``name``: the C symbol prefix (default the chain name); ``cache_dir``: default
    ``$GIDSYM_CACHE_DIR`` or the user cache; ``cc``: the compiler (default ``$CC`` or gcc);
    ``simd``: evaluate vectors of frames with the kernels of :mod:`gidsym.codegen.simd`
    (whole-chain or per-segment) where the compiler and CPU allow (2 frames per vector with
    SSE2 or NEON; 4 with AVX2, which the default build picks at run time where the CPU has it
    (environment ``GIDSYM_LANES_ISA=baseline``: SSE2); 4 with AVX, 8 with AVX-512 under
    ``march="native"``); ``False`` runs the
    whole-chain functions of the standalone folder only. Both give bitwise identical results.
    Raises :class:`~gidsym.errors.CompilerError` when no compiler works.
    """
    options = BuildOptions(DEFAULT_OPT_LEVEL if opt_level is None else opt_level, march)
    name = check_c_name(chain, name)
    key = (chain, entry, form, name, options, str(cache_root(cache_dir)), cc or os.environ.get("CC", ""), simd)
    solver = _SOLVERS.get(key)
    if solver is None or not solver.library.path.exists():
        library = load_or_rebuild(lambda force: build_solver_library(chain, entry, form, name, options, cache_dir, cc,
                                                                     simd, force=force))
        solver = Solver(chain, entry, form, name, library, simd)
        _SOLVERS[key] = solver
    return solver
