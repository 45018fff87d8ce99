"""MATLAB / GNU Octave gateways of a standalone folder (``gidsym generate --mex``).

For the model ``NAME`` and each derivative function ``F`` of the folder, ``F_mex.c``
(``templates/mex.c.j2``): ``out = F_mex(in)``, ``in`` a struct whose fields are the batch names
of :func:`gidsym.evaluate` (``p``, ``pddot``, ``q``, ``qdot``, ``qddot`` or ``omega``, ``alpha``,
``acom``; ``cop_L``, ``grf_L``, ``grm_L`` per load, ``cop``/``grf``/``grm`` for a load named
``ground``; ``gravity``; optional ``mass``, ``com``, ``inertia``, required where the chain
declares them free; the regressor's gateway checks them and uses them for ``out.pi`` only, as
:func:`gidsym.regressor`), arrays with the frame index last (``[3, n, T]``, ``[4, n, T]``, ``[3, T]``:
MATLAB's column-major storage of these is the batch layout, so they go to C without a copy;
``inertia`` ``[3, 3, n]`` is the one input converted, to the six tensor elements). ``out.F``,
``out.M`` are ``[3, n, T]``; a Jacobian ``out.J`` is ``[6n, k, T]`` (dense layout) or
``[nnz, T]`` with ``out.J_row``, ``out.J_col`` (sparse layout, 1-based), with ``out.rows`` and
``out.columns`` (cell arrays of names); the regressor gives ``out.Y``, ``out.W_loads`` likewise,
and ``out.pi`` ``[10n, 1]``, the π of :func:`gidsym.regressor` (the chain's BSPs or ``in.mass``,
``in.com``, ``in.inertia``; NaN for a segment with a free parameter not given), named as
``out.columns``, so that
``out.Y(:, :, t) * out.pi + out.W_loads(:, t)`` is the wrench of frame ``t``.

Bad input raises a MATLAB error with an identifier ``gidsym:F:<what>`` (the template lists
them) and a message naming the field, the expected size and what was found, the segment and
frame of a quaternion that is not of unit norm (:data:`gidsym.backends.batch.QUAT_NORM_TOL`, NaN
passes as in Python). ``inertia`` is checked as :func:`gidsym.model.chain.check_inertia` does:
finite, symmetric, physical (principal moments ≥ 0, ``I1 + I2 ≥ I3``, to
:data:`gidsym.model.chain.INERTIA_RTOL` of its largest entry).

``build_mex.m`` compiles the folder's sources once (``mex -c``) and links each gateway, with
MATLAB's ``mex`` or Octave's (the same commands). Text only.
"""

from __future__ import annotations

from typing import Dict, List, Sequence

from ..backends.batch import QUAT_NORM_TOL
from ..core.signature import Signature
from ..errors import InputError
from ..model.chain import INERTIA_RTOL, Chain
from .folder_derivatives import Derivative
from .library import CFunction, chain_context, model_functions
from .templates import render


def _string_rows(names: Sequence[str], per_row: int = 4) -> List[str]:
    quoted = [f'"{nm}"' for nm in names]
    rows = [", ".join(quoted[i:i + per_row]) for i in range(0, len(quoted), per_row)]
    return [r + ("," if i < len(rows) - 1 else "") for i, r in enumerate(rows)]


def _inputs(chain: Chain, fn: CFunction) -> List[Dict[str, object]]:
    n = chain.n
    out = []
    for p in fn.inputs:
        s = p.slot
        if s.per_frame:
            dims = f"[{s.rows}, {n}, T]" if s.per_segment else f"[{s.rows}, T]"
        else:
            dims = {"gravity": "[3, 1]", "mass": f"[1, {n}]", "com": f"[3, {n}]", "inertia": f"[3, 3, {n}]"}[s.name]
        alias = None
        if s.load == "ground":
            alias = s.name[: -len("_ground")]
        out.append({"name": s.name, "dims": dims, "rows": s.rows, "per_frame": s.per_frame,
                    "per_segment": s.per_segment, "alias": alias, "frame": s.frame, "unit": s.unit,
                    "description": s.description, "optional": s.group == "bsp"})
    return out


