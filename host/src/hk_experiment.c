/* hanimkit experiment: a base pipeline, variant axes and bodies, run as one batch, then a
 * results table (CSV, Markdown) and SVG plots of every variant's metrics. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_batch.h"
#include "hk_experiment.h"
#include "hk_yaml.h"

typedef struct axis {
    char *key;     /* "label.option" (an option sweep) or "label" (a stage swap) */
    int is_stage;  /* values are stage ids */
    size_t stage;  /* index in the base pipeline (stage axes) */
    char **values;
    size_t value_count;
} axis;

typedef struct metric_spec {
    char *name;
    int higher_better;
} metric_spec;

typedef struct experiment {
    char *path, *dir;
    char *name, *description;
    char *pipeline; /* resolved path */
    char *manifest, *glob;
    long synthetic, first_seed;
    axis *axes;
    size_t axis_count;
    metric_spec *metrics;
    size_t metric_count;
} experiment;

static void free_experiment(experiment *e)
{
    free(e->path);
    free(e->dir);
    free(e->name);
    free(e->description);
    free(e->pipeline);
    free(e->manifest);
    free(e->glob);
    for (size_t i = 0; i < e->axis_count; i++) {
        free(e->axes[i].key);
        for (size_t k = 0; k < e->axes[i].value_count; k++)
            free(e->axes[i].values[k]);
        free(e->axes[i].values);
    }
    free(e->axes);
    for (size_t i = 0; i < e->metric_count; i++)
        free(e->metrics[i].name);
    free(e->metrics);
}

static int parse_long(const char *s, long *v)
{
    char *end;
    errno = 0;
    *v = strtol(s, &end, 10);
    return *s && !*end && errno == 0 ? 0 : -1;
}

