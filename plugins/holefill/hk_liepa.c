/* Hole filling after P. Liepa, "Filling holes in meshes", SGP 2003:
 *  1. boundary loops (hkp_mesh_topo), pinched loops split at their repeated vertex;
 *  2. each loop triangulated by the O(n^3) minimum-weight dynamic programme of Barequet & Sharir
 *     with Liepa's lexicographic weight (largest dihedral angle, then total area); loops longer
 *     than dp_max are first cut recursively by the shortest chord that splits them into parts of
 *     at least a third each (bounded time: O(dp_max^2 n) overall);
 *  3. density-controlled refinement: a patch triangle is split at its centroid when
 *     alpha * |centroid - corner| exceeds the local edge scale of the centroid and of every
 *     corner, followed by Delaunay-style edge relaxation (swaps);
 *  4. fairing of the new vertices (hk_fair.c).
 * Chords that duplicate an existing edge are forbidden, so adjacent holes (loops sharing a
 * vertex or an edge-connected vertex pair) stay manifold. */
#include "hk_clock.h"
#include "hk_geom.h"
#include "hk_hf_internal.h"
#include "hk_holefill.h"
#include "hk_mesh_topo.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HK_NONE UINT32_MAX

void hkp_liepa_opts_default(hkp_liepa_opts *o)
{
    o->max_hole_edges = 1000000;
    o->max_hole_diameter = 0;
    o->density = sqrt(2.0);
    o->fairing = HK_FAIR_BIHARMONIC;
    o->weights = HK_WEIGHTS_COTANGENT;
    o->dp_max = 800;
    o->exact_max = 100;
    o->delaunay_hops = 3;
    o->fair_iterations = 5;
    o->fair_tolerance = 0;
    o->fair_curvature = 0;
    o->fair_areas = HK_AREAS_BARYCENTRIC;
    o->island_fraction = 0.01;
    o->fill_mask = NULL;
    o->floor_up[0] = o->floor_up[1] = o->floor_up[2] = 0;
    o->floor_band = 0;
    o->cancel = NULL;
}

/* Growing vertex store: positions, colours and the Liepa edge scale sigma. */
typedef struct hkp_vstore {
    double *pos;
    double *col; /* 3 per vertex, 0..255, or NULL */
    double *sigma;
    uint32_t count, cap;
} hkp_vstore;

static int hkp_vstore_add(hkp_vstore *s, const double p[3], const double c[3], double sigma)
{
    if (s->count == s->cap) {
        uint32_t nc = s->cap ? s->cap * 2 : 1024;
        double *np = realloc(s->pos, 3 * (size_t)nc * sizeof *np);
        if (!np)
            return -2;
        s->pos = np;
        double *ns = realloc(s->sigma, (size_t)nc * sizeof *ns);
        if (!ns)
            return -2;
        s->sigma = ns;
        if (s->col) {
            double *ncol = realloc(s->col, 3 * (size_t)nc * sizeof *ncol);
            if (!ncol)
                return -2;
            s->col = ncol;
        }
        s->cap = nc;
    }
    hkp_v3_copy(s->pos + 3 * (size_t)s->count, p);
    if (s->col)
        hkp_v3_copy(s->col + 3 * (size_t)s->count, c);
    s->sigma[s->count] = sigma;
    s->count++;
    return 0;
}

/* ---- minimum-weight triangulation -------------------------------------------------------- */

typedef struct hkp_mwt_ctx {
    const hkp_vstore *vs;
    hkp_u64map *edges; /* every edge of the mesh so far: chords must not repeat one */
    hkp_hf_tribuf *out;
    uint32_t *forced;
    uint32_t exact_max; /* longer loops try the Delaunay-restricted programme first */
    uint32_t hops;      /* candidate chords: Delaunay graph distance <= hops */
    uint32_t *restricted, *restricted_fallbacks;
} hkp_mwt_ctx;

static const double *hkp_P(const hkp_vstore *vs, uint32_t v) { return vs->pos + 3 * (size_t)v; }

/* Unit normal of (a, b, c); 0 when degenerate. */
static int hkp_normal3(double n[3], const double *a, const double *b, const double *c)
{
    return hkp_tri_normal(n, a, b, c) > 1e-300;
}

/* Triangulates the simple polygon poly[0..n) (each poly[e] -> poly[e+1] a boundary edge whose
 * outside triangle has third vertex opp[e], or HK_NONE). Emits triangles in patch orientation
 * (against the polygon order) and returns through *top the third vertex of the triangle on the
 * closing edge poly[n-1] -> poly[0]. */
/* Inline (fmin is a library call at -O2, and this sits in the O(n^3) loop). */
static inline double hkp_min2(double a, double b) { return b < a ? b : a; }

/* allowed (n x n, symmetric) and cand (for each i its allowed partners m > i, ascending, in
 * cand[cand_off[i] .. cand_off[i+1])) restrict the search to those chords, or are NULL for the
 * full programme. Restricted: returns 1 when the restricted space has no admissible
 * triangulation (nothing emitted; the caller runs the full programme). */
