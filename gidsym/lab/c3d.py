"""C3D trials (through ezc3d) → :class:`Trial` of one leg.

What is read, and how (docs/method.md §6):

* points in ``POINT:UNITS`` (mm, cm or m, any case; absent: mm) → m; a point at exactly (0, 0, 0) or with a negative
  residual is missing (NaN); subject prefixes (``"Name:RASI"``) are dropped (two points with
  data under one label then, ``"A:LASI"`` and ``"B:LASI"``, two subjects: a :class:`DataError`
  naming them, never one picked; :func:`_same_label`); labels and units
  beyond the 255 a parameter holds are read on from ``POINT:LABELS2``, ``ANALOG:LABELS2``,
  ``ANALOG:UNITS2``… (:meth:`C3DFile.param_list`);
* time: frame ``k`` is at ``(first_frame + k) / POINT:RATE`` (the events' clock; a first
  frame beyond the header's 16 bits from ``TRIAL:ACTUAL_START_FIELD``);
* force plates (``FORCE_PLATFORM``, types 1–4; ``CHANNEL``, ``CORNERS``, ``ORIGIN``,
  ``CAL_MATRIX`` also with their last dimension, the plate, left out for a single plate, as
  some writers store them; ``CORNERS`` in the point unit, a plate whose side is not 0.05–5 m
  ignored with a warning, the file refused when every plate is so, :func:`plate_size_error`):
  channels in their ``ANALOG:UNITS`` → SI (a sample NaN
  or ±inf: missing, the plate's wrench NaN over its time). The channels are ezc3d's,
  ``(stored − ANALOG:OFFSET) × SCALE × GEN_SCALE`` in integer and float files (c3d.org; checked
  by hand in tests/lab/test_c3d_lab_quirks.py). ``FORCE_PLATFORM:ZERO`` (a frame range whose
  mean some software, Visual3D, subtracts as the plates' baseline) is not applied, as ezc3d
  and BTK do not: the recording software has zeroed the plates of most files, and frames
  1–10, its usual value, hold a foot in a trial that starts in stance; an unzeroed plate
  shows as a plate loaded over the whole recording (:func:`cut_contacts`)
  (type 4: ``CAL_MATRIX`` applied to the raw channels, giving N and N × the point unit, as
  ezc3d and BTK read it), moments moved to the surface centre with the plate origin's
  depth, resampled to the kinematic rate with anti-aliasing, CoP where ``|F_z| ≥
  threshold_n``, free moment, as the ground reaction on the foot
  (:mod:`gidsym.lab.forceplate`); each contact frame is assigned to the foot standing on
  the plate (stance from the events) with the CoP under it; a foot over the plate with the CoP
  away from it and two feet on one plate are NaN, a foot in stance off the plates gets a NaN
  load ``unmeasured`` (:func:`gidsym.lab.forceplate.assign_feet`); the other leg unbuilt: its
  foot from its HEE/TOE markers, else its stance over a loaded plate makes that plate NaN
  (:func:`_other_foot_doubt`); a contact cut by the start or the end of the recording is not
  used (NaN on a foot over it, noted; :func:`cut_contacts`, ``edge_contacts=``);
* events ``EVENT:CONTEXTS`` + ``LABELS`` (``"Right Foot Strike"``) at ``EVENT:TIMES``
  (minutes × 60 + seconds; dimensions ``[2, N]`` or ``[2N]``, pairs one after the other),
  put on the frames' clock when they are not on it (relative to the first frame, or an offset
  the plates' contact onsets give; else the events outside the trial are dropped), noted
  (:func:`gidsym.lab.events.align_events`); a side whose foot strikes and offs do not
  alternate (only the strikes marked, say) has its stance judged from its heel/toe markers, as
  a side without events, with a warning (:func:`gidsym.lab.events.stance_mask`);
* body mass (kg) and height (``PROCESSING:Bodymass``, ``PROCESSING:Height``, or
  ``SUBJECTS:WEIGHT``/``HEIGHT``; a height above 3 is taken as mm);
* the vertical: opposite to the plates' normals (their z axes point into the floor), else Z;
  a ``gravity=`` given more than 45° from the plates' downward normal (a sign or axis slip)
  or above 100 m/s² (mm/s²) is refused, one of another magnitude than the Earth's warned
  (:func:`gravity_against_plates`).

Segment frames, ``frames=``:

* ``"axis-points"`` (default): the origin/anterior/lateral/proximal points that Vicon Plug-in
  Gait and pyCGM2 store (``PELO PELA PELL PELP``, ``RFEO``…, ``RTIO``…, ``RFOO``…), mapped to
  ISB axes by :data:`gidsym.lab.frames.AXIS_POINT_CONVENTIONS`. Those models put each
  segment's origin at its DISTAL joint centre (femur at the knee, tibia at the ankle), so the
  ISB proximal points are: foot ← tibia origin (ankle JC), shank ← femur origin (knee JC),
  thigh ← the hip JC point ``RHJC`` if stored, else the femur's proximal axis point ``RFEP``
  (it lies at the hip JC: the femur's axes have the femur's length; on ``walk.c3d`` the point
  is fixed in the pelvis frame to 10⁻¹² m, and the pelvis origin is the mid-point of both).
* ``"markers"``: Plug-in Gait markers (``ASI PSI KNE ANK HEE TOE``), knee and ankle joint
  centres given as points (``RKJC``, ``RAJC``), hip joint centres by the Harrington et al.
  (2007) regression on pelvis width and depth (:func:`gidsym.lab.frames.lower_limb_from_markers`).
* a marker set: ``"plug-in-gait"`` (CGM1.0 rebuilt from markers and ``PROCESSING``), ``"isb"``
  or a ``FILE.toml`` (:mod:`gidsym.lab.markerset`, docs/method.md §10); ``static=`` also
  calibrates its clusters.
"""

from __future__ import annotations

import copy
from collections import OrderedDict
from dataclasses import replace
from pathlib import Path
from typing import Any, Dict, List, Sequence, Tuple, Union

import numpy as np

from ..errors import DataError, InputError
from .arrays import finite_runs
from .events import align_events, events_alternate, stance_mask
from .forceplate import (DEFAULT_THRESHOLD_N, Assignment, Foot, Plate, PlateData, PlateGeometryError, assign_feet, channel_units,
                         frame_list, grounded, known_unit, on_plate, parse_plate_units,
                         plate_channels, process_plate, unit_alias)
from .frames import frame_from_axis_points, lower_limb_from_markers
from .markerset import MarkerSet, build_leg, load_markerset, nan_note, presets, processing_values
from .notes import Note, info, warning
from .plausibility import MAX_PIECE_FRACTION, MAX_SPEED, implausible_samples
from .trial import BODY_MASS_KG, HEIGHT_M, IGNORED_SUBJECT, Load, Trial, real_number

_LENGTH = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}
SIDES = {"right": "R", "left": "L"}
FRAMES = ("axis-points", "markers")


#: How many parsed C3D files :class:`C3DFile` keeps for the next read of the same file
#: (a trial read again, its static trial, both legs): ezc3d's parse is most of a read.
CACHE_SIZE = 4
#: ... and at most this many bytes in all (the files' bytes, kept to compare, and their arrays):
#: a file larger than that is not kept.
CACHE_BYTES = 256 * 2 ** 20
_CACHE: "OrderedDict[str, Tuple[bytes, Dict[str, Any], int]]" = OrderedDict()


def clear_cache() -> None:
    """Forget the parsed C3D files :class:`C3DFile` keeps (:data:`CACHE_SIZE`)."""
    _CACHE.clear()


def _own_dicts(state: Dict[str, Any]) -> Dict[str, Any]:
    """A parse's attributes with dicts of their own (``points`` copied, ``params`` deep-copied):
    a reading that adds a point or changes a parameter leaves the kept parse alone; the arrays
    stay shared (read-only)."""
    return {**state, "points": dict(state["points"]), "params": copy.deepcopy(state["params"])}


