/* weights.limit and weights.smooth: hand-made rows with hand-computed results (ties, a vertex
 * whose influences are all below the threshold, largest-remainder rounding), smoothing on a
 * small strip, and end to end through the host: weights.linear on the synthetic body, then
 * weights.limit with 8 and 16 bits, read back from the X3D export (at most N influences per
 * vertex, integers summing to exactly 255 / 65535). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"
#include "hk_wpost.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void test_limit_hand(void **state)
{
    (void)state;
    /* 3 vertices x 5 joints */
    const double A[15] = {0.05, 0.4, 0.3, 0.2, 0.05,  /* v0: five influences */
                          0.3, 0.25, 0.2, 0.25, 0,    /* v1: a tie 0.25 / 0.25 (joints 1, 3) */
                          0.27, 0.25, 0.2, 0, 0.28};  /* v2: all below 0.29 */
    double B[15];
    hkp_limit_opts o = {3, 0.0, 0, NULL};
    hkp_limit_stats st;
    uint32_t bad = 0;
    memcpy(B, A, sizeof A);
    assert_int_equal(hkp_weights_limit(B, 3, 5, &o, NULL, &st, &bad), 0);
    const double e0[5] = {0, 0.4 / 0.9, 0.3 / 0.9, 0.2 / 0.9, 0};
    const double e1[5] = {0.3 / 0.8, 0.25 / 0.8, 0, 0.25 / 0.8, 0};
    for (int j = 0; j < 5; j++) {
        assert_true(fabs(B[j] - e0[j]) < 1e-15);
        assert_true(fabs(B[5 + j] - e1[j]) < 1e-15);
    }
    assert_int_equal(st.vertices_changed, 3);
    assert_int_equal(st.dropped, 2 + 1 + 1);
    /* N = 2 cuts through the tie: the lower joint (1) stays, joint 3 goes */
    memcpy(B, A, sizeof A);
    o.max_influences = 2;
    assert_int_equal(hkp_weights_limit(B, 3, 5, &o, NULL, &st, &bad), 0);
    assert_true(fabs(B[5] - 0.3 / 0.55) < 1e-15);
    assert_true(fabs(B[6] - 0.25 / 0.55) < 1e-15);
    assert_true(B[8] == 0);
    /* threshold 0.29: v0 keeps 0.4 and 0.3; v1 keeps 0.3 alone; v2 has nothing above it and
     * keeps its largest (joint 4), alone, with weight 1 */
    memcpy(B, A, sizeof A);
    o.max_influences = 4;
    o.threshold = 0.29;
    assert_int_equal(hkp_weights_limit(B, 3, 5, &o, NULL, &st, &bad), 0);
    assert_true(fabs(B[1] - 0.4 / 0.7) < 1e-15 && fabs(B[2] - 0.3 / 0.7) < 1e-15);
    assert_true(B[0] == 0 && B[3] == 0 && B[4] == 0);
    assert_true(B[5] == 1.0 && B[6] == 0 && B[8] == 0);
    assert_true(B[14] == 1.0 && B[10] == 0 && B[11] == 0 && B[12] == 0);
    /* a vertex with nothing is an error naming it */
    double Z[10] = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    o.threshold = 0;
    assert_int_equal(hkp_weights_limit(Z, 2, 5, &o, NULL, &st, &bad), -1);
    assert_int_equal(bad, 1);
}

