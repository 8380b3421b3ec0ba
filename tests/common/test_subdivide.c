/* hkp_loop_subdivide: counts, topology, orientation and Loop's weights on an icosahedron (radii
 * known in closed form), exact midpoint refinement and straight borders on a planar grid, affine
 * invariance, bad input. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include "hk_geom.h"
#include "hk_mesh_topo.h"
#include "hk_subdivide.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* results: one malloc'd block each, released with free() */
static const hkp_mesh_alloc sd_alloc = {hkp_mesh_new_malloc, NULL, hkp_mesh_release_malloc};

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Unit icosahedron; faces found as the vertex triples at edge distance, wound outwards. */
static void icosahedron(double pos[36], uint32_t tri[60])
{
    const double g = (1.0 + sqrt(5.0)) / 2.0;
    int k = 0;
    for (int s1 = -1; s1 <= 1; s1 += 2)
        for (int s2 = -1; s2 <= 1; s2 += 2) {
            double q[3][3] = {{0, s1, s2 * g}, {s1, s2 * g, 0}, {s2 * g, 0, s1}};
            for (int i = 0; i < 3; i++, k++) {
                hkp_v3_copy(pos + 3 * k, q[i]);
                hkp_v3_normalize(pos + 3 * k);
            }
        }
    double edge2 = INFINITY;
    for (int j = 1; j < 12; j++) {
        double d = hkp_v3_dist2(pos, pos + 3 * j);
        edge2 = d < edge2 ? d : edge2;
    }
    uint32_t n = 0;
    for (uint32_t a = 0; a < 12; a++)
        for (uint32_t b = a + 1; b < 12; b++)
            for (uint32_t c = b + 1; c < 12; c++) {
                const double *pa = pos + 3 * a, *pb = pos + 3 * b, *pc = pos + 3 * c;
                if (fabs(hkp_v3_dist2(pa, pb) - edge2) > 1e-9 ||
                    fabs(hkp_v3_dist2(pb, pc) - edge2) > 1e-9 ||
                    fabs(hkp_v3_dist2(pc, pa) - edge2) > 1e-9)
                    continue;
                double nrm[3];
                hkp_tri_cross(nrm, pa, pb, pc);
                int out = hkp_v3_dot(nrm, pa) > 0;
                uint32_t t[3] = {a, out ? b : c, out ? c : b};
                assert_true(n < 20);
                memcpy(tri + 3 * n++, t, sizeof t);
            }
    assert_int_equal(n, 20);
}

static void check_closed(const hk_mesh *m, int64_t euler)
{
    hkp_mesh_topo t;
    hkp_topo_summary s;
    assert_int_equal(hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL), 0);
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_true(s.closed && s.oriented && s.edge_manifold);
    assert_int_equal(s.nonmanifold_vertices, 0);
    assert_int_equal(s.degenerate_triangles, 0);
    assert_int_equal(s.components_by_edge, 1);
    assert_int_equal(s.euler, euler);
    assert_int_equal(s.referenced_vertices, m->vertex_count);
    hkp_topo_free(&t);
}

static double volume(const hk_mesh *m)
{
    double o[3] = {0, 0, 0}, v = 0;
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *c = m->triangles + 3 * t;
        v += hkp_tet_volume(o, m->positions + 3 * c[0], m->positions + 3 * c[1],
                           m->positions + 3 * c[2]);
    }
    return v;
}

