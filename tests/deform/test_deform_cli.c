/* pose.test / pose.frames -> deform.lbs / deform.dqs -> metrics.deform through the real hanimkit
 * binary. Groups (argv[1]): "synth" (pipelines/deform.yaml on the synthetic body, LBS against
 * DQS, the error messages), "frames" (CMU 01_01 retargeted, poses from its frames; exit 77
 * without the Debian BVH files), "shared" (a shared scan: the rest pose keeps its volume and has
 * no self-intersection; exit 77 without ../shared). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define BVH "/usr/share/assimp/models/BVH/01_01.bvh"

static double need(const char *report, const char *name)
{
    double v = hk_report_metric(report, name);
    if (isnan(v)) {
        print_error("metric %s missing\n", name);
        fail();
    }
    return v;
}

/* Vertex count and first vertex of a binary PLY written by write.ply (float x y z first). */
static long ply_vertices(const char *path, float first[3])
{
    size_t n;
    char *buf = hk_read_file(path, &n);
    assert_non_null(buf);
    const char *v = strstr(buf, "element vertex ");
    const char *end = strstr(buf, "end_header\n");
    assert_non_null(v);
    assert_non_null(end);
    long count = strtol(v + 15, NULL, 10);
    memcpy(first, end + 11, 3 * sizeof(float));
    free(buf);
    return count;
}

static void test_paper_deform(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("deform-cli-paper");
    char *out = hk_path(dir, "out"), *rep = hk_path(dir, "report.json");
    char pipeline[1024];
    snprintf(pipeline, sizeof pipeline, "%s/pipelines/deform.yaml", HK_TEST_SOURCE_DIR);
    hk_cmd_result r = hk_run_hostv("run", pipeline, "-o", out, "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "pose.test: 61 test poses");
    hk_cmd_free(&r);
    char *report = hk_read_file(rep, NULL);
    assert_non_null(report);
    assert_true(need(report, "pose.test.poses") == 61);
    assert_true(need(report, "metrics.deform.poses") == 61);
    /* the rest pose is the rest mesh: the synthetic body is closed and free of intersections */
    assert_true(fabs(need(report, "metrics.deform.pose.rest.volume_ratio") - 1) < 1e-9);
    assert_true(need(report, "metrics.deform.pose.rest.self_intersections") == 0);
    assert_true(need(report, "metrics.deform.pose.rest.inverted_faces") == 0);
    assert_true(need(report, "metrics.deform.self_intersections_rest") == 0);
    /* a 180 degree wrist twist under LBS collapses the wrist */
    assert_true(need(report, "metrics.deform.pose.l_forearm_twist_p180.candy_wrapper") < 0.5);
    /* every per-joint row an experiment tabulates */
    need(report, "metrics.deform.joint.l_elbow.local_volume_ratio_min");
    need(report, "metrics.deform.joint.l_radiocarpal.candy_wrapper_min");
    need(report, "metrics.deform.joint.l_knee.self_intersections_max");
    need(report, "metrics.deform.joint.l_elbow.dirichlet_energy");
    need(report, "metrics.deform.dirichlet_energy");
    need(report, "metrics.deform.influences_2");
    need(report, "metrics.deform.weight_mass_outside_top4_max");
    free(report);
    /* the posed mesh has the rest mesh's vertices, moved */
    char *rest = hk_path(out, "rest.ply"), *posed = hk_path(out, "posed.ply");
    float a[3], b[3];
    assert_int_equal(ply_vertices(rest, a), ply_vertices(posed, b));
    hk_cmd_free(&r);
    free(rest);
    free(posed);
    free(out);
    free(rep);
    hk_tmpdir_remove(dir);
}

/* A small pipeline on the synthetic body, with `tail` stages after the weights. */
static hk_cmd_result run_small(const char *dir, const char *tail, const char *rep)
{
    char *yaml = hk_path(dir, "p.yaml");
    char text[4096];
    snprintf(text, sizeof text,
             "hanimkit: 1\nname: small\ndescription: deform test\n"
             "inputs:\n  bvh: {required: false, help: motion}\n"
             "outputs:\n  ply: posed.ply\n"
             "stages:\n  - id: synth.body\n    options: {target_triangles: 20000}\n"
             "  - id: orient.landmarks\n  - id: skeleton.landmarks\n  - id: segment.planes\n"
             "  - id: weights.linear\n%s",
             tail);
    hk_write_file(yaml, text);
    char *out = hk_path(dir, "out");
    char bvh[600];
    snprintf(bvh, sizeof bvh, "bvh=%s", BVH);
    hk_cmd_result r = hk_run_hostv("run", yaml, "-o", out, "-i", bvh, "--report", rep, NULL);
    free(yaml);
    free(out);
    return r;
}

static void test_lbs_dqs(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("deform-cli-dqs");
    char *rep = hk_path(dir, "r.json");
    double candy[2], elbow[2];
    for (int d = 0; d < 2; d++) {
        char tail[512];
        snprintf(tail, sizeof tail,
                 "  - id: pose.test\n    options: {set: \"elbow, forearm, rest\", sides: left}\n"
                 "  - id: deform.%s\n  - id: metrics.deform\n",
                 d ? "dqs" : "lbs");
        hk_cmd_result r = run_small(dir, tail, rep);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
        char *report = hk_read_file(rep, NULL);
        assert_true(need(report, "metrics.deform.poses") == 1 + 10 + 4);
        candy[d] = need(report, "metrics.deform.joint.l_radiocarpal.candy_wrapper_min");
        elbow[d] = need(report, "metrics.deform.joint.l_elbow.local_volume_ratio_min");
        assert_true(fabs(need(report, "metrics.deform.pose.rest.volume_ratio") - 1) < 1e-9);
        free(report);
    }
    print_message("wrist candy wrapper LBS %.3f DQS %.3f; elbow local volume min LBS %.3f DQS "
                  "%.3f\n",
                  candy[0], candy[1], elbow[0], elbow[1]);
    assert_true(candy[1] > candy[0]);
    assert_true(candy[1] > 0.9);
    assert_true(elbow[1] > elbow[0]);
    free(rep);
    hk_tmpdir_remove(dir);
}

static void expect_error(const char *tail, const char *message)
{
    char *dir = hk_tmpdir("deform-cli-err");
    char *rep = hk_path(dir, "r.json");
    hk_cmd_result r = run_small(dir, tail, rep);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, message);
    hk_cmd_free(&r);
    char *out = hk_path(dir, "out/posed.ply");
    assert_false(hk_file_exists(out));
    free(out);
    free(rep);
    hk_tmpdir_remove(dir);
}

