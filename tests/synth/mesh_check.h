/* Topology and geometry checks shared by the synth tests (plain arrays, no host). */
#ifndef HK_TEST_MESH_CHECK_H
#define HK_TEST_MESH_CHECK_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct mesh_stats {
    int edge_manifold;     /* every undirected edge in 1 or 2 triangles */
    int oriented;          /* every directed edge at most once */
    int degenerate;        /* triangles with a repeated vertex */
    int unreferenced;      /* vertices used by no triangle */
    int bowtie;            /* vertices whose triangles form more than one fan */
    uint32_t components;   /* edge-connected triangle components */
    uint32_t boundary_loops;
    uint32_t boundary_edges;
    long euler;            /* V - E + F */
    double volume;         /* signed, by the divergence theorem */
} mesh_stats;

static int mc_cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return (x > y) - (x < y);
}

static uint32_t mc_find(uint32_t *p, uint32_t x)
{
    while (p[x] != x) {
        p[x] = p[p[x]];
        x = p[x];
    }
    return x;
}

static void mc_union(uint32_t *p, uint32_t a, uint32_t b)
{
    a = mc_find(p, a);
    b = mc_find(p, b);
    if (a != b)
        p[a > b ? a : b] = a > b ? b : a;
}

static inline mesh_stats mesh_check(const double *pos, uint32_t nv, const uint32_t *tri, uint32_t nt)
{
    mesh_stats st;
    memset(&st, 0, sizeof st);
    st.edge_manifold = 1;
    st.oriented = 1;
    size_t ne = (size_t)nt * 3;
    uint64_t *dir = malloc(ne * sizeof *dir), *und = malloc(ne * sizeof *und);
    uint32_t *used = calloc(nv, sizeof *used);
    for (uint32_t t = 0; t < nt; t++) {
        const uint32_t *v = tri + 3 * (size_t)t;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
            st.degenerate++;
        for (int k = 0; k < 3; k++) {
            uint32_t a = v[k], b = v[(k + 1) % 3];
            used[a]++;
            dir[3 * (size_t)t + k] = ((uint64_t)a << 32) | b;
            und[3 * (size_t)t + k] = a < b ? ((uint64_t)a << 32) | b : ((uint64_t)b << 32) | a;
        }
        const double *p0 = pos + 3 * (size_t)v[0], *p1 = pos + 3 * (size_t)v[1],
                     *p2 = pos + 3 * (size_t)v[2];
        st.volume += (p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) -
                      p0[1] * (p1[0] * p2[2] - p1[2] * p2[0]) +
                      p0[2] * (p1[0] * p2[1] - p1[1] * p2[0])) / 6.0;
    }
    for (uint32_t v = 0; v < nv; v++)
        if (!used[v])
            st.unreferenced++;
    qsort(dir, ne, sizeof *dir, mc_cmp_u64);
    for (size_t i = 1; i < ne; i++)
        if (dir[i] == dir[i - 1])
            st.oriented = 0;
    qsort(und, ne, sizeof *und, mc_cmp_u64);
    size_t nedges = 0;
    /* boundary edges, for loops */
    uint32_t *bnext = malloc((size_t)nv * sizeof *bnext);
    for (uint32_t v = 0; v < nv; v++)
        bnext[v] = UINT32_MAX;
    for (size_t i = 0; i < ne;) {
        size_t j = i;
        while (j < ne && und[j] == und[i])
            j++;
        nedges++;
        if (j - i > 2)
            st.edge_manifold = 0;
        if (j - i == 1)
            st.boundary_edges++;
        i = j;
    }
    /* boundary loops: follow directed boundary edges (a,b) whose reverse does not exist */
    uint32_t *vp = malloc((size_t)nv * sizeof *vp);
    for (uint32_t v = 0; v < nv; v++)
        vp[v] = v;
    for (size_t i = 0; i < ne; i++) {
        uint64_t e = dir[i];
        uint64_t rev = (e << 32) | (e >> 32);
        if (!bsearch(&rev, dir, ne, sizeof *dir, mc_cmp_u64)) {
            uint32_t a = (uint32_t)(e >> 32), b = (uint32_t)e;
            if (bnext[a] != UINT32_MAX)
                st.bowtie++; /* two boundary edges leave one vertex */
            bnext[a] = b;
            mc_union(vp, a, b);
        }
    }
    for (uint32_t v = 0; v < nv; v++)
        if (bnext[v] != UINT32_MAX && mc_find(vp, v) == v)
            st.boundary_loops++;
    /* components by shared vertices */
    for (uint32_t v = 0; v < nv; v++)
        vp[v] = v;
    for (uint32_t t = 0; t < nt; t++) {
        mc_union(vp, tri[3 * (size_t)t], tri[3 * (size_t)t + 1]);
        mc_union(vp, tri[3 * (size_t)t], tri[3 * (size_t)t + 2]);
    }
    for (uint32_t v = 0; v < nv; v++)
        if (used[v] && mc_find(vp, v) == v)
            st.components++;
    st.euler = (long)nv - (long)nedges + (long)nt;
    free(dir);
    free(und);
    free(used);
    free(bnext);
    free(vp);
    return st;
}

