/* Dense <-> joint-row skin weights (see hkp_weights.h). */
#include "hkp_weights.h"

#include <stdlib.h>
#include <string.h>

int hkp_weights_to_dense(uint32_t joint_count, uint32_t vertex_count,
                         const uint32_t *joint_offset, const uint32_t *vertex_index,
                         const float *weight, double *W)
{
    memset(W, 0, (size_t)vertex_count * joint_count * sizeof *W);
    for (uint32_t j = 0; j < joint_count; j++)
        for (uint32_t k = joint_offset[j]; k < joint_offset[j + 1]; k++) {
            if (vertex_index[k] >= vertex_count)
                return -1;
            W[(size_t)vertex_index[k] * joint_count + j] += weight[k];
        }
    return 0;
}

int hkp_weights_from_dense(uint32_t joint_count, uint32_t vertex_count, const double *W,
                           uint32_t **joint_offset, uint32_t **vertex_index,
                           float **weight, uint32_t *entry_count)
{
    *joint_offset = NULL;
    *vertex_index = NULL;
    *weight = NULL;
    *entry_count = 0;
    uint32_t *off = calloc((size_t)joint_count + 1, sizeof *off);
    if (!off)
        return -2;
    uint64_t n = 0;
    for (uint32_t j = 0; j < joint_count; j++) {
        off[j] = (uint32_t)n;
        for (uint32_t v = 0; v < vertex_count; v++)
            n += W[(size_t)v * joint_count + j] > 0;
        if (n > UINT32_MAX) {
            free(off);
            return -2;
        }
    }
    off[joint_count] = (uint32_t)n;
    uint32_t *vi = malloc((size_t)(n ? n : 1) * sizeof *vi);
    float *w = malloc((size_t)(n ? n : 1) * sizeof *w);
    if (!vi || !w) {
        free(off);
        free(vi);
        free(w);
        return -2;
    }
    size_t k = 0;
    for (uint32_t j = 0; j < joint_count; j++)
        for (uint32_t v = 0; v < vertex_count; v++) {
            double x = W[(size_t)v * joint_count + j];
            if (x > 0) {
                vi[k] = v;
                w[k++] = (float)x;
            }
        }
    *joint_offset = off;
    *vertex_index = vi;
    *weight = w;
    *entry_count = (uint32_t)n;
    return 0;
}
