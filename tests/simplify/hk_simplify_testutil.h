/* Checks shared by the simplify tests (header-only, static). */
#ifndef HK_SIMPLIFY_TESTUTIL_H
#define HK_SIMPLIFY_TESTUTIL_H

#include "hk_measure.h"
#include "hk_mesh_topo.h"
#include "hk_simplify.h"
#include "simplify_testmesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A result in the tests' own malloc'd arrays: the cores write into caller-allocated buffers
 * (room for the input's counts), these helpers allocate them and keep the counts and stats. */
typedef struct stt_result {
    uint32_t vertex_count, triangle_count;
    double *positions;
    uint8_t *colors; /* NULL when the input had none */
    uint32_t *triangles;
    uint32_t *source_vertex;
    double max_error;
    uint32_t collapses;
} stt_result;

static inline void stt_result_free(stt_result *r)
{
    free(r->positions);
    free(r->colors);
    free(r->triangles);
    free(r->source_vertex);
    memset(r, 0, sizeof(*r));
}

static inline hk_status stt_run(int qem, const double *pos, const uint8_t *col, uint32_t nv,
                                const uint32_t *tri, uint32_t nt, const void *opts,
                                stt_result *r, hkp_diag *err)
{
    memset(r, 0, sizeof(*r));
    r->positions = malloc((nv ? nv : 1) * 3 * sizeof(double));
    r->triangles = malloc((nt ? nt : 1) * 3 * sizeof(uint32_t));
    r->source_vertex = malloc((nv ? nv : 1) * sizeof(uint32_t));
    r->colors = col ? malloc((nv ? nv : 1) * 3) : NULL;
    if (!r->positions || !r->triangles || !r->source_vertex || (col && !r->colors)) {
        stt_result_free(r);
        return HK_ERR_NOMEM;
    }
    uint32_t flags = col ? HK_MESH_COLORS : 0;
    hk_mesh in = {sizeof(hk_mesh), flags, nv, nt, (double *)pos, NULL, (uint8_t *)col,
                  (uint32_t *)tri};
    hk_mesh out = {sizeof(hk_mesh), flags, nv, nt, r->positions, NULL, r->colors, r->triangles};
    hkp_simplify_stats st;
    hk_status s = qem ? hkp_qem_simplify(&in, opts, &out, r->source_vertex, &st, err)
                      : hkp_cluster_simplify(&in, opts, &out, r->source_vertex, &st, err);
    if (s != HK_OK) {
        stt_result_free(r); /* a failed run leaves nothing to free, as the tests expect */
        return s;
    }
    r->vertex_count = out.vertex_count;
    r->triangle_count = out.triangle_count;
    r->max_error = st.max_error;
    r->collapses = st.collapses;
    return s;
}

static inline hk_status stt_qem(const double *pos, const uint8_t *col, uint32_t nv,
                                const uint32_t *tri, uint32_t nt, const hkp_qem_opts *o,
                                stt_result *r, hkp_diag *err)
{
    return stt_run(1, pos, col, nv, tri, nt, o, r, err);
}

static inline hk_status stt_cluster(const double *pos, const uint8_t *col, uint32_t nv,
                                    const uint32_t *tri, uint32_t nt, const hkp_cluster_opts *o,
                                    stt_result *r, hkp_diag *err)
{
    return stt_run(0, pos, col, nv, tri, nt, o, r, err);
}

/* Unnormalised normal (twice the area) and centroid of output triangle t. */
static inline void stt_tri_normal(const stt_result *r, uint32_t t, double n[3],
                                  double c[3])
{
    const double *a = r->positions + 3 * (size_t)r->triangles[3 * t];
    const double *b = r->positions + 3 * (size_t)r->triangles[3 * t + 1];
    const double *d = r->positions + 3 * (size_t)r->triangles[3 * t + 2];
    double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double e2[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    for (int k = 0; k < 3; k++)
        c[k] = (a[k] + b[k] + d[k]) / 3.0;
}

typedef struct stt_topo {
    long long euler;
    uint32_t components, boundary_loops, nonmanifold_edges, duplicate_faces;
} stt_topo;

static inline int stt_topology(const double *pos, uint32_t nv, const uint32_t *tri, uint32_t nt,
                               stt_topo *o)
{
    hkp_mesh_topo t;
    hkp_topo_summary s;
    if (hkp_topo_build(&t, nv, tri, nt, NULL))
        return -1;
    int rc = hkp_topo_summarize(&t, &s);
    hkp_topo_free(&t);
    if (rc)
        return -1;
    o->euler = (long long)s.euler;
    o->components = s.components_by_edge;
    o->boundary_loops = s.boundary_loops;
    hk_mesh m = {sizeof(hk_mesh), 0, nv, nt, (double *)pos, NULL, NULL, (uint32_t *)tri};
    return hkp_measure_defects(&m, &o->nonmanifold_edges, &o->duplicate_faces);
}

typedef struct stt_boundary {
    uint32_t count, loops;
    double *sorted; /* 3 * count, positions of the boundary vertices, lexicographic */
} stt_boundary;

static int stt_cmp_p3(const void *x, const void *y)
{
    const double *a = x, *b = y;
    for (int k = 0; k < 3; k++)
        if (a[k] != b[k])
            return a[k] < b[k] ? -1 : 1;
    return 0;
}

static inline int stt_boundary_get(const double *pos, uint32_t nv, const uint32_t *tri,
                                   uint32_t nt, stt_boundary *b)
{
    memset(b, 0, sizeof(*b));
    hkp_mesh_topo t;
    if (hkp_topo_build(&t, nv, tri, nt, NULL))
        return -1;
    uint8_t *on = calloc(nv ? nv : 1, 1);
    b->sorted = malloc(3 * sizeof(double) * (nv ? nv : 1));
    hkp_topo_loops loops;
    if (!on || !b->sorted || hkp_topo_boundary_loops(&t, &loops)) {
        free(on);
        hkp_topo_free(&t);
        return -1;
    }
    b->loops = loops.count;
    hkp_topo_loops_free(&loops);
    for (uint32_t e = 0; e < t.edge_count; e++)
        if (t.edge_flags[e] & HK_EDGE_BOUNDARY)
            on[t.edge_v[2 * e]] = on[t.edge_v[2 * e + 1]] = 1;
    for (uint32_t i = 0; i < nv; i++)
        if (on[i]) {
            memcpy(b->sorted + 3 * (size_t)b->count, pos + 3 * (size_t)i, 3 * sizeof(double));
            b->count++;
        }
    qsort(b->sorted, b->count, 3 * sizeof(double), stt_cmp_p3);
    free(on);
    hkp_topo_free(&t);
    return 0;
}

static inline void stt_boundary_free(stt_boundary *b)
{
    free(b->sorted);
    memset(b, 0, sizeof(*b));
}

/* Two-sided colour RMS (/255) between the input and a result. */
static inline double stt_color_rms(const stm_mesh *in, const stt_result *r)
{
    hk_mesh a = {sizeof(hk_mesh), HK_MESH_COLORS, in->nv, in->nt, in->pos, NULL, in->col, in->tri};
    hk_mesh b = {sizeof(hk_mesh), HK_MESH_COLORS, r->vertex_count, r->triangle_count,
                 r->positions, NULL, r->colors, r->triangles};
    hkp_measure_opts o = {50000, 7, 1.0, NULL};
    hkp_measure_result res;
    if (hkp_measure_meshes(&a, &b, &o, &res))
        return INFINITY;
    return res.color_rms;
}

#endif
