/* Experiment results (hk_exp.h): per-variant summaries, paired comparisons over bodies, and
 * the files that show them: results.csv, results.md, results.json, plots, report.html. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hk_exp.h"
#include "hk_stats.h"

typedef struct summary {
    size_t n, missing;
    double median, q1, q3, min, max, mean;
    double worst;
    const char *worst_body;
    double spread; /* median over bodies of the repeats' max - min; NaN when none */
} summary;

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static summary summarise(const hk_exp_data *d, size_t m, size_t v, double *scratch)
{
    summary s = {0, 0, NAN, NAN, NAN, NAN, NAN, NAN, NAN, NULL, NAN};
    int better = d->metrics[m].better;
    double sum = 0;
    for (size_t b = 0; b < d->nb; b++) {
        double x = hk_exp_value(d, m, v, b);
        if (!isfinite(x)) {
            s.missing++;
            continue;
        }
        scratch[s.n++] = x;
        sum += x;
        /* the worst body by the metric's direction; undeclared: the largest */
        if (!s.worst_body || (better > 0 ? x < s.worst : x > s.worst)) {
            s.worst = x;
            s.worst_body = d->bodies[b];
        }
    }
    if (s.n) {
        qsort(scratch, s.n, sizeof *scratch, cmp_double);
        s.median = hk_quantile_sorted(scratch, s.n, 0.5);
        s.q1 = hk_quantile_sorted(scratch, s.n, 0.25);
        s.q3 = hk_quantile_sorted(scratch, s.n, 0.75);
        s.min = scratch[0];
        s.max = scratch[s.n - 1];
        s.mean = sum / (double)s.n;
    }
    size_t ns = 0;
    for (size_t b = 0; b < d->nb; b++) {
        double x = d->spread[(m * d->nv + v) * d->nb + b];
        if (isfinite(x))
            scratch[ns++] = x;
    }
    if (ns) {
        qsort(scratch, ns, sizeof *scratch, cmp_double);
        s.spread = hk_quantile_sorted(scratch, ns, 0.5);
    }
    return s;
}

hk_exp_pair *hk_exp_pairs(const hk_exp_data *d, size_t m, size_t *count)
{
    size_t cap = d->baseline >= 0 ? d->nv : d->nv * (d->nv - 1) / 2;
    hk_exp_pair *out = hk_xcalloc(cap + 1, sizeof *out);
    double *diff = hk_xcalloc(d->nb + 1, sizeof *diff);
    size_t n = 0;
    int better = d->metrics[m].better;
    for (size_t a = 0; a < d->nv; a++)
        for (size_t b = 0; b < d->nv; b++) {
            if (d->baseline >= 0 ? (b != (size_t)d->baseline || a == b) : b <= a)
                continue;
            /* every pair once: a before b in the variant order, or each against the baseline */
            hk_exp_pair *p = &out[n++];
            p->a = a;
            p->b = b;
            size_t k = 0;
            for (size_t bd = 0; bd < d->nb; bd++) {
                double x = hk_exp_value(d, m, a, bd), y = hk_exp_value(d, m, b, bd);
                if (!isfinite(x) || !isfinite(y))
                    continue;
                double dd = x - y;
                diff[k++] = dd;
                if (dd == 0)
                    p->ties++;
                else if ((better >= 0) == (dd > 0))
                    p->a_better++; /* (undeclared: counts a higher) */
                else
                    p->b_better++;
            }
            p->n = k;
            p->mean = p->lo = p->hi = p->p = NAN;
            if (!k)
                continue;
            double sum = 0;
            for (size_t i = 0; i < k; i++)
                sum += diff[i];
            p->mean = sum / (double)k;
            hk_bootstrap_mean_ci(diff, k, d->resamples, d->seed, d->level, &p->lo, &p->hi);
            hk_wilcoxon w;
            if (hk_wilcoxon_test(diff, k, &w) == 0) {
                p->p = w.p;
                p->exact = w.exact;
            }
        }
    free(diff);
    *count = n;
    return out;
}

static void num(hk_strbuf *b, double v)
{
    if (isfinite(v))
        hk_sb_printf(b, "%.4g", v);
    else
        hk_sb_add(b, "-");
}

