/* A small, strict JSON reader (RFC 8259) for data files plugins read, such as MakeHuman's skin
 * weights. The whole document becomes a flat array of nodes (no per-node malloc): containers
 * link their children through first/next indices, strings live in one pool. Fuzz-safe: the
 * input is bounded by its length (an embedded NUL is an error), nesting is limited to
 * HKP_JSON_MAX_DEPTH, and every error names the line and column and what was expected.
 * Not for the host (host/src/hk_jsonp.c aborts on no memory; this one returns an error). */
#ifndef HKP_JSON_H
#define HKP_JSON_H

#include <stddef.h>
#include <stdint.h>

#define HKP_JSON_MAX_DEPTH 200
#define HKP_JSON_NONE UINT32_MAX

typedef enum hkp_json_type {
    HKP_JSON_NULL = 0,
    HKP_JSON_FALSE,
    HKP_JSON_TRUE,
    HKP_JSON_NUMBER,
    HKP_JSON_STRING,
    HKP_JSON_ARRAY,
    HKP_JSON_OBJECT,
} hkp_json_type;

typedef struct hkp_json_node {
    uint32_t type;  /* hkp_json_type */
    uint32_t line;  /* 1-based line where the value starts */
    uint32_t count; /* children of an array or object */
    uint32_t first; /* first child, or HKP_JSON_NONE */
    uint32_t next;  /* next sibling, or HKP_JSON_NONE */
    uint32_t key;   /* member of an object: offset of its key in the pool, else HKP_JSON_NONE */
    uint32_t str;   /* string: offset of its value in the pool */
    uint32_t str_len; /* string length in bytes (a string may contain \u0000) */
    double number;
} hkp_json_node;

typedef struct hkp_json_doc {
    hkp_json_node *nodes; /* node 0 is the root */
    uint32_t node_count, node_cap;
    char *pool; /* NUL-terminated strings (keys and values), UTF-8 */
    size_t pool_len, pool_cap;
} hkp_json_doc;

/* Parses text[0..len). Returns 0, -1 on a syntax error (err gets "line L, column C: ..."), or
 * -2 on no memory. doc is zeroed first; free it with hkp_json_free (also after a failure). */
int hkp_json_parse(const char *text, size_t len, hkp_json_doc *doc, char *err, size_t err_size);
void hkp_json_free(hkp_json_doc *doc);

static inline const hkp_json_node *hkp_json_at(const hkp_json_doc *d, uint32_t i)
{
    return i == HKP_JSON_NONE ? NULL : &d->nodes[i];
}
static inline const hkp_json_node *hkp_json_root(const hkp_json_doc *d)
{
    return d->node_count ? &d->nodes[0] : NULL;
}
static inline const hkp_json_node *hkp_json_first(const hkp_json_doc *d, const hkp_json_node *n)
{
    return n ? hkp_json_at(d, n->first) : NULL;
}
static inline const hkp_json_node *hkp_json_next(const hkp_json_doc *d, const hkp_json_node *n)
{
    return n ? hkp_json_at(d, n->next) : NULL;
}
static inline const char *hkp_json_key(const hkp_json_doc *d, const hkp_json_node *n)
{
    return n && n->key != HKP_JSON_NONE ? d->pool + n->key : NULL;
}
static inline const char *hkp_json_string(const hkp_json_doc *d, const hkp_json_node *n)
{
    return n && n->type == HKP_JSON_STRING ? d->pool + n->str : NULL;
}

/* The member of object obj named key (the first one when a key repeats), or NULL. */
const hkp_json_node *hkp_json_get(const hkp_json_doc *d, const hkp_json_node *obj,
                                  const char *key);
/* The i-th element of an array (or member of an object), or NULL. */
const hkp_json_node *hkp_json_index(const hkp_json_doc *d, const hkp_json_node *arr, uint32_t i);

#endif
