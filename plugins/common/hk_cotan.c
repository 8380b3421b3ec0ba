#include "hk_cotan.h"

#include "hk_geom.h"

#include <string.h>

void hkp_cotan_edge_weights(const hkp_mesh_topo *t, const double *P, double *w)
{
    memset(w, 0, (size_t)t->edge_count * sizeof *w);
    for (uint32_t f = 0; f < t->triangle_count; f++) {
        const uint32_t *v = t->tris + 3 * (size_t)f;
        for (int k = 0; k < 3; k++)
            /* the corner at v[k] faces edge (k + 1) % 3, which joins v[k+1] and v[k+2] */
            w[t->tri_edge[3 * (size_t)f + (size_t)((k + 1) % 3)]] +=
                0.5 * hkp_tri_cot(P + 3 * (size_t)v[k], P + 3 * (size_t)v[(k + 1) % 3],
                                 P + 3 * (size_t)v[(k + 2) % 3]);
    }
}

double hkp_cotan_quadratic(const hkp_mesh_topo *t, const double *c, const double *u)
{
    double e = 0;
    for (uint32_t i = 0; i < t->edge_count; i++) {
        double d = u[t->edge_v[2 * (size_t)i]] - u[t->edge_v[2 * (size_t)i + 1]];
        e += c[i] * d * d;
    }
    return e;
}