static void csvnum(hk_strbuf *b, double v)
{
    if (isfinite(v))
        hk_sb_printf(b, "%.9g", v);
}

static void pval(hk_strbuf *b, double p)
{
    if (!isfinite(p))
        hk_sb_add(b, "-");
    else if (p < 0.001)
        hk_sb_printf(b, "%.1e", p);
    else
        hk_sb_printf(b, "%.3f", p);
}

static const char *dir_word(int better)
{
    return better > 0 ? "higher" : better < 0 ? "lower" : "undeclared";
}

/* The plot file stem of a metric: its name with anything but [A-Za-z0-9._-] as '_'. */
static char *plot_stem(const char *name)
{
    char *s = hk_strdup(name);
    for (char *p = s; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
              *p == '.' || *p == '_' || *p == '-'))
            *p = '_';
    return s;
}

/* Markdown and HTML share the table text; `html` switches the markup. */
typedef struct doc {
    hk_strbuf b;
    int html;
} doc;

static void cell_text(doc *o, const char *s)
{
    if (o->html)
        hk_sb_add_html(&o->b, s);
    else
        for (; *s; s++)
            hk_sb_add(&o->b, *s == '|' ? "\\|" : (char[2]){*s, 0});
}

static void row_begin(doc *o)
{
    hk_sb_add(&o->b, o->html ? "<tr>" : "|");
}

static void row_end(doc *o)
{
    hk_sb_add(&o->b, o->html ? "</tr>\n" : "\n");
}

static void cell(doc *o, const char *s)
{
    hk_sb_add(&o->b, o->html ? "<td>" : " ");
    cell_text(o, s);
    hk_sb_add(&o->b, o->html ? "</td>" : " |");
}

static void header(doc *o, const char *const *cols, size_t n)
{
    hk_sb_add(&o->b, o->html ? "<table>\n<tr>" : "|");
    for (size_t i = 0; i < n; i++) {
        hk_sb_add(&o->b, o->html ? "<th>" : " ");
        cell_text(o, cols[i]);
        hk_sb_add(&o->b, o->html ? "</th>" : " |");
    }
    hk_sb_add(&o->b, o->html ? "</tr>\n" : "\n|");
    for (size_t i = 0; !o->html && i < n; i++)
        hk_sb_add(&o->b, "---|");
    if (!o->html)
        hk_sb_add(&o->b, "\n");
}

static void table_end(doc *o)
{
    hk_sb_add(&o->b, o->html ? "</table>\n" : "\n");
}

static void heading(doc *o, int level, const char *text)
{
    if (o->html) {
        hk_sb_printf(&o->b, "<h%d>", level);
        hk_sb_add_html(&o->b, text);
        hk_sb_printf(&o->b, "</h%d>\n", level);
    } else {
        for (int i = 0; i < level; i++)
            hk_sb_add(&o->b, "#");
        hk_sb_printf(&o->b, " %s\n\n", text);
    }
}

static void para(doc *o, const char *text)
{
    if (o->html) {
        hk_sb_add(&o->b, "<p>");
        hk_sb_add_html(&o->b, text);
        hk_sb_add(&o->b, "</p>\n");
    } else {
        hk_sb_printf(&o->b, "%s\n\n", text);
    }
}

static char *fmtd(double v)
{
    hk_strbuf b = {0};
    hk_sb_add(&b, "");
    num(&b, v);
    return b.s;
}

/* Each body's preview.png per variant (a pipeline with render.preview writes one), linked by
 * path rather than inlined: a few hundred kB each would make the page as big as the runs. */
static char **find_previews(const hk_exp_data *d)
{
    char **rel = hk_xcalloc(d->nv * d->nb + 1, sizeof *rel);
    size_t found = 0;
    for (size_t b = 0; b < d->nb; b++)
        for (size_t v = 0; v < d->nv; v++) {
            /* with repeats the first repeat's folder, as for the quality metrics */
            const char *rep = d->repeats > 1 ? "/r1" : "";
            char *r = hk_sprintf("runs/%s/%s%s/preview.png", d->variants[v], d->bodies[b], rep);
            char *full = hk_sprintf("%s/%s", d->outdir, r);
            if (access(full, R_OK) == 0) {
                rel[b * d->nv + v] = r;
                found++;
            } else {
                free(r);
            }
            free(full);
        }
    if (!found) {
        free(rel);
        return NULL;
    }
    return rel;
}

