/* hanimkit batch and report with the fixture plugins: one body segfaults, one hangs, the rest
 * must finish; a batch killed with SIGKILL resumes to byte-identical outputs; shards merge. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hk_testutil.h"

/* The 26-body manifest: six shared scans (mesh and landmarks) and 20 synthetic bodies (a seed
 * column); synth05 is chosen to crash and heavy_male to hang, through the fixtures' path
 * options. */
static char *hk_xmanifest(const char *data, const char *const *shared)
{
    size_t cap = 16384;
    char *t = malloc(cap);
    size_t n = (size_t)snprintf(t, cap, "id\tmesh\tlandmarks\tsynth.body.seed\ttest.crash.path\t"
                                        "test.hang.path\n");
    for (int i = 0; i < 6; i++)
        n += (size_t)snprintf(t + n, cap - n, "%s\t%s/bodies/%s/scan.ply\t%s/bodies/%s/scan.lnd\t\t\t%s\n",
                              shared[i], data, shared[i], data, shared[i],
                              strcmp(shared[i], "heavy_male") ? "" : "chosen");
    for (int i = 1; i <= 20; i++)
        n += (size_t)snprintf(t + n, cap - n, "synth%02d\t\t\t%d\t%s\t\n", i, i,
                              i == 5 ? "chosen" : "");
    return t;
}

typedef struct fx {
    char *dir;
    char *pipeline;
    char *manifest;
} fx;

#define BODIES 8

/* Bodies b0..b7; b2 crashes, b5 hangs (its path holds "hang"), the others sleep `nap` s. */
static int setup(void **state)
{
    fx *f = calloc(1, sizeof *f);
    f->dir = hk_tmpdir("batch");
    char *data = hk_path(f->dir, "data");
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "mkdir -p %s", data);
    hk_cmd_result r = hk_run_shell(cmd);
    hk_cmd_free(&r);
    char manifest[8192] = "id\tmesh\n";
    for (int i = 0; i < BODIES; i++) {
        char name[64], path[4096], line[4200];
        snprintf(name, sizeof name, "b%d%s.tet", i, i == 2 ? "-crash" : i == 5 ? "-hang" : "");
        snprintf(path, sizeof path, "%s/%s", data, name);
        assert_int_equal(hk_write_file(path, "tet\n"), 0);
        snprintf(line, sizeof line, "b%d\tdata/%s\n", i, name);
        strcat(manifest, line);
    }
    f->manifest = hk_path(f->dir, "bodies.tsv");
    assert_int_equal(hk_write_file(f->manifest, manifest), 0);
    f->pipeline = hk_path(f->dir, "p.yaml");
    assert_int_equal(
        hk_write_file(f->pipeline,
                      "hanimkit: 1\ninputs:\n  mesh: {required: true}\noutputs:\n  note: note.txt\n"
                      "stages:\n  - id: test.read_tet\n    options: {path: \"${input.mesh}\"}\n"
                      "  - id: test.crash\n    options: {path: \"${input.mesh}\", match: crash}\n"
                      "  - id: test.hang\n    label: nap\n    options: {path: \"${input.mesh}\", "
                      "match: b, seconds: 0.3}\n"
                      "  - id: test.hang\n    options: {path: \"${input.mesh}\", match: hang}\n"
                      "  - id: test.write\n    options: {path: \"${output.note}\", text: body}\n"),
        0);
    free(data);
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fx *f = *state;
    hk_tmpdir_remove(f->dir);
    free(f->pipeline);
    free(f->manifest);
    free(f);
    return 0;
}

/* Status of body `id` in summary.csv (the second column), or "" */
static void status_of(const char *csv, const char *id, char *out, size_t n)
{
    char key[64];
    snprintf(key, sizeof key, "\n%s,", id);
    const char *p = strstr(csv, key);
    out[0] = 0;
    if (!p)
        return;
    p += strlen(key);
    size_t k = 0;
    while (p[k] && p[k] != ',' && k + 1 < n) {
        out[k] = p[k];
        k++;
    }
    out[k] = 0;
}

