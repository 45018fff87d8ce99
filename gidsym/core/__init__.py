"""The method itself: spatial algebra on tuples, the wrench recursion of Dumas et al. (2004,
Eqs. 16-25) for chains and trees, and the ABI (the named input and output slots)."""
