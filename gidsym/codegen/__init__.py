"""C emission: C names, CasADi's C normalised, library sources, the SIMD printer and the
standalone folder. Text and files only: nothing here runs a compiler."""
