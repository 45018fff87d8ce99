"""Marker-set files and Plug-in Gait (CGM1.0) rebuilt from markers (issue 13): the chord
function on an analytic case, walk.c3d's rebuilt frames against the axis points and joint
centres the file stores, the joint moments against the axis-points path, and one clear error
per bad marker-set file, missing marker and missing measurement (C3D files written by ezc3d)."""

import numpy as np
import pytest
from tests.helpers import DATA

import gidsym
from gidsym import DataError
from gidsym.errors import InputError
from gidsym.lab.c3d import C3DFile, _leg_axis_points
from gidsym.lab.markerset import MarkerSetError, build_leg, load_markerset, parse_markerset, presets, processing_values
from gidsym.lab.pig import chord, davis_offsets, signed_angle

WALK = DATA / "walk.c3d"
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample)")
TOOLBOX = dict(derivatives="differentiate-then-filter", cutoff_hz=6.0, order=4)
#: walk.c3d was processed with 9.5 mm markers: |KNE − KJC| = (KneeWidth + 9.5) / 2 = 59.25 mm on
#: both knees and |ANK − AJC| = (AnkleWidth + 9.5) / 2 on both ankles; the file does not store it.
WALK_MARKERS = {"MarkerDiameter": 9.5}
SEGS = ("pelvis", "thigh", "shank", "foot")


def _rot(axis, a):
    n = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


@pytest.mark.parametrize("beta", [0.0, 0.3, -1.75, 2.5])
def test_chord_analytic(beta):
    # K at the origin, J above it, M at δ along +x (⟂ J − K), the wand at the angle β from M about J − K
    d = 0.06
    K = np.zeros(3)
    J = np.array([0.0, 0.4, 0.0])
    M = np.array([d, 0.0, 0.0])
    W = _rot(J - K, -beta) @ np.array([0.09, 0.0, 0.0]) + np.array([0.0, 0.2, 0.0])
    T = 3
    k = chord(np.tile(J, (T, 1)), np.tile(M, (T, 1)), np.tile(W, (T, 1)), d, beta)
    assert np.max(np.abs(k - K)) < 1e-12
    assert abs(signed_angle(J - K, W - K, M - K) - beta) < 1e-12
    miss = np.tile(M, (T, 1))
    miss[1] = np.nan
    out = chord(np.tile(J, (T, 1)), miss, np.tile(W, (T, 1)), d, beta)
    assert np.isnan(out[1]).all() and np.max(np.abs(out[[0, 2]] - K)) < 1e-12


def test_davis_hand_computed():
    # Davis et al. 1991 with L̄ = 900, ATD = 60, IAD = 250, 14 mm markers: C = 88.2
    C, mm = 0.115 * 900 - 15.3, 7.0
    x = C * np.cos(0.5) * np.sin(0.314) - (60 + mm) * np.cos(0.314)
    y = -C * np.cos(0.5) * np.cos(0.314) - (60 + mm) * np.sin(0.314)
    z = 125 - C * np.sin(0.5)
    assert np.allclose(davis_offsets(900, 250, 60, 14, "right"), np.array([x, y, z]) / 1000, rtol=0, atol=1e-15)
    assert np.allclose(davis_offsets(900, 250, 60, 14, "left"), np.array([x, y, -z]) / 1000, rtol=0, atol=1e-15)


def _angle_mm(leg, ref, seg):
    rel = np.einsum("tji,tjk->tik", leg[f"R_{seg}"], ref[f"R_{seg}"])
    ang = np.degrees(np.arccos(np.clip((np.trace(rel, axis1=1, axis2=2) - 1) / 2, -1, 1)))
    mm = np.linalg.norm(leg[f"p_{seg}"] - ref[f"p_{seg}"], axis=1) * 1000
    return float(np.nanmax(ang)), float(np.nanmax(mm))


#: Largest differences (deg, mm) of the rebuilt frames from walk.c3d's axis points, measured
#: (issue 13 note) and allowed with a margin. Pelvis and thigh: the file's own numbers (float32
#: points). Shank and foot: the file's ankle centre (written by pyCGM2, marker set
#: 'pyCGM2-LowerLimb_CGM21', not Vicon's Plug-in Gait) is 6.9 mm (right) / 8.0 mm (left) from
#: the chord function's: its ANK − AJC is not perpendicular to AJC − KJC (79° and 77°), so the
#: shank turns by 0.10° / 0.13° and the foot, whose long axis runs AJC → TOE, by 3.4° / 3.7°.
#: With the file's ankle centre every segment matches to 1e-4° (test below).
WALK_LIMITS = {"pelvis": (0.001, 0.001), "thigh": (0.001, 0.001), "shank": (0.2, 0.001), "foot": (4.0, 9.0)}


@pytest.fixture(scope="module")
def walk_file():
    return C3DFile(WALK)


