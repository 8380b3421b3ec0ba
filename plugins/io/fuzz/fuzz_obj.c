/* libFuzzer target: the OBJ reader on an in-memory file. */
#include "hk_io.h"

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
    hkp_io_mesh m;
    hkp_diag d = {{0}, NULL, NULL};
    if (hkp_obj_read_mem(buf, size, "fuzz.obj", &m, &d) == 0) {
        for (size_t i = 0; i < 3 * (size_t)m.m.triangle_count; i++)
            if (m.m.triangles[i] >= m.m.vertex_count)
                abort();
        hkp_io_mesh_free(&m);
    } else if (!d.err[0]) {
        abort();
    }
    free(buf);
    return 0;
}
