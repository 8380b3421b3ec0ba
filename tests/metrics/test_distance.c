/* metrics.distance core: known distances between concentric spheres, zero for identical meshes,
 * colour RMS of a colour shift, the minimum-angle histogram of an equilateral grid, units and
 * defect counts. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include "hk_metrics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct tmesh {
    hk_mesh m;
} tmesh;

static void tmesh_free(tmesh *t)
{
    free(t->m.positions);
    free(t->m.colors);
    free(t->m.triangles);
    memset(t, 0, sizeof(*t));
}

/* Sphere of radius r: each icosahedron face split into n x n triangles, projected outward,
 * then turned by angle (radians) about the axis (1,2,3) so two spheres can have unrelated
 * tessellations. Edge vertices are duplicated per face (no welding needed for distances).
 * Colours are a smooth function of the direction. */
static tmesh make_sphere(double r, int n, double angle)
{
    static const double ico[12][3] = {{-1, 1.618033988749895, 0}, {1, 1.618033988749895, 0},
                                      {-1, -1.618033988749895, 0}, {1, -1.618033988749895, 0},
                                      {0, -1, 1.618033988749895}, {0, 1, 1.618033988749895},
                                      {0, -1, -1.618033988749895}, {0, 1, -1.618033988749895},
                                      {1.618033988749895, 0, -1}, {1.618033988749895, 0, 1},
                                      {-1.618033988749895, 0, -1}, {-1.618033988749895, 0, 1}};
    static const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    size_t per = (size_t)(n + 1) * (n + 2) / 2;
    tmesh t;
    memset(&t, 0, sizeof(t));
    t.m.struct_size = sizeof(hk_mesh);
    t.m.flags = HK_MESH_COLORS;
    t.m.vertex_count = (uint32_t)(20 * per);
    t.m.triangle_count = (uint32_t)(20 * (size_t)n * n);
    t.m.positions = malloc(3 * sizeof(double) * t.m.vertex_count);
    t.m.colors = malloc(3 * (size_t)t.m.vertex_count);
    t.m.triangles = malloc(3 * sizeof(uint32_t) * t.m.triangle_count);
    assert_non_null(t.m.positions);
    assert_non_null(t.m.colors);
    assert_non_null(t.m.triangles);
    double ax[3] = {1 / sqrt(14.0), 2 / sqrt(14.0), 3 / sqrt(14.0)};
    double c = cos(angle), s = sin(angle);
    uint32_t vi = 0, ti = 0;
    for (int fi = 0; fi < 20; fi++) {
        const double *A = ico[f[fi][0]], *B = ico[f[fi][1]], *C = ico[f[fi][2]];
        uint32_t base = vi;
        for (int i = 0; i <= n; i++)
            for (int j = 0; j <= n - i; j++) {
                double p[3], l = 0.0;
                for (int k = 0; k < 3; k++) {
                    p[k] = A[k] + (B[k] - A[k]) * i / n + (C[k] - A[k]) * j / n;
                    l += p[k] * p[k];
                }
                l = sqrt(l);
                for (int k = 0; k < 3; k++)
                    p[k] /= l;
                /* Rodrigues rotation */
                double d = ax[0] * p[0] + ax[1] * p[1] + ax[2] * p[2];
                double cr[3] = {ax[1] * p[2] - ax[2] * p[1], ax[2] * p[0] - ax[0] * p[2],
                                ax[0] * p[1] - ax[1] * p[0]};
                for (int k = 0; k < 3; k++) {
                    double q = p[k] * c + cr[k] * s + ax[k] * d * (1 - c);
                    t.m.positions[3 * (size_t)vi + k] = r * q;
                    t.m.colors[3 * (size_t)vi + k] = (uint8_t)(120.0 + 100.0 * q);
                }
                vi++;
            }
        /* row i starts at base + i*(n+1) - i*(i-1)/2 */
#define IDX(i, j) (base + (uint32_t)((i) * (n + 1) - (i) * ((i) - 1) / 2 + (j)))
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n - i; j++) {
                uint32_t *tr = t.m.triangles + 3 * (size_t)ti;
                tr[0] = IDX(i, j);
                tr[1] = IDX(i + 1, j);
                tr[2] = IDX(i, j + 1);
                ti++;
                if (j < n - i - 1) {
                    tr = t.m.triangles + 3 * (size_t)ti;
                    tr[0] = IDX(i + 1, j);
                    tr[1] = IDX(i + 1, j + 1);
                    tr[2] = IDX(i, j + 1);
                    ti++;
                }
            }
#undef IDX
    }
    assert_int_equal(vi, t.m.vertex_count);
    assert_int_equal(ti, t.m.triangle_count);
    return t;
}

