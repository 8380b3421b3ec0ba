/* hanimkit-weights-post: weights.smooth and weights.limit, post-processing for the skin weights
 * of any weighting stage. Thin wrappers over hk_wpost.h. */
#include "hk_cancel_host.h"
#include "hk_clock.h"
#include "hk_wpost.h"
#include "hk_wstats.h"

#include <hanimkit/hanimkit_plugin.h>

#include <stdlib.h>
#include <string.h>

/* The body's weights as dense rows (malloc'd), after checking they belong to this mesh. */
static hk_status hkp_wp_load(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                            const char *stage, double **W)
{
    const hk_weights *w = body->weights;
    const hk_mesh *m = body->mesh;
    *W = NULL;
    if (!w || !m || !body->skeleton)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: needs a mesh, a skeleton and weights", stage);
    if (w->vertex_count != m->vertex_count || w->joint_count != body->skeleton->joint_count)
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "%s: the weights are for %u vertices and %u joints, the body has %u and %u",
                stage, w->vertex_count, w->joint_count, m->vertex_count,
                body->skeleton->joint_count);
    size_t n = (size_t)w->vertex_count * w->joint_count;
    *W = malloc((n ? n : 1) * sizeof **W);
    if (!*W)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "%s: out of memory for %u x %u weights", stage,
                w->vertex_count, w->joint_count);
    if (hkp_weights_to_dense(w->joint_count, w->vertex_count, w->joint_offset, w->vertex_index,
                             w->weight, *W)) {
        free(*W);
        *W = NULL;
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: a weight names a vertex past the mesh", stage);
    }
    return HK_OK;
}

/* Stores dense rows as the body's weights and reports the metrics every weighting stage reports
 * (hkp_wstats). Frees W. */
static hk_status hkp_wp_store(hk_ctx *ctx, const hk_host *host, hk_body *body, const char *stage,
                             double *W, double seconds)
{
    uint32_t nj = body->weights->joint_count;
    hk_status st = hkp_weights_store(ctx, host, body, W, nj);
    free(W);
    if (st)
        return st;
    const hk_weights *o = body->weights;
    /* the metrics every weighting stage reports; neither stage has a fallback */
    if (hkp_wstats_report(ctx, host, o, 0, seconds))
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "%s: out of memory", stage);
    return HK_OK;
}

/* ---- weights.limit ----------------------------------------------------------------------- */

static const hk_option_spec hkp_limit_opt[] = {
    HK_OPTION_INT("max_influences", "4", 1, 64, "influences kept per vertex (the largest)"),
    HK_OPTION_DOUBLE("threshold", "0.01", 0, 1,
                     "influences below this share of the vertex's weight are dropped (the "
                     "vertex's largest always stays)"),
    HK_OPTION_ENUM("quantize", "none", "none|8|16",
                   "round each vertex to integers summing to exactly 255 (8) or 65535 (16), "
                   "largest remainder; the weights become those integers / 255 or / 65535"),
};

static hk_status hkp_limit_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    double *W;
    hk_status st = hkp_wp_load(ctx, host, body, "weights.limit", &W);
    if (st)
        return st;
    double t0 = hkp_now();
    const char *q = host->opt_string(ctx, "quantize");
    hkp_cancel_host ch;
    hkp_limit_opts o = {(uint32_t)host->opt_int(ctx, "max_influences"),
                       host->opt_double(ctx, "threshold"),
                       !strcmp(q, "8") ? 8u : !strcmp(q, "16") ? 16u : 0u,
                       hkp_cancel_from_host(&ch, host, ctx)};
    hkp_limit_stats ls;
    uint32_t bad = 0;
    int rc = hkp_weights_limit(W, body->weights->vertex_count, body->weights->joint_count, &o,
                              NULL, &ls, &bad);
    if (rc) {
        free(W);
        if (rc == HK_CORE_CANCELLED)
            HK_FAIL(host, ctx, HK_ERR_CANCELLED, "weights.limit: cancelled");
        if (rc == -2)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "weights.limit: out of memory");
        HK_FAIL(host, ctx, HK_ERR_INPUT, "weights.limit: vertex %u has no positive weight", bad);
    }
    double t = hkp_now() - t0;
    host->metric(ctx, "vertices_changed", ls.vertices_changed, "vertices");
    host->metric(ctx, "dropped_influences", (double)ls.dropped, "influences");
    host->metric(ctx, "max_dropped_weight", ls.max_dropped_weight, "");
    host->log(ctx, HK_LOG_INFO,
              "at most %u influences, threshold %g%s: %u vertices changed, %llu influences "
              "dropped (largest %.4f)",
              o.max_influences, o.threshold,
              o.quantize_bits == 8    ? ", 8-bit sums of 255"
              : o.quantize_bits == 16 ? ", 16-bit sums of 65535"
                                      : "",
              ls.vertices_changed, (unsigned long long)ls.dropped, ls.max_dropped_weight);
    return hkp_wp_store(ctx, host, body, "weights.limit", W, t);
}

