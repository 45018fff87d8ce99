"""C3D files as other labs' systems write them (issue 9): each quirk on a file built with
ezc3d or patched from a copy of a shared sample, and the c3d.org sample01 encodings."""


import numpy as np
import pytest
from tests.helpers import DATA

from gidsym import DataError
from gidsym.lab.c3d import C3DFile, check_size

SAMPLE01 = DATA / "c3dorg_sample01"
WALK = DATA / "walk.c3d"
needs_sample01 = pytest.mark.skipif(not SAMPLE01.is_dir(), reason=f"{SAMPLE01} is absent (c3d.org sample01)")
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample)")
READABLE = ("pi", "pr", "vi", "vr")  # Intel and DEC, integer and real: ezc3d reads them


# -- 1. processor formats ---------------------------------------------------------------------------------
@needs_sample01
def test_sample01_every_readable_encoding_gives_the_same_numbers():
    files = {e: C3DFile(SAMPLE01 / f"Eb015{e}.c3d") for e in READABLE}
    ref = files["pi"]
    assert ref.T == 450 and ref.rate == 50 and ref.analog_rate == 200
    for e, f in files.items():
        assert f.T == ref.T and f.t0 == ref.t0 and list(f.points) == list(ref.points), e
        for name, xyz in ref.points.items():
            assert np.array_equal(f.points[name], xyz, equal_nan=True), (e, name)
        assert np.array_equal(f.analogs, ref.analogs, equal_nan=True), e
        wr, wf = ref.plate_data(20.0), f.plate_data(20.0)
        assert len(wr) == len(wf) == 2
        for a, b in zip(wr, wf):
            assert np.nanmax(np.abs(a.F[:, 2])) > 500  # nt: N (a walking subject of 82.7 kg)
            for k in ("F", "M", "cop", "free"):
                assert np.array_equal(getattr(a, k), getattr(b, k), equal_nan=True), (e, k)


@needs_sample01
def test_dec_integer_file_is_not_taken_for_a_truncated_real_one():
    for e in ("vi", "vr"):
        check_size(SAMPLE01 / f"Eb015{e}.c3d")  # complete: no error


@needs_sample01
@pytest.mark.parametrize("enc", ["si", "sr"])
def test_sgi_mips_file_one_clear_error(enc):
    with pytest.raises(DataError, match=r"Eb015%s\.c3d: SGI/MIPS \(big-endian\) C3D file" % enc):
        C3DFile(SAMPLE01 / f"Eb015{enc}.c3d")


