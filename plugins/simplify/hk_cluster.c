/* Vertex clustering on a uniform grid (Rossignac & Borrel 1993) with the quadric-optimal
 * representative per cell (Lindstrom 2000). See hk_simplify.h.
 * Topology is not preserved: thin parts may collapse, cells may join separate sheets (non-manifold
 * edges are possible). Degenerate triangles and duplicates (same three cells, either
 * orientation) are removed, keeping the first in input order. */
#include "hk_simplify.h"
#include "hk_diag.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NONE UINT32_MAX

typedef struct key_idx {
    uint64_t key;
    uint32_t idx;
    uint32_t pad;
} key_idx;

static int cmp_key_idx(const void *a, const void *b)
{
    const key_idx *x = a, *y = b;
    if (x->key != y->key)
        return x->key < y->key ? -1 : 1;
    return x->idx < y->idx ? -1 : (x->idx > y->idx);
}

typedef struct tri_key {
    uint32_t s[3]; /* sorted corners */
    uint32_t t;    /* triangle */
} tri_key;

static int cmp_tri_key(const void *a, const void *b)
{
    const tri_key *x = a, *y = b;
    for (int k = 0; k < 3; k++)
        if (x->s[k] != y->s[k])
            return x->s[k] < y->s[k] ? -1 : 1;
    return x->t < y->t ? -1 : (x->t > y->t);
}

