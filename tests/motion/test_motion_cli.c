/* hanimkit-motion end to end through the real host: `hanimkit info` on BVH files, read.bvh ->
 * write.bvh, the error of a malformed file, and synth.body / a shared scan -> orient.landmarks ->
 * skeleton.landmarks -> read.bvh -> motion.retarget -> write.bvh. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_motion.h"
#include "hk_testutil.h"
#include "motion_testdata.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void test_info(void **state)
{
    (void)state;
    char path[512];
    if (!bvh_path("01_01.bvh", path, sizeof path))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
    hk_cmd_result r = hk_run_hostv("info", path, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "reader: read.bvh");
    HK_ASSERT_CONTAINS(r.out, "motion: 31 joints");
    HK_ASSERT_CONTAINS(r.out, "2752 frames");
    hk_cmd_free(&r);
}

static void test_bad_file(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("motion-cli-bad");
    char *bvh = hk_path(dir, "bad.bvh");
    hk_write_file(bvh, "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation "
                       "Zrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n");
    hk_cmd_result r = hk_run_hostv("info", bvh, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "bad.bvh:10:");
    HK_ASSERT_CONTAINS(r.err, "2 values in a frame row, expected 3");
    hk_cmd_free(&r);
    free(bvh);
    hk_tmpdir_remove(dir);
}

static void test_roundtrip_cli(void **state)
{
    (void)state;
    char path[512];
    if (!bvh_path("Boxing_Toes.bvh", path, sizeof path))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
    char *dir = hk_tmpdir("motion-cli-rt");
    char *yaml = hk_path(dir, "rt.yaml");
    hk_write_file(yaml, "hanimkit: 1\nname: bvh-roundtrip\ndescription: read and write a BVH\n"
                        "inputs:\n  bvh: {required: true, help: motion}\n"
                        "outputs:\n  bvh: out.bvh\n"
                        "stages:\n  - id: read.bvh\n    options: {path: \"${input.bvh}\"}\n"
                        "  - id: write.bvh\n    options: {path: \"${output.bvh}\"}\n");
    char in[600];
    snprintf(in, sizeof in, "bvh=%s", path);
    char *out = hk_path(dir, "out");
    hk_cmd_result r = hk_run_hostv("run", yaml, "-i", in, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "3070 data rows");
    hk_cmd_free(&r);
    char *res = hk_path(out, "out.bvh");
    hk_motion *a, *b;
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_bvh_read_file(path, &mo_alloc, &a, &d), 0);
    assert_int_equal(hkp_bvh_read_file(res, &mo_alloc, &b, &d), 0);
    assert_int_equal(a->joint_count, b->joint_count);
    assert_int_equal(b->frame_count, 3070); /* the written header agrees with the rows now */
    for (uint32_t j = 0; j < a->joint_count; j++) {
        assert_string_equal(a->joints[j].name, b->joints[j].name);
        assert_memory_equal(a->joints[j].channels, b->joints[j].channels, sizeof a->joints[j].channels);
    }
    for (size_t i = 0; i < (size_t)a->frame_count * a->channel_count; i++)
        assert_true(fabs(a->frames[i] - b->frames[i]) <= 5e-7);
    free(a);
    free(b);
    free(res);
    free(out);
    free(yaml);
    hk_tmpdir_remove(dir);
}

/* Retargets CMU 01_01 (first 600 frames) onto the body the pipeline builds and checks the
 * written BVH's joints and bone directions against the mocap. */
