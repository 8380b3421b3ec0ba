/* The hanim cores on the synthetic body: rules, fallbacks, rule independence, segmentation
 * (one segment per vertex, connected), plane overrides, weights and a CPU skinning pose. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hanim_testbody.h"
#include "hk_geom.h"
#include "hk_mesh_topo.h"
#include "hk_testutil.h"
#include "hkp_json.h"

#define ASSERT_NEAR(a, b, eps) assert_true(fabs((double)(a) - (double)(b)) <= (eps))

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct fx {
    tb_body b;
    hkp_skel skel;
} fx;

/* Weights with room for per_vertex entries per vertex, as a stage wrapper gets from the host. */
static hk_weights weights_room(uint32_t joints, uint32_t vertices, uint32_t per_vertex)
{
    uint32_t cap = vertices * per_vertex;
    hk_weights w = {sizeof(hk_weights), joints, vertices, cap,
                    calloc((size_t)joints + 1, sizeof(uint32_t)),
                    malloc((cap ? cap : 1) * sizeof(uint32_t)),
                    malloc((cap ? cap : 1) * sizeof(float))};
    assert_non_null(w.joint_offset);
    assert_non_null(w.vertex_index);
    assert_non_null(w.weight);
    return w;
}

static void weights_free(hk_weights *w)
{
    free(w->joint_offset);
    free(w->vertex_index);
    free(w->weight);
}

static int setup(void **state)
{
    fx *f = calloc(1, sizeof *f);
    if (!f || tb_make(&f->b, 40000))
        return -1;
    hkp_rules r;
    hkp_diag err = {{0}, NULL, NULL};
    if (hkp_rules_parse(hkp_hanim_joints_default_tsv, "default", &r, &err)) {
        fprintf(stderr, "%s\n", err.err);
        return -1;
    }
    hkp_skel_params p = {0, 0.01};
    const hk_mesh *s = f->b.synth.mesh;
    int rc = hkp_skeleton_from_rules(&r, f->b.lm, HK_CAESAR_LANDMARK_COUNT, s->positions,
                                    s->vertex_count, s->triangles, s->triangle_count, &p,
                                    &f->skel, &err);
    hkp_rules_free(&r);
    if (rc) {
        fprintf(stderr, "%s\n", err.err);
        return -1;
    }
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fx *f = *state;
    tb_free(&f->b);
    free(f);
    return 0;
}

static const double *joint(const hkp_skel *s, const char *name)
{
    for (uint32_t j = 0; j < s->count; j++)
        if (!strcmp(s->joints[j].name, name))
            return s->joints[j].center;
    return NULL;
}

static void test_skeleton_loa1(void **state)
{
    fx *f = *state;
    const hkp_skel *s = &f->skel;
    assert_int_equal(s->count, 18);
    assert_int_equal(s->loa, 1);
    assert_int_equal(s->joints[0].parent, -1);
    for (uint32_t j = 1; j < s->count; j++) {
        assert_true(s->joints[j].parent >= 0);
        assert_true(s->joints[j].parent < (int)j);
    }
    /* hierarchy facts from hanim_joints.tsv */
    for (uint32_t j = 0; j < s->count; j++)
        if (!strcmp(s->joints[j].name, "skullbase") || !strcmp(s->joints[j].name, "l_shoulder"))
            assert_string_equal(s->joints[s->joints[j].parent].name, "vl5");
    const hk_mesh *b = f->b.synth.mesh;
    for (uint32_t j = 0; j < s->count; j++) {
        double w = hkp_winding_number(b->positions, b->triangles, b->triangle_count,
                                     s->joints[j].center);
        if (w < 0.5)
            print_message("%s winding %.2f (pushed %.1f mm)\n", s->joints[j].name, w,
                          s->joints[j].pushed * 1e3);
    }
    /* plausible anatomy: left joints at +x, knees between hips and ankles */
    assert_true(joint(s, "l_hip")[0] > joint(s, "r_hip")[0]);
    assert_true(joint(s, "l_knee")[1] < joint(s, "l_hip")[1]);
    assert_true(joint(s, "l_knee")[1] > joint(s, "l_talocrural")[1]);
    assert_true(joint(s, "skullbase")[1] > joint(s, "l_shoulder")[1]);
    assert_true(joint(s, "l_elbow")[1] < joint(s, "l_shoulder")[1]);
}

