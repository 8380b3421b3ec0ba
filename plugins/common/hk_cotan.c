#include "hk_cotan.h"

#include "hk_geom.h"

#include <string.h>

void hk_cotan_edge_weights(const hk_mesh_topo *t, const double *P, double *w)
{
    memset(w, 0, (size_t)t->edge_count * sizeof *w);
    for (uint32_t f = 0; f < t->triangle_count; f++) {
        const uint32_t *v = t->tris + 3 * (size_t)f;
        for (int k = 0; k < 3; k++) {
            /* the corner at v[k] faces edge (k + 1) % 3, which joins v[k+1] and v[k+2] */
            const double *o = P + 3 * (size_t)v[k], *a = P + 3 * (size_t)v[(k + 1) % 3],
                         *b = P + 3 * (size_t)v[(k + 2) % 3];
            double ea[3], eb[3], x[3];
            hk_v3_sub(ea, a, o);
            hk_v3_sub(eb, b, o);
            hk_v3_cross(x, ea, eb);
            double s = hk_v3_len(x);
            if (s > 0)
                w[t->tri_edge[3 * (size_t)f + (size_t)((k + 1) % 3)]] +=
                    0.5 * hk_v3_dot(ea, eb) / s;
        }
    }
}

double hk_cotan_quadratic(const hk_mesh_topo *t, const double *c, const double *u)
{
    double e = 0;
    for (uint32_t i = 0; i < t->edge_count; i++) {
        double d = u[t->edge_v[2 * (size_t)i]] - u[t->edge_v[2 * (size_t)i + 1]];
        e += c[i] * d * d;
    }
    return e;
}
