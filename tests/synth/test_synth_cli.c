/* synth.body through the real host: a pipeline with no inputs writes a body. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hk_testutil.h"

static const char *pipeline =
    "hanimkit: 1\n"
    "name: synth-test\n"
    "description: Synthetic body to PLY and landmarks.\n"
    "outputs:\n"
    "  mesh: body.ply\n"
    "  lnd: landmarks.tsv\n"
    "stages:\n"
    "  - id: synth.body\n"
    "    options: {seed: 11, target_triangles: 40000}\n"
    "  - id: write.ply\n"
    "    options: {path: \"${output.mesh}\"}\n"
    "  - id: write.landmarks\n"
    "    options: {path: \"${output.lnd}\"}\n";

static int have_writers(void)
{
    hk_cmd_result r = hk_run_hostv("plugins", NULL);
    int ok = r.exit_code == 0 && strstr(r.out, "synth.body") && strstr(r.out, "write.ply") &&
             strstr(r.out, "write.landmarks");
    hk_cmd_free(&r);
    return ok;
}

/* Counts from a PLY header; the max |z| of the first float triple of each vertex. */
static void ply_info(const char *buf, size_t size, long *nv, long *nf, double *zmax)
{
    const char *v = strstr(buf, "element vertex ");
    const char *f = strstr(buf, "element face ");
    const char *e = strstr(buf, "end_header\n");
    assert_non_null(v);
    assert_non_null(f);
    assert_non_null(e);
    *nv = strtol(v + 15, NULL, 10);
    *nf = strtol(f + 13, NULL, 10);
    /* vertex record: the float properties then 3 uchar colours, per the header */
    size_t stride = 0;
    for (const char *p = buf; p < e; p++) {
        if (strncmp(p, "property float ", 15) == 0)
            stride += 4;
        else if (strncmp(p, "property uchar ", 15) == 0)
            stride += 1;
    }
    const unsigned char *d = (const unsigned char *)e + 11;
    assert_true((size_t)(d - (const unsigned char *)buf) + stride * (size_t)*nv <= size);
    *zmax = -1e30;
    for (long i = 0; i < *nv; i++) {
        float z;
        memcpy(&z, d + stride * (size_t)i + 8, 4);
        if (z > *zmax)
            *zmax = z;
    }
}

static void test_run_and_determinism(void **state)
{
    (void)state;
    assert_true(have_writers());
    char *dir = hk_tmpdir("synth_cli");
    char *pl = hk_path(dir, "p.yaml");
    assert_int_equal(hk_write_file(pl, pipeline), 0);
    char *o1 = hk_path(dir, "o1"), *o2 = hk_path(dir, "o2"), *o3 = hk_path(dir, "o3");
    char *rep = hk_path(dir, "report.json");
    hk_cmd_result r = hk_run_hostv("run", pl, "-o", o1, "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    r = hk_run_hostv("run", pl, "-o", o2, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    r = hk_run_hostv("run", pl, "-o", o3, "--set", "synth.body.units=mm", "--set",
                     "synth.body.seed=12", NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);

    char *m1 = hk_path(o1, "body.ply"), *m2 = hk_path(o2, "body.ply"), *m3 = hk_path(o3, "body.ply");
    size_t s1, s2, s3;
    char *b1 = hk_read_file(m1, &s1), *b2 = hk_read_file(m2, &s2), *b3 = hk_read_file(m3, &s3);
    assert_non_null(b1);
    assert_non_null(b2);
    assert_non_null(b3);
    assert_int_equal(s1, s2);
    assert_memory_equal(b1, b2, s1);
    long nv, nf;
    double zmax;
    ply_info(b1, s1, &nv, &nf, &zmax);
    assert_true(nf >= 30000 && nf <= 50000);
    assert_true(nv > nf / 3);
    /* top of the head: stature 1.75 m above the platform at -0.700 m */
    assert_true(zmax > 1.75 - 0.7 - 0.0175 && zmax < 1.75 - 0.7 + 0.0175);
    ply_info(b3, s3, &nv, &nf, &zmax);
    assert_true(zmax > 1000.0 * (1.75 - 0.7 - 0.0175) && zmax < 1000.0 * (1.75 - 0.7 + 0.0175));

    /* 73 landmark rows */
    char *l1 = hk_path(o1, "landmarks.tsv");
    char *lt = hk_read_file(l1, NULL);
    assert_non_null(lt);
    assert_non_null(strstr(lt, "Sellion"));
    assert_non_null(strstr(lt, "Lt. Dactylion"));
    assert_non_null(strstr(lt, "Crotch"));
    char *rt = hk_read_file(rep, NULL);
    assert_non_null(rt);
    HK_ASSERT_CONTAINS(rt, "synth.body.triangles");
    free(rt);
    free(lt);
    free(l1);
    free(b1);
    free(b2);
    free(b3);
    free(m1);
    free(m2);
    free(m3);
    free(o1);
    free(o2);
    free(o3);
    free(rep);
    free(pl);
    hk_tmpdir_remove(dir);
}