static hkp_distance_report compare(const hk_mesh *a, const hk_mesh *b, uint32_t samples,
                                  const char *units)
{
    hkp_distance_opts o = {samples, 12345u, units, NULL};
    hkp_distance_report r;
    hkp_diag err = {{0}, NULL, NULL};
    int rc = hkp_distance_compare(a, b, &o, &r, &err);
    if (rc)
        print_error("%s\n", err.err);
    assert_int_equal(rc, 0);
    return r;
}

/* How far a tessellated sphere of radius r dips inside the true sphere, in mm: r minus the
 * smallest distance of a face plane from the centre. Every point of it lies between that
 * inradius and r, so distances between two such concentric spheres are bounded by it. */
static double depth_mm(const hk_mesh *m, double r)
{
    double in = r;
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const double *p[3];
        for (int k = 0; k < 3; k++)
            p[k] = m->positions + 3 * (size_t)m->triangles[3 * (size_t)t + k];
        double e1[3], e2[3];
        for (int k = 0; k < 3; k++) {
            e1[k] = p[1][k] - p[0][k];
            e2[k] = p[2][k] - p[0][k];
        }
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
        double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        double d = fabs(n[0] * p[0][0] + n[1] * p[0][1] + n[2] * p[0][2]) / l;
        if (d < in)
            in = d;
    }
    return (r - in) * 1000.0;
}

static void test_concentric_spheres(void **state)
{
    (void)state;
    /* Same tessellation, scaled: every face plane of B lies 2 mm (times the face's distance
     * from the centre, 1 - 1e-4) outside A's. */
    tmesh a = make_sphere(1.000, 48, 0.0), b = make_sphere(1.002, 48, 0.0);
    hkp_distance_report r = compare(&a.m, &b.m, 50000, "m");
    print_message("scaled copy: Hausdorff %.5f mean %.5f RMS %.5f (A->B %.5f, B->A %.5f) mm\n",
                  r.d.hausdorff, r.d.mean, r.d.rms, r.d.ab.max, r.d.ba.max);
    assert_true(fabs(r.d.hausdorff - 2.0) < 0.01);
    assert_true(fabs(r.d.mean - 2.0) < 0.01);
    assert_true(fabs(r.d.rms - 2.0) < 0.01);
    assert_true(fabs(r.mm_per_unit - 1000.0) < 1e-12);
    tmesh_free(&b);

    /* Unrelated tessellation (turned): a point at radius rho is at most R_other - rho and at
     * least in_other - rho from the other surface (it lies between the inscribed and the true
     * sphere), so every distance is 2 mm within the larger depth of the two tessellations. */
    b = make_sphere(1.002, 48, 0.7);
    double da = depth_mm(&a.m, 1.000), db = depth_mm(&b.m, 1.002);
    double tol = (da > db ? da : db) + 1e-6;
    r = compare(&a.m, &b.m, 50000, "m");
    print_message("turned copy: Hausdorff %.5f mean %.5f RMS %.5f mm (tolerance %.4f mm)\n",
                  r.d.hausdorff, r.d.mean, r.d.rms, tol);
    assert_true(fabs(r.d.hausdorff - 2.0) < tol);
    assert_true(fabs(r.d.mean - 2.0) < tol);
    assert_true(fabs(r.d.rms - 2.0) < tol);
    /* Both tessellations dip alike on average, so the mean and RMS are much closer. */
    assert_true(fabs(r.d.mean - 2.0) < 0.01);
    assert_true(fabs(r.d.rms - 2.0) < 0.01);
    assert_true(r.d.ab.count > 50000 && r.d.ba.count > 50000);
    tmesh_free(&a);
    tmesh_free(&b);
}

