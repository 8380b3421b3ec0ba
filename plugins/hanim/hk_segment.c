/* segment.planes and segment.nearest: every vertex to exactly one H-Anim segment, then each
 * segment made one connected piece. */
#include "hk_hanim.h"

#include "hk_caesar.h"
#include "hk_geom.h"
#include "hk_mesh_topo.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double *hkp_sk(const hkp_skel *s, const char *name)
{
    for (uint32_t j = 0; j < s->count; j++)
        if (!strcmp(s->joints[j].name, name))
            return s->joints[j].center;
    return NULL;
}

static const double *hkp_lm(const hkp_seg_input *in, const char *name)
{
    for (uint32_t i = 0; i < in->lm_count; i++)
        if ((in->lm[i].flags & HK_LANDMARK_PRESENT) && !strcmp(in->lm[i].name, name))
            return in->lm[i].point;
    return NULL;
}

static void hkp_dir(double r[3], const double from[3], const double to[3])
{
    hkp_v3_sub(r, to, from);
    if (hkp_v3_normalize(r) == 0)
        hkp_v3_set(r, 0, 1, 0);
}

static hkp_plane *hkp_plane_add(hkp_planes *p, const char *name, const double pt[3],
                              const double nrm[3])
{
    if (p->count >= sizeof p->items / sizeof p->items[0])
        return NULL;
    hkp_plane *o = &p->items[p->count++];
    memset(o, 0, sizeof *o);
    snprintf(o->name, sizeof o->name, "%s", name);
    hkp_v3_copy(o->point, pt);
    hkp_v3_copy(o->normal, nrm);
    hkp_v3_normalize(o->normal);
    return o;
}

static const hkp_plane *hkp_plane_find(const hkp_planes *p, const char *name)
{
    for (uint32_t i = 0; i < p->count; i++)
        if (!strcmp(p->items[i].name, name) && !p->items[i].assign[0])
            return &p->items[i];
    return NULL;
}

static double hkp_sd(const hkp_plane *pl, const double p[3])
{
    double d[3];
    hkp_v3_sub(d, p, pl->point);
    return hkp_v3_dot(d, pl->normal);
}

