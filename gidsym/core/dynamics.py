"""The generic inverse dynamic method (Dumas, Aissaoui & de Guise 2004), written once.

All functions work on component tuples (see :mod:`gidsym.core.spatial`), so the same code builds the
numpy reference (scalars are (T,) arrays, vectorised over frames), the CasADi ``SX`` model and
the sympy model. Frames and symbols follow docs/method.md:

* ``[F_i; M_i]``: the wrench exerted ON segment ``i`` AT its proximal point ``P_i`` BY its
  proximal neighbour (parent), in the ICS.
* the distal terms of segment ``i`` are the wrenches of its distal neighbours (children) ``j``,
  ``[F_j; M_j]`` moved from ``P_j`` to ``P_i``, and its external loads. A load is given as
  measured, the action ON the segment BY the environment (``grf``, ``grm`` about ``cop``); the
  method's "segment 0" wrench is its opposite, ``F_0 = −grf``, ``M_0 = −grm`` (docs/method.md §2). The sign
  flip happens here, in :func:`distal_wrench`, and nowhere else.

Equation 16, for every segment including the terminal one::

    F_i = m_i (a_i − g)                                + F_d
    M_i = I_i α_i + ω_i × (I_i ω_i) + c_i × m_i (a_i − g) + M_d

with ``F_d = Σ_j F_j − Σ_k grf_k`` and
``M_d = Σ_j (M_j + d_ij × F_j) − Σ_k (grm_k + (cop_k − p_i) × grf_k)``, ``d_ij = p_j − p_i``.

Two formulations of the kinematic terms (Eqs. 18-25) are provided; they are the same
mathematics for unit quaternions with consistent derivatives and a test holds one to the other:

* ``"lean"`` (default, ~35 % fewer operations): ``R`` once from ``q``, ``ω^s = 2 vec(q* ⊗ q̇)``,
  ``α^s = 2 vec(q* ⊗ q̈)``, the centre-of-mass acceleration ``a = p̈ + R(α^s × c^s + ω^s × (ω^s × c^s))``
  and the inertial moment ``R (I^s α^s + ω^s × I^s ω^s)`` computed in the SCS;
* ``"paper"``: the quaternion products of Eqs. 18-23 literally and ``I_i = R I^s Rᵀ`` (Eq. 25).

A third entry point, :func:`inertial_terms_from_motion`, takes ω, α and the centre-of-mass
acceleration directly (the Dumas toolbox filters those after differentiating).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Mapping, Sequence, Tuple

from . import spatial as sp
from .spatial import Quat, Scalar, Sym6, Vec3

FORMS = ("lean", "paper")


@dataclass(frozen=True)
class InertialTerms:
    """What one segment's own motion contributes, all in the ICS.

    ``c``: lever arm ``P_i → centre of mass`` (Eq. 18); ``acom``: centre-of-mass acceleration
    (Eq. 21); ``H``: rate of change of angular momentum about the centre of mass,
    ``I α + ω × I ω``.
    """

    c: Vec3
    acom: Vec3
    H: Vec3


def inertial_terms_lean(
    pddot: Vec3, q: Quat, qdot: Quat, qddot: Quat, com_scs: Vec3, inertia_scs: Sym6
) -> InertialTerms:
    """Lean form of Eqs. 18-25 (see the module docstring)."""
    R = sp.attitude_matrix(q)
    omega_scs = sp.scale(2, sp.quat_vec_of_conj_mul(q, qdot))
    alpha_scs = sp.scale(2, sp.quat_vec_of_conj_mul(q, qddot))
    acc_rel_scs = sp.add(
        sp.cross(alpha_scs, com_scs), sp.cross(omega_scs, sp.cross(omega_scs, com_scs))
    )
    H_scs = sp.add(
        sp.sym_mat_vec(inertia_scs, alpha_scs),
        sp.cross(omega_scs, sp.sym_mat_vec(inertia_scs, omega_scs)),
    )
    return InertialTerms(
        c=sp.mat_vec(R, com_scs),
        acom=sp.add(pddot, sp.mat_vec(R, acc_rel_scs)),
        H=sp.mat_vec(R, H_scs),
    )


def inertial_terms_paper(
    pddot: Vec3, q: Quat, qdot: Quat, qddot: Quat, com_scs: Vec3, inertia_scs: Sym6
) -> InertialTerms:
    """Eqs. 18, 21, 22, 23 and 25 written literally with quaternion products."""
    qc, qdc, qddc = sp.quat_conj(q), sp.quat_conj(qdot), sp.quat_conj(qddot)
    chat = sp.pure(com_scs)
    c = sp.quat_vec(sp.quat_mul(sp.quat_mul(q, chat), qc))  # Eq. 18
    a_rel = sp.add(
        sp.add(
            sp.quat_vec(sp.quat_mul(sp.quat_mul(qddot, chat), qc)),
            sp.scale(2, sp.quat_vec(sp.quat_mul(sp.quat_mul(qdot, chat), qdc))),
        ),
        sp.quat_vec(sp.quat_mul(sp.quat_mul(q, chat), qddc)),
    )
    acom = sp.add(pddot, a_rel)  # Eq. 21
    omega = angular_velocity(qdot, qc)  # Eq. 22
    alpha = angular_acceleration(qdot, qddot, qc, qdc)  # Eq. 23
    R = sp.attitude_matrix(q)
    I_ics = sp.mat_mul(sp.mat_mul(R, sp.sym_to_mat(inertia_scs)), sp.transpose(R))  # Eq. 25
    H = sp.add(sp.mat_vec(I_ics, alpha), sp.cross(omega, sp.mat_vec(I_ics, omega)))
    return InertialTerms(c=c, acom=acom, H=H)


def angular_velocity(qdot: Quat, q_conj: Quat) -> Vec3:
    """Eq. 22, ICS: ``[0; ω] = 2 q̇ ⊗ q*`` (``q_conj`` = ``q*``, :func:`gidsym.core.spatial.quat_conj`)."""
    return sp.scale(2, sp.quat_vec(sp.quat_mul(qdot, q_conj)))


def angular_acceleration(qdot: Quat, qddot: Quat, q_conj: Quat, qdot_conj: Quat) -> Vec3:
    """Eq. 23, ICS: ``[0; α] = 2 (q̈ ⊗ q* + q̇ ⊗ q̇*)`` (the second product is zero for a unit
    ``q``, whose ``q̇ ⊗ q̇*`` is real; kept as the paper writes it)."""
    w2 = sp.quat_mul(qddot, q_conj)
    w3 = sp.quat_mul(qdot, qdot_conj)
    return sp.scale(2, sp.quat_vec(tuple(a + b for a, b in zip(w2, w3))))


def inertial_terms_from_motion(
    q: Quat, omega: Vec3, alpha: Vec3, acom: Vec3, com_scs: Vec3, inertia_scs: Sym6
) -> InertialTerms:
    """Inertial terms from ω, α and the centre-of-mass acceleration, all given in the ICS."""
    R = sp.attitude_matrix(q)
    omega_scs = sp.mat_t_vec(R, omega)
    alpha_scs = sp.mat_t_vec(R, alpha)
    H_scs = sp.add(
        sp.sym_mat_vec(inertia_scs, alpha_scs),
        sp.cross(omega_scs, sp.sym_mat_vec(inertia_scs, omega_scs)),
    )
    return InertialTerms(c=sp.mat_vec(R, com_scs), acom=acom, H=sp.mat_vec(R, H_scs))


def distal_wrench(
    p: Vec3,
    children: Sequence[Tuple[Vec3, Vec3, Vec3]],
    loads: Sequence[Tuple[Vec3, Vec3, Vec3]],
) -> Tuple[Vec3, Vec3]:
    """Sum of the distal terms of one segment, moved to its proximal point ``p`` (ICS).

    ``children``: ``(p_j, F_j, M_j)`` of each distal neighbour (its proximal wrench at ``p_j``);
    ``loads``: ``(cop, grf, grm)`` of each external load, measured as the action ON this segment.
    Returns ``(F_d, M_d)``, the wrench the segment exerts on its distal side, at ``p``.
    """
    F: Vec3 = (0.0, 0.0, 0.0)
    M: Vec3 = (0.0, 0.0, 0.0)
    for p_j, F_j, M_j in children:
        F = sp.add(F, F_j)
        M = sp.add(M, sp.transport_moment(M_j, F_j, p_j, p))
    for cop, grf, grm in loads:
        F_0, M_0 = sp.neg(grf), sp.neg(grm)  # docs/method.md §2: the method's wrench is the opposite
        F = sp.add(F, F_0)
        M = sp.add(M, sp.transport_moment(M_0, F_0, cop, p))
    return F, M


def proximal_wrench(
    mass: Scalar, terms: InertialTerms, gravity: Vec3, F_d: Vec3, M_d: Vec3
) -> Tuple[Vec3, Vec3]:
    """Eq. 16 for one segment: the wrench ON it AT its proximal point BY its parent (ICS)."""
    f_dyn = sp.scale(mass, sp.sub(terms.acom, gravity))
    F = sp.add(f_dyn, F_d)
    M = sp.add(sp.add(terms.H, sp.cross(terms.c, f_dyn)), M_d)
    return F, M


@dataclass(frozen=True)
class SegmentInputs:
    """The per-frame inputs of one segment, as component tuples.

    Entry ``"quaternion"``: ``pddot``, ``qdot``, ``qddot`` set; entry ``"motion"``: ``omega``,
    ``alpha``, ``acom`` set (ICS). ``p`` and ``q`` are always needed.
    """

    p: Vec3
    q: Quat
    mass: Scalar
    com: Vec3
    inertia: Sym6
    pddot: Vec3 | None = None
    qdot: Quat | None = None
    qddot: Quat | None = None
    omega: Vec3 | None = None
    alpha: Vec3 | None = None
    acom: Vec3 | None = None


def inertial_terms(seg: SegmentInputs, form: str = "lean") -> InertialTerms:
    """Dispatch on the entry point (quaternion derivatives or motion) and the formulation."""
    if seg.omega is not None:
        assert seg.alpha is not None and seg.acom is not None
        return inertial_terms_from_motion(
            seg.q, seg.omega, seg.alpha, seg.acom, seg.com, seg.inertia
        )
    assert seg.pddot is not None and seg.qdot is not None and seg.qddot is not None
    if form == "lean":
        kernel = inertial_terms_lean
    elif form == "paper":
        kernel = inertial_terms_paper
    else:
        raise ValueError(f"unknown form {form!r}: expected one of {FORMS}")
    return kernel(seg.pddot, seg.q, seg.qdot, seg.qddot, seg.com, seg.inertia)


def tree_wrenches(
    order: Sequence[int],
    children: Sequence[Sequence[int]],
    segment_loads: Sequence[Sequence[str]],
    segments: Sequence[SegmentInputs],
    loads: Mapping[str, Tuple[Vec3, Vec3, Vec3]],
    gravity: Vec3,
    form: str = "lean",
) -> List[Tuple[Vec3, Vec3]]:
    """The one-step recursion over a chain or tree, distal segments first.

    ``order``: segment indices with every child before its parent; ``children[i]``: indices of
    the distal neighbours of ``i``; ``segment_loads[i]``: names of the loads on ``i``;
    ``loads[name] = (cop, grf, grm)`` (ICS, measured action on the segment); ``gravity`` (ICS).
    Returns ``[(F_i, M_i)]`` in segment index order: the proximal wrench of each segment, ICS.
    """
    out: Dict[int, Tuple[Vec3, Vec3]] = {}
    for i in order:
        seg = segments[i]
        F_d, M_d = distal_wrench(
            seg.p,
            [(segments[j].p, *out[j]) for j in children[i]],
            [loads[name] for name in segment_loads[i]],
        )
        out[i] = proximal_wrench(seg.mass, inertial_terms(seg, form), gravity, F_d, M_d)
    return [out[i] for i in range(len(segments))]


def to_scs(q: Quat, v: Vec3) -> Vec3:
    """Express an ICS vector in the SCS of attitude ``q``: ``Rᵀ v``."""
    return sp.mat_t_vec(sp.attitude_matrix(q), v)
