/* Deformation-quality metrics of a skinned body over a set of posed copies of its mesh
 * (metrics.deform; definitions with formulas in docs/metrics.md). Plain functions over arrays,
 * no hk_host. Functions returning int give 0, -1 (bad input, message in diag), -2 (no memory)
 * or HK_CORE_CANCELLED (-3, hk_cancel.h: the tick callback said stop). */
#ifndef HK_DEFORM_METRICS_H
#define HK_DEFORM_METRICS_H

#include <hanimkit/hanimkit.h>

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

/* One pose as the metrics need it. kind: 0 rest, 1 bend, 2 twist, 3 motion frame (the values
 * of hk_pose_kind). */
typedef struct hkp_pose_info {
    uint32_t kind;
    int32_t joint;  /* the joint the pose exercises, -1 for a whole-body pose */
    double axis[3]; /* twist: the bone axis (unit) */
} hkp_pose_info;

typedef struct hkp_deform_input {
    const double *rest;   /* 3 * vertex_count */
    uint32_t vertex_count;
    const uint32_t *tris; /* 3 * triangle_count */
    uint32_t triangle_count;
    const hk_joint *joints;
    uint32_t joint_count;
    const hk_weights *weights;
    uint32_t pose_count;
    const hkp_pose_info *poses;
    const double *transforms; /* pose_count * joint_count * 16, column-major skinning matrices */
    const double *posed;      /* pose_count * vertex_count * 3 */
    int self_intersections;   /* 0 skips the triangle-pair search */
    int (*tick)(void *user, double fraction); /* may be NULL; non-zero cancels */
    void *tick_user;
} hkp_deform_input;

typedef struct hkp_pose_result {
    double volume_ratio;       /* V(theta) / V(0), whole closed mesh */
    double local_volume_ratio; /* the pose's joint (frames: the minimum over joints); NAN if none */
    int32_t local_joint;       /* the joint of local_volume_ratio, -1 if none */
    double candy_wrapper;      /* twists only, else NAN */
    uint32_t self_intersections; /* intersecting triangle pairs sharing no vertex */
    uint32_t intersecting_triangles;
    double self_intersection_area; /* posed area of the triangles in such pairs */
    uint32_t inverted_faces;
} hkp_pose_result;

#define HKP_INFLUENCE_BINS 6 /* 1, 2, 3, 4, 5-8, more than 8 influences */

typedef struct hkp_deform_result {
    hkp_pose_result *poses;  /* pose_count, malloc'd */
    double *joint_dirichlet; /* joint_count, malloc'd: 1/2 w_j^T L w_j */
    uint32_t *joint_region;  /* joint_count, malloc'd: vertices of the local-volume region */
    double *joint_region_volume; /* joint_count, malloc'd: its capped rest volume (0: none) */
    double dirichlet_energy; /* sum over joints */
    double rest_area;
    double rest_volume;
    uint32_t influence_hist[HKP_INFLUENCE_BINS]; /* vertices per bin (0 influences: none) */
    uint32_t influences_max;
    double mass_outside_top4_mean, mass_outside_top4_max;
} hkp_deform_result;

int hkp_deform_compute(const hkp_deform_input *in, hkp_deform_result *out, hkp_diag *diag);
void hkp_deform_result_free(hkp_deform_result *r);

/* Self-intersections of one mesh: pairs of triangles sharing no vertex that intersect
 * (hkp_tri_tri_intersect), found through the triangle BVH; *tris_hit triangles take part, with
 * total area *area. Returns the pair count, or -2 on no memory. */
int64_t hkp_self_intersections(const double *pos, uint32_t vertex_count, const uint32_t *tris,
                               uint32_t triangle_count, uint32_t *tris_hit, double *area);

/* Signed volume of a triangle mesh (sum of tetrahedra to the vertex centroid). */
double hkp_mesh_volume(const double *pos, uint32_t vertex_count, const uint32_t *tris,
                       uint32_t triangle_count);

#endif
