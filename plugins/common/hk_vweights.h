/* Skin weights per vertex: the transpose of hk_weights' joint rows, which the deformers and
 * the deformation metrics walk vertex by vertex. */
#ifndef HK_VWEIGHTS_H
#define HK_VWEIGHTS_H

#include <hanimkit/hanimkit.h>

#include <stdint.h>

typedef struct hk_vweights {
    uint32_t vertex_count;
    uint32_t *offset; /* vertex_count + 1 */
    uint32_t *joint;  /* entries of vertex v: [offset[v], offset[v+1]), ascending joint */
    double *weight;
} hk_vweights;

/* 0, or -2 on no memory (out is then empty). */
int hk_vweights_build(const hk_weights *w, hk_vweights *out);
void hk_vweights_free(hk_vweights *v);

#endif
