/* libFuzzer target: the experiment file parser (hk_experiment_parse_string) on any text. */
#include "hk_core.h"
#include "hk_experiment.h"

#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *err = NULL;
    int rc = hk_experiment_parse_string((const char *)data, size, "fuzz-experiment.yaml", &err);
    if (rc != 0 && (!err || !*err))
        abort(); /* a failure must say why */
    free(err);
    return 0;
}
