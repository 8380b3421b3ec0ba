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
    const char *data; /* experiments: --data DIR, the folder ${data} stands for */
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

/* One worker run: a body under a pipeline. Experiments make one per variant and body. */
typedef struct hk_batch_job {
    char *id;       /* also the output folder below OUTDIR; may hold one '/' (variant/body) */
    char *pipeline; /* pipeline file */
    hk_kv *inputs;  /* -i NAME=PATH */
    size_t input_count;
    hk_kv *sets; /* --set STAGE.OPTION=VALUE */
    size_t set_count;
    char *versions; /* stage ids and versions of the pipeline, part of the resume key */
} hk_batch_job;

/* Runs the batch; returns 0 when every body of the shard is ok, 1 otherwise, 2 on usage. */
int hk_batch_run(const hk_batch_opts *o);
/* Runs jobs (this shard's share of them) and writes the summary; rows_out (optional) receives
 * one row per job in job order (free with hk_batch_rows_free). Returns as hk_batch_run. */
int hk_batch_run_jobs(const hk_batch_opts *o, hk_batch_job *jobs, size_t n,
                      hk_batch_row **rows_out);
void hk_batch_rows_free(hk_batch_row *rows, size_t n);
void hk_batch_row_free(hk_batch_row *r); /* its fields; zeroes it */
void hk_batch_jobs_free(hk_batch_job *jobs, size_t n);
/* "id version id version ..." of a pipeline's stages, as the registry has them. */
char *hk_batch_stage_versions(const hk_pipeline *pl, const hk_registry *reg);
/* Reads a manifest or glob into jobs (pipeline and sets left empty). */
int hk_batch_read_bodies(const char *manifest, const char *glob, const hk_pipeline *pl,
                         hk_batch_job **out, size_t *count, char **err);
/* Writes <dir>/<stem>.csv and .json. */
int hk_batch_write_summary(const char *dir, const char *stem, const hk_batch_row *rows, size_t n,
                           const char *const *all_ids, size_t all_count, const char *pipeline,
                           int shard_i, int shard_n, int complete);
/* Writes OUTDIR/slurm/batch.sbatch, a job array of `shards` tasks that each run this batch with
 * --shard I/shards --resume; with submit, hands it to sbatch. Prints the script's path. */
int hk_batch_write_slurm(const hk_batch_opts *o, int shards, int submit);
/* hanimkit report: merges the summaries in dirs; writes the merge into out_dir when given. */
int hk_batch_report(const char *const *dirs, size_t ndirs, const char *out_dir);
/* Its per-metric summary over the ok rows (median, min, max, bodies without a value), from each
 * body's own record in dirs; printed, and written to out_dir/metrics.csv when out_dir is set
 * (hk_report_metrics.c). 0, or 1 when the file cannot be written. */
int hk_report_metrics(const char *const *dirs, size_t ndirs, const hk_batch_row *rows, size_t n,
                      const char *out_dir);
/* The record a finished body left in OUTDIR/<id>/.hanimkit (done.json, and report.json saying
 * ok with every output present): fills row as the batch would and returns 0, or -1 when the
 * body has no complete record. */
int hk_batch_body_record(const char *outdir, const char *id, hk_batch_row *row);

#endif
