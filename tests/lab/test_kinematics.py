"""Quaternions from rotation matrices, derivatives, MATLAB-style zero-lag Butterworth, gaps."""

import numpy as np
import pytest
from scipy import signal

from gidsym import DataError
from gidsym.reference.conventional import rotation_xyz
from gidsym.lab import kinematics as kin


def _random_rotations(rng, T):
    return rotation_xyz(rng.uniform(-np.pi, np.pi, (T, 3)))


def test_shepperd_recovers_every_branch(rng):
    # identity, and half-turns about x, y, z: each picks one of the four Shepperd branches
    half = [np.diag([1.0, 1, 1]), np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]), np.diag([-1.0, -1, 1])]
    near = [rotation_xyz(np.array([[np.pi - 1e-3, 0.2, 0.0]]))[0], rotation_xyz(np.array([[0.1, np.pi / 2 - 1e-4, 0.3]]))[0]]
    R = np.concatenate([np.array(half), np.array(near), _random_rotations(rng, 200)])
    q = kin.quaternion_from_matrix(R)
    tr = np.trace(R, axis1=1, axis2=2)
    cand = np.stack([1 + tr] + [1 + 2 * R[:, k, k] - tr for k in range(3)], 1)
    assert set(np.argmax(cand, 1)) == {0, 1, 2, 3}
    assert np.allclose(np.linalg.norm(q, axis=1), 1, atol=1e-15)
    assert np.max(np.abs(kin.matrix_from_quaternion(q) - R)) < 1e-14
    # against the textbook trace formula where it is well conditioned (|q_s| large)
    good = 1 + np.trace(R, axis1=1, axis2=2) > 1.0
    qs = 0.5 * np.sqrt(1 + np.trace(R[good], axis1=1, axis2=2))
    ref = np.stack([qs, (R[good, 2, 1] - R[good, 1, 2]) / (4 * qs), (R[good, 0, 2] - R[good, 2, 0]) / (4 * qs),
                    (R[good, 1, 0] - R[good, 0, 1]) / (4 * qs)], 1)
    assert np.max(np.abs(np.sign(q[good, :1]) * q[good] - ref)) < 1e-14


def test_continuity_flips_signs_across_gaps(rng):
    t = np.linspace(0, 2, 150)
    R = rotation_xyz(np.stack([3.0 * t, 0.5 * np.sin(t), 2.5 * t], 1))  # passes through several half-turns
    q = kin.quaternion_from_matrix(R)
    assert np.any(np.sum(q[1:] * q[:-1], 1) < 0)  # Shepperd alone jumps sign
    R[40:43] = np.nan
    qc = kin.quaternions(R)
    d = np.sum(qc[1:] * qc[:-1], 1)
    assert np.all(d[np.isfinite(d)] > 0)
    assert np.dot(qc[43], qc[39]) > 0  # across the gap, against the last finite frame
    assert np.all(np.isnan(qc[40:43]))


def test_residual_check_names_the_frame():
    R = np.tile(np.eye(3), (5, 2, 1, 1))
    R[3, 1] = np.diag([1.0, 1.0, 1.01])
    with pytest.raises(DataError, match=r"segment 'b', frame 3: quaternion residual"):
        kin.quaternions(R, "R", ("a", "b"))


def test_gradient_is_matlab_gradient():
    x = np.array([0.0, 1.0, 4.0, 9.0, 16.0])
    g = kin.gradient(x, 0.5)
    # MATLAB gradient(x, 0.5): one-sided at the ends, central inside
    assert np.allclose(g, [(1 - 0) / 0.5, (4 - 0) / 1.0, (9 - 1) / 1.0, (16 - 4) / 1.0, (16 - 9) / 0.5], atol=0, rtol=1e-15)


