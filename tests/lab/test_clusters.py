"""Technical clusters (issue 13 item 3): the least-squares pose (Söderkvist & Wedin 1993) and
SCoRE (Ehrig 2006) on exact synthetic motions, the static calibration of landmarks through a
marker-set file, the residual rejection, and the c3d.org sample run end to end from
examples/c3dorg_clusters.toml."""

from pathlib import Path

import numpy as np
import pytest
from tests.helpers import DATA

from gidsym.lab.clusters import fit_pose, score
from gidsym.lab.markerset import build_leg, parse_markerset
from gidsym.lab import files as export

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = DATA / "c3dorg_sample01" / "Eb015pi.c3d"
needs_sample = pytest.mark.skipif(not SAMPLE.is_file(), reason=f"{SAMPLE} is absent (c3d.org sample01)")


def _rotations(rng, T, scale=1.0):
    out = np.empty((T, 3, 3))
    for k in range(T):
        w = rng.normal(size=3) * scale
        a = np.linalg.norm(w)
        n = w / a
        K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
        out[k] = np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K
    return out


def test_fit_pose_recovers_a_rigid_motion_with_missing_markers():
    rng = np.random.default_rng(1)
    T, ref = 40, rng.normal(size=(4, 3)) * 0.05
    R, t = _rotations(rng, T), rng.normal(size=(T, 3))
    x = np.einsum("tij,nj->tni", R, ref) + t[:, None]
    x[5, 2] = np.nan  # three markers left: still a pose
    x[6, :2] = np.nan  # two: none
    Rf, tf, rms = fit_pose(ref, x)
    ok = np.ones(T, bool)
    ok[6] = False
    assert np.max(np.abs(Rf[ok] - R[ok])) < 1e-12 and np.max(np.abs(tf[ok] - t[ok])) < 1e-12
    assert np.max(rms[ok]) < 1e-12 and np.isnan(Rf[6]).all() and np.isnan(rms[6])
    assert np.allclose(np.linalg.det(Rf[ok]), 1.0, atol=1e-12)
    # one marker moved by d: RMS of the best fit below d, above d/4 (n = 4: the fit spreads it)
    y = x.copy()
    y[10, 0] += [0.02, 0, 0]
    _, _, r2 = fit_pose(ref, y)
    assert 0.005 < r2[10] < 0.02 and r2[11] < 1e-12


def test_score_recovers_a_ball_joint_centre():
    rng = np.random.default_rng(2)
    T = 60
    Rp, Rd = _rotations(rng, T, 0.3), _rotations(rng, T, 0.8)
    tp = rng.normal(size=(T, 3)) * 0.1
    cp_true, cd_true = np.array([0.05, -0.2, 0.08]), np.array([0.02, 0.25, -0.03])
    centre = np.einsum("tij,j->ti", Rp, cp_true) + tp
    td = centre - np.einsum("tij,j->ti", Rd, cd_true)
    Rd[3] = np.nan
    cp, cd, c, cond = score(Rp, tp, Rd, td)
    assert np.max(np.abs(cp - cp_true)) < 1e-10 and np.max(np.abs(cd - cd_true)) < 1e-10
    ok = np.arange(T) != 3
    assert np.max(np.abs(c[ok] - centre[ok])) < 1e-10 and np.isnan(c[3]).all() and cond > 0.05


SET = '''name = "clusters"
[clusters]
max_residual_mm = 5.0
pelvis = ["P1", "P2", "P3"]
"{S}thigh" = ["{S}T1", "{S}T2", "{S}T3"]
"{S}shank" = ["{S}S1", "{S}S2", "{S}S3"]
"{S}foot" = ["{S}F1", "{S}F2", "{S}F3"]
[points]
"{S}HJCv" = { landmark = "{S}HJC", cluster = "{S}thigh" }
"{S}KNEv" = { landmark = "{S}KNE", cluster = "{S}thigh" }
"{S}KJCv" = { landmark = "{S}KJC", cluster = "{S}shank" }
"{S}AJCv" = { landmark = "{S}AJC", cluster = "{S}shank" }
"{S}TOEv" = { landmark = "{S}TOE", cluster = "{S}foot" }
[segments.pelvis]
origin = "P1"
primary = { axis = "Z", from = "P1", to = "P2" }
secondary = { axis = "X", from = "P1", to = "P3" }
[segments.thigh]
origin = "{S}HJCv"
primary = { axis = "Y", from = "{S}KJCv", to = "{S}HJCv" }
secondary = { axis = "lateral", from = "{S}KJCv", to = "{S}KNEv" }
[segments.shank]
origin = "{S}KJCv"
primary = { axis = "Y", from = "{S}AJCv", to = "{S}KJCv" }
secondary = { axis = "Z", segment = "thigh", along = "Z" }
[segments.foot]
origin = "{S}AJCv"
primary = { axis = "X", from = "{S}AJCv", to = "{S}TOEv" }
secondary = { axis = "Z", segment = "shank", along = "Z" }
'''


