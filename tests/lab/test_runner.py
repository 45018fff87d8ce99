"""``gidsym run``'s batch runner: a trial whose reader crashes (a real segfault inside ezc3d on a
C3D file with one flipped byte) is reported by name and the batch goes on, also with the default
``--jobs 1``; a crash while writing leaves the earlier outputs; the folder's real name for
``gidsym run .``; a side asked that a toolbox folder does not hold; ``--uncertainty`` names given
twice."""

from __future__ import annotations

import faulthandler
import multiprocessing
import os
import shutil
import signal
import struct
import subprocess
import sys
from pathlib import Path

import pytest
from tests.helpers import DATA

from gidsym import _fs, cli
from gidsym.errors import DataError, GidsymError
from gidsym.lab import runner
from gidsym.lab.synthetic import gait

WALK = DATA / "walk.c3d"
LOWER = DATA / "dumas_sample" / "Lower_Limb_Gait"
fork_only = pytest.mark.skipif(multiprocessing.get_start_method() != "fork",
                               reason="the stand-in readers reach worker processes by fork only")


def _param_offset(data: bytes, group: str, param: str) -> int:
    """Offset of the type byte of C3D parameter GROUP:PARAM (its dimension count follows)."""
    pos = (data[0] - 1) * 512 + 4
    groups, found = {}, {}
    while True:
        nchar, gid = struct.unpack("bb", data[pos:pos + 2])
        if nchar == 0:
            break
        name = data[pos + 2:pos + 2 + abs(nchar)].decode("latin-1").upper()
        off_at = pos + 2 + abs(nchar)
        (off,) = struct.unpack("<h", data[off_at:off_at + 2])
        if gid < 0:
            groups[name] = -gid
        else:
            found[(gid, name)] = off_at + 2
        if off == 0:
            break
        pos = off_at + off
    return found[(groups[group], param)]


def _crashing_c3d(path: Path) -> Path:
    """walk.c3d with the dimension count of EVENT:USED flipped to 0xFF (-1): ezc3d segfaults."""
    data = bytearray(WALK.read_bytes())
    data[_param_offset(bytes(data), "EVENT", "USED") + 1] = 0xFF
    path.write_bytes(bytes(data))
    return path


@pytest.mark.skipif(not WALK.is_file(), reason=f"no {WALK}")
def test_a_segfaulting_reader_does_not_end_the_batch(tmp_path):
    """The reported case, end to end in a fresh ``gidsym`` process with the default --jobs 1:
    before, the batch died with exit 139 after the first trial."""
    trials = tmp_path / "trials"
    trials.mkdir()
    shutil.copy(WALK, trials / "a.c3d")
    bad = _crashing_c3d(trials / "broken.c3d")
    shutil.copy(WALK, trials / "z.c3d")
    probe = subprocess.run([sys.executable, "-c", "import ezc3d, sys; ezc3d.c3d(sys.argv[1])", str(bad)],
                           capture_output=True)
    if probe.returncode != -signal.SIGSEGV:
        pytest.skip(f"this ezc3d does not crash on the flipped byte (exit {probe.returncode})")
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(Path(cli.__file__).parents[1]),
                                                        os.environ.get("PYTHONPATH", "")]))
    r = subprocess.run([sys.executable, "-m", "gidsym.cli", "run", "--preset", "lower_limb", str(trials),
                        "-o", str(out), "--no-plots", "--backend", "numpy"], capture_output=True, text=True, env=env)
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert f"gidsym: error: {bad}: crashed: signal 11 in the C3D reader" in r.stderr
    assert "2 of 3 trials processed" in r.stdout
    assert sorted(p.name for p in out.iterdir()) == sorted(  # both legs of each good trial
        f"{s}{x}" for s in ("a_right", "a_left", "z_right", "z_left") for x in (".csv", ".sto", "_notes.txt"))


def _stand_in(monkeypatch, crash=None, stage="read"):
    """The readers replaced by the synthetic trial; the trial named ``crash`` kills its process
    with SIGSEGV in the reader (``stage="read"``) or midway through writing its outputs."""
    parent = os.getpid()

    def read(path, side="right"):
        if Path(path).stem == crash and stage == "read":
            faulthandler.disable()  # pytest's, inherited: no traceback dump of the worker
            os.kill(os.getpid(), signal.SIGSEGV)
        return gait(body_mass=60.0)

    real_replace = os.replace
    count = [0]

    def replace(src, dst):
        if os.getpid() != parent and Path(dst).name.startswith(f"{crash}_right") and stage == "write":
            count[0] += 1
            if count[0] == 2:  # the second file placed: a mixed set until the recovery
                faulthandler.disable()
                os.kill(os.getpid(), signal.SIGSEGV)
        real_replace(src, dst)

    monkeypatch.setattr(runner, "read_c3d", read)
    monkeypatch.setattr(runner, "read_dumas_mat", lambda path: read(path))
    monkeypatch.setattr(_fs.os, "replace", replace)


