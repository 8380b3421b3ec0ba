/* metrics.weights_reference: the Catmull-Clark stencils on a cube against the known values
 * (corners at 5/9, edge points at 3/4), the scores of hand-made rows against hand-computed
 * numbers, the reference of a shared body against itself (exactly 0 L1, 100 % agreement,
 * 0 leakage), and the stage through the host (figures for weights.linear, clear errors for a
 * mesh that is not a subdivided MakeHuman body and for a broken JSON file). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_io.h"
#include "hk_testutil.h"
#include "hk_wref.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The cube [-1,1]^3 once subdivided: 8 corners (vertex points), 12 edge points, 6 face
 * points, each quad (corner, edge, face, edge) split along its corner-face diagonal. */
static void cube(uint32_t *tris, uint32_t *nt)
{
    static const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                    {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    int edges[12][2], ne = 0;
    *nt = 0;
    for (int f = 0; f < 6; f++)
        for (int k = 0; k < 4; k++) {
            int a = quads[f][k], b = quads[f][(k + 1) % 4], e = -1;
            for (int i = 0; i < ne; i++)
                if ((edges[i][0] == a && edges[i][1] == b) ||
                    (edges[i][0] == b && edges[i][1] == a))
                    e = i;
            if (e < 0) {
                edges[ne][0] = a;
                edges[ne][1] = b;
                ne++;
            }
        }
    assert_int_equal(ne, 12);
    for (int f = 0; f < 6; f++)
        for (int k = 0; k < 4; k++) {
            int c = quads[f][k], nx = quads[f][(k + 1) % 4], pv = quads[f][(k + 3) % 4];
            uint32_t en = 0, ep = 0, fp = 20 + (uint32_t)f;
            for (int i = 0; i < 12; i++) {
                if ((edges[i][0] == c && edges[i][1] == nx) ||
                    (edges[i][0] == nx && edges[i][1] == c))
                    en = 8 + (uint32_t)i;
                if ((edges[i][0] == c && edges[i][1] == pv) ||
                    (edges[i][0] == pv && edges[i][1] == c))
                    ep = 8 + (uint32_t)i;
            }
            uint32_t *t = tris + 3 * *nt;
            t[0] = (uint32_t)c, t[1] = en, t[2] = fp;
            t[3] = (uint32_t)c, t[4] = fp, t[5] = ep;
            *nt += 2;
        }
}

static void test_stencils_cube(void **state)
{
    (void)state;
    uint32_t tris[6 * 4 * 2 * 3], nt;
    cube(tris, &nt);
    double base[8 * 3], W[26 * 3];
    /* the cube [-1,1]^3 moved to [1,3]^3: rows stay positive (the stencils are affine) */
    for (int v = 0; v < 8; v++) {
        base[3 * v] = v & 1 ? 3 : 1;
        base[3 * v + 1] = v & 2 ? 3 : 1;
        base[3 * v + 2] = v & 4 ? 3 : 1;
    }
    char err[256];
    assert_int_equal(hkp_wref_subdivided(base, 8, 3, 26, tris, nt, W, err, sizeof err), 0);
    /* Catmull-Clark of the cube [-1,1]^3: corners move to +-5/9, edge points sit at +-3/4 on
     * the two axes of their edge's corners and 0 on the third, face points at the face
     * centres. */
    for (int v = 0; v < 8; v++)
        for (int k = 0; k < 3; k++)
            assert_true(fabs(W[3 * v + k] - 2 - (base[3 * v + k] - 2) * 5.0 / 9.0) < 1e-15);
    for (int v = 8; v < 20; v++) {
        int zeros = 0;
        for (int k = 0; k < 3; k++) {
            double x = fabs(W[3 * v + k] - 2);
            zeros += x < 1e-15;
            assert_true(x < 1e-15 || fabs(x - 0.75) < 1e-15);
        }
        assert_int_equal(zeros, 1);
    }
    for (int v = 20; v < 26; v++) {
        int ones = 0;
        for (int k = 0; k < 3; k++)
            ones += fabs(fabs(W[3 * v + k] - 2) - 1) < 1e-15;
        assert_int_equal(ones, 1);
    }
    /* a mesh that is not subdivided is refused with the vertex that gives it away */
    uint32_t bad[3] = {8, 0, 1};
    assert_int_equal(hkp_wref_subdivided(base, 8, 3, 26, bad, 1, W, err, sizeof err), -1);
    HK_ASSERT_CONTAINS(err, "vertex 9 touches 0 of the first 8 vertices, expected 2 (an edge "
                            "point) or 4 (a face point)");
}

static void test_scores_hand(void **state)
{
    (void)state;
    /* joints: humanoid_root (trunk), l_shoulder (left arm), l_elbow (left arm), l_hip (left leg) */
    const char *names[4] = {"humanoid_root", "l_shoulder", "l_elbow", "l_hip"};
    const int32_t parents[4] = {-1, 0, 1, 0};
    uint8_t part[4];
    hkp_wref_parts(names, parents, 4, part);
    assert_int_equal(part[0], 0);
    assert_int_equal(part[1], 1);
    assert_int_equal(part[2], 1);
    assert_int_equal(part[3], 3);
    const double R[12] = {1, 0, 0, 0, 0.5, 0.5, 0, 0, 0, 0, 1, 0};
    /* v0: 0.2 on the leg (outside the trunk): L1 0.4, agrees, leaks 0.2;
     * v1: L1 0.2 + 0.1 + 0.1 = 0.4, dominant l_shoulder vs the reference's tie broken to
     * humanoid_root: disagrees; l_elbow is in the arm, which the reference has here: no leak;
     * v2: identical. */
    const double W[12] = {0.8, 0, 0, 0.2, 0.3, 0.6, 0.1, 0, 0, 0, 1, 0};
    hkp_wref_scores s;
    uint32_t conf[16];
    hkp_wref_score(W, R, 3, 4, part, &s, conf);
    /* reference joint 0 -> 0 (v0), 0 -> 1 (v1), 2 -> 2 (v2) */
    assert_int_equal(conf[0], 1);
    assert_int_equal(conf[1], 1);
    assert_int_equal(conf[2 * 4 + 2], 1);
    assert_true(fabs(s.l1_mean - 0.8 / 3) < 1e-15);
    assert_true(fabs(s.dominant_agree - 2.0 / 3) < 1e-15);
    assert_true(fabs(s.leakage_mean - 0.2 / 3) < 1e-15);
    assert_true(fabs(s.leakage_max - 0.2) < 1e-15);
    assert_true(fabs(s.leakage_share - 1.0 / 3) < 1e-15);
    hkp_wref_score(R, R, 3, 4, part, &s, NULL);
    assert_true(s.l1_mean == 0 && s.dominant_agree == 1 && s.leakage_mean == 0);
}

static int load_json(const char *path, hkp_json_doc *d)
{
    uint8_t *data;
    size_t n;
    hkp_diag dg;
    memset(&dg, 0, sizeof dg);
    if (hkp_io_slurp(path, &data, &n, &dg))
        return -1;
    char err[256];
    int rc = hkp_json_parse((const char *)data, n, d, err, sizeof err);
    free(data);
    return rc;
}


static void test_reference_self(void **state)
{
    (void)state;
    const char *sd = hk_shared_data_dir();
    if (!sd)
        HK_SKIP_NO_SHARED();
    char p[1024];
    hkp_json_doc rig, mw;
    snprintf(p, sizeof p, "%s/makehuman/default_mhskel_joints.json", sd);
    assert_int_equal(load_json(p, &rig), 0);
    snprintf(p, sizeof p, "%s/makehuman/skin_weights.json.gz", sd);
    assert_int_equal(load_json(p, &mw), 0);
    hkp_wref_bonemap map;
    char err[512];
    assert_int_equal(hkp_wref_map_bones(&rig, hkp_wref_loa1_names, 18, &map, err, sizeof err), 0);
    assert_int_equal(map.count, 163);
    /* spot checks of the table's inheritance */
    for (uint32_t b = 0; b < map.count; b++) {
        const char *n = map.names[b];
        int j = map.joint[b];
        if (!strcmp(n, "upperarm02.L"))
            assert_string_equal(hkp_wref_loa1_names[j], "l_shoulder");
        if (!strcmp(n, "finger3-2.R"))
            assert_string_equal(hkp_wref_loa1_names[j], "r_radiocarpal");
        if (!strcmp(n, "breast.L") || !strcmp(n, "neck02") || !strcmp(n, "clavicle.R"))
            assert_string_equal(hkp_wref_loa1_names[j], "vl5");
        if (!strcmp(n, "tongue03") || !strcmp(n, "eye.L"))
            assert_string_equal(hkp_wref_loa1_names[j], "skullbase");
        if (!strcmp(n, "pelvis.R"))
            assert_string_equal(hkp_wref_loa1_names[j], "humanoid_root");
        if (!strcmp(n, "toe5-3.L"))
            assert_string_equal(hkp_wref_loa1_names[j], "l_metatarsophalangeal_2");
    }
    /* with the LOA-2 joints present they get their own bones; a missing one (here vt1) falls
     * back to its H-Anim parent (vt10) */
    const char *loa2[22] = {"humanoid_root", "sacroiliac", "vl5", "vt10", "vc7", "skullbase",
                            "l_sternoclavicular", "l_acromioclavicular", "l_shoulder", "l_elbow",
                            "l_radiocarpal", "r_sternoclavicular", "r_shoulder", "r_elbow",
                            "r_radiocarpal", "l_hip", "l_knee", "l_talocrural",
                            "l_metatarsophalangeal_2", "r_hip", "r_knee", "r_talocrural"};
    hkp_wref_bonemap m2;
    /* r_metatarsophalangeal_2 is missing and has no ancestor in the table: refused, named */
    assert_int_equal(hkp_wref_map_bones(&rig, loa2, 22, &m2, err, sizeof err), -1);
    HK_ASSERT_CONTAINS(err, "r_metatarsophalangeal_2, which the skeleton lacks");
    loa2[21] = "r_metatarsophalangeal_2"; /* now r_talocrural is missing: foot.R has no joint */
    assert_int_equal(hkp_wref_map_bones(&rig, loa2, 22, &m2, err, sizeof err), -1);
    HK_ASSERT_CONTAINS(err, "r_talocrural");
    loa2[21] = "r_talocrural";
    const char *loa2b[23];
    memcpy(loa2b, loa2, sizeof loa2);
    loa2b[22] = "r_metatarsophalangeal_2";
    assert_int_equal(hkp_wref_map_bones(&rig, loa2b, 23, &m2, err, sizeof err), 0);
    for (uint32_t b = 0; b < m2.count; b++) {
        const char *n = m2.names[b];
        const char *j = loa2b[m2.joint[b]];
        if (!strcmp(n, "breast.L") || !strcmp(n, "spine01"))
            assert_string_equal(j, "vt10");
        if (!strcmp(n, "neck03"))
            assert_string_equal(j, "vc7");
        if (!strcmp(n, "clavicle.L"))
            assert_string_equal(j, "l_sternoclavicular");
        if (!strcmp(n, "shoulder01.L"))
            assert_string_equal(j, "l_acromioclavicular");
        if (!strcmp(n, "shoulder01.R")) /* no r_acromioclavicular: its parent */
            assert_string_equal(j, "r_sternoclavicular");
    }
    hkp_wref_bonemap_free(&m2);
    double *Wb = malloc((size_t)HK_WREF_BASE_VERTICES * 18 * sizeof *Wb);
    assert_int_equal(hkp_wref_base_weights(&mw, "skin_weights", &map, 18, Wb, err, sizeof err), 0);
    snprintf(p, sizeof p, "%s/bodies/heavy_male/clean.ply", sd);
    hk_mesh *clean;
    hkp_io_read_info clean_info;
    hkp_diag dg;
    memset(&dg, 0, sizeof dg);
    hkp_ply_read_opts po = {0, 0};
    assert_int_equal(hkp_ply_read_file(p, &po, &hkp_mesh_malloc, &clean, &clean_info, &dg), 0);
    uint32_t nv = clean->vertex_count;
    double *Wc = malloc((size_t)nv * 18 * sizeof *Wc), *R = malloc((size_t)nv * 18 * sizeof *R);
    assert_int_equal(hkp_wref_subdivided(Wb, HK_WREF_BASE_VERTICES, 18, nv, clean->triangles,
                                        clean->triangle_count, Wc, err, sizeof err),
                     0);
    for (uint32_t v = 0; v < nv; v++) {
        double s = 0;
        for (int j = 0; j < 18; j++) {
            assert_true(Wc[(size_t)v * 18 + j] >= 0 && Wc[(size_t)v * 18 + j] <= 1 + 1e-12);
            s += Wc[(size_t)v * 18 + j];
        }
        assert_true(fabs(s - 1) < 1e-12);
    }
    /* the hand's skin is the hand's: Dactylion (middle finger tip, base vertex 8787) */
    assert_true(Wc[(size_t)8787 * 18 + 14] > 0.99);
    double dmax, dmean;
    assert_int_equal(hkp_wref_transfer(Wc, 18, clean->positions, nv, clean->triangles,
                                      clean->triangle_count, clean->positions, nv, R, &dmax,
                                      &dmean, NULL),
                     0);
    assert_true(dmax == 0);
    uint8_t part[18];
    hkp_wref_parts(hkp_wref_loa1_names, hkp_wref_loa1_parents, 18, part);
    hkp_wref_scores s;
    hkp_wref_score(Wc, Wc, nv, 18, part, &s, NULL);
    assert_true(s.l1_mean == 0);
    assert_true(s.dominant_agree == 1);
    assert_true(s.leakage_mean == 0 && s.leakage_max == 0 && s.leakage_share == 0);
    /* carried through the closest point, each vertex gets its own row back */
    double worst = 0;
    for (size_t k = 0; k < (size_t)nv * 18; k++)
        if (fabs(R[k] - Wc[k]) > worst)
            worst = fabs(R[k] - Wc[k]);
    assert_true(worst < 1e-12);
    hkp_wref_bonemap_free(&map);
    hkp_json_free(&rig);
    hkp_json_free(&mw);
    free(clean);
    free(Wb);
    free(Wc);
    free(R);
}

static void test_stage_cli(void **state)
{
    (void)state;
    const char *sd = hk_shared_data_dir();
    if (!sd)
        HK_SKIP_NO_SHARED();
    char *dir = hk_tmpdir("wref_cli");
    char *py = hk_path(dir, "w.yaml"), *out = hk_path(dir, "out"), *rep = hk_path(dir, "r.json");
    char *bad = hk_path(dir, "bad.json");
    assert_int_equal(
        hk_write_file(py, "hanimkit: 1\nname: w\ninputs:\n  mesh: {required: true}\n"
                          "  landmarks: {required: true}\n  clean: {required: true}\n"
                          "  mhweights: {required: true}\n"
                          "stages:\n  - id: read.ply\n    options: {path: \"${input.mesh}\"}\n"
                          "  - id: read.lnd\n    options: {path: \"${input.landmarks}\"}\n"
                          "  - id: orient.landmarks\n  - id: clean.mesh\n"
                          "  - id: skeleton.landmarks\n  - id: segment.planes\n"
                          "  - id: weights.linear\n  - id: metrics.weights_reference\n"
                          "    options: {clean: \"${input.clean}\", weights: "
                          "\"${input.mhweights}\"}\n"),
        0);
    char mesh[1024], lnd[1024], clean[1024], mw[1024], other[1024];
    /* the armsdown body: millimetres, so orient.landmarks scales it; the reference follows */
    snprintf(mesh, sizeof mesh, "mesh=%s/bodies/armsdown_female_ascii/scan.ply", sd);
    snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/armsdown_female_ascii/scan.lnd", sd);
    snprintf(clean, sizeof clean, "clean=%s/bodies/armsdown_female_ascii/clean.ply", sd);
    snprintf(mw, sizeof mw, "mhweights=%s/makehuman/skin_weights.json.gz", sd);
    hk_cmd_result r = hk_run_hostv("run", py, "-i", mesh, "-i", lnd, "-i", clean, "-i", mw, "-o",
                                   out, "--report", rep, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "against MakeHuman's artist weights");
    hk_cmd_free(&r);
    char *js = hk_read_file(rep, NULL);
    assert_non_null(js);
    double l1 = hk_report_metric(js, "metrics.weights_reference.l1_mean");
    double ag = hk_report_metric(js, "metrics.weights_reference.dominant_agreement_pct");
    double dm = hk_report_metric(js, "metrics.weights_reference.transfer_distance_max_mm");
    print_message("weights.linear on the armsdown scan: L1 %.4f, agreement %.2f %%, carried "
                  "up to %.2f mm\n",
                  l1, ag, dm);
    assert_true(l1 > 0 && l1 < 1);
    assert_true(ag > 50 && ag < 100);
    assert_true(dm < 10); /* the scan lies within a few mm of its clean surface */
    free(js);
    /* a mesh that is not a subdivided MakeHuman body */
    snprintf(other, sizeof other, "clean=%s/bodies/armsdown_female_ascii/scan.ply", sd);
    r = hk_run_hostv("run", py, "-i", mesh, "-i", lnd, "-i", other, "-i", mw, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "metrics.weights_reference: ");
    HK_ASSERT_CONTAINS(r.err, "scan.ply: vertex ");
    HK_ASSERT_CONTAINS(r.err, "not a once Catmull-Clark subdivided MakeHuman base mesh");
    hk_cmd_free(&r);
    /* a broken weights file: named with line and column */
    assert_int_equal(hk_write_file(bad, "{\"weights\": {\"head\": [[1, 0.5],\n [2, ]]}}"), 0);
    char badw[1100];
    snprintf(badw, sizeof badw, "mhweights=%s", bad);
    char rig[1100];
    snprintf(rig, sizeof rig,
             "metrics.weights_reference.rig=%s/makehuman/default_mhskel_joints.json", sd);
    r = hk_run_hostv("run", py, "-i", mesh, "-i", lnd, "-i", clean, "-i", badw, "--set", rig, "-o",
                     out, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, "bad.json: line 2, column 6: expected a value");
    hk_cmd_free(&r);
    free(py);
    free(out);
    free(rep);
    free(bad);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stencils_cube),
        cmocka_unit_test(test_scores_hand),
        cmocka_unit_test(test_reference_self),
        cmocka_unit_test(test_stage_cli),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
