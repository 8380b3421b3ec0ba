/* Animation parts of X3D 4.0 (XML encoding) and VRML97 files for an hk_motion on an H-Anim
 * skeleton (as motion.retarget makes it: its joints carry the HAnimJoint names). The caller
 * writes the rest of the file (the HAnimHumanoid with its joints) and decides where these go:
 *  - hk_anim_x3d_interpolators / hk_anim_vrml_interpolators: one TimeSensor, one
 *    OrientationInterpolator per joint with rotation channels (keys 0..1, axis-angle values),
 *    a PositionInterpolator for the root's translation, and the ROUTEs to the HAnimJoint nodes,
 *    named by DEF. Put them at the scene's top level, after the humanoid (ROUTEs need the DEFs).
 *  - hk_anim_x3d_hanim_motion: one HAnimMotion node (containerField 'motions'), to go inside
 *    the HAnimHumanoid element. Its `joints` and `channels` are plain strings as X_ITE reads
 *    them (the 4.0 schema, which types them MFString, rejects that), values in degrees and
 *    metres like BVH, the position channels driving the root's translation.
 * The root's translation channels are its displacement from its centre (HAnimJoint
 * translation). Functions return 0, or -1 on a write error or an unusable motion. */
#ifndef HK_ANIM_EXPORT_H
#define HK_ANIM_EXPORT_H

#include <hanimkit/hanimkit.h>

#include <stddef.h>
#include <stdio.h>

/* Writes the DEF name of joint j (an index into motion->joints) into buf. */
typedef void (*hk_anim_def_fn)(void *user, const hk_motion *m, uint32_t j, char *buf, size_t n);

typedef struct hk_anim_export_opts {
    const char *joint_prefix; /* DEF of joint j = prefix + name, when def_fn is NULL ("hanim_") */
    hk_anim_def_fn def_fn;
    void *def_user;
    const char *name;         /* prefix of the DEFs this writes, e.g. "Motion" */
    int loop;                 /* loop the clip */
    int indent;               /* spaces before every line */
} hk_anim_export_opts;

int hk_anim_x3d_interpolators(FILE *f, const hk_motion *m, const hk_anim_export_opts *o);
int hk_anim_x3d_hanim_motion(FILE *f, const hk_motion *m, const hk_anim_export_opts *o);
int hk_anim_vrml_interpolators(FILE *f, const hk_motion *m, const hk_anim_export_opts *o);

#endif
