/* weights.heat and weights.geodesic cores on meshes whose answers are known exactly: a closed
 * cylinder with two bones mirror-symmetric about its middle (the triangulation too), the same
 * cylinder with a loose island or a closed inner surface beside it, and the synthetic body at
 * three scales. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hanim_testbody.h"
#include "hk_wbind.h"
#include "hk_wstats.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct tmesh {
    uint32_t V, T, capV, capT;
    double *P;
    uint32_t *tri;
} tmesh;

static uint32_t tm_vert(tmesh *m, double x, double y, double z)
{
    if (m->V == m->capV) {
        m->capV = m->capV ? 2 * m->capV : 1024;
        m->P = realloc(m->P, 3 * (size_t)m->capV * sizeof *m->P);
        assert_non_null(m->P);
    }
    m->P[3 * (size_t)m->V] = x;
    m->P[3 * (size_t)m->V + 1] = y;
    m->P[3 * (size_t)m->V + 2] = z;
    return m->V++;
}

static void tm_tri(tmesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    if (m->T == m->capT) {
        m->capT = m->capT ? 2 * m->capT : 1024;
        m->tri = realloc(m->tri, 3 * (size_t)m->capT * sizeof *m->tri);
        assert_non_null(m->tri);
    }
    m->tri[3 * (size_t)m->T] = a;
    m->tri[3 * (size_t)m->T + 1] = b;
    m->tri[3 * (size_t)m->T + 2] = c;
    m->T++;
}

static void tm_free(tmesh *m)
{
    free(m->P);
    free(m->tri);
    memset(m, 0, sizeof *m);
}

/* Closed cylinder around the y axis, y in [0, 2], radius R; RINGS rings (RINGS - 1 quad rows,
 * an even number) of S vertices, the diagonals alternating by row so that the mirror
 * y -> 2 - y maps the triangulation onto itself; cap centres at both ends. Ring i is at
 * y = 2 i / (RINGS - 1); vertex (i, k) is 1 + i S + k (0 is the bottom centre). Outward CCW. */
#define CYL_RINGS 41
#define CYL_S 32
#define CYL_R 0.25

static void tm_cylinder(tmesh *m)
{
    uint32_t bot = tm_vert(m, 0, 0, 0);
    for (int i = 0; i < CYL_RINGS; i++)
        for (int k = 0; k < CYL_S; k++) {
            double a = 2 * M_PI * k / CYL_S;
            tm_vert(m, CYL_R * cos(a), 2.0 * i / (CYL_RINGS - 1), CYL_R * sin(a));
        }
    uint32_t top = tm_vert(m, 0, 2, 0);
#define RV(i, k) (1 + (uint32_t)(i) * CYL_S + (uint32_t)((k) % CYL_S))
    for (int k = 0; k < CYL_S; k++) {
        tm_tri(m, bot, RV(0, k), RV(0, k + 1));
        tm_tri(m, top, RV(CYL_RINGS - 1, k + 1), RV(CYL_RINGS - 1, k));
    }
    for (int i = 0; i + 1 < CYL_RINGS; i++)
        for (int k = 0; k < CYL_S; k++) {
            uint32_t a = RV(i, k), b = RV(i, k + 1), c = RV(i + 1, k + 1), d = RV(i + 1, k);
            if (i % 2 == 0) {
                tm_tri(m, a, c, b);
                tm_tri(m, a, d, c);
            } else {
                tm_tri(m, a, d, b);
                tm_tri(m, b, d, c);
            }
        }
}

