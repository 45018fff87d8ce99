"""Implausible marker samples (gidsym.lab.plausibility): jumps no body point makes are found,
real trials are left alone, and a corrupt sample read from a C3D file is a missing one."""

import numpy as np
import pytest
from tests.helpers import DATA

import gidsym
from gidsym import DataError
from gidsym.lab.plausibility import MAX_SPEED, check_point, implausible, implausible_samples

WALK = DATA / "walk.c3d"
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample; CI has it)")
RATE = 100.0


def _walking_point(T=300):
    """A heel-like path at 100 Hz: forward at 1.3 m/s with a swing bump, speeds below 5 m/s."""
    t = np.arange(T) / RATE
    return np.stack([1.3 * t + 0.3 * np.sin(2 * np.pi * t), 0.05 * np.cos(4 * t), 0.1 + 0.08 * np.sin(2 * np.pi * t) ** 2],
                    axis=1)


def test_spikes_blocks_and_swaps_are_found_and_nothing_else():
    x = _walking_point()
    assert not implausible(x, RATE).any()
    y = x.copy()
    y[50, 0] = 1e5  # 1e8 mm: one frame
    y[120:125] += [0.0, 0.0, 2.0]  # a 5-frame block 2 m up (200 m/s in and out)
    y[280:] = x[280:] + [0.5, 0.0, 0.0]  # a label swap for the last 20 frames (0.5 m: 50 m/s)
    y[200, 2] = np.inf
    bad = implausible(y, RATE)
    assert np.array_equal(np.flatnonzero(bad), np.r_[50, 120:125, 200, 280:300])
    # a gap: the step across it counts its frames (1 m in 0.5 s: 2 m/s), and a NaN is not a jump
    g = x.copy()
    g[100:150] = np.nan
    g[150:] += [0.5, 0.0, 0.0]
    assert not implausible(g, RATE).any()
    # a fast real motion just below the limit passes, just above it is a jump
    fast = np.zeros((50, 3))
    fast[:, 0] = np.arange(50) * (0.99 * MAX_SPEED / RATE)
    assert not implausible(fast, RATE).any()
    fast[25:, 0] += 0.02 * MAX_SPEED / RATE  # one step at 1.01 × the limit: two pieces of 25
    # ... neither a quarter of the other: both kept, the step reported (frame 25), nothing blanked
    bad, left = check_point(fast, RATE)
    assert not bad.any() and left.tolist() == [25]


def _all_c3d():
    return sorted(DATA.rglob("*.c3d")) if DATA.is_dir() else []


@pytest.mark.skipif(not _all_c3d(), reason=f"no C3D files under {DATA}")
def test_no_sample_of_the_real_trials_is_flagged():
    # every C3D file of the project's data that ezc3d reads (walk.c3d, c3d.org sample01 in
    # Intel/DEC integer/real; the SGI files are refused by design): no position flagged
    from gidsym.lab.c3d import C3DFile

    read = 0
    for p in _all_c3d():
        try:
            f = C3DFile(p)
        except DataError as e:
            assert "SGI/MIPS" in str(e), p
            continue
        read += 1
        assert f.implausible == {}, (p, f.implausible)
    assert read >= 1


@needs_walk
def test_a_corrupt_sample_in_a_c3d_file_is_a_missing_sample(tmp_path):
    # RTIO (the tibia origin: the ankle, the shank's frame) at 1e8 mm in frame 50. Reference
    # written independently: the same sample stored as missing (0, 0, 0). The results must be
    # the missing-sample ones, bit for bit, with a note naming the point and the frame; before,
    # every frame's moments changed (through the filter) and nothing was said.
    from tests.lab.test_c3d_quirks import rewrite

    def edit(value):
        def f(c):
            i = [str(s) for s in c["parameters"]["POINT"]["LABELS"]["value"]].index("RTIO")
            c["data"]["points"][:3, i, 50] = value
        return f

    bad = gidsym.read_c3d(rewrite(tmp_path, "spike.c3d", edit([1e8, 0.0, 0.0])))
    gap = gidsym.read_c3d(rewrite(tmp_path, "gap.c3d", edit([0.0, 0.0, 0.0])))
    assert any(n.level == "warning" and "point 'RTIO': 1 sample(s) (frames 50) step faster than 40 m/s" in n.text
               for n in bad.notes)
    assert np.isnan(bad.p[50, 0]).all() and np.isfinite(bad.p[49, 0]).all()
    rb, rg = gidsym.process(bad), gidsym.process(gap)
    assert np.array_equal(rb.M, rg.M, equal_nan=True) and np.array_equal(rb.F, rg.F, equal_nan=True)
    assert np.isnan(rb.M[50]).all() and np.nanmax(np.abs(rb.M)) < 3 * bad.body_mass


