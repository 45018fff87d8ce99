"""Implausible marker samples (gidsym.lab.plausibility): jumps no body point makes are found,
real trials are left alone, and a corrupt sample read from a C3D file is a missing one."""

import numpy as np
import pytest
from tests.helpers import DATA

import gidsym
from gidsym import DataError
from gidsym.lab.plausibility import MAX_SPEED, implausible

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
    fast[25:, 0] += 0.02 * MAX_SPEED / RATE  # one step at 1.01 × the limit: two pieces of 25, the first trusted
    assert np.array_equal(np.flatnonzero(implausible(fast, RATE)), np.arange(25, 50))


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
    # metres over millimetre data: every step 1000 times too long, all of them jumps; a point
    # with more than 5 % of its steps jumps is left as it is (the unit check names the unit),
    # a point with a few bad samples is corrected
    from gidsym.lab.plausibility import implausible_samples

    x = _walking_point()
    spiky = x.copy()
    spiky[[30, 90, 150]] += 3.0  # 3 of 299 steps pairs: 6 jumps, 2 %
    flagged, erratic = implausible_samples({"mm_as_m": 1000 * x, "ok": x, "spiky": spiky}, RATE)
    assert set(flagged) == {"spiky"} and flagged["spiky"].tolist() == [30, 90, 150]
    assert set(erratic) == {"mm_as_m"} and erratic["mm_as_m"][0] > 0.9 * erratic["mm_as_m"][1]
