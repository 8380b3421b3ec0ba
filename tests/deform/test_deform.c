/* Deformers and deformation metrics against analytic answers (plugins/deform, plugins/metrics/
 * hk_deform_metrics.c, plugins/common/hk_tritri.c, hk_cotan.c): a closed cylinder of radius r
 * along z with two bones (joint 0 at the bottom, joint 1 half way up). ½/½ weights in a band
 * around joint 1 are a uniform linear map under LBS ((I + R) / 2, determinant cos²(θ/2)) and a
 * rigid half rotation under DQS, so the local volume ratio and the candy-wrapper index have
 * closed forms. Also: triangle-triangle hand cases, the test-pose count and the anatomical
 * axes on a hand-made LOA 1 skeleton, frame transforms, Dirichlet energy of a linear ramp. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_cotan.h"
#include "hk_deform.h"
#include "hk_deform_metrics.h"
#include "hk_deform_ref.h"
#include "hk_fk.h"
#include "hk_quat.h"
#include "hk_tritri.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* ---- triangle-triangle hand cases -------------------------------------------------------- */

static int tt(const double t[18])
{
    int a = hkp_tri_tri_intersect(t, t + 3, t + 6, t + 9, t + 12, t + 15);
    int b = hkp_tri_tri_intersect(t + 9, t + 12, t + 15, t, t + 3, t + 6);
    assert_int_equal(a, b); /* symmetric */
    return a;
}

static void test_tritri(void **state)
{
    (void)state;
    /* a vertical triangle piercing a horizontal one */
    const double pierce[18] = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, -1, 0.5, 0.5, 1, 1.5, 0.5, 0};
    assert_int_equal(tt(pierce), 1);
    /* the same one moved beyond the hypotenuse: planes cross, triangles do not */
    const double miss[18] = {0, 0, 0, 2, 0, 0, 0, 2, 0, 1.6, 1.6, -1, 1.6, 1.6, 1, 2.6, 1.6, 0};
    assert_int_equal(tt(miss), 0);
    /* parallel planes */
    const double par[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.1, 1, 0, 0.1, 0, 1, 0.1};
    assert_int_equal(tt(par), 0);
    /* all of one triangle on one side of the other's plane */
    const double side[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 0.1, 0.4, 0.2, 0.5, 0.2, 0.4, 1};
    assert_int_equal(tt(side), 0);
    /* touching: a vertex of one on the other's interior */
    const double touch[18] = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 0, 0.5, 0.5, 1, 1.5, 0.5, 1};
    assert_int_equal(tt(touch), 1);
    /* coplanar overlapping, coplanar disjoint, coplanar one inside the other */
    const double cop[18] = {0, 0, 0, 2, 0, 0, 0, 2, 0, 1, 1, 0, -1, 1, 0, 1, -1, 0};
    assert_int_equal(tt(cop), 1);
    const double copd[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 2, 0, 3, 2, 0, 2, 3, 0};
    assert_int_equal(tt(copd), 0);
    const double copin[18] = {0, 0, 0, 4, 0, 0, 0, 4, 0, 0.5, 0.5, 0, 1, 0.5, 0, 0.5, 1, 0};
    assert_int_equal(tt(copin), 1);
    /* an edge through the interior, the two triangles in crossing planes (X shape) */
    const double xs[18] = {-1, 0, -1, 1, 0, -1, 0, 0, 1, 0, -1, -1, 0, 1, -1, 0, 0, 1};
    assert_int_equal(tt(xs), 1);
    /* nearly touching: 1e-6 apart */
    const double near[18] = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 1e-6, 0.5, 0.5, 1, 1.5, 0.5, 1};
    assert_int_equal(tt(near), 0);
}

/* ---- the cylinder ------------------------------------------------------------------------ */

typedef struct cyl {
    uint32_t nv, nt, nu, rings;
    double *pos;
    uint32_t *tri;
    double r, len;
} cyl;

/* rings along z in [0, len] every dz, nu around, a centre vertex closing each end */
static cyl cyl_make(double r, double len, uint32_t nu, uint32_t rings)
{
    cyl c = {0};
    c.r = r;
    c.len = len;
    c.nu = nu;
    c.rings = rings;
    c.nv = nu * rings + 2;
    c.nt = 2 * nu * (rings - 1) + 2 * nu;
    c.pos = malloc(3 * (size_t)c.nv * sizeof *c.pos);
    c.tri = malloc(3 * (size_t)c.nt * sizeof *c.tri);
    for (uint32_t k = 0; k < rings; k++)
        for (uint32_t i = 0; i < nu; i++) {
            double a = 2 * PI * i / nu, *p = c.pos + 3 * (size_t)(k * nu + i);
            p[0] = r * cos(a);
            p[1] = r * sin(a);
            p[2] = len * k / (rings - 1);
        }
    uint32_t bot = nu * rings, top = bot + 1;
    double *p = c.pos + 3 * (size_t)bot;
    p[0] = p[1] = p[2] = 0;
    p[3] = p[4] = 0;
    p[5] = len;
    uint32_t *t = c.tri;
    for (uint32_t k = 0; k + 1 < rings; k++)
        for (uint32_t i = 0; i < nu; i++) {
            uint32_t a = k * nu + i, b = k * nu + (i + 1) % nu, cc = a + nu, d = b + nu;
            /* counter-clockwise seen from outside (radially outward normal) */
            *t++ = a, *t++ = b, *t++ = d;
            *t++ = a, *t++ = d, *t++ = cc;
        }
    for (uint32_t i = 0; i < nu; i++) {
        *t++ = bot, *t++ = (i + 1) % nu, *t++ = i;
        uint32_t o = (rings - 1) * nu;
        *t++ = top, *t++ = o + i, *t++ = o + (i + 1) % nu;
    }
    return c;
}

static void cyl_free(cyl *c)
{
    free(c->pos);
    free(c->tri);
}

/* CSR weights for two joints from w1 per vertex (w0 = 1 - w1). */
typedef struct wbuf {
    hk_weights w;
    uint32_t off[3];
    uint32_t *vi;
    float *wt;
} wbuf;

