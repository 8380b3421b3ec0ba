/* hanimkit batch: the scheduler (N workers at a time, retries, timeouts, resume keys) and the
 * batch summary; bodies in hk_batch_manifest.c, workers in hk_batch_worker.c, summary files in
 * hk_batch_summary.c, Slurm in hk_batch_slurm.c. */
#define _DEFAULT_SOURCE 1 /* wait4() */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>

#include "hk_batch_int.h"

/* ---- hashing: what a completed body's outputs depend on ------------------------------------ */

static uint64_t fnv_str(uint64_t h, const char *s)
{
    return hk_fnv1a(h, s, strlen(s) + 1);
}

static int fnv_file(uint64_t *h, const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    unsigned char buf[1 << 16];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, f)) > 0)
        *h = hk_fnv1a(*h, buf, k);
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
    uint64_t h = HK_FNV1A_BASIS;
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
            char *dir = hk_batch_body_dir(o, b);
            char *meta = hk_sprintf("%s/.hanimkit", dir);
            hk_remove_dead_temporaries(dir);
            hk_remove_dead_temporaries(meta);
            free(meta);
            free(dir);
        }
        if (o->resume && hk_batch_load_done(b, o)) {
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
            b->pid = hk_batch_spawn(o, b);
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
                hk_batch_finish(o, b, st, &ru, now);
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
                    hk_batch_write_done(b, o);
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
