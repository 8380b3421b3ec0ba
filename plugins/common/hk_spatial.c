#include "hk_spatial.h"

#include "hk_geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Both structures share one median-split tree over item centroids; a node's box bounds its
 * items completely (points: the points, triangles: all three corners). */
typedef struct hkp_sp_node {
    double lo[3], hi[3];
    uint32_t begin, end;  /* items [begin, end) in tree order */
    uint32_t left, right; /* children, HK_SPATIAL_NONE for a leaf */
} hkp_sp_node;

typedef struct hkp_sp_tree {
    hkp_sp_node *nodes;
    uint32_t node_count;
    uint32_t *ids; /* tree order -> caller's index */
} hkp_sp_tree;

struct hkp_point_index {
    hkp_sp_tree tree;
    uint32_t count;
    double *pts; /* 3 per point, tree order */
};

struct hkp_tri_index {
    hkp_sp_tree tree;
    uint32_t count;
    double *corners; /* 9 per triangle, tree order */
};

#define HK_SP_LEAF 8
#define HK_SP_STACK 128

/* The build permutes (centroid, id) records, not ids: the splits then read memory in order
 * instead of chasing ids into the caller's centroids (perf: the triangle tree of a 210k-vertex
 * scan took 0.155 s, a third of weights.heat's visibility pass, mostly in cache misses). The
 * comparisons and swaps are the ones the id version made, so the tree is the same. */
typedef struct hkp_sp_rec {
    double c[3];
    uint32_t id;
} hkp_sp_rec;

typedef struct hkp_sp_build {
    hkp_sp_rec *rec;  /* tree order */
    const double *lo; /* item boxes, caller order (== centroids for points) */
    const double *hi;
    hkp_sp_node *nodes;
    uint32_t node_count;
} hkp_sp_build;

static inline int hkp_sp_less(const hkp_sp_rec *x, const hkp_sp_rec *y, int axis)
{
    return x->c[axis] < y->c[axis] || (x->c[axis] == y->c[axis] && x->id < y->id);
}

/* Quickselect: afterwards rec[k] is the k-th item along axis, smaller ones before it. */
static void hkp_sp_select(hkp_sp_build *b, uint32_t lo, uint32_t hi, uint32_t k, int axis)
{
    hkp_sp_rec *a = b->rec;
    while (hi - lo > 1) {
        uint32_t mid = lo + (hi - lo) / 2;
        /* median of three as pivot, moved to hi-1 */
        const hkp_sp_rec *x = &a[lo], *y = &a[mid], *z = &a[hi - 1];
        uint32_t pi;
        if (hkp_sp_less(x, y, axis))
            pi = hkp_sp_less(y, z, axis) ? mid : (hkp_sp_less(x, z, axis) ? hi - 1 : lo);
        else
            pi = hkp_sp_less(x, z, axis) ? lo : (hkp_sp_less(y, z, axis) ? hi - 1 : mid);
        hkp_sp_rec piv = a[pi];
        a[pi] = a[hi - 1];
        a[hi - 1] = piv;
        uint32_t store = lo;
        for (uint32_t i = lo; i < hi - 1; i++)
            if (hkp_sp_less(&a[i], &piv, axis)) {
                hkp_sp_rec t = a[i];
                a[i] = a[store];
                a[store] = t;
                store++;
            }
        a[hi - 1] = a[store];
        a[store] = piv;
        if (store == k)
            return;
        if (k < store)
            hi = store;
        else
            lo = store + 1;
    }
}

/* Coordinates are finite (the readers and the host's body checks refuse others), so a plain
 * comparison does what fmin/fmax would, without a libm call each (measured: the tree builds
 * were a fifth of a paper pipeline run). */
static inline double hkp_sp_min(double a, double b) { return b < a ? b : a; }
static inline double hkp_sp_max(double a, double b) { return b > a ? b : a; }

