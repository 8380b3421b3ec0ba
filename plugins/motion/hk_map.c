/* Joint-name tables: mocap joint name -> H-Anim joint name. */
#include "hk_motion.h"

#include "hk_file.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

void hkp_map_free(hkp_map *m)
{
    if (!m)
        return;
    free(m->rows);
    memset(m, 0, sizeof *m);
}

hk_status hkp_map_parse(const char *text, const char *source, hkp_map *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    snprintf(out->name, sizeof out->name, "%s", source);
    uint32_t cap = 0;
    unsigned line = 0;
    const char *p = text;
    while (*p) {
        line++;
        const char *e = strchr(p, '\n');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        char buf[512];
        if (len >= sizeof buf) {
            hkp_errf(diag, "%s:%u: line longer than %zu characters", source, line,
                     sizeof buf - 1);
            hkp_map_free(out);
            return HK_ERR_INPUT;
        }
        memcpy(buf, p, len);
        buf[len] = 0;
        p = e ? e + 1 : p + len;
        char *c = strchr(buf, '#');
        if (c)
            *c = 0;
        size_t l = strlen(buf);
        while (l && isspace((unsigned char)buf[l - 1]))
            buf[--l] = 0;
        char *s = buf;
        while (*s == ' ')
            s++;
        if (!*s)
            continue;
        char *tab = strchr(s, '\t');
        char *b = tab ? tab + 1 : NULL;
        if (tab) {
            *tab = 0;
            while (*b == '\t' || *b == ' ')
                b++;
        }
        size_t la = strlen(s), lb = b ? strlen(b) : 0;
        while (la && s[la - 1] == ' ')
            s[--la] = 0;
        if (!b || !lb || strchr(b, '\t')) {
            hkp_errf(diag, "%s:%u: expected 'mocap_joint<TAB>hanim_joint'", source, line);
            hkp_map_free(out);
            return HK_ERR_INPUT;
        }
        if (la >= HK_NAME_MAX || lb >= HK_NAME_MAX) {
            hkp_errf(diag, "%s:%u: joint name longer than %d characters", source, line,
                     HK_NAME_MAX - 1);
            hkp_map_free(out);
            return HK_ERR_INPUT;
        }
        if (out->count == cap) {
            uint32_t nc = cap ? 2 * cap : 32;
            hkp_map_row *r = realloc(out->rows, nc * sizeof *r);
            if (!r) {
                hkp_errf(diag, "%s: out of memory", source);
                hkp_map_free(out);
                return HK_ERR_INPUT;
            }
            out->rows = r;
            cap = nc;
        }
        memcpy(out->rows[out->count].mocap, s, la + 1);
        memcpy(out->rows[out->count].hanim, b, lb + 1);
        out->count++;
    }
    if (out->count == 0) {
        hkp_errf(diag, "%s: no 'mocap_joint<TAB>hanim_joint' rows", source);
        hkp_map_free(out);
        return HK_ERR_INPUT;
    }
    return HK_OK;
}

hk_status hkp_map_read_file(const char *path, hkp_map *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    char *buf;
    size_t len;
    /* a name table is small; refuse anything bigger */
    if (hkp_read_file(path, (size_t)1 << 20, &buf, &len, diag))
        return HK_ERR_INPUT;
    if (strlen(buf) != len) {
        free(buf);
        hkp_errf(diag, "%s: contains NUL bytes; expected a text table", path);
        return HK_ERR_INPUT;
    }
    int rc = hkp_map_parse(buf, path, out, diag);
    free(buf);
    return hkp_status_of(rc, HK_ERR_INPUT);
}

static const char *strip_ns(const char *s)
{
    const char *c = strrchr(s, ':');
    return c ? c + 1 : s;
}

/* 2: the same name, 1: equal without case and namespace, 0: different */
static int name_match(const char *table, const char *joint)
{
    if (!strcmp(table, joint))
        return 2;
    return strcasecmp(strip_ns(table), strip_ns(joint)) == 0;
}

int hkp_map_find(const hkp_map *map, const hk_motion *m, const char *hanim)
{
    for (int pass = 2; pass >= 1; pass--)
        for (uint32_t r = 0; r < map->count; r++) {
            if (strcmp(map->rows[r].hanim, hanim))
                continue;
            for (uint32_t j = 0; j < m->joint_count; j++)
                if (name_match(map->rows[r].mocap, m->joints[j].name) >= pass)
                    return (int)j;
        }
    return -1;
}

uint32_t hkp_map_score(const hkp_map *map, const hk_motion *m)
{
    uint32_t s = 0;
    for (uint32_t j = 0; j < m->joint_count; j++) {
        int best = 0;
        for (uint32_t r = 0; r < map->count; r++) {
            int k = name_match(map->rows[r].mocap, m->joints[j].name);
            if (k > best)
                best = k;
        }
        s += (uint32_t)best;
    }
    return s;
}

hk_status hkp_map_resolve(const char *spec, const hk_motion *m, hkp_map *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    if (strcmp(spec, "auto") == 0) {
        uint32_t best = 0;
        int bi = -1;
        for (int i = 0; i < 4; i++) {
            hkp_map t;
            if (hkp_map_parse(hkp_map_builtin_text(hkp_map_builtin_names[i]),
                             hkp_map_builtin_names[i], &t, diag))
                return HK_ERR_INPUT;
            uint32_t s = hkp_map_score(&t, m);
            if (s > best) {
                best = s;
                bi = i;
                hkp_map_free(out);
                *out = t;
            } else {
                hkp_map_free(&t);
            }
        }
        if (bi < 0) {
            hkp_errf(diag, "no joint-name table (cmu, makehuman, biovision, mixamo) matches any of the "
                     "motion's %u joints (the first is '%s'); give map: PATH to a table",
                     m->joint_count, m->joint_count ? m->joints[0].name : "");
            return HK_ERR_INPUT;
        }
        return HK_OK;
    }
    const char *text = hkp_map_builtin_text(spec);
    if (text)
        return hkp_status_of(hkp_map_parse(text, spec, out, diag), HK_ERR_INPUT);
    return hkp_status_of(hkp_map_read_file(spec, out, diag), HK_ERR_INPUT);
}
