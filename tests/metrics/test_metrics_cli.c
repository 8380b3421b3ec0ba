/* `hanimkit measure A B` end to end: two concentric spheres written as PLY files (radius 1.000
 * and 1.002 m) measure 2 mm apart; A against itself measures 0; the metric names are listed. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* UV sphere with colours, ASCII PLY in metres. */
static void write_sphere(const char *path, double r, int nu, int nv)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    int nvert = nu * (nv - 1) + 2, nface = 2 * nu * (nv - 1);
    fprintf(f, "ply\nformat ascii 1.0\ncomment units m\nelement vertex %d\n"
               "property double x\nproperty double y\nproperty double z\n"
               "property uchar red\nproperty uchar green\nproperty uchar blue\n"
               "element face %d\nproperty list uchar int vertex_indices\nend_header\n",
            nvert, nface);
    const double pi = 3.14159265358979323846;
    fprintf(f, "0 0 %.17g 200 100 50\n", r);
    for (int j = 1; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            double th = pi * j / nv, ph = 2 * pi * i / nu;
            fprintf(f, "%.17g %.17g %.17g %d 100 50\n", r * sin(th) * cos(ph),
                    r * sin(th) * sin(ph), r * cos(th), 50 + (150 * j) / nv);
        }
    fprintf(f, "0 0 %.17g 200 100 50\n", -r);
    int south = nvert - 1;
    for (int i = 0; i < nu; i++)
        fprintf(f, "3 0 %d %d\n", 1 + i, 1 + (i + 1) % nu);
    for (int j = 1; j < nv - 1; j++)
        for (int i = 0; i < nu; i++) {
            int a = 1 + (j - 1) * nu + i, b = 1 + (j - 1) * nu + (i + 1) % nu;
            int c = a + nu, d = b + nu;
            fprintf(f, "3 %d %d %d\n3 %d %d %d\n", a, c, d, a, d, b);
        }
    for (int i = 0; i < nu; i++) {
        int a = 1 + (nv - 2) * nu + i, b = 1 + (nv - 2) * nu + (i + 1) % nu;
        fprintf(f, "3 %d %d %d\n", a, south, b);
    }
    fclose(f);
}

static double metric(const char *out, const char *name)
{
    char key[128];
    snprintf(key, sizeof(key), "%s: ", name);
    const char *p = strstr(out, key);
    if (!p) {
        print_error("metric %s missing in:\n%s\n", name, out);
        fail();
    }
    return strtod(p + strlen(key), NULL);
}

static void test_measure_spheres(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("metrics_cli");
    char *a = hk_path(dir, "a.ply"), *b = hk_path(dir, "b.ply");
    /* 256 x 128: the longest edge is 2 pi / 256 m, sagitta 0.075 mm; both spheres share the
     * tessellation, so the distance is 2 mm times a face's distance from the centre. */
    write_sphere(a, 1.000, 256, 128);
    write_sphere(b, 1.002, 256, 128);
    hk_cmd_result r = hk_run_hostv("measure", a, b, "--set", "measure.samples=50000", NULL);
    HK_ASSERT_EXIT(r, 0);
    print_message("%s", r.out);
    double h = metric(r.out, "hausdorff_mm"), mean = metric(r.out, "mean_mm"),
           rms = metric(r.out, "rms_mm");
    assert_true(fabs(h - 2.0) < 0.02);
    assert_true(fabs(mean - 2.0) < 0.02);
    assert_true(fabs(rms - 2.0) < 0.02);
    assert_true(metric(r.out, "a_to_b_max_mm") <= h + 1e-9);
    assert_true(metric(r.out, "b_to_a_max_mm") <= h + 1e-9);
    assert_true(metric(r.out, "color_rms") < 0.5);
    assert_true(metric(r.out, "nonmanifold_edges") == 0.0);
    assert_true(metric(r.out, "duplicate_faces") == 0.0);
    double sum = 0.0;
    const char *bins[] = {"min_angle_lt_10deg", "min_angle_10_20", "min_angle_20_30",
                          "min_angle_30_40",    "min_angle_40_50", "min_angle_50_60"};
    for (int i = 0; i < 6; i++)
        sum += metric(r.out, bins[i]);
    assert_true(fabs(sum - 1.0) < 1e-9);
    assert_true(metric(r.out, "min_angle_deg") > 0.0);
    hk_cmd_free(&r);

    r = hk_run_hostv("measure", a, a, "--set", "measure.samples=10000", NULL);
    HK_ASSERT_EXIT(r, 0);
    assert_true(metric(r.out, "hausdorff_mm") < 1e-9);
    hk_cmd_free(&r);

    /* Bad option value: rejected before anything runs. */
    r = hk_run_hostv("measure", a, b, "--set", "measure.units=inch", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "--set measure.units: stage 'measure' option 'units': 'inch' is "
                              "not one of ");
    assert_null(strstr(r.err, "usage:"));
    hk_cmd_free(&r);
    free(a);
    free(b);
    hk_tmpdir_remove(dir);
}

/* SIGINT while metrics.distance measures a body against its reference: the stage itself stops
 * (#13), exit 1, the earlier output kept and nothing new. */
static void test_distance_cancel_polled(void **state)
{
    (void)state;
    hk_assert_cancel_polled("distance_cancel",
                            "hanimkit: 1\noutputs:\n  mesh: d.ply\nstages:\n"
                            "  - id: synth.body\n  - id: metrics.distance\n"
                            "  - id: write.ply\n    options: {path: \"${output.mesh}\"}\n",
                            "metrics.distance", "d.ply", NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_measure_spheres),
                                       cmocka_unit_test(test_distance_cancel_polled)};
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
