"""C3D files as other labs write them, beyond the repository's samples: each quirk built with
ezc3d (from walk.c3d, or patched in its bytes where ezc3d cannot write it) and checked against
walk.c3d's own reading, a hand computation or ezc3d's values."""


import struct

import numpy as np
import pytest
from tests.lab.test_c3d_quirks import WALK, needs_walk, rewrite

import gidsym
from gidsym import DataError
from gidsym.lab.c3d import C3DFile

LOADS = ("cop", "grf", "grm")


@pytest.fixture(scope="module")
def walk_right():
    return gidsym.read_c3d(WALK, side="right")


def same_loads(a, b, rel=1e-6):
    """The same loads, to ``rel`` of each array's largest value (the channels are float32)."""
    assert sorted(a.loads) == sorted(b.loads)
    for k in a.loads:
        for f in LOADS:
            x, y = getattr(a.loads[k], f), getattr(b.loads[k], f)
            assert np.array_equal(np.isnan(x), np.isnan(y)), (k, f)
            assert np.allclose(x, y, rtol=0, atol=rel * np.nanmax(np.abs(y)), equal_nan=True), (k, f)


def _reorder(c, order, extra=0):
    """walk.c3d's analog channels in ``order`` (old indices; its plate channels, 0–23, last),
    ``extra`` channels of zeros inserted before the plates', FORCE_PLATFORM:CHANNEL renumbered.
    Beyond 255 channels the lists go on in LABELS2, UNITS2, SCALE2, DESCRIPTIONS2 (ezc3d
    splits LABELS itself, writes the others' first 255 blank, so they are given split here)."""
    a = np.asarray(c["data"]["analogs"], float)
    P = c["parameters"]["ANALOG"]
    n = a.shape[1]
    P.pop("GAIN", None)  # a numeric list ezc3d does not split at 255
    pad = np.zeros((1, extra, a.shape[2]))
    c["data"]["analogs"] = np.concatenate([a[:, order[:-24]], pad, a[:, order[-24:]]], axis=1)
    total = n + extra
    for k in ("LABELS", "UNITS", "DESCRIPTIONS", "SCALE"):
        v = list(P[k]["value"])
        filler = {"LABELS": [f"Extra{i}" for i in range(extra)], "UNITS": ["V"] * extra,
                  "DESCRIPTIONS": [""] * extra, "SCALE": [1.0] * extra}[k]
        new = [v[i] for i in order[:-24]] + filler + [v[i] for i in order[-24:]]
        if k == "SCALE":
            new = np.asarray(new, float)
        if k == "LABELS" or total <= 255:
            P[k]["value"] = new
        else:
            P[k]["value"] = new[:255]
            c.add_parameter("ANALOG", f"{k}2", new[255:])
    where = {old: j for j, old in enumerate(list(order[:-24]) + [None] * extra + list(order[-24:])) if old is not None}
    ch = np.asarray(c["parameters"]["FORCE_PLATFORM"]["CHANNEL"]["value"])
    c["parameters"]["FORCE_PLATFORM"]["CHANNEL"]["value"] = np.vectorize(lambda x: where[x - 1] + 1)(ch)


# -- more than 255 points or analog channels: LABELS2, UNITS2 -------------------------------------------------
@needs_walk
def test_points_and_plate_channels_beyond_255_are_read_from_labels2_and_units2(tmp_path, walk_right):
    """Points 256… are named in POINT:LABELS2, channels 256… in ANALOG:LABELS2 / UNITS2 (a
    parameter holds 255 strings). walk.c3d with 200 extra points before its own and its plate
    channels moved to 267–290 with the moments in N·m (UNITS2 'Nm', values / 1000): the same
    loads and moments as walk.c3d."""

    def edit(c):
        pts = c["data"]["points"]
        P = c["parameters"]["POINT"]
        extra = 200
        c["data"]["points"] = np.concatenate([np.full((4, extra, pts.shape[2]), 1.0), pts], axis=1)
        P["LABELS"]["value"] = [f"X{i}" for i in range(extra)] + list(P["LABELS"]["value"])
        P["DESCRIPTIONS"]["value"] = [""] * extra + list(P["DESCRIPTIONS"]["value"])
        for k in ("residuals", "camera_masks"):
            m = c["data"]["meta_points"][k]
            c["data"]["meta_points"][k] = np.concatenate([np.zeros((m.shape[0], extra, m.shape[2]), m.dtype), m], axis=1)
        n = c["data"]["analogs"].shape[1]
        units = c["parameters"]["ANALOG"]["UNITS"]["value"]
        a = np.asarray(c["data"]["analogs"], float)
        for j, u in enumerate(units):
            if u == "Nmm":
                units[j] = "Nm"
                a[0, j] /= 1000.0
        c["data"]["analogs"] = a
        _reorder(c, list(range(24, n)) + list(range(24)), extra=42)

    p = rewrite(tmp_path, "many.c3d", edit)
    import ezc3d

    P = ezc3d.c3d(str(p))["parameters"]
    assert "LABELS2" in P["POINT"] and "UNITS2" in P["ANALOG"]  # what the test is about
    assert list(np.asarray(C3DFile(p).param("FORCE_PLATFORM", "CHANNEL"))[:, 0]) == list(range(267, 273))
    t = gidsym.read_c3d(p, side="right")
    same_loads(t, walk_right)
    r, r0 = gidsym.process(t), gidsym.process(walk_right)
    assert np.allclose(r.M, r0.M, rtol=0, atol=1e-6 * np.nanmax(np.abs(r0.M)), equal_nan=True)


