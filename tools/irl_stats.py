"""The statistics of the Python tools, one implementation: the mean with its two-sided
95% Student-t interval, as irl computes it (core/src/util/stats.cpp) for summary.csv
and comparisons.csv. tests/tools/stats_test.sh checks the two agree on the same runs.
"""
import math

import numpy as np

# Exact quantiles for few degrees of freedom; from 8 on the Cornish-Fisher expansion,
# within 1e-4 of the exact quantile (the same table and expansion as stats.cpp).
_SMALL = [0, 12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646]
_Z = 1.959963984540054


def t_975(dof):
    """The 97.5% quantile of Student's t with `dof` degrees of freedom (0 for dof <= 0)."""
    if dof <= 0:
        return 0.0
    if dof < 8:
        return _SMALL[dof]
    z, n = _Z, float(dof)
    return (z + (z**3 + z) / (4 * n) + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * n * n)
            + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * n**3))


def mean_ci(values, axis=None):
    """Mean and 95% interval (low, high) of the mean of `values`, over `axis` (None: all
    values, as floats; an axis: arrays). One value has an interval of width 0."""
    a = np.asarray(values, dtype=float)
    n = a.size if axis is None else a.shape[axis]
    mean = a.mean(axis=axis)
    if n > 1:
        half = t_975(n - 1) * a.std(axis=axis, ddof=1) / math.sqrt(n)
    else:
        half = np.zeros_like(mean)
    if axis is None:
        mean, half = float(mean), float(half)
    return mean, mean - half, mean + half
