#include "hk_mesh_topo.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- hash map ---------------------------------------------------------------------------- */

static uint64_t hkp_mix64(uint64_t x)
{
    /* splitmix64 finaliser: spreads consecutive vertex ids over the whole table. */
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x;
}

int hkp_u64map_init(hkp_u64map *m, size_t expected_count)
{
    memset(m, 0, sizeof *m);
    size_t cap = 16;
    while (cap < 2 * expected_count + 1)
        cap <<= 1;
    if (cap > ((size_t)1 << 31))
        return -1;
    m->keys = malloc(cap * sizeof *m->keys);
    m->values = malloc(cap * sizeof *m->values);
    if (!m->keys || !m->values) {
        hkp_u64map_free(m);
        return -1;
    }
    memset(m->keys, 0xff, cap * sizeof *m->keys);
    m->capacity = (uint32_t)cap;
    return 0;
}

void hkp_u64map_free(hkp_u64map *m)
{
    free(m->keys);
    free(m->values);
    memset(m, 0, sizeof *m);
}

uint32_t hkp_u64map_get(const hkp_u64map *m, uint64_t key)
{
    uint32_t mask = m->capacity - 1;
    for (uint32_t i = (uint32_t)hkp_mix64(key) & mask;; i = (i + 1) & mask) {
        if (m->keys[i] == key)
            return m->values[i];
        if (m->keys[i] == UINT64_MAX)
            return HK_TOPO_NONE;
    }
}

uint32_t hkp_u64map_put(hkp_u64map *m, uint64_t key, uint32_t value)
{
    uint32_t mask = m->capacity - 1;
    for (uint32_t i = (uint32_t)hkp_mix64(key) & mask;; i = (i + 1) & mask) {
        if (m->keys[i] == key)
            return m->values[i];
        if (m->keys[i] == UINT64_MAX) {
            if (m->count + 1 >= m->capacity)
                return HK_TOPO_NONE;
            m->keys[i] = key;
            m->values[i] = value;
            m->count++;
            return value;
        }
    }
}

/* ---- build ------------------------------------------------------------------------------- */

void hkp_topo_free(hkp_mesh_topo *t)
{
    free(t->vt_offset);
    free(t->vt_tri);
    free(t->edge_v);
    free(t->et_offset);
    free(t->et_tri);
    free(t->edge_flags);
    free(t->tri_edge);
    free(t->tri_nbr);
    memset(t, 0, sizeof *t);
}

int hkp_topo_tri_edge_index(const hkp_mesh_topo *t, uint32_t tri, uint32_t a, uint32_t b)
{
    const uint32_t *v = t->tris + 3 * (size_t)tri;
    for (int k = 0; k < 3; k++) {
        uint32_t p = v[k], q = v[(k + 1) % 3];
        if ((p == a && q == b) || (p == b && q == a))
            return k;
    }
    return -1;
}

