/* metrics.deform: the stage around hk_deform_compute (definitions in docs/metrics.md). Its
 * stage entry is in metrics_plugin.c. */
#include "hk_cancel.h"
#include "hk_deform_metrics.h"
#include "metrics_deform.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const hk_option_spec hkp_metrics_deform_opts[HK_METRICS_DEFORM_OPT_COUNT] = {
    HK_OPTION_BOOL("self_intersections", "true",
                   "count intersecting triangle pairs per pose (the slowest metric)"),
    HK_OPTION_BOOL("per_pose", "true", "report every pose's metrics (pose.<name>.<metric>)"),
    HK_OPTION_BOOL("per_joint", "true", "report every joint's metrics (joint.<name>.<metric>)"),
};

typedef struct tick_ctx {
    const hk_host *host;
    hk_ctx *ctx;
} tick_ctx;

static int tick(void *user, double f)
{
    tick_ctx *t = user;
    return t->host->progress(t->ctx, f);
}

static void metric2(const hk_host *host, hk_ctx *ctx, const char *a, const char *b, double v,
                    const char *unit)
{
    char name[256];
    snprintf(name, sizeof name, "%s.%s", a, b);
    host->metric(ctx, name, v, unit);
}

/* Per-joint aggregates over the test poses of that joint. */
typedef struct joint_agg {
    uint32_t poses, local, candy;
    double local_min, local_max, candy_min;
    uint32_t si_max;
} joint_agg;

hk_status hkp_posed_body_check(hk_ctx *ctx, const hk_host *host, const hk_body *body)
{
    const hk_poses *ps = body->poses;
    const hk_skeleton *sk = body->skeleton;
    if (ps->vertex_count == 0)
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "the poses have no posed meshes: run deform.lbs or deform.dqs "
                "after pose.test or pose.frames");
    if (ps->vertex_count != body->mesh->vertex_count || ps->joint_count != sk->joint_count ||
        body->weights->joint_count != sk->joint_count)
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "poses (%u vertices, %u joints), mesh (%u vertices), weights (%u "
                "joints) and skeleton (%u joints) do not agree",
                ps->vertex_count, ps->joint_count, body->mesh->vertex_count,
                body->weights->joint_count, sk->joint_count);
    return HK_OK;
}

