"""The batch interface: validation of user arrays and their layout as model slots.

Frame axis first, segment axis second, segments in chain order (see :mod:`gidsym.core.signature`
for the table of names, shapes, frames and units). The load named ``ground`` may be given as
``cop``, ``grf``, ``grm``; every load ``L`` as ``cop_L``, ``grf_L``, ``grm_L``. Forces and
moments of loads are the measured action ON the segment (the ground reaction on the foot);
gidsym applies the sign of docs/method.md §2 itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, Mapping, Tuple

import numpy as np

from ..core.signature import Signature
from ..core.spatial import sym6_from_matrix
from ..errors import ChainError, InputError
from ..model.chain import Chain, check_inertia, check_mass

#: Largest accepted deviation | |q| − 1 | of an input quaternion (quaternions are used as
#: given, not renormalised: beyond this the attitude matrix is no longer a rotation).
QUAT_NORM_TOL = 1e-6

BSP_NAMES = ("mass", "com", "inertia")


@dataclass
class Batch:
    """Validated inputs. ``frames[name]`` (T, cols, rows) float64 per-frame slots (per-segment
    slots (T, n, rows), load slots (T, 1, 3)); ``mass`` (n,), ``com`` (n, 3), ``inertia6``
    (n, 6) in slot order xx yy zz xy xz yz; ``gravity`` (3,)."""

    signature: Signature
    T: int
    frames: Dict[str, np.ndarray]
    mass: np.ndarray
    com: np.ndarray
    inertia6: np.ndarray
    gravity: np.ndarray

    def slot(self, name: str) -> np.ndarray:
        """The array of input slot ``name``: a per-frame slot (T, cols, rows); the constant
        slots ``mass`` (n,), ``com`` (n, 3), ``inertia`` (n, 6, xx yy zz xy xz yz), ``gravity`` (3,)."""
        if name in self.frames:
            return self.frames[name]
        constants = {"mass": self.mass, "com": self.com, "inertia": self.inertia6, "gravity": self.gravity}
        if name not in constants:
            raise KeyError(f"slot {name!r}: not an input of {self.signature.chain.name!r}")
        return constants[name]

    def slot_arrays(self) -> Dict[str, np.ndarray]:
        """Every input slot, in the signature's order, as :meth:`slot` gives it."""
        return {s.name: self.slot(s.name) for s in self.signature.inputs}

    def slot_blocks(self, name: str) -> np.ndarray:
        """Input slot ``name`` in its storage layout (:mod:`gidsym.core.signature`), a view:
        ``(T, cols, rows)`` for a per-frame slot, ``(cols, rows)`` for the others (``mass``
        (n, 1), ``com`` (n, 3), ``inertia`` (n, 6), ``gravity`` (1, 3)); entry ``(row, col)``
        of frame ``t`` is ``[t, col, row]`` (or ``[col, row]``)."""
        slot = self.signature.input(name)
        arr = self.slot(name)
        if slot.per_frame:
            return arr
        return arr.reshape(slot.cols(self.signature.chain.n), slot.rows)


def check_threads(threads: object) -> int:
    """``threads`` checked and returned as an ``int``: a Python or NumPy integer ``>= 1`` (not a
    bool, a float or a text). The one check of every public entry point that takes ``threads``
    (:func:`gidsym.evaluate`, :func:`gidsym.jacobian`, :func:`gidsym.regressor`, :func:`gidsym.jvp`,
    :func:`gidsym.vjp`, :func:`gidsym.value_and_gradient`, :func:`gidsym.propagate`, the compiled
    solver's calls), on every backend: the numpy and CasADi backends run on one thread and
    ignore the value, but a call that is wrong on one backend is wrong on all. Raises
    :class:`~gidsym.errors.InputError` (a ``ValueError``) naming the value."""
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)):
        raise InputError(f"threads {threads!r}: expected an integer >= 1, got {type(threads).__name__}")
    if threads < 1:
        raise InputError(f"threads {threads!r}: expected an integer >= 1")
    return int(threads)


def _as_float(name: str, value: object) -> np.ndarray:
    """``value`` as a float64 array. Refused rather than converted with a changed meaning:
    masked arrays (their mask would be ignored), complex (numpy keeps the real part), boolean,
    object, string and other non-real dtypes, also as the items of a (nested) list."""
    if not isinstance(value, np.ndarray) or isinstance(value, np.ma.MaskedArray):
        _check_items(name, value)
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError) as e:
        raise InputError(f"input {name!r}: expected a float array, got {type(value).__name__} ({e})") from None
    if arr.dtype.kind not in "iuf":
        raise InputError(f"input {name!r}: expected a float array, got dtype {arr.dtype}")
    return arr.astype(np.float64, copy=False)


