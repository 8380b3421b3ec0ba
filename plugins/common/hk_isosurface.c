#include "hk_isosurface.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Cube corners are bit masks: bit 0 = +x, bit 1 = +y, bit 2 = +z. A Kuhn tetrahedron is the
 * chain 0 -> e_a -> e_a + e_b -> 7 for a permutation (a, b, c) of the axes. */
static const uint8_t kuhn_perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                        {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
/* The 6 edges of a tetrahedron as pairs of its local vertices 0..3. */
static const uint8_t tet_edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

typedef struct iso_case {
    uint8_t count;   /* 0, 3 (triangle) or 4 (quad, cyclic) */
    uint8_t edge[4]; /* local tet edges, oriented so the normal points outside */
} iso_case;

typedef struct iso_tables {
    uint8_t corner[6][4]; /* cube corner mask of each tet vertex */
    iso_case cases[6][16];
    /* per cube inside mask: triangles of its 6 tets, and crossed lattice edges from corner 0
     * (every lattice edge starts at the corner 0 of exactly one cube, so these sum to the
     * vertices) */
    uint8_t cube_tris[256], cube_verts[256];
} iso_tables;

static int local_edge(int a, int b)
{
    for (int e = 0; e < 6; e++)
        if ((tet_edge[e][0] == a && tet_edge[e][1] == b) ||
            (tet_edge[e][0] == b && tet_edge[e][1] == a))
            return e;
    return -1;
}

static void corner_pos(int mask, int p[3])
{
    p[0] = mask & 1;
    p[1] = (mask >> 1) & 1;
    p[2] = (mask >> 2) & 1;
}

/* Twice the midpoint of tet edge e (integer lattice coordinates). */
static void edge_mid2(const uint8_t corner[4], int e, int m[3])
{
    int a[3], b[3];
    corner_pos(corner[tet_edge[e][0]], a);
    corner_pos(corner[tet_edge[e][1]], b);
    for (int i = 0; i < 3; i++)
        m[i] = a[i] + b[i];
}

/* Sign of ((m1-m0) x (m2-m0)) . (out - in) with midpoints: the level set of a linear function
 * in a tetrahedron is planar and its crossing points stay strictly inside their edges, so the
 * orientation found with midpoints holds for every actual interpolation. */
static int orient_sign(const uint8_t corner[4], const uint8_t *edges, int in_v, int out_v)
{
    int m0[3], m1[3], m2[3], pi[3], po[3];
    edge_mid2(corner, edges[0], m0);
    edge_mid2(corner, edges[1], m1);
    edge_mid2(corner, edges[2], m2);
    corner_pos(corner[in_v], pi);
    corner_pos(corner[out_v], po);
    int u[3], v[3], d[3];
    for (int i = 0; i < 3; i++) {
        u[i] = m1[i] - m0[i];
        v[i] = m2[i] - m0[i];
        d[i] = po[i] - pi[i];
    }
    int n0 = u[1] * v[2] - u[2] * v[1];
    int n1 = u[2] * v[0] - u[0] * v[2];
    int n2 = u[0] * v[1] - u[1] * v[0];
    int s = n0 * d[0] + n1 * d[1] + n2 * d[2];
    return (s > 0) - (s < 0);
}

static void build_tables(iso_tables *t)
{
    memset(t, 0, sizeof *t);
    for (int k = 0; k < 6; k++) {
        int a = kuhn_perm[k][0], b = kuhn_perm[k][1];
        t->corner[k][0] = 0;
        t->corner[k][1] = (uint8_t)(1 << a);
        t->corner[k][2] = (uint8_t)((1 << a) | (1 << b));
        t->corner[k][3] = 7;
        for (int m = 1; m < 15; m++) {
            iso_case *c = &t->cases[k][m];
            int in[4], out[4], ni = 0, no = 0;
            for (int v = 0; v < 4; v++) {
                if (m & (1 << v))
                    in[ni++] = v;
                else
                    out[no++] = v;
            }
            if (ni == 1 || ni == 3) {
                int lone = ni == 1 ? in[0] : out[0];
                const int *others = ni == 1 ? out : in;
                c->count = 3;
                for (int i = 0; i < 3; i++)
                    c->edge[i] = (uint8_t)local_edge(lone, others[i]);
                int iv = ni == 1 ? lone : others[0];
                int ov = ni == 1 ? others[0] : lone;
                if (orient_sign(t->corner[k], c->edge, iv, ov) < 0) {
                    uint8_t tmp = c->edge[1];
                    c->edge[1] = c->edge[2];
                    c->edge[2] = tmp;
                }
            } else {
                /* in {a,b}, out {c,d}: the cycle ac, ad, bd, bc (neighbours share a vertex) */
                c->count = 4;
                c->edge[0] = (uint8_t)local_edge(in[0], out[0]);
                c->edge[1] = (uint8_t)local_edge(in[0], out[1]);
                c->edge[2] = (uint8_t)local_edge(in[1], out[1]);
                c->edge[3] = (uint8_t)local_edge(in[1], out[0]);
                if (orient_sign(t->corner[k], c->edge, in[0], out[0]) < 0) {
                    uint8_t tmp = c->edge[1];
                    c->edge[1] = c->edge[3];
                    c->edge[3] = tmp;
                }
            }
        }
    }
    for (int inside = 0; inside < 256; inside++) {
        int tris = 0, verts = 0;
        for (int k = 0; k < 6; k++) {
            int m = 0;
            for (int q = 0; q < 4; q++)
                if (inside & (1 << t->corner[k][q]))
                    m |= 1 << q;
            tris += t->cases[k][m].count == 3 ? 1 : t->cases[k][m].count == 4 ? 2 : 0;
        }
        for (int dir = 1; dir < 8; dir++)
            verts += ((inside ^ (inside >> dir)) & 1) != 0;
        t->cube_tris[inside] = (uint8_t)tris;
        t->cube_verts[inside] = (uint8_t)verts;
    }
}

typedef struct iso_state {
    const hkp_iso_grid *g;
    float iso;
    float pad; /* value of the virtual outside layer */
    uint32_t px, py;  /* padded layer size: n[0]+2, n[1]+2 */
    int32_t *layer[2]; /* vertex id per (padded sample, lattice direction 1..7), -1 = none */
    hk_mesh *out;      /* sized by the counting pass */
} iso_state;

static float sample(const iso_state *s, long i, long j, long k)
{
    const hkp_iso_grid *g = s->g;
    if (i < 0 || j < 0 || k < 0 || i >= (long)g->n[0] || j >= (long)g->n[1] || k >= (long)g->n[2])
        return s->pad;
    return g->values[((size_t)k * g->n[1] + (size_t)j) * g->n[0] + (size_t)i];
}

/* The vertex on the lattice edge from sample (i,j,k) in direction mask dir (bits x,y,z). dz0 is
 * the start's layer relative to the current slab (0 = lower, 1 = upper). */
static int32_t edge_vertex(iso_state *s, long i, long j, long k, int dz0, int dir)
{
    size_t slot = (((size_t)(j + 1) * s->px) + (size_t)(i + 1)) * 7 + (size_t)(dir - 1);
    int32_t *cell = &s->layer[dz0][slot];
    if (*cell >= 0)
        return *cell;
    hk_mesh *m = s->out;
    long di = dir & 1, dj = (dir >> 1) & 1, dk = (dir >> 2) & 1;
    double va = sample(s, i, j, k), vb = sample(s, i + di, j + dj, k + dk);
    double t = (s->iso - va) / (vb - va);
    /* keep vertices strictly inside their edge so no triangle collapses */
    if (!(t > 1e-3))
        t = 1e-3;
    if (t > 1.0 - 1e-3)
        t = 1.0 - 1e-3;
    const hkp_iso_grid *g = s->g;
    double *p = m->positions + 3 * (size_t)m->vertex_count;
    p[0] = g->origin[0] + g->spacing[0] * ((double)i + t * (double)di);
    p[1] = g->origin[1] + g->spacing[1] * ((double)j + t * (double)dj);
    p[2] = g->origin[2] + g->spacing[2] * ((double)k + t * (double)dk);
    *cell = (int32_t)m->vertex_count++;
    return *cell;
}

static void emit(iso_state *s, int32_t a, int32_t b, int32_t c)
{
    hk_mesh *m = s->out;
    uint32_t *t = m->triangles + 3 * (size_t)m->triangle_count++;
    t[0] = (uint32_t)a;
    t[1] = (uint32_t)b;
    t[2] = (uint32_t)c;
}

static double dist2(const double *a, const double *b)
{
    double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}

static void set_err(hkp_diag *diag, const char *msg, long i, long j, long k)
{
    hkp_errf(diag, "%s (sample %ld,%ld,%ld)", msg, i, j, k);
}

static hk_status check_grid(const hkp_iso_grid *g, float iso, hkp_diag *diag, float *vmax_out)
{
    if (diag)
        diag->err[0] = '\0';
    if (!g || !g->values || g->n[0] == 0 || g->n[1] == 0 || g->n[2] == 0) {
        set_err(diag, "isosurface grid: empty grid or no values", 0, 0, 0);
        return HK_ERR_INPUT;
    }
    for (int a = 0; a < 3; a++)
        if (!(g->spacing[a] > 0.0) || !isfinite(g->spacing[a]) || !isfinite(g->origin[a])) {
            set_err(diag, "isosurface grid: spacing must be finite and > 0", 0, 0, 0);
            return HK_ERR_INPUT;
        }
    if (!isfinite(iso)) {
        set_err(diag, "isosurface: iso level must be finite", 0, 0, 0);
        return HK_ERR_INPUT;
    }
    size_t total = (size_t)g->n[0] * g->n[1] * g->n[2];
    float vmax = iso;
    for (size_t q = 0; q < total; q++) {
        float v = g->values[q];
        if (!isfinite(v)) {
            long i = (long)(q % g->n[0]), j = (long)((q / g->n[0]) % g->n[1]);
            long k = (long)(q / ((size_t)g->n[0] * g->n[1]));
            set_err(diag, "isosurface grid: value is not finite", i, j, k);
            return HK_ERR_INPUT;
        }
        if (v > vmax)
            vmax = v;
    }
    *vmax_out = vmax;
    return HK_OK;
}

static void init_state(iso_state *s, const hkp_iso_grid *g, float iso, float vmax)
{
    memset(s, 0, sizeof *s);
    s->g = g;
    s->iso = iso;
    double smax = g->spacing[0] > g->spacing[1] ? g->spacing[0] : g->spacing[1];
    if (g->spacing[2] > smax)
        smax = g->spacing[2];
    /* Outside padding: at least as far above iso as the largest inside value is far below
     * it would be; any positive margin works for the topology. */
    s->pad = (float)(vmax > iso ? vmax : iso + (float)smax);
    if (!(s->pad > iso))
        s->pad = iso + 1.0f;
    s->px = g->n[0] + 2;
    s->py = g->n[1] + 2;
}

/* The inside mask of the cube at (i,j,k): bit c set when its corner c is inside. */
static int cube_mask(const iso_state *s, long i, long j, long k)
{
    int inside = 0;
    for (int c = 0; c < 8; c++)
        if (sample(s, i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)) < s->iso)
            inside |= 1 << c;
    return inside;
}

