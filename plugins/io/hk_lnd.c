/* Landmark files: CAESAR .lnd (latin-1, mm), plain CSV/TSV tables, and the TSV writer. */
#include "hk_io.h"

#include "hk_caesar.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct lm_build {
    hk_landmark *items;
    uint32_t n, cap;
} lm_build;

static int lm_push(lm_build *b, const hk_landmark *l)
{
    if (b->n == b->cap) {
        uint32_t nc = b->cap ? b->cap * 2 : 128;
        hk_landmark *q = realloc(b->items, nc * sizeof *q);
        if (!q)
            return -1;
        b->items = q;
        b->cap = nc;
    }
    b->items[b->n++] = *l;
    return 0;
}

static int lm_init(lm_build *b)
{
    memset(b, 0, sizeof *b);
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++) {
        hk_landmark l;
        memset(&l, 0, sizeof l);
        snprintf(l.name, sizeof l.name, "%s", hkp_caesar_landmark_names[i]);
        if (lm_push(b, &l))
            return -1;
    }
    return 0;
}

/* Places one row: its canonical slot, or appended as unmatched/duplicate. */
static int lm_place(lm_build *b, hkp_io_landmarks *out, const char *utf8_name, const double *xyz,
                    int present, int canonical_layout, const char *file, unsigned long line,
                    hkp_diag *diag)
{
    hk_landmark l;
    memset(&l, 0, sizeof l);
    snprintf(l.source_name, sizeof l.source_name, "%s", utf8_name);
    memcpy(l.point, xyz, sizeof l.point);
    l.flags = present ? HK_LANDMARK_PRESENT : 0;
    int idx = hkp_caesar_match(utf8_name);
    if (!canonical_layout || idx < 0) {
        snprintf(l.name, sizeof l.name, "%s", utf8_name);
        if (canonical_layout) {
            l.flags |= HK_LANDMARK_UNMATCHED;
            out->unmatched++;
            hkp_warn(diag, "%s:%lu: landmark '%s' matches no CAESAR landmark name; kept as "
                     "unmatched", file, line, utf8_name);
        }
        return lm_push(b, &l);
    }
    snprintf(l.name, sizeof l.name, "%s", hkp_caesar_landmark_names[idx]);
    hk_landmark *slot = &b->items[idx];
    if (!slot->source_name[0]) {
        *slot = l;
        return 0;
    }
    out->duplicates++;
    hkp_warn(diag, "%s:%lu: landmark '%s' (%s) appears twice; the later row is flagged as "
             "duplicate", file, line, utf8_name, l.name);
    l.flags |= HK_LANDMARK_DUPLICATE;
    if (!(slot->flags & HK_LANDMARK_PRESENT) && present) {
        /* Keep the row that has a point in the canonical slot. */
        hk_landmark old = *slot;
        *slot = l;
        slot->flags &= ~(uint32_t)HK_LANDMARK_DUPLICATE;
        old.flags |= HK_LANDMARK_DUPLICATE;
        return lm_push(b, &old);
    }
    return lm_push(b, &l);
}

static void lm_finish(lm_build *b, hkp_io_landmarks *out, int canonical_layout)
{
    out->items = b->items;
    out->count = b->n;
    out->absent = 0;
    if (canonical_layout)
        for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++)
            out->absent += !(b->items[i].flags & HK_LANDMARK_PRESENT);
    b->items = NULL;
}

typedef struct line_iter {
    const char *s, *end;
    unsigned long no;
} line_iter;

/* Next line without its CR/LF, as a NUL-terminated copy in dst (truncated to n). */
static int next_line(line_iter *it, char *dst, size_t n, size_t *full_len)
{
    if (it->s >= it->end)
        return 0;
    const char *nl = memchr(it->s, '\n', (size_t)(it->end - it->s));
    const char *le = nl ? nl : it->end;
    size_t len = (size_t)(le - it->s);
    if (len && it->s[len - 1] == '\r')
        len--;
    size_t c = len < n - 1 ? len : n - 1;
    memcpy(dst, it->s, c);
    dst[c] = 0;
    for (size_t i = 0; i < c; i++)
        if (dst[i] == 0)
            dst[i] = ' ';
    *full_len = len;
    it->s = nl ? nl + 1 : it->end;
    it->no++;
    return 1;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t l = strlen(s);
    while (l && (s[l - 1] == ' ' || s[l - 1] == '\t' || s[l - 1] == '\r'))
        s[--l] = 0;
    return s;
}

