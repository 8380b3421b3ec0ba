/* libFuzzer target: the pipeline YAML parser (hk_pipeline_parse_string) on any text. */
#include "hk_core.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = 0; /* the parser reads a C string: it stops at an embedded NUL */
    hk_pipeline pl;
    char *err = NULL;
    int rc = hk_pipeline_parse_string(text, "fuzz.yaml", &pl, &err);
    if (rc == 0) {
        /* what the planner relies on: every stage has an id, every io a name */
        for (size_t i = 0; i < pl.stage_count; i++)
            if (!pl.stages[i].id || !pl.stages[i].label)
                abort();
        for (size_t i = 0; i < pl.input_count; i++)
            if (!pl.inputs[i].name)
                abort();
    } else if (!err || !*err) {
        abort(); /* a failure must say why */
    }
    free(err);
    hk_pipeline_free(&pl);
    free(text);
    return 0;
}
