"""Cohorts (issue 14): the tidy table of a leg against the Result's arrays and an independent
time normalisation, the group curves, each trial written once per run (a worker of a local Dask
cluster of two killed in the middle of a write, a late "zombie" attempt), ``--resume``, and
``gidsym run --scheduler`` / ``gidsym report`` end to end.

The cluster: ``LocalCluster(n_workers=2, threads_per_worker=1, processes=True)`` on 127.0.0.1,
one for the module (closed at its end; its nannies restart a killed worker). The trials: copies
of the toolbox's Lower_Limb_Gait folder (131 frames, real reader), numpy backend, no plots.
"""

from __future__ import annotations

import base64
import dataclasses
import io
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from tests.helpers import DATA

pytest.importorskip("dask.distributed", reason="the cohort extra (gidsym[cohort]) is not installed")
pytest.importorskip("pyarrow", reason="the cohort extra (gidsym[cohort]) is not installed")

from distributed.diagnostics.plugin import WorkerPlugin  # noqa: E402

import gidsym  # noqa: E402
from gidsym import cli  # noqa: E402
from gidsym.lab import cohort, files, outputs, report, runner  # noqa: E402
from gidsym.lab.synthetic import gait_result  # noqa: E402

LOWER = DATA / "dumas_sample" / "Lower_Limb_Gait"
needs_lower = pytest.mark.skipif(not LOWER.is_dir(), reason=f"no {LOWER}")
WALK = DATA / "walk.c3d"
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"no {WALK}")
#: The plane each JCS axis of the lower limb's joints carries (docs/method.md §11: the ankle is a
#: zyx joint, its e2 the long axis; the knee and hip zxy), and the axes in plane order.
PLANE_OF = {"ankle": {"e1": "sagittal", "e2": "transverse", "e3": "frontal"},
            "knee": {"e1": "sagittal", "e2": "frontal", "e3": "transverse"},
            "hip": {"e1": "sagittal", "e2": "frontal", "e3": "transverse"}}
IN_PLANE_ORDER = {"ankle": [0, 2, 1], "knee": [0, 1, 2], "hip": [0, 1, 2]}


# -- the table and the curves, no cluster --------------------------------------------------------
def test_a_legs_rows_are_the_results_arrays_at_each_cycle_frame():
    r = gait_result(body_mass=60.0, height=1.6, cycles=2, margin_s=0.3)
    df = cohort.leg_table(r, "syn", "right").to_pandas()
    t = np.asarray(r.time)
    strikes = sorted(r.trial.events["Right Foot Strike"])
    assert len(strikes) == 3  # two complete cycles
    W, P = r.joint_wrench("jcs"), r.power()
    joints = outputs.joint_names(r)
    # the frames of each cycle, computed here from the events: the last frame at or before the
    # strike to the first at or after the next one
    expect = []
    for k, (a, b) in enumerate(zip(strikes[:-1], strikes[1:])):
        idx = [i for i in range(len(t)) if t[t <= a].max() <= t[i] <= t[t >= b].min()]
        expect += [(i, k, 100 * (t[i] - a) / (b - a)) for i in idx]
    inside = {i for i, _, _ in expect}
    expect += [(i, -1, np.nan) for i in range(len(t)) if i not in inside]
    expect.sort()
    for ji, j in enumerate(joints):
        for q, arr, comps in (("force", W["F"], ("e1", "e2", "e3")), ("moment", W["M"], ("e1", "e2", "e3")),
                              ("power", P[:, :, None], ("",))):
            for ci, c in enumerate(comps):
                s = df[(df.joint == j) & (df.quantity == q) & (df.component == c)]
                assert list(zip(s.frame, s.cycle)) == [(i, k) for i, k, _ in expect], (j, q, c)
                np.testing.assert_allclose(s.percent, [p for _, _, p in expect], rtol=0, atol=1e-9)
                np.testing.assert_array_equal(s.value, arr[s.frame.to_numpy(), ji, ci])
                np.testing.assert_array_equal(s.time, t[s.frame.to_numpy()])
                assert set(s.unit) == {cohort.QUANTITIES[q][0]}
                assert set(s.plane) == {PLANE_OF[j][c] if c else ""}, (j, q, c)
    assert len(df) == len(expect) * len(joints) * 7
    assert set(df.trial) == {"syn"} and set(df.side) == {"right"} and set(df.coordinates) == {"jcs"}
    assert set(df.convention) == {"axes"}
    assert set(df.body_mass) == {60.0} and set(df.height) == {1.6}
    assert df[df.cycle >= 0].plated.all() and not df[df.cycle < 0].plated.any()


