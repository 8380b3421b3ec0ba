/* Surface-to-surface comparison of two triangle meshes: two-sided distances (RMS, mean,
 * Hausdorff) and colour differences, from every vertex plus area-weighted random surface samples
 * (fixed seed, so results are reproducible), each matched to the closest point of the other mesh
 * (hk_spatial's triangle BVH). Colours are interpolated barycentrically on both sides.
 * Also counts of non-manifold edges and duplicate faces. */
#ifndef HK_MEASURE_H
#define HK_MEASURE_H

#include <hanimkit/hanimkit.h>

#include "hk_cancel.h"

#include <stdint.h>

typedef struct hkp_measure_opts {
    uint32_t samples; /* random samples per side, in addition to all vertices */
    uint64_t seed;
    double scale;     /* distances are multiplied by this (e.g. 1000 for m -> mm) */
    const hkp_cancel *cancel; /* polled every few thousand points; NULL: never */
} hkp_measure_opts;

typedef struct hkp_measure_side {
    uint64_t count; /* points measured */
    double rms, mean, max;
    double color_rms; /* 0..255 per channel, NaN when either mesh has no colours */
} hkp_measure_side;

typedef struct hkp_measure_result {
    hkp_measure_side ab, ba; /* points of a against b, and of b against a */
    double rms, mean, hausdorff, color_rms; /* over both sides together */
} hkp_measure_result;

/* 0 on success, -1 when a mesh is empty or has a bad index, -2 on no memory, HK_CORE_CANCELLED
 * when opts->cancel said stop. */
int hkp_measure_meshes(const hk_mesh *a, const hk_mesh *b, const hkp_measure_opts *opts,
                      hkp_measure_result *out);

/* Edges with more than two triangles, and triangles using the same three vertices as an earlier
 * one (either orientation). 0, -1 bad index, -2 no memory. */
int hkp_measure_defects(const hk_mesh *m, uint32_t *nonmanifold_edges, uint32_t *duplicate_faces);

/* Minimum-angle quality of a mesh's triangles: the smallest interior angle of each triangle,
 * binned by 10 degrees (fractions of the triangles; bin 5 is [50,60], which holds an
 * equilateral triangle's 60), and the smallest over the mesh. A triangle with zero area counts
 * as 0 degrees. */
#define HK_ANGLE_BINS 6
typedef struct hkp_angle_summary {
    double fraction[HK_ANGLE_BINS]; /* [0,10) [10,20) [20,30) [30,40) [40,50) [50,60] */
    double min_deg;                 /* over all triangles; 0 for an empty mesh */
    uint32_t triangles;
} hkp_angle_summary;

/* 0, or -1 on a bad index. */
int hkp_measure_angles(const hk_mesh *m, hkp_angle_summary *out);

/* Smallest interior angle of triangle abc in degrees (0 when degenerate). */
double hkp_triangle_min_angle_deg(const double a[3], const double b[3], const double c[3]);

/* Marks the vertices of m farther than tolerance from the surface of ref (far[v] = 1, else 0):
 * the vertices a hole filler or simplifier made or moved. Returns the number marked, or -2 on no
 * memory. */
int64_t hkp_mark_far_vertices(const hk_mesh *m, const hk_mesh *ref, double tolerance, uint8_t *far);

/* Largest side of m's vertex bounding box (0 for no vertices or NULL). */
double hkp_mesh_extent(const hk_mesh *m);

/* The one units guess of the plugins, for meshes whose reader did not say: a standing adult is
 * 1-2.5 units tall in metres and 1000-2500 in millimetres, so a largest bounding-box side above
 * 50 is "mm", above 0.5 "m", and anything smaller "" (not a body in either). */
const char *hkp_units_guess(const hk_mesh *m);

/* Factor from mesh units to millimetres: units "m" -> 1000, "mm" -> 1; NULL or "" guesses with
 * hkp_units_guess (an unknown guess counts as metres).
 * Returns 0 for any other units string. *guessed (may be NULL) says whether it was guessed. */
double hkp_measure_mm_scale(const char *units, const hk_mesh *m, int *guessed);

#endif