static void test_identical_is_zero(void **state)
{
    (void)state;
    tmesh a = make_sphere(1.0, 24, 0.3), b = make_sphere(1.0, 24, 0.3);
    hkp_distance_report r = compare(&a.m, &b.m, 20000, "m");
    print_message("identical: Hausdorff %.3g mm, colour RMS %.3g\n", r.d.hausdorff,
                  r.d.color_rms);
    assert_true(r.d.hausdorff < 1e-9);
    assert_true(r.d.rms < 1e-9);
    assert_true(r.d.color_rms < 1e-9);
    tmesh_free(&a);
    tmesh_free(&b);
}

static void test_color_shift(void **state)
{
    (void)state;
    tmesh a = make_sphere(1.0, 24, 0.3), b = make_sphere(1.0, 24, 0.3);
    for (size_t i = 0; i < 3 * (size_t)b.m.vertex_count; i++) {
        assert_true(b.m.colors[i] <= 245);
        b.m.colors[i] = (uint8_t)(b.m.colors[i] + 10);
    }
    hkp_distance_report r = compare(&a.m, &b.m, 20000, NULL);
    print_message("colours +10: colour RMS %.6f (A->B %.6f, B->A %.6f)\n", r.d.color_rms,
                  r.d.ab.color_rms, r.d.ba.color_rms);
    assert_true(fabs(r.d.color_rms - 10.0) < 1e-6);
    assert_true(r.units_guessed); /* extent 2 -> metres */
    assert_true(fabs(r.mm_per_unit - 1000.0) < 1e-12);
    /* Without colours on one side there is no colour figure. */
    b.m.flags = 0;
    r = compare(&a.m, &b.m, 1000, "m");
    assert_true(isnan(r.d.color_rms));
    tmesh_free(&a);
    tmesh_free(&b);
}

static void test_units(void **state)
{
    (void)state;
    /* The same spheres in millimetres: guessed as mm from the extent, still 2 mm apart. */
    tmesh a = make_sphere(1000.0, 24, 0.0), b = make_sphere(1002.0, 24, 0.0);
    hkp_distance_report r = compare(&a.m, &b.m, 20000, NULL);
    assert_true(r.units_guessed);
    assert_true(fabs(r.mm_per_unit - 1.0) < 1e-12);
    assert_true(fabs(r.d.rms - 2.0) < 0.01);
    r = compare(&a.m, &b.m, 20000, "mm");
    assert_false(r.units_guessed);
    assert_true(fabs(r.d.rms - 2.0) < 0.01);
    hkp_distance_opts o = {1000, 1, "inch", NULL};
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_distance_compare(&a.m, &b.m, &o, &r, &err), HK_ERR_INPUT);
    assert_non_null(strstr(err.err, "inch"));
    /* A bad index is named. */
    a.m.triangles[7] = a.m.vertex_count + 3;
    o.units = "mm";
    assert_int_equal(hkp_distance_compare(&a.m, &b.m, &o, &r, &err), HK_ERR_INPUT);
    print_message("error: %s\n", err.err);
    assert_non_null(strstr(err.err, "triangle 2 corner 1"));
    tmesh_free(&a);
    tmesh_free(&b);
}

