/* The host through its command line: plugin ABI checks, stage failures and invalid data, option
 * checking, exit codes and atomic outputs, with the fixture plugins. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hanimkit/hanimkit.h"
#include "hk_testutil.h"

#define FX_GOOD HK_FX_DIR "/good"
#define FX_BROKEN HK_FX_DIR "/broken"
#define FX_ABI10 HK_FX_DIR "/abi10"

typedef struct fixture {
    char *dir;
} fixture;

static int setup(void **state)
{
    fixture *f = calloc(1, sizeof *f);
    f->dir = hk_tmpdir("core-cli");
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fixture *f = *state;
    hk_tmpdir_remove(f->dir);
    free(f);
    return 0;
}

/* Writes a pipeline file into the scratch folder and returns its path (malloc'd). */
static char *pipeline(fixture *f, const char *name, const char *text)
{
    char *p = hk_path(f->dir, name);
    assert_int_equal(hk_write_file(p, text), 0);
    return p;
}

static hk_cmd_result run_fx(const char *pl, const char *a1, const char *a2, const char *a3,
                            const char *a4)
{
    return hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, a1, a2, a3, a4, NULL);
}

static void test_refuses_other_major(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_BROKEN "/fx_broken1.so", "plugins", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "fx_broken1.so");
    HK_ASSERT_CONTAINS(r.err, "built for ABI 2.0");
    HK_ASSERT_CONTAINS(r.err, "major version must match");
    assert_null(strstr(r.out, "broken.noop"));
    hk_cmd_free(&r);
}

static void test_refuses_wrong_sizes(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_BROKEN "/fx_broken2.so", "plugins", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "fx_broken2.so");
    char want[256];
    snprintf(want, sizeof want,
             "struct sizes differ from this host's ABI %d.%d: hk_mesh is %zu bytes in the plugin, "
             "%zu here",
             HK_ABI_MAJOR, HK_ABI_MINOR, sizeof(hk_mesh) + 8, sizeof(hk_mesh));
    HK_ASSERT_CONTAINS(r.err, want);
    hk_cmd_free(&r);
}

static void test_refuses_newer_minor(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_BROKEN "/fx_broken3.so", "plugins", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "fx_broken3.so");
    char want[256];
    snprintf(want, sizeof want, "it needs ABI %d.%d, newer than this host's ABI %d.%d",
             HK_ABI_MAJOR, HK_ABI_MINOR + 1, HK_ABI_MAJOR, HK_ABI_MINOR);
    HK_ASSERT_CONTAINS(r.err, want);
    hk_cmd_free(&r);
}

static void test_refuses_short_structs(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_BROKEN "/fx_broken5.so", "plugins", NULL);
    HK_ASSERT_EXIT(r, 1);
    char want[256];
    snprintf(want, sizeof want,
             "refusing plugin '" FX_BROKEN "/fx_broken5.so': its hk_plugin_entry has struct_size "
             "%zu, below the %zu bytes of an ABI %d.%d entry",
             offsetof(hk_plugin_entry, stages), sizeof(hk_plugin_entry), HK_ABI_MAJOR,
             HK_ABI_MINOR);
    HK_ASSERT_CONTAINS(r.err, want);
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", FX_BROKEN "/fx_broken6.so", "plugins", NULL);
    HK_ASSERT_EXIT(r, 1);
    snprintf(want, sizeof want,
             "refusing plugin '" FX_BROKEN "/fx_broken6.so': stage 0 has struct_size %zu; an "
             "ABI %d.%d hk_stage has %zu bytes",
             sizeof(hk_stage) - 8, HK_ABI_MAJOR, HK_ABI_MINOR, sizeof(hk_stage));
    HK_ASSERT_CONTAINS(r.err, want);
    assert_null(strstr(r.out, "broken.short"));
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", FX_BROKEN "/fx_broken8.so", "plugins", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "fx_broken8.so': entry declares 100000 stages, more than 65536");
    hk_cmd_free(&r);
}

static void test_refuses_unknown_kind(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_BROKEN "/fx_broken7.so", "plugins", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "refusing plugin '" FX_BROKEN "/fx_broken7.so': stage 'broken.odd' "
                              "has kind 'frobnicate'; expected one of source|read|orient|");
    assert_null(strstr(r.out, "broken.odd"));
    hk_cmd_free(&r);
    /* Every shipped stage has a listed kind; colour.transfer is a colour stage. */
    r = hk_run_hostv("plugins", NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "colour.transfer          colour ");
    HK_ASSERT_CONTAINS(r.out, "orient.landmarks         orient ");
    hk_cmd_free(&r);
}

static void test_refuses_missing_symbol(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_BROKEN "/fx_broken4.so", "plugins", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "fx_broken4.so");
    HK_ASSERT_CONTAINS(r.err, "does not export the entry symbol 'hanimkit_plugin_entry'");
    hk_cmd_free(&r);
}

static void test_plugins_lists_fixtures(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_GOOD, "plugins", NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "test.tet");
    HK_ASSERT_CONTAINS(r.out, "none|index|nan|inf|count");
    hk_cmd_free(&r);
}

