/* hanimkit report: the per-metric summary across bodies (median, min, max, failures), built
 * from each body's own record (its .hanimkit/report.json), not from the summaries. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_batch.h"
#include "hk_stats.h"

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double value_of(const hk_batch_row *r, const char *name)
{
    for (size_t k = 0; k < r->value_count; k++)
        if (!strcmp(r->names[k], name))
            return r->values[k];
    return NAN;
}

int hk_report_metrics(const char *const *dirs, size_t ndirs, const hk_batch_row *rows, size_t n,
                      const char *out_dir)
{
    /* Each ok body's own record; a body without one (its folder is elsewhere) keeps the
     * summary's values. */
    hk_batch_row *rec = hk_xcalloc(n + 1, sizeof *rec);
    const hk_batch_row **use = hk_xcalloc(n + 1, sizeof *use);
    size_t ok = 0, own = 0;
    for (size_t i = 0; i < n; i++) {
        if (!rows[i].status || strcmp(rows[i].status, "ok"))
            continue;
        ok++;
        use[i] = &rows[i];
        for (size_t d = 0; d < ndirs; d++)
            if (hk_batch_body_record(dirs[d], rows[i].id, &rec[i]) == 0) {
                use[i] = &rec[i];
                own++;
                break;
            }
    }
    char **names = NULL;
    size_t nn = 0, cap = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t k = 0; use[i] && k < use[i]->value_count; k++) {
            size_t q = 0;
            while (q < nn && strcmp(names[q], use[i]->names[k]))
                q++;
            if (q == nn) {
                hk_grow(&names, &cap, nn + 1, sizeof *names);
                names[nn++] = use[i]->names[k];
            }
        }
    hk_strbuf csv = {0};
    hk_sb_add(&csv, "metric,bodies,median,min,max,failures\n");
    if (nn)
        printf("metrics over the %zu ok bodies (%zu from their own report.json; failures: bodies "
               "without a value):\n%-48s %7s %12s %12s %12s %8s\n",
               ok, own, "metric", "bodies", "median", "min", "max", "failures");
    double *v = hk_xcalloc(n + 1, sizeof *v);
    for (size_t q = 0; q < nn; q++) {
        size_t k = 0;
        for (size_t i = 0; i < n; i++) {
            double x = use[i] ? value_of(use[i], names[q]) : NAN;
            if (isfinite(x))
                v[k++] = x;
        }
        qsort(v, k, sizeof *v, cmp_double);
        double med = k ? hk_quantile_sorted(v, k, 0.5) : NAN;
        double lo = k ? v[0] : NAN, hi = k ? v[k - 1] : NAN;
        printf("%-48s %7zu %12.6g %12.6g %12.6g %8zu\n", names[q], k, med, lo, hi, n - k);
        hk_sb_printf(&csv, "%s,%zu,%.9g,%.9g,%.9g,%zu\n", names[q], k, med, lo, hi, n - k);
    }
    free(v);
    int rc = 0;
    if (out_dir) {
        char *p = hk_sprintf("%s/metrics.csv", out_dir);
        if (hk_write_file_atomic(p, csv.s ? csv.s : "", csv.len) != 0) {
            hk_diag(HK_LOG_ERROR, "cannot write '%s'", p);
            rc = 1;
        }
        free(p);
    }
    hk_sb_free(&csv);
    free(names);
    for (size_t i = 0; i < n; i++)
        if (rec[i].id)
            hk_batch_row_free(&rec[i]);
    free(rec);
    free(use);
    return rc;
}