def _gateway(chain: Chain, fn: CFunction, header: str, origin: str, derivative: Derivative | None,
             layout: str) -> str:
    n = chain.n
    inputs = _inputs(chain, fn)
    names = [str(s["name"]) for s in inputs]
    aliases = [{"name": s["name"], "alias": s["alias"]} for s in inputs if s["alias"]]
    outputs = []
    cells = []
    indices = []
    extra: List[str] = []
    if derivative is None:
        for p in fn.outputs:
            outputs.append({"name": p.name, "slot": p.name, "dims": f"[3, {n}, T]", "c_dims": [3, n, "T"],
                            "description": f"{p.description} ({p.frame}, {p.unit})"})
    else:
        for p in fn.outputs:
            sp = derivative.patterns[p.name]
            if layout == "dense":
                c_dims: List[object] = [p.rows, p.cols, "T"] if p.cols > 1 else [p.rows, "T"]
            else:
                c_dims = [sp.nnz(), "T"]
            outputs.append({"name": p.name, "slot": p.name, "dims": "[" + ", ".join(map(str, c_dims)) + "]",
                            "c_dims": c_dims, "description": p.description})
            if layout == "sparse":
                for kind in ("row", "col"):
                    indices.append({"name": f"{p.name}_{kind}", "kind": kind, "nnz": sp.nnz(), "cols": p.cols,
                                    "array": f"{fn.name}_{p.name}_{'row' if kind == 'row' else 'colind'}"})
                extra.append(f"out.{p.name}_row, out.{p.name}_col [{sp.nnz()}, 1]: the 1-based row and column of "
                             f"each of the {sp.nnz()} values of out.{p.name} per frame")
        spec = derivative.spec
        cells = [{"name": "rows", "names": spec.rows, "rows": _string_rows(spec.rows)},
                 {"name": "columns", "names": spec.columns, "rows": _string_rows(spec.columns)}]
        extra += [f"out.rows {{{len(spec.rows)} x 1}}, out.columns {{{len(spec.columns)} x 1}}: the names of the "
                  "rows and columns (as gidsym.jacobian / gidsym.regressor give them)"]
    pi = derivative is not None and derivative.spec.kind == "regressor"
    if pi:
        extra.append(f"out.pi [{10 * n}, 1]: the inertial parameters of the BSPs (the chain's, or in.mass, in.com, "
                     "in.inertia), named as out.columns, NaN for a segment with a free parameter not given "
                     "(gidsym.regressor's pi): out.Y(:, :, t) * out.pi + out.W_loads(:, t) is the wrench")
    ctx = chain_context(chain)
    bsp = None
    if "mass" in names or pi:
        bsp = {"mass": ctx["mass"], "com": [x for row in ctx["com"] for x in row],  # type: ignore[attr-defined]
               "inertia": [x for row in ctx["inertia"] for x in row]}  # type: ignore[attr-defined]
    per_frame = [s for s in inputs if s["per_frame"]]
    # Y and W_loads do not depend on the BSPs; the regressor's gateway takes them (checked as the
    # other gateways check them, so that one struct serves every gateway of the folder) for out.pi,
    # as gidsym.regressor does.
    bsp_fields = ["mass", "com", "inertia"] if pi else []
    return render(
        "mex.c.j2", origin=origin, fn=fn.name, header=header, n=n, chain_name=chain.name,
        segments=chain.names, inputs=inputs, aliases=aliases, outputs=outputs, cells=cells, indices=indices,
        extra=extra, bsp=bsp, quat_tol=repr(QUAT_NORM_TOL), inertia_rtol=repr(INERTIA_RTOL),
        first_frame_slot=per_frame[0]["name"], pi=pi,
        field_names=names + [str(a["alias"]) for a in aliases] + bsp_fields, n_required=len(per_frame),
        out_fields=([o["name"] for o in outputs] + (["pi"] if pi else []) + [c["name"] for c in cells]
                    + [c["name"] for c in indices]),
    )


#: The longest function name MATLAB calls (``namelengthmax``).
MATLAB_NAME_MAX = 63


def mex_sources(chain: Chain, entry: str, form: str, name: str, origin: str, derivatives: Sequence[Derivative],
                layout: str) -> Dict[str, str]:
    """``{NAME_mex.c, F_mex.c for each derivative F, build_mex.m}`` (module docstring)."""
    long = [f"{fn}_mex" for fn in [name] + [d.spec.name for d in derivatives] if len(fn) + 4 > MATLAB_NAME_MAX]
    if long:
        raise InputError(f"--mex: the gateway name(s) {', '.join(long)} exceed MATLAB's {MATLAB_NAME_MAX} characters; "
                         "choose a shorter C prefix with --name")
    fields = [s.name for s in Signature(chain, entry=entry).inputs if len(s.name) > MATLAB_NAME_MAX]
    if fields:
        raise InputError(f"--mex: the input field(s) {', '.join(fields)} exceed MATLAB's {MATLAB_NAME_MAX} characters "
                         "(namelengthmax); give the load a shorter name")
    if name == "build":  # NAME_mex would be the build script's name: MATLAB and Octave call a MEX before an .m
        raise InputError("--mex: the gateway build_mex would be shadowed by (and, once built, shadow) the build "
                         "script build_mex.m; choose another --name")
    model = model_functions(chain, entry, form, name)[0]
    files = {f"{name}_mex.c": _gateway(chain, model, f"{name}.h", origin, None, layout)}
    for d in derivatives:
        files[f"{d.spec.name}_mex.c"] = _gateway(chain, d.c, f"{name}_derivatives.h", origin, d, layout)
    gateways = [{"name": f"{name}_mex", "objects": [name, f"{name}_batch"]}]
    gateways += [{"name": f"{d.spec.name}_mex", "objects": [f"{name}_derivatives", f"{name}_derivatives_batch"]}
                 for d in derivatives]
    objects = [name, f"{name}_batch"] + ([f"{name}_derivatives", f"{name}_derivatives_batch"] if derivatives else [])
    files["build_mex.m"] = render("build_mex.m.j2", origin=origin, name=name, gateways=gateways, objects=objects)
    return files
