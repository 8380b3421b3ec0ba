/* Reference weights from MakeHuman's artist rig (see hk_wref.h). */
#include "hk_wref.h"

#include "hk_mesh_topo.h"
#include "hk_spatial.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int find_joint(const char *const *names, uint32_t n, const char *name)
{
    for (uint32_t j = 0; j < n; j++)
        if (!strcmp(names[j], name))
            return (int)j;
    return -1;
}

/* The body joint for an H-Anim joint name: itself, or its nearest H-Anim ancestor present. */
static int resolve_joint(const char *const *names, uint32_t n, const char *name)
{
    for (int guard = 0; name && guard < 16; guard++) {
        int j = find_joint(names, n, name);
        if (j >= 0)
            return j;
        const char *up = NULL;
        for (uint32_t k = 0; k < hkp_wref_parent_count; k++)
            if (!strcmp(hkp_wref_parents[k].joint, name))
                up = hkp_wref_parents[k].parent;
        name = up;
    }
    return -1;
}

void hkp_wref_bonemap_free(hkp_wref_bonemap *m)
{
    free(m->names);
    free(m->joint);
    memset(m, 0, sizeof *m);
}

int hkp_wref_map_bones(const hkp_json_doc *rig, const char *const *joint_names, uint32_t joint_count,
                      hkp_wref_bonemap *out, char *err, size_t n)
{
    memset(out, 0, sizeof *out);
    const hkp_json_node *bones = hkp_json_get(rig, hkp_json_root(rig), "bones");
    if (!bones || bones->type != HKP_JSON_OBJECT || !bones->count) {
        snprintf(err, n, "expected an object \"bones\" at the top level");
        return -1;
    }
    uint32_t nb = bones->count;
    out->count = nb;
    out->names = calloc(nb, sizeof *out->names);
    out->joint = malloc(nb * sizeof *out->joint);
    const char **parent = calloc(nb, sizeof *parent);
    if (!out->names || !out->joint || !parent) {
        free(parent);
        hkp_wref_bonemap_free(out);
        snprintf(err, n, "out of memory");
        return -2;
    }
    uint32_t i = 0;
    for (const hkp_json_node *b = hkp_json_first(rig, bones); b; b = hkp_json_next(rig, b), i++) {
        const char *name = hkp_json_key(rig, b);
        const hkp_json_node *p = hkp_json_get(rig, b, "parent");
        if (b->type != HKP_JSON_OBJECT || !p ||
            (p->type != HKP_JSON_STRING && p->type != HKP_JSON_NULL) || strlen(name) >= 64) {
            snprintf(err, n,
                     "line %u: bone \"%.60s\": expected an object with \"parent\" (a "
                     "bone name or null)",
                     b->line, name);
            free(parent);
            hkp_wref_bonemap_free(out);
            return -1;
        }
        snprintf(out->names[i], sizeof out->names[i], "%s", name);
        parent[i] = hkp_json_string(rig, p);
    }
    int rc = 0;
    for (i = 0; i < nb && !rc; i++) {
        const char *b = out->names[i];
        out->joint[i] = -1;
        /* walk up the rig to the first bone of the table; a cycle ends after nb steps */
        for (uint32_t step = 0; b && step <= nb; step++) {
            const char *jn = NULL;
            for (uint32_t k = 0; k < hkp_wref_anchor_count; k++)
                if (!strcmp(hkp_wref_anchors[k].bone, b))
                    jn = hkp_wref_anchors[k].joint;
            if (jn) {
                int j = resolve_joint(joint_names, joint_count, jn);
                if (j < 0) {
                    snprintf(err, n,
                             "bone \"%s\" belongs to joint %s, which the skeleton lacks "
                             "(and it has none of that joint's H-Anim ancestors)",
                             out->names[i], jn);
                    rc = -1;
                }
                out->joint[i] = j;
                break;
            }
            const char *up = NULL;
            for (uint32_t k = 0; k < nb; k++)
                if (!strcmp(out->names[k], b))
                    up = parent[k];
            b = up;
        }
        if (!rc && out->joint[i] < 0) {
            snprintf(err, n, "bone \"%s\": no ancestor in the rig is in the bone -> joint table",
                     out->names[i]);
            rc = -1;
        }
    }
    free(parent);
    if (rc)
        hkp_wref_bonemap_free(out);
    return rc;
}

