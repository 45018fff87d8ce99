"""gidsym.lab.conventions: the sign of every convention on both sides, from a static synthetic
leg whose loads give known extensor, abductor, external-rotator and plantarflexor moments; the
CLI's --convention and --filter-loads; Plug-in Gait's own stored moments of walk.c3d; the
foot-strike spikes that --filter-loads removes."""

from __future__ import annotations

import numpy as np
import pytest
from tests.helpers import DATA

import gidsym
from gidsym import cli
from gidsym.errors import InputError
from gidsym.lab import conventions as cv
from gidsym.lab import files as export
from gidsym.lab.frames import frame_from_xy
from gidsym.lab.outputs import result_cycle
from gidsym.lab.stored_moments import stored_moments
from gidsym.lab.trial import Load, Trial

WALK = DATA / "walk.c3d"
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample; CI has it)")
T = 30  # static frames (the 6 Hz filter needs more than 12)
F_UP = 700.0  # N, the vertical ground reaction
FREE_Y = 10.0  # N·m, the free moment about the vertical on the right foot


def _mirror(v):
    """The mirror image through the sagittal plane (lab z → −z) of points or polar vectors."""
    return np.asarray(v, float) * np.array([1.0, 1.0, -1.0])


def _leg(side):
    """A static leg in a Y-up lab (X forward, Z to the subject's right), foot on the ground:
    ankle A, knee K (forward of the ankle: a flexed knee), hip H; the thigh adducted a little,
    the foot toed out. The ground reaction pushes up at a CoP medial to every joint, in front of
    the ankle and the hip, behind the knee, with a free moment turning the foot internally. The
    segments weigh a millionth of a gram: each joint carries the ground reaction alone.

    So, physically, on both legs: internal plantarflexor, knee and hip extensor moments
    (the force behind the knee flexes it, in front of the hip flexes it, in front of the
    ankle dorsiflexes it), abductor (evertor at the ankle) moments (the force medial to the
    joints adducts them, inverts the foot), external-rotator moments. The left leg is the mirror
    image of the right (points and forces z → −z, the free moment, an axial vector, (x, y) → −(x, y)),
    its frames ISB again (Z to the right)."""
    A = np.array([0.0, 0.08, 0.10])
    K = np.array([0.06, 0.48, 0.11])
    H = np.array([0.0, 0.90, 0.09])
    cop = np.array([0.03, 0.0, 0.07])  # 3 cm forward of the ankle and hip, behind the knee; medial
    toe = np.array([np.cos(0.15), 0.0, np.sin(0.15)])  # toed out (the toe lateral, +z on the right)
    pelvis_origin = np.array([0.03, 0.98, 0.0])
    free = np.array([0.0, FREE_Y, 0.0])
    if side == "left":
        A, K, H, cop, toe, pelvis_origin = (_mirror(x) for x in (A, K, H, cop, toe, pelvis_origin))
        free = -_mirror(free)  # an axial vector: its in-plane components flip
    z_lab = np.array([0.0, 0.0, 1.0])

    def long_axis(y):  # ISB: Y along the segment, X = Y × Z forward, then Z = X × Y
        return frame_from_xy(np.cross(y, z_lab)[None], y[None])[0]

    R = np.stack([frame_from_xy(toe[None], np.array([[0.0, 1.0, 0.0]]))[0], long_axis(K - A), long_axis(H - K)])
    p = np.stack([A, K, H])
    trial = Trial(name=f"static {side}", rate=100.0, segments=("foot", "shank", "thigh"),
                  p=np.tile(p, (T, 1, 1)), R=np.tile(R, (T, 1, 1, 1)),
                  R_above=np.tile(np.eye(3), (T, 1, 1)), p_above=np.tile(pelvis_origin, (T, 1)),
                  loads={"plate": Load(cop=np.tile(cop, (T, 1)), grf=np.tile([0.0, F_UP, 0.0], (T, 1)),
                                       grm=np.tile(free, (T, 1)), segment="foot")},
                  gravity=np.array([0.0, -9.81, 0.0]), body_mass=70.0,
                  chain=gidsym.lower_limb(body_mass=1e-6, side=side), joint_names=("ankle", "knee", "hip"),
                  joint_sequences=("zyx", "zxy", "zxy"), side=side)
    # the joint moments of a weightless leg: M_J = −(cop − J) × GRF − free moment (ICS)
    M = np.stack([-np.cross(cop - J, [0.0, F_UP, 0.0]) - free for J in (A, K, H)])
    return trial, M, R