static int hkp_mwt_dp(hkp_mwt_ctx *cx, const uint32_t *poly, const uint32_t *opp, uint32_t n,
                     const uint8_t *allowed, const uint32_t *cand_off, const uint32_t *cand,
                     uint32_t *top)
{
    if (n < 3) {
        *top = HK_NONE;
        return 0;
    }
    if (n > 1500) /* n^2 tables would not fit comfortably: leave such a loop open */
        return -1;
    /* Weights of sub-polygon (i, k): wc = cosine of the largest dihedral angle (the angle order
     * reversed, so no acos in the O(n^3) loop; -inf = no admissible triangulation), wr = area,
     * nrm = unit normal of its triangle on chord (i, k). Each is stored twice, by rows (i, m)
     * and by columns (m, k), so the inner loop over m reads both halves contiguously. */
    size_t nn = (size_t)n * n;
    double *wc = malloc(nn * sizeof *wc), *wr = malloc(nn * sizeof *wr);
    double *wcT = malloc(nn * sizeof *wcT), *wrT = malloc(nn * sizeof *wrT);
    double *nrm = malloc(3 * nn * sizeof *nrm), *nrmT = malloc(3 * nn * sizeof *nrmT);
    uint16_t *om = malloc(nn * sizeof *om);
    double *pts = malloc(3 * (size_t)n * sizeof *pts);
    double *side = malloc(3 * (size_t)n * sizeof *side); /* outside normal per polygon edge */
    uint8_t *has_side = malloc(n);
    uint32_t *stack = malloc(2 * (size_t)n * sizeof *stack);
    int rc = -2;
    if (!wc || !wr || !wcT || !wrT || !nrm || !nrmT || !om || !pts || !side || !has_side ||
        !stack)
        goto done;
    for (uint32_t e = 0; e < n; e++) {
        uint32_t b = poly[(e + 1) % n];
        hkp_v3_copy(pts + 3 * (size_t)e, hkp_P(cx->vs, poly[e]));
        has_side[e] = opp[e] != HK_NONE &&
                      hkp_normal3(side + 3 * e, hkp_P(cx->vs, poly[e]), hkp_P(cx->vs, b),
                                 hkp_P(cx->vs, opp[e]));
    }
    for (int pass = 0; pass < 2; pass++) {
        int enforce = pass == 0; /* second pass only if no chord-respecting solution exists */
        for (uint32_t i = 0; i + 1 < n; i++) {
            size_t a = (size_t)i * n + i + 1, at = (size_t)(i + 1) * n + i;
            wc[a] = wcT[at] = 2; /* an edge: no triangle, no constraint */
            wr[a] = wrT[at] = 0;
        }
        for (uint32_t gap = 2; gap < n; gap++) {
            for (uint32_t i = 0; i + gap < n; i++) {
                uint32_t k = i + gap;
                size_t ik = (size_t)i * n + k, ki = (size_t)k * n + i;
                if (allowed && !allowed[ik])
                    continue; /* never read */
                double bc = -INFINITY, br = INFINITY;
                uint32_t bm = 0;
                double bn[3] = {0, 0, 0};
                int closing = i == 0 && k == n - 1;
                if (!(enforce && !closing && hkp_hf_edge_has(cx->edges, poly[i], poly[k]))) {
                    const double *pi = pts + 3 * (size_t)i, *pk = pts + 3 * (size_t)k;
                    double e1[3];
                    hkp_v3_sub(e1, pk, pi);
                    const double *rowc = wc + (size_t)i * n, *rowr = wr + (size_t)i * n;
                    const double *colc = wcT + (size_t)k * n, *colr = wrT + (size_t)k * n;
                    const double *rown = nrm + 3 * (size_t)i * n, *coln = nrmT + 3 * (size_t)k * n;
                    const double *s_i = has_side[i] ? side + 3 * (size_t)i : NULL;
                    const double *s_close =
                        closing && has_side[n - 1] ? side + 3 * (size_t)(n - 1) : NULL;
                    /* the middle vertex first: a good early best lets the bound below
                     * skip most of the others */
                    uint32_t mid = i + gap / 2;
                    const uint32_t *cl = allowed ? cand + cand_off[i] : NULL;
                    uint32_t cn = allowed ? cand_off[i + 1] - cand_off[i] : gap - 1;
                    for (uint32_t q = 0; q < cn; q++) {
                        uint32_t m;
                        if (cl) {
                            m = cl[q];
                            if (m >= k)
                                break;
                            if (!allowed[(size_t)m * n + k])
                                continue;
                        } else {
                            m = q == 0 ? mid : i + q < mid ? i + q : i + q + 1;
                        }
                        double c1 = rowc[m], c2 = colc[m];
                        if (c1 == -INFINITY || c2 == -INFINITY)
                            continue;
                        double cv = c1 < c2 ? c1 : c2;
                        if (cv < bc)
                            continue; /* cannot beat the best even before its own angles */
                        double e2[3], nt[3];
                        hkp_v3_sub(e2, pts + 3 * (size_t)m, pi);
                        hkp_v3_cross(nt, e1, e2);
                        double len = hkp_v3_len(nt);
                        if (!(len > 1e-300)) {
                            cv = -1;
                        } else {
                            hkp_v3_scale(nt, nt, 1.0 / len);
                            const double *n1 = m == i + 1 ? s_i : rown + 3 * (size_t)m;
                            const double *n2 = k == m + 1 ? (has_side[m] ? side + 3 * (size_t)m
                                                                         : NULL)
                                                          : coln + 3 * (size_t)m;
                            if (n1)
                                cv = hkp_min2(cv, hkp_v3_dot(nt, n1));
                            if (n2)
                                cv = hkp_min2(cv, hkp_v3_dot(nt, n2));
                            if (s_close)
                                cv = hkp_min2(cv, hkp_v3_dot(nt, s_close));
                            cv = cv < -1 ? -1 : cv;
                        }
                        double area = rowr[m] + colr[m] + 0.5 * len;
                        if (cv > bc || (cv == bc && area < br)) {
                            bc = cv;
                            br = area;
                            bm = m - i;
                            if (len > 1e-300)
                                hkp_v3_copy(bn, nt);
                            else
                                hkp_v3_set(bn, 0, 0, 0);
                        }
                    }
                }
                wc[ik] = wcT[ki] = bc;
                wr[ik] = wrT[ki] = br;
                om[ik] = (uint16_t)bm;
                hkp_v3_copy(nrm + 3 * ik, bn);
                hkp_v3_copy(nrmT + 3 * ki, bn);
            }
        }
        if (wc[n - 1] != -INFINITY)
            break;
        if (allowed) {
            rc = 1;
            goto done;
        }
        if (!enforce) {
            rc = -1;
            goto done;
        }
        (*cx->forced)++;
    }
    /* Walk the optimal subdivision. */
    uint32_t sp = 0;
    stack[sp++] = 0;
    stack[sp++] = n - 1;
    *top = poly[om[n - 1]];
    while (sp) {
        uint32_t k = stack[--sp], i = stack[--sp];
        if (k < i + 2)
            continue;
        uint32_t m = i + om[(size_t)i * n + k];
        if (hkp_hf_tribuf_push(cx->out, poly[i], poly[k], poly[m]) ||
            hkp_hf_edge_put(cx->edges, poly[i], poly[k]) ||
            hkp_hf_edge_put(cx->edges, poly[m], poly[k]) ||
            hkp_hf_edge_put(cx->edges, poly[i], poly[m]))
            goto done;
        stack[sp++] = i;
        stack[sp++] = m;
        stack[sp++] = m;
        stack[sp++] = k;
    }
    rc = 0;
done:
    free(wc);
    free(wr);
    free(wcT);
    free(wrT);
    free(nrm);
    free(nrmT);
    free(pts);
    free(om);
    free(side);
    free(has_side);
    free(stack);
    return rc;
}

/* Bowyer-Watson Delaunay triangulation of n 2D points (xy, 2 per point) inside a super
 * triangle; *out receives the triangles without a super-triangle corner (3 indices each). Only
 * used as a candidate set for the programme, so near-degenerate in-circle decisions need no
 * exact arithmetic: any edge set is valid there. */
typedef struct hkp_dtri {
    uint32_t v[3];
    double cx, cy, r2;
} hkp_dtri;

static void hkp_dtri_circle(hkp_dtri *t, const double *xy)
{
    const double *a = xy + 2 * (size_t)t->v[0], *b = xy + 2 * (size_t)t->v[1],
                 *c = xy + 2 * (size_t)t->v[2];
    double bx = b[0] - a[0], by = b[1] - a[1], cx = c[0] - a[0], cy = c[1] - a[1];
    double d = 2 * (bx * cy - by * cx);
    if (!(fabs(d) > 1e-300)) {
        t->cx = t->cy = 0;
        t->r2 = INFINITY; /* degenerate: the next point removes it */
        return;
    }
    double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
    t->cx = a[0] + ux;
    t->cy = a[1] + uy;
    t->r2 = ux * ux + uy * uy;
}

