/* holefill end to end through the host: the fill pipeline on the synthetic body, and every
 * shared body closed after clean -> simplify -> fill. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_io.h"
#include "hk_testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The value of metric "name" in a JSON report: the number after "value": following "name". */
static double metric(const char *report, const char *name)
{
    char key[160];
    snprintf(key, sizeof key, "\"%s\":", name);
    const char *p = strstr(report, key);
    if (!p) {
        print_error("metric %s not in report\n", name);
        fail();
    }
    p = strstr(p, "\"value\":");
    assert_non_null(p);
    return strtod(p + strlen("\"value\":"), NULL);
}

/* Volume in m3 of a closed mesh read back from a PLY (divergence theorem; mm when the mesh
 * spans more than 100 units). */
static double ply_volume_m3(const char *path)
{
    hkp_ply_read_opts po = {0, 0};
    hk_mesh *im;
    hkp_io_read_info im_info;
    hkp_diag dg;
    memset(&dg, 0, sizeof dg);
    if (hkp_ply_read_file(path, &po, &hkp_mesh_malloc, &im, &im_info, &dg))
        fail_msg("%s: %s", path, dg.err);
    const double *p = im->positions;
    double vol = 0, zmin = p[2], zmax = p[2];
    for (uint32_t v = 0; v < im->vertex_count; v++) {
        zmin = p[3 * v + 2] < zmin ? p[3 * v + 2] : zmin;
        zmax = p[3 * v + 2] > zmax ? p[3 * v + 2] : zmax;
    }
    for (uint32_t t = 0; t < im->triangle_count; t++) {
        const double *a = p + 3 * im->triangles[3 * t], *b = p + 3 * im->triangles[3 * t + 1],
                     *c = p + 3 * im->triangles[3 * t + 2];
        vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
    }
    free(im);
    return zmax - zmin > 100 ? vol * 1e-9 : vol;
}

static void test_fill_pipeline_synth(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("holefill_synth");
    char *rep = hk_path(dir, "r.json");
    char pipe[1024];
    snprintf(pipe, sizeof pipe, "%s/pipelines/fill.yaml", HK_TEST_SOURCE_DIR);
    hk_cmd_result r = hk_run_hostv("run", pipe, "-o", dir, "--report", rep, "--set",
                                   "metrics.closed.require=true", "--set",
                                   "metrics.closed.require_genus=0", NULL);
    HK_ASSERT_EXIT(r, 0);
    char *out = hk_path(dir, "filled.ply");
    assert_true(hk_file_exists(out));
    char *js = hk_read_file(rep, NULL);
    assert_non_null(js);
    assert_true(metric(js, "holefill.liepa.holes_filled") > 0);
    assert_true(metric(js, "holefill.liepa.holes_left") == 0);
    assert_true(metric(js, "metrics.closed.watertight") == 1);
    assert_true(metric(js, "metrics.closed.boundary_loops") == 0);
    free(js);
    free(out);
    hk_cmd_free(&r);
    free(rep);
    hk_tmpdir_remove(dir);
}

/* The option reaches the core through the host: same pipeline with fair_curvature on, still
 * closed genus 0 (its accuracy is the core test's and the benchmark's business). */