/* Icosphere (subdivided 3 times: 642 vertices), outward normals, appended to m. */
static uint32_t tm_sphere(tmesh *m, const double ctr[3], double r)
{
    const double t = (1 + sqrt(5.0)) / 2;
    double iv[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    uint32_t it[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                          {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                          {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                          {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    /* unit positions, subdivided with a midpoint table (edges looked up linearly: small) */
    uint32_t nv = 12, nt = 20;
    double (*U)[3] = malloc(700 * sizeof *U);
    uint32_t (*F)[3] = malloc(1280 * sizeof *F);
    uint32_t (*E)[3] = malloc(2000 * sizeof *E);
    assert_true(U && F && E);
    for (uint32_t i = 0; i < 12; i++) {
        double l = sqrt(iv[i][0] * iv[i][0] + iv[i][1] * iv[i][1] + iv[i][2] * iv[i][2]);
        for (int k = 0; k < 3; k++)
            U[i][k] = iv[i][k] / l;
    }
    memcpy(F, it, sizeof it);
    for (int level = 0; level < 3; level++) {
        uint32_t ne = 0, (*NF)[3] = malloc(1280 * sizeof *NF), nn = 0;
        assert_non_null(NF);
        for (uint32_t f = 0; f < nt; f++) {
            uint32_t mid[3];
            for (int k = 0; k < 3; k++) {
                uint32_t a = F[f][k], b = F[f][(k + 1) % 3], lo = a < b ? a : b, hi = a ^ b ^ lo;
                uint32_t e = 0;
                while (e < ne && !(E[e][0] == lo && E[e][1] == hi))
                    e++;
                if (e == ne) {
                    double p[3], l = 0;
                    for (int x = 0; x < 3; x++) {
                        p[x] = U[a][x] + U[b][x];
                        l += p[x] * p[x];
                    }
                    for (int x = 0; x < 3; x++)
                        U[nv][x] = p[x] / sqrt(l);
                    E[ne][0] = lo;
                    E[ne][1] = hi;
                    E[ne++][2] = nv++;
                }
                mid[k] = E[e][2];
            }
            uint32_t a = F[f][0], b = F[f][1], c = F[f][2];
            uint32_t q[4][3] = {{a, mid[0], mid[2]}, {b, mid[1], mid[0]}, {c, mid[2], mid[1]},
                                {mid[0], mid[1], mid[2]}};
            memcpy(NF + nn, q, sizeof q);
            nn += 4;
        }
        memcpy(F, NF, nn * sizeof *F);
        nt = nn;
        free(NF);
    }
    uint32_t base = m->V;
    for (uint32_t i = 0; i < nv; i++)
        tm_vert(m, ctr[0] + r * U[i][0], ctr[1] + r * U[i][1], ctr[2] + r * U[i][2]);
    for (uint32_t f = 0; f < nt; f++)
        tm_tri(m, base + F[f][0], base + F[f][1], base + F[f][2]);
    free(U);
    free(F);
    free(E);
    return nv;
}

/* Joints A (root, y = 0.2) and B (y = 1): bone A->B is A's, B's tip bone runs 0.8 of the way
 * to the top (y = 1.8), so the bones mirror each other about y = 1. */
static void cyl_bones(const tmesh *m, hkp_bones *b)
{
    hk_joint j[2] = {{"a", -1, 0, {0, 0.2, 0}}, {"b", 0, 0, {0, 1.0, 0}}};
    hk_skeleton sk = {sizeof sk, 2, 1, 0, j};
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_bones_build(&sk, NULL, m->P, m->V, 0.8, b, &err), 0);
    assert_int_equal(b->count, 2);
    assert_int_equal(b->items[1].joint, 1);
    assert_true(fabs(b->items[1].b[1] - 1.8) < 1e-12);
}

static uint32_t cyl_mirror(uint32_t v)
{
    if (v == 0)
        return 1 + CYL_RINGS * CYL_S;
    if (v == 1 + CYL_RINGS * CYL_S)
        return 0;
    uint32_t i = (v - 1) / CYL_S, k = (v - 1) % CYL_S;
    return RV(CYL_RINGS - 1 - i, k);
}

/* Monotone from ring first to ring last. Bone heat diffuses, so it falls along the whole
 * axis; a distance falloff rises a little beyond a bone's end (the end point's distance grows
 * faster than the far bone's), so geodesic binding is checked over the bones' span. */
static void check_cylinder(const double *W, double sym_tol, int first, int last,
                           const char *what)
{
    double worst = 0;
    uint32_t wv = 0;
    for (uint32_t v = 0; v < 2 + CYL_RINGS * CYL_S; v++) {
        double s = W[2 * v] + W[2 * v + 1];
        assert_true(fabs(s - 1) < 1e-6);
        double e = fabs(W[2 * v] - W[2 * cyl_mirror(v) + 1]);
        if (e > worst) {
            worst = e;
            wv = v;
        }
    }
    print_message("%s: mirror asymmetry %.2e (vertex %u: %g vs %g)\n", what, worst, wv,
                  W[2 * wv], W[2 * cyl_mirror(wv) + 1]);
    assert_true(worst < sym_tol);
    /* along every generator line, A's weight falls from the bottom to the top */
    for (int k = 0; k < CYL_S; k++)
        for (int i = first; i < last; i++) {
            double lo = W[2 * RV(i, k)], hi = W[2 * RV(i + 1, k)];
            if (!(hi <= lo + 1e-6f))
                fail_msg("%s: A's weight rises from ring %d (%g) to %d (%g) at k %d", what, i,
                         lo, i + 1, hi, k);
        }
    assert_true(W[2 * RV(0, 0)] > 0.9f);
    assert_true(W[2 * RV(CYL_RINGS - 1, 0)] < 0.1f);
    assert_true(fabs(W[2 * RV(CYL_RINGS / 2, 0)] - 0.5) < sym_tol);
}

static const hkp_heat_opts heat_defaults = {1e-4, 1e-4, 80, NULL, 3, 3, NULL};
static const hkp_geo_opts geo_defaults = {256, 0.2, 4, 1e-4, NULL, NULL};

/* The fixture of the cylinder tests: the two-bone cylinder, its bones and room for two weight
 * columns per vertex. */
typedef struct cylfix {
    tmesh m;
    hkp_bones b;
    double *W;
} cylfix;

static int cyl_setup(void **state)
{
    cylfix *f = calloc(1, sizeof *f);
    if (!f)
        return -1;
    tm_cylinder(&f->m);
    cyl_bones(&f->m, &f->b);
    f->W = malloc((size_t)f->m.V * 2 * sizeof *f->W);
    *state = f;
    return f->W ? 0 : -1;
}

static int cyl_teardown(void **state)
{
    cylfix *f = *state;
    free(f->W);
    hkp_bones_free(&f->b);
    tm_free(&f->m);
    free(f);
    return 0;
}

static void test_heat_cylinder(void **state)
{
    cylfix *f = *state;
    hkp_heat_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(
        hkp_heat_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &heat_defaults, f->W, &st, &err),
        0);
    assert_int_equal(st.fallback, 0);
    check_cylinder(f->W, 1e-5, 0, CYL_RINGS - 1, "heat");
}

static void test_geodesic_cylinder(void **state)
{
    cylfix *f = *state;
    hkp_geo_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_geodesic_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &geo_defaults,
                                          f->W, &st, &err),
                     0);
    assert_int_equal(st.fallback, 0);
    /* the solid is the cylinder: pi R^2 * 2 in voxels of (2 / 256)^3, within the shell's
     * thickness */
    double h = 2.0 / 256, expect = M_PI * CYL_R * CYL_R * 2 / (h * h * h);
    print_message("geodesic: %llu solid voxels, a cylinder of %.0f\n",
                  (unsigned long long)st.solid_voxels, expect);
    assert_true(fabs((double)st.solid_voxels - expect) < 0.08 * expect);
    check_cylinder(f->W, 1e-5, 4, CYL_RINGS - 5, "geodesic"); /* y 0.2 .. 1.8 */
}

/* extra: 0 a loose island beside the cylinder, 1 a closed inner surface inside it */
static void run_extra(int which, int geodesic)
{
    tmesh m = {0};
    tm_cylinder(&m);
    uint32_t cyl_v = m.V;
    double c_island[3] = {0.6, 1.0, 0.0}, c_inner[3] = {0.15, 1.4, 0.0};
    uint32_t extra = which == 0 ? tm_sphere(&m, c_island, 0.1) : tm_sphere(&m, c_inner, 0.05);
    assert_int_equal(extra, 642);
    hkp_bones b;
    cyl_bones(&m, &b);
    double *W = malloc((size_t)m.V * 2 * sizeof *W);
    hkp_diag err = {{0}, NULL, NULL};
    uint32_t fallback;
    uint8_t *mask = calloc(m.V, 1);
    if (geodesic) {
        hkp_geo_stats st;
        hkp_geo_opts go = geo_defaults;
        go.fallback = mask;
        assert_int_equal(hkp_geodesic_weights(m.P, m.V, m.tri, m.T, &b, &go, W, &st, &err), 0);
        fallback = st.fallback;
    } else {
        hkp_heat_stats st;
        hkp_heat_opts ho = heat_defaults;
        ho.fallback = mask;
        assert_int_equal(hkp_heat_weights(m.P, m.V, m.tri, m.T, &b, &ho, W, &st, &err), 0);
        fallback = st.fallback;
    }
    print_message("%s, %s: %u fallback vertices of %u\n", which ? "inner surface" : "island",
                  geodesic ? "geodesic" : "heat", fallback, m.V);
    for (uint32_t v = 0; v < m.V; v++)
        assert_true(fabs(W[2 * v] + W[2 * v + 1] - 1) < 1e-6);
    if (!geodesic || which == 0) {
        /* heat: no vertex of the sphere sees a bone (its near side faces away from the bones'
         * inward cone, its far side is behind the sphere itself); geodesic: the island is a
         * solid of its own that no bone's voxels reach */
        assert_int_equal(fallback, extra);
    } else {
        /* an inner surface inside the solid is reached through the voxels like the rest */
        assert_int_equal(fallback, 0);
    }
    /* the mask (render.preview colour: fallback) marks exactly those vertices: the sphere's,
     * the vertices after the cylinder's; and survives the metadata text */
    for (uint32_t v = 0; v < m.V; v++)
        assert_int_equal(mask[v], fallback && v >= cyl_v);
    char *text = hkp_wfallback_encode(mask, m.V);
    assert_non_null(text);
    if (fallback) {
        char want[64];
        snprintf(want, sizeof want, "%u;%u-%u", m.V, cyl_v, m.V - 1);
        assert_string_equal(text, want);
    }
    uint8_t *back = malloc(m.V);
    assert_int_equal(hkp_wfallback_decode(text, m.V, back), (long)fallback);
    assert_memory_equal(back, mask, m.V);
    assert_int_equal(hkp_wfallback_decode(text, m.V + 1, back), -1); /* another mesh */
    assert_int_equal(hkp_wfallback_decode("10;3-2", 10, back), -1);
    assert_int_equal(hkp_wfallback_decode("10;1,4-5,9", 10, back), 4);
    assert_int_equal(hkp_wfallback_decode("10;1,10", 10, back), -1);
    free(back);
    free(text);
    free(mask);
    /* the island is weighted by the bone nearest to it through space, the one of joint B
     * (y 1..1.8) and A (y 0.2..1) tie at y = 1: its top half goes to B */
    if (which == 0)
        for (uint32_t v = cyl_v; v < m.V; v++) {
            double y = m.P[3 * (size_t)v + 1];
            if (y > 1.05)
                assert_true(W[2 * v + 1] > 0.5f);
            if (y < 0.95)
                assert_true(W[2 * v] > 0.5f);
        }
    free(W);
    hkp_bones_free(&b);
    tm_free(&m);
}

static void test_heat_island(void **state)
{
    (void)state;
    run_extra(0, 0);
}
static void test_heat_inner_surface(void **state)
{
    (void)state;
    run_extra(1, 0);
}
static void test_geodesic_island(void **state)
{
    (void)state;
    run_extra(0, 1);
}
static void test_geodesic_inner_surface(void **state)
{
    (void)state;
    run_extra(1, 1);
}

/* The synthetic body (open: scanner holes) and its skeleton, as an ABI skeleton. */
typedef struct body_fix {
    tb_body b;
    hkp_skel skel;
    hk_joint joints[HK_HANIM_MAX_JOINTS];
    hk_skeleton sk;
    hk_landmarks lms;
} body_fix;

static void body_make(body_fix *f)
{
    assert_int_equal(tb_make(&f->b, 40000), 0);
    hkp_rules r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_rules_parse(hkp_hanim_joints_default_tsv, "default", &r, &err),
                     0);
    hkp_skel_params p = {0, 0.01};
    const hk_mesh *s = f->b.synth.mesh;
    assert_int_equal(hkp_skeleton_from_rules(&r, f->b.lm, HK_CAESAR_LANDMARK_COUNT, s->positions,
                                            s->vertex_count, s->triangles, s->triangle_count,
                                            &p, &f->skel, &err),
                     0);
    hkp_rules_free(&r);
    for (uint32_t j = 0; j < f->skel.count; j++) {
        memset(&f->joints[j], 0, sizeof f->joints[j]);
        snprintf(f->joints[j].name, HK_NAME_MAX, "%s", f->skel.joints[j].name);
        f->joints[j].parent = f->skel.joints[j].parent;
        memcpy(f->joints[j].center, f->skel.joints[j].center, sizeof f->joints[j].center);
    }
    f->sk = (hk_skeleton){sizeof f->sk, f->skel.count, 1, 0, f->joints};
    f->lms = (hk_landmarks){sizeof f->lms, HK_CAESAR_LANDMARK_COUNT, f->b.lm};
}

