/* simplify.qem core: geometry, boundaries, colour, topology and determinism on synthetic
 * meshes whose exact answer is known. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include "hk_simplify_testutil.h"

#include <stdio.h>

/* Every property test runs for both strategies (the group state holds it). */
static const int k_greedy = HK_QEM_GREEDY, k_passes = HK_QEM_PASSES;

static int strategy_of(void **state)
{
    int st = *(const int *)*state;
    print_message("[strategy %s]\n", st == HK_QEM_PASSES ? "passes" : "greedy");
    return st;
}

static void test_sphere_radius(void **state)
{
    stm_mesh m;
    assert_int_equal(stm_icosphere(&m, 6), 0); /* 81920 triangles */
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy_of(state);
    o.ratio = 0.01;
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_qem(m.pos, NULL, m.nv, m.tri, m.nt, &o, &r, &err), 0);
    assert_true(r.triangle_count <= 820 && r.triangle_count >= 810);
    /* Stated tolerance: every vertex within 1% of the unit radius. */
    double worst = 0;
    for (uint32_t i = 0; i < r.vertex_count; i++) {
        const double *p = r.positions + 3 * (size_t)i;
        double d = fabs(sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0);
        worst = d > worst ? d : worst;
    }
    print_message("sphere 81920 -> %u faces, max |r-1| = %.5f\n", r.triangle_count, worst);
    assert_true(worst <= 0.01);
    /* No flipped triangle: every normal points outwards. */
    uint32_t flipped = 0;
    for (uint32_t t = 0; t < r.triangle_count; t++) {
        double n[3], c[3];
        stt_tri_normal(&r, t, n, c);
        if (n[0] * c[0] + n[1] * c[1] + n[2] * c[2] <= 0)
            flipped++;
    }
    assert_int_equal(flipped, 0);
    stt_topo t;
    assert_int_equal(stt_topology(r.positions, r.vertex_count, r.triangles, r.triangle_count, &t), 0);
    assert_int_equal(t.euler, 2);
    assert_int_equal(t.components, 1);
    assert_int_equal(t.boundary_loops, 0);
    assert_int_equal(t.nonmanifold_edges, 0);
    assert_int_equal(t.duplicate_faces, 0);
    stt_result_free(&r);
    stm_free(&m);
}

static void test_plane_stays_planar(void **state)
{
    stm_mesh m;
    assert_int_equal(stm_plane(&m, 200), 0); /* 80000 triangles, 800 boundary vertices */
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy_of(state);
    o.target_faces = 2500;
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_qem(m.pos, NULL, m.nv, m.tri, m.nt, &o, &r, &err), 0);
    assert_true(r.triangle_count <= 2500);
    double zmax = 0;
    for (uint32_t i = 0; i < r.vertex_count; i++)
        zmax = fmax(zmax, fabs(r.positions[3 * (size_t)i + 2]));
    print_message("plane 80000 -> %u faces, max |z| = %g\n", r.triangle_count, zmax);
    assert_true(zmax <= 1e-9);
    /* Boundary unchanged: the same 800 border vertices, bit for bit. */
    stt_boundary bi, bo;
    assert_int_equal(stt_boundary_get(m.pos, m.nv, m.tri, m.nt, &bi), 0);
    assert_int_equal(stt_boundary_get(r.positions, r.vertex_count, r.triangles, r.triangle_count,
                                      &bo), 0);
    assert_int_equal(bi.count, 800);
    assert_int_equal(bo.count, bi.count);
    assert_int_equal(bo.loops, 1);
    assert_memory_equal(bi.sorted, bo.sorted, 3 * sizeof(double) * bi.count);
    /* Area preserved exactly up to rounding (no folds). */
    double area = 0;
    for (uint32_t t = 0; t < r.triangle_count; t++) {
        double n[3], c[3];
        stt_tri_normal(&r, t, n, c);
        assert_true(n[2] > 0);
        area += 0.5 * n[2];
    }
    assert_true(fabs(area - 4.0) < 1e-9);
    stt_boundary_free(&bi);
    stt_boundary_free(&bo);
    stt_result_free(&r);

    /* Unlocked boundary: the border may be simplified but stays on the square. */
    o.lock_boundary = 0;
    o.target_faces = 400;
    assert_int_equal(stt_qem(m.pos, NULL, m.nv, m.tri, m.nt, &o, &r, &err), 0);
    assert_true(r.triangle_count <= 400);
    assert_int_equal(stt_boundary_get(r.positions, r.vertex_count, r.triangles, r.triangle_count,
                                      &bo), 0);
    double off = 0, zm = 0;
    int corners = 0;
    for (uint32_t i = 0; i < bo.count; i++) {
        const double *p = bo.sorted + 3 * (size_t)i;
        off = fmax(off, fmin(fabs(fabs(p[0]) - 1.0), fabs(fabs(p[1]) - 1.0)));
        corners += fabs(fabs(p[0]) - 1.0) <= 1e-9 && fabs(fabs(p[1]) - 1.0) <= 1e-9;
    }
    for (uint32_t i = 0; i < r.vertex_count; i++)
        zm = fmax(zm, fabs(r.positions[3 * (size_t)i + 2]));
    print_message("unlocked plane -> %u faces, %u boundary vertices, off-border %g, corners %d\n",
                  r.triangle_count, bo.count, off, corners);
    assert_true(bo.count < 800);
    assert_true(off <= 1e-9);
    assert_true(zm <= 1e-9);
    assert_int_equal(corners, 4);
    stt_boundary_free(&bo);
    stt_result_free(&r);
    stm_free(&m);
}

