"""The inertial-parameter regressor of the joint wrenches, and π ↔ body segment parameters.

The regressor (docs/method.md §7): with ``π_i = (m, m c^s, I_P^s)``,
``I_P^s = I^s + m (|c^s|² E − c^s c^sᵀ)`` the inertia about the proximal point in the SCS, the
wrench is affine in ``π``: ``W = Y π + W_loads``. ``Y`` is derived from the model itself: the
BSP inputs are replaced by ``m = π_m``, ``c = (m c)/m``, ``I = I_P − (|m c|² E − (m c)(m c)ᵀ)/m``
and CasADi differentiates with respect to ``π``; the derivative is taken at ``π⁰ = (1, 0, 0)``
per segment, where that substitution is regular and exact (the terms quadratic in ``m c`` vanish
with their derivatives), and the constants are folded, so ``Y`` has no BSP input at all.
``W_loads`` is the model with ``m = 0``, ``c = 0``, ``I = 0`` in its own parameters: the external
loads carried to each proximal point. Neither evaluates the singular map at ``m = 0``, so ``Y`` and
``W_loads`` are exact for any ``π``, massless segments (``π_i = 0``) included. The identity
needs unit quaternions: for ``|q| = 1 + ε`` (batch validation accepts ``ε ≤ 1e-6``) the model's
terms quadratic in ``c`` differ from ``Y π`` by a relative ``O(ε)``. In the paper form it also
needs rates consistent with ``|q| = 1`` (``q·q̇ = 0``, ``q·q̈ + |q̇|² = 0``): off them by ``δ`` its
wrench departs from ``Y π + W_loads`` by ``O(δ)`` (rates rounded to 9 digits: ~1e-12 ``|W|``), the
lean form's does not (the forms are equal on the manifold only, :func:`gidsym.jacobian`). It
needs the quaternion entry too: with ``entry="motion"`` the centre-of-mass acceleration is an
input, and the wrench is not linear in ``π``.

Rows of ``Y`` and ``W_loads`` are those of the Jacobians (:mod:`gidsym.derivatives.jacobians`:
segment by segment, ``F x y z`` then ``M x y z``, ICS); columns of ``Y`` are ``π_i`` segment by
segment, in :data:`PI_NAMES` order.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Dict, List, Mapping, Tuple

import casadi as ca
import numpy as np

from ..backends.batch import BSP_NAMES, Batch, check_threads, prepare
from ..backends.casadi_model import SymbolicModel
from ..core.spatial import Sym6, Vec3, matrix_from_sym6, parallel_axis, sym6_from_matrix
from ..model.chain import Chain
from .jacobians import check_options, forward_jacobian, function_name, row_names, run_over_frames, scatter, wrench_rows

#: Names of the ten inertial parameters of one segment, in the regressor's column order.
PI_NAMES = ("mass", "mcom.x", "mcom.y", "mcom.z",
            "inertia_P.xx", "inertia_P.yy", "inertia_P.zz", "inertia_P.xy", "inertia_P.xz", "inertia_P.yz")


# -- the symbolic regressor ------------------------------------------------------------------------
def _bsp_of_pi(pi: ca.SX, i: int) -> Tuple[ca.SX, ca.SX, ca.SX]:
    """Segment ``i``'s (mass, com (3, SCS), inertia (6, SCS, at the centre of mass)) as
    expressions of its ``π`` column ``(m, m c, I_P)``."""
    m = pi[0, i]
    mcom = (pi[1, i], pi[2, i], pi[3, i])
    inertia_P = (pi[4, i], pi[5, i], pi[6, i], pi[7, i], pi[8, i], pi[9, i])
    com = [mc / m for mc in mcom]
    inertia = parallel_axis(inertia_P, -1 / m, mcom)
    return m, ca.vertcat(*com), ca.vertcat(*inertia)  # type: ignore[return-value]  # casadi types vertcat as Sparsity


@lru_cache(maxsize=16)
def _regressor_function(chain: Chain, form: str, at: Tuple[float, ...]) -> ca.Function:
    ins, outs, sig = SymbolicModel(chain, form, "quaternion").expressions(bsp="input")
    syms = dict(zip([s.name for s in sig.inputs], ins))
    W = wrench_rows(outs[0], outs[1])
    n = chain.n
    pi = ca.SX.sym("pi", 10, n)
    parts = [_bsp_of_pi(pi, i) for i in range(n)]
    bsp_syms = [syms["mass"], syms["com"], syms["inertia"]]
    bsp_of_pi = [ca.horzcat(*[p[0] for p in parts]), ca.horzcat(*[p[1] for p in parts]),
                 ca.horzcat(*[p[2] for p in parts])]
    W_pi = ca.substitute([W], bsp_syms, bsp_of_pi)[0]
    rest = [syms[s.name][r, c] for s in sig.inputs if s.group != "bsp"
            for c in range(s.cols(n)) for r in range(s.rows)]
    Y = forward_jacobian(W_pi, ca.vec(pi), rest)  # columns: π of segment 0 (10), then segment 1 ...
    Y = ca.sparsify(ca.substitute(Y, ca.vec(pi), ca.DM(at)))  # fold π = π⁰: no BSP input left
    zeros = [ca.DM.zeros(*s.shape) for s in bsp_syms]
    W_loads = ca.substitute([W], bsp_syms, zeros)[0]
    keep = [s for s in sig.inputs if s.group != "bsp"]
    return ca.Function(
        function_name(f"{chain.name}_regressor"),
        [syms[s.name] for s in keep],
        [Y, W_loads],
        [s.name for s in keep],
        ["Y", "W_loads"],
        {"cse": True},
    )


def regressor_function(chain: Chain, form: str = "lean", at: np.ndarray | None = None) -> ca.Function:
    """The per-frame regressor as a named ``casadi.Function``.

    Inputs: the kinematic slots, ``gravity`` and the load slots (no BSPs); outputs ``Y``
    (``6n × 10n``; rows as the Jacobians, columns per segment ``π_i`` in :data:`PI_NAMES` order)
    and ``W_loads`` (``6n × 1``). ``at``: the point ``π⁰`` (``(n, 10)``) where the derivative is
    taken; the default ``m = 1, m c = 0, I_P = 0`` is exact. Any other regular point gives the
    same ``Y`` up to rounding (a test of the linearity).
    """
    n = chain.n
    if at is None:
        at_arr = np.zeros((n, 10))
        at_arr[:, 0] = 1.0
    else:
        at_arr = np.asarray(at, dtype=float).reshape(n, 10)
        if np.any(at_arr[:, 0] == 0):
            raise ValueError("regressor_function: π⁰ needs non-zero masses (c = m c / m)")
    return _regressor_function(chain, form, tuple(at_arr.ravel()))  # vec order: segment 0 first


# -- evaluation over frames --------------------------------------------------------------------
# -- over frames ----------------------------------------------------------------------------------
def _prepare_regressor(chain: Chain, arrays: Mapping[str, object]) -> Tuple[Batch, np.ndarray]:
    """Validate the inputs; BSPs are optional (the regressor does not use them). Returns the
    batch and ``π`` ``(n, 10)`` of the BSPs known (chain values or overrides), NaN elsewhere."""
    arrays = dict(arrays)
    unknown = np.zeros(chain.n, dtype=bool)
    # A free field not given: the chain's values, a placeholder (any valid value: the regressor
    # does not use them) in the free segments only, whose π is NaN.
    placeholders = {"mass": 1.0, "com": np.zeros(3), "inertia": np.eye(3)}
    defaults = chain.bsp_arrays()
    free = {f for _, f in chain.free_fields()}
    for f in BSP_NAMES:
        if f in free and f not in arrays:
            is_free = np.array([s.is_free(f) for s in chain.segments])
            value = defaults[f].copy()
            value[is_free] = placeholders[f]
            arrays[f] = value
            unknown |= is_free
    batch = prepare(chain, arrays)
    pi = bsp_to_pi(batch.mass, batch.com, matrix_from_sym6(batch.slot("inertia")))
    pi[unknown] = np.nan
    return batch, pi


def regressor(
    chain: Chain,
    backend: str = "casadi",
    *,
    form: str = "lean",
    threads: int = 1,
    **arrays: object,
) -> Dict[str, object]:
    """The inertial-parameter regressor over T frames: ``W = Y π + W_loads``.

    ``arrays``: the batch inputs of :func:`gidsym.evaluate` (entry ``"quaternion"``); BSPs are
    optional (free BSPs need no value: identification). Returns ``Y`` ``(T, 6n, 10n)`` (rows as
    :func:`jacobian`, columns segment by segment in :data:`PI_NAMES` order: m, m c_x, m c_y,
    m c_z, I_xx, I_yy, I_zz, I_xy, I_xz, I_yz of ``I_P`` in the SCS, tensor elements),
    ``W_loads`` ``(T, 6n)`` (the external loads carried to each proximal point, ICS),
    ``columns`` (``foot.mass``, ``foot.mcom.x``, ``foot.inertia_P.xy``...), ``rows``, and
    ``pi`` ``(10n,)``: π of the chain's BSPs (or the ``mass``/``com``/``inertia`` given), NaN
    for free ones not given, so that ``Y @ pi + W_loads`` is the wrench. ``backend``, ``threads``:
    as :func:`gidsym.jacobian` (``threads`` checked on every backend).
    """
    check_options(backend, "dense")
    check_threads(threads)
    f = regressor_function(chain, form)
    batch, pi = _prepare_regressor(chain, arrays)
    out = run_over_frames(f, batch, backend, threads, regressor_description(chain, form), form)
    return {
        "Y": scatter(out["Y"], f.sparsity_out("Y")),
        "W_loads": scatter(out["W_loads"], f.sparsity_out("W_loads"))[:, :, 0],
        "columns": [f"{seg}.{p}" for seg in chain.names for p in PI_NAMES],
        "rows": row_names(chain),
        "pi": pi.ravel(),
    }


def regressor_description(chain: Chain, form: str) -> List[str]:
    """The layout of the regressor function's outputs, as lines (the C header's description)."""
    return [
        f"The inertial-parameter regressor of chain {chain.name!r} (form {form!r}): W = Y pi + W_loads",
        "(exact for unit quaternions). Rows (6n) of Y and W_loads: segment by segment in chain",
        f"order ({', '.join(chain.names)}), F x y z then M x y z, ICS. Columns of Y (10n): per",
        "segment pi_i = (m, m c_x, m c_y, m c_z, I_xx, I_yy, I_zz, I_xy, I_xz, I_yz), with",
        "I = I_P = I_c + m (|c|^2 E - c c^T) about the proximal point, SCS, tensor elements.",
        "W_loads: the external loads carried to each proximal point (the massless chain).",
        "Y is sparse with a fixed pattern: each frame stores its structural nonzeros in CasADi's",
        "compressed-column order; <function>_sparsity_out gives the pattern.",
    ]


# -- π ↔ BSPs ------------------------------------------------------------------------------------
def _symmetric_sym6(inertia: object) -> np.ndarray:
    """``(..., 3, 3)`` → ``(..., 6)`` (:data:`gidsym.core.spatial.SYM6_ORDER`), checked symmetric."""
    I = np.asarray(inertia, dtype=float)
    if I.shape[-2:] != (3, 3):
        raise ValueError(f"inertia: expected shape (..., 3, 3), got {I.shape}")
    asym = np.max(np.abs(I - np.swapaxes(I, -1, -2)), initial=0.0)
    if asym > 1e-9 * max(np.max(np.abs(I), initial=0.0), 1e-300):
        raise ValueError(f"inertia: not symmetric (max |I − Iᵀ| = {asym:.3g} kg·m²)")
    return sym6_from_matrix(I)


def bsp_to_pi(mass: object, com: object, inertia: object) -> np.ndarray:
    """π from the BSPs: ``mass`` (...,) kg, ``com`` (..., 3) m (SCS, from P), ``inertia``
    (..., 3, 3) kg·m² (at the centre of mass, SCS) → ``(..., 10)``: ``m, m c, I_P`` with
    ``I_P = I + m (|c|² E − c cᵀ)`` as ``xx yy zz xy xz yz`` (tensor elements)."""
    m = np.asarray(mass, dtype=float)
    c = np.asarray(com, dtype=float)
    if c.shape[-1:] != (3,) or c.shape[:-1] != m.shape:
        raise ValueError(f"com: expected shape {m.shape + (3,)} for mass of shape {m.shape}, got {c.shape}")
    I6 = _symmetric_sym6(inertia)
    if I6.shape[:-1] != m.shape:
        raise ValueError(f"inertia: expected shape {m.shape + (3, 3)}, got {np.asarray(inertia).shape}")
    inertia_P = parallel_axis(_sym6_components(I6), m, _vec3_components(c))
    return np.stack([m, m * c[..., 0], m * c[..., 1], m * c[..., 2], *inertia_P], axis=-1)


def pi_to_bsp(pi: object) -> Dict[str, np.ndarray]:
    """The BSPs of π ``(..., 10)``: ``mass`` (...,), ``com`` (..., 3), ``inertia`` (..., 3, 3) at
    the centre of mass. No physical check (an identified π may be non-physical: build a
    :class:`gidsym.Chain` to validate). ``m = 0``: the centre of mass is undefined; ``com`` is
    set to 0 and ``inertia`` to ``I_P`` when ``m c = 0``, and a ``ValueError`` is raised when
    ``m c ≠ 0`` (a massless body has no first moment)."""
    p = np.asarray(pi, dtype=float)
    if p.shape[-1:] != (10,):
        raise ValueError(f"pi: expected shape (..., 10) (m, m c, I_P per segment), got {p.shape}")
    m = p[..., 0]
    mcom = p[..., 1:4]
    zero = m == 0
    if np.any(zero & np.any(mcom != 0, axis=-1)):
        idx = np.argwhere(zero & np.any(mcom != 0, axis=-1))[0]
        raise ValueError(f"pi{list(idx)}: m = 0 with m c = {mcom[tuple(idx)].tolist()} ≠ 0 has no centre of mass")
    safe = np.where(zero, 1.0, m)
    com = np.where(zero[..., None], 0.0, mcom / safe[..., None])
    minus_inv_m = np.where(zero, 0.0, -1.0 / safe)
    inertia6 = parallel_axis(_sym6_components(p[..., 4:10]), minus_inv_m, _vec3_components(mcom))
    return {"mass": m.copy(), "com": com, "inertia": matrix_from_sym6(np.stack(inertia6, axis=-1))}


def _vec3_components(a: np.ndarray) -> Vec3:
    """``(..., 3)`` → its three components ``(...,)``, the input of the spatial kernels."""
    return (a[..., 0], a[..., 1], a[..., 2])


def _sym6_components(a: np.ndarray) -> Sym6:
    """``(..., 6)`` → its six components ``(...,)``, the input of the spatial kernels."""
    return (a[..., 0], a[..., 1], a[..., 2], a[..., 3], a[..., 4], a[..., 5])
