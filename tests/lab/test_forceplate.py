"""Force plates: known wrenches through the channels of types 1-4, the Kistler manual's formulas,
resampling with anti-aliasing, which foot is on which plate."""

import numpy as np
import pytest

from gidsym import DataError
from gidsym.lab import forceplate as fp

# plate 1 of walk.c3d (m): its z axis points into the floor
CORNERS = np.array([[-0.232, 1.019, 0], [0.232, 1.019, 0], [0.232, 0.511, 0], [-0.232, 0.511, 0]])


def _known():
    """A ground reaction (lab, Z up): force, CoP, free moment; and the plate's view of it."""
    plate = fp.Plate(1, 2, CORNERS, np.array([0.004, -0.002, -0.041]))
    R, c = plate.frame, plate.centre
    F = np.array([[30.0, -50.0, 700.0], [-12.0, 80.0, 420.0]])
    cop = c + np.array([[0.05, 0.10, 0.0], [-0.08, -0.15, 0.0]])
    Tz = np.array([4.0, -2.5])
    Fp = F @ R  # Rᵀ F per row
    cop_p = (cop - c) @ R
    T_p = np.outer(Tz, [0, 0, 1.0]) @ R
    M_c = T_p + np.cross(cop_p, Fp)
    M_o = M_c + np.cross(plate.origin, Fp)  # moment at the transducer origin
    return plate, F, cop, Tz, Fp, cop_p, T_p, M_o


def _check(plate, channels, F, cop, Tz):
    Fp, Mc = fp.plate_wrench(plate, channels)
    cop_p, free_p, contact = fp.centre_of_pressure(Fp, Mc)
    R, c = plate.frame, plate.centre
    assert contact.all()
    assert np.max(np.abs(Fp @ R.T - F)) < 1e-9
    assert np.max(np.abs(cop_p @ R.T + c - cop)) < 1e-12
    assert np.max(np.abs(free_p @ R.T - np.outer(Tz, [0, 0, 1]))) < 1e-9


def test_plate_frame_from_corners():
    plate = fp.Plate(1, 2, CORNERS, np.zeros(3))
    assert np.allclose(plate.frame, [[-1, 0, 0], [0, 1, 0], [0, 0, -1]])
    assert np.allclose(plate.centre, [0, 0.765, 0])


def test_type2_and_depth_of_the_origin():
    plate, F, cop, Tz, Fp, cop_p, T_p, M_o = _known()
    _check(plate, np.concatenate([Fp, M_o], 1), F, cop, Tz)
    # the same plate with the origin stored the other way round (z > 0) is read the same
    flipped = fp.Plate(1, 2, CORNERS, -plate.origin)
    _check(flipped, np.concatenate([Fp, M_o], 1), F, cop, Tz)
    # ignoring the depth moves the CoP by h Fx/Fz: the depth matters
    shallow = fp.Plate(1, 2, CORNERS, np.zeros(3))
    Fs, Ms = fp.plate_wrench(shallow, np.concatenate([Fp, M_o], 1))
    cs, _, _ = fp.centre_of_pressure(Fs, Ms)
    assert np.max(np.abs(cs - cop_p)) > 1e-3


def test_type1_type4():
    plate, F, cop, Tz, Fp, cop_p, T_p, M_o = _known()
    p1 = fp.Plate(1, 1, CORNERS, plate.origin)
    _check(p1, np.concatenate([Fp, cop_p[:, :2], T_p[:, 2:]], 1), F, cop, Tz)
    C = np.eye(6) + 0.05 * np.arange(36).reshape(6, 6) / 36
    p4 = fp.Plate(1, 4, CORNERS, plate.origin, C)
    _check(p4, np.concatenate([Fp, M_o], 1) @ np.linalg.inv(C).T, F, cop, Tz)
    with pytest.raises(DataError, match="type 4 needs a 6 × 6"):
        fp.Plate(1, 4, CORNERS, plate.origin)
    with pytest.raises(DataError, match="type 5"):
        fp.Plate(1, 5, CORNERS, plate.origin)