static void weights_from(wbuf *b, const cyl *c, double (*w1)(double z, void *u), void *u)
{
    b->vi = malloc(2 * (size_t)c->nv * sizeof *b->vi);
    b->wt = malloc(2 * (size_t)c->nv * sizeof *b->wt);
    uint32_t n = 0;
    b->off[0] = 0;
    for (int j = 0; j < 2; j++) {
        for (uint32_t v = 0; v < c->nv; v++) {
            double x = w1(c->pos[3 * (size_t)v + 2], u), w = j ? x : 1 - x;
            if (w > 0) {
                b->vi[n] = v;
                b->wt[n++] = (float)w;
            }
        }
        b->off[j + 1] = n;
    }
    b->w = (hk_weights){sizeof(hk_weights), 2, c->nv, n, b->off, b->vi, b->wt};
}

static void wbuf_free(wbuf *b)
{
    free(b->vi);
    free(b->wt);
}

typedef struct band {
    double center, half; /* ½/½ for |z - center| <= half, rigid outside */
    int ramp;            /* instead: linear from center - half (0) to center + half (1) */
} band;

static double band_w1(double z, void *u)
{
    const band *b = u;
    if (b->ramp && b->half == 0)
        return z >= b->center ? 1 : 0;
    if (b->ramp) {
        double t = (z - (b->center - b->half)) / (2 * b->half);
        return t <= 0 ? 0 : (t >= 1 ? 1 : t);
    }
    if (fabs(z - b->center) <= b->half + 1e-9)
        return 0.5;
    return z > b->center ? 1 : 0;
}

static const hk_joint two_joints[2] = {
    {"root", -1, 0, {0, 0, 0}},
    {"joint1", 0, 0, {0, 0, 4}},
};

/* Poses joint 1 by `deg` about axis, deforms with LBS or DQS, measures. */
static hkp_pose_result pose_and_measure(const cyl *c, const hk_weights *w, uint32_t kind,
                                        const double axis[3], double deg, int dqs, double *out_pos,
                                        hkp_deform_result *res_out)
{
    hk_pose p = {.kind = kind, .joint = 1, .angle = deg};
    memcpy(p.axis, axis, sizeof p.axis);
    double M[32];
    hkp_pose_transforms(two_joints, 2, &p, M);
    hkp_vweights vw;
    assert_int_equal(hkp_vweights_build(w, &vw), 0);
    double *pos = out_pos ? out_pos : malloc(3 * (size_t)c->nv * sizeof *pos);
    if (dqs)
        assert_int_equal(hkp_skin_dqs(c->pos, &vw, M, 2, pos), 0);
    else
        hkp_skin_lbs(c->pos, &vw, M, pos);
    hkp_vweights_free(&vw);
    hkp_pose_info info = {kind, 1, {axis[0], axis[1], axis[2]}};
    hkp_deform_input in = {c->pos, c->nv, c->tri, c->nt, two_joints, 2, w, 1, &info, M, pos, 1,
                           NULL, NULL};
    hkp_deform_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_deform_compute(&in, &r, &err), 0);
    hkp_pose_result pr = r.poses[0];
    if (res_out)
        *res_out = r;
    else
        hkp_deform_result_free(&r);
    if (!out_pos)
        free(pos);
    return pr;
}

/* The fixture of the arm tests: the 8-long cylinder (64 x 161) with linear weights in a band of
 * half-width 0.5 about z = 4. A test may refill wb; the teardown frees what it holds. */
typedef struct armfix {
    cyl c;
    wbuf wb;
} armfix;

static int arm_setup(void **state)
{
    armfix *f = calloc(1, sizeof *f);
    if (!f)
        return -1;
    f->c = cyl_make(1, 8, 64, 161);
    band b = {4, 0.5, 0};
    weights_from(&f->wb, &f->c, band_w1, &b);
    *state = f;
    return 0;
}

static int arm_teardown(void **state)
{
    armfix *f = *state;
    wbuf_free(&f->wb);
    cyl_free(&f->c);
    free(f);
    return 0;
}

static void test_rest(void **state)
{
    armfix *f = *state;
    const double z[3] = {0, 0, 1};
    for (int dqs = 0; dqs < 2; dqs++) {
        hkp_deform_result all;
        hkp_pose_result r = pose_and_measure(&f->c, &f->wb.w, HK_POSE_REST, z, 0, dqs, NULL, &all);
        assert_true(fabs(r.volume_ratio - 1) < 1e-12);
        assert_true(fabs(r.local_volume_ratio - 1) < 1e-12);
        assert_int_equal(r.self_intersections, 0);
        assert_int_equal(r.inverted_faces, 0);
        /* closed polygonal cylinder: volume = nu/2 sin(2 pi/nu) r^2 len */
        double v = 64 / 2.0 * sin(2 * PI / 64) * 8;
        assert_true(fabs(all.rest_volume - v) < 1e-9 * v);
        /* joint 1's region: the rings within half the bone (2) of (0, 0, 4), i.e. with
         * r^2 + (z - 4)^2 <= 4; capped, the polygonal prism between the first and last */
        uint32_t rings = 0;
        double z0 = INFINITY, z1 = -INFINITY;
        for (uint32_t k = 0; k < f->c.rings; k++) {
            double zk = f->c.len * k / (f->c.rings - 1);
            if (1 + (zk - 4) * (zk - 4) <= 4) {
                rings++;
                z0 = fmin(z0, zk);
                z1 = fmax(z1, zk);
            }
        }
        assert_int_equal(rings, 69);
        assert_int_equal(all.joint_region[1], 64 * rings);
        double vr = 64 / 2.0 * sin(2 * PI / 64) * (z1 - z0);
        assert_true(fabs(all.joint_region_volume[1] - vr) < 1e-9 * vr);
        hkp_deform_result_free(&all);
    }
}

static void test_twist_candy_wrapper(void **state)
{
    armfix *f = *state;
    const double z[3] = {0, 0, 1};
    hkp_pose_result lbs = pose_and_measure(&f->c, &f->wb.w, HK_POSE_TWIST, z, 180, 0, NULL, NULL);
    hkp_pose_result dqs = pose_and_measure(&f->c, &f->wb.w, HK_POSE_TWIST, z, 180, 1, NULL, NULL);
    print_message("twist 180: candy-wrapper LBS %.4f DQS %.4f\n", lbs.candy_wrapper,
                  dqs.candy_wrapper);
    assert_true(lbs.candy_wrapper <= 0.05);
    assert_true(dqs.candy_wrapper >= 0.95);
    /* calibration: LBS gives |cos(theta/2)| for the ½/½ slices */
    for (int deg = 30; deg <= 150; deg += 30) {
        hkp_pose_result r = pose_and_measure(&f->c, &f->wb.w, HK_POSE_TWIST, z, deg, 0, NULL, NULL);
        assert_true(fabs(r.candy_wrapper - fabs(cos(deg * PI / 360))) < 1e-9);
        r = pose_and_measure(&f->c, &f->wb.w, HK_POSE_TWIST, z, deg, 1, NULL, NULL);
        assert_true(fabs(r.candy_wrapper - 1) < 1e-9);
    }
}

