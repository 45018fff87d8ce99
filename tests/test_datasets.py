"""The trials shipped inside the package (gidsym.datasets): found as package data, licensed,
read offline, identical to the full file they were cut from, and the comparison with the
lab's moments they carry."""

import dataclasses
from importlib import resources

import numpy as np
import pytest

import gidsym
from gidsym import DataError, datasets
from gidsym.datasets.reference import agreement, compare_with_lab, lab_moments
from tests.helpers import DATA

WALK = DATA / "walk.c3d"
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample; CI has it)")


def test_package_data_found_by_importlib_resources():
    root = resources.files("gidsym.datasets").joinpath("data")
    c3d, notice = root.joinpath("walk_crop.c3d"), root.joinpath("LICENSE-walk_crop.txt")
    assert c3d.is_file() and notice.is_file()
    assert c3d.read_bytes()[1:2] == b"\x50"  # a C3D header: byte 2 is 0x50
    assert len(c3d.read_bytes()) < 700_000  # "well under 1 MB"
    assert datasets.walk_path().read_bytes() == c3d.read_bytes()
    text = datasets.licence()
    assert text == notice.read_text(encoding="utf-8")
    for needed in ("Kinetics Toolkit", "Apache License", "Version 2.0", "Modifications", "TERMS AND CONDITIONS"):
        assert needed in text
    with pytest.raises(DataError, match="no data set 'nope'"):
        datasets.licence("nope")


def test_gidsym_datasets_walk_is_a_trial():
    t = gidsym.datasets.walk()
    assert isinstance(t, gidsym.Trial)
    assert (t.T, t.rate, t.side) == (221, 100.0, "right") and abs(t.body_mass - 73.4) < 1e-5
    assert np.allclose(t.events["Right Foot Strike"], [1.6605, 2.74], atol=1e-6)
    assert datasets.walk("left").side == "left"


@needs_walk
@pytest.mark.parametrize("side", ["right", "left"])
def test_cut_reads_as_the_full_file(side):
    """Every array and note gidsym's reader gives is the full walk.c3d's, bit for bit."""
    a, b = gidsym.read_c3d(WALK, side=side), datasets.walk(side)
    for k in ("p", "R", "p_above", "R_above", "gravity"):
        np.testing.assert_array_equal(getattr(a, k), getattr(b, k), err_msg=k)
    assert a.events == b.events and a.body_mass == b.body_mass and a.height == b.height
    assert sorted(a.loads) == sorted(b.loads)
    for k in a.loads:
        for f in ("cop", "grf", "grm"):
            np.testing.assert_array_equal(getattr(a.loads[k], f), getattr(b.loads[k], f), err_msg=(k, f))
    assert [n.text for n in a.notes] == [n.text for n in b.notes]


@needs_walk
def test_lab_moments_are_the_stored_points_with_the_sign_convention():
    """Read again with ezc3d (not gidsym's reader): N·mm/kg / 1000, columns (sagittal, frontal,
    transverse) → our distal-frame axes (Z, X, Y), signs from the two conventions: sagittal
    −1 ankle, +1 knee, −1 hip; frontal and transverse −1 on the right, +1 on the left."""
    import ezc3d

    c = ezc3d.c3d(str(WALK))
    labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
    signs = {"right": {"Ankle": (-1, -1, -1), "Knee": (1, -1, -1), "Hip": (-1, -1, -1)},
             "left": {"Ankle": (-1, 1, 1), "Knee": (1, 1, 1), "Hip": (-1, 1, 1)}}
    for side, s in (("right", "R"), ("left", "L")):
        M, on_plate = lab_moments(datasets.walk_path(), side)
        grf = c["data"]["points"][:3, labels.index(f"{s}GroundReactionForce")].T
        assert np.array_equal(on_plate, np.all(grf != 0, axis=1) & np.all(np.isfinite(grf), axis=1))
        assert on_plate.sum() in (71, 68)
        for i, j in enumerate(("Ankle", "Knee", "Hip")):
            raw = c["data"]["points"][:3, labels.index(f"{s}{j}Moment")].T.astype(np.float32).astype(float) / 1000
            ok = np.any(raw != 0, axis=1)
            expect = np.stack([signs[side][j][1] * raw[:, 1], signs[side][j][2] * raw[:, 2], signs[side][j][0] * raw[:, 0]], 1)
            np.testing.assert_allclose(M[ok, i], expect[ok], rtol=1e-12, atol=1e-15)


