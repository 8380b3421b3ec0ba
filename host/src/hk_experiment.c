/* hanimkit experiment: a base pipeline, variants and bodies, run as one batch in an interleaved
 * order, then per-metric tables, paired statistics and plots (hk_exp_results.c). */
#include <errno.h>
#include <fnmatch.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hk_batch.h"
#include "hk_exp.h"
#include "hk_experiment.h"
#include "hk_role.h"
#include "hk_stats.h"
#include "hk_yaml.h"

typedef struct axis {
    char *key;    /* "STAGE.option" (an option sweep) or "STAGE" (a stage swap) */
    int is_stage; /* values are stage ids */
    long stage;   /* index in the base pipeline */
    char *option; /* option axes: the option's name */
    char **values;
    size_t value_count;
    int line, col;
} axis;

typedef struct given_variant { /* one entry of an explicit variants list */
    char *name;
    hk_kv *stages; /* role -> stage id */
    size_t stage_count;
    hk_kv *sets; /* STAGE.option -> value */
    size_t set_count;
    int line, col;
} given_variant;

typedef struct metric_spec {
    char *name;
    int better; /* +1 higher, -1 lower, 0 not given */
    int line, col;
} metric_spec;

typedef struct experiment {
    char *path, *dir;
    char *name, *description;
    char *pipeline; /* resolved path */
    char *data;     /* the data folder, resolved; NULL when not given */
    char *manifest, *glob; /* as written (${data} not yet replaced) */
    hk_kv *body_sets;      /* bodies.set: STAGE.option -> value with ${body_dir}, ${body} */
    size_t body_set_count;
    hk_kv *body_inputs; /* bodies.inputs: input -> path, likewise */
    size_t body_input_count;
    long synthetic, first_seed, repeats, seed;
    char *baseline;
    int baseline_line, baseline_col;
    axis *axes;
    size_t axis_count;
    given_variant *given;
    size_t given_count;
    metric_spec *metrics;
    size_t metric_count;
} experiment;

static void free_kvs(hk_kv *kv, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        free(kv[i].key);
        free(kv[i].value);
    }
    free(kv);
}

static void free_experiment(experiment *e)
{
    free(e->path);
    free(e->dir);
    free(e->name);
    free(e->description);
    free(e->pipeline);
    free(e->data);
    free(e->manifest);
    free(e->glob);
    free_kvs(e->body_sets, e->body_set_count);
    free_kvs(e->body_inputs, e->body_input_count);
    free(e->baseline);
    for (size_t i = 0; i < e->axis_count; i++) {
        free(e->axes[i].key);
        free(e->axes[i].option);
        for (size_t k = 0; k < e->axes[i].value_count; k++)
            free(e->axes[i].values[k]);
        free(e->axes[i].values);
    }
    free(e->axes);
    for (size_t i = 0; i < e->given_count; i++) {
        free(e->given[i].name);
        free_kvs(e->given[i].stages, e->given[i].stage_count);
        free_kvs(e->given[i].sets, e->given[i].set_count);
    }
    free(e->given);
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

static void mark(const yaml_node_t *n, int *line, int *col)
{
    *line = (int)n->start_mark.line + 1;
    *col = (int)n->start_mark.column + 1;
}

/* A mapping of scalars to scalars into kv pairs. */
static int parse_map(hk_yctx *c, const yaml_node_t *m, const char *what, hk_kv **out, size_t *n)
{
    if (hk_y_expect(c, m, YAML_MAPPING_NODE, what))
        return -1;
    size_t cap = (size_t)(m->data.mapping.pairs.top - m->data.mapping.pairs.start);
    *out = hk_xcalloc(cap + 1, sizeof **out);
    for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top; p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        yaml_node_t *v = yaml_document_get_node(c->doc, p->value);
        if (hk_y_expect(c, k, YAML_SCALAR_NODE, "a name") ||
            hk_y_expect(c, v, YAML_SCALAR_NODE, "a single value"))
            return -1;
        (*out)[*n].key = hk_strdup(hk_y_scalar(k));
        (*out)[(*n)++].value = hk_strdup(hk_y_scalar(v));
    }
    return 0;
}

static int parse_variants(hk_yctx *c, const yaml_node_t *vars, experiment *e)
{
    if (vars->type == YAML_SEQUENCE_NODE) {
        size_t n = (size_t)(vars->data.sequence.items.top - vars->data.sequence.items.start);
        if (!n)
            return hk_y_fail(c, vars, "the variants list is empty");
        e->given = hk_xcalloc(n, sizeof *e->given);
        for (yaml_node_item_t *it = vars->data.sequence.items.start;
             it < vars->data.sequence.items.top; it++) {
            yaml_node_t *x = yaml_document_get_node(c->doc, *it);
            static const char *const vkeys[] = {"name", "stages", "set"};
            if (hk_y_expect(c, x, YAML_MAPPING_NODE, "a variant {name, stages, set}") ||
                hk_y_check_keys(c, x, vkeys, 3, "a variant"))
                return -1;
            given_variant *g = &e->given[e->given_count++];
            mark(x, &g->line, &g->col);
            if (hk_y_get_string(c, x, "name", &g->name))
                return -1;
            if (!g->name)
                return hk_y_fail(c, x, "a variant needs a 'name'");
            yaml_node_t *st = hk_y_get(c, x, "stages");
            yaml_node_t *se = hk_y_get(c, x, "set");
            if ((st && parse_map(c, st, "a mapping of roles to stage ids", &g->stages,
                                 &g->stage_count)) ||
                (se && parse_map(c, se, "a mapping of STAGE.OPTION to values", &g->sets,
                                 &g->set_count)))
                return -1;
            for (size_t k = 0; k < g->set_count; k++)
                if (!strchr(g->sets[k].key, '.'))
                    return hk_y_fail(c, se, "'%s' is not STAGE.OPTION", g->sets[k].key);
        }
        return 0;
    }
    if (hk_y_expect(c, vars, YAML_MAPPING_NODE,
                    "a mapping of axes to lists of values, or a list of variants"))
        return -1;
    size_t n = (size_t)(vars->data.mapping.pairs.top - vars->data.mapping.pairs.start);
    e->axes = hk_xcalloc(n + 1, sizeof *e->axes);
    for (yaml_node_pair_t *p = vars->data.mapping.pairs.start; p < vars->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        yaml_node_t *v = yaml_document_get_node(c->doc, p->value);
        if (hk_y_expect(c, k, YAML_SCALAR_NODE, "an axis name (STAGE or STAGE.OPTION)") ||
            hk_y_expect(c, v, YAML_SEQUENCE_NODE, "a list of values"))
            return -1;
        axis *a = &e->axes[e->axis_count++];
        a->key = hk_strdup(hk_y_scalar(k));
        mark(k, &a->line, &a->col);
        size_t nv = (size_t)(v->data.sequence.items.top - v->data.sequence.items.start);
        if (nv == 0)
            return hk_y_fail(c, v, "axis '%s' has no values", a->key);
        a->values = hk_xcalloc(nv, sizeof *a->values);
        for (yaml_node_item_t *it = v->data.sequence.items.start; it < v->data.sequence.items.top;
             it++) {
            yaml_node_t *x = yaml_document_get_node(c->doc, *it);
            if (hk_y_expect(c, x, YAML_SCALAR_NODE, "a single value"))
                return -1;
            a->values[a->value_count++] = hk_strdup(hk_y_scalar(x));
        }
    }
    return 0;
}

