/* Test meshes for the holefill tests: icospheres with holes cut into them. */
#ifndef HF_TESTMESH_H
#define HF_TESTMESH_H

#include "hk_holefill.h"
#include "hk_mesh_alloc.h"

/* The cores' outputs in the tests: one malloc'd block each, released with free(). */
static const hkp_mesh_alloc hf_alloc = {hkp_mesh_new_malloc, NULL, hkp_mesh_release_malloc};

/* Unit icosphere (radius r, centre 0) subdivided `levels` times, with colours (grey), into *m
 * (one malloc'd block, released with free()). The functions below lower its counts in place. */
int hf_icosphere(hk_mesh **m, int levels, double r);
/* Removes triangles whose centroid satisfies dot(c, dir) > h * |dir| (a cap), compacting. */
int hf_cut_cap(hk_mesh *m, const double dir[3], double h);
/* Removes the triangles with all three corners flagged, compacting. */
int hf_remove_triangles(hk_mesh *m, const unsigned char *drop_triangle);
/* Largest |(|p| - r)| over vertices v >= first. */
double hf_max_radial_error(const hk_mesh *m, uint32_t first, double r);

#endif
