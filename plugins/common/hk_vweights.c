#include "hk_vweights.h"

#include <stdlib.h>
#include <string.h>

int hkp_vweights_build(const hk_weights *w, hkp_vweights *out)
{
    memset(out, 0, sizeof *out);
    uint32_t nv = w->vertex_count, ne = w->entry_count;
    out->vertex_count = nv;
    out->offset = calloc((size_t)nv + 1, sizeof *out->offset);
    out->joint = malloc(((size_t)ne + 1) * sizeof *out->joint);
    out->weight = malloc(((size_t)ne + 1) * sizeof *out->weight);
    uint32_t *fill = calloc((size_t)nv + 1, sizeof *fill);
    if (!out->offset || !out->joint || !out->weight || !fill) {
        free(fill);
        hkp_vweights_free(out);
        return -2;
    }
    for (uint32_t k = 0; k < ne; k++)
        out->offset[w->vertex_index[k] + 1]++;
    for (uint32_t v = 0; v < nv; v++)
        out->offset[v + 1] += out->offset[v];
    /* joint rows in order, so each vertex's list comes out sorted by joint */
    for (uint32_t j = 0; j < w->joint_count; j++)
        for (uint32_t k = w->joint_offset[j]; k < w->joint_offset[j + 1]; k++) {
            uint32_t v = w->vertex_index[k], at = out->offset[v] + fill[v]++;
            out->joint[at] = j;
            out->weight[at] = w->weight[k];
        }
    free(fill);
    return 0;
}

void hkp_vweights_free(hkp_vweights *v)
{
    free(v->offset);
    free(v->joint);
    free(v->weight);
    memset(v, 0, sizeof *v);
}