@needs_walk
@pytest.mark.parametrize("side", ["right", "left"])
def test_walk_plug_in_gait_frames_match_the_stored_axis_points(walk_file, side):
    f = walk_file
    leg, notes = build_leg(load_markerset("plug-in-gait"), f.points, processing_values(f.params), side, f.T, WALK_MARKERS)
    ref = _leg_axis_points(f, side[0].upper())
    for seg in SEGS:
        deg, mm = _angle_mm(leg, ref, seg)
        lim_deg, lim_mm = WALK_LIMITS[seg]
        assert deg < lim_deg and mm < lim_mm, (side, seg, deg, mm)
    s = side[0].upper()
    kjc = np.linalg.norm(leg["p_shank"] - f.points[f"{s}KJC"], axis=1) * 1000
    assert np.nanmax(kjc) < 0.001  # the chord function reproduces the stored knee centre
    assert not notes  # every measurement from PROCESSING or given


@needs_walk
def test_walk_with_the_files_ankle_centre_every_segment_matches(walk_file, tmp_path):
    f = walk_file
    from pathlib import Path

    src = Path(load_markerset("plug-in-gait").path).read_text()
    line = next(ln for ln in src.splitlines() if ln.startswith('"{S}AJC"'))
    p = tmp_path / "pig_stored_ajc.toml"
    # the stored ankle centre under another name (a point "{S}AJC" hides the marker RAJC)
    p.write_text(src.replace(line, '"{S}AJC" = { marker = "{S}AJC_STORED" }'))
    pts = dict(f.points, RAJC_STORED=f.points["RAJC"], LAJC_STORED=f.points["LAJC"])
    for side in ("right", "left"):
        leg, _ = build_leg(load_markerset(p), pts, processing_values(f.params), side, f.T, WALK_MARKERS)
        ref = _leg_axis_points(f, side[0].upper())
        for seg in SEGS:
            deg, mm = _angle_mm(leg, ref, seg)
            assert deg < 1e-3 and mm < 1e-3, (side, seg, deg, mm)


@needs_walk
def test_walk_plug_in_gait_moments_match_the_axis_points_path():
    for side in ("right", "left"):
        a = gidsym.process(gidsym.read_c3d(WALK, side=side), **TOOLBOX)
        b = gidsym.process(gidsym.read_c3d(WALK, side=side, frames="plug-in-gait", measurements=WALK_MARKERS), **TOOLBOX)
        for i, joint in enumerate(("ankle", "knee", "hip")):
            for k in range(3):
                x, y = a.M[:, i, k], b.M[:, i, k]
                ok = np.isfinite(x) & np.isfinite(y)
                assert ok.sum() > 100
                r = np.corrcoef(x[ok], y[ok])[0, 1]
                assert r > 0.99, (side, joint, k, r)


def _rewrite(tmp_path, name, edit):
    import ezc3d

    c = ezc3d.c3d(str(WALK))
    units = c["parameters"]["ANALOG"]["UNITS"]["value"]  # 'mm/s²' is stored in a non-UTF-8 code page
    c["parameters"]["ANALOG"]["UNITS"]["value"] = [u.encode("ascii", "replace").decode() for u in units]
    edit(c)
    out = tmp_path / name
    c.write(str(out))
    return out


@needs_walk
def test_missing_measurements_one_error_naming_them(tmp_path):
    def drop(c):
        for k in ("RKneeWidth", "LAnkleWidth", "RStaticPlantFlex"):
            del c["parameters"]["PROCESSING"][k]

    p = _rewrite(tmp_path, "no_widths.c3d", drop)
    with pytest.raises(DataError) as e:
        gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)
    msg = str(e.value)
    assert "RKneeWidth" in msg and "RStaticPlantFlex" in msg and "no_widths.c3d" in msg and "--measurement" in msg
    assert "LAnkleWidth" not in msg  # the left leg is not the one asked for
    t = gidsym.read_c3d(p, side="right", frames="plug-in-gait",
                        measurements=dict(WALK_MARKERS, RKneeWidth=109.0, RStaticPlantFlex=0.31348953))
    assert any("left leg: no frames" in str(n) for n in t.notes)  # its LAnkleWidth is missing
    assert np.isfinite(t.R).any()


@needs_walk
def test_missing_marker_one_error_naming_it_and_its_users(tmp_path):
    def rename(c):
        labels = c["parameters"]["POINT"]["LABELS"]["value"]
        c["parameters"]["POINT"]["LABELS"]["value"] = [("XTHI" if x == "RTHI" else x) for x in labels]

    p = _rewrite(tmp_path, "no_rthi.c3d", rename)
    with pytest.raises(MarkerSetError) as e:
        gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)
    msg = str(e.value)
    assert "needs the marker(s) RTHI" in msg and "point '{S}KJC'" in msg and "plug-in-gait.toml:" in msg


@needs_walk
def test_marker_never_measured_is_one_error_naming_it(tmp_path):
    # RKNE labelled in the file but missing at every frame: was a silent all-NaN thigh (and a
    # run that "succeeded" with no moment at all), the note not naming the marker
    def blank(c):
        i = c["parameters"]["POINT"]["LABELS"]["value"].index("RKNE")
        c["data"]["points"][:3, i, :] = 0.0  # (0, 0, 0) and residual -1: missing
        c["data"]["points"][3, i, :] = -1.0

    p = _rewrite(tmp_path, "no_rkne.c3d", blank)
    with pytest.raises(MarkerSetError) as e:
        gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)
    msg = str(e.value)
    assert "RKNE (in the file, missing at all" in msg and "point '{S}KJC'" in msg and "plug-in-gait.toml:" in msg
    assert str(p) in msg