def test_type3_kistler_manual():
    """Kistler's manual: ax = (Fx·az0 − My)/Fz, ay = (Fy·az0 + Mx)/Fz, Tz = Mz − Fy·ax + Fx·ay,
    with Mx = b(fz1+fz2−fz3−fz4), My = a(−fz1+fz2+fz3−fz4), Mz = b(−fx12+fx34) + a(fy14−fy23)."""
    a, b, az0 = 0.12, 0.2, -0.045
    plate = fp.Plate(1, 3, CORNERS, np.array([a, b, az0]))
    ch = np.array([[12.0, 9.0, -20.0, -15.0, 150.0, 210.0, 180.0, 160.0]])
    fx12, fx34, fy14, fy23, fz1, fz2, fz3, fz4 = ch[0]
    Fx, Fy, Fz = fx12 + fx34, fy14 + fy23, fz1 + fz2 + fz3 + fz4
    Mx, My = b * (fz1 + fz2 - fz3 - fz4), a * (-fz1 + fz2 + fz3 - fz4)
    Mz = b * (-fx12 + fx34) + a * (fy14 - fy23)
    ax, ay = (Fx * az0 - My) / Fz, (Fy * az0 + Mx) / Fz
    Tz = Mz - Fy * ax + Fx * ay
    Fp, Mc = fp.plate_wrench(plate, ch)
    cop, free, _ = fp.centre_of_pressure(Fp, Mc)
    assert np.allclose(cop[0], [ax, ay, 0], atol=1e-14, rtol=0)
    assert np.allclose(free[0], [0, 0, Tz], atol=1e-12, rtol=0)


def test_threshold_no_contact():
    plate, F, cop, Tz, Fp, cop_p, T_p, M_o = _known()
    ch = np.concatenate([Fp, M_o], 1) * np.array([[1.0], [0.02]])  # second frame: 8 N vertical
    Fq, Mq = fp.plate_wrench(plate, ch)
    c, free, contact = fp.centre_of_pressure(Fq, Mq, threshold_n=20.0)
    assert contact.tolist() == [True, False]
    assert np.all(np.isnan(c[1])) and np.all(np.isnan(free[1])) and np.all(np.isfinite(c[0]))


def test_orientation_of_the_reaction():
    plate, F, cop, Tz, Fp, cop_p, T_p, M_o = _known()
    T = 40
    ch = np.tile(np.concatenate([Fp[:1], M_o[:1]], 1), (T * 20, 1))
    up = fp.process_plate(plate, ch, 2000.0, 100.0, T)
    assert np.allclose(up.F, F[0]) and not up.notes
    down = fp.process_plate(plate, -ch, 2000.0, 100.0, T)  # a plate storing the action ON it
    assert np.allclose(down.F, F[0]) and np.allclose(down.cop, cop[0]) and "negated" in down.notes[0].text


def test_resample_with_anti_aliasing():
    t = np.arange(4000) / 2000.0
    slow = np.sin(2 * np.pi * 2 * t)
    x = slow + 0.5 * np.sin(2 * np.pi * 300 * t) + 0.5 * np.sin(2 * np.pi * 95 * t)  # fold onto 0 and 5 Hz
    y = fp.resample(x[:, None], 2000.0, 100.0)[:, 0]
    ref = np.sin(2 * np.pi * 2 * np.arange(200) / 100.0)
    inner = slice(10, -10)  # the edge padding of the FIR acts on the first and last 10 samples
    assert np.max(np.abs(y[inner] - ref[inner])) < 1e-5
    assert np.max(np.abs(x[::20][inner] - ref[inner])) > 0.4  # plain decimation aliases
    z = fp.resample(np.sin(2 * np.pi * 2 * np.arange(1000) / 1000.0)[:, None], 1000.0, 120.0)  # rational
    assert z.shape[0] == 120
    # NaN samples: each finite run resampled on its own, the gap's output samples NaN
    g = x.copy()
    g[1000:1010] = np.nan  # 0.5–0.5045 s: the output sample at 0.5 s only
    yg = fp.resample(g[:, None], 2000.0, 100.0)[:, 0]
    assert np.flatnonzero(np.isnan(yg)).tolist() == [50]
    far = np.r_[10:40, 61:190]  # beyond the FIR's half-length (10 output samples) from the gap and the ends
    assert np.max(np.abs(yg[far] - y[far])) < 1e-12
    near = np.r_[40:50, 51:61]  # within it: each run's own edge padding (measured ≤ 0.027)
    assert np.max(np.abs(yg[near] - ref[near])) < 0.05