static int parse_experiment(hk_yctx *c, const yaml_node_t *root, experiment *e)
{
    if (!root)
        return hk_y_fail(c, NULL, "the file is empty; expected an experiment mapping");
    if (hk_y_expect(c, root, YAML_MAPPING_NODE, "an experiment mapping"))
        return -1;
    static const char *const keys[] = {"hanimkit", "experiment", "description", "pipeline",
                                       "bodies", "variants", "metrics"};
    if (hk_y_check_keys(c, root, keys, 7, "the experiment"))
        return -1;
    yaml_node_t *ver = hk_y_get(c, root, "hanimkit");
    if (!ver || ver->type != YAML_SCALAR_NODE || strcmp(hk_y_scalar(ver), "1"))
        return hk_y_fail(c, ver ? ver : root, "expected 'hanimkit: 1' (the format version)");
    if (hk_y_get_string(c, root, "experiment", &e->name) ||
        hk_y_get_string(c, root, "description", &e->description))
        return -1;
    char *pipeline = NULL;
    if (hk_y_get_string(c, root, "pipeline", &pipeline))
        return -1;
    if (!pipeline)
        return hk_y_fail(c, root, "missing 'pipeline' (the base pipeline file)");
    e->pipeline = hk_path_join(e->dir, pipeline);
    free(pipeline);
    yaml_node_t *bodies = hk_y_get(c, root, "bodies");
    if (!bodies)
        return hk_y_fail(c, root, "missing 'bodies' (manifest, glob or synthetic)");
    if (hk_y_expect(c, bodies, YAML_MAPPING_NODE, "a mapping with manifest, glob or synthetic"))
        return -1;
    static const char *const bkeys[] = {"manifest", "glob", "synthetic", "first_seed"};
    if (hk_y_check_keys(c, bodies, bkeys, 4, "bodies"))
        return -1;
    char *m = NULL, *g = NULL, *syn = NULL, *seed = NULL;
    if (hk_y_get_string(c, bodies, "manifest", &m) || hk_y_get_string(c, bodies, "glob", &g) ||
        hk_y_get_string(c, bodies, "synthetic", &syn) ||
        hk_y_get_string(c, bodies, "first_seed", &seed)) {
        free(m);
        free(g);
        free(syn);
        free(seed);
        return -1;
    }
    int sources = !!m + !!g + !!syn;
    e->manifest = m ? hk_path_join(e->dir, m) : NULL;
    e->glob = g ? hk_path_join(e->dir, g) : NULL;
    e->first_seed = 1;
    int bad = 0;
    if (syn && (parse_long(syn, &e->synthetic) || e->synthetic < 1 || e->synthetic > 100000))
        bad = hk_y_fail(c, hk_y_get(c, bodies, "synthetic"),
                        "expected a number of synthetic bodies, 1 to 100000");
    if (!bad && seed && parse_long(seed, &e->first_seed))
        bad = hk_y_fail(c, hk_y_get(c, bodies, "first_seed"), "expected an integer seed");
    free(m);
    free(g);
    free(syn);
    free(seed);
    if (bad)
        return -1;
    if (sources != 1)
        return hk_y_fail(c, bodies, "give exactly one of manifest, glob and synthetic");

    yaml_node_t *vars = hk_y_get(c, root, "variants");
    if (vars) {
        if (hk_y_expect(c, vars, YAML_MAPPING_NODE, "a mapping of axes to lists of values"))
            return -1;
        size_t n = (size_t)(vars->data.mapping.pairs.top - vars->data.mapping.pairs.start);
        e->axes = hk_xcalloc(n + 1, sizeof *e->axes);
        for (yaml_node_pair_t *p = vars->data.mapping.pairs.start;
             p < vars->data.mapping.pairs.top; p++) {
            yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
            yaml_node_t *v = yaml_document_get_node(c->doc, p->value);
            if (hk_y_expect(c, k, YAML_SCALAR_NODE, "an axis name (STAGE or STAGE.OPTION)") ||
                hk_y_expect(c, v, YAML_SEQUENCE_NODE, "a list of values"))
                return -1;
            axis *a = &e->axes[e->axis_count++];
            a->key = hk_strdup(hk_y_scalar(k));
            size_t nv = (size_t)(v->data.sequence.items.top - v->data.sequence.items.start);
            if (nv == 0)
                return hk_y_fail(c, v, "axis '%s' has no values", a->key);
            a->values = hk_xcalloc(nv, sizeof *a->values);
            for (yaml_node_item_t *it = v->data.sequence.items.start;
                 it < v->data.sequence.items.top; it++) {
                yaml_node_t *x = yaml_document_get_node(c->doc, *it);
                if (hk_y_expect(c, x, YAML_SCALAR_NODE, "a single value"))
                    return -1;
                a->values[a->value_count++] = hk_strdup(hk_y_scalar(x));
            }
        }
    }
    yaml_node_t *mets = hk_y_get(c, root, "metrics");
    if (mets) {
        if (hk_y_expect(c, mets, YAML_SEQUENCE_NODE, "a list of metric names"))
            return -1;
        size_t n = (size_t)(mets->data.sequence.items.top - mets->data.sequence.items.start);
        e->metrics = hk_xcalloc(n + 1, sizeof *e->metrics);
        for (yaml_node_item_t *it = mets->data.sequence.items.start;
             it < mets->data.sequence.items.top; it++) {
            yaml_node_t *x = yaml_document_get_node(c->doc, *it);
            metric_spec *ms = &e->metrics[e->metric_count++];
            if (x->type == YAML_SCALAR_NODE) {
                ms->name = hk_strdup(hk_y_scalar(x));
                continue;
            }
            static const char *const mkeys[] = {"name", "better"};
            if (hk_y_expect(c, x, YAML_MAPPING_NODE, "a metric name or {name, better}") ||
                hk_y_check_keys(c, x, mkeys, 2, "a metric"))
                return -1;
            char *better = NULL;
            if (hk_y_get_string(c, x, "name", &ms->name) ||
                hk_y_get_string(c, x, "better", &better))
                return -1;
            if (!ms->name) {
                free(better);
                return hk_y_fail(c, x, "a metric needs a 'name'");
            }
            if (better && strcmp(better, "lower") && strcmp(better, "higher")) {
                free(better);
                return hk_y_fail(c, hk_y_get(c, x, "better"), "expected 'lower' or 'higher'");
            }
            ms->higher_better = better && !strcmp(better, "higher");
            free(better);
        }
    }
    return 0;
}

/* One YAML document from parser into e; 0, or -1 with a message in *err naming file and line. */
static int parse_with(yaml_parser_t *parser, const char *name, experiment *e, char **err)
{
    yaml_document_t doc;
    int rc = -1;
    if (!yaml_parser_load(parser, &doc)) {
        *err = hk_sprintf("%s:%zu:%zu: %s", name, parser->problem_mark.line + 1,
                          parser->problem_mark.column + 1,
                          parser->problem ? parser->problem : "invalid YAML");
    } else {
        hk_yctx c = {name, &doc, NULL};
        rc = parse_experiment(&c, yaml_document_get_root_node(&doc), e);
        *err = c.err;
        yaml_document_delete(&doc);
    }
    return rc;
}