int hkp_wref_base_weights(const hkp_json_doc *weights, const char *name, const hkp_wref_bonemap *map,
                         uint32_t joint_count, double *Wbase, char *err, size_t n)
{
    const uint32_t nv = HK_WREF_BASE_VERTICES;
    memset(Wbase, 0, (size_t)nv * joint_count * sizeof *Wbase);
    const hkp_json_node *obj = hkp_json_get(weights, hkp_json_root(weights), "weights");
    if (!obj || obj->type != HKP_JSON_OBJECT) {
        snprintf(err, n, "%s: expected an object \"weights\" at the top level", name);
        return -1;
    }
    for (const hkp_json_node *b = hkp_json_first(weights, obj); b; b = hkp_json_next(weights, b)) {
        const char *bone = hkp_json_key(weights, b);
        int j = -1;
        for (uint32_t k = 0; k < map->count; k++)
            if (!strcmp(map->names[k], bone))
                j = map->joint[k];
        if (j < 0) {
            snprintf(err, n, "%s: line %u: bone \"%.60s\" is not in the rig", name, b->line, bone);
            return -1;
        }
        if (b->type != HKP_JSON_ARRAY) {
            snprintf(err, n, "%s: line %u: bone \"%.60s\": expected an array of [vertex, weight]",
                     name, b->line, bone);
            return -1;
        }
        for (const hkp_json_node *e = hkp_json_first(weights, b); e;
             e = hkp_json_next(weights, e)) {
            const hkp_json_node *iv = hkp_json_index(weights, e, 0);
            const hkp_json_node *iw = hkp_json_index(weights, e, 1);
            if (e->type != HKP_JSON_ARRAY || e->count != 2 || iv->type != HKP_JSON_NUMBER ||
                iw->type != HKP_JSON_NUMBER) {
                snprintf(err, n, "%s: line %u: bone \"%.60s\": expected [vertex, weight]", name,
                         e->line, bone);
                return -1;
            }
            double v = iv->number, w = iw->number;
            if (!(v >= 0 && v < nv && v == floor(v)) || !(w >= 0 && w <= 1)) {
                snprintf(err, n,
                         "%s: line %u: bone \"%.60s\": [%.17g, %.17g]: expected a "
                         "vertex 0..%u and a weight in [0, 1]",
                         name, e->line, bone, v, w, nv - 1);
                return -1;
            }
            Wbase[(size_t)v * joint_count + (uint32_t)j] += w;
        }
    }
    for (uint32_t v = 0; v < nv; v++) {
        double *r = Wbase + (size_t)v * joint_count, s = 0;
        for (uint32_t j = 0; j < joint_count; j++)
            s += r[j];
        if (!(s > 0)) {
            snprintf(err, n, "%s: base-mesh vertex %u has no weight", name, v);
            return -1;
        }
        for (uint32_t j = 0; j < joint_count; j++)
            r[j] /= s;
    }
    return 0;
}

