/* hkp_mesh_topo and hk_spatial on small crafted meshes, checked against hand counts and brute
 * force. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include "hk_geom.h"
#include "hk_mesh_topo.h"
#include "hk_spatial.h"

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdlib.h>
#include <string.h>

static const double tet_p[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
static const uint32_t tet_t[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};

/* A grid of (nx x ny) quads in the z=0 plane, counter-clockwise seen from +z; skip[q] drops
 * quad q. Returns the triangle count. */
static uint32_t grid(int nx, int ny, const int *skip, double *pos, uint32_t *tri)
{
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) {
            double *p = pos + 3 * (size_t)(j * (nx + 1) + i);
            p[0] = i;
            p[1] = j;
            p[2] = 0;
        }
    uint32_t n = 0;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            if (skip && skip[j * nx + i])
                continue;
            uint32_t a = (uint32_t)(j * (nx + 1) + i), b = a + 1, c = a + (uint32_t)nx + 2,
                     d = a + (uint32_t)nx + 1;
            uint32_t q[6] = {a, b, c, a, c, d};
            memcpy(tri + 3 * (size_t)n, q, sizeof q);
            n += 2;
        }
    return n;
}

/* UV sphere: rings x segs, two poles; closed, genus 0, outward. */
static void uv_sphere(int rings, int segs, double r, double **pos, uint32_t *nv, uint32_t **tri,
                      uint32_t *nt)
{
    *nv = (uint32_t)((rings - 1) * segs + 2);
    *nt = (uint32_t)(2 * segs * (rings - 1));
    *pos = malloc(3 * (size_t)*nv * sizeof(double));
    *tri = malloc(3 * (size_t)*nt * sizeof(uint32_t));
    double *p = *pos;
    hkp_v3_set(p, 0, 0, r);
    for (int i = 1; i < rings; i++)
        for (int j = 0; j < segs; j++) {
            double th = M_PI * i / rings, ph = 2 * M_PI * j / segs;
            hkp_v3_set(p + 3 * (size_t)(1 + (i - 1) * segs + j), r * sin(th) * cos(ph),
                      r * sin(th) * sin(ph), r * cos(th));
        }
    hkp_v3_set(p + 3 * (size_t)(*nv - 1), 0, 0, -r);
    uint32_t *t = *tri, n = 0;
#define V(i, j) (uint32_t)(1 + ((i)-1) * segs + ((j) % segs))
    for (int j = 0; j < segs; j++) {
        uint32_t a[3] = {0, V(1, j), V(1, j + 1)};
        memcpy(t + 3 * n++, a, sizeof a);
    }
    for (int i = 1; i < rings - 1; i++)
        for (int j = 0; j < segs; j++) {
            uint32_t a[6] = {V(i, j), V(i + 1, j), V(i + 1, j + 1), V(i, j), V(i + 1, j + 1), V(i, j + 1)};
            memcpy(t + 3 * n, a, sizeof a);
            n += 2;
        }
    for (int j = 0; j < segs; j++) {
        uint32_t a[3] = {*nv - 1, V(rings - 1, j + 1), V(rings - 1, j)};
        memcpy(t + 3 * n++, a, sizeof a);
    }
#undef V
    assert_int_equal(n, *nt);
}