static void pipeline_check(const char *label, const char *source_stages, const char *const *extra)
{
    char path[512];
    char *dir = hk_tmpdir("motion-cli-retarget");
    char *yaml = hk_path(dir, "retarget.yaml");
    char text[4096];
    snprintf(text, sizeof text,
             "hanimkit: 1\nname: retarget\ndescription: mocap onto a body\n"
             "inputs:\n  bvh: {required: true, help: motion}\n"
             "  mesh: {required: false, help: scan}\n  landmarks: {required: false, help: lnd}\n"
             "outputs:\n  bvh: motion.bvh\n"
             "stages:\n%s"
             "  - id: orient.landmarks\n  - id: skeleton.landmarks\n"
             "  - id: read.bvh\n    options: {path: \"${input.bvh}\"}\n"
             "  - id: motion.retarget\n    options: {last_frame: 599}\n"
             "  - id: write.bvh\n    options: {path: \"${output.bvh}\"}\n", source_stages);
    hk_write_file(yaml, text);
    bvh_path("01_01.bvh", path, sizeof path);
    char in[600];
    snprintf(in, sizeof in, "bvh=%s", path);
    char *out = hk_path(dir, "out");
    char *rep = hk_path(dir, "report.json");
    const char *args[16] = {"run", yaml, "-i", in, "-o", out, "--report", rep};
    int k = 8;
    for (int i = 0; extra && extra[i]; i++)
        args[k++] = extra[i];
    args[k] = NULL;
    hk_cmd_result r = hk_run_host(args);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *report = hk_read_file(rep, NULL);
    assert_non_null(report);
    double mean = hk_report_metric(report, "motion.retarget.bone_angle_mean_deg");
    double max = hk_report_metric(report, "motion.retarget.bone_angle_max_deg");
    free(report);

    /* independent check on the written file */
    char *res = hk_path(out, "motion.bvh");
    hk_motion *src, *mo;
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_bvh_read_file(path, &mo_alloc, &src, &d), 0);
    assert_int_equal(hkp_bvh_read_file(res, &mo_alloc, &mo, &d), 0);
    assert_int_equal(mo->joint_count, 18);
    assert_int_equal(mo->frame_count, 600);
    assert_string_equal(mo->joints[0].name, "humanoid_root");
    /* the written skeleton's bones against the mocap's, through the test's own forward
     * kinematics (not the stage's metric, which shares the retargeter's code) */
    double fmean = NAN, fmax = NAN;
    assert_int_equal(test_bone_angles(src, mo, 0, &fmean, &fmax, NULL), 0);
    print_message("%s: stage metric mean %.4f max %.4f deg; written file (6 decimals) over %d "
                  "bones, test FK: mean %.4f max %.4f deg\n", label, mean, max, TEST_N_BONES,
                  fmean, fmax);
    assert_true(mean <= 5 && max <= 15);
    /* the retargeter maps rest-aligned bones exactly: what is left is the file's 6 decimals */
    assert_true(fmean <= 0.01 && fmax <= 0.1);
    free(src);
    free(mo);
    free(res);
    free(rep);
    free(out);
    free(yaml);
    hk_tmpdir_remove(dir);
}

static int have_stage(const char *id)
{
    hk_cmd_result r = hk_run_hostv("plugins", NULL);
    int ok = r.exit_code == 0 && strstr(r.out, id) != NULL;
    hk_cmd_free(&r);
    return ok;
}

static void test_pipeline_synth(void **state)
{
    (void)state;
    char path[512];
    if (!bvh_path("01_01.bvh", path, sizeof path))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
    assert_true(have_stage("skeleton.landmarks"));
    pipeline_check("synth.body", "  - id: synth.body\n    options: {target_triangles: 20000}\n",
                   NULL);
}

static void test_pipeline_scan(void **state)
{
    (void)state;
    char path[512];
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    if (!bvh_path("01_01.bvh", path, sizeof path))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
    assert_true(have_stage("skeleton.landmarks"));
    char mesh[1024], lnd[1024];
    snprintf(mesh, sizeof mesh, "mesh=%s/bodies/avg_male/scan.ply", data);
    snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/avg_male/scan.lnd", data);
    const char *extra[] = {"-i", mesh, "-i", lnd, NULL};
    pipeline_check("avg_male scan",
                   "  - id: read.ply\n    options: {path: \"${input.mesh}\"}\n"
                   "  - id: read.lnd\n    options: {path: \"${input.landmarks}\"}\n", extra);
}

/* SIGINT while motion.retarget solves CMU 01_03 (4,511 frames): the stage itself stops (#13),
 * exit 1, the earlier output kept and nothing new. */
static void test_retarget_cancel_polled(void **state)
{
    (void)state;
    char bvh[512];
    if (!bvh_path("01_03.bvh", bvh, sizeof bvh))
        HK_SKIP(HK_BVH_DIR "/01_03.bvh is absent (Debian package assimp-testmodels)");
    char pl[1024];
    snprintf(pl, sizeof pl,
             "hanimkit: 1\noutputs:\n  motion: m.bvh\nstages:\n"
             "  - id: synth.body\n    options: {target_triangles: 20000}\n"
             "  - id: orient.landmarks\n  - id: skeleton.landmarks\n"
             "  - id: read.bvh\n    options: {path: \"%s\"}\n  - id: motion.retarget\n"
             "  - id: write.bvh\n    options: {path: \"${output.motion}\"}\n",
             bvh);
    hk_assert_cancel_polled("retarget_cancel", pl, "motion.retarget", "m.bvh", NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_info),           cmocka_unit_test(test_bad_file),
        cmocka_unit_test(test_roundtrip_cli),  cmocka_unit_test(test_pipeline_synth),
        cmocka_unit_test(test_pipeline_scan), cmocka_unit_test(test_retarget_cancel_polled),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