def _jcs_components(M, R, side):
    """(3 joints, 3 planes) components of M (3, 3) ICS: JCS axes built here from the frames
    (e1 the proximal Z, e3 the distal X at the ankle, Y elsewhere, e2 their floating axis),
    the non-orthogonal projection by solving M = c1 e1 + c2 e2 + c3 e3; put in plane order."""
    prox = [R[1], R[2], np.eye(3)]
    out = np.empty((3, 3))
    for i in range(3):
        e1 = prox[i][:, 2]
        e3 = R[i][:, 0] if i == 0 else R[i][:, 1]
        e2 = np.cross(e1, e3) if i == 0 else np.cross(e3, e1)
        e2 /= np.linalg.norm(e2)
        c = np.linalg.solve(np.stack([e1, e2, e3], axis=1), M[i])
        out[i] = (c[0], c[2], c[1]) if i == 0 else c  # the ankle: e2 is transverse, e3 frontal
    return out


@pytest.fixture(scope="module")
def static():
    out = {}
    for side in ("right", "left"):
        trial, M, R = _leg(side)
        out[side] = (gidsym.process(trial), M, R)
    return out


@pytest.mark.parametrize("side", ["right", "left"])
def test_known_moments_have_their_signs_in_every_convention(static, side):
    """The weightless static leg (:func:`_leg`): its joint moments are extensor (plantarflexor at
    the ankle), abductor (evertor) and external rotator at every joint, on either leg. Expected,
    independently of gidsym's sign maps:

    * ``isb-internal``: all nine components positive, equal in size to the JCS components of the
      weightless-leg moment (projected here);
    * ``plug-in-gait``: all nine positive (the external flexion, adduction, internal rotation,
      dorsiflexion moments), equal in size to its components in the distal frame, per kg;
    * ``axes``: the components as they are, whose signs the geometry gives: sagittal −Z at the
      ankle and hip (plantarflexor, hip extensor), +Z at the knee, on both legs; frontal −X on
      the right, +X on the left (abductor), transverse −Y on the right, +Y on the left.
    Seen failing with the knee's flexion taken as +Z (the hip's) and with no left-side mirroring."""
    res, M, R = static[side]
    jcs = _jcs_components(M, R, side)
    distal = np.stack([R[i].T @ M[i] for i in range(3)])[:, [2, 0, 1]]  # z, x, y: sagittal, frontal, transverse
    mirrored = 1.0 if side == "right" else -1.0
    geometry = np.array([[-1, -mirrored, -mirrored], [1, -mirrored, -mirrored], [-1, -mirrored, -mirrored]])
    assert np.all(np.sign(jcs) == geometry) and np.all(np.abs(jcs) > 2.0)  # the scenario is what it says
    tol = dict(rtol=1e-6, atol=1e-6)
    axes = res.joint_moments("axes")
    np.testing.assert_allclose(axes.M, np.broadcast_to(jcs, (T, 3, 3)), **tol)
    isb = res.joint_moments("isb-internal")
    np.testing.assert_allclose(isb.M, np.broadcast_to(np.abs(jcs), (T, 3, 3)), **tol)
    pig = res.joint_moments("plug-in-gait")
    assert pig.unit_M == "N·m/kg" and pig.frame == "distal"
    assert pig["M"] is pig.M and pig["F"] is pig.F
    np.testing.assert_allclose(pig.M * 70.0, np.broadcast_to(np.abs(distal), (T, 3, 3)), **tol)
    assert [p[0] for p in isb.positive_M[1]] == ["extensor", "abductor", "external rotator"]
    assert [p[0] for p in isb.positive_M[0]] == ["plantarflexor", "evertor", "external rotator"]
    assert [p[0] for p in pig.positive_M[2]] == ["extensor", "abductor", "external rotator"]
    assert pig.header()[3] == ("ankle_M", "sagittal (z) + = plantarflexor (internal; external dorsiflexion moment), "
                               "− = dorsiflexor (internal; external plantarflexion moment); frontal (x) + = evertor "
                               "(internal; external inversion moment), − = invertor (internal; external eversion "
                               "moment); transverse (y) + = external rotator (internal; external internal rotation "
                               "moment), − = internal rotator (internal; external external rotation moment)")
    # forces: the ground reaction's 700 N up reaches every joint as the force ON the distal segment pointing
    # distally (compression): F_transverse −700 N in the named conventions
    np.testing.assert_allclose(pig.F[:, 1:, 2] * 70.0, -F_UP * np.ones((T, 2)), rtol=2e-2)
    assert [p[0] for p in isb.positive_F[0]] == ["lateral", "anterior", "proximal (distraction)"]


