/* BVH reader/writer and forward kinematics (plugins/motion/hk_bvh.c, hk_fk.c), including the
 * cross-check against three.js's BVHLoader on Debian's assimp-testmodels BVH files. */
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
#include <unistd.h>

typedef struct warn_log {
    int count;
    char last[512];
} warn_log;

static void collect_warn(void *user, const char *msg)
{
    warn_log *w = user;
    w->count++;
    snprintf(w->last, sizeof w->last, "%s", msg);
}

/* CRLF, tabs, a ZXY root with 6 channels, a ZYX chain, an XYZ joint with only 3 position
 * channels, and two end sites. */
static const char small_bvh[] =
    "HIERARCHY\r\n"
    "ROOT Hips\r\n"
    "{\r\n"
    "\tOFFSET 0.0 10.0 0.0\r\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
    "\tJOINT Spine\r\n"
    "\t{\r\n"
    "\t\tOFFSET 0 5 0\r\n"
    "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\r\n"
    "\t\tEnd Site\r\n"
    "\t\t{\r\n"
    "\t\t\tOFFSET 0 3 0\r\n"
    "\t\t}\r\n"
    "\t}\r\n"
    "\tJOINT Left Leg\r\n" /* a name with a space */
    "\t{\r\n"
    "\t\tOFFSET 2 -1 0\r\n"
    "\t\tCHANNELS 3 Xrotation Yrotation Zrotation\r\n"
    "\t\tEnd Site\r\n"
    "\t\t{\r\n"
    "\t\t\tOFFSET 0 -8 0\r\n"
    "\t\t}\r\n"
    "\t}\r\n"
    "}\r\n"
    "MOTION\r\n"
    "Frames: 2\r\n"
    "Frame Time: 0.033333\r\n"
    "1 2 3 90 0 0 0 0 0 0 0 0\r\n"
    "0.5 0 -1 0 45 30 10 20 30 -90 0 0\r\n";

static void test_small(void **state)
{
    (void)state;
    hk_motion *m;
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_bvh_read_mem(small_bvh, strlen(small_bvh), "small.bvh", &mo_alloc, &m, &d), 0);
    assert_int_equal(m->joint_count, 3);
    assert_int_equal(m->channel_count, 12);
    assert_int_equal(m->frame_count, 2);
    assert_true(fabs(m->frame_time - 0.033333) < 1e-12);
    assert_string_equal(m->joints[0].name, "Hips");
    assert_string_equal(m->joints[2].name, "Left Leg");
    assert_int_equal(m->joints[0].parent, -1);
    assert_int_equal(m->joints[1].parent, 0);
    assert_int_equal(m->joints[2].parent, 0);
    assert_int_equal(m->joints[0].channels[3], HK_CHANNEL_ZROTATION);
    assert_int_equal(m->joints[0].channels[4], HK_CHANNEL_XROTATION);
    assert_int_equal(m->joints[1].first_channel, 6);
    assert_int_equal(m->joints[1].channels[1], HK_CHANNEL_YROTATION);
    assert_int_equal(m->joints[2].first_channel, 9);
    assert_true(m->joints[1].has_end && m->joints[2].has_end);
    assert_true(m->joints[2].end_offset[1] == -8);
    assert_true(m->frames[12 + 4] == 45);

    /* frame 0: root at offset + (1,2,3), rotated 90 deg about Z: the spine (0,5,0) points -X */
    double q[12], p[9], e[9];
    hkp_motion_fk(m, 0, q, p, e);
    assert_true(fabs(p[0] - 1) < 1e-12 && fabs(p[1] - 12) < 1e-12 && fabs(p[2] - 3) < 1e-12);
    assert_true(fabs(p[3] - (1 - 5)) < 1e-12 && fabs(p[4] - 12) < 1e-12);
    assert_true(fabs(e[3] - (1 - 8)) < 1e-12); /* spine end site 3 further along -X */
    /* rest pose: offsets only */
    hkp_motion_fk(m, UINT32_MAX, q, p, e);
    assert_true(p[1] == 10 && p[4] == 15 && e[7] == 1);
    free(m);
}