# -- one plate: its parameters without the plate dimension ------------------------------------------------------
def _one_plate(c, collapse, type4=False):
    """walk.c3d with only its plate 4 (the right foot's first stance), the FORCE_PLATFORM
    arrays with the plate dimension ([6, 1], [3, 4, 1]…) or without it ([6], [3, 4]…);
    ``type4``: as a type-4 plate with a calibration matrix (its channels C⁻¹ × walk's)."""
    F = c["parameters"]["FORCE_PLATFORM"]
    F["USED"]["value"] = np.array([1])
    F["TYPE"]["value"] = np.array([4 if type4 else 2])
    ch = np.asarray(F["CHANNEL"]["value"])[:, 3]
    cut = (lambda v: v[..., 3]) if collapse else (lambda v: v[..., 3:4])
    F["CHANNEL"]["value"] = cut(np.asarray(F["CHANNEL"]["value"]))
    F["CORNERS"]["value"] = cut(np.asarray(F["CORNERS"]["value"], float))
    F["ORIGIN"]["value"] = cut(np.asarray(F["ORIGIN"]["value"], float))
    if type4:
        C = np.eye(6) + 0.1 * np.tri(6, 6, -1)
        c.add_parameter("FORCE_PLATFORM", "CAL_MATRIX", C if collapse else C[:, :, None])
        a = np.asarray(c["data"]["analogs"], float)
        a[0, ch - 1] = np.linalg.solve(C, a[0, ch - 1])
        c["data"]["analogs"] = a


@needs_walk
@pytest.mark.parametrize("type4", [False, True])
def test_single_plate_parameters_without_the_plate_dimension(tmp_path, walk_right, type4):
    import ezc3d

    flat = rewrite(tmp_path, "flat.c3d", lambda c: _one_plate(c, True, type4))
    full = rewrite(tmp_path, "full.c3d", lambda c: _one_plate(c, False, type4))
    P = ezc3d.c3d(str(flat))["parameters"]["FORCE_PLATFORM"]
    assert np.shape(P["CHANNEL"]["value"]) == (6,)  # what the test is about
    assert np.shape(P["CAL_MATRIX"]["value"] if type4 else np.zeros((6, 6))) == (6, 6)
    a, b = gidsym.read_c3d(flat, side="right"), gidsym.read_c3d(full, side="right")
    same_loads(a, b, rel=0)
    ref = walk_right.loads["plate4"]
    for f in LOADS:  # the one plate is walk.c3d's plate 4
        x, y = getattr(a.loads["plate1"], f), getattr(ref, f)
        assert np.allclose(x, y, rtol=0, atol=1e-6 * np.nanmax(np.abs(y)), equal_nan=True), f


