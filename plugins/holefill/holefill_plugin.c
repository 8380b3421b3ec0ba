/* The holefill plugin: holefill.liepa, holefill.volumetric and colour.transfer. Thin wrappers
 * over hk_holefill.h. */
#include <hanimkit/hanimkit_plugin.h>

#include "hk_cancel_host.h"

#include "hk_holefill.h"
#include "hk_measure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Mesh units per metre, from meta units.mesh, else hkp_units_guess (unknown counts as metres). */
static double hkp_units_per_m(hk_ctx *ctx, const hk_host *host, const hk_mesh *m)
{
    const char *u = host->meta_get(ctx, "units.mesh");
    if (u && strcmp(u, "mm") == 0)
        return 1000.0;
    if (u && strcmp(u, "m") == 0)
        return 1.0;
    return strcmp(hkp_units_guess(m), "mm") == 0 ? 1000.0 : 1.0;
}

/* ---- holefill.liepa ------------------------------------------------------------------------ */

static const hk_option_spec hkp_liepa_opt[] = {
    HK_OPTION_INT("max_hole_edges", "1000000", 3, 1e9, "loops with more boundary edges stay open"),
    HK_OPTION_DOUBLE("max_hole_diameter", "0", 0, 1e12,
                     "loops wider than this (mesh units) stay open; 0 = no limit"),
    HK_OPTION_DOUBLE("density", "1.4142135623730951", 0, 100,
                     "Liepa's refinement factor alpha; 0 = no refinement"),
    HK_OPTION_ENUM("fairing", "biharmonic", "none|harmonic|biharmonic|triharmonic",
                   "fairing of the new vertices"),
    HK_OPTION_ENUM("weights", "cotangent", "uniform|cotangent", "Laplacian weights for fairing"),
    HK_OPTION_INT("dp_max", "800", 8, 1500,
                  "loops longer than this are cut by chords before the O(n^3) triangulation"),
    HK_OPTION_INT("exact_max", "100", 3, 1500,
                  "longer loops: the programme restricted to Delaunay chords first"),
    HK_OPTION_INT("delaunay_hops", "3", 1, 10,
                  "restricted programme: chords within this Delaunay graph distance"),
    HK_OPTION_INT("fair_iterations", "5", 1, 20,
                  "fairing solves, each with cotangent weights from the previous result"),
    HK_OPTION_DOUBLE("fair_tolerance", "0", 0, 1e12,
                     "stop refitting once no new vertex moves more (mesh units); 0 = off"),
    HK_OPTION_BOOL("fair_curvature", "false",
                   "biharmonic refits keep the mean curvature measured around the hole"),
    HK_OPTION_ENUM("fair_areas", "barycentric", "barycentric|mixed",
                   "vertex areas M of the fairing operator (mixed: Meyer's Voronoi, as CGAL)"),
    HK_OPTION_DOUBLE("island_fraction", "0.01", 0, 1,
                     "open components below this x the largest area are removed before filling"),
    HK_OPTION_ENUM("floor_up", "auto", "auto|none|x|y|z",
                   "up axis of a body standing on a platform (auto: +y in the H-Anim frame of "
                   "orient.landmarks, else none): patches rest on the floor"),
    HK_OPTION_DOUBLE("floor_band_mm", "4", 0, 1000,
                     "the scanner's blind band above the platform: new vertices stay above the "
                     "lowest input vertex minus this"),
};

