/* hanimkit experiment and run --stage through the real binary: metrics named by role across
 * swapped stages, directions from the stages' declarations (ABI 1.2), unknown metrics refused
 * with file:line:column before anything runs, the interleaved run order, the paired statistics
 * against values computed independently (stats_oracle.py: scipy and a bootstrap written from
 * its definition), PNG plots and a self-contained report.html, a 1.1 plugin in a 1.2 host, and
 * the shipped experiments on a fresh clone beside ../shared. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "hk_jsonp.h"
#include "hk_testutil.h"

#define PLUGINS HK_EXP_FX ":" HK_EXP_ABI11

typedef struct fx {
    char *dir;
} fx;

static int setup(void **state)
{
    fx *f = calloc(1, sizeof *f);
    f->dir = hk_tmpdir("experiment");
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fx *f = *state;
    hk_tmpdir_remove(f->dir);
    free(f);
    return 0;
}

static char *write_in(const fx *f, const char *name, const char *text)
{
    char *p = hk_path(f->dir, name);
    assert_int_equal(hk_write_file(p, text), 0);
    return p;
}

static const char pipeline_text[] =
    "hanimkit: 1\nname: fixture\nstages:\n"
    "  - id: expt.body\n"
    "  - id: expt.fill_a\n    options: {level: 3}\n"
    "  - id: expt.quiet\n";

static const char manifest_text[] = "id\texpt.body.seed\n"
                                    "s1\t1\ns2\t2\ns3\t3\ns4\t4\ns5\t5\ns6\t6\n";

/* The experiment's results.json, parsed. */
static hk_jv *results(const char *out)
{
    char *p = hk_path(out, "results.json");
    char *text = hk_read_file(p, NULL);
    assert_non_null(text);
    hk_jv *j = hk_jv_parse(text, NULL);
    assert_non_null(j);
    free(text);
    free(p);
    return j;
}

static const hk_jv *metric(const hk_jv *j, const char *name)
{
    const hk_jv *ms = hk_jv_get(j, "metrics");
    for (size_t i = 0; ms && i < ms->count; i++) {
        const char *n = hk_jv_str(hk_jv_get(ms->items[i], "name"));
        if (n && !strcmp(n, name))
            return ms->items[i];
    }
    print_error("no metric '%s' in results.json\n", name);
    fail();
    return NULL;
}

