/* Deformation metrics (see hk_deform_metrics.h and docs/metrics.md). */
#include "hk_deform_metrics.h"

#include "hk_cancel.h"
#include "hk_cotan.h"
#include "hk_diag.h"
#include "hk_geom.h"
#include "hk_mesh_topo.h"
#include "hk_spatial.h"
#include "hk_tritri.h"
#include "hk_vweights.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Candy-wrapper slices: vertices where parent and child weights together are >= 0.99, within
 * half the parent bone. */
#define HKP_REGION_SUM 0.99
/* A local-volume region whose capped rest volume is below this fraction of area^(3/2) encloses
 * next to nothing (a patch capped by its own rim): its ratio would be noise, so none is given.
 * A tube segment of radius r and length l has V / A^(3/2) = sqrt(r / l) / (2 sqrt(2 pi)),
 * 0.05-0.1 on a limb. */
#define HKP_REGION_MIN_FILL 0.005
#define HKP_CANDY_SLICES 16
#define HKP_CANDY_MIN_VERTS 3

double hkp_mesh_volume(const double *P, uint32_t nv, const uint32_t *T, uint32_t nt)
{
    double o[3] = {0, 0, 0};
    for (uint32_t v = 0; v < nv; v++)
        hkp_v3_add(o, o, P + 3 * (size_t)v);
    if (nv)
        hkp_v3_scale(o, o, 1.0 / nv);
    double vol = 0;
    for (uint32_t t = 0; t < nt; t++) {
        const uint32_t *v = T + 3 * (size_t)t;
        vol += hkp_tet_volume(o, P + 3 * (size_t)v[0], P + 3 * (size_t)v[1], P + 3 * (size_t)v[2]);
    }
    return vol;
}

/* ---- self-intersections ------------------------------------------------------------------ */

typedef struct si_ctx {
    const double *P;
    const uint32_t *T;
    uint8_t *hit;
    int64_t pairs;
    uint32_t *rec; /* when not NULL: the pairs found, 2 each (grown as needed) */
    size_t rec_cap;
} si_ctx;

static int si_pair(void *user, uint32_t a, uint32_t b)
{
    si_ctx *c = user;
    if (a > b) { /* one order for each pair, whatever order the traversal met it in */
        uint32_t s = a;
        a = b;
        b = s;
    }
    const uint32_t *ta = c->T + 3 * (size_t)a, *tb = c->T + 3 * (size_t)b;
    for (int i = 0; i < 3; i++)
        if (ta[i] == tb[0] || ta[i] == tb[1] || ta[i] == tb[2])
            return 0;
    const double *P = c->P;
    if (hkp_tri_tri_intersect(P + 3 * (size_t)ta[0], P + 3 * (size_t)ta[1], P + 3 * (size_t)ta[2],
                             P + 3 * (size_t)tb[0], P + 3 * (size_t)tb[1], P + 3 * (size_t)tb[2])) {
        if (c->rec) {
            if (2 * (size_t)c->pairs + 2 > c->rec_cap) {
                uint32_t *nr = realloc(c->rec, 2 * c->rec_cap * sizeof *nr);
                if (!nr)
                    return -2;
                c->rec = nr;
                c->rec_cap *= 2;
            }
            c->rec[2 * c->pairs] = a;
            c->rec[2 * c->pairs + 1] = b;
        }
        c->pairs++;
        c->hit[a] = c->hit[b] = 1;
    }
    return 0;
}

static double hit_area(const double *P, const uint32_t *T, uint32_t nt, const uint8_t *hit,
                       uint32_t *count)
{
    double area = 0;
    *count = 0;
    for (uint32_t t = 0; t < nt; t++)
        if (hit[t]) {
            const uint32_t *v = T + 3 * (size_t)t;
            (*count)++;
            area += hkp_tri_area(P + 3 * (size_t)v[0], P + 3 * (size_t)v[1], P + 3 * (size_t)v[2]);
        }
    return area;
}