static void free_previews(const hk_exp_data *d, char **rel)
{
    for (size_t i = 0; rel && i < d->nv * d->nb; i++)
        free(rel[i]);
    free(rel);
}

/* rel: find_previews' paths, [b * nv + v]; NULL when no run wrote one. */
static void write_previews(doc *o, const hk_exp_data *d, char *const *rel)
{
    if (!rel)
        return;
    heading(o, 2, "Previews");
    para(o, "Each body's preview.png per variant, from its run folder.");
    const char **cols = hk_xcalloc(d->nv + 2, sizeof *cols);
    cols[0] = "body";
    for (size_t v = 0; v < d->nv; v++)
        cols[v + 1] = d->variants[v];
    header(o, cols, d->nv + 1);
    free(cols);
    for (size_t b = 0; b < d->nb; b++) {
        row_begin(o);
        cell(o, d->bodies[b]);
        for (size_t v = 0; v < d->nv; v++) {
            const char *r = rel[b * d->nv + v];
            if (!r)
                cell(o, "-");
            else if (o->html) {
                hk_sb_add(&o->b, "<td><a href=\"");
                hk_sb_add_html(&o->b, r);
                hk_sb_add(&o->b, "\"><img class=\"preview\" loading=\"lazy\" src=\"");
                hk_sb_add_html(&o->b, r);
                hk_sb_add(&o->b, "\" alt=\"");
                hk_sb_add_html(&o->b, d->bodies[b]);
                hk_sb_add(&o->b, "\"></a></td>");
            } else {
                hk_sb_printf(&o->b, " ![%s](%s) |", d->bodies[b], r);
            }
        }
        row_end(o);
    }
    table_end(o);
}

/* The document body shared by results.md and report.html. svgs[m] / diffs[m]: the plots;
 * previews: find_previews' paths or NULL. */
