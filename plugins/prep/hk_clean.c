/* clean.mesh core: vertex merge, degenerate/duplicate faces, non-manifold edges, debris,
 * bow-tie vertices, consistent outward winding, unreferenced vertices. */
#include "hk_prep.h"
#include "hk_diag.h"

#include "hk_geom.h"
#include "hk_mesh_topo.h"
#include "hk_spatial.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void hkp_clean_params_default(hkp_clean_params *p)
{
    p->merge_tolerance = 1e-6;
    p->merge_relative = 1;
    p->min_component_area_fraction = 0.01;
    p->min_component_face_fraction = 0.0;
    p->keep_largest_only = 0;
    p->fix_nonmanifold = 1;
    p->orient = 1;
    p->cancel = NULL;
}

/* The working mesh: vertex attributes plus triangles with their winding relative to the input
 * (its own form because merging, debris removal and bow-tie splits change the counts; the
 * output is asked for once they are known). */
typedef struct hkp_work {
    uint32_t nv, nt;
    double *pos;
    float *nrm;
    uint8_t *col;
    uint32_t *tri;
    uint8_t *tflip;
} hkp_work;

static void hkp_work_free(hkp_work *w)
{
    free(w->pos);
    free(w->nrm);
    free(w->col);
    free(w->tri);
    free(w->tflip);
    memset(w, 0, sizeof *w);
}

/* Keeps the triangles with keep[t] != 0, in order. */
static void hkp_work_compact(hkp_work *w, const uint8_t *keep)
{
    uint32_t n = 0;
    for (uint32_t t = 0; t < w->nt; t++) {
        if (!keep[t])
            continue;
        memmove(w->tri + 3 * (size_t)n, w->tri + 3 * (size_t)t, 3 * sizeof(uint32_t));
        w->tflip[n] = w->tflip[t];
        n++;
    }
    w->nt = n;
}

static const double *hkp_wp(const hkp_work *w, uint32_t v) { return w->pos + 3 * (size_t)v; }

static void hkp_tri_normal_w(const hkp_work *w, uint32_t t, double n[3])
{
    const uint32_t *c = w->tri + 3 * (size_t)t;
    hkp_tri_normal(n, hkp_wp(w, c[0]), hkp_wp(w, c[1]), hkp_wp(w, c[2]));
}

/* ---- 1. vertex merge ---------------------------------------------------------------------- */
static hk_status hkp_merge_vertices(const hk_mesh *in, double tol, uint32_t *rep,
                                   uint32_t *merged)
{
    uint32_t nv = in->vertex_count;
    *merged = 0;
    for (uint32_t v = 0; v < nv; v++)
        rep[v] = HK_TOPO_NONE;
    hkp_point_index *ix = hkp_point_index_build(in->positions, nv);
    uint32_t cap = 64;
    uint32_t *buf = malloc(cap * sizeof *buf);
    if (!ix || !buf) {
        hkp_point_index_free(ix);
        free(buf);
        return HK_ERR_NOMEM;
    }
    /* Lowest index wins and there is no chaining: u joins v only if it lies within tol of v
     * itself, so a dense run of points can never collapse into one. */
    for (uint32_t v = 0; v < nv; v++) {
        if (rep[v] != HK_TOPO_NONE)
            continue;
        rep[v] = v;
        const double *q = in->positions + 3 * (size_t)v;
        uint32_t n = hkp_point_index_radius(ix, q, tol, buf, cap);
        if (n > cap) {
            while (cap < n)
                cap *= 2;
            uint32_t *nb = realloc(buf, cap * sizeof *buf);
            if (!nb) {
                hkp_point_index_free(ix);
                free(buf);
                return HK_ERR_NOMEM;
            }
            buf = nb;
            n = hkp_point_index_radius(ix, q, tol, buf, cap);
        }
        for (uint32_t i = 0; i < n; i++)
            if (rep[buf[i]] == HK_TOPO_NONE) {
                rep[buf[i]] = v;
                (*merged)++;
            }
    }
    hkp_point_index_free(ix);
    free(buf);
    return HK_OK;
}