static void test_rows_vs_frames(void **state)
{
    (void)state;
    /* one extra row (as Debian's Boxing_Toes.bvh) and one missing row: warn, use the rows */
#define ROWS_BVH(frames)                                                                   \
    "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n}\nMOTION\n" \
    "Frames: " frames "\nFrame Time: 0.01\n1 2 3\n4 5 6\n\n"
    const char *texts[2] = {ROWS_BVH("1"), ROWS_BVH("3")};
    for (int t = 0; t < 2; t++) {
        char buf[512];
        snprintf(buf, sizeof buf, "%s", texts[t]);
        warn_log w = {0, ""};
        hkp_diag d = {{0}, collect_warn, &w};
        hk_motion *m;
        assert_int_equal(hkp_bvh_read_mem(buf, strlen(buf), "rows.bvh", &mo_alloc, &m, &d), 0);
        assert_int_equal(m->frame_count, 2);
        assert_int_equal(w.count, 1);
        HK_ASSERT_CONTAINS(w.last, "rows.bvh:8:");
        HK_ASSERT_CONTAINS(w.last, "2 data rows");
        free(m);
    }
    /* a header asking for 10^15 frames with 2 rows allocates nothing big */
    const char *buf = ROWS_BVH("1000000000000000");
    warn_log w = {0, ""};
    hkp_diag d = {{0}, collect_warn, &w};
    hk_motion *m;
    assert_int_equal(hkp_bvh_read_mem(buf, strlen(buf), "big.bvh", &mo_alloc, &m, &d), 0);
    assert_int_equal(m->frame_count, 2);
    free(m);
}

/* Each malformed file must fail with "name:line:" and a hint. */
static void expect_fail(const char *text, const char *where, const char *hint)
{
    hk_motion *m;
    hkp_diag d = {{0}, NULL, NULL};
    int r = hkp_bvh_read_mem(text, strlen(text), "bad.bvh", &mo_alloc, &m, &d);
    if (r == 0) {
        free(m);
        print_error("expected an error for:\n%s\n", text);
        fail();
    }
    HK_ASSERT_CONTAINS(d.err, where);
    HK_ASSERT_CONTAINS(d.err, hint);
}