class C3DFile:
    """The parts of a C3D file the trial needs, validated, in SI.

    The parse is kept for the next :class:`C3DFile` of the same path while the file holds
    the same bytes (compared in full, so an edited file is parsed again; a file replaced while
    ezc3d parses it is not kept), the last
    :data:`CACHE_SIZE` files within :data:`CACHE_BYTES` (:func:`clear_cache`). The arrays (``points``, ``analogs``) are
    then shared between the readings and read-only: copy one before changing it."""

    def __init__(self, path: Union[str, Path]) -> None:
        self.path = Path(path)
        self.plate_notes: List[Note] = []  # filled by plates()
        if not self.path.is_file():
            raise DataError(f"{self.path}: no such file")
        raw = self.path.read_bytes()
        key = str(self.path.resolve())
        hit = _CACHE.get(key)
        if hit is not None and hit[0] == raw:
            _CACHE.move_to_end(key)
            self.__dict__.update(_own_dicts(hit[1]))
            return
        check_size(self.path)
        self._parse()
        self._plate_cache: Dict[Tuple[float, str | None, float | None], Tuple[List[PlateData], List[Note]]] = {}
        for a in [*self.points.values(), self.analogs]:
            a.setflags(write=False)
        size = len(raw) + self.analogs.nbytes + sum(a.nbytes for a in self.points.values())
        _CACHE.pop(key, None)
        if size <= CACHE_BYTES and self.path.read_bytes() == raw:  # not replaced while ezc3d parsed it
            _CACHE[key] = (raw, _own_dicts({k: v for k, v in self.__dict__.items() if k not in ("path", "plate_notes")}),
                           size)
        while len(_CACHE) > CACHE_SIZE or sum(e[2] for e in _CACHE.values()) > CACHE_BYTES:
            _CACHE.popitem(last=False)

    def _parse(self) -> None:
        """Read the file with ezc3d (:meth:`__init__` checked its size)."""
        import ezc3d

        try:
            c = ezc3d.c3d(str(self.path))
        except Exception as e:  # ezc3d raises OSError/RuntimeError on damaged headers
            raise DataError(f"{self.path}: cannot read as C3D ({type(e).__name__}: {e})") from None
        P = c["parameters"]
        self.params: Dict[str, Any] = {g: P[g] for g in P}  # plain dicts: nothing tied to ezc3d's objects
        h = c["header"]["points"]
        expected = int(h["last_frame"]) - int(h["first_frame"]) + 1
        # C3D stores 16-bit integers × a float32 scale or float32 values: rounded to float32 (what
        # a real file holds), every encoding of one trial gives the same numbers
        pts = np.asarray(c["data"]["points"], float).astype(np.float32).astype(float)
        if pts.shape[2] != expected:
            raise DataError(f"{self.path}: truncated or damaged: the header announces {expected} frames, "
                            f"the file holds {pts.shape[2]}")
        self.T = expected
        self.rate = float(self.param("POINT", "RATE", [c["header"]["points"]["frame_rate"]])[0])
        if not self.rate > 0:
            raise DataError(f"{self.path}: POINT:RATE {self.rate}: expected a positive frame rate")
        self.t0 = self._first_frame(int(h["first_frame"])) / self.rate
        units = str(self.param("POINT", "UNITS", ["mm"])[0]).strip()
        if units.lower() not in _LENGTH:  # "MM", "Mm": mm
            raise DataError(f"{self.path}: POINT:UNITS {units!r}: expected one of {sorted(_LENGTH)}")
        self.scale = _LENGTH[units.lower()]
        full = [str(s).strip() for s in self.param_list("POINT", "LABELS", [])][: pts.shape[1]]
        labels = [s.split(":")[-1].strip() for s in full]
        xyz = pts[:3] * self.scale
        if pts.shape[0] > 3:
            xyz[:, pts[3] < 0] = np.nan
        zero = np.all(pts[:3] == 0, axis=0)
        xyz[:, zero] = np.nan
        self.points: Dict[str, np.ndarray] = {}
        for lab, idx in _same_label(labels, full, xyz, self.path).items():
            self.points[lab] = xyz[:, idx, :].T
        # samples no body point reaches (a jump faster than MAX_SPEED) are missing, before any
        # filter spreads them (gidsym.lab.plausibility); only positions: POINT:ANGLES, FORCES,
        # MOMENTS, POWERS, SCALARS, REACTIONS name the quantities a system stores as points
        others = {str(v).split(":")[-1].strip() for g in ("ANGLES", "FORCES", "MOMENTS", "POWERS", "SCALARS", "REACTIONS")
                  for v in np.ravel(self.param("POINT", g, []))}
        positions = {k: v for k, v in self.points.items() if k not in others}
        self.implausible, self.erratic, self.fast_steps = implausible_samples(positions, self.rate)
        for k, frames in self.implausible.items():
            self.points[k] = self.points[k].copy()
            self.points[k][frames] = np.nan
        an = np.asarray(c["data"]["analogs"], float).astype(np.float32).astype(float)
        self.analogs = an[0] if an.ndim == 3 else np.zeros((0, 0))
        self.analogs[~np.isfinite(self.analogs)] = np.nan  # ±inf (a saturated or corrupt sample): missing, as NaN
        self.analog_rate = float(self.param("ANALOG", "RATE", [0.0])[0])
        if self.analogs.size and self.analogs.shape[1] != round(self.T * self.analog_rate / self.rate):
            raise DataError(f"{self.path}: truncated or damaged: {self.analogs.shape[1]} analog samples at "
                            f"{self.analog_rate:g} Hz for {self.T} frames at {self.rate:g} Hz")

    def _first_frame(self, header_first: int) -> int:
        """The first frame's number (0-based): the header's, a 16-bit word (ezc3d gives it
        0-based); a later first frame is kept as two 16-bit words (low, high; 1-based) in
        ``TRIAL:ACTUAL_START_FIELD`` (Vicon; c3d.org "The C3D frame count"), read as unsigned,
        and taken where the header word is at its largest (65535) or holds it modulo 65536."""
        v = np.ravel(self.param("TRIAL", "ACTUAL_START_FIELD", []))
        if len(v) < 2:
            return header_first
        start = (int(v[0]) & 0xFFFF) | (int(v[1]) & 0xFFFF) << 16
        # the field (1-based) past the header's 16 bits, where the header saturates (65535) or
        # holds it modulo 65536 (as some writers do); else the header's own
        if start > 65535 and (header_first == 65534 or (header_first + 1) % 65536 == start % 65536):
            return start - 1
        return header_first

    def param(self, group: str, name: str, default: Any = None) -> Any:
        """The value of parameter ``group:name``, else ``default`` (absent or empty)."""
        g = self.params.get(group)
        if not isinstance(g, dict) or name not in g:
            return default
        v = g[name]["value"]
        return v if len(np.atleast_1d(v)) else default

    def param_list(self, group: str, name: str, default: Any = None) -> Any:
        """A list parameter with its continuations: ``group:name`` then ``name2``, ``name3``…
        (a parameter holds at most 255 strings, so a file with more points or analog channels
        puts the next ones in ``POINT:LABELS2``, ``ANALOG:UNITS2``…, as the C3D format
        specifies and Vicon writes), else ``default``."""
        first = self.param(group, name)
        if first is None:
            return default
        out = list(first)
        k = 2
        while isinstance(self.params.get(group), dict) and f"{name}{k}" in self.params[group]:
            out += list(self.param(group, f"{name}{k}", []))
            k += 1
        return out

    # -- subject, events --------------------------------------------------------------------------
    def _subject_value(self, keys: Tuple[Tuple[str, str], ...]) -> Tuple[float, str] | None:
        for g, k in keys:
            grp = next((v for n, v in self.params.items() if n.upper() == g and isinstance(v, dict)), None)
            name = next((n for n in (grp or {}) if n.upper() == k.upper()), None)
            if name is None:
                continue
            v = self.param(next(n for n in self.params if n.upper() == g), name)
            try:
                x = float(np.ravel(v)[0]) if v is not None else np.nan
            except (TypeError, ValueError):
                continue
            if np.isfinite(x) and x > 0:
                return x, f"{g}:{name}"
        return None

    def body_mass_source(self) -> Tuple[float, str] | None:
        """(kg, ``"GROUP:NAME"``) from ``PROCESSING:Bodymass``, ``SUBJECTS:WEIGHT`` or
        ``SUBJECT:WEIGHT`` (names matched case-insensitively), else None."""
        return self._subject_value((("PROCESSING", "Bodymass"), ("SUBJECTS", "WEIGHT"), ("SUBJECT", "WEIGHT"),
                                    ("SUBJECT", "MASS")))

    def height_source(self) -> Tuple[float, str] | None:
        """(m, ``"GROUP:NAME"``) from ``PROCESSING:Height``, ``SUBJECTS:HEIGHT`` or
        ``SUBJECT:HEIGHT``; a value above 3 is taken as mm."""
        v = self._subject_value((("PROCESSING", "Height"), ("SUBJECTS", "HEIGHT"), ("SUBJECT", "HEIGHT")))
        return None if v is None else (v[0] / 1000 if v[0] > 3 else v[0], v[1])

    def body_mass(self) -> float | None:
        v = self.body_mass_source()
        return None if v is None else v[0]

    def height(self) -> float | None:
        v = self.height_source()
        return None if v is None else v[0]

    def events(self) -> Dict[str, List[float]]:
        """Label → sorted times (s) as the file stores them (``EVENT:TIMES`` (minutes, seconds)
        pairs: dimensions ``[2, N]``, or ``[2N]`` with the pairs one after the other, as some
        systems write it; ``[N]``: seconds only). Not yet on the frames' clock: see
        :func:`gidsym.lab.events.align_events`."""
        labels = self.param("EVENT", "LABELS", [])
        contexts = self.param("EVENT", "CONTEXTS", [""] * len(labels))
        times = self.param("EVENT", "TIMES")
        out: Dict[str, List[float]] = {}
        if times is None or not len(labels):
            return out
        n = len(labels)
        t = np.asarray(times, float)
        if t.ndim == 2 and t.shape[0] == 2 and t.shape[1] >= n:
            sec = t[0, :n] * 60 + t[1, :n]
        elif t.ndim == 1 and t.size >= 2 * n:  # [2N]: (minutes, seconds) of event 1, then of event 2...
            sec = t[0:2 * n:2] * 60 + t[1:2 * n:2]
        elif t.ndim == 1 and t.size == n:
            sec = t.copy()
        else:
            raise DataError(f"{self.path}: EVENT:TIMES of shape {list(t.shape)} for {n} EVENT:LABELS: expected "
                            f"a (minutes, seconds) pair per event ([2, {n}] or [{2 * n}])")
        for k, lab in enumerate(labels):
            key = f"{str(contexts[k]).strip() if k < len(contexts) else ''} {str(lab).strip()}".strip()
            out.setdefault(key, []).append(float(sec[k]))
        return {k: sorted(v) for k, v in out.items()}

    # -- plates --------------------------------------------------------------------------------------
    @property
    def n_plates(self) -> int:
        """``FORCE_PLATFORM:USED``: the number of plates the file describes."""
        return int(np.ravel(self.param("FORCE_PLATFORM", "USED", [0]))[0])

    def plates(self) -> List[Plate]:
        """The plates of ``FORCE_PLATFORM`` (``Plate.index`` = its number in the file); a plate
        whose CORNERS are not a rectangle is left out, with a warning in ``plate_notes``."""
        self.plate_notes = []
        used = self.n_plates
        if used == 0:
            return []
        types = np.ravel(self.param("FORCE_PLATFORM", "TYPE", []))
        corners = np.asarray(self.param("FORCE_PLATFORM", "CORNERS", []), float)
        origin = np.asarray(self.param("FORCE_PLATFORM", "ORIGIN", []), float)
        cal = self.param("FORCE_PLATFORM", "CAL_MATRIX")
        if len(types) < used or corners.size < 12 * used or origin.size < 3 * used:
            raise DataError(f"{self.path}: FORCE_PLATFORM: USED = {used} but TYPE, CORNERS or ORIGIN "
                            "describe fewer plates")
        corners = corners.reshape(3, 4, -1, order="F") if corners.ndim != 3 else corners
        origin = origin.reshape(3, -1, order="F") if origin.ndim != 2 else origin
        out = []
        sized = [plate_size_error(self, k + 1, corners[:, :, k].T * self.scale) for k in range(used)]
        if used and all(sized):  # every plate: the corners are in another unit than the points
            raise DataError(sized[0])
        for k in range(used):
            if sized[k]:  # this plate only (a handrail or load cell stored as a plate?): ignored
                self.plate_notes.append(warning(f"{sized[k]}: the plate is ignored (a foot on it has an unknown load, NaN)"))
                continue
            C = None
            if int(types[k]) == 4:
                calm = np.asarray(cal, float) if cal is not None else np.zeros(0)
                if calm.ndim < 3 and calm.size and calm.size % 36 == 0:  # [6, 6] for one plate, or flat
                    calm = calm.reshape(6, 6, -1, order="F")
                if calm.ndim != 3 or calm.shape[2] <= k:
                    raise DataError(f"{self.path}: force plate {k + 1} is type 4 but FORCE_PLATFORM:CAL_MATRIX "
                                    f"holds no 6 × 6 matrix for it (shape {calm.shape})")
                C = calm[:, :, k]
            try:
                out.append(Plate(k + 1, int(types[k]), corners[:, :, k].T * self.scale,
                                 origin[:, k] * self.scale, C, moment_scale=self.scale))
            except PlateGeometryError as e:  # its frame and CoP would be wrong: its foot's load unknown
                self.plate_notes.append(warning(f"{e}: the plate is ignored (a foot on it has an unknown load, NaN)"))
        return out

    def plate_data(self, threshold_n: float, plate_units: str | None = None,
                   body_mass: float | None = None) -> List[PlateData]:
        """Each plate's wrench at the kinematic rate. Channel units from ``ANALOG:UNITS``
        (aliases such as ``nt``, ``ntmm`` read as N, N·mm, noted); labels that are no unit
        of their kind (``V`` on every channel while ``ANALOG:SCALE`` gives N and N·mm):
        decided from the magnitudes, the channels taken as N and N × the point unit (what
        ``ANALOG:SCALE`` gives in a C3D file) when the plate's peak vertical force is that
        of a person standing or walking (0.2–4 × the body weight ``body_mass`` g; 50–5000 N
        without a mass), noted; otherwise a :class:`DataError`. ``plate_units`` (``"N"``,
        ``"N,Nmm"``…, :func:`gidsym.lab.forceplate.parse_plate_units`) overrides the labels.

        Computed once per file content and arguments (the file's parse is kept,
        :class:`C3DFile`); each call returns its own copies."""
        key = (float(threshold_n), plate_units, None if body_mass is None else float(body_mass))
        got = self._plate_cache.get(key)
        if got is None:
            data = self._plate_data(threshold_n, plate_units, body_mass)
            got = self._plate_cache[key] = (data, list(self.plate_notes))
        data, self.plate_notes = copy.deepcopy(got)
        return data

    def _plate_data(self, threshold_n: float, plate_units: str | None, body_mass: float | None) -> List[PlateData]:
        """:meth:`plate_data`, computed."""
        plates = self.plates()
        if not plates:
            return []
        if not self.analog_rate > 0 or self.analogs.size == 0:
            raise DataError(f"{self.path}: FORCE_PLATFORM describes {len(plates)} plate(s) but the file has no analog data")
        chan = np.asarray(self.param("FORCE_PLATFORM", "CHANNEL", []), int)
        if chan.ndim == 1 and chan.size and chan.size % self.n_plates == 0:
            chan = chan.reshape(-1, self.n_plates, order="F")  # [6] for one plate (or flat): the 2-D array's columns
        labels = list(self.param_list("ANALOG", "LABELS", []))
        units = list(self.param_list("ANALOG", "UNITS", [""] * len(labels)))
        override = parse_plate_units(plate_units, self.scale) if plate_units else None
        out = []
        judge: List[Tuple[PlateData, List[str]]] = []
        for pl in plates:
            nums = [int(c) for c in chan[:, pl.index - 1]] if chan.ndim == 2 and chan.shape[1] >= pl.index else []
            cu = channel_units(nums, units, pl.type) if pl.type != 4 and len(nums) >= 1 else []
            odd = sorted({u for k, u in cu if not known_unit(u, k)})
            aliased = {u: unit_alias(u, k) for k, u in cu if unit_alias(u, k)}
            notes: List[Note] = []
            assume = override
            if override is not None:
                notes.append(info(f"force plate {pl.index}: channel units {sorted({u for _, u in cu})} overridden: "
                                  f"plate_units {plate_units!r}"))
            elif odd:
                assume = {"force": 1.0, "moment": self.scale, "length": self.scale}
            ch = plate_channels(pl.index, nums, self.analogs, labels, units, self.scale, pl.type, assume)
            d = process_plate(pl, ch, self.analog_rate, self.rate, self.T, threshold_n)
            if override is None and odd:
                judge.append((d, odd))
            elif override is None and aliased:
                notes.append(info(f"force plate {pl.index}: channel unit labels "
                                  f"{', '.join(f'{a!r} read as {b}' for a, b in aliased.items())}"))
            d.notes[:0] = notes
            out.append(d)
        if judge:
            self._judge_units(judge, body_mass)
        for d in out:
            check_peak_force(d, body_mass)
        return out

    def _judge_units(self, judge: List[Tuple[PlateData, List[str]]], body_mass: float | None) -> None:
        """The evidence for reading plates whose unit labels are not units as N and N × the
        point unit (:meth:`plate_data`): the largest peak vertical force among them must be
        that of a person (a note on each plate); else a :class:`DataError`."""
        peaks = []
        for d, _ in judge:
            fz = np.abs(d.F @ -d.plate.frame[:, 2])
            peaks.append(float(np.nanmax(fz)) if np.isfinite(fz).any() else 0.0)
        peak = max(peaks)
        unit = {1.0: "N·m", 1e-2: "N·cm", 1e-3: "N·mm"}.get(self.scale, "N × the point unit")
        odd = sorted({u for _, o in judge for u in o})
        which = ", ".join(str(d.plate.index) for d, _ in judge)
        what = f"force plate(s) {which}: channel unit label(s) {odd} are not force/moment units"
        if body_mass:
            w = body_mass * 9.81
            lo, hi, ref = 0.2 * w, 4.0 * w, f"{peak / w:.2g} × the body weight ({body_mass:g} kg)"
        else:
            lo, hi, ref = 50.0, 5000.0, "no body mass to compare with"
        if not lo <= peak <= hi:
            raise DataError(f"{self.path}: {what}, and read as N and {unit} (ANALOG:SCALE) the largest peak "
                            f"vertical force is {peak:.4g} N ({ref}), expected {lo:.0f}–{hi:.0f} N: give the "
                            "units (read_c3d(..., plate_units='N,Nmm'), gidsym run --plate-units N,Nmm)")
        for (d, o), pk in zip(judge, peaks):
            d.notes.insert(0, info(
                f"force plate {d.plate.index}: channel unit label(s) {o} are not force/moment units; ANALOG:SCALE "
                f"gives a peak vertical force of {pk:.0f} N (largest of the plates so labelled {peak:.0f} N, {ref}): "
                f"taken as N and {unit} (the C3D convention); override with plate_units= (gidsym run --plate-units)"))


