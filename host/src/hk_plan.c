/* Resolving a pipeline against the plugins and the command line, before anything runs. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hk_core.h"

static const char *input_value(const hk_plan *p, const char *name, int *known)
{
    for (size_t i = 0; i < p->input_count; i++) {
        if (!strcmp(p->inputs[i].key, name)) {
            *known = 1;
            return p->inputs[i].value;
        }
    }
    *known = 0;
    return NULL;
}

/* Expands ${input.X}, ${output.X}, ${outdir} and ${pipeline_dir}. */
static char *substitute(const hk_plan *p, const char *text, int active, char **why)
{
    hk_strbuf b = {0};
    hk_sb_add(&b, "");
    const char *s = text;
    while (*s) {
        const char *v = strstr(s, "${");
        if (!v) {
            hk_sb_add(&b, s);
            break;
        }
        hk_sb_addn(&b, s, (size_t)(v - s));
        const char *close = strchr(v, '}');
        if (!close) {
            *why = hk_sprintf("unterminated '${' in '%s'", text);
            hk_sb_free(&b);
            return NULL;
        }
        char *name = hk_strndup(v + 2, (size_t)(close - v - 2));
        if (!strncmp(name, "input.", 6)) {
            int known;
            const char *val = input_value(p, name + 6, &known);
            if (!known) {
                *why = hk_sprintf("'${%s}' names no input of this pipeline", name);
            } else if (!val && active) {
                *why = hk_sprintf("'${%s}' is used but no '%s' input was given (-i %s=PATH)",
                                  name, name + 6, name + 6);
            }
            hk_sb_add(&b, val ? val : "");
        } else if (!strncmp(name, "output.", 7)) {
            const hk_pl_io *o = NULL;
            for (size_t i = 0; i < p->pl->output_count; i++)
                if (!strcmp(p->pl->outputs[i].name, name + 7))
                    o = &p->pl->outputs[i];
            if (!o) {
                *why = hk_sprintf("'${%s}' names no output of this pipeline", name);
            } else {
                char *full = hk_path_join(p->outdir, o->value);
                hk_sb_add(&b, full);
                free(full);
            }
        } else if (!strcmp(name, "outdir")) {
            hk_sb_add(&b, p->outdir);
        } else if (!strcmp(name, "pipeline_dir")) {
            hk_sb_add(&b, p->pl->dir);
        } else {
            *why = hk_sprintf("unknown variable '${%s}'; expected ${input.NAME}, ${output.NAME}, "
                              "${outdir} or ${pipeline_dir}",
                              name);
        }
        free(name);
        if (*why) {
            hk_sb_free(&b);
            return NULL;
        }
        s = close + 1;
    }
    return b.s;
}

static int cond_input(const hk_plan *p, const hk_pl_stage *st, const char *name, int *given,
                      char **err)
{
    int known;
    const char *v = input_value(p, name, &known);
    if (!known) {
        *err = hk_sprintf("%s:%d:%d: stage '%s' has a condition on '%s', which is not an input "
                          "of this pipeline",
                          p->pl->path, st->line, st->col, st->label, name);
        return -1;
    }
    *given = v != NULL;
    return 0;
}

void hk_plan_free(hk_plan *plan)
{
    for (size_t i = 0; i < plan->input_count; i++) {
        free(plan->inputs[i].key);
        free(plan->inputs[i].value);
    }
    free(plan->inputs);
    for (size_t i = 0; i < plan->stage_count; i++) {
        hk_plan_stage *s = &plan->stages[i];
        if (s->options && s->ref)
            for (uint32_t k = 0; k < s->ref->stage->option_count; k++)
                free(s->options[k].value);
        free(s->options);
    }
    free(plan->stages);
    free(plan->outdir);
    memset(plan, 0, sizeof *plan);
}

static int find_set_stage(const hk_plan *plan, const char *key, size_t *stage, const char **opt)
{
    /* The longest label that prefixes the key wins: labels such as "simplify.qem" hold dots. */
    size_t best_len = 0;
    int found = 0;
    for (size_t i = 0; i < plan->stage_count; i++) {
        const char *label = plan->stages[i].src->label;
        size_t len = strlen(label);
        if (!strncmp(key, label, len) && key[len] == '.' && len > best_len) {
            best_len = len;
            *stage = i;
            *opt = key + len + 1;
            found = 1;
        }
    }
    return found;
}

