"""Files and command line: CSV/.sto/PNG written atomically and parsed back, ``gidsym demo`` and
``gidsym run`` end to end (the synthetic trial standing in for a file's, through the real
``gidsym.process``; and the real trials), uncertainty bands, folders of trials in parallel, clear
errors and nothing half written."""

from __future__ import annotations

import dataclasses
import multiprocessing
import re
from pathlib import Path

import numpy as np
import pytest
from tests.helpers import DATA

import gidsym
from gidsym import _fs, cli
from gidsym.lab import files as export
from gidsym.lab import outputs
from gidsym.lab import plots
from gidsym.lab import runner
from gidsym.errors import GidsymError, InputError
from gidsym.lab.process import scaled_preset
from gidsym.lab.synthetic import gait, gait_result

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _no_temp_files(folder: Path) -> bool:
    return not any(p.name.startswith(".") for p in folder.rglob("*"))


# ---------------------------------------------------------------------------------- writers
def test_table_layout_and_roundtrip(tmp_path):
    r = gait_result()
    labels, data = export.table(r, "jcs")
    n = r.F.shape[1]
    assert labels[0] == "time" and len(labels) == 1 + 7 * n == data.shape[1]
    assert labels[1:8] == ["ankle_F_sagittal", "ankle_F_frontal", "ankle_F_transverse", "ankle_M_sagittal",
                           "ankle_M_frontal", "ankle_M_transverse", "ankle_power"]
    w = outputs.joint_wrench(r, "jcs")
    # the default convention 'axes': the JCS components as they are, named by plane: e1 e2 e3 at the
    # hip (zxy), e1 e3 e2 at the ankle (zyx: e3 the foot's long axis X, e2 floating ≈ the shank's Y)
    np.testing.assert_array_equal(data[:, labels.index("hip_M_frontal")], w["M"][:, 2, 1])
    np.testing.assert_array_equal(data[:, labels.index("hip_M_transverse")], w["M"][:, 2, 2])
    np.testing.assert_array_equal(data[:, labels.index("ankle_M_frontal")], w["M"][:, 0, 2])
    np.testing.assert_array_equal(data[:, labels.index("ankle_F_transverse")], w["F"][:, 0, 1])
    np.testing.assert_array_equal(data[:, labels.index("knee_power")], outputs.joint_power(r)[:, 1])
    assert export.table(r, "ics")[0][1:4] == ["ankle_F_X", "ankle_F_Y", "ankle_F_Z"]
    data[3, 5] = np.nan
    (tmp_path / "t.csv").write_text(export.csv_text(labels, data))
    (tmp_path / "t.sto").write_text(export.sto_text(labels, data))
    l2, d2 = export.read_csv(tmp_path / "t.csv")
    h, l3, d3 = export.read_sto(tmp_path / "t.sto")
    assert l2 == labels == l3
    for d in (d2, d3):
        np.testing.assert_allclose(d, data, rtol=1e-9, atol=1e-12, equal_nan=True)
        assert np.isnan(d[3, 5])
    text = (tmp_path / "t.sto").read_text()
    assert text.startswith(f"version=1\nnRows={len(data)}\nnColumns={data.shape[1]}\ninDegrees=no\nendheader\ntime\t")
    assert "NaN" in text


def test_write_files_rolls_back_on_failure(tmp_path, monkeypatch):
    calls = []
    real = _fs.write_temp

    def failing(path, data, **kw):
        calls.append(path)
        if len(calls) == 3:
            raise OSError(28, "No space left on device")
        return real(path, data, **kw)

    monkeypatch.setattr(_fs, "write_temp", failing)
    (tmp_path / "keep.txt").write_text("x")
    (tmp_path / "a.csv").write_text("old a")
    with pytest.raises(GidsymError, match=r"cannot write 'c.csv'.*No space left.*half written"):
        _fs.write_files(tmp_path, {"a.csv": b"1", "b.csv": b"2", "c.csv": b"3", "d.csv": b"4"})
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv", "keep.txt"]
    assert (tmp_path / "a.csv").read_text() == "old a"