#: A plate's peak vertical force above this many body weights (or :data:`MAX_FORCE_N`
#: without a body mass) is no person's: a warning names the plate (running peaks at ~3).
MAX_BODY_WEIGHTS = 5.0
MAX_FORCE_N = 10000.0


def check_peak_force(d: PlateData, body_mass: float | None) -> None:
    """A warning on the plate ``d`` when its peak vertical force is beyond a person's
    (:data:`MAX_BODY_WEIGHTS` × the body weight, else :data:`MAX_FORCE_N`): wrong channel
    units or scale, a wrong body mass, or something else on the plate."""
    with np.errstate(invalid="ignore"):
        fz = np.abs(d.F @ -d.plate.frame[:, 2])
    if not np.isfinite(fz).any():
        return
    peak = float(np.nanmax(fz))
    k = int(np.nanargmax(fz))
    if body_mass:
        limit, ref = MAX_BODY_WEIGHTS * body_mass * 9.81, f"{peak / (body_mass * 9.81):.3g} × the body weight ({body_mass:g} kg)"
        lim_txt = f"{MAX_BODY_WEIGHTS:g} body weights"
    else:
        limit, ref, lim_txt = MAX_FORCE_N, "no body mass to compare with", f"{MAX_FORCE_N:g} N"
    if peak > limit:
        d.notes.append(warning(f"force plate {d.plate.index}: peak vertical force {peak:.4g} N at frame {k} ({ref}), "
                               f"more than {lim_txt}: check the channel units and scale (ANALOG:SCALE, "
                               "--plate-units) and the body mass"))