static void test_plugins_json_is_valid(void **state)
{
    fixture *f = *state;
    char *out = hk_path(f->dir, "plugins.json");
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_GOOD, "plugins", "--json", NULL);
    HK_ASSERT_EXIT(r, 0);
    assert_int_equal(hk_write_file(out, r.out), 0);
    hk_cmd_free(&r);
    /* A third-party parser is the judge, and the content must be there. */
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); "
             "s={x[\"id\"]:x for x in d[\"stages\"]}; t=s[\"test.tet\"]; "
             "o={x[\"name\"]:x for x in t[\"options\"]}; "
             "assert o[\"count\"][\"min\"]==1 and o[\"count\"][\"max\"]==10, o; "
             "assert o[\"break\"][\"choices\"][1]==\"index\"; "
             "assert s[\"test.write\"][\"options\"][0][\"required\"] is True; print(len(s))' %s",
             out);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    assert_true(atoi(r.out) >= 9);
    hk_cmd_free(&r);
    free(out);
}

static void test_stage_failure_names_stage(void **state)
{
    fixture *f = *state;
    char *pl = pipeline(f, "fail.yaml",
                        "hanimkit: 1\nstages:\n  - id: test.tet\n  - id: test.fail\n"
                        "    label: checker\n    options: {message: the scan is upside down}\n");
    hk_cmd_result r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "stage 'checker' failed (bad input): fixture: the scan is upside down");
    hk_cmd_free(&r);
    free(pl);
}

static void expect_invalid(fixture *f, const char *stage_yaml, const char *what)
{
    char text[2048];
    snprintf(text, sizeof text, "hanimkit: 1\nstages:\n%s", stage_yaml);
    char *pl = pipeline(f, "invalid.yaml", text);
    hk_cmd_result r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, what);
    hk_cmd_free(&r);
    free(pl);
}

static void test_out_of_range_index(void **state)
{
    expect_invalid(*state, "  - id: test.tet\n    options: {break: index}\n",
                   "stage 'test.tet' wrote invalid data: mesh: triangle 2 uses vertex 4, but "
                   "there are only 4 vertices");
}

static void test_nan_and_inf(void **state)
{
    expect_invalid(*state, "  - id: test.tet\n    options: {break: nan}\n",
                   "mesh: vertex 1 has a non-finite coordinate (nan)");
    expect_invalid(*state, "  - id: test.tet\n    options: {break: inf}\n",
                   "mesh: vertex 1 has a non-finite coordinate (inf)");
}

static void test_count_beyond_allocation(void **state)
{
    expect_invalid(*state, "  - id: test.tet\n    options: {break: count}\n",
                   "5 vertices / 4 triangles exceed the 4 / 4 allocated");
}

static void test_weight_checks(void **state)
{
    expect_invalid(*state,
                   "  - id: test.tet\n  - id: test.weights\n    options: {break: range}\n",
                   "joint 0 vertex 0 has weight 1.5, outside [0,1]");
    expect_invalid(*state, "  - id: test.tet\n  - id: test.weights\n    options: {break: sum}\n",
                   "the weights of vertex 1 sum to 0.5, expected 1");
}

static void test_foreign_memory_and_api_misuse(void **state)
{
    expect_invalid(*state, "  - id: test.foreign\n", "memory the host did not allocate");
    expect_invalid(*state, "  - id: test.undeclared\n",
                   "misused the host API: opt_int('no_such_option')");
}

static void test_unknown_stage_and_option_suggest(void **state)
{
    fixture *f = *state;
    char *pl = pipeline(f, "typo.yaml", "hanimkit: 1\nstages:\n  - id: test.tte\n");
    hk_cmd_result r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "typo.yaml:3:9: unknown stage 'test.tte' (did you mean 'test.tet'?)");
    hk_cmd_free(&r);
    free(pl);
    pl = pipeline(f, "typo2.yaml",
                  "hanimkit: 1\nstages:\n  - id: test.tet\n    options:\n      scael: 2\n");
    r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "typo2.yaml:5:14: stage 'test.tet' has no option 'scael' "
                              "(did you mean 'scale'?)");
    hk_cmd_free(&r);
    free(pl);
}