static void test_bend_volume(void **state)
{
    armfix *f = *state;
    const double x[3] = {1, 0, 0};
    hkp_pose_result lbs = pose_and_measure(&f->c, &f->wb.w, HK_POSE_BEND, x, 90, 0, NULL, NULL);
    hkp_pose_result dqs = pose_and_measure(&f->c, &f->wb.w, HK_POSE_BEND, x, 90, 1, NULL, NULL);
    print_message("bend 90: local volume LBS %.4f DQS %.4f, global LBS %.4f DQS %.4f\n",
                  lbs.local_volume_ratio, dqs.local_volume_ratio, lbs.volume_ratio,
                  dqs.volume_ratio);
    /* the band is narrower than the region (|z - 4| <= 1.73): LBS loses, DQS less */
    assert_true(lbs.local_volume_ratio < 0.95 && dqs.local_volume_ratio > lbs.local_volume_ratio);
    assert_true(lbs.volume_ratio < 1 && dqs.volume_ratio > lbs.volume_ratio);
    wbuf_free(&f->wb);
    /* a band wider than the region: all of it under one map. LBS: det((I + R)/2) =
     * cos^2(45 deg) = 0.5; DQS: a rigid 45 degree turn */
    band wide = {4, 2, 0};
    weights_from(&f->wb, &f->c, band_w1, &wide);
    for (int deg = 30; deg <= 150; deg += 60) {
        lbs = pose_and_measure(&f->c, &f->wb.w, HK_POSE_BEND, x, deg, 0, NULL, NULL);
        dqs = pose_and_measure(&f->c, &f->wb.w, HK_POSE_BEND, x, deg, 1, NULL, NULL);
        double cs = cos(deg * PI / 360);
        assert_true(fabs(lbs.local_volume_ratio - cs * cs) < 1e-9);
        assert_true(fabs(dqs.local_volume_ratio - 1) < 1e-9);
    }
}

/* Weights spread over three joints, as geodesic binding gives them: 0.4 root, 0.4 joint 1,
 * 0.2 a third joint that stays put. No vertex has parent + child >= 0.99, the band of the first
 * definition (empty here); the skeleton's region still is, and under LBS every vertex maps by
 * A = 0.6 I + 0.4 R about joint 1, det A = 0.52 + 0.48 cos(theta) for a rotation about x. */
static void test_spread_weights_volume(void **state)
{
    (void)state;
    cyl c = cyl_make(1, 8, 64, 161);
    static const hk_joint three[3] = {
        {"root", -1, 0, {0, 0, 0}}, {"joint1", 0, 0, {0, 0, 4}}, {"other", 0, 0, {0, 0, -4}}};
    uint32_t *vi = malloc(3 * (size_t)c.nv * sizeof *vi), off[4];
    float *wt = malloc(3 * (size_t)c.nv * sizeof *wt);
    static const float share[3] = {0.4f, 0.4f, 0.2f};
    for (uint32_t j = 0, n = 0; j < 3; j++) {
        off[j] = n;
        for (uint32_t v = 0; v < c.nv; v++, n++) {
            vi[n] = v;
            wt[n] = share[j];
        }
        off[j + 1] = n;
    }
    hk_weights w = {sizeof(hk_weights), 3, c.nv, 3 * c.nv, off, vi, wt};
    hkp_vweights vw;
    assert_int_equal(hkp_vweights_build(&w, &vw), 0);
    double *pos = malloc(3 * (size_t)c.nv * sizeof *pos);
    for (int deg = 30; deg <= 150; deg += 30)
        for (int dqs = 0; dqs < 2; dqs++) {
            hk_pose p = {.kind = HK_POSE_BEND, .joint = 1, .angle = deg, .axis = {1, 0, 0}};
            double M[48];
            hkp_pose_transforms(three, 3, &p, M);
            if (dqs)
                assert_int_equal(hkp_skin_dqs(c.pos, &vw, M, 3, pos), 0);
            else
                hkp_skin_lbs(c.pos, &vw, M, pos);
            hkp_pose_info info = {HK_POSE_BEND, 1, {1, 0, 0}};
            hkp_deform_input in = {c.pos, c.nv, c.tri, c.nt, three, 3, &w, 1, &info, M, pos, 0,
                                   NULL, NULL};
            hkp_deform_result r;
            hkp_diag err = {{0}, NULL, NULL};
            assert_int_equal(hkp_deform_compute(&in, &r, &err), 0);
            /* LBS: det A; DQS: one rigid blend for every vertex */
            double want = dqs ? 1 : 0.52 + 0.48 * cos(deg * PI / 180);
            assert_int_equal(r.joint_region[1], 64 * 69);
            assert_true(fabs(r.poses[0].local_volume_ratio - want) < 1e-9);
            assert_true(fabs(r.poses[0].volume_ratio - want) < 1e-9);
            hkp_deform_result_free(&r);
        }
    free(pos);
    hkp_vweights_free(&vw);
    free(vi);
    free(wt);
    cyl_free(&c);
}

/* A closed thin slab (4 x 4 x 0.02, a 41 x 41 grid top and bottom, walls between) with joint 1
 * in its middle: the region within 2 of the joint is two flat discs, each closed by a fan over
 * its own rim, enclosing nothing. Such a region gets no ratio (its "ratio" would be noise). */
