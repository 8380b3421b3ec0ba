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
    double loop;    /* perimeter of the chosen closed loop after the noise filter (sigma) */
    double loop_exact; /* its perimeter without the filter */
    double hull;    /* perimeter of the convex hull of that loop (a tape's girth) */
    double area;    /* area enclosed by the loop */
    double xmin, xmax; /* x extent of the loop */
    uint32_t loops; /* closed loops in the whole section */
    uint32_t open;  /* chains that did not close (open mesh or non-manifold edge) */
    uint32_t cut;   /* cut lines that removed part of the loop (hkp_section_girth_cut) */
    uint32_t neck;  /* of those, cut at the arm's neck (the rest: along the line) */
} hkp_girth;

/* Section of the triangles (tris, nt) with the plane y = h; picks the closed loop of largest
 * area that contains the centre (cx, zc), where zc is halfway between the front-most and the
 * back-most point of the section on the line x = cx. out->loop is that loop's perimeter after
 * the filter of width sigma along its arc length (hkp_smoothed_perimeter; sigma 0: the exact
 * perimeter). Returns HK_OK (out->ok says whether a loop was found) or HK_ERR_NOMEM.
 * Indices must be valid. */
hk_status hkp_section_girth(const double *pos, const uint32_t *tris, uint32_t nt, double h,
                            double cx, double sigma, hkp_girth *out);

/* The same, then the chosen loop is cut by each of at most two cut lines (cuts[k] = x0 z0 x1
 * z1: an armpit line through two points) when it reaches beyond it: at the arm's neck (the
 * shortest chord across the loop between the centre and its point farthest beyond the line,
 * ends within the two points' distance of the line, both arcs at least twice the chord), else
 * clipped to the line's side that holds the centre. The perimeter then runs along the chord,
 * as a tape bridging under an arm fused to the torso. */
hk_status hkp_section_girth_cut(const double *pos, const uint32_t *tris, uint32_t nt, double h,
                                double cx, double sigma, const double (*cuts)[4], uint32_t ncuts,
                                hkp_girth *out);
/* Perimeter of the closed polyline pts (n points, x z pairs) after a low-pass filter of width
 * sigma (> 0) along its arc length: resampled evenly at about sigma / 4, then Tukey's twicing of
 * a Gaussian G of that width (2 G - G*G, each G the weighted mean of the neighbours within
 * 3 sigma, circularly). A wavelength L keeps 1 - (1 - g)^2 of its amplitude, g = exp(-2 pi^2
 * sigma^2 / L^2): with sigma 5 mm, ripples under 1 cm (a scan's noise) vanish, 2 cm keep half,
 * 4 cm and more all but keep; a circle of radius R keeps 2 pi R (1 - (1 - exp(-sigma^2 /
 * 2R^2))^2). NaN on no memory. */
double hkp_smoothed_perimeter(const double *pts, uint32_t n, double sigma);

typedef struct hkp_anthro_result {
    double floor_y, top_y, stature; /* min / max y of the used vertices, and their difference */
    hkp_girth chest, waist, hip;
    int chest_wide; /* the chest loop reaches past an acromion's x: an arm touches the torso */
    int chest_arm_cut; /* then: armpit lines (Axilla Ant.-Post.) that cut the arm off (0-2) */
    int waist_from_preferred;  /* 1: Waist, Preferred, Post.; 0: rib / iliac crest midpoint */
    double arm_length[2];      /* right, left: acromion-radiale-radial styloid path; NaN absent */
    double crotch_height;      /* Crotch landmark y - floor; NaN when absent */
    double volume, area;       /* signed volume (positive for outward normals), surface area */
} hkp_anthro_result;

/* loop_sigma: the loop girths' noise filter, in mesh units (0: exact loops).
 * HK_OK; HK_ERR_INPUT on bad input (diag names the triangle / vertex), HK_ERR_NOMEM. */
hk_status hkp_anthro_compute(const hk_mesh *m, const hk_landmarks *lm, double loop_sigma,
                             hkp_anthro_result *r, hkp_diag *diag);

#endif