int64_t hkp_self_intersections(const double *P, uint32_t nv, const uint32_t *T, uint32_t nt,
                               uint32_t *tris_hit, double *area)
{
    *tris_hit = 0;
    *area = 0;
    hkp_tri_index *ix = hkp_tri_index_build(P, nv, T, nt);
    uint8_t *hit = calloc((size_t)nt + 1, 1);
    if (!ix || !hit) {
        hkp_tri_index_free(ix);
        free(hit);
        return -2;
    }
    si_ctx c = {P, T, hit, 0, NULL, 0};
    int rc = hkp_tri_index_self_pairs(ix, NULL, si_pair, &c);
    hkp_tri_index_free(ix);
    if (rc) {
        free(hit);
        return -2;
    }
    *area = hit_area(P, T, nt, hit, tris_hit);
    free(hit);
    return c.pairs;
}

/* ---- local-volume regions ---------------------------------------------------------------- */

typedef struct region {
    uint32_t tri_count, edge_count, comp_count, vert_count;
    uint32_t *tris;  /* triangle ids */
    uint32_t *edges; /* 2 per boundary edge, oriented as in its region triangle */
    uint32_t *comp;  /* per boundary edge: its cut loop (component) */
    uint32_t *verts; /* region vertices */
} region;

static void region_free(region *r)
{
    free(r->tris);
    free(r->edges);
    free(r->comp);
    free(r->verts);
    memset(r, 0, sizeof *r);
}

static double vw_get(const hkp_vweights *w, uint32_t v, int32_t j)
{
    for (uint32_t k = w->offset[v]; k < w->offset[v + 1]; k++)
        if ((int32_t)w->joint[k] == j)
            return w->weight[k];
    return 0;
}

/* The bone nearest to each vertex, named by its child joint (bone k runs from k's parent to
 * k), -1 when the skeleton has no bone. */
static void nearest_bones(const double *P, uint32_t nv, const hk_joint *J, uint32_t nj,
                          int32_t *bone)
{
    for (uint32_t v = 0; v < nv; v++) {
        double best = INFINITY;
        bone[v] = -1;
        for (uint32_t k = 0; k < nj; k++)
            if (J[k].parent >= 0) {
                double d = hkp_seg_dist2(P + 3 * (size_t)v, J[J[k].parent].center, J[k].center);
                if (d < best) {
                    best = d;
                    bone[v] = (int32_t)k;
                }
            }
    }
}

/* The local-volume region of joint j, from the skeleton and the rest mesh alone (the same
 * vertices whatever the weights): within half the longest bone at j of its centre, nearest to
 * one of the bones at j (its parent bone or a child's). scratch: vertex_count uint32 + bytes. */
