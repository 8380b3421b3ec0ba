/* weights.linear on the shared avg_male scan through the paper's processing (issue #14: dark
 * spikes out of the upper arms near the armpits and a sliver on the right hip when the body is
 * animated). The oracle is geometric, from the posed meshes alone:
 *  - LBS with weights w(x) bends the skin by p' = p + W(p) (Rot - I)(p - c) for one joint's
 *    subtree rotated by Rot about c, so an edge a-b stretches by at most
 *    |a'-b'| <= |a-b| + |W(a) - W(b)| 2 sin(theta/2) |b - c|. Weights that fall off linearly over
 *    R (region 0.5 x the upper arm) on either side of the cut change by at most |a-b| / (2R) along
 *    an edge, so no edge within r of the shoulder stretches past 1 + sin(theta/2) r / R (2.3 for
 *    r = 0.25 m at 90 degrees); a hard seam in the weights lets an edge stretch without bound.
 *  - The left leg does not move when the right hip flexes: away from the crotch seam, no vertex
 *    of it is moved by r_hip's rotation.
 * Exit 77 without ../shared. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    long nv, nf;
    float *v;    /* 3 nv */
    int32_t *f;  /* 3 nf */
} ply;

/* The binary PLY write.ply writes: float x y z, then the uchar colours it declares, then
 * triangles as uchar-count int lists. */
static ply read_ply(const char *path)
{
    size_t n;
    char *buf = hk_read_file(path, &n);
    assert_non_null(buf);
    ply p = {0, 0, NULL, NULL};
    const char *end = strstr(buf, "end_header\n");
    const char *ev = strstr(buf, "element vertex "), *ef = strstr(buf, "element face ");
    assert_non_null(end);
    assert_non_null(ev);
    assert_non_null(ef);
    p.nv = strtol(ev + 15, NULL, 10);
    p.nf = strtol(ef + 13, NULL, 10);
    size_t stride = 12;
    for (const char *q = ev; q && q < ef; q = strstr(q + 1, "property uchar"))
        if (q != ev)
            stride++;
    const unsigned char *d = (const unsigned char *)end + 11;
    p.v = malloc((size_t)p.nv * 3 * sizeof *p.v);
    p.f = malloc((size_t)p.nf * 3 * sizeof *p.f);
    assert_non_null(p.v);
    assert_non_null(p.f);
    for (long i = 0; i < p.nv; i++)
        memcpy(p.v + 3 * i, d + (size_t)i * stride, 12);
    d += (size_t)p.nv * stride;
    assert_true((size_t)(d - (const unsigned char *)buf) + (size_t)p.nf * 13 <= n);
    for (long i = 0; i < p.nf; i++) {
        assert_int_equal(d[0], 3);
        memcpy(p.f + 3 * i, d + 1, 12);
        d += 13;
    }
    free(buf);
    return p;
}

static void joint(const char *joints_tsv, const char *name, double c[3])
{
    char key[64];
    snprintf(key, sizeof key, "\n%s\t", name);
    const char *at = strstr(joints_tsv, key);
    assert_non_null(at);
    assert_int_equal(sscanf(at + strlen(key), "%lf %lf %lf", &c[0], &c[1], &c[2]), 3);
}

static double dist3(const float *a, const double *b)
{
    double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return sqrt(x * x + y * y + z * z);
}

static double edge_len(const float *a, const float *b)
{
    double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return sqrt(x * x + y * y + z * z);
}

/* Largest stretch |a'-b'| / |a-b| over edges with both ends within r of c. */
static double max_stretch(const ply *rest, const ply *posed, const double c[3], double r)
{
    double worst = 0;
    for (long t = 0; t < rest->nf; t++)
        for (int k = 0; k < 3; k++) {
            int32_t a = rest->f[3 * t + k], b = rest->f[3 * t + (k + 1) % 3];
            if (dist3(rest->v + 3 * a, c) > r || dist3(rest->v + 3 * b, c) > r)
                continue;
            double l0 = edge_len(rest->v + 3 * a, rest->v + 3 * b);
            double l1 = edge_len(posed->v + 3 * a, posed->v + 3 * b);
            if (l0 > 0 && l1 / l0 > worst)
                worst = l1 / l0;
        }
    return worst;
}

