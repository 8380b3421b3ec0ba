/* orient.landmarks core on the shared bodies: units, frame, invariance to rigid motions of the
 * input and to the mesh being in mm. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_clock.h"
#include "hk_geom.h"
#include "hk_prep.h"
#include "hk_testutil.h"
#include "prep_testdata.h"

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int lm_index(const hk_landmark *lm, const char *name)
{
    for (int i = 0; i < 73; i++)
        if (strcmp(lm[i].name, name) == 0)
            return i;
    return -1;
}

/* Runs orient and returns transformed copies of the vertices and landmarks. */
static void orient(const td_mesh *m, const hk_landmark *lm_in, hkp_orient_units units,
                   hkp_orient_result *r, double **pos_out, hk_landmark *lm_out)
{
    hkp_orient_params p = {units, 0.001, HK_FLOOR_MESH, NULL};
    hkp_diag err = {{0}, NULL, NULL};
    hk_status rc = hkp_orient_compute(lm_in, 73, m->positions, m->vertex_count, &p, r, &err);
    if (rc != HK_OK)
        print_error("orient failed: %s\n", err.err);
    assert_int_equal(rc, HK_OK);
    *pos_out = malloc(3 * (size_t)m->vertex_count * sizeof(double));
    memcpy(*pos_out, m->positions, 3 * (size_t)m->vertex_count * sizeof(double));
    hkp_orient_apply_points(r->mesh_transform, *pos_out, m->vertex_count);
    memcpy(lm_out, lm_in, 73 * sizeof *lm_out);
    for (int i = 0; i < 73; i++)
        if (lm_out[i].flags & HK_LANDMARK_PRESENT)
            hkp_orient_apply_points(r->landmark_transform, lm_out[i].point, 1);
}

