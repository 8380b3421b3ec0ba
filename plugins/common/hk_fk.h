/* Forward kinematics of an hk_motion (BVH conventions, as three.js's BVHLoader), shared by the
 * motion plugin (retargeting, export) and the deform plugin (poses from motion frames). */
#ifndef HK_FK_H
#define HK_FK_H

#include <hanimkit/hanimkit.h>

#include <stdint.h>

/* Local rotation (quaternion w,x,y,z) and translation of joint j in frame f: translation is the
 * offset plus any position channels (as three.js and most players do). */
void hkp_motion_local(const hk_motion *m, uint32_t f, uint32_t j, double q[4], double t[3]);
/* World rotations (4 per joint), joint positions (3 per joint) and, when endpos is not NULL,
 * end-site positions (3 per joint, 0 where there is none) for frame f. f == UINT32_MAX means
 * the rest pose (all channels zero). Needs parents before children. */
void hkp_motion_fk(const hk_motion *m, uint32_t f, double *wq, double *pos, double *endpos);

#endif
