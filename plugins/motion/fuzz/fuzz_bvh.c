/* libFuzzer target: the BVH reader on an in-memory file, then FK and a write of what it read. */
#include "hk_motion.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const hkp_motion_alloc mo_alloc = {hkp_motion_new_malloc, NULL};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    hk_motion *m;
    hkp_diag d = {{0}, NULL, NULL};
    if (hkp_bvh_read_mem((const char *)data, size, "fuzz.bvh", &mo_alloc, &m, &d) != 0) {
        if (!d.err[0])
            abort(); /* a failure must say why */
        return 0;
    }
    uint32_t col = 0;
    for (uint32_t j = 0; j < m->joint_count; j++) {
        if (m->joints[j].parent >= (int32_t)j || m->joints[j].first_channel != col)
            abort();
        col += m->joints[j].channel_count;
    }
    if (col != m->channel_count || m->frame_time <= 0)
        abort();
    double *q = malloc(7 * sizeof(double) * m->joint_count);
    if (q) {
        uint32_t f = m->frame_count ? m->frame_count - 1 : UINT32_MAX;
        hkp_motion_fk(m, f, q, q + 4 * (size_t)m->joint_count, NULL);
        free(q);
    }
    FILE *null = fopen("/dev/null", "w");
    if (null) {
        hkp_bvh_write(null, m, 6);
        fclose(null);
    }
    free(m);
    return 0;
}
