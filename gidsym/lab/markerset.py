"""Marker-set files (TOML): segment frames of a lower limb from any marker set
(docs/method.md §10, the presets in ``gidsym/lab/markersets/``).

A marker-set file says, per segment (``pelvis``, ``thigh``, ``shank``, ``foot``), its origin
(the proximal point, a named point) and its axes (ISB: X anterior, Y proximal, Z right)::

    name = "my-lab"
    [measurements]                     # subject measurements, PROCESSING:{S}Name then Name (mm, rad)
    required = ["KneeWidth"]
    optional = { MarkerDiameter = 14.0 }
    [points]                           # named points; "{S}" in a key or a name: one per side (R, L)
    MASI = { midpoint = ["LASI", "RASI"] }
    "{S}HJC" = { regression = "harrington", frame = "pelvis", origin = "MASI" }   # or davis, bell
    "{S}KJC" = { offset = "{S}KNE", toward = "{S}KNM", distance = ["KneeWidth", "MarkerDiameter"], scale = 0.5 }
    "{S}AJC" = { chord = "{S}ANK", joint = "{S}KJC", wand = "{S}TIB", width = "AnkleWidth", rotation = "ShankRotation" }
    [segments.thigh]
    origin = "{S}HJC"
    primary = { axis = "Y", from = "{S}KJC", to = "{S}HJC" }          # exact
    secondary = { axis = "lateral", from = "{S}KNM", to = "{S}KNE" }  # made orthogonal to it
    rotate = [{ axis = "Y", angle = "-TibialTorsion" }]              # about the frame's own axes

A name that is not a point is a marker of the trial; a point with ``fallback = NAME`` is that
point or marker instead when one of its markers is not in the trial (or never measured) (``SACR`` for the PSIS).
Axes: ``X``, ``Y``, ``Z`` (or ``-X``…),
``lateral`` / ``medial`` (``+Z`` / ``−Z`` on the right side, ``−Z`` / ``+Z`` on the left: the
mirroring); a direction is ``from``/``to`` points or another segment's axis (``segment``,
``along``). The third axis completes a right-handed frame. Rotations about X and Y change sign
on the left side (mirroring across the sagittal plane); angles are measurement names (a
leading ``-`` negates) or numbers, in radians. Points of kind ``chord`` and ``regression`` are
Plug-in Gait's (:mod:`gidsym.lab.pig`). Errors name the file, line, segment or point and the
marker or measurement.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

from ..errors import DataError
from .arrays import frame_ranges, unit
from .clusters import describe, fit_pose, reference_shape, reject, score
from .frames import harrington_offsets
from .notes import Note, info, warning
from .pig import asis_trochanter_regression, bell_offsets, chord, davis_offsets, rotation

#: The folder of the preset marker-set files (package data).
PRESET_DIR = Path(__file__).with_name("markersets")
SEGMENTS = ("pelvis", "thigh", "shank", "foot")
SIDE_LETTER = {"right": "R", "left": "L"}
POINT_KINDS = ("marker", "midpoint", "offset", "regression", "chord", "landmark", "score")
#: Default largest residual RMS (mm) of a cluster's least-squares pose; frames above are NaN.
MAX_RESIDUAL_MM = 10.0
REGRESSIONS = ("davis", "bell", "harrington")
AXES = ("X", "Y", "Z", "-X", "-Y", "-Z", "lateral", "medial")
#: The lengths (mm) of a person's Plug-in Gait measurements, children to tall adults with margins
#: (a leg length of 0.88 or 88.4, a knee width of 10.9: m or cm, the centres placed mm from the
#: markers): a value outside, stored or given, is a DataError naming it and the unit it fits.
MEASUREMENT_RANGES_MM = {"LegLength": (300.0, 1400.0), "KneeWidth": (30.0, 250.0), "AnkleWidth": (20.0, 200.0),
                         "MarkerDiameter": (3.0, 40.0), "InterAsisDistance": (100.0, 500.0),
                         "AsisTrocanterDistance": (10.0, 250.0)}
#: A segment's primary and secondary directions less than this apart (degrees) at a frame give
#: no frame there (NaN, a warning naming the frames); at every frame: a MarkerSetError.
MIN_AXIS_ANGLE_DEG = 2.0
#: Adjacent segments of a leg whose axes point further apart than this, in the median over
#: the trial, are a flipped or mirrored frame (:func:`check_orientation`): the cosine of the
#: angle between the mediolateral (Z) axes, and between the anterior (X) or the long (Y) axes.
MIN_COS_Z = 0.0
#: 150°: a knee flexed beyond 120° (a deep squat, kneeling) is no flip; a flipped frame turns
#: them by 180°
MIN_COS_XY = -0.8660254037844386  # cos(150°)
#: Adjacent segments of a leg (proximal, distal) and their joint (:func:`check_orientation`).
PAIRS = (("pelvis", "thigh", "hip"), ("thigh", "shank", "knee"), ("shank", "foot", "ankle"))


class MarkerSetError(DataError):
    """A marker-set file that cannot be used: the message names the file, line and item."""


def presets() -> List[str]:
    """The names of the preset marker sets (``frames=`` of :func:`gidsym.read_c3d`)."""
    return sorted(p.stem for p in PRESET_DIR.glob("*.toml"))


@dataclass
class MarkerSet:
    """A parsed, checked marker-set file (module docstring); ``lines[(table, key)]`` is the
    ``file:line`` of each item (``table`` = ``"points"``, ``"segments.thigh"``…)."""

    name: str
    path: str
    required: Tuple[str, ...]
    optional: Dict[str, float]
    points: Dict[str, Dict[str, Any]]
    segments: Dict[str, Dict[str, Any]]
    lines: Dict[Tuple[str, str], str] = field(default_factory=dict)
    #: technical clusters: name → marker names (:mod:`gidsym.lab.clusters`)
    clusters: Dict[str, List[str]] = field(default_factory=dict)
    max_residual_mm: float = MAX_RESIDUAL_MM

    def where(self, table: str, key: str = "") -> str:
        return self.lines.get((table, key), self.lines.get((table, ""), self.path))


def load_markerset(spec: Union[str, Path]) -> MarkerSet:
    """A preset by name (:func:`presets`) or a marker-set file (a path ending ``.toml``)."""
    s = str(spec)
    if not s.lower().endswith(".toml"):
        if s not in presets():
            raise MarkerSetError(f"marker set {s!r}: expected a preset ({', '.join(presets())}) or a FILE.toml")
        path = PRESET_DIR / f"{s}.toml"
    else:
        path = Path(s)
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except OSError as e:
        raise MarkerSetError(f"{path}: cannot read marker-set file: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise MarkerSetError(f"{path}: not UTF-8 text (byte offset {e.start}); a marker-set file must be UTF-8") from None
    return parse_markerset(text, str(path))


def _line_map(text: str, filename: str) -> Dict[Tuple[str, str], str]:
    out: Dict[Tuple[str, str], str] = {}
    table = ""
    for n, line in enumerate(text.splitlines(), 1):
        s = line.strip()
        m = re.match(r"^\[\s*([^\]]+?)\s*\]", s)
        if m:
            table = m.group(1).replace('"', "").replace(" ", "")
            out[(table, "")] = f"{filename}:{n}"
            continue
        m = re.match(r'^"?([^"=\s]+)"?\s*=', s)
        if m:
            out[(table, m.group(1))] = f"{filename}:{n}"
    return out


def parse_markerset(text: str, filename: str = "<string>") -> MarkerSet:
    """Parse and check a marker-set file's text (module docstring)."""
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise MarkerSetError(f"{filename}: invalid TOML: {e}") from None
    lines = _line_map(text, filename)

    def err(table: str, key: str, msg: str) -> MarkerSetError:
        return MarkerSetError(f"{lines.get((table, key), lines.get((table, ''), filename))}: {msg}")

    unknown = sorted(set(doc) - {"name", "description", "measurements", "points", "segments", "clusters"})
    if unknown:
        raise err("", unknown[0], f"unknown top-level key(s) {unknown} (expected name, description, [measurements], "
                  "[points], [segments.NAME])")
    meas = doc.get("measurements", {})
    if not isinstance(meas, dict) or set(meas) - {"required", "optional"}:
        raise err("measurements", "", "[measurements]: expected the keys required (a list of names) and optional "
                  "(a table of name = default value)")
    required = meas.get("required", [])
    optional = meas.get("optional", {})
    if not (isinstance(required, list) and all(isinstance(x, str) for x in required)):
        raise err("measurements", "required", "measurements.required: expected a list of measurement names")
    if not (isinstance(optional, dict) and all(_number(v) for v in optional.values())):
        raise err("measurements", "optional", "measurements.optional: expected name = number (NaN: absent)")
    clusters = dict(doc.get("clusters", {}))
    limit = clusters.pop("max_residual_mm", MAX_RESIDUAL_MM)
    if not (_number(limit) and limit > 0):
        raise err("clusters", "max_residual_mm", "clusters.max_residual_mm: expected a positive number (mm)")
    for k, v in clusters.items():
        if not (isinstance(v, list) and len(v) >= 3 and all(isinstance(x, str) for x in v)):
            raise err("clusters", k, f"cluster {k!r}: expected a list of three or more marker names")
    points = doc.get("points", {})
    if not isinstance(points, dict):
        raise err("points", "", "[points]: expected a table of name = { kind = ... }")
    for key, p in points.items():
        _check_point(key, p, lambda msg, k=key: err("points", k, f"point {k!r}: {msg}"))
        for c in ([p.get("cluster")] if "landmark" in p else list(p.get("score", [])) if "score" in p else []):
            if c not in clusters:
                raise err("points", key, f"point {key!r}: cluster {c!r} is not in [clusters] ({sorted(clusters)})")
    segs = doc.get("segments")
    if not isinstance(segs, dict):
        raise err("", "", f"no [segments.NAME] tables: expected {', '.join(SEGMENTS)}")
    missing = [s for s in SEGMENTS if s not in segs]
    extra = sorted(set(segs) - set(SEGMENTS))
    if missing or extra:
        raise err("", "", f"segments: missing {missing}, unknown {extra}; expected exactly {list(SEGMENTS)}"
                  if missing else f"segments: unknown {extra}; expected {list(SEGMENTS)}")
    for name, sg in segs.items():
        _check_segment(name, sg, lambda msg, k="", n=name: err(f"segments.{n}", k, f"segment {n!r}: {msg}"))
    known = set(required) | set(optional)
    for name, sg in segs.items():
        for r in sg.get("rotate", []):
            a = r.get("angle")
            if isinstance(a, str) and a.lstrip("-") not in known:
                raise err(f"segments.{name}", "rotate", f"segment {name!r}: rotation angle {a!r} is no measurement of "
                          f"[measurements] (known: {sorted(known)})")
    for name, sg in segs.items():
        for f in ("primary", "secondary"):
            c = sg[f].get("cluster")
            if c is not None and c not in clusters:
                raise err(f"segments.{name}", f, f"segment {name!r}: {f}: cluster {c!r} is not in [clusters] "
                          f"({sorted(clusters)})")
    return MarkerSet(name=str(doc.get("name", Path(filename).stem)), path=filename, required=tuple(required),
                     optional={k: float(v) for k, v in optional.items()}, points=points, segments=segs, lines=lines,
                     clusters=clusters, max_residual_mm=float(limit))


