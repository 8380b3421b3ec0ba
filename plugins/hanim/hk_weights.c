/* weights.rigid and weights.linear. */
#include "hk_hanim.h"

#include "hk_geom.h"
#include "hk_mesh_topo.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define HK_W_SLOTS 8

typedef struct hkp_vw {
    uint32_t n;
    uint32_t joint[HK_W_SLOTS];
    double w[HK_W_SLOTS];
} hkp_vw;

static double *hkp_vw_slot(hkp_vw *x, uint32_t j)
{
    for (uint32_t k = 0; k < x->n; k++)
        if (x->joint[k] == j)
            return &x->w[k];
    if (x->n == HK_W_SLOTS)
        return NULL;
    x->joint[x->n] = j;
    x->w[x->n] = 0;
    return &x->w[x->n++];
}

static void hkp_vw_move(hkp_vw *x, uint32_t from, uint32_t to, double amount)
{
    double *f = hkp_vw_slot(x, from);
    if (!f || amount <= 0)
        return;
    if (amount > *f)
        amount = *f;
    double *t = hkp_vw_slot(x, to);
    if (!t)
        return;
    f = hkp_vw_slot(x, from); /* the array did not move, but keep the lookup honest */
    *f -= amount;
    *t += amount;
}

/* CSR rows from per-vertex lists (kept to max_influences, renormalised), written into out (room
 * checked by the callers: vertex_count x max_inf entries). */
static int hkp_vw_pack(const hkp_vw *vw, uint32_t vertex_count, uint32_t joint_count,
                      uint32_t max_inf, hk_weights *out)
{
    memset(out->joint_offset, 0, ((size_t)joint_count + 1) * sizeof(uint32_t));
    hkp_vw *tmp = malloc((size_t)(vertex_count ? vertex_count : 1) * sizeof *tmp);
    if (!tmp)
        return -1;
    size_t total = 0;
    for (uint32_t v = 0; v < vertex_count; v++) {
        hkp_vw x = vw[v];
        /* selection sort by weight, descending (at most 8 entries) */
        for (uint32_t a = 0; a < x.n; a++)
            for (uint32_t b = a + 1; b < x.n; b++)
                if (x.w[b] > x.w[a] || (x.w[b] == x.w[a] && x.joint[b] < x.joint[a])) {
                    double tw = x.w[a];
                    uint32_t tj = x.joint[a];
                    x.w[a] = x.w[b];
                    x.joint[a] = x.joint[b];
                    x.w[b] = tw;
                    x.joint[b] = tj;
                }
        if (x.n > max_inf)
            x.n = max_inf;
        while (x.n > 1 && x.w[x.n - 1] < 1e-6)
            x.n--;
        double s = 0;
        for (uint32_t k = 0; k < x.n; k++)
            s += x.w[k];
        for (uint32_t k = 0; k < x.n; k++)
            x.w[k] = s > 0 ? x.w[k] / s : 1.0 / x.n;
        tmp[v] = x;
        for (uint32_t k = 0; k < x.n; k++)
            out->joint_offset[x.joint[k] + 1]++;
        total += x.n;
    }
    for (uint32_t j = 0; j < joint_count; j++)
        out->joint_offset[j + 1] += out->joint_offset[j];
    out->entry_count = (uint32_t)total;
    uint32_t *fill = calloc((size_t)joint_count + 1, sizeof *fill);
    if (!fill) {
        free(tmp);
        return -1;
    }
    for (uint32_t v = 0; v < vertex_count; v++)
        for (uint32_t k = 0; k < tmp[v].n; k++) {
            uint32_t j = tmp[v].joint[k];
            uint32_t at = out->joint_offset[j] + fill[j]++;
            out->vertex_index[at] = v;
            out->weight[at] = (float)tmp[v].w[k];
        }
    free(tmp);
    free(fill);
    return 0;
}

/* out must be sized for the skeleton and mesh with room for max_inf entries per vertex. */
static hk_status hkp_check_room(const hk_weights *out, uint32_t joints, uint32_t vertices,
                               uint32_t max_inf, hkp_diag *diag)
{
    if (out->joint_count != joints || out->vertex_count != vertices ||
        (uint64_t)out->entry_count < (uint64_t)vertices * max_inf)
        return hkp_fail(diag, HK_ERR_INPUT,
                        "the output weights are for %u joints and %u vertices with room for %u "
                        "entries; expected %u joints, %u vertices and room for %llu",
                        out->joint_count, out->vertex_count, out->entry_count, joints, vertices,
                        (unsigned long long)vertices * max_inf);
    return HK_OK;
}

hk_status hkp_weights_rigid(const hkp_skel *skel, uint32_t vertex_count, const uint32_t *vs,
                           const int *seg_joint, hk_weights *out, hkp_diag *diag)
{
    hk_status room = hkp_check_room(out, skel->count, vertex_count, 1, diag);
    if (room)
        return room;
    hkp_vw *vw = calloc(vertex_count ? vertex_count : 1, sizeof *vw);
    if (!vw)
        return hkp_fail(diag, HK_ERR_NOMEM, "out of memory for the weights of %u vertices",
                        vertex_count);
    for (uint32_t v = 0; v < vertex_count; v++) {
        vw[v].n = 1;
        vw[v].joint[0] = (uint32_t)seg_joint[vs[v]];
        vw[v].w[0] = 1;
    }
    int rc = hkp_vw_pack(vw, vertex_count, skel->count, 1, out);
    free(vw);
    if (rc)
        return hkp_fail(diag, HK_ERR_NOMEM, "out of memory packing the weights of %u vertices",
                        vertex_count);
    return HK_OK;
}

