"""The processed Result as users read it: the synthetic trial as a Trial through gidsym.process,
Result.normalised over a gait cycle, Result.propagate through the toolbox order (the centre of
mass moves the centre-of-mass acceleration the motion entry takes as an input)."""

import dataclasses

import numpy as np
import pytest

import gidsym
from gidsym import InputError, Result, Trial
from gidsym.lab import outputs
from gidsym.lab.kinematics import matrix_from_quaternion
from gidsym.lab.synthetic import gait, gait_result, gait_trial


def test_synthetic_gait_is_a_trial_and_its_exact_result_a_result():
    t = gait(margin_s=0.45, body_mass=60.0)
    assert isinstance(t, Trial) and t.T == 191 and t.t0 == -0.45 and t.rate == 100.0
    assert t.events == {"Right Foot Strike": [0.0, 1.0], "Right Foot Off": [-0.4, 0.6]}
    assert t.chain == gidsym.lower_limb(body_mass=60.0) and t.R_above is not None
    r = gait_result(margin_s=0.45, body_mass=60.0)
    assert isinstance(r, Result) and r.entry == "quaternion" and r.settings["derivatives"] == "exact"
    np.testing.assert_array_equal(r.time, t.time)
    # the exact batch inputs are gait_trial's (the period given: the same motion)
    g = gait_trial(191, 100.0, 60.0, period=1.0, t0=-0.45)
    for k in ("p", "pddot", "q", "qdot", "qddot"):
        np.testing.assert_array_equal(r.inputs[k], g[k])
    np.testing.assert_allclose(t.R, matrix_from_quaternion(g["q"]), atol=1e-15)
    # the default is the single strike-to-strike cycle of gait_trial()
    np.testing.assert_array_equal(gait_result().inputs["qddot"], gait_trial()["qddot"])