def test_butter_coefficients_match_the_toolbox_values():
    # Dumas toolbox, Vfilt_array3.m: butter(4, fc/(f/2)) at f = 100 Hz, printed to 4 decimals
    for fc, b_ref, a_ref in [
        (6, [0.0008, 0.0032, 0.0048, 0.0032, 0.0008], [1.0000, -3.0176, 3.5072, -1.8476, 0.3708]),
        (5, [0.0004, 0.0017, 0.0025, 0.0017, 0.0004], [1.0000, -3.1806, 3.8612, -2.1122, 0.4383]),
    ]:
        b, a = kin.butter_coefficients(100.0, fc, 4)
        assert np.max(np.abs(b - b_ref)) < 5e-5 + 1e-12 and np.max(np.abs(a - a_ref)) < 5e-5 + 1e-12


def _matlab_filtfilt(b, a, x):
    """MATLAB filtfilt written out: odd extension of nfact = 3 (nfilt - 1) samples, initial
    conditions zi * first sample, forward, reverse, forward, reverse, trim."""
    nfact = 3 * (max(len(a), len(b)) - 1)
    ext = np.concatenate([2 * x[0] - x[nfact:0:-1], x, 2 * x[-1] - x[-2:-nfact - 2:-1]])
    zi = signal.lfilter_zi(b, a)
    y, _ = signal.lfilter(b, a, ext, zi=zi * ext[0])
    y = y[::-1]
    y, _ = signal.lfilter(b, a, y, zi=zi * y[0])
    return y[::-1][nfact:-nfact]


def test_butterworth_reproduces_matlab_filtfilt(rng):
    x = np.cumsum(rng.normal(size=131)) + 5 * np.sin(np.linspace(0, 6, 131))
    b, a = kin.butter_coefficients(100.0, 6.0, 4)
    ours = kin.butterworth(x, 100.0, 6.0, 4)
    assert np.max(np.abs(ours - _matlab_filtfilt(b, a, x))) < 1e-10
    # scipy's default padding (3 max(len) samples) is measurably different at the ends
    assert np.max(np.abs(signal.filtfilt(b, a, x) - ours)) > 1e-6
    with pytest.raises(DataError, match="too few to filter"):
        kin.butterworth(x[:12], 100.0, 6.0, 4)
    with pytest.raises(DataError, match="cut-off"):
        kin.butter_coefficients(100.0, 60.0)


def test_sections_equal_the_transfer_function_at_the_default_order(rng):
    # the default design (order 4 at 6 Hz, 100 Hz), where (b, a) is still accurate: the
    # second-order sections give MATLAB filtfilt's numbers (written out above, from (b, a)) to
    # 1e-12 of the signal, so the toolbox comparisons are unchanged by the change of form
    x = np.cumsum(rng.normal(size=(221, 4)), axis=0)
    b, a = kin.butter_coefficients(100.0, 6.0, 4)
    ref = np.stack([_matlab_filtfilt(b, a, x[:, j]) for j in range(4)], axis=1)
    assert np.max(np.abs(kin.butterworth(x, 100.0, 6.0, 4) - ref)) < 1e-12 * np.max(np.abs(x))


def test_default_filter_at_1khz_has_the_analytic_response():
    """Order 4 at 6 Hz, 1 kHz (a normalised cut-off of 0.012, where the transfer-function form
    loses digits). Independent reference: each sinusoid of the input times the analytic gain
    ``|H|² = 1 / (1 + (tan(π f / fs) / tan(π fc / fs))^(2 n))`` with no phase (forward and
    backward), sample by sample over 5–15 s of a 20 s signal (the edge transients, ~0.1 s, have
    died out). Tolerance 1e-12 of max |x| (measured: 4e-14); the (b, a) filtfilt misses it
    (5.7e-11, asserted, so the test tells the two forms apart)."""
    rate, fc, order = 1000.0, 6.0, 4
    t = np.arange(20000) / rate
    fs = np.array([1.5, 3.0, 4.5, 6.0, 7.5, 9.0, 12.0])
    x = sum(np.sin(2 * np.pi * f * t + k) for k, f in enumerate(fs))
    H2 = 1 / (1 + (np.tan(np.pi * fs / rate) / np.tan(np.pi * fc / rate)) ** (2 * order))
    ref = sum(h * np.sin(2 * np.pi * f * t + k) for k, (f, h) in enumerate(zip(fs, H2)))
    w, scale = slice(5000, 15000), np.max(np.abs(x))
    y = kin.butterworth(x[:, None], rate, fc, order)[:, 0]
    assert np.max(np.abs(y[w] - ref[w])) < 1e-12 * scale
    b, a = signal.butter(order, fc / (rate / 2))
    old = signal.filtfilt(b, a, x, padtype="odd", padlen=3 * order)
    assert np.max(np.abs(old[w] - ref[w])) > 1e-11 * scale