static void write_doc(doc *o, const hk_exp_data *d, char *const *svgs, char *const *diffs,
                      char *const *previews)
{
    heading(o, 1, d->name);
    if (d->description)
        para(o, d->description);
    char *intro = hk_sprintf(
        "Pipeline %s; %zu bodies x %zu variants%s%zu repeat%s, run in a seeded random order "
        "(order.tsv). Times are each stage's own (ROLE.wall_s, ROLE.cpu_s; run.wall_s is the "
        "whole run); with repeats, a body's time is the median of its repeats and quality "
        "metrics are taken once. Comparisons are paired over the bodies where both variants "
        "gave a value: the mean difference with a %.0f %% percentile bootstrap interval "
        "(%zu resamples, seed %llu) and the two-sided Wilcoxon signed-rank p-value (exact "
        "without ties, else the normal approximation); with %zu bodies the smallest possible "
        "p-value is %.3g.",
        d->pipeline, d->nb, d->nv, " x ", d->repeats, d->repeats == 1 ? "" : "s", 100 * d->level,
        d->resamples, (unsigned long long)d->seed, d->nb, d->nb ? 2 * ldexp(1, -(int)d->nb) : 1);
    para(o, intro);
    free(intro);
    static const char *const vcols[] = {"variant", "changes", "bodies ok"};
    header(o, vcols, 3);
    for (size_t v = 0; v < d->nv; v++) {
        size_t ok = 0;
        for (size_t b = 0; b < d->nb; b++)
            ok += d->ok[v * d->nb + b];
        char *okt = hk_sprintf("%zu / %zu", ok, d->nb);
        char *name = (long)v == d->baseline ? hk_sprintf("%s (baseline)", d->variants[v])
                                            : hk_strdup(d->variants[v]);
        row_begin(o);
        cell(o, name);
        cell(o, d->variant_desc[v]);
        cell(o, okt);
        row_end(o);
        free(okt);
        free(name);
    }
    table_end(o);
    double *scratch = hk_xcalloc(d->nb + 1, sizeof *scratch);
    for (size_t m = 0; m < d->nm; m++) {
        const hk_exp_metric *met = &d->metrics[m];
        char *h = *met->unit ? hk_sprintf("%s (%s)", met->name, met->unit)
                             : hk_strdup(met->name);
        heading(o, 2, h);
        free(h);
        char *dtext = hk_sprintf("%s%s", met->better > 0   ? "Higher is better."
                                         : met->better < 0 ? "Lower is better."
                                                           : "Direction not declared: the "
                                                             "counts say which is higher.",
                                 met->is_time && d->repeats > 1
                                     ? " Each body's value is the median of its repeats; "
                                       "'repeat range' is the median over bodies of max - min."
                                     : "");
        para(o, dtext);
        free(dtext);
        int with_spread = met->is_time && d->repeats > 1;
        static const char *const scols[] = {"variant", "bodies", "median", "quartiles",
                                            "range", "mean", "worst body", "repeat range"};
        header(o, scols, with_spread ? 8 : 7);
        for (size_t v = 0; v < d->nv; v++) {
            summary s = summarise(d, m, v, scratch);
            char *nt = s.missing ? hk_sprintf("%zu (%zu missing)", s.n, s.missing)
                                 : hk_sprintf("%zu", s.n);
            char *med = fmtd(s.median), *q1 = fmtd(s.q1), *q3 = fmtd(s.q3), *mn = fmtd(s.min);
            char *mx = fmtd(s.max), *mean = fmtd(s.mean), *wv = fmtd(s.worst);
            char *quart = hk_sprintf("%s - %s", q1, q3), *range = hk_sprintf("%s - %s", mn, mx);
            char *worst = s.worst_body ? hk_sprintf("%s (%s)", s.worst_body, wv) : hk_strdup("-");
            char *spread = fmtd(s.spread);
            row_begin(o);
            cell(o, d->variants[v]);
            cell(o, nt);
            cell(o, med);
            cell(o, quart);
            cell(o, range);
            cell(o, mean);
            cell(o, worst);
            if (with_spread)
                cell(o, spread);
            row_end(o);
            free(nt);
            free(med);
            free(q1);
            free(q3);
            free(mn);
            free(mx);
            free(mean);
            free(wv);
            free(quart);
            free(range);
            free(worst);
            free(spread);
        }
        table_end(o);
        size_t np = 0;
        hk_exp_pair *pairs = hk_exp_pairs(d, m, &np);
        if (np) {
            char *ci = hk_sprintf("%.0f %% interval", 100 * d->level);
            const char *cols[] = {"A - B", "bodies", "mean difference", ci, "Wilcoxon p",
                                  met->better ? "A better" : "A higher",
                                  met->better ? "B better" : "B higher", "equal"};
            header(o, cols, 8);
            for (size_t i = 0; i < np; i++) {
                const hk_exp_pair *p = &pairs[i];
                char *name = hk_sprintf("%s - %s", d->variants[p->a], d->variants[p->b]);
                char *nt = hk_sprintf("%zu", p->n), *mean = fmtd(p->mean);
                char *lo = fmtd(p->lo), *hi = fmtd(p->hi);
                char *iv = hk_sprintf("[%s, %s]", lo, hi);
                hk_strbuf pv = {0};
                hk_sb_add(&pv, "");
                pval(&pv, p->p);
                if (isfinite(p->p))
                    hk_sb_add(&pv, p->exact ? " (exact)" : " (normal)");
                char *ab = hk_sprintf("%zu", p->a_better), *bb = hk_sprintf("%zu", p->b_better);
                char *eq = hk_sprintf("%zu", p->ties);
                row_begin(o);
                cell(o, name);
                cell(o, nt);
                cell(o, mean);
                cell(o, iv);
                cell(o, pv.s);
                cell(o, ab);
                cell(o, bb);
                cell(o, eq);
                row_end(o);
                free(name);
                free(nt);
                free(mean);
                free(lo);
                free(hi);
                free(iv);
                hk_sb_free(&pv);
                free(ab);
                free(bb);
                free(eq);
            }
            table_end(o);
            free(ci);
        }
        free(pairs);
        char *stem = plot_stem(met->name);
        if (o->html) {
            hk_sb_add(&o->b, "<div class=\"plots\">\n");
            if (svgs[m])
                hk_sb_add(&o->b, svgs[m]);
            if (diffs[m])
                hk_sb_add(&o->b, diffs[m]);
            hk_sb_add(&o->b, "</div>\n");
        } else {
            if (svgs[m])
                hk_sb_printf(&o->b, "![%s](plots/%s.png)\n\n", met->name, stem);
            if (diffs[m])
                hk_sb_printf(&o->b, "![%s, paired differences](plots/%s.diff.png)\n\n",
                             met->name, stem);
        }
        free(stem);
    }
    free(scratch);
    write_previews(o, d, previews);
}

