/* Triangle-triangle intersection test (Moeller, "A Fast Triangle-Triangle Intersection Test",
 * JGT 1997): plane rejection on each triangle's plane, then the overlap of the two intervals
 * the planes cut on their common line; coplanar pairs are decided in 2-D (edge crossings, then
 * containment). Touching counts as intersecting. No state, no allocation. */
#ifndef HK_TRITRI_H
#define HK_TRITRI_H

/* 1 when triangles (v0, v1, v2) and (u0, u1, u2) share a point, else 0. */
int hkp_tri_tri_intersect(const double v0[3], const double v1[3], const double v2[3],
                         const double u0[3], const double u1[3], const double u2[3]);

#endif
