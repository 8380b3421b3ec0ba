/* Unit tests of the OBJ reader/writer core (plugins/io/hk_obj.c). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_io.h"
#include "hk_io_testfiles.h"
#include "hk_testutil.h"

static int obj_read(const char *text, hk_mesh **m, hkp_io_read_info *info, hkp_diag *d)
{
    return hkp_obj_read_mem((const uint8_t *)text, strlen(text), "t.obj", &hkp_mesh_malloc, m,
                            info, d);
}

static void test_forms(void **state)
{
    (void)state;
    const char *text =
        "# a comment\nmtllib x.mtl\no thing\ng group\ns 1\nusemtl skin\n"
        "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\r\nv 0 1 0 0.5 0.5 0.5\n"
        "v 2 0 0 1 1 1\n"
        "vt 0 0\nvt 1 0\nvt 1 1\n"
        "vn 0 0 1\nvn 0 0 2\n"
        "f 1/1/1 2/2/1 3/3/2\n"   /* v/vt/vn */
        "f 1//1 3//2 4//1\n"      /* v//vn */
        "f -4/-3 -3/-2 -1/-1\n"   /* negative v/vt */
        "f 2 5 3\n"               /* v */
        "l 1 2\nf 1 2\n";         /* a line and a degenerate face */
    hk_mesh *m;
    hkp_io_read_info m_info;
    hkp_diag d = {{0}, NULL, NULL};
    int r = obj_read(text, &m, &m_info, &d);
    if (r)
        print_error("%s\n", d.err);
    assert_int_equal(r, 0);
    assert_int_equal(m->vertex_count, 5);
    assert_int_equal(m->triangle_count, 4);
    assert_int_equal(m_info.dropped_faces, 1);
    /* -4 -3 -1 with 5 vertices = 2 3 5 (1-based) */
    assert_int_equal(m->triangles[6], 1);
    assert_int_equal(m->triangles[7], 2);
    assert_int_equal(m->triangles[8], 4);
    assert_true(m->flags & HK_MESH_COLORS);
    assert_int_equal(m->colors[0], 255);
    assert_int_equal(m->colors[9], 128);
    /* vertex 5 has no normal, so normals are dropped */
    assert_false(m->flags & HK_MESH_NORMALS);
    free(m);
}

static void test_polygon_and_255_colours(void **state)
{
    (void)state;
    const char *text = "v 0 0 0 255 0 0\nv 2 0 0 0 128 0\nv 2 2 0 0 0 255\nv 1 1 0 3 3 3\n"
                       "v 0 2 0 10 10 10\nvn 0 0 1\n"
                       "f 1//1 2//1 3//1 4//1 5//1\n";
    hk_mesh *m;
    hkp_io_read_info m_info;
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(obj_read(text, &m, &m_info, &d), 0);
    assert_int_equal(m->triangle_count, 3);
    assert_int_equal(m_info.polygons, 1);
    assert_true(all_ccw_z(m));
    assert_true(fabs(mesh_area(m) - 3.0) < 1e-9); /* square 4 minus the notch 1 */
    assert_int_equal(m->colors[4], 128);            /* 0..255 range detected */
    assert_true(m->flags & HK_MESH_NORMALS);
    assert_true(m->normals[2] == 1.0f);
    free(m);
}

static void test_errors(void **state)
{
    (void)state;
    static const struct {
        const char *text, *needle;
    } cases[] = {
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "t.obj:4: vertex index 4 out of range"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "t.obj:4: vertex index -4"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "t.obj:4: vertex index 0"},
        {"v 0 0\n", "t.obj:1: expected 'v x y z'"},
        {"\n\nv 0 zero 0\n", "t.obj:3: expected a number"},
        {"v 0 nan 0\n", "t.obj:1: vertex coordinate is NaN"},
        {"v 0 0 inf\n", "t.obj:1: vertex coordinate is infinite"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n", "t.obj:4: bad or out-of-range texture index in face corner '1/x'"},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//2 2 3\n", "t.obj:4: normal index 2 out of range"},
        {"vn 0 0\n", "t.obj:1: expected 'vn x y z'"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        hk_mesh *m;
        hkp_io_read_info m_info;
        hkp_diag d = {{0}, NULL, NULL};
        if (obj_read(cases[i].text, &m, &m_info, &d) == 0) {
            print_error("case %zu accepted\n", i);
            fail();
        }
        HK_ASSERT_CONTAINS(d.err, cases[i].needle);
    }
}

static void test_round_trip(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("io_obj");
    char *path = hk_path(dir, "rt.obj");
    for (int variant = 0; variant < 8; variant++) {
        int normals = variant & 1, colors = (variant >> 1) & 1, doubles = (variant >> 2) & 1;
        hk_mesh src = make_grid(13, 9, 1);
        hkp_obj_write_opts o = {normals, colors, doubles};
        hkp_diag d = {{0}, NULL, NULL};
        assert_int_equal(hkp_obj_write_file(path, &src, &o, &d), 0);
        hk_mesh *m;
        hkp_io_read_info m_info;
        assert_int_equal(hkp_obj_read_file(path, &hkp_mesh_malloc, &m, &m_info, &d), 0);
        assert_int_equal(m->vertex_count, src.vertex_count);
        assert_int_equal(m->triangle_count, src.triangle_count);
        assert_memory_equal(m->triangles, src.triangles, 12 * (size_t)src.triangle_count);
        for (size_t i = 0; i < 3 * (size_t)src.vertex_count; i++) {
            double want = doubles ? src.positions[i] : (double)(float)src.positions[i];
            /* %.9g of a float parses back to that float, not to the same double */
            if (doubles)
                assert_true(m->positions[i] == want);
            else
                assert_true((float)m->positions[i] == (float)want);
        }
        assert_int_equal(!!(m->flags & HK_MESH_NORMALS), normals);
        assert_int_equal(!!(m->flags & HK_MESH_COLORS), colors);
        if (colors)
            assert_memory_equal(m->colors, src.colors, 3 * (size_t)src.vertex_count);
        if (normals)
            for (size_t i = 0; i < 3 * (size_t)src.vertex_count; i++)
                assert_true(fabsf(m->normals[i] - src.normals[i]) < 1e-6f);
        free(m);
        free_grid(&src);
    }
    free(path);
    hk_tmpdir_remove(dir);
}

/* The MakeHuman base mesh in the shared data is a real OBJ (quads). */
static void test_shared_obj(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    char path[1024];
    snprintf(path, sizeof path, "%s/makehuman/body.obj", data);
    hk_mesh *m;
    hkp_io_read_info m_info;
    hkp_diag d = {{0}, NULL, NULL};
    int r = hkp_obj_read_file(path, &hkp_mesh_malloc, &m, &m_info, &d);
    if (r)
        print_error("%s\n", d.err);
    assert_int_equal(r, 0);
    assert_int_equal(m->vertex_count, 13380);
    assert_int_equal(m->triangle_count, 2 * 13378); /* all quads */
    assert_int_equal(m_info.polygons, 13378);
    free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_forms),
        cmocka_unit_test(test_polygon_and_255_colours),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_shared_obj),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
