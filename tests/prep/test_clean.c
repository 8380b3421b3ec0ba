/* clean.mesh core: every repair on a small crafted mesh, then the six shared scans. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_clock.h"
#include "hk_geom.h"
#include "hk_mesh_topo.h"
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

/* ---- helpers ---- */

typedef struct tmesh {
    uint32_t nv, nt;
    double pos[3 * 4096];
    uint8_t col[3 * 4096];
    float nrm[3 * 4096];
    uint32_t tri[3 * 8192];
} tmesh;

static uint32_t add_v(tmesh *m, double x, double y, double z)
{
    hkp_v3_set(m->pos + 3 * m->nv, x, y, z);
    for (int k = 0; k < 3; k++)
        m->col[3 * m->nv + (uint32_t)k] = (uint8_t)((m->nv * 7 + (uint32_t)k * 31) & 0xff);
    return m->nv++;
}
static void add_t(tmesh *m, uint32_t a, uint32_t b, uint32_t c)
{
    m->tri[3 * m->nt] = a;
    m->tri[3 * m->nt + 1] = b;
    m->tri[3 * m->nt + 2] = c;
    m->nt++;
}

/* Outward octahedron-subdivided sphere: 8 * 4^level faces, centre c, radius r. */
static void add_sphere(tmesh *m, const double c[3], double r, int rings, int segs)
{
    uint32_t base = m->nv;
    add_v(m, c[0], c[1], c[2] + r);
    for (int i = 1; i < rings; i++)
        for (int j = 0; j < segs; j++) {
            double th = M_PI * i / rings, ph = 2 * M_PI * j / segs;
            add_v(m, c[0] + r * sin(th) * cos(ph), c[1] + r * sin(th) * sin(ph), c[2] + r * cos(th));
        }
    uint32_t south = add_v(m, c[0], c[1], c[2] - r);
#define V(i, j) (base + 1 + (uint32_t)(((i)-1) * segs + ((j) % segs)))
    for (int j = 0; j < segs; j++)
        add_t(m, base, V(1, j), V(1, j + 1));
    for (int i = 1; i < rings - 1; i++)
        for (int j = 0; j < segs; j++) {
            add_t(m, V(i, j), V(i + 1, j), V(i + 1, j + 1));
            add_t(m, V(i, j), V(i + 1, j + 1), V(i, j + 1));
        }
    for (int j = 0; j < segs; j++)
        add_t(m, south, V(rings - 1, j + 1), V(rings - 1, j));
#undef V
}

static td_mesh view(tmesh *m, int with_normals)
{
    td_mesh v = {m->nv, m->nt, m->pos, with_normals ? m->nrm : NULL, m->col, m->tri, NULL};
    return v;
}

static double signed_volume(const td_mesh *m)
{
    double c[3] = {0, 0, 0};
    for (uint32_t v = 0; v < m->vertex_count; v++)
        hkp_v3_add(c, c, m->positions + 3 * v);
    hkp_v3_scale(c, c, 1.0 / m->vertex_count);
    double vol = 0;
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *f = m->triangles + 3 * t;
        vol += hkp_tet_volume(c, m->positions + 3 * f[0], m->positions + 3 * f[1],
                             m->positions + 3 * f[2]);
    }
    return vol;
}

static void summarize(const td_mesh *m, hkp_topo_summary *s)
{
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL), 0);
    assert_int_equal(hkp_topo_summarize(&t, s), 0);
    hkp_topo_free(&t);
}

/* Every output vertex carries the colour of an input vertex at the same position. */
static void check_colours(const td_mesh *in, const td_mesh *out)
{
    for (uint32_t v = 0; v < out->vertex_count; v++) {
        int ok = 0;
        for (uint32_t u = 0; u < in->vertex_count && !ok; u++)
            ok = hkp_v3_dist(in->positions + 3 * u, out->positions + 3 * v) == 0 &&
                 memcmp(in->colors + 3 * u, out->colors + 3 * v, 3) == 0;
        assert_true(ok);
    }
}

static void run_clean(const td_mesh *in, const hkp_clean_params *p, td_mesh *out,
                      hkp_clean_stats *st)
{
    hkp_diag err = {{0}, NULL, NULL};
    hk_status rc = td_clean(in, p, out, st, &err);
    if (rc != HK_OK)
        print_error("clean failed: %s\n", err.err);
    assert_int_equal(rc, HK_OK);
}