static void test_loa2(void **state)
{
    fx *f = *state;
    hkp_rules r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_rules_parse(hkp_hanim_joints_default_tsv, "d", &r, &err), 0);
    hkp_skel_params p = {1, 0.01};
    hkp_skel s;
    assert_int_equal(hkp_skeleton_from_rules(&r, f->b.lm, HK_CAESAR_LANDMARK_COUNT, NULL, 0, NULL,
                                            0, &p, &s, &err),
                     0);
    hkp_rules_free(&r);
    assert_int_equal(s.count, 25);
    assert_int_equal(s.loa, 2);
    int sb = -1, vc7 = -1, ls = -1, lac = -1;
    for (uint32_t j = 0; j < s.count; j++) {
        if (!strcmp(s.joints[j].name, "skullbase"))
            sb = (int)j;
        if (!strcmp(s.joints[j].name, "vc7"))
            vc7 = (int)j;
        if (!strcmp(s.joints[j].name, "l_shoulder"))
            ls = (int)j;
        if (!strcmp(s.joints[j].name, "l_acromioclavicular"))
            lac = (int)j;
    }
    assert_int_equal(s.joints[sb].parent, vc7);
    assert_int_equal(s.joints[ls].parent, lac);
}

static hkp_skel run_rules(const char *text, tb_body *b)
{
    hkp_rules r;
    hkp_diag err = {{0}, NULL, NULL};
    int rc = hkp_rules_parse(text, "test", &r, &err);
    if (rc)
        print_error("%s\n", err.err);
    assert_int_equal(rc, 0);
    hkp_skel_params p = {0, 0.01};
    hkp_skel s;
    rc = hkp_skeleton_from_rules(&r, b->lm, HK_CAESAR_LANDMARK_COUNT, NULL, 0, NULL, 0, &p, &s,
                                &err);
    if (rc)
        print_error("%s\n", err.err);
    assert_int_equal(rc, 0);
    hkp_rules_free(&r);
    return s;
}

static char *with_prefix(const char *row)
{
    size_t n = strlen(row) + strlen(hkp_hanim_joints_default_tsv) + 2;
    char *t = malloc(n);
    snprintf(t, n, "%s\n%s", row, hkp_hanim_joints_default_tsv);
    return t;
}

/* A rule file is data: a rule that moves l_knee 5 cm moves it exactly 5 cm. */
static void test_rule_independence(void **state)
{
    fx *f = *state;
    hkp_skel a = run_rules(hkp_hanim_joints_default_tsv, &f->b);
    char *tb = with_prefix("l_knee\t0.5 Lt. Femoral Lateral Epicn + 0.5 Lt. Femoral Medial "
                           "Epicn\t1\t0\t0\t0");
    char *tc = with_prefix("l_knee\t0.5 Lt. Femoral Lateral Epicn + 0.5 Lt. Femoral Medial "
                           "Epicn\t1\t0\t0.05\t0");
    hkp_skel b = run_rules(tb, &f->b), c = run_rules(tc, &f->b);
    free(tb);
    free(tc);
    const double *ka = joint(&a, "l_knee"), *kb = joint(&b, "l_knee"), *kc = joint(&c, "l_knee");
    assert_true(hkp_v3_dist(ka, kb) > 1e-3); /* the calibrated offsets are gone */
    ASSERT_NEAR(kc[1] - kb[1], 0.05, 1e-12);
    ASSERT_NEAR(kc[0], kb[0], 1e-12);
    ASSERT_NEAR(kc[2], kb[2], 1e-12);
    ASSERT_NEAR(hkp_v3_dist(kb, kc), 0.05, 1e-12);
    for (uint32_t j = 0; j < b.count; j++)
        if (strcmp(b.joints[j].name, "l_knee"))
            assert_true(hkp_v3_dist(b.joints[j].center, c.joints[j].center) < 1e-12);
    /* the original rules: hip = mean of trochanterion and crotch, exactly */
    hkp_skel o = run_rules(hkp_hanim_joints_original_tsv, &f->b);
    int tr = hkp_caesar_landmark_index("Lt. Trochanterion"), cr = hkp_caesar_landmark_index("Crotch");
    for (int k = 0; k < 3; k++)
        ASSERT_NEAR(joint(&o, "l_hip")[k],
                            0.5 * (f->b.lm[tr].point[k] + f->b.lm[cr].point[k]), 1e-12);
}

