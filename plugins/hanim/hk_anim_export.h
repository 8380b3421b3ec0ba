/* The animation of the humanoid model as per-joint tracks, and its X3D 4.0 (XML encoding) and
 * VRML97 writers. hkp_anim_build samples an hk_motion on an H-Anim skeleton (as motion.retarget
 * makes it: its joints carry the HAnimJoint names) into one track per motion joint: the local
 * rotation per frame as a unit quaternion, and for joints with position channels the
 * displacement from the rest centre (HAnimJoint translation). Every exporter (X3D, VRML, glTF)
 * reads the tracks; only HAnimMotion writes the raw BVH channels.
 * The writers put out only the animation; the caller writes the humanoid and decides where:
 *  - hkp_anim_x3d_interpolators / hkp_anim_vrml_interpolators: one TimeSensor, one
 *    OrientationInterpolator per joint with rotation channels (keys 0..1, axis-angle values),
 *    a PositionInterpolator for the root's translation, and the ROUTEs to the HAnimJoint nodes,
 *    named by DEF. Put them at the scene's top level, after the humanoid (ROUTEs need the DEFs).
 *  - hkp_anim_x3d_hanim_motion: one HAnimMotion node (containerField 'motions'), to go inside
 *    the HAnimHumanoid element. Its `joints` and `channels` are plain strings as X_ITE reads
 *    them (the 4.0 schema, which types them MFString, rejects that), values in degrees and
 *    metres like BVH, the position channels driving the root's translation.
 * Functions return 0, or -1 on a write error or an unusable motion. */
#ifndef HK_ANIM_EXPORT_H
#define HK_ANIM_EXPORT_H

#include <hanimkit/hanimkit.h>

#include <stddef.h>
#include <stdio.h>

typedef struct hkp_anim_track {
    const char *name;    /* the motion joint's name (an H-Anim 2.0 joint) */
    int joint;           /* index in the model's joints, -1 until the model resolves it */
    double *rotation;    /* 4 * frame_count, {w, x, y, z} unit; NULL without rotation channels */
    double *translation; /* 3 * frame_count, metres; NULL without position channels */
} hkp_anim_track;

typedef struct hkp_anim {
    uint32_t frame_count;
    double frame_time;   /* seconds */
    double duration;     /* (frames - 1) * frame_time; one frame_time for a single frame */
    uint32_t track_count;
    hkp_anim_track *tracks; /* in the motion's joint order */
    const hk_motion *motion; /* the source (HAnimMotion writes its raw channels) */
} hkp_anim;

/* Returns 0, or -1 for an unusable motion (no joints/frames, bad channels) or no memory. */
int hkp_anim_build(hkp_anim *a, const hk_motion *m);
void hkp_anim_free(hkp_anim *a);

/* Writes the DEF name of the joint named `joint` into buf. */
typedef void (*hkp_anim_def_fn)(void *user, const char *joint, char *buf, size_t n);

typedef struct hkp_anim_export_opts {
    const char *joint_prefix; /* DEF of a joint = prefix + name, when def_fn is NULL ("hanim_") */
    hkp_anim_def_fn def_fn;
    void *def_user;
    const char *name;         /* prefix of the DEFs this writes, e.g. "Motion" */
    int loop;                 /* loop the clip */
    int indent;               /* spaces before every line */
} hkp_anim_export_opts;

int hkp_anim_x3d_interpolators(FILE *f, const hkp_anim *a, const hkp_anim_export_opts *o);
int hkp_anim_x3d_hanim_motion(FILE *f, const hk_motion *m, const hkp_anim_export_opts *o);
int hkp_anim_vrml_interpolators(FILE *f, const hkp_anim *a, const hkp_anim_export_opts *o);

#endif