static void expect_statuses(const char *outdir)
{
    char *sp = hk_path(outdir, "summary.csv");
    char *csv = hk_read_file(sp, NULL);
    assert_non_null(csv);
    for (int i = 0; i < BODIES; i++) {
        char id[16], st[32];
        snprintf(id, sizeof id, "b%d", i);
        status_of(csv, id, st, sizeof st);
        const char *want = i == 2 ? "crashed" : i == 5 ? "timeout" : "ok";
        if (strcmp(st, want)) {
            print_error("body %s: status '%s', expected '%s'\n%s\n", id, st, want, csv);
            fail();
        }
    }
    HK_ASSERT_CONTAINS(csv, "SIGSEGV");
    HK_ASSERT_CONTAINS(csv, "nap.wall_s");
    HK_ASSERT_CONTAINS(csv, "test.read_tet.vertices");
    free(csv);
    free(sp);
}

static void test_isolation_and_summary(void **state)
{
    fx *f = *state;
    char *out = hk_path(f->dir, "run1");
    hk_cmd_result r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", f->pipeline, "--manifest",
                                   f->manifest, "-o", out, "-j", "2", "--timeout", "3",
                                   "--retries", "1", NULL);
    HK_ASSERT_EXIT(r, 1);
    hk_cmd_free(&r);
    expect_statuses(out);
    /* ok bodies have their output, written whole; the crashed one has none. */
    char *note = hk_path(out, "b0/note.txt");
    char *text = hk_read_file(note, NULL);
    assert_non_null(text);
    assert_string_equal(text, "body\nvertices 4\n");
    free(text);
    free(note);
    note = hk_path(out, "b2/note.txt");
    assert_false(hk_file_exists(note));
    free(note);
    /* The crashed body was retried once, then given up. */
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); "
             "b={x[\"id\"]:x for x in d[\"bodies\"]}; assert b[\"b2\"][\"attempts\"]==2, b[\"b2\"]; "
             "assert b[\"b0\"][\"attempts\"]==1; assert d[\"counts\"][\"ok\"]==6; "
             "assert b[\"b0\"][\"peak_rss_kb\"]>0' %s/summary.json",
             out);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    /* Resume skips the six complete bodies and reruns only the two that failed. */
    r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", f->pipeline, "--manifest", f->manifest,
                     "-o", out, "-j", "2", "--timeout", "2", "--resume", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "resume: 6 of 8 bodies are already complete");
    hk_cmd_free(&r);
    expect_statuses(out);
    free(out);
}

static void test_resume_after_kill9(void **state)
{
    fx *f = *state;
    char *ref = hk_path(f->dir, "ref");
    char *out = hk_path(f->dir, "killed");
    /* Reference: uninterrupted. A 5 s timeout for the hanging body leaves the others (0.3 s
     * each) room to start under load without timing out themselves. */
    hk_cmd_result r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", f->pipeline, "--manifest",
                                   f->manifest, "-o", ref, "-j", "1", "--timeout", "5", NULL);
    HK_ASSERT_EXIT(r, 1);
    hk_cmd_free(&r);
    /* Killed midway with SIGKILL, once the first body is complete (an event, not a fixed time:
     * under load a fixed delay could kill it before any body finished), then resumed with
     * another -j. */
    char cmd[8192];
    snprintf(cmd, sizeof cmd,
             "%s --plugin-path %s batch %s --manifest %s -o %s -j 1 --timeout 5 -q & pid=$!; "
             "i=0; while [ ! -e %s/b0/.hanimkit/done.json ] && [ $i -lt 600 ]; do sleep 0.1; "
             "i=$((i+1)); done; kill -9 $pid; wait $pid; exit 0",
             HK_TEST_HOST, HK_FX_GOOD, f->pipeline, f->manifest, out, out);
    r = hk_run_shell(cmd);
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", f->pipeline, "--manifest", f->manifest,
                     "-o", out, "-j", "2", "--timeout", "5", "--resume", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "resume: ");
    hk_cmd_free(&r);
    expect_statuses(out);
    /* Every body output byte-identical to the uninterrupted run's, and no temporaries left. */
    snprintf(cmd, sizeof cmd,
             "cd %s && for d in b*; do cmp -s $d/note.txt %s/$d/note.txt 2>/dev/null || "
             "{ [ ! -e $d/note.txt ] && [ ! -e %s/$d/note.txt ]; } || { echo differs $d; exit 1; }; "
             "done; ! find %s -name '.*.hk-tmp-*' | grep .",
             ref, out, out, out);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    free(ref);
    free(out);
}