hk_status hkp_planes_compute(const hkp_seg_input *in, hkp_planes *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    const hkp_skel *s = in->skel;
    static const char *const need[] = {"humanoid_root", "sacroiliac", "l_hip", "l_knee",
                                       "l_talocrural", "l_metatarsophalangeal_2", "r_hip",
                                       "r_knee", "r_talocrural", "r_metatarsophalangeal_2",
                                       "vl5", "skullbase", "l_shoulder", "l_elbow",
                                       "l_radiocarpal", "r_shoulder", "r_elbow",
                                       "r_radiocarpal"};
    for (size_t i = 0; i < sizeof need / sizeof need[0]; i++)
        if (!hkp_sk(s, need[i])) {
            hkp_errf(diag, "the skeleton has no joint '%s' (expected an H-Anim LOA-1 "
                             "skeleton from skeleton.landmarks)", need[i]);
            return HK_ERR_FAILED;
        }
    const double up[3] = {0, 1, 0};
    for (int side = 0; side < 2; side++) {
        const char *P = side ? "r_" : "l_";
        const char *L = side ? "Rt. " : "Lt. ";
        double lat = side ? -1.0 : 1.0;
        char nm[HK_NAME_MAX], nm2[HK_NAME_MAX];
#define HK_J(var, jn)                                                                          \
    snprintf(nm, sizeof nm, "%s%s", P, jn);                                                    \
    const double *var = hkp_sk(s, nm)
        HK_J(hip, "hip");
        HK_J(knee, "knee");
        HK_J(ankle, "talocrural");
        HK_J(mtp, "metatarsophalangeal_2");
        HK_J(sho, "shoulder");
        HK_J(elb, "elbow");
        HK_J(wri, "radiocarpal");
#undef HK_J
        double a[3], b[3], nrm[3];
        snprintf(nm, sizeof nm, "%ship", P);
        hkp_dir(a, hip, knee);
        hkp_plane_add(out, nm, hip, a);
        hkp_dir(b, knee, ankle);
        hkp_v3_add(nrm, a, b);
        snprintf(nm, sizeof nm, "%sknee", P);
        hkp_plane_add(out, nm, knee, nrm);
        snprintf(nm, sizeof nm, "%stalocrural", P);
        hkp_plane_add(out, nm, ankle, b);
        /* toes: a vertical plane across the ball of the foot */
        hkp_dir(a, ankle, mtp);
        a[1] = 0;
        if (hkp_v3_normalize(a) == 0)
            hkp_v3_set(a, 0, 0, 1);
        snprintf(nm, sizeof nm, "%smetatarsophalangeal_2", P);
        hkp_plane_add(out, nm, mtp, a);
        double ua[3], fa[3];
        hkp_dir(ua, sho, elb);
        hkp_dir(fa, elb, wri);
        snprintf(nm, sizeof nm, "%sshoulder", P);
        hkp_plane_add(out, nm, sho, ua);
        hkp_v3_add(nrm, ua, fa);
        snprintf(nm, sizeof nm, "%selbow", P);
        hkp_plane_add(out, nm, elb, nrm);
        snprintf(nm, sizeof nm, "%sradiocarpal", P);
        hkp_plane_add(out, nm, wri, fa);
        /* armpit: through the axillary folds, parallel to the upper arm, facing the arm */
        snprintf(nm, sizeof nm, "%sAxilla, Ant.", L);
        snprintf(nm2, sizeof nm2, "%sAxilla, Post.", L);
        const double *aa = hkp_lm(in, nm), *ap = hkp_lm(in, nm2);
        double pt[3];
        if (aa && ap) {
            hkp_v3_add(pt, aa, ap);
            hkp_v3_scale(pt, pt, 0.5);
            double fb[3];
            hkp_v3_sub(fb, ap, aa);
            hkp_v3_cross(nrm, fb, ua);
        } else {
            const double z[3] = {0, 0, 1};
            hkp_v3_cross(nrm, z, ua);
            hkp_v3_copy(pt, sho);
            pt[0] -= lat * 0.03 * s->stature;
        }
        if (hkp_v3_normalize(nrm) == 0)
            hkp_v3_set(nrm, lat, 0, 0);
        if (nrm[0] * lat < 0)
            hkp_v3_scale(nrm, nrm, -1);
        snprintf(nm, sizeof nm, "%sarmpit", P);
        hkp_plane_add(out, nm, pt, nrm);
        /* LOA 2 shoulder girdle: sagittal planes through the clavicle joints */
        const double lx[3] = {lat, 0, 0};
        snprintf(nm, sizeof nm, "%ssternoclavicular", P);
        const double *sc = hkp_sk(s, nm);
        if (sc)
            hkp_plane_add(out, nm, sc, lx);
        snprintf(nm, sizeof nm, "%sacromioclavicular", P);
        const double *ac = hkp_sk(s, nm);
        if (ac)
            hkp_plane_add(out, nm, ac, lx);
    }
    const char *spine[] = {"sacroiliac", "vl5", "vt10", "vt1", "vc7"};
    for (size_t i = 0; i < sizeof spine / sizeof spine[0]; i++) {
        const double *c = hkp_sk(s, spine[i]);
        if (c)
            hkp_plane_add(out, spine[i], c, up);
    }
    /* head: through skullbase and a point under the chin, so the jaw stays with the skull */
    const double *sb = hkp_sk(s, "skullbase");
    const double *sm = hkp_lm(in, "Supramenton");
    double hn[3] = {0, 1, 0};
    if (sm) {
        double d[3];
        hkp_v3_sub(d, sm, sb);
        d[1] -= 0.012 * s->stature;
        d[0] = 0;
        hkp_v3_set(hn, 0, d[2], -d[1]);
        if (hkp_v3_normalize(hn) == 0 || hn[1] <= 0.2)
            hkp_v3_set(hn, 0, 1, 0);
    }
    hkp_plane_add(out, "skullbase", sb, hn);
    const double *cr = hkp_lm(in, "Crotch");
    double cp[3];
    if (cr) {
        hkp_v3_copy(cp, cr);
    } else {
        hkp_v3_add(cp, hkp_sk(s, "l_hip"), hkp_sk(s, "r_hip"));
        hkp_v3_scale(cp, cp, 0.5);
    }
    const double lx[3] = {1, 0, 0};
    hkp_plane_add(out, "crotch", cp, lx);
    return HK_OK;
}

void hkp_planes_merge(hkp_planes *base, const hkp_planes *over)
{
    for (uint32_t i = 0; i < over->count; i++) {
        hkp_plane o1 = over->items[i];
        o1.from_file = 1;
        const hkp_plane *o = &o1;
        uint32_t k;
        for (k = 0; k < base->count; k++)
            if (!strcmp(base->items[k].name, o->name))
                break;
        if (k < base->count)
            base->items[k] = *o;
        else if (base->count < sizeof base->items / sizeof base->items[0])
            base->items[base->count++] = *o;
    }
}