static void test_option_values_checked_before_running(void **state)
{
    fixture *f = *state;
    char *out = hk_path(f->dir, "never.txt");
    char text[2048];
    /* The bad value is in the last stage; the first stage's output must not appear. */
    snprintf(text, sizeof text,
             "hanimkit: 1\nstages:\n  - id: test.write\n    options: {path: %s}\n"
             "  - id: test.tet\n    options: {count: 11}\n",
             out);
    char *pl = pipeline(f, "range.yaml", text);
    hk_cmd_result r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "range.yaml:6:22: stage 'test.tet' option 'count': 11 is out of "
                              "range; expected 1 to 10");
    assert_false(hk_file_exists(out));
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "validate", pl, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "out of range");
    hk_cmd_free(&r);
    free(pl);
    pl = pipeline(f, "enum.yaml",
                  "hanimkit: 1\nstages:\n  - id: test.tet\n    options: {break: nann}\n");
    r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "'nann' is not one of none|index|nan|inf|count (did you mean 'nan'?)");
    hk_cmd_free(&r);
    free(pl);
    pl = pipeline(f, "bool.yaml",
                  "hanimkit: 1\nstages:\n  - id: test.tet\n    options: {flag: maybe}\n");
    r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "'maybe' is not a boolean");
    hk_cmd_free(&r);
    free(pl);
    pl = pipeline(f, "required.yaml", "hanimkit: 1\nstages:\n  - id: test.write\n");
    r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "stage 'test.write' needs the option 'path'");
    hk_cmd_free(&r);
    free(pl);
    pl = pipeline(f, "needs.yaml", "hanimkit: 1\nstages:\n  - id: test.weights\n");
    r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "stage 'test.weights' needs mesh, but no earlier stage provides it");
    hk_cmd_free(&r);
    free(pl);
    free(out);
}

static void test_set_and_inputs(void **state)
{
    fixture *f = *state;
    char *pl = pipeline(f, "io.yaml",
                        "hanimkit: 1\ninputs:\n  mesh: {required: false}\noutputs:\n"
                        "  note: note.txt\nstages:\n  - id: test.tet\n    unless: mesh\n"
                        "  - id: test.read_tet\n    if: mesh\n    options: {path: \"${input.mesh}\"}\n"
                        "  - id: test.write\n    options: {path: \"${output.note}\"}\n");
    char *outdir = hk_path(f->dir, "out");
    char *note = hk_path(outdir, "note.txt");
    char *report = hk_path(f->dir, "report.json");
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-o", outdir, "--set",
                                   "test.write.text=from the command line", "--report", report,
                                   NULL);
    HK_ASSERT_EXIT(r, 0);
    char *text = hk_read_file(note, NULL);
    assert_non_null(text);
    assert_string_equal(text, "from the command line\nvertices 4\n");
    free(text);
    hk_cmd_free(&r);
    /* The report: valid JSON with the stage's metric, the skipped stage marked. */
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); "
             "assert d[\"status\"]==\"ok\"; s=d[\"stages\"]; "
             "assert s[0][\"metrics\"][\"test.tet.vertices\"][\"value\"]==4; "
             "assert s[1][\"status\"]==\"skipped\"; assert s[2][\"wall_s\"]>=0; "
             "assert s[2][\"peak_rss_kb\"]>0'"
             " %s",
             report);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    /* An input that does not exist, then an unknown input name, then a bad --set. */
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-o", outdir, "-i",
                     "mesh=/nonexistent/body.tet", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "cannot read '/nonexistent/body.tet'");
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-i", "mseh=x.tet", NULL);
    HK_ASSERT_EXIT(r, 1);
    assert_null(strstr(r.err, "usage:"));
    HK_ASSERT_CONTAINS(r.err, "no input 'mseh' (did you mean 'mesh'?)");
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "--set", "test.wirte.text=x", NULL);
    HK_ASSERT_EXIT(r, 1);
    assert_null(strstr(r.err, "usage:"));
    HK_ASSERT_CONTAINS(r.err, "no stage 'test.wirte' in the pipeline (did you mean 'test.write'?)");
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "--set", "test.tet.scale=-1", NULL);
    HK_ASSERT_EXIT(r, 1);
    assert_null(strstr(r.err, "usage:"));
    HK_ASSERT_CONTAINS(r.err, "--set test.tet.scale: stage 'test.tet' option 'scale'");
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "--set", "novalue", NULL);
    HK_ASSERT_EXIT(r, 2);
    HK_ASSERT_CONTAINS(r.err, "usage:");
    hk_cmd_free(&r);
    /* With the input given, the reader runs instead of the source. */
    char *tet = hk_path(f->dir, "body.tet");
    assert_int_equal(hk_write_file(tet, "tet\n"), 0);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-o", outdir, "-i", "mesh=", NULL);
    HK_ASSERT_EXIT(r, 1);
    hk_cmd_free(&r);
    char arg[4096];
    snprintf(arg, sizeof arg, "mesh=%s", tet);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-o", outdir, "-i", arg, "--report",
                     report, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    snprintf(cmd, sizeof cmd,
             "python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); s=d[\"stages\"]; "
             "assert s[0][\"status\"]==\"skipped\" and s[1][\"status\"]==\"ok\"' %s",
             report);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    free(tet);
    free(report);
    free(note);
    free(outdir);
    free(pl);
}

static int count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
    if (d)
        closedir(d);
    return n;
}