/* A worker that exits 0 before writing its outputs is not ok (it used to get a done.json and
 * be skipped by --resume for good); a killed batch's stale summary is settled by `report` from
 * each body's own records. */
static void test_exit0_and_stale_summary(void **state)
{
    fx *f = *state;
    char *pl = hk_path(f->dir, "exit.yaml");
    assert_int_equal(
        hk_write_file(pl, "hanimkit: 1\ninputs:\n  mesh: {required: true}\noutputs:\n"
                          "  note: note.txt\nstages:\n  - id: test.read_tet\n"
                          "    options: {path: \"${input.mesh}\"}\n"
                          "  - id: test.exit\n    options: {path: \"${input.mesh}\", match: b3}\n"
                          "  - id: test.write\n    options: {path: \"${output.note}\"}\n"),
        0);
    char *man = hk_path(f->dir, "four.tsv");
    assert_int_equal(hk_write_file(man, "id\tmesh\nb0\tdata/b0.tet\nb1\tdata/b1.tet\n"
                                        "b3\tdata/b3.tet\nb4\tdata/b4.tet\n"),
                     0);
    char *out = hk_path(f->dir, "exit0");
    hk_cmd_result r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", pl, "--manifest", man,
                                   "-o", out, "-j", "2", NULL);
    HK_ASSERT_EXIT(r, 1);
    hk_cmd_free(&r);
    char *sp = hk_path(out, "summary.csv"), *done = hk_path(out, "b3/.hanimkit/done.json");
    char *csv = hk_read_file(sp, NULL);
    assert_non_null(csv);
    char st[32];
    status_of(csv, "b3", st, sizeof st);
    assert_string_equal(st, "failed");
    HK_ASSERT_CONTAINS(csv, "the worker exited 0 but wrote no report");
    status_of(csv, "b4", st, sizeof st);
    assert_string_equal(st, "ok");
    free(csv);
    assert_false(hk_file_exists(done));
    /* --resume runs it again rather than skipping it */
    r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", pl, "--manifest", man, "-o", out,
                     "--resume", NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "resume: 3 of 4 bodies are already complete");
    hk_cmd_free(&r);

    /* the summary as a batch killed mid-way left it: b0 and b1 "running", not complete; their
     * own records say ok */
    char cmd[8192];
    snprintf(cmd, sizeof cmd,
             "cd %s && sed -i -e 's/^b0,ok,/b0,running,/' -e 's/^b1,ok,/b1,not run,/' summary.csv "
             "&& python3 -c 'import json; d=json.load(open(\"summary.json\")); "
             "d[\"complete\"]=False; [b.update(status=\"running\") for b in d[\"bodies\"] "
             "if b[\"id\"] in (\"b0\", \"b1\")]; json.dump(d, open(\"summary.json\", \"w\"))'",
             out);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *merged = hk_path(f->dir, "exit0-merged");
    r = hk_run_hostv("report", out, "-o", merged, NULL);
    HK_ASSERT_EXIT(r, 0); /* b3 failed, but nothing is left uncompleted */
    assert_null(strstr(r.out, "never completed:"));
    HK_ASSERT_CONTAINS(r.out, "ok 3, failed 1, never completed 0, shards complete 1/1");
    HK_ASSERT_CONTAINS(r.err, "2 bodies settled from their own records");
    hk_cmd_free(&r);
    char *mp = hk_path(merged, "summary.csv");
    csv = hk_read_file(mp, NULL);
    assert_non_null(csv);
    assert_null(strstr(csv, "running"));
    status_of(csv, "b0", st, sizeof st);
    assert_string_equal(st, "ok");
    free(csv);
    free(mp);
    free(merged);
    free(sp);
    free(done);
    free(out);
    free(man);
    free(pl);
}

