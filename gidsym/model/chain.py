"""Chain description: segments, their body segment parameters, topology, loads, chain files.

A :class:`Chain` is an immutable description, validated when it is made; the symbolic model,
the CasADi functions and the C code are built from it (Pinocchio's Model/Data split).

Conventions (docs/method.md §2):

* each segment has a proximal point ``P`` (its SCS origin, e.g. a joint centre) where its
  proximal neighbour (``parent``) acts on it; ``com`` is the centre of mass in the SCS measured
  from ``P`` (m), ``inertia`` the full 3×3 tensor at the centre of mass in the SCS (kg·m²);
* a serial chain is listed terminal segment first (foot, shank, thigh) and needs no ``parent``:
  each segment's parent is the next one in the list; when no segment declares loads, the
  terminal one carries one load named ``ground``;
* a tree names the ``parent`` of every segment but one (the root), in any order;
* any segment may carry named external loads (force plates, a load in the hand).

A body segment parameter may be the string ``"free"``: it is then a runtime input with no
default value (chain files: ``mass = "free"``).
"""

from __future__ import annotations

import hashlib
import math
import numbers
import re
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Dict, List, Mapping, Sequence, Tuple, Union

import numpy as np

from .._fs import write_atomic
from ..codegen.names import C_KEYWORDS, MAX_NAME_LENGTH
from ..core.topology import Topology
from ..errors import ChainError

FREE = "free"
# Names become CasADi slot names (cop_<load>), C symbols (<chain>_...) and CSV columns: a letter
# first, then letters and digits, single underscores between (CasADi rejects "__" and a leading "_").
_NAME_RE = re.compile(r"[A-Za-z](?:_?[A-Za-z0-9])*")
_RESERVED = C_KEYWORDS | {"null", "jac", "hess"}

Vector3 = Tuple[float, float, float]
Tensor3 = Tuple[Vector3, Vector3, Vector3]

#: Relative tolerance on the symmetry of an inertia tensor and on the triangle inequality.
INERTIA_RTOL = 1e-9


def check_name(kind: str, name: object, where: str = "") -> str:
    if not isinstance(name, str) or not _NAME_RE.fullmatch(name) or name in _RESERVED:
        raise ChainError(
            f"{where}{kind} name {name!r}: expected an identifier (a letter, then letters, digits "
            "and single underscores; not a C keyword), since it names C symbols and CasADi inputs"
        )
    if len(name) > MAX_NAME_LENGTH:
        raise ChainError(
            f"{where}{kind} name {name[:40]!r}... ({len(name)} characters): too long, at most {MAX_NAME_LENGTH} "
            "characters (it names files, C symbols and CasADi inputs)"
        )
    return name


def check_mass(value: object, what: str, allow_zero: bool = False) -> float:
    """One real, finite mass in kg (> 0, or ≥ 0 with ``allow_zero``), as a Python float.

    Refused (rather than converted with a changed meaning): booleans, complex numbers (numpy's
    would keep their real part), strings, masked arrays (their mask would be ignored) and arrays
    of more than one value."""
    if isinstance(value, (bool, np.bool_)):
        raise ChainError(f"{what}: expected a number (kg), got the boolean {_shown(value)}")
    if isinstance(value, np.ma.MaskedArray):
        raise ChainError(f"{what}: masked arrays are not accepted (the mask would be ignored); give a number (kg)")
    if isinstance(value, (complex, np.complexfloating)):
        raise ChainError(f"{what}: expected a real number (kg), got a complex number {_shown(value)}")
    if isinstance(value, np.ndarray):
        if value.shape != ():
            raise ChainError(f"{what}: expected one number (kg), got an array of shape {value.shape}")
        if value.dtype.kind not in "iuf":
            raise ChainError(f"{what}: expected a real number (kg), got a {value.dtype} array {_shown(value)}")
    elif not isinstance(value, numbers.Real):
        raise ChainError(f"{what}: expected a number (kg), got {_shown(value)}")
    try:
        m = float(value)
    except (TypeError, ValueError, OverflowError):
        raise ChainError(f"{what}: expected a number (kg), got {_shown(value)}") from None
    if not math.isfinite(m) or m < 0 or (m == 0 and not allow_zero):
        bound = "≥ 0" if allow_zero else "> 0"
        raise ChainError(f"{what}: expected a finite mass {bound} kg, got {_shown(value)}")
    return m


