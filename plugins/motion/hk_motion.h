/* hk_motion core of the hanimkit-motion plugin: BVH reading and writing, forward kinematics,
 * joint-name mapping tables and retargeting onto an H-Anim skeleton. Plain functions over const
 * hk_motion views that write their results into motions the caller allocates (hk_mesh_alloc.h:
 * the host's in a stage, malloc'd in tests and the fuzzer), no hk_host dependency. Functions
 * returning hk_status set diag->err on failure, naming the file and line (or the joint) and what
 * was expected. */
#ifndef HK_MOTION_CORE_H
#define HK_MOTION_CORE_H

#include <hanimkit/hanimkit.h>

#include "hk_cancel.h"
#include "hk_diag.h"
#include "hk_mesh_alloc.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Limits that keep a hostile header from asking for absurd memory. */
#define HK_BVH_MAX_JOINTS 4096
#define HK_BVH_MAX_FILE ((size_t)1 << 30)

/* A motion whose joints/frames arrays are malloc'd (free with hkp_motion_free). */
void hkp_motion_free(hk_motion *m);
/* Deep copy into malloc'd arrays. */
int hkp_motion_clone(const hk_motion *src, hk_motion *dst);

/* ---- BVH (hk_bvh.c) ---- */
/* buf need not be NUL-terminated; name is used in messages. Extra or missing data rows compared
 * with "Frames:" give a warning and the rows win. The motion is asked from alloc once the file
 * is read, into *out (set only on HK_OK). */
hk_status hkp_bvh_read_mem(const char *buf, size_t size, const char *name,
                          const hkp_motion_alloc *alloc, hk_motion **out, hkp_diag *diag);
hk_status hkp_bvh_read_file(const char *path, const hkp_motion_alloc *alloc, hk_motion **out,
                           hkp_diag *diag);
/* Offsets and channel values with `decimals` digits after the point (6 is BVH-usual). */
int hkp_bvh_write(FILE *f, const hk_motion *m, int decimals);
hk_status hkp_bvh_write_file(const char *path, const hk_motion *m, int decimals, hkp_diag *diag);

/* ---- forward kinematics: plugins/common/hk_fk.h ---- */
#include <hk_fk.h>

/* ---- joint-name tables (hk_map.c) ---- */
typedef struct hkp_map_row {
    char mocap[HK_NAME_MAX];
    char hanim[HK_NAME_MAX];
} hkp_map_row;

typedef struct hkp_map {
    char name[HK_NAME_MAX];
    uint32_t count;
    hkp_map_row *rows; /* malloc'd */
} hkp_map;

/* The tables shipped in plugins/motion/data, compiled in: "cmu", "makehuman", "biovision",
 * "mixamo". Returns NULL for another name. */
const char *hkp_map_builtin_text(const char *name);
extern const char *const hkp_map_builtin_names[4];
/* Parses a table: '#' comments, rows "mocap_name<TAB>hanim_name". */
hk_status hkp_map_parse(const char *text, const char *source, hkp_map *out, hkp_diag *diag);
hk_status hkp_map_read_file(const char *path, hkp_map *out, hkp_diag *diag);
void hkp_map_free(hkp_map *m);
/* Index of the mocap joint the table maps to H-Anim joint `hanim`, or -1. Names compare
 * case-insensitively and without a "namespace:" prefix (mixamorig:Hips == Hips). */
int hkp_map_find(const hkp_map *map, const hk_motion *m, const char *hanim);
/* Number of the motion's joints the table names. */
uint32_t hkp_map_score(const hkp_map *map, const hk_motion *m);
/* map_spec: auto|cmu|makehuman|biovision|mixamo or a file path. */
hk_status hkp_map_resolve(const char *map_spec, const hk_motion *m, hkp_map *out, hkp_diag *diag);

/* ---- retargeting (hk_retarget.c) ---- */
typedef struct hkp_retarget_params {
    int64_t first_frame; /* 0-based, inclusive */
    int64_t last_frame;  /* inclusive; < 0: the last frame */
    double fps;          /* output rate; 0 keeps the source frame times */
    double time_scale;   /* > 1 plays slower */
    int root_xz_absolute; /* 0: the first frame stands where the skeleton stands */
    const hkp_cancel *cancel; /* polled over the frames (HK_ERR_CANCELLED); NULL: never */
} hkp_retarget_params;

typedef struct hkp_retarget_info {
    uint32_t mapped;          /* H-Anim joints with a mocap joint */
    int map_index[256];       /* per H-Anim joint: mocap joint index or -1 (first 256) */
    double frame[9];          /* rotation mocap world -> H-Anim frame (row-major) */
    double scale;             /* mocap units -> metres for the root translation */
    double ground_shift;      /* metres added to the root height to ground the feet */
    uint32_t frames_in, frames_out;
} hkp_retarget_info;

/* joints: the H-Anim skeleton in the H-Anim frame (metres, +Y up, facing +Z, parents first).
 * *out (asked from alloc with its exact counts, set only on HK_OK) gets the motion on that
 * skeleton: same joints, offsets = centre - parent centre (root:
 * its centre), root channels Xposition Yposition Zposition Zrotation Xrotation Yrotation (the
 * position channels are the root's displacement from its centre), the others Zrotation
 * Xrotation Yrotation, degrees. */
hk_status hkp_retarget(const hk_motion *src, const hk_joint *joints, uint32_t joint_count,
                      const hkp_map *map, const hkp_retarget_params *p,
                      const hkp_motion_alloc *alloc, hk_motion **out, hkp_retarget_info *info,
                      hkp_diag *diag);

/* Angles between each retargeted bone on out and the same mocap bone, over all frames (out must
 * not be resampled: its frame f is the source frame first + f). The bones are the limb and spine
 * bones whose two ends are mapped (not the pelvis-to-hip or chest-to-shoulder offsets). */
int hkp_retarget_bone_angles(const hk_motion *src, const hk_motion *out,
                            const hkp_retarget_info *info, int64_t first, double *mean_deg,
                            double *max_deg, uint32_t *bone_count);

#endif
