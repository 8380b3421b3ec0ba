/* Volumetric hole filling after Davis, Marschner, Garr & Levoy, "Filling holes in complex
 * surfaces using volumetric diffusion" (3DPVT 2002):
 *  1. a clamped signed distance to the scan is sampled in a narrow band on a regular grid; a
 *     sample is "observed" only when its closest scan point is not on the scan's border (there
 *     the sign is meaningless), the grid's outer layer is observed as outside;
 *  2. the field is diffused into the unobserved samples (Laplace, observed samples fixed) by a
 *     coarse-to-fine Gauss-Seidel cascade: each level starts from the coarser solution, so a few
 *     sweeps per level suffice and the time stays linear in the grid size;
 *  3. the zero set is extracted with marching tetrahedra (hk_isosurface): watertight.
 * keep_original: the scan's holes are triangulated and refined as in hk_liepa (closed manifold
 * by construction) and the new vertices are projected onto the extracted surface; otherwise the
 * largest extracted component is output, vertices snapped to the scan where it is close. */
#include "hk_clock.h"
#include "hk_geom.h"
#include "hk_holefill.h"
#include "hk_isosurface.h"
#include "hk_mesh_topo.h"
#include "hk_spatial.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

void hkp_volfill_opts_default(hkp_volfill_opts *o, double units_per_m)
{
    o->voxel = 0.004 * units_per_m;
    o->keep_original = 1;
    o->reproject = 0.004 * units_per_m;
    o->diffusion_iterations = 40;
    o->max_voxels = 80u * 1000u * 1000u;
}


typedef struct hkp_vgrid {
    uint32_t n[3];
    float *val;
    uint8_t *known;
} hkp_vgrid;

static size_t hkp_vid(const hkp_vgrid *g, uint32_t x, uint32_t y, uint32_t z)
{
    return ((size_t)z * g->n[1] + y) * g->n[0] + x;
}

static void hkp_gs_sweeps(hkp_vgrid *g, uint32_t sweeps)
{
    uint32_t nx = g->n[0], ny = g->n[1], nz = g->n[2];
    size_t sy = nx, sz = (size_t)nx * ny;
    for (uint32_t it = 0; it < sweeps; it++)
        for (uint32_t z = 1; z + 1 < nz; z++)
            for (uint32_t y = 1; y + 1 < ny; y++) {
                size_t i = hkp_vid(g, 1, y, z);
                for (uint32_t x = 1; x + 1 < nx; x++, i++)
                    if (!g->known[i])
                        g->val[i] = (g->val[i - 1] + g->val[i + 1] + g->val[i - sy] +
                                     g->val[i + sy] + g->val[i - sz] + g->val[i + sz]) *
                                    (1.0f / 6.0f);
            }
}

/* Coarse-to-fine diffusion. Returns 0 or -2. */
static int hkp_diffuse(hkp_vgrid *g, uint32_t sweeps, uint32_t level_sweeps, float outside)
{
    if (g->n[0] < 12 || g->n[1] < 12 || g->n[2] < 12) {
        hkp_gs_sweeps(g, sweeps * 20);
        return 0;
    }
    hkp_vgrid c;
    for (int a = 0; a < 3; a++)
        c.n[a] = (g->n[a] + 1) / 2 + 1;
    size_t cn = (size_t)c.n[0] * c.n[1] * c.n[2];
    c.val = malloc(cn * sizeof *c.val);
    c.known = calloc(cn, 1);
    float *acc = calloc(cn, sizeof *acc);
    uint16_t *cnt = calloc(cn, sizeof *cnt);
    if (!c.val || !c.known || !acc || !cnt) {
        free(c.val);
        free(c.known);
        free(acc);
        free(cnt);
        return -2;
    }
    for (uint32_t z = 0; z < g->n[2]; z++)
        for (uint32_t y = 0; y < g->n[1]; y++)
            for (uint32_t x = 0; x < g->n[0]; x++) {
                size_t i = hkp_vid(g, x, y, z);
                if (!g->known[i])
                    continue;
                size_t j = hkp_vid(&c, x / 2, y / 2, z / 2);
                acc[j] += g->val[i];
                cnt[j]++;
            }
    for (uint32_t z = 0; z < c.n[2]; z++)
        for (uint32_t y = 0; y < c.n[1]; y++)
            for (uint32_t x = 0; x < c.n[0]; x++) {
                size_t j = hkp_vid(&c, x, y, z);
                int border = x == 0 || y == 0 || z == 0 || x + 1 == c.n[0] || y + 1 == c.n[1] ||
                             z + 1 == c.n[2];
                if (cnt[j]) {
                    c.val[j] = acc[j] / cnt[j];
                    c.known[j] = 1;
                } else if (border) {
                    c.val[j] = outside;
                    c.known[j] = 1;
                } else {
                    c.val[j] = 0;
                }
            }
    free(acc);
    free(cnt);
    int rc = hkp_diffuse(&c, sweeps, sweeps, outside);
    if (rc == 0) {
        for (uint32_t z = 0; z < g->n[2]; z++)
            for (uint32_t y = 0; y < g->n[1]; y++)
                for (uint32_t x = 0; x < g->n[0]; x++) {
                    size_t i = hkp_vid(g, x, y, z);
                    if (!g->known[i])
                        g->val[i] = c.val[hkp_vid(&c, x / 2, y / 2, z / 2)];
                }
        hkp_gs_sweeps(g, level_sweeps);
    }
    free(c.val);
    free(c.known);
    return rc;
}