static void test_icosahedron(void **state)
{
    (void)state;
    double pos[36];
    uint32_t tri[60];
    icosahedron(pos, tri);
    hk_mesh *a, *b, *c;
    assert_int_equal(hkp_loop_subdivide(pos, 12, tri, 20, &sd_alloc, &a), 0);
    assert_int_equal(a->vertex_count, 42);
    assert_int_equal(a->triangle_count, 80);
    check_closed(a, 2);
    assert_true(volume(a) > 0);

    /* Closed forms on the unit icosahedron (adjacent vertices at cos = 1/sqrt5): an old vertex
     * of valence 5 moves to 1 - 5 beta (1 - 1/sqrt5); an edge vertex lies on its edge's
     * bisector at 3/8 |a+b| + 1/8 * 2 (2/sqrt5) / |a+b|. */
    double s5 = 1.0 / sqrt(5.0), cb = 0.375 + 0.25 * cos(2 * M_PI / 5);
    double beta = (0.625 - cb * cb) / 5.0;
    double r_old = 1.0 - 5.0 * beta * (1.0 - s5);
    double sab = sqrt(2.0 + 2.0 * s5), r_edge = 0.375 * sab + 0.25 * 2.0 * s5 / sab;
    for (uint32_t v = 0; v < 42; v++) {
        const double *p = a->positions + 3 * v;
        assert_true(fabs(hkp_v3_len(p) - (v < 12 ? r_old : r_edge)) < 1e-12);
        if (v < 12) { /* old vertices keep their direction */
            double d[3];
            hkp_v3_scale(d, p, 1.0 / hkp_v3_len(p));
            assert_true(hkp_v3_dist(d, pos + 3 * v) < 1e-12);
        }
    }

    /* Further steps: counts 42 -> 162 -> 642, closed. Every new vertex is a convex combination
     * of old ones (all weights >= 0), so the largest radius never grows; the mesh shrinks
     * towards the limit surface, which stays close to a sphere. */
    assert_int_equal(hkp_loop_subdivide(a->positions, a->vertex_count, a->triangles,
                                       a->triangle_count, &sd_alloc, &b), 0);
    assert_int_equal(b->vertex_count, 162);
    assert_int_equal(b->triangle_count, 320);
    check_closed(b, 2);
    assert_int_equal(hkp_loop_subdivide(b->positions, b->vertex_count, b->triangles,
                                       b->triangle_count, &sd_alloc, &c), 0);
    assert_int_equal(c->vertex_count, 642);
    assert_int_equal(c->triangle_count, 1280);
    check_closed(c, 2);
    const hk_mesh *ms[3] = {a, b, c};
    double prev_hi = 1.0, prev_mean = 1.0, spread = 0;
    for (int i = 0; i < 3; i++) {
        double lo = INFINITY, hi = 0, mean = 0;
        for (uint32_t v = 0; v < ms[i]->vertex_count; v++) {
            double r = hkp_v3_len(ms[i]->positions + 3 * v);
            lo = r < lo ? r : lo;
            hi = r > hi ? r : hi;
            mean += r / ms[i]->vertex_count;
        }
        assert_true(hi <= prev_hi + 1e-15);
        assert_true(mean < prev_mean && mean > 0.65);
        prev_hi = hi;
        prev_mean = mean;
        spread = (hi - lo) / mean;
    }
    assert_true(spread < 0.02); /* measured 0.94% after three steps */
    free(a);
    free(b);
    free(c);
}

/* n x n unit quads in z = 0, two triangles each, counter-clockwise from +z. */
static void grid(int n, double *pos, uint32_t *tri)
{
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++)
            hkp_v3_set(pos + 3 * (j * (n + 1) + i), i, j, 0);
    uint32_t k = 0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            uint32_t a = (uint32_t)(j * (n + 1) + i), b = a + 1, c = a + (uint32_t)n + 2,
                     d = a + (uint32_t)n + 1;
            uint32_t q[6] = {a, b, c, a, c, d};
            memcpy(tri + 6 * k++, q, sizeof q);
        }
}

static void test_grid(void **state)
{
    (void)state;
    enum { N = 4, NV = (N + 1) * (N + 1), NT = 2 * N * N };
    double pos[3 * NV];
    uint32_t tri[3 * NT];
    grid(N, pos, tri);
    hk_mesh *m;
    assert_int_equal(hkp_loop_subdivide(pos, NV, tri, NT, &sd_alloc, &m), 0);
    assert_int_equal(m->triangle_count, 4 * NT);
    /* V + E of the grid: E = 3 N^2 + 2 N */
    assert_int_equal(m->vertex_count, NV + 3 * N * N + 2 * N);
    hkp_mesh_topo t;
    hkp_topo_summary s;
    assert_int_equal(hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL), 0);
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.boundary_loops, 1);
    assert_int_equal(s.boundary_edges, 2 * 4 * N);
    assert_int_equal(s.euler, 1);
    assert_true(s.oriented && s.edge_manifold);
    hkp_topo_free(&t);
    for (uint32_t v = 0; v < m->vertex_count; v++)
        assert_true(m->positions[3 * v + 2] == 0.0);
    /* A regular planar lattice is refined at exact midpoints and its old vertices stay, except
     * the two corners of valence 2 and 3 on the border ... */
    for (uint32_t v = 0; v < NV; v++) {
        int i = (int)v % (N + 1), j = (int)v / (N + 1);
        int corner = (i == 0 || i == N) && (j == 0 || j == N);
        if (!corner) {
            assert_true(hkp_v3_dist(m->positions + 3 * v, pos + 3 * v) < 1e-14);
        }
    }
    /* ... which follow the border rule 3/4 v + 1/8 (both border neighbours). */
    assert_true(fabs(m->positions[0] - 0.125) < 1e-14 && fabs(m->positions[1] - 0.125) < 1e-14);
    hkp_mesh_topo t0;
    assert_int_equal(hkp_topo_build(&t0, NV, tri, NT, NULL), 0);
    for (uint32_t e = 0; e < t0.edge_count; e++) {
        const double *pa = pos + 3 * t0.edge_v[2 * e], *pb = pos + 3 * t0.edge_v[2 * e + 1];
        double mid[3];
        hkp_v3_add(mid, pa, pb);
        hkp_v3_scale(mid, mid, 0.5);
        assert_true(hkp_v3_dist(m->positions + 3 * (NV + e), mid) < 1e-14);
    }
    hkp_topo_free(&t0);
    free(m);
}