#: Frames added before and after each stance phase when looking for stance frames off the
#: plates (gait events and plate thresholds differ by a frame or two).
STANCE_SLACK = 2


def _over_plate(plate: Plate, foot: Foot, up: np.ndarray, rate: float, stance: np.ndarray | None) -> np.ndarray:
    """(T,) the foot's heel or toe standing on the plate (:func:`gidsym.lab.forceplate.on_plate`)."""
    return on_plate(plate, foot.heel, up, rate, stance) | on_plate(plate, foot.toe, up, rate, stance)


def _dilate(mask: np.ndarray, k: int) -> np.ndarray:
    """(T,) ``mask`` grown by ``k`` frames on each side of each True run."""
    out = mask.copy()
    for s in range(1, k + 1):
        out[s:] |= mask[:-s]
        out[:-s] |= mask[s:]
    return out


#: The processor-type byte of the parameter section (its 4th byte) → the format's name.
PROCESSORS = {84: "Intel (PC)", 85: "DEC (VAX)", 86: "SGI/MIPS (big-endian)"}


def dec_float(b: bytes) -> float:
    """A DEC (VAX) F-floating number from its 4 stored bytes: the two 16-bit words are
    little-endian, the first word holds the sign (bit 15, i.e. the SECOND byte's top bit), the
    exponent and the high fraction; as IEEE bits (first word high) it reads 4 times too large."""
    import struct

    w0, w1 = struct.unpack("<2H", b)
    return struct.unpack(">f", struct.pack(">2H", w0, w1))[0] / 4.0 if w0 else 0.0


def c3d_format(path: Path) -> int:
    """The processor-type byte of a C3D file's parameter section (84 Intel, 85 DEC, 86
    SGI/MIPS); a file ezc3d cannot read (SGI/MIPS, or an unknown byte) raises one
    :class:`DataError` naming the format."""
    size = path.stat().st_size
    with path.open("rb") as fh:
        raw = fh.read(512) if size >= 512 else b""
    if len(raw) < 512 or raw[1] != 0x50:
        raise DataError(f"{path}: not a C3D file (no C3D header: {size} bytes, key byte "
                        f"{raw[1] if len(raw) > 1 else None!r}, expected 80)")
    with path.open("rb") as fh:
        fh.seek((raw[0] - 1) * 512 + 3)
        b = fh.read(1)
    proc = b[0] if b else -1
    if proc == 86:
        raise DataError(f"{path}: SGI/MIPS (big-endian) C3D file (parameter section processor type 86): "
                        "not supported (ezc3d reads Intel and DEC files only); convert it to the Intel "
                        "format with the recording software, Mokka or BTK")
    if proc not in PROCESSORS:
        raise DataError(f"{path}: truncated or damaged: processor type {proc} in the parameter section, expected "
                        f"{', '.join(f'{k} {v}' for k, v in PROCESSORS.items())}")
    return proc


def check_size(path: Path) -> None:
    """Refuse a truncated file from its own header (ezc3d reads what is there and shrinks its
    frame count to match): the data section starts at block ``DATA_START`` and holds, per frame,
    ``points × 4`` and ``analog values`` numbers of 2 (integer: scale factor ≥ 0) or 4 (float:
    scale factor < 0) bytes. The scale factor is a float in the processor's format (DEC: sign
    in the second byte, :func:`dec_float`)."""
    import struct

    proc = c3d_format(path)
    with path.open("rb") as fh:
        raw = fh.read(512)
    size = path.stat().st_size
    n_points, n_analog, first, last = struct.unpack("<4H", raw[2:10])
    scale = dec_float(raw[12:16]) if proc == 85 else struct.unpack("<f", raw[12:16])[0]
    data_start = struct.unpack("<H", raw[16:18])[0]
    frames = last - first + 1
    width = 4 if scale < 0 else 2
    need = (data_start - 1) * 512 + frames * (n_points * 4 + n_analog) * width
    if last >= first and size < need:
        have = (size - (data_start - 1) * 512) // max((n_points * 4 + n_analog) * width, 1)
        raise DataError(f"{path}: truncated or damaged: the header announces {frames} frames "
                        f"({need} bytes), the file has {size} bytes ({max(have, 0)} whole frames)")


