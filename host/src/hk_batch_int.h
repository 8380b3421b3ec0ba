/* hk_batch_int.h - what the batch's files share: a body's run state, its per-body files and
 * its worker (hk_batch_worker.c), rows (hk_batch_summary.c). Not for use outside hk_batch*.c. */
#ifndef HK_BATCH_INT_H
#define HK_BATCH_INT_H

#include <sys/resource.h>
#include <sys/types.h>

#include "hk_batch.h"
#include "hk_jsonp.h"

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

void hk_batch_row_add(hk_batch_row *r, const char *name, double v);

/* OUTDIR/<id> and OUTDIR/<id>/.hanimkit/NAME */
char *hk_batch_body_dir(const hk_batch_opts *o, const body *b);
char *hk_batch_meta_path(const hk_batch_opts *o, const body *b, const char *name);
/* 1 when the body's done.json says it is complete with the same key (resume). */
int hk_batch_load_done(body *b, const hk_batch_opts *o);
void hk_batch_write_done(body *b, const hk_batch_opts *o);
/* Starts the body's worker process (`hanimkit run`); returns its pid or -1. */
pid_t hk_batch_spawn(const hk_batch_opts *o, body *b);
/* Fills b->row from the worker's wait status, stderr and report. */
void hk_batch_finish(const hk_batch_opts *o, body *b, int st, const struct rusage *ru, double now);

#endif
