"""The statistics povbench's reports use, for analyses of reports:
the paired sign-flip permutation test on per-pair differences and the
Wilson interval (both from the C++ core, report/, so that an analysis tests
pairs exactly as the reports' comparisons do)."""

from ._povbench import sign_flip_permutation_p, wilson_interval

__all__ = ["sign_flip_permutation_p", "wilson_interval"]