/* One clustering pass at cell size h. */
/* Writes into out (room for nv vertices and nt triangles, which no pass exceeds). */
static int cluster_pass(const double *pos, const uint8_t *col, uint32_t nv, const uint32_t *tris,
                        uint32_t nt, const double lo[3], double h, hk_mesh *out,
                        uint32_t *source_vertex)
{
    size_t n = nv;
    key_idx *ki = malloc((n ? n : 1) * sizeof(*ki));
    uint32_t *cell = malloc((n ? n : 1) * sizeof(*cell));
    if (!ki || !cell) {
        free(ki);
        free(cell);
        return -2;
    }
    for (size_t i = 0; i < n; i++) {
        uint64_t c[3];
        for (int k = 0; k < 3; k++) {
            double f = floor((pos[3 * i + k] - lo[k]) / h);
            c[k] = f < 0 ? 0 : (f > 2097151.0 ? 2097151u : (uint64_t)f);
        }
        ki[i].key = (c[0] << 42) | (c[1] << 21) | c[2];
        ki[i].idx = (uint32_t)i;
        ki[i].pad = 0;
    }
    qsort(ki, n, sizeof(*ki), cmp_key_idx);
    uint32_t ncell = 0;
    for (size_t i = 0; i < n; i++) {
        if (i > 0 && ki[i].key != ki[i - 1].key)
            ncell++;
        cell[ki[i].idx] = ncell;
    }
    if (n)
        ncell++;
    /* Per cell: plane quadric (10), position sum (3), colour sum (3), count, first vertex. */
    double *q = calloc((size_t)(ncell ? ncell : 1) * 16, sizeof(double));
    uint32_t *cnt = calloc(ncell ? ncell : 1, sizeof(uint32_t));
    uint32_t *first = malloc((ncell ? ncell : 1) * sizeof(uint32_t));
    uint32_t *remap = malloc((ncell ? ncell : 1) * sizeof(uint32_t));
    tri_key *tk = malloc((nt ? nt : 1) * sizeof(*tk));
    if (!q || !cnt || !first || !remap || !tk) {
        free(ki);
        free(cell);
        free(q);
        free(cnt);
        free(first);
        free(remap);
        free(tk);
        return -2;
    }
    for (uint32_t c = 0; c < ncell; c++) {
        first[c] = NONE;
        remap[c] = NONE;
    }
    for (size_t i = 0; i < n; i++) {
        uint32_t c = cell[i];
        double *qc = q + 16 * (size_t)c;
        for (int k = 0; k < 3; k++)
            qc[10 + k] += pos[3 * i + k];
        cnt[c]++;
        if (first[c] == NONE)
            first[c] = (uint32_t)i;
        if (col)
            for (int k = 0; k < 3; k++)
                qc[13 + k] += col[3 * i + k];
    }
    for (size_t t = 0; t < nt; t++) {
        const uint32_t *v = tris + 3 * t;
        const double *a = pos + 3 * (size_t)v[0], *b = pos + 3 * (size_t)v[1],
                     *c = pos + 3 * (size_t)v[2];
        double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
        double l = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        if (!(l > 0.0))
            continue;
        double w = 0.5 * l;
        for (int k = 0; k < 3; k++)
            nrm[k] /= l;
        double d = -(nrm[0] * a[0] + nrm[1] * a[1] + nrm[2] * a[2]);
        double f[10] = {nrm[0] * nrm[0], nrm[0] * nrm[1], nrm[0] * nrm[2], nrm[1] * nrm[1],
                        nrm[1] * nrm[2], nrm[2] * nrm[2], d * nrm[0], d * nrm[1],
                        d * nrm[2], d * d};
        for (int k = 0; k < 3; k++) {
            double *qc = q + 16 * (size_t)cell[v[k]];
            for (int j = 0; j < 10; j++)
                qc[j] += w * f[j];
        }
    }
    /* Surviving triangles: distinct cells, no duplicate cell triple. */
    uint32_t nk = 0;
    for (size_t t = 0; t < nt; t++) {
        uint32_t a = cell[tris[3 * t]], b = cell[tris[3 * t + 1]], c = cell[tris[3 * t + 2]];
        if (a == b || b == c || a == c)
            continue;
        uint32_t s0 = a < b ? a : b, s2 = a < b ? b : a;
        uint32_t s1;
        if (c < s0) {
            s1 = s0;
            s0 = c;
        } else if (c > s2) {
            s1 = s2;
            s2 = c;
        } else {
            s1 = c;
        }
        tk[nk].s[0] = s0;
        tk[nk].s[1] = s1;
        tk[nk].s[2] = s2;
        tk[nk].t = (uint32_t)t;
        nk++;
    }
    qsort(tk, nk, sizeof(*tk), cmp_tri_key);
    uint8_t *keep = calloc(nt ? nt : 1, 1);
    if (!keep) {
        free(ki);
        free(cell);
        free(q);
        free(cnt);
        free(first);
        free(remap);
        free(tk);
        return -2;
    }
    uint32_t nfo = 0;
    for (uint32_t i = 0; i < nk; i++) {
        if (i > 0 && memcmp(tk[i].s, tk[i - 1].s, sizeof(tk[i].s)) == 0)
            continue;
        keep[tk[i].t] = 1;
        nfo++;
    }
    uint32_t nvo = 0;
    for (size_t t = 0; t < nt; t++)
        if (keep[t])
            for (int k = 0; k < 3; k++)
                remap[cell[tris[3 * t + k]]] = 0;
    for (uint32_t c = 0; c < ncell; c++)
        if (remap[c] == 0)
            remap[c] = nvo++;
    int rc = 0;
    for (uint32_t c = 0; c < ncell; c++) {
        uint32_t o = remap[c];
        if (o == NONE)
            continue;
        const double *qc = q + 16 * (size_t)c;
        double mean[3], p[3];
        for (int k = 0; k < 3; k++)
            mean[k] = qc[10 + k] / cnt[c];
        /* Solve the quadric around the mean; keep the mean if ill-posed or leaving the cell. */
        const double *m = qc;
        double r[3] = {-(m[0] * mean[0] + m[1] * mean[1] + m[2] * mean[2] + m[6]),
                       -(m[1] * mean[0] + m[3] * mean[1] + m[4] * mean[2] + m[7]),
                       -(m[2] * mean[0] + m[4] * mean[1] + m[5] * mean[2] + m[8])};
        double i00 = m[3] * m[5] - m[4] * m[4], i01 = m[2] * m[4] - m[1] * m[5],
               i02 = m[1] * m[4] - m[2] * m[3];
        double det = m[0] * i00 + m[1] * i01 + m[2] * i02;
        double tr = m[0] + m[3] + m[5];
        memcpy(p, mean, sizeof(p));
        if (tr > 0.0 && fabs(det) > 1e-6 * tr * tr * tr) {
            double i11 = m[0] * m[5] - m[2] * m[2], i12 = m[1] * m[2] - m[0] * m[4],
                   i22 = m[0] * m[3] - m[1] * m[1];
            double d[3] = {(i00 * r[0] + i01 * r[1] + i02 * r[2]) / det,
                           (i01 * r[0] + i11 * r[1] + i12 * r[2]) / det,
                           (i02 * r[0] + i12 * r[1] + i22 * r[2]) / det};
            if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= h * h)
                for (int k = 0; k < 3; k++)
                    p[k] = mean[k] + d[k];
        }
        memcpy(out->positions + 3 * (size_t)o, p, sizeof(p));
        if (source_vertex)
            source_vertex[o] = first[c];
        if (col)
            for (int k = 0; k < 3; k++)
                out->colors[3 * (size_t)o + k] = (uint8_t)(qc[13 + k] / cnt[c] + 0.5);
    }
    uint32_t j = 0;
    for (size_t t = 0; t < nt; t++)
        if (keep[t]) {
            for (int k = 0; k < 3; k++)
                out->triangles[3 * (size_t)j + k] = remap[cell[tris[3 * t + k]]];
            j++;
        }
    out->vertex_count = nvo;
    out->triangle_count = nfo;
    free(keep);
    free(ki);
    free(cell);
    free(q);
    free(cnt);
    free(first);
    free(remap);
    free(tk);
    return rc;
}