void hkp_seg_names(const hkp_skel *s, hkp_seg_result *out)
{
    memset(out, 0, sizeof *out);
    out->segment_count = s->count;
    for (uint32_t j = 0; j < s->count; j++) {
        snprintf(out->names[j], HK_NAME_MAX, "%s", hkp_hanim_joints[s->joints[j].table].segment);
        out->joint[j] = (int)j;
    }
}

static int hkp_seg_setup(const hkp_seg_input *in, hkp_seg_result *out, hkp_diag *diag)
{
    hkp_seg_names(in->skel, out);
    out->vertex_segment = calloc(in->vertex_count ? in->vertex_count : 1, sizeof(uint32_t));
    if (!out->vertex_segment) {
        hkp_errf(diag, "out of memory for %u vertices", in->vertex_count);
        return -1;
    }
    return 0;
}

static int hkp_seg_of(const hkp_seg_result *r, const char *name)
{
    for (uint32_t i = 0; i < r->segment_count; i++)
        if (!strcmp(r->names[i], name))
            return (int)i;
    return -1;
}

void hkp_seg_result_free(hkp_seg_result *r)
{
    free(r->vertex_segment);
    r->vertex_segment = NULL;
}

/* ---- the plane rules as a decision tree ----------------------------------------------- */
typedef struct hkp_tb {
    hkp_seg_tree *t;
    const hkp_seg_result *r;
    int failed;
} hkp_tb;

static int hkp_tb_node(hkp_tb *b, const char *plane, int ge, int yes, int no, const char *seg)
{
    if (b->t->count >= sizeof b->t->nodes / sizeof b->t->nodes[0]) {
        b->failed = 1;
        return 0;
    }
    int i = (int)b->t->count++;
    hkp_seg_node *n = &b->t->nodes[i];
    memset(n, 0, sizeof *n);
    snprintf(n->plane, sizeof n->plane, "%s", plane ? plane : "");
    n->ge = ge;
    n->yes = yes;
    n->no = no;
    n->segment = -1;
    if (seg) {
        n->segment = hkp_seg_of(b->r, seg);
        b->failed |= n->segment < 0;
    }
    return i;
}

static int hkp_tb_leaf(hkp_tb *b, const char *side, const char *seg)
{
    char nm[HK_NAME_MAX];
    snprintf(nm, sizeof nm, "%s%s", side, seg);
    return hkp_tb_node(b, NULL, 0, -1, -1, nm);
}

/* plane > 0 (>= 0 with ge) ? yes : no, the plane named side + name */
static int hkp_tb_test(hkp_tb *b, const char *side, const char *name, int ge, int yes, int no)
{
    char nm[HK_NAME_MAX];
    snprintf(nm, sizeof nm, "%s%s", side, name);
    return hkp_tb_node(b, nm, ge, yes, no, NULL);
}

static int hkp_tb_arm(hkp_tb *b, const char *P)
{
    int up = hkp_tb_leaf(b, P, "upperarm"), fore = hkp_tb_leaf(b, P, "forearm");
    int hand = hkp_tb_leaf(b, P, "carpal");
    return hkp_tb_test(b, P, "radiocarpal", 0, hand, hkp_tb_test(b, P, "elbow", 0, fore, up));
}

static int hkp_tb_leg(hkp_tb *b, const char *P, int torso)
{
    int toes = hkp_tb_leaf(b, P, "tarsal_proximal_phalanx_2"), talus = hkp_tb_leaf(b, P, "talus");
    int foot = hkp_tb_test(b, P, "metatarsophalangeal_2", 0, toes, talus);
    int calf = hkp_tb_leaf(b, P, "calf"), thigh = hkp_tb_leaf(b, P, "thigh");
    int shank = hkp_tb_test(b, P, "knee", 0, calf, thigh);
    return hkp_tb_test(b, P, "hip", 0, hkp_tb_test(b, P, "talocrural", 0, foot, shank), torso);
}

static int hkp_tb_girdle(hkp_tb *b, const char *S, int t1)
{
    char nm[HK_NAME_MAX];
    int below = t1;
    snprintf(nm, sizeof nm, "%sclavicle", S);
    if (hkp_seg_of(b->r, nm) >= 0)
        below = hkp_tb_test(b, S, "sternoclavicular", 0, hkp_tb_leaf(b, S, "clavicle"), below);
    snprintf(nm, sizeof nm, "%sscapula", S);
    if (hkp_seg_of(b->r, nm) >= 0)
        below = hkp_tb_test(b, S, "acromioclavicular", 0, hkp_tb_leaf(b, S, "scapula"), below);
    return below;
}