static void test_atomic_outputs(void **state)
{
    fixture *f = *state;
    char *outdir = hk_path(f->dir, "atomic");
    char *file = hk_path(outdir, "a.txt");
    char text[4096];
    snprintf(text, sizeof text,
             "hanimkit: 1\noutputs:\n  a: a.txt\nstages:\n  - id: test.write\n"
             "    options: {path: \"${output.a}\", text: first}\n");
    char *pl = pipeline(f, "atomic1.yaml", text);
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-o", outdir, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *got = hk_read_file(file, NULL);
    assert_string_equal(got, "first\n");
    free(got);
    /* A writer that fails after writing half leaves the old file untouched and no debris. */
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-o", outdir, "--set",
                     "test.write.text=second", "--set", "test.write.fail=true", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "failing after a partial write");
    hk_cmd_free(&r);
    got = hk_read_file(file, NULL);
    assert_string_equal(got, "first\n");
    free(got);
    assert_int_equal(count_entries(outdir), 1);
    /* A later stage failing keeps an earlier stage's new output from replacing the old one. */
    char *pl2 = pipeline(f, "atomic2.yaml",
                         "hanimkit: 1\noutputs:\n  a: a.txt\nstages:\n  - id: test.write\n"
                         "    options: {path: \"${output.a}\", text: third}\n"
                         "  - id: test.fail\n");
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl2, "-o", outdir, NULL);
    HK_ASSERT_EXIT(r, 1);
    hk_cmd_free(&r);
    got = hk_read_file(file, NULL);
    assert_string_equal(got, "first\n");
    free(got);
    assert_int_equal(count_entries(outdir), 1);
    free(pl2);
    free(pl);
    free(file);
    free(outdir);
}

/* A signal during a stage that never polls cancelled(): the stage returns HK_OK, but the run
 * still fails and commits nothing. */
/* Runs PIPELINE and sends it SIGINT once the hanging stage has created MARK (waiting for
 * that event, at most 60 s, rather than a fixed delay that loses under load). */
static hk_cmd_result sigint_once_started(const char *pipeline, const char *mark)
{
    char cmd[8192];
    snprintf(cmd, sizeof cmd,
             "%s --plugin-path %s run %s & pid=$!; i=0; "
             "while [ ! -e %s ] && [ $i -lt 1200 ]; do sleep 0.05; i=$((i+1)); done; "
             "kill -INT $pid; wait $pid",
             HK_TEST_HOST, FX_GOOD, pipeline, mark);
    return hk_run_shell(cmd);
}

static void test_cancel_deaf_last_stage(void **state)
{
    fixture *f = *state;
    char *outdir = hk_path(f->dir, "cancel_deaf");
    char text[4096];
    char *mark = hk_path(f->dir, "deaf.started");
    snprintf(text, sizeof text,
             "hanimkit: 1\nstages:\n  - id: test.write\n    options: {path: %s/x.txt}\n"
             "  - id: test.hang\n    options: {seconds: 2, poll: false, started: %s}\n",
             outdir, mark);
    char *pl = pipeline(f, "deaf.yaml", text);
    hk_cmd_result r = sigint_once_started(pl, mark);
    free(mark);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "hanimkit: error: stage 'test.hang' was cancelled\n");
    assert_int_equal(count_entries(outdir), 0);
    hk_cmd_free(&r);
    free(pl);
    free(outdir);
}

/* run --timeout: a polling stage stops at the timeout; one deaf to cancellation is ended
 * HK_TIMEOUT_GRACE_S later; either way exit 1, no output and no temporary. */
static void test_run_timeout(void **state)
{
    fixture *f = *state;
    for (int poll = 1; poll >= 0; poll--) {
        char *outdir = hk_path(f->dir, poll ? "timeout_poll" : "timeout_deaf");
        char text[4096];
        snprintf(text, sizeof text,
                 "hanimkit: 1\nstages:\n  - id: test.write\n    options: {path: x.txt}\n"
                 "  - id: test.hang\n    options: {seconds: 60, poll: %s}\n",
                 poll ? "true" : "false");
        char *pl = pipeline(f, "timeout.yaml", text);
        hk_cmd_result r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-o", outdir,
                                       "--timeout", "0.5", NULL);
        HK_ASSERT_EXIT(r, 1);
        if (poll)
            assert_string_equal(r.err, "hanimkit: error: stage 'test.hang' timed out after 0.5 s\n");
        else
            assert_string_equal(r.err, "hanimkit: error: stage 'test.hang' timed out after 0.5 s "
                                       "and did not stop within 3 s of being cancelled; ended\n");
        assert_int_equal(count_entries(outdir), 0);
        hk_cmd_free(&r);
        free(pl);
        free(outdir);
    }
    hk_cmd_result r = hk_run_hostv("run", "x.yaml", "--timeout", "soon", NULL);
    HK_ASSERT_EXIT(r, 2);
    HK_ASSERT_CONTAINS(r.err, "--timeout expects seconds > 0, got 'soon'");
    hk_cmd_free(&r);
}

/* A run killed with SIGKILL leaves its temporary; the next run into the folder removes it,
 * and leaves alone the temporaries of processes that still live. */
