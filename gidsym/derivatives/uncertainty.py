"""First-order propagation of input uncertainty to the joint wrenches, and plots of the bands.

For inputs ``x`` with covariance ``Σ`` (per frame), the wrench ``W(x)`` has, to first order,
covariance ``J Σ Jᵀ`` with ``J = ∂W/∂x`` the exact Jacobian of :func:`gidsym.jacobian`; the
bands are the square roots of its diagonal: one standard deviation per frame and per force
and moment component (ICS). First order is exact for inputs the wrench is linear in (mass,
inertia, GRF, GRM, accelerations) taken one at a time; for the others (centre of mass,
angular velocities, CoP together with GRF, attitudes) it neglects the curvature, which a
Monte Carlo test bounds on the lower limb.

Parameter names (keys of ``std``) may be any of, for each input entry:

* its full name: ``foot.mass``, ``foot.com.x``, ``thigh.inertia.xy``, ``shank.q.s``,
  ``ground.cop.x``, ``plate_r.grf.z``, ``gravity.z``;
* its slot for one owner: ``foot.com`` (x, y, z), ``ground.cop``, ``shank.qdot``;
* its slot (and component) for every owner: ``mass``, ``com``, ``com.y``, ``cop``, ``grf.z``;
* its group: ``bsp``, ``kinematics``, ``loads``, ``gravity``.

Values: a standard deviation in the input's unit (``0.02`` for ±2 cm of centre of mass), or a
relative one as a string, ``"10%"``: 10 % of the absolute nominal value (of each frame, for the
per-frame inputs). Named entries are independent; correlated ones take ``cov`` (a ``k × k``
symmetric positive semi-definite matrix, per batch) with ``params``, its ``k`` full names.
A parameter named twice (by ``mass`` and ``foot.mass``, or in ``std`` and ``cov``) is an error.
"""

from __future__ import annotations

from typing import Dict, List, Mapping, Sequence, Tuple, Union

import numpy as np

from ..backends.batch import Batch, check_threads, prepare
from ..core.signature import GROUPS
from ..errors import InputError
from ..model.chain import Chain
from .jacobians import Column, all_columns, parameter_aliases, wrench_and_jacobian

#: Tolerances of the covariance checks, both unit-free: asymmetry relative to
#: ``sqrt(cov_ii cov_jj)``, negative eigenvalues of the correlation matrix ``D^-1/2 C D^-1/2``.
COV_SYM_RTOL = 1e-10
COV_PSD_RTOL = 1e-10

StdValue = Union[float, str]


def _nominal(batch: Batch, c: Column) -> np.ndarray:
    """The input value of column ``c``: ``(T,)`` for per-frame inputs, a scalar otherwise."""
    blocks = batch.slot_blocks(c.slot)  # (T, cols, rows) or (cols, rows)
    return np.asarray(blocks[..., c.col, c.row])


def _std_value(key: str, value: object) -> Tuple[float, bool]:
    """``(value, relative)`` of one ``std`` entry."""
    if isinstance(value, str):
        text = value.strip()
        if text.endswith("%"):
            try:
                v = float(text[:-1]) / 100.0
            except ValueError:
                v = float("nan")
            if np.isfinite(v) and v >= 0:
                return v, True
        raise InputError(f"std[{key!r}] = {value!r}: expected a number ≥ 0 (the input's unit) or a percentage like '10%'")
    if isinstance(value, (bool, np.bool_)):
        raise InputError(f"std[{key!r}] = {value!r}: expected a finite number ≥ 0 (the input's unit) or a "
                         f"percentage like '10%', not a boolean")
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        v = float("nan")
    if not np.isfinite(v) or v < 0:
        raise InputError(f"std[{key!r}] = {value!r}: expected a finite number ≥ 0 (the input's unit) or a percentage like '10%'")
    return v, False