def test_group_curves_are_the_time_normalised_curves_and_their_mean_and_sd():
    """From the table alone: each trial side's curve equals gidsym.lab.outputs.cycle_curves of
    its Result (time_normalise: interpolation in time, not in the table's percent), the mean
    of its cycles; the band is numpy's mean ± SD (ddof 1) of those."""
    import pandas as pd

    ra = gait_result(body_mass=60.0, cycles=2, margin_s=0.3)
    rb = gait_result(body_mass=80.0, margin_s=0.3)
    df = pd.concat([cohort.leg_table(ra, "a", "right").to_pandas(), cohort.leg_table(rb, "b", "right").to_pandas()])
    cycles_a = outputs.plate_cycles(ra)
    assert len(cycles_a) == 2

    def planes(x):  # JCS components (P, n, 3) in plane order
        return np.stack([x[:, i, IN_PLANE_ORDER[j]] for i, j in enumerate(("ankle", "knee", "hip"))], axis=1)

    ref_a = planes(np.mean([outputs.cycle_curves(ra, "M", cycle=c) for c in cycles_a], axis=0))
    ref_b = planes(outputs.cycle_curves(rb, "M", cycle=0))
    g = report.cohort_curves(df, "moment", per_kg=False)
    assert g.labels == ["a right", "b right"] and g.cycles == [2, 1] and g.joints == ("ankle", "knee", "hip")
    assert g.components == ("sagittal", "frontal", "transverse") and not g.by_side
    assert g.titles[0] == ["ankle sagittal (e1)\n+ dorsiflexor", "ankle frontal (e3)\n+ invertor",
                           "ankle transverse (e2)\n+ internal rotator"]  # right leg, axes: docs/method.md §11
    assert g.titles[1][0] == "knee sagittal (e1)\n+ extensor"
    np.testing.assert_allclose(g.curves[0], ref_a, rtol=1e-10, atol=1e-10 * np.abs(ref_a).max())
    np.testing.assert_allclose(g.curves[1], ref_b, rtol=1e-10, atol=1e-10 * np.abs(ref_b).max())
    mean, sd = g.mean_sd()
    np.testing.assert_allclose(mean, (ref_a + ref_b) / 2, rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(sd, np.abs(ref_a - ref_b) / np.sqrt(2), rtol=1e-9, atol=1e-9)
    per_kg = report.cohort_curves(df, "moment")  # every trial has a body mass: per kg by default
    assert per_kg.unit == "N·m/kg"
    np.testing.assert_allclose(per_kg.curves[1], ref_b / 80.0, rtol=1e-10, atol=1e-10)
    power = report.cohort_curves(df, "power", per_kg=False)
    np.testing.assert_allclose(power.curves[1][:, :, 0], outputs.cycle_curves(rb, "power", cycle=0),
                               rtol=1e-10, atol=1e-9)


def _units_line(csv: Path) -> dict:
    """The CSV header's ``# units: force N/kg, moment N·m/kg, power W/kg (...)`` as quantity → unit."""
    line = next(ln for ln in csv.read_text().splitlines() if ln.startswith("# units:"))
    return dict(re.findall(r"(force|moment|power) ([^,\s]+)", line))


def _assert_table_is_csv(df, csv: Path, side: str) -> int:
    """Every row of ``df`` of ``side`` equals the per-trial CSV's number at its frame, in the
    column named by its joint, quantity and plane (``J_M_sagittal``; the ICS's ``J_M_X``), read
    with gidsym.lab.files.read_csv (10 significant digits: rtol 1e-9); its unit that of the
    CSV's header. Returns the number of values compared."""
    labels, data = files.read_csv(csv)
    units = _units_line(csv)
    d = df[df.side == side]
    assert len(d) > 0
    n = 0
    for (joint, quantity, plane, comp), g in d.groupby(["joint", "quantity", "plane", "component"]):
        if quantity == "power":
            assert plane == "" and comp == ""
            col = f"{joint}_power"
        else:
            col = f"{joint}_{'M' if quantity == 'moment' else 'F'}_{plane or comp.upper()}"
        np.testing.assert_allclose(g.value, data[g.frame.to_numpy(), labels.index(col)], rtol=1e-9, atol=0,
                                   err_msg=f"{csv.name} {col}")
        np.testing.assert_allclose(g.time, data[g.frame.to_numpy(), 0], rtol=1e-9, atol=1e-12)
        assert set(g.unit) == {units[quantity]}, (col, set(g.unit), units)
        n += len(g)
    return n


@pytest.mark.parametrize("convention, frame", [("axes", None), ("axes", "ics"), ("plug-in-gait", None),
                                               ("isb-internal", None)])
def test_the_table_holds_the_per_trial_csvs_numbers(tmp_path, convention, frame):
    """The table's values are the CSV's (signed and scaled by the convention), its unit the
    CSV's, its plane the CSV column's, its component the frame's axis. Seen failing with the
    values taken from joint_wrench (plug-in-gait, isb-internal) and with the power not per kg."""
    r = gait_result(body_mass=60.0, height=1.6, cycles=2, margin_s=0.3)
    files.write_outputs(r, tmp_path, stem="syn", frame=frame, plots=False, convention=convention)
    df = cohort.leg_table(r, "syn", "right", convention, frame).to_pandas()
    n = _assert_table_is_csv(df, tmp_path / "syn.csv", "right")
    assert n == len(df)
    assert set(df.convention) == {convention}
    want_frame = {"plug-in-gait": "distal", "isb-internal": "jcs"}.get(convention, frame or "jcs")
    assert set(df.coordinates) == {want_frame}
    wrench = df[df.quantity != "power"]
    if frame == "ics":  # no anatomical planes
        assert set(wrench.plane) == {""} and set(wrench.component) == {"x", "y", "z"}
    elif want_frame == "jcs":
        assert all(PLANE_OF[j][c] == p for j, p, c in wrench[["joint", "plane", "component"]].itertuples(index=False))
    else:  # a segment's SCS: sagittal about z, frontal about x, transverse about y
        assert {(p, c) for p, c in wrench[["plane", "component"]].itertuples(index=False)} == {
            ("sagittal", "z"), ("frontal", "x"), ("transverse", "y")}
    assert set(df[df.quantity == "power"].plane) == {""}
    if convention == "plug-in-gait":
        assert set(df.unit) == {"N/kg", "N·m/kg", "W/kg"}


def _mirrored(df, trial: str, flip: bool):
    """The rows of ``df`` as those of a left leg, named ``trial``: the mirror image of the right
    leg (lab z → −z) has, in the ``axes`` convention, the opposite frontal and transverse
    moments and the opposite medio-lateral (sagittal) force (docs/method.md §11: the frames' Z
    points to the subject's right on both legs); ``flip`` False: values as they are (a named
    convention: the same sign for the same motion on both sides)."""
    d = df.copy()
    d["trial"], d["side"] = trial, "left"
    if flip:
        neg = (((d.quantity == "moment") & d.plane.isin(["frontal", "transverse"]))
               | ((d.quantity == "force") & (d.plane == "sagittal")))
        d.loc[neg, "value"] = -d.loc[neg, "value"]
    return d


def test_axes_tables_of_both_sides_are_drawn_side_by_side_not_pooled():
    """axes, both sides: one band per side (the left's frontal mean is minus the right's, which
    pooling would cancel), titles with each side's meaning of +; power pooled. A named
    convention (isb-internal) with the same two sides: pooled. Seen failing with the sides
    pooled (by_side forced False: one band, the frontal mean 0)."""
    import pandas as pd

    ra, rb = gait_result(body_mass=60.0, margin_s=0.3), gait_result(body_mass=80.0, cycles=2, margin_s=0.3)
    right = pd.concat([cohort.leg_table(ra, "a", "right").to_pandas(), cohort.leg_table(rb, "b", "right").to_pandas()])
    df = pd.concat([right, _mirrored(right[right.trial == "a"], "c", True),
                    _mirrored(right[right.trial == "b"], "d", True)])
    only_right = report.cohort_curves(right, "moment", per_kg=False)
    g = report.cohort_curves(df, "moment", per_kg=False)
    assert g.by_side and g.sides == ["right", "right", "left", "left"]
    bands = g.bands()
    assert [(side, n) for side, n, _, _ in bands] == [("right", 2), ("left", 2)]
    mean_r, sd_r = only_right.mean_sd()
    np.testing.assert_allclose(bands[0][2], mean_r, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(bands[0][3], sd_r, rtol=1e-12, atol=1e-12)
    flip = np.array([1.0, -1.0, -1.0])  # sagittal, frontal, transverse
    np.testing.assert_allclose(bands[1][2], mean_r * flip, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(bands[1][3], sd_r, rtol=1e-12, atol=1e-12)
    assert np.nanmax(np.abs(mean_r[:, 1, 1])) > 1.0  # the knee's frontal moment: pooling would give 0
    assert g.titles[1][1] == "knee frontal (e2)\n+ adductor (R), abductor (L)"
    assert g.titles[1][0] == "knee sagittal (e1)\n+ extensor"  # the same on both sides
    fig = report.curves_figure_of(g)
    panels = fig.axes[:9]
    assert all(len(ax.collections) == 2 for ax in panels)  # two ± 1 SD bands in every panel
    assert "per side, not pooled" in fig.get_suptitle()
    force = report.cohort_curves(df, "force", per_kg=False)
    assert force.by_side and force.titles[1][0] == "knee sagittal (e1)\n+ lateral (R), medial (L)"
    power = report.cohort_curves(df, "power", per_kg=False)  # a scalar: the same meaning on both sides
    assert not power.by_side and [n for _, n, _, _ in power.bands()] == [4]
    named = pd.concat([cohort.leg_table(ra, "a", "right", "isb-internal").to_pandas(),
                       cohort.leg_table(rb, "b", "right", "isb-internal").to_pandas()])
    both = pd.concat([named, _mirrored(named[named.trial == "a"], "c", False),
                      _mirrored(named[named.trial == "b"], "d", False)])
    gn = report.cohort_curves(both, "moment", per_kg=False)
    assert not gn.by_side and [(side, n) for side, n, _, _ in gn.bands()] == [("", 4)]
    assert gn.titles[1][1] == "knee frontal (e2)\n+ abductor"
    np.testing.assert_allclose(gn.mean_sd()[0], report.cohort_curves(named, "moment", per_kg=False).mean_sd()[0],
                               rtol=1e-12, atol=1e-12)


def test_per_kg_values_are_not_divided_again_and_mixed_tables_are_refused():
    """plug-in-gait's N·m/kg drawn as they are (the time-normalised JointMoments columns, not
    divided by the mass again); a table mixing conventions or frames: an error naming them."""
    import pandas as pd

    r = gait_result(body_mass=80.0, margin_s=0.3)
    pig = cohort.leg_table(r, "p", "right", "plug-in-gait").to_pandas()
    g = report.cohort_curves(pig, "moment")
    assert g.unit == "N·m/kg" and g.per_kg
    jm = r.joint_moments(convention="plug-in-gait")
    cyc = outputs.plate_cycles(r)[0]
    ref = outputs.time_normalise(jm.M, r.time, cyc.start, cyc.end, 101)  # already per kg
    np.testing.assert_allclose(g.curves[0], ref, rtol=1e-10, atol=1e-10 * np.abs(ref).max())
    assert report.cohort_curves(pig, "power").unit == "W/kg"
    with pytest.raises(gidsym.GidsymError, match="per kg already.*plug-in-gait"):
        report.cohort_curves(pig, "moment", per_kg=False)
    axes = cohort.leg_table(r, "a", "right").to_pandas()
    with pytest.raises(gidsym.GidsymError, match=r"mixes sign conventions: 'axes' \(trials a\); 'plug-in-gait' "
                                                 r"\(trials p\).*--convention"):
        report.cohort_curves(pd.concat([axes, pig]), "moment")
    ics = cohort.leg_table(r, "i", "right", "axes", "ics").to_pandas()
    with pytest.raises(gidsym.GidsymError, match=r"mixes frames \(coordinates\): 'jcs' \(trials a\); 'ics' "
                                                 r"\(trials i\)"):
        report.cohort_curves(pd.concat([axes, ics]), "force")
    gi = report.cohort_curves(ics, "moment", per_kg=False)  # the ICS: no planes, panels by component
    assert gi.components == ("x", "y", "z") and gi.titles[0] == ["ankle x", "ankle y", "ankle z"]


def test_the_settings_hash_holds_the_convention():
    opts = runner.RunOptions(out="o")
    digest = cohort.settings_digest
    assert digest(opts) == digest(dataclasses.replace(opts, frame="jcs", projection="non-orthogonal"))
    assert len({digest(dataclasses.replace(opts, convention=c)) for c in ("axes", "plug-in-gait", "isb-internal")}) == 3
    assert digest(opts) != digest(dataclasses.replace(opts, frame="ics"))


# -- the cluster ---------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def client():
    import dask
    from dask.distributed import Client, LocalCluster

    with dask.config.set(cohort.LOCAL_SCHEDULER):  # as gidsym run --jobs: no trial queued behind another
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address="127.0.0.1:0", silence_logs=40)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def _trials(folder: Path, names) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for nm in names:
        shutil.copytree(LOWER, folder / nm)
    return folder


def _opts(out: Path, **kw) -> runner.RunOptions:
    return runner.RunOptions(out=str(out), backend="numpy", plots=False, **kw)


def _hidden(out: Path):
    return sorted(p.name for p in out.iterdir() if p.name.startswith("."))


class Chaos(WorkerPlugin):
    """On every worker (and on the one a nanny starts in place of a dead one): log each file set
    committed (its names, one line) to ``log``; the first write of the whole cluster (the one that
    creates ``marker``) kills its worker process after placing its second file."""

    name = "gidsym-test-chaos"

    def __init__(self, log: str, marker: str) -> None:
        self.log, self.marker = log, marker

    def setup(self, worker) -> None:
        from gidsym import _fs

        self.real = real = _fs._write_set
        log, marker = self.log, self.marker

        def write_set(out, files, dir_fd):
            try:
                os.close(os.open(marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
                first = True
            except FileExistsError:
                first = False
            if first:
                placed, replace = [], os.replace

                def dying_replace(src, dst):
                    replace(src, dst)
                    if not Path(dst).name.startswith(_fs.JOURNAL_PREFIX):
                        placed.append(dst)
                        if len(placed) == 2:
                            os._exit(1)  # killed mid-write: a journal, two files placed, temporaries

                _fs.os.replace = dying_replace
            real(out, files, dir_fd)
            with open(log, "a") as f:
                f.write(" ".join(sorted(files)) + "\n")

        _fs._write_set = write_set

    def teardown(self, worker) -> None:
        from gidsym import _fs

        _fs._write_set = self.real


@needs_lower
def test_a_worker_killed_mid_write_is_retried_and_each_trial_is_written_once(client, tmp_path):
    trials = _trials(tmp_path / "trials", ["s1", "s2", "s3", "s4"])
    (trials / "broken").mkdir()
    (trials / "broken" / "Segment.mat").write_bytes(b"not a mat file")
    out = tmp_path / "out"
    log, marker = tmp_path / "commits.log", tmp_path / "killed"
    client.register_plugin(Chaos(str(log), str(marker)))
    try:
        stream = io.StringIO()
        done = cohort.run(runner.find_trials(trials), _opts(out), client=client,
                          progress=runner.Progress(5, stream=stream))
    finally:
        client.unregister_worker_plugin(Chaos.name)
    assert marker.exists()  # a worker did die in the middle of a write
    by = {r.stem: r for r in done.reports}
    assert by["broken"].error and "Segment.mat" in by["broken"].error  # reported by name, the others finish
    assert all(by[s].error is None for s in ("s1", "s2", "s3", "s4")), [r.error for r in done.reports]
    sets = sorted(log.read_text().splitlines())
    assert sets == sorted(f"{s}.csv {s}.sto {s}_notes.txt {s}_table.parquet" for s in ("s1", "s2", "s3", "s4"))
    assert _hidden(out) == []  # no temporary, backup or journal left
    assert sorted(p.name for p in out.iterdir()) == sorted(
        [f"{s}{x}" for s in ("s1", "s2", "s3", "s4") for x in (".csv", ".sto", "_notes.txt", "_table.parquet")]
        + ["cohort.parquet"])
    df = gidsym.read_cohort(out)
    assert sorted(df.trial.unique()) == ["s1", "s2", "s3", "s4"] and done.rows == len(df)
    one = df[df.trial == "s1"].drop(columns="trial").reset_index(drop=True)
    for s in ("s2", "s3", "s4"):  # the same input: the same rows
        assert one.equals(df[df.trial == s].drop(columns="trial").reset_index(drop=True))
    lines = stream.getvalue().splitlines()
    assert len(lines) == 5 and lines[-1].startswith("[##############################] 5/5")
    assert sum("broken failed" in x for x in lines) == 1


class CrashingReader(WorkerPlugin):
    """The toolbox reader of every worker kills its process on a trial named ``crash``."""

    name = "gidsym-test-crashing-reader"

    def setup(self, worker) -> None:
        self.real = real = runner.read_dumas_mat

        def read(path):
            if Path(path).name == "crash":
                os._exit(11)
            return real(path)

        runner.read_dumas_mat = read

    def teardown(self, worker) -> None:
        runner.read_dumas_mat = self.real


@needs_lower
def test_a_trial_that_kills_every_worker_is_reported_and_the_others_finish(client, tmp_path):
    trials = _trials(tmp_path / "trials", ["ok", "crash"])
    out = tmp_path / "out"
    scheduler = client.cluster.scheduler  # in this process: give up after the first death, not the fourth
    allowed, scheduler.allowed_failures = scheduler.allowed_failures, 0
    client.register_plugin(CrashingReader())
    try:
        done = cohort.run(runner.find_trials(trials), _opts(out), client=client)
    finally:
        client.unregister_worker_plugin(CrashingReader.name)
        scheduler.allowed_failures = allowed
    by = {r.stem: r for r in done.reports}
    assert by["crash"].error.startswith("crashed: every Dask worker that ran it died"), by["crash"].error
    assert by["ok"].error is None
    assert sorted(gidsym.read_cohort(out).trial.unique()) == ["ok"]
    assert _hidden(out) == [] and not any(p.name.startswith("crash") for p in out.iterdir())
    assert runner.summarise(done.reports)[1] == [f"gidsym: error: {trials / 'crash'}: {by['crash'].error}"]


@needs_lower
def test_an_attempt_that_finishes_late_writes_nothing(tmp_path):
    """A "zombie" attempt (cut off from the scheduler, its task done again elsewhere) finds its
    leg written by this run under the folder's lock and leaves the files as they are."""
    trials = _trials(tmp_path / "trials", ["z"])
    out = tmp_path / "out"
    opts = _opts(out)
    run = cohort.RunRecord(id="0123456789abcdef", settings=cohort.settings_digest(opts))
    first = cohort._trial_task(str(trials / "z"), "z", opts, run)
    assert first.report.error is None and first.parts == ["z_table.parquet"]
    before = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.iterdir()}
    late = cohort._trial_task(str(trials / "z"), "z", opts, run)
    assert late.report.error is None and late.parts == ["z_table.parquet"]
    assert {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in out.iterdir()} == before
    again = cohort._trial_task(str(trials / "z"), "z", opts, dataclasses.replace(run, id="fedcba9876543210"))
    assert again.parts == ["z_table.parquet"]  # another run writes them again
    assert (out / "z.csv").stat().st_ino != before["z.csv"][0]


@needs_lower
def test_resume_skips_trials_with_the_same_input_and_settings(client, tmp_path):
    trials = _trials(tmp_path / "trials", ["r1", "r2"])
    out = tmp_path / "out"
    opts = _opts(out)
    paths = runner.find_trials(trials)
    cohort.run(paths, opts, client=client)
    inode = {p.name: p.stat().st_ino for p in out.iterdir()}
    rows = len(gidsym.read_cohort(out))
    same = cohort.run(paths, opts, client=client, resume=True)
    assert same.resumed == ["r1", "r2"] and same.rows == rows
    assert {p.name: p.stat().st_ino for p in out.iterdir() if p.name != "cohort.parquet"} == {
        k: v for k, v in inode.items() if k != "cohort.parquet"}
    (trials / "r2" / "Readme.txt").write_text("edited")  # r2's input content changed
    changed = cohort.run(paths, opts, client=client, resume=True)
    assert changed.resumed == ["r1"] and (out / "r2.csv").stat().st_ino != inode["r2.csv"]
    other = cohort.run(paths, dataclasses.replace(opts, cutoff_hz=4.0), client=client, resume=True)
    assert other.resumed == [] and other.rows == rows  # a setting changed: every trial again, the table rebuilt
    isb = dataclasses.replace(opts, cutoff_hz=4.0, convention="isb-internal")
    named = cohort.run(paths, isb, client=client, resume=True)
    assert named.resumed == [] and named.rows == rows  # another convention: every trial again
    assert set(gidsym.read_cohort(out).convention) == {"isb-internal"}
    rec = cohort.part_record(out / "r1_table.parquet")
    assert (rec["convention"], rec["frame"], rec["projection"]) == ("isb-internal", "jcs", "non-orthogonal")
    assert cohort.run(paths, isb, client=client, resume=True).resumed == ["r1", "r2"]
    assert _hidden(out) == []


@needs_walk
def test_both_legs_of_a_c3d_trial_are_in_the_table_as_in_their_csvs(client, tmp_path):
    """walk.c3d (both legs, real reader and plates) on the cluster, in ``axes`` and
    ``plug-in-gait``: every row of each leg equals its CSV's number; the report draws the
    ``axes`` sides apart and pools plug-in-gait's, per kg as the table has them."""
    for convention in ("axes", "plug-in-gait"):
        out = tmp_path / convention
        done = cohort.run([WALK], _opts(out, preset="lower_limb", convention=convention), client=client)
        assert [r.error for r in done.reports] == [None]
        df = gidsym.read_cohort(out)
        assert set(df.side) == {"right", "left"} and set(df.convention) == {convention}
        for side in ("right", "left"):
            assert _assert_table_is_csv(df, out / f"walk_{side}.csv", side) == (df.side == side).sum()
        g = report.cohort_curves(df, "moment")
        assert g.by_side == (convention == "axes") and g.unit == "N·m/kg"
        assert [side for side, _, _, _ in g.bands()] == (["right", "left"] if convention == "axes" else [""])
        assert report.write_report(out)


@needs_lower
def test_gidsym_run_scheduler_then_report(client, tmp_path, capsys):
    trials = _trials(tmp_path / "trials", ["c1", "c2"])
    out = tmp_path / "out"
    rc = cli.main(["run", str(trials), "-o", str(out), "--scheduler", client.scheduler.address, "--backend", "numpy",
                   "--no-plots"])
    cap = capsys.readouterr()
    assert rc == 0, cap.err
    assert f"cohort table: {out / 'cohort.parquet'} (" in cap.out and "2 trials)" in cap.out
    assert "[##############################] 2/2" in cap.err  # progress on stderr
    assert cli.main(["report", str(out)]) == 0
    written = capsys.readouterr().out.split()
    assert sorted(Path(p).name for p in written) == ["cohort_force.png", "cohort_moment.png", "cohort_power.png",
                                                     "cohort_report.html"]
    page = (out / "cohort_report.html").read_text()
    images = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', page)
    assert len(images) == 3 and all(base64.b64decode(b).startswith(b"\x89PNG\r\n\x1a\n") for b in images)
    assert not re.search(r'(src|href)="(?!data:)', page)  # nothing to fetch: self-contained
    assert "c1 right" in page and "c2 right" in page
    rc = cli.main(["run", str(trials), "-o", str(out), "--scheduler", "tcp://127.0.0.1:9", "--jobs", "2"])
    assert rc == 2 and "either --jobs N" in capsys.readouterr().err


def test_run_cohort_checks_its_options(tmp_path):
    with pytest.raises(gidsym.GidsymError, match="unknown option.*cut_off"):
        gidsym.run_cohort(tmp_path, out=tmp_path / "o", cut_off=6.0)
    with pytest.raises(gidsym.GidsymError, match="no cohort table here"):
        gidsym.read_cohort(tmp_path)
    with pytest.raises(gidsym.GidsymError, match=r"missing: no such folder or file"):
        gidsym.read_cohort(tmp_path / "missing")  # a typo in the folder's name


@needs_lower
def test_run_cohort_on_its_own_local_cluster_leaves_no_process(tmp_path, capsys):
    """client=None: a local cluster of ``jobs`` workers, started and closed by run_cohort; a
    gidsym.Chain given is saved for the workers beside the outputs."""
    import multiprocessing

    trials = _trials(tmp_path / "trials", ["own"])
    out = tmp_path / "out"
    chain = gidsym.lower_limb(body_mass=90.0)
    before = set(multiprocessing.active_children())  # the module's cluster, when it runs
    done = gidsym.run_cohort(trials, chain=chain, out=out, jobs=1, backend="numpy", plots=False, progress=True)
    assert [r.error for r in done.reports] == [None]
    assert gidsym.Chain.load(out / "cohort_chain.toml").to_toml() == chain.to_toml()
    assert "[##############################] 1/1 own done" in capsys.readouterr().err
    assert set(multiprocessing.active_children()) <= before
    df = gidsym.read_cohort(out / "cohort.parquet")
    assert len(df) == done.rows and set(df.trial) == {"own"}
