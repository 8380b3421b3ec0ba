/* The weights plugin's binding stages: weights.heat (bone heat) and weights.geodesic (geodesic
 * voxel binding). Both need only the mesh and the skeleton (landmarks, when present, place the
 * finger and toe tips). */
#include <hanimkit/hanimkit_plugin.h>

#include "hk_cancel_host.h"
#include "hk_wbind.h"
#include "hk_wstats.h"

#include <stdlib.h>
#include <string.h>

/* Dense weights into the body's joint-major rows. */
static hk_status hk_wbind_store(hk_ctx *ctx, const hk_host *host, hk_body *body,
                                const float *W, uint32_t J)
{
    uint32_t V = body->mesh->vertex_count;
    size_t total = 0;
    for (size_t i = 0; i < (size_t)V * J; i++)
        total += W[i] > 0;
    if (total > UINT32_MAX)
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%zu weights: more than the format holds", total);
    hk_weights *o = host->weights_new(ctx, J, V, (uint32_t)total);
    if (!o)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %zu weights", total);
    uint32_t k = 0;
    for (uint32_t j = 0; j < J; j++) {
        o->joint_offset[j] = k;
        for (uint32_t v = 0; v < V; v++) {
            float w = W[(size_t)v * J + j];
            if (w > 0) {
                o->vertex_index[k] = v;
                o->weight[k++] = w;
            }
        }
    }
    o->joint_offset[J] = k;
    body->weights = o;
    host->metric(ctx, "entries", k, "weights");
    host->metric(ctx, "vertices", V, "vertices");
    return HK_OK;
}

static hk_status hk_wbind_bones(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                                hk_bones *bones)
{
    hkp_diag dg = {{0}, NULL, NULL};
    const hk_mesh *m = body->mesh;
    int rc = hk_bones_build(body->skeleton, body->landmarks, m->positions, m->vertex_count,
                            host->opt_double(ctx, "tip_fraction"), bones, &dg);
    if (rc == -2)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the bones");
    if (rc)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    host->metric(ctx, "bones", bones->count, "bones");
    return HK_OK;
}

/* ---- weights.heat ------------------------------------------------------------------------ */
static const hk_option_spec hk_heat_spec[] = {
    HK_OPTION_DOUBLE("drop", "0.0001", 0, 0.5,
                     "weights under this are dropped and the rest renormalised"),
    HK_OPTION_DOUBLE("tie", "0.0001", 0, 1,
                     "bones within this relative distance of the nearest visible one share its "
                     "heat (as Pinocchio and Blender)"),
    HK_OPTION_DOUBLE("cone_deg", "80", 1, 180,
                     "a bone is visible only within this angle of the vertex's inward normal"),
    HK_OPTION_DOUBLE("tip_fraction", "0.9", 0.1, 1,
                     "a leaf joint's bone runs this fraction of the way to its body part's end"),
};

static hk_status hk_heat_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_bones bones;
    hk_status st = hk_wbind_bones(ctx, host, body, &bones);
    if (st)
        return st;
    const hk_mesh *m = body->mesh;
    uint32_t J = bones.joint_count;
    float *W = malloc(((size_t)m->vertex_count * J + 1) * sizeof *W);
    if (!W) {
        hk_bones_free(&bones);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the bone heat system");
    }
    uint8_t *fb = calloc((size_t)m->vertex_count + 1, 1);
    if (!fb) {
        free(W);
        hk_bones_free(&bones);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the bone heat system");
    }
    hk_cancel_host ch;
    hk_heat_opts o = {host->opt_double(ctx, "drop"), host->opt_double(ctx, "tie"),
                      host->opt_double(ctx, "cone_deg"), hk_cancel_from_host(&ch, host, ctx), fb};
    hk_heat_stats hs;
    hkp_diag dg = {{0}, NULL, NULL};
    double cpu0 = hk_wstats_cpu_now();
    int rc = hk_heat_weights(m->positions, m->vertex_count, m->triangles, m->triangle_count,
                             &bones, &o, W, &hs, &dg);
    hk_bones_free(&bones);
    double cpu_s = hk_wstats_cpu_now() - cpu0;
    if (rc) {
        free(W);
        free(fb);
        if (rc == HK_CORE_CANCELLED)
            return HK_ERR_CANCELLED;
        if (rc == -2)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the bone heat system");
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s", dg.err);
    }
    st = hk_wbind_store(ctx, host, body, W, J);
    free(W);
    int fst = st ? 0 : hkp_wfallback_store(ctx, host, fb, m->vertex_count);
    free(fb);
    if (st)
        return st;
    if (fst)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the fallback vertices");
    if (hs.fallback)
        host->log(ctx, HK_LOG_WARN,
                  "%u of %u vertices see no bone: %u weighted along the surface "
                  "by their neighbours, %u (on components where no vertex sees a bone: islands, "
                  "inner surfaces) by the nearest bone through space",
                  hs.fallback, m->vertex_count, hs.fallback - hs.volume_fallback,
                  hs.volume_fallback);
    host->metric(ctx, "fallback_volume_vertices", hs.volume_fallback, "vertices");
    host->metric(ctx, "rays", hs.rays, "rays");
    host->metric(ctx, "cpu_s", cpu_s, "s");
    host->metric(ctx, "visibility_s", hs.visibility_s, "s");
    host->metric(ctx, "factor_s", hs.factor_s, "s");
    host->metric(ctx, "rhs_solve_s", hs.solve_s, "s");
    if (hk_wstats_report(ctx, host, body->weights, hs.fallback, hs.total_s))
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the bone heat system");
    return HK_OK;
}

