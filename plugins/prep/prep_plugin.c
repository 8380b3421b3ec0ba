/* The prep plugin: clean.mesh (topology repair) and orient.landmarks (units and H-Anim frame). */
#include <hanimkit/hanimkit_plugin.h>

#include "hk_cancel_host.h"
#include "hk_prep.h"
#include <stdlib.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- clean.mesh ---------------------------------------------------------------------------- */

static const hk_option_spec hkp_clean_opts[] = {
    HK_OPTION_DOUBLE("merge_tolerance", "1e-6", 0, 1e12,
                     "merge vertices closer than this (0: exact duplicates only)"),
    HK_OPTION_ENUM("merge_tolerance_mode", "relative", "relative|absolute",
                   "relative: merge_tolerance x bounding-box diagonal; absolute: mesh units"),
    HK_OPTION_DOUBLE("min_component_area_fraction", "0.01", 0, 1,
                     "remove components with less area than this x the largest one's"),
    HK_OPTION_DOUBLE("min_component_face_fraction", "0", 0, 1,
                     "remove components with fewer faces than this x the largest one's"),
    HK_OPTION_BOOL("keep_largest_only", "false", "keep only the largest component (by area)"),
    HK_OPTION_BOOL("fix_nonmanifold", "true",
                   "repair non-manifold edges (drop extra faces) and split bow-tie vertices"),
    HK_OPTION_BOOL("orient_faces", "true", "make the winding consistent and outward"),
};

static hk_status hkp_clean_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_mesh *m = body->mesh;
    if (!m)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the body has no mesh");
    hkp_clean_params p;
    hkp_clean_params_default(&p);
    p.merge_tolerance = host->opt_double(ctx, "merge_tolerance");
    p.merge_relative = strcmp(host->opt_string(ctx, "merge_tolerance_mode"), "relative") == 0;
    p.min_component_area_fraction = host->opt_double(ctx, "min_component_area_fraction");
    p.min_component_face_fraction = host->opt_double(ctx, "min_component_face_fraction");
    hkp_cancel_host ch;
    p.cancel = hkp_cancel_from_host(&ch, host, ctx);
    p.keep_largest_only = host->opt_bool(ctx, "keep_largest_only");
    p.fix_nonmanifold = host->opt_bool(ctx, "fix_nonmanifold");
    p.orient = host->opt_bool(ctx, "orient_faces");

    hkp_host_ref ref = {ctx, host};
    hkp_mesh_alloc alloc = {hkp_mesh_new_host, &ref, NULL};
    hk_mesh *o;
    hkp_clean_stats st;
    hkp_diag dg = {{0}, NULL, NULL};
    if (host->progress(ctx, 0.0))
        return HK_ERR_CANCELLED;
    hk_status rc = hkp_clean_mesh(m, &p, &alloc, &o, &st, &dg);
    if (rc == HK_ERR_CANCELLED)
        return rc;
    if (rc != HK_OK)
        HK_FAIL(host, ctx, rc, "%s", dg.err);
    body->mesh = o;

    host->metric(ctx, "merged_vertices", st.merged_vertices, "vertices");
    host->metric(ctx, "merge_distance", st.merge_distance, "mesh units");
    host->metric(ctx, "degenerate_faces", st.degenerate_faces, "faces");
    host->metric(ctx, "duplicate_faces", st.duplicate_faces, "faces");
    host->metric(ctx, "nonmanifold_edges_fixed", st.nonmanifold_edges_fixed, "edges");
    host->metric(ctx, "nonmanifold_faces_removed", st.nonmanifold_faces_removed, "faces");
    host->metric(ctx, "debris_components", st.debris_components, "components");
    host->metric(ctx, "debris_faces", st.debris_faces, "faces");
    host->metric(ctx, "nonmanifold_vertices_fixed", st.nonmanifold_vertices_fixed, "vertices");
    host->metric(ctx, "flipped_faces", st.flipped_faces, "faces");
    host->metric(ctx, "orientation_conflicts", st.orientation_conflicts, "edges");
    host->metric(ctx, "unreferenced_vertices", st.unreferenced_vertices, "vertices");
    host->metric(ctx, "components", st.components, "components");
    host->metric(ctx, "vertices", o->vertex_count, "vertices");
    host->metric(ctx, "faces", o->triangle_count, "faces");
    host->log(ctx, HK_LOG_INFO,
              "clean: %u -> %u vertices, %u -> %u faces; merged %u, degenerate %u, duplicate %u, "
              "debris %u components (%u faces), non-manifold edges %u, bow-ties %u, flipped %u",
              m->vertex_count, o->vertex_count, m->triangle_count, o->triangle_count,
              st.merged_vertices, st.degenerate_faces, st.duplicate_faces, st.debris_components,
              st.debris_faces, st.nonmanifold_edges_fixed, st.nonmanifold_vertices_fixed,
              st.flipped_faces);
    if (st.orientation_conflicts)
        host->log(ctx, HK_LOG_WARN,
                  "clean: %u edges could not be oriented consistently (non-orientable part)",
                  st.orientation_conflicts);
    host->progress(ctx, 1.0);
    return HK_OK;
}

