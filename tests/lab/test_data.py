"""The real trials of ../shared/data: the Dumas toolbox samples processed the toolbox's way on
every backend, walk.c3d against ezc3d's own plate computation and the lab's stored moments."""

import numpy as np
import pytest
from tests.helpers import DATA

import gidsym
from gidsym import DataError
from gidsym.lab import forceplate as fp
from gidsym.lab.events import stance_mask
from gidsym.lab.c3d import C3DFile

DUMAS = DATA / "dumas_sample"
WALK = DATA / "walk.c3d"
needs_dumas = pytest.mark.skipif(not DUMAS.is_dir(), reason=f"{DUMAS} is absent (the Dumas toolbox samples; CI has them)")
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample; CI has it)")
TOOLBOX = dict(derivatives="differentiate-then-filter", cutoff_hz=6.0, order=4)


def _sagittal(trial, res):
    """M · e1 per joint, e1 the proximal segment's flexion axis: its natural-coordinate w when
    the trial has them (JCS of METHOD §7), else its SCS Z (the pelvis above the hip)."""
    out = np.empty(res.M.shape[:2])
    for i in range(trial.n):
        if trial.w is not None:
            e1 = trial.w[:, i + 1]
        else:
            e1 = res.R[:, i + 1, :, 2] if i + 1 < trial.n else trial.R_above[:, :, 2]
        out[:, i] = np.einsum("tk,tk->t", res.M[:, i], e1)
    return out


# -- Dumas toolbox samples ----------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def lower():
    return gidsym.read_dumas_mat(DUMAS / "Lower_Limb_Gait")


@pytest.fixture(scope="module")
def upper():
    return gidsym.read_dumas_mat(DUMAS / "Upper_Limb_Wheelchair")


@needs_dumas
def test_dumas_reader_against_the_files(lower):
    from scipy import io

    S = io.loadmat(DUMAS / "Lower_Limb_Gait" / "Segment.mat", squeeze_me=False, struct_as_record=False)["Segment"][0]
    J = io.loadmat(DUMAS / "Lower_Limb_Gait" / "Joint.mat", squeeze_me=False, struct_as_record=False)["Joint"][0, 0]
    assert lower.T == 131 and lower.segments == ("foot", "shank", "thigh") and lower.body_mass == 90.0
    assert lower.height == 1.85 and lower.joint_names == ("ankle", "knee", "hip")
    last_on = np.flatnonzero(np.linalg.norm(J.F[:, 0, :], axis=0) > 10.0)[-1]  # 10 N contact threshold
    assert lower.events == {"Right Foot Strike": [0.0, 1.3], "Right Foot Off": [(last_on + 1) / 100]}
    for i in range(3):
        Q = S[i + 1].Q[:, 0, :].T
        s = lower.chain.segments[i]
        assert s.mass == S[i + 1].m[0, 0] and np.array_equal(s.com, S[i + 1].rCs[:, 0])
        assert np.array_equal(np.array(s.inertia), S[i + 1].Is)
        R = lower.R[:, i]
        assert np.array_equal(lower.p[:, i], Q[:, 3:6])
        assert np.max(np.abs(R[:, :, 0] - Q[:, 0:3])) < 1e-15  # X = u (unit in the file)
        # Y in the plane of u and rP − rD, on the side of rP − rD; right-handed orthonormal
        d = Q[:, 3:6] - Q[:, 6:9]
        assert np.max(np.abs(np.einsum("tk,tk->t", np.cross(Q[:, 0:3], d), R[:, :, 1]))) < 1e-12
        assert np.all(np.einsum("tk,tk->t", d, R[:, :, 1]) > 0)
        assert np.max(np.abs(np.einsum("tji,tjk->tik", R, R) - np.eye(3))) < 1e-14
        assert np.array_equal(lower.w[:, i], Q[:, 9:12])
    ld = lower.loads["plate"]
    assert np.array_equal(ld.cop, S[0].Q[3:6, 0, :].T)
    assert np.array_equal(ld.grf, -J.F[:, 0, :].T) and np.array_equal(ld.grm, -J.M[:, 0, :].T)
    assert np.max(ld.grf[:, 1]) > 1000  # the measured reaction pushes up (Y up)


@needs_dumas
@pytest.mark.parametrize("name", ["lower", "upper"])
def test_dumas_backends_agree(name, request):
    trial = request.getfixturevalue(name)
    ref = gidsym.process(trial, backend="numpy", **TOOLBOX)
    res = {"casadi": gidsym.process(trial, backend="casadi", **TOOLBOX)}
    for b, r in res.items():
        for k in ("F", "M"):
            a, c = getattr(ref, k), getattr(r, k)
            assert np.max(np.abs(a - c)) <= 1e-10 * np.max(np.abs(a)), (b, k)
    assert not ref.missing and np.all(np.isfinite(ref.M))


