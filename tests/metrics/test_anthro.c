/* metrics.anthropometry core on analytic bodies: a star-prism "torso" (non-convex section with a
 * closed-form exact perimeter and convex hull) beside a box "arm", cut at heights between and
 * on vertex rows; stature, volume, area, arm length and crotch height against closed forms. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include "hk_anthro.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

typedef struct body {
    hk_mesh m;
    double pos[3 * 4096];
    uint32_t tri[3 * 8192];
} body;

static uint32_t add_v(body *b, double x, double y, double z)
{
    uint32_t i = b->m.vertex_count++;
    b->pos[3 * i] = x;
    b->pos[3 * i + 1] = y;
    b->pos[3 * i + 2] = z;
    return i;
}

static void add_t(body *b, uint32_t a, uint32_t c, uint32_t d)
{
    uint32_t t = b->m.triangle_count++;
    b->tri[3 * t] = a;
    b->tri[3 * t + 1] = c;
    b->tri[3 * t + 2] = d;
}

/* Closed prism over polygon (px, pz) (star-shaped from (cx, cz)) from y0 to y1 in `rows` bands;
 * caps are fans from the centre. Outward normals (positive volume). */
static void prism(body *b, const double *px, const double *pz, int n, double cx, double cz,
                  double y0, double y1, int rows)
{
    uint32_t base = b->m.vertex_count;
    for (int r = 0; r <= rows; r++)
        for (int i = 0; i < n; i++)
            add_v(b, px[i], y0 + (y1 - y0) * r / rows, pz[i]);
    for (int r = 0; r < rows; r++)
        for (int i = 0; i < n; i++) {
            uint32_t a = base + (uint32_t)(r * n + i), c = base + (uint32_t)(r * n + (i + 1) % n);
            add_t(b, a, c, a + (uint32_t)n);
            add_t(b, c, c + (uint32_t)n, a + (uint32_t)n);
        }
    uint32_t bot = add_v(b, cx, y0, cz), top = add_v(b, cx, y1, cz);
    for (int i = 0; i < n; i++) {
        uint32_t a = base + (uint32_t)i, c = base + (uint32_t)((i + 1) % n);
        add_t(b, bot, c, a);
        add_t(b, top, a + (uint32_t)(rows * n), c + (uint32_t)(rows * n));
    }
}

static void set_lm(hk_landmark *l, const char *name, double x, double y, double z)
{
    memset(l, 0, sizeof *l);
    snprintf(l->name, sizeof l->name, "%s", name);
    l->point[0] = x;
    l->point[1] = y;
    l->point[2] = z;
    l->flags = HK_LANDMARK_PRESENT;
}

enum { NSTAR = 12 };
static const double R1 = 0.16, R2 = 0.13, H = 1.7, ARM_X = 0.40, ARM_W = 0.06, ARM_H = 1.2;

static void build(body *b)
{
    memset(b, 0, sizeof *b);
    b->m.positions = b->pos;
    b->m.triangles = b->tri;
    double px[2 * NSTAR], pz[2 * NSTAR];
    for (int k = 0; k < 2 * NSTAR; k++) {
        double a = PI * k / NSTAR, r = k % 2 ? R2 : R1;
        px[k] = r * cos(a);
        pz[k] = -r * sin(a);
    }
    prism(b, px, pz, 2 * NSTAR, 0, 0, 0, H, 17); /* rows every 0.1 m */
    double ax[4] = {ARM_X - ARM_W, ARM_X + ARM_W, ARM_X + ARM_W, ARM_X - ARM_W};
    double az[4] = {ARM_W, ARM_W, -ARM_W, -ARM_W};
    prism(b, ax, az, 4, ARM_X, 0, 0.3, 0.3 + ARM_H, 3);
}