static hk_status hkp_liepa_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_mesh *m = body->mesh;
    if (!m)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the body has no mesh");
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    o.max_hole_edges = (uint32_t)host->opt_int(ctx, "max_hole_edges");
    o.max_hole_diameter = host->opt_double(ctx, "max_hole_diameter");
    o.density = host->opt_double(ctx, "density");
    const char *f = host->opt_string(ctx, "fairing");
    o.fairing = strcmp(f, "none") == 0          ? HK_FAIR_NONE
                : strcmp(f, "harmonic") == 0    ? HK_FAIR_HARMONIC
                : strcmp(f, "triharmonic") == 0 ? HK_FAIR_TRIHARMONIC
                                                : HK_FAIR_BIHARMONIC;
    o.weights = strcmp(host->opt_string(ctx, "weights"), "uniform") == 0 ? HK_WEIGHTS_UNIFORM
                                                                          : HK_WEIGHTS_COTANGENT;
    o.dp_max = (uint32_t)host->opt_int(ctx, "dp_max");
    o.exact_max = (uint32_t)host->opt_int(ctx, "exact_max");
    o.delaunay_hops = (uint32_t)host->opt_int(ctx, "delaunay_hops");
    o.fair_iterations = (uint32_t)host->opt_int(ctx, "fair_iterations");
    o.fair_tolerance = host->opt_double(ctx, "fair_tolerance");
    o.fair_curvature = host->opt_bool(ctx, "fair_curvature");
    o.fair_areas = strcmp(host->opt_string(ctx, "fair_areas"), "mixed") == 0
                       ? HK_AREAS_MIXED
                       : HK_AREAS_BARYCENTRIC;
    o.island_fraction = host->opt_double(ctx, "island_fraction");
    const char *up = host->opt_string(ctx, "floor_up");
    const char *frame = host->meta_get(ctx, "frame");
    int axis = strcmp(up, "x") == 0   ? 0
               : strcmp(up, "y") == 0 ? 1
               : strcmp(up, "z") == 0 ? 2
               : strcmp(up, "auto") == 0 && frame && strcmp(frame, "hanim") == 0 ? 1
                                                                                   : -1;
    if (axis >= 0) {
        o.floor_up[axis] = 1;
        o.floor_band = host->opt_double(ctx, "floor_band_mm") * hkp_units_per_m(ctx, host, m) / 1000;
    }
    if (host->progress(ctx, 0.0))
        return HK_ERR_CANCELLED;
    hkp_liepa_stats st;
    hkp_cancel_host ch;
    o.cancel = hkp_cancel_from_host(&ch, host, ctx);
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_host_ref ref = {ctx, host};
    hkp_mesh_alloc alloc = {hkp_mesh_new_host, &ref, NULL};
    hk_mesh *om;
    hk_status rc = hkp_liepa_fill(m, &o, &alloc, &om, NULL, &st, &dg);
    if (rc == HK_ERR_CANCELLED)
        return HK_ERR_CANCELLED;
    if (rc)
        HK_FAIL(host, ctx, rc, "%s", dg.err);
    body->mesh = om;
    char buf[32];
    snprintf(buf, sizeof buf, "%u", st.first_new_vertex);
    host->meta_set(ctx, "holefill.first_new_vertex", buf);
    host->metric(ctx, "holes_filled", st.holes_filled, "holes");
    host->metric(ctx, "holes_left", st.holes_left, "holes");
    host->metric(ctx, "patches", st.holes_filled, "patches");
    host->metric(ctx, "new_vertices", st.new_vertices, "vertices");
    host->metric(ctx, "new_triangles", st.new_triangles, "triangles");
    host->metric(ctx, "max_patch_edges", st.max_patch_edges, "edges");
    host->metric(ctx, "chord_splits", st.chord_splits, "chords");
    host->metric(ctx, "restricted_loops", st.restricted_loops, "loops");
    host->metric(ctx, "restricted_fallbacks", st.restricted_fallbacks, "loops");
    host->metric(ctx, "islands_removed", st.islands_removed, "components");
    host->metric(ctx, "floor_pinned", st.floor_pinned, "vertices");
    host->log(ctx, HK_LOG_INFO,
              "liepa: %u loops, %u filled (largest %u edges), %u left open; +%u vertices, +%u "
              "triangles; %u islands removed (%u triangles), %u chord splits",
              st.loops, st.holes_filled, st.max_patch_edges, st.holes_left, st.new_vertices,
              st.new_triangles, st.islands_removed, st.island_triangles, st.chord_splits);
    if (st.floor_pinned)
        host->log(ctx, HK_LOG_INFO, "liepa: %u new vertices moved up onto the floor plane",
                  st.floor_pinned);
    if (st.forced_chords)
        host->log(ctx, HK_LOG_WARN, "liepa: %u loops needed a chord that repeats an edge",
                  st.forced_chords);
    host->progress(ctx, 1.0);
    return HK_OK;
}

/* ---- holefill.volumetric ------------------------------------------------------------------- */

