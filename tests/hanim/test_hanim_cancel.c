/* segment.planes and weights.linear stop when cancelled (#13), through the real host: in a test
 * of their own, as each run builds a body of a million triangles (test_hanim_cli is long). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

/* SIGINT while segment.planes or weights.linear works on a dense body (a million triangles,
 * so the signal comes while it works): the stage itself stops, exit 1, the earlier output kept
 * and nothing new. */
static void test_cancel_polled(void **state)
{
    (void)state;
    const char *pl = "hanimkit: 1\noutputs:\n  mesh: w.ply\nstages:\n"
                     "  - id: synth.body\n    options: {target_triangles: 1000000}\n"
                     "  - id: orient.landmarks\n  - id: skeleton.landmarks\n"
                     "  - id: segment.planes\n  - id: weights.linear\n"
                     "  - id: write.ply\n    options: {path: \"${output.mesh}\"}\n";
    hk_assert_cancel_polled("segment_cancel", pl, "segment.planes", "w.ply", NULL);
    hk_assert_cancel_polled("wlinear_cancel", pl, "weights.linear", "w.ply", NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_cancel_polled)};
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
