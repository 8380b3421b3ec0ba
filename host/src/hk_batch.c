/* hanimkit batch / report: many bodies, one worker process each, resumable and shardable. */
#define _DEFAULT_SOURCE 1 /* wait4() */
#include <errno.h>
#include <fcntl.h>
#include <glob.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "hk_batch.h"
#include "hk_jsonp.h"

/* ---- bodies ------------------------------------------------------------------------------ */

typedef struct body {
    hk_batch_job job;
    /* run state */
    int skip;      /* resumed: already complete */
    int state;     /* 0 pending, 1 running, 2 finished */
    int attempts;
    pid_t pid;
    double started;
    int timed_out;
    char *key;
    hk_batch_row row;
} body;

void hk_batch_row_free(hk_batch_row *r)
{
    free(r->id);
    free(r->status);
    free(r->reason);
    free(r->stderr_tail);
    for (size_t i = 0; i < r->value_count; i++)
        free(r->names[i]);
    free(r->names);
    free(r->values);
    memset(r, 0, sizeof *r);
}

static void row_add(hk_batch_row *r, const char *name, double v)
{
    r->names = hk_xrealloc(r->names, (r->value_count + 1) * sizeof *r->names);
    r->values = hk_xrealloc(r->values, (r->value_count + 1) * sizeof *r->values);
    r->names[r->value_count] = hk_strdup(name);
    r->values[r->value_count] = v;
    r->value_count++;
}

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

void hk_batch_rows_free(hk_batch_row *rows, size_t n)
{
    for (size_t i = 0; i < n; i++)
        hk_batch_row_free(&rows[i]);
    free(rows);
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

/* ---- hashing: what a completed body's outputs depend on ------------------------------------ */

static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

static uint64_t fnv_str(uint64_t h, const char *s)
{
    return fnv(h, s, strlen(s) + 1);
}

static int fnv_file(uint64_t *h, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    unsigned char buf[1 << 16];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, f)) > 0)
        *h = fnv(*h, buf, k);
    fclose(f);
    return 0;
}

char *hk_batch_stage_versions(const hk_pipeline *pl, const hk_registry *reg)
{
    hk_strbuf b = {0};
    hk_sb_add(&b, "");
    for (size_t i = 0; i < pl->stage_count; i++) {
        const hk_stage_ref *r = hk_registry_find(reg, pl->stages[i].id);
        hk_sb_printf(&b, "%s%s %s", i ? " " : "", pl->stages[i].id, r ? r->stage->version : "?");
    }
    return b.s;
}

/* Everything a completed body's outputs depend on: the pipeline file, the stages' versions,
 * the option overrides and the input files' contents. */
static char *body_key(const hk_batch_job *b)
{
    uint64_t h = 1469598103934665603ull;
    h = fnv_str(h, "hanimkit " HANIMKIT_VERSION);
    fnv_file(&h, b->pipeline);
    h = fnv_str(h, b->versions ? b->versions : "");
    for (size_t i = 0; i < b->set_count; i++) {
        h = fnv_str(h, b->sets[i].key);
        h = fnv_str(h, b->sets[i].value);
    }
    for (size_t i = 0; i < b->input_count; i++) {
        h = fnv_str(h, b->inputs[i].key);
        if (fnv_file(&h, b->inputs[i].value) != 0)
            h = fnv_str(h, "(unreadable)");
    }
    return hk_sprintf("%016llx", (unsigned long long)h);
}

/* ---- per-body files ------------------------------------------------------------------------- */

static char *body_dir(const hk_batch_opts *o, const body *b)
{
    return hk_sprintf("%s/%s", o->outdir, b->job.id);
}

static char *meta_path(const hk_batch_opts *o, const body *b, const char *name)
{
    return hk_sprintf("%s/%s/.hanimkit/%s", o->outdir, b->job.id, name);
}

/* The last lines of a worker's stderr, and its last error line as the reason. */
static void read_stderr(const char *path, char **tail, char **reason)
{
    char *text = hk_read_text(path);
    *tail = NULL;
    *reason = NULL;
    if (!text)
        return;
    size_t len = strlen(text);
    size_t start = len > 1500 ? len - 1500 : 0;
    while (start > 0 && start < len && text[start - 1] != '\n')
        start++;
    *tail = hk_strdup(text + start);
    const char *last = NULL;
    for (const char *p = text; (p = strstr(p, "error: ")); p++)
        last = p + 7;
    if (last) {
        const char *nl = strchr(last, '\n');
        *reason = hk_strndup(last, nl ? (size_t)(nl - last) : strlen(last));
    }
    free(text);
}