/* ---- 2. degenerate and duplicate faces ---------------------------------------------------- */
static void hkp_sort3(const uint32_t *c, uint32_t s[3])
{
    uint32_t a = c[0], b = c[1], d = c[2], x;
    if (a > b) { x = a; a = b; b = x; }
    if (b > d) { x = b; b = d; d = x; }
    if (a > b) { x = a; a = b; b = x; }
    s[0] = a;
    s[1] = b;
    s[2] = d;
}

static uint64_t hkp_hash3(const uint32_t s[3])
{
    uint64_t h = s[0] * 0x9e3779b97f4a7c15ull;
    h ^= (s[1] + 0x632be59bd9b4e019ull) * 0xc2b2ae3d27d4eb4full;
    h ^= (s[2] + 0x85ebca77c2b2ae63ull) * 0x165667b19e3779f9ull;
    h ^= h >> 29;
    return h;
}

static hk_status hkp_remove_bad_faces(hkp_work *w, hkp_clean_stats *st)
{
    size_t cap = 16;
    while (cap < 2 * (size_t)w->nt + 1)
        cap <<= 1;
    uint32_t *table = malloc(cap * sizeof *table);
    uint8_t *keep = malloc((size_t)w->nt + 1);
    if (!table || !keep) {
        free(table);
        free(keep);
        return HK_ERR_NOMEM;
    }
    memset(table, 0xff, cap * sizeof *table);
    for (uint32_t t = 0; t < w->nt; t++) {
        const uint32_t *c = w->tri + 3 * (size_t)t;
        keep[t] = 0;
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
            st->degenerate_faces++;
            continue;
        }
        /* zero area up to rounding: |cross| tiny against the longest edge squared */
        double n[3];
        const double *a = hkp_wp(w, c[0]), *b = hkp_wp(w, c[1]), *d = hkp_wp(w, c[2]);
        hkp_tri_cross(n, a, b, d);
        double l2 = fmax(hkp_v3_dist2(a, b), fmax(hkp_v3_dist2(b, d), hkp_v3_dist2(a, d)));
        if (hkp_v3_len(n) <= 1e-12 * l2) {
            st->degenerate_faces++;
            continue;
        }
        uint32_t s[3], s2[3];
        hkp_sort3(c, s);
        size_t i = (size_t)hkp_hash3(s) & (cap - 1);
        int dup = 0;
        while (table[i] != UINT32_MAX) {
            hkp_sort3(w->tri + 3 * (size_t)table[i], s2);
            if (s2[0] == s[0] && s2[1] == s[1] && s2[2] == s[2]) {
                dup = 1;
                break;
            }
            i = (i + 1) & (cap - 1);
        }
        if (dup) {
            st->duplicate_faces++;
            continue;
        }
        table[i] = t;
        keep[t] = 1;
    }
    hkp_work_compact(w, keep);
    free(table);
    free(keep);
    return HK_OK;
}