static uint32_t hkp_sp_build_node(hkp_sp_build *b, uint32_t begin, uint32_t end, int leaf)
{
    uint32_t id = b->node_count++;
    hkp_sp_node *n = &b->nodes[id];
    n->begin = begin;
    n->end = end;
    n->left = n->right = HK_SPATIAL_NONE;
    if (end - begin <= (uint32_t)leaf) {
        for (int k = 0; k < 3; k++) {
            n->lo[k] = INFINITY;
            n->hi[k] = -INFINITY;
        }
        for (uint32_t i = begin; i < end; i++) {
            size_t it = b->rec[i].id;
            for (int k = 0; k < 3; k++) {
                n->lo[k] = hkp_sp_min(n->lo[k], b->lo[3 * it + (size_t)k]);
                n->hi[k] = hkp_sp_max(n->hi[k], b->hi[3 * it + (size_t)k]);
            }
        }
        return id;
    }
    /* The split needs the centroids' extent here; the node's box is its children's, merged
     * after them (the same values as a scan of its items, at one level's cost). */
    double clo[3] = {INFINITY, INFINITY, INFINITY}, chi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t i = begin; i < end; i++) {
        const double *c = b->rec[i].c;
        for (int k = 0; k < 3; k++) {
            clo[k] = hkp_sp_min(clo[k], c[k]);
            chi[k] = hkp_sp_max(chi[k], c[k]);
        }
    }
    int axis = 0;
    for (int k = 1; k < 3; k++)
        if (chi[k] - clo[k] > chi[axis] - clo[axis])
            axis = k;
    uint32_t mid = begin + (end - begin) / 2;
    hkp_sp_select(b, begin, end, mid, axis);
    uint32_t l = hkp_sp_build_node(b, begin, mid, leaf);
    uint32_t r = hkp_sp_build_node(b, mid, end, leaf);
    n = &b->nodes[id];
    n->left = l;
    n->right = r;
    for (int k = 0; k < 3; k++) {
        n->lo[k] = hkp_sp_min(b->nodes[l].lo[k], b->nodes[r].lo[k]);
        n->hi[k] = hkp_sp_max(b->nodes[l].hi[k], b->nodes[r].hi[k]);
    }
    return id;
}

static int hkp_sp_tree_build(hkp_sp_tree *t, const double *cen, const double *lo, const double *hi,
                            uint32_t count, int leaf)
{
    memset(t, 0, sizeof *t);
    /* a median split tree over n items with leaves of <= leaf items has < 4n/leaf + 1 nodes */
    size_t cap = 2 * ((size_t)count / 1 + 1);
    t->nodes = malloc(cap * sizeof *t->nodes);
    t->ids = malloc(((size_t)count + 1) * sizeof *t->ids);
    if (!t->nodes || !t->ids) {
        free(t->nodes);
        free(t->ids);
        return -1;
    }
    if (count == 0) {
        t->node_count = 0;
        return 0;
    }
    hkp_sp_rec *rec = malloc((size_t)count * sizeof *rec);
    if (!rec) {
        free(t->nodes);
        free(t->ids);
        t->nodes = NULL;
        t->ids = NULL;
        return -1;
    }
    for (uint32_t i = 0; i < count; i++) {
        memcpy(rec[i].c, cen + 3 * (size_t)i, sizeof rec[i].c);
        rec[i].id = i;
    }
    hkp_sp_build b = {rec, lo, hi, t->nodes, 0};
    hkp_sp_build_node(&b, 0, count, leaf);
    for (uint32_t i = 0; i < count; i++)
        t->ids[i] = rec[i].id;
    free(rec);
    t->node_count = b.node_count;
    hkp_sp_node *shrunk = realloc(t->nodes, (size_t)t->node_count * sizeof *t->nodes);
    if (shrunk)
        t->nodes = shrunk;
    return 0;
}

static double hkp_sp_box_dist2(const hkp_sp_node *n, const double q[3])
{
    double d2 = 0;
    for (int k = 0; k < 3; k++) {
        double d = 0;
        if (q[k] < n->lo[k])
            d = n->lo[k] - q[k];
        else if (q[k] > n->hi[k])
            d = q[k] - n->hi[k];
        d2 += d * d;
    }
    return d2;
}

static int hkp_u32_cmp(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return (x > y) - (x < y);
}