static int region_build(region *r, const hkp_mesh_topo *topo, const double *P, const hk_joint *J,
                        uint32_t nj, int32_t j, const int32_t *bone, uint8_t *in, uint32_t *par)
{
    memset(r, 0, sizeof *r);
    uint32_t nv = topo->vertex_count, nt = topo->triangle_count;
    const double *cj = J[j].center;
    double rho = hkp_v3_dist(cj, J[J[j].parent].center);
    for (uint32_t k = 0; k < nj; k++)
        if (J[k].parent == j && hkp_v3_dist(cj, J[k].center) > rho)
            rho = hkp_v3_dist(cj, J[k].center);
    rho *= 0.5;
    for (uint32_t v = 0; v < nv; v++) {
        int32_t b = bone[v];
        in[v] = (uint8_t)(b >= 0 && (b == j || J[b].parent == j) &&
                          hkp_v3_dist2(P + 3 * (size_t)v, cj) <= rho * rho);
        if (in[v])
            r->vert_count++;
    }
    for (uint32_t t = 0; t < nt; t++) {
        const uint32_t *v = topo->tris + 3 * (size_t)t;
        if (in[v[0]] && in[v[1]] && in[v[2]])
            r->tri_count++;
    }
    if (!r->tri_count)
        return 0;
    r->tris = malloc(r->tri_count * sizeof *r->tris);
    r->verts = malloc(((size_t)r->vert_count + 1) * sizeof *r->verts);
    r->edges = malloc(6 * (size_t)r->tri_count * sizeof *r->edges);
    r->comp = malloc(3 * (size_t)r->tri_count * sizeof *r->comp);
    if (!r->tris || !r->verts || !r->edges || !r->comp) {
        region_free(r);
        return -2;
    }
    uint32_t k = 0;
    for (uint32_t v = 0; v < nv; v++)
        if (in[v])
            r->verts[k++] = v;
    k = 0;
    for (uint32_t t = 0; t < nt; t++) {
        const uint32_t *v = topo->tris + 3 * (size_t)t;
        if (in[v[0]] && in[v[1]] && in[v[2]])
            r->tris[k++] = t;
    }
    /* an edge is on the cut when exactly one of its triangles is in the region */
    for (uint32_t i = 0; i < r->tri_count; i++) {
        uint32_t t = r->tris[i];
        const uint32_t *v = topo->tris + 3 * (size_t)t;
        for (int c = 0; c < 3; c++) {
            uint32_t e = topo->tri_edge[3 * (size_t)t + (size_t)c], inside = 0;
            for (uint32_t q = topo->et_offset[e]; q < topo->et_offset[e + 1]; q++) {
                const uint32_t *u = topo->tris + 3 * (size_t)topo->et_tri[q];
                inside += in[u[0]] && in[u[1]] && in[u[2]];
            }
            if (inside == 1) {
                r->edges[2 * (size_t)r->edge_count] = v[c];
                r->edges[2 * (size_t)r->edge_count + 1] = v[(c + 1) % 3];
                r->edge_count++;
            }
        }
    }
    for (uint32_t e = 0; e < r->edge_count; e++)
        par[r->edges[2 * e]] = r->edges[2 * e], par[r->edges[2 * e + 1]] = r->edges[2 * e + 1];
    for (uint32_t e = 0; e < r->edge_count; e++)
        hkp_uf_union(par, r->edges[2 * e], r->edges[2 * e + 1]);
    /* number the loops in edge order (the flags now mark roots already numbered) */
    uint32_t *rid = malloc(((size_t)nv + 1) * sizeof *rid);
    if (!rid) {
        region_free(r);
        return -2;
    }
    for (uint32_t e = 0; e < r->edge_count; e++)
        in[hkp_uf_find(par, r->edges[2 * e])] = 0;
    for (uint32_t e = 0; e < r->edge_count; e++) {
        uint32_t root = hkp_uf_find(par, r->edges[2 * e]);
        if (!in[root]) {
            in[root] = 1;
            rid[root] = r->comp_count++;
        }
        r->comp[e] = rid[root];
    }
    free(rid);
    return 0;
}

/* Volume of the region's surface closed by a fan from each cut loop's centroid. */
static double region_volume(const region *r, const uint32_t *T, const double *P, double *cc)
{
    double o[3] = {0, 0, 0};
    for (uint32_t i = 0; i < r->vert_count; i++)
        hkp_v3_add(o, o, P + 3 * (size_t)r->verts[i]);
    hkp_v3_scale(o, o, 1.0 / (r->vert_count ? r->vert_count : 1));
    double vol = 0;
    for (uint32_t i = 0; i < r->tri_count; i++) {
        const uint32_t *v = T + 3 * (size_t)r->tris[i];
        vol += hkp_tet_volume(o, P + 3 * (size_t)v[0], P + 3 * (size_t)v[1], P + 3 * (size_t)v[2]);
    }
    memset(cc, 0, 4 * (size_t)r->comp_count * sizeof *cc);
    for (uint32_t e = 0; e < r->edge_count; e++) {
        double *c = cc + 4 * (size_t)r->comp[e];
        hkp_v3_add(c, c, P + 3 * (size_t)r->edges[2 * e]);
        c[3] += 1;
    }
    for (uint32_t k = 0; k < r->comp_count; k++)
        hkp_v3_scale(cc + 4 * k, cc + 4 * k, 1.0 / cc[4 * k + 3]);
    for (uint32_t e = 0; e < r->edge_count; e++) {
        const double *a = P + 3 * (size_t)r->edges[2 * e], *b = P + 3 * (size_t)r->edges[2 * e + 1];
        vol += hkp_tet_volume(o, b, a, cc + 4 * (size_t)r->comp[e]);
    }
    return vol;
}

/* ---- candy wrapper ----------------------------------------------------------------------- */