hk_status hkp_cluster_simplify(const hk_mesh *in, const hkp_cluster_opts *opts, hk_mesh *out,
                              uint32_t *source_vertex, hkp_simplify_stats *stats, hkp_diag *diag)
{
    const double *positions = in->positions;
    const uint8_t *colors = (in->flags & HK_MESH_COLORS) ? in->colors : NULL;
    const uint32_t *triangles = in->triangles;
    uint32_t vertex_count = in->vertex_count, triangle_count = in->triangle_count;
    memset(stats, 0, sizeof *stats);
    hk_status room = hkp_simplify_check_room(in, out, diag);
    if (room)
        return room;
    if (!opts || !(opts->cell_size >= 0.0) || (opts->cell_size == 0.0 && opts->target_faces == 0)) {
        hkp_errf(diag, "expected cell_size > 0 or target_faces > 0");
        return HK_ERR_INPUT;
    }
    for (size_t t = 0; t < triangle_count; t++)
        for (int k = 0; k < 3; k++)
            if (triangles[3 * t + k] >= vertex_count) {
                hkp_errf(diag, "triangle %zu corner %d references vertex %u, expected "
                       "an index below the vertex count %u",
                       t, k, triangles[3 * t + k], vertex_count);
                return HK_ERR_INPUT;
            }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < vertex_count; i++)
        for (int k = 0; k < 3; k++) {
            double x = positions[3 * i + k];
            if (!isfinite(x)) {
                hkp_errf(diag, "vertex %zu has a non-finite coordinate",
                       i);
                return HK_ERR_INPUT;
            }
            lo[k] = x < lo[k] ? x : lo[k];
            hi[k] = x > hi[k] ? x : hi[k];
        }
    double h = opts->cell_size;
    if (h > 0.0) {
        stats->max_error = h;
        return hkp_status_of(cluster_pass(positions, colors, vertex_count, triangles,
                                          triangle_count, lo, h, out, source_vertex),
                             HK_ERR_INPUT);
    }
    double area = 0.0;
    for (size_t t = 0; t < triangle_count; t++) {
        const double *a = positions + 3 * (size_t)triangles[3 * t],
                     *b = positions + 3 * (size_t)triangles[3 * t + 1],
                     *c = positions + 3 * (size_t)triangles[3 * t + 2];
        double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double x = e1[1] * e2[2] - e1[2] * e2[1], y = e1[2] * e2[0] - e1[0] * e2[2],
               z = e1[0] * e2[1] - e1[1] * e2[0];
        area += 0.5 * sqrt(x * x + y * y + z * z);
    }
    if (!(area > 0.0)) {
        hkp_errf(diag, "the mesh has no area to derive a cell size from");
        return HK_ERR_INPUT;
    }
    /* About two faces per occupied cell; then correct from the observed count a few times,
     * keeping the pass closest to the target from above (or the last). */
    h = sqrt(2.0 * area / opts->target_faces);
    for (int it = 0; it < 5; it++) {
        /* each pass overwrites out; the last one stays */
        int rc = cluster_pass(positions, colors, vertex_count, triangles, triangle_count, lo, h,
                              out, source_vertex);
        if (rc)
            return hkp_status_of(rc, HK_ERR_INPUT);
        stats->max_error = h;
        double ratio =
            out->triangle_count ? (double)out->triangle_count / opts->target_faces : 0.0;
        int last = it == 4 || (ratio <= 1.0 && ratio > 0.97);
        if (last)
            return HK_OK;
        /* faces ~ 1/h^2; aim slightly under the target so the result does not exceed it */
        h *= ratio > 0.0 ? sqrt(ratio / 0.985) : 0.5;
    }
    return HK_OK;
}
