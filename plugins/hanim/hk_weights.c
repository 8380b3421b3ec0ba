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
    /* edges between each pair of segments, and their midpoints */
    uint32_t S = segment_count;
    uint32_t *pair = calloc((size_t)S * S, sizeof *pair);
    double *mid = calloc((size_t)S * S * 3, sizeof *mid);
    hkp_vw *vw = calloc(vertex_count ? vertex_count : 1, sizeof *vw);
    if (!pair || !mid || !vw) {
        free(pair);
        free(mid);
        free(vw);
        hkp_topo_free(&t);
        return hkp_fail(diag, HK_ERR_NOMEM,
                        "out of memory for %u x %u segment pairs and %u vertex weights", S, S,
                        vertex_count);
    }
    for (uint32_t e = 0; e < t.edge_count; e++) {
        uint32_t a = t.edge_v[2 * e], b = t.edge_v[2 * e + 1];
        uint32_t sa = vs[a], sb = vs[b];
        if (sa == sb)
            continue;
        for (int k = 0; k < 2; k++) {
            size_t ix = k ? (size_t)sb * S + sa : (size_t)sa * S + sb;
            pair[ix]++;
            for (int c = 0; c < 3; c++)
                mid[3 * ix + c] += 0.5 * (pos[3 * (size_t)a + c] + pos[3 * (size_t)b + c]);
        }
    }
    for (uint32_t v = 0; v < vertex_count; v++) {
        vw[v].n = 1;
        vw[v].joint[0] = (uint32_t)seg_joint[vs[v]];
        vw[v].w[0] = 1;
    }
    int cancelled = 0;
    for (uint32_t c = 0; c < J; c++) {
        /* each joint is up to three passes over every vertex */
        if (hkp_cancel_now(cancel)) {
            cancelled = 1;
            break;
        }
        int s1 = seg_of_joint[c];
        if (skel->joints[c].parent < 0 || s1 < 0)
            continue;
        /* the segment across the cut: the one S1 shares most edges with, children excluded;
         * normally the parent joint's segment */
        int a = -1;
        uint32_t best = 0;
        for (uint32_t s = 0; s < S; s++) {
            int sj = seg_joint[s];
            if ((int)s == s1 || sj < 0 || skel->joints[sj].parent == (int)c)
                continue;
            if (pair[(size_t)s1 * S + s] > best) {
                best = pair[(size_t)s1 * S + s];
                a = (int)s;
            }
        }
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
        /* the cut: through the mean of the boundary edges, normal from the S2 side to S1 */
        size_t ix = (size_t)s1 * S + (uint32_t)a;
        double bp[3];
        hkp_v3_scale(bp, mid + 3 * ix, 1.0 / pair[ix]);
        double c1[3] = {0, 0, 0}, c2[3] = {0, 0, 0};
        uint32_t n1 = 0, n2 = 0;
        for (uint32_t v = 0; v < vertex_count; v++) {
            const double *p = pos + 3 * (size_t)v;
            if (hkp_v3_dist(p, cc) >= R)
                continue;
            if ((int)vs[v] == s1) {
                hkp_v3_add(c1, c1, p);
                n1++;
            } else if ((int)vs[v] == a) {
                hkp_v3_add(c2, c2, p);
                n2++;
            }
        }
        double nrm[3];
        if (n1 && n2) {
            hkp_v3_scale(c1, c1, 1.0 / n1);
            hkp_v3_scale(c2, c2, 1.0 / n2);
            hkp_v3_sub(nrm, c1, c2);
        } else {
            hkp_v3_sub(nrm, cc, skel->joints[skel->joints[c].parent].center);
        }
        if (hkp_v3_normalize(nrm) == 0)
            continue;
        for (uint32_t v = 0; v < vertex_count; v++) {
            const double *p = pos + 3 * (size_t)v;
            if (((int)vs[v] != s1 && (int)vs[v] != a) || hkp_v3_dist(p, cc) >= R)
                continue;
            double d[3];
            hkp_v3_sub(d, p, bp);
            double w = 0.5 + 0.5 * hkp_v3_dot(d, nrm) / R;
            w = w < 0 ? 0 : w > 1 ? 1 : w;
            if ((int)vs[v] == s1) {
                if (w < 0.5)
                    w = 0.5;
                hkp_vw_move(&vw[v], c, ja, 1.0 - w);
            } else {
                if (w > 0.5)
                    w = 0.5;
                hkp_vw_move(&vw[v], ja, c, w);
            }
            (*blended)++;
        }
    }
    int rc = cancelled ? 0 : hkp_vw_pack(vw, vertex_count, J, max_influences, out);
    free(pair);
    free(mid);
    free(vw);
    hkp_topo_free(&t);
    if (cancelled || (!rc && hkp_cancel_now(cancel)))
        return HK_ERR_CANCELLED;
    if (rc)
        return hkp_fail(diag, HK_ERR_NOMEM, "out of memory packing the weights of %u vertices",
                        vertex_count);
    return HK_OK;
}