def test_angle_signs_and_meanings():
    """The derived map against the rotations it stands for: a small rotation of the distal
    segment by +0.1 rad about (angle_sign × plane axis) moves its named direction towards the
    named one on each side (e.g. the right knee flexing moves the shank's distal end backwards)."""
    from scipy.spatial.transform import Rotation

    for kind, planes in cv.MOTIONS.items():
        for plane, m in planes.items():
            for side in ("right", "left"):
                axis = np.zeros(3)
                axis[cv.PLANE_AXIS[plane]] = cv.angle_sign(kind, plane, side)
                a, b = cv.direction(m.moving, side), cv.direction(m.toward, side)
                moved = Rotation.from_rotvec(0.1 * axis).apply(a)
                assert moved @ b > 0.09, (kind, plane, side)
    assert cv.angle_sign("knee", "sagittal", "left") == cv.angle_sign("knee", "sagittal", "right") == -1
    assert cv.angle_sign("hip", "frontal", "right") == 1 and cv.angle_sign("hip", "frontal", "left") == -1


def test_convention_errors(static):
    res = static["right"][0]
    with pytest.raises(InputError, match="convention 'pig': expected one of axes, plug-in-gait, isb-internal"):
        res.joint_moments("pig")
    with pytest.raises(InputError, match="'plug-in-gait' gives its moments in the 'distal' frame; frame 'jcs'"):
        res.joint_moments("plug-in-gait", frame="jcs")
    assert res.joint_moments("axes", frame="ics").components == ("X", "Y", "Z")
    import dataclasses

    nameless = dataclasses.replace(res, trial=dataclasses.replace(res.trial, joint_names=("a", "b", "c"), notes=[]))
    with pytest.raises(InputError, match="joint 'a' is none of hip, knee, ankle"):
        nameless.joint_moments("isb-internal")
    assert nameless.joint_moments("axes").positive_M[0][0] == ("about +e1", "about −e1")
    sideless = dataclasses.replace(res, trial=dataclasses.replace(res.trial, side=None, notes=[]))
    with pytest.raises(InputError, match="the trial's side is None"):
        sideless.joint_moments("isb-internal")
    massless = dataclasses.replace(res, trial=dataclasses.replace(res.trial, body_mass=None, notes=[]))
    with pytest.raises(InputError, match="per kg of body mass, and trial 'static right' has none"):
        massless.joint_moments("plug-in-gait")


def test_cli_rejects_a_frame_the_convention_contradicts(tmp_path, capsys):
    rc = cli.main(["run", "--preset", "lower_limb", str(tmp_path), "-o", str(tmp_path / "o"),
                   "--convention", "isb-internal", "--frame", "distal"])
    assert rc == 2 and "convention 'isb-internal' gives its moments in the 'jcs' frame" in capsys.readouterr().err


@pytest.mark.skipif(__import__("multiprocessing").get_start_method() != "fork",
                    reason="the stand-in reader reaches the worker processes by fork only")