/* ---- weights.smooth ---------------------------------------------------------------------- */

static const hk_option_spec hkp_smooth_opt[] = {
    HK_OPTION_INT("iterations", "10", 0, 10000, "Laplacian smoothing steps"),
    HK_OPTION_DOUBLE("step", "0.5", 1e-6, 1,
                     "lambda: each step moves a vertex's weights this far towards the mean of "
                     "its neighbours'"),
    HK_OPTION_ENUM("scheme", "cotangent", "uniform|cotangent",
                   "neighbour coefficients: 1, or (cot a + cot b) / 2 clamped at 0"),
    HK_OPTION_ENUM("where", "all", "all|rough",
                   "smooth every vertex, or only rough ones (see rough_threshold, rings)"),
    HK_OPTION_DOUBLE("rough_threshold", "0.5", 0, 2,
                     "where: rough marks a vertex whose weights differ from its neighbours' "
                     "mean by more than this (L1 over joints)"),
    HK_OPTION_INT("rings", "2", 0, 50, "where: rough also smooths this many edge rings around"),
    HK_OPTION_DOUBLE("min_weight", "1e-4", 0, 0.5,
                     "weights below this after smoothing are dropped (the row renormalised)"),
};

static hk_status hkp_smooth_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    double *W;
    hk_status st = hkp_wp_load(ctx, host, body, "weights.smooth", &W);
    if (st)
        return st;
    const hk_mesh *m = body->mesh;
    double t0 = hkp_now();
    hkp_cancel_host ch;
    hkp_smooth_opts o = {(uint32_t)host->opt_int(ctx, "iterations"),
                        host->opt_double(ctx, "step"),
                        strcmp(host->opt_string(ctx, "scheme"), "uniform") ? HK_SMOOTH_COTANGENT
                                                                          : HK_SMOOTH_UNIFORM,
                        !strcmp(host->opt_string(ctx, "where"), "rough"),
                        host->opt_double(ctx, "rough_threshold"),
                        (uint32_t)host->opt_int(ctx, "rings"),
                        host->opt_double(ctx, "min_weight"),
                        hkp_cancel_from_host(&ch, host, ctx)};
    hkp_smooth_stats ss;
    int rc = hkp_weights_smooth(W, m->vertex_count, body->weights->joint_count, m->positions,
                               m->triangles, m->triangle_count, &o, &ss);
    if (rc) {
        free(W);
        if (rc == HK_CORE_CANCELLED)
            HK_FAIL(host, ctx, HK_ERR_CANCELLED, "weights.smooth: cancelled");
        if (rc == -2)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "weights.smooth: out of memory");
        HK_FAIL(host, ctx, HK_ERR_INPUT, "weights.smooth: a triangle names a vertex past the mesh");
    }
    double t = hkp_now() - t0;
    host->metric(ctx, "smoothed_vertices", ss.smoothed_vertices, "vertices");
    if (o.only_rough)
        host->metric(ctx, "rough_vertices", ss.rough_vertices, "vertices");
    host->metric(ctx, "max_change", ss.max_change, "L1");
    host->log(ctx, HK_LOG_INFO, "%u iterations (%s) on %u vertices, largest change %.4f (L1)",
              o.iterations, o.scheme == HK_SMOOTH_COTANGENT ? "cotangent" : "uniform",
              ss.smoothed_vertices, ss.max_change);
    return hkp_wp_store(ctx, host, body, "weights.smooth", W, t);
}

static const hk_stage hkp_wpost_stages[] = {
    HK_STAGE("weights.smooth", "weights", "1.0.0",
             "Laplacian smoothing of any scheme's skin weights, partition of unity kept",
             hkp_smooth_opt, HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS, HK_SLOT_WEIGHTS,
             hkp_smooth_run),
    HK_STAGE("weights.limit", "weights", "1.0.0",
             "keep the N largest influences, drop small ones, renormalise; optional exact "
             "8/16-bit quantisation",
             hkp_limit_opt, HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS, HK_SLOT_WEIGHTS,
             hkp_limit_run),
};

HK_PLUGIN_DEFINE("hanimkit-weights-post", "1.0.0", hkp_wpost_stages)
