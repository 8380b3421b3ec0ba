#include "hk_subdivide.h"

#include "hk_mesh_topo.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double loop_beta(uint32_t n)
{
    double c = 0.375 + 0.25 * cos(2.0 * M_PI / (double)n);
    return (0.625 - c * c) / (double)n;
}

int hkp_loop_subdivide(const double *positions, uint32_t vertex_count, const uint32_t *triangles,
                      uint32_t triangle_count, const hkp_mesh_alloc *alloc, hk_mesh **out)
{
    *out = NULL;
    for (uint32_t t = 0; t < triangle_count; t++) {
        const uint32_t *c = triangles + 3 * (size_t)t;
        if (c[0] >= vertex_count || c[1] >= vertex_count || c[2] >= vertex_count)
            return -1;
        if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0])
            return -1;
    }
    if (triangle_count > UINT32_MAX / 4)
        return -1;
    hkp_mesh_topo topo;
    int rc = hkp_topo_build(&topo, vertex_count, triangles, triangle_count, NULL);
    if (rc)
        return rc == -1 ? -1 : -2;
    if ((uint64_t)vertex_count + topo.edge_count >= UINT32_MAX) {
        hkp_topo_free(&topo);
        return -1;
    }
    uint32_t nv = vertex_count + topo.edge_count, nt = 4 * triangle_count;
    /* Per old vertex: sums and counts of all neighbours and of boundary neighbours, and whether
     * it must stay put (non-manifold edge or bow-tie). */
    double *sum_all = calloc(3 * (size_t)vertex_count + 1, sizeof(double));
    double *sum_bnd = calloc(3 * (size_t)vertex_count + 1, sizeof(double));
    uint32_t *n_all = calloc((size_t)vertex_count + 1, sizeof(uint32_t));
    uint32_t *n_bnd = calloc((size_t)vertex_count + 1, sizeof(uint32_t));
    uint8_t *fixed = calloc((size_t)vertex_count + 1, 1);
    hk_mesh *o = NULL;
    if (!sum_all || !sum_bnd || !n_all || !n_bnd || !fixed ||
        hkp_topo_nonmanifold_vertices(&topo, fixed) == HK_TOPO_NONE ||
        !(o = alloc->mesh_new(alloc->user, nv, nt, 0))) {
        rc = -2;
        goto done;
    }
    for (uint32_t e = 0; e < topo.edge_count; e++) {
        uint32_t a = topo.edge_v[2 * e], b = topo.edge_v[2 * e + 1];
        uint32_t val = hkp_topo_edge_valence(&topo, e);
        const double *pa = positions + 3 * (size_t)a, *pb = positions + 3 * (size_t)b;
        double *q = o->positions + 3 * ((size_t)vertex_count + e);
        if (val == 2) {
            const uint32_t *tt = topo.et_tri + topo.et_offset[e];
            double opp[3] = {0, 0, 0};
            for (int s = 0; s < 2; s++) {
                const uint32_t *c = triangles + 3 * (size_t)tt[s];
                for (int k = 0; k < 3; k++)
                    if (c[k] != a && c[k] != b)
                        for (int j = 0; j < 3; j++)
                            opp[j] += positions[3 * (size_t)c[k] + j];
            }
            for (int j = 0; j < 3; j++)
                q[j] = 0.375 * (pa[j] + pb[j]) + 0.125 * opp[j];
        } else {
            for (int j = 0; j < 3; j++)
                q[j] = 0.5 * (pa[j] + pb[j]);
        }
        if (val > 2)
            fixed[a] = fixed[b] = 1;
        for (int j = 0; j < 3; j++) {
            sum_all[3 * (size_t)a + j] += pb[j];
            sum_all[3 * (size_t)b + j] += pa[j];
        }
        n_all[a]++;
        n_all[b]++;
        if (val == 1) {
            for (int j = 0; j < 3; j++) {
                sum_bnd[3 * (size_t)a + j] += pb[j];
                sum_bnd[3 * (size_t)b + j] += pa[j];
            }
            n_bnd[a]++;
            n_bnd[b]++;
        }
    }
    for (uint32_t v = 0; v < vertex_count; v++) {
        const double *p = positions + 3 * (size_t)v;
        double *q = o->positions + 3 * (size_t)v;
        if (fixed[v] || n_all[v] == 0 || (n_bnd[v] != 0 && n_bnd[v] != 2)) {
            memcpy(q, p, 3 * sizeof(double));
        } else if (n_bnd[v] == 2) {
            for (int j = 0; j < 3; j++)
                q[j] = 0.75 * p[j] + 0.125 * sum_bnd[3 * (size_t)v + j];
        } else {
            double beta = loop_beta(n_all[v]);
            double w = 1.0 - (double)n_all[v] * beta;
            for (int j = 0; j < 3; j++)
                q[j] = w * p[j] + beta * sum_all[3 * (size_t)v + j];
        }
    }
    for (uint32_t t = 0; t < triangle_count; t++) {
        const uint32_t *c = triangles + 3 * (size_t)t;
        /* tri_edge[3t+k] joins corner k and corner k+1 */
        uint32_t ab = vertex_count + topo.tri_edge[3 * (size_t)t + 0];
        uint32_t bc = vertex_count + topo.tri_edge[3 * (size_t)t + 1];
        uint32_t ca = vertex_count + topo.tri_edge[3 * (size_t)t + 2];
        uint32_t kids[12] = {c[0], ab, ca, ab, c[1], bc, ca, bc, c[2], ab, bc, ca};
        memcpy(o->triangles + 12 * (size_t)t, kids, sizeof(kids));
    }
    *out = o;
    rc = 0;
done:
    free(sum_all);
    free(sum_bnd);
    free(n_all);
    free(n_bnd);
    free(fixed);
    hkp_topo_free(&topo);
    return rc;
}