static int parse_metrics(hk_yctx *c, const yaml_node_t *mets, experiment *e)
{
    if (hk_y_expect(c, mets, YAML_SEQUENCE_NODE, "a list of metric names"))
        return -1;
    size_t n = (size_t)(mets->data.sequence.items.top - mets->data.sequence.items.start);
    e->metrics = hk_xcalloc(n + 1, sizeof *e->metrics);
    for (yaml_node_item_t *it = mets->data.sequence.items.start; it < mets->data.sequence.items.top;
         it++) {
        yaml_node_t *x = yaml_document_get_node(c->doc, *it);
        metric_spec *ms = &e->metrics[e->metric_count++];
        if (x->type == YAML_SCALAR_NODE) {
            ms->name = hk_strdup(hk_y_scalar(x));
            mark(x, &ms->line, &ms->col);
            continue;
        }
        static const char *const mkeys[] = {"name", "better"};
        if (hk_y_expect(c, x, YAML_MAPPING_NODE, "a metric name or {name, better}") ||
            hk_y_check_keys(c, x, mkeys, 2, "a metric"))
            return -1;
        char *better = NULL;
        if (hk_y_get_string(c, x, "name", &ms->name) || hk_y_get_string(c, x, "better", &better))
            return -1;
        if (!ms->name) {
            free(better);
            return hk_y_fail(c, x, "a metric needs a 'name'");
        }
        mark(hk_y_get(c, x, "name"), &ms->line, &ms->col);
        if (better && strcmp(better, "lower") && strcmp(better, "higher")) {
            free(better);
            return hk_y_fail(c, hk_y_get(c, x, "better"), "expected 'lower' or 'higher'");
        }
        ms->better = !better ? 0 : !strcmp(better, "higher") ? 1 : -1;
        free(better);
    }
    return 0;
}

static int parse_experiment(hk_yctx *c, const yaml_node_t *root, experiment *e)
{
    if (!root)
        return hk_y_fail(c, NULL, "the file is empty; expected an experiment mapping");
    if (hk_y_expect(c, root, YAML_MAPPING_NODE, "an experiment mapping"))
        return -1;
    static const char *const keys[] = {"hanimkit", "experiment", "description", "pipeline",
                                       "data",     "bodies",     "variants",    "baseline",
                                       "repeats",  "seed",       "metrics"};
    if (hk_y_check_keys(c, root, keys, sizeof keys / sizeof *keys, "the experiment"))
        return -1;
    yaml_node_t *ver = hk_y_get(c, root, "hanimkit");
    if (!ver || ver->type != YAML_SCALAR_NODE || strcmp(hk_y_scalar(ver), "1"))
        return hk_y_fail(c, ver ? ver : root, "expected 'hanimkit: 1' (the format version)");
    if (hk_y_get_string(c, root, "experiment", &e->name) ||
        hk_y_get_string(c, root, "description", &e->description))
        return -1;
    char *pipeline = NULL, *data = NULL, *reps = NULL, *seed = NULL;
    if (hk_y_get_string(c, root, "pipeline", &pipeline) ||
        hk_y_get_string(c, root, "data", &data) || hk_y_get_string(c, root, "repeats", &reps) ||
        hk_y_get_string(c, root, "seed", &seed) ||
        hk_y_get_string(c, root, "baseline", &e->baseline)) {
        free(pipeline);
        free(data);
        free(reps);
        free(seed);
        return -1;
    }
    if (e->baseline)
        mark(hk_y_get(c, root, "baseline"), &e->baseline_line, &e->baseline_col);
    e->pipeline = pipeline ? hk_path_join(e->dir, pipeline) : NULL;
    e->data = data ? hk_path_join(e->dir, data) : NULL;
    e->repeats = 1;
    e->seed = 1;
    int bad = 0;
    if (reps && (parse_long(reps, &e->repeats) || e->repeats < 1 || e->repeats > 1000))
        bad = hk_y_fail(c, hk_y_get(c, root, "repeats"), "expected repeats from 1 to 1000");
    if (!bad && seed && (parse_long(seed, &e->seed) || e->seed < 0))
        bad = hk_y_fail(c, hk_y_get(c, root, "seed"), "expected a seed >= 0");
    free(pipeline);
    free(data);
    free(reps);
    free(seed);
    if (bad)
        return -1;
    if (!e->pipeline)
        return hk_y_fail(c, root, "missing 'pipeline' (the base pipeline file)");
    yaml_node_t *bodies = hk_y_get(c, root, "bodies");
    if (!bodies)
        return hk_y_fail(c, root, "missing 'bodies' (manifest, glob or synthetic)");
    if (hk_y_expect(c, bodies, YAML_MAPPING_NODE, "a mapping with manifest, glob or synthetic"))
        return -1;
    static const char *const bkeys[] = {"manifest",   "glob", "synthetic",
                                        "first_seed", "set",  "inputs"};
    if (hk_y_check_keys(c, bodies, bkeys, 6, "bodies"))
        return -1;
    char *syn = NULL, *fseed = NULL;
    if (hk_y_get_string(c, bodies, "manifest", &e->manifest) ||
        hk_y_get_string(c, bodies, "glob", &e->glob) ||
        hk_y_get_string(c, bodies, "synthetic", &syn) ||
        hk_y_get_string(c, bodies, "first_seed", &fseed)) {
        free(syn);
        free(fseed);
        return -1;
    }
    int sources = !!e->manifest + !!e->glob + !!syn;
    e->first_seed = 1;
    if (syn && (parse_long(syn, &e->synthetic) || e->synthetic < 1 || e->synthetic > 100000))
        bad = hk_y_fail(c, hk_y_get(c, bodies, "synthetic"),
                        "expected a number of synthetic bodies, 1 to 100000");
    if (!bad && fseed && parse_long(fseed, &e->first_seed))
        bad = hk_y_fail(c, hk_y_get(c, bodies, "first_seed"), "expected an integer seed");
    free(syn);
    free(fseed);
    if (bad)
        return -1;
    if (sources != 1)
        return hk_y_fail(c, bodies, "give exactly one of manifest, glob and synthetic");
    yaml_node_t *bset = hk_y_get(c, bodies, "set");
    if (bset && parse_map(c, bset, "a mapping of STAGE.OPTION to values", &e->body_sets,
                          &e->body_set_count))
        return -1;
    yaml_node_t *bin = hk_y_get(c, bodies, "inputs");
    if (bin && parse_map(c, bin, "a mapping of pipeline inputs to paths", &e->body_inputs,
                         &e->body_input_count))
        return -1;
    yaml_node_t *vars = hk_y_get(c, root, "variants");
    if (vars && parse_variants(c, vars, e))
        return -1;
    yaml_node_t *mets = hk_y_get(c, root, "metrics");
    if (mets && parse_metrics(c, mets, e))
        return -1;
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

/* The base pipeline with some stages' ids replaced and every stage labelled with its role, as
 * YAML, so a stage's metrics are named after the role whatever stage fills it. Options the new
 * stage does not declare are dropped; paths are made absolute so the file works from any
 * folder. */
static char *derived_pipeline(const hk_pipeline *pl, const hk_registry *reg,
                              char *const *roles, const char *const *new_ids)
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
        yq(&b, roles[i]);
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

static int valid_variant_name(const char *s)
{
    if (!*s || strlen(s) > 64 || *s == '.')
        return 0;
    for (; *s; s++) {
        char c = *s;
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '-' || c == '.' || c == '_' || c == '+' || c == '='))
            return 0;
    }
    return 1;
}