@needs_walk
def test_marker_gap_is_nan_frames_and_a_note(tmp_path):
    def gap(c):
        labels = c["parameters"]["POINT"]["LABELS"]["value"]
        i = labels.index("RTOE")
        c["data"]["points"][:3, i, 40:45] = 0.0  # (0, 0, 0): missing
        c["data"]["points"][3, i, 40:45] = -1.0

    p = _rewrite(tmp_path, "gap.c3d", gap)
    t = gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)
    bad = ~np.isfinite(t.R[:, 0]).all(axis=(1, 2))
    assert np.flatnonzero(bad).tolist() == list(range(40, 45))
    assert np.isfinite(t.R[:, 1:]).all(axis=(2, 3))[~np.isnan(C3DFile(WALK).points["RTHI"][:, 0])].all()
    assert any("right foot (plug-in-gait): 5 frame(s) without a frame (40–44): RTOE missing at 5" in str(n)
               for n in t.notes)  # names the marker and the frames (was "markers missing")


# -- marker-set files ------------------------------------------------------------------------------------------
GOOD = '''name = "t"
[points]
MASI = { midpoint = ["LASI", "RASI"] }
MPSI = { midpoint = ["LPSI", "RPSI"] }
"{S}HJC" = { regression = "bell", frame = "pelvis", origin = "MASI" }
"{S}KJC" = { midpoint = ["{S}KNE", "{S}KNM"] }
"{S}AJC" = { midpoint = ["{S}ANK", "{S}MED"] }
[segments.pelvis]
origin = "MASI"
primary = { axis = "Z", from = "LASI", to = "RASI" }
secondary = { axis = "X", from = "MPSI", to = "MASI" }
[segments.thigh]
origin = "{S}HJC"
primary = { axis = "Y", from = "{S}KJC", to = "{S}HJC" }
secondary = { axis = "lateral", from = "{S}KNM", to = "{S}KNE" }
[segments.shank]
origin = "{S}KJC"
primary = { axis = "Y", from = "{S}AJC", to = "{S}KJC" }
secondary = { axis = "lateral", from = "{S}MED", to = "{S}ANK" }
[segments.foot]
origin = "{S}AJC"
primary = { axis = "X", from = "{S}HEE", to = "{S}TOE" }
secondary = { axis = "Z", segment = "shank", along = "Z" }
'''


@pytest.mark.parametrize("old, new, match", [
    ('secondary = { axis = "lateral", from = "{S}KNM"', 'secondary = { axis = "sideways", from = "{S}KNM"',
     r"f\.toml:15: segment 'thigh': secondary: expected \{ axis = one of"),
    ('"{S}HJC" = { regression = "bell"', '"{S}HJC" = { regression = "hara"', r"f\.toml:5: point '\{S\}HJC': regression 'hara'"),
    ('"{S}KJC" = { midpoint', '"{S}KJC" = { middle', r"f\.toml:6: point '\{S\}KJC': expected exactly one of"),
    ("[segments.foot]", "[segments.toes]", r"f\.toml: segments: missing \['foot'\], unknown \['toes'\]"),
    ('secondary = { axis = "X", from = "MPSI"', 'secondary = { axis = "lateral", from = "MPSI"',
     r"f\.toml:11: segment 'pelvis': secondary: axis 'lateral' needs a side"),
    ('primary = { axis = "X", from = "{S}HEE"', 'primary = { axis = "Z", from = "{S}HEE"',
     r"f\.toml:23: segment 'foot': primary and secondary both give axis Z"),
    ('name = "t"', 'name = "t"\nunits = "mm"', r"f\.toml:2: unknown top-level key\(s\) \['units'\]"),
    ("origin = \"{S}KJC\"\n", "origin = \"{S}KJC\"\nrotate = [{ axis = \"Y\", angle = \"Twist\" }]\n",
     r"f\.toml:1[0-9]: segment 'shank': rotation angle 'Twist' is no measurement"),
    # wrong types where a point or marker name is expected (was a bare TypeError, no file or line)
    ('primary = { axis = "X", from = "{S}HEE", to = "{S}TOE" }', 'primary = { axis = "X", from = "{S}HEE", to = 5 }',
     r"f\.toml:22: segment 'foot': primary: 'to': expected a point or marker name, got 5"),
    ('"{S}KJC" = { midpoint = ["{S}KNE", "{S}KNM"] }', '"{S}KJC" = { offset = 7, toward = "{S}KNM", distance = 1.0 }',
     r"f\.toml:6: point '\{S\}KJC': 'offset': expected a point or marker name, got 7"),
    ('"{S}KJC" = { midpoint = ["{S}KNE", "{S}KNM"] }',
     '"{S}KJC" = { chord = "{S}KNE", joint = "{S}HJC", wand = "{S}THI", width = 60 }',
     r"f\.toml:6: point '\{S\}KJC': 'width': expected a measurement name, got 60"),
    # a string where a number is expected, a boolean taken as a number (was a bare ValueError at build time,
    # or true read as 1)
    ('"{S}KJC" = { midpoint = ["{S}KNE", "{S}KNM"] }',
     '"{S}KJC" = { offset = "{S}KNE", toward = "{S}KNM", distance = 10.0, scale = "half" }',
     r"f\.toml:6: point '\{S\}KJC': 'scale': expected a number, got 'half'"),
    ('"{S}KJC" = { midpoint = ["{S}KNE", "{S}KNM"] }',
     '"{S}KJC" = { offset = "{S}KNE", toward = "{S}KNM", distance = [true] }',
     r"f\.toml:6: point '\{S\}KJC': 'distance': expected a measurement name, a number \(mm\) or a list of them"),
    ('name = "t"', 'name = "t"\n[measurements]\noptional = { MarkerDiameter = true }',
     r"f\.toml:3: measurements.optional: expected name = number"),
    # {S} (one per side) in what is common to both sides (was: the file, without line nor segment)
    ('secondary = { axis = "X", from = "MPSI", to = "MASI" }', 'secondary = { axis = "X", from = "{S}PSI", to = "MASI" }',
     r"f\.toml:11: segment 'pelvis': secondary: '\{S\}PSI' has \{S\} \(one per side\), but the pelvis is one for both"),
    ('MASI = { midpoint = ["LASI", "RASI"] }', 'MASI = { midpoint = ["LASI", "{S}ASI"] }',
     r"f\.toml:3: point 'MASI': '\{S\}ASI' has \{S\} \(one per side\), but the point's name has none"),
])
def test_bad_markerset_file_one_clear_error(tmp_path, old, new, match):
    _refused_when_read(tmp_path, old, new, match)


