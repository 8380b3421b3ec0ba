/* Quadric-error edge collapse with colour, Hoppe 1999 form. See hk_simplify.h.
 *
 * Data layout, chosen for speed on ~400k-triangle scans:
 *  - positions are normalised (centred, divided by the mean edge length) so that geometric and
 *    colour errors are comparable and quadric sums stay well conditioned;
 *  - per-vertex triangle lists are singly linked through triangle corners (cnext), spliced in
 *    O(degree) on a collapse; dead triangles are unlinked lazily while walking a list;
 *  - every triangle stores the collapse cost of its three edges (both triangles of an interior
 *    edge hold the same value), so a vertex's cheapest edge is a walk over its own fan without
 *    touching any quadric. Only edges at the survivor change on a collapse: those are evaluated
 *    (about eight per collapse); a neighbour's key then follows exactly, from that one new cost
 *    or, when its cheapest edge went to the merged pair, from a walk over its stored costs;
 *  - an indexed 4-ary heap over vertices holds each vertex's cheapest edge, with exact keys;
 *  - the work runs on a renumbered copy: vertices along a Z-order curve, triangles by their
 *    lowest vertex, so neighbours share cache lines and pages (2 MB pages were measured again:
 *    faster loop but occasional allocation stalls, no net gain for one run; not used).
 * Determinism: ties in the heap go to the lower input vertex index, ties between edges to the
 * lower input neighbour index, quadrics are summed in input triangle order and the output is
 * in input order, so the renumbering changes no bit of the result; nothing depends on
 * addresses or hashing. */
#include "hk_simplify.h"
#include "hk_diag.h"
#include "hk_geom.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef HK_QEM_STATS
#include <time.h>
#define QSTAT_T(var)                                                                           \
    struct timespec var##_ts;                                                                  \
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &var##_ts);                                         \
    double var = (double)var##_ts.tv_sec + 1e-9 * (double)var##_ts.tv_nsec
static double qstat_now(void)
{
    QSTAT_T(t);
    return t;
}
#else
#define QSTAT_T(var) (void)0
#endif

#define NONE UINT32_MAX
#define NATTR 3

enum {
    VF_BOUNDARY = 1u << 0, /* on a boundary edge */
    VF_FROZEN = 1u << 1,   /* non-manifold surroundings: no collapse touches it */
    VF_LOCKED = 1u << 2,   /* may absorb a neighbour but never moves or disappears */
    VF_DEAD = 1u << 3,
    VF_MOVED = 1u << 4, /* position/colour no longer the input's */
};

/* Minimum cosine between a triangle's normal before and after a collapse (about 84 degrees). */
#define QEM_MIN_COS 0.1
/* Triangles below this quality (1 = equilateral) may not be created unless already worse. */
#define QEM_MIN_QUALITY 0.05

/* (3+m)-dim quadric Q(p,s) = [p s]^T [[B, C],[C^T, area*I]] [p s] + 2 [bp bs].[p s] + cc. */
typedef struct quadric {
    double b[6]; /* symmetric 3x3: xx xy xz yy yz zz */
    double c[3 * NATTR]; /* C[i*NATTR+j]: position row i, attribute column j */
    double bp[3];
    double bs[NATTR];
    double cc;
    double area;
    double pad;
} quadric;

_Static_assert(sizeof(quadric) % 64 == 0, "quadrics fill whole cache lines");


typedef struct scratch {
    uint32_t *v;
    double *cost;
    uint32_t n, cap;
} scratch;

/* Hot per-vertex and per-triangle fields packed together: the collapses visit the mesh in
 * cost order, i.e. at random, so every separate array would cost its own cache miss. */
typedef struct vert {
    double pos[3]; /* normalised */
    double key;    /* cost of the edge to best, INFINITY when not in the heap */
    uint32_t best; /* cheapest neighbour, or NONE */
    uint32_t orig; /* input index: every tie-break uses it, so the renumbering changes nothing */
    uint32_t mark;
    uint32_t first; /* first corner of the triangle list */
    uint32_t flag;
    uint32_t slot; /* index in the ring being built (valid while mark is current) */
    uint32_t changed; /* passes: the pass that last moved it (its edges' costs are stale) */
    uint32_t pad;
} vert;

_Static_assert(sizeof(vert) == 64, "a vertex fills one cache line");

/* One cache line: the fan walks read the corners, links and edge costs together. */
typedef struct tri {
    double cost[3];   /* collapse cost of edge v[k] - v[k+1]; INFINITY: not allowed */
    uint32_t v[3];
    uint32_t next[3]; /* next corner of the same vertex */
    uint32_t dead;
    uint32_t src; /* input triangle index (passes compact the array) */
    uint32_t pad[2];
} tri;

_Static_assert(sizeof(tri) == 64, "a triangle fills one cache line");

typedef struct qem {
    uint32_t nv, nt, alive_faces;
    vert *vx;
    tri *tx;
    void *vx_mem, *tx_mem, *q_mem; /* the allocations behind vx, tx and q */
    float *attr; /* 3 nv, colour * weight */
    quadric *q;  /* 64-byte aligned, padded to whole cache lines */
    uint32_t stamp;
    uint64_t *heap; /* heap_mem + 3, see heap_pack */
    uint64_t *heap_mem;
    uint32_t *hpos; /* heap slot by input vertex index, or NONE */
    uint32_t *o2n;  /* input vertex index -> working index */
    uint32_t hn;
    scratch ring; /* ring of the survivor */
    hkp_qem_opts o;
    double scale, center[3], weight;
    double max_err2; /* normalised, squared; 0 = unbounded */
    double worst;    /* largest error done, normalised squared */
    uint32_t collapses;
    uint32_t pass; /* current pass of the passes strategy */
#ifdef HK_QEM_STATS /* -DHK_QEM_STATS prints work counters to stderr, for tuning */
    uint64_t n_cost, n_reject, n_pop, n_rekey;
#endif
} qem;

/* Zeroed and cache-line aligned; *raw is what to free. Unlike aligned_alloc + memset, calloc
 * leaves pages that come fresh from the system (zero already) to their first real write. */
static void *line_calloc(size_t count, size_t size, void **raw)
{
    *raw = calloc(count * size + 64, 1);
    if (!*raw)
        return NULL;
    return (void *)(((uintptr_t)*raw + 63) & ~(uintptr_t)63);
}


void hkp_qem_opts_default(hkp_qem_opts *o)
{
    o->target_faces = 50000;
    o->ratio = 0.0;
    o->max_error = 0.0;
    o->color_weight = 1.0;
    o->boundary_weight = 1000.0;
    o->lock_boundary = 1;
    o->check_flips = 1;
    o->preserve_topology = 1;
    o->strategy = HK_QEM_PASSES;
    o->face_weight = HK_QEM_WEIGHT_SQRT_AREA;
    o->cancel = NULL;
}

/* ---- heap ---------------------------------------------------------------------------------- */
/* Heap entries pack the cost, rounded to float (whose bit pattern orders like the value for
 * non-negative numbers), above the vertex's INPUT index: one integer compare orders by cost and
 * breaks ties by the lower input vertex, so the spatial renumbering changes no decision. The
 * exact double key stays in vx[v].key. Slots are kept in their own array, indexed by input
 * index, so sifting touches only the heap and that array (a few MB), never a vertex record. */
static inline uint64_t heap_pack(double key, uint32_t orig)
{
    float f = (float)key;
    uint32_t bits;
    memcpy(&bits, &f, sizeof(bits));
    return (uint64_t)bits << 32 | orig;
}

/* A 4-ary heap: half the depth of a binary one, and the four children of a node share half a
 * cache line (the array starts 3 items before a 64-byte boundary, see hkp_qem_simplify). */
static void heap_up(qem *s, uint32_t i)
{
    uint64_t it = s->heap[i];
    uint32_t *hp = s->hpos;
    while (i > 0) {
        uint32_t p = (i - 1) / 4;
        if (it >= s->heap[p])
            break;
        s->heap[i] = s->heap[p];
        hp[(uint32_t)s->heap[i]] = i;
        i = p;
    }
    s->heap[i] = it;
    hp[(uint32_t)it] = i;
}

static void heap_down(qem *s, uint32_t i)
{
    uint64_t it = s->heap[i];
    uint32_t n = s->hn;
    uint64_t *h = s->heap;
    uint32_t *hp = s->hpos;
    for (;;) {
        uint32_t l = 4 * i + 1;
        if (l >= n)
            break;
        uint32_t m = l;
        uint64_t mk = h[l];
        if (l + 4 <= n) {
            /* Branch-free minimum of the four children. */
            uint32_t m2 = h[l + 3] < h[l + 2] ? l + 3 : l + 2;
            m = h[l + 1] < h[l] ? l + 1 : l;
            m = h[m2] < h[m] ? m2 : m;
            mk = h[m];
        } else {
            for (uint32_t j = l + 1; j < n; j++)
                if (h[j] < mk) {
                    mk = h[j];
                    m = j;
                }
        }
        if (mk >= it)
            break;
        h[i] = mk;
        hp[(uint32_t)mk] = i;
        i = m;
    }
    h[i] = it;
    hp[(uint32_t)it] = i;
}

