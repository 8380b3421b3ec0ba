/* Bones from a skeleton, and the small helpers both weighting schemes share. */
#include "hk_wbind.h"

#include "hk_diag.h"
#include "hk_geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void hk_bones_free(hk_bones *b)
{
    free(b->items);
    memset(b, 0, sizeof *b);
}

double hk_bone_closest(const hk_bone *b, const double p[3], double q[3])
{
    double ab[3], ap[3];
    hk_v3_sub(ab, b->b, b->a);
    hk_v3_sub(ap, p, b->a);
    double l2 = hk_v3_dot(ab, ab), t = 0;
    if (l2 > 0) {
        t = hk_v3_dot(ap, ab) / l2;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
    }
    hk_v3_madd(q, b->a, ab, t);
    return hk_v3_dist(q, p);
}

/* The CAESAR landmark at the end of a leaf joint's body part, for the joints that have one. */
static const char *hk_tip_landmark(const char *joint)
{
    static const char *const map[][2] = {
        {"l_radiocarpal", "Lt. Dactylion"},           {"r_radiocarpal", "Rt. Dactylion"},
        {"l_metatarsophalangeal_2", "Lt. Digit II"}, {"r_metatarsophalangeal_2", "Rt. Digit II"},
    };
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(map[i][0], joint))
            return map[i][1];
    return NULL;
}

int hk_bones_build(const hk_skeleton *sk, const hk_landmarks *lm, const double *P, uint32_t V,
                   double tip_fraction, hk_bones *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    uint32_t J = sk->joint_count;
    if (J == 0) {
        hkp_errf(diag, "the skeleton has no joints");
        return -1;
    }
    for (uint32_t j = 0; j < J; j++)
        if (sk->joints[j].parent >= (int32_t)j || sk->joints[j].parent < -1) {
            hkp_errf(diag, "joint %u '%s': parent %d is not an earlier joint", j,
                    sk->joints[j].name, sk->joints[j].parent);
            return -1;
        }
    out->items = calloc((size_t)J * 2 + 1, sizeof *out->items);
    if (!out->items)
        return -2;
    out->joint_count = J;
    uint32_t *children = calloc(J, sizeof *children);
    if (!children) {
        hk_bones_free(out);
        return -2;
    }
    for (uint32_t j = 0; j < J; j++) {
        int p = sk->joints[j].parent;
        if (p < 0)
            continue;
        children[p]++;
        hk_bone *b = &out->items[out->count++];
        hk_v3_copy(b->a, sk->joints[p].center);
        hk_v3_copy(b->b, sk->joints[j].center);
        b->joint = (uint32_t)p;
    }
    for (uint32_t j = 0; j < J; j++) {
        if (children[j])
            continue;
        const double *c = sk->joints[j].center;
        double end[3];
        int have = 0;
        const char *ln = hk_tip_landmark(sk->joints[j].name);
        for (uint32_t i = 0; ln && lm && i < lm->count && !have; i++)
            if ((lm->items[i].flags & HK_LANDMARK_PRESENT) && !strcmp(lm->items[i].name, ln)) {
                hk_v3_copy(end, lm->items[i].point);
                have = 1;
            }
        int p = sk->joints[j].parent;
        double dir[3] = {0, 1, 0};
        if (p >= 0) {
            hk_v3_sub(dir, c, sk->joints[p].center);
            if (hk_v3_normalize(dir) == 0)
                hk_v3_set(dir, 0, 1, 0);
        }
        if (!have) {
            /* the farthest vertex along the bone's direction within 45 degrees of its line */
            double best = 0;
            for (uint32_t v = 0; v < V; v++) {
                double d[3];
                hk_v3_sub(d, P + 3 * (size_t)v, c);
                double along = hk_v3_dot(d, dir);
                if (along <= best)
                    continue;
                double perp2 = hk_v3_dot(d, d) - along * along;
                if (perp2 <= along * along)
                    best = along;
            }
            hk_v3_madd(end, c, dir, best);
            have = best > 0;
        }
        if (!have)
            continue; /* nothing beyond the joint: its parent's bone ends here anyway */
        hk_bone *b = &out->items[out->count++];
        hk_v3_copy(b->a, c);
        double d[3];
        hk_v3_sub(d, end, c);
        hk_v3_madd(b->b, c, d, tip_fraction);
        b->joint = j;
        b->tip = 1;
    }
    free(children);
    if (out->count == 0) {
        hkp_errf(diag, "the skeleton gives no bone (one joint and no mesh beyond it)");
        hk_bones_free(out);
        return -1;
    }
    return 0;
}

void hk_wbind_drop(float *W, uint32_t V, uint32_t J, double drop)
{
    for (uint32_t v = 0; v < V; v++) {
        float *w = W + (size_t)v * J;
        double s = 0;
        uint32_t best = 0;
        for (uint32_t j = 1; j < J; j++)
            if (w[j] > w[best])
                best = j;
        for (uint32_t j = 0; j < J; j++) {
            if (!(w[j] >= drop))
                w[j] = 0;
            s += w[j];
        }
        if (!(s > 0)) {
            memset(w, 0, J * sizeof *w);
            w[best] = 1;
            continue;
        }
        for (uint32_t j = 0; j < J; j++)
            w[j] = (float)(w[j] / s);
    }
}
