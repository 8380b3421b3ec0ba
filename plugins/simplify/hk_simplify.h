/* hk_simplify: mesh simplification cores of the hanimkit-simplify plugin, as plain functions
 * over arrays (no hk_host dependency) so tests and the benchmark can call them directly.
 *
 *  - hkp_qem_simplify: quadric-error edge collapse (Garland & Heckbert 1997) with optimal
 *    placement and per-vertex colour in the quadric, in Hoppe's 1999 memory-efficient form
 *    (geometric quadric plus one gradient term per colour channel). Greedy or batched passes
 *    (opts.strategy), deterministic.
 *  - hkp_cluster_simplify: vertex clustering on a uniform grid with a quadric representative per
 *    cell (Lindstrom 2000). Fast, low quality, may change topology.
 *
 * Both return HK_OK, HK_ERR_INPUT with a message in diag->err (bad input, naming the element),
 * or HK_ERR_NOMEM. */
#ifndef HK_SIMPLIFY_H
#define HK_SIMPLIFY_H

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

#include "hk_cancel.h"

/* Both cores take a const view of the input and write into a mesh the caller allocated with
 * room for the input's vertex and triangle counts (and colours when the input has them: an
 * output never has more of either); they lower out's counts to the result's. source_vertex (may
 * be NULL; room for the input's vertex count) receives, per output vertex, the input vertex it
 * came from (the survivor of its collapses, or for clustering the first input vertex of its
 * cell). */
/* The cores' check of that room (HK_ERR_INPUT naming both sizes). */
hk_status hkp_simplify_check_room(const hk_mesh *in, const hk_mesh *out, hkp_diag *diag);

typedef struct hkp_simplify_stats {
    double max_error; /* qem: largest collapse error done, mesh units; cluster: cell size */
    uint32_t collapses;
} hkp_simplify_stats;

typedef struct hkp_qem_opts {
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
    const hkp_cancel *cancel; /* polled in the collapse loops; NULL: never */
} hkp_qem_opts;

/* greedy: one collapse at a time, always the globally cheapest (heap).
 * passes: batched; each pass sorts the current edge costs once and applies the cheap ones in
 * that order, every vertex changing at most once per pass (faster, slightly different result). */
enum { HK_QEM_GREEDY = 0, HK_QEM_PASSES = 1 };
/* Face quadric weight: its area, the square root of its area (in units of the mean input edge
 * length, so the choice does not depend on the mesh units), or 1. */
enum { HK_QEM_WEIGHT_AREA = 0, HK_QEM_WEIGHT_SQRT_AREA = 1, HK_QEM_WEIGHT_UNIFORM = 2 };

void hkp_qem_opts_default(hkp_qem_opts *o);

/* The input should be an edge-manifold, consistently oriented mesh; vertices
 * on non-manifold edges, inconsistently oriented edges or pinched (bow-tie) fans are frozen
 * (no collapse touches them). Triangles with a repeated corner are dropped; vertices no live
 * triangle uses are dropped from the output. */
hk_status hkp_qem_simplify(const hk_mesh *in, const hkp_qem_opts *opts, hk_mesh *out,
                          uint32_t *source_vertex, hkp_simplify_stats *stats, hkp_diag *diag);

typedef struct hkp_cluster_opts {
    double cell_size;      /* > 0: grid cell edge in mesh units; 0: derived from target_faces */
    uint32_t target_faces; /* used when cell_size is 0 */
} hkp_cluster_opts;

hk_status hkp_cluster_simplify(const hk_mesh *in, const hkp_cluster_opts *opts, hk_mesh *out,
                              uint32_t *source_vertex, hkp_simplify_stats *stats,
                              hkp_diag *diag);

#endif