static int hkp_u64_cmp(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

int hkp_topo_build(hkp_mesh_topo *t, uint32_t vertex_count, const uint32_t *tris,
                  uint32_t triangle_count, uint32_t *bad_triangle)
{
    memset(t, 0, sizeof *t);
    t->vertex_count = vertex_count;
    t->triangle_count = triangle_count;
    t->tris = tris;
    size_t nt = triangle_count, nc = 3 * nt;
    for (size_t i = 0; i < nc; i++)
        if (tris[i] >= vertex_count) {
            if (bad_triangle)
                *bad_triangle = (uint32_t)(i / 3);
            return -1;
        }
    if (nc >= ((size_t)1 << 31)) /* corner ids are stored in 32 bits */
        return -2;

    t->vt_offset = calloc((size_t)vertex_count + 1, sizeof(uint32_t));
    t->vt_tri = malloc((nc ? nc : 1) * sizeof(uint32_t));
    t->tri_edge = malloc((nc ? nc : 1) * sizeof(uint32_t));
    t->tri_nbr = malloc((nc ? nc : 1) * sizeof(uint32_t));
    t->et_tri = malloc((nc ? nc : 1) * sizeof(uint32_t));
    t->edge_v = malloc((2 * nc + 1) * sizeof(uint32_t));
    if (!t->vt_offset || !t->vt_tri || !t->tri_edge || !t->tri_nbr || !t->et_tri ||
        !t->edge_v) {
        hkp_topo_free(t);
        return -2;
    }

    /* vertex -> triangles, a triangle listed once per distinct corner */
    for (size_t f = 0; f < nt; f++) {
        const uint32_t *v = tris + 3 * f;
        t->vt_offset[v[0] + 1]++;
        if (v[1] != v[0])
            t->vt_offset[v[1] + 1]++;
        if (v[2] != v[0] && v[2] != v[1])
            t->vt_offset[v[2] + 1]++;
    }
    for (uint32_t i = 0; i < vertex_count; i++)
        t->vt_offset[i + 1] += t->vt_offset[i];
    {
        uint32_t *fill = t->tri_nbr; /* scratch: next free slot per vertex, size >= V? */
        uint32_t *cursor = (vertex_count <= nc) ? fill : malloc((size_t)vertex_count * 4);
        if (!cursor) {
            hkp_topo_free(t);
            return -2;
        }
        memcpy(cursor, t->vt_offset, (size_t)vertex_count * sizeof(uint32_t));
        for (size_t f = 0; f < nt; f++) {
            const uint32_t *v = tris + 3 * f;
            t->vt_tri[cursor[v[0]]++] = (uint32_t)f;
            if (v[1] != v[0])
                t->vt_tri[cursor[v[1]]++] = (uint32_t)f;
            if (v[2] != v[0] && v[2] != v[1])
                t->vt_tri[cursor[v[2]]++] = (uint32_t)f;
        }
        if (cursor != fill)
            free(cursor);
    }

    /* Edges, numbered in order of first use. A counting sort of the corners by the edge's lower
     * vertex, then each (short) bucket sorted by (upper vertex, corner), groups equal edges
     * with their corners ascending: no hashing, and cache-friendly. */
    uint32_t ne = 0;
    {
        uint32_t *boff = calloc((size_t)vertex_count + 1, sizeof(uint32_t));
        uint64_t *items = malloc((nc ? nc : 1) * sizeof(uint64_t));
        if (!boff || !items) {
            free(boff);
            free(items);
            hkp_topo_free(t);
            return -2;
        }
        for (size_t i = 0; i < nc; i++) {
            uint32_t a = tris[i], b = tris[i % 3 == 2 ? i - 2 : i + 1];
            boff[(a < b ? a : b)]++;
        }
        uint32_t run = 0; /* exclusive prefix sums: boff[v] = bucket start */
        for (uint32_t v = 0; v < vertex_count; v++) {
            uint32_t c = boff[v];
            boff[v] = run;
            run += c;
        }
        boff[vertex_count] = run;
        for (size_t i = 0; i < nc; i++) {
            uint32_t a = tris[i], b = tris[i % 3 == 2 ? i - 2 : i + 1];
            uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
            items[boff[lo]++] = (uint64_t)hi << 32 | (uint32_t)i;
        }
        /* boff[v] is now the end of bucket v (= start of v + 1) */
        uint32_t start = 0;
        for (uint32_t v = 0; v < vertex_count; v++) {
            uint32_t end = boff[v];
            uint64_t *it = items + start;
            uint32_t n = end - start;
            if (n > 24) {
                qsort(it, n, sizeof *it, hkp_u64_cmp);
            } else {
                for (uint32_t x = 1; x < n; x++) {
                    uint64_t key = it[x];
                    uint32_t y = x;
                    for (; y > 0 && it[y - 1] > key; y--)
                        it[y] = it[y - 1];
                    it[y] = key;
                }
            }
            /* every corner gets the first corner of its group (the lowest: ascending) */
            for (uint32_t x = 0; x < n;) {
                uint32_t first = (uint32_t)it[x], hi = (uint32_t)(it[x] >> 32);
                uint32_t y = x;
                for (; y < n && (uint32_t)(it[y] >> 32) == hi; y++)
                    t->tri_edge[(uint32_t)it[y]] = first;
                x = y;
            }
            start = end;
        }
        free(items);
        free(boff);
        /* a group's first corner precedes the others, so one ascending pass numbers edges in
         * order of first use and resolves every corner through its already numbered first */
        for (size_t i = 0; i < nc; i++) {
            uint32_t f = t->tri_edge[i];
            if (f == (uint32_t)i) {
                uint32_t a = tris[i], b = tris[i % 3 == 2 ? i - 2 : i + 1];
                t->edge_v[2 * (size_t)ne] = a < b ? a : b;
                t->edge_v[2 * (size_t)ne + 1] = a < b ? b : a;
                t->tri_edge[i] = ne++;
            } else {
                t->tri_edge[i] = t->tri_edge[f];
            }
        }
    }
    t->edge_count = ne;
    uint32_t *ev = realloc(t->edge_v, (2 * (size_t)ne + 1) * sizeof(uint32_t));
    if (ev)
        t->edge_v = ev;
    t->et_offset = calloc((size_t)ne + 1, sizeof(uint32_t));
    t->edge_flags = calloc((size_t)ne + 1, 1);
    uint32_t *cursor = malloc(((size_t)ne + 1) * sizeof(uint32_t));
    if (!t->et_offset || !t->edge_flags || !cursor) {
        free(cursor);
        hkp_topo_free(t);
        return -2;
    }
    for (size_t i = 0; i < nc; i++)
        t->et_offset[t->tri_edge[i] + 1]++;
    for (uint32_t e = 0; e < ne; e++)
        t->et_offset[e + 1] += t->et_offset[e];
    memcpy(cursor, t->et_offset, (size_t)ne * sizeof(uint32_t));
    for (size_t i = 0; i < nc; i++)
        t->et_tri[cursor[t->tri_edge[i]]++] = (uint32_t)(i / 3);
    free(cursor);

    /* flags and neighbours */
    for (size_t i = 0; i < nc; i++)
        t->tri_nbr[i] = HK_TOPO_NONE;
    for (uint32_t e = 0; e < ne; e++) {
        uint32_t n = t->et_offset[e + 1] - t->et_offset[e];
        if (n == 1) {
            t->edge_flags[e] |= HK_EDGE_BOUNDARY;
        } else if (n > 2) {
            t->edge_flags[e] |= HK_EDGE_NONMANIFOLD;
        } else if (n == 2) {
            uint32_t f0 = t->et_tri[t->et_offset[e]], f1 = t->et_tri[t->et_offset[e] + 1];
            uint32_t a = t->edge_v[2 * (size_t)e], b = t->edge_v[2 * (size_t)e + 1];
            int k0 = hkp_topo_tri_edge_index(t, f0, a, b);
            int k1 = hkp_topo_tri_edge_index(t, f1, a, b);
            if (f0 == f1 || k0 < 0 || k1 < 0) {
                t->edge_flags[e] |= HK_EDGE_NONMANIFOLD; /* one triangle twice: degenerate */
                continue;
            }
            int d0 = tris[3 * (size_t)f0 + (uint32_t)k0] == a;
            int d1 = tris[3 * (size_t)f1 + (uint32_t)k1] == a;
            if (d0 == d1)
                t->edge_flags[e] |= HK_EDGE_INCONSISTENT;
            t->tri_nbr[3 * (size_t)f0 + (uint32_t)k0] = f1;
            t->tri_nbr[3 * (size_t)f1 + (uint32_t)k1] = f0;
        }
    }
    return 0;
}

/* ---- boundary loops ---------------------------------------------------------------------- */

void hkp_topo_loops_free(hkp_topo_loops *l)
{
    free(l->offset);
    free(l->vertices);
    free(l->edges);
    free(l->closed);
    memset(l, 0, sizeof *l);
}

/* From half-edge (tri,k) that ends at vertex b, turn around b through manifold, consistently
 * oriented neighbours until a boundary edge leaving b; returns its half-edge or 0. */
static int hkp_topo_turn(const hkp_mesh_topo *t, uint32_t tri, int k, uint32_t *out_tri,
                        int *out_k)
{
    const uint32_t *T = t->tris;
    uint32_t b = T[3 * (size_t)tri + (uint32_t)(k + 1) % 3];
    uint32_t guard = t->vt_offset[b + 1] - t->vt_offset[b] + 1;
    uint32_t cur = tri;
    int kk = (k + 1) % 3; /* edge of cur leaving b */
    for (uint32_t step = 0; step < guard; step++) {
        uint32_t e = t->tri_edge[3 * (size_t)cur + (uint32_t)kk];
        if (t->edge_flags[e] & HK_EDGE_BOUNDARY) {
            *out_tri = cur;
            *out_k = kk;
            return 1;
        }
        uint32_t c = T[3 * (size_t)cur + (uint32_t)(kk + 1) % 3];
        uint32_t n = t->tri_nbr[3 * (size_t)cur + (uint32_t)kk];
        if (n == HK_TOPO_NONE)
            return 0;
        int j = -1;
        for (int q = 0; q < 3; q++)
            if (T[3 * (size_t)n + (uint32_t)q] == c && T[3 * (size_t)n + (uint32_t)(q + 1) % 3] == b)
                j = q;
        if (j < 0)
            return 0; /* inconsistent orientation: the fan walk has no direction */
        cur = n;
        kk = (j + 1) % 3;
    }
    return 0;
}

int hkp_topo_boundary_loops(const hkp_mesh_topo *t, hkp_topo_loops *L)
{
    memset(L, 0, sizeof *L);
    const uint32_t *T = t->tris;
    uint32_t nb = 0;
    for (uint32_t e = 0; e < t->edge_count; e++)
        nb += (t->edge_flags[e] & HK_EDGE_BOUNDARY) != 0;
    uint8_t *used = calloc((size_t)t->edge_count + 1, 1);
    L->vertices = malloc(((size_t)nb + 1) * sizeof(uint32_t));
    L->edges = malloc(((size_t)nb + 1) * sizeof(uint32_t));
    /* at most nb loops */
    L->offset = malloc(((size_t)nb + 2) * sizeof(uint32_t));
    L->closed = malloc((size_t)nb + 1);
    if (!used || !L->vertices || !L->edges || !L->offset || !L->closed) {
        free(used);
        hkp_topo_loops_free(L);
        return -2;
    }
    uint32_t pos = 0;
    L->offset[0] = 0;
    for (uint32_t e0 = 0; e0 < t->edge_count; e0++) {
        if (!(t->edge_flags[e0] & HK_EDGE_BOUNDARY) || used[e0])
            continue;
        uint32_t tri = t->et_tri[t->et_offset[e0]];
        int k = hkp_topo_tri_edge_index(t, tri, t->edge_v[2 * (size_t)e0], t->edge_v[2 * (size_t)e0 + 1]);
        uint32_t a = T[3 * (size_t)tri + (uint32_t)k];
        uint32_t cur = T[3 * (size_t)tri + (uint32_t)(k + 1) % 3];
        L->vertices[pos] = a;
        L->edges[pos] = e0;
        pos++;
        used[e0] = 1;
        int valid = 1; /* (tri,k) is a half-edge ending at cur */
        uint8_t closed = 0;
        for (;;) {
            uint32_t e2 = HK_TOPO_NONE, t2 = 0;
            int k2 = 0;
            if (valid && hkp_topo_turn(t, tri, k, &t2, &k2)) {
                e2 = t->tri_edge[3 * (size_t)t2 + (uint32_t)k2];
            } else {
                if (cur == a) {
                    closed = 1;
                    break;
                }
                /* fallback: lowest unused boundary edge at cur, preferring one leaving cur */
                uint32_t best = HK_TOPO_NONE, best_t = 0;
                int best_k = 0, best_out = 0;
                for (uint32_t s = t->vt_offset[cur]; s < t->vt_offset[cur + 1]; s++) {
                    uint32_t f = t->vt_tri[s];
                    for (int q = 0; q < 3; q++) {
                        uint32_t e = t->tri_edge[3 * (size_t)f + (uint32_t)q];
                        if (!(t->edge_flags[e] & HK_EDGE_BOUNDARY) || used[e])
                            continue;
                        uint32_t p0 = T[3 * (size_t)f + (uint32_t)q];
                        uint32_t p1 = T[3 * (size_t)f + (uint32_t)(q + 1) % 3];
                        if (p0 != cur && p1 != cur)
                            continue;
                        int out = p0 == cur;
                        if (best == HK_TOPO_NONE || out > best_out || (out == best_out && e < best)) {
                            best = e;
                            best_t = f;
                            best_k = q;
                            best_out = out;
                        }
                    }
                }
                e2 = best;
                t2 = best_t;
                k2 = best_k;
            }
            if (e2 == HK_TOPO_NONE)
                break;
            if (e2 == e0) {
                closed = 1;
                break;
            }
            if (used[e2])
                break;
            L->vertices[pos] = cur;
            L->edges[pos] = e2;
            pos++;
            used[e2] = 1;
            uint32_t p0 = T[3 * (size_t)t2 + (uint32_t)k2];
            uint32_t p1 = T[3 * (size_t)t2 + (uint32_t)(k2 + 1) % 3];
            valid = p0 == cur;
            cur = valid ? p1 : p0;
            tri = t2;
            k = k2;
        }
        L->closed[L->count] = closed;
        L->count++;
        L->offset[L->count] = pos;
    }
    free(used);
    return 0;
}

/* ---- components -------------------------------------------------------------------------- */

uint32_t hkp_topo_components(const hkp_mesh_topo *t, hkp_topo_connectivity mode,
                            uint32_t *tri_component)
{
    uint32_t nt = t->triangle_count;
    uint32_t *p = malloc(((size_t)nt + 1) * sizeof(uint32_t));
    if (!p)
        return HK_TOPO_NONE;
    for (uint32_t i = 0; i < nt; i++)
        p[i] = i;
    if (mode == HK_TOPO_BY_EDGE) {
        for (uint32_t e = 0; e < t->edge_count; e++)
            for (uint32_t s = t->et_offset[e] + 1; s < t->et_offset[e + 1]; s++)
                hkp_uf_union(p, t->et_tri[t->et_offset[e]], t->et_tri[s]);
    } else {
        for (uint32_t v = 0; v < t->vertex_count; v++)
            for (uint32_t s = t->vt_offset[v] + 1; s < t->vt_offset[v + 1]; s++)
                hkp_uf_union(p, t->vt_tri[t->vt_offset[v]], t->vt_tri[s]);
    }
    uint32_t n = 0;
    for (uint32_t i = 0; i < nt; i++) {
        uint32_t r = hkp_uf_find(p, i);
        tri_component[i] = (r == i) ? n++ : tri_component[r];
    }
    free(p);
    return n;
}

int hkp_topo_component_stats(const hkp_mesh_topo *t, const uint32_t *tc, uint32_t nc,
                            const hkp_topo_loops *loops, const double *P, hkp_topo_component *out)
{
    memset(out, 0, (size_t)nc * sizeof *out);
    for (uint32_t c = 0; c < nc; c++)
        out[c].first_triangle = HK_TOPO_NONE;
    for (uint32_t f = 0; f < t->triangle_count; f++) {
        hkp_topo_component *c = &out[tc[f]];
        c->triangles++;
        if (c->first_triangle == HK_TOPO_NONE)
            c->first_triangle = f;
        if (P) {
            const uint32_t *v = t->tris + 3 * (size_t)f;
            const double *a = P + 3 * (size_t)v[0], *b = P + 3 * (size_t)v[1],
                         *d = P + 3 * (size_t)v[2];
            double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            double e2[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
            double x = e1[1] * e2[2] - e1[2] * e2[1], y = e1[2] * e2[0] - e1[0] * e2[2],
                   z = e1[0] * e2[1] - e1[1] * e2[0];
            c->area += 0.5 * sqrt(x * x + y * y + z * z);
        }
    }
    for (uint32_t e = 0; e < t->edge_count; e++) {
        hkp_topo_component *c = &out[tc[t->et_tri[t->et_offset[e]]]];
        c->edges++;
        if (t->edge_flags[e] & HK_EDGE_BOUNDARY)
            c->boundary_edges++;
        if (t->edge_flags[e] & HK_EDGE_NONMANIFOLD)
            c->nonmanifold_edges++;
    }
    uint32_t *stamp = malloc(((size_t)nc + 1) * sizeof(uint32_t));
    if (!stamp)
        return -2;
    for (uint32_t c = 0; c < nc; c++)
        stamp[c] = HK_TOPO_NONE;
    for (uint32_t v = 0; v < t->vertex_count; v++)
        for (uint32_t s = t->vt_offset[v]; s < t->vt_offset[v + 1]; s++) {
            uint32_t c = tc[t->vt_tri[s]];
            if (stamp[c] != v) {
                stamp[c] = v;
                out[c].vertices++;
            }
        }
    free(stamp);
    if (loops)
        for (uint32_t l = 0; l < loops->count; l++) {
            uint32_t e = loops->edges[loops->offset[l]];
            out[tc[t->et_tri[t->et_offset[e]]]].boundary_loops++;
        }
    for (uint32_t c = 0; c < nc; c++) {
        out[c].euler = (int64_t)out[c].vertices - (int64_t)out[c].edges + (int64_t)out[c].triangles;
        out[c].genus = (2 - out[c].euler - (int64_t)out[c].boundary_loops) / 2;
    }
    return 0;
}

/* ---- fans -------------------------------------------------------------------------------- */

static uint32_t hkp_local_index(const uint32_t *list, uint32_t n, uint32_t tri)
{
    uint32_t lo = 0, hi = n;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2;
        if (list[mid] < tri)
            lo = mid + 1;
        else
            hi = mid;
    }
    return (lo < n && list[lo] == tri) ? lo : HK_TOPO_NONE;
}

uint32_t hkp_topo_vertex_fans(const hkp_mesh_topo *t, uint32_t v, uint32_t *fan_of, uint32_t *p)
{
    const uint32_t *list = t->vt_tri + t->vt_offset[v];
    uint32_t n = t->vt_offset[v + 1] - t->vt_offset[v];
    for (uint32_t i = 0; i < n; i++)
        p[i] = i;
    for (uint32_t i = 0; i < n; i++) {
        uint32_t f = list[i];
        const uint32_t *c = t->tris + 3 * (size_t)f;
        for (int k = 0; k < 3; k++) {
            uint32_t a = c[k], b = c[(k + 1) % 3];
            if ((a != v && b != v) || a == b)
                continue;
            uint32_t e = t->tri_edge[3 * (size_t)f + (uint32_t)k];
            for (uint32_t s = t->et_offset[e]; s < t->et_offset[e + 1]; s++) {
                uint32_t j = hkp_local_index(list, n, t->et_tri[s]);
                if (j != HK_TOPO_NONE)
                    hkp_uf_union(p, i, j);
            }
        }
    }
    uint32_t fans = 0;
    for (uint32_t i = 0; i < n; i++) {
        uint32_t r = hkp_uf_find(p, i);
        fan_of[i] = (r == i) ? fans++ : fan_of[r];
    }
    return fans;
}

uint32_t hkp_topo_nonmanifold_vertices(const hkp_mesh_topo *t, uint8_t *flags)
{
    uint32_t maxv = 1;
    for (uint32_t v = 0; v < t->vertex_count; v++) {
        uint32_t n = t->vt_offset[v + 1] - t->vt_offset[v];
        if (n > maxv)
            maxv = n;
    }
    uint32_t *buf = malloc(2 * (size_t)maxv * sizeof(uint32_t));
    if (!buf)
        return HK_TOPO_NONE;
    uint32_t count = 0;
    for (uint32_t v = 0; v < t->vertex_count; v++) {
        uint32_t fans = hkp_topo_vertex_fans(t, v, buf, buf + maxv);
        if (flags)
            flags[v] = fans > 1;
        count += fans > 1;
    }
    free(buf);
    return count;
}

/* ---- summary ----------------------------------------------------------------------------- */

int hkp_topo_summarize(const hkp_mesh_topo *t, hkp_topo_summary *s)
{
    memset(s, 0, sizeof *s);
    s->vertices = t->vertex_count;
    s->triangles = t->triangle_count;
    s->edges = t->edge_count;
    for (uint32_t v = 0; v < t->vertex_count; v++)
        s->referenced_vertices += t->vt_offset[v + 1] > t->vt_offset[v];
    for (uint32_t f = 0; f < t->triangle_count; f++) {
        const uint32_t *c = t->tris + 3 * (size_t)f;
        s->degenerate_triangles += c[0] == c[1] || c[1] == c[2] || c[0] == c[2];
    }
    for (uint32_t e = 0; e < t->edge_count; e++) {
        s->boundary_edges += (t->edge_flags[e] & HK_EDGE_BOUNDARY) != 0;
        s->nonmanifold_edges += (t->edge_flags[e] & HK_EDGE_NONMANIFOLD) != 0;
        s->inconsistent_edges += (t->edge_flags[e] & HK_EDGE_INCONSISTENT) != 0;
    }
    hkp_topo_loops loops;
    if (hkp_topo_boundary_loops(t, &loops) != 0)
        return -2;
    s->boundary_loops = loops.count;
    hkp_topo_loops_free(&loops);
    uint32_t *tc = malloc(((size_t)t->triangle_count + 1) * sizeof(uint32_t));
    if (!tc)
        return -2;
    s->components_by_edge = hkp_topo_components(t, HK_TOPO_BY_EDGE, tc);
    s->components_by_vertex = hkp_topo_components(t, HK_TOPO_BY_VERTEX, tc);
    free(tc);
    s->nonmanifold_vertices = hkp_topo_nonmanifold_vertices(t, NULL);
    if (s->components_by_edge == HK_TOPO_NONE || s->components_by_vertex == HK_TOPO_NONE ||
        s->nonmanifold_vertices == HK_TOPO_NONE)
        return -2;
    s->euler = (int64_t)s->referenced_vertices - (int64_t)s->edges + (int64_t)s->triangles;
    s->edge_manifold = s->nonmanifold_edges == 0;
    s->oriented = s->inconsistent_edges == 0;
    s->closed = s->boundary_edges == 0;
    return 0;
}

int hkp_topo_vertex_edges(const hkp_mesh_topo *t, uint32_t **offset, uint32_t **edges)
{
    uint32_t nv = t->vertex_count, ne = t->edge_count;
    uint32_t *off = calloc((size_t)nv + 1, sizeof *off);
    uint32_t *ed = malloc(((size_t)2 * ne + 1) * sizeof *ed);
    uint32_t *fill = malloc(((size_t)nv + 1) * sizeof *fill);
    *offset = *edges = NULL;
    if (!off || !ed || !fill) {
        free(off);
        free(ed);
        free(fill);
        return -2;
    }
    for (uint32_t e = 0; e < ne; e++)
        if (t->edge_v[2 * e] != t->edge_v[2 * e + 1]) {
            off[t->edge_v[2 * e] + 1]++;
            off[t->edge_v[2 * e + 1] + 1]++;
        }
    for (uint32_t v = 0; v < nv; v++)
        off[v + 1] += off[v];
    memcpy(fill, off, (size_t)nv * sizeof *fill);
    for (uint32_t e = 0; e < ne; e++) {
        uint32_t a = t->edge_v[2 * e], b = t->edge_v[2 * e + 1];
        if (a == b)
            continue;
        ed[fill[a]++] = e;
        ed[fill[b]++] = e;
    }
    free(fill);
    *offset = off;
    *edges = ed;
    return 0;
}