hk_status hkp_seg_tree_build(const hkp_seg_result *r, hkp_seg_tree *t, hkp_diag *diag)
{
    memset(t, 0, sizeof *t);
    hkp_tb b = {t, r, 0};
    hkp_tb_node(&b, NULL, 0, -1, -1, NULL); /* node 0, the root, filled in last */
    /* torso, from the top down: skull, then the spine bands that exist */
    int torso = hkp_tb_leaf(&b, "", "sacrum");
    torso = hkp_tb_test(&b, "", "sacroiliac", 0, hkp_tb_leaf(&b, "", "pelvis"), torso);
    torso = hkp_tb_test(&b, "", "vl5", 0, hkp_tb_leaf(&b, "", "l5"), torso);
    if (hkp_seg_of(r, "t10") >= 0)
        torso = hkp_tb_test(&b, "", "vt10", 0, hkp_tb_leaf(&b, "", "t10"), torso);
    if (hkp_seg_of(r, "t1") >= 0) {
        int t1 = hkp_tb_leaf(&b, "", "t1");
        int gl = hkp_tb_girdle(&b, "l_", t1), gr = hkp_tb_girdle(&b, "r_", t1);
        torso = hkp_tb_test(&b, "", "vt1", 0, hkp_tb_node(&b, NULL, 1, gl, gr, NULL), torso);
    }
    if (hkp_seg_of(r, "c7") >= 0)
        torso = hkp_tb_test(&b, "", "vc7", 0, hkp_tb_leaf(&b, "", "c7"), torso);
    torso = hkp_tb_test(&b, "", "skullbase", 0, hkp_tb_leaf(&b, "", "skull"), torso);
    /* legs: the crotch plane picks the side, that side's hip plane leg or torso */
    int legs = hkp_tb_test(&b, "", "crotch", 1, hkp_tb_leg(&b, "l_", torso),
                          hkp_tb_leg(&b, "r_", torso));
    /* arms first: beyond the armpit and the shoulder plane; beyond both sides' (arms touching
     * each other), the subject's side of the midline decides */
    int armL = hkp_tb_arm(&b, "l_"), armR = hkp_tb_arm(&b, "r_");
    int onlyR = hkp_tb_test(&b, "r_", "armpit", 0, hkp_tb_test(&b, "r_", "shoulder", 0, armR, legs),
                           legs);
    int both = hkp_tb_node(&b, NULL, 1, armL, armR, NULL);
    int inL = hkp_tb_test(&b, "r_", "armpit", 0, hkp_tb_test(&b, "r_", "shoulder", 0, both, armL),
                         armL);
    int root = hkp_tb_test(&b, "l_", "armpit", 0, hkp_tb_test(&b, "l_", "shoulder", 0, inL, onlyR),
                          onlyR);
    if (b.failed) {
        hkp_errf(diag, "the plane rules need a segment this skeleton lacks, or too many nodes");
        return HK_ERR_FAILED;
    }
    t->nodes[0] = t->nodes[root];
    return HK_OK;
}

int hkp_seg_tree_classify(const hkp_seg_tree *t, const hkp_planes *pl, const double p[3])
{
    uint32_t i = 0;
    for (uint32_t steps = 0; steps <= t->count; steps++) {
        const hkp_seg_node *n = &t->nodes[i];
        if (n->segment >= 0)
            return n->segment;
        int yes;
        if (!n->plane[0]) {
            yes = p[0] >= 0;
        } else {
            const hkp_plane *q = hkp_plane_find(pl, n->plane);
            double d = q ? hkp_sd(q, p) : -1.0;
            yes = n->ge ? d >= 0 : d > 0;
        }
        int next = yes ? n->yes : n->no;
        if (next < 0 || (uint32_t)next >= t->count)
            return -1;
        i = (uint32_t)next;
    }
    return -1; /* a cycle: not a tree */
}