# -- Result.normalised ----------------------------------------------------------------------------------
def test_normalised_over_the_gait_cycle():
    r = gait_result(margin_s=0.3)
    M = r.joint_wrench("jcs")["M"]
    cyc = r.normalised()  # M, JCS, the first complete cycle (0 to 1 s: frames 30 to 130)
    assert cyc.shape == (101, 3, 3)
    np.testing.assert_allclose(cyc, M[30:131], rtol=1e-9, atol=1e-9 * np.abs(M).max())
    np.testing.assert_allclose(r.normalised(by="mass"), cyc / 75.0, rtol=1e-12)
    P = r.normalised("power", points=51)
    np.testing.assert_allclose(P, r.power()[30:131:2], rtol=1e-9, atol=1e-9 * np.abs(P).max())
    F = r.normalised("F", frame="distal", cycle=(0.2, 0.7), points=6)
    np.testing.assert_allclose(F, r.joint_wrench("distal")["F"][50:101:10], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(r.normalised(cycle=outputs.Cycle("right", 0.0, 1.0)), cyc)
    with pytest.raises(InputError, match="no complete gait cycle #1"):
        r.normalised(cycle=1)
    with pytest.raises(InputError, match="quantity 'moment'"):
        r.normalised("moment")
    r.trial.events = {}
    with pytest.raises(InputError, match=r"no complete gait cycle within the recorded times \[-0.300, 1.300\] s"):
        r.normalised()


# -- Result.propagate -----------------------------------------------------------------------------------
def _with_com(chain, name, dx):
    return gidsym.Chain([dataclasses.replace(s, com=(s.com[0] + dx, s.com[1], s.com[2])) if s.name == name else s
                         for s in chain.segments], name=chain.name)


@pytest.mark.parametrize("order", ["differentiate-then-filter", "filter-then-differentiate"])
def test_propagate_is_the_sensitivity_of_the_whole_processing(order):
    """σ of every wrench component for an uncertain thigh centre of mass = |∂W/∂c_x| σ, the
    derivative taken through gidsym.process itself. The processed wrench is quadratic in c
    (the toolbox order forms acom = a_P + A c, then c × m acom), so the central difference is
    exact to rounding. Through the motion entry alone (acom held fixed) the answer differs."""
    t = gait(margin_s=0.3)
    res = gidsym.process(t, derivatives=order)
    sigma, h = 0.02, 1e-3
    unc = res.propagate(std={"thigh.com.x": sigma})
    hi = gidsym.process(t, chain=_with_com(res.chain, "thigh", h), derivatives=order)
    lo = gidsym.process(t, chain=_with_com(res.chain, "thigh", -h), derivatives=order)
    for k in ("F", "M"):
        expect = np.abs(getattr(hi, k) - getattr(lo, k)) / (2 * h) * sigma
        np.testing.assert_allclose(unc[f"{k}_std"], expect, rtol=1e-6, atol=1e-9 * expect.max())
        np.testing.assert_allclose(np.diagonal(unc[f"{k}_cov"], axis1=2, axis2=3), unc[f"{k}_std"] ** 2, rtol=1e-12)
    np.testing.assert_allclose(unc["M"], res.M, rtol=1e-12, atol=1e-12 * np.abs(res.M).max())
    if order == "differentiate-then-filter":
        assert res.entry == "motion" and res.acom_com is not None
        model_only = gidsym.propagate(res.chain, std={"thigh.com.x": sigma}, entry="motion", **res.inputs)
        assert np.max(np.abs(model_only["F_std"][:, 2] - unc["F_std"][:, 2])) > 0.2 * np.max(unc["F_std"][:, 2])
    else:
        assert res.entry == "quaternion" and res.acom_com is None


def test_propagate_derived_inputs_are_checked():
    res = gidsym.process(gait())
    with pytest.raises(InputError, match="derived: 'toe.com.x' is not a full input name"):
        gidsym.propagate(res.chain, std={"mass": "1%"}, entry="motion", derived={"toe.com.x": {}}, **res.inputs)
    with pytest.raises(InputError, match="'foot.acom.x' is itself taken as uncertain"):
        gidsym.propagate(res.chain, std={"foot.com.x": 0.01, "foot.acom.x": 1.0}, entry="motion",
                         derived={"foot.com.x": {"foot.acom.x": 1.0}}, **res.inputs)
    with pytest.raises(InputError, match=r"expected a number or \(101,\) per frame"):
        gidsym.propagate(res.chain, std={"foot.com.x": 0.01}, entry="motion",
                         derived={"foot.com.x": {"foot.acom.x": np.ones(3)}}, **res.inputs)


# -- notes ------------------------------------------------------------------------------------------------
def test_notes_carry_their_level_and_filter_without_reading_words():
    """Each note has a level from where it was made: a caller keeps the warnings by level."""
    from gidsym.lab.notes import WRENCH_NAN, Note

    clean = gidsym.process(gait())
    assert clean.notes and all(isinstance(n, Note) and n.level in ("info", "warning") for n in clean.notes)
    assert [n for n in clean.notes if n.level == "warning"] == []  # nothing missing: only what was done
    assert [n.text for n in clean.notes if n.level == "info"][0].startswith("synthetic gait: 1 cycle(s)")
    trial = gait()
    p = trial.p.copy()
    p[40:45, 1] = np.nan
    res = gidsym.process(dataclasses.replace(trial, p=p, notes=[]))
    warnings = [n for n in res.notes if n.level == "warning"]
    assert any(n.text == "segment 'shank': pose missing at 5 frame(s) (40–44): NaN there" for n in warnings)
    wrench = [n for n in warnings if n.topic == WRENCH_NAN]
    assert [n.text.split(":")[0] for n in wrench] == [f"joint wrench of {s!r}" for s in res.missing]
    assert not [n for n in res.notes if n.level == "info" and "missing" in n.text]
    assert str(warnings[0]) == warnings[0].text
    assert dataclasses.replace(trial, notes=["a plain string"]).notes[0] == Note("info", "a plain string")