static void test_fallback(void **state)
{
    fx *f = *state;
    tb_body b = f->b; /* shallow copy: only the landmark flags change */
    int i = hkp_caesar_landmark_index("Lt. Femoral Lateral Epicn");
    int t = hkp_caesar_landmark_index("Rt. Tragion");
    b.lm[i].flags = 0;
    b.lm[t].flags = 0;
    hkp_skel full = run_rules(hkp_hanim_joints_default_tsv, &f->b);
    hkp_skel s = run_rules(hkp_hanim_joints_default_tsv, &b);
    assert_int_equal(s.fallbacks, 2);
    assert_true(hkp_v3_dist(joint(&s, "l_knee"), joint(&full, "l_knee")) < 0.04);
    assert_true(hkp_v3_dist(joint(&s, "skullbase"), joint(&full, "skullbase")) < 0.04);
    /* the original rules have no knee fallback: a clear error naming the joint */
    hkp_rules r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_rules_parse(hkp_hanim_joints_original_tsv, "joints_original.tsv", &r, &err),
                     0);
    hkp_skel_params p = {0, 0.01};
    hkp_skel x;
    assert_int_equal(hkp_skeleton_from_rules(&r, b.lm, HK_CAESAR_LANDMARK_COUNT, NULL, 0, NULL, 0,
                                            &p, &x, &err),
                     HK_ERR_FAILED);
    hkp_rules_free(&r);
    HK_ASSERT_CONTAINS(err.err, "l_knee");
    HK_ASSERT_CONTAINS(err.err, "joints_original.tsv");
}

static void test_rule_errors(void **state)
{
    (void)state;
    hkp_rules r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_rules_parse("# c\nl_knee\t1 Lt. Nowhere\t1\t0\t0\t0\n", "r.tsv", &r, &err),
                     HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "r.tsv:2");
    HK_ASSERT_CONTAINS(err.err, "Lt. Nowhere");
    assert_int_equal(hkp_rules_parse("l_knee\t1 Lt. ASIS\t1\t0\t0\n", "r.tsv", &r, &err),
                     HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "r.tsv:1: expected 6");
    assert_int_equal(hkp_rules_parse("l_kne\t1 Lt. ASIS\t1\t0\t0\t0\n", "r.tsv", &r, &err),
                     HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "l_kne");
    assert_int_equal(hkp_rules_parse("l_knee\t0.4 Lt. ASIS\t1\t0\t0\t0\n", "r.tsv", &r, &err),
                     HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "sum to");
    assert_int_equal(hkp_rules_parse("l_knee\t1 Lt. ASIS\tbig\t0\t0\t0\n", "r.tsv", &r, &err),
                     HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "scale");
}

static hkp_seg_input seg_input(fx *f)
{
    const hk_mesh *b = f->b.synth.mesh;
    hkp_seg_input in = {b->positions, b->vertex_count, b->triangles, b->triangle_count, &f->skel,
                       f->b.lm, HK_CAESAR_LANDMARK_COUNT, NULL};
    return in;
}

static int seg_index(const hkp_seg_result *r, const char *name)
{
    for (uint32_t s = 0; s < r->segment_count; s++)
        if (!strcmp(r->names[s], name))
            return (int)s;
    return -1;
}

static void check_segmentation(const hkp_seg_input *in, const hkp_seg_result *r)
{
    assert_int_equal(r->segment_count, 18);
    uint32_t cnt[HK_HANIM_MAX_JOINTS] = {0};
    for (uint32_t v = 0; v < in->vertex_count; v++) {
        assert_true(r->vertex_segment[v] < r->segment_count);
        cnt[r->vertex_segment[v]]++;
    }
    /* the mesh is one piece, so every segment must be one piece */
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, in->vertex_count, in->tris, in->tri_count, NULL), 0);
    uint32_t *tc = malloc(in->tri_count * sizeof *tc);
    uint32_t nc = hkp_topo_components(&t, HK_TOPO_BY_EDGE, tc);
    free(tc);
    hkp_topo_free(&t);
    uint32_t pieces[HK_HANIM_MAX_JOINTS];
    assert_int_equal(hkp_segment_pieces(in->tris, in->tri_count, in->vertex_count,
                                       r->segment_count, r->vertex_segment, pieces),
                     0);
    for (uint32_t s = 0; s < r->segment_count; s++) {
        assert_true(cnt[s] > 20);
        if (nc == 1)
            assert_int_equal(pieces[s], 1);
    }
}

