/* hk_experiment.h - comparative experiments: variants x bodies as one batch, then a table. */
#ifndef HK_EXPERIMENT_H
#define HK_EXPERIMENT_H

#include "hk_batch.h"

/* Runs the experiment file with the batch options (outdir, jobs, timeout, resume, ...; the
 * pipeline, manifest and glob fields are ignored: the experiment names them). Writes
 * OUTDIR/results.csv, results.md, plots/<metric>.svg, variants.tsv and the batch summary. */
int hk_experiment_run(const hk_batch_opts *o, const char *path);

/* Parses an experiment file's text (len bytes) and frees it again: 0, or -1 with a malloc'd
 * message in *err. For the fuzz target (host/fuzz/fuzz_experiment.c). */
int hk_experiment_parse_string(const char *text, size_t len, const char *name, char **err);

#endif