# -- a first frame beyond 65535 -----------------------------------------------------------------------------
@needs_walk
@pytest.mark.parametrize("first", [70001, 100001])  # 100001: a low word above 32767 (stored as a signed int16)
def test_first_frame_beyond_the_header_word_from_trial_actual_start_field(tmp_path, walk_right, first):
    """A trial starting at frame ``first`` (1-based) of a long capture: the header's first and
    last frame words are 65535 (16 bits), TRIAL:ACTUAL_START_FIELD holds the frame as (low,
    high) words, the events are on that clock. The trial starts at (first − 1) / rate, its
    events and loads are walk.c3d's moved by the same time."""
    shift = (first - 1 - 152) / 100.0  # walk.c3d: first frame 153 (1-based) at 100 Hz

    def edit(c):
        T = c["data"]["points"].shape[2]
        for k, v in (("ACTUAL_START_FIELD", first), ("ACTUAL_END_FIELD", first + T - 1)):
            lo, hi = v & 0xFFFF, v >> 16
            c["parameters"]["TRIAL"][k]["value"] = np.array([lo - 65536 if lo > 32767 else lo, hi])
        t = np.asarray(c["parameters"]["EVENT"]["TIMES"]["value"], float)
        sec = t[0] * 60 + t[1] + shift
        # (minutes, seconds) as Vicon stores them: float32 seconds below 60 keep 10⁻⁵ s
        c["parameters"]["EVENT"]["TIMES"]["value"] = np.stack([np.floor(sec / 60), sec - 60 * np.floor(sec / 60)])

    p = rewrite(tmp_path, "long.c3d", edit)
    raw = bytearray(p.read_bytes())
    raw[6:10] = struct.pack("<2H", 65535, 65535)  # the header's first and last frame words, saturated
    p.write_bytes(bytes(raw))
    t = gidsym.read_c3d(p, side="right")
    assert t.t0 == pytest.approx((first - 1) / 100.0, abs=1e-9)
    assert sorted(t.events) == sorted(walk_right.events)
    for k, v in walk_right.events.items():
        assert np.allclose(t.events[k], np.asarray(v) + shift, atol=1e-4), k
    assert not any("events" in n.text and "shifted" in n.text for n in t.notes)
    # the same loads but at an event that falls on a frame: stored in float32 (701.98 s) it
    # lands a hair before or after the frame's time, one frame of the stance margin apart
    assert sorted(t.loads) == sorted(walk_right.loads)
    for k, ld in walk_right.loads.items():
        for f in LOADS:
            x, y = getattr(t.loads[k], f), getattr(ld, f)
            assert (~((x == y) | (np.isnan(x) & np.isnan(y))).all(axis=1)).sum() <= 1, (k, f)


# -- two subjects: one label, two points --------------------------------------------------------------------
def _two_subjects(c, second_seen=True):
    """walk.c3d's points twice, as subjects ``B:`` (first in the file, 5 m away along x) and
    ``A:``; ``second_seen=False``: B's points never seen (all zero: missing)."""
    pts = c["data"]["points"]
    P = c["parameters"]["POINT"]
    labels = list(P["LABELS"]["value"])
    other = pts.copy()
    other[0] += 5000.0
    if not second_seen:
        other[:3] = 0.0
    c["data"]["points"] = np.concatenate([other, pts], axis=1)
    P["LABELS"]["value"] = ["B:" + s for s in labels] + ["A:" + s for s in labels]
    P["DESCRIPTIONS"]["value"] = list(P["DESCRIPTIONS"]["value"]) * 2
    for k in ("residuals", "camera_masks"):
        m = c["data"]["meta_points"][k]
        c["data"]["meta_points"][k] = np.concatenate([m, m], axis=1)


@needs_walk
def test_two_subjects_with_the_same_labels_are_refused_naming_them(tmp_path):
    p = rewrite(tmp_path, "two.c3d", _two_subjects)
    with pytest.raises(DataError, match=r"POINT:LABELS: 96 label\(s\) name several points with data once the subject "
                                        r"prefixes are dropped: 'PELO' is 'B:PELO' and 'A:PELO'.*2 subjects \(A, B\)"):
        gidsym.read_c3d(p, side="right")


@needs_walk
def test_a_label_shared_with_a_point_never_seen_is_the_point_with_data(tmp_path, walk_right):
    p = rewrite(tmp_path, "two_unseen.c3d", lambda c: _two_subjects(c, second_seen=False))
    t = gidsym.read_c3d(p, side="right")
    same_loads(t, walk_right, rel=0)
    assert np.array_equal(t.p, walk_right.p, equal_nan=True)


# -- plate corners in another unit than the points ------------------------------------------------------------
@needs_walk
def test_plate_corners_in_metres_in_a_millimetre_file_are_refused(tmp_path):
    def metres(c):
        F = c["parameters"]["FORCE_PLATFORM"]
        F["CORNERS"]["value"] = np.asarray(F["CORNERS"]["value"], float) / 1000.0

    p = rewrite(tmp_path, "corners_m.c3d", metres)
    # walk.c3d's plate 1 is 0.464 × 0.508 m: its longest side 0.508 mm read in mm
    with pytest.raises(DataError, match=r"force plate 1: FORCE_PLATFORM:CORNERS make a plate 0.000508 m long with "
                                        r"POINT:UNITS 'mm'.* expected 0.05–5 m; the corners look like m"):
        gidsym.read_c3d(p, side="right")