static int load_experiment(const char *path, experiment *e, char **err)
{
    memset(e, 0, sizeof *e);
    e->path = hk_strdup(path);
    e->dir = hk_dirname(path);
    FILE *f = fopen(path, "rb");
    if (!f) {
        *err = hk_sprintf("%s: cannot open the experiment file: %s", path, strerror(errno));
        return -1;
    }
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    int rc = parse_with(&parser, path, e, err);
    yaml_parser_delete(&parser);
    fclose(f);
    return rc;
}

int hk_experiment_parse_string(const char *text, size_t len, const char *name, char **err)
{
    experiment e;
    memset(&e, 0, sizeof e);
    e.path = hk_strdup(name);
    e.dir = hk_dirname(name);
    *err = NULL;
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    int rc = parse_with(&parser, name, &e, err);
    yaml_parser_delete(&parser);
    free_experiment(&e);
    return rc;
}

/* ---- variants ---------------------------------------------------------------------------- */

static void yq(hk_strbuf *b, const char *s)
{
    hk_sb_add(b, "\"");
    for (; s && *s; s++) {
        if (*s == '"' || *s == '\\')
            hk_sb_addn(b, "\\", 1);
        if (*s == '\n')
            hk_sb_add(b, "\\n");
        else
            hk_sb_addn(b, s, 1);
    }
    hk_sb_add(b, "\"");
}

static char *replace_all(const char *s, const char *from, const char *to)
{
    hk_strbuf b = {0};
    hk_sb_add(&b, "");
    size_t fl = strlen(from);
    for (const char *p; (p = strstr(s, from)); s = p + fl) {
        hk_sb_addn(&b, s, (size_t)(p - s));
        hk_sb_add(&b, to);
    }
    hk_sb_add(&b, s);
    return b.s;
}

/* The base pipeline with some stages' ids replaced, as YAML. Options the new stage does not
 * declare are dropped; paths are made absolute so the file works from any folder. */
static char *derived_pipeline(const hk_pipeline *pl, const hk_registry *reg,
                              const char *const *new_ids)
{
    char absdir[PATH_MAX];
    if (!realpath(pl->dir, absdir))
        snprintf(absdir, sizeof absdir, "%s", pl->dir);
    hk_strbuf b = {0};
    hk_sb_add(&b, "# Made by hanimkit experiment from ");
    hk_sb_add(&b, pl->path);
    hk_sb_add(&b, "\nhanimkit: 1\nname: ");
    yq(&b, pl->name ? pl->name : "");
    hk_sb_add(&b, "\n");
    if (pl->input_count) {
        hk_sb_add(&b, "inputs:\n");
        for (size_t i = 0; i < pl->input_count; i++) {
            const hk_pl_io *in = &pl->inputs[i];
            hk_sb_printf(&b, "  %s: {required: %s", in->name, in->required ? "true" : "false");
            if (in->value) {
                char *abs = hk_path_join(absdir, in->value);
                hk_sb_add(&b, ", default: ");
                yq(&b, abs);
                free(abs);
            }
            hk_sb_add(&b, "}\n");
        }
    }
    if (pl->output_count) {
        hk_sb_add(&b, "outputs:\n");
        for (size_t i = 0; i < pl->output_count; i++) {
            hk_sb_printf(&b, "  %s: ", pl->outputs[i].name);
            yq(&b, pl->outputs[i].value);
            hk_sb_add(&b, "\n");
        }
    }
    hk_sb_add(&b, "stages:\n");
    for (size_t i = 0; i < pl->stage_count; i++) {
        const hk_pl_stage *st = &pl->stages[i];
        const char *id = new_ids[i] ? new_ids[i] : st->id;
        const hk_stage_ref *ref = hk_registry_find(reg, id);
        hk_sb_add(&b, "  - id: ");
        yq(&b, id);
        hk_sb_add(&b, "\n    label: ");
        yq(&b, st->label);
        hk_sb_add(&b, "\n");
        if (st->cond_if) {
            hk_sb_add(&b, "    if: ");
            yq(&b, st->cond_if);
            hk_sb_add(&b, "\n");
        }
        if (st->cond_unless) {
            hk_sb_add(&b, "    unless: ");
            yq(&b, st->cond_unless);
            hk_sb_add(&b, "\n");
        }
        int any = 0;
        for (size_t k = 0; k < st->option_count; k++) {
            int declared = 0;
            for (uint32_t q = 0; ref && q < ref->stage->option_count; q++)
                declared |= !strcmp(ref->stage->options[q].name, st->options[k].name);
            if (!declared)
                continue;
            if (!any)
                hk_sb_add(&b, "    options:\n");
            any = 1;
            char *v = replace_all(st->options[k].value, "${pipeline_dir}", absdir);
            hk_sb_printf(&b, "      %s: ", st->options[k].name);
            yq(&b, v);
            hk_sb_add(&b, "\n");
            free(v);
        }
    }
    return b.s;
}

