/*
 * template_stats.c - a complete hanimkit plugin to copy from.
 *
 * It provides one stage, "template.mesh_stats", which measures the current mesh (surface area,
 * enclosed volume, bounding box) and reports the figures as metrics in the run report. Use it as
 * the starting point of your own stage:
 *   1. declare options with HK_OPTION_* (the host checks pipeline values against them);
 *   2. write run(): read inputs from `body`, options through host->opt_*(), allocate outputs
 *      with host->*_new() and store them in `body`; report errors with host->error();
 *   3. list the stages in an array and define the entry with HK_PLUGIN_DEFINE.
 * Rules: keep no mutable global state (the host may run several bodies in one process), never
 * free what the host gave you, and return HK_ERR_CANCELLED when host->progress() says so.
 */
#include <math.h>
#include <string.h>

#include "hanimkit/hanimkit_plugin.h"

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static hk_status mesh_stats(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *m = body->mesh; /* present: the stage declares HK_SLOT_MESH as required */
    double scale = host->opt_double(ctx, "scale");
    double area = 0, volume = 0;
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const double *p0 = m->positions + 3 * (size_t)m->triangles[3 * t];
        const double *p1 = m->positions + 3 * (size_t)m->triangles[3 * t + 1];
        const double *p2 = m->positions + 3 * (size_t)m->triangles[3 * t + 2];
        double e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
        double e2[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
        double n[3];
        cross(e1, e2, n);
        area += 0.5 * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        /* Signed tetrahedron volume against the origin: exact for a closed mesh. */
        volume += (p0[0] * n[0] + p0[1] * n[1] + p0[2] * n[2]) / 6.0;
        if ((t & 0xffff) == 0 && host->progress(ctx, (double)t / m->triangle_count))
            return HK_ERR_CANCELLED;
    }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < m->vertex_count; v++)
        for (int k = 0; k < 3; k++) {
            double x = m->positions[3 * (size_t)v + k];
            lo[k] = x < lo[k] ? x : lo[k];
            hi[k] = x > hi[k] ? x : hi[k];
        }
    if (m->vertex_count == 0)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the mesh is empty");
    const char *unit = host->opt_string(ctx, "unit");
    host->metric(ctx, "area", area * scale * scale, *unit ? unit : "");
    host->metric(ctx, "volume", volume * scale * scale * scale, *unit ? unit : "");
    host->metric(ctx, "size_x", (hi[0] - lo[0]) * scale, unit);
    host->metric(ctx, "size_y", (hi[1] - lo[1]) * scale, unit);
    host->metric(ctx, "size_z", (hi[2] - lo[2]) * scale, unit);
    host->log(ctx, HK_LOG_INFO, "area %.6g, volume %.6g", area * scale * scale,
              volume * scale * scale * scale);
    return HK_OK;
}

static const hk_option_spec stats_options[] = {
    HK_OPTION_DOUBLE("scale", "1", 1e-9, 1e9, "multiply lengths by this before reporting"),
    HK_OPTION_STRING("unit", "m", "unit name recorded beside the length metrics"),
};

/* The metrics the stage reports (ABI 1.2): experiments check names against this list and
 * sort values by the direction (UNSAID: a size, neither good nor bad). The units follow the
 * "unit" option, so the run reports them. */
static const hk_metric_spec stats_metrics[] = {
    HK_METRIC("area", UNSAID, "", "surface area"),
    HK_METRIC("volume", UNSAID, "", "enclosed volume"),
    HK_METRIC("size_*", UNSAID, "", "bounding box side along x, y, z"),
};

static const hk_stage template_stages[] = {
    HK_STAGE_M("template.mesh_stats", "metrics", "1.0.0",
               "surface area, volume and bounding box of the mesh (template plugin)",
               stats_options, HK_SLOT_MESH, 0, mesh_stats, stats_metrics),
};

HK_PLUGIN_DEFINE("hanimkit-template", "1.0.0", template_stages)
