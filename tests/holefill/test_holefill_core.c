/* Cores of the holefill plugin on spheres with holes cut into them. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include "hf_testmesh.h"
#include "hk_holefill.h"
#include "hk_metrics.h"
#include "hk_mesh_topo.h"
#include "hk_sparse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int closed_check(const hk_mesh *m, hkp_closed_report *r)
{
    return hkp_closed_check(m, r);
}

static void assert_closed_genus0(const hk_mesh *m)
{
    hkp_closed_report r;
    assert_int_equal(closed_check(m, &r), 0);
    assert_int_equal(r.boundary_loops, 0);
    assert_int_equal(r.nonmanifold_edges, 0);
    assert_int_equal(r.nonmanifold_vertices, 0);
    assert_int_equal(r.inconsistent_edges, 0);
    assert_int_equal(r.components, 1);
    assert_int_equal(r.euler, 2);
    assert_int_equal(r.genus, 0);
    assert_true(r.closed_manifold);
}

static double fill_caps(hkp_fair_mode mode, hk_mesh **out, hkp_liepa_stats *st)
{
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 5, 1.0), 0);
    const double up[3] = {0, 0.1, 1}, side[3] = {1, 0.3, -0.2};
    hf_cut_cap(m, up, 0.9);
    hf_cut_cap(m, side, 0.95);
    hkp_closed_report r;
    assert_int_equal(closed_check(m, &r), 0);
    assert_int_equal(r.boundary_loops, 2);
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    o.fairing = mode;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, out, NULL, st, &err), 0);
    assert_int_equal(st->holes_filled, 2);
    assert_int_equal(st->holes_left, 0);
    assert_true(st->new_vertices > 100); /* refined to the surrounding density */
    double e = hf_max_radial_error(*out, st->first_new_vertex, 1.0);
    /* the input's colours come through (grey 128 on every kept vertex), new vertices get the
     * interpolated ones, here the same grey */
    assert_true((*out)->flags & HK_MESH_COLORS);
    assert_non_null((*out)->colors);
    for (size_t i = 0; i < 3 * (size_t)(*out)->vertex_count; i++)
        assert_int_equal((*out)->colors[i], 128);
    free(m);
    return e;
}

/* A cap of height 0.1 (radius 0.44) removed from a unit sphere comes back within 1.2% of the
 * radius with biharmonic fairing (measured 0.75%); flat (harmonic) lies ~0.1 off. */
static void test_sphere_caps_biharmonic(void **state)
{
    (void)state;
    hk_mesh *out;
    hkp_liepa_stats st;
    double eb = fill_caps(HK_FAIR_BIHARMONIC, &out, &st);
    assert_closed_genus0(out);
    free(out);
    double eh = fill_caps(HK_FAIR_HARMONIC, &out, &st);
    assert_closed_genus0(out);
    free(out);
    print_message("sphere caps: biharmonic %.4f, harmonic %.4f (radius 1)\n", eb, eh);
    assert_true(eb < 0.012);
    assert_true(eh > 0.05);
    assert_true(eb < eh / 4);
}

/* A large cap (height 0.4, rim radius 0.8) and a small one: fill_mask leaves the loop with an
 * unmasked vertex open; re-weighted fairing (fair_iterations 3) beats one solve (max radial
 * error 0.070 -> 0.053 of the radius); two runs give bit-identical output. */