static void sanitize(hk_strbuf *b, const char *s)
{
    for (; *s; s++) {
        char c = *s;
        int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                 c == '-' || c == '.' || c == '_';
        hk_sb_addn(b, ok ? &c : "_", 1);
    }
}

/* ---- results ------------------------------------------------------------------------------ */

typedef struct stat_row {
    double mean, median, worst;
    size_t n;
    const char *worst_body;
} stat_row;

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double row_value(const hk_batch_row *r, const char *name, int *found)
{
    for (size_t k = 0; k < r->value_count; k++)
        if (!strcmp(r->names[k], name)) {
            *found = 1;
            return r->values[k];
        }
    if (!strcmp(name, "wall_s")) {
        *found = 1;
        return r->wall_s;
    }
    if (!strcmp(name, "peak_rss_kb")) {
        *found = 1;
        return (double)r->peak_rss_kb;
    }
    *found = 0;
    return NAN;
}

static stat_row stats(const hk_batch_row *rows, const size_t *idx, size_t n, const char *metric,
                      int higher_better, const char *const *body_names, double *scratch)
{
    stat_row s = {NAN, NAN, NAN, 0, NULL};
    double sum = 0;
    for (size_t i = 0; i < n; i++) {
        const hk_batch_row *r = &rows[idx[i]];
        if (!r->status || strcmp(r->status, "ok"))
            continue;
        int found;
        double v = row_value(r, metric, &found);
        if (!found || !isfinite(v))
            continue;
        scratch[s.n++] = v;
        sum += v;
        if (!s.worst_body || (higher_better ? v < s.worst : v > s.worst)) {
            s.worst = v;
            s.worst_body = body_names[idx[i]];
        }
    }
    if (s.n) {
        s.mean = sum / (double)s.n;
        qsort(scratch, s.n, sizeof *scratch, cmp_double);
        s.median = s.n % 2 ? scratch[s.n / 2] : 0.5 * (scratch[s.n / 2 - 1] + scratch[s.n / 2]);
    }
    return s;
}

static void fmt_num(hk_strbuf *b, double v)
{
    if (isfinite(v))
        hk_sb_printf(b, "%.6g", v);
    else
        hk_sb_add(b, "");
}

