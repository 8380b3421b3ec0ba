/* hanimkit-metrics: every metrics.* stage (distance, closed, patch_error, mesh_info), thin
 * wrappers around hk_metrics.h, metrics.deform (metrics_deform.c), metrics.anthropometry
 * (metrics_anthro.c) and metrics.weights_reference (hk_wref.h: skin weights against MakeHuman's
 * artist weights). */
#include "hk_metrics.h"
#include "metrics_anthro.h"
#include "hk_cancel_host.h"
#include "hk_geom.h"
#include "hk_io.h"
#include "hk_wref.h"
#include "hkp_json.h"
#include "hkp_weights.h"
#include "metrics_deform.h"
#include "metrics_deform_ref.h"
#include "metrics_json.h"

#include <hanimkit/hanimkit_plugin.h>

#include "hk_mesh_topo.h"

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
        HK_FAIL(host, ctx, HK_ERR_INPUT, "needs both a mesh and a reference");
    hkp_distance_opts o;
    int64_t ns = host->opt_int(ctx, "samples");
    o.samples = ns > (int64_t)UINT32_MAX ? UINT32_MAX : (uint32_t)ns;
    o.seed = (uint64_t)host->opt_int(ctx, "seed");
    const char *u = host->opt_string(ctx, "units");
    o.units = (u && strcmp(u, "auto") != 0) ? u : host->meta_get(ctx, "units.mesh");
    hkp_cancel_host ch;
    o.cancel = hkp_cancel_from_host(&ch, host, ctx);
    hkp_distance_report r;
    hkp_diag dg = {{0}, NULL, NULL};
    hk_status rc = hkp_distance_compare(body->mesh, body->reference, &o, &r, &dg);
    if (rc == HK_ERR_CANCELLED)
        return rc;
    if (rc)
        HK_FAIL(host, ctx, rc, "%s", dg.err);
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

/* ---- metrics.closed ------------------------------------------------------------------------ */

static const hk_option_spec hkp_closed_opt[] = {
    HK_OPTION_BOOL("require", "false", "fail the pipeline unless the mesh is a closed 2-manifold"),
    HK_OPTION_INT("require_genus", "-1", -1, 1e9,
                  "with require: also fail unless the genus is this (-1: any)"),
};

static hk_status hkp_closed_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_mesh *m = body->mesh;
    if (!m)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the body has no mesh");
    hkp_closed_report r;
    int rc = hkp_closed_check(m, &r);
    if (rc)
        HK_FAIL(host, ctx, rc == -2 ? HK_ERR_NOMEM : HK_ERR_INPUT,
                "bad triangle index or out of memory");
    host->metric(ctx, "boundary_loops", r.boundary_loops, "loops");
    host->metric(ctx, "nonmanifold_edges", r.nonmanifold_edges, "edges");
    host->metric(ctx, "nonmanifold_vertices", r.nonmanifold_vertices, "vertices");
    host->metric(ctx, "components", r.components, "components");
    host->metric(ctx, "euler", (double)r.euler, "");
    host->metric(ctx, "genus", (double)r.genus, "");
    host->metric(ctx, "watertight", r.closed_manifold, "bool");
    host->log(ctx, HK_LOG_INFO,
              "closed: %s; %u boundary loops, %u non-manifold edges, %u bow-ties, %u components, "
              "euler %lld, genus %lld",
              r.closed_manifold ? "closed 2-manifold" : "NOT closed", r.boundary_loops,
              r.nonmanifold_edges, r.nonmanifold_vertices, r.components, (long long)r.euler,
              (long long)r.genus);
    int64_t g = host->opt_int(ctx, "require_genus");
    if (host->opt_bool(ctx, "require") && (!r.closed_manifold || (g >= 0 && r.genus != g)))
        HK_FAIL(host, ctx, HK_ERR_FAILED,
                "mesh is not a closed 2-manifold%s (boundary loops %u, "
                "non-manifold edges %u, components %u, genus %lld)",
                g >= 0 ? " of the required genus" : "", r.boundary_loops, r.nonmanifold_edges,
                r.components, (long long)r.genus);
    return HK_OK;
}

/* ---- metrics.patch_error ------------------------------------------------------------------- */