def test_a_wrong_scale_is_not_taken_for_corrupt_samples():
    # metres over millimetre data: every step 1000 times too long (median step ~1300 m/s): left
    # as it is (the unit check names the unit); a point with a few bad samples is corrected
    x = _walking_point()
    spiky = x.copy()
    spiky[[30, 90, 150]] += 3.0
    flagged, erratic, fast = implausible_samples({"mm_as_m": 1000 * x, "ok": x, "spiky": spiky}, RATE)
    assert set(flagged) == {"spiky"} and flagged["spiky"].tolist() == [30, 90, 150]
    assert set(erratic) == {"mm_as_m"} and erratic["mm_as_m"] > 10 * MAX_SPEED and fast == {}


def test_spikes_in_short_tracks_and_many_spikes_are_corrected():
    # before, a point with more than 5 % of its steps jumps was taken for a wrong scale: one
    # spike in 30 frames (2 jumps of 29 steps) or 8 spikes in 300 (16 of 299) stayed in
    short = _walking_point(30)
    y = short.copy()
    y[12] = [100.0, 0.0, 0.0]  # 100 m
    flagged, erratic, fast = implausible_samples({"p": y}, RATE)
    assert erratic == {} and fast == {} and flagged["p"].tolist() == [12]
    x = _walking_point()
    y = x.copy()
    spikes = [10, 45, 80, 120, 160, 200, 240, 290]
    y[spikes] += [0.0, 1.5, 0.0]  # 1.5 m: 150 m/s in and out
    flagged, erratic, fast = implausible_samples({"p": y}, RATE)
    assert erratic == {} and fast == {} and flagged["p"].tolist() == spikes
    # the corrected track is the original one with those frames missing
    z = y.copy()
    z[flagged["p"]] = np.nan
    assert np.array_equal(np.isnan(z).any(axis=1), np.isin(np.arange(300), spikes))


def test_a_long_stretch_after_a_fast_step_is_kept_and_reported():
    # a club-head-like marker: one swing step at 45 m/s, 100 frames before and 200 after; the
    # shorter piece is half the longer: not a corrupt stretch, kept with the step reported
    x = _walking_point()
    y = x.copy()
    y[100:] += [0.45, 0.0, 0.0]
    flagged, erratic, fast = implausible_samples({"club": y}, RATE)
    assert flagged == {} and erratic == {} and fast["club"].tolist() == [100]
    # a label swap over the last 60 frames (a quarter of 240 at most): blanked; 61 frames: kept
    for n, blanked in ((60, True), (61, False)):
        s = x.copy()
        s[-n:] += [0.5, 0.0, 0.0]
        bad, left = check_point(s, RATE)
        assert (np.flatnonzero(bad).tolist() == list(range(300 - n, 300))) == blanked and bad.any() == blanked
        assert left.tolist() == ([] if blanked else [300 - n])
    # short blocks and inf stay flagged within a track that also has a long kept stretch
    s = y.copy()
    s[150:153] += [0.0, 0.0, 2.0]
    s[250, 1] = np.inf
    bad, left = check_point(s, RATE)
    assert np.flatnonzero(bad).tolist() == [150, 151, 152, 250] and left.tolist() == [100]


@needs_walk
def test_a_fast_step_in_a_c3d_file_is_reported_not_blanked(tmp_path):
    # RTIO shifted by 0.5 m (50 m/s at 100 Hz) from frame 100 to the end (121 frames of 221):
    # no sample is made missing, a warning names the point and the frame
    from tests.lab.test_c3d_quirks import rewrite

    def edit(c):
        i = [str(s) for s in c["parameters"]["POINT"]["LABELS"]["value"]].index("RTIO")
        c["data"]["points"][0, i, 100:] += 500.0  # mm

    t = gidsym.read_c3d(rewrite(tmp_path, "shift.c3d", edit), require_plates=False)
    assert any(n.level == "warning" and "point 'RTIO': step(s) faster than 40 m/s into frames 100 " in n.text
               for n in t.notes), [n.text for n in t.notes if n.level == "warning"]
    assert not any("point 'RTIO': 1 sample" in n.text or "'RTIO': 12" in n.text for n in t.notes)


@needs_walk
def test_a_point_at_a_wrong_scale_in_a_c3d_file_is_left_with_the_unit_warning(tmp_path):
    # LTHI2 (a left thigh marker, not used for the right leg's frames) × 1000: every step 1000
    # times too long. Reference: the file's own values × 1000, unchanged (no sample blanked)
    from tests.lab.test_c3d_quirks import rewrite

    def edit(c):
        i = [str(s) for s in c["parameters"]["POINT"]["LABELS"]["value"]].index("LTHI2")
        c["data"]["points"][:3, i, :] *= 1000.0

    from gidsym.lab.c3d import C3DFile

    p = rewrite(tmp_path, "scaled.c3d", edit)
    f, ref = C3DFile(p), C3DFile(WALK)
    assert "LTHI2" in f.erratic and "LTHI2" not in f.implausible and f.implausible == {}
    assert np.allclose(f.points["LTHI2"], 1000 * ref.points["LTHI2"], rtol=1e-6, equal_nan=True)
    t = gidsym.read_c3d(p, side="right")
    assert any(n.level == "warning" and "1 point(s) whose median step speed is above 40 m/s: LTHI2 (" in n.text
               and "check POINT:UNITS" in n.text for n in t.notes)