@pytest.mark.parametrize("order, fc", [(12, 1.0), (12, 2.0), (16, 1.0), (16, 2.0)])
def test_high_order_filter_has_the_analytic_butterworth_response(order, fc):
    """Independent reference: the digital Butterworth's magnitude (bilinear transform, cut-off
    prewarped), ``|H|² = 1 / (1 + (tan(π f / fs) / tan(π fc / fs))^(2 n))``; forward and
    backward, the gain is ``|H|²`` and the phase 0. Sinusoids from fc/4 to 1.5 fc (whole cycles
    in the 20 s window read, 30 s from the ends, where the edge transients have died out); the
    gain of each from a least-squares fit of its sine and cosine. Tolerances: 1e-8 in gain,
    1e-6 rad in phase where the gain is above 1e-3 (measured: ≤ 1.3e-9 and 5e-8 for order 16 at
    1 Hz, ~1e-14 at 2 Hz); a sinusoid at fc/4 passes to 1e-8 of its amplitude there. The
    transfer-function form (b, a) that ran before fails this: its output is ~1e44, NaN or
    ~1e210 for these designs (asserted below, so the test could fail on the old code)."""
    rate, T = 100.0, 8000
    t = np.arange(T) / rate
    fs = np.array([0.25, 0.5, 0.8, 0.9, 1.0, 1.1, 1.25, 1.5]) * fc
    x = sum(np.sin(2 * np.pi * f * t + k) for k, f in enumerate(fs))
    y = kin.butterworth(x[:, None], rate, fc, order)[:, 0]
    assert np.all(np.isfinite(y)) and np.max(np.abs(y)) <= np.max(np.abs(x))  # bounded: no gain above 1
    w = slice(3000, 5000)
    A = np.concatenate([np.stack([np.sin(2 * np.pi * f * t[w]), np.cos(2 * np.pi * f * t[w])], 1) for f in fs], 1)
    cx = np.linalg.lstsq(A, x[w], rcond=None)[0].reshape(-1, 2)
    cy = np.linalg.lstsq(A, y[w], rcond=None)[0].reshape(-1, 2)
    gain = np.hypot(cy[:, 0], cy[:, 1]) / np.hypot(cx[:, 0], cx[:, 1])
    H2 = 1 / (1 + (np.tan(np.pi * fs / rate) / np.tan(np.pi * fc / rate)) ** (2 * order))
    assert np.max(np.abs(gain - H2)) < 1e-8
    phase = np.angle((cy[:, 1] + 1j * cy[:, 0]) / (cx[:, 1] + 1j * cx[:, 0]))
    assert np.max(np.abs(phase[gain > 1e-3])) < 1e-6
    low = np.sin(2 * np.pi * 0.25 * fc * t)  # well inside the passband: preserved
    assert np.max(np.abs(kin.butterworth(low[:, None], rate, fc, order)[w, 0] - low[w])) < 1e-8
    b, a = signal.butter(order, fc / (rate / 2))  # the old path: unstable here
    with np.errstate(all="ignore"):
        old = signal.filtfilt(b, a, x, padtype="odd", padlen=3 * order)
    assert not (np.all(np.isfinite(old)) and np.max(np.abs(old - y)) < 1e-3)