static int hkp_delaunay2d(double *xy, uint32_t n, uint32_t **out, uint32_t *out_count)
{
    *out = NULL;
    *out_count = 0;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (uint32_t i = 0; i < n; i++)
        for (int a = 0; a < 2; a++) {
            lo[a] = fmin(lo[a], xy[2 * i + a]);
            hi[a] = fmax(hi[a], xy[2 * i + a]);
        }
    double cxm = 0.5 * (lo[0] + hi[0]), cym = 0.5 * (lo[1] + hi[1]);
    double d = fmax(hi[0] - lo[0], hi[1] - lo[1]);
    if (!(d > 0))
        return 0;
    /* super triangle corners n, n+1, n+2 (xy has room for them), counter-clockwise */
    xy[2 * n] = cxm - 40 * d, xy[2 * n + 1] = cym - 20 * d;
    xy[2 * n + 2] = cxm + 40 * d, xy[2 * n + 3] = cym - 20 * d;
    xy[2 * n + 4] = cxm, xy[2 * n + 5] = cym + 40 * d;
    size_t cap = 4 * (size_t)n + 16, nt = 0;
    hkp_dtri *T = malloc(cap * sizeof *T);
    uint32_t *bad = malloc(cap * sizeof *bad), *edge = malloc(6 * cap * sizeof *edge);
    int rc = -2;
    if (!T || !bad || !edge)
        goto done;
    T[0] = (hkp_dtri){{n, n + 1, n + 2}, 0, 0, 0};
    hkp_dtri_circle(&T[0], xy);
    nt = 1;
    for (uint32_t p = 0; p < n; p++) {
        double px = xy[2 * p], py = xy[2 * p + 1];
        size_t nb = 0;
        for (size_t t = 0; t < nt; t++) {
            double dx = px - T[t].cx, dy = py - T[t].cy;
            if (dx * dx + dy * dy < T[t].r2)
                bad[nb++] = (uint32_t)t;
        }
        if (nb == 0)
            continue; /* a duplicate point */
        /* cavity boundary: edges of bad triangles whose reverse is not in another bad one */
        size_t ne = 0;
        for (size_t q = 0; q < nb; q++)
            for (int k = 0; k < 3; k++) {
                uint32_t a = T[bad[q]].v[k], b = T[bad[q]].v[(k + 1) % 3];
                int shared = 0;
                for (size_t r = 0; r < nb && !shared; r++) {
                    if (r == q)
                        continue;
                    for (int j = 0; j < 3 && !shared; j++)
                        shared = T[bad[r]].v[j] == b && T[bad[r]].v[(j + 1) % 3] == a;
                }
                if (!shared) {
                    edge[2 * ne] = a;
                    edge[2 * ne + 1] = b;
                    ne++;
                }
            }
        /* remove the bad ones (descending, swap with the last) */
        for (size_t q = nb; q-- > 0;)
            T[bad[q]] = T[--nt];
        if (nt + ne > cap) {
            size_t nc = 2 * (nt + ne);
            hkp_dtri *T2 = realloc(T, nc * sizeof *T2);
            uint32_t *b2 = T2 ? realloc(bad, nc * sizeof *b2) : NULL;
            if (T2)
                T = T2;
            if (b2)
                bad = b2;
            uint32_t *e2 = b2 ? realloc(edge, 6 * nc * sizeof *e2) : NULL;
            if (!e2)
                goto done;
            edge = e2;
            cap = nc;
        }
        for (size_t q = 0; q < ne; q++) {
            T[nt] = (hkp_dtri){{edge[2 * q], edge[2 * q + 1], p}, 0, 0, 0};
            hkp_dtri_circle(&T[nt], xy);
            nt++;
        }
    }
    *out = malloc((3 * nt + 1) * sizeof **out);
    if (!*out)
        goto done;
    for (size_t t = 0; t < nt; t++)
        if (T[t].v[0] < n && T[t].v[1] < n && T[t].v[2] < n) {
            memcpy(*out + 3 * (size_t)*out_count, T[t].v, 3 * sizeof(uint32_t));
            (*out_count)++;
        }
    rc = 0;
done:
    free(T);
    free(bad);
    free(edge);
    return rc;
}

/* The programme restricted to the edges of the 2D Delaunay triangulation of the loop projected
 * on its vector-area plane (as CGAL restricts to the 3D Delaunay triangulation): O(n) chords
 * instead of O(n^2). Returns 1 when that space has no admissible triangulation. */
static int hkp_mwt_dp_delaunay(hkp_mwt_ctx *cx, const uint32_t *poly, const uint32_t *opp,
                              uint32_t n, uint32_t *top)
{
    /* Delaunay edges, then partners of partners (hops - 1 times): on the scans' jagged borders
     * the plain Delaunay graph misses 2-4 % of the boundary edges and has no solution. */
    const uint32_t hops = cx->hops;
    double c[3] = {0, 0, 0}, N[3] = {0, 0, 0};
    for (uint32_t i = 0; i < n; i++)
        hkp_v3_add(c, c, hkp_P(cx->vs, poly[i]));
    hkp_v3_scale(c, c, 1.0 / n);
    for (uint32_t i = 0; i < n; i++) {
        double a[3], b[3], x[3];
        hkp_v3_sub(a, hkp_P(cx->vs, poly[i]), c);
        hkp_v3_sub(b, hkp_P(cx->vs, poly[(i + 1) % n]), c);
        hkp_v3_cross(x, a, b);
        hkp_v3_add(N, N, x);
    }
    double len = hkp_v3_len(N);
    if (!(len > 0))
        return 1;
    hkp_v3_scale(N, N, 1.0 / len);
    double u[3], v[3], ax[3] = {1, 0, 0};
    if (fabs(N[0]) > 0.6)
        hkp_v3_set(ax, 0, 1, 0);
    hkp_v3_cross(u, N, ax);
    hkp_v3_scale(u, u, 1.0 / hkp_v3_len(u));
    hkp_v3_cross(v, N, u);
    double *xy = malloc((2 * (size_t)n + 6) * sizeof *xy);
    uint8_t *allowed = calloc((size_t)n * n, 1);
    uint32_t *off = calloc((size_t)n + 1, sizeof *off), *tri = NULL, ntri = 0, *cand = NULL;
    int rc = -2;
    if (!xy || !allowed || !off)
        goto done;
    for (uint32_t i = 0; i < n; i++) {
        double d[3];
        hkp_v3_sub(d, hkp_P(cx->vs, poly[i]), c);
        xy[2 * i] = hkp_v3_dot(d, u);
        xy[2 * i + 1] = hkp_v3_dot(d, v);
    }
    if (hkp_delaunay2d(xy, n, &tri, &ntri))
        goto done;
    for (uint32_t t = 0; t < ntri; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = tri[3 * t + k], b = tri[3 * t + (k + 1) % 3];
            allowed[(size_t)a * n + b] = allowed[(size_t)b * n + a] = 1;
        }
    for (uint32_t i = 0; i < n; i++) {
        uint32_t j = (i + 1) % n;
        allowed[(size_t)i * n + j] = allowed[(size_t)j * n + i] = 1;
    }
    for (uint32_t hop = 1; hop < hops; hop++) {
        /* partners of partners: where the projection folds or misses a boundary edge, the
         * local chords around it are then still there */
        uint32_t *adj_off = calloc((size_t)n + 1, sizeof *adj_off), *adj = NULL;
        size_t deg = 0;
        if (!adj_off)
            goto done;
        for (uint32_t i = 0; i < n; i++) {
            adj_off[i] = (uint32_t)deg;
            for (uint32_t m = 0; m < n; m++)
                deg += allowed[(size_t)i * n + m];
        }
        adj_off[n] = (uint32_t)deg;
        adj = malloc((deg + 1) * sizeof *adj);
        if (!adj) {
            free(adj_off);
            goto done;
        }
        deg = 0;
        for (uint32_t i = 0; i < n; i++)
            for (uint32_t m = 0; m < n; m++)
                if (allowed[(size_t)i * n + m])
                    adj[deg++] = m;
        for (uint32_t i = 0; i < n; i++)
            for (uint32_t q = adj_off[i]; q < adj_off[i + 1]; q++) {
                uint32_t m = adj[q];
                for (uint32_t r = adj_off[m]; r < adj_off[m + 1]; r++)
                    if (adj[r] != i)
                        allowed[(size_t)i * n + adj[r]] = allowed[(size_t)adj[r] * n + i] = 1;
            }
        free(adj);
        free(adj_off);
    }
    size_t total = 0;
    for (uint32_t i = 0; i < n; i++)
        for (uint32_t m = i + 1; m < n; m++)
            total += allowed[(size_t)i * n + m];
    cand = malloc((total + 1) * sizeof *cand);
    if (!cand)
        goto done;
    total = 0;
    for (uint32_t i = 0; i < n; i++) {
        off[i] = (uint32_t)total;
        for (uint32_t m = i + 1; m < n; m++)
            if (allowed[(size_t)i * n + m])
                cand[total++] = m;
    }
    off[n] = (uint32_t)total;
    rc = hkp_mwt_dp(cx, poly, opp, n, allowed, off, cand, top);
done:
    free(xy);
    free(allowed);
    free(off);
    free(tri);
    free(cand);
    return rc;
}

/* The Delaunay-restricted programme for loops longer than exact_max, the full one otherwise
 * or when the restricted space has no solution. */
