/* paper.yaml end to end: the synthetic body and every shared body (joint accuracy against
 * reference_joints.tsv with the default and the original rules, one segment per vertex and
 * connected segments read back from an X3D with rigid weights, schema validation). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#define ASSERT_NEAR(a, b, eps) assert_true(fabs((double)(a) - (double)(b)) <= (eps))

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PAPER HK_TEST_SOURCE_DIR "/pipelines/paper.yaml"
#define XSD HK_TEST_SHARED_DIR "/standards/x3d-4.0/x3d-4.0.xsd"

static int have_xmllint(void)
{
    hk_cmd_result r = hk_run_shell("xmllint --version >/dev/null 2>&1");
    int ok = r.exit_code == 0;
    hk_cmd_free(&r);
    return ok;
}

static void validate_x3d(const char *path)
{
    if (!have_xmllint() || !hk_file_exists(XSD)) {
        print_message("xmllint or the X3D schema missing: schema check skipped\n");
        return;
    }
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "xmllint --noout --nonet --schema '%s' '%s' 2>&1", XSD, path);
    hk_cmd_result r = hk_run_shell(cmd);
    if (r.exit_code != 0)
        print_error("%s\n", r.out);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
}

/* ---- reading the X3D back ---------------------------------------------------------------- */
typedef struct x3d_skin {
    uint32_t V, T, J;
    uint32_t *tris;
    uint32_t *vjoint; /* rigid weights: the one joint of each vertex */
    uint32_t *vcount; /* how many joints list the vertex */
} x3d_skin;

static const char *attr_end(const char *p)
{
    return strchr(p, '\'');
}

static void read_skin(const char *text, x3d_skin *s)
{
    memset(s, 0, sizeof *s);
    const char *p = strstr(text, "containerField='skinCoord' point='");
    assert_non_null(p);
    p = strchr(p, 'p') ? strstr(p, "point='") + 7 : NULL;
    const char *e = attr_end(p);
    uint32_t nums = 0;
    for (const char *c = p; c < e;) {
        char *end;
        strtod(c, &end);
        if (end == c)
            break;
        nums++;
        c = end;
    }
    s->V = nums / 3;
    p = strstr(text, " coordIndex='");
    assert_non_null(p);
    p += 13;
    e = attr_end(p);
    size_t cap = 1024, n = 0;
    uint32_t *idx = malloc(cap * sizeof *idx);
    for (const char *c = p; c < e;) {
        char *end;
        long v = strtol(c, &end, 10);
        if (end == c)
            break;
        c = end;
        if (v < 0)
            continue;
        if (n == cap)
            idx = realloc(idx, (cap *= 2) * sizeof *idx);
        idx[n++] = (uint32_t)v;
    }
    s->tris = idx;
    s->T = (uint32_t)(n / 3);
    s->vjoint = calloc(s->V, sizeof *s->vjoint);
    s->vcount = calloc(s->V, sizeof *s->vcount);
    for (p = strstr(text, "<HAnimJoint "); p; p = strstr(p + 1, "<HAnimJoint ")) {
        const char *gt = strchr(p, '>');
        const char *ix = strstr(p, "skinCoordIndex='");
        if (strstr(p, "USE=") && strstr(p, "USE=") < gt)
            continue;
        uint32_t j = s->J++;
        if (!ix || ix > gt)
            continue;
        const char *wt = strstr(p, "skinCoordWeight='") + 17;
        ix += 16;
        for (;;) {
            char *end, *end2;
            long v = strtol(ix, &end, 10);
            double w = strtod(wt, &end2);
            if (end == ix)
                break;
            assert_true(v >= 0 && (uint32_t)v < s->V);
            ASSERT_NEAR(w, 1.0, 1e-6);
            s->vjoint[v] = j;
            s->vcount[v]++;
            ix = end;
            wt = end2;
        }
    }
}

static uint32_t uf(uint32_t *par, uint32_t x)
{
    while (par[x] != x)
        x = par[x] = par[par[x]];
    return x;
}