/* ---- crafted cases ---- */

static void test_merge_vertices(void **state)
{
    (void)state;
    static tmesh m;
    memset(&m, 0, sizeof m);
    /* two triangles of a unit quad, each with its own copies of the shared edge; one copy is
     * 1e-9 off (near-coincident), one vertex unused */
    add_v(&m, 0, 0, 0);
    add_v(&m, 1, 0, 0);
    add_v(&m, 1, 1, 0);
    add_v(&m, 0, 0, 0);
    add_v(&m, 1, 1, 1e-9);
    add_v(&m, 0, 1, 0);
    add_v(&m, 5, 5, 5); /* unreferenced */
    add_t(&m, 0, 1, 2);
    add_t(&m, 3, 4, 5);
    td_mesh in = view(&m, 0), out;
    hkp_clean_params p;
    hkp_clean_params_default(&p);
    hkp_clean_stats st;
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.merged_vertices, 2);
    assert_int_equal(st.unreferenced_vertices, 1);
    assert_int_equal(out.vertex_count, 4);
    assert_int_equal(out.triangle_count, 2);
    hkp_topo_summary s;
    summarize(&out, &s);
    assert_int_equal(s.components_by_edge, 1);
    assert_int_equal(s.boundary_edges, 4);
    check_colours(&in, &out);
    td_mesh_free(&out);

    /* absolute tolerance below the offset: the near-coincident copy stays separate */
    p.merge_relative = 0;
    p.merge_tolerance = 1e-12;
    p.min_component_area_fraction = 0;
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.merged_vertices, 1);
    assert_true(st.merge_distance == 1e-12);
    /* the two faces now meet only at vertex 0, a bow-tie that gets split */
    assert_int_equal(st.nonmanifold_vertices_fixed, 1);
    assert_int_equal(out.vertex_count, 6);
    td_mesh_free(&out);
}

static void test_degenerate_and_duplicate(void **state)
{
    (void)state;
    static tmesh m;
    memset(&m, 0, sizeof m);
    double c[3] = {0, 0, 0};
    add_sphere(&m, c, 1.0, 8, 12);
    uint32_t nt0 = m.nt;
    add_t(&m, 1, 1, 2);               /* repeated index */
    uint32_t a = add_v(&m, 3, 0, 0), b = add_v(&m, 4, 0, 0), d = add_v(&m, 5, 0, 0);
    add_t(&m, a, b, d);               /* collinear: zero area */
    add_t(&m, m.tri[3], m.tri[4], m.tri[5]); /* duplicate of face 1 */
    add_t(&m, m.tri[6], m.tri[8], m.tri[7]); /* face 2 reversed */
    td_mesh in = view(&m, 0), out;
    hkp_clean_params p;
    hkp_clean_params_default(&p);
    hkp_clean_stats st;
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.degenerate_faces, 2);
    assert_int_equal(st.duplicate_faces, 2);
    assert_int_equal(st.unreferenced_vertices, 3);
    assert_int_equal(out.triangle_count, nt0);
    hkp_topo_summary s;
    summarize(&out, &s);
    assert_true(s.closed && s.oriented && s.edge_manifold);
    assert_int_equal(s.euler, 2);
    assert_int_equal(st.flipped_faces, 0);
    td_mesh_free(&out);
}

static void test_debris(void **state)
{
    (void)state;
    static tmesh m;
    memset(&m, 0, sizeof m);
    double c0[3] = {0, 0, 0}, c1[3] = {5, 0, 0}, c2[3] = {0, 5, 0};
    add_sphere(&m, c0, 1.0, 10, 16);
    uint32_t big = m.nt;
    add_sphere(&m, c1, 0.05, 4, 6); /* 0.25% of the area: debris */
    uint32_t small = m.nt - big;
    add_sphere(&m, c2, 0.9, 10, 16); /* 81%: kept unless keep_largest_only */
    uint32_t second = m.nt - big - small;
    td_mesh in = view(&m, 0), out;
    hkp_clean_params p;
    hkp_clean_params_default(&p);
    hkp_clean_stats st;
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.debris_components, 1);
    assert_int_equal(st.debris_faces, small);
    assert_int_equal(out.triangle_count, big + second);
    assert_int_equal(st.components, 2);
    td_mesh_free(&out);

    p.keep_largest_only = 1;
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.debris_components, 2);
    assert_int_equal(out.triangle_count, big);
    /* the largest sphere is the one at the origin */
    for (uint32_t v = 0; v < out.vertex_count; v++)
        assert_true(hkp_v3_len(out.positions + 3 * v) < 1.0 + 1e-12);
    td_mesh_free(&out);

    p.keep_largest_only = 0;
    p.min_component_area_fraction = 0;
    p.min_component_face_fraction = 0.5; /* small sphere has far fewer faces */
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.debris_components, 1);
    td_mesh_free(&out);
}

