/* hk_simplify: mesh simplification cores of the hanimkit-simplify plugin, as plain functions
 * over arrays (no hk_host dependency) so tests and the benchmark can call them directly.
 *
 *  - hk_qem_simplify: quadric-error edge collapse (Garland & Heckbert 1997) with optimal
 *    placement and per-vertex colour in the quadric, in Hoppe's 1999 memory-efficient form
 *    (geometric quadric plus one gradient term per colour channel). Greedy or batched passes
 *    (opts.strategy), deterministic.
 *  - hk_cluster_simplify: vertex clustering on a uniform grid with a quadric representative per
 *    cell (Lindstrom 2000). Fast, low quality, may change topology.
 *
 * Both return 0 on success, or -1 with a message in err (bad input, naming the element), or
 * -2 on out of memory. Outputs are malloc'd; free them with hk_simplify_result_free. */
#ifndef HK_SIMPLIFY_H
#define HK_SIMPLIFY_H

#include <stddef.h>
#include <stdint.h>

#include "hk_cancel.h"

#define HK_SIMPLIFY_ERR_MAX 256

typedef struct hk_simplify_result {
    uint32_t vertex_count, triangle_count;
    double *positions; /* 3 * vertex_count */
    uint8_t *colors;   /* 3 * vertex_count, or NULL when the input had none */
    uint32_t *triangles;
    /* Index of the input vertex each output vertex came from (the survivor of its collapses, or
     * for clustering the first input vertex of its cell). */
    uint32_t *source_vertex;
    double max_error; /* qem: largest collapse error done, mesh units; cluster: cell size */
    uint32_t collapses;
} hk_simplify_result;

void hk_simplify_result_free(hk_simplify_result *r);

typedef struct hk_qem_opts {
    uint32_t target_faces;  /* stop at or below this many faces */
    double ratio;           /* > 0: target = ratio * input faces (overrides target_faces) */
    double max_error;       /* > 0: never do a collapse whose error (mesh units) exceeds it */
    double color_weight;    /* full-range colour difference vs one mean input edge length */
    double boundary_weight; /* weight of the planes through boundary edges */
    int lock_boundary;      /* boundary vertices neither move nor disappear */
    int check_flips;        /* reject collapses that fold a triangle or make a sliver */
    int preserve_topology;  /* link condition: no genus change, no non-manifold result */
    int strategy;           /* HK_QEM_GREEDY or HK_QEM_PASSES */
    int face_weight;        /* HK_QEM_WEIGHT_*: how a face's plane quadric is weighted */
    const hk_cancel *cancel; /* polled in the collapse loops; NULL: never */
} hk_qem_opts;

/* greedy: one collapse at a time, always the globally cheapest (heap).
 * passes: batched; each pass sorts the current edge costs once and applies the cheap ones in
 * that order, every vertex changing at most once per pass (faster, slightly different result). */
enum { HK_QEM_GREEDY = 0, HK_QEM_PASSES = 1 };
/* Face quadric weight: its area, the square root of its area (in units of the mean input edge
 * length, so the choice does not depend on the mesh units), or 1. */
enum { HK_QEM_WEIGHT_AREA = 0, HK_QEM_WEIGHT_SQRT_AREA = 1, HK_QEM_WEIGHT_UNIFORM = 2 };

void hk_qem_opts_default(hk_qem_opts *o);

/* colors may be NULL. The input should be an edge-manifold, consistently oriented mesh; vertices
 * on non-manifold edges, inconsistently oriented edges or pinched (bow-tie) fans are frozen
 * (no collapse touches them). Triangles with a repeated corner are dropped; vertices no live
 * triangle uses are dropped from the output. */
int hk_qem_simplify(const double *positions, const uint8_t *colors, uint32_t vertex_count,
                    const uint32_t *triangles, uint32_t triangle_count, const hk_qem_opts *opts,
                    hk_simplify_result *out, char *err, size_t err_size);

typedef struct hk_cluster_opts {
    double cell_size;      /* > 0: grid cell edge in mesh units; 0: derived from target_faces */
    uint32_t target_faces; /* used when cell_size is 0 */
} hk_cluster_opts;

int hk_cluster_simplify(const double *positions, const uint8_t *colors, uint32_t vertex_count,
                        const uint32_t *triangles, uint32_t triangle_count,
                        const hk_cluster_opts *opts, hk_simplify_result *out, char *err,
                        size_t err_size);

#endif
