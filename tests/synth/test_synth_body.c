/* synth.body generator: topology, geometry, landmarks and determinism, without the host. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "hk_testutil.h"

#include <stdio.h>

#include "hk_caesar.h"
#include "hk_synth_body.h"
#include "mesh_check.h"

static const double floor_mm = HK_SYNTH_FLOOR_Z_M * 1000.0;

static int lm(const char *name)
{
    int i = hkp_caesar_landmark_index(name);
    assert_true(i >= 0);
    return i;
}

static void generate(const hkp_synth_params *p, hkp_synth_body *b)
{
    hkp_diag err = {{0}, NULL, NULL};
    int rc = hkp_synth_body_generate(p, &hkp_mesh_malloc, b, &err);
    if (rc)
        print_error("%s\n", err.err);
    assert_int_equal(rc, 0);
    assert_non_null(b->mesh->positions);
    assert_true(b->mesh->vertex_count > 1000);
}

static double zmax(const hkp_synth_body *b)
{
    double z = -1e30;
    for (uint32_t v = 0; v < b->mesh->vertex_count; v++)
        if (b->mesh->positions[3 * (size_t)v + 2] > z)
            z = b->mesh->positions[3 * (size_t)v + 2];
    return z;
}

static double zmin(const hkp_synth_body *b)
{
    double z = 1e30;
    for (uint32_t v = 0; v < b->mesh->vertex_count; v++)
        if (b->mesh->positions[3 * (size_t)v + 2] < z)
            z = b->mesh->positions[3 * (size_t)v + 2];
    return z;
}

static void test_closed_body(void **state)
{
    (void)state;
    hkp_synth_params p;
    hkp_synth_params_default(&p);
    p.holes = 0;
    hkp_synth_body b;
    generate(&p, &b);
    mesh_stats st = mesh_check(b.mesh->positions, b.mesh->vertex_count, b.mesh->triangles,
                               b.mesh->triangle_count);
    print_message("closed: V %u F %u, grid %.2f mm, volume %.1f L, euler %ld\n",
                  b.mesh->vertex_count, b.mesh->triangle_count, b.grid_spacing_m * 1000,
                  st.volume * 1000, st.euler);
    assert_true(st.edge_manifold);
    assert_true(st.oriented);
    assert_int_equal(st.degenerate, 0);
    assert_int_equal(st.unreferenced, 0);
    assert_int_equal(st.boundary_edges, 0);
    assert_int_equal(st.boundary_loops, 0);
    assert_int_equal(st.components, 1);
    assert_int_equal(st.euler, 2);
    assert_true(st.volume > 0.040 && st.volume < 0.120);
    double stature = zmax(&b) - HK_SYNTH_FLOOR_Z_M;
    assert_true(fabs(stature - 1.75) < 0.0175);
    /* feet rest on the platform */
    assert_true(zmin(&b) - HK_SYNTH_FLOOR_Z_M >= 0.0);
    assert_true(zmin(&b) - HK_SYNTH_FLOOR_Z_M < 0.005);
    free(b.mesh);
}