static void test_mask_iterations_determinism(void **state)
{
    (void)state;
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 5, 1.0), 0);
    const double up[3] = {0, 0.1, 1}, side[3] = {1, 0.3, -0.2};
    hf_cut_cap(m, up, 0.6);
    hf_cut_cap(m, side, 0.95);
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    hk_mesh *out, *out2;
    hkp_liepa_stats st, st2;
    hkp_diag err = {{0}, NULL, NULL};
    /* mask: everything but the upper half, so only the side cap's loop is filled */
    uint8_t *mask = malloc(m->vertex_count);
    assert_non_null(mask);
    for (uint32_t v = 0; v < m->vertex_count; v++)
        mask[v] = m->positions[3 * v + 2] < 0.3;
    o.fill_mask = mask;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(st.holes_filled, 1);
    assert_int_equal(st.holes_left, 1);
    hkp_closed_report r;
    assert_int_equal(closed_check(out, &r), 0);
    assert_int_equal(r.boundary_loops, 1);
    free(out);
    free(mask);
    o.fill_mask = NULL;
    o.fair_iterations = 1;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    double e1 = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    free(out);
    o.fair_iterations = 3;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out2, NULL, &st2, &err), 0);
    double e3 = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    print_message("large cap (%u boundary edges): 1 solve %.4f, 3 solves %.4f\n",
                  st.max_patch_edges, e1, e3);
    assert_closed_genus0(out);
    assert_int_equal(st.chord_splits, 0); /* under dp_max: one exact programme */
    assert_true(e3 < 0.9 * e1); /* measured 0.070 -> 0.053 */
    assert_true(e3 < 0.06);
    assert_int_equal(out->vertex_count, out2->vertex_count);
    assert_int_equal(out->triangle_count, out2->triangle_count);
    assert_memory_equal(out->positions, out2->positions, 3 * sizeof(double) * out->vertex_count);
    assert_memory_equal(out->triangles, out2->triangles, 3 * sizeof(uint32_t) * out->triangle_count);
    free(out);
    free(out2);
    free(m);
}

/* A loop above exact_max goes to the Delaunay-restricted programme; it must close the hole as
 * well as the exact one does (same surface error within 25 %). */
static void test_restricted_triangulation(void **state)
{
    (void)state;
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 5, 1.0), 0);
    const double up[3] = {0, 0.1, 1};
    hf_cut_cap(m, up, 0.6);
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    hk_mesh *out;
    hkp_liepa_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    o.exact_max = 100000;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(st.restricted_loops, 0);
    double exact = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    uint32_t edges = st.max_patch_edges;
    assert_closed_genus0(out);
    free(out);
    o.exact_max = 64;
    assert_true(edges > o.exact_max);
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(st.restricted_loops, 1);
    assert_int_equal(st.restricted_fallbacks, 0);
    double restricted = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    print_message("cap of %u edges: exact %.4f, restricted %.4f\n", edges, exact, restricted);
    assert_closed_genus0(out);
    assert_true(restricted < 1.25 * exact);
    free(out);
    free(m);
}

/* Refits share one symbolic factorisation; fair_tolerance stops them once nothing moves more. */
static void test_fair_refit_tolerance(void **state)
{
    (void)state;
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 4, 1.0), 0);
    const double up[3] = {0, 0.1, 1};
    hf_cut_cap(m, up, 0.7);
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    hk_mesh *out;
    hkp_liepa_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    o.fair_iterations = 6;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(st.fair_solves, 6);
    double e6 = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    free(out);
    o.fair_tolerance = 10; /* any refit moves less: stop after the second solve */
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(st.fair_solves, 2);
    double e2 = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    print_message("refits: 2 solves %.4f, 6 solves %.4f\n", e2, e6);
    assert_true(e6 < 0.05 && e2 < 0.08);
    assert_closed_genus0(out);
    free(out);
    /* triharmonic: three fixed rings, closes the same hole on the sphere */
    o.fair_tolerance = 0;
    o.fair_iterations = 3;
    o.fairing = HK_FAIR_TRIHARMONIC;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    double e_tri = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    print_message("triharmonic: %.4f\n", e_tri);
    assert_int_equal(st.fair_solves, 3);
    assert_true(e_tri < 0.02); /* measured 0.0052 (biharmonic 0.028) */
    assert_closed_genus0(out);
    free(out);
    free(m);
}

/* The cap above height 0.3 removed from a unit sphere (rim radius 0.95): plain biharmonic
 * fairing comes back far too flat (measured 0.19 of the radius: averaging the Laplacian
 * vectors Hn of differently oriented boundary normals shrinks them), fair_curvature keeps the
 * outside's mean curvature and closes it within 1% (measured 0.0046 with 5 solves). */