/* Pushes an inner node's children, the farther first, so a nearest-point search pops the
 * nearer one first and can prune the other against the best distance found there. */
static inline void hkp_sp_push_nearer_last(const hkp_sp_tree *t, const hkp_sp_node *n,
                                          const double q[3], uint32_t *stack, int *sp)
{
    double dl = hkp_sp_box_dist2(&t->nodes[n->left], q);
    double dr = hkp_sp_box_dist2(&t->nodes[n->right], q);
    stack[(*sp)++] = dl <= dr ? n->right : n->left;
    stack[(*sp)++] = dl <= dr ? n->left : n->right;
}

/* The searches both structures share, over a per-item squared distance (tree order index i).
 * Called with a constant function, so the compiler specialises them per structure. */
typedef double (*hkp_sp_item_d2)(const void *data, uint32_t i, const double q[3]);

/* The item nearest to q within max_d2 (ties to the lower caller index), as a tree order index,
 * or HK_SPATIAL_NONE; its squared distance in *best_d2. */
static inline uint32_t hkp_sp_nearest(const hkp_sp_tree *t, const double q[3], double max_d2,
                                     hkp_sp_item_d2 item_d2, const void *data, double *best_d2)
{
    uint32_t best = HK_SPATIAL_NONE, best_id = HK_SPATIAL_NONE;
    *best_d2 = max_d2;
    uint32_t stack[HK_SP_STACK];
    int sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const hkp_sp_node *n = &t->nodes[stack[--sp]];
        if (hkp_sp_box_dist2(n, q) > *best_d2)
            continue;
        if (n->left == HK_SPATIAL_NONE) {
            for (uint32_t i = n->begin; i < n->end; i++) {
                double d2 = item_d2(data, i, q);
                uint32_t id = t->ids[i];
                if (d2 < *best_d2 || (d2 == *best_d2 && id < best_id)) {
                    *best_d2 = d2;
                    best = i;
                    best_id = id;
                }
            }
            continue;
        }
        hkp_sp_push_nearer_last(t, n, q, stack, &sp);
    }
    return best;
}

/* Caller indices of every item within sqrt(r2) of q, ascending (the first cap of them); returns
 * how many there are. */
static inline uint32_t hkp_sp_radius(const hkp_sp_tree *t, const double q[3], double r2,
                                    hkp_sp_item_d2 item_d2, const void *data, uint32_t *out,
                                    uint32_t cap)
{
    uint32_t total = 0;
    uint32_t stack[HK_SP_STACK];
    int sp = 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const hkp_sp_node *n = &t->nodes[stack[--sp]];
        if (hkp_sp_box_dist2(n, q) > r2)
            continue;
        if (n->left == HK_SPATIAL_NONE) {
            for (uint32_t i = n->begin; i < n->end; i++)
                if (item_d2(data, i, q) <= r2) {
                    if (total < cap)
                        out[total] = t->ids[i];
                    total++;
                }
            continue;
        }
        stack[sp++] = n->right;
        stack[sp++] = n->left;
    }
    qsort(out, total < cap ? total : cap, sizeof *out, hkp_u32_cmp);
    return total;
}

/* ---- points ------------------------------------------------------------------------------ */

hkp_point_index *hkp_point_index_build(const double *points, uint32_t count)
{
    hkp_point_index *ix = calloc(1, sizeof *ix);
    if (!ix)
        return NULL;
    ix->count = count;
    if (hkp_sp_tree_build(&ix->tree, points, points, points, count, HK_SP_LEAF) != 0) {
        free(ix);
        return NULL;
    }
    ix->pts = malloc(((size_t)count * 3 + 1) * sizeof(double));
    if (!ix->pts) {
        hkp_point_index_free(ix);
        return NULL;
    }
    for (uint32_t i = 0; i < count; i++)
        memcpy(ix->pts + 3 * (size_t)i, points + 3 * (size_t)ix->tree.ids[i], 3 * sizeof(double));
    return ix;
}

void hkp_point_index_free(hkp_point_index *ix)
{
    if (!ix)
        return;
    free(ix->tree.nodes);
    free(ix->tree.ids);
    free(ix->pts);
    free(ix);
}

