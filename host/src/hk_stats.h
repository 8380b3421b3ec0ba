/* hk_stats.h - paired statistics for experiments: Wilcoxon signed-rank test, percentile
 * bootstrap of a mean, quantiles. Pure functions, no state. */
#ifndef HK_STATS_H
#define HK_STATS_H

#include <stddef.h>
#include <stdint.h>

typedef struct hk_wilcoxon {
    size_t n;        /* differences left after dropping zeros */
    size_t zeros;    /* differences equal to zero (dropped, Wilcoxon's convention) */
    double w_plus;   /* sum of the ranks of the positive differences */
    double w_minus;  /* sum of the ranks of the negative differences */
    double z;        /* normal approximation's z (also computed when exact) */
    double p;        /* two-sided p-value; NaN when n == 0 */
    int exact;       /* p from the exact null distribution (n <= 50, no tied |d|) */
} hk_wilcoxon;

/* The two-sided Wilcoxon signed-rank test of differences d[0..n). Zeros are dropped; tied
 * absolute differences get their average rank. Exact p-value when at most 50 differences remain
 * and none are tied, else the normal approximation with the tie correction and no continuity
 * correction (as scipy.stats.wilcoxon with method 'exact' / 'approx', zero_method 'wilcox',
 * correction False). Returns 0, or -1 when out of memory. */
int hk_wilcoxon_test(const double *d, size_t n, hk_wilcoxon *out);

/* P(T <= t) for the signed-rank statistic T (sum of positive ranks) of n untied differences
 * under the null: the exact distribution, by counting subsets of {1..n}. n <= 1000. */
double hk_wilcoxon_cdf(size_t n, double t);

/* The q-quantile (0 <= q <= 1) of sorted[0..n), linear interpolation between order statistics
 * (Hyndman and Fan's type 7, numpy's default). */
double hk_quantile_sorted(const double *sorted, size_t n, double q);

/* Percentile bootstrap interval of the mean of x[0..n): `resamples` resamples with replacement,
 * drawn with SplitMix64 from `seed` (index = floor(u * n), u = (next >> 11) * 2^-53), and the
 * (1-level)/2 and (1+level)/2 type-7 quantiles of their means. Returns 0, or -1 when n == 0 or
 * out of memory. */
int hk_bootstrap_mean_ci(const double *x, size_t n, size_t resamples, uint64_t seed, double level,
                         double *lo, double *hi);

/* SplitMix64 (Steele, Lea, Flood 2014): the generator the bootstrap and the run order use. */
uint64_t hk_splitmix64(uint64_t *state);

#endif
