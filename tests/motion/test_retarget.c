/* motion.retarget core (plugins/motion/hk_retarget.c, hk_map.c): CMU 01_01 onto the H-Anim
 * default skeleton and onto every shared body's reference skeleton; bone directions of the
 * animated H-Anim skeleton against the mocap's, computed by the test's own forward kinematics of
 * both (motion_testdata.h test_fk). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_motion.h"
#include "hk_testutil.h"
#include "motion_testdata.h"

#include <hk_quat.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct angle_stats {
    double mean, max;
    double bone_mean[TEST_N_BONES];
} angle_stats;

/* CMU bones are in a +Y up, facing +Z frame like H-Anim's, so no frame change is applied: the
 * test checks that the retargeter found the identity too. Both skeletons go through the test's
 * own forward kinematics (test_fk), not the motion core's. */
static void score(const hk_motion *src, const hk_motion *out, angle_stats *st)
{
    /* the test's kinematics agree with the core's on the mocap itself, so an angle error
     * below is the retargeter's, not the oracle's */
    double *q = malloc(7 * sizeof(double) * src->joint_count), *p = q + 4 * src->joint_count;
    double *tp = malloc(3 * sizeof(double) * src->joint_count);
    for (uint32_t f = 0; f < src->frame_count; f += 97) {
        hkp_motion_fk(src, f, q, p, NULL);
        test_fk(src, f, tp);
        for (uint32_t k = 0; k < 3 * src->joint_count; k++)
            assert_true(fabs(p[k] - tp[k]) < 1e-9 * (1 + fabs(p[k])));
    }
    free(q);
    free(tp);
    assert_int_equal(test_bone_angles(src, out, 0, &st->mean, &st->max, st->bone_mean), 0);
}

static int load_cmu(hk_motion **m)
{
    char path[512];
    if (!bvh_path("01_01.bvh", path, sizeof path))
        return -1;
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_bvh_read_file(path, &mo_alloc, m, &d), 0);
    return 0;
}

/* Retargets, checks the output's structure and scores it. */
static void retarget_and_score(const hk_motion *src, const hk_joint *joints, uint32_t nj,
                               const char *label, double *mean_out, double *max_out)
{
    hkp_map map;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_map_resolve("auto", src, &map, &err), 0);
    assert_string_equal(map.name, "cmu");
    hkp_retarget_params p = {0, -1, 0, 1, 0, NULL};
    hk_motion *out;
    hkp_retarget_info info;
    if (hkp_retarget(src, joints, nj, &map, &p, &mo_alloc, &out, &info, &err)) {
        print_error("%s\n", err.err);
        fail();
    }
    /* structure: same joints and order, offsets = centre differences, 6 + 3 (n-1) channels */
    assert_int_equal(out->joint_count, nj);
    assert_int_equal(out->frame_count, src->frame_count);
    assert_int_equal(out->channel_count, 3 + 3 * nj);
    assert_true(fabs(out->frame_time - src->frame_time) < 1e-12);
    for (uint32_t j = 0; j < nj; j++) {
        assert_string_equal(out->joints[j].name, joints[j].name);
        assert_int_equal(out->joints[j].parent, joints[j].parent);
        for (int k = 0; k < 3; k++) {
            double want = joints[j].center[k] -
                          (j ? joints[joints[j].parent].center[k] : 0);
            assert_true(fabs(out->joints[j].offset[k] - want) < 1e-12);
        }
    }
    assert_int_equal(out->joints[0].channel_count, 6);
    assert_int_equal(out->joints[0].channels[0], HK_CHANNEL_XPOSITION);
    /* the CMU frame is the H-Anim frame */
    static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (int k = 0; k < 9; k++)
        assert_true(fabs(info.frame[k] - I[k]) < 1e-12);
    assert_int_equal(info.mapped, 17); /* all of LOA-1 but sacroiliac */
    /* scale: CMU's units are about 1/0.056 m (legs ~14.6 units vs ~0.84 m) */
    assert_true(info.scale > 0.04 && info.scale < 0.08);

    angle_stats st;
    score(src, out, &st);
    double mean2, max2;
    uint32_t bones;
    assert_int_equal(hkp_retarget_bone_angles(src, out, &info, 0, &mean2, &max2, &bones), 0);
    print_message("%-22s scale %.5f, bone angles over %u frames: mean %.4f deg, max %.4f deg "
                  "(stage metric over %u bones: mean %.4f, max %.4f)\n", label, info.scale,
                  out->frame_count, st.mean, st.max, bones, mean2, max2);
    /* rest-aligned bones are carried exactly: only rounding is left */
    assert_true(st.mean <= 1e-3);
    assert_true(st.max <= 1e-2);
    /* the feet stay on the ground: the lowest foot joint over the clip is at its rest height */
    double *q = malloc(7 * sizeof(double) * nj), *pp = q + 4 * nj;
    double lowest = 1e9, rest_lowest = 1e9;
    for (uint32_t j = 0; j < nj; j++)
        rest_lowest = fmin(rest_lowest, joints[j].center[1]);
    for (uint32_t f = 0; f < out->frame_count; f += 4) {
        hkp_motion_fk(out, f, q, pp, NULL);
        for (uint32_t j = 0; j < nj; j++)
            lowest = fmin(lowest, pp[3 * j + 1]);
    }
    assert_true(fabs(lowest - rest_lowest) < 0.02);
    /* the first frame stands where the skeleton stands (root_xz: first) */
    hkp_motion_fk(out, 0, q, pp, NULL);
    assert_true(fabs(pp[0] - joints[0].center[0]) < 1e-9 && fabs(pp[2] - joints[0].center[2]) < 1e-9);
    free(q);
    if (mean_out)
        *mean_out = st.mean;
    if (max_out)
        *max_out = st.max;
    free(out);
    hkp_map_free(&map);
}