@needs_sample01
def test_truncated_dec_file_is_still_refused(tmp_path):
    for e in ("vi", "vr"):
        raw = (SAMPLE01 / f"Eb015{e}.c3d").read_bytes()
        p = tmp_path / f"cut_{e}.c3d"
        p.write_bytes(raw[: len(raw) * 2 // 3])
        with pytest.raises(DataError, match="truncated or damaged: the header announces 450 frames"):
            C3DFile(p)


# -- helpers: walk.c3d rewritten with one quirk -------------------------------------------------------------
def rewrite(tmp_path, name, edit, src=None):
    """A copy of ``src`` (walk.c3d) with ``edit(c)`` applied to its ezc3d dict, written by ezc3d."""
    import ezc3d

    c = ezc3d.c3d(str(src or WALK))
    if "ANALOG" in c["parameters"]:  # 'mm/s²' is stored in a non-UTF-8 code page
        units = c["parameters"]["ANALOG"]["UNITS"]["value"]
        c["parameters"]["ANALOG"]["UNITS"]["value"] = [u.encode("ascii", "replace").decode() for u in units]
    edit(c)
    out = tmp_path / name
    c.write(str(out))
    return out


@pytest.fixture(scope="module")
def walk_right():
    import gidsym

    return gidsym.read_c3d(WALK, side="right")


def _same_loads(a, b, frames_off=0):
    """The same loads, except at ``frames_off`` frames at most (events placed a frame apart)."""
    assert sorted(a.loads) == sorted(b.loads)
    for k in a.loads:
        for f in ("cop", "grf", "grm"):
            x, y = getattr(a.loads[k], f), getattr(b.loads[k], f)
            differ = ~((x == y) | (np.isnan(x) & np.isnan(y))).all(axis=1)
            assert differ.sum() <= frames_off, (k, f, np.flatnonzero(differ))


# -- 2. events ---------------------------------------------------------------------------------------------
@needs_walk
def test_one_dimensional_event_times_are_minute_second_pairs(tmp_path, walk_right):
    import gidsym

    def flat(c):
        t = np.asarray(c["parameters"]["EVENT"]["TIMES"]["value"], float)
        c["parameters"]["EVENT"]["TIMES"]["value"] = t.T.ravel()  # [2N]: m0 s0 m1 s1 ...

    p = rewrite(tmp_path, "flat_events.c3d", flat)
    assert np.asarray(C3DFile(p).param("EVENT", "TIMES")).ndim == 1
    t = gidsym.read_c3d(p, side="right")
    for k, v in walk_right.events.items():
        assert np.allclose(t.events[k], v), k
    _same_loads(t, walk_right)


@needs_walk
@pytest.mark.parametrize("how", ["relative", "offset"])
def test_events_on_another_clock_are_shifted_and_noted(tmp_path, walk_right, how):
    """Relative to the trial's start (0 s at the first frame): shifted by the header's first
    frame; by an unexplained offset (+100 s): shifted to where the foot strikes meet the
    plates' contact onsets. Either way the loads are those of walk.c3d, and a note says so."""
    import gidsym

    t0 = walk_right.t0
    shift = -t0 if how == "relative" else 100.0

    def move(c):
        t = np.asarray(c["parameters"]["EVENT"]["TIMES"]["value"], float)
        sec = t[0] * 60 + t[1] + shift
        c["parameters"]["EVENT"]["TIMES"]["value"] = np.stack([np.zeros_like(sec), sec])

    p = rewrite(tmp_path, f"{how}.c3d", move)
    t = gidsym.read_c3d(p, side="right")
    for k, v in walk_right.events.items():
        assert np.allclose(t.events[k], v, atol=0.011), (k, t.events[k], v)
    notes = " ".join(n.text for n in t.notes)
    assert ("relative to the trial's start" in notes) if how == "relative" else ("contact onsets" in notes)
    # the offset found from the plates' onsets is good to a frame: a frame's difference at the events
    _same_loads(t, walk_right, frames_off=0 if how == "relative" else 4)


@needs_walk
def test_events_outside_the_trial_on_no_clock_are_dropped_with_a_warning(tmp_path):
    import gidsym

    def move(c):
        t = np.asarray(c["parameters"]["EVENT"]["TIMES"]["value"], float)
        t[1, :3] += 180.0  # three events far outside, the others kept
        c["parameters"]["EVENT"]["TIMES"]["value"] = t

    p = rewrite(tmp_path, "far.c3d", move)
    t = gidsym.read_c3d(p, side="right")
    w = [n.text for n in t.notes if n.level == "warning" and "on no clock" in n.text]
    assert len(w) == 1 and w[0].count(" s,") + 1 == 3
    assert sum(len(v) for v in t.events.values()) == 5


# -- 3. plate channels whose unit label is not a force -----------------------------------------------------
def _relabel(c, unit=None, factor=1.0):
    units = list(c["parameters"]["ANALOG"]["UNITS"]["value"])
    c["parameters"]["ANALOG"]["UNITS"]["value"] = [unit or u if i < 24 else u for i, u in enumerate(units)]
    if factor != 1.0:
        c["data"]["analogs"] = np.asarray(c["data"]["analogs"], float) * factor


@needs_walk
def test_volt_labelled_plates_scaled_to_newtons_are_read_as_newtons(tmp_path, walk_right):
    import gidsym

    p = rewrite(tmp_path, "volts.c3d", lambda c: _relabel(c, "V"))
    t = gidsym.read_c3d(p, side="right")
    _same_loads(t, walk_right)
    notes = [n.text for n in t.notes if "are not force/moment units" in n.text]
    assert len(notes) == 4 and "× the body weight (73.4 kg)" in notes[0] and "taken as N and N·mm" in notes[0]


@needs_walk
def test_volt_labelled_plates_in_volts_are_refused_then_overridden(tmp_path, walk_right):
    import gidsym

    p = rewrite(tmp_path, "volts_raw.c3d", lambda c: _relabel(c, "V", 1e-3))
    with pytest.raises(DataError, match=r"force plate\(s\) 1, 2, 3, 4: .*'V'.* peak vertical force is .* "
                                        r"expected .*--plate-units"):
        gidsym.read_c3d(p, side="right")
    t = gidsym.read_c3d(p, side="right", plate_units="kN,Nm")  # 1e-3 of N is kN; of N·mm, N·m
    assert any("overridden" in n.text for n in t.notes)
    for k, ld in walk_right.loads.items():
        assert np.allclose(t.loads[k].grf, ld.grf, rtol=1e-6, atol=1e-6, equal_nan=True), k


def test_plate_units_spec_is_checked():
    from gidsym.lab.forceplate import parse_plate_units

    assert parse_plate_units("N", 1e-3) == {"force": 1.0, "moment": 1e-3, "length": 1e-3}
    assert parse_plate_units("nt,ntmm", 1.0)["moment"] == 1e-3
    with pytest.raises(DataError, match="plate units 'V'"):
        parse_plate_units("V", 1e-3)


# -- 4. body mass and height -------------------------------------------------------------------------------
def _no_subject(c):
    for k in ("Bodymass", "Height"):
        c["parameters"]["PROCESSING"].pop(k, None)


@needs_walk
@needs_sample01
def test_body_mass_given_from_the_file_or_a_static_trial(tmp_path):
    import gidsym

    p = rewrite(tmp_path, "nomass.c3d", _no_subject)
    t = gidsym.read_c3d(p, side="right")
    assert t.body_mass is None and t.height is None
    assert any(n.level == "warning" and "no body mass" in n.text and "--body-mass" in n.text for n in t.notes)
    with pytest.raises(DataError, match="--body-mass"):
        gidsym.process(t)
    t = gidsym.read_c3d(p, side="right", body_mass=70.0, height=1.7)
    assert (t.body_mass, t.height) == (70.0, 1.7)
    assert any(n.text == "body mass 70 kg: given" for n in t.notes)
    t = gidsym.read_c3d(p, side="right", static=SAMPLE01 / "Eb015pi.c3d")  # SUBJECT:WEIGHT 82.7, HEIGHT 1.63
    assert abs(t.body_mass - 82.7) < 1e-4 and abs(t.height - 1.63) < 1e-6
    assert any("from the static trial Eb015pi.c3d (SUBJECT:WEIGHT)" in n.text for n in t.notes)
    t = gidsym.read_c3d(WALK, side="right", body_mass=80.0)
    assert t.body_mass == 80.0 and any("the file's PROCESSING:Bodymass says 73.4" in n.text for n in t.notes)
    t = gidsym.read_c3d(WALK, side="right")
    assert any("body mass 73.4 kg: from the file (PROCESSING:Bodymass)" in n.text for n in t.notes)


@needs_sample01
def test_subject_group_is_read():
    f = C3DFile(SAMPLE01 / "Eb015vr.c3d")
    assert f.body_mass_source()[1] == "SUBJECT:WEIGHT" and abs(f.height() - 1.63) < 1e-6


# -- 4 and 7 through gidsym run: --body-mass, both legs, a leg that cannot be built ------------------------
@needs_walk
def test_run_both_legs_with_body_mass_and_a_leg_lost(tmp_path, capsys):
    from gidsym import cli

    def edit(c):
        _no_subject(c)
        labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
        c["parameters"]["POINT"]["LABELS"]["value"] = ["LFOX" if x == "LFOO" else x for x in labels]

    p = rewrite(tmp_path, "w.c3d", edit)
    out = tmp_path / "out"
    assert cli.main(["run", "--preset", "lower_limb", str(p), "-o", str(out), "--no-plots"]) != 0
    err = capsys.readouterr().err
    assert "no body mass in the trial" in err and "--body-mass" in err and not (out.exists() and any(out.iterdir()))
    rc = cli.main(["run", "--preset", "lower_limb", str(p), "-o", str(out), "--no-plots", "--body-mass", "73.4",
                   "--height", "1.64", "--plate-units", "N,Nmm"])
    cap = capsys.readouterr()
    assert rc == 0, cap.err
    assert sorted(x.name for x in out.iterdir()) == ["w_right.csv", "w_right.sto", "w_right_notes.txt"]
    assert "left leg not processed: " in cap.out and "LFOO" in cap.out
    notes = (out / "w_right_notes.txt").read_text()
    assert "body mass 73.4 kg: given" in notes and "overridden: plate_units 'N,Nmm'" in notes
    assert cli.main(["run", "--preset", "lower_limb", str(WALK), "-o", str(tmp_path / "both"), "--no-plots"]) == 0
    assert sorted(x.name for x in (tmp_path / "both").iterdir()) == sorted(
        f"walk_{s}{x}" for s in ("right", "left") for x in (".csv", ".sto", "_notes.txt"))


# -- 5. the default cycle has a plate under its stance -------------------------------------------------------
@needs_walk
def test_default_cycle_is_one_with_a_plate_under_its_stance():
    import dataclasses

    import gidsym
    from gidsym.lab.outputs import cycle_window, plate_cycles, result_cycle

    t = gidsym.read_c3d(WALK, side="right", edge_contacts="keep")  # plate 1 under the second stance (cut by the end)
    ev = dict(t.events)
    ev["Right Foot Strike"] = [1.6605, 2.74, 3.72]
    loads = {k: v for k, v in t.loads.items() if k != "plate4"}  # the first stance (1.66–2.36 s) off the plates
    t2 = dataclasses.replace(t, events=ev, loads=loads, notes=[])
    r = gidsym.process(t2)
    assert [round(c.start, 2) for c in plate_cycles(r)] == [2.74]
    assert round(result_cycle(r).start, 2) == 2.74 and round(cycle_window(r)[0], 2) == 2.74
    assert round(cycle_window(r, 0)[0], 2) == 1.66  # an explicit choice is kept
    assert round(result_cycle(r, plated=False).start, 2) == 1.66


# -- 8. plausibility ----------------------------------------------------------------------------------------
@needs_walk
def test_point_units_m_over_millimetres_is_refused(tmp_path):
    import gidsym

    def metres(c):
        c["parameters"]["POINT"]["UNITS"]["value"] = ["m"]

    p = rewrite(tmp_path, "m.c3d", metres)
    with pytest.raises(DataError, match=r"right shank .* m long with POINT:UNITS 'm': expected 0.15–0.8 m; "
                                        r"the data look like mm"):
        gidsym.read_c3d(p, side="right")


# -- 6. which foot is on which plate -------------------------------------------------------------------------
def _patched_walk(tmp_path, name, heel=None, drop=(), ramp=10):
    """A copy of walk.c3d with ``heel = (label, frames, xyz m)`` moved and the points whose
    labels start with one of ``drop`` removed. The heel is moved there and back over ``ramp``
    frames on each side (linear blends with its own path, ~9 m/s for walk.c3d's 0.9 m), not in
    one frame: a marker teleported is an implausible sample, made missing (gidsym.lab.plausibility)."""

    def edit(c):
        P = c["parameters"]["POINT"]
        labels = [s.split(":")[-1] for s in P["LABELS"]["value"]]
        if heel is not None:
            lab, ks, xyz = heel
            pts = c["data"]["points"]
            i, target = labels.index(lab), np.asarray(xyz, float) * 1000.0  # mm
            pts[:3, i, ks] = target[:, None]
            T = pts.shape[2]
            for k in range(1, ramp + 1):
                w = 1 - k / (ramp + 1)  # the weight of the moved position
                for f in (ks[0] - k, ks[-1] + k):
                    if 0 <= f < T:
                        pts[:3, i, f] = w * target + (1 - w) * pts[:3, i, f]
        if drop:
            keep = [i for i, lab in enumerate(labels) if not lab.startswith(tuple(drop))]
            c["data"]["points"] = c["data"]["points"][:, keep, :]
            for key in ("LABELS", "DESCRIPTIONS"):
                if key in P and len(P[key]["value"]) == len(labels):
                    P[key]["value"] = [P[key]["value"][i] for i in keep]
            for key in ("residuals", "camera_masks"):
                c["data"]["meta_points"][key] = c["data"]["meta_points"][key][:, keep, :]

    return rewrite(tmp_path, name, edit)


LEFT_ONLY = ("R",)  # RHEE, RTOE, RFEO...: the right leg cannot be built, its foot unseen


@needs_walk
def test_foot_with_its_heel_on_a_plate_edge_gets_no_load_and_a_note(tmp_path):
    from gidsym.lab.c3d import read_c3d
    # left stance frames 15–28 are off the plates while the right foot loads plate 4 (y −0.513…−0.005);
    # the left heel put on plate 4's edge (x = −0.232), the right leg gone: before, the left foot got plate 4
    ks = np.arange(15, 29)
    p = _patched_walk(tmp_path, "edge.c3d", heel=("LHEE", ks, (-0.232, -0.10, 0.05)), drop=LEFT_ONLY)
    t = read_c3d(p, side="left")
    ld = t.loads.get("plate4")
    if ld is not None:
        assert not np.any(np.nan_to_num(ld.grf[ks]) != 0)  # NaN or nothing, never the right foot's load
    assert any("plate4" in n.text and "frames 15–28" in n.text and "CoP not under it" in n.text for n in t.notes)


@needs_walk
@pytest.mark.parametrize("side", ["right", "left"])
def test_other_leg_missing_leaves_this_foot_loads_unchanged(tmp_path, side):
    from gidsym.lab.c3d import read_c3d
    both = read_c3d(WALK, side=side)
    p = _patched_walk(tmp_path, "one_leg.c3d", drop=("L",) if side == "right" else ("R",))
    one = read_c3d(p, side=side)
    assert sorted(one.loads) == sorted(both.loads)
    for name, ld in both.loads.items():
        for k in ("grf", "grm", "cop"):
            assert np.array_equal(getattr(one.loads[name], k), getattr(ld, k), equal_nan=True), (name, k)


@needs_walk
def test_other_leg_not_built_but_its_foot_markers_present(tmp_path):
    from gidsym.lab.c3d import read_c3d
    both = read_c3d(WALK, side="right")
    p = _patched_walk(tmp_path, "no_lfeo.c3d", drop=("LFEO",))
    one = read_c3d(p, side="right")
    assert any("LHEE and LTOE" in n.text for n in one.notes)
    for name, ld in both.loads.items():
        assert np.array_equal(one.loads[name].grf, ld.grf, equal_nan=True), name


@needs_walk
def test_plates_override_puts_each_plate_on_the_named_foot():
    from gidsym.lab.c3d import read_c3d
    t = read_c3d(WALK, side="right", plates="4=right,2=left")
    assert sorted(t.loads) == ["plate1", "plate4"]
    d = t.loads["plate4"]
    assert np.all(np.isfinite(d.grf)) and np.count_nonzero(np.any(d.grf != 0, axis=1)) == 70
    assert any("plate4: on the right foot" in n.text and "plates= given" in n.text for n in t.notes)
    assert any("plate1: on no foot" in n.text for n in t.notes)
    # plate 1 (not named) is loaded 123–220 and the right foot stands over it 123–200 (its stance
    # by the events, 2 frames of slack): its load is not applied, and the right foot's is unknown
    # there (NaN, noted), never the zero of a swing phase
    assert not np.any(np.nan_to_num(t.loads["plate1"].grf) != 0)
    assert np.array_equal(np.flatnonzero(np.isnan(t.loads["plate1"].grf).any(axis=1)), np.arange(123, 201))
    assert any("plate1: loaded at 78 frame(s) (frames 123–200) while the right foot stands over it" in n.text
               and "no foot (not named in plates=)" in n.text and n.level == "warning" for n in t.notes)
    left = read_c3d(WALK, side="left", plates={1: "left", 2: "left"}, edge_contacts="keep")
    assert np.count_nonzero(np.any(np.nan_to_num(left.loads["plate1"].grf) != 0, axis=1)) == 98
    # by default plate 1's contact (123–220, cut by the end of the recording) is not used: NaN on the named foot
    left = read_c3d(WALK, side="left", plates={1: "left", 2: "left"})
    assert np.all(np.isnan(left.loads["plate1"].grf[123:221])) and not np.any(left.loads["plate1"].grf[:123])
    with pytest.raises(DataError, match="item '5'='right': expected PLATE=SIDE with PLATE 1–4"):
        read_c3d(WALK, side="right", plates="5=right")


# -- 8. plate geometry and forces beyond a person's ------------------------------------------------------------
def test_non_rectangular_corners_name_the_plate_and_the_corner():
    from gidsym.lab import forceplate as fp

    C = np.array([[-0.232, 1.019, 0], [0.232, 1.019, 0], [0.232, 0.511, 0], [-0.232, 0.511, 0]])
    fp.Plate(1, 2, C + [[0, 0, 0], [0, 0.004, 0], [0, 0, 0], [0, 0, 0]], np.zeros(3))  # 4 mm: measured corners
    bad = C.copy()
    bad[1, :2] += 0.03
    with pytest.raises(fp.PlateGeometryError, match=r"force plate 3: CORNERS are not a rectangle: corner 2 "
                       r"\[0\.262, 1\.049, 0\.0\] m is 42\.4 mm from where the other three corners put it"):
        fp.Plate(3, 2, bad, np.zeros(3))
    assert issubclass(fp.PlateGeometryError, DataError)


@needs_walk
def test_a_plate_with_a_moved_corner_is_ignored_with_a_warning(tmp_path, walk_right):
    def move(c):
        c["parameters"]["FORCE_PLATFORM"]["CORNERS"]["value"][:2, 1, 3] += 30.0  # plate 4, corner 2, mm

    from gidsym.lab.c3d import read_c3d

    t = read_c3d(rewrite(tmp_path, "corner.c3d", move), side="right")
    assert any(n.level == "warning" and n.text.startswith("force plate 4: CORNERS are not a rectangle: corner 2")
               and "the plate is ignored" in n.text for n in t.notes)
    assert "plate4" not in t.loads and "plate4" in walk_right.loads
    # the right foot's stance on plate 4 (frames 15–84) is now unmeasured: NaN, never zero
    assert np.isnan(t.loads["unmeasured"].grf[20:80]).all()
    assert np.array_equal(t.loads["plate1"].grf, walk_right.loads["plate1"].grf, equal_nan=True)


@needs_walk
def test_forces_beyond_five_body_weights_are_noted(tmp_path, walk_right):
    from gidsym.lab.c3d import read_c3d

    assert not any("more than 5 body weights" in n.text for n in walk_right.notes)
    t = read_c3d(WALK, side="right", body_mass=12.0)  # ~8 × the weight of 12 kg
    hits = [n for n in t.notes if "more than 5 body weights" in n.text]
    assert hits and all(n.level == "warning" for n in hits)
    assert any(n.text.startswith("force plate 4: peak vertical force") for n in hits)


@needs_walk
def test_moments_plot_draws_each_plated_cycle_and_their_mean_sd(monkeypatch):
    import dataclasses

    import gidsym
    from gidsym.lab import plots
    from gidsym.lab.outputs import joint_wrench, plate_cycles, time_normalise

    t = gidsym.read_c3d(WALK, side="right")
    ev = dict(t.events)
    ev["Right Foot Strike"] = [1.6605, 2.2, 2.74]  # two cycles, each stance on a plate (4, then 1)
    r = gidsym.process(dataclasses.replace(t, events=ev, notes=[]))
    cycles = plate_cycles(r)
    assert len(cycles) == 2
    seen = {}
    real = plots.curves_figure

    def spy(curves, *a, **k):
        seen.update(curves=curves, std=a[2] if len(a) > 2 else k.get("std"), each=k.get("each"), title=k.get("title"))
        return real(curves, *a, **k)

    monkeypatch.setattr(plots, "curves_figure", spy)
    assert plots.moments_png(r).startswith(b"\x89PNG")
    M = joint_wrench(r, "jcs", "non-orthogonal")["M"] / r.trial.body_mass
    M[:, 0] = M[:, 0][:, [0, 2, 1]]  # by plane (convention 'axes'): the ankle's (zyx) e1 e3 e2
    each = np.stack([time_normalise(M, r.time, c.start, c.end, 101) for c in cycles])
    assert seen["each"].shape == each.shape and np.allclose(seen["each"], each, equal_nan=True)
    assert np.allclose(seen["curves"], np.nanmean(each, axis=0), equal_nan=True)
    assert np.allclose(seen["std"], np.nanstd(each, axis=0, ddof=1), equal_nan=True)
    assert "2 plated cycles" in seen["title"]
    plots.moments_png(r, cycle=0)  # an explicit choice: that cycle alone
    assert seen["each"] is None
