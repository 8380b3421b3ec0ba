/* Helpers over libyaml documents: typed access with file:line:column errors. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "hk_yaml.h"

int hk_y_fail(hk_yctx *c, const yaml_node_t *n, const char *fmt, ...)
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

const char *hk_y_kind(const yaml_node_t *n)
{
    switch (n->type) {
    case YAML_SCALAR_NODE: return "a scalar";
    case YAML_SEQUENCE_NODE: return "a list";
    case YAML_MAPPING_NODE: return "a mapping";
    default: return "nothing";
    }
}

const char *hk_y_scalar(const yaml_node_t *n)
{
    return (const char *)n->data.scalar.value;
}

int hk_y_expect(hk_yctx *c, const yaml_node_t *n, yaml_node_type_t t, const char *what)
{
    if (n->type == t)
        return 0;
    return hk_y_fail(c, n, "expected %s, found %s", what, hk_y_kind(n));
}

int hk_y_valid_name(const char *s)
{
    if (!*s)
        return 0;
    for (; *s; s++)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_'))
            return 0;
    return 1;
}

/* Fails on a key outside `known`, suggesting the nearest. */
int hk_y_check_keys(hk_yctx *c, const yaml_node_t *map, const char *const *known, size_t n,
                      const char *where)
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        if (hk_y_expect(c, k, YAML_SCALAR_NODE, "a key"))
            return -1;
        int found = 0;
        for (size_t i = 0; i < n; i++)
            found |= !strcmp(hk_y_scalar(k), known[i]);
        for (yaml_node_pair_t *q = map->data.mapping.pairs.start; q < p; q++) {
            yaml_node_t *k2 = yaml_document_get_node(c->doc, q->key);
            if (k2->type == YAML_SCALAR_NODE && !strcmp(hk_y_scalar(k2), hk_y_scalar(k)))
                return hk_y_fail(c, k, "duplicate key '%s' in %s", hk_y_scalar(k), where);
        }
        if (!found) {
            const char *s = hk_suggest(hk_y_scalar(k), known, n);
            hk_strbuf list = {0};
            for (size_t i = 0; i < n; i++)
                hk_sb_printf(&list, "%s%s", i ? ", " : "", known[i]);
            int rc = s ? hk_y_fail(c, k, "unknown key '%s' in %s (did you mean '%s'?)", hk_y_scalar(k),
                                 where, s)
                       : hk_y_fail(c, k, "unknown key '%s' in %s; expected one of: %s", hk_y_scalar(k),
                                 where, list.s);
            hk_sb_free(&list);
            return rc;
        }
    }
    return 0;
}

yaml_node_t *hk_y_get(hk_yctx *c, const yaml_node_t *map, const char *key)
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top;
         p++) {
        yaml_node_t *k = yaml_document_get_node(c->doc, p->key);
        if (k->type == YAML_SCALAR_NODE && !strcmp(hk_y_scalar(k), key))
            return yaml_document_get_node(c->doc, p->value);
    }
    return NULL;
}

int hk_y_get_string(hk_yctx *c, const yaml_node_t *map, const char *key, char **out)
{
    yaml_node_t *v = hk_y_get(c, map, key);
    if (!v)
        return 0;
    if (hk_y_expect(c, v, YAML_SCALAR_NODE, "a string"))
        return -1;
    *out = hk_strdup(hk_y_scalar(v));
    return 0;
}