static void test_prism_body(void **state)
{
    (void)state;
    static body b;
    build(&b);
    hk_landmark items[9];
    set_lm(&items[0], "Rt. Thelion/Bustpoint", -0.05, 1.25, 0.15);
    set_lm(&items[1], "Lt. Thelion/Bustpoint", 0.05, 1.25, 0.15);
    set_lm(&items[2], "Waist, Preferred, Post.", 0, 1.0, -0.15); /* on a vertex row */
    set_lm(&items[3], "Rt. Trochanterion", -0.1, 0.83, 0);
    set_lm(&items[4], "Lt. Trochanterion", 0.1, 0.87, 0);
    set_lm(&items[5], "Lt. Acromion", 0.3, 1.45, 0);
    set_lm(&items[6], "Lt. Radiale", 0.3, 1.15, 0.4); /* 0.5 from the acromion */
    set_lm(&items[7], "Lt. Radial Styloid", 0.3, 0.9, 0.4);
    set_lm(&items[8], "Crotch", 0, 0.75, 0);
    hk_landmarks lm = {sizeof lm, 9, items};
    hkp_anthro_result r;
    hkp_diag dg = {{0}, NULL, NULL};
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);

    double side = sqrt(R1 * R1 + R2 * R2 - 2 * R1 * R2 * cos(PI / NSTAR));
    double exact = 2 * NSTAR * side, hull = 2 * NSTAR * R1 * sin(PI / NSTAR);
    double star_area = 2 * NSTAR * 0.5 * R1 * R2 * sin(PI / NSTAR);
    const hkp_girth *g[3] = {&r.chest, &r.waist, &r.hip};
    const double hts[3] = {1.25, 1.0, 0.85};
    for (int i = 0; i < 3; i++) {
        assert_true(g[i]->ok);
        assert_true(fabs(g[i]->height - hts[i]) < 1e-12);
        assert_true(fabs(g[i]->loop - exact) < 1e-9);
        assert_true(fabs(g[i]->hull - hull) < 1e-9);
        assert_true(fabs(g[i]->area - star_area) < 1e-9);
        assert_int_equal(g[i]->open, 0);
        assert_int_equal(g[i]->loops, 2); /* torso and arm: the arm's loop is not chosen */
    }
    assert_true(fabs(r.stature - H) < 1e-12);
    assert_true(fabs(r.floor_y) < 1e-12);
    double arm_vol = 4 * ARM_W * ARM_W * ARM_H;
    assert_true(fabs(r.volume - (star_area * H + arm_vol)) < 1e-9);
    double area = 2 * star_area + exact * H + 2 * 4 * ARM_W * ARM_W + 8 * ARM_W * ARM_H;
    assert_true(fabs(r.area - area) < 1e-9);
    assert_true(isnan(r.arm_length[0]));
    assert_true(fabs(r.arm_length[1] - 0.75) < 1e-12);
    assert_true(fabs(r.crotch_height - 0.75) < 1e-12);
    assert_int_equal(r.waist_from_preferred, 1);
    assert_true(fabs(r.chest.xmax - R1) < 1e-12 && fabs(r.chest.xmin + R1) < 1e-12);
    assert_false(r.chest_wide); /* no right acromion */
    set_lm(&items[0], "Rt. Acromion", -0.17, 1.45, 0);
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);
    assert_false(r.chest_wide); /* one bust point is enough; the loop is within +-0.17 */
    set_lm(&items[0], "Rt. Acromion", -0.15, 1.45, 0);
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);
    assert_true(r.chest_wide);
    set_lm(&items[0], "Rt. Thelion/Bustpoint", -0.05, 1.25, 0.15);

    /* Without the preferred waist: halfway between the 10th ribs and the iliac crests. */
    set_lm(&items[2], "Rt. 10th Rib", -0.1, 1.1, 0);
    set_lm(&items[3], "Lt. 10th Rib", 0.1, 1.1, 0);
    set_lm(&items[4], "Rt. Iliocristale", -0.1, 0.92, 0);
    set_lm(&items[5], "Lt. Iliocristale", 0.1, 0.92, 0);
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);
    assert_int_equal(r.waist_from_preferred, 0);
    assert_true(r.waist.ok && fabs(r.waist.height - 1.01) < 1e-12);
    assert_true(fabs(r.waist.loop - exact) < 1e-9);
    assert_false(r.hip.ok); /* trochanters gone */
    assert_true(isnan(r.arm_length[1]));

    /* A section through the arm alone (x = ARM_X as the centre) picks the arm's square. */
    hkp_girth ga;
    assert_int_equal(hkp_section_girth(b.pos, b.tri, b.m.triangle_count, 0.5, ARM_X, 0, &ga), HK_OK);
    assert_true(ga.ok && fabs(ga.loop - 8 * ARM_W) < 1e-12 && fabs(ga.hull - 8 * ARM_W) < 1e-12);
    /* With the noise filter the loop rounds the square's corners (shorter), the exact
     * perimeter and the tape girth stay. */
    assert_int_equal(hkp_section_girth(b.pos, b.tri, b.m.triangle_count, 0.5, ARM_X, 0.005, &ga),
                     HK_OK);
    print_message("square %.4f m, filtered %.4f m\n", 8 * ARM_W, ga.loop);
    assert_true(ga.ok && fabs(ga.loop_exact - 8 * ARM_W) < 1e-12 && ga.loop < 8 * ARM_W &&
                ga.loop > 8 * ARM_W - 0.01 && fabs(ga.hull - 8 * ARM_W) < 1e-12);
    /* Above the head: nothing. */
    assert_int_equal(hkp_section_girth(b.pos, b.tri, b.m.triangle_count, 2.0, 0, 0, &ga), HK_OK);
    assert_false(ga.ok);
}

