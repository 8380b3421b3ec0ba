/* Geodesic voxel binding (Dionne & de Lasa, "Geodesic voxel binding for production character
 * meshes", SCA 2013), on the CPU:
 *  1. the body is voxelised solid: a voxel is inside when most of the axis-parallel lines
 *     through its centre that cross the surface an even number of times (x, y and z) put it
 *     inside by parity, so a hole in an open scan spoils only the lines through it; the voxels
 *     the surface passes through and those of the bones are solid too;
 *  2. for each joint, Dijkstra runs through the solid voxels (26 neighbours, steps 1, sqrt 2,
 *     sqrt 3 voxels) from the voxels of its bones; with only three step lengths three FIFO queues
 *     replace the heap (each is filled in order of distance), so a run is linear in the voxels;
 *  3. a vertex's distance is the least over the solid voxels of its 3x3x3 neighbourhood of
 *     their distance plus the way from their centre to the vertex, relative to the longest side
 *     of the bounding box, and its weights are (1 / ((1 - alpha) d + alpha d^2))^2, the largest
 *     max_influences kept and normalised. A vertex no bone reaches through the voxels (a loose island) takes the
 *     straight-line distance to the bones instead and is counted. */
#include "hk_wbind.h"

#include "hk_diag.h"
#include "hk_geom.h"
#include "hk_wstats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define HK_GEO_MAX_JOINTS 64

typedef struct hkp_vox {
    uint32_t n[3];
    double origin[3], h; /* voxel (i, j, k) has its centre at origin + (i, j, k) * h */
    size_t count;
} hkp_vox;

static inline size_t hkp_vox_id(const hkp_vox *g, uint32_t x, uint32_t y, uint32_t z)
{
    return ((size_t)z * g->n[1] + y) * g->n[0] + x;
}

/* grid coordinates of p (voxel centres at integers) */
static inline void hkp_vox_coord(const hkp_vox *g, const double p[3], double c[3])
{
    for (int a = 0; a < 3; a++)
        c[a] = (p[a] - g->origin[a]) / g->h;
}

/* the voxel containing grid point c, kept one voxel off the border so neighbours exist */
static inline size_t hkp_vox_of(const hkp_vox *g, const double c[3])
{
    uint32_t i[3];
    for (int a = 0; a < 3; a++) {
        double r = floor(c[a] + 0.5);
        double m = (double)g->n[a] - 2;
        i[a] = (uint32_t)(r < 1 ? 1 : r > m ? m : r);
    }
    return hkp_vox_id(g, i[0], i[1], i[2]);
}

/* Edge function of p against the edge (a, b) taken in a fixed order of the vertex ids, so the
 * two triangles of an edge see exactly opposite values and a line through the edge is counted
 * by exactly one of them (the usual top-left rule). */
static int hkp_edge_owns(const double *a, const double *b, uint32_t ia, uint32_t ib, double pu,
                        double pw, int flip)
{
    int s = 1;
    if (ia > ib) {
        const double *x = a;
        a = b;
        b = x;
        s = -1;
    }
    double e = (b[0] - a[0]) * (pw - a[1]) - (b[1] - a[1]) * (pu - a[0]);
    if (e == 0) {
        /* on the edge: one side owns it, decided by the edge's direction alone */
        double du = b[0] - a[0], dw = b[1] - a[1];
        int top = dw > 0 || (dw == 0 && du < 0);
        return (s * flip > 0) == top;
    }
    return (e * s * flip) > 0;
}

/* One axis's parity votes: ins[v]/val[v] count the lines through voxel v that vote inside /
 * that are usable (an even, non-zero crossing count, or no crossing at all: outside). */