/* What a variant is: a new stage id per base stage (NULL: unchanged) and option values keyed
 * role.option. */
typedef struct variant {
    char *name, *desc;
    const char **ids;
    hk_kv *sets;
    size_t set_count;
} variant;

/* The stage of the base pipeline that `key`'s STAGE part names (the longest role, label or id
 * that prefixes key up to a dot); -1 when none. *opt points after the dot. */
static long stage_of_key(const hk_pipeline *pl, char *const *roles, const char *key,
                         const char **opt)
{
    long best = -1;
    size_t best_len = 0;
    for (size_t i = 0; i < pl->stage_count; i++) {
        const char *names[3] = {roles[i], pl->stages[i].label, pl->stages[i].id};
        for (int k = 0; k < 3; k++) {
            size_t len = strlen(names[k]);
            if (len > best_len && !strncmp(key, names[k], len) && key[len] == '.') {
                best = (long)i;
                best_len = len;
                *opt = key + len + 1;
            }
        }
    }
    return best;
}

/* The value the base pipeline gives stage s's option (its own value, else the default). */
static const char *base_option(const hk_pipeline *pl, const hk_registry *reg, size_t s,
                               const char *opt)
{
    const hk_pl_stage *st = &pl->stages[s];
    for (size_t k = 0; k < st->option_count; k++)
        if (!strcmp(st->options[k].name, opt))
            return st->options[k].value;
    const hk_stage_ref *ref = hk_registry_find(reg, st->id);
    for (uint32_t q = 0; ref && q < ref->stage->option_count; q++)
        if (!strcmp(ref->stage->options[q].name, opt))
            return ref->stage->options[q].default_value;
    return NULL;
}

static const char *short_id(const char *id)
{
    const char *dot = strchr(id, '.');
    return dot ? dot + 1 : id;
}

static char *suggest_msg(const char *word, char *const *cands, size_t n)
{
    const char *s = hk_suggest(word, (const char *const *)cands, n);
    return s ? hk_sprintf("; did you mean '%s'?", s) : hk_strdup("");
}

static char *roles_list(char *const *roles, size_t n)
{
    hk_strbuf b = {0};
    hk_sb_add(&b, "");
    for (size_t i = 0; i < n; i++)
        hk_sb_printf(&b, "%s%s", i ? ", " : "", roles[i]);
    return b.s;
}

