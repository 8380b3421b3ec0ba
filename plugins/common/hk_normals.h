/* Area-weighted unit vertex normals of a triangle mesh. */
#ifndef HK_NORMALS_H
#define HK_NORMALS_H

#include <stdint.h>

/* out (3 * vertex_count floats) gets each vertex's normal: the sum of its faces' cross products
 * (so larger faces count more), accumulated in double, normalised. A vertex on no face, or on
 * degenerate faces only, gets `fallback`. Returns 0, or -2 when out of memory. */
int hkp_vertex_normals(const double *positions, uint32_t vertex_count, const uint32_t *triangles,
                      uint32_t triangle_count, const double fallback[3], float *out);

#endif
