/* The weights plugin's binding stages: weights.heat (bone heat) and weights.geodesic (geodesic
 * voxel binding). Both need only the mesh and the skeleton (landmarks, when present, place the
 * finger and toe tips). */
#include <hanimkit/hanimkit_plugin.h>

#include "hk_cancel_host.h"
#include "hk_wbind.h"
#include "hk_wstats.h"
#include "hkp_weights.h"

#include <stdlib.h>
#include <string.h>

/* What both stages do around their core: the bones (reported) and the dense rows before it,
 * the core's failure, the stored weights and the common metrics after it. */
typedef struct hkp_wbind_run {
    hkp_bones bones;
    double *W; /* V * joint_count */
    hkp_cancel_host cancel;
    double cpu0;
    uint8_t *fallback; /* V bytes: the core marks its fallback vertices (weights.fallback) */
} hkp_wbind_run;

static hk_status hkp_wbind_begin(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                                hkp_wbind_run *r)
{
    hkp_diag dg = {{0}, NULL, NULL};
    const hk_mesh *m = body->mesh;
    memset(r, 0, sizeof *r);
    int rc = hkp_bones_build(body->skeleton, body->landmarks, m->positions, m->vertex_count,
                            host->opt_double(ctx, "tip_fraction"), &r->bones, &dg);
    if (rc == -2)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the bones");
    if (rc)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    host->metric(ctx, "bones", r->bones.count, "bones");
    r->W = malloc(((size_t)m->vertex_count * r->bones.joint_count + 1) * sizeof *r->W);
    r->fallback = calloc((size_t)m->vertex_count + 1, 1);
    if (!r->W || !r->fallback) {
        free(r->W);
        free(r->fallback);
        hkp_bones_free(&r->bones);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %u x %u weights", m->vertex_count,
                r->bones.joint_count);
    }
    r->cpu0 = hkp_wstats_cpu_now();
    return HK_OK;
}

/* rc: the core's return (what: the scheme, for the out-of-memory message). On success the
 * weights are the body's, the stage's fallback and time reported. Frees everything. */
static hk_status hkp_wbind_end(hk_ctx *ctx, const hk_host *host, hk_body *body, hkp_wbind_run *r,
                              int rc, const hkp_diag *dg, const char *what, uint32_t fallback,
                              double solve_s)
{
    uint32_t J = r->bones.joint_count;
    hkp_bones_free(&r->bones);
    host->metric(ctx, "cpu_s", hkp_wstats_cpu_now() - r->cpu0, "s");
    hk_status st = HK_OK;
    if (rc == HK_CORE_CANCELLED)
        st = HK_ERR_CANCELLED;
    else if (rc == -2) {
        host->error(ctx, "out of memory for the %s", what);
        st = HK_ERR_NOMEM;
    } else if (rc) {
        host->error(ctx, "%s", dg->err);
        st = HK_ERR_FAILED;
    } else
        st = hkp_weights_store(ctx, host, body, r->W, J);
    free(r->W);
    r->W = NULL;
    int fb_nomem = !st && hkp_wfallback_store(ctx, host, r->fallback, body->mesh->vertex_count);
    free(r->fallback);
    r->fallback = NULL;
    if (st)
        return st;
    if (fb_nomem)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the %s", what);
    host->metric(ctx, "vertices", body->mesh->vertex_count, "vertices");
    if (hkp_wstats_report(ctx, host, body->weights, fallback, solve_s))
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the %s", what);
    return HK_OK;
}

/* ---- weights.heat ------------------------------------------------------------------------ */
static const hk_option_spec hkp_heat_spec[] = {
    HK_OPTION_DOUBLE("drop", "0.0001", 0, 0.5,
                     "weights under this are dropped and the rest renormalised"),
    HK_OPTION_DOUBLE("tie", "0.0001", 0, 1,
                     "bones within this relative distance of the nearest visible one share its "
                     "heat (as Pinocchio and Blender)"),
    HK_OPTION_DOUBLE("cone_deg", "80", 1, 180,
                     "a bone is visible only within this angle of the vertex's inward normal"),
    HK_OPTION_DOUBLE("tip_fraction", "0.9", 0.1, 1,
                     "a leaf joint's bone runs this fraction of the way to its body part's end"),
    HK_OPTION_DOUBLE("heat_weight", "3", 0.01, 1000,
                     "c in the heat H = c k / d^2: larger is closer to the nearest bone (the "
                     "paper's c = 1; Pinocchio's code amounts to 3)"),
    HK_OPTION_DOUBLE("search_ratio", "3", 1, 1000,
                     "a vertex looks for a visible bone only up to this multiple of its nearest "
                     "bone's distance; seeing none, it takes the nearest"),
};