/* The counting pass: the exact output counts, and (when cells is given) every crossed cube in
 * the extraction order as (padded linear index << 8 | inside mask). */
static hk_status count_cells(const iso_state *s, const iso_tables *tab, uint64_t **cells,
                             size_t *ncells, uint64_t *nv, uint64_t *nt)
{
    const hkp_iso_grid *g = s->g;
    const long nx = g->n[0], ny = g->n[1], nz = g->n[2];
    size_t n = 0, cap = 0;
    uint64_t v = 0, t = 0;
    uint64_t *list = NULL;
    for (long k = -1; k < nz; k++)
        for (long j = -1; j < ny; j++)
            for (long i = -1; i < nx; i++) {
                int inside = cube_mask(s, i, j, k);
                if (inside == 0 || inside == 255)
                    continue;
                v += tab->cube_verts[inside];
                t += tab->cube_tris[inside];
                if (!cells)
                    continue;
                if (n == cap) {
                    size_t nc = cap ? 2 * cap : 4096;
                    uint64_t *q = realloc(list, nc * sizeof *q);
                    if (!q) {
                        free(list);
                        return HK_ERR_NOMEM;
                    }
                    list = q;
                    cap = nc;
                }
                uint64_t lin = ((uint64_t)(k + 1) * (uint64_t)s->py + (uint64_t)(j + 1)) *
                                   (uint64_t)s->px + (uint64_t)(i + 1);
                list[n++] = lin << 8 | (uint64_t)inside;
            }
    if (cells) {
        *cells = list;
        *ncells = n;
    }
    *nv = v;
    *nt = t;
    return HK_OK;
}