hk_status hkp_segment_planes(const hkp_seg_input *in, const hkp_planes *planes, hkp_seg_result *out,
                      hkp_diag *diag)
{
    if (hkp_seg_setup(in, out, diag))
        return HK_ERR_FAILED;
    hkp_seg_tree tree;
    if (hkp_seg_tree_build(out, &tree, diag)) {
        hkp_seg_result_free(out);
        return HK_ERR_FAILED;
    }
    for (uint32_t i = 0; i < planes->count; i++) {
        const hkp_plane *pl = &planes->items[i];
        if (pl->assign[0] && hkp_seg_of(out, pl->assign) < 0) {
            hkp_errf(diag, "plane '%s': assign: '%s' is not a segment of this skeleton",
                     pl->name, pl->assign);
            hkp_seg_result_free(out);
            return HK_ERR_FAILED;
        }
        for (uint32_t k = 0; k < pl->only_count; k++)
            if (hkp_seg_of(out, pl->only[k]) < 0) {
                hkp_errf(diag, "plane '%s': only: '%s' is not a segment of this skeleton",
                         pl->name, pl->only[k]);
                hkp_seg_result_free(out);
                return HK_ERR_FAILED;
            }
    }
    for (uint32_t v = 0; v < in->vertex_count; v++) {
        if ((v & 16383) == 16383 && hkp_cancel_now(in->cancel)) {
            hkp_seg_result_free(out);
            return HK_ERR_CANCELLED;
        }
        const double *p = in->positions + 3 * (size_t)v;
        int s = hkp_seg_tree_classify(&tree, planes, p);
        if (s < 0) {
            hkp_errf(diag, "vertex %u: no segment (internal)", v);
            hkp_seg_result_free(out);
            return HK_ERR_FAILED;
        }
        for (uint32_t i = 0; i < planes->count; i++) {
            const hkp_plane *pl = &planes->items[i];
            if (!pl->assign[0] || hkp_sd(pl, p) <= 0)
                continue;
            if (pl->radius > 0 && hkp_v3_dist(p, pl->point) > pl->radius)
                continue;
            int ok = pl->only_count == 0;
            for (uint32_t k = 0; k < pl->only_count && !ok; k++)
                ok = hkp_seg_of(out, pl->only[k]) == s;
            if (ok) {
                s = hkp_seg_of(out, pl->assign);
                out->override_moved++;
            }
        }
        out->vertex_segment[v] = (uint32_t)s;
    }
    if (hkp_segment_make_connected(in->tris, in->tri_count, in->vertex_count,
                                  out->segment_count, out->vertex_segment, &out->pieces_moved,
                                  &out->strays_moved)) {
        hkp_errf(diag, "out of memory in the connectivity pass");
        hkp_seg_result_free(out);
        return HK_ERR_FAILED;
    }
    /* the connectivity pass is about half of the work */
    if (hkp_cancel_now(in->cancel)) {
        hkp_seg_result_free(out);
        return HK_ERR_CANCELLED;
    }
    return HK_OK;
}

/* Unique undirected edges of the triangles (a < b), malloc'd. */
static uint32_t *hkp_edges(const uint32_t *tris, uint32_t tri_count, uint32_t vertex_count,
                          uint32_t *edge_count)
{
    *edge_count = 0; /* also on failure, so callers' counts are never read unset */
    hkp_mesh_topo t;
    if (hkp_topo_build(&t, vertex_count, tris, tri_count, NULL))
        return NULL;
    uint32_t *e = malloc(2 * (size_t)(t.edge_count ? t.edge_count : 1) * sizeof *e);
    if (e)
        memcpy(e, t.edge_v, 2 * (size_t)t.edge_count * sizeof *e);
    *edge_count = t.edge_count;
    hkp_topo_free(&t);
    return e;
}

int hkp_segment_pieces(const uint32_t *tris, uint32_t tri_count, uint32_t vertex_count,
                      uint32_t segment_count, const uint32_t *vs, uint32_t *counts)
{
    uint32_t ne;
    uint32_t *e = hkp_edges(tris, tri_count, vertex_count, &ne);
    uint32_t *par = malloc((size_t)(vertex_count ? vertex_count : 1) * sizeof *par);
    if (!e || !par) {
        free(e);
        free(par);
        return -1;
    }
    for (uint32_t v = 0; v < vertex_count; v++)
        par[v] = v;
    for (uint32_t i = 0; i < ne; i++)
        if (vs[e[2 * i]] == vs[e[2 * i + 1]])
            hkp_uf_union(par, e[2 * i], e[2 * i + 1]);
    memset(counts, 0, segment_count * sizeof *counts);
    for (uint32_t v = 0; v < vertex_count; v++)
        if (hkp_uf_find(par, v) == v)
            counts[vs[v]]++;
    free(e);
    free(par);
    return 0;
}

