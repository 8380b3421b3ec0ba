/* hanimkit batch: one body's worker process and the files it leaves in OUTDIR/<id>/.hanimkit. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hk_batch_int.h"

char *hk_batch_body_dir(const hk_batch_opts *o, const body *b)
{
    return hk_sprintf("%s/%s", o->outdir, b->job.id);
}

char *hk_batch_meta_path(const hk_batch_opts *o, const body *b, const char *name)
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
            hk_batch_row_add(r, n, hk_jv_num(wall, NAN));
            free(n);
        }
        const hk_jv *cpu = hk_jv_get(s, "cpu_s");
        if (label && cpu) {
            char *n = hk_sprintf("%s.cpu_s", label);
            hk_batch_row_add(r, n, hk_jv_num(cpu, NAN));
            free(n);
        }
        const hk_jv *m = hk_jv_get(s, "metrics");
        for (size_t k = 0; m && m->type == HK_JV_OBJECT && k < m->count; k++)
            hk_batch_row_add(r, m->keys[k], hk_jv_num(hk_jv_get(m->items[k], "value"), NAN));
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
    char *rp = hk_batch_meta_path(o, b, "report.json");
    add_report(r, rp);
    free(rp);
}

/* Resume: a body is complete when its done record's key matches. */
int hk_batch_load_done(body *b, const hk_batch_opts *o)
{
    char *dp = hk_batch_meta_path(o, b, "done.json");
    char *text = hk_read_text(dp);
    free(dp);
    if (!text)
        return 0;
    hk_jv *j = hk_jv_parse(text, NULL);
    free(text);
    const char *key = hk_jv_str(hk_jv_get(j, "key"));
    int ok = key && !strcmp(key, b->key);
    /* a done record whose outputs have gone since is not complete */
    char *rp = hk_batch_meta_path(o, b, "report.json");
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

void hk_batch_write_done(body *b, const hk_batch_opts *o)
{
    hk_json j = {0};
    j.pretty = 1;
    hk_json_begin_object(&j);
    hk_json_kv_string(&j, "id", b->job.id);
    hk_json_kv_string(&j, "key", b->key);
    hk_json_kv_int(&j, "attempts", b->row.attempts);
    hk_json_kv_number(&j, "wall_s", b->row.wall_s);
    hk_json_kv_int(&j, "peak_rss_kb", b->row.peak_rss_kb);
    hk_json_end_object(&j);
    hk_sb_add(&j.out, "\n");
    char *dp = hk_batch_meta_path(o, b, "done.json");
    if (hk_write_file_atomic(dp, j.out.s, j.out.len) != 0)
        hk_diag(HK_LOG_WARN, "cannot write '%s'", dp);
    free(dp);
    hk_sb_free(&j.out);
}

pid_t hk_batch_spawn(const hk_batch_opts *o, body *b)
{
    char *dir = hk_batch_body_dir(o, b);
    char *hk = hk_sprintf("%s/.hanimkit", dir);
    hk_mkdirs(hk);
    char *log = hk_batch_meta_path(o, b, "stderr.log");
    char *report = hk_batch_meta_path(o, b, "report.json");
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

void hk_batch_finish(const hk_batch_opts *o, body *b, int st, const struct rusage *ru, double now)
{
    hk_batch_row *r = &b->row;
    hk_batch_row_free(r);
    r->id = hk_strdup(b->job.id);
    r->attempts = b->attempts;
    r->wall_s = now - b->started;
    r->peak_rss_kb = ru->ru_maxrss;
    char *log = hk_batch_meta_path(o, b, "stderr.log");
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
        char *rp = hk_batch_meta_path(o, b, "report.json");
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
    char *rp = hk_batch_meta_path(o, b, "report.json");
    add_report(r, rp);
    free(rp);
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
