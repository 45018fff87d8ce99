"""The trial hot paths done at once (issue 11, item 3) against independent per-channel,
per-run and per-frame computations written here: the filter and the central differences of
many blocks in one call per run of finite frames (each block keeps its own gaps), the
quaternion sign continuity without a frame loop, gaps never spreading through process(), and
the C3D parse kept between readings of the same bytes only."""

import dataclasses
import shutil

import numpy as np
import pytest
from scipy import signal
from tests.helpers import DATA

import gidsym
from gidsym.lab import c3d as c3dmod
from gidsym.lab import kinematics as kin
from gidsym.lab.trial import Load

WALK = DATA / "walk.c3d"
LOWER = DATA / "dumas_sample" / "Lower_Limb_Gait"
RATE, FC, ORDER = 100.0, 6.0, 4


def _runs(mask):
    """Half-open runs of True in a (T,) mask, written out frame by frame."""
    out, start = [], None
    for t, m in enumerate(list(mask) + [False]):
        if m and start is None:
            start = t
        elif not m and start is not None:
            out.append((start, t))
            start = None
    return out


def _per_channel(x, fn, min_len):
    """fn on each column of each run (where the whole block x[t] is finite) of x (T, k)."""
    out = np.full(x.shape, np.nan)
    for a, b in _runs(np.all(np.isfinite(x), axis=1)):
        if b - a >= min_len:
            for j in range(x.shape[1]):
                out[a:b, j] = fn(x[a:b, j])
    return out


def _blocks(rng, T=131):
    """Five (T, 3) blocks: no gap; a gap 50–52; the same gap (grouped with the previous one); a
    short first run (0–5) then a gap; one NaN component only (frame 90)."""
    smooth = np.cumsum(rng.normal(size=(T, 15)), axis=0)
    blocks = [smooth[:, 3 * k:3 * k + 3].copy() for k in range(5)]
    blocks[1][50:53] = np.nan
    blocks[2][50:53] = np.nan
    blocks[3][6:9] = np.nan
    blocks[4][90, 1] = np.nan
    return blocks


def test_filter_blocks_equal_per_channel_filtfilt_run_by_run(rng):
    blocks = _blocks(rng)
    b, a = signal.butter(ORDER, FC / (RATE / 2))
    sos = signal.butter(ORDER, FC / (RATE / 2), output="sos")
    pad = 3 * (max(len(a), len(b)) - 1)  # MATLAB's 12
    diff = kin.Differentiator(RATE, FC, ORDER)
    got = diff.filter_blocks(blocks, [f"block {k}" for k in range(5)])
    for k, x in enumerate(blocks):
        ref = _per_channel(x, lambda v: signal.sosfiltfilt(sos, v, padtype="odd", padlen=pad), pad + 1)
        assert np.array_equal(got[k], ref, equal_nan=True), k  # the same arithmetic: bit for bit
        # and MATLAB's transfer-function filtfilt (accurate at this order) to 1e-12 of the signal
        ba = _per_channel(x, lambda v: signal.filtfilt(b, a, v, padtype="odd", padlen=pad), pad + 1)
        assert np.array_equal(np.isnan(ba), np.isnan(got[k]))
        assert np.nanmax(np.abs(got[k] - ba)) < 1e-12 * np.nanmax(np.abs(x)), k
    assert np.isnan(got[3][:9]).all() and np.isfinite(got[3][9:]).all()
    assert np.isnan(got[4][90]).all() and np.isfinite(got[4][91:]).all()  # the frame's other components too
    # the notes: one, for the short run, worded as by_runs words it
    assert [n.text for n in diff.notes] == [
        "block 3: frames 0–5 (6 frame(s) between gaps) too short to process (needs ≥ 13): set to NaN"]
    # the 2-D form (one matrix, column blocks) gives the same
    X = np.concatenate(blocks, axis=1)
    assert np.array_equal(diff.filter_columns(X, [3] * 5), np.concatenate(got, axis=1), equal_nan=True)