int hkp_segment_make_connected(const uint32_t *tris, uint32_t tri_count, uint32_t vertex_count,
                              uint32_t segment_count, uint32_t *vs, uint32_t *pieces_moved,
                              uint32_t *vertices_moved)
{
    *pieces_moved = *vertices_moved = 0;
    if (!vertex_count)
        return 0;
    uint32_t ne;
    uint32_t *e = hkp_edges(tris, tri_count, vertex_count, &ne);
    uint32_t *par = malloc((size_t)vertex_count * sizeof *par);
    uint32_t *comp = malloc((size_t)vertex_count * sizeof *comp);
    uint32_t *size = malloc((size_t)vertex_count * sizeof *size);
    uint32_t *best = malloc((size_t)vertex_count * sizeof *best); /* piece is its group's largest */
    uint32_t *votes = calloc((size_t)vertex_count, sizeof *votes);
    int rc = -1;
    if (!e || !par || !comp || !size || !best || !votes)
        goto done;
    /* mesh components */
    for (uint32_t v = 0; v < vertex_count; v++)
        comp[v] = v;
    for (uint32_t i = 0; i < ne; i++)
        hkp_uf_union(comp, e[2 * i], e[2 * i + 1]);
    for (uint32_t v = 0; v < vertex_count; v++)
        comp[v] = hkp_uf_find(comp, v);
    for (int iter = 0; iter < 64; iter++) {
        for (uint32_t v = 0; v < vertex_count; v++) {
            par[v] = v;
            size[v] = 0;
        }
        for (uint32_t i = 0; i < ne; i++)
            if (vs[e[2 * i]] == vs[e[2 * i + 1]])
                hkp_uf_union(par, e[2 * i], e[2 * i + 1]);
        for (uint32_t v = 0; v < vertex_count; v++)
            size[hkp_uf_find(par, v)]++;
        /* best[piece root] = 1 when it is the largest piece of its (mesh component, segment) */
        typedef struct {
            uint32_t comp, seg, piece, size;
        } hkp_pc;
        uint32_t np = 0;
        for (uint32_t v = 0; v < vertex_count; v++)
            if (par[v] == v)
                np++;
        hkp_pc *pcs = malloc((size_t)np * sizeof *pcs);
        if (!pcs)
            goto done;
        np = 0;
        for (uint32_t v = 0; v < vertex_count; v++)
            if (par[v] == v)
                pcs[np++] = (hkp_pc){comp[v], vs[v], v, size[v]};
        /* sort by (comp, seg, size desc, piece) */
        for (uint32_t gap = np / 2; gap > 0; gap /= 2)
            for (uint32_t i = gap; i < np; i++) {
                hkp_pc x = pcs[i];
                uint32_t j = i;
                while (j >= gap) {
                    hkp_pc *y = &pcs[j - gap];
                    int less = x.comp != y->comp   ? x.comp < y->comp
                               : x.seg != y->seg   ? x.seg < y->seg
                               : x.size != y->size ? x.size > y->size
                                                   : x.piece < y->piece;
                    if (!less)
                        break;
                    pcs[j] = *y;
                    j -= gap;
                }
                pcs[j] = x;
            }
        for (uint32_t i = 0; i < np; i++)
            best[pcs[i].piece] = i == 0 || pcs[i].comp != pcs[i - 1].comp ||
                                 pcs[i].seg != pcs[i - 1].seg;
        free(pcs);
        /* strays vote for their neighbours' segments; the winner takes the whole piece */
        uint32_t changed = 0;
        uint32_t *vote_seg = malloc((size_t)vertex_count * sizeof *vote_seg);
        uint32_t *cnt = calloc((size_t)segment_count * 1, sizeof *cnt);
        if (!vote_seg || !cnt) {
            free(vote_seg);
            free(cnt);
            goto done;
        }
        /* per stray piece: edges to each segment; pieces are processed one at a time by
         * bucketing edges by piece root */
        uint32_t *off = calloc((size_t)vertex_count + 1, sizeof *off);
        uint32_t *lst = malloc(2 * (size_t)(ne ? ne : 1) * sizeof *lst);
        if (!off || !lst) {
            free(vote_seg);
            free(cnt);
            free(off);
            free(lst);
            goto done;
        }
        for (uint32_t i = 0; i < ne; i++) {
            uint32_t a = e[2 * i], b = e[2 * i + 1];
            if (vs[a] == vs[b])
                continue;
            uint32_t ra = hkp_uf_find(par, a), rb = hkp_uf_find(par, b);
            if (!best[ra])
                off[ra + 1]++;
            if (!best[rb])
                off[rb + 1]++;
        }
        for (uint32_t v = 0; v < vertex_count; v++)
            off[v + 1] += off[v];
        memset(votes, 0, (size_t)vertex_count * sizeof *votes);
        for (uint32_t i = 0; i < ne; i++) {
            uint32_t a = e[2 * i], b = e[2 * i + 1];
            if (vs[a] == vs[b])
                continue;
            uint32_t ra = hkp_uf_find(par, a), rb = hkp_uf_find(par, b);
            if (!best[ra])
                lst[off[ra] + votes[ra]++] = vs[b];
            if (!best[rb])
                lst[off[rb] + votes[rb]++] = vs[a];
        }
        for (uint32_t v = 0; v < vertex_count; v++) {
            vote_seg[v] = UINT32_MAX;
            if (par[v] != v || best[v] || off[v + 1] == off[v])
                continue;
            for (uint32_t k = off[v]; k < off[v + 1]; k++)
                cnt[lst[k]]++;
            uint32_t win = UINT32_MAX, wc = 0;
            for (uint32_t k = off[v]; k < off[v + 1]; k++) {
                uint32_t s = lst[k];
                if (cnt[s] > wc || (cnt[s] == wc && s < win)) {
                    wc = cnt[s];
                    win = s;
                }
            }
            for (uint32_t k = off[v]; k < off[v + 1]; k++)
                cnt[lst[k]] = 0;
            vote_seg[v] = win;
            (*pieces_moved)++;
            changed++;
        }
        for (uint32_t v = 0; v < vertex_count; v++) {
            uint32_t r = hkp_uf_find(par, v);
            if (vote_seg[r] != UINT32_MAX) {
                vs[v] = vote_seg[r];
                (*vertices_moved)++;
            }
        }
        free(vote_seg);
        free(cnt);
        free(off);
        free(lst);
        if (!changed)
            break;
    }
    rc = 0;
done:
    free(e);
    free(par);
    free(comp);
    free(size);
    free(best);
    free(votes);
    return rc;
}