def test_filter_arguments_are_checked():
    for fc in (0.0, -6.0, 50.0, 60.0, float("nan"), float("inf")):
        with pytest.raises(DataError, match=r"cutoff_hz .*expected 0 < fc < half the sampling rate"):
            kin.butter_sos(100.0, fc, 4)
    for fc in ("6", True, None, [6.0]):
        with pytest.raises(DataError, match=r"cutoff_hz .*expected a number of Hz"):
            kin.butter_sos(100.0, fc, 4)  # type: ignore[arg-type]
    for order in (0, -2, 4.5, True, "4", float("nan")):
        with pytest.raises(DataError, match=r"order .*expected a positive integer"):
            kin.butter_sos(100.0, 6.0, order)  # type: ignore[arg-type]


def test_gaps_split_signals_and_short_runs_are_reported():
    t = np.arange(200) / 100.0
    x = np.stack([np.sin(2 * np.pi * t), np.cos(3 * t)], 1)
    x[50:55] = np.nan
    x[60] = np.nan  # leaves a 5-frame run 55..59, too short for filtfilt (needs > 12)
    d = kin.Differentiator(100.0, 6.0, 4)
    y = d.filter(x, "test signal")
    assert np.all(np.isnan(y[50:61])) and np.all(np.isfinite(y[:50])) and np.all(np.isfinite(y[61:]))
    assert np.allclose(y[:50], kin.butterworth(x[:50], 100.0, 6.0), atol=0, rtol=0)
    assert np.allclose(y[61:], kin.butterworth(x[61:], 100.0, 6.0), atol=0, rtol=0)
    assert any("frames 55–59" in n.text and "too short" in n.text for n in d.notes)


def test_spline_derivatives_of_a_smooth_signal():
    t = np.arange(101) / 100.0
    x = np.sin(2 * np.pi * t)
    v, d1, d2 = kin.spline_derivatives(x[:, None], 0.01, lam=1e-12)
    inner = slice(5, -5)
    w = 2 * np.pi
    assert np.max(np.abs(v[:, 0] - x)) < 1e-6
    assert np.max(np.abs(d1[inner, 0] - w * np.cos(w * t[inner]))) < 1e-3 * w
    assert np.max(np.abs(d2[inner, 0] + w * w * x[inner])) < 2e-2 * w * w


def test_both_orders_unfiltered_against_exact_derivatives(rng):
    """Without filter, both orders give ω, α, a_com to the truncation error of central
    differences, O(h²): here the exact values come from Cardan angle trajectories."""
    from gidsym.reference.cases import random_chain, smooth_motion
    from gidsym.core import dynamics

    chain = random_chain(2, rng)
    case = smooth_motion(chain, 401, rng, duration=2.0)
    p, q = case["p"], case["q"]
    rate = 200.0
    com = chain.bsp_arrays()["com"]
    d = kin.Differentiator(rate, None)
    out = kin.differentiate_then_filter(d, p, q, com, chain.names)
    omega_ref = kin.angular_velocity(q, case["qdot"])
    acom_ref = np.stack([np.stack(dynamics.inertial_terms_paper(
        tuple(case["pddot"][:, i, k] for k in range(3)), tuple(q[:, i, k] for k in range(4)),
        tuple(case["qdot"][:, i, k] for k in range(4)), tuple(case["qddot"][:, i, k] for k in range(4)),
        tuple(com[i]), (0.0,) * 6).acom, -1) for i in range(chain.n)], 1)
    inner = slice(3, -3)
    # h = 5 ms, angular rates up to ~20 rad/s: h² terms ~ 1e-3 relative
    assert np.max(np.abs(out["omega"][inner] - omega_ref[inner])) < 2e-3 * np.max(np.abs(omega_ref))
    assert np.max(np.abs(out["acom"][inner] - acom_ref[inner])) < 5e-3 * np.max(np.abs(acom_ref))
    ftd = kin.filter_then_differentiate(d, p, q, chain.names)
    assert np.max(np.abs(ftd["omega"][inner] - omega_ref[inner])) < 2e-3 * np.max(np.abs(omega_ref))
    assert np.max(np.abs(ftd["pddot"][inner] - case["pddot"][inner])) < 5e-3 * np.max(np.abs(case["pddot"]))


