"""``gidsym demo``: the shipped walking trial into ./gidsym-demo/ (or -o DIR), its peaks within
the normative ranges of walking at the right phases (computed here from the Result arrays),
and the printed comparison with the lab's moments stored in the trial."""

import re

import numpy as np
import pytest

import gidsym
from gidsym import cli, datasets
from gidsym.datasets.reference import compare_with_lab
from gidsym.lab import files as export
from gidsym.lab import outputs

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
FILES = ["demo.csv", "demo.sto", "demo_moments.png", "demo_notes.txt", "demo_power.png"]

#: Healthy adult walking (the issue's figures; Winter 2009, Perry & Burnfield 2010): (low, high)
#: per kg and (first, last) % of the cycle of each peak.
ANKLE_PUSH_OFF_W_KG, ANKLE_PUSH_OFF_PHASE = (3.0, 4.0), (45.0, 62.0)
KNEE_SAGITTAL_NM_KG, KNEE_SAGITTAL_PHASE = (0.4, 0.9), (5.0, 25.0)
HIP_FRONTAL_NM_KG, HIP_FRONTAL_PHASE = (0.8, 1.0), (5.0, 30.0)


def walking_peaks(res, start, end):
    """(value per kg, phase %) of the ankle's largest power, the knee's largest |JCS e1 moment|
    and the hip's largest |JCS e2 moment| between the strikes at ``start`` and ``end`` (s)."""
    t = res.time
    sel = (t >= start - 1e-9) & (t <= end + 1e-9)
    m = res.trial.body_mass
    M = res.joint_wrench("jcs")["M"][sel] / m
    P = outputs.joint_power(res)[sel] / m
    phase = (t[sel] - start) / (end - start) * 100
    out = {}
    for name, curve in (("ankle", P[:, 0]), ("knee", np.abs(M[:, 1, 0])), ("hip", np.abs(M[:, 2, 1]))):
        i = int(np.nanargmax(curve))
        out[name] = (float(curve[i]), float(phase[i]))
    return out


def assert_walking(peaks):
    for name, (lo, hi), (p0, p1) in (("ankle", ANKLE_PUSH_OFF_W_KG, ANKLE_PUSH_OFF_PHASE),
                                     ("knee", KNEE_SAGITTAL_NM_KG, KNEE_SAGITTAL_PHASE),
                                     ("hip", HIP_FRONTAL_NM_KG, HIP_FRONTAL_PHASE)):
        value, at = peaks[name]
        assert lo <= value <= hi and p0 <= at <= p1, (name, value, at)


@pytest.fixture(scope="module")
def walk_result():
    return gidsym.process(datasets.walk("right"))


def test_shipped_trial_peaks_are_those_of_walking(walk_result):
    """Measured: ankle push-off 3.48 W/kg at 55 %, knee 0.75 N·m/kg at 14 %, hip frontal
    0.97 N·m/kg at 20 % of the right cycle (strikes 1.6605 and 2.74 s)."""
    peaks = walking_peaks(walk_result, 1.6605, 2.74)
    assert_walking(peaks)
    # the test can fail: the left cycle of this trial has a weaker push-off (2.83 W/kg at 52 %)
    # and hip frontal peak (0.73 N·m/kg); the former synthetic demo's ankle absorbed −2.2 W/kg at 40 %
    left = walking_peaks(gidsym.process(datasets.walk("left")), 2.2235, 3.33)
    with pytest.raises(AssertionError, match="ankle"):
        assert_walking(left)
    with pytest.raises(AssertionError, match="hip"):
        assert_walking({**peaks, "hip": left["hip"]})
    with pytest.raises(AssertionError, match="ankle"):
        assert_walking({**peaks, "ankle": (-2.2, 40.0)})


def test_demo_writes_gidsym_demo_in_the_working_folder(tmp_path, monkeypatch, capsys, walk_result):
    monkeypatch.chdir(tmp_path)
    assert cli.main(["demo", "--backend", "numpy"]) == 0
    out = capsys.readouterr().out
    folder = tmp_path / "gidsym-demo"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["gidsym-demo"]
    assert sorted(p.name for p in folder.iterdir()) == FILES
    for png in ("demo_moments.png", "demo_power.png"):
        assert (folder / png).read_bytes().startswith(PNG_MAGIC)
    assert f"outputs in {folder.resolve()}: " in out
    assert "walking trial walk_crop.c3d" in out and "body mass 73.4 kg" in out
    # the files are the processed trial's
    labels, data = export.read_csv(folder / "demo.csv")
    assert data.shape[0] == 221
    np.testing.assert_allclose(data[:, labels.index("knee_M_sagittal")], walk_result.joint_wrench()["M"][:, 1, 0], rtol=1e-9)
    # the printed normative peaks are the Result's
    peaks = walking_peaks(walk_result, 1.6605, 2.74)
    for line, key in (("ankle push-off power", "ankle"), ("knee sagittal moment", "knee"), ("hip frontal moment", "hip")):
        m = re.search(rf"{line}\s+(\d+\.\d+) \S+\s+at\s+(\d+) % of the cycle \(within", out)
        assert m, (line, out)
        assert abs(float(m.group(1)) - peaks[key][0]) < 6e-3 and abs(float(m.group(2)) - peaks[key][1]) < 1.01
    # the printed comparison with the lab: r, RMS, slope per joint and component
    agree = compare_with_lab(walk_result, datasets.walk_path(), "right")
    assert "71 stance frames on a plate" in out
    for joint in ("ankle", "knee", "hip"):
        for comp in ("sagittal", "frontal", "transverse"):
            m = re.search(rf"{joint}\s+.*{comp} r (\d\.\d+) RMS (\d\.\d+) slope (\d\.\d+)", out)
            assert m, (joint, comp, out)
            a = agree[(joint, comp)]
            assert abs(float(m.group(1)) - a.r) < 6e-5 and abs(float(m.group(2)) - a.rms) < 6e-4
            assert abs(float(m.group(3)) - a.slope) < 6e-4
            assert a.r > 0.99


def test_demo_out_option(tmp_path, capsys):
    assert cli.main(["demo", "-o", str(tmp_path / "here"), "--backend", "numpy"]) == 0
    assert sorted(p.name for p in (tmp_path / "here").iterdir()) == FILES
    assert "outputs in " + str((tmp_path / "here").resolve()) in capsys.readouterr().out