static int hkp_mwt_solve(hkp_mwt_ctx *cx, const uint32_t *poly, const uint32_t *opp, uint32_t n,
                        uint32_t *top)
{
    if (n > cx->exact_max) {
        int rc = hkp_mwt_dp_delaunay(cx, poly, opp, n, top);
        if (rc != 1) {
            (*cx->restricted) += rc == 0;
            return rc;
        }
        (*cx->restricted_fallbacks)++;
    }
    return hkp_mwt_dp(cx, poly, opp, n, NULL, NULL, NULL, top);
}

/* Splits polygons longer than dp_max by the shortest admissible chord, then triangulates. */
static int hkp_mwt_polygon(hkp_mwt_ctx *cx, const uint32_t *poly, const uint32_t *opp, uint32_t n,
                          uint32_t dp_max, uint32_t *splits)
{
    uint32_t top;
    if (n <= dp_max)
        return hkp_mwt_solve(cx, poly, opp, n, &top);
    uint32_t bi = HK_NONE, bj = HK_NONE, minsep = n / 3;
    double best = INFINITY;
    for (uint32_t i = 0; i < n; i++)
        for (uint32_t j = i + minsep; j < n; j++) {
            if (n - (j - i) < minsep)
                break;
            double d = hkp_v3_dist2(hkp_P(cx->vs, poly[i]), hkp_P(cx->vs, poly[j]));
            if (d < best && !hkp_hf_edge_has(cx->edges, poly[i], poly[j])) {
                best = d;
                bi = i;
                bj = j;
            }
        }
    if (bi == HK_NONE) /* every balanced chord is an existing edge: give the DP the whole loop */
        return hkp_mwt_solve(cx, poly, opp, n, &top);
    (*splits)++;
    uint32_t na = bj - bi + 1, nb = n - (bj - bi) + 1;
    uint32_t *buf = malloc(2 * (size_t)(na > nb ? na : nb) * sizeof *buf);
    if (!buf)
        return -2;
    uint32_t *p2 = buf, *o2 = buf + (na > nb ? na : nb);
    for (uint32_t k = 0; k < na; k++) {
        p2[k] = poly[bi + k];
        o2[k] = opp[bi + k];
    }
    o2[na - 1] = HK_NONE; /* the chord */
    /* The first part's triangle on the chord becomes the second part's outside neighbour, so
     * the dihedral weight sees across the cut. */
    size_t before = cx->out->count;
    int rc = hkp_mwt_polygon(cx, p2, o2, na, dp_max, splits);
    uint32_t across = HK_NONE;
    for (size_t t = before; rc == 0 && t < cx->out->count && across == HK_NONE; t++) {
        const uint32_t *tv = cx->out->v + 3 * t;
        for (int c = 0; c < 3; c++)
            if (tv[c] == poly[bi] && tv[(c + 1) % 3] == poly[bj])
                across = tv[(c + 2) % 3];
    }
    if (rc == 0) {
        for (uint32_t k = 0; k < nb; k++) {
            uint32_t src = (bj + k) % n;
            p2[k] = poly[src];
            o2[k] = opp[src];
        }
        o2[nb - 1] = across;
        rc = hkp_mwt_polygon(cx, p2, o2, nb, dp_max, splits);
    }
    free(buf);
    return rc;
}

/* ---- refinement -------------------------------------------------------------------------- */

typedef struct hkp_ptri {
    uint32_t v[3];
    int32_t n[3]; /* neighbour across edge v[k] -> v[k+1] inside the patch, or -1 */
} hkp_ptri;

typedef struct hkp_patch {
    hkp_ptri *t;
    uint32_t count, cap;
    uint32_t first_new; /* vertices >= this are new (interior) */
    int32_t *vtri;      /* per new vertex (index - first_new): one incident triangle */
    uint32_t vtri_cap;
} hkp_patch;

static int hkp_patch_reserve(hkp_patch *p, uint32_t extra)
{
    if (p->count + extra <= p->cap)
        return 0;
    uint32_t nc = p->cap ? p->cap : 64;
    while (nc < p->count + extra)
        nc *= 2;
    hkp_ptri *t = realloc(p->t, (size_t)nc * sizeof *t);
    if (!t)
        return -2;
    p->t = t;
    p->cap = nc;
    return 0;
}

static int hkp_patch_set_vtri(hkp_patch *p, uint32_t v, int32_t t)
{
    if (v < p->first_new)
        return 0;
    uint32_t k = v - p->first_new;
    if (k >= p->vtri_cap) {
        uint32_t nc = p->vtri_cap ? p->vtri_cap : 64;
        while (nc <= k)
            nc *= 2;
        int32_t *a = realloc(p->vtri, (size_t)nc * sizeof *a);
        if (!a)
            return -2;
        p->vtri = a;
        p->vtri_cap = nc;
    }
    p->vtri[k] = t;
    return 0;
}

static int hkp_corner(const hkp_ptri *t, uint32_t v)
{
    for (int k = 0; k < 3; k++)
        if (t->v[k] == v)
            return k;
    return -1;
}

static void hkp_patch_repoint(hkp_patch *p, int32_t t, int32_t from, int32_t to)
{
    if (t < 0)
        return;
    for (int k = 0; k < 3; k++)
        if (p->t[t].n[k] == from)
            p->t[t].n[k] = to;
}

/* Whether edge (c, d) exists in the patch or the mesh. A new vertex has its full umbrella
 * inside the patch; between two old vertices the edge set answers (a superset: safe). */
static int hkp_patch_edge_exists(const hkp_patch *p, const hkp_u64map *edges, uint32_t c, uint32_t d)
{
    uint32_t v = c >= p->first_new ? c : d, w = v == c ? d : c;
    if (v < p->first_new)
        return hkp_hf_edge_has(edges, c, d);
    int32_t t = p->vtri[v - p->first_new], start = t;
    for (uint32_t guard = 0; t >= 0 && guard < 10000; guard++) {
        int k = hkp_corner(&p->t[t], v);
        if (k < 0)
            return 1; /* inconsistent bookkeeping: refuse the swap */
        if (p->t[t].v[(k + 1) % 3] == w || p->t[t].v[(k + 2) % 3] == w)
            return 1;
        t = p->t[t].n[k];
        if (t == start)
            return 0;
    }
    return 1;
}

static double hkp_angle_at(const double *o, const double *a, const double *b)
{
    double u[3], w[3];
    hkp_v3_sub(u, a, o);
    hkp_v3_sub(w, b, o);
    double lu = hkp_v3_len(u), lw = hkp_v3_len(w);
    if (lu == 0 || lw == 0)
        return M_PI;
    double c = hkp_v3_dot(u, w) / (lu * lw);
    return acos(c > 1 ? 1 : c < -1 ? -1 : c);
}

/* Swaps the edge k of triangle t when the two opposite angles sum to more than pi (the
 * circumcircle test). Returns 1 when swapped, 0 if not, -2 on no memory. */