hk_status hkp_metrics_deform_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_poses *ps = body->poses;
    const hk_mesh *mesh = body->mesh;
    const hk_skeleton *sk = body->skeleton;
    hk_status chk = hkp_posed_body_check(ctx, host, body);
    if (chk != HK_OK)
        return chk;
    hkp_pose_info *info = calloc((size_t)ps->pose_count + 1, sizeof *info);
    joint_agg *ja = calloc((size_t)sk->joint_count + 1, sizeof *ja);
    if (!info || !ja) {
        free(info);
        free(ja);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    }
    for (uint32_t i = 0; i < ps->pose_count; i++) {
        info[i].kind = ps->poses[i].kind;
        info[i].joint = ps->poses[i].joint;
        memcpy(info[i].axis, ps->poses[i].axis, sizeof info[i].axis);
    }
    tick_ctx tc = {host, ctx};
    hkp_deform_input in = {mesh->positions,
                           mesh->vertex_count,
                           mesh->triangles,
                           mesh->triangle_count,
                           sk->joints,
                           sk->joint_count,
                           body->weights,
                           ps->pose_count,
                           info,
                           ps->joint_transforms,
                           ps->positions,
                           host->opt_bool(ctx, "self_intersections"),
                           tick,
                           &tc};
    hkp_deform_result r;
    hkp_diag dg = {{0}, NULL, NULL};
    int rc = hkp_deform_compute(&in, &r, &dg);
    free(info);
    if (rc) {
        free(ja);
        if (rc == HK_CORE_CANCELLED)
            return HK_ERR_CANCELLED;
        if (rc == -2)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    }
    const char *units = host->meta_get(ctx, "units.mesh");
    char area_unit[16];
    snprintf(area_unit, sizeof area_unit, "%s2", units && *units ? units : "unit");
    char volume_unit[16];
    snprintf(volume_unit, sizeof volume_unit, "%s3", units && *units ? units : "unit");
    int per_pose = host->opt_bool(ctx, "per_pose"), per_joint = host->opt_bool(ctx, "per_joint");
    int si = in.self_intersections;
    double vmin = INFINITY, vmax = -INFINITY, verr = 0, lmin = INFINITY, lerr = 0, cmin = INFINITY;
    double si_sum = 0, inv_sum = 0, area_max = 0;
    uint32_t lcount = 0, si_max = 0, inv_max = 0, si_rest = 0, rest_seen = 0;
    for (uint32_t j = 0; j < sk->joint_count; j++) {
        ja[j].local_min = ja[j].candy_min = INFINITY;
        ja[j].local_max = -INFINITY;
    }
    for (uint32_t i = 0; i < ps->pose_count; i++) {
        const hkp_pose_result *p = &r.poses[i];
        const char *nm = ps->poses[i].name;
        if (p->volume_ratio < vmin)
            vmin = p->volume_ratio;
        if (p->volume_ratio > vmax)
            vmax = p->volume_ratio;
        if (fabs(p->volume_ratio - 1) > verr)
            verr = fabs(p->volume_ratio - 1);
        if (!isnan(p->local_volume_ratio)) {
            lcount++;
            lerr += fabs(p->local_volume_ratio - 1);
            if (p->local_volume_ratio < lmin)
                lmin = p->local_volume_ratio;
        }
        if (!isnan(p->candy_wrapper) && p->candy_wrapper < cmin)
            cmin = p->candy_wrapper;
        si_sum += p->self_intersections;
        inv_sum += p->inverted_faces;
        if (p->self_intersections > si_max)
            si_max = p->self_intersections;
        if (p->inverted_faces > inv_max)
            inv_max = p->inverted_faces;
        if (p->self_intersection_area > area_max)
            area_max = p->self_intersection_area;
        if (ps->poses[i].kind == HK_POSE_REST && !rest_seen) {
            rest_seen = 1;
            si_rest = p->self_intersections;
        }
        int32_t j = ps->poses[i].joint;
        if (j >= 0 && (uint32_t)j < sk->joint_count) {
            joint_agg *a = &ja[j];
            a->poses++;
            if (!isnan(p->local_volume_ratio)) {
                a->local++;
                a->local_min = fmin(a->local_min, p->local_volume_ratio);
                a->local_max = fmax(a->local_max, p->local_volume_ratio);
            }
            if (!isnan(p->candy_wrapper)) {
                a->candy++;
                a->candy_min = fmin(a->candy_min, p->candy_wrapper);
            }
            if (p->self_intersections > a->si_max)
                a->si_max = p->self_intersections;
        }
        if (!per_pose)
            continue;
        char key[HK_NAME_MAX + 8];
        snprintf(key, sizeof key, "pose.%s", nm);
        metric2(host, ctx, key, "volume_ratio", p->volume_ratio, "");
        if (!isnan(p->local_volume_ratio))
            metric2(host, ctx, key, "local_volume_ratio", p->local_volume_ratio, "");
        if (!isnan(p->candy_wrapper))
            metric2(host, ctx, key, "candy_wrapper", p->candy_wrapper, "");
        if (si) {
            metric2(host, ctx, key, "self_intersections", p->self_intersections, "");
            metric2(host, ctx, key, "self_intersection_area", p->self_intersection_area,
                    area_unit);
        }
        metric2(host, ctx, key, "inverted_faces", p->inverted_faces, "");
    }
    uint32_t np = ps->pose_count;
    host->metric(ctx, "poses", np, "");
    host->metric(ctx, "volume_ratio_min", vmin, "");
    host->metric(ctx, "volume_ratio_max", vmax, "");
    host->metric(ctx, "volume_error_max", verr, "");
    if (lcount) {
        host->metric(ctx, "local_volume_ratio_min", lmin, "");
        host->metric(ctx, "local_volume_error_mean", lerr / lcount, "");
    }
    if (isfinite(cmin))
        host->metric(ctx, "candy_wrapper_min", cmin, "");
    if (si) {
        if (rest_seen)
            host->metric(ctx, "self_intersections_rest", si_rest, "");
        host->metric(ctx, "self_intersections_max", si_max, "");
        host->metric(ctx, "self_intersections_mean", si_sum / np, "");
        host->metric(ctx, "self_intersection_area_max", area_max, area_unit);
        host->metric(ctx, "self_intersection_area_fraction_max",
                     r.rest_area > 0 ? area_max / r.rest_area : 0, "");
    }
    host->metric(ctx, "inverted_faces_max", inv_max, "");
    host->metric(ctx, "inverted_faces_mean", inv_sum / np, "");
    host->metric(ctx, "dirichlet_energy", r.dirichlet_energy, "");
    static const char *const bins[HKP_INFLUENCE_BINS] = {
        "influences_1", "influences_2", "influences_3", "influences_4", "influences_5_8",
        "influences_gt8"};
    double nv = mesh->vertex_count ? mesh->vertex_count : 1;
    for (int b = 0; b < HKP_INFLUENCE_BINS; b++)
        host->metric(ctx, bins[b], r.influence_hist[b] / nv, "");
    host->metric(ctx, "influences_max", r.influences_max, "");
    host->metric(ctx, "weight_mass_outside_top4_mean", r.mass_outside_top4_mean, "");
    host->metric(ctx, "weight_mass_outside_top4_max", r.mass_outside_top4_max, "");
    if (per_joint)
        for (uint32_t j = 0; j < sk->joint_count; j++) {
            char key[HK_NAME_MAX + 8];
            snprintf(key, sizeof key, "joint.%s", sk->joints[j].name);
            metric2(host, ctx, key, "dirichlet_energy", r.joint_dirichlet[j], "");
            if (sk->joints[j].parent >= 0) {
                metric2(host, ctx, key, "region_vertices", r.joint_region[j], "");
                if (r.joint_region[j])
                    metric2(host, ctx, key, "region_volume", r.joint_region_volume[j],
                            volume_unit);
            }
            const joint_agg *a = &ja[j];
            if (a->local) {
                metric2(host, ctx, key, "local_volume_ratio_min", a->local_min, "");
                metric2(host, ctx, key, "local_volume_ratio_max", a->local_max, "");
            }
            if (a->candy)
                metric2(host, ctx, key, "candy_wrapper_min", a->candy_min, "");
            if (a->poses && si)
                metric2(host, ctx, key, "self_intersections_max", a->si_max, "");
        }
    const char *deformer = host->meta_get(ctx, "poses.deformer");
    host->log(ctx, HK_LOG_INFO,
              "%u poses (%s): volume ratio %.4f..%.4f, local volume min %.4f, candy wrapper min "
              "%.4f, self-intersections max %u (rest %u), inverted faces max %u, Dirichlet "
              "energy %.4g",
              np, deformer ? deformer : "?", vmin, vmax, lcount ? lmin : NAN, cmin, si_max,
              si_rest, inv_max, r.dirichlet_energy);
    hkp_deform_result_free(&r);
    free(ja);
    return HK_OK;
}
