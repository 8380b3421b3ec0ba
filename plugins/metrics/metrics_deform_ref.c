/* metrics.deform_reference: the posed meshes of the poses slot (the scheme's weights) against
 * the same poses skinned with MakeHuman's artist weights (hk_wref: carried from the body's
 * clean.ply), by the same deformer; per-vertex distance mean, 95th percentile and maximum per
 * pose, per joint and per body (docs/metrics.md). Its stage entry is in metrics_plugin.c. */
#include "metrics_deform_ref.h"
#include "metrics_deform.h"
#include "metrics_json.h"

#include "hk_cancel_host.h"
#include "hk_deform.h"
#include "hk_deform_ref.h"
#include "hk_geom.h"
#include "hk_wref.h"
#include "hkp_json.h"
#include "hkp_weights.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const hk_option_spec hkp_deform_ref_opts[HKP_DEFORM_REF_OPT_COUNT] = {
    HKP_MAKEHUMAN_FILE_OPTIONS
    HK_OPTION_ENUM("deformer", "auto", "auto|lbs|dqs",
                   "skinning of the reference weights; auto: the one that posed the meshes "
                   "(metadata poses.deformer)"),
    HK_OPTION_BOOL("per_pose", "true", "report every pose (pose.<name>.ref_distance_*)"),
    HK_OPTION_BOOL("per_joint", "true", "report every posed joint (joint.<name>.ref_distance_*)"),
};

#define HKP_REPORTED (-4) /* the reader has reported the error already */

/* The reference rows R (vertex_count x joint_count) of the body's mesh: MakeHuman's weights
 * on the base mesh, through clean.ply's subdivision stencils, moved by orient.transform and
 * carried to the mesh by closest point. 0, -1 (err set), -2 no memory, HK_CORE_CANCELLED,
 * HKP_REPORTED. */
static int reference_rows(hk_ctx *ctx, const hk_host *host, const hk_body *body, double *R,
                          char *err, size_t n)
{
    const hk_skeleton *sk = body->skeleton;
    uint32_t nj = sk->joint_count;
    const char *wpath = host->opt_string(ctx, "weights"), *rig = host->opt_string(ctx, "rig");
    const char *clean_path = host->opt_string(ctx, "clean");
    char rig_path[4096];
    if (*rig)
        snprintf(rig_path, sizeof rig_path, "%s", rig);
    else {
        const char *slash = strrchr(wpath, '/');
        snprintf(rig_path, sizeof rig_path, "%.*sdefault_mhskel_joints.json",
                 slash ? (int)(slash - wpath + 1) : 0, wpath);
    }
    const hk_ext_mesh_reader *mr =
        host->struct_size >= offsetof(hk_host, get_extension) + sizeof host->get_extension
            ? host->get_extension(ctx, HK_EXT_MESH_READER)
            : NULL;
    if (!mr || mr->struct_size < sizeof *mr) {
        snprintf(err, n, "this host offers no %s", HK_EXT_MESH_READER);
        return -1;
    }
    const hk_mesh *clean = mr->read_mesh(ctx, clean_path);
    if (!clean)
        return HKP_REPORTED;
    hkp_json_doc jr, jw;
    hkp_wref_bonemap map;
    memset(&jw, 0, sizeof jw);
    memset(&map, 0, sizeof map);
    const char **names = calloc((size_t)nj + 1, sizeof *names);
    uint32_t cv = clean->vertex_count;
    double *Wb = malloc((size_t)HK_WREF_BASE_VERTICES * nj * sizeof *Wb + 1);
    double *Wc = malloc((size_t)cv * nj * sizeof *Wc + 1);
    double *cpos = malloc(3 * (size_t)cv * sizeof *cpos + 1);
    int rc = -2;
    if (!names || !Wb || !Wc || !cpos) {
        memset(&jr, 0, sizeof jr);
        goto done;
    }
    for (uint32_t j = 0; j < nj; j++)
        names[j] = sk->joints[j].name;
    char e2[512] = "";
    if ((rc = hkp_metrics_json_file(rig_path, &jr, err, n)) || (rc = hkp_metrics_json_file(wpath, &jw, err, n)))
        goto done;
    if ((rc = hkp_wref_map_bones(&jr, names, nj, &map, e2, sizeof e2))) {
        snprintf(err, n, "%.400s: %.500s", rig_path, e2);
        goto done;
    }
    if ((rc = hkp_wref_base_weights(&jw, wpath, &map, nj, Wb, err, n)))
        goto done;
    if ((rc = hkp_wref_subdivided(Wb, HK_WREF_BASE_VERTICES, nj, cv, clean->triangles,
                                 clean->triangle_count, Wc, e2, sizeof e2))) {
        snprintf(err, n, "%.400s: %.500s", clean_path, e2);
        goto done;
    }
    /* clean.ply is in the scan's frame: move it where orient.landmarks put the mesh */
    memcpy(cpos, clean->positions, 3 * (size_t)cv * sizeof *cpos);
    const char *tm = host->meta_get(ctx, "orient.transform");
    double M[16];
    if (tm && !hkp_m4_parse(tm, M)) {
        snprintf(err, n, "metadata orient.transform: expected 16 numbers");
        rc = -1;
        goto done;
    }
    for (uint32_t i = 0; tm && i < cv; i++) {
        double q[3];
        hkp_m4_mul_point(q, M, cpos + 3 * (size_t)i);
        memcpy(cpos + 3 * (size_t)i, q, sizeof q);
    }
    double dmax, dmean;
    hkp_cancel_host ch;
    rc = hkp_wref_transfer(Wc, nj, cpos, cv, clean->triangles, clean->triangle_count,
                          body->mesh->positions, body->mesh->vertex_count, R, &dmax, &dmean,
                          hkp_cancel_from_host(&ch, host, ctx));
    if (rc == -1)
        snprintf(err, n, "%s: no triangles to carry the weights from", clean_path);
    if (!rc)
        host->log(ctx, HK_LOG_DEBUG, "reference weights carried over %.3g mesh units at most",
                  dmax);
done:
    if (rc == -2)
        snprintf(err, n, "out of memory");
    hkp_wref_bonemap_free(&map);
    hkp_json_free(&jw);
    hkp_json_free(&jr);
    free(names);
    free(Wb);
    free(Wc);
    free(cpos);
    return rc;
}

