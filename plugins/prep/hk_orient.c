/* orient.landmarks core: mesh units from the landmarks, and the H-Anim frame from the landmarks
 * alone (never from the file's axes). */
#include "hk_prep.h"
#include "hk_diag.h"

#include "hk_geom.h"
#include "hk_lmaxes.h"
#include "hk_spatial.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const hkp_ankle_pairs[] = {"Lateral Malleolus", "Medial Malleolus"};

static int hkp_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median distance (metres) of the present landmarks to the nearest mesh vertex if the mesh is
 * in units of mesh_scale metres. */
static double hkp_median_distance(const hkp_lmset *s, const hkp_point_index *ix, double mesh_scale,
                                 double *buf)
{
    uint32_t n = 0;
    for (uint32_t i = 0; i < s->count; i++) {
        if (!(s->lm[i].flags & HK_LANDMARK_PRESENT))
            continue;
        double q[3], d;
        hkp_v3_scale(q, s->lm[i].point, s->scale / mesh_scale);
        hkp_point_index_nearest(ix, q, INFINITY, &d);
        buf[n++] = d * mesh_scale;
    }
    if (n == 0)
        return INFINITY;
    qsort(buf, n, sizeof *buf, hkp_cmp_double);
    return (n % 2) ? buf[n / 2] : 0.5 * (buf[n / 2 - 1] + buf[n / 2]);
}

static void hkp_bbox_diag(const double *p, uint32_t n, double scale, double *diag)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], p[3 * (size_t)i + (uint32_t)k]);
            hi[k] = fmax(hi[k], p[3 * (size_t)i + (uint32_t)k]);
        }
    double d[3];
    hkp_v3_sub(d, hi, lo);
    *diag = n ? hkp_v3_len(d) * scale : 0;
}

static void hkp_make_transform(double m[16], const double R[9], double s, const double t[3])
{
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++)
            m[4 * r + c] = s * R[3 * r + c];
        m[4 * r + 3] = t[r];
    }
    m[12] = m[13] = m[14] = 0;
    m[15] = 1;
}

