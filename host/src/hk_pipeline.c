/* Pipeline files: YAML read with libyaml's document API, so every node keeps its position. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "hk_core.h"

typedef struct pctx {
    const char *file;
    yaml_document_t *doc;
    char *err;
} pctx;

static int fail_at(pctx *c, const yaml_node_t *n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static int fail_at(pctx *c, const yaml_node_t *n, const char *fmt, ...)
{
    if (c->err)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    hk_strbuf b = {0};
    hk_sb_printf(&b, "%s:%zu:%zu: ", c->file, n ? n->start_mark.line + 1 : 1,
                 n ? n->start_mark.column + 1 : 1);
    char tmp[1024];
    vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    hk_sb_add(&b, tmp);
    c->err = b.s;
    return -1;
}

static const char *node_kind(const yaml_node_t *n)
{
    switch (n->type) {
    case YAML_SCALAR_NODE: return "a scalar";
    case YAML_SEQUENCE_NODE: return "a list";
    case YAML_MAPPING_NODE: return "a mapping";
    default: return "nothing";
    }
}

static const char *scalar(const yaml_node_t *n)
{
    return (const char *)n->data.scalar.value;
}

static int expect(pctx *c, const yaml_node_t *n, yaml_node_type_t t, const char *what)
{
    if (n->type == t)
        return 0;
    return fail_at(c, n, "expected %s, found %s", what, node_kind(n));
}

static int valid_name(const char *s)
{
    if (!*s)
        return 0;
    for (; *s; s++)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_'))
            return 0;
    return 1;
}

/* Fails on a key outside `known`, suggesting the nearest. */
static int check_keys(pctx *c, const yaml_node_t *map, const char *const *known, size_t n,
                      const char *where)
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        if (expect(c, k, YAML_SCALAR_NODE, "a key"))
            return -1;
        int found = 0;
        for (size_t i = 0; i < n; i++)
            found |= !strcmp(scalar(k), known[i]);
        for (yaml_node_pair_t *q = map->data.mapping.pairs.start; q < p; q++) {
            yaml_node_t *k2 = yaml_document_get_node(c->doc, q->key);
            if (k2->type == YAML_SCALAR_NODE && !strcmp(scalar(k2), scalar(k)))
                return fail_at(c, k, "duplicate key '%s' in %s", scalar(k), where);
        }
        if (!found) {
            const char *s = hk_suggest(scalar(k), known, n);
            hk_strbuf list = {0};
            for (size_t i = 0; i < n; i++)
                hk_sb_printf(&list, "%s%s", i ? ", " : "", known[i]);
            int rc = s ? fail_at(c, k, "unknown key '%s' in %s (did you mean '%s'?)", scalar(k),
                                 where, s)
                       : fail_at(c, k, "unknown key '%s' in %s; expected one of: %s", scalar(k),
                                 where, list.s);
            hk_sb_free(&list);
            return rc;
        }
    }
    return 0;
}

static yaml_node_t *get(pctx *c, const yaml_node_t *map, const char *key)
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        if (k->type == YAML_SCALAR_NODE && !strcmp(scalar(k), key))
            return yaml_document_get_node(c->doc, p->value);
    }
    return NULL;
}

static int get_string(pctx *c, const yaml_node_t *map, const char *key, char **out)
{
    yaml_node_t *v = get(c, map, key);
    if (!v)
        return 0;
    if (expect(c, v, YAML_SCALAR_NODE, "a string"))
        return -1;
    *out = hk_strdup(scalar(v));
    return 0;
}

static int parse_bool(const char *s, int *v)
{
    static const char *const t[] = {"true", "yes", "on", "1", "True", "TRUE", "Yes"};
    static const char *const f[] = {"false", "no", "off", "0", "False", "FALSE", "No"};
    for (size_t i = 0; i < 7; i++) {
        if (!strcmp(s, t[i])) {
            *v = 1;
            return 0;
        }
        if (!strcmp(s, f[i])) {
            *v = 0;
            return 0;
        }
    }
    return -1;
}

