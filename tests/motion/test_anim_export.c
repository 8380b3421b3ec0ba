/* plugins/hanim/hk_anim_export: X3D interpolators + ROUTEs (schema-valid), HAnimMotion
 * (well-formed) and VRML97 interpolators, on a retargeted CMU clip (or, without the Debian
 * files, a synthetic motion on the same skeleton). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_anim_export.h"
#include "hk_motion.h"
#include "hk_testutil.h"
#include "motion_testdata.h"

#include <hk_quat.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* 40 frames on the H-Anim default skeleton: the CMU walk, or a synthetic swing. */
static void make_motion(hk_motion **out)
{
    hk_joint j[18];
    loa1_skeleton(j, NULL);
    char path[512];
    hk_motion *src;
    hkp_diag d = {{0}, NULL, NULL};
    if (bvh_path("01_01.bvh", path, sizeof path)) {
        assert_int_equal(hkp_bvh_read_file(path, &mo_alloc, &src, &d), 0);
    } else {
        static const char t[] = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition "
            "Yposition Zposition Zrotation Yrotation Xrotation\nJOINT LeftUpLeg\n{\nOFFSET 1 0 0\n"
            "CHANNELS 3 Zrotation Yrotation Xrotation\nJOINT LeftLeg\n{\nOFFSET 0 -4 0\nCHANNELS 3 "
            "Zrotation Yrotation Xrotation\nJOINT LeftFoot\n{\nOFFSET 0 -4 0\nCHANNELS 3 Zrotation "
            "Yrotation Xrotation\n}\n}\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n"
            "0 9 0 0 0 0 0 0 0 0 0 0 0 0 0\n0 9 1 10 0 0 30 0 0 0 0 -40 0 0 0\n";
        assert_int_equal(hkp_bvh_read_mem(t, strlen(t), "synthetic.bvh", &mo_alloc, &src, &d), 0);
    }
    hkp_map map;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_map_resolve("auto", src, &map, &err), 0);
    hkp_retarget_params p = {0, src->frame_count > 40 ? 39 : -1, 0, 1, 0, NULL};
    hkp_retarget_info info;
    if (hkp_retarget(src, j, 18, &map, &p, &mo_alloc, out, &info, &err)) {
        print_error("%s\n", err.err);
        fail();
    }
    hkp_map_free(&map);
    free(src);
}

/* The humanoid around the animation: nested HAnimJoints with DEF hanim_<name>. */
static void write_humanoid(FILE *f, const hk_motion *m, int with_motion)
{
    fputs("<HAnimHumanoid DEF='hanim_Humanoid' name='Humanoid' version='2.0' loa='1'>\n", f);
    double c[3 * 18];
    for (uint32_t j = 0; j < m->joint_count; j++)
        for (int k = 0; k < 3; k++)
            c[3 * j + k] = m->joints[j].offset[k] +
                           (m->joints[j].parent >= 0 ? c[3 * m->joints[j].parent + k] : 0);
    /* depth-first with explicit closing: joints are in pre-order */
    int stack[32], depth = 0;
    for (uint32_t j = 0; j < m->joint_count; j++) {
        while (depth > 0 && stack[depth - 1] != m->joints[j].parent) {
            fputs("</HAnimJoint>\n", f);
            depth--;
        }
        fprintf(f, "<HAnimJoint DEF='hanim_%s' name='%s' center='%.4f %.4f %.4f'%s>\n",
                m->joints[j].name, m->joints[j].name, c[3 * j], c[3 * j + 1], c[3 * j + 2],
                j == 0 ? " containerField='skeleton'" : "");
        stack[depth++] = (int)j;
    }
    while (depth-- > 0)
        fputs("</HAnimJoint>\n", f);
    for (uint32_t j = 0; j < m->joint_count; j++)
        fprintf(f, "<HAnimJoint USE='hanim_%s' containerField='joints'/>\n", m->joints[j].name);
    if (with_motion) {
        hkp_anim_export_opts o = {"hanim_", NULL, NULL, "Walk", 1, 2};
        assert_int_equal(hkp_anim_x3d_hanim_motion(f, m, &o), 0);
    }
    fputs("</HAnimHumanoid>\n", f);
}