@needs_walk
def test_one_plate_too_small_for_a_foot_is_ignored_with_a_warning(tmp_path, walk_right):
    """One plate of 4 cm (a load cell or a handrail stored as a plate) beside real ones: that
    plate ignored with a warning naming it, the others read as before (walk.c3d's plate 3,
    never loaded, shrunk)."""
    def shrink(c):
        F = c["parameters"]["FORCE_PLATFORM"]
        K = np.asarray(F["CORNERS"]["value"], float).copy()
        mid = K[:, :, 2].mean(axis=1, keepdims=True)
        K[:, :, 2] = mid + (K[:, :, 2] - mid) * (40.0 / 508.0)
        F["CORNERS"]["value"] = K

    t = gidsym.read_c3d(rewrite(tmp_path, "small_plate.c3d", shrink), side="right")
    assert any(n.level == "warning" and n.text.startswith(str(tmp_path)) and "force plate 3" in n.text
               and "the plate is ignored" in n.text for n in t.notes)
    assert sorted(t.loads) == sorted(walk_right.loads)
    for k in t.loads:
        for f in LOADS:
            x, y = getattr(t.loads[k], f), getattr(walk_right.loads[k], f)
            assert np.array_equal(x, y, equal_nan=True), (k, f)


# -- POINT:UNITS in capitals; infinite analog samples -----------------------------------------------------------
@needs_walk
@pytest.mark.parametrize("unit", ["MM", "Mm"])
def test_point_units_in_capitals(tmp_path, walk_right, unit):
    def edit(c):
        c["parameters"]["POINT"]["UNITS"]["value"] = [unit]

    t = gidsym.read_c3d(rewrite(tmp_path, "MM.c3d", edit), side="right")
    same_loads(t, walk_right, rel=0)
    assert np.array_equal(t.p, walk_right.p, equal_nan=True)


@needs_walk
def test_infinite_analog_samples_are_missing_as_nan_ones(tmp_path):
    """±inf in a plate's channels (a saturated or corrupt sample) is a missing sample: the
    same trial as with NaN there, and no numpy warning on the way."""
    import warnings

    def put(value):
        def edit(c):
            a = np.asarray(c["data"]["analogs"], float)
            a[0, 20, 600:610] = value  # plate 4's Fz during the right foot's stance
            a[0, 2, 3000] = -value if value == np.inf else value
            c["data"]["analogs"] = a
        return edit

    nan = gidsym.read_c3d(rewrite(tmp_path, "nan.c3d", put(np.nan)), side="right")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        inf = gidsym.read_c3d(rewrite(tmp_path, "inf.c3d", put(np.inf)), side="right")
    same_loads(inf, nan, rel=0)
    assert np.isnan(inf.loads["plate4"].grf[30]).all()  # samples 600–609: frame 30 (20 per frame)
    assert any("force plate 4: 10 analog sample(s) missing" in n.text for n in inf.notes)


# -- events: only some kinds marked ---------------------------------------------------------------------------
def _keep_events(c, labels):
    E = c["parameters"]["EVENT"]
    keep = [i for i, lab in enumerate(E["LABELS"]["value"]) if lab in labels]
    for k in ("CONTEXTS", "LABELS", "DESCRIPTIONS", "SUBJECTS"):
        E[k]["value"] = [E[k]["value"][i] for i in keep]
    for k in ("ICON_IDS", "GENERIC_FLAGS"):
        E[k]["value"] = np.asarray(E[k]["value"])[keep]
    E["TIMES"]["value"] = np.asarray(E["TIMES"]["value"], float)[:, keep]
    E["USED"]["value"] = np.array([len(keep)])