def test_agreement_against_numpy():
    rng = np.random.default_rng(5)
    lab = rng.normal(size=50)
    ours = 1.7 * lab + 0.3 + 0.1 * rng.normal(size=50)
    ours[3] = np.nan  # left out of the comparison, not NaN out
    a = agreement(ours, lab)
    ok = np.isfinite(ours)
    assert a.frames == 49
    assert abs(a.r - np.corrcoef(ours[ok], lab[ok])[0, 1]) < 1e-12
    assert abs(a.slope - np.polyfit(lab[ok], ours[ok], 1)[0]) < 1e-12
    assert abs(a.rms - np.sqrt(np.mean((ours[ok] - lab[ok]) ** 2))) < 1e-12
    assert agreement(2 * lab, lab).slope == pytest.approx(2.0, rel=1e-12)


#: From tests/lab/test_data.py (WALK_MEASURED, distal frame, right side), measured there on the
#: full walk.c3d with that module's own comparison code: (r rounded down, RMS rounded up).
MEASURED_RIGHT = {
    "sagittal": ((0.9999, 0.0103), (0.9960, 0.0267), (0.9944, 0.0572)),
    "frontal": ((0.9999, 0.0011), (0.9995, 0.0058), (0.9990, 0.0157)),
    "transverse": ((0.9974, 0.0035), (0.9983, 0.0034), (0.9960, 0.0070)),
}


def test_shipped_trial_against_the_lab():
    res = gidsym.process(datasets.walk("right"))
    agree = compare_with_lab(res, datasets.walk_path(), "right")
    for comp, rows in MEASURED_RIGHT.items():
        for joint, (r0, rms0) in zip(("ankle", "knee", "hip"), rows):
            a = agree[(joint, comp)]
            assert a.frames == 71
            assert r0 <= a.r < 1 and 0.5 * rms0 < a.rms <= rms0, (joint, comp, a)
            assert 0.9 < a.slope < 1.1, (joint, comp, a)
    # the test can fail: a wrong body mass (90 kg, not 73.4) scales ours per kg, not the lab's
    heavy = gidsym.process(dataclasses.replace(datasets.walk("right"), chain=None, body_mass=90.0))
    a = compare_with_lab(heavy, datasets.walk_path(), "right")[("ankle", "sagittal")]
    assert a.slope < 0.85 and a.rms > 0.05


def test_lab_moments_missing_is_a_clear_error(tmp_path):
    import ezc3d

    c = ezc3d.c3d(str(datasets.walk_path()))
    P = c["parameters"]["POINT"]["LABELS"]
    P["value"] = [("XKneeMoment" if n == "RKneeMoment" else n) for n in P["value"]]
    c.write(str(tmp_path / "renamed.c3d"))
    with pytest.raises(DataError, match=r"renamed.c3d: no stored lab moments \(points RKneeMoment missing\)"):
        lab_moments(tmp_path / "renamed.c3d", "right")


@needs_walk
def test_lab_moments_follow_the_files_moment_unit(tmp_path):
    # lab_moments divided by 1000 whatever POINT:MOMENT_UNITS said (its own N·mm/kg table and sign
    # map, beside gidsym.lab.stored_moments and gidsym.lab.conventions): a file in N·m/kg came out
    # 1000 times too small
    import ezc3d

    c = ezc3d.c3d(str(datasets.walk_path()))
    labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
    for s in "RL":
        for j in ("Ankle", "Knee", "Hip"):
            c["data"]["points"][:3, labels.index(f"{s}{j}Moment")] /= 1000.0
    c.add_parameter("POINT", "MOMENT_UNITS", ["Nm"])
    c.write(str(tmp_path / "nm.c3d"))
    for side in ("right", "left"):
        M, on_plate = lab_moments(datasets.walk_path(), side)
        M2, on_plate2 = lab_moments(tmp_path / "nm.c3d", side)
        assert np.array_equal(on_plate, on_plate2)
        np.testing.assert_allclose(M2, M, rtol=1e-6, atol=1e-9)