/* The variants of the experiment: the cross product of the axes, or the given list. */
static int make_variants(experiment *e, const hk_pipeline *pl, const hk_registry *reg,
                         char *const *roles, variant **out, size_t *count)
{
    size_t ns = pl->stage_count;
    char *rl = roles_list(roles, ns);
    int rc = 0;
    /* Resolve the axes: a role, label or id is a stage swap, STAGE.option a sweep. */
    for (size_t a = 0; a < e->axis_count && !rc; a++) {
        axis *ax = &e->axes[a];
        ax->stage = hk_role_find(pl, roles, ax->key);
        const char *opt = NULL;
        if (ax->stage >= 0) {
            ax->is_stage = 1;
        } else if ((ax->stage = stage_of_key(pl, roles, ax->key, &opt)) >= 0) {
            ax->option = hk_strdup(opt);
        } else {
            char *sug = suggest_msg(ax->key, roles, ns);
            hk_diag(HK_LOG_ERROR,
                    "%s:%d:%d: axis '%s' is neither a stage role of '%s' (%s) nor ROLE.OPTION%s",
                    e->path, ax->line, ax->col, ax->key, pl->path, rl, sug);
            free(sug);
            rc = 1;
        }
        for (size_t k = 0; ax->is_stage && k < ax->value_count && !rc; k++)
            if (!hk_registry_find(reg, ax->values[k])) {
                const char *s = hk_registry_suggest(reg, ax->values[k]);
                hk_diag(HK_LOG_ERROR, "%s:%d:%d: axis '%s': unknown stage '%s'%s%s%s", e->path,
                        ax->line, ax->col, ax->key, ax->values[k], s ? " (did you mean '" : "",
                        s ? s : "", s ? "'?)" : "");
                rc = 1;
            }
    }
    for (size_t g = 0; g < e->given_count && !rc; g++) {
        given_variant *gv = &e->given[g];
        for (size_t k = 0; k < gv->stage_count && !rc; k++) {
            if (hk_role_find(pl, roles, gv->stages[k].key) < 0) {
                char *sug = suggest_msg(gv->stages[k].key, roles, ns);
                hk_diag(HK_LOG_ERROR, "%s:%d:%d: variant '%s': no stage fills the role '%s' "
                                      "(roles: %s)%s",
                        e->path, gv->line, gv->col, gv->name, gv->stages[k].key, rl, sug);
                free(sug);
                rc = 1;
            } else if (!hk_registry_find(reg, gv->stages[k].value)) {
                const char *s = hk_registry_suggest(reg, gv->stages[k].value);
                hk_diag(HK_LOG_ERROR, "%s:%d:%d: variant '%s': unknown stage '%s'%s%s%s",
                        e->path, gv->line, gv->col, gv->name, gv->stages[k].value,
                        s ? " (did you mean '" : "", s ? s : "", s ? "'?)" : "");
                rc = 1;
            }
        }
        for (size_t k = 0; k < gv->set_count && !rc; k++) {
            const char *opt;
            if (stage_of_key(pl, roles, gv->sets[k].key, &opt) < 0) {
                hk_diag(HK_LOG_ERROR, "%s:%d:%d: variant '%s': '%s' names no stage of '%s' "
                                      "(roles: %s)",
                        e->path, gv->line, gv->col, gv->name, gv->sets[k].key, pl->path, rl);
                rc = 1;
            }
        }
        if (!rc && !valid_variant_name(gv->name)) {
            hk_diag(HK_LOG_ERROR, "%s:%d:%d: variant name '%s': use letters, digits and - . _ + "
                                  "= (at most 64)",
                    e->path, gv->line, gv->col, gv->name);
            rc = 1;
        }
    }
    free(rl);
    if (rc)
        return rc;
    size_t nv = 1;
    if (e->given_count)
        nv = e->given_count;
    else
        for (size_t a = 0; a < e->axis_count; a++) {
            nv *= e->axes[a].value_count;
            if (nv > 100000) {
                hk_diag(HK_LOG_ERROR, "%s: more than 100000 variants", e->path);
                return 1;
            }
        }
    variant *vs = hk_xcalloc(nv, sizeof *vs);
    for (size_t v = 0; v < nv; v++) {
        variant *va = &vs[v];
        va->ids = hk_xcalloc(ns + 1, sizeof *va->ids);
        hk_strbuf name = {0}, desc = {0};
        hk_sb_add(&name, "");
        hk_sb_add(&desc, "");
        if (e->given_count) {
            given_variant *gv = &e->given[v];
            va->sets = hk_xcalloc(gv->set_count + 1, sizeof *va->sets);
            for (size_t k = 0; k < gv->stage_count; k++) {
                long s = hk_role_find(pl, roles, gv->stages[k].key);
                va->ids[s] = gv->stages[k].value;
                hk_sb_printf(&desc, "%s%s=%s", desc.len ? ", " : "", roles[s],
                             gv->stages[k].value);
            }
            for (size_t k = 0; k < gv->set_count; k++) {
                const char *opt;
                long s = stage_of_key(pl, roles, gv->sets[k].key, &opt);
                va->sets[va->set_count].key = hk_sprintf("%s.%s", roles[s], opt);
                va->sets[va->set_count++].value = hk_strdup(gv->sets[k].value);
                hk_sb_printf(&desc, "%s%s.%s=%s", desc.len ? ", " : "", roles[s], opt,
                             gv->sets[k].value);
            }
            hk_sb_add(&name, gv->name);
        } else {
            /* Mixed-radix digits of v pick one value per axis; the name lists what differs
             * from the base pipeline. */
            size_t rest = v;
            size_t *digits = hk_xcalloc(e->axis_count + 1, sizeof *digits);
            for (size_t a = e->axis_count; a-- > 0;) {
                digits[a] = rest % e->axes[a].value_count;
                rest /= e->axes[a].value_count;
            }
            va->sets = hk_xcalloc(e->axis_count + 1, sizeof *va->sets);
            for (size_t a = 0; a < e->axis_count; a++) {
                axis *ax = &e->axes[a];
                const char *val = ax->values[digits[a]];
                size_t s = (size_t)ax->stage;
                int differs;
                if (ax->is_stage) {
                    va->ids[s] = val;
                    differs = strcmp(val, pl->stages[s].id) != 0;
                    hk_sb_printf(&desc, "%s%s=%s", desc.len ? ", " : "", roles[s], val);
                    if (differs)
                        hk_sb_printf(&name, "%s%s", name.len ? "+" : "", short_id(val));
                } else {
                    const char *bv = base_option(pl, reg, s, ax->option);
                    differs = !bv || strcmp(bv, val) != 0;
                    va->sets[va->set_count].key = hk_sprintf("%s.%s", roles[s], ax->option);
                    va->sets[va->set_count++].value = hk_strdup(val);
                    hk_sb_printf(&desc, "%s%s.%s=%s", desc.len ? ", " : "", roles[s],
                                 ax->option, val);
                    if (differs)
                        hk_sb_printf(&name, "%s%s=%s", name.len ? "+" : "", ax->option, val);
                }
            }
            free(digits);
            if (!name.len)
                hk_sb_add(&name, "base");
        }
        if (!desc.len)
            hk_sb_add(&desc, "the base pipeline");
        va->name = name.s;
        va->desc = desc.s;
    }
    for (size_t v = 0; v < nv && !rc; v++) {
        if (!e->given_count && !valid_variant_name(vs[v].name)) {
            /* a value such as a path: fall back to the variant's number */
            free(vs[v].name);
            vs[v].name = hk_sprintf("v%zu", v + 1);
        }
        for (size_t w = 0; w < v && !rc; w++)
            if (!strcmp(vs[v].name, vs[w].name)) {
                hk_diag(HK_LOG_ERROR, "%s: two variants are named '%s' (%s; %s)", e->path,
                        vs[v].name, vs[w].desc, vs[v].desc);
                rc = 1;
            }
    }
    *out = vs;
    *count = nv;
    return rc;
}

static void free_variants(variant *vs, size_t n)
{
    for (size_t v = 0; v < n; v++) {
        free(vs[v].name);
        free(vs[v].desc);
        free(vs[v].ids);
        free_kvs(vs[v].sets, vs[v].set_count);
    }
    free(vs);
}

/* ---- metrics ------------------------------------------------------------------------------ */

static int is_time_name(const char *metric)
{
    return !strcmp(metric, "wall_s") || !strcmp(metric, "cpu_s") ||
           !strcmp(metric, "peak_rss_kb");
}

/* Resolves a metric as written (ROLE.metric, LABEL.metric, ID.metric of a base or variant
 * stage, run.wall_s) to its table name "role.metric"; NULL with a message naming the file,
 * line and column. */
static char *resolve_metric(const experiment *e, const metric_spec *ms, const hk_pipeline *pl,
                            char *const *roles, const variant *vs, size_t nv, char **err)
{
    const char *n = ms->name;
    if (!strcmp(n, "wall_s") || !strcmp(n, "peak_rss_kb"))
        return hk_sprintf("run.%s", n);
    if (!strcmp(n, "run.wall_s") || !strcmp(n, "run.peak_rss_kb"))
        return hk_strdup(n);
    const char *opt = NULL;
    long s = stage_of_key(pl, roles, n, &opt);
    /* A variant's own stage id names its role too. */
    for (size_t v = 0; v < nv && s < 0; v++)
        for (size_t i = 0; i < pl->stage_count && s < 0; i++) {
            size_t len = vs[v].ids[i] ? strlen(vs[v].ids[i]) : 0;
            if (len && !strncmp(n, vs[v].ids[i], len) && n[len] == '.') {
                s = (long)i;
                opt = n + len + 1;
            }
        }
    if (s >= 0 && *opt)
        return hk_sprintf("%s.%s", roles[s], opt);
    /* Suggest the closest role.metric spelling: the roles with the metric part kept. */
    const char *dot = strrchr(n, '.');
    char **cands = hk_xcalloc(pl->stage_count + 1, sizeof *cands);
    for (size_t i = 0; i < pl->stage_count; i++)
        cands[i] = hk_sprintf("%s.%s", roles[i], dot ? dot + 1 : "wall_s");
    char *sug = suggest_msg(n, cands, pl->stage_count);
    char *rl = roles_list(roles, pl->stage_count);
    *err = hk_sprintf("%s:%d:%d: unknown metric '%s': it names no stage of '%s' (roles: %s; "
                      "metrics are ROLE.metric, or run.wall_s and run.peak_rss_kb)%s",
                      e->path, ms->line, ms->col, n, pl->path, rl, sug);
    free(sug);
    free(rl);
    for (size_t i = 0; i < pl->stage_count; i++)
        free(cands[i]);
    free(cands);
    return NULL;
}

