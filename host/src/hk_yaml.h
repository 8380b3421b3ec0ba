/* hk_yaml.h - typed access to libyaml document nodes, with file:line:column errors. */
#ifndef HK_YAML_H
#define HK_YAML_H

#include <yaml.h>

#include "hk_core.h"

typedef struct hk_yctx {
    const char *file;
    yaml_document_t *doc;
    char *err; /* the first error, "file:line:col: message" */
} hk_yctx;

/* Records the first error at node n (NULL: 1:1) and returns -1. */
int hk_y_fail(hk_yctx *c, const yaml_node_t *n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
const char *hk_y_kind(const yaml_node_t *n);
const char *hk_y_scalar(const yaml_node_t *n);
int hk_y_expect(hk_yctx *c, const yaml_node_t *n, yaml_node_type_t t, const char *what);
int hk_y_valid_name(const char *s); /* [a-z0-9_]+ */
/* Fails on a duplicate key or one outside `known`, suggesting the nearest. */
int hk_y_check_keys(hk_yctx *c, const yaml_node_t *map, const char *const *known, size_t n,
                    const char *where);
yaml_node_t *hk_y_get(hk_yctx *c, const yaml_node_t *map, const char *key);
/* *out = malloc'd scalar of map[key]; 0 when absent, -1 (error set) when not a scalar. */
int hk_y_get_string(hk_yctx *c, const yaml_node_t *map, const char *key, char **out);

#endif
