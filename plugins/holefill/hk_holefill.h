/* hk_holefill: algorithm cores of the hanimkit-holefill plugin, plain functions over const
 * hk_mesh views that write their result into a mesh the caller allocates (hk_mesh_alloc.h: the
 * host's in a stage, malloc'd in the tests and the benchmark), no hk_host otherwise.
 *
 *  - hkp_liepa_fill: Liepa 2003 hole filling (minimum-weight triangulation, density-controlled
 *    refinement with edge relaxation, harmonic / biharmonic fairing).
 *  - hkp_volfill: volumetric filling after Davis et al. 2002 (narrow-band signed distance,
 *    diffusion into unobserved space, marching tetrahedra).
 *  - hk_colour_*: colour of new or changed vertices (nearest reference vertex, harmonic).
 * Functions return an hk_status, with diag->err set on failure (hk_diag.h). */
#ifndef HK_HOLEFILL_H
#define HK_HOLEFILL_H

#include "hk_diag.h"
#include "hk_mesh_alloc.h"

#include <stddef.h>
#include <stdint.h>

#include "hk_cancel.h"

/* ---- Liepa ------------------------------------------------------------------------------- */
typedef enum {
    HK_FAIR_NONE = 0,
    HK_FAIR_HARMONIC = 1,
    HK_FAIR_BIHARMONIC = 2,
    HK_FAIR_TRIHARMONIC = 3 /* (L M^-1)^2 L x = 0: three fixed rings, curvature variation too */
} hkp_fair_mode;
typedef enum { HK_WEIGHTS_UNIFORM = 0, HK_WEIGHTS_COTANGENT = 1 } hkp_weight_mode;
/* Lumped vertex areas M: a third of each triangle, or Meyer et al.'s mixed Voronoi areas (as
 * CGAL's fairing) */
typedef enum { HK_AREAS_BARYCENTRIC = 0, HK_AREAS_MIXED = 1 } hkp_area_mode;

typedef struct hkp_liepa_opts {
    uint32_t max_hole_edges;  /* loops with more edges stay open */
    double max_hole_diameter; /* loops wider than this (mesh units) stay open; 0 = no limit */
    double density;           /* refinement factor alpha (Liepa: sqrt 2); 0 = no refinement */
    hkp_fair_mode fairing;
    hkp_weight_mode weights;
    uint32_t dp_max;          /* loops longer than this are split by chords first (>= 8) */
    uint32_t exact_max;       /* longer loops: programme restricted to Delaunay chords first */
    uint32_t delaunay_hops;   /* restricted chords: within this Delaunay graph distance (>= 1) */
    uint32_t fair_iterations; /* fairing solves, each with weights from the previous result */
    double fair_tolerance;    /* stop refitting once no vertex moves more (mesh units; 0 = off) */
    int fair_curvature;       /* biharmonic refits keep the outside's mean curvature (0/1) */
    hkp_area_mode fair_areas;
    double island_fraction;   /* open components below this x largest area are removed first */
    /* Floor (a body standing on a platform): with floor_up a unit vector, no new vertex may lie
     * more than floor_band (mesh units) below the input's lowest vertex along floor_up: those
     * beyond are moved onto that plane after fairing (floor_up zero: off). */
    double floor_up[3];
    double floor_band;
    const uint8_t *fill_mask; /* NULL, or per input vertex: only loops whose vertices all have
                                 fill_mask[v] != 0 are filled (the rest stay open) */
    const hkp_cancel *cancel;  /* polled per hole and before fairing; NULL: never */
} hkp_liepa_opts;

void hkp_liepa_opts_default(hkp_liepa_opts *o);

typedef struct hkp_liepa_stats {
    uint32_t loops;           /* simple boundary loops found (after splitting pinched ones) */
    uint32_t holes_filled, holes_left;
    uint32_t new_vertices, new_triangles;
    uint32_t max_patch_edges; /* boundary edges of the largest filled hole */
    uint32_t chord_splits;    /* large loops cut by a chord before triangulation */
    uint32_t islands_removed, island_triangles;
    uint32_t forced_chords;   /* chords that duplicate an existing edge (no valid alternative) */
    uint32_t first_new_vertex;/* output vertices >= this are new */
    uint32_t restricted_loops;     /* loops solved in the Delaunay-restricted space */
    uint32_t restricted_fallbacks; /* loops where it had no solution (full programme) */
    uint32_t fair_solves;     /* fairing solves done (fewer than fair_iterations if converged) */
    uint32_t floor_pinned;    /* new vertices moved onto the floor plane */
    double seconds_topology, seconds_triangulation, seconds_refinement, seconds_fairing;
} hkp_liepa_stats;

/* in: a const view (its colours when its flags say so). *out: one mesh asked from alloc once
 * the counts are known (set only on HK_OK): the input's vertices (minus removed islands,
 * compacted, in order) followed by the new ones, colours when the input has them, no normals
 * (they would be stale). patch_of_triangle (may be NULL): receives a malloc'd array, one entry
 * per output triangle: the patch (0..holes_filled-1) or UINT32_MAX for input ones. */