static void test_shards_and_report(void **state)
{
    fx *f = *state;
    char *out = hk_path(f->dir, "shards");
    char *merged = hk_path(f->dir, "merged");
    for (int i = 0; i < 3; i++) {
        char shard[16];
        snprintf(shard, sizeof shard, "%d/3", i);
        hk_cmd_result r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", f->pipeline,
                                       "--manifest", f->manifest, "-o", out, "-j", "2",
                                       "--timeout", "2", "--shard", shard, "-q", NULL);
        assert_true(r.exit_code == 0 || r.exit_code == 1);
        hk_cmd_free(&r);
        /* Before the last shard ran, the report must name what is missing. */
        if (i == 1) {
            r = hk_run_hostv("report", out, NULL);
            HK_ASSERT_EXIT(r, 1);
            HK_ASSERT_CONTAINS(r.out, "never completed:\n  b2\n");
            HK_ASSERT_CONTAINS(r.out, "shard 2/3 has no completion record");
            hk_cmd_free(&r);
        }
    }
    hk_cmd_result r = hk_run_hostv("report", out, "-o", merged, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "ok 6, failed 2, never completed 0, shards complete 3/3");
    hk_cmd_free(&r);
    expect_statuses(merged);
    free(out);
    free(merged);
}

static void test_bad_manifest(void **state)
{
    fx *f = *state;
    char *m = hk_path(f->dir, "bad.tsv");
    assert_int_equal(hk_write_file(m, "id\tmesh\na\tx.tet\nb\n"), 0);
    hk_cmd_result r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", f->pipeline,
                                   "--manifest", m, "-o", f->dir, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "bad.tsv:3: expected 2 tab-separated columns, found 1");
    hk_cmd_free(&r);
    assert_int_equal(hk_write_file(m, "id\tmseh\n"), 0);
    r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", f->pipeline, "--manifest", m, "-o",
                     f->dir, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "column 'mseh' is not an input");
    hk_cmd_free(&r);
    r = hk_run_hostv("batch", f->pipeline, "-o", f->dir, NULL);
    HK_ASSERT_EXIT(r, 2);
    HK_ASSERT_CONTAINS(r.err, "exactly one of --manifest and --glob");
    hk_cmd_free(&r);
    r = hk_run_hostv("batch", f->pipeline, "--glob", "x", "--shard", "3/3", "-o", f->dir, NULL);
    HK_ASSERT_EXIT(r, 2);
    hk_cmd_free(&r);
    free(m);
}