@needs_dumas
def test_dumas_compiled_backend_agrees(lower, upper):
    for trial in (lower, upper):
        a, c = gidsym.process(trial, **TOOLBOX), gidsym.process(trial, backend="c", **TOOLBOX)
        for k in ("F", "M"):
            assert np.max(np.abs(getattr(a, k) - getattr(c, k))) <= 1e-10 * np.max(np.abs(getattr(a, k)))


@needs_dumas
@pytest.mark.parametrize("folder", ["Lower_Limb_Gait", "Upper_Limb_Wheelchair"])
def test_dumas_samples_against_the_toolbox_reference(folder):
    """gidsym.process (its defaults: the toolbox order, 6 Hz, 4th order) against
    tests/toolbox_ref.py, an independent numpy re-implementation of the Dumas toolbox read
    straight from the .mat files (no gidsym code): per segment, max |ΔF| and max |ΔM| within
    1e-9 of that segment's peak (measured ≤ 7e-15). The same reference with scipy's default
    filter padding (15 samples, not MATLAB's 12) is ≥ 1e-4 away: the bound sees the edges."""
    from tests.helpers.toolbox import toolbox_wrenches

    trial = gidsym.read_dumas_mat(DUMAS / folder)
    res = gidsym.process(trial)
    F, M = toolbox_wrenches(DUMAS / folder)
    assert F.shape == res.F.shape == (trial.T, 3, 3)
    for i, seg in enumerate(trial.segments):
        for k, ref, ours in (("F", F, res.F), ("M", M, res.M)):
            peak = np.max(np.abs(ref[:, i]))
            assert np.max(np.abs(ours[:, i] - ref[:, i])) <= 1e-9 * peak, (folder, seg, k)
    F15, M15 = toolbox_wrenches(DUMAS / folder, padlen=15)
    assert np.max(np.abs(M15 - res.M)) > 1e-4 * np.max(np.abs(M))