/* ---- segment.nearest --------------------------------------------------------------------- */
static double hkp_seg_dist(const double p[3], const double a[3], const double b[3])
{
    double ab[3], ap[3];
    hkp_v3_sub(ab, b, a);
    hkp_v3_sub(ap, p, a);
    double l2 = hkp_v3_len2(ab);
    double t = l2 > 0 ? hkp_v3_dot(ap, ab) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    double q[3];
    hkp_v3_madd(q, a, ab, t);
    return hkp_v3_dist(p, q);
}

int hkp_heap_push(hkp_heap *h, hkp_heap_item it)
{
    if (h->n == h->cap) {
        size_t nc = h->cap ? 2 * h->cap : 1024;
        hkp_heap_item *na = realloc(h->a, nc * sizeof *na);
        if (!na)
            return -1;
        h->a = na;
        h->cap = nc;
    }
    size_t i = h->n++;
    while (i > 0) {
        size_t p = (i - 1) / 2;
        if (h->a[p].key <= it.key)
            break;
        h->a[i] = h->a[p];
        i = p;
    }
    h->a[i] = it;
    return 0;
}

hkp_heap_item hkp_heap_pop(hkp_heap *h)
{
    hkp_heap_item top = h->a[0], last = h->a[--h->n];
    size_t i = 0;
    for (;;) {
        size_t c = 2 * i + 1;
        if (c >= h->n)
            break;
        if (c + 1 < h->n && h->a[c + 1].key < h->a[c].key)
            c++;
        if (h->a[c].key >= last.key)
            break;
        h->a[i] = h->a[c];
        i = c;
    }
    if (h->n)
        h->a[i] = last;
    return top;
}

static int hkp_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

