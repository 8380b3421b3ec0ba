/* End to end through the real host: read.ply + read.lnd + clean.mesh + orient.landmarks +
 * write.ply on a metre and a millimetre body. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_mesh_topo.h"
#include "hk_testutil.h"
#include "prep_testdata.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const pipeline =
    "hanimkit: 1\n"
    "name: prep-e2e\n"
    "description: read, clean, orient, write.\n"
    "inputs:\n"
    "  mesh: {required: true, help: scan mesh}\n"
    "  landmarks: {required: true, help: CAESAR landmarks}\n"
    "outputs:\n"
    "  mesh: body.ply\n"
    "stages:\n"
    "  - id: read.ply\n"
    "    options: {path: \"${input.mesh}\"}\n"
    "  - id: read.lnd\n"
    "    options: {path: \"${input.landmarks}\"}\n"
    "  - id: clean.mesh\n"
    "  - id: orient.landmarks\n"
    "  - id: write.ply\n"
    "    options: {path: \"${output.mesh}\"}\n";

static void run_body(const char *body, const char *units)
{
    char mesh[1024], lnd[1024];
    td_body_path(mesh, sizeof mesh, body, "scan.ply");
    td_body_path(lnd, sizeof lnd, body, "scan.lnd");
    char *dir = hk_tmpdir("prep_cli");
    char *yaml = hk_path(dir, "p.yaml"), *out = hk_path(dir, "out"), *rep = hk_path(dir, "r.json");
    assert_int_equal(hk_write_file(yaml, pipeline), 0);
    char im[1100], il[1100];
    snprintf(im, sizeof im, "mesh=%s", mesh);
    snprintf(il, sizeof il, "landmarks=%s", lnd);
    hk_cmd_result r = hk_run_hostv("run", yaml, "-i", im, "-i", il, "-o", out, "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    char expect[64];
    snprintf(expect, sizeof expect, "mesh in %s,", units);
    HK_ASSERT_CONTAINS(r.err, expect);
    char *report = hk_read_file(rep, NULL);
    assert_non_null(report);
    HK_ASSERT_CONTAINS(report, "clean.mesh.debris_components");
    HK_ASSERT_CONTAINS(report, "orient.landmarks.mesh_scale");
    free(report);
    hk_cmd_free(&r);

    /* the written mesh: one component, metres, feet on y = 0 */
    char *ply = hk_path(out, "body.ply");
    td_mesh m;
    assert_int_equal(td_load_ply(ply, &m), 0);
    hk_mesh_topo t;
    hk_topo_summary s;
    assert_int_equal(hk_topo_build(&t, m.vertex_count, m.triangles, m.triangle_count, NULL), 0);
    assert_int_equal(hk_topo_summarize(&t, &s), 0);
    assert_int_equal(s.components_by_edge, 1);
    assert_true(s.edge_manifold && s.oriented);
    hk_topo_free(&t);
    double ymin = INFINITY, ymax = -INFINITY;
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        ymin = fmin(ymin, m.positions[3 * v + 1]);
        ymax = fmax(ymax, m.positions[3 * v + 1]);
    }
    assert_true(fabs(ymin) < 0.005);
    assert_true(ymax > 1.4 && ymax < 2.1);
    td_mesh_free(&m);
    free(ply);
    free(yaml);
    free(out);
    free(rep);
    hk_tmpdir_remove(dir);
}

static void test_metres(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        skip();
    run_body("avg_male", "m");
}

static void test_millimetres(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        skip();
    run_body("armsdown_female_ascii", "mm");
}

static void test_orient_needs_landmarks(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        skip();
    char mesh[1024], arg[1100];
    td_body_path(mesh, sizeof mesh, "avg_female", "scan.ply");
    snprintf(arg, sizeof arg, "mesh=%s", mesh);
    char *dir = hk_tmpdir("prep_cli_bad");
    char *yaml = hk_path(dir, "p.yaml");
    assert_int_equal(hk_write_file(yaml, "hanimkit: 1\nname: bad\ndescription: no landmarks.\n"
                                         "inputs:\n  mesh: {required: true, help: m}\n"
                                         "stages:\n  - id: read.ply\n"
                                         "    options: {path: \"${input.mesh}\"}\n"
                                         "  - id: orient.landmarks\n"),
                     0);
    hk_cmd_result r = hk_run_hostv("run", yaml, "-i", arg, NULL);
    assert_int_not_equal(r.exit_code, 0);
    HK_ASSERT_CONTAINS(r.err, "orient.landmarks");
    hk_cmd_free(&r);
    free(yaml);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_metres),
        cmocka_unit_test(test_millimetres),
        cmocka_unit_test(test_orient_needs_landmarks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