static void test_dead_temporaries_removed(void **state)
{
    fixture *f = *state;
    char *outdir = hk_path(f->dir, "killed");
    char text[4096];
    snprintf(text, sizeof text,
             "hanimkit: 1\nstages:\n  - id: test.write\n    options: {path: x.txt}\n"
             "  - id: test.hang\n    options: {seconds: 60, started: %s/killed.started}\n",
             f->dir);
    char *pl = pipeline(f, "killed.yaml", text);
    char cmd[8192];
    /* killed once the hanging stage has begun, so x.txt's temporary exists */
    snprintf(cmd, sizeof cmd,
             "%s --plugin-path %s run %s -o %s & pid=$!; i=0; "
             "while [ ! -e %s/killed.started ] && [ $i -lt 1200 ]; do sleep 0.05; i=$((i+1)); "
             "done; kill -9 $pid; wait $pid; ls -A %s",
             HK_TEST_HOST, FX_GOOD, pl, outdir, f->dir, outdir);
    hk_cmd_result r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, ".x.txt.hk-tmp-");
    hk_cmd_free(&r);
    char live[64];
    snprintf(live, sizeof live, ".y.txt.hk-tmp-%ld-0", (long)getpid());
    char *live_path = hk_path(outdir, live);
    assert_int_equal(hk_write_file(live_path, "mine"), 0);
    snprintf(text, sizeof text,
             "hanimkit: 1\nstages:\n  - id: test.write\n    options: {path: x.txt}\n");
    char *pl2 = pipeline(f, "rerun.yaml", text);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl2, "-o", outdir, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, ", left by process ");
    HK_ASSERT_CONTAINS(r.err, ", which is gone");
    hk_cmd_free(&r);
    /* what is left: the new output and the live process's temporary */
    assert_int_equal(count_entries(outdir), 2);
    assert_true(hk_file_exists(live_path));
    free(live_path);
    free(pl2);
    free(pl);
    free(outdir);
}

/* A stage that segfaults: the host names it on stderr and still dies of SIGSEGV. */
static void test_crash_names_stage(void **state)
{
    fixture *f = *state;
    char *pl = pipeline(f, "crash.yaml", "hanimkit: 1\nstages:\n  - id: test.tet\n"
                                         "  - id: test.crash\n    label: breaker\n");
    char *outdir = hk_path(f->dir, "crash");
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_GOOD, "run", pl, "-o", outdir, NULL);
    HK_ASSERT_EXIT(r, 128 + SIGSEGV);
    HK_ASSERT_CONTAINS(r.err, "hanimkit: error: stage 'breaker' crashed with SIGSEGV "
                              "(segmentation fault)\n");
    hk_cmd_free(&r);
    free(outdir);
    free(pl);
}

static void test_cancel_on_sigint(void **state)
{
    fixture *f = *state;
    char *outdir = hk_path(f->dir, "cancel");
    char text[4096];
    char *mark = hk_path(f->dir, "hang.started");
    snprintf(text, sizeof text,
             "hanimkit: 1\nstages:\n  - id: test.write\n    options: {path: %s/x.txt}\n"
             "  - id: test.hang\n    options: {started: %s}\n",
             outdir, mark);
    char *pl = pipeline(f, "hang.yaml", text);
    hk_cmd_result r = sigint_once_started(pl, mark);
    free(mark);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "stage 'test.hang' was cancelled");
    assert_int_equal(count_entries(outdir), 0);
    hk_cmd_free(&r);
    free(pl);
    free(outdir);
}

static void test_usage_exit_codes(void **state)
{
    (void)state;
    hk_cmd_result r = hk_run_hostv(NULL);
    HK_ASSERT_EXIT(r, 2);
    HK_ASSERT_CONTAINS(r.err, "missing a COMMAND");
    hk_cmd_free(&r);
    r = hk_run_hostv("rnu", NULL);
    HK_ASSERT_EXIT(r, 2);
    HK_ASSERT_CONTAINS(r.err, "unknown command 'rnu' (did you mean 'run'?)");
    hk_cmd_free(&r);
    r = hk_run_hostv("run", NULL);
    HK_ASSERT_EXIT(r, 2);
    hk_cmd_free(&r);
    r = hk_run_hostv("run", "--bogus", "x.yaml", NULL);
    HK_ASSERT_EXIT(r, 2);
    hk_cmd_free(&r);
    r = hk_run_hostv("--version", NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "hanimkit 0.");
    HK_ASSERT_CONTAINS(r.out, "plugin ABI 1.2");
    assert_string_equal(r.err, "");
    hk_cmd_free(&r);
    static const char *const verbs[] = {"run", "validate", "plugins", "info"};
    for (int i = 0; i < 4; i++) {
        r = hk_run_hostv(verbs[i], "--help", NULL);
        HK_ASSERT_EXIT(r, 0);
        HK_ASSERT_CONTAINS(r.out, "usage: hanimkit ");
        hk_cmd_free(&r);
    }
    r = hk_run_hostv("run", "/nonexistent.yaml", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "/nonexistent.yaml: cannot open the pipeline file");
    hk_cmd_free(&r);
}

