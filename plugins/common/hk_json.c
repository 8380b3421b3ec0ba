/* JSON writer (see hk_json.h). */
#include "hk_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void hkp_jsonw_init(hkp_jsonw *j)
{
    memset(j, 0, sizeof *j);
    j->first[0] = 1;
}

void hkp_jsonw_free(hkp_jsonw *j)
{
    free(j->buf);
    memset(j, 0, sizeof *j);
}

static void put(hkp_jsonw *j, const char *s, size_t n)
{
    if (j->failed)
        return;
    if (j->len + n + 1 > j->cap) {
        size_t cap = j->cap ? j->cap : 4096;
        while (j->len + n + 1 > cap)
            cap *= 2;
        char *nb = realloc(j->buf, cap);
        if (!nb) {
            j->failed = 1;
            return;
        }
        j->buf = nb;
        j->cap = cap;
    }
    memcpy(j->buf + j->len, s, n);
    j->len += n;
    j->buf[j->len] = 0;
}

static void puts_(hkp_jsonw *j, const char *s) { put(j, s, strlen(s)); }

static void before_value(hkp_jsonw *j)
{
    if (j->after_key) {
        j->after_key = 0;
        return;
    }
    if (!j->first[j->depth])
        put(j, ",", 1);
    j->first[j->depth] = 0;
}

static void open_(hkp_jsonw *j, const char *c)
{
    before_value(j);
    put(j, c, 1);
    if (j->depth >= HKP_JSON_MAX_DEPTH) {
        j->failed = 1;
        return;
    }
    j->first[++j->depth] = 1;
}

static void close_(hkp_jsonw *j, const char *c)
{
    if (j->depth > 0)
        j->depth--;
    put(j, c, 1);
}

void hkp_jsonw_begin_object(hkp_jsonw *j) { open_(j, "{"); }
void hkp_jsonw_end_object(hkp_jsonw *j) { close_(j, "}"); }
void hkp_jsonw_begin_array(hkp_jsonw *j) { open_(j, "["); }
void hkp_jsonw_end_array(hkp_jsonw *j) { close_(j, "]"); }

static void put_string(hkp_jsonw *j, const char *s)
{
    put(j, "\"", 1);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        char tmp[8];
        switch (*p) {
        case '"': puts_(j, "\\\""); break;
        case '\\': puts_(j, "\\\\"); break;
        case '\n': puts_(j, "\\n"); break;
        case '\r': puts_(j, "\\r"); break;
        case '\t': puts_(j, "\\t"); break;
        default:
            if (*p < 0x20) {
                snprintf(tmp, sizeof tmp, "\\u%04x", *p);
                puts_(j, tmp);
            } else {
                put(j, (const char *)p, 1);
            }
        }
    }
    put(j, "\"", 1);
}

void hkp_jsonw_key(hkp_jsonw *j, const char *key)
{
    before_value(j);
    put_string(j, key);
    put(j, ":", 1);
    j->after_key = 1;
}

void hkp_jsonw_string(hkp_jsonw *j, const char *s)
{
    before_value(j);
    if (s)
        put_string(j, s);
    else
        puts_(j, "null");
}

static void put_number(hkp_jsonw *j, double v, int digits)
{
    before_value(j);
    if (!isfinite(v)) {
        puts_(j, "null");
        return;
    }
    char tmp[40];
    if (digits == 9) {
        /* the shortest text that reads back as the same float */
        for (int p = 6; p <= 9; p++) {
            snprintf(tmp, sizeof tmp, "%.*g", p, v);
            if ((float)strtod(tmp, NULL) == (float)v)
                break;
        }
    } else {
        snprintf(tmp, sizeof tmp, "%.17g", v);
    }
    puts_(j, tmp);
}

void hkp_jsonw_number(hkp_jsonw *j, double v) { put_number(j, v, 9); }
void hkp_jsonw_double(hkp_jsonw *j, double v) { put_number(j, v, 17); }

void hkp_jsonw_uint(hkp_jsonw *j, unsigned long long v)
{
    before_value(j);
    char tmp[24];
    snprintf(tmp, sizeof tmp, "%llu", v);
    puts_(j, tmp);
}

void hkp_jsonw_bool(hkp_jsonw *j, int v)
{
    before_value(j);
    puts_(j, v ? "true" : "false");
}

void hkp_jsonw_kv_string(hkp_jsonw *j, const char *key, const char *s)
{
    hkp_jsonw_key(j, key);
    hkp_jsonw_string(j, s);
}

void hkp_jsonw_kv_uint(hkp_jsonw *j, const char *key, unsigned long long v)
{
    hkp_jsonw_key(j, key);
    hkp_jsonw_uint(j, v);
}

void hkp_jsonw_kv_number(hkp_jsonw *j, const char *key, double v)
{
    hkp_jsonw_key(j, key);
    hkp_jsonw_number(j, v);
}
