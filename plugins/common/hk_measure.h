/* Surface-to-surface comparison of two triangle meshes: two-sided distances (RMS, mean,
 * Hausdorff) and colour differences, from every vertex plus area-weighted random surface samples
 * (fixed seed, so results are reproducible), each matched to the closest point of the other mesh
 * (hk_spatial's triangle BVH). Colours are interpolated barycentrically on both sides.
 * Also counts of non-manifold edges and duplicate faces. */
#ifndef HK_MEASURE_H
#define HK_MEASURE_H

#include <hanimkit/hanimkit.h>

#include <stdint.h>

typedef struct hk_measure_opts {
    uint32_t samples; /* random samples per side, in addition to all vertices */
    uint64_t seed;
    double scale;     /* distances are multiplied by this (e.g. 1000 for m -> mm) */
} hk_measure_opts;

typedef struct hk_measure_side {
    uint64_t count; /* points measured */
    double rms, mean, max;
    double color_rms; /* 0..255 per channel, NaN when either mesh has no colours */
} hk_measure_side;

typedef struct hk_measure_result {
    hk_measure_side ab, ba; /* points of a against b, and of b against a */
    double rms, mean, hausdorff, color_rms; /* over both sides together */
} hk_measure_result;

/* 0 on success, -1 when a mesh is empty or has a bad index, -2 on no memory. */
int hk_measure_meshes(const hk_mesh *a, const hk_mesh *b, const hk_measure_opts *opts,
                      hk_measure_result *out);

/* Edges with more than two triangles, and triangles using the same three vertices as an earlier
 * one (either orientation). 0, -1 bad index, -2 no memory. */
int hk_measure_defects(const hk_mesh *m, uint32_t *nonmanifold_edges, uint32_t *duplicate_faces);

#endif
