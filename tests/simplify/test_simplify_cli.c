/* simplify through the real host: the stages are listed, and pipelines/simplify.yaml
 * (read.ply -> simplify.qem -> metrics.distance -> write.ply) on a shared scan gives 50000
 * faces +-1% and reports the distances to the original scan. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_io.h"
#include "hk_testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void test_plugins_listed(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("plugins", NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "simplify.qem");
    HK_ASSERT_CONTAINS(r.out, "simplify.cluster");
    hk_cmd_free(&r);
}

static void test_pipeline_on_scan(void **state)
{
    (void)state;
    const char *shared = hk_shared_data_dir();
    if (!shared)
        HK_SKIP_NO_SHARED();
    char scan[1024], pipe[1024];
    snprintf(scan, sizeof(scan), "%s/bodies/avg_female/scan.ply", shared);
    snprintf(pipe, sizeof(pipe), "%s/pipelines/simplify.yaml", HK_TEST_SOURCE_DIR);
    char *dir = hk_tmpdir("simplify_cli");
    char in_arg[1100];
    snprintf(in_arg, sizeof(in_arg), "mesh=%s", scan);
    char *report = hk_path(dir, "report.json");
    hk_cmd_result r = hk_run_hostv("run", pipe, "-i", in_arg, "-o", dir, "--report", report, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    /* metrics.distance (label simplify) measured the result against the original scan. */
    char *json = hk_read_file(report, NULL);
    assert_non_null(json);
    HK_ASSERT_CONTAINS(json, "simplify.rms_mm");
    HK_ASSERT_CONTAINS(json, "simplify.hausdorff_mm");
    HK_ASSERT_CONTAINS(json, "simplify.color_rms");
    HK_ASSERT_CONTAINS(json, "simplify.min_angle_50_60");
    free(json);
    free(report);
    char *out = hk_path(dir, "simplified.ply");
    hk_mesh *m;
    hkp_io_read_info m_info;
    hkp_diag diag = {{0}, NULL, NULL};
    hkp_ply_read_opts ro = {1, 1};
    if (hkp_ply_read_file(out, &ro, &hkp_mesh_malloc, &m, &m_info, &diag)) {
        print_error("%s\n", diag.err);
        fail();
    }
    print_message("simplified.ply: %u vertices, %u faces\n", m->vertex_count, m->triangle_count);
    assert_true(m->triangle_count >= 49500 && m->triangle_count <= 50500);
    assert_true(m->flags & HK_MESH_COLORS);
    free(m);
    free(out);

    /* Bad option value: a clear error and exit 1. */
    r = hk_run_hostv("run", pipe, "-i", in_arg, "-o", dir, "--set", "simplify.qem.ratio=2", NULL);
    HK_ASSERT_EXIT(r, 1);
    assert_string_equal(r.err, "hanimkit: error: --set simplify.qem.ratio: stage 'simplify.qem' "
                               "option 'ratio': 2 is out of range; expected 0 to 1\n");
    hk_cmd_free(&r);
    hk_tmpdir_remove(dir);
}

/* SIGINT while simplify.qem runs: the stage itself stops (its status in the report is
 * "cancelled", not "ok" followed by the host's check), the run ends 1 with nothing written. */
static void test_cancel_polled(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("simplify_cancel");
    char *pl = hk_path(dir, "p.yaml"), *rep = hk_path(dir, "r.json"), *out = hk_path(dir, "out");
    for (int greedy = 0; greedy < 2; greedy++) {
        char text[1024];
        snprintf(text, sizeof text,
                 "hanimkit: 1\noutputs:\n  mesh: s.ply\nstages:\n  - id: synth.body\n"
                 "    options: {target_triangles: 400000}\n  - id: simplify.qem\n"
                 "    options: {target_faces: 1000, strategy: %s}\n  - id: write.ply\n"
                 "    options: {path: \"${output.mesh}\"}\n",
                 greedy ? "greedy" : "passes");
        assert_int_equal(hk_write_file(pl, text), 0);
        const char *args[] = {"run", pl, "-v", "-o", out, "--report", rep, NULL};
        hk_cmd_result r = hk_run_host_interrupted("running stage 'simplify.qem'", args);
        HK_ASSERT_EXIT(r, 1);
        HK_ASSERT_CONTAINS(r.err, "hanimkit: error: stage 'simplify.qem' was cancelled\n");
        hk_cmd_free(&r);
        char *js = hk_read_file(rep, NULL);
        assert_non_null(js);
        char st[32];
        assert_int_equal(hk_report_stage_status(js, "simplify.qem", st, sizeof st), 0);
        assert_string_equal(st, "cancelled");
        free(js);
        char *ply = hk_path(out, "s.ply");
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
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_plugins_listed),
                                       cmocka_unit_test(test_pipeline_on_scan),
                                       cmocka_unit_test(test_cancel_polled)};
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