static double candy_wrapper(const double *rest, const double *posed, const hkp_vweights *w,
                            const hk_joint *J, int32_t j, const double axis[3])
{
    int32_t p = J[j].parent;
    if (p < 0)
        return NAN;
    const double *c = J[j].center;
    double h = 0.5 * hkp_v3_dist(c, J[p].center);
    if (!(h > 0))
        return NAN;
    double s0[HKP_CANDY_SLICES] = {0}, s1[HKP_CANDY_SLICES] = {0};
    uint32_t cnt[HKP_CANDY_SLICES] = {0};
    for (uint32_t v = 0; v < w->vertex_count; v++) {
        if (vw_get(w, v, p) + vw_get(w, v, j) < HKP_REGION_SUM)
            continue;
        double d0[3], d1[3];
        hkp_v3_sub(d0, rest + 3 * (size_t)v, c);
        double t = hkp_v3_dot(d0, axis);
        if (t < -h || t > h)
            continue;
        int k = (int)((t + h) / (2 * h) * HKP_CANDY_SLICES);
        if (k >= HKP_CANDY_SLICES)
            k = HKP_CANDY_SLICES - 1;
        hkp_v3_sub(d1, posed + 3 * (size_t)v, c);
        hkp_v3_madd(d0, d0, axis, -t);
        hkp_v3_madd(d1, d1, axis, -hkp_v3_dot(d1, axis));
        s0[k] += hkp_v3_len(d0);
        s1[k] += hkp_v3_len(d1);
        cnt[k]++;
    }
    double best = NAN;
    for (int k = 0; k < HKP_CANDY_SLICES; k++)
        if (cnt[k] >= HKP_CANDY_MIN_VERTS && s0[k] > 0) {
            double q = s1[k] / s0[k];
            if (isnan(best) || q < best)
                best = q;
        }
    return best;
}

/* ---- self-intersections over many poses of one mesh -----------------------------------------
 * The rest pose's intersecting pairs are found once. In a pose, triangles whose corners all
 * follow one and the same skinning matrix (exactly: every joint weighting them has that matrix)
 * moved rigidly together; two triangles of one such class keep their rest relation, so their
 * pairs come from the rest list, and the traversal of the refitted tree skips them. */

typedef struct si_state {
    hkp_tri_index *ix;
    uint32_t *rest_pairs; /* 2 per pair */
    int64_t rest_count;
    uint8_t *hit;
    uint32_t *vcls, *tcls;
    uint32_t *rep; /* per joint: the first joint with a bitwise equal matrix */
} si_state;

static void si_state_free(si_state *s)
{
    hkp_tri_index_free(s->ix);
    free(s->rest_pairs);
    free(s->hit);
    free(s->vcls);
    free(s->tcls);
    free(s->rep);
    memset(s, 0, sizeof *s);
}

static int si_rest_init(si_state *s, const hkp_deform_input *in)
{
    uint32_t nt = in->triangle_count;
    s->ix = hkp_tri_index_build(in->rest, in->vertex_count, in->tris, nt);
    s->hit = calloc((size_t)nt + 1, 1);
    s->vcls = malloc(((size_t)in->vertex_count + 1) * sizeof *s->vcls);
    s->tcls = malloc(((size_t)nt + 1) * sizeof *s->tcls);
    s->rep = malloc(((size_t)in->joint_count + 1) * sizeof *s->rep);
    si_ctx c = {in->rest, in->tris, s->hit, 0, malloc(64 * sizeof(uint32_t)), 64};
    if (!s->ix || !s->hit || !s->vcls || !s->tcls || !s->rep || !c.rec) {
        free(c.rec);
        return -2;
    }
    if (hkp_tri_index_self_pairs(s->ix, NULL, si_pair, &c)) {
        free(c.rec);
        return -2;
    }
    s->rest_pairs = c.rec;
    s->rest_count = c.pairs;
    return 0;
}

