/* Unit tests of the landmark readers/writer (plugins/io/hk_lnd.c) and hkp_caesar_match. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_caesar.h"
#include "hk_io.h"
#include "hk_testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void test_match(void **state)
{
    (void)state;
    static const struct {
        const char *in, *want;
    } ok[] = {
        {"Sellion", "Sellion"},
        {"sellion", "Sellion"},
        {"SELLION.", "Sellion"},
        {"Sellion#", "Sellion"},
        {"Lt. Axilla, Ant", "Lt. Axilla, Ant."},
        {"Lt.Axilla,Ant.", "Lt. Axilla, Ant."},
        {"Left Axilla  Ant", "Lt. Axilla, Ant."},
        {"L. Axilla, Anterior", "Lt. Axilla, Ant."},
        {"Rt. Humeral Lateral Epic", "Rt. Humeral Lateral Epicn"},
        {"Right Humeral Lateral Epicondyle", "Rt. Humeral Lateral Epicn"},
        {"Waist, Preferred, Post", "Waist, Preferred, Post."},
        {"Waist Preferred Posterior", "Waist, Preferred, Post."},
        {"Rt. Metacarpal Phal II", "Rt. Metacarpal Phal. II"},
        {"Rt. Metacarpal Phal. V", "Rt. Metacarpal Phal. V"},
        {"Lt Metatarsal Phal I", "Lt. Metatarsal Phal. I"},
        {"Lt. Calcaneus, Post.", "Lt. Calcaneous, Post."},
        {"Rt Calcaneus Posterior", "Rt. Calcaneous, Post."},
        {"R. Thelion/Bustpoint", "Rt. Thelion/Bustpoint"},
        {"Lt. 10th Rib", "Lt. 10th Rib"},
        {"10th rib midspine", "10th Rib Midspine"},
        {"Rt. ASIS", "Rt. ASIS"},
        {"Lt. PSIS", "Lt. PSIS"},
        {"Acromion, Left", "Lt. Acromion"},
        {"rt. femoral medial epicn.", "Rt. Femoral Medial Epicn"},
    };
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
        int idx = hkp_caesar_match(ok[i].in);
        if (idx < 0 || strcmp(hkp_caesar_landmark_names[idx], ok[i].want) != 0) {
            print_error("'%s' -> %s, expected %s\n", ok[i].in,
                        idx < 0 ? "(none)" : hkp_caesar_landmark_names[idx], ok[i].want);
            fail();
        }
    }
    static const char *const bad[] = {
        "", "Nose", "Lt. Axilla", "Rt. Metacarpal Phal. III", "Lt. Humeral Epicn",
        "Axilla, Ant.",           /* no side: ambiguous between Lt and Rt */
        "Lt. Sellion Extra Word", "Lt. Metacarpal Phal.", "Mid. ASIS",
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int idx = hkp_caesar_match(bad[i]);
        if (idx >= 0) {
            print_error("'%s' matched %s\n", bad[i], hkp_caesar_landmark_names[idx]);
            fail();
        }
    }
    /* every canonical name matches itself */
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++)
        assert_int_equal(hkp_caesar_match(hkp_caesar_landmark_names[i]), i);
}

static int lnd(const char *text, hkp_io_landmarks *out, hkp_diag *d)
{
    return hkp_lnd_read_mem((const uint8_t *)text, strlen(text), "t.lnd", out, d);
}

typedef struct warns {
    int n;
    char last[HKP_ERR_MAX];
} warns;

static void count_warn(void *user, const char *msg)
{
    warns *w = user;
    w->n++;
    snprintf(w->last, sizeof w->last, "%s", msg);
}

static void test_lnd_crafted(void **state)
{
    (void)state;
    const char *text = "SUBJECT_ID = X1\r\nUNITS = MM\r\nAUX = 0\r\n"
                       "  1   0   1  1.30      47.63    -176.82     824.49 Sellion\r\n"
                       "  2   0   1  0.00       0.00       0.00       0.00 Rt. Infraorbitale\r\n"
                       "  3   0   1  1.0       1.5        2.5        3.5 Nose Tip\r\n"
                       "  4   0   1  1.0       9          9          9 Sellion.\r\n"
                       "  5   0   1  1.0       -1e1       2E2        3 Caf\xe9 Point\r\n"
                       "\r\n"
                       "END = 5\r\n";
    hkp_io_landmarks l;
    warns w = {0};
    hkp_diag d = {{0}, count_warn, &w};
    int r = lnd(text, &l, &d);
    if (r)
        print_error("%s\n", d.err);
    assert_int_equal(r, 0);
    assert_int_equal(l.count, 73 + 3);
    assert_string_equal(l.units, "mm");
    assert_string_equal(l.items[0].name, "Sellion");
    assert_true(l.items[0].flags & HK_LANDMARK_PRESENT);
    assert_true(l.items[0].point[2] == 824.49);
    assert_string_equal(l.items[1].name, "Rt. Infraorbitale");
    assert_string_equal(l.items[1].source_name, "Rt. Infraorbitale");
    assert_false(l.items[1].flags & HK_LANDMARK_PRESENT);
    assert_false(l.items[2].flags & HK_LANDMARK_PRESENT); /* not in the file */
    assert_string_equal(l.items[73].name, "Nose Tip");
    assert_int_equal(l.items[73].flags, HK_LANDMARK_PRESENT | HK_LANDMARK_UNMATCHED);
    assert_string_equal(l.items[74].name, "Sellion");
    assert_string_equal(l.items[74].source_name, "Sellion.");
    assert_true(l.items[74].flags & HK_LANDMARK_DUPLICATE);
    assert_string_equal(l.items[75].source_name, "Caf\xc3\xa9 Point"); /* latin-1 -> UTF-8 */
    assert_true(l.items[75].point[0] == -10 && l.items[75].point[1] == 200);
    assert_int_equal(l.unmatched, 2);
    assert_int_equal(l.duplicates, 1);
    assert_int_equal(l.absent, 72);
    assert_true(w.n >= 3);
    hkp_io_landmarks_free(&l);
}