static void test_flat_region_no_ratio(void **state)
{
    (void)state;
    enum { N = 41 };
    uint32_t nv = 2 * N * N, nt = 2 * 2 * (N - 1) * (N - 1) + 2 * 4 * (N - 1);
    double *pos = malloc(3 * (size_t)nv * sizeof *pos);
    uint32_t *tri = malloc(3 * (size_t)nt * sizeof *tri), *t = tri;
    for (uint32_t s = 0; s < 2; s++)
        for (uint32_t i = 0; i < N; i++)
            for (uint32_t j = 0; j < N; j++) {
                double *p = pos + 3 * (size_t)(s * N * N + i * N + j);
                p[0] = -2 + 4.0 * i / (N - 1);
                p[1] = -2 + 4.0 * j / (N - 1);
                p[2] = s ? 0.02 : 0;
            }
#define VID(s, i, j) ((s) * N * N + (i) * N + (j))
    for (uint32_t i = 0; i + 1 < N; i++)
        for (uint32_t j = 0; j + 1 < N; j++) {
            uint32_t a = VID(1, i, j), b = VID(1, i + 1, j), c = VID(1, i + 1, j + 1),
                     d = VID(1, i, j + 1);
            *t++ = a, *t++ = b, *t++ = c, *t++ = a, *t++ = c, *t++ = d; /* top: +z */
            a -= N * N, b -= N * N, c -= N * N, d -= N * N;
            *t++ = a, *t++ = c, *t++ = b, *t++ = a, *t++ = d, *t++ = c; /* bottom: -z */
        }
    /* the rim, counter-clockwise seen from +z, and a wall quad on each rim edge */
    uint32_t rim[4 * (N - 1)][2], k = 0;
    for (uint32_t i = 0; i + 1 < N; i++)
        rim[k][0] = i, rim[k++][1] = 0;
    for (uint32_t j = 0; j + 1 < N; j++)
        rim[k][0] = N - 1, rim[k++][1] = j;
    for (uint32_t i = N - 1; i > 0; i--)
        rim[k][0] = i, rim[k++][1] = N - 1;
    for (uint32_t j = N - 1; j > 0; j--)
        rim[k][0] = 0, rim[k++][1] = j;
    for (k = 0; k < 4 * (N - 1); k++) {
        const uint32_t *u = rim[k], *w = rim[(k + 1) % (4 * (N - 1))];
        uint32_t a = VID(0, u[0], u[1]), b = VID(0, w[0], w[1]), c = VID(1, w[0], w[1]),
                 d = VID(1, u[0], u[1]);
        *t++ = a, *t++ = b, *t++ = c, *t++ = a, *t++ = c, *t++ = d;
    }
#undef VID
    assert_int_equal(t - tri, 3 * (ptrdiff_t)nt);
    static const hk_joint slab_joints[2] = {{"root", -1, 0, {-4, 0, 0.01}},
                                            {"joint1", 0, 0, {0, 0, 0.01}}};
    uint32_t *vi = malloc(2 * (size_t)nv * sizeof *vi), off[3] = {0, nv, 2 * nv};
    float *wt = malloc(2 * (size_t)nv * sizeof *wt);
    for (uint32_t n = 0; n < 2 * nv; n++) {
        vi[n] = n % nv;
        wt[n] = 0.5f;
    }
    hk_weights w = {sizeof(hk_weights), 2, nv, 2 * nv, off, vi, wt};
    hkp_vweights vw;
    assert_int_equal(hkp_vweights_build(&w, &vw), 0);
    hk_pose p = {.kind = HK_POSE_BEND, .joint = 1, .angle = 90, .axis = {1, 0, 0}};
    double M[32], *posed = malloc(3 * (size_t)nv * sizeof *posed);
    hkp_pose_transforms(slab_joints, 2, &p, M);
    hkp_skin_lbs(pos, &vw, M, posed);
    hkp_pose_info info = {HK_POSE_BEND, 1, {1, 0, 0}};
    hkp_deform_input in = {pos, nv, tri, nt, slab_joints, 2, &w, 1, &info, M, posed, 0, NULL,
                           NULL};
    hkp_deform_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_deform_compute(&in, &r, &err), 0);
    print_message("slab: region of %u vertices, capped rest volume %.3g\n", r.joint_region[1],
                  r.joint_region_volume[1]);
    assert_true(fabs(r.rest_volume - 4 * 4 * 0.02) < 1e-12); /* the slab is a closed solid */
    assert_true(r.joint_region[1] > 2 * 1000);
    assert_true(fabs(r.joint_region_volume[1]) < 1e-9);
    assert_true(isnan(r.poses[0].local_volume_ratio));
    assert_int_equal(r.poses[0].local_joint, -1);
    hkp_deform_result_free(&r);
    hkp_vweights_free(&vw);
    free(posed);
    free(vi);
    free(wt);
    free(pos);
    free(tri);
}

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

/* The reference comparison's distances: a ramp (the scheme) against a step (the reference)
 * under LBS bent theta about x through joint 1 differ at a vertex by |s - s_ref| |T x - x| =
 * |s - s_ref| 2 sin(theta / 2) rho, rho its distance from the axis; the 95th percentile against
 * a full sort. */
static void test_reference_distances(void **state)
{
    (void)state;
    cyl c = cyl_make(1, 8, 64, 161);
    band ramp = {4, 1, 1}, step = {4, 0, 1};
    wbuf wa, wb;
    weights_from(&wa, &c, band_w1, &ramp);
    weights_from(&wb, &c, band_w1, &step);
    const double x[3] = {1, 0, 0};
    double *pa = malloc(3 * (size_t)c.nv * sizeof *pa), *pb = malloc(3 * (size_t)c.nv * sizeof *pb);
    float *d = malloc((size_t)c.nv * sizeof *d), *e = malloc((size_t)c.nv * sizeof *e);
    pose_and_measure(&c, &wa.w, HK_POSE_BEND, x, 90, 0, pa, NULL);
    pose_and_measure(&c, &wb.w, HK_POSE_BEND, x, 90, 0, pb, NULL);
    size_t m = hkp_moved_distances(c.pos, pa, pb, c.nv, 1e-9, 1000, d);
    double sum = 0, mx = 0;
    size_t moved = 0;
    for (uint32_t v = 0; v < c.nv; v++) {
        const double *p = c.pos + 3 * (size_t)v;
        double sa = band_w1(p[2], &ramp), sb = band_w1(p[2], &step);
        double rho = hypot(p[1], p[2] - 4); /* from the x axis through (0, 0, 4) */
        if ((sa == 0 && sb == 0) || rho < 1e-9) /* points on the axis do not move */
            continue;
        double want = 1000 * fabs(sa - sb) * 2 * sin(PI / 4) * rho;
        e[moved++] = (float)want;
        sum += want;
        mx = fmax(mx, want);
    }
    assert_int_equal(m, moved);
    hkp_dist_stats st;
    hkp_dist_stats_compute(d, m, &st);
    print_message("ramp vs step, LBS bend 90: %zu moved, mean %.4f p95 %.4f max %.4f (x1000)\n", m,
                  st.mean, st.p95, st.max);
    assert_true(fabs(st.mean - sum / moved) < 1e-5 * mx);
    assert_true(fabs(st.max - mx) < 1e-5 * mx);
    qsort(e, moved, sizeof *e, cmp_float);
    assert_true(fabs(st.p95 - e[(size_t)ceil(0.95 * moved) - 1]) < 1e-5 * mx);
    /* nearest rank on small sets with ties */
    for (size_t n = 1; n <= 41; n += 4) {
        for (size_t i = 0; i < n; i++)
            d[i] = e[i] = (float)((i * 7919) % 13);
        qsort(e, n, sizeof *e, cmp_float);
        hkp_dist_stats_compute(d, n, &st);
        assert_true(st.p95 == e[(size_t)ceil(0.95 * n) - 1] && st.max == e[n - 1]);
    }
    free(pa);
    free(pb);
    free(d);
    free(e);
    wbuf_free(&wa);
    wbuf_free(&wb);
    cyl_free(&c);
}