/* Per-joint aggregate over that joint's poses. */
typedef struct ref_agg {
    uint32_t poses;
    double mean_sum, p95_max, max;
} ref_agg;

static void report3(const hk_host *host, hk_ctx *ctx, const char *prefix, const char *what,
                    const double v[3], const char *const names[3], const char *unit)
{
    for (int k = 0; k < 3; k++) {
        char key[HK_NAME_MAX + 96];
        snprintf(key, sizeof key, "%s%sref_distance_%s%s%s", prefix, *prefix ? "." : "",
                 names[k], what, *unit == 'm' && unit[1] == 'm' ? "_mm" : "");
        host->metric(ctx, key, v[k], unit);
    }
}

hk_status hkp_deform_ref_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_poses *ps = body->poses;
    const hk_mesh *mesh = body->mesh;
    const hk_skeleton *sk = body->skeleton;
    hk_status chk = hkp_posed_body_check(ctx, host, body);
    if (chk != HK_OK)
        return chk;
    uint32_t nv = mesh->vertex_count, nj = sk->joint_count, np = ps->pose_count;
    const char *dopt = host->opt_string(ctx, "deformer");
    const char *dm = host->meta_get(ctx, "poses.deformer");
    const char *deformer = strcmp(dopt, "auto") ? dopt : dm;
    if (!deformer || (strcmp(deformer, "lbs") && strcmp(deformer, "dqs")))
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "deformer auto: the metadata poses.deformer is '%s', expected lbs or dqs (set "
                "the deformer option)",
                dm ? dm : "(unset)");
    const char *u = host->meta_get(ctx, "units.mesh");
    double scale = u && !strcmp(u, "m") ? 1000.0 : 1.0;
    const char *unit = u && (!strcmp(u, "m") || !strcmp(u, "mm")) ? "mm" : "mesh units";
    if (*unit != 'm' || unit[1] != 'm')
        host->log(ctx, HK_LOG_WARN, "units.mesh unset: distances in mesh units");

    char err[1024] = "";
    double *R = malloc((size_t)nv * nj * sizeof *R + 1);
    double *Q = malloc(3 * (size_t)nv * sizeof *Q + 1);
    size_t moving = 0;
    for (uint32_t i = 0; i < np; i++)
        moving += ps->poses[i].kind != HK_POSE_REST;
    float *all = malloc((moving ? moving : 1) * (size_t)nv * sizeof *all);
    float *d = malloc((size_t)nv * sizeof *d + 1);
    ref_agg *ja = calloc((size_t)nj + 1, sizeof *ja);
    uint32_t *off = NULL, *vi = NULL, entries = 0;
    float *wt = NULL;
    hkp_vweights vw = {0};
    hk_status st = HK_ERR_NOMEM;
    int rc = -2;
    if (!R || !Q || !all || !d || !ja)
        goto fail;
    if ((rc = reference_rows(ctx, host, body, R, err, sizeof err))) {
        if (rc == HKP_REPORTED) {
            st = HK_ERR_INPUT;
            goto done;
        }
        goto fail;
    }
    rc = -2;
    if (hkp_weights_from_dense(nj, nv, R, &off, &vi, &wt, &entries))
        goto fail;
    hk_weights rw = {sizeof(hk_weights), nj, nv, entries, off, vi, wt};
    if (hkp_vweights_build(&rw, &vw))
        goto fail;
    int per_pose = host->opt_bool(ctx, "per_pose"), per_joint = host->opt_bool(ctx, "per_joint");
    static const char *const stat_names[3] = {"mean", "p95", "max"};
    size_t k = 0;
    /* moved: farther than 1e-6 of the bounding-box diagonal from rest */
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < nv; v++)
        for (int c = 0; c < 3; c++) {
            lo[c] = fmin(lo[c], mesh->positions[3 * (size_t)v + (size_t)c]);
            hi[c] = fmax(hi[c], mesh->positions[3 * (size_t)v + (size_t)c]);
        }
    double eps = nv ? 1e-6 * hkp_v3_dist(lo, hi) : 0;
    for (uint32_t i = 0; i < np; i++) {
        if (host->progress(ctx, (double)i / np)) {
            st = HK_ERR_CANCELLED;
            snprintf(err, sizeof err, "cancelled");
            rc = -1;
            goto fail;
        }
        const double *M = ps->joint_transforms + (size_t)i * nj * 16;
        if (!strcmp(deformer, "dqs")) {
            if (hkp_skin_dqs(mesh->positions, &vw, M, nj, Q))
                goto fail;
        } else {
            hkp_skin_lbs(mesh->positions, &vw, M, Q);
        }
        /* over the vertices that either posing moves: a one-limb pose leaves most of the
         * body at rest under both, which would only dilute the figures */
        const double *P = ps->positions + (size_t)i * nv * 3;
        size_t m = hkp_moved_distances(mesh->positions, P, Q, nv, eps, scale, d);
        if (ps->poses[i].kind != HK_POSE_REST) {
            memcpy(all + k, d, m * sizeof *d);
            k += m;
        }
        hkp_dist_stats s = {0, 0, 0};
        if (m)
            hkp_dist_stats_compute(d, m, &s);
        int32_t j = ps->poses[i].joint;
        if (j >= 0 && (uint32_t)j < nj) {
            ja[j].poses++;
            ja[j].mean_sum += s.mean;
            ja[j].p95_max = fmax(ja[j].p95_max, s.p95);
            ja[j].max = fmax(ja[j].max, s.max);
        }
        if (per_pose) {
            char key[HK_NAME_MAX + 8];
            snprintf(key, sizeof key, "pose.%s", ps->poses[i].name);
            report3(host, ctx, key, "", (double[3]){s.mean, s.p95, s.max}, stat_names, unit);
            char mk[HK_NAME_MAX + 32];
            snprintf(mk, sizeof mk, "%s.ref_moved_vertices", key);
            host->metric(ctx, mk, (double)m, "vertices");
        }
    }
    hkp_dist_stats body_s = {0, 0, 0};
    if (k)
        hkp_dist_stats_compute(all, k, &body_s);
    report3(host, ctx, "", "", (double[3]){body_s.mean, body_s.p95, body_s.max}, stat_names,
            unit);
    static const char *const joint_names[3] = {"mean", "p95_max", "max"};
    for (uint32_t j = 0; per_joint && j < nj; j++)
        if (ja[j].poses) {
            char key[HK_NAME_MAX + 8];
            snprintf(key, sizeof key, "joint.%s", sk->joints[j].name);
            report3(host, ctx, key, "",
                    (double[3]){ja[j].mean_sum / ja[j].poses, ja[j].p95_max, ja[j].max},
                    joint_names, unit);
        }
    host->log(ctx, HK_LOG_INFO,
              "against MakeHuman's artist weights under %s, %zu moved vertices over the "
              "posed poses: distance mean %.2f, 95th percentile %.2f, max %.2f %s",
              deformer, k, body_s.mean, body_s.p95, body_s.max, unit);
    st = HK_OK;
    goto done;
fail:
    if (st != HK_ERR_CANCELLED)
        st = rc == -2 ? HK_ERR_NOMEM : rc == HK_CORE_CANCELLED ? HK_ERR_CANCELLED : HK_ERR_INPUT;
    if (rc == -2)
        snprintf(err, sizeof err, "out of memory");
    if (st == HK_ERR_CANCELLED)
        snprintf(err, sizeof err, "cancelled");
    host->error(ctx, "%s", err);
done:
    hkp_vweights_free(&vw);
    free(off);
    free(vi);
    free(wt);
    free(R);
    free(Q);
    free(all);
    free(d);
    free(ja);
    return st;
}