static const hk_option_spec hkp_perr_opt[] = {
    HK_OPTION_PATH("truth", NULL, "ground-truth surface (PLY), same frame and units"),
    HK_OPTION_DOUBLE("tolerance_mm", "0.5", 0, 1e6,
                     "vertices farther than this from the reference are new (patch members)"),
    HK_OPTION_INT("report_patches", "20", 0, 100000, "per-patch metrics for the largest N"),
};

static hk_status hkp_perr_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_mesh *m = body->mesh, *r = body->reference;
    if (!m || !r)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "needs a mesh and a reference");
    const char *path = host->opt_string(ctx, "truth");
    /* The truth is read through the registered reader stages (no second copy of the readers). */
    const hk_ext_mesh_reader *rd = NULL;
    if (host->struct_size >= offsetof(hk_host, get_extension) + sizeof host->get_extension)
        rd = host->get_extension(ctx, HK_EXT_MESH_READER);
    if (!rd)
        HK_FAIL(host, ctx, HK_ERR_FAILED, "the host does not offer %s to read '%s'",
                HK_EXT_MESH_READER, path);
    const hk_mesh *tm = rd->read_mesh(ctx, path);
    if (!tm)
        return HK_ERR_INPUT; /* read_mesh set the error, naming the file */
    double mm = hkp_measure_mm_scale(host->meta_get(ctx, "units.mesh"), m, NULL);
    if (mm == 0)
        mm = hkp_measure_mm_scale(NULL, m, NULL);
    uint8_t *is_new = calloc((size_t)m->vertex_count + 1, 1);
    uint32_t *label = malloc(((size_t)m->triangle_count + 1) * sizeof *label);
    hkp_patch_error pe = {0};
    hk_status st = HK_ERR_NOMEM;
    int64_t np;
    if (!is_new || !label)
        goto done;
    if (hkp_mark_far_vertices(m, r, host->opt_double(ctx, "tolerance_mm") / mm, is_new) < 0)
        goto done;
    np = hkp_patch_labels_from_new(m, is_new, label);
    if (np < 0 || hkp_patch_error_compute(m, label, (uint32_t)np, tm, &pe))
        goto done;
    host->metric(ctx, "patches", (double)np, "patches");
    host->metric(ctx, "patch_max_mm", pe.overall_max * mm, "mm");
    host->metric(ctx, "patch_rms_mm", pe.overall_rms * mm, "mm");
    int64_t want = host->opt_int(ctx, "report_patches");
    for (int64_t k = 0; k < want && k < np; k++) {
        /* the k-th largest patch by sample count */
        uint32_t best = UINT32_MAX;
        for (uint32_t p = 0; p < (uint32_t)np; p++)
            if (pe.vertices[p] && (best == UINT32_MAX || pe.vertices[p] > pe.vertices[best]))
                best = p;
        if (best == UINT32_MAX)
            break;
        char name[64];
        snprintf(name, sizeof name, "patch%lld_max_mm", (long long)k);
        host->metric(ctx, name, pe.max[best] * mm, "mm");
        snprintf(name, sizeof name, "patch%lld_rms_mm", (long long)k);
        host->metric(ctx, name, pe.rms[best] * mm, "mm");
        pe.vertices[best] = 0;
    }
    host->log(ctx, HK_LOG_INFO, "patch error: %lld patches, max %.3f mm, rms %.3f mm",
              (long long)np, pe.overall_max * mm, pe.overall_rms * mm);
    st = HK_OK;
done:
    hkp_patch_error_free(&pe);
    free(is_new);
    free(label);
    if (st != HK_OK)
        HK_FAIL(host, ctx, st, "out of memory");
    return HK_OK;
}

/* ---- metrics.mesh_info --------------------------------------------------------------------- */

static int hkp_cmp_desc_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? 1 : x > y ? -1 : 0;
}