/* An arm touching the torso at the bust points: the section is one loop, the union of the
 * torso's circle (radius RT, centre 0) and the arm's (radius RA, centre DA on x). With the
 * left Axilla Ant./Post. on the two circles' intersection points, the girth is the torso's
 * circle cut by that chord (the arm's part on the torso's side lies inside the torso circle):
 * arc R (2 pi - theta) plus chord 2 R sin(theta / 2), theta = 2 acos(x0 / R). */
static void test_arm_fused_chest(void **state)
{
    (void)state;
    static body b;
    memset(&b, 0, sizeof b);
    b.m.positions = b.pos;
    b.m.triangles = b.tri;
    enum { NT = 1000, NA = 400, N = NT + NA };
    const double RT = 0.15, RA = 0.05, DA = 0.19;
    const double x0 = (DA * DA + RT * RT - RA * RA) / (2 * DA), z0 = sqrt(RT * RT - x0 * x0);
    /* the union's outline, counter-clockwise in (x, -z): the torso's arc outside the arm,
     * then the arm's arc outside the torso (not star-shaped: the caps' fans overlap, which
     * the section at 1.25 does not see) */
    static double px[N], pz[N];
    const double a0 = atan2(z0, x0), b0 = atan2(z0, x0 - DA);
    for (int k = 0; k < NT; k++) {
        double f = a0 + (2 * PI - 2 * a0) * k / NT;
        px[k] = RT * cos(f);
        pz[k] = -RT * sin(f);
    }
    for (int k = 0; k < NA; k++) {
        double f = -b0 + 2 * b0 * k / NA;
        px[NT + k] = DA + RA * cos(f);
        pz[NT + k] = -RA * sin(f);
    }
    prism(&b, px, pz, N, 0, 0, 0, 1.6, 1);
    const double theta = 2 * acos(x0 / RT);
    const double expect = RT * (2 * PI - theta) + 2 * RT * sin(theta / 2);
    hk_landmark items[6];
    set_lm(&items[0], "Rt. Thelion/Bustpoint", -0.05, 1.25, 0.15);
    set_lm(&items[1], "Lt. Thelion/Bustpoint", 0.05, 1.25, 0.15);
    set_lm(&items[2], "Rt. Acromion", -0.17, 1.45, 0); /* the right arm is clear */
    set_lm(&items[3], "Lt. Acromion", 0.17, 1.45, 0);
    set_lm(&items[4], "Lt. Axilla, Ant.", x0, 1.35, z0);
    set_lm(&items[5], "Lt. Axilla, Post.", x0, 1.33, -z0);
    hk_landmarks lm = {sizeof lm, 4, items};
    hkp_anthro_result r;
    hkp_diag dg = {{0}, NULL, NULL};
    /* without the armpit landmarks: flagged, not cut, the arm counted */
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);
    assert_true(r.chest.ok && r.chest_wide);
    assert_int_equal(r.chest_arm_cut, 0);
    assert_int_equal(r.chest.loops, 1);
    assert_true(r.chest.loop > expect + 0.05);
    lm.count = 6;
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);
    print_message("fused arm: loop %.6f hull %.6f, expected %.6f m (whole circle %.6f)\n",
                  r.chest.loop, r.chest.hull, expect, 2 * PI * RT);
    assert_true(r.chest_wide);
    assert_int_equal(r.chest_arm_cut, 1);
    assert_true(fabs(r.chest.loop - expect) < 2e-5);
    assert_true(fabs(r.chest.hull - expect) < 2e-5);
    assert_true(fabs(r.chest.xmax - x0) < 1e-9 && fabs(r.chest.xmin + RT) < 1e-4);
    assert_int_equal(r.chest.neck, 1);
    /* armpit landmarks 1 cm off the contact, outwards: the cut still finds the neck (a cut
     * along their line would keep a 1 cm sliver of the arm) */
    set_lm(&items[4], "Lt. Axilla, Ant.", x0 + 0.01, 1.35, z0);
    set_lm(&items[5], "Lt. Axilla, Post.", x0 + 0.01, 1.33, -z0);
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);
    assert_int_equal(r.chest.neck, 1);
    assert_true(fabs(r.chest.loop - expect) < 2e-5 && fabs(r.chest.hull - expect) < 2e-5);
    /* the filtered loop keeps the cut outline to within the filter's corner rounding */
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0.005, &r, &dg), HK_OK);
    assert_true(fabs(r.chest.loop_exact - expect) < 2e-5 && fabs(r.chest.loop - expect) < 2e-3);
}

