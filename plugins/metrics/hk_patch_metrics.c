/* metrics.closed and metrics.patch_error: closed 2-manifold check, and per-patch distance to a
 * ground-truth surface. */
#include "hk_geom.h"
#include "hk_metrics.h"
#include "hk_mesh_topo.h"
#include "hk_spatial.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int hkp_closed_check(const hk_mesh *m, hkp_closed_report *r)
{
    memset(r, 0, sizeof *r);
    hkp_mesh_topo t;
    if (hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL))
        return -1;
    hkp_topo_summary s;
    if (hkp_topo_summarize(&t, &s)) {
        hkp_topo_free(&t);
        return -2;
    }
    r->boundary_loops = s.boundary_loops;
    r->boundary_edges = s.boundary_edges;
    r->nonmanifold_edges = s.nonmanifold_edges;
    r->nonmanifold_vertices = s.nonmanifold_vertices;
    r->inconsistent_edges = s.inconsistent_edges;
    r->components = s.components_by_edge;
    r->euler = s.euler;
    /* sum of the component genera of an orientable manifold: 2C - chi - B = 2g */
    r->genus = (2 * (int64_t)s.components_by_edge - s.euler - (int64_t)s.boundary_loops) / 2;
    r->closed_manifold = s.closed && s.edge_manifold && s.oriented && s.nonmanifold_vertices == 0 &&
                         s.triangles > 0;
    hkp_topo_free(&t);
    return 0;
}

int64_t hkp_patch_labels_from_new(const hk_mesh *m, const uint8_t *is_new, uint32_t *label)
{
    hkp_mesh_topo t;
    if (hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL))
        return -1;
    uint32_t *stack = malloc(((size_t)m->triangle_count + 1) * sizeof *stack);
    if (!stack) {
        hkp_topo_free(&t);
        return -2;
    }
    for (uint32_t f = 0; f < m->triangle_count; f++) {
        const uint32_t *v = m->triangles + 3 * (size_t)f;
        label[f] = is_new[v[0]] || is_new[v[1]] || is_new[v[2]] ? UINT32_MAX - 1 : UINT32_MAX;
    }
    uint32_t n = 0;
    for (uint32_t f = 0; f < m->triangle_count; f++) {
        if (label[f] != UINT32_MAX - 1)
            continue;
        uint32_t sp = 0;
        stack[sp++] = f;
        label[f] = n;
        while (sp) {
            uint32_t g = stack[--sp];
            for (int k = 0; k < 3; k++) {
                uint32_t h = t.tri_nbr[3 * g + k];
                if (h != HK_TOPO_NONE && label[h] == UINT32_MAX - 1) {
                    label[h] = n;
                    stack[sp++] = h;
                }
            }
        }
        n++;
    }
    free(stack);
    hkp_topo_free(&t);
    return n;
}

void hkp_patch_error_free(hkp_patch_error *e)
{
    free(e->max);
    free(e->rms);
    free(e->vertices);
    memset(e, 0, sizeof *e);
}

int hkp_patch_error_compute(const hk_mesh *m, const uint32_t *pt, uint32_t np,
                           const hk_mesh *truth, hkp_patch_error *out)
{
    memset(out, 0, sizeof *out);
    out->patch_count = np;
    out->max = calloc(np + 1, sizeof *out->max);
    out->rms = calloc(np + 1, sizeof *out->rms);
    out->vertices = calloc(np + 1, sizeof *out->vertices);
    hkp_tri_index *ix = hkp_tri_index_build(truth->positions, truth->vertex_count,
                                          truth->triangles, truth->triangle_count);
    if (!out->max || !out->rms || !out->vertices || !ix) {
        hkp_tri_index_free(ix);
        hkp_patch_error_free(out);
        return -2;
    }
    double all2 = 0;
    uint64_t alln = 0;
    for (uint32_t f = 0; f < m->triangle_count; f++) {
        uint32_t p = pt[f];
        if (p >= np)
            continue;
        const uint32_t *v = m->triangles + 3 * (size_t)f;
        double s[4][3] = {{0, 0, 0}};
        for (int k = 0; k < 3; k++) {
            hkp_v3_copy(s[k + 1], m->positions + 3 * (size_t)v[k]);
            hkp_v3_madd(s[0], s[0], s[k + 1], 1.0 / 3);
        }
        /* centroid plus the corners: each corner is seen once per incident patch triangle */
        for (int k = 0; k < 4; k++) {
            hkp_closest c;
            if (!hkp_tri_index_closest(ix, s[k], INFINITY, &c))
                continue;
            out->max[p] = fmax(out->max[p], c.distance);
            out->rms[p] += c.distance * c.distance;
            out->vertices[p]++;
            all2 += c.distance * c.distance;
            alln++;
            out->overall_max = fmax(out->overall_max, c.distance);
        }
    }
    for (uint32_t p = 0; p < np; p++)
        out->rms[p] = out->vertices[p] ? sqrt(out->rms[p] / out->vertices[p]) : 0;
    out->overall_rms = alln ? sqrt(all2 / (double)alln) : 0;
    hkp_tri_index_free(ix);
    return 0;
}
