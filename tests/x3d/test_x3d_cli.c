/* `hanimkit info body.x3d` (read.x3d) on what paper.yaml and paper-motion.yaml write: the
 * counts it prints equal those of an independent parse (x3d_counts.py, Python's xml.etree),
 * and bad files fail with the file, the line and what was expected. Exit 77 without python3
 * or Debian's CMU BVH files. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PAPER HK_TEST_SOURCE_DIR "/pipelines/paper.yaml"
#define PAPER_MOTION HK_TEST_SOURCE_DIR "/pipelines/paper-motion.yaml"
#define COUNTS HK_TEST_SOURCE_DIR "/tests/x3d/x3d_counts.py"
#define BVH "/usr/share/assimp/models/BVH/01_01.bvh"

/* The value after "key " on a line of the oracle's output; -1 when absent. */
static double oracle(const char *out, const char *key)
{
    char k[64];
    snprintf(k, sizeof k, "%s ", key);
    for (const char *p = out; p && *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL)
        if (!strncmp(p, k, strlen(k)))
            return strtod(p + strlen(k), NULL);
    return -1;
}

static void expect_line(const char *text, const char *line)
{
    HK_ASSERT_CONTAINS(text, line);
}

static void check_info(const char *x3d, int motion)
{
    char cmd[2048], line[256];
    snprintf(cmd, sizeof cmd, "python3 '%s' '%s'", COUNTS, x3d);
    hk_cmd_result o = hk_run_shell(cmd);
    HK_ASSERT_EXIT(o, 0);
    hk_cmd_result r = hk_run_hostv("info", x3d, NULL);
    HK_ASSERT_EXIT(r, 0);
    print_message("%s", r.out);
    expect_line(r.out, "reader: read.x3d\n");
    double nv = oracle(o.out, "vertices"), nt = oracle(o.out, "triangles");
    double nj = oracle(o.out, "joints"), ns = oracle(o.out, "sites");
    double ne = oracle(o.out, "entries"), loa = oracle(o.out, "loa");
    assert_true(nv > 1000 && nt > 2000 && nj >= 18 && ns >= 70 && ne >= nv);
    snprintf(line, sizeof line, "mesh: %.0f vertices, %.0f triangles, colours\n", nv, nt);
    expect_line(r.out, line);
    snprintf(line, sizeof line, "skeleton: %.0f joints, loa %.0f\n", nj, loa);
    expect_line(r.out, line);
    snprintf(line, sizeof line, "landmarks: %.0f (%.0f present,", ns, ns);
    expect_line(r.out, line);
    snprintf(line, sizeof line, "weights: %.0f joints, %.0f entries (", nj, ne);
    expect_line(r.out, line);
    /* paper.yaml fills every hole: one closed surface */
    expect_line(r.out, "boundary_loops: 0 holes\n");
    if (motion) {
        double s = oracle(o.out, "animation_s"), keys = oracle(o.out, "animation_keys");
        assert_true(s > 1 && keys > 10);
        snprintf(line, sizeof line, "meta: x3d.animation_keys = %.0f\n", keys);
        expect_line(r.out, line);
        snprintf(line, sizeof line, "meta: x3d.animation_s = %.6g\n", s);
        expect_line(r.out, line);
    } else {
        assert_null(strstr(r.out, "x3d.animation"));
    }
    hk_cmd_free(&o);
    hk_cmd_free(&r);
}

