/* hanimkit batch: the bodies of a batch, from a manifest (TSV) or a glob of mesh files. */
#include <errno.h>
#include <glob.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hk_batch_int.h"

static int valid_id(const char *id)
{
    if (!*id || id[0] == '.' || strlen(id) > 200)
        return 0;
    for (const char *p = id; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
              *p == '_' || *p == '-' || *p == '.'))
            return 0;
    return 1;
}

static void free_kv_list(hk_kv *kv, size_t n)
{
    for (size_t k = 0; k < n; k++) {
        free(kv[k].key);
        free(kv[k].value);
    }
    free(kv);
}

void hk_batch_jobs_free(hk_batch_job *jobs, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        free(jobs[i].id);
        free(jobs[i].pipeline);
        free_kv_list(jobs[i].inputs, jobs[i].input_count);
        free_kv_list(jobs[i].sets, jobs[i].set_count);
        free(jobs[i].versions);
    }
    free(jobs);
}

static int has_input(const hk_pipeline *pl, const char *name)
{
    for (size_t i = 0; i < pl->input_count; i++)
        if (!strcmp(pl->inputs[i].name, name))
            return 1;
    return 0;
}

/* A manifest: a TSV whose header is "id" plus input names (and STAGE.OPTION columns for
 * per-body options); one body per line. */
static int read_manifest(const char *path, const hk_pipeline *pl, hk_batch_job **out, size_t *count,
                         char **err)
{
    char *text = hk_read_text(path);
    if (!text) {
        *err = hk_sprintf("%s: cannot open the manifest: %s", path, strerror(errno));
        return -1;
    }
    char *dir = hk_dirname(path);
    char *save = NULL;
    char **cols = NULL;
    size_t ncols = 0;
    hk_batch_job *bodies = NULL;
    size_t n = 0, cap = 0;
    int line_no = 0, rc = 0;
    for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        line_no++;
        size_t len = strlen(line);
        if (len && line[len - 1] == '\r')
            line[--len] = 0;
        if (!len || line[0] == '#')
            continue;
        char *fields[64];
        size_t nf = 0;
        for (char *p = line;;) {
            if (nf == 64)
                break;
            fields[nf++] = p;
            char *tab = strchr(p, '\t');
            if (!tab)
                break;
            *tab = 0;
            p = tab + 1;
        }
        if (!cols) {
            cols = hk_xcalloc(nf, sizeof *cols);
            ncols = nf;
            int has_id = 0;
            for (size_t i = 0; i < nf; i++) {
                cols[i] = hk_strdup(fields[i]);
                if (!strcmp(fields[i], "id"))
                    has_id = 1;
                else if (!strchr(fields[i], '.') && !has_input(pl, fields[i])) {
                    *err = hk_sprintf("%s:%d: column '%s' is not an input of the pipeline '%s' "
                                      "(or a STAGE.OPTION override)",
                                      path, line_no, fields[i], pl->path);
                    rc = -1;
                    goto done;
                }
            }
            if (!has_id) {
                *err = hk_sprintf("%s:%d: the header needs an 'id' column (id<TAB>mesh<TAB>...)",
                                  path, line_no);
                rc = -1;
                goto done;
            }
            continue;
        }
        if (nf != ncols) {
            *err = hk_sprintf("%s:%d: expected %zu tab-separated columns, found %zu", path,
                              line_no, ncols, nf);
            rc = -1;
            goto done;
        }
        hk_grow(&bodies, &cap, n, sizeof *bodies);
        hk_batch_job *b = &bodies[n++];
        b->inputs = hk_xcalloc(ncols, sizeof *b->inputs);
        b->sets = hk_xcalloc(ncols, sizeof *b->sets);
        for (size_t i = 0; i < ncols; i++) {
            if (!strcmp(cols[i], "id")) {
                b->id = hk_strdup(fields[i]);
            } else if (strchr(cols[i], '.')) {
                /* A STAGE.OPTION column: a per-body option, e.g. synth.body.seed. */
                if (*fields[i]) {
                    b->sets[b->set_count].key = hk_strdup(cols[i]);
                    b->sets[b->set_count].value = hk_strdup(fields[i]);
                    b->set_count++;
                }
            } else if (*fields[i]) {
                b->inputs[b->input_count].key = hk_strdup(cols[i]);
                b->inputs[b->input_count].value = hk_path_join(dir, fields[i]);
                b->input_count++;
            }
        }
        if (!b->id || !valid_id(b->id)) {
            *err = hk_sprintf("%s:%d: body id '%s' must be letters, digits, '_', '-' or '.', "
                              "not starting with '.'",
                              path, line_no, b->id ? b->id : "");
            rc = -1;
            goto done;
        }
        for (size_t i = 0; i + 1 < n; i++)
            if (!strcmp(bodies[i].id, b->id)) {
                *err = hk_sprintf("%s:%d: body id '%s' is listed twice", path, line_no, b->id);
                rc = -1;
                goto done;
            }
    }
    if (!cols) {
        *err = hk_sprintf("%s: the manifest is empty; expected a header line", path);
        rc = -1;
    }