def test_write_files_restores_the_old_set_when_a_rename_fails(tmp_path, monkeypatch):
    """A re-run that fails while renaming its files into place leaves the previous run's files
    as they were (not new tables beside old plots), and no temporary file."""
    import os

    old = {"t.csv": "old csv", "t.sto": "old sto", "t_moments.png": "old png"}
    for k, v in old.items():
        (tmp_path / k).write_text(v)
    real = os.replace

    def replace(src, dst):
        if Path(dst).name == "t_moments.png" and ".old." not in Path(src).name:
            raise OSError(5, "Input/output error")
        real(src, dst)

    monkeypatch.setattr(_fs.os, "replace", replace)
    with pytest.raises(GidsymError, match=r"cannot write 't_moments.png'.*restored"):
        _fs.write_files(tmp_path, {"t.csv": b"new", "t.sto": b"new", "t_moments.png": b"new", "t_power.png": b"new"})
    monkeypatch.undo()
    assert {p.name: p.read_text() for p in tmp_path.iterdir()} == old


def test_write_files_removes_temporaries_of_a_killed_write(tmp_path):
    """A worker killed while writing (``run --jobs``: a dead worker's pool terminates the others)
    leaves ``.NAME.xxxx`` temporaries; the next write of those outputs removes them."""
    for junk in (".t.csv.k2j4x_", ".t.csv.old.9a8b7c", ".t_power.png.zz"):
        (tmp_path / junk).write_text("partial")
    (tmp_path / ".other.csv.abc").write_text("not ours")
    _fs.write_files(tmp_path, {"t.csv": b"1", "t_power.png": b"2"})
    assert sorted(p.name for p in tmp_path.iterdir()) == [".other.csv.abc", "t.csv", "t_power.png"]


def test_written_files_have_the_umask_mode(tmp_path):
    import os

    mask = os.umask(0o027)
    try:
        _fs.write_files(tmp_path, {"a.csv": b"1"})
    finally:
        os.umask(mask)
    assert (tmp_path / "a.csv").stat().st_mode & 0o777 == 0o640


def test_unwritable_output_folder_is_a_clear_error(tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    rc = cli.main(["demo", "--out", str(blocker / "out")])
    assert rc == 2
    assert "cannot create the output folder" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]
    with pytest.raises(GidsymError, match="not a folder|cannot create"):
        _fs.write_files(blocker, {"x.csv": b""})


def test_plots_png_with_and_without_band():
    import matplotlib.image as mpimg
    import io

    r = gait_result()
    cyc = outputs.result_cycle(r)
    a = plots.moments_png(r, cycle=cyc)
    b = plots.moments_png(r, std_M=np.full(r.M.shape, 2.0), cycle=cyc)
    assert a.startswith(PNG_MAGIC) and b.startswith(PNG_MAGIC) and a != b
    img = mpimg.imread(io.BytesIO(b), format="png")
    assert img.ndim == 3 and img.shape[0] > 300 and img.shape[1] > 600
    assert plots.power_png(r).startswith(PNG_MAGIC)
    with pytest.raises(ValueError, match="std"):
        plots.curves_figure(np.zeros((5, 2, 3)), ["a", "b"], ["x", "y", "z"], std=np.zeros((5, 2, 2)))


