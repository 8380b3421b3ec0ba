/* The body posed with a scheme's weights against the body posed with reference weights in the
 * same pose (metrics.deform_reference; definitions in docs/metrics.md). No hk_host. */
#ifndef HK_DEFORM_REF_H
#define HK_DEFORM_REF_H

#include <stddef.h>
#include <stdint.h>

typedef struct hkp_dist_stats {
    double mean, p95, max; /* p95: nearest rank, the ceil(0.95 n)-th smallest */
} hkp_dist_stats;

/* d[i] = scale * |a_i - b_i| for n points of 3 doubles. */
void hkp_point_distances(const double *a, const double *b, size_t n, double scale, float *d);

/* d[..] = scale * |a_i - b_i| of the points i where a or b is farther than eps from rest;
 * returns how many. */
size_t hkp_moved_distances(const double *rest, const double *a, const double *b, size_t n,
                           double eps, double scale, float *d);

/* Mean, 95th percentile and maximum of d (n > 0; d is reordered). */
void hkp_dist_stats_compute(float *d, size_t n, hkp_dist_stats *s);

#endif