/* Stage times and metrics from the worker's run report. */
static void add_report(hk_batch_row *r, const char *report_path)
{
    char *text = hk_read_text(report_path);
    if (!text)
        return;
    hk_jv *j = hk_jv_parse(text, NULL);
    free(text);
    const hk_jv *stages = hk_jv_get(j, "stages");
    for (size_t i = 0; stages && stages->type == HK_JV_ARRAY && i < stages->count; i++) {
        const hk_jv *s = stages->items[i];
        const char *label = hk_jv_str(hk_jv_get(s, "label"));
        const hk_jv *wall = hk_jv_get(s, "wall_s");
        if (label && wall) {
            char *n = hk_sprintf("%s.wall_s", label);
            row_add(r, n, hk_jv_num(wall, NAN));
            free(n);
        }
        const hk_jv *m = hk_jv_get(s, "metrics");
        for (size_t k = 0; m && m->type == HK_JV_OBJECT && k < m->count; k++)
            row_add(r, m->keys[k], hk_jv_num(hk_jv_get(m->items[k], "value"), NAN));
    }
    hk_jv_free(j);
}

/* What a worker that exited 0 really did, from its own report: NULL when the report says ok and
 * every output it lists is there, else why not. */
static char *check_worker_report(const char *report_path)
{
    char *text = hk_read_text(report_path);
    if (!text)
        return hk_sprintf("the worker exited 0 but wrote no report ('%s')", report_path);
    hk_jv *j = hk_jv_parse(text, NULL);
    free(text);
    const char *st = hk_jv_str(hk_jv_get(j, "status"));
    char *why = NULL;
    if (!st)
        why = hk_sprintf("the worker exited 0 but its report '%s' has no status", report_path);
    else if (strcmp(st, "ok"))
        why = hk_sprintf("the worker exited 0 but its report says '%s'", st);
    const hk_jv *outs = hk_jv_get(j, "outputs");
    for (size_t i = 0; !why && outs && outs->type == HK_JV_ARRAY && i < outs->count; i++) {
        const char *p = hk_jv_str(outs->items[i]);
        struct stat sb;
        if (p && stat(p, &sb) != 0)
            why = hk_sprintf("the output '%s' listed in the worker's report is missing", p);
    }
    hk_jv_free(j);
    return why;
}

static void fill_row_from_done(body *b, const hk_batch_opts *o, const hk_jv *done)
{
    hk_batch_row *r = &b->row;
    r->id = hk_strdup(b->job.id);
    r->status = hk_strdup("ok");
    r->attempts = (int)hk_jv_num(hk_jv_get(done, "attempts"), 1);
    r->wall_s = hk_jv_num(hk_jv_get(done, "wall_s"), NAN);
    r->peak_rss_kb = (long)hk_jv_num(hk_jv_get(done, "peak_rss_kb"), 0);
    char *rp = meta_path(o, b, "report.json");
    add_report(r, rp);
    free(rp);
}

/* Resume: a body is complete when its done record's key matches. */
static int load_done(body *b, const hk_batch_opts *o)
{
    char *dp = meta_path(o, b, "done.json");
    char *text = hk_read_text(dp);
    free(dp);
    if (!text)
        return 0;
    hk_jv *j = hk_jv_parse(text, NULL);
    free(text);
    const char *key = hk_jv_str(hk_jv_get(j, "key"));
    int ok = key && !strcmp(key, b->key);
    /* a done record whose outputs have gone since is not complete */
    char *rp = meta_path(o, b, "report.json");
    char *why = ok ? check_worker_report(rp) : NULL;
    free(rp);
    if (why) {
        hk_diag(HK_LOG_INFO, "resume: %s runs again: %s", b->job.id, why);
        free(why);
        ok = 0;
    }
    if (ok)
        fill_row_from_done(b, o, j);
    hk_jv_free(j);
    return ok;
}

static void write_done(body *b, const hk_batch_opts *o)
{
    hk_json j = {0};
    j.pretty = 1;
    hk_json_begin_object(&j);
    hk_json_key(&j, "id");
    hk_json_string(&j, b->job.id);
    hk_json_key(&j, "key");
    hk_json_string(&j, b->key);
    hk_json_key(&j, "attempts");
    hk_json_int(&j, b->row.attempts);
    hk_json_key(&j, "wall_s");
    hk_json_number(&j, b->row.wall_s);
    hk_json_key(&j, "peak_rss_kb");
    hk_json_int(&j, b->row.peak_rss_kb);
    hk_json_end_object(&j);
    hk_sb_add(&j.out, "\n");
    char *dp = meta_path(o, b, "done.json");
    if (hk_write_file_atomic(dp, j.out.s, j.out.len) != 0)
        hk_diag(HK_LOG_WARN, "cannot write '%s'", dp);
    free(dp);
    hk_sb_free(&j.out);
}