def _refused_when_read(tmp_path, old, new, match):
    """GOOD with ``old`` replaced by ``new``, read: one MarkerSetError matching ``match``."""
    assert old in GOOD
    p = tmp_path / "f.toml"
    p.write_text(GOOD.replace(old, new, 1))
    with pytest.raises(MarkerSetError, match=match):
        load_markerset(p)


def test_markerset_unknown_marker_and_cycle():
    ms = parse_markerset(GOOD.replace('MASI = { midpoint = ["LASI", "RASI"] }', 'MASI = { midpoint = ["MPSI", "RASI"] }\n'
                                      'X1 = { midpoint = ["X2", "RASI"] }\nX2 = { midpoint = ["X1", "RASI"] }')
                         .replace('origin = "MASI"\nprimary', 'origin = "X1"\nprimary'), "c.toml")
    T = 2
    m = {n: np.random.default_rng(0).normal(size=(T, 3)) for n in ("LASI", "RASI", "LPSI", "RPSI")}
    with pytest.raises(MarkerSetError, match=r"c\.toml:[0-9]+: point 'X1' depends on itself \(X1 → X2 → X1\)"):
        build_leg(ms, m, {}, "right", T, where="trial.c3d")


def test_presets_and_mirroring_on_a_synthetic_leg():
    assert set(presets()) >= {"plug-in-gait", "isb"}
    ms = load_markerset("isb")
    # a standing subject, ICS = ISB axes (X forward, Y up, Z right); the left leg the mirror image
    base = {"ASI": (0.05, 1.0, 0.12), "PSI": (-0.1, 1.02, 0.05), "KNE": (0.0, 0.5, 0.14), "KNM": (0.0, 0.5, 0.04),
            "ANK": (-0.01, 0.08, 0.12), "MED": (0.0, 0.08, 0.05), "HEE": (-0.06, 0.03, 0.09), "TOE": (0.14, 0.03, 0.1)}
    m = {}
    for name, (x, y, z) in base.items():
        m["R" + name] = np.array([[x, y, z]])
        m["L" + name] = np.array([[x, y, -z]])
    legs = {sd: build_leg(ms, m, {}, sd, 1)[0] for sd in ("right", "left")}
    F = np.diag([1.0, 1.0, -1.0])  # reflection across the sagittal plane
    for seg in ("thigh", "shank", "foot"):
        R, L = legs["right"][f"R_{seg}"][0], legs["left"][f"R_{seg}"][0]
        assert np.allclose(L, F @ R @ F, atol=1e-14), seg  # mirrored axes, both right-handed
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-14) and np.linalg.det(L) == pytest.approx(1.0, abs=1e-14)
        assert R[1, 1] > 0.9  # Y proximal (up) while standing
        assert np.allclose(legs["left"][f"p_{seg}"][0], F @ legs["right"][f"p_{seg}"][0], atol=1e-15)
    assert np.allclose(legs["right"]["R_pelvis"][0], np.eye(3), atol=0.2)


@needs_walk
def test_cli_run_with_the_plug_in_gait_preset(tmp_path):
    from gidsym.cli import main

    out = tmp_path / "out"
    assert main(["run", str(WALK), "--out", str(out), "--preset", "lower_limb", "--frames", "plug-in-gait",
                 "--measurement", "MarkerDiameter=9.5", "--side", "right", "--no-plots"]) == 0
    assert (out / "walk_right.csv").is_file()
    assert main(["run", str(WALK), "--out", str(out), "--preset", "lower_limb", "--frames", str(tmp_path / "no.toml")]) == 2
    assert main(["run", str(WALK), "--out", str(out), "--preset", "lower_limb", "--frames", "plug-in-gait",
                 "--measurement", "MarkerDiameter"]) == 2