/* every vertex in exactly one segment; per mesh component, each segment is one piece */
static void check_rigid_segments(const char *x3d_path)
{
    char *text = hk_read_file(x3d_path, NULL);
    assert_non_null(text);
    x3d_skin s;
    read_skin(text, &s);
    free(text);
    assert_true(s.V > 1000);
    assert_true(s.J >= 18);
    for (uint32_t v = 0; v < s.V; v++)
        assert_int_equal(s.vcount[v], 1);
    uint32_t *comp = malloc(s.V * sizeof *comp), *piece = malloc(s.V * sizeof *piece);
    for (uint32_t v = 0; v < s.V; v++)
        comp[v] = piece[v] = v;
    for (uint32_t t = 0; t < s.T; t++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = s.tris[3 * t + k], b = s.tris[3 * t + (k + 1) % 3];
            comp[uf(comp, a)] = uf(comp, b);
            if (s.vjoint[a] == s.vjoint[b])
                piece[uf(piece, a)] = uf(piece, b);
        }
    /* count pieces per (component, joint): a piece root whose (component, joint) pair was seen */
    uint32_t *seen = calloc((size_t)s.V * 1, sizeof *seen);
    uint32_t bad = 0;
    for (uint32_t v = 0; v < s.V; v++) {
        if (uf(piece, v) != v)
            continue;
        uint32_t c = uf(comp, v);
        /* linear scan over roots of the same component: fine for the test sizes */
        for (uint32_t u = 0; u < v; u++)
            if (uf(piece, u) == u && uf(comp, u) == c && s.vjoint[u] == s.vjoint[v]) {
                bad++;
                break;
            }
    }
    free(seen);
    assert_int_equal(bad, 0);
    free(comp);
    free(piece);
    free(s.tris);
    free(s.vjoint);
    free(s.vcount);
}

static const char *const rigid_pipeline =
    "hanimkit: 1\nname: hanim-rigid\ndescription: paper.yaml with rigid weights.\n"
    "inputs:\n  mesh: {help: scan}\n  landmarks: {help: lnd}\n"
    "outputs:\n  x3d: rigid.x3d\n"
    "stages:\n"
    "  - id: synth.body\n    unless: mesh\n"
    "  - id: read.ply\n    if: mesh\n    options: {path: \"${input.mesh}\"}\n"
    "  - id: read.lnd\n    if: landmarks\n    options: {path: \"${input.landmarks}\"}\n"
    "  - id: orient.landmarks\n  - id: clean.mesh\n"
    "  - id: simplify.qem\n    options: {target_faces: 30000}\n"
    "  - id: skeleton.landmarks\n  - id: segment.planes\n  - id: weights.rigid\n"
    "  - id: export.x3d\n    options: {path: \"${output.x3d}\", aids: false}\n";

