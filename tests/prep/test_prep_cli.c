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
    hkp_mesh_topo t;
    hkp_topo_summary s;
    assert_int_equal(hkp_topo_build(&t, m.vertex_count, m.triangles, m.triangle_count, NULL), 0);
    assert_int_equal(hkp_topo_summarize(&t, &s), 0);
    assert_int_equal(s.components_by_edge, 1);
    assert_true(s.edge_manifold && s.oriented);
    hkp_topo_free(&t);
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
        HK_SKIP_NO_SHARED();
    run_body("avg_male", "m");
}

static void test_millimetres(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        HK_SKIP_NO_SHARED();
    run_body("armsdown_female_ascii", "mm");
}

static void test_orient_needs_landmarks(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        HK_SKIP_NO_SHARED();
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
    HK_ASSERT_EXIT(r, 1);
    char want[2048];
    snprintf(want, sizeof want, "hanimkit: error: %s:9:9: stage 'orient.landmarks' needs "
             "landmarks, but no earlier stage provides it\n", yaml);
    assert_string_equal(r.err, want);
    hk_cmd_free(&r);
    free(yaml);
    hk_tmpdir_remove(dir);
}

/* The mesh turned upside down (180 degrees about x) under upright landmarks: the landmarks then
 * lie far from the surface, which is an error unless max_landmark_distance_mm=0 accepts it. */
static void test_mesh_landmark_mismatch(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        HK_SKIP_NO_SHARED();
    char mesh[1024], lnd[1024];
    td_body_path(mesh, sizeof mesh, "avg_female", "clean.ply");
    td_body_path(lnd, sizeof lnd, "avg_female", "scan.lnd");
    td_mesh m;
    assert_int_equal(td_load_ply(mesh, &m), 0);
    char *dir = hk_tmpdir("prep_cli_flip");
    char *yaml = hk_path(dir, "p.yaml"), *out = hk_path(dir, "out"), *flip = hk_path(dir, "f.ply");
    FILE *f = fopen(flip, "wb");
    assert_non_null(f);
    fprintf(f, "ply\nformat binary_little_endian 1.0\nelement vertex %u\nproperty double x\n"
               "property double y\nproperty double z\nelement face %u\n"
               "property list uchar uint vertex_indices\nend_header\n",
            m.vertex_count, m.triangle_count);
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        double p[3] = {m.positions[3 * v], -m.positions[3 * v + 1], -m.positions[3 * v + 2]};
        fwrite(p, sizeof p, 1, f);
    }
    for (uint32_t t = 0; t < m.triangle_count; t++) {
        unsigned char n = 3;
        fwrite(&n, 1, 1, f);
        fwrite(m.triangles + 3 * t, sizeof(uint32_t), 3, f);
    }
    assert_int_equal(fclose(f), 0);
    td_mesh_free(&m);
    assert_int_equal(hk_write_file(yaml, pipeline), 0);
    char im[1100], il[1100];
    snprintf(im, sizeof im, "mesh=%s", flip);
    snprintf(il, sizeof il, "landmarks=%s", lnd);
    hk_cmd_result r = hk_run_hostv("run", yaml, "-i", im, "-i", il, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "hanimkit: error: stage 'orient.landmarks' failed (bad input): "
                              "orient.landmarks: the landmarks lie ");
    HK_ASSERT_CONTAINS(r.err, " mm (median) from the mesh, more than max_landmark_distance_mm = "
                              "10: mesh and landmarks disagree");
    char *body = hk_path(out, "body.ply");
    assert_false(hk_file_exists(body));
    hk_cmd_free(&r);
    /* the same run, the check turned off: it goes through */
    r = hk_run_hostv("run", yaml, "-i", im, "-i", il, "-o", out, "--set",
                     "orient.landmarks.max_landmark_distance_mm=0", NULL);
    HK_ASSERT_EXIT(r, 0);
    assert_true(hk_file_exists(body));
    hk_cmd_free(&r);
    free(body);
    free(yaml);
    free(out);
    free(flip);
    hk_tmpdir_remove(dir);
}