/* ---- 3. non-manifold edges ---------------------------------------------------------------- */
static hk_status hkp_fix_nonmanifold_edges(hkp_work *w, hkp_clean_stats *st)
{
    hkp_mesh_topo topo;
    if (hkp_topo_build(&topo, w->nv, w->tri, w->nt, NULL) != 0)
        return HK_ERR_NOMEM;
    uint8_t *keep = malloc((size_t)w->nt + 1);
    uint32_t *alive = NULL;
    uint32_t alive_cap = 0;
    if (!keep) {
        hkp_topo_free(&topo);
        return HK_ERR_NOMEM;
    }
    memset(keep, 1, (size_t)w->nt + 1);
    for (uint32_t e = 0; e < topo.edge_count; e++) {
        if (!(topo.edge_flags[e] & HK_EDGE_NONMANIFOLD))
            continue;
        uint32_t n = 0, val = hkp_topo_edge_valence(&topo, e);
        if (val > alive_cap) {
            uint32_t *na = realloc(alive, (size_t)val * sizeof *na);
            if (!na) {
                free(alive);
                free(keep);
                hkp_topo_free(&topo);
                return HK_ERR_NOMEM;
            }
            alive = na;
            alive_cap = val;
        }
        for (uint32_t s = topo.et_offset[e]; s < topo.et_offset[e + 1]; s++)
            if (keep[topo.et_tri[s]])
                alive[n++] = topo.et_tri[s];
        if (n <= 2)
            continue;
        /* Keep the pair that continues the surface best: opposite directions along the edge
         * (a consistent manifold pair) first, then the flattest dihedral (largest n_i . n_j);
         * a fin folded back onto the surface has n_i . n_j near -1. */
        uint32_t a = topo.edge_v[2 * (size_t)e], b = topo.edge_v[2 * (size_t)e + 1];
        double best = -INFINITY;
        uint32_t bi = 0, bj = 1;
        for (uint32_t i = 0; i < n; i++)
            for (uint32_t j = i + 1; j < n; j++) {
                int ki = hkp_topo_tri_edge_index(&topo, alive[i], a, b);
                int kj = hkp_topo_tri_edge_index(&topo, alive[j], a, b);
                int di = w->tri[3 * (size_t)alive[i] + (uint32_t)ki] == a;
                int dj = w->tri[3 * (size_t)alive[j] + (uint32_t)kj] == a;
                double ni[3], nj[3];
                hkp_tri_normal_w(w, alive[i], ni);
                hkp_tri_normal_w(w, alive[j], nj);
                double score = (di != dj ? 4.0 : 0.0) + hkp_v3_dot(ni, nj);
                if (score > best) {
                    best = score;
                    bi = i;
                    bj = j;
                }
            }
        for (uint32_t i = 0; i < n; i++)
            if (i != bi && i != bj) {
                keep[alive[i]] = 0;
                st->nonmanifold_faces_removed++;
            }
        st->nonmanifold_edges_fixed++;
    }
    hkp_topo_free(&topo);
    hkp_work_compact(w, keep);
    free(keep);
    free(alive);
    return HK_OK;
}

/* ---- 4. debris ------------------------------------------------------------------------------ */
static hk_status hkp_remove_debris(hkp_work *w, const hkp_clean_params *p, hkp_clean_stats *st)
{
    if (w->nt == 0)
        return HK_OK;
    hkp_mesh_topo topo;
    if (hkp_topo_build(&topo, w->nv, w->tri, w->nt, NULL) != 0)
        return HK_ERR_NOMEM;
    uint32_t *tc = malloc((size_t)w->nt * sizeof *tc);
    uint8_t *keep = malloc((size_t)w->nt);
    hkp_topo_component *cs = NULL;
    uint32_t nc = tc ? hkp_topo_components(&topo, HK_TOPO_BY_EDGE, tc) : HK_TOPO_NONE;
    if (nc != HK_TOPO_NONE)
        cs = malloc((size_t)nc * sizeof *cs);
    if (!tc || !keep || !cs ||
        hkp_topo_component_stats(&topo, tc, nc, NULL, w->pos, cs) != 0) {
        free(tc);
        free(keep);
        free(cs);
        hkp_topo_free(&topo);
        return HK_ERR_NOMEM;
    }
    uint32_t largest = 0;
    for (uint32_t c = 1; c < nc; c++)
        if (cs[c].area > cs[largest].area ||
            (cs[c].area == cs[largest].area && cs[c].triangles > cs[largest].triangles))
            largest = c;
    uint32_t max_faces = 0;
    for (uint32_t c = 0; c < nc; c++)
        if (cs[c].triangles > max_faces)
            max_faces = cs[c].triangles;
    uint8_t *drop = malloc((size_t)nc + 1);
    if (!drop) {
        free(tc);
        free(keep);
        free(cs);
        hkp_topo_free(&topo);
        return HK_ERR_NOMEM;
    }
    for (uint32_t c = 0; c < nc; c++) {
        int d = 0;
        if (p->keep_largest_only && c != largest)
            d = 1;
        if (cs[c].area < p->min_component_area_fraction * cs[largest].area)
            d = 1;
        if ((double)cs[c].triangles < p->min_component_face_fraction * (double)max_faces)
            d = 1;
        if (c == largest)
            d = 0;
        if (d) {
            st->debris_components++;
            st->debris_faces += cs[c].triangles;
        }
        drop[c] = (uint8_t)d;
    }
    for (uint32_t t = 0; t < w->nt; t++)
        keep[t] = !drop[tc[t]];
    st->components = nc - st->debris_components;
    hkp_topo_free(&topo);
    hkp_work_compact(w, keep);
    free(drop);
    free(tc);
    free(keep);
    free(cs);
    return HK_OK;
}

