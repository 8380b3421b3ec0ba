/* hanimkit batch: summary rows and the summary files (CSV and JSON) of a batch or a merge. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_batch_int.h"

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

void hk_batch_row_add(hk_batch_row *r, const char *name, double v)
{
    r->names = hk_xrealloc(r->names, (r->value_count + 1) * sizeof *r->names);
    r->values = hk_xrealloc(r->values, (r->value_count + 1) * sizeof *r->values);
    r->names[r->value_count] = hk_strdup(name);
    r->values[r->value_count] = v;
    r->value_count++;
}

void hk_batch_rows_free(hk_batch_row *rows, size_t n)
{
    for (size_t i = 0; i < n; i++)
        hk_batch_row_free(&rows[i]);
    free(rows);
}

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
    hk_json_kv_string(&j, "hanimkit", HANIMKIT_VERSION);
    hk_json_kv_string(&j, "pipeline", pipeline);
    hk_json_kv_int(&j, "shard_index", shard_i);
    hk_json_kv_int(&j, "shard_count", shard_n);
    hk_json_kv_bool(&j, "complete", complete);
    const char *names[] = {"ok", "failed", "crashed", "timeout", "not run"};
    hk_json_key(&j, "counts");
    hk_json_begin_object(&j);
    for (int s = 0; s < 5; s++) {
        long cnt = 0;
        for (size_t i = 0; i < n; i++)
            cnt += rows[i].status && !strcmp(rows[i].status, names[s]);
        hk_json_kv_int(&j, names[s], cnt);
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
        hk_json_kv_string(&j, "id", r->id);
        hk_json_kv_string(&j, "status", r->status);
        hk_json_kv_string(&j, "reason", r->reason);
        hk_json_kv_int(&j, "attempts", r->attempts);
        hk_json_kv_number(&j, "wall_s", r->wall_s);
        hk_json_kv_int(&j, "peak_rss_kb", r->peak_rss_kb);
        hk_json_kv_string(&j, "stderr_tail", r->stderr_tail);
        hk_json_key(&j, "values");
        hk_json_begin_object(&j);
        for (size_t k = 0; k < r->value_count; k++) {
            hk_json_kv_number(&j, r->names[k], r->values[k]);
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