int hkp_wref_subdivided(const double *Wbase, uint32_t base_count, uint32_t joint_count,
                       uint32_t vertex_count, const uint32_t *tris, uint32_t tri_count, double *W,
                       char *err, size_t n)
{
    const uint32_t nb = base_count;
    const size_t nj = joint_count;
    if (vertex_count <= nb) {
        snprintf(err, n, "%u vertices: a once subdivided mesh of %u base vertices has more",
                 vertex_count, nb);
        return -1;
    }
    hkp_mesh_topo t;
    uint32_t bad = 0;
    int rc = hkp_topo_build(&t, vertex_count, tris, tri_count, &bad);
    if (rc) {
        if (rc == -1)
            snprintf(err, n, "triangle %u names a vertex past %u", bad, vertex_count);
        else
            snprintf(err, n, "out of memory");
        return rc;
    }
    /* vertex adjacency from the edge table */
    uint32_t *off = NULL, *nbr = NULL;
    uint8_t *kind = calloc(vertex_count, 1); /* 0 vertex point, 1 edge point, 2 face point */
    rc = -2;
    if (!kind || hkp_topo_vertex_edges(&t, &off, &nbr)) {
        snprintf(err, n, "out of memory");
        goto done;
    }
    for (uint32_t v = 0; v < vertex_count; v++)
        for (uint32_t k = off[v]; k < off[v + 1]; k++)
            nbr[k] = t.edge_v[2 * nbr[k]] + t.edge_v[2 * nbr[k] + 1] - v;
    rc = -1;
    for (uint32_t v = nb; v < vertex_count; v++) {
        uint32_t c = 0;
        for (uint32_t k = off[v]; k < off[v + 1]; k++)
            c += nbr[k] < nb;
        if (c != 2 && c != 4) {
            snprintf(err, n,
                     "vertex %u touches %u of the first %u vertices, expected 2 (an "
                     "edge point) or 4 (a face point): not a once Catmull-Clark "
                     "subdivided MakeHuman base mesh",
                     v, c, nb);
            goto done;
        }
        kind[v] = c == 4 ? 2 : 1;
    }
    for (uint32_t v = 0; v < nb; v++)
        for (uint32_t k = off[v]; k < off[v + 1]; k++)
            if (nbr[k] < nb) {
                snprintf(err, n,
                         "vertices %u and %u are both base-mesh vertices and joined by "
                         "an edge: not a once subdivided base mesh",
                         v, nbr[k]);
                goto done;
            }
    /* face points: mean of the quad's corners */
    for (uint32_t v = nb; v < vertex_count; v++) {
        if (kind[v] != 2)
            continue;
        double *r = W + (size_t)v * nj;
        memset(r, 0, nj * sizeof *r);
        for (uint32_t k = off[v]; k < off[v + 1]; k++)
            if (nbr[k] < nb)
                for (size_t j = 0; j < nj; j++)
                    r[j] += 0.25 * Wbase[(size_t)nbr[k] * nj + j];
    }
    /* edge points: (a + b + F1 + F2) / 4 */
    for (uint32_t v = nb; v < vertex_count; v++) {
        if (kind[v] != 1)
            continue;
        double *r = W + (size_t)v * nj;
        memset(r, 0, nj * sizeof *r);
        uint32_t faces = 0;
        for (uint32_t k = off[v]; k < off[v + 1]; k++) {
            const double *src = nbr[k] < nb         ? Wbase + (size_t)nbr[k] * nj
                                : kind[nbr[k]] == 2 ? W + (size_t)nbr[k] * nj
                                                    : NULL;
            if (!src)
                continue;
            faces += nbr[k] >= nb;
            for (size_t j = 0; j < nj; j++)
                r[j] += src[j];
        }
        if (faces != 2) {
            snprintf(err, n,
                     "edge point %u touches %u face points, expected 2: not a closed "
                     "once subdivided mesh",
                     v, faces);
            goto done;
        }
        for (size_t j = 0; j < nj; j++)
            r[j] *= 0.25;
    }
    /* vertex points: (Q + 2R + (n-3)S) / n, Q = mean of the face points, R = mean of the edge
     * midpoints (S + neighbour) / 2, the neighbours found through the edge points. */
    for (uint32_t v = 0; v < nb; v++) {
        double *r = W + (size_t)v * nj;
        const double *S = Wbase + (size_t)v * nj;
        uint32_t ne = 0, nf = 0;
        memset(r, 0, nj * sizeof *r);
        for (uint32_t k = off[v]; k < off[v + 1]; k++) {
            uint32_t u = nbr[k];
            if (kind[u] == 2) {
                nf++;
                continue;
            }
            ne++;
        }
        if (!ne || ne != nf) {
            snprintf(err, n,
                     "base vertex %u has %u edge points and %u face points around it, "
                     "expected as many of each",
                     v, ne, nf);
            goto done;
        }
        double val = ne;
        for (uint32_t k = off[v]; k < off[v + 1]; k++) {
            uint32_t u = nbr[k];
            if (kind[u] == 2) {
                for (size_t j = 0; j < nj; j++)
                    r[j] += W[(size_t)u * nj + j] / val; /* Q */
                continue;
            }
            uint32_t other = UINT32_MAX;
            for (uint32_t q = off[u]; q < off[u + 1]; q++)
                if (nbr[q] < nb && nbr[q] != v)
                    other = nbr[q];
            const double *O = Wbase + (size_t)other * nj;
            for (size_t j = 0; j < nj; j++)
                r[j] += 2.0 * 0.5 * (S[j] + O[j]) / val; /* 2R */
        }
        for (size_t j = 0; j < nj; j++)
            r[j] = (r[j] + (val - 3) * S[j]) / val;
    }
    /* the stencils are affine, so rows sum to 1; clamp the rounding noise below 0 */
    for (size_t k = 0; k < (size_t)vertex_count * nj; k++)
        if (W[k] < 1e-15)
            W[k] = 0;
    rc = 0;
done:
    hkp_topo_free(&t);
    free(off);
    free(nbr);
    free(kind);
    return rc;
}