def test_std_band_is_the_projected_std():
    """The band is the standard deviation of the frame's components from the ICS covariance:
    σ² E in the ICS stays σ in any orthonormal frame; a rank-one covariance v vᵀ (one uncertain
    parameter moving the wrench along v) gives |A v| per component, not the independent-
    components sum."""
    r = gait_result()
    T, n = r.M.shape[:2]
    iso = {"F_cov": np.zeros((T, n, 3, 3)), "M_cov": np.broadcast_to(4.0 * np.eye(3), (T, n, 3, 3))}
    s = outputs.joint_wrench_std(r, iso, "distal")
    np.testing.assert_allclose(s["M"], 2.0, rtol=1e-12)
    np.testing.assert_array_equal(s["F"], 0.0)
    v = np.random.default_rng(1).normal(size=(T, n, 3))
    one = {"F_cov": iso["F_cov"], "M_cov": np.einsum("tni,tnj->tnij", v, v)}
    A = outputs.frame_matrices(r, "jcs")
    np.testing.assert_allclose(outputs.joint_wrench_std(r, one, "jcs")["M"], np.abs(np.einsum("tnkj,tnj->tnk", A, v)),
                               rtol=1e-9, atol=1e-12)
    with pytest.raises(InputError, match="M_cov"):
        outputs.joint_wrench_std(r, {"F_cov": iso["F_cov"], "M_cov": iso["M_cov"][:, :2]}, "jcs")


# ---------------------------------------------------------------------------------- demo
def test_demo_end_to_end(tmp_path, capsys):
    rc = cli.main(["demo", "--synthetic", "--out", str(tmp_path), "--backend", "numpy"])
    out = capsys.readouterr().out
    assert rc == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["demo.csv", "demo.sto", "demo_moments.png", "demo_notes.txt", "demo_power.png"]
    assert _no_temp_files(tmp_path)
    labels, data = export.read_csv(tmp_path / "demo.csv")
    h, l2, d2 = export.read_sto(tmp_path / "demo.sto")
    T = 201  # one cycle and 0.5 s before and after, at 100 Hz
    assert {k: h[k] for k in ("version", "nRows", "nColumns", "inDegrees")} == {
        "version": "1", "nRows": str(T), "nColumns": str(len(labels)), "inDegrees": "no"}
    assert h["convention"].startswith("axes: internal moment") and h["units"].startswith("force N, moment N·m")
    assert h["knee_M"].startswith("sagittal (e1) + = extensor, − = flexor; frontal (e2) + = adductor")  # right leg
    assert l2 == labels and d2.shape == data.shape == (T, 22)
    np.testing.assert_allclose(d2, data, rtol=1e-12)
    np.testing.assert_allclose(data[:, 0], -0.5 + np.arange(T) / 100.0, atol=1e-12)
    # the processed trial, not the exact one: the files are gidsym.process's output
    res = gidsym.process(gait(margin_s=0.5))
    np.testing.assert_allclose(data[:, labels.index("knee_M_sagittal")], res.joint_wrench()["M"][:, 1, 0], rtol=1e-9)
    # the printed peak ankle e1 moment per kg is the one in the file, over the gait cycle
    m = re.search(r"ankle\s+moment \(N·m/kg\) sagittal\(e1\)\s+(-?\d+\.\d+) \.\.\s+(-?\d+\.\d+)", out)
    assert m, out
    cyc = (data[:, 0] >= -1e-9) & (data[:, 0] <= 1 + 1e-9)
    col = data[cyc, labels.index("ankle_M_sagittal")] / 75.0
    assert abs(float(m.group(1)) - col.min()) < 6e-4 and abs(float(m.group(2)) - col.max()) < 6e-4
    # the self-check lines: processed vs exact, and the backend vs the numpy reference
    exact = gait_result(margin_s=0.5).joint_wrench()["M"][cyc, 2, :] / 75.0
    proc = res.joint_wrench()["M"][cyc, 2, :] / 75.0
    m = re.search(r"hip\s+max \|M processed − M exact\| = (\d+\.\d+) N·m/kg", out)
    assert m, out
    assert abs(float(m.group(1)) - np.abs(proc - exact).max()) < 6e-5
    assert 1e-4 < float(m.group(1)) < 0.05  # numerical derivatives: close to, not equal to, the exact answer
    assert re.search(r"backend numpy vs the numpy reference on the same inputs: max \|difference\| = 0 ", out)
    for png in ("demo_moments.png", "demo_power.png"):
        assert (tmp_path / png).read_bytes().startswith(PNG_MAGIC)


