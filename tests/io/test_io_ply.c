/* Unit tests of the PLY reader/writer core (plugins/io/hk_ply.c). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_io.h"
#include "hk_io_testfiles.h"
#include "hk_testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

static const hkp_ply_read_opts keep_all = {1, 1};

static int read_ok(const bytebuf *b, hk_mesh **m, hkp_io_read_info *info)
{
    hkp_diag d = {{0}, NULL, NULL};
    int r = hkp_ply_read_mem(b->p, b->n, "mem.ply", &keep_all, &hkp_mesh_malloc, m, info, &d);
    if (r)
        print_error("unexpected error: %s\n", d.err);
    return r;
}

/* Expects a failure whose message contains every needle (NULL-terminated). */
static void expect_err(const bytebuf *b, ...)
{
    hkp_diag d = {{0}, NULL, NULL};
    hk_mesh *m;
    hkp_io_read_info m_info;
    int r = hkp_ply_read_mem(b->p, b->n, "bad.ply", &keep_all, &hkp_mesh_malloc, &m, &m_info, &d);
    if (r == 0) {
        print_error("expected an error, got %u vertices\n", m->vertex_count);
        free(m);
        fail();
    }
    HK_ASSERT_CONTAINS(d.err, "bad.ply");
    va_list ap;
    va_start(ap, b);
    const char *s;
    while ((s = va_arg(ap, const char *)))
        HK_ASSERT_CONTAINS(d.err, s);
    va_end(ap);
}

static void test_ascii_quad_colors(void **state)
{
    (void)state;
    bytebuf b = {0};
    bb_str(&b, "ply\r\nformat ascii 1.0\r\ncomment units mm\r\nobj_info made by hand\r\n"
               "element vertex 4\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
               "property uchar red\r\nproperty uchar green\r\nproperty uchar blue\r\n"
               "element face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n"
               "0 0 0 255 0 0\r\n1 0 0 0 255 0\r\n1 1 0 0 0 255\r\n0 1 0 10 20 30\r\n"
               "4 0 1 2 3\r\n");
    hk_mesh *m;
    hkp_io_read_info m_info;
    assert_int_equal(read_ok(&b, &m, &m_info), 0);
    assert_int_equal(m->vertex_count, 4);
    assert_int_equal(m->triangle_count, 2);
    assert_int_equal(m_info.polygons, 1);
    assert_true(m->flags & HK_MESH_COLORS);
    assert_false(m->flags & HK_MESH_NORMALS);
    assert_string_equal(m_info.units, "mm");
    assert_int_equal(m->colors[9], 10);
    assert_int_equal(m->colors[11], 30);
    assert_true(m->positions[6] == 1.0 && m->positions[7] == 1.0);
    assert_true(mesh_area(m) > 0.999 && mesh_area(m) < 1.001);
    assert_true(all_ccw_z(m));
    free(m);
    bb_free(&b);
}

/* Every scalar type under both names, as x, y, z, in both byte orders. */
static void test_all_scalar_types(void **state)
{
    (void)state;
    for (int order = 0; order < 3; order++) {
        for (int t = 0; t < 8; t++) {
            for (int alias = 0; alias < 2; alias++) {
                bytebuf b = {0};
                const char *fmt = order == 0 ? "ascii" : order == 1 ? "binary_little_endian"
                                                                    : "binary_big_endian";
                const char *tn = ply_type_name(t, alias);
                bb_printf(&b, "ply\nformat %s 1.0\nelement vertex 3\nproperty %s x\n"
                              "property %s y\nproperty %s z\nelement face 1\n"
                              "property list %s %s vertex_indices\nend_header\n",
                          fmt, tn, tn, tn, ply_type_name(t < 6 ? t : 1, alias),
                          ply_type_name(t < 6 ? t : 4, !alias));
                double vals[9] = {0, 0, 0, 100, 0, 0, 0, 100, 7};
                if (t == 0 || t == 2 || t == 4) /* signed: negative values */
                    vals[8] = -7;
                for (int i = 0; i < 9; i++)
                    bb_value(&b, order, t, vals[i]);
                bb_value(&b, order, t < 6 ? t : 1, 3);
                for (int i = 0; i < 3; i++)
                    bb_value(&b, order, t < 6 ? t : 4, i);
                if (order == 0)
                    bb_str(&b, "\n");
                hk_mesh *m;
                hkp_io_read_info m_info;
                if (read_ok(&b, &m, &m_info)) {
                    print_error("format %s type %s\n", fmt, tn);
                    fail();
                }
                assert_int_equal(m->vertex_count, 3);
                assert_int_equal(m->triangle_count, 1);
                for (int i = 0; i < 9; i++)
                    assert_true(m->positions[i] == vals[i]);
                assert_int_equal(m->triangles[2], 2);
                free(m);
                bb_free(&b);
            }
        }
    }
}

