/* hanimkit-metrics: metrics.distance (hk_distance_compare), metrics.deform (metrics_deform.c)
 * and metrics.weights_reference (hk_wref.h: skin weights against MakeHuman's artist weights). */
#include "hk_metrics.h"
#include "hk_cancel_host.h"
#include "hk_geom.h"
#include "hk_io.h"
#include "hk_wref.h"
#include "hkp_json.h"
#include "hkp_weights.h"
#include "metrics_deform.h"

#include <hanimkit/hanimkit_plugin.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const angle_names[HK_ANGLE_BINS] = {
    "min_angle_lt_10deg", "min_angle_10_20", "min_angle_20_30",
    "min_angle_30_40",    "min_angle_40_50", "min_angle_50_60"};

static hk_status run_distance(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    if (!body->mesh || !body->reference)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "metrics.distance: needs both a mesh and a reference");
    hk_distance_opts o;
    int64_t ns = host->opt_int(ctx, "samples");
    o.samples = ns > (int64_t)UINT32_MAX ? UINT32_MAX : (uint32_t)ns;
    o.seed = (uint64_t)host->opt_int(ctx, "seed");
    const char *u = host->opt_string(ctx, "units");
    o.units = (u && strcmp(u, "auto") != 0) ? u : host->meta_get(ctx, "units.mesh");
    hk_distance_report r;
    char err[300];
    int rc = hk_distance_compare(body->mesh, body->reference, &o, &r, err, sizeof(err));
    if (rc)
        HK_FAIL(host, ctx, rc == -2 ? HK_ERR_NOMEM : HK_ERR_INPUT, "%s", err);
    if (r.units_guessed)
        host->log(ctx, HK_LOG_WARN, "units.mesh not set: guessed %s from the bounding box",
                  r.mm_per_unit == 1.0 ? "mm" : "m");
    host->metric(ctx, "hausdorff_mm", r.d.hausdorff, "mm");
    host->metric(ctx, "mean_mm", r.d.mean, "mm");
    host->metric(ctx, "rms_mm", r.d.rms, "mm");
    host->metric(ctx, "a_to_b_max_mm", r.d.ab.max, "mm");
    host->metric(ctx, "b_to_a_max_mm", r.d.ba.max, "mm");
    int colors = !isnan(r.d.color_rms);
    if (colors)
        host->metric(ctx, "color_rms", r.d.color_rms, "");
    host->metric(ctx, "nonmanifold_edges", r.nonmanifold_edges, "");
    host->metric(ctx, "duplicate_faces", r.duplicate_faces, "");
    host->metric(ctx, "min_angle_deg", r.angles.min_deg, "deg");
    for (int b = 0; b < HK_ANGLE_BINS; b++)
        host->metric(ctx, angle_names[b], r.angles.fraction[b], "");
    char cbuf[32] = "n/a";
    if (colors)
        snprintf(cbuf, sizeof(cbuf), "%.2f", r.d.color_rms);
    host->log(ctx, HK_LOG_INFO,
              "mesh vs reference: Hausdorff %.3f mm, mean %.4f mm, RMS %.4f mm (A->B max %.3f, "
              "B->A max %.3f), colour RMS %s, %u non-manifold edges, %u duplicate faces, "
              "min angle %.2f deg",
              r.d.hausdorff, r.d.mean, r.d.rms, r.d.ab.max, r.d.ba.max, cbuf,
              r.nonmanifold_edges, r.duplicate_faces, r.angles.min_deg);
    return HK_OK;
}

static const hk_option_spec distance_opts[] = {
    HK_OPTION_INT("samples", "200000", 0, 4e9,
                  "area-weighted random surface samples per side, besides every vertex"),
    HK_OPTION_INT("seed", "12345", 0, 9e15, "seed of the sampling (results are reproducible)"),
    HK_OPTION_ENUM("units", "auto", "auto|m|mm",
                   "mesh units; auto: meta units.mesh, else guessed from the bounding box"),
};