static inline double md_dot(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline double point_tri_dist(const double *p, const double *a, const double *b, const double *c)
{
    /* project to the plane, test inside with barycentrics, else the nearest edge */
    double ab[3], ac[3], ap[3], n[3];
    for (int i = 0; i < 3; i++) {
        ab[i] = b[i] - a[i];
        ac[i] = c[i] - a[i];
        ap[i] = p[i] - a[i];
    }
    n[0] = ab[1] * ac[2] - ab[2] * ac[1];
    n[1] = ab[2] * ac[0] - ab[0] * ac[2];
    n[2] = ab[0] * ac[1] - ab[1] * ac[0];
    double nn = md_dot(n, n);
    if (nn > 0) {
        double d = md_dot(ap, n) / nn;
        double q[3] = {p[0] - d * n[0], p[1] - d * n[1], p[2] - d * n[2]};
        double v0[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
        double d00 = md_dot(ab, ab), d01 = md_dot(ab, ac), d11 = md_dot(ac, ac);
        double d20 = md_dot(v0, ab), d21 = md_dot(v0, ac);
        double den = d00 * d11 - d01 * d01;
        if (den > 0) {
            double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
            if (v >= 0 && w >= 0 && v + w <= 1)
                return fabs(d) * sqrt(nn);
        }
    }
    const double *E[3][2] = {{a, b}, {b, c}, {c, a}};
    double best = 1e30;
    for (int e = 0; e < 3; e++) {
        const double *s0 = E[e][0], *s1 = E[e][1];
        double d[3] = {s1[0] - s0[0], s1[1] - s0[1], s1[2] - s0[2]};
        double w[3] = {p[0] - s0[0], p[1] - s0[1], p[2] - s0[2]};
        double dd = md_dot(d, d), t = dd > 0 ? md_dot(w, d) / dd : 0;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        double r[3] = {w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2]};
        double l = sqrt(md_dot(r, r));
        if (l < best)
            best = l;
    }
    return best;
}

/* Distance from p to the closest triangle (brute force). */
static inline double mesh_distance(const double *pos, const uint32_t *tri, uint32_t nt, const double *p)
{
    double best = 1e30;
    for (uint32_t t = 0; t < nt; t++) {
        const double *a = pos + 3 * (size_t)tri[3 * (size_t)t];
        double d = point_tri_dist(p, a, pos + 3 * (size_t)tri[3 * (size_t)t + 1],
                                  pos + 3 * (size_t)tri[3 * (size_t)t + 2]);
        if (d < best)
            best = d;
    }
    return best;
}

#endif