static void test_fair_curvature_large_cap(void **state)
{
    (void)state;
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 4, 1.0), 0);
    const double up[3] = {0, 0.1, 1};
    hf_cut_cap(m, up, 0.3);
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    hk_mesh *out;
    hkp_liepa_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    double eb = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    free(out);
    o.fair_curvature = 1;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(st.holes_filled, 1);
    assert_int_equal(st.fair_solves, 5);
    double ec = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    assert_closed_genus0(out);
    free(out);
    /* only biharmonic with cotangent weights uses it: triharmonic output is unchanged */
    o.fairing = HK_FAIR_TRIHARMONIC;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    hk_mesh *ref;
    o.fair_curvature = 0;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &ref, NULL, &st, &err), 0);
    assert_int_equal(out->vertex_count, ref->vertex_count);
    assert_memory_equal(out->positions, ref->positions, 3 * (size_t)out->vertex_count * sizeof(double));
    free(out);
    free(ref);
    print_message("large cap: biharmonic %.4f, fair_curvature %.4f (radius 1)\n", eb, ec);
    assert_true(eb > 0.1);
    assert_true(ec < 0.01);
    free(m);
}

/* The floor (floor_up): a unit sphere missing its bottom below z = -0.3 (a sole hole) stands on
 * a floor 0.3 below its lowest remaining vertex. Unclamped, the fill reaches below that floor;
 * clamped, the vertices that did are on the floor plane exactly, all others are where the
 * unclamped fill put them, and the mesh stays closed. */
static void test_floor_clamp(void **state)
{
    (void)state;
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 4, 1.0), 0);
    const double down[3] = {0, 0, -1};
    hf_cut_cap(m, down, 0.3);
    double lowest = INFINITY;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        lowest = fmin(lowest, m->positions[3 * (size_t)v + 2]);
    const double floor_z = lowest - 0.3;
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    hk_mesh *ref, *out;
    hkp_liepa_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &ref, NULL, &st, &err), 0);
    assert_int_equal(st.floor_pinned, 0);
    uint32_t below = 0;
    for (uint32_t v = st.first_new_vertex; v < ref->vertex_count; v++)
        below += ref->positions[3 * (size_t)v + 2] < floor_z;
    o.floor_up[2] = 1;
    o.floor_band = 0.3;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(out->vertex_count, ref->vertex_count);
    print_message("floor: %u of %u new vertices below the floor unclamped\n", below,
                  out->vertex_count - st.first_new_vertex);
    assert_true(below > 10);
    assert_int_equal(st.floor_pinned, below);
    for (uint32_t v = 0; v < out->vertex_count; v++) {
        const double *p = out->positions + 3 * (size_t)v, *q = ref->positions + 3 * (size_t)v;
        if (q[2] < floor_z) {
            assert_true(v >= st.first_new_vertex);
            assert_true(p[0] == q[0] && p[1] == q[1]);
            assert_true(fabs(p[2] - floor_z) < 1e-12);
        } else
            assert_memory_equal(p, q, 3 * sizeof *p);
    }
    assert_closed_genus0(out);
    free(out);
    free(ref);
    free(m);
}

/* fair_areas = mixed (Meyer's Voronoi areas, CGAL's fairing): on the two sphere caps it keeps
 * the barycentric areas' accuracy bound (both measured 0.0028 of the radius) but is a different
 * operator (output differs), still closed genus 0. */
static void test_fair_areas_mixed_caps(void **state)
{
    (void)state;
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 5, 1.0), 0);
    const double up[3] = {0, 0.1, 1}, side[3] = {1, 0.3, -0.2};
    hf_cut_cap(m, up, 0.9);
    hf_cut_cap(m, side, 0.95);
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    assert_int_equal(o.fair_areas, HK_AREAS_BARYCENTRIC);
    hk_mesh *ref, *out;
    hkp_liepa_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &ref, NULL, &st, &err), 0);
    o.fair_areas = HK_AREAS_MIXED;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_int_equal(st.holes_filled, 2);
    assert_closed_genus0(out);
    assert_int_equal(out->vertex_count, ref->vertex_count);
    double eb = hf_max_radial_error(ref, st.first_new_vertex, 1.0);
    double em = hf_max_radial_error(out, st.first_new_vertex, 1.0);
    print_message("sphere caps: barycentric areas %.4f, mixed %.4f (radius 1)\n", eb, em);
    assert_true(em < 0.012);
    assert_memory_not_equal(out->positions + 3 * (size_t)st.first_new_vertex,
                            ref->positions + 3 * (size_t)st.first_new_vertex,
                            3 * (size_t)(out->vertex_count - st.first_new_vertex) * sizeof(double));
    free(out);
    free(ref);
    free(m);
}