static hk_status hkp_heat_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_wbind_run r;
    hk_status st = hkp_wbind_begin(ctx, host, body, &r);
    if (st)
        return st;
    const hk_mesh *m = body->mesh;
    hkp_heat_opts o = {host->opt_double(ctx, "drop"),
                      host->opt_double(ctx, "tie"),
                      host->opt_double(ctx, "cone_deg"),
                      hkp_cancel_from_host(&r.cancel, host, ctx),
                      host->opt_double(ctx, "heat_weight"),
                      host->opt_double(ctx, "search_ratio"),
                      r.fallback};
    hkp_heat_stats hs;
    hkp_diag dg = {{0}, NULL, NULL};
    int rc = hkp_heat_weights(m->positions, m->vertex_count, m->triangles, m->triangle_count,
                             &r.bones, &o, r.W, &hs, &dg);
    if (rc == 0 && hs.fallback)
        host->log(ctx, HK_LOG_WARN,
                  "%u of %u vertices see no bone (cavities, between the toes and fingers, "
                  "islands): weighted by the nearest bone through space",
                  hs.fallback, m->vertex_count);
    if (rc == 0) {
        host->metric(ctx, "rays", hs.rays, "rays");
        host->metric(ctx, "visibility_s", hs.visibility_s, "s");
        host->metric(ctx, "factor_s", hs.factor_s, "s");
        host->metric(ctx, "rhs_solve_s", hs.solve_s, "s");
    }
    return hkp_wbind_end(ctx, host, body, &r, rc, &dg, "bone heat system", hs.fallback,
                        hs.total_s);
}

/* ---- weights.geodesic -------------------------------------------------------------------- */
static const hk_option_spec hkp_geo_spec[] = {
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

static hk_status hkp_geo_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_wbind_run r;
    hk_status st = hkp_wbind_begin(ctx, host, body, &r);
    if (st)
        return st;
    const hk_mesh *m = body->mesh;
    hkp_geo_opts o = {(uint32_t)host->opt_int(ctx, "resolution"), host->opt_double(ctx, "alpha"),
                     (uint32_t)host->opt_int(ctx, "max_influences"),
                     host->opt_double(ctx, "drop"), hkp_cancel_from_host(&r.cancel, host, ctx),
                     r.fallback};
    hkp_geo_stats gs;
    hkp_diag dg = {{0}, NULL, NULL};
    int rc = hkp_geodesic_weights(m->positions, m->vertex_count, m->triangles,
                                 m->triangle_count, &r.bones, &o, r.W, &gs, &dg);
    if (rc == 0 && gs.fallback)
        host->log(ctx, HK_LOG_WARN,
                  "%u of %u vertices are reached by no bone through the "
                  "voxels (islands): weighted by the nearest bone through space",
                  gs.fallback, m->vertex_count);
    if (rc == 0) {
        host->metric(ctx, "grid_x", gs.grid[0], "voxels");
        host->metric(ctx, "grid_y", gs.grid[1], "voxels");
        host->metric(ctx, "grid_z", gs.grid[2], "voxels");
        host->metric(ctx, "solid_voxels", (double)gs.solid_voxels, "voxels");
        host->metric(ctx, "voxelise_s", gs.voxelise_s, "s");
        host->metric(ctx, "dijkstra_s", gs.dijkstra_s, "s");
    }
    return hkp_wbind_end(ctx, host, body, &r, rc, &dg, "voxel binding", gs.fallback,
                        gs.total_s);
}

static const hk_stage hkp_wbind_stages[] = {
    HK_STAGE("weights.heat", "weights", "1.0.0",
             "skin weights by bone heat (Baran & Popovic 2007): one cotangent-Laplacian solve",
             hkp_heat_spec, HK_SLOT_MESH | HK_SLOT_SKELETON, HK_SLOT_WEIGHTS, hkp_heat_run),
    HK_STAGE("weights.geodesic", "weights", "1.0.0",
             "skin weights by geodesic voxel binding (Dionne & de Lasa 2013), on the CPU",
             hkp_geo_spec, HK_SLOT_MESH | HK_SLOT_SKELETON, HK_SLOT_WEIGHTS, hkp_geo_run),
};

HK_PLUGIN_DEFINE("hanimkit-weights", "1.0.0", hkp_wbind_stages)