/* n x n grid of equilateral triangles in the plane z = 0. */
static tmesh make_equilateral_grid(int n)
{
    tmesh t;
    memset(&t, 0, sizeof(t));
    t.m.struct_size = sizeof(hk_mesh);
    t.m.vertex_count = (uint32_t)((n + 1) * (n + 1));
    t.m.triangle_count = (uint32_t)(2 * n * n);
    t.m.positions = malloc(3 * sizeof(double) * t.m.vertex_count);
    t.m.triangles = malloc(3 * sizeof(uint32_t) * t.m.triangle_count);
    assert_non_null(t.m.positions);
    assert_non_null(t.m.triangles);
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++) {
            double *p = t.m.positions + 3 * (size_t)(j * (n + 1) + i);
            p[0] = 0.01 * (i + 0.5 * j);
            p[1] = 0.01 * (sqrt(3.0) / 2.0) * j;
            p[2] = 0.0;
        }
    uint32_t ti = 0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            uint32_t a = (uint32_t)(j * (n + 1) + i), b = a + 1, c = a + (uint32_t)(n + 1),
                     d = c + 1;
            uint32_t *tr = t.m.triangles + 3 * (size_t)ti++;
            tr[0] = a, tr[1] = b, tr[2] = c;
            tr = t.m.triangles + 3 * (size_t)ti++;
            tr[0] = b, tr[1] = d, tr[2] = c;
        }
    return t;
}

static void test_angle_histogram(void **state)
{
    (void)state;
    tmesh g = make_equilateral_grid(40);
    hkp_distance_report r = compare(&g.m, &g.m, 1000, "m");
    print_message("equilateral grid: min angle %.9f, fractions %.3f %.3f %.3f %.3f %.3f %.3f\n",
                  r.angles.min_deg, r.angles.fraction[0], r.angles.fraction[1],
                  r.angles.fraction[2], r.angles.fraction[3], r.angles.fraction[4],
                  r.angles.fraction[5]);
    assert_true(fabs(r.angles.fraction[5] - 1.0) < 1e-12);
    for (int b = 0; b < 5; b++)
        assert_true(r.angles.fraction[b] == 0.0);
    assert_true(fabs(r.angles.min_deg - 60.0) < 1e-6);
    assert_int_equal(r.nonmanifold_edges, 0);
    assert_int_equal(r.duplicate_faces, 0);

    /* Squash it to half height: every triangle then has a minimum angle of
     * atan(sqrt(3)/2 / 1.5) ~ 30 deg for the upward ones... checked against the formula. */
    for (uint32_t i = 0; i < g.m.vertex_count; i++)
        g.m.positions[3 * (size_t)i + 1] *= 0.5;
    double want = hkp_triangle_min_angle_deg(g.m.positions, g.m.positions + 3,
                                            g.m.positions + 3 * 41);
    r = compare(&g.m, &g.m, 1000, "m");
    assert_true(fabs(r.angles.min_deg - want) < 1e-9);
    int bin = (int)(want / 10.0);
    print_message("squashed: min angle %.4f deg, bin %d fraction %.3f\n", want, bin,
                  r.angles.fraction[bin]);
    assert_true(r.angles.fraction[bin] > 0.99);
    tmesh_free(&g);
}

static void test_defects(void **state)
{
    (void)state;
    tmesh g = make_equilateral_grid(4);
    /* Add a copy of triangle 0 reversed (a duplicate face) and a third triangle on edge 0-1
     * (a non-manifold edge). */
    uint32_t nt = g.m.triangle_count + 2;
    uint32_t *tr = realloc(g.m.triangles, 3 * sizeof(uint32_t) * nt);
    assert_non_null(tr);
    g.m.triangles = tr;
    uint32_t *d = tr + 3 * (size_t)g.m.triangle_count;
    d[0] = tr[0], d[1] = tr[2], d[2] = tr[1];
    d[3] = tr[0], d[4] = tr[1], d[5] = 24; /* far corner */
    g.m.triangle_count = nt;
    hkp_distance_report r = compare(&g.m, &g.m, 1000, "m");
    print_message("defects: %u non-manifold edges, %u duplicate faces\n", r.nonmanifold_edges,
                  r.duplicate_faces);
    assert_int_equal(r.duplicate_faces, 1);
    assert_true(r.nonmanifold_edges >= 1);
    tmesh_free(&g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_concentric_spheres), cmocka_unit_test(test_identical_is_zero),
        cmocka_unit_test(test_color_shift),        cmocka_unit_test(test_units),
        cmocka_unit_test(test_angle_histogram),    cmocka_unit_test(test_defects),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
