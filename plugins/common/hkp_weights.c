/* Dense <-> joint-row skin weights (see hkp_weights.h). */
#include "hkp_weights.h"

#include <hanimkit/hanimkit_plugin.h>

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

static uint64_t weights_count(uint32_t joint_count, uint32_t vertex_count, const double *W)
{
    uint64_t n = 0;
    for (size_t i = 0; i < (size_t)vertex_count * joint_count; i++)
        n += W[i] > 0;
    return n;
}

/* Joint rows of every W > 0 into arrays sized by weights_count; returns the entry count. */
static uint32_t weights_fill(uint32_t joint_count, uint32_t vertex_count, const double *W,
                             uint32_t *joint_offset, uint32_t *vertex_index, float *weight)
{
    uint32_t k = 0;
    for (uint32_t j = 0; j < joint_count; j++) {
        joint_offset[j] = k;
        for (uint32_t v = 0; v < vertex_count; v++) {
            double x = W[(size_t)v * joint_count + j];
            if (x > 0) {
                vertex_index[k] = v;
                weight[k++] = (float)x;
            }
        }
    }
    joint_offset[joint_count] = k;
    return k;
}

int hkp_weights_from_dense(uint32_t joint_count, uint32_t vertex_count, const double *W,
                           uint32_t **joint_offset, uint32_t **vertex_index,
                           float **weight, uint32_t *entry_count)
{
    *joint_offset = NULL;
    *vertex_index = NULL;
    *weight = NULL;
    *entry_count = 0;
    uint64_t n = weights_count(joint_count, vertex_count, W);
    if (n > UINT32_MAX)
        return -2;
    uint32_t *off = malloc(((size_t)joint_count + 1) * sizeof *off);
    uint32_t *vi = malloc((size_t)(n ? n : 1) * sizeof *vi);
    float *w = malloc((size_t)(n ? n : 1) * sizeof *w);
    if (!off || !vi || !w) {
        free(off);
        free(vi);
        free(w);
        return -2;
    }
    *entry_count = weights_fill(joint_count, vertex_count, W, off, vi, w);
    *joint_offset = off;
    *vertex_index = vi;
    *weight = w;
    return 0;
}

hk_status hkp_weights_store(hk_ctx *ctx, const hk_host *host, hk_body *body, const double *W,
                            uint32_t joint_count)
{
    uint32_t V = body->mesh->vertex_count;
    uint64_t n = weights_count(joint_count, V, W);
    if (n > UINT32_MAX)
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%llu weights: more than the format holds",
                (unsigned long long)n);
    hk_weights *o = host->weights_new(ctx, joint_count, V, (uint32_t)n);
    if (!o)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %llu weights", (unsigned long long)n);
    uint32_t k = weights_fill(joint_count, V, W, o->joint_offset, o->vertex_index, o->weight);
    body->weights = o;
    host->metric(ctx, "entries", k, "weights");
    return HK_OK;
}