/* ---- orient.landmarks ---------------------------------------------------------------------- */

static const hk_option_spec hkp_orient_opts[] = {
    HK_OPTION_ENUM("units", "auto", "auto|m|mm",
                   "the mesh's units; auto finds the scale that puts the landmarks on the mesh"),
    HK_OPTION_ENUM("floor", "mesh", "mesh|landmarks",
                   "y = 0 at the lowest mesh point around the feet, or the lowest foot landmark"),
    HK_OPTION_DOUBLE("max_landmark_distance_mm", "10", 0, 1e6,
                     "fail when the landmarks lie farther than this (median, mm) from the mesh; "
                     "0 accepts any distance"),
};

static void hkp_fmt_matrix(char *buf, size_t n, const double m[16])
{
    size_t used = 0;
    for (int i = 0; i < 16 && used < n; i++)
        used += (size_t)snprintf(buf + used, n - used, i ? " %.10g" : "%.10g", m[i]);
}

static hk_status hkp_orient_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_mesh *m = body->mesh;
    hk_landmarks *L = body->landmarks;
    if (!m || !L)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "needs a mesh and landmarks");
    hkp_orient_params p;
    const char *u = host->opt_string(ctx, "units");
    p.units = strcmp(u, "m") == 0 ? HK_UNITS_M : strcmp(u, "mm") == 0 ? HK_UNITS_MM : HK_UNITS_AUTO;
    p.floor = strcmp(host->opt_string(ctx, "floor"), "landmarks") == 0 ? HK_FLOOR_LANDMARKS
                                                                      : HK_FLOOR_MESH;
    const char *lu = host->meta_get(ctx, "units.landmarks");
    if (!lu) {
        host->log(ctx, HK_LOG_INFO, "orient: units.landmarks not set, assuming mm (CAESAR .lnd)");
        p.landmark_to_m = 0.001;
    } else if (strcmp(lu, "mm") == 0) {
        p.landmark_to_m = 0.001;
    } else if (strcmp(lu, "cm") == 0) {
        p.landmark_to_m = 0.01;
    } else if (strcmp(lu, "m") == 0) {
        p.landmark_to_m = 1.0;
    } else {
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "metadata units.landmarks = \"%s\", expected m, cm or mm", lu);
    }
    hkp_cancel_host ch;
    p.cancel = hkp_cancel_from_host(&ch, host, ctx);
    hkp_orient_result r;
    hkp_diag dg = {{0}, NULL, NULL};
    hk_status rc = hkp_orient_compute(L->items, L->count, m->positions, m->vertex_count, &p, &r,
                                     &dg);
    if (rc == HK_ERR_CANCELLED)
        return rc;
    if (rc != HK_OK)
        HK_FAIL(host, ctx, rc, "%s", dg.err);
    const char *mu = host->meta_get(ctx, "units.mesh");
    const char *found = r.mesh_units_mm ? "mm" : "m";
    if (p.units == HK_UNITS_AUTO && mu && strcmp(mu, found) != 0)
        host->log(ctx, HK_LOG_WARN,
                  "orient: metadata says the mesh is in %s but the landmarks fit it in %s "
                  "(median distance %.2f mm against %.2f mm); using %s",
                  mu, found, r.median_landmark_distance * 1e3, r.alt_median_distance * 1e3, found);
    /* Landmarks from another scan, or a mesh flipped against its landmarks, orient the body
     * wrongly without any other sign: a disagreement is an error unless the user accepts it. */
    double tol_mm = host->opt_double(ctx, "max_landmark_distance_mm");
    if (tol_mm > 0 && !(r.median_landmark_distance * 1e3 <= tol_mm))
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "orient.landmarks: the landmarks lie %.1f mm (median) from the mesh, more than "
                "max_landmark_distance_mm = %g: mesh and landmarks disagree (another scan's "
                "landmarks, or the mesh turned or mirrored?); set max_landmark_distance_mm=0 "
                "to accept it",
                r.median_landmark_distance * 1e3, tol_mm);
    if (r.median_landmark_distance > 0.01)
        host->log(ctx, HK_LOG_WARN,
                  "orient: the landmarks lie %.1f mm (median) from the mesh: are they from this "
                  "scan?", r.median_landmark_distance * 1e3);

    hkp_orient_apply_points(r.mesh_transform, m->positions, m->vertex_count);
    if ((m->flags & HK_MESH_NORMALS) && m->normals)
        hkp_orient_apply_normals(r.rotation, m->normals, m->vertex_count);
    /* The reference is the same scan in the same frame: keep it aligned with the mesh so colour
     * transfer and metrics compare like with like. */
    hk_mesh *ref = body->reference;
    if (ref && ref != m) {
        hkp_orient_apply_points(r.mesh_transform, ref->positions, ref->vertex_count);
        if ((ref->flags & HK_MESH_NORMALS) && ref->normals)
            hkp_orient_apply_normals(r.rotation, ref->normals, ref->vertex_count);
    }
    double top = -INFINITY;
    for (uint32_t i = 0; i < L->count; i++)
        if (L->items[i].flags & HK_LANDMARK_PRESENT) {
            hkp_orient_apply_points(r.landmark_transform, L->items[i].point, 1);
            if (L->items[i].point[1] > top)
                top = L->items[i].point[1];
        }
    double ymax = -INFINITY;
    for (uint32_t i = 0; i < m->vertex_count; i++)
        if (m->positions[3 * (size_t)i + 1] > ymax)
            ymax = m->positions[3 * (size_t)i + 1];
    /* a signal during the passes above still ends this stage as cancelled */
    if (host->cancelled(ctx))
        return HK_ERR_CANCELLED;

    char buf[512];
    hkp_fmt_matrix(buf, sizeof buf, r.mesh_transform);
    host->meta_set(ctx, "orient.transform", buf);
    hkp_fmt_matrix(buf, sizeof buf, r.landmark_transform);
    host->meta_set(ctx, "orient.landmark_transform", buf);
    snprintf(buf, sizeof buf, "%.10g", r.mesh_scale);
    host->meta_set(ctx, "orient.scale", buf);
    host->meta_set(ctx, "orient.input_units", found);
    host->meta_set(ctx, "units.mesh", "m");
    host->meta_set(ctx, "units.landmarks", "m");
    host->meta_set(ctx, "frame", "hanim");

    host->metric(ctx, "mesh_scale", r.mesh_scale, "m per unit");
    host->metric(ctx, "landmark_distance_median_mm", r.median_landmark_distance * 1e3, "mm");
    host->metric(ctx, "left_pairs", r.left_pairs, "pairs");
    host->metric(ctx, "front_votes_agree", r.front_votes_agree, "votes");
    host->metric(ctx, "left_tilt_deg", r.tilt_deg, "deg");
    host->metric(ctx, "height_m", ymax, "m");
    host->log(ctx, HK_LOG_INFO,
              "orient: mesh in %s, %u Lt./Rt. pairs, %u/%u front votes, mesh top at %.3f m, "
              "highest landmark %.3f m",
              found, r.left_pairs, r.front_votes_agree, r.front_votes, ymax, top);
    return HK_OK;
}