/* What the stages that fill a metric's role across the variants declare (ABI 1.2): 0 when
 * every stage that declares metrics declares it, or some stage declares none (it cannot be
 * checked; older plugins), with its direction and unit; -1 with a message when none does. */
static int check_declared(const experiment *e, const metric_spec *ms, const char *table_name,
                          const hk_pipeline *pl, const hk_registry *reg, char *const *roles,
                          const variant *vs, size_t nv, int *better, char **unit, char **err)
{
    const char *dot = strrchr(table_name, '.');
    size_t rl = (size_t)(dot - table_name);
    if (!strncmp(table_name, "run.", 4) || is_time_name(dot + 1))
        return 0;
    long s = -1;
    for (size_t i = 0; i < pl->stage_count && s < 0; i++)
        if (strlen(roles[i]) == rl && !strncmp(roles[i], table_name, rl))
            s = (long)i;
    if (s < 0)
        return 0;
    const char *metric = table_name + rl + 1;
    int undeclared = 0, found = 0;
    hk_strbuf ids = {0}, names = {0};
    hk_sb_add(&ids, "");
    hk_sb_add(&names, "");
    char **cands = NULL;
    size_t nc = 0, cap = 0;
    for (size_t v = 0; v < nv; v++) {
        const char *id = vs[v].ids[s] ? vs[v].ids[s] : pl->stages[s].id;
        if (strstr(ids.s, id))
            continue; /* the same stage in another variant */
        hk_sb_printf(&ids, "%s%s", ids.len ? ", " : "", id);
        const hk_stage_ref *ref = hk_registry_find(reg, id);
        if (!ref || !ref->stage->metric_count) {
            undeclared = 1;
            continue;
        }
        for (uint32_t k = 0; k < ref->stage->metric_count; k++) {
            const hk_metric_spec *m = &ref->stage->metrics[k];
            if (!found && !fnmatch(m->name, metric, 0)) {
                found = 1;
                *better = m->better == HK_BETTER_LOWER ? -1 : m->better == HK_BETTER_HIGHER;
                *unit = hk_strdup(m->unit ? m->unit : "");
            }
            if (!strstr(names.s, m->name)) {
                hk_sb_printf(&names, "%s%s", names.len ? ", " : "", m->name);
                hk_grow(&cands, &cap, nc + 1, sizeof *cands);
                cands[nc++] = hk_sprintf("%s.%s", roles[s], m->name);
            }
        }
    }
    int rc = 0;
    if (!found && !undeclared) {
        /* a declared name that starts with what was written is the likeliest meaning */
        char *sug = NULL;
        for (size_t i = 0; i < nc && !sug; i++)
            if (!strncmp(cands[i], table_name, strlen(table_name)) && !strchr(cands[i], '*'))
                sug = hk_sprintf("; did you mean '%s'?", cands[i]);
        if (!sug)
            sug = suggest_msg(ms->name, cands, nc);
        char *sug2 = !*sug ? suggest_msg(table_name, cands, nc) : hk_strdup(sug);
        *err = hk_sprintf("%s:%d:%d: unknown metric '%s': no variant's stage in the role '%s' "
                          "(%s) reports '%s'; they declare %s, and every stage has wall_s and "
                          "cpu_s%s",
                          e->path, ms->line, ms->col, ms->name, roles[s], ids.s, metric,
                          names.s, sug2);
        free(sug);
        free(sug2);
        rc = -1;
    }
    for (size_t i = 0; i < nc; i++)
        free(cands[i]);
    free(cands);
    hk_sb_free(&ids);
    hk_sb_free(&names);
    return rc;
}

/* ---- rows to data ---------------------------------------------------------------------------- */

