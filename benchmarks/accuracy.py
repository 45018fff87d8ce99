"""Accuracy of the core against its independent references, printed per chain.

    python benchmarks/accuracy.py

For random serial chains of 1, 3, 7, 15 segments, a 7-segment tree and the full-body preset, on
a smooth random motion with exact derivatives (tests/cases.py): the largest per-segment
relative difference of the numpy reference (lean and paper forms) and of the CasADi function
against Pinocchio's RNEA, and of the conventional three-step method (full tensor and the
paper's principal-axis Eq. 3) against Pinocchio.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the checkout's gidsym, not an installed one

import gidsym  # noqa: E402
from gidsym.reference import pinocchio as pr  # noqa: E402
from gidsym.reference.cases import batch_inputs, bsp, loads_dict, random_chain, random_tree, rel_err, smooth_motion  # noqa: E402
from gidsym.reference.conventional import inverse_dynamics_conventional  # noqa: E402


def main() -> int:
    rng = np.random.default_rng(7)
    chains = [random_chain(n, rng) for n in (1, 3, 7, 15)] + [random_tree(rng), gidsym.full_body()]
    print(f"{'chain':10s} {'n':>3s} {'ops':>6s} {'numpy':>9s} {'paper':>9s} {'casadi':>9s} {'conv.full':>9s} {'conv.Eq3':>9s}")
    for chain in chains:
        case = smooth_motion(chain, 200, np.random.default_rng(chain.n), gravity=(0.0, -9.81, 0.0))
        m, c, I, par = bsp(chain)
        F, M = pr.wrenches_from_absolute(m, c, I, par, case["p"], case["pdot"], case["pddot"], case["q"],
                                         case["qdot"], case["qddot"], loads_dict(chain, case), case["gravity"])
        inp = batch_inputs(case)
        err = lambda r: max(rel_err(r["F"], F), rel_err(r["M"], M))  # noqa: E731
        e_np = err(gidsym.evaluate(chain, "numpy", **inp))
        e_pa = err(gidsym.evaluate(chain, "numpy", form="paper", **inp))
        e_ca = err(gidsym.evaluate(chain, "casadi", **inp))
        conv = {}
        for formula in ("full", "principal"):
            Fc, Mc = inverse_dynamics_conventional(m, c, I, par, case["p"], case["pddot"], case["angles"],
                                                   case["angles_dot"], case["angles_ddot"], loads_dict(chain, case),
                                                   case["gravity"], inertia_formula=formula)
            conv[formula] = max(rel_err(Fc, F), rel_err(Mc, M))
        ops = gidsym.build(chain).operation_count()
        print(f"{chain.name:10s} {chain.n:3d} {ops:6d} {e_np:9.1e} {e_pa:9.1e} {e_ca:9.1e} "
              f"{conv['full']:9.1e} {conv['principal']:9.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