def test_cli_convention_and_filter_loads_end_to_end(static, tmp_path, monkeypatch, capsys):
    """``gidsym run --convention isb-internal --filter-loads`` on the static legs (a stand-in
    reader): both legs' CSV columns are Result.joint_moments' (all nine +), the CSV, .sto and
    notes headers say the convention, the units and the signs, the settings say the loads were
    filtered (a constant load is its own low-pass: the values are the unfiltered ones)."""
    from gidsym.lab import runner

    monkeypatch.setattr(runner, "read_c3d", lambda path, side="right", **kw: _leg(side)[0])
    (tmp_path / "s.c3d").write_bytes(b"")
    rc = cli.main(["run", str(tmp_path / "s.c3d"), "-o", str(tmp_path / "o"), "--convention", "isb-internal",
                   "--filter-loads"])
    assert rc == 0, capsys.readouterr().err
    for side in ("right", "left"):
        stem = tmp_path / "o" / f"s_{side}"
        labels, data = export.read_csv(stem.with_suffix(".csv"))
        want = static[side][0].joint_moments("isb-internal").M
        for i, j in enumerate(("ankle", "knee", "hip")):
            for k, plane in enumerate(cv.PLANES):
                np.testing.assert_allclose(data[:, labels.index(f"{j}_M_{plane}")], want[:, i, k], rtol=1e-9)
                assert np.all(data[:, labels.index(f"{j}_M_{plane}")] > 0)
        head, _, _ = export.read_sto(stem.with_suffix(".sto"))
        assert head["convention"].startswith("isb-internal: internal moment in the JCS")
        assert head["frame"] == f"jcs, non-orthogonal projection; side {side}"
        assert head["units"].startswith("force N, moment N·m, power W")
        assert head["knee_M"].startswith("sagittal (e1) + = extensor, − = flexor; frontal (e2) + = abductor")
        assert head["ankle_M"].startswith("sagittal (e1) + = plantarflexor, − = dorsiflexor; frontal (e3) + = evertor")
        notes = (tmp_path / "o" / f"s_{side}_notes.txt").read_text()
        assert "filter_loads=True" in notes and "loads filtered as the kinematics (Butterworth order 4 at 6 Hz" in notes
        assert "convention: isb-internal" in notes and "hip_M: sagittal (e1) + = extensor" in notes
        assert stem.with_suffix(".csv").read_text().startswith("# convention: isb-internal")


def test_moment_plot_says_the_convention_and_each_sign(static, monkeypatch):
    """The moment PNG: title naming the convention, panels named by plane and axis, each y axis
    with what + and − mean and the unit."""
    from gidsym.lab import plots

    seen = {}
    real = plots.curves_figure

    def spy(curves, *a, **k):
        seen.update(k, curves=curves)
        return real(curves, *a, **k)

    monkeypatch.setattr(plots, "curves_figure", spy)
    res = static["left"][0]
    assert plots.moments_png(res, convention="plug-in-gait").startswith(b"\x89PNG")
    assert "convention plug-in-gait (external; distal SCS)" in seen["title"]
    assert seen["titles"][1] == ["knee sagittal (z)", "knee frontal (x)", "knee transverse (y)"]
    assert seen["ylabels"][1][0] == "+ extensor (internal)\n− flexor\n(N·m/kg)"
    np.testing.assert_allclose(seen["curves"][0], res.joint_moments("plug-in-gait").M[0], rtol=1e-9)
    plots.moments_png(res)
    assert "convention axes (internal, on the distal segment by the proximal one; JCS" in seen["title"]
    assert seen["ylabels"][2][1] == "+ abductor\n− adductor\n(N·m/kg)"  # the left hip's +e2
    assert seen["titles"][0] == ["ankle sagittal (e1)", "ankle frontal (e3)", "ankle transverse (e2)"]


