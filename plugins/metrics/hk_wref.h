/* Reference skin weights for judging weighting schemes (metrics.weights_reference): MakeHuman's
 * artist weights (default rig, CC0) on the base mesh, summed per H-Anim joint, carried to the
 * once Catmull-Clark subdivided base mesh (a shared body's clean.ply) with the subdivision's own
 * stencils, then to any processed mesh of that body through the closest point on clean.ply.
 * Plain functions with no hk_host dependency; docs/metrics.md describes the definitions. */
#ifndef HK_WREF_H
#define HK_WREF_H

#include <stddef.h>
#include <stdint.h>

#include "hk_cancel.h"
#include "hkp_json.h"

#define HK_WREF_BASE_VERTICES 13380u /* MakeHuman base mesh, "body" group */

/* The bone -> H-Anim joint table (hk_wref_map.c): a bone not listed takes its rig parent's
 * joint. joint is the H-Anim joint that moves the bone's skin (the joint at the bone's head). */
typedef struct hkp_wref_anchor {
    const char *bone;
    const char *joint;
} hkp_wref_anchor;
extern const hkp_wref_anchor hkp_wref_anchors[];
extern const uint32_t hkp_wref_anchor_count;
/* H-Anim parents of the joints the table names, used when the body's skeleton lacks a joint
 * (an LOA-1 skeleton has no vt10: its skin goes to vl5). */
typedef struct hkp_wref_parent {
    const char *joint;
    const char *parent;
} hkp_wref_parent;
extern const hkp_wref_parent hkp_wref_parents[];
extern const uint32_t hkp_wref_parent_count;

/* The H-Anim LOA-1 skeleton as skeleton.landmarks builds it (names in its order, parents as
 * indices), for the benchmark and tests that score weights without a body. */
#define HK_WREF_LOA1_JOINTS 18
extern const char *const hkp_wref_loa1_names[HK_WREF_LOA1_JOINTS];
extern const int32_t hkp_wref_loa1_parents[HK_WREF_LOA1_JOINTS];

/* For every rig bone the index of the body joint (0..joint_count-1) it maps to.
 * rig: the parsed default_mhskel_joints.json ({"bones": {name: {"parent": ...}}}). Returns 0 or
 * -1 with err set (a bone whose chain reaches no table entry, a table joint with no ancestor in
 * the skeleton, a malformed rig). */
typedef struct hkp_wref_bonemap {
    uint32_t count;
    char (*names)[64];
    int32_t *joint;
} hkp_wref_bonemap;
int hkp_wref_map_bones(const hkp_json_doc *rig, const char *const *joint_names, uint32_t joint_count,
                      hkp_wref_bonemap *out, char *err, size_t n);
void hkp_wref_bonemap_free(hkp_wref_bonemap *m);

/* Base-mesh weights, HK_WREF_BASE_VERTICES x joint_count, every row renormalised to sum 1
 * (MakeHuman rows sum to 0.95-1.06 from 3-decimal rounding). weights: the parsed
 * skin_weights.json ({"weights": {bone: [[vertex, w], ...]}}). name is for messages. */
int hkp_wref_base_weights(const hkp_json_doc *weights, const char *name, const hkp_wref_bonemap *map,
                         uint32_t joint_count, double *Wbase, char *err, size_t n);

/* Weights on the once subdivided mesh (clean.ply, vertex_count x joint_count) from the base
 * rows, by the Catmull-Clark stencils applied to the weights as to positions: face point =
 * mean of its quad's corners; edge point = (a + b + F1 + F2) / 4; vertex point =
 * (Q + 2R + (n - 3) S) / n. Face and edge points are told apart by clean.ply's topology (a
 * vertex >= base_count touching 4 base vertices is a face point, 2 an edge point; the base
 * vertices come first, HK_WREF_BASE_VERTICES for clean.ply). Returns 0, -1
 * with err when the mesh is not a once subdivided base mesh, -2 on no memory. */
int hkp_wref_subdivided(const double *Wbase, uint32_t base_count, uint32_t joint_count,
                       uint32_t vertex_count, const uint32_t *tris, uint32_t tri_count, double *W,
                       char *err, size_t n);

/* Reference rows R (query_count x joint_count) for points near clean.ply: the rows of the
 * closest point's triangle corners, blended barycentrically (triangle BVH of hk_spatial).
 * dist_max / dist_mean receive the closest-point distances (clean.ply units). Returns 0, -2 on
 * no memory, -1 on an empty or invalid clean mesh, HK_CORE_CANCELLED when cancel (may be NULL)
 * says so. */
int hkp_wref_transfer(const double *Wclean, uint32_t joint_count, const double *clean_positions,
                     uint32_t clean_vertex_count, const uint32_t *clean_tris,
                     uint32_t clean_tri_count, const double *query, uint32_t query_count, double *R,
                     double *dist_max, double *dist_mean, const hkp_cancel *cancel);

/* Body part of each joint: 1 left arm (l_shoulder and everything below it in the skeleton),
 * 2 right arm, 3 left leg (l_hip and below), 4 right leg, 0 trunk (everything else: spine,
 * pelvis, neck, head, clavicles). parents: the skeleton's parent indices. */
void hkp_wref_parts(const char *const *joint_names, const int32_t *parents, uint32_t joint_count,
                   uint8_t *part);

typedef struct hkp_wref_scores {
    double l1_mean;        /* mean over vertices of sum_j |w - w_ref| (0..2) */
    double dominant_agree; /* share of vertices whose largest joint is the reference's */
    double leakage_mean;   /* mean weight on joints outside the vertex's reference parts */
    double leakage_max;
    double leakage_share; /* share of vertices with leakage > 0.1 */
} hkp_wref_scores;

/* Scores dense rows W against reference rows R (both vertex_count x joint_count). The largest
 * joint of a row is the lowest index among its maxima. The reference parts of a vertex are
 * the parts of every joint with R > 0 there. confusion (may be NULL; joint_count^2, zeroed
 * here) counts the vertices by (reference's largest joint) * joint_count + (W's largest). */
void hkp_wref_score(const double *W, const double *R, uint32_t vertex_count, uint32_t joint_count,
                   const uint8_t *part, hkp_wref_scores *s, uint32_t *confusion);

#endif