static double hkp_point_d2(const void *data, uint32_t i, const double q[3])
{
    return hkp_v3_dist2((const double *)data + 3 * (size_t)i, q);
}

uint32_t hkp_point_index_nearest(const hkp_point_index *ix, const double q[3], double max_dist,
                                double *dist)
{
    if (ix->count == 0) {
        if (dist)
            *dist = INFINITY;
        return HK_SPATIAL_NONE;
    }
    double d2;
    uint32_t i = hkp_sp_nearest(&ix->tree, q, max_dist * max_dist, hkp_point_d2, ix->pts, &d2);
    if (dist)
        *dist = i == HK_SPATIAL_NONE ? INFINITY : sqrt(d2);
    return i == HK_SPATIAL_NONE ? HK_SPATIAL_NONE : ix->tree.ids[i];
}

uint32_t hkp_point_index_radius(const hkp_point_index *ix, const double q[3], double radius,
                               uint32_t *out, uint32_t cap)
{
    if (ix->count == 0 || !(radius >= 0))
        return 0;
    return hkp_sp_radius(&ix->tree, q, radius * radius, hkp_point_d2, ix->pts, out, cap);
}

/* ---- triangles --------------------------------------------------------------------------- */

static double hkp_closest_point_segment(const double p[3], const double a[3], const double b[3],
                                       double out[3], double *t_out)
{
    double ab[3], ap[3];
    hkp_v3_sub(ab, b, a);
    hkp_v3_sub(ap, p, a);
    double l2 = hkp_v3_dot(ab, ab), t = 0;
    if (l2 > 0) {
        t = hkp_v3_dot(ap, ab) / l2;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
    }
    hkp_v3_madd(out, a, ab, t);
    *t_out = t;
    return hkp_v3_dist2(out, p);
}

double hkp_closest_point_triangle(const double p[3], const double a[3], const double b[3],
                                 const double c[3], double out[3], double bary[3])
{
    /* Voronoi-region walk (as in Ericson, Real-Time Collision Detection, 5.1.5). */
    double ab[3], ac[3], ap[3], bp[3], cp[3];
    hkp_v3_sub(ab, b, a);
    hkp_v3_sub(ac, c, a);
    hkp_v3_sub(ap, p, a);
    double d1 = hkp_v3_dot(ab, ap), d2 = hkp_v3_dot(ac, ap);
    double n[3];
    hkp_v3_cross(n, ab, ac);
    double scale = hkp_v3_dot(ab, ab) + hkp_v3_dot(ac, ac);
    if (hkp_v3_dot(n, n) <= 1e-24 * scale * scale) {
        /* degenerate: best of the three edges */
        double best = INFINITY, q[3], t;
        const double *P[3] = {a, b, c};
        for (int k = 0; k < 3; k++) {
            double d = hkp_closest_point_segment(p, P[k], P[(k + 1) % 3], q, &t);
            if (d < best) {
                best = d;
                hkp_v3_copy(out, q);
                bary[k] = 1 - t;
                bary[(k + 1) % 3] = t;
                bary[(k + 2) % 3] = 0;
            }
        }
        return best;
    }
    if (d1 <= 0 && d2 <= 0) {
        hkp_v3_copy(out, a);
        hkp_v3_set(bary, 1, 0, 0);
        return hkp_v3_dist2(out, p);
    }
    hkp_v3_sub(bp, p, b);
    double d3 = hkp_v3_dot(ab, bp), d4 = hkp_v3_dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) {
        hkp_v3_copy(out, b);
        hkp_v3_set(bary, 0, 1, 0);
        return hkp_v3_dist2(out, p);
    }
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        double v = d1 / (d1 - d3);
        hkp_v3_madd(out, a, ab, v);
        hkp_v3_set(bary, 1 - v, v, 0);
        return hkp_v3_dist2(out, p);
    }
    hkp_v3_sub(cp, p, c);
    double d5 = hkp_v3_dot(ab, cp), d6 = hkp_v3_dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) {
        hkp_v3_copy(out, c);
        hkp_v3_set(bary, 0, 0, 1);
        return hkp_v3_dist2(out, p);
    }
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        double w = d2 / (d2 - d6);
        hkp_v3_madd(out, a, ac, w);
        hkp_v3_set(bary, 1 - w, 0, w);
        return hkp_v3_dist2(out, p);
    }
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        double bc[3];
        hkp_v3_sub(bc, c, b);
        hkp_v3_madd(out, b, bc, w);
        hkp_v3_set(bary, 0, 1 - w, w);
        return hkp_v3_dist2(out, p);
    }
    double denom = 1.0 / (va + vb + vc);
    double v = vb * denom, w = vc * denom;
    for (int k = 0; k < 3; k++)
        out[k] = a[k] + ab[k] * v + ac[k] * w;
    hkp_v3_set(bary, 1 - v - w, v, w);
    return hkp_v3_dist2(out, p);
}