def check_vector3(value: object, what: str) -> Vector3:
    arr = _real_array(value, what)
    if arr is None or arr.shape != (3,):
        raise ChainError(f"{what}: expected 3 numbers (real: x, y, z in m, SCS), got {_shown(value)}")
    if not np.all(np.isfinite(arr)):
        raise ChainError(f"{what}: expected finite numbers, got {_shown(value)}")
    return (float(arr[0]), float(arr[1]), float(arr[2]))


def check_inertia(value: object, what: str) -> Tensor3:
    """A symmetric, physical 3×3 inertia tensor (kg·m², at the centre of mass, SCS).

    Physical: principal moments ≥ 0 satisfying the triangle inequality ``I1 + I2 ≥ I3``
    (a real mass distribution), to a relative tolerance of ``INERTIA_RTOL``. The check is made
    on the tensor divided by its largest entry, so it holds at any magnitude; a tensor whose
    entries overflow float64 arithmetic when summed (|I| near 1e308) is refused.
    """
    arr = _real_array(value, what)
    if arr is None or arr.shape != (3, 3):
        raise ChainError(f"{what}: expected a 3×3 tensor of real numbers (kg·m², SCS, at the CoM), got {_shown(value)}")
    if not np.all(np.isfinite(arr)):
        raise ChainError(f"{what}: expected finite numbers, got {arr.tolist()}")
    with np.errstate(over="ignore"):
        total = 2.0 * float(np.sum(np.abs(arr)))
    if not math.isfinite(total):
        raise ChainError(
            f"{what}: entries too large (largest |I| = {float(np.max(np.abs(arr))):.3g} kg·m²): the model's sums "
            "overflow float64; give the tensor in kg·m²"
        )
    scale_ = float(np.max(np.abs(arr)))
    unit = arr / scale_ if scale_ > 0 else arr
    asym = float(np.max(np.abs(unit - unit.T)))
    if asym > INERTIA_RTOL:
        raise ChainError(
            f"{what}: the tensor is not symmetric (max |I - Iᵀ| = {asym * scale_:.3g} kg·m²); "
            "give the full symmetric tensor, products of inertia as tensor elements"
        )
    try:
        principal = np.sort(np.linalg.eigvalsh(0.5 * (unit + unit.T)))
    except np.linalg.LinAlgError as e:  # not expected on a finite, normalised tensor
        raise ChainError(f"{what}: cannot compute the principal moments ({e})") from None
    tol = INERTIA_RTOL
    if principal[0] < -tol or principal[0] + principal[1] < principal[2] - tol:
        raise ChainError(
            f"{what}: not a physical inertia tensor: principal moments "
            f"{(principal * scale_).tolist()} kg·m² must be ≥ 0 and satisfy I1 + I2 ≥ I3"
        )
    return tuple(tuple(float(x) for x in row) for row in arr)  # type: ignore[return-value]


def _shown(value: object) -> str:
    """``repr(value)`` on one line (numpy prints arrays over several)."""
    return " ".join(repr(value).split())