static void test_fill_pipeline_fair_curvature(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("holefill_curv");
    char *rep = hk_path(dir, "r.json");
    char pipe[1024];
    snprintf(pipe, sizeof pipe, "%s/pipelines/fill.yaml", HK_TEST_SOURCE_DIR);
    hk_cmd_result r = hk_run_hostv("run", pipe, "-o", dir, "--report", rep, "--set",
                                   "holefill.liepa.fair_curvature=true", "--set",
                                   "metrics.closed.require=true", "--set",
                                   "metrics.closed.require_genus=0", NULL);
    HK_ASSERT_EXIT(r, 0);
    char *js = hk_read_file(rep, NULL);
    assert_non_null(js);
    assert_true(metric(js, "holefill.liepa.holes_filled") > 0);
    assert_true(metric(js, "metrics.closed.watertight") == 1);
    free(js);
    hk_cmd_free(&r);
    /* a misspelt value is refused, so the option really is parsed as a bool */
    r = hk_run_hostv("run", pipe, "-o", dir, "--set", "holefill.liepa.fair_curvature=maybe", NULL);
    HK_ASSERT_EXIT(r, 1);
    assert_string_equal(r.err, "hanimkit: error: --set holefill.liepa.fair_curvature: stage "
                               "'holefill.liepa' option 'fair_curvature': 'maybe' is not a "
                               "boolean; expected true or false\n");
    hk_cmd_free(&r);
    /* fair_areas: mixed reaches the core and still closes; an unknown choice is refused */
    r = hk_run_hostv("run", pipe, "-o", dir, "--report", rep, "--set",
                     "holefill.liepa.fair_areas=mixed", "--set", "metrics.closed.require=true",
                     "--set", "metrics.closed.require_genus=0", NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    r = hk_run_hostv("run", pipe, "-o", dir, "--set", "holefill.liepa.fair_areas=voronoi", NULL);
    HK_ASSERT_EXIT(r, 1);
    assert_string_equal(r.err, "hanimkit: error: --set holefill.liepa.fair_areas: stage "
                               "'holefill.liepa' option 'fair_areas': 'voronoi' is not one of "
                               "barycentric|mixed\n");
    hk_cmd_free(&r);
    free(rep);
    hk_tmpdir_remove(dir);
}

static const char *k_body_pipeline =
    "hanimkit: 1\n"
    "name: fill_test\n"
    "description: clean, simplify, fill, check closed and measure against the truth\n"
    "inputs:\n"
    "  mesh: {required: true, help: scan}\n"
    "  truth: {required: true, help: clean surface}\n"
    "outputs:\n"
    "  filled: filled.ply\n"
    "stages:\n"
    "  - id: read.ply\n"
    "    options: {path: \"${input.mesh}\"}\n"
    "  - id: clean.mesh\n"
    "  - id: simplify.qem\n"
    "    options: {target_faces: 60000}\n"
    "  - id: holefill.liepa\n"
    "  - id: colour.transfer\n"
    "  - id: metrics.closed\n"
    "    options: {require: true, require_genus: 0}\n"
    "  - id: metrics.patch_error\n"
    "    options: {truth: \"${input.truth}\", report_patches: 0}\n"
    "  - id: write.ply\n"
    "    options: {path: \"${output.filled}\"}\n";

static void test_shared_bodies_closed(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    const char *bodies[] = {"avg_female",       "avg_male",           "heavy_male",
                            "tall_thin_female", "short_muscular_male", "armsdown_female_ascii"};
    char *dir = hk_tmpdir("holefill_bodies");
    char *pipe = hk_path(dir, "fill_test.yaml");
    assert_int_equal(hk_write_file(pipe, k_body_pipeline), 0);
    for (size_t b = 0; b < sizeof bodies / sizeof bodies[0]; b++) {
        char mesh[1024], truth[1024], mi[1100], ti[1100], odir[1024], rep[1100];
        snprintf(mesh, sizeof mesh, "%s/bodies/%s/scan.ply", data, bodies[b]);
        snprintf(truth, sizeof truth, "%s/bodies/%s/clean.ply", data, bodies[b]);
        /* with ../shared present every body must be there: a missing one is a failure */
        if (!hk_file_exists(mesh) || !hk_file_exists(truth))
            fail_msg("%s or %s is missing", mesh, truth);
        snprintf(mi, sizeof mi, "mesh=%s", mesh);
        snprintf(ti, sizeof ti, "truth=%s", truth);
        snprintf(odir, sizeof odir, "%s/%s", dir, bodies[b]);
        snprintf(rep, sizeof rep, "%s/%s.json", dir, bodies[b]);
        hk_cmd_result r =
            hk_run_hostv("run", pipe, "-i", mi, "-i", ti, "-o", odir, "--report", rep, NULL);
        HK_ASSERT_EXIT(r, 0);
        char *js = hk_read_file(rep, NULL);
        assert_non_null(js);
        double rms = metric(js, "metrics.patch_error.patch_rms_mm");
        double mx = metric(js, "metrics.patch_error.patch_max_mm");
        print_message("%s: closed genus 0; %g holes filled; patch rms %.2f mm, max %.2f mm\n",
                      bodies[b], metric(js, "holefill.liepa.holes_filled"), rms, mx);
        assert_true(metric(js, "metrics.closed.components") == 1);
        assert_true(rms < 5.0); /* scan noise alone is 0.7 mm */
        /* the closed result holds the body's volume: checks.json measured the closed truth */
        char filled[1100];
        snprintf(filled, sizeof filled, "%s/filled.ply", odir);
        double vol = ply_volume_m3(filled), known = hk_shared_body_volume_m3(bodies[b]);
        print_message("%s: volume %.5f m3, clean.ply %.5f m3 (%+.2f%%)\n", bodies[b], vol, known,
                      100.0 * (vol - known) / known);
        assert_true(known > 0);
        assert_true(fabs(vol - known) < 0.01 * known);
        free(js);
        hk_cmd_free(&r);
    }
    free(pipe);
    hk_tmpdir_remove(dir);
}

/* SIGINT once clean.mesh, holefill.liepa or colour.transfer has started: the stage itself stops (status
 * "cancelled" in the report), exit 1, nothing written. */
static void test_cancel_polled(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("holefill_cancel");
    char *pl = hk_path(dir, "p.yaml"), *rep = hk_path(dir, "r.json"), *out = hk_path(dir, "out");
    assert_int_equal(hk_write_file(pl, "hanimkit: 1\noutputs:\n  mesh: f.ply\nstages:\n"
                                       "  - id: synth.body\n    options: {target_triangles: "
                                       "400000}\n  - id: clean.mesh\n  - id: holefill.liepa\n"
                                       "  - id: colour.transfer\n"
                                       "  - id: write.ply\n    options: {path: \"${output.mesh}\"}\n"),
                     0);
    const char *stages[3] = {"clean.mesh", "holefill.liepa", "colour.transfer"};
    for (int k = 0; k < 3; k++) {
        char when[128], want[128];
        snprintf(when, sizeof when, "running stage '%s'", stages[k]);
        snprintf(want, sizeof want, "hanimkit: error: stage '%s' was cancelled\n", stages[k]);
        const char *args[] = {"run", pl, "-v", "-o", out, "--report", rep, NULL};
        hk_cmd_result r = hk_run_host_interrupted(when, args);
        HK_ASSERT_EXIT(r, 1);
        HK_ASSERT_CONTAINS(r.err, want);
        hk_cmd_free(&r);
        char *js = hk_read_file(rep, NULL);
        assert_non_null(js);
        char st[32];
        assert_int_equal(hk_report_stage_status(js, stages[k], st, sizeof st), 0);
        assert_string_equal(st, "cancelled");
        free(js);
        char *ply = hk_path(out, "f.ply");
        assert_false(hk_file_exists(ply));
        free(ply);
    }
    free(pl);
    free(rep);
    free(out);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fill_pipeline_synth),
        cmocka_unit_test(test_fill_pipeline_fair_curvature),
        cmocka_unit_test(test_shared_bodies_closed),
        cmocka_unit_test(test_cancel_polled),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
