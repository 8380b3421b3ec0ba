/* libFuzzer target: the PLY reader on an in-memory file. */
#include "fuzz_check.h"
#include "hk_io.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* The reader wants one NUL past the end, as hkp_io_slurp gives. */
    uint8_t *buf = malloc(size + 1);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    buf[size] = 0;
    for (int keep = 0; keep < 2; keep++) {
        hkp_ply_read_opts o = {keep, keep};
        hk_mesh *m;
        hkp_diag d = {{0}, NULL, NULL};
        fuzz_check_mesh(hkp_ply_read_mem(buf, size, "fuzz.ply", &o, &hkp_mesh_malloc, &m, NULL,
                                         &d),
                        m, &d);
    }
    free(buf);
    return 0;
}
