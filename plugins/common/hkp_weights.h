/* Skin weights as dense per-vertex rows W[v * joint_count + j] and back to the hk_weights
 * joint rows. Shared by the weighting stages, the weights post-processing stages and
 * metrics.weights_reference (the metrics every weighting stage reports are hkp_wstats). */
#ifndef HKP_WEIGHTS_H
#define HKP_WEIGHTS_H

#include <hanimkit/hanimkit.h>

#include <stddef.h>
#include <stdint.h>

/* Joint rows of every W > 0, as malloc'd arrays (joint_offset has joint_count + 1 entries).
 * Returns 0, -2 on no memory or more than UINT32_MAX entries. */
int hkp_weights_from_dense(uint32_t joint_count, uint32_t vertex_count, const double *W,
                           uint32_t **joint_offset, uint32_t **vertex_index,
                           float **weight, uint32_t *entry_count);
/* W (vertex_count * joint_count, zeroed first) from joint rows. Returns -1 on an entry whose
 * vertex is out of range. */
int hkp_weights_to_dense(uint32_t joint_count, uint32_t vertex_count,
                         const uint32_t *joint_offset, const uint32_t *vertex_index,
                         const float *weight, double *W);
/* Stores the rows W (mesh vertex_count * joint_count) as the body's weights, every W > 0 an
 * entry, in the host's memory, and reports the `entries` metric. On failure the host has the
 * message. */
hk_status hkp_weights_store(hk_ctx *ctx, const hk_host *host, hk_body *body, const double *W,
                            uint32_t joint_count);

#endif
