/* synth.body: a deterministic CAESAR-like standing body as the default input of a pipeline. */
#include <stdio.h>
#include <string.h>

#include <hanimkit/hanimkit_plugin.h>

#include "hk_cancel_host.h"

#include "hk_caesar.h"
#include "hk_synth_body.h"

static const hk_option_spec synth_opts[] = {
    HK_OPTION_INT("seed", "1", 0, 9007199254740991.0, "random seed of the small variations"),
    HK_OPTION_DOUBLE("stature", "1.75", 1.0, 2.3, "floor to top of head, metres"),
    HK_OPTION_DOUBLE("chest", "0", 0, 2.5, "chest (bust) girth in metres, 0 = default"),
    HK_OPTION_DOUBLE("waist", "0", 0, 2.5, "waist girth at the navel in metres, 0 = default"),
    HK_OPTION_DOUBLE("hip", "0", 0, 2.5, "hip girth in metres, 0 = default"),
    HK_OPTION_DOUBLE("build", "1", 0.6, 1.6, "scales default girths and limb thickness"),
    HK_OPTION_ENUM("sex", "female", "female|male", "female: breasts, wider hips, dark top"),
    HK_OPTION_DOUBLE("arm_abduction", "20", 5, 60, "upper-arm angle from the vertical, degrees"),
    HK_OPTION_INT("target_triangles", "100000", 2000, 1000000, "approximate triangle count"),
    HK_OPTION_BOOL("holes", "true", "cut scanner-like holes (armpits, crotch, crown, soles)"),
    HK_OPTION_ENUM("units", "m", "m|mm", "units of the mesh (landmarks are always mm)"),
    HK_OPTION_DOUBLE("yaw", "0", -360, 360, "rotation about +Z in degrees"),
};

static hk_status synth_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_synth_params p;
    hkp_synth_params_default(&p);
    p.seed = (uint64_t)host->opt_int(ctx, "seed");
    p.stature_m = host->opt_double(ctx, "stature");
    p.chest_m = host->opt_double(ctx, "chest");
    p.waist_m = host->opt_double(ctx, "waist");
    p.hip_m = host->opt_double(ctx, "hip");
    p.build = host->opt_double(ctx, "build");
    p.female = strcmp(host->opt_string(ctx, "sex"), "male") != 0;
    p.arm_abduction_deg = host->opt_double(ctx, "arm_abduction");
    p.target_triangles = (uint32_t)host->opt_int(ctx, "target_triangles");
    p.holes = host->opt_bool(ctx, "holes");
    p.units_mm = strcmp(host->opt_string(ctx, "units"), "mm") == 0;
    p.yaw_deg = host->opt_double(ctx, "yaw");

    hkp_synth_body b;
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_cancel_host ch;
    p.cancel = hkp_cancel_from_host(&ch, host, ctx);
    hkp_host_ref ref = {ctx, host};
    hkp_mesh_alloc alloc = {hkp_mesh_new_host, &ref, NULL};
    hk_status rc = hkp_synth_body_generate(&p, &alloc, &b, &dg);
    if (rc == HK_ERR_CANCELLED)
        return HK_ERR_CANCELLED;
    if (rc)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    if (host->progress(ctx, 0.9))
        return HK_ERR_CANCELLED;
    hk_mesh *m = b.mesh; /* host memory already */
    hk_landmarks *lm = host->landmarks_new(ctx, HK_CAESAR_LANDMARK_COUNT);
    if (!lm)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the landmarks");
    for (uint32_t i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++) {
        hk_landmark *l = &lm->items[i];
        snprintf(l->name, sizeof l->name, "%s", hkp_caesar_landmark_names[i]);
        l->source_name[0] = '\0';
        memcpy(l->point, b.landmarks_mm[i], sizeof l->point);
        l->flags = HK_LANDMARK_PRESENT;
    }
    body->mesh = m;
    body->landmarks = lm;
    if (!body->reference) {
        body->reference = host->mesh_copy(ctx, m);
        if (!body->reference)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory copying the mesh");
    }
    char src[64];
    snprintf(src, sizeof src, "synth.body seed %llu", (unsigned long long)p.seed);
    host->meta_set(ctx, "units.mesh", p.units_mm ? "mm" : "m");
    host->meta_set(ctx, "units.landmarks", "mm");
    host->meta_set(ctx, "frame", "scanner");
    host->meta_set(ctx, "source", src);
    host->metric(ctx, "vertices", m->vertex_count, "");
    host->metric(ctx, "triangles", m->triangle_count, "");
    host->metric(ctx, "grid_spacing_mm", b.grid_spacing_m * 1000.0, "mm");
    host->metric(ctx, "holes", b.holes_made, "");
    host->log(ctx, HK_LOG_INFO, "%u vertices, %u triangles, grid %.2f mm, %u holes",
              m->vertex_count, m->triangle_count, b.grid_spacing_m * 1000.0, b.holes_made);
    return HK_OK;
}

static const hk_stage synth_stages[] = {
    HK_STAGE("synth.body", "source", "1.0.0",
             "deterministic CAESAR-like standing body with colours, holes and 73 landmarks",
             synth_opts, 0, HK_SLOT_MESH | HK_SLOT_REFERENCE | HK_SLOT_LANDMARKS, synth_run),
};

HK_PLUGIN_DEFINE("hanimkit-synth", "1.0.0", synth_stages)