static int64_t pose_self_intersections(si_state *s, const hkp_deform_input *in,
                                       const hkp_vweights *w, const double *M, const double *P,
                                       hkp_pose_result *r)
{
    uint32_t nj = in->joint_count, nt = in->triangle_count;
    for (uint32_t j = 0; j < nj; j++) {
        s->rep[j] = j;
        for (uint32_t k = 0; k < j; k++)
            if (!memcmp(M + 16 * (size_t)k, M + 16 * (size_t)j, 16 * sizeof *M)) {
                s->rep[j] = k;
                break;
            }
    }
    for (uint32_t v = 0; v < in->vertex_count; v++) {
        uint32_t c = HK_SPATIAL_NONE;
        for (uint32_t k = w->offset[v]; k < w->offset[v + 1]; k++) {
            uint32_t rj = s->rep[w->joint[k]];
            if (k == w->offset[v])
                c = rj;
            else if (rj != c) {
                c = HK_SPATIAL_NONE;
                break;
            }
        }
        s->vcls[v] = c;
    }
    for (uint32_t t = 0; t < nt; t++) {
        const uint32_t *v = in->tris + 3 * (size_t)t;
        uint32_t c = s->vcls[v[0]];
        s->tcls[t] = (c == s->vcls[v[1]] && c == s->vcls[v[2]]) ? c : HK_SPATIAL_NONE;
    }
    memset(s->hit, 0, nt);
    hkp_tri_index_refit(s->ix, P, in->tris);
    si_ctx c = {P, in->tris, s->hit, 0, NULL, 0};
    if (hkp_tri_index_self_pairs(s->ix, s->tcls, si_pair, &c))
        return -2;
    for (int64_t i = 0; i < s->rest_count; i++) {
        uint32_t a = s->rest_pairs[2 * i], b = s->rest_pairs[2 * i + 1];
        if (s->tcls[a] != HK_SPATIAL_NONE && s->tcls[a] == s->tcls[b]) {
            c.pairs++;
            s->hit[a] = s->hit[b] = 1;
        }
    }
    r->self_intersection_area = hit_area(P, in->tris, nt, s->hit, &r->intersecting_triangles);
    return c.pairs;
}

/* ---- everything -------------------------------------------------------------------------- */

void hkp_deform_result_free(hkp_deform_result *r)
{
    free(r->poses);
    free(r->joint_dirichlet);
    free(r->joint_region);
    free(r->joint_region_volume);
    memset(r, 0, sizeof *r);
}

static void locality(const hkp_vweights *w, hkp_deform_result *out)
{
    double sum = 0;
    for (uint32_t v = 0; v < w->vertex_count; v++) {
        uint32_t n = 0;
        double total = 0, top[4] = {0, 0, 0, 0}; /* the four largest, descending */
        for (uint32_t k = w->offset[v]; k < w->offset[v + 1]; k++) {
            double x = w->weight[k];
            if (!(x > 0))
                continue;
            n++;
            total += x;
            for (int i = 0; i < 4; i++)
                if (x > top[i]) {
                    double t = top[i];
                    top[i] = x;
                    x = t;
                }
        }
        double outside = total - (top[0] + top[1] + top[2] + top[3]);
        if (outside < 0 || n <= 4)
            outside = 0;
        sum += outside;
        if (outside > out->mass_outside_top4_max)
            out->mass_outside_top4_max = outside;
        if (n > out->influences_max)
            out->influences_max = n;
        if (n >= 1)
            out->influence_hist[n <= 4 ? n - 1 : (n <= 8 ? 4 : 5)]++;
    }
    out->mass_outside_top4_mean = w->vertex_count ? sum / w->vertex_count : 0;
}

static int dirichlet(const hkp_mesh_topo *topo, const double *rest, const hk_weights *W,
                     hkp_deform_result *out)
{
    double *c = malloc(((size_t)topo->edge_count + 1) * sizeof *c);
    double *u = calloc((size_t)topo->vertex_count + 1, sizeof *u);
    if (!c || !u) {
        free(c);
        free(u);
        return -2;
    }
    hkp_cotan_edge_weights(topo, rest, c);
    out->dirichlet_energy = 0;
    for (uint32_t j = 0; j < W->joint_count; j++) {
        for (uint32_t k = W->joint_offset[j]; k < W->joint_offset[j + 1]; k++)
            u[W->vertex_index[k]] = W->weight[k];
        out->joint_dirichlet[j] = 0.5 * hkp_cotan_quadratic(topo, c, u);
        out->dirichlet_energy += out->joint_dirichlet[j];
        for (uint32_t k = W->joint_offset[j]; k < W->joint_offset[j + 1]; k++)
            u[W->vertex_index[k]] = 0;
    }
    free(c);
    free(u);
    return 0;
}

