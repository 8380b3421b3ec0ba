/* Retargeting a mocap motion onto an H-Anim skeleton by bone directions.
 *
 * World rotations G of the H-Anim joints are solved per frame so that each H-Anim bone points
 * where the corresponding mocap bone points, whatever the two rest poses are:
 *  - limb joints (one mapped target below them): G = swing(T h0 -> b) T, T = D S, where D is the
 *    mocap bone's world rotation relative to its zero pose (which keeps the mocap's twist), S the
 *    constant swing from the H-Anim rest bone h0 to the mocap rest bone, and the final swing
 *    corrects for unmapped mocap joints bending in between;
 *  - central joints with a left/right pair below them (pelvis, chest): a two-vector frame fit,
 *    the primary (spine) direction exactly and the left-right line for the twist;
 *  - leaves (hands, toes, head): D times the parent's rest alignment, so they keep the mocap's
 *    relative rotation.
 * Everything mocap is first rotated into the H-Anim frame (+Y up, facing +Z, left +X), found
 * from the rest pose, and the root's path is scaled by the ratio of the leg lengths. */
#include "hk_motion.h"

#include <hk_quat.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MODE_UNMAPPED, MODE_LEAF, MODE_SWING, MODE_TRIAD };

typedef struct rt_joint {
    int mode;
    int mocap;       /* mapped mocap joint or -1 */
    int target;      /* SWING: H-Anim target joint; TRIAD: primary target (or -1: mid of pair) */
    int left, right; /* TRIAD pair */
    int twist;       /* SWING: mocap joint whose rotation carries the twist */
    double h0[3];    /* SWING: H-Anim rest bone */
    double S[4];     /* SWING: rest swing; LEAF: rest alignment */
    double Bh[9];    /* TRIAD: H-Anim rest basis (columns) */
} rt_joint;

static double v3len(const double a[3]) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
static void v3sub(double r[3], const double a[3], const double b[3])
{
    for (int k = 0; k < 3; k++)
        r[k] = a[k] - b[k];
}

static int side_of(const char *name)
{
    if (!strncmp(name, "l_", 2))
        return 1;
    if (!strncmp(name, "r_", 2))
        return 2;
    return 0;
}

/* Orthonormal basis (columns e1 e2 e3) from a primary and a secondary direction; -1 when
 * degenerate. */
static int basis(double B[9], const double a[3], const double s[3])
{
    double la = v3len(a);
    if (la < 1e-12)
        return -1;
    double e1[3] = {a[0] / la, a[1] / la, a[2] / la};
    double d = e1[0] * s[0] + e1[1] * s[1] + e1[2] * s[2];
    double e2[3] = {s[0] - d * e1[0], s[1] - d * e1[1], s[2] - d * e1[2]};
    double l2 = v3len(e2);
    if (l2 < 1e-9 * (v3len(s) + 1e-300) || l2 < 1e-12)
        return -1;
    for (int k = 0; k < 3; k++)
        e2[k] /= l2;
    double e3[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0]};
    for (int r = 0; r < 3; r++) {
        B[3 * r + 0] = e1[r];
        B[3 * r + 1] = e2[r];
        B[3 * r + 2] = e3[r];
    }
    return 0;
}