/* "KEY = value": key and value trimmed, or 0 when the line has no '='. */
static int key_value(char *line, char **key, char **val)
{
    char *eq = strchr(line, '=');
    if (!eq)
        return 0;
    *eq = 0;
    *key = trim(line);
    *val = trim(eq + 1);
    return **key != 0;
}

static int ieq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        char x = *a >= 'a' && *a <= 'z' ? (char)(*a - 32) : *a;
        char y = *b >= 'a' && *b <= 'z' ? (char)(*b - 32) : *b;
        if (x != y)
            return 0;
    }
    return *a == *b;
}

#define LND_LINE 1024

static const char *const lnd_cols[7] = {"index", "column 2", "column 3", "quality",
                                        "X", "Y", "Z"};

hk_status hkp_lnd_read_mem(const uint8_t *buf, size_t size, const char *name, hkp_io_landmarks *out,
                          hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    strcpy(out->units, "mm");
    double scale = 1.0;
    lm_build b;
    if (lm_init(&b)) {
        hkp_errf(diag, "%s: out of memory", name);
        return HK_ERR_INPUT;
    }
    line_iter it = {(const char *)buf, (const char *)buf + size, 0};
    char line[LND_LINE];
    size_t full;
    int in_rows = 0, ended = 0;
    unsigned long rows = 0, aux_line = 0;
    long end_count = -1;
    while (!ended && next_line(&it, line, sizeof line, &full)) {
        if (full >= sizeof line) {
            hkp_errf(diag, "%s:%lu: line too long (%zu bytes)", name, it.no, full);
            goto fail;
        }
        char *t = trim(line);
        if (!*t)
            continue;
        if (!in_rows) {
            char *k, *v;
            if (!key_value(t, &k, &v)) {
                hkp_warn(diag, "%s:%lu: ignoring header line without 'KEY = value'", name,
                         it.no);
                continue;
            }
            if (ieq(k, "AUX")) {
                in_rows = 1;
                aux_line = it.no;
            } else if (ieq(k, "UNITS")) {
                if (ieq(v, "MM"))
                    scale = 1.0;
                else if (ieq(v, "CM"))
                    scale = 10.0;
                else if (ieq(v, "M")) {
                    strcpy(out->units, "m");
                } else {
                    hkp_errf(diag, "%s:%lu: unknown UNITS '%.32s' (expected MM, CM or M)",
                             name, it.no, v);
                    goto fail;
                }
            } else if (ieq(k, "END")) {
                hkp_errf(diag, "%s:%lu: END line before the AUX line", name, it.no);
                goto fail;
            }
            continue;
        }
        /* Rows never contain '=', so such a line is END (or stray header). */
        if (strchr(t, '=')) {
            char *k, *v;
            if (key_value(t, &k, &v) && ieq(k, "END")) {
                char *e = NULL;
                long c = strtol(v, &e, 10);
                if (e != v && !*e)
                    end_count = c;
                ended = 1;
            } else {
                hkp_warn(diag, "%s:%lu: ignoring 'KEY = value' line among the landmark rows",
                         name, it.no);
            }
            continue;
        }
        double num[7];
        char *p = t;
        for (int c = 0; c < 7; c++) {
            while (*p == ' ' || *p == '\t')
                p++;
            char *w = p;
            while (*p && *p != ' ' && *p != '\t')
                p++;
            char save = *p;
            *p = 0;
            char *e = NULL;
            num[c] = *w ? strtod(w, &e) : 0;
            if (!*w || *e) {
                hkp_errf(diag, "%s:%lu: malformed landmark row: expected a number for %s "
                         "(rows are 'index n n quality X Y Z Name'), found '%.24s'", name,
                         it.no, lnd_cols[c], *w ? w : "end of line");
                goto fail;
            }
            if (!isfinite(num[c])) {
                hkp_errf(diag, "%s:%lu: %s is %s; expected a finite number", name, it.no,
                         lnd_cols[c], isnan(num[c]) ? "NaN" : "infinite");
                goto fail;
            }
            *p = save;
        }
        char *lname = trim(p);
        if (!*lname) {
            hkp_errf(diag, "%s:%lu: landmark row has no name after X Y Z", name, it.no);
            goto fail;
        }
        char u8[HK_NAME_MAX];
        hkp_io_latin1_to_utf8(lname, strlen(lname), u8, sizeof u8);
        double xyz[3] = {num[4] * scale, num[5] * scale, num[6] * scale};
        int present = !(num[4] == 0 && num[5] == 0 && num[6] == 0);
        if (lm_place(&b, out, u8, xyz, present, 1, name, it.no, diag)) {
            hkp_errf(diag, "%s: out of memory", name);
            goto fail;
        }
        rows++;
    }
    if (!aux_line) {
        hkp_errf(diag, "%s: no 'AUX = ...' line: expected the CAESAR header (KEY = value "
                 "lines), then AUX, the landmark rows and END", name);
        goto fail;
    }
    if (!ended) {
        hkp_errf(diag, "%s:%lu: no 'END = ...' line after the landmark rows that start "
                 "after line %lu (file truncated?)", name, it.no, aux_line);
        goto fail;
    }
    if (end_count >= 0 && (unsigned long)end_count != rows)
        hkp_warn(diag, "%s: END says %ld landmarks but %lu rows were read", name, end_count,
                 rows);
    lm_finish(&b, out, 1);
    return HK_OK;
fail:
    free(b.items);
    memset(out, 0, sizeof *out);
    return HK_ERR_INPUT;
}