static void test_avg_male(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    char mesh[1024], lnd[1024];
    snprintf(mesh, sizeof mesh, "mesh=%s/bodies/avg_male/scan.ply", data);
    snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/avg_male/scan.lnd", data);
    char *dir = hk_tmpdir("hanim-linear-shared");
    char *yaml = hk_path(dir, "p.yaml");
    /* pipelines/deform.yaml's processing, with the three poses written */
    hk_write_file(yaml,
                  "hanimkit: 1\nname: linear\ndescription: posed linear weights\n"
                  "inputs:\n  mesh: {required: true, help: m}\n"
                  "  landmarks: {required: true, help: l}\n"
                  "outputs:\n  rest: rest.ply\n  la: l_abd.ply\n  ra: r_abd.ply\n"
                  "  rh: r_hip.ply\n  joints: joints.tsv\n"
                  "stages:\n  - id: read.ply\n    options: {path: \"${input.mesh}\"}\n"
                  "  - id: read.lnd\n    options: {path: \"${input.landmarks}\"}\n"
                  "  - id: orient.landmarks\n  - id: clean.mesh\n"
                  "  - id: simplify.qem\n    options: {target_faces: 50000}\n"
                  "  - id: holefill.liepa\n"
                  "  - id: skeleton.landmarks\n  - id: segment.planes\n"
                  "  - id: weights.linear\n"
                  "  - id: pose.test\n    options: {set: \"shoulder, hip\"}\n"
                  "  - id: deform.lbs\n"
                  "  - id: write.ply\n    options: {path: \"${output.rest}\"}\n"
                  "  - id: write.ply\n    label: a\n"
                  "    options: {path: \"${output.la}\", pose: l_shoulder_abd_090}\n"
                  "  - id: write.ply\n    label: b\n"
                  "    options: {path: \"${output.ra}\", pose: r_shoulder_abd_090}\n"
                  "  - id: write.ply\n    label: c\n"
                  "    options: {path: \"${output.rh}\", pose: r_hip_flex_090}\n"
                  "  - id: write.joints\n    options: {path: \"${output.joints}\"}\n");
    char *out = hk_path(dir, "out");
    hk_cmd_result r = hk_run_hostv("run", yaml, "-i", mesh, "-i", lnd, "-o", out, NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    char *p_rest = hk_path(out, "rest.ply"), *p_la = hk_path(out, "l_abd.ply"),
         *p_ra = hk_path(out, "r_abd.ply"), *p_rh = hk_path(out, "r_hip.ply"),
         *p_j = hk_path(out, "joints.tsv");
    ply rest = read_ply(p_rest), la = read_ply(p_la), ra = read_ply(p_ra), rh = read_ply(p_rh);
    assert_int_equal(la.nv, rest.nv);
    assert_int_equal(ra.nv, rest.nv);
    assert_int_equal(rh.nv, rest.nv);
    char *joints = hk_read_file(p_j, NULL);
    assert_non_null(joints);

    const char *side[2][2] = {{"l_shoulder", "l_elbow"}, {"r_shoulder", "r_elbow"}};
    const ply *posed[2] = {&la, &ra};
    for (int s = 0; s < 2; s++) {
        double c[3], e[3];
        joint(joints, side[s][0], c);
        joint(joints, side[s][1], e);
        double R = 0.5 * sqrt((c[0] - e[0]) * (c[0] - e[0]) + (c[1] - e[1]) * (c[1] - e[1]) +
                              (c[2] - e[2]) * (c[2] - e[2]));
        const double reach = 0.25;
        /* the rest arm is not hanging: abd_090 turns it by less than 90 degrees */
        double bound = 1 + sin(M_PI / 4) * reach / R;
        double got = max_stretch(&rest, posed[s], c, reach);
        print_message("%s abduction 90: largest edge stretch within %.2f m %.2f (bound %.2f)\n",
                      side[s][0], reach, got, bound);
        assert_true(got > 1.0);
        assert_true(got <= bound);
    }

    /* right hip flexed: the left leg below the crotch stays where it was */
    double lh[3], rhip[3];
    joint(joints, "l_hip", lh);
    joint(joints, "r_hip", rhip);
    double y_below = (lh[1] < rhip[1] ? lh[1] : rhip[1]) - 0.05;
    double x_off = 0.3 * lh[0]; /* clear of the crotch seam at x = 0 */
    double moved = 0, right_moved = 0;
    for (long v = 0; v < rest.nv; v++) {
        double d = edge_len(rest.v + 3 * v, rh.v + 3 * v);
        if (rest.v[3 * v + 1] < y_below && rest.v[3 * v] > x_off && d > moved)
            moved = d;
        if (rest.v[3 * v] < -x_off && d > right_moved)
            right_moved = d;
    }
    print_message("r_hip flexion 90: left leg moved at most %.4f m, right leg %.3f m\n", moved,
                  right_moved);
    assert_true(right_moved > 0.3); /* the pose was applied */
    assert_true(moved < 1e-4);

    free(joints);
    free(rest.v);
    free(rest.f);
    free(la.v);
    free(la.f);
    free(ra.v);
    free(ra.f);
    free(rh.v);
    free(rh.f);
    free(p_rest);
    free(p_la);
    free(p_ra);
    free(p_rh);
    free(p_j);
    free(out);
    free(yaml);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_avg_male)};
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
