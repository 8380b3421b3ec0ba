#include "hk_normals.h"

#include "hk_geom.h"

#include <stdlib.h>

int hkp_vertex_normals(const double *positions, uint32_t vertex_count, const uint32_t *triangles,
                      uint32_t triangle_count, const double fallback[3], float *out)
{
    double *acc = calloc(3 * (size_t)(vertex_count ? vertex_count : 1), sizeof *acc);
    if (!acc)
        return -2;
    for (uint32_t t = 0; t < triangle_count; t++) {
        const uint32_t *c = triangles + 3 * (size_t)t;
        double n[3];
        hkp_tri_cross(n, positions + 3 * (size_t)c[0], positions + 3 * (size_t)c[1],
                     positions + 3 * (size_t)c[2]);
        for (int k = 0; k < 3; k++)
            hkp_v3_add(acc + 3 * (size_t)c[k], acc + 3 * (size_t)c[k], n);
    }
    for (uint32_t v = 0; v < vertex_count; v++) {
        double *a = acc + 3 * (size_t)v;
        if (hkp_v3_normalize(a) == 0)
            hkp_v3_copy(a, fallback);
        for (int k = 0; k < 3; k++)
            out[3 * (size_t)v + k] = (float)a[k];
    }
    free(acc);
    return 0;
}
