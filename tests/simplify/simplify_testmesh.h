/* Synthetic meshes for the simplify tests (malloc'd arrays, free with stm_free). */
#ifndef SIMPLIFY_TESTMESH_H
#define SIMPLIFY_TESTMESH_H

#include <stdint.h>

typedef struct stm_mesh {
    uint32_t nv, nt;
    double *pos;
    uint8_t *col; /* may be NULL */
    uint32_t *tri;
} stm_mesh;

void stm_free(stm_mesh *m);
/* Unit icosphere subdivided `level` times (20 * 4^level triangles), outward CCW. */
int stm_icosphere(stm_mesh *m, int level);
/* n x n quads on [-1,1]^2 at z = 0 (2 n^2 triangles), alternating diagonals. */
int stm_plane(stm_mesh *m, int n);
/* Removes triangles whose centroid lies within angle rad of any of the k unit directions, then
 * drops unused vertices. */
int stm_cut_holes(stm_mesh *m, const double *dirs, int k, double rad);
/* Appends b to a (b translated by off). */
int stm_append(stm_mesh *a, const stm_mesh *b, const double off[3]);

#endif
