/* A small JSON reader for the host's own reports (run reports, batch summaries). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_jsonp.h"
#include "hk_core.h"

typedef struct jp {
    const char *s;
    const char *err;
    size_t pos;
    int depth;
} jp;

static void ws(jp *p)
{
    while (p->s[p->pos] == ' ' || p->s[p->pos] == '\t' || p->s[p->pos] == '\n' ||
           p->s[p->pos] == '\r')
        p->pos++;
}

static hk_jv *jv_new(hk_jv_type t)
{
    hk_jv *v = hk_xcalloc(1, sizeof *v);
    v->type = t;
    return v;
}

static hk_jv *parse_value(jp *p);

static char *parse_string(jp *p)
{
    if (p->s[p->pos] != '"') {
        p->err = "expected a string";
        return NULL;
    }
    p->pos++;
    hk_strbuf b = {0};
    hk_sb_add(&b, "");
    for (;;) {
        char c = p->s[p->pos];
        if (!c) {
            p->err = "unterminated string";
            hk_sb_free(&b);
            return NULL;
        }
        p->pos++;
        if (c == '"')
            break;
        if (c != '\\') {
            hk_sb_addn(&b, &c, 1);
            continue;
        }
        char e = p->s[p->pos++];
        char out = 0;
        switch (e) {
        case '"': out = '"'; break;
        case '\\': out = '\\'; break;
        case '/': out = '/'; break;
        case 'b': out = '\b'; break;
        case 'f': out = '\f'; break;
        case 'n': out = '\n'; break;
        case 'r': out = '\r'; break;
        case 't': out = '\t'; break;
        case 'u': {
            unsigned cp = 0;
            for (int i = 0; i < 4; i++) {
                char h = p->s[p->pos++];
                cp <<= 4;
                if (h >= '0' && h <= '9')
                    cp |= (unsigned)(h - '0');
                else if (h >= 'a' && h <= 'f')
                    cp |= (unsigned)(h - 'a' + 10);
                else if (h >= 'A' && h <= 'F')
                    cp |= (unsigned)(h - 'A' + 10);
                else {
                    p->err = "bad \\u escape";
                    hk_sb_free(&b);
                    return NULL;
                }
            }
            /* UTF-8 for the BMP; reports only escape control characters. */
            char u[4];
            size_t n = 0;
            if (cp < 0x80) {
                u[n++] = (char)cp;
            } else if (cp < 0x800) {
                u[n++] = (char)(0xc0 | (cp >> 6));
                u[n++] = (char)(0x80 | (cp & 0x3f));
            } else {
                u[n++] = (char)(0xe0 | (cp >> 12));
                u[n++] = (char)(0x80 | ((cp >> 6) & 0x3f));
                u[n++] = (char)(0x80 | (cp & 0x3f));
            }
            hk_sb_addn(&b, u, n);
            continue;
        }
        default:
            p->err = "bad escape";
            hk_sb_free(&b);
            return NULL;
        }
        hk_sb_addn(&b, &out, 1);
    }
    return b.s;
}

static void push(hk_jv *parent, hk_jv *child, char *key)
{
    if (parent->count == parent->cap) {
        parent->cap = parent->cap ? 2 * parent->cap : 8;
        parent->items = hk_xrealloc(parent->items, parent->cap * sizeof *parent->items);
        parent->keys = hk_xrealloc(parent->keys, parent->cap * sizeof *parent->keys);
    }
    parent->items[parent->count] = child;
    parent->keys[parent->count] = key;
    parent->count++;
}

static hk_jv *parse_container(jp *p, int is_obj)
{
    hk_jv *v = jv_new(is_obj ? HK_JV_OBJECT : HK_JV_ARRAY);
    p->pos++;
    ws(p);
    char close = is_obj ? '}' : ']';
    if (p->s[p->pos] == close) {
        p->pos++;
        return v;
    }
    for (;;) {
        ws(p);
        char *key = NULL;
        if (is_obj) {
            key = parse_string(p);
            if (!key)
                break;
            ws(p);
            if (p->s[p->pos] != ':') {
                p->err = "expected ':'";
                free(key);
                break;
            }
            p->pos++;
        }
        hk_jv *c = parse_value(p);
        if (!c) {
            free(key);
            break;
        }
        push(v, c, key);
        ws(p);
        if (p->s[p->pos] == ',') {
            p->pos++;
            continue;
        }
        if (p->s[p->pos] == close) {
            p->pos++;
            return v;
        }
        p->err = is_obj ? "expected ',' or '}'" : "expected ',' or ']'";
        break;
    }
    hk_jv_free(v);
    return NULL;
}

static hk_jv *parse_value(jp *p)
{
    ws(p);
    if (++p->depth > 200) {
        p->err = "nested too deeply";
        return NULL;
    }
    hk_jv *v = NULL;
    char c = p->s[p->pos];
    if (c == '{' || c == '[') {
        v = parse_container(p, c == '{');
    } else if (c == '"') {
        char *s = parse_string(p);
        if (s) {
            v = jv_new(HK_JV_STRING);
            v->str = s;
        }
    } else if (!strncmp(p->s + p->pos, "true", 4) || !strncmp(p->s + p->pos, "false", 5)) {
        v = jv_new(HK_JV_BOOL);
        v->num = c == 't';
        p->pos += c == 't' ? 4 : 5;
    } else if (!strncmp(p->s + p->pos, "null", 4)) {
        v = jv_new(HK_JV_NULL);
        p->pos += 4;
    } else {
        char *end;
        double d = strtod(p->s + p->pos, &end);
        if (end == p->s + p->pos) {
            p->err = "expected a value";
        } else {
            v = jv_new(HK_JV_NUMBER);
            v->num = d;
            p->pos = (size_t)(end - p->s);
        }
    }
    p->depth--;
    return v;
}

hk_jv *hk_jv_parse(const char *text, char **err)
{
    jp p = {text, NULL, 0, 0};
    hk_jv *v = parse_value(&p);
    if (v) {
        ws(&p);
        if (p.s[p.pos]) {
            p.err = "trailing characters";
            hk_jv_free(v);
            v = NULL;
        }
    }
    if (!v && err)
        *err = hk_sprintf("offset %zu: %s", p.pos, p.err ? p.err : "invalid JSON");
    return v;
}

void hk_jv_free(hk_jv *v)
{
    if (!v)
        return;
    for (size_t i = 0; i < v->count; i++) {
        hk_jv_free(v->items[i]);
        if (v->keys)
            free(v->keys[i]);
    }
    free(v->items);
    free(v->keys);
    free(v->str);
    free(v);
}

const hk_jv *hk_jv_get(const hk_jv *obj, const char *key)
{
    if (!obj || obj->type != HK_JV_OBJECT)
        return NULL;
    for (size_t i = 0; i < obj->count; i++)
        if (!strcmp(obj->keys[i], key))
            return obj->items[i];
    return NULL;
}

const char *hk_jv_str(const hk_jv *v)
{
    return v && v->type == HK_JV_STRING ? v->str : NULL;
}

double hk_jv_num(const hk_jv *v, double fallback)
{
    return v && (v->type == HK_JV_NUMBER || v->type == HK_JV_BOOL) ? v->num : fallback;
}
