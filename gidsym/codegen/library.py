"""The C sources of a batch library, as text: per-frame functions, batch drivers, header,
threaded runner; and the same for a chain's model.

A :class:`CFunction` is one per-frame ``casadi.Function`` with its C ports: for each input and
output a :class:`Port` (the :class:`~gidsym.core.signature.Slot` it fills: name, per frame or
constant, frame, unit, meaning; and its CasADi shape: rows, cols, stored values).
From a list of them :func:`library_sources` renders

* ``NAME.c`` (or one ``NAME_<function>.c`` per function when ``split``): CasADi's
  ``CodeGenerator`` output normalised by :mod:`gidsym.codegen.casadi_c`, so that it builds with
  ``-std=c99 -Wall -Wextra -Werror -pedantic`` and is byte-identical run after run;
* ``NAME_batch.c``: per function ``F_batch(t0, t1, in, out, iw, w)``, a loop over the frames
  ``t0 <= t < t1`` of arrays laid out frame outermost (per-frame slot ``i`` of ``S_i`` values
  per frame at ``in[i] + t * S_i``, constants at ``in[i]``), and ``F_batch_work``;
* ``NAME.h``: the slot tables (name, shape, size, per-frame or constant, frame, unit,
  meaning), index/size enums and the declarations.

:func:`library_units` adds ``NAME_threads.c`` (:func:`threads_source`: the one place frames are
split over POSIX threads, contiguous blocks, an optional unit-quaternion check, and the
blocked-layout runner of a model library with lanes) and lists the translation units.
:func:`model_library_sources` is all this for a chain's model (functions ``NAME`` → F, M and
``NAME_scs`` → F, M, F_scs, M_scs). Every file comes from a template of ``templates/`` and says
so in its first lines. Text only: the symbolic model is built here (CasADi), nothing is
written to disk or compiled.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, Iterable, List, Mapping, Optional, Sequence, Tuple

import casadi as ca
import numpy as np

from ..backends.casadi_model import SymbolicModel, count_operations
from ..core.signature import Slot
from ..core.spatial import sym6_from_matrix
from ..errors import ChainError
from ..model.chain import Chain
from .casadi_c import CASADI_INT, CASADI_REAL, casadi_code
from .names import MAX_NAME_LENGTH, MAX_SUFFIX_LENGTH, check_identifier
from .templates import render


@dataclass(frozen=True)
class Port:
    """One input or output of a :class:`CFunction`: the slot it fills and its CasADi shape,
    ``rows × cols`` with ``nnz`` stored values per block."""

    slot: Slot
    rows: int
    cols: int
    nnz: int

    @property
    def name(self) -> str:
        return self.slot.name

    @property
    def per_frame(self) -> bool:
        return self.slot.per_frame

    @property
    def frame(self) -> str:
        return self.slot.frame

    @property
    def unit(self) -> str:
        return self.slot.unit

    @property
    def description(self) -> str:
        return self.slot.description

    @property
    def shape(self) -> str:
        return f"{self.rows}x{self.cols}"

    @property
    def dense(self) -> bool:
        return self.nnz == self.rows * self.cols


@dataclass(frozen=True)
class CFunction:
    """A per-frame CasADi function and the C ports of its slots in a batch."""

    function: ca.Function
    inputs: Tuple[Port, ...]
    outputs: Tuple[Port, ...]
    doc: str = ""

    @property
    def name(self) -> str:
        return str(self.function.name())


def c_function(
    f: ca.Function,
    per_frame: Iterable[str],
    slots: Optional[Mapping[str, Slot]] = None,
    doc: str = "",
) -> CFunction:
    """Describe ``f`` as a :class:`CFunction`. ``per_frame``: names of its inputs given once per
    frame (the others are constants); ``slots``: optional documentation (frame, unit, meaning)
    by name. Every output is per frame."""
    check_identifier("function name", f.name(), max_length=MAX_NAME_LENGTH + MAX_SUFFIX_LENGTH)  # NAME_<suffix>
    names_in = list(f.name_in())
    per_frame = set(per_frame)
    unknown = sorted(per_frame - set(names_in))
    if unknown:
        raise ValueError(f"function {f.name()!r}: per-frame input(s) {unknown} are not inputs (inputs: {names_in})")
    docs = slots or {}

    def port(name: str, sparsity: ca.Sparsity, pf: bool, group: str) -> Port:
        check_identifier(f"slot of function {f.name()!r}", name, symbol=False,
                         max_length=MAX_NAME_LENGTH + MAX_SUFFIX_LENGTH)  # cop_<load>
        s = docs.get(name)
        slot = Slot(name, sparsity.size1(), s.per_segment if s else False, pf, s.group if s else group,
                    s.frame if s else "-", s.unit if s else "-", s.description if s else "", s.load if s else None)
        return Port(slot, sparsity.size1(), sparsity.size2(), sparsity.nnz())

    ins = tuple(port(nm, f.sparsity_in(i), nm in per_frame, "in") for i, nm in enumerate(names_in))
    outs = tuple(port(nm, f.sparsity_out(i), True, "out") for i, nm in enumerate(f.name_out()))
    return CFunction(f, ins, outs, doc)


def c_name_field(chain: Chain, name: Optional[str]) -> str:
    """Where the C symbol prefix of a chain's code comes from, as errors name it."""
    if name is None:
        return (f"{chain._where('', 'chain')}chain name (the chain file's 'name' field; "
                "pass name= / --name to use another C prefix)")
    return "C name (name= / --name)"


