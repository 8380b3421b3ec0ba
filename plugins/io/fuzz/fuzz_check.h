/* What every mesh fuzz target asserts about a read: a success has every index in range, a
 * failure says why. Frees the mesh. */
#ifndef HK_FUZZ_CHECK_H
#define HK_FUZZ_CHECK_H

#include "hk_io.h"

#include <stdlib.h>

static inline void fuzz_check_mesh(int rc, hkp_io_mesh *m, const hkp_diag *d)
{
    if (rc == 0) {
        for (size_t i = 0; i < 3 * (size_t)m->m.triangle_count; i++)
            if (m->m.triangles[i] >= m->m.vertex_count)
                abort();
        hkp_io_mesh_free(m);
    } else if (!d->err[0]) {
        abort();
    }
}

#endif