def _same_label(labels: List[str], full: List[str], xyz: np.ndarray, path: Path) -> Dict[str, int]:
    """Label (subject prefix dropped) → the index of its point in ``xyz`` (3, n, T). A label
    several points share is the one of them that has data (the others never seen); two with
    data (``"A:LASI"`` and ``"B:LASI"``: two subjects in the capture, or a label given twice)
    are a :class:`DataError` naming them: which one is the trial's is unknown, and taking
    either would build a leg from another subject's markers."""
    where: Dict[str, List[int]] = {}
    for i, lab in enumerate(labels):
        where.setdefault(lab, []).append(i)
    out: Dict[str, int] = {}
    clash: Dict[str, List[int]] = {}
    for lab, idx in where.items():
        seen = [i for i in idx if np.isfinite(xyz[:, i, :]).any()]
        if len(seen) > 1 and lab:  # blank labels (no marker set reads them) never clash
            clash[lab] = seen
        out[lab] = seen[0] if seen else idx[0]
    if clash:
        prefixes = sorted({full[i].rsplit(":", 1)[0] for v in clash.values() for i in v if ":" in full[i]})
        named = "; ".join(f"{lab!r} is {' and '.join(repr(full[i]) for i in v)}" for lab, v in list(clash.items())[:4])
        more = f" (and {len(clash) - 4} more)" if len(clash) > 4 else ""
        why = (f"the file holds the points of {len(prefixes)} subjects ({', '.join(prefixes)}), gidsym reads one: "
               "export the trial with one subject's points, or remove the other's labels"
               if len(prefixes) > 1 else "which of them is the marker is unknown: rename or remove the others")
        raise DataError(f"{path}: POINT:LABELS: {len(clash)} label(s) name several points with data once the "
                        f"subject prefixes are dropped: {named}{more}: {why}")
    return out


#: The sides (m) a force plate's working surface has (a 0.05 m load cell to a 5 m walkway or
#: treadmill): outside, its CORNERS are in another unit than the points.
PLATE_SIDES = (0.05, 5.0)


def plate_size_error(f: C3DFile, index: int, corners: np.ndarray) -> str:
    """Why plate ``index``'s ``FORCE_PLATFORM:CORNERS`` (4, 3, m, read in ``POINT:UNITS`` as the
    format says) span no plate (its longest side outside :data:`PLATE_SIDES`; corners in metres
    in a millimetre file make a plate of half a millimetre, on which no foot ever stands),
    naming the plate, its size and the unit the corners look like; "" when they do. The caller
    ignores such a plate with a warning, and refuses the file when every plate is so."""
    c = np.asarray(corners, float)
    if c.shape != (4, 3) or not np.all(np.isfinite(c)):
        return ""  # Plate() names it
    side = float(max(np.linalg.norm(c[j] - c[j - 1]) for j in range(4)))
    lo, hi = PLATE_SIDES
    if side == 0 or lo <= side <= hi:
        return ""
    units = str(f.param("POINT", "UNITS", ["mm"])[0]).strip()
    fits = [u for u, s in _LENGTH.items() if lo <= side / f.scale * s <= hi]
    return (f"{f.path}: force plate {index}: FORCE_PLATFORM:CORNERS make a plate {side:.4g} m long with "
            f"POINT:UNITS {units!r} (the corners' unit): expected {lo:g}–{hi:g} m; the corners look like "
            f"{' or '.join(fits) or 'no length unit'}: fix FORCE_PLATFORM:CORNERS or POINT:UNITS in the file")


def _need(f: C3DFile, names: List[str], what: str) -> Dict[str, np.ndarray]:
    missing = [n for n in names if n not in f.points]
    if missing:
        raise DataError(f"{f.path}: {what} needs the point(s) {missing}, not in the file "
                        f"(it has {len(f.points)} points: {', '.join(list(f.points)[:12])}…)")
    return {n: f.points[n] for n in names}


def _leg_axis_points(f: C3DFile, s: str) -> Dict[str, np.ndarray]:
    seg = {"pelvis": "PEL", "thigh": f"{s}FE", "shank": f"{s}TI", "foot": f"{s}FO"}
    names = [seg[k] + a for k in seg for a in "OALP"]
    pts = _need(f, names, "frames='axis-points'")
    R = {k: frame_from_axis_points({a: pts[seg[k] + a] for a in "OALP"}, kind="foot" if k == "foot" else "default")
         for k in seg}
    hjc = f.points.get(f"{s}HJC", pts[f"{s}FEP"])
    return {"R_foot": R["foot"], "R_shank": R["shank"], "R_thigh": R["thigh"], "R_pelvis": R["pelvis"],
            "p_foot": pts[f"{s}TIO"], "p_shank": pts[f"{s}FEO"], "p_thigh": hjc, "p_pelvis": pts["PELO"]}


def _leg_markers(f: C3DFile, s: str, side: str) -> Dict[str, np.ndarray]:
    names = ["RASI", "LASI", "RPSI", "LPSI", f"{s}KNE", f"{s}ANK", f"{s}HEE", f"{s}TOE", f"{s}KJC", f"{s}AJC"]
    m = _need(f, names, "frames='markers'")
    out = lower_limb_from_markers(m, side, m[f"{s}KJC"], m[f"{s}AJC"])
    return {"R_foot": out["R_foot"], "R_shank": out["R_shank"], "R_thigh": out["R_thigh"],
            "R_pelvis": out["R_pelvis"], "p_foot": m[f"{s}AJC"], "p_shank": m[f"{s}KJC"], "p_thigh": out["hjc"],
            "p_pelvis": (m["RASI"] + m["LASI"]) / 2}


def _markerset(frames: str) -> MarkerSet:
    """``frames=`` naming a marker set (:func:`gidsym.lab.markerset.load_markerset`)."""
    if not (str(frames).lower().endswith(".toml") or frames in presets()):
        raise DataError(f"frames {frames!r}: expected one of {FRAMES + tuple(presets())} or a marker-set FILE.toml")
    return load_markerset(frames)


def _leg_markerset(f: C3DFile, ms: MarkerSet, side: str, measurements: Dict[str, float] | None,
                   notes: List[Note], static: Union[str, Path, None] = None) -> Dict[str, np.ndarray]:
    """One leg's frames from a marker set (:func:`gidsym.lab.markerset.build_leg`), its notes added to ``notes``."""
    st = C3DFile(static).points if static is not None and ms.clusters else None
    leg, extra = build_leg(ms, f.points, processing_values(f.params), side, f.T, measurements, where=str(f.path), static=st)
    notes += extra + nan_note(leg, side, ms, f.points)
    return leg


def trial_events(f: C3DFile, data: List[PlateData]) -> Tuple[Dict[str, List[float]], List[Note]]:
    """The file's events on the frames' clock (:func:`gidsym.lab.events.align_events`, with
    the plates' contact onsets as evidence) and the notes saying what was done."""
    onsets = [f.t0 + a / f.rate for d in data for a, _ in finite_runs(d.contact) if a > 0]
    ev, infos, warns = align_events(f.events(), f.t0, f.t0 + (f.T - 1) / f.rate, f.rate, onsets)
    return ev, [info(t) for t in infos] + [warning(t) for t in warns]


def _foot(f: C3DFile, s: str, side: str, leg: Dict[str, np.ndarray], events: Dict[str, List[float]]) -> Foot:
    """A foot for the plate assignment: the HEE and TOE markers (else the ankle joint centre and
    0.2 m ahead of it along the foot's X axis), stance from the events when the file has them."""
    ankle = leg["p_foot"]
    heel = f.points.get(f"{s}HEE", ankle)
    toe = f.points.get(f"{s}TOE", ankle + 0.2 * leg["R_foot"][:, :, 0])
    stance = stance_mask(events, side, f.t0 + np.arange(f.T) / f.rate, margin=0)
    return Foot(heel, toe, stance)


#: Shank and thigh lengths (m) a person's leg has: outside, the point unit is wrong.
LEG_LENGTHS = (0.15, 0.8)


def check_lengths(f: C3DFile, leg: Dict[str, np.ndarray], side: str) -> None:
    """The shank (knee to ankle) and thigh (hip to knee) lengths must be a person's
    (:data:`LEG_LENGTHS`): a ``POINT:UNITS`` that does not match the data (``m`` over
    millimetres gives a 387 m shank) is one :class:`DataError` naming the unit to expect."""
    units = str(f.param("POINT", "UNITS", ["mm"])[0]).strip()
    for seg, a, b in (("shank", "p_shank", "p_foot"), ("thigh", "p_thigh", "p_shank")):
        with np.errstate(invalid="ignore"):
            d = np.linalg.norm(leg[a] - leg[b], axis=1)
        if not np.isfinite(d).any():
            continue
        L = float(np.nanmedian(d))
        lo, hi = LEG_LENGTHS
        if not lo <= L <= hi:
            fits = [u for u, s in _LENGTH.items() if lo <= L / f.scale * s <= hi]
            raise DataError(f"{f.path}: {side} {seg} {L:.4g} m long with POINT:UNITS {units!r}: expected "
                            f"{lo}–{hi} m; the data look like {' or '.join(fits) or 'no length unit'}: "
                            "fix POINT:UNITS in the file")