/* The body scaled by s (mesh, joints and landmarks). */
static double *body_weights(body_fix *f, double s, uint32_t *J, hkp_heat_stats *st, int geodesic)
{
    const hk_mesh *b = f->b.synth.mesh;
    size_t n3 = 3 * (size_t)b->vertex_count;
    double *P = malloc(n3 * sizeof *P);
    for (size_t i = 0; i < n3; i++)
        P[i] = b->positions[i] * s;
    hk_joint jj[HK_HANIM_MAX_JOINTS];
    hk_landmark lm[HK_CAESAR_LANDMARK_COUNT];
    memcpy(jj, f->joints, sizeof jj);
    memcpy(lm, f->b.lm, sizeof lm);
    for (uint32_t j = 0; j < f->sk.joint_count; j++)
        for (int k = 0; k < 3; k++)
            jj[j].center[k] *= s;
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++)
        for (int k = 0; k < 3; k++)
            lm[i].point[k] *= s;
    hk_skeleton sk = f->sk;
    sk.joints = jj;
    hk_landmarks lms = {sizeof lms, HK_CAESAR_LANDMARK_COUNT, lm};
    hkp_bones bones;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_bones_build(&sk, &lms, P, b->vertex_count, 0.9, &bones, &err),
                     0);
    *J = bones.joint_count;
    double *W = malloc((size_t)b->vertex_count * *J * sizeof *W);
    hkp_geo_stats gs;
    int rc = geodesic ? hkp_geodesic_weights(P, b->vertex_count, b->triangles, b->triangle_count,
                                            &bones, &geo_defaults, W, &gs, &err)
                      : hkp_heat_weights(P, b->vertex_count, b->triangles, b->triangle_count,
                                        &bones, &heat_defaults, W, st, &err);
    if (geodesic)
        st->fallback = gs.fallback;
    if (rc)
        print_error("%s\n", err.err);
    assert_int_equal(rc, 0);
    hkp_bones_free(&bones);
    free(P);
    return W;
}

