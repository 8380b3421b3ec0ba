/* hkp_json: values, escapes, surrogate pairs, positions of errors, limits. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hkp_json.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int parse(const char *text, hkp_json_doc *d, char *err, size_t n)
{
    return hkp_json_parse(text, strlen(text), d, err, n);
}

static void test_values(void **state)
{
    (void)state;
    hkp_json_doc d;
    char err[200];
    const char *t = "{\"weights\": {\"a.L\": [[0, 0.5], [13379, 1e-3]], \"b\": []},\n"
                    " \"n\": -12.5E+1, \"t\": true, \"f\": false, \"z\": null, \"s\": \"x\\\"y\"}";
    assert_int_equal(parse(t, &d, err, sizeof err), 0);
    const hkp_json_node *r = hkp_json_root(&d);
    assert_int_equal(r->type, HKP_JSON_OBJECT);
    assert_int_equal(r->count, 6);
    const hkp_json_node *w = hkp_json_get(&d, r, "weights");
    const hkp_json_node *a = hkp_json_get(&d, w, "a.L");
    assert_int_equal(a->count, 2);
    const hkp_json_node *e1 = hkp_json_index(&d, a, 1);
    assert_int_equal(hkp_json_index(&d, e1, 0)->number, 13379);
    assert_true(hkp_json_index(&d, e1, 1)->number == 1e-3);
    assert_int_equal(hkp_json_get(&d, w, "b")->count, 0);
    assert_true(hkp_json_get(&d, r, "n")->number == -125.0);
    assert_int_equal(hkp_json_get(&d, r, "n")->line, 2);
    assert_int_equal(hkp_json_get(&d, r, "t")->type, HKP_JSON_TRUE);
    assert_int_equal(hkp_json_get(&d, r, "f")->type, HKP_JSON_FALSE);
    assert_int_equal(hkp_json_get(&d, r, "z")->type, HKP_JSON_NULL);
    assert_string_equal(hkp_json_string(&d, hkp_json_get(&d, r, "s")), "x\"y");
    assert_null(hkp_json_get(&d, r, "missing"));
    assert_null(hkp_json_index(&d, a, 2));
    hkp_json_free(&d);
}

static void test_escapes(void **state)
{
    (void)state;
    hkp_json_doc d;
    char err[200];
    /* e-acute (2 bytes), euro (3 bytes), U+1F600 from a surrogate pair (4 bytes) */
    assert_int_equal(parse("[\"\\u00e9\\u20AC\\ud83d\\ude00\\n\\t\\/\\\\\"]", &d, err,
                           sizeof err), 0);
    const char *s = hkp_json_string(&d, hkp_json_index(&d, hkp_json_root(&d), 0));
    assert_string_equal(s, "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80\n\t/\\");
    hkp_json_free(&d);
    /* \u0000 is kept inside the string, with its length */
    assert_int_equal(parse("\"a\\u0000b\"", &d, err, sizeof err), 0);
    assert_int_equal(hkp_json_root(&d)->str_len, 3);
    hkp_json_free(&d);
}

static void expect_error(const char *text, size_t len, const char *msg)
{
    hkp_json_doc d;
    char err[200];
    assert_int_equal(hkp_json_parse(text, len, &d, err, sizeof err), -1);
    if (!strstr(err, msg)) {
        print_error("'%s' does not contain '%s'\n", err, msg);
        fail();
    }
    hkp_json_free(&d);
}

static void test_errors(void **state)
{
    (void)state;
    expect_error("{\"a\": 1,\n \"b\" 2}", 16, "line 2, column 6: expected ':'");
    expect_error("[1, 2", 5, "line 1, column 6: expected ',' or ']'");
    expect_error("[01]", 4, "expected ',' or ']'");
    expect_error("[1.]", 4, "expected a digit after the decimal point");
    expect_error("[-]", 3, "expected a digit");
    expect_error("[1e+]", 5, "expected a digit in the exponent");
    expect_error("{\"a\": tru}", 10, "expected a value");
    expect_error("[\"abc", 5, "unterminated string");
    expect_error("[\"a\tb\"]", 7, "control character");
    expect_error("[\"\\x\"]", 6, "invalid escape");
    expect_error("[\"\\ud83d\"]", 10, "low surrogate");
    expect_error("[\"\\ude00\"]", 10, "lone low surrogate");
    expect_error("[\"\\u12g4\"]", 10, "4 hex digits");
    expect_error("{1: 2}", 6, "expected a member name");
    expect_error("[1] [2]", 7, "unexpected text after the value");
    expect_error("", 0, "unexpected end of input");
    expect_error("[1,\n2,\0 3]", 9, "line 2, column 3: NUL byte");
    /* not NUL-terminated: the length bounds the reader */
    expect_error("[1, 2]", 4, "expected a value");
}

static void test_depth(void **state)
{
    (void)state;
    char buf[2 * HKP_JSON_MAX_DEPTH + 8];
    size_t n = 0;
    for (int i = 0; i < HKP_JSON_MAX_DEPTH; i++)
        buf[n++] = '[';
    for (int i = 0; i < HKP_JSON_MAX_DEPTH; i++)
        buf[n++] = ']';
    hkp_json_doc d;
    char err[200];
    assert_int_equal(hkp_json_parse(buf, n, &d, err, sizeof err), 0);
    hkp_json_free(&d);
    memmove(buf + 1, buf, n);
    buf[0] = '[';
    buf[n + 1] = ']';
    expect_error(buf, n + 2, "nesting too deep");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_values),
        cmocka_unit_test(test_escapes),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_depth),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
