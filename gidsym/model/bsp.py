"""Body segment parameters of Dumas, Chèze & Verriest (2007) and the preset chains.

Scaled from body mass ``BM`` and each segment length ``L`` (docs/method.md §8):
``m = BM·mass%/100``, ``c^s = L·(x, y, z)/100``, ``I^s_jk = m L² r_jk |r_jk| / 10⁴`` with a
negative product when the table marks it ``i``. SCS: X anterior, Y proximal, Z to the right,
origin at the proximal joint centre of the table. Left side: the z of the centre of mass and the
xz, yz products are negated. The foot row is the corrected one of docs/method.md §8.

Choices named here:

* In a chain, a segment's proximal point is the joint with its parent. For the torso, whose
  table origin is C7/T1 but whose parent in the full-body tree is the pelvis (at L5/S1), the
  centre of mass is re-expressed from L5/S1: ``c = L·(x, y + 100, z)/100`` (L5/S1 lies at
  ``(0, −L, 0)`` in the torso SCS). The axes are unchanged.
* One row of the published table is not a physical inertia tensor: the female torso (its
  principal moments break the triangle inequality, ``(I1 + I2)/I3 = 0.895``). gidsym keeps its
  principal axes and lowers its largest principal moment to ``I1 + I2`` (the nearest tensor a
  real mass distribution can have with those axes and smaller moments). ``segment_bsp(...,
  physical=False)`` gives the raw row; no other row is changed.
* Default segment lengths (m) are those of a reference adult (:data:`DEFAULT_LENGTHS`); pass
  ``lengths`` measured on the subject.
"""

from __future__ import annotations

from typing import Callable, Dict, Mapping, Tuple

import numpy as np

from ..core.spatial import matrix_from_sym6
from .chain import Chain, Segment

# name: (mass %, CoM (x, y, z) %L, (rxx, ryy, rzz), (rxy, rxz, ryz)); negative = marked i
TABLE: Dict[Tuple[str, str], Tuple[float, Tuple[float, float, float], Tuple[float, float, float], Tuple[float, float, float]]] = {
    ("foot", "M"): (1.2, (50.2, -19.9, 3.4), (22, 49, 48), (17, -11, 0)),
    ("foot", "F"): (1.0, (38.2, -30.9, 5.5), (24, 50, 50), (-15, 9, -5)),
    ("shank", "M"): (4.8, (-4.8, -41.0, 0.7), (28, 10, 28), (-4, -2, 5)),
    ("shank", "F"): (4.5, (-4.9, -40.4, 3.1), (28, 10, 28), (2, 1, 6)),
    ("thigh", "M"): (12.3, (-4.1, -42.9, 3.3), (29, 15, 30), (7, -2, -7)),
    ("thigh", "F"): (14.6, (-7.7, -37.7, 0.9), (31, 19, 32), (7, -2, -7)),
    ("pelvis", "M"): (14.2, (2.8, -28.0, -0.6), (101, 106, 95), (-25, -12, -8)),
    ("pelvis", "F"): (14.6, (-0.9, -23.2, 0.2), (91, 100, 79), (-34, -1, -1)),
    ("torso", "M"): (33.3, (-3.6, -42.0, -0.2), (27, 25, 28), (18, 2, -4)),
    ("torso", "F"): (30.4, (-1.6, -43.6, -0.6), (29, 27, 29), (22, 5, -5)),
    ("head", "M"): (6.7, (-6.2, 55.5, 0.1), (31, 25, 33), (-9, -2, 3)),
    ("head", "F"): (6.7, (-7.0, 59.7, 0.0), (32, 27, 34), (-6, -1, -1)),
    ("arm", "M"): (2.4, (1.7, -45.2, -2.6), (31, 14, 32), (6, 5, 2)),
    ("arm", "F"): (2.2, (-7.3, -45.4, -2.8), (33, 17, 33), (3, -5, 14)),
    ("forearm", "M"): (1.7, (1.0, -41.7, 1.4), (28, 11, 27), (3, 2, -8)),
    ("forearm", "F"): (1.3, (2.1, -41.1, 1.9), (26, 14, 25), (10, 4, -13)),
    ("hand", "M"): (0.6, (8.2, -83.9, 7.4), (61, 38, 56), (22, 15, -20)),
    ("hand", "F"): (0.5, (7.7, -76.8, 4.8), (63, 43, 58), (29, 23, -28)),
}

#: Segment lengths (m) of a reference adult, used when none are given.
DEFAULT_LENGTHS: Dict[str, float] = {
    "foot": 0.14, "shank": 0.43, "thigh": 0.42, "pelvis": 0.10, "torso": 0.48,
    "head": 0.24, "arm": 0.30, "forearm": 0.26, "hand": 0.08,
}
DEFAULT_BODY_MASS = 75.0


