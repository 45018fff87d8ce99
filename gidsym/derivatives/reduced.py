"""Reduced derivative kernels for optimisation and identification: ``J v``, ``Jᵀ r`` and the
least-squares objective with its gradient, per frame, without forming the Jacobian.

``J`` is the per-frame Jacobian of :func:`gidsym.jacobian` (``6n × k``): rows ``W`` = the
proximal wrenches segment by segment, ``F x y z`` then ``M x y z`` (ICS, N and N·m; names
``rows``), columns those of ``wrt`` (names ``columns``, same groups, slots and names as
:func:`gidsym.jacobian`). Each kernel is one CasADi ``SX`` function of one frame, the model's
expressions differentiated by automatic differentiation and shared with the nominal values
(``cse``):

* :func:`jvp`: forward mode, ``J v``: one directional derivative;
* :func:`vjp`: reverse mode, ``Jᵀ r``: one adjoint sweep;
* with ``value=True`` both also return the wrench rows ``W`` from the same kernel, sharing the
  nominal values the derivative needs. By default only the derivative is computed: the inner
  loop of a matrix-free solver, at a fixed point whose ``W`` is known, needs no more, and the
  derivative alone may need little of the model (loads, gravity: the wrench is linear in them);
* :func:`value_and_gradient`: ``f = ½ Σ_t ‖W_t − W_meas,t‖²`` and its gradient
  ``Σ_t J_tᵀ (W_t − W_meas,t)`` (reverse mode of the objective: one sweep, seeded with the
  residual).

Columns keep :func:`gidsym.jacobian`'s meaning: inertia columns are the six independent tensor
elements, quaternion columns ``q`` as a free 4-vector (a tangent ``v`` along ``q`` off the unit
sphere is allowed and differentiated as such; a physical one also moves ``qdot``, ``qddot``
consistently: :mod:`gidsym.derivatives.jacobians`).

Frames. ``jvp`` and ``vjp`` are per frame: the tangent ``v`` is ``(T, k)`` (or ``(k,)``, the
same tangent in every frame), the cotangent ``r`` ``(T, 6n)`` (or ``(6n,)``); results are
``(T, 6n)`` and ``(T, k)``. The objective of :func:`value_and_gradient` is a sum over frames,
so the gradient follows what the columns are: BSPs and gravity are *constants of the batch*
(one value for all frames), their gradient is the sum over frames, ``(k,)``; kinematics and
loads are *per-frame* inputs, the objective's gradient with respect to frame ``t``'s inputs is
frame ``t``'s term alone, ``(T, k)``. A ``wrt`` mixing both kinds raises (the two gradients
have different shapes: call once per kind).

NaN frames. A NaN input (or a NaN in ``v``, ``r``) gives NaN in that frame's outputs only, as
:func:`gidsym.jacobian`. In :func:`value_and_gradient` a frame whose residual or gradient term
is not finite (a NaN input, a NaN in ``W_meas``: missing data) is *excluded*: the value and a
summed gradient are sums over the other frames, a per-frame gradient has NaN in that frame's
row; ``frames_used`` counts the frames summed and ``nan_frames`` lists the excluded ones (with
no frame left, value and gradient are NaN).

``backend``: ``"casadi"`` (the virtual machine, frames in chunks of
:data:`gidsym.backends.casadi_batch.CHUNK_FRAMES`) or ``"c"`` (the same function compiled by
:mod:`gidsym.compiled.derivatives`, ``threads`` threads; over SIMD lanes,
:mod:`gidsym.codegen.function_lanes`: 2 frames a vector with SSE2, 4 with the AVX2 variant the
default build picks at run time; bitwise the scalar compiled code).

Cost per frame (benchmarks/RESULTS.md, "Reduced kernels"; ``python benchmarks/bench_derivatives.py
--reduced``), compiled over SIMD lanes against the solver's own SIMD plain call, the median of
ratios of the two timed back to back, T = 2000, n = 3 and 15 (2026-12-24 09:40, a loaded run,
against the plain call's whole-chain kernel in chunks, :func:`gidsym.codegen.function_lanes.whole_chain_walk`;
the forward-mode kernels are printed in chunks too, :func:`gidsym.codegen.function_lanes.row_schedule`):
derivative only (``J v``, ``Jᵀ r``) 1.1-1.3× for BSPs, 1.7-1.8× (lower limb) and 2.0-2.2×
(full body) for kinematics, 0.4-0.7× for loads and gravity (the wrench is linear in them);
with the wrench (``value=True``) or the objective (``value_and_gradient``) 1.4-1.8× for BSPs,
1.1-1.4× for loads and gravity, and 2.0-2.2× (lower limb) and 2.0-2.4× (full body) for
kinematics, whose kernels do 2.6-2.9× the model's operations (the primal wrench and the
tangent or adjoint sweep through ``R(q)``, ω and α). The kinematics kernels are at or above
the 2× goal: the plain call they are measured against got 10 % faster that day (its chunks),
8-11 % the session before (its whole-chain kernel), about 20 % in the two before that.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Dict, List, Mapping, Sequence, Tuple, Union

import casadi as ca
import numpy as np

from ..backends.batch import Batch, _as_float, check_threads, prepare
from ..backends.casadi_batch import run_in_chunks, slot_args
from ..backends.casadi_model import SymbolicModel
from ..core.signature import Signature
from ..errors import InputError
from ..model.chain import Chain
from .jacobians import Column, check_options, columns, function_name, row_names, wrench_rows

#: kernel kind → (its extra per-frame input, its outputs)
KINDS: Dict[str, Tuple[str, Tuple[str, str]]] = {
    "jvp": ("v", ("W", "Jv")),
    "vjp": ("r", ("W", "JTr")),
    "value_and_gradient": ("W_meas", ("value", "gradient")),
}


# -- symbolic kernels ------------------------------------------------------------------------------
@lru_cache(maxsize=64)
def _reduced_function(
    chain: Chain, entry: str, form: str, cols: Tuple[Tuple[str, int, int], ...], kind: str, with_value: bool, name: str
) -> ca.Function:
    ins, outs, sig = SymbolicModel(chain, form, entry).expressions(bsp="input")
    syms = dict(zip([s.name for s in sig.inputs], ins))
    x = ca.vertcat(*[syms[s][r, c] for s, r, c in cols])
    W = wrench_rows(outs[0], outs[1])
    extra, names_out = KINDS[kind]
    if kind == "jvp":
        seed = ca.SX.sym(extra, x.shape[0])
        res = [W, ca.jtimes(W, x, seed)]  # forward mode: one directional derivative
    else:
        seed = ca.SX.sym(extra, W.shape[0])
        if kind == "vjp":
            res = [W, ca.jtimes(W, x, seed, True)]  # reverse mode: one adjoint sweep
        else:
            e = W - seed
            value = 0.5 * ca.dot(e, e)
            res = [value, ca.gradient(value, x)]  # reverse mode seeded with the residual: Jᵀ e
    # with the value, the derivative comes first: CasADi then orders the algorithm from the
    # tangent or adjoint, and the primal values it needs are freed sooner (jvp + W of the lower
    # limb's kinematics: 124 live values instead of 210; the compiled kernels spill less)
    keep = [1, 0] if with_value else [0, 1] if kind == "value_and_gradient" else [1]
    return ca.Function(name, ins + [seed], [ca.densify(res[i]) for i in keep],  # dense: structural zeros written
                       [s.name for s in sig.inputs] + [extra], [names_out[i] for i in keep], {"cse": True})


def reduced_function(
    chain: Chain,
    wrt: Union[str, Sequence[str]],
    kind: str,
    entry: str = "quaternion",
    form: str = "lean",
    value: bool = False,
) -> ca.Function:
    """One frame's kernel as a named ``casadi.Function`` (``NAME_jvp_bsp``, ``NAME_vjp_W_q``,
    ``NAME_vgrad_bsp``).

    Inputs: the model's slots (:mod:`gidsym.core.signature`, BSPs as inputs) and, by ``kind``:
    ``"jvp"``: ``v`` (``k × 1``, in the order of ``columns(chain, wrt)``) → ``Jv`` (``6n × 1``);
    ``"vjp"``: ``r`` (``6n × 1``, rows) → ``JTr`` (``k × 1``); both preceded by ``W``
    (``6n × 1``, the wrench rows) when ``value``; ``"value_and_gradient"``: ``W_meas``
    (``6n × 1``) → ``value`` (``1 × 1``, ``½ ‖W − W_meas‖²``), ``gradient`` (``k × 1``,
    ``Jᵀ (W − W_meas)``). All outputs dense.
    """
    if kind not in KINDS:
        raise ValueError(f"kind {kind!r}: expected one of {tuple(KINDS)}")
    cols = columns(chain, wrt, entry)
    items = [wrt] if isinstance(wrt, str) else list(wrt)
    stem = "vgrad" if kind == "value_and_gradient" else kind + ("_W" if value else "")
    name = function_name(f"{chain.name}_{stem}_{'_'.join(items)}")
    key = tuple((c.slot, c.row, c.col) for c in cols)
    return _reduced_function(chain, entry, form, key, kind, bool(value) and kind != "value_and_gradient", name)


def reduced_description(chain: Chain, cols: Sequence[Column], kind: str, entry: str, form: str) -> List[str]:
    """The layout of a kernel's inputs and outputs, as lines (the C header's description)."""
    what = {
        "jvp": "Jv = J v (forward mode) for the tangent v (k values per frame, in column order)",
        "vjp": "JTr = J^T r (reverse mode) for the cotangent r (6n values per frame, in row order)",
        "value_and_gradient": "value = 0.5 |W - W_meas|^2 and gradient = J^T (W - W_meas) (reverse mode)",
    }[kind]
    lines = [
        f"Reduced derivative kernel of chain {chain.name!r} (entry {entry!r}, form {form!r}), one frame",
        f"per call: {what}, J = dW/dx the Jacobian of gidsym.jacobian.",
        f"Rows (6n = {6 * chain.n}): segment by segment ({', '.join(chain.names)}), F x y z then M x y z,",
        "ICS (N, N*m): row 6i+a is F_i[a], row 6i+3+a is M_i[a].",
        f"Columns (k = {len(cols)}), in this order:",
    ]
    line = " "
    for c in cols:
        if len(line) + len(c.name) + 1 > 92:
            lines.append(line)
            line = " "
        line += " " + c.name
    return lines + [line, "Every output is dense (structural zeros written as 0); W, when an output, is the",
                    "wrench rows (6n x 1)."]


# -- evaluation over frames ------------------------------------------------------------------------
def _run(f: ca.Function, batch: Batch, seed: np.ndarray, backend: str, threads: int,
         description: Sequence[str], form: str) -> Dict[str, np.ndarray]:
    """Every output of ``f`` over the frames of ``batch``, ``(T, rows)``; ``seed`` ``(T, m)``
    the per-frame values of its last input."""
    extra = f.name_in()[-1]
    if backend == "c":
        from ..compiled import derivatives as c_derivatives

        comp = c_derivatives.compiled(f, batch.signature.chain, description, form)
        return comp.run(batch, threads, extra={extra: seed})
    args = slot_args(batch)
    args[extra] = seed.T
    n, T = batch.signature.chain.n, batch.T
    cols = {s.name: s.cols(n) for s in batch.signature.inputs if s.per_frame}
    cols[extra] = 1
    out = {name: np.empty((T, f.size1_out(name))) for name in f.name_out()}
    run_in_chunks(f, args, cols, T, out)
    return out


def _per_frame(name: str, value: object, T: int, width: int, what: str) -> np.ndarray:
    """``value`` as ``(T, width)`` float64: ``(T, width)`` as is, ``(width,)`` repeated in
    every frame; anything else raises :class:`InputError` naming ``name`` and the shapes."""
    arr = _as_float(name, value)
    if arr.shape == (width,):
        return np.ascontiguousarray(np.broadcast_to(arr, (T, width)))
    if arr.shape != (T, width):
        raise InputError(f"{name}: expected shape ({T}, {width}) (frames, {what}) or ({width},) (the same in "
                         f"every frame), got {arr.shape}")
    return np.ascontiguousarray(arr)


def _measured_rows(chain: Chain, W_meas: object, T: int) -> np.ndarray:
    """``W_meas`` as ``(T, 6n)``: an array in row order, or a mapping with ``F``, ``M``
    ``(T, n, 3)`` (e.g. the result of :func:`gidsym.evaluate`)."""
    n = chain.n
    if isinstance(W_meas, Mapping):
        missing = [k for k in ("F", "M") if k not in W_meas]
        if missing:
            raise InputError(f"W_meas: a mapping needs 'F' and 'M' ((T, n, 3) each, ICS); missing {missing}")
        F, M = _as_float("W_meas['F']", W_meas["F"]), _as_float("W_meas['M']", W_meas["M"])
        for key, a in (("F", F), ("M", M)):
            if a.shape != (T, n, 3):
                raise InputError(f"W_meas[{key!r}]: expected shape ({T}, {n}, 3) (frames, segments in order "
                                 f"{', '.join(chain.names)}, x y z; ICS), got {a.shape}")
        return np.ascontiguousarray(np.stack([F, M], axis=2).reshape(T, 6 * n))
    arr = _as_float("W_meas", W_meas)
    if arr.shape != (T, 6 * n):
        raise InputError(f"W_meas: expected shape ({T}, {6 * n}) (frames, rows: segment by segment F x y z then "
                         f"M x y z, ICS; or a mapping with 'F', 'M' ({T}, {n}, 3)), got {arr.shape}")
    return np.ascontiguousarray(arr)


def _setup(chain: Chain, wrt: Union[str, Sequence[str]], kind: str, backend: str, entry: str, form: str,
           arrays: Mapping[str, object], threads: object, value: bool = False
           ) -> Tuple[List[Column], ca.Function, Batch, List[str]]:
    check_options(backend, "dense")
    check_threads(threads)
    if not isinstance(value, bool):
        raise InputError(f"value {value!r}: expected True (also return W) or False")
    cols = columns(chain, wrt, entry)
    f = reduced_function(chain, wrt, kind, entry, form, value)
    batch = prepare(chain, arrays, entry=entry)
    return cols, f, batch, reduced_description(chain, cols, kind, entry, form)


def jvp(
    chain: Chain,
    wrt: Union[str, Sequence[str]],
    v: object,
    *,
    backend: str = "casadi",
    value: bool = False,
    entry: str = "quaternion",
    form: str = "lean",
    threads: int = 1,
    **arrays: object,
) -> Dict[str, object]:
    """``J v`` per frame by forward-mode AD, without forming ``J``.

    ``wrt``: as :func:`gidsym.jacobian` (a group, slot, load or entry name, or a list), ``k``
    columns. ``v``: the tangent, ``(T, k)`` (one per frame) or ``(k,)`` (the same in every
    frame), in the order of ``columns``. ``arrays``: the batch inputs of
    :func:`gidsym.evaluate`. ``backend``: ``"casadi"`` or ``"c"`` (compiled, ``threads``
    threads: an integer >= 1, checked on every backend, an :class:`~gidsym.errors.InputError`
    otherwise; the CasADi backend runs on one). Returns ``Jv`` ``(T, 6n)`` (``= J[t] @ v[t]``), ``rows`` (6n names), ``columns``
    (k names) and, when ``value``, ``W`` ``(T, 6n)``: the wrench rows from the same kernel
    (the nominal values shared with the derivative; benchmarks/RESULTS.md has both costs).
    """
    cols, f, batch, desc = _setup(chain, wrt, "jvp", backend, entry, form, arrays, threads, value)
    seed = _per_frame("v", v, batch.T, len(cols), f"one tangent entry per column of wrt {wrt!r}")
    out = _run(f, batch, seed, backend, threads, desc, form)
    res: Dict[str, object] = {"Jv": out["Jv"], "rows": row_names(chain), "columns": [c.name for c in cols]}
    if value:
        res["W"] = out["W"]
    return res


def vjp(
    chain: Chain,
    wrt: Union[str, Sequence[str]],
    r: object,
    *,
    backend: str = "casadi",
    value: bool = False,
    entry: str = "quaternion",
    form: str = "lean",
    threads: int = 1,
    **arrays: object,
) -> Dict[str, object]:
    """``Jᵀ r`` per frame by reverse-mode AD, without forming ``J``.

    ``r``: the cotangent, ``(T, 6n)`` (one per frame) or ``(6n,)`` (the same in every frame),
    in the order of ``rows``. Returns ``JTr`` ``(T, k)`` (``= J[t].T @ r[t]``, per frame also for
    BSPs: sum over frames for the batch's total), ``rows``, ``columns`` (and ``W`` ``(T, 6n)``
    when ``value``). Other arguments as :func:`jvp`.
    """
    cols, f, batch, desc = _setup(chain, wrt, "vjp", backend, entry, form, arrays, threads, value)
    seed = _per_frame("r", r, batch.T, 6 * chain.n, "one entry per wrench row, segment by segment F x y z then M x y z")
    out = _run(f, batch, seed, backend, threads, desc, form)
    res: Dict[str, object] = {"JTr": out["JTr"], "rows": row_names(chain), "columns": [c.name for c in cols]}
    if value:
        res["W"] = out["W"]
    return res


def _kind_of_columns(chain: Chain, cols: Sequence[Column], wrt: object, entry: str) -> bool:
    """Whether every column is a constant of the batch (BSPs, gravity); raises when ``wrt``
    mixes them with per-frame columns."""
    per_frame = {s.name: s.per_frame for s in Signature(chain, entry=entry, bsp="input").inputs}
    kinds = {per_frame[c.slot] for c in cols}
    if len(kinds) > 1:
        const = sorted({c.slot for c in cols if not per_frame[c.slot]})
        frame = sorted({c.slot for c in cols if per_frame[c.slot]})
        raise InputError(
            f"wrt {wrt!r} mixes constants of the batch ({', '.join(const)}: one gradient summed over frames, "
            f"shape (k,)) with per-frame inputs ({', '.join(frame)}: one gradient per frame, shape (T, k)); "
            "call value_and_gradient once for each kind"
        )
    return kinds == {False}


def value_and_gradient(
    chain: Chain,
    wrt: Union[str, Sequence[str]],
    W_meas: object,
    *,
    backend: str = "casadi",
    entry: str = "quaternion",
    form: str = "lean",
    threads: int = 1,
    **arrays: object,
) -> Dict[str, object]:
    """``f = ½ Σ_t ‖W_t − W_meas,t‖²`` and its gradient with respect to ``wrt``.

    ``W_meas``: the target wrenches, ``(T, 6n)`` in the order of ``rows`` (ICS, N and N·m), or a
    mapping with ``F``, ``M`` ``(T, n, 3)`` (as :func:`gidsym.evaluate` returns them).
    ``wrt``: as :func:`gidsym.jacobian`, all of one kind (module docstring). Returns ``value``
    (float), ``gradient``: ``(k,)`` ``= Σ_t J_tᵀ (W_t − W_meas,t)`` for BSPs and gravity
    (constants of the batch), ``(T, k)`` (row ``t`` ``= J_tᵀ (W_t − W_meas,t)``) for kinematics
    and loads (per-frame inputs); ``frames_used`` (int) and ``nan_frames`` (indices, ``(m,)``):
    frames with a non-finite residual or gradient term are left out of the sums (their
    per-frame gradient row is NaN; no frame left: value and gradient NaN, not a false optimum
    of 0); ``rows``, ``columns``. Other arguments as :func:`jvp`.
    """
    cols, f, batch, desc = _setup(chain, wrt, "value_and_gradient", backend, entry, form, arrays, threads)
    constant = _kind_of_columns(chain, cols, wrt, entry)
    seed = _measured_rows(chain, W_meas, batch.T)
    out = _run(f, batch, seed, backend, threads, desc, form)
    value, grad = out["value"][:, 0], out["gradient"]
    bad = ~(np.isfinite(value) & np.all(np.isfinite(grad), axis=1))
    good = ~bad
    if constant:
        gradient = grad[good].sum(axis=0) if good.any() else np.full(len(cols), np.nan)
    else:
        gradient = grad.copy()
        gradient[bad] = np.nan
    return {
        "value": float(value[good].sum()) if good.any() else float("nan"),
        "gradient": gradient,
        "frames_used": int(good.sum()),
        "nan_frames": np.flatnonzero(bad),
        "rows": row_names(chain),
        "columns": [c.name for c in cols],
    }
