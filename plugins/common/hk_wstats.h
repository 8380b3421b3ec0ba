/* The metrics every weighting stage reports, computed from the weights it stored:
 * influences per vertex (mean, max, share of vertices with more than 4), vertices weighted by a
 * fallback, vertices left with no weight, and the time of the solve. */
#ifndef HK_WSTATS_H
#define HK_WSTATS_H

#include <hanimkit/hanimkit.h>

#include <stdint.h>

typedef struct hkp_wstats {
    double influences_mean;
    uint32_t influences_max;
    double influences_over4_share; /* fraction of vertices with > 4 joints */
    uint32_t unweighted;           /* vertices with no entry or a zero sum */
} hkp_wstats;

/* Returns 0, or -2 on no memory. */
int hkp_wstats_compute(const hk_weights *w, hkp_wstats *out);

/* Reports influences_mean, influences_max, influences_over4_share, unweighted_vertices,
 * fallback_vertices and solve_s for the weights w (as stored in the body). Returns 0, or -2 on
 * no memory (nothing reported). */
int hkp_wstats_report(hk_ctx *ctx, const hk_host *host, const hk_weights *w,
                     uint32_t fallback_vertices, double solve_s);

/* Which vertices a weighting stage weighted by a fallback, carried to later stages
 * (render.preview colour: fallback) as the body metadata HKP_WFALLBACK_KEY: "V;a-b,c,..." with
 * V the vertex count and the vertex index ranges. Stages without a fallback store "V;". */
#define HKP_WFALLBACK_KEY "weights.fallback"
/* malloc'd text for mask (V bytes, non-zero = fallback), or NULL on no memory. */
char *hkp_wfallback_encode(const uint8_t *mask, uint32_t V);
/* Sets mask (V bytes) from the text; returns the number of fallback vertices, or -1 when the
 * text is malformed or was written for another vertex count. */
long hkp_wfallback_decode(const char *text, uint32_t V, uint8_t *mask);
/* Stores the mask (NULL: no fallback) as the metadata; 0, or -2 on no memory. */
int hkp_wfallback_store(hk_ctx *ctx, const hk_host *host, const uint8_t *mask, uint32_t V);

/* A monotonic clock in seconds, for solve_s; and the process's CPU time in seconds (on a shared
 * machine the CPU time of a stage says more about its speed than the wall time). */
double hkp_wstats_now(void);
double hkp_wstats_cpu_now(void);

#endif