static int parse_io(pctx *c, const yaml_node_t *map, int is_input, hk_pl_io **out, size_t *count)
{
    if (expect(c, map, YAML_MAPPING_NODE, is_input ? "a mapping of input names"
                                                   : "a mapping of output names"))
        return -1;
    size_t n = (size_t)(map->data.mapping.pairs.top - map->data.mapping.pairs.start);
    hk_pl_io *io = hk_xcalloc(n, sizeof *io);
    *out = io;
    *count = 0;
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        yaml_node_t *v = yaml_document_get_node(c->doc, p->value);
        if (expect(c, k, YAML_SCALAR_NODE, "a name"))
            return -1;
        if (!valid_name(scalar(k)))
            return fail_at(c, k, "%s name '%s' must use only a-z, 0-9 and _",
                           is_input ? "input" : "output", scalar(k));
        for (size_t i = 0; i < *count; i++)
            if (!strcmp(io[i].name, scalar(k)))
                return fail_at(c, k, "duplicate %s '%s'", is_input ? "input" : "output",
                               scalar(k));
        hk_pl_io *e = &io[(*count)++];
        e->name = hk_strdup(scalar(k));
        e->line = (int)k->start_mark.line + 1;
        e->col = (int)k->start_mark.column + 1;
        e->required = 0;
        if (v->type == YAML_SCALAR_NODE) {
            if (*scalar(v))
                e->value = hk_strdup(scalar(v));
        } else if (v->type == YAML_MAPPING_NODE) {
            static const char *const in_keys[] = {"default", "required", "help"};
            static const char *const out_keys[] = {"path", "help"};
            if (check_keys(c, v, is_input ? in_keys : out_keys, is_input ? 3 : 2,
                           is_input ? "an input" : "an output"))
                return -1;
            if (get_string(c, v, is_input ? "default" : "path", &e->value) ||
                get_string(c, v, "help", &e->help))
                return -1;
            yaml_node_t *r = is_input ? get(c, v, "required") : NULL;
            if (r) {
                if (r->type != YAML_SCALAR_NODE || parse_bool(scalar(r), &e->required))
                    return fail_at(c, r, "expected true or false for 'required'");
            }
        } else {
            return fail_at(c, v, "expected a path or a mapping for %s '%s', found %s",
                           is_input ? "input" : "output", e->name, node_kind(v));
        }
        if (!is_input && !e->value)
            return fail_at(c, v, "output '%s' needs a path (relative to the output folder)",
                           e->name);
        if (is_input && e->value && e->required)
            e->required = 0;
    }
    return 0;
}

static int parse_stage(pctx *c, const yaml_node_t *n, hk_pl_stage *st)
{
    if (expect(c, n, YAML_MAPPING_NODE, "a stage (a mapping with 'id' and 'options')"))
        return -1;
    static const char *const keys[] = {"id", "label", "if", "unless", "options"};
    if (check_keys(c, n, keys, 5, "a stage"))
        return -1;
    st->line = (int)n->start_mark.line + 1;
    st->col = (int)n->start_mark.column + 1;
    yaml_node_t *id = get(c, n, "id");
    if (!id)
        return fail_at(c, n, "a stage needs an 'id', for example 'id: simplify.qem'");
    if (expect(c, id, YAML_SCALAR_NODE, "a stage id"))
        return -1;
    st->id = hk_strdup(scalar(id));
    st->line = (int)id->start_mark.line + 1;
    st->col = (int)id->start_mark.column + 1;
    if (get_string(c, n, "label", &st->label) || get_string(c, n, "if", &st->cond_if) ||
        get_string(c, n, "unless", &st->cond_unless))
        return -1;
    if (!st->label)
        st->label = hk_strdup(st->id);
    yaml_node_t *opts = get(c, n, "options");
    if (!opts)
        return 0;
    if (opts->type == YAML_SCALAR_NODE && !*scalar(opts))
        return 0; /* "options:" with nothing */
    if (expect(c, opts, YAML_MAPPING_NODE, "a mapping of option names to values"))
        return -1;
    size_t cnt = (size_t)(opts->data.mapping.pairs.top - opts->data.mapping.pairs.start);
    st->options = hk_xcalloc(cnt, sizeof *st->options);
    for (yaml_node_pair_t *p = opts->data.mapping.pairs.start; p < opts->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        yaml_node_t *v = yaml_document_get_node(c->doc, p->value);
        if (expect(c, k, YAML_SCALAR_NODE, "an option name"))
            return -1;
        for (size_t i = 0; i < st->option_count; i++)
            if (!strcmp(st->options[i].name, scalar(k)))
                return fail_at(c, k, "option '%s' is given twice", scalar(k));
        if (v->type != YAML_SCALAR_NODE)
            return fail_at(c, v, "expected a single value for option '%s', found %s", scalar(k),
                           node_kind(v));
        hk_pl_option *o = &st->options[st->option_count++];
        o->name = hk_strdup(scalar(k));
        o->value = hk_strdup(scalar(v));
        o->line = (int)v->start_mark.line + 1;
        o->col = (int)v->start_mark.column + 1;
    }
    return 0;
}

