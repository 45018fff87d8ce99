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

* ``"lean"`` (default, fewer operations: benchmarks/RESULTS.md): ``R`` once from ``q``, ``ω^s = 2 vec(q* ⊗ q̇)``,
  ``α^s = 2 vec(q* ⊗ q̈)``, the centre-of-mass acceleration ``a = p̈ + R(α^s × c^s + ω^s × (ω^s × c^s))``
  and the inertial moment ``R (I^s α^s + ω^s × I^s ω^s)`` computed in the SCS;
* ``"paper"``: the quaternion products of Eqs. 18-23 literally and ``I_i = R I^s Rᵀ`` (Eq. 25).

Each entry point of :data:`gidsym.core.signature.ENTRIES` has its own input type, with every
field required: :class:`QuaternionInputs` (``"quaternion"``: ``p̈``, ``q̇``, ``q̈``) and
:class:`MotionInputs` (``"motion"``: ω, α and the centre-of-mass acceleration given directly,
as the Dumas toolbox filters them after differentiating; :func:`inertial_terms_from_motion`).
The recursion :func:`tree_wrenches` walks a :class:`gidsym.core.topology.Topology`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Mapping, Sequence, Tuple, Type, Union

from . import spatial as sp
from .spatial import Quat, Scalar, Sym6, Vec3
from .topology import Topology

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
    q_conj, qdot_conj = sp.quat_conj(q), sp.quat_conj(qdot)
    com_ics = sp.quat_vec(sp.quat_mul(sp.quat_mul(q, sp.pure(com_scs)), q_conj))  # Eq. 18
    acom_ics = com_acceleration_paper(pddot, q, qdot, qddot, com_scs)  # Eq. 21
    omega_ics = angular_velocity(qdot, q_conj)  # Eq. 22
    alpha_ics = angular_acceleration(qdot, qddot, q_conj, qdot_conj)  # Eq. 23
    R = sp.attitude_matrix(q)
    I_ics = sp.mat_mul(sp.mat_mul(R, sp.sym_to_mat(inertia_scs)), sp.transpose(R))  # Eq. 25
    H_ics = sp.add(sp.mat_vec(I_ics, alpha_ics), sp.cross(omega_ics, sp.mat_vec(I_ics, omega_ics)))
    return InertialTerms(c=com_ics, acom=acom_ics, H=H_ics)


def com_acceleration_paper(pddot: Vec3, q: Quat, qdot: Quat, qddot: Quat, com_scs: Vec3) -> Vec3:
    """Eq. 21, ICS: the acceleration of the point at ``com_scs`` (SCS) of the segment,
    ``p̈ + vec(q̈ ⊗ c ⊗ q* + 2 q̇ ⊗ c ⊗ q̇* + q ⊗ c ⊗ q̈*)`` (``c`` the pure quaternion of
    ``com_scs``), as the paper writes it; :func:`inertial_terms_paper` uses it, and so does the
    Dumas toolbox order of :mod:`gidsym.lab.kinematics`, which needs no other inertial term."""
    com_pure = sp.pure(com_scs)
    acc_rel_ics = sp.add(
        sp.add(
            sp.quat_vec(sp.quat_mul(sp.quat_mul(qddot, com_pure), sp.quat_conj(q))),
            sp.scale(2, sp.quat_vec(sp.quat_mul(sp.quat_mul(qdot, com_pure), sp.quat_conj(qdot)))),
        ),
        sp.quat_vec(sp.quat_mul(sp.quat_mul(q, com_pure), sp.quat_conj(qddot))),
    )
    return sp.add(pddot, acc_rel_ics)


def angular_velocity(qdot: Quat, q_conj: Quat) -> Vec3:
    """Eq. 22, ICS: ``[0; ω] = 2 q̇ ⊗ q*`` (``q_conj`` = ``q*``, :func:`gidsym.core.spatial.quat_conj`)."""
    return sp.scale(2, sp.quat_vec(sp.quat_mul(qdot, q_conj)))


