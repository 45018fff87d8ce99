"""Independent references: the conventional three-step method (Euler/Cardan angles), used by
the tests and the docs to check the one-step method."""