/* What `hanimkit info` shows about a mesh: a units guess, components, holes, manifoldness. */
static hk_status hkp_mesh_info_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *m = body->mesh;
    hkp_mesh_topo t;
    uint32_t bad = 0;
    int rc = hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, &bad);
    if (rc == -1)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "triangle %u has an out-of-range vertex", bad);
    if (rc != 0)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory building the topology");
    hkp_topo_summary sum;
    hkp_topo_loops loops = {0};
    if (hkp_topo_summarize(&t, &sum) != 0 || hkp_topo_boundary_loops(&t, &loops) != 0) {
        hkp_topo_free(&t);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory summarising the topology");
    }
    double extent = hkp_mesh_extent(m);
    const char *guess = hkp_units_guess(m), *units = guess[0] ? guess : "unknown";
    const char *known = host->meta_get(ctx, "units.mesh");
    host->meta_set(ctx, "info.units_guess", known ? known : units);
    host->metric(ctx, "extent", extent, known ? known : units);
    host->metric(ctx, "components", sum.components_by_edge, "components");
    host->metric(ctx, "boundary_loops", sum.boundary_loops, "holes");
    host->metric(ctx, "boundary_edges", sum.boundary_edges, "edges");
    host->metric(ctx, "nonmanifold_edges", sum.nonmanifold_edges, "edges");
    host->metric(ctx, "nonmanifold_vertices", sum.nonmanifold_vertices, "vertices");
    host->metric(ctx, "inconsistent_edges", sum.inconsistent_edges, "edges");
    host->metric(ctx, "degenerate_triangles", sum.degenerate_triangles, "triangles");
    host->metric(ctx, "unreferenced_vertices", sum.vertices - sum.referenced_vertices,
                 "vertices");
    host->metric(ctx, "euler", (double)sum.euler, "");
    /* The largest holes by edge count; the rest are in boundary_edges. */
    uint32_t *sizes = malloc(((size_t)loops.count + 1) * sizeof *sizes);
    if (sizes) {
        for (uint32_t i = 0; i < loops.count; i++)
            sizes[i] = loops.offset[i + 1] - loops.offset[i];
        qsort(sizes, loops.count, sizeof *sizes, hkp_cmp_desc_u32);
        uint32_t shown = loops.count < 10 ? loops.count : 10;
        for (uint32_t i = 0; i < shown; i++) {
            char name[32];
            snprintf(name, sizeof name, "hole_%02u_edges", i + 1);
            host->metric(ctx, name, sizes[i], "edges");
        }
        free(sizes);
    }
    hkp_topo_loops_free(&loops);
    hkp_topo_free(&t);
    return HK_OK;
}

/* ---- metrics.weights_reference ----------------------------------------------------------- */

static const hk_option_spec wref_opts[] = {
    HKP_MAKEHUMAN_FILE_OPTIONS
};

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
    hkp_wref_bonemap map;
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
    int rc = hkp_metrics_json_file(rig_path, &jr, err, sizeof err);
    if (!rc)
        rc = hkp_metrics_json_file(wpath, &jw, err, sizeof err);
    if (rc) {
        if (rc == -2)
            goto nomem;
        goto fail;
    }
    char e2[400] = "";
    rc = hkp_wref_map_bones(&jr, names, nj, &map, e2, sizeof e2);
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
    if (hkp_wref_base_weights(&jw, wpath, &map, nj, Wb, err, sizeof err))
        goto fail;
    rc = hkp_wref_subdivided(Wb, HK_WREF_BASE_VERTICES, nj, cv, clean->triangles,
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
        if (!hkp_m4_parse(tm, M)) {
            snprintf(err, sizeof err, "metadata orient.transform: expected 16 numbers");
            goto fail;
        }
        for (uint32_t i = 0; i < cv; i++) {
            double *p = cpos + 3 * (size_t)i, q[3];
            hkp_m4_mul_point(q, M, p);
            memcpy(p, q, sizeof q);
        }
    }
    double dmax, dmean;
    hkp_cancel_host ch;
    rc = hkp_wref_transfer(Wc, nj, cpos, cv, clean->triangles, clean->triangle_count,
                          m->positions, nv, R, &dmax, &dmean, hkp_cancel_from_host(&ch, host, ctx));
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
    hkp_wref_parts(names, parents, nj, part);
    hkp_wref_scores s;
    conf = calloc((size_t)nj * nj + 1, sizeof *conf);
    if (!conf)
        goto nomem;
    hkp_wref_score(W, R, nv, nj, part, &s, conf);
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
    hkp_wref_bonemap_free(&map);
    hkp_json_free(&jw);
    hkp_json_free(&jr);
    free(cpos);
    free(conf);
    return st;
}