static void write_json(hk_json *j, const hk_exp_data *d)
{
    hk_json_begin_object(j);
    hk_json_kv_string(j, "experiment", d->name);
    hk_json_kv_string(j, "description", d->description);
    hk_json_kv_string(j, "pipeline", d->pipeline);
    hk_json_kv_int(j, "repeats", (long long)d->repeats);
    hk_json_kv_int(j, "seed", (long long)d->seed);
    hk_json_kv_int(j, "bootstrap_resamples", (long long)d->resamples);
    hk_json_kv_number(j, "confidence_level", d->level);
    hk_json_kv_string(j, "baseline", d->baseline >= 0 ? d->variants[d->baseline] : NULL);
    hk_json_key(j, "bodies");
    hk_json_begin_array(j);
    for (size_t b = 0; b < d->nb; b++)
        hk_json_string(j, d->bodies[b]);
    hk_json_end_array(j);
    hk_json_key(j, "variants");
    hk_json_begin_array(j);
    for (size_t v = 0; v < d->nv; v++) {
        hk_json_begin_object(j);
        hk_json_kv_string(j, "name", d->variants[v]);
        hk_json_kv_string(j, "changes", d->variant_desc[v]);
        hk_json_key(j, "ok");
        hk_json_begin_array(j);
        for (size_t b = 0; b < d->nb; b++)
            hk_json_bool(j, d->ok[v * d->nb + b]);
        hk_json_end_array(j);
        hk_json_end_object(j);
    }
    hk_json_end_array(j);
    hk_json_key(j, "metrics");
    hk_json_begin_array(j);
    double *scratch = hk_xcalloc(d->nb + 1, sizeof *scratch);
    for (size_t m = 0; m < d->nm; m++) {
        const hk_exp_metric *met = &d->metrics[m];
        hk_json_begin_object(j);
        hk_json_kv_string(j, "name", met->name);
        hk_json_kv_string(j, "unit", met->unit);
        hk_json_kv_string(j, "better", dir_word(met->better));
        hk_json_kv_bool(j, "time", met->is_time);
        hk_json_key(j, "variants");
        hk_json_begin_array(j);
        for (size_t v = 0; v < d->nv; v++) {
            summary s = summarise(d, m, v, scratch);
            hk_json_begin_object(j);
            hk_json_kv_string(j, "variant", d->variants[v]);
            hk_json_key(j, "values");
            hk_json_begin_array(j);
            for (size_t b = 0; b < d->nb; b++)
                hk_json_number(j, hk_exp_value(d, m, v, b));
            hk_json_end_array(j);
            hk_json_kv_int(j, "n", (long long)s.n);
            hk_json_kv_number(j, "median", s.median);
            hk_json_kv_number(j, "q1", s.q1);
            hk_json_kv_number(j, "q3", s.q3);
            hk_json_kv_number(j, "min", s.min);
            hk_json_kv_number(j, "max", s.max);
            hk_json_kv_number(j, "mean", s.mean);
            hk_json_kv_string(j, "worst_body", s.worst_body);
            hk_json_kv_number(j, "repeat_range_median", s.spread);
            hk_json_end_object(j);
        }
        hk_json_end_array(j);
        size_t np = 0;
        hk_exp_pair *pairs = hk_exp_pairs(d, m, &np);
        hk_json_key(j, "comparisons");
        hk_json_begin_array(j);
        for (size_t i = 0; i < np; i++) {
            const hk_exp_pair *p = &pairs[i];
            hk_json_begin_object(j);
            hk_json_kv_string(j, "a", d->variants[p->a]);
            hk_json_kv_string(j, "b", d->variants[p->b]);
            hk_json_kv_int(j, "bodies", (long long)p->n);
            hk_json_kv_number(j, "mean_difference", p->mean);
            hk_json_kv_number(j, "ci_low", p->lo);
            hk_json_kv_number(j, "ci_high", p->hi);
            hk_json_kv_number(j, "wilcoxon_p", p->p);
            hk_json_kv_string(j, "wilcoxon_method", !isfinite(p->p) ? NULL
                                                    : p->exact      ? "exact"
                                                                    : "normal");
            hk_json_kv_int(j, met->better ? "a_better" : "a_higher", (long long)p->a_better);
            hk_json_kv_int(j, met->better ? "b_better" : "b_higher", (long long)p->b_better);
            hk_json_kv_int(j, "equal", (long long)p->ties);
            hk_json_end_object(j);
        }
        hk_json_end_array(j);
        free(pairs);
        hk_json_end_object(j);
    }
    free(scratch);
    hk_json_end_array(j);
    hk_json_end_object(j);
}

