/* hk_exp.h - what an experiment measured, as the results writers (hk_exp_results.c) and the
 * plots (hk_exp_plot.c) see it. Internal to the host. */
#ifndef HK_EXP_H
#define HK_EXP_H

#include <stddef.h>
#include <stdint.h>

#include "hk_core.h"

typedef struct hk_exp_metric {
    char *name;  /* "role.metric", or "run.wall_s" / "run.peak_rss_kb" for the whole run */
    char *unit;  /* as the stage reported it; "" when unknown */
    int better;  /* +1 higher is better, -1 lower is better, 0 not declared */
    int is_time; /* a time or memory figure: the median over repeats */
} hk_exp_metric;

/* One paired comparison of two variants over the bodies where both were ok. */
typedef struct hk_exp_pair {
    size_t a, b;         /* variant indices; differences are a - b */
    size_t n;            /* bodies with both values */
    double mean, lo, hi; /* mean difference and its bootstrap interval */
    double p;            /* two-sided Wilcoxon signed-rank p-value */
    int exact;           /* p is exact */
    size_t a_better, b_better, ties; /* bodies, by the metric's direction (or a > b, a < b) */
} hk_exp_pair;

typedef struct hk_exp_data {
    const char *name, *description, *pipeline, *outdir;
    size_t nv, nb, nm, repeats;
    char **variants;     /* short names */
    char **variant_desc; /* what each variant changes, "holefill=holefill.volumetric" */
    char **bodies;
    hk_exp_metric *metrics;
    double *value;       /* [(m * nv + v) * nb + b]: the body's value, NaN when missing */
    double *spread;      /* same layout: max - min over repeats (time metrics), else NaN */
    unsigned char *ok;   /* [v * nb + b]: every repeat of the body was ok */
    long baseline;       /* the variant the others are compared with, -1: every pair */
    uint64_t seed;
    size_t resamples;    /* bootstrap resamples */
    double level;        /* confidence level, 0.95 */
} hk_exp_data;

static inline double hk_exp_value(const hk_exp_data *d, size_t m, size_t v, size_t b)
{
    return d->value[(m * d->nv + v) * d->nb + b];
}

/* The comparisons of metric m: against the baseline, or every pair; *count of them. */
hk_exp_pair *hk_exp_pairs(const hk_exp_data *d, size_t m, size_t *count);

/* Writes OUTDIR/results.csv, results.md, results.json, plots/<metric>.svg and .png,
 * plots/<metric>.diff.svg and .png, and report.html. 0, or -1 (reported). */
int hk_exp_write_results(const hk_exp_data *d, int quiet);

/* The strip-and-box plot of metric m (every body per variant) and the paired-difference plot
 * against the baseline (NULL when there is no single baseline), as SVG text. */
char *hk_exp_svg_strip(const hk_exp_data *d, size_t m);
char *hk_exp_svg_diff(const hk_exp_data *d, size_t m, const hk_exp_pair *pairs, size_t np);

/* Renders SVG text to a PNG file through librsvg and cairo (atomically). 0, or -1 with a
 * malloc'd message. */
int hk_exp_svg_to_png(const char *svg, const char *png_path, char **err);

#endif