def _check_point(key: str, p: Any, err: Any) -> None:
    if not isinstance(p, dict):
        raise err("expected an inline table, e.g. { midpoint = [\"LASI\", \"RASI\"] }")
    kinds = [k for k in POINT_KINDS if k in p]
    if len(kinds) != 1:
        raise err(f"expected exactly one of {list(POINT_KINDS)}, got {sorted(p)}")
    kind = kinds[0]
    allowed = {"marker": {"marker"}, "midpoint": {"midpoint"},
               "offset": {"offset", "toward", "distance", "scale"},
               "regression": {"regression", "frame", "origin"},
               "chord": {"chord", "joint", "wand", "width", "rotation"},
               "landmark": {"landmark", "cluster"}, "score": {"score"}}[kind]
    extra = sorted(set(p) - allowed - {"fallback"})
    if extra:
        raise err(f"unknown field(s) {extra} for a {kind} point (expected {sorted(allowed)})")
    for f in ("marker", "offset", "toward", "chord", "joint", "wand", "landmark", "cluster", "frame", "origin"):
        if f in p and not isinstance(p[f], str):
            raise err(f"{f!r}: expected a point or marker name, got {p[f]!r}")
    for f in ("width", "rotation"):
        if f in p and not isinstance(p[f], str):
            raise err(f"{f!r}: expected a measurement name, got {p[f]!r}")
    if "scale" in p and not _number(p["scale"]):
        raise err(f"'scale': expected a number, got {p['scale']!r}")
    if "distance" in p and not all(isinstance(t, str) or _number(t) for t in
                                   (p["distance"] if isinstance(p["distance"], list) else [p["distance"]])):
        raise err(f"'distance': expected a measurement name, a number (mm) or a list of them, got {p['distance']!r}")
    if "score" in p and not (isinstance(p["score"], list) and all(isinstance(x, str) for x in p["score"])):
        raise err("score: expected [PROXIMAL_CLUSTER, DISTAL_CLUSTER] (cluster names)")
    if "{S}" not in key:
        for v in _names(p):
            if "{S}" in v:
                raise err(f"{v!r} has {{S}} (one per side), but the point's name has none: name it \"{{S}}{key}\" "
                          "or use R/L names")
    if "fallback" in p and not isinstance(p["fallback"], str):
        raise err("fallback: expected a point or marker name (used when a marker of this point is not in the trial)")
    if kind == "midpoint" and not (isinstance(p["midpoint"], list) and len(p["midpoint"]) >= 2
                                   and all(isinstance(x, str) for x in p["midpoint"])):
        raise err("midpoint: expected a list of two or more point or marker names")
    if kind == "regression":
        if p["regression"] not in REGRESSIONS:
            raise err(f"regression {p['regression']!r}: expected one of {list(REGRESSIONS)}")
        for f in ("frame", "origin"):
            if not isinstance(p.get(f), str):
                raise err(f"regression: field {f!r} missing (the pelvis segment and its mid-ASIS point)")
    if kind == "chord":
        for f in ("joint", "wand", "width"):
            if not isinstance(p.get(f), str):
                raise err(f"chord: field {f!r} missing (joint: the proximal joint centre, wand: the marker of the "
                          "plane, width: the joint's width measurement)")
    if kind == "landmark" and not (isinstance(p["landmark"], str) and isinstance(p.get("cluster"), str)):
        raise err("landmark: expected { landmark = MARKER, cluster = CLUSTER }")
    if kind == "score" and not (isinstance(p["score"], list) and len(p["score"]) == 2):
        raise err("score: expected [PROXIMAL_CLUSTER, DISTAL_CLUSTER]")
    if kind == "offset":
        for f in ("toward", "distance"):
            if f not in p:
                raise err(f"offset: field {f!r} missing")