/* ---- 5. bow-tie vertices -------------------------------------------------------------------- */
static hk_status hkp_split_bowties(hkp_work *w, hkp_clean_stats *st)
{
    hkp_mesh_topo topo;
    if (hkp_topo_build(&topo, w->nv, w->tri, w->nt, NULL) != 0)
        return HK_ERR_NOMEM;
    uint32_t maxv = 1;
    for (uint32_t v = 0; v < w->nv; v++)
        if (topo.vt_offset[v + 1] - topo.vt_offset[v] > maxv)
            maxv = topo.vt_offset[v + 1] - topo.vt_offset[v];
    uint32_t *buf = malloc(2 * (size_t)maxv * sizeof *buf);
    uint32_t *tri2 = malloc((3 * (size_t)w->nt + 1) * sizeof *tri2);
    if (!buf || !tri2) {
        free(buf);
        free(tri2);
        hkp_topo_free(&topo);
        return HK_ERR_NOMEM;
    }
    uint32_t extra = 0;
    for (uint32_t v = 0; v < w->nv; v++) {
        uint32_t f = hkp_topo_vertex_fans(&topo, v, buf, buf + maxv);
        if (f > 1) {
            extra += f - 1;
            st->nonmanifold_vertices_fixed++;
        }
    }
    if (extra == 0) {
        free(buf);
        free(tri2);
        hkp_topo_free(&topo);
        return HK_OK;
    }
    size_t nv2 = (size_t)w->nv + extra;
    double *pos = realloc(w->pos, 3 * nv2 * sizeof *pos);
    if (pos)
        w->pos = pos;
    float *nrm = w->nrm ? realloc(w->nrm, 3 * nv2 * sizeof *nrm) : NULL;
    if (nrm)
        w->nrm = nrm;
    uint8_t *col = w->col ? realloc(w->col, 3 * nv2) : NULL;
    if (col)
        w->col = col;
    if (!pos || (w->nrm && !nrm) || (w->col && !col)) {
        free(buf);
        free(tri2);
        hkp_topo_free(&topo);
        return HK_ERR_NOMEM;
    }
    memcpy(tri2, w->tri, 3 * (size_t)w->nt * sizeof *tri2);
    uint32_t next = w->nv;
    for (uint32_t v = 0; v < w->nv; v++) {
        uint32_t f = hkp_topo_vertex_fans(&topo, v, buf, buf + maxv);
        if (f <= 1)
            continue;
        /* fan 0 keeps v; each further fan gets a copy of v with v's attributes */
        uint32_t first_new = next;
        for (uint32_t k = 1; k < f; k++, next++) {
            memcpy(w->pos + 3 * (size_t)next, w->pos + 3 * (size_t)v, 3 * sizeof(double));
            if (w->nrm)
                memcpy(w->nrm + 3 * (size_t)next, w->nrm + 3 * (size_t)v, 3 * sizeof(float));
            if (w->col)
                memcpy(w->col + 3 * (size_t)next, w->col + 3 * (size_t)v, 3);
        }
        uint32_t n = topo.vt_offset[v + 1] - topo.vt_offset[v];
        for (uint32_t i = 0; i < n; i++) {
            if (buf[i] == 0)
                continue;
            uint32_t t = topo.vt_tri[topo.vt_offset[v] + i];
            for (int c = 0; c < 3; c++)
                if (w->tri[3 * (size_t)t + (uint32_t)c] == v)
                    tri2[3 * (size_t)t + (uint32_t)c] = first_new + buf[i] - 1;
        }
    }
    st->vertices_added = extra;
    hkp_topo_free(&topo);
    free(w->tri);
    w->tri = tri2;
    w->nv = next;
    free(buf);
    return HK_OK;
}