static char *write_x3d(const char *dir, const char *name, const hk_motion *m, int variant)
{
    char *path = hk_path(dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("<?xml version='1.0' encoding='UTF-8'?>\n"
          "<X3D profile='Full' version='4.0' "
          "xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance' "
          "xsd:noNamespaceSchemaLocation='https://www.web3d.org/specifications/x3d-4.0.xsd'>\n"
          "<head><component name='HAnim' level='2'/></head>\n<Scene>\n", f);
    write_humanoid(f, m, variant == 1);
    if (variant == 0) {
        hkp_anim_export_opts o = {"hanim_", NULL, NULL, "Walk", 1, 0};
        hkp_anim a;
        assert_int_equal(hkp_anim_build(&a, m), 0);
        assert_int_equal(hkp_anim_x3d_interpolators(f, &a, &o), 0);
        hkp_anim_free(&a);
    }
    fputs("</Scene>\n</X3D>\n", f);
    assert_int_equal(fclose(f), 0);
    return path;
}

static int have_xmllint(void)
{
    hk_cmd_result r = hk_run_shell("xmllint --version");
    int ok = r.exit_code == 0;
    hk_cmd_free(&r);
    return ok;
}

static void test_x3d_interpolators(void **state)
{
    (void)state;
    hk_motion *m;
    make_motion(&m);
    char *dir = hk_tmpdir("motion-anim-x3d");
    char *path = write_x3d(dir, "interp.x3d", m, 0);
    size_t n;
    char *text = hk_read_file(path, &n);
    assert_non_null(text);
    /* one interpolator per joint with rotations, one for the root translation, two ROUTEs each */
    int interps = 0, routes = 0;
    for (char *p = text; (p = strstr(p, "<OrientationInterpolator ")); p++)
        interps++;
    for (char *p = text; (p = strstr(p, "<ROUTE ")); p++)
        routes++;
    assert_int_equal(interps, (int)m->joint_count);
    assert_non_null(strstr(text, "<PositionInterpolator DEF='Walk_humanoid_root_translation'"));
    assert_int_equal(routes, 2 * ((int)m->joint_count + 1));
    HK_ASSERT_CONTAINS(text, "toNode='hanim_l_elbow' toField='set_rotation'");
    HK_ASSERT_CONTAINS(text, "toNode='hanim_humanoid_root' toField='set_translation'");
    /* the l_elbow keyValues are its local rotations */
    char *kv = strstr(strstr(text, "DEF='Walk_l_elbow_rotation'"), "keyValue='") + 10;
    int je = 13;
    for (uint32_t f = 0; f < m->frame_count; f++) {
        double aa[4], q[4], q2[4], t[3];
        char *e;
        for (int k = 0; k < 4; k++) {
            aa[k] = strtod(kv, &e);
            assert_true(e != kv);
            kv = e;
        }
        if (*kv == ',')
            kv++;
        hkp_quat_from_axis_angle(q, aa, aa[3]);
        hkp_motion_local(m, f, (uint32_t)je, q2, t);
        assert_true(hkp_quat_angle(q, q2) < 1e-5);
    }
    free(text);
    if (have_xmllint()) {
        char cmd[2048];
        snprintf(cmd, sizeof cmd, "xmllint --noout '%s'", path);
        hk_cmd_result r = hk_run_shell(cmd);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
        char xsd[1024];
        snprintf(xsd, sizeof xsd, "%s/../shared/standards/x3d-4.0/x3d-4.0.xsd", HK_TEST_SOURCE_DIR);
        if (access(xsd, R_OK) == 0) {
            snprintf(cmd, sizeof cmd, "xmllint --noout --schema '%s' '%s'", xsd, path);
            r = hk_run_shell(cmd);
            HK_ASSERT_EXIT(r, 0);
            hk_cmd_free(&r);
        }
    }
    free(path);
    hk_tmpdir_remove(dir);
    free(m);
}

static void test_x3d_hanim_motion(void **state)
{
    (void)state;
    hk_motion *m;
    make_motion(&m);
    char *dir = hk_tmpdir("motion-anim-hm");
    char *path = write_x3d(dir, "motion.x3d", m, 1);
    size_t n;
    char *text = hk_read_file(path, &n);
    HK_ASSERT_CONTAINS(text, "containerField='motions'");
    HK_ASSERT_CONTAINS(text, "joints='humanoid_root sacroiliac l_hip");
    HK_ASSERT_CONTAINS(text, "channels='6 Xposition Yposition Zposition Zrotation Xrotation "
                             "Yrotation 3 Zrotation Xrotation Yrotation");
    /* values: frame_count x channel_count numbers equal to the motion's */
    char *v = strstr(text, "values='") + 8;
    for (size_t i = 0; i < (size_t)m->frame_count * m->channel_count; i++) {
        char *e;
        double x = strtod(v, &e);
        assert_true(e != v);
        assert_true(fabs(x - m->frames[i]) < 1e-6 + 1e-9 * fabs(x));
        v = e;
    }
    assert_true(v[0] == '\'');
    free(text);
    if (have_xmllint()) {
        char cmd[2048];
        snprintf(cmd, sizeof cmd, "xmllint --noout '%s'", path);
        hk_cmd_result r = hk_run_shell(cmd);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
    }
    free(path);
    hk_tmpdir_remove(dir);
    free(m);
}

static void test_vrml(void **state)
{
    (void)state;
    hk_motion *m;
    make_motion(&m);
    char *dir = hk_tmpdir("motion-anim-vrml");
    char *path = hk_path(dir, "anim.wrl");
    FILE *f = fopen(path, "w");
    hkp_anim_export_opts o = {"hanim_", NULL, NULL, "Walk", 1, 0};
    hkp_anim a;
    assert_int_equal(hkp_anim_build(&a, m), 0);
    assert_int_equal(hkp_anim_vrml_interpolators(f, &a, &o), 0);
    hkp_anim_free(&a);
    fclose(f);
    size_t n;
    char *text = hk_read_file(path, &n);
    int open = 0, close = 0, sq_o = 0, sq_c = 0, routes = 0;
    for (char *p = text; *p; p++) {
        open += *p == '{';
        close += *p == '}';
        sq_o += *p == '[';
        sq_c += *p == ']';
    }
    for (char *p = text; (p = strstr(p, "\nROUTE ")); p++)
        routes++;
    assert_int_equal(open, close);
    assert_int_equal(sq_o, sq_c);
    assert_int_equal(open, 1 + (int)m->joint_count + 1);
    assert_int_equal(routes, 2 * ((int)m->joint_count + 1));
    HK_ASSERT_CONTAINS(text, "DEF Walk_Clock TimeSensor { cycleInterval");
    HK_ASSERT_CONTAINS(text, "ROUTE Walk_l_elbow_rotation.value_changed TO hanim_l_elbow.set_rotation");
    free(text);
    /* an unusable motion is refused */
    hk_motion bad = *m;
    bad.frame_count = 0;
    assert_int_equal(hkp_anim_build(&a, &bad), -1);
    assert_null(a.tracks);
    f = fopen(path, "w");
    assert_int_equal(hkp_anim_vrml_interpolators(f, &a, &o), -1);
    assert_int_equal(hkp_anim_x3d_interpolators(f, &a, &o), -1);
    fclose(f);
    free(path);
    hk_tmpdir_remove(dir);
    free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_x3d_interpolators),
        cmocka_unit_test(test_x3d_hanim_motion),
        cmocka_unit_test(test_vrml),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