static int hkp_vox_parity(const hkp_vox *g, const double *P, const uint32_t *T, uint32_t TC,
                         int axis, uint8_t *ins, uint8_t *val)
{
    int au = (axis + 1) % 3, aw = (axis + 2) % 3;
    uint32_t nu = g->n[au], nw = g->n[aw];
    size_t cols = (size_t)nu * nw;
    uint32_t *off = calloc(cols + 1, sizeof *off);
    if (!off)
        return -2;
    float *cross = NULL;
    for (int pass = 0; pass < 2; pass++) {
        uint32_t *fill = NULL;
        if (pass == 1) {
            for (size_t c = 0; c < cols; c++)
                off[c + 1] += off[c];
            cross = malloc(((size_t)off[cols] + 1) * sizeof *cross);
            fill = calloc(cols + 1, sizeof *fill);
            if (!cross || !fill) {
                free(cross);
                free(fill);
                free(off);
                return -2;
            }
        }
        for (uint32_t f = 0; f < TC; f++) {
            const uint32_t *id = T + 3 * (size_t)f;
            double q[3][2], along[3];
            for (int k = 0; k < 3; k++) {
                const double *p = P + 3 * (size_t)id[k];
                q[k][0] = (p[au] - g->origin[au]) / g->h;
                q[k][1] = (p[aw] - g->origin[aw]) / g->h;
                along[k] = (p[axis] - g->origin[axis]) / g->h;
            }
            double area = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) -
                          (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]);
            if (area == 0)
                continue; /* seen edge-on: the lines cross its neighbours */
            int flip = area > 0 ? 1 : -1;
            double umin = fmin(q[0][0], fmin(q[1][0], q[2][0]));
            double umax = fmax(q[0][0], fmax(q[1][0], q[2][0]));
            double wmin = fmin(q[0][1], fmin(q[1][1], q[2][1]));
            double wmax = fmax(q[0][1], fmax(q[1][1], q[2][1]));
            for (double w = ceil(wmin); w <= wmax; w++)
                for (double u = ceil(umin); u <= umax; u++) {
                    if (!hkp_edge_owns(q[0], q[1], id[0], id[1], u, w, flip) ||
                        !hkp_edge_owns(q[1], q[2], id[1], id[2], u, w, flip) ||
                        !hkp_edge_owns(q[2], q[0], id[2], id[0], u, w, flip))
                        continue;
                    size_t c = (size_t)w * nu + (size_t)u;
                    if (pass == 0) {
                        off[c + 1]++;
                        continue;
                    }
                    /* barycentric position of the line in the projected triangle */
                    double l1 = ((u - q[0][0]) * (q[2][1] - q[0][1]) -
                                 (q[2][0] - q[0][0]) * (w - q[0][1])) / area;
                    double l2 = ((q[1][0] - q[0][0]) * (w - q[0][1]) -
                                 (u - q[0][0]) * (q[1][1] - q[0][1])) / area;
                    double x = along[0] + l1 * (along[1] - along[0]) + l2 * (along[2] - along[0]);
                    cross[off[c] + fill[c]++] = (float)x;
                }
        }
        free(fill);
    }
    uint32_t na = g->n[axis];
    size_t stride[3] = {1, g->n[0], (size_t)g->n[0] * g->n[1]};
    for (uint32_t w = 0; w < nw; w++)
        for (uint32_t u = 0; u < nu; u++) {
            size_t c = (size_t)w * nu + u;
            float *x = cross + off[c];
            uint32_t m = off[c + 1] - off[c];
            if (m % 2)
                continue; /* the line passes a hole: no vote */
            for (uint32_t i = 1; i < m; i++) { /* few crossings per line */
                float y = x[i];
                uint32_t k = i;
                while (k > 0 && x[k - 1] > y) {
                    x[k] = x[k - 1];
                    k--;
                }
                x[k] = y;
            }
            size_t base = (size_t)u * stride[au] + (size_t)w * stride[aw];
            uint32_t k = 0;
            for (uint32_t i = 0; i < na; i++) {
                while (k < m && x[k] < (float)i)
                    k++;
                size_t v = base + (size_t)i * stride[axis];
                val[v]++;
                ins[v] += k % 2;
            }
        }
    free(cross);
    free(off);
    return 0;
}

/* Marks the voxels of points spaced at most step (grid units) along the triangle. */
static void hkp_vox_mark_triangle(const hkp_vox *g, const double c[3][3], uint8_t *solid)
{
    double e = fmax(hkp_v3_dist(c[0], c[1]), fmax(hkp_v3_dist(c[1], c[2]), hkp_v3_dist(c[2], c[0])));
    uint32_t m = (uint32_t)ceil(e / 0.5);
    if (m < 1)
        m = 1;
    for (uint32_t i = 0; i <= m; i++)
        for (uint32_t j = 0; i + j <= m; j++) {
            double s = (double)i / m, t = (double)j / m, p[3];
            for (int a = 0; a < 3; a++)
                p[a] = c[0][a] + s * (c[1][a] - c[0][a]) + t * (c[2][a] - c[0][a]);
            solid[hkp_vox_of(g, p)] = 1;
        }
}