static const hk_option_spec hkp_vol_opt[] = {
    HK_OPTION_DOUBLE("voxel", "0", 0, 1e9, "grid spacing in mesh units; 0 = 4 mm"),
    HK_OPTION_BOOL("keep_original", "true",
                   "keep the scan's triangles and patch only the holes (else output the "
                   "extracted surface)"),
    HK_OPTION_DOUBLE("reproject", "-1", -1, 1e9,
                     "keep_original false: snap extracted vertices to the scan within this "
                     "distance (mesh units); -1 = one voxel, 0 = off"),
    HK_OPTION_INT("iterations", "40", 1, 100000, "Gauss-Seidel sweeps per grid level"),
    HK_OPTION_INT("max_voxels", "80000000", 1000, 2e9, "refuse larger grids"),
};

static hk_status hkp_vol_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_mesh *m = body->mesh;
    if (!m)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the body has no mesh");
    double upm = hkp_units_per_m(ctx, host, m);
    hkp_volfill_opts o;
    hkp_volfill_opts_default(&o, upm);
    double vx = host->opt_double(ctx, "voxel");
    if (vx > 0)
        o.voxel = vx;
    o.keep_original = host->opt_bool(ctx, "keep_original");
    double rp = host->opt_double(ctx, "reproject");
    o.reproject = rp < 0 ? o.voxel : rp;
    o.diffusion_iterations = (uint32_t)host->opt_int(ctx, "iterations");
    o.max_voxels = (uint64_t)host->opt_int(ctx, "max_voxels");
    hkp_volfill_stats st;
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_host_ref ref = {ctx, host};
    hkp_mesh_alloc alloc = {hkp_mesh_new_host, &ref, NULL};
    hk_mesh *om;
    hk_status rc = hkp_volfill(m, &o, &alloc, &om, &st, &dg);
    if (rc)
        HK_FAIL(host, ctx, rc, "%s", dg.err);
    uint32_t first_new = o.keep_original ? m->vertex_count : 0;
    body->mesh = om;
    char buf[32];
    snprintf(buf, sizeof buf, "%u", first_new);
    host->meta_set(ctx, "holefill.first_new_vertex", buf);
    host->metric(ctx, "grid_samples", (double)st.grid[0] * st.grid[1] * st.grid[2], "samples");
    host->metric(ctx, "unknown_fraction",
                 (double)st.unknown_voxels / (double)(st.known_voxels + st.unknown_voxels), "");
    host->metric(ctx, "iso_triangles", st.iso_triangles, "triangles");
    host->metric(ctx, "new_triangles", st.patch_triangles, "triangles");
    host->metric(ctx, "seconds", st.seconds_sdf + st.seconds_diffuse + st.seconds_extract +
                                     st.seconds_stitch, "s");
    host->log(ctx, HK_LOG_INFO,
              "volumetric: grid %u x %u x %u at %g, sdf %.2f s, diffusion %.2f s, extraction "
              "%.2f s, stitch %.2f s; %u extracted triangles",
              st.grid[0], st.grid[1], st.grid[2], o.voxel, st.seconds_sdf, st.seconds_diffuse,
              st.seconds_extract, st.seconds_stitch, st.iso_triangles);
    return HK_OK;
}

/* ---- colour.transfer ----------------------------------------------------------------------- */

static const hk_option_spec hkp_col_opt[] = {
    HK_OPTION_ENUM("method", "harmonic", "nearest|harmonic",
                   "nearest: colour of the nearest scan vertex; harmonic: Laplace interpolation "
                   "of each patch's boundary colours"),
    HK_OPTION_DOUBLE("tolerance_mm", "0.5", 0, 1e6,
                     "vertices farther than this from the reference surface are new"),
};