static void test_bend_self_intersections(void **state)
{
    (void)state;
    cyl c = cyl_make(1, 8, 64, 161);
    const double x[3] = {1, 0, 0};
    band rigid = {4, 0, 1}, smooth = {4, 1.5, 1};
    wbuf wr, ws;
    weights_from(&wr, &c, band_w1, &rigid);
    weights_from(&ws, &c, band_w1, &smooth);
    hkp_pose_result r = pose_and_measure(&c, &wr.w, HK_POSE_BEND, x, 90, 0, NULL, NULL);
    hkp_pose_result sl = pose_and_measure(&c, &ws.w, HK_POSE_BEND, x, 90, 0, NULL, NULL);
    hkp_pose_result sd = pose_and_measure(&c, &ws.w, HK_POSE_BEND, x, 90, 1, NULL, NULL);
    print_message("bend 90 self-intersections: rigid %u (%u triangles, area %.3f), smooth LBS %u, "
                  "smooth DQS %u; inverted rigid %u smooth LBS %u\n",
                  r.self_intersections, r.intersecting_triangles, r.self_intersection_area,
                  sl.self_intersections, sd.self_intersections, r.inverted_faces,
                  sl.inverted_faces);
    assert_true(r.self_intersections > 0);
    assert_true(sl.self_intersections < r.self_intersections);
    assert_true(sd.self_intersections < r.self_intersections);
    wbuf_free(&wr);
    wbuf_free(&ws);
    cyl_free(&c);
}

/* All pairs of triangles sharing no vertex that intersect, one by one (the oracle). */
static uint32_t brute_pairs(const cyl *c, const double *pos)
{
    uint32_t n = 0;
    for (uint32_t a = 0; a < c->nt; a++)
        for (uint32_t b = a + 1; b < c->nt; b++) {
            const uint32_t *ta = c->tri + 3 * a, *tb = c->tri + 3 * b;
            int share = 0;
            for (int i = 0; i < 3; i++)
                for (int k = 0; k < 3; k++)
                    share |= ta[i] == tb[k];
            if (!share && hkp_tri_tri_intersect(pos + 3 * ta[0], pos + 3 * ta[1], pos + 3 * ta[2],
                                               pos + 3 * tb[0], pos + 3 * tb[1], pos + 3 * tb[2]))
                n++;
        }
    return n;
}

/* Oracle for the self-intersection count: every pair, brute force, on a coarse bent cylinder. */
static void test_self_intersections_brute(void **state)
{
    (void)state;
    cyl c = cyl_make(1, 8, 16, 33);
    band rigid = {4, 0, 1};
    wbuf wr;
    weights_from(&wr, &c, band_w1, &rigid);
    double *pos = malloc(3 * (size_t)c.nv * sizeof *pos);
    const double x[3] = {1, 0, 0};
    hkp_pose_result r = pose_and_measure(&c, &wr.w, HK_POSE_BEND, x, 100, 0, pos, NULL);
    uint32_t brute = brute_pairs(&c, pos);
    assert_true(brute > 0);
    assert_int_equal(r.self_intersections, brute);
    free(pos);
    wbuf_free(&wr);
    cyl_free(&c);
}

/* The rest pose already intersecting itself: two closed boxes pierce the cylinder wall, one
 * low (joint 0, static) and one high (joint 1, moved). Pairs of triangles moved by the same
 * rigid transform come from the rest list; the count must still equal an all-pairs brute
 * force on the posed mesh. */
