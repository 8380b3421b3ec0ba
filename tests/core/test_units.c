/* Host internals without plugins: pipeline parsing with exact error positions, option value
 * checks, suggestions, the JSON writer and the body checks. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_core.h"
#include "hk_testutil.h"

static void expect_yaml_error(const char *text, const char *message)
{
    hk_pipeline pl;
    char *err = NULL;
    int rc = hk_pipeline_parse_string(text, "p.yaml", &pl, &err);
    if (rc == 0 || !err || strcmp(err, message) != 0) {
        print_error("expected error:\n  %s\ngot:\n  %s\n", message, err ? err : "(none)");
        fail();
    }
    free(err);
    hk_pipeline_free(&pl);
}

static void test_yaml_errors_have_positions(void **state)
{
    (void)state;
    expect_yaml_error("hanimkit: 1\nstages:\n  - id: a.b\n    optons: {x: 1}\n",
                      "p.yaml:4:5: unknown key 'optons' in a stage (did you mean 'options'?)");
    expect_yaml_error("hanimkit: 1\nstages:\n  - id: a.b\n    options: {x: [1, 2]}\n",
                      "p.yaml:4:18: expected a single value for option 'x', found a list");
    expect_yaml_error("hanimkit: 1\nstages: {a: b}\n", "p.yaml:2:9: expected a list of stages, "
                                                       "found a mapping");
    expect_yaml_error("hanimkit: 2\nstages: []\n",
                      "p.yaml:1:11: unsupported pipeline format version; expected 'hanimkit: 1'");
    expect_yaml_error("stages:\n  - id: a.b\n",
                      "p.yaml:1:1: missing 'hanimkit: 1' (the pipeline format version)");
    expect_yaml_error("hanimkit: 1\nstages:\n  - label: x\n",
                      "p.yaml:3:5: a stage needs an 'id', for example 'id: simplify.qem'");
    expect_yaml_error("hanimkit: 1\nstages:\n  - id: a.b\n  - id: a.b\n",
                      "p.yaml:4:5: two stages are labelled 'a.b'; give one a distinct 'label' so "
                      "--set can tell them apart");
    expect_yaml_error("hanimkit: 1\nstage:\n  - id: a.b\n",
                      "p.yaml:2:1: unknown key 'stage' in the pipeline (did you mean 'stages'?)");
    expect_yaml_error("hanimkit: 1\nstages:\n  - id: a.b\n    options: {x: 1, x: 2}\n",
                      "p.yaml:4:21: option 'x' is given twice");
    expect_yaml_error("hanimkit: 1\noutputs:\n  Bad-Name: x.ply\nstages:\n  - id: a.b\n",
                      "p.yaml:3:3: output name 'Bad-Name' must use only a-z, 0-9 and _");
    /* A syntax error from libyaml itself keeps its position too. */
    hk_pipeline pl;
    char *err = NULL;
    assert_int_not_equal(hk_pipeline_parse_string("hanimkit: 1\nstages:\n  - id: [a\n", "p.yaml",
                                                  &pl, &err),
                         0);
    assert_non_null(err);
    assert_non_null(strstr(err, "p.yaml:4:1: "));
    free(err);
    hk_pipeline_free(&pl);
}

static void test_yaml_good_pipeline(void **state)
{
    (void)state;
    hk_pipeline pl;
    char *err = NULL;
    const char *text = "hanimkit: 1\nname: demo\ninputs:\n  mesh: {required: true, help: scan}\n"
                       "  landmarks: lm.lnd\noutputs:\n  body: body.ply\nstages:\n"
                       "  - id: read.ply\n    options:\n      path: ${input.mesh}\n"
                       "  - id: simplify.qem\n    label: coarse\n    if: mesh\n"
                       "    options: {target_faces: 50000}\n";
    assert_int_equal(hk_pipeline_parse_string(text, "dir/p.yaml", &pl, &err), 0);
    assert_null(err);
    assert_string_equal(pl.name, "demo");
    assert_string_equal(pl.dir, "dir");
    assert_int_equal(pl.input_count, 2);
    assert_true(pl.inputs[0].required);
    assert_string_equal(pl.inputs[1].value, "lm.lnd");
    assert_int_equal(pl.output_count, 1);
    assert_int_equal(pl.stage_count, 2);
    assert_string_equal(pl.stages[1].label, "coarse");
    assert_string_equal(pl.stages[1].cond_if, "mesh");
    assert_string_equal(pl.stages[1].options[0].value, "50000");
    assert_int_equal(pl.stages[1].options[0].line, 15);
    hk_pipeline_free(&pl);
}