/* Dominant joint of each triangle: the largest sum of its corners' weights. */
static void dominant_joints(const hkp_vweights *w, const uint32_t *T, uint32_t nt, uint32_t nj,
                            double *acc, uint32_t *dom)
{
    for (uint32_t t = 0; t < nt; t++) {
        for (int c = 0; c < 3; c++) {
            uint32_t v = T[3 * (size_t)t + (size_t)c];
            for (uint32_t k = w->offset[v]; k < w->offset[v + 1]; k++)
                acc[w->joint[k]] += w->weight[k];
        }
        uint32_t best = 0;
        for (uint32_t j = 1; j < nj; j++)
            if (acc[j] > acc[best])
                best = j;
        dom[t] = best;
        for (int c = 0; c < 3; c++) {
            uint32_t v = T[3 * (size_t)t + (size_t)c];
            for (uint32_t k = w->offset[v]; k < w->offset[v + 1]; k++)
                acc[w->joint[k]] = 0;
        }
    }
}

static uint32_t inverted_faces(const double *rest, const double *P, const uint32_t *T, uint32_t nt,
                               const uint32_t *dom, const double *M)
{
    uint32_t n = 0;
    for (uint32_t t = 0; t < nt; t++) {
        const uint32_t *v = T + 3 * (size_t)t;
        double n0[3], n1[3], rn[3];
        hkp_tri_cross(n0, rest + 3 * (size_t)v[0], rest + 3 * (size_t)v[1], rest + 3 * (size_t)v[2]);
        if (hkp_v3_len2(n0) == 0)
            continue;
        hkp_tri_cross(n1, P + 3 * (size_t)v[0], P + 3 * (size_t)v[1], P + 3 * (size_t)v[2]);
        const double *m = M + 16 * (size_t)dom[t];
        for (int i = 0; i < 3; i++)
            rn[i] = m[i] * n0[0] + m[4 + i] * n0[1] + m[8 + i] * n0[2];
        if (hkp_v3_dot(n1, rn) <= 0)
            n++;
    }
    return n;
}