/* Checks the grid, builds the tables and runs the counting pass (listing the crossed cubes when
 * cells is given; freed again on failure). */
static hk_status count_pass(const hkp_iso_grid *g, float iso, iso_tables *tab, iso_state *s,
                            uint64_t **cells, size_t *ncells, uint64_t *nv, uint64_t *nt,
                            hkp_diag *diag)
{
    float vmax;
    hk_status rc = check_grid(g, iso, diag, &vmax);
    if (rc)
        return rc;
    build_tables(tab);
    init_state(s, g, iso, vmax);
    if (count_cells(s, tab, cells, ncells, nv, nt))
        return hkp_fail(diag, HK_ERR_NOMEM, "isosurface: out of memory");
    if (*nv >= 0x7fffffffu || *nt >= 0xfffffffeu) {
        if (cells) {
            free(*cells);
            *cells = NULL;
        }
        return hkp_fail(diag, HK_ERR_FAILED, "isosurface: more than 2^32-1 vertices or triangles");
    }
    return HK_OK;
}

hk_status hkp_isosurface_count(const hkp_iso_grid *g, float iso, uint32_t *vertex_count,
                               uint32_t *triangle_count, hkp_diag *diag)
{
    iso_tables tab;
    iso_state s;
    uint64_t nv, nt;
    hk_status rc = count_pass(g, iso, &tab, &s, NULL, NULL, &nv, &nt, diag);
    if (rc)
        return rc;
    *vertex_count = (uint32_t)nv;
    *triangle_count = (uint32_t)nt;
    return HK_OK;
}

