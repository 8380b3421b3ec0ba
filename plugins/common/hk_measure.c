/* See hk_measure.h. */
#include "hk_measure.h"

#include "hk_geom.h"
#include "hk_mesh_topo.h"
#include "hk_spatial.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static uint64_t hkp_ms_next(uint64_t *s)
{
    /* splitmix64 */
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static double hkp_ms_unit(uint64_t *s) { return (double)(hkp_ms_next(s) >> 11) * 0x1.0p-53; }

static int hkp_ms_valid(const hk_mesh *m)
{
    if (!m || m->vertex_count == 0 || m->triangle_count == 0 || !m->positions || !m->triangles)
        return 0;
    for (size_t i = 0; i < 3 * (size_t)m->triangle_count; i++)
        if (m->triangles[i] >= m->vertex_count)
            return 0;
    return 1;
}

static void hkp_ms_color(const hk_mesh *m, uint32_t t, const double bary[3], double out[3])
{
    const uint32_t *v = m->triangles + 3 * (size_t)t;
    for (int k = 0; k < 3; k++)
        out[k] = bary[0] * m->colors[3 * (size_t)v[0] + k] +
                 bary[1] * m->colors[3 * (size_t)v[1] + k] +
                 bary[2] * m->colors[3 * (size_t)v[2] + k];
}

typedef struct hkp_ms_acc {
    double sum2, sum, max, csum2;
    uint64_t n;
} hkp_ms_acc;

static void hkp_ms_point(const hkp_tri_index *ix, const hk_mesh *other, const double q[3],
                        const double *qcol, double scale, hkp_ms_acc *acc)
{
    hkp_closest c;
    if (!hkp_tri_index_closest(ix, q, INFINITY, &c))
        return;
    double d = c.distance * scale;
    acc->sum2 += d * d;
    acc->sum += d;
    if (d > acc->max)
        acc->max = d;
    acc->n++;
    if (qcol) {
        double oc[3];
        hkp_ms_color(other, c.triangle, c.bary, oc);
        for (int k = 0; k < 3; k++)
            acc->csum2 += (oc[k] - qcol[k]) * (oc[k] - qcol[k]);
    }
}

/* Points of a (vertices + samples) against mesh b. */
static int hkp_ms_side(const hk_mesh *a, const hk_mesh *b, const hkp_tri_index *ixb,
                      const hkp_measure_opts *o, uint64_t seed, hkp_ms_acc *acc)
{
    int colors = a->colors && b->colors && (a->flags & HK_MESH_COLORS) &&
                 (b->flags & HK_MESH_COLORS);
    memset(acc, 0, sizeof(*acc));
    /* Only vertices some triangle uses: stray points are not part of the surface. */
    uint8_t *used = calloc(a->vertex_count, 1);
    double *cdf = malloc((size_t)a->triangle_count * sizeof(double));
    if (!used || !cdf) {
        free(used);
        free(cdf);
        return -2;
    }
    double total = 0.0;
    for (uint32_t t = 0; t < a->triangle_count; t++) {
        const uint32_t *v = a->triangles + 3 * (size_t)t;
        used[v[0]] = used[v[1]] = used[v[2]] = 1;
        total += hkp_tri_area(a->positions + 3 * (size_t)v[0], a->positions + 3 * (size_t)v[1],
                                a->positions + 3 * (size_t)v[2]);
        cdf[t] = total;
    }
    int rc = 0;
    for (uint32_t i = 0; i < a->vertex_count; i++) {
        if ((i & 4095) == 4095 && hkp_cancel_now(o->cancel)) {
            rc = HK_CORE_CANCELLED;
            break;
        }
        if (!used[i])
            continue;
        double col[3];
        if (colors)
            for (int k = 0; k < 3; k++)
                col[k] = a->colors[3 * (size_t)i + k];
        hkp_ms_point(ixb, b, a->positions + 3 * (size_t)i, colors ? col : NULL, o->scale, acc);
    }
    uint64_t rng = seed;
    for (uint32_t s = 0; s < o->samples && total > 0.0 && !rc; s++) {
        if ((s & 4095) == 4095 && hkp_cancel_now(o->cancel)) {
            rc = HK_CORE_CANCELLED;
            break;
        }
        double r = hkp_ms_unit(&rng) * total;
        uint32_t lo = 0, hi = a->triangle_count - 1;
        while (lo < hi) {
            uint32_t mid = lo + (hi - lo) / 2;
            if (cdf[mid] < r)
                lo = mid + 1;
            else
                hi = mid;
        }
        double u = hkp_ms_unit(&rng), w = hkp_ms_unit(&rng);
        double su = sqrt(u);
        double bary[3] = {1.0 - su, su * (1.0 - w), su * w};
        const uint32_t *v = a->triangles + 3 * (size_t)lo;
        double q[3];
        for (int k = 0; k < 3; k++)
            q[k] = bary[0] * a->positions[3 * (size_t)v[0] + k] +
                   bary[1] * a->positions[3 * (size_t)v[1] + k] +
                   bary[2] * a->positions[3 * (size_t)v[2] + k];
        double col[3];
        if (colors)
            hkp_ms_color(a, lo, bary, col);
        hkp_ms_point(ixb, b, q, colors ? col : NULL, o->scale, acc);
    }
    free(used);
    free(cdf);
    return rc;
}

static void hkp_ms_finish(const hkp_ms_acc *a, int colors, hkp_measure_side *s)
{
    s->count = a->n;
    s->rms = a->n ? sqrt(a->sum2 / (double)a->n) : 0.0;
    s->mean = a->n ? a->sum / (double)a->n : 0.0;
    s->max = a->max;
    s->color_rms = colors && a->n ? sqrt(a->csum2 / (3.0 * (double)a->n)) : NAN;
}

int hkp_measure_meshes(const hk_mesh *a, const hk_mesh *b, const hkp_measure_opts *opts,
                      hkp_measure_result *out)
{
    memset(out, 0, sizeof(*out));
    if (!hkp_ms_valid(a) || !hkp_ms_valid(b))
        return -1;
    hkp_measure_opts o = *opts;
    if (!(o.scale > 0.0))
        o.scale = 1.0;
    hkp_tri_index *ia = hkp_tri_index_build(a->positions, a->vertex_count, a->triangles,
                                          a->triangle_count);
    hkp_tri_index *ib = hkp_tri_index_build(b->positions, b->vertex_count, b->triangles,
                                          b->triangle_count);
    if (!ia || !ib) {
        hkp_tri_index_free(ia);
        hkp_tri_index_free(ib);
        return -2;
    }
    hkp_ms_acc sab, sba;
    int rc = hkp_ms_side(a, b, ib, &o, o.seed, &sab);
    if (!rc)
        rc = hkp_ms_side(b, a, ia, &o, o.seed ^ 0x5851F42D4C957F2Dull, &sba);
    hkp_tri_index_free(ia);
    hkp_tri_index_free(ib);
    if (rc)
        return rc;
    int colors = a->colors && b->colors && (a->flags & HK_MESH_COLORS) &&
                 (b->flags & HK_MESH_COLORS);
    hkp_ms_finish(&sab, colors, &out->ab);
    hkp_ms_finish(&sba, colors, &out->ba);
    double n = (double)(sab.n + sba.n);
    out->rms = n > 0 ? sqrt((sab.sum2 + sba.sum2) / n) : 0.0;
    out->mean = n > 0 ? (sab.sum + sba.sum) / n : 0.0;
    out->hausdorff = sab.max > sba.max ? sab.max : sba.max;
    out->color_rms = colors && n > 0 ? sqrt((sab.csum2 + sba.csum2) / (3.0 * n)) : NAN;
    return 0;
}

typedef struct hkp_ms_tri {
    uint32_t s[3];
} hkp_ms_tri;

static int hkp_ms_cmp_tri(const void *x, const void *y)
{
    const hkp_ms_tri *a = x, *b = y;
    for (int k = 0; k < 3; k++)
        if (a->s[k] != b->s[k])
            return a->s[k] < b->s[k] ? -1 : 1;
    return 0;
}

int hkp_measure_defects(const hk_mesh *m, uint32_t *nonmanifold_edges, uint32_t *duplicate_faces)
{
    *nonmanifold_edges = 0;
    *duplicate_faces = 0;
    if (!m || m->triangle_count == 0)
        return 0;
    hkp_mesh_topo t;
    int rc = hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL);
    if (rc)
        return rc == -1 ? -1 : -2;
    for (uint32_t e = 0; e < t.edge_count; e++)
        if (t.edge_flags[e] & HK_EDGE_NONMANIFOLD)
            (*nonmanifold_edges)++;
    hkp_topo_free(&t);
    hkp_ms_tri *k = malloc((size_t)m->triangle_count * sizeof(*k));
    if (!k)
        return -2;
    for (uint32_t i = 0; i < m->triangle_count; i++) {
        uint32_t a = m->triangles[3 * (size_t)i], b = m->triangles[3 * (size_t)i + 1],
                 c = m->triangles[3 * (size_t)i + 2];
        uint32_t x;
        if (a > b) { x = a; a = b; b = x; }
        if (b > c) { x = b; b = c; c = x; }
        if (a > b) { x = a; a = b; b = x; }
        k[i].s[0] = a;
        k[i].s[1] = b;
        k[i].s[2] = c;
    }
    qsort(k, m->triangle_count, sizeof(*k), hkp_ms_cmp_tri);
    for (uint32_t i = 1; i < m->triangle_count; i++)
        if (!hkp_ms_cmp_tri(&k[i], &k[i - 1]))
            (*duplicate_faces)++;
    free(k);
    return 0;
}