static void test_tetrahedron(void **state)
{
    (void)state;
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, 4, tet_t, 4, NULL), 0);
    hkp_topo_summary s;
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.edges, 6);
    assert_int_equal(s.boundary_edges, 0);
    assert_int_equal(s.euler, 2);
    assert_true(s.closed && s.oriented && s.edge_manifold);
    assert_int_equal(s.components_by_edge, 1);
    assert_int_equal(s.nonmanifold_vertices, 0);
    for (int i = 0; i < 12; i++)
        assert_int_not_equal(t.tri_nbr[i], HK_TOPO_NONE);
    /* neighbour symmetry */
    for (uint32_t f = 0; f < 4; f++)
        for (int k = 0; k < 3; k++) {
            uint32_t n = t.tri_nbr[3 * f + (uint32_t)k];
            int back = 0;
            for (int q = 0; q < 3; q++)
                back += t.tri_nbr[3 * n + (uint32_t)q] == f;
            assert_int_equal(back, 1);
        }
    uint32_t tc[4];
    hkp_topo_component c;
    assert_int_equal(hkp_topo_components(&t, HK_TOPO_BY_EDGE, tc), 1);
    assert_int_equal(hkp_topo_component_stats(&t, tc, 1, NULL, tet_p, &c), 0);
    assert_int_equal(c.genus, 0);
    assert_int_equal(c.vertices, 4);
    assert_true(fabs(c.area - (1.5 + sqrt(3) / 2)) < 1e-12);
    hkp_topo_free(&t);

    uint32_t bad = 0, badt[] = {0, 1, 7};
    assert_int_equal(hkp_topo_build(&t, 4, badt, 1, &bad), -1);
    assert_int_equal(bad, 0);
}

static void test_quad_loop_and_inconsistent(void **state)
{
    (void)state;
    double pos[12];
    uint32_t tri[6];
    uint32_t nt = grid(1, 1, NULL, pos, tri);
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, 4, tri, nt, NULL), 0);
    hkp_topo_loops L;
    assert_int_equal(hkp_topo_boundary_loops(&t, &L), 0);
    assert_int_equal(L.count, 1);
    assert_int_equal(L.offset[1], 4);
    assert_true(L.closed[0]);
    /* the loop follows the winding: 0 1 3 2 in grid numbering (0,1 bottom; 2,3 top) */
    uint32_t expect[4] = {0, 1, 3, 2};
    uint32_t start = 0;
    while (L.vertices[start] != 0)
        start++;
    for (int i = 0; i < 4; i++)
        assert_int_equal(L.vertices[(start + (uint32_t)i) % 4], expect[i]);
    hkp_topo_loops_free(&L);
    hkp_topo_free(&t);

    /* flip the second triangle: the shared edge becomes inconsistent */
    uint32_t x = tri[4];
    tri[4] = tri[5];
    tri[5] = x;
    assert_int_equal(hkp_topo_build(&t, 4, tri, nt, NULL), 0);
    hkp_topo_summary s;
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.inconsistent_edges, 1);
    assert_false(s.oriented);
    assert_int_equal(s.boundary_loops, 1);
    hkp_topo_free(&t);
}

static void test_nonmanifold_edge_and_bowtie(void **state)
{
    (void)state;
    /* three triangles on edge 0-1 */
    double pos[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
    uint32_t tri[] = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, 5, tri, 3, NULL), 0);
    hkp_topo_summary s;
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.nonmanifold_edges, 1);
    assert_false(s.edge_manifold);
    uint32_t e = t.tri_edge[0];
    assert_int_equal(hkp_topo_edge_valence(&t, e), 3);
    assert_int_equal(t.tri_nbr[0], HK_TOPO_NONE);
    hkp_topo_free(&t);
    (void)pos;

    /* bow-tie: two triangles sharing vertex 0 only */
    uint32_t bt[] = {0, 1, 2, 0, 3, 4};
    assert_int_equal(hkp_topo_build(&t, 5, bt, 2, NULL), 0);
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.nonmanifold_vertices, 1);
    assert_int_equal(s.components_by_edge, 2);
    assert_int_equal(s.components_by_vertex, 1);
    assert_int_equal(s.boundary_loops, 2);
    uint32_t fan[2], scratch[2];
    assert_int_equal(hkp_topo_vertex_fans(&t, 0, fan, scratch), 2);
    assert_int_equal(fan[0], 0);
    assert_int_equal(fan[1], 1);
    assert_int_equal(hkp_topo_vertex_fans(&t, 1, fan, scratch), 1);
    hkp_topo_free(&t);
}