static void test_info_uses_reader(void **state)
{
    fixture *f = *state;
    char *tet = hk_path(f->dir, "shape.TET");
    assert_int_equal(hk_write_file(tet, "tet\n"), 0);
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_GOOD, "info", tet, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "reader: test.read_tet");
    HK_ASSERT_CONTAINS(r.out, "mesh: 4 vertices, 4 triangles, colours");
    HK_ASSERT_CONTAINS(r.out, "size (1 1 1)");
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", FX_GOOD, "info", "/x/unknown.zzz", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "no reader stage");
    hk_cmd_free(&r);
    free(tet);
}

/* Runs a pipeline through the fixtures and checks its report with a Python expression over
 * m (metric name -> value). */
static void run_and_check_metrics_with(fixture *f, const char *plugins, const char *yaml,
                                       const char *assertion)
{
    char *pl = pipeline(f, "metrics.yaml", yaml);
    char *report = hk_path(f->dir, "metrics-report.json");
    hk_cmd_result r = hk_run_hostv("--plugin-path", plugins, "run", pl, "-o", f->dir,
                                   "--report", report, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); "
             "m={k:v[\"value\"] for s in d[\"stages\"] for k,v in s[\"metrics\"].items()}; "
             "assert %s, m' %s",
             assertion, report);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    free(report);
    free(pl);
}

static void run_and_check_metrics(fixture *f, const char *yaml, const char *assertion)
{
    run_and_check_metrics_with(f, FX_GOOD, yaml, assertion);
}

#define POSES_BASE "  - {id: test.tet, options: {shape: octahedron}}\n  - id: test.weights\n"

static void test_poses_checks(void **state)
{
    expect_invalid(*state, POSES_BASE "  - id: test.poses\n    options: {break: kind}\n",
                   "stage 'test.poses' wrote invalid data: pose 1 ('bend_030'): unknown kind 7; "
                   "expected 0..3 (rest, bend, twist, frame)");
    expect_invalid(*state, POSES_BASE "  - id: test.poses\n    options: {break: joint}\n",
                   "pose 1 ('bend_030'): joint 2; expected -1 or a joint below 2");
    expect_invalid(*state, POSES_BASE "  - id: test.poses\n    options: {break: joints}\n",
                   "poses: 1 joints, but the skeleton has 2");
    expect_invalid(*state,
                   POSES_BASE "  - id: test.poses\n    options: {posed: true, break: vertices}\n",
                   "poses: 5 posed vertices, but the mesh has 6; expected 0 or the mesh's count");
    expect_invalid(*state, POSES_BASE "  - id: test.poses\n    options: {break: nan}\n",
                   "poses: pose 1 joint 1: the transform is not finite");
    expect_invalid(*state, POSES_BASE "  - id: test.poses\n    options: {break: name}\n",
                   "pose 1: the name is not NUL-terminated");
}

static void test_poses_kept_and_dropped(void **state)
{
    fixture *f = *state;
    /* Valid poses survive; posed ones go with a replaced mesh, unposed ones stay with the
     * skeleton; any go with a replaced skeleton. */
    run_and_check_metrics(f,
                          "hanimkit: 1\nstages:\n" POSES_BASE
                          "  - id: test.poses\n    options: {posed: true}\n"
                          "  - {id: test.census, label: c1}\n  - {id: test.tet, label: tet2}\n"
                          "  - {id: test.census, label: c2}\n",
                          "m[\"c1.poses\"]==2 and m[\"c2.poses\"]==-1 and m[\"c2.weights\"]==0 "
                          "and m[\"c2.skeleton\"]==1");
    run_and_check_metrics(f,
                          "hanimkit: 1\nstages:\n" POSES_BASE "  - id: test.poses\n"
                          "  - {id: test.tet, label: tet2}\n  - {id: test.census, label: c1}\n"
                          "  - {id: test.weights, label: w2}\n  - {id: test.census, label: c2}\n",
                          "m[\"c1.poses\"]==2 and m[\"c2.poses\"]==-1");
    /* Counts lowered in place count as a change (the octahedron keeps 5 vertices and its 4
     * upper faces when its last vertex goes). */
    run_and_check_metrics(f,
                          "hanimkit: 1\nstages:\n" POSES_BASE
                          "  - id: test.poses\n    options: {posed: true}\n"
                          "  - id: test.shrink\n  - {id: test.census, label: c1}\n",
                          "m[\"c1.poses\"]==-1 and m[\"c1.weights\"]==0 and m[\"c1.mesh\"]==1");
    run_and_check_metrics(f,
                          "hanimkit: 1\nstages:\n" POSES_BASE "  - id: test.poses\n"
                          "  - id: test.shrink\n    options: {what: skeleton}\n"
                          "  - {id: test.census, label: c1}\n",
                          "m[\"c1.poses\"]==-1 and m[\"c1.weights\"]==0 and m[\"c1.skeleton\"]==1");
    /* The slot has its name wherever slots are listed. */
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_GOOD, "plugins", "--json", NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "\"provides\": \"poses\"");
    hk_cmd_free(&r);
    char *pl = pipeline(f, "noposes.yaml",
                        "hanimkit: 1\nstages:\n  - id: test.poses\n");
    r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "stage 'test.poses' needs skeleton, but no earlier stage provides");
    hk_cmd_free(&r);
    free(pl);
}