static void test_nonmanifold_edge(void **state)
{
    (void)state;
    static tmesh m;
    memset(&m, 0, sizeof m);
    double c[3] = {0, 0, 0};
    add_sphere(&m, c, 1.0, 10, 16);
    uint32_t nt0 = m.nt;
    /* a fin on the edge of face 20, sticking out of the surface */
    uint32_t e0 = m.tri[60], e1 = m.tri[61];
    double mid[3], out_pt[3];
    hkp_v3_add(mid, m.pos + 3 * e0, m.pos + 3 * e1);
    hkp_v3_scale(out_pt, mid, 0.5 * 1.5);
    uint32_t f = add_v(&m, out_pt[0], out_pt[1], out_pt[2]);
    add_t(&m, e0, e1, f);
    td_mesh in = view(&m, 0), out;
    hkp_topo_summary s;
    summarize(&in, &s);
    assert_int_equal(s.nonmanifold_edges, 1);
    hkp_clean_params p;
    hkp_clean_params_default(&p);
    hkp_clean_stats st;
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.nonmanifold_edges_fixed, 1);
    assert_int_equal(st.nonmanifold_faces_removed, 1);
    assert_int_equal(out.triangle_count, nt0);
    summarize(&out, &s);
    assert_true(s.edge_manifold && s.closed && s.oriented);
    /* the fin vertex is gone */
    for (uint32_t v = 0; v < out.vertex_count; v++)
        assert_true(hkp_v3_len(out.positions + 3 * v) < 1.0 + 1e-12);
    td_mesh_free(&out);
}

static void test_bowtie(void **state)
{
    (void)state;
    static tmesh m;
    memset(&m, 0, sizeof m);
    /* two tetrahedra sharing only vertex 0 */
    add_v(&m, 0, 0, 0);
    add_v(&m, 1, 0, 0);
    add_v(&m, 0, 1, 0);
    add_v(&m, 0, 0, 1);
    add_v(&m, -1, 0, 0);
    add_v(&m, 0, -1, 0);
    add_v(&m, 0, 0, -1);
    add_t(&m, 0, 2, 1);
    add_t(&m, 0, 1, 3);
    add_t(&m, 0, 3, 2);
    add_t(&m, 1, 2, 3);
    add_t(&m, 0, 5, 4);
    add_t(&m, 0, 4, 6);
    add_t(&m, 0, 6, 5);
    add_t(&m, 4, 5, 6);
    td_mesh in = view(&m, 0), out;
    hkp_topo_summary s;
    summarize(&in, &s);
    assert_int_equal(s.nonmanifold_vertices, 1);
    hkp_clean_params p;
    hkp_clean_params_default(&p);
    hkp_clean_stats st;
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.nonmanifold_vertices_fixed, 1);
    assert_int_equal(st.vertices_added, 1);
    assert_int_equal(out.vertex_count, 8);
    summarize(&out, &s);
    assert_int_equal(s.nonmanifold_vertices, 0);
    assert_int_equal(s.components_by_vertex, 2);
    assert_true(s.closed && s.oriented);
    check_colours(&in, &out);
    td_mesh_free(&out);
}