def _feet(T=30):
    # right foot standing on the plate, left foot 0.25 m to its left and 0.6 m behind (off it)
    rh = np.tile([0.05, 0.60, 0.05], (T, 1))
    rt = np.tile([0.05, 0.80, 0.03], (T, 1))
    lh = np.tile([-0.20, 0.00, 0.05], (T, 1))
    lt = np.tile([-0.20, 0.20, 0.03], (T, 1))
    return rh, rt, lh, lt


def test_assign_feet_single_both_none():
    T = 30
    plate = fp.Plate(1, 2, CORNERS, np.zeros(3))
    cop = np.tile([0.05, 0.75, 0.0], (T, 1))
    F = np.tile([0.0, 0.0, 600.0], (T, 1))
    contact = np.ones(T, bool)
    contact[:5] = False
    cop[:5] = np.nan
    d = fp.PlateData(plate, F, np.zeros((T, 3)), cop, np.zeros((T, 3)), contact)
    rh, rt, lh, lt = _feet(T)
    up = np.array([0, 0, 1.0])
    stance_r, stance_l = np.ones(T, bool), np.zeros(T, bool)
    a = fp.assign_feet(d, {"right": fp.Foot(rh, rt, stance_r), "left": fp.Foot(lh, lt, stance_l)}, up, 100.0)
    assert a.frames["right"].sum() == 25 and not a.frames["left"].any() and not a.ambiguous.any()
    # the left foot steps onto the same plate at frame 20: both on it, the load cannot be split
    lh2, lt2 = lh.copy(), lt.copy()
    lh2[20:], lt2[20:] = [-0.1, 0.55, 0.05], [-0.1, 0.75, 0.03]
    stance_l[20:] = True
    a = fp.assign_feet(d, {"right": fp.Foot(rh, rt, stance_r), "left": fp.Foot(lh2, lt2, stance_l)}, up, 100.0)
    assert np.flatnonzero(a.ambiguous).tolist() == list(range(20, 30))
    assert "both on the plate" in a.notes[0].text
    # no events, feet judged from their motion; a CoP far from every foot is unassigned
    far = fp.PlateData(plate, F, np.zeros((T, 3)), np.tile([0.2, 1.0, 0.0], (T, 1)), np.zeros((T, 3)), np.ones(T, bool))
    a = fp.assign_feet(far, {"right": fp.Foot(rh + [0, -0.7, 0], rt + [0, -0.7, 0])}, up, 100.0)
    assert a.unassigned.all() and "no foot on the plate" in a.notes[0].text


def test_assign_feet_needs_the_foot_on_the_plate_and_the_cop_under_it():
    T = 30
    plate = fp.Plate(1, 2, CORNERS, np.zeros(3))
    F = np.tile([0.0, 0.0, 600.0], (T, 1))
    rh, rt, lh, lt = _feet(T)
    up = np.array([0, 0, 1.0])
    on = np.ones(T, bool)
    # a foot just off the plate (toe 2 cm behind its edge y = 0.511), the CoP 0.09 m from the toe: it
    # used to get the load (the nearest foot within 0.15 m); now no foot is on the plate: no load
    off_h, off_t = np.tile([0.05, 0.29, 0.05], (T, 1)), np.tile([0.05, 0.49, 0.03], (T, 1))
    d = fp.PlateData(plate, F, np.zeros((T, 3)), np.tile([0.05, 0.58, 0.0], (T, 1)), np.zeros((T, 3)), on)
    a = fp.assign_feet(d, {"right": fp.Foot(off_h, off_t, on)}, up, 100.0)
    assert not a.frames["right"].any() and a.unassigned.all()
    # the heel on the plate's edge, the CoP 0.29 m ahead of it (another, unseen foot's load): NaN and a note
    edge_h, edge_t = np.tile([0.05, 0.511, 0.05], (T, 1)), np.tile([0.05, 0.311, 0.03], (T, 1))
    d = fp.PlateData(plate, F, np.zeros((T, 3)), np.tile([0.05, 0.80, 0.0], (T, 1)), np.zeros((T, 3)), on)
    a = fp.assign_feet(d, {"right": fp.Foot(edge_h, edge_t, on)}, up, 100.0)
    assert a.frames["right"].all() and a.ambiguous.all()
    assert "plate1" in a.notes[0].text and "frames 0–29" in a.notes[0].text and "CoP not under it" in a.notes[0].text
    assert a.notes[0].level == "warning"