@needs_walk
@pytest.mark.parametrize("kind", ["Foot Off", "Foot Strike"])
def test_events_of_one_kind_only_give_the_stance_of_no_events(tmp_path, kind):
    """walk.c3d with only its foot offs (or strikes): two in a row per side, the stance phases
    cannot come from them (foot offs only made the right foot's second stance, on plate 1, a
    swing with a zero load); the loads are those of the trial without events, and a warning
    says why."""
    one = gidsym.read_c3d(rewrite(tmp_path, "one_kind.c3d", lambda c: _keep_events(c, (kind,))), side="right")
    none = gidsym.read_c3d(rewrite(tmp_path, "no_events.c3d", lambda c: _keep_events(c, ())), side="right")
    assert one.events and not none.events
    same_loads(one, none, rel=0)
    assert any(n.level == "warning" and n.text.startswith("right foot strikes and foot offs do not alternate")
               for n in one.notes)


# -- ANALOG:OFFSET, SCALE, GEN_SCALE applied once ----------------------------------------------------------------
def _patch_param(path, group, name, values):
    """Overwrite the values of parameter ``group:name`` of an Intel C3D file in place (same
    type and size): what ezc3d cannot write (it resets ANALOG:OFFSET and rescales the data by
    SCALE)."""
    raw = bytearray(path.read_bytes())
    pos = (raw[0] - 1) * 512 + 4
    groups, found = {}, None
    while found is None:
        n, gid = struct.unpack("<bb", raw[pos:pos + 2])
        assert n != 0, f"{group}:{name} not found"
        label = raw[pos + 2:pos + 2 + abs(n)].decode("latin-1").upper()
        p = pos + 2 + abs(n)
        step = struct.unpack("<h", raw[p:p + 2])[0]
        if gid < 0:
            groups[-gid] = label
        elif groups.get(gid) == group and label == name:
            kind, nd = struct.unpack("<bB", raw[p + 2:p + 4])
            found = (p + 4 + nd, kind, int(np.prod(list(raw[p + 4:p + 4 + nd]))))
        pos = p + step
    off, kind, count = found
    vals = np.ravel(values)
    assert len(vals) == count and kind in (2, 4)
    fmt = "<h" if kind == 2 else "<f"
    for i, v in enumerate(vals):
        raw[off + i * abs(kind):off + (i + 1) * abs(kind)] = struct.pack(fmt, int(v) if kind == 2 else float(v))
    path.write_bytes(bytes(raw))


@needs_walk
def test_analog_offset_scale_and_gen_scale_are_applied_once(tmp_path):
    """A C3D analog value is (stored − OFFSET) × SCALE × GEN_SCALE (c3d.org), in integer and
    float files alike: walk.c3d (float, OFFSET 0, SCALE 1, GEN_SCALE 1: its stored values
    are its physical ones) with plate 4's Fz given OFFSET 100, SCALE −2 and GEN_SCALE 0.5,
    by hand."""
    p = rewrite(tmp_path, "scaled.c3d", lambda c: None)
    stored = C3DFile(p).analogs.copy()
    n = stored.shape[0]
    offset, scale = np.zeros(n, int), np.ones(n)
    offset[20], scale[20] = 100, -2.0
    _patch_param(p, "ANALOG", "OFFSET", offset)
    _patch_param(p, "ANALOG", "SCALE", scale)
    _patch_param(p, "ANALOG", "GEN_SCALE", [0.5])
    got = C3DFile(p).analogs
    assert np.allclose(got[20], (stored[20] - 100) * -2.0 * 0.5, rtol=1e-6, atol=1e-3)
    assert np.allclose(got[:20], stored[:20] * 0.5, rtol=1e-6, atol=1e-6)  # GEN_SCALE on every channel


# -- a gravity given by the user, against the plates ---------------------------------------------------------
@needs_walk
def test_a_given_gravity_against_the_plates_and_in_another_unit(walk_right):
    """walk.c3d's plates point their z axes into the floor (-Z): a gravity given upwards or
    along Y (a sign or axis slip: moments off by the body's weight) or in mm/s² is refused,
    naming it; the plates' own gravity, one tilted 18° (a ramp) and the Moon's are read (the
    latter with a warning), and the default one is the given (0, 0, -9.81)'s loads and notes."""
    for g, match in [((0, 0, 9.81), r"180° from the downward normal of every force plate \(the closest \[0.0, 0.0, -1.0\]"),
                     ((0, -9.81, 0), r"90° from the downward normal of every force plate"),
                     ((9.81, 0, 0), r"90° from the downward normal of every force plate"),
                     ((0, 0, -9810), r"magnitude 9810 m/s², more than 100: expected m/s²")]:
        with pytest.raises(DataError, match=match):
            gidsym.read_c3d(WALK, side="right", gravity=g)
    given = gidsym.read_c3d(WALK, side="right", gravity=(0, 0, -9.81))
    assert given.gravity.tolist() == walk_right.gravity.tolist() == [0, 0, -9.81]
    same_loads(given, walk_right, rel=0)
    assert not any("gravity" in n.text and n.level == "warning" for n in given.notes)
    ramp = gidsym.read_c3d(WALK, side="right", gravity=(0, 3.0, -9.3))
    assert not any("gravity" in n.text and n.level == "warning" for n in ramp.notes)
    moon = gidsym.read_c3d(WALK, side="right", gravity=(0, 0, -1.62))
    assert any(n.level == "warning" and "magnitude 1.62 m/s², outside 9.7-9.9" in n.text for n in moon.notes)