def _check_items(name: str, value: object) -> None:
    """Refuse masked arrays and booleans, complex numbers or strings anywhere in a nested list
    (numpy would convert ``[True, 0.5]`` or ``[masked_array, ...]`` to plain floats)."""
    stack = [value]
    while stack:
        v = stack.pop()
        if isinstance(v, np.ma.MaskedArray):
            raise InputError(f"input {name!r}: masked arrays are not accepted; mark missing frames with NaN")
        if isinstance(v, np.ndarray):
            if v.dtype.kind not in "iuf":
                raise InputError(f"input {name!r}: expected a float array, got an item of dtype {v.dtype}")
        elif isinstance(v, (list, tuple)):
            stack.extend(v)
        elif isinstance(v, (bool, np.bool_, complex, np.complexfloating, str, bytes)):
            raise InputError(f"input {name!r}: expected real numbers, got the item {v!r} ({type(v).__name__})")


def prepare(
    chain: Chain, arrays: Mapping[str, object], entry: str = "quaternion", check_quaternions: bool = True,
    place_unloaded_cops: bool = True,
) -> Batch:
    """Check names, shapes, dtypes, quaternion norms and BSP overrides; raise one clear
    :class:`InputError` naming the input, segment, frame and what was expected.

    ``check_quaternions=False`` leaves the norm check to the caller (the compiled solver does
    it in C while evaluating, then calls :func:`check_quaternions` for the message);
    ``place_unloaded_cops=False`` leaves the swing-phase rule of :func:`_place_unloaded_cops`
    to the caller (the compiled solver's C drivers apply it frame by frame)."""
    sig = Signature(chain, entry=entry, bsp="input")
    n = chain.n
    arrays = dict(arrays)
    if "ground" in chain.loads:
        for k in ("cop", "grf", "grm"):
            if k in arrays:
                if f"{k}_ground" in arrays:
                    raise InputError(f"input {k!r} given twice (as {k!r} and {k}_ground)")
                arrays[f"{k}_ground"] = arrays.pop(k)
    expected = {s.name for s in sig.inputs}
    unknown = sorted(set(arrays) - expected)
    if unknown:
        hint = ""
        if any(u in ("cop", "grf", "grm") for u in unknown):
            hint = f"; chain {chain.name!r} has no load named 'ground' (its loads: {', '.join(chain.loads) or 'none'})"
        raise InputError(
            f"unknown input(s) {unknown} for chain {chain.name!r} (entry {entry!r}); expected "
            f"{sorted(expected)}{hint}"
        )
    frame_slots = [s for s in sig.inputs if s.per_frame]
    missing = [s.name for s in frame_slots if s.name not in arrays] + (["gravity"] if "gravity" not in arrays else [])
    if missing:
        raise InputError(f"missing input(s) {missing} for chain {chain.name!r} (entry {entry!r})")
    T = None
    frames: Dict[str, np.ndarray] = {}
    for s in frame_slots:
        arr = _as_float(s.name, arrays[s.name])
        shape = (n, s.rows) if s.per_segment else (s.rows,)
        if arr.ndim != len(shape) + 1 or arr.shape[1:] != shape:
            raise InputError(
                f"input {s.name!r}: expected shape {s.batch_shape().replace('n', str(n))} "
                f"(frames, {'segments in order ' + ', '.join(chain.names) + ', ' if s.per_segment else ''}"
                f"components), got {arr.shape}"
            )
        if T is None:
            T = arr.shape[0]
        elif arr.shape[0] != T:
            raise InputError(f"input {s.name!r} has {arr.shape[0]} frames, {frame_slots[0].name!r} has {T}")
        frames[s.name] = arr if s.per_segment else arr[:, None, :]
    assert T is not None
    if T == 0:
        raise InputError("no frames: the inputs have T = 0")
    if check_quaternions:
        _check_quaternions(chain, frames["q"])
    if place_unloaded_cops:
        _place_unloaded_cops(chain, frames)
    g = _as_float("gravity", arrays["gravity"])
    if g.shape != (3,) or not np.all(np.isfinite(g)):
        raise InputError(f"input 'gravity': expected 3 finite numbers (m/s², ICS), got {g.tolist()}")
    mass, com, inertia6 = _bsp(chain, arrays)
    return Batch(sig, T, frames, mass, com, inertia6, g)