/* Keeps the largest edge-connected component of a mesh (in place, lowering its counts). */
static int hkp_keep_largest(hk_mesh *m)
{
    hkp_mesh_topo t;
    if (hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL))
        return -2;
    uint32_t *tc = malloc(((size_t)m->triangle_count + 1) * sizeof *tc);
    uint32_t nc = tc ? hkp_topo_components(&t, HK_TOPO_BY_EDGE, tc) : HK_TOPO_NONE;
    hkp_topo_free(&t);
    if (nc == HK_TOPO_NONE) {
        free(tc);
        return -2;
    }
    uint32_t *size = calloc(nc + 1, sizeof *size), *remap = NULL;
    if (!size) {
        free(tc);
        return -2;
    }
    for (uint32_t f = 0; f < m->triangle_count; f++)
        size[tc[f]]++;
    uint32_t best = 0;
    for (uint32_t c = 1; c < nc; c++)
        if (size[c] > size[best])
            best = c;
    remap = malloc(((size_t)m->vertex_count + 1) * sizeof *remap);
    if (!remap) {
        free(size);
        free(tc);
        return -2;
    }
    for (uint32_t v = 0; v < m->vertex_count; v++)
        remap[v] = UINT32_MAX;
    uint32_t nt = 0, nv = 0;
    for (uint32_t f = 0; f < m->triangle_count; f++) {
        if (tc[f] != best)
            continue;
        for (int k = 0; k < 3; k++) {
            uint32_t v = m->triangles[3 * f + k];
            if (remap[v] == UINT32_MAX) {
                memmove(m->positions + 3 * (size_t)nv, m->positions + 3 * (size_t)v,
                        3 * sizeof(double)); /* v >= nv always: first use order */
                remap[v] = nv++;
            }
            m->triangles[3 * nt + k] = remap[v];
        }
        nt++;
    }
    m->vertex_count = nv;
    m->triangle_count = nt;
    free(remap);
    free(size);
    free(tc);
    return 0;
}