/* Half red (z > 0), half blue sphere: the colour edge must stay sharp. */
static void test_color_edge_sharp(void **state)
{
    stm_mesh m;
    assert_int_equal(stm_icosphere(&m, 6), 0);
    m.col = malloc(3 * (size_t)m.nv);
    assert_non_null(m.col);
    for (uint32_t i = 0; i < m.nv; i++) {
        int red = m.pos[3 * (size_t)i + 2] > 0.0;
        m.col[3 * i] = red ? 255 : 0;
        m.col[3 * i + 1] = 0;
        m.col[3 * i + 2] = red ? 0 : 255;
    }
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy_of(state);
    o.target_faces = 2000;
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    double rms[2];
    for (int pass = 0; pass < 2; pass++) {
        o.color_weight = pass == 0 ? 1.0 : 0.0;
        assert_int_equal(stt_qem(m.pos, m.col, m.nv, m.tri, m.nt, &o, &r, &err), 0);
        assert_non_null(r.colors);
        rms[pass] = stt_color_rms(&m, &r);
        stt_result_free(&r);
    }
    print_message("colour RMS against the input: %.2f/255 with colour, %.2f/255 colour-blind\n",
                  rms[0], rms[1]);
    /* Stated bound: below 12/255 overall (the edge is 1/40 of the surface) and clearly better
     * than ignoring colour. */
    assert_true(rms[0] < 12.0);
    assert_true(rms[0] < 0.7 * rms[1]);
    stm_free(&m);
}

static stm_mesh holey_mesh(void)
{
    stm_mesh m, b;
    assert_int_equal(stm_icosphere(&m, 5), 0); /* 20480 */
    const double dirs[9] = {0, 0, 1, 1, 0, 0, 0, -0.6, -0.8};
    assert_int_equal(stm_cut_holes(&m, dirs, 3, 0.35), 0);
    assert_int_equal(stm_icosphere(&b, 4), 0);
    const double off[3] = {3, 0, 0};
    assert_int_equal(stm_append(&m, &b, off), 0);
    stm_free(&b);
    m.col = malloc(3 * (size_t)m.nv);
    assert_non_null(m.col);
    for (uint32_t i = 0; i < m.nv; i++)
        for (int k = 0; k < 3; k++)
            m.col[3 * i + k] = (uint8_t)(127.5 + 127 * sin(3 * m.pos[3 * (size_t)i + k]));
    return m;
}

static void test_holes_and_topology(void **state)
{
    stm_mesh m = holey_mesh();
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy_of(state);
    o.target_faces = 1500;
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_qem(m.pos, m.col, m.nv, m.tri, m.nt, &o, &r, &err), 0);
    stt_topo ti, to;
    assert_int_equal(stt_topology(m.pos, m.nv, m.tri, m.nt, &ti), 0);
    assert_int_equal(stt_topology(r.positions, r.vertex_count, r.triangles, r.triangle_count, &to),
                     0);
    print_message("holes: %u -> %u faces; euler %lld/%lld, loops %u/%u, components %u/%u\n", m.nt,
                  r.triangle_count, ti.euler, to.euler, ti.boundary_loops, to.boundary_loops,
                  ti.components, to.components);
    assert_true(r.triangle_count <= 1500);
    assert_int_equal(ti.boundary_loops, 3);
    assert_int_equal(to.boundary_loops, ti.boundary_loops);
    assert_int_equal(to.components, ti.components);
    assert_int_equal(to.euler, ti.euler);
    assert_int_equal(to.nonmanifold_edges, 0);
    assert_int_equal(to.duplicate_faces, 0);
    /* Exactly the same boundary vertices, bit for bit. */
    stt_boundary bi, bo;
    assert_int_equal(stt_boundary_get(m.pos, m.nv, m.tri, m.nt, &bi), 0);
    assert_int_equal(stt_boundary_get(r.positions, r.vertex_count, r.triangles, r.triangle_count,
                                      &bo), 0);
    assert_int_equal(bo.count, bi.count);
    assert_memory_equal(bi.sorted, bo.sorted, 3 * sizeof(double) * bi.count);
    stt_boundary_free(&bi);
    stt_boundary_free(&bo);
    stt_result_free(&r);
    stm_free(&m);
}