static void test_pinched_loop(void **state)
{
    (void)state;
    /* 3x3 quads without the centre quad and the corner quad that touches it at vertex (1,1):
     * the hole and the outer border become one loop through (1,1) twice. */
    int skip[9] = {1, 0, 0, 0, 1, 0, 0, 0, 0};
    double pos[16 * 3];
    uint32_t tri[18 * 3];
    uint32_t nt = grid(3, 3, skip, pos, tri);
    assert_int_equal(nt, 14);
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, 16, tri, nt, NULL), 0);
    hkp_topo_loops L;
    assert_int_equal(hkp_topo_boundary_loops(&t, &L), 0);
    assert_int_equal(L.count, 1);
    assert_true(L.closed[0]);
    assert_int_equal(L.offset[1], 16);
    int seen5 = 0;
    for (uint32_t i = 0; i < 16; i++) {
        seen5 += L.vertices[i] == 5; /* vertex (1,1) */
        /* consecutive vertices are joined by the listed edge */
        uint32_t a = L.vertices[i], b = L.vertices[(i + 1) % 16], e = L.edges[i];
        assert_true((t.edge_v[2 * e] == a && t.edge_v[2 * e + 1] == b) ||
                    (t.edge_v[2 * e] == b && t.edge_v[2 * e + 1] == a));
    }
    assert_int_equal(seen5, 2);
    assert_int_equal(hkp_topo_nonmanifold_vertices(&t, NULL), 1);
    uint32_t tc[14];
    assert_int_equal(hkp_topo_components(&t, HK_TOPO_BY_EDGE, tc), 1);
    hkp_topo_loops_free(&L);
    hkp_topo_free(&t);
}

static void test_torus_and_sphere(void **state)
{
    (void)state;
    /* torus: a grid whose indices wrap in both directions */
    enum { N = 12, M = 8 };
    uint32_t tri[2 * N * M * 3], n = 0;
    for (uint32_t i = 0; i < N; i++)
        for (uint32_t j = 0; j < M; j++) {
            uint32_t a = i * M + j, b = ((i + 1) % N) * M + j, c = ((i + 1) % N) * M + (j + 1) % M,
                     d = i * M + (j + 1) % M;
            uint32_t q[6] = {a, b, c, a, c, d};
            memcpy(tri + 3 * n, q, sizeof q);
            n += 2;
        }
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, N * M, tri, n, NULL), 0);
    hkp_topo_summary s;
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.euler, 0);
    assert_true(s.closed && s.oriented && s.edge_manifold);
    uint32_t tc[2 * N * M];
    hkp_topo_component c;
    assert_int_equal(hkp_topo_components(&t, HK_TOPO_BY_VERTEX, tc), 1);
    assert_int_equal(hkp_topo_component_stats(&t, tc, 1, NULL, NULL, &c), 0);
    assert_int_equal(c.genus, 1);
    hkp_topo_free(&t);

    double *pos;
    uint32_t nv, nt, *st;
    uv_sphere(20, 32, 1.0, &pos, &nv, &st, &nt);
    assert_int_equal(hkp_topo_build(&t, nv, st, nt, NULL), 0);
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.euler, 2);
    assert_true(s.closed && s.oriented);
    /* determinism: a second build gives identical arrays */
    hkp_mesh_topo t2;
    assert_int_equal(hkp_topo_build(&t2, nv, st, nt, NULL), 0);
    assert_int_equal(t.edge_count, t2.edge_count);
    assert_memory_equal(t.edge_v, t2.edge_v, 2 * t.edge_count * sizeof(uint32_t));
    assert_memory_equal(t.tri_nbr, t2.tri_nbr, 3 * nt * sizeof(uint32_t));
    hkp_topo_free(&t2);
    hkp_topo_free(&t);
    free(pos);
    free(st);
}

static uint64_t rng_state(uint64_t *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return *s >> 11;
}
static double urand(uint64_t *s) { return (double)rng_state(s) / 9007199254740992.0; }