/* ---- 6. orientation ------------------------------------------------------------------------- */
static hk_status hkp_orient_faces(hkp_work *w, hkp_clean_stats *st)
{
    if (w->nt == 0)
        return HK_OK;
    hkp_mesh_topo topo;
    if (hkp_topo_build(&topo, w->nv, w->tri, w->nt, NULL) != 0)
        return HK_ERR_NOMEM;
    uint32_t nt = w->nt;
    uint32_t *comp = malloc((size_t)nt * sizeof *comp);
    uint32_t *queue = malloc((size_t)nt * sizeof *queue);
    uint8_t *flip = calloc(nt, 1);
    if (!comp || !queue || !flip) {
        free(comp);
        free(queue);
        free(flip);
        hkp_topo_free(&topo);
        return HK_ERR_NOMEM;
    }
    for (uint32_t t = 0; t < nt; t++)
        comp[t] = HK_TOPO_NONE;
    /* BFS over edges with exactly two faces: a neighbour that runs the shared edge the same way
     * needs the opposite flip state. */
    uint32_t nc = 0;
    for (uint32_t s = 0; s < nt; s++) {
        if (comp[s] != HK_TOPO_NONE)
            continue;
        uint32_t head = 0, tail = 0;
        queue[tail++] = s;
        comp[s] = nc;
        while (head < tail) {
            uint32_t t = queue[head++];
            for (int k = 0; k < 3; k++) {
                uint32_t n = topo.tri_nbr[3 * (size_t)t + (uint32_t)k];
                if (n == HK_TOPO_NONE)
                    continue;
                uint32_t e = topo.tri_edge[3 * (size_t)t + (uint32_t)k];
                uint8_t want = flip[t] ^ ((topo.edge_flags[e] & HK_EDGE_INCONSISTENT) != 0);
                if (comp[n] == HK_TOPO_NONE) {
                    comp[n] = nc;
                    flip[n] = want;
                    queue[tail++] = n;
                } else if (flip[n] != want && t < n) {
                    st->orientation_conflicts++;
                }
            }
        }
        nc++;
    }
    hkp_topo_free(&topo);
    free(queue);
    /* Outward: signed volume about the component's area-weighted centroid. For a closed surface
     * this is the enclosed volume; for a body scan with holes (soles, crown, armpits) the missing
     * caps are small against the rest, so the sign still tells outward from inward. */
    double *acc = calloc((size_t)nc * 5, sizeof *acc); /* area, cx, cy, cz, volume */
    if (!acc) {
        free(comp);
        free(flip);
        return HK_ERR_NOMEM;
    }
    for (uint32_t t = 0; t < nt; t++) {
        const uint32_t *c = w->tri + 3 * (size_t)t;
        const double *a = hkp_wp(w, c[0]), *b = hkp_wp(w, c[1]), *d = hkp_wp(w, c[2]);
        double ar = hkp_tri_area(a, b, d);
        double *q = acc + 5 * (size_t)comp[t];
        q[0] += ar;
        for (int k = 0; k < 3; k++)
            q[1 + k] += ar * (a[k] + b[k] + d[k]) / 3.0;
    }
    for (uint32_t c = 0; c < nc; c++) {
        double *q = acc + 5 * (size_t)c;
        if (q[0] > 0)
            for (int k = 0; k < 3; k++)
                q[1 + k] /= q[0];
    }
    for (uint32_t t = 0; t < nt; t++) {
        const uint32_t *c = w->tri + 3 * (size_t)t;
        double *q = acc + 5 * (size_t)comp[t];
        double v = hkp_tet_volume(q + 1, hkp_wp(w, c[0]), hkp_wp(w, c[1]), hkp_wp(w, c[2]));
        q[4] += flip[t] ? -v : v;
    }
    for (uint32_t t = 0; t < nt; t++) {
        if (acc[5 * (size_t)comp[t] + 4] < 0)
            flip[t] ^= 1;
        if (flip[t]) {
            uint32_t *c = w->tri + 3 * (size_t)t;
            uint32_t x = c[1];
            c[1] = c[2];
            c[2] = x;
            w->tflip[t] ^= 1;
        }
    }
    free(acc);
    free(comp);
    free(flip);
    return HK_OK;
}