hkp_tri_index *hkp_tri_index_build(const double *P, uint32_t vertex_count, const uint32_t *tris,
                                 uint32_t count)
{
    for (size_t i = 0; i < 3 * (size_t)count; i++)
        if (tris[i] >= vertex_count)
            return NULL;
    hkp_tri_index *ix = calloc(1, sizeof *ix);
    double *tmp = malloc(((size_t)count * 9 + 1) * sizeof(double));
    if (!ix || !tmp) {
        free(ix);
        free(tmp);
        return NULL;
    }
    ix->count = count;
    double *cen = tmp, *lo = tmp + 3 * (size_t)count, *hi = tmp + 6 * (size_t)count;
    for (size_t f = 0; f < count; f++)
        for (int k = 0; k < 3; k++) {
            double x = P[3 * (size_t)tris[3 * f] + (size_t)k];
            double y = P[3 * (size_t)tris[3 * f + 1] + (size_t)k];
            double z = P[3 * (size_t)tris[3 * f + 2] + (size_t)k];
            cen[3 * f + (size_t)k] = (x + y + z) / 3.0;
            lo[3 * f + (size_t)k] = hkp_sp_min(x, hkp_sp_min(y, z));
            hi[3 * f + (size_t)k] = hkp_sp_max(x, hkp_sp_max(y, z));
        }
    int rc = hkp_sp_tree_build(&ix->tree, cen, lo, hi, count, 4);
    free(tmp);
    if (rc != 0) {
        free(ix);
        return NULL;
    }
    ix->corners = malloc(((size_t)count * 9 + 1) * sizeof(double));
    if (!ix->corners) {
        hkp_tri_index_free(ix);
        return NULL;
    }
    for (size_t i = 0; i < count; i++) {
        size_t f = ix->tree.ids[i];
        for (int c = 0; c < 3; c++)
            memcpy(ix->corners + 9 * i + 3 * (size_t)c, P + 3 * (size_t)tris[3 * f + (size_t)c],
                   3 * sizeof(double));
    }
    return ix;
}

void hkp_tri_index_free(hkp_tri_index *ix)
{
    if (!ix)
        return;
    free(ix->tree.nodes);
    free(ix->tree.ids);
    free(ix->corners);
    free(ix);
}

static double hkp_tri_d2(const void *data, uint32_t i, const double q[3])
{
    const double *c = (const double *)data + 9 * (size_t)i;
    double pt[3], bary[3];
    return hkp_closest_point_triangle(q, c, c + 3, c + 6, pt, bary);
}

int hkp_tri_index_closest(const hkp_tri_index *ix, const double q[3], double max_dist,
                         hkp_closest *out)
{
    out->triangle = HK_SPATIAL_NONE;
    out->distance = INFINITY;
    if (ix->count == 0)
        return 0;
    double d2;
    uint32_t i = hkp_sp_nearest(&ix->tree, q, max_dist * max_dist, hkp_tri_d2, ix->corners, &d2);
    if (i == HK_SPATIAL_NONE)
        return 0;
    /* The point and barycentrics of the winner only (the same call as in the search). */
    const double *c = ix->corners + 9 * (size_t)i;
    hkp_closest_point_triangle(q, c, c + 3, c + 6, out->point, out->bary);
    out->triangle = ix->tree.ids[i];
    out->distance = sqrt(d2);
    return 1;
}