/* Mixed areas on a sheared grid, where every triangle is obtuse (the half / quarter split):
 * biharmonic fairing with the interior lifted off the plane must bring it back exactly, i.e. M
 * stays positive and the system definite. */
static void test_fair_areas_mixed_obtuse_plane(void **state)
{
    (void)state;
    enum { N = 9 };
    double P[3 * N * N];
    uint32_t T[6 * (N - 1) * (N - 1)];
    uint8_t fr[N * N];
    uint32_t tc = 0;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            int v = j * N + i;
            P[3 * v] = i + 0.9 * j; /* shear: the angle at (i+1, j) is obtuse */
            P[3 * v + 1] = 0.35 * j;
            int inner = i >= 2 && i < N - 2 && j >= 2 && j < N - 2;
            fr[v] = (uint8_t)inner;
            P[3 * v + 2] = inner ? 0.3 * sin(1.7 * v) : 0;
        }
    for (int j = 0; j + 1 < N; j++)
        for (int i = 0; i + 1 < N; i++) {
            uint32_t a = (uint32_t)(j * N + i), b = a + 1, c = a + N, d = c + 1;
            uint32_t t2[6] = {a, b, d, a, d, c};
            memcpy(T + 3 * tc, t2, sizeof t2);
            tc += 2;
        }
    hkp_fair_params fp = {HK_FAIR_BIHARMONIC, HK_WEIGHTS_COTANGENT, 3, 0, 0, HK_AREAS_MIXED};
    hkp_diag err = {{0}, NULL, NULL};
    uint32_t solves = 0;
    assert_int_equal(hkp_fair_vertices_ex(P, N * N, T, tc, fr, &fp, &solves, &err), 0);
    assert_int_equal(solves, 3);
    for (int v = 0; v < N * N; v++)
        assert_true(fabs(P[3 * v + 2]) < 1e-9);
}

/* Holes touching at one vertex (a pinched loop through it), holes one edge apart, and a large
 * loop that needs chord splits: all closed into one genus-0 manifold. */
