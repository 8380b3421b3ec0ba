/* PLY reader and writer (ascii, binary_little_endian, binary_big_endian). The body is decoded
 * from one in-memory buffer with per-property offsets, with fast paths for the common layouts. */
#include "hk_io.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { T_I8, T_U8, T_I16, T_U16, T_I32, T_U32, T_F32, T_F64, T_COUNT };
static const uint8_t type_size[T_COUNT] = {1, 1, 2, 2, 4, 4, 4, 8};
static const char *const type_names[T_COUNT][2] = {
    {"char", "int8"},   {"uchar", "uint8"}, {"short", "int16"},  {"ushort", "uint16"},
    {"int", "int32"},   {"uint", "uint32"}, {"float", "float32"}, {"double", "float64"},
};

enum {
    R_NONE,
    R_X, R_Y, R_Z,
    R_NX, R_NY, R_NZ,
    R_R, R_G, R_B,
    R_IDX,
    R_COUNT
};

enum { K_OTHER, K_VERTEX, K_FACE };
enum { F_ASCII, F_LE, F_BE };

#define PLY_MAX_ELEMS 32
#define PLY_MAX_PROPS 64
#define PLY_NAME 64

typedef struct pprop {
    uint8_t type, list, ctype;
    uint8_t role;
    char name[PLY_NAME];
} pprop;

typedef struct pelem {
    char name[PLY_NAME];
    uint64_t count;
    uint32_t nprops;
    int kind;
    pprop props[PLY_MAX_PROPS];
} pelem;

typedef struct pheader {
    int format;
    uint32_t nelems;
    pelem elems[PLY_MAX_ELEMS];
    char units[8];
    size_t body; /* offset of the first body byte */
} pheader;

static int host_is_le(void)
{
    const uint16_t one = 1;
    uint8_t b;
    memcpy(&b, &one, 1);
    return b == 1;
}

static int parse_type(const char *s)
{
    for (int t = 0; t < T_COUNT; t++)
        if (strcmp(s, type_names[t][0]) == 0 || strcmp(s, type_names[t][1]) == 0)
            return t;
    return -1;
}

static int is_float_type(int t)
{
    return t == T_F32 || t == T_F64;
}

static int role_of(int kind, const char *name)
{
    if (kind == K_VERTEX) {
        static const struct {
            const char *n;
            uint8_t r;
        } map[] = {
            {"x", R_X},           {"y", R_Y},           {"z", R_Z},
            {"nx", R_NX},         {"ny", R_NY},         {"nz", R_NZ},
            {"normal_x", R_NX},   {"normal_y", R_NY},   {"normal_z", R_NZ},
            {"red", R_R},         {"green", R_G},       {"blue", R_B},
            {"diffuse_red", R_R}, {"diffuse_green", R_G}, {"diffuse_blue", R_B},
        };
        for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
            if (strcmp(map[i].n, name) == 0)
                return map[i].r;
    } else if (kind == K_FACE) {
        if (strcmp(name, "vertex_indices") == 0 || strcmp(name, "vertex_index") == 0)
            return R_IDX;
    }
    return R_NONE;
}

/* Splits line (modified) into at most max whitespace-separated words. */
static int split_words(char *line, char **w, int max)
{
    int n = 0;
    char *p = line;
    while (*p) {
        while (*p == ' ' || *p == '\t' || *p == '\r')
            p++;
        if (!*p)
            break;
        if (n == max)
            return max + 1;
        w[n++] = p;
        while (*p && *p != ' ' && *p != '\t' && *p != '\r')
            p++;
        if (*p)
            *p++ = 0;
    }
    return n;
}

static void parse_units_comment(pheader *h, char *text)
{
    char *w[4];
    int n = split_words(text, w, 3);
    if (n < 2 || n > 3)
        return;
    size_t l = strlen(w[0]);
    if (l && (w[0][l - 1] == ':' || w[0][l - 1] == '='))
        w[0][--l] = 0;
    if (strcmp(w[0], "units") != 0 && strcmp(w[0], "unit") != 0)
        return;
    const char *v = w[1];
    if ((strcmp(v, ":") == 0 || strcmp(v, "=") == 0) && n == 3)
        v = w[2];
    else if (n == 3)
        return;
    if (!strcmp(v, "m") || !strcmp(v, "metres") || !strcmp(v, "meters") || !strcmp(v, "metre") ||
        !strcmp(v, "meter"))
        strcpy(h->units, "m");
    else if (!strcmp(v, "mm") || !strcmp(v, "millimetres") || !strcmp(v, "millimeters") ||
             !strcmp(v, "millimetre") || !strcmp(v, "millimeter"))
        strcpy(h->units, "mm");
}

static int starts_word(const char *raw, size_t len, const char *word)
{
    size_t n = strlen(word);
    return len >= n && memcmp(raw, word, n) == 0 &&
           (len == n || raw[n] == ' ' || raw[n] == '\t' || raw[n] == '\r');
}

