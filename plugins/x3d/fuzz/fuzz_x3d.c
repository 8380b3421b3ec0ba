/* libFuzzer target: the X3D humanoid reader on an in-memory file; what it returns must hold
 * together (indices in range, parents first, weights summing to 1). */
#include "hk_x3d.h"

#include <math.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    hkp_x3d_humanoid h;
    hkp_diag dg = {"", NULL, NULL};
    int rc = hkp_x3d_read("fuzz.x3d", (const char *)data, size, &h, &dg);
    if (rc) {
        if (!dg.err[0])
            abort(); /* a failure must say why */
        hkp_x3d_free(&h);
        return 0;
    }
    for (uint32_t t = 0; t < 3 * h.triangle_count; t++)
        if (h.triangles[t] >= h.vertex_count)
            abort();
    for (uint32_t j = 0; j < h.joint_count; j++)
        if (h.joint_parents[j] >= (int32_t)j)
            abort();
    double *sum = calloc(h.vertex_count + 1, sizeof *sum);
    if (sum) {
        for (uint32_t k = 0; k < h.entry_count; k++) {
            if (h.entry_vertex[k] >= h.vertex_count)
                abort();
            sum[h.entry_vertex[k]] += h.entry_weight[k];
        }
        for (uint32_t v = 0; h.entry_count && v < h.vertex_count; v++)
            if (fabs(sum[v] - 1.0) > 1e-3)
                abort();
        free(sum);
    }
    hkp_x3d_free(&h);
    return 0;
}
