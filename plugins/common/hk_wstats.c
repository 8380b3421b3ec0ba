#include "hk_wstats.h"

#include <stdlib.h>
#include <time.h>

double hk_wstats_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double hk_wstats_cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int hk_wstats_compute(const hk_weights *w, hk_wstats *out)
{
    uint32_t V = w->vertex_count;
    uint32_t *n = calloc((size_t)V + 1, sizeof *n);
    double *sum = calloc((size_t)V + 1, sizeof *sum);
    if (!n || !sum) {
        free(n);
        free(sum);
        return -2;
    }
    for (uint32_t k = 0; k < w->entry_count; k++)
        if (w->weight[k] > 0) {
            n[w->vertex_index[k]]++;
            sum[w->vertex_index[k]] += w->weight[k];
        }
    uint64_t total = 0;
    uint32_t mx = 0, over = 0, none = 0;
    for (uint32_t v = 0; v < V; v++) {
        total += n[v];
        mx = n[v] > mx ? n[v] : mx;
        over += n[v] > 4;
        none += !(sum[v] > 0);
    }
    out->influences_mean = V ? (double)total / V : 0;
    out->influences_max = mx;
    out->influences_over4_share = V ? (double)over / V : 0;
    out->unweighted = none;
    free(n);
    free(sum);
    return 0;
}

int hk_wstats_report(hk_ctx *ctx, const hk_host *host, const hk_weights *w,
                     uint32_t fallback_vertices, double solve_s)
{
    hk_wstats s;
    if (hk_wstats_compute(w, &s))
        return -2;
    host->metric(ctx, "influences_mean", s.influences_mean, "joints");
    host->metric(ctx, "influences_max", s.influences_max, "joints");
    host->metric(ctx, "influences_over4_share", s.influences_over4_share, "");
    host->metric(ctx, "unweighted_vertices", s.unweighted, "vertices");
    host->metric(ctx, "fallback_vertices", fallback_vertices, "vertices");
    host->metric(ctx, "solve_s", solve_s, "s");
    return 0;
}