/* Renders the PNGs in a child process: fontconfig, under librsvg and pango, keeps caches it
 * never frees, which would read as leaks of this process under LeakSanitizer or valgrind; the
 * child ends with _exit. 0, or -1 (the child reported why). */
static int render_pngs(char *const *svgs, char *const *paths, size_t n)
{
    if (!n)
        return 0;
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        hk_diag(HK_LOG_ERROR, "cannot start the process that draws the PNG plots");
        return -1;
    }
    if (pid == 0) {
        int bad = 0;
        for (size_t i = 0; i < n; i++) {
            char *err = NULL;
            if (hk_exp_svg_to_png(svgs[i], paths[i], &err) != 0) {
                hk_diag(HK_LOG_ERROR, "%s: %s", paths[i], err);
                free(err);
                bad = 1;
            }
        }
        fflush(NULL);
        _exit(bad);
    }
    int st = 0;
    while (waitpid(pid, &st, 0) < 0)
        ;
    if (WIFEXITED(st) && WEXITSTATUS(st) == 0)
        return 0;
    if (!WIFEXITED(st))
        hk_diag(HK_LOG_ERROR, "the process drawing the PNG plots died (signal %d)",
                WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    else if (WEXITSTATUS(st) != 1) /* 1: it said why */
        hk_diag(HK_LOG_ERROR, "the process drawing the PNG plots exited with status %d",
                WEXITSTATUS(st));
    return -1;
}

static const char html_style[] =
    "<style>\n"
    "body{font-family:'DejaVu Sans',sans-serif;margin:24px auto;max-width:1100px;color:#222;"
    "line-height:1.4}\n"
    "h1{font-size:24px}h2{font-size:18px;margin-top:36px;border-top:1px solid #ccc;"
    "padding-top:14px}\n"
    "table{border-collapse:collapse;margin:10px 0;font-size:13px}\n"
    "th,td{border:1px solid #ccc;padding:3px 8px;text-align:left}th{background:#eef2f7}\n"
    "tr:nth-child(even) td{background:#fafbfd}\n"
    ".plots svg{display:block;margin:8px 0;max-width:100%;height:auto}\n"
    "img.preview{height:160px;width:auto;display:block}\n"
    "</style>\n";