def _real_array(value: object, what: str) -> np.ndarray | None:
    """``value`` as a float64 array when it is a (nested) sequence or array of real numbers;
    ``None`` for anything else (booleans, complex, strings, objects). A masked array, at any
    level, is refused: its mask would be ignored."""
    stack, seen = [value], 0
    while stack and seen < 64:  # a 3×3 tensor has 13 nodes; anything bigger fails the shape check
        v = stack.pop()
        seen += 1
        if isinstance(v, np.ma.MaskedArray):
            raise ChainError(f"{what}: masked arrays are not accepted (the mask would be ignored); give the values")
        if isinstance(v, (list, tuple)):
            stack.extend(v)
    try:
        arr = np.asarray(value)
        items = np.asarray(value, dtype=object).ravel()
    except (TypeError, ValueError, OverflowError):
        return None
    if arr.dtype.kind not in "iuf" or any(isinstance(x, (bool, np.bool_)) for x in items):
        return None
    return arr.astype(float)


@dataclass(frozen=True)
class Segment:
    """One rigid body segment.

    ``mass`` (kg), ``com`` (3,) centre of mass in the SCS from the proximal point (m),
    ``inertia`` (3, 3) full symmetric tensor at the centre of mass in the SCS (kg·m²); each may
    be ``"free"`` (a runtime input). ``parent``: name of the proximal neighbour (trees only;
    ``None`` in a serial chain or for the root). ``loads``: names of the external loads acting
    on this segment (``None``: the chain's default, see :class:`Chain`).
    """

    name: str
    mass: Union[float, str]
    com: Union[Vector3, str]
    inertia: Union[Tensor3, str]
    parent: str | None = None
    loads: Tuple[str, ...] | None = None

    def is_free(self, field_name: str) -> bool:
        return isinstance(getattr(self, field_name), str)