def test_demo_default_backend_says_which(tmp_path, capsys, monkeypatch):
    from gidsym.compiled import solver as c_solver
    from gidsym.errors import CompilerError

    def no_compiler(*a, **k):
        raise CompilerError("no C compiler found: install gcc")

    monkeypatch.setattr(c_solver, "compile", no_compiler)
    assert cli.main(["demo", "--out", str(tmp_path)]) == 0
    assert "backend casadi: no working C compiler (no C compiler found: install gcc)" in capsys.readouterr().out


# ---------------------------------------------------------------------------------- run
#: gidsym run reads and processes every trial in a worker process: the stand-in readers reach it by fork only
fork_only = pytest.mark.skipif(multiprocessing.get_start_method() != "fork",
                               reason="the stand-in readers reach worker processes by fork only")


def _stand_ins(monkeypatch, calls, bad=(), trial=None, die=(), log=None):
    """gidsym.read_c3d / read_dumas_mat (as gidsym run calls them) replaced by the synthetic trial (60 kg); the real
    gidsym.process runs on it. Trials named in ``bad`` fail to read; in ``die``, kill their process. Each call is
    appended to ``calls`` and, as a line, to the file ``log`` (gidsym run reads in worker processes)."""

    def read(path, side="right", **c3d_options):
        calls.append(("read", Path(path).name, side))
        if log is not None:
            with open(log, "a") as f:
                f.write(f"read {Path(path).name} {side}\n")
        if Path(path).stem in die:
            import os

            os._exit(3)
        if Path(path).stem in bad:
            raise InputError(f"marker 'RANK' missing in {Path(path).name}")
        return trial if trial is not None else gait(body_mass=60.0)

    monkeypatch.setattr(runner, "read_c3d", read)  # the readers gidsym run calls
    monkeypatch.setattr(runner, "read_dumas_mat", lambda path: read(path))


@fork_only
def test_run_one_c3d_with_options(tmp_path, monkeypatch, capsys):
    log = tmp_path / "calls.log"
    _stand_ins(monkeypatch, [], log=log)
    trial = tmp_path / "walk.c3d"
    trial.write_bytes(b"")
    out = tmp_path / "out"
    rc = cli.main(["run", "--preset", "lower_limb", str(trial), "-o", str(out), "--frame", "proximal",
                   "--derivatives", "filter-then-differentiate", "--cutoff", "8", "--backend", "casadi"])
    assert rc == 0, capsys.readouterr().err
    assert log.read_text() == "read walk.c3d right\nread walk.c3d left\n"  # no --side: both legs
    assert sorted(p.name for p in out.iterdir()) == sorted(
        f"walk_{sd}{x}" for sd in ("right", "left")
        for x in (".csv", ".sto", "_moments.png", "_notes.txt", "_power.png"))
    labels, data = export.read_csv(out / "walk_right.csv")
    assert "hip_M_frontal" in labels  # the proximal SCS: sagittal z, frontal x, transverse y
    t = gait(body_mass=60.0)
    chain = scaled_preset(t, "lower_limb")  # the preset scaled to the subject: mass, lengths, side
    assert chain.segment("thigh").mass == gidsym.lower_limb(body_mass=60.0).segment("thigh").mass
    r = gidsym.process(t, chain=chain, derivatives="filter-then-differentiate", cutoff_hz=8.0, backend="numpy")
    np.testing.assert_allclose(data[:, labels.index("hip_M_sagittal")], outputs.joint_wrench(r, "proximal")["M"][:, 2, 2],
                               rtol=1e-9, atol=1e-9)
    assert "right gait cycle 0.000-1.000 s" in capsys.readouterr().out


