/* hkp_topo_build (sort-based edge table) against the previous hash-map build, kept here as the
 * reference: every output array must be identical, on random meshes with degenerate, repeated
 * and non-manifold triangles and on the shared scans. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_clock.h"
#include "hk_io.h"
#include "hk_mesh_topo.h"
#include "hk_testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The hash-map build this replaced (hanimkit 9e7b04c), verbatim. */
static int ref_topo_build(hkp_mesh_topo *t, uint32_t vertex_count, const uint32_t *tris,
                  uint32_t triangle_count, uint32_t *bad_triangle)
{
    memset(t, 0, sizeof *t);
    t->vertex_count = vertex_count;
    t->triangle_count = triangle_count;
    t->tris = tris;
    size_t nt = triangle_count, nc = 3 * nt;
    for (size_t i = 0; i < nc; i++)
        if (tris[i] >= vertex_count) {
            if (bad_triangle)
                *bad_triangle = (uint32_t)(i / 3);
            return -1;
        }

    t->vt_offset = calloc((size_t)vertex_count + 1, sizeof(uint32_t));
    t->vt_tri = malloc((nc ? nc : 1) * sizeof(uint32_t));
    t->tri_edge = malloc((nc ? nc : 1) * sizeof(uint32_t));
    t->tri_nbr = malloc((nc ? nc : 1) * sizeof(uint32_t));
    t->et_tri = malloc((nc ? nc : 1) * sizeof(uint32_t));
    t->edge_v = malloc((2 * nc + 1) * sizeof(uint32_t));
    hkp_u64map map;
    int map_ok = hkp_u64map_init(&map, nc) == 0;
    if (!t->vt_offset || !t->vt_tri || !t->tri_edge || !t->tri_nbr || !t->et_tri ||
        !t->edge_v || !map_ok) {
        if (map_ok)
            hkp_u64map_free(&map);
        hkp_topo_free(t);
        return -2;
    }

    /* vertex -> triangles, a triangle listed once per distinct corner */
    for (size_t f = 0; f < nt; f++) {
        const uint32_t *v = tris + 3 * f;
        t->vt_offset[v[0] + 1]++;
        if (v[1] != v[0])
            t->vt_offset[v[1] + 1]++;
        if (v[2] != v[0] && v[2] != v[1])
            t->vt_offset[v[2] + 1]++;
    }
    for (uint32_t i = 0; i < vertex_count; i++)
        t->vt_offset[i + 1] += t->vt_offset[i];
    {
        uint32_t *fill = t->tri_nbr; /* scratch: next free slot per vertex, size >= V? */
        uint32_t *cursor = (vertex_count <= nc) ? fill : malloc((size_t)vertex_count * 4);
        if (!cursor) {
            hkp_u64map_free(&map);
            hkp_topo_free(t);
            return -2;
        }
        memcpy(cursor, t->vt_offset, (size_t)vertex_count * sizeof(uint32_t));
        for (size_t f = 0; f < nt; f++) {
            const uint32_t *v = tris + 3 * f;
            t->vt_tri[cursor[v[0]]++] = (uint32_t)f;
            if (v[1] != v[0])
                t->vt_tri[cursor[v[1]]++] = (uint32_t)f;
            if (v[2] != v[0] && v[2] != v[1])
                t->vt_tri[cursor[v[2]]++] = (uint32_t)f;
        }
        if (cursor != fill)
            free(cursor);
    }

    /* edges, numbered in order of first use */
    uint32_t ne = 0;
    for (size_t i = 0; i < nc; i++) {
        uint32_t a = tris[i], b = tris[i % 3 == 2 ? i - 2 : i + 1];
        if (a > b) {
            uint32_t s = a;
            a = b;
            b = s;
        }
        uint32_t id = hkp_u64map_put(&map, ((uint64_t)a << 32) | b, ne);
        if (id == ne) {
            t->edge_v[2 * (size_t)ne] = a;
            t->edge_v[2 * (size_t)ne + 1] = b;
            ne++;
        }
        t->tri_edge[i] = id;
    }
    hkp_u64map_free(&map);
    t->edge_count = ne;
    uint32_t *ev = realloc(t->edge_v, (2 * (size_t)ne + 1) * sizeof(uint32_t));
    if (ev)
        t->edge_v = ev;
    t->et_offset = calloc((size_t)ne + 1, sizeof(uint32_t));
    t->edge_flags = calloc((size_t)ne + 1, 1);
    uint32_t *cursor = malloc(((size_t)ne + 1) * sizeof(uint32_t));
    if (!t->et_offset || !t->edge_flags || !cursor) {
        free(cursor);
        hkp_topo_free(t);
        return -2;
    }
    for (size_t i = 0; i < nc; i++)
        t->et_offset[t->tri_edge[i] + 1]++;
    for (uint32_t e = 0; e < ne; e++)
        t->et_offset[e + 1] += t->et_offset[e];
    memcpy(cursor, t->et_offset, (size_t)ne * sizeof(uint32_t));
    for (size_t i = 0; i < nc; i++)
        t->et_tri[cursor[t->tri_edge[i]]++] = (uint32_t)(i / 3);
    free(cursor);

    /* flags and neighbours */
    for (size_t i = 0; i < nc; i++)
        t->tri_nbr[i] = HK_TOPO_NONE;
    for (uint32_t e = 0; e < ne; e++) {
        uint32_t n = t->et_offset[e + 1] - t->et_offset[e];
        if (n == 1) {
            t->edge_flags[e] |= HK_EDGE_BOUNDARY;
        } else if (n > 2) {
            t->edge_flags[e] |= HK_EDGE_NONMANIFOLD;
        } else if (n == 2) {
            uint32_t f0 = t->et_tri[t->et_offset[e]], f1 = t->et_tri[t->et_offset[e] + 1];
            uint32_t a = t->edge_v[2 * (size_t)e], b = t->edge_v[2 * (size_t)e + 1];
            int k0 = hkp_topo_tri_edge_index(t, f0, a, b);
            int k1 = hkp_topo_tri_edge_index(t, f1, a, b);
            if (f0 == f1 || k0 < 0 || k1 < 0) {
                t->edge_flags[e] |= HK_EDGE_NONMANIFOLD; /* one triangle twice: degenerate */
                continue;
            }
            int d0 = tris[3 * (size_t)f0 + (uint32_t)k0] == a;
            int d1 = tris[3 * (size_t)f1 + (uint32_t)k1] == a;
            if (d0 == d1)
                t->edge_flags[e] |= HK_EDGE_INCONSISTENT;
            t->tri_nbr[3 * (size_t)f0 + (uint32_t)k0] = f1;
            t->tri_nbr[3 * (size_t)f1 + (uint32_t)k1] = f0;
        }
    }
    return 0;
}