static int hkp_try_swap(hkp_patch *p, hkp_u64map *edges, const hkp_vstore *vs, int32_t ti, int k)
{
    hkp_ptri *t = &p->t[ti];
    int32_t ui = t->n[k];
    if (ui < 0)
        return 0;
    hkp_ptri *u = &p->t[ui];
    uint32_t a = t->v[k], b = t->v[(k + 1) % 3], c = t->v[(k + 2) % 3];
    int j = hkp_corner(u, b);
    if (j < 0 || u->v[(j + 1) % 3] != a)
        return 0;
    uint32_t d = u->v[(j + 2) % 3];
    if (c == d)
        return 0;
    const double *pa = hkp_P(vs, a), *pb = hkp_P(vs, b), *pc = hkp_P(vs, c), *pd = hkp_P(vs, d);
    if (hkp_angle_at(pc, pa, pb) + hkp_angle_at(pd, pa, pb) <= M_PI + 1e-9)
        return 0;
    /* Do not fold: both new triangles must face the way the old pair did. */
    double n0[3], n1[3], na[3], nb[3];
    hkp_tri_normal(n0, pa, pb, pc);
    hkp_tri_normal(n1, pb, pa, pd);
    hkp_v3_add(n0, n0, n1);
    if (!(hkp_tri_normal(na, pa, pd, pc) > 0) || !(hkp_tri_normal(nb, pd, pb, pc) > 0) ||
        hkp_v3_dot(na, n0) <= 0 || hkp_v3_dot(nb, n0) <= 0)
        return 0;
    if (hkp_patch_edge_exists(p, edges, c, d))
        return 0;
    int32_t tbc = t->n[(k + 1) % 3], tca = t->n[(k + 2) % 3];
    int32_t uad = u->n[(j + 1) % 3], udb = u->n[(j + 2) % 3];
    t->v[0] = a, t->v[1] = d, t->v[2] = c;
    t->n[0] = uad, t->n[1] = ui, t->n[2] = tca;
    u->v[0] = d, u->v[1] = b, u->v[2] = c;
    u->n[0] = udb, u->n[1] = tbc, u->n[2] = ti;
    hkp_patch_repoint(p, uad, ui, ti);
    hkp_patch_repoint(p, tbc, ti, ui);
    if (hkp_patch_set_vtri(p, a, ti) || hkp_patch_set_vtri(p, b, ui) ||
        hkp_patch_set_vtri(p, c, ti) || hkp_patch_set_vtri(p, d, ti))
        return -2;
    if (c < p->first_new && d < p->first_new && hkp_hf_edge_put(edges, c, d))
        return -2;
    return 1;
}

static int hkp_patch_relax_all(hkp_patch *p, hkp_u64map *edges, const hkp_vstore *vs)
{
    for (int pass = 0; pass < 50; pass++) {
        uint32_t swapped = 0;
        for (uint32_t t = 0; t < p->count; t++)
            for (int k = 0; k < 3; k++)
                if (p->t[t].n[k] > (int32_t)t) {
                    int r = hkp_try_swap(p, edges, vs, (int32_t)t, k);
                    if (r < 0)
                        return r;
                    swapped += (uint32_t)r;
                }
        if (!swapped)
            break;
    }
    return 0;
}

/* Liepa's density control: split at centroids until the patch matches the boundary's scale. */
static int hkp_patch_refine(hkp_patch *p, hkp_u64map *edges, hkp_vstore *vs, double alpha,
                           uint32_t max_vertices)
{
    if (alpha <= 0)
        return 0;
    int rc = hkp_patch_relax_all(p, edges, vs);
    if (rc)
        return rc;
    for (int pass = 0; pass < 200; pass++) {
        int any = 0;
        uint32_t tcount = p->count;
        for (uint32_t ti = 0; ti < tcount; ti++) {
            if (vs->count >= max_vertices)
                break;
            uint32_t v[3] = {p->t[ti].v[0], p->t[ti].v[1], p->t[ti].v[2]};
            double c[3] = {0, 0, 0}, col[3] = {0, 0, 0}, sc = 0;
            for (int k = 0; k < 3; k++) {
                hkp_v3_add(c, c, hkp_P(vs, v[k]));
                if (vs->col)
                    hkp_v3_add(col, col, vs->col + 3 * (size_t)v[k]);
                sc += vs->sigma[v[k]];
            }
            hkp_v3_scale(c, c, 1.0 / 3);
            hkp_v3_scale(col, col, 1.0 / 3);
            sc /= 3;
            int split = 1;
            for (int k = 0; k < 3 && split; k++) {
                double d = alpha * hkp_v3_dist(c, hkp_P(vs, v[k]));
                split = d > sc && d > vs->sigma[v[k]];
            }
            if (!split)
                continue;
            if (hkp_patch_reserve(p, 2) || hkp_vstore_add(vs, c, col, sc))
                return -2;
            uint32_t pv = vs->count - 1;
            int32_t t0 = (int32_t)ti, t1 = (int32_t)p->count, t2 = (int32_t)p->count + 1;
            p->count += 2;
            hkp_ptri old = p->t[ti];
            p->t[t0] = (hkp_ptri){{v[0], v[1], pv}, {old.n[0], t1, t2}};
            p->t[t1] = (hkp_ptri){{v[1], v[2], pv}, {old.n[1], t2, t0}};
            p->t[t2] = (hkp_ptri){{v[2], v[0], pv}, {old.n[2], t0, t1}};
            hkp_patch_repoint(p, old.n[1], t0, t1);
            hkp_patch_repoint(p, old.n[2], t0, t2);
            if (hkp_patch_set_vtri(p, pv, t0) || hkp_patch_set_vtri(p, v[0], t0) ||
                hkp_patch_set_vtri(p, v[1], t1) || hkp_patch_set_vtri(p, v[2], t2))
                return -2;
            int32_t tt[3] = {t0, t1, t2};
            for (int k = 0; k < 3; k++)
                if ((rc = hkp_try_swap(p, edges, vs, tt[k], 0)) < 0)
                    return rc;
            any = 1;
        }
        if (!any)
            break;
        if ((rc = hkp_patch_relax_all(p, edges, vs)))
            return rc;
    }
    return 0;
}

/* Builds the in-patch neighbours of freshly triangulated patch triangles. */
static int hkp_patch_link(hkp_patch *p)
{
    hkp_u64map m;
    if (hkp_u64map_init(&m, 3 * (size_t)p->count + 8))
        return -2;
    for (uint32_t t = 0; t < p->count; t++)
        for (int k = 0; k < 3; k++) {
            p->t[t].n[k] = -1;
            uint64_t key = (uint64_t)p->t[t].v[k] << 32 | p->t[t].v[(k + 1) % 3];
            hkp_u64map_put(&m, key, 3 * t + (uint32_t)k);
        }
    for (uint32_t t = 0; t < p->count; t++)
        for (int k = 0; k < 3; k++) {
            uint64_t key = (uint64_t)p->t[t].v[(k + 1) % 3] << 32 | p->t[t].v[k];
            uint32_t o = hkp_u64map_get(&m, key);
            if (o != HK_TOPO_NONE)
                p->t[t].n[k] = (int32_t)(o / 3);
        }
    hkp_u64map_free(&m);
    return 0;
}

/* ---- islands ----------------------------------------------------------------------------- */

/* The input minus the removed islands: arrays of its own, since the removal compacts and
 * renumbers the vertices (colors may be NULL). */
typedef struct hkp_hf_mesh {
    uint32_t vertex_count, triangle_count;
    double *positions;
    uint8_t *colors;
    uint32_t *triangles;
} hkp_hf_mesh;

static void hkp_hf_mesh_free(hkp_hf_mesh *m)
{
    free(m->positions);
    free(m->colors);
    free(m->triangles);
    memset(m, 0, sizeof *m);
}

/* Removes open components smaller than fraction x the largest area; compacts the vertices. */
/* When nothing is removed the output has the input's indices and *topo_out receives the topology
 * already built (*topo_valid = 1), so the caller need not build it again. */
