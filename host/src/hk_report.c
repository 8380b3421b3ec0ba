/* hanimkit report: merge batch summaries (one per shard) and list bodies never completed. */
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_batch.h"
#include "hk_jsonp.h"

typedef struct merged {
    hk_batch_row *rows;
    size_t n, cap;
    char **all;
    size_t nall, all_cap;
    int shard_n;
    unsigned char *shard_seen;
    char *pipeline;
} merged;

static int status_rank(const char *s)
{
    if (!s)
        return 0;
    if (!strcmp(s, "ok"))
        return 4;
    if (!strcmp(s, "failed") || !strcmp(s, "crashed") || !strcmp(s, "timeout"))
        return 3;
    return 1; /* not run, running */
}

static void add_body(merged *m, const hk_jv *b)
{
    const char *id = hk_jv_str(hk_jv_get(b, "id"));
    const char *status = hk_jv_str(hk_jv_get(b, "status"));
    if (!id)
        return;
    size_t i = 0;
    while (i < m->n && strcmp(m->rows[i].id, id))
        i++;
    if (i < m->n && status_rank(m->rows[i].status) >= status_rank(status))
        return; /* keep the better record: ok beats a failure beats not run */
    if (i == m->n) {
        hk_grow(&m->rows, &m->cap, m->n, sizeof *m->rows);
        m->n++;
    } else {
        hk_batch_row_free(&m->rows[i]);
    }
    hk_batch_row *r = &m->rows[i];
    memset(r, 0, sizeof *r);
    r->id = hk_strdup(id);
    r->status = hk_strdup(status ? status : "not run");
    r->reason = hk_strdup(hk_jv_str(hk_jv_get(b, "reason")));
    r->stderr_tail = hk_strdup(hk_jv_str(hk_jv_get(b, "stderr_tail")));
    r->attempts = (int)hk_jv_num(hk_jv_get(b, "attempts"), 0);
    r->wall_s = hk_jv_num(hk_jv_get(b, "wall_s"), NAN);
    r->peak_rss_kb = (long)hk_jv_num(hk_jv_get(b, "peak_rss_kb"), 0);
    const hk_jv *vals = hk_jv_get(b, "values");
    if (vals && vals->type == HK_JV_OBJECT && vals->count) {
        r->names = hk_xcalloc(vals->count, sizeof *r->names);
        r->values = hk_xcalloc(vals->count, sizeof *r->values);
        for (size_t k = 0; k < vals->count; k++) {
            r->names[k] = hk_strdup(vals->keys[k]);
            r->values[k] = hk_jv_num(vals->items[k], NAN);
        }
        r->value_count = vals->count;
    }
}

static int read_summary(merged *m, const char *path)
{
    char *text = hk_read_text(path);
    if (!text)
        return -1;
    char *err = NULL;
    hk_jv *j = hk_jv_parse(text, &err);
    free(text);
    if (!j) {
        hk_diag(HK_LOG_ERROR, "%s: not a summary: %s", path, err);
        free(err);
        return -1;
    }
    int sn = (int)hk_jv_num(hk_jv_get(j, "shard_count"), 1);
    int si = (int)hk_jv_num(hk_jv_get(j, "shard_index"), 0);
    if (sn < 1 || si < 0 || si >= sn) {
        hk_diag(HK_LOG_ERROR, "%s: bad shard %d/%d", path, si, sn);
        hk_jv_free(j);
        return -1;
    }
    if (m->shard_n == 0) {
        m->shard_n = sn;
        m->shard_seen = hk_xcalloc((size_t)sn, 1);
    } else if (m->shard_n != sn) {
        hk_diag(HK_LOG_WARN, "%s: from a %d-shard batch, others are from %d shards", path, sn,
                m->shard_n);
    }
    if (si < m->shard_n && hk_jv_num(hk_jv_get(j, "complete"), 0))
        m->shard_seen[si] = 1;
    if (!m->pipeline)
        m->pipeline = hk_strdup(hk_jv_str(hk_jv_get(j, "pipeline")));
    const hk_jv *all = hk_jv_get(j, "all_ids");
    for (size_t i = 0; all && all->type == HK_JV_ARRAY && i < all->count; i++) {
        const char *id = hk_jv_str(all->items[i]);
        int seen = 0;
        for (size_t q = 0; q < m->nall && !seen && id; q++)
            seen = !strcmp(m->all[q], id);
        if (id && !seen) {
            hk_grow(&m->all, &m->all_cap, m->nall, sizeof *m->all);
            m->all[m->nall++] = hk_strdup(id);
        }
    }
    const hk_jv *bodies = hk_jv_get(j, "bodies");
    for (size_t i = 0; bodies && bodies->type == HK_JV_ARRAY && i < bodies->count; i++)
        add_body(m, bodies->items[i]);
    hk_jv_free(j);
    return 0;
}