hk_status hkp_orient_compute(const hk_landmark *lm, uint32_t count, const double *pos,
                            uint32_t nv, const hkp_orient_params *p, hkp_orient_result *r,
                            hkp_diag *diag)
{
    memset(r, 0, sizeof *r);
    r->alt_median_distance = NAN;
    hkp_lmset s = {lm, count, p->landmark_to_m > 0 ? p->landmark_to_m : 0.001};
    r->landmark_scale = s.scale;
    uint32_t present = 0;
    for (uint32_t i = 0; i < count; i++)
        if (lm[i].flags & HK_LANDMARK_PRESENT) {
            for (int k = 0; k < 3; k++)
                if (!isfinite(lm[i].point[k])) {
                    hkp_errf(diag, "landmark %u (%s): coordinate %d is not finite",
                                  i, lm[i].name, k);
                    return HK_ERR_INPUT;
                }
            present++;
        }
    for (size_t i = 0; i < 3 * (size_t)nv; i++)
        if (!isfinite(pos[i])) {
            hkp_errf(diag, "vertex %zu: coordinate %zu is not finite", i / 3, i % 3);
            return HK_ERR_INPUT;
        }
    if (present < 4 || nv == 0) {
        hkp_errf(diag, "orient needs landmarks and a mesh: %u landmarks present, %u vertices",
                      present, nv);
        return HK_ERR_INPUT;
    }
    if (hkp_cancel_now(p->cancel))
        return HK_ERR_CANCELLED;

    /* ---- units: the scale that puts the landmarks onto the mesh ---- */
    if (p->units == HK_UNITS_AUTO) {
        hkp_point_index *ix = hkp_point_index_build(pos, nv);
        double *buf = malloc(((size_t)count + 1) * sizeof *buf);
        if (!ix || !buf) {
            hkp_point_index_free(ix);
            free(buf);
            hkp_errf(diag, "out of memory indexing %u vertices", nv);
            return HK_ERR_NOMEM;
        }
        double dm = hkp_median_distance(&s, ix, 1.0, buf);
        double dmm = hkp_median_distance(&s, ix, 0.001, buf);
        hkp_point_index_free(ix);
        free(buf);
        int mm;
        if (fmin(dm, dmm) < 0.05) {
            mm = dmm < dm;
        } else {
            /* landmarks far from the surface either way: compare the sizes instead */
            double dl, dmesh;
            double *lp = malloc(((size_t)count * 3 + 1) * sizeof *lp);
            if (!lp)
                return HK_ERR_NOMEM;
            uint32_t n = 0;
            for (uint32_t i = 0; i < count; i++)
                if (lm[i].flags & HK_LANDMARK_PRESENT)
                    memcpy(lp + 3 * (size_t)n++, lm[i].point, 3 * sizeof(double));
            hkp_bbox_diag(lp, n, s.scale, &dl);
            hkp_bbox_diag(pos, nv, 1.0, &dmesh);
            free(lp);
            mm = fabs(log(dmesh * 0.001 / dl)) < fabs(log(dmesh / dl));
        }
        r->mesh_units_mm = mm;
        r->median_landmark_distance = mm ? dmm : dm;
        r->alt_median_distance = mm ? dm : dmm;
    } else {
        r->mesh_units_mm = p->units == HK_UNITS_MM;
        /* the caller checks mesh and landmarks agree whatever the units */
        hkp_point_index *ix = hkp_point_index_build(pos, nv);
        double *buf = malloc(((size_t)count + 1) * sizeof *buf);
        if (!ix || !buf) {
            hkp_point_index_free(ix);
            free(buf);
            hkp_errf(diag, "out of memory indexing %u vertices", nv);
            return HK_ERR_NOMEM;
        }
        r->median_landmark_distance = hkp_median_distance(&s, ix, r->mesh_units_mm ? 0.001 : 1.0, buf);
        r->alt_median_distance = NAN;
        hkp_point_index_free(ix);
        free(buf);
    }
    /* the vertex index above is most of the work on a dense scan */
    if (hkp_cancel_now(p->cancel))
        return HK_ERR_CANCELLED;
    r->mesh_scale = r->mesh_units_mm ? 0.001 : 1.0;

    /* ---- the axes: up feet to head, left from the Lt./Rt. pairs, front = left x up ---- */
    hkp_lm_axes ax;
    hk_status st = hkp_lm_axes_compute(&s, &ax, diag);
    if (st != HK_OK)
        return st;
    r->up_points = ax.up_points;
    r->left_pairs = ax.left_pairs;
    r->tilt_deg = ax.tilt_deg;
    r->front_votes = ax.front_votes;
    r->front_votes_agree = ax.front_votes_agree;
    if (r->front_votes && 2 * r->front_votes_agree < r->front_votes) {
        hkp_errf(diag, "the landmarks are mirrored: with Lt. on +X and up +Y, %u of %u front/back "
                      "pairs (Sellion/Nuchale, Suprasternale/Cervicale, ...) put the front on -Z; "
                      "check the Lt./Rt. labels or a left-handed scanner frame",
                      r->front_votes - r->front_votes_agree, r->front_votes);
        return HK_ERR_INPUT;
    }
    const double *up = ax.rotation + 3, *foot = ax.foot;
    double *R = r->rotation;
    memcpy(R, ax.rotation, sizeof ax.rotation);

    /* ---- origin: ankles' midpoint horizontally, floor vertically ---- */
    double ank[3], c[3];
    if (!hkp_lm_centre(&s, NULL, 0, hkp_ankle_pairs, 2, ank))
        hkp_v3_copy(ank, foot);
    hkp_m3_mul_v3(c, R, ank);
    double foot_min = INFINITY;
    for (size_t i = 0; i < HKP_LM_FOOT_PAIRS; i++) {
        double a[3], b[3];
        if (hkp_lm_pair(&s, hkp_lm_foot_pairs[i], a, b))
            foot_min = fmin(foot_min, fmin(hkp_v3_dot(up, a), hkp_v3_dot(up, b)));
    }
    if (!isfinite(foot_min))
        foot_min = hkp_v3_dot(up, foot);
    double floor_y = foot_min;
    if (p->floor == HK_FLOOR_MESH) {
        /* lowest vertex around the feet; far-away or far-below junk (platform, debris) does not
         * count */
        double best = INFINITY;
        for (uint32_t i = 0; i < nv; i++) {
            if ((i & 65535) == 65535 && hkp_cancel_now(p->cancel))
                return HK_ERR_CANCELLED;
            double q[3], y;
            hkp_v3_scale(q, pos + 3 * (size_t)i, r->mesh_scale);
            hkp_m3_mul_v3(q, R, q);
            y = q[1];
            double dx = q[0] - c[0], dz = q[2] - c[2];
            if (y >= foot_min - 0.10 && y < best && dx * dx + dz * dz <= 0.6 * 0.6)
                best = y;
        }
        if (isfinite(best))
            floor_y = best;
    }
    double t[3] = {-c[0], -floor_y, -c[2]};
    hkp_make_transform(r->mesh_transform, R, r->mesh_scale, t);
    hkp_make_transform(r->landmark_transform, R, r->landmark_scale, t);
    return HK_OK;
}

void hkp_orient_apply_points(const double m[16], double *pts, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++)
        hkp_m4_mul_point(pts + 3 * (size_t)i, m, pts + 3 * (size_t)i);
}

void hkp_orient_apply_normals(const double rot[9], float *nrm, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++) {
        double v[3] = {nrm[3 * (size_t)i], nrm[3 * (size_t)i + 1], nrm[3 * (size_t)i + 2]};
        hkp_m3_mul_v3(v, rot, v);
        for (int k = 0; k < 3; k++)
            nrm[3 * (size_t)i + (uint32_t)k] = (float)v[k];
    }
}