static void test_cmu_default_skeleton(void **state)
{
    (void)state;
    hk_motion *m;
    if (load_cmu(&m))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
    hk_joint j[18];
    loa1_skeleton(j, NULL);
    retarget_and_score(m, j, 18, "H-Anim default", NULL, NULL);
    free(m);
}

static void test_cmu_shared_bodies(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    hk_motion *m;
    if (load_cmu(&m))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
    static const char *const bodies[] = {"avg_female", "avg_male", "heavy_male",
                                         "tall_thin_female", "short_muscular_male",
                                         "armsdown_female_ascii"};
    for (size_t b = 0; b < sizeof bodies / sizeof bodies[0]; b++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/bodies/%s/reference_joints.tsv", data, bodies[b]);
        hk_joint j[18];
        double floor_z = strstr(bodies[b], "armsdown") ? -0.75 : -0.70;
        assert_int_equal(loa1_from_reference(path, floor_z, j), 0);
        retarget_and_score(m, j, 18, bodies[b], NULL, NULL);
    }
    free(m);
}

/* A mocap in a T-pose whose zero pose is rotated (Z up, facing -Y, as a scanner would have it),
 * with arms straight out: frame 0 is the T-pose, frame 1 drops the arms 70 degrees. The
 * retargeted skeleton's arms must be horizontal in frame 0 although its rest has them down. */