static int hkp_remove_islands(const hk_mesh *in, double fraction, hkp_hf_mesh *out,
                             uint32_t *removed, uint32_t *removed_tris, uint32_t **old_of_new,
                             hkp_mesh_topo *topo_out, int *topo_valid)
{
    *old_of_new = NULL;
    *removed = 0;
    *removed_tris = 0;
    *topo_valid = 0;
    memset(out, 0, sizeof *out);
    const uint8_t *in_col = (in->flags & HK_MESH_COLORS) ? in->colors : NULL;
    hkp_mesh_topo t;
    int t_given = 0;
    if (hkp_topo_build(&t, in->vertex_count, in->triangles, in->triangle_count, NULL))
        return -2;
    uint32_t *tc = malloc(((size_t)in->triangle_count + 1) * sizeof *tc);
    hkp_topo_loops loops = {0};
    hkp_topo_component *cs = NULL;
    uint32_t *remap = NULL;
    int rc = -2;
    uint32_t nc = tc ? hkp_topo_components(&t, HK_TOPO_BY_EDGE, tc) : HK_TOPO_NONE;
    if (nc == HK_TOPO_NONE || hkp_topo_boundary_loops(&t, &loops))
        goto done;
    cs = calloc(nc ? nc : 1, sizeof *cs);
    if (!cs || hkp_topo_component_stats(&t, tc, nc, &loops, in->positions, cs))
        goto done;
    double amax = 0;
    for (uint32_t c = 0; c < nc; c++)
        amax = fmax(amax, cs[c].area);
    uint8_t *drop = calloc(nc ? nc : 1, 1);
    if (!drop)
        goto done;
    for (uint32_t c = 0; c < nc; c++)
        if (cs[c].boundary_edges > 0 && cs[c].area < fraction * amax) {
            drop[c] = 1;
            (*removed)++;
            *removed_tris += cs[c].triangles;
        }
    remap = malloc(((size_t)in->vertex_count + 1) * sizeof *remap);
    out->triangles = malloc(3 * ((size_t)in->triangle_count + 1) * sizeof(uint32_t));
    if (!remap || !out->triangles) {
        free(drop);
        goto done;
    }
    for (uint32_t v = 0; v < in->vertex_count; v++)
        remap[v] = HK_NONE;
    /* Keep every vertex that a kept triangle uses, or that no triangle uses at all (those are
     * not ours to drop), in input order. */
    uint8_t *used = calloc((size_t)in->vertex_count + 1, 1);
    if (!used) {
        free(drop);
        goto done;
    }
    for (uint32_t f = 0; f < in->triangle_count; f++)
        for (int k = 0; k < 3; k++)
            used[in->triangles[3 * f + k]] |= drop[tc[f]] ? 1 : 2;
    uint32_t nv = 0;
    for (uint32_t v = 0; v < in->vertex_count; v++)
        if (used[v] != 1)
            remap[v] = nv++;
    free(used);
    out->positions = malloc(3 * ((size_t)nv + 1) * sizeof(double));
    if (in_col)
        out->colors = malloc(3 * ((size_t)nv + 1));
    if (!out->positions || (in_col && !out->colors)) {
        free(drop);
        goto done;
    }
    for (uint32_t v = 0; v < in->vertex_count; v++)
        if (remap[v] != HK_NONE) {
            memcpy(out->positions + 3 * (size_t)remap[v], in->positions + 3 * (size_t)v,
                   3 * sizeof(double));
            if (in_col)
                memcpy(out->colors + 3 * (size_t)remap[v], in_col + 3 * (size_t)v, 3);
        }
    out->vertex_count = nv;
    *old_of_new = malloc(((size_t)nv + 1) * sizeof **old_of_new);
    if (!*old_of_new) {
        free(drop);
        goto done;
    }
    for (uint32_t v = 0; v < in->vertex_count; v++)
        if (remap[v] != HK_NONE)
            (*old_of_new)[remap[v]] = v;
    uint32_t nt = 0;
    for (uint32_t f = 0; f < in->triangle_count; f++)
        if (!drop[tc[f]]) {
            for (int k = 0; k < 3; k++)
                out->triangles[3 * nt + k] = remap[in->triangles[3 * f + k]];
            nt++;
        }
    out->triangle_count = nt;
    free(drop);
    if (*removed == 0 && nv == in->vertex_count) {
        *topo_out = t;
        *topo_valid = 1;
        t_given = 1;
    }
    rc = 0;
done:
    if (rc) {
        hkp_hf_mesh_free(out);
        free(*old_of_new);
        *old_of_new = NULL;
    }
    free(remap);
    free(cs);
    free(tc);
    hkp_topo_loops_free(&loops);
    if (!t_given)
        hkp_topo_free(&t);
    return rc;
}

/* ---- the whole fill ---------------------------------------------------------------------- */

static double hkp_loop_diameter(const double *P, const uint32_t *v, uint32_t n)
{
    double d2 = 0;
    if (n <= 4096) {
        for (uint32_t i = 0; i < n; i++)
            for (uint32_t j = i + 1; j < n; j++)
                d2 = fmax(d2, hkp_v3_dist2(P + 3 * (size_t)v[i], P + 3 * (size_t)v[j]));
        return sqrt(d2);
    }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t i = 0; i < n; i++)
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], P[3 * (size_t)v[i] + a]);
            hi[a] = fmax(hi[a], P[3 * (size_t)v[i] + a]);
        }
    double d[3];
    hkp_v3_sub(d, hi, lo);
    return hkp_v3_len(d);
}

typedef struct hkp_simple_loops {
    uint32_t *v, *opp;  /* concatenated */
    uint32_t *offset;   /* count + 1 */
    uint32_t count, cap, len, lcap;
} hkp_simple_loops;

static int hkp_sl_push_vertex(hkp_simple_loops *s, uint32_t v, uint32_t o)
{
    if (s->len == s->lcap) {
        uint32_t nc = s->lcap ? 2 * s->lcap : 1024;
        uint32_t *a = realloc(s->v, (size_t)nc * sizeof *a);
        if (!a)
            return -2;
        s->v = a;
        a = realloc(s->opp, (size_t)nc * sizeof *a);
        if (!a)
            return -2;
        s->opp = a;
        s->lcap = nc;
    }
    s->v[s->len] = v;
    s->opp[s->len] = o;
    s->len++;
    return 0;
}

static int hkp_sl_close(hkp_simple_loops *s)
{
    if (s->count + 2 > s->cap) {
        uint32_t nc = s->cap ? 2 * s->cap : 64;
        uint32_t *a = realloc(s->offset, (size_t)nc * sizeof *a);
        if (!a)
            return -2;
        s->offset = a;
        s->cap = nc;
    }
    if (s->count == 0)
        s->offset[0] = 0;
    s->offset[++s->count] = s->len;
    return 0;
}

/* Splits every closed loop at repeated vertices into simple loops. */
static int hkp_simple_loops_build(const hkp_mesh_topo *t, const hkp_topo_loops *L,
                                 hkp_simple_loops *s, uint32_t *open_loops)
{
    memset(s, 0, sizeof *s);
    *open_loops = 0;
    uint32_t *where = malloc(((size_t)t->vertex_count + 1) * sizeof *where);
    uint32_t maxlen = 0;
    for (uint32_t l = 0; l < L->count; l++)
        maxlen = L->offset[l + 1] - L->offset[l] > maxlen ? L->offset[l + 1] - L->offset[l]
                                                          : maxlen;
    uint32_t *sv = malloc(((size_t)maxlen + 1) * sizeof *sv);
    uint32_t *so = malloc(((size_t)maxlen + 1) * sizeof *so);
    int rc = -2;
    if (!where || !sv || !so)
        goto done;
    for (uint32_t v = 0; v < t->vertex_count; v++)
        where[v] = HK_NONE;
    for (uint32_t l = 0; l < L->count; l++) {
        if (!L->closed[l]) {
            (*open_loops)++;
            continue;
        }
        uint32_t a = L->offset[l], n = L->offset[l + 1] - a, top = 0;
        for (uint32_t j = 0; j < n; j++) {
            uint32_t v = L->vertices[a + j], e = L->edges[a + j];
            /* third vertex of the one triangle on boundary edge e */
            uint32_t tri = t->et_tri[t->et_offset[e]], o = HK_NONE;
            for (int k = 0; k < 3; k++) {
                uint32_t c = t->tris[3 * tri + k];
                if (c != t->edge_v[2 * e] && c != t->edge_v[2 * e + 1])
                    o = c;
            }
            if (where[v] != HK_NONE) {
                uint32_t p = where[v];
                if (top - p >= 3) {
                    for (uint32_t q = p; q < top; q++)
                        if (hkp_sl_push_vertex(s, sv[q], so[q]))
                            goto done;
                    if (hkp_sl_close(s))
                        goto done;
                }
                for (uint32_t q = p + 1; q < top; q++)
                    where[sv[q]] = HK_NONE;
                top = p;
            }
            where[v] = top;
            sv[top] = v;
            so[top] = o;
            top++;
        }
        if (top >= 3) {
            for (uint32_t q = 0; q < top; q++)
                if (hkp_sl_push_vertex(s, sv[q], so[q]))
                    goto done;
            if (hkp_sl_close(s))
                goto done;
        }
        for (uint32_t q = 0; q < top; q++)
            where[sv[q]] = HK_NONE;
    }
    rc = 0;
done:
    free(where);
    free(sv);
    free(so);
    return rc;
}