static void test_lnd_errors(void **state)
{
    (void)state;
    static const struct {
        const char *text, *needle;
    } cases[] = {
        {"UNITS = MM\n  1 0 1 1 2 3 4 Sellion\nEND = 1\n", "t.lnd:3: END line before the AUX"},
        {"UNITS = MM\n", "no 'AUX = ...' line"},
        {"AUX = 0\n  1 0 1 1 2 3 4 Sellion\n", "no 'END = ...' line"},
        {"AUX = 0\n  1 0 1 1 2 x 4 Sellion\nEND = 1\n", "t.lnd:2: malformed landmark row"},
        {"AUX = 0\n  1 0 1 1 2 3\nEND = 1\n", "t.lnd:2: malformed landmark row"},
        {"AUX = 0\n  1 0 1 1 2 3 4\nEND = 1\n", "t.lnd:2: landmark row has no name"},
        {"AUX = 0\n\n  1 0 1 1 2 nan 4 Sellion\nEND = 1\n", "t.lnd:3: Y is NaN"},
        {"AUX = 0\n  1 0 1 1 inf 3 4 Sellion\nEND = 1\n", "t.lnd:2: X is infinite"},
        {"UNITS = FURLONG\nAUX = 0\nEND = 0\n", "t.lnd:1: unknown UNITS"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        hkp_io_landmarks l;
        hkp_diag d = {{0}, NULL, NULL};
        if (lnd(cases[i].text, &l, &d) == 0) {
            print_error("case %zu accepted\n", i);
            hkp_io_landmarks_free(&l);
            fail();
        }
        HK_ASSERT_CONTAINS(d.err, cases[i].needle);
    }
}

static void test_lnd_shared(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    static const char *const bodies[] = {"avg_female", "avg_male", "heavy_male",
                                         "tall_thin_female", "short_muscular_male",
                                         "armsdown_female_ascii"};
    for (size_t i = 0; i < 6; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/bodies/%s/scan.lnd", data, bodies[i]);
        hkp_io_landmarks l;
        hkp_diag d = {{0}, NULL, NULL};
        if (hkp_lnd_read_file(path, &l, &d)) {
            print_error("%s\n", d.err);
            fail();
        }
        /* all 73 rows matched: no extras */
        assert_int_equal(l.count, 73);
        assert_int_equal(l.unmatched, 0);
        assert_int_equal(l.duplicates, 0);
        assert_string_equal(l.units, "mm");
        int male = strcmp(bodies[i], "avg_male") == 0;
        assert_int_equal(l.absent, male ? 2 : 0);
        for (int k = 0; k < 73; k++) {
            assert_string_equal(l.items[k].name, hkp_caesar_landmark_names[k]);
            int missing = male && (k == hkp_caesar_landmark_index("Rt. Tragion") ||
                                   k == hkp_caesar_landmark_index("Lt. Knee Crease"));
            assert_int_equal(!(l.items[k].flags & HK_LANDMARK_PRESENT), missing);
        }
        /* subject's left is +x */
        const hk_landmark *la = &l.items[hkp_caesar_landmark_index("Lt. Acromion")];
        const hk_landmark *ra = &l.items[hkp_caesar_landmark_index("Rt. Acromion")];
        assert_true(la->point[0] > ra->point[0]);
        if (male) {
            assert_string_equal(
                l.items[hkp_caesar_landmark_index("Lt. Axilla, Ant.")].source_name,
                "Lt. Axilla, Ant");
            assert_string_equal(
                l.items[hkp_caesar_landmark_index("Rt. Humeral Lateral Epicn")].source_name,
                "Rt. Humeral Lateral Epic");
            assert_string_equal(
                l.items[hkp_caesar_landmark_index("Waist, Preferred, Post.")].source_name,
                "Waist, Preferred, Post");
            assert_string_equal(l.items[hkp_caesar_landmark_index("Rt. Tragion")].source_name,
                                "Rt. Tragion");
        }
        hkp_io_landmarks_free(&l);
    }
}

static void test_csv(void **state)
{
    (void)state;
    const char *csv = "name,x,y,z\n# comment\n"
                      "Sellion,0.1,0.2,1.5\n"
                      "\"Waist, Preferred, Post.\",0.0,0.1,1.0\n"
                      "Lt. Axilla, Ant, 0.2 , 0.0, 1.3\n"
                      "Belly button,0,0,1\n";
    hkp_io_landmarks l;
    hkp_diag d = {{0}, NULL, NULL};
    int r = hkp_lmcsv_read_mem((const uint8_t *)csv, strlen(csv), "t.csv", 1000.0, "mm", &l, &d);
    if (r)
        print_error("%s\n", d.err);
    assert_int_equal(r, 0);
    assert_int_equal(l.count, 74);
    assert_string_equal(l.units, "mm");
    assert_true(l.items[0].flags & HK_LANDMARK_PRESENT);
    assert_true(fabs(l.items[0].point[2] - 1500) < 1e-9);
    int w = hkp_caesar_landmark_index("Waist, Preferred, Post.");
    assert_true(l.items[w].flags & HK_LANDMARK_PRESENT);
    int a = hkp_caesar_landmark_index("Lt. Axilla, Ant.");
    assert_true(fabs(l.items[a].point[0] - 200) < 1e-9);
    assert_string_equal(l.items[73].name, "Belly button");
    hkp_io_landmarks_free(&l);

    /* TSV with no CAESAR names: kept in file order, not an error */
    const char *tsv = "l_hip\t0.1\t0\t0.9\nr_hip\t-0.1\t0\t0.9\textra\n";
    r = hkp_lmcsv_read_mem((const uint8_t *)tsv, strlen(tsv), "t.tsv", 1.0, "m", &l, &d);
    assert_int_equal(r, 0);
    assert_int_equal(l.count, 2);
    assert_string_equal(l.items[1].name, "r_hip");
    assert_int_equal(l.items[1].flags, HK_LANDMARK_PRESENT);
    hkp_io_landmarks_free(&l);

    const char *bad = "name,x,y,z\nSellion,1,2,3\nCrotch,1,two,3\n";
    r = hkp_lmcsv_read_mem((const uint8_t *)bad, strlen(bad), "t.csv", 1.0, "m", &l, &d);
    assert_int_not_equal(r, 0);
    HK_ASSERT_CONTAINS(d.err, "t.csv:3:");
    const char *nan = "Sellion,1,nan,3\n";
    r = hkp_lmcsv_read_mem((const uint8_t *)nan, strlen(nan), "t.csv", 1.0, "m", &l, &d);
    assert_int_not_equal(r, 0);
    HK_ASSERT_CONTAINS(d.err, "t.csv:1: coordinate y is NaN");
}

/* .lnd (mm) -> TSV (m) -> read.landmarks (m): same points. */
static void test_tsv_round_trip(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    if (!data)
        HK_SKIP_NO_SHARED();
    char path[1024];
    snprintf(path, sizeof path, "%s/bodies/avg_male/scan.lnd", data);
    hkp_io_landmarks l, back;
    hkp_diag d = {{0}, NULL, NULL};
    assert_int_equal(hkp_lnd_read_file(path, &l, &d), 0);
    char *dir = hk_tmpdir("io_lm");
    char *out = hk_path(dir, "lm.tsv");
    assert_int_equal(hkp_lm_write_tsv(out, l.items, l.count, 0.001, &d), 0);
    size_t n;
    char *text = hk_read_file(out, &n);
    int lines = 0;
    for (size_t i = 0; i < n; i++)
        lines += text[i] == '\n';
    assert_int_equal(lines, 71); /* 73 minus the 2 absent */
    HK_ASSERT_CONTAINS(text, "Lt. Axilla, Ant.\t"); /* canonical spelling */
    free(text);
    assert_int_equal(hkp_lmcsv_read_file(out, 1.0, "m", &back, &d), 0);
    assert_int_equal(back.count, 73);
    assert_int_equal(back.absent, 2);
    for (int k = 0; k < 73; k++) {
        if (!(l.items[k].flags & HK_LANDMARK_PRESENT))
            continue;
        for (int c = 0; c < 3; c++)
            assert_true(fabs(back.items[k].point[c] - l.items[k].point[c] * 0.001) < 1e-9);
    }
    hkp_io_landmarks_free(&l);
    hkp_io_landmarks_free(&back);
    free(out);
    hk_tmpdir_remove(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_match),
        cmocka_unit_test(test_lnd_crafted),
        cmocka_unit_test(test_lnd_errors),
        cmocka_unit_test(test_lnd_shared),
        cmocka_unit_test(test_csv),
        cmocka_unit_test(test_tsv_round_trip),
    };
    return hk_test_result(cmocka_run_group_tests(tests, NULL, NULL));
}
