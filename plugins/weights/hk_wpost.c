/* weights.smooth and weights.limit cores (see hk_wpost.h). */
#include "hk_wpost.h"

#include "hk_geom.h"
#include "hkp_weights.h"
#include "hk_mesh_topo.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- limit ------------------------------------------------------------------------------- */

typedef struct inf {
    double w, rem;
    uint32_t j, q;
} inf;

/* weight descending, then joint ascending: a total order, so the result never depends on qsort */
static int by_weight(const void *a, const void *b)
{
    const inf *x = a, *y = b;
    if (x->w != y->w)
        return x->w > y->w ? -1 : 1;
    return x->j < y->j ? -1 : x->j > y->j;
}

/* remainder descending, then weight descending, then joint ascending */
static int by_remainder(const void *a, const void *b)
{
    const inf *x = a, *y = b;
    if (x->rem != y->rem)
        return x->rem > y->rem ? -1 : 1;
    return by_weight(a, b);
}

int hkp_weights_limit(double *W, uint32_t vertex_count, uint32_t joint_count,
                     const hkp_limit_opts *o, uint32_t *q_out, hkp_limit_stats *st,
                     uint32_t *bad_vertex)
{
    memset(st, 0, sizeof *st);
    if (!joint_count)
        return 0;
    inf *row = malloc((size_t)joint_count * sizeof *row);
    if (!row)
        return -2;
    const double Q = o->quantize_bits ? (double)((1u << o->quantize_bits) - 1) : 0;
    uint32_t keep_max = o->max_influences ? o->max_influences : 1;
    for (uint32_t v = 0; v < vertex_count; v++) {
        if ((v & 4095) == 4095 && hkp_cancel_now(o->cancel)) {
            free(row);
            return HK_CORE_CANCELLED;
        }
        double *r = W + (size_t)v * joint_count;
        uint32_t n = 0;
        double total = 0;
        for (uint32_t j = 0; j < joint_count; j++)
            if (r[j] > 0) {
                row[n].w = r[j];
                row[n].j = j;
                row[n].rem = 0;
                row[n++].q = 0;
                total += r[j];
            }
        if (!n || !(total > 0)) {
            free(row);
            if (bad_vertex)
                *bad_vertex = v;
            return -1;
        }
        qsort(row, n, sizeof *row, by_weight);
        uint32_t keep = n < keep_max ? n : keep_max;
        while (keep > 1 && row[keep - 1].w < o->threshold * total)
            keep--;
        uint32_t dropped = n - keep;
        for (uint32_t k = keep; k < n; k++)
            if (row[k].w > st->max_dropped_weight)
                st->max_dropped_weight = row[k].w;
        double s = 0;
        for (uint32_t k = 0; k < keep; k++)
            s += row[k].w;
        for (uint32_t k = 0; k < keep; k++)
            row[k].w /= s;
        memset(r, 0, (size_t)joint_count * sizeof *r);
        if (Q > 0) {
            /* Largest remainder (Hamilton): the integers sum to exactly Q. */
            double sumq = 0;
            for (uint32_t k = 0; k < keep; k++) {
                double x = row[k].w * Q, f = floor(x);
                row[k].q = (uint32_t)f;
                row[k].rem = x - f;
                sumq += f;
            }
            uint32_t deficit = (uint32_t)(Q - sumq);
            qsort(row, keep, sizeof *row, by_remainder);
            for (uint32_t k = 0; k < deficit && k < keep; k++)
                row[k].q++;
            for (uint32_t k = 0; k < keep; k++) {
                if (!row[k].q) {
                    dropped++;
                    continue;
                }
                r[row[k].j] = row[k].q / Q;
            }
            if (q_out) {
                uint32_t *qr = q_out + (size_t)v * joint_count;
                memset(qr, 0, (size_t)joint_count * sizeof *qr);
                for (uint32_t k = 0; k < keep; k++)
                    qr[row[k].j] = row[k].q;
            }
        } else {
            for (uint32_t k = 0; k < keep; k++)
                r[row[k].j] = row[k].w;
        }
        if (dropped) {
            st->vertices_changed++;
            st->dropped += dropped;
        }
    }
    free(row);
    return 0;
}