/* The floor constraint (hkp_liepa_opts.floor_up): a scanner sees nothing under the soles and
 * nothing within its blind band above the platform, and biharmonic fairing continues the
 * feet's side walls into a dome below the platform (0.7-4.6 mm below the true sole on the
 * shared bodies). New vertices beyond the floor plane are moved onto it along up: the patch
 * rests flat on the floor, as a sole does. (Refairing with them pinned, as an active set, does
 * not converge: each round's biharmonic continuation of the pinned flat overshoots again
 * beside it, and the cotangent weights of the flattened triangles degrade.) Returns the
 * vertices moved. */
static uint32_t hkp_floor_clamp(hkp_vstore *vs, uint32_t first_new, const hkp_liepa_opts *o)
{
    const double *up = o->floor_up;
    if (!(hkp_v3_dot(up, up) > 0) || first_new == 0)
        return 0;
    double lowest = INFINITY;
    for (uint32_t v = 0; v < first_new; v++)
        lowest = fmin(lowest, hkp_v3_dot(hkp_P(vs, v), up));
    const double floor_h = lowest - o->floor_band;
    uint32_t moved = 0;
    for (uint32_t v = first_new; v < vs->count; v++) {
        double *p = vs->pos + 3 * (size_t)v, h = hkp_v3_dot(p, up);
        if (h < floor_h) {
            for (int k = 0; k < 3; k++)
                p[k] += (floor_h - h) * up[k];
            moved++;
        }
    }
    return moved;
}

