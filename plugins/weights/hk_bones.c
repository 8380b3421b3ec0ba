/* Bones from a skeleton, and the small helpers both weighting schemes share. */
#include "hk_wbind.h"

#include "hk_diag.h"
#include "hk_geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* How far the jaw bone runs from skullbase to the chin landmark (on the skin); 0.5 to 0.9 gave
 * the same agreement with the artist weights on the shared bodies. */
#define HK_JAW_FRACTION 0.7

void hkp_bones_free(hkp_bones *b)
{
    free(b->items);
    memset(b, 0, sizeof *b);
}

double hkp_bone_closest(const hkp_bone *b, const double p[3], double q[3])
{
    double ab[3], ap[3];
    hkp_v3_sub(ab, b->b, b->a);
    hkp_v3_sub(ap, p, b->a);
    double l2 = hkp_v3_dot(ab, ab), t = 0;
    if (l2 > 0) {
        t = hkp_v3_dot(ap, ab) / l2;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
    }
    hkp_v3_madd(q, b->a, ab, t);
    return hkp_v3_dist(q, p);
}

/* The CAESAR landmark at the end of a leaf joint's body part, for the joints that have one.
 * (CAESAR's "Digit II" is the index fingertip, not a toe: the toes have no tip landmark.) */
static const char *hkp_tip_landmark(const char *joint)
{
    static const char *const map[][2] = {
        {"l_radiocarpal", "Lt. Dactylion"},
        {"r_radiocarpal", "Rt. Dactylion"},
    };
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(map[i][0], joint))
            return map[i][1];
    return NULL;
}

/* The balls of the big (side 0) and the little toe (side 1), for the toe joints. */
static const char *hkp_toe_ball_landmark(const char *joint, int side)
{
    if (!strcmp(joint, "l_metatarsophalangeal_2"))
        return side ? "Lt. Metatarsal Phal. V" : "Lt. Metatarsal Phal. I";
    if (!strcmp(joint, "r_metatarsophalangeal_2"))
        return side ? "Rt. Metatarsal Phal. V" : "Rt. Metatarsal Phal. I";
    return NULL;
}

static int hkp_lm_find(const hk_landmarks *lm, const char *name, double out[3])
{
    for (uint32_t i = 0; lm && i < lm->count; i++)
        if ((lm->items[i].flags & HK_LANDMARK_PRESENT) && !strcmp(lm->items[i].name, name)) {
            hkp_v3_copy(out, lm->items[i].point);
            return 1;
        }
    return 0;
}

static int32_t hkp_joint_find(const hk_skeleton *sk, const char *name)
{
    for (uint32_t j = 0; j < sk->joint_count; j++)
        if (!strcmp(sk->joints[j].name, name))
            return (int32_t)j;
    return -1;
}

/* The joint whose skin a bone from parent to child is: the parent's, except the bones from
 * sacroiliac down to the hips, which run through the lower pelvis and the buttocks: H-Anim's
 * sacrum segment below the sacroiliac joint, humanoid_root's skin (as segment.planes and the
 * artist's rig have it; the sacroiliac bone up to vl5 is sacroiliac's). */
static uint32_t hkp_bone_owner(const hk_skeleton *sk, uint32_t parent, uint32_t child)
{
    const char *pn = sk->joints[parent].name, *cn = sk->joints[child].name;
    if (!strcmp(pn, "sacroiliac") && (!strcmp(cn, "l_hip") || !strcmp(cn, "r_hip"))) {
        int32_t root = hkp_joint_find(sk, "humanoid_root");
        if (root >= 0)
            return (uint32_t)root;
    }
    return parent;
}

/* How far the mesh reaches from c along dir: the farthest vertex along dir within 45 degrees of
 * the line (0 when none lies ahead). */
static double hkp_far_along(const double *P, uint32_t V, const double c[3], const double dir[3])
{
    double best = 0;
    for (uint32_t v = 0; v < V; v++) {
        double d[3];
        hkp_v3_sub(d, P + 3 * (size_t)v, c);
        double along = hkp_v3_dot(d, dir);
        if (along <= best)
            continue;
        double perp2 = hkp_v3_dot(d, d) - along * along;
        if (perp2 <= along * along)
            best = along;
    }
    return best;
}