static void scale_invariant(int geodesic)
{
    body_fix *f = calloc(1, sizeof *f);
    body_make(f);
    uint32_t J, J2, J3;
    hkp_heat_stats s1, s2, s3;
    double *w1 = body_weights(f, 1, &J, &s1, geodesic);
    double *w2 = body_weights(f, 1000, &J2, &s2, geodesic);
    double *w3 = body_weights(f, 10, &J3, &s3, geodesic);
    assert_int_equal(J, J2);
    assert_int_equal(J, J3);
    uint32_t V = f->b.synth.mesh->vertex_count;
    double e2 = 0, e3 = 0;
    for (size_t i = 0; i < (size_t)V * J; i++) {
        e2 = fmax(e2, fabs(w1[i] - w2[i]));
        e3 = fmax(e3, fabs(w1[i] - w3[i]));
    }
    print_message("%s, synthetic body (%u vertices, %u joints): m vs mm %.2e, m vs x10 %.2e; "
                  "fallback %u %u %u\n",
                  geodesic ? "geodesic" : "heat", V, J, e2, e3, s1.fallback, s2.fallback,
                  s3.fallback);
    assert_true(e2 <= 1e-6);
    assert_true(e3 <= 1e-6);
    assert_int_equal(s1.fallback, s2.fallback);
    assert_int_equal(s1.fallback, s3.fallback);
    for (uint32_t v = 0; v < V; v++) {
        double s = 0;
        for (uint32_t j = 0; j < J; j++)
            s += w1[(size_t)v * J + j];
        assert_true(fabs(s - 1) < 1e-5);
    }
    free(w1);
    free(w2);
    free(w3);
    tb_free(&f->b);
    free(f);
}