static void test_pinched_and_adjacent(void **state)
{
    (void)state;
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 4, 1.0), 0);
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL), 0);
    unsigned char *drop = calloc(m->triangle_count, 1);
    /* vertex 0: remove triangles 0 and 3 of its fan (non-adjacent): two holes meeting at 0 */
    uint32_t v = 0, nf = t.vt_offset[v + 1] - t.vt_offset[v];
    assert_true(nf >= 5);
    drop[t.vt_tri[t.vt_offset[v]]] = 1;
    /* the fan is ascending by id, not by angle: pick a triangle that shares no edge with it */
    uint32_t f0 = t.vt_tri[t.vt_offset[v]];
    for (uint32_t k = 1; k < nf; k++) {
        uint32_t f = t.vt_tri[t.vt_offset[v] + k];
        int shares = 0;
        for (int e = 0; e < 3; e++)
            if (t.tri_nbr[3 * f0 + e] == f)
                shares = 1;
        if (!shares) {
            drop[f] = 1;
            break;
        }
    }
    /* vertex 1: its whole fan minus nothing, plus the fan of a neighbour: holes sharing an edge
     * ring; vertex 5 and its neighbour's fan make one bigger hole with an interior edge. */
    for (uint32_t w = 1; w <= 2; w++)
        for (uint32_t k = t.vt_offset[w]; k < t.vt_offset[w + 1]; k++)
            drop[t.vt_tri[k]] = 1;
    /* a large ring-shaped band hole: triangles with 0.2 < z < 0.3 on the far side */
    for (uint32_t f = 0; f < m->triangle_count; f++) {
        double z = 0, x = 0;
        for (int k = 0; k < 3; k++) {
            z += m->positions[3 * m->triangles[3 * f + k] + 2] / 3;
            x += m->positions[3 * m->triangles[3 * f + k]] / 3;
        }
        if (z > -0.35 && z < -0.2 && x < 0.3)
            drop[f] = 1;
    }
    hkp_topo_free(&t);
    hf_remove_triangles(m, drop);
    free(drop);
    hkp_closed_report r;
    assert_int_equal(closed_check(m, &r), 0);
    assert_true(r.boundary_loops >= 3);
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    o.dp_max = 16; /* force chord splitting of the band hole */
    hk_mesh *out;
    hkp_liepa_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_true(st.chord_splits > 0);
    assert_int_equal(st.holes_left, 0);
    assert_closed_genus0(out);
    assert_true(hf_max_radial_error(out, st.first_new_vertex, 1.0) < 0.05);
    free(out);
    /* limits leave holes open */
    o.max_hole_edges = 5;
    assert_int_equal(hkp_liepa_fill(m, &o, &hf_alloc, &out, NULL, &st, &err), 0);
    assert_true(st.holes_left > 0);
    assert_int_equal(closed_check(out, &r), 0);
    assert_int_equal(r.boundary_loops, st.holes_left);
    free(out);
    free(m);
}

/* Bad indices are rejected with a message naming the triangle. */
static void test_bad_input(void **state)
{
    (void)state;
    double P[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint32_t T[3] = {0, 1, 7};
    hk_mesh m = {sizeof(hk_mesh), 0, 3, 1, P, NULL, NULL, T}, *out;
    hkp_liepa_opts o;
    hkp_liepa_opts_default(&o);
    hkp_liepa_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_liepa_fill(&m, &o, &hf_alloc, &out, NULL, &st, &err), HK_ERR_FAILED);
    assert_non_null(strstr(err.err, "triangle 0"));
}

static void test_volumetric_watertight(void **state)
{
    (void)state;
    for (int keep = 0; keep < 2; keep++) {
        hk_mesh *m;
        assert_int_equal(hf_icosphere(&m, 4, 0.1), 0);
        const double up[3] = {0, 0.2, 1}, down[3] = {0.1, 0, -1};
        hf_cut_cap(m, up, 0.08);
        hf_cut_cap(m, down, 0.085);
        hkp_volfill_opts o;
        hkp_volfill_opts_default(&o, 1.0);
        o.voxel = 0.006;
        o.keep_original = keep;
        hk_mesh *out;
        hkp_volfill_stats st;
        hkp_diag err = {{0}, NULL, NULL};
        assert_int_equal(hkp_volfill(m, &o, &hf_alloc, &out, &st, &err), 0);
        assert_true(st.unknown_voxels > 0);
        assert_closed_genus0(out);
        /* the filled surface stays near the sphere */
        double e = hf_max_radial_error(out, keep ? m->vertex_count : 0, 0.1);
        print_message("volumetric keep_original=%d: %u triangles, max radial error %.4f\n", keep,
                      out->triangle_count, e);
        /* caps of height 0.02 at voxel 0.006: the diffused surface may sag a little below the
         * flat fill (measured 0.025 extracted, less when the scan is kept) */
        assert_true(e < 0.03);
        free(out);
        free(m);
    }
}

/* A band of new vertices between a colour-200 cap and a colour-50 cap: harmonic colours stay in
 * [50, 200] and never decrease towards the bright side along an edge. */
