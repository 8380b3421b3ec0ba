/* Post-processing of skin weights of any scheme: weights.smooth (Laplacian smoothing that keeps
 * the partition of unity) and weights.limit (N largest influences, threshold, renormalisation,
 * optional exact 8/16-bit quantisation). Plain functions over dense per-vertex rows
 * W[v * joint_count + j], so tests call them directly. */
#ifndef HK_WPOST_H
#define HK_WPOST_H

#include <stddef.h>
#include <stdint.h>

#include "hk_cancel.h"
#include "hkp_weights.h"

/* ---- weights.limit ----------------------------------------------------------------------- */
typedef struct hkp_limit_opts {
    uint32_t max_influences; /* >= 1 */
    double threshold;        /* influences below this (of the vertex's total) are dropped,
                                except the vertex's largest, which always stays */
    uint32_t quantize_bits;  /* 0 (floats), 8 or 16 */
    const hkp_cancel *cancel; /* may be NULL */
} hkp_limit_opts;

typedef struct hkp_limit_stats {
    uint32_t vertices_changed;  /* rows that lost at least one influence */
    uint64_t dropped;           /* influences removed (count, threshold or quantised to 0) */
    double max_dropped_weight;  /* largest single weight removed, before renormalising */
} hkp_limit_stats;

/* In place, per vertex: sort the influences (weight descending, then joint ascending), keep
 * the first max_influences, drop those below threshold * (row sum) but never the first,
 * renormalise. With quantize_bits = B and Q = 2^B - 1: q = floor(w Q) plus one for the
 * Q - sum(q) entries with the largest remainders (ties: the larger weight, then the lower joint),
 * entries with q = 0 dropped, and the row becomes exactly q / Q, so sum(q) == Q.
 * q_out (may be NULL): vertex_count * joint_count integers, the quantised row.
 * Returns -1 on a vertex with no positive weight (*bad_vertex set), -2 on no memory,
 * HK_CORE_CANCELLED when cancelled (W then partly processed). */
int hkp_weights_limit(double *W, uint32_t vertex_count, uint32_t joint_count,
                     const hkp_limit_opts *o, uint32_t *q_out, hkp_limit_stats *st,
                     uint32_t *bad_vertex);

/* ---- weights.smooth ---------------------------------------------------------------------- */
typedef enum hkp_smooth_scheme { HK_SMOOTH_UNIFORM = 0, HK_SMOOTH_COTANGENT = 1 } hkp_smooth_scheme;

typedef struct hkp_smooth_opts {
    uint32_t iterations;
    double step;          /* lambda in (0, 1]: w <- (1 - lambda) w + lambda * neighbour mean */
    uint32_t scheme;      /* hkp_smooth_scheme */
    int only_rough;       /* smooth only where needed (see rough_threshold, rings) */
    double rough_threshold; /* L1 distance of a row to its neighbours' mean that marks a vertex */
    uint32_t rings;       /* marked vertices grow by this many edge rings */
    double min_weight;    /* after smoothing, weights below this are dropped (row renormalised) */
    const hkp_cancel *cancel; /* may be NULL */
} hkp_smooth_opts;

typedef struct hkp_smooth_stats {
    uint32_t smoothed_vertices; /* vertices that were allowed to move */
    uint32_t rough_vertices;    /* vertices marked rough (only_rough), before growing */
    double max_change;          /* largest L1 change of a row */
} hkp_smooth_stats;

/* In place on a triangle mesh. Every step is a convex combination of neighbouring rows
 * (cotangent coefficients clamped at 0, a vertex whose coefficients all vanish uses uniform
 * ones), so rows stay in [0,1] and keep their sum. Returns 0, -1 on a bad triangle index,
 * -2 on no memory, HK_CORE_CANCELLED when cancelled. */
int hkp_weights_smooth(double *W, uint32_t vertex_count, uint32_t joint_count,
                      const double *positions, const uint32_t *tris, uint32_t tri_count,
                      const hkp_smooth_opts *o, hkp_smooth_stats *st);

#endif