static void test_self_intersections_rest_pairs(void **state)
{
    (void)state;
    cyl c = cyl_make(1, 8, 16, 33);
    uint32_t nv = c.nv + 16, nt = c.nt + 24;
    c.pos = realloc(c.pos, 3 * (size_t)nv * sizeof *c.pos);
    c.tri = realloc(c.tri, 3 * (size_t)nt * sizeof *c.tri);
    static const uint32_t box[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7},
                                        {0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5},
                                        {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    for (int b = 0; b < 2; b++) {
        /* a 0.4 cube straddling the wall at x = 1, no face in the plane of a ring (a pair that
         * touches exactly may tip either way once rotated in floating point) */
        double z0 = b ? 6.13 : 1.13;
        for (int k = 0; k < 8; k++) {
            double *p = c.pos + 3 * (size_t)(c.nv + 8 * b + k);
            p[0] = 0.8 + 0.4 * ((k & 1) ^ ((k >> 1) & 1));
            p[1] = -0.2 + 0.4 * ((k >> 1) & 1);
            p[2] = z0 + 0.4 * (k >> 2);
        }
        for (int t = 0; t < 12; t++)
            for (int i = 0; i < 3; i++)
                c.tri[3 * (size_t)(c.nt + 12 * b + t) + i] = c.nv + 8 * b + box[t][i];
    }
    c.nv = nv;
    c.nt = nt;
    band rigid = {4, 0, 1};
    wbuf wr;
    weights_from(&wr, &c, band_w1, &rigid);
    double *pos = malloc(3 * (size_t)c.nv * sizeof *pos);
    const double x[3] = {1, 0, 0};
    hkp_deform_result all;
    hkp_pose_result r = pose_and_measure(&c, &wr.w, HK_POSE_BEND, x, 100, 0, pos, &all);
    uint32_t hit = 0;
    double area = 0;
    assert_int_equal(hkp_self_intersections(pos, c.nv, c.tri, c.nt, &hit, &area),
                     (int64_t)r.self_intersections);
    uint32_t brute = brute_pairs(&c, pos);
    /* the rest pose has the boxes' own crossings; the bend adds the joint's */
    uint32_t rest_hit = 0;
    double rest_area = 0;
    int64_t rest = hkp_self_intersections(c.pos, c.nv, c.tri, c.nt, &rest_hit, &rest_area);
    print_message("rest %lld pairs, bent 100: %u (brute force %u), %u triangles\n",
                  (long long)rest, r.self_intersections, brute, r.intersecting_triangles);
    assert_true(rest > 0);
    assert_true(brute > (uint32_t)rest);
    assert_int_equal(r.self_intersections, brute);
    assert_int_equal(r.intersecting_triangles, hit);
    assert_true(fabs(r.self_intersection_area - area) < 1e-12);
    hkp_deform_result_free(&all);
    free(pos);
    wbuf_free(&wr);
    cyl_free(&c);
}

/* Antipodality: joint 0 turned +100 degrees, joint 1 -100 degrees about z. The short way
 * between them passes 180 degrees, so a ½/½ vertex ends half way: at 180 degrees. */
static void test_dqs_antipodal(void **state)
{
    (void)state;
    const double rest[3] = {1, 0, 4};
    uint32_t off[2] = {0, 2}, jn[2] = {0, 1};
    double wt[2] = {0.5, 0.5};
    hkp_vweights vw = {1, off, jn, wt};
    double M[32] = {0};
    for (int j = 0; j < 2; j++) {
        double a = (j ? -100 : 100) * PI / 180, *m = M + 16 * j;
        m[0] = cos(a), m[1] = sin(a), m[4] = -sin(a), m[5] = cos(a), m[10] = 1, m[15] = 1;
    }
    double out[3];
    assert_int_equal(hkp_skin_dqs(rest, &vw, M, 2, out), 0);
    assert_true(fabs(out[0] + 1) < 1e-12 && fabs(out[1]) < 1e-12 && fabs(out[2] - 4) < 1e-12);
    /* a rigid vertex (one joint) follows its matrix exactly under both deformers */
    uint32_t off1[2] = {0, 1}, j1[1] = {1};
    double w1[1] = {1};
    hkp_vweights one = {1, off1, j1, w1};
    M[16 + 12] = 0.3, M[16 + 13] = -0.2, M[16 + 14] = 0.7;
    double a = -100 * PI / 180;
    double expect[3] = {cos(a) * 1 + 0.3, sin(a) * 1 - 0.2, 4 + 0.7};
    hkp_skin_dqs(rest, &one, M, 2, out);
    for (int i = 0; i < 3; i++)
        assert_true(fabs(out[i] - expect[i]) < 1e-12);
    hkp_skin_lbs(rest, &one, M, out);
    for (int i = 0; i < 3; i++)
        assert_true(fabs(out[i] - expect[i]) < 1e-12);
}

/* Dirichlet energy of linear ramps along z over length l on the polygonal cylinder: the
 * piecewise-linear function is exactly linear on each triangle, so 1/2 w^T L w = 1/2 * lateral
 * area of the ramp band / l^2 = nu r sin(pi/nu) / l per joint. */
static void test_dirichlet(void **state)
{
    (void)state;
    cyl c = cyl_make(1, 8, 64, 161);
    band ramp = {4, 1.5, 1};
    wbuf wb;
    weights_from(&wb, &c, band_w1, &ramp);
    const double z[3] = {0, 0, 1};
    hkp_deform_result all;
    pose_and_measure(&c, &wb.w, HK_POSE_REST, z, 0, 0, NULL, &all);
    double per = 64 * sin(PI / 64) / 3.0;
    print_message("Dirichlet: %.6f %.6f expected %.6f each\n", all.joint_dirichlet[0],
                  all.joint_dirichlet[1], per);
    assert_true(fabs(all.joint_dirichlet[0] - per) < 1e-9);
    assert_true(fabs(all.joint_dirichlet[1] - per) < 1e-9);
    assert_true(fabs(all.dirichlet_energy - 2 * per) < 1e-9);
    /* locality: the two caps' centres and the rigid parts have 1 influence, the ramp 2 */
    uint32_t two = 0;
    for (uint32_t v = 0; v < c.nv; v++) {
        double zz = c.pos[3 * v + 2];
        two += zz > 2.5 + 1e-9 && zz < 5.5 - 1e-9;
    }
    assert_int_equal(all.influence_hist[1], two);
    assert_int_equal(all.influence_hist[0], c.nv - two);
    assert_int_equal(all.influences_max, 2);
    assert_true(all.mass_outside_top4_max == 0);
    hkp_deform_result_free(&all);
    wbuf_free(&wb);
    cyl_free(&c);
}

/* Locality on a tetrahedron with six joints: vertex 0 has six influences (0.3 0.25 0.2 0.1 0.1
 * 0.05: 0.15 outside the top four), vertex 1 five, vertices 2 and 3 one each. */
static void test_locality(void **state)
{
    (void)state;
    const double pos[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    const uint32_t tri[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    hk_joint J[6];
    memset(J, 0, sizeof J);
    for (int j = 0; j < 6; j++) {
        snprintf(J[j].name, sizeof J[j].name, "j%d", j);
        J[j].parent = j - 1;
        J[j].center[2] = 0.1 * j;
    }
    /* rows per joint: vertex 0 in all six, vertex 1 in joints 0-4, vertex 2 in 0, vertex 3 in 5 */
    const float w0[6] = {0.3f, 0.25f, 0.2f, 0.1f, 0.1f, 0.05f};
    const float w1[5] = {0.2f, 0.2f, 0.2f, 0.2f, 0.2f};
    uint32_t off[7], vi[13];
    float wt[13];
    uint32_t n = 0;
    for (int j = 0; j < 6; j++) {
        off[j] = n;
        vi[n] = 0, wt[n++] = w0[j];
        if (j < 5)
            vi[n] = 1, wt[n++] = w1[j];
        if (j == 0)
            vi[n] = 2, wt[n++] = 1;
        if (j == 5)
            vi[n] = 3, wt[n++] = 1;
    }
    off[6] = n;
    hk_weights w = {sizeof w, 6, 4, n, off, vi, wt};
    hkp_deform_input in = {pos, 4, tri, 4, J, 6, &w, 0, NULL, NULL, NULL, 1, NULL, NULL};
    hkp_deform_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_deform_compute(&in, &r, &err), 0);
    assert_int_equal(r.influence_hist[0], 2);
    assert_int_equal(r.influence_hist[4], 2); /* 5-8 influences */
    assert_int_equal(r.influence_hist[5], 0);
    assert_int_equal(r.influences_max, 6);
    /* vertex 0: 0.15 outside; vertex 1: 0.2 (the fifth of five equal weights) */
    assert_true(fabs(r.mass_outside_top4_max - 0.2) < 1e-6);
    assert_true(fabs(r.mass_outside_top4_mean - (0.15 + 0.2) / 4) < 1e-6);
    hkp_deform_result_free(&r);
}

/* ---- the pose set ------------------------------------------------------------------------ */

/* LOA 1 in the H-Anim frame: metres, +Y up, facing +Z, left +X; arms ~20 degrees out. */
static const hk_joint loa1[] = {
    {"humanoid_root", -1, 0, {0, 0.95, 0}},
    {"sacroiliac", 0, 0, {0, 1.0, -0.02}},
    {"l_hip", 1, 0, {0.09, 0.92, 0}},
    {"l_knee", 2, 0, {0.10, 0.50, 0.01}},
    {"l_talocrural", 3, 0, {0.10, 0.08, -0.02}},
    {"l_metatarsophalangeal_2", 4, 0, {0.10, 0.02, 0.12}},
    {"r_hip", 1, 0, {-0.09, 0.92, 0}},
    {"r_knee", 6, 0, {-0.10, 0.50, 0.01}},
    {"r_talocrural", 7, 0, {-0.10, 0.08, -0.02}},
    {"r_metatarsophalangeal_2", 8, 0, {-0.10, 0.02, 0.12}},
    {"vl5", 1, 0, {0, 1.10, -0.03}},
    {"skullbase", 10, 0, {0, 1.60, 0}},
    {"l_shoulder", 10, 0, {0.18, 1.42, 0}},
    {"l_elbow", 12, 0, {0.28, 1.15, 0}},
    {"l_radiocarpal", 13, 0, {0.38, 0.88, 0}},
    {"r_shoulder", 10, 0, {-0.18, 1.42, 0}},
    {"r_elbow", 15, 0, {-0.28, 1.15, 0}},
    {"r_radiocarpal", 16, 0, {-0.38, 0.88, 0}},
};
#define NJ (sizeof loa1 / sizeof loa1[0])

static int find(const hk_pose *p, uint32_t n, const char *name)
{
    for (uint32_t i = 0; i < n; i++)
        if (!strcmp(p[i].name, name))
            return (int)i;
    return -1;
}

/* Where joint `moved` goes under pose `name`, minus joint `from` (unit direction). */
static void posed_dir(const hk_pose *P, uint32_t n, const char *name, int from, int moved,
                      double d[3])
{
    int i = find(P, n, name);
    assert_true(i >= 0);
    double M[NJ * 16];
    hkp_pose_transforms(loa1, NJ, &P[i], M);
    const double *m = M + 16 * moved, *c = loa1[moved].center;
    double x[3];
    for (int k = 0; k < 3; k++)
        x[k] = m[k] * c[0] + m[4 + k] * c[1] + m[8 + k] * c[2] + m[12 + k];
    double l = 0;
    for (int k = 0; k < 3; k++) {
        d[k] = x[k] - loa1[from].center[k];
        l += d[k] * d[k];
    }
    for (int k = 0; k < 3; k++)
        d[k] /= sqrt(l);
    /* the moved joint's own parent keeps its place */
    const double *mp = M + 16 * loa1[from].parent;
    assert_true(fabs(mp[12]) + fabs(mp[13]) + fabs(mp[14]) < 1e-12 || from == 0);
}

static void test_pose_set(void **state)
{
    (void)state;
    hkp_pose_opts o = {HKP_FAM_ALL, 1, 1, 0, NULL};
    hk_pose *P;
    uint32_t n;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_pose_test(loa1, NJ, &o, &P, &n, &err), 0);
    /* the documented set: rest + per side (10 elbow, 4 shoulder, 4 forearm, 4 hip, 5 knee) +
     * 6 neck */
    assert_int_equal(n, 61);
    for (uint32_t i = 0; i < n; i++)
        for (uint32_t k = i + 1; k < n; k++)
            assert_string_not_equal(P[i].name, P[k].name);
    double d[3];
    /* shoulder abduction 0: the upper arm hangs straight down; 90: horizontal, outward */
    posed_dir(P, n, "l_shoulder_abd_000", 12, 13, d);
    assert_true(fabs(d[1] + 1) < 1e-9);
    posed_dir(P, n, "l_shoulder_abd_090", 12, 13, d);
    assert_true(fabs(d[0] - 1) < 1e-9);
    posed_dir(P, n, "r_shoulder_abd_090", 15, 16, d);
    assert_true(fabs(d[0] + 1) < 1e-9);
    /* elbow flexion 90: the forearm perpendicular to the upper arm, pointing forward */
    posed_dir(P, n, "l_elbow_flex_090", 13, 14, d);
    double u[3] = {0.10, -0.27, 0}, lu = sqrt(0.01 + 0.27 * 0.27);
    assert_true(fabs((d[0] * u[0] + d[1] * u[1]) / lu) < 1e-9);
    assert_true(fabs(d[2] - 1) < 1e-9);
    posed_dir(P, n, "r_elbow_flex_150", 16, 17, d);
    assert_true(d[2] > 0.49 && d[1] > 0);
    /* knee flexion: the shank goes backward; hip flexion: the thigh forward */
    posed_dir(P, n, "l_knee_flex_090", 3, 4, d);
    assert_true(d[2] < -0.95);
    posed_dir(P, n, "r_hip_flex_090", 6, 7, d);
    assert_true(d[2] > 0.99);
    /* neck flexion tips the head forward, turning left takes the nose to +x */
    int nf = find(P, n, "neck_flex_030");
    assert_true(nf >= 0 && P[nf].joint == 11);
    double M[NJ * 16];
    hkp_pose_transforms(loa1, NJ, &P[find(P, n, "neck_turn_l_060")], M);
    /* a point 10 cm in front of the skull base */
    const double *m = M + 16 * 11, q[3] = {0, 1.6, 0.1};
    double x = m[0] * q[0] + m[4] * q[1] + m[8] * q[2] + m[12];
    assert_true(fabs(x - 0.1 * sin(PI / 3)) < 1e-9);
    /* the twist axis is the forearm */
    int tw = find(P, n, "l_forearm_twist_p180");
    assert_true(tw >= 0 && P[tw].kind == HK_POSE_TWIST && P[tw].joint == 14);
    free(P);
    /* subsets */
    uint32_t fam;
    assert_int_equal(hkp_pose_parse_set("bend", &fam, &err), 0);
    o.families = fam;
    assert_int_equal(hkp_pose_test(loa1, NJ, &o, &P, &n, &err), 0);
    assert_int_equal(n, 2 * (10 + 4 + 4 + 5) + 4);
    free(P);
    assert_int_equal(hkp_pose_parse_set("twist, rest", &fam, &err), 0);
    o.families = fam;
    o.left = 0;
    assert_int_equal(hkp_pose_test(loa1, NJ, &o, &P, &n, &err), 0);
    assert_int_equal(n, 1 + 4 + 2);
    free(P);
    o.families = HKP_FAM_ALL;
    o.left = 1;
    o.joints = "l_elbow, r_knee";
    o.step_deg = 50;
    assert_int_equal(hkp_pose_test(loa1, NJ, &o, &P, &n, &err), 0);
    assert_int_equal(n, 1 + 3 + 3); /* rest, elbow 50/100/150, knee 50/100/150 */
    free(P);
    assert_int_equal(hkp_pose_parse_set("bend,wiggle", &fam, &err), -1);
    assert_non_null(strstr(err.err, "unknown pose family 'wiggle'"));
    /* a skeleton without elbows */
    hk_joint bad[NJ];
    memcpy(bad, loa1, sizeof bad);
    strcpy(bad[13].name, "l_ellbow");
    o.joints = NULL;
    o.step_deg = 0;
    assert_int_equal(hkp_pose_test(bad, NJ, &o, &P, &n, &err), -1);
    assert_string_equal(err.err, "skeleton: pose.test needs joint l_elbow (H-Anim LOA 1), which is "
                             "missing");
}

/* A motion frame's skinning matrices: a motion on the skeleton with the left elbow turned by
 * Zrotation 90 and the root moved; the elbow's subtree goes where the rotation takes it. */
static void test_frame_transforms(void **state)
{
    (void)state;
    hk_motion_joint mj[NJ];
    memset(mj, 0, sizeof mj);
    uint32_t ch = 0;
    for (uint32_t k = 0; k < NJ; k++) {
        memcpy(mj[k].name, loa1[k].name, sizeof mj[k].name);
        mj[k].parent = loa1[k].parent;
        for (int i = 0; i < 3; i++)
            mj[k].offset[i] =
                loa1[k].center[i] - (loa1[k].parent >= 0 ? loa1[loa1[k].parent].center[i] : 0);
        mj[k].first_channel = ch;
        if (k == 0) {
            mj[k].channel_count = 6;
            for (uint32_t c = 0; c < 3; c++)
                mj[k].channels[c] = c;
            mj[k].channels[3] = HK_CHANNEL_ZROTATION;
            mj[k].channels[4] = HK_CHANNEL_XROTATION;
            mj[k].channels[5] = HK_CHANNEL_YROTATION;
        } else {
            mj[k].channel_count = 3;
            mj[k].channels[0] = HK_CHANNEL_ZROTATION;
            mj[k].channels[1] = HK_CHANNEL_XROTATION;
            mj[k].channels[2] = HK_CHANNEL_YROTATION;
        }
        mj[k].first_channel = ch;
        ch += mj[k].channel_count;
    }
    double *frames = calloc(2 * (size_t)ch, sizeof *frames);
    /* frame 1: root +0.5 in x, l_elbow Z 90 */
    frames[ch + 0] = 0.5;
    frames[ch + mj[13].first_channel] = 90;
    hk_motion m = {sizeof m, NJ, ch, 2, 1.0 / 30, mj, frames};
    double M[NJ * 16];
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_frame_transforms(&m, loa1, NJ, 0, M, &err), 0);
    for (uint32_t k = 0; k < NJ; k++)
        for (int i = 0; i < 16; i++)
            assert_true(fabs(M[16 * k + i] - (i % 5 == 0 ? 1 : 0)) < 1e-12);
    assert_int_equal(hkp_frame_transforms(&m, loa1, NJ, 1, M, &err), 0);
    /* the wrist: elbow + Rz(90) (wrist - elbow) + root shift */
    const double *e = loa1[13].center, *w = loa1[14].center, *mm = M + 16 * 14;
    double d[3] = {w[0] - e[0], w[1] - e[1], w[2] - e[2]};
    double expect[3] = {e[0] - d[1] + 0.5, e[1] + d[0], e[2] + d[2]};
    for (int i = 0; i < 3; i++) {
        double x = mm[i] * w[0] + mm[4 + i] * w[1] + mm[8 + i] * w[2] + mm[12 + i];
        assert_true(fabs(x - expect[i]) < 1e-12);
    }
    /* a skeleton joint the motion does not have */
    strcpy(mj[5].name, "LeftToe");
    assert_int_equal(hkp_frame_transforms(&m, loa1, NJ, 1, M, &err), -1);
    assert_non_null(strstr(err.err, "run motion.retarget before pose.frames"));
    strcpy(mj[5].name, loa1[5].name);
    assert_int_equal(hkp_frame_transforms(&m, loa1, NJ, 2, M, &err), -1);
    assert_string_equal(err.err, "motion: frame 2 requested, the motion has 2 frames");
    free(frames);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tritri),
        cmocka_unit_test_setup_teardown(test_rest, arm_setup, arm_teardown),
        cmocka_unit_test_setup_teardown(test_twist_candy_wrapper, arm_setup, arm_teardown),
        cmocka_unit_test_setup_teardown(test_bend_volume, arm_setup, arm_teardown),
        cmocka_unit_test(test_spread_weights_volume),
        cmocka_unit_test(test_reference_distances),
        cmocka_unit_test(test_flat_region_no_ratio),
        cmocka_unit_test(test_bend_self_intersections),
        cmocka_unit_test(test_self_intersections_brute),
        cmocka_unit_test(test_self_intersections_rest_pairs),
        cmocka_unit_test(test_dqs_antipodal),
        cmocka_unit_test(test_dirichlet),
        cmocka_unit_test(test_locality),
        cmocka_unit_test(test_pose_set),
        cmocka_unit_test(test_frame_transforms),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