@fork_only
@pytest.mark.parametrize("jobs", [1, 2])
def test_a_crash_in_a_reader_is_reported_and_the_others_go_on(tmp_path, monkeypatch, capsys, jobs):
    """The simulated crash (os.kill SIGSEGV in the stand-in reader): with a pool of 1 and 2 workers alike."""
    _stand_in(monkeypatch, crash="b")
    trials = tmp_path / "trials"
    trials.mkdir()
    for nm in ("a.c3d", "b.c3d", "c.c3d", "d.c3d"):
        (trials / nm).write_bytes(b"")
    out = tmp_path / "out"
    real = runner.run_many  # the process pool with ``jobs`` workers (--jobs is the Dask cluster's: test_cohort.py)
    monkeypatch.setattr(runner, "run_many", lambda paths, opts, **kw: real(paths, opts, jobs, kw.get("progress")))
    rc = cli.main(["run", "--preset", "lower_limb", str(trials), "-o", str(out), "--no-plots"])
    cap = capsys.readouterr()
    assert rc == 1
    assert f"gidsym: error: {trials / 'b.c3d'}: crashed: signal 11 in the C3D reader" in cap.err
    assert "3 of 4 trials processed" in cap.out
    assert sorted(p.name for p in out.iterdir()) == sorted(  # both legs of each good trial
        f"{s}_{sd}{x}" for s in "acd" for sd in ("right", "left") for x in (".csv", ".sto", "_notes.txt"))


@fork_only
def test_a_crash_while_writing_leaves_the_earlier_outputs(tmp_path, monkeypatch, capsys):
    trial = tmp_path / "w.c3d"
    trial.write_bytes(b"")
    out = tmp_path / "out"
    out.mkdir()
    old = {f"w_right{x}": f"earlier {x}" for x in (".csv", ".sto", "_notes.txt")}
    for k, v in old.items():
        (out / k).write_text(v)
    _stand_in(monkeypatch, crash="w", stage="write")
    rc = cli.main(["run", "--preset", "lower_limb", str(trial), "-o", str(out), "--no-plots"])
    cap = capsys.readouterr()
    assert rc == 2
    assert (f"{trial}: crashed: signal 11 while writing the outputs (SIGSEGV); its interrupted write rolled back "
            "(the earlier outputs, if any, as they were)") in cap.err
    assert {p.name: p.read_text() for p in out.iterdir()} == old