@needs_walk
def test_sacr_instead_of_psis_and_zero_means_computed(tmp_path):
    def sacr(c):
        labels = c["parameters"]["POINT"]["LABELS"]["value"]
        i, j = labels.index("RPSI"), labels.index("LPSI")
        pts = c["data"]["points"]
        pts[:3, i] = (pts[:3, i] + pts[:3, j]) / 2  # RPSI becomes SACR, their mid-point; LPSI is renamed away
        c["parameters"]["POINT"]["LABELS"]["value"] = [("SACR" if x == "RPSI" else "XPSI" if x == "LPSI" else x)
                                                       for x in labels]
        c["parameters"]["PROCESSING"]["InterAsisDistance"]["value"] = [0.0]

    p = _rewrite(tmp_path, "sacr.c3d", sacr)
    f = C3DFile(p)
    leg, notes = build_leg(load_markerset("plug-in-gait"), f.points, processing_values(f.params), "right", f.T,
                           WALK_MARKERS)
    ref, _ = build_leg(load_markerset("plug-in-gait"), C3DFile(WALK).points, processing_values(C3DFile(WALK).params),
                       "right", f.T, dict(WALK_MARKERS, InterAsisDistance=float(np.nanmedian(
                           np.linalg.norm(f.points["RASI"] - f.points["LASI"], axis=1)) * 1000)))
    for seg in SEGS:
        assert np.nanmax(np.abs(leg[f"R_{seg}"] - ref[f"R_{seg}"])) < 1e-6, seg  # float32 storage of SACR
        assert np.nanmax(np.abs(leg[f"p_{seg}"] - ref[f"p_{seg}"])) < 1e-6, seg
    text = " ".join(map(str, notes))
    assert "point MPSI from its fallback SACR" in text and "InterAsisDistance not in PROCESSING" in text


def test_angle_in_degrees_is_refused():
    ms = load_markerset("plug-in-gait")
    T = 2
    m = {n: np.random.default_rng(0).normal(size=(T, 3)) for n in
         ("LASI", "RASI", "LPSI", "RPSI", "RKNE", "RTHI", "RANK", "RTIB", "RTOE", "LKNE")}
    meas = dict(LegLength=900, KneeWidth=100, AnkleWidth=70, StaticPlantFlex=0.2, StaticRotOff=0.0, RTibialTorsion=15.0)
    with pytest.raises(DataError, match=r"RTibialTorsion = 15: .* exceeds π: degrees\?"):
        build_leg(ms, m, meas, "right", T)


@needs_walk
def test_a_misspelt_measurement_is_refused(walk_file):
    f = walk_file
    with pytest.raises(DataError, match=r"measurement\(s\) \['MarkerDiamter'\] given, but the marker set 'plug-in-gait'"):
        build_leg(load_markerset("plug-in-gait"), f.points, processing_values(f.params), "right", f.T,
                  {"MarkerDiamter": 9.5})


def test_offset_point_along_a_direction_by_measured_widths():
    text = GOOD.replace('"{S}KJC" = { midpoint = ["{S}KNE", "{S}KNM"] }',
                        '"{S}KJC" = { offset = "{S}KNE", toward = "{S}KNM", distance = ["KneeWidth", "MarkerDiameter"], '
                        'scale = 0.5 }').replace('name = "t"', 'name = "t"\n[measurements]\nrequired = ["KneeWidth"]\n'
                                                 'optional = { MarkerDiameter = 14.0 }')
    ms = parse_markerset(text, "o.toml")
    rng = np.random.default_rng(5)
    m = {n: rng.normal(size=(3, 3)) for n in ("LASI", "RASI", "LPSI", "RPSI", "RKNE", "RKNM", "RANK", "RMED", "RHEE", "RTOE")}
    leg, notes = build_leg(ms, m, {"RKneeWidth": 100.0}, "right", 3, {"InterAsisDistance": 250.0},
                           orientation=False)  # random markers: no leg
    d = np.linalg.norm(leg["p_shank"] - m["RKNE"], axis=1)
    assert np.allclose(d, 0.057, rtol=0, atol=1e-15)  # (100 + 14) / 2 mm
    u = (m["RKNM"] - m["RKNE"]) / np.linalg.norm(m["RKNM"] - m["RKNE"], axis=1, keepdims=True)
    assert np.allclose(leg["p_shank"], m["RKNE"] + 0.057 * u, rtol=0, atol=1e-15)
    text = "MarkerDiameter not in PROCESSING (as RMarkerDiameter or MarkerDiameter) nor given: 14 assumed"
    assert any(text in str(n) for n in notes)


@needs_walk
def test_measurements_given_where_no_marker_set_uses_them_are_refused():
    # read_c3d(measurements=) with the axis points (or the fixed marker recipe) ignored them silently
    for frames in ("axis-points", "markers"):
        with pytest.raises(InputError, match=r"measurements \['RKneeWidth'\] given, but frames='" + frames):
            gidsym.read_c3d(WALK, side="right", frames=frames, measurements={"RKneeWidth": 100.0})