/* An arm joined to the torso by a short bridge at the back with a gap in front (heavy_male's
 * case): the torso circle (radius RT) from T1 (-20 deg) counter-clockwise to T2 (-26 deg),
 * a 1 cm bridge whose sides leave T1 T2 diverging (so T1 T2 is its narrowest chord), the arm
 * circle's outside, and 8.8 mm of gap between arm and torso in front. The chords across the
 * gap are shorter than the bridge but close no polygon around the centre; the neck is T1 T2.
 * Girth: the torso arc plus that chord. */
static void test_arm_bridge_chest(void **state)
{
    (void)state;
    static body b;
    memset(&b, 0, sizeof b);
    b.m.positions = b.pos;
    b.m.triangles = b.tri;
    enum { NT = 900, NA = 400, N = NT + NA };
    const double RT = 0.15, RA = 0.06, L = 0.01, D = PI / 180;
    const double t1 = -20 * D, t2 = 334 * D;
    const double T1[2] = {RT * cos(t1), RT * sin(t1)}, T2[2] = {RT * cos(t2), RT * sin(t2)};
    const double w = hypot(T1[0] - T2[0], T1[1] - T2[1]);
    const double nn[2] = {(T1[0] - T2[0]) / w, (T1[1] - T2[1]) / w}, u[2] = {nn[1], -nn[0]};
    const double A1[2] = {T1[0] + L * (u[0] + 0.3 * nn[0]), T1[1] + L * (u[1] + 0.3 * nn[1])};
    const double A2[2] = {T2[0] + L * (u[0] - 0.3 * nn[0]), T2[1] + L * (u[1] - 0.3 * nn[1])};
    const double hh = 0.5 * hypot(A1[0] - A2[0], A1[1] - A2[1]), q = sqrt(RA * RA - hh * hh);
    const double C[2] = {0.5 * (A1[0] + A2[0]) + q * u[0], 0.5 * (A1[1] + A2[1]) + q * u[1]};
    double a1 = atan2(A1[1] - C[1], A1[0] - C[0]), a2 = atan2(A2[1] - C[1], A2[0] - C[0]);
    if (a1 < a2)
        a1 += 2 * PI;
    static double px[N], pz[N];
    for (int k = 0; k < NT; k++) { /* T1 .. T2 */
        double f = t1 + (t2 - t1) * k / (NT - 1);
        px[k] = RT * cos(f);
        pz[k] = RT * sin(f);
    }
    for (int k = 0; k < NA; k++) { /* A2 .. A1 around the arm's outside */
        double f = a2 + (a1 - a2) * k / (NA - 1);
        px[NT + k] = C[0] + RA * cos(f);
        pz[NT + k] = C[1] + RA * sin(f);
    }
    prism(&b, px, pz, N, 0, 0, 0, 1.6, 1);
    assert_true(hypot(C[0], C[1]) - RT - RA < w); /* the gap is narrower than the neck */
    const double expect = RT * (t2 - t1) + w;
    hk_landmark items[6];
    set_lm(&items[0], "Rt. Thelion/Bustpoint", -0.05, 1.25, 0.15);
    set_lm(&items[1], "Lt. Thelion/Bustpoint", 0.05, 1.25, 0.15);
    set_lm(&items[2], "Rt. Acromion", -0.17, 1.45, 0);
    set_lm(&items[3], "Lt. Acromion", 0.17, 1.45, 0);
    set_lm(&items[4], "Lt. Axilla, Ant.", 0.16, 1.35, 0.0);
    set_lm(&items[5], "Lt. Axilla, Post.", 0.15, 1.33, -0.08);
    hk_landmarks lm = {sizeof lm, 6, items};
    hkp_anthro_result r;
    hkp_diag dg = {{0}, NULL, NULL};
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);
    print_message("bridged arm: loop %.6f hull %.6f, expected %.6f m\n", r.chest.loop,
                  r.chest.hull, expect);
    assert_true(r.chest_wide);
    assert_int_equal(r.chest_arm_cut, 1);
    assert_int_equal(r.chest.neck, 1);
    assert_true(fabs(r.chest.loop - expect) < 2e-5 && fabs(r.chest.hull - expect) < 2e-5);
}