def test_gidsym_run_recovers_its_output_folder_first(tmp_path, monkeypatch, capsys):
    """A journal left by a killed write of other outputs in the folder is settled (and said)
    even when this run writes other names, or fails."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "x.csv").write_text("new")  # killed just after placing x.csv: its old content in the backup
    (out / ".x.csv.old.0123456789ab").write_text("old")
    (out / ".gidsym-journal-0123456789ab.json").write_text(
        '{"gidsym_file_set": 1, "committed": false, "files": '
        '[{"name": "x.csv", "temp": ".x.csv.tmp1", "backup": ".x.csv.old.0123456789ab"}]}')
    rc = cli.main(["run", "--preset", "lower_limb", str(tmp_path / "missing.c3d"), "-o", str(out)])
    err = capsys.readouterr().err
    assert rc == 2 and "does not exist" in err
    assert f"gidsym: note: {out}: rolled back an interrupted write of x.csv" in err
    assert sorted(p.name for p in out.iterdir()) == ["x.csv"] and (out / "x.csv").read_text() == "old"


@pytest.mark.skipif(not LOWER.is_dir(), reason=f"no {LOWER}")
def test_run_dot_inside_a_trial_folder_uses_its_name(tmp_path, monkeypatch, capsys):
    folder = tmp_path / "Lower_Limb_Gait"
    shutil.copytree(LOWER, folder)
    monkeypatch.chdir(folder)
    for arg in (".", "Segment.mat", "./"):
        out = tmp_path / f"out{len(arg)}"
        rc = cli.main(["run", arg, "-o", str(out), "--no-plots", "--backend", "numpy"])
        cap = capsys.readouterr()
        assert rc == 0, cap.err
        assert cap.out.startswith("Lower_Limb_Gait: 131 frames"), cap.out
        assert sorted(p.name for p in out.iterdir()) == [f"Lower_Limb_Gait{x}" for x in (".csv", ".sto", "_notes.txt")]
    monkeypatch.chdir(folder / "..")
    sub = folder / "sub"
    sub.mkdir()
    assert runner.trial_stem(runner.find_trials(Path("Lower_Limb_Gait/sub/.."))[0]) == "Lower_Limb_Gait"


@pytest.mark.skipif(not LOWER.is_dir(), reason=f"no {LOWER}")
def test_a_side_the_toolbox_folder_does_not_hold_is_refused(tmp_path, capsys):
    with pytest.raises(DataError, match=r"Lower_Limb_Gait.*--side left.*holds the right"):
        runner.read_trial(LOWER, side="left")
    assert runner.read_trial(LOWER, side="right").side == "right"
    out = tmp_path / "out"
    rc = cli.main(["run", str(LOWER), "-o", str(out), "--side", "left", "--no-plots", "--backend", "numpy"])
    err = capsys.readouterr().err
    assert rc == 2
    assert f"gidsym: error: {LOWER}: --side left was asked, but this toolbox folder holds the right" in err
    assert not out.exists() or not any(out.iterdir())


def test_uncertainty_names_given_twice_are_refused(tmp_path, capsys):
    for specs in (["mass=10%,mass=5%"], ["mass=10%", "mass=5%"], ["thigh.com.y=0.01,com=0.02,thigh.com.y=0.02"]):
        with pytest.raises(GidsymError, match=r"--uncertainty: parameter '(mass|thigh.com.y)' given twice"):
            runner.parse_uncertainty(specs)
    (tmp_path / "w.c3d").write_bytes(b"")
    rc = cli.main(["run", "--preset", "lower_limb", str(tmp_path / "w.c3d"), "-o", str(tmp_path / "o"),
                   "--uncertainty", "mass=10%,mass=5%"])
    assert rc == 2
    assert "--uncertainty: parameter 'mass' given twice (10% and 5%)" in capsys.readouterr().err
    assert runner.parse_uncertainty(["mass=10%,com=0.02"]) == (("mass", "10%"), ("com", "0.02"))


def test_both_legs_are_reported_under_the_file_name():
    """A C3D file run for both legs writes ``walk_right.*`` and ``walk_left.*``; its lines start
    with the file's name (``walk.c3d: left: ...``), not the first leg's stem (``walk_right: left:``,
    what was printed before: seen failing). One leg, or a toolbox folder: the stem."""
    both = runner.TrialReport(path="data/walk.c3d", stem="walk_right", files=["o/walk_right.csv", "o/walk_left.csv"],
                              summary=["right: 221 frames", "left: 221 frames"], warnings=["left: plate3: ignored"])
    one = runner.TrialReport(path="data/walk.c3d", stem="walk_right", files=["o/walk_right.csv"],
                             summary=["221 frames"], warnings=["plate3: ignored"])
    out, _ = runner.summarise([both, one])
    assert out[0].startswith("walk.c3d: right: 221 frames; left: 221 frames; wrote walk_right.csv, walk_left.csv")
    assert out[1] == "  walk.c3d: left: plate3: ignored"
    assert out[2].startswith("walk_right: 221 frames; wrote walk_right.csv") and out[3] == "  walk_right: plate3: ignored"


@pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} not found (the project's data folder)")
def test_both_legs_failing_name_the_file_once(tmp_path):
    """walk.c3d has no medial knee and ankle markers, so ``--frames isb`` fails on both legs, with
    different messages (RKNM / LKNM): the error names the file once, then each leg's reason (it
    was ``walk.c3d: right leg: walk.c3d: the marker set ...``: seen failing)."""
    rc = cli.main(["run", "--preset", "lower_limb", str(WALK), "-o", str(tmp_path / "o"), "--frames", "isb"])
    assert rc != 0
    rep = runner.run_trial(str(WALK), runner.RunOptions(out=str(tmp_path / "o"), preset="lower_limb", frames="isb"))
    assert rep.error and rep.error.startswith("right leg: the marker set 'isb'") and "; left leg: the marker set" in rep.error
    assert str(WALK) not in rep.error


def test_ctrl_c_rolls_back_the_cut_write_and_ends_without_a_traceback(tmp_path, monkeypatch, capsys):
    # Ctrl-C while a worker was writing left the output folder mixed (new and old files) until
    # the next run, and the command ended in a KeyboardInterrupt traceback
    from tests.test_fs import OLD, _mixed_folder, _visible

    from gidsym import cli
    from gidsym.lab import runner

    out = _mixed_folder(tmp_path)  # a write of a new set cut after its first file
    assert _visible(out) != OLD
    trial = tmp_path / "t.c3d"
    trial.write_bytes(b"not read")

    def interrupted(*a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr(runner, "wait", interrupted)
    with pytest.raises(KeyboardInterrupt):
        runner.run_many([trial], runner.RunOptions(out=str(out), plots=False))
    assert _visible(out) == OLD  # rolled back before the interrupt went on
    monkeypatch.setattr(runner, "run_many", interrupted)
    assert cli.main(["run", "--preset", "lower_limb", str(trial), "-o", str(tmp_path / "o2"), "--no-plots"]) == 130
    err = capsys.readouterr().err
    assert "gidsym: interrupted" in err and "Traceback" not in err