/* ---- workers -------------------------------------------------------------------------------- */

static pid_t spawn(const hk_batch_opts *o, body *b)
{
    char *dir = body_dir(o, b);
    char *hk = hk_sprintf("%s/.hanimkit", dir);
    hk_mkdirs(hk);
    char *log = meta_path(o, b, "stderr.log");
    char *report = meta_path(o, b, "report.json");
    unlink(report);
    const hk_batch_job *jb = &b->job;
    size_t nargs = 16 + 2 * o->plugin_path_count + 2 * jb->input_count + 2 * jb->set_count;
    char **argv = hk_xcalloc(nargs, sizeof *argv);
    size_t a = 0;
    argv[a++] = (char *)o->self_exe;
    for (size_t i = 0; i < o->plugin_path_count; i++) {
        argv[a++] = "--plugin-path";
        argv[a++] = (char *)o->plugin_paths[i];
    }
    argv[a++] = "run";
    argv[a++] = jb->pipeline;
    argv[a++] = "-q";
    argv[a++] = "-o";
    argv[a++] = dir;
    argv[a++] = "--report";
    argv[a++] = report;
    char **owned = hk_xcalloc(jb->input_count + jb->set_count + 1, sizeof *owned);
    size_t no = 0;
    for (size_t i = 0; i < jb->input_count; i++) {
        argv[a++] = "-i";
        argv[a++] = owned[no++] = hk_sprintf("%s=%s", jb->inputs[i].key, jb->inputs[i].value);
    }
    for (size_t i = 0; i < jb->set_count; i++) {
        argv[a++] = "--set";
        argv[a++] = owned[no++] = hk_sprintf("%s=%s", jb->sets[i].key, jb->sets[i].value);
    }
    argv[a] = NULL;
    char *env_body = hk_sprintf("HANIMKIT_BODY_ID=%s", b->job.id);
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0);
        /* A worker must not outlive a batch killed with SIGKILL. */
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() == 1)
            _exit(127);
        int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        int devnull = open("/dev/null", O_RDONLY);
        if (devnull >= 0)
            dup2(devnull, 0);
        putenv(env_body);
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        execv(o->self_exe, argv);
        fprintf(stderr, "hanimkit: error: cannot start the worker '%s': %s\n", o->self_exe,
                strerror(errno));
        _exit(127);
    }
    if (pid > 0)
        setpgid(pid, pid);
    for (size_t i = 0; i < no; i++)
        free(owned[i]);
    free(owned);
    free(argv);
    free(env_body);
    free(log);
    free(report);
    free(hk);
    free(dir);
    return pid;
}

static const char *signal_name(int sig)
{
    switch (sig) {
    case SIGSEGV: return "SIGSEGV (segmentation fault)";
    case SIGABRT: return "SIGABRT (abort)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGFPE: return "SIGFPE (arithmetic error)";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
    }
}

static void finish(const hk_batch_opts *o, body *b, int st, const struct rusage *ru, double now)
{
    hk_batch_row *r = &b->row;
    hk_batch_row_free(r);
    r->id = hk_strdup(b->job.id);
    r->attempts = b->attempts;
    r->wall_s = now - b->started;
    r->peak_rss_kb = ru->ru_maxrss;
    char *log = meta_path(o, b, "stderr.log");
    char *tail = NULL, *reason = NULL;
    read_stderr(log, &tail, &reason);
    free(log);
    r->stderr_tail = tail;
    if (b->timed_out) {
        r->status = hk_strdup("timeout");
        r->reason = hk_sprintf("still running after %g s; killed", o->timeout);
        free(reason);
    } else if (WIFSIGNALED(st)) {
        r->status = hk_strdup("crashed");
        r->reason = hk_sprintf("the worker died of %s", signal_name(WTERMSIG(st)));
        free(reason);
    } else if (WIFEXITED(st) && WEXITSTATUS(st) == 0) {
        char *rp = meta_path(o, b, "report.json");
        char *why = check_worker_report(rp);
        free(rp);
        r->status = hk_strdup(why ? "failed" : "ok");
        r->reason = why;
        free(reason);
    } else {
        r->status = hk_strdup("failed");
        r->reason = reason ? reason
                           : hk_sprintf("the worker exited with status %d",
                                        WIFEXITED(st) ? WEXITSTATUS(st) : -1);
        /* A run that dies in a sanitizer report or by _exit(127) still counts as failed. */
    }
    char *rp = meta_path(o, b, "report.json");
    add_report(r, rp);
    free(rp);
}

