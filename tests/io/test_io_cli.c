/* End-to-end tests of the hanimkit-io stages through the real `hanimkit` binary. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_io.h"
#include "hk_io_testfiles.h"
#include "hk_testutil.h"

#include <zlib.h>

static void test_plugins_listed(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("plugins", NULL);
    HK_ASSERT_EXIT(r, 0);
    const char *ids[] = {"read.ply", "write.ply", "read.obj", "write.obj", "read.lnd",
                         "read.landmarks", "write.landmarks"};
    for (size_t i = 0; i < sizeof ids / sizeof ids[0]; i++)
        HK_ASSERT_CONTAINS(r.out, ids[i]);
    hk_cmd_free(&r);
}

/* Every broken file: exit 1 with the file and the problem named, never a crash. */
static void test_info_errors(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("io_cli_err");
    static const struct {
        const char *name, *text, *needle;
    } cases[] = {
        {"magic.ply", "plx\n", "missing 'ply' magic"},
        {"trunc.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 1\n"
                      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
         "truncated"},
        {"huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                     "property float x\nproperty float y\nproperty float z\nend_header\n0000",
         "holds at most"},
        {"range.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 1\n"
                      "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
         "vertex index 9 out of range"},
        {"nan.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                    "property float y\nproperty float z\nend_header\n0 nan 0\n", "NaN"},
        {"hdr.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "end_header"},
        {"bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n", "bad.obj:3: vertex index 3 out of range"},
        {"bad.lnd", "AUX = 0\n 1 0 1 1 a 2 3 Sellion\nEND = 1\n", "bad.lnd:2:"},
        {"noend.lnd", "AUX = 0\n 1 0 1 1 1 2 3 Sellion\n", "no 'END"},
        {"bad.csv", "Sellion,1,2\n", "bad.csv:1:"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char *p = hk_path(dir, cases[i].name);
        assert_int_equal(hk_write_file(p, cases[i].text), 0);
        hk_cmd_result r = hk_run_hostv("info", p, NULL);
        HK_ASSERT_EXIT(r, 1);
        HK_ASSERT_CONTAINS(r.err, cases[i].name);
        HK_ASSERT_CONTAINS(r.err, cases[i].needle);
        hk_cmd_free(&r);
        free(p);
    }
    hk_tmpdir_remove(dir);
}

static void write_pipeline(const char *path, const char *reader, const char *writer,
                           const char *extra)
{
    char text[2048];
    snprintf(text, sizeof text,
             "hanimkit: 1\nname: io-rt\ndescription: Read then write.\n"
             "inputs:\n  in: {required: true, help: input}\n"
             "outputs:\n  out: result\n"
             "stages:\n  - id: %s\n    options: {path: \"${input.in}\"}\n"
             "  - id: %s\n    options: {path: \"${output.out}\"%s}\n",
             reader, writer, extra);
    assert_int_equal(hk_write_file(path, text), 0);
}

/* read -> write -> info for PLY (both formats, gz input) and OBJ. */
static void test_pipelines(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("io_cli_rt");
    hk_mesh g = make_grid(21, 15, 1);
    char *src = hk_path(dir, "grid.ply");
    hkp_ply_write_opts wo = {0, 1, 1, 0, "mm"};
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_ply_write_file(src, &g, &wo, &d), 0);
    static const struct {
        const char *reader, *writer, *extra, *want;
    } runs[] = {
        {"read.ply", "write.ply", ", format: ascii", "format ascii 1.0"},
        {"read.ply", "write.ply", ", format: binary, normals: false", "binary_little_endian"},
        {"read.ply", "write.obj", "", "v "},
    };
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        char *pl = hk_path(dir, "p.yaml");
        char *outdir = hk_path(dir, "out");
        write_pipeline(pl, runs[i].reader, runs[i].writer, runs[i].extra);
        char arg[1024];
        snprintf(arg, sizeof arg, "in=%s", src);
        hk_cmd_result r = hk_run_hostv("run", pl, "-i", arg, "-o", outdir, NULL);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
        char *res = hk_path(outdir, "result");
        size_t n;
        char *text = hk_read_file(res, &n);
        assert_non_null(text);
        HK_ASSERT_CONTAINS(text, runs[i].want);
        free(text);
        /* read it back with the core */
        hk_mesh *m;
        hkp_io_read_info m_info;
        if (strcmp(runs[i].writer, "write.obj") == 0)
            assert_int_equal(hkp_obj_read_file(res, &hkp_mesh_malloc, &m, &m_info, &d), 0);
        else {
            hkp_ply_read_opts ro = {1, 1};
            assert_int_equal(hkp_ply_read_file(res, &ro, &hkp_mesh_malloc, &m, &m_info, &d), 0);
            assert_string_equal(m_info.units, "mm"); /* units.mesh travelled through meta */
        }
        assert_int_equal(m->vertex_count, g.vertex_count);
        assert_int_equal(m->triangle_count, g.triangle_count);
        assert_memory_equal(m->triangles, g.triangles, 12 * (size_t)g.triangle_count);
        free(m);
        free(res);
        free(pl);
        free(outdir);
    }
    /* .ply.gz through `hanimkit info` */
    size_t n;
    char *raw = hk_read_file(src, &n);
    char *gz = hk_path(dir, "grid.ply.gz");
    gzFile z = gzopen(gz, "wb");
    assert_non_null(z);
    assert_int_equal(gzwrite(z, raw, (unsigned)n), (int)n);
    gzclose(z);
    hk_cmd_result r = hk_run_hostv("info", gz, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "315 vertices, 560 triangles");
    hk_cmd_free(&r);
    free(raw);
    free(gz);
    free(src);
    free_grid(&g);
    hk_tmpdir_remove(dir);
}

static void test_shared_body(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    char *dir = hk_tmpdir("io_cli_body");
    char *pl = hk_path(dir, "p.yaml");
    assert_int_equal(hk_write_file(pl,
        "hanimkit: 1\nname: io-body\ndescription: Scan and landmarks through the io stages.\n"
        "inputs:\n  mesh: {required: true, help: scan}\n  lnd: {required: true, help: lnd}\n"
        "outputs:\n  mesh: body.ply\n  lm: lm.tsv\n"
        "stages:\n  - id: read.ply\n    options: {path: \"${input.mesh}\"}\n"
        "  - id: read.lnd\n    options: {path: \"${input.lnd}\"}\n"
        "  - id: write.ply\n    options: {path: \"${output.mesh}\"}\n"
        "  - id: write.landmarks\n    options: {path: \"${output.lm}\"}\n"), 0);
    char a[1024], b[1024];
    snprintf(a, sizeof a, "mesh=%s/bodies/armsdown_female_ascii/scan.ply", data);
    snprintf(b, sizeof b, "lnd=%s/bodies/avg_male/scan.lnd", data);
    char *outdir = hk_path(dir, "out");
    hk_cmd_result r = hk_run_hostv("run", pl, "-i", a, "-i", b, "-o", outdir, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *ply = hk_path(outdir, "body.ply");
    r = hk_run_hostv("info", ply, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "56340 vertices, 109217 triangles");
    HK_ASSERT_CONTAINS(r.out, "units.mesh = mm");
    hk_cmd_free(&r);
    char *tsv = hk_path(outdir, "lm.tsv");
    size_t n;
    char *text = hk_read_file(tsv, &n);
    assert_non_null(text);
    HK_ASSERT_CONTAINS(text, "Rt. Humeral Lateral Epicn\t-0.42593\t");
    free(text);
    free(tsv);
    free(ply);
    free(outdir);
    free(pl);
    hk_tmpdir_remove(dir);
}

/* Faces with 0-2 corners: counted in the report; past max_dropped_face_share (1%) an error. */
static void test_dropped_faces(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("io_cli_dropped");
    char *pl = hk_path(dir, "p.yaml"), *ply = hk_path(dir, "d.ply"), *rep = hk_path(dir, "r.json");
    char *outdir = hk_path(dir, "out");
    write_pipeline(pl, "read.ply", "write.ply", "");
    char arg[1024];
    snprintf(arg, sizeof arg, "in=%s", ply);
    /* a 11 x 11 vertex grid, 200 triangles, plus 1 or 3 faces with 2, 1 or 0 corners */
    for (int bad = 1; bad <= 3; bad += 2) {
        bytebuf b = {0};
        bb_printf(&b, "ply\nformat ascii 1.0\nelement vertex 121\nproperty float x\n"
                      "property float y\nproperty float z\nelement face %d\n"
                      "property list uchar int vertex_indices\nend_header\n", 200 + bad);
        for (int y = 0; y < 11; y++)
            for (int x = 0; x < 11; x++)
                bb_printf(&b, "%d %d 0\n", x, y);
        for (int y = 0; y < 10; y++)
            for (int x = 0; x < 10; x++) {
                int v = 11 * y + x;
                bb_printf(&b, "3 %d %d %d\n3 %d %d %d\n", v, v + 1, v + 12, v, v + 12, v + 11);
            }
        bb_str(&b, "2 0 1\n");
        if (bad == 3)
            bb_str(&b, "1 5\n0\n");
        assert_int_equal(hk_write_file(ply, (const char *)b.p), 0);
        bb_free(&b);
        hk_cmd_result r = hk_run_hostv("run", pl, "-i", arg, "-o", outdir, "--report", rep, NULL);
        if (bad == 1) {
            HK_ASSERT_EXIT(r, 0);
            char *js = hk_read_file(rep, NULL);
            assert_non_null(js);
            const char *p = strstr(js, "\"read.ply.dropped_faces\"");
            assert_non_null(p);
            p = strstr(p, "\"value\":");
            assert_non_null(p);
            assert_true(strtod(p + strlen("\"value\":"), NULL) == 1.0);
            free(js);
        } else {
            HK_ASSERT_EXIT(r, 1);
            char want[2048];
            snprintf(want, sizeof want, "hanimkit: error: stage 'read.ply' failed (bad input): "
                     "%s: 3 faces have fewer than 3 corners, 1.48%% of the 203 faces read, more "
                     "than max_dropped_face_share = 1%%\n", ply);
            HK_ASSERT_CONTAINS(r.err, want);
            hk_cmd_free(&r);
            r = hk_run_hostv("run", pl, "-i", arg, "-o", outdir, "--set",
                             "read.ply.max_dropped_face_share=0.02", NULL);
            HK_ASSERT_EXIT(r, 0);
        }
        hk_cmd_free(&r);
    }
    free(pl);
    free(ply);
    free(rep);
    free(outdir);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plugins_listed),
        cmocka_unit_test(test_info_errors),
        cmocka_unit_test(test_pipelines),
        cmocka_unit_test(test_shared_body),
        cmocka_unit_test(test_dropped_faces),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