static void test_float_colors_alpha_normals(void **state)
{
    (void)state;
    for (int diffuse = 0; diffuse < 2; diffuse++) {
        bytebuf b = {0};
        const char *c = diffuse ? "diffuse_" : "";
        bb_printf(&b, "ply\nformat binary_big_endian 1.0\nelement vertex 3\n"
                      "property double x\nproperty double y\nproperty double z\n"
                      "property float nx\nproperty float ny\nproperty float nz\n"
                      "property float %sred\nproperty float %sgreen\nproperty float %sblue\n"
                      "property float alpha\n"
                      "element face 1\nproperty list uchar uint vertex_index\nend_header\n",
                  c, c, c);
        for (int i = 0; i < 3; i++) {
            bb_value(&b, 2, 7, i == 1);
            bb_value(&b, 2, 7, i == 2);
            bb_value(&b, 2, 7, 0.5);
            bb_value(&b, 2, 6, 0);
            bb_value(&b, 2, 6, 0);
            bb_value(&b, 2, 6, 2.0); /* not unit: the reader normalizes */
            bb_value(&b, 2, 6, 1.0);
            bb_value(&b, 2, 6, 0.5);
            bb_value(&b, 2, 6, 0.0);
            bb_value(&b, 2, 6, 0.25);
        }
        bb_value(&b, 2, 1, 3);
        for (int i = 0; i < 3; i++)
            bb_value(&b, 2, 5, i);
        hk_mesh *m;
        hkp_io_read_info m_info;
        assert_int_equal(read_ok(&b, &m, &m_info), 0);
        assert_true(m->flags & HK_MESH_NORMALS);
        assert_true(m->flags & HK_MESH_COLORS);
        assert_int_equal(m->colors[0], 255);
        assert_int_equal(m->colors[1], 128);
        assert_int_equal(m->colors[2], 0);
        assert_true(fabsf(m->normals[2] - 1.0f) < 1e-6f);
        assert_true(m->positions[5] == 0.5);
        free(m);
        /* keep_normals / keep_colors off */
        hkp_ply_read_opts none = {0, 0};
        hkp_diag d = {{0}, NULL, NULL};
        assert_int_equal(hkp_ply_read_mem(b.p, b.n, "m.ply", &none, &hkp_mesh_malloc, &m, &m_info, &d), 0);
        assert_int_equal(m->flags, 0);
        assert_null(m->normals);
        assert_null(m->colors);
        free(m);
        bb_free(&b);
    }
}