static void test_errors(void **state)
{
    (void)state;
    const char *head = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
    char b[2048];
    expect_fail("", "bad.bvh:1:", "HIERARCHY");
    expect_fail("HIERARCHY\nJOINT a\n", "bad.bvh:2:", "ROOT");
    expect_fail("HIERARCHY\nROOT\n{\n", "bad.bvh:2:", "joint name");
    expect_fail("HIERARCHY\nROOT a\n{\nOFFSET 0 x 0\n", "bad.bvh:4:", "number for OFFSET");
    expect_fail("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 7\n", "bad.bvh:5:", "0 to 6");
    expect_fail("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Wrotation\n",
                "bad.bvh:5:", "channel name");
    expect_fail("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation Xrotation\n",
                "bad.bvh:5:", "twice");
    snprintf(b, sizeof b, "%sJOINT b\n{\nOFFSET 1 1 1\n", head);
    expect_fail(b, "bad.bvh:9:", "CHANNELS");
    snprintf(b, sizeof b, "%sEnd Site\n{\nOFFSET 1 1\n}\n", head);
    expect_fail(b, "bad.bvh:9:", "End Site OFFSET");
    snprintf(b, sizeof b, "%sEnd Site\n{\nOFFSET 1 1 1\n}\nEnd Site\n{\nOFFSET 1 1 1\n}\n}\n", head);
    expect_fail(b, "bad.bvh:10:", "second End Site");
    snprintf(b, sizeof b, "%sFOO\n", head);
    expect_fail(b, "bad.bvh:6:", "expected JOINT, End Site or '}'");
    snprintf(b, sizeof b, "%s", head);
    expect_fail(b, "bad.bvh:6:", "end of file");
    snprintf(b, sizeof b, "%s}\nROOT b\n", head);
    expect_fail(b, "bad.bvh:7:", "MOTION");
    snprintf(b, sizeof b, "%s}\nMOTION\nFrames: -1\n", head);
    expect_fail(b, "bad.bvh:8:", "frame count");
    snprintf(b, sizeof b, "%s}\nMOTION\nFrames: 1\nFrame Time: 0\n1 2 3\n", head);
    expect_fail(b, "bad.bvh:9:", "frame time");
    snprintf(b, sizeof b, "%s}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n1 2\n", head);
    expect_fail(b, "bad.bvh:11:", "2 values in a frame row, expected 3");
    snprintf(b, sizeof b, "%s}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2 3\n1 nan 3\n", head);
    expect_fail(b, "bad.bvh:11:", "number in frame data");
    snprintf(b, sizeof b, "%s}\nMOTION\nFrames: 2\nFrame Time: 0.1\n", head);
    expect_fail(b, "bad.bvh:", "no frame data");
    expect_fail("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\n", "bad.bvh:", "no channels");

    /* 5000 nested joints: refused with a limit, no stack overflow */
    size_t cap = 5000 * 64 + 256;
    char *deep = malloc(cap);
    assert_non_null(deep);
    size_t k = (size_t)snprintf(deep, cap, "%s", head);
    for (int i = 0; i < 5000; i++)
        k += (size_t)snprintf(deep + k, cap - k, "JOINT j%d\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n", i);
    expect_fail(deep, "bad.bvh:", "more than 4096 joints");
    free(deep);
}

static void assert_same_motion(const hk_motion *a, const hk_motion *b, double tol)
{
    assert_int_equal(a->joint_count, b->joint_count);
    assert_int_equal(a->channel_count, b->channel_count);
    assert_int_equal(a->frame_count, b->frame_count);
    assert_true(fabs(a->frame_time - b->frame_time) <= 1e-9 * a->frame_time);
    for (uint32_t j = 0; j < a->joint_count; j++) {
        const hk_motion_joint *x = &a->joints[j], *y = &b->joints[j];
        assert_string_equal(x->name, y->name);
        assert_int_equal(x->parent, y->parent);
        assert_int_equal(x->channel_count, y->channel_count);
        assert_int_equal(x->first_channel, y->first_channel);
        assert_memory_equal(x->channels, y->channels, sizeof x->channels);
        assert_int_equal(x->has_end, y->has_end);
        for (int k = 0; k < 3; k++) {
            assert_true(fabs(x->offset[k] - y->offset[k]) <= tol);
            assert_true(fabs(x->end_offset[k] - y->end_offset[k]) <= tol);
        }
    }
    for (size_t i = 0; i < (size_t)a->channel_count * a->frame_count; i++)
        if (fabs(a->frames[i] - b->frames[i]) > tol) {
            print_error("value %zu: %.9g vs %.9g\n", i, a->frames[i], b->frames[i]);
            fail();
        }
}

static void roundtrip(const hk_motion *m, const char *tag)
{
    char *dir = hk_tmpdir(tag);
    char *path = hk_path(dir, "rt.bvh");
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_bvh_write_file(path, m, 6, &d), 0);
    hk_motion *r;
    if (hkp_bvh_read_file(path, &mo_alloc, &r, &d)) {
        print_error("%s\n", d.err);
        fail();
    }
    assert_same_motion(m, r, 5.01e-7);
    free(r);
    free(path);
    hk_tmpdir_remove(dir);
}

static void test_roundtrip_small(void **state)
{
    (void)state;
    hk_motion *m;
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_bvh_read_mem(small_bvh, strlen(small_bvh), "small.bvh", &mo_alloc, &m, &d), 0);
    /* values that need all six decimals */
    for (size_t i = 0; i < (size_t)m->channel_count * m->frame_count; i++)
        m->frames[i] += 0.1234567 * (double)(i % 7) - 0.3;
    roundtrip(m, "motion-rt-small");
    free(m);
}