static double row_value(const hk_batch_row *r, const char *name)
{
    if (!r->status || strcmp(r->status, "ok"))
        return NAN;
    if (!strcmp(name, "run.wall_s"))
        return r->wall_s;
    if (!strcmp(name, "run.peak_rss_kb"))
        return r->peak_rss_kb > 0 ? (double)r->peak_rss_kb : NAN;
    for (size_t k = 0; k < r->value_count; k++)
        if (!strcmp(r->names[k], name))
            return r->values[k];
    return NAN;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* A metric's unit from an ok run's report ("" when none says). */
static char *metric_unit(const char *outdir, const char *job_id, const char *metric)
{
    const char *dot = strrchr(metric, '.');
    if (!dot)
        return hk_strdup("");
    if (is_time_name(dot + 1))
        return hk_strdup(!strcmp(dot + 1, "peak_rss_kb") ? "kB" : "s");
    char *p = hk_sprintf("%s/%s/.hanimkit/report.json", outdir, job_id);
    char *text = hk_read_text(p);
    free(p);
    char *unit = NULL;
    if (text) {
        /* "name": {"value": ..., "unit": "mm"}: the report's own layout */
        char *key = hk_sprintf("\"%s\"", metric);
        const char *at = strstr(text, key);
        const char *u = at ? strstr(at, "\"unit\":") : NULL;
        if (u) {
            u += 7;
            while (*u == ' ')
                u++;
            if (*u == '"') {
                const char *q = strchr(u + 1, '"');
                if (q)
                    unit = hk_strndup(u + 1, (size_t)(q - u - 1));
            }
        }
        free(key);
        free(text);
    }
    return unit ? unit : hk_strdup("");
}

/* ---- the run ----------------------------------------------------------------------------- */

static char *body_dir_of(const hk_batch_job *b)
{
    for (size_t k = 0; k < b->input_count; k++)
        if (!strcmp(b->inputs[k].key, "mesh") && b->inputs[k].value)
            return hk_dirname(b->inputs[k].value);
    return b->input_count && b->inputs[0].value ? hk_dirname(b->inputs[0].value)
                                                : hk_strdup(".");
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
    if (base->data) {
        free(e.data);
        e.data = hk_strdup(base->data);
    }
    if (e.data && !hk_path_is_absolute(e.data)) {
        /* ${data} then stands in paths relative to the experiment file: make it absolute */
        char cwd[PATH_MAX];
        if (getcwd(cwd, sizeof cwd)) {
            char *abs = hk_path_join(cwd, e.data);
            free(e.data);
            e.data = abs;
        }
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
    size_t nstage = pl.stage_count;
    char **roles = hk_xcalloc(nstage + 1, sizeof *roles);
    for (size_t i = 0; i < nstage; i++)
        roles[i] = hk_stage_role(&pl, &reg, i);
    variant *vs = NULL;
    size_t nv = 0;
    int rc = make_variants(&e, &pl, &reg, roles, &vs, &nv);
    long baseline = e.given_count || e.axis_count ? 0 : -1;
    if (!rc && e.baseline) {
        baseline = -1;
        for (size_t v = 0; v < nv; v++)
            if (!strcmp(vs[v].name, e.baseline))
                baseline = (long)v;
        if (baseline < 0) {
            char **names = hk_xcalloc(nv + 1, sizeof *names);
            for (size_t v = 0; v < nv; v++)
                names[v] = vs[v].name;
            char *sug = suggest_msg(e.baseline, names, nv);
            hk_diag(HK_LOG_ERROR, "%s:%d:%d: baseline '%s' is not a variant%s", e.path,
                    e.baseline_line, e.baseline_col, e.baseline, sug);
            free(sug);
            free(names);
            rc = 1;
        }
    } else if (!rc && !e.given_count && e.axis_count) {
        /* the base pipeline's own variant, when the axes include it */
        for (size_t v = 0; v < nv; v++)
            if (!strcmp(vs[v].name, "base"))
                baseline = (long)v;
        if (nv > 1 && strcmp(vs[baseline].name, "base"))
            baseline = -1; /* no variant is the base: compare every pair */
    }
    /* Metrics, checked before anything runs. */
    hk_exp_metric *mets = hk_xcalloc(e.metric_count + 1, sizeof *mets);
    size_t nm = 0;
    for (size_t m = 0; m < e.metric_count && !rc; m++) {
        char *name = resolve_metric(&e, &e.metrics[m], &pl, roles, vs, nv, &err);
        if (!name) {
            hk_diag(HK_LOG_ERROR, "%s", err);
            free(err);
            rc = 1;
            break;
        }
        const char *dot = strrchr(name, '.');
        int declared_better = 0;
        char *unit = NULL;
        if (check_declared(&e, &e.metrics[m], name, &pl, &reg, roles, vs, nv, &declared_better,
                           &unit, &err) != 0) {
            hk_diag(HK_LOG_ERROR, "%s", err);
            free(err);
            free(name);
            rc = 1;
            break;
        }
        mets[nm].name = name;
        mets[nm].unit = unit;
        mets[nm].is_time = is_time_name(dot + 1);
        mets[nm].better = e.metrics[m].better ? e.metrics[m].better
                          : mets[nm].is_time  ? -1
                                              : declared_better;
        nm++;
    }
    /* Bodies. */
    hk_batch_job *bodies = NULL;
    size_t nb = 0;
    char *manifest = NULL, *glob = NULL;
    for (int k = 0; k < 2 && !rc; k++) {
        const char *src = k ? e.glob : e.manifest;
        if (!src)
            continue;
        if (strstr(src, "${data}") && !e.data) {
            hk_diag(HK_LOG_ERROR, "%s: the bodies use ${data}, but neither the experiment's "
                                  "'data' nor --data DIR says where the data is",
                    e.path);
            rc = 1;
            break;
        }
        char *sub = replace_all(src, "${data}", e.data ? e.data : "");
        char *joined = hk_path_join(e.dir, sub);
        free(sub);
        if (k)
            glob = joined;
        else
            manifest = joined;
    }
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
    } else if (!rc && hk_batch_read_bodies(manifest, glob, &pl, &bodies, &nb, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s (the experiment's bodies%s%s)", err,
                e.data ? "; data folder " : "", e.data ? e.data : "");
        free(err);
        rc = 1;
    }
    free(manifest);
    free(glob);
    if (!rc && !nb) {
        hk_diag(HK_LOG_ERROR, "%s: no bodies", e.path);
        rc = 1;
    }
    /* bodies.set, per body, with its folder and id filled in; keys become role.option. */
    for (size_t b = 0; b < nb && !rc; b++) {
        hk_batch_job *bj = &bodies[b];
        bj->sets = hk_xrealloc(bj->sets, (bj->set_count + e.body_set_count + 1) * sizeof *bj->sets);
        char *dir = body_dir_of(bj);
        for (size_t k = 0; k < e.body_set_count && !rc; k++) {
            const char *opt;
            long s = stage_of_key(&pl, roles, e.body_sets[k].key, &opt);
            if (s < 0) {
                hk_diag(HK_LOG_ERROR, "%s: bodies.set: '%s' names no stage of '%s'", e.path,
                        e.body_sets[k].key, pl.path);
                rc = 1;
                break;
            }
            char *v1 = replace_all(e.body_sets[k].value, "${body_dir}", dir);
            char *v2 = replace_all(v1, "${body}", bj->id);
            char *v3 = replace_all(v2, "${data}", e.data ? e.data : "");
            bj->sets[bj->set_count].key = hk_sprintf("%s.%s", roles[s], opt);
            bj->sets[bj->set_count++].value = v3;
            free(v1);
            free(v2);
        }
        bj->inputs = hk_xrealloc(bj->inputs, (bj->input_count + e.body_input_count + 1) *
                                                 sizeof *bj->inputs);
        for (size_t k = 0; k < e.body_input_count; k++) {
            char *v1 = replace_all(e.body_inputs[k].value, "${body_dir}", dir);
            char *v2 = replace_all(v1, "${body}", bj->id);
            char *v3 = replace_all(v2, "${data}", e.data ? e.data : "");
            bj->inputs[bj->input_count].key = hk_strdup(e.body_inputs[k].key);
            bj->inputs[bj->input_count++].value = hk_path_join(e.dir, v3);
            free(v1);
            free(v2);
            free(v3);
        }
        free(dir);
    }
    /* Per-body option overrides given by stage id or label (manifest columns, synthetic
     * seeds) follow the role labels of the derived pipelines. */
    for (size_t b = 0; b < nb && !rc; b++)
        for (size_t k = 0; k < bodies[b].set_count; k++) {
            const char *opt;
            long s = stage_of_key(&pl, roles, bodies[b].sets[k].key, &opt);
            if (s >= 0) {
                char *key = hk_sprintf("%s.%s", roles[s], opt);
                free(bodies[b].sets[k].key);
                bodies[b].sets[k].key = key;
            }
        }
    /* --set on the command line, likewise keyed by role */
    hk_kv *cli_sets = hk_xcalloc(base->set_count + 1, sizeof *cli_sets);
    for (size_t k = 0; k < base->set_count; k++) {
        const char *opt;
        long s = stage_of_key(&pl, roles, base->sets[k].key, &opt);
        cli_sets[k].key =
            s >= 0 ? hk_sprintf("%s.%s", roles[s], opt) : hk_strdup(base->sets[k].key);
        cli_sets[k].value = hk_strdup(base->sets[k].value);
    }
    size_t reps = (size_t)e.repeats;
    if (!rc && (double)nv * (double)nb * (double)reps > 1000000) {
        hk_diag(HK_LOG_ERROR, "%s: %zu variants x %zu bodies x %zu repeats is too many runs",
                e.path, nv, nb, reps);
        rc = 1;
    }
    char *vdir = hk_sprintf("%s/variants", base->outdir);
    if (!rc && hk_mkdirs(vdir) != 0) {
        hk_diag(HK_LOG_ERROR, "cannot create '%s'", vdir);
        rc = 1;
    }
    size_t nj = rc ? 0 : nv * nb * reps;
    hk_batch_job *jobs = hk_xcalloc(nj + 1, sizeof *jobs);
    size_t *job_slot = hk_xcalloc(nj + 1, sizeof *job_slot); /* (r * nv + v) * nb + b */
    char **vpipes = hk_xcalloc(nv + 1, sizeof *vpipes);
    char **versions = hk_xcalloc(nv + 1, sizeof *versions);
    hk_strbuf table = {0};
    hk_sb_add(&table, "variant\tchanges\tpipeline\n");
    for (size_t v = 0; v < nv && !rc; v++) {
        char *yaml = derived_pipeline(&pl, &reg, roles, vs[v].ids);
        vpipes[v] = hk_sprintf("%s/%s.yaml", vdir, vs[v].name);
        if (hk_write_file_atomic(vpipes[v], yaml, strlen(yaml)) != 0) {
            hk_diag(HK_LOG_ERROR, "cannot write '%s'", vpipes[v]);
            rc = 1;
        }
        free(yaml);
        hk_sb_printf(&table, "%s\t%s\t%s\n", vs[v].name, vs[v].desc, vpipes[v]);
        /* Check the variant's pipeline with the first body before the batch starts. */
        hk_pipeline vp;
        char *verr = NULL;
        if (!rc && hk_pipeline_load(vpipes[v], &vp, &verr) == 0) {
            versions[v] = hk_batch_stage_versions(&vp, &reg);
            size_t nall = vs[v].set_count + bodies[0].set_count + base->set_count;
            hk_kv *all = hk_xcalloc(nall + 1, sizeof *all);
            memcpy(all, cli_sets, base->set_count * sizeof *all);
            memcpy(all + base->set_count, vs[v].sets, vs[v].set_count * sizeof *all);
            memcpy(all + base->set_count + vs[v].set_count, bodies[0].sets,
                   bodies[0].set_count * sizeof *all);
            hk_plan plan;
            hk_plan_request req = {bodies[0].inputs, bodies[0].input_count, all, nall,
                                   base->outdir, 0};
            if (hk_plan_build(&plan, &vp, &reg, &req, &verr) != 0) {
                hk_diag(HK_LOG_ERROR, "variant %s: %s", vs[v].name, verr);
                rc = 1;
            }
            hk_plan_free(&plan);
            free(all);
            hk_pipeline_free(&vp);
        } else if (!rc) {
            hk_diag(HK_LOG_ERROR, "variant %s: %s", vs[v].name, verr);
            rc = 1;
        }
        free(verr);
    }
    /* The run order: each round of repeats is a seeded random permutation of every variant x
     * body, so load on the machine spreads over all variants instead of reading as a
     * difference between them. */
    uint64_t rng = (uint64_t)e.seed;
    size_t *perm = hk_xcalloc(nv * nb + 1, sizeof *perm);
    hk_strbuf order = {0};
    hk_sb_add(&order, "position\trepeat\tvariant\tbody\trun\n");
    for (size_t r = 0, k = 0; r < reps && !rc; r++) {
        for (size_t i = 0; i < nv * nb; i++)
            perm[i] = i;
        for (size_t i = nv * nb; i > 1; i--) {
            size_t j = (size_t)((double)(hk_splitmix64(&rng) >> 11) * 0x1.0p-53 * (double)i);
            size_t t = perm[i - 1];
            perm[i - 1] = perm[j < i ? j : i - 1];
            perm[j < i ? j : i - 1] = t;
        }
        for (size_t i = 0; i < nv * nb; i++, k++) {
            size_t v = perm[i] / nb, b = perm[i] % nb;
            hk_batch_job *j = &jobs[k];
            job_slot[k] = (r * nv + v) * nb + b;
            j->id = reps > 1 ? hk_sprintf("runs/%s/%s/r%zu", vs[v].name, bodies[b].id, r + 1)
                             : hk_sprintf("runs/%s/%s", vs[v].name, bodies[b].id);
            j->pipeline = hk_strdup(vpipes[v]);
            j->versions = hk_strdup(versions[v]);
            j->inputs = hk_xcalloc(bodies[b].input_count + 1, sizeof *j->inputs);
            for (size_t q = 0; q < bodies[b].input_count; q++) {
                j->inputs[q].key = hk_strdup(bodies[b].inputs[q].key);
                j->inputs[q].value = hk_strdup(bodies[b].inputs[q].value);
            }
            j->input_count = bodies[b].input_count;
            size_t nset = base->set_count + vs[v].set_count + bodies[b].set_count;
            j->sets = hk_xcalloc(nset + 1, sizeof *j->sets);
            const hk_kv *lists[3] = {cli_sets, vs[v].sets, bodies[b].sets};
            size_t counts[3] = {base->set_count, vs[v].set_count, bodies[b].set_count};
            for (int l = 0; l < 3; l++)
                for (size_t q = 0; q < counts[l]; q++) {
                    j->sets[j->set_count].key = hk_strdup(lists[l][q].key);
                    j->sets[j->set_count++].value = hk_strdup(lists[l][q].value);
                }
            hk_sb_printf(&order, "%zu\t%zu\t%s\t%s\t%s\n", k + 1, r + 1, vs[v].name,
                         bodies[b].id, j->id);
        }
    }
    free(perm);
    if (!rc) {
        char *tp = hk_sprintf("%s/variants.tsv", base->outdir);
        char *op = hk_sprintf("%s/order.tsv", base->outdir);
        if (hk_write_file_atomic(tp, table.s, table.len) ||
            hk_write_file_atomic(op, order.s, order.len)) {
            hk_diag(HK_LOG_ERROR, "cannot write into '%s'", base->outdir);
            rc = 1;
        }
        free(tp);
        free(op);
    }
    hk_sb_free(&table);
    hk_sb_free(&order);
    hk_batch_row *rows = NULL;
    int brc = 0;
    if (!rc) {
        hk_diag(HK_LOG_INFO, "experiment %s: %zu variants x %zu bodies x %zu repeats = %zu runs, "
                             "in a random order (seed %ld, order.tsv)",
                e.name ? e.name : e.path, nv, nb, reps, nj, e.seed);
        brc = hk_batch_run_jobs(base, jobs, nj, &rows);
    }
    if (!rc && rows) {
        /* Without a metrics list: every stage's time and every metric a run reported. */
        if (!nm) {
            size_t cap = 0;
            for (size_t i = 0; i < nj; i++)
                for (size_t k = 0; k < rows[i].value_count; k++) {
                    int seen = 0;
                    for (size_t q = 0; q < nm && !seen; q++)
                        seen = !strcmp(mets[q].name, rows[i].names[k]);
                    if (!seen) {
                        hk_grow(&mets, &cap, nm + 1, sizeof *mets);
                        const char *dot = strrchr(rows[i].names[k], '.');
                        memset(&mets[nm], 0, sizeof *mets);
                        mets[nm].name = hk_strdup(rows[i].names[k]);
                        mets[nm].is_time = dot && is_time_name(dot + 1);
                        mets[nm].better = mets[nm].is_time ? -1 : 0;
                        metric_spec probe = {mets[nm].name, 0, 0, 0};
                        int db = 0;
                        char *derr = NULL;
                        if (dot && !mets[nm].is_time &&
                            check_declared(&e, &probe, mets[nm].name, &pl, &reg, roles, vs, nv,
                                           &db, &mets[nm].unit, &derr) == 0)
                            mets[nm].better = db;
                        free(derr);
                        nm++;
                    }
                }
        }
        size_t cells = nm * nv * nb;
        hk_exp_data d = {0};
        d.name = e.name ? e.name : e.path;
        d.description = e.description;
        d.pipeline = e.pipeline;
        d.outdir = base->outdir;
        d.nv = nv;
        d.nb = nb;
        d.nm = nm;
        d.repeats = reps;
        d.variants = hk_xcalloc(nv + 1, sizeof *d.variants);
        d.variant_desc = hk_xcalloc(nv + 1, sizeof *d.variant_desc);
        for (size_t v = 0; v < nv; v++) {
            d.variants[v] = vs[v].name;
            d.variant_desc[v] = vs[v].desc;
        }
        d.bodies = hk_xcalloc(nb + 1, sizeof *d.bodies);
        for (size_t b = 0; b < nb; b++)
            d.bodies[b] = bodies[b].id;
        d.metrics = mets;
        d.value = hk_xcalloc(cells + 1, sizeof *d.value);
        d.spread = hk_xcalloc(cells + 1, sizeof *d.spread);
        d.ok = hk_xcalloc(nv * nb + 1, 1);
        d.baseline = baseline;
        d.seed = (uint64_t)e.seed;
        d.resamples = 10000;
        d.level = 0.95;
        const hk_batch_row **by_slot = hk_xcalloc(nv * nb * reps + 1, sizeof *by_slot);
        const char **job_of_slot = hk_xcalloc(nv * nb * reps + 1, sizeof *job_of_slot);
        for (size_t k = 0; k < nj; k++) {
            by_slot[job_slot[k]] = &rows[k];
            job_of_slot[job_slot[k]] = jobs[k].id;
        }
        for (size_t v = 0; v < nv; v++)
            for (size_t b = 0; b < nb; b++) {
                int all_ok = 1;
                for (size_t r = 0; r < reps; r++) {
                    const hk_batch_row *row = by_slot[(r * nv + v) * nb + b];
                    all_ok &= row && row->status && !strcmp(row->status, "ok");
                }
                d.ok[v * nb + b] = (unsigned char)all_ok;
            }
        double *rv = hk_xcalloc(reps + 1, sizeof *rv);
        for (size_t m = 0; m < nm; m++) {
            for (size_t v = 0; v < nv; v++)
                for (size_t b = 0; b < nb; b++) {
                    size_t cell = (m * nv + v) * nb + b, n = 0;
                    for (size_t r = 0; r < reps; r++) {
                        const hk_batch_row *row = by_slot[(r * nv + v) * nb + b];
                        double x = row ? row_value(row, mets[m].name) : NAN;
                        if (isfinite(x))
                            rv[n++] = x;
                    }
                    d.value[cell] = NAN;
                    d.spread[cell] = NAN;
                    if (!n)
                        continue;
                    if (mets[m].is_time) {
                        qsort(rv, n, sizeof *rv, cmp_double);
                        d.value[cell] = hk_quantile_sorted(rv, n, 0.5);
                        d.spread[cell] = n > 1 ? rv[n - 1] - rv[0] : NAN;
                    } else {
                        /* Quality metrics are deterministic: the first repeat's value. */
                        d.value[cell] = rv[0];
                        for (size_t r = 1; r < n; r++)
                            if (rv[r] != rv[0]) {
                                hk_diag(HK_LOG_WARN, "%s: %s differs between repeats of %s/%s "
                                                     "(%g, %g): the stage is not deterministic",
                                        e.path, mets[m].name, vs[v].name, bodies[b].id, rv[0],
                                        rv[r]);
                                break;
                            }
                    }
                }
            /* The unit the runs reported (it may follow an option), else the declared one. */
            for (size_t s = 0; s < nv * nb * reps; s++)
                if (by_slot[s] && isfinite(row_value(by_slot[s], mets[m].name))) {
                    char *u = metric_unit(base->outdir, job_of_slot[s], mets[m].name);
                    if (*u || !mets[m].unit) {
                        free(mets[m].unit);
                        mets[m].unit = u;
                    } else {
                        free(u);
                    }
                    break;
                }
            if (!mets[m].unit)
                mets[m].unit = hk_strdup("");
            int reported = 0;
            for (size_t c = m * nv * nb; c < (m + 1) * nv * nb && !reported; c++)
                reported = isfinite(d.value[c]);
            if (!reported)
                hk_diag(HK_LOG_WARN, "%s: no run reported the metric '%s'", e.path,
                        mets[m].name);
        }
        free(rv);
        if (hk_exp_write_results(&d, base->quiet) != 0)
            rc = 1;
        free(by_slot);
        free(job_of_slot);
        free(d.variants);
        free(d.variant_desc);
        free(d.bodies);
        free(d.value);
        free(d.spread);
        free(d.ok);
    }
    if (rows)
        hk_batch_rows_free(rows, nj);
    for (size_t m = 0; m < nm; m++) {
        free(mets[m].name);
        free(mets[m].unit);
    }
    free(mets);
    for (size_t v = 0; v < nv; v++) {
        free(vpipes[v]);
        free(versions[v]);
    }
    free(vpipes);
    free(versions);
    free(vdir);
    free(job_slot);
    free_kvs(cli_sets, base->set_count);
    hk_batch_jobs_free(jobs, nj);
    hk_batch_jobs_free(bodies, nb);
    free_variants(vs, nv);
    for (size_t i = 0; i < nstage; i++)
        free(roles[i]);
    free(roles);
    hk_registry_free(&reg);
    hk_pipeline_free(&pl);
    free_experiment(&e);
    return rc ? rc : brc;
}