/* Unknown elements and properties (lists too), face before vertex, extra face properties. */
static void test_unknown_and_order(void **state)
{
    (void)state;
    for (int order = 0; order < 3; order++) {
        bytebuf b = {0};
        bb_printf(&b, "ply\nformat %s 1.0\ncomment nothing here\n"
                      "element material 2\nproperty list uchar float coeffs\nproperty int id\n"
                      "element face 2\nproperty uchar flags\n"
                      "property list int ushort vertex_indices\n"
                      "property list uchar float texcoord\n"
                      "element vertex 4\nproperty short junk\nproperty float z\n"
                      "property list uchar int weird\nproperty float y\nproperty float x\n"
                      "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
                      "end_header\n",
                  order == 0 ? "ascii" : order == 1 ? "binary_little_endian" : "binary_big_endian");
        /* material */
        for (int i = 0; i < 2; i++) {
            bb_value(&b, order, 1, 2);
            bb_value(&b, order, 6, 0.5);
            bb_value(&b, order, 6, 0.25);
            bb_value(&b, order, 4, i);
            if (!order)
                bb_str(&b, "\n");
        }
        /* faces: a triangle and a quad */
        bb_value(&b, order, 1, 9);
        bb_value(&b, order, 4, 3);
        bb_value(&b, order, 3, 0);
        bb_value(&b, order, 3, 1);
        bb_value(&b, order, 3, 2);
        bb_value(&b, order, 1, 0);
        if (!order)
            bb_str(&b, "\n");
        bb_value(&b, order, 1, 9);
        bb_value(&b, order, 4, 4);
        for (int i = 0; i < 4; i++)
            bb_value(&b, order, 3, i);
        bb_value(&b, order, 1, 2);
        bb_value(&b, order, 6, 0.5);
        bb_value(&b, order, 6, 0.5);
        if (!order)
            bb_str(&b, "\n");
        const double xy[4][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
        for (int i = 0; i < 4; i++) {
            bb_value(&b, order, 2, -5);
            bb_value(&b, order, 6, 3);
            bb_value(&b, order, 1, 1);
            bb_value(&b, order, 4, 77);
            bb_value(&b, order, 6, xy[i][1]);
            bb_value(&b, order, 6, xy[i][0]);
            if (!order)
                bb_str(&b, "\n");
        }
        bb_value(&b, order, 4, 0);
        bb_value(&b, order, 4, 1);
        hk_mesh *m;
        hkp_io_read_info m_info;
        assert_int_equal(read_ok(&b, &m, &m_info), 0);
        assert_int_equal(m->vertex_count, 4);
        assert_int_equal(m->triangle_count, 3);
        assert_true(m->positions[3] == 2 && m->positions[4] == 0 && m->positions[5] == 3);
        assert_true(fabs(mesh_area(m) - 6.0) < 1e-9);
        free(m);
        bb_free(&b);
    }
}

/* A concave polygon (an L shape) must not be fanned from a reflex corner into overlaps. */
static void test_concave_polygon(void **state)
{
    (void)state;
    bytebuf b = {0};
    bb_str(&b, "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
               "end_header\n"
               "1 1 0\n0 2 0\n0 0 0\n2 0 0\n2 1 0\n1 2 0\n"
               "6 0 5 1 2 3 4\n");
    hk_mesh *m;
    hkp_io_read_info m_info;
    assert_int_equal(read_ok(&b, &m, &m_info), 0);
    assert_int_equal(m->triangle_count, 4);
    /* L shape area 3; an overlapping fan from vertex 0 would still sum to 3 signed, so check
     * every triangle is counter-clockwise and the unsigned sum is 3 too. */
    assert_true(all_ccw_z(m));
    assert_true(fabs(mesh_area(m) - 3.0) < 1e-9);
    free(m);
    bb_free(&b);
}

static void write_gz(const char *path, const bytebuf *b, size_t len)
{
    gzFile g = gzopen(path, "wb");
    assert_non_null(g);
    assert_int_equal(gzwrite(g, b->p, (unsigned)len), (int)len);
    gzclose(g);
}

static void test_gzip(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("io_gz");
    hk_mesh src = make_grid(30, 20, 1);
    hkp_ply_write_opts wo = {0, 1, 1, 0, "m"};
    char *plain = hk_path(dir, "grid.ply");
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_ply_write_file(plain, &src, &wo, &d), 0);
    size_t n;
    char *raw = hk_read_file(plain, &n);
    bytebuf b = {(uint8_t *)raw, n, n};
    char *gz = hk_path(dir, "grid.ply.gz");
    char *gz_noext = hk_path(dir, "grid_gz_inside.ply");
    write_gz(gz, &b, n);
    write_gz(gz_noext, &b, n);
    const char *paths[2] = {gz, gz_noext};
    for (int k = 0; k < 2; k++) {
        hk_mesh *m;
        hkp_io_read_info m_info;
        assert_int_equal(hkp_ply_read_file(paths[k], &keep_all, &hkp_mesh_malloc, &m, &m_info, &d), 0);
        assert_int_equal(m->vertex_count, src.vertex_count);
        assert_int_equal(m->triangle_count, src.triangle_count);
        assert_memory_equal(m->triangles, src.triangles, 12 * (size_t)src.triangle_count);
        assert_string_equal(m_info.units, "m");
        free(m);
    }
    /* truncated gzip stream */
    char *gzcut = hk_path(dir, "cut.ply.gz");
    size_t gzn;
    char *gzraw = hk_read_file(gz, &gzn);
    FILE *f = fopen(gzcut, "wb");
    fwrite(gzraw, 1, gzn / 2, f);
    fclose(f);
    hk_mesh *m;
    hkp_io_read_info m_info;
    assert_int_not_equal(hkp_ply_read_file(gzcut, &keep_all, &hkp_mesh_malloc, &m, &m_info, &d), 0);
    HK_ASSERT_CONTAINS(d.err, "cut.ply.gz");
    free(gzraw);
    free(gzcut);
    free(raw);
    free(plain);
    free(gz);
    free(gz_noext);
    free_grid(&src);
    hk_tmpdir_remove(dir);
}