static void test_experiment(void **state)
{
    fx *f = *state;
    /* Three bodies of different sizes; two axes: a stage swap and an option sweep. */
    char *m = hk_path(f->dir, "exp.tsv");
    assert_int_equal(hk_write_file(m, "id\tmesh\ttest.read_tet.scale\n"
                                      "small\tdata/b0.tet\t1\nbig\tdata/b1.tet\t3\n"
                                      "mid\tdata/b3.tet\t2\n"),
                     0);
    char *pl = hk_path(f->dir, "exp-pipeline.yaml");
    assert_int_equal(hk_write_file(pl, "hanimkit: 1\ninputs:\n  mesh: {required: true}\n"
                                       "outputs:\n  note: note.txt\nstages:\n"
                                       "  - id: test.read_tet\n    options: {path: \"${input.mesh}\"}\n"
                                       "  - id: test.hang\n    label: check\n    options: {seconds: 0}\n"
                                       "  - id: test.write\n    options: {path: \"${output.note}\"}\n"),
                     0);
    char *ex = hk_path(f->dir, "exp.yaml");
    assert_int_equal(hk_write_file(ex, "hanimkit: 1\nexperiment: fixture\npipeline: exp-pipeline.yaml\n"
                                       "bodies: {manifest: exp.tsv}\n"
                                       "variants:\n  check: [test.hang, test.fail]\n"
                                       "  test.write.text: [one, two]\n"
                                       "metrics:\n  - test.read_tet.scale\n"
                                       "  - {name: test.read_tet.vertices, better: higher}\n"),
                     0);
    char *out = hk_path(f->dir, "exp-out");
    hk_cmd_result r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "experiment", ex, "-o", out, "-j",
                                   "2", "-q", NULL);
    /* The test.fail variants fail every body, so the experiment as a whole is not ok. */
    HK_ASSERT_EXIT(r, 1);
    hk_cmd_free(&r);
    char *csvp = hk_path(out, "results.csv");
    char *csv = hk_read_file(csvp, NULL);
    assert_non_null(csv);
    /* Variants are named after what differs from the base pipeline (test.hang, text hello);
     * metrics by the stage's role (the only reader: "read"). test.read_tet declares no
     * metrics, so scale has no direction; the worst body is then the largest. */
    HK_ASSERT_CONTAINS(csv, "text=one,read.scale,m,undeclared,3,3,2,1.5,2.5,1,3,2,3,big,\n");
    HK_ASSERT_CONTAINS(csv, "fail+text=two,read.scale,m,undeclared,0,3,,,,,,,,,\n");
    HK_ASSERT_CONTAINS(csv, "text=two,read.vertices,count,higher,3,3,4,4,4,4,4,4,4,small,\n");
    free(csv);
    /* Each variant's runs used its option value; every variant got a derived pipeline. */
    char *note = hk_path(out, "runs/text=two/mid/note.txt");
    char *text = hk_read_file(note, NULL);
    assert_non_null(text);
    assert_string_equal(text, "two\nvertices 4\n");
    free(text);
    free(note);
    char *md = hk_path(out, "results.md");
    text = hk_read_file(md, NULL);
    assert_non_null(text);
    HK_ASSERT_CONTAINS(text, "| fail+text=one | check=test.fail, write.text=one | 0 / 3 |");
    HK_ASSERT_CONTAINS(text, "![read.scale](plots/read.scale.png)");
    free(text);
    free(md);
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "xmllint --noout %s/plots/read.scale.svg && "
             "grep -c '<circle' %s/plots/read.scale.svg", out, out);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    assert_int_equal(atoi(r.out), 6); /* 3 bodies x the 2 variants that ran */
    hk_cmd_free(&r);
    free(csvp);
    free(out);
    free(ex);
    free(pl);
    free(m);
}

/* A metric without a name is refused with the line of the entry, and nothing leaks (the fuzzer
 * found its 'better' string lost on that path: the sanitizer build fails this on a leak). */
static void test_experiment_metric_without_name(void **state)
{
    fx *f = *state;
    char *ex = hk_path(f->dir, "noname.yaml");
    assert_int_equal(hk_write_file(ex, "hanimkit: 1\nexperiment: noname\npipeline: p.yaml\n"
                                       "bodies: {manifest: b.tsv}\nmetrics:\n"
                                       "  - test.read_tet.scale\n  - better: lower\n"),
                     0);
    char *out = hk_path(f->dir, "noname-out");
    hk_cmd_result r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "experiment", ex, "-o", out,
                                   NULL);
    HK_ASSERT_EXIT(r, 1);
    char want[4096];
    snprintf(want, sizeof want, "hanimkit: error: %s:7:5: a metric needs a 'name'\n", ex);
    assert_string_equal(r.err, want);
    hk_cmd_free(&r);
    free(out);
    free(ex);
}