static void test_heat_scale_invariant(void **state)
{
    (void)state;
    scale_invariant(0);
}

static void test_geodesic_scale_invariant(void **state)
{
    (void)state;
    scale_invariant(1);
}

/* Two closed cylinders side by side, 5 cm apart, each with its own chain of joints: through
 * space the other cylinder's bone is often nearer than 1 m away, but no path through the
 * inside joins them, so geodesic binding gives each vertex only its own cylinder's joints. */
static void test_geodesic_respects_gaps(void **state)
{
    (void)state;
    tmesh m = {0}, c2 = {0};
    tm_cylinder(&m);
    tm_cylinder(&c2);
    uint32_t half = m.V;
    for (uint32_t v = 0; v < c2.V; v++)
        tm_vert(&m, c2.P[3 * (size_t)v] + 2 * CYL_R + 0.05, c2.P[3 * (size_t)v + 1],
                c2.P[3 * (size_t)v + 2]);
    for (uint32_t t = 0; t < c2.T; t++)
        tm_tri(&m, half + c2.tri[3 * (size_t)t], half + c2.tri[3 * (size_t)t + 1],
               half + c2.tri[3 * (size_t)t + 2]);
    tm_free(&c2);
    double bx = 2 * CYL_R + 0.05;
    hk_joint j[4] = {{"a0", -1, 0, {0, 0.2, 0}},
                     {"a1", 0, 0, {0, 1.0, 0}},
                     {"b0", -1, 0, {bx, 0.2, 0}},
                     {"b1", 2, 0, {bx, 1.0, 0}}};
    hk_skeleton sk = {sizeof sk, 4, 1, 0, j};
    hkp_bones b;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_bones_build(&sk, NULL, m.P, m.V, 0.8, &b, &err), 0);
    assert_int_equal(b.count, 4);
    double *W = malloc((size_t)m.V * 4 * sizeof *W);
    hkp_geo_stats st;
    int rc = hkp_geodesic_weights(m.P, m.V, m.tri, m.T, &b, &geo_defaults, W, &st, &err);
    if (rc)
        print_error("%s\n", err.err);
    assert_int_equal(rc, 0);
    assert_int_equal(st.fallback, 0);
    for (uint32_t v = 0; v < m.V; v++) {
        const double *w = W + 4 * (size_t)v;
        if (v < half) {
            assert_true(w[2] == 0 && w[3] == 0);
            assert_true(fabs(w[0] + w[1] - 1) < 1e-6);
        } else {
            assert_true(w[0] == 0 && w[1] == 0);
            assert_true(fabs(w[2] + w[3] - 1) < 1e-6);
        }
    }
    free(W);
    hkp_bones_free(&b);
    tm_free(&m);
}