static const char zup_bvh[] =
    "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation "
    "Yrotation Xrotation\n"
    " JOINT LeftUpLeg\n {\n OFFSET 10 0 -5\n CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "  JOINT LeftLeg\n  {\n  OFFSET 0 0 -40\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "   JOINT LeftFoot\n   {\n   OFFSET 0 0 -40\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "   End Site\n   {\n   OFFSET 0 -10 -5\n   }\n   }\n  }\n }\n"
    " JOINT RightUpLeg\n {\n OFFSET -10 0 -5\n CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "  JOINT RightLeg\n  {\n  OFFSET 0 0 -40\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "   JOINT RightFoot\n   {\n   OFFSET 0 0 -40\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "   End Site\n   {\n   OFFSET 0 -10 -5\n   }\n   }\n  }\n }\n"
    " JOINT Spine\n {\n OFFSET 0 0 10\n CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "  JOINT Head\n  {\n  OFFSET 0 0 50\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "  End Site\n  {\n  OFFSET 0 0 20\n  }\n  }\n"
    "  JOINT LeftArm\n  {\n  OFFSET 18 0 40\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "   JOINT LeftForeArm\n   {\n   OFFSET 30 0 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    JOINT LeftHand\n    {\n    OFFSET 25 0 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    End Site\n    {\n    OFFSET 10 0 0\n    }\n    }\n   }\n  }\n"
    "  JOINT RightArm\n  {\n  OFFSET -18 0 40\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "   JOINT RightForeArm\n   {\n   OFFSET -30 0 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    JOINT RightHand\n    {\n    OFFSET -25 0 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    End Site\n    {\n    OFFSET -10 0 0\n    }\n    }\n   }\n  }\n }\n}\n"
    "MOTION\nFrames: 2\nFrame Time: 0.04\n";

static void test_zup_tpose(void **state)
{
    (void)state;
    hk_motion *m;
    hkp_diag d = {{0}, NULL, NULL};
    /* 48 channels: two rows, the root at height 90 then raised by 5 */
    char text[8192];
    size_t len = (size_t)snprintf(text, sizeof text, "%s", zup_bvh);
    for (int r = 0; r < 2; r++) {
        len += (size_t)snprintf(text + len, sizeof text - len, "0 0 %d", 90 + 5 * r);
        for (int c = 3; c < 48; c++)
            len += (size_t)snprintf(text + len, sizeof text - len, " 0");
        len += (size_t)snprintf(text + len, sizeof text - len, "\n");
    }
    if (hkp_bvh_read_mem(text, len, "zup.bvh", &mo_alloc, &m, &d)) {
        print_error("%s\n", d.err);
        fail();
    }
    /* frame 1: left arm down 70 degrees: rotate about the mocap's forward axis (-Y) */
    int la = test_joint(m, "LeftArm");
    assert_true(la > 0);
    /* channels Z Y X: a Y rotation of +70 deg turns +X towards +Z... we want -Z (down), so -70
     * about Y turns +X to (cos, 0, sin(70))? Rotation about +Y by t: x -> (cos t, 0, -sin t). */
    m->frames[m->channel_count + m->joints[la].first_channel + 1] = 70;
    hkp_map map;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_map_resolve("cmu", m, &map, &err), 0);
    hk_joint j[18];
    loa1_skeleton(j, NULL);
    hkp_retarget_params p = {0, -1, 0, 1, 0, NULL};
    hk_motion *out;
    hkp_retarget_info info;
    if (hkp_retarget(m, j, 18, &map, &p, &mo_alloc, &out, &info, &err)) {
        print_error("%s\n", err.err);
        fail();
    }
    /* mocap (x, y, z) -> H-Anim: left +X stays, up +Z -> +Y, facing -Y -> +Z */
    static const double F[9] = {1, 0, 0, 0, 0, 1, 0, -1, 0};
    for (int k = 0; k < 9; k++)
        assert_true(fabs(info.frame[k] - F[k]) < 1e-12);
    double q[4 * 18], pp[3 * 18];
    int he = 13, hw = 14, hs = 12; /* l_elbow, l_radiocarpal, l_shoulder */
    hkp_motion_fk(out, 0, q, pp, NULL);
    double dir[3];
    for (int k = 0; k < 3; k++)
        dir[k] = pp[3 * he + k] - pp[3 * hs + k];
    double l = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    assert_true(dir[0] / l > 0.999); /* T-pose: the upper arm points to the left, +X */
    for (int k = 0; k < 3; k++)
        dir[k] = pp[3 * hw + k] - pp[3 * he + k];
    l = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    assert_true(dir[0] / l > 0.999);
    /* frame 1: 70 degrees below the horizontal, in the frontal plane */
    hkp_motion_fk(out, 1, q, pp, NULL);
    for (int k = 0; k < 3; k++)
        dir[k] = pp[3 * he + k] - pp[3 * hs + k];
    l = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    double down = asin(-dir[1] / l) * 180 / M_PI;
    assert_true(fabs(down - 70) < 0.01);
    assert_true(fabs(dir[2] / l) < 1e-6);
    /* the root rose by 5 mocap units, scaled: legs 80 units -> about 0.84 m */
    double lift = (out->frames[out->channel_count + 1] - out->frames[1]);
    assert_true(fabs(lift - 5 * info.scale) < 1e-9);
    free(out);
    hkp_map_free(&map);
    free(m);
}

