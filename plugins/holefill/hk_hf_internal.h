/* Internal helpers shared by the holefill sources (not used outside the plugin). */
#ifndef HK_HF_INTERNAL_H
#define HK_HF_INTERNAL_H

#include "hk_mesh_topo.h"

#include <stddef.h>
#include <stdint.h>

typedef struct hkp_hf_tribuf {
    uint32_t *v; /* 3 * count */
    size_t count, cap;
} hkp_hf_tribuf;

int hkp_hf_tribuf_push(hkp_hf_tribuf *b, uint32_t a, uint32_t c, uint32_t d);

static inline uint64_t hkp_hf_edge_key(uint32_t a, uint32_t b)
{
    return a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
}
/* Undirected edge set on hkp_u64map that grows on demand. */
int hkp_hf_edge_put(hkp_u64map *m, uint32_t a, uint32_t b);
static inline int hkp_hf_edge_has(const hkp_u64map *m, uint32_t a, uint32_t b)
{
    return hkp_u64map_get(m, hkp_hf_edge_key(a, b)) != HK_TOPO_NONE;
}

#endif