@needs_dumas
def test_dumas_gait_is_physically_sound(lower):
    """Sagittal moments (about the proximal segment's w, METHOD §7; w, like ISB Z, to the right)
    of a 90 kg walker, internal moments ON the distal segment, in N·m/kg, signed per joint:
    ankle dorsiflexion and hip flexion are rotations about +Z, knee flexion about −Z, so the
    plantarflexor moment is negative, the knee extensor positive, the hip extensor negative.

    Bounds from normal walking (Winter, Biomechanics and Motor Control of Human Movement,
    2009; Winter 1980, J. Biomech. 13:923; Winter 1984, Hum. Mov. Sci. 3:51), measured values
    in brackets:
    - ankle: the push-off plantarflexor peak is about 1.5–1.6 N·m/kg, the least variable of
      the three joints (CV ≈ 16 %): 1.2–2.0 in the second half of stance [1.84]; the
      heel-strike dorsiflexor moment is small: < 0.2 [0.08];
    - hip: extensor in the first half of stance, 0.3–1.2 [0.68], flexor in the second,
      0.2–1.2 (Winter's push-off value is ≈ 0.4) [0.40], each the larger of its half;
    - knee: the most variable joint (CV ≈ 37 %, both signs occur in normal stance, the hip
      compensating); this subject's loading-response extensor is only 0.1, so only the
      mid/late-stance flexor peak is bounded: 0.1–1.2 [0.46], and every knee value < 1.2;
    - Winter's support moment (the sum of the three extensor moments) is extensor all through
      stance: positive over its middle 90 % here [min there 0.25].
    And a swinging foot carries only itself."""
    res = gidsym.process(lower, **TOOLBOX)
    m = _sagittal(lower, res) / lower.body_mass
    grf = lower.loads["plate"].grf
    stance = grf[:, 1] > 20
    idx = np.flatnonzero(stance)
    first, second = idx[: idx.size // 2], idx[idx.size // 2:]
    ankle, knee, hip = m[:, 0], m[:, 1], m[:, 2]
    assert 1.2 < -ankle[stance].min() < 2.0 and np.argmin(ankle[stance]) >= idx.size // 2  # plantarflexor, push-off
    assert ankle[stance].max() < 0.2  # heel-strike dorsiflexor, small
    assert 0.1 < -knee[second].min() < 1.2 and np.abs(knee[stance]).max() < 1.2  # knee flexor, mid/late stance
    assert 0.3 < -hip[first].min() < 1.2 and 0.2 < hip[second].max() < 1.2  # hip extensor, then flexor
    assert hip[first].max() < -hip[first].min() and -hip[second].min() < hip[second].max()
    support = -ankle + knee - hip  # extensor positive at every joint
    n = idx.size
    assert np.all(support[idx[n // 20: n - n // 20]] > 0)
    swing = ~stance
    assert np.abs(ankle[swing]).max() < 0.05  # the foot alone: its own inertia and weight
    # in stance the ankle force is the ground reaction plus at most the foot's weight and inertia
    foot = lower.chain.segment("foot").mass
    assert np.max(np.linalg.norm(res.F[stance, 0] + grf[stance], axis=1)) < foot * (9.81 + 30)


@needs_dumas
def test_dumas_wheelchair_is_physically_sound(upper):
    """Sagittal moments (about the proximal segment's w, to the right) of an 82 kg wheelchair
    user, in N·m/kg: shoulder flexion is a rotation of the arm about +Z, so its flexor moment is
    positive. In the push the shoulder flexors are the main movers (Rankin et al. 2011,
    J. Biomech. 44:1246) and shoulder flexion is the largest joint moment, 39.7 ± 13.9 N·m even
    up a 2.9° ramp (Sabick et al. 2004, Arch. Phys. Med. Rehabil. 85:1151; level propulsion
    demands less, Morrow et al. 2010): every joint's peak stays below that mean + 1 SD,
    53.6 N·m / 82 kg = 0.65 N·m/kg (measured: wrist 0.26, elbow 0.22, shoulder 0.33); the
    shoulder's flexor peak is 0.1–0.65 and at least twice any extensor moment of the push
    (measured 0.33 and 0.06). The joints carry the handrim load (peak ≈ 100 N, 8–11 cm from the
    wrist): each peak above 0.05. Off the handrim the hand carries only itself."""
    res = gidsym.process(upper, **TOOLBOX)
    m = _sagittal(upper, res) / upper.body_mass
    push = np.linalg.norm(upper.loads["handrim"].grf, axis=1) > 5
    for i in range(3):
        assert 0.05 < np.abs(m[push, i]).max() < 0.65, upper.joint_names[i]
    shoulder = m[push, 2]
    assert 0.1 < shoulder.max() < 0.65 and shoulder.max() > 2 * max(-shoulder.min(), 0.0)
    assert (~push).sum() > 20 and np.abs(m[~push, 0]).max() < 0.05


# -- walk.c3d ---------------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def walk():
    return {s: gidsym.read_c3d(WALK, side=s) for s in ("right", "left")}


@needs_walk
def test_walk_reader(walk):
    r = walk["right"]
    assert (r.T, r.rate, r.t0) == (221, 100.0, 1.52)
    assert abs(r.body_mass - 73.4) < 1e-5 and abs(r.height - 1.639) < 1e-9
    assert np.array_equal(r.gravity, [0, 0, -9.81])
    assert "gravity [0.0, 0.0, -9.81] m/s² (vertical from the plate normals)" in [n.text for n in r.notes]  # no −0.0
    assert sorted(r.events) == ["Left Foot Off", "Left Foot Strike", "Right Foot Off", "Right Foot Strike"]
    assert np.allclose(r.events["Right Foot Strike"], [1.6605, 2.74], atol=1e-6)
    assert sorted(r.loads) == ["plate1", "plate4"] and sorted(walk["left"].loads) == ["plate1", "plate2", "unmeasured"]
    assert any("plate3: never loaded" in n.text for n in r.notes)
    # plate 1 is loaded to the last frame: a contact cut by the recording, not used (the lab's GRF absent there)
    assert any(n.text.startswith("plate1 contact frames 123–220: contact cut by the end") for n in r.notes)
    assert any("left foot in stance" in n.text for n in walk["left"].notes)
    # ISB axes: Z to the right, Y up, X in the walking direction (+Y of the lab) for both legs
    for t in walk.values():
        right = t.p_above + t.R_above[:, :, 2]  # (pelvis Z)
        assert np.all(np.einsum("tk,tk->t", t.R[:, 2, :, 2], right - t.p_above) > 0.9)
        assert np.all(t.R[:, 2, 1, 0] > 0.5) and np.all(t.R[:, 2, 2, 1] > 0.5)


@needs_walk
def test_walk_hip_centre_is_fixed_in_the_pelvis():
    """The rule thigh origin ← femur's proximal axis point (RFEP): the point is fixed in the
    pelvis frame (a hip joint centre), symmetric, and the pelvis origin is between the two."""
    f = C3DFile(WALK)
    P = f.points
    t = gidsym.read_c3d(WALK)
    loc = {s: np.einsum("tji,tj->ti", t.R_above, P[f"{s}FEP"] - P["PELO"]) for s in "RL"}
    for s in "RL":
        assert np.max(np.std(loc[s], axis=0)) < 1e-6
    assert np.allclose(loc["R"].mean(0), -loc["L"].mean(0), atol=1e-6)  # PELO is their mid-point
    assert 0.05 < np.abs(loc["R"].mean(0)[2]) < 0.1


@needs_walk
def test_walk_plates_match_ezc3d():
    """Our plate computation (channels, origin, CoP, free moment) against ezc3d's own."""
    import ezc3d

    f = C3DFile(WALK)
    c = ezc3d.c3d(str(WALK), extract_forceplat_data=True)
    chan = np.asarray(f.param("FORCE_PLATFORM", "CHANNEL"))
    labels, units = list(f.param("ANALOG", "LABELS")), list(f.param("ANALOG", "UNITS"))
    for pl in f.plates():
        ch = fp.plate_channels(pl.index, chan[:, pl.index - 1], f.analogs, labels, units, f.scale, pl.type)
        F, M = fp.plate_wrench(pl, ch)
        cop, free, on = fp.centre_of_pressure(F, M)
        e = c["data"]["platform"][pl.index - 1]
        R = pl.frame
        assert np.max(np.abs(F @ R.T - e["force"].T)) < 1e-9
        assert np.max(np.abs(M @ R.T * 1000 - e["moment"].T)) < 1e-6
        if on.any():
            assert np.max(np.abs((cop @ R.T + pl.centre)[on] * 1000 - e["center_of_pressure"].T[on])) < 1e-9
            assert np.max(np.abs((free @ R.T)[on] * 1000 - e["Tz"].T[on])) < 1e-6
    assert sum(bool(np.any(fp.centre_of_pressure(*fp.plate_wrench(pl, fp.plate_channels(
        pl.index, chan[:, pl.index - 1], f.analogs, labels, units, f.scale, pl.type)))[2])) for pl in f.plates()) == 3


# The lab (pyCGM2 / Plug-in Gait) stores joint moments in N·mm/kg as points, components
# (sagittal, frontal, transverse), in the distal segment's frame. Its sign convention: the
# EXTERNAL moment signed as the joint angles (flexion, adduction, internal rotation, ankle
# dorsiflexion positive, the same on both sides), i.e. internal ankle plantarflexor, knee
# extensor, hip extensor, abductor and external-rotator moments positive. Ours: the internal
# moment ON the distal segment about its ISB axes (X forward, Y up, Z to the right, for both
# legs). Flexion of the hip and ankle dorsiflexion are rotations about +Z, knee flexion about
# −Z; adduction is about +X on the right, −X on the left; internal rotation about +Y on the
# right, −Y on the left. So lab = −(our component about the angle's positive axis): the map
# below, fixed from those conventions, not fitted (the measured r are all positive with it).
def pig_sign(component, side, joint):
    """Factor taking the lab's stored component to ours (see the comment above)."""
    if component == "sagittal":
        return {"Ankle": -1.0, "Knee": 1.0, "Hip": -1.0}[joint]
    return -1.0 if side == "right" else 1.0  # frontal (our X), transverse (our Y)


#: Measured now (python -m pytest tests/test_pipeline_data.py -k against_the_lab; r rounded
#: down, RMS difference in N·m/kg rounded up, over the stance frames where the lab applied a
#: plate: right 71, left 68 frames). "proximal" is the sagittal moment about the proximal
#: segment's Z (JCS e1, orthogonal projection: it also carries the frame difference with the
#: lab's distal frame); the others are components in the distal segment's frame. Differences
#: come from the lab's other BSPs (Dempster), filters and foot axis.
#:
#:   component           side   Ankle r / RMS     Knee r / RMS      Hip r / RMS
#:   proximal sagittal   right  0.9998 / 0.0436   0.9783 / 0.0710   0.9854 / 0.0615
#:                       left   0.9999 / 0.0079   0.9616 / 0.0935   0.9822 / 0.0543
#:   distal sagittal     right  0.9999 / 0.0103   0.9960 / 0.0267   0.9944 / 0.0572
#:                       left   0.9999 / 0.0074   0.9931 / 0.0258   0.9895 / 0.0530
#:   distal frontal      right  0.9999 / 0.0011   0.9995 / 0.0058   0.9990 / 0.0157
#:                       left   0.9997 / 0.0007   0.9998 / 0.0043   0.9980 / 0.0217
#:   distal transverse   right  0.9974 / 0.0035   0.9983 / 0.0034   0.9960 / 0.0070
#:                       left   0.9998 / 0.0009   0.9994 / 0.0018   0.9937 / 0.0062
#:
#: The bounds per joint and side: 1 − r < 1.25 (1 − r₀), RMS < 1.25 RMS₀, r₀ and RMS₀ this table's (so a
#: joint whose disagreement with the lab grows by a quarter fails; the worst joints' bounds are
#: still at least as tight as the former one-per-axis bounds: r > 0.95, RMS < 0.12 proximal,
#: r > 0.985, RMS < 0.07 distal). All frontal and transverse components correlate (r ≥ 0.993),
#: so all are compared. The ankle's frontal and transverse moments are
#: small (lab RMS 0.05–0.09 N·m/kg against 0.8 sagittal) and carry some of the sagittal one
#: through the foot-axis difference: their r is not independent of the sagittal match.
WALK_MEASURED = {
    ("proximal", "sagittal"): {"right": ((0.9998, 0.0436), (0.9783, 0.0710), (0.9854, 0.0615)),
                               "left": ((0.9999, 0.0079), (0.9616, 0.0935), (0.9822, 0.0543))},
    ("distal", "sagittal"): {"right": ((0.9999, 0.0103), (0.9960, 0.0267), (0.9944, 0.0572)),
                             "left": ((0.9999, 0.0074), (0.9931, 0.0258), (0.9895, 0.0530))},
    ("distal", "frontal"): {"right": ((0.9999, 0.0011), (0.9995, 0.0058), (0.9990, 0.0157)),
                            "left": ((0.9997, 0.0007), (0.9998, 0.0043), (0.9980, 0.0217))},
    ("distal", "transverse"): {"right": ((0.9974, 0.0035), (0.9983, 0.0034), (0.9960, 0.0070)),
                               "left": ((0.9998, 0.0009), (0.9994, 0.0018), (0.9937, 0.0062))},
}
JOINTS = ("Ankle", "Knee", "Hip")
LAB_COLUMN = {"sagittal": 0, "frontal": 1, "transverse": 2}
OUR_AXIS = {"sagittal": 2, "frontal": 0, "transverse": 1}  # Z, X, Y of the distal frame


@pytest.fixture(scope="module")
def walk_results(walk):
    return {side: gidsym.process(t, **TOOLBOX) for side, t in walk.items()}


def walk_comparison(walk, results, frame="distal", component="sagittal"):
    """(side, joint) → (frames, correlation, RMS difference in N·m/kg) over the stance frames
    where the lab applied a plate (its own ground reaction is stored there)."""
    f = C3DFile(WALK)
    out = {}
    for side, s in (("right", "R"), ("left", "L")):
        trial, res = walk[side], results[side]
        if frame == "proximal":
            ours = _sagittal(trial, res) / trial.body_mass
        else:
            local = np.einsum("tnji,tnj->tni", res.R, res.M)  # in the segment's own (distal) frame
            ours = local[..., OUR_AXIS[component]] / trial.body_mass
        stance = np.all(np.isfinite(f.points[f"{s}GroundReactionForce"]), axis=1)
        for i, j in enumerate(JOINTS):
            stored = f.points[f"{s}{j}Moment"][:, LAB_COLUMN[component]] / f.scale / 1000  # N·mm/kg → N·m/kg
            lab = pig_sign(component, side, j) * stored
            ok = stance & np.isfinite(lab) & np.isfinite(ours[:, i])
            d = ours[ok, i] - lab[ok]
            out[(side, j)] = (int(ok.sum()), float(np.corrcoef(ours[ok, i], lab[ok])[0, 1]), float(np.sqrt(np.mean(d**2))))
    return out


@needs_walk
@pytest.mark.parametrize("frame, component", list(WALK_MEASURED))
def test_walk_moments_against_the_lab(walk, walk_results, frame, component):
    for (side, joint), (n, r, rms) in walk_comparison(walk, walk_results, frame, component).items():
        r0, rms0 = WALK_MEASURED[(frame, component)][side][JOINTS.index(joint)]
        assert n >= 60, (side, joint)
        assert 1 - r < 1.25 * (1 - r0) and rms < 1.25 * rms0, (frame, component, side, joint, n, r, rms)


@needs_walk
def test_walk_marker_frames_are_consistent(walk):
    m = gidsym.read_c3d(WALK, frames="markers")
    a = walk["right"]
    assert np.array_equal(m.p[:, :2], a.p[:, :2], equal_nan=True)  # AJC, KJC: the same points
    cosang = lambda i, k: np.einsum("tj,tj->t", m.R[:, i, :, k], a.R[:, i, :, k])  # noqa: E731
    assert np.nanmin(cosang(1, 1)) > 1 - 1e-12  # shank long axis: KJC − AJC in both
    assert np.nanmin(cosang(2, 1)) > np.cos(np.radians(10))  # thigh long axis (Harrington vs CGM hip)
    assert np.nanmin(cosang(0, 0)) > np.cos(np.radians(10))  # foot axis (heel-toe vs CGM)
    res = gidsym.process(m, **TOOLBOX)
    assert np.isfinite(res.M).any()


# -- bad and missing data (files written into tmp_path) ------------------------------------------------------------
@needs_walk
def test_truncated_c3d(tmp_path):
    data = WALK.read_bytes()
    for frac in (0.5, 0.01):
        p = tmp_path / f"cut{frac}.c3d"
        p.write_bytes(data[: int(len(data) * frac)])
        with pytest.raises(DataError, match=r"truncated or damaged: the header announces 221 frames"):
            gidsym.read_c3d(p)
    p = tmp_path / "header.c3d"
    p.write_bytes(data[:300])
    with pytest.raises(DataError, match="not a C3D file"):
        gidsym.read_c3d(p)
    p.write_bytes(data[:512] + b"\0" * 1000)  # header intact, parameters zeroed
    with pytest.raises(DataError, match="truncated or damaged|cannot read as C3D"):
        gidsym.read_c3d(p)
    with pytest.raises(DataError, match="no such file"):
        gidsym.read_c3d(tmp_path / "absent.c3d")


def _rewrite(tmp_path, name, edit):
    import ezc3d

    c = ezc3d.c3d(str(WALK))
    units = c["parameters"]["ANALOG"]["UNITS"]["value"]  # 'mm/s²' is stored in a non-UTF-8 code page
    c["parameters"]["ANALOG"]["UNITS"]["value"] = [u.encode("ascii", "replace").decode() for u in units]
    edit(c)
    out = tmp_path / name
    c.write(str(out))
    return out


@needs_walk
def test_c3d_without_force_plates(tmp_path):
    def no_plates(c):
        c["parameters"]["FORCE_PLATFORM"]["USED"]["value"] = np.array([0])

    p = _rewrite(tmp_path, "noplates.c3d", no_plates)
    with pytest.raises(DataError, match="no force plates"):
        gidsym.read_c3d(p)
    t = gidsym.read_c3d(p, require_plates=False)
    assert any("no force plates" in n.text for n in t.notes)
    # the events still say when the foot is on the ground: its unknown reaction is NaN there,
    # every stance frame of the events (right foot strike to foot off) and at most 2 more each side
    assert list(t.loads) == ["unmeasured"]
    res = gidsym.process(t, **TOOLBOX)
    stance = stance_mask(t.events, "right", t.time)
    nan = np.isnan(res.M).any(axis=(1, 2))
    assert stance.sum() > 100 and np.all(nan[stance])
    grown = np.convolve(stance, np.ones(5), mode="same") > 0  # stance ± 2 frames
    assert np.all(np.isfinite(res.M[~grown])) and nan.sum() <= stance.sum() + 8


@needs_walk
def test_stance_frames_off_the_plates_are_nan(walk):
    """walk.c3d's left foot is on the floor, off the plates, until Left Foot Off at 1.81 s
    (frame 29): its load is unknown there, never zero (the frames before the foot off included)."""
    left = walk["left"]
    stance = stance_mask(left.events, "left", left.time)
    assert stance[:29].all() and not stance[29:70].any()
    res = gidsym.process(left, **TOOLBOX)
    assert np.all(np.isnan(res.M[:29])), np.flatnonzero(np.isfinite(res.M[:29]).all(axis=(1, 2)))
    assert np.all(np.isfinite(res.M[31:179]))  # swing, then plate2
    # from Left Foot Strike (frame 181, stance widened by 2 frames) on plate 1, whose contact the end of the
    # recording cuts (not used, as the lab did): unknown, NaN
    assert np.all(np.isnan(res.M[179:]))


@needs_walk
def test_no_events_foot_on_the_floor_off_the_plates(tmp_path):
    """Without events the foot's stance is judged from the heel and toe markers (low, slow):
    the left foot on the floor at the start (off the plates) gets a NaN load and a note."""
    def no_events(c):
        ev = c["parameters"]["EVENT"]
        ev["USED"]["value"] = np.array([0])
        for k in ("LABELS", "CONTEXTS", "DESCRIPTIONS", "ICON_IDS", "GENERIC_FLAGS", "SUBJECTS"):
            ev.pop(k, None)
        ev["TIMES"]["value"] = np.zeros((2, 0))

    t = gidsym.read_c3d(_rewrite(tmp_path, "noevents.c3d", no_events), side="left")
    assert not t.events
    assert any("no left events: judged from the heel/toe markers" in n.text for n in t.notes)
    res = gidsym.process(t, **TOOLBOX)
    assert np.all(np.isnan(res.M[:20]))  # heel down until frame 13, toe until 23 (measured)
    assert np.all(np.isfinite(res.M[40:60]))  # swing


@needs_walk
def test_c3d_missing_points_and_marker_gaps(tmp_path):
    def rename(c):
        labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
        labels[labels.index("RTIO")] = "XTIO"
        c["parameters"]["POINT"]["LABELS"]["value"] = labels

    with pytest.raises(DataError, match=r"needs the point\(s\) \['RTIO'\]"):
        gidsym.read_c3d(_rewrite(tmp_path, "renamed.c3d", rename))

    def gap(c):
        labels = list(c["parameters"]["POINT"]["LABELS"]["value"])
        pts = c["data"]["points"]
        pts[:3, labels.index("RTIA"), 30:36] = np.nan  # shank axis point lost for 6 frames
        c["data"]["points"] = pts

    t = gidsym.read_c3d(_rewrite(tmp_path, "gap.c3d", gap))
    assert list(t.missing()) == ["shank"] and t.missing()["shank"].tolist() == list(range(30, 36))
    res = gidsym.process(t, **TOOLBOX)
    assert sum("'shank': pose missing at 6 frame(s) (30–35)" in n.text for n in res.notes) == 1  # reported once
    assert np.all(np.isnan(res.M[30:36, 1:])) and np.all(np.isfinite(res.M[30:36, 0]))
    assert np.all(np.isfinite(res.M[45:60]))


@needs_dumas
def test_damaged_dumas_folder(tmp_path):
    src = DUMAS / "Lower_Limb_Gait"
    (tmp_path / "Segment.mat").write_bytes((src / "Segment.mat").read_bytes()[:3000])
    (tmp_path / "Joint.mat").write_bytes((src / "Joint.mat").read_bytes())
    with pytest.raises(DataError, match="Segment.mat: cannot read as a MATLAB file"):
        gidsym.read_dumas_mat(tmp_path)
    (tmp_path / "Segment.mat").write_bytes((src / "Segment.mat").read_bytes())
    (tmp_path / "Joint.mat").unlink()
    with pytest.raises(DataError, match="Joint.mat: no such file"):
        gidsym.read_dumas_mat(tmp_path)
    with pytest.raises(DataError, match="not a folder"):
        gidsym.read_dumas_mat(tmp_path / "nowhere")


@needs_walk
def test_c3d_type4_calibration_matrix(tmp_path, walk):
    """walk.c3d rewritten as type 4 plates whose channels are C⁻¹ times the originals, with
    CAL_MATRIX C: the same trial comes out."""
    C = np.eye(6) + 0.1 * np.tri(6, 6, -1)  # an invertible, non-symmetric calibration

    def type4(c):
        fpg = c["parameters"]["FORCE_PLATFORM"]
        n = int(fpg["USED"]["value"][0])
        fpg["TYPE"]["value"] = np.array([4] * n)
        c.add_parameter("FORCE_PLATFORM", "CAL_MATRIX", np.repeat(C[:, :, None], n, axis=2))
        an = c["data"]["analogs"]
        chan = np.asarray(fpg["CHANNEL"]["value"]) - 1
        for k in range(n):
            idx = chan[:, k]
            an[0, idx, :] = np.linalg.solve(C, an[0, idx, :])
        c["data"]["analogs"] = an

    t = gidsym.read_c3d(_rewrite(tmp_path, "type4.c3d", type4))
    ref = walk["right"]
    assert sorted(t.loads) == sorted(ref.loads)
    for k in ref.loads:
        for a in ("cop", "grf", "grm"):
            x, y = getattr(t.loads[k], a), getattr(ref.loads[k], a)
            assert np.allclose(x, y, rtol=0, atol=1e-6 * np.nanmax(np.abs(y)), equal_nan=True), (k, a)


@needs_dumas
def test_gaps_above_the_chain_and_in_w_are_reported(lower):
    """Missing frames of the segment above (R_above) and of the w axes are named in the notes
    (they make JCS components NaN although the chain's wrenches are finite there)."""
    import dataclasses

    w = lower.w.copy()
    w[10:15, 3] = np.nan  # the pelvis's w: the hip's flexion axis
    t = dataclasses.replace(lower, w=w)
    res = gidsym.process(t, **TOOLBOX)
    texts = [n.text for n in res.notes]
    assert "segment 'above': w axis missing at 5 frame(s) (10–14): JCS components using it are NaN there" in texts
    assert np.all(np.isfinite(res.M)) and not res.missing
    jcs = res.joint_wrench("jcs")["M"]
    assert np.isnan(jcs[10:15, 2]).any(axis=1).all() and np.all(np.isfinite(jcs[:, :2]))


@needs_walk
def test_nan_analog_samples_make_only_their_frames_nan(tmp_path, walk):
    """Ten NaN samples of plate 4's Fz channel (0.5 s, frame 50, right foot on the plate): read,
    noted naming the plate, that frame's load and moments NaN, the others as without the gap."""
    def gap(c):
        chan = np.asarray(c["parameters"]["FORCE_PLATFORM"]["CHANNEL"]["value"])
        an = c["data"]["analogs"]
        k = int(chan[2, 3]) - 1  # plate 4, Fz
        first = int(round((2.02 - 1.52) * 2000))  # 2.02 s on the events' clock: sample 1000 of the file
        an[0, k, first:first + 10] = np.nan
        c["data"]["analogs"] = an

    t = gidsym.read_c3d(_rewrite(tmp_path, "analog_nan.c3d", gap))
    assert any("force plate 4: 10 analog sample(s) missing (NaN)" in n.text for n in t.notes)
    ref = walk["right"]
    bad = np.isnan(t.loads["plate4"].grf).any(axis=1)
    assert np.flatnonzero(bad).tolist() == [50]
    far = np.r_[0:40, 61:221]  # beyond the resampling FIR's half-length (10 frames) from the gap
    for k in ("grf", "grm", "cop"):
        x, y = getattr(t.loads["plate4"], k)[far], getattr(ref.loads["plate4"], k)[far]
        assert np.allclose(x, y, rtol=0, atol=1e-9, equal_nan=True), k
    res = gidsym.process(t, **TOOLBOX)
    assert np.all(np.isnan(res.M[50])) and np.all(np.isfinite(res.M[40:50])) and np.all(np.isfinite(res.M[51:60]))


@needs_dumas
def test_filter_then_differentiate_jcs_uses_filtered_axes(lower):
    """With filter-then-differentiate, Result.R is filtered; the segment above's attitude and
    the w axes the JCS uses are filtered the same way (not the trial's raw ones): checked
    against scipy's filtfilt (MATLAB padding, 12 samples) applied here, and on a trial whose w
    are its own SCS Z axes, e1 stays within 0.2° of the filtered proximal Z (measured 0.09°;
    the raw w are up to 0.83° away, the mix this guards against). The toolbox order keeps the
    trial's own poses, w and R_above included."""
    import dataclasses

    from scipy import signal
    from scipy.spatial.transform import Rotation
    from tests.helpers.toolbox import continuous_quaternions

    from gidsym.lab.outputs import joint_axes

    b, a = signal.butter(4, 6.0 / 50.0)

    def filt(x):
        return signal.filtfilt(b, a, x, axis=0, padtype="odd", padlen=12)

    def unit(x):
        return x / np.linalg.norm(x, axis=-1, keepdims=True)

    res = gidsym.process(lower, derivatives="filter-then-differentiate")
    assert np.max(np.abs(res.w - unit(filt(lower.w)))) < 1e-12
    qa = unit(filt(continuous_quaternions(lower.R_above)))
    assert np.max(np.abs(res.R_above - Rotation.from_quat(qa[:, [1, 2, 3, 0]]).as_matrix())) < 1e-12
    assert np.max(np.abs(res.p_above - filt(lower.p_above))) < 1e-12
    e1 = joint_axes(res)[0]
    assert np.max(np.abs(e1 - res.w[:, 1:])) < 1e-14  # each joint's proximal segment's (filtered) w
    prox = res.joint_wrench("proximal")["M"][:, 2]
    assert np.allclose(prox, np.einsum("tji,tj->ti", res.R_above, res.M[:, 2]), rtol=0, atol=1e-12)

    own = np.concatenate([lower.R[..., 2], lower.R_above[:, None, :, 2]], axis=1)
    r2 = gidsym.process(dataclasses.replace(lower, w=own), derivatives="filter-then-differentiate")
    Zp = np.concatenate([r2.R[:, 1:, :, 2], r2.R_above[:, None, :, 2]], axis=1)

    def degrees(u, v):
        return np.degrees(np.arccos(np.clip(np.einsum("tnk,tnk->tn", u, v), -1, 1))).max()

    assert degrees(joint_axes(r2)[0], Zp) < 0.2
    assert degrees(own[:, 1:], Zp) > 0.5

    ref = gidsym.process(lower)
    assert ref.w is None and ref.R_above is None and ref.p_above is None
    assert np.max(np.abs(joint_axes(ref)[0] - unit(lower.w[:, 1:]))) < 1e-14
