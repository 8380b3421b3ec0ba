/* hkp_tri_index_segment_hit against a brute-force oracle written differently (the segment's
 * crossing of each triangle's plane, then the crossing point's barycentric signs from signed
 * areas), on random triangle soups and segments, plus the exact cases: a segment ending short
 * of a triangle, one starting on a skipped triangle, one through a shared edge. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_spatial.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

static uint64_t rng_state = 88172645463325252ull;
static double rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) / 9007199254740992.0;
}

static void sub(double r[3], const double a[3], const double b[3])
{
    for (int k = 0; k < 3; k++)
        r[k] = a[k] - b[k];
}
static void cross(double r[3], const double a[3], const double b[3])
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}
static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* 1 hit, 0 miss, -1 too close to call (within eps of an edge or of the plane at an end) */
static int oracle(const double *p, const double *q, const double *a, const double *b,
                  const double *c, double eps)
{
    double ab[3], ac[3], n[3], pa[3], qa[3];
    sub(ab, b, a);
    sub(ac, c, a);
    cross(n, ab, ac);
    double nn = sqrt(dot(n, n));
    sub(pa, p, a);
    sub(qa, q, a);
    double sp = dot(pa, n) / nn, sq = dot(qa, n) / nn;
    if (fabs(sp) < eps || fabs(sq) < eps)
        return -1;
    if ((sp > 0) == (sq > 0))
        return 0;
    double t = sp / (sp - sq), x[3];
    for (int k = 0; k < 3; k++)
        x[k] = p[k] + t * (q[k] - p[k]);
    const double *v[3] = {a, b, c};
    int inside = 1;
    for (int k = 0; k < 3; k++) {
        double e[3], xv[3], cr[3];
        sub(e, v[(k + 1) % 3], v[k]);
        sub(xv, x, v[k]);
        cross(cr, e, xv);
        double s = dot(cr, n) / nn / sqrt(dot(e, e));
        if (fabs(s) < eps)
            return -1;
        inside &= s > 0;
    }
    return inside;
}

static void test_random_soup(void **state)
{
    (void)state;
    enum { NT = 400, NQ = 3000 };
    double *P = malloc(NT * 9 * sizeof *P);
    uint32_t *T = malloc(NT * 3 * sizeof *T);
    for (int i = 0; i < NT; i++) {
        double c[3] = {rnd(), rnd(), rnd()};
        for (int k = 0; k < 3; k++) {
            for (int a = 0; a < 3; a++)
                P[9 * i + 3 * k + a] = c[a] + 0.15 * (rnd() - 0.5);
            T[3 * i + k] = (uint32_t)(3 * i + k);
        }
    }
    hkp_tri_index *ix = hkp_tri_index_build(P, NT * 3, T, NT);
    assert_non_null(ix);
    int hits = 0, checked = 0;
    for (int qn = 0; qn < NQ; qn++) {
        double p[3] = {rnd(), rnd(), rnd()}, q[3] = {rnd(), rnd(), rnd()};
        int expect = 0, unsure = 0;
        for (int i = 0; i < NT && !expect; i++) {
            int o = oracle(p, q, P + 9 * i, P + 9 * i + 3, P + 9 * i + 6, 1e-9);
            if (o < 0)
                unsure = 1;
            else if (o)
                expect = 1;
        }
        if (unsure && !expect)
            continue;
        checked++;
        hits += expect;
        assert_int_equal(hkp_tri_index_segment_hit(ix, p, q, 1e-12, NULL, 0), expect);
    }
    print_message("%d segments checked, %d hit\n", checked, hits);
    assert_true(checked > NQ * 9 / 10);
    assert_true(hits > NQ / 10 && hits < checked);
    hkp_tri_index_free(ix);
    free(P);
    free(T);
}

static void test_exact_cases(void **state)
{
    (void)state;
    /* two triangles of the square [0,1]^2 at z = 0, sharing the diagonal (0,0)-(1,1) */
    double P[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    uint32_t T[] = {0, 1, 2, 0, 2, 3};
    hkp_tri_index *ix = hkp_tri_index_build(P, 4, T, 2);
    assert_non_null(ix);
    double above[3] = {0.3, 0.6, 1}, below[3] = {0.3, 0.6, -1}, near[3] = {0.3, 0.6, 0.01};
    assert_int_equal(hkp_tri_index_segment_hit(ix, above, below, 1e-9, NULL, 0), 1);
    assert_int_equal(hkp_tri_index_segment_hit(ix, above, near, 1e-9, NULL, 0), 0);
    /* straight through the shared diagonal: blocked, not slipped between the two */
    double d0[3] = {0.5, 0.5, 1}, d1[3] = {0.5, 0.5, -1};
    assert_int_equal(hkp_tri_index_segment_hit(ix, d0, d1, 1e-9, NULL, 0), 1);
    /* from a point on triangle 1: its own triangle skipped, nothing else in the way */
    double on[3] = {0.2, 0.6, 0};
    uint32_t skip[] = {1};
    assert_int_equal(hkp_tri_index_segment_hit(ix, on, below, 1e-9, skip, 1), 0);
    /* the same without the skip list: the hit at t = 0 is not past t_min */
    assert_int_equal(hkp_tri_index_segment_hit(ix, on, below, 1e-9, NULL, 0), 0);
    /* axis-parallel segments beside the square (zero direction components) */
    double s0[3] = {2, 0.5, 1}, s1[3] = {2, 0.5, -1};
    assert_int_equal(hkp_tri_index_segment_hit(ix, s0, s1, 1e-9, NULL, 0), 0);
    hkp_tri_index_free(ix);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_soup),
        cmocka_unit_test(test_exact_cases),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
