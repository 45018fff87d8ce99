"""``NAME_check.c`` of a standalone folder (``make check``): the C self-test of its derivatives and
SIMD drivers, on the example's frames.

* each ``NAME_jacobian_<group>``: every column against central differences of ``NAME_batch``
  (step ``cbrt(eps) max(1, |x|)``; pass when ``max |J − difference| ≤ 1e-8 max(1, |J|, |W|)``: the rounding of the
  difference is about ``eps |W| / h ≈ 4e-11 |W|``);
* ``NAME_regressor``: ``Y π + W_loads`` against the wrench of ``NAME_batch``, π from the BSPs
  (pass within ``1e-12 max(1, |W|)``, seen ``≤ 4e-16 |W|``: the identity is exact up to rounding
  on the unit-quaternion manifold, so the check first normalises the example's quaternions and
  makes their rates consistent with ``|q| = 1``, ``q·q̇ = 0`` and ``q·q̈ + |q̇|² = 0``. The example's
  rates, rounded to 9 digits, are off that by ~1e-9, which the lean form's identity does not
  see but the paper form's does (~1e-12 ``|W|``, a real difference of the two forms off the
  manifold, not rounding: :func:`gidsym.jacobian`);
* with ``--simd``: ``NAME_batch_lanes`` and ``NAME_scs_batch_lanes`` bitwise equal to the scalar
  drivers on the example's frames repeated (:data:`SIMD_FRAMES`); on an FMA target
  (``__FP_FAST_FMA``), where a GNU C mode or clang may contract ``a*b+c`` differently in the two,
  within ``1e-12 max(1, |W|)`` (reported as not bitwise).

The inputs are written into the program (``slots``: the example's frames, the chain's BSPs with
deterministic stand-ins for free ones, so that a chain with free BSPs is checked too). Exit
status 0 when all pass, 1 otherwise. Text only.
"""

from __future__ import annotations

from typing import Dict, List, Mapping, Optional, Sequence

import numpy as np

from ..core.signature import Signature
from ..core.spatial import sym6_from_matrix
from ..derivatives.jacobians import columns as jacobian_columns
from ..model.chain import Chain
from .folder_derivatives import Derivative
from .templates import render

#: Frames of the SIMD check: whole vectors of every width (2, 4, 8) and a tail.
SIMD_FRAMES = 37


def check_bsps(chain: Chain) -> Dict[str, np.ndarray]:
    """The chain's BSPs as the model's constant slots (mass (n,), com (n, 3), inertia (n, 6)),
    free ones replaced by stand-ins (1 kg, com (0, 0, 0.1) m, inertia 0.01 E kg m²)."""
    b = chain.bsp_arrays()
    mass = np.where(np.isnan(b["mass"]), 1.0, b["mass"])
    com = np.where(np.isnan(b["com"]), np.array([0.0, 0.0, 0.1]), b["com"])
    inertia = np.where(np.isnan(b["inertia"]), 0.01 * np.eye(3), b["inertia"])
    return {"mass": mass, "com": com, "inertia": sym6_from_matrix(inertia)}


def _rows(values: Sequence[object], per_row: int = 6) -> List[str]:
    items = [str(v) for v in values]
    rows = [", ".join(items[i:i + per_row]) for i in range(0, len(items), per_row)]
    return [r + ("," if i < len(rows) - 1 else "") for i, r in enumerate(rows)]


def check_source(chain: Chain, name: str, origin: str, slot_names: Sequence[str], arrays: Mapping[str, np.ndarray],
                 derivatives: Sequence[Derivative], layout: str, simd: bool, entry: str = "quaternion") -> str:
    """``NAME_check.c``. ``slot_names``: ``NAME``'s inputs in slot order; ``arrays``: the example's
    batch inputs (:func:`gidsym.codegen.folder.example_inputs`)."""
    values = dict(arrays)
    values.update(check_bsps(chain))
    T = int(np.asarray(arrays["p"]).shape[0])
    slots = []
    for s in slot_names:
        v = np.ascontiguousarray(values[s], dtype=float).ravel()
        slots.append({"name": s, "size": v.size, "rows": _rows([repr(float(x)) for x in v])})
    sig = Signature(chain, entry=entry, bsp="input")
    jacobians = []
    regressor: Optional[Dict[str, object]] = None
    for d in derivatives:
        inputs = [p.name for p in d.c.inputs]
        if d.spec.kind == "jacobian":
            cols = jacobian_columns(chain, d.spec.group, entry)
            jacobians.append({
                "name": d.spec.name, "k": len(cols), "inputs": inputs,
                "slot_rows": _rows([f"{name}_IN_{c.slot}" for c in cols], 4),
                "entry_rows": _rows([c.col * sig.input(c.slot).rows + c.row for c in cols], 16),
                "name_rows": _rows([f'"{c.name}"' for c in cols], 4),
            })
        else:
            regressor = {"name": d.spec.name, "inputs": inputs}
    work = [d.spec.name for d in derivatives]
    return render("check.c.j2", origin=origin, name=name, n=chain.n, T=T, T_simd=SIMD_FRAMES, slots=slots,
                  jacobians=jacobians, regressor=regressor, simd=simd, layout=layout, work_functions=work,
                  entry=entry)