static int parse_header(const uint8_t *buf, size_t size, const char *name, pheader *h,
                        hkp_diag *diag)
{
    memset(h, 0, sizeof *h);
    h->format = -1;
    if (size < 4 || memcmp(buf, "ply", 3) != 0 || (buf[3] != '\n' && buf[3] != '\r')) {
        hkp_errf(diag, "%s: not a PLY file: missing 'ply' magic on the first line", name);
        return -1;
    }
    size_t pos = 0;
    unsigned lineno = 0;
    char line[1024];
    for (;;) {
        if (pos >= size) {
            hkp_errf(diag, "%s: header has no 'end_header' line (file ends at header line %u)",
                     name, lineno);
            return -1;
        }
        const uint8_t *nl = memchr(buf + pos, '\n', size - pos);
        size_t len = nl ? (size_t)(nl - (buf + pos)) : size - pos;
        size_t next = nl ? pos + len + 1 : size;
        lineno++;
        const char *raw = (const char *)buf + pos;
        if (starts_word(raw, len, "comment") || starts_word(raw, len, "obj_info")) {
            if (starts_word(raw, len, "comment") && len > 8) {
                size_t cl = len - 8 < sizeof line - 1 ? len - 8 : sizeof line - 1;
                memcpy(line, raw + 8, cl);
                line[cl] = 0;
                if (strlen(line) == cl)
                    parse_units_comment(h, line);
            }
            pos = next;
            continue;
        }
        if (len >= sizeof line) {
            hkp_errf(diag, "%s: header line %u is too long (%zu bytes)", name, lineno, len);
            return -1;
        }
        memcpy(line, raw, len);
        line[len] = 0;
        if (strlen(line) != len) {
            hkp_errf(diag, "%s: header line %u contains a NUL byte", name, lineno);
            return -1;
        }
        pos = next;
        char *w[8];
        int n = split_words(line, w, 7);
        if (n == 0)
            continue;
        if (lineno == 1) {
            if (n != 1 || strcmp(w[0], "ply") != 0) {
                hkp_errf(diag, "%s: header line 1: expected 'ply'", name);
                return -1;
            }
            continue;
        }
        if (strcmp(w[0], "end_header") == 0) {
            if (!nl) {
                hkp_errf(diag, "%s: header line %u: 'end_header' must end with a newline",
                         name, lineno);
                return -1;
            }
            h->body = next;
            break;
        }
        if (strcmp(w[0], "format") == 0) {
            if (n != 3 || strcmp(w[2], "1.0") != 0) {
                hkp_errf(diag, "%s: header line %u: expected 'format <ascii|binary_little_endian|"
                         "binary_big_endian> 1.0'", name, lineno);
                return -1;
            }
            if (h->format >= 0) {
                hkp_errf(diag, "%s: header line %u: second 'format' line", name, lineno);
                return -1;
            }
            if (!strcmp(w[1], "ascii"))
                h->format = F_ASCII;
            else if (!strcmp(w[1], "binary_little_endian"))
                h->format = F_LE;
            else if (!strcmp(w[1], "binary_big_endian"))
                h->format = F_BE;
            else {
                hkp_errf(diag, "%s: header line %u: unknown format '%s' (expected ascii, "
                         "binary_little_endian or binary_big_endian)", name, lineno, w[1]);
                return -1;
            }
            continue;
        }
        if (strcmp(w[0], "element") == 0) {
            if (n != 3) {
                hkp_errf(diag, "%s: header line %u: expected 'element <name> <count>'", name,
                         lineno);
                return -1;
            }
            if (h->nelems == PLY_MAX_ELEMS) {
                hkp_errf(diag, "%s: header line %u: more than %d elements", name, lineno,
                         PLY_MAX_ELEMS);
                return -1;
            }
            char *end = NULL;
            errno = 0;
            unsigned long long c = strtoull(w[2], &end, 10);
            if (errno || *end || w[2][0] == '-' || w[2][0] == '+') {
                hkp_errf(diag, "%s: header line %u: element count '%s' is not a "
                         "non-negative integer", name, lineno, w[2]);
                return -1;
            }
            if (strlen(w[1]) >= PLY_NAME) {
                hkp_errf(diag, "%s: header line %u: element name too long", name, lineno);
                return -1;
            }
            pelem *e = &h->elems[h->nelems++];
            strcpy(e->name, w[1]);
            e->count = c;
            e->kind = !strcmp(w[1], "vertex") ? K_VERTEX : !strcmp(w[1], "face") ? K_FACE : K_OTHER;
            for (uint32_t i = 0; i + 1 < h->nelems; i++)
                if (e->kind != K_OTHER && h->elems[i].kind == e->kind) {
                    hkp_errf(diag, "%s: header line %u: second '%s' element", name, lineno,
                             e->name);
                    return -1;
                }
            if (e->kind != K_OTHER && c > UINT32_MAX) {
                hkp_errf(diag, "%s: header line %u: %llu %s items is more than supported "
                         "(%u)", name, lineno, c, e->name, UINT32_MAX);
                return -1;
            }
            continue;
        }
        if (strcmp(w[0], "property") == 0) {
            if (h->nelems == 0) {
                hkp_errf(diag, "%s: header line %u: 'property' before any 'element'", name,
                         lineno);
                return -1;
            }
            pelem *e = &h->elems[h->nelems - 1];
            if (e->nprops == PLY_MAX_PROPS) {
                hkp_errf(diag, "%s: header line %u: more than %d properties in element '%s'",
                         name, lineno, PLY_MAX_PROPS, e->name);
                return -1;
            }
            pprop p = {0};
            const char *pname;
            if (n >= 2 && strcmp(w[1], "list") == 0) {
                int ct = n == 5 ? parse_type(w[2]) : -1, it = n == 5 ? parse_type(w[3]) : -1;
                if (n != 5 || ct < 0 || it < 0) {
                    hkp_errf(diag, "%s: header line %u: expected 'property list <count type> "
                             "<value type> <name>' with types char uchar short ushort int "
                             "uint float double (or int8 ... float64)", name, lineno);
                    return -1;
                }
                if (is_float_type(ct)) {
                    hkp_errf(diag, "%s: header line %u: list count type must be an integer "
                             "type, not '%s'", name, lineno, w[2]);
                    return -1;
                }
                p.list = 1;
                p.ctype = (uint8_t)ct;
                p.type = (uint8_t)it;
                pname = w[4];
            } else {
                int t = n == 3 ? parse_type(w[1]) : -1;
                if (t < 0) {
                    hkp_errf(diag, "%s: header line %u: expected 'property <type> <name>' with "
                             "type char uchar short ushort int uint float double (or int8 "
                             "... float64)", name, lineno);
                    return -1;
                }
                p.type = (uint8_t)t;
                pname = w[2];
            }
            if (strlen(pname) >= PLY_NAME) {
                hkp_errf(diag, "%s: header line %u: property name too long", name, lineno);
                return -1;
            }
            strcpy(p.name, pname);
            p.role = (uint8_t)role_of(e->kind, pname);
            for (uint32_t i = 0; i < e->nprops; i++)
                if (p.role != R_NONE && e->props[i].role == p.role)
                    p.role = R_NONE; /* a repeated name: the first one counts */
            if (p.role != R_NONE) {
                if (e->kind == K_VERTEX && p.list) {
                    hkp_errf(diag, "%s: header line %u: property '%s' of element vertex is a "
                             "list; expected a scalar", name, lineno, pname);
                    return -1;
                }
                if (e->kind == K_FACE && !p.list) {
                    hkp_errf(diag, "%s: header line %u: property '%s' of element face must be "
                             "a list", name, lineno, pname);
                    return -1;
                }
                if (e->kind == K_FACE && is_float_type(p.type)) {
                    hkp_errf(diag, "%s: header line %u: face indices must have an integer "
                             "type, not '%s'", name, lineno, w[3]);
                    return -1;
                }
            }
            e->props[e->nprops++] = p;
            continue;
        }
        hkp_errf(diag, "%s: header line %u: unknown keyword '%s' (expected format, element, "
                 "property, comment, obj_info or end_header)", name, lineno, w[0]);
        return -1;
    }
    if (h->format < 0) {
        hkp_errf(diag, "%s: header has no 'format' line", name);
        return -1;
    }
    pelem *v = NULL, *f = NULL;
    for (uint32_t i = 0; i < h->nelems; i++) {
        if (h->elems[i].kind == K_VERTEX)
            v = &h->elems[i];
        if (h->elems[i].kind == K_FACE)
            f = &h->elems[i];
    }
    if (!v) {
        hkp_errf(diag, "%s: header has no 'element vertex'", name);
        return -1;
    }
    int have[R_COUNT] = {0};
    for (uint32_t i = 0; i < v->nprops; i++)
        have[v->props[i].role] = 1;
    if (!have[R_X] || !have[R_Y] || !have[R_Z]) {
        hkp_errf(diag, "%s: element vertex lacks property %s (expected x, y and z)", name,
                 !have[R_X] ? "x" : !have[R_Y] ? "y" : "z");
        return -1;
    }
    if (f) {
        int idx = 0;
        for (uint32_t i = 0; i < f->nprops; i++)
            idx |= f->props[i].role == R_IDX;
        if (!idx) {
            hkp_errf(diag, "%s: element face has no 'vertex_indices' (or 'vertex_index') "
                     "list property", name);
            return -1;
        }
    }
    return 0;
}

