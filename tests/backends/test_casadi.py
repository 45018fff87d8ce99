"""The CasADi export: named slots, BSPs as inputs or constants, save/load, operation counts."""

import casadi as ca
import numpy as np

import gidsym
from gidsym.reference.cases import batch_inputs, random_chain, rel_err, smooth_motion
from gidsym.backends.casadi_batch import slot_args
from gidsym.backends.batch import prepare


def test_pinned_casadi_version():
    assert ca.__version__ == gidsym.CASADI_VERSION


def test_named_inputs_and_outputs():
    f = gidsym.build(gidsym.full_body()).function(scs=True)
    assert f.name_in() == ["p", "pddot", "q", "qdot", "qddot", "gravity", "mass", "com", "inertia",
                           "cop_plate_r", "grf_plate_r", "grm_plate_r", "cop_plate_l", "grf_plate_l", "grm_plate_l"]
    assert f.name_out() == ["F", "M", "F_scs", "M_scs"]
    assert f.size_in("q") == (4, 15) and f.size_in("inertia") == (6, 15) and f.size_out("F") == (3, 15)


def test_constant_bsp_equals_input_bsp(rng, tmp_path):
    chain = random_chain(3, rng)
    inp = batch_inputs(smooth_motion(chain, 1, rng))
    args = slot_args(prepare(chain, inp))
    f_in = gidsym.build(chain).function()
    f_const = gidsym.build(chain).function(bsp="constant")
    assert "mass" not in f_const.name_in()
    r_in = f_in(**args)
    r_c = f_const(**{k: v for k, v in args.items() if k in f_const.name_in()})
    assert rel_err(np.array(r_c["M"]), np.array(r_in["M"])) < 1e-14
    path = tmp_path / "chain.casadi"
    gidsym.save_function(f_in, path)
    g = gidsym.load_function(path)
    assert g.name_in() == f_in.name_in()
    assert np.array_equal(np.array(g(**args)["M"]), np.array(r_in["M"]))


def test_constant_mode_keeps_free_inputs(rng):
    chain = gidsym.Chain([gidsym.Segment("a", mass="free", com=(0, -0.1, 0), inertia=np.eye(3) * 0.01)])
    f = gidsym.build(chain).function(bsp="constant")
    assert "mass" in f.name_in() and "com" not in f.name_in()


def test_operation_count_is_reported_and_scales():
    ops = [gidsym.build(random_chain(n, np.random.default_rng(0))).operation_count() for n in (1, 3, 7)]
    assert 150 < ops[0] < 400
    per_seg = np.diff(ops) / np.diff([1, 3, 7])
    assert np.all(per_seg < 300)  # linear in n: no blow-up with chain length