/* The plane rules as data (hkp_seg_tree), for LOA 1 and 2: every leaf is a segment of the
 * skeleton and every segment a leaf, every test names a plane hkp_planes_compute makes, no
 * path revisits a node; and write_rules' JSON carries the same tree and segmentation. */
static int tree_depth(const hkp_seg_tree *t, int i, int depth)
{
    assert_true(i >= 0 && (uint32_t)i < t->count && depth < 64);
    const hkp_seg_node *n = &t->nodes[i];
    if (n->segment >= 0)
        return depth;
    int a = tree_depth(t, n->yes, depth + 1), b = tree_depth(t, n->no, depth + 1);
    return a > b ? a : b;
}

static void check_tree(hkp_seg_input *in)
{
    hkp_seg_result names;
    hkp_seg_names(in->skel, &names);
    hkp_seg_tree t;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_seg_tree_build(&names, &t, &err), 0);
    hkp_planes pl;
    assert_int_equal(hkp_planes_compute(in, &pl, &err), 0);
    int leaf_of[HK_HANIM_MAX_JOINTS] = {0};
    for (uint32_t i = 0; i < t.count; i++) {
        const hkp_seg_node *n = &t.nodes[i];
        if (n->segment >= 0) {
            assert_true((uint32_t)n->segment < names.segment_count);
            leaf_of[n->segment]++;
            continue;
        }
        if (!n->plane[0])
            continue; /* the midline test */
        int found = 0;
        for (uint32_t k = 0; k < pl.count; k++)
            found |= !strcmp(pl.items[k].name, n->plane);
        if (!found)
            print_error("tree node %u tests plane '%s', which hk_planes_compute lacks\n", i,
                        n->plane);
        assert_true(found);
    }
    for (uint32_t s = 0; s < names.segment_count; s++) {
        if (!leaf_of[s])
            print_error("segment %s is no leaf of the tree\n", names.names[s]);
        assert_true(leaf_of[s] > 0);
    }
    int depth = tree_depth(&t, 0, 0);
    print_message("LOA %u: %u nodes, depth %d, %u planes\n", in->skel->loa, t.count, depth,
                  pl.count);
    hkp_seg_result r;
    assert_int_equal(hkp_segment_planes(in, &pl, &r, &err), 0);
    size_t len = 0;
    char *js = hkp_seg_rules_json(&pl, &t, &r, in->vertex_count, &len);
    assert_non_null(js);
    hkp_json_doc d;
    char jerr[128];
    assert_int_equal(hkp_json_parse(js, len, &d, jerr, sizeof jerr), 0);
    const hkp_json_node *root = hkp_json_root(&d);
    assert_string_equal(hkp_json_string(&d, hkp_json_get(&d, root, "format")),
                        "hanimkit segment.planes rules 1");
    assert_int_equal(hkp_json_get(&d, root, "tree")->count, t.count);
    assert_int_equal(hkp_json_get(&d, root, "planes")->count, pl.count);
    assert_int_equal(hkp_json_get(&d, root, "segments")->count, r.segment_count);
    const hkp_json_node *vs = hkp_json_get(&d, root, "vertex_segment");
    assert_int_equal(vs->count, in->vertex_count);
    uint32_t v = 0;
    for (const hkp_json_node *e = hkp_json_first(&d, vs); e; e = hkp_json_next(&d, e), v++)
        assert_int_equal((uint32_t)e->number, r.vertex_segment[v]);
    const hkp_json_node *n0 = hkp_json_index(&d, hkp_json_get(&d, root, "tree"), 0);
    assert_string_equal(hkp_json_string(&d, hkp_json_get(&d, n0, "plane")), t.nodes[0].plane);
    hkp_json_free(&d);
    free(js);
    hkp_seg_result_free(&r);
}

static void test_seg_tree(void **state)
{
    fx *f = *state;
    hkp_seg_input in = seg_input(f);
    check_tree(&in);
    hkp_rules rules;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_rules_parse(hkp_hanim_joints_default_tsv, "d", &rules, &err), 0);
    hkp_skel_params p = {1, 0.01};
    hkp_skel s2;
    assert_int_equal(hkp_skeleton_from_rules(&rules, f->b.lm, HK_CAESAR_LANDMARK_COUNT, NULL, 0,
                                            NULL, 0, &p, &s2, &err),
                     0);
    hkp_rules_free(&rules);
    assert_int_equal(s2.loa, 2);
    hkp_seg_input in2 = in;
    in2.skel = &s2;
    check_tree(&in2);
}

