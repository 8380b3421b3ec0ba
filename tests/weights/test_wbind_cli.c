/* weights.heat and weights.geodesic through the host: pipelines/heat.yaml on the synthetic
 * body, both stages on every shared body's clean.ply (the host checks after each stage that
 * every vertex's weights sum to 1, so a run that exits 0 weighted every vertex), and option
 * checks. Exits 77 (skip) without ../shared/data. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

static void test_heat_pipeline_synth(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("wbind_heat_synth");
    char *rep = hk_path(dir, "r.json");
    char pipe[1024];
    snprintf(pipe, sizeof pipe, "%s/pipelines/heat.yaml", HK_TEST_SOURCE_DIR);
    hk_cmd_result r = hk_run_hostv("run", pipe, "-o", dir, "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    char *x3d = hk_path(dir, "body.x3d");
    char *text = hk_read_file(x3d, NULL);
    assert_non_null(text);
    HK_ASSERT_CONTAINS(text, "skinCoordWeight");
    char *js = hk_read_file(rep, NULL);
    assert_non_null(js);
    assert_true(metric(js, "weights.heat.unweighted_vertices") == 0);
    assert_true(metric(js, "weights.heat.influences_mean") >= 1);
    assert_true(metric(js, "weights.heat.influences_over4_share") >= 0);
    assert_true(metric(js, "weights.heat.solve_s") > 0);
    double fb = metric(js, "weights.heat.fallback_vertices");
    if (fb > 0)
        HK_ASSERT_CONTAINS(r.err, "see no bone");
    free(js);
    free(text);
    free(x3d);
    free(rep);
    hk_cmd_free(&r);
    hk_tmpdir_remove(dir);
}

static void test_options_checked(void **state)
{
    (void)state;
    char pipe[1024];
    snprintf(pipe, sizeof pipe, "%s/pipelines/heat.yaml", HK_TEST_SOURCE_DIR);
    hk_cmd_result r = hk_run_hostv("validate", pipe, "--set", "weights.heat.cone_deg=0", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "option 'cone_deg': 0 is out of range; expected 1 to 180");
    hk_cmd_free(&r);
    r = hk_run_hostv("plugins", NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "weights.heat");
    HK_ASSERT_CONTAINS(r.out, "weights.geodesic");
    hk_cmd_free(&r);
}

static const char *k_pipeline =
    "hanimkit: 1\n"
    "name: wbind_test\n"
    "description: bone heat and geodesic binding on a clean body with the scan's landmarks\n"
    "inputs:\n"
    "  mesh: {required: true, help: clean.ply}\n"
    "  landmarks: {required: true, help: scan.lnd}\n"
    "  mhweights: {required: true, help: MakeHuman skin_weights.json.gz}\n"
    "stages:\n"
    "  - id: read.ply\n"
    "    options: {path: \"${input.mesh}\"}\n"
    "  - id: read.lnd\n"
    "    options: {path: \"${input.landmarks}\"}\n"
    "  - id: orient.landmarks\n"
    "  - id: skeleton.landmarks\n"
    "  - id: weights.heat\n"
    "  - id: metrics.weights_reference\n"
    "    label: ref.heat\n"
    "    options: {clean: \"${input.mesh}\", weights: \"${input.mhweights}\"}\n"
    "  - id: segment.planes\n"
    "  - id: weights.linear\n"
    "  - id: metrics.weights_reference\n"
    "    label: ref.linear\n"
    "    options: {clean: \"${input.mesh}\", weights: \"${input.mhweights}\"}\n"
    "  - id: weights.geodesic\n";

static const char *const bodies[] = {"avg_female",          "avg_male",
                                     "heavy_male",          "tall_thin_female",
                                     "short_muscular_male", "armsdown_female_ascii"};

static void test_shared_bodies(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    assert_non_null(data);
    char *dir = hk_tmpdir("wbind_bodies");
    char *pipe = hk_path(dir, "wbind.yaml");
    assert_int_equal(hk_write_file(pipe, k_pipeline), 0);
    for (size_t b = 0; b < sizeof bodies / sizeof bodies[0]; b++) {
        char mi[1100], li[1100], wi[1100], odir[1024], rep[1100];
        snprintf(mi, sizeof mi, "mesh=%s/bodies/%s/clean.ply", data, bodies[b]);
        snprintf(li, sizeof li, "landmarks=%s/bodies/%s/scan.lnd", data, bodies[b]);
        snprintf(wi, sizeof wi, "mhweights=%s/makehuman/skin_weights.json.gz", data);
        snprintf(odir, sizeof odir, "%s/%s", dir, bodies[b]);
        snprintf(rep, sizeof rep, "%s/%s.json", dir, bodies[b]);
        hk_cmd_result r = hk_run_hostv("run", pipe, "-i", mi, "-i", li, "-i", wi, "-o", odir,
                                       "--report", rep, NULL);
        HK_ASSERT_EXIT(r, 0);
        char *js = hk_read_file(rep, NULL);
        assert_non_null(js);
        /* against MakeHuman's artist weights (the targets): the dominant joint on at
         * least 90 % of the vertices, closer (L1) than weights.linear, and the regions bone heat
         * once gave away (the pelvis to sacroiliac, the jaw to vl5, the toes to the ankle) mostly
         * the artist's joint */
        print_message("%-22s heat against the artist: agrees %.2f %%, L1 %.4f (linear %.4f); "
                      "humanoid_root %.1f %%, skullbase %.1f %%, toes %.1f / %.1f %%\n",
                      bodies[b], metric(js, "ref.heat.dominant_agreement_pct"),
                      metric(js, "ref.heat.l1_mean"), metric(js, "ref.linear.l1_mean"),
                      metric(js, "ref.heat.agreement_humanoid_root_pct"),
                      metric(js, "ref.heat.agreement_skullbase_pct"),
                      metric(js, "ref.heat.agreement_l_metatarsophalangeal_2_pct"),
                      metric(js, "ref.heat.agreement_r_metatarsophalangeal_2_pct"));
        assert_true(metric(js, "ref.heat.dominant_agreement_pct") >= 90);
        assert_true(metric(js, "ref.heat.l1_mean") < metric(js, "ref.linear.l1_mean"));
        assert_true(metric(js, "ref.heat.agreement_humanoid_root_pct") >= 50);
        assert_true(metric(js, "ref.heat.agreement_skullbase_pct") >= 90);
        assert_true(metric(js, "ref.heat.agreement_l_metatarsophalangeal_2_pct") >= 90);
        assert_true(metric(js, "ref.heat.agreement_r_metatarsophalangeal_2_pct") >= 90);
        print_message("%-22s heat: fallback %g, influences mean %.2f max %g, %.2f s; "
                      "geodesic: fallback %g, %.2f s\n",
                      bodies[b], metric(js, "weights.heat.fallback_vertices"),
                      metric(js, "weights.heat.influences_mean"),
                      metric(js, "weights.heat.influences_max"),
                      metric(js, "weights.heat.solve_s"),
                      metric(js, "weights.geodesic.fallback_vertices"),
                      metric(js, "weights.geodesic.solve_s"));
        assert_true(metric(js, "weights.heat.unweighted_vertices") == 0);
        assert_true(metric(js, "weights.geodesic.unweighted_vertices") == 0);
        assert_true(metric(js, "weights.heat.fallback_vertices") < 0.4 * 53514);
        if (metric(js, "weights.heat.fallback_vertices") > 0)
            HK_ASSERT_CONTAINS(r.err, "vertices see no bone");
        assert_true(metric(js, "weights.geodesic.influences_max") <= 4);
        /* clean.ply is one closed surface around the skeleton */
        assert_true(metric(js, "weights.geodesic.fallback_vertices") == 0);
        free(js);
        hk_cmd_free(&r);
    }
    free(pipe);
    hk_tmpdir_remove(dir);
}