/* q = rotation taking basis Bh to basis Bm: Bm Bh^T. */
static void basis_rot(double q[4], const double Bm[9], const double Bh[9])
{
    double m[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            m[3 * r + c] = Bm[3 * r + 0] * Bh[3 * c + 0] + Bm[3 * r + 1] * Bh[3 * c + 1] +
                           Bm[3 * r + 2] * Bh[3 * c + 2];
    hkp_quat_from_m3(q, m);
}

/* The nearest signed axis of v: 0..5 = +X -X +Y -Y +Z -Z. */
static int snap_axis(const double v[3])
{
    int best = 0;
    double bv = -1;
    for (int k = 0; k < 3; k++) {
        double a = fabs(v[k]);
        if (a > bv) {
            bv = a;
            best = 2 * k + (v[k] < 0);
        }
    }
    return best;
}

static void axis_vec(double r[3], int a)
{
    r[0] = r[1] = r[2] = 0;
    r[a / 2] = (a & 1) ? -1 : 1;
}

static int is_ancestor(const hk_motion *m, int anc, int j)
{
    while (j >= 0) {
        if (j == anc)
            return 1;
        j = m->joints[j].parent;
    }
    return 0;
}

/* First mapped joints below j (depth first, index order) per side class. */
static void find_targets(const hk_joint *joints, uint32_t nj, const int *mi, uint32_t j, int *tc,
                         int *tl, int *tr, int *tany)
{
    for (uint32_t c = j + 1; c < nj; c++) {
        if (joints[c].parent != (int32_t)j)
            continue;
        if (mi[c] >= 0) {
            int s = side_of(joints[c].name);
            int *slot = s == 1 ? tl : s == 2 ? tr : tc;
            if (*slot < 0)
                *slot = (int)c;
            if (*tany < 0)
                *tany = (int)c;
        } else {
            find_targets(joints, nj, mi, c, tc, tl, tr, tany);
        }
    }
}

typedef struct rt_frame {
    double *wq, *pos;  /* mocap FK, mocap frame */
    double *D, *P;     /* in the H-Anim frame: world rotation, position (mocap units) */
} rt_frame;

static void frame_to_hanim(const hk_motion *src, uint32_t f, const double qF[4],
                           const double Fm[9], rt_frame *w)
{
    hkp_motion_fk(src, f, w->wq, w->pos, NULL);
    double qFi[4];
    hkp_quat_conj(qFi, qF);
    for (uint32_t j = 0; j < src->joint_count; j++) {
        double t[4];
        hkp_quat_mul(t, qF, w->wq + 4 * j);
        hkp_quat_mul(w->D + 4 * j, t, qFi);
        const double *p = w->pos + 3 * j;
        for (int r = 0; r < 3; r++)
            w->P[3 * j + r] = Fm[3 * r] * p[0] + Fm[3 * r + 1] * p[1] + Fm[3 * r + 2] * p[2];
    }
}

/* World rotations G (4 per H-Anim joint) for one mocap frame (already in the H-Anim frame). */
static void solve_frame(const hk_joint *joints, uint32_t nj, const rt_joint *rj,
                        const rt_frame *w, double *G)
{
    for (uint32_t j = 0; j < nj; j++) {
        const rt_joint *R = &rj[j];
        double *g = G + 4 * j;
        int par = joints[j].parent;
        switch (R->mode) {
        case MODE_UNMAPPED:
            if (par < 0)
                hkp_quat_identity(g);
            else
                memcpy(g, G + 4 * par, 4 * sizeof *g);
            break;
        case MODE_LEAF:
            hkp_quat_mul(g, w->D + 4 * R->mocap, R->S);
            break;
        case MODE_SWING: {
            double T[4], d[3], b[3], s[4];
            hkp_quat_mul(T, w->D + 4 * R->twist, R->S);
            hkp_quat_rotate(d, T, R->h0);
            v3sub(b, w->P + 3 * rj[R->target].mocap, w->P + 3 * R->mocap);
            hkp_quat_from_to(s, d, b);
            hkp_quat_mul(g, s, T);
            hkp_quat_normalize(g);
            break;
        }
        case MODE_TRIAD: {
            double a[3], sd[3], Bm[9];
            const double *pl = w->P + 3 * rj[R->left].mocap, *pr = w->P + 3 * rj[R->right].mocap;
            const double *pj = w->P + 3 * R->mocap;
            v3sub(sd, pl, pr);
            if (R->target >= 0) {
                v3sub(a, w->P + 3 * rj[R->target].mocap, pj);
            } else {
                for (int k = 0; k < 3; k++)
                    a[k] = 0.5 * (pl[k] + pr[k]) - pj[k];
            }
            if (basis(Bm, a, sd) == 0)
                basis_rot(g, Bm, R->Bh);
            else /* degenerate in this frame: the mocap joint's own rotation */
                memcpy(g, w->D + 4 * R->mocap, 4 * sizeof *g);
            break;
        }
        }
    }
}

static int set_err(hkp_diag *diag, const char *msg)
{
    hkp_errf(diag, "%s", msg);
    return -1;
}

hk_status hkp_retarget(const hk_motion *src, const hk_joint *joints, uint32_t nj, const hkp_map *map,
                      const hkp_retarget_params *p, const hkp_motion_alloc *alloc,
                      hk_motion **out_motion, hkp_retarget_info *info, hkp_diag *diag)
{
    *out_motion = NULL;
    memset(info, 0, sizeof *info);
    if (nj == 0 || nj > 256 || joints[0].parent != -1)
        return set_err(diag, "the skeleton needs 1 to 256 joints with the root first");
    for (uint32_t j = 1; j < nj; j++)
        if (joints[j].parent < 0 || joints[j].parent >= (int32_t)j) {
            hkp_errf(diag, "skeleton joint %u ('%s'): parent %d must come before it", j,
                     joints[j].name, joints[j].parent);
            return HK_ERR_INPUT;
        }
    if (src->frame_count == 0 || src->joint_count == 0)
        return set_err(diag, "the motion has no frames");
    int64_t first = p->first_frame, last = p->last_frame < 0 ? (int64_t)src->frame_count - 1
                                                             : p->last_frame;
    if (first < 0 || first >= (int64_t)src->frame_count || last < first ||
        last >= (int64_t)src->frame_count) {
        hkp_errf(diag, "frame range %lld..%lld: the motion has frames 0..%u",
                 (long long)first, (long long)last, src->frame_count - 1);
        return HK_ERR_INPUT;
    }
    if (!(p->time_scale > 0) || !(p->fps >= 0))
        return set_err(diag, "time_scale must be > 0 and fps >= 0");

    int mi[256];
    for (uint32_t j = 0; j < nj; j++) {
        mi[j] = hkp_map_find(map, src, joints[j].name);
        info->map_index[j] = mi[j];
        info->mapped += mi[j] >= 0;
    }
    if (mi[0] < 0) {
        hkp_errf(diag, "joint table '%s' names no mocap joint for the root '%s'", map->name,
                 joints[0].name);
        return HK_ERR_INPUT;
    }

    uint32_t nm = src->joint_count;
    double *buf = malloc((size_t)nm * 14 * sizeof *buf + (size_t)nj * 8 * sizeof *buf);
    rt_joint *rj = calloc(nj, sizeof *rj);
    if (!buf || !rj) {
        free(buf);
        free(rj);
        return set_err(diag, "out of memory");
    }
    rt_frame w = {buf, buf + 4 * (size_t)nm, buf + 7 * (size_t)nm, buf + 11 * (size_t)nm};
    double *G = buf + 14 * (size_t)nm, *HP = G + 4 * (size_t)nj;
    int rc = -1;
    double *lq = NULL, *rootp = NULL;

    /* ---- the mocap frame -> H-Anim frame, from the rest pose ---- */
    hkp_motion_fk(src, UINT32_MAX, w.wq, w.pos, NULL);
    const char *lr_pairs[2][2] = {{"l_hip", "r_hip"}, {"l_shoulder", "r_shoulder"}};
    const char *ups[] = {"skullbase", "vc7", "vt1", "vt10", "vl5", "sacroiliac"};
    int left_axis = 0, up_axis = 2; /* +X, +Y (BVH's usual) */
    for (int k = 0; k < 2; k++) {
        int a = -1, b = -1;
        for (uint32_t j = 0; j < nj; j++) {
            if (!strcmp(joints[j].name, lr_pairs[k][0]))
                a = mi[j];
            if (!strcmp(joints[j].name, lr_pairs[k][1]))
                b = mi[j];
        }
        double d[3];
        if (a >= 0 && b >= 0) {
            v3sub(d, w.pos + 3 * a, w.pos + 3 * b);
            if (v3len(d) > 0) {
                left_axis = snap_axis(d);
                break;
            }
        }
    }
    for (size_t k = 0; k < sizeof ups / sizeof ups[0]; k++) {
        int a = -1;
        for (uint32_t j = 0; j < nj; j++)
            if (!strcmp(joints[j].name, ups[k]))
                a = mi[j];
        double d[3];
        if (a >= 0) {
            v3sub(d, w.pos + 3 * a, w.pos + 3 * mi[0]);
            if (v3len(d) > 0) {
                up_axis = snap_axis(d);
                break;
            }
        }
    }
    if (left_axis / 2 == up_axis / 2) {
        hkp_errf(diag, "the mocap rest pose has its left-right and up directions on the same "
                 "axis; check the joint table '%s'", map->name);
        goto done;
    }
    double Fm[9], qF[4];
    {
        double l[3], u[3], f[3];
        axis_vec(l, left_axis);
        axis_vec(u, up_axis);
        f[0] = l[1] * u[2] - l[2] * u[1];
        f[1] = l[2] * u[0] - l[0] * u[2];
        f[2] = l[0] * u[1] - l[1] * u[0];
        for (int k = 0; k < 3; k++) {
            Fm[k] = l[k];
            Fm[3 + k] = u[k];
            Fm[6 + k] = f[k];
        }
        hkp_quat_from_m3(qF, Fm);
        memcpy(info->frame, Fm, sizeof Fm);
    }
    frame_to_hanim(src, UINT32_MAX, qF, Fm, &w);

    /* ---- per-joint solving modes and rest alignment ---- */
    double size = 0;
    for (uint32_t j = 1; j < nj; j++) {
        double d[3];
        v3sub(d, joints[j].center, joints[joints[j].parent].center);
        size += v3len(d);
    }
    double eps = 1e-6 * (size > 0 ? size : 1);
    for (uint32_t j = 0; j < nj; j++) {
        rt_joint *R = &rj[j];
        R->mocap = mi[j];
        R->target = R->left = R->right = -1;
        hkp_quat_identity(R->S);
        if (mi[j] < 0) {
            R->mode = MODE_UNMAPPED;
            continue;
        }
        int tc = -1, tl = -1, tr = -1, tany = -1;
        find_targets(joints, nj, mi, j, &tc, &tl, &tr, &tany);
        if (side_of(joints[j].name) == 0 && tl >= 0 && tr >= 0) {
            double a[3], s[3];
            v3sub(s, joints[tl].center, joints[tr].center);
            if (tc >= 0)
                v3sub(a, joints[tc].center, joints[j].center);
            else
                for (int k = 0; k < 3; k++)
                    a[k] = 0.5 * (joints[tl].center[k] + joints[tr].center[k]) - joints[j].center[k];
            if (v3len(a) > eps && basis(R->Bh, a, s) == 0) {
                R->mode = MODE_TRIAD;
                R->target = tc;
                R->left = tl;
                R->right = tr;
                continue;
            }
        }
        int t = side_of(joints[j].name) == 0 && tc >= 0 ? tc : tany;
        if (t >= 0) {
            double b0[3];
            v3sub(R->h0, joints[t].center, joints[j].center);
            v3sub(b0, w.P + 3 * mi[t], w.P + 3 * mi[j]);
            if (v3len(R->h0) > eps && v3len(b0) > 1e-9 * (v3len(w.P + 3 * mi[t]) + 1)) {
                R->mode = MODE_SWING;
                R->target = t;
                R->twist = mi[j];
                if (is_ancestor(src, mi[j], mi[t]) && src->joints[mi[t]].parent >= 0)
                    R->twist = src->joints[mi[t]].parent;
                /* D at rest is the identity, so S is the rest swing itself */
                hkp_quat_from_to(R->S, R->h0, b0);
                continue;
            }
        }
        R->mode = MODE_LEAF;
    }
    /* Leaves keep their parent's rest alignment: solve the rest pose in order. */
    for (uint32_t j = 0; j < nj; j++) {
        if (rj[j].mode == MODE_LEAF) {
            if (joints[j].parent >= 0)
                memcpy(rj[j].S, G + 4 * joints[j].parent, sizeof rj[j].S);
        }
        solve_frame(joints, j + 1, rj, &w, G);
    }

    /* ---- scale: leg length (hip -> knee -> ankle) ---- */
    {
        const char *legs[2][3] = {{"l_hip", "l_knee", "l_talocrural"},
                                  {"r_hip", "r_knee", "r_talocrural"}};
        double lh = 0, lm = 0;
        for (int s = 0; s < 2; s++) {
            int h[3] = {-1, -1, -1};
            for (uint32_t j = 0; j < nj; j++)
                for (int k = 0; k < 3; k++)
                    if (!strcmp(joints[j].name, legs[s][k]))
                        h[k] = (int)j;
            if (h[0] < 0 || h[1] < 0 || h[2] < 0 || mi[h[0]] < 0 || mi[h[1]] < 0 || mi[h[2]] < 0)
                continue;
            for (int k = 0; k < 2; k++) {
                double d[3];
                v3sub(d, joints[h[k + 1]].center, joints[h[k]].center);
                lh += v3len(d);
                v3sub(d, w.P + 3 * mi[h[k + 1]], w.P + 3 * mi[h[k]]);
                lm += v3len(d);
            }
        }
        if (!(lm > 0) || !(lh > 0)) {
            hkp_errf(diag, "cannot scale the root path: joint table '%s' maps no complete leg "
                     "(hip, knee, ankle) present in both skeletons", map->name);
            goto done;
        }
        info->scale = lh / lm;
    }

    /* ---- every frame in range: local rotations and the root path ---- */
    uint32_t ns = (uint32_t)(last - first + 1);
    lq = malloc((size_t)ns * nj * 4 * sizeof *lq);
    rootp = malloc((size_t)ns * 3 * sizeof *rootp);
    if (!lq || !rootp) {
        set_err(diag, "out of memory");
        goto done;
    }
    double rest_min = INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (uint32_t j = 0; j < nj; j++) {
        ymin = fmin(ymin, joints[j].center[1]);
        ymax = fmax(ymax, joints[j].center[1]);
    }
    double foot_level = ymin + 0.25 * (ymax - ymin);
    rest_min = ymin;
    double anim_min = INFINITY;
    for (uint32_t s = 0; s < ns; s++) {
        if ((s & 255) == 255 && hkp_cancel_now(p->cancel)) {
            rc = HK_CORE_CANCELLED;
            goto done;
        }
        frame_to_hanim(src, (uint32_t)(first + s), qF, Fm, &w);
        solve_frame(joints, nj, rj, &w, G);
        for (uint32_t j = 0; j < nj; j++) {
            double *l = lq + ((size_t)s * nj + j) * 4;
            int par = joints[j].parent;
            if (par < 0) {
                memcpy(l, G, 4 * sizeof *l);
                for (int k = 0; k < 3; k++)
                    HP[k] = info->scale * w.P[3 * mi[0] + k];
                memcpy(rootp + 3 * (size_t)s, HP, 3 * sizeof *HP);
            } else {
                double ci[4], d[3], r[3];
                hkp_quat_conj(ci, G + 4 * par);
                hkp_quat_mul(l, ci, G + 4 * j);
                hkp_quat_normalize(l);
                v3sub(d, joints[j].center, joints[par].center);
                hkp_quat_rotate(r, G + 4 * par, d);
                for (int k = 0; k < 3; k++)
                    HP[3 * j + k] = HP[3 * par + k] + r[k];
                if (joints[j].center[1] <= foot_level)
                    anim_min = fmin(anim_min, HP[3 * j + 1]);
            }
        }
    }
    /* Ground: the lowest foot joint over the clip reaches its rest height. */
    double shift[3] = {0, 0, 0};
    if (isfinite(anim_min))
        shift[1] = rest_min - anim_min;
    if (!p->root_xz_absolute) {
        shift[0] = joints[0].center[0] - rootp[0];
        shift[2] = joints[0].center[2] - rootp[2];
    }
    info->ground_shift = shift[1];

    /* ---- resample and write the channels ---- */
    double ft_src = src->frame_time * p->time_scale;
    double ft_out = p->fps > 0 ? 1.0 / p->fps : ft_src;
    double dur = (ns - 1) * ft_src;
    double nof = floor(dur / ft_out + 1e-6) + 1;
    uint32_t nc = 3 + 3 * nj;
    if (!(nof >= 1) || nof * nc > 5e7) {
        hkp_errf(diag, "resampling %.3f s at %g fps gives %.0f frames: too many", dur,
                 1.0 / ft_out, nof);
        goto done;
    }
    uint32_t no = (uint32_t)nof;
    /* nothing fails after this: a host motion cannot be given back */
    hk_motion *out = alloc->motion_new(alloc->user, nj, nc, no);
    if (!out) {
        set_err(diag, "out of memory");
        goto done;
    }
    out->frame_time = ft_out;
    static const unsigned zxy[3] = {2, 0, 1};
    for (uint32_t j = 0, col = 0; j < nj; j++) {
        hk_motion_joint *J = &out->joints[j];
        snprintf(J->name, sizeof J->name, "%s", joints[j].name);
        J->parent = joints[j].parent;
        J->first_channel = col;
        if (j == 0) {
            memcpy(J->offset, joints[0].center, sizeof J->offset);
            J->channel_count = 6;
            uint32_t ch[6] = {HK_CHANNEL_XPOSITION, HK_CHANNEL_YPOSITION, HK_CHANNEL_ZPOSITION,
                              HK_CHANNEL_ZROTATION, HK_CHANNEL_XROTATION, HK_CHANNEL_YROTATION};
            memcpy(J->channels, ch, sizeof ch);
        } else {
            v3sub(J->offset, joints[j].center, joints[J->parent].center);
            J->channel_count = 3;
            J->channels[0] = HK_CHANNEL_ZROTATION;
            J->channels[1] = HK_CHANNEL_XROTATION;
            J->channels[2] = HK_CHANNEL_YROTATION;
        }
        col += J->channel_count;
    }
    for (uint32_t k = 0; k < no; k++) {
        double u = k * ft_out / ft_src;
        uint32_t i = (uint32_t)floor(u);
        double fr = u - i;
        if (i >= ns - 1) {
            i = ns - 1;
            fr = 0;
        }
        uint32_t i1 = i + 1 < ns ? i + 1 : i;
        double *row = out->frames + (size_t)k * nc;
        const double *prev = k ? row - nc : NULL;
        for (int c = 0; c < 3; c++)
            row[c] = (1 - fr) * rootp[3 * i + c] + fr * rootp[3 * i1 + c] + shift[c] -
                     joints[0].center[c];
        for (uint32_t j = 0; j < nj; j++) {
            double q[4], e[3];
            hkp_quat_slerp(q, lq + ((size_t)i * nj + j) * 4, lq + ((size_t)i1 * nj + j) * 4, fr);
            hkp_quat_to_euler_deg(e, zxy, q);
            uint32_t c0 = out->joints[j].first_channel + (j == 0 ? 3 : 0);
            for (int c = 0; c < 3; c++) {
                if (prev) /* keep each angle continuous across frames */
                    e[c] += 360.0 * round((prev[c0 + c] - e[c]) / 360.0);
                row[c0 + c] = e[c];
            }
        }
    }
    info->frames_in = ns;
    info->frames_out = no;
    *out_motion = out;
    rc = 0;
done:
    free(lq);
    free(rootp);
    free(buf);
    free(rj);
    return hkp_status_of(rc, HK_ERR_INPUT);
}

int hkp_retarget_bone_angles(const hk_motion *src, const hk_motion *out,
                            const hkp_retarget_info *info, int64_t first, double *mean_deg,
                            double *max_deg, uint32_t *bone_count)
{
    *mean_deg = *max_deg = 0;
    *bone_count = 0;
    uint32_t nj = out->joint_count;
    if (nj > 256 || first < 0 || (uint64_t)first + out->frame_count > src->frame_count)
        return -1;
    size_t need = 7 * (size_t)src->joint_count + 7 * (size_t)nj;
    double *b = malloc(need * sizeof *b);
    if (!b)
        return -1;
    double *mq = b, *mp = mq + 4 * (size_t)src->joint_count, *hq = mp + 3 * (size_t)src->joint_count;
    double *hp = hq + 4 * (size_t)nj;
    double sum = 0;
    size_t count = 0;
    for (uint32_t f = 0; f < out->frame_count; f++) {
        hkp_motion_fk(src, (uint32_t)(first + f), mq, mp, NULL);
        hkp_motion_fk(out, f, hq, hp, NULL);
        uint32_t bones = 0;
        for (uint32_t c = 1; c < nj; c++) {
            int j = out->joints[c].parent;
            int mc = info->map_index[c], mj = info->map_index[j];
            if (mc < 0 || mj < 0 || (side_of(out->joints[j].name) == 0 &&
                                     side_of(out->joints[c].name) != 0))
                continue;
            double dm[3], dh[3], d[3];
            v3sub(d, mp + 3 * mc, mp + 3 * mj);
            for (int r = 0; r < 3; r++)
                dm[r] = info->frame[3 * r] * d[0] + info->frame[3 * r + 1] * d[1] +
                        info->frame[3 * r + 2] * d[2];
            v3sub(dh, hp + 3 * c, hp + 3 * j);
            double lm = v3len(dm), lh = v3len(dh);
            if (lm <= 0 || lh <= 0)
                continue;
            double cs = (dm[0] * dh[0] + dm[1] * dh[1] + dm[2] * dh[2]) / (lm * lh);
            double a = acos(cs > 1 ? 1 : cs < -1 ? -1 : cs) * (180.0 / 3.14159265358979323846);
            sum += a;
            count++;
            if (a > *max_deg)
                *max_deg = a;
            bones++;
        }
        *bone_count = bones;
    }
    free(b);
    *mean_deg = count ? sum / (double)count : 0;
    return 0;
}