static void test_default_body(void **state)
{
    (void)state;
    hkp_synth_params p;
    hkp_synth_params_default(&p);
    hkp_synth_body b;
    generate(&p, &b);
    mesh_stats st = mesh_check(b.mesh->positions, b.mesh->vertex_count, b.mesh->triangles,
                               b.mesh->triangle_count);
    print_message("holes: V %u F %u (before holes %u), loops %u, holes %u, volume %.1f L\n",
                  b.mesh->vertex_count, b.mesh->triangle_count, b.triangles_before_holes,
                  st.boundary_loops, b.holes_made, st.volume * 1000);
    assert_true(b.mesh->triangle_count >= 75000 && b.mesh->triangle_count <= 125000);
    assert_true(st.edge_manifold);
    assert_true(st.oriented);
    assert_int_equal(st.degenerate, 0);
    assert_int_equal(st.unreferenced, 0);
    assert_int_equal(st.bowtie, 0);
    assert_int_equal(st.components, 1);
    assert_true(st.boundary_loops >= 5);
    /* open, so the divergence volume is only approximate, but the holes are small */
    assert_true(st.volume > 0.040 && st.volume < 0.120);
    double stature = zmax(&b) - HK_SYNTH_FLOOR_Z_M;
    assert_true(fabs(stature - 1.75) < 0.0175);
    /* normals and colours present; some white sticker vertices */
    uint32_t white = 0;
    for (uint32_t v = 0; v < b.mesh->vertex_count; v++) {
        const float *n = b.mesh->normals + 3 * (size_t)v;
        assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0) < 1e-3);
        const uint8_t *c = b.mesh->colors + 3 * (size_t)v;
        if (c[0] > 235 && c[1] > 235 && c[2] > 235)
            white++;
    }
    assert_true(white >= HK_CAESAR_LANDMARK_COUNT);

    /* landmarks: on the surface (mesh in m, landmarks in mm) */
    double worst = 0;
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++) {
        double q[3] = {b.landmarks_mm[i][0] / 1000, b.landmarks_mm[i][1] / 1000,
                       b.landmarks_mm[i][2] / 1000};
        double d =
            mesh_distance(b.mesh->positions, b.mesh->triangles, b.mesh->triangle_count, q) * 1000;
        if (d > worst)
            worst = d;
        if (d > 2.0)
            print_error("%s is %.2f mm off the surface\n", hkp_caesar_landmark_names[i], d);
        assert_true(d <= 2.0);
    }
    print_message("worst landmark distance %.3f mm\n", worst);

    /* anatomical order */
    const double(*L)[3] = (const double(*)[3])b.landmarks_mm;
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++) {
        const char *nm = hkp_caesar_landmark_names[i];
        if (strncmp(nm, "Lt. ", 4) == 0) {
            char rt[80];
            snprintf(rt, sizeof rt, "Rt. %s", nm + 4);
            int j = lm(rt);
            if (!(L[i][0] > L[j][0]))
                print_error("%s x %.1f not > %s x %.1f\n", nm, L[i][0], rt, L[j][0]);
            assert_true(L[i][0] > L[j][0]);
            /* mirror pairs sit at about the same height */
            assert_true(fabs(L[i][2] - L[j][2]) < 15.0);
        }
    }
    assert_true(L[lm("Sellion")][2] > L[lm("Crotch")][2]);
    assert_true(L[lm("Sellion")][1] < L[lm("Cervicale")][1] - 80);
    assert_true(L[lm("Sellion")][1] < L[lm("Nuchale")][1] - 80);
    assert_true(L[lm("Sellion")][2] > L[lm("Supramenton")][2]);
    assert_true(L[lm("Supramenton")][2] > L[lm("Suprasternale")][2]);
    assert_true(L[lm("Suprasternale")][2] > L[lm("Substernale")][2]);
    assert_true(L[lm("Cervicale")][2] > L[lm("10th Rib Midspine")][2]);
    assert_true(L[lm("10th Rib Midspine")][2] > L[lm("Waist, Preferred, Post.")][2]);
    assert_true(L[lm("Lt. Thelion/Bustpoint")][1] < L[lm("Lt. Axilla, Post.")][1]);
    assert_true(L[lm("Lt. Acromion")][2] > L[lm("Lt. Olecranon")][2]);
    assert_true(L[lm("Lt. Olecranon")][2] > L[lm("Lt. Radial Styloid")][2]);
    assert_true(L[lm("Lt. Radial Styloid")][2] > L[lm("Lt. Dactylion")][2]);
    assert_true(L[lm("Lt. Iliocristale")][2] > L[lm("Lt. Trochanterion")][2]);
    assert_true(L[lm("Lt. Trochanterion")][2] > L[lm("Crotch")][2]);
    assert_true(L[lm("Crotch")][2] > L[lm("Lt. Knee Crease")][2]);
    assert_true(L[lm("Lt. Knee Crease")][2] > L[lm("Lt. Lateral Malleolus")][2]);
    assert_true(L[lm("Rt. Femoral Lateral Epicn")][2] > L[lm("Rt. Medial Malleolus")][2]);
    assert_true(L[lm("Lt. Medial Malleolus")][2] > L[lm("Lt. Metatarsal Phal. I")][2]);
    assert_true(L[lm("Lt. Calcaneous, Post.")][1] > L[lm("Lt. Metatarsal Phal. I")][1]);
    assert_true(L[lm("Lt. Femoral Lateral Epicn")][0] > L[lm("Lt. Femoral Medial Epicn")][0]);
    assert_true(L[lm("Lt. Humeral Lateral Epicn")][0] > L[lm("Lt. Humeral Medial Epicn")][0]);
    assert_true(L[lm("Lt. Knee Crease")][1] > L[lm("Lt. Femoral Lateral Epicn")][1]);
    assert_true(L[lm("Lt. PSIS")][1] > L[lm("Lt. ASIS")][1]);
    /* midline landmarks near x = 0 (the seeded offset is at most 20 mm) */
    const char *mid[] = {"Sellion", "Supramenton", "Nuchale", "Suprasternale", "Substernale",
                         "Cervicale", "10th Rib Midspine", "Waist, Preferred, Post.", "Crotch"};
    for (size_t i = 0; i < sizeof mid / sizeof *mid; i++)
        assert_true(fabs(L[lm(mid[i])][0]) < 25.0);
    /* everything between the platform and the top of the head */
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++)
        assert_true(L[i][2] > floor_mm && L[i][2] < floor_mm + 1750.0);
    free(b.mesh);
}