def _number(v: Any) -> bool:
    """An int or a float, not a bool (TOML's true would read as 1)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _names(p: Dict[str, Any]) -> List[str]:
    """The strings of a point's fields (names of points, markers, clusters, measurements)."""
    out: List[str] = []
    for v in p.values():
        out += [x for x in (v if isinstance(v, list) else [v]) if isinstance(x, str)]
    return out


def _check_segment(name: str, sg: Any, err: Any) -> None:
    if not isinstance(sg, dict):
        raise err("expected a table")
    extra = sorted(set(sg) - {"origin", "primary", "secondary", "rotate"})
    if extra:
        raise err(f"unknown field(s) {extra} (expected origin, primary, secondary, rotate)", extra[0])
    for f in ("origin", "primary", "secondary"):
        if f not in sg:
            raise err(f"field {f!r} missing")
    if not isinstance(sg["origin"], str):
        raise err("origin: expected a point or marker name")
    if name == "pelvis" and "{S}" in sg["origin"]:
        raise err(f"origin: {sg['origin']!r} has {{S}} (one per side), but the pelvis is one for both", "origin")
    axes = []
    for f in ("primary", "secondary"):
        d = sg[f]
        if not isinstance(d, dict) or d.get("axis") not in AXES:
            raise err(f"{f}: expected {{ axis = one of {list(AXES)}, from = POINT, to = POINT }} or "
                      "{ axis = ..., segment = NAME, along = AXIS }", f)
        if name == "pelvis" and d["axis"] in ("lateral", "medial"):
            raise err(f"{f}: axis {d['axis']!r} needs a side; the pelvis is one for both", f)
        if not (("from" in d and "to" in d) or (("segment" in d or "cluster" in d) and d.get("along") in AXES)):
            raise err(f"{f}: expected from/to points, segment/along or cluster/along", f)
        for k in ("from", "to", "cluster"):
            if k in d and not isinstance(d[k], str):
                raise err(f"{f}: {k!r}: expected a {'cluster' if k == 'cluster' else 'point or marker'} name, "
                          f"got {d[k]!r}", f)
            if name == "pelvis" and k in d and "{S}" in d[k]:
                raise err(f"{f}: {d[k]!r} has {{S}} (one per side), but the pelvis is one for both: use R/L names", f)
        if "segment" in d and d["segment"] not in SEGMENTS:
            raise err(f"{f}: segment {d['segment']!r}: expected one of {list(SEGMENTS)}", f)
        if "segment" in d and d["segment"] == name:
            raise err(f"{f}: segment {name!r} along its own axis: expected another segment", f)
        if "from" in d and d["from"] == d.get("to"):
            raise err(f"{f}: from and to are both {d['from']!r}: a direction needs two different points", f)
        axes.append(d["axis"].lstrip("-").replace("lateral", "Z").replace("medial", "Z"))
    if axes[0] == axes[1]:
        raise err(f"primary and secondary both give axis {axes[0]}: expected two different axes", "secondary")
    ends = [frozenset((sg[f].get("from"), sg[f].get("to"))) for f in ("primary", "secondary")]
    if "from" in sg["primary"] and "from" in sg["secondary"] and ends[0] == ends[1]:
        raise err(f"primary and secondary both run between {sorted(ends[0])}: parallel directions give no frame; "
                  "expected the secondary from or to another point", "secondary")
    for r in sg.get("rotate", []):
        if not (isinstance(r, dict) and r.get("axis") in ("X", "Y", "Z") and (isinstance(r.get("angle"), str)
                                                                            or _number(r.get("angle")))):
            raise err("rotate: expected a list of { axis = \"X\" | \"Y\" | \"Z\", angle = MEASUREMENT or number (rad) }")


def _axis(token: str, side: Optional[str]) -> Tuple[int, float]:
    if token in ("lateral", "medial"):
        return 2, (1.0 if token == "lateral" else -1.0) * (1.0 if side == "right" else -1.0)
    return "XYZ".index(token.lstrip("-")), -1.0 if token.startswith("-") else 1.0