/* What the stages report (ABI 1.2): counts of what cleaning fixed say nothing good or bad by
 * themselves. */
static const hk_metric_spec hkp_clean_metrics[] = {
    HK_METRIC("merged_vertices", UNSAID, "vertices", "vertices merged into others"),
    HK_METRIC("merge_distance", UNSAID, "mesh units", "the merge distance used"),
    HK_METRIC("degenerate_faces", UNSAID, "faces", "zero-area faces dropped"),
    HK_METRIC("duplicate_faces", UNSAID, "faces", "repeated faces dropped"),
    HK_METRIC("nonmanifold_edges_fixed", UNSAID, "edges", "edges made manifold"),
    HK_METRIC("nonmanifold_faces_removed", UNSAID, "faces", "faces dropped for that"),
    HK_METRIC("debris_components", UNSAID, "components", "small components dropped"),
    HK_METRIC("debris_faces", UNSAID, "faces", "their faces"),
    HK_METRIC("nonmanifold_vertices_fixed", UNSAID, "vertices", "vertices split"),
    HK_METRIC("flipped_faces", UNSAID, "faces", "faces turned outward"),
    HK_METRIC("orientation_conflicts", LOWER, "edges", "edges left inconsistently oriented"),
    HK_METRIC("unreferenced_vertices", UNSAID, "vertices", "vertices of no face dropped"),
    HK_METRIC("components", UNSAID, "components", "components left"),
    HK_METRIC("vertices", UNSAID, "vertices", "vertices left"),
    HK_METRIC("faces", UNSAID, "faces", "faces left"),
};
static const hk_metric_spec hkp_orient_metrics[] = {
    HK_METRIC("mesh_scale", UNSAID, "m per unit", "the detected unit"),
    HK_METRIC("landmark_distance_median_mm", LOWER, "mm", "median landmark-to-surface distance"),
    HK_METRIC("left_pairs", UNSAID, "pairs", "left/right landmark pairs found"),
    HK_METRIC("front_votes_agree", UNSAID, "votes", "landmarks agreeing on the front"),
    HK_METRIC("left_tilt_deg", LOWER, "deg", "tilt of the left-right axis after orienting"),
    HK_METRIC("height_m", UNSAID, "m", "height of the oriented mesh"),
};

static const hk_stage hkp_prep_stages[] = {
    HK_STAGE_M("clean.mesh", "clean", "1.0.0",
               "merge vertices, drop degenerate/duplicate faces and debris, fix non-manifold "
               "edges and vertices, orient faces outward",
               hkp_clean_opts, HK_SLOT_MESH, HK_SLOT_MESH, hkp_clean_run, hkp_clean_metrics),
    HK_STAGE_M("orient.landmarks", "orient", "1.0.0",
               "detect mesh units and move mesh and landmarks into the H-Anim frame (metres, +Y "
               "up, facing +Z) using the landmarks",
               hkp_orient_opts, HK_SLOT_MESH | HK_SLOT_LANDMARKS,
               HK_SLOT_MESH | HK_SLOT_LANDMARKS, hkp_orient_run, hkp_orient_metrics),
};

HK_PLUGIN_DEFINE("hanimkit-prep", "1.0.0", hkp_prep_stages)