/* ---- summaries ------------------------------------------------------------------------------ */

static int cmp_cstr(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void csv_field(hk_strbuf *s, const char *v)
{
    if (!v)
        return;
    int quote = strpbrk(v, ",\"\n\r") != NULL;
    if (!quote) {
        hk_sb_add(s, v);
        return;
    }
    hk_sb_add(s, "\"");
    for (const char *p = v; *p; p++) {
        if (*p == '"')
            hk_sb_add(s, "\"\"");
        else
            hk_sb_addn(s, p, 1);
    }
    hk_sb_add(s, "\"");
}

int hk_batch_write_summary(const char *dir, const char *stem, const hk_batch_row *rows,
                           size_t n, const char *const *all_ids, size_t all_count,
                           const char *pipeline, int shard_i, int shard_n, int complete)
{
    /* Column set: union of every row's values, in name order so the file is stable. */
    char **cols = NULL;
    size_t nc = 0, cap = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; k < rows[i].value_count; k++) {
            int seen = 0;
            for (size_t c = 0; c < nc && !seen; c++)
                seen = !strcmp(cols[c], rows[i].names[k]);
            if (!seen) {
                hk_grow(&cols, &cap, nc, sizeof *cols);
                cols[nc++] = rows[i].names[k];
            }
        }
    if (nc)
        qsort(cols, nc, sizeof *cols, cmp_cstr);
    hk_strbuf csv = {0};
    hk_sb_add(&csv, "id,status,reason,attempts,wall_s,peak_rss_kb");
    for (size_t c = 0; c < nc; c++) {
        hk_sb_add(&csv, ",");
        csv_field(&csv, cols[c]);
    }
    hk_sb_add(&csv, "\n");
    hk_json j = {0};
    j.pretty = 1;
    hk_json_begin_object(&j);
    hk_json_key(&j, "hanimkit");
    hk_json_string(&j, HANIMKIT_VERSION);
    hk_json_key(&j, "pipeline");
    hk_json_string(&j, pipeline);
    hk_json_key(&j, "shard_index");
    hk_json_int(&j, shard_i);
    hk_json_key(&j, "shard_count");
    hk_json_int(&j, shard_n);
    hk_json_key(&j, "complete");
    hk_json_bool(&j, complete);
    const char *names[] = {"ok", "failed", "crashed", "timeout", "not run"};
    hk_json_key(&j, "counts");
    hk_json_begin_object(&j);
    for (int s = 0; s < 5; s++) {
        long cnt = 0;
        for (size_t i = 0; i < n; i++)
            cnt += rows[i].status && !strcmp(rows[i].status, names[s]);
        hk_json_key(&j, names[s]);
        hk_json_int(&j, cnt);
    }
    hk_json_end_object(&j);
    hk_json_key(&j, "all_ids");
    hk_json_begin_array(&j);
    for (size_t i = 0; i < all_count; i++)
        hk_json_string(&j, all_ids[i]);
    hk_json_end_array(&j);
    hk_json_key(&j, "bodies");
    hk_json_begin_array(&j);
    for (size_t i = 0; i < n; i++) {
        const hk_batch_row *r = &rows[i];
        csv_field(&csv, r->id);
        hk_sb_add(&csv, ",");
        csv_field(&csv, r->status);
        hk_sb_add(&csv, ",");
        csv_field(&csv, r->reason);
        hk_sb_printf(&csv, ",%d,", r->attempts);
        if (isfinite(r->wall_s))
            hk_sb_printf(&csv, "%.3f", r->wall_s);
        hk_sb_printf(&csv, ",%ld", r->peak_rss_kb);
        for (size_t c = 0; c < nc; c++) {
            hk_sb_add(&csv, ",");
            for (size_t k = 0; k < r->value_count; k++)
                if (!strcmp(r->names[k], cols[c]) && isfinite(r->values[k]))
                    hk_sb_printf(&csv, "%.9g", r->values[k]);
        }
        hk_sb_add(&csv, "\n");
        hk_json_begin_object(&j);
        hk_json_key(&j, "id");
        hk_json_string(&j, r->id);
        hk_json_key(&j, "status");
        hk_json_string(&j, r->status);
        hk_json_key(&j, "reason");
        hk_json_string(&j, r->reason);
        hk_json_key(&j, "attempts");
        hk_json_int(&j, r->attempts);
        hk_json_key(&j, "wall_s");
        hk_json_number(&j, r->wall_s);
        hk_json_key(&j, "peak_rss_kb");
        hk_json_int(&j, r->peak_rss_kb);
        hk_json_key(&j, "stderr_tail");
        hk_json_string(&j, r->stderr_tail);
        hk_json_key(&j, "values");
        hk_json_begin_object(&j);
        for (size_t k = 0; k < r->value_count; k++) {
            hk_json_key(&j, r->names[k]);
            hk_json_number(&j, r->values[k]);
        }
        hk_json_end_object(&j);
        hk_json_end_object(&j);
    }
    hk_json_end_array(&j);
    hk_json_end_object(&j);
    hk_sb_add(&j.out, "\n");
    char *pc = hk_sprintf("%s/%s.csv", dir, stem);
    char *pj = hk_sprintf("%s/%s.json", dir, stem);
    int rc = hk_write_file_atomic(pc, csv.s, csv.len) | hk_write_file_atomic(pj, j.out.s, j.out.len);
    free(pc);
    free(pj);
    hk_sb_free(&csv);
    hk_sb_free(&j.out);
    free(cols);
    return rc ? -1 : 0;
}