@needs_walk
def test_a_length_of_zero_is_not_measured_and_a_negative_one_refused(tmp_path):
    # Vicon stores 0 for a measurement not entered: RKneeWidth = 0 gave a knee centre half a marker
    # from the knee marker, silently; a negative width likewise
    def zero(c):
        c["parameters"]["PROCESSING"]["RKneeWidth"]["value"] = [0.0]

    p = _rewrite(tmp_path, "zero_knee.c3d", zero)
    with pytest.raises(DataError, match=r"RKneeWidth are not in the file's PROCESSING group.*0 is stored for one not "
                                        r"entered"):
        gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)
    with pytest.raises(DataError, match=r"RKneeWidth = -100: the marker set 'plug-in-gait' .* reads it as a length "
                                        r"\(mm\): expected a positive value"):
        gidsym.read_c3d(WALK, side="right", frames="plug-in-gait", measurements=dict(WALK_MARKERS, RKneeWidth=-100.0))
    ok = gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=dict(WALK_MARKERS, RKneeWidth=109.0))
    assert np.isfinite(ok.R).any()


def test_cli_measurement_values_must_be_finite_and_given_once(tmp_path, capsys):
    from gidsym import cli

    for items, match in ((["RKneeWidth=nan"], "expected a finite number"),
                         (["RKneeWidth=100", "RKneeWidth=120"], "RKneeWidth given twice")):
        args = ["run", "--preset", "lower_limb", str(WALK), "--frames", "plug-in-gait", "-o", str(tmp_path / "o")]
        for it in items:
            args += ["--measurement", it]
        assert cli.main(args) == 2
        assert match in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