static void test_segment_planes(void **state)
{
    fx *f = *state;
    hkp_seg_input in = seg_input(f);
    hkp_planes pl;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_planes_compute(&in, &pl, &err), 0);
    hkp_seg_result r;
    assert_int_equal(hkp_segment_planes(&in, &pl, &r, &err), 0);
    check_segmentation(&in, &r);
    /* anatomy: a vertex near the left wrist's distal side is hand, near the head top skull */
    int hand = seg_index(&r, "l_carpal"), skull = seg_index(&r, "skull");
    int dac = hkp_caesar_landmark_index("Lt. Dactylion");
    double best = INFINITY;
    uint32_t bv = 0;
    for (uint32_t v = 0; v < in.vertex_count; v++) {
        double d = hkp_v3_dist(in.positions + 3 * (size_t)v, f->b.lm[dac].point);
        if (d < best) {
            best = d;
            bv = v;
        }
    }
    assert_int_equal(r.vertex_segment[bv], (uint32_t)hand);
    uint32_t top = 0;
    for (uint32_t v = 0; v < in.vertex_count; v++)
        if (in.positions[3 * (size_t)v + 1] > in.positions[3 * (size_t)top + 1])
            top = v;
    assert_int_equal(r.vertex_segment[top], (uint32_t)skull);

    /* an override plane file reassigns vertices: the whole left forearm to the hand */
    char *dir = hk_tmpdir("hanim_planes");
    char *yml = hk_path(dir, "planes.yaml");
    const double *el = joint(&f->skel, "l_elbow");
    char text[1024];
    snprintf(text, sizeof text,
             "planes:\n  - name: forearm_to_hand\n    point: [%.6f, %.6f, %.6f]\n"
             "    normal: [0, -1, 0]\n    only: [l_forearm]\n    assign: l_carpal\n",
             el[0], el[1] + 0.5, el[2]);
    assert_int_equal(hk_write_file(yml, text), 0);
    hkp_planes over;
    assert_int_equal(hkp_planes_read_yaml(yml, &over, &err), 0);
    hkp_planes merged = pl;
    hkp_planes_merge(&merged, &over);
    hkp_seg_result r2;
    assert_int_equal(hkp_segment_planes(&in, &merged, &r2, &err), 0);
    int fore = seg_index(&r, "l_forearm");
    uint32_t f1 = 0, f2 = 0, h1 = 0, h2 = 0, other = 0;
    for (uint32_t v = 0; v < in.vertex_count; v++) {
        f1 += r.vertex_segment[v] == (uint32_t)fore;
        f2 += r2.vertex_segment[v] == (uint32_t)fore;
        h1 += r.vertex_segment[v] == (uint32_t)hand;
        h2 += r2.vertex_segment[v] == (uint32_t)hand;
        if (r.vertex_segment[v] != (uint32_t)fore)
            other += r.vertex_segment[v] != r2.vertex_segment[v];
    }
    assert_true(f1 > 100);
    assert_int_equal(f2, 0);
    /* the connectivity pass may settle a few border vertices differently */
    assert_true(h2 > h1 + f1 * 8 / 10 && h2 <= h1 + f1 + f1 / 10);
    assert_true(other < f1 / 10);
    assert_true(r2.override_moved > f1 * 8 / 10);
    /* and overriding a computed plane by name moves the cut: the elbow plane 3 cm lower */
    hkp_planes moved = pl;
    for (uint32_t i = 0; i < moved.count; i++)
        if (!strcmp(moved.items[i].name, "l_elbow"))
            hkp_v3_madd(moved.items[i].point, moved.items[i].point, moved.items[i].normal, 0.03);
    hkp_seg_result r3;
    assert_int_equal(hkp_segment_planes(&in, &moved, &r3, &err), 0);
    uint32_t f3 = 0;
    for (uint32_t v = 0; v < in.vertex_count; v++)
        f3 += r3.vertex_segment[v] == (uint32_t)fore;
    assert_true(f3 < f1);
    /* write_planes output reads back to the same planes */
    char *out = hk_path(dir, "written.yaml");
    FILE *fp = fopen(out, "w");
    assert_non_null(fp);
    assert_int_equal(hkp_planes_write_yaml(fp, &merged), 0);
    fclose(fp);
    hkp_planes back;
    assert_int_equal(hkp_planes_read_yaml(out, &back, &err), 0);
    assert_int_equal(back.count, merged.count);
    for (uint32_t i = 0; i < back.count; i++) {
        assert_string_equal(back.items[i].name, merged.items[i].name);
        assert_string_equal(back.items[i].assign, merged.items[i].assign);
        assert_true(hkp_v3_dist(back.items[i].point, merged.items[i].point) < 1e-5);
    }
    /* a bad plane file names the line */
    assert_int_equal(hk_write_file(yml, "planes:\n  - name: x\n    point: [1, 2]\n    normal: "
                                        "[0, 1, 0]\n"),
                     0);
    assert_int_equal(hkp_planes_read_yaml(yml, &over, &err), HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "planes.yaml:3");
    hkp_seg_result_free(&r);
    hkp_seg_result_free(&r2);
    hkp_seg_result_free(&r3);
    free(yml);
    free(out);
    hk_tmpdir_remove(dir);
}

