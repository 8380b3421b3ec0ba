/* Colour of new or changed vertices: nearest reference vertex (kd-tree), or the harmonic
 * interpolation of the surrounding known colours (uniform-weight Laplace solve: an M-matrix,
 * so the maximum principle holds and colours never leave the range of their boundary). */
#include "hk_geom.h"
#include "hk_holefill.h"
#include "hk_mesh_topo.h"
#include "hk_sparse.h"
#include "hk_spatial.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

hk_status hkp_colour_nearest(hk_mesh *m, const hk_mesh *ref, const uint8_t *is_new)
{
    if (!(m->flags & HK_MESH_COLORS) || !m->colors || !(ref->flags & HK_MESH_COLORS) ||
        !ref->colors)
        return HK_ERR_FAILED;
    hkp_point_index *ix = hkp_point_index_build(ref->positions, ref->vertex_count);
    if (!ix)
        return HK_ERR_NOMEM;
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        if (!is_new[v])
            continue;
        uint32_t r = hkp_point_index_nearest(ix, m->positions + 3 * (size_t)v, INFINITY, NULL);
        if (r != HK_SPATIAL_NONE)
            memcpy(m->colors + 3 * (size_t)v, ref->colors + 3 * (size_t)r, 3);
    }
    hkp_point_index_free(ix);
    return HK_OK;
}

hk_status hkp_colour_harmonic(hk_mesh *m, const uint8_t *is_new, hkp_diag *diag)
{
    if (!(m->flags & HK_MESH_COLORS) || !m->colors) {
        hkp_errf(diag, "the mesh has no colours");
        return HK_ERR_FAILED;
    }
    hkp_mesh_topo t;
    if (hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL)) {
        hkp_errf(diag, "bad triangle index or out of memory");
        return HK_ERR_NOMEM;
    }
    uint32_t *col = malloc(((size_t)m->vertex_count + 1) * sizeof *col);
    uint32_t nu = 0;
    int rc = -2;
    hkp_sparse *A = NULL;
    hkp_sparse_factor *F = NULL;
    double *b = NULL;
    if (!col)
        goto done;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        col[v] = is_new[v] ? nu++ : UINT32_MAX;
    if (!nu) {
        rc = 0;
        goto done;
    }
    A = hkp_sparse_new(nu, 8 * (size_t)nu);
    b = calloc(3 * (size_t)nu, sizeof *b);
    if (!A || !b)
        goto done;
    /* A tiny pull towards the current colour keeps an island of new vertices with no known
     * neighbour solvable (it keeps its interpolated colour). */
    const double eps = 1e-6;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        if (col[v] != UINT32_MAX) {
            if (hkp_sparse_add(A, col[v], col[v], eps))
                goto done;
            for (int d = 0; d < 3; d++)
                b[(size_t)d * nu + col[v]] += eps * m->colors[3 * (size_t)v + d];
        }
    for (uint32_t e = 0; e < t.edge_count; e++) {
        uint32_t a = t.edge_v[2 * e], c = t.edge_v[2 * e + 1];
        if (a == c)
            continue;
        for (int s = 0; s < 2; s++) {
            uint32_t i = s ? c : a, j = s ? a : c;
            if (col[i] == UINT32_MAX)
                continue;
            if (hkp_sparse_add(A, col[i], col[i], 1.0))
                goto done;
            if (col[j] != UINT32_MAX) {
                if (hkp_sparse_add(A, col[i], col[j], -1.0))
                    goto done;
            } else {
                for (int d = 0; d < 3; d++)
                    b[(size_t)d * nu + col[i]] += m->colors[3 * (size_t)j + d];
            }
        }
    }
    hkp_diag e2 = {{0}, NULL, NULL};
    F = hkp_sparse_factorize(A, &e2);
    if (!F) {
        hkp_errf(diag, "harmonic colour: %s", e2.err);
        rc = -1;
        goto done;
    }
    if (hkp_sparse_solve(F, b, b, 3))
        goto done;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        if (col[v] != UINT32_MAX)
            for (int d = 0; d < 3; d++) {
                double x = floor(b[(size_t)d * nu + col[v]] + 0.5);
                m->colors[3 * (size_t)v + d] = (uint8_t)(x < 0 ? 0 : x > 255 ? 255 : x);
            }
    rc = 0;
done:
    if (rc == -2)
        hkp_errf(diag, "out of memory");
    hkp_sparse_factor_free(F);
    hkp_sparse_free(A);
    free(b);
    free(col);
    hkp_topo_free(&t);
    return hkp_status_of(rc, HK_ERR_FAILED);
}