@pytest.mark.skipif(not (DATA / "dumas_sample").is_dir(), reason="the Dumas toolbox sample is absent")
def test_c3d_options_on_a_toolbox_folder_are_refused(tmp_path, capsys):
    # --frames, --static, --measurement... on a toolbox folder were ignored, the run "succeeded"
    from gidsym import cli

    folder = str(DATA / "dumas_sample" / "Lower_Limb_Gait")
    assert cli.main(["run", "--preset", "lower_limb", folder, "--frames", "plug-in-gait", "-o", str(tmp_path / "o"),
                     "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert "Lower_Limb_Gait" in err and "frames" in err and "apply to .c3d trials only" in err


# -- flipped, mirrored and degenerate frames (hostile inputs of other labs) ----------------------------------
def _standing(T=1, swap=None, frames=None):
    """A standing subject (ICS = ISB: X forward, Y up, Z right) for the 'isb' preset; the left leg
    the mirror image. ``swap``: two marker names whose positions are exchanged at ``frames``
    (all when None): a label swap."""
    base = {"ASI": (0.05, 1.0, 0.12), "PSI": (-0.1, 1.02, 0.05), "KNE": (0.0, 0.5, 0.14), "KNM": (0.0, 0.5, 0.04),
            "ANK": (-0.01, 0.08, 0.12), "MED": (0.0, 0.08, 0.05), "HEE": (-0.06, 0.03, 0.09), "TOE": (0.14, 0.03, 0.1)}
    m = {}
    for name, (x, y, z) in base.items():
        m["R" + name] = np.tile([x, y, z], (T, 1))
        m["L" + name] = np.tile([x, y, -z], (T, 1))
    if swap:
        a, b = swap
        sel = slice(None) if frames is None else frames
        m[a][sel], m[b][sel] = m[b][sel].copy(), m[a][sel].copy()
    return m


@pytest.mark.parametrize("swap, pair, who", [
    (("RASI", "RPSI"), "pelvis and thigh", "the pelvis or the thigh frame is flipped"),  # one ASIS/PSIS pair swapped
    (("RKNE", "RKNM"), "pelvis and thigh", "the thigh frame is flipped"),  # the epicondyles: between hip and knee
    (("RANK", "RMED"), "thigh and shank", "the shank frame is flipped")])  # malleoli (the foot's Z is the shank's:
#   its Y turns down)
def test_swapped_markers_flip_a_frame_one_error_naming_the_segments(swap, pair, who):
    # was: a frame turned by 180° about its long or its anterior axis, moments mirrored, silently
    ms = load_markerset("isb")
    m = _standing(4, swap)
    with pytest.raises(MarkerSetError, match=rf"right leg: {pair} frames point in opposite directions") as e:
        build_leg(ms, m, {}, "right", 4, where="lab.c3d")
    msg = str(e.value)
    assert "lab.c3d" in msg and "isb.toml:" in msg and "swapped" in msg and "°" in msg and who in msg
    legs, notes = build_leg(ms, _standing(4), {}, "right", 4)  # the same markers, not swapped: accepted
    assert not notes and np.isfinite(legs["R_thigh"]).all()


@pytest.mark.parametrize("swap", [{"RASI": "LASI", "LASI": "RASI"}, {"RASI": "RPSI", "RPSI": "RASI", "LASI": "LPSI",
                                                                     "LPSI": "LASI"}])
def test_a_marker_set_reads_the_pelvis_upside_down_is_refused_on_walk(tmp_path, swap):
    # walk.c3d with the ASIS labels swapped left/right, or the ASIS and PSIS swapped: the pelvis Y
    # axis pointed down and the run "succeeded" with hip moments of another sign
    from tests.lab.test_markerset import _rewrite as rewrite

    def relabel(c):
        labels = c["parameters"]["POINT"]["LABELS"]["value"]
        c["parameters"]["POINT"]["LABELS"]["value"] = [swap.get(x, x) for x in labels]

    p = rewrite(tmp_path, "swapped.c3d", relabel)
    with pytest.raises(MarkerSetError, match=r"pelvis and thigh frames point in opposite directions: .*the long \(Y\) "
                                             r"axes 1[5-7][0-9]° apart"):
        gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)


def test_a_label_swap_for_a_few_frames_is_nan_there_with_a_warning():
    ms = load_markerset("isb")
    m = _standing(20, ("RKNE", "RKNM"), slice(5, 8))
    leg, notes = build_leg(ms, m, {}, "right", 20)
    bad = ~np.isfinite(leg["R_thigh"]).all(axis=(1, 2))
    assert np.flatnonzero(bad).tolist() == [5, 6, 7]
    text = " ".join(map(str, notes))
    assert "mediolateral (Z) axes more than 90° apart at 3 frame(s) (5–7" in text and "RKNM" in text
    assert np.isfinite(leg["R_foot"]).all()  # the shank-foot pair is not concerned


DEGENERATE = GOOD.replace('secondary = { axis = "lateral", from = "{S}KNM", to = "{S}KNE" }',
                          'secondary = { axis = "lateral", from = "{S}KJC", to = "{S}THI" }')


def test_collinear_markers_give_no_frame_one_error_or_nan_frames():
    # the secondary direction along the primary one: was a NaN thigh at every frame, noted as
    # "markers missing" (they were not), or a frame spinning with the markers' noise
    ms = parse_markerset(DEGENERATE, "d.toml")
    T = 6
    m = _standing(T)
    hjc = build_leg(ms, dict(m, RTHI=m["RKNE"]), {}, "right", T, {"InterAsisDistance": 140.0})[0]["p_thigh"]
    kjc = (m["RKNE"] + m["RKNM"]) / 2
    on_line = kjc + 0.4 * (hjc - kjc)  # RTHI on the thigh's long axis
    with pytest.raises(MarkerSetError, match=r"d\.toml: the marker set 't': right thigh \(Y from RKJC to RHJC, lateral "
                                             r"from RKJC to RTHI \(d\.toml:1[0-9]\)\): its primary and secondary "
                                             r"directions are less than 2° apart at all 6 frames"):
        build_leg(ms, dict(m, RTHI=on_line), {}, "right", T, {"InterAsisDistance": 140.0}, where="d.toml")
    some = m["RKNE"].copy()
    some[2:4] = on_line[2:4]
    leg, notes = build_leg(ms, dict(m, RTHI=some), {}, "right", T, {"InterAsisDistance": 140.0})
    assert np.flatnonzero(~np.isfinite(leg["R_thigh"]).all(axis=(1, 2))).tolist() == [2, 3]
    assert any("less than 2° apart at 2 frame(s) (2–3" in str(n) for n in notes)
    assert np.isfinite(leg["R_shank"]).all()


@pytest.mark.parametrize("old, new, match", [
    ('secondary = { axis = "lateral", from = "{S}KNM", to = "{S}KNE" }',
     'secondary = { axis = "lateral", from = "{S}KNE", to = "{S}KNE" }',
     r"f\.toml:15: segment 'thigh': secondary: from and to are both '\{S\}KNE'"),
    ('secondary = { axis = "lateral", from = "{S}KNM", to = "{S}KNE" }',
     'secondary = { axis = "lateral", from = "{S}HJC", to = "{S}KJC" }',
     r"f\.toml:15: segment 'thigh': primary and secondary both run between"),
    ('secondary = { axis = "Z", segment = "shank", along = "Z" }', 'secondary = { axis = "Z", segment = "foot", along = "Z" }',
     r"f\.toml:23: segment 'foot': secondary: segment 'foot' along its own axis"),
])
def test_degenerate_directions_are_refused_when_read(tmp_path, old, new, match):
    _refused_when_read(tmp_path, old, new, match)


@needs_walk
@pytest.mark.parametrize("given, match", [
    ({"RKneeWidth": 10.9}, r"RKneeWidth = 10.9 \(given\): .* a person's KneeWidth is 30–250 mm: in cm\?"),
    ({"RLegLength": 0.884}, r"RLegLength = 0.884 \(given\): .* LegLength is 300–1400 mm: in m\?"),
    ({"MarkerDiameter": 0.0095}, r"MarkerDiameter = 0.0095 \(given\): .* in m\?"),
])
def test_a_measurement_in_cm_or_m_is_refused(given, match):
    # a knee width of 10.9 (cm) put the knee centre 12 mm from the marker instead of 59 mm, silently
    with pytest.raises(DataError, match=match):
        gidsym.read_c3d(WALK, side="right", frames="plug-in-gait", measurements=dict(WALK_MARKERS, **given))


@needs_walk
def test_a_leg_length_stored_in_m_is_refused_naming_processing(tmp_path):
    def metres(c):
        c["parameters"]["PROCESSING"]["RLegLength"]["value"] = [0.884]

    p = _rewrite(tmp_path, "leg_m.c3d", metres)
    with pytest.raises(DataError, match=r"RLegLength = 0.884 \(the file's PROCESSING group\).*in m\? give it in mm "
                                        r"\(--measurement RLegLength=VALUE\)"):
        gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)
    t = gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=dict(WALK_MARKERS, RLegLength=884.0))
    assert np.isfinite(t.R).any()  # the user's value replaces the stored one
    # under the general name too: the user's LegLength wins over the file's RLegLength (it lost,
    # and the run was refused for the stored value the user had replaced)
    g = gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=dict(WALK_MARKERS, LegLength=884.0))
    both = gidsym.read_c3d(p, side="right", frames="plug-in-gait",
                           measurements=dict(WALK_MARKERS, RLegLength=884.0, LLegLength=884.0))
    assert np.array_equal(g.R, both.R, equal_nan=True)  # LegLength is both legs' (the hip centres use both)