static void test_quantize_hand(void **state)
{
    (void)state;
    hkp_limit_opts o = {8, 0, 8, NULL};
    hkp_limit_stats st;
    uint32_t q[8];
    /* 0.5, 0.3, 0.2 x 255 = 127.5, 76.5, 51: floors 127 + 76 + 51 = 254; the one unit left goes
     * to joint 0 (remainder 0.5, never below joint 1's, and ties go to the larger weight) */
    double V[3] = {0.5, 0.3, 0.2};
    assert_int_equal(hkp_weights_limit(V, 1, 3, &o, q, &st, NULL), 0);
    assert_int_equal(q[0], 128);
    assert_int_equal(q[1], 76);
    assert_int_equal(q[2], 51);
    assert_true(V[0] == 128.0 / 255 && V[1] == 76.0 / 255 && V[2] == 51.0 / 255);
    /* eight equal weights (exact in binary): 0.125 x 255 = 31.875, floors 8 x 31 = 248, seven
     * units for eight equal remainders and weights: the seven lowest joints get them */
    double E[8] = {0.125, 0.125, 0.125, 0.125, 0.125, 0.125, 0.125, 0.125};
    assert_int_equal(hkp_weights_limit(E, 1, 8, &o, q, &st, NULL), 0);
    for (int j = 0; j < 7; j++)
        assert_int_equal(q[j], 32);
    assert_int_equal(q[7], 31);
    /* 16 bits: 4 x 0.125 + 0.5: 8191.875 x 4 + 32767.5, floors 65531, the four units go to the
     * larger remainders (0.875) */
    double U[5] = {0.125, 0.125, 0.5, 0.125, 0.125};
    o.quantize_bits = 16;
    assert_int_equal(hkp_weights_limit(U, 1, 5, &o, q, &st, NULL), 0);
    assert_int_equal(q[0], 8192);
    assert_int_equal(q[1], 8192);
    assert_int_equal(q[2], 32767);
    assert_int_equal(q[3], 8192);
    assert_int_equal(q[4], 8192);
    assert_true(U[2] == 32767.0 / 65535);
    /* a tiny influence rounds to 0 and disappears */
    double T[2] = {1 - 1e-4, 1e-4};
    o.quantize_bits = 8;
    assert_int_equal(hkp_weights_limit(T, 1, 2, &o, q, &st, NULL), 0);
    assert_true(T[0] == 1.0 && T[1] == 0);
    assert_int_equal(q[0], 255);
    assert_int_equal(st.dropped, 1);
}

/* A strip of 2 x n vertices, triangulated: rows jump from joint 0 to joint 1 in the middle. */
static void test_smooth_strip(void **state)
{
    (void)state;
    enum { N = 20 };
    double P[2 * N * 3];
    uint32_t T[(N - 1) * 6];
    double W[2 * N * 2];
    for (int i = 0; i < N; i++)
        for (int r = 0; r < 2; r++) {
            int v = 2 * i + r;
            P[3 * v] = i;
            P[3 * v + 1] = r;
            P[3 * v + 2] = 0;
            W[2 * v] = i < N / 2;
            W[2 * v + 1] = i >= N / 2;
        }
    for (int i = 0; i < N - 1; i++) {
        uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
        uint32_t *t = T + 6 * i;
        t[0] = a, t[1] = c, t[2] = b, t[3] = b, t[4] = c, t[5] = d;
    }
    for (int scheme = 0; scheme < 2; scheme++) {
        double S[2 * N * 2];
        memcpy(S, W, sizeof W);
        hkp_smooth_opts o = {20, 0.5, (uint32_t)scheme, 0, 0, 0, 0, NULL};
        hkp_smooth_stats st;
        assert_int_equal(hkp_weights_smooth(S, 2 * N, 2, P, T, (N - 1) * 2, &o, &st), 0);
        assert_int_equal(st.smoothed_vertices, 2 * N);
        for (int v = 0; v < 2 * N; v++) {
            assert_true(fabs(S[2 * v] + S[2 * v + 1] - 1) < 1e-12); /* partition of unity */
            assert_true(S[2 * v] >= 0 && S[2 * v] <= 1);
        }
        /* monotone along the strip, and the jump is spread: both middle columns blend */
        for (int i = 1; i < N; i++)
            assert_true(S[2 * (2 * i)] <= S[2 * (2 * (i - 1))] + 1e-12);
        assert_true(S[2 * (2 * (N / 2))] > 0.2 && S[2 * (2 * (N / 2 - 1))] < 0.8);
        /* far from the jump the weights hardly move */
        assert_true(S[0] > 0.999);
    }
    /* only where needed: beside the jump, two vertices have half their neighbours across it
     * (L1 distance 1 to the neighbours' mean) and two a quarter (0.5); at 0.4 all four are
     * rough. rings 0 moves those four only; rings 2 the six columns around the jump. */
    double S[2 * N * 2];
    memcpy(S, W, sizeof W);
    hkp_smooth_opts o = {5, 0.5, HK_SMOOTH_UNIFORM, 1, 0.4, 0, 0, NULL};
    hkp_smooth_stats st;
    assert_int_equal(hkp_weights_smooth(S, 2 * N, 2, P, T, (N - 1) * 2, &o, &st), 0);
    assert_int_equal(st.rough_vertices, 4);
    assert_int_equal(st.smoothed_vertices, 4);
    for (int i = 0; i < N; i++)
        if (i != N / 2 && i != N / 2 - 1)
            assert_true(S[2 * (2 * i)] == W[2 * (2 * i)]);
    o.rings = 2;
    memcpy(S, W, sizeof W);
    assert_int_equal(hkp_weights_smooth(S, 2 * N, 2, P, T, (N - 1) * 2, &o, &st), 0);
    assert_int_equal(st.smoothed_vertices, 12);
}