hk_status hkp_lnd_read_file(const char *path, hkp_io_landmarks *out, hkp_diag *diag)
{
    uint8_t *buf;
    size_t size;
    memset(out, 0, sizeof *out);
    if (hkp_io_slurp(path, &buf, &size, diag))
        return HK_ERR_INPUT;
    hk_status r = hkp_lnd_read_mem(buf, size, path, out, diag);
    free(buf);
    return r;
}

/* ---- CSV / TSV ---- */

#define CSV_FIELDS 32

/* Splits on delim with "quoted" fields ("" inside quotes is one quote). */
static int split_fields(char *s, char delim, char **f, int max)
{
    int n = 0;
    for (;;) {
        if (n == max)
            return -1;
        while (*s == ' ' && delim != ' ')
            s++;
        if (*s == '"') {
            char *o = ++s;
            f[n++] = o;
            while (*s) {
                if (*s == '"' && s[1] == '"') {
                    *o++ = '"';
                    s += 2;
                } else if (*s == '"') {
                    s++;
                    break;
                } else {
                    *o++ = *s++;
                }
            }
            while (*s && *s != delim)
                s++;
            int more = *s == delim;
            *o = 0;
            if (!more)
                return n;
            s++;
            continue;
        }
        f[n++] = s;
        while (*s && *s != delim)
            s++;
        if (!*s)
            return n;
        *s++ = 0;
    }
}

static int num_field(const char *s, double *v)
{
    while (*s == ' ' || *s == '\t')
        s++;
    char *e = NULL;
    *v = strtod(s, &e);
    if (e == s)
        return -1;
    while (*e == ' ' || *e == '\t')
        e++;
    return *e ? -1 : 0;
}

typedef struct csv_row {
    char name[HK_NAME_MAX];
    double xyz[3];
    unsigned long line;
} csv_row;