typedef struct hkp_fifo {
    float *d;
    uint32_t *v;
    size_t head, tail, cap;
} hkp_fifo;

static int hkp_fifo_push(hkp_fifo *q, float d, uint32_t v)
{
    if (q->tail == q->cap) {
        if (q->head > 0) { /* slide the live part down before growing */
            memmove(q->d, q->d + q->head, (q->tail - q->head) * sizeof *q->d);
            memmove(q->v, q->v + q->head, (q->tail - q->head) * sizeof *q->v);
            q->tail -= q->head;
            q->head = 0;
        }
        if (q->tail == q->cap) {
            size_t nc = q->cap ? 2 * q->cap : 4096;
            float *nd = realloc(q->d, nc * sizeof *nd);
            if (!nd)
                return -2;
            q->d = nd;
            uint32_t *nv = realloc(q->v, nc * sizeof *nv);
            if (!nv)
                return -2;
            q->v = nv;
            q->cap = nc;
        }
    }
    q->d[q->tail] = d;
    q->v[q->tail++] = v;
    return 0;
}

/* The solid voxels numbered 0..S-1 in grid order, each with its solid neighbours
 * nb[nb_off[i] .. nb_off[i + 1]) as (number << 2 | step class), so the searches run over
 * compact arrays that fit the cache instead of the whole grid. */
typedef struct hkp_solid_graph {
    uint32_t count;
    uint32_t *sid; /* grid voxel -> number, or UINT32_MAX */
    uint32_t *nb_off, *nb;
} hkp_solid_graph;

static int hkp_solid_graph_build(const hkp_vox *g, const uint8_t *solid, hkp_solid_graph *sg)
{
    memset(sg, 0, sizeof *sg);
    sg->sid = malloc(g->count * sizeof *sg->sid);
    if (!sg->sid)
        return -2;
    /* numbered by 8x8x8 blocks: a search front then finds the neighbour lists it reads close
     * together in memory (in plain grid order each step of it was a cache miss) */
    uint32_t S = 0;
    for (size_t i = 0; i < g->count; i++) {
        sg->sid[i] = UINT32_MAX;
        S += solid[i];
    }
    sg->count = S;
    uint32_t *order = malloc(((size_t)S + 1) * sizeof *order);
    if (!order)
        return -2;
    const uint32_t bs = 8;
    uint32_t k = 0;
    for (uint32_t bz = 0; bz < g->n[2]; bz += bs)
        for (uint32_t by = 0; by < g->n[1]; by += bs)
            for (uint32_t bx = 0; bx < g->n[0]; bx += bs)
                for (uint32_t z = bz; z < bz + bs && z < g->n[2]; z++)
                    for (uint32_t y = by; y < by + bs && y < g->n[1]; y++)
                        for (uint32_t x = bx; x < bx + bs && x < g->n[0]; x++) {
                            size_t i = hkp_vox_id(g, x, y, z);
                            if (solid[i]) {
                                order[k] = (uint32_t)i;
                                sg->sid[i] = k++;
                            }
                        }
    long off[26];
    uint32_t cls[26];
    int no = 0;
    long sy = (long)g->n[0], sz = (long)g->n[0] * (long)g->n[1];
    for (int dz = -1; dz <= 1; dz++)
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++) {
                int c = abs(dx) + abs(dy) + abs(dz);
                if (!c)
                    continue;
                off[no] = dx + dy * sy + dz * sz;
                cls[no++] = (uint32_t)c - 1;
            }
    sg->nb_off = malloc(((size_t)S + 1) * sizeof *sg->nb_off);
    size_t cap = (size_t)S * 14 + 64, n = 0;
    sg->nb = malloc(cap * sizeof *sg->nb);
    if (!sg->nb_off || !sg->nb) {
        free(order);
        return -2;
    }
    for (k = 0; k < S; k++) {
        size_t i = order[k];
        sg->nb_off[k] = (uint32_t)n;
        if (n + 26 > cap) {
            cap *= 2;
            uint32_t *x = realloc(sg->nb, cap * sizeof *x);
            if (!x) {
                free(order);
                return -2;
            }
            sg->nb = x;
        }
        for (int d = 0; d < 26; d++) { /* the grid's outer layer is never solid */
            uint32_t u = sg->sid[(size_t)((long)i + off[d])];
            if (u != UINT32_MAX)
                sg->nb[n++] = u << 2 | cls[d];
        }
    }
    free(order);
    sg->nb_off[S] = (uint32_t)n;
    return 0;
}