static char *summary_stem(const hk_batch_opts *o)
{
    if (o->shard_n > 1)
        return hk_sprintf("summary.shard-%d-of-%d", o->shard_i, o->shard_n);
    return hk_strdup("summary");
}

static void write_batch_summary(const hk_batch_opts *o, body *bodies, size_t n,
                                const size_t *mine, size_t nmine, int complete)
{
    hk_batch_row *rows = hk_xcalloc(nmine + 1, sizeof *rows);
    for (size_t i = 0; i < nmine; i++) {
        body *b = &bodies[mine[i]];
        rows[i] = b->row;
        if (!rows[i].status) {
            rows[i].id = b->job.id;
            rows[i].status = (char *)(b->state == 1 ? "running" : "not run");
        }
    }
    const char **ids = hk_xcalloc(n + 1, sizeof *ids);
    for (size_t i = 0; i < n; i++)
        ids[i] = bodies[i].job.id;
    char *stem = summary_stem(o);
    if (hk_mkdirs(o->outdir) != 0 ||
        hk_batch_write_summary(o->outdir, stem, rows, nmine, ids, n, o->pipeline, o->shard_i,
                               o->shard_n, complete) != 0)
        hk_diag(HK_LOG_WARN, "cannot write the summary into '%s'", o->outdir);
    free(stem);
    free(ids);
    free(rows);
}

/* ---- the batch ------------------------------------------------------------------------------ */

static volatile sig_atomic_t batch_stop;

static void on_batch_signal(int sig)
{
    (void)sig;
    batch_stop = 1;
}

static void progress_line(const hk_batch_opts *o, size_t done, size_t failed, size_t running,
                          size_t total, double elapsed, int final)
{
    if (o->quiet)
        return;
    double eta = done ? elapsed / (double)done * (double)(total - done) : NAN;
    char etas[32] = "--";
    if (isfinite(eta))
        snprintf(etas, sizeof etas, "%dm%02ds", (int)eta / 60, (int)eta % 60);
    if (o->tty) {
        int width = 30, fill = total ? (int)((double)width * (double)done / (double)total) : width;
        char bar[64];
        for (int i = 0; i < width; i++)
            bar[i] = i < fill ? '#' : '.';
        bar[width] = 0;
        fprintf(stderr, "\r[%s] %zu/%zu done, %zu failed, %zu running, ETA %s  ", bar, done,
                total, failed, running, etas);
        if (final)
            fputc('\n', stderr);
        fflush(stderr);
    }
}

int hk_batch_read_bodies(const char *manifest, const char *glob_pattern, const hk_pipeline *pl,
                         hk_batch_job **out, size_t *count, char **err)
{
    return manifest ? read_manifest(manifest, pl, out, count, err)
                    : read_glob(glob_pattern, pl, out, count, err);
}