def _unknown(chain: Chain, key: object, aliases: Mapping[str, object]) -> InputError:
    examples = [n for n in (f"{chain.names[0]}.mass", f"{chain.names[0]}.com", "com.y", "mass", "bsp") if n in aliases]
    loads = [f"{ld}.cop" for ld in chain.loads][:1]
    return InputError(
        f"unknown parameter {key!r} for chain {chain.name!r}: expected a full input name "
        f"(segment.slot.component, load.slot.component, gravity.z), a segment's or load's slot, "
        f"a slot (component) for all owners or a group ({', '.join(GROUPS)}); e.g. "
        f"{', '.join(examples + loads)} (segments: {', '.join(chain.names)})"
    )


def _check_cov(cov: object, params: Sequence[str] | None) -> np.ndarray:
    """``cov`` as a float matrix, checked: real finite numbers, ``k × k`` for the ``k`` params,
    non-negative variances, symmetric and positive semi-definite, both checks unit-free (the
    parameters may be kg and m: the tolerances apply to the correlation matrix)."""
    if params is None:
        raise InputError("cov given without params: name its rows and columns (full input names, e.g. 'foot.mass')")
    if isinstance(params, str) or not isinstance(params, Sequence):
        raise InputError(f"params: expected a list of full input names (e.g. ['foot.mass']), got {params!r}")
    A = np.asarray(cov)
    if A.dtype.kind == "O":
        try:
            A = A.astype(float)
        except (TypeError, ValueError):
            raise InputError("cov: expected a matrix of real numbers") from None
    if A.dtype.kind not in "iuf":
        raise InputError(f"cov: expected a matrix of real numbers, got dtype {A.dtype}")
    C = A.astype(float)
    k = len(params)
    if C.shape != (k, k):
        raise InputError(f"cov: expected shape ({k}, {k}) for {k} params, got {C.shape}")
    if not np.all(np.isfinite(C)):
        raise InputError("cov: expected finite entries")
    var = np.diagonal(C)
    if np.any(var < 0):
        i = int(np.argmin(var))
        raise InputError(f"cov[{params[i]!r}, {params[i]!r}] = {var[i]:.6g}: a variance is ≥ 0")
    d = np.sqrt(var)
    scale = np.outer(d, d)
    asym = np.abs(C - C.T)
    if asym.size and np.any(asym > COV_SYM_RTOL * scale):
        i, j = (int(x) for x in np.unravel_index(np.argmax(asym - COV_SYM_RTOL * scale), asym.shape))
        raise InputError(
            f"cov is not symmetric: cov[{params[i]!r}, {params[j]!r}] = {C[i, j]:.6g} but "
            f"cov[{params[j]!r}, {params[i]!r}] = {C[j, i]:.6g} (tolerance {COV_SYM_RTOL:g} of "
            f"sqrt(cov_ii cov_jj))"
        )
    S = 0.5 * (C + C.T)
    pos = var > 0
    zero_rows = np.flatnonzero(~pos)
    for i in map(int, zero_rows):  # a zero variance: no covariance with anything
        j = int(np.argmax(np.abs(S[i])))
        if S[i, j] != 0:
            raise InputError(
                f"cov is not positive semi-definite: cov[{params[i]!r}, {params[j]!r}] = {S[i, j]:.6g} "
                f"but the variance of {params[i]!r} is 0"
            )
    if np.any(pos):
        R = S[np.ix_(pos, pos)] / scale[np.ix_(pos, pos)]  # the correlation matrix: unit-free
        eig = np.linalg.eigvalsh(R)
        if eig[0] < -COV_PSD_RTOL:
            raise InputError(
                f"cov is not positive semi-definite: smallest eigenvalue of its correlation matrix "
                f"D^-1/2 cov D^-1/2 is {eig[0]:.6g} (tolerance {COV_PSD_RTOL:g}); a covariance has no "
                f"negative variance along any direction (|correlation| ≤ 1 for a pair)"
            )
    return C