/* The S1 side's segment for joint c: that of the nearest ancestor of c whose segment shares
 * edges with S1 (normally the parent's). Never a sibling's: the thighs meet at the crotch with
 * as many edges as either has with the sacrum, and blending one thigh into the other hip is
 * what tore a sliver off the standing leg when a hip flexed. -1 when no ancestor borders S1. */
static int hkp_cut_partner(const hkp_skel *skel, uint32_t c, int s1, const int *seg_of_joint,
                           const uint32_t *pair, uint32_t S)
{
    for (int p = skel->joints[c].parent; p >= 0; p = skel->joints[p].parent) {
        int s = seg_of_joint[p];
        if (s >= 0 && s != s1 && pair[(size_t)s1 * S + (uint32_t)s])
            return s;
    }
    return -1;
}

hk_status hkp_weights_linear(const hkp_skel *skel, const double *pos, uint32_t vertex_count,
                            const uint32_t *tris, uint32_t tri_count, const uint32_t *vs,
                            uint32_t segment_count, const int *seg_joint, double region,
                            uint32_t max_influences, hk_weights *out, uint32_t *blended,
                            const hkp_cancel *cancel, hkp_diag *diag)
{
    hk_status room = hkp_check_room(out, skel->count, vertex_count, max_influences, diag);
    if (room)
        return room;
    uint32_t J = skel->count;
    *blended = 0;
    int seg_of_joint[HK_HANIM_MAX_JOINTS];
    for (uint32_t j = 0; j < J; j++)
        seg_of_joint[j] = -1;
    for (uint32_t s = 0; s < segment_count; s++)
        if (seg_joint[s] >= 0 && (uint32_t)seg_joint[s] < J)
            seg_of_joint[seg_joint[s]] = (int)s;
    hkp_mesh_topo t;
    uint32_t bad_tri = 0;
    int trc = hkp_topo_build(&t, vertex_count, tris, tri_count, &bad_tri);
    if (trc == -1)
        return hkp_fail(diag, HK_ERR_INPUT, "triangle %u has a vertex index >= %u", bad_tri,
                        vertex_count);
    if (trc)
        return hkp_fail(diag, HK_ERR_NOMEM,
                        "out of memory for the edge table of %u triangles (segment borders)",
                        tri_count);
    uint32_t S = segment_count;
    uint32_t *pair = calloc((size_t)S * S, sizeof *pair); /* edges between two segments */
    hkp_vw *vw = calloc(vertex_count ? vertex_count : 1, sizeof *vw);
    hkp_vw *give = calloc(vertex_count ? vertex_count : 1, sizeof *give);
    double *dist = malloc((size_t)(vertex_count ? vertex_count : 1) * sizeof *dist);
    uint32_t *reached = malloc((size_t)(vertex_count ? vertex_count : 1) * sizeof *reached);
    uint8_t *side = malloc(S ? S : 1); /* per segment: 1 joint c's side, 2 its parent's */
    uint32_t *ve_off = NULL, *ve = NULL;
    hkp_heap h = {0};
    if (!pair || !vw || !give || !dist || !reached || !side || hkp_topo_vertex_edges(&t, &ve_off, &ve)) {
        free(pair);
        free(vw);
        free(give);
        free(dist);
        free(reached);
        free(side);
        hkp_topo_free(&t);
        return hkp_fail(diag, HK_ERR_NOMEM,
                        "out of memory for %u x %u segment pairs and %u vertex weights", S, S,
                        vertex_count);
    }
    for (uint32_t e = 0; e < t.edge_count; e++) {
        uint32_t sa = vs[t.edge_v[2 * e]], sb = vs[t.edge_v[2 * e + 1]];
        if (sa != sb) {
            pair[(size_t)sa * S + sb]++;
            pair[(size_t)sb * S + sa]++;
        }
    }
    for (uint32_t v = 0; v < vertex_count; v++) {
        vw[v].n = 1;
        vw[v].joint[0] = (uint32_t)seg_joint[vs[v]];
        vw[v].w[0] = 1;
        dist[v] = INFINITY;
    }
    int cancelled = 0, nomem = 0;
    for (uint32_t c = 0; c < J && !nomem; c++) {
        if (hkp_cancel_now(cancel)) {
            cancelled = 1;
            break;
        }
        int s1 = seg_of_joint[c];
        if (skel->joints[c].parent < 0 || s1 < 0)
            continue;
        int a = hkp_cut_partner(skel, c, s1, seg_of_joint, pair, S);
        if (a < 0)
            continue;
        uint32_t ja = (uint32_t)seg_joint[a];
        const double *cc = skel->joints[c].center;
        /* segment length: to the first child, or the segment's extent for end segments */
        double len = 0;
        for (uint32_t k = c + 1; k < J && len == 0; k++)
            if (skel->joints[k].parent == (int)c)
                len = hkp_v3_dist(cc, skel->joints[k].center);
        if (len == 0)
            for (uint32_t v = 0; v < vertex_count; v++)
                if ((int)vs[v] == s1) {
                    double d = hkp_v3_dist(cc, pos + 3 * (size_t)v);
                    if (d > len)
                        len = d;
                }
        double R = region * len;
        if (R <= 0)
            continue;
        /* Distance to the cut through the surface, on either side: the cut crosses every S1/S2
         * edge (S1 to the parent's side) at its midpoint; S1's side spreads over S1, the other over the segments of c's
         * ancestors (a short S2 such as the sacrum band under the thighs would otherwise end
         * the blend in a seam at its far border). A sphere around the joint left the armpit's
         * part of the cut (further from the shoulder centre than R) a hard seam, so the torso
         * tore off the arm there when it was raised. */
        memset(side, 0, S);
        side[s1] = 1;
        for (int p = skel->joints[c].parent; p >= 0; p = skel->joints[p].parent)
            if (seg_of_joint[p] >= 0 && seg_of_joint[p] != s1)
                side[seg_of_joint[p]] = 2;
        uint32_t nreached = 0;
        h.n = 0;
        for (uint32_t e = 0; e < t.edge_count && !nomem; e++) {
            uint32_t u = t.edge_v[2 * e], w = t.edge_v[2 * e + 1];
            if (side[vs[u]] + side[vs[w]] != 3)
                continue;
            double half = 0.5 * hkp_v3_dist(pos + 3 * (size_t)u, pos + 3 * (size_t)w);
            for (int k = 0; k < 2; k++) {
                uint32_t x = k ? w : u;
                if (half < dist[x]) {
                    if (dist[x] == INFINITY)
                        reached[nreached++] = x;
                    dist[x] = half;
                    nomem = hkp_heap_push(&h, (hkp_heap_item){half, x, 0}) != 0;
                }
            }
        }
        while (h.n && !nomem) {
            hkp_heap_item it = hkp_heap_pop(&h);
            if (it.key > dist[it.v])
                continue;
            for (uint32_t k = ve_off[it.v]; k < ve_off[it.v + 1]; k++) {
                uint32_t e = ve[k];
                uint32_t u = t.edge_v[2 * e] + t.edge_v[2 * e + 1] - it.v;
                if (side[vs[u]] != side[vs[it.v]])
                    continue;
                double d = it.key + hkp_v3_dist(pos + 3 * (size_t)u, pos + 3 * (size_t)it.v);
                if (d >= R || d >= dist[u])
                    continue;
                if (dist[u] == INFINITY)
                    reached[nreached++] = u;
                dist[u] = d;
                if (hkp_heap_push(&h, (hkp_heap_item){d, u, 0})) {
                    nomem = 1;
                    break;
                }
            }
        }
        /* w_c = 0.5 on the cut, 1 at R inside S1, 0 at R inside S2 */
        for (uint32_t i = 0; i < nreached; i++) {
            uint32_t v = reached[i];
            double f = dist[v] / R;
            dist[v] = INFINITY;
            if (f >= 1)
                continue;
            if ((int)vs[v] == s1)
                hkp_vw_move(&vw[v], c, ja, 0.5 - 0.5 * f);
            else
            {
                double *g = hkp_vw_slot(&give[v], c);
                if (g)
                    *g += 0.5 - 0.5 * f;
            }
            (*blended)++;
        }
    }
    /* On the parent side of several cuts (the front of the sacrum between the thighs), the
     * joints across them share at most half of the vertex's own joint, so it stays dominant
     * on its own side of every cut. */
    for (uint32_t v = 0; v < vertex_count && !cancelled && !nomem; v++) {
        double sum = 0;
        for (uint32_t k = 0; k < give[v].n; k++)
            sum += give[v].w[k];
        double scale = sum > 0.5 ? 0.5 / sum : 1;
        for (uint32_t k = 0; k < give[v].n; k++)
            hkp_vw_move(&vw[v], (uint32_t)seg_joint[vs[v]], give[v].joint[k],
                        scale * give[v].w[k]);
    }
    int rc = cancelled || nomem ? 0 : hkp_vw_pack(vw, vertex_count, J, max_influences, out);
    free(pair);
    free(vw);
    free(give);
    free(dist);
    free(reached);
    free(side);
    free(ve_off);
    free(ve);
    free(h.a);
    hkp_topo_free(&t);
    if (nomem)
        return hkp_fail(diag, HK_ERR_NOMEM,
                        "out of memory for the distances to the segment cuts of %u vertices",
                        vertex_count);
    if (cancelled || (!rc && hkp_cancel_now(cancel)))
        return HK_ERR_CANCELLED;
    if (rc)
        return hkp_fail(diag, HK_ERR_NOMEM, "out of memory packing the weights of %u vertices",
                        vertex_count);
    return HK_OK;
}
