/* Distances between two posings of one mesh (see hk_deform_ref.h). */
#include "hk_deform_ref.h"

#include "hk_geom.h"

#include <math.h>

void hkp_point_distances(const double *a, const double *b, size_t n, double scale, float *d)
{
    for (size_t i = 0; i < n; i++)
        d[i] = (float)(scale * hkp_v3_dist(a + 3 * i, b + 3 * i));
}

size_t hkp_moved_distances(const double *rest, const double *a, const double *b, size_t n,
                           double eps, double scale, float *d)
{
    size_t m = 0;
    double e2 = eps * eps;
    for (size_t i = 0; i < n; i++) {
        const double *r = rest + 3 * i, *p = a + 3 * i, *q = b + 3 * i;
        if (hkp_v3_dist2(p, r) > e2 || hkp_v3_dist2(q, r) > e2)
            d[m++] = (float)(scale * hkp_v3_dist(p, q));
    }
    return m;
}

/* The k-th smallest of d[0..n) (0-based), reordering d (Hoare's selection). */
static float select_kth(float *d, size_t n, size_t k)
{
    size_t lo = 0, hi = n - 1;
    while (lo < hi) {
        float pivot = d[lo + (hi - lo) / 2];
        size_t i = lo, j = hi;
        while (i <= j) {
            while (d[i] < pivot)
                i++;
            while (d[j] > pivot)
                j--;
            if (i <= j) {
                float t = d[i];
                d[i] = d[j];
                d[j] = t;
                i++;
                if (j == 0)
                    break;
                j--;
            }
        }
        if (k <= j)
            hi = j;
        else if (k >= i)
            lo = i;
        else
            return d[k];
    }
    return d[k];
}

void hkp_dist_stats_compute(float *d, size_t n, hkp_dist_stats *s)
{
    double sum = 0, mx = 0;
    for (size_t i = 0; i < n; i++) {
        sum += d[i];
        if (d[i] > mx)
            mx = d[i];
    }
    s->mean = n ? sum / (double)n : 0;
    s->max = mx;
    size_t rank = (size_t)ceil(0.95 * (double)n);
    s->p95 = n ? select_kth(d, n, rank ? rank - 1 : 0) : 0;
}