done:
    for (size_t i = 0; i < ncols; i++)
        free(cols[i]);
    free(cols);
    free(dir);
    free(text);
    if (rc) {
        hk_batch_jobs_free(bodies, n);
        bodies = NULL;
        n = 0;
    }
    *out = bodies;
    *count = n;
    return rc;
}

static char *strip_ext(const char *base)
{
    static const char *const exts[] = {".ply.gz", ".obj.gz", ".ply", ".obj", ".PLY", ".OBJ"};
    size_t len = strlen(base);
    for (size_t i = 0; i < sizeof exts / sizeof exts[0]; i++) {
        size_t el = strlen(exts[i]);
        if (len > el && !strcmp(base + len - el, exts[i]))
            return hk_strndup(base, len - el);
    }
    const char *dot = strrchr(base, '.');
    return dot && dot != base ? hk_strndup(base, (size_t)(dot - base)) : hk_strdup(base);
}

/* A glob over mesh files; landmarks pair by stem (csr0001a.ply.gz + csr0001a.lnd). */
static int read_glob(const char *pattern, const hk_pipeline *pl, hk_batch_job **out, size_t *count,
                     char **err)
{
    glob_t g;
    int grc = glob(pattern, 0, NULL, &g);
    if (grc == GLOB_NOMATCH || (grc == 0 && g.gl_pathc == 0)) {
        *err = hk_sprintf("--glob '%s' matches no file", pattern);
        globfree(&g);
        return -1;
    }
    if (grc != 0) {
        *err = hk_sprintf("--glob '%s': cannot read the folders", pattern);
        return -1;
    }
    if (!has_input(pl, "mesh")) {
        *err = hk_sprintf("--glob needs a pipeline with a 'mesh' input; '%s' has none", pl->path);
        globfree(&g);
        return -1;
    }
    size_t n = g.gl_pathc;
    hk_batch_job *bodies = hk_xcalloc(n, sizeof *bodies);
    char **stems = hk_xcalloc(n, sizeof *stems);
    for (size_t i = 0; i < n; i++) {
        const char *path = g.gl_pathv[i];
        const char *base = strrchr(path, '/');
        base = base ? base + 1 : path;
        stems[i] = strip_ext(base);
    }
    for (size_t i = 0; i < n; i++) {
        const char *path = g.gl_pathv[i];
        int clash = 0;
        for (size_t k = 0; k < n; k++)
            clash |= k != i && !strcmp(stems[k], stems[i]);
        char *dir = hk_dirname(path);
        /* Same stem everywhere (bodies/<name>/scan.ply): the folder names the body. */
        if (clash) {
            const char *dbase = strrchr(dir, '/');
            bodies[i].id = hk_strdup(dbase ? dbase + 1 : dir);
        } else {
            bodies[i].id = hk_strdup(stems[i]);
        }
        bodies[i].inputs = hk_xcalloc(2, sizeof *bodies[i].inputs);
        bodies[i].inputs[0].key = hk_strdup("mesh");
        bodies[i].inputs[0].value = hk_strdup(path);
        bodies[i].input_count = 1;
        if (has_input(pl, "landmarks")) {
            static const char *const lext[] = {".lnd", ".LND", ".tsv", ".csv"};
            for (size_t e = 0; e < 4; e++) {
                char *lp = hk_sprintf("%s/%s%s", dir, stems[i], lext[e]);
                struct stat st;
                if (stat(lp, &st) == 0) {
                    bodies[i].inputs[1].key = hk_strdup("landmarks");
                    bodies[i].inputs[1].value = lp;
                    bodies[i].input_count = 2;
                    break;
                }
                free(lp);
            }
        }
        free(dir);
    }
    int rc = 0;
    for (size_t i = 0; i < n && !rc; i++) {
        if (!valid_id(bodies[i].id)) {
            *err = hk_sprintf("%s: body id '%s' (from the file name) is not usable as a folder "
                              "name",
                              g.gl_pathv[i], bodies[i].id);
            rc = -1;
        }
        for (size_t k = 0; k < i && !rc; k++)
            if (!strcmp(bodies[k].id, bodies[i].id)) {
                *err = hk_sprintf("--glob: '%s' and '%s' both give the body id '%s'; use a "
                                  "manifest",
                                  g.gl_pathv[k], g.gl_pathv[i], bodies[i].id);
                rc = -1;
            }
    }
    for (size_t i = 0; i < n; i++)
        free(stems[i]);
    free(stems);
    globfree(&g);
    if (rc) {
        hk_batch_jobs_free(bodies, n);
        bodies = NULL;
        n = 0;
    }
    *out = bodies;
    *count = n;
    return rc;
}

int hk_batch_read_bodies(const char *manifest, const char *glob_pattern, const hk_pipeline *pl,
                         hk_batch_job **out, size_t *count, char **err)
{
    return manifest ? read_manifest(manifest, pl, out, count, err)
                    : read_glob(glob_pattern, pl, out, count, err);
}