def test_foot_on_two_plates_gets_both():
    T = 10
    up = np.array([0, 0, 1.0])
    p1 = fp.Plate(1, 2, CORNERS, np.zeros(3))
    p2 = fp.Plate(2, 2, CORNERS - [0, 0.51, 0], np.zeros(3))  # the next plate behind
    heel, toe = np.tile([0.0, 0.45, 0.05], (T, 1)), np.tile([0.0, 0.65, 0.03], (T, 1))
    foot = {"right": fp.Foot(heel, toe, np.ones(T, bool))}
    F = np.tile([0, 0, 300.0], (T, 1))
    for pl, c in ((p1, [0, 0.6, 0]), (p2, [0, 0.47, 0])):
        d = fp.PlateData(pl, F, np.zeros((T, 3)), np.tile(c, (T, 1)), np.zeros((T, 3)), np.ones(T, bool))
        a = fp.assign_feet(d, foot, up, 100.0)
        assert a.frames["right"].all() and not a.ambiguous.any()


@pytest.mark.parametrize("az0_sign", [-1.0, 1.0])
def test_type3_known_wrench_either_sign_of_az0(az0_sign):
    """A known force F acting at the surface point (x0, y0) (no free moment), split into the
    eight Kistler channels by statics (sensors 1 (+a, +b), 2 (−a, +b), 3 (−a, −b), 4 (+a, −b),
    the surface at z = az0 < 0 above them, z down): the CoP comes out at (x0, y0) and the
    force as F, whether ORIGIN stores az0 negative (the spec) or positive (flipped); the
    offsets a, b are distances and keep their sign."""
    a, b, az0 = 0.12, 0.2, -0.045
    F = np.array([35.0, -60.0, -700.0])
    x0, y0 = 0.07, -0.11
    # moment about the sensor origin of F at (x0, y0, az0): carried by the vertical sensors
    # (Mx, My) and the horizontal ones (Mz)
    xe, ye = x0 - az0 * F[0] / F[2], y0 - az0 * F[1] / F[2]  # Σ x_i fz_i = xe Fz, Σ y_i fz_i = ye Fz
    w = [(1 + xe / a) * (1 + ye / b), (1 - xe / a) * (1 + ye / b), (1 - xe / a) * (1 - ye / b),
         (1 + xe / a) * (1 - ye / b)]
    fz = F[2] * np.array(w) / 4
    Mz = x0 * F[1] - y0 * F[0]
    ch = np.array([[(F[0] - Mz / b) / 2, (F[0] + Mz / b) / 2, F[1] / 2, F[1] / 2, *fz]])
    plate = fp.Plate(1, 3, CORNERS, np.array([a, b, az0_sign * abs(az0)]))
    assert np.allclose(plate.origin, [a, b, az0], rtol=0, atol=1e-15)
    Fp, Mc = fp.plate_wrench(plate, ch)
    cop, free, _ = fp.centre_of_pressure(Fp, Mc)
    assert np.allclose(Fp[0], F, rtol=0, atol=1e-12)
    assert np.allclose(cop[0], [x0, y0, 0], rtol=0, atol=1e-14)
    assert np.allclose(free[0], 0, rtol=0, atol=1e-12)