/* ---- weights.geodesic -------------------------------------------------------------------- */
static const hk_option_spec hk_geo_spec[] = {
    HK_OPTION_INT("resolution", "256", 16, 1024,
                  "voxels along the longest side of the bounding box"),
    HK_OPTION_DOUBLE("alpha", "0.2", 0, 1,
                     "falloff: w = (1 / ((1 - alpha) d + alpha d^2))^2, d relative to the "
                     "longest side"),
    HK_OPTION_INT("max_influences", "4", 1, 64, "joints kept per vertex (largest)"),
    HK_OPTION_DOUBLE("drop", "0.0001", 0, 0.5,
                     "weights under this are dropped and the rest renormalised"),
    HK_OPTION_DOUBLE("tip_fraction", "0.9", 0.1, 1,
                     "a leaf joint's bone runs this fraction of the way to its body part's end"),
};

static hk_status hk_geo_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_bones bones;
    hk_status st = hk_wbind_bones(ctx, host, body, &bones);
    if (st)
        return st;
    const hk_mesh *m = body->mesh;
    uint32_t J = bones.joint_count;
    float *W = malloc(((size_t)m->vertex_count * J + 1) * sizeof *W);
    if (!W) {
        hk_bones_free(&bones);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the voxel binding");
    }
    uint8_t *fb = calloc((size_t)m->vertex_count + 1, 1);
    if (!fb) {
        free(W);
        hk_bones_free(&bones);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the voxel binding");
    }
    hk_cancel_host ch;
    hk_geo_opts o = {(uint32_t)host->opt_int(ctx, "resolution"), host->opt_double(ctx, "alpha"),
                     (uint32_t)host->opt_int(ctx, "max_influences"),
                     host->opt_double(ctx, "drop"), hk_cancel_from_host(&ch, host, ctx), fb};
    hk_geo_stats gs;
    hkp_diag dg = {{0}, NULL, NULL};
    double cpu0 = hk_wstats_cpu_now();
    int rc = hk_geodesic_weights(m->positions, m->vertex_count, m->triangles,
                                 m->triangle_count, &bones, &o, W, &gs, &dg);
    hk_bones_free(&bones);
    double cpu_s = hk_wstats_cpu_now() - cpu0;
    if (rc) {
        free(W);
        free(fb);
        if (rc == HK_CORE_CANCELLED)
            return HK_ERR_CANCELLED;
        if (rc == -2)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the voxel binding");
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s", dg.err);
    }
    st = hk_wbind_store(ctx, host, body, W, J);
    free(W);
    int fst = st ? 0 : hkp_wfallback_store(ctx, host, fb, m->vertex_count);
    free(fb);
    if (st)
        return st;
    if (fst)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the fallback vertices");
    if (gs.fallback)
        host->log(ctx, HK_LOG_WARN,
                  "%u of %u vertices are reached by no bone through the "
                  "voxels (islands): weighted by the nearest bone through space",
                  gs.fallback, m->vertex_count);
    host->metric(ctx, "grid_x", gs.grid[0], "voxels");
    host->metric(ctx, "grid_y", gs.grid[1], "voxels");
    host->metric(ctx, "grid_z", gs.grid[2], "voxels");
    host->metric(ctx, "solid_voxels", (double)gs.solid_voxels, "voxels");
    host->metric(ctx, "cpu_s", cpu_s, "s");
    host->metric(ctx, "voxelise_s", gs.voxelise_s, "s");
    host->metric(ctx, "dijkstra_s", gs.dijkstra_s, "s");
    if (hk_wstats_report(ctx, host, body->weights, gs.fallback, gs.total_s))
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the voxel binding");
    return HK_OK;
}

static const hk_stage hk_wbind_stages[] = {
    HK_STAGE("weights.heat", "weights", "1.0.0",
             "skin weights by bone heat (Baran & Popovic 2007): one cotangent-Laplacian solve",
             hk_heat_spec, HK_SLOT_MESH | HK_SLOT_SKELETON, HK_SLOT_WEIGHTS, hk_heat_run),
    HK_STAGE("weights.geodesic", "weights", "1.0.0",
             "skin weights by geodesic voxel binding (Dionne & de Lasa 2013), on the CPU",
             hk_geo_spec, HK_SLOT_MESH | HK_SLOT_SKELETON, HK_SLOT_WEIGHTS, hk_geo_run),
};

HK_PLUGIN_DEFINE("hanimkit-weights", "1.0.0", hk_wbind_stages)
