/* Option values and option specs, checked the same way for the registry (a plugin's defaults)
 * and the planner (the pipeline's and the command line's values). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_core.h"

static int parse_bool_text(const char *s, int *v)
{
    static const char *const t[] = {"true", "yes", "on", "1", "True", "TRUE", "Yes", "YES", "On"};
    static const char *const f[] = {"false", "no", "off", "0", "False", "FALSE", "No", "NO", "Off"};
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        if (!strcmp(s, t[i])) {
            *v = 1;
            return 0;
        }
        if (!strcmp(s, f[i])) {
            *v = 0;
            return 0;
        }
    }
    return -1;
}

static int has_range(const hk_option_spec *s)
{
    return s->min <= s->max;
}

char *hk_option_check(const hk_option_spec *spec, const char *value, int64_t *i, double *d)
{
    *i = 0;
    *d = 0;
    char *end = NULL;
    switch (spec->type) {
    case HK_OPT_BOOL: {
        int b;
        if (parse_bool_text(value, &b))
            return hk_sprintf("'%s' is not a boolean; expected true or false", value);
        *i = b;
        *d = b;
        return NULL;
    }
    case HK_OPT_INT: {
        errno = 0;
        long long v = strtoll(value, &end, 10);
        if (!*value || *end || errno == ERANGE) {
            /* Accept 5e4 style integers, which YAML users write for face counts. */
            double dv = strtod(value, &end);
            if (!*value || *end || !isfinite(dv) || dv != floor(dv) || fabs(dv) > 9e18)
                return hk_sprintf("'%s' is not an integer", value);
            v = (long long)dv;
        }
        if (has_range(spec) && ((double)v < spec->min || (double)v > spec->max))
            return hk_sprintf("%lld is out of range; expected %.17g to %.17g", v, spec->min,
                              spec->max);
        *i = v;
        *d = (double)v;
        return NULL;
    }
    case HK_OPT_DOUBLE: {
        double v = strtod(value, &end);
        if (!*value || *end)
            return hk_sprintf("'%s' is not a number", value);
        if (!isfinite(v))
            return hk_sprintf("'%s' is not a finite number", value);
        if (has_range(spec) && (v < spec->min || v > spec->max))
            return hk_sprintf("%.17g is out of range; expected %.17g to %.17g", v, spec->min,
                              spec->max);
        *d = v;
        *i = (int64_t)v;
        return NULL;
    }
    case HK_OPT_ENUM: {
        const char *c = spec->choices;
        int idx = 0;
        const char *names[64];
        char buf[64][64];
        size_t n = 0;
        while (*c && n < 64) {
            const char *bar = strchr(c, '|');
            size_t len = bar ? (size_t)(bar - c) : strlen(c);
            if (len == strlen(value) && !strncmp(c, value, len)) {
                *i = idx;
                *d = idx;
                return NULL;
            }
            snprintf(buf[n], sizeof buf[n], "%.*s", (int)len, c);
            names[n] = buf[n];
            n++;
            idx++;
            c = bar ? bar + 1 : c + len;
        }
        const char *s = hk_suggest(value, names, n);
        if (s)
            return hk_sprintf("'%s' is not one of %s (did you mean '%s'?)", value, spec->choices,
                              s);
        return hk_sprintf("'%s' is not one of %s", value, spec->choices);
    }
    case HK_OPT_PATH:
    case HK_OPT_OUTPUT:
        if (!*value)
            return hk_sprintf("an empty path");
        return NULL;
    default:
        return NULL;
    }
}

const char *hk_option_type_name(uint32_t type)
{
    static const char *const names[] = {"bool", "int", "double", "string", "enum", "path", "output"};
    return type <= HK_OPT_OUTPUT ? names[type] : "unknown";
}

static int valid_option_name(const char *n)
{
    if (!n || !*n)
        return 0;
    for (const char *p = n; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_'))
            return 0;
    return 1;
}

char *hk_stage_options_check(const hk_stage *s)
{
    for (uint32_t i = 0; i < s->option_count; i++) {
        const hk_option_spec *o = &s->options[i];
        if (!valid_option_name(o->name))
            return hk_sprintf("stage '%s' option %u has an invalid name", s->id, i);
        if (o->type > HK_OPT_OUTPUT)
            return hk_sprintf("stage '%s' option '%s' has unknown type %u", s->id, o->name,
                              o->type);
        if (o->type == HK_OPT_ENUM && (!o->choices || !*o->choices))
            return hk_sprintf("stage '%s' enum option '%s' has no choices", s->id, o->name);
        for (uint32_t k = 0; k < i; k++)
            if (!strcmp(s->options[k].name, o->name))
                return hk_sprintf("stage '%s' declares option '%s' twice", s->id, o->name);
        if (o->default_value) {
            int64_t iv;
            double dv;
            char *bad = hk_option_check(o, o->default_value, &iv, &dv);
            if (bad) {
                char *m = hk_sprintf("stage '%s' option '%s' has a bad default: %s", s->id,
                                     o->name, bad);
                free(bad);
                return m;
            }
        }
    }
    return NULL;
}
