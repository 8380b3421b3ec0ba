/* libFuzzer target: the OBJ reader on an in-memory file. */
#include "fuzz_check.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    uint8_t *buf = malloc(size + 1);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    buf[size] = 0;
    hk_mesh *m;
    hkp_diag d = {{0}, NULL, NULL};
    fuzz_check_mesh(hkp_obj_read_mem(buf, size, "fuzz.obj", &hkp_mesh_malloc, &m, NULL, &d), m,
                    &d);
    free(buf);
    return 0;
}