static void heap_remove(qem *s, uint32_t v)
{
    uint32_t o = s->vx[v].orig;
    uint32_t i = s->hpos[o];
    if (i == NONE)
        return;
    s->hpos[o] = NONE;
    s->vx[v].key = INFINITY;
    s->hn--;
    if (i == s->hn)
        return;
    uint64_t last = s->heap[s->hn];
    s->heap[i] = last;
    s->hpos[(uint32_t)last] = i;
    if (i > 0 && last < s->heap[(i - 1) / 4])
        heap_up(s, i);
    else
        heap_down(s, i);
}

/* Sets v's key (INFINITY removes it). */
static void heap_set(qem *s, uint32_t v, double key)
{
    if (!(key < INFINITY)) {
        heap_remove(s, v);
        return;
    }
    s->vx[v].key = key;
    uint32_t o = s->vx[v].orig;
    uint64_t k = heap_pack(key, o);
    uint32_t i = s->hpos[o];
    if (i == NONE) {
        i = s->hn++;
        s->heap[i] = k;
        s->hpos[o] = i;
        heap_up(s, i);
        return;
    }
    uint64_t old = s->heap[i];
    s->heap[i] = k;
    if (k < old)
        heap_up(s, i);
    else if (k > old)
        heap_down(s, i);
}

/* ---- scratch --------------------------------------------------------------------------------- */
static int scratch_push(scratch *sc, uint32_t v, double cost)
{
    if (sc->n == sc->cap) {
        uint32_t cap = sc->cap ? 2 * sc->cap : 64;
        uint32_t *nv = realloc(sc->v, cap * sizeof(*nv));
        if (!nv)
            return -1;
        sc->v = nv;
        double *nc = realloc(sc->cost, cap * sizeof(*nc));
        if (!nc)
            return -1;
        sc->cost = nc;
        sc->cap = cap;
    }
    sc->v[sc->n] = v;
    sc->cost[sc->n] = cost;
    sc->n++;
    return 0;
}

static uint32_t next_stamp(qem *s)
{
    if (s->stamp >= UINT32_MAX - 4) {
        for (uint32_t i = 0; i < s->nv; i++)
            s->vx[i].mark = 0;
        s->stamp = 0;
    }
    return ++s->stamp;
}

/* Iterates the live triangles of v, unlinking dead ones on the way:
 *   FOR_TRIS(s, v, c) { uint32_t t = c / 3; ... }   (c is the corner of v in t). */
#define FOR_TRIS(s, vtx, cvar)                                                                 \
    for (uint32_t *link_ = &(s)->vx[vtx].first, cvar; (cvar = *link_) != NONE;                 \
         link_ = ((s)->tx[cvar / 3].dead ? link_ : &(s)->tx[cvar / 3].next[cvar % 3]))         \
        if ((s)->tx[cvar / 3].dead) {                                                          \
            *link_ = (s)->tx[cvar / 3].next[cvar % 3];                                         \
        } else

/* ---- quadrics -------------------------------------------------------------------------------- */
static void quad_add(quadric *r, const quadric *a)
{
    double *x = (double *)r;
    const double *y = (const double *)a;
    for (size_t i = 0; i < sizeof(quadric) / sizeof(double); i++)
        x[i] += y[i];
}

/* Quadric of the colour-free part reduced by eliminating the attributes at their optimum:
 * E(p) = p^T M p + 2 r.p + k. */
typedef struct reduced {
    double m[6], r[3], k;
} reduced;

/* The attributes eliminated at their optimum from qa + qb (without forming the sum). */
static void quad_reduce2(const quadric *qa, const quadric *qb, reduced *o)
{
    for (int i = 0; i < 6; i++)
        o->m[i] = qa->b[i] + qb->b[i];
    for (int i = 0; i < 3; i++)
        o->r[i] = qa->bp[i] + qb->bp[i];
    o->k = qa->cc + qb->cc;
    double area = qa->area + qb->area;
    if (area <= 0.0)
        return;
    double ia = 1.0 / area;
    for (int j = 0; j < NATTR; j++) {
        double c0 = qa->c[0 * NATTR + j] + qb->c[0 * NATTR + j];
        double c1 = qa->c[1 * NATTR + j] + qb->c[1 * NATTR + j];
        double c2 = qa->c[2 * NATTR + j] + qb->c[2 * NATTR + j];
        double bs = qa->bs[j] + qb->bs[j];
        double c0a = c0 * ia, c1a = c1 * ia, c2a = c2 * ia;
        o->m[0] -= c0 * c0a;
        o->m[1] -= c0 * c1a;
        o->m[2] -= c0 * c2a;
        o->m[3] -= c1 * c1a;
        o->m[4] -= c1 * c2a;
        o->m[5] -= c2 * c2a;
        o->r[0] -= bs * c0a;
        o->r[1] -= bs * c1a;
        o->r[2] -= bs * c2a;
        o->k -= bs * bs * ia;
    }
}

static inline double reduced_eval(const reduced *e, const double p[3])
{
    const double *m = e->m;
    double x = p[0], y = p[1], z = p[2];
    double v = m[0] * x * x + m[3] * y * y + m[5] * z * z +
               2.0 * (m[1] * x * y + m[2] * x * z + m[4] * y * z) +
               2.0 * (e->r[0] * x + e->r[1] * y + e->r[2] * z) + e->k;
    return v > 0.0 ? v : 0.0;
}

static inline void sym_mul(const double m[6], const double v[3], double r[3])
{
    r[0] = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
    r[1] = m[1] * v[0] + m[3] * v[1] + m[4] * v[2];
    r[2] = m[2] * v[0] + m[4] * v[1] + m[5] * v[2];
}