hk_status hkp_volfill(const hk_mesh *in, const hkp_volfill_opts *o, const hkp_mesh_alloc *alloc,
                     hk_mesh **out, hkp_volfill_stats *st, hkp_diag *diag)
{
    *out = NULL;
    const uint8_t *in_col = (in->flags & HK_MESH_COLORS) ? in->colors : NULL;
    memset(st, 0, sizeof *st);
    if (!(o->voxel > 0) || in->triangle_count == 0 || in->vertex_count == 0) {
        hkp_errf(diag, "volumetric fill needs a non-empty mesh and voxel > 0");
        return HK_ERR_FAILED;
    }
    double t0 = hkp_now();
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < in->vertex_count; v++)
        for (int a = 0; a < 3; a++) {
            double x = in->positions[3 * (size_t)v + a];
            if (!isfinite(x)) {
                hkp_errf(diag, "vertex %u: non-finite coordinate", v);
                return HK_ERR_FAILED;
            }
            lo[a] = fmin(lo[a], x);
            hi[a] = fmax(hi[a], x);
        }
    const double h = o->voxel, band = 1.5 * h;
    const int margin = 4;
    hkp_vgrid g;
    double origin[3];
    uint64_t total = 1;
    for (int a = 0; a < 3; a++) {
        origin[a] = lo[a] - margin * h;
        double n = ceil((hi[a] - lo[a]) / h) + 2 * margin + 1;
        if (n > 65535) {
            hkp_errf(diag, "grid too large along axis %d (%.0f samples): raise voxel", a, n);
            return HK_ERR_FAILED;
        }
        g.n[a] = (uint32_t)n;
        st->grid[a] = g.n[a];
        total *= g.n[a];
    }
    if (total > o->max_voxels) {
        hkp_errf(diag, "grid of %u x %u x %u = %llu samples exceeds the limit %llu: raise voxel",
                 g.n[0], g.n[1], g.n[2], (unsigned long long)total,
                 (unsigned long long)o->max_voxels);
        return HK_ERR_FAILED;
    }
    g.val = malloc(total * sizeof *g.val);
    g.known = calloc(total, 1);
    float *adist = malloc(total * sizeof *adist);
    hkp_mesh_topo t;
    int topo_ok = 0, rc = -2;
    uint8_t *vb = NULL;
    /* keep_original: a scratch surface to project onto; otherwise the output itself */
    const hkp_mesh_alloc *iso_alloc = o->keep_original ? &hkp_mesh_malloc : alloc;
    hk_mesh *iso = NULL;
    if (!g.val || !g.known || !adist)
        goto done;
    if (hkp_topo_build(&t, in->vertex_count, in->triangles, in->triangle_count, NULL)) {
        hkp_errf(diag, "triangle index out of range");
        rc = -1;
        goto done;
    }
    topo_ok = 1;
    vb = calloc((size_t)in->vertex_count + 1, 1);
    if (!vb)
        goto done;
    for (uint32_t e = 0; e < t.edge_count; e++)
        if (t.edge_flags[e] & HK_EDGE_BOUNDARY) {
            vb[t.edge_v[2 * e]] = 1;
            vb[t.edge_v[2 * e + 1]] = 1;
            st->holes_before++;
        }
    for (size_t i = 0; i < total; i++) {
        g.val[i] = (float)band;
        adist[i] = INFINITY;
    }
    /* 1. narrow-band signed distance */
    for (uint32_t f = 0; f < in->triangle_count; f++) {
        const uint32_t *tv = in->triangles + 3 * (size_t)f;
        const double *A = in->positions + 3 * (size_t)tv[0], *B = in->positions + 3 * (size_t)tv[1],
                     *C = in->positions + 3 * (size_t)tv[2];
        double nrm[3];
        if (!(hkp_tri_normal(nrm, A, B, C) > 0))
            continue;
        uint32_t i0[3], i1[3];
        for (int a = 0; a < 3; a++) {
            double mn = fmin(A[a], fmin(B[a], C[a])) - band, mx = fmax(A[a], fmax(B[a], C[a])) + band;
            double f0 = ceil((mn - origin[a]) / h), f1 = floor((mx - origin[a]) / h);
            i0[a] = f0 < 0 ? 0 : (uint32_t)f0;
            i1[a] = f1 > g.n[a] - 1 ? g.n[a] - 1 : (uint32_t)f1;
        }
        uint8_t eb[3];
        for (int k = 0; k < 3; k++)
            eb[k] = (t.edge_flags[t.tri_edge[3 * (size_t)f + k]] & HK_EDGE_BOUNDARY) != 0;
        for (uint32_t z = i0[2]; z <= i1[2]; z++)
            for (uint32_t y = i0[1]; y <= i1[1]; y++)
                for (uint32_t x = i0[0]; x <= i1[0]; x++) {
                    double p[3] = {origin[0] + x * h, origin[1] + y * h, origin[2] + z * h};
                    double cp[3], bary[3];
                    double d2 = hkp_closest_point_triangle(p, A, B, C, cp, bary);
                    double d = sqrt(d2);
                    size_t i = hkp_vid(&g, x, y, z);
                    if (d >= band || d > adist[i] + 1e-12 * h)
                        continue;
                    double w[3];
                    hkp_v3_sub(w, p, cp);
                    double s = hkp_v3_dot(w, nrm);
                    if (d >= adist[i] - 1e-12 * h && fabs(s) <= fabs(g.val[i]) * 0.999)
                        continue; /* a tie: keep the more decisive normal */
                    /* on the scan's border the sign is unknown */
                    const double eps = 1e-7;
                    int on_border = 0;
                    for (int k = 0; k < 3; k++) {
                        /* edge k runs corner k -> k+1, opposite corner k+2 */
                        if (eb[k] && bary[(k + 2) % 3] < eps)
                            on_border = 1;
                        if (vb[tv[k]] && bary[k] > 1 - eps)
                            on_border = 1;
                    }
                    adist[i] = (float)d;
                    g.val[i] = (float)(s < 0 ? -d : d);
                    g.known[i] = !on_border;
                }
    }
    free(adist);
    adist = NULL;
    for (uint32_t z = 0; z < g.n[2]; z++)
        for (uint32_t y = 0; y < g.n[1]; y++)
            for (uint32_t x = 0; x < g.n[0]; x++) {
                size_t i = hkp_vid(&g, x, y, z);
                if (x == 0 || y == 0 || z == 0 || x + 1 == g.n[0] || y + 1 == g.n[1] ||
                    z + 1 == g.n[2]) {
                    g.val[i] = (float)band;
                    g.known[i] = 1;
                }
                if (g.known[i])
                    st->known_voxels++;
                else
                    st->unknown_voxels++;
            }
    double t1 = hkp_now();
    st->seconds_sdf = t1 - t0;
    /* 2. diffusion: the finest level starts close to converged, so it gets a third */
    uint32_t fine = o->diffusion_iterations / 3 < 4 ? 4 : o->diffusion_iterations / 3;
    if (hkp_diffuse(&g, o->diffusion_iterations, fine, (float)band))
        goto done;
    double t2 = hkp_now();
    st->seconds_diffuse = t2 - t1;
    /* 3. extraction */
    hkp_iso_grid ig = {{g.n[0], g.n[1], g.n[2]}, {origin[0], origin[1], origin[2]}, {h, h, h}, g.val};
    hk_status is = hkp_isosurface_extract(&ig, 0.0f, iso_alloc,
                                          !o->keep_original && in_col ? HK_MESH_COLORS : 0, &iso,
                                          diag);
    free(g.val);
    g.val = NULL;
    if (is != HK_OK) {
        rc = is == HK_ERR_NOMEM ? -2 : -1;
        goto done;
    }
    if (hkp_keep_largest(iso))
        goto done;
    st->iso_vertices = iso->vertex_count;
    st->iso_triangles = iso->triangle_count;
    double t3 = hkp_now();
    st->seconds_extract = t3 - t2;

    if (o->keep_original) {
        /* Topology from the scan's own holes, geometry from the diffused field. */
        hkp_liepa_opts lo2;
        hkp_liepa_opts_default(&lo2);
        lo2.fairing = HK_FAIR_BIHARMONIC; /* a smooth start, then projected */
        hkp_liepa_stats ls;
        /* the index first: nothing may fail once the output is asked for */
        hkp_tri_index *ix = hkp_tri_index_build(iso->positions, iso->vertex_count, iso->triangles,
                                              iso->triangle_count);
        if (!ix) {
            rc = -2;
            goto done;
        }
        rc = hkp_liepa_fill(in, &lo2, alloc, out, NULL, &ls, diag);
        if (rc) {
            hkp_tri_index_free(ix);
            goto done;
        }
        hk_mesh *om = *out;
        for (uint32_t v = ls.first_new_vertex; v < om->vertex_count; v++) {
            hkp_closest c;
            if (hkp_tri_index_closest(ix, om->positions + 3 * (size_t)v, 4 * h, &c))
                hkp_v3_copy(om->positions + 3 * (size_t)v, c.point);
        }
        hkp_tri_index_free(ix);
        st->kept_triangles = om->triangle_count - ls.new_triangles;
        st->patch_triangles = ls.new_triangles;
    } else {
        hkp_tri_index *ix = hkp_tri_index_build(in->positions, in->vertex_count, in->triangles,
                                              in->triangle_count);
        hkp_point_index *px = in_col ? hkp_point_index_build(in->positions, in->vertex_count)
                                    : NULL;
        if (!ix || (in_col && !px)) {
            hkp_tri_index_free(ix);
            hkp_point_index_free(px);
            rc = -2;
            goto done;
        }
        hk_mesh *om = iso; /* extracted into the output, cut to its largest component */
        iso = NULL;
        *out = om;
        for (uint32_t v = 0; v < om->vertex_count; v++) {
            double *p = om->positions + 3 * (size_t)v;
            hkp_closest c;
            if (o->reproject > 0 && hkp_tri_index_closest(ix, p, o->reproject, &c)) {
                hkp_v3_copy(p, c.point);
                st->reprojected++;
            }
            if (px) {
                uint32_t r = hkp_point_index_nearest(px, p, INFINITY, NULL);
                memcpy(om->colors + 3 * (size_t)v, in_col + 3 * (size_t)r, 3);
            }
        }
        hkp_tri_index_free(ix);
        hkp_point_index_free(px);
        st->patch_triangles = om->triangle_count;
    }
    st->seconds_stitch = hkp_now() - t3;
    rc = 0;
done:
    if (rc == -2)
        hkp_errf(diag, "out of memory");
    hkp_mesh_release(iso_alloc, iso);
    free(adist);
    free(g.val);
    free(g.known);
    free(vb);
    if (topo_ok)
        hkp_topo_free(&t);
    return hkp_status_of(rc, HK_ERR_FAILED);
}