static void test_errors(void **state)
{
    (void)state;
    expect_error("  - id: pose.test\n  - id: metrics.deform\n",
                 "error: stage 'metrics.deform' failed (bad input): the poses "
                 "have no posed meshes: run deform.lbs or deform.dqs after pose.test or "
                 "pose.frames");
    expect_error("  - id: pose.test\n    options: {set: \"bend,wiggle\"}\n",
                 "error: stage 'pose.test' failed (bad input): set: unknown pose "
                 "family 'wiggle'");
    expect_error("  - id: pose.test\n  - id: deform.lbs\n  - id: write.ply\n"
                 "    options: {path: \"${output.ply}\", pose: l_elbow_flex_091}\n",
                 "error: stage 'write.ply' failed (bad input): no pose named 'l_elbow_flex_091' among the 61 poses");
    expect_error("  - id: write.ply\n    options: {path: \"${output.ply}\", pose: rest}\n",
                 "error: stage 'write.ply' failed (bad input): pose 'rest' asked for, but the body has no posed meshes");
}

static void test_frames(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("deform-cli-frames");
    char *rep = hk_path(dir, "r.json");
    const char *retarget = "  - id: read.bvh\n    options: {path: \"${input.bvh}\"}\n"
                           "  - id: motion.retarget\n    options: {last_frame: 99}\n";
    char tail[1024];
    snprintf(tail, sizeof tail,
             "%s  - id: pose.frames\n    options: {every: 25}\n  - id: deform.dqs\n"
             "  - id: metrics.deform\n  - id: write.ply\n"
             "    options: {path: \"${output.ply}\", pose: frame_000075}\n",
             retarget);
    hk_cmd_result r = run_small(dir, tail, rep);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *report = hk_read_file(rep, NULL);
    /* rest + frames 0, 25, 50, 75 */
    assert_true(need(report, "pose.frames.poses") == 5);
    assert_true(fabs(need(report, "metrics.deform.pose.rest.volume_ratio") - 1) < 1e-9);
    /* every frame measured; a frame's arms may enter the torso, which the signed volume
     * counts twice, so only a loose bound */
    for (int f = 0; f < 100; f += 25) {
        char key[128];
        snprintf(key, sizeof key, "metrics.deform.pose.frame_%06d.volume_ratio", f);
        double v = need(report, key);
        assert_true(v > 0.9 && v < 1.1);
        snprintf(key, sizeof key, "metrics.deform.pose.frame_%06d.local_volume_ratio", f);
        need(report, key);
    }
    free(report);
    snprintf(tail, sizeof tail, "%s  - id: pose.frames\n    options: {frames: \"0, 99, 100\"}\n",
             retarget);
    r = run_small(dir, tail, rep);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "frames: frame 100 requested, the motion has 100 frames");
    hk_cmd_free(&r);
    snprintf(tail, sizeof tail, "%s  - id: pose.frames\n    options: {frames: \"0, 2x\"}\n",
             retarget);
    r = run_small(dir, tail, rep);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "frames: '2x' is not a frame index (expected non-negative integers "
                              "separated by commas)");
    hk_cmd_free(&r);
    /* the mocap itself is not on the skeleton */
    r = run_small(dir,
                  "  - id: read.bvh\n    options: {path: \"${input.bvh}\"}\n"
                  "  - id: pose.frames\n",
                  rep);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "run motion.retarget before pose.frames");
    hk_cmd_free(&r);
    free(rep);
    hk_tmpdir_remove(dir);
}