def check_c_name(chain: Chain, name: Optional[str]) -> str:
    """The C symbol prefix of a chain's generated code: ``name``, else the chain's name;
    :class:`~gidsym.errors.ChainError` naming where it comes from when it cannot be one."""
    return check_identifier(c_name_field(chain, name), chain.name if name is None else name, error=ChainError)


# -- library sources -----------------------------------------------------------------------------


def _unloaded(fn: CFunction, chain: Optional[Mapping[str, object]]) -> List[Dict[str, object]]:
    """The loads of ``fn`` whose cop the batch driver moves to the proximal point of the loaded
    segment in a frame where it has a NaN and grf = grm = 0 exactly (a swing phase: the rule
    of :func:`gidsym.backends.batch.prepare`), with the slot indices it needs."""
    if not chain:
        return []
    idx = {p.name: i for i, p in enumerate(fn.inputs) if p.per_frame}
    out = []
    for load in chain.get("loads", ()):  # type: ignore[attr-defined]  # chain_context()'s list of dicts
        names = [f"cop_{load['name']}", f"grf_{load['name']}", f"grm_{load['name']}", "p"]
        if all(nm in idx for nm in names):
            out.append({"load": load["name"], "segment": load["segment"], "segment_name": load["segment_name"],
                        "cop": idx[names[0]], "grf": idx[names[1]], "grm": idx[names[2]], "p": idx["p"]})
    return out


def _function_context(fn: CFunction, sizes: Mapping[str, int], chain: Optional[Mapping[str, object]] = None) -> Dict[str, object]:
    return {
        "unloaded": _unloaded(fn, chain),
        "name": fn.name,
        "doc": fn.doc or f"CasADi function {fn.name}",
        "inputs": fn.inputs,
        "outputs": fn.outputs,
        "sparse_outputs": [p.name for p in fn.outputs if not p.dense],
        "operations": count_operations(fn.function) if fn.function.is_a("SXFunction") else "n/a (not an SX function)",
        "sz_arg": sizes["ARG"],
        "sz_res": sizes["RES"],
        "sz_iw": sizes["IW"],
        "sz_w": sizes["W"],
    }


def _check_functions(functions: Sequence[CFunction], name: str) -> None:
    check_identifier("library name", name)
    seen = set()
    for fn in functions:
        if fn.name in seen:
            raise ValueError(f"two functions named {fn.name!r}")
        seen.add(fn.name)
    reserved = {f"{name}_run"} | {f"{fn.name}_batch" for fn in functions} | {f"{fn.name}_batch_work" for fn in functions}
    clash = sorted(seen & reserved)
    if clash:
        raise ValueError(f"function name(s) {clash} clash with the batch drivers' symbols")
    if not functions:
        raise ValueError("no functions to emit")


def library_sources(
    functions: Sequence[CFunction],
    name: str,
    origin: str,
    chain: Optional[Mapping[str, object]] = None,
    title: str = "",
    description: Sequence[str] = (),
    split: bool = False,
) -> Dict[str, str]:
    """``{filename: text}`` of ``NAME.h``, the per-frame C (``NAME.c``, or ``NAME_<f>.c`` per
    function when ``split``, so that they compile in parallel) and ``NAME_batch.c``.

    ``origin`` names what the code was generated for (it goes into every banner); ``chain``:
    the template context of a chain (:func:`chain_context`) or None for generic functions.
    """
    _check_functions(functions, name)
    groups = [[fn] for fn in functions] if split else [list(functions)]
    files: Dict[str, str] = {}
    headers: List[str] = []
    sizes: Dict[str, Dict[str, int]] = {}
    for group in groups:
        base = f"{name}_{group[0].name}" if split else name
        code, header, sz = casadi_code([fn.function for fn in group], f"{base}_", base)
        sizes.update(sz)
        files[f"{base}.c"] = render(
            "functions.c.j2", origin=origin, function_names=[fn.name for fn in group], casadi_code=code,
            header=f"{name}.h",
        )
        headers.append(header)
    ctx = dict(
        origin=origin,
        name=name,
        functions=[_function_context(fn, sizes[fn.name], chain) for fn in functions],
        chain=chain,
    )
    files[f"{name}.h"] = render(
        "header.h.j2",
        guard=f"GIDSYM_{name.upper()}_H",
        title=title or f"{name}: batch evaluation of {', '.join(fn.name for fn in functions)}",
        description=list(description),
        casadi_header="\n".join(h.rstrip() for h in headers),
        **ctx,
    )
    files[f"{name}_batch.c"] = render("batch.c.j2", **ctx)
    return files