static void test_orientation(void **state)
{
    (void)state;
    static tmesh m;
    memset(&m, 0, sizeof m);
    double c[3] = {0.3, -0.2, 0.1};
    add_sphere(&m, c, 2.0, 12, 20);
    /* outward normals, then flip every third face */
    for (uint32_t v = 0; v < m.nv; v++) {
        double n[3];
        hkp_v3_sub(n, m.pos + 3 * v, c);
        hkp_v3_normalize(n);
        for (int k = 0; k < 3; k++)
            m.nrm[3 * v + (uint32_t)k] = (float)n[k];
    }
    uint32_t orig[3 * 8192];
    memcpy(orig, m.tri, sizeof orig);
    uint32_t flipped = 0;
    for (uint32_t t = 0; t < m.nt; t += 3, flipped++) {
        uint32_t x = m.tri[3 * t + 1];
        m.tri[3 * t + 1] = m.tri[3 * t + 2];
        m.tri[3 * t + 2] = x;
    }
    td_mesh in = view(&m, 1), out;
    hkp_clean_params p;
    hkp_clean_params_default(&p);
    hkp_clean_stats st;
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.flipped_faces, flipped);
    assert_int_equal(st.orientation_conflicts, 0);
    assert_int_equal(st.normals_flipped, 0);
    assert_memory_equal(out.triangles, orig, 3 * m.nt * sizeof(uint32_t));
    assert_true(signed_volume(&out) > 0);
    td_mesh_free(&out);

    /* the whole sphere inside out, normals inward too: everything flips back */
    for (uint32_t t = 0; t < m.nt; t++) {
        m.tri[3 * t] = orig[3 * t];
        m.tri[3 * t + 1] = orig[3 * t + 2];
        m.tri[3 * t + 2] = orig[3 * t + 1];
    }
    for (uint32_t i = 0; i < 3 * m.nv; i++)
        m.nrm[i] = -m.nrm[i];
    run_clean(&in, &p, &out, &st);
    assert_int_equal(st.flipped_faces, m.nt);
    assert_int_equal(st.normals_flipped, m.nv);
    assert_true(signed_volume(&out) > 0);
    for (uint32_t v = 0; v < out.vertex_count; v++) {
        double r[3];
        hkp_v3_sub(r, out.positions + 3 * v, c);
        assert_true(r[0] * out.normals[3 * v] + r[1] * out.normals[3 * v + 1] +
                        r[2] * out.normals[3 * v + 2] > 0);
    }
    td_mesh_free(&out);
}

static void test_bad_input(void **state)
{
    (void)state;
    double pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint32_t tri[3] = {0, 1, 3};
    td_mesh in = {3, 1, pos, NULL, NULL, tri, NULL}, out;
    hkp_clean_params p;
    hkp_clean_params_default(&p);
    hkp_clean_stats st;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(td_clean(&in, &p, &out, &st, &err), HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "triangle 0");
    tri[2] = 2;
    pos[4] = NAN;
    assert_int_equal(td_clean(&in, &p, &out, &st, &err), HK_ERR_INPUT);
    HK_ASSERT_CONTAINS(err.err, "vertex 1");
}

/* ---- the shared scans ---- */


/* Fraction of torso faces (height band of the chest, near the vertical axis)
 * whose normal points away from the body's vertical (z) axis. */
static double torso_outward_fraction(const td_mesh *m)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (uint32_t v = 0; v < m->vertex_count; v++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], m->positions[3 * v + (uint32_t)k]);
            hi[k] = fmax(hi[k], m->positions[3 * v + (uint32_t)k]);
        }
    double h = hi[2] - lo[2], z0 = lo[2] + 0.62 * h, z1 = lo[2] + 0.75 * h; /* the chest */
    double cx = 0, cy = 0;
    uint32_t n = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        double z = m->positions[3 * v + 2];
        if (z > z0 && z < z1) {
            cx += m->positions[3 * v];
            n++;
        }
    }
    cx /= n;
    /* front/back centre from the torso only: hands held in front would pull it forward */
    n = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        double z = m->positions[3 * v + 2];
        if (z > z0 && z < z1 && fabs(m->positions[3 * v] - cx) < 0.08 * h) {
            cy += m->positions[3 * v + 1];
            n++;
        }
    }
    cy /= n;
    uint32_t good = 0, all = 0;
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const uint32_t *f = m->triangles + 3 * t;
        double nn[3], cen[3] = {0, 0, 0};
        hkp_tri_normal(nn, m->positions + 3 * f[0], m->positions + 3 * f[1], m->positions + 3 * f[2]);
        for (int k = 0; k < 3; k++)
            hkp_v3_add(cen, cen, m->positions + 3 * f[k]);
        hkp_v3_scale(cen, cen, 1.0 / 3);
        if (cen[2] < z0 || cen[2] > z1)
            continue;
        double rx = cen[0] - cx, ry = cen[1] - cy;
        if (fabs(rx) > 0.08 * h)
            continue; /* the arms hang beside the chest, left/right along x */
        all++;
        good += rx * nn[0] + ry * nn[1] > 0;
    }
    return all ? (double)good / all : 0;
}