/* ---- smooth ------------------------------------------------------------------------------ */

/* hkp_tri_cot clamped to [0, 1e3]: obtuse angles would make the coefficient negative (no longer
 * a convex combination), slivers would dominate. */
static double cot_clamped(const double *o, const double *a, const double *b)
{
    double x = hkp_tri_cot(o, a, b);
    return x < 0 ? 0 : x > 1e3 ? 1e3 : x;
}

int hkp_weights_smooth(double *W, uint32_t vertex_count, uint32_t joint_count,
                      const double *positions, const uint32_t *tris, uint32_t tri_count,
                      const hkp_smooth_opts *o, hkp_smooth_stats *st)
{
    memset(st, 0, sizeof *st);
    hkp_mesh_topo t;
    int rc = hkp_topo_build(&t, vertex_count, tris, tri_count, NULL);
    if (rc)
        return rc;
    const size_t nj = joint_count;
    uint32_t ne = t.edge_count;
    uint32_t *aoff = NULL, *anb = NULL;
    if (hkp_topo_vertex_edges(&t, &aoff, &anb)) {
        hkp_topo_free(&t);
        return -2;
    }
    double *acf = malloc(((size_t)2 * ne + 1) * sizeof *acf);
    double *ecf = malloc(((size_t)ne + 1) * sizeof *ecf);
    uint8_t *mov = calloc((size_t)vertex_count + 1, 1);
    uint32_t *mv = malloc(((size_t)vertex_count + 1) * sizeof *mv);
    double *nxt = malloc(((size_t)vertex_count * nj + 1) * sizeof *nxt);
    double *orig = malloc(((size_t)vertex_count * nj + 1) * sizeof *orig);
    double *mean = malloc((nj + 1) * sizeof *mean);
    rc = -2;
    if (!acf || !ecf || !mov || !mv || !nxt || !orig || !mean)
        goto done;
    /* Edge coefficients: 1, or (cot alpha + cot beta) / 2 over the edge's triangles. */
    for (uint32_t e = 0; e < ne; e++) {
        uint32_t a = t.edge_v[2 * e], b = t.edge_v[2 * e + 1];
        double c = 0;
        if (o->scheme == HK_SMOOTH_COTANGENT) {
            for (uint32_t k = t.et_offset[e]; k < t.et_offset[e + 1]; k++) {
                const uint32_t *tr = tris + 3 * (size_t)t.et_tri[k];
                uint32_t op = tr[0] != a && tr[0] != b ? tr[0] : tr[1] != a && tr[1] != b ? tr[1]
                                                                                        : tr[2];
                if (op == a || op == b)
                    continue; /* degenerate triangle */
                c += 0.5 * cot_clamped(positions + 3 * (size_t)op, positions + 3 * (size_t)a,
                                       positions + 3 * (size_t)b);
            }
        } else
            c = 1;
        ecf[e] = a == b ? 0 : c;
    }
    /* neighbour lists: the other end of each incident edge, with its coefficient */
    for (uint32_t v = 0; v < vertex_count; v++)
        for (uint32_t k = aoff[v]; k < aoff[v + 1]; k++) {
            uint32_t e = anb[k];
            anb[k] = t.edge_v[2 * e] + t.edge_v[2 * e + 1] - v;
            acf[k] = ecf[e];
        }
    /* A vertex whose coefficients all vanish (every angle obtuse or degenerate) averages
     * uniformly instead of standing still. */
    for (uint32_t v = 0; v < vertex_count; v++) {
        double s = 0;
        for (uint32_t k = aoff[v]; k < aoff[v + 1]; k++)
            s += acf[k];
        if (!(s > 0))
            for (uint32_t k = aoff[v]; k < aoff[v + 1]; k++)
                acf[k] = 1;
    }
    /* Which vertices move. */
    for (uint32_t v = 0; v < vertex_count; v++)
        mov[v] = aoff[v + 1] > aoff[v];
    if (o->only_rough) {
        for (uint32_t v = 0; v < vertex_count; v++) {
            uint32_t deg = aoff[v + 1] - aoff[v];
            if (!deg) {
                mov[v] = 0;
                continue;
            }
            memset(mean, 0, nj * sizeof *mean);
            for (uint32_t k = aoff[v]; k < aoff[v + 1]; k++)
                for (size_t j = 0; j < nj; j++)
                    mean[j] += W[(size_t)anb[k] * nj + j];
            double d = 0;
            for (size_t j = 0; j < nj; j++)
                d += fabs(W[(size_t)v * nj + j] - mean[j] / deg);
            mov[v] = d > o->rough_threshold ? 2 : 0;
            st->rough_vertices += mov[v] != 0;
        }
        /* grow by rings: level r marks 2 + r, so a pass only grows from the previous ring */
        for (uint32_t r = 0; r < o->rings; r++)
            for (uint32_t v = 0; v < vertex_count; v++)
                if (mov[v] == 2 + r)
                    for (uint32_t k = aoff[v]; k < aoff[v + 1]; k++)
                        if (!mov[anb[k]])
                            mov[anb[k]] = (uint8_t)(r + 3 > 255 ? 255 : r + 3);
    }
    /* only the vertices that move are visited: with where: rough that is a small share */
    uint32_t nm = 0;
    for (uint32_t v = 0; v < vertex_count; v++)
        if (mov[v])
            mv[nm++] = v;
    st->smoothed_vertices = nm;
    for (uint32_t i = 0; i < nm; i++)
        memcpy(orig + (size_t)i * nj, W + (size_t)mv[i] * nj, nj * sizeof *W);
    const double lam = o->step;
    for (uint32_t it = 0; it < o->iterations; it++) {
        for (uint32_t i = 0; i < nm; i++) {
            if ((i & 4095) == 0 && hkp_cancel_now(o->cancel)) {
                rc = HK_CORE_CANCELLED;
                goto done;
            }
            uint32_t v = mv[i];
            double *out = nxt + (size_t)i * nj;
            const double *in = W + (size_t)v * nj;
            double s = 0;
            memset(mean, 0, nj * sizeof *mean);
            for (uint32_t k = aoff[v]; k < aoff[v + 1]; k++) {
                const double *u = W + (size_t)anb[k] * nj;
                s += acf[k];
                for (size_t j = 0; j < nj; j++)
                    mean[j] += acf[k] * u[j];
            }
            for (size_t j = 0; j < nj; j++)
                out[j] = (1 - lam) * in[j] + lam * mean[j] / s;
        }
        for (uint32_t i = 0; i < nm; i++)
            memcpy(W + (size_t)mv[i] * nj, nxt + (size_t)i * nj, nj * sizeof *W);
    }
    /* Drop the long tails smoothing leaves, then put each row back on sum 1 exactly as it was. */
    for (uint32_t i = 0; i < nm; i++) {
        double *r = W + (size_t)mv[i] * nj;
        const double *r0 = orig + (size_t)i * nj;
        double s0 = 0, s = 0, big = -1;
        size_t jb = 0;
        for (size_t j = 0; j < nj; j++) {
            s0 += r0[j];
            if (r[j] > big) {
                big = r[j];
                jb = j;
            }
        }
        for (size_t j = 0; j < nj; j++) {
            if (r[j] < o->min_weight && j != jb)
                r[j] = 0;
            if (r[j] < 0)
                r[j] = 0;
            s += r[j];
        }
        double ch = 0;
        for (size_t j = 0; j < nj; j++) {
            r[j] = s > 0 ? r[j] * (s0 / s) : r0[j];
            ch += fabs(r[j] - r0[j]);
        }
        if (ch > st->max_change)
            st->max_change = ch;
    }
    rc = 0;
done:
    hkp_topo_free(&t);
    free(aoff);
    free(anb);
    free(acf);
    free(ecf);
    free(mov);
    free(mv);
    free(nxt);
    free(orig);
    free(mean);
    return rc;
}
