/* `hanimkit info` on meshes: the reader's counts plus metrics.mesh_info's units guess,
 * components, holes and non-manifold counts. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hk_testutil.h"

static void test_info_open_box(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("info");
    char *ply = hk_path(dir, "box.ply");
    /* A unit cube with its top face missing, plus a separate triangle: 2 components, 1 hole
     * of 4 edges, plus the triangle's own 3-edge loop. */
    assert_int_equal(hk_write_file(ply, "ply\nformat ascii 1.0\nelement vertex 11\n"
                                        "property float x\nproperty float y\nproperty float z\n"
                                        "element face 11\nproperty list uchar int vertex_indices\n"
                                        "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n"
                                        "1 1 1\n0 1 1\n5 5 5\n6 5 5\n5 6 5\n"
                                        "3 0 2 1\n3 0 3 2\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n"
                                        "3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n3 8 9 10\n"),
                     0);
    hk_cmd_result r = hk_run_hostv("info", ply, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "mesh: 11 vertices, 11 triangles\n");
    HK_ASSERT_CONTAINS(r.out, "meta: info.units_guess = m\n");
    HK_ASSERT_CONTAINS(r.out, "components: 2 components\n");
    HK_ASSERT_CONTAINS(r.out, "boundary_loops: 2 holes\n");
    HK_ASSERT_CONTAINS(r.out, "hole_01_edges: 4 edges\nhole_02_edges: 3 edges\n");
    HK_ASSERT_CONTAINS(r.out, "nonmanifold_edges: 0 edges\n");
    hk_cmd_free(&r);
    hk_tmpdir_remove(dir);
    free(ply);
}

static void test_info_shared_scan(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data) {
        HK_SKIP_NO_SHARED();
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/bodies/armsdown_female_ascii/scan.ply", data);
    hk_cmd_result r = hk_run_hostv("info", path, NULL);
    HK_ASSERT_EXIT(r, 0);
    /* The data README: 56340 / 109217, 149 boundary loops, 24 components, in mm. */
    HK_ASSERT_CONTAINS(r.out, "mesh: 56340 vertices, 109217 triangles, colours\n");
    HK_ASSERT_CONTAINS(r.out, "meta: info.units_guess = mm\n");
    HK_ASSERT_CONTAINS(r.out, "components: 24 components\n");
    HK_ASSERT_CONTAINS(r.out, "boundary_loops: 149 holes\n");
    HK_ASSERT_CONTAINS(r.out, "nonmanifold_edges: 0 edges\n");
    hk_cmd_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_info_open_box),
        cmocka_unit_test(test_info_shared_scan),
    };
    return hk_test_result(cmocka_run_group_tests_name("info", tests, NULL, NULL));
}
