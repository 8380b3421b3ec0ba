/* Static 3-D search structures: a kd-tree over points and a bounding-volume hierarchy over
 * triangles. Both are built once (a few arrays, no per-element malloc), are read-only after the
 * build, and answer deterministically: among equally distant candidates the lowest index wins,
 * and radius queries return indices in ascending order. */
#ifndef HK_SPATIAL_H
#define HK_SPATIAL_H

#include <stdint.h>

#define HK_SPATIAL_NONE UINT32_MAX

/* ---- points ------------------------------------------------------------------------------ */
typedef struct hkp_point_index hkp_point_index;

/* Copies the points (3 * count doubles). NULL on no memory. count may be 0. */
hkp_point_index *hkp_point_index_build(const double *points, uint32_t count);
void hkp_point_index_free(hkp_point_index *ix);

/* The point nearest to q within max_dist (INFINITY: no limit), or HK_SPATIAL_NONE; *dist (may be
 * NULL) receives its distance. */
uint32_t hkp_point_index_nearest(const hkp_point_index *ix, const double q[3], double max_dist,
                                double *dist);
/* Points with |p - q| <= radius. Writes up to cap indices (ascending) to out and returns how many
 * there are in total, so a caller can retry with a larger buffer. */
uint32_t hkp_point_index_radius(const hkp_point_index *ix, const double q[3], double radius,
                               uint32_t *out, uint32_t cap);

/* ---- triangles --------------------------------------------------------------------------- */
typedef struct hkp_tri_index hkp_tri_index;

typedef struct hkp_closest {
    uint32_t triangle; /* HK_SPATIAL_NONE when nothing was within reach */
    double distance;
    double point[3];   /* closest point on the surface */
    double bary[3];    /* point = bary[0]*a + bary[1]*b + bary[2]*c of the triangle's corners */
} hkp_closest;

/* Copies the triangle corners it needs. Indices must be < vertex_count (else NULL, as on no
 * memory). */
hkp_tri_index *hkp_tri_index_build(const double *positions, uint32_t vertex_count,
                                 const uint32_t *tris, uint32_t triangle_count);
void hkp_tri_index_free(hkp_tri_index *ix);

/* Closest point on the mesh to q within max_dist (INFINITY: no limit). Returns 1 when found. */
int hkp_tri_index_closest(const hkp_tri_index *ix, const double q[3], double max_dist,
                         hkp_closest *out);
/* Triangles whose closest point to q is within radius: up to cap ascending ids into out, returns
 * the total count. */
uint32_t hkp_tri_index_radius(const hkp_tri_index *ix, const double q[3], double radius,
                             uint32_t *out, uint32_t cap);

/* New corner positions for the same triangles (tris and vertex count as at the build): the
 * boxes are recomputed bottom-up over the existing tree, which is much cheaper than a rebuild
 * and stays tight when parts of the mesh move rigidly (posed copies of one mesh). */
void hkp_tri_index_refit(hkp_tri_index *ix, const double *positions, const uint32_t *tris);

/* Every unordered pair of distinct triangles whose bounding boxes overlap (touching counts),
 * by a traversal of the tree against itself: cb(user, a, b) with caller indices a != b, each
 * pair once, in a deterministic order. With tri_class (may be NULL), pairs of two triangles of
 * the same class are skipped (HK_SPATIAL_NONE is no class), whole subtrees at once: a caller
 * that knows which triangles moved together rigidly skips the pairs whose relation cannot have
 * changed. A non-zero return from cb stops the walk and is returned; -2 on no memory; else 0. */
typedef int (*hkp_tri_pair_fn)(void *user, uint32_t a, uint32_t b);
int hkp_tri_index_self_pairs(const hkp_tri_index *ix, const uint32_t *tri_class, hkp_tri_pair_fn cb,
                            void *user);

/* Whether the segment a->b crosses a triangle at a parameter t in (t_min, 1] (t = 0 at a),
 * edges and corners included. Triangles whose caller ids are in skip[0..skip_count) are ignored
 * (e.g. the triangles around a vertex the segment starts from). Returns 1 on a hit, else 0. */
int hkp_tri_index_segment_hit(const hkp_tri_index *ix, const double a[3], const double b[3],
                             double t_min, const uint32_t *skip, uint32_t skip_count);

/* Closest point to p on triangle abc, with barycentrics; returns the squared distance. Handles
 * degenerate triangles (falls back to the closest of the edges). */
double hkp_closest_point_triangle(const double p[3], const double a[3], const double b[3],
                                 const double c[3], double out[3], double bary[3]);

#endif