static void test_open_and_bad(void **state)
{
    (void)state;
    static body b;
    build(&b);
    /* Drop the torso's side triangles of one band: its sections have open chains, no loop. */
    hk_landmark items[2];
    set_lm(&items[0], "Rt. Trochanterion", -0.1, 0.85, 0);
    set_lm(&items[1], "Lt. Trochanterion", 0.1, 0.85, 0);
    hk_landmarks lm = {sizeof lm, 2, items};
    uint32_t keep = 0, n = 2 * NSTAR;
    for (uint32_t t = 0; t < b.m.triangle_count; t++) {
        int band8 = t >= 8 * 2 * n && t < 9 * 2 * n && (t - 8 * 2 * n) % 2 == 0;
        if (band8)
            continue;
        memmove(b.tri + 3 * keep++, b.tri + 3 * t, 3 * sizeof(uint32_t));
    }
    b.m.triangle_count = keep;
    hkp_anthro_result r;
    hkp_diag dg = {{0}, NULL, NULL};
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_OK);
    assert_false(r.hip.ok);
    assert_true(r.hip.open > 0);
    b.tri[3 * 5 + 2] = b.m.vertex_count;
    assert_int_equal(hkp_anthro_compute(&b.m, &lm, 0, &r, &dg), HK_ERR_INPUT);
    char want[200];
    snprintf(want, sizeof want,
             "triangle 5 corner 2 references vertex %u, past the end (%u vertices)",
             b.m.vertex_count, b.m.vertex_count);
    assert_string_equal(dg.err, want);
}

/* The loop girths' noise filter against closed forms: twicing a Gaussian of width s along the
 * arc of a circle of radius R maps it to the circle of radius R (1 - (1 - exp(-s^2 / 2R^2))^2);
 * a 4 mm ripple of 0.7 mm on it (a scan's noise; the ripple makes the exact perimeter ~30 %
 * longer) keeps 1 - (1 - g)^2 of its amplitude, g = exp(-2 pi^2 s^2 / 4 mm^2) = 4e-14 at
 * s = 5 mm, so the result is the smooth circle's. */
static void test_smoothed_perimeter(void **state)
{
    (void)state;
    enum { N = 4720 };
    static double c[2 * N], w[2 * N];
    const double R = 0.15, s = 0.005, a = 0.0007;
    const int k = 236; /* 2 pi R / k = 3.99 mm */
    for (int i = 0; i < N; i++) {
        double t = 2 * PI * i / N, r = R + a * sin(k * t);
        c[2 * i] = R * cos(t);
        c[2 * i + 1] = R * sin(t);
        w[2 * i] = r * cos(t);
        w[2 * i + 1] = r * sin(t);
    }
    double g = 1 - exp(-s * s / (2 * R * R)), want = 2 * PI * R * (1 - g * g);
    assert_true(fabs(hkp_smoothed_perimeter(c, N, 0) - 2 * PI * R) < 1e-6);
    double got = hkp_smoothed_perimeter(c, N, s);
    print_message("circle %.6f m, filtered %.6f m, closed form %.6f m\n", 2 * PI * R, got, want);
    assert_true(fabs(got - want) < 2e-5);
    double exact = hkp_smoothed_perimeter(w, N, 0);
    assert_true(exact > 1.25 * 2 * PI * R);
    double rip = hkp_smoothed_perimeter(w, N, s);
    print_message("rippled %.6f m, filtered %.6f m\n", exact, rip);
    assert_true(fabs(rip - want) < 2e-4);
    /* a coarse polygon (every 60th point, 11.9 mm chords) filters to nearly the same circle */
    static double q[2 * (N / 60)];
    for (int i = 0; i < N / 60; i++)
        memcpy(q + 2 * i, c + 2 * 60 * i, 2 * sizeof(double));
    double coarse = hkp_smoothed_perimeter(q, N / 60, s);
    print_message("coarse polygon filtered %.6f m\n", coarse);
    assert_true(fabs(coarse - want) < 0.001);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_prism_body),
                                       cmocka_unit_test(test_arm_fused_chest),
                                       cmocka_unit_test(test_arm_bridge_chest),
                                       cmocka_unit_test(test_open_and_bad),
                                       cmocka_unit_test(test_smoothed_perimeter)};
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