static int cancel_after(void *user)
{
    int *n = user;
    return --*n < 0;
}

/* Both cores stop when the host cancels, whether at once or part of the way through. */
static void test_cancel(void **state)
{
    cylfix *f = *state;
    hkp_diag err = {{0}, NULL, NULL};
    for (int after = 0; after < 3; after++) {
        int left = after;
        hkp_cancel c = {cancel_after, &left};
        hkp_heat_opts ho = heat_defaults;
        ho.cancel = &c;
        hkp_heat_stats hs;
        assert_int_equal(
            hkp_heat_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &ho, f->W, &hs, &err),
            HK_CORE_CANCELLED);
        left = after;
        hkp_geo_opts go = geo_defaults;
        go.cancel = &c;
        hkp_geo_stats gs;
        assert_int_equal(
            hkp_geodesic_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &go, f->W, &gs, &err),
            HK_CORE_CANCELLED);
    }
}

/* Bad input: a clear message, no weights. */
/* The bones of the synthetic body's skeleton: every toe bone stays on the foot (CAESAR's
 * Digit II is a fingertip), the balls of the big and little toe add two, skullbase gets a jaw
 * bone ending in front of and below the skull base, and the bones from sacroiliac to the hips
 * are humanoid_root's. */
static int32_t joint_index(const hk_skeleton *sk, const char *name)
{
    for (uint32_t j = 0; j < sk->joint_count; j++)
        if (!strcmp(sk->joints[j].name, name))
            return (int32_t)j;
    fail_msg("no joint %s", name);
    return -1;
}