static void test_point_index(void **state)
{
    (void)state;
    enum { N = 20000 };
    double *p = malloc(3 * N * sizeof(double));
    uint64_t s = 42;
    for (int i = 0; i < 3 * N; i++)
        p[i] = urand(&s);
    /* exact duplicates: ties go to the lower index */
    memcpy(p + 3 * 100, p + 3 * 7, 3 * sizeof(double));
    hkp_point_index *ix = hkp_point_index_build(p, N);
    assert_non_null(ix);
    double d;
    assert_int_equal(hkp_point_index_nearest(ix, p + 3 * 100, INFINITY, &d), 7);
    assert_true(d == 0);
    uint32_t buf[N];
    for (int q = 0; q < 300; q++) {
        double x[3] = {urand(&s) * 1.2 - 0.1, urand(&s) * 1.2 - 0.1, urand(&s) * 1.2 - 0.1};
        uint32_t best = 0;
        double bd = INFINITY;
        for (uint32_t i = 0; i < N; i++) {
            double dd = hkp_v3_dist2(p + 3 * i, x);
            if (dd < bd) {
                bd = dd;
                best = i;
            }
        }
        assert_int_equal(hkp_point_index_nearest(ix, x, INFINITY, &d), best);
        assert_true(fabs(d - sqrt(bd)) < 1e-15);
        /* radius */
        double r = 0.05;
        uint32_t cnt = hkp_point_index_radius(ix, x, r, buf, N), bf = 0, prev = 0;
        for (uint32_t i = 0; i < N; i++)
            if (hkp_v3_dist2(p + 3 * i, x) <= r * r) {
                assert_true(bf < cnt);
                assert_int_equal(buf[bf], i); /* ascending and identical */
                bf++;
            }
        assert_int_equal(cnt, bf);
        (void)prev;
        /* max_dist below the nearest gives nothing */
        assert_int_equal(hkp_point_index_nearest(ix, x, sqrt(bd) * 0.5, NULL), HK_SPATIAL_NONE);
    }
    hkp_point_index_free(ix);
    hkp_point_index *empty = hkp_point_index_build(p, 0);
    assert_int_equal(hkp_point_index_nearest(empty, p, INFINITY, NULL), HK_SPATIAL_NONE);
    hkp_point_index_free(empty);
    free(p);
}

static void test_closest_point_triangle(void **state)
{
    (void)state;
    double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, o[3], w[3];
    double q1[3] = {0.2, 0.2, 1};
    assert_true(fabs(hkp_closest_point_triangle(q1, a, b, c, o, w) - 1) < 1e-15);
    assert_true(fabs(w[0] - 0.6) < 1e-15 && fabs(w[1] - 0.2) < 1e-15 && fabs(w[2] - 0.2) < 1e-15);
    double q2[3] = {-1, -1, 0};
    assert_true(fabs(hkp_closest_point_triangle(q2, a, b, c, o, w) - 2) < 1e-15);
    assert_true(w[0] == 1);
    double q3[3] = {1, 1, 0}; /* edge bc region, closest (0.5,0.5,0) */
    assert_true(fabs(hkp_closest_point_triangle(q3, a, b, c, o, w) - 0.5) < 1e-15);
    assert_true(fabs(w[1] - 0.5) < 1e-15 && fabs(w[2] - 0.5) < 1e-15);
    double q4[3] = {0.5, -2, 0};
    assert_true(fabs(hkp_closest_point_triangle(q4, a, b, c, o, w) - 4) < 1e-15);
    /* degenerate triangle: a segment */
    double d2[3] = {2, 0, 0};
    double q5[3] = {1, 1, 0};
    assert_true(fabs(hkp_closest_point_triangle(q5, a, b, d2, o, w) - 1) < 1e-15);
    assert_true(fabs(o[0] - 1) < 1e-15);
}

