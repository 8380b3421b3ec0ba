/* Strict JSON reader into a flat node array (see hkp_json.h). */
#include "hkp_json.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct jp {
    const char *s;
    size_t len, pos;
    size_t line_start;
    uint32_t line;
    hkp_json_doc *d;
    char *err;
    size_t err_size;
    int rc; /* 0, -1 syntax, -2 memory */
} jp;

static int fail(jp *p, const char *what)
{
    if (!p->rc) {
        p->rc = -1;
        snprintf(p->err, p->err_size, "line %u, column %zu: %s", p->line,
                 p->pos - p->line_start + 1, what);
    }
    return -1;
}

static int nomem(jp *p)
{
    if (!p->rc) {
        p->rc = -2;
        snprintf(p->err, p->err_size, "out of memory");
    }
    return -2;
}

static int peek(const jp *p)
{
    return p->pos < p->len ? (unsigned char)p->s[p->pos] : -1;
}

static void ws(jp *p)
{
    while (p->pos < p->len) {
        char c = p->s[p->pos];
        if (c == '\n') {
            p->line++;
            p->line_start = p->pos + 1;
        } else if (c != ' ' && c != '\t' && c != '\r')
            break;
        p->pos++;
    }
}

static uint32_t node_new(jp *p, uint32_t type)
{
    hkp_json_doc *d = p->d;
    if (d->node_count == d->node_cap) {
        if (d->node_cap >= UINT32_MAX / 2 - 1) {
            nomem(p);
            return HKP_JSON_NONE;
        }
        uint32_t cap = d->node_cap ? 2 * d->node_cap : 64;
        hkp_json_node *n = realloc(d->nodes, (size_t)cap * sizeof *n);
        if (!n) {
            nomem(p);
            return HKP_JSON_NONE;
        }
        d->nodes = n;
        d->node_cap = cap;
    }
    uint32_t i = d->node_count++;
    hkp_json_node *n = &d->nodes[i];
    memset(n, 0, sizeof *n);
    n->type = type;
    n->line = p->line;
    n->first = n->next = n->key = HKP_JSON_NONE;
    return i;
}

static int pool_add(jp *p, const char *b, size_t n)
{
    hkp_json_doc *d = p->d;
    if (d->pool_len + n + 1 > d->pool_cap) {
        size_t cap = d->pool_cap ? d->pool_cap : 4096;
        while (d->pool_len + n + 1 > cap)
            cap *= 2;
        if (cap > UINT32_MAX)
            return nomem(p);
        char *q = realloc(d->pool, cap);
        if (!q)
            return nomem(p);
        d->pool = q;
        d->pool_cap = cap;
    }
    memcpy(d->pool + d->pool_len, b, n);
    d->pool_len += n;
    return 0;
}