static int cmp_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int hk_batch_report(const char *const *dirs, size_t ndirs, const char *out_dir)
{
    merged m = {0};
    size_t files = 0;
    for (size_t d = 0; d < ndirs; d++) {
        DIR *dh = opendir(dirs[d]);
        if (!dh) {
            hk_diag(HK_LOG_ERROR, "%s: cannot open the folder", dirs[d]);
            continue;
        }
        char **names = NULL;
        size_t nn = 0, cap = 0;
        struct dirent *e;
        while ((e = readdir(dh))) {
            size_t len = strlen(e->d_name);
            if (!strncmp(e->d_name, "summary", 7) && len > 5 &&
                !strcmp(e->d_name + len - 5, ".json")) {
                hk_grow(&names, &cap, nn, sizeof *names);
                names[nn++] = hk_strdup(e->d_name);
            }
        }
        closedir(dh);
        if (nn)
            qsort(names, nn, sizeof *names, cmp_name);
        for (size_t i = 0; i < nn; i++) {
            char *p = hk_sprintf("%s/%s", dirs[d], names[i]);
            if (read_summary(&m, p) == 0)
                files++;
            free(p);
            free(names[i]);
        }
        free(names);
    }
    if (!files) {
        hk_diag(HK_LOG_ERROR, "no summary*.json found in the given folders");
        free(m.shard_seen);
        return 1;
    }
    /* A summary is only as new as its last rewrite: a batch killed after a body finished says
     * "running" or "not run" for it. The body's own records (done.json and a report saying ok
     * with its outputs present) are the truth, so they settle every body not known final. */
    size_t rebuilt = 0;
    for (size_t i = 0; i < m.nall; i++) {
        size_t k = 0;
        while (k < m.n && strcmp(m.rows[k].id, m.all[i]))
            k++;
        if (k < m.n && status_rank(m.rows[k].status) >= 3)
            continue;
        for (size_t d = 0; d < ndirs; d++) {
            hk_batch_row row;
            if (hk_batch_body_record(dirs[d], m.all[i], &row) != 0)
                continue;
            if (k == m.n) {
                hk_grow(&m.rows, &m.cap, m.n, sizeof *m.rows);
                m.n++;
            } else {
                hk_batch_row_free(&m.rows[k]);
            }
            m.rows[k] = row;
            rebuilt++;
            break;
        }
    }
    if (rebuilt)
        hk_diag(HK_LOG_INFO, "%zu bodies settled from their own records (done.json and report) "
                "where the summaries were older", rebuilt);
    /* Rows in the order of the body list, then any extra rows. */
    hk_batch_row *rows = hk_xcalloc(m.nall + m.n + 1, sizeof *rows);
    size_t nr = 0;
    for (size_t i = 0; i < m.nall; i++) {
        for (size_t k = 0; k < m.n; k++)
            if (!strcmp(m.rows[k].id, m.all[i]))
                rows[nr++] = m.rows[k];
    }
    size_t counts[4] = {0};
    for (size_t i = 0; i < nr; i++) {
        int r = status_rank(rows[i].status);
        counts[r == 4 ? 0 : r == 3 ? 1 : 2]++;
    }
    size_t never = 0;
    printf("bodies: %zu\n", m.nall);
    for (size_t i = 0; i < m.nall; i++) {
        const hk_batch_row *r = NULL;
        for (size_t k = 0; k < m.n; k++)
            if (!strcmp(m.rows[k].id, m.all[i]))
                r = &m.rows[k];
        if (!r || status_rank(r->status) < 3) {
            if (!never)
                printf("never completed:\n");
            printf("  %s\n", m.all[i]);
            never++;
        }
    }
    for (size_t i = 0; i < nr; i++)
        if (status_rank(rows[i].status) == 3)
            printf("%s: %s: %s\n", rows[i].id, rows[i].status,
                   rows[i].reason ? rows[i].reason : "");
    size_t missing_shards = 0;
    for (int s = 0; s < m.shard_n; s++)
        if (!m.shard_seen[s]) {
            /* every body settled: the shard finished its work even if it died before saying so */
            if (never) {
                printf("shard %d/%d has no completion record\n", s, m.shard_n);
                missing_shards++;
            } else {
                printf("shard %d/%d has no completion record, but every body has its own\n", s,
                       m.shard_n);
            }
        }
    printf("ok %zu, failed %zu, never completed %zu, shards complete %d/%d\n", counts[0],
           counts[1], never, m.shard_n - (int)missing_shards, m.shard_n);
    int rc = never || missing_shards ? 1 : 0;
    if (out_dir) {
        if (hk_mkdirs(out_dir) != 0 ||
            hk_batch_write_summary(out_dir, "summary", rows, nr, (const char *const *)m.all,
                                   m.nall, m.pipeline, 0, 1, !rc) != 0) {
            hk_diag(HK_LOG_ERROR, "cannot write the merged summary into '%s'", out_dir);
            rc = 1;
        }
    }
    if (hk_report_metrics(dirs, ndirs, rows, nr, out_dir) != 0)
        rc = 1;
    free(rows);
    for (size_t k = 0; k < m.n; k++)
        hk_batch_row_free(&m.rows[k]);
    free(m.rows);
    for (size_t i = 0; i < m.nall; i++)
        free(m.all[i]);
    free(m.all);
    free(m.shard_seen);
    free(m.pipeline);
    return rc;
}
