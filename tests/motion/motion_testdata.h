/* Shared helpers of the motion tests: the Debian BVH files, an H-Anim LOA-1 skeleton with the
 * H-Anim 2.0 default joint centres (ISO/IEC 19774-1 table, copied here so a checkout without
 * ../shared has it) and the shared bodies' reference joints mapped into the H-Anim frame. */
#ifndef HK_MOTION_TESTDATA_H
#define HK_MOTION_TESTDATA_H

#include <hanimkit/hanimkit.h>

#include "hk_mesh_alloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The cores' motions in the tests: one malloc'd block each, released with free(). */
static const hkp_motion_alloc mo_alloc = {hkp_motion_new_malloc, NULL};

#define HK_BVH_DIR "/usr/share/assimp/models/BVH"

static inline const char *bvh_path(const char *name, char *buf, size_t n)
{
    snprintf(buf, n, "%s/%s", HK_BVH_DIR, name);
    return access(buf, R_OK) == 0 ? buf : NULL;
}

typedef struct loa1_def {
    const char *name, *parent;
    double c[3];
} loa1_def;

/* H-Anim 2.0 default centres (metres, +Y up, facing +Z). */
static const loa1_def hk_test_loa1[18] = {
    {"humanoid_root", NULL, {0, 0.8240, 0.0277}},
    {"sacroiliac", "humanoid_root", {0, 0.9149, 0.0016}},
    {"l_hip", "sacroiliac", {0.0961, 0.9124, -0.0001}},
    {"l_knee", "l_hip", {0.1040, 0.4867, 0.0308}},
    {"l_talocrural", "l_knee", {0.1101, 0.0656, -0.0736}},
    {"l_metatarsophalangeal_2", "l_talocrural", {0.1086, 0.0001, 0.0368}},
    {"r_hip", "sacroiliac", {-0.0950, 0.9171, 0.0029}},
    {"r_knee", "r_hip", {-0.0867, 0.4913, 0.0318}},
    {"r_talocrural", "r_knee", {-0.0801, 0.0712, -0.0766}},
    {"r_metatarsophalangeal_2", "r_talocrural", {-0.0801, 0.0000, 0.0368}},
    {"vl5", "sacroiliac", {0.0028, 1.0568, -0.0776}},
    {"skullbase", "vl5", {0.0044, 1.6209, 0.0236}},
    {"l_shoulder", "vl5", {0.2029, 1.4376, -0.0387}},
    {"l_elbow", "l_shoulder", {0.2014, 1.1357, -0.0682}},
    {"l_radiocarpal", "l_elbow", {0.1984, 0.8663, -0.0583}},
    {"r_shoulder", "vl5", {-0.1907, 1.4407, -0.0325}},
    {"r_elbow", "r_shoulder", {-0.1949, 1.1388, -0.0620}},
    {"r_radiocarpal", "r_elbow", {-0.1959, 0.8694, -0.0521}},
};

/* Fills joints[18] from the table above, or from centres[18][3] when not NULL. */
static inline void loa1_skeleton(hk_joint *joints, const double (*centres)[3])
{
    for (int i = 0; i < 18; i++) {
        memset(&joints[i], 0, sizeof joints[i]);
        snprintf(joints[i].name, sizeof joints[i].name, "%s", hk_test_loa1[i].name);
        joints[i].parent = -1;
        for (int k = 0; k < i; k++)
            if (hk_test_loa1[i].parent && !strcmp(hk_test_loa1[i].parent, hk_test_loa1[k].name))
                joints[i].parent = k;
        for (int k = 0; k < 3; k++)
            joints[i].center[k] = centres ? centres[i][k] : hk_test_loa1[i].c[k];
    }
}

/* The LOA-1 rows of bodies/<body>/reference_joints.tsv, scanner frame (Z up, facing -Y) mapped
 * to the H-Anim frame: (x, y, z) -> (x, z, -y), feet moved to y = 0 by the floor height.
 * Returns 0 when all 18 joints were found. */
static inline int loa1_from_reference(const char *path, double floor_z, hk_joint *joints)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    double c[18][3];
    int found = 0;
    char line[512];
    while (fgets(line, sizeof line, f)) {
        char name[64];
        double x, y, z;
        if (line[0] == '#' || sscanf(line, "%63s %lf %lf %lf", name, &x, &y, &z) != 4)
            continue;
        for (int i = 0; i < 18; i++)
            if (!strcmp(name, hk_test_loa1[i].name)) {
                c[i][0] = x;
                c[i][1] = z - floor_z;
                c[i][2] = -y;
                found |= 1 << i;
            }
    }
    fclose(f);
    if (found != (1 << 18) - 1)
        return -1;
    loa1_skeleton(joints, (const double (*)[3])c);
    return 0;
}

/* Forward kinematics written here, independent of hkp_motion_fk: world joint positions of frame
 * f (pos: 3 * joint_count). BVH convention: a joint sits at its parent's position plus the
 * parent's world rotation applied to offset + its position channels; its own rotation is the
 * product of its rotation channels in file order (degrees). */