static void test_deterministic(void **state)
{
    stm_mesh m = holey_mesh();
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy_of(state);
    o.target_faces = 3000;
    stt_result a, b;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_qem(m.pos, m.col, m.nv, m.tri, m.nt, &o, &a, &err), 0);
    assert_int_equal(stt_qem(m.pos, m.col, m.nv, m.tri, m.nt, &o, &b, &err), 0);
    assert_int_equal(a.vertex_count, b.vertex_count);
    assert_int_equal(a.triangle_count, b.triangle_count);
    assert_memory_equal(a.positions, b.positions, 3 * sizeof(double) * a.vertex_count);
    assert_memory_equal(a.colors, b.colors, 3 * (size_t)a.vertex_count);
    assert_memory_equal(a.triangles, b.triangles, 3 * sizeof(uint32_t) * a.triangle_count);
    stt_result_free(&a);
    stt_result_free(&b);
    stm_free(&m);
}

/* The core works on a spatially renumbered copy; the result must come back in input order
 * (vertices by ascending source vertex, boundary vertices at their exact input positions) and
 * every triangle must use live, distinct vertices. */
static void test_output_in_input_order(void **state)
{
    stm_mesh m = holey_mesh();
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy_of(state);
    o.target_faces = 2000;
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_qem(m.pos, m.col, m.nv, m.tri, m.nt, &o, &r, &err), 0);
    assert_true(r.triangle_count <= 2000 && r.triangle_count > 1500);
    for (uint32_t i = 1; i < r.vertex_count; i++)
        assert_true(r.source_vertex[i - 1] < r.source_vertex[i]);
    stt_boundary bi;
    assert_int_equal(stt_boundary_get(m.pos, m.nv, m.tri, m.nt, &bi), 0);
    uint32_t same = 0;
    for (uint32_t i = 0; i < r.vertex_count; i++) {
        const double *p = r.positions + 3 * (size_t)i, *q = m.pos + 3 * (size_t)r.source_vertex[i];
        if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2])
            same++;
    }
    /* Locked boundary vertices never move, so at least those sit at their source position. */
    assert_true(same >= bi.count);
    for (uint32_t t = 0; t < r.triangle_count; t++) {
        const uint32_t *v = r.triangles + 3 * (size_t)t;
        assert_true(v[0] < r.vertex_count && v[1] < r.vertex_count && v[2] < r.vertex_count);
        assert_true(v[0] != v[1] && v[1] != v[2] && v[0] != v[2]);
    }
    stt_boundary_free(&bi);
    stt_result_free(&r);
    stm_free(&m);
}

static void test_max_error_stops(void **state)
{
    stm_mesh m;
    assert_int_equal(stm_icosphere(&m, 5), 0);
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy_of(state);
    o.target_faces = 100;
    o.max_error = 1e-3;
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_qem(m.pos, NULL, m.nv, m.tri, m.nt, &o, &r, &err), 0);
    print_message("max_error 1e-3: %u faces, largest collapse error %g\n", r.triangle_count,
                  r.max_error);
    assert_true(r.triangle_count > 100 && r.triangle_count < m.nt);
    assert_true(r.max_error <= 1e-3);
    stt_result_free(&r);
    stm_free(&m);
}

static void test_bad_input(void **state)
{
    double pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint32_t tri[6] = {0, 1, 2, 0, 2, 7};
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy_of(state);
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_qem(pos, NULL, 3, tri, 2, &o, &r, &err), HK_ERR_INPUT);
    assert_non_null(strstr(err.err, "triangle 1"));
    pos[4] = NAN;
    assert_int_equal(stt_qem(pos, NULL, 3, tri, 1, &o, &r, &err), HK_ERR_INPUT);
    assert_non_null(strstr(err.err, "vertex 1"));
    /* Empty mesh is fine. */
    assert_int_equal(stt_qem(pos, NULL, 0, tri, 0, &o, &r, &err), 0);
    assert_int_equal(r.triangle_count, 0);
    stt_result_free(&r);
    o.strategy = 7;
    assert_int_equal(stt_qem(pos, NULL, 3, tri, 1, &o, &r, &err), HK_ERR_INPUT);
    assert_non_null(strstr(err.err, "strategy"));
}