@fork_only
def test_run_with_uncertainty_bands(tmp_path, monkeypatch, capsys):
    """--uncertainty end to end on the synthetic trial: the _std columns are Result.propagate's
    (gidsym.propagate on the processed inputs), > 0, and in the JCS they are the exact
    sensitivity of the whole processing (the wrench is linear in the masses: a change of
    each mass by h moves the JCS moment by h ∂M/∂m, to rounding)."""
    calls = []
    _stand_ins(monkeypatch, calls)
    (tmp_path / "w.c3d").write_bytes(b"")
    outs = {}
    for frame in ("ics", "jcs"):
        outs[frame] = tmp_path / frame
        rc = cli.main(["run", "--preset", "lower_limb", str(tmp_path / "w.c3d"), "-o", str(outs[frame]),
                       "--frame", frame, "--uncertainty", "mass=10%", "--uncertainty", "thigh.inertia.zz=0.01"])
        assert rc == 0, capsys.readouterr().err
    assert "uncertainty of 4 inputs propagated" in capsys.readouterr().out
    t = gait(body_mass=60.0)
    chain = scaled_preset(t, "lower_limb")
    res = gidsym.process(t, chain=chain)
    unc = res.propagate(std={"mass": "10%", "thigh.inertia.zz": 0.01})
    labels, data = export.read_csv(outs["ics"] / "w_right.csv")
    assert len(labels) == 1 + 13 * 3 and labels[8:14] == ["ankle_F_X_std", "ankle_F_Y_std", "ankle_F_Z_std",
                                                         "ankle_M_X_std", "ankle_M_Y_std", "ankle_M_Z_std"]
    for i, j in enumerate(("ankle", "knee", "hip")):
        for a, ax in enumerate("XYZ"):
            np.testing.assert_allclose(data[:, labels.index(f"{j}_M_{ax}_std")], unc["M_std"][:, i, a], rtol=1e-9)
            np.testing.assert_allclose(data[:, labels.index(f"{j}_F_{ax}_std")], unc["F_std"][:, i, a], rtol=1e-9)
    assert np.all(data[:, labels.index("hip_M_Z_std")] > 0)
    # JCS: against the sensitivity of gidsym.process itself (no propagate involved)
    base = res.joint_wrench()["M"]
    var = np.zeros_like(base)
    for i, seg in enumerate(chain.segments):
        heavier = gidsym.Chain([dataclasses.replace(s, mass=s.mass * 1.01) if k == i else s
                                for k, s in enumerate(chain.segments)], name=chain.name)
        dM = (gidsym.process(t, chain=heavier).joint_wrench()["M"] - base) / (0.01 * seg.mass)
        var += (dM * 0.1 * seg.mass) ** 2
    stiff = gidsym.Chain([dataclasses.replace(s, inertia=np.asarray(s.inertia) + np.diag([0, 0, 1e-3]))
                          if s.name == "thigh" else s for s in chain.segments], name=chain.name)
    var += ((gidsym.process(t, chain=stiff).joint_wrench()["M"] - base) / 1e-3 * 0.01) ** 2
    labels, data = export.read_csv(outs["jcs"] / "w_right.csv")
    planes = {"ankle": ("sagittal", "transverse", "frontal"), "knee": ("sagittal", "frontal", "transverse"),
              "hip": ("sagittal", "frontal", "transverse")}  # e1, e2, e3 of each joint
    std = np.stack([np.stack([data[:, labels.index(f"{j}_M_{p}_std")] for p in planes[j]], 1)
                    for j in ("ankle", "knee", "hip")], 1)
    np.testing.assert_allclose(std, np.sqrt(var), rtol=1e-6, atol=1e-9 * np.abs(base).max())
    png = (outs["jcs"] / "w_right_moments.png").read_bytes()
    assert png.startswith(PNG_MAGIC) and png != plots.moments_png(res, cycle=outputs.result_cycle(res))
    assert cli.main(["run", "--preset", "lower_limb", str(tmp_path / "w.c3d"), "-o", str(tmp_path / "x"),
                     "--uncertainty", "mass"]) == 2
    assert "--uncertainty 'mass': expected NAME=STD" in capsys.readouterr().err
    assert cli.main(["run", "--preset", "lower_limb", str(tmp_path / "w.c3d"), "-o", str(tmp_path / "y"),
                     "--uncertainty", "toe.mass=1"]) == 2
    assert "unknown parameter 'toe.mass'" in capsys.readouterr().err
    assert not (tmp_path / "y").exists() or not any((tmp_path / "y").iterdir())


