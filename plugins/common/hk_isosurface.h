/* Watertight isosurface extraction from a scalar grid (marching tetrahedra).
 *
 * Each grid cube is split into the 6 tetrahedra of the Kuhn (Freudenthal) triangulation around
 * its main diagonal (0,0,0)-(1,1,1). Every cube uses the same split, so neighbouring cubes agree
 * on their shared face diagonals and the piecewise-linear level set is a closed 2-manifold by
 * construction. One vertex is made per crossed lattice edge (axis, face diagonal or body
 * diagonal) and shared by every tetrahedron that uses the edge.
 *
 * Convention: a sample is INSIDE when value < iso and OUTSIDE when value >= iso (signed distance
 * style, negative inside). Triangles are counter-clockwise seen from the outside, i.e. their
 * normals point towards increasing values. The grid is treated as surrounded by one layer of
 * outside samples, so the result is always closed, even where inside samples touch the border.
 *
 * Narrow band: only samples at the ends of a crossed edge are interpolated; every other sample
 * only needs the right sign, so a caller may fill samples far from the surface with any value of
 * the correct sign (e.g. +-band).
 */
#ifndef HK_ISOSURFACE_H
#define HK_ISOSURFACE_H

#include "hk_diag.h"
#include "hk_mesh_alloc.h"

#include <stddef.h>
#include <stdint.h>

typedef struct hkp_iso_grid {
    uint32_t n[3];       /* samples per axis, each >= 1 */
    double origin[3];    /* position of sample (0,0,0) */
    double spacing[3];   /* distance between neighbouring samples per axis, > 0 */
    const float *values; /* n[0]*n[1]*n[2] finite values, x fastest, then y, then z */
} hkp_iso_grid;

/* Extracts the iso level set of grid into one mesh asked from alloc with its exact counts and
 * flags (normals and colours, zero-filled, are the caller's to fill): a counting pass over the
 * grid finds them and lists the crossed cubes, which a second pass meshes. Callers that edit the
 * result (a largest component, holes) do it in place and lower the counts. Deterministic: the
 * output order depends only on the grid values. Every triangle has three distinct vertices, no
 * two triangles share the same vertex set, and every vertex is used. Returns HK_OK with *out
 * set; HK_ERR_INPUT (zero size, non-positive spacing, a non-finite value: diag->err names the
 * sample), HK_ERR_NOMEM, or HK_ERR_FAILED (more than 2^32-1 vertices or triangles), *out NULL. */
hk_status hkp_isosurface_extract(const hkp_iso_grid *grid, float iso, const hkp_mesh_alloc *alloc,
                                 uint32_t flags, hk_mesh **out, hkp_diag *diag);

/* The counts hkp_isosurface_extract would give, without the mesh. */
hk_status hkp_isosurface_count(const hkp_iso_grid *grid, float iso, uint32_t *vertex_count,
                               uint32_t *triangle_count, hkp_diag *diag);

#endif