static void test_paper(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("x3d-paper");
    hk_cmd_result r = hk_run_hostv("run", PAPER, "-o", dir, "-q", "--set",
                                   "synth.body.target_triangles=30000", NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *x3d = hk_path(dir, "body.x3d"), *png = hk_path(dir, "preview.png");
    check_info(x3d, 0);
    assert_true(hk_file_exists(png)); /* the paper pipelines end with render.preview */
    free(x3d);
    free(png);
    hk_tmpdir_remove(dir);
}

static void test_paper_motion(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("x3d-motion");
    hk_cmd_result r = hk_run_hostv("run", PAPER_MOTION, "-i", "motion=" BVH, "-o", dir, "-q",
                                   "--set", "synth.body.target_triangles=30000", NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *x3d = hk_path(dir, "body.x3d"), *png = hk_path(dir, "preview.png");
    check_info(x3d, 1);
    assert_true(hk_file_exists(png));
    free(x3d);
    free(png);
    hk_tmpdir_remove(dir);
}

static void expect_bad(const char *text, const char *msg)
{
    char *dir = hk_tmpdir("x3d-bad");
    char *f = hk_path(dir, "bad.x3d");
    assert_int_equal(hk_write_file(f, text), 0);
    hk_cmd_result r = hk_run_hostv("info", f, NULL);
    HK_ASSERT_EXIT(r, 1);
    char want[1024];
    snprintf(want, sizeof want, "%s%s", f, msg);
    HK_ASSERT_CONTAINS(r.err, want);
    hk_cmd_free(&r);
    free(f);
    hk_tmpdir_remove(dir);
}

static void test_bad_files(void **state)
{
    (void)state;
    expect_bad("<X3D>\n<Scene>\n<Shape>\n</Scene>\n",
               ":4: not well-formed XML: Opening and ending tag mismatch: Shape line 3 and Scene");
    expect_bad("<X3D><Scene/></X3D>\n",
               ":1: <X3D>: no HAnimHumanoid: read.x3d reads the humanoids export.x3d writes");
    expect_bad("<Scene/>\n", ":1: <Scene>: expected an X3D document (root element <X3D>)");
    const char *head = "<X3D><Scene>\n<HAnimHumanoid loa='1'>\n"
                       "<HAnimJoint containerField='skeleton' name='humanoid_root' "
                       "center='0 1 0' skinCoordIndex='0 1 2 3' skinCoordWeight='1 1 1 1'/>\n"
                       "<Coordinate containerField='skinCoord' "
                       "point='0 0 0 1 0 0 0 1 0 0 0 1'/>\n"
                       "<Shape containerField='skin'>\n";
    char text[2048];
    snprintf(text, sizeof text, "%s<IndexedFaceSet coordIndex='0 1 7 -1'/>\n</Shape>\n"
                                "</HAnimHumanoid></Scene></X3D>\n", head);
    expect_bad(text, ":6: <IndexedFaceSet>: coordIndex 7 (entry 2) is not a vertex (0..3)");
    snprintf(text, sizeof text, "%s<IndexedFaceSet coordIndex='0 1 x -1'/>\n</Shape>\n"
                                "</HAnimHumanoid></Scene></X3D>\n", head);
    expect_bad(text, ":6: <IndexedFaceSet>: attribute coordIndex: expected numbers, found 'x -1'");
    /* a well-formed minimal humanoid (a tetrahedron: the host wants 4 vertices and faces) */
    char *dir = hk_tmpdir("x3d-ok");
    char *f = hk_path(dir, "ok.x3d");
    snprintf(text, sizeof text, "%s<IndexedFaceSet "
                                "coordIndex='0 2 1 -1 0 1 3 -1 0 3 2 -1 1 2 3 -1'/>\n</Shape>\n"
                                "</HAnimHumanoid></Scene></X3D>\n", head);
    assert_int_equal(hk_write_file(f, text), 0);
    hk_cmd_result r = hk_run_hostv("info", f, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "mesh: 4 vertices, 4 triangles\n");
    HK_ASSERT_CONTAINS(r.out, "skeleton: 1 joints, loa 1\n");
    HK_ASSERT_CONTAINS(r.out, "weights: 1 joints, 4 entries (1.00 per vertex, at most 1)\n");
    hk_cmd_free(&r);
    free(f);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    hk_cmd_result py = hk_run_shell("python3 -c 'import xml.etree.ElementTree' 2>&1");
    int have_python = py.exit_code == 0;
    hk_cmd_free(&py);
    if (!have_python || !hk_file_exists(BVH)) {
        printf("python3 or %s (assimp-testmodels) missing: skipped\n", BVH);
        return 77;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_paper),
        cmocka_unit_test(test_paper_motion),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