hk_status hkp_liepa_fill(const hk_mesh *in, const hkp_liepa_opts *o, const hkp_mesh_alloc *alloc,
                        hk_mesh **out, uint32_t **patch_of_triangle, hkp_liepa_stats *st,
                        hkp_diag *diag);

/* Fairing alone (also used after volumetric filling): moves the vertices with free[v] != 0 so
 * that the Laplacian (harmonic) or bi-Laplacian (biharmonic) vanishes there, all other vertices
 * fixed. Returns 0, -1 (err: not positive definite), -2. */
hk_status hkp_fair_vertices(double *positions, uint32_t vertex_count, const uint32_t *tris,
                     uint32_t triangle_count, const uint8_t *free_vertex, hkp_fair_mode mode,
                     hkp_weight_mode weights, hkp_diag *diag);

/* The same, solved `iterations` times with cotangent weights from the previous result (the
 * symbolic factorisation is shared); stops early once a refit moves no vertex by more than
 * tolerance (mesh units; 0 = never). *solves (may be NULL) receives the solves done. */
hk_status hkp_fair_vertices_refit(double *positions, uint32_t vertex_count, const uint32_t *tris,
                           uint32_t triangle_count, const uint8_t *free_vertex, hkp_fair_mode mode,
                           hkp_weight_mode weights, uint32_t iterations, double tolerance,
                           uint32_t *solves, hkp_diag *diag);

/* All fairing parameters. curvature (biharmonic, cotangent weights only): after the first
 * solve, the refits pull the Laplacian towards the mean curvature measured on the ring outside
 * the patch and interpolated harmonically across it, along the current normal (Schneider &
 * Kobbelt 2001), so large curved holes do not come out flat. */
typedef struct hkp_fair_params {
    hkp_fair_mode mode;
    hkp_weight_mode weights;
    uint32_t iterations; /* solves (>= 1) */
    double tolerance;    /* as in hkp_fair_vertices_refit */
    int curvature;
    hkp_area_mode areas;
} hkp_fair_params;

/* hkp_fair_vertices_refit with every parameter; curvature needs the triangles one ring beyond
 * the free vertices' two rings (the outer ring's one-rings). */
hk_status hkp_fair_vertices_ex(double *positions, uint32_t vertex_count, const uint32_t *tris,
                        uint32_t triangle_count, const uint8_t *free_vertex,
                        const hkp_fair_params *params, uint32_t *solves, hkp_diag *diag);

/* ---- volumetric -------------------------------------------------------------------------- */
typedef struct hkp_volfill_opts {
    double voxel;        /* grid spacing, mesh units (> 0) */
    int keep_original;   /* keep the scan's triangles, use the extracted surface only in holes */
    double reproject;    /* keep_original = 0: snap extracted vertices to the scan within this */
    uint32_t diffusion_iterations;
    uint64_t max_voxels; /* refuse bigger grids */
} hkp_volfill_opts;

void hkp_volfill_opts_default(hkp_volfill_opts *o, double mesh_units_per_m);

typedef struct hkp_volfill_stats {
    uint32_t grid[3];
    uint64_t known_voxels, unknown_voxels;
    uint32_t iso_vertices, iso_triangles;
    uint32_t kept_triangles, patch_triangles; /* keep_original: scan and extracted parts */
    uint32_t reprojected;
    uint32_t holes_before;
    double seconds_sdf, seconds_diffuse, seconds_extract, seconds_stitch;
} hkp_volfill_stats;

/* in and *out as hkp_liepa_fill's (keep_original 0: the extracted surface, coloured from the
 * nearest input vertex when the input has colours). */
hk_status hkp_volfill(const hk_mesh *in, const hkp_volfill_opts *o, const hkp_mesh_alloc *alloc,
                     hk_mesh **out, hkp_volfill_stats *st, hkp_diag *diag);

/* ---- colour ------------------------------------------------------------------------------ */
/* Which vertices are new: hkp_mark_far_vertices (hk_measure.h). */
/* Both recolour mesh's colours in place (it and the reference need HK_MESH_COLORS).
 * method nearest: colour of the nearest reference vertex, for the marked vertices. */
hk_status hkp_colour_nearest(hk_mesh *mesh, const hk_mesh *reference, const uint8_t *is_new);
/* method harmonic: the marked vertices get the harmonic interpolation of the colours of the
 * unmarked ones around them (Laplace solve, cotangent-free uniform weights so colours never
 * overshoot). Unmarked vertices keep their colour; those not on the reference get the nearest
 * reference colour first when refresh_known is set. */
hk_status hkp_colour_harmonic(hk_mesh *mesh, const uint8_t *is_new, hkp_diag *diag);

#endif
