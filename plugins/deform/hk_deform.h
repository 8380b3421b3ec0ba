/* hk_deform core of the hanimkit-deform plugin: the documented test-pose set built from a
 * skeleton, skinning matrices of test poses and of motion frames, and the two skinning
 * deformers (linear blend, dual quaternion). Plain functions over arrays, no hk_host, so tests
 * and the bench call them directly. Functions returning int give 0, -1 (bad input, message in
 * diag) or -2 (out of memory). */
#ifndef HK_DEFORM_H
#define HK_DEFORM_H

#include <hanimkit/hanimkit.h>

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

#include "hk_vweights.h"

/* Pose families of pose.test (bits). */
enum {
    HKP_FAM_REST = 1u << 0,
    HKP_FAM_ELBOW = 1u << 1,    /* elbow flexion */
    HKP_FAM_KNEE = 1u << 2,     /* knee flexion */
    HKP_FAM_SHOULDER = 1u << 3, /* shoulder abduction, anatomical 0 (arm at the side) .. 90 */
    HKP_FAM_HIP = 1u << 4,      /* hip flexion */
    HKP_FAM_FOREARM = 1u << 5,  /* forearm twist: the wrist about the elbow->wrist axis */
    HKP_FAM_NECK_BEND = 1u << 6, /* neck flexion, extension, lateral bend */
    HKP_FAM_NECK_TURN = 1u << 7, /* neck rotation about the body's up axis */
    HKP_FAM_ALL = 0xffu
};
#define HKP_FAM_BEND                                                                             \
    (HKP_FAM_ELBOW | HKP_FAM_KNEE | HKP_FAM_SHOULDER | HKP_FAM_HIP | HKP_FAM_NECK_BEND)
#define HKP_FAM_TWIST (HKP_FAM_FOREARM | HKP_FAM_NECK_TURN)

/* The next word of a comma- or space-separated list at p (its length in *len), or NULL at the
 * end. */
const char *hkp_next_word(const char *p, size_t *len);

/* Parses "all", "bend", "twist", "rest", "elbow", "knee", "shoulder", "hip", "forearm", "neck",
 * "neck_bend", "neck_turn", comma-separated (spaces allowed). Returns -1 with diag naming the
 * unknown word. */
int hkp_pose_parse_set(const char *text, uint32_t *families, hkp_diag *diag);

typedef struct hkp_pose_opts {
    uint32_t families; /* HKP_FAM_* bits */
    int left, right;   /* which sides of the paired joints */
    double step_deg;   /* 0: the documented per-family steps; else every bend family's step */
    const char *joints; /* comma-separated joint names to keep (NULL or "": all) */
} hkp_pose_opts;

/* The body's anatomical frame from the skeleton (H-Anim names): left = r_hip -> l_hip (or the
 * shoulders), up = humanoid_root -> skullbase made orthogonal to left, forward = left x up. */
int hkp_body_frame(const hk_joint *joints, uint32_t n, double left[3], double up[3],
                   double fwd[3], hkp_diag *diag);

/* The test-pose set for the skeleton. *out is malloc'd (free()). Joints the set needs but the
 * skeleton lacks are an error naming them, unless the joints filter leaves them out. */
int hkp_pose_test(const hk_joint *joints, uint32_t n, const hkp_pose_opts *o, hk_pose **out,
                  uint32_t *count, hkp_diag *diag);

/* Skinning matrices (column-major 4x4, posed world times inverse rest world) of every joint for
 * a REST, BEND or TWIST pose: the subtree of p->joint rotates by p->angle about p->axis through
 * that joint's centre; every other joint keeps the identity. */
void hkp_pose_transforms(const hk_joint *joints, uint32_t n, const hk_pose *p, double *M);

/* Skinning matrices of motion frame f on the skeleton: motion joint k must be skeleton joint k
 * (same names and parents, as motion.retarget makes it), else -1. */
int hkp_frame_transforms(const hk_motion *m, const hk_joint *joints, uint32_t n, uint32_t f,
                         double *M, hkp_diag *diag);

/* Linear blend skinning: out_i = sum_j w_ij M_j rest_i / sum_j w_ij (a vertex without weights
 * keeps its rest position). */
void hkp_skin_lbs(const double *rest, const hkp_vweights *w, const double *M, double *out);

/* Dual quaternion skinning (Kavan et al. 2007): each M_j (rigid; its rotation part is
 * re-orthogonalised through a quaternion) becomes a unit dual quaternion; per vertex they are
 * blended with their signs flipped into the hemisphere of the vertex's largest-weight joint
 * (antipodality), normalised, and applied. joint_count matrices in M. Returns -2 on no memory. */
int hkp_skin_dqs(const double *rest, const hkp_vweights *w, const double *M,
                 uint32_t joint_count, double *out);

#endif