uint32_t hkp_tri_index_radius(const hkp_tri_index *ix, const double q[3], double radius,
                             uint32_t *out, uint32_t cap)
{
    if (ix->count == 0 || !(radius >= 0))
        return 0;
    return hkp_sp_radius(&ix->tree, q, radius * radius, hkp_tri_d2, ix->corners, out, cap);
}

/* ---- self-overlap ------------------------------------------------------------------------ */

static inline int hkp_sp_boxes_overlap(const double *alo, const double *ahi, const double *blo,
                                      const double *bhi)
{
    return alo[0] <= bhi[0] && blo[0] <= ahi[0] && alo[1] <= bhi[1] && blo[1] <= ahi[1] &&
           alo[2] <= bhi[2] && blo[2] <= ahi[2];
}

static inline void hkp_sp_tri_box(const double *c, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) {
        lo[k] = hkp_sp_min(c[k], hkp_sp_min(c[3 + k], c[6 + k]));
        hi[k] = hkp_sp_max(c[k], hkp_sp_max(c[3 + k], c[6 + k]));
    }
}

void hkp_tri_index_refit(hkp_tri_index *ix, const double *P, const uint32_t *tris)
{
    for (size_t i = 0; i < ix->count; i++) {
        size_t f = ix->tree.ids[i];
        for (int c = 0; c < 3; c++)
            memcpy(ix->corners + 9 * i + 3 * (size_t)c, P + 3 * (size_t)tris[3 * f + (size_t)c],
                   3 * sizeof(double));
    }
    /* nodes are numbered parents first, so a reverse sweep sees children before parents */
    for (uint32_t k = ix->tree.node_count; k-- > 0;) {
        hkp_sp_node *n = &ix->tree.nodes[k];
        if (n->left == HK_SPATIAL_NONE) {
            for (int d = 0; d < 3; d++) {
                n->lo[d] = INFINITY;
                n->hi[d] = -INFINITY;
            }
            for (uint32_t i = n->begin; i < n->end; i++) {
                double lo[3], hi[3];
                hkp_sp_tri_box(ix->corners + 9 * (size_t)i, lo, hi);
                for (int d = 0; d < 3; d++) {
                    n->lo[d] = hkp_sp_min(n->lo[d], lo[d]);
                    n->hi[d] = hkp_sp_max(n->hi[d], hi[d]);
                }
            }
        } else {
            const hkp_sp_node *l = &ix->tree.nodes[n->left], *r = &ix->tree.nodes[n->right];
            for (int d = 0; d < 3; d++) {
                n->lo[d] = hkp_sp_min(l->lo[d], r->lo[d]);
                n->hi[d] = hkp_sp_max(l->hi[d], r->hi[d]);
            }
        }
    }
}

/* Item pairs of two leaves (the same leaf: i < j only). */
static int hkp_sp_leaf_pairs(const hkp_tri_index *ix, const hkp_sp_node *a, const hkp_sp_node *b,
                            const uint32_t *cls, hkp_tri_pair_fn cb, void *user)
{
    for (uint32_t i = a->begin; i < a->end; i++) {
        double ilo[3], ihi[3];
        hkp_sp_tri_box(ix->corners + 9 * (size_t)i, ilo, ihi);
        if (!hkp_sp_boxes_overlap(ilo, ihi, b->lo, b->hi))
            continue;
        for (uint32_t j = (a == b ? i + 1 : b->begin); j < b->end; j++) {
            double jlo[3], jhi[3];
            hkp_sp_tri_box(ix->corners + 9 * (size_t)j, jlo, jhi);
            if (!hkp_sp_boxes_overlap(ilo, ihi, jlo, jhi))
                continue;
            uint32_t ti = ix->tree.ids[i], tj = ix->tree.ids[j];
            if (cls && cls[ti] != HK_SPATIAL_NONE && cls[ti] == cls[tj])
                continue;
            int rc = cb(user, ti, tj);
            if (rc)
                return rc;
        }
    }
    return 0;
}