static int parse_root(pctx *c, const yaml_node_t *root, hk_pipeline *pl)
{
    if (!root)
        return fail_at(c, NULL, "the file is empty; expected a pipeline mapping with "
                                "'hanimkit: 1' and 'stages'");
    if (expect(c, root, YAML_MAPPING_NODE, "a pipeline mapping (hanimkit, name, stages, ...)"))
        return -1;
    static const char *const keys[] = {"hanimkit", "name", "description", "inputs", "outputs",
                                       "stages"};
    if (check_keys(c, root, keys, 6, "the pipeline"))
        return -1;
    yaml_node_t *ver = get(c, root, "hanimkit");
    if (!ver)
        return fail_at(c, root, "missing 'hanimkit: 1' (the pipeline format version)");
    if (ver->type != YAML_SCALAR_NODE || strcmp(scalar(ver), "1") != 0)
        return fail_at(c, ver, "unsupported pipeline format version; expected 'hanimkit: 1'");
    if (get_string(c, root, "name", &pl->name) ||
        get_string(c, root, "description", &pl->description))
        return -1;
    yaml_node_t *in = get(c, root, "inputs");
    if (in && !(in->type == YAML_SCALAR_NODE && !*scalar(in)) &&
        parse_io(c, in, 1, &pl->inputs, &pl->input_count))
        return -1;
    yaml_node_t *out = get(c, root, "outputs");
    if (out && !(out->type == YAML_SCALAR_NODE && !*scalar(out)) &&
        parse_io(c, out, 0, &pl->outputs, &pl->output_count))
        return -1;
    yaml_node_t *stages = get(c, root, "stages");
    if (!stages)
        return fail_at(c, root, "missing 'stages' (the list of stages to run)");
    if (expect(c, stages, YAML_SEQUENCE_NODE, "a list of stages"))
        return -1;
    size_t n = (size_t)(stages->data.sequence.items.top - stages->data.sequence.items.start);
    if (n == 0)
        return fail_at(c, stages, "'stages' is empty; expected at least one stage");
    pl->stages = hk_xcalloc(n, sizeof *pl->stages);
    for (yaml_node_item_t *it = stages->data.sequence.items.start;
         it < stages->data.sequence.items.top; it++) {
        hk_pl_stage *st = &pl->stages[pl->stage_count++];
        if (parse_stage(c, yaml_document_get_node(c->doc, *it), st))
            return -1;
        for (size_t i = 0; i + 1 < pl->stage_count; i++)
            if (!strcmp(pl->stages[i].label, st->label))
                return fail_at(c, yaml_document_get_node(c->doc, *it),
                               "two stages are labelled '%s'; give one a distinct 'label' so "
                               "--set can tell them apart",
                               st->label);
    }
    return 0;
}

static int parse_common(yaml_parser_t *parser, const char *name, hk_pipeline *pl, char **err)
{
    memset(pl, 0, sizeof *pl);
    pl->path = hk_strdup(name);
    pl->dir = hk_dirname(name);
    yaml_document_t doc;
    pctx c = {name, &doc, NULL};
    if (!yaml_parser_load(parser, &doc)) {
        *err = hk_sprintf("%s:%zu:%zu: %s%s%s", name, parser->problem_mark.line + 1,
                          parser->problem_mark.column + 1,
                          parser->problem ? parser->problem : "invalid YAML",
                          parser->context ? " " : "", parser->context ? parser->context : "");
        return -1;
    }
    int rc = parse_root(&c, yaml_document_get_root_node(&doc), pl);
    if (rc == 0) {
        /* A second document would be silently ignored; say so instead. */
        yaml_document_t extra;
        if (yaml_parser_load(parser, &extra)) {
            if (yaml_document_get_root_node(&extra))
                rc = fail_at(&c, yaml_document_get_root_node(&extra),
                             "a second YAML document; a pipeline file holds one");
            yaml_document_delete(&extra);
        }
    }
    yaml_document_delete(&doc);
    *err = c.err;
    return rc;
}

int hk_pipeline_load(const char *path, hk_pipeline *pl, char **err)
{
    *err = NULL;
    FILE *f = fopen(path, "rb");
    if (!f) {
        memset(pl, 0, sizeof *pl);
        *err = hk_sprintf("%s: cannot open the pipeline file: %s", path, strerror(errno));
        return -1;
    }
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    int rc = parse_common(&parser, path, pl, err);
    yaml_parser_delete(&parser);
    fclose(f);
    return rc;
}

int hk_pipeline_parse_string(const char *text, const char *name, hk_pipeline *pl, char **err)
{
    *err = NULL;
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, strlen(text));
    int rc = parse_common(&parser, name, pl, err);
    yaml_parser_delete(&parser);
    return rc;
}

void hk_pipeline_free(hk_pipeline *pl)
{
    for (size_t i = 0; i < pl->input_count; i++) {
        free(pl->inputs[i].name);
        free(pl->inputs[i].value);
        free(pl->inputs[i].help);
    }
    for (size_t i = 0; i < pl->output_count; i++) {
        free(pl->outputs[i].name);
        free(pl->outputs[i].value);
        free(pl->outputs[i].help);
    }
    for (size_t i = 0; i < pl->stage_count; i++) {
        hk_pl_stage *s = &pl->stages[i];
        free(s->id);
        free(s->label);
        free(s->cond_if);
        free(s->cond_unless);
        for (size_t k = 0; k < s->option_count; k++) {
            free(s->options[k].name);
            free(s->options[k].value);
        }
        free(s->options);
    }
    free(pl->inputs);
    free(pl->outputs);
    free(pl->stages);
    free(pl->path);
    free(pl->dir);
    free(pl->name);
    free(pl->description);
    memset(pl, 0, sizeof *pl);
}
