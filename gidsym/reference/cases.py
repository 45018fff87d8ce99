"""Independent check workloads: random chains and trees, and smooth random motions with exact
derivatives, on which the tests and the benchmarks (``benchmarks/``) compare gidsym with its
references (:mod:`gidsym.reference.pinocchio`, :mod:`gidsym.reference.conventional`).

Independent of gidsym's dynamics: only :class:`gidsym.Chain` and :class:`gidsym.Segment` are
used, to describe the chains. Attitudes come from Cardan XYZ angle trajectories (sums of sines,
exact derivatives by the product rule in :mod:`gidsym.reference.conventional`, itself checked
against finite differences), positions from the parent's attitude plus a small translation.
Arrays are frame first: ``(T, n, 3)`` points (m, ICS), ``(T, n, 4)`` quaternions (scalar first).
"""

from __future__ import annotations

from typing import Dict

import numpy as np

from gidsym import Chain, Segment
from gidsym.reference.conventional import quaternion_from_xyz, rotation_xyz_derivatives


def random_inertia(rng: np.random.Generator, scale: float = 0.05) -> np.ndarray:
    """A physical full inertia tensor (principal moments obeying the triangle inequality,
    random principal axes, so all products of inertia are non-zero)."""
    a, b = rng.uniform(0.3, 1.0, 2) * scale
    c = rng.uniform(abs(a - b) + 0.05 * scale, a + b - 0.05 * scale)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return Q @ np.diag([a, b, c]) @ Q.T


def random_segment(rng: np.random.Generator, name: str, **kw) -> Segment:
    com = (rng.uniform(-0.05, 0.05), rng.uniform(-0.3, -0.1), rng.uniform(-0.04, 0.04))
    I = random_inertia(rng)
    I = 0.5 * (I + I.T)
    inertia = (tuple(I[0]), tuple(I[1]), tuple(I[2]))
    return Segment(name, mass=float(rng.uniform(0.5, 10.0)), com=com, inertia=inertia, **kw)


def random_chain(n: int, rng: np.random.Generator) -> Chain:
    """A serial chain of n segments s0 (terminal, carries ``ground``) ... s{n-1}."""
    return Chain([random_segment(rng, f"s{i}") for i in range(n)], name=f"random{n}")


def random_tree(rng: np.random.Generator) -> Chain:
    """A 7-segment tree listed out of order, two loads on one segment, one load elsewhere."""
    spec = [("a", "root", ("pa", "pb")), ("root", None, ()), ("b", "root", ()), ("c", "b", ("hand",)),
            ("d", "b", ()), ("e", "d", ()), ("f", "root", ())]
    return Chain([random_segment(rng, nm, parent=p, loads=l) for nm, p, l in spec], name="tree7")


def _sines(rng: np.random.Generator, t: np.ndarray, shape, amp: float, offset=0.0):
    """Sum of three sines per component: value, first and second derivatives."""
    f = rng.uniform(0.3, 2.0, (3,) + shape)
    w = 2 * np.pi * f
    a = rng.uniform(-amp, amp, (3,) + shape)
    ph = rng.uniform(0, 2 * np.pi, (3,) + shape)
    arg = w[None] * t.reshape((-1, 1) + (1,) * len(shape)) + ph[None]
    x = offset + (a * np.sin(arg)).sum(1)
    xd = (a * w * np.cos(arg)).sum(1)
    xdd = (-a * w * w * np.sin(arg)).sum(1)
    return x, xd, xdd