int hkp_tri_index_self_pairs(const hkp_tri_index *ix, const uint32_t *cls, hkp_tri_pair_fn cb,
                            void *user)
{
    const hkp_sp_tree *t = &ix->tree;
    if (ix->count < 2)
        return 0;
    size_t cap = 256, top = 0;
    uint32_t *st = malloc(cap * 2 * sizeof *st);
    /* a node's class: its triangles' common class, else HK_SPATIAL_NONE */
    uint32_t *ncls = cls ? malloc((size_t)t->node_count * sizeof *ncls) : NULL;
    if (!st || (cls && !ncls)) {
        free(st);
        free(ncls);
        return -2;
    }
    if (cls)
        for (uint32_t k = t->node_count; k-- > 0;) {
            const hkp_sp_node *n = &t->nodes[k];
            uint32_t c;
            if (n->left == HK_SPATIAL_NONE) {
                c = cls[t->ids[n->begin]];
                for (uint32_t i = n->begin + 1; i < n->end && c != HK_SPATIAL_NONE; i++)
                    if (cls[t->ids[i]] != c)
                        c = HK_SPATIAL_NONE;
            } else {
                c = ncls[n->left] == ncls[n->right] ? ncls[n->left] : HK_SPATIAL_NONE;
            }
            ncls[k] = c;
        }
    st[0] = st[1] = 0; /* the root against itself */
    top = 1;
    int rc = 0;
    while (top && !rc) {
        top--;
        uint32_t ia = st[2 * top], ib = st[2 * top + 1];
        const hkp_sp_node *a = &t->nodes[ia], *b = &t->nodes[ib];
        int aleaf = a->left == HK_SPATIAL_NONE, bleaf = b->left == HK_SPATIAL_NONE;
        if (ia != ib && !hkp_sp_boxes_overlap(a->lo, a->hi, b->lo, b->hi))
            continue;
        if (ncls && ncls[ia] != HK_SPATIAL_NONE && ncls[ia] == ncls[ib])
            continue;
        if (aleaf && bleaf) {
            rc = hkp_sp_leaf_pairs(ix, a, b, cls, cb, user);
            continue;
        }
        if (top + 3 > cap) {
            uint32_t *ns = realloc(st, cap * 4 * sizeof *st);
            if (!ns) {
                rc = -2;
                break;
            }
            st = ns;
            cap *= 2;
        }
        if (ia == ib) { /* a node against itself: each child against itself and each other */
            st[2 * top] = a->right;
            st[2 * top + 1] = a->right;
            st[2 * top + 2] = a->left;
            st[2 * top + 3] = a->right;
            st[2 * top + 4] = a->left;
            st[2 * top + 5] = a->left;
            top += 3;
            continue;
        }
        /* split the node with the larger box (a leaf never splits) */
        double sa = 0, sb = 0;
        for (int k = 0; k < 3; k++) {
            sa += a->hi[k] - a->lo[k];
            sb += b->hi[k] - b->lo[k];
        }
        if (bleaf || (!aleaf && sa >= sb)) {
            st[2 * top] = a->right;
            st[2 * top + 1] = ib;
            st[2 * top + 2] = a->left;
            st[2 * top + 3] = ib;
        } else {
            st[2 * top] = ia;
            st[2 * top + 1] = b->right;
            st[2 * top + 2] = ia;
            st[2 * top + 3] = b->left;
        }
        top += 2;
    }
    free(st);
    free(ncls);
    return rc;
}

/* Moller-Trumbore; returns t in [0, 1] of the crossing of a + t d, or -1. Edges count as hits
 * (|u|, |v| tolerances 1e-12 relative) so a segment through a shared edge is not let through. */
