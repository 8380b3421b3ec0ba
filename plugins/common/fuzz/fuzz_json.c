/* libFuzzer target: the hkp_json reader (any bytes; the length bounds it, no NUL needed). */
#include "hkp_json.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    hkp_json_doc d;
    char err[256];
    int rc = hkp_json_parse((const char *)data, size, &d, err, sizeof err);
    if (rc == 0) {
        /* every link stays inside the node array and every key and string inside the pool */
        for (uint32_t i = 0; i < d.node_count; i++) {
            const hkp_json_node *n = &d.nodes[i];
            if ((n->first != HKP_JSON_NONE && n->first >= d.node_count) ||
                (n->next != HKP_JSON_NONE && n->next >= d.node_count) ||
                (n->key != HKP_JSON_NONE && n->key >= d.pool_len) ||
                (n->type == HKP_JSON_STRING && n->str + (size_t)n->str_len >= d.pool_len))
                abort();
            uint32_t c = 0;
            for (const hkp_json_node *k = hkp_json_first(&d, n); k; k = hkp_json_next(&d, k))
                c++;
            if (c != n->count)
                abort();
        }
    } else if (!err[0]) {
        abort();
    }
    hkp_json_free(&d);
    return 0;
}
