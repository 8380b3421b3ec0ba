/* metrics.anthropometry core: body measurements from a closed mesh and its CAESAR landmarks
 * (definitions in docs/metrics.md#body-measurements-metricsanthropometry). Lengths are in mesh
 * units; the stage converts. */
#ifndef HK_ANTHRO_H
#define HK_ANTHRO_H

#include "hk_diag.h"

#include <hanimkit/hanimkit.h>

#include <stddef.h>
#include <stdint.h>

/* One horizontal cross-section (plane y = height) of a mesh. */
typedef struct hkp_girth {
    int ok;         /* 1 when a closed loop around the centre was found */
    double height;  /* y of the plane */
    double loop;    /* perimeter of the chosen closed loop */
    double hull;    /* perimeter of the convex hull of that loop (a tape's girth) */
    double area;    /* area enclosed by the loop */
    double xmin, xmax; /* x extent of the loop */
    uint32_t loops; /* closed loops in the whole section */
    uint32_t open;  /* chains that did not close (open mesh or non-manifold edge) */
} hkp_girth;

/* Section of the triangles (tris, nt) with the plane y = h; picks the closed loop of largest
 * area that contains the centre (cx, zc), where zc is halfway between the front-most and the
 * back-most point of the section on the line x = cx. Returns HK_OK (out->ok says whether a
 * loop was found) or HK_ERR_NOMEM. Indices must be valid. */
hk_status hkp_section_girth(const double *pos, const uint32_t *tris, uint32_t nt, double h,
                            double cx, hkp_girth *out);

typedef struct hkp_anthro_result {
    double floor_y, top_y, stature; /* min / max y of the used vertices, and their difference */
    hkp_girth chest, waist, hip;
    int chest_wide; /* the chest loop reaches past an acromion's x: an arm touches the torso */
    int waist_from_preferred;  /* 1: Waist, Preferred, Post.; 0: rib / iliac crest midpoint */
    double arm_length[2];      /* right, left: acromion-radiale-radial styloid path; NaN absent */
    double crotch_height;      /* Crotch landmark y - floor; NaN when absent */
    double volume, area;       /* signed volume (positive for outward normals), surface area */
} hkp_anthro_result;

/* HK_OK; HK_ERR_INPUT on bad input (diag names the triangle / vertex), HK_ERR_NOMEM. */
hk_status hkp_anthro_compute(const hk_mesh *m, const hk_landmarks *lm, hkp_anthro_result *r,
                             hkp_diag *diag);

#endif