@dataclass(frozen=True)
class Chain:
    """A validated chain or tree of segments (see the module docstring).

    Derived at construction: ``names`` (segment order, the order of every array) and
    ``topology`` (:class:`gidsym.core.topology.Topology`, what the recursion walks), whose
    fields are also the chain's: ``parent_index`` (−1 for the root), ``children``, ``order``
    (children before parents), ``segment_loads``, ``loads`` (load name → segment index, in
    declaration order).
    """

    segments: Tuple[Segment, ...]
    name: str = "chain"
    source: Mapping[Tuple[str, str], str] = field(default_factory=dict, compare=False, repr=False)

    names: Tuple[str, ...] = field(init=False, compare=False, repr=False)
    topology: Topology = field(init=False, compare=False, repr=False)

    def __init__(
        self,
        segments: Sequence[Segment],
        name: str = "chain",
        source: Mapping[Tuple[str, str], str] | None = None,
    ) -> None:
        set_ = object.__setattr__
        set_(self, "source", dict(source or {}))
        set_(self, "name", check_name("chain", name, self._where("", "chain")))
        segments = tuple(segments)
        if not segments:
            raise ChainError("a chain needs at least one segment")
        for s in segments:
            if not isinstance(s, Segment):
                raise ChainError(f"expected gidsym.Segment objects, got {type(s).__name__}")
        set_(self, "segments", tuple(self._validated(s) for s in segments))
        self._build_topology()

    # -- validation -----------------------------------------------------------------------
    def _where(self, segment: str, fld: str) -> str:
        loc = self.source.get((segment, fld)) or self.source.get((segment, "name"))
        return f"{loc}: " if loc else ""

    def _validated(self, s: Segment) -> Segment:
        check_name("segment", s.name, self._where(str(s.name), "name"))
        what = lambda f: f"{self._where(s.name, f)}segment {s.name!r} field {f!r}"  # noqa: E731
        mass = s.mass if s.is_free("mass") else check_mass(s.mass, what("mass"))
        com = s.com if s.is_free("com") else check_vector3(s.com, what("com"))
        inertia = s.inertia if s.is_free("inertia") else check_inertia(s.inertia, what("inertia"))
        for f in ("mass", "com", "inertia"):
            v = getattr(s, f)
            if isinstance(v, str) and v != FREE:
                raise ChainError(f"{what(f)}: expected a value or {FREE!r}, got {v!r}")
        if s.loads is not None and not isinstance(s.loads, (list, tuple)):
            # a set (or a mapping, a string, a number) has no order or is not a list of names at
            # all; the order of the loads is the order of the inputs (and of the chain's hash)
            unordered = hasattr(s.loads, "__iter__") and not isinstance(s.loads, (str, bytes))
            hint = "; the order of the names is the order of the inputs, so a set is not accepted" if unordered else ""
            raise ChainError(f"{what('loads')}: expected a list or tuple of load names, got {s.loads!r}{hint}")
        loads = None if s.loads is None else tuple(s.loads)
        for ld in loads or ():
            check_name("load", ld, self._where(s.name, "loads"))
        if s.parent is not None:
            check_name("parent", s.parent, self._where(s.name, "parent"))
        return replace(s, mass=mass, com=com, inertia=inertia, loads=loads)

    def _build_topology(self) -> None:
        set_ = object.__setattr__
        segs = self.segments
        names = tuple(s.name for s in segs)
        index: Dict[str, int] = {}
        for i, nm in enumerate(names):
            if nm in index:
                raise ChainError(f"{self._where(nm, 'name')}duplicate segment name {nm!r}")
            index[nm] = i
        serial = all(s.parent is None for s in segs)
        if serial:
            parent = tuple(i + 1 if i + 1 < len(segs) else -1 for i in range(len(segs)))
        else:
            plist = []
            for s in segs:
                if s.parent is None:
                    plist.append(-1)
                elif s.parent not in index:
                    raise ChainError(
                        f"{self._where(s.name, 'parent')}segment {s.name!r} field 'parent': "
                        f"unknown segment {s.parent!r} (known: {', '.join(names)})"
                    )
                elif s.parent == s.name:
                    raise ChainError(f"{self._where(s.name, 'parent')}segment {s.name!r} is its own parent")
                else:
                    plist.append(index[s.parent])
            parent = tuple(plist)
            roots = [names[i] for i, p in enumerate(parent) if p < 0]
            # cycles: follow parents, each segment once (0 unseen, 1 on the current path, 2 reaches the root)
            state = [0] * len(segs)
            for i in range(len(segs)):
                path, j = [], i
                while j >= 0 and state[j] == 0:
                    state[j] = 1
                    path.append(j)
                    j = parent[j]
                if j >= 0 and state[j] == 1:
                    cyc = " → ".join(names[k] for k in path[path.index(j):] + [j])
                    raise ChainError(f"{self._where(names[i], 'parent')}cycle in the tree: {cyc}")
                for k in path:
                    state[k] = 2
            if len(roots) != 1:
                where = self._where(roots[-1], "name") if roots else ""
                raise ChainError(
                    f"{where}a tree needs exactly one root (a segment without parent); found "
                    f"{len(roots)}: {', '.join(roots)}: the segments are disconnected"
                )
        # loads: default "ground" on the terminal segment of a serial chain
        seg_loads: Tuple[Tuple[str, ...], ...]
        if all(s.loads is None for s in segs):
            seg_loads = tuple(("ground",) if (serial and i == 0) else () for i in range(len(segs)))
        else:
            seg_loads = tuple(s.loads or () for s in segs)
        loads: Dict[str, int] = {}
        for i, lds in enumerate(seg_loads):
            for ld in lds:
                if ld in loads:
                    raise ChainError(
                        f"{self._where(names[i], 'loads')}duplicate load name {ld!r} "
                        f"(on {names[loads[ld]]!r} and {names[i]!r})"
                    )
                if ld in index:
                    raise ChainError(
                        f"{self._where(names[i], 'loads')}load name {ld!r} is also a segment name"
                    )
                loads[ld] = i
        # normalise: every segment states its loads (a reloaded chain file compares equal)
        set_(self, "segments", tuple(replace(sg, loads=seg_loads[i]) for i, sg in enumerate(segs)))
        set_(self, "names", names)
        set_(self, "topology", Topology.from_parents(parent, seg_loads))

    # -- topology ---------------------------------------------------------------------------
    @property
    def parent_index(self) -> Tuple[int, ...]:
        """Index of each segment's proximal neighbour, −1 for the root."""
        return self.topology.parent

    @property
    def children(self) -> Tuple[Tuple[int, ...], ...]:
        """Indices of each segment's distal neighbours."""
        return self.topology.children

    @property
    def order(self) -> Tuple[int, ...]:
        """Every segment index once, children before parents (the order of the recursion)."""
        return self.topology.order

    @property
    def segment_loads(self) -> Tuple[Tuple[str, ...], ...]:
        """Names of the external loads on each segment."""
        return self.topology.segment_loads

    @property
    def loads(self) -> Dict[str, int]:
        """Load name → index of the segment it acts on, in declaration order."""
        return self.topology.loads

    # -- queries ----------------------------------------------------------------------------
    @property
    def n(self) -> int:
        """Number of segments."""
        return len(self.segments)

    @property
    def is_serial(self) -> bool:
        return all(len(c) <= 1 for c in self.children)

    def index(self, name: str) -> int:
        try:
            return self.names.index(name)
        except ValueError:
            raise ChainError(
                f"unknown segment {name!r} in chain {self.name!r} (known: {', '.join(self.names)})"
            ) from None

    def segment(self, name: str) -> Segment:
        return self.segments[self.index(name)]

    def parent_name(self, i: int) -> str | None:
        p = self.parent_index[i]
        return None if p < 0 else self.names[p]

    def free_fields(self) -> List[Tuple[str, str]]:
        """``(segment, field)`` pairs declared free."""
        return [(s.name, f) for s in self.segments for f in ("mass", "com", "inertia") if s.is_free(f)]

    def bsp_arrays(self) -> Dict[str, np.ndarray]:
        """``mass`` (n,), ``com`` (n, 3), ``inertia`` (n, 3, 3); free entries are NaN."""
        n = self.n
        mass = np.full(n, np.nan)
        com = np.full((n, 3), np.nan)
        inertia = np.full((n, 3, 3), np.nan)
        for i, s in enumerate(self.segments):
            if not s.is_free("mass"):
                mass[i] = s.mass
            if not s.is_free("com"):
                com[i] = s.com
            if not s.is_free("inertia"):
                inertia[i] = s.inertia
        return {"mass": mass, "com": com, "inertia": inertia}

    # -- chain files --------------------------------------------------------------------------
    def to_toml(self) -> str:
        """The chain as TOML text (deterministic; floats written with ``repr``, exact)."""
        lines = [
            "# gidsym chain file: segments terminal first; com from the proximal point in the SCS (m),",
            "# inertia at the centre of mass in the SCS (kg m^2); a value may be \"free\" (runtime input).",
            f"name = {_toml_str(self.name)}",
        ]
        explicit_parents = not all(s.parent is None for s in self.segments)
        for i, s in enumerate(self.segments):
            lines += ["", "[[segment]]", f"name = {_toml_str(s.name)}"]
            lines.append(f"mass = {_toml_value(s.mass)}")
            lines.append(f"com = {_toml_value(s.com)}")
            lines.append(f"inertia = {_toml_value(s.inertia)}")
            if explicit_parents and s.parent is not None:
                lines.append(f"parent = {_toml_str(s.parent)}")
            lines.append("loads = [" + ", ".join(_toml_str(x) for x in self.segment_loads[i]) + "]")
        return "\n".join(lines) + "\n"

    def content_hash(self) -> str:
        """SHA-256 of the canonical chain file text: the identity of a chain's generated code."""
        return hashlib.sha256(self.to_toml().encode()).hexdigest()

    def save(self, path: Union[str, Path]) -> None:
        """Write the chain file atomically (a temporary file renamed into place)."""
        write_atomic(Path(path), self.to_toml())

    @classmethod
    def load(cls, path: Union[str, Path]) -> "Chain":
        """Read a chain file (TOML); errors name the file and line of the offending field."""
        path = Path(path)
        try:
            data = path.read_bytes()
        except OSError as e:
            raise ChainError(f"{path}: cannot read chain file: {e.strerror}") from None
        return cls.from_toml(_utf8(data, path), str(path))

    @classmethod
    def from_toml(cls, text: str, filename: str = "<string>") -> "Chain":
        try:
            doc = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise ChainError(f"{filename}: invalid TOML: {e}") from None
        source = _field_lines(text, filename)
        unknown_top = sorted(set(doc) - {"name", "segment"})
        if unknown_top:
            raise ChainError(f"{filename}: unknown top-level key(s) {unknown_top} (expected 'name' and [[segment]] tables)")
        raw = doc.get("segment")
        if not isinstance(raw, list) or not raw or not all(isinstance(t, dict) for t in raw):
            raise ChainError(f"{filename}: expected one or more [[segment]] tables")
        known = {"name", "mass", "com", "inertia", "parent", "loads"}
        segments = []
        for k, t in enumerate(raw):
            loc = source.get((k, "name"), f"{filename}")
            if "name" not in t:
                raise ChainError(f"{loc}: segment #{k + 1} has no 'name'")
            extra = set(t) - known
            if extra:
                loc = source.get((k, sorted(extra)[0]), loc)
                raise ChainError(
                    f"{loc}: segment {t['name']!r}: unknown field(s) {sorted(extra)} "
                    f"(expected {sorted(known)})"
                )
            for f in ("mass", "com", "inertia"):
                if f not in t:
                    raise ChainError(
                        f"{loc}: segment {t['name']!r} field {f!r}: missing; give a value or {FREE!r} "
                        "(a runtime input)"
                    )
            segments.append(
                Segment(
                    name=t["name"],
                    mass=t["mass"],
                    com=t["com"],
                    inertia=t["inertia"],
                    parent=t.get("parent"),
                    loads=tuple(t["loads"]) if isinstance(t.get("loads"), list) else t.get("loads"),
                )
            )
        by_name = {
            (str(raw[k].get("name")), f): loc for (k, f), loc in source.items() if 0 <= k < len(raw)
        }
        if (-1, "name") in source:
            by_name[("", "chain")] = source[(-1, "name")]
        return cls(segments, name=doc.get("name", "chain"), source=by_name)