static void test_option_checks(void **state)
{
    (void)state;
    hk_option_spec i = {sizeof i, HK_OPT_INT, "n", "1", 1, 100, NULL, ""};
    hk_option_spec d = {sizeof d, HK_OPT_DOUBLE, "x", "1", 0, 1, NULL, ""};
    hk_option_spec e = {sizeof e, HK_OPT_ENUM, "m", "a", 1, 0, "nearest|harmonic", ""};
    hk_option_spec b = {sizeof b, HK_OPT_BOOL, "f", "true", 1, 0, NULL, ""};
    int64_t iv;
    double dv;
    char *m;
    assert_null(hk_option_check(&i, "42", &iv, &dv));
    assert_int_equal(iv, 42);
    assert_null(hk_option_check(&i, "5e1", &iv, &dv));
    assert_int_equal(iv, 50);
    assert_non_null(m = hk_option_check(&i, "4.5", &iv, &dv));
    free(m);
    assert_non_null(m = hk_option_check(&i, "101", &iv, &dv));
    assert_string_equal(m, "101 is out of range; expected 1 to 100");
    free(m);
    assert_null(hk_option_check(&d, "0.25", &iv, &dv));
    assert_true(dv == 0.25);
    assert_non_null(m = hk_option_check(&d, "nan", &iv, &dv));
    free(m);
    assert_non_null(m = hk_option_check(&d, "1.5", &iv, &dv));
    free(m);
    assert_non_null(m = hk_option_check(&d, "0.5mm", &iv, &dv));
    assert_string_equal(m, "'0.5mm' is not a number");
    free(m);
    assert_null(hk_option_check(&e, "harmonic", &iv, &dv));
    assert_int_equal(iv, 1);
    assert_non_null(m = hk_option_check(&e, "harmonik", &iv, &dv));
    assert_string_equal(m, "'harmonik' is not one of nearest|harmonic (did you mean 'harmonic'?)");
    free(m);
    assert_null(hk_option_check(&b, "yes", &iv, &dv));
    assert_int_equal(iv, 1);
    assert_null(hk_option_check(&b, "false", &iv, &dv));
    assert_int_equal(iv, 0);
}

static void test_suggest(void **state)
{
    (void)state;
    const char *ids[] = {"simplify.qem", "simplify.cluster", "holefill.liepa"};
    assert_string_equal(hk_suggest("simplify.qme", ids, 3), "simplify.qem");
    assert_string_equal(hk_suggest("holefil.liepa", ids, 3), "holefill.liepa");
    assert_null(hk_suggest("export.x3d", ids, 3));
}

static void test_json_writer(void **state)
{
    (void)state;
    hk_json j = {0};
    hk_json_begin_object(&j);
    hk_json_key(&j, "a\"b");
    hk_json_begin_array(&j);
    hk_json_number(&j, 0.1);
    hk_json_int(&j, -3);
    hk_json_number(&j, NAN);
    hk_json_string(&j, "tab\there\n");
    hk_json_bool(&j, 1);
    hk_json_end_array(&j);
    hk_json_key(&j, "empty");
    hk_json_begin_object(&j);
    hk_json_end_object(&j);
    hk_json_end_object(&j);
    assert_string_equal(j.out.s,
                        "{\"a\\\"b\":[0.1,-3,null,\"tab\\there\\n\",true],\"empty\":{}}");
    hk_sb_free(&j.out);
}

static void test_status_string(void **state)
{
    (void)state;
    assert_string_equal(hk_status_string(HK_OK), "ok");
    assert_string_equal(hk_status_string(HK_ERR_INPUT), "bad input");
    assert_string_equal(hk_status_string(HK_ERR_FAILED), "failed");
    assert_string_equal(hk_status_string(HK_ERR_CANCELLED), "cancelled");
    assert_string_equal(hk_status_string(HK_ERR_NOMEM), "out of memory");
    assert_string_equal(hk_status_string(HK_ERR_INTERNAL), "internal error");
    assert_string_equal(hk_status_string((hk_status)77), "unknown status");
}

static void test_body_checks(void **state)
{
    (void)state;
    double pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint32_t tri[3] = {0, 1, 2};
    hk_mesh m = {sizeof m, 0, 3, 1, pos, NULL, NULL, tri};
    hk_body b = {0};
    b.struct_size = sizeof b;
    b.mesh = &m;
    char *bad = hk_body_check(&b);
    assert_null(bad);
    uint32_t seg_of[3] = {0, 0, 1};
    hk_segment segs[1] = {{"pelvis", -1, 0}};
    hk_segmentation g = {sizeof g, 3, 1, 0, segs, seg_of};
    b.segmentation = &g;
    bad = hk_body_check(&b);
    assert_non_null(bad);
    assert_string_equal(bad, "segmentation: vertex 2 is in segment 1, but there are only 1 "
                             "segments");
    free(bad);
    seg_of[2] = 0;
    g.vertex_count = 2;
    bad = hk_body_check(&b);
    assert_string_equal(bad, "segmentation: 2 vertices, but the mesh has 3");
    free(bad);
    b.segmentation = NULL;
    hk_joint joints[2] = {{"humanoid_root", -1, 0, {0, 0, 0}}, {"l_hip", 1, 0, {0, 0, 0}}};
    hk_skeleton s = {sizeof s, 2, 1, 0, joints};
    b.skeleton = &s;
    bad = hk_body_check(&b);
    assert_non_null(bad);
    assert_non_null(strstr(bad, "joint 1 ('l_hip'): parent 1"));
    free(bad);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_yaml_errors_have_positions),
        cmocka_unit_test(test_yaml_good_pipeline),
        cmocka_unit_test(test_option_checks),
        cmocka_unit_test(test_suggest),
        cmocka_unit_test(test_json_writer),
        cmocka_unit_test(test_body_checks),
        cmocka_unit_test(test_status_string),
    };
    return hk_test_result(cmocka_run_group_tests_name("core_units", tests, NULL, NULL));
}
