/* Skin weights per vertex: the transpose of hk_weights' joint rows, which the deformers and
 * the deformation metrics walk vertex by vertex. */
#ifndef HK_VWEIGHTS_H
#define HK_VWEIGHTS_H

#include <hanimkit/hanimkit.h>

#include <stdint.h>

typedef struct hkp_vweights {
    uint32_t vertex_count;
    uint32_t *offset; /* vertex_count + 1 */
    uint32_t *joint;  /* entries of vertex v: [offset[v], offset[v+1]), ascending joint */
    double *weight;
} hkp_vweights;

/* 0, or -2 on no memory (out is then empty). */
int hkp_vweights_build(const hk_weights *w, hkp_vweights *out);
void hkp_vweights_free(hkp_vweights *v);

#endif
