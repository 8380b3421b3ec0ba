/* The body's axes from its CAESAR landmarks (see hk_lmaxes.h). */
#include "hk_lmaxes.h"

#include "hk_caesar.h"
#include "hk_geom.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int hkp_lm(const hkp_lmset *s, const char *name, double out[3])
{
    for (uint32_t i = 0; i < s->count; i++)
        if ((s->lm[i].flags & HK_LANDMARK_PRESENT) && strcmp(s->lm[i].name, name) == 0) {
            hkp_v3_scale(out, s->lm[i].point, s->scale);
            return 1;
        }
    return 0;
}

int hkp_lm_pair(const hkp_lmset *s, const char *base, double lt[3], double rt[3])
{
    char a[HK_NAME_MAX], b[HK_NAME_MAX];
    snprintf(a, sizeof a, "Lt. %s", base);
    snprintf(b, sizeof b, "Rt. %s", base);
    return hkp_lm(s, a, lt) && hkp_lm(s, b, rt);
}

/* A one-sided pair would pull the centre sideways, so it is left out. */
uint32_t hkp_lm_centre(const hkp_lmset *s, const char *const *mid, size_t nmid,
                       const char *const *pairs, size_t npairs, double c[3])
{
    uint32_t n = 0;
    double p[3], q[3];
    hkp_v3_set(c, 0, 0, 0);
    for (size_t i = 0; i < nmid; i++)
        if (hkp_lm(s, mid[i], p)) {
            hkp_v3_add(c, c, p);
            n++;
        }
    for (size_t i = 0; i < npairs; i++)
        if (hkp_lm_pair(s, pairs[i], p, q)) {
            hkp_v3_madd(c, c, p, 0.5);
            hkp_v3_madd(c, c, q, 0.5);
            n++;
        }
    if (n)
        hkp_v3_scale(c, c, 1.0 / n);
    return n;
}

static const char *const hkp_head_mid[] = {"Sellion", "Supramenton", "Nuchale"};
static const char *const hkp_head_pairs[] = {"Infraorbitale", "Tragion", "Gonion"};
static const char *const hkp_neck_mid[] = {"Cervicale", "Suprasternale"};
static const char *const hkp_neck_pairs[] = {"Acromion", "Clavicale"};
const char *const hkp_lm_foot_pairs[HKP_LM_FOOT_PAIRS] = {
    "Lateral Malleolus", "Medial Malleolus", "Sphyrion", "Metatarsal Phal. I",
    "Metatarsal Phal. V", "Calcaneous, Post."};
static const char *const hkp_knee_pairs[] = {"Femoral Lateral Epicn", "Femoral Medial Epicn",
                                            "Knee Crease"};
/* front, back: on the same body level, the first lies in front of the second */
static const char *const hkp_front_votes[][2] = {
    {"Sellion", "Nuchale"},           {"Supramenton", "Nuchale"},
    {"Suprasternale", "Cervicale"},   {"Substernale", "10th Rib Midspine"},
    {"Lt. ASIS", "Lt. PSIS"},         {"Rt. ASIS", "Rt. PSIS"},
    {"Lt. Axilla, Ant.", "Lt. Axilla, Post."}, {"Rt. Axilla, Ant.", "Rt. Axilla, Post."},
    {"Lt. Metatarsal Phal. I", "Lt. Calcaneous, Post."},
    {"Rt. Metatarsal Phal. I", "Rt. Calcaneous, Post."},
};

hk_status hkp_lm_axes_compute(const hkp_lmset *s, hkp_lm_axes *r, hkp_diag *diag)
{
    memset(r, 0, sizeof *r);
    /* ---- up: feet to head ---- */
    double *head = r->head, *foot = r->foot;
    uint32_t nh = hkp_lm_centre(s, hkp_head_mid, 3, hkp_head_pairs, 3, head);
    if (!nh)
        nh = hkp_lm_centre(s, hkp_neck_mid, 2, hkp_neck_pairs, 2, head);
    uint32_t nf = hkp_lm_centre(s, NULL, 0, hkp_lm_foot_pairs, HKP_LM_FOOT_PAIRS, foot);
    if (!nf)
        nf = hkp_lm_centre(s, NULL, 0, hkp_knee_pairs, 3, foot);
    if (!nh || !nf)
        return hkp_fail(diag, HK_ERR_INPUT,
                        "cannot find the up axis: need a head or neck landmark (Sellion, "
                        "Nuchale, Tragion pair, Cervicale, ...) and a complete Lt./Rt. foot or "
                        "knee pair (malleoli, Calcaneous, Metatarsal, femoral epicondyles); "
                        "found %u head and %u foot points",
                        nh, nf);
    r->up_points = nh + nf;
    double up[3];
    hkp_v3_sub(up, head, foot);
    if (hkp_v3_normalize(up) < 0.3)
        return hkp_fail(diag, HK_ERR_INPUT,
                        "head and feet landmarks are only %.3f m apart: not a standing body in "
                        "%s landmark units",
                        hkp_v3_dist(head, foot), s->scale == 0.001 ? "mm" : "the given");

    /* ---- left: every complete Lt./Rt. pair, each with equal weight ---- */
    double left[3] = {0, 0, 0};
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++) {
        const char *nm = hkp_caesar_landmark_names[i];
        double a[3], b[3], d[3];
        if (strncmp(nm, "Lt. ", 4) != 0 || !hkp_lm_pair(s, nm + 4, a, b))
            continue;
        hkp_v3_sub(d, a, b);
        if (hkp_v3_normalize(d) == 0)
            continue;
        hkp_v3_add(left, left, d);
        r->left_pairs++;
    }
    double raw = hkp_v3_len(left);
    if (r->left_pairs == 0 || raw < 1e-9)
        return hkp_fail(diag, HK_ERR_INPUT,
                        "cannot find the left axis: no complete Lt./Rt. landmark pair is "
                        "present");
    double along = hkp_v3_dot(left, up);
    r->tilt_deg = asin(fmin(1.0, fabs(along) / raw)) * 57.29577951308232;
    hkp_v3_madd(left, left, up, -along);
    if (hkp_v3_normalize(left) < 1e-6 * raw)
        return hkp_fail(diag, HK_ERR_INPUT,
                        "the Lt./Rt. landmark pairs run along the body's up axis");
    double front[3];
    hkp_v3_cross(front, left, up);

    /* ---- front: only a consistency check, the axis itself is left x up ---- */
    for (size_t i = 0; i < sizeof hkp_front_votes / sizeof hkp_front_votes[0]; i++) {
        double a[3], b[3], d[3];
        if (!hkp_lm(s, hkp_front_votes[i][0], a) || !hkp_lm(s, hkp_front_votes[i][1], b))
            continue;
        hkp_v3_sub(d, a, b);
        r->front_votes++;
        r->front_votes_agree += hkp_v3_dot(d, front) > 0;
    }
    for (int k = 0; k < 3; k++) {
        r->rotation[k] = left[k];
        r->rotation[3 + k] = up[k];
        r->rotation[6 + k] = front[k];
    }
    return HK_OK;
}