static void test_synthetic(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("hanim_synth");
    char *rep = hk_path(dir, "report.json");
    hk_cmd_result r = hk_run_hostv("run", PAPER, "-o", dir, "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *x3d = hk_path(dir, "body.x3d"), *wrl = hk_path(dir, "body.wrl"),
         *jt = hk_path(dir, "joints.tsv"), *lm = hk_path(dir, "landmarks.tsv");
    assert_true(hk_file_exists(x3d) && hk_file_exists(wrl) && hk_file_exists(jt) &&
                hk_file_exists(lm));
    validate_x3d(x3d);
    char *t = hk_read_file(x3d, NULL);
    HK_ASSERT_CONTAINS(t, "<component name='HAnim' level='1'/>");
    HK_ASSERT_CONTAINS(t, "version='2.0' loa='1'");
    HK_ASSERT_CONTAINS(t, "name='l_acromion_pt' description='Lt. Acromion'");
    HK_ASSERT_CONTAINS(t, "<HAnimJoint USE='hanim_r_radiocarpal' containerField='joints'/>");
    HK_ASSERT_CONTAINS(t, "<HAnimSegment USE='hanim_l_tarsal_proximal_phalanx_2' "
                          "containerField='segments'/>");
    /* DEF of the skin coordinates before their USE */
    assert_true(strstr(t, "DEF='hanim_skin_coord'") < strstr(t, "USE='hanim_skin_coord'"));
    free(t);
    t = hk_read_file(wrl, NULL);
    assert_int_equal(strncmp(t, "#VRML V2.0 utf8", 15), 0);
    HK_ASSERT_CONTAINS(t, "PROTO Humanoid [");
    HK_ASSERT_CONTAINS(t, "DEF hanim_l_ankle Joint");
    HK_ASSERT_CONTAINS(t, "DEF hanim_l_hand Segment");
    HK_ASSERT_CONTAINS(t, "DEF hanim_HumanoidRoot Joint");
    free(t);
    t = hk_read_file(jt, NULL);
    int lines = 0;
    for (const char *c = t; *c; c++)
        lines += *c == '\n';
    assert_int_equal(lines, 19); /* comment + 18 joints */
    HK_ASSERT_CONTAINS(t, "\nl_metatarsophalangeal_2\t");
    free(t);
    /* rigid weights read back from the file: one segment per vertex, connected segments */
    char *yml = hk_path(dir, "rigid.yaml");
    assert_int_equal(hk_write_file(yml, rigid_pipeline), 0);
    r = hk_run_hostv("run", yml, "-o", dir, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *rx = hk_path(dir, "rigid.x3d");
    check_rigid_segments(rx);
    /* a bad rule file is a clear input error naming it */
    char *bad = hk_path(dir, "bad.tsv");
    assert_int_equal(hk_write_file(bad, "l_knee\t1 Lt. Nowhere\t1\t0\t0\t0\n"), 0);
    char set[1200];
    snprintf(set, sizeof set, "skeleton.landmarks.rules=%s", bad);
    r = hk_run_hostv("run", PAPER, "-o", dir, "--set", set, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "bad.tsv:1");
    hk_cmd_free(&r);
    free(bad);
    free(rx);
    free(yml);
    free(x3d);
    free(wrl);
    free(jt);
    free(lm);
    free(rep);
    hk_tmpdir_remove(dir);
}

static const char *const bodies[] = {"avg_female",          "avg_male",
                                     "heavy_male",          "tall_thin_female",
                                     "short_muscular_male", "armsdown_female_ascii"};

static void test_shared_bodies(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    double all_def = 0, all_org = 0;
    print_message("%-24s %8s %8s   %8s %8s\n", "body", "def.mean", "def.max", "orig.mean",
                  "orig.max");
    for (size_t i = 0; i < sizeof bodies / sizeof bodies[0]; i++) {
        char mesh[1024], lnd[1024], ref[1024], set[1200];
        snprintf(mesh, sizeof mesh, "mesh=%s/bodies/%s/scan.ply", data, bodies[i]);
        snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/%s/scan.lnd", data, bodies[i]);
        snprintf(ref, sizeof ref, "%s/bodies/%s/reference_joints.tsv", data, bodies[i]);
        snprintf(set, sizeof set, "skeleton.landmarks.reference=%s", ref);
        char *dir = hk_tmpdir(bodies[i]);
        char *rep = hk_path(dir, "report.json"), *rep2 = hk_path(dir, "report2.json");
        hk_cmd_result r = hk_run_hostv("run", PAPER, "-i", mesh, "-i", lnd, "-o", dir, "--set",
                                       set, "--report", rep, NULL);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
        char *json = hk_read_file(rep, NULL);
        double mean = hk_report_metric(json, "skeleton.landmarks.joint_error_mean_mm");
        double mx = hk_report_metric(json, "skeleton.landmarks.joint_error_max_mm");
        assert_int_equal((int)hk_report_metric(json, "skeleton.landmarks.joint_error_count"), 18);
        assert_int_equal(
            (int)hk_report_metric(json, "segment.planes.segments_in_several_pieces"), 0);
        free(json);
        /* the original rules, for comparison */
        r = hk_run_hostv("run", PAPER, "-i", mesh, "-i", lnd, "-o", dir, "--set", set, "--set",
                         "skeleton.landmarks.rules=original", "--report", rep2, NULL);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
        json = hk_read_file(rep2, NULL);
        double omean = hk_report_metric(json, "skeleton.landmarks.joint_error_mean_mm");
        double omx = hk_report_metric(json, "skeleton.landmarks.joint_error_max_mm");
        free(json);
        print_message("%-24s %8.1f %8.1f   %8.1f %8.1f\n", bodies[i], mean, mx, omean, omx);
        assert_true(mean <= 20.0);
        assert_true(mx <= 40.0);
        assert_true(mean < omean);
        all_def += mean;
        all_org += omean;
        char *x3d = hk_path(dir, "body.x3d");
        validate_x3d(x3d);
        free(x3d);
        /* segments read back from rigid weights */
        char *yml = hk_path(dir, "rigid.yaml");
        assert_int_equal(hk_write_file(yml, rigid_pipeline), 0);
        r = hk_run_hostv("run", yml, "-i", mesh, "-i", lnd, "-o", dir, NULL);
        HK_ASSERT_EXIT(r, 0);
        hk_cmd_free(&r);
        char *rx = hk_path(dir, "rigid.x3d");
        check_rigid_segments(rx);
        free(rx);
        free(yml);
        free(rep);
        free(rep2);
        hk_tmpdir_remove(dir);
    }
    print_message("mean over bodies: default %.1f mm, original %.1f mm\n", all_def / 6,
                  all_org / 6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_synthetic),
        cmocka_unit_test(test_shared_bodies),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