def axis_angle_deg(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(T,) the angle (degrees, 0–90) between the lines of the directions ``u`` and ``v`` (T, 3);
    NaN where either is missing or zero."""
    with np.errstate(invalid="ignore", divide="ignore"):
        sine = np.linalg.norm(np.cross(u, v), axis=-1) / (np.linalg.norm(u, axis=-1) * np.linalg.norm(v, axis=-1))
        cosine = np.abs(np.sum(u * v, -1)) / (np.linalg.norm(u, axis=-1) * np.linalg.norm(v, axis=-1))
        return np.degrees(np.arctan2(sine, cosine))


def frame_from_axes(a: int, u: np.ndarray, b: int, v: np.ndarray, min_angle_deg: float = 0.0) -> np.ndarray:
    """(T, 3, 3) columns X, Y, Z: axis ``a`` along ``u`` exactly, axis ``b`` along ``v`` made
    orthogonal, the third the right-handed completion; NaN where degenerate: ``u`` or ``v``
    zero, or their lines less than ``min_angle_deg`` apart (:func:`axis_angle_deg`; nearly
    parallel directions: the orthogonalised ``v`` is the markers' noise, the frame spins)."""
    A = unit(u)
    B = unit(v - np.sum(v * A, -1, keepdims=True) * A, 1e-12)
    if min_angle_deg > 0:
        with np.errstate(invalid="ignore"):
            B[axis_angle_deg(u, v) < min_angle_deg] = np.nan
    c = 3 - a - b
    out = np.empty(u.shape[:-1] + (3, 3))
    out[..., a], out[..., b] = A, B
    out[..., c] = np.cross(A, B) if (b - a) % 3 == 1 else np.cross(B, A)
    return out


class _Evaluation:
    """One leg's points and frames from a marker set, lazily, with what is missing recorded."""

    def __init__(self, ms: MarkerSet, markers: Dict[str, np.ndarray], processing: Dict[str, float],
                 overrides: Dict[str, float], T: int, static: Optional[Dict[str, np.ndarray]] = None) -> None:
        self.ms, self.markers, self.processing, self.overrides, self.T = ms, markers, processing, overrides, T
        self.static = static
        self.asked: set = set()  # the measurement names looked up
        #: the measurements read as angles (rad): those of the rotations and the chord offsets
        self.angles = {str(r["angle"]).lstrip("-") for sg in ms.segments.values() for r in sg.get("rotate", [])} | {
            str(p["rotation"]) for p in ms.points.values() if "rotation" in p}
        self._clusters: Dict[str, Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = {}
        self.missing_markers: Dict[str, List[str]] = {}
        self.missing_measures: Dict[str, List[str]] = {}
        self.notes: List[Note] = []
        self._points: Dict[str, np.ndarray] = {}
        self._axes: Dict[Tuple[str, str], np.ndarray] = {}
        self._stack: List[str] = []
        #: (segment, side) → (frames whose primary and secondary directions are less than
        #: MIN_AXIS_ANGLE_DEG apart, the angle at every frame)
        self.degenerate: Dict[Tuple[str, str], Tuple[np.ndarray, np.ndarray]] = {}
        self._measured: set = set()  # markers of the trial seen finite at some frame
        self.zero_stored: set = set()  # lengths PROCESSING stores as 0 (not entered): absent

    # -- names -------------------------------------------------------------------------------------------
    def measure(self, name: str, side: str, user: str) -> float:
        """A subject measurement: the user's, else PROCESSING's (``{S}Name``, then ``Name``, case
        ignored), else the set's optional default (noted); an optional one whose default is NaN
        (computed when absent) is also absent when stored as 0, as Plug-in Gait stores it."""
        s = SIDE_LETTER[side]
        self.asked.add(name)
        computed = name in self.ms.optional and not np.isfinite(self.ms.optional[name])
        for src in (self.overrides, self.processing):  # the user's first, under either key
            for key in (s + name, name):
                k = key if key in src else next((n for n in src if n.lower() == key.lower()), None)
                if k is not None and np.isfinite(src[k]) and not (computed and src[k] == 0):
                    v = float(src[k])
                    if name in self.angles and abs(v) > np.pi:
                        raise DataError(f"{key} = {v:g}: the marker set {self.ms.name!r} ({self.ms.path}) reads it as an "
                                        "angle in radians, and it exceeds π: degrees? give it in radians "
                                        "(--measurement NAME=VALUE)")
                    if name not in self.angles and v <= 0:
                        if src is self.processing and v == 0:  # what Vicon stores for a measurement not entered
                            self.zero_stored.add(key)
                            continue
                        raise DataError(f"{key} = {v:g}: the marker set {self.ms.name!r} ({self.ms.path}) reads it as a "
                                        "length (mm): expected a positive value")
                    span = MEASUREMENT_RANGES_MM.get(name)
                    if span is not None and not span[0] <= v <= span[1]:
                        fits = [u for u, f in (("cm", 10.0), ("m", 1000.0), ("inches", 25.4)) if span[0] <= v * f <= span[1]]
                        where = "the file's PROCESSING group" if src is self.processing else "given"
                        raise DataError(f"{key} = {v:g} ({where}): the marker set {self.ms.name!r} ({self.ms.path}) reads "
                                        f"it in mm, and a person's {name} is {span[0]:g}–{span[1]:g} mm"
                                        + (f": in {' or '.join(fits)}?" if fits else "")
                                        + f" give it in mm (--measurement {k}=VALUE)")
                    return v
        if name in self.ms.optional:
            v = self.ms.optional[name]
            if np.isfinite(v):
                self._note(warning(f"marker set {self.ms.name!r}: {name} not in PROCESSING (as {s}{name} or {name}) "
                                   f"nor given: {v:g} assumed (the set's default)"))
            return v
        self.missing_measures.setdefault(s + name, []).append(user)
        return float("nan")

    def _note(self, n: Note) -> None:
        if n not in self.notes:
            self.notes.append(n)

    def point(self, name: str, user: str) -> np.ndarray:
        if name in self._points:
            return self._points[name]
        key, side = name, None
        if name not in self.ms.points and len(name) > 1 and name[0] in "RL" and "{S}" + name[1:] in self.ms.points:
            key, side = "{S}" + name[1:], "right" if name[0] == "R" else "left"
        if key not in self.ms.points:
            label = trial_label(name, self.markers)
            if label is not None and label != name:
                self._note(info(f"marker set {self.ms.name!r}: marker {name} is the trial's {label!r} (the same name but "
                                "for case and separators)"))
                name = label
            if name in self.markers:
                if name in self._measured or np.isfinite(self.markers[name]).any():
                    self._measured.add(name)
                    return self.markers[name]
                self.missing_markers.setdefault(f"{name} (in the file, missing at all {self.T} frames)", []).append(user)
                return self.markers[name]
            self.missing_markers.setdefault(name, []).append(user)
            return np.full((self.T, 3), np.nan)
        if name in self._stack:
            raise MarkerSetError(f"{self.ms.where('points', key)}: point {key!r} depends on itself "
                                 f"({' → '.join(self._stack + [name])})")
        self._stack.append(name)
        try:
            p = self.ms.points[key]
            before = {k: list(v) for k, v in self.missing_markers.items()}
            out = self._build(key, p, side)
            if "fallback" in p and self.missing_markers != before:  # a marker of it is not in the trial
                self.missing_markers = before
                fb = self._sub(p["fallback"], side)
                out = self.point(fb, f"point {key!r} ({self.ms.where('points', key)})")
                self._note(info(f"marker set {self.ms.name!r}: point {name} from its fallback {fb}"))
        finally:
            self._stack.pop()
        self._points[name] = out
        return out

    def _sub(self, text: str, side: Optional[str]) -> str:
        if "{S}" in text and side is None:
            raise MarkerSetError(f"{self.ms.path}: {text!r} has {{S}} where no side is known (in a point or segment "
                                 "common to both sides)")
        return text.replace("{S}", SIDE_LETTER[side]) if side else text

    def _build(self, key: str, p: Dict[str, Any], side: Optional[str]) -> np.ndarray:
        user = f"point {key!r} ({self.ms.where('points', key)})"
        P = lambda n: self.point(self._sub(n, side), user)  # noqa: E731
        if "marker" in p:
            return P(p["marker"])
        if "midpoint" in p:
            return np.mean([P(n) for n in p["midpoint"]], axis=0)
        if "offset" in p:
            start = P(p["offset"])
            terms = p["distance"] if isinstance(p["distance"], list) else [p["distance"]]
            if side is None:
                raise MarkerSetError(f"{self.ms.where('points', key)}: point {key!r}: an offset point needs a side ({{S}})")
            d = sum(float(t) if isinstance(t, (int, float)) else self.measure(str(t), side, user) for t in terms)
            return start + unit(P(p["toward"]) - start) * d * float(p.get("scale", 1.0)) / 1000
        if "landmark" in p:
            return self._landmark(self._sub(p["landmark"], side), self._sub(p["cluster"], side), user)
        if "score" in p:
            return self._score(key, [self._sub(c, side) for c in p["score"]], user)
        if side is None:
            raise MarkerSetError(f"{self.ms.where('points', key)}: point {key!r}: a {'chord' if 'chord' in p else 'regression'} "
                                 "point belongs to one side: name it \"{S}...\"")
        if "regression" in p:
            return self._regression(p, side, user, P)
        M, J, W = P(p["chord"]), P(p["joint"]), P(p["wand"])
        width = self.measure(p["width"], side, user)
        md = self.measure("MarkerDiameter", side, user)
        beta = self.measure(p["rotation"], side, user) if "rotation" in p else 0.0
        return chord(J, M, W, (width + md) / 2000, beta if side == "right" else -beta)

    def cluster(self, name: str, user: str) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The technical frame of a cluster at every trial frame, ``R`` (T, 3, 3) and origin (T, 3),
        and at the calibration frames (the static trial's, else the trial's): (R, origin)."""
        if name in self._clusters:
            return self._clusters[name]
        key = name if name in self.ms.clusters else "{S}" + name[1:]
        side = None if key == name else name[0]
        names = [m.replace("{S}", side) if side else m for m in self.ms.clusters[key]]
        x = np.stack([self.point(m, f"cluster {name!r} ({self.ms.where('clusters', key)})") for m in names], axis=1)
        cal_x = x
        if self.static is not None:
            missing = [m for m in names if m not in self.static]
            if missing:
                self.missing_markers.setdefault(", ".join(missing) + " (static trial)", []).append(f"cluster {name!r}")
            else:
                cal_x = np.stack([self.static[m] for m in names], axis=1)
        ref = reference_shape(cal_x)
        R, o, rms = fit_pose(ref, x)
        bad, frames = reject(rms * 1000, self.ms.max_residual_mm)
        R[bad], o[bad] = np.nan, np.nan
        self._note((warning if frames else info)(describe(name, rms * 1000, frames, self.ms.max_residual_mm)))
        Rc, oc, _ = fit_pose(ref, cal_x)
        self._clusters[name] = (R, o, Rc, oc)
        return self._clusters[name]

    def _landmark(self, marker: str, cluster: str, user: str) -> np.ndarray:
        R, o, Rc, oc = self.cluster(cluster, user)
        src = self.static if self.static is not None else self.markers
        if marker not in src:
            where = "the static trial" if self.static is not None else "the trial (no static trial given)"
            self.missing_markers.setdefault(f"{marker} ({where})", []).append(user)
            return np.full((self.T, 3), np.nan)
        local = np.einsum("tji,tj->ti", Rc, src[marker] - oc)
        ok = np.isfinite(local).all(axis=1)
        if not ok.any():
            self.missing_markers.setdefault(f"{marker} (never seen with cluster {cluster!r})", []).append(user)
            return np.full((self.T, 3), np.nan)
        return o + np.einsum("tij,j->ti", R, np.median(local[ok], axis=0))

    def _score(self, key: str, pair: List[str], user: str) -> np.ndarray:
        (Rp, tp, _, _), (Rd, td, _, _) = self.cluster(pair[0], user), self.cluster(pair[1], user)
        cp, cd, centre, cond = score(Rp, tp, Rd, td)
        with np.errstate(invalid="ignore"):
            gap = np.linalg.norm(np.einsum("tij,j->ti", Rp, cp) + tp - np.einsum("tij,j->ti", Rd, cd) - td, axis=1) * 1000
        fin = gap[np.isfinite(gap)]
        self._note(info(f"point {key!r} ({pair[0]}-{pair[1]}): SCoRE functional centre (Ehrig 2006), its two images "
                        f"{np.median(fin) if fin.size else float('nan'):.1f} mm apart (median), singular value ratio "
                        f"{cond:.2g}{' (poorly determined: a hinge-like motion; least-norm centre)' if cond < 1e-2 else ''}"))
        return centre

    def _regression(self, p: Dict[str, Any], side: str, user: str, P: Any) -> np.ndarray:
        R = self.axes(p["frame"], side, user)
        origin = P(p["origin"])
        kind = p["regression"]
        ra, la = self.point("RASI", user), self.point("LASI", user)
        with np.errstate(invalid="ignore"):
            width = np.linalg.norm(ra - la, axis=1) * 1000
        if kind == "harrington":
            with np.errstate(invalid="ignore"):
                depth = np.linalg.norm(origin - (self.point("RPSI", user) + self.point("LPSI", user)) / 2, axis=1) * 1000
            loc = harrington_offsets(width, depth, side)
        else:
            ia = self.measure("InterAsisDistance", side, user)
            if not np.isfinite(ia):
                ia = float(np.nanmedian(width)) if np.isfinite(width).any() else float("nan")
                self._note(info(f"marker set {self.ms.name!r}: InterAsisDistance not in PROCESSING: {ia:.1f} mm "
                                "(the median RASI-LASI distance of the trial)"))
            if kind == "bell":
                loc = np.broadcast_to(bell_offsets(ia, side), (self.T, 3))
            else:
                legs = {sd: self.measure("LegLength", sd, user) for sd in SIDE_LETTER}
                atd = self.measure("AsisTrocanterDistance", side, user)
                if not np.isfinite(atd):
                    atd = asis_trochanter_regression(legs[side])
                    self._note(info(f"marker set {self.ms.name!r}: {SIDE_LETTER[side]}AsisTrocanterDistance not in "
                                    f"PROCESSING: {atd:.1f} mm (0.1288 LegLength - 48.56)"))
                md = self.measure("MarkerDiameter", side, user)
                loc = np.broadcast_to(davis_offsets((legs["right"] + legs["left"]) / 2, ia, atd, md, side), (self.T, 3))
        return origin + np.einsum("tij,tj->ti", R, loc)

    def axes(self, segment: str, side: Optional[str], user: str) -> np.ndarray:
        side = None if segment == "pelvis" else side
        memo = (segment, side or "")
        if memo in self._axes:
            return self._axes[memo]
        sg = self.ms.segments[segment]
        me = f"segment {segment!r} ({self.ms.where('segments.' + segment)})"
        vecs = []
        for f in ("primary", "secondary"):
            d = sg[f]
            a, sign = _axis(d["axis"], side)
            if "segment" in d:
                b, s2 = _axis(d["along"], side)
                v = self.axes(d["segment"], side, me)[:, :, b] * s2
            elif "cluster" in d:
                b, s2 = _axis(d["along"], side)
                v = self.cluster(self._sub(d["cluster"], side), me)[0][:, :, b] * s2
            else:
                v = self.point(self._sub(d["to"], side), me) - self.point(self._sub(d["from"], side), me)
            vecs.append((a, sign * v))
        (a, u), (b, v) = vecs
        with np.errstate(invalid="ignore"):
            angle = axis_angle_deg(u, v)
            flat = angle < MIN_AXIS_ANGLE_DEG
        if flat.any():
            self.degenerate[memo] = (flat, angle)
        R = frame_from_axes(a, u, b, v, MIN_AXIS_ANGLE_DEG)
        for r in sg.get("rotate", []):
            ang = r["angle"]
            if isinstance(ang, str):
                val = self.measure(ang.lstrip("-"), side or "right", me) * (-1.0 if ang.startswith("-") else 1.0)
            else:
                val = float(ang)
            if side == "left" and r["axis"] in ("X", "Y"):
                val = -val
            R = R @ rotation(r["axis"], val)
        self._axes[memo] = R
        return R


def build_leg(ms: MarkerSet, markers: Dict[str, np.ndarray], processing: Dict[str, float], side: str,
              T: int, overrides: Optional[Dict[str, float]] = None, where: str = "",
              static: Optional[Dict[str, np.ndarray]] = None, orientation: bool = True
              ) -> Tuple[Dict[str, np.ndarray], List[Note]]:
    """The frames of one leg from the marker set ``ms``: ``R_pelvis``, ``R_thigh``, ``R_shank``,
    ``R_foot`` (T, 3, 3) and the segments' origins ``p_*`` (T, 3) ICS, with notes.

    ``markers`` name → (T, 3) m; ``processing`` the subject measurements (PROCESSING group,
    name → number, mm and rad), ``overrides`` the user's (same names, e.g. ``MarkerDiameter``,
    ``RKneeWidth``). Markers the set needs and the trial lacks, and measurements without a
    value: one :class:`MarkerSetError` (markers) or :class:`DataError` (measurements) naming
    them all, where the set uses them, and ``where`` (the trial). ``static``: the markers of the
    static trial (name → (S, 3) m), the calibration of the clusters' landmarks and shapes;
    without it the trial itself is the calibration (noted). Frames flipped or mirrored between
    adjacent segments (markers swapped): :func:`check_orientation` (``orientation=False``: not
    checked, for geometry that is no leg)."""
    ev = _Evaluation(ms, markers, processing, dict(overrides or {}), T, static)
    if static is None and ms.clusters:
        ev.notes.append(info(f"marker set {ms.name!r}: no static trial: the clusters' shapes and landmarks are "
                             "calibrated on the trial itself (median over its frames)"))
    for name in ms.required:
        ev.measure(name, side, f"[measurements] ({ms.where('measurements', 'required')})")
        if name == "LegLength" and any("regression" in p and p["regression"] == "davis" for p in ms.points.values()):
            ev.measure(name, "left" if side == "right" else "right", "the Davis hip centre (mean leg length)")
    out: Dict[str, np.ndarray] = {}
    for seg in SEGMENTS:
        user = f"segment {seg!r} ({ms.where('segments.' + seg)})"
        out[f"R_{seg}"] = ev.axes(seg, side, user)
        out[f"p_{seg}"] = ev.point(ev._sub(ms.segments[seg]["origin"], None if seg == "pelvis" else side), user)
    unused = sorted(k for k in ev.overrides if k not in ev.asked and not (k[:1] in "RL" and k[1:] in ev.asked))
    if unused:
        raise DataError(f"{where}: measurement(s) {unused} given, but the marker set {ms.name!r} ({ms.path}) uses no "
                        f"such measurement (it uses {sorted(ev.asked)}, with or without the side letter R/L)")
    if ev.missing_markers:
        parts = [f"{m} (for {', '.join(dict.fromkeys(u))})" for m, u in ev.missing_markers.items()]
        close = {m: similar_labels(m, markers) for m in ev.missing_markers if " " not in m}  # not "X (static trial)"
        hint = "; ".join(f"{m}: the trial has {', '.join(map(repr, c))}" for m, c in close.items() if c)
        raise MarkerSetError(f"{where}: the marker set {ms.name!r} ({ms.path}) needs the marker(s) "
                             f"{', '.join(ev.missing_markers)}, not in the trial or never measured ({len(markers)} points: "
                             f"{', '.join(list(markers)[:15])}…): {'; '.join(parts)}"
                             + (f". Similar names: {hint}: if they are these markers, use a marker-set file that names "
                                "them (a point of the missing name, e.g. \"{S}ASI\" = { marker = \"{S}_ASIS\" })"
                                if hint else ""))
    _check_degenerate(ev, side, where)
    if ev.missing_measures:
        raise DataError(f"{where}: the subject measurement(s) {', '.join(sorted(ev.missing_measures))} are not in "
                        f"the file's PROCESSING group, and the marker set {ms.name!r} ({ms.path}) needs them "
                        "(mm, angles in rad): give them (read_c3d(..., measurements={'NAME': value}), gidsym run "
                        "--measurement NAME=VALUE)" + (f"; {', '.join(sorted(ev.zero_stored))} = 0 there: 0 is stored for "
                                                       "one not entered" if ev.zero_stored else ""))
    if not orientation:
        return out, ev.notes
    out, flips = check_orientation(out, side, ms, where)
    return out, ev.notes + flips


def _direction_text(d: Dict[str, Any], side: Optional[str]) -> str:
    sub = (lambda t: t.replace("{S}", SIDE_LETTER[side])) if side else (lambda t: t)  # noqa: E731
    if "segment" in d:
        return f"{d['axis']} along the {d['segment']}'s {d['along']}"
    if "cluster" in d:
        return f"{d['axis']} along cluster {sub(d['cluster'])}'s {d['along']}"
    return f"{d['axis']} from {sub(d['from'])} to {sub(d['to'])}"


def axes_text(ms: MarkerSet, segment: str, side: str) -> str:
    """How the marker set defines a segment's axes, for the messages: ``Z from LASI to RASI, X
    from MPSI to MASI (file:line)``."""
    sg = ms.segments[segment]
    sd = None if segment == "pelvis" else side
    return (f"{_direction_text(sg['primary'], sd)}, {_direction_text(sg['secondary'], sd)} "
            f"({ms.where('segments.' + segment)})")


def _check_degenerate(ev: "_Evaluation", side: str, where: str) -> None:
    """Segments whose primary and secondary directions are nearly parallel (points that coincide
    or lie on one line): at every frame where both are seen a :class:`MarkerSetError`, at some
    a warning naming the frames (NaN there, :func:`frame_from_axes`)."""
    for (seg, sd), (flat, angle) in ev.degenerate.items():
        seen = np.isfinite(angle)
        what = (f"the marker set {ev.ms.name!r}: {(sd + ' ') if sd else ''}{seg} ({axes_text(ev.ms, seg, side)}): its "
                f"primary and secondary directions")
        if flat[seen].all():
            raise MarkerSetError(f"{where}: {what} are less than {MIN_AXIS_ANGLE_DEG:g}° apart at all {int(seen.sum())} "
                                 f"frames where they are seen (median {float(np.median(angle[seen])):.2g}°): parallel "
                                 "directions give no frame; expected two directions across the segment (points that "
                                 "coincide or lie on one line? a wrong marker?)")
        ev._note(warning(f"{what} are less than {MIN_AXIS_ANGLE_DEG:g}° apart at {int(flat.sum())} frame(s) "
                         f"({frame_ranges(np.flatnonzero(flat))}; median elsewhere "
                         f"{float(np.median(angle[seen & ~flat])):.0f}°): "
                         f"no {seg} frame there (NaN)"))


_AXIS_NAMES = ("anterior (X)", "long (Y)", "mediolateral (Z)")


def check_orientation(leg: Dict[str, np.ndarray], side: str, ms: MarkerSet, where: str = ""
                      ) -> Tuple[Dict[str, np.ndarray], List[Note]]:
    """Flipped or mirrored segment frames (docs/method.md §10): of each pair of adjacent
    segments (:data:`PAIRS`), the mediolateral (Z) axes of a joint are less than 90° apart in
    any pose (its ab/adduction and rotation together stay well below that), the anterior (X)
    and the long (Y) axes less than 150° (flexion). Where the median over the trial is beyond
    (markers swapped: ASIS and PSIS, left and right labels, lateral and medial; an axis of the
    marker set with the wrong sign): one :class:`MarkerSetError` naming the segments, the axes,
    the angle and how the marker set defines them, never mirrored moments. Frames where only
    the Z axes are beyond 90° (a label swap for a few frames) are NaN in both segments, with a
    warning naming the frames. Returns the leg (copied where changed) and the notes."""
    leg = dict(leg)
    notes: List[Note] = []
    stats = []
    for prox, dist, joint in PAIRS:
        with np.errstate(invalid="ignore"):
            cos = np.einsum("tik,tik->tk", leg[f"R_{prox}"], leg[f"R_{dist}"])  # of each axis, column by column
        ok = np.isfinite(cos).all(axis=1)
        med = np.median(cos[ok], axis=0) if ok.any() else np.ones(3)
        bad = [k for k in (2, 1, 0) if med[k] < (MIN_COS_Z if k == 2 else MIN_COS_XY)]
        stats.append((prox, dist, joint, cos, ok, med, bad))
    failed = [s for s in stats if s[6]]
    if failed:
        parts = []
        for prox, dist, joint, _cos, ok, med, bad in failed:
            apart = ", ".join(f"the {_AXIS_NAMES[k]} axes {np.degrees(np.arccos(np.clip(med[k], -1, 1))):.0f}° apart"
                              f" ({'an' if joint[0] in 'aeiou' else 'a'} {joint} keeps them within {90 if k == 2 else 150}°)"
                              for k in bad)
            parts.append(f"{prox} and {dist} frames point in opposite directions: {apart}, in the median over "
                         f"{int(ok.sum())} frames")
        segs = list(dict.fromkeys(x for f in failed for x in f[:2]))
        both = [x for x in segs if sum(x in f[:2] for f in failed) == 2]  # between two failed pairs: the one flipped
        who = (f"the {both[0]} frame is flipped or mirrored" if both else
               f"the {failed[0][0]} or the {failed[0][1]} frame is flipped or mirrored")
        raise MarkerSetError(
            f"{where}: the marker set {ms.name!r} ({ms.path}), {side} leg: {'; '.join(parts)}: {who}, and the joint "
            f"moments would be too. Check the markers that define "
            f"{'; '.join(f'the {x}: {axes_text(ms, x, side)}' for x in (both or segs))}: labels swapped (ASIS and "
            "PSIS, left and right, a lateral and a medial marker) or an axis of the marker set with the wrong sign "
            "('lateral' / 'medial', '-Z')")
    for prox, dist, _joint, cos, ok, _med, _bad in stats:
        if not ok.any():
            continue
        with np.errstate(invalid="ignore"):
            flip = ok & (cos[:, 2] < MIN_COS_Z)
        if flip.any():
            for seg in (prox, dist):
                for k in (f"R_{seg}", f"p_{seg}"):
                    leg[k] = np.array(leg[k], dtype=float, copy=True)
                    leg[k][flip] = np.nan
            notes.append(warning(
                f"marker set {ms.name!r}, {side} leg: {prox} and {dist} mediolateral (Z) axes more than 90° apart at "
                f"{int(flip.sum())} frame(s) ({frame_ranges(np.flatnonzero(flip))}; median elsewhere "
                f"{np.degrees(np.arccos(np.clip(np.median(cos[ok & ~flip, 2]), -1, 1))):.0f}°): a frame flipped there "
                f"(markers swapped for those frames?): both NaN there ({prox}: {axes_text(ms, prox, side)}; {dist}: "
                f"{axes_text(ms, dist, side)})"))
    return leg, notes


def _plain(label: str) -> str:
    return re.sub(r"[^0-9a-z]", "", label.casefold())


def trial_label(name: str, markers: Dict[str, Any]) -> Optional[str]:
    """The trial's label of the marker ``name``: itself, else the one label equal to it but for
    case (``rasi``), else the one equal but for case and separators (``R.ASI``, ``R_ASI``,
    ``R ASI``); None when there is none or several (``RAsi`` and ``R_ASI``: which?)."""
    if name in markers:
        return name
    for key in (str.casefold, _plain):
        hits = [m for m in markers if key(m) == key(name)]
        if len(hits) == 1:
            return hits[0]
        if hits:
            return None
    return None


def similar_labels(name: str, markers: Dict[str, Any], n: int = 3) -> List[str]:
    """Up to ``n`` labels of the trial close to ``name`` (``LASIS``, ``L_ASIS`` for ``LASI``;
    case and separators ignored), for the error on a missing marker."""
    import difflib

    by: Dict[str, List[str]] = {}
    for m in markers:
        by.setdefault(_plain(m), []).append(m)
    return [m for k in difflib.get_close_matches(_plain(name), list(by), n=n, cutoff=0.8) for m in by[k]][:n]


def segment_markers(ms: MarkerSet, side: str) -> Dict[str, List[str]]:
    """The names each segment's frame and origin are built from, points resolved to the
    markers (and measured names) they use, for ``side`` (the notes on missing frames)."""
    S = SIDE_LETTER[side]
    memo: Dict[str, List[str]] = {}

    def point(name: str, stack: Tuple[str, ...]) -> List[str]:
        key, sd = name, None
        if name not in ms.points and len(name) > 1 and name[0] in "RL" and "{S}" + name[1:] in ms.points:
            key, sd = "{S}" + name[1:], name[0]
        if key not in ms.points:
            return [name]
        if name in memo or name in stack:
            return memo.get(name, [])
        sub = (lambda t: t.replace("{S}", sd)) if sd else (lambda t: t)  # noqa: E731
        p = ms.points[key]
        out: List[str] = []
        for f in ("marker", "offset", "toward", "chord", "joint", "wand", "origin", "landmark", "fallback"):
            if isinstance(p.get(f), str):
                out += point(sub(p[f]), stack + (name,))
        for n in p.get("midpoint", []) if isinstance(p.get("midpoint"), list) else []:
            out += point(sub(n), stack + (name,))
        for c in ([p["cluster"]] if "landmark" in p else list(p.get("score", [])) if "score" in p else []):
            out += cluster(sub(c))
        if "regression" in p:
            out += segment("pelvis", stack + (name,)) + ["RASI", "LASI"] + (
                ["RPSI", "LPSI"] if p["regression"] == "harrington" else [])
        memo[name] = list(dict.fromkeys(out))
        return memo[name]

    def cluster(name: str) -> List[str]:
        key = name if name in ms.clusters else "{S}" + name[1:]
        return [m.replace("{S}", name[0]) if key != name else m for m in ms.clusters.get(key, [])]

    def segment(seg: str, stack: Tuple[str, ...]) -> List[str]:
        if seg in stack:
            return []
        sg = ms.segments[seg]
        sub = (lambda t: t.replace("{S}", S))  # noqa: E731
        out = point(sub(sg["origin"]), stack + (seg,))
        for f in ("primary", "secondary"):
            d = sg[f]
            if "segment" in d:
                out += segment(d["segment"], stack + (seg,))
            elif "cluster" in d:
                out += cluster(sub(d["cluster"]))
            else:
                out += point(sub(d["from"]), stack + (seg,)) + point(sub(d["to"]), stack + (seg,))
        return list(dict.fromkeys(out))

    return {seg: segment(seg, ()) for seg in SEGMENTS}


def processing_values(params: Dict[str, Any]) -> Dict[str, float]:
    """The numeric parameters of a C3D file's ``PROCESSING`` group (name → first value)."""
    g = next((v for k, v in params.items() if k.upper() == "PROCESSING" and isinstance(v, dict)), {})
    out: Dict[str, float] = {}
    for k, v in g.items():
        if isinstance(v, dict) and "value" in v:
            try:
                a = np.ravel(np.asarray(v["value"], float))
            except (TypeError, ValueError):
                continue
            if a.size:
                out[k] = float(a[0])
    return out


def nan_note(leg: Dict[str, np.ndarray], side: str, ms: MarkerSet,
             markers: Optional[Dict[str, np.ndarray]] = None) -> List[Note]:
    """A warning per segment whose frame is NaN at some frames, naming the frames and, given the
    trial's ``markers``, those of the segment (:func:`segment_markers`) missing there."""
    out = []
    uses = segment_markers(ms, side) if markers is not None else {}
    for seg in SEGMENTS:
        bad = ~np.isfinite(leg[f"R_{seg}"]).all(axis=(1, 2)) | ~np.isfinite(leg[f"p_{seg}"]).all(axis=1)
        if not bad.any():
            continue
        why = "markers missing"
        if markers is not None:
            labels = {m: trial_label(m, markers) for m in uses[seg]}
            gone = {m: int((~np.isfinite(markers[lb]).all(axis=1) & bad).sum()) for m, lb in labels.items() if lb}
            gone = {m: k for m, k in gone.items() if k}
            why = (", ".join(f"{m} missing at {k}" for m, k in gone.items()) if gone else
                   "its markers seen: a degenerate or flipped frame, or a cluster fit rejected (notes above)")
        out.append(warning(f"{side} {seg} ({ms.name}): {int(bad.sum())} frame(s) without a frame "
                           f"({frame_ranges(np.flatnonzero(bad))}): {why}"))
    return out