def threads_source(functions: Sequence[CFunction], name: str, origin: str, lanes: bool = False,
                   model: bool = True, objects: int = 0) -> str:
    """``NAME_threads.c``: ``NAME_run(fn, T, in, out, threads, stream, q, q_size, q_tol, &bad,
    &n_bad, &used)``, frames split over POSIX threads (``stream``: the lane drivers' ``_nt`` forms,
    outputs stored bypassing the cache). ``lanes``: run the ``F_batch_lanes`` drivers of
    ``NAME_lanes.c`` (frames split at multiples of their vector width); with ``model`` (the
    model's lanes, :mod:`gidsym.codegen.simd`) also their ``_nt`` forms and
    ``NAME_run_blocked(scs, T, in, out, threads, &used)``, the blocked layout split the same way;
    without (any function's lanes, :mod:`gidsym.codegen.function_lanes`) ``stream`` is ignored.
    ``objects`` > 0: add ``NAME_run_objects``, the plain call's fast path on that many per-frame
    input arrays passed as numpy array objects (:class:`gidsym.compiled.calls.CallSpec`)."""
    return render(
        "threads.c.j2", origin=origin, name=name,
        drivers=[{"name": fn.name, "batch": f"{fn.name}_batch_lanes" if lanes else f"{fn.name}_batch",
                  "stream": f"{fn.name}_batch_lanes_nt" if lanes and model else
                  f"{fn.name}_batch_lanes" if lanes else f"{fn.name}_batch"} for fn in functions],
        lanes_fn=f"{name}_lanes" if lanes else None,
        objects=objects,
        blocked=lanes and model,
        casadi_real=CASADI_REAL,
        casadi_int=CASADI_INT,
    )


def library_units(functions: Sequence[CFunction], name: str, origin: str, files: Mapping[str, str],
                  lanes: bool = False, model: bool = True, objects: int = 0) -> Tuple[Dict[str, str], List[str]]:
    """``files`` plus ``NAME_threads.c``, and their translation units (the ``.c`` files, sorted).
    ``lanes``: the sources include ``NAME_lanes.c``, the model's (``model``, see
    :mod:`gidsym.codegen.simd`) or any function's (:mod:`gidsym.codegen.function_lanes`);
    ``objects``: see :func:`threads_source`."""
    out = dict(files)
    out[f"{name}_threads.c"] = threads_source(functions, name, origin, lanes=lanes, model=model, objects=objects)
    return out, [f for f in sorted(out) if f.endswith(".c")]


# -- the model of a chain ------------------------------------------------------------------------


def model_functions(chain: Chain, entry: str = "quaternion", form: str = "lean",
                    name: Optional[str] = None) -> List[CFunction]:
    """The chain's two per-frame functions: ``NAME`` (F, M) and ``NAME_scs`` (F, M, F_scs, M_scs),
    BSPs and gravity as constant inputs, kinematics and loads per frame."""
    name = check_c_name(chain, name)
    model = SymbolicModel(chain, form=form, entry=entry)
    functions = []
    for scs, fname in ((False, name), (True, f"{name}_scs")):
        sig = model.signature(bsp="input", scs=scs)
        f = model.function(bsp="input", scs=scs, name=fname)
        slots = {s.name: s for s in sig.inputs + sig.outputs}
        outs = "F, M" + (", F_scs, M_scs" if scs else "")
        doc = (f"proximal wrenches {outs} of the {chain.n} segments of chain {chain.name!r} "
               f"(entry {entry!r}, form {form!r})")
        functions.append(c_function(f, [s.name for s in sig.inputs if s.per_frame], slots, doc))
    return functions


def _c_double(x: float) -> str:
    if np.isnan(x):
        return "NAN"
    return repr(float(x))


def chain_context(chain: Chain) -> Dict[str, object]:
    """Template context of a chain: segments (name, parent, loads) and default BSPs as C text."""
    b = chain.bsp_arrays()
    return {
        "n": chain.n,
        "name": chain.name,
        "segments": [
            {"name": nm, "parent": chain.parent_name(i) or "(root)", "loads": ", ".join(chain.segment_loads[i]) or "-"}
            for i, nm in enumerate(chain.names)
        ],
        "mass": [_c_double(x) for x in b["mass"]],
        "com": [[_c_double(x) for x in row] for row in b["com"]],
        "inertia": [[_c_double(x) for x in row] for row in sym6_from_matrix(b["inertia"])],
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
                          name: Optional[str] = None) -> Tuple[List[CFunction], Dict[str, str]]:
    """The :func:`model_functions` and their ``{NAME.h, NAME.c, NAME_batch.c}``."""
    functions = model_functions(chain, entry, form, name)
    name = check_c_name(chain, name)
    files = library_sources(
        functions, name, chain_origin(chain, entry, form), chain=chain_context(chain),
        title=f"{name}: inverse dynamics of chain {chain.name!r} over batches of frames",
        description=_description(chain, entry),
    )
    return functions, files