def propagate(
    chain: Chain,
    std: Mapping[str, StdValue] | None = None,
    cov: object = None,
    params: Sequence[str] | None = None,
    backend: str = "casadi",
    *,
    entry: str = "quaternion",
    form: str = "lean",
    threads: int = 1,
    derived: Mapping[str, Mapping[str, object]] | None = None,
    **arrays: object,
) -> Dict[str, object]:
    """First-order standard deviations of every proximal wrench component, per frame.

    ``std``: parameter name → standard deviation (module docstring: names, ``"10%"``);
    ``cov`` ``(k, k)`` with ``params`` (k full names): correlated inputs (per batch). Either or
    both (disjoint). ``arrays``: the batch inputs of :func:`gidsym.evaluate`; ``backend``: that
    of the Jacobian (``"casadi"`` or ``"c"``); ``threads``: as :func:`gidsym.jacobian` (an integer
    >= 1, checked on every backend).

    ``derived``: inputs computed from a parameter, ``{param: {input: d}}`` (full names; ``d``
    a number or (T,) per frame: ``∂input/∂param``): the parameter's sensitivity is then its own
    Jacobian column plus ``Σ d · (the input's column)``, the chain rule through the
    computation that made the input. E.g. with ``entry="motion"`` the centre-of-mass
    acceleration is computed from the centre of mass: ``{"foot.com.x": {"foot.acom.x": ...}}``
    (``gidsym.Result.propagate`` passes it). Entries for parameters not taken as uncertain are
    ignored; a derived input may not itself be uncertain.

    Returns ``F``, ``M`` (T, n, 3): the wrench at the nominal inputs (ICS); ``F_std``,
    ``M_std`` (T, n, 3): their first-order standard deviations; ``F_cov``, ``M_cov``
    (T, n, 3, 3): the covariance of each segment's ICS force and moment components (their
    diagonal is ``F_std²``, ``M_std²``; it gives the deviations of any other components, e.g.
    JCS ones: :func:`gidsym.lab.outputs.joint_wrench_std`); ``params``: the names of the inputs
    taken as uncertain; ``segments``: the segment names (the second axis).
    """
    check_threads(threads)
    if std is None and cov is None:
        raise InputError("propagate: give std= (standard deviations by name) or cov= with params=")
    if params is not None and cov is None:
        raise InputError("propagate: params= names the rows of cov=, which is missing")
    if std is not None and not isinstance(std, Mapping):
        raise InputError(f"std: expected a mapping of parameter names to standard deviations, got {type(std).__name__}")
    if not std and cov is None:
        raise InputError("propagate: std= is empty and there is no cov=: nothing to propagate")
    batch = prepare(chain, arrays, entry=entry)
    aliases = parameter_aliases(chain, entry)
    owner: Dict[str, str] = {}
    cols: List[Column] = []
    sigma: List[np.ndarray] = []
    for key, value in (std or {}).items():
        if not isinstance(key, str) or key not in aliases:
            raise _unknown(chain, key, aliases)
        v, rel = _std_value(key, value)
        for c in aliases[key]:
            if c.name in owner:
                raise InputError(f"parameter {c.name!r} named twice in std (by {owner[c.name]!r} and {key!r})")
            owner[c.name] = key
            cols.append(c)
            s = v * np.abs(_nominal(batch, c)) if rel else np.asarray(v)
            sigma.append(np.broadcast_to(s, (batch.T,)))
    C = None
    cov_cols: List[Column] = []
    if cov is not None:
        C = _check_cov(cov, params)
        table = all_columns(chain, entry)
        for p in params or ():
            if p not in table:
                raise _unknown(chain, p, aliases) if p not in aliases else InputError(
                    f"cov params: {p!r} names {len(aliases[p])} inputs; cov needs one full name per row "
                    f"(e.g. {aliases[p][0].name!r})"
                )
            if p in owner:
                raise InputError(f"parameter {p!r} named twice (in std by {owner[p]!r}, and in cov params)")
            owner[p] = "cov"
            cov_cols.append(table[p])
    all_cols = cols + cov_cols
    links, extra = _derived(chain, entry, derived, all_cols, owner, batch.T)
    W, J = wrench_and_jacobian(chain, all_cols + extra, batch, form, backend, threads)  # (T, 6n), (T, 6n, k)
    k = len(all_cols)
    for j, terms in links.items():  # the chain rule through the derived inputs
        for e, d in terms:
            J[:, :, j] += d[:, None] * J[:, :, k + e]
    J = J[:, :, :k]
    k_std = len(cols)
    T, n = batch.T, chain.n
    cov_wrench = np.zeros((T, n, 2, 3, 2, 3))  # per segment: (F, M) × (F, M) blocks
    J_blocks = J.reshape(T, n, 2, 3, k)
    if k_std:
        S = np.stack(sigma, axis=1)  # (T, k_std)
        J_scaled = J_blocks[..., :k_std] * S[:, None, None, None, :]
        cov_wrench += np.einsum("tnaij,tnbkj->tnaibk", J_scaled, J_scaled)
    if C is not None and cov_cols:
        J_cov = J_blocks[..., k_std:]
        cov_wrench += np.einsum("tnaij,jl,tnbkl->tnaibk", J_cov, C, J_cov)
    F_cov, M_cov = cov_wrench[:, :, 0, :, 0, :], cov_wrench[:, :, 1, :, 1, :]
    mean = W.reshape(T, n, 2, 3)
    # where the wrench is NaN (missing input data) its spread is unknown too, even where the
    # Jacobian happens to be finite (a loads Jacobian does not depend on a NaN attitude)
    nan = np.isnan(mean)  # (T, n, 2, 3)
    F_cov = np.where(nan[:, :, 0, :, None] | nan[:, :, 0, None, :], np.nan, F_cov)
    M_cov = np.where(nan[:, :, 1, :, None] | nan[:, :, 1, None, :], np.nan, M_cov)
    return {
        "F": mean[:, :, 0].copy(), "M": mean[:, :, 1].copy(),
        "F_std": _std_of(F_cov), "M_std": _std_of(M_cov),
        "F_cov": F_cov.copy(), "M_cov": M_cov.copy(),
        "params": [c.name for c in all_cols],
        "segments": list(chain.names),
    }