# -- walk.c3d: the lab's own moments, and the foot-strike spikes -------------------------------------------------
@needs_walk
def test_plug_in_gait_matches_the_labs_stored_moments(tmp_path, capsys):
    """``gidsym run --convention plug-in-gait`` on walk.c3d against the moments the lab stored
    (RAnkleMoment..., N·mm/kg by POINT:MOMENT_UNITS), with no sign map: over the stance frames
    where the lab applied a plate, per side, joint and plane, r and the slope of ours on the
    lab's. Measured (r / slope): sagittal ≥ 0.9895 / 0.939-0.992, frontal ≥ 0.9980 / 0.976-1.003,
    transverse ≥ 0.9938 / 0.973-1.053 (the lab's other BSPs, filter and foot axis). Bounds: the
    issue's r ≥ 0.98, slope 0.9-1.1 on every plane (seen failing with axes' signs)."""
    from gidsym.lab.c3d import C3DFile

    rc = cli.main(["run", "--preset", "lower_limb", str(WALK), "-o", str(tmp_path), "--convention", "plug-in-gait",
                   "--no-plots"])
    assert rc == 0, capsys.readouterr().err
    f = C3DFile(WALK)
    for side, s in (("right", "R"), ("left", "L")):
        labels, data = export.read_csv(tmp_path / f"walk_{side}.csv")
        head = [ln for ln in (tmp_path / f"walk_{side}.csv").read_text().splitlines() if ln.startswith("#")]
        assert head[0].startswith("# convention: plug-in-gait: Plug-in Gait: external moment")
        assert "moment N·m/kg" in head[2]
        lab, notes = stored_moments(f, side)
        assert not notes
        stance = np.all(np.isfinite(f.points[f"{s}GroundReactionForce"]), axis=1)
        for j in ("ankle", "knee", "hip"):
            for k, plane in enumerate(cv.PLANES):
                ours, theirs = data[:, labels.index(f"{j}_M_{plane}")], lab[j][:, k]
                ok = stance & np.isfinite(ours) & np.isfinite(theirs)
                r = np.corrcoef(ours[ok], theirs[ok])[0, 1]
                slope = np.polyfit(theirs[ok], ours[ok], 1)[0]
                assert ok.sum() >= 60 and r >= 0.98 and 0.9 <= slope <= 1.1, (side, j, plane, r, slope)



@needs_walk
def test_left_leg_matches_the_lab_over_all_frames():
    """walk.c3d's left leg, over ALL frames where both ours (plug-in-gait) and the lab's stored
    moments are finite: plate 1's contact runs to the last frame, the lab applied no plate
    there (its LGroundReactionForce absent) and neither does gidsym by default (a contact cut
    by the recording: NaN). Measured sagittal r: knee 0.9888, hip 0.9811 (0.768, 0.764 before,
    with the cut contact applied: seen failing). Bound: the issue's r ≥ 0.98."""
    res = gidsym.process(gidsym.read_c3d(WALK, side="left"))
    jm = res.joint_moments(convention="plug-in-gait")
    lab, _ = stored_moments(WALK, "left")
    for j in ("knee", "hip"):
        ours, theirs = jm.M[:, jm.joints.index(j), 0], lab[j][:, 0]
        ok = np.isfinite(ours) & np.isfinite(theirs)
        r = np.corrcoef(ours[ok], theirs[ok])[0, 1]
        assert ok.sum() >= 140 and r >= 0.98, (j, r)

def _curvature_peaks(res):
    """Peak |second difference| (N·m/kg per frame²) of the axes-convention sagittal knee and hip
    moments within −1..5 % of the plotted gait cycle (foot strike) and within 10..50 % (mid
    stance, no impact)."""
    c = result_cycle(res)
    M = res.joint_moments("axes").M[:, 1:, 0] / res.trial.body_mass
    phase = ((res.time - c.start) / (c.end - c.start) * 100)[1:-1]
    d2 = np.abs(M[2:] - 2 * M[1:-1] + M[:-2])
    early, mid = (phase >= -1) & (phase <= 5), (phase >= 10) & (phase <= 50)
    return d2[early].max(axis=0), d2[mid].max(axis=0)


@needs_walk
@pytest.mark.parametrize("side", ["right", "left"])
def test_filter_loads_removes_the_foot_strike_spikes(side):
    """walk.c3d, 6 Hz kinematics: without --filter-loads the knee and hip moments bend at foot
    strike more than 10 times as sharply as anywhere in mid stance (measured 22-46 ×: the
    spikes); with the loads filtered as the kinematics, no more than twice (measured 0.9-1.5 ×),
    i.e. no spike. The filtered loads are the raw ones low-passed: the same wrench where the
    signal is flat (mid stance: within 2 % of the vertical force, measured 1.0-1.3 %). Seen
    failing with the loads left unfiltered."""
    t = gidsym.read_c3d(WALK, side=side)
    raw, filt = gidsym.process(t), gidsym.process(t, filter_loads=True)
    (e0, m0), (e1, m1) = _curvature_peaks(raw), _curvature_peaks(filt)
    assert np.all(e0 > 10 * m0), (e0, m0)
    assert np.all(e1 < 2 * m1), (e1, m1)
    assert filt.settings["filter_loads"] and any("loads filtered as the kinematics" in n.text for n in filt.notes)
    c = result_cycle(raw)
    mid = (raw.time > c.start + 0.2 * (c.end - c.start)) & (raw.time < c.start + 0.4 * (c.end - c.start))
    F0, F1 = raw.inputs[f"grf_{'plate4' if side == 'right' else 'plate2'}"], filt.inputs[
        f"grf_{'plate4' if side == 'right' else 'plate2'}"]
    assert np.max(np.abs(F1[mid, 2] - F0[mid, 2])) < 0.02 * np.max(F0[mid, 2])


