#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hk_core.h"

static void indent(hk_json *j)
{
    if (!j->pretty)
        return;
    hk_sb_add(&j->out, "\n");
    for (int i = 0; i < j->depth; i++)
        hk_sb_add(&j->out, "  ");
}

/* Separator and indentation before a value or key. */
static void before_value(hk_json *j)
{
    if (j->after_key) {
        j->after_key = 0;
        return;
    }
    if (j->depth > 0) {
        if (!j->first[j->depth])
            hk_sb_add(&j->out, ",");
        j->first[j->depth] = 0;
        indent(j);
    }
}

static void open_(hk_json *j, const char *c)
{
    before_value(j);
    hk_sb_add(&j->out, c);
    if (j->depth < 63)
        j->depth++;
    j->first[j->depth] = 1;
}

static void close_(hk_json *j, const char *c)
{
    int empty = j->first[j->depth];
    if (j->depth > 0)
        j->depth--;
    if (!empty)
        indent(j);
    hk_sb_add(&j->out, c);
}

void hk_json_begin_object(hk_json *j) { open_(j, "{"); }
void hk_json_end_object(hk_json *j) { close_(j, "}"); }
void hk_json_begin_array(hk_json *j) { open_(j, "["); }
void hk_json_end_array(hk_json *j) { close_(j, "]"); }

static void put_string(hk_json *j, const char *s)
{
    hk_sb_add(&j->out, "\"");
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        char tmp[8];
        switch (*p) {
        case '"': hk_sb_add(&j->out, "\\\""); break;
        case '\\': hk_sb_add(&j->out, "\\\\"); break;
        case '\n': hk_sb_add(&j->out, "\\n"); break;
        case '\r': hk_sb_add(&j->out, "\\r"); break;
        case '\t': hk_sb_add(&j->out, "\\t"); break;
        default:
            if (*p < 0x20) {
                snprintf(tmp, sizeof tmp, "\\u%04x", *p);
                hk_sb_add(&j->out, tmp);
            } else {
                hk_sb_addn(&j->out, (const char *)p, 1);
            }
        }
    }
    hk_sb_add(&j->out, "\"");
}

void hk_json_key(hk_json *j, const char *key)
{
    before_value(j);
    put_string(j, key);
    hk_sb_add(&j->out, j->pretty ? ": " : ":");
    j->after_key = 1;
}

void hk_json_string(hk_json *j, const char *s)
{
    before_value(j);
    if (s)
        put_string(j, s);
    else
        hk_sb_add(&j->out, "null");
}

void hk_json_number(hk_json *j, double v)
{
    before_value(j);
    if (!isfinite(v)) {
        hk_sb_add(&j->out, "null");
        return;
    }
    char tmp[40];
    snprintf(tmp, sizeof tmp, "%.17g", v);
    /* Shortest form that reads back the same. */
    for (int prec = 1; prec < 17; prec++) {
        char t2[40];
        snprintf(t2, sizeof t2, "%.*g", prec, v);
        if (strtod(t2, NULL) == v) {
            memcpy(tmp, t2, sizeof t2);
            break;
        }
    }
    hk_sb_add(&j->out, tmp);
}

void hk_json_int(hk_json *j, long long v)
{
    before_value(j);
    hk_sb_printf(&j->out, "%lld", v);
}

void hk_json_bool(hk_json *j, int v)
{
    before_value(j);
    hk_sb_add(&j->out, v ? "true" : "false");
}

void hk_json_null(hk_json *j)
{
    before_value(j);
    hk_sb_add(&j->out, "null");
}

void hk_json_kv_string(hk_json *j, const char *key, const char *s)
{
    hk_json_key(j, key);
    hk_json_string(j, s);
}

void hk_json_kv_number(hk_json *j, const char *key, double v)
{
    hk_json_key(j, key);
    hk_json_number(j, v);
}

void hk_json_kv_int(hk_json *j, const char *key, long long v)
{
    hk_json_key(j, key);
    hk_json_int(j, v);
}

void hk_json_kv_bool(hk_json *j, const char *key, int v)
{
    hk_json_key(j, key);
    hk_json_bool(j, v);
}