hk_status hkp_lmcsv_read_mem(const uint8_t *buf, size_t size, const char *name, double scale,
                            const char *units, hkp_io_landmarks *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    snprintf(out->units, sizeof out->units, "%s", units ? units : "m");
    csv_row *rows = NULL;
    size_t nrows = 0, cap = 0;
    line_iter it = {(const char *)buf, (const char *)buf + size, 0};
    char line[LND_LINE];
    size_t full;
    int first = 1, any_match = 0;
    lm_build b = {0};
    while (next_line(&it, line, sizeof line, &full)) {
        if (full >= sizeof line) {
            hkp_errf(diag, "%s:%lu: line too long (%zu bytes)", name, it.no, full);
            goto fail;
        }
        char *t = trim(line);
        if (!*t || *t == '#')
            continue;
        char delim = strchr(t, '\t') ? '\t' : ',';
        char *f[CSV_FIELDS];
        int n = split_fields(t, delim, f, CSV_FIELDS);
        double xyz[3];
        const char *lname = NULL;
        char joined[LND_LINE];
        if (n >= 4 && !num_field(f[1], &xyz[0]) && !num_field(f[2], &xyz[1]) &&
            !num_field(f[3], &xyz[2])) {
            lname = f[0];
        } else if (delim == ',' && n > 4 && !num_field(f[n - 3], &xyz[0]) &&
                   !num_field(f[n - 2], &xyz[1]) && !num_field(f[n - 1], &xyz[2])) {
            /* An unquoted name with commas ("Waist, Preferred, Post."). */
            joined[0] = 0;
            for (int k = 0; k < n - 3; k++) {
                if (k)
                    strncat(joined, ",", sizeof joined - strlen(joined) - 1);
                strncat(joined, f[k], sizeof joined - strlen(joined) - 1);
            }
            lname = joined;
        } else if (first && n >= 4) {
            first = 0; /* a header row such as name,x,y,z */
            continue;
        } else {
            hkp_errf(diag, "%s:%lu: expected 'name%sx%sy%sz' with numeric x y z", name,
                     it.no, delim == '\t' ? "<TAB>" : ",", delim == '\t' ? "<TAB>" : ",",
                     delim == '\t' ? "<TAB>" : ",");
            goto fail;
        }
        first = 0;
        for (int k = 0; k < 3; k++)
            if (!isfinite(xyz[k])) {
                hkp_errf(diag, "%s:%lu: coordinate %c is %s; expected a finite number", name,
                         it.no, "xyz"[k], isnan(xyz[k]) ? "NaN" : "infinite");
                goto fail;
            }
        char nm[LND_LINE];
        snprintf(nm, sizeof nm, "%s", lname);
        char *tn = trim(nm);
        if (!*tn) {
            hkp_errf(diag, "%s:%lu: empty landmark name", name, it.no);
            goto fail;
        }
        if (nrows == cap) {
            size_t nc = cap ? cap * 2 : 128;
            csv_row *q = realloc(rows, nc * sizeof *q);
            if (!q) {
                hkp_errf(diag, "%s: out of memory", name);
                goto fail;
            }
            rows = q;
            cap = nc;
        }
        csv_row *r = &rows[nrows++];
        snprintf(r->name, sizeof r->name, "%s", tn);
        for (int k = 0; k < 3; k++)
            r->xyz[k] = xyz[k] * scale;
        r->line = it.no;
        any_match |= hkp_caesar_match(r->name) >= 0;
    }
    if (nrows == 0) {
        hkp_errf(diag, "%s: no landmark rows (expected 'name,x,y,z' lines)", name);
        goto fail;
    }
    if (any_match ? lm_init(&b) : 0)
        goto oom;
    for (size_t i = 0; i < nrows; i++)
        if (lm_place(&b, out, rows[i].name, rows[i].xyz, 1, any_match, name, rows[i].line, diag))
            goto oom;
    lm_finish(&b, out, any_match);
    free(rows);
    return HK_OK;
oom:
    hkp_errf(diag, "%s: out of memory", name);
fail:
    free(b.items);
    free(rows);
    memset(out, 0, sizeof *out);
    return HK_ERR_INPUT;
}

hk_status hkp_lmcsv_read_file(const char *path, double scale, const char *units,
                             hkp_io_landmarks *out, hkp_diag *diag)
{
    uint8_t *buf;
    size_t size;
    memset(out, 0, sizeof *out);
    if (hkp_io_slurp(path, &buf, &size, diag))
        return HK_ERR_INPUT;
    hk_status r = hkp_lmcsv_read_mem(buf, size, path, scale, units, out, diag);
    free(buf);
    return r;
}

hk_status hkp_lm_write_tsv(const char *path, const hk_landmark *items, uint32_t count, double scale,
                          hkp_diag *diag)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        hkp_errf(diag, "%s: cannot write: %s", path, strerror(errno));
        return HK_ERR_FAILED;
    }
    for (uint32_t i = 0; i < count; i++) {
        const hk_landmark *l = &items[i];
        if (!(l->flags & HK_LANDMARK_PRESENT) || (l->flags & HK_LANDMARK_DUPLICATE))
            continue;
        /* Tabs or newlines in a name would break the table. */
        char nm[HK_NAME_MAX];
        size_t k = 0;
        for (; k < sizeof nm - 1 && l->name[k]; k++)
            nm[k] = (l->name[k] == '\t' || l->name[k] == '\n' || l->name[k] == '\r') ? ' '
                                                                                     : l->name[k];
        nm[k] = 0;
        fprintf(f, "%s\t%.9g\t%.9g\t%.9g\n", nm, l->point[0] * scale, l->point[1] * scale,
                l->point[2] * scale);
    }
    int ok = !ferror(f);
    if (fclose(f))
        ok = 0;
    if (!ok) {
        hkp_errf(diag, "%s: write error: %s", path, strerror(errno));
        return HK_ERR_FAILED;
    }
    return HK_OK;
}
