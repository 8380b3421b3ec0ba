/* Algorithm cores of weights.heat (bone heat, Baran & Popovic 2007) and weights.geodesic
 * (geodesic voxel binding, Dionne & de Lasa 2013) over plain arrays, so tests and the bench call
 * them without a host. Both write dense weights W[v * joint_count + j] (a partition of unity per
 * vertex) and work in any units: every distance is taken relative to the body's size. */
#ifndef HK_WBIND_H
#define HK_WBIND_H

#include <hanimkit/hanimkit.h>

#include "hk_diag.h"

#include "hk_cancel.h"

#include <stddef.h>
#include <stdint.h>

/* ---- bones (hk_bones.c) ------------------------------------------------------------------- */
typedef struct hkp_bone {
    double a[3], b[3]; /* segment */
    uint32_t joint;    /* the joint whose rotation moves it: the bone from A to child B is A's */
    int tip;           /* 1: a leaf joint's segment to the end of its body part */
} hkp_bone;

typedef struct hkp_bones {
    uint32_t count, joint_count;
    hkp_bone *items;
} hkp_bones;

/* A bone from each joint to each of its children; a leaf joint gets one towards the end of its
 * body part (the fingertip and toe-tip landmarks Lt./Rt. Dactylion and Digit II when present,
 * else the mesh's extreme in the bone's direction), stopped short of the surface by
 * tip_fraction of the way. lm may be NULL. Returns 0, -1 with diag on a bad skeleton, -2 on no
 * memory. */
int hkp_bones_build(const hk_skeleton *sk, const hk_landmarks *lm, const double *P, uint32_t V,
                   double tip_fraction, hkp_bones *out, hkp_diag *diag);
void hkp_bones_free(hkp_bones *b);

/* Closest point of segment ab to p; returns the distance. */
double hkp_bone_closest(const hkp_bone *b, const double p[3], double q[3]);

/* Per vertex: drops weights under drop, renormalises (all on the largest when none is left). */
void hkp_wbind_drop(double *W, uint32_t V, uint32_t J, double drop);

/* The checks both schemes make of their mesh: vertices and triangles present, every corner
 * < V, finite coordinates, a bounding box (lo, hi) of some extent. Returns 0 or -1 with diag. */
int hkp_wbind_check_mesh(const double *P, uint32_t V, const uint32_t *T, uint32_t TC,
                        double lo[3], double hi[3], hkp_diag *diag);

/* ---- weights.heat (hk_heat.c) ------------------------------------------------------------- */
typedef struct hkp_heat_opts {
    double drop;     /* weights under this are dropped, the rest renormalised */
    double tie;      /* bones within (1 + tie) of the nearest visible one share its heat */
    double cone_deg; /* the bone point must lie within this angle of the inward normal */
    const hkp_cancel *cancel; /* polled in the main loops; NULL never cancels */
    double heat_weight; /* c in H = c k / d^2 (the paper's 1; Pinocchio's code amounts to 3) */
    double search_ratio; /* bones farther than this times the nearest one are not looked for */
    uint8_t *fallback; /* NULL, or V zeroed bytes: set to 1 for each fallback vertex */
} hkp_heat_opts;

typedef struct hkp_heat_stats {
    uint32_t fallback;  /* vertices that see no bone: heat from the nearest bone through space */
    uint32_t rays;      /* visibility rays cast */
    double visibility_s, factor_s, solve_s, total_s; /* solve_s: the right-hand sides */
} hkp_heat_stats;

/* W: V * bones->joint_count doubles. Returns 0; -1 with diag when the factorisation fails or the
 * input is unusable; -2 on no memory; HK_CORE_CANCELLED when o->cancel said so. */
int hkp_heat_weights(const double *P, uint32_t V, const uint32_t *T, uint32_t TC,
                    const hkp_bones *bones, const hkp_heat_opts *o, double *W, hkp_heat_stats *st,
                    hkp_diag *diag);

/* ---- weights.geodesic (hk_geodesic.c) ----------------------------------------------------- */
typedef struct hkp_geo_opts {
    uint32_t resolution;     /* voxels along the longest axis of the bounding box */
    double alpha;            /* falloff: w = (1 / ((1 - alpha) d + alpha d^2))^2 */
    uint32_t max_influences; /* joints kept per vertex (largest) */
    double drop;
    const hkp_cancel *cancel; /* polled in the main loops; NULL never cancels */
    uint8_t *fallback; /* NULL, or V zeroed bytes: set to 1 for each fallback vertex */
} hkp_geo_opts;

typedef struct hkp_geo_stats {
    uint32_t grid[3];
    uint64_t solid_voxels, shell_voxels;
    uint32_t fallback; /* vertices no bone reached through the voxels: straight-line distance */
    double voxelise_s, dijkstra_s, total_s;
} hkp_geo_stats;

/* Returns as hkp_heat_weights. */
int hkp_geodesic_weights(const double *P, uint32_t V, const uint32_t *T, uint32_t TC,
                        const hkp_bones *bones, const hkp_geo_opts *o, double *W,
                        hkp_geo_stats *st, hkp_diag *diag);


#endif