static void test_time_options(void **state)
{
    (void)state;
    hk_motion *m;
    if (load_cmu(&m))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
    hkp_map map;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_map_resolve("auto", m, &map, &err), 0);
    hk_joint j[18];
    loa1_skeleton(j, NULL);
    hkp_retarget_info info;
    /* frames 100..339 at 120 Hz resampled to 30 Hz: 60 frames; frame k = source 100 + 4k */
    hkp_retarget_params full = {0, -1, 0, 1, 0, NULL}, part = {100, 339, 30, 1, 0, NULL};
    hk_motion *a, *b;
    assert_int_equal(hkp_retarget(m, j, 18, &map, &full, &mo_alloc, &a, &info, &err), 0);
    assert_int_equal(hkp_retarget(m, j, 18, &map, &part, &mo_alloc, &b, &info, &err), 0);
    assert_int_equal(b->frame_count, 60);
    assert_true(fabs(b->frame_time - 1.0 / 30) < 1e-12);
    double qa[72], pa[54], qb[72], pb[54];
    for (uint32_t k = 0; k < b->frame_count; k++) {
        hkp_motion_fk(a, 100 + 4 * k, qa, pa, NULL);
        hkp_motion_fk(b, k, qb, pb, NULL);
        for (int jj = 1; jj < 18; jj++)
            /* 1e-3 rad: the file's frame time .0083333 is not exactly 1/120 s, so the 30 Hz
             * samples fall up to 0.1% of a frame off the source frames */
            if (hkp_quat_angle(qa + 4 * jj, qb + 4 * jj) > 1e-3) {
                print_error("frame %u joint %d: %g rad\n", k, jj,
                            hkp_quat_angle(qa + 4 * jj, qb + 4 * jj));
                fail();
            }
    }
    free(b);
    /* half speed: twice the frames at the same rate, midpoints interpolated */
    hkp_retarget_params slow = {0, 99, 0, 2, 0, NULL};
    assert_int_equal(hkp_retarget(m, j, 18, &map, &slow, &mo_alloc, &b, &info, &err), 0);
    assert_true(fabs(b->frame_time - 2 * m->frame_time) < 1e-12);
    assert_int_equal(b->frame_count, 100);
    free(b);
    hkp_retarget_params slow2 = {0, 99, 120, 2, 0, NULL};
    assert_int_equal(hkp_retarget(m, j, 18, &map, &slow2, &mo_alloc, &b, &info, &err), 0);
    /* 99 source steps of 2 x 0.0083333 s at 1/120 s: floor(197.9992) + 1 frames */
    assert_int_equal(b->frame_count, (uint32_t)floor(99 * 2 * m->frame_time * 120 + 1e-6) + 1);
    hkp_motion_fk(a, 10, qa, pa, NULL);
    hkp_motion_fk(b, 20, qb, pb, NULL);
    for (int jj = 1; jj < 18; jj++)
        assert_true(hkp_quat_angle(qa + 4 * jj, qb + 4 * jj) < 1e-3);
    free(b);
    /* bad range */
    hkp_retarget_params bad = {5000, -1, 0, 1, 0, NULL};
    assert_int_equal(hkp_retarget(m, j, 18, &map, &bad, &mo_alloc, &b, &info, &err), HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "frames 0..2751");
    free(a);
    hkp_map_free(&map);
    free(m);
}