int hkp_wref_transfer(const double *Wclean, uint32_t joint_count, const double *clean_positions,
                     uint32_t clean_vertex_count, const uint32_t *clean_tris,
                     uint32_t clean_tri_count, const double *query, uint32_t query_count, double *R,
                     double *dist_max, double *dist_mean, const hkp_cancel *cancel)
{
    *dist_max = *dist_mean = 0;
    if (!clean_tri_count)
        return -1;
    hkp_tri_index *ix =
        hkp_tri_index_build(clean_positions, clean_vertex_count, clean_tris, clean_tri_count);
    if (!ix)
        return -2;
    const size_t nj = joint_count;
    double sum = 0;
    for (uint32_t i = 0; i < query_count; i++) {
        if ((i & 4095) == 4095 && hkp_cancel_now(cancel)) {
            hkp_tri_index_free(ix);
            return HK_CORE_CANCELLED;
        }
        hkp_closest c;
        double *r = R + (size_t)i * nj;
        memset(r, 0, nj * sizeof *r);
        if (!hkp_tri_index_closest(ix, query + 3 * (size_t)i, INFINITY, &c)) {
            hkp_tri_index_free(ix);
            return -1;
        }
        const uint32_t *tr = clean_tris + 3 * (size_t)c.triangle;
        for (int k = 0; k < 3; k++)
            for (size_t j = 0; j < nj; j++)
                r[j] += c.bary[k] * Wclean[(size_t)tr[k] * nj + j];
        if (c.distance > *dist_max)
            *dist_max = c.distance;
        sum += c.distance;
    }
    *dist_mean = query_count ? sum / query_count : 0;
    hkp_tri_index_free(ix);
    return 0;
}

void hkp_wref_parts(const char *const *joint_names, const int32_t *parents, uint32_t joint_count,
                   uint8_t *part)
{
    static const char *const heads[4] = {"l_shoulder", "r_shoulder", "l_hip", "r_hip"};
    for (uint32_t j = 0; j < joint_count; j++) {
        part[j] = 0;
        int32_t a = (int32_t)j;
        for (uint32_t guard = 0; a >= 0 && guard <= joint_count; guard++) {
            int hit = 0;
            for (int h = 0; h < 4; h++)
                if (!strcmp(joint_names[a], heads[h])) {
                    part[j] = (uint8_t)(h + 1);
                    hit = 1;
                }
            if (hit)
                break;
            a = parents[a];
        }
    }
}

static uint32_t argmax(const double *r, uint32_t n)
{
    uint32_t b = 0;
    for (uint32_t j = 1; j < n; j++)
        if (r[j] > r[b])
            b = j;
    return b;
}

void hkp_wref_score(const double *W, const double *R, uint32_t vertex_count, uint32_t joint_count,
                   const uint8_t *part, hkp_wref_scores *s, uint32_t *confusion)
{
    memset(s, 0, sizeof *s);
    if (confusion)
        memset(confusion, 0, (size_t)joint_count * joint_count * sizeof *confusion);
    if (!vertex_count || !joint_count)
        return;
    double l1 = 0, leak = 0;
    uint64_t agree = 0, leaky = 0;
    for (uint32_t v = 0; v < vertex_count; v++) {
        const double *w = W + (size_t)v * joint_count, *r = R + (size_t)v * joint_count;
        unsigned inpart = 0; /* bit p: part p has reference weight here */
        double d = 0, lk = 0;
        for (uint32_t j = 0; j < joint_count; j++) {
            d += fabs(w[j] - r[j]);
            if (r[j] > 0)
                inpart |= 1u << part[j];
        }
        for (uint32_t j = 0; j < joint_count; j++)
            if (!(inpart & (1u << part[j])))
                lk += w[j];
        l1 += d;
        leak += lk;
        if (lk > s->leakage_max)
            s->leakage_max = lk;
        leaky += lk > 0.1;
        uint32_t dw = argmax(w, joint_count), dr = argmax(r, joint_count);
        agree += dw == dr;
        if (confusion)
            confusion[(size_t)dr * joint_count + dw]++;
    }
    s->l1_mean = l1 / vertex_count;
    s->dominant_agree = (double)agree / vertex_count;
    s->leakage_mean = leak / vertex_count;
    s->leakage_share = (double)leaky / vertex_count;
}
