/* libFuzzer target: the .glb reader of `hanimkit info` and `hanimkit view` (hk_glb.c) on any
 * bytes, through the summary that reads every accessor it names. */
#include "hk_core.h"
#include "hk_glb.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    unsigned char *copy = malloc(size ? size : 1);
    if (!copy)
        return 0;
    memcpy(copy, data, size);
    hk_glb g;
    char *err = NULL;
    if (hk_glb_parse(copy, size, "fuzz.glb", &g, &err) == 0) {
        FILE *sink = fopen("/dev/null", "w");
        if (sink) {
            if (hk_glb_print_info(&g, "fuzz.glb", sink, &err) != 0 && (!err || !*err))
                abort(); /* a failure must say why */
            fclose(sink);
        }
        char *e2 = NULL;
        if (hk_glb_vertex_count(&g, &e2) < 0 && (!e2 || !*e2))
            abort();
        free(e2);
        hk_glb_free(&g);
    } else if (!err || !*err) {
        abort();
    }
    free(err);
    return 0;
}
