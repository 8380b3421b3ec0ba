#!/usr/bin/python3
"""Independent values for test_stats.c: scipy's Wilcoxon signed-rank test and a bootstrap
written from its definition (SplitMix64 draws, index floor(u*n), numpy's type-7 percentiles).
Run with Debian's python3 (python3-scipy): /usr/bin/python3 tests/experiment/stats_oracle.py"""
import numpy as np
from scipy.stats import wilcoxon

M = (1 << 64) - 1


def splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & M
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
    return state, z ^ (z >> 31)


def bootstrap(x, resamples, seed, level):
    n, state, means = len(x), seed, []
    for _ in range(resamples):
        s = 0.0
        for _ in range(n):
            state, z = splitmix64(state)
            u = float(z >> 11) * 2.0 ** -53
            s += x[min(int(u * n), n - 1)]
        means.append(s / n)
    return np.percentile(means, [50 * (1 - level), 50 * (1 + level)])


d1 = [1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30, -0.41]
d2 = [-0.3, 1.2, 0.8, -1.7, 2.5, 0.4, 3.1, -0.9, 1.1, 0.6, 2.2, -0.25]
d3 = [1, 2, 2, -1, 3, 0, 4, -2, 5, 5, 1, 0, 3]
print("d1 exact", wilcoxon(d1, method="exact"))
print("d2 exact", wilcoxon(d2, method="exact"))
print("d3 approx", wilcoxon(d3, method="approx", zero_method="wilcox", correction=False))
print("d1 bootstrap 2000 seed 42 0.95: %.17g %.17g" % tuple(bootstrap(d1, 2000, 42, 0.95)))
print("d2 bootstrap 5000 seed 7 0.90: %.17g %.17g" % tuple(bootstrap(d2, 5000, 7, 0.90)))

# test_exp_cli.c: the fixture's differences b - a over the seeds 1..6, experiment seed 3
d6 = [0.25, -0.125, 0.5, 0.75, 0.0625, 0.375]
print("d6 exact", wilcoxon(d6, method="exact"))
print("d6 mean %.17g" % np.mean(d6))
print("d6 bootstrap 10000 seed 3 0.95: %.17g %.17g" % tuple(bootstrap(d6, 10000, 3, 0.95)))