#: ``read_c3d(gravity=)`` magnitudes (m/s²): above the largest, refused (10 g: a value in mm/s²
#: or cm/s², 9810 or 981); outside the range, a warning (Earth's is 9.78-9.83 m/s²)
GRAVITY_MAX = 100.0
GRAVITY_EARTH = (9.7, 9.9)
#: the largest angle (degrees) between a given gravity and the plates' downward normals
#: (their z axes, which point into the floor): beyond it, refused (a sign or axis slip: the
#: moments would be wrong by the body's weight); an inclined plate (a ramp) stays within it
GRAVITY_PLATE_ANGLE = 45.0


def check_gravity(gravity: object) -> np.ndarray:
    """``read_c3d(gravity=)`` as a (3,) float array: three finite real numbers (m/s², ICS), not
    all zero, of magnitude at most :data:`GRAVITY_MAX` (a bool, string or complex array,
    another length, a value in another unit: one :class:`DataError` naming ``gravity``)."""
    try:
        arr = np.asarray(gravity)
    except (TypeError, ValueError):  # ragged sequences
        arr = np.asarray(None)
    if arr.dtype.kind not in "iuf" or arr.shape != (3,) or not np.all(np.isfinite(arr)) \
            or not np.linalg.norm(arr.astype(float)) > 0:
        raise DataError(f"gravity {gravity!r}: expected 3 finite real numbers (m/s², ICS), not all zero, "
                        "e.g. (0, 0, -9.81) for a Z-up laboratory")
    g = arr.astype(float)
    if np.linalg.norm(g) > GRAVITY_MAX:
        raise DataError(f"gravity {g.tolist()}: magnitude {np.linalg.norm(g):.6g} m/s², more than {GRAVITY_MAX:g}: "
                        "expected m/s² (Earth's gravity is 9.81 m/s²; 9810 is mm/s²), e.g. (0, 0, -9.81)")
    return g


def gravity_against_plates(g: np.ndarray, data: Sequence[PlateData]) -> List[Note]:
    """A given gravity ``g`` (m/s², ICS) checked against the plates: more than
    :data:`GRAVITY_PLATE_ANGLE` degrees from every plate's downward normal is a
    :class:`DataError` naming the closest (a sign or an axis slip); a magnitude outside
    :data:`GRAVITY_EARTH`: a warning."""
    notes: List[Note] = []
    mag = float(np.linalg.norm(g))
    if not GRAVITY_EARTH[0] <= mag <= GRAVITY_EARTH[1]:
        notes.append(warning(f"gravity {g.tolist()}: magnitude {mag:.4g} m/s², outside {GRAVITY_EARTH[0]:g}-"
                             f"{GRAVITY_EARTH[1]:g} (the Earth's is 9.78-9.83 m/s²): the moments use it as given"))
    downs = [d.plate.frame[:, 2] / np.linalg.norm(d.plate.frame[:, 2]) for d in data
             if np.linalg.norm(d.plate.frame[:, 2]) > 0]
    if downs:
        # the plate closest to gravity's direction: a lab's floor plates beside a wall or
        # handrail plate (other normals) are not a slip
        angles = [float(np.degrees(np.arccos(np.clip(g @ dn / mag, -1.0, 1.0)))) for dn in downs]
        best = int(np.argmin(angles))
        if angles[best] > GRAVITY_PLATE_ANGLE:
            down = downs[best]
            raise DataError(f"gravity {g.tolist()}: {angles[best]:.0f}° from the downward normal of every force "
                            f"plate (the closest {np.round(down, 3).tolist()}; their z axes point into the floor): "
                            f"expected gravity to point down, e.g. {(np.round(9.81 * down, 3) + 0.0).tolist()} m/s²; "
                            f"more than {GRAVITY_PLATE_ANGLE:g}° is a sign or axis slip")
    return notes


def parse_plates(spec: Union[str, Dict[int, str]], n_plates: int) -> Dict[int, str]:
    """``"1=left,2=right"`` (or a dict) → ``{1: "left", 2: "right"}``, checked against the
    file's ``n_plates`` plates; ``none`` as a side: the plate's load on no foot. A plate is an
    integer (a dict key: an ``int``, not a bool, or a string of digits) and is named once (``{4:
    "right", "4": "left"}`` is refused, not resolved by order)."""
    if not isinstance(spec, (str, dict)):
        raise DataError(f"plates {spec!r}: expected 'PLATE=SIDE,...' (e.g. '1=left,2=right') or a dict "
                        f"{{PLATE: SIDE}}, got {type(spec).__name__}")
    items = list(spec.items()) if isinstance(spec, dict) else [
        tuple(x.split("=", 1)) if "=" in x else (x, "") for x in (y.strip() for y in spec.split(",")) if x]
    out: Dict[int, str] = {}
    for k, v in items:
        idx = -1
        if isinstance(k, (int, np.integer)) and not isinstance(k, (bool, np.bool_)):
            idx = int(k)
        elif isinstance(k, str) and k.strip().isdigit():
            idx = int(k.strip())
        sd = v.strip().lower() if isinstance(v, str) else None
        if not 1 <= idx <= n_plates or sd not in ("right", "left", "none"):
            raise DataError(f"plates {spec!r}: item {k!r}={v!r}: expected PLATE=SIDE with PLATE 1–{n_plates} (an integer: "
                            "the file's force plates) and SIDE right, left or none, e.g. 1=left,2=right")
        if idx in out:
            raise DataError(f"plates {spec!r}: plate {idx} named twice ({out[idx]!r} and {sd!r}): name each plate once")
        out[idx] = sd
    return out


#: ``read_c3d(edge_contacts=)``: what to do with a plate contact cut by the recording's start or end.
EDGE_CONTACTS = ("drop", "keep")


def cut_contacts(contact: np.ndarray) -> np.ndarray:
    """(T,) the frames of the contact runs of ``contact`` (T,) that touch the first or the last
    frame: contacts whose start or end the recording does not see (incomplete), which motion
    capture software does not assign to a foot (Vicon Nexus's force-plate auto-assignment).
    A plate loaded over the whole recording is not cut: it never unloads, so its contacts
    cannot be told apart (an offset above the threshold, as in c3d.org's sample01, or a foot
    on it throughout), and it is left to the frame-by-frame assignment."""
    c = np.asarray(contact, bool)
    out = np.zeros(len(c), bool)
    for a, b in finite_runs(c):
        if (a == 0) != (b == len(c)):
            out[a:b] = True
    return out


def _chosen_plate(d: PlateData, chosen: Dict[int, str], names: List[str]) -> Assignment:
    """The user's assignment (``plates=``): the plate's load on the named foot at every contact frame."""
    T = len(d.contact)
    sd = chosen.get(d.plate.index, "none")
    frames = {f: (d.contact.copy() if f == sd else np.zeros(T, bool)) for f in names}
    note = info(f"{d.name}: on the {sd} foot at its {int(d.contact.sum())} contact frame(s) (plates= given)"
                if sd != "none" else f"{d.name}: on no foot (not named in plates=): load not applied")
    return Assignment(frames, np.zeros(T, bool), np.zeros(T, bool) if sd != "none" else d.contact.copy(), [note])


def _other_foot_doubt(d: PlateData, other: str, events: Dict[str, List[float]], times: np.ndarray,
                      mine: np.ndarray, notes: List[Note]) -> np.ndarray:
    """The other foot unseen (no frames, no heel/toe markers): a frame of this plate given to
    this foot is in doubt (NaN, noted) where the other foot may stand on the plate too: inside
    one of its stance intervals (its events; without them, everywhere) over which the plate
    stays loaded. A foot that was in stance while the plate was unloaded stands elsewhere (a
    foot does not move in stance), so its stance leaves the plate to this foot."""
    st = stance_mask(events, other, times, margin=0)
    other_st = np.ones(len(times), bool) if st is None else np.asarray(st, bool)
    doubt = np.zeros(len(times), bool)
    for a, b in finite_runs(other_st):
        if d.contact[a:b].all():
            doubt[a:b] = True
    doubt &= mine & d.contact
    if doubt.any():
        notes.append(warning(f"{d.name}: {int(doubt.sum())} frame(s) ({frame_list(np.flatnonzero(doubt))}) with the "
                             f"{other} foot unseen (no frames, no heel/toe markers) and in stance while the plate is "
                             "loaded: it may share the plate, NaN there"))
    return doubt