typedef struct deb_file {
    const char *name;
    uint32_t joints, frames_header, rows;
    double fps;
    uint32_t rot0; /* first rotation channel of joint 1 */
} deb_file;

static const deb_file deb_files[3] = {
    {"01_01.bvh", 31, 2752, 2752, 120, HK_CHANNEL_ZROTATION},
    {"01_03.bvh", 31, 0, 0, 120, HK_CHANNEL_ZROTATION},
    {"Boxing_Toes.bvh", 21, 3069, 3070, 100, HK_CHANNEL_ZROTATION},
};

static void test_debian_files(void **state)
{
    (void)state;
    char path[512];
    if (!bvh_path("01_01.bvh", path, sizeof path))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)"); /* apt-get install assimp-testmodels */
    for (int i = 0; i < 3; i++) {
        if (!bvh_path(deb_files[i].name, path, sizeof path))
            HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
        warn_log w = {0, ""};
        hkp_diag d = {{0}, collect_warn, &w};
        hk_motion *m;
        if (hkp_bvh_read_file(path, &mo_alloc, &m, &d)) {
            print_error("%s\n", d.err);
            fail();
        }
        assert_int_equal(m->joint_count, deb_files[i].joints);
        if (deb_files[i].rows)
            assert_int_equal(m->frame_count, deb_files[i].rows);
        assert_true(fabs(1.0 / m->frame_time - deb_files[i].fps) < 0.01);
        assert_int_equal(m->joints[1].channels[0], deb_files[i].rot0);
        assert_int_equal(m->joints[0].channel_count, 6);
        if (i == 2) { /* ZXY, and the extra row */
            assert_int_equal(m->joints[1].channels[1], HK_CHANNEL_XROTATION);
            assert_int_equal(w.count, 1);
            HK_ASSERT_CONTAINS(w.last, "3070 data rows");
        } else {
            assert_int_equal(m->joints[1].channels[1], HK_CHANNEL_YROTATION);
            assert_int_equal(w.count, 0);
        }
        if (i == 0)
            roundtrip(m, "motion-rt-cmu");
        free(m);
    }
}

/* ---- three.js cross-check ---- */

static int threejs_ready(char *script, size_t n)
{
    char mod[1024];
    snprintf(script, n, "%s/tests/motion/threejs/bvh_positions.mjs", HK_TEST_SOURCE_DIR);
    snprintf(mod, sizeof mod,
             "%s/tests/motion/threejs/node_modules/three/examples/jsm/loaders/BVHLoader.js",
             HK_TEST_SOURCE_DIR);
    if (access(mod, R_OK) != 0)
        return 0;
    hk_cmd_result r = hk_run_shell("node --version");
    int ok = r.exit_code == 0 && r.out[0] == 'v' && atoi(r.out + 1) >= 18;
    hk_cmd_free(&r);
    return ok;
}