def _std_of(cov: np.ndarray) -> np.ndarray:
    """Standard deviations ``(..., 3)`` from covariances ``(..., 3, 3)`` (rounding below 0 → 0)."""
    return np.sqrt(np.maximum(np.diagonal(cov, axis1=-2, axis2=-1), 0.0))


def _derived(chain: Chain, entry: str, derived: Mapping[str, Mapping[str, object]] | None,
             cols: Sequence[Column], owner: Mapping[str, str], T: int
             ) -> Tuple[Dict[int, List[Tuple[int, np.ndarray]]], List[Column]]:
    """Validate ``derived`` (see :func:`propagate`): ``{param column index: [(extra column
    index, d (T,)), ...]}`` and the extra (derived-input) columns to differentiate."""
    if not derived:
        return {}, []
    table = all_columns(chain, entry)
    index = {c.name: j for j, c in enumerate(cols)}
    links: Dict[int, List[Tuple[int, np.ndarray]]] = {}
    extra: List[Column] = []
    where: Dict[str, int] = {}
    for param, deps in derived.items():
        if param not in table:
            raise InputError(f"derived: {param!r} is not a full input name of chain {chain.name!r} "
                             f"(entry {entry!r}), e.g. {chain.names[0]}.com.x")
        if param not in index:
            continue  # not uncertain here: nothing to carry
        for name, d in (deps or {}).items():
            if name not in table:
                raise InputError(f"derived[{param!r}]: {name!r} is not a full input name of chain "
                                 f"{chain.name!r} (entry {entry!r}), e.g. {chain.names[0]}.acom.x")
            if name in owner:
                raise InputError(f"derived[{param!r}]: {name!r} is itself taken as uncertain (by "
                                 f"{owner[name]!r}); a derived input follows its parameter only")
            v = np.asarray(d, dtype=float)
            if v.shape not in ((), (T,)):
                raise InputError(f"derived[{param!r}][{name!r}]: expected a number or ({T},) per frame, got shape {v.shape}")
            if name not in where:
                where[name] = len(extra)
                extra.append(table[name])
            links.setdefault(index[param], []).append((where[name], np.broadcast_to(v, (T,))))
    return links, extra