int hk_plan_build(hk_plan *plan, const hk_pipeline *pl, const hk_registry *reg,
                  const hk_plan_request *req, char **err)
{
    memset(plan, 0, sizeof *plan);
    *err = NULL;
    plan->pl = pl;
    plan->reg = reg;
    plan->outdir = hk_strdup(req->outdir && *req->outdir ? req->outdir : "out");

    /* Inputs: the command line overrides the pipeline's defaults. */
    plan->input_count = pl->input_count;
    plan->inputs = hk_xcalloc(pl->input_count + 1, sizeof *plan->inputs);
    for (size_t i = 0; i < pl->input_count; i++) {
        plan->inputs[i].key = hk_strdup(pl->inputs[i].name);
        if (pl->inputs[i].value)
            plan->inputs[i].value = hk_path_join(pl->dir, pl->inputs[i].value);
    }
    for (size_t k = 0; k < req->input_count; k++) {
        size_t i = 0;
        while (i < pl->input_count && strcmp(pl->inputs[i].name, req->inputs[k].key))
            i++;
        if (i == pl->input_count) {
            const char **names = hk_xmalloc((pl->input_count + 1) * sizeof *names);
            hk_strbuf list = {0};
            hk_sb_add(&list, "");
            for (size_t j = 0; j < pl->input_count; j++) {
                names[j] = pl->inputs[j].name;
                hk_sb_printf(&list, "%s%s", j ? ", " : "", names[j]);
            }
            const char *s = hk_suggest(req->inputs[k].key, names, pl->input_count);
            if (s)
                *err = hk_sprintf("-i %s: the pipeline has no input '%s' (did you mean '%s'?)",
                                  req->inputs[k].key, req->inputs[k].key, s);
            else
                *err = hk_sprintf("-i %s: the pipeline has no input '%s'; its inputs are: %s",
                                  req->inputs[k].key, req->inputs[k].key,
                                  pl->input_count ? list.s : "(none)");
            free(names);
            hk_sb_free(&list);
            return 1;
        }
        free(plan->inputs[i].value);
        plan->inputs[i].value = hk_strdup(req->inputs[k].value);
    }
    for (size_t i = 0; i < pl->input_count; i++)
        if (pl->inputs[i].required && !plan->inputs[i].value) {
            *err = hk_sprintf("the pipeline needs the input '%s'%s%s%s: give it with -i %s=PATH",
                              pl->inputs[i].name, pl->inputs[i].help ? " (" : "",
                              pl->inputs[i].help ? pl->inputs[i].help : "",
                              pl->inputs[i].help ? ")" : "", pl->inputs[i].name);
            return 1;
        }

    /* Stages: ids, conditions, option names and values. */
    plan->stage_count = pl->stage_count;
    plan->stages = hk_xcalloc(pl->stage_count, sizeof *plan->stages);
    for (size_t i = 0; i < pl->stage_count; i++) {
        const hk_pl_stage *st = &pl->stages[i];
        hk_plan_stage *ps = &plan->stages[i];
        ps->src = st;
        ps->ref = hk_registry_find(reg, st->id);
        if (!ps->ref) {
            const char *s = hk_registry_suggest(reg, st->id);
            *err = s ? hk_sprintf("%s:%d:%d: unknown stage '%s' (did you mean '%s'?)", pl->path,
                                  st->line, st->col, st->id, s)
                     : hk_sprintf("%s:%d:%d: unknown stage '%s'; `hanimkit plugins` lists the "
                                  "stages there are",
                                  pl->path, st->line, st->col, st->id);
            return 1;
        }
        int active = 1, given;
        if (st->cond_if) {
            if (cond_input(plan, st, st->cond_if, &given, err))
                return 1;
            active &= given;
        }
        if (st->cond_unless) {
            if (cond_input(plan, st, st->cond_unless, &given, err))
                return 1;
            active &= !given;
        }
        ps->active = active;
        const hk_stage *sd = ps->ref->stage;
        ps->options = hk_xcalloc(sd->option_count + 1, sizeof *ps->options);
        for (uint32_t k = 0; k < sd->option_count; k++)
            ps->options[k].spec = &sd->options[k];
        for (size_t k = 0; k < st->option_count; k++) {
            const hk_pl_option *o = &st->options[k];
            uint32_t j = 0;
            while (j < sd->option_count && strcmp(sd->options[j].name, o->name))
                j++;
            if (j == sd->option_count) {
                const char **names = hk_xmalloc((sd->option_count + 1) * sizeof *names);
                for (uint32_t m = 0; m < sd->option_count; m++)
                    names[m] = sd->options[m].name;
                const char *s = hk_suggest(o->name, names, sd->option_count);
                free(names);
                *err = s ? hk_sprintf("%s:%d:%d: stage '%s' has no option '%s' (did you mean "
                                      "'%s'?)",
                                      pl->path, o->line, o->col, st->id, o->name, s)
                         : hk_sprintf("%s:%d:%d: stage '%s' has no option '%s'", pl->path,
                                      o->line, o->col, st->id, o->name);
                return 1;
            }
            ps->options[j].value = hk_strdup(o->value);
            ps->options[j].is_set = 1;
        }
    }
    for (size_t k = 0; k < req->set_count; k++) {
        size_t si = 0;
        const char *opt = NULL;
        if (!find_set_stage(plan, req->sets[k].key, &si, &opt)) {
            const char **labels = hk_xmalloc((plan->stage_count + 1) * sizeof *labels);
            for (size_t i = 0; i < plan->stage_count; i++)
                labels[i] = plan->stages[i].src->label;
            char *stage_part = hk_strdup(req->sets[k].key);
            char *dot = strrchr(stage_part, '.');
            if (dot)
                *dot = 0;
            const char *s = hk_suggest(stage_part, labels, plan->stage_count);
            *err = s ? hk_sprintf("--set %s: no stage '%s' in the pipeline (did you mean '%s'?)",
                                  req->sets[k].key, stage_part, s)
                     : hk_sprintf("--set %s: no stage '%s' in the pipeline; expected "
                                  "STAGE.OPTION=VALUE",
                                  req->sets[k].key, stage_part);
            free(stage_part);
            free(labels);
            return 1;
        }
        hk_plan_stage *ps = &plan->stages[si];
        const hk_stage *sd = ps->ref->stage;
        uint32_t j = 0;
        while (j < sd->option_count && strcmp(sd->options[j].name, opt))
            j++;
        if (j == sd->option_count) {
            const char **names = hk_xmalloc((sd->option_count + 1) * sizeof *names);
            for (uint32_t m = 0; m < sd->option_count; m++)
                names[m] = sd->options[m].name;
            const char *s = hk_suggest(opt, names, sd->option_count);
            free(names);
            *err = s ? hk_sprintf("--set %s: stage '%s' has no option '%s' (did you mean '%s'?)",
                                  req->sets[k].key, ps->src->label, opt, s)
                     : hk_sprintf("--set %s: stage '%s' has no option '%s'", req->sets[k].key,
                                  ps->src->label, opt);
            return 1;
        }
        free(ps->options[j].value);
        ps->options[j].value = hk_strdup(req->sets[k].value);
        ps->options[j].is_set = 2; /* from the command line */
    }

    /* Values: substitute, fill defaults, check types and ranges, paths. */
    uint32_t have = 0;
    for (size_t i = 0; i < plan->stage_count; i++) {
        hk_plan_stage *ps = &plan->stages[i];
        const hk_pl_stage *st = ps->src;
        const hk_stage *sd = ps->ref->stage;
        for (uint32_t k = 0; k < sd->option_count; k++) {
            hk_plan_option *po = &ps->options[k];
            const hk_option_spec *sp = po->spec;
            int line = st->line, col = st->col;
            for (size_t m = 0; m < st->option_count; m++)
                if (!strcmp(st->options[m].name, sp->name)) {
                    line = st->options[m].line;
                    col = st->options[m].col;
                }
            char *where = po->is_set == 2
                              ? hk_sprintf("--set %s.%s", st->label, sp->name)
                              : hk_sprintf("%s:%d:%d", pl->path, line, col);
            if (!po->value) {
                if (!sp->default_value) {
                    *err = hk_sprintf("%s: stage '%s' needs the option '%s' (%s)", where,
                                      st->label, sp->name, sp->help ? sp->help : "no default");
                    free(where);
                    return 1;
                }
                po->value = hk_strdup(sp->default_value);
            }
            char *why = NULL;
            char *subst = substitute(plan, po->value, ps->active, &why);
            if (!subst) {
                *err = hk_sprintf("%s: stage '%s' option '%s': %s", where, st->label, sp->name,
                                  why);
                free(why);
                free(where);
                return 1;
            }
            free(po->value);
            po->value = subst;
            if (sp->type == HK_OPT_OUTPUT && *po->value && !hk_path_is_absolute(po->value) &&
                !strstr(po->value, "${")) {
                /* Relative outputs land in OUTDIR, unless they already went through it. */
                size_t od = strlen(plan->outdir);
                if (strncmp(po->value, plan->outdir, od) || po->value[od] != '/') {
                    char *full = hk_path_join(plan->outdir, po->value);
                    free(po->value);
                    po->value = full;
                }
            }
            char *bad = ps->active || *po->value ? hk_option_check(sp, po->value, &po->i, &po->d)
                                                 : NULL;
            if (bad) {
                *err = hk_sprintf("%s: stage '%s' option '%s': %s", where, st->label, sp->name,
                                  bad);
                free(bad);
                free(where);
                return 1;
            }
            if (ps->active && req->check_paths && sp->type == HK_OPT_PATH) {
                struct stat sb;
                errno = 0;
                if (stat(po->value, &sb) != 0 || !S_ISREG(sb.st_mode)) {
                    *err = hk_sprintf("%s: stage '%s' option '%s': cannot read '%s': %s", where,
                                      st->label, sp->name, po->value,
                                      errno ? strerror(errno) : "not a regular file");
                    free(where);
                    return 1;
                }
            }
            free(where);
        }
        if (!ps->active)
            continue;
        uint32_t missing = sd->requires & ~have;
        if (missing) {
            char b1[128];
            *err = hk_sprintf("%s:%d:%d: stage '%s' needs %s, but no earlier stage provides it",
                              pl->path, st->line, st->col, st->label,
                              hk_slot_names(missing, b1, sizeof b1));
            return 1;
        }
        have |= sd->provides;
    }
    return 0;
}