static void test_segment_nearest(void **state)
{
    fx *f = *state;
    hkp_seg_input in = seg_input(f);
    hkp_seg_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_segment_nearest(&in, &r, &err), 0);
    check_segmentation(&in, &r);
    hkp_seg_result_free(&r);
}

/* Linear blend skinning on the CPU: v' = v + sum_j w_j (T_j v - v), so an identity T_j adds
 * exactly nothing. T rotates about the l_elbow centre for l_elbow and its descendants. */
static void test_weights_and_pose(void **state)
{
    fx *f = *state;
    hkp_seg_input in = seg_input(f);
    hkp_planes pl;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_planes_compute(&in, &pl, &err), 0);
    hkp_seg_result r;
    assert_int_equal(hkp_segment_planes(&in, &pl, &r, &err), 0);
    hk_weights w = weights_room(f->skel.count, in.vertex_count, 4);
    uint32_t blended;
    assert_int_equal(hkp_weights_linear(&f->skel, in.positions, in.vertex_count, in.tris,
                                       in.tri_count, r.vertex_segment, r.segment_count, r.joint,
                                       0.5, 4, &w, &blended, NULL, &err),
                     HK_OK);
    assert_true(blended > 1000);
    uint32_t V = in.vertex_count, J = f->skel.count;
    double *sum = calloc(V, sizeof *sum);
    uint32_t *inf = calloc(V, sizeof *inf);
    assert_int_equal(w.joint_offset[J], w.entry_count);
    for (uint32_t j = 0; j < J; j++)
        for (uint32_t k = w.joint_offset[j]; k < w.joint_offset[j + 1]; k++) {
            if (k > w.joint_offset[j])
                assert_true(w.vertex_index[k] > w.vertex_index[k - 1]);
            assert_true(w.weight[k] >= 0 && w.weight[k] <= 1);
            sum[w.vertex_index[k]] += w.weight[k];
            inf[w.vertex_index[k]]++;
        }
    uint32_t multi = 0;
    for (uint32_t v = 0; v < V; v++) {
        assert_true(fabs(sum[v] - 1) < 1e-5);
        assert_true(inf[v] >= 1 && inf[v] <= 4);
        multi += inf[v] > 1;
    }
    assert_true(multi > 500);
    /* rigid: exactly one joint per vertex */
    hk_weights rw = weights_room(f->skel.count, V, 1);
    assert_int_equal(hkp_weights_rigid(&f->skel, V, r.vertex_segment, r.joint, &rw, &err), HK_OK);
    assert_int_equal(rw.entry_count, V);
    weights_free(&rw);
    /* a failure says why: a triangle index past the vertices */
    uint32_t *bad = malloc(3 * (size_t)in.tri_count * sizeof *bad);
    memcpy(bad, in.tris, 3 * (size_t)in.tri_count * sizeof *bad);
    bad[3 * 7 + 1] = V;
    hk_weights bw = weights_room(J, V, 4);
    uint32_t bb;
    assert_int_equal(hkp_weights_linear(&f->skel, in.positions, V, bad, in.tri_count,
                                       r.vertex_segment, r.segment_count, r.joint, 0.5, 4, &bw,
                                       &bb, NULL, &err),
                     HK_ERR_INPUT);
    char want[64];
    snprintf(want, sizeof want, "triangle 7 has a vertex index >= %u", V);
    assert_string_equal(err.err, want);
    free(bad);
    weights_free(&bw);
    /* and names the room it lacks */
    hk_weights small = weights_room(J, V, 3);
    assert_int_equal(hkp_weights_linear(&f->skel, in.positions, V, in.tris, in.tri_count,
                                       r.vertex_segment, r.segment_count, r.joint, 0.5, 4, &small,
                                       &bb, NULL, &err),
                     HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "room for");
    weights_free(&small);

    /* pose: l_elbow bent 90 degrees about the subject's left axis */
    int el = -1;
    for (uint32_t j = 0; j < J; j++)
        if (!strcmp(f->skel.joints[j].name, "l_elbow"))
            el = (int)j;
    int moving[HK_HANIM_MAX_JOINTS] = {0};
    for (uint32_t j = 0; j < J; j++)
        for (int a = (int)j; a >= 0; a = f->skel.joints[a].parent)
            if (a == el)
                moving[j] = 1;
    const double *c = f->skel.joints[el].center;
    double *disp = calloc(V, sizeof *disp);
    double *dv = calloc(3 * (size_t)V, sizeof *dv);
    for (uint32_t j = 0; j < J; j++) {
        if (!moving[j])
            continue;
        for (uint32_t k = w.joint_offset[j]; k < w.joint_offset[j + 1]; k++) {
            uint32_t v = w.vertex_index[k];
            const double *p = in.positions + 3 * (size_t)v;
            double q[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
            /* 90 degrees about +X: (y, z) -> (-z, y) */
            double t[3] = {q[0] + c[0], -q[2] + c[1], q[1] + c[2]};
            for (int a = 0; a < 3; a++)
                dv[3 * (size_t)v + a] += w.weight[k] * (t[a] - p[a]);
        }
    }
    for (uint32_t v = 0; v < V; v++)
        disp[v] = hkp_v3_len(dv + 3 * (size_t)v);
    static const char *const still[] = {"r_upperarm", "r_forearm", "r_carpal", "l_thigh",
                                        "l_calf", "l_talus", "l_tarsal_proximal_phalanx_2",
                                        "r_thigh", "r_calf", "r_talus",
                                        "r_tarsal_proximal_phalanx_2"};
    for (size_t i = 0; i < sizeof still / sizeof still[0]; i++) {
        int s = seg_index(&r, still[i]);
        for (uint32_t v = 0; v < V; v++)
            if (r.vertex_segment[v] == (uint32_t)s)
                assert_true(disp[v] == 0.0);
    }
    int fore = seg_index(&r, "l_forearm"), hand = seg_index(&r, "l_carpal");
    uint32_t n = 0, moved = 0;
    for (uint32_t v = 0; v < V; v++)
        if (r.vertex_segment[v] == (uint32_t)fore || r.vertex_segment[v] == (uint32_t)hand) {
            n++;
            moved += disp[v] > 0.01;
        }
    assert_true(n > 100);
    assert_true(moved > n * 9 / 10);
    free(sum);
    free(inf);
    free(disp);
    free(dv);
    weights_free(&w);
    hkp_seg_result_free(&r);
}

