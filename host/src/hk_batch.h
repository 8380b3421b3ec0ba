/* hk_batch.h - batch runs over many bodies, and merging their summaries. */
#ifndef HK_BATCH_H
#define HK_BATCH_H

#include "hk_core.h"

typedef struct hk_batch_opts {
    const char *pipeline;
    const char *manifest; /* or glob */
    const char *glob;
    const char *outdir;
    int jobs;
    double timeout; /* seconds per body attempt, 0 = none */
    int retries;    /* extra attempts for crashed or timed-out bodies */
    int resume;
    int shard_i, shard_n;
    const hk_kv *sets;
    size_t set_count;
    const char *const *plugin_paths;
    size_t plugin_path_count;
    const char *self_exe; /* the hanimkit binary the workers run */
    int tty;              /* draw a progress bar */
    int quiet;
} hk_batch_opts;

/* One body's line in a summary. */
typedef struct hk_batch_row {
    char *id;
    char *status; /* ok, failed, crashed, timeout, not run */
    char *reason;
    char *stderr_tail;
    int attempts;
    double wall_s;
    long peak_rss_kb;
    char **names; /* "<label>.wall_s" and every metric, "<label>.<metric>" */
    double *values;
    size_t value_count;
} hk_batch_row;

/* Runs the batch; returns 0 when every body of the shard is ok, 1 otherwise, 2 on usage. */
int hk_batch_run(const hk_batch_opts *o);
/* Writes <dir>/<stem>.csv and .json. */
int hk_batch_write_summary(const char *dir, const char *stem, const hk_batch_row *rows, size_t n,
                           const char *const *all_ids, size_t all_count, const char *pipeline,
                           int shard_i, int shard_n, int complete);
/* hanimkit report: merges the summaries in dirs; writes the merge into out_dir when given. */
int hk_batch_report(const char *const *dirs, size_t ndirs, const char *out_dir);

#endif
