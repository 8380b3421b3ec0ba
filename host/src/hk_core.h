/* hk_core.h - the host's internals: plugin registry, pipelines, runs. Not part of the SDK. */
#ifndef HK_CORE_H
#define HK_CORE_H

#include <stdarg.h>
#include <stdio.h>

#include "hanimkit/hanimkit.h"

/* ---- small utilities (hk_util.c) ---------------------------------------------------------- */

typedef struct hk_strbuf {
    char *s;
    size_t len, cap;
} hk_strbuf;

void hk_sb_add(hk_strbuf *b, const char *s);
void hk_sb_addn(hk_strbuf *b, const char *s, size_t n);
void hk_sb_printf(hk_strbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void hk_sb_free(hk_strbuf *b);
/* Appends s (NULL: nothing) with &, <, >, " and ' escaped, for XML and HTML text and
 * attributes (&#39;, which XML 1.0 and HTML both read, unlike HTML 4's missing &apos;). */
void hk_sb_add_html(hk_strbuf *b, const char *s);
/* FNV-1a over n bytes, continuing from h (start from HK_FNV1A_BASIS) */
#define HK_FNV1A_BASIS 1469598103934665603ull
uint64_t hk_fnv1a(uint64_t h, const void *data, size_t n);
/* The whole file as a NUL-terminated string (malloc'd), or NULL when it cannot be opened or
 * read (errno says why; EIO for a read error). */
char *hk_read_text(const char *path);
/* The same, with its length in *len: for files that may hold NUL bytes. */
char *hk_read_bytes(const char *path, size_t *len);

char *hk_strdup(const char *s);
char *hk_strndup(const char *s, size_t n);
char *hk_sprintf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void *hk_xmalloc(size_t n);   /* aborts on out-of-memory: host bookkeeping only */
void *hk_xcalloc(size_t n, size_t size);
void *hk_xrealloc(void *p, size_t n);
/* Grows *arr (of element size) so that index `need` fits; *cap in elements. */
void hk_grow(void *arr, size_t *cap, size_t need, size_t size);

/* The candidate closest to `word` by edit distance, or NULL when none is close. */
const char *hk_suggest(const char *word, const char *const *candidates, size_t n);
int hk_mkdirs(const char *path); /* mkdir -p; 0 on success */
char *hk_dirname(const char *path);
int hk_path_is_absolute(const char *p);
char *hk_path_join(const char *dir, const char *rel); /* rel if absolute */
double hk_now(void);          /* monotonic seconds */
long hk_peak_rss_kb(void);

/* ---- diagnostics ---------------------------------------------------------------------------- */

extern int hk_log_verbosity; /* HK_LOG_* of the most verbose level shown */
void hk_diag(hk_log_level level, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void hk_vdiag(hk_log_level level, const char *prefix, const char *fmt, va_list ap)
    __attribute__((format(printf, 3, 0)));

/* ---- JSON writer (hk_json.c) ------------------------------------------------------------- */

typedef struct hk_json {
    hk_strbuf out;
    int depth;
    int first[64];
    int after_key;
    int pretty;
} hk_json;

void hk_json_begin_object(hk_json *j);
void hk_json_end_object(hk_json *j);
void hk_json_begin_array(hk_json *j);
void hk_json_end_array(hk_json *j);
void hk_json_key(hk_json *j, const char *key);
void hk_json_string(hk_json *j, const char *s); /* NULL writes null */
void hk_json_number(hk_json *j, double v);      /* non-finite writes null */
void hk_json_int(hk_json *j, long long v);
void hk_json_bool(hk_json *j, int v);
void hk_json_null(hk_json *j);
/* A key and its value in one call: how run reports, batch summaries and `plugins --json`
 * write their records. */
void hk_json_kv_string(hk_json *j, const char *key, const char *s);
void hk_json_kv_number(hk_json *j, const char *key, double v);
void hk_json_kv_int(hk_json *j, const char *key, long long v);
void hk_json_kv_bool(hk_json *j, const char *key, int v);

/* ---- plugin registry (hk_registry.c) ------------------------------------------------------- */

typedef struct hk_plugin_lib {
    char *path;
    void *handle;
    const hk_plugin_entry *entry; /* &entry_copy */
    /* The plugin's entry, stages and options in this host's layout (fields the plugin's minor
     * lacks are zero); everything in the host reads these, never the plugin's own structs. */
    hk_plugin_entry entry_copy;
    hk_stage *stage_copies;
    hk_option_spec *option_copies;
    hk_metric_spec *metric_copies; /* 1.2 */
} hk_plugin_lib;

typedef struct hk_stage_ref {
    const hk_stage *stage;
    const hk_plugin_lib *lib;
} hk_stage_ref;

typedef struct hk_registry {
    hk_plugin_lib **libs;
    size_t lib_count, lib_cap;
    hk_stage_ref *stages;
    size_t stage_count, stage_cap;
    size_t refused; /* plugins that were found but not loaded */
} hk_registry;

void hk_registry_init(hk_registry *r);
void hk_registry_free(hk_registry *r);
/* Checks and loads one shared object. Returns 0, or -1 with a message naming the file in *why
 * (malloc'd). */
int hk_registry_load(hk_registry *r, const char *path, char **why);
/* Loads every *.so in dir, in name order; refusals are reported as warnings and counted. */
void hk_registry_load_dir(hk_registry *r, const char *dir);
/* The standard search: extra dirs (colon-separated lists), HANIMKIT_PLUGIN_PATH, the build tree,
 * the install dirs. */
void hk_registry_discover(hk_registry *r, const char *const *extra, size_t extra_count,
                          const char *argv0);
const hk_stage_ref *hk_registry_find(const hk_registry *r, const char *id);
const char *hk_registry_suggest(const hk_registry *r, const char *id);
/* The reader stage whose longest extension matches the file name and that provides all of
 * `provides` (hk_slot bits, 0 for any), or NULL. */
const hk_stage_ref *hk_registry_find_reader(const hk_registry *r, const char *file,
                                            uint32_t provides);
/* Checks an entry's version and struct sizes against this host's ABI; returns NULL (and the
 * plugin's minor in *minor when minor is not NULL) or a malloc'd message. */
char *hk_check_entry(const hk_plugin_entry *e, uint32_t *minor);

const char *hk_slot_names(uint32_t slots, char *buf, size_t n);

/* ---- pipelines (hk_pipeline.c) ------------------------------------------------------------- */

typedef struct hk_pl_option {
    char *name;
    char *value;
    int line, col; /* 1-based position of the value */
} hk_pl_option;

typedef struct hk_pl_stage {
    char *id;
    char *label; /* defaults to id */
    char *cond_if, *cond_unless; /* input names, or NULL */
    hk_pl_option *options;
    size_t option_count;
    int line, col;
} hk_pl_stage;

typedef struct hk_pl_io {
    char *name;
    char *value; /* inputs: default path (resolved against the pipeline dir) or NULL; outputs:
                    path relative to OUTDIR */
    char *help;
    int required;
    int line, col;
} hk_pl_io;

typedef struct hk_pipeline {
    char *path;
    char *dir;
    char *name;
    char *description;
    hk_pl_io *inputs;
    size_t input_count;
    hk_pl_io *outputs;
    size_t output_count;
    hk_pl_stage *stages;
    size_t stage_count;
} hk_pipeline;

/* Parses a pipeline file. On error returns -1 and sets *err to "file:line:col: message". */
int hk_pipeline_load(const char *path, hk_pipeline *pl, char **err);
int hk_pipeline_parse_string(const char *text, const char *name, hk_pipeline *pl, char **err);
void hk_pipeline_free(hk_pipeline *pl);

/* ---- plans: a pipeline resolved against the registry and the command line (hk_plan.c) ------- */

typedef struct hk_kv {
    char *key;
    char *value;
} hk_kv;

typedef struct hk_plan_option {
    const hk_option_spec *spec;
    char *value;       /* resolved text */
    int is_set;        /* given by the pipeline or --set */
    int64_t i;
    double d;
} hk_plan_option;

typedef struct hk_plan_stage {
    const hk_pl_stage *src;
    const hk_stage_ref *ref;
    int active;
    hk_plan_option *options; /* one per spec entry, in spec order */
} hk_plan_stage;

typedef struct hk_plan {
    const hk_pipeline *pl;
    const hk_registry *reg; /* the registry it was built against, for services that run stages */
    char *outdir;
    hk_kv *inputs; /* resolved inputs (given or defaulted), in pipeline order; value NULL if absent */
    size_t input_count;
    hk_plan_stage *stages;
    size_t stage_count;
} hk_plan;

typedef struct hk_plan_request {
    const hk_kv *inputs; /* -i NAME=PATH */
    size_t input_count;
    const hk_kv *sets; /* --set STAGE.OPTION=VALUE, key "STAGE.OPTION" */
    size_t set_count;
    const char *outdir;
    int check_paths; /* PATH options must exist */
} hk_plan_request;

/* Resolves a pipeline. On error returns 1 and sets *err to one line naming the option or input:
 * a bad --set value, an unknown -i name or a missing input is bad input like a bad value in the
 * file, not a malformed command line. */
int hk_plan_build(hk_plan *plan, const hk_pipeline *pl, const hk_registry *reg,
                  const hk_plan_request *req, char **err);
void hk_plan_free(hk_plan *plan);

/* ---- options (hk_option.c): the registry checks defaults, the planner values ------------- */

/* Parses and checks one option value against its spec; returns NULL or a malloc'd message. */
char *hk_option_check(const hk_option_spec *spec, const char *value, int64_t *i, double *d);
/* A stage's option specs (names, types, choices, no repeats, defaults that pass
 * hk_option_check); NULL or a malloc'd message naming the stage and option. */
char *hk_stage_options_check(const hk_stage *s);
const char *hk_option_type_name(uint32_t type);

/* ---- runs (hk_run.c) ------------------------------------------------------------------------ */

typedef struct hk_metric {
    char *name;
    char *unit;
    double value;
} hk_metric;

typedef struct hk_stage_result {
    char *label;
    char *id;
    int ran;
    hk_status status;
    double wall_s, cpu_s;
    long peak_rss_kb;
    hk_metric *metrics;
    size_t metric_count, metric_cap;
} hk_stage_result;

typedef struct hk_run_result {
    int ok;
    char *error; /* first error, "stage 'x': message" */
    double wall_s;
    long peak_rss_kb;
    hk_stage_result *stages;
    size_t stage_count;
    char **outputs; /* final paths written, in order */
    size_t output_count;
} hk_run_result;

/* Runs a plan. body (may be NULL) receives the final data when keep_body, for `info`. */
typedef struct hk_run_options {
    int keep_body;
    /* Called with the final body and metadata on success. */
    void (*inspect)(const hk_body *body, const hk_kv *meta, size_t meta_count, void *user);
    void *user;
    /* > 0: after this many seconds the run is cancelled; a stage still running
     * HK_TIMEOUT_GRACE_S later (one that ignores cancelled()) is ended: the temporaries are
     * removed and the process exits 1. */
    double timeout_s;
} hk_run_options;

#define HK_TIMEOUT_GRACE_S 3.0

/* The label of the stage running now ("" between stages); safe to read in a signal handler. */
const char *hk_running_stage(void);
/* Removes the temporaries (NAME.hk-tmp-PID[-N]) in dir whose process is gone; returns how many. */
size_t hk_remove_dead_temporaries(const char *dir);

int hk_run_plan(const hk_plan *plan, const hk_run_options *opts, hk_run_result *res);
void hk_run_result_free(hk_run_result *res);
/* The run report as JSON (pretty-printed). */
char *hk_run_report_json(const hk_plan *plan, const hk_run_result *res);
/* Writes text to path atomically (temp + rename). 0 on success. */
int hk_write_file_atomic(const char *path, const char *text, size_t len);

/* Validates a body's contents; returns NULL or a malloc'd message. Exposed for tests. */
char *hk_body_check(const hk_body *body);

/* Cancellation (SIGINT/SIGTERM set this). */
void hk_request_cancel(void);
int hk_cancel_requested(void);

#endif
