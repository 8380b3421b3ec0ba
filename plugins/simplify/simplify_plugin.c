/* hanimkit-simplify: stage wrappers around hk_simplify.h. */
#include "hk_simplify.h"

#include <hanimkit/hanimkit_plugin.h>

#include "hk_cancel_host.h"
#include "hk_normals.h"

#include <math.h>
#include <string.h>

/* The output mesh, with room for the input's counts (a simplification never has more); the
 * core lowers them. */
static hk_mesh *new_output(hk_ctx *ctx, const hk_host *host, const hk_mesh *in)
{
    uint32_t flags = in->flags & (HK_MESH_NORMALS | HK_MESH_COLORS);
    return host->mesh_new(ctx, in->vertex_count, in->triangle_count, flags);
}

static hk_status finish(hk_ctx *ctx, const hk_host *host, hk_body *body, hk_mesh *m)
{
    const hk_mesh *in = body->mesh;
    /* area-weighted normals of the result (the input's do not survive collapses) */
    static const double none[3] = {0, 0, 0};
    if ((m->flags & HK_MESH_NORMALS) && m->normals &&
        hkp_vertex_normals(m->positions, m->vertex_count, m->triangles, m->triangle_count, none,
                          m->normals))
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the normals");
    host->metric(ctx, "faces_in", in->triangle_count, "");
    host->metric(ctx, "faces_out", m->triangle_count, "");
    host->metric(ctx, "vertices_out", m->vertex_count, "");
    host->log(ctx, HK_LOG_INFO, "%u -> %u triangles, %u vertices", in->triangle_count,
              m->triangle_count, m->vertex_count);
    body->mesh = m;
    return HK_OK;
}

static hk_status run_qem(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *in = body->mesh;
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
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
    hkp_cancel_host ch;
    o.cancel = hkp_cancel_from_host(&ch, host, ctx);
    hk_mesh *m = new_output(ctx, host, in);
    if (!m)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the result mesh");
    hkp_simplify_stats st;
    hkp_diag dg = {{0}, NULL, NULL};
    hk_status rc = hkp_qem_simplify(in, &o, m, NULL, &st, &dg);
    if (rc == HK_ERR_CANCELLED)
        return HK_ERR_CANCELLED;
    if (rc)
        HK_FAIL(host, ctx, rc, "%s", dg.err);
    const char *units = host->meta_get(ctx, "units.mesh");
    finish(ctx, host, body, m);
    host->metric(ctx, "max_collapse_error", st.max_error, units ? units : "");
    return HK_OK;
}

static hk_status run_cluster(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *in = body->mesh;
    hkp_cluster_opts o;
    o.cell_size = host->opt_double(ctx, "cell_size");
    int64_t tf = host->opt_int(ctx, "target_faces");
    o.target_faces = tf > (int64_t)UINT32_MAX ? UINT32_MAX : (uint32_t)tf;
    hk_mesh *m = new_output(ctx, host, in);
    if (!m)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the result mesh");
    hkp_simplify_stats st;
    hkp_diag dg = {{0}, NULL, NULL};
    hk_status rc = hkp_cluster_simplify(in, &o, m, NULL, &st, &dg);
    if (rc)
        HK_FAIL(host, ctx, rc, "%s", dg.err);
    const char *units = host->meta_get(ctx, "units.mesh");
    finish(ctx, host, body, m);
    host->metric(ctx, "cell_size", st.max_error, units ? units : "");
    return HK_OK;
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
