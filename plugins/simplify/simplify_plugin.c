/* hanimkit-simplify: stage wrappers around hk_simplify.h. */
#include "hk_simplify.h"

#include <hanimkit/hanimkit_plugin.h>

#include "hk_cancel_host.h"

#include <math.h>
#include <string.h>

/* Area-weighted vertex normals of the result (the input's normals do not survive collapses). */
static void vertex_normals(hk_mesh *m)
{
    memset(m->normals, 0, 3 * (size_t)m->vertex_count * sizeof(float));
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *v = m->triangles + 3 * (size_t)t;
        const double *a = m->positions + 3 * (size_t)v[0], *b = m->positions + 3 * (size_t)v[1],
                     *c = m->positions + 3 * (size_t)v[2];
        double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
        for (int k = 0; k < 3; k++)
            for (int j = 0; j < 3; j++)
                m->normals[3 * (size_t)v[k] + j] += (float)n[j];
    }
    for (uint32_t i = 0; i < m->vertex_count; i++) {
        float *n = m->normals + 3 * (size_t)i;
        double l = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
        if (l > 0.0)
            for (int j = 0; j < 3; j++)
                n[j] = (float)(n[j] / l);
    }
}

static hk_status store(hk_ctx *ctx, const hk_host *host, hk_body *body, hk_simplify_result *r,
                       uint32_t faces_in, const char *stage)
{
    const hk_mesh *in = body->mesh;
    uint32_t flags = (in->flags & HK_MESH_NORMALS) | (r->colors ? HK_MESH_COLORS : 0);
    hk_mesh *m = host->mesh_new(ctx, r->vertex_count, r->triangle_count, flags);
    if (!m) {
        hk_simplify_result_free(r);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "%s: out of memory for the result mesh", stage);
    }
    memcpy(m->positions, r->positions, 3 * (size_t)r->vertex_count * sizeof(double));
    memcpy(m->triangles, r->triangles, 3 * (size_t)r->triangle_count * sizeof(uint32_t));
    if (r->colors && m->colors)
        memcpy(m->colors, r->colors, 3 * (size_t)r->vertex_count);
    if ((flags & HK_MESH_NORMALS) && m->normals)
        vertex_normals(m);
    host->metric(ctx, "faces_in", faces_in, "");
    host->metric(ctx, "faces_out", r->triangle_count, "");
    host->metric(ctx, "vertices_out", r->vertex_count, "");
    host->log(ctx, HK_LOG_INFO, "%u -> %u triangles, %u vertices", faces_in, r->triangle_count,
              r->vertex_count);
    body->mesh = m;
    return HK_OK;
}

static hk_status run_qem(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *in = body->mesh;
    hk_qem_opts o;
    hk_qem_opts_default(&o);
    int64_t tf = host->opt_int(ctx, "target_faces");
    o.target_faces = tf > (int64_t)UINT32_MAX ? UINT32_MAX : (uint32_t)tf;
    o.ratio = host->opt_double(ctx, "ratio");
    o.max_error = host->opt_double(ctx, "max_error");
    o.color_weight = host->opt_double(ctx, "color_weight");
    o.boundary_weight = host->opt_double(ctx, "boundary_weight");
    o.lock_boundary = host->opt_bool(ctx, "lock_boundary");
    o.check_flips = host->opt_bool(ctx, "check_flips");
    o.preserve_topology = host->opt_bool(ctx, "preserve_topology");
    const char *strategy = host->opt_string(ctx, "strategy");
    o.strategy = strategy && strcmp(strategy, "greedy") == 0 ? HK_QEM_GREEDY : HK_QEM_PASSES;
    const char *fw = host->opt_string(ctx, "face_weight");
    o.face_weight = fw && strcmp(fw, "area") == 0      ? HK_QEM_WEIGHT_AREA
                    : fw && strcmp(fw, "uniform") == 0 ? HK_QEM_WEIGHT_UNIFORM
                                                       : HK_QEM_WEIGHT_SQRT_AREA;
    hk_cancel_host ch;
    o.cancel = hk_cancel_from_host(&ch, host, ctx);
    hk_simplify_result r;
    char err[HK_SIMPLIFY_ERR_MAX];
    int rc = hk_qem_simplify(in->positions, (in->flags & HK_MESH_COLORS) ? in->colors : NULL,
                             in->vertex_count, in->triangles, in->triangle_count, &o, &r, err,
                             sizeof(err));
    if (rc == HK_CORE_CANCELLED)
        return HK_ERR_CANCELLED;
    if (rc)
        HK_FAIL(host, ctx, rc == -2 ? HK_ERR_NOMEM : HK_ERR_INPUT, "%s", err);
    double max_err = r.max_error;
    hk_status s = store(ctx, host, body, &r, in->triangle_count, "simplify.qem");
    if (s == HK_OK) {
        const char *units = host->meta_get(ctx, "units.mesh");
        host->metric(ctx, "max_collapse_error", max_err, units ? units : "");
    }
    hk_simplify_result_free(&r);
    return s;
}