static int hex4(jp *p, unsigned *out)
{
    unsigned v = 0;
    for (int k = 0; k < 4; k++) {
        int c = peek(p);
        v <<= 4;
        if (c >= '0' && c <= '9')
            v |= (unsigned)(c - '0');
        else if (c >= 'a' && c <= 'f')
            v |= (unsigned)(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F')
            v |= (unsigned)(c - 'A' + 10);
        else
            return fail(p, "expected 4 hex digits after \\u");
        p->pos++;
    }
    *out = v;
    return 0;
}

static int put_utf8(jp *p, unsigned cp)
{
    char b[4];
    size_t n;
    if (cp < 0x80) {
        b[0] = (char)cp;
        n = 1;
    } else if (cp < 0x800) {
        b[0] = (char)(0xC0 | (cp >> 6));
        b[1] = (char)(0x80 | (cp & 0x3F));
        n = 2;
    } else if (cp < 0x10000) {
        b[0] = (char)(0xE0 | (cp >> 12));
        b[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        b[2] = (char)(0x80 | (cp & 0x3F));
        n = 3;
    } else {
        b[0] = (char)(0xF0 | (cp >> 18));
        b[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
        b[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
        b[3] = (char)(0x80 | (cp & 0x3F));
        n = 4;
    }
    return pool_add(p, b, n);
}

/* A string at p->pos (which is '"') into the pool; *off and *n receive where and how long. */
static int parse_string(jp *p, uint32_t *off, uint32_t *n)
{
    if (peek(p) != '"')
        return fail(p, "expected a string");
    p->pos++;
    size_t start = p->d->pool_len;
    for (;;) {
        size_t run = p->pos;
        while (p->pos < p->len && p->s[p->pos] != '"' && p->s[p->pos] != '\\' &&
               (unsigned char)p->s[p->pos] >= 0x20)
            p->pos++;
        if (p->pos > run && pool_add(p, p->s + run, p->pos - run))
            return -2;
        int c = peek(p);
        if (c < 0)
            return fail(p, "unterminated string");
        if (c < 0x20)
            return fail(p, "control character in a string (escape it)");
        p->pos++;
        if (c == '"')
            break;
        c = peek(p);
        p->pos++;
        char e;
        switch (c) {
        case '"': e = '"'; break;
        case '\\': e = '\\'; break;
        case '/': e = '/'; break;
        case 'b': e = '\b'; break;
        case 'f': e = '\f'; break;
        case 'n': e = '\n'; break;
        case 'r': e = '\r'; break;
        case 't': e = '\t'; break;
        case 'u': {
            unsigned cp;
            if (hex4(p, &cp))
                return -1;
            if (cp >= 0xD800 && cp < 0xDC00) {
                unsigned lo;
                if (peek(p) != '\\' || p->pos + 1 >= p->len || p->s[p->pos + 1] != 'u')
                    return fail(p, "expected a low surrogate \\uDC00-\\uDFFF");
                p->pos += 2;
                if (hex4(p, &lo))
                    return -1;
                if (lo < 0xDC00 || lo > 0xDFFF)
                    return fail(p, "expected a low surrogate \\uDC00-\\uDFFF");
                cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            } else if (cp >= 0xDC00 && cp < 0xE000)
                return fail(p, "lone low surrogate");
            if (put_utf8(p, cp))
                return -2;
            continue;
        }
        default:
            p->pos--;
            return fail(p, "invalid escape (expected \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u)");
        }
        if (pool_add(p, &e, 1))
            return -2;
    }
    size_t len = p->d->pool_len - start;
    if (pool_add(p, "", 1))
        return -2;
    if (len > UINT32_MAX)
        return nomem(p);
    *off = (uint32_t)start;
    *n = (uint32_t)len;
    return 0;
}

static int parse_number(jp *p, double *out)
{
    size_t s = p->pos;
    if (peek(p) == '-')
        p->pos++;
    int c = peek(p);
    if (c == '0')
        p->pos++;
    else if (c >= '1' && c <= '9')
        while ((c = peek(p)) >= '0' && c <= '9')
            p->pos++;
    else
        return fail(p, "expected a digit");
    if (peek(p) == '.') {
        p->pos++;
        if (!((c = peek(p)) >= '0' && c <= '9'))
            return fail(p, "expected a digit after the decimal point");
        while ((c = peek(p)) >= '0' && c <= '9')
            p->pos++;
    }
    if (peek(p) == 'e' || peek(p) == 'E') {
        p->pos++;
        if (peek(p) == '+' || peek(p) == '-')
            p->pos++;
        if (!((c = peek(p)) >= '0' && c <= '9'))
            return fail(p, "expected a digit in the exponent");
        while ((c = peek(p)) >= '0' && c <= '9')
            p->pos++;
    }
    char buf[64];
    size_t n = p->pos - s;
    if (n >= sizeof buf) {
        /* Long literals are rare; strtod still needs a terminated copy. */
        char *b = malloc(n + 1);
        if (!b)
            return nomem(p);
        memcpy(b, p->s + s, n);
        b[n] = 0;
        *out = strtod(b, NULL);
        free(b);
    } else {
        memcpy(buf, p->s + s, n);
        buf[n] = 0;
        *out = strtod(buf, NULL);
    }
    return 0;
}

static int literal(jp *p, const char *word)
{
    size_t n = strlen(word);
    if (p->len - p->pos < n || memcmp(p->s + p->pos, word, n))
        return fail(p, "expected a value (object, array, string, number, true, false or null)");
    p->pos += n;
    return 0;
}

static uint32_t parse_value(jp *p, int depth);

/* Appends child to parent's list; *last tracks the tail. */
static void link_child(jp *p, uint32_t parent, uint32_t *last, uint32_t child)
{
    hkp_json_node *n = p->d->nodes;
    if (*last == HKP_JSON_NONE)
        n[parent].first = child;
    else
        n[*last].next = child;
    *last = child;
    n[parent].count++;
}

static uint32_t parse_container(jp *p, int depth, int object)
{
    if (depth >= HKP_JSON_MAX_DEPTH) {
        fail(p, "nesting too deep");
        return HKP_JSON_NONE;
    }
    uint32_t self = node_new(p, object ? HKP_JSON_OBJECT : HKP_JSON_ARRAY);
    if (self == HKP_JSON_NONE)
        return self;
    p->pos++; /* '{' or '[' */
    char close = object ? '}' : ']';
    uint32_t last = HKP_JSON_NONE;
    ws(p);
    if (peek(p) == close) {
        p->pos++;
        return self;
    }
    for (;;) {
        uint32_t key = HKP_JSON_NONE, klen = 0;
        ws(p);
        if (object) {
            if (peek(p) != '"') {
                fail(p, "expected a member name (a string)");
                return HKP_JSON_NONE;
            }
            if (parse_string(p, &key, &klen))
                return HKP_JSON_NONE;
            ws(p);
            if (peek(p) != ':') {
                fail(p, "expected ':' after the member name");
                return HKP_JSON_NONE;
            }
            p->pos++;
            ws(p);
        }
        uint32_t v = parse_value(p, depth + 1);
        if (v == HKP_JSON_NONE)
            return v;
        p->d->nodes[v].key = key;
        link_child(p, self, &last, v);
        ws(p);
        int c = peek(p);
        if (c == ',') {
            p->pos++;
            continue;
        }
        if (c == close) {
            p->pos++;
            return self;
        }
        fail(p, object ? "expected ',' or '}'" : "expected ',' or ']'");
        return HKP_JSON_NONE;
    }
}

static uint32_t parse_value(jp *p, int depth)
{
    ws(p);
    int c = peek(p);
    uint32_t i;
    switch (c) {
    case '{':
        return parse_container(p, depth, 1);
    case '[':
        return parse_container(p, depth, 0);
    case '"': {
        i = node_new(p, HKP_JSON_STRING);
        if (i == HKP_JSON_NONE)
            return i;
        uint32_t off, n;
        if (parse_string(p, &off, &n))
            return HKP_JSON_NONE;
        p->d->nodes[i].str = off;
        p->d->nodes[i].str_len = n;
        return i;
    }
    case 't':
    case 'f':
    case 'n':
        i = node_new(p, c == 't' ? HKP_JSON_TRUE : c == 'f' ? HKP_JSON_FALSE : HKP_JSON_NULL);
        if (i == HKP_JSON_NONE ||
            literal(p, c == 't' ? "true" : c == 'f' ? "false" : "null"))
            return HKP_JSON_NONE;
        return i;
    default:
        if (c == '-' || (c >= '0' && c <= '9')) {
            i = node_new(p, HKP_JSON_NUMBER);
            double v;
            if (i == HKP_JSON_NONE || parse_number(p, &v))
                return HKP_JSON_NONE;
            p->d->nodes[i].number = v;
            return i;
        }
        fail(p, c < 0 ? "unexpected end of input, expected a value"
                      : "expected a value (object, array, string, number, true, false or null)");
        return HKP_JSON_NONE;
    }
}

int hkp_json_parse(const char *text, size_t len, hkp_json_doc *doc, char *err, size_t err_size)
{
    memset(doc, 0, sizeof *doc);
    char dummy[1];
    jp p = {text, len, 0, 0, 1, doc, err ? err : dummy, err ? err_size : sizeof dummy, 0};
    if (p.err_size)
        p.err[0] = 0;
    if (len && memchr(text, 0, len)) {
        p.pos = (size_t)((const char *)memchr(text, 0, len) - text);
        for (size_t k = 0; k < p.pos; k++)
            if (text[k] == '\n') {
                p.line++;
                p.line_start = k + 1;
            }
        fail(&p, "NUL byte in the text");
        return -1;
    }
    /* A UTF-8 byte order mark is tolerated. */
    if (len >= 3 && !memcmp(text, "\xEF\xBB\xBF", 3))
        p.pos = p.line_start = 3;
    uint32_t root = parse_value(&p, 0);
    if (root != HKP_JSON_NONE) {
        ws(&p);
        if (p.pos < p.len)
            fail(&p, "unexpected text after the value");
    }
    return p.rc;
}

void hkp_json_free(hkp_json_doc *doc)
{
    free(doc->nodes);
    free(doc->pool);
    memset(doc, 0, sizeof *doc);
}

const hkp_json_node *hkp_json_get(const hkp_json_doc *d, const hkp_json_node *obj,
                                  const char *key)
{
    if (!obj || obj->type != HKP_JSON_OBJECT)
        return NULL;
    for (const hkp_json_node *c = hkp_json_first(d, obj); c; c = hkp_json_next(d, c))
        if (!strcmp(d->pool + c->key, key))
            return c;
    return NULL;
}

const hkp_json_node *hkp_json_index(const hkp_json_doc *d, const hkp_json_node *arr, uint32_t i)
{
    if (!arr || (arr->type != HKP_JSON_ARRAY && arr->type != HKP_JSON_OBJECT) || i >= arr->count)
        return NULL;
    const hkp_json_node *c = hkp_json_first(d, arr);
    while (i-- && c)
        c = hkp_json_next(d, c);
    return c;
}