static void test_affine_invariance(void **state)
{
    (void)state;
    /* An irregular bumpy sheet with a hole, so every rule is used. */
    enum { N = 6, NV = (N + 1) * (N + 1), NT = 2 * N * N };
    double pos[3 * NV], moved[3 * NV];
    uint32_t tri[3 * NT], kept[3 * NT], nk = 0;
    grid(N, pos, tri);
    for (uint32_t v = 0; v < NV; v++)
        pos[3 * v + 2] = 0.3 * sin(1.7 * pos[3 * v]) * cos(0.9 * pos[3 * v + 1]) + 0.01 * v;
    for (uint32_t q = 0; q < NT / 2; q++)
        if (q != 14 && q != 15)
            memcpy(kept + 6 * nk++, tri + 6 * q, 6 * sizeof(uint32_t));
    nk *= 2;
    const double A[16] = {0.8, -0.3, 0.2, 1.5, 0.4, 1.1, -0.6, -2.0, 0.1, 0.5, 0.9, 0.25,
                          0,   0,    0,   1};
    for (uint32_t v = 0; v < NV; v++)
        hkp_m4_mul_point(moved + 3 * v, A, pos + 3 * v);
    hk_mesh *m1, *m2;
    assert_int_equal(hkp_loop_subdivide(pos, NV, kept, nk, &sd_alloc, &m1), 0);
    assert_int_equal(hkp_loop_subdivide(moved, NV, kept, nk, &sd_alloc, &m2), 0);
    assert_int_equal(m1->vertex_count, m2->vertex_count);
    assert_memory_equal(m1->triangles, m2->triangles, 3 * (size_t)m1->triangle_count * 4);
    for (uint32_t v = 0; v < m1->vertex_count; v++) {
        double p[3];
        hkp_m4_mul_point(p, A, m1->positions + 3 * v);
        assert_true(hkp_v3_dist(p, m2->positions + 3 * v) < 1e-12);
    }
    hkp_mesh_topo t;
    hkp_topo_summary s;
    assert_int_equal(hkp_topo_build(&t, m1->vertex_count, m1->triangles, m1->triangle_count, NULL), 0);
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.boundary_loops, 2);
    hkp_topo_free(&t);
    free(m1);
    free(m2);
}

static void test_bad_input(void **state)
{
    (void)state;
    double pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint32_t rep[3] = {0, 1, 1}, far[3] = {0, 1, 3};
    hk_mesh *m;
    assert_int_equal(hkp_loop_subdivide(pos, 3, rep, 1, &sd_alloc, &m), -1);
    assert_null(m);
    assert_int_equal(hkp_loop_subdivide(pos, 3, far, 1, &sd_alloc, &m), -1);
    free(m);
    assert_int_equal(hkp_loop_subdivide(pos, 3, rep, 0, &sd_alloc, &m), 0);
    assert_int_equal(m->vertex_count, 3);
    assert_int_equal(m->triangle_count, 0);
    free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_icosahedron),
        cmocka_unit_test(test_grid),
        cmocka_unit_test(test_affine_invariance),
        cmocka_unit_test(test_bad_input),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