/* ---- metrics.weights_reference ----------------------------------------------------------- */

static const hk_option_spec wref_opts[] = {
    HK_OPTION_PATH("clean", NULL,
                   "the body's clean.ply (once subdivided MakeHuman mesh, the scan's frame)"),
    HK_OPTION_PATH("weights", NULL, "MakeHuman skin_weights.json(.gz) of the base mesh"),
    HK_OPTION_STRING("rig", "",
                     "MakeHuman rig default_mhskel_joints.json(.gz); empty: the file of that "
                     "name beside weights"),
};

/* A parsed JSON file (gzip or plain). */
static int wref_json(const char *path, hkp_json_doc *doc, char *err, size_t n)
{
    uint8_t *data = NULL;
    size_t size = 0;
    hk_io_diag dg;
    memset(&dg, 0, sizeof dg);
    memset(doc, 0, sizeof *doc);
    if (hk_io_slurp(path, &data, &size, &dg)) {
        snprintf(err, n, "%s", dg.err);
        return -1;
    }
    char e[256];
    int rc = hkp_json_parse((const char *)data, size, doc, e, sizeof e);
    free(data);
    if (rc)
        snprintf(err, n, "%s: %s", path, e);
    return rc;
}

static hk_status run_wref(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *m = body->mesh;
    const hk_skeleton *sk = body->skeleton;
    const hk_weights *w = body->weights;
    if (!m || !sk || !w)
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "metrics.weights_reference: needs a mesh, a skeleton and weights");
    if (w->vertex_count != m->vertex_count || w->joint_count != sk->joint_count)
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "metrics.weights_reference: the weights are for %u vertices and %u joints, the "
                "body has %u and %u", w->vertex_count, w->joint_count, m->vertex_count,
                sk->joint_count);
    const char *clean_path = host->opt_string(ctx, "clean");
    const char *wpath = host->opt_string(ctx, "weights");
    const char *rig_opt = host->opt_string(ctx, "rig");
    uint32_t nj = sk->joint_count, nv = m->vertex_count;
    char err[600] = "", *rig_path = NULL;
    hk_status st = HK_ERR_INPUT;
    hkp_json_doc jw, jr;
    hk_wref_bonemap map;
    memset(&jw, 0, sizeof jw);
    memset(&jr, 0, sizeof jr);
    memset(&map, 0, sizeof map);
    const char **names = calloc(nj ? nj : 1, sizeof *names);
    int32_t *parents = calloc(nj ? nj : 1, sizeof *parents);
    uint8_t *part = calloc(nj ? nj : 1, 1);
    double *Wb = NULL, *Wc = NULL, *R = NULL, *W = NULL, *cpos = NULL;
    uint32_t *conf = NULL;
    if (!names || !parents || !part)
        goto nomem;
    for (uint32_t j = 0; j < nj; j++) {
        names[j] = sk->joints[j].name;
        parents[j] = sk->joints[j].parent;
    }
    if (*rig_opt)
        rig_path = strdup(rig_opt);
    else {
        const char *slash = strrchr(wpath, '/');
        size_t dl = slash ? (size_t)(slash - wpath + 1) : 0;
        rig_path = malloc(dl + 32);
        if (rig_path) {
            memcpy(rig_path, wpath, dl);
            strcpy(rig_path + dl, "default_mhskel_joints.json");
        }
    }
    if (!rig_path)
        goto nomem;
    /* clean.ply through the host's readers (any format a reader stage handles) */
    const hk_ext_mesh_reader *mr =
        host->struct_size >= offsetof(hk_host, get_extension) + sizeof host->get_extension
            ? host->get_extension(ctx, HK_EXT_MESH_READER)
            : NULL;
    if (!mr || mr->struct_size < sizeof *mr) {
        snprintf(err, sizeof err, "this host offers no %s", HK_EXT_MESH_READER);
        goto fail;
    }
    const hk_mesh *clean = mr->read_mesh(ctx, clean_path);
    if (!clean) {
        st = HK_ERR_INPUT;
        goto done; /* the reader set the error, naming the file */
    }
    int rc = wref_json(rig_path, &jr, err, sizeof err);
    if (!rc)
        rc = wref_json(wpath, &jw, err, sizeof err);
    if (rc) {
        if (rc == -2)
            goto nomem;
        goto fail;
    }
    char e2[400] = "";
    rc = hk_wref_map_bones(&jr, names, nj, &map, e2, sizeof e2);
    if (rc) {
        snprintf(err, sizeof err, "%s: %s", rig_path, e2);
        if (rc == -2)
            goto nomem;
        goto fail;
    }
    uint32_t cv = clean->vertex_count;
    cpos = malloc(3 * (size_t)cv * sizeof *cpos + 1);
    Wb = malloc((size_t)HK_WREF_BASE_VERTICES * nj * sizeof *Wb + 1);
    Wc = malloc((size_t)cv * nj * sizeof *Wc + 1);
    R = malloc((size_t)nv * nj * sizeof *R + 1);
    W = malloc((size_t)nv * nj * sizeof *W + 1);
    if (!cpos || !Wb || !Wc || !R || !W)
        goto nomem;
    memcpy(cpos, clean->positions, 3 * (size_t)cv * sizeof *cpos);
    if (hk_wref_base_weights(&jw, wpath, &map, nj, Wb, err, sizeof err))
        goto fail;
    rc = hk_wref_subdivided(Wb, HK_WREF_BASE_VERTICES, nj, cv, clean->triangles,
                            clean->triangle_count, Wc, e2, sizeof e2);
    if (rc) {
        snprintf(err, sizeof err, "%s: %s", clean_path, e2);
        if (rc == -2)
            goto nomem;
        goto fail;
    }
    /* clean.ply is in the scan's frame and units: move it where orient.landmarks put the mesh */
    const char *tm = host->meta_get(ctx, "orient.transform");
    if (tm) {
        double M[16];
        if (!hk_m4_parse(tm, M)) {
            snprintf(err, sizeof err, "metadata orient.transform: expected 16 numbers");
            goto fail;
        }
        for (uint32_t i = 0; i < cv; i++) {
            double *p = cpos + 3 * (size_t)i, q[3];
            hk_m4_mul_point(q, M, p);
            memcpy(p, q, sizeof q);
        }
    }
    double dmax, dmean;
    hk_cancel_host ch;
    rc = hk_wref_transfer(Wc, nj, cpos, cv, clean->triangles, clean->triangle_count,
                          m->positions, nv, R, &dmax, &dmean, hk_cancel_from_host(&ch, host, ctx));
    if (rc == -2)
        goto nomem;
    if (rc == HK_CORE_CANCELLED) {
        st = HK_ERR_CANCELLED;
        snprintf(err, sizeof err, "cancelled");
        goto fail_st;
    }
    if (rc) {
        snprintf(err, sizeof err, "%s: no triangles to carry the weights from", clean_path);
        goto fail;
    }
    if (hkp_weights_to_dense(nj, nv, w->joint_offset, w->vertex_index, w->weight, W)) {
        snprintf(err, sizeof err, "a weight names a vertex past the mesh");
        goto fail;
    }
    hk_wref_parts(names, parents, nj, part);
    hk_wref_scores s;
    conf = calloc((size_t)nj * nj + 1, sizeof *conf);
    if (!conf)
        goto nomem;
    hk_wref_score(W, R, nv, nj, part, &s, conf);
    const char *u = host->meta_get(ctx, "units.mesh");
    double mm = u && !strcmp(u, "m") ? 1000.0 : u && !strcmp(u, "mm") ? 1.0 : 0.0;
    host->metric(ctx, "vertices", nv, "vertices");
    host->metric(ctx, "l1_mean", s.l1_mean, "");
    host->metric(ctx, "dominant_agreement_pct", 100.0 * s.dominant_agree, "%");
    host->metric(ctx, "leakage_mean", s.leakage_mean, "");
    host->metric(ctx, "leakage_max", s.leakage_max, "");
    host->metric(ctx, "leakage_vertices_pct", 100.0 * s.leakage_share, "%");
    if (mm > 0) {
        host->metric(ctx, "transfer_distance_mean_mm", dmean * mm, "mm");
        host->metric(ctx, "transfer_distance_max_mm", dmax * mm, "mm");
    } else {
        host->metric(ctx, "transfer_distance_mean", dmean, "mesh units");
        host->metric(ctx, "transfer_distance_max", dmax, "mesh units");
    }
    host->log(ctx, HK_LOG_INFO,
              "against MakeHuman's artist weights: L1 %.4f per vertex, dominant joint agrees on "
              "%.2f %% of %u vertices, leakage mean %.4f (max %.3f, %.2f %% over 0.1); "
              "carried over %.3g mesh units at most",
              s.l1_mean, 100.0 * s.dominant_agree, nv, s.leakage_mean, s.leakage_max,
              100.0 * s.leakage_share, dmax);
    /* per reference joint: how often its vertices are dominated by it, and the worst mix-up */
    uint32_t worst_n = 0, worst_r = 0, worst_w = 0;
    for (uint32_t r = 0; r < nj; r++) {
        uint64_t tot = 0;
        for (uint32_t c = 0; c < nj; c++) {
            tot += conf[(size_t)r * nj + c];
            if (c != r && conf[(size_t)r * nj + c] > worst_n) {
                worst_n = conf[(size_t)r * nj + c];
                worst_r = r;
                worst_w = c;
            }
        }
        if (!tot)
            continue;
        char name[HK_NAME_MAX + 32];
        snprintf(name, sizeof name, "agreement_%s_pct", names[r]);
        host->metric(ctx, name, 100.0 * conf[(size_t)r * nj + r] / (double)tot, "%");
    }
    if (worst_n)
        host->log(ctx, HK_LOG_INFO,
                  "largest mix-up: %u vertices that the reference gives mostly to %s are mostly "
                  "%s's", worst_n, names[worst_r], names[worst_w]);
    st = HK_OK;
    goto done;
