"""Arguments of the lab path checked by name (read_c3d, process), implausible subject data, a
plates= mapping that leaves out a loaded plate under the foot, and high filter orders on a real
trial. Each bad value must raise the project's DataError naming the argument and what was
expected, never a TypeError from deep inside or a silently wrong result."""

import numpy as np
import pytest
from tests.helpers import DATA

import gidsym
from gidsym import DataError
from gidsym.lab.trial import Trial

WALK = DATA / "walk.c3d"
needs_walk = pytest.mark.skipif(not WALK.is_file(), reason=f"{WALK} is absent (the Kinetics Toolkit sample; CI has it)")


@pytest.fixture(scope="module")
def walk():
    return gidsym.read_c3d(WALK, side="right")


@pytest.fixture(scope="module")
def walk_result(walk):
    return gidsym.process(walk)


# -- read_c3d arguments, one family each -----------------------------------------------------------------------
BAD_READ = [
    *[("body_mass", v, r"body_mass \(body mass\) .*expected a positive real number within 1–500 kg")
      for v in ("70", [70], True, np.bool_(True), 0, -1.0, float("nan"), float("inf"), 1 + 2j)],
    *[("body_mass", v, r"body_mass \(body mass\) .* kg: expected within 1–500 kg") for v in (73400.0, 0.0734)],
    *[("height", v, r"height .*expected a positive real number within 0.3–3 m") for v in ("1.7", True, -1.0, [1.7])],
    ("height", 17.0, r"height 17 m: expected within 0.3–3 m"),
    *[("gravity", v, r"gravity .*expected 3 finite real numbers \(m/s², ICS\), not all zero")
      for v in ((0, -9.81), "down", (0, 0, float("nan")), (0.0, 0.0, 0.0), (True, False, True),
                [[0, 0, -9.81]], (0, 0, -9.81j), [0, [0], -9.81])],
    *[("plates", v, r"plates .*expected PLATE=SIDE with PLATE 1–4 \(an integer")
      for v in ({True: "right"}, {4.0: "right"}, {4: 1}, {"x": "right"}, "9=left", "1=foo")],
    ("plates", {4: "right", "4": "left"}, r"plate 4 named twice \('right' and 'left'\)"),
    ("plates", ["4=right"], r"plates \['4=right'\]: expected 'PLATE=SIDE,...'"),
]


@needs_walk
@pytest.mark.parametrize("arg, value, message", BAD_READ, ids=[f"{a}={v!r}" for a, v, _ in BAD_READ])
def test_read_c3d_refuses_bad_arguments_by_name(arg, value, message):
    with pytest.raises(DataError, match=message):
        gidsym.read_c3d(WALK, side="right", **{arg: value})


@needs_walk
def test_good_arguments_of_other_types_are_accepted(walk):
    # numpy scalars and string plate numbers are numbers and plates: the same trial
    t = gidsym.read_c3d(WALK, side="right", body_mass=np.float32(walk.body_mass), height=np.float64(walk.height),
                        gravity=np.array([0, 0, -9.81]), plates={"4": "right"})
    assert t.body_mass == pytest.approx(walk.body_mass, rel=1e-7) and t.gravity.tolist() == [0, 0, -9.81]


# -- process arguments ---------------------------------------------------------------------------------------------
BAD_PROCESS = [
    *[(dict(cutoff_hz=v), r"cutoff_hz .*expected a number of Hz") for v in ("6", True, [6.0])],
    *[(dict(cutoff_hz=v), r"cutoff_hz \(cut-off\) .*expected 0 < fc < half the sampling rate \(Nyquist, 50 Hz\)")
      for v in (0.0, -6.0, 50.0, 60.0, float("nan"), float("inf"))],
    *[(dict(order=v), r"order \(filter order\) .*expected a positive integer") for v in (True, 0, -2, 4.5, "4")],
    # walk.c3d has 221 frames: order 74 pads 222 frames at each end, more than the trial
    (dict(order=74), r"order 74: the zero-lag filter pads 222 frames .* \(221 frames\): expected order < 73.6667"),
    *[(dict(differentiator="spline", spline_lam=v), r"spline_lam .*expected None .* or a finite number ≥ 0")
      for v in (-1.0, float("nan"), float("inf"), "1", True)],
    *[(dict(differentiator=v), r"differentiator .*expected one of \('central', 'spline'\)") for v in ("bogus", None)],
]


@needs_walk
@pytest.mark.parametrize("kwargs, message", BAD_PROCESS, ids=[repr(k) for k, _ in BAD_PROCESS])
def test_process_refuses_bad_arguments_by_name(walk, kwargs, message):
    with pytest.raises(DataError, match=message):
        gidsym.process(walk, **kwargs)


@needs_walk
def test_order_73_is_the_longest_padding_the_trial_takes(walk):
    # the limit is exact: 3 × 73 = 219 < 221 frames (runs the filter, with a 1 Hz cut-off)
    r = gidsym.process(walk, cutoff_hz=1.0, order=73)
    assert np.isfinite(r.M).any()