def segment_bsp(kind: str, body_mass: float, length: float, sex: str = "M", side: str = "right",
                physical: bool = True) -> Tuple[float, np.ndarray, np.ndarray]:
    """``(mass kg, com (3,) m, inertia (3, 3) kg·m²)`` of one segment from the 2007 table
    (``physical``: the triangle-inequality correction of the module docstring)."""
    if sex not in ("M", "F"):
        raise ValueError(f"sex {sex!r}: expected 'M' or 'F'")
    if side not in ("right", "left"):
        raise ValueError(f"side {side!r}: expected 'right' or 'left'")
    if (kind, sex) not in TABLE:
        raise ValueError(f"segment kind {kind!r}: expected one of {sorted({k for k, _ in TABLE})}")
    if not (body_mass > 0 and length > 0):
        raise ValueError(f"{kind}: body mass and length must be > 0, got {body_mass}, {length}")
    pct, com_pct, r_diag, r_prod = TABLE[(kind, sex)]
    m = body_mass * pct / 100.0
    com = length * np.array(com_pct, float) / 100.0
    sq = lambda r: np.sign(r) * r * r  # noqa: E731  r |r|
    radii = np.array([sq(r) for r in (*r_diag, *r_prod)], float)  # xx yy zz xy xz yz
    inertia = m * length**2 / 1e4 * matrix_from_sym6(radii)
    if physical:
        inertia = make_physical(inertia)
    if side == "left":
        com[2] = -com[2]
        inertia[0, 2] = inertia[2, 0] = -inertia[0, 2]
        inertia[1, 2] = inertia[2, 1] = -inertia[1, 2]
    return m, com, inertia


def make_physical(inertia: np.ndarray) -> np.ndarray:
    """Lower the largest principal moment to the sum of the two others where it exceeds it."""
    w, V = np.linalg.eigh(inertia)
    if w[0] + w[1] >= w[2]:
        return inertia
    w = np.array([w[0], w[1], w[0] + w[1]])
    out = V @ np.diag(w) @ V.T
    return 0.5 * (out + out.T)


def _segment(name: str, kind: str, body_mass: float, lengths: Mapping[str, float], sex: str, side: str, **kw: object) -> Segment:
    m, com, inertia = segment_bsp(kind, body_mass, lengths[kind], sex, side)
    if kind == "torso":  # proximal point moved from C7/T1 to L5/S1 (module docstring)
        com = com + np.array([0.0, lengths[kind], 0.0])
    return Segment(name, mass=m, com=tuple(com), inertia=tuple(map(tuple, inertia)), **kw)  # type: ignore[arg-type]


def _lengths(lengths: Mapping[str, float] | None) -> Dict[str, float]:
    out = dict(DEFAULT_LENGTHS)
    for k, v in (lengths or {}).items():
        if k not in out:
            raise ValueError(f"unknown segment length {k!r}: expected some of {sorted(out)}")
        out[k] = float(v)
    return out


def lower_limb(
    body_mass: float = DEFAULT_BODY_MASS, sex: str = "M", lengths: Mapping[str, float] | None = None, side: str = "right"
) -> Chain:
    """Foot, shank, thigh (terminal first); the foot carries the load ``ground``."""
    L = _lengths(lengths)
    segs = [_segment(k, k, body_mass, L, sex, side) for k in ("foot", "shank", "thigh")]
    return Chain(segs, name="lower_limb")


def upper_limb(
    body_mass: float = DEFAULT_BODY_MASS, sex: str = "M", lengths: Mapping[str, float] | None = None, side: str = "right"
) -> Chain:
    """Hand, forearm, arm (terminal first); the hand carries the load ``handrim``."""
    L = _lengths(lengths)
    segs = [_segment(k, k, body_mass, L, sex, side) for k in ("hand", "forearm", "arm")]
    segs[0] = Segment(segs[0].name, segs[0].mass, segs[0].com, segs[0].inertia, loads=("handrim",))
    return Chain(segs, name="upper_limb")


def full_body(body_mass: float = DEFAULT_BODY_MASS, sex: str = "M", lengths: Mapping[str, float] | None = None) -> Chain:
    """A 15-segment tree rooted at the pelvis: two legs, torso, head, two arms; a force plate
    under each foot (loads ``plate_r`` and ``plate_l``). Names carry the side: ``r_foot`` ..."""
    L = _lengths(lengths)
    segs = []
    for side, s in (("right", "r"), ("left", "l")):
        segs += [
            _segment(f"{s}_foot", "foot", body_mass, L, sex, side, parent=f"{s}_shank", loads=(f"plate_{s}",)),
            _segment(f"{s}_shank", "shank", body_mass, L, sex, side, parent=f"{s}_thigh", loads=()),
            _segment(f"{s}_thigh", "thigh", body_mass, L, sex, side, parent="pelvis", loads=()),
        ]
    for side, s in (("right", "r"), ("left", "l")):
        segs += [
            _segment(f"{s}_hand", "hand", body_mass, L, sex, side, parent=f"{s}_forearm", loads=()),
            _segment(f"{s}_forearm", "forearm", body_mass, L, sex, side, parent=f"{s}_arm", loads=()),
            _segment(f"{s}_arm", "arm", body_mass, L, sex, side, parent="torso", loads=()),
        ]
    segs += [
        _segment("head", "head", body_mass, L, sex, "right", parent="torso", loads=()),
        _segment("torso", "torso", body_mass, L, sex, "right", parent="pelvis", loads=()),
        _segment("pelvis", "pelvis", body_mass, L, sex, "right", loads=()),
    ]
    return Chain(segs, name="full_body")


PRESETS: Dict[str, Callable[..., Chain]] = {"lower_limb": lower_limb, "upper_limb": upper_limb, "full_body": full_body}


def preset(name: str, **kwargs: object) -> Chain:
    """A preset chain by name: ``lower_limb``, ``upper_limb`` or ``full_body``."""
    if name not in PRESETS:
        raise ValueError(f"unknown preset {name!r}: expected one of {sorted(PRESETS)}")
    return PRESETS[name](**kwargs)
