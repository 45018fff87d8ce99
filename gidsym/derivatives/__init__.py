"""Exact derivatives of the wrenches: Jacobians (:mod:`.jacobians`), the inertial-parameter
regressor and π ↔ BSPs (:mod:`.regressor`), first-order uncertainty propagation
(:mod:`.uncertainty`; numbers only: the plots live in :mod:`gidsym.lab.plots`), reduced kernels
for optimisation: ``J v``, ``Jᵀ r`` and a least-squares value and gradient (:mod:`.reduced`)."""