def angular_acceleration(qdot: Quat, qddot: Quat, q_conj: Quat, qdot_conj: Quat) -> Vec3:
    """Eq. 23, ICS: ``[0; α] = 2 (q̈ ⊗ q* + q̇ ⊗ q̇*)`` (the second product is zero for a unit
    ``q``, whose ``q̇ ⊗ q̇*`` is real; kept as the paper writes it)."""
    qddot_q_conj = sp.quat_mul(qddot, q_conj)
    qdot_qdot_conj = sp.quat_mul(qdot, qdot_conj)
    return sp.scale(2, sp.quat_vec(tuple(a + b for a, b in zip(qddot_q_conj, qdot_qdot_conj))))


def inertial_terms_from_motion(
    q: Quat, omega_ics: Vec3, alpha_ics: Vec3, acom_ics: Vec3, com_scs: Vec3, inertia_scs: Sym6
) -> InertialTerms:
    """Inertial terms from ω, α and the centre-of-mass acceleration, all given in the ICS."""
    R = sp.attitude_matrix(q)
    omega_scs = sp.mat_t_vec(R, omega_ics)
    alpha_scs = sp.mat_t_vec(R, alpha_ics)
    H_scs = sp.add(
        sp.sym_mat_vec(inertia_scs, alpha_scs),
        sp.cross(omega_scs, sp.sym_mat_vec(inertia_scs, omega_scs)),
    )
    return InertialTerms(c=sp.mat_vec(R, com_scs), acom=acom_ics, H=sp.mat_vec(R, H_scs))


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
    F_ics: Vec3 = (0.0, 0.0, 0.0)
    M_at_p_ics: Vec3 = (0.0, 0.0, 0.0)
    for p_child, F_child, M_child_at_p_child in children:
        F_ics = sp.add(F_ics, F_child)
        M_at_p_ics = sp.add(M_at_p_ics, sp.transport_moment(M_child_at_p_child, F_child, p_child, p))
    for cop, grf, grm in loads:
        F_0, M_0_at_cop = sp.neg(grf), sp.neg(grm)  # docs/method.md §2: the method's wrench is the opposite
        F_ics = sp.add(F_ics, F_0)
        M_at_p_ics = sp.add(M_at_p_ics, sp.transport_moment(M_0_at_cop, F_0, cop, p))
    return F_ics, M_at_p_ics


def proximal_wrench(
    mass: Scalar, terms: InertialTerms, gravity: Vec3, F_d: Vec3, M_d: Vec3
) -> Tuple[Vec3, Vec3]:
    """Eq. 16 for one segment: the wrench ON it AT its proximal point BY its parent (ICS).

    ``F_d``, ``M_d`` (3, ICS): its distal terms at the proximal point (:func:`distal_wrench`);
    ``gravity`` (3, ICS). Returns ``(F, M)``, ``M`` about the proximal point.
    """
    F_inertial_ics = sp.scale(mass, sp.sub(terms.acom, gravity))
    F_prox_ics = sp.add(F_inertial_ics, F_d)
    M_prox_at_p_ics = sp.add(sp.add(terms.H, sp.cross(terms.c, F_inertial_ics)), M_d)
    return F_prox_ics, M_prox_at_p_ics