# -- implausible body mass -----------------------------------------------------------------------------------------
@needs_walk
def test_an_implausible_body_mass_in_the_file_is_ignored_with_a_warning(tmp_path, walk):
    # PROCESSING:Bodymass 1e6 (a placeholder) and a height of 175 (cm, read as 0.175 m): each
    # ignored with a warning naming the parameter, the value and the range, the trial read as
    # one without them (reference: the same file with both parameters removed, as absent)
    from tests.lab.test_c3d_quirks import rewrite

    def heavy(c):
        c["parameters"]["PROCESSING"]["Bodymass"]["value"] = np.array([1e6])
        c["parameters"]["PROCESSING"]["Height"]["value"] = np.array([175.0])

    p = rewrite(tmp_path, "heavy.c3d", heavy)
    t = gidsym.read_c3d(p, require_plates=False)
    assert t.body_mass is None and t.height is None
    texts = [n.text for n in t.notes if n.level == "warning"]
    assert any("heavy.c3d: PROCESSING:Bodymass 1e+06 kg is outside 1–500 kg (a person's body mass): ignored" in x
               for x in texts), texts
    assert any("PROCESSING:Height 0.175 m (a stored value above 3 is read as mm) is outside 0.3–3 m" in x for x in texts)
    assert any(x.startswith("no body mass in the file") for x in texts)
    from tests.lab.test_c3d_quirks import _no_subject

    absent = gidsym.read_c3d(rewrite(tmp_path, "absent.c3d", _no_subject), require_plates=False)
    assert absent.body_mass is None and np.array_equal(absent.p, t.p, equal_nan=True)
    assert [n.text for n in absent.notes if n.text.startswith("no ")] == [x for x in texts if x.startswith("no ")]
    # the mass is needed to scale the preset: the error says so and repeats the ignored value
    with pytest.raises(DataError, match=r"no body mass in the trial to scale .*PROCESSING:Bodymass 1e\+06 kg is outside "
                                        r"1–500 kg"):
        gidsym.process(t)
    t = gidsym.read_c3d(p, body_mass=73.4, height=1.8)  # given values are used, the file's noted
    assert t.body_mass == 73.4 and any("the file's PROCESSING:Bodymass says 1e+06 kg" in n.text for n in t.notes)
    assert np.isfinite(gidsym.process(t).M).any()


@needs_walk
def test_an_implausible_body_mass_given_is_refused(walk):
    with pytest.raises(DataError, match=r"body_mass \(body mass\) 73400 kg: expected within 1–500 kg"):
        gidsym.read_c3d(WALK, body_mass=73400.0)
    with pytest.raises(DataError, match=r"height 175 m: expected within 0.3–3 m"):
        gidsym.read_c3d(WALK, height=175.0)


def test_a_trial_with_an_implausible_body_mass_or_height_is_refused():
    T = 5
    base = dict(name="t", rate=100.0, segments=("a",), p=np.zeros((T, 1, 3)), R=np.tile(np.eye(3), (T, 1, 1, 1)),
                loads={}, gravity=np.array([0, 0, -9.81]))
    assert Trial(**base, body_mass=1.0, height=3.0).body_mass == 1.0  # the bounds are inclusive
    for field, value, msg in (("body_mass", 73400.0, r"field 'body_mass' 73400 kg: expected within 1–500 kg"),
                              ("body_mass", 0.5, r"field 'body_mass' 0.5 kg: expected within 1–500 kg"),
                              ("body_mass", "70", r"field 'body_mass' '70': expected a positive real number"),
                              ("height", 175.0, r"field 'height' 175 m: expected within 0.3–3 m")):
        with pytest.raises(DataError, match=msg):
            Trial(**base, **{field: value})


# -- plates= leaving out the plate a foot stands on ---------------------------------------------------------------
@needs_walk
def test_a_mapping_that_leaves_out_a_loaded_plate_under_the_foot_gives_nan_not_swing(walk, walk_result):
    # The right foot stands on plate 1 at 123–200 (its stance by the events), plate 1 is loaded
    # there (123–220, cut by the end). Leaving plate 1 out of plates= must not give that stance
    # a zero load (swing-phase moments, ~0.5 N·m before): the foot's load is unknown, NaN. The
    # independent reference: the automatic assignment, which makes the same frames NaN (the
    # contact is cut) and gives plate 4 to the right foot: the results are then identical.
    mapped = gidsym.process(gidsym.read_c3d(WALK, side="right", plates={4: "right"}))
    assert np.array_equal(mapped.M, walk_result.M, equal_nan=True)
    assert np.isnan(mapped.M[123:201]).all() and np.isfinite(mapped.M[201:]).all()
    # plate 4 given to the other foot (or none) while the right foot stands on it, 15–84: NaN there too
    for to in ("left", "none"):
        other = gidsym.process(gidsym.read_c3d(WALK, side="right", plates={4: to, 1: "right"}, edge_contacts="keep"))
        nan = np.isnan(other.M).any(axis=(1, 2))
        assert nan[15:85].all() and not nan[:15].any(), to
        assert any("plate4: loaded at" in n.text and "while the right foot stands over it" in n.text
                   for n in other.notes), to


# -- a high filter order on the real trial -------------------------------------------------------------------------
@needs_walk
def test_a_high_filter_order_on_the_trial_stays_physical(walk):
    """Order 16 at 2 Hz (the transfer-function form gave |M| = 3.8e25 N·m here, order 12 at 1 Hz
    was also wrong): the moments stay within 3 N·m/kg (walking peaks at ~1.5-2 N·m/kg; the old
    path fails this bound by 23 orders of magnitude), NaN at the same frames as order 4, and
    within 10 % of the largest moment from order 8 at the same cut-off (the orders differ only in
    the transition band; measured 6.5 %)."""
    r8 = gidsym.process(walk, cutoff_hz=2.0, order=8)
    limit = 3.0 * walk.body_mass
    for order, fc in ((16, 2.0), (12, 1.0)):
        r = gidsym.process(walk, cutoff_hz=fc, order=order)
        assert np.array_equal(np.isnan(r.M), np.isnan(r8.M)), (order, fc)
        assert np.nanmax(np.abs(r.M)) < limit, (order, fc)
    r16 = gidsym.process(walk, cutoff_hz=2.0, order=16)
    assert np.nanmax(np.abs(r16.M - r8.M)) < 0.1 * np.nanmax(np.abs(r8.M))