static double max_diff(const double *a, const double *b, size_t n)
{
    double d = 0;
    for (size_t i = 0; i < n; i++)
        d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

static void rot_from_axis_angle(double R[9], const double ax[3], double ang)
{
    double a[3] = {ax[0], ax[1], ax[2]};
    hkp_v3_normalize(a);
    double c = cos(ang), s = sin(ang), t = 1 - c;
    double x = a[0], y = a[1], z = a[2];
    double M[9] = {t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
                   t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
                   t * x * z - s * y, t * y * z + s * x, t * z * z + c};
    memcpy(R, M, sizeof M);
}


static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void test_bodies(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        HK_SKIP_NO_SHARED();
    for (int b = 0; b < 6; b++) {
        char path[1024];
        td_mesh m;
        hk_landmark lm[73], out_lm[73];
        assert_int_equal(td_load_ply(td_body_path(path, sizeof path, td_bodies[b], "scan.ply"), &m), 0);
        int present = td_load_lnd(td_body_path(path, sizeof path, td_bodies[b], "scan.lnd"), lm);
        assert_true(present >= 71);
        int is_mm = strcmp(td_bodies[b], "armsdown_female_ascii") == 0;
        hkp_orient_result r;
        double *pos;
        double t0 = hkp_now();
        orient(&m, lm, HK_UNITS_AUTO, &r, &pos, out_lm);
        double dt = hkp_now() - t0;
        assert_int_equal(r.mesh_units_mm, is_mm);
        assert_true(r.median_landmark_distance < 0.005);
        assert_true(r.alt_median_distance > 0.05);

        double ymin = INFINITY, ymax = -INFINITY;
        for (uint32_t v = 0; v < m.vertex_count; v++) {
            ymin = fmin(ymin, pos[3 * v + 1]);
            ymax = fmax(ymax, pos[3 * v + 1]);
        }
        /* up in the scanner frame is +z, the subject faces -y (avg_male yawed 3 degrees) */
        double yaw = strcmp(td_bodies[b], "avg_male") == 0 ? 3.0 * M_PI / 180 : 0;
        double up_err = acos(fmin(1, r.rotation[5])) * 180 / M_PI;
        double front_exp[3] = {sin(yaw), -cos(yaw), 0};
        double front_err = acos(fmin(1, hkp_v3_dot(r.rotation + 6, front_exp))) * 180 / M_PI;
        int sel = lm_index(out_lm, "Sellion"), cer = lm_index(out_lm, "Cervicale");
        print_message("%-22s units %s (median %.2f mm, other %.0f mm) pairs %u votes %u/%u "
                      "height %.3f m, min y %.4f, Sellion y %.3f, up err %.2f deg, front err %.2f "
                      "deg, tilt %.2f | %.3f s\n",
                      td_bodies[b], r.mesh_units_mm ? "mm" : "m",
                      r.median_landmark_distance * 1e3, r.alt_median_distance * 1e3, r.left_pairs,
                      r.front_votes_agree, r.front_votes, ymax, ymin, out_lm[sel].point[1], up_err,
                      front_err, r.tilt_deg, dt);
        assert_true(ymax > 1.4 && ymax < 2.1);
        assert_true(fabs(ymin) < 0.01);
        assert_true(out_lm[sel].point[1] > 1.3 && out_lm[sel].point[1] < 2.0);
        assert_true(out_lm[sel].point[2] > out_lm[cer].point[2]);
        assert_true(up_err < 3.0);
        assert_true(front_err < 3.0);
        assert_int_equal(r.front_votes_agree, r.front_votes);
        for (int i = 0; i < 73; i++) {
            if (strncmp(out_lm[i].name, "Lt. ", 4) != 0 || !(out_lm[i].flags & HK_LANDMARK_PRESENT))
                continue;
            char rt[HK_NAME_MAX];
            snprintf(rt, sizeof rt, "Rt. %s", out_lm[i].name + 4);
            int j = lm_index(out_lm, rt);
            if (j >= 0 && (out_lm[j].flags & HK_LANDMARK_PRESENT))
                assert_true(out_lm[i].point[0] > out_lm[j].point[0]);
        }
        /* centred on the ankles */
        int lma = lm_index(out_lm, "Lt. Lateral Malleolus"), rma = lm_index(out_lm, "Rt. Lateral Malleolus");
        assert_true(fabs(0.5 * (out_lm[lma].point[0] + out_lm[rma].point[0])) < 0.05);
        /* landmarks sit on the transformed surface: nearest vertex within 5 mm (median),
         * by brute force over the output positions (the stage's own median is not used) */
        {
            double dists[73];
            int nd = 0;
            for (int i = 0; i < 73; i++) {
                if (!(out_lm[i].flags & HK_LANDMARK_PRESENT))
                    continue;
                double best = INFINITY;
                for (uint32_t v = 0; v < m.vertex_count; v++) {
                    double dx = pos[3 * v] - out_lm[i].point[0], dy = pos[3 * v + 1] - out_lm[i].point[1],
                           dz = pos[3 * v + 2] - out_lm[i].point[2];
                    best = fmin(best, dx * dx + dy * dy + dz * dz);
                }
                dists[nd++] = sqrt(best);
            }
            assert_true(nd >= 71);
            qsort(dists, (size_t)nd, sizeof dists[0], cmp_double);
            print_message("%-22s landmark to nearest output vertex: median %.2f mm, max %.2f mm\n",
                          td_bodies[b], dists[nd / 2] * 1e3, dists[nd - 1] * 1e3);
            assert_true(dists[nd / 2] < 0.005);
            assert_true(dists[nd - 1] < 0.005);
        }

        /* invariance: arbitrary rotations + translations of the input, same output */
        static const double axes[3][3] = {{1, 2, 3}, {-0.3, 0.1, 1}, {0.7, -1, 0.2}};
        static const double angles[3] = {0.7, 2.5, -1.9};
        static const double shifts[3][3] = {{0.3, -1.2, 2.0}, {-5, 3, 0.1}, {10, 0, -7}};
        double mscale = is_mm ? 1000.0 : 1.0; /* metres in mesh units */
        for (int k = 0; k < 3; k++) {
            double R[9];
            rot_from_axis_angle(R, axes[k], angles[k]);
            td_mesh m2 = m;
            m2.positions = malloc(3 * (size_t)m.vertex_count * sizeof(double));
            for (uint32_t v = 0; v < m.vertex_count; v++) {
                double q[3];
                hkp_m3_mul_v3(q, R, m.positions + 3 * v);
                hkp_v3_madd(m2.positions + 3 * v, q, shifts[k], mscale);
            }
            hk_landmark lm2[73], out2[73];
            memcpy(lm2, lm, sizeof lm2);
            for (int i = 0; i < 73; i++)
                if (lm2[i].flags & HK_LANDMARK_PRESENT) {
                    double q[3];
                    hkp_m3_mul_v3(q, R, lm[i].point);
                    hkp_v3_madd(lm2[i].point, q, shifts[k], 1000.0);
                }
            hkp_orient_result r2;
            double *pos2;
            orient(&m2, lm2, HK_UNITS_AUTO, &r2, &pos2, out2);
            double d = max_diff(pos, pos2, 3 * (size_t)m.vertex_count);
            for (int i = 0; i < 73; i++)
                if (out2[i].flags & HK_LANDMARK_PRESENT)
                    d = fmax(d, max_diff(out_lm[i].point, out2[i].point, 3));
            assert_true(d < 1e-3);
            free(pos2);
            free(m2.positions);
        }
        /* the mesh in mm (or in m for the mm body): detected, same result */
        {
            td_mesh m3 = m;
            m3.positions = malloc(3 * (size_t)m.vertex_count * sizeof(double));
            double f = is_mm ? 0.001 : 1000.0;
            for (size_t i = 0; i < 3 * (size_t)m.vertex_count; i++)
                m3.positions[i] = m.positions[i] * f;
            hkp_orient_result r3;
            double *pos3;
            hk_landmark out3[73];
            orient(&m3, lm, HK_UNITS_AUTO, &r3, &pos3, out3);
            assert_int_equal(r3.mesh_units_mm, !is_mm);
            assert_true(max_diff(pos, pos3, 3 * (size_t)m.vertex_count) < 1e-3);
            free(pos3);
            /* forcing the units gives the same as auto */
            orient(&m3, lm, is_mm ? HK_UNITS_M : HK_UNITS_MM, &r3, &pos3, out3);
            assert_true(max_diff(pos, pos3, 3 * (size_t)m.vertex_count) < 1e-3);
            free(pos3);
            free(m3.positions);
        }
        free(pos);
        td_mesh_free(&m);
    }
}

static void test_missing_and_mirrored(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        HK_SKIP_NO_SHARED();
    char path[1024];
    td_mesh m;
    hk_landmark lm[73], out_lm[73];
    assert_int_equal(td_load_ply(td_body_path(path, sizeof path, "avg_male", "scan.ply"), &m), 0);
    assert_int_equal(td_load_lnd(td_body_path(path, sizeof path, "avg_male", "scan.lnd"), lm), 71);
    assert_false(lm[lm_index(lm, "Rt. Tragion")].flags & HK_LANDMARK_PRESENT);
    hkp_orient_result r0, r;
    double *pos0, *pos;
    orient(&m, lm, HK_UNITS_AUTO, &r0, &pos0, out_lm);
    /* drop the whole head and one ankle: neck and the other foot landmarks still orient it */
    static const char *const drop[] = {"Sellion", "Supramenton", "Nuchale", "Lt. Tragion",
                                       "Rt. Infraorbitale", "Lt. Gonion", "Rt. Lateral Malleolus"};
    hk_landmark lm2[73];
    memcpy(lm2, lm, sizeof lm2);
    for (size_t i = 0; i < sizeof drop / sizeof drop[0]; i++)
        lm2[lm_index(lm2, drop[i])].flags = 0;
    orient(&m, lm2, HK_UNITS_AUTO, &r, &pos, out_lm);
    double ang = acos(fmin(1, hkp_v3_dot(r.rotation + 3, r0.rotation + 3))) * 180 / M_PI;
    print_message("up axis change with head landmarks removed: %.2f deg\n", ang);
    assert_true(ang < 3.0);
    free(pos);

    /* mirrored input (x -> -x on mesh and landmarks): the Lt./Rt. labels now disagree with the
     * front/back pairs, which must be reported, not silently turned into a reflection */
    hk_landmark lm3[73];
    memcpy(lm3, lm, sizeof lm3);
    for (int i = 0; i < 73; i++)
        lm3[i].point[0] = -lm3[i].point[0];
    hkp_orient_params p = {HK_UNITS_AUTO, 0.001, HK_FLOOR_MESH, NULL};
    hkp_diag err = {{0}, NULL, NULL};
    for (uint32_t v = 0; v < m.vertex_count; v++)
        m.positions[3 * v] = -m.positions[3 * v];
    assert_int_equal(hkp_orient_compute(lm3, 73, m.positions, m.vertex_count, &p, &r, &err),
                     HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "mirrored");

    /* too few landmarks */
    hk_landmark none[73];
    memcpy(none, lm, sizeof none);
    for (int i = 0; i < 73; i++)
        none[i].flags = 0;
    assert_int_equal(hkp_orient_compute(none, 73, m.positions, m.vertex_count, &p, &r, &err),
                     HK_ERR_INPUT);
    free(pos0);
    td_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bodies),
        cmocka_unit_test(test_missing_and_mirrored),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