static void test_bones_body(void **state)
{
    (void)state;
    body_fix *f = calloc(1, sizeof *f);
    body_make(f);
    const hk_mesh *b = f->b.synth.mesh;
    hkp_bones bones;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_bones_build(&f->sk, &f->lms, b->positions, b->vertex_count, 0.9, &bones,
                                    &err),
                     0);
    const hk_skeleton *sk = &f->sk;
    int32_t root = joint_index(sk, "humanoid_root"), sacro = joint_index(sk, "sacroiliac");
    int32_t skull = joint_index(sk, "skullbase");
    const char *toes[2] = {"l_metatarsophalangeal_2", "r_metatarsophalangeal_2"};
    for (int side = 0; side < 2; side++) {
        int32_t t = joint_index(sk, toes[side]);
        const double *ankle = sk->joints[sk->joints[t].parent].center;
        uint32_t n = 0;
        for (uint32_t i = 0; i < bones.count; i++) {
            const hkp_bone *bn = &bones.items[i];
            if (bn->joint != (uint32_t)t)
                continue;
            n++;
            /* on the foot: below the ankle, ahead of it */
            assert_true(bn->b[1] < ankle[1]);
            assert_true(bn->b[2] > sk->joints[t].center[2]);
        }
        assert_int_equal(n, 3);
    }
    uint32_t jaw = 0, hips = 0;
    for (uint32_t i = 0; i < bones.count; i++) {
        const hkp_bone *bn = &bones.items[i];
        const double *sb = sk->joints[skull].center;
        if (bn->joint == (uint32_t)skull && bn->b[1] < sb[1] && bn->b[2] > sb[2])
            jaw++;
        /* a bone starting at sacroiliac and going down is a hip bone */
        if (!memcmp(bn->a, sk->joints[sacro].center, sizeof bn->a) &&
            bn->b[1] < sk->joints[sacro].center[1]) {
            assert_int_equal(bn->joint, root);
            hips++;
        }
    }
    assert_int_equal(jaw, 1);
    assert_int_equal(hips, 2);
    hkp_bones_free(&bones);
    tb_free(&f->b);
    free(f);
}

static void test_bad_input(void **state)
{
    cylfix *f = *state;
    hkp_diag err = {{0}, NULL, NULL};
    f->m.P[3 * 7 + 1] = NAN;
    hkp_heat_stats hs;
    assert_int_equal(
        hkp_heat_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &heat_defaults, f->W, &hs, &err),
        -1);
    assert_string_equal(err.err, "vertex 7 has a non-finite coordinate");
    hkp_geo_stats gs;
    err.err[0] = 0;
    assert_int_equal(hkp_geodesic_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &geo_defaults,
                                          f->W, &gs, &err),
                     -1);
    assert_string_equal(err.err, "vertex 7 has a non-finite coordinate");
    f->m.P[3 * 7 + 1] = 0;
    f->m.tri[5] = f->m.V;
    err.err[0] = 0;
    assert_int_equal(
        hkp_heat_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &heat_defaults, f->W, &hs, &err),
        -1);
    assert_string_equal(err.err, "triangle 1 has a vertex index >= 1314");
    err.err[0] = 0;
    assert_int_equal(hkp_geodesic_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &geo_defaults,
                                          f->W, &gs, &err),
                     -1);
    assert_string_equal(err.err, "triangle 1 has a vertex index >= 1314");
    f->m.tri[5] = 0;
    hkp_heat_opts cold = heat_defaults;
    cold.heat_weight = 0;
    err.err[0] = 0;
    assert_int_equal(
        hkp_heat_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &cold, f->W, &hs, &err), -1);
    assert_string_equal(err.err, "heat_weight 0: expected a positive number");
    cold = heat_defaults;
    cold.search_ratio = 0.5;
    assert_int_equal(
        hkp_heat_weights(f->m.P, f->m.V, f->m.tri, f->m.T, &f->b, &cold, f->W, &hs, &err), -1);
    assert_string_equal(err.err, "search_ratio 0.5: expected at least 1");
    hk_joint j[2] = {{"a", 1, 0, {0, 0, 0}}, {"b", 0, 0, {0, 1, 0}}};
    hk_skeleton sk = {sizeof sk, 2, 1, 0, j};
    hkp_bones b2;
    assert_int_equal(hkp_bones_build(&sk, NULL, f->m.P, f->m.V, 0.9, &b2, &err), -1);
    assert_string_equal(err.err, "joint 0 'a': parent 1 is not an earlier joint");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_heat_cylinder, cyl_setup, cyl_teardown),
        cmocka_unit_test_setup_teardown(test_geodesic_cylinder, cyl_setup, cyl_teardown),
        cmocka_unit_test(test_heat_island),
        cmocka_unit_test(test_heat_inner_surface),
        cmocka_unit_test(test_geodesic_island),
        cmocka_unit_test(test_geodesic_inner_surface),
        cmocka_unit_test(test_heat_scale_invariant),
        cmocka_unit_test(test_geodesic_scale_invariant),
        cmocka_unit_test(test_geodesic_respects_gaps),
        cmocka_unit_test(test_bones_body),
        cmocka_unit_test_setup_teardown(test_bad_input, cyl_setup, cyl_teardown),
        cmocka_unit_test_setup_teardown(test_cancel, cyl_setup, cyl_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