/* ---- body decoding ---- */

typedef struct decoder {
    const uint8_t *p, *end;
    int format, swap;
    const char *name;
    hkp_diag *diag;
    const pelem *e;
    uint64_t item;
} decoder;

static double rd_bin(const uint8_t *p, int t, int swap)
{
    switch (t) {
    case T_I8: return (double)(int8_t)p[0];
    case T_U8: return (double)p[0];
    case T_I16: case T_U16: {
        uint16_t u;
        memcpy(&u, p, 2);
        if (swap)
            u = __builtin_bswap16(u);
        return t == T_I16 ? (double)(int16_t)u : (double)u;
    }
    case T_I32: case T_U32: case T_F32: {
        uint32_t u;
        memcpy(&u, p, 4);
        if (swap)
            u = __builtin_bswap32(u);
        if (t == T_I32)
            return (double)(int32_t)u;
        if (t == T_U32)
            return (double)u;
        float f;
        memcpy(&f, &u, 4);
        return (double)f;
    }
    default: {
        uint64_t u;
        memcpy(&u, p, 8);
        if (swap)
            u = __builtin_bswap64(u);
        double d;
        memcpy(&d, &u, 8);
        return d;
    }
    }
}

static void err_item(decoder *d, const char *fmt, const char *detail)
{
    hkp_errf(d->diag, "%s: element '%s' index %llu: %s%s", d->name, d->e->name,
             (unsigned long long)d->item, fmt, detail ? detail : "");
}

static int truncated(decoder *d)
{
    hkp_errf(d->diag, "%s: element '%s' index %llu: file truncated (header says %llu %s "
             "items)", d->name, d->e->name, (unsigned long long)d->item,
             (unsigned long long)d->e->count, d->e->name);
    return -1;
}

/* Range of the integer types, for ASCII text, where nothing else bounds a value. */
static const double int_range[T_F32][2] = {
    {-128, 127},  {0, 255},           {-32768, 32767},
    {0, 65535},   {-2147483648.0, 2147483647.0}, {0, 4294967295.0},
};