/* A big sphere and a small, densely meshed one (the face or hands of a scan in miniature): area
 * weights make the small one's collapses cheap and flatten it; sqrt(area) and uniform weights
 * keep more of its triangles and bound its error. */
static void small_sphere_error(int face_weight, int strategy, uint32_t *small_faces,
                               double *err_small, double *err_big)
{
    stm_mesh m, s;
    assert_int_equal(stm_icosphere(&m, 5), 0); /* 20480 triangles, radius 1 */
    assert_int_equal(stm_icosphere(&s, 5), 0);
    for (uint32_t i = 0; i < 3 * s.nv; i++)
        s.pos[i] *= 0.05;
    const double off[3] = {3.0, 0.0, 0.0};
    assert_int_equal(stm_append(&m, &s, off), 0);
    hkp_qem_opts o;
    hkp_qem_opts_default(&o);
    o.strategy = strategy;
    o.face_weight = face_weight;
    o.target_faces = 2000;
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_qem(m.pos, NULL, m.nv, m.tri, m.nt, &o, &r, &err), 0);
    *small_faces = 0;
    *err_small = *err_big = 0;
    for (uint32_t t = 0; t < r.triangle_count; t++)
        *small_faces += r.positions[3 * (size_t)r.triangles[3 * (size_t)t]] > 2.0;
    for (uint32_t i = 0; i < r.vertex_count; i++) {
        const double *p = r.positions + 3 * (size_t)i;
        int small = p[0] > 2.0;
        double x = p[0] - (small ? 3.0 : 0.0);
        double d = fabs(sqrt(x * x + p[1] * p[1] + p[2] * p[2]) - (small ? 0.05 : 1.0));
        double *e = small ? err_small : err_big;
        *e = d > *e ? d : *e;
    }
    stt_topo t;
    assert_int_equal(stt_topology(r.positions, r.vertex_count, r.triangles, r.triangle_count, &t), 0);
    assert_int_equal(t.components, 2);
    assert_int_equal(t.euler, 4);
    assert_int_equal(t.nonmanifold_edges, 0);
    stt_result_free(&r);
    stm_free(&s);
    stm_free(&m);
}

static void test_face_weight_small_detail(void **state)
{
    int st = strategy_of(state);
    uint32_t f[3];
    double es[3], eb[3];
    const int w[3] = {HK_QEM_WEIGHT_AREA, HK_QEM_WEIGHT_SQRT_AREA, HK_QEM_WEIGHT_UNIFORM};
    for (int i = 0; i < 3; i++) {
        small_sphere_error(w[i], st, &f[i], &es[i], &eb[i]);
        print_message("weight %d: %u faces on the small sphere, max |r-r0| small %.5f big %.5f\n",
                      w[i], f[i], es[i], eb[i]);
    }
    /* The small sphere keeps more triangles the less the weights follow the area. */
    assert_true(f[0] < f[1] && f[1] < f[2]);
    /* And its error (relative to its radius, which is what the eye sees) drops. */
    assert_true(es[1] < 0.7 * es[0]);
    /* The worst error over both spheres (a Hausdorff bound) is lower with sqrt(area). */
    double m0 = es[0] > eb[0] ? es[0] : eb[0], m1 = es[1] > eb[1] ? es[1] : eb[1];
    assert_true(m1 < m0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_prestate(test_sphere_radius, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_plane_stays_planar, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_color_edge_sharp, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_holes_and_topology, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_deterministic, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_max_error_stops, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_bad_input, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_output_in_input_order, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_face_weight_small_detail, (void *)&k_greedy),
        cmocka_unit_test_prestate(test_sphere_radius, (void *)&k_passes),
        cmocka_unit_test_prestate(test_plane_stays_planar, (void *)&k_passes),
        cmocka_unit_test_prestate(test_color_edge_sharp, (void *)&k_passes),
        cmocka_unit_test_prestate(test_holes_and_topology, (void *)&k_passes),
        cmocka_unit_test_prestate(test_deterministic, (void *)&k_passes),
        cmocka_unit_test_prestate(test_max_error_stops, (void *)&k_passes),
        cmocka_unit_test_prestate(test_bad_input, (void *)&k_passes),
        cmocka_unit_test_prestate(test_output_in_input_order, (void *)&k_passes),
        cmocka_unit_test_prestate(test_face_weight_small_detail, (void *)&k_passes),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