static void test_maps(void **state)
{
    (void)state;
    hkp_map map;
    hkp_diag err = {{0}, NULL, NULL};
    /* each shipped table parses and maps the root */
    const char *names[4] = {"cmu", "makehuman", "biovision", "mixamo"};
    for (int i = 0; i < 4; i++) {
        assert_int_equal(hkp_map_resolve(names[i], NULL, &map, &err), 0);
        int has_root = 0;
        for (uint32_t r = 0; r < map.count; r++)
            has_root |= !strcmp(map.rows[r].hanim, "humanoid_root");
        assert_true(has_root);
        hkp_map_free(&map);
    }
    /* auto: a Mixamo-named and a Poser-named skeleton pick their tables */
    const char *tpl = "HIERARCHY\nROOT %s\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation "
                      "Zrotation\nJOINT %s\n{\nOFFSET 0 1 0\nCHANNELS 3 Xrotation Yrotation "
                      "Zrotation\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0\n";
    const char *cases[3][3] = {{"mixamorig:Hips", "mixamorig:Spine", "mixamo"},
                               {"hip", "abdomen", "biovision"},
                               {"root", "spine05", "makehuman"}};
    for (int i = 0; i < 3; i++) {
        char b[512];
        hk_motion *m;
        hkp_diag d = {{0}, NULL, NULL};
        snprintf(b, sizeof b, "HIERARCHY\nROOT %s\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation "
                 "Yrotation Zrotation\nJOINT %s\n{\nOFFSET 0 1 0\nCHANNELS 3 Xrotation Yrotation "
                 "Zrotation\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0\n",
                 cases[i][0], cases[i][1]);
        assert_int_equal(hkp_bvh_read_mem(b, strlen(b), "m.bvh", &mo_alloc, &m, &d), 0);
        assert_int_equal(hkp_map_resolve("auto", m, &map, &err), 0);
        assert_string_equal(map.name, cases[i][2]);
        assert_int_equal(hkp_map_find(&map, m, "humanoid_root"), 0);
        hkp_map_free(&map);
        free(m);
    }
    (void)tpl;
    /* Boxing_Toes (Biovision sample names) picks the biovision table */
    char path[512];
    if (bvh_path("Boxing_Toes.bvh", path, sizeof path)) {
        hk_motion *m;
        hkp_diag d = {{0}, NULL, NULL};
        assert_int_equal(hkp_bvh_read_file(path, &mo_alloc, &m, &d), 0);
        assert_int_equal(hkp_map_resolve("auto", m, &map, &err), 0);
        assert_string_equal(map.name, "biovision");
        hk_joint j[18];
        loa1_skeleton(j, NULL);
        hkp_retarget_params p = {0, -1, 0, 1, 0, NULL};
        hk_motion *out;
        hkp_retarget_info info;
        assert_int_equal(hkp_retarget(m, j, 18, &map, &p, &mo_alloc, &out, &info, &err), 0);
        double mean, max;
        uint32_t bones;
        assert_int_equal(hkp_retarget_bone_angles(m, out, &info, 0, &mean, &max, &bones), 0);
        print_message("Boxing_Toes onto H-Anim default: %u mapped, %u bones, mean %.4f max "
                      "%.4f deg\n", info.mapped, bones, mean, max);
        assert_true(mean <= 5 && max <= 15);
        free(out);
        hkp_map_free(&map);
        free(m);
    }
    /* table errors name the line */
    assert_int_equal(hkp_map_parse("# c\nHips\thumanoid_root\nbroken line\n", "t.tsv", &map, &err), HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "t.tsv:3:");
    assert_int_equal(hkp_map_resolve("/nonexistent/table.tsv", NULL, &map, &err), HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "/nonexistent/table.tsv");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_maps),
        cmocka_unit_test(test_zup_tpose),
        cmocka_unit_test(test_cmu_default_skeleton),
        cmocka_unit_test(test_cmu_shared_bodies),
        cmocka_unit_test(test_time_options),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