def _in_range(f: C3DFile, value: Tuple[float, str] | None, what: str, unit: str, arg: str,
              bounds: Tuple[float, float], notes: List[Note]) -> Tuple[float, str] | None:
    """A file's ``(value, "GROUP:NAME")`` if within ``bounds`` (a person's), else None with a
    warning naming the parameter, the value and the range (topic
    :data:`gidsym.lab.trial.IGNORED_SUBJECT`): as if the file had none, so that a value the
    trial does not need stops nothing; where it is needed, the error repeats the warning."""
    if value is None or bounds[0] <= value[0] <= bounds[1]:
        return value
    mm = " (a stored value above 3 is read as mm)" if arg == "height" else ""
    notes.append(warning(f"{f.path.name}: {value[1]} {value[0]:g} {unit}{mm} is outside {bounds[0]:g}–{bounds[1]:g} "
                         f"{unit} (a person's {what}): ignored, as if absent; give {arg}= if it is needed",
                         IGNORED_SUBJECT[arg]))
    return None


def subject_data(f: C3DFile, body_mass: float | None = None, height: float | None = None,
                 static: Union[str, Path, None] = None) -> Tuple[float | None, float | None, List[Note]]:
    """Body mass (kg) and height (m) of a trial and notes saying where they came from: the
    values given, else the trial's own parameters (:meth:`C3DFile.body_mass_source`), else the
    static trial ``static`` (a C3D file of the same session). A value given outside a person's
    range (:data:`gidsym.lab.trial.BODY_MASS_KG`, :data:`~gidsym.lab.trial.HEIGHT_M`) is a
    :class:`DataError` naming the argument; a file's is ignored, as if absent, with a warning
    naming the parameter, the value and the range (:func:`_in_range`), repeated by the error
    of whatever then needs the value (:func:`gidsym.lab.process.scaled_preset`)."""
    notes: List[Note] = []
    st = C3DFile(static) if static is not None else None
    out: List[float | None] = []
    for what, given, unit, src, arg, bounds in (
            ("body mass", body_mass, "kg", "body_mass_source", "body_mass", BODY_MASS_KG),
            ("height", height, "m", "height_source", "height", HEIGHT_M)):
        if given is not None:
            given = real_number(str(f.path), arg if arg == what else f"{arg} ({what})", given, unit, bounds)
            own = getattr(f, src)()
            extra = f" (the file's {own[1]} says {own[0]:g} {unit})" if own and abs(own[0] - given) > 1e-6 * given else ""
            notes.append(info(f"{what} {given:g} {unit}: given{extra}"))
            out.append(float(given))
            continue
        own = _in_range(f, getattr(f, src)(), what, unit, arg, bounds, notes)
        if own is None and st is not None:
            v = _in_range(st, getattr(st, src)(), what, unit, arg, bounds, notes)
            if v is not None:
                notes.append(info(f"{what} {v[0]:g} {unit}: from the static trial {st.path.name} ({v[1]})"))
                out.append(v[0])
                continue
        if own is not None:
            notes.append(info(f"{what} {own[0]:g} {unit}: from the file ({own[1]})"))
            out.append(own[0])
        else:
            where = f"nor in the static trial {st.path.name}" if st is not None else "(no static trial given)"
            notes.append(warning(f"no {what} in the file (PROCESSING, SUBJECTS, SUBJECT) {where}: give it "
                                 f"({arg}=, gidsym run --{arg.replace('_', '-')})"))
            out.append(None)
    return out[0], out[1], notes