def test_filtered_load_is_the_wrench_low_passed_at_a_fixed_point():
    """forceplate.filtered_load against scipy's filtfilt (order 4, 6 Hz at 100 Hz, MATLAB's
    12-sample padding) of the force and of the moment about a point Q fixed in the lab (any
    point: filtering commutes with moving a wrench by a constant lever arm): the filtered load
    moved to Q is that to 1e-9; where the vertical force is ≥ 20 N its moment at its point of
    application is vertical (a centre of pressure and a free moment). A NaN gap splits the
    signal: each run filtered on its own, the gap NaN."""
    from scipy import signal

    from gidsym.lab.forceplate import filtered_load
    from gidsym.lab.kinematics import Differentiator

    rng = np.random.default_rng(3)
    n = 120
    on = (np.arange(n) >= 20) & (np.arange(n) < 90)
    grf = np.where(on[:, None], [30.0, 600.0, -20.0] + rng.normal(0, 20, (n, 3)), 0.0)
    cop = np.where(on[:, None], [0.2, 0.0, 0.4] + np.cumsum(rng.normal(0, 0.003, (n, 3)), axis=0) * [1, 0, 1],
                   [0.25, 0.0, 0.4])
    grm = np.where(on[:, None], [0.0, 1.0, 0.0] * rng.normal(0, 2, (n, 1)), 0.0)
    grf[60:63] = np.nan
    ld = Load(cop=cop, grf=grf, grm=grm, segment="foot")
    out = filtered_load(ld, Differentiator(100.0, 6.0, 4).filter, np.array([0.0, 1.0, 0.0]), "plate")
    Q = np.array([1.0, -0.3, 2.0])
    b, a = signal.butter(4, 6.0 / 50.0)
    for run in (slice(0, 60), slice(63, n)):
        want = signal.filtfilt(b, a, np.concatenate([grf[run], grm[run] + np.cross(cop[run] - Q, grf[run])], axis=1),
                               axis=0, padtype="odd", padlen=12)
        got = np.concatenate([out.grf[run], out.grm[run] + np.cross(out.cop[run] - Q, out.grf[run])], axis=1)
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-9 * np.abs(want).max())
    assert np.all(np.isnan(out.grf[60:63])) and np.all(np.isfinite(out.grf[:60])) and np.all(np.isfinite(out.grf[63:]))
    loaded = np.isfinite(out.grf[:, 1]) & (out.grf[:, 1] >= 20)
    assert loaded.sum() > 60 and np.max(np.abs(out.grm[loaded][:, [0, 2]])) < 1e-9


def test_forearm_and_hand_motions_have_their_own_names():
    # the elbow's and wrist's transverse moment was called "internal rotator" (the pronator), the
    # wrist's frontal one "adductor" (the ulnar deviator); the signs stay those of internal rotation
    # and adduction (the same rotations: palm → medial, the hand's distal end → medial)
    isb, pig = cv.convention("isb-internal"), cv.convention("plug-in-gait")
    for side in ("right", "left"):
        assert cv.meaning(isb, "elbow", "transverse", side) == ("supinator", "pronator")
        assert cv.meaning(isb, "wrist", "frontal", side) == ("radial deviator", "ulnar deviator")
        assert cv.meaning(pig, "wrist", "transverse", side) == ("supinator", "pronator")
        for plane, same in (("transverse", "hip"), ("frontal", "hip")):
            for joint in ("elbow", "wrist"):
                assert cv.angle_sign(joint, plane, side) == cv.angle_sign(same, plane, side)
    assert cv.external_name("pronator") == "external supination moment"