double hkp_triangle_min_angle_deg(const double a[3], const double b[3], const double c[3])
{
    const double *p[3] = {a, b, c};
    double best = INFINITY;
    for (int k = 0; k < 3; k++) {
        const double *o = p[k], *u = p[(k + 1) % 3], *w = p[(k + 2) % 3];
        double e1[3] = {u[0] - o[0], u[1] - o[1], u[2] - o[2]};
        double e2[3] = {w[0] - o[0], w[1] - o[1], w[2] - o[2]};
        double cr[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                        e1[0] * e2[1] - e1[1] * e2[0]};
        double sn = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
        double cs = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
        if (!(sn > 0.0))
            return 0.0;
        /* atan2 keeps full precision for tiny and near-straight angles alike. */
        double ang = atan2(sn, cs) * (180.0 / 3.14159265358979323846);
        if (ang < best)
            best = ang;
    }
    return best;
}

int hkp_measure_angles(const hk_mesh *m, hkp_angle_summary *out)
{
    memset(out, 0, sizeof(*out));
    if (!m || m->triangle_count == 0)
        return 0;
    if (!hkp_ms_valid(m))
        return -1;
    uint64_t count[HK_ANGLE_BINS] = {0};
    double lo = INFINITY;
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *v = m->triangles + 3 * (size_t)t;
        double ang = hkp_triangle_min_angle_deg(m->positions + 3 * (size_t)v[0],
                                               m->positions + 3 * (size_t)v[1],
                                               m->positions + 3 * (size_t)v[2]);
        if (ang < lo)
            lo = ang;
        int bin = (int)(ang / 10.0);
        /* The minimum angle never exceeds 60; rounding may put an equilateral one just over. */
        bin = bin < 0 ? 0 : (bin >= HK_ANGLE_BINS ? HK_ANGLE_BINS - 1 : bin);
        count[bin]++;
    }
    for (int b = 0; b < HK_ANGLE_BINS; b++)
        out->fraction[b] = (double)count[b] / (double)m->triangle_count;
    out->min_deg = lo;
    out->triangles = m->triangle_count;
    return 0;
}

