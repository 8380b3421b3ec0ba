/* hk_mesh_alloc.h: output meshes (and motions) of the cores. A core asks once, with counts that
 * are exact or an upper bound it lowers afterwards (again only where no bound is known up front,
 * e.g. PLY polygons, giving the first back through mesh_release), and writes the result straight
 * into the object it gets: in a stage that is host memory (hkp_mesh_new_host, hkp_motion_new_host, so no
 * copy into the body follows), in tests and benchmarks one malloc'd block (hkp_mesh_new_malloc,
 * hkp_motion_new_malloc, released with free()). */
#ifndef HK_MESH_ALLOC_H
#define HK_MESH_ALLOC_H

#include "hk_diag.h"

#include <stdint.h>

typedef struct hkp_mesh_alloc {
    /* A zero-filled mesh with the given counts and the arrays flags asks for (positions and
     * triangles always), or NULL. */
    hk_mesh *(*mesh_new)(void *user, uint32_t vertex_count, uint32_t triangle_count,
                         uint32_t flags);
    void *user;
    /* Gives back a mesh from mesh_new that the core will not return (it failed after asking, or
     * asked again with other counts); NULL when there is nothing to do (the host frees what no
     * slot holds once the stage returns). */
    void (*mesh_release)(void *user, hk_mesh *mesh);
} hkp_mesh_alloc;

static inline void hkp_mesh_release(const hkp_mesh_alloc *alloc, hk_mesh *mesh)
{
    if (mesh && alloc->mesh_release)
        alloc->mesh_release(alloc->user, mesh);
}

/* user: a hkp_host_ref of the calling stage. */
static inline hk_mesh *hkp_mesh_new_host(void *user, uint32_t vertex_count,
                                         uint32_t triangle_count, uint32_t flags)
{
    const hkp_host_ref *h = (const hkp_host_ref *)user;
    return h->host->mesh_new(h->ctx, vertex_count, triangle_count, flags);
}

/* user: unused. */
hk_mesh *hkp_mesh_new_malloc(void *user, uint32_t vertex_count, uint32_t triangle_count,
                             uint32_t flags);
void hkp_mesh_release_malloc(void *user, hk_mesh *mesh);

/* One malloc'd block per mesh (tests, benchmarks, fuzzers): free() it, or hkp_mesh_release. */
static const hkp_mesh_alloc hkp_mesh_malloc = {hkp_mesh_new_malloc, NULL,
                                               hkp_mesh_release_malloc};

typedef struct hkp_motion_alloc {
    /* As host->motion_new: zero-filled joints (parent -1 for joint 0, else 0) and frames,
     * frame_time 1/30 s; or NULL. */
    hk_motion *(*motion_new)(void *user, uint32_t joint_count, uint32_t channel_count,
                             uint32_t frame_count);
    void *user;
} hkp_motion_alloc;

/* user: a hkp_host_ref of the calling stage. */
static inline hk_motion *hkp_motion_new_host(void *user, uint32_t joint_count,
                                             uint32_t channel_count, uint32_t frame_count)
{
    const hkp_host_ref *h = (const hkp_host_ref *)user;
    return h->host->motion_new(h->ctx, joint_count, channel_count, frame_count);
}

/* user: unused. */
hk_motion *hkp_motion_new_malloc(void *user, uint32_t joint_count, uint32_t channel_count,
                                 uint32_t frame_count);

#endif
