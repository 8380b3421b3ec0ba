#include "hk_wstats.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double hkp_wstats_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double hkp_wstats_cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int hkp_wstats_compute(const hk_weights *w, hkp_wstats *out)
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

int hkp_wstats_report(hk_ctx *ctx, const hk_host *host, const hk_weights *w,
                     uint32_t fallback_vertices, double solve_s)
{
    hkp_wstats s;
    if (hkp_wstats_compute(w, &s))
        return -2;
    host->metric(ctx, "influences_mean", s.influences_mean, "joints");
    host->metric(ctx, "influences_max", s.influences_max, "joints");
    host->metric(ctx, "influences_over4_share", s.influences_over4_share, "");
    host->metric(ctx, "unweighted_vertices", s.unweighted, "vertices");
    host->metric(ctx, "fallback_vertices", fallback_vertices, "vertices");
    host->metric(ctx, "solve_s", solve_s, "s");
    return 0;
}

char *hkp_wfallback_encode(const uint8_t *mask, uint32_t V)
{
    size_t cap = 32, len = 0;
    char *s = malloc(cap);
    if (!s)
        return NULL;
    len = (size_t)snprintf(s, cap, "%u;", V);
    for (uint32_t v = 0; mask && v < V; v++) {
        if (!mask[v])
            continue;
        uint32_t e = v;
        while (e + 1 < V && mask[e + 1])
            e++;
        if (len + 32 > cap) {
            char *n = realloc(s, cap * 2);
            if (!n) {
                free(s);
                return NULL;
            }
            s = n;
            cap *= 2;
        }
        const char *sep = s[len - 1] == ';' ? "" : ",";
        if (e > v)
            len += (size_t)snprintf(s + len, cap - len, "%s%u-%u", sep, v, e);
        else
            len += (size_t)snprintf(s + len, cap - len, "%s%u", sep, v);
        v = e;
    }
    return s;
}

long hkp_wfallback_decode(const char *text, uint32_t V, uint8_t *mask)
{
    char *end;
    errno = 0;
    unsigned long n = strtoul(text, &end, 10);
    if (end == text || *end != ';' || errno || n != V)
        return -1;
    memset(mask, 0, V);
    long count = 0;
    const char *p = end + 1;
    while (*p) {
        unsigned long a = strtoul(p, &end, 10), b = a;
        if (end == p)
            return -1;
        if (*end == '-') {
            p = end + 1;
            b = strtoul(p, &end, 10);
            if (end == p)
                return -1;
        }
        if (a > b || b >= V)
            return -1;
        for (unsigned long v = a; v <= b; v++) {
            count += !mask[v];
            mask[v] = 1;
        }
        if (*end == ',')
            end++;
        else if (*end)
            return -1;
        p = end;
    }
    return count;
}

int hkp_wfallback_store(hk_ctx *ctx, const hk_host *host, const uint8_t *mask, uint32_t V)
{
    char *s = hkp_wfallback_encode(mask, V);
    if (!s)
        return -2;
    int rc = host->meta_set(ctx, HKP_WFALLBACK_KEY, s) ? -2 : 0;
    free(s);
    return rc;
}