def _body(rng, T):
    """Rigid thigh, shank, foot clusters and their landmarks moving independently (T frames)."""
    shapes = {"T": [(0.05, 0.6, 0.1), (0.1, 0.65, 0.12), (0.06, 0.7, 0.15)], "HJC": (0.0, 0.9, 0.08),
              "KNE": (0.0, 0.5, 0.13), "KJC": (0.0, 0.5, 0.08)}
    seg = {"T": ("T", "HJC", "KNE"), "S": ("S", "KJC", "AJC"), "F": ("F", "TOE")}
    shapes.update({"S": [(0.04, 0.3, 0.1), (0.08, 0.35, 0.11), (0.05, 0.4, 0.13)], "AJC": (0.0, 0.1, 0.08),
                   "F": [(0.05, 0.05, 0.1), (0.1, 0.05, 0.09), (0.07, 0.08, 0.12)], "TOE": (0.2, 0.02, 0.1)})
    out = {}
    for key, names in seg.items():
        R, t = _rotations(rng, T, 0.2), rng.normal(size=(T, 3)) * 0.05
        for i, p in enumerate(shapes[names[0]]):
            out[f"R{key}{i + 1}"] = np.einsum("tij,j->ti", R, p) + t
        for lm in names[1:]:
            out[f"R{lm}"] = np.einsum("tij,j->ti", R, shapes[lm]) + t
    for i, p in enumerate([(0.0, 1.0, 0.1), (0.0, 1.0, -0.1), (0.1, 1.0, 0.0)]):
        out[f"P{i + 1}"] = np.tile(p, (T, 1))
    return out


def test_static_calibration_rebuilds_the_landmarks():
    rng = np.random.default_rng(3)
    ms = parse_markerset(SET, "set.toml")
    static = {k: v[:5] for k, v in _body(rng, 5).items()}  # a separate "static" trial
    dyn = {k: v for k, v in _body(np.random.default_rng(4), 30).items()}
    truth = {k: dyn[k] for k in ("RHJC", "RKJC", "RAJC")}
    trial = {k: v for k, v in dyn.items() if k[1:] not in ("HJC", "KNE", "KJC", "AJC", "TOE")}  # clusters only
    leg, notes = build_leg(ms, trial, {}, "right", 30, static=static, orientation=False)  # segments turned at random
    assert np.max(np.abs(leg["p_thigh"] - truth["RHJC"])) < 1e-12
    assert np.max(np.abs(leg["p_shank"] - truth["RKJC"])) < 1e-12
    assert np.max(np.abs(leg["p_foot"] - truth["RAJC"])) < 1e-12
    assert any("cluster 'Rthigh': residual RMS median 0.00 mm" in str(n) for n in notes)
    # a deformed cluster: frames above 5 mm NaN, named in a warning
    trial["RT2"] = trial["RT2"].copy()
    trial["RT2"][7:9] += [0.03, 0.0, 0.0]
    leg, notes = build_leg(ms, trial, {}, "right", 30, static=static, orientation=False)  # segments turned at random
    bad = ~np.isfinite(leg["R_thigh"]).all(axis=(1, 2))
    assert np.flatnonzero(bad).tolist() == [7, 8]
    assert any(n.level == "warning" and "2 frame(s) above 5 mm (7–8): NaN there" in str(n) for n in notes)


@needs_sample
def test_c3dorg_sample_runs_end_to_end_from_its_markerset_file(tmp_path):
    from gidsym.cli import main

    ex = ROOT / "examples" / "c3dorg_clusters.toml"
    out = tmp_path / "out"
    assert main(["run", str(SAMPLE), "--preset", "lower_limb", "--frames", str(ex), "-o", str(out), "--side", "right",
                 "--no-plots"]) == 0
    header, table = export.read_csv(out / "Eb015pi_right.csv")
    assert table.shape == (450, len(header))
    knee = table[:, header.index("knee_M_sagittal")]
    assert np.isfinite(knee).sum() > 300  # NaN only where a cluster is unseen or deformed, or the load unknown
    notes = (out / "Eb015pi_right_notes.txt").read_text()
    assert "SCoRE functional centre" in notes and "residual RMS" in notes
    assert "calibrated on the trial itself" in notes