/* Minimum of E along the segment pa..pb. */
static void line_min(const reduced *e, const double pa[3], const double pb[3], double p[3])
{
    double d[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    double md[3], ma[3];
    sym_mul(e->m, d, md);
    sym_mul(e->m, pa, ma);
    double den = d[0] * md[0] + d[1] * md[1] + d[2] * md[2];
    double num = -(d[0] * (ma[0] + e->r[0]) + d[1] * (ma[1] + e->r[1]) + d[2] * (ma[2] + e->r[2]));
    double t = 0.5;
    if (den > 1e-300) {
        t = num / den;
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    }
    for (int i = 0; i < 3; i++)
        p[i] = pa[i] + t * d[i];
}

/* Cost of collapsing edge (a,b) and where the vertex goes. INFINITY when not allowed. */
static double edge_cost(const qem *s, uint32_t a, uint32_t b, double p[3])
{
    uint8_t fa = s->vx[a].flag, fb = s->vx[b].flag;
#ifdef HK_QEM_STATS
    ((qem *)s)->n_cost++;
#endif
    if ((fa | fb) & (VF_FROZEN | VF_DEAD))
        return INFINITY;
    if ((fa & VF_LOCKED) && (fb & VF_LOCKED))
        return INFINITY;
    reduced e;
    quad_reduce2(&s->q[a], &s->q[b], &e);
    const double *pa = s->vx[a].pos, *pb = s->vx[b].pos;
    if (fa & VF_LOCKED) {
        memcpy(p, pa, 3 * sizeof(double));
    } else if (fb & VF_LOCKED) {
        memcpy(p, pb, 3 * sizeof(double));
    } else {
        const double *m = e.m;
        double i00 = m[3] * m[5] - m[4] * m[4];
        double i01 = m[2] * m[4] - m[1] * m[5];
        double i02 = m[1] * m[4] - m[2] * m[3];
        double det = m[0] * i00 + m[1] * i01 + m[2] * i02;
        double tr = m[0] + m[3] + m[5];
        int ok = 0;
        if (tr > 0.0 && fabs(det) > 1e-9 * tr * tr * tr) {
            double i11 = m[0] * m[5] - m[2] * m[2];
            double i12 = m[1] * m[2] - m[0] * m[4];
            double i22 = m[0] * m[3] - m[1] * m[1];
            double id = -1.0 / det;
            p[0] = (i00 * e.r[0] + i01 * e.r[1] + i02 * e.r[2]) * id;
            p[1] = (i01 * e.r[0] + i11 * e.r[1] + i12 * e.r[2]) * id;
            p[2] = (i02 * e.r[0] + i12 * e.r[1] + i22 * e.r[2]) * id;
            /* A solution far off the edge means a nearly singular system: distrust it. */
            double mid[3], d2 = 0.0, l2 = 0.0;
            for (int i = 0; i < 3; i++) {
                mid[i] = 0.5 * (pa[i] + pb[i]);
                d2 += (p[i] - mid[i]) * (p[i] - mid[i]);
                l2 += (pb[i] - pa[i]) * (pb[i] - pa[i]);
            }
            ok = d2 <= l2 && isfinite(p[0] + p[1] + p[2]);
        }
        if (!ok)
            line_min(&e, pa, pb, p);
    }
    return reduced_eval(&e, p);
}

/* Optimal attributes at p for quadric q. */
static void quad_attr(const quadric *q, const double p[3], float out[NATTR])
{
    if (q->area <= 0.0)
        return;
    for (int j = 0; j < NATTR; j++) {
        double v = q->c[0 * NATTR + j] * p[0] + q->c[1 * NATTR + j] * p[1] +
                   q->c[2 * NATTR + j] * p[2] + q->bs[j];
        out[j] = (float)(-v / q->area);
    }
}

/* Area-weighted face quadric with linear colour gradients, added to each corner. */
static void add_face_quadric(qem *s, uint32_t t)
{
    const uint32_t *v = s->tx[t].v;
    const double *p0 = s->vx[v[0]].pos, *p1 = s->vx[v[1]].pos,
                 *p2 = s->vx[v[2]].pos;
    double e1[3], e2[3], n[3];
    hkp_v3_sub(e1, p1, p0);
    hkp_v3_sub(e2, p2, p0);
    hkp_v3_cross(n, e1, e2);
    double len2 = hkp_v3_len2(n);
    if (!(len2 > 1e-24))
        return;
    double len = sqrt(len2), area = 0.5 * len;
    for (int i = 0; i < 3; i++)
        n[i] /= len;
    double d0 = -(n[0] * p0[0] + n[1] * p0[1] + n[2] * p0[2]);
    quadric f;
    memset(&f, 0, sizeof(f));
    f.b[0] = n[0] * n[0];
    f.b[1] = n[0] * n[1];
    f.b[2] = n[0] * n[2];
    f.b[3] = n[1] * n[1];
    f.b[4] = n[1] * n[2];
    f.b[5] = n[2] * n[2];
    f.bp[0] = d0 * n[0];
    f.bp[1] = d0 * n[1];
    f.bp[2] = d0 * n[2];
    f.cc = d0 * d0;
    /* g.e1 = ds1, g.e2 = ds2 with g in the plane: g = al e1 + be e2 (Gram system, det = len2). */
    double g11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
    double g12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
    double g22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
    double idet = 1.0 / len2;
    const float *s0 = s->attr + 3 * (size_t)v[0], *s1 = s->attr + 3 * (size_t)v[1],
                *s2 = s->attr + 3 * (size_t)v[2];
    for (int j = 0; j < NATTR; j++) {
        double ds1 = (double)s1[j] - s0[j], ds2 = (double)s2[j] - s0[j];
        double al = (g22 * ds1 - g12 * ds2) * idet;
        double be = (g11 * ds2 - g12 * ds1) * idet;
        double g[3] = {al * e1[0] + be * e2[0], al * e1[1] + be * e2[1], al * e1[2] + be * e2[2]};
        double dj = s0[j] - (g[0] * p0[0] + g[1] * p0[1] + g[2] * p0[2]);
        f.b[0] += g[0] * g[0];
        f.b[1] += g[0] * g[1];
        f.b[2] += g[0] * g[2];
        f.b[3] += g[1] * g[1];
        f.b[4] += g[1] * g[2];
        f.b[5] += g[2] * g[2];
        f.c[0 * NATTR + j] = -g[0];
        f.c[1 * NATTR + j] = -g[1];
        f.c[2 * NATTR + j] = -g[2];
        f.bp[0] += dj * g[0];
        f.bp[1] += dj * g[1];
        f.bp[2] += dj * g[2];
        f.bs[j] = -dj;
        f.cc += dj * dj;
    }
    f.area = 1.0;
    /* Area weights make the error an integral over the surface (the RMS distance), but let
     * collapses among small triangles (face, hands, toes) look cheap; uniform weights stress
     * exactly those. sqrt(area), in units of the mean edge, sits between (see the README). */
    double w = s->o.face_weight == HK_QEM_WEIGHT_AREA      ? area
               : s->o.face_weight == HK_QEM_WEIGHT_UNIFORM ? 1.0
                                                           : sqrt(area);
    double *fx = (double *)&f;
    for (size_t i = 0; i < sizeof(quadric) / sizeof(double); i++)
        fx[i] *= w;
    for (int k = 0; k < 3; k++)
        quad_add(&s->q[v[k]], &f);
}

/* Plane through boundary edge a->b perpendicular to its triangle, weighted by |ab|^2. */
static void add_boundary_plane(qem *s, uint32_t t, uint32_t a, uint32_t b)
{
    const uint32_t *v = s->tx[t].v;
    const double *p0 = s->vx[v[0]].pos, *p1 = s->vx[v[1]].pos,
                 *p2 = s->vx[v[2]].pos;
    const double *pa = s->vx[a].pos, *pb = s->vx[b].pos;
    double e1[3], e2[3], n[3], e[3], m[3];
    hkp_v3_sub(e1, p1, p0);
    hkp_v3_sub(e2, p2, p0);
    hkp_v3_sub(e, pb, pa);
    hkp_v3_cross(n, e1, e2);
    hkp_v3_cross(m, e, n);
    double ml = hkp_v3_len(m);
    if (!(ml > 1e-300))
        return;
    for (int i = 0; i < 3; i++)
        m[i] /= ml;
    double w = s->o.boundary_weight * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    double d = -(m[0] * pa[0] + m[1] * pa[1] + m[2] * pa[2]);
    uint32_t ends[2] = {a, b};
    for (int k = 0; k < 2; k++) {
        quadric *q = &s->q[ends[k]];
        q->b[0] += w * m[0] * m[0];
        q->b[1] += w * m[0] * m[1];
        q->b[2] += w * m[0] * m[2];
        q->b[3] += w * m[1] * m[1];
        q->b[4] += w * m[1] * m[2];
        q->b[5] += w * m[2] * m[2];
        q->bp[0] += w * d * m[0];
        q->bp[1] += w * d * m[1];
        q->bp[2] += w * d * m[2];
        q->cc += w * d * d;
    }
}

/* ---- neighbourhoods ------------------------------------------------------------------------ */
/* Edge costs are always evaluated from the lower vertex so both triangles of an edge and every
 * later re-evaluation give bit-identical values (the segment fallback is not symmetric). */
static inline double edge_cost_sym(const qem *s, uint32_t a, uint32_t b, double p[3])
{
    return s->vx[a].orig < s->vx[b].orig ? edge_cost(s, a, b, p) : edge_cost(s, b, a, p);
}

/* Orders edges by cost, then by the input index of the far end (w, bw are working indices;
 * bw may be NONE). The index is read only on an exact tie. */
static inline int better(const qem *s, double c, uint32_t w, double bc, uint32_t bw)
{
    return c < bc || (c == bc && (bw == NONE || s->vx[w].orig < s->vx[bw].orig));
}

/* Cheapest stored edge of v (its fan holds every edge of v: v->next at the corner, prev->v two
 * corners on). Sets best; returns the cost (INFINITY when none is allowed). */
static double vertex_min(qem *s, uint32_t v)
{
    double bc = INFINITY;
    uint32_t bw = NONE;
    FOR_TRIS(s, v, c)
    {
        const tri *t = &s->tx[c / 3];
        uint32_t k = c % 3, k1 = k == 2 ? 0 : k + 1, k2 = k == 0 ? 2 : k - 1;
        if (better(s, t->cost[k], t->v[k1], bc, bw)) {
            bc = t->cost[k];
            bw = t->v[k1];
        }
        if (better(s, t->cost[k2], t->v[k2], bc, bw)) {
            bc = t->cost[k2];
            bw = t->v[k2];
        }
    }
    s->vx[v].best = bc < INFINITY ? bw : NONE;
    return bc;
}

/* Evaluates every edge of u into the ring (neighbour, cost) and stores the costs in u's fan. */
static int eval_ring(qem *s, uint32_t u)
{
    scratch *sc = &s->ring;
    sc->n = 0;
    uint32_t st = next_stamp(s);
    s->vx[u].mark = st;
    FOR_TRIS(s, u, c)
    {
        const uint32_t *t = s->tx[c / 3].v;
        for (int k = 0; k < 3; k++) {
            uint32_t w = t[k];
            if (s->vx[w].mark == st)
                continue;
            s->vx[w].mark = st;
            s->vx[w].slot = sc->n;
            /* Prefetch the quadrics so the evaluations below overlap their cache misses. */
            const char *qa = (const char *)&s->q[w];
            __builtin_prefetch(qa);
            __builtin_prefetch(qa + 64);
            __builtin_prefetch(qa + 128);
            if (scratch_push(sc, w, 0.0))
                return -1;
        }
    }
    double p[3];
    for (uint32_t i = 0; i < sc->n; i++)
        sc->cost[i] = edge_cost_sym(s, u, sc->v[i], p);
    for (uint32_t c = s->vx[u].first; c != NONE; c = s->tx[c / 3].next[c % 3]) {
        tri *t = &s->tx[c / 3];
        uint32_t k = c % 3, k1 = k == 2 ? 0 : k + 1, k2 = k == 0 ? 2 : k - 1;
        t->cost[k] = sc->cost[s->vx[t->v[k1]].slot];
        t->cost[k2] = sc->cost[s->vx[t->v[k2]].slot];
    }
    return 0;
}

/* Stores cost for edge (x,y) in the triangles on it. */
static void set_edge_cost(qem *s, uint32_t x, uint32_t y, double cost)
{
    FOR_TRIS(s, x, c)
    {
        tri *t = &s->tx[c / 3];
        uint32_t k = c % 3, k1 = k == 2 ? 0 : k + 1, k2 = k == 0 ? 2 : k - 1;
        if (t->v[k1] == y)
            t->cost[k] = cost;
        if (t->v[k2] == y)
            t->cost[k2] = cost;
    }
}

/* Whether triangle (o, a, b), o moving to p, keeps its orientation and does not turn into a
 * sliver (unless it already was one). */
static inline int flip_ok(const double *o, const double *a, const double *b, const double p[3])
{
    double ab[3], ao[3], ap[3], n0[3], n1[3];
    hkp_v3_sub(ab, b, a);
    hkp_v3_sub(ao, o, a);
    hkp_v3_sub(ap, p, a);
    hkp_v3_cross(n0, ab, ao);
    hkp_v3_cross(n1, ab, ap);
    double l0 = hkp_v3_len2(n0);
    double l1 = hkp_v3_len2(n1);
    if (!(l1 > 0.0))
        return 0;
    double dot = hkp_v3_dot(n0, n1);
    /* Squared tests with a 1% margin settle nearly every triangle without a square root or a
     * division; only doubtful ones take the exact test, so no decision changes. */
    if (l0 > 0.0 && !(dot > 0.0 && dot * dot >= 1.01 * QEM_MIN_COS * QEM_MIN_COS * (l0 * l1)) &&
        dot < QEM_MIN_COS * sqrt(l0 * l1))
        return 0;
    /* quality 2*sqrt(3)*|n| / sum of squared edges */
    double ab2 = hkp_v3_len2(ab);
    double e1 = hkp_v3_len2(ap);
    double bp2 = hkp_v3_dist2(p, b);
    double sum1 = ab2 + e1 + bp2;
    if (12.0 * l1 >= 1.01 * QEM_MIN_QUALITY * QEM_MIN_QUALITY * (sum1 * sum1))
        return 1;
    double q1 = 3.4641016151377544 * sqrt(l1) / sum1;
    if (q1 < QEM_MIN_QUALITY) {
        double e0 = hkp_v3_len2(ao);
        double bo2 = hkp_v3_dist2(o, b);
        double q0 = 3.4641016151377544 * sqrt(l0) / (ab2 + e0 + bo2);
        if (q1 < q0)
            return 0;
    }
    return 1;
}

/* The link condition and boundary rules for collapsing (x,y) (when link), and that no other
 * triangle of x or y folds or turns into a sliver when both move to p (when flips): one walk
 * over each fan does both. */
static int collapse_checks(qem *s, uint32_t x, uint32_t y, const double p[3], int link, int flips)
{
    uint32_t s1 = next_stamp(s);
    uint32_t s2 = next_stamp(s);
    uint32_t nx = 0, wings = 0, common = 0, yonly = 0;
    s->vx[x].mark = s1;
    FOR_TRIS(s, x, c)
    {
        const uint32_t *t = s->tx[c / 3].v;
        if (t[0] == y || t[1] == y || t[2] == y) {
            wings++;
        } else if (flips) {
            uint32_t k = c % 3;
            if (!flip_ok(s->vx[x].pos, s->vx[t[k == 2 ? 0 : k + 1]].pos,
                         s->vx[t[k == 0 ? 2 : k - 1]].pos, p))
                return 0;
        }
        for (int k = 0; k < 3; k++)
            if (s->vx[t[k]].mark != s1) {
                s->vx[t[k]].mark = s1;
                nx++;
            }
    }
    FOR_TRIS(s, y, c)
    {
        const uint32_t *t = s->tx[c / 3].v;
        if (flips && t[0] != x && t[1] != x && t[2] != x) {
            uint32_t k = c % 3;
            if (!flip_ok(s->vx[y].pos, s->vx[t[k == 2 ? 0 : k + 1]].pos,
                         s->vx[t[k == 0 ? 2 : k - 1]].pos, p))
                return 0;
        }
        for (int k = 0; k < 3; k++) {
            uint32_t w = t[k];
            if (w == x || w == y)
                continue;
            if (s->vx[w].mark == s1) {
                common++;
                s->vx[w].mark = s2;
            } else if (s->vx[w].mark != s2) {
                s->vx[w].mark = s2;
                yonly++;
            }
        }
    }
    if (!link)
        return 1;
    if (wings == 0 || wings > 2 || common != wings)
        return 0;
    uint32_t ring = (nx - 1) + yonly; /* nx counted y */
    if (wings == 2) {
        if ((s->vx[x].flag & VF_BOUNDARY) && (s->vx[y].flag & VF_BOUNDARY))
            return 0;
        return ring >= 3;
    }
    return ring >= 2;
}

/* Whether (x,y) may collapse now; p receives the position. */
static int collapse_ok(qem *s, uint32_t x, uint32_t y, double p[3], double *cost)
{
    *cost = edge_cost_sym(s, x, y, p);
    if (!(*cost < INFINITY))
        return 0;
    if (s->max_err2 > 0.0) {
        double a = s->q[x].area + s->q[y].area;
        if (a > 0.0 && *cost / a > s->max_err2)
            return 0;
    }
    if (!s->o.preserve_topology && !s->o.check_flips)
        return 1;
    return collapse_checks(s, x, y, p, s->o.preserve_topology, s->o.check_flips);
}

/* Re-keys v from its stored edge costs. */
static void rekey(qem *s, uint32_t v)
{
    heap_set(s, v, vertex_min(s, v));
}

/* Collapses (x,y) into the survivor at p. Returns the survivor. */
static uint32_t collapse(qem *s, uint32_t x, uint32_t y, const double p[3], double cost)
{
    uint32_t u = x, v = y;
    if ((s->vx[y].flag & VF_LOCKED) && !(s->vx[x].flag & VF_LOCKED)) {
        u = y;
        v = x;
    }
    double area = s->q[u].area + s->q[v].area;
    if (area > 0.0 && cost / area > s->worst)
        s->worst = cost / area;
    quad_add(&s->q[u], &s->q[v]);
    double *pu = s->vx[u].pos;
    if (pu[0] != p[0] || pu[1] != p[1] || pu[2] != p[2] || !(s->vx[u].flag & VF_LOCKED)) {
        memcpy(pu, p, 3 * sizeof(double));
        s->vx[u].flag |= VF_MOVED;
    }
    /* The survivor's colour becomes the quadric optimum unless it kept its input position. */
    if (s->vx[u].flag & VF_MOVED)
        quad_attr(&s->q[u], p, s->attr + 3 * (size_t)u);
    s->vx[u].flag |= (uint8_t)(s->vx[v].flag & VF_BOUNDARY);

    uint32_t *tail = NULL;
    FOR_TRIS(s, v, c)
    {
        uint32_t t = c / 3;
        uint32_t *tv = s->tx[t].v;
        if (tv[0] == u || tv[1] == u || tv[2] == u) {
            s->tx[t].dead = 1;
            s->alive_faces--;
            continue; /* the macro unlinks it */
        }
        tv[c % 3] = u;
        tail = &s->tx[(c) / 3].next[(c) % 3];
    }
    if (tail) {
        *tail = s->vx[u].first;
        s->vx[u].first = s->vx[v].first;
    }
    s->vx[v].first = NONE;
    s->vx[v].flag |= VF_DEAD;
    if (s->o.strategy != HK_QEM_PASSES)
        heap_remove(s, v);
    s->collapses++;

    if (s->o.strategy == HK_QEM_PASSES) {
        /* The next pass re-evaluates the edges at u once each, when it lists them: evaluating
         * the ring here would also cost every edge between two survivors twice. */
        s->vx[u].changed = s->pass;
        return u;
    }
    /* Only the edges at the survivor changed. */
    if (eval_ring(s, u))
        return NONE;
    double bc = INFINITY;
    uint32_t bw = NONE;
    for (uint32_t i = 0; i < s->ring.n; i++)
        if (better(s, s->ring.cost[i], s->ring.v[i], bc, bw)) {
            bc = s->ring.cost[i];
            bw = s->ring.v[i];
        }
    s->vx[u].best = bc < INFINITY ? bw : NONE;
    heap_set(s, u, bc);
    for (uint32_t i = 0; i < s->ring.n; i++) {
        uint32_t w = s->ring.v[i];
        if (s->vx[w].flag & (VF_DEAD | VF_FROZEN))
            continue;
        uint32_t bw2 = s->vx[w].best;
        double cw = s->ring.cost[i];
        if (bw2 == u || bw2 == v) {
            /* Its cheapest edge changed. Its other edges cost at least its key, so a new edge no
             * dearer than that is the cheapest; otherwise its fan is read again now, while its
             * triangles are still in cache next to u's (cheaper than a lazy lower-bound key
             * re-read when popped, measured: the fan walk then misses the cache). */
            if (cw <= s->vx[w].key) {
                s->vx[w].best = u;
                heap_set(s, w, cw);
            } else {
                rekey(s, w);
#ifdef HK_QEM_STATS
                s->n_rekey++;
#endif
            }
            continue;
        }
        /* Its other edges are unchanged: the new edge to u can only lower its key. */
        if (bw2 == NONE ? cw < INFINITY : better(s, cw, u, s->vx[w].key, bw2)) {
            s->vx[w].best = u;
            heap_set(s, w, cw);
        }
    }
    return u;
}

/* (x, best[x]) was refused: the edge is not offered again until one of its ends changes. */
static void refuse(qem *s, uint32_t x, uint32_t y)
{
    set_edge_cost(s, x, y, INFINITY);
    rekey(s, x);
    if (s->vx[y].best == x)
        rekey(s, y);
}

/* ---- setup ------------------------------------------------------------------------------------ */
/* Classifies every vertex from its triangle fan: boundary, or frozen when an edge has more than
 * two triangles or inconsistent orientation, or the fan is pinched. */
static int classify(qem *s)
{
    /* Per ring vertex w of v: edges v->w and w->v seen, and the ring vertex after w around v. */
    uint32_t *cnt_f = NULL, *cnt_b = NULL, *succ = NULL;
    uint32_t cap = 0;
    int rc = 0;
    for (uint32_t v = 0; v < s->nv; v++) {
        uint32_t st = next_stamp(s);
        uint32_t nr = 0, ntri = 0;
        FOR_TRIS(s, v, c)
        {
            const uint32_t *t = s->tx[c / 3].v;
            uint32_t k = c % 3;
            uint32_t ws[2] = {t[k == 2 ? 0 : k + 1], t[k == 0 ? 2 : k - 1]};
            if (nr + 2 > cap) {
                uint32_t ncap = cap ? 2 * cap : 64;
                uint32_t *a = realloc(cnt_f, ncap * sizeof(*a));
                if (a)
                    cnt_f = a;
                uint32_t *b = realloc(cnt_b, ncap * sizeof(*b));
                if (b)
                    cnt_b = b;
                uint32_t *n = realloc(succ, ncap * sizeof(*n));
                if (n)
                    succ = n;
                if (!a || !b || !n) {
                    rc = -2;
                    goto done;
                }
                cap = ncap;
            }
            ntri++;
            uint32_t sl[2];
            for (int j = 0; j < 2; j++) {
                uint32_t w = ws[j];
                if (s->vx[w].mark != st) {
                    s->vx[w].mark = st;
                    s->vx[w].slot = nr;
                    cnt_f[nr] = cnt_b[nr] = 0;
                    succ[nr] = NONE;
                    nr++;
                }
                sl[j] = s->vx[w].slot;
            }
            cnt_f[sl[0]]++;
            cnt_b[sl[1]]++;
            succ[sl[0]] = sl[1];
        }
        if (ntri == 0)
            continue;
        uint32_t nbound = 0, start = 0;
        int frozen = 0;
        for (uint32_t i = 0; i < nr; i++) {
            uint32_t tot = cnt_f[i] + cnt_b[i];
            if (tot == 1) {
                nbound++;
                if (cnt_f[i])
                    start = i; /* the fan starts at edge v->w */
            } else if (!(cnt_f[i] == 1 && cnt_b[i] == 1)) {
                frozen = 1;
            }
        }
        if (nbound > 2)
            frozen = 1;
        if (!frozen) {
            /* Every triangle is (v, w, succ[w]) for one ring vertex w: a single fan reaches all
             * of them from the start (a cycle when v is interior). */
            uint32_t steps = 0;
            for (uint32_t w = start; w != NONE && steps <= ntri;) {
                steps++;
                w = cnt_f[w] ? succ[w] : NONE;
                if (w == start)
                    break;
                if (w != NONE && !cnt_f[w])
                    break; /* the far end of an open fan */
            }
            if (steps != ntri)
                frozen = 1;
        }
        if (nbound)
            s->vx[v].flag |= VF_BOUNDARY;
        if (frozen)
            s->vx[v].flag |= VF_FROZEN;
        if (nbound && s->o.lock_boundary)
            s->vx[v].flag |= VF_LOCKED;
    }
done:
    free(cnt_f);
    free(cnt_b);
    free(succ);
    return rc;
}

static void qem_free(qem *s)
{
    free(s->vx_mem);
    free(s->tx_mem);
    free(s->attr);
    free(s->q_mem);
    free(s->heap_mem);
    free(s->hpos);
    free(s->o2n);
    free(s->ring.v);
    free(s->ring.cost);
}

/* ---- batched passes ------------------------------------------------------------------------- */
/* One pass: every edge is listed once, in memory order, from its owner triangle (interior edges
 * from the triangle where they run from the lower to the higher input index, boundary edges
 * from their only triangle), which alone stores its cost; an edge with an end moved by the last
 * pass (or every edge, in the first) is evaluated there. Edges with a finite cost are sorted by
 * cost (float, ties in list order) and applied in that order with the full collapse checks, each
 * vertex changing at most once per pass: a listed edge whose end already changed in this pass
 * has a stale cost and waits for the next one. Like meshoptimizer, a pass takes edges up to 1.5x
 * the cost of the one that would reach the target; the rest wait. */
typedef struct pass_buf {
    uint32_t *ea, *eb, *bits; /* candidate edges and their cost as float bits */
    uint32_t *et;             /* a triangle on the edge */
    uint64_t *key, *key2;     /* cost bits << 32 | candidate index */
    uint32_t *lock;           /* pass number in which the vertex was last claimed */
    uint32_t cap;
} pass_buf;

static void pass_buf_free(pass_buf *b)
{
    free(b->ea);
    free(b->et);
    free(b->eb);
    free(b->bits);
    free(b->key);
    free(b->key2);
    free(b->lock);
}

static inline uint32_t cost_bits(double c)
{
    float f = (float)c;
    uint32_t u;
    memcpy(&u, &f, sizeof(u));
    return u;
}

/* Whether a->b (in a live triangle of a) has no twin b->a, i.e. is a boundary edge. */
static int is_boundary_edge(qem *s, uint32_t a, uint32_t b)
{
    for (uint32_t c = s->vx[a].first; c != NONE; c = s->tx[c / 3].next[c % 3]) {
        const tri *t = &s->tx[c / 3];
        if (t->dead)
            continue;
        uint32_t k = c % 3, k2 = k == 0 ? 2 : k - 1;
        if (t->v[k2] == b)
            return 0;
    }
    return 1;
}

/* Stable LSD radix sort of n keys on bits 32..63 (11-bit digits). */
static void radix_sort_hi(uint64_t *key, uint64_t *tmp, uint32_t n)
{
    uint32_t cnt[2048];
    for (int pass = 0; pass < 3; pass++) {
        int sh = 32 + 11 * pass;
        memset(cnt, 0, sizeof(cnt));
        for (uint32_t i = 0; i < n; i++)
            cnt[(key[i] >> sh) & 2047u]++;
        uint32_t sum = 0;
        for (uint32_t d = 0; d < 2048; d++) {
            uint32_t c = cnt[d];
            cnt[d] = sum;
            sum += c;
        }
        for (uint32_t i = 0; i < n; i++)
            tmp[cnt[(key[i] >> sh) & 2047u]++] = key[i];
        memcpy(key, tmp, n * sizeof(*key));
    }
}

/* Drops dead triangles (keeping the order) and rebuilds the corner lists, so later passes walk
 * and cache only live triangles. */
static void compact_tris(qem *s)
{
    uint32_t j = 0;
    for (uint32_t t = 0; t < s->nt; t++)
        if (!s->tx[t].dead)
            s->tx[j++] = s->tx[t];
    s->nt = j;
    /* A vertex's list restarts when it is first met (a stamp, not a pass over every vertex:
     * most are dead by now, and a dead one's empty list is never walked). */
    uint32_t st = next_stamp(s);
    for (uint32_t c = 3 * j; c-- > 0;) {
        tri *t = &s->tx[c / 3];
        vert *v = &s->vx[t->v[c % 3]];
        t->next[c % 3] = v->mark == st ? v->first : NONE;
        v->mark = st;
        v->first = c;
    }
}

static int run_passes(qem *s, uint32_t target)
{
    pass_buf b;
    memset(&b, 0, sizeof(b));
    size_t cap = 3 * (size_t)(s->nt ? s->nt : 1);
    b.ea = malloc(cap * sizeof(uint32_t));
    b.eb = malloc(cap * sizeof(uint32_t));
    b.et = malloc(cap * sizeof(uint32_t));
    b.bits = malloc(cap * sizeof(uint32_t));
    b.key = malloc(cap * sizeof(uint64_t));
    b.key2 = malloc(cap * sizeof(uint64_t));
    b.lock = calloc(s->nv ? s->nv : 1, sizeof(uint32_t));
    if (!b.ea || !b.eb || !b.et || !b.bits || !b.key || !b.key2 || !b.lock) {
        pass_buf_free(&b);
        return -2;
    }
    uint32_t hist[4096];
    int unlimited = 0;
    for (uint32_t pass = 1; s->alive_faces > target; pass++) {
        if (hkp_cancel_now(s->o.cancel)) {
            pass_buf_free(&b);
            return HK_CORE_CANCELLED;
        }
        QSTAT_T(tp0);
        s->pass = pass;
        uint32_t n = 0;
        for (uint32_t t = 0; t < s->nt; t++) {
            tri *tr = &s->tx[t];
            if (tr->dead)
                continue;
            if (t + 8 < s->nt) {
                /* The evaluations below are bound by the quadric and position misses. */
                const tri *ta = &s->tx[t + 8];
                for (int k = 0; k < 3; k++) {
                    const char *qa = (const char *)&s->q[ta->v[k]];
                    __builtin_prefetch(&s->vx[ta->v[k]]);
                    __builtin_prefetch(qa);
                    __builtin_prefetch(qa + 64);
                    __builtin_prefetch(qa + 128);
                }
            }
            for (uint32_t k = 0; k < 3; k++) {
                uint32_t a = tr->v[k], bb = tr->v[k == 2 ? 0 : k + 1];
                if (s->vx[a].orig > s->vx[bb].orig &&
                    (!(s->vx[a].flag & s->vx[bb].flag & VF_BOUNDARY) ||
                     !is_boundary_edge(s, a, bb)))
                    continue;
                if (s->vx[a].changed == pass - 1 || s->vx[bb].changed == pass - 1) {
                    double p[3];
                    tr->cost[k] = edge_cost_sym(s, a, bb, p);
                }
                if (!(tr->cost[k] < INFINITY))
                    continue;
                b.ea[n] = a;
                b.eb[n] = bb;
                b.et[n] = t;
                b.bits[n] = cost_bits(tr->cost[k]);
                n++;
            }
        }
        if (n == 0)
            break;
        /* The cost that would reach the target if every collapse removed two triangles, from a
         * histogram of the top 12 float bits (a bin spans 1/8 of a binade). */
        uint32_t goal = (s->alive_faces - target + 1) / 2;
        uint32_t limit = UINT32_MAX;
        if (!unlimited && goal < n) {
            memset(hist, 0, sizeof(hist));
            for (uint32_t i = 0; i < n; i++)
                hist[b.bits[i] >> 20]++;
            uint32_t sum = 0, bin = 0;
            while (bin < 4095 && sum + hist[bin] <= goal)
                sum += hist[bin++];
            uint32_t top = (bin + 1) << 20; /* upper edge of the bin */
            float f;
            memcpy(&f, &top, sizeof(f));
            f *= 1.5f;
            if (f < FLT_MAX)
                memcpy(&limit, &f, sizeof(limit));
        }
        uint32_t m = 0;
        for (uint32_t i = 0; i < n; i++)
            if (b.bits[i] <= limit)
                b.key[m++] = (uint64_t)b.bits[i] << 32 | i;
        QSTAT_T(tp1);
        radix_sort_hi(b.key, b.key2, m);
        /* Claim both ends in cost order: the cheapest edge at a vertex wins it for this pass. */
        uint32_t ns = 0;
        for (uint32_t j = 0; j < m; j++) {
            uint32_t i = (uint32_t)b.key[j];
            uint32_t x = b.ea[i], y = b.eb[i];
            if (b.lock[x] == pass || b.lock[y] == pass)
                continue;
            b.lock[x] = b.lock[y] = pass;
            b.key[ns++] = b.key[j];
        }
        /* The chosen collapses share no vertex, so their order changes no cost: apply them in
         * memory order (neighbouring fans and quadrics stay in cache), unless this pass may
         * reach the target, where the cheapest must go first. */
        int in_cost_order = 2 * (uint64_t)ns >= s->alive_faces - target;
        if (!in_cost_order) {
            for (uint32_t j = 0; j < ns; j++)
                b.key[j] = b.key[j] << 32 | b.key[j] >> 32; /* index above cost */
            radix_sort_hi(b.key, b.key2, ns);
            for (uint32_t j = 0; j < ns; j++)
                b.key[j] = b.key[j] << 32 | b.key[j] >> 32;
        }
        QSTAT_T(tp2);
        uint32_t done = 0;
        for (uint32_t j = 0; j < ns && s->alive_faces > target; j++) {
            if (j + 6 < ns) {
                /* The fan walks are pointer chases; start the next collapses' first misses. */
                uint32_t i6 = (uint32_t)b.key[j + 6];
                __builtin_prefetch(&s->tx[b.et[i6]]);
                __builtin_prefetch(&s->vx[b.ea[i6]]);
                __builtin_prefetch(&s->vx[b.eb[i6]]);
                for (int h = 0; h < 2; h++) {
                    const char *qa = (const char *)&s->q[h ? b.eb[i6] : b.ea[i6]];
                    __builtin_prefetch(qa);
                    __builtin_prefetch(qa + 64);
                    __builtin_prefetch(qa + 128);
                }
            }
            uint32_t i = (uint32_t)b.key[j];
            uint32_t x = b.ea[i], y = b.eb[i];
            double p[3], cost;
            if (!collapse_ok(s, x, y, p, &cost)) {
#ifdef HK_QEM_STATS
                s->n_reject++;
#endif
                set_edge_cost(s, x, y, INFINITY);
                continue;
            }
            if (collapse(s, x, y, p, cost) == NONE) {
                pass_buf_free(&b);
                return -2;
            }
            done++;
        }
#ifdef HK_QEM_STATS
        s->n_pop++;
        fprintf(stderr, "qem pass %u: %u edges, %u sorted, %u collapses, %u faces; list %.3f sort "
                "%.3f apply %.3f s\n", pass, n, m, done, s->alive_faces, tp1 - tp0, tp2 - tp1,
                qstat_now() - tp2);
#endif
        if (done == 0) {
            if (limit == UINT32_MAX)
                break;
            unlimited = 1; /* everything cheap was refused: offer the rest */
        }
        if (s->alive_faces > target)
            compact_tris(s);
    }
    pass_buf_free(&b);
    return 0;
}

/* ---- spatial order ------------------------------------------------------------------------- */
/* The collapses run in cost order, i.e. all over the mesh; numbering vertices along a Z-order
 * curve and triangles by their first vertex puts a vertex's fan, its neighbours and their
 * quadrics on nearby cache lines and pages. */
static uint64_t spread3(uint32_t x)
{
    uint64_t v = x & 0x1fffffu;
    v = (v | v << 32) & 0x1f00000000ffffull;
    v = (v | v << 16) & 0x1f0000ff0000ffull;
    v = (v | v << 8) & 0x100f00f00f00f00full;
    v = (v | v << 4) & 0x10c30c30c30c30c3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
}

/* n2o[new] = input index, in Morton order of positions quantised to 1024 cells per axis (finer
 * than a scan's vertex spacing, and two radix passes); equal codes keep input order (stable LSD
 * radix sort), so the order is a function of the input alone. */
static int morton_order(const double *pos, uint32_t nv, const double lo[3], const double hi[3],
                        uint32_t *n2o)
{
    uint64_t *code = malloc((nv ? nv : 1) * sizeof(uint64_t));
    uint64_t *code2 = malloc((nv ? nv : 1) * sizeof(uint64_t));
    uint32_t *tmp = malloc((nv ? nv : 1) * sizeof(uint32_t));
    uint32_t *cnt = malloc(32768 * sizeof(uint32_t));
    if (!code || !code2 || !tmp || !cnt) {
        free(code);
        free(code2);
        free(tmp);
        free(cnt);
        return -1;
    }
    double sc[3];
    for (int k = 0; k < 3; k++)
        sc[k] = hi[k] > lo[k] ? 1023.0 / (hi[k] - lo[k]) : 0.0;
    for (uint32_t i = 0; i < nv; i++) {
        uint32_t qv[3];
        for (int k = 0; k < 3; k++) {
            double x = (pos[3 * (size_t)i + k] - lo[k]) * sc[k];
            x = x < 0.0 ? 0.0 : (x > 1023.0 ? 1023.0 : x);
            qv[k] = (uint32_t)x;
        }
        code[i] = spread3(qv[0]) | spread3(qv[1]) << 1 | spread3(qv[2]) << 2;
        n2o[i] = i;
    }
    for (int pass = 0; pass < 2; pass++) {
        int sh = 15 * pass;
        memset(cnt, 0, 32768 * sizeof(uint32_t));
        for (uint32_t i = 0; i < nv; i++)
            cnt[(code[i] >> sh) & 0x7fffu]++;
        uint32_t sum = 0;
        for (uint32_t d = 0; d < 32768; d++) {
            uint32_t c = cnt[d];
            cnt[d] = sum;
            sum += c;
        }
        for (uint32_t i = 0; i < nv; i++) {
            uint32_t d = (uint32_t)((code[i] >> sh) & 0x7fffu);
            uint32_t j = cnt[d]++;
            code2[j] = code[i];
            tmp[j] = n2o[i];
        }
        uint64_t *sw = code;
        code = code2;
        code2 = sw;
        memcpy(n2o, tmp, nv * sizeof(uint32_t));
    }
    free(code);
    free(code2);
    free(tmp);
    free(cnt);
    return 0;
}

hk_status hkp_simplify_check_room(const hk_mesh *in, const hk_mesh *out, hkp_diag *diag)
{
    int colors = (in->flags & HK_MESH_COLORS) && in->colors;
    if (out->vertex_count >= in->vertex_count && out->triangle_count >= in->triangle_count &&
        (!colors || out->colors))
        return HK_OK;
    return hkp_fail(diag, HK_ERR_INPUT,
                    "the output mesh has room for %u vertices and %u triangles%s; the input has "
                    "%u and %u%s",
                    out->vertex_count, out->triangle_count, out->colors ? " with colours" : "",
                    in->vertex_count, in->triangle_count, colors ? " with colours" : "");
}

hk_status hkp_qem_simplify(const hk_mesh *in, const hkp_qem_opts *opts, hk_mesh *out,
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
    if (!opts || !(opts->color_weight >= 0.0) || !(opts->boundary_weight >= 0.0) ||
        !(opts->ratio >= 0.0 && opts->ratio <= 1.0) || !(opts->max_error >= 0.0) ||
        (opts->strategy != HK_QEM_GREEDY && opts->strategy != HK_QEM_PASSES) ||
        (opts->face_weight != HK_QEM_WEIGHT_AREA && opts->face_weight != HK_QEM_WEIGHT_SQRT_AREA &&
         opts->face_weight != HK_QEM_WEIGHT_UNIFORM)) {
        hkp_errf(diag, "invalid options (weights and max_error must be "
                               ">= 0, ratio in [0,1], strategy greedy or passes, face weight "
                               "area, sqrt_area or uniform)");
        return HK_ERR_INPUT;
    }
    if (vertex_count > 0 && !positions) {
        hkp_errf(diag, "mesh has %u vertices but no positions", vertex_count);
        return HK_ERR_INPUT;
    }
    if ((size_t)triangle_count * 3 >= (size_t)UINT32_MAX) {
        hkp_errf(diag, "too many triangles (%u)", triangle_count);
        return HK_ERR_INPUT;
    }
    for (uint32_t t = 0; t < triangle_count; t++)
        for (int k = 0; k < 3; k++)
            if (triangles[3 * (size_t)t + k] >= vertex_count) {
                hkp_errf(diag, "triangle %u corner %d references vertex %u, expected an "
                         "index below the vertex count %u",
                         t, k, triangles[3 * (size_t)t + k], vertex_count);
                return HK_ERR_INPUT;
            }
    for (size_t i = 0; i < 3 * (size_t)vertex_count; i++)
        if (!isfinite(positions[i])) {
            hkp_errf(diag, "vertex %zu has a non-finite coordinate", i / 3);
            return HK_ERR_INPUT;
        }

    QSTAT_T(t_start);
    qem s;
    memset(&s, 0, sizeof(s));
    s.o = *opts;
    s.nv = vertex_count;
    s.nt = triangle_count;
    size_t nv = vertex_count, nt = triangle_count;
    s.vx = line_calloc(nv ? nv : 1, sizeof(vert), &s.vx_mem);
    s.tx = line_calloc(nt ? nt : 1, sizeof(tri), &s.tx_mem);
    s.attr = calloc(nv ? nv * 3 : 1, sizeof(float));
    s.q = line_calloc(nv ? nv : 1, sizeof(quadric), &s.q_mem);
    /* C11 aligned_alloc wants a size that is a multiple of the alignment. */
    s.heap_mem = aligned_alloc(64, (((nv ? nv : 1) + 4) * sizeof(uint64_t) + 63) / 64 * 64);
    s.heap = s.heap_mem ? s.heap_mem + 3 : NULL;
    s.hpos = malloc((nv ? nv : 1) * sizeof(uint32_t));
    s.o2n = malloc((nv ? nv : 1) * sizeof(uint32_t));
    /* Triangle numbering: to2n[input] = working index; tn2o the inverse. */
    uint32_t *to2n = malloc((nt ? nt : 1) * sizeof(uint32_t));
    uint32_t *tn2o = malloc(((nt > nv ? nt : nv) + 1) * sizeof(uint32_t));
    if (!s.vx || !s.tx || !s.attr || !s.q || !s.heap || !s.hpos || !s.o2n || !to2n || !tn2o) {
        free(to2n);
        free(tn2o);
        qem_free(&s);
        hkp_errf(diag, "out of memory for %u vertices", vertex_count);
        return HK_ERR_NOMEM;
    }

    /* Normalise: centre of the bounding box, unit = mean edge length. */
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < nv; i++)
        for (int k = 0; k < 3; k++) {
            double x = positions[3 * i + k];
            lo[k] = x < lo[k] ? x : lo[k];
            hi[k] = x > hi[k] ? x : hi[k];
        }
    for (int k = 0; k < 3; k++)
        s.center[k] = nv ? 0.5 * (lo[k] + hi[k]) : 0.0;

    /* Working numbering: vertices in Z-order, triangles by their lowest working vertex (input
     * order within), corners unchanged. tn2o doubles as the vertex order here. */
    if (morton_order(positions, s.nv, lo, hi, tn2o)) {
        free(to2n);
        free(tn2o);
        qem_free(&s);
        hkp_errf(diag, "out of memory");
        return HK_ERR_NOMEM;
    }
    /* Unit: the mean edge length (from the input alone). */
    double esum = 0.0;
    size_t ecount = 0;
    s.alive_faces = 0;
    for (size_t t = 0; t < nt; t++) {
        const uint32_t *v = triangles + 3 * t;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
            continue;
        s.alive_faces++;
        for (int k = 0; k < 3; k++) {
            const double *a = positions + 3 * (size_t)v[k], *b = positions + 3 * (size_t)v[(k + 1) % 3];
            double d2 = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                        (a[2] - b[2]) * (a[2] - b[2]);
            esum += sqrt(d2);
            ecount++;
        }
    }
    s.scale = ecount && esum > 0.0 ? esum / (double)ecount : 1.0;
    double inv = 1.0 / s.scale;
    /* A zero weight would lose the colours entirely; a tiny one keeps them solvable. */
    s.weight = opts->color_weight > 1e-6 ? opts->color_weight : 1e-6;
    s.max_err2 = opts->max_error > 0.0 ? (opts->max_error * inv) * (opts->max_error * inv) : 0.0;
    /* Every per-vertex field in one sweep (the records are a cache line each). */
    for (uint32_t i = 0; i < s.nv; i++) {
        vert *w = &s.vx[i];
        size_t o = tn2o[i];
        w->orig = (uint32_t)o;
        s.o2n[o] = i;
        for (int k = 0; k < 3; k++)
            w->pos[k] = (positions[3 * o + k] - s.center[k]) * inv;
        if (colors)
            for (int k = 0; k < 3; k++)
                s.attr[3 * (size_t)i + k] = (float)(colors[3 * o + k] / 255.0 * s.weight);
        w->first = NONE;
        w->best = NONE;
        w->key = INFINITY;
    }
    memset(s.hpos, 0xff, (nv ? nv : 1) * sizeof(uint32_t)); /* NONE */
    memset(tn2o, 0, (nv + 1) * sizeof(uint32_t));
    for (size_t t = 0; t < nt; t++) {
        const uint32_t *tv = triangles + 3 * t;
        uint32_t a = s.o2n[tv[0]], b = s.o2n[tv[1]], c = s.o2n[tv[2]];
        uint32_t m = a < b ? a : b;
        m = m < c ? m : c;
        to2n[t] = m; /* the bucket, for now */
        tn2o[m + 1]++;
    }
    for (size_t i = 0; i < nv; i++)
        tn2o[i + 1] += tn2o[i];
    for (size_t t = 0; t < nt; t++)
        to2n[t] = tn2o[to2n[t]]++;
    for (size_t t = 0; t < nt; t++) {
        const uint32_t *v = triangles + 3 * t;
        tri *w = &s.tx[to2n[t]];
        for (int k = 0; k < 3; k++) {
            w->v[k] = s.o2n[v[k]];
            w->cost[k] = INFINITY;
        }
        w->src = (uint32_t)t;
        w->dead = v[0] == v[1] || v[1] == v[2] || v[0] == v[2];
    }
    free(tn2o);

    /* Corner lists in ascending corner order. */
    for (size_t c = 3 * nt; c-- > 0;) {
        if (s.tx[c / 3].dead) {
            s.tx[(c) / 3].next[(c) % 3] = NONE;
            continue;
        }
        uint32_t v = s.tx[c / 3].v[c % 3];
        s.tx[(c) / 3].next[(c) % 3] = s.vx[v].first;
        s.vx[v].first = (uint32_t)c;
    }
    QSTAT_T(t_lists);
    int rc = classify(&s);
    QSTAT_T(t_class);
    if (rc) {
        free(to2n);
        qem_free(&s);
        hkp_errf(diag, "out of memory");
        return hkp_status_of(rc, HK_ERR_INPUT);
    }
    /* Quadrics are sums: add them in input triangle order so every bit matches the input
     * numbering's. */
    int passes = opts->strategy == HK_QEM_PASSES;
    /* passes need no bit-equality with the input numbering: sum in working (memory) order. */
#define TRI_ORDER(i) (passes ? (uint32_t)(i) : to2n[i])
    uint32_t *bedges = NULL, nbe = 0, cbe = 0; /* boundary edges (t, a, b) */
    for (size_t ti = 0; ti < nt; ti++) {
        if (ti + 8 < nt) {
            /* Scattering into three quadrics per face is bound by their misses. */
            const tri *ta = &s.tx[TRI_ORDER(ti + 8)];
            for (int k = 0; k < 3; k++) {
                const char *qa = (const char *)&s.q[ta->v[k]];
                __builtin_prefetch(&s.vx[ta->v[k]]);
                __builtin_prefetch(qa, 1);
                __builtin_prefetch(qa + 64, 1);
                __builtin_prefetch(qa + 128, 1);
            }
        }
        uint32_t t = TRI_ORDER(ti);
        if (s.tx[t].dead)
            continue;
        add_face_quadric(&s, t);
        if (!(opts->boundary_weight > 0.0))
            continue;
        /* A directed edge a->b is on the boundary when no triangle of b runs b->a. Its plane
         * is added after every face quadric (the order of the sums is part of the result). */
        const uint32_t *v = s.tx[t].v;
        for (uint32_t k = 0; k < 3; k++) {
            uint32_t a = v[k], b = v[k == 2 ? 0 : k + 1];
            if (!(s.vx[a].flag & VF_BOUNDARY) || !(s.vx[b].flag & VF_BOUNDARY))
                continue;
            int twin = 0;
            for (uint32_t c = s.vx[b].first; c != NONE && !twin; c = s.tx[c / 3].next[c % 3]) {
                const uint32_t *u = s.tx[c / 3].v;
                if (u[(c % 3 + 1) % 3] == a)
                    twin = 1;
            }
            if (twin)
                continue;
            if (nbe == cbe) {
                uint32_t ncap = cbe ? 2 * cbe : 1024;
                uint32_t *nb = realloc(bedges, 3 * (size_t)ncap * sizeof(uint32_t));
                if (!nb) {
                    free(bedges);
                    free(to2n);
                    qem_free(&s);
                    hkp_errf(diag, "out of memory");
                    return HK_ERR_NOMEM;
                }
                bedges = nb;
                cbe = ncap;
            }
            bedges[3 * (size_t)nbe] = t;
            bedges[3 * (size_t)nbe + 1] = a;
            bedges[3 * (size_t)nbe + 2] = b;
            nbe++;
        }
    }
    for (uint32_t i = 0; i < nbe; i++)
        add_boundary_plane(&s, bedges[3 * (size_t)i], bedges[3 * (size_t)i + 1],
                           bedges[3 * (size_t)i + 2]);
    free(bedges);

    QSTAT_T(t_quad);
    /* Initial costs: every edge once, from its lower working vertex, whose fan holds both
     * triangles of the edge; by the time v is reached all its edges are stored, so its key
     * follows. */
#undef TRI_ORDER
    double *key = malloc((nv ? nv : 1) * sizeof(double));
    if (!key) {
        free(to2n);
        qem_free(&s);
        hkp_errf(diag, "out of memory");
        return HK_ERR_NOMEM;
    }
    for (uint32_t v = 0; v < s.nv && !passes; v++) {
        uint32_t st = next_stamp(&s);
        s.vx[v].mark = st;
        s.ring.n = 0;
        double p[3];
        for (uint32_t c = s.vx[v].first; c != NONE; c = s.tx[c / 3].next[c % 3]) {
            tri *t = &s.tx[c / 3];
            uint32_t k = c % 3, k1 = k == 2 ? 0 : k + 1, k2 = k == 0 ? 2 : k - 1;
            uint32_t ends[2] = {t->v[k1], t->v[k2]};
            uint32_t slots[2] = {k, k2};
            for (int j = 0; j < 2; j++) {
                uint32_t w = ends[j];
                if (w < v)
                    continue;
                if (s.vx[w].mark != st) {
                    s.vx[w].mark = st;
                    s.vx[w].slot = s.ring.n;
                    if (scratch_push(&s.ring, w, edge_cost_sym(&s, v, w, p))) {
                        free(key);
                        free(to2n);
                        qem_free(&s);
                        hkp_errf(diag, "out of memory");
                        return HK_ERR_NOMEM;
                    }
                }
                t->cost[slots[j]] = s.ring.cost[s.vx[w].slot];
            }
        }
        key[v] = vertex_min(&s, v);
    }
    s.hn = 0;
    for (uint32_t v = 0; v < s.nv && !passes; v++)
        if (key[v] < INFINITY) {
            s.vx[v].key = key[v];
            s.heap[s.hn] = heap_pack(key[v], s.vx[v].orig);
            s.hpos[s.vx[v].orig] = s.hn++;
        }
    free(key);
    if (s.hn > 1)
        for (uint32_t i = (s.hn - 2) / 4 + 1; i-- > 0;)
            heap_down(&s, i);

    QSTAT_T(t_keys);
    uint32_t target = opts->target_faces;
    if (opts->ratio > 0.0)
        target = (uint32_t)floor(opts->ratio * (double)s.alive_faces + 0.5);

    if (passes)
        rc = run_passes(&s, target);
    uint32_t polls = 0;
    while (!passes && s.alive_faces > target && s.hn > 0) {
        if ((++polls & 4095) == 0 && hkp_cancel_now(opts->cancel)) {
            rc = HK_CORE_CANCELLED;
            break;
        }
        uint32_t x = s.o2n[(uint32_t)s.heap[0]];
#ifdef HK_QEM_STATS
        s.n_pop++;
#endif
        uint32_t y = s.vx[x].best;
        double p[3], cost;
        if (y == NONE) { /* cannot happen with exact keys; kept as a guard */
            heap_remove(&s, x);
            continue;
        }
        if (!collapse_ok(&s, x, y, p, &cost)) {
#ifdef HK_QEM_STATS
            s.n_reject++;
#endif
            refuse(&s, x, y);
            continue;
        }
        if (collapse(&s, x, y, p, cost) == NONE) {
            rc = -2;
            break;
        }
    }
    QSTAT_T(t_loop);
    if (rc) {
        free(to2n);
        qem_free(&s);
        hkp_errf(diag, rc == HK_CORE_CANCELLED ? "cancelled" : "out of memory");
        return hkp_status_of(rc, HK_ERR_INPUT);
    }

    /* Compact: live vertices in input order, live triangles in input order. */
    uint32_t *remap = malloc((nv ? nv : 1) * sizeof(uint32_t));
    if (!remap) {
        free(to2n);
        qem_free(&s);
        hkp_errf(diag, "out of memory");
        return HK_ERR_NOMEM;
    }
    for (size_t i = 0; i < nv; i++)
        remap[i] = NONE;
    if (passes) {
        /* The passes compacted the triangles: find each input triangle's working slot again. */
        for (size_t t = 0; t < nt; t++)
            to2n[t] = NONE;
        for (uint32_t t = 0; t < s.nt; t++)
            if (!s.tx[t].dead)
                to2n[s.tx[t].src] = t;
    }
    uint32_t nfo = 0;
    for (size_t t = 0; t < s.nt; t++)
        if (!s.tx[t].dead) {
            nfo++;
            for (int k = 0; k < 3; k++)
                remap[s.vx[s.tx[t].v[k]].orig] = 0;
        }
    uint32_t nvo = 0;
    for (size_t i = 0; i < nv; i++)
        if (remap[i] == 0)
            remap[i] = nvo++;
    for (size_t i = 0; i < nv; i++) {
        uint32_t o = remap[i];
        if (o == NONE)
            continue;
        const vert *vi = &s.vx[s.o2n[i]];
        const float *ai = s.attr + 3 * (size_t)s.o2n[i];
        if (source_vertex)
            source_vertex[o] = (uint32_t)i;
        int moved = (vi->flag & VF_MOVED) != 0;
        for (int k = 0; k < 3; k++)
            out->positions[3 * (size_t)o + k] =
                moved ? vi->pos[k] * s.scale + s.center[k] : positions[3 * i + k];
        if (colors)
            for (int k = 0; k < 3; k++) {
                if (!moved) {
                    out->colors[3 * (size_t)o + k] = colors[3 * i + k];
                    continue;
                }
                double c = ai[k] / s.weight * 255.0;
                c = c < 0.0 ? 0.0 : (c > 255.0 ? 255.0 : c);
                out->colors[3 * (size_t)o + k] = (uint8_t)(c + 0.5);
            }
    }
    uint32_t j = 0;
    for (size_t ti = 0; ti < nt; ti++) {
        if (to2n[ti] == NONE)
            continue;
        const tri *t = &s.tx[to2n[ti]];
        if (!t->dead) {
            for (int k = 0; k < 3; k++)
                out->triangles[3 * (size_t)j + k] = remap[s.vx[t->v[k]].orig];
            j++;
        }
    }
#ifdef HK_QEM_STATS
    fprintf(stderr, "qem: pops %llu rekeys %llu rejects %llu costs %llu collapses %u\n",
            (unsigned long long)s.n_pop, (unsigned long long)s.n_rekey,
            (unsigned long long)s.n_reject, (unsigned long long)s.n_cost, s.collapses);
    fprintf(stderr, "qem: time init %.3f classify %.3f quadrics %.3f keys %.3f loop %.3f out %.3f\n",
            t_lists - t_start, t_class - t_lists, t_quad - t_class, t_keys - t_quad,
            t_loop - t_keys, qstat_now() - t_loop);
#endif
    out->vertex_count = nvo;
    out->triangle_count = nfo;
    stats->max_error = sqrt(s.worst) * s.scale;
    stats->collapses = s.collapses;
    free(remap);
    free(to2n);
    qem_free(&s);
    return HK_OK;
}