def _pool_of_two(monkeypatch):
    """``gidsym run``'s process pool with two worker processes (``--jobs`` is the Dask cluster's,
    tests/lab/test_cohort.py; the stand-in readers reach the pool's workers by fork)."""
    real = runner.run_many
    monkeypatch.setattr(runner, "run_many", lambda paths, opts, jobs=1, progress=None: real(paths, opts, 2, progress))


@pytest.mark.skipif(multiprocessing.get_start_method() != "fork",
                    reason="the stand-in readers reach worker processes by fork only")
def test_run_folder_in_parallel_with_a_bad_trial(tmp_path, monkeypatch, capsys):
    calls = []
    _stand_ins(monkeypatch, calls, bad=("broken",))
    trials = tmp_path / "trials"
    trials.mkdir()
    for nm in ("a.c3d", "b.C3D", "broken.c3d", "notes.txt"):
        (trials / nm).write_bytes(b"")
    (trials / "dumas").mkdir()
    (trials / "dumas" / "Segment.mat").write_bytes(b"")
    out = tmp_path / "out"
    _pool_of_two(monkeypatch)
    rc = cli.main(["run", "--preset", "lower_limb", str(trials), "-o", str(out), "--no-plots"])
    cap = capsys.readouterr()
    assert rc == 1
    assert sorted(p.name for p in out.iterdir()) == [f"{s}{x}" for s in ("a_left", "a_right", "b_left", "b_right",
                                                                          "dumas")
                                                        for x in (".csv", ".sto", "_notes.txt")]
    assert _no_temp_files(out)
    assert "broken.c3d: marker 'RANK' missing" in cap.err
    assert "[##############################] 4/4" in cap.err  # the progress bar on stderr
    assert "3 of 4 trials processed" in cap.out


@pytest.mark.skipif(multiprocessing.get_start_method() != "fork",
                    reason="the stand-in readers reach worker processes by fork only")
def test_run_parallel_survives_a_dead_worker(tmp_path, monkeypatch, capsys):
    """A worker process that dies (here: exits inside the reader) is that trial's error; the
    other trials are processed and reported."""
    _stand_ins(monkeypatch, [], die=("crash",))
    trials = tmp_path / "trials"
    trials.mkdir()
    for nm in ("a.c3d", "b.c3d", "crash.c3d"):
        (trials / nm).write_bytes(b"")
    out = tmp_path / "out"
    _pool_of_two(monkeypatch)
    rc = cli.main(["run", "--preset", "lower_limb", str(trials), "-o", str(out), "--no-plots"])
    cap = capsys.readouterr()
    assert rc == 1
    assert "crash.c3d: crashed: exit code 3 in the C3D reader; no output of this trial written" in cap.err
    assert "2 of 3 trials processed" in cap.out
    assert sorted(p.name for p in out.iterdir()) == [f"{s}{x}" for s in ("a_left", "a_right", "b_left", "b_right")
                                                     for x in (".csv", ".sto", "_notes.txt")]


