/* hanimkit library: a static web site of a finished batch or experiment folder (docs/library.md).
 * Everything the browser needs is written beside index.html, and the body files are linked by
 * relative paths into the run folder, so the site opens from file:// with no server. */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hk_cli.h"
#include "hk_jsonp.h"
#include "hk_view.h"

/* library.js and library.css (host/library/), embedded at build time by embed_assets.cmake. */
extern const unsigned char hk_library_js[], hk_library_css[];
extern const size_t hk_library_js_len, hk_library_css_len;

static const char *const usage_library =
    "usage: hanimkit library RUNDIR -o SITEDIR [--targets FILE.tsv] [--title TEXT]\n"
    "                        [--three DIR] [-q]\n"
    "\n"
    "Writes a static web site of a finished batch or experiment folder (its summary.json and\n"
    "the bodies' folders): SITEDIR/index.html, a table of every body with its preview\n"
    "thumbnail, status and body measurements (metrics.anthropometry), sortable and filterable\n"
    "by any metric, and one page per body (SITEDIR/bodies/ID.html) with its preview images,\n"
    "its measurements and links to its files, and for each body with a .glb its 3D viewer\n"
    "(SITEDIR/view/ID.html, as hanimkit view writes it). The site links the run's files by relative\n"
    "paths and opens from disk with no server. Files whose content did not change are left\n"
    "alone, so running it again after `batch --resume` rewrites only what changed.\n"
    "\n"
    "options:\n"
    "  -o, --outdir SITEDIR  where to write the site (created; not RUNDIR itself)\n"
    "  --targets FILE.tsv    reference values per body, shown beside the measurements: a\n"
    "                        tab-separated header 'id' then metric names (stature_mm or\n"
    "                        metrics.anthropometry.stature_mm), one row per body\n"
    "  --title TEXT          the site's title (default: the run folder's name)\n"
    "  --three DIR           the npm package three for the viewer pages (default as hanimkit\n"
    "                        view: $HANIMKIT_THREE, the installed copy, or the source tree's)\n";

enum { OPT_TARGETS = HK_OPT_VERB, OPT_TITLE, OPT_THREE };

#define ANTHRO "metrics.anthropometry."

/* The index's default columns, in this order, and the body page's definitions. */
static const struct measure {
    const char *key, *label, *what;
} measures[] = {
    {"stature_mm", "Stature", "top of the head to the floor"},
    {"chest_girth_mm", "Chest", "tape girth at the bust points"},
    {"waist_girth_mm", "Waist", "tape girth at the preferred waist"},
    {"hip_girth_mm", "Hip", "tape girth at the trochanters"},
    {"chest_girth_loop_mm", "Chest loop", "exact section perimeter at the bust points"},
    {"waist_girth_loop_mm", "Waist loop", "exact section perimeter at the waist"},
    {"hip_girth_loop_mm", "Hip loop", "exact section perimeter at the trochanters"},
    {"arm_length_right_mm", "Arm R", "acromion - radiale - radial styloid, right"},
    {"arm_length_left_mm", "Arm L", "acromion - radiale - radial styloid, left"},
    {"crotch_height_mm", "Crotch h.", "Crotch landmark above the floor"},
    {"volume_l", "Volume", "enclosed volume"},
    {"surface_area_m2", "Area", "surface area"},
};
enum { NMEASURES = sizeof measures / sizeof measures[0] };

typedef struct body {
    char *id, *status, *reason, *stderr_tail;
    char *page;  /* "bodies/NAME.html" */
    char *view;  /* "view/NAME.html", or NULL: no viewer page */
    char *dir;   /* RUNDIR/ID */
    double *v;   /* one per column, NaN when absent */
    double *target;
    char **files; /* regular files of the body's folder, sorted */
    size_t nfiles;
} body;

struct named {
    const char *name;
    size_t col;
};

typedef struct lib {
    const char *rundir, *sitedir, *targets_path, *title, *three_arg;
    char *three; /* the three.js folder, or NULL: no viewer pages */
    char *rel;    /* SITEDIR to RUNDIR, relative, no trailing slash */
    char **cols;  /* metric names */
    size_t ncols;
    struct named *byname; /* the columns sorted by name (col_index) */
    body *b;
    size_t nb;
    size_t written, unchanged, removed;
} lib;

static void add_col(lib *L, const char *name)
{
    L->cols = hk_xrealloc(L->cols, (L->ncols + 1) * sizeof *L->cols);
    L->cols[L->ncols++] = hk_strdup(name);
}

/* Column of a metric name, by binary search (5,000 bodies with a hundred metrics each look up
 * half a million names). */
static long col_index(const lib *L, const char *name)
{
    size_t lo = 0, hi = L->ncols;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        int c = strcmp(L->byname[mid].name, name);
        if (!c)
            return (long)L->byname[mid].col;
        if (c < 0)
            lo = mid + 1;
        else
            hi = mid;
    }
    return -1;
}