static void test_shared_scans(void **state)
{
    (void)state;
    if (!hk_shared_data_dir())
        HK_SKIP_NO_SHARED();
    for (int b = 0; b < 6; b++) {
        char path[1024];
        td_mesh in, out;
        assert_int_equal(td_load_ply(td_body_path(path, sizeof path, td_bodies[b], "scan.ply"), &in), 0);
        hkp_topo_summary s0, s;
        summarize(&in, &s0);
        hkp_clean_params p;
        hkp_clean_params_default(&p);
        hkp_clean_stats st;
        double t0 = hkp_now();
        run_clean(&in, &p, &out, &st);
        double dt = hkp_now() - t0;
        summarize(&out, &s);
        double frac = torso_outward_fraction(&out);
        double vol = signed_volume(&out);
        print_message("%-22s %6u V %6u F -> %6u V %6u F | comps %u -> %u, debris %u comps %u faces, "
                      "merged %u, degen %u, dup %u, nm-edges %u, bowties %u, flipped %u | "
                      "torso outward %.4f, vol %.4g | clean %.3f s\n",
                      td_bodies[b], in.vertex_count, in.triangle_count, out.vertex_count,
                      out.triangle_count, s0.components_by_edge, s.components_by_edge,
                      st.debris_components, st.debris_faces, st.merged_vertices,
                      st.degenerate_faces, st.duplicate_faces, st.nonmanifold_edges_fixed,
                      st.nonmanifold_vertices_fixed, st.flipped_faces, frac, vol, dt);
        assert_true(s0.components_by_edge >= 15);
        assert_int_equal(s.components_by_edge, 1);
        assert_int_equal(s.components_by_vertex, 1);
        assert_int_equal(st.debris_components, s0.components_by_edge - 1);
        assert_true(s.edge_manifold);
        assert_true(s.oriented);
        assert_int_equal(s.nonmanifold_vertices, 0);
        assert_true(vol > 0);
        assert_true(frac > 0.97);
        /* the scans come outward already: nothing on the body may flip */
        assert_int_equal(st.flipped_faces, 0);
        assert_true(out.triangle_count >= 0.989 * in.triangle_count);
        assert_int_equal(s.referenced_vertices, out.vertex_count);

        if (b == 0) {
            /* scramble the winding of a third of the faces and invert the rest: clean must
             * restore exactly the original, outward winding */
            td_mesh sc = out;
            uint32_t *tri = malloc(3 * (size_t)out.triangle_count * sizeof *tri);
            for (uint32_t t = 0; t < out.triangle_count; t++) {
                const uint32_t *f = out.triangles + 3 * t;
                int keep = (t % 3) == 0;
                tri[3 * t] = f[0];
                tri[3 * t + 1] = keep ? f[1] : f[2];
                tri[3 * t + 2] = keep ? f[2] : f[1];
            }
            sc.triangles = tri;
            td_mesh fixed;
            run_clean(&sc, &p, &fixed, &st);
            assert_int_equal(fixed.triangle_count, out.triangle_count);
            assert_memory_equal(fixed.triangles, out.triangles,
                                3 * (size_t)out.triangle_count * sizeof(uint32_t));
            assert_true(st.flipped_faces > out.triangle_count / 2);
            free(tri);
            td_mesh_free(&fixed);
        }
        td_mesh_free(&in);
        td_mesh_free(&out);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_merge_vertices),  cmocka_unit_test(test_degenerate_and_duplicate),
        cmocka_unit_test(test_debris),          cmocka_unit_test(test_nonmanifold_edge),
        cmocka_unit_test(test_bowtie),          cmocka_unit_test(test_orientation),
        cmocka_unit_test(test_bad_input),       cmocka_unit_test(test_shared_scans),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