def _utf8(data: bytes, path: Path) -> str:
    """The text of a chain file, which must be UTF-8 (TOML's encoding; a UTF-8 byte order mark is
    allowed); otherwise a ChainError naming the first undecodable byte's line and column."""
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        column = e.start - (data.rfind(b"\n", 0, e.start) + 1) + 1
        guess = " (it looks like UTF-16)" if data[:2] in (b"\xff\xfe", b"\xfe\xff") else ""
        raise ChainError(
            f"{path}: not UTF-8 text{guess}: byte 0x{data[e.start]:02x} at line {line}, column {column} "
            f"(offset {e.start}); a chain file must be UTF-8: convert it (e.g. iconv -f latin1 -t utf-8)"
        ) from None


def _toml_str(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _toml_value(v: object) -> str:
    if isinstance(v, str):
        return _toml_str(v)
    if isinstance(v, (tuple, list)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return repr(float(v))  # type: ignore[arg-type]


def _field_lines(text: str, filename: str) -> Dict[Tuple[int, str], str]:
    """Map (segment number, field) → "file:line" by a scan of ``[[segment]]`` tables."""
    out: Dict[Tuple[int, str], str] = {}
    k = -1
    for lineno, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        if re.match(r"^\[\[\s*segment\s*\]\]", s):
            k += 1
            out[(k, "name")] = f"{filename}:{lineno}"
            continue
        m = re.match(r"^([A-Za-z_]+)\s*=", s)
        if m and (k >= 0 or m.group(1) == "name"):
            out[(k, m.group(1))] = f"{filename}:{lineno}"
    return out