hk_status hkp_segment_nearest(const hkp_seg_input *in, hkp_seg_result *out, hkp_diag *diag)
{
    if (hkp_seg_setup(in, out, diag))
        return HK_ERR_FAILED;
    const hkp_skel *s = in->skel;
    uint32_t S = out->segment_count, V = in->vertex_count;
    double bone[HK_HANIM_MAX_JOINTS][2][3];
    for (uint32_t j = 0; j < S; j++) {
        const hkp_skel_joint *J = &s->joints[j];
        hkp_v3_copy(bone[j][0], J->center);
        int child = -1;
        int midline = !(J->name[1] == '_' && (J->name[0] == 'l' || J->name[0] == 'r'));
        for (uint32_t k = j + 1; k < S && child < 0; k++)
            if (s->joints[k].parent == (int)j) {
                const char *cn = s->joints[k].name;
                int cmid = !(cn[1] == '_' && (cn[0] == 'l' || cn[0] == 'r'));
                if (!midline || cmid)
                    child = (int)k;
            }
        if (child >= 0) {
            hkp_v3_copy(bone[j][1], s->joints[child].center);
        } else if (!strcmp(J->name, "skullbase")) {
            hkp_v3_set(bone[j][1], J->center[0], s->stature - 0.06 * s->stature / 1.7,
                      J->center[2]);
        } else if (J->parent >= 0) {
            /* hands and toes: extend the parent bone */
            double d[3];
            hkp_v3_sub(d, J->center, s->joints[J->parent].center);
            double f = strstr(J->name, "metatarso") ? 0.3 : 0.6;
            if (strstr(J->name, "metatarso"))
                d[1] = 0;
            hkp_v3_madd(bone[j][1], J->center, d, f);
        } else {
            hkp_v3_copy(bone[j][1], J->center);
        }
    }
    double *radius = malloc(S * sizeof *radius);
    double *tmp = malloc((size_t)(V ? V : 1) * sizeof *tmp);
    uint32_t *near = malloc((size_t)(V ? V : 1) * sizeof *near);
    uint8_t *done = calloc(V ? V : 1, 1);
    uint32_t ne = 0;
    uint32_t *e = hkp_edges(in->tris, in->tri_count, V, &ne);
    uint32_t *off = calloc((size_t)V + 1, sizeof *off);
    uint32_t *adj = malloc(2 * (size_t)(ne ? ne : 1) * sizeof *adj);
    hkp_heap h = {0};
    int rc = -1;
    if (!radius || !tmp || !near || !done || !e || !off || !adj) {
        hkp_errf(diag, "out of memory for %u vertices", V);
        goto done;
    }
    for (uint32_t v = 0; v < V; v++) {
        const double *p = in->positions + 3 * (size_t)v;
        double bd = INFINITY;
        for (uint32_t j = 0; j < S; j++) {
            double d = hkp_seg_dist(p, bone[j][0], bone[j][1]);
            if (d < bd) {
                bd = d;
                near[v] = j;
            }
        }
    }
    /* typical radius of each segment: median distance of its nearest vertices to its bone */
    for (uint32_t j = 0; j < S; j++) {
        uint32_t c = 0;
        for (uint32_t v = 0; v < V; v++)
            if (near[v] == j)
                tmp[c++] = hkp_seg_dist(in->positions + 3 * (size_t)v, bone[j][0], bone[j][1]);
        if (c) {
            qsort(tmp, c, sizeof *tmp, hkp_cmp_double);
            radius[j] = tmp[c / 2] > 1e-3 ? tmp[c / 2] : 1e-3;
        } else {
            radius[j] = 0.05;
        }
    }
    /* nearest by normalised distance, then grow regions from the confident vertices */
    for (uint32_t v = 0; v < V; v++) {
        const double *p = in->positions + 3 * (size_t)v;
        double bd = INFINITY;
        for (uint32_t j = 0; j < S; j++) {
            double d = hkp_seg_dist(p, bone[j][0], bone[j][1]) / radius[j];
            if (d < bd) {
                bd = d;
                near[v] = j;
            }
        }
        tmp[v] = bd;
    }
    for (uint32_t i = 0; i < ne; i++) {
        off[e[2 * i] + 1]++;
        off[e[2 * i + 1] + 1]++;
    }
    for (uint32_t v = 0; v < V; v++)
        off[v + 1] += off[v];
    {
        uint32_t *fill = calloc((size_t)(V ? V : 1), sizeof *fill);
        if (!fill) {
            hkp_errf(diag, "out of memory");
            goto done;
        }
        for (uint32_t i = 0; i < ne; i++) {
            uint32_t a = e[2 * i], b = e[2 * i + 1];
            adj[off[a] + fill[a]++] = b;
            adj[off[b] + fill[b]++] = a;
        }
        free(fill);
    }
    for (uint32_t v = 0; v < V; v++)
        if (tmp[v] < 1.0 && hkp_heap_push(&h, (hkp_heap_item){tmp[v], v, near[v]})) {
            hkp_errf(diag, "out of memory");
            goto done;
        }
    while (h.n) {
        hkp_heap_item it = hkp_heap_pop(&h);
        if (done[it.v])
            continue;
        done[it.v] = 1;
        out->vertex_segment[it.v] = it.s;
        for (uint32_t k = off[it.v]; k < off[it.v + 1]; k++) {
            uint32_t u = adj[k];
            if (done[u])
                continue;
            double d = hkp_seg_dist(in->positions + 3 * (size_t)u, bone[it.s][0],
                                   bone[it.s][1]) /
                       radius[it.s];
            if (hkp_heap_push(&h, (hkp_heap_item){d, u, it.s})) {
                hkp_errf(diag, "out of memory");
                goto done;
            }
        }
    }
    for (uint32_t v = 0; v < V; v++)
        if (!done[v])
            out->vertex_segment[v] = near[v];
    if (hkp_segment_make_connected(in->tris, in->tri_count, V, S, out->vertex_segment,
                                  &out->pieces_moved, &out->strays_moved)) {
        hkp_errf(diag, "out of memory in the connectivity pass");
        goto done;
    }
    rc = 0;
done:
    free(radius);
    free(tmp);
    free(near);
    free(done);
    free(e);
    free(off);
    free(adj);
    free(h.a);
    if (rc)
        hkp_seg_result_free(out);
    return hkp_status_of(rc, HK_ERR_FAILED);
}
