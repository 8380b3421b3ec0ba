/* One step of Loop subdivision (Loop 1987) of a triangle mesh: every triangle is split into
 * four, new vertices at the edges, old vertices smoothed, with Loop's original weights:
 *
 *  - edge vertex of an interior edge ab with opposite corners c, d: 3/8 (a + b) + 1/8 (c + d);
 *    of a boundary or non-manifold edge: the midpoint;
 *  - old interior vertex of valence n: (1 - n beta) v + beta * (sum of neighbours),
 *    beta = (5/8 - (3/8 + 1/4 cos(2 pi / n))^2) / n;
 *  - old vertex on exactly two boundary edges (and no non-manifold one): 3/4 v + 1/8 (the two
 *    boundary neighbours); any other vertex (corner of several borders, non-manifold, bow-tie)
 *    stays where it is.
 *
 * Numbering: old vertex i stays vertex i, the vertex of edge e (hkp_mesh_topo's edge ids, in
 * order of first use by a triangle) is vertex_count + e. Triangle t (a, b, c) becomes triangles
 * 4t..4t+3: (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca), wound like t, so a closed,
 * consistently oriented input stays closed and oriented, with the same Euler characteristic,
 * boundary loops and components. Deterministic (no hashing of addresses, fixed summation order).
 */
#ifndef HK_SUBDIVIDE_H
#define HK_SUBDIVIDE_H

#include "hk_mesh_alloc.h"

#include <stddef.h>
#include <stdint.h>

/* The input is a const view (positions and triangles). The result (positions and triangles
 * only) is written into one mesh asked from alloc with its exact counts, into *out (NULL on
 * failure). Returns 0, -1 on bad input (an index >= vertex_count, a triangle with a repeated
 * corner, or a result too large for 32-bit indices), -2 on no memory. */
int hkp_loop_subdivide(const double *positions, uint32_t vertex_count, const uint32_t *triangles,
                      uint32_t triangle_count, const hkp_mesh_alloc *alloc, hk_mesh **out);

#endif