/* One SVG strip chart: each body a dot, the mean a bar, per variant. */
static char *svg_plot(const char *metric, const char *const *variant_names, size_t nv,
                      const hk_batch_row *rows, const size_t *const *idx, const size_t *counts)
{
    double lo = INFINITY, hi = -INFINITY;
    for (size_t v = 0; v < nv; v++)
        for (size_t i = 0; i < counts[v]; i++) {
            int found;
            const hk_batch_row *r = &rows[idx[v][i]];
            double x = r->status && !strcmp(r->status, "ok") ? row_value(r, metric, &found) : NAN;
            if (isfinite(x)) {
                lo = x < lo ? x : lo;
                hi = x > hi ? x : hi;
            }
        }
    if (!isfinite(lo))
        lo = 0, hi = 1;
    if (hi - lo < 1e-12 * (fabs(hi) + 1))
        lo -= 0.5 * (fabs(lo) + 1e-9), hi += 0.5 * (fabs(hi) + 1e-9);
    double pad = 0.06 * (hi - lo);
    lo -= pad;
    hi += pad;
    const int left = 90, top = 40, ph = 260, colw = 150;
    int width = left + colw * (int)nv + 140, height = top + ph + 110;
    hk_strbuf b = {0};
    hk_sb_printf(&b,
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                 "font-family=\"sans-serif\" font-size=\"12\">\n"
                 "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
                 "<text x=\"%d\" y=\"22\" font-size=\"15\">",
                 width, height, left);
    for (const char *p = metric; *p; p++)
        hk_sb_add(&b, *p == '<' ? "&lt;" : *p == '&' ? "&amp;" : (char[2]){*p, 0});
    hk_sb_add(&b, "</text>\n");
    for (int t = 0; t <= 4; t++) {
        double val = lo + (hi - lo) * t / 4.0;
        double y = top + ph - ph * t / 4.0;
        hk_sb_printf(&b,
                     "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"#ddd\"/>\n"
                     "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%.4g</text>\n",
                     left, y, width - 20, y, left - 6, y + 4, val);
    }
    hk_sb_printf(&b, "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"black\"/>\n", left,
                 top, left, top + ph);
    for (size_t v = 0; v < nv; v++) {
        double cx = left + colw * (double)v + colw / 2.0, sum = 0;
        size_t n = 0;
        for (size_t i = 0; i < counts[v]; i++) {
            int found;
            const hk_batch_row *r = &rows[idx[v][i]];
            double x = r->status && !strcmp(r->status, "ok") ? row_value(r, metric, &found) : NAN;
            if (!isfinite(x))
                continue;
            double y = top + ph - ph * (x - lo) / (hi - lo);
            /* Spread the dots sideways so equal values stay visible. */
            double dx = ((double)(i % 7) - 3.0) * 6.0;
            hk_sb_printf(&b,
                         "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"#3366cc\" "
                         "fill-opacity=\"0.7\"/>\n",
                         cx + dx, y);
            sum += x;
            n++;
        }
        if (n) {
            double y = top + ph - ph * (sum / (double)n - lo) / (hi - lo);
            hk_sb_printf(&b,
                         "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#cc3311\" "
                         "stroke-width=\"3\"/>\n",
                         cx - 40, y, cx + 40, y);
        }
        hk_sb_printf(&b,
                     "<text x=\"%.1f\" y=\"%d\" transform=\"rotate(20 %.1f %d)\">",
                     cx - 50, top + ph + 18, cx - 50, top + ph + 18);
        for (const char *p = variant_names[v]; *p; p++)
            hk_sb_add(&b, *p == '<' ? "&lt;" : *p == '&' ? "&amp;" : (char[2]){*p, 0});
        hk_sb_printf(&b, "</text>\n");
    }
    hk_sb_printf(&b,
                 "<text x=\"%d\" y=\"%d\" fill=\"#666\">dots: bodies; red bar: mean over the ok "
                 "bodies</text>\n</svg>\n",
                 left, height - 10);
    return b.s;
}

