"""Independent references and the workloads they are compared on: the conventional three-step
method with Euler/Cardan angles (:mod:`.conventional`, numpy only), Pinocchio's RNEA
(:mod:`.pinocchio`, needs the ``pin`` package of the ``test`` extra; neither imports gidsym),
and random chains and smooth motions (:mod:`.cases`), used by the tests, the benchmarks and
the docs to check the one-step method."""