@fork_only
def test_run_errors_are_clear(tmp_path, monkeypatch, capsys):
    assert cli.main(["run", "--preset", "lower_limb", str(tmp_path / "nope.c3d"), "-o", str(tmp_path / "o")]) == 2
    assert "does not exist" in capsys.readouterr().err
    (tmp_path / "x.txt").write_text("")
    assert cli.main(["run", "--preset", "lower_limb", str(tmp_path / "x.txt"), "-o", str(tmp_path / "o")]) == 2
    assert "expected a .c3d file or a folder" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert cli.main(["run", "--preset", "lower_limb", str(tmp_path / "empty"), "-o", str(tmp_path / "o")]) == 2
    assert "holds no trial" in capsys.readouterr().err
    bad = tmp_path / "bad.toml"
    bad.write_text("[[segment]]\nname = 'foot'\nmass = -1.0\ncom = [0, 0, 0]\ninertia = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n")
    (tmp_path / "w.c3d").write_bytes(b"")
    assert cli.main(["run", str(bad), str(tmp_path / "w.c3d"), "-o", str(tmp_path / "o")]) == 2
    assert "mass" in capsys.readouterr().err
    # a trial whose outputs cannot be formed (no pelvis for the hip's JCS): reported, nothing written
    calls = []
    _stand_ins(monkeypatch, calls, trial=dataclasses.replace(gait(body_mass=60.0), R_above=None))
    rc = cli.main(["run", "--preset", "lower_limb", str(tmp_path / "w.c3d"), "-o", str(tmp_path / "o2")])
    assert rc == 2
    assert "joint 'hip'" in capsys.readouterr().err
    assert not (tmp_path / "o2").exists() or not any((tmp_path / "o2").iterdir())


def test_output_stems_never_collide(tmp_path, capsys):
    """walk.c3d and a Dumas folder walk/ (or walk.C3D) would write the same files: the stems
    carry the C3D side, and a clash left is refused before anything is written."""
    (tmp_path / "walk").mkdir()
    (tmp_path / "walk" / "Segment.mat").write_bytes(b"")
    (tmp_path / "walk.c3d").write_bytes(b"")
    paths = runner.find_trials(tmp_path)
    assert runner.trial_stems(paths) == ["walk", "walk_right"]
    assert runner.trial_stems(paths, "left") == ["walk", "walk_left"]
    (tmp_path / "walk_right").mkdir()
    (tmp_path / "walk_right" / "Segment.mat").write_bytes(b"")
    rc = cli.main(["run", "--preset", "lower_limb", str(tmp_path), "-o", str(tmp_path / "out")])
    assert rc == 2 and "would both write the outputs walk_right.*" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_find_trials(tmp_path):
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "Segment.mat").write_bytes(b"")
    assert runner.find_trials(tmp_path / "d") == [tmp_path / "d"]
    assert runner.find_trials(tmp_path / "d" / "Segment.mat") == [tmp_path / "d"]
    assert runner.find_trials(tmp_path) == [tmp_path / "d"]


# ---------------------------------------------------------------------------------- real trials
@pytest.mark.skipif(not (DATA / "walk.c3d").is_file(), reason=f"no {DATA / 'walk.c3d'}")
def test_run_real_c3d(tmp_path, capsys):
    rc = cli.main(["run", "--preset", "lower_limb", str(DATA / "walk.c3d"), "-o", str(tmp_path)])
    assert rc == 0, capsys.readouterr().err
    h, labels, data = export.read_sto(tmp_path / "walk_right.sto")
    assert int(h["nRows"]) == len(data) and int(h["nColumns"]) == len(labels) == data.shape[1]
    assert np.mean(np.isfinite(data[:, labels.index("ankle_M_sagittal")])) > 0.5


@pytest.mark.skipif(not (DATA / "dumas_sample" / "Lower_Limb_Gait").is_dir(), reason=f"no {DATA / 'dumas_sample'}")
def test_run_real_dumas_folder(tmp_path, capsys):
    rc = cli.main(["run", str(DATA / "dumas_sample" / "Lower_Limb_Gait"), "-o", str(tmp_path)])
    assert rc == 0, capsys.readouterr().err
    labels, data = export.read_csv(tmp_path / "Lower_Limb_Gait.csv")
    assert np.isfinite(data[:, labels.index(labels[4])]).all()