def smooth_motion(chain: Chain, T: int, rng: np.random.Generator, gravity=(0.0, 0.0, -9.81),
                  duration: float = 1.0, translate: float = 0.01) -> Dict[str, object]:
    """Batch-interface inputs of a smooth motion with exact derivatives.

    Angles stay within ±(π/2 − 0.3) on the middle Cardan axis (no gimbal lock). Each child's
    proximal point is its parent's point plus a body-fixed offset of 0.4 m and a translation of
    amplitude ``translate`` (m) in the parent's frame: the joints translate a little.
    Returns p, pdot, pddot, q, qdot, qddot, angles (+ dot, ddot), per-load cop/grf/grm, gravity.
    """
    n = chain.n
    t = np.linspace(0.0, duration, T)
    ang, angd, angdd = _sines(rng, t, (n, 3), 0.4)
    ang[..., 1] = np.clip(ang[..., 1], -1.2, 1.2)
    q, qd, qdd = quaternion_from_xyz(ang, angd, angdd)
    R, Rd, Rdd = rotation_xyz_derivatives(ang, angd, angdd)
    p, pd, pdd = np.zeros((T, n, 3)), np.zeros((T, n, 3)), np.zeros((T, n, 3))
    root = chain.topology.root
    p[:, root], pd[:, root], pdd[:, root] = _sines(rng, t, (3,), 0.2, offset=np.array([0.0, 0.0, 1.0]))
    for i in reversed(chain.order):  # parents before children
        j = chain.parent_index[i]
        if j < 0:
            continue
        d0 = np.array([0.0, -0.4, 0.0]) + rng.uniform(-0.05, 0.05, 3)
        w, wd, wdd = _sines(rng, t, (3,), translate)
        d = d0 + w
        mv = lambda A, v: np.einsum("tij,tj->ti", A, v)  # noqa: E731
        p[:, i] = p[:, j] + mv(R[:, j], d)
        pd[:, i] = pd[:, j] + mv(Rd[:, j], d) + mv(R[:, j], wd)
        pdd[:, i] = pdd[:, j] + mv(Rdd[:, j], d) + 2 * mv(Rd[:, j], wd) + mv(R[:, j], wdd)
    out: Dict[str, object] = dict(p=p, pdot=pd, pddot=pdd, q=q, qdot=qd, qddot=qdd,
                                  angles=ang, angles_dot=angd, angles_ddot=angdd,
                                  gravity=np.asarray(gravity, float))
    for load, i in chain.loads.items():
        cop = p[:, i] + _sines(rng, t, (3,), 0.05, offset=np.array([0.1, -0.05, 0.0]))[0]
        grf = _sines(rng, t, (3,), 60.0, offset=np.array([20.0, 40.0, 600.0]))[0]
        grm = _sines(rng, t, (3,), 2.0)[0]
        out[f"cop_{load}"], out[f"grf_{load}"], out[f"grm_{load}"] = cop, grf, grm
    return out


def batch_inputs(case: Dict[str, object]) -> Dict[str, object]:
    """The entries of a case that are gidsym batch inputs."""
    skip = {"pdot", "angles", "angles_dot", "angles_ddot"}
    return {k: v for k, v in case.items() if k not in skip}


def loads_dict(chain: Chain, case: Dict[str, object]):
    """Loads in the references' format: name -> (segment index, cop, grf, grm)."""
    return {ld: (i, case[f"cop_{ld}"], case[f"grf_{ld}"], case[f"grm_{ld}"]) for ld, i in chain.loads.items()}


def bsp(chain: Chain):
    """``(mass (n,), com (n, 3), inertia (n, 3, 3), parents (n,))``: the references' arguments."""
    b = chain.bsp_arrays()
    return b["mass"], b["com"], b["inertia"], [max(p, -1) for p in chain.parent_index]


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    """Relative error on the scale of the reference, segment by segment for (T, n, 3) arrays:
    max over segments of max |a_i − b_i| / max |b_i| (so a light hand is not judged on the scale
    of the trunk); max |a − b| / max |b| otherwise. NaN anywhere gives NaN (fails a < test)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape, (a.shape, b.shape)
    if b.ndim == 3:
        floor = 1e-9 * np.max(np.abs(b))
        num = np.max(np.abs(a - b), axis=(0, 2))
        den = np.maximum(np.max(np.abs(b), axis=(0, 2)), floor)
        return float(np.max(num / den))
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))