static void test_tri_index(void **state)
{
    (void)state;
    double *pos;
    uint32_t nv, nt, *tri;
    uv_sphere(24, 40, 1.0, &pos, &nv, &tri, &nt);
    hkp_tri_index *ix = hkp_tri_index_build(pos, nv, tri, nt);
    assert_non_null(ix);
    uint64_t s = 7;
    uint32_t buf[4096];
    for (int q = 0; q < 200; q++) {
        double x[3] = {urand(&s) * 4 - 2, urand(&s) * 4 - 2, urand(&s) * 4 - 2};
        double bd = INFINITY;
        for (uint32_t f = 0; f < nt; f++) {
            double o[3], w[3];
            double d = hkp_closest_point_triangle(x, pos + 3 * tri[3 * f], pos + 3 * tri[3 * f + 1],
                                                 pos + 3 * tri[3 * f + 2], o, w);
            bd = fmin(bd, d);
        }
        hkp_closest hit;
        assert_int_equal(hkp_tri_index_closest(ix, x, INFINITY, &hit), 1);
        assert_true(fabs(hit.distance - sqrt(bd)) < 1e-12);
        /* the barycentrics rebuild the point on the reported triangle */
        double r[3] = {0, 0, 0};
        for (int k = 0; k < 3; k++)
            hkp_v3_madd(r, r, pos + 3 * tri[3 * hit.triangle + (uint32_t)k], hit.bary[k]);
        assert_true(hkp_v3_dist(r, hit.point) < 1e-12);
        assert_true(fabs(hkp_v3_dist(x, hit.point) - hit.distance) < 1e-12);
        /* radius query agrees with brute force */
        double rad = sqrt(bd) + 0.1;
        uint32_t cnt = hkp_tri_index_radius(ix, x, rad, buf, 4096), bf = 0;
        for (uint32_t f = 0; f < nt; f++) {
            double o[3], w[3];
            if (hkp_closest_point_triangle(x, pos + 3 * tri[3 * f], pos + 3 * tri[3 * f + 1],
                                          pos + 3 * tri[3 * f + 2], o, w) <= rad * rad) {
                assert_int_equal(buf[bf], f);
                bf++;
            }
        }
        assert_int_equal(cnt, bf);
    }
    hkp_closest hit;
    double far[3] = {10, 0, 0};
    assert_int_equal(hkp_tri_index_closest(ix, far, 1.0, &hit), 0);
    assert_int_equal(hit.triangle, HK_SPATIAL_NONE);
    hkp_tri_index_free(ix);
    uint32_t badt[3] = {0, 1, nv};
    assert_null(hkp_tri_index_build(pos, nv, badt, 1));
    free(pos);
    free(tri);
}

static void test_u64map(void **state)
{
    (void)state;
    hkp_u64map m;
    assert_int_equal(hkp_u64map_init(&m, 1000), 0);
    for (uint32_t i = 0; i < 1000; i++)
        assert_int_equal(hkp_u64map_put(&m, (uint64_t)i * 0x100000001ull, i), i);
    for (uint32_t i = 0; i < 1000; i++) {
        assert_int_equal(hkp_u64map_put(&m, (uint64_t)i * 0x100000001ull, 5000), i);
        assert_int_equal(hkp_u64map_get(&m, (uint64_t)i * 0x100000001ull), i);
    }
    assert_int_equal(hkp_u64map_get(&m, 12345), HK_TOPO_NONE);
    assert_int_equal(m.count, 1000);
    hkp_u64map_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tetrahedron),
        cmocka_unit_test(test_quad_loop_and_inconsistent),
        cmocka_unit_test(test_nonmanifold_edge_and_bowtie),
        cmocka_unit_test(test_pinched_loop),
        cmocka_unit_test(test_torus_and_sphere),
        cmocka_unit_test(test_point_index),
        cmocka_unit_test(test_closest_point_triangle),
        cmocka_unit_test(test_tri_index),
        cmocka_unit_test(test_u64map),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