static void test_determinism_and_seeds(void **state)
{
    (void)state;
    hkp_synth_params p;
    hkp_synth_params_default(&p);
    p.target_triangles = 30000;
    p.seed = 7;
    hkp_synth_body a, b, c;
    generate(&p, &a);
    generate(&p, &b);
    assert_int_equal(a.mesh->vertex_count, b.mesh->vertex_count);
    assert_int_equal(a.mesh->triangle_count, b.mesh->triangle_count);
    assert_memory_equal(a.mesh->positions, b.mesh->positions,
                        sizeof(double) * 3 * a.mesh->vertex_count);
    assert_memory_equal(a.mesh->triangles, b.mesh->triangles,
                        sizeof(uint32_t) * 3 * a.mesh->triangle_count);
    assert_memory_equal(a.mesh->colors, b.mesh->colors, 3 * (size_t)a.mesh->vertex_count);
    assert_memory_equal(a.mesh->normals, b.mesh->normals, sizeof(float) * 3 * a.mesh->vertex_count);
    assert_memory_equal(a.landmarks_mm, b.landmarks_mm, sizeof a.landmarks_mm);
    p.seed = 8;
    generate(&p, &c);
    int differ = a.mesh->vertex_count != c.mesh->vertex_count ||
                 memcmp(a.mesh->positions, c.mesh->positions,
                        sizeof(double) * 3 * a.mesh->vertex_count) != 0;
    assert_true(differ);
    assert_true(memcmp(a.landmarks_mm, c.landmarks_mm, sizeof a.landmarks_mm) != 0);
    free(a.mesh);
    free(b.mesh);
    free(c.mesh);
}

static void test_variants(void **state)
{
    (void)state;
    /* male, tall, heavy, mm units, yawed, arms further out: still one valid body */
    hkp_synth_params p;
    hkp_synth_params_default(&p);
    p.female = 0;
    p.stature_m = 1.92;
    p.build = 1.3;
    p.units_mm = 1;
    p.yaw_deg = 30;
    p.arm_abduction_deg = 35;
    p.target_triangles = 40000;
    p.seed = 3;
    hkp_synth_body b;
    generate(&p, &b);
    mesh_stats st = mesh_check(b.mesh->positions, b.mesh->vertex_count, b.mesh->triangles,
                               b.mesh->triangle_count);
    print_message("male: V %u F %u loops %u volume %.1f L\n", b.mesh->vertex_count,
                  b.mesh->triangle_count, st.boundary_loops, st.volume * 1e-6);
    assert_true(b.mesh->triangle_count >= 30000 && b.mesh->triangle_count <= 50000);
    assert_true(st.edge_manifold && st.oriented);
    assert_int_equal(st.components, 1);
    assert_int_equal(st.bowtie, 0);
    assert_true(st.boundary_loops >= 5);
    double stature_mm = zmax(&b) - floor_mm;
    assert_true(fabs(stature_mm - 1920.0) < 19.2);
    assert_true(st.volume * 1e-9 > 0.06 && st.volume * 1e-9 < 0.16);
    /* yaw 30 degrees: the face points to -Y rotated towards +X */
    const double *sel = b.landmarks_mm[lm("Sellion")], *nu = b.landmarks_mm[lm("Nuchale")];
    double fx = sel[0] - nu[0], fy = sel[1] - nu[1];
    double ang = atan2(fx, -fy) * 180.0 / 3.14159265358979;
    assert_true(fabs(ang - 30.0) < 8.0);
    free(b.mesh);
}

static void test_bad_parameters(void **state)
{
    (void)state;
    hkp_synth_params p;
    hkp_synth_body b;
    hkp_diag err = {{0}, NULL, NULL};
    hkp_synth_params_default(&p);
    p.stature_m = 0.3;
    assert_int_not_equal(hkp_synth_body_generate(&p, &hkp_mesh_malloc, &b, &err), 0);
    assert_non_null(strstr(err.err, "stature"));
    free(b.mesh);
    hkp_synth_params_default(&p);
    p.target_triangles = 10;
    assert_int_not_equal(hkp_synth_body_generate(&p, &hkp_mesh_malloc, &b, &err), 0);
    assert_non_null(strstr(err.err, "target_triangles"));
    free(b.mesh);
    hkp_synth_params_default(&p);
    p.waist_m = 5.0;
    assert_int_not_equal(hkp_synth_body_generate(&p, &hkp_mesh_malloc, &b, &err), 0);
    assert_non_null(strstr(err.err, "waist"));
    free(b.mesh);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_closed_body),
        cmocka_unit_test(test_default_body),
        cmocka_unit_test(test_determinism_and_seeds),
        cmocka_unit_test(test_variants),
        cmocka_unit_test(test_bad_parameters),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