static hk_status hkp_col_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hk_mesh *m = body->mesh, *r = body->reference;
    if (!m || !r)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "needs a mesh and a reference mesh");
    if (!(r->flags & HK_MESH_COLORS) || !r->colors)
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "the reference mesh has no colours to transfer");
    if (!(m->flags & HK_MESH_COLORS) || !m->colors) {
        hk_mesh *c = host->mesh_new(ctx, m->vertex_count, m->triangle_count, HK_MESH_COLORS);
        if (!c)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
        memcpy(c->positions, m->positions, 3 * (size_t)m->vertex_count * sizeof(double));
        memcpy(c->triangles, m->triangles, 3 * (size_t)m->triangle_count * sizeof(uint32_t));
        memset(c->colors, 128, 3 * (size_t)m->vertex_count);
        body->mesh = m = c;
    }
    double tol = host->opt_double(ctx, "tolerance_mm") * hkp_units_per_m(ctx, host, m) / 1000.0;
    uint8_t *is_new = calloc((size_t)m->vertex_count + 1, 1);
    if (!is_new)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    int64_t n = hkp_mark_far_vertices(m, r, tol, is_new);
    if (n < 0) {
        free(is_new);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    }
    /* each step is one pass (a search per vertex, or a solve): poll between them */
    if (host->cancelled(ctx)) {
        free(is_new);
        return HK_ERR_CANCELLED;
    }
    int harmonic = strcmp(host->opt_string(ctx, "method"), "harmonic") == 0;
    hkp_diag dg = {{0}, NULL, NULL};
    /* Nearest first in both methods: vertices the harmonic solve cannot reach keep it. */
    hk_status rc = hkp_colour_nearest(m, r, is_new);
    if (rc == HK_OK && host->cancelled(ctx)) {
        free(is_new);
        return HK_ERR_CANCELLED;
    }
    if (rc == 0 && harmonic)
        rc = hkp_colour_harmonic(m, is_new, &dg);
    free(is_new);
    if (rc)
        HK_FAIL(host, ctx, rc, "%s", dg.err[0] ? dg.err : "failed");
    host->metric(ctx, "recoloured_vertices", (double)n, "vertices");
    return HK_OK;
}

/* What each stage reports (ABI 1.2): experiments check names against these and sort by them. */
static const hk_metric_spec hkp_liepa_metrics[] = {
    HK_METRIC("holes_filled", UNSAID, "holes", "boundary loops closed"),
    HK_METRIC("holes_left", LOWER, "holes", "boundary loops still open"),
    HK_METRIC("patches", UNSAID, "patches", "patches made (one per filled loop)"),
    HK_METRIC("new_vertices", UNSAID, "vertices", "vertices added by refinement"),
    HK_METRIC("new_triangles", UNSAID, "triangles", "triangles added"),
    HK_METRIC("max_patch_edges", UNSAID, "edges", "boundary edges of the largest hole"),
    HK_METRIC("chord_splits", UNSAID, "chords", "loops longer than dp_max cut by a chord"),
    HK_METRIC("restricted_loops", UNSAID, "loops", "loops solved over Delaunay candidates"),
    HK_METRIC("restricted_fallbacks", UNSAID, "loops", "of those, solved in full after all"),
    HK_METRIC("islands_removed", UNSAID, "components", "small open islands deleted first"),
};
static const hk_metric_spec hkp_vol_metrics[] = {
    HK_METRIC("grid_samples", UNSAID, "samples", "voxels of the distance grid"),
    HK_METRIC("unknown_fraction", UNSAID, "", "share of voxels whose sign diffusion decided"),
    HK_METRIC("iso_triangles", UNSAID, "triangles", "triangles extracted from the grid"),
    HK_METRIC("new_triangles", UNSAID, "triangles", "triangles added to the mesh as patches"),
    HK_METRIC("seconds", LOWER, "s", "distance field, diffusion, extraction and stitching"),
};
static const hk_metric_spec hkp_col_metrics[] = {
    HK_METRIC("recoloured_vertices", UNSAID, "vertices", "vertices given a colour"),
};

static const hk_stage hkp_holefill_stages[] = {
    HK_STAGE_M("holefill.liepa", "holefill", "1.0.0",
               "fill holes: minimum-weight triangulation, refinement, biharmonic fairing (Liepa "
               "2003)",
               hkp_liepa_opt, HK_SLOT_MESH, HK_SLOT_MESH, hkp_liepa_run, hkp_liepa_metrics),
    HK_STAGE_M("holefill.volumetric", "holefill", "1.0.0",
               "fill holes by signed-distance diffusion and marching tetrahedra (Davis et al. "
               "2002)",
               hkp_vol_opt, HK_SLOT_MESH, HK_SLOT_MESH, hkp_vol_run, hkp_vol_metrics),
    HK_STAGE_M("colour.transfer", "colour", "1.0.0",
               "colour new or moved vertices from the reference scan (nearest or harmonic)",
               hkp_col_opt, HK_SLOT_MESH | HK_SLOT_REFERENCE, HK_SLOT_MESH, hkp_col_run,
               hkp_col_metrics),
};

HK_PLUGIN_DEFINE("hanimkit-holefill", "1.0.0", hkp_holefill_stages)