static void test_mesh_reader_extension(void **state)
{
    fixture *f = *state;
    char *ply = hk_path(f->dir, "tet.ply");
    assert_int_equal(hk_write_file(ply, "ply\nformat ascii 1.0\nelement vertex 4\n"
                                        "property float x\nproperty float y\nproperty float z\n"
                                        "element face 4\nproperty list uchar int vertex_indices\n"
                                        "end_header\n0 0 0\n2 0 0\n0 3 0\n0 0 5\n3 0 2 1\n"
                                        "3 0 1 3\n3 0 3 2\n3 1 2 3\n"),
                     0);
    char yaml[4096];
    snprintf(yaml, sizeof yaml,
             "hanimkit: 1\nstages:\n  - id: test.read_mesh\n    options: {path: %s, keep: "
             "true}\n  - id: test.census\n",
             ply);
    run_and_check_metrics(f, yaml,
                          "m[\"test.read_mesh.vertices\"]==4 and "
                          "m[\"test.read_mesh.triangles\"]==4 and "
                          "m[\"test.read_mesh.coordinate_sum\"]==10 and "
                          "m[\"test.census.reference\"]==1 and m[\"test.census.mesh\"]==0");
    /* A fixture reader by its extension; without keep the mesh is not in the body. */
    char *tet = hk_path(f->dir, "body.tet");
    assert_int_equal(hk_write_file(tet, "any\n"), 0);
    snprintf(yaml, sizeof yaml,
             "hanimkit: 1\nstages:\n  - id: test.read_mesh\n    options: {path: %s}\n"
             "  - id: test.census\n",
             tet);
    run_and_check_metrics(f, yaml,
                          "m[\"test.read_mesh.vertices\"]==4 and "
                          "m[\"test.read_mesh.coordinate_sum\"]==3 and "
                          "m[\"test.census.reference\"]==0");
    /* Failures name the file. */
    const char *cases[][2] = {
        {"/nonexistent/x.ply", "stage 'test.read_mesh' failed (bad input): cannot read "
                               "'/nonexistent/x.ply': No such file or directory"},
        {"points.xyz", "points.xyz: no reader stage that provides a mesh handles this file's "
                       "extension"},
        {"marks.lnd", "marks.lnd: no reader stage that provides a mesh handles"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(yaml, sizeof yaml,
                 "hanimkit: 1\nstages:\n  - id: test.read_mesh\n    options: {path: %s}\n",
                 cases[i][0]);
        char *pl = pipeline(f, "rm.yaml", yaml);
        hk_cmd_result r = run_fx(pl, NULL, NULL, NULL, NULL);
        HK_ASSERT_EXIT(r, 1);
        HK_ASSERT_CONTAINS(r.err, cases[i][1]);
        hk_cmd_free(&r);
        free(pl);
    }
    /* A reader's result is held to what the host asks of any stage's mesh: a quad whose
     * corners lie on one line has no surface. */
    char *quad = hk_path(f->dir, "quad.ply");
    assert_int_equal(hk_write_file(quad, "ply\nformat ascii 1.0\nelement vertex 4\n"
                                         "property float x\nproperty float y\nproperty float z\n"
                                         "element face 2\nproperty list uchar int vertex_indices\n"
                                         "end_header\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n3 0 1 2\n"
                                         "3 0 2 3\n"),
                     0);
    snprintf(yaml, sizeof yaml,
             "hanimkit: 1\nstages:\n  - id: test.read_mesh\n    options: {path: %s}\n", quad);
    char *qpl = pipeline(f, "rm.yaml", yaml);
    hk_cmd_result qr = run_fx(qpl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(qr, 1);
    HK_ASSERT_CONTAINS(qr.err, "quad.ply' with read.ply: left a mesh with no surface: none of "
                               "its 2 triangles has a non-zero area");
    hk_cmd_free(&qr);
    free(qpl);
    free(quad);
    char *bad = hk_path(f->dir, "bad.ply");
    assert_int_equal(hk_write_file(bad, "ply\nformat ascii 1.0\nelement vertex 2\n"), 0);
    snprintf(yaml, sizeof yaml,
             "hanimkit: 1\nstages:\n  - id: test.read_mesh\n    options: {path: %s}\n", bad);
    char *pl = pipeline(f, "rm.yaml", yaml);
    hk_cmd_result r = run_fx(pl, NULL, NULL, NULL, NULL);
    HK_ASSERT_EXIT(r, 1);
    char want[2048];
    snprintf(want, sizeof want, "stage 'test.read_mesh' failed (bad input): cannot read '%s' "
                                "with read.ply: ",
             bad);
    HK_ASSERT_CONTAINS(r.err, want);
    hk_cmd_free(&r);
    free(pl);
    free(bad);
    free(tet);
    free(ply);
}

/* A plugin built against the frozen 1.0 headers runs in this host, beside 1.1 stages: its
 * options, metrics, metadata and mesh services work, and its mesh replacement drops the posed
 * poses it cannot know about. */
static void test_runs_abi10_plugin(void **state)
{
    fixture *f = *state;
    hk_cmd_result r = hk_run_hostv("--plugin-path", FX_ABI10, "plugins", NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "abi10.shift");
    hk_cmd_free(&r);
    char want[1024];
    snprintf(want, sizeof want,
             "m[\"abi10.tet.plugin_abi_minor\"]==0 and m[\"abi10.tet.host_abi_minor\"]==%d and "
             "m[\"abi10.tet.host_covers_1_0\"]==1 and "
             "m[\"abi10.shift.coordinate_sum\"]==8 and m[\"abi10.shift.saw_meta\"]==1 and "
             "m[\"abi10.shift.verbose\"]==1 and m[\"c1.poses\"]==2 and m[\"c2.poses\"]==-1 "
             "and m[\"c2.weights\"]==0 and m[\"c2.skeleton\"]==1",
             HK_ABI_MINOR);
    /* scale 2: coordinates sum to 6; four vertices moved 2 x 0.25 along X add 2. */
    run_and_check_metrics_with(f, FX_GOOD ":" FX_ABI10,
                               "hanimkit: 1\nstages:\n  - id: abi10.tet\n    options: {scale: 2}\n"
                               "  - id: test.weights\n  - id: test.poses\n"
                               "    options: {posed: true}\n  - {id: test.census, label: c1}\n"
                               "  - id: abi10.shift\n"
                               "    options: {dx: 0.25, times: 2, verbose: true}\n"
                               "  - {id: test.census, label: c2}\n",
                               want);
    /* Its options are checked like any other stage's. */
    char *pl = pipeline(f, "abi10.yaml",
                        "hanimkit: 1\nstages:\n  - id: abi10.tet\n  - id: abi10.shift\n"
                        "    options: {axis: y}\n");
    r = hk_run_hostv("--plugin-path", FX_ABI10, "run", pl, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "stage 'abi10.shift' option 'axis'");
    hk_cmd_free(&r);
    free(pl);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_refuses_other_major, setup, teardown),
        cmocka_unit_test_setup_teardown(test_refuses_wrong_sizes, setup, teardown),
        cmocka_unit_test_setup_teardown(test_refuses_newer_minor, setup, teardown),
        cmocka_unit_test_setup_teardown(test_refuses_missing_symbol, setup, teardown),
        cmocka_unit_test_setup_teardown(test_refuses_short_structs, setup, teardown),
        cmocka_unit_test_setup_teardown(test_refuses_unknown_kind, setup, teardown),
        cmocka_unit_test_setup_teardown(test_runs_abi10_plugin, setup, teardown),
        cmocka_unit_test_setup_teardown(test_plugins_lists_fixtures, setup, teardown),
        cmocka_unit_test_setup_teardown(test_plugins_json_is_valid, setup, teardown),
        cmocka_unit_test_setup_teardown(test_stage_failure_names_stage, setup, teardown),
        cmocka_unit_test_setup_teardown(test_out_of_range_index, setup, teardown),
        cmocka_unit_test_setup_teardown(test_nan_and_inf, setup, teardown),
        cmocka_unit_test_setup_teardown(test_count_beyond_allocation, setup, teardown),
        cmocka_unit_test_setup_teardown(test_weight_checks, setup, teardown),
        cmocka_unit_test_setup_teardown(test_foreign_memory_and_api_misuse, setup, teardown),
        cmocka_unit_test_setup_teardown(test_unknown_stage_and_option_suggest, setup, teardown),
        cmocka_unit_test_setup_teardown(test_option_values_checked_before_running, setup,
                                        teardown),
        cmocka_unit_test_setup_teardown(test_set_and_inputs, setup, teardown),
        cmocka_unit_test_setup_teardown(test_atomic_outputs, setup, teardown),
        cmocka_unit_test_setup_teardown(test_cancel_deaf_last_stage, setup, teardown),
        cmocka_unit_test_setup_teardown(test_run_timeout, setup, teardown),
        cmocka_unit_test_setup_teardown(test_dead_temporaries_removed, setup, teardown),
        cmocka_unit_test_setup_teardown(test_crash_names_stage, setup, teardown),
        cmocka_unit_test_setup_teardown(test_cancel_on_sigint, setup, teardown),
        cmocka_unit_test_setup_teardown(test_usage_exit_codes, setup, teardown),
        cmocka_unit_test_setup_teardown(test_info_uses_reader, setup, teardown),
        cmocka_unit_test_setup_teardown(test_poses_checks, setup, teardown),
        cmocka_unit_test_setup_teardown(test_poses_kept_and_dropped, setup, teardown),
        cmocka_unit_test_setup_teardown(test_mesh_reader_extension, setup, teardown),
    };
    return hk_test_result(cmocka_run_group_tests_name("core_cli", tests, NULL, NULL));
}
