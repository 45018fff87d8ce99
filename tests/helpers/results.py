"""Real :class:`gidsym.Result`\\ s of given arrays, for the output tests (no stand-in objects).

:func:`result_of` wraps a motion and its wrenches in a :class:`gidsym.Trial` (the poses given)
and a :class:`gidsym.Result` (the wrenches and velocities given), as ``gidsym.process`` would
return them, without differentiating anything.
"""

from __future__ import annotations

import numpy as np

from gidsym import Chain, Result, Trial
from gidsym.lab.kinematics import quaternions


def result_of(chain: Chain, F, M, R, omega, p, pdot, *, time, omega_above=None, pdot_above=None,
              R_above=None, p_above=None, joint_names=(), joint_sequences=(), gravity=(0.0, 0.0, -9.81),
              body_mass=None) -> Result:
    """The Result of ``chain`` with wrenches ``F``, ``M`` (T, n, 3) ICS, attitudes ``R``
    (T, n, 3, 3), angular velocities ``omega``, proximal points ``p`` and their velocities
    ``pdot`` (T, n, 3), the segment above (``R_above`` (T, 3, 3), ``p_above``, ``omega_above``,
    ``pdot_above`` (T, 3)) when given, at ``time`` (T,) s; the trial's joint names and
    sequences default to the trial's defaults."""
    T = len(time)
    rate = 1.0 / float(time[1] - time[0]) if T > 1 else 100.0
    trial = Trial(name="given", rate=rate, segments=tuple(chain.names), p=np.array(p, float), R=np.array(R, float),
                  R_above=None if R_above is None else np.array(R_above, float),
                  p_above=None if p_above is None else np.array(p_above, float),
                  gravity=np.asarray(gravity, float), body_mass=body_mass, chain=chain,
                  joint_names=joint_names, joint_sequences=joint_sequences, t0=float(time[0]))
    return Result(trial=trial, chain=chain, F=F, M=M, q=quaternions(np.asarray(R, float)), R=np.asarray(R, float),
                  omega=omega, p=p, pdot=pdot, omega_above=omega_above, pdot_above=pdot_above,
                  time=np.asarray(time, float))