static void hkp_solid_graph_free(hkp_solid_graph *sg)
{
    free(sg->sid);
    free(sg->nb_off);
    free(sg->nb);
}

/* Dijkstra from the seeds (distance 0) over the solid graph; dist in voxel units. */
static int hkp_vox_dijkstra(const hkp_solid_graph *sg, const uint32_t *seeds, uint32_t seed_count,
                           float *dist, hkp_fifo q[3])
{
    static const float step[3] = {1.0f, 1.41421356f, 1.73205081f};
    for (uint32_t i = 0; i < sg->count; i++)
        dist[i] = INFINITY;
    for (int k = 0; k < 3; k++)
        q[k].head = q[k].tail = 0;
    for (uint32_t s = 0; s < seed_count; s++)
        if (dist[seeds[s]] != 0) {
            dist[seeds[s]] = 0;
            if (hkp_fifo_push(&q[0], 0, seeds[s]))
                return -2;
        }
    for (;;) {
        int best = -1;
        for (int k = 0; k < 3; k++)
            if (q[k].head < q[k].tail && (best < 0 || q[k].d[q[k].head] < q[best].d[q[best].head]))
                best = k;
        if (best < 0)
            break;
        float d = q[best].d[q[best].head];
        uint32_t v = q[best].v[q[best].head++];
#if defined(__GNUC__)
        /* the lists of the entries popped soon: their loads were most of the time */
        if (q[best].head + 16 < q[best].tail) {
            __builtin_prefetch(&sg->nb_off[q[best].v[q[best].head + 16]]);
            __builtin_prefetch(&dist[q[best].v[q[best].head + 16]]);
            __builtin_prefetch(&sg->nb[sg->nb_off[q[best].v[q[best].head + 8]]]);
        }
#endif
        if (d > dist[v])
            continue; /* a stale entry */
        for (uint32_t e = sg->nb_off[v]; e < sg->nb_off[v + 1]; e++) {
            uint32_t u = sg->nb[e] >> 2, c = sg->nb[e] & 3;
            float nd = d + step[c];
            if (nd < dist[u]) {
                dist[u] = nd;
                if (hkp_fifo_push(&q[c], nd, u))
                    return -2;
            }
        }
    }
    return 0;
}

