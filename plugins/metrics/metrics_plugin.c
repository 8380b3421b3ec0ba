/* hanimkit-metrics: metrics.distance, a thin wrapper around hk_distance_compare, and
 * metrics.deform (metrics_deform.c). */
#include "hk_metrics.h"
#include "metrics_deform.h"

#include <hanimkit/hanimkit_plugin.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const angle_names[HK_ANGLE_BINS] = {
    "min_angle_lt_10deg", "min_angle_10_20", "min_angle_20_30",
    "min_angle_30_40",    "min_angle_40_50", "min_angle_50_60"};

static hk_status run_distance(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    if (!body->mesh || !body->reference)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "metrics.distance: needs both a mesh and a reference");
    hk_distance_opts o;
    int64_t ns = host->opt_int(ctx, "samples");
    o.samples = ns > (int64_t)UINT32_MAX ? UINT32_MAX : (uint32_t)ns;
    o.seed = (uint64_t)host->opt_int(ctx, "seed");
    const char *u = host->opt_string(ctx, "units");
    o.units = (u && strcmp(u, "auto") != 0) ? u : host->meta_get(ctx, "units.mesh");
    hk_distance_report r;
    char err[300];
    int rc = hk_distance_compare(body->mesh, body->reference, &o, &r, err, sizeof(err));
    if (rc)
        HK_FAIL(host, ctx, rc == -2 ? HK_ERR_NOMEM : HK_ERR_INPUT, "%s", err);
    if (r.units_guessed)
        host->log(ctx, HK_LOG_WARN, "units.mesh not set: guessed %s from the bounding box",
                  r.mm_per_unit == 1.0 ? "mm" : "m");
    host->metric(ctx, "hausdorff_mm", r.d.hausdorff, "mm");
    host->metric(ctx, "mean_mm", r.d.mean, "mm");
    host->metric(ctx, "rms_mm", r.d.rms, "mm");
    host->metric(ctx, "a_to_b_max_mm", r.d.ab.max, "mm");
    host->metric(ctx, "b_to_a_max_mm", r.d.ba.max, "mm");
    int colors = !isnan(r.d.color_rms);
    if (colors)
        host->metric(ctx, "color_rms", r.d.color_rms, "");
    host->metric(ctx, "nonmanifold_edges", r.nonmanifold_edges, "");
    host->metric(ctx, "duplicate_faces", r.duplicate_faces, "");
    host->metric(ctx, "min_angle_deg", r.angles.min_deg, "deg");
    for (int b = 0; b < HK_ANGLE_BINS; b++)
        host->metric(ctx, angle_names[b], r.angles.fraction[b], "");
    char cbuf[32] = "n/a";
    if (colors)
        snprintf(cbuf, sizeof(cbuf), "%.2f", r.d.color_rms);
    host->log(ctx, HK_LOG_INFO,
              "mesh vs reference: Hausdorff %.3f mm, mean %.4f mm, RMS %.4f mm (A->B max %.3f, "
              "B->A max %.3f), colour RMS %s, %u non-manifold edges, %u duplicate faces, "
              "min angle %.2f deg",
              r.d.hausdorff, r.d.mean, r.d.rms, r.d.ab.max, r.d.ba.max, cbuf,
              r.nonmanifold_edges, r.duplicate_faces, r.angles.min_deg);
    return HK_OK;
}

static const hk_option_spec distance_opts[] = {
    HK_OPTION_INT("samples", "200000", 0, 4e9,
                  "area-weighted random surface samples per side, besides every vertex"),
    HK_OPTION_INT("seed", "12345", 0, 9e15, "seed of the sampling (results are reproducible)"),
    HK_OPTION_ENUM("units", "auto", "auto|m|mm",
                   "mesh units; auto: meta units.mesh, else guessed from the bounding box"),
};

static const hk_stage stages[] = {
    HK_STAGE("metrics.distance", "metrics", "1.0.0",
             "two-sided distance (Hausdorff, mean, RMS in mm) and colour RMS of the mesh against "
             "the reference, plus the mesh's defects and minimum-angle histogram",
             distance_opts, HK_SLOT_MESH | HK_SLOT_REFERENCE, 0, run_distance),
    HK_STAGE("metrics.deform", "metrics", "1.0.0",
             "deformation quality over the posed meshes: volume, local volume, candy wrapper, "
             "self-intersections, inverted faces; weight smoothness and locality",
             hk_metrics_deform_opts,
             HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS | HK_SLOT_POSES, 0,
             hk_metrics_deform_run),
};

HK_PLUGIN_DEFINE("hanimkit-metrics", "1.0.0", stages)