static int cmp_cstr(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int cmp_named(const void *a, const void *b)
{
    return strcmp(((const struct named *)a)->name, ((const struct named *)b)->name);
}

/* The measures first in table order, the other anthropometry metrics, then the rest. */
static int col_rank(const char *c)
{
    if (strncmp(c, ANTHRO, strlen(ANTHRO)))
        return NMEASURES + 1;
    for (int i = 0; i < NMEASURES; i++)
        if (!strcmp(c + strlen(ANTHRO), measures[i].key))
            return i;
    return NMEASURES;
}

static int cmp_col(const void *a, const void *b)
{
    const char *x = *(char *const *)a, *y = *(char *const *)b;
    int rx = col_rank(x), ry = col_rank(y);
    return rx != ry ? (rx < ry ? -1 : 1) : strcmp(x, y);
}

static const char *unit_of(const char *key)
{
    static const char *const u[][2] = {{"_mm", "mm"}, {"_m2", "m²"}, {"_l", "L"},
                                       {"_s", "s"},   {"_kb", "kB"}, {"_pct", "%"},
                                       {"_deg", "°"}};
    size_t n = strlen(key);
    for (size_t i = 0; i < sizeof u / sizeof u[0]; i++) {
        size_t k = strlen(u[i][0]);
        if (n > k && !strcmp(key + n - k, u[i][0]))
            return u[i][1];
    }
    return "";
}

static const struct measure *measure_of(const char *col)
{
    if (strncmp(col, ANTHRO, strlen(ANTHRO)))
        return NULL;
    for (int i = 0; i < NMEASURES; i++)
        if (!strcmp(col + strlen(ANTHRO), measures[i].key))
            return &measures[i];
    return NULL;
}

/* A relative URL: every byte but the unreserved ones and '/' percent-encoded. */
static void url(hk_strbuf *s, const char *path)
{
    for (const unsigned char *p = (const unsigned char *)path; *p; p++) {
        if ((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') ||
            strchr("-._~/", *p))
            hk_sb_addn(s, (const char *)p, 1);
        else
            hk_sb_printf(s, "%%%02X", *p);
    }
}

/* The page's URL-safe file name; ids that map to the same name get -2, -3, ... */
static char *page_name(const lib *L, size_t upto, const char *id)
{
    hk_strbuf s = {0};
    hk_sb_add(&s, "bodies/");
    for (const char *p = id; *p; p++) {
        int ok = (*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') ||
                 *p == '-' || *p == '_' || (*p == '.' && p != id);
        hk_sb_addn(&s, ok ? p : "_", 1);
    }
    for (int k = 1;; k++) {
        char *name = k == 1 ? hk_sprintf("%s.html", s.s) : hk_sprintf("%s-%d.html", s.s, k);
        int taken = 0;
        for (size_t i = 0; i < upto && !taken; i++)
            taken = !strcmp(L->b[i].page, name);
        if (!taken) {
            hk_sb_free(&s);
            return name;
        }
        free(name);
    }
}

/* Path from directory `from` to `to` (both absolute, resolved). */
static char *relative_path(const char *from, const char *to)
{
    size_t i = 0, common = 0;
    while (from[i] && from[i] == to[i]) {
        if (from[i] == '/')
            common = i;
        i++;
    }
    if (!from[i] && (!to[i] || to[i] == '/'))
        common = i;
    else if (!to[i] && from[i] == '/')
        common = i;
    hk_strbuf s = {0};
    hk_sb_add(&s, "");
    for (const char *p = from + common; *p; p++)
        if (*p == '/')
            hk_sb_add(&s, s.len ? "/.." : "..");
    const char *rest = to + common;
    while (*rest == '/')
        rest++;
    if (*rest) {
        if (s.len)
            hk_sb_add(&s, "/");
        hk_sb_add(&s, rest);
    }
    if (!s.len)
        hk_sb_add(&s, ".");
    return s.s;
}

static int is_dir(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

/* The body's own files: regular, not hidden, not a writer's temporary. */
static void list_files(body *b)
{
    DIR *d = opendir(b->dir);
    if (!d)
        return;
    size_t cap = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.' || strstr(e->d_name, ".hk-tmp-"))
            continue;
        char *p = hk_sprintf("%s/%s", b->dir, e->d_name);
        struct stat st;
        int reg = stat(p, &st) == 0 && S_ISREG(st.st_mode);
        free(p);
        if (!reg)
            continue;
        hk_grow(&b->files, &cap, b->nfiles, sizeof *b->files);
        b->files[b->nfiles++] = hk_strdup(e->d_name);
    }
    closedir(d);
    if (b->nfiles)
        qsort(b->files, b->nfiles, sizeof *b->files, cmp_cstr);
}

static int has_file(const body *b, const char *name)
{
    for (size_t i = 0; i < b->nfiles; i++)
        if (!strcmp(b->files[i], name))
            return 1;
    return 0;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && !strcmp(s + n - k, suffix);
}

static int load_summary(lib *L)
{
    char *path = hk_sprintf("%s/summary.json", L->rundir);
    char *text = hk_read_text(path);
    if (!text) {
        hk_diag(HK_LOG_ERROR,
                "%s: cannot read it (%s): RUNDIR must be the output folder of `hanimkit batch` "
                "or `hanimkit experiment` (Slurm shards: merge them with `hanimkit report` first)",
                path, strerror(errno));
        free(path);
        return -1;
    }
    char *err = NULL;
    hk_jv *j = hk_jv_parse(text, &err);
    free(text);
    const hk_jv *bodies = j ? hk_jv_get(j, "bodies") : NULL;
    if (!j || !bodies || bodies->type != HK_JV_ARRAY) {
        hk_diag(HK_LOG_ERROR, "%s: %s%s", path, j ? "expected an object with a 'bodies' array"
                                                  : "not valid JSON: ",
                j ? "" : (err ? err : "?"));
        free(err);
        free(path);
        hk_jv_free(j);
        return -1;
    }
    L->b = hk_xcalloc(bodies->count + 1, sizeof *L->b);
    for (size_t i = 0; i < bodies->count; i++) {
        const hk_jv *r = bodies->items[i];
        const char *id = hk_jv_str(hk_jv_get(r, "id"));
        if (!id || !*id || strstr(id, "..") || id[0] == '/') {
            hk_diag(HK_LOG_ERROR, "%s: body %zu: expected an 'id' naming a folder inside RUNDIR",
                    path, i + 1);
            free(path);
            hk_jv_free(j);
            return -1;
        }
        const hk_jv *vals = hk_jv_get(r, "values");
        for (size_t k = 0; vals && vals->type == HK_JV_OBJECT && k < vals->count; k++)
            if (vals->items[k]->type == HK_JV_NUMBER)
                add_col(L, vals->keys[k]);
    }
    add_col(L, "wall_s");
    add_col(L, "peak_rss_kb");
    /* every body's names, then each once */
    qsort(L->cols, L->ncols, sizeof *L->cols, cmp_cstr);
    size_t nc = 0;
    for (size_t i = 0; i < L->ncols; i++) {
        if (nc && !strcmp(L->cols[nc - 1], L->cols[i]))
            free(L->cols[i]);
        else
            L->cols[nc++] = L->cols[i];
    }
    L->ncols = nc;
    qsort(L->cols, L->ncols, sizeof *L->cols, cmp_col);
    L->byname = hk_xcalloc(L->ncols + 1, sizeof *L->byname);
    for (size_t i = 0; i < L->ncols; i++)
        L->byname[i] = (struct named){L->cols[i], i};
    qsort(L->byname, L->ncols, sizeof *L->byname, cmp_named);
    for (size_t i = 0; i < bodies->count; i++) {
        const hk_jv *r = bodies->items[i];
        body *b = &L->b[L->nb];
        b->id = hk_strdup(hk_jv_str(hk_jv_get(r, "id")));
        const char *st = hk_jv_str(hk_jv_get(r, "status"));
        b->status = hk_strdup(st ? st : "unknown");
        const char *why = hk_jv_str(hk_jv_get(r, "reason"));
        b->reason = why ? hk_strdup(why) : NULL;
        const char *tail = hk_jv_str(hk_jv_get(r, "stderr_tail"));
        b->stderr_tail = tail ? hk_strdup(tail) : NULL;
        b->v = hk_xcalloc(L->ncols, sizeof *b->v);
        b->target = hk_xcalloc(L->ncols, sizeof *b->target);
        for (size_t c = 0; c < L->ncols; c++)
            b->v[c] = b->target[c] = NAN;
        const hk_jv *vals = hk_jv_get(r, "values");
        for (size_t k = 0; vals && vals->type == HK_JV_OBJECT && k < vals->count; k++) {
            long c = col_index(L, vals->keys[k]);
            if (c >= 0)
                b->v[c] = hk_jv_num(vals->items[k], NAN);
        }
        b->v[col_index(L, "wall_s")] = hk_jv_num(hk_jv_get(r, "wall_s"), NAN);
        const hk_jv *rss = hk_jv_get(r, "peak_rss_kb");
        b->v[col_index(L, "peak_rss_kb")] = rss ? hk_jv_num(rss, NAN) : NAN;
        b->dir = hk_sprintf("%s/%s", L->rundir, b->id);
        list_files(b);
        b->page = page_name(L, L->nb, b->id);
        L->nb++;
    }
    hk_jv_free(j);
    free(path);
    return 0;
}

/* Splits a tab-separated line in place; returns the field count (at most max). */
static size_t split_tabs(char *line, char **f, size_t max)
{
    size_t n = 0;
    for (char *p = line;; p++) {
        if (n < max)
            f[n] = p;
        n++;
        p = strchr(p, '\t');
        if (!p)
            break;
        *p = 0;
    }
    return n < max ? n : max;
}

static int load_targets(lib *L)
{
    char *text = hk_read_text(L->targets_path);
    if (!text) {
        hk_diag(HK_LOG_ERROR, "%s: cannot read it (%s)", L->targets_path, strerror(errno));
        return -1;
    }
    enum { MAXF = 512 };
    char *f[MAXF];
    long map[MAXF];
    size_t nhead = 0, lineno = 0, unknown_ids = 0;
    int rc = 0;
    char *save = NULL;
    for (char *line = text; line && !rc; line = save) {
        save = strchr(line, '\n');
        if (save)
            *save++ = 0;
        lineno++;
        size_t len = strlen(line);
        if (len && line[len - 1] == '\r')
            line[--len] = 0;
        if (!len || line[0] == '#')
            continue;
        size_t n = split_tabs(line, f, MAXF);
        if (!nhead) {
            if (strcmp(f[0], "id") || n < 2) {
                hk_diag(HK_LOG_ERROR, "%s:%zu: expected a tab-separated header 'id' then metric "
                                      "names",
                        L->targets_path, lineno);
                rc = -1;
                break;
            }
            for (size_t k = 1; k < n; k++) {
                map[k] = col_index(L, f[k]);
                if (map[k] < 0) {
                    char *full = hk_sprintf(ANTHRO "%s", f[k]);
                    map[k] = col_index(L, full);
                    free(full);
                }
                if (map[k] < 0) {
                    hk_diag(HK_LOG_ERROR, "%s:%zu: column %zu: '%s' is no metric of the run "
                                          "(e.g. stature_mm, chest_girth_mm)",
                            L->targets_path, lineno, k + 1, f[k]);
                    rc = -1;
                    break;
                }
            }
            nhead = n;
            continue;
        }
        if (n != nhead) {
            hk_diag(HK_LOG_ERROR, "%s:%zu: %zu fields, expected %zu as in the header",
                    L->targets_path, lineno, n, nhead);
            rc = -1;
            break;
        }
        body *b = NULL;
        for (size_t i = 0; i < L->nb && !b; i++)
            if (!strcmp(L->b[i].id, f[0]))
                b = &L->b[i];
        if (!b) {
            unknown_ids++;
            continue;
        }
        for (size_t k = 1; k < n && !rc; k++) {
            if (!*f[k])
                continue;
            char *end;
            double v = strtod(f[k], &end);
            if (end == f[k] || *end || !isfinite(v)) {
                hk_diag(HK_LOG_ERROR, "%s:%zu: column %zu: expected a number, got '%s'",
                        L->targets_path, lineno, k + 1, f[k]);
                rc = -1;
            }
            b->target[map[k]] = v;
        }
    }
    if (!rc && !nhead) {
        hk_diag(HK_LOG_ERROR, "%s: no header line ('id' then metric names)", L->targets_path);
        rc = -1;
    }
    if (!rc && unknown_ids)
        hk_diag(HK_LOG_WARN, "%s: %zu rows name bodies that are not in the run", L->targets_path,
                unknown_ids);
    free(text);
    return rc;
}

/* Writes SITEDIR/rel unless it already holds exactly these bytes. */
static int put(lib *L, const char *rel, const void *data, size_t len)
{
    char *path = hk_sprintf("%s/%s", L->sitedir, rel);
    FILE *f = fopen(path, "rb");
    int same = 0;
    if (f) {
        struct stat st;
        if (fstat(fileno(f), &st) == 0 && (size_t)st.st_size == len) {
            char *old = hk_xmalloc(len + 1);
            same = fread(old, 1, len, f) == len && !memcmp(old, data, len);
            free(old);
        }
        fclose(f);
    }
    int rc = 0;
    if (same)
        L->unchanged++;
    else if (hk_write_file_atomic(path, data, len) != 0) {
        hk_diag(HK_LOG_ERROR, "%s: cannot write it (%s)", path, strerror(errno));
        rc = -1;
    } else
        L->written++;
    free(path);
    return rc;
}

/* As library.js shows them: lengths to 0.1 mm, counts whole, the rest to 4 digits. */
static void fmt_value(hk_strbuf *s, double v, const char *key)
{
    if (!isfinite(v))
        hk_sb_add(s, "");
    else if (ends_with(key, "_mm") || fabs(v) >= 1000)
        hk_sb_printf(s, "%.1f", v);
    else if (v == floor(v))
        hk_sb_printf(s, "%.0f", v);
    else
        hk_sb_printf(s, "%.4g", v);
}

static void head(hk_strbuf *s, const char *title, const char *up)
{
    hk_sb_add(s, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                 "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                 "<title>");
    hk_sb_add_html(s, title);
    hk_sb_printf(s, "</title>\n<link rel=\"stylesheet\" href=\"%slibrary.css\">\n</head>\n", up);
}

static char *index_js(const lib *L)
{
    hk_json j = {0};
    hk_json_begin_object(&j);
    hk_json_kv_string(&j, "title", L->title);
    hk_json_key(&j, "columns");
    hk_json_begin_array(&j);
    for (size_t c = 0; c < L->ncols; c++) {
        const struct measure *m = measure_of(L->cols[c]);
        hk_json_begin_object(&j);
        hk_json_kv_string(&j, "key", L->cols[c]);
        hk_json_kv_string(&j, "label", m ? m->label : L->cols[c]);
        hk_json_kv_string(&j, "unit", unit_of(L->cols[c]));
        hk_json_kv_bool(&j, "measure", m != NULL);
        hk_json_end_object(&j);
    }
    hk_json_end_array(&j);
    hk_json_key(&j, "bodies");
    hk_json_begin_array(&j);
    for (size_t i = 0; i < L->nb; i++) {
        const body *b = &L->b[i];
        hk_json_begin_object(&j);
        hk_json_kv_string(&j, "id", b->id);
        hk_json_kv_string(&j, "status", b->status);
        hk_json_kv_string(&j, "reason", b->reason);
        hk_json_kv_string(&j, "page", b->page);
        hk_json_kv_string(&j, "view", b->view ? b->view : "");
        hk_strbuf t = {0};
        if (has_file(b, "preview.png")) {
            url(&t, L->rel);
            hk_sb_add(&t, "/");
            url(&t, b->id);
            hk_sb_add(&t, "/preview.png");
        }
        hk_json_kv_string(&j, "thumb", t.s);
        hk_sb_free(&t);
        hk_json_key(&j, "v");
        hk_json_begin_array(&j);
        for (size_t c = 0; c < L->ncols; c++)
            hk_json_number(&j, b->v[c]);
        hk_json_end_array(&j);
        hk_json_end_object(&j);
        hk_sb_add(&j.out, "\n");
    }
    hk_json_end_array(&j);
    hk_json_end_object(&j);
    /* A script, not a JSON file: browsers do not let a page opened from disk fetch() files. */
    char *out = hk_sprintf("window.HK_LIBRARY = %s;\n", j.out.s);
    hk_sb_free(&j.out);
    return out;
}

static char *index_html(const lib *L)
{
    hk_strbuf s = {0};
    head(&s, L->title, "");
    hk_sb_add(&s, "<body>\n<header><h1>");
    hk_sb_add_html(&s, L->title);
    hk_sb_add(&s, "</h1><p id=\"counts\"></p></header>\n"
                  "<form id=\"controls\" onsubmit=\"return false\">\n"
                  "<label>Search id <input id=\"search\" type=\"search\" "
                  "placeholder=\"part of an id\"></label>\n"
                  "<label>Status <select id=\"status\"><option value=\"\">all</option>"
                  "<option value=\"ok\">ok</option><option value=\"!ok\">not ok</option>"
                  "</select></label>\n"
                  "<label>Filter <select id=\"filter-col\"></select></label>\n"
                  "<label>from <input id=\"filter-min\" type=\"number\" step=\"any\"></label>\n"
                  "<label>to <input id=\"filter-max\" type=\"number\" step=\"any\"></label>\n"
                  "<label>Add column <select id=\"add-col\"></select></label>\n"
                  "</form>\n"
                  "<table id=\"bodies\"><thead></thead><tbody></tbody></table>\n"
                  "<nav id=\"pager\"><button type=\"button\" id=\"prev\">previous</button> "
                  "<span id=\"range\"></span> <button type=\"button\" id=\"next\">next</button>"
                  "</nav>\n"
                  "<noscript><p>The table needs JavaScript; every body's page is in "
                  "<a href=\"bodies/\">bodies/</a>.</p></noscript>\n"
                  "<script src=\"data/index.js\"></script>\n"
                  "<script src=\"library.js\"></script>\n</body>\n</html>\n");
    return s.s;
}

static char *body_html(const lib *L, const body *b)
{
    hk_strbuf s = {0};
    head(&s, b->id, "../");
    hk_sb_add(&s, "<body>\n<header><p><a href=\"../index.html\">&larr; ");
    hk_sb_add_html(&s, L->title);
    hk_sb_add(&s, "</a></p><h1>");
    hk_sb_add_html(&s, b->id);
    hk_sb_printf(&s, "</h1><p>status <span class=\"status %s\">", strcmp(b->status, "ok") ? "bad" : "ok");
    hk_sb_add_html(&s, b->status);
    hk_sb_add(&s, "</span>");
    if (b->reason && *b->reason) {
        hk_sb_add(&s, ": <span class=\"reason\">");
        hk_sb_add_html(&s, b->reason);
        hk_sb_add(&s, "</span>");
    }
    hk_sb_add(&s, "</p>");
    if (b->view) {
        hk_sb_add(&s, "<p><a id=\"viewer\" href=\"../");
        url(&s, b->view);
        hk_sb_add(&s, "\">Open the 3D viewer</a> (the animated humanoid, its skeleton and "
                      "segmentation)</p>");
    }
    hk_sb_add(&s, "</header>\n");
    hk_strbuf base = {0};
    hk_sb_add(&base, "../");
    url(&base, L->rel);
    hk_sb_add(&base, "/");
    url(&base, b->id);
    hk_sb_add(&base, "/");

    int pngs = 0;
    for (size_t i = 0; i < b->nfiles; i++)
        pngs += ends_with(b->files[i], ".png");
    if (pngs) {
        hk_sb_add(&s, "<section id=\"previews\"><h2>Preview</h2>\n");
        for (size_t i = 0; i < b->nfiles; i++) {
            if (!ends_with(b->files[i], ".png"))
                continue;
            hk_sb_printf(&s, "<figure><a href=\"%s", base.s);
            url(&s, b->files[i]);
            hk_sb_printf(&s, "\"><img class=\"preview\" src=\"%s", base.s);
            url(&s, b->files[i]);
            hk_sb_add(&s, "\" alt=\"");
            hk_sb_add_html(&s, b->files[i]);
            hk_sb_add(&s, "\"></a><figcaption>");
            hk_sb_add_html(&s, b->files[i]);
            hk_sb_add(&s, "</figcaption></figure>\n");
        }
        hk_sb_add(&s, "</section>\n");
    }

    int any_target = 0, any_measure = 0;
    for (size_t c = 0; c < L->ncols; c++) {
        any_target |= isfinite(b->target[c]);
        any_measure |= !strncmp(L->cols[c], ANTHRO, strlen(ANTHRO)) && isfinite(b->v[c]);
    }
    if (any_measure || any_target) {
        hk_sb_add(&s, "<section><h2>Body measurements</h2>\n<table id=\"measures\">"
                      "<thead><tr><th>measurement</th><th>value</th><th>unit</th>");
        if (any_target)
            hk_sb_add(&s, "<th>target</th><th>difference</th>");
        hk_sb_add(&s, "<th>definition</th></tr></thead>\n<tbody>\n");
        for (size_t c = 0; c < L->ncols; c++) {
            if (strncmp(L->cols[c], ANTHRO, strlen(ANTHRO)) ||
                (!isfinite(b->v[c]) && !isfinite(b->target[c])))
                continue;
            const struct measure *m = measure_of(L->cols[c]);
            hk_sb_add(&s, "<tr data-key=\"");
            hk_sb_add_html(&s, L->cols[c]);
            hk_sb_add(&s, "\"><td>");
            hk_sb_add_html(&s, m ? m->label : L->cols[c] + strlen(ANTHRO));
            hk_sb_add(&s, "</td><td class=\"num\">");
            fmt_value(&s, b->v[c], L->cols[c]);
            hk_sb_add(&s, "</td><td>");
            hk_sb_add_html(&s, unit_of(L->cols[c]));
            hk_sb_add(&s, "</td>");
            if (any_target) {
                hk_sb_add(&s, "<td class=\"num\">");
                fmt_value(&s, b->target[c], L->cols[c]);
                hk_sb_add(&s, "</td><td class=\"num\">");
                if (isfinite(b->v[c]) && isfinite(b->target[c]))
                    hk_sb_printf(&s, "%+.1f", b->v[c] - b->target[c]);
                hk_sb_add(&s, "</td>");
            }
            hk_sb_add(&s, "<td>");
            hk_sb_add_html(&s, m ? m->what : "");
            hk_sb_add(&s, "</td></tr>\n");
        }
        hk_sb_add(&s, "</tbody></table></section>\n");
    }

    if (b->nfiles) {
        hk_sb_add(&s, "<section><h2>Files</h2>\n<ul id=\"files\">\n");
        for (size_t i = 0; i < b->nfiles; i++) {
            char *p = hk_sprintf("%s/%s", b->dir, b->files[i]);
            struct stat st;
            long long size = stat(p, &st) == 0 ? (long long)st.st_size : -1;
            free(p);
            hk_sb_printf(&s, "<li><a href=\"%s", base.s);
            url(&s, b->files[i]);
            hk_sb_add(&s, "\" download>");
            hk_sb_add_html(&s, b->files[i]);
            hk_sb_printf(&s, "</a> <span class=\"size\">%.1f kB</span></li>\n",
                         (double)size / 1024.0);
        }
        hk_sb_add(&s, "</ul></section>\n");
    }

    hk_sb_add(&s, "<section><h2>All metrics</h2>\n<details><summary>every metric the run "
                  "recorded</summary>\n<table id=\"metrics\"><tbody>\n");
    for (size_t c = 0; c < L->ncols; c++) {
        if (!isfinite(b->v[c]))
            continue;
        hk_sb_add(&s, "<tr><td>");
        hk_sb_add_html(&s, L->cols[c]);
        hk_sb_add(&s, "</td><td class=\"num\">");
        hk_sb_printf(&s, "%.9g", b->v[c]);
        hk_sb_add(&s, "</td></tr>\n");
    }
    hk_sb_add(&s, "</tbody></table></details></section>\n");
    if (b->stderr_tail && *b->stderr_tail && strcmp(b->status, "ok")) {
        hk_sb_add(&s, "<section><h2>Log</h2><pre>");
        hk_sb_add_html(&s, b->stderr_tail);
        hk_sb_add(&s, "</pre></section>\n");
    }
    hk_sb_add(&s, "</body>\n</html>\n");
    hk_sb_free(&base);
    return s.s;
}

static int keeps(const lib *L, const char *rel)
{
    for (size_t i = 0; i < L->nb; i++) {
        const body *b = &L->b[i];
        if (!strcmp(b->page, rel))
            return 1;
        if (b->view) {
            size_t n = strlen(b->view) - strlen(".html");
            if (!strcmp(b->view, rel) ||
                (!strncmp(b->view, rel, n) && !strcmp(rel + n, ".stamp")))
                return 1;
        }
    }
    return 0;
}

/* Pages (and viewer stamps) of bodies that are no longer in the run or have no viewer now. */
static void remove_stale(lib *L, const char *folder)
{
    char *dir = hk_sprintf("%s/%s", L->sitedir, folder);
    DIR *d = opendir(dir);
    if (d) {
        struct dirent *e;
        while ((e = readdir(d))) {
            if (!ends_with(e->d_name, ".html") && !ends_with(e->d_name, ".stamp"))
                continue;
            char *rel = hk_sprintf("%s/%s", folder, e->d_name);
            if (!keeps(L, rel)) {
                char *p = hk_sprintf("%s/%s", L->sitedir, rel);
                if (unlink(p) == 0)
                    L->removed++;
                free(p);
            }
            free(rel);
        }
        closedir(d);
    }
    free(dir);
}

/* The file of the body's folder named `name`, else the first ending in `suffix`, or NULL. */
static const char *body_file(const body *b, const char *name, const char *suffix)
{
    if (has_file(b, name))
        return name;
    for (size_t i = 0; suffix && i < b->nfiles; i++)
        if (ends_with(b->files[i], suffix))
            return b->files[i];
    return NULL;
}

/* The body's viewer page (hk_view_write), rewritten only when its stamp (hk_view_stamp: the
 * .glb, the rules, three.js and the viewer itself) changed. A body whose page cannot be made
 * gets a warning and no viewer, not a failed library. */
static int put_view(lib *L, body *b)
{
    const char *glb = body_file(b, "body.glb", ".glb");
    if (!L->three || !glb || strcmp(b->status, "ok"))
        return 0;
    const char *rules = body_file(b, "segmentation.json", NULL);
    char *view = hk_sprintf("view/%s", b->page + strlen("bodies/"));
    char *glb_path = hk_sprintf("%s/%s", b->dir, glb);
    char *rules_path = rules ? hk_sprintf("%s/%s", b->dir, rules) : NULL;
    char *out = hk_sprintf("%s/%s", L->sitedir, view);
    char *title = hk_sprintf("%s: %s", L->title, b->id);
    char *stamp_rel = hk_sprintf("%.*s.stamp", (int)(strlen(view) - strlen(".html")), view);
    char *stamp_path = hk_sprintf("%s/%s", L->sitedir, stamp_rel);
    hk_view_page page = {glb_path, rules_path, L->three, title, out};
    char *stamp = hk_view_stamp(&page, L->three);
    char *old = hk_read_text(stamp_path);
    struct stat st;
    int rc = 0;
    if (old && !strcmp(old, stamp) && stat(out, &st) == 0) {
        L->unchanged += 2;
        b->view = view;
        view = NULL;
    } else {
        char *err = NULL;
        char *probe = hk_sprintf("%s/view/.", L->sitedir);
        hk_mkdirs(probe);
        free(probe);
        if (hk_view_write(&page, &err)) {
            hk_diag(HK_LOG_WARN, "%s: no viewer page: %s", b->id, err);
            free(err);
        } else {
            L->written++;
            rc = put(L, stamp_rel, stamp, strlen(stamp));
            b->view = view;
            view = NULL;
        }
    }
    free(old);
    free(stamp);
    free(stamp_path);
    free(stamp_rel);
    free(title);
    free(out);
    free(rules_path);
    free(glb_path);
    free(view);
    return rc;
}

static void lib_free(lib *L)
{
    for (size_t i = 0; i < L->nb; i++) {
        body *b = &L->b[i];
        free(b->id);
        free(b->status);
        free(b->reason);
        free(b->stderr_tail);
        free(b->page);
        free(b->view);
        free(b->dir);
        free(b->v);
        free(b->target);
        for (size_t k = 0; k < b->nfiles; k++)
            free(b->files[k]);
        free(b->files);
    }
    free(L->b);
    for (size_t c = 0; c < L->ncols; c++)
        free(L->cols[c]);
    free(L->cols);
    free(L->byname);
    free(L->rel);
    free(L->three);
}

static int build(lib *L)
{
    if (!is_dir(L->rundir)) {
        hk_diag(HK_LOG_ERROR, "%s: not a folder (expected a batch or experiment output folder)",
                L->rundir);
        return HK_EXIT_BAD;
    }
    if (load_summary(L) || (L->targets_path && load_targets(L)))
        return HK_EXIT_BAD;
    char *probe = hk_sprintf("%s/.", L->sitedir);
    int mk = hk_mkdirs(probe);
    free(probe);
    char run_real[PATH_MAX], site_real[PATH_MAX];
    if (mk != 0 || !realpath(L->sitedir, site_real)) {
        hk_diag(HK_LOG_ERROR, "%s: cannot create the folder (%s)", L->sitedir, strerror(errno));
        return HK_EXIT_BAD;
    }
    if (!realpath(L->rundir, run_real)) {
        hk_diag(HK_LOG_ERROR, "%s: %s", L->rundir, strerror(errno));
        return HK_EXIT_BAD;
    }
    if (!strcmp(run_real, site_real)) {
        hk_diag(HK_LOG_ERROR, "%s: SITEDIR must not be RUNDIR itself (e.g. use %s/library)",
                L->sitedir, L->rundir);
        return HK_EXIT_BAD;
    }
    L->rel = relative_path(site_real, run_real);
    int rc = put(L, "library.css", hk_library_css, hk_library_css_len) ||
             put(L, "library.js", hk_library_js, hk_library_js_len);
    char *tried = NULL;
    L->three = hk_view_find_three(L->three_arg, &tried);
    if (!L->three)
        hk_diag(HK_LOG_WARN, "no viewer pages: three.js not found (looked in: %s); run "
                             "scripts/setup-node.sh, or give --three DIR",
                tried && *tried ? tried : "nowhere");
    free(tried);
    for (size_t i = 0; i < L->nb && !rc; i++)
        rc = put_view(L, &L->b[i]);
    for (size_t i = 0; i < L->nb && !rc; i++) {
        char *page = body_html(L, &L->b[i]);
        rc = put(L, L->b[i].page, page, strlen(page));
        free(page);
    }
    if (!rc) {
        char *js = index_js(L);
        rc = put(L, "data/index.js", js, strlen(js));
        free(js);
    }
    if (!rc) { /* last, so the index never lists a page that is not written yet */
        char *idx = index_html(L);
        rc = put(L, "index.html", idx, strlen(idx));
        free(idx);
    }
    if (rc)
        return HK_EXIT_BAD;
    remove_stale(L, "bodies");
    remove_stale(L, "view");
    size_t ok = 0;
    for (size_t i = 0; i < L->nb; i++)
        ok += !strcmp(L->b[i].status, "ok");
    hk_diag(HK_LOG_INFO, "library: %zu bodies (%zu ok, %zu not), %zu files written, %zu "
                         "unchanged, %zu stale pages removed: %s/index.html",
            L->nb, ok, L->nb - ok, L->written, L->unchanged, L->removed, L->sitedir);
    return 0;
}

static int library_option(void *user, int opt, const char *arg)
{
    lib *L = user;
    switch (opt) {
    case 'o': L->sitedir = arg; return HK_CLI_GO;
    case OPT_TARGETS: L->targets_path = arg; return HK_CLI_GO;
    case OPT_TITLE: L->title = arg; return HK_CLI_GO;
    case OPT_THREE: L->three_arg = arg; return HK_CLI_GO;
    default: return HK_CLI_PASS;
    }
}

int hk_cmd_library(hk_cli *c, int argc, char **argv)
{
    static const struct option longopts[] = {{"outdir", required_argument, NULL, 'o'},
                                             {"targets", required_argument, NULL, OPT_TARGETS},
                                             {"title", required_argument, NULL, OPT_TITLE},
                                             {"three", required_argument, NULL, OPT_THREE},
                                             {NULL, 0, NULL, 0}};
    lib L = {0};
    hk_cli_verb verb = {usage_library, "o:", longopts, HK_CLI_HELP | HK_CLI_LOG, library_option,
                        &L, 1, 1, "expected one RUNDIR", "expected one RUNDIR", 0};
    int rc = hk_cli_parse(c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        return rc;
    if (!L.sitedir)
        return hk_cli_usage_error(usage_library, "missing -o SITEDIR");
    L.rundir = argv[optind];
    char *name = NULL;
    if (!L.title) {
        char real[PATH_MAX];
        const char *p = realpath(L.rundir, real) ? real : L.rundir;
        const char *slash = strrchr(p, '/');
        name = hk_sprintf("hanimkit library: %s", slash && slash[1] ? slash + 1 : p);
        L.title = name;
    }
    rc = build(&L);
    lib_free(&L);
    free(name);
    return rc;
}