int hkp_geodesic_weights(const double *P, uint32_t V, const uint32_t *T, uint32_t TC,
                        const hkp_bones *bones, const hkp_geo_opts *o, double *W,
                        hkp_geo_stats *st, hkp_diag *diag)
{
    memset(st, 0, sizeof *st);
    double t0 = hkp_wstats_now();
    const uint32_t J = bones->joint_count, B = bones->count;
    double lo[3], hi[3];
    if (hkp_wbind_check_mesh(P, V, T, TC, lo, hi, diag))
        return -1;
    if (J > HK_GEO_MAX_JOINTS || o->resolution < 8) {
        hkp_errf(diag, "%u joints and resolution %u: at most %d joints and at least 8 voxels",
                J, o->resolution, HK_GEO_MAX_JOINTS);
        return -1;
    }
    double ext = fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
    hkp_vox g;
    g.h = ext / o->resolution;
    g.count = 1;
    const int pad = 2;
    for (int a = 0; a < 3; a++) {
        g.n[a] = (uint32_t)floor((hi[a] - lo[a]) / g.h) + 1 + 2 * pad;
        g.origin[a] = lo[a] - pad * g.h;
        st->grid[a] = g.n[a];
        g.count *= g.n[a];
    }
    if (g.count > 400u * 1000u * 1000u) {
        hkp_errf(diag, "a grid of %u x %u x %u voxels is too large: lower resolution", g.n[0],
                g.n[1], g.n[2]);
        return -1;
    }
    uint8_t *solid = calloc(g.count, 1), *ins = calloc(g.count, 1), *val = calloc(g.count, 1);
    float *dist = NULL;
    hkp_solid_graph sgr;
    memset(&sgr, 0, sizeof sgr);
    float *D = malloc((size_t)V * J * sizeof *D);
    uint32_t *seeds = NULL, *near_off = NULL, *near_id = NULL;
    float *near_d = NULL;
    size_t seed_cap = 0;
    hkp_fifo q[3];
    memset(q, 0, sizeof q);
    int rc = -2;
    if (!solid || !ins || !val || !D)
        goto done;
    for (int a = 0; a < 3; a++) {
        if (hkp_cancel_now(o->cancel)) {
            rc = HK_CORE_CANCELLED;
            goto done;
        }
        if (hkp_vox_parity(&g, P, T, TC, a, ins, val))
            goto done;
    }
    for (size_t i = 0; i < g.count; i++)
        solid[i] = val[i] > 0 && 2 * ins[i] > val[i];
    free(ins);
    free(val);
    ins = val = NULL;
    for (uint32_t f = 0; f < TC; f++) {
        double c[3][3];
        for (int k = 0; k < 3; k++)
            hkp_vox_coord(&g, P + 3 * (size_t)T[3 * (size_t)f + k], c[k]);
        hkp_vox_mark_triangle(&g, c, solid);
    }
    for (uint32_t v = 0; v < V; v++) {
        double c[3];
        hkp_vox_coord(&g, P + 3 * (size_t)v, c);
        solid[hkp_vox_of(&g, c)] = 1;
    }
    /* the grid's outer layer stays empty so neighbour offsets never leave it */
    for (uint32_t z = 0; z < g.n[2]; z++)
        for (uint32_t y = 0; y < g.n[1]; y++)
            for (uint32_t x = 0; x < g.n[0]; x++)
                if (!x || !y || !z || x + 1 == g.n[0] || y + 1 == g.n[1] || z + 1 == g.n[2])
                    solid[hkp_vox_id(&g, x, y, z)] = 0;
    for (uint32_t b = 0; b < B; b++) { /* bones are inside by definition */
        const hkp_bone *bn = &bones->items[b];
        double a[3], c[3];
        hkp_vox_coord(&g, bn->a, a);
        hkp_vox_coord(&g, bn->b, c);
        uint32_t m = (uint32_t)ceil(hkp_v3_dist(a, c) / 0.25) + 1;
        for (uint32_t i = 0; i <= m; i++) {
            double p[3];
            for (int k = 0; k < 3; k++)
                p[k] = a[k] + (c[k] - a[k]) * i / m;
            solid[hkp_vox_of(&g, p)] = 1;
        }
    }
    for (size_t i = 0; i < g.count; i++)
        st->solid_voxels += solid[i];
    st->voxelise_s = hkp_wstats_now() - t0;

    if (hkp_solid_graph_build(&g, solid, &sgr))
        goto done;
    dist = malloc(((size_t)sgr.count + 1) * sizeof *dist);
    if (!dist)
        goto done;
    /* every vertex's solid voxels among the 3x3x3 around it, with the way from their centres */
    near_off = malloc(((size_t)V + 1) * sizeof *near_off);
    near_id = malloc((size_t)V * 27 * sizeof *near_id);
    near_d = malloc((size_t)V * 27 * sizeof *near_d);
    if (!near_off || !near_id || !near_d)
        goto done;
    near_off[0] = 0;
    for (uint32_t v = 0; v < V; v++) {
        double c[3];
        hkp_vox_coord(&g, P + 3 * (size_t)v, c);
        double r0[3] = {floor(c[0] + 0.5), floor(c[1] + 0.5), floor(c[2] + 0.5)};
        uint32_t m = near_off[v];
        for (int k = 0; k < 27; k++) {
            double cc[3] = {r0[0] + (k % 3) - 1, r0[1] + ((k / 3) % 3) - 1, r0[2] + (k / 9) - 1};
            size_t id = hkp_vox_of(&g, cc);
            if (!solid[id])
                continue;
            uint32_t dup = near_off[v];
            while (dup < m && near_id[dup] != sgr.sid[id]) /* clamped at the border */
                dup++;
            if (dup < m)
                continue;
            double cen[3] = {(double)(id % g.n[0]), (double)((id / g.n[0]) % g.n[1]),
                             (double)(id / ((size_t)g.n[0] * g.n[1]))};
            near_id[m] = sgr.sid[id];
            near_d[m++] = (float)hkp_v3_dist(cen, c);
        }
        near_off[v + 1] = m;
    }

    double t1 = hkp_wstats_now();
    for (size_t i = 0; i < (size_t)V * J; i++)
        D[i] = INFINITY;
    for (uint32_t j = 0; j < J; j++) {
        if (hkp_cancel_now(o->cancel)) { /* a joint's search is a few tens of ms */
            rc = HK_CORE_CANCELLED;
            goto done;
        }
        uint32_t ns = 0;
        for (uint32_t b = 0; b < B; b++) {
            const hkp_bone *bn = &bones->items[b];
            if (bn->joint != j)
                continue;
            double a[3], c[3];
            hkp_vox_coord(&g, bn->a, a);
            hkp_vox_coord(&g, bn->b, c);
            uint32_t m = (uint32_t)ceil(hkp_v3_dist(a, c) / 0.25) + 1;
            for (uint32_t i = 0; i <= m; i++) {
                if (ns == seed_cap) {
                    size_t nc = seed_cap ? 2 * seed_cap : 1024;
                    uint32_t *ns2 = realloc(seeds, nc * sizeof *ns2);
                    if (!ns2)
                        goto done;
                    seeds = ns2;
                    seed_cap = nc;
                }
                double p[3];
                for (int k = 0; k < 3; k++)
                    p[k] = a[k] + (c[k] - a[k]) * i / m;
                seeds[ns++] = sgr.sid[hkp_vox_of(&g, p)]; /* bone voxels are solid */
            }
        }
        if (!ns)
            continue;
        if (hkp_vox_dijkstra(&sgr, seeds, ns, dist, q))
            goto done;
        for (uint32_t v = 0; v < V; v++) {
            double best = INFINITY;
            for (uint32_t k = near_off[v]; k < near_off[v + 1]; k++) {
                float dv = dist[near_id[k]];
                if (dv < INFINITY && dv + near_d[k] < best)
                    best = dv + near_d[k];
            }
            D[(size_t)v * J + j] = (float)(best / o->resolution);
        }
    }
    st->dijkstra_s = hkp_wstats_now() - t1;

    for (uint32_t v = 0; v < V; v++) {
        float *d = D + (size_t)v * J;
        int reached = 0;
        for (uint32_t j = 0; j < J; j++)
            reached |= isfinite(d[j]);
        if (!reached) {
            st->fallback++;
            if (o->fallback)
                o->fallback[v] = 1;
            for (uint32_t b = 0; b < B; b++) {
                double qq[3];
                double e = hkp_bone_closest(&bones->items[b], P + 3 * (size_t)v, qq) / ext;
                uint32_t j = bones->items[b].joint;
                if (e < d[j])
                    d[j] = (float)e;
            }
        }
        double *w = W + (size_t)v * J;
        for (uint32_t j = 0; j < J; j++) {
            double x = d[j] > 1e-6 ? d[j] : 1e-6;
            double r = 1.0 / ((1 - o->alpha) * x + o->alpha * x * x);
            w[j] = isfinite(d[j]) ? r * r : 0.0;
        }
        /* keep the max_influences largest (ties: the lower joint) */
        if (o->max_influences < J) {
            uint32_t ord[HK_GEO_MAX_JOINTS], m = 0;
            for (uint32_t j = 0; j < J; j++) {
                if (!(w[j] > 0))
                    continue;
                uint32_t i = m++;
                while (i > 0 && w[ord[i - 1]] < w[j]) {
                    ord[i] = ord[i - 1];
                    i--;
                }
                ord[i] = j;
            }
            for (uint32_t i = o->max_influences; i < m; i++)
                w[ord[i]] = 0;
        }
        double s = 0;
        for (uint32_t j = 0; j < J; j++)
            s += w[j];
        for (uint32_t j = 0; j < J; j++)
            w[j] = s > 0 ? w[j] / s : 0.0;
    }
    hkp_wbind_drop(W, V, J, o->drop);
    rc = 0;
done:
    free(solid);
    free(ins);
    free(val);
    free(dist);
    free(D);
    free(seeds);
    free(near_off);
    free(near_id);
    free(near_d);
    hkp_solid_graph_free(&sgr);
    for (int k = 0; k < 3; k++) {
        free(q[k].d);
        free(q[k].v);
    }
    st->total_s = hkp_wstats_now() - t0;
    return rc;
}
