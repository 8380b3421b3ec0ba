/* hk_isosurface: closed, oriented, manifold level sets on analytic fields. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "hk_testutil.h"

#include "hk_isosurface.h"
#include "mesh_check.h"

static float *sphere_grid(hkp_iso_grid *g, uint32_t n, double r, double cx)
{
    float *v = malloc((size_t)n * n * n * sizeof *v);
    double h = 2.4 * r / (n - 1);
    for (int a = 0; a < 3; a++) {
        g->n[a] = n;
        g->origin[a] = -1.2 * r;
        g->spacing[a] = h;
    }
    g->origin[0] += cx;
    for (uint32_t k = 0; k < n; k++)
        for (uint32_t j = 0; j < n; j++)
            for (uint32_t i = 0; i < n; i++) {
                double x = g->origin[0] + h * i - cx, y = g->origin[1] + h * j,
                       z = g->origin[2] + h * k;
                v[((size_t)k * n + j) * n + i] = (float)(sqrt(x * x + y * y + z * z) - r);
            }
    g->values = v;
    return v;
}

static void test_sphere(void **state)
{
    (void)state;
    hkp_iso_grid g;
    float *v = sphere_grid(&g, 48, 1.0, 0.3);
    hk_mesh *m;
    assert_int_equal(hkp_isosurface_extract(&g, 0.0f, &hkp_mesh_malloc, 0, &m, NULL), HK_OK);
    mesh_stats st = mesh_check(m->positions, m->vertex_count, m->triangles, m->triangle_count);
    assert_true(st.edge_manifold && st.oriented);
    assert_int_equal(st.degenerate, 0);
    assert_int_equal(st.unreferenced, 0);
    assert_int_equal(st.boundary_edges, 0);
    assert_int_equal(st.components, 1);
    assert_int_equal(st.euler, 2);
    /* the counting pass alone gives what was built */
    uint32_t cv = 0, ct = 0;
    assert_int_equal(hkp_isosurface_count(&g, 0.0f, &cv, &ct, NULL), HK_OK);
    assert_int_equal(cv, m->vertex_count);
    assert_int_equal(ct, m->triangle_count);
    double exact = 4.0 / 3.0 * 3.14159265358979;
    assert_true(st.volume > 0.97 * exact && st.volume < 1.01 * exact);
    /* every vertex on the sphere within a fraction of the spacing */
    for (uint32_t i = 0; i < m->vertex_count; i++) {
        const double *p = m->positions + 3 * (size_t)i;
        double r = sqrt((p[0] - 0.3) * (p[0] - 0.3) + p[1] * p[1] + p[2] * p[2]);
        assert_true(fabs(r - 1.0) < 0.3 * g.spacing[0]);
    }
    free(m);
    free(v);
}

static void test_touching_border_and_torus(void **state)
{
    (void)state;
    /* a torus cut by the grid border is still closed (virtual outside padding) */
    uint32_t n = 40;
    float *v = malloc((size_t)n * n * n * sizeof *v);
    hkp_iso_grid g = {{n, n, n}, {-1.0, -1.0, -0.3}, {2.0 / (n - 1), 2.0 / (n - 1), 0.6 / (n - 1)},
                     v};
    for (uint32_t k = 0; k < n; k++)
        for (uint32_t j = 0; j < n; j++)
            for (uint32_t i = 0; i < n; i++) {
                double x = g.origin[0] + g.spacing[0] * i, y = g.origin[1] + g.spacing[1] * j,
                       z = g.origin[2] + g.spacing[2] * k;
                double q = sqrt(x * x + y * y) - 0.6;
                v[((size_t)k * n + j) * n + i] = (float)(sqrt(q * q + z * z) - 0.35);
            }
    hk_mesh *m;
    assert_int_equal(hkp_isosurface_extract(&g, 0.0f, &hkp_mesh_malloc, 0, &m, NULL), HK_OK);
    mesh_stats st = mesh_check(m->positions, m->vertex_count, m->triangles, m->triangle_count);
    assert_true(st.edge_manifold && st.oriented);
    assert_int_equal(st.boundary_edges, 0);
    assert_int_equal(st.components, 1);
    assert_int_equal(st.euler, 0); /* genus 1 */
    assert_true(st.volume > 0);
    free(m);

    /* exact zeros at samples: still non-degenerate and manifold */
    for (size_t i = 0; i < (size_t)n * n * n; i++)
        v[i] = (float)((int)(v[i] * 20.0f)) / 20.0f;
    assert_int_equal(hkp_isosurface_extract(&g, 0.0f, &hkp_mesh_malloc, 0, &m, NULL), HK_OK);
    st = mesh_check(m->positions, m->vertex_count, m->triangles, m->triangle_count);
    assert_true(st.edge_manifold && st.oriented);
    assert_int_equal(st.degenerate, 0);
    assert_int_equal(st.boundary_edges, 0);
    free(m);
    free(v);
}

static void test_bad_input(void **state)
{
    (void)state;
    float v[8] = {1, 1, 1, 1, 1, 1, 1, 0};
    v[3] = (float)NAN;
    hkp_iso_grid g = {{2, 2, 2}, {0, 0, 0}, {1, 1, 1}, v};
    hk_mesh *m;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_isosurface_extract(&g, 0.5f, &hkp_mesh_malloc, 0, &m, &err), HK_ERR_INPUT);
    assert_non_null(strstr(err.err, "sample 1,1,0"));
    assert_null(m);
    g.spacing[1] = 0;
    v[3] = 1;
    assert_int_equal(hkp_isosurface_extract(&g, 0.5f, &hkp_mesh_malloc, 0, &m, &err), HK_ERR_INPUT);
    free(m);
    /* a single inside sample makes a closed octahedron-like cell cluster */
    g.spacing[1] = 1;
    for (int i = 0; i < 8; i++)
        v[i] = 1;
    v[0] = 0;
    assert_int_equal(hkp_isosurface_extract(&g, 0.5f, &hkp_mesh_malloc, 0, &m, &err), HK_OK);
    mesh_stats st = mesh_check(m->positions, m->vertex_count, m->triangles, m->triangle_count);
    assert_true(m->triangle_count > 0);
    assert_true(st.edge_manifold && st.oriented);
    assert_int_equal(st.boundary_edges, 0);
    assert_int_equal(st.euler, 2);
    assert_true(st.volume > 0);
    free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere),
        cmocka_unit_test(test_touching_border_and_torus),
        cmocka_unit_test(test_bad_input),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