static void test_bad_option(void **state)
{
    (void)state;
    assert_true(have_writers());
    char *dir = hk_tmpdir("synth_cli_bad");
    char *pl = hk_path(dir, "p.yaml");
    assert_int_equal(hk_write_file(pl, pipeline), 0);
    char *o = hk_path(dir, "o");
    /* in the declared range, but impossible for this stature: the stage says why */
    hk_cmd_result r = hk_run_hostv("run", pl, "-o", o, "--set", "synth.body.waist=2.4", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "waist");
    hk_cmd_free(&r);
    char *m = hk_path(o, "body.ply");
    assert_false(hk_file_exists(m));
    free(m);
    free(o);
    free(pl);
    hk_tmpdir_remove(dir);
}

/* An OUTDIR that is a file, lies under a file or cannot be written fails before the first
 * stage (no stage logs a line), naming the folder rather than a hidden temporary. */
static void test_outdir_checked_first(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("synth_cli_outdir");
    char *pl = hk_path(dir, "p.yaml"), *file = hk_path(dir, "a-file");
    assert_int_equal(hk_write_file(pl, pipeline), 0);
    assert_int_equal(hk_write_file(file, "x"), 0);
    char *under = hk_path(file, "sub");
    char want[3][2048];
    snprintf(want[0], sizeof want[0], "hanimkit: error: the output folder '%s' is a file, not a "
             "folder\n", file);
    snprintf(want[1], sizeof want[1], "hanimkit: error: the output folder '%s' cannot be "
             "created: '%s' is a file, not a folder\n", under, file);
    const char *outs[2] = {file, under};
    for (int k = 0; k < 2; k++) {
        hk_cmd_result r = hk_run_hostv("run", pl, "-o", outs[k], NULL);
        HK_ASSERT_EXIT(r, 1);
        assert_string_equal(r.err, want[k]);
        hk_cmd_free(&r);
    }
    /* /sys refuses new files even to root */
    hk_cmd_result r = hk_run_hostv("run", pl, "-o", "/sys/hanimkit-test-out", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "hanimkit: error: the output folder '/sys/hanimkit-test-out' cannot "
                              "be created: '/sys' is not writable: ");
    assert_null(strstr(r.err, "synth.body:"));
    hk_cmd_free(&r);
    free(pl);
    free(file);
    free(under);
    hk_tmpdir_remove(dir);
}

/* SIGINT while synth.body builds a large body: the stage stops (cancelled in the report). */
static void test_cancel_polled(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("synth_cli_cancel");
    char *pl = hk_path(dir, "p.yaml"), *rep = hk_path(dir, "r.json"), *out = hk_path(dir, "out");
    assert_int_equal(hk_write_file(pl, "hanimkit: 1\noutputs:\n  mesh: b.ply\nstages:\n"
                                       "  - id: synth.body\n    options: {target_triangles: "
                                       "1000000}\n  - id: write.ply\n"
                                       "    options: {path: \"${output.mesh}\"}\n"),
                     0);
    const char *args[] = {"run", pl, "-v", "-o", out, "--report", rep, NULL};
    hk_cmd_result r = hk_run_host_interrupted("running stage 'synth.body'", args);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "hanimkit: error: stage 'synth.body' was cancelled\n");
    hk_cmd_free(&r);
    char *js = hk_read_file(rep, NULL);
    assert_non_null(js);
    char st[32];
    assert_int_equal(hk_report_stage_status(js, "synth.body", st, sizeof st), 0);
    assert_string_equal(st, "cancelled");
    free(js);
    free(pl);
    free(rep);
    free(out);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_run_and_determinism),
        cmocka_unit_test(test_bad_option),
        cmocka_unit_test(test_outdir_checked_first),
        cmocka_unit_test(test_cancel_polled),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