static void expect_same(const hkp_mesh_topo *a, const hkp_mesh_topo *b)
{
    assert_int_equal(a->vertex_count, b->vertex_count);
    assert_int_equal(a->triangle_count, b->triangle_count);
    assert_int_equal(a->edge_count, b->edge_count);
    size_t nc = 3 * (size_t)a->triangle_count, ne = a->edge_count;
    assert_memory_equal(a->vt_offset, b->vt_offset, ((size_t)a->vertex_count + 1) * 4);
    assert_memory_equal(a->vt_tri, b->vt_tri, (size_t)a->vt_offset[a->vertex_count] * 4);
    assert_memory_equal(a->edge_v, b->edge_v, 2 * ne * 4);
    assert_memory_equal(a->et_offset, b->et_offset, (ne + 1) * 4);
    assert_memory_equal(a->et_tri, b->et_tri, (size_t)a->et_offset[ne] * 4);
    assert_memory_equal(a->edge_flags, b->edge_flags, ne);
    assert_memory_equal(a->tri_edge, b->tri_edge, nc * 4);
    assert_memory_equal(a->tri_nbr, b->tri_nbr, nc * 4);
}


static void compare_timed(uint32_t nv, const uint32_t *tris, uint32_t nt, double *t_ref,
                          double *t_new)
{
    hkp_mesh_topo a, b;
    uint32_t bad_a = 7, bad_b = 7;
    double t0 = hkp_now();
    int ra = ref_topo_build(&a, nv, tris, nt, &bad_a);
    double t1 = hkp_now();
    int rb = hkp_topo_build(&b, nv, tris, nt, &bad_b);
    *t_ref = t1 - t0;
    *t_new = hkp_now() - t1;
    assert_int_equal(ra, rb);
    assert_int_equal(bad_a, bad_b);
    if (ra == 0) {
        expect_same(&a, &b);
        hkp_topo_free(&a);
        hkp_topo_free(&b);
    }
}