/* ---- driver --------------------------------------------------------------------------------- */
hk_status hkp_clean_mesh(const hk_mesh *in, const hkp_clean_params *p, const hkp_mesh_alloc *alloc,
                        hk_mesh **out, hkp_clean_stats *st, hkp_diag *diag)
{
    memset(st, 0, sizeof *st);
    *out = NULL;
    const float *in_nrm = (in->flags & HK_MESH_NORMALS) ? in->normals : NULL;
    const uint8_t *in_col = (in->flags & HK_MESH_COLORS) ? in->colors : NULL;
    uint32_t nv = in->vertex_count, nt = in->triangle_count;
    for (size_t i = 0; i < 3 * (size_t)nt; i++)
        if (in->triangles[i] >= nv) {
            hkp_errf(diag, "triangle %zu: vertex index %u out of range (mesh has %u vertices)",
                         i / 3, in->triangles[i], nv);
            return HK_ERR_INPUT;
        }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < nv; v++)
        for (int k = 0; k < 3; k++) {
            double x = in->positions[3 * (size_t)v + (uint32_t)k];
            if (!isfinite(x)) {
                hkp_errf(diag, "vertex %u: coordinate %d is not a finite number", v, k);
                return HK_ERR_INPUT;
            }
            lo[k] = fmin(lo[k], x);
            hi[k] = fmax(hi[k], x);
        }
    double bbox = nv ? sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                            (hi[2] - lo[2]) * (hi[2] - lo[2]))
                     : 0;
    double tol = p->merge_tolerance > 0 ? p->merge_tolerance : 0;
    if (p->merge_relative)
        tol *= bbox;
    st->merge_distance = tol;

    hk_status rc = HK_ERR_NOMEM;
    hkp_work w = {0};
    uint32_t *rep = malloc(((size_t)nv + 1) * sizeof *rep);
    w.nv = nv;
    w.nt = nt;
    w.pos = malloc((3 * (size_t)nv + 1) * sizeof(double));
    w.nrm = in_nrm ? malloc((3 * (size_t)nv + 1) * sizeof(float)) : NULL;
    w.col = in_col ? malloc(3 * (size_t)nv + 1) : NULL;
    w.tri = malloc((3 * (size_t)nt + 1) * sizeof(uint32_t));
    w.tflip = calloc((size_t)nt + 1, 1);
    if (!rep || !w.pos || (in_nrm && !w.nrm) || (in_col && !w.col) || !w.tri ||
        !w.tflip)
        goto done;
    memcpy(w.pos, in->positions, 3 * (size_t)nv * sizeof(double));
    if (w.nrm)
        memcpy(w.nrm, in_nrm, 3 * (size_t)nv * sizeof(float));
    if (w.col)
        memcpy(w.col, in_col, 3 * (size_t)nv);

    /* each repair is one pass over the mesh (tens of ms on a scan): poll between them */