static void test_round_trips(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("io_rt");
    char *path = hk_path(dir, "rt.ply");
    for (int variant = 0; variant < 16; variant++) {
        int ascii = variant & 1, normals = (variant >> 1) & 1, colors = (variant >> 2) & 1,
            doubles = (variant >> 3) & 1;
        hk_mesh src = make_grid(17, 11, 1);
        hkp_ply_write_opts wo = {ascii, normals, colors, doubles, "mm"};
        hkp_diag d = {{0}, NULL, NULL};
        assert_int_equal(hkp_ply_write_file(path, &src, &wo, &d), 0);
        hk_mesh *m;
        hkp_io_read_info m_info;
        assert_int_equal(hkp_ply_read_file(path, &keep_all, &hkp_mesh_malloc, &m, &m_info, &d), 0);
        assert_int_equal(m->vertex_count, src.vertex_count);
        assert_int_equal(m->triangle_count, src.triangle_count);
        assert_memory_equal(m->triangles, src.triangles, 12 * (size_t)src.triangle_count);
        for (size_t i = 0; i < 3 * (size_t)src.vertex_count; i++) {
            double want = doubles ? src.positions[i] : (double)(float)src.positions[i];
            if (m->positions[i] != want) {
                print_error("variant %d value %zu: %.17g != %.17g\n", variant, i,
                            m->positions[i], want);
                fail();
            }
        }
        assert_int_equal(!!(m->flags & HK_MESH_NORMALS), normals);
        assert_int_equal(!!(m->flags & HK_MESH_COLORS), colors);
        if (normals)
            for (size_t i = 0; i < 3 * (size_t)src.vertex_count; i++)
                assert_true(fabsf(m->normals[i] - src.normals[i]) < 1e-6f);
        if (colors)
            assert_memory_equal(m->colors, src.colors, 3 * (size_t)src.vertex_count);
        assert_string_equal(m_info.units, "mm");
        free(m);
        free_grid(&src);
    }
    free(path);
    hk_tmpdir_remove(dir);
}

static bytebuf tri_header(const char *fmt, const char *vcount, const char *fcount)
{
    bytebuf b = {0};
    bb_printf(&b, "ply\nformat %s 1.0\nelement vertex %s\nproperty float x\nproperty float y\n"
                  "property float z\nelement face %s\nproperty list uchar int vertex_indices\n"
                  "end_header\n", fmt, vcount, fcount);
    return b;
}

