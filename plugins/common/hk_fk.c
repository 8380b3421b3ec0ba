/* Forward kinematics of an hk_motion, in the conventions of three.js's BVHLoader: rotation
 * channels multiply in file order, translation = offset + position channels. */
#include "hk_fk.h"

#include "hk_quat.h"
#include <string.h>

void hkp_motion_local(const hk_motion *m, uint32_t f, uint32_t j, double q[4], double t[3])
{
    const hk_motion_joint *J = &m->joints[j];
    hkp_quat_identity(q);
    memcpy(t, J->offset, sizeof J->offset);
    if (f == UINT32_MAX || f >= m->frame_count)
        return;
    const double *row = m->frames + (size_t)f * m->channel_count + J->first_channel;
    for (uint32_t c = 0; c < J->channel_count; c++) {
        uint32_t ch = J->channels[c];
        if (ch <= HK_CHANNEL_ZPOSITION) {
            t[ch] += row[c];
        } else {
            unsigned axis = ch - HK_CHANNEL_XROTATION;
            double deg[3] = {row[c], 0, 0}, r[4];
            unsigned axes[3] = {axis, (axis + 1) % 3, (axis + 2) % 3};
            hkp_quat_from_euler_deg(r, axes, deg);
            hkp_quat_mul(q, q, r);
        }
    }
}

void hkp_motion_fk(const hk_motion *m, uint32_t f, double *wq, double *pos, double *endpos)
{
    for (uint32_t j = 0; j < m->joint_count; j++) {
        const hk_motion_joint *J = &m->joints[j];
        double q[4], t[3];
        hkp_motion_local(m, f, j, q, t);
        if (J->parent < 0) {
            memcpy(wq + 4 * j, q, sizeof q);
            memcpy(pos + 3 * j, t, sizeof t);
        } else {
            const double *pq = wq + 4 * (size_t)J->parent, *pp = pos + 3 * (size_t)J->parent;
            double r[3];
            hkp_quat_mul(wq + 4 * j, pq, q);
            hkp_quat_rotate(r, pq, t);
            for (int k = 0; k < 3; k++)
                pos[3 * j + k] = pp[k] + r[k];
        }
        if (endpos) {
            double r[3] = {0, 0, 0};
            if (J->has_end)
                hkp_quat_rotate(r, wq + 4 * j, J->end_offset);
            for (int k = 0; k < 3; k++)
                endpos[3 * j + k] = J->has_end ? pos[3 * j + k] + r[k] : 0;
        }
    }
}