double hkp_mesh_extent(const hk_mesh *m)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t i = 0; m && i < m->vertex_count; i++)
        for (int k = 0; k < 3; k++) {
            double x = m->positions[3 * (size_t)i + k];
            lo[k] = x < lo[k] ? x : lo[k];
            hi[k] = x > hi[k] ? x : hi[k];
        }
    double extent = 0.0;
    for (int k = 0; k < 3; k++)
        if (hi[k] - lo[k] > extent)
            extent = hi[k] - lo[k];
    return extent;
}

int64_t hkp_mark_far_vertices(const hk_mesh *m, const hk_mesh *ref, double tol, uint8_t *far)
{
    hkp_tri_index *ix = hkp_tri_index_build(ref->positions, ref->vertex_count, ref->triangles,
                                          ref->triangle_count);
    if (!ix)
        return -2;
    int64_t n = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        hkp_closest c;
        far[v] = !hkp_tri_index_closest(ix, m->positions + 3 * (size_t)v, tol, &c);
        n += far[v];
    }
    hkp_tri_index_free(ix);
    return n;
}

const char *hkp_units_guess(const hk_mesh *m)
{
    double extent = hkp_mesh_extent(m);
    return extent > 50.0 ? "mm" : extent > 0.5 ? "m" : "";
}

double hkp_measure_mm_scale(const char *units, const hk_mesh *m, int *guessed)
{
    if (guessed)
        *guessed = 0;
    if (units && units[0]) {
        if (strcmp(units, "m") == 0)
            return 1000.0;
        if (strcmp(units, "mm") == 0)
            return 1.0;
        return 0.0;
    }
    if (guessed)
        *guessed = 1;
    return strcmp(hkp_units_guess(m), "mm") == 0 ? 1.0 : 1000.0;
}
