/* Pipeline files: YAML read with libyaml's document API, so every node keeps its position. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "hk_core.h"
#include "hk_yaml.h"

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

static int parse_io(hk_yctx *c, const yaml_node_t *map, int is_input, hk_pl_io **out, size_t *count)
{
    if (hk_y_expect(c, map, YAML_MAPPING_NODE, is_input ? "a mapping of input names"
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
        if (hk_y_expect(c, k, YAML_SCALAR_NODE, "a name"))
            return -1;
        if (!hk_y_valid_name(hk_y_scalar(k)))
            return hk_y_fail(c, k, "%s name '%s' must use only a-z, 0-9 and _",
                           is_input ? "input" : "output", hk_y_scalar(k));
        for (size_t i = 0; i < *count; i++)
            if (!strcmp(io[i].name, hk_y_scalar(k)))
                return hk_y_fail(c, k, "duplicate %s '%s'", is_input ? "input" : "output",
                               hk_y_scalar(k));
        hk_pl_io *e = &io[(*count)++];
        e->name = hk_strdup(hk_y_scalar(k));
        e->line = (int)k->start_mark.line + 1;
        e->col = (int)k->start_mark.column + 1;
        e->required = 0;
        if (v->type == YAML_SCALAR_NODE) {
            if (*hk_y_scalar(v))
                e->value = hk_strdup(hk_y_scalar(v));
        } else if (v->type == YAML_MAPPING_NODE) {
            static const char *const in_keys[] = {"default", "required", "help"};
            static const char *const out_keys[] = {"path", "help"};
            if (hk_y_check_keys(c, v, is_input ? in_keys : out_keys, is_input ? 3 : 2,
                           is_input ? "an input" : "an output"))
                return -1;
            if (hk_y_get_string(c, v, is_input ? "default" : "path", &e->value) ||
                hk_y_get_string(c, v, "help", &e->help))
                return -1;
            yaml_node_t *r = is_input ? hk_y_get(c, v, "required") : NULL;
            if (r) {
                if (r->type != YAML_SCALAR_NODE || parse_bool(hk_y_scalar(r), &e->required))
                    return hk_y_fail(c, r, "expected true or false for 'required'");
            }
        } else {
            return hk_y_fail(c, v, "expected a path or a mapping for %s '%s', found %s",
                           is_input ? "input" : "output", e->name, hk_y_kind(v));
        }
        if (!is_input && !e->value)
            return hk_y_fail(c, v, "output '%s' needs a path (relative to the output folder)",
                           e->name);
        if (is_input && e->value && e->required)
            e->required = 0;
    }
    return 0;
}

static int parse_stage(hk_yctx *c, const yaml_node_t *n, hk_pl_stage *st)
{
    if (hk_y_expect(c, n, YAML_MAPPING_NODE, "a stage (a mapping with 'id' and 'options')"))
        return -1;
    static const char *const keys[] = {"id", "label", "if", "unless", "options"};
    if (hk_y_check_keys(c, n, keys, 5, "a stage"))
        return -1;
    st->line = (int)n->start_mark.line + 1;
    st->col = (int)n->start_mark.column + 1;
    yaml_node_t *id = hk_y_get(c, n, "id");
    if (!id)
        return hk_y_fail(c, n, "a stage needs an 'id', for example 'id: simplify.qem'");
    if (hk_y_expect(c, id, YAML_SCALAR_NODE, "a stage id"))
        return -1;
    st->id = hk_strdup(hk_y_scalar(id));
    st->line = (int)id->start_mark.line + 1;
    st->col = (int)id->start_mark.column + 1;
    if (hk_y_get_string(c, n, "label", &st->label) || hk_y_get_string(c, n, "if", &st->cond_if) ||
        hk_y_get_string(c, n, "unless", &st->cond_unless))
        return -1;
    if (!st->label)
        st->label = hk_strdup(st->id);
    yaml_node_t *opts = hk_y_get(c, n, "options");
    if (!opts)
        return 0;
    if (opts->type == YAML_SCALAR_NODE && !*hk_y_scalar(opts))
        return 0; /* "options:" with nothing */
    if (hk_y_expect(c, opts, YAML_MAPPING_NODE, "a mapping of option names to values"))
        return -1;
    size_t cnt = (size_t)(opts->data.mapping.pairs.top - opts->data.mapping.pairs.start);
    st->options = hk_xcalloc(cnt, sizeof *st->options);
    for (yaml_node_pair_t *p = opts->data.mapping.pairs.start; p < opts->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        yaml_node_t *v = yaml_document_get_node(c->doc, p->value);
        if (hk_y_expect(c, k, YAML_SCALAR_NODE, "an option name"))
            return -1;
        for (size_t i = 0; i < st->option_count; i++)
            if (!strcmp(st->options[i].name, hk_y_scalar(k)))
                return hk_y_fail(c, k, "option '%s' is given twice", hk_y_scalar(k));
        if (v->type != YAML_SCALAR_NODE)
            return hk_y_fail(c, v, "expected a single value for option '%s', found %s", hk_y_scalar(k),
                           hk_y_kind(v));
        hk_pl_option *o = &st->options[st->option_count++];
        o->name = hk_strdup(hk_y_scalar(k));
        o->value = hk_strdup(hk_y_scalar(v));
        o->line = (int)v->start_mark.line + 1;
        o->col = (int)v->start_mark.column + 1;
    }
    return 0;
}