def _place_unloaded_cops(chain: Chain, frames: Dict[str, np.ndarray]) -> None:
    """A load with zero force and moment has no point of application: a force plate reports its
    centre of pressure as NaN below its contact threshold (docs/method.md §6). In such frames, and only
    there, the cop is set to the loaded segment's proximal point, which changes nothing in the
    wrench (the lever arm multiplies a zero force) but keeps NaN out of a swing phase. A NaN cop
    with a non-zero force stays NaN: that frame is missing data."""
    for load, i in chain.loads.items():
        cop = frames[f"cop_{load}"]
        free = np.isnan(cop).any(axis=-1)[:, 0]
        if not free.any():
            continue
        zero = np.all(frames[f"grf_{load}"][:, 0] == 0, axis=-1) & np.all(frames[f"grm_{load}"][:, 0] == 0, axis=-1)
        fix = free & zero
        if fix.any():
            cop = cop.copy()
            cop[fix, 0] = frames["p"][fix, i]
            frames[f"cop_{load}"] = cop


def check_quaternions(chain: Chain, q: np.ndarray) -> None:
    """Raise :class:`InputError` on the first quaternion of ``q`` (T, n, 4) that is not of unit
    norm within :data:`QUAT_NORM_TOL`, naming its segment and frame."""
    _check_quaternions(chain, q)


def _check_quaternions(chain: Chain, q: np.ndarray) -> None:
    with np.errstate(all="ignore"):  # 1e300 overflows to inf: refused below, silently (as every backend)
        norm = np.linalg.norm(q, axis=-1)
    bad = np.abs(norm - 1.0) > QUAT_NORM_TOL  # NaN frames compare False: missing data passes
    if np.any(bad):
        t, i = np.argwhere(bad)[0]
        raise InputError(
            f"input 'q', segment {chain.names[i]!r}, frame {t}: quaternion norm {math.hypot(*q[t, i]):.9g}; "
            f"expected a unit quaternion (| |q| − 1 | ≤ {QUAT_NORM_TOL:g}); "
            f"{int(bad.sum())} such entries in all"
        )



def _bsp(chain: Chain, arrays: Mapping[str, object]) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``mass`` (n,), ``com`` (n, 3), ``inertia`` (n, 6, :data:`gidsym.core.spatial.SYM6_ORDER`):
    the chain's values with the overrides of ``arrays``, checked; free ones must be given."""
    n = chain.n
    base = chain.bsp_arrays()
    mass, com, inertia = base["mass"], base["com"], base["inertia"]
    try:
        if "mass" in arrays:
            m = _as_float("mass", arrays["mass"])
            if m.shape != (n,):
                raise InputError(f"input 'mass': expected shape ({n},) (kg per segment), got {m.shape}")
            mass = np.array([check_mass(m[i], f"input 'mass', segment {chain.names[i]!r}", allow_zero=True) for i in range(n)])
        if "com" in arrays:
            c = _as_float("com", arrays["com"])
            if c.shape != (n, 3):
                raise InputError(f"input 'com': expected shape ({n}, 3) (m, SCS from P_i), got {c.shape}")
            if not np.all(np.isfinite(c)):
                bad_segment = chain.names[int(np.argwhere(~np.isfinite(c))[0][0])]
                raise InputError(f"input 'com', segment {bad_segment!r}: expected finite values (m, SCS from P_i)")
            com = c
        if "inertia" in arrays:
            I = _as_float("inertia", arrays["inertia"])
            if I.shape != (n, 3, 3):
                raise InputError(f"input 'inertia': expected shape ({n}, 3, 3) (kg·m², SCS, at the CoM), got {I.shape}")
            inertia = np.array([check_inertia(I[i], f"input 'inertia', segment {chain.names[i]!r}") for i in range(n)])
    except ChainError as e:
        raise InputError(str(e)) from None
    for name, arr in (("mass", mass), ("com", com), ("inertia", inertia)):
        bad = [chain.names[i] for i in np.flatnonzero(np.isnan(arr.reshape(n, -1)).any(axis=1))]
        if bad:
            raise InputError(
                f"segment(s) {bad}: field {name!r} is declared free in chain {chain.name!r}; "
                f"pass {name}= with the values of all {n} segments"
            )
    return mass, np.ascontiguousarray(com), sym6_from_matrix(inertia)