static void test_harmonic_colour_monotone(void **state)
{
    (void)state;
    hk_mesh *m;
    assert_int_equal(hf_icosphere(&m, 4, 1.0), 0);
    uint8_t *is_new = calloc(m->vertex_count, 1);
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        double z = m->positions[3 * v + 2];
        is_new[v] = fabs(z) < 0.4;
        uint8_t c = z >= 0.4 ? 200 : z <= -0.4 ? 50 : 0;
        memset(m->colors + 3 * v, c, 3);
    }
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(hkp_colour_harmonic(m, is_new, &err), 0);
    uint32_t checked = 0;
    for (uint32_t f = 0; f < m->triangle_count; f++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = m->triangles[3 * f + k], b = m->triangles[3 * f + (k + 1) % 3];
            if (!is_new[a])
                continue;
            assert_true(m->colors[3 * a] >= 50 && m->colors[3 * a] <= 200);
            double za = m->positions[3 * a + 2], zb = m->positions[3 * b + 2];
            if (is_new[b] && za > zb + 0.03) {
                assert_true(m->colors[3 * a] + 2 >= m->colors[3 * b]);
                checked++;
            }
        }
    assert_true(checked > 100);
    /* the middle is mid-grey */
    for (uint32_t v = 0; v < m->vertex_count; v++)
        if (fabs(m->positions[3 * v + 2]) < 0.02)
            assert_true(abs((int)m->colors[3 * v] - 125) <= 12);
    free(is_new);
    free(m);
}

static void test_sparse_solver(void **state)
{
    (void)state;
    /* 1-D Poisson: tridiagonal 2,-1 */
    uint32_t n = 1000;
    hkp_sparse *s = hkp_sparse_new(n, 3 * n);
    for (uint32_t i = 0; i < n; i++) {
        hkp_sparse_add(s, i, i, 2.0);
        if (i + 1 < n) {
            hkp_sparse_add(s, i, i + 1, -1.0);
            hkp_sparse_add(s, i + 1, i, -1.0);
        }
    }
    assert_int_equal(hkp_sparse_add(s, n, 0, 1.0), -1);
    hkp_diag err = {{0}, NULL, NULL};
    hkp_sparse_factor *f = hkp_sparse_factorize(s, &err);
    assert_non_null(f);
    double *b = calloc(2 * n, sizeof *b), *x = calloc(2 * n, sizeof *x);
    b[0] = 1;         /* x_i = (n - i) / (n + 1) */
    b[n + n - 1] = 1; /* x_i = (i + 1) / (n + 1) */
    assert_int_equal(hkp_sparse_solve(f, b, x, 2), 0);
    for (uint32_t i = 0; i < n; i++) {
        assert_true(fabs(x[i] - (double)(n - i) / (n + 1)) < 1e-9);
        assert_true(fabs(x[n + i] - (double)(i + 1) / (n + 1)) < 1e-9);
    }
    hkp_sparse_factor_free(f);
    hkp_sparse_free(s);
    /* not positive definite */
    s = hkp_sparse_new(2, 4);
    hkp_sparse_add(s, 0, 0, 1.0);
    hkp_sparse_add(s, 1, 1, -1.0);
    assert_null(hkp_sparse_factorize(s, &err));
    assert_non_null(strstr(err.err, "positive definite"));
    hkp_sparse_free(s);
    free(b);
    free(x);
}

/* Lower-triangle CSC of a g x g grid graph (5-point stencil): column i holds i, its right
 * neighbour i + 1 and the one below, i + g. */
static uint32_t grid_pattern(uint32_t g, uint32_t *cp, uint32_t *ri)
{
    uint32_t k = 0;
    for (uint32_t y = 0; y < g; y++)
        for (uint32_t x = 0; x < g; x++) {
            uint32_t i = y * g + x;
            cp[i] = k;
            ri[k++] = i;
            if (x + 1 < g)
                ri[k++] = i + 1;
            if (y + 1 < g)
                ri[k++] = i + g;
        }
    cp[g * g] = k;
    return k;
}

/* Values of a weighted grid Laplacian plus shift * I (SPD for shift > 0), edge weights from
 * a small LCG seeded by seed. */