static void compare(uint32_t nv, const uint32_t *tris, uint32_t nt)
{
    double a, b;
    compare_timed(nv, tris, nt, &a, &b);
}

static uint64_t rng_next(uint64_t *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return *s >> 33;
}

static void test_random(void **state)
{
    (void)state;
    uint64_t s = 12345;
    for (int round = 0; round < 300; round++) {
        uint32_t nv = 1 + (uint32_t)rng_next(&s) % (round < 100 ? 8 : 400);
        uint32_t nt = (uint32_t)rng_next(&s) % (round < 100 ? 12 : 1500);
        uint32_t *t = malloc((3 * (size_t)nt + 1) * sizeof *t);
        /* half the rounds: a grid strip (mostly manifold, shared edges), then noise */
        for (uint32_t f = 0; f < nt; f++) {
            for (int k = 0; k < 3; k++)
                t[3 * f + (uint32_t)k] = (uint32_t)rng_next(&s) % nv;
            if (round % 2 && nv > 40) {
                uint32_t a = (uint32_t)rng_next(&s) % (nv - 21);
                t[3 * f] = a, t[3 * f + 1] = a + 1, t[3 * f + 2] = a + 20 + (f & 1);
            }
            if (f > 0 && rng_next(&s) % 10 == 0) /* repeated triangle, maybe flipped */
                memcpy(t + 3 * f, t + 3 * (f - 1), 12);
            if (rng_next(&s) % 23 == 0)
                t[3 * f + 2] = t[3 * f];
        }
        if (round == 299 && nt > 0)
            t[3 * (nt - 1) + 1] = nv; /* out of range: both fail on the same triangle */
        compare(nv, t, nt);
        free(t);
    }
    /* a high-valence fan (the long-bucket sort) */
    uint32_t n = 3000, *f = malloc(3 * (size_t)n * sizeof *f);
    for (uint32_t i = 0; i < n; i++)
        f[3 * i] = 0, f[3 * i + 1] = 1 + (i * 7919u) % n, f[3 * i + 2] = 1 + (i * 7919u + 1) % n;
    compare(n + 1, f, n);
    free(f);
    compare(5, NULL, 0);
}

static void test_scans(void **state)
{
    (void)state;
    const char *dir = hk_shared_data_dir();
    if (!dir)
        HK_SKIP_NO_SHARED();
    const char *bodies[] = {"avg_female", "avg_male", "heavy_male"};
    int done = 0;
    for (int i = 0; i < 3; i++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/bodies/%s/scan.ply", dir, bodies[i]);
        hkp_ply_read_opts po = {0, 0};
        hk_mesh *im;
        hkp_io_read_info im_info;
        hkp_diag dg;
        memset(&dg, 0, sizeof dg);
        if (hkp_ply_read_file(path, &po, &hkp_mesh_malloc, &im, &im_info, &dg))
            fail_msg("%s: cannot be read (%s)", path, dg.err);
        double tr, tn;
        compare_timed(im->vertex_count, im->triangles, im->triangle_count, &tr, &tn);
        print_message("%s scan (%u triangles): hash-map build %.3f s, sort-based %.3f s\n",
                      bodies[i], im->triangle_count, tr, tn);
        free(im);
        done++;
    }
    assert_int_equal(done, 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random),
        cmocka_unit_test(test_scans),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