int hk_batch_run(const hk_batch_opts *o)
{
    hk_pipeline pl;
    char *err = NULL;
    if (hk_pipeline_load(o->pipeline, &pl, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        hk_pipeline_free(&pl);
        return 1;
    }
    hk_batch_job *jobs = NULL;
    size_t n = 0;
    if (hk_batch_read_bodies(o->manifest, o->glob, &pl, &jobs, &n, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        hk_pipeline_free(&pl);
        return 1;
    }
    hk_registry reg;
    hk_registry_init(&reg);
    hk_registry_discover(&reg, o->plugin_paths, o->plugin_path_count, o->self_exe);
    char *versions = hk_batch_stage_versions(&pl, &reg);
    int rc = 0;
    for (size_t i = 0; i < n; i++) {
        hk_batch_job *j = &jobs[i];
        j->pipeline = hk_strdup(o->pipeline);
        j->versions = hk_strdup(versions);
        /* The command line's --set first, so a manifest's per-body column wins. */
        hk_kv *sets = hk_xcalloc(o->set_count + j->set_count + 1, sizeof *sets);
        for (size_t k = 0; k < o->set_count; k++) {
            sets[k].key = hk_strdup(o->sets[k].key);
            sets[k].value = hk_strdup(o->sets[k].value);
        }
        if (j->set_count)
            memcpy(sets + o->set_count, j->sets, j->set_count * sizeof *sets);
        free(j->sets);
        j->sets = sets;
        j->set_count += o->set_count;
    }
    free(versions);
    /* Check the pipeline once, with the first body, before any worker starts; a problem of
     * one body's own (a missing file) only fails that body, in its worker. */
    for (size_t i = 0; i < n && i < 1 && rc == 0; i++) {
        hk_plan plan;
        hk_plan_request req = {jobs[i].inputs, jobs[i].input_count, jobs[i].sets,
                               jobs[i].set_count, o->outdir, 0};
        rc = hk_plan_build(&plan, &pl, &reg, &req, &err);
        hk_plan_free(&plan);
        if (rc != 0) {
            hk_diag(HK_LOG_ERROR, "body '%s': %s", jobs[i].id, err);
            free(err);
        }
    }
    hk_registry_free(&reg);
    hk_pipeline_free(&pl);
    if (rc == 0)
        rc = hk_batch_run_jobs(o, jobs, n, NULL);
    hk_batch_jobs_free(jobs, n);
    return rc;
}

int hk_batch_run_jobs(const hk_batch_opts *o, hk_batch_job *jobs, size_t n,
                      hk_batch_row **rows_out)
{
    if (hk_mkdirs(o->outdir) != 0) {
        hk_diag(HK_LOG_ERROR, "cannot create the output folder '%s': %s", o->outdir,
                strerror(errno));
        return 1;
    }
    body *bodies = hk_xcalloc(n + 1, sizeof *bodies);
    for (size_t i = 0; i < n; i++)
        bodies[i].job = jobs[i];
    size_t *mine = hk_xcalloc(n + 1, sizeof *mine);
    size_t nmine = 0;
    for (size_t i = 0; i < n; i++)
        if ((int)(i % (size_t)o->shard_n) == o->shard_i)
            mine[nmine++] = i;
    size_t skipped = 0;
    if (o->resume)
        hk_remove_dead_temporaries(o->outdir);
    for (size_t k = 0; k < nmine; k++) {
        body *b = &bodies[mine[k]];
        b->key = body_key(&b->job);
        if (o->resume) {
            /* temporaries of workers killed with the batch */
            char *dir = body_dir(o, b);
            char *meta = hk_sprintf("%s/.hanimkit", dir);
            hk_remove_dead_temporaries(dir);
            hk_remove_dead_temporaries(meta);
            free(meta);
            free(dir);
        }
        if (o->resume && load_done(b, o)) {
            b->skip = 1;
            b->state = 2;
            skipped++;
        }
    }
    if (skipped)
        hk_diag(HK_LOG_INFO, "resume: %zu of %zu bodies are already complete", skipped, nmine);

    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_batch_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    batch_stop = 0;

    double t0 = hk_now(), last_summary = t0;
    size_t next = 0, running = 0, done = skipped, failed = 0;
    while (!batch_stop) {
        while (running < (size_t)o->jobs && next < nmine) {
            body *b = &bodies[mine[next]];
            if (b->state != 0) {
                next++;
                continue;
            }
            b->attempts++;
            b->timed_out = 0;
            b->started = hk_now();
            b->pid = spawn(o, b);
            if (b->pid < 0) {
                hk_diag(HK_LOG_ERROR, "cannot start a worker: %s", strerror(errno));
                batch_stop = 1;
                break;
            }
            b->state = 1;
            running++;
            next++;
        }
        if (running == 0 && next >= nmine)
            break;
        int st;
        struct rusage ru;
        pid_t pid = wait4(-1, &st, WNOHANG, &ru);
        double now = hk_now();
        if (pid > 0) {
            for (size_t k = 0; k < nmine; k++) {
                body *b = &bodies[mine[k]];
                if (b->state != 1 || b->pid != pid)
                    continue;
                running--;
                finish(o, b, st, &ru, now);
                int transient = !strcmp(b->row.status, "crashed") ||
                                !strcmp(b->row.status, "timeout");
                if (transient && b->attempts <= o->retries) {
                    hk_diag(HK_LOG_WARN, "%s: %s (%s); retrying", b->job.id, b->row.status,
                            b->row.reason);
                    b->state = 0;
                    /* Put it back at the front of the queue. */
                    for (size_t q = 0; q < nmine; q++)
                        if (&bodies[mine[q]] == b && q < next)
                            next = q;
                    break;
                }
                b->state = 2;
                done++;
                if (!strcmp(b->row.status, "ok")) {
                    write_done(b, o);
                } else {
                    failed++;
                    if (!o->tty && !o->quiet)
                        hk_diag(HK_LOG_WARN, "%s: %s: %s", b->job.id, b->row.status,
                                b->row.reason ? b->row.reason : "");
                }
                if (!o->tty && !o->quiet)
                    hk_diag(HK_LOG_INFO, "%zu/%zu %s %s (%.1f s)", done, nmine, b->job.id,
                            b->row.status, b->row.wall_s);
                break;
            }
            continue;
        }
        for (size_t k = 0; o->timeout > 0 && k < nmine; k++) {
            body *b = &bodies[mine[k]];
            if (b->state == 1 && !b->timed_out && now - b->started > o->timeout) {
                b->timed_out = 1;
                kill(-b->pid, SIGKILL);
            }
        }
        if (now - last_summary > 5.0) {
            write_batch_summary(o, bodies, n, mine, nmine, 0);
            last_summary = now;
        }
        progress_line(o, done, failed, running, nmine, now - t0, 0);
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
    }
    if (batch_stop) {
        for (size_t k = 0; k < nmine; k++) {
            body *b = &bodies[mine[k]];
            if (b->state == 1) {
                kill(-b->pid, SIGKILL);
                waitpid(b->pid, NULL, 0);
                b->state = 0;
            }
        }
        hk_diag(HK_LOG_ERROR, "batch interrupted: %zu of %zu bodies finished; run again with "
                              "--resume to complete it",
                done, nmine);
    }
    progress_line(o, done, failed, running, nmine, hk_now() - t0, 1);
    int complete = !batch_stop;
    write_batch_summary(o, bodies, n, mine, nmine, complete);
    size_t ok = 0;
    for (size_t k = 0; k < nmine; k++)
        ok += bodies[mine[k]].row.status && !strcmp(bodies[mine[k]].row.status, "ok");
    if (!o->quiet)
        hk_diag(HK_LOG_INFO, "%zu ok, %zu not ok, of %zu bodies (%.1f s); summary in %s/", ok,
                nmine - ok, nmine, hk_now() - t0, o->outdir);
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
    if (rows_out) {
        hk_batch_row *rows = hk_xcalloc(n + 1, sizeof *rows);
        for (size_t i = 0; i < n; i++) {
            rows[i] = bodies[i].row;
            memset(&bodies[i].row, 0, sizeof bodies[i].row);
        }
        *rows_out = rows;
    }
    int stopped = batch_stop;
    free(mine);
    for (size_t i = 0; i < n; i++) {
        free(bodies[i].key);
        hk_batch_row_free(&bodies[i].row);
    }
    free(bodies);
    return stopped || ok != nmine ? 1 : 0;
}

/* ---- Slurm ---------------------------------------------------------------------------------- */

static void sh_quote(hk_strbuf *b, const char *s)
{
    hk_sb_add(b, "'");
    for (; *s; s++) {
        if (*s == '\'')
            hk_sb_add(b, "'\\''");
        else
            hk_sb_addn(b, s, 1);
    }
    hk_sb_add(b, "'");
}

static char *absolute(const char *p)
{
    char buf[PATH_MAX];
    if (realpath(p, buf))
        return hk_strdup(buf);
    char cwd[PATH_MAX];
    if (!hk_path_is_absolute(p) && getcwd(cwd, sizeof cwd))
        return hk_sprintf("%s/%s", cwd, p);
    return hk_strdup(p);
}

int hk_batch_write_slurm(const hk_batch_opts *o, int shards, int submit)
{
    if (hk_mkdirs(o->outdir) != 0) {
        hk_diag(HK_LOG_ERROR, "cannot create the output folder '%s': %s", o->outdir,
                strerror(errno));
        return 1;
    }
    char *out = absolute(o->outdir);
    char *logdir = hk_sprintf("%s/slurm", out);
    hk_mkdirs(logdir);
    hk_strbuf s = {0};
    hk_sb_add(&s, "#!/bin/sh\n# Written by hanimkit batch --slurm: one array task per shard. Each "
                  "task resumes,\n# so resubmitting after a failure or cancel only runs what is "
                  "missing.\n# Merge the shards with: hanimkit report ");
    sh_quote(&s, out);
    hk_sb_printf(&s, "\n#SBATCH --job-name=hanimkit\n#SBATCH --array=0-%d\n"
                     "#SBATCH --cpus-per-task=%d\n#SBATCH --output=%s/shard-%%a.log\n",
                 shards - 1, o->jobs, logdir);
    hk_sb_add(&s, "set -eu\nexec ");
    char *self = absolute(o->self_exe);
    sh_quote(&s, self);
    free(self);
    for (size_t i = 0; i < o->plugin_path_count; i++) {
        hk_sb_add(&s, " --plugin-path ");
        char *p = absolute(o->plugin_paths[i]);
        sh_quote(&s, p);
        free(p);
    }
    hk_sb_add(&s, " batch ");
    char *pl = absolute(o->pipeline);
    sh_quote(&s, pl);
    free(pl);
    if (o->manifest) {
        hk_sb_add(&s, " --manifest ");
        char *m = absolute(o->manifest);
        sh_quote(&s, m);
        free(m);
    } else {
        hk_sb_add(&s, " --glob ");
        char cwd[PATH_MAX] = ".";
        if (o->glob[0] != '/' && !getcwd(cwd, sizeof cwd))
            snprintf(cwd, sizeof cwd, ".");
        char *g = o->glob[0] == '/' ? hk_strdup(o->glob) : hk_sprintf("%s/%s", cwd, o->glob);
        sh_quote(&s, g);
        free(g);
    }
    hk_sb_add(&s, " -o ");
    sh_quote(&s, out);
    hk_sb_add(&s, " -j \"${SLURM_CPUS_PER_TASK:-1}\" --resume -q");
    if (o->timeout > 0)
        hk_sb_printf(&s, " --timeout %g", o->timeout);
    if (o->retries)
        hk_sb_printf(&s, " --retries %d", o->retries);
    for (size_t i = 0; i < o->set_count; i++) {
        hk_sb_add(&s, " --set ");
        char *kv = hk_sprintf("%s=%s", o->sets[i].key, o->sets[i].value);
        sh_quote(&s, kv);
        free(kv);
    }
    hk_sb_printf(&s, " --shard \"$SLURM_ARRAY_TASK_ID/%d\"\n", shards);
    char *script = hk_sprintf("%s/batch.sbatch", logdir);
    int rc = 0;
    if (hk_write_file_atomic(script, s.s, s.len) != 0) {
        hk_diag(HK_LOG_ERROR, "cannot write '%s'", script);
        rc = 1;
    } else {
        chmod(script, 0755);
        printf("%s\n", script);
        if (submit) {
            hk_strbuf cmd = {0};
            hk_sb_add(&cmd, "sbatch --parsable ");
            sh_quote(&cmd, script);
            fflush(stdout);
            int st = system(cmd.s);
            if (st != 0) {
                hk_diag(HK_LOG_ERROR, "sbatch failed (status %d) for '%s'", st, script);
                rc = 1;
            }
            hk_sb_free(&cmd);
        }
    }
    free(script);
    hk_sb_free(&s);
    free(logdir);
    free(out);
    return rc;
}

int hk_batch_body_record(const char *outdir, const char *id, hk_batch_row *row)
{
    memset(row, 0, sizeof *row);
    char *dp = hk_sprintf("%s/%s/.hanimkit/done.json", outdir, id);
    char *rp = hk_sprintf("%s/%s/.hanimkit/report.json", outdir, id);
    char *done = hk_read_text(dp);
    int rc = -1;
    if (done) {
        hk_jv *j = hk_jv_parse(done, NULL);
        const char *jid = hk_jv_str(hk_jv_get(j, "id"));
        char *why = jid && !strcmp(jid, id) ? check_worker_report(rp) : hk_strdup("bad record");
        if (!why) {
            row->id = hk_strdup(id);
            row->status = hk_strdup("ok");
            row->attempts = (int)hk_jv_num(hk_jv_get(j, "attempts"), 1);
            row->wall_s = hk_jv_num(hk_jv_get(j, "wall_s"), NAN);
            row->peak_rss_kb = (long)hk_jv_num(hk_jv_get(j, "peak_rss_kb"), 0);
            add_report(row, rp);
            rc = 0;
        }
        free(why);
        hk_jv_free(j);
        free(done);
    }
    free(dp);
    free(rp);
    return rc;
}