#define HK_CLEAN_POLL()                                                                    \
    do {                                                                                   \
        if (hkp_cancel_now(p->cancel)) {                                                    \
            rc = HK_ERR_CANCELLED;                                                         \
            hkp_errf(diag, "cancelled");                                                   \
            goto done;                                                                     \
        }                                                                                  \
    } while (0)
    if ((rc = hkp_merge_vertices(in, tol, rep, &st->merged_vertices)) != HK_OK)
        goto done;
    HK_CLEAN_POLL();
    for (size_t i = 0; i < 3 * (size_t)nt; i++)
        w.tri[i] = rep[in->triangles[i]];
    if ((rc = hkp_remove_bad_faces(&w, st)) != HK_OK)
        goto done;
    HK_CLEAN_POLL();
    if (p->fix_nonmanifold && (rc = hkp_fix_nonmanifold_edges(&w, st)) != HK_OK)
        goto done;
    HK_CLEAN_POLL();
    if ((rc = hkp_remove_debris(&w, p, st)) != HK_OK)
        goto done;
    HK_CLEAN_POLL();
    if (p->fix_nonmanifold && (rc = hkp_split_bowties(&w, st)) != HK_OK)
        goto done;
    HK_CLEAN_POLL();
    if (p->orient && (rc = hkp_orient_faces(&w, st)) != HK_OK)
        goto done;
    HK_CLEAN_POLL();
#undef HK_CLEAN_POLL
    for (uint32_t t = 0; t < w.nt; t++)
        st->flipped_faces += w.tflip[t];

    rc = HK_ERR_NOMEM;
    /* Normals: keep the input's (scanner normals beat recomputed ones) but negate any that point
     * against the area-weighted normal of the final faces, so flips carry through. */
    if (w.nrm) {
        double *an = calloc(3 * (size_t)w.nv + 1, sizeof *an);
        if (!an)
            goto done;
        for (uint32_t t = 0; t < w.nt; t++) {
            const uint32_t *c = w.tri + 3 * (size_t)t;
            double n[3];
            hkp_tri_cross(n, hkp_wp(&w, c[0]), hkp_wp(&w, c[1]), hkp_wp(&w, c[2]));
            for (int k = 0; k < 3; k++)
                hkp_v3_add(an + 3 * (size_t)c[k], an + 3 * (size_t)c[k], n);
        }
        for (uint32_t v = 0; v < w.nv; v++) {
            float *m = w.nrm + 3 * (size_t)v;
            const double *a = an + 3 * (size_t)v;
            if (m[0] * a[0] + m[1] * a[1] + m[2] * a[2] < 0) {
                m[0] = -m[0];
                m[1] = -m[1];
                m[2] = -m[2];
                st->normals_flipped++;
            }
        }
        free(an);
    }
    /* unreferenced vertices: renumber the used ones in their current order */
    uint32_t *map = malloc(((size_t)w.nv + 1) * sizeof *map);
    if (!map)
        goto done;
    for (uint32_t v = 0; v < w.nv; v++)
        map[v] = HK_TOPO_NONE;
    for (size_t i = 0; i < 3 * (size_t)w.nt; i++)
        map[w.tri[i]] = 0;
    uint32_t used = 0;
    for (uint32_t v = 0; v < w.nv; v++)
        if (map[v] == 0)
            map[v] = used++;
    st->unreferenced_vertices = (w.nv - used) - st->merged_vertices;
    uint32_t flags = (w.nrm ? HK_MESH_NORMALS : 0) | (w.col ? HK_MESH_COLORS : 0);
    hk_mesh *o = alloc->mesh_new(alloc->user, used, w.nt, flags);
    if (!o) {
        free(map);
        goto done;
    }
    for (uint32_t v = 0; v < w.nv; v++) {
        uint32_t m = map[v];
        if (m == HK_TOPO_NONE)
            continue;
        memcpy(o->positions + 3 * (size_t)m, w.pos + 3 * (size_t)v, 3 * sizeof(double));
        if (w.nrm)
            memcpy(o->normals + 3 * (size_t)m, w.nrm + 3 * (size_t)v, 3 * sizeof(float));
        if (w.col)
            memcpy(o->colors + 3 * (size_t)m, w.col + 3 * (size_t)v, 3);
    }
    for (size_t i = 0; i < 3 * (size_t)w.nt; i++)
        o->triangles[i] = map[w.tri[i]];
    free(map);
    *out = o;
    rc = HK_OK;
done:
    if (rc == HK_ERR_NOMEM)
        hkp_errf(diag, "out of memory cleaning a mesh of %u vertices, %u triangles",
                     nv, nt);
    free(rep);
    hkp_work_free(&w);
    return rc;
}
