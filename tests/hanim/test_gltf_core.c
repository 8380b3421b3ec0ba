/* export.gltf's skin attributes (hkp_gltf_skin): at most 4 influences per vertex, the 4 largest
 * kept, and quantised weights that sum exactly to 255 / 65535 (largest remainder). The expected
 * integers are worked out by hand in the comments. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_gltf.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* 4 vertices on a 6-joint chain; per joint (CSR) its vertices and weights:
 *  v0: 0.30 j0, 0.25 j1, 0.20 j2, 0.15 j3, 0.06 j4, 0.04 j5  (6 influences)
 *  v1: 0.50 j1, 0.30 j2, 0.20 j3
 *  v2: 1 j5
 *  v3: 1/3 j0, 1/3 j2, 1/3 j4 */
static const uint32_t joint_offset[7] = {0, 2, 4, 7, 9, 11, 13};
static const uint32_t vertex_index[13] = {0, 3, 0, 1, 0, 1, 3, 0, 1, 0, 3, 0, 2};
static const float weight[13] = {0.30f, 1.0f / 3, 0.25f, 0.50f, 0.20f, 0.30f, 1.0f / 3,
                                 0.15f, 0.20f, 0.06f, 1.0f / 3, 0.04f, 1.0f};
static const char *const names[6] = {"humanoid_root", "sacroiliac", "vl5",
                                     "skullbase", "l_hip", "l_knee"};

typedef struct fixture {
    hkp_model md;
    hkp_export_input in;
    hk_mesh m;
    hk_skeleton sk;
    hk_joint joints[6];
    hk_weights w;
    double pos[12];
    uint32_t tris[6];
} fixture;

static void make_model(hkp_model *md, hkp_export_input *in, hk_mesh *m, hk_skeleton *sk,
                       hk_joint *joints, hk_weights *w, double *pos, uint32_t *tris)
{
    for (int i = 0; i < 12; i++)
        pos[i] = 0.1 * i;
    const uint32_t t[6] = {0, 1, 2, 0, 2, 3};
    memcpy(tris, t, sizeof t);
    memset(m, 0, sizeof *m);
    m->struct_size = sizeof *m;
    m->vertex_count = 4;
    m->triangle_count = 2;
    m->positions = pos;
    m->triangles = tris;
    for (int j = 0; j < 6; j++) {
        memset(&joints[j], 0, sizeof joints[j]);
        snprintf(joints[j].name, HK_NAME_MAX, "%s", names[j]);
        joints[j].parent = j - 1;
        joints[j].center[1] = 1.0 - 0.1 * j;
    }
    memset(sk, 0, sizeof *sk);
    sk->struct_size = sizeof *sk;
    sk->joint_count = 6;
    sk->loa = 1;
    sk->joints = joints;
    memset(w, 0, sizeof *w);
    w->struct_size = sizeof *w;
    w->joint_count = 6;
    w->vertex_count = 4;
    w->entry_count = 13;
    w->joint_offset = (uint32_t *)joint_offset;
    w->vertex_index = (uint32_t *)vertex_index;
    w->weight = (float *)weight;
    memset(in, 0, sizeof *in);
    in->mesh = m;
    in->skel = sk;
    in->weights = w;
    in->title = "test";
    hkp_diag dg = {{0}, NULL, NULL};
    assert_int_equal(hkp_model_build(md, in, &dg), HK_OK);
}

static void fixture_make(fixture *f)
{
    make_model(&f->md, &f->in, &f->m, &f->sk, f->joints, &f->w, f->pos, f->tris);
}

static void test_skin_u8(void **state)
{
    (void)state;
    fixture fx;
    fixture_make(&fx);
    unsigned char jt[16], wt[16];
    hkp_gltf_out out;
    memset(&out, 0, sizeof out);
    assert_int_equal(hkp_gltf_skin(&fx.md, 8, jt, wt, &out), 0);
    assert_int_equal(out.vertices_over_4, 1);
    assert_int_equal(out.max_influences, 6);
    /* v0 keeps j0..j3 (sum 0.9): 255 * (0.30, 0.25, 0.20, 0.15) / 0.9 = 85, 70.83, 56.67, 42.5;
     * floors 85 70 56 42 leave 2, given to the largest remainders (70.83, 56.67) */
    const unsigned char j0[4] = {0, 1, 2, 3}, w0[4] = {85, 71, 57, 42};
    assert_memory_equal(jt, j0, 4);
    assert_memory_equal(wt, w0, 4);
    /* v2: all on j5; unused slots (0, 0) */
    const unsigned char j2[4] = {5, 0, 0, 0}, w2[4] = {255, 0, 0, 0};
    assert_memory_equal(jt + 8, j2, 4);
    assert_memory_equal(wt + 8, w2, 4);
    /* v3: thirds, 85 each */
    assert_int_equal(wt[12] + wt[13] + wt[14], 255);
    assert_int_equal(wt[12], 85);
    assert_int_equal(wt[13], 85);
    assert_int_equal(wt[15], 0);
    /* every vertex sums exactly; v1 is 127.5 / 76.5 / 51 before rounding */
    for (int v = 0; v < 4; v++)
        assert_int_equal(wt[4 * v] + wt[4 * v + 1] + wt[4 * v + 2] + wt[4 * v + 3], 255);
    assert_int_equal(jt[4], 1);
    assert_true(abs(wt[4] - 127) <= 1 && abs(wt[5] - 76) <= 1 && abs(wt[6] - 51) <= 1);
    hkp_model_free(&fx.md);
}

static void test_skin_u16(void **state)
{
    (void)state;
    fixture fx;
    fixture_make(&fx);
    unsigned char jt[16];
    uint16_t wt[16];
    hkp_gltf_out out;
    memset(&out, 0, sizeof out);
    assert_int_equal(hkp_gltf_skin(&fx.md, 16, jt, wt, &out), 0);
    /* v0: 65535 * (0.30, 0.25, 0.20, 0.15) / 0.9 = 21845, 18204.17, 14563.33, 10922.5; the
     * floors sum to 65534 and the one left goes to the largest remainder, 10922.5 */
    const uint16_t w0[4] = {21845, 18204, 14563, 10923};
    assert_memory_equal(wt, w0, sizeof w0);
    for (int v = 0; v < 4; v++)
        assert_int_equal(wt[4 * v] + wt[4 * v + 1] + wt[4 * v + 2] + wt[4 * v + 3], 65535);
    hkp_model_free(&fx.md);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_skin_u8),
        cmocka_unit_test(test_skin_u16),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