nomem:
    st = HK_ERR_NOMEM;
    snprintf(err, sizeof err, "out of memory");
    goto fail_st;
fail:
    st = HK_ERR_INPUT;
fail_st:
    host->error(ctx, "metrics.weights_reference: %s", err);
done:
    free(names);
    free(parents);
    free(part);
    free(rig_path);
    free(Wb);
    free(Wc);
    free(R);
    free(W);
    hk_wref_bonemap_free(&map);
    hkp_json_free(&jw);
    hkp_json_free(&jr);
    free(cpos);
    free(conf);
    return st;
}

static const hk_stage stages[] = {
    HK_STAGE("metrics.distance", "metrics", "1.0.0",
             "two-sided distance (Hausdorff, mean, RMS in mm) and colour RMS of the mesh against "
             "the reference, plus the mesh's defects and minimum-angle histogram",
             distance_opts, HK_SLOT_MESH | HK_SLOT_REFERENCE, 0, run_distance),
    HK_STAGE("metrics.deform", "metrics", "1.0.0",
             "deformation quality over the posed meshes: volume, local volume, candy wrapper, "
             "self-intersections, inverted faces; weight smoothness and locality",
             hk_metrics_deform_opts,
             HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS | HK_SLOT_POSES, 0,
             hk_metrics_deform_run),
    HK_STAGE("metrics.weights_reference", "metrics", "1.0.0",
             "skin weights against MakeHuman's artist weights carried from the body's clean.ply: "
             "L1 difference, dominant-joint agreement, leakage across body parts",
             wref_opts, HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS, 0, run_wref),
};

HK_PLUGIN_DEFINE("hanimkit-metrics", "1.0.0", stages)