static inline void test_fk(const hk_motion *m, uint32_t f, double *pos)
{
    double *rot = malloc(9 * sizeof(double) * m->joint_count);
    const double *row = m->frames + (size_t)f * m->channel_count;
    for (uint32_t j = 0; j < m->joint_count; j++) {
        const hk_motion_joint *jt = &m->joints[j];
        double t[3] = {jt->offset[0], jt->offset[1], jt->offset[2]};
        double L[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        for (uint32_t c = 0; c < jt->channel_count; c++) {
            double v = row[jt->first_channel + c];
            uint32_t ch = jt->channels[c];
            if (ch <= HK_CHANNEL_ZPOSITION) {
                t[ch] += v;
                continue;
            }
            double a = v * 3.14159265358979323846 / 180.0, cs = cos(a), sn = sin(a), R[9];
            int ax = (int)ch - HK_CHANNEL_XROTATION, u = (ax + 1) % 3, w = (ax + 2) % 3;
            for (int k = 0; k < 9; k++)
                R[k] = 0;
            R[4 * ax] = 1;
            R[3 * u + u] = cs;
            R[3 * u + w] = -sn;
            R[3 * w + u] = sn;
            R[3 * w + w] = cs;
            double P[9];
            for (int r = 0; r < 3; r++)
                for (int k = 0; k < 3; k++)
                    P[3 * r + k] = L[3 * r] * R[k] + L[3 * r + 1] * R[3 + k] + L[3 * r + 2] * R[6 + k];
            memcpy(L, P, sizeof L);
        }
        double *G = rot + 9 * j, *p = pos + 3 * j;
        if (jt->parent < 0) {
            memcpy(G, L, sizeof L);
            memcpy(p, t, sizeof t);
            continue;
        }
        const double *PG = rot + 9 * jt->parent, *pp = pos + 3 * jt->parent;
        for (int r = 0; r < 3; r++) {
            p[r] = pp[r] + PG[3 * r] * t[0] + PG[3 * r + 1] * t[1] + PG[3 * r + 2] * t[2];
            for (int k = 0; k < 3; k++)
                G[3 * r + k] = PG[3 * r] * L[k] + PG[3 * r + 1] * L[3 + k] + PG[3 * r + 2] * L[6 + k];
        }
    }
    free(rot);
}

/* The bones scored against the mocap: H-Anim (parent, child) and the CMU joints that carry
 * the same bone. */
#define TEST_N_BONES 11
static const char *const test_hanim_bones[TEST_N_BONES][2] = {
    {"l_hip", "l_knee"},           {"l_knee", "l_talocrural"},
    {"l_talocrural", "l_metatarsophalangeal_2"},
    {"r_hip", "r_knee"},           {"r_knee", "r_talocrural"},
    {"r_talocrural", "r_metatarsophalangeal_2"},
    {"l_shoulder", "l_elbow"},     {"l_elbow", "l_radiocarpal"},
    {"r_shoulder", "r_elbow"},     {"r_elbow", "r_radiocarpal"},
    {"vl5", "skullbase"},
};
static const char *const test_cmu_bones[TEST_N_BONES][2] = {
    {"LeftUpLeg", "LeftLeg"},   {"LeftLeg", "LeftFoot"},       {"LeftFoot", "LeftToeBase"},
    {"RightUpLeg", "RightLeg"}, {"RightLeg", "RightFoot"},     {"RightFoot", "RightToeBase"},
    {"LeftArm", "LeftForeArm"}, {"LeftForeArm", "LeftHand"},   {"RightArm", "RightForeArm"},
    {"RightForeArm", "RightHand"}, {"Spine", "Head"},
};

static inline int test_joint(const hk_motion *m, const char *name)
{
    for (uint32_t j = 0; j < m->joint_count; j++)
        if (!strcmp(m->joints[j].name, name))
            return (int)j;
    return -1;
}

/* Angle in degrees between each scored H-Anim bone of out and the same CMU bone of src, frame
 * for frame (out's frame f is src's frame first_src + f), both through test_fk; the CMU frame is
 * the H-Anim frame (+Y up, facing +Z). Mean and max over all bones and frames, per-bone means in
 * bone_mean (or NULL). Returns -1 when a joint is missing. */
static inline int test_bone_angles(const hk_motion *src, const hk_motion *out, uint32_t first_src,
                                   double *mean, double *max, double *bone_mean)
{
    int idx[TEST_N_BONES][4];
    for (int b = 0; b < TEST_N_BONES; b++) {
        idx[b][0] = test_joint(out, test_hanim_bones[b][0]);
        idx[b][1] = test_joint(out, test_hanim_bones[b][1]);
        idx[b][2] = test_joint(src, test_cmu_bones[b][0]);
        idx[b][3] = test_joint(src, test_cmu_bones[b][1]);
        for (int k = 0; k < 4; k++)
            if (idx[b][k] < 0)
                return -1;
        if (bone_mean)
            bone_mean[b] = 0;
    }
    if (first_src + out->frame_count > src->frame_count)
        return -1;
    double *ps = malloc(3 * sizeof(double) * src->joint_count);
    double *po = malloc(3 * sizeof(double) * out->joint_count);
    double sum = 0;
    *max = 0;
    for (uint32_t f = 0; f < out->frame_count; f++) {
        test_fk(src, first_src + f, ps);
        test_fk(out, f, po);
        for (int b = 0; b < TEST_N_BONES; b++) {
            double dh[3], dm[3], hh = 0, mm = 0, hm = 0;
            for (int k = 0; k < 3; k++) {
                dh[k] = po[3 * idx[b][1] + k] - po[3 * idx[b][0] + k];
                dm[k] = ps[3 * idx[b][3] + k] - ps[3 * idx[b][2] + k];
                hh += dh[k] * dh[k];
                mm += dm[k] * dm[k];
                hm += dh[k] * dm[k];
            }
            double c = hm / sqrt(hh * mm);
            double a = acos(c < -1 ? -1 : c > 1 ? 1 : c) * 180.0 / 3.14159265358979323846;
            sum += a;
            if (bone_mean)
                bone_mean[b] += a / out->frame_count;
            *max = a > *max ? a : *max;
        }
    }
    *mean = sum / (TEST_N_BONES * (double)out->frame_count);
    free(ps);
    free(po);
    return 0;
}

#endif
