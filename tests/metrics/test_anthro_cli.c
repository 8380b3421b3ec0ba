/* metrics.anthropometry through `hanimkit run` on the six shared clean.ply surfaces with their
 * scan's landmarks: volume against the data's own checker (checks.json), stature against the
 * generator's (params.json, within 2 mm), tape girth <= exact loop, the filtered loop within
 * 1 % of the exact one, plausible girths, the
 * section heights in body order, no arm in the chest loop; and the error when no stage
 * provides landmarks. Exit 77 without ../shared. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double need(const char *report, const char *name)
{
    char key[160];
    snprintf(key, sizeof key, "metrics.anthropometry.%s", name);
    double v = hk_report_metric(report, key);
    if (isnan(v)) {
        print_error("metric %s missing\n", key);
        fail();
    }
    return v;
}

static const char *const bodies[] = {"avg_female",       "avg_male",
                                     "heavy_male",       "tall_thin_female",
                                     "short_muscular_male", "armsdown_female_ascii"};

static void test_clean_bodies(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    char *dir = hk_tmpdir("anthro-cli");
    char *yaml = hk_path(dir, "p.yaml");
    hk_write_file(yaml, "hanimkit: 1\nname: clean\ndescription: measures on clean.ply\n"
                        "inputs:\n  mesh: {required: true, help: m}\n"
                        "  landmarks: {required: true, help: l}\n"
                        "stages:\n  - id: read.ply\n    options: {path: \"${input.mesh}\"}\n"
                        "  - id: read.lnd\n    options: {path: \"${input.landmarks}\"}\n"
                        "  - id: orient.landmarks\n  - id: metrics.anthropometry\n");
    for (size_t i = 0; i < sizeof bodies / sizeof *bodies; i++) {
        char mesh[1024], lnd[1024], params[1024];
        snprintf(mesh, sizeof mesh, "mesh=%s/bodies/%s/clean.ply", data, bodies[i]);
        snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/%s/scan.lnd", data, bodies[i]);
        snprintf(params, sizeof params, "%s/bodies/%s/params.json", data, bodies[i]);
        char *out = hk_path(dir, "out"), *rep = hk_path(dir, "report.json");
        hk_cmd_result r =
            hk_run_hostv("run", yaml, "-i", mesh, "-i", lnd, "-o", out, "--report", rep, NULL);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
        char *report = hk_read_file(rep, NULL);
        assert_non_null(report);
        double vol = hk_shared_body_volume_m3(bodies[i]);
        assert_true(vol > 0);
        assert_true(fabs(need(report, "volume_l") - 1000 * vol) < 1e-3 * 1000 * vol);
        char *pj = hk_read_file(params, NULL);
        assert_non_null(pj);
        const char *st = strstr(pj, "\"stature_m\": ");
        assert_non_null(st);
        double stature = 1000 * strtod(st + strlen("\"stature_m\": "), NULL);
        print_message("%s: stature %.1f mm, generator %.1f mm\n", bodies[i],
                      need(report, "stature_mm"), stature);
        assert_true(fabs(need(report, "stature_mm") - stature) < 2.0);
        free(pj);
        static const char *const g[3] = {"chest", "waist", "hip"};
        double prev_h = INFINITY;
        for (int k = 0; k < 3; k++) {
            char a[64], b[64], e[64], h[64], l[64];
            snprintf(a, sizeof a, "%s_girth_mm", g[k]);
            snprintf(b, sizeof b, "%s_girth_loop_mm", g[k]);
            snprintf(e, sizeof e, "%s_girth_exact_mm", g[k]);
            snprintf(h, sizeof h, "%s_height_mm", g[k]);
            snprintf(l, sizeof l, "%s_section_loops", g[k]);
            double tape = need(report, a), loop = need(report, b), ht = need(report, h);
            double exact = need(report, e);
            assert_true(tape > 600 && tape < 1400);
            assert_true(tape <= exact + 1e-6);
            /* clean.ply has no noise: the filter only rounds sub-centimetre detail */
            assert_true(fabs(loop - exact) < 0.01 * exact);
            assert_true(ht < prev_h);
            assert_true(need(report, l) >= 1);
            prev_h = ht;
        }
        assert_true(need(report, "crotch_height_mm") < prev_h);
        /* torso and both arms are separate at the bust points on clean.ply */
        assert_true(need(report, "chest_section_loops") >= 3);
        assert_true(need(report, "chest_arm_touching") == 0);
        double arm = need(report, "arm_length_left_mm");
        assert_true(arm > 350 && arm < 700);
        double area = need(report, "surface_area_m2");
        assert_true(area > 1.2 && area < 2.5);
        free(report);
        free(out);
        free(rep);
    }
    free(yaml);
    hk_tmpdir_remove(dir);
}

static void test_needs_landmarks(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("anthro-cli-err");
    char *yaml = hk_path(dir, "p.yaml"), *ply = hk_path(dir, "tet.ply");
    hk_write_file(ply, "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                       "property float y\nproperty float z\nelement face 4\n"
                       "property list uchar int vertex_indices\nend_header\n"
                       "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    char text[1400];
    snprintf(text, sizeof text,
             "hanimkit: 1\nname: x\ndescription: x\nstages:\n  - id: read.ply\n"
             "    options: {path: \"%s\"}\n  - id: metrics.anthropometry\n",
             ply);
    hk_write_file(yaml, text);
    char *out = hk_path(dir, "out");
    hk_cmd_result r = hk_run_hostv("run", yaml, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    char want[1200];
    snprintf(want, sizeof want,
             "%s:7:9: stage 'metrics.anthropometry' needs landmarks, but no earlier stage "
             "provides it",
             yaml);
    assert_non_null(strstr(r.err, want));
    hk_cmd_free(&r);
    free(out);
    free(yaml);
    free(ply);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_clean_bodies),
                                       cmocka_unit_test(test_needs_landmarks)};
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
