/* The experiment statistics (host/src/hk_stats.c) against independent values: scipy 1.10's
 * wilcoxon and a bootstrap written from its definition in Python (stats_oracle.py prints every
 * number used here), and the published table of the signed-rank distribution. */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "hk_stats.h"

static const double d1[] = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30, -0.41};
static const double d2[] = {-0.3, 1.2, 0.8, -1.7, 2.5, 0.4, 3.1, -0.9, 1.1, 0.6, 2.2, -0.25};
static const double d3[] = {1, 2, 2, -1, 3, 0, 4, -2, 5, 5, 1, 0, 3};

static void test_wilcoxon_exact(void **state)
{
    (void)state;
    hk_wilcoxon w;
    assert_int_equal(hk_wilcoxon_test(d1, 10, &w), 0);
    /* scipy: statistic 1.0, pvalue 0.00390625 (= 2 * 2/1024) */
    assert_true(w.exact);
    assert_int_equal(w.n, 10);
    assert_true(w.w_minus == 1.0 && w.w_plus == 54.0);
    assert_true(fabs(w.p - 0.00390625) < 1e-15);
    assert_int_equal(hk_wilcoxon_test(d2, 12, &w), 0);
    /* scipy: statistic 18.0, pvalue 0.10986328125 */
    assert_true(w.exact);
    assert_true(w.w_minus == 18.0 && w.w_plus == 60.0);
    assert_true(fabs(w.p - 0.10986328125) < 1e-15);
}

static void test_wilcoxon_ties_zeros(void **state)
{
    (void)state;
    hk_wilcoxon w;
    assert_int_equal(hk_wilcoxon_test(d3, 13, &w), 0);
    /* two zeros dropped, ties among |d|: the normal approximation with the tie correction;
     * scipy (method approx, zero_method wilcox, correction False): 7.0, 0.020169019252407768 */
    assert_false(w.exact);
    assert_int_equal(w.n, 11);
    assert_int_equal(w.zeros, 2);
    assert_true(w.w_minus == 7.0);
    assert_true(fabs(w.p - 0.020169019252407768) < 1e-12);
    /* all zeros: no test */
    const double z[] = {0, 0, 0};
    assert_int_equal(hk_wilcoxon_test(z, 3, &w), 0);
    assert_int_equal(w.n, 0);
    assert_true(isnan(w.p));
}

static void test_wilcoxon_table(void **state)
{
    (void)state;
    /* Published critical values (e.g. Wilcoxon, Katti & Wilcox 1970): n = 10, two-sided
     * alpha 0.05: T = 8, with P(T <= 8) = 25/1024 = 0.0244 and P(T <= 9) = 33/1024. */
    assert_true(fabs(hk_wilcoxon_cdf(10, 8) - 25.0 / 1024) < 1e-15);
    assert_true(fabs(hk_wilcoxon_cdf(10, 9) - 33.0 / 1024) < 1e-15);
    /* n = 6: the smallest two-sided p-value is 2/64 */
    assert_true(fabs(hk_wilcoxon_cdf(6, 0) - 1.0 / 64) < 1e-15);
    assert_true(hk_wilcoxon_cdf(6, 21) == 1.0);
    /* symmetry of the null distribution: P(T <= t) = P(T >= n(n+1)/2 - t) */
    for (int t = 0; t < 55; t++)
        assert_true(fabs(hk_wilcoxon_cdf(10, t) - (1 - hk_wilcoxon_cdf(10, 54 - t))) < 1e-12);
}

static void test_bootstrap(void **state)
{
    (void)state;
    double lo, hi;
    assert_int_equal(hk_bootstrap_mean_ci(d1, 10, 2000, 42, 0.95, &lo, &hi), 0);
    /* stats_oracle.py: 0.96190000000000009 2.133 */
    assert_true(fabs(lo - 0.96190000000000009) < 1e-12);
    assert_true(fabs(hi - 2.133) < 1e-12);
    assert_int_equal(hk_bootstrap_mean_ci(d2, 12, 5000, 7, 0.90, &lo, &hi), 0);
    /* stats_oracle.py: 0.091666666666666674 1.3916666666666668 */
    assert_true(fabs(lo - 0.091666666666666674) < 1e-12);
    assert_true(fabs(hi - 1.3916666666666668) < 1e-12);
    assert_int_equal(hk_bootstrap_mean_ci(d2, 0, 5000, 7, 0.90, &lo, &hi), -1);
    /* a constant sample: the interval is that value */
    const double c[] = {2.5, 2.5, 2.5, 2.5};
    assert_int_equal(hk_bootstrap_mean_ci(c, 4, 100, 1, 0.95, &lo, &hi), 0);
    assert_true(lo == 2.5 && hi == 2.5);
}

static void test_quantile(void **state)
{
    (void)state;
    /* numpy.percentile([1, 2, 4, 8], [0, 25, 50, 90, 100]) = 1, 1.75, 3, 6.8, 8 */
    const double s[] = {1, 2, 4, 8};
    assert_true(hk_quantile_sorted(s, 4, 0) == 1);
    assert_true(fabs(hk_quantile_sorted(s, 4, 0.25) - 1.75) < 1e-15);
    assert_true(hk_quantile_sorted(s, 4, 0.5) == 3);
    assert_true(fabs(hk_quantile_sorted(s, 4, 0.9) - 6.8) < 1e-12);
    assert_true(hk_quantile_sorted(s, 4, 1) == 8);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_wilcoxon_exact), cmocka_unit_test(test_wilcoxon_ties_zeros),
        cmocka_unit_test(test_wilcoxon_table), cmocka_unit_test(test_bootstrap),
        cmocka_unit_test(test_quantile),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
