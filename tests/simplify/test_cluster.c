/* simplify.cluster core: face count near the target, no degenerate or duplicate faces, and the
 * surface stays near the input. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include "hk_simplify_testutil.h"

static void test_cluster_sphere(void **state)
{
    (void)state;
    stm_mesh m;
    assert_int_equal(stm_icosphere(&m, 6), 0);
    hkp_cluster_opts o = {0.0, 2000};
    stt_result r;
    hkp_diag err = {{0}, NULL, NULL};
    assert_int_equal(stt_cluster(m.pos, NULL, m.nv, m.tri, m.nt, &o, &r, &err),
                     0);
    print_message("cluster: %u -> %u faces, cell %g\n", m.nt, r.triangle_count, r.max_error);
    assert_true(r.triangle_count <= 2000 && r.triangle_count >= 1000);
    for (uint32_t t = 0; t < r.triangle_count; t++) {
        const uint32_t *v = r.triangles + 3 * (size_t)t;
        assert_true(v[0] != v[1] && v[1] != v[2] && v[0] != v[2]);
        assert_true(v[0] < r.vertex_count && v[1] < r.vertex_count && v[2] < r.vertex_count);
    }
    stt_topo to;
    assert_int_equal(stt_topology(r.positions, r.vertex_count, r.triangles, r.triangle_count, &to),
                     0);
    assert_int_equal(to.duplicate_faces, 0);
    /* Representatives stay within one cell of the sphere. */
    for (uint32_t i = 0; i < r.vertex_count; i++) {
        const double *p = r.positions + 3 * (size_t)i;
        double d = fabs(sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0);
        assert_true(d <= r.max_error);
    }
    stt_result_free(&r);

    /* An explicit cell size is used as given; a bad index is reported. */
    hkp_cluster_opts o2 = {0.5, 0};
    assert_int_equal(stt_cluster(m.pos, NULL, m.nv, m.tri, m.nt, &o2, &r, &err),
                     0);
    assert_true(r.max_error == 0.5);
    assert_true(r.triangle_count < 200);
    stt_result_free(&r);
    m.tri[5] = m.nv + 3;
    assert_int_equal(stt_cluster(m.pos, NULL, m.nv, m.tri, m.nt, &o, &r, &err),
                     HK_ERR_INPUT);
    assert_non_null(strstr(err.err, "triangle 1"));
    stm_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_cluster_sphere)};
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
