/* A deterministic, CAESAR-like synthetic standing human body: an implicit surface (smooth union
 * of signed-distance primitives on a skeleton derived from a few measurements) meshed with
 * hk_isosurface, coloured like a scan (skin, hair, shorts, top, white landmark stickers), with
 * scanner-like holes, and the 73 CAESAR standing landmarks on its surface.
 *
 * Frame (as the CAESAR-like scans in shared/data): Z up, the subject faces -Y, the subject's
 * left is +X, the floor (platform) at z = -0.700 m, the subject near the origin in x and y.
 * Positions are in metres (or mm with units_mm); landmarks are always in mm.
 */
#ifndef HK_SYNTH_BODY_H
#define HK_SYNTH_BODY_H

#include "hk_diag.h"
#include "hk_mesh_alloc.h"

#include <stddef.h>
#include <stdint.h>

#include "hk_cancel.h"
#include "hk_caesar.h"

#define HK_SYNTH_FLOOR_Z_M (-0.700)

typedef struct hkp_synth_params {
    uint64_t seed;
    double stature_m;           /* floor to top of head, 1.0..2.3 */
    double chest_m;             /* chest (bust) girth; 0 = default for sex and stature */
    double waist_m;             /* waist girth at the navel; 0 = default */
    double hip_m;               /* hip girth at the trochanters; 0 = default */
    double build;               /* scales girths and limb thickness, 0.6..1.6, 1 = average */
    int female;                 /* breasts, wider hips, a dark sports top */
    double arm_abduction_deg;   /* upper arm angle from the vertical, 5..60 */
    uint32_t target_triangles;  /* approximate triangle count, 2000..1000000 */
    int holes;                  /* scanner-like holes */
    int units_mm;               /* mesh in mm instead of m */
    double yaw_deg;             /* rotation about +Z (the subject faces yawed -Y) */
    const hkp_cancel *cancel;    /* polled between the steps; NULL: never */
} hkp_synth_params;

typedef struct hkp_synth_body {
    /* from the caller's hkp_mesh_alloc: positions in metres or mm (params.units_mm), unit
     * area-weighted normals, sRGB colours, triangles CCW seen from outside */
    hk_mesh *mesh;
    double landmarks_mm[HK_CAESAR_LANDMARK_COUNT][3]; /* hkp_caesar_landmark_names order */
    /* statistics */
    double grid_spacing_m;
    uint32_t triangles_before_holes;
    uint32_t holes_made; /* hole regions cut (armpits, crotch, crown, soles, dropouts) */
} hkp_synth_body;

/* Fills p with the defaults: seed 1, 1.75 m, female, default girths, build 1, arms 20 degrees,
 * 100000 triangles, holes on, metres, yaw 0. */
void hkp_synth_params_default(hkp_synth_params *p);

/* Builds the body, its mesh extracted straight into one mesh from alloc (sized by the
 * isosurface's counting pass, lowered when holes are cut). Returns HK_OK, an error with a message
 * in diag (bad parameter, out of memory), or HK_ERR_CANCELLED when p->cancel said stop, with
 * out->mesh NULL (a mesh asked for already is given back through alloc). Same params ->
 * identical output. */
hk_status hkp_synth_body_generate(const hkp_synth_params *p, const hkp_mesh_alloc *alloc,
                                  hkp_synth_body *out, hkp_diag *diag);

#endif