static void test_sites(void **state)
{
    (void)state;
    char site[HK_NAME_MAX];
    const char *seg = NULL;
    assert_int_equal(hkp_hanim_site_for("Lt. Acromion", site, sizeof site, &seg), 1);
    assert_string_equal(site, "l_acromion_pt");
    assert_int_equal(hkp_hanim_site_for("Rt. Femoral Lateral Epicn", site, sizeof site, &seg), 1);
    assert_string_equal(site, "r_femoral_lateral_epicondyle_pt");
    assert_string_equal(seg, "r_thigh");
    assert_int_equal(hkp_hanim_site_for("Crotch", site, sizeof site, &seg), 1);
    assert_string_equal(site, "crotch_pt");
    assert_int_equal(hkp_hanim_site_for("10th Rib Midspine", site, sizeof site, &seg), 0);
    assert_string_equal(site, "10th_rib_midspine_pt");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_skeleton_loa1),   cmocka_unit_test(test_loa2),
        cmocka_unit_test(test_rule_independence), cmocka_unit_test(test_fallback),
        cmocka_unit_test(test_rule_errors),     cmocka_unit_test(test_segment_planes),
        cmocka_unit_test(test_seg_tree),
        cmocka_unit_test(test_segment_nearest), cmocka_unit_test(test_weights_and_pose),
        cmocka_unit_test(test_sites),
    };
    return hk_test_result(cmocka_run_group_tests(tests, setup, teardown));
}
