/* metrics.anthropometry: the stage around hkp_anthro_compute (definitions in docs/metrics.md).
 * Its stage entry is in metrics_plugin.c. */
#include "hk_anthro.h"
#include "hk_measure.h"
#include "metrics_anthro.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const hk_option_spec hkp_metrics_anthro_opts[HK_METRICS_ANTHRO_OPT_COUNT] = {
    HK_OPTION_ENUM("units", "auto", "auto|m|mm",
                   "mesh units; auto: meta units.mesh, else guessed from the bounding box"),
    HK_OPTION_DOUBLE("loop_sigma_mm", "5", 0, 50,
                     "the loop girths' noise filter: its width along the section loop, in mm "
                     "(0: *_girth_loop_mm is the exact perimeter too)"),
};

static void girth_metrics(const hk_host *host, hk_ctx *ctx, const char *name, const hkp_girth *g,
                          double s, double floor_y)
{
    char key[64];
    if (!g->ok) {
        host->log(ctx, HK_LOG_WARN,
                  "%s girth: no closed section loop around the torso centre (landmarks absent, "
                  "or the mesh is open there)",
                  name);
        return;
    }
    snprintf(key, sizeof key, "%s_girth_mm", name);
    host->metric(ctx, key, g->hull * s, "mm");
    snprintf(key, sizeof key, "%s_girth_loop_mm", name);
    host->metric(ctx, key, g->loop * s, "mm");
    snprintf(key, sizeof key, "%s_girth_exact_mm", name);
    host->metric(ctx, key, g->loop_exact * s, "mm");
    snprintf(key, sizeof key, "%s_height_mm", name);
    host->metric(ctx, key, (g->height - floor_y) * s, "mm");
    snprintf(key, sizeof key, "%s_section_loops", name);
    host->metric(ctx, key, g->loops, "");
    if (g->open)
        host->log(ctx, HK_LOG_WARN, "%s section: %u chain(s) do not close (open mesh?)", name,
                  g->open);
}

static int find_acromions(const hk_landmarks *lm)
{
    int n = 0;
    for (uint32_t i = 0; lm && i < lm->count; i++)
        n += (lm->items[i].flags & HK_LANDMARK_PRESENT) &&
             (!strcmp(lm->items[i].name, "Rt. Acromion") ||
              !strcmp(lm->items[i].name, "Lt. Acromion"));
    return n == 2;
}

hk_status hkp_metrics_anthro_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *m = body->mesh;
    if (!m || !m->triangle_count)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the mesh has no triangles");
    const char *u = host->opt_string(ctx, "units");
    int guessed = 0;
    if (!u || strcmp(u, "auto") == 0)
        u = host->meta_get(ctx, "units.mesh");
    double s = hkp_measure_mm_scale(u, m, &guessed);
    if (s == 0)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "unknown units '%s' (expected m or mm)", u ? u : "");
    if (guessed)
        host->log(ctx, HK_LOG_WARN, "units.mesh not set: guessed %s from the bounding box",
                  s == 1.0 ? "mm" : "m");
    hkp_anthro_result r;
    hkp_diag dg = {{0}, NULL, NULL};
    /* a scan's millimetre noise lengthens an exact section loop by about 1 %; a filter about a
     * tape's width removes that and keeps the body's shape at the scale of centimetres */
    double sigma = host->opt_double(ctx, "loop_sigma_mm") / s;
    hk_status rc = hkp_anthro_compute(m, body->landmarks, sigma, &r, &dg);
    if (rc == HK_ERR_NOMEM)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    if (rc != HK_OK)
        HK_FAIL(host, ctx, rc, "%s", dg.err);
    host->metric(ctx, "stature_mm", r.stature * s, "mm");
    girth_metrics(host, ctx, "chest", &r.chest, s, r.floor_y);
    if (r.chest.ok && find_acromions(body->landmarks))
        host->metric(ctx, "chest_arm_touching", r.chest_wide, "");
    if (r.chest_wide)
        host->metric(ctx, "chest_arm_cut", r.chest_arm_cut, "lines");
    if (r.chest_wide && !r.chest_arm_cut)
        host->log(ctx, HK_LOG_WARN,
                  "chest section: the torso loop reaches past the acromions, so an arm touches "
                  "the torso at the bust points, and without both Axilla landmarks of a side "
                  "the chest girths include it");
    else if (r.chest_wide)
        host->log(ctx, HK_LOG_INFO,
                  "chest section: an arm touches the torso at the bust points; cut off by %d "
                  "armpit line(s) (Axilla Ant. to Post.), %u at the arm's neck",
                  r.chest_arm_cut, r.chest.neck);
    girth_metrics(host, ctx, "waist", &r.waist, s, r.floor_y);
    girth_metrics(host, ctx, "hip", &r.hip, s, r.floor_y);
    static const char *const arm[2] = {"arm_length_right_mm", "arm_length_left_mm"};
    for (int k = 0; k < 2; k++)
        if (!isnan(r.arm_length[k]))
            host->metric(ctx, arm[k], r.arm_length[k] * s, "mm");
    if (!isnan(r.crotch_height))
        host->metric(ctx, "crotch_height_mm", r.crotch_height * s, "mm");
    host->metric(ctx, "volume_l", r.volume * s * s * s * 1e-6, "L");
    host->metric(ctx, "surface_area_m2", r.area * s * s * 1e-6, "m2");
    host->log(ctx, HK_LOG_INFO,
              "stature %.1f mm, chest %.1f / waist %.1f / hip %.1f mm (tape), volume %.2f L, "
              "area %.3f m2",
              r.stature * s, r.chest.ok ? r.chest.hull * s : NAN,
              r.waist.ok ? r.waist.hull * s : NAN, r.hip.ok ? r.hip.hull * s : NAN,
              r.volume * s * s * s * 1e-6, r.area * s * s * 1e-6);
    return HK_OK;
}