def read_c3d(path: Union[str, Path], side: str = "right", frames: str = "axis-points",
             threshold_n: float = DEFAULT_THRESHOLD_N, contact_radius: float = 0.08,
             gravity: np.ndarray | None = None, require_plates: bool = True,
             body_mass: float | None = None, height: float | None = None,
             static: Union[str, Path, None] = None, plate_units: str | None = None,
             plates: Union[str, Dict[int, str], None] = None,
             measurements: Dict[str, float] | None = None, edge_contacts: str = "drop") -> Trial:
    """One leg (``side``) of a C3D gait trial as a :class:`Trial` (module docstring):
    foot, shank, thigh with the pelvis above, loads ``plate1``… on the foot (the plates this
    foot touches; ``unmeasured``, NaN where the events put the foot on the ground off the
    plates), events, body mass and height. ``require_plates``: a file without force plates
    raises :class:`DataError` (joint moments need them), else reads the kinematics (with only
    the ``unmeasured`` load when the file has events). ``gravity``: (3,) m/s² ICS, default
    from the plates' normals. ``body_mass`` (kg), ``height`` (m): used instead of the file's
    (:func:`subject_data`; ``static``: a static trial of the session whose values fill in what
    the file lacks). ``plate_units``: the plates' channel units when their labels are not
    units, or wrong (``"N"``: N and N × the point unit; ``"N,Nmm"``…;
    :meth:`C3DFile.plate_data`). ``plates``: which foot stands on which plate, ``"1=left,2=right"``
    or ``{1: "left", 2: "right"}`` (:func:`parse_plates`): each plate's load goes to that foot at
    every contact frame, a plate not named to no foot (where it is loaded while this ``side``'s
    foot stands over it and its load goes to another foot or none, this foot's load is unknown:
    NaN, a warning names the plate and frames); default: decided frame by frame
    (:func:`gidsym.lab.forceplate.assign_feet`). ``frames``: also a marker set, a preset
    (``"plug-in-gait"``, ``"isb"``) or a ``FILE.toml`` (:mod:`gidsym.lab.markerset`);
    ``measurements``: subject measurements it needs, used instead of the file's ``PROCESSING``
    (``{"MarkerDiameter": 9.5, "RKneeWidth": 105}``, mm and rad). ``edge_contacts``: a plate
    contact that touches the first or the last frame of the recording (its start or end not
    seen) is not used, ``"drop"`` (default, as Vicon Nexus's plate auto-assignment; a foot over
    the plate there: NaN; :func:`cut_contacts`), or used as any other, ``"keep"``."""
    if not isinstance(side, str) or side not in SIDES:
        raise DataError(f"side {side!r}: expected one of {sorted(SIDES)}")
    if gravity is not None:
        check_gravity(gravity)
    if edge_contacts not in EDGE_CONTACTS:
        raise InputError(f"edge_contacts {edge_contacts!r}: expected one of {list(EDGE_CONTACTS)}")
    ms = None if frames in FRAMES else _markerset(frames)
    if ms is None and measurements:
        raise InputError(f"{path}: measurements {sorted(measurements)} given, but frames={frames!r} uses none "
                         "(subject measurements are for a marker set: frames='plug-in-gait', 'isb' or a FILE.toml)")
    f = C3DFile(path)
    notes: List[Note] = [warning(f"point {k!r}: {len(v)} sample(s) ({frame_list(v)}) step faster than {MAX_SPEED:g} m/s "
                                 "from the rest of its trajectory, which no body point does (a corrupt sample or a "
                                 "label swap): treated as missing (NaN)") for k, v in f.implausible.items()]
    if f.erratic:
        listed = ", ".join(f"{k} ({v:.3g} m/s)" for k, v in list(f.erratic.items())[:8])
        notes.append(warning(f"{len(f.erratic)} point(s) whose median step speed is above {MAX_SPEED:g} m/s: "
                             f"{listed}{'…' if len(f.erratic) > 8 else ''}: not a few corrupt samples but a wrong "
                             "scale or no position, left as they are: check POINT:UNITS and what the points are"))
    notes += [warning(f"point {k!r}: step(s) faster than {MAX_SPEED:g} m/s into {frame_list(v)} between "
                      f"stretches too long to be corrupt samples (more than {MAX_PIECE_FRACTION:.0%} of the longest): "
                      "left as they are (a fast object, a long label swap?)") for k, v in f.fast_steps.items()]
    legs = {}
    for sd, s in SIDES.items():
        try:
            legs[sd] = (_leg_axis_points(f, s) if frames == "axis-points" else _leg_markers(f, s, sd) if ms is None
                        else _leg_markerset(f, ms, sd, measurements, notes if sd == side else [], static))
        except DataError:
            if sd == side:
                raise
            notes.append(info(f"{sd} leg: no frames ({frames}); its foot is not a candidate for the plates"))
    leg = legs[side]
    check_lengths(f, leg, side)
    mass, tall, subject_notes = subject_data(f, body_mass, height, static)
    notes += subject_notes
    data = f.plate_data(threshold_n, plate_units, mass)
    notes += f.plate_notes
    if not data:
        if require_plates:
            raise DataError(f"{f.path}: no force plates (FORCE_PLATFORM:USED = 0 or absent): joint moments "
                            "need the ground reaction; read_c3d(..., require_plates=False) reads the kinematics only")
        notes.append(info("no force plates in the file: the trial has no external loads"))
    if gravity is None:
        if data:
            up = -np.mean([d.plate.frame[:, 2] for d in data], axis=0)
            axis = int(np.argmax(np.abs(up)))
            up_axis = np.zeros(3)
            up_axis[axis] = np.sign(up[axis])
        else:
            up_axis = np.array([0.0, 0.0, 1.0])
        gravity = -9.81 * up_axis + 0.0  # + 0.0: no −0.0 components in the note
        notes.append(info(f"gravity {gravity.tolist()} m/s² (vertical {'from the plate normals' if data else 'assumed Z'})"))
        g = check_gravity(gravity)
    else:
        g = check_gravity(gravity)
        notes += gravity_against_plates(g, data)
    up = -g / np.linalg.norm(g)
    loads: Dict[str, Load] = {}
    chosen = parse_plates(plates, f.n_plates) if plates is not None else None
    events, ev_notes = trial_events(f, data)
    notes += ev_notes
    for sd in SIDES:
        if not events_alternate(events, sd):
            notes.append(warning(f"{sd} foot strikes and foot offs do not alternate (two of a kind in a row: events "
                                 f"left out): its stance phases are judged from its heel/toe markers, as without events"))
    feet = {sd: _foot(f, SIDES[sd], sd, legs[sd], events) for sd in legs}
    times = f.t0 + np.arange(f.T) / f.rate
    unknown: str | None = None  # the other foot when neither its frames nor its heel and toe markers exist
    for sd, s in SIDES.items():
        if sd in feet:
            continue
        if f"{s}HEE" in f.points and f"{s}TOE" in f.points:  # the leg cannot be built, its foot is still seen
            feet[sd] = Foot(f.points[f"{s}HEE"], f.points[f"{s}TOE"], stance_mask(events, sd, times, margin=0))
            notes.append(info(f"{sd} foot: from its {s}HEE and {s}TOE markers for the plate assignment"))
        else:
            unknown = sd
    covered = np.zeros(f.T, bool)  # frames where a plate's load on this foot is known or NaN
    events_stance = stance_mask(events, side, f.t0 + np.arange(f.T) / f.rate, margin=-STANCE_SLACK)
    for d in data:
        notes += d.notes
        if not d.contact.any():
            notes.append(warning(f"{d.name}: never loaded above {threshold_n:g} N: ignored"))
            continue
        cut = cut_contacts(d.contact) if edge_contacts == "drop" else np.zeros(f.T, bool)
        if cut.any():  # contacts cut by the recording's start/end: no foot gets the plate there
            by = " and the ".join(w for w, k in (("start", 0), ("end", -1)) if cut[k])
            notes.append(warning(f"{d.name} contact {frame_list(np.flatnonzero(cut))}: contact cut by the {by} of the "
                                 "recording: incomplete, not used (no foot gets its load; a foot over the plate "
                                 "there: NaN); --edge-contacts keep to use it"))
            d = replace(d, contact=d.contact & ~cut)
        over_it = _over_plate(d.plate, feet[side], up, f.rate, events_stance)
        withheld = np.zeros(f.T, bool)
        if chosen is not None:
            a = _chosen_plate(d, chosen, list(feet) + [side])
            to = chosen.get(d.plate.index, "none")
            if to != side:
                # the plate loaded (a cut contact too) while this foot stands over it, its load given
                # to another foot or to none: this foot's load is unknown there (it may stand on the
                # plate), NaN, as a foot over a plate it does not get in assign_feet
                withheld = over_it & (d.contact | cut)
                if withheld.any():
                    whom = ("no foot (not named in plates=)" if d.plate.index not in chosen else
                            "no foot (plates= says none)" if to == "none" else f"the {to} foot")
                    notes.append(warning(
                        f"{d.name}: loaded at {int(withheld.sum())} frame(s) ({frame_list(np.flatnonzero(withheld))}) "
                        f"while the {side} foot stands over it (heel or toe inside its outline, in stance), but "
                        f"plates= gives its load to {whom}: the {side} foot's load is unknown there, NaN"))
            cut &= to == side  # a cut contact is NaN on the foot the user named (and on a foot over it: above)
        else:
            a = assign_feet(d, feet, up, f.rate, contact_radius)
            cut &= over_it
        notes += a.notes
        mine = a.frames.get(side, np.zeros(f.T, bool))
        # frames where the plate's wrench is missing (NaN analog samples) and this foot is over
        # it, of a contact cut by the recording on this foot, or of a loaded plate under this foot
        # whose load plates= gives elsewhere: NaN
        lost = (~np.all(np.isfinite(d.F), axis=1) & over_it) | cut | withheld
        if not (mine.any() or lost.any()):
            continue
        covered |= mine | lost
        on = mine & d.contact
        cop = np.where(on[:, None], d.cop, d.plate.centre)
        grf = np.where(on[:, None], d.F, 0.0)
        grm = np.where(on[:, None], d.free, 0.0)
        amb = (a.ambiguous & mine) | lost
        if unknown is not None:
            amb |= _other_foot_doubt(d, unknown, events, times, mine, notes)
        grf[amb] = grm[amb] = cop[amb] = np.nan
        loads[d.name] = Load(cop=cop, grf=grf, grm=grm, segment="foot")
    # Stance widened by STANCE_SLACK frames (events and plate thresholds differ by a frame or
    # two): a stance frame with no plate measuring this foot has an unknown load, NaN, never zero.
    ft = feet[side]
    stance = stance_mask(events, side, f.t0 + np.arange(f.T) / f.rate, margin=-STANCE_SLACK)
    how = "from the events"
    if stance is None:  # no events of this side: the foot on the floor by its heel/toe height and speed
        level = float(np.mean([d.plate.centre @ up for d in data])) if data else float(
            np.nanpercentile(np.concatenate([ft.heel @ up, ft.toe @ up]), 2)) - 0.04
        low = grounded(ft.heel, up, level, f.rate) | grounded(ft.toe, up, level, f.rate)
        stance = _dilate(low, STANCE_SLACK)
        lack = (f"the {side} foot strikes and offs do not alternate (events left out)"
                if not events_alternate(events, side) else f"no {side} events")
        how = (f"{lack}: judged from the heel/toe markers below 0.08 m "
               f"{'over the plates' if data else 'above the lowest foot marker'} and slower than 0.5 m/s")
    over = np.zeros(f.T, bool)  # over a plate that measures (a frame below its threshold: a zero load, known)
    for d in data:
        if d.contact.any():
            over |= on_plate(d.plate, ft.heel, up, f.rate, stance) | on_plate(d.plate, ft.toe, up, f.rate, stance)
    off = stance & ~covered & ~over
    if off.any():
        grf = np.zeros((f.T, 3))
        grf[off] = np.nan
        loads["unmeasured"] = Load(cop=np.where(off[:, None], np.nan, np.zeros((f.T, 3))), grf=grf, grm=grf.copy(),
                                   segment="foot")
        notes.append(warning(f"{side} foot in stance ({how}) without a plate under it at {int(off.sum())} "
                             "frame(s): its ground reaction is unknown there (load 'unmeasured', NaN)"))
    active = {n: np.any(np.nan_to_num(ld.grf) != 0, axis=1) for n, ld in loads.items() if n != "unmeasured"}
    names = list(active)
    for i, first in enumerate(names):
        for second in names[i + 1:]:
            k = int((active[first] & active[second]).sum())
            if k:
                notes.append(info(f"{side} foot on two plates at once ({first} and {second}, {k} frame(s)): "
                                  "both loads applied"))
    lengths: Dict[str, float] = {}
    s = SIDES[side]
    if f"{s}TOE" in f.points:
        with np.errstate(invalid="ignore"):
            d = np.linalg.norm(f.points[f"{s}TOE"] - leg["p_foot"], axis=1)
        if np.isfinite(d).any():
            lengths["foot"] = float(np.nanmedian(d))
    p = np.stack([leg["p_foot"], leg["p_shank"], leg["p_thigh"]], axis=1)
    R = np.stack([leg["R_foot"], leg["R_shank"], leg["R_thigh"]], axis=1)
    return Trial(
        name=f"{f.path.stem} ({side})", rate=f.rate, segments=("foot", "shank", "thigh"), p=p, R=R,
        R_above=np.array(leg["R_pelvis"]), p_above=np.array(leg["p_pelvis"]), w=None, loads=loads, gravity=g,
        body_mass=mass, height=tall, chain=None, events=events,
        joint_names=("ankle", "knee", "hip"), joint_sequences=("zyx", "zxy", "zxy"), t0=f.t0,
        side=side, lengths=lengths or None, notes=notes,
    )