static void test_threejs(void **state)
{
    (void)state;
    char script[1024], path[512];
    if (!threejs_ready(script, sizeof script)) {
        HK_SKIP("node >= 18 or three.js missing (scripts/setup-node.sh)");
    }
    if (!bvh_path("01_01.bvh", path, sizeof path))
        HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
    for (int i = 0; i < 3; i++) {
        if (!bvh_path(deb_files[i].name, path, sizeof path))
            HK_SKIP("CMU BVH files absent (apt-get install assimp-testmodels)");
        hk_motion *m;
        hkp_diag d = {{0}, NULL, NULL};
        assert_int_equal(hkp_bvh_read_file(path, &mo_alloc, &m, &d), 0);
        char cmd[2048];
        snprintf(cmd, sizeof cmd, "node '%s' '%s'", script, path);
        hk_cmd_result r = hk_run_shell(cmd);
        HK_ASSERT_EXIT(r, 0);
        unsigned nb = 0, nf = 0;
        assert_int_equal(sscanf(r.out, "bones %u frames %u", &nb, &nf), 2);
        /* bones: the joints, each followed by its end site when it has one */
        uint32_t ne = 0;
        for (uint32_t j = 0; j < m->joint_count; j++)
            ne += m->joints[j].has_end;
        assert_int_equal(nb, m->joint_count + ne);
        /* three.js reads the header's frame count; we read every row */
        assert_true(nf <= m->frame_count && nf + 1 >= m->frame_count);
        char *p = strchr(r.out, '\n');
        p = strchr(p + 1, '\n') + 1;
        double *q = malloc(4 * sizeof(double) * m->joint_count);
        double *pos = malloc(3 * sizeof(double) * m->joint_count);
        double *end = malloc(3 * sizeof(double) * m->joint_count);
        /* the skeleton's size: the rest pose's bounding box diagonal */
        hkp_motion_fk(m, UINT32_MAX, q, pos, end);
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
        for (uint32_t j = 0; j < m->joint_count; j++)
            for (int k = 0; k < 3; k++) {
                lo[k] = fmin(lo[k], pos[3 * j + k]);
                hi[k] = fmax(hi[k], pos[3 * j + k]);
            }
        double size = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                           (hi[2] - lo[2]) * (hi[2] - lo[2]));
        double maxerr = 0;
        for (unsigned f = 0; f < nf; f++) {
            hkp_motion_fk(m, f, q, pos, end);
            for (uint32_t j = 0; j < m->joint_count; j++) {
                for (int pass = 0; pass < 1 + (int)m->joints[j].has_end; pass++) {
                    const double *mine = pass ? end + 3 * j : pos + 3 * j;
                    for (int k = 0; k < 3; k++) {
                        char *e;
                        double v = strtod(p, &e);
                        assert_true(e != p);
                        p = e;
                        maxerr = fmax(maxerr, fabs(v - mine[k]));
                    }
                }
            }
        }
        print_message("%s: %u frames x %u bones, max |three.js - hk| = %.3g (%.3g of the "
                      "skeleton size %.4g)\n", deb_files[i].name, nf, nb, maxerr, maxerr / size,
                      size);
        assert_true(maxerr <= 1e-4 * size);
        free(q);
        free(pos);
        free(end);
        hk_cmd_free(&r);
        free(m);
    }
}

static void test_euler(void **state)
{
    (void)state;
    static const unsigned orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                          {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    unsigned seed = 12345;
    for (int o = 0; o < 6; o++)
        for (int t = 0; t < 400; t++) {
            double e[3], q[4], e2[3], q2[4];
            for (int k = 0; k < 3; k++) {
                seed = seed * 1103515245u + 12345u;
                e[k] = ((seed >> 8) % 36000) / 100.0 - 180.0;
            }
            if (t % 50 == 0)
                e[1] = (t % 100 == 0) ? 90 : -90; /* gimbal lock */
            hkp_quat_from_euler_deg(q, orders[o], e);
            assert_int_equal(hkp_quat_to_euler_deg(e2, orders[o], q), 0);
            hkp_quat_from_euler_deg(q2, orders[o], e2);
            if (hkp_quat_angle(q, q2) > 1e-6) {
                print_error("order %d: (%g %g %g) -> (%g %g %g)\n", o, e[0], e[1], e[2], e2[0],
                            e2[1], e2[2]);
                fail();
            }
        }
    unsigned bad[3] = {0, 0, 1};
    double e[3], q[4] = {1, 0, 0, 0};
    assert_int_equal(hkp_quat_to_euler_deg(e, bad, q), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_small),          cmocka_unit_test(test_rows_vs_frames),
        cmocka_unit_test(test_errors),         cmocka_unit_test(test_roundtrip_small),
        cmocka_unit_test(test_euler),          cmocka_unit_test(test_debian_files),
        cmocka_unit_test(test_threejs),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
