/* Paired statistics for experiments (hk_stats.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_stats.h"

uint64_t hk_splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

double hk_quantile_sorted(const double *sorted, size_t n, double q)
{
    if (!n)
        return NAN;
    double h = (double)(n - 1) * q;
    size_t i = (size_t)floor(h);
    if (i + 1 >= n)
        return sorted[n - 1];
    return sorted[i] + (h - (double)i) * (sorted[i + 1] - sorted[i]);
}

double hk_wilcoxon_cdf(size_t n, double t)
{
    if (n > 1000)
        return NAN;
    if (t < 0)
        return 0;
    size_t max = n * (n + 1) / 2;
    if (t >= (double)max)
        return 1;
    /* count[s]: subsets of {1..k} whose sum is s; each step halves, so the array holds
     * probabilities and never overflows. */
    double *count = calloc(max + 1, sizeof *count);
    if (!count)
        return NAN;
    count[0] = 1;
    size_t top = 0;
    for (size_t k = 1; k <= n; k++) {
        top += k;
        for (size_t s = top + 1; s-- > k;)
            count[s] = 0.5 * (count[s] + count[s - k]);
        for (size_t s = k; s-- > 0;)
            count[s] *= 0.5;
    }
    double p = 0;
    for (size_t s = 0; (double)s <= t; s++)
        p += count[s];
    free(count);
    return p > 1 ? 1 : p;
}

typedef struct ranked {
    double a;
    int sign;
} ranked;

static int cmp_ranked(const void *x, const void *y)
{
    return cmp_double(&((const ranked *)x)->a, &((const ranked *)y)->a);
}

int hk_wilcoxon_test(const double *d, size_t n, hk_wilcoxon *out)
{
    memset(out, 0, sizeof *out);
    out->p = NAN;
    out->z = NAN;
    ranked *r = malloc((n ? n : 1) * sizeof *r);
    if (!r)
        return -1;
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (d[i] == 0) {
            out->zeros++;
            continue;
        }
        r[m].a = fabs(d[i]);
        r[m].sign = d[i] > 0 ? 1 : -1;
        m++;
    }
    out->n = m;
    if (!m) {
        free(r);
        return 0;
    }
    qsort(r, m, sizeof *r, cmp_ranked);
    double tie_term = 0; /* sum of t^3 - t over tie groups */
    for (size_t i = 0; i < m;) {
        size_t j = i;
        while (j + 1 < m && r[j + 1].a == r[i].a)
            j++;
        double rank = 0.5 * (double)(i + j) + 1; /* the average of ranks i+1 .. j+1 */
        for (size_t k = i; k <= j; k++) {
            if (r[k].sign > 0)
                out->w_plus += rank;
            else
                out->w_minus += rank;
        }
        double t = (double)(j - i + 1);
        tie_term += t * t * t - t;
        i = j + 1;
    }
    free(r);
    double nn = (double)m;
    double mean = nn * (nn + 1) / 4;
    double var = nn * (nn + 1) * (2 * nn + 1) / 24 - tie_term / 48;
    double t = out->w_plus < out->w_minus ? out->w_plus : out->w_minus;
    out->z = var > 0 ? (t - mean) / sqrt(var) : 0;
    if (m <= 50 && tie_term == 0) {
        out->exact = 1;
        double p = 2 * hk_wilcoxon_cdf(m, t);
        out->p = p > 1 ? 1 : p;
    } else {
        /* 2 * Phi(-|z|) */
        out->p = var > 0 ? erfc(fabs(out->z) / sqrt(2.0)) : 1;
    }
    return 0;
}

int hk_bootstrap_mean_ci(const double *x, size_t n, size_t resamples, uint64_t seed, double level,
                         double *lo, double *hi)
{
    *lo = *hi = NAN;
    if (!n || !resamples)
        return -1;
    double *means = malloc(resamples * sizeof *means);
    if (!means)
        return -1;
    uint64_t state = seed;
    for (size_t b = 0; b < resamples; b++) {
        double sum = 0;
        for (size_t i = 0; i < n; i++) {
            double u = (double)(hk_splitmix64(&state) >> 11) * 0x1.0p-53;
            size_t k = (size_t)(u * (double)n);
            sum += x[k < n ? k : n - 1];
        }
        means[b] = sum / (double)n;
    }
    qsort(means, resamples, sizeof *means, cmp_double);
    *lo = hk_quantile_sorted(means, resamples, 0.5 * (1 - level));
    *hi = hk_quantile_sorted(means, resamples, 0.5 * (1 + level));
    free(means);
    return 0;
}