/* An ASCII PLY of a small octahedron-like fan: 6 vertices, 8 triangles, spread by size. */
static void write_octa(const char *path, double size)
{
    char text[2048];
    double a = size;
    snprintf(text, sizeof text,
             "ply\nformat ascii 1.0\nelement vertex 6\nproperty double x\nproperty double y\n"
             "property double z\nelement face 8\nproperty list uchar int vertex_indices\n"
             "end_header\n%g 0 0\n%g 0 0\n0 %g 0\n0 %g 0\n0 0 %g\n0 0 %g\n"
             "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n",
             a, -a, a, -a, a, -a);
    assert_int_equal(hk_write_file(path, text), 0);
}

/* A stage that leaves nothing fails, naming itself, and the earlier output stays. */
static void test_empty_after_stage(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("prep_cli_empty");
    char *yaml = hk_path(dir, "c.yaml"), *ply = hk_path(dir, "o.ply");
    char *out = hk_path(dir, "out"), *res = hk_path(out, "cleaned.ply");
    write_octa(ply, 1.0);
    assert_int_equal(hk_write_file(yaml, "hanimkit: 1\nname: c\ndescription: clean\n"
                                         "inputs:\n  mesh: {required: true, help: m}\n"
                                         "outputs:\n  mesh: cleaned.ply\n"
                                         "stages:\n  - id: read.ply\n"
                                         "    options: {path: \"${input.mesh}\"}\n"
                                         "  - id: clean.mesh\n  - id: write.ply\n"
                                         "    options: {path: \"${output.mesh}\"}\n"),
                     0);
    char arg[1100];
    snprintf(arg, sizeof arg, "mesh=%s", ply);
    hk_cmd_result r = hk_run_hostv("run", yaml, "-i", arg, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    size_t n0 = 0;
    char *good = hk_read_file(res, &n0);
    assert_non_null(good);
    /* a merge tolerance of the whole bounding box merges every vertex into one */
    r = hk_run_hostv("run", yaml, "-i", arg, "-o", out, "--set", "clean.mesh.merge_tolerance=1",
                     NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "hanimkit: error: stage 'clean.mesh' left an empty mesh (0 "
                              "vertices, 0 triangles)\n");
    hk_cmd_free(&r);
    size_t n1 = 0;
    char *after = hk_read_file(res, &n1);
    assert_non_null(after);
    assert_true(n0 == n1 && memcmp(good, after, n0) == 0);
    free(good);
    free(after);
    /* every triangle of zero area: the reader's mesh has no surface */
    write_octa(ply, 0.0);
    r = hk_run_hostv("run", yaml, "-i", arg, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "hanimkit: error: stage 'read.ply' left a mesh with no surface: "
                              "none of its 8 triangles has a non-zero area\n");
    hk_cmd_free(&r);
    free(yaml);
    free(ply);
    free(res);
    free(out);
    hk_tmpdir_remove(dir);
}

/* SIGINT while orient.landmarks indexes a dense body (a million triangles): the stage itself
 * stops (#13), exit 1, the earlier output kept and nothing new. */
static void test_orient_cancel_polled(void **state)
{
    (void)state;
    hk_assert_cancel_polled("orient_cancel",
                            "hanimkit: 1\noutputs:\n  mesh: o.ply\nstages:\n"
                            "  - id: synth.body\n    options: {target_triangles: 1000000}\n"
                            "  - id: orient.landmarks\n"
                            "  - id: write.ply\n    options: {path: \"${output.mesh}\"}\n",
                            "orient.landmarks", "o.ply", NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_metres),
        cmocka_unit_test(test_millimetres),
        cmocka_unit_test(test_orient_needs_landmarks),
        cmocka_unit_test(test_empty_after_stage),
        cmocka_unit_test(test_mesh_landmark_mismatch),
        cmocka_unit_test(test_orient_cancel_polled),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
