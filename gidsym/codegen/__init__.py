"""C emission, as text: :mod:`~gidsym.codegen.names` (C identifier rules),
:mod:`~gidsym.codegen.casadi_c` (CasADi's C, normalised), :mod:`~gidsym.codegen.library` (the
sources of a batch library), :mod:`~gidsym.codegen.simd` (the SIMD printer),
:mod:`~gidsym.codegen.templates` (the Jinja2 templates) and :mod:`~gidsym.codegen.folder` (the
standalone folder, the one module here that writes files). Nothing here runs a compiler."""