int hkp_deform_compute(const hkp_deform_input *in, hkp_deform_result *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    uint32_t nv = in->vertex_count, nt = in->triangle_count, nj = in->joint_count;
    if (in->weights->vertex_count != nv || in->weights->joint_count != nj) {
        hkp_errf(diag, "weights: %u joints x %u vertices, expected %u x %u",
                in->weights->joint_count, in->weights->vertex_count, nj, nv);
        return -1;
    }
    hkp_mesh_topo topo;
    uint32_t bad = 0;
    int rc = hkp_topo_build(&topo, nv, in->tris, nt, &bad);
    if (rc == -1) {
        hkp_errf(diag, "mesh: triangle %u has a vertex index >= %u", bad, nv);
        return -1;
    }
    if (rc)
        return -2;
    hkp_vweights vw;
    region *reg = calloc((size_t)nj + 1, sizeof *reg);
    uint8_t *flags = malloc((size_t)nv + 1);
    uint32_t *par = malloc(((size_t)nv + 1) * sizeof *par);
    int32_t *bone = malloc(((size_t)nv + 1) * sizeof *bone);
    uint32_t *dom = malloc(((size_t)nt + 1) * sizeof *dom);
    double *acc = calloc((size_t)nj + 1, sizeof *acc);
    double *rvol = calloc((size_t)nj + 1, sizeof *rvol);
    double *cc = NULL;
    si_state si = {0};
    out->poses = calloc((size_t)in->pose_count + 1, sizeof *out->poses);
    out->joint_dirichlet = calloc((size_t)nj + 1, sizeof *out->joint_dirichlet);
    out->joint_region = calloc((size_t)nj + 1, sizeof *out->joint_region);
    out->joint_region_volume = calloc((size_t)nj + 1, sizeof *out->joint_region_volume);
    int vw_ok = hkp_vweights_build(in->weights, &vw) == 0;
    if (!vw_ok || !reg || !flags || !par || !bone || !dom || !acc || !rvol || !out->poses ||
        !out->joint_dirichlet || !out->joint_region || !out->joint_region_volume) {
        rc = -2;
        goto done;
    }
    locality(&vw, out);
    if ((rc = dirichlet(&topo, in->rest, in->weights, out)))
        goto done;
    dominant_joints(&vw, in->tris, nt, nj, acc, dom);
    for (uint32_t t = 0; t < nt; t++)
        out->rest_area += hkp_tri_area(in->rest + 3 * (size_t)in->tris[3 * (size_t)t],
                                      in->rest + 3 * (size_t)in->tris[3 * (size_t)t + 1],
                                      in->rest + 3 * (size_t)in->tris[3 * (size_t)t + 2]);
    out->rest_volume = hkp_mesh_volume(in->rest, nv, in->tris, nt);
    uint32_t max_comp = 0;
    nearest_bones(in->rest, nv, in->joints, nj, bone);
    for (uint32_t j = 0; j < nj; j++) {
        if (in->joints[j].parent < 0)
            continue;
        if ((rc = region_build(&reg[j], &topo, in->rest, in->joints, nj, (int32_t)j, bone, flags,
                               par)))
            goto done;
        out->joint_region[j] = reg[j].tri_count ? reg[j].vert_count : 0;
        if (reg[j].comp_count > max_comp)
            max_comp = reg[j].comp_count;
    }
    cc = malloc(4 * ((size_t)max_comp + 1) * sizeof *cc);
    if (!cc || (in->self_intersections && (rc = si_rest_init(&si, in)))) {
        rc = -2;
        goto done;
    }
    for (uint32_t j = 0; j < nj; j++)
        if (reg[j].tri_count) {
            double v0 = region_volume(&reg[j], in->tris, in->rest, cc), area = 0;
            for (uint32_t i = 0; i < reg[j].tri_count; i++) {
                const uint32_t *t = in->tris + 3 * (size_t)reg[j].tris[i];
                area += hkp_tri_area(in->rest + 3 * (size_t)t[0], in->rest + 3 * (size_t)t[1],
                                    in->rest + 3 * (size_t)t[2]);
            }
            out->joint_region_volume[j] = v0;
            rvol[j] = v0 > HKP_REGION_MIN_FILL * area * sqrt(area) ? v0 : 0;
        }
    for (uint32_t pi = 0; pi < in->pose_count; pi++) {
        if (in->tick && in->tick(in->tick_user, (double)pi / in->pose_count)) {
            rc = HK_CORE_CANCELLED;
            goto done;
        }
        const hkp_pose_info *ps = &in->poses[pi];
        const double *P = in->posed + (size_t)pi * nv * 3;
        const double *M = in->transforms + (size_t)pi * nj * 16;
        hkp_pose_result *r = &out->poses[pi];
        double v = hkp_mesh_volume(P, nv, in->tris, nt);
        r->volume_ratio = out->rest_volume != 0 ? v / out->rest_volume : NAN;
        r->local_volume_ratio = NAN;
        r->local_joint = -1;
        r->candy_wrapper = NAN;
        if (ps->joint >= 0 && (uint32_t)ps->joint < nj) {
            if (reg[ps->joint].tri_count && rvol[ps->joint] != 0) {
                r->local_volume_ratio = region_volume(&reg[ps->joint], in->tris, P, cc) /
                                        rvol[ps->joint];
                r->local_joint = ps->joint;
            }
            if (ps->kind == 2)
                r->candy_wrapper = candy_wrapper(in->rest, P, &vw, in->joints, ps->joint, ps->axis);
        } else if (ps->kind == 3) {
            /* a motion frame: the joint whose region changed most */
            for (uint32_t j = 0; j < nj; j++)
                if (reg[j].tri_count && rvol[j] != 0) {
                    double q = region_volume(&reg[j], in->tris, P, cc) / rvol[j];
                    if (r->local_joint < 0 ||
                        fabs(q - 1) > fabs(r->local_volume_ratio - 1)) {
                        r->local_volume_ratio = q;
                        r->local_joint = (int32_t)j;
                    }
                }
        }
        r->inverted_faces = inverted_faces(in->rest, P, in->tris, nt, dom, M);
        if (in->self_intersections) {
            int64_t k = pose_self_intersections(&si, in, &vw, M, P, r);
            if (k < 0) {
                rc = -2;
                goto done;
            }
            r->self_intersections = k > (int64_t)UINT32_MAX ? UINT32_MAX : (uint32_t)k;
        }
    }
    rc = 0;
done:
    if (reg)
        for (uint32_t j = 0; j < nj; j++)
            region_free(&reg[j]);
    free(reg);
    free(flags);
    free(par);
    free(bone);
    free(dom);
    free(acc);
    free(rvol);
    free(cc);
    si_state_free(&si);
    if (vw_ok)
        hkp_vweights_free(&vw);
    hkp_topo_free(&topo);
    if (rc)
        hkp_deform_result_free(out);
    return rc;
}