def test_derivatives_blocks_equal_per_channel_gradient_run_by_run(rng):
    blocks = _blocks(rng)
    diff = kin.Differentiator(RATE, FC, ORDER)
    d1, d2 = diff.derivatives_blocks(blocks)
    dt = 1 / RATE
    for k, x in enumerate(blocks):
        r1 = _per_channel(x, lambda v: np.gradient(v, dt), 13)
        r2 = _per_channel(r1, lambda v: np.gradient(v, dt), 13)
        assert np.array_equal(d1[k], r1, equal_nan=True) and np.array_equal(d2[k], r2, equal_nan=True), k
    # one block, the public one-signal form, agrees
    one1, one2 = diff.derivatives(blocks[1], "x")
    assert np.array_equal(one1, d1[1], equal_nan=True) and np.array_equal(one2, d2[1], equal_nan=True)


def _continuity_loop(q):
    """Sign continuity frame by frame (the definition): flip q_t when q_t · q_prev < 0, q_prev
    the last finite frame as already flipped."""
    q = q.copy()
    for j in range(q.shape[1]):
        prev = None
        for t in range(q.shape[0]):
            if not np.all(np.isfinite(q[t, j])):
                continue
            if prev is not None and np.dot(q[t, j], prev) < 0:
                q[t, j] = -q[t, j]
            prev = q[t, j]
    return q


def test_quaternion_continuity_against_the_frame_loop(rng):
    T = 200
    q = rng.normal(size=(T, 3, 4))
    q /= np.linalg.norm(q, axis=2, keepdims=True)
    q *= np.where(rng.random((T, 3, 1)) < 0.5, -1.0, 1.0)  # random signs
    assert np.array_equal(kin.quaternion_continuity(q), _continuity_loop(q))  # every frame finite
    q[40:44, 0] = np.nan  # a gap: compared across it with the last finite frame
    q[120, 2, 1] = np.nan
    q[70, 1] = [0.0, 0.0, 0.0, 1.0]  # orthogonal to its neighbours: q · prev = 0, the sign restarts
    q[69, 1] = [1.0, 0.0, 0.0, 0.0]
    q[71, 1] = [-1.0, 0.0, 0.0, 0.0]
    assert np.array_equal(kin.quaternion_continuity(q), _continuity_loop(q), equal_nan=True)


def _frames(trial, a, b):
    """The trial's frames a:b as a trial of their own."""
    cut = lambda v: None if v is None else np.array(v[a:b])  # noqa: E731
    loads = {k: Load(cop=cut(ld.cop), grf=cut(ld.grf), grm=cut(ld.grm), segment=ld.segment) for k, ld in trial.loads.items()}
    return dataclasses.replace(trial, p=cut(trial.p), R=cut(trial.R), R_above=cut(trial.R_above),
                               p_above=cut(trial.p_above), w=cut(trial.w), loads=loads, notes=[])


@pytest.mark.skipif(not LOWER.is_dir(), reason=f"{LOWER} is absent (the Dumas toolbox samples)")
@pytest.mark.parametrize("derivatives", ["differentiate-then-filter", "filter-then-differentiate"])
def test_a_gap_never_spreads_through_process(derivatives):
    """Poses missing at frames 60–62 of every segment: the frames before and after are those of
    the two pieces processed on their own (each run filtered and differentiated by itself, the
    segment above with them), bit for bit; the gap's frames are NaN."""
    trial = gidsym.read_dumas_mat(LOWER)
    gappy = _frames(trial, 0, trial.T)
    for arr in (gappy.p, gappy.R, gappy.R_above, gappy.p_above, gappy.w):
        arr[60:63] = np.nan
    res = gidsym.process(gappy, derivatives=derivatives)
    for a, b in ((0, 60), (63, trial.T)):
        part = gidsym.process(_frames(trial, a, b), derivatives=derivatives)
        for k in ("F", "M", "omega", "pdot", "omega_above", "pdot_above"):
            assert np.array_equal(getattr(res, k)[a:b], getattr(part, k)), (k, a)
    assert np.isnan(res.F[60:63]).all() and np.isnan(res.omega_above[60:63]).all()


@pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample)")
def test_the_c3d_parse_is_kept_for_the_same_bytes_only(tmp_path):
    c3dmod.clear_cache()
    p = tmp_path / "walk.c3d"
    shutil.copyfile(WALK, p)
    first = c3dmod.C3DFile(p)
    again = c3dmod.C3DFile(p)
    assert again.points["RTIO"] is first.points["RTIO"]  # kept, not parsed again
    with pytest.raises(ValueError):
        first.points["RTIO"][0, 0] = 0.0  # shared, so read-only
    # the trial holds its own arrays: changing it leaves the next reading alone
    trial = gidsym.read_c3d(p)
    trial.p_above[:] = 0.0
    trial.loads["plate4"].grf[:] = 0.0
    fresh = gidsym.read_c3d(p)
    assert np.isfinite(fresh.p_above).any() and not np.allclose(fresh.p_above, 0.0)
    assert np.nanmax(np.abs(fresh.loads["plate4"].grf)) > 100.0
    # the same size, one stored value changed (the first frame's first point coordinate): parsed again
    raw = bytearray(p.read_bytes())
    data_start = (int.from_bytes(raw[16:18], "little") - 1) * 512
    x0 = np.frombuffer(bytes(raw[data_start:data_start + 4]), "<f4")[0]
    raw[data_start:data_start + 4] = np.array([x0 + 100.0], "<f4").tobytes()
    p.write_bytes(bytes(raw))
    edited = c3dmod.C3DFile(p)
    label = next(iter(edited.points))
    assert edited.points[label] is not first.points[label]
    assert edited.points[label][0, 0] == pytest.approx(first.points[label][0, 0] + 100.0 * first.scale, abs=1e-6)
    c3dmod.clear_cache()


@pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample)")
def test_a_reading_that_changes_its_dicts_leaves_the_kept_parse_alone(tmp_path):
    # the points and params dicts were the kept parse's own: a virtual marker added to one
    # reading, or a PROCESSING value changed, appeared in every later reading of the file
    c3dmod.clear_cache()
    first = c3dmod.C3DFile(WALK)
    first.points["VIRT"] = np.zeros((first.T, 3))
    first.params["PROCESSING"] = {"RKneeWidth": {"value": [1.0]}}
    again = c3dmod.C3DFile(WALK)
    again.points.pop("RTIO")
    again.params.clear()
    third = c3dmod.C3DFile(WALK)
    assert "VIRT" not in third.points and "RTIO" in third.points
    assert third.params["PROCESSING"]["RKneeWidth"]["value"] != [1.0]
    assert third.points["RTIO"] is first.points["RTIO"]  # still kept: the arrays are shared (read-only)
    c3dmod.clear_cache()


@pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample)")
def test_a_file_replaced_while_it_is_parsed_is_not_kept(tmp_path, monkeypatch):
    # the bytes compared are read before ezc3d parses the path: a file replaced in between was
    # kept as (old bytes, new parse), and the next reading of the old bytes got the new numbers
    c3dmod.clear_cache()
    p = tmp_path / "walk.c3d"
    shutil.copyfile(WALK, p)
    old = p.read_bytes()
    raw = bytearray(old)
    data_start = (int.from_bytes(raw[16:18], "little") - 1) * 512
    x0 = np.frombuffer(bytes(raw[data_start:data_start + 4]), "<f4")[0]
    raw[data_start:data_start + 4] = np.array([x0 + 100.0], "<f4").tobytes()
    parse = c3dmod.C3DFile._parse

    def replaced_then_parsed(self):
        p.write_bytes(bytes(raw))
        parse(self)

    monkeypatch.setattr(c3dmod.C3DFile, "_parse", replaced_then_parsed)
    c3dmod.C3DFile(p)
    monkeypatch.setattr(c3dmod.C3DFile, "_parse", parse)
    p.write_bytes(old)  # the old bytes again: their own numbers, not the replacement's
    label = next(iter(c3dmod.C3DFile(WALK).points))
    assert np.array_equal(c3dmod.C3DFile(p).points[label], c3dmod.C3DFile(WALK).points[label], equal_nan=True)
    c3dmod.clear_cache()


@pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample)")
def test_a_file_beyond_the_cache_budget_is_not_kept(monkeypatch):
    c3dmod.clear_cache()
    monkeypatch.setattr(c3dmod, "CACHE_BYTES", WALK.stat().st_size)  # less than the bytes and the arrays
    first, again = c3dmod.C3DFile(WALK), c3dmod.C3DFile(WALK)
    assert again.points["RTIO"] is not first.points["RTIO"]
    assert np.array_equal(again.points["RTIO"], first.points["RTIO"], equal_nan=True)
    assert not c3dmod._CACHE