static void test_roles_order_statistics(void **state)
{
    fx *f = *state;
    free(write_in(f, "pipeline.yaml", pipeline_text));
    free(write_in(f, "bodies.tsv", manifest_text));
    char *ex = write_in(f, "exp.yaml",
                        "hanimkit: 1\nexperiment: fixture\npipeline: pipeline.yaml\n"
                        "bodies: {manifest: bodies.tsv}\n"
                        "variants:\n  - name: a\n  - name: b\n"
                        "    stages: {holefill: expt.fill_b}\n"
                        "repeats: 2\nseed: 3\n"
                        "metrics:\n  - holefill.error_mm\n"
                        "  - expt.fill_a.closed\n" /* by the base stage's id: the same role */
                        "  - holefill.patch1_faces\n  - holefill.wall_s\n");
    char *out = hk_path(f->dir, "out");
    hk_cmd_result r =
        hk_run_hostv("--plugin-path", PLUGINS, "experiment", ex, "-o", out, "-j", "2", NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "2 variants x 6 bodies x 2 repeats = 24 runs, in a random order "
                              "(seed 3, order.tsv)");
    hk_cmd_free(&r);

    hk_jv *j = results(out);
    /* Role names whatever stage fills the role; directions from the declarations. */
    const hk_jv *err = metric(j, "holefill.error_mm");
    assert_string_equal(hk_jv_str(hk_jv_get(err, "better")), "lower");
    assert_string_equal(hk_jv_str(hk_jv_get(err, "unit")), "mm");
    assert_string_equal(hk_jv_str(hk_jv_get(metric(j, "holefill.closed"), "better")), "higher");
    assert_string_equal(hk_jv_str(hk_jv_get(metric(j, "holefill.patch1_faces"), "better")),
                        "undeclared");
    assert_string_equal(hk_jv_str(hk_jv_get(metric(j, "holefill.wall_s"), "better")), "lower");
    /* Values: a's error is the seed, b's the seed plus the fixture's offsets. */
    const hk_jv *vars = hk_jv_get(err, "variants");
    assert_int_equal(vars->count, 2);
    const hk_jv *va = hk_jv_get(vars->items[0], "values");
    const hk_jv *vb = hk_jv_get(vars->items[1], "values");
    static const double d[6] = {0.25, -0.125, 0.5, 0.75, 0.0625, 0.375};
    for (int b = 0; b < 6; b++) {
        assert_true(hk_jv_num(va->items[b], NAN) == b + 1);
        assert_true(hk_jv_num(vb->items[b], NAN) == b + 1 + d[b]);
    }
    /* b - a against the baseline a: Wilcoxon W- = 2 of n = 6 untied, exact p = 2 * 3/64;
     * mean 1.8125 / 6; the bootstrap interval as stats_oracle.py computes it (seed 3, 10000
     * resamples, 95 %): 0.072916666666666671, 0.53125. */
    const hk_jv *cmp = hk_jv_get(err, "comparisons");
    assert_int_equal(cmp->count, 1);
    const hk_jv *c = cmp->items[0];
    assert_string_equal(hk_jv_str(hk_jv_get(c, "a")), "b");
    assert_string_equal(hk_jv_str(hk_jv_get(c, "b")), "a");
    assert_true(hk_jv_num(hk_jv_get(c, "bodies"), 0) == 6);
    assert_true(fabs(hk_jv_num(hk_jv_get(c, "mean_difference"), NAN) - 1.8125 / 6) < 1e-12);
    assert_true(fabs(hk_jv_num(hk_jv_get(c, "wilcoxon_p"), NAN) - 0.09375) < 1e-12);
    assert_string_equal(hk_jv_str(hk_jv_get(c, "wilcoxon_method")), "exact");
    assert_true(fabs(hk_jv_num(hk_jv_get(c, "ci_low"), NAN) - 0.072916666666666671) < 1e-12);
    assert_true(fabs(hk_jv_num(hk_jv_get(c, "ci_high"), NAN) - 0.53125) < 1e-12);
    /* lower is better: b is better on the one body where it is lower */
    assert_true(hk_jv_num(hk_jv_get(c, "a_better"), -1) == 1);
    assert_true(hk_jv_num(hk_jv_get(c, "b_better"), -1) == 5);
    /* higher is better for closed: b is 0 on s2, so a (the baseline) is better there */
    c = hk_jv_get(metric(j, "holefill.closed"), "comparisons")->items[0];
    assert_true(hk_jv_num(hk_jv_get(c, "a_better"), -1) == 0);
    assert_true(hk_jv_num(hk_jv_get(c, "b_better"), -1) == 1);
    assert_true(hk_jv_num(hk_jv_get(c, "equal"), -1) == 5);
    hk_jv_free(j);

    /* The swapped stage runs under the role's label; the option it lacks is dropped. */
    char *vp = hk_path(out, "variants/b.yaml");
    char *text = hk_read_file(vp, NULL);
    assert_non_null(text);
    HK_ASSERT_CONTAINS(text, "  - id: \"expt.fill_b\"\n    label: \"holefill\"\n  - id:");
    assert_null(strstr(text, "level"));
    free(text);
    free(vp);
    char *rp = hk_path(out, "runs/b/s3/r2/.hanimkit/report.json");
    text = hk_read_file(rp, NULL);
    assert_non_null(text);
    assert_true(hk_report_metric(text, "holefill.error_mm") == 3.5);
    free(text);
    free(rp);

    /* The order: each repeat a permutation of all 12 variant x body runs, repeat 1 first, and
     * not variant after variant. */
    char *op = hk_path(out, "order.tsv");
    text = hk_read_file(op, NULL);
    assert_non_null(text);
    char *line = strtok(text, "\n");
    assert_string_equal(line, "position\trepeat\tvariant\tbody\trun");
    int seen[2][2][7] = {{{0}}};
    char first_half[7] = {0};
    for (int k = 1; k <= 24; k++) {
        line = strtok(NULL, "\n");
        assert_non_null(line);
        int pos = 0, rep = 0, body = 0;
        char var[8], run[64];
        assert_int_equal(sscanf(line, "%d\t%d\t%7s\ts%d\t%63s", &pos, &rep, var, &body, run), 5);
        assert_int_equal(pos, k);
        assert_int_equal(rep, k <= 12 ? 1 : 2);
        assert_true(body >= 1 && body <= 6 && (var[0] == 'a' || var[0] == 'b') && !var[1]);
        seen[rep - 1][var[0] - 'a'][body]++;
        if (k <= 6)
            first_half[k - 1] = var[0];
        char want[64];
        snprintf(want, sizeof want, "runs/%s/s%d/r%d", var, body, rep);
        assert_string_equal(run, want);
    }
    assert_null(strtok(NULL, "\n"));
    for (int rp2 = 0; rp2 < 2; rp2++)
        for (int v = 0; v < 2; v++)
            for (int b = 1; b <= 6; b++)
                assert_int_equal(seen[rp2][v][b], 1);
    assert_true(strcmp(first_half, "aaaaaa") && strcmp(first_half, "bbbbbb"));
    free(text);

    /* Plots: PNG files (signature and a real size), and one self-contained page. */
    static const char *const pngs[] = {"plots/holefill.error_mm.png",
                                       "plots/holefill.error_mm.diff.png"};
    for (size_t i = 0; i < 2; i++) {
        char *pp = hk_path(out, pngs[i]);
        size_t n = 0;
        char *png = hk_read_file(pp, &n);
        assert_non_null(png);
        assert_true(n > 2000 && !memcmp(png, "\x89PNG\r\n\x1a\n", 8));
        /* IHDR width, big-endian: the SVG is drawn at 2x */
        const unsigned char *u = (const unsigned char *)png;
        unsigned w = (unsigned)u[16] << 24 | (unsigned)u[17] << 16 | (unsigned)u[18] << 8 | u[19];
        assert_true(w >= 1000 && w <= 2000);
        free(png);
        free(pp);
    }
    char *hp = hk_path(out, "report.html");
    text = hk_read_file(hp, NULL);
    assert_non_null(text);
    HK_ASSERT_CONTAINS(text, "<h2>holefill.error_mm (mm)</h2>");
    HK_ASSERT_CONTAINS(text, "<td>b - a</td><td>6</td>");
    HK_ASSERT_CONTAINS(text, "<td>0.094 (exact)</td>");
    /* 4 metrics x (strip + difference plot) inline, nothing loaded from elsewhere */
    size_t svgs = 0;
    for (const char *p = text; (p = strstr(p, "<svg ")); p++)
        svgs++;
    assert_int_equal(svgs, 8);
    assert_null(strstr(text, "src="));
    assert_null(strstr(text, "<link"));
    free(text);
    free(hp);
    char *mdp = hk_path(out, "results.md");
    text = hk_read_file(mdp, NULL);
    assert_non_null(text);
    HK_ASSERT_CONTAINS(text,
                       "| b - a | 6 | 0.3021 | [0.07292, 0.5312] | 0.094 (exact) | 1 | 5 | 0 |");
    HK_ASSERT_CONTAINS(text, "| a (baseline) | the base pipeline | 6 / 6 |");
    HK_ASSERT_CONTAINS(text, "| b | holefill=expt.fill_b | 6 / 6 |");
    free(text);
    free(mdp);

    /* hanimkit report on the experiment's batch: the per-metric summary from each run's own
     * record, over the 24 runs (a: 1..6, b: 1.25 1.875 3.5 4.75 5.0625 6.375, twice each). */
    char *merged = hk_path(f->dir, "merged");
    r = hk_run_hostv("report", out, "-o", merged, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.out, "metrics over the 24 ok bodies (24 from their own report.json");
    char want[256];
    snprintf(want, sizeof want, "%-48s %7d %12s %12s %12s %8d\n", "holefill.error_mm", 24,
             "3.75", "1", "6.375", 0);
    HK_ASSERT_CONTAINS(r.out, want);
    hk_cmd_free(&r);
    char *mcsv = hk_path(merged, "metrics.csv");
    text = hk_read_file(mcsv, NULL);
    assert_non_null(text);
    HK_ASSERT_CONTAINS(text, "\nholefill.error_mm,24,3.75,1,6.375,0\n");
    free(text);
    free(mcsv);
    free(merged);

    /* Same seed, same order; --set by a stage's id reaches the role-labelled variants (the
     * manifest's per-body seeds still win). */
    char *out2 = hk_path(f->dir, "out2");
    r = hk_run_hostv("--plugin-path", PLUGINS, "experiment", ex, "-o", out2, "-j", "2", "-q",
                     "--set", "expt.body.seed=9", NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *op2 = hk_path(out2, "order.tsv");
    char *o1 = hk_read_file(op, NULL), *o2 = hk_read_file(op2, NULL);
    assert_non_null(o1);
    assert_non_null(o2);
    assert_string_equal(o1, o2);
    free(o1);
    free(o2);
    free(op2);
    free(out2);
    free(op);
    free(out);
    free(ex);
}

/* Misspelt metrics and roles are refused before any body runs, naming file:line:column. */
/* report.html shows each body's preview.png per variant (render.preview, the real plugin). */
static void test_report_previews(void **state)
{
    fx *f = *state;
    free(write_in(f, "pipeline.yaml",
                  "hanimkit: 1\nname: fixture\nstages:\n"
                  "  - id: expt.body\n"
                  "  - id: expt.fill_a\n"
                  "  - id: render.preview\n"
                  "    options: {width: 96, height: 64, landmarks: false, skeleton: false}\n"));
    free(write_in(f, "bodies.tsv", "id\texpt.body.seed\ns1\t1\ns2\t2\n"));
    char *ex = write_in(f, "exp.yaml",
                        "hanimkit: 1\nexperiment: previews\npipeline: pipeline.yaml\n"
                        "bodies: {manifest: bodies.tsv}\n"
                        "variants:\n  - name: a\n  - name: b\n"
                        "    stages: {holefill: expt.fill_b}\n"
                        "metrics:\n  - holefill.error_mm\n");
    char *out = hk_path(f->dir, "out");
    hk_cmd_result r =
        hk_run_hostv("--plugin-path", PLUGINS, "experiment", ex, "-o", out, "-j", "2", NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *hp = hk_path(out, "report.html");
    char *text = hk_read_file(hp, NULL);
    assert_non_null(text);
    HK_ASSERT_CONTAINS(text, "<h2>Previews</h2>");
    static const char *const runs[] = {"runs/a/s1", "runs/b/s1", "runs/a/s2", "runs/b/s2"};
    const char *at = text;
    for (size_t i = 0; i < 4; i++) {
        char want[160];
        snprintf(want, sizeof want, "<img class=\"preview\" loading=\"lazy\" src=\"%s/preview.png\"",
                 runs[i]);
        const char *p = strstr(at, want);
        if (!p) {
            print_error("report.html lacks %s (or has it out of body/variant order)\n", want);
            fail();
        }
        at = p + 1;
        /* the link points at a real PNG of the requested size */
        char *rd = hk_path(out, runs[i]);
        char *pp = hk_path(rd, "preview.png");
        free(rd);
        size_t n = 0;
        char *png = hk_read_file(pp, &n);
        assert_non_null(png);
        assert_true(n > 24 && !memcmp(png, "\x89PNG\r\n\x1a\n", 8));
        const unsigned char *u = (const unsigned char *)png;
        assert_int_equal((unsigned)u[16] << 24 | (unsigned)u[17] << 16 | (unsigned)u[18] << 8 | u[19],
                         96);
        free(png);
        free(pp);
    }
    free(text);
    free(hp);
    free(out);
    free(ex);
}

static void test_unknown_metric(void **state)
{
    fx *f = *state;
    free(write_in(f, "pipeline.yaml", pipeline_text));
    free(write_in(f, "bodies.tsv", manifest_text));
    char *out = hk_path(f->dir, "out");
    char *ex = write_in(f, "bad.yaml",
                        "hanimkit: 1\npipeline: pipeline.yaml\nbodies: {manifest: bodies.tsv}\n"
                        "variants:\n  holefill: [expt.fill_a, expt.fill_b]\n"
                        "metrics:\n  - holefill.error_mm\n  - holefill.eror_mm\n");
    hk_cmd_result r = hk_run_hostv("--plugin-path", PLUGINS, "experiment", ex, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    char want[2048];
    snprintf(want, sizeof want,
             "hanimkit: error: %s:8:5: unknown metric 'holefill.eror_mm': no variant's stage in "
             "the role 'holefill' (expt.fill_a, expt.fill_b) reports 'eror_mm'; they declare "
             "error_mm, closed, patch*_faces, and every stage has wall_s and cpu_s; did you mean "
             "'holefill.error_mm'?\n",
             ex);
    assert_string_equal(r.err, want);
    hk_cmd_free(&r);
    char *runs = hk_path(out, "runs");
    assert_false(hk_file_exists(runs));
    free(ex);
    /* A role no stage fills */
    ex = write_in(f, "bad2.yaml",
                  "hanimkit: 1\npipeline: pipeline.yaml\nbodies: {manifest: bodies.tsv}\n"
                  "metrics:\n  - {name: holefil.error_mm, better: lower}\n");
    r = hk_run_hostv("--plugin-path", PLUGINS, "experiment", ex, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    snprintf(want, sizeof want,
             "hanimkit: error: %s:5:12: unknown metric 'holefil.error_mm': it names no stage of "
             "'%s/pipeline.yaml' (roles: source, holefill, metrics; metrics are ROLE.metric, or "
             "run.wall_s and run.peak_rss_kb); did you mean 'holefill.error_mm'?\n",
             ex, f->dir);
    assert_string_equal(r.err, want);
    hk_cmd_free(&r);
    assert_false(hk_file_exists(runs));
    free(ex);
    /* A stage that declares nothing (expt.quiet, or a 1.1 plugin) cannot be checked: its
     * metrics are accepted, and wall_s / cpu_s always are. */
    ex = write_in(f, "ok.yaml",
                  "hanimkit: 1\npipeline: pipeline.yaml\ndata: .\n"
                  "bodies: {manifest: \"${data}/bodies.tsv\"}\n"
                  "variants:\n  holefill: [expt.fill_a, abi11.fill]\n"
                  "metrics:\n  - metrics.anything\n  - holefill.error_mm\n  - holefill.cpu_s\n");
    /* from the experiment's folder, by relative paths: ${data} is relative to the file */
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "cd '%s' && HANIMKIT_PLUGIN_PATH= '%s' --plugin-path '%s' experiment ok.yaml -o out "
             "-q",
             f->dir, HK_TEST_HOST, PLUGINS);
    r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    hk_jv *j = results(out);
    /* the 1.1 stage's values, by the same role name: seed + 2 */
    const hk_jv *vars = hk_jv_get(metric(j, "holefill.error_mm"), "variants");
    assert_string_equal(hk_jv_str(hk_jv_get(vars->items[1], "variant")), "fill");
    assert_true(hk_jv_num(hk_jv_get(vars->items[1], "values")->items[3], NAN) == 6);
    vars = hk_jv_get(metric(j, "metrics.anything"), "variants");
    assert_true(hk_jv_num(hk_jv_get(vars->items[0], "values")->items[0], NAN) == 1);
    hk_jv_free(j);
    free(ex);
    free(runs);
    free(out);
}

/* run --stage swaps the stage filling a role; its metrics carry the role's name. */
static void test_run_stage(void **state)
{
    fx *f = *state;
    char *pl = write_in(f, "pipeline.yaml", pipeline_text);
    char *rep = hk_path(f->dir, "r.json");
    char *out = hk_path(f->dir, "o");
    hk_cmd_result r = hk_run_hostv("--plugin-path", PLUGINS, "run", pl, "-o", out, "--stage",
                                   "holefill=expt.fill_b", "--set", "expt.body.seed=2", "--report",
                                   rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "--stage holefill=expt.fill_b: dropped the options level that "
                              "expt.fill_b does not declare");
    hk_cmd_free(&r);
    char *text = hk_read_file(rep, NULL);
    assert_non_null(text);
    assert_true(hk_report_metric(text, "holefill.error_mm") == 1.875);
    free(text);
    /* A 1.1 plugin's stage in the same role: loaded and run by this 1.2 host. */
    r = hk_run_hostv("--plugin-path", PLUGINS, "run", pl, "-o", out, "--stage",
                     "expt.fill_a=abi11.fill", "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    text = hk_read_file(rep, NULL);
    assert_true(hk_report_metric(text, "holefill.error_mm") == 3);
    assert_true(hk_report_metric(text, "holefill.plugin_abi_minor") == 1);
    assert_true(hk_report_metric(text, "holefill.host_abi_minor") == 2);
    free(text);
    char want[1024];
    r = hk_run_hostv("--plugin-path", PLUGINS, "run", pl, "-o", out, "--stage",
                     "holefil=expt.fill_b", NULL);
    HK_ASSERT_EXIT(r, 1);
    snprintf(want, sizeof want,
             "hanimkit: error: --stage holefil=expt.fill_b: %s: no stage fills the role "
             "'holefil'; did you mean 'holefill'? (roles: source, holefill, metrics)\n",
             pl);
    assert_string_equal(r.err, want);
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", PLUGINS, "run", pl, "-o", out, "--stage",
                     "holefill=expt.fil_b", NULL);
    HK_ASSERT_EXIT(r, 1);
    assert_string_equal(r.err, "hanimkit: error: --stage holefill=expt.fil_b: unknown stage "
                               "'expt.fil_b'; did you mean 'expt.fill_b'? (hanimkit plugins "
                               "lists them)\n");
    hk_cmd_free(&r);
    r = hk_run_hostv("--plugin-path", PLUGINS, "run", pl, "--stage", "holefill", NULL);
    HK_ASSERT_EXIT(r, 2);
    HK_ASSERT_CONTAINS(r.err, "--stage expects ROLE=STAGE_ID, got 'holefill'");
    hk_cmd_free(&r);
    free(out);
    free(rep);
    free(pl);
}

/* The shipped experiments on a fresh clone (only experiments/ and pipelines/ copied) beside a
 * ../shared: each runs with --data pointing at two of the shared bodies, and
 * debris-threshold.yaml also with its own default, ../../shared/data, on all six. */
static void test_shipped_experiments(void **state)
{
    fx *f = *state;
    const char *data = hk_shared_data_dir();
    if (!data) {
        HK_SKIP_NO_SHARED();
    }
    char cmd[8192];
    snprintf(cmd, sizeof cmd,
             "set -e; cd '%s'; mkdir -p clone/hanimkit two/bodies; "
             "cp -r '%s/experiments' '%s/pipelines' clone/hanimkit/; "
             "mkdir clone/shared; ln -s '%s' clone/shared/data; "
             "ln -s '%s/bodies/avg_female' '%s/bodies/avg_male' two/bodies/; "
             "cd clone/hanimkit/experiments && ls *.yaml",
             f->dir, HK_TEST_SOURCE_DIR, HK_TEST_SOURCE_DIR, data, data, data);
    hk_cmd_result r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    char *names = strdup(r.out);
    hk_cmd_free(&r);
    char *two = hk_path(f->dir, "two");
    size_t count = 0;
    for (char *n = strtok(names, "\n"); n; n = strtok(NULL, "\n")) {
        char rel[256], outn[256];
        snprintf(rel, sizeof rel, "clone/hanimkit/experiments/%s", n);
        snprintf(outn, sizeof outn, "out-%s", n);
        char *ex = hk_path(f->dir, rel), *out = hk_path(f->dir, outn);
        r = hk_run_hostv("experiment", ex, "--data", two, "-o", out, "-j", "2", "-q", NULL);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
        hk_jv *j = results(out);
        const hk_jv *bodies = hk_jv_get(j, "bodies");
        assert_int_equal(bodies->count, 2);
        /* every run ok; every chosen metric measured (some only for some variants: rigid
         * weights have no local volume) */
        const hk_jv *vars = hk_jv_get(j, "variants");
        for (size_t v = 0; v < vars->count; v++) {
            const hk_jv *ok = hk_jv_get(vars->items[v], "ok");
            for (size_t b = 0; b < ok->count; b++)
                assert_true(ok->items[b]->type == HK_JV_BOOL && ok->items[b]->num != 0);
        }
        if (!strcmp(n, "holefill.yaml")) {
            /* fill.yaml writes preview.png: report.html shows each body's per variant (the
             * first of the 3 repeats) */
            char *hp = hk_path(out, "report.html");
            char *text = hk_read_file(hp, NULL);
            assert_non_null(text);
            static const char *const runs[] = {
                "runs/liepa/avg_female/r1", "runs/volumetric/avg_female/r1",
                "runs/liepa/avg_male/r1", "runs/volumetric/avg_male/r1"};
            for (size_t i = 0; i < 4; i++) {
                char want[160];
                snprintf(want, sizeof want, "<img class=\"preview\" loading=\"lazy\" "
                                            "src=\"%s/preview.png\"", runs[i]);
                HK_ASSERT_CONTAINS(text, want);
                char *rd = hk_path(out, runs[i]), *pp = hk_path(rd, "preview.png");
                assert_true(hk_file_exists(pp));
                free(rd);
                free(pp);
            }
            free(text);
            free(hp);
        }
        const hk_jv *ms = hk_jv_get(j, "metrics");
        assert_true(ms->count > 0);
        for (size_t m = 0; m < ms->count; m++) {
            const hk_jv *vs = hk_jv_get(ms->items[m], "variants");
            size_t measured = 0;
            for (size_t v = 0; v < vs->count; v++) {
                const hk_jv *vals = hk_jv_get(vs->items[v], "values");
                for (size_t b = 0; b < vals->count; b++)
                    measured += vals->items[b]->type == HK_JV_NUMBER;
            }
            if (!measured) {
                print_error("%s: no run measured %s\n", n,
                            hk_jv_str(hk_jv_get(ms->items[m], "name")));
                fail();
            }
        }
        hk_jv_free(j);
        count++;
        free(ex);
        free(out);
    }
    assert_true(count >= 3);
    free(names);
    free(two);
    char *ex = hk_path(f->dir, "clone/hanimkit/experiments/debris-threshold.yaml");
    char *out = hk_path(f->dir, "out-default");
    r = hk_run_hostv("experiment", ex, "-o", out, "-j", "2", "-q", NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    hk_jv *j = results(out);
    assert_int_equal(hk_jv_get(j, "bodies")->count, 6);
    hk_jv_free(j);
    free(ex);
    free(out);
}

/* `test_exp_cli` runs the fixture tests; `test_exp_cli shipped` (ctest test_exp_shipped,
 * label shared) the shipped experiments on the shared bodies. */
int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_roles_order_statistics, setup, teardown),
        cmocka_unit_test_setup_teardown(test_report_previews, setup, teardown),
        cmocka_unit_test_setup_teardown(test_unknown_metric, setup, teardown),
        cmocka_unit_test_setup_teardown(test_run_stage, setup, teardown),
    };
    const struct CMUnitTest shipped[] = {
        cmocka_unit_test_setup_teardown(test_shipped_experiments, setup, teardown),
    };
    if (argc > 1 && !strcmp(argv[1], "shipped"))
        return hk_test_result(cmocka_run_group_tests(shipped, NULL, NULL));
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
