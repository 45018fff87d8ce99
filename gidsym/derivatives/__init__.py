"""Exact derivatives of the wrenches: Jacobians, the regressor, first-order uncertainty
propagation (numbers only: the plots live in :mod:`gidsym.lab.plots`)."""
