"""From poses to the inputs of the dynamics: quaternions, derivatives, zero-lag filters.

Named processing choices (docs/method.md §6):

* Rotation matrix → quaternion by Shepperd's method (the largest of ``1 + tr``,
  ``1 + 2R_xx − tr``, ``1 + 2R_yy − tr``, ``1 + 2R_zz − tr`` picks the stable formula, no
  singularity), then sign continuity (``q`` and ``−q`` are one attitude: flip when
  ``q_k · q_{k−1} < 0``, comparing across gaps with the last finite frame), then the residual
  ``max |R(q) − R|`` checked.
* Derivatives: ``"central"`` differences with MATLAB ``gradient`` semantics (central inside,
  one-sided first differences at the two ends: ``numpy.gradient(edge_order=1)``), or a cubic
  ``"spline"`` (``scipy.interpolate.make_smoothing_spline``, smoothing by generalised
  cross-validation unless ``lam`` is given) differentiated analytically.
* Zero-lag Butterworth: ``scipy.signal.butter(order, fc / (f / 2), output="sos")`` run
  forward and backward by ``sosfiltfilt`` with MATLAB's edge handling: odd reflection of
  ``3 order`` samples at each end (MATLAB ``filtfilt``'s ``3 (max(len(a), len(b)) − 1)``, the
  filter having ``order + 1`` coefficients; scipy's default pads three samples more: 15
  against 12 for order 4; we set ``padlen`` so the Dumas toolbox's numbers are reproduced),
  initial conditions from the steady state of a step (``sosfilt_zi``, as ``lfilter_zi`` for
  ``filtfilt``). Second-order sections, not the transfer function ``(b, a)``: the polynomial
  form loses its accuracy as the order grows and the normalised cut-off falls (its poles
  crowd at ``z = 1``): order 16 at 2 Hz and 100 Hz gave moments of 10²⁵ N·m, order 12 at
  1 Hz was already wrong, silently; the sections stay exact. For order 4 at 6 Hz (the
  default) the two forms agree, relative to the signal's largest value, to 5e-14 at 100 Hz
  (the toolbox's rate: its numbers are unchanged, tests/lab/test_kinematics.py), ~1e-12 at
  200 Hz, ~2e-11 at 500 Hz, ~2e-10 at 1 kHz and ~1e-9 at 2 kHz for positions (differentiated
  signals filtered, up to ~10 times more: ~1e-8 at 2 kHz); the sections are the accurate
  form (at 1 kHz they match the analytic response to 4e-14, the transfer function to 6e-11).
* Two orders, by name: ``"differentiate-then-filter"`` (the Dumas toolbox:
  ``q̇ = gradient(q)``, ``q̈ = gradient(q̇)``, ``p̈ = gradient(gradient(p))``, then ω, α and the
  centre-of-mass acceleration of Eqs. 21–23 formed, and only those filtered; they feed the
  ``entry="motion"`` of :func:`gidsym.evaluate`), and ``"filter-then-differentiate"`` (filter
  ``p`` and the quaternion components, renormalise ``q``, then differentiate; entry
  ``"quaternion"``).

Missing frames (NaN) split a signal into runs of finite frames; each run is differentiated and
filtered on its own, so a gap never spreads. A run too short for the filter (``≤ padlen``
frames) or for a derivative (1 frame) becomes NaN and is reported.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Callable, Dict, List, Sequence, Tuple

import numpy as np

from ..core import dynamics
from ..core import spatial as sp
from ..errors import DataError
from .arrays import finite_runs
from .notes import Note, warning

#: Largest accepted residual max |R(q) − R| after the quaternion extraction.
RESIDUAL_TOL = 1e-9

DERIVATIVES = ("differentiate-then-filter", "filter-then-differentiate")
DIFFERENTIATORS = ("central", "spline")


# -- quaternions ----------------------------------------------------------------------------------
def quaternion_from_matrix(R: np.ndarray) -> np.ndarray:
    """Shepperd's extraction: ``R`` (..., 3, 3) SCS → ICS rotations → unit ``q`` (..., 4),
    scalar first, with ``R(q) = R``. NaN matrices give NaN quaternions. No sign continuity
    (see :func:`quaternion_continuity`)."""
    R = np.asarray(R, dtype=float)
    shape = R.shape[:-2]
    M = R.reshape(-1, 3, 3)
    q = np.full((M.shape[0], 4), np.nan)
    ok = np.all(np.isfinite(M), axis=(1, 2))
    M = M[ok]
    tr = M[:, 0, 0] + M[:, 1, 1] + M[:, 2, 2]
    cand = np.stack([1 + tr, 1 + 2 * M[:, 0, 0] - tr, 1 + 2 * M[:, 1, 1] - tr, 1 + 2 * M[:, 2, 2] - tr], axis=1)
    k = np.argmax(cand, axis=1)
    out = np.empty((M.shape[0], 4))
    d32, d13, d21 = M[:, 2, 1] - M[:, 1, 2], M[:, 0, 2] - M[:, 2, 0], M[:, 1, 0] - M[:, 0, 1]
    s32, s13, s21 = M[:, 2, 1] + M[:, 1, 2], M[:, 0, 2] + M[:, 2, 0], M[:, 1, 0] + M[:, 0, 1]
    two = 2 * np.sqrt(np.max(cand, axis=1))  # 4 |q_k|
    # each case: the largest component from the diagonal, the others from off-diagonal terms
    rows = {
        0: (0.25 * two, d32 / two, d13 / two, d21 / two),
        1: (d32 / two, 0.25 * two, s21 / two, s13 / two),
        2: (d13 / two, s21 / two, 0.25 * two, s32 / two),
        3: (d21 / two, s13 / two, s32 / two, 0.25 * two),
    }
    for case, comps in rows.items():
        sel = k == case
        out[sel] = np.stack(comps, axis=1)[sel]
    out /= np.linalg.norm(out, axis=1, keepdims=True)
    q[ok] = out
    return q.reshape(shape + (4,))


def quaternion_continuity(q: np.ndarray) -> np.ndarray:
    """Flip signs along the frame axis (axis 0) so that consecutive finite frames have
    ``q_k · q_prev ≥ 0`` (``prev``: the last finite frame, across gaps). ``q`` (T, ..., 4).

    Vectorised: with ``d_k = q_k · q_prev`` of the frames as given, the sign ``s_k`` given
    to frame ``k`` is ``−1`` exactly when ``s_prev d_k < 0`` (the flipped previous frame is
    ``s_prev q_prev``), i.e. ``s_k = s_prev sign(d_k)``, restarting from ``+1`` where
    ``d_k = 0``: a cumulative product of signs between those restarts."""
    q = np.array(q, dtype=float, copy=True)
    flat = q.reshape(q.shape[0], -1, 4)
    if flat.shape[0] > 1 and np.isfinite(flat).all():  # every frame finite: all columns at once
        d = np.einsum("tji,tji->tj", flat[1:], flat[:-1])
        if not (d == 0).any():
            flips = np.cumprod(np.where(d < 0, -1.0, 1.0), axis=0)
            flat[1:] *= flips[..., None]
            return q
    for j in range(flat.shape[1]):
        idx: np.ndarray = np.flatnonzero(np.all(np.isfinite(flat[:, j]), axis=1))
        if idx.size < 2:
            continue
        v = flat[idx, j]
        d = np.einsum("ti,ti->t", v[1:], v[:-1])
        step = np.where(d < 0, -1.0, 1.0)  # step[m]: the sign factor of finite frame m + 1
        sign = np.ones(idx.size)
        restarts = np.flatnonzero(d == 0) + 1  # s = +1 there, the product starts again
        for a, b in zip(np.concatenate([[0], restarts]), np.concatenate([restarts, [idx.size]])):
            sign[a + 1:b] = np.cumprod(step[a:b - 1])
        flat[idx, j] *= sign[:, None]
    return flat.reshape(q.shape)


def matrix_from_quaternion(q: np.ndarray) -> np.ndarray:
    """``R(q)`` (..., 3, 3) of Eq. 24 (the model's own kernel, :func:`gidsym.core.spatial.attitude_matrix`)."""
    q = np.asarray(q, dtype=float)
    R = sp.attitude_matrix(_q_tuple(q))
    return np.stack([np.stack(row, axis=-1) for row in R], axis=-2)


def quaternion_product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a ⊗ b`` (..., 4) of quaternion arrays (..., 4), broadcast (:func:`gidsym.core.spatial.quat_mul`)."""
    a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    return np.stack(sp.quat_mul(_q_tuple(a), _q_tuple(b)), axis=-1)


def quaternions(R: np.ndarray, what: str = "R", names: Tuple[str, ...] | None = None) -> np.ndarray:
    """``R`` (T, n, 3, 3) → continuous unit quaternions (T, n, 4), residual checked: raises
    :class:`DataError` if ``max |R(q) − R| > RESIDUAL_TOL`` at any finite frame."""
    q = quaternion_continuity(quaternion_from_matrix(R))
    check_quaternion_residual(quaternion_residual(q, R), what, names)
    return q


def quaternion_residual(q: np.ndarray, R: np.ndarray) -> np.ndarray:
    """``max |R(q) − R|`` (...) of quaternions ``q`` (..., 4) against ``R`` (..., 3, 3); NaN where either is."""
    with np.errstate(invalid="ignore"):
        return np.max(np.abs(matrix_from_quaternion(q) - R), axis=(-2, -1))


def check_quaternion_residual(res: np.ndarray, what: str = "R", names: Tuple[str, ...] | None = None) -> None:
    """Raise :class:`DataError` naming ``what``, the segment (``names``) and the first frame
    where the residual ``res`` (T, n) (:func:`quaternion_residual`) exceeds :data:`RESIDUAL_TOL`."""
    bad = np.isfinite(res) & (res > RESIDUAL_TOL)
    if np.any(bad):
        idx = np.argwhere(bad)[0]
        seg = f", segment {names[idx[1]]!r}" if names is not None and len(idx) > 1 else ""
        raise DataError(f"{what}{seg}, frame {idx[0]}: quaternion residual max |R(q) − R| = "
                        f"{res[tuple(idx)]:.3g} > {RESIDUAL_TOL:g}: the matrix is not a rotation")


# -- runs of finite frames --------------------------------------------------------------------------
def finite_frames(x: np.ndarray) -> np.ndarray:
    """(T,) True where all of ``x[t]`` is finite (``x`` (T, ...))."""
    x = np.asarray(x, dtype=float)
    return np.all(np.isfinite(x.reshape(x.shape[0], -1)), axis=1)


def short_run_notes(finite: np.ndarray, min_len: int, what: str = "signal") -> List[Note]:
    """The warnings :func:`by_runs` gives for the runs of ``finite`` (T,) shorter than ``min_len``."""
    if finite.size >= min_len and finite.all():  # one run, long enough: nothing to say
        return []
    return [warning(f"{what}: frames {a}–{b - 1} ({b - a} frame(s) between gaps) "
                    f"too short to process (needs ≥ {min_len}): set to NaN")
            for a, b in finite_runs(finite) if b - a < min_len]


def _apply_runs(fn: Callable[[np.ndarray], np.ndarray], x: np.ndarray, finite: np.ndarray,
                min_len: int) -> np.ndarray:
    """``fn`` on each run of ``finite`` (T,) frames of ``x`` at least ``min_len`` long; NaN elsewhere."""
    out: np.ndarray | None = None
    runs = [(0, len(finite))] if finite.all() else finite_runs(finite)
    for a, b in runs:
        if b - a < min_len:
            continue
        y = fn(x[a:b])
        if out is None:
            out = np.full((x.shape[0],) + y.shape[1:], np.nan)
        out[a:b] = y
    if out is None:  # no run long enough: the output has the input's shape (fn keeps widths here)
        out = np.full(x.shape, np.nan)
    return out


def by_runs(fn: Callable[[np.ndarray], np.ndarray], x: np.ndarray, min_len: int = 1,
            notes: List[Note] | None = None, what: str = "signal") -> np.ndarray:
    """Apply ``fn`` to each run of frames where all of ``x[t]`` is finite (axis 0); frames of
    runs shorter than ``min_len`` (and missing frames) are NaN in the output, and noted."""
    x = np.asarray(x, dtype=float)
    finite = finite_frames(x)
    if notes is not None:
        notes.extend(short_run_notes(finite, min_len, what))
    return _apply_runs(fn, x, finite, min_len)


def block_masks(X: np.ndarray, widths: Sequence[int]) -> np.ndarray:
    """(T, len(widths)) True where block ``k`` of ``X`` (T, Σ widths) — its ``widths[k] ≥ 1``
    columns after those of the blocks before it — is finite at frame ``t``."""
    starts = np.concatenate([[0], np.cumsum(widths)[:-1]]).astype(np.intp)
    return np.logical_and.reduceat(np.isfinite(X), starts, axis=1)


def by_runs_columns(fn: Callable[[np.ndarray], np.ndarray], X: np.ndarray, widths: Sequence[int],
                    min_len: int = 1, masks: np.ndarray | None = None) -> np.ndarray:
    """:func:`by_runs` of each block of columns of ``X`` (T, Σ widths) (:func:`block_masks`;
    ``masks``: those, when known), without notes (:func:`short_run_notes`): each block keeps
    its own runs of finite frames, and the blocks that share them go through ``fn`` together,
    one call per run (all of ``X`` in one call when nothing is missing). ``fn`` must work
    column by column along axis 0 and keep the widths (:func:`butterworth`, :func:`gradient`): the
    numbers are then those of block-by-block calls, bit for bit. Returns (T, Σ widths)."""
    X = np.asarray(X, dtype=float)
    m = block_masks(X, widths) if masks is None else masks
    cols: List[Any]
    if m.all():
        groups, cols = [m[:, 0]], [slice(None)]
    else:
        uniq, inverse = np.unique(m, axis=1, return_inverse=True)
        of_column = np.repeat(np.ravel(inverse), widths)
        groups = [uniq[:, g] for g in range(uniq.shape[1])]
        cols = [np.flatnonzero(of_column == g) for g in range(uniq.shape[1])]
    Y = np.empty(X.shape)
    for finite, c in zip(groups, cols):
        x = X[:, c]
        y = _apply_runs(fn, x, finite, min_len)
        if y.shape != x.shape:
            raise ValueError(f"by_runs_columns: fn changed the width {x.shape} -> {y.shape}")
        Y[:, c] = y
    return Y


def by_runs_blocks(fn: Callable[[np.ndarray], np.ndarray], blocks: Sequence[np.ndarray],
                   min_len: int = 1) -> List[np.ndarray]:
    """``[by_runs(fn, b, min_len) for b in blocks]`` (no notes) with the blocks (T, ...) side by
    side as columns (:func:`by_runs_columns`: one call of ``fn`` per run of frames, the same
    numbers)."""
    flat = [np.asarray(b, dtype=float).reshape(len(b), -1) for b in blocks]
    widths = [f.shape[1] for f in flat]
    if not flat:
        return []
    if min(widths) == 0:  # nothing to compute in an empty block; block_masks needs widths ≥ 1
        return [by_runs(fn, b, min_len) for b in blocks]
    Y = by_runs_columns(fn, np.concatenate(flat, axis=1), widths, min_len)
    at = np.concatenate([[0], np.cumsum(widths)])
    return [Y[:, at[k]:at[k + 1]].reshape(np.shape(b)) for k, b in enumerate(blocks)]


# -- derivatives and filters ----------------------------------------------------------------------
def gradient(x: np.ndarray, dt: float) -> np.ndarray:
    """MATLAB ``gradient(x, dt)`` along axis 0: central differences inside, one-sided at the
    ends (one finite run; see :class:`Differentiator` for signals with gaps)."""
    x = np.asarray(x, dtype=float)
    if x.shape[0] < 2:
        return np.full(x.shape, np.nan)
    return np.gradient(x, dt, axis=0, edge_order=1)


def spline_derivatives(x: np.ndarray, dt: float, lam: float | None = None) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic smoothing spline along axis 0 (``make_smoothing_spline``; ``lam`` None: GCV):
    ``(value, first, second derivative)`` at the samples."""
    x = np.asarray(x, dtype=float)
    from scipy import interpolate

    t = np.arange(x.shape[0]) * dt
    flat = x.reshape(x.shape[0], -1)
    outs = [np.empty_like(flat) for _ in range(3)]
    for j in range(flat.shape[1]):
        s = interpolate.make_smoothing_spline(t, flat[:, j], lam=lam)
        for k in range(3):
            outs[k][:, j] = s(t, nu=k)
    return tuple(o.reshape(x.shape) for o in outs)  # type: ignore[return-value]


def check_filter(rate: float, cutoff_hz: object, order: object) -> Tuple[float, int]:
    """``(cutoff_hz, order)`` checked: ``cutoff_hz`` a real number (not a bool or a string) with
    ``0 < fc <`` half the sampling rate ``rate``, ``order`` an integer ≥ 1 (not a bool);
    a :class:`DataError` naming the argument otherwise."""
    if isinstance(cutoff_hz, (bool, np.bool_)) or not isinstance(cutoff_hz, (int, float, np.integer, np.floating)):
        raise DataError(f"cutoff_hz {cutoff_hz!r}: expected a number of Hz (0 < fc < half the sampling rate, "
                        f"{rate / 2:g} Hz) or None (no filter), got {type(cutoff_hz).__name__}")
    fc = float(cutoff_hz)
    if not (0 < fc < rate / 2):
        raise DataError(f"cutoff_hz (cut-off) {cutoff_hz!r} Hz: expected 0 < fc < half the sampling rate "
                        f"(Nyquist, {rate / 2:g} Hz)")
    if isinstance(order, (bool, np.bool_)) or not isinstance(order, (int, float, np.integer, np.floating)) \
            or not np.isfinite(order) or int(order) != order or order < 1:
        raise DataError(f"order (filter order) {order!r}: expected a positive integer (the Butterworth order, "
                        "4 for the toolbox)")
    return fc, int(order)


def butter_coefficients(rate: float, cutoff_hz: float, order: int = 4) -> Tuple[np.ndarray, np.ndarray]:
    """MATLAB ``butter(order, fc / (f / 2))``: low-pass ``(b, a)``. For reference and checks
    only: the filter runs in second-order sections (:func:`butter_sos`, module docstring)."""
    fc, n = check_filter(rate, cutoff_hz, order)
    from scipy import signal

    b, a = signal.butter(n, fc / (rate / 2))
    return b, a


def butter_sos(rate: float, cutoff_hz: float, order: int = 4) -> np.ndarray:
    """The low-pass ``butter(order, fc / (f / 2))`` as second-order sections (``(⌈order/2⌉, 6)``,
    ``scipy.signal.butter(..., output="sos")``), arguments checked (:func:`check_filter`)."""
    fc, n = check_filter(rate, cutoff_hz, order)
    return _butter_sos(n, fc / (rate / 2)).copy()


@lru_cache(maxsize=64)
def _butter_sos(order: int, wn: float) -> np.ndarray:
    """``scipy.signal.butter(order, wn, output="sos")``, computed once per design (it costs
    ~0.1 ms, more than filtering a trial's channels); callers get copies (:func:`butter_sos`)."""
    from scipy import signal  # lazy: scipy.signal is slow to import (benchmarks/RESULTS.md)

    return signal.butter(order, wn, output="sos")


def filter_padlen(order: int) -> int:
    """MATLAB ``filtfilt``'s edge padding for a Butterworth low-pass of ``order``: ``3 order``
    samples (``3 (max(len(a), len(b)) − 1)`` of its ``order + 1`` coefficients); a run of frames
    must be longer."""
    return 3 * int(order)


def butterworth(x: np.ndarray, rate: float, cutoff_hz: float, order: int = 4) -> np.ndarray:
    """Zero-lag low-pass along axis 0 (one finite run): ``sosfiltfilt`` of ``butter(order,
    fc/(f/2))`` in second-order sections with MATLAB's padding (module docstring). The
    effective order is ``2 × order`` (forward and backward): ``|H(f)|² = 1 / (1 + (f/fc)^(2
    order))`` squared."""
    sos = butter_sos(rate, cutoff_hz, order)
    x = np.asarray(x, dtype=float)
    n = filter_padlen(order)
    if x.shape[0] <= n:
        raise DataError(f"{x.shape[0]} frames: too few to filter (MATLAB filtfilt needs more than {n})")
    from scipy import signal

    return signal.sosfiltfilt(sos, x, axis=0, padtype="odd", padlen=n)


@dataclass
class Differentiator:
    """Derivatives and filter of one trial's settings, applied run by run (gaps kept)."""

    rate: float
    cutoff_hz: float | None = 6.0
    order: int = 4
    method: str = "central"
    lam: float | None = None
    notes: List[Note] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not isinstance(self.method, str) or self.method not in DIFFERENTIATORS:
            raise DataError(f"differentiator {self.method!r}: expected one of {DIFFERENTIATORS}")
        if self.lam is not None:
            lam = self.lam
            if isinstance(lam, (bool, np.bool_)) or not isinstance(lam, (int, float, np.integer, np.floating)) \
                    or not (np.isfinite(lam) and lam >= 0):
                raise DataError(f"spline_lam {lam!r}: expected None (smoothing by generalised cross-validation) "
                                "or a finite number ≥ 0 (the smoothing spline's penalty weight)")
            self.lam = float(lam)
        if self.cutoff_hz is not None:
            self.cutoff_hz, self.order = check_filter(self.rate, self.cutoff_hz, self.order)
            self._min_len = filter_padlen(self.order) + 1
        else:
            self._min_len = 2 if self.method == "central" else 4

    @property
    def dt(self) -> float:
        return 1.0 / self.rate

    @property
    def derivative_min_len(self) -> int:
        """The shortest run of frames :meth:`derivatives` differentiates (shorter: NaN)."""
        return self._min_len if self.method == "central" else max(self._min_len, 4)

    def _low_pass(self, v: np.ndarray) -> np.ndarray:
        return butterworth(v, self.rate, self.cutoff_hz, self.order)  # type: ignore[arg-type]

    def _gradient(self, v: np.ndarray) -> np.ndarray:
        return gradient(v, self.dt)

    def filter(self, x: np.ndarray, what: str = "signal", note: bool = True) -> np.ndarray:
        """The zero-lag low-pass of ``x`` along axis 0, run by run (runs too short: NaN,
        noted in :attr:`notes` when ``note``)."""
        return self.filter_blocks([x], [what] if note else None)[0]

    def filter_blocks(self, blocks: Sequence[np.ndarray], whats: Sequence[str] | None = None) -> List[np.ndarray]:
        """:meth:`filter` of each block (T, ...), each with its own runs of finite frames, the
        blocks sharing their runs filtered in one ``sosfiltfilt`` call per run (:func:`butterworth`;
        :func:`by_runs_blocks`: the same numbers). ``whats``: the blocks' names for the
        notes on runs too short (in block order), ``None``: no notes."""
        if self.cutoff_hz is None:
            return [np.array(x, dtype=float) for x in blocks]
        if whats is not None:
            self.notes.extend(self.short_run_notes(blocks, whats, self._min_len))
        return by_runs_blocks(self._low_pass, blocks, self._min_len)

    def filter_columns(self, X: np.ndarray, widths: Sequence[int], masks: np.ndarray | None = None) -> np.ndarray:
        """:meth:`filter` of each block of columns of ``X`` (T, Σ widths), no notes
        (:func:`by_runs_columns`; ``masks``: the blocks' finite frames when known)."""
        if self.cutoff_hz is None:
            return np.array(X, dtype=float)
        return by_runs_columns(self._low_pass, X, widths, self._min_len, masks)

    def short_run_notes(self, blocks: Sequence[np.ndarray], whats: Sequence[str], min_len: int | None = None) -> List[Note]:
        """The notes :meth:`filter` (``min_len`` None) or :meth:`derivatives`
        (:attr:`derivative_min_len`) give on the blocks' runs too short, in block order;
        ``blocks``: the arrays (T, ...) or their finite frames (T,) (bool)."""
        n = self._min_len if min_len is None else min_len
        return [note for x, w in zip(blocks, whats)
                for note in short_run_notes(x if x.dtype == bool and x.ndim == 1 else finite_frames(x), n, w)]

    def derivatives(self, x: np.ndarray, what: str = "signal") -> Tuple[np.ndarray, np.ndarray]:
        """First and second time derivatives, run by run."""
        d1, d2 = self.derivatives_blocks([x], [what])
        return d1[0], d2[0]

    def derivatives_blocks(self, blocks: Sequence[np.ndarray], whats: Sequence[str] | None = None
                           ) -> Tuple[List[np.ndarray], List[np.ndarray]]:
        """:meth:`derivatives` of each block (T, ..., k); central differences of the blocks
        that share their runs of finite frames in one call per run (:func:`by_runs_blocks`).
        ``whats``: names for the notes on runs too short (``None``: no notes)."""
        if whats is not None:
            self.notes.extend(self.short_run_notes(blocks, whats, self.derivative_min_len))
        if self.method == "central":
            d1 = by_runs_blocks(self._gradient, blocks, self._min_len)
            return d1, by_runs_blocks(self._gradient, d1, self._min_len)
        firsts, seconds = [], []
        for x in blocks:
            k = x.shape[-1]
            both = by_runs(lambda v: np.concatenate(spline_derivatives(v, self.dt, self.lam)[1:], axis=-1),
                           x, self.derivative_min_len)
            if both.shape[-1] != 2 * k:  # nothing long enough to fit
                both = np.full(x.shape[:-1] + (2 * k,), np.nan)
            firsts.append(both[..., :k])
            seconds.append(both[..., k:])
        return firsts, seconds

    def derivatives_columns(self, X: np.ndarray, widths: Sequence[int], masks: np.ndarray | None = None
                            ) -> Tuple[np.ndarray, np.ndarray]:
        """:meth:`derivatives` of each block of columns of ``X`` (T, Σ widths), no notes:
        (first, second), each (T, Σ widths)."""
        if self.method == "central":
            d1 = by_runs_columns(self._gradient, X, widths, self._min_len, masks)
            return d1, by_runs_columns(self._gradient, d1, widths, self._min_len)
        at = np.concatenate([[0], np.cumsum(widths)])
        d1s, d2s = self.derivatives_blocks([X[:, at[k]:at[k + 1]] for k in range(len(widths))])
        return np.concatenate(d1s, axis=1), np.concatenate(d2s, axis=1)


# -- the two orders ------------------------------------------------------------------------------------
def _q_tuple(q: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The four components (scalar first) of quaternions (..., 4)."""
    return q[..., 0], q[..., 1], q[..., 2], q[..., 3]


def _v_tuple(v: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The three components of vectors (..., 3)."""
    return v[..., 0], v[..., 1], v[..., 2]


def _stack(v: Tuple[np.ndarray, ...]) -> np.ndarray:
    return np.stack(np.broadcast_arrays(*v), axis=-1)


def angular_velocity(q: np.ndarray, qdot: np.ndarray) -> np.ndarray:
    """Eq. 22, ICS: ``[0; ω] = 2 q̇ ⊗ q*`` (..., 3) from (..., 4) arrays
    (:func:`gidsym.core.dynamics.angular_velocity`)."""
    return _stack(dynamics.angular_velocity(_q_tuple(qdot), sp.quat_conj(_q_tuple(q))))


def angular_acceleration(q: np.ndarray, qdot: np.ndarray, qddot: np.ndarray) -> np.ndarray:
    """Eq. 23, ICS: ``[0; α] = 2 (q̈ ⊗ q* + q̇ ⊗ q̇*)`` (..., 3) from (..., 4) arrays
    (:func:`gidsym.core.dynamics.angular_acceleration`)."""
    Q, Qd = _q_tuple(q), _q_tuple(qdot)
    return _stack(dynamics.angular_acceleration(Qd, _q_tuple(qddot), sp.quat_conj(Q), sp.quat_conj(Qd)))


def differentiate_then_filter(diff: Differentiator, p: np.ndarray, q: np.ndarray, com: np.ndarray,
                              names: Tuple[str, ...]) -> Dict[str, np.ndarray]:
    """The Dumas toolbox order (module docstring): ``p`` (T, n, 3), ``q`` (T, n, 4), ``com``
    (n, 3) SCS → ``omega``, ``alpha``, ``acom`` (filtered, ICS, (T, n, 3)) and ``pdot``
    (filtered ``gradient(p)``). ``p``, ``q`` themselves are used as given.

    Also ``acom_com`` (T, n, 3, 3): ``∂acom/∂c^s``, how the centre-of-mass acceleration given
    to the model moves with the centre of mass (column ``k``: the filtered acceleration of
    the point at ``e_k`` of the SCS relative to ``P``). ``acom`` is affine in ``c^s`` (the
    filter is linear), so this is exact: ``acom(c) = acom(0) + acom_com c``; the uncertainty
    propagation needs it, as ``entry="motion"`` takes ``acom`` as an input."""
    T, n = p.shape[:2]
    whats = [f"segment {s!r}" for s in names[:n]]
    pq, ok = _joined_poses(p, q)  # (T, n, 7), (T, n): ok the finite frames of each segment's block
    # the derivatives of all segments at once (each segment its own runs), the notes below
    d1, d2 = diff.derivatives_columns(pq.reshape(T, 7 * n), [7] * n, ok)
    # the algebra on component-major copies, (7, n, T): each component a contiguous (n, T) array
    P, D1, D2 = (np.ascontiguousarray(np.transpose(x.reshape(T, n, 7), (2, 1, 0))) for x in (pq, d1, d2))
    Q, Qd, Qdd = tuple(P[3:]), tuple(D1[3:]), tuple(D2[3:])
    omega = dynamics.angular_velocity(Qd, sp.quat_conj(Q))  # Eq. 22 (as angular_velocity())
    alpha = dynamics.angular_acceleration(Qd, Qdd, sp.quat_conj(Q), sp.quat_conj(Qd))  # Eq. 23 in full, as the toolbox
    # Eq. 21 through the model's own paper form (gidsym.core.dynamics.com_acceleration_paper,
    # which inertial_terms_paper uses), one call for every segment and for its centre of mass
    # and the SCS unit points e_k (∂acom/∂c^s, the relative acceleration of e_k: p̈ taken as 0):
    # an axis of 4 points (c^s, e_0, e_1, e_2)
    points = np.concatenate([np.asarray(com[:n], dtype=float)[:, None, :], np.broadcast_to(np.eye(3), (n, 3, 3))],
                            axis=1)  # (n, 4, 3)
    cm = np.ascontiguousarray(np.moveaxis(points, -1, 0))[..., None]  # (3, n, 4, 1)
    c = (cm[0], cm[1], cm[2])
    a_P = np.zeros((3, n, 4, T))
    a_P[:, :, 0] = D2[:3]
    Q4, Qd4, Qdd4 = (tuple(x[:, None, :] for x in y) for y in (Q, Qd, Qdd))  # (n, 1, T) components
    acc = dynamics.com_acceleration_paper((a_P[0], a_P[1], a_P[2]), Q4, Qd4, Qdd4, c)  # 3 (j) × (n, 4, T)
    acc_rows = np.stack(np.broadcast_arrays(*acc), axis=2)  # (n, 4, 3 (j), T)
    # one filter call per run of frames for all of them, each 3-column block its own runs:
    # rows (block, component) of a (21 n, T) matrix, its transpose the (T, 21 n) columns
    vec = lambda v: np.stack(v, axis=1).reshape(3 * n, T)  # noqa: E731  3 × (n, T) → rows (segment, xyz)
    X = np.concatenate([vec(omega), vec(alpha), acc_rows[:, 0].reshape(3 * n, T), vec(tuple(D1[:3])),
                        acc_rows[:, 1:].reshape(9 * n, T)]).T
    widths = [3] * (7 * n)  # 4n vectors, then n × 3 relative accelerations
    masks = block_masks(X, widths)
    # the notes in the order of the segment-by-segment processing: derivatives, then the filters
    kinds = ("angular velocity", "angular acceleration", "centre-of-mass acceleration", "velocity")
    for i in range(n):
        diff.notes.extend(diff.short_run_notes([ok[:, i]], [whats[i]], diff.derivative_min_len))
        if diff.cutoff_hz is not None:
            diff.notes.extend(diff.short_run_notes([masks[:, j * n + i] for j in range(4)],
                                                   [f"{whats[i]} {k}" for k in kinds]))
    Y = diff.filter_columns(X, widths, masks)
    out = {key: Y[:, 3 * n * j:3 * n * (j + 1)].reshape(T, n, 3) for j, key in
           enumerate(("omega", "alpha", "acom", "pdot"))}
    out["acom_com"] = np.ascontiguousarray(np.swapaxes(Y[:, 12 * n:].reshape(T, n, 3, 3), -1, -2))  # [t, i, j, k]
    return out


def _joined_poses(p: np.ndarray, q: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """``(p, q)`` (T, n, 7) side by side, NaN in all seven at the frames where either is
    missing, and (T, n) True where the segment's seven are finite."""
    ok = np.all(np.isfinite(p), axis=2) & np.all(np.isfinite(q), axis=2)
    return np.where(ok[..., None], np.concatenate([p, q], axis=2), np.nan), ok


def filter_then_differentiate(diff: Differentiator, p: np.ndarray, q: np.ndarray,
                              names: Tuple[str, ...]) -> Dict[str, np.ndarray]:
    """Filter ``p`` and ``q`` (renormalised), then differentiate: ``p``, ``pdot``, ``pddot``
    (T, n, 3), ``q``, ``qdot``, ``qddot`` (T, n, 4), ``omega`` (T, n, 3) ICS."""
    T, n = p.shape[:2]
    whats = [f"segment {s!r}" for s in names[:n]]
    pq, ok = _joined_poses(p, q)
    f = diff.filter_columns(pq.reshape(T, 7 * n), [7] * n, ok).reshape(T, n, 7)
    f[..., 3:] /= np.linalg.norm(f[..., 3:], axis=-1, keepdims=True)
    ok_f = np.all(np.isfinite(f), axis=2)
    for i in range(n):  # the notes in the order of the segment-by-segment processing
        if diff.cutoff_hz is not None:
            diff.notes.extend(diff.short_run_notes([ok[:, i]], [whats[i]]))
        diff.notes.extend(diff.short_run_notes([ok_f[:, i]], [whats[i]], diff.derivative_min_len))
    d1, d2 = (d.reshape(T, n, 7) for d in diff.derivatives_columns(f.reshape(T, 7 * n), [7] * n, ok_f))
    return {"p": f[..., :3], "pdot": d1[..., :3], "pddot": d2[..., :3],
            "q": f[..., 3:], "qdot": d1[..., 3:], "qddot": d2[..., 3:],
            "omega": angular_velocity(f[..., 3:], d1[..., 3:])}