/* What metrics.closed and metrics.patch_error report (ABI 1.2). */
static const hk_metric_spec closed_metrics[] = {
    HK_METRIC("boundary_loops", LOWER, "loops", "holes left"),
    HK_METRIC("nonmanifold_edges", LOWER, "edges", "edges with more than two faces"),
    HK_METRIC("nonmanifold_vertices", LOWER, "vertices", "vertices whose fan is not a disc"),
    HK_METRIC("components", UNSAID, "components", "connected components"),
    HK_METRIC("euler", UNSAID, "", "V - E + F"),
    HK_METRIC("genus", UNSAID, "", "handles, when closed"),
    HK_METRIC("watertight", HIGHER, "bool", "1 when the mesh is a closed 2-manifold"),
};
static const hk_metric_spec perr_metrics[] = {
    HK_METRIC("patches", UNSAID, "patches", "patches found (triangles touching new vertices)"),
    HK_METRIC("patch_max_mm", LOWER, "mm", "largest distance of a patch sample to the truth"),
    HK_METRIC("patch_rms_mm", LOWER, "mm", "RMS distance of the patch samples to the truth"),
    HK_METRIC("patch*_max_mm", LOWER, "mm", "the same for the K-th largest patch"),
    HK_METRIC("patch*_rms_mm", LOWER, "mm", "the same for the K-th largest patch"),
};

static const hk_stage stages[] = {
    HK_STAGE("metrics.distance", "metrics", "1.0.0",
             "two-sided distance (Hausdorff, mean, RMS in mm) and colour RMS of the mesh against "
             "the reference, plus the mesh's defects and minimum-angle histogram",
             distance_opts, HK_SLOT_MESH | HK_SLOT_REFERENCE, 0, run_distance),
    HK_STAGE("metrics.deform", "metrics", "1.0.0",
             "deformation quality over the posed meshes: volume, local volume, candy wrapper, "
             "self-intersections, inverted faces; weight smoothness and locality",
             hkp_metrics_deform_opts,
             HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS | HK_SLOT_POSES, 0,
             hkp_metrics_deform_run),
    HK_STAGE_M("metrics.closed", "metrics", "1.0.0",
               "report whether the mesh is a closed 2-manifold: loops, non-manifold edges, "
               "components, Euler characteristic, genus",
               hkp_closed_opt, HK_SLOT_MESH, 0, hkp_closed_run, closed_metrics),
    HK_STAGE_M("metrics.patch_error", "metrics", "1.0.0",
               "distance of filled patches to a ground-truth surface, per patch and overall (mm)",
               hkp_perr_opt, HK_SLOT_MESH | HK_SLOT_REFERENCE, 0, hkp_perr_run, perr_metrics),
    HK_STAGE_NOOPT("metrics.mesh_info", "metrics", "1.0.0",
                   "units guess, components, holes (boundary loops, largest first) and "
                   "non-manifold counts of the mesh",
                   HK_SLOT_MESH, 0, hkp_mesh_info_run),
    HK_STAGE("metrics.anthropometry", "metrics", "1.1.0",
             "body measurements from the mesh and its CAESAR landmarks: stature, chest, waist and "
             "hip girths (tape and section loop), arm length, crotch height, volume, area",
             hkp_metrics_anthro_opts, HK_SLOT_MESH | HK_SLOT_LANDMARKS, 0, hkp_metrics_anthro_run),
    HK_STAGE("metrics.weights_reference", "metrics", "1.0.0",
             "skin weights against MakeHuman's artist weights carried from the body's clean.ply: "
             "L1 difference, dominant-joint agreement, leakage across body parts",
             wref_opts, HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS, 0, run_wref),
    HK_STAGE("metrics.deform_reference", "metrics", "1.0.0",
             "the posed meshes against the same poses skinned with MakeHuman's artist weights: "
             "vertex distance mean, 95th percentile, max (mm)",
             hkp_deform_ref_opts,
             HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS | HK_SLOT_POSES, 0,
             hkp_deform_ref_run),
};

HK_PLUGIN_DEFINE("hanimkit-metrics", "1.0.0", stages)