@pytest.mark.skipif(not (DATA / "dumas_sample" / "Lower_Limb_Gait").is_dir(), reason=f"no {DATA / 'dumas_sample'}")
def test_run_errors_name_the_path_once_and_the_preset_asked(tmp_path, capsys):
    """A reader's error already leads with the file: printed once; a preset that does not fit
    the trial's segments is named, with what the trial has and which preset fits it."""
    bad = tmp_path / "bad.c3d"
    bad.write_bytes(b"garbage\n")
    assert cli.main(["run", str(bad), "-o", str(tmp_path / "o")]) != 0
    err = capsys.readouterr().err
    assert err.count(str(bad)) == 1 and f"gidsym: error: {bad}: not a C3D file" in err
    src = DATA / "dumas_sample" / "Lower_Limb_Gait"
    assert cli.main(["run", str(src), "--preset", "upper_limb", "-o", str(tmp_path / "o")]) != 0
    err = capsys.readouterr().err
    assert err.count(str(src)) == 1
    assert ("preset 'upper_limb' was asked for, which is for the segments hand/forearm/arm, but the trial has "
            "the segments foot/shank/thigh; they fit the 'lower_limb' preset") in err


def _rewrite_walk(tmp_path, name, edit):
    """walk.c3d edited by ``edit(c)`` (an ezc3d dict), written to ``tmp_path / name``."""
    import ezc3d

    c = ezc3d.c3d(str(DATA / "walk.c3d"))
    units = c["parameters"]["ANALOG"]["UNITS"]["value"]  # 'mm/s²' is stored in a non-UTF-8 code page
    c["parameters"]["ANALOG"]["UNITS"]["value"] = [u.encode("ascii", "replace").decode() for u in units]
    edit(c)
    out = tmp_path / name
    c.write(str(out))
    return out


def _gaps(c):
    labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
    pts = c["data"]["points"]
    pts[:3, labels.index("RFEO"), 50:53] = np.nan  # knee centre lost: shank and thigh poses
    pts[:3, labels.index("PELA"), 100:140] = np.nan  # pelvis axis point lost: the hip's proximal frame
    c["data"]["points"] = pts


@pytest.mark.skipif(not (DATA / "walk.c3d").is_file(), reason=f"no {DATA / 'walk.c3d'}")
def test_run_reports_nan_frames_and_writes_notes(tmp_path, capsys):
    """Missing frames (a segment's pose, the pelvis above the chain) are printed per joint in
    the output frame, with the notes naming their cause, and written to STEM_notes.txt."""
    src = _rewrite_walk(tmp_path, "gaps.c3d", _gaps)
    rc = cli.main(["run", "--preset", "lower_limb", str(src), "-o", str(tmp_path / "out"), "--no-plots"])
    cap = capsys.readouterr()
    assert rc == 0, cap.err
    # plate1's contact 123–220 is cut by the end of the recording: not used, NaN over the right stance on it
    # (123–200: stance to Right Foot Off at frame 198, widened by 2; NaN on every joint); RFEO 50–52; PELA 100–139
    assert "joint 'ankle' (jcs): NaN at 81 of 221 frame(s) (50–52, 123–200)" in cap.out
    assert "joint 'hip' (jcs): NaN at 104 of 221 frame(s) (50–52, 100–200)" in cap.out
    assert "R_above missing at 40 frame(s) (100–139)" in cap.out
    assert "'shank': pose missing at 3 frame(s) (50–52)" in cap.out
    notes = (tmp_path / "out" / "gaps_right_notes.txt").read_text()
    for line in ("joint 'hip' (jcs): NaN at 104", "R_above missing at 40", "plate3: never loaded"):
        assert line in notes
    labels, data = export.read_csv(tmp_path / "out" / "gaps_right.csv")
    hip = [k for k, lab in enumerate(labels) if lab.startswith("hip_")]
    assert np.flatnonzero(np.isnan(data[:, hip]).any(axis=1)).tolist() == (
        list(range(50, 53)) + list(range(100, 201)))