hk_status hkp_isosurface_extract(const hkp_iso_grid *g, float iso, const hkp_mesh_alloc *alloc,
                                 uint32_t flags, hk_mesh **out, hkp_diag *diag)
{
    *out = NULL;
    iso_tables tab;
    iso_state s;
    uint64_t *cells = NULL, nv = 0, nt = 0; /* set by count_pass; GCC 12 -O3 cannot see it */
    size_t ncells = 0;
    hk_status rc = count_pass(g, iso, &tab, &s, &cells, &ncells, &nv, &nt, diag);
    if (rc)
        return rc;
    size_t lsz = (size_t)s.px * s.py * 7;
    s.layer[0] = malloc(lsz * sizeof(int32_t));
    s.layer[1] = malloc(lsz * sizeof(int32_t));
    hk_mesh *m = NULL;
    if (s.layer[0] && s.layer[1])
        m = alloc->mesh_new(alloc->user, (uint32_t)nv, (uint32_t)nt, flags);
    if (!m) {
        free(s.layer[0]);
        free(s.layer[1]);
        free(cells);
        return hkp_fail(diag, HK_ERR_NOMEM, "isosurface: out of memory");
    }
    /* filled from here on: the counts grow back to what the counting pass found */
    m->vertex_count = 0;
    m->triangle_count = 0;
    s.out = m;
    long slab = LONG_MIN; /* the slab the layers hold */
    for (size_t c = 0; c < ncells; c++) {
        uint64_t lin = cells[c] >> 8;
        int inside = (int)(cells[c] & 255);
        long i = (long)(lin % s.px) - 1, j = (long)((lin / s.px) % s.py) - 1;
        long k = (long)(lin / ((uint64_t)s.px * s.py)) - 1;
        if (k != slab) {
            /* next slab: this slab's upper layer becomes the lower one; after a gap neither
             * holds anything of the new slab */
            if (k == slab + 1) {
                int32_t *tmp = s.layer[0];
                s.layer[0] = s.layer[1];
                s.layer[1] = tmp;
            } else {
                memset(s.layer[0], 0xff, lsz * sizeof(int32_t));
            }
            memset(s.layer[1], 0xff, lsz * sizeof(int32_t));
            slab = k;
        }
        for (int t = 0; t < 6; t++) {
            const uint8_t *cn = tab.corner[t];
            int mm = 0;
            for (int q = 0; q < 4; q++)
                if (inside & (1 << cn[q]))
                    mm |= 1 << q;
            const iso_case *cs = &tab.cases[t][mm];
            if (cs->count == 0)
                continue;
            int32_t vid[4];
            for (int e = 0; e < cs->count; e++) {
                int ca = cn[tet_edge[cs->edge[e]][0]], cb = cn[tet_edge[cs->edge[e]][1]];
                int lo = (ca & cb) == ca ? ca : cb; /* chain: one contains the other */
                int dir = ca ^ cb;
                int dz0 = (lo >> 2) & 1;
                vid[e] = edge_vertex(&s, i + (lo & 1), j + ((lo >> 1) & 1), k + dz0, dz0, dir);
            }
            if (cs->count == 3) {
                emit(&s, vid[0], vid[1], vid[2]);
            } else {
                const double *P = m->positions;
                double d02 = dist2(P + 3 * (size_t)vid[0], P + 3 * (size_t)vid[2]);
                double d13 = dist2(P + 3 * (size_t)vid[1], P + 3 * (size_t)vid[3]);
                if (d02 <= d13) {
                    emit(&s, vid[0], vid[1], vid[2]);
                    emit(&s, vid[0], vid[2], vid[3]);
                } else {
                    emit(&s, vid[1], vid[2], vid[3]);
                    emit(&s, vid[1], vid[3], vid[0]);
                }
            }
        }
    }
    free(s.layer[0]);
    free(s.layer[1]);
    free(cells);
    *out = m;
    return HK_OK;
}
