/* hkp_topo_vertex_edges: the edges at each vertex, ascending, zero-length edges left out. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_mesh_topo.h"

#include <stdlib.h>

static void test_quad_and_degenerate(void **state)
{
    (void)state;
    /* a quad 0-1-2-3 split along 0-2, plus a degenerate triangle (3, 3, 4) */
    const uint32_t tris[] = {0, 1, 2, 0, 2, 3, 3, 3, 4};
    hkp_mesh_topo t;
    assert_int_equal(hkp_topo_build(&t, 5, tris, 3, NULL), 0);
    uint32_t *off, *ed;
    assert_int_equal(hkp_topo_vertex_edges(&t, &off, &ed), 0);
    /* neighbours by hand: 0: 1 2 3; 1: 0 2; 2: 0 1 3; 3: 0 2 4; 4: 3 */
    const uint32_t deg[5] = {3, 2, 3, 3, 1};
    const uint32_t want[5][3] = {{1, 2, 3}, {0, 2, 0}, {0, 1, 3}, {0, 2, 4}, {3, 0, 0}};
    for (uint32_t v = 0; v < 5; v++) {
        assert_int_equal(off[v + 1] - off[v], deg[v]);
        uint32_t seen = 0;
        for (uint32_t k = off[v]; k < off[v + 1]; k++) {
            if (k > off[v])
                assert_true(ed[k] > ed[k - 1]);
            uint32_t e = ed[k], u = t.edge_v[2 * e] + t.edge_v[2 * e + 1] - v;
            assert_true(t.edge_v[2 * e] == v || t.edge_v[2 * e + 1] == v);
            for (uint32_t i = 0; i < deg[v]; i++)
                if (want[v][i] == u)
                    seen |= 1u << i;
        }
        assert_int_equal(seen, (1u << deg[v]) - 1);
    }
    free(off);
    free(ed);
    hkp_topo_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_quad_and_degenerate)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
