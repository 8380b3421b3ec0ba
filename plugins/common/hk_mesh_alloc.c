#include "hk_mesh_alloc.h"

#include <stdlib.h>

hk_mesh *hkp_mesh_new_malloc(void *user, uint32_t vertex_count, uint32_t triangle_count,
                             uint32_t flags)
{
    (void)user;
    size_t nv = vertex_count, nt = triangle_count;
    /* one block, arrays in decreasing alignment: positions, normals, triangles, colours */
    size_t off_pos = (sizeof(hk_mesh) + 7) & ~(size_t)7;
    size_t off_nrm = off_pos + 3 * nv * sizeof(double);
    size_t off_tri = off_nrm + ((flags & HK_MESH_NORMALS) ? 3 * nv * sizeof(float) : 0);
    size_t off_col = off_tri + 3 * nt * sizeof(uint32_t);
    size_t total = off_col + ((flags & HK_MESH_COLORS) ? 3 * nv : 0);
    char *b = calloc(1, total);
    if (!b)
        return NULL;
    hk_mesh *m = (hk_mesh *)b;
    m->struct_size = sizeof(hk_mesh);
    m->flags = flags & (HK_MESH_NORMALS | HK_MESH_COLORS);
    m->vertex_count = vertex_count;
    m->triangle_count = triangle_count;
    m->positions = (double *)(b + off_pos);
    m->normals = (flags & HK_MESH_NORMALS) ? (float *)(b + off_nrm) : NULL;
    m->triangles = (uint32_t *)(b + off_tri);
    m->colors = (flags & HK_MESH_COLORS) ? (uint8_t *)(b + off_col) : NULL;
    return m;
}

void hkp_mesh_release_malloc(void *user, hk_mesh *mesh)
{
    (void)user;
    free(mesh);
}

hk_motion *hkp_motion_new_malloc(void *user, uint32_t joint_count, uint32_t channel_count,
                                 uint32_t frame_count)
{
    (void)user;
    size_t off_j = (sizeof(hk_motion) + 7) & ~(size_t)7;
    size_t off_f = off_j + (size_t)joint_count * sizeof(hk_motion_joint);
    char *b = calloc(1, off_f + (size_t)channel_count * frame_count * sizeof(double));
    if (!b)
        return NULL;
    hk_motion *m = (hk_motion *)b;
    m->struct_size = sizeof(hk_motion);
    m->joint_count = joint_count;
    m->channel_count = channel_count;
    m->frame_count = frame_count;
    m->frame_time = 1.0 / 30.0;
    m->joints = (hk_motion_joint *)(b + off_j);
    m->frames = (double *)(b + off_f);
    for (uint32_t i = 0; i < joint_count; i++)
        m->joints[i].parent = i == 0 ? -1 : 0;
    return m;
}