/* Reads one value of type t (count: a list's count, for the message). */
static int rd_value_k(decoder *d, int t, const pprop *p, double *out, int count)
{
    if (d->format != F_ASCII) {
        size_t s = type_size[t];
        if ((size_t)(d->end - d->p) < s)
            return truncated(d);
        *out = rd_bin(d->p, t, d->swap);
        d->p += s;
        return 0;
    }
    const uint8_t *q = d->p;
    while (q < d->end && (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n'))
        q++;
    if (q >= d->end) {
        d->p = q;
        return truncated(d);
    }
    const uint8_t *tok = q;
    while (q < d->end && !(*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n'))
        q++;
    char *endp = NULL;
    double v = strtod((const char *)tok, &endp);
    if ((const uint8_t *)endp != q || endp == (const char *)tok) {
        char shown[40];
        size_t l = (size_t)(q - tok) < sizeof shown - 1 ? (size_t)(q - tok) : sizeof shown - 1;
        for (size_t i = 0; i < l; i++)
            shown[i] = (tok[i] >= 32 && tok[i] < 127) ? (char)tok[i] : '?';
        shown[l] = 0;
        char msg[160];
        snprintf(msg, sizeof msg, "property '%s': expected a number, found '%s'", p->name, shown);
        err_item(d, msg, NULL);
        return -1;
    }
    if (!is_float_type(t) && isfinite(v) && v != floor(v)) {
        char msg[160];
        snprintf(msg, sizeof msg, "property '%s': expected an integer, found %g", p->name, v);
        err_item(d, msg, NULL);
        return -1;
    }
    /* A binary file cannot hold 300 in a uchar; the same header over text must not either
     * (a 300-corner face under a uchar count is a broken writer, not a polygon). */
    if (!is_float_type(t) && !(v >= int_range[t][0] && v <= int_range[t][1])) {
        char msg[200];
        snprintf(msg, sizeof msg, "property '%s': %s%g does not fit its declared type %s (%.0f to "
                 "%.0f)", p->name, count ? "list count " : "", v, type_names[t][0],
                 int_range[t][0], int_range[t][1]);
        err_item(d, msg, NULL);
        return -1;
    }
    d->p = q;
    /* A float property holds a float: round like a binary file would. */
    if (t == T_F32)
        v = fabs(v) > FLT_MAX ? (v > 0 ? INFINITY : -INFINITY) : (double)(float)v;
    *out = v;
    return 0;
}

static int rd_value(decoder *d, int t, const pprop *p, double *out)
{
    return rd_value_k(d, t, p, out, 0);
}

/* Smallest number of bytes one item of e can take. */
static size_t min_item_bytes(const pelem *e, int format)
{
    size_t s = 0;
    for (uint32_t i = 0; i < e->nprops; i++) {
        if (format == F_ASCII)
            s += 2; /* a digit and a separator */
        else
            s += type_size[e->props[i].list ? e->props[i].ctype : e->props[i].type];
    }
    return s;
}

static int check_count(decoder *d)
{
    size_t min = min_item_bytes(d->e, d->format);
    size_t avail = (size_t)(d->end - d->p) + (d->format == F_ASCII ? 1 : 0);
    if (min && d->e->count > avail / min) {
        hkp_errf(d->diag, "%s: element '%s': file truncated or count too large: header says "
                 "%llu items but the file holds at most %zu (%zu bytes left, >= %zu bytes "
                 "per item)", d->name, d->e->name,
                 (unsigned long long)d->e->count, avail / min, avail, min);
        return -1;
    }
    return 0;
}

typedef struct vtarget {
    double *pos;
    float *nrm;
    uint8_t *col;
    uint32_t nv;
    int want_n, want_c;
    uint8_t col_float; /* colour properties are float typed */
} vtarget;

static int finite_check(decoder *d, const double *vals, const pelem *e)
{
    for (uint32_t i = 0; i < e->nprops; i++) {
        int r = e->props[i].role;
        if (r >= R_X && r <= R_B && !isfinite(vals[r])) {
            char msg[160];
            snprintf(msg, sizeof msg, "property '%s' is %s; expected a finite number",
                     e->props[i].name, isnan(vals[r]) ? "NaN" : "infinite");
            err_item(d, msg, NULL);
            return -1;
        }
    }
    return 0;
}

static uint8_t to_u8(double v, int is_float)
{
    if (is_float)
        v = v * 255.0;
    v = floor(v + 0.5);
    if (v < 0)
        v = 0;
    if (v > 255)
        v = 255;
    return (uint8_t)v;
}

static void store_vertex(vtarget *t, size_t i, const double *vals)
{
    t->pos[3 * i + 0] = vals[R_X];
    t->pos[3 * i + 1] = vals[R_Y];
    t->pos[3 * i + 2] = vals[R_Z];
    if (t->want_n) {
        double x = vals[R_NX], y = vals[R_NY], z = vals[R_NZ];
        double l = sqrt(x * x + y * y + z * z);
        if (l > 0) {
            x /= l;
            y /= l;
            z /= l;
        }
        t->nrm[3 * i + 0] = (float)x;
        t->nrm[3 * i + 1] = (float)y;
        t->nrm[3 * i + 2] = (float)z;
    }
    if (t->want_c) {
        t->col[3 * i + 0] = to_u8(vals[R_R], t->col_float & 1);
        t->col[3 * i + 1] = to_u8(vals[R_G], t->col_float & 2);
        t->col[3 * i + 2] = to_u8(vals[R_B], t->col_float & 4);
    }
}

static int decode_vertices(decoder *d, vtarget *t)
{
    const pelem *e = d->e;
    int has_list = 0;
    for (uint32_t i = 0; i < e->nprops; i++)
        has_list |= e->props[i].list;
    double vals[R_COUNT] = {0};
    if (d->format != F_ASCII && !has_list) {
        /* Fixed stride: precomputed offsets of the interesting properties. */
        size_t stride = 0;
        uint32_t off[PLY_MAX_PROPS], nr = 0;
        uint8_t ty[PLY_MAX_PROPS], ro[PLY_MAX_PROPS];
        for (uint32_t i = 0; i < e->nprops; i++) {
            if (e->props[i].role != R_NONE) {
                off[nr] = (uint32_t)stride;
                ty[nr] = e->props[i].type;
                ro[nr] = e->props[i].role;
                nr++;
            }
            stride += type_size[e->props[i].type];
        }
        if ((size_t)(d->end - d->p) / stride < e->count) {
            d->item = (size_t)(d->end - d->p) / stride;
            return truncated(d);
        }
        const uint8_t *p = d->p;
        int plain = !d->swap && nr >= 3 && ty[0] == T_F32 && ty[1] == T_F32 && ty[2] == T_F32 &&
                    ro[0] == R_X && ro[1] == R_Y && ro[2] == R_Z && off[1] == off[0] + 4 &&
                    off[2] == off[0] + 8;
        for (size_t i = 0; i < e->count; i++, p += stride) {
            uint32_t k = 0;
            if (plain) {
                float xyz[3];
                memcpy(xyz, p + off[0], 12);
                vals[R_X] = xyz[0];
                vals[R_Y] = xyz[1];
                vals[R_Z] = xyz[2];
                k = 3;
            }
            for (; k < nr; k++)
                vals[ro[k]] = ty[k] == T_U8 ? (double)p[off[k]] : rd_bin(p + off[k], ty[k], d->swap);
            if (!(isfinite(vals[R_X]) && isfinite(vals[R_Y]) && isfinite(vals[R_Z]) &&
                  isfinite(vals[R_NX] + vals[R_NY] + vals[R_NZ] + vals[R_R] + vals[R_G] +
                           vals[R_B]))) {
                d->item = i;
                return finite_check(d, vals, e);
            }
            store_vertex(t, i, vals);
        }
        d->p = p;
        return 0;
    }
    for (size_t i = 0; i < e->count; i++) {
        d->item = i;
        for (uint32_t k = 0; k < e->nprops; k++) {
            const pprop *pp = &e->props[k];
            double v;
            if (pp->list) {
                if (rd_value_k(d, pp->ctype, pp, &v, 1))
                    return -1;
                if (v < 0) {
                    err_item(d, "negative list length for property ", pp->name);
                    return -1;
                }
                double w;
                for (double j = 0; j < v; j++)
                    if (rd_value(d, pp->type, pp, &w))
                        return -1;
                continue;
            }
            if (rd_value(d, pp->type, pp, &v))
                return -1;
            if (pp->role != R_NONE)
                vals[pp->role] = v;
        }
        if (finite_check(d, vals, e))
            return -1;
        store_vertex(t, i, vals);
    }
    return 0;
}

static int bad_index(decoder *d, double v, uint32_t nv)
{
    char msg[160];
    snprintf(msg, sizeof msg, "vertex index %.0f out of range (expected 0..%lld)", v,
             (long long)nv - 1);
    err_item(d, msg, NULL);
    return -1;
}

static int decode_faces(decoder *d, hkp_io_faces *faces, uint32_t nv, hkp_io_read_info *out)
{
    const pelem *e = d->e;
    if (hkp_io_faces_reserve(faces, (size_t)e->count)) {
        hkp_errf(d->diag, "%s: out of memory for %llu faces", d->name,
                 (unsigned long long)e->count);
        return -1;
    }
    size_t scap = 16;
    uint32_t *scratch = malloc(scap * sizeof *scratch);
    if (!scratch)
        return -1;
    int rc = -1;
    const pprop *ip = NULL;
    for (uint32_t k = 0; k < e->nprops && !ip; k++)
        if (e->props[k].role == R_IDX)
            ip = &e->props[k];
    /* Fast path: only the index list, uchar count, 32-bit indices, native byte order. */
    if (d->format != F_ASCII && !d->swap && e->nprops == 1 && ip->ctype == T_U8 &&
        (ip->type == T_I32 || ip->type == T_U32)) {
        const uint8_t *p = d->p, *end = d->end;
        for (size_t i = 0; i < e->count; i++) {
            if (p < end && *p == 3 && (size_t)(end - p) >= 13) {
                uint32_t *t = faces->tri + 3 * faces->tri_n;
                memcpy(t, p + 1, 12);
                p += 13;
                if (t[0] >= nv || t[1] >= nv || t[2] >= nv) {
                    d->item = i;
                    uint32_t bad = t[0] >= nv ? t[0] : t[1] >= nv ? t[1] : t[2];
                    bad_index(d, ip->type == T_I32 ? (double)(int32_t)bad : (double)bad, nv);
                    goto done;
                }
                faces->tri_n++;
                continue;
            }
            d->item = i;
            if (p >= end) {
                truncated(d);
                goto done;
            }
            uint32_t c = *p++;
            if ((size_t)(end - p) < 4 * (size_t)c) {
                truncated(d);
                goto done;
            }
            if (c > scap) {
                uint32_t *q = realloc(scratch, (size_t)c * sizeof *q);
                if (!q)
                    goto done;
                scratch = q;
                scap = c;
            }
            for (uint32_t j = 0; j < c; j++) {
                double v = rd_bin(p + 4 * j, ip->type, 0);
                if (v < 0 || v >= nv) {
                    bad_index(d, v, nv);
                    goto done;
                }
                scratch[j] = (uint32_t)v;
            }
            p += 4 * (size_t)c;
            if (c < 3) {
                out->dropped_faces++;
                continue;
            }
            if (c > 3)
                out->polygons++;
            if (hkp_io_faces_add(faces, scratch, c))
                goto done;
        }
        d->p = p;
        rc = 0;
        goto done;
    }
    for (size_t i = 0; i < e->count; i++) {
        d->item = i;
        uint32_t c = 0;
        int got = 0;
        for (uint32_t k = 0; k < e->nprops; k++) {
            const pprop *pp = &e->props[k];
            double v;
            if (!pp->list) {
                if (rd_value(d, pp->type, pp, &v))
                    goto done;
                continue;
            }
            if (rd_value_k(d, pp->ctype, pp, &v, 1))
                goto done;
            if (v < 0 || v > UINT32_MAX) {
                err_item(d, "bad list length for property ", pp->name);
                goto done;
            }
            uint32_t n = (uint32_t)v;
            /* Bound by the bytes left before growing anything. */
            size_t left = (size_t)(d->end - d->p);
            size_t per = d->format == F_ASCII ? 2 : type_size[pp->type];
            if ((size_t)n > (left + 1) / per) {
                truncated(d);
                goto done;
            }
            int mine = pp == ip && !got;
            if (mine && n > scap) {
                uint32_t *q = realloc(scratch, (size_t)n * sizeof *q);
                if (!q) {
                    hkp_errf(d->diag, "%s: out of memory", d->name);
                    goto done;
                }
                scratch = q;
                scap = n;
            }
            for (uint32_t j = 0; j < n; j++) {
                if (rd_value(d, pp->type, pp, &v))
                    goto done;
                if (mine) {
                    if (!(v >= 0 && v < nv)) {
                        bad_index(d, v, nv);
                        goto done;
                    }
                    scratch[j] = (uint32_t)v;
                }
            }
            if (mine) {
                c = n;
                got = 1;
            }
        }
        if (c < 3) {
            out->dropped_faces++;
            continue;
        }
        if (c > 3)
            out->polygons++;
        if (hkp_io_faces_add(faces, scratch, c)) {
            hkp_errf(d->diag, "%s: out of memory", d->name);
            goto done;
        }
    }
    rc = 0;
done:
    free(scratch);
    return rc;
}

static int skip_element(decoder *d)
{
    const pelem *e = d->e;
    if (e->nprops == 0)
        return 0;
    int has_list = 0;
    size_t stride = 0;
    for (uint32_t i = 0; i < e->nprops; i++) {
        has_list |= e->props[i].list;
        stride += type_size[e->props[i].type];
    }
    if (d->format != F_ASCII && !has_list) {
        if ((size_t)(d->end - d->p) / stride < e->count) {
            d->item = (size_t)(d->end - d->p) / stride;
            return truncated(d);
        }
        d->p += stride * e->count;
        return 0;
    }
    for (size_t i = 0; i < e->count; i++) {
        d->item = i;
        for (uint32_t k = 0; k < e->nprops; k++) {
            const pprop *pp = &e->props[k];
            double v;
            if (pp->list) {
                if (rd_value_k(d, pp->ctype, pp, &v, 1))
                    return -1;
                if (v < 0) {
                    err_item(d, "negative list length for property ", pp->name);
                    return -1;
                }
                if (d->format != F_ASCII) {
                    size_t need = (size_t)v * type_size[pp->type];
                    if ((size_t)(d->end - d->p) < need)
                        return truncated(d);
                    d->p += need;
                    continue;
                }
                double w;
                for (double j = 0; j < v; j++)
                    if (rd_value(d, pp->type, pp, &w))
                        return -1;
            } else if (rd_value(d, pp->type, pp, &v)) {
                return -1;
            }
        }
    }
    return 0;
}

/* Bytes one item of e takes when every list holds list_len entries; doubles counted as floats
 * when f64_as_f32. UINT64_MAX when count items of it would overflow. */
static uint64_t elem_bytes(const pelem *e, uint32_t list_len, int f64_as_f32)
{
    uint64_t s = 0;
    for (uint32_t i = 0; i < e->nprops; i++) {
        const pprop *p = &e->props[i];
        if (p->list)
            s += type_size[p->ctype] + (uint64_t)list_len * type_size[p->type];
        else
            s += type_size[f64_as_f32 && p->type == T_F64 ? T_F32 : p->type];
    }
    if (s && e->count > UINT64_MAX / s)
        return UINT64_MAX;
    return s * e->count;
}

static uint64_t body_bytes(const pheader *h, uint32_t list_len, int f64_as_f32)
{
    uint64_t sum = 0;
    for (uint32_t i = 0; i < h->nelems; i++) {
        uint64_t b = elem_bytes(&h->elems[i], list_len, f64_as_f32);
        if (b == UINT64_MAX || sum > UINT64_MAX - b)
            return UINT64_MAX;
        sum += b;
    }
    return sum;
}

/* A coordinate that no scan has: not finite, beyond 1e10 units or a nonzero below 1e-20 (a
 * float read in the wrong byte order comes out as one of these). */
static int implausible(double v)
{
    return !isfinite(v) || fabs(v) > 1e10 || (v != 0 && fabs(v) < 1e-20);
}

/* Binary bodies: the file size against what the header declares, before any item is read, so
 * the message says what is wrong (a wrong type or byte order in the header, or a truncation)
 * instead of whatever garbage value the decoder meets first. */
static int check_binary_layout(const pheader *h, const uint8_t *buf, size_t size, const char *name,
                               hkp_diag *diag)
{
    uint64_t avail = size - h->body;
    uint64_t need_min = body_bytes(h, 0, 0), need_tri = body_bytes(h, 3, 0);
    int has_f64 = 0;
    for (uint32_t i = 0; i < h->nelems; i++)
        for (uint32_t k = 0; k < h->elems[i].nprops; k++)
            has_f64 |= !h->elems[i].props[k].list && h->elems[i].props[k].type == T_F64;
    if (has_f64 && need_tri > avail && body_bytes(h, 3, 1) == avail) {
        hkp_errf(diag, "%s: the header declares double properties, but the %llu bytes of "
                 "data are exactly the size of the same elements with float properties: "
                 "the header's types do not match the data",
                 name, (unsigned long long)avail);
        return -1;
    }
    if (need_min > avail) {
        if (need_min == UINT64_MAX)
            hkp_errf(diag, "%s: the element counts in the header are too large for any "
                     "file (%llu bytes of data here)", name, (unsigned long long)avail);
        else {
            uint64_t before = 0;
            uint32_t i = 0;
            while (i + 1 < h->nelems && elem_bytes(&h->elems[i], 0, 0) <= avail - before)
                before += elem_bytes(&h->elems[i++], 0, 0);
            uint64_t one = h->elems[i].count ? elem_bytes(&h->elems[i], 0, 0) / h->elems[i].count
                                             : 0;
            if (h->elems[i].count && elem_bytes(&h->elems[i], 0, 0) == UINT64_MAX)
                one = min_item_bytes(&h->elems[i], h->format);
            hkp_errf(diag, "%s: file truncated or counts too large: the header's elements "
                     "need at least %llu bytes of data after end_header (%llu with "
                     "triangle faces), the file has %llu, which ends within element '%s': "
                     "the header says %llu items, the file holds at most %llu",
                     name, (unsigned long long)need_min, (unsigned long long)need_tri,
                     (unsigned long long)avail, h->elems[i].name,
                     (unsigned long long)h->elems[i].count,
                     (unsigned long long)(one ? (avail - before) / one : 0));
        }
        return -1;
    }
    /* byte order: sample the first vertices' float coordinates both ways */
    uint64_t off = 0;
    const pelem *v = NULL;
    for (uint32_t i = 0; i < h->nelems && !v; i++) {
        const pelem *e = &h->elems[i];
        int has_list = 0;
        for (uint32_t k = 0; k < e->nprops; k++)
            has_list |= e->props[k].list;
        if (e->kind == K_VERTEX && !has_list)
            v = e;
        else if (has_list)
            return 0; /* the vertices' offset is not known before decoding */
        else
            off += elem_bytes(e, 0, 0);
    }
    if (!v || !v->count)
        return 0;
    uint64_t stride = elem_bytes(v, 0, 0) / v->count;
    int swap = (h->format == F_LE) != host_is_le();
    uint32_t n = 0, bad = 0, bad_swapped = 0;
    double first[2][3] = {{0, 0, 0}, {0, 0, 0}};
    for (uint64_t i = 0; i < v->count && i < 256; i++) {
        const uint8_t *p = buf + h->body + off + i * stride;
        for (uint32_t k = 0; k < v->nprops; k++) {
            const pprop *pr = &v->props[k];
            if (pr->role >= R_X && pr->role <= R_Z && is_float_type(pr->type)) {
                double a = rd_bin(p, pr->type, swap), b = rd_bin(p, pr->type, !swap);
                if (i == 0) {
                    first[0][pr->role - R_X] = a;
                    first[1][pr->role - R_X] = b;
                }
                n++;
                bad += implausible(a) != 0;
                bad_swapped += implausible(b) != 0;
            }
            p += type_size[pr->type];
        }
    }
    if (n && 2 * bad >= n && bad_swapped == 0) {
        const char *said = h->format == F_LE ? "little" : "big";
        hkp_errf(diag, "%s: the header says binary_%s_endian, but the data is %s-endian: "
                 "%u of the first %u vertex coordinates read as impossible numbers (vertex 0: "
                 "%g %g %g) and all read as plausible ones the other way (vertex 0: %g %g %g)",
                 name, said, h->format == F_LE ? "big" : "little", bad, n, first[0][0],
                 first[0][1], first[0][2], first[1][0], first[1][1], first[1][2]);
        return -1;
    }
    return 0;
}

hk_status hkp_ply_read_mem(const uint8_t *buf, size_t size, const char *name,
                           const hkp_ply_read_opts *opts, const hkp_mesh_alloc *alloc,
                           hk_mesh **out, hkp_io_read_info *info, hkp_diag *diag)
{
    *out = NULL;
    hkp_io_read_info own;
    if (!info)
        info = &own;
    memset(info, 0, sizeof *info);
    pheader *h = malloc(sizeof *h);
    if (!h) {
        hkp_errf(diag, "%s: out of memory", name);
        return HK_ERR_INPUT;
    }
    hkp_io_faces faces = {0};
    hk_mesh *m = NULL;
    hk_status rc = HK_ERR_INPUT;
    if (parse_header(buf, size, name, h, diag))
        goto fail;
    const pelem *v = NULL, *fe = NULL;
    for (uint32_t i = 0; i < h->nelems; i++) {
        if (h->elems[i].kind == K_VERTEX)
            v = &h->elems[i];
        if (h->elems[i].kind == K_FACE)
            fe = &h->elems[i];
    }
    int have[R_COUNT] = {0};
    uint8_t col_float = 0;
    for (uint32_t i = 0; i < v->nprops; i++) {
        have[v->props[i].role] = 1;
        int r = v->props[i].role;
        if (r >= R_R && r <= R_B && is_float_type(v->props[i].type))
            col_float |= (uint8_t)(1u << (r - R_R));
    }
    vtarget t = {0};
    t.nv = (uint32_t)v->count;
    t.want_n = (!opts || opts->keep_normals) && have[R_NX] && have[R_NY] && have[R_NZ];
    t.want_c = (!opts || opts->keep_colors) && have[R_R] && have[R_G] && have[R_B];
    t.col_float = col_float;
    decoder d = {buf + h->body, buf + size, h->format, 0, name, diag, NULL, 0};
    d.swap = (h->format == F_LE) != host_is_le() && h->format != F_ASCII;
    if (h->format != F_ASCII && check_binary_layout(h, buf, size, name, diag))
        goto fail;
    /* Check every element's count against the bytes there are before allocating. */
    for (uint32_t i = 0; i < h->nelems; i++) {
        d.e = &h->elems[i];
        if (d.e->kind != K_OTHER && check_count(&d))
            goto fail;
    }
    uint32_t flags = (t.want_n ? HK_MESH_NORMALS : 0) | (t.want_c ? HK_MESH_COLORS : 0);
    uint32_t nf = fe ? (uint32_t)fe->count : 0;
    m = alloc->mesh_new(alloc->user, t.nv, nf, flags);
    if (!m) {
        hkp_errf(diag, "%s: out of memory for a mesh of %u vertices and %u faces", name, t.nv, nf);
        rc = HK_ERR_NOMEM;
        goto fail;
    }
    t.pos = m->positions;
    t.nrm = m->normals;
    t.col = m->colors;
    /* a face of 3 corners is one triangle, so they all fit; polygons wait for the vertices */
    faces.tri = m->triangles;
    faces.tri_cap = nf;
    faces.fixed = 1;
    for (uint32_t i = 0; i < h->nelems; i++) {
        d.e = &h->elems[i];
        d.item = 0;
        int r;
        if (d.e->kind == K_VERTEX)
            r = decode_vertices(&d, &t);
        else if (d.e->kind == K_FACE)
            r = decode_faces(&d, &faces, t.nv, info);
        else {
            if (d.e->count)
                hkp_warn(diag, "%s: skipping element '%s' (%llu items)", name, d.e->name,
                         (unsigned long long)d.e->count);
            r = check_count(&d) ? -1 : skip_element(&d);
        }
        if (r)
            goto fail;
    }
    if (h->format != F_ASCII && d.p != d.end)
        hkp_warn(diag, "%s: %zu bytes after the last element ignored", name,
                 (size_t)(d.end - d.p));
    size_t nt = hkp_io_faces_triangles(&faces);
    if (nt > UINT32_MAX) {
        hkp_errf(diag, "%s: too many triangles", name);
        goto fail;
    }
    if (nt > nf) {
        /* more triangles than faces: only now is the count known */
        hk_mesh *big = alloc->mesh_new(alloc->user, t.nv, (uint32_t)nt, flags);
        if (!big) {
            hkp_errf(diag, "%s: out of memory for a mesh of %u vertices and %zu triangles",
                     name, t.nv, nt);
            rc = HK_ERR_NOMEM;
            goto fail;
        }
        size_t nv = t.nv;
        memcpy(big->positions, m->positions, 3 * nv * sizeof(double));
        if (t.want_n)
            memcpy(big->normals, m->normals, 3 * nv * sizeof(float));
        if (t.want_c)
            memcpy(big->colors, m->colors, 3 * nv);
        hkp_io_faces_write(&faces, big->positions, big->triangles);
        hkp_mesh_release(alloc, m);
        m = big;
    } else {
        hkp_io_faces_write(&faces, m->positions, m->triangles);
    }
    m->triangle_count = (uint32_t)nt;
    if (info->dropped_faces)
        hkp_warn(diag, "%s: dropped %u faces with fewer than 3 corners", name,
                 info->dropped_faces);
    memcpy(info->units, h->units, sizeof info->units);
    *out = m;
    m = NULL;
    rc = HK_OK;
fail:
    free(h);
    hkp_io_faces_free(&faces);
    hkp_mesh_release(alloc, m);
    return rc;
}

hk_status hkp_ply_read_file(const char *path, const hkp_ply_read_opts *opts,
                            const hkp_mesh_alloc *alloc, hk_mesh **out, hkp_io_read_info *info,
                            hkp_diag *diag)
{
    uint8_t *buf;
    size_t size;
    *out = NULL;
    if (info)
        memset(info, 0, sizeof *info);
    if (hkp_io_slurp(path, &buf, &size, diag))
        return HK_ERR_INPUT;
    hk_status r = hkp_ply_read_mem(buf, size, path, opts, alloc, out, info, diag);
    free(buf);
    return r;
}

/* ---- writer ---- */

static void put32(uint8_t *p, uint32_t u, int swap)
{
    if (swap)
        u = __builtin_bswap32(u);
    memcpy(p, &u, 4);
}

static void put64(uint8_t *p, uint64_t u, int swap)
{
    if (swap)
        u = __builtin_bswap64(u);
    memcpy(p, &u, 8);
}

hk_status hkp_ply_write_file(const char *path, const hk_mesh *m, const hkp_ply_write_opts *o,
                            hkp_diag *diag)
{
    int wn = o->normals && m->normals && (m->flags & HK_MESH_NORMALS);
    int wc = o->colors && m->colors && (m->flags & HK_MESH_COLORS);
    FILE *f = fopen(path, "wb");
    if (!f) {
        hkp_errf(diag, "%s: cannot write: %s", path, strerror(errno));
        return HK_ERR_FAILED;
    }
    const char *pt = o->doubles ? "double" : "float";
    fprintf(f, "ply\nformat %s 1.0\ncomment written by hanimkit\n",
            o->ascii ? "ascii" : "binary_little_endian");
    if (o->units && *o->units)
        fprintf(f, "comment units %s\n", !strcmp(o->units, "m") ? "metres" :
                                         !strcmp(o->units, "mm") ? "millimetres" : o->units);
    fprintf(f, "element vertex %u\nproperty %s x\nproperty %s y\nproperty %s z\n",
            m->vertex_count, pt, pt, pt);
    if (wn)
        fputs("property float nx\nproperty float ny\nproperty float nz\n", f);
    if (wc)
        fputs("property uchar red\nproperty uchar green\nproperty uchar blue\n", f);
    fprintf(f, "element face %u\nproperty list uchar int vertex_indices\nend_header\n",
            m->triangle_count);
    int ok = 1;
    if (o->ascii) {
        char *vb = malloc(1 << 20);
        if (vb)
            setvbuf(f, vb, _IOFBF, 1 << 20);
        for (uint32_t i = 0; i < m->vertex_count; i++) {
            const double *p = m->positions + 3 * (size_t)i;
            if (o->doubles)
                fprintf(f, "%.17g %.17g %.17g", p[0], p[1], p[2]);
            else
                fprintf(f, "%.9g %.9g %.9g", (double)(float)p[0], (double)(float)p[1],
                        (double)(float)p[2]);
            if (wn) {
                const float *n = m->normals + 3 * (size_t)i;
                fprintf(f, " %.9g %.9g %.9g", (double)n[0], (double)n[1], (double)n[2]);
            }
            if (wc) {
                const uint8_t *c = m->colors + 3 * (size_t)i;
                fprintf(f, " %u %u %u", c[0], c[1], c[2]);
            }
            fputc('\n', f);
        }
        for (uint32_t i = 0; i < m->triangle_count; i++) {
            const uint32_t *t = m->triangles + 3 * (size_t)i;
            fprintf(f, "3 %u %u %u\n", t[0], t[1], t[2]);
        }
        ok = !ferror(f);
        if (fclose(f))
            ok = 0;
        free(vb);
    } else {
        int swap = !host_is_le();
        size_t ps = o->doubles ? 8 : 4;
        size_t stride = 3 * ps + (wn ? 12 : 0) + (wc ? 3 : 0);
        size_t total = stride * m->vertex_count + 13 * (size_t)m->triangle_count;
        uint8_t *b = malloc(total ? total : 1);
        if (!b) {
            fclose(f);
            hkp_errf(diag, "%s: out of memory for %zu bytes", path, total);
            return HK_ERR_FAILED;
        }
        uint8_t *q = b;
        for (uint32_t i = 0; i < m->vertex_count; i++) {
            const double *p = m->positions + 3 * (size_t)i;
            for (int k = 0; k < 3; k++) {
                if (o->doubles) {
                    uint64_t u;
                    memcpy(&u, &p[k], 8);
                    put64(q, u, swap);
                } else {
                    float fv = (float)p[k];
                    uint32_t u;
                    memcpy(&u, &fv, 4);
                    put32(q, u, swap);
                }
                q += ps;
            }
            if (wn) {
                for (int k = 0; k < 3; k++) {
                    uint32_t u;
                    memcpy(&u, &m->normals[3 * (size_t)i + k], 4);
                    put32(q, u, swap);
                    q += 4;
                }
            }
            if (wc) {
                memcpy(q, m->colors + 3 * (size_t)i, 3);
                q += 3;
            }
        }
        for (uint32_t i = 0; i < m->triangle_count; i++) {
            *q++ = 3;
            for (int k = 0; k < 3; k++) {
                put32(q, m->triangles[3 * (size_t)i + k], swap);
                q += 4;
            }
        }
        ok = fwrite(b, 1, total, f) == total;
        free(b);
        if (fclose(f))
            ok = 0;
    }
    if (!ok) {
        hkp_errf(diag, "%s: write error: %s", path, strerror(errno));
        return HK_ERR_FAILED;
    }
    return HK_OK;
}
