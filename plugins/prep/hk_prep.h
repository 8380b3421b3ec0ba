/* Algorithm cores of the prep plugin (clean.mesh and orient.landmarks), over plain arrays so the
 * tests call them without a host. */
#ifndef HK_PREP_H
#define HK_PREP_H

#include <hanimkit/hanimkit.h>

#include "hk_diag.h"
#include "hk_mesh_alloc.h"

#include <stddef.h>
#include <stdint.h>

#include "hk_cancel.h"

/* ---- clean ------------------------------------------------------------------------------- */
typedef struct hkp_clean_params {
    double merge_tolerance;  /* vertices closer than this are merged (<= 0: exact duplicates) */
    int merge_relative;      /* tolerance is a fraction of the bounding-box diagonal */
    double min_component_area_fraction; /* remove components below this x largest area */
    double min_component_face_fraction; /* ... or below this x largest face count */
    int keep_largest_only;
    int fix_nonmanifold;     /* repair non-manifold edges and bow-tie vertices */
    int orient;              /* make the winding consistent and outward */
    const hkp_cancel *cancel; /* polled between the repairs (HK_ERR_CANCELLED); NULL: never */
} hkp_clean_params;

void hkp_clean_params_default(hkp_clean_params *p);

typedef struct hkp_clean_stats {
    double merge_distance; /* the absolute tolerance used, mesh units */
    uint32_t merged_vertices;
    uint32_t degenerate_faces;
    uint32_t duplicate_faces;
    uint32_t nonmanifold_edges_fixed;
    uint32_t nonmanifold_faces_removed;
    uint32_t debris_components;
    uint32_t debris_faces;
    uint32_t nonmanifold_vertices_fixed; /* bow-tie vertices split */
    uint32_t vertices_added;             /* copies made by those splits */
    uint32_t flipped_faces;              /* faces whose final winding differs from the input */
    uint32_t orientation_conflicts;      /* edges left inconsistent (non-orientable part) */
    uint32_t normals_flipped;
    uint32_t unreferenced_vertices;      /* dropped: no face uses them (merged ones excluded) */
    uint32_t components;                 /* edge-connected components in the result */
} hkp_clean_stats;

/* Runs every repair (see README.md for the order and the methods) on a const view of the input
 * (normals and colours as its flags say). The result, with the input's normals and colours
 * carried along, is one mesh asked from alloc once its counts are known, into *out. Returns
 * HK_OK, HK_ERR_INPUT (with diag naming the element: an index out of range or a non-finite
 * coordinate), or HK_ERR_NOMEM. *out is set only on HK_OK. */
hk_status hkp_clean_mesh(const hk_mesh *in, const hkp_clean_params *p, const hkp_mesh_alloc *alloc,
                        hk_mesh **out, hkp_clean_stats *stats, hkp_diag *diag);

/* ---- orient ------------------------------------------------------------------------------ */
typedef enum hkp_orient_units { HK_UNITS_AUTO = 0, HK_UNITS_M = 1, HK_UNITS_MM = 2 } hkp_orient_units;
typedef enum hkp_orient_floor { HK_FLOOR_MESH = 0, HK_FLOOR_LANDMARKS = 1 } hkp_orient_floor;

typedef struct hkp_orient_params {
    hkp_orient_units units;    /* the mesh's units */
    double landmark_to_m;     /* scale of the landmark coordinates to metres (0.001 for .lnd) */
    hkp_orient_floor floor;
    const hkp_cancel *cancel;  /* polled between the passes over the vertices; NULL: never */
} hkp_orient_params;

typedef struct hkp_orient_result {
    double rotation[9];          /* row-major: rows are the subject's left, up and front */
    double mesh_scale;           /* mesh units -> metres */
    double landmark_scale;       /* landmark units -> metres */
    double mesh_transform[16];   /* row-major 4x4: input mesh point -> H-Anim frame, metres */
    double landmark_transform[16];
    int mesh_units_mm;           /* 1 when the mesh was found (or said) to be in mm */
    double median_landmark_distance; /* metres, landmark to nearest vertex, after scaling */
    double alt_median_distance;  /* the same for the rejected unit (auto only, else NaN) */
    uint32_t up_points;          /* head and foot points that made the up axis */
    uint32_t left_pairs;         /* Lt./Rt. pairs that made the left axis */
    uint32_t front_votes, front_votes_agree;
    double tilt_deg;             /* angle between the raw left axis and the plane normal to up */
} hkp_orient_result;

/* Computes the frame from the landmarks alone (mesh vertices only for the unit check and the
 * floor). lm: count landmarks with canonical names; absent ones lack HK_LANDMARK_PRESENT.
 * Returns HK_OK, HK_ERR_INPUT with err explaining which landmarks are missing, or
 * HK_ERR_CANCELLED when p->cancel said stop. */
hk_status hkp_orient_compute(const hk_landmark *lm, uint32_t count, const double *positions,
                            uint32_t vertex_count, const hkp_orient_params *p,
                            hkp_orient_result *r, hkp_diag *diag);

/* Applies a row-major 4x4 affine transform to n points (3 doubles each), in place. */
void hkp_orient_apply_points(const double m[16], double *pts, uint32_t n);
/* Rotates n unit normals (3 floats each) by the row-major 3x3 rotation, in place. */
void hkp_orient_apply_normals(const double rot[9], float *normals, uint32_t n);

#endif