int hk_experiment_run(const hk_batch_opts *base, const char *path)
{
    experiment e;
    char *err = NULL;
    if (load_experiment(path, &e, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        free_experiment(&e);
        return 1;
    }
    hk_pipeline pl;
    if (hk_pipeline_load(e.pipeline, &pl, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s (the experiment's pipeline)", err);
        free(err);
        hk_pipeline_free(&pl);
        free_experiment(&e);
        return 1;
    }
    hk_registry reg;
    hk_registry_init(&reg);
    hk_registry_discover(&reg, base->plugin_paths, base->plugin_path_count, base->self_exe);
    int rc = 0;
    /* Resolve the axes against the base pipeline. */
    for (size_t a = 0; a < e.axis_count && !rc; a++) {
        axis *ax = &e.axes[a];
        for (size_t i = 0; i < pl.stage_count; i++)
            if (!strcmp(pl.stages[i].label, ax->key)) {
                ax->is_stage = 1;
                ax->stage = i;
            }
        if (ax->is_stage) {
            for (size_t k = 0; k < ax->value_count && !rc; k++)
                if (!hk_registry_find(&reg, ax->values[k])) {
                    const char *s = hk_registry_suggest(&reg, ax->values[k]);
                    hk_diag(HK_LOG_ERROR, "%s: axis '%s': unknown stage '%s'%s%s%s", e.path,
                            ax->key, ax->values[k], s ? " (did you mean '" : "", s ? s : "",
                            s ? "'?)" : "");
                    rc = 1;
                }
        } else if (!strchr(ax->key, '.')) {
            hk_diag(HK_LOG_ERROR, "%s: axis '%s' is neither a stage label of '%s' nor "
                                  "STAGE.OPTION",
                    e.path, ax->key, e.pipeline);
            rc = 1;
        }
    }
    /* Bodies. */
    hk_batch_job *bodies = NULL;
    size_t nb = 0;
    if (!rc && e.synthetic) {
        nb = (size_t)e.synthetic;
        bodies = hk_xcalloc(nb, sizeof *bodies);
        for (size_t i = 0; i < nb; i++) {
            bodies[i].id = hk_sprintf("synth%04ld", e.first_seed + (long)i);
            bodies[i].sets = hk_xcalloc(1, sizeof *bodies[i].sets);
            bodies[i].sets[0].key = hk_strdup("synth.body.seed");
            bodies[i].sets[0].value = hk_sprintf("%ld", e.first_seed + (long)i);
            bodies[i].set_count = 1;
        }
    } else if (!rc && hk_batch_read_bodies(e.manifest, e.glob, &pl, &bodies, &nb, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        rc = 1;
    }
    if (!rc && e.axis_count > 16) {
        hk_diag(HK_LOG_ERROR, "%s: at most 16 variant axes", e.path);
        rc = 1;
    }
    size_t nv = 1;
    for (size_t a = 0; a < e.axis_count; a++)
        nv *= e.axes[a].value_count;
    if (!rc && nv * nb > 1000000) {
        hk_diag(HK_LOG_ERROR, "%s: %zu variants x %zu bodies is too many runs", e.path, nv, nb);
        rc = 1;
    }
    char **vnames = hk_xcalloc(nv + 1, sizeof *vnames);
    char **vpipes = hk_xcalloc(nv + 1, sizeof *vpipes);
    hk_batch_job *jobs = hk_xcalloc(nv * nb + 1, sizeof *jobs);
    char **job_body = hk_xcalloc(nv * nb + 1, sizeof *job_body);
    size_t nj = 0;
    char *vdir = hk_sprintf("%s/variants", base->outdir);
    if (!rc && hk_mkdirs(vdir) != 0) {
        hk_diag(HK_LOG_ERROR, "cannot create '%s'", vdir);
        rc = 1;
    }
    hk_strbuf table = {0};
    hk_sb_add(&table, "variant");
    for (size_t a = 0; a < e.axis_count; a++) {
        hk_sb_add(&table, "\t");
        hk_sb_add(&table, e.axes[a].key);
    }
    hk_sb_add(&table, "\tpipeline\n");
    for (size_t v = 0; v < nv && !rc; v++) {
        /* Mixed-radix digits of v pick one value per axis. */
        const char **new_ids = hk_xcalloc(pl.stage_count + 1, sizeof *new_ids);
        hk_kv *sets = hk_xcalloc(e.axis_count + 1, sizeof *sets);
        size_t ns = 0, rest = v;
        hk_strbuf name = {0};
        hk_sb_add(&name, "");
        int swapped = 0;
        size_t digits[64] = {0};
        for (size_t a = e.axis_count; a-- > 0;) {
            digits[a] = rest % e.axes[a].value_count;
            rest /= e.axes[a].value_count;
        }
        for (size_t a = 0; a < e.axis_count; a++) {
            axis *ax = &e.axes[a];
            const char *val = ax->values[digits[a]];
            if (a)
                hk_sb_add(&name, "__");
            const char *short_key = ax->is_stage ? ax->key : strrchr(ax->key, '.') + 1;
            sanitize(&name, short_key);
            hk_sb_add(&name, "-");
            sanitize(&name, ax->is_stage && strchr(val, '.') ? strchr(val, '.') + 1 : val);
            if (ax->is_stage) {
                new_ids[ax->stage] = val;
                swapped = 1;
            } else {
                sets[ns].key = hk_strdup(ax->key);
                sets[ns].value = hk_strdup(val);
                ns++;
            }
        }
        if (!e.axis_count)
            hk_sb_add(&name, "base");
        vnames[v] = name.s;
        if (swapped) {
            char *yaml = derived_pipeline(&pl, &reg, new_ids);
            vpipes[v] = hk_sprintf("%s/%s.yaml", vdir, vnames[v]);
            if (hk_write_file_atomic(vpipes[v], yaml, strlen(yaml)) != 0) {
                hk_diag(HK_LOG_ERROR, "cannot write '%s'", vpipes[v]);
                rc = 1;
            }
            free(yaml);
        } else {
            vpipes[v] = hk_strdup(e.pipeline);
        }
        hk_sb_add(&table, vnames[v]);
        for (size_t a = 0; a < e.axis_count; a++) {
            hk_sb_add(&table, "\t");
            hk_sb_add(&table, e.axes[a].values[digits[a]]);
        }
        hk_sb_printf(&table, "\t%s\n", vpipes[v]);
        /* Check the variant's pipeline once before the batch starts. */
        hk_pipeline vp;
        char *verr = NULL;
        char *versions = NULL;
        if (!rc && hk_pipeline_load(vpipes[v], &vp, &verr) == 0) {
            versions = hk_batch_stage_versions(&vp, &reg);
            if (nb) {
                hk_kv *all = hk_xcalloc(ns + bodies[0].set_count + 1, sizeof *all);
                memcpy(all, sets, ns * sizeof *all);
                if (bodies[0].set_count)
                    memcpy(all + ns, bodies[0].sets, bodies[0].set_count * sizeof *all);
                hk_plan plan;
                hk_plan_request req = {bodies[0].inputs, bodies[0].input_count, all,
                                       ns + bodies[0].set_count, base->outdir, 0};
                if (hk_plan_build(&plan, &vp, &reg, &req, &verr) != 0) {
                    hk_diag(HK_LOG_ERROR, "variant %s: %s", vnames[v], verr);
                    rc = 1;
                }
                hk_plan_free(&plan);
                free(all);
            }
            hk_pipeline_free(&vp);
        } else if (!rc) {
            hk_diag(HK_LOG_ERROR, "variant %s: %s", vnames[v], verr);
            rc = 1;
        }
        free(verr);
        for (size_t b = 0; b < nb && !rc; b++) {
            hk_batch_job *j = &jobs[nj];
            j->id = hk_sprintf("runs/%s/%s", vnames[v], bodies[b].id);
            j->pipeline = hk_strdup(vpipes[v]);
            j->versions = hk_strdup(versions);
            j->inputs = hk_xcalloc(bodies[b].input_count + 1, sizeof *j->inputs);
            for (size_t k = 0; k < bodies[b].input_count; k++) {
                j->inputs[k].key = hk_strdup(bodies[b].inputs[k].key);
                j->inputs[k].value = hk_strdup(bodies[b].inputs[k].value);
            }
            j->input_count = bodies[b].input_count;
            j->sets = hk_xcalloc(ns + bodies[b].set_count + base->set_count + 1, sizeof *j->sets);
            for (size_t k = 0; k < base->set_count; k++) {
                j->sets[j->set_count].key = hk_strdup(base->sets[k].key);
                j->sets[j->set_count++].value = hk_strdup(base->sets[k].value);
            }
            for (size_t k = 0; k < ns; k++) {
                j->sets[j->set_count].key = hk_strdup(sets[k].key);
                j->sets[j->set_count++].value = hk_strdup(sets[k].value);
            }
            for (size_t k = 0; k < bodies[b].set_count; k++) {
                j->sets[j->set_count].key = hk_strdup(bodies[b].sets[k].key);
                j->sets[j->set_count++].value = hk_strdup(bodies[b].sets[k].value);
            }
            job_body[nj] = bodies[b].id;
            nj++;
        }
        free(versions);
        for (size_t k = 0; k < ns; k++) {
            free(sets[k].key);
            free(sets[k].value);
        }
        free(sets);
        free(new_ids);
    }
    hk_registry_free(&reg);
    if (!rc) {
        char *tp = hk_sprintf("%s/variants.tsv", base->outdir);
        hk_write_file_atomic(tp, table.s, table.len);
        free(tp);
    }
    hk_sb_free(&table);
    hk_batch_row *rows = NULL;
    int brc = 0;
    if (!rc) {
        hk_diag(HK_LOG_INFO, "experiment %s: %zu variants x %zu bodies = %zu runs",
                e.name ? e.name : e.path, nv, nb, nj);
        brc = hk_batch_run_jobs(base, jobs, nj, &rows);
    }
    if (!rc && rows) {
        /* Which metrics: the chosen ones, else every one the runs reported. */
        metric_spec *ms = e.metrics;
        size_t nm = e.metric_count;
        metric_spec *found = NULL;
        if (!nm) {
            size_t cap = 0;
            for (size_t i = 0; i < nj; i++)
                for (size_t k = 0; k < rows[i].value_count; k++) {
                    int seen = 0;
                    for (size_t q = 0; q < nm && !seen; q++)
                        seen = !strcmp(found[q].name, rows[i].names[k]);
                    if (!seen) {
                        hk_grow(&found, &cap, nm, sizeof *found);
                        found[nm].name = rows[i].names[k];
                        found[nm].higher_better = 0;
                        nm++;
                    }
                }
            ms = found;
        }
        size_t **idx = hk_xcalloc(nv + 1, sizeof *idx);
        size_t *counts = hk_xcalloc(nv + 1, sizeof *counts);
        for (size_t v = 0; v < nv; v++) {
            idx[v] = hk_xcalloc(nb + 1, sizeof **idx);
            for (size_t b = 0; b < nb; b++)
                idx[v][counts[v]++] = v * nb + b;
        }
        double *scratch = hk_xcalloc(nb + 1, sizeof *scratch);
        hk_strbuf csv = {0}, md = {0};
        hk_sb_add(&csv, "variant,metric,better,bodies_ok,bodies,mean,median,worst,worst_body\n");
        hk_sb_printf(&md, "# Experiment %s\n\n", e.name ? e.name : e.path);
        if (e.description)
            hk_sb_printf(&md, "%s\n\n", e.description);
        hk_sb_printf(&md, "Pipeline `%s`, %zu bodies, %zu variants. Aggregates over the bodies "
                          "whose run was ok.\n\n",
                     e.pipeline, nb, nv);
        hk_sb_add(&md, "| variant | ok / bodies |\n|---|---|\n");
        for (size_t v = 0; v < nv; v++) {
            size_t ok = 0;
            for (size_t b = 0; b < nb; b++)
                ok += rows[v * nb + b].status && !strcmp(rows[v * nb + b].status, "ok");
            hk_sb_printf(&md, "| %s | %zu / %zu |\n", vnames[v], ok, nb);
        }
        char *plotdir = hk_sprintf("%s/plots", base->outdir);
        hk_mkdirs(plotdir);
        for (size_t m = 0; m < nm; m++) {
            hk_sb_printf(&md, "\n## %s (%s is better)\n\n| variant | mean | median | worst | "
                              "worst body |\n|---|---|---|---|---|\n",
                         ms[m].name, ms[m].higher_better ? "higher" : "lower");
            for (size_t v = 0; v < nv; v++) {
                stat_row s = stats(rows, idx[v], counts[v], ms[m].name, ms[m].higher_better,
                                   (const char *const *)job_body, scratch);
                hk_sb_printf(&csv, "%s,%s,%s,%zu,%zu,", vnames[v], ms[m].name,
                             ms[m].higher_better ? "higher" : "lower", s.n, nb);
                fmt_num(&csv, s.mean);
                hk_sb_add(&csv, ",");
                fmt_num(&csv, s.median);
                hk_sb_add(&csv, ",");
                fmt_num(&csv, s.worst);
                hk_sb_printf(&csv, ",%s\n", s.worst_body ? s.worst_body : "");
                hk_sb_printf(&md, "| %s | ", vnames[v]);
                fmt_num(&md, s.mean);
                hk_sb_add(&md, " | ");
                fmt_num(&md, s.median);
                hk_sb_add(&md, " | ");
                fmt_num(&md, s.worst);
                hk_sb_printf(&md, " | %s |\n", s.worst_body ? s.worst_body : "-");
            }
            if (e.metric_count) {
                char *svg = svg_plot(ms[m].name, (const char *const *)vnames, nv, rows,
                                     (const size_t *const *)idx, counts);
                hk_strbuf fn = {0};
                hk_sb_printf(&fn, "%s/", plotdir);
                sanitize(&fn, ms[m].name);
                hk_sb_add(&fn, ".svg");
                if (hk_write_file_atomic(fn.s, svg, strlen(svg)) != 0)
                    hk_diag(HK_LOG_WARN, "cannot write '%s'", fn.s);
                else
                    hk_sb_printf(&md, "\n![%s](plots/%s)\n", ms[m].name, strrchr(fn.s, '/') + 1);
                hk_sb_free(&fn);
                free(svg);
            }
        }
        char *pc = hk_sprintf("%s/results.csv", base->outdir);
        char *pm = hk_sprintf("%s/results.md", base->outdir);
        if (hk_write_file_atomic(pc, csv.s, csv.len) || hk_write_file_atomic(pm, md.s, md.len)) {
            hk_diag(HK_LOG_ERROR, "cannot write the results into '%s'", base->outdir);
            rc = 1;
        } else if (!base->quiet) {
            hk_diag(HK_LOG_INFO, "results: %s, %s, plots in %s/", pc, pm, plotdir);
        }
        free(pc);
        free(pm);
        free(plotdir);
        hk_sb_free(&csv);
        hk_sb_free(&md);
        free(scratch);
        for (size_t v = 0; v < nv; v++)
            free(idx[v]);
        free(idx);
        free(counts);
        free(found);
    }
    if (rows)
        hk_batch_rows_free(rows, nj);
    for (size_t v = 0; v < nv; v++) {
        free(vnames[v]);
        free(vpipes[v]);
    }
    free(vnames);
    free(vpipes);
    free(vdir);
    free(job_body);
    hk_batch_jobs_free(jobs, nj);
    hk_batch_jobs_free(bodies, nb);
    hk_pipeline_free(&pl);
    free_experiment(&e);
    return rc ? rc : brc;
}