def test_float32_rotations_are_accepted_and_orthonormalised():
    """Rotations stored in float32 (|RᵀR − E| ~ 1e-7) pass the trial's validation (≤ 1e-6) and
    are replaced by the nearest rotation (noted), so the quaternion residual check (1e-9) holds."""
    import dataclasses

    import gidsym
    from gidsym.lab.synthetic import gait

    t = gait()
    R32 = t.R.astype(np.float32).astype(float)
    err = np.max(np.abs(np.einsum("tkji,tkjl->tkil", R32, R32) - np.eye(3)))
    assert 1e-9 < err < 1e-6
    t32 = dataclasses.replace(t, R=R32, R_above=t.R_above.astype(np.float32).astype(float), notes=[])
    res = gidsym.process(t32)
    assert np.max(np.abs(np.einsum("tkji,tkjl->tkil", t32.R, t32.R) - np.eye(3))) < 1e-14
    assert np.max(np.abs(t32.R - t.R)) < 1e-6  # the nearest rotation: within float32 rounding
    assert any("field 'R' segment 'foot'" in n.text and "nearest rotation" in n.text for n in res.notes)
    assert any("field 'R_above'" in n.text for n in res.notes)
    ref = gidsym.process(t)
    assert np.max(np.abs(res.M - ref.M)) < 1e-3 * np.max(np.abs(ref.M))


def test_trial_rotation_check_refuses_reflections_and_skewed_axes_and_passes_missing_frames(rng):
    """The trial's rotation check (``gidsym.lab.frames.check_rotations``, its determinant by
    cofactors) against numpy's LU determinant, and on a trial: a reflected frame (det −1) or
    skewed axes raise a DataError naming the field, segment and frame; a NaN frame passes."""
    import dataclasses

    from gidsym.lab import frames
    from gidsym.lab.synthetic import gait

    M = rng.normal(size=(7, 5, 3, 3))
    assert np.allclose(frames.det3(M), np.linalg.det(M), rtol=1e-13, atol=1e-13)
    M[2, 3, 1, 2] = np.nan
    d = frames.det3(M)
    assert np.isnan(d[2, 3]) and np.isfinite(np.delete(d.reshape(-1), 2 * 5 + 3)).all()
    R = _random_rotations(rng, 50)
    assert np.max(np.abs(frames.det3(R) - 1)) < 1e-14

    t = gait()
    for k, (edit, what) in enumerate(((lambda r: -r, "det = -1"), (lambda r: r + 1e-4 * np.triu(np.ones((3, 3))), "det = 1"))):
        R = t.R.copy()
        R[17 + k, 1] = edit(R[17 + k, 1])
        with pytest.raises(DataError, match=rf"field 'R', segment '{t.segments[1]}', frame {17 + k}: not a rotation "
                                            rf"matrix .*{what}"):
            dataclasses.replace(t, R=R, notes=[]).validate()
    for k, edit in enumerate((lambda r: 1e160 * r, lambda r: r + np.diag([np.inf, 0, 0]))):
        R = t.R.copy()  # huge or infinite entries: not a rotation (|RᵀR − E| overflows: inf or NaN)
        R[40 + k, 2] = edit(R[40 + k, 2])
        with pytest.raises(DataError, match=rf"segment '{t.segments[2]}', frame {40 + k}: not a rotation matrix "
                                            r"\(\|RᵀR − E\| = (nan|inf)"):
            dataclasses.replace(t, R=R, notes=[]).validate()
    R = t.R.copy()
    R[5, 0] = np.nan
    R[6, 1, 1, 2] = np.nan  # one value missing: the pose is missing too
    dataclasses.replace(t, R=R, notes=[]).validate()  # a missing pose is not a bad rotation
