/* What every mesh fuzz target asserts about a read: a success has every index in range, a
 * failure says why. Frees the mesh. */
#ifndef HK_FUZZ_CHECK_H
#define HK_FUZZ_CHECK_H

#include "hk_io.h"

#include <stdlib.h>

static inline void fuzz_check_mesh(int rc, hk_mesh *m, const hkp_diag *d)
{
    if (rc == 0) {
        for (size_t i = 0; i < 3 * (size_t)m->triangle_count; i++)
            if (m->triangles[i] >= m->vertex_count)
                abort();
        free(m);
    } else if (m || !d->err[0]) {
        abort();
    }
}

#endif
