/* Fixture stages for the experiment tests (ABI 1.2, with metric declarations): a body whose
 * size follows its seed, two "hole fillers" whose error differs by a fixed, exactly
 * representable amount per seed, and a stage that declares nothing. */
#include <string.h>

#include "hanimkit/hanimkit_plugin.h"

static hk_status body(hk_ctx *ctx, const hk_host *host, hk_body *b)
{
    static const double p[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    static const uint32_t t[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    hk_mesh *m = host->mesh_new(ctx, 4, 4, 0);
    if (!m)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    double s = (double)host->opt_int(ctx, "seed");
    for (int i = 0; i < 12; i++)
        m->positions[i] = s * p[i];
    memcpy(m->triangles, t, sizeof t);
    b->mesh = m;
    return HK_OK;
}

/* The seed, read back from the mesh's size. */
static int seed_of(const hk_body *b)
{
    return (int)(b->mesh->positions[3] + 0.5);
}

static hk_status fill_a(hk_ctx *ctx, const hk_host *host, hk_body *b)
{
    host->metric(ctx, "error_mm", (double)seed_of(b), "mm");
    host->metric(ctx, "closed", 1, "bool");
    host->metric(ctx, "patch1_faces", 10, "faces");
    return HK_OK;
}

static hk_status fill_b(hk_ctx *ctx, const hk_host *host, hk_body *b)
{
    /* b - a per seed 1..6: Wilcoxon W- = 2 (the rank of 0.125), exact p = 6/64 */
    static const double d[6] = {0.25, -0.125, 0.5, 0.75, 0.0625, 0.375};
    int s = seed_of(b);
    host->metric(ctx, "error_mm", (double)s + (s >= 1 && s <= 6 ? d[s - 1] : 0), "mm");
    host->metric(ctx, "closed", s == 2 ? 0 : 1, "bool");
    host->metric(ctx, "patch1_faces", 12, "faces");
    return HK_OK;
}

static hk_status quiet(hk_ctx *ctx, const hk_host *host, hk_body *b)
{
    (void)b;
    host->metric(ctx, "anything", 1, "");
    return HK_OK;
}

static const hk_option_spec body_opts[] = {
    HK_OPTION_INT("seed", "1", 1, 1000, "the body's size"),
};
static const hk_option_spec fill_opts[] = {
    HK_OPTION_INT("level", "1", 0, 9, "an option only expt.fill_a declares"),
};
static const hk_metric_spec fill_metrics[] = {
    HK_METRIC("error_mm", LOWER, "mm", "distance of the patches to the truth"),
    HK_METRIC("closed", HIGHER, "bool", "1 when the result is closed"),
    HK_METRIC("patch*_faces", UNSAID, "faces", "faces of each patch"),
};

static const hk_stage stages[] = {
    HK_STAGE("expt.body", "source", "1.0.0", "a tetrahedron as large as its seed", body_opts, 0,
             HK_SLOT_MESH, body),
    HK_STAGE_M("expt.fill_a", "holefill", "1.0.0", "error = seed", fill_opts, HK_SLOT_MESH, 0,
               fill_a, fill_metrics),
    HK_STAGE_NOOPT_M("expt.fill_b", "holefill", "1.0.0", "error = seed + a fixed offset",
                     HK_SLOT_MESH, 0, fill_b, fill_metrics),
    HK_STAGE_NOOPT("expt.quiet", "metrics", "1.0.0", "declares no metrics", HK_SLOT_MESH, 0,
                   quiet),
};
HK_PLUGIN_DEFINE("hanimkit-test-experiment", "1.0.0", stages)