@dataclass(frozen=True)
class QuaternionInputs:
    """One segment's per-frame inputs for the entry ``"quaternion"`` (component tuples).

    ``p`` (3, ICS): proximal point ``P_i``; ``pddot`` (3, ICS): its acceleration; ``q`` (4):
    unit quaternion SCS → ICS, scalar first; ``qdot``, ``qddot`` (4): its time derivatives;
    ``mass``; ``com`` (3, SCS): centre of mass from ``P_i``; ``inertia`` (6, SCS, at the centre
    of mass): ``xx yy zz xy xz yz``.
    """

    p: Vec3
    pddot: Vec3
    q: Quat
    qdot: Quat
    qddot: Quat
    mass: Scalar
    com: Vec3
    inertia: Sym6

    def inertial_terms(self, form: str = "lean") -> InertialTerms:
        """Eqs. 18-25 in the formulation ``form`` (:data:`FORMS`, see the module docstring)."""
        if form == "lean":
            kernel = inertial_terms_lean
        elif form == "paper":
            kernel = inertial_terms_paper
        else:
            raise ValueError(f"unknown form {form!r}: expected one of {FORMS}")
        return kernel(self.pddot, self.q, self.qdot, self.qddot, self.com, self.inertia)


@dataclass(frozen=True)
class MotionInputs:
    """One segment's per-frame inputs for the entry ``"motion"`` (component tuples).

    ``p`` (3, ICS): proximal point ``P_i``; ``q`` (4): unit quaternion SCS → ICS, scalar first;
    ``omega``, ``alpha`` (3, ICS): angular velocity and acceleration; ``acom`` (3, ICS):
    centre-of-mass acceleration; ``mass``, ``com``, ``inertia`` as :class:`QuaternionInputs`.
    """

    p: Vec3
    q: Quat
    omega: Vec3
    alpha: Vec3
    acom: Vec3
    mass: Scalar
    com: Vec3
    inertia: Sym6

    def inertial_terms(self, form: str = "lean") -> InertialTerms:
        """:func:`inertial_terms_from_motion` (one formulation: ``form`` does not apply)."""
        return inertial_terms_from_motion(self.q, self.omega, self.alpha, self.acom, self.com, self.inertia)


#: The per-segment inputs of either entry point.
SegmentInputs = Union[QuaternionInputs, MotionInputs]

#: The input type of each entry point (:data:`gidsym.core.signature.ENTRIES`).
SEGMENT_INPUTS: Dict[str, Type[SegmentInputs]] = {"quaternion": QuaternionInputs, "motion": MotionInputs}

#: An external load ``(cop, grf, grm)``, ICS: its point of application and the measured force
#: and moment (about ``cop``) exerted ON the segment BY the environment.
LoadInputs = Tuple[Vec3, Vec3, Vec3]


def inertial_terms(seg: SegmentInputs, form: str = "lean") -> InertialTerms:
    """The inertial terms of one segment, whichever its entry point (``form``: quaternion entry)."""
    return seg.inertial_terms(form)


def tree_wrenches(
    topology: Topology,
    segments: Sequence[SegmentInputs],
    loads: Mapping[str, LoadInputs],
    gravity: Vec3,
    form: str = "lean",
) -> List[Tuple[Vec3, Vec3]]:
    """The one-step recursion over a chain or tree, distal segments first.

    ``topology``: the order of the recursion, the children of each segment and the names of
    the loads on it; ``segments[i]``: the inputs of segment ``i``; ``loads[name]``: ``(cop, grf,
    grm)`` (ICS, measured action on the segment); ``gravity`` (3, ICS).
    Returns ``[(F_i, M_i)]`` in segment index order: the wrench ON each segment AT its proximal
    point BY its parent, ICS.
    """
    proximal: Dict[int, Tuple[Vec3, Vec3]] = {}
    for i in topology.order:
        seg = segments[i]
        F_distal_ics, M_distal_at_p_ics = distal_wrench(
            seg.p,
            [(segments[j].p, *proximal[j]) for j in topology.children[i]],
            [loads[name] for name in topology.segment_loads[i]],
        )
        proximal[i] = proximal_wrench(seg.mass, seg.inertial_terms(form), gravity, F_distal_ics, M_distal_at_p_ics)
    return [proximal[i] for i in range(len(segments))]


def to_scs(q: Quat, v: Vec3) -> Vec3:
    """Express an ICS vector in the SCS of attitude ``q``: ``Rᵀ v``."""
    return sp.mat_t_vec(sp.attitude_matrix(q), v)