/* The issue's own check: the six shared scans plus 20 synthetic bodies, -j 2; one body's worker
 * segfaults inside a plugin, another hangs; exactly those two are crashed and timeout. The
 * 45 s limit leaves room for a sanitizer build on a busy machine (20 s timed out good bodies). */
static void test_shared_and_synthetic_bodies(void **state)
{
    fx *f = *state;
    const char *data = hk_shared_data_dir();
    if (!data) {
        HK_SKIP_NO_SHARED();
    }
    static const char *const shared[] = {"avg_female", "avg_male", "heavy_male", "tall_thin_female",
                                         "short_muscular_male", "armsdown_female_ascii"};
    char *manifest = hk_xmanifest(data, shared);
    char *m = hk_path(f->dir, "bodies26.tsv");
    assert_int_equal(hk_write_file(m, manifest), 0);
    free(manifest);
    char *pl = hk_path(f->dir, "p26.yaml");
    char text[4096];
    snprintf(text, sizeof text,
             "hanimkit: 1\ninputs:\n  mesh: {}\n  landmarks: {}\noutputs:\n"
             "  mesh: prepared.ply\n  landmarks: landmarks.tsv\nstages:\n"
             "  - id: synth.body\n    unless: mesh\n    options: {target_triangles: 20000}\n"
             "  - id: read.ply\n    if: mesh\n    options: {path: \"${input.mesh}\"}\n"
             "  - id: read.lnd\n    if: landmarks\n    options: {path: \"${input.landmarks}\"}\n"
             "  - id: test.crash\n    options: {match: chosen}\n"
             "  - id: test.hang\n    options: {match: chosen}\n"
             "  - id: orient.landmarks\n  - id: clean.mesh\n"
             "  - id: write.ply\n    options: {path: \"${output.mesh}\"}\n"
             "  - id: write.landmarks\n    options: {path: \"${output.landmarks}\"}\n");
    assert_int_equal(hk_write_file(pl, text), 0);
    char *out = hk_path(f->dir, "run26");
    hk_cmd_result r = hk_run_hostv("--plugin-path", HK_FX_GOOD, "batch", pl, "--manifest", m,
                                   "-o", out, "-j", "2", "--timeout", "45", NULL);
    HK_ASSERT_EXIT(r, 1);
    hk_cmd_free(&r);
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); "
             "st={x[\"id\"]:x[\"status\"] for x in d[\"bodies\"]}; assert len(st)==26, len(st); "
             "bad={k:v for k,v in st.items() if v!=\"ok\"}; "
             "assert bad=={\"synth05\":\"crashed\",\"heavy_male\":\"timeout\"}, bad; "
             "print(\"ok\")' %s/summary.json",
             out);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    /* Every ok body's outputs are complete. */
    snprintf(cmd, sizeof cmd,
             "cd %s && n=0; for d in */; do d=${d%%/}; [ \"$d\" = synth05 ] || [ \"$d\" = heavy_male ] "
             "&& continue; [ -s $d/prepared.ply ] && [ -s $d/landmarks.tsv ] || exit 1; n=$((n+1)); "
             "done; [ $n -eq 24 ]",
             out);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    free(out);
    free(pl);
    free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_isolation_and_summary, setup, teardown),
        cmocka_unit_test_setup_teardown(test_resume_after_kill9, setup, teardown),
        cmocka_unit_test_setup_teardown(test_shards_and_report, setup, teardown),
        cmocka_unit_test_setup_teardown(test_exit0_and_stale_summary, setup, teardown),
        cmocka_unit_test_setup_teardown(test_bad_manifest, setup, teardown),
        cmocka_unit_test_setup_teardown(test_experiment, setup, teardown),
        cmocka_unit_test_setup_teardown(test_experiment_metric_without_name, setup, teardown),
        cmocka_unit_test_setup_teardown(test_shared_and_synthetic_bodies, setup, teardown),
    };
    return hk_test_result(cmocka_run_group_tests_name("batch", tests, NULL, NULL));
}
