/* Small shared helpers of the holefill cores. */
#include "hk_holefill.h"
#include "hk_hf_internal.h"

#include <stdlib.h>
#include <string.h>

int hkp_hf_tribuf_push(hkp_hf_tribuf *b, uint32_t a, uint32_t c, uint32_t d)
{
    if (b->count == b->cap) {
        size_t nc = b->cap ? 2 * b->cap : 256;
        uint32_t *t = realloc(b->v, 3 * nc * sizeof *t);
        if (!t)
            return -2;
        b->v = t;
        b->cap = nc;
    }
    b->v[3 * b->count] = a;
    b->v[3 * b->count + 1] = c;
    b->v[3 * b->count + 2] = d;
    b->count++;
    return 0;
}

/* Puts key, growing (rehashing) the map when full so callers never see a full map. */
int hkp_hf_edge_put(hkp_u64map *m, uint32_t a, uint32_t b)
{
    uint64_t key = hkp_hf_edge_key(a, b);
    if (m->count * 2 + 2 > m->capacity) {
        hkp_u64map big;
        if (hkp_u64map_init(&big, (size_t)m->capacity * 2) != 0)
            return -2;
        for (uint32_t i = 0; i < m->capacity; i++)
            if (m->keys[i] != UINT64_MAX)
                hkp_u64map_put(&big, m->keys[i], m->values[i]);
        hkp_u64map_free(m);
        *m = big;
    }
    return hkp_u64map_put(m, key, 1) == HK_TOPO_NONE ? -2 : 0;
}