static hk_status run_cluster(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *in = body->mesh;
    hk_cluster_opts o;
    o.cell_size = host->opt_double(ctx, "cell_size");
    int64_t tf = host->opt_int(ctx, "target_faces");
    o.target_faces = tf > (int64_t)UINT32_MAX ? UINT32_MAX : (uint32_t)tf;
    hk_simplify_result r;
    char err[HK_SIMPLIFY_ERR_MAX];
    int rc = hk_cluster_simplify(in->positions, (in->flags & HK_MESH_COLORS) ? in->colors : NULL,
                                 in->vertex_count, in->triangles, in->triangle_count, &o, &r, err,
                                 sizeof(err));
    if (rc)
        HK_FAIL(host, ctx, rc == -2 ? HK_ERR_NOMEM : HK_ERR_INPUT, "%s", err);
    double cell = r.max_error;
    hk_status s = store(ctx, host, body, &r, in->triangle_count, "simplify.cluster");
    if (s == HK_OK) {
        const char *units = host->meta_get(ctx, "units.mesh");
        host->metric(ctx, "cell_size", cell, units ? units : "");
    }
    hk_simplify_result_free(&r);
    return s;
}

static const hk_option_spec qem_opts[] = {
    HK_OPTION_INT("target_faces", "50000", 1, 4e9, "stop at this many triangles"),
    HK_OPTION_DOUBLE("ratio", "0", 0, 1, "if > 0: target = ratio x input triangles"),
    HK_OPTION_DOUBLE("max_error", "0", 0, -1,
                     "if > 0: skip collapses whose error (mesh units) exceeds it"),
    HK_OPTION_DOUBLE("color_weight", "1", 0, -1,
                     "weight of colour (0..1 per channel) against one mean input edge length"),
    HK_OPTION_DOUBLE("boundary_weight", "1000", 0, -1,
                     "weight of the planes that hold boundary edges in place"),
    HK_OPTION_BOOL("lock_boundary", "true", "boundary vertices never move or disappear"),
    HK_OPTION_BOOL("check_flips", "true", "reject collapses that fold triangles or make slivers"),
    HK_OPTION_BOOL("preserve_topology", "true", "link condition: keep genus and manifoldness"),
    HK_OPTION_ENUM("strategy", "passes", "greedy|passes",
                   "passes: batched, about 2x faster; greedy: always the cheapest collapse"),
    HK_OPTION_ENUM("face_weight", "sqrt_area", "sqrt_area|area|uniform",
                   "weight of each face's plane quadric"),
};

static const hk_option_spec cluster_opts[] = {
    HK_OPTION_DOUBLE("cell_size", "0", 0, -1, "grid cell edge in mesh units; 0: from target_faces"),
    HK_OPTION_INT("target_faces", "50000", 1, 4e9, "approximate triangle count when cell_size is 0"),
};

static const hk_stage stages[] = {
    HK_STAGE("simplify.qem", "simplify", "1.0.0",
             "quadric edge collapse with colour (Garland-Heckbert / Hoppe), topology-preserving",
             qem_opts, HK_SLOT_MESH, HK_SLOT_MESH, run_qem),
    HK_STAGE("simplify.cluster", "simplify", "1.0.0",
             "uniform-grid vertex clustering (fast baseline, may change topology)", cluster_opts,
             HK_SLOT_MESH, HK_SLOT_MESH, run_cluster),
};

HK_PLUGIN_DEFINE("hanimkit-simplify", "1.0.0", stages)