static int always(void *user)
{
    (void)user;
    return 1;
}

/* A cancel that fires stops both cores with HK_CORE_CANCELLED. */
static void test_cancel(void **state)
{
    (void)state;
    enum { V = 10000 };
    double *W = malloc((size_t)V * 2 * sizeof *W);
    double *P = calloc((size_t)V * 3, sizeof *P);
    uint32_t T[3] = {0, 1, 2};
    for (uint32_t v = 0; v < V; v++) {
        W[2 * v] = 0.25;
        W[2 * v + 1] = 0.75;
        P[3 * v] = v;
        P[3 * v + 1] = v % 3;
    }
    hkp_cancel c = {always, NULL};
    hkp_limit_opts lo = {1, 0, 0, &c};
    hkp_limit_stats ls;
    assert_int_equal(hkp_weights_limit(W, V, 2, &lo, NULL, &ls, NULL), HK_CORE_CANCELLED);
    hkp_smooth_opts so = {3, 0.5, HK_SMOOTH_UNIFORM, 0, 0, 0, 0, &c};
    hkp_smooth_stats ss;
    assert_int_equal(hkp_weights_smooth(W, V, 2, P, T, 1, &so, &ss), HK_CORE_CANCELLED);
    free(W);
    free(P);
}

/* ---- end to end -------------------------------------------------------------------------- */

/* Per vertex: influence count and the weights of an X3D's HAnimJoint skin lists. */
static void read_weights(const char *x3d, uint32_t nv, uint32_t *count, double *sum255,
                         double *sum65535, double *maxdev255, double *maxdev65535)
{
    memset(count, 0, nv * sizeof *count);
    for (uint32_t v = 0; v < nv; v++)
        sum255[v] = sum65535[v] = 0;
    *maxdev255 = *maxdev65535 = 0;
    const char *p = x3d;
    while ((p = strstr(p, "skinCoordIndex='"))) {
        p += 16;
        const char *w = strstr(p, "skinCoordWeight='");
        assert_non_null(w);
        w += 17;
        const char *pe = strchr(p, '\'');
        while (p < pe) {
            char *e;
            unsigned long v = strtoul(p, &e, 10);
            if (e == p)
                break;
            p = e;
            double x = strtod(w, &e);
            assert_true(e != w);
            w = e;
            assert_true(v < nv);
            count[v]++;
            double a = x * 255, b = x * 65535;
            sum255[v] += round(a);
            sum65535[v] += round(b);
            if (fabs(a - round(a)) > *maxdev255)
                *maxdev255 = fabs(a - round(a));
            if (fabs(b - round(b)) > *maxdev65535)
                *maxdev65535 = fabs(b - round(b));
            while (*p == ' ' || *p == '\n')
                p++;
        }
    }
}

static uint32_t x3d_vertex_count(const char *x3d)
{
    const char *p = strstr(x3d, "containerField='skinCoord' point='");
    assert_non_null(p);
    p = strstr(p, "point='") + 7;
    uint32_t n = 0;
    char *e;
    while (1) {
        strtod(p, &e);
        if (e == p)
            break;
        n++;
        p = e;
    }
    return n / 3;
}

static void run_limit(const char *dir, const char *q, int n, char **x3d_text)
{
    char yaml[2048], *py = hk_path(dir, "limit.yaml"), *out = hk_path(dir, q);
    snprintf(yaml, sizeof yaml,
             "hanimkit: 1\nname: limit\noutputs:\n  x3d: body.x3d\nstages:\n"
             "  - id: synth.body\n  - id: orient.landmarks\n  - id: clean.mesh\n"
             "  - id: skeleton.landmarks\n  - id: segment.planes\n"
             "  - id: weights.linear\n    options: {max_influences: 8, region: 1.0}\n"
             "  - id: weights.limit\n    options: {max_influences: %d, quantize: %s}\n"
             "  - id: export.x3d\n    options: {path: \"${output.x3d}\", aids: false}\n",
             n, q);
    assert_int_equal(hk_write_file(py, yaml), 0);
    hk_cmd_result r = hk_run_hostv("run", py, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "weights.limit");
    hk_cmd_free(&r);
    char *xp = hk_path(out, "body.x3d");
    *x3d_text = hk_read_file(xp, NULL);
    assert_non_null(*x3d_text);
    free(xp);
    free(py);
    free(out);
}