static void grid_values(uint32_t g, const uint32_t *cp, const uint32_t *ri, double *val,
                        uint32_t seed, double shift)
{
    uint32_t n = g * g, st = seed;
    double *diag = calloc(n, sizeof *diag);
    assert_non_null(diag);
    for (uint32_t j = 0; j < n; j++)
        for (uint32_t q = cp[j] + 1; q < cp[j + 1]; q++) {
            st = st * 1664525u + 1013904223u;
            double w = 0.5 + (double)(st >> 8) / (double)(1u << 24);
            val[q] = -w;
            diag[j] += w;
            diag[ri[q]] += w;
        }
    for (uint32_t j = 0; j < n; j++)
        val[cp[j]] = diag[j] + shift;
    free(diag);
}

/* max |A x - b| over nrhs columns, A symmetric from its lower-triangle CSC */
static double lower_residual(uint32_t n, const uint32_t *cp, const uint32_t *ri,
                             const double *val, const double *x, const double *b, uint32_t nrhs)
{
    double worst = 0;
    double *ax = calloc(n, sizeof *ax);
    assert_non_null(ax);
    for (uint32_t c = 0; c < nrhs; c++) {
        const double *xc = x + (size_t)c * n;
        memset(ax, 0, n * sizeof *ax);
        for (uint32_t j = 0; j < n; j++)
            for (uint32_t q = cp[j]; q < cp[j + 1]; q++) {
                uint32_t i = ri[q];
                ax[i] += val[q] * xc[j];
                if (i != j)
                    ax[j] += val[q] * xc[i];
            }
        for (uint32_t i = 0; i < n; i++)
            worst = fmax(worst, fabs(ax[i] - b[(size_t)c * n + i]));
    }
    free(ax);
    return worst;
}