MARKERS = ("ASI", "PSI", "THI", "KNE", "TIB", "ANK", "HEE", "TOE")


@needs_walk
@pytest.mark.parametrize("rename", [lambda s, m: (s + m).lower(), lambda s, m: f"{s}.{m}", lambda s, m: f"{s}_{m}"])
def test_marker_names_differing_in_case_or_separators_are_the_same_markers(tmp_path, rename):
    # a lab writing 'rasi' or 'R.ASI': was "needs the marker(s) RASI, LASI..." with no hint
    def relabel(c):
        labels = c["parameters"]["POINT"]["LABELS"]["value"]
        c["parameters"]["POINT"]["LABELS"]["value"] = [rename(x[0], x[1:]) if x[1:] in MARKERS and x[0] in "RL" else x
                                                       for x in labels]

    p = _rewrite(tmp_path, "names.c3d", relabel)
    ref = gidsym.read_c3d(WALK, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)
    t = gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)
    assert np.array_equal(t.R, ref.R, equal_nan=True) and np.array_equal(t.p, ref.p, equal_nan=True)
    assert any(f"marker RASI is the trial's {rename('R', 'ASI')!r}" in str(n) for n in t.notes)


@needs_walk
def test_a_missing_marker_error_names_the_similar_labels(tmp_path):
    def relabel(c):
        labels = c["parameters"]["POINT"]["LABELS"]["value"]
        c["parameters"]["POINT"]["LABELS"]["value"] = [f"{x[0]}_{x[1:]}S" if x[1:] == "ASI" else x for x in labels]

    p = _rewrite(tmp_path, "asis.c3d", relabel)
    with pytest.raises(MarkerSetError, match=r"needs the marker\(s\) RASI, LASI.*Similar names: RASI: the trial has "
                                             r"'R_ASIS'; LASI: the trial has 'L_ASIS'"):
        gidsym.read_c3d(p, side="right", frames="plug-in-gait", measurements=WALK_MARKERS)


def test_two_labels_equal_but_for_case_are_not_guessed():
    from gidsym.lab.markerset import trial_label

    assert trial_label("RASI", {"rasi": 0, "R_ASI": 0}) == "rasi"  # case first
    assert trial_label("RASI", {"rasi": 0, "RAsi": 0}) is None  # which one?
    assert trial_label("RASI", {"R.ASI": 0, "R_ASI": 0}) is None
    assert trial_label("RASI", {"RASIS": 0}) is None  # another name: a hint in the error, not a guess


def test_orientation_check_accepts_deep_flexion_crouch_and_in_toeing_and_refuses_a_flip():
    """Legitimate postures pass check_orientation: a deep squat held (hip 115°, knee 130°), crouch
    gait with severe in-toeing (hip 50° flexed, 15° adducted, 50° internally rotated, knee
    60-90°, foot turned 30°); the pelvis turned 180° about its Z axis over the whole trial
    (ASIS and PSIS swapped) is refused. Frames built from rotations (ISB axes: X anterior, Y
    long, Z lateral)."""
    from gidsym.lab.markerset import MarkerSetError, check_orientation, load_markerset

    ms = load_markerset("plug-in-gait")
    T = 60

    def rot(axis, deg):
        c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
        i, j = [(1, 2), (2, 0), (0, 1)][axis]
        R = np.eye(3)
        R[i, i], R[i, j], R[j, i], R[j, j] = c, -s, s, c
        return R

    def leg(pelvis, thigh, shank, foot):
        d = {"R_pelvis": pelvis, "R_thigh": thigh, "R_shank": shank, "R_foot": foot}
        d.update({f"p_{k}": np.zeros((T, 3)) for k in ("pelvis", "thigh", "shank", "foot")})
        return d

    I = np.tile(np.eye(3), (T, 1, 1))
    th = np.tile(rot(2, 115), (T, 1, 1))
    sh = th @ rot(2, -130)
    out, notes = check_orientation(leg(I, th, sh, sh @ rot(2, 20)), "right", ms, "squat")
    assert not notes and not any(np.isnan(v).any() for v in out.values())
    knee = 75 + 15 * np.sin(np.linspace(0, 12, T))
    th = np.tile(rot(2, 50) @ rot(0, 15) @ rot(1, 50), (T, 1, 1))
    sh = np.array([t @ rot(2, -k) @ rot(1, 30) for t, k in zip(th, knee)])
    out, notes = check_orientation(leg(I, th, sh, sh @ rot(2, 30) @ rot(1, 30)), "right", ms, "crouch")
    assert not notes and not any(np.isnan(v).any() for v in out.values())
    th = np.tile(rot(2, 20), (T, 1, 1))
    with pytest.raises(MarkerSetError, match="pelvis and thigh frames point in opposite directions"):
        check_orientation(leg(np.tile(rot(2, 180), (T, 1, 1)), th, th, th), "right", ms, "flipped")
