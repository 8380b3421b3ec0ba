/* Shared helpers of the motion tests: the Debian BVH files, an H-Anim LOA-1 skeleton with the
 * H-Anim 2.0 default joint centres (ISO/IEC 19774-1 table, copied here so a checkout without
 * ../shared has it) and the shared bodies' reference joints mapped into the H-Anim frame. */
#ifndef HK_MOTION_TESTDATA_H
#define HK_MOTION_TESTDATA_H

#include <hanimkit/hanimkit.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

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

#endif