hk_status hkp_liepa_fill(const hk_mesh *in0, const hkp_liepa_opts *o, const hkp_mesh_alloc *alloc,
                        hk_mesh **out, uint32_t **patch_of_triangle, hkp_liepa_stats *st,
                        hkp_diag *diag)
{
    *out = NULL;
    memset(st, 0, sizeof *st);
    if (diag)
        diag->err[0] = 0;
    if (patch_of_triangle)
        *patch_of_triangle = NULL;
    for (uint32_t f = 0; f < in0->triangle_count; f++)
        for (int k = 0; k < 3; k++)
            if (in0->triangles[3 * f + k] >= in0->vertex_count) {
                hkp_errf(diag, "triangle %u: vertex index %u >= vertex count %u", f,
                         in0->triangles[3 * f + k], in0->vertex_count);
                return HK_ERR_FAILED;
            }
    for (uint32_t v = 0; v < 3 * in0->vertex_count; v++)
        if (!isfinite(in0->positions[v])) {
            hkp_errf(diag, "vertex %u: non-finite coordinate", v / 3);
            return HK_ERR_FAILED;
        }
    double t_start = hkp_now();
    hkp_hf_mesh in;
    uint32_t *old_of_new = NULL;
    hkp_mesh_topo t;
    int have_topo = 0;
    int rc = hkp_remove_islands(in0, o->island_fraction, &in, &st->islands_removed,
                               &st->island_triangles, &old_of_new, &t, &have_topo);
    if (rc) {
        hkp_errf(diag, "out of memory");
        return hkp_status_of(rc, HK_ERR_FAILED);
    }
    hkp_topo_loops L = {0};
    hkp_simple_loops S = {0};
    hkp_vstore vs = {0};
    hkp_u64map edges = {0};
    hkp_hf_tribuf tb = {0};
    hkp_patch P = {0};
    uint32_t *patch_id = NULL;
    uint8_t *freev = NULL;
    int topo_ok = have_topo;
    rc = -2;
    if (!topo_ok && hkp_topo_build(&t, in.vertex_count, in.triangles, in.triangle_count, NULL))
        goto done;
    topo_ok = 1;
    uint32_t open_loops = 0;
    if (hkp_topo_boundary_loops(&t, &L) || hkp_simple_loops_build(&t, &L, &S, &open_loops))
        goto done;
    st->loops = S.count;
    st->holes_left = open_loops;
    /* Vertex store with Liepa's sigma: the mean length of a vertex's edges. */
    vs.cap = in.vertex_count + 1024;
    vs.pos = malloc(3 * (size_t)vs.cap * sizeof *vs.pos);
    vs.sigma = calloc(vs.cap, sizeof *vs.sigma);
    if (in.colors)
        vs.col = malloc(3 * (size_t)vs.cap * sizeof *vs.col);
    uint32_t *deg = calloc((size_t)in.vertex_count + 1, sizeof *deg);
    if (!vs.pos || !vs.sigma || (in.colors && !vs.col) || !deg) {
        free(deg);
        goto done;
    }
    vs.count = in.vertex_count;
    memcpy(vs.pos, in.positions, 3 * (size_t)in.vertex_count * sizeof(double));
    for (size_t i = 0; in.colors && i < 3 * (size_t)in.vertex_count; i++)
        vs.col[i] = in.colors[i];
    /* Chords and swaps only ever join two loop vertices, so the "existing edge" set needs
     * just the edges between loop vertices (a few thousand, not the whole mesh's). */
    uint8_t *on_loop = calloc((size_t)in.vertex_count + 1, 1);
    if (!on_loop || hkp_u64map_init(&edges, 2 * (size_t)S.len + 4096)) {
        free(on_loop);
        free(deg);
        goto done;
    }
    for (uint32_t k = 0; k < S.len; k++)
        on_loop[S.v[k]] = 1;
    for (uint32_t e = 0; e < t.edge_count; e++) {
        uint32_t a = t.edge_v[2 * e], b = t.edge_v[2 * e + 1];
        double len = hkp_v3_dist(vs.pos + 3 * (size_t)a, vs.pos + 3 * (size_t)b);
        vs.sigma[a] += len;
        vs.sigma[b] += len;
        deg[a]++;
        deg[b]++;
        if (on_loop[a] && on_loop[b] && hkp_hf_edge_put(&edges, a, b)) {
            free(on_loop);
            free(deg);
            goto done;
        }
    }
    free(on_loop);
    for (uint32_t v = 0; v < in.vertex_count; v++)
        if (deg[v])
            vs.sigma[v] /= deg[v];
    free(deg);

    st->seconds_topology = hkp_now() - t_start;
    /* Output triangles: the input's, then each patch's. */
    for (uint32_t f = 0; f < in.triangle_count; f++)
        if (hkp_hf_tribuf_push(&tb, in.triangles[3 * f], in.triangles[3 * f + 1],
                              in.triangles[3 * f + 2]))
            goto done;
    hkp_mwt_ctx cx = {&vs,
                     &edges,
                     NULL,
                     &st->forced_chords,
                     o->exact_max,
                     o->delaunay_hops < 1 ? 1 : o->delaunay_hops,
                     &st->restricted_loops,
                     &st->restricted_fallbacks};
    hkp_hf_tribuf ptb = {0};
    size_t pid_cap = 0;
    for (uint32_t l = 0; l < S.count; l++) {
        if (hkp_cancel_now(o->cancel)) {
            free(ptb.v);
            rc = HK_CORE_CANCELLED;
            hkp_errf(diag, "cancelled");
            goto done;
        }
        uint32_t a = S.offset[l], n = S.offset[l + 1] - a;
        int masked = 0;
        for (uint32_t k = 0; o->fill_mask && k < n && !masked; k++)
            masked = !o->fill_mask[old_of_new[S.v[a + k]]];
        if (masked || n > o->max_hole_edges ||
            (o->max_hole_diameter > 0 &&
             hkp_loop_diameter(vs.pos, S.v + a, n) > o->max_hole_diameter)) {
            st->holes_left++;
            continue;
        }
        ptb.count = 0;
        cx.out = &ptb;
        double t_tri = hkp_now();
        int r = hkp_mwt_polygon(&cx, S.v + a, S.opp + a, n, o->dp_max < 8 ? 8 : o->dp_max,
                               &st->chord_splits);
        double t_ref = hkp_now();
        st->seconds_triangulation += t_ref - t_tri;
        if (r == -1) {
            st->holes_left++;
            continue;
        }
        if (r) {
            free(ptb.v);
            goto done;
        }
        P.count = 0;
        P.first_new = in.vertex_count;
        if (hkp_patch_reserve(&P, (uint32_t)ptb.count)) {
            free(ptb.v);
            goto done;
        }
        for (size_t k = 0; k < ptb.count; k++)
            memcpy(P.t[k].v, ptb.v + 3 * k, 3 * sizeof(uint32_t));
        P.count = (uint32_t)ptb.count;
        if (hkp_patch_link(&P)) {
            free(ptb.v);
            goto done;
        }
        /* new vertices of earlier patches are never corners of this one: no stale vtri */
        uint32_t cap_v = vs.count + 50u * n + 100000u;
        int rr = hkp_patch_refine(&P, &edges, &vs, o->density, cap_v);
        st->seconds_refinement += hkp_now() - t_ref;
        if (rr) {
            free(ptb.v);
            goto done;
        }
        if (tb.count + P.count > pid_cap) {
            pid_cap = 2 * (tb.count + P.count);
            uint32_t *np = realloc(patch_id, pid_cap * sizeof *np);
            if (!np) {
                free(ptb.v);
                goto done;
            }
            patch_id = np;
        }
        for (uint32_t k = 0; k < P.count; k++) {
            patch_id[tb.count] = st->holes_filled;
            if (hkp_hf_tribuf_push(&tb, P.t[k].v[0], P.t[k].v[1], P.t[k].v[2])) {
                free(ptb.v);
                goto done;
            }
        }
        st->holes_filled++;
        if (n > st->max_patch_edges)
            st->max_patch_edges = n;
    }
    free(ptb.v);
    st->first_new_vertex = in.vertex_count;
    st->new_vertices = vs.count - in.vertex_count;
    st->new_triangles = (uint32_t)(tb.count - in.triangle_count);

    if (hkp_cancel_now(o->cancel)) {
        rc = HK_CORE_CANCELLED;
        hkp_errf(diag, "cancelled");
        goto done;
    }
    double t_fair = hkp_now();
    freev = calloc((size_t)vs.count + 1, 1);
    if (!freev)
        goto done;
    for (uint32_t v = in.vertex_count; v < vs.count; v++)
        freev[v] = 1;
    if (st->new_vertices && o->fairing != HK_FAIR_NONE) {
        int fr = 0;
        /* The cotangent weights come from the current geometry, at first the flat
         * triangulation; re-solving with weights from the faired surface makes the result
         * depend on its own shape rather than on the flat initial one. */
        uint32_t iters = o->fair_iterations ? o->fair_iterations : 1;
        if (o->weights == HK_WEIGHTS_UNIFORM)
            iters = 1; /* the weights do not depend on the geometry */
        /* Only the triangles within two rings of a new vertex enter the systems: hand those
         * over once instead of the whole mesh on every solve. */
        uint8_t *ring = calloc((size_t)vs.count + 1, 1);
        uint32_t *sub = malloc((3 * (size_t)(tb.count - in.triangle_count) * 8 + 3) *
                               sizeof *sub);
        size_t ns = 0, subcap = 3 * (size_t)(tb.count - in.triangle_count) * 8 + 3;
        if (!ring || !sub) {
            free(ring);
            free(sub);
            goto done;
        }
        for (size_t f = in.triangle_count; f < tb.count; f++)
            for (int k = 0; k < 3; k++)
                ring[tb.v[3 * f + k]] = 1;
        /* triharmonic: its rows reach one ring further (Laplacian rows of the ring outside the
         * boundary), so one more ring of triangles; curvature targets measure that ring over
         * three more (HK_CURV_RINGS in hk_fair.c) */
        int curv = o->fair_curvature && o->fairing == HK_FAIR_BIHARMONIC;
        uint8_t levels = curv ? 2 + 3 : o->fairing == HK_FAIR_TRIHARMONIC ? 2 : 1;
        for (uint8_t lev = 1; lev < levels; lev++)
            for (size_t f = 0; f < tb.count; f++) {
                const uint32_t *tv = tb.v + 3 * f;
                if ((ring[tv[0]] && ring[tv[0]] <= lev) || (ring[tv[1]] && ring[tv[1]] <= lev) ||
                    (ring[tv[2]] && ring[tv[2]] <= lev))
                    for (int k = 0; k < 3; k++)
                        if (!ring[tv[k]])
                            ring[tv[k]] = (uint8_t)(lev + 1);
            }
        for (size_t f = 0; f < tb.count; f++) {
            const uint32_t *tv = tb.v + 3 * f;
            if (!(ring[tv[0]] | ring[tv[1]] | ring[tv[2]]))
                continue;
            if (ns + 3 > subcap) {
                subcap *= 2;
                uint32_t *g = realloc(sub, subcap * sizeof *g);
                if (!g) {
                    free(ring);
                    free(sub);
                    goto done;
                }
                sub = g;
            }
            memcpy(sub + ns, tv, 3 * sizeof *sub);
            ns += 3;
        }
        free(ring);
        hkp_fair_params fp = {o->fairing, o->weights, iters, o->fair_tolerance, curv,
                             o->fair_areas};
        fr = hkp_fair_vertices_ex(vs.pos, vs.count, sub, (uint32_t)(ns / 3), freev, &fp,
                                 &st->fair_solves, diag);
        if (!fr)
            st->floor_pinned = hkp_floor_clamp(&vs, in.vertex_count, o);
        free(sub);
        if (fr) {
            rc = fr == HK_ERR_NOMEM ? -2 : -1;
            goto done;
        }
    }
    st->seconds_fairing = hkp_now() - t_fair;
    uint32_t *pt = NULL;
    if (patch_of_triangle) {
        pt = malloc((tb.count + 1) * sizeof *pt);
        if (!pt)
            goto done;
        for (size_t f = 0; f < tb.count; f++)
            pt[f] = f < in.triangle_count ? HK_NONE : patch_id[f];
    }
    /* last, so that nothing fails after it (a host mesh cannot be given back) */
    hk_mesh *om = alloc->mesh_new(alloc->user, vs.count, (uint32_t)tb.count,
                                  vs.col ? HK_MESH_COLORS : 0);
    if (!om) {
        free(pt);
        goto done;
    }
    memcpy(om->positions, vs.pos, 3 * (size_t)vs.count * sizeof(double));
    memcpy(om->triangles, tb.v, 3 * tb.count * sizeof(uint32_t));
    for (size_t i = 0; vs.col && i < 3 * (size_t)vs.count; i++) {
        double c = floor(vs.col[i] + 0.5);
        om->colors[i] = (uint8_t)(c < 0 ? 0 : c > 255 ? 255 : c);
    }
    if (patch_of_triangle)
        *patch_of_triangle = pt;
    *out = om;
    rc = 0;
done:
    if (rc == -2 && diag && !diag->err[0])
        hkp_errf(diag, "out of memory");
    free(freev);
    free(old_of_new);
    free(patch_id);
    free(P.t);
    free(P.vtri);
    free(tb.v);
    free(vs.pos);
    free(vs.col);
    free(vs.sigma);
    hkp_u64map_free(&edges);
    free(S.v);
    free(S.opp);
    free(S.offset);
    hkp_topo_loops_free(&L);
    if (topo_ok)
        hkp_topo_free(&t);
    hkp_hf_mesh_free(&in);
    return hkp_status_of(rc, HK_ERR_FAILED);
}