/* avg_female's ground-truth surface (clean.ply: watertight, and free of self-intersections,
 * unlike the scans and the avg_male / short_muscular_male surfaces, whose arms touch the
 * body): the rest pose is the rest mesh, ratio 1 and no intersecting pair; a flexed elbow
 * makes some. */
static void test_shared_rest(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    char mesh[1024], lnd[1024];
    snprintf(mesh, sizeof mesh, "mesh=%s/bodies/avg_female/clean.ply", data);
    snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/avg_female/scan.lnd", data);
    char *dir = hk_tmpdir("deform-cli-shared");
    char *yaml = hk_path(dir, "p.yaml");
    hk_write_file(yaml, "hanimkit: 1\nname: clean\ndescription: ground truth posed\n"
                        "inputs:\n  mesh: {required: true, help: m}\n"
                        "  landmarks: {required: true, help: l}\n"
                        "stages:\n  - id: read.ply\n    options: {path: \"${input.mesh}\"}\n"
                        "  - id: read.lnd\n    options: {path: \"${input.landmarks}\"}\n"
                        "  - id: orient.landmarks\n  - id: metrics.closed\n"
                        "  - id: skeleton.landmarks\n  - id: segment.planes\n"
                        "  - id: weights.linear\n  - id: pose.test\n"
                        "    options: {set: \"rest, elbow\"}\n"
                        "  - id: deform.lbs\n  - id: metrics.deform\n");
    char *out = hk_path(dir, "out"), *rep = hk_path(dir, "report.json");
    hk_cmd_result r =
        hk_run_hostv("run", yaml, "-i", mesh, "-i", lnd, "-o", out, "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *report = hk_read_file(rep, NULL);
    assert_true(need(report, "metrics.closed.watertight") == 1);
    assert_true(need(report, "metrics.deform.poses") == 21);
    assert_true(fabs(need(report, "metrics.deform.pose.rest.volume_ratio") - 1) < 1e-9);
    assert_true(need(report, "metrics.deform.pose.rest.self_intersections") == 0);
    assert_true(need(report, "metrics.deform.pose.rest.inverted_faces") == 0);
    assert_true(need(report, "metrics.deform.pose.l_elbow_flex_150.self_intersections") > 0);
    free(report);
    free(yaml);
    free(out);
    free(rep);
    hk_tmpdir_remove(dir);
}

/* metrics.deform_reference on avg_female's clean.ply. Under LBS a one-joint pose moves vertex x
 * to x + s (T x - x), s its weight on the joint's subtree, so the two posings differ by
 * |s - s_ref| |T x - x| = |s - s_ref| 2 sin(theta / 2) rho(x): every distance scales with
 * sin(theta / 2), and so do the maximum and (over the same moved vertices) the mean. */
static void test_shared_reference(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    char mesh[1024], lnd[1024], clean[1024], yaml_text[4096];
    snprintf(mesh, sizeof mesh, "mesh=%s/bodies/avg_female/clean.ply", data);
    snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/avg_female/scan.lnd", data);
    snprintf(clean, sizeof clean, "clean=%s/bodies/avg_female/clean.ply", data);
    char *dir = hk_tmpdir("deform-cli-ref");
    char *yaml = hk_path(dir, "p.yaml");
    for (int dqs = 0; dqs < 2; dqs++) {
        snprintf(yaml_text, sizeof yaml_text,
                 "hanimkit: 1\nname: ref\ndescription: against the artist weights\n"
                 "inputs:\n  mesh: {required: true, help: m}\n"
                 "  landmarks: {required: true, help: l}\n  clean: {required: true, help: c}\n"
                 "stages:\n  - id: read.ply\n    options: {path: \"${input.mesh}\"}\n"
                 "  - id: read.lnd\n    options: {path: \"${input.landmarks}\"}\n"
                 "  - id: orient.landmarks\n  - id: skeleton.landmarks\n"
                 "  - id: segment.planes\n  - id: weights.linear\n  - id: pose.test\n"
                 "    options: {set: \"rest, elbow, knee\"}\n  - id: %s\n"
                 "  - id: metrics.deform_reference\n    options: {clean: \"${input.clean}\", "
                 "weights: \"%s/makehuman/skin_weights.json.gz\"}\n",
                 dqs ? "deform.dqs" : "deform.lbs", data);
        hk_write_file(yaml, yaml_text);
        char *out = hk_path(dir, "out"), *rep = hk_path(dir, "report.json");
        hk_cmd_result r = hk_run_hostv("run", yaml, "-i", mesh, "-i", lnd, "-i", clean, "-o", out,
                                       "--report", rep, NULL);
        HK_ASSERT_EXIT(r, 0);
        HK_ASSERT_CONTAINS(r.err, dqs ? "against MakeHuman's artist weights under dqs"
                                      : "against MakeHuman's artist weights under lbs");
        hk_cmd_free(&r);
        char *report = hk_read_file(rep, NULL);
        const char *pre = "metrics.deform_reference.";
        char k[256];
#define REF(pose, stat) (snprintf(k, sizeof k, "%spose.%s.ref_distance_%s_mm", pre, pose, stat), need(report, k))
        assert_true(REF("rest", "max") == 0);
        static const char *const poses[] = {"l_elbow_flex_030", "l_elbow_flex_090",
                                            "l_elbow_flex_150", "r_knee_flex_090"};
        for (int i = 0; i < 4; i++) {
            double mean = REF(poses[i], "mean"), p95 = REF(poses[i], "p95"),
                   mx = REF(poses[i], "max");
            print_message("%s %s: mean %.2f p95 %.2f max %.2f mm\n", dqs ? "DQS" : "LBS",
                          poses[i], mean, p95, mx);
            assert_true(mean > 0.5 && mean <= p95 && p95 <= mx && mx < 500);
        }
        double m30 = REF("l_elbow_flex_030", "max"), m90 = REF("l_elbow_flex_090", "max"),
               m150 = REF("l_elbow_flex_150", "max");
        double a30 = REF("l_elbow_flex_030", "mean"), a150 = REF("l_elbow_flex_150", "mean");
        if (!dqs) {
            double s = sin(45 * M_PI / 180);
            assert_true(fabs(m30 / m90 - sin(15 * M_PI / 180) / s) < 1e-5);
            assert_true(fabs(m150 / m90 - sin(75 * M_PI / 180) / s) < 1e-5);
            assert_true(fabs(a150 / a30 - sin(75 * M_PI / 180) / sin(15 * M_PI / 180)) < 1e-3);
        } else {
            assert_true(m30 < m90 && m90 < m150);
        }
        double bm = need(report, "metrics.deform_reference.ref_distance_mean_mm");
        double bp = need(report, "metrics.deform_reference.ref_distance_p95_mm");
        double bx = need(report, "metrics.deform_reference.ref_distance_max_mm");
        assert_true(bm > 0 && bm <= bp && bp <= bx);
        need(report, "metrics.deform_reference.joint.l_elbow.ref_distance_p95_max_mm");
#undef REF
        free(report);
        free(out);
        free(rep);
    }
    /* a clean.ply that is not there: the option check names it, exit 1 */
    snprintf(clean, sizeof clean, "clean=%s/no-such-clean.ply", dir);
    char *out = hk_path(dir, "out2");
    hk_cmd_result r = hk_run_hostv("run", yaml, "-i", mesh, "-i", lnd, "-i", clean, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "stage 'metrics.deform_reference' option 'clean': cannot read");
    HK_ASSERT_CONTAINS(r.err, "no-such-clean.ply': No such file or directory");
    hk_cmd_free(&r);
    free(out);
    free(yaml);
    hk_tmpdir_remove(dir);
}

int main(int argc, char **argv)
{
    const char *group = argc > 1 ? argv[1] : "synth";
    if (!strcmp(group, "frames")) {
        if (access(BVH, R_OK)) {
            printf("no %s (apt-get install assimp-testmodels): skipped\n", BVH);
            return 77;
        }
        const struct CMUnitTest tests[] = {cmocka_unit_test(test_frames)};
        return cmocka_run_group_tests(tests, NULL, NULL);
    }
    if (!strcmp(group, "shared")) {
        if (!hk_shared_data_dir()) {
            printf("no ../shared/data: skipped\n");
            return 77;
        }
        const struct CMUnitTest tests[] = {cmocka_unit_test(test_shared_rest),
                                           cmocka_unit_test(test_shared_reference)};
        return cmocka_run_group_tests(tests, NULL, NULL);
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paper_deform),
        cmocka_unit_test(test_lbs_dqs),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
