/* hk_metrics: the cores of the metrics stages as plain functions (no hk_host), so tests call them
 * directly. metrics.distance compares mesh a against reference b with hk_measure: two-sided
 * surface distances in millimetres, colour RMS, and the quality of a (defects and minimum
 * angles); metrics.closed and metrics.patch_error check closedness and patch errors. */
#ifndef HK_METRICS_H
#define HK_METRICS_H

#include "hk_measure.h"

#include <hanimkit/hanimkit.h>

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

typedef struct hkp_distance_opts {
    uint32_t samples;  /* area-weighted samples per side, besides every used vertex */
    uint64_t seed;
    const char *units; /* "m", "mm", or NULL/"" to guess from a's bounding box */
    const hkp_cancel *cancel; /* polled in the distance loops (HK_ERR_CANCELLED); NULL: never */
} hkp_distance_opts;

typedef struct hkp_distance_report {
    double mm_per_unit; /* 1000 for metres, 1 for millimetres */
    int units_guessed;
    hkp_measure_result d;            /* distances in mm; color_rms NaN without colours */
    uint32_t nonmanifold_edges, duplicate_faces;
    hkp_angle_summary angles;        /* of a */
} hkp_distance_report;

/* HK_OK; HK_ERR_INPUT with a message in diag for bad input (empty mesh, bad index, unknown
 * units); HK_ERR_NOMEM; HK_ERR_CANCELLED when o->cancel said stop. */
hk_status hkp_distance_compare(const hk_mesh *a, const hk_mesh *b, const hkp_distance_opts *o,
                        hkp_distance_report *out, hkp_diag *diag);

/* ---- metrics.closed and metrics.patch_error (hk_patch_metrics.c) --------------------------- */
typedef struct hkp_closed_report {
    uint32_t boundary_loops, boundary_edges, nonmanifold_edges, nonmanifold_vertices;
    uint32_t inconsistent_edges, components;
    int64_t euler, genus; /* genus over the whole mesh when it is one closed component */
    int closed_manifold;  /* no boundary, edge-manifold, no bow-tie, consistently oriented */
} hkp_closed_report;

/* 0, -1 (a triangle index out of range), -2 (no memory). */
int hkp_closed_check(const hk_mesh *m, hkp_closed_report *r);

/* Per patch (connected set of new vertices' triangles, or the given patch labels) distance from
 * the patch vertices and triangle samples to the truth surface. */
typedef struct hkp_patch_error {
    uint32_t patch_count;
    double *max, *rms;   /* patch_count each, malloc'd, mesh units */
    uint32_t *vertices;  /* sample count per patch */
    double overall_max, overall_rms;
} hkp_patch_error;

/* patch_of_triangle: label per triangle of m (UINT32_MAX = not a patch), labels < patch_count. */
int hkp_patch_error_compute(const hk_mesh *m, const uint32_t *patch_of_triangle,
                           uint32_t patch_count, const hk_mesh *truth, hkp_patch_error *out);
void hkp_patch_error_free(hkp_patch_error *e);
/* Labels the triangles touching a new vertex (is_new) by connected patch; returns the count. */
int64_t hkp_patch_labels_from_new(const hk_mesh *m, const uint8_t *is_new, uint32_t *label);

#endif