int hkp_bones_build(const hk_skeleton *sk, const hk_landmarks *lm, const double *P, uint32_t V,
                   double tip_fraction, hkp_bones *out, hkp_diag *diag)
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
    out->items = calloc((size_t)J * 2 + 8, sizeof *out->items);
    if (!out->items)
        return -2;
    out->joint_count = J;
    uint32_t *children = calloc(J, sizeof *children);
    if (!children) {
        hkp_bones_free(out);
        return -2;
    }
    for (uint32_t j = 0; j < J; j++) {
        int p = sk->joints[j].parent;
        if (p < 0)
            continue;
        children[p]++;
        hkp_bone *b = &out->items[out->count++];
        hkp_v3_copy(b->a, sk->joints[p].center);
        hkp_v3_copy(b->b, sk->joints[j].center);
        b->joint = hkp_bone_owner(sk, (uint32_t)p, j);
    }
    for (uint32_t j = 0; j < J; j++) {
        if (children[j])
            continue;
        const double *c = sk->joints[j].center;
        double end[3];
        int have = 0;
        const char *ln = hkp_tip_landmark(sk->joints[j].name);
        if (ln)
            have = hkp_lm_find(lm, ln, end);
        int p = sk->joints[j].parent;
        double dir[3] = {0, 1, 0};
        if (p >= 0) {
            hkp_v3_sub(dir, c, sk->joints[p].center);
            if (hkp_v3_normalize(dir) == 0)
                hkp_v3_set(dir, 0, 1, 0);
        }
        if (!have) {
            double best = hkp_far_along(P, V, c, dir);
            hkp_v3_madd(end, c, dir, best);
            have = best > 0;
        }
        if (!have)
            continue; /* nothing beyond the joint: its parent's bone ends here anyway */
        hkp_bone *b = &out->items[out->count++];
        hkp_v3_copy(b->a, c);
        double d[3];
        hkp_v3_sub(d, end, c);
        hkp_v3_madd(b->b, c, d, tip_fraction);
        b->joint = j;
        b->tip = 1;
        /* The toes: one bone down the middle of the foot is hidden from the outer toes by the
         * middle ones, which left them the ankle's (the nearest bone they see). The balls of
         * the big and the little toe (CAESAR's Metatarsal Phal. I and V, on the skin) give two
         * more, parallel to the middle one, from 60 % of the way out to those landmarks (moved
         * forward to the toe joint's level). */
        for (int side = 0; side < 2; side++) {
            const char *ball = hkp_toe_ball_landmark(sk->joints[j].name, side);
            double lb[3], s0[3];
            if (!ball || !hkp_lm_find(lm, ball, lb))
                continue;
            hkp_v3_sub(d, lb, c);
            hkp_v3_madd(s0, c, d, 0.6);
            /* no further back than the toe joint: the ball of the foot is the ankle's */
            hkp_v3_sub(d, c, s0);
            double back = hkp_v3_dot(d, dir);
            if (back > 0)
                hkp_v3_madd(s0, s0, dir, back);
            double len = hkp_far_along(P, V, s0, dir);
            if (!(len > 0))
                continue;
            hkp_bone *t = &out->items[out->count++];
            hkp_v3_copy(t->a, s0);
            hkp_v3_madd(t->b, s0, dir, tip_fraction * len);
            t->joint = j;
            t->tip = 1;
        }
    }
    /* The jaw: the chin lies below skullbase, where the neck bone (vl5's) is nearer than the
     * head's; H-Anim's temporomandibular joints (LOA 2) hang from skullbase, so at LOA 1 the
     * jaw is skullbase's skin: a bone from skullbase towards the chin (Supramenton). */
    int32_t sb = hkp_joint_find(sk, "skullbase");
    double chin[3];
    if (sb >= 0 && !children[sb] && hkp_lm_find(lm, "Supramenton", chin)) {
        hkp_bone *b = &out->items[out->count++];
        const double *c = sk->joints[sb].center;
        double d[3];
        hkp_v3_copy(b->a, c);
        hkp_v3_sub(d, chin, c);
        hkp_v3_madd(b->b, c, d, HK_JAW_FRACTION);
        b->joint = (uint32_t)sb;
        b->tip = 1;
    }
    free(children);
    if (out->count == 0) {
        hkp_errf(diag, "the skeleton gives no bone (one joint and no mesh beyond it)");
        hkp_bones_free(out);
        return -1;
    }
    return 0;
}

void hkp_wbind_drop(double *W, uint32_t V, uint32_t J, double drop)
{
    for (uint32_t v = 0; v < V; v++) {
        double *w = W + (size_t)v * J;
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
            w[j] /= s;
    }
}

int hkp_wbind_check_mesh(const double *P, uint32_t V, const uint32_t *T, uint32_t TC,
                        double lo[3], double hi[3], hkp_diag *diag)
{
    if (V == 0 || TC == 0) {
        hkp_errf(diag, "the mesh has no %s", V ? "triangles" : "vertices");
        return -1;
    }
    for (size_t i = 0; i < 3 * (size_t)TC; i++)
        if (T[i] >= V) {
            hkp_errf(diag, "triangle %zu has a vertex index >= %u", i / 3, V);
            return -1;
        }
    hkp_v3_set(lo, INFINITY, INFINITY, INFINITY);
    hkp_v3_set(hi, -INFINITY, -INFINITY, -INFINITY);
    for (uint32_t v = 0; v < V; v++)
        for (int k = 0; k < 3; k++) {
            double x = P[3 * (size_t)v + k];
            if (!isfinite(x)) {
                hkp_errf(diag, "vertex %u has a non-finite coordinate", v);
                return -1;
            }
            lo[k] = fmin(lo[k], x);
            hi[k] = fmax(hi[k], x);
        }
    double ext = fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
    if (!(ext > 0) || !isfinite(ext)) {
        hkp_errf(diag, "the mesh has no extent (all vertices at one point, or non-finite)");
        return -1;
    }
    return 0;
}