static double hkp_seg_tri_t(const double a[3], const double d[3], const double *c)
{
    double e1[3], e2[3], p[3], s[3], q[3];
    hkp_v3_sub(e1, c + 3, c);
    hkp_v3_sub(e2, c + 6, c);
    hkp_v3_cross(p, d, e2);
    double det = hkp_v3_dot(e1, p);
    /* |det| > 1e-14 |e1| |e2| |d|, squared (no square roots in the inner loop) */
    double scale2 = hkp_v3_dot(e1, e1) * hkp_v3_dot(e2, e2) * hkp_v3_dot(d, d);
    if (!(det * det > 1e-28 * scale2))
        return -1; /* parallel or degenerate: a grazing segment is not blocked */
    double inv = 1.0 / det;
    hkp_v3_sub(s, a, c);
    double u = hkp_v3_dot(s, p) * inv;
    if (u < -1e-12 || u > 1 + 1e-12)
        return -1;
    hkp_v3_cross(q, s, e1);
    double v = hkp_v3_dot(d, q) * inv;
    if (v < -1e-12 || u + v > 1 + 1e-12)
        return -1;
    double t = hkp_v3_dot(e2, q) * inv;
    return t >= 0 && t <= 1 ? t : -1;
}

/* A segment a + t d, t in [0, 1], set up once for its box tests: 1/d, which slab bound it
 * meets first, and the axes it runs along a slab's plane (1/d infinite, where the product
 * with a zero distance would be NaN). */
typedef struct hkp_seg_ray {
    double a[3], inv[3];
    int neg[3], flat[3];
} hkp_seg_ray;

static void hkp_seg_ray_init(hkp_seg_ray *r, const double a[3], const double d[3])
{
    for (int k = 0; k < 3; k++) {
        r->a[k] = a[k];
        r->inv[k] = 1.0 / d[k];
        r->neg[k] = r->inv[k] < 0;
        r->flat[k] = isinf(r->inv[k]);
    }
}

/* Whether the segment meets the box; *t_in receives where it enters. */
static int hkp_seg_box(const hkp_sp_node *n, const hkp_seg_ray *r, double *t_in)
{
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 3; k++) {
        if (r->flat[k]) {
            if (r->a[k] < n->lo[k] || r->a[k] > n->hi[k])
                return 0;
            continue;
        }
        double lo = ((r->neg[k] ? n->hi[k] : n->lo[k]) - r->a[k]) * r->inv[k];
        double hi = ((r->neg[k] ? n->lo[k] : n->hi[k]) - r->a[k]) * r->inv[k];
        t0 = hkp_sp_max(t0, lo);
        t1 = hkp_sp_min(t1, hi);
        if (t0 > t1)
            return 0;
    }
    *t_in = t0;
    return 1;
}

int hkp_tri_index_segment_hit(const hkp_tri_index *ix, const double a[3], const double b[3],
                             double t_min, const uint32_t *skip, uint32_t skip_count)
{
    if (ix->count == 0)
        return 0;
    double d[3];
    hkp_v3_sub(d, b, a);
    hkp_seg_ray ray;
    hkp_seg_ray_init(&ray, a, d);
    const hkp_sp_tree *t = &ix->tree;
    uint32_t stack[HK_SP_STACK];
    int sp = 0;
    double t_root;
    if (!hkp_seg_box(&t->nodes[0], &ray, &t_root))
        return 0;
    stack[sp++] = 0;
    while (sp > 0) {
        const hkp_sp_node *n = &t->nodes[stack[--sp]];
        if (n->left == HK_SPATIAL_NONE) {
            for (uint32_t i = n->begin; i < n->end; i++) {
                double th = hkp_seg_tri_t(a, d, ix->corners + 9 * (size_t)i);
                if (!(th > t_min))
                    continue;
                uint32_t id = t->ids[i], k = 0;
                while (k < skip_count && skip[k] != id)
                    k++;
                if (k == skip_count)
                    return 1;
            }
            continue;
        }
        /* children the segment meets, the one it enters first on top: a blocked segment is
         * usually blocked near its start */
        double tl, tr;
        int hl = hkp_seg_box(&t->nodes[n->left], &ray, &tl);
        int hr = hkp_seg_box(&t->nodes[n->right], &ray, &tr);
        if (hl && hr) {
            stack[sp++] = tl <= tr ? n->right : n->left;
            stack[sp++] = tl <= tr ? n->left : n->right;
        } else if (hl) {
            stack[sp++] = n->left;
        } else if (hr) {
            stack[sp++] = n->right;
        }
    }
    return 0;
}