static void test_sparse_pattern_refactorize(void **state)
{
    (void)state;
    const uint32_t g = 40, n = g * g, nrhs = 3;
    uint32_t *cp = malloc((n + 1) * sizeof *cp), *ri = malloc(3 * (size_t)n * sizeof *ri);
    double *b = malloc((size_t)nrhs * n * sizeof *b), *x1 = malloc((size_t)nrhs * n * sizeof *x1);
    double *x2 = malloc((size_t)nrhs * n * sizeof *x2), *x0 = malloc((size_t)nrhs * n * sizeof *x0);
    assert_true(cp && ri && b && x1 && x2 && x0);
    uint32_t nnz = grid_pattern(g, cp, ri);
    assert_int_equal(nnz, n + 2 * g * (g - 1));
    for (uint32_t k = 0; k < nrhs * n; k++)
        b[k] = sin(0.37 * k) + (k % n == n / 2 ? 10 : 0);
    hkp_diag err = {{0}, NULL, NULL};

    hkp_sparse_pattern *p = hkp_sparse_pattern_new(n, cp, ri, &err);
    assert_non_null(p);
    assert_int_equal(hkp_sparse_pattern_size(p), n);
    double *val = hkp_sparse_pattern_values(p);
    /* solving before any factorisation is refused */
    assert_int_equal(hkp_sparse_pattern_solve(p, b, x0, nrhs), -1);
    grid_values(g, cp, ri, val, 1, 0.01);
    assert_int_equal(hkp_sparse_pattern_factorize(p, &err), 0);
    assert_int_equal(hkp_sparse_pattern_solve(p, b, x0, nrhs), 0);
    assert_true(lower_residual(n, cp, ri, val, x0, b, nrhs) < 1e-9);

    /* not positive definite: a negative diagonal; reported, solves refused, pattern reusable */
    val[cp[n / 3]] = -5;
    err.err[0] = 0;
    assert_int_equal(hkp_sparse_pattern_factorize(p, &err), -1);
    assert_non_null(strstr(err.err, "not positive definite"));
    assert_int_equal(hkp_sparse_pattern_solve(p, b, x1, nrhs), -1);

    /* new values on the same pattern: numeric refactorisation only */
    grid_values(g, cp, ri, val, 99, 0.5);
    assert_int_equal(hkp_sparse_pattern_factorize(p, &err), 0);
    assert_int_equal(hkp_sparse_pattern_solve(p, b, x1, nrhs), 0);
    assert_true(lower_residual(n, cp, ri, val, x1, b, nrhs) < 1e-9);
    /* the solution did change (the old factorisation was not reused) */
    double moved = 0;
    for (uint32_t k = 0; k < nrhs * n; k++)
        moved = fmax(moved, fabs(x1[k] - x0[k]));
    assert_true(moved > 1e-3);

    /* a fresh pattern with the same values (own analysis) gives the same solution */
    hkp_sparse_pattern *q = hkp_sparse_pattern_new(n, cp, ri, &err);
    assert_non_null(q);
    memcpy(hkp_sparse_pattern_values(q), val, nnz * sizeof *val);
    assert_int_equal(hkp_sparse_pattern_factorize(q, &err), 0);
    memcpy(x2, b, (size_t)nrhs * n * sizeof *x2);
    assert_int_equal(hkp_sparse_pattern_solve(q, x2, x2, nrhs), 0); /* in place */
    for (uint32_t k = 0; k < nrhs * n; k++)
        assert_true(fabs(x1[k] - x2[k]) <= 1e-12 * (1 + fabs(x2[k])));
    hkp_sparse_pattern_free(q);

    /* and so does the triplet API (upper triangle) with the same matrix */
    hkp_sparse *s = hkp_sparse_new(n, 2 * (size_t)nnz);
    assert_non_null(s);
    for (uint32_t j = 0; j < n; j++)
        for (uint32_t k = cp[j]; k < cp[j + 1]; k++) {
            assert_int_equal(hkp_sparse_add(s, ri[k], j, val[k]), 0);
            if (ri[k] != j)
                assert_int_equal(hkp_sparse_add(s, j, ri[k], val[k]), 0);
        }
    hkp_sparse_factor *f = hkp_sparse_factorize(s, &err);
    assert_non_null(f);
    assert_int_equal(hkp_sparse_solve(f, b, x2, nrhs), 0);
    for (uint32_t k = 0; k < nrhs * n; k++)
        assert_true(fabs(x1[k] - x2[k]) <= 1e-9 * (1 + fabs(x2[k])));
    hkp_sparse_factor_free(f);
    hkp_sparse_free(s);
    hkp_sparse_pattern_free(p);

    /* malformed patterns are refused, naming the column */
    uint32_t bad_cp[3] = {0, 2, 3}, bad_up[3] = {0, 1, 0}, bad_order[3] = {1, 0, 1};
    assert_null(hkp_sparse_pattern_new(2, bad_cp, bad_up, &err)); /* above diagonal */
    assert_non_null(strstr(err.err, "column 1"));
    assert_null(hkp_sparse_pattern_new(2, bad_cp, bad_order, &err)); /* unsorted */
    assert_non_null(strstr(err.err, "column 0"));
    uint32_t dec_cp[3] = {0, 2, 1};
    assert_null(hkp_sparse_pattern_new(2, dec_cp, bad_up, &err));
    assert_non_null(strstr(err.err, "column 1"));
    /* empty system: trivially factorised */
    uint32_t zero = 0;
    hkp_sparse_pattern *e = hkp_sparse_pattern_new(0, &zero, NULL, &err);
    assert_non_null(e);
    assert_int_equal(hkp_sparse_pattern_factorize(e, &err), 0);
    assert_int_equal(hkp_sparse_pattern_solve(e, b, x0, nrhs), 0);
    hkp_sparse_pattern_free(e);
    free(cp);
    free(ri);
    free(b);
    free(x0);
    free(x1);
    free(x2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sparse_solver),
        cmocka_unit_test(test_sparse_pattern_refactorize),
        cmocka_unit_test(test_sphere_caps_biharmonic),
        cmocka_unit_test(test_fair_curvature_large_cap),
        cmocka_unit_test(test_fair_areas_mixed_caps),
        cmocka_unit_test(test_fair_areas_mixed_obtuse_plane),
        cmocka_unit_test(test_pinched_and_adjacent),
        cmocka_unit_test(test_mask_iterations_determinism),
        cmocka_unit_test(test_restricted_triangulation),
        cmocka_unit_test(test_fair_refit_tolerance),
        cmocka_unit_test(test_floor_clamp),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_volumetric_watertight),
        cmocka_unit_test(test_harmonic_colour_monotone),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