static int parse_root(hk_yctx *c, const yaml_node_t *root, hk_pipeline *pl)
{
    if (!root)
        return hk_y_fail(c, NULL, "the file is empty; expected a pipeline mapping with "
                                "'hanimkit: 1' and 'stages'");
    if (hk_y_expect(c, root, YAML_MAPPING_NODE, "a pipeline mapping (hanimkit, name, stages, ...)"))
        return -1;
    static const char *const keys[] = {"hanimkit", "name", "description", "inputs", "outputs",
                                       "stages"};
    if (hk_y_check_keys(c, root, keys, 6, "the pipeline"))
        return -1;
    yaml_node_t *ver = hk_y_get(c, root, "hanimkit");
    if (!ver)
        return hk_y_fail(c, root, "missing 'hanimkit: 1' (the pipeline format version)");
    if (ver->type != YAML_SCALAR_NODE || strcmp(hk_y_scalar(ver), "1") != 0)
        return hk_y_fail(c, ver, "unsupported pipeline format version; expected 'hanimkit: 1'");
    if (hk_y_get_string(c, root, "name", &pl->name) ||
        hk_y_get_string(c, root, "description", &pl->description))
        return -1;
    yaml_node_t *in = hk_y_get(c, root, "inputs");
    if (in && !(in->type == YAML_SCALAR_NODE && !*hk_y_scalar(in)) &&
        parse_io(c, in, 1, &pl->inputs, &pl->input_count))
        return -1;
    yaml_node_t *out = hk_y_get(c, root, "outputs");
    if (out && !(out->type == YAML_SCALAR_NODE && !*hk_y_scalar(out)) &&
        parse_io(c, out, 0, &pl->outputs, &pl->output_count))
        return -1;
    yaml_node_t *stages = hk_y_get(c, root, "stages");
    if (!stages)
        return hk_y_fail(c, root, "missing 'stages' (the list of stages to run)");
    if (hk_y_expect(c, stages, YAML_SEQUENCE_NODE, "a list of stages"))
        return -1;
    size_t n = (size_t)(stages->data.sequence.items.top - stages->data.sequence.items.start);
    if (n == 0)
        return hk_y_fail(c, stages, "'stages' is empty; expected at least one stage");
    pl->stages = hk_xcalloc(n, sizeof *pl->stages);
    for (yaml_node_item_t *it = stages->data.sequence.items.start;
         it < stages->data.sequence.items.top; it++) {
        hk_pl_stage *st = &pl->stages[pl->stage_count++];
        if (parse_stage(c, yaml_document_get_node(c->doc, *it), st))
            return -1;
        for (size_t i = 0; i + 1 < pl->stage_count; i++)
            if (!strcmp(pl->stages[i].label, st->label))
                return hk_y_fail(c, yaml_document_get_node(c->doc, *it),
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
    hk_yctx c = {name, &doc, NULL};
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
                rc = hk_y_fail(&c, yaml_document_get_root_node(&extra),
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
