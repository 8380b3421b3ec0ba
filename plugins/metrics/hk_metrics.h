/* hk_metrics: the core of metrics.distance as a plain function (no hk_host), so tests call it
 * directly. Compares mesh a against reference b with hk_measure: two-sided surface distances in
 * millimetres, colour RMS, and the quality of a (defects and minimum angles). */
#ifndef HK_METRICS_H
#define HK_METRICS_H

#include "hk_measure.h"

#include <hanimkit/hanimkit.h>

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

typedef struct hk_distance_opts {
    uint32_t samples;  /* area-weighted samples per side, besides every used vertex */
    uint64_t seed;
    const char *units; /* "m", "mm", or NULL/"" to guess from a's bounding box */
} hk_distance_opts;

typedef struct hk_distance_report {
    double mm_per_unit; /* 1000 for metres, 1 for millimetres */
    int units_guessed;
    hk_measure_result d;            /* distances in mm; color_rms NaN without colours */
    uint32_t nonmanifold_edges, duplicate_faces;
    hk_angle_summary angles;        /* of a */
} hk_distance_report;

/* 0; -1 with a message in err for bad input (empty mesh, bad index, unknown units); -2 no
 * memory. */
hk_status hk_distance_compare(const hk_mesh *a, const hk_mesh *b, const hk_distance_opts *o,
                        hk_distance_report *out, hkp_diag *diag);

#endif