@needs_walk
def test_a_wall_plate_beside_the_floor_plates_does_not_refuse_the_gravity(tmp_path):
    """walk.c3d's plates 2, 3 and 4 turned into wall plates (normals along -X, +Y, -X; their mean
    with plate 1's -Z is 66° from -Z): a gravity along -Z is plate 1's (accepted); one along +Z
    matches no plate (refused, naming the closest)."""
    def walls(c):
        F = c["parameters"]["FORCE_PLATFORM"]
        K = np.asarray(F["CORNERS"]["value"], float).copy()
        for k, (a, b) in ((1, (0, 2)), (2, (1, 2)), (3, (0, 2))):  # 90° about the Y / X axis through the centre
            mid = K[:, :, k].mean(axis=1, keepdims=True)
            d = K[:, :, k] - mid
            d[[a, b]] = d[[b, a]] * np.array([[1.0], [-1.0]])
            K[:, :, k] = mid + d
        F["CORNERS"]["value"] = K

    p = rewrite(tmp_path, "walls.c3d", walls)
    t = gidsym.read_c3d(p, side="right", gravity=(0, 0, -9.81))
    assert t.gravity.tolist() == [0, 0, -9.81]
    with pytest.raises(DataError, match=r"90° from the downward normal of every force plate \(the closest \[-1.0, 0.0, 0.0\]"):
        gidsym.read_c3d(p, side="right", gravity=(0, 0, 9.81))


def test_a_near_duplicate_event_does_not_discard_the_side_s_events():
    """A strike stored twice 10 ms apart (two detections of one event) still alternates with the
    foot offs: the stance comes from the events, as with the strike once."""
    from gidsym.lab.events import events_alternate, stance_mask

    once = {"Right Foot Strike": [1.0, 2.0], "Right Foot Off": [1.6]}
    twice = {"Right Foot Strike": [1.0, 1.01, 2.0], "Right Foot Off": [1.6]}
    missing = {"Right Foot Strike": [1.0, 1.5, 2.0], "Right Foot Off": [1.6]}
    t = np.arange(0.8, 2.4, 0.01)
    assert events_alternate(twice, "right") and not events_alternate(missing, "right")
    assert np.array_equal(stance_mask(twice, "right", t), stance_mask(once, "right", t))
    assert stance_mask(missing, "right", t) is None


@needs_walk
def test_blank_labels_given_twice_do_not_refuse_the_file(tmp_path, walk_right):
    """Two points with data and blank labels (unnamed trajectories some systems export): no
    marker set reads them, the file is read as walk.c3d (the clash check is for names)."""
    def blank(c):
        labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
        a, b = labels.index("RTHI"), labels.index("LTHI")
        pts = np.asarray(c["data"]["points"], float).copy()
        extra = pts[:, [a, b], :] + np.array([0.0, 0.0, 500.0, 0.0]).reshape(4, 1, 1)
        c["data"]["points"] = np.concatenate([pts, extra], axis=1)
        for k in ("residuals", "camera_masks"):  # the new points' meta data: their sources'
            m = c["data"]["meta_points"][k]
            c["data"]["meta_points"][k] = np.concatenate([m, m[:, [a, b], :]], axis=1)
        c["parameters"]["POINT"]["LABELS"]["value"] = labels + ["", ""]
        if "DESCRIPTIONS" in c["parameters"]["POINT"]:
            d = list(c["parameters"]["POINT"]["DESCRIPTIONS"]["value"])
            c["parameters"]["POINT"]["DESCRIPTIONS"]["value"] = d + ["", ""]

    t = gidsym.read_c3d(rewrite(tmp_path, "blank_labels.c3d", blank), side="right")
    same_loads(t, walk_right, rel=0)
    assert np.array_equal(t.R, walk_right.R, equal_nan=True)