static void test_errors_body(void **state)
{
    (void)state;
    /* truncated binary: the vertex block is short */
    bytebuf b = tri_header("binary_little_endian", "3", "1");
    for (int i = 0; i < 7; i++)
        bb_value(&b, 1, 6, 1.0);
    expect_err(&b, "truncated", "vertex", (char *)NULL);
    bb_free(&b);
    /* truncated binary: the face block is short */
    b = tri_header("binary_little_endian", "3", "2");
    for (int i = 0; i < 9; i++)
        bb_value(&b, 1, 6, i);
    bb_value(&b, 1, 1, 3);
    for (int i = 0; i < 3; i++)
        bb_value(&b, 1, 4, i);
    bb_value(&b, 1, 1, 3);
    bb_value(&b, 1, 4, 0);
    expect_err(&b, "truncated", "'face' index 1", (char *)NULL);
    bb_free(&b);
    /* truncated ascii */
    b = tri_header("ascii", "3", "1");
    bb_str(&b, "0 0 0\n1 0 0\n0 1 0\n3 0 1\n");
    expect_err(&b, "truncated", "face", (char *)NULL);
    bb_free(&b);
    /* header counts far beyond what the file can hold: must fail before allocating */
    const char *fmts[2] = {"binary_little_endian", "ascii"};
    for (int k = 0; k < 2; k++) {
        b = tri_header(fmts[k], "4000000000", "1");
        bb_str(&b, "0 0 0 1 0 0 0 1 0 3 0 1 2\n");
        expect_err(&b, "4000000000", "holds at most", (char *)NULL);
        bb_free(&b);
        b = tri_header(fmts[k], "3", "4294967295");
        for (int i = 0; i < 9; i++)
            bb_value(&b, k == 0 ? 1 : 0, 6, i);
        bb_value(&b, k == 0 ? 1 : 0, 1, 3);
        for (int i = 0; i < 3; i++)
            bb_value(&b, k == 0 ? 1 : 0, 4, i);
        expect_err(&b, "face", "holds at most", (char *)NULL);
        bb_free(&b);
    }
    b = tri_header("ascii", "99999999999999999999", "1");
    expect_err(&b, "header line 3", (char *)NULL);
    bb_free(&b);
    /* index out of range: binary fast path, binary general path, ascii, negative */
    b = tri_header("binary_little_endian", "3", "1");
    for (int i = 0; i < 9; i++)
        bb_value(&b, 1, 6, i);
    bb_value(&b, 1, 1, 3);
    bb_value(&b, 1, 4, 0);
    bb_value(&b, 1, 4, 3);
    bb_value(&b, 1, 4, 1);
    expect_err(&b, "'face' index 0", "vertex index 3 out of range", (char *)NULL);
    bb_free(&b);
    b = tri_header("binary_big_endian", "3", "1");
    for (int i = 0; i < 9; i++)
        bb_value(&b, 2, 6, i);
    bb_value(&b, 2, 1, 3);
    bb_value(&b, 2, 4, 0);
    bb_value(&b, 2, 4, -1);
    bb_value(&b, 2, 4, 1);
    expect_err(&b, "vertex index -1 out of range", (char *)NULL);
    bb_free(&b);
    b = tri_header("ascii", "3", "2");
    bb_str(&b, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n4 0 1 2 7\n");
    expect_err(&b, "'face' index 1", "vertex index 7", (char *)NULL);
    bb_free(&b);
    /* NaN / Inf in positions */
    b = tri_header("ascii", "3", "1");
    bb_str(&b, "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
    expect_err(&b, "'vertex' index 1", "'y' is NaN", (char *)NULL);
    bb_free(&b);
    b = tri_header("binary_little_endian", "3", "1");
    for (int i = 0; i < 9; i++)
        bb_value(&b, 1, 6, i == 8 ? INFINITY : i);
    bb_value(&b, 1, 1, 3);
    for (int i = 0; i < 3; i++)
        bb_value(&b, 1, 4, i);
    expect_err(&b, "'vertex' index 2", "'z' is infinite", (char *)NULL);
    bb_free(&b);
    /* non-numeric ascii, fractional index */
    b = tri_header("ascii", "3", "1");
    bb_str(&b, "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
    expect_err(&b, "'vertex' index 1", "expected a number", "zero", (char *)NULL);
    bb_free(&b);
    b = tri_header("ascii", "3", "1");
    bb_str(&b, "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n");
    expect_err(&b, "expected an integer", (char *)NULL);
    bb_free(&b);
}

/* #13: a 300-corner face under a uchar count reads as a polygon from ASCII text, which a binary
 * file could not hold; a value outside its declared integer type is an error naming both. */
static void test_ascii_values_fit_declared_types(void **state)
{
    (void)state;
    const double step = 2 * 3.14159265358979 / 300; /* a convex 300-gon */
    bytebuf b = {0};
    bb_str(&b, "ply\nformat ascii 1.0\nelement vertex 300\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
               "end_header\n");
    for (int i = 0; i < 300; i++)
        bb_printf(&b, "%g %g 0\n", cos(i * step), sin(i * step));
    bb_str(&b, "300");
    for (int i = 0; i < 300; i++)
        bb_printf(&b, " %d", i);
    bb_str(&b, "\n");
    hkp_diag d = {{0}, NULL, NULL};
    hk_mesh *m;
    hkp_io_read_info m_info;
    assert_int_equal(hkp_ply_read_mem(b.p, b.n, "bad.ply", &keep_all, &hkp_mesh_malloc, &m, &m_info, &d), HK_ERR_INPUT);
    assert_string_equal(d.err, "bad.ply: element 'face' index 0: property 'vertex_indices': "
                               "list count 300 does not fit its declared type uchar (0 to 255)");
    bb_free(&b);
    /* the same polygon under a ushort count is a polygon (fanned: 298 triangles) */
    bb_str(&b, "ply\nformat ascii 1.0\nelement vertex 300\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list ushort int vertex_indices\n"
               "end_header\n");
    for (int i = 0; i < 300; i++)
        bb_printf(&b, "%g %g 0\n", cos(i * step), sin(i * step));
    bb_str(&b, "300");
    for (int i = 0; i < 300; i++)
        bb_printf(&b, " %d", i);
    bb_str(&b, "\n");
    assert_int_equal(read_ok(&b, &m, &m_info), 0);
    assert_int_equal(m->triangle_count, 298);
    free(m);
    bb_free(&b);
    /* a colour past uchar, and a negative uchar count */
    bb_str(&b, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
               "property float z\nproperty uchar red\nelement face 1\n"
               "property list uchar int vertex_indices\nend_header\n"
               "0 0 0 255\n1 0 0 256\n0 1 0 0\n3 0 1 2\n");
    memset(&d, 0, sizeof d);
    assert_int_equal(hkp_ply_read_mem(b.p, b.n, "bad.ply", &keep_all, &hkp_mesh_malloc, &m, &m_info, &d), HK_ERR_INPUT);
    assert_string_equal(d.err, "bad.ply: element 'vertex' index 1: property 'red': 256 does not "
                               "fit its declared type uchar (0 to 255)");
    bb_free(&b);
    b = tri_header("ascii", "3", "1");
    bb_str(&b, "0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n");
    expect_err(&b, "'face' index 0", "list count -3 does not fit its declared type uchar",
               (char *)NULL);
    bb_free(&b);
}

/* The file size is checked against the header first, so the message says what is wrong. */
static void test_layout_against_header(void **state)
{
    (void)state;
    const uint32_t nv = 60, nf = 58;
    for (int kind = 0; kind < 3; kind++) {
        /* little-endian float data, labelled big-endian (0), double (1), or truncated (2) */
        bytebuf b = {0};
        bb_printf(&b, "ply\nformat %s 1.0\nelement vertex %u\nproperty %s x\nproperty %s y\n"
                      "property %s z\nelement face %u\nproperty list uchar int vertex_indices\n"
                      "end_header\n",
                  kind == 0 ? "binary_big_endian" : "binary_little_endian", nv,
                  kind == 1 ? "double" : "float", kind == 1 ? "double" : "float",
                  kind == 1 ? "double" : "float", nf);
        for (uint32_t v = 0; v < nv; v++) {
            bb_value(&b, 1, 6, 0.1 + 0.013 * v);
            bb_value(&b, 1, 6, 1.7 - 0.021 * v);
            bb_value(&b, 1, 6, -0.2 + 0.007 * v);
        }
        for (uint32_t f = 0; f < nf; f++) {
            bb_value(&b, 1, 1, 3);
            for (int k = 0; k < 3; k++)
                bb_value(&b, 1, 4, f + (uint32_t)k);
        }
        if (kind == 0)
            expect_err(&b, "the header says binary_big_endian, but the data is little-endian",
                       "(vertex 0: 0.1 1.7 -0.2)", (char *)NULL);
        else if (kind == 1)
            expect_err(&b, "the header declares double properties, but the 1474 bytes of data "
                           "are exactly the size of the same elements with float properties",
                       (char *)NULL);
        else {
            b.n -= 13 * nf + 200; /* cut inside the vertices */
            expect_err(&b, "file truncated or counts too large", "1474 with triangle faces",
                       "the file has 520, which ends within element 'vertex': the header says 60 items, the file holds at most 43",
                       (char *)NULL);
        }
        bb_free(&b);
    }
}

static void test_errors_header(void **state)
{
    (void)state;
    static const struct {
        const char *text;
        const char *needle;
    } cases[] = {
        {"plx\nformat ascii 1.0\n", "missing 'ply' magic"},
        {"", "missing 'ply' magic"},
        {"ply\nformat ascii2 1.0\nelement vertex 0\nproperty float x\nend_header\n",
         "unknown format 'ascii2'"},
        {"ply\nformat ascii 2.0\nend_header\n", "header line 2"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty floot x\nend_header\n",
         "header line 4"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float\nend_header\n", "header line 4"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar x\nend_header\n",
         "header line 4"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "property float z\n", "no 'end_header'"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\nend_header\n",
         "'x' of element vertex is a list"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty uchar vertex_indices\nend_header\n",
         "must be a list"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list uchar int corners\nend_header\n",
         "face has no 'vertex_indices'"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list float int vertex_indices\n"
         "end_header\n", "count type must be an integer"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list uchar float vertex_indices\n"
         "end_header\n", "integer type"},
        {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "before any 'element'"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n",
         "lacks property y"},
        {"ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\n"
         "end_header\n", "no 'element vertex'"},
        {"ply\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
         "end_header\n", "no 'format'"},
        {"ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "not a non-negative"},
        {"ply\nformat ascii 1.0\nelements vertex 3\nend_header\n", "unknown keyword 'elements'"},
        {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
         "property float z\nelement vertex 0\nend_header\n", "second 'vertex'"},
        {"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
         "property float z\nend_header", "must end with a newline"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        bytebuf b = {0};
        bb_str(&b, cases[i].text);
        expect_err(&b, cases[i].needle, (char *)NULL);
        bb_free(&b);
    }
}

/* Point cloud, zero counts and short faces are accepted. */
static void test_edge_cases(void **state)
{
    (void)state;
    bytebuf b = {0};
    bb_str(&b, "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
               "property float z\nend_header\n");
    hk_mesh *m;
    hkp_io_read_info m_info;
    assert_int_equal(read_ok(&b, &m, &m_info), 0);
    assert_int_equal(m->vertex_count, 0);
    assert_int_equal(m->triangle_count, 0);
    free(m);
    bb_free(&b);
    b = tri_header("ascii", "3", "3");
    bb_str(&b, "0 0 0\n1 0 0\n0 1 0\n2 0 1\n0\n3 0 1 2\n");
    assert_int_equal(read_ok(&b, &m, &m_info), 0);
    assert_int_equal(m->triangle_count, 1);
    assert_int_equal(m_info.dropped_faces, 2);
    free(m);
    bb_free(&b);    /* a quad where two short faces left room: its two triangles fit the header's 3 faces */
    b = (bytebuf){0};
    bb_str(&b, "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
               "property float z\nelement face 3\nproperty list uchar int vertex_indices\n"
               "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0\n2 0 1\n4 0 1 2 3\n");
    assert_int_equal(read_ok(&b, &m, &m_info), 0);
    assert_int_equal(m->triangle_count, 2);
    assert_int_equal(m_info.dropped_faces, 2);
    assert_int_equal(m_info.polygons, 1);
    assert_true(all_ccw_z(m));
    assert_true(fabs(mesh_area(m) - 1.0) < 1e-9);
    free(m);
    bb_free(&b);
}

/* The six shared scans, with the counts of shared/data/README.md. */
static void test_shared_scans(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    static const struct {
        const char *body;
        uint32_t v, f;
        const char *units;
    } scans[] = {
        {"avg_female", 210012, 415052, "m"},       {"avg_male", 208070, 412313, "m"},
        {"heavy_male", 207300, 410850, "m"},       {"tall_thin_female", 211107, 416747, "m"},
        {"short_muscular_male", 211837, 419504, "m"},
        {"armsdown_female_ascii", 56340, 109217, "mm"},
    };
    for (size_t i = 0; i < sizeof scans / sizeof scans[0]; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/bodies/%s/scan.ply", data, scans[i].body);
        hk_mesh *m;
        hkp_io_read_info m_info;
        hkp_diag d = {{0}, NULL, NULL};
        if (hkp_ply_read_file(path, &keep_all, &hkp_mesh_malloc, &m, &m_info, &d)) {
            print_error("%s\n", d.err);
            fail();
        }
        assert_int_equal(m->vertex_count, scans[i].v);
        assert_int_equal(m->triangle_count, scans[i].f);
        assert_string_equal(m_info.units, scans[i].units);
        assert_true(m->flags & HK_MESH_COLORS);
        /* a standing body: 1.5-1.9 m tall along z */
        double zmin = 1e300, zmax = -1e300;
        for (uint32_t k = 0; k < m->vertex_count; k++) {
            double z = m->positions[3 * (size_t)k + 2];
            zmin = z < zmin ? z : zmin;
            zmax = z > zmax ? z : zmax;
        }
        double h = (zmax - zmin) * (strcmp(scans[i].units, "mm") == 0 ? 0.001 : 1.0);
        assert_true(h > 1.4 && h < 1.95);
        free(m);
        snprintf(path, sizeof path, "%s/bodies/%s/clean.ply", data, scans[i].body);
        assert_int_equal(hkp_ply_read_file(path, &keep_all, &hkp_mesh_malloc, &m, &m_info, &d), 0);
        assert_int_equal(m->vertex_count, 53514);
        assert_int_equal(m->triangle_count, 107024);
        assert_false(m->flags & HK_MESH_COLORS);
        free(m);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ascii_quad_colors),
        cmocka_unit_test(test_all_scalar_types),
        cmocka_unit_test(test_float_colors_alpha_normals),
        cmocka_unit_test(test_unknown_and_order),
        cmocka_unit_test(test_concave_polygon),
        cmocka_unit_test(test_ascii_values_fit_declared_types),
        cmocka_unit_test(test_gzip),
        cmocka_unit_test(test_round_trips),
        cmocka_unit_test(test_errors_body),
        cmocka_unit_test(test_errors_header),
        cmocka_unit_test(test_layout_against_header),
        cmocka_unit_test(test_edge_cases),
        cmocka_unit_test(test_shared_scans),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