/* pipelines/heat.yaml on every shared scan: simplified and hole-filled scans have the slivers
 * that once made the capped cotangent matrix indefinite. */
static void test_heat_yaml_shared_scans(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    assert_non_null(data);
    char *dir = hk_tmpdir("wbind_scans");
    char pipe[1024];
    snprintf(pipe, sizeof pipe, "%s/pipelines/heat.yaml", HK_TEST_SOURCE_DIR);
    for (size_t b = 0; b < sizeof bodies / sizeof bodies[0]; b++) {
        char mi[1100], li[1100], odir[1024], rep[1100];
        snprintf(mi, sizeof mi, "mesh=%s/bodies/%s/scan.ply", data, bodies[b]);
        snprintf(li, sizeof li, "landmarks=%s/bodies/%s/scan.lnd", data, bodies[b]);
        snprintf(odir, sizeof odir, "%s/%s", dir, bodies[b]);
        snprintf(rep, sizeof rep, "%s/%s.json", dir, bodies[b]);
        hk_cmd_result r = hk_run_hostv("run", pipe, "-i", mi, "-i", li, "-o", odir, "--report",
                                       rep, NULL);
        HK_ASSERT_EXIT(r, 0);
        char *js = hk_read_file(rep, NULL);
        assert_non_null(js);
        print_message("%-22s heat.yaml: %g vertices, %g see no bone\n", bodies[b],
                      metric(js, "weights.heat.vertices"),
                      metric(js, "weights.heat.fallback_vertices"));
        assert_true(metric(js, "weights.heat.unweighted_vertices") == 0);
        free(js);
        hk_cmd_free(&r);
    }
    hk_tmpdir_remove(dir);
}

int main(void)
{
    if (!hk_shared_data_dir()) {
        printf("../shared/data is not there: the shared-body test is skipped\n");
        return 77;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_heat_pipeline_synth),
        cmocka_unit_test(test_options_checked),
        cmocka_unit_test(test_shared_bodies),
        cmocka_unit_test(test_heat_yaml_shared_scans),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