int hk_exp_write_results(const hk_exp_data *d, int quiet)
{
    char *plotdir = hk_sprintf("%s/plots", d->outdir);
    int rc = 0;
    if (hk_mkdirs(plotdir) != 0) {
        hk_diag(HK_LOG_ERROR, "cannot create '%s'", plotdir);
        free(plotdir);
        return -1;
    }
    char **svgs = hk_xcalloc(d->nm + 1, sizeof *svgs);
    char **diffs = hk_xcalloc(d->nm + 1, sizeof *diffs);
    char **png_svg = hk_xcalloc(2 * d->nm + 1, sizeof *png_svg); /* borrowed */
    char **png_path = hk_xcalloc(2 * d->nm + 1, sizeof *png_path);
    size_t npng = 0;
    for (size_t m = 0; m < d->nm && !rc; m++) {
        size_t np = 0;
        hk_exp_pair *pairs = hk_exp_pairs(d, m, &np);
        svgs[m] = hk_exp_svg_strip(d, m);
        diffs[m] = hk_exp_svg_diff(d, m, pairs, np);
        free(pairs);
        char *stem = plot_stem(d->metrics[m].name);
        for (int k = 0; k < 2 && !rc; k++) {
            const char *svg = k ? diffs[m] : svgs[m];
            if (!svg)
                continue;
            char *sp = hk_sprintf("%s/%s%s.svg", plotdir, stem, k ? ".diff" : "");
            if (hk_write_file_atomic(sp, svg, strlen(svg)) != 0) {
                hk_diag(HK_LOG_ERROR, "cannot write '%s'", sp);
                rc = -1;
            }
            png_svg[npng] = k ? diffs[m] : svgs[m];
            png_path[npng++] = hk_sprintf("%s/%s%s.png", plotdir, stem, k ? ".diff" : "");
            free(sp);
        }
        free(stem);
    }
    if (!rc && render_pngs(png_svg, png_path, npng) != 0)
        rc = -1;
    for (size_t i = 0; i < npng; i++)
        free(png_path[i]);
    free(png_path);
    free(png_svg);
    /* results.csv: one row per variant and metric */
    hk_strbuf csv = {0};
    hk_sb_add(&csv, "variant,metric,unit,better,bodies_ok,bodies,median,q1,q3,min,max,mean,"
                    "worst,worst_body,repeat_range_median\n");
    double *scratch = hk_xcalloc(d->nb + 1, sizeof *scratch);
    for (size_t m = 0; m < d->nm; m++)
        for (size_t v = 0; v < d->nv; v++) {
            summary s = summarise(d, m, v, scratch);
            hk_sb_printf(&csv, "%s,%s,%s,%s,%zu,%zu,", d->variants[v], d->metrics[m].name,
                         d->metrics[m].unit, dir_word(d->metrics[m].better), s.n, d->nb);
            double vals[] = {s.median, s.q1, s.q3, s.min, s.max, s.mean, s.worst};
            for (size_t k = 0; k < sizeof vals / sizeof *vals; k++) {
                csvnum(&csv, vals[k]);
                hk_sb_add(&csv, ",");
            }
            hk_sb_printf(&csv, "%s,", s.worst_body ? s.worst_body : "");
            csvnum(&csv, s.spread);
            hk_sb_add(&csv, "\n");
        }
    free(scratch);
    doc md = {{0}, 0}, html = {{0}, 1};
    char **previews = find_previews(d);
    write_doc(&md, d, svgs, diffs, previews);
    hk_sb_add(&html.b, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                       "<title>");
    hk_sb_add_html(&html.b, d->name);
    hk_sb_add(&html.b, "</title>\n");
    hk_sb_add(&html.b, html_style);
    hk_sb_add(&html.b, "</head>\n<body>\n");
    write_doc(&html, d, svgs, diffs, previews);
    free_previews(d, previews);
    hk_sb_add(&html.b, "</body>\n</html>\n");
    hk_json j = {0};
    j.pretty = 1;
    write_json(&j, d);
    hk_sb_add(&j.out, "\n");
    const char *names[] = {"results.csv", "results.md", "results.json", "report.html"};
    hk_strbuf *bufs[] = {&csv, &md.b, &j.out, &html.b};
    for (size_t k = 0; k < 4 && !rc; k++) {
        char *p = hk_sprintf("%s/%s", d->outdir, names[k]);
        if (hk_write_file_atomic(p, bufs[k]->s, bufs[k]->len) != 0) {
            hk_diag(HK_LOG_ERROR, "cannot write '%s'", p);
            rc = -1;
        }
        free(p);
    }
    if (!rc && !quiet)
        hk_diag(HK_LOG_INFO, "results: %s/results.md (.csv, .json), %s/report.html, plots in %s/",
                d->outdir, d->outdir, plotdir);
    for (size_t k = 0; k < 4; k++)
        hk_sb_free(bufs[k]);
    for (size_t m = 0; m < d->nm; m++) {
        free(svgs[m]);
        free(diffs[m]);
    }
    free(svgs);
    free(diffs);
    free(plotdir);
    return rc;
}