static void test_limit_synthetic_body(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("wpost_limit");
    const char *bits[2] = {"8", "16"};
    for (int b = 0; b < 2; b++) {
        for (int n = 2; n <= 4; n += 2) {
            char *x3d;
            run_limit(dir, bits[b], n, &x3d);
            uint32_t nv = x3d_vertex_count(x3d);
            assert_true(nv > 10000);
            uint32_t *count = malloc(nv * sizeof *count);
            double *s8 = malloc(nv * sizeof *s8), *s16 = malloc(nv * sizeof *s16), d8, d16;
            read_weights(x3d, nv, count, s8, s16, &d8, &d16);
            uint32_t multi = 0;
            for (uint32_t v = 0; v < nv; v++) {
                assert_true(count[v] >= 1 && count[v] <= (uint32_t)n);
                multi += count[v] > 1;
                if (b == 0)
                    assert_true(s8[v] == 255);
                else
                    assert_true(s16[v] == 65535);
            }
            /* the weights are those integers / 255 (/ 65535) to the export's 5 digits */
            if (b == 0)
                assert_true(d8 < 0.01);
            else
                assert_true(d16 < 0.35);
            print_message("%s bits, N = %d: %u vertices, %u with several influences, largest "
                          "deviation from an integer %.4f\n",
                          bits[b], n, nv, multi, b == 0 ? d8 : d16);
            assert_true(multi > 1000); /* a real blend, not a rigid body */
            free(count);
            free(s8);
            free(s16);
            free(x3d);
        }
    }
    hk_tmpdir_remove(dir);
}

static void test_smooth_then_limit_cli(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("wpost_smooth");
    char *py = hk_path(dir, "s.yaml"), *out = hk_path(dir, "out"), *rep = hk_path(dir, "r.json");
    assert_int_equal(
        hk_write_file(py, "hanimkit: 1\nname: s\nstages:\n  - id: synth.body\n"
                          "  - id: orient.landmarks\n  - id: clean.mesh\n"
                          "  - id: skeleton.landmarks\n  - id: segment.planes\n"
                          "  - id: weights.rigid\n"
                          "  - id: weights.smooth\n    options: {iterations: 5, where: rough}\n"
                          "  - id: weights.limit\n"),
        0);
    hk_cmd_result r = hk_run_hostv("run", py, "-o", out, "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *js = hk_read_file(rep, NULL);
    assert_non_null(js);
    HK_ASSERT_CONTAINS(js, "weights.smooth.rough_vertices");
    HK_ASSERT_CONTAINS(js, "weights.limit.influences_max");
    HK_ASSERT_CONTAINS(js, "weights.smooth.solve_s");
    free(js);
    /* without weights the stage is refused before anything runs */
    assert_int_equal(hk_write_file(py, "hanimkit: 1\nname: s\nstages:\n  - id: synth.body\n"
                                       "  - id: weights.limit\n"),
                     0);
    r = hk_run_hostv("run", py, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "weights.limit");
    hk_cmd_free(&r);
    /* a quantisation the stage does not offer */
    assert_int_equal(hk_write_file(py, "hanimkit: 1\nname: s\nstages:\n  - id: synth.body\n"
                                       "  - id: orient.landmarks\n  - id: skeleton.landmarks\n"
                                       "  - id: segment.planes\n  - id: weights.rigid\n"
                                       "  - id: weights.limit\n    options: {quantize: 12}\n"),
                     0);
    r = hk_run_hostv("run", py, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "quantize");
    hk_cmd_free(&r);
    free(py);
    free(out);
    free(rep);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_limit_hand),
        cmocka_unit_test(test_quantize_hand),
        cmocka_unit_test(test_smooth_strip),
        cmocka_unit_test(test_cancel),
        cmocka_unit_test(test_limit_synthetic_body),
        cmocka_unit_test(test_smooth_then_limit_cli),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
