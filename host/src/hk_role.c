/* Stage roles and stage swaps (hk_role.h). */
#include <stdlib.h>
#include <string.h>

#include "hk_role.h"

static char *stage_kind(const hk_registry *reg, const char *id)
{
    const hk_stage_ref *ref = hk_registry_find(reg, id);
    if (ref && ref->stage->kind)
        return hk_strdup(ref->stage->kind);
    const char *dot = strchr(id, '.');
    return dot ? hk_strndup(id, (size_t)(dot - id)) : hk_strdup(id);
}

char *hk_stage_role(const hk_pipeline *pl, const hk_registry *reg, size_t i)
{
    const hk_pl_stage *st = &pl->stages[i];
    if (strcmp(st->label, st->id))
        return hk_strdup(st->label);
    char *kind = stage_kind(reg, st->id);
    int unique = 1;
    for (size_t k = 0; k < pl->stage_count && unique; k++) {
        if (k == i)
            continue;
        char *other = stage_kind(reg, pl->stages[k].id);
        unique = strcmp(other, kind) && strcmp(pl->stages[k].label, kind);
        free(other);
    }
    if (unique)
        return kind;
    free(kind);
    return hk_strdup(st->id);
}

long hk_role_find(const hk_pipeline *pl, char *const *roles, const char *name)
{
    for (size_t i = 0; i < pl->stage_count; i++)
        if (!strcmp(roles[i], name))
            return (long)i;
    for (size_t i = 0; i < pl->stage_count; i++)
        if (!strcmp(pl->stages[i].label, name))
            return (long)i;
    for (size_t i = 0; i < pl->stage_count; i++)
        if (!strcmp(pl->stages[i].id, name))
            return (long)i;
    return -1;
}

int hk_pipeline_swap_stage(hk_pipeline *pl, const hk_registry *reg, const char *name,
                           const char *new_id, char **dropped, char **err)
{
    *err = NULL;
    *dropped = NULL;
    char **roles = hk_xcalloc(pl->stage_count + 1, sizeof *roles);
    for (size_t i = 0; i < pl->stage_count; i++)
        roles[i] = hk_stage_role(pl, reg, i);
    long s = hk_role_find(pl, roles, name);
    const hk_stage_ref *ref = hk_registry_find(reg, new_id);
    if (s < 0) {
        const char *sug = hk_suggest(name, (const char *const *)roles, pl->stage_count);
        hk_strbuf b = {0};
        for (size_t i = 0; i < pl->stage_count; i++)
            hk_sb_printf(&b, "%s%s", i ? ", " : "", roles[i]);
        *err = hk_sprintf("%s: no stage fills the role '%s'%s%s%s (roles: %s)", pl->path, name,
                          sug ? "; did you mean '" : "", sug ? sug : "", sug ? "'?" : "", b.s);
        hk_sb_free(&b);
    } else if (!ref) {
        const char *sug = hk_registry_suggest(reg, new_id);
        *err = hk_sprintf("unknown stage '%s'%s%s%s (hanimkit plugins lists them)", new_id,
                          sug ? "; did you mean '" : "", sug ? sug : "", sug ? "'?" : "");
    }
    if (*err) {
        for (size_t i = 0; i < pl->stage_count; i++)
            free(roles[i]);
        free(roles);
        return -1;
    }
    hk_pl_stage *st = &pl->stages[s];
    free(st->label);
    st->label = roles[s];
    roles[s] = NULL;
    free(st->id);
    st->id = hk_strdup(new_id);
    hk_strbuf drop = {0};
    hk_sb_add(&drop, "");
    size_t keep = 0;
    for (size_t k = 0; k < st->option_count; k++) {
        int declared = 0;
        for (uint32_t q = 0; q < ref->stage->option_count; q++)
            declared |= !strcmp(ref->stage->options[q].name, st->options[k].name);
        if (declared) {
            st->options[keep++] = st->options[k];
        } else {
            hk_sb_printf(&drop, "%s%s", drop.len ? ", " : "", st->options[k].name);
            free(st->options[k].name);
            free(st->options[k].value);
        }
    }
    st->option_count = keep;
    *dropped = drop.s;
    for (size_t i = 0; i < pl->stage_count; i++)
        free(roles[i]);
    free(roles);
    return 0;
}
