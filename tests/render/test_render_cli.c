/* render.preview through the real host. The PNGs are read back by png_stats.py (struct + zlib,
 * not libpng) and checked for what a person should see: three views side by side, the body
 * filling the height, front and back the same width, the left landmarks (red) on the image's
 * right in the front view, on its left in the back view and facing the camera in the left view,
 * segment colours, a weight heat map on the right leg and the right side, a pose (the body
 * leaning in the left view), and exact errors.
 *
 * test_render_cli           the synthetic body (always runs; 77 without python3)
 * test_render_cli shared    paper.yaml on a shared body (77 without ../shared or python3) */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PAPER HK_TEST_SOURCE_DIR "/pipelines/paper.yaml"
#define FILL HK_TEST_SOURCE_DIR "/pipelines/fill.yaml"
#define STATS HK_TEST_SOURCE_DIR "/tests/render/png_stats.py"
#define MAXV 8

typedef struct cls {
    long count;
    double mx, my;
} cls;

enum { C_RED, C_BLUE, C_GREEN, C_YELLOW, C_HOT, C_COLD, C_N };
static const char *const cls_names[C_N] = {"red", "blue", "green", "yellow", "hot", "cold"};

typedef struct png_stats {
    int w, h, views;
    int bg[3];
    int x0[MAXV], x1[MAXV], y0[MAXV], y1[MAXV], hues[MAXV];
    double top_x[MAXV], bottom_x[MAXV];
    cls c[MAXV][C_N];
} png_stats;

static png_stats stats_of(const char *png)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "python3 '%s' '%s'", STATS, png);
    hk_cmd_result r = hk_run_shell(cmd);
    HK_ASSERT_EXIT(r, 0);
    png_stats s;
    memset(&s, 0, sizeof s);
    char *save = NULL;
    for (char *line = strtok_r(r.out, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        int i;
        char name[32];
        long n;
        double mx, my;
        if (sscanf(line, "size %d %d", &s.w, &s.h) == 2 || sscanf(line, "views %d", &s.views) ||
            sscanf(line, "background %d %d %d", &s.bg[0], &s.bg[1], &s.bg[2]) == 3)
            continue;
        if (sscanf(line, "view %d", &i) == 1 && i >= 0 && i < MAXV) {
            assert_int_equal(
                sscanf(line, "view %d %d %d %d %d", &i, &s.x0[i], &s.x1[i], &s.y0[i], &s.y1[i]),
                5);
        } else if (sscanf(line, "profile %d", &i) == 1 && i >= 0 && i < MAXV) {
            assert_int_equal(sscanf(line, "profile %d %lf %lf", &i, &s.top_x[i], &s.bottom_x[i]),
                             3);
        } else if (sscanf(line, "hues %d", &i) == 1 && i >= 0 && i < MAXV) {
            assert_int_equal(sscanf(line, "hues %d %d", &i, &s.hues[i]), 2);
        } else if (sscanf(line, "class %d %31s %ld %lf %lf", &i, name, &n, &mx, &my) == 5 &&
                   i >= 0 && i < MAXV) {
            for (int k = 0; k < C_N; k++)
                if (!strcmp(name, cls_names[k]))
                    s.c[i][k] = (cls){n, mx, my};
        }
    }
    hk_cmd_free(&r);
    return s;
}

static double centre(const png_stats *s, int v) { return 0.5 * (s->x0[v] + s->x1[v]); }

/* Three views in order; the body fills at least `fill` of the height and is not cut; all three
 * at one scale (the same height); front and back mirror each other (the same width); the side
 * is narrower. */
static void check_layout(const png_stats *s, int w, int h, double fill)
{
    assert_int_equal(s->w, w);
    assert_int_equal(s->h, h);
    assert_int_equal(s->views, 3);
    for (int v = 0; v < 3; v++) {
        int bh = s->y1[v] - s->y0[v] + 1;
        print_message("view %d: x %d..%d, y %d..%d (%.0f%% of the height)\n", v, s->x0[v],
                      s->x1[v], s->y0[v], s->y1[v], 100.0 * bh / h);
        assert_true(s->y0[v] > 0 && s->y1[v] < h - 1);
        assert_true(bh >= fill * h);
        assert_true(abs(bh - (s->y1[0] - s->y0[0] + 1)) <= 3);
        if (v)
            assert_true(s->x0[v] > s->x1[v - 1]);
    }
    assert_true(s->x0[0] > 0 && s->x1[2] < w - 1);
    int wf = s->x1[0] - s->x0[0], wb = s->x1[2] - s->x0[2], ws = s->x1[1] - s->x0[1];
    assert_true(abs(wf - wb) <= 3);
    assert_true(ws < wf);
}

/* Left landmarks are red, right ones blue: the subject's left is the image's right from the
 * front, its left from the back; the left view sees the left ones, not the right. */
static void check_sides(const png_stats *s)
{
    for (int v = 0; v < 3; v++)
        print_message("view %d: red %ld at x %.0f, blue %ld at x %.0f, green %ld, yellow %ld "
                      "(centre %.0f)\n",
                      v, s->c[v][C_RED].count, s->c[v][C_RED].mx, s->c[v][C_BLUE].count,
                      s->c[v][C_BLUE].mx, s->c[v][C_GREEN].count, s->c[v][C_YELLOW].count,
                      centre(s, v));
    assert_true(s->c[0][C_RED].count > 200 && s->c[0][C_BLUE].count > 200);
    assert_true(s->c[0][C_RED].mx > centre(s, 0) + 0.1 * (s->x1[0] - s->x0[0]));
    assert_true(s->c[0][C_BLUE].mx < centre(s, 0) - 0.1 * (s->x1[0] - s->x0[0]));
    assert_true(s->c[2][C_RED].count > 200 && s->c[2][C_BLUE].count > 200);
    assert_true(s->c[2][C_RED].mx < centre(s, 2) - 0.1 * (s->x1[2] - s->x0[2]));
    assert_true(s->c[2][C_BLUE].mx > centre(s, 2) + 0.1 * (s->x1[2] - s->x0[2]));
    assert_true(s->c[1][C_RED].count > 200);
    assert_true(s->c[1][C_RED].count > 5 * s->c[1][C_BLUE].count);
    for (int v = 0; v < 3; v++) {
        assert_true(s->c[v][C_GREEN].count > 20);  /* midline landmarks */
        assert_true(s->c[v][C_YELLOW].count > 500); /* joints and bones */
    }
}

static char *file_in(const char *dir, const char *name) { return hk_path(dir, name); }

static const char *const SYNTH_HEAD =
    "hanimkit: 1\n"
    "stages:\n"
    "  - id: synth.body\n"
    "    options: {target_triangles: 30000}\n"
    "  - id: orient.landmarks\n"
    "  - id: skeleton.landmarks\n"
    "  - id: segment.planes\n"
    "  - id: weights.linear\n";

/* SYNTH_HEAD then `stages` in a fresh folder (with the core tests' fixture stages on the
 * plugin path when fx), expected to succeed and to log `needle`; returns the folder. */
static char *run_synth(const char *tag, const char *stages, int fx, const char *needle)
{
    char *dir = hk_tmpdir(tag);
    char *yaml = file_in(dir, "p.yaml"), text[4096];
    snprintf(text, sizeof text, "%s%s", SYNTH_HEAD, stages);
    assert_int_equal(hk_write_file(yaml, text), 0);
    hk_cmd_result r = fx ? hk_run_hostv("--plugin-path", HK_FX_GOOD, "run", yaml, "-o", dir, NULL)
                         : hk_run_hostv("run", yaml, "-o", dir, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, needle);
    hk_cmd_free(&r);
    free(yaml);
    return dir;
}

static void test_synthetic(void **state)
{
    (void)state;
    static const char *const stages =
        "  - id: render.preview\n"
        "    options: {path: scan.png, width: 900, height: 600}\n"
        "  - id: render.preview\n"
        "    label: again\n"
        "    options: {path: scan2.png, width: 900, height: 600}\n"
        "  - id: render.preview\n"
        "    label: plain\n"
        "    options: {path: plain.png, width: 900, height: 600, landmarks: false, "
        "skeleton: false}\n"
        "  - id: render.preview\n"
        "    label: seg\n"
        "    options: {path: seg.png, width: 900, height: 600, colour: segments, "
        "landmarks: false, skeleton: false}\n"
        "  - id: render.preview\n"
        "    label: heat\n"
        "    options: {path: heat.png, width: 900, height: 600, "
        "colour: \"weights:r_knee\", landmarks: false, skeleton: false}\n";
    char *dir = run_synth("render-synth", stages, 0, "front | left | back");

    char *scan = file_in(dir, "scan.png"), *scan2 = file_in(dir, "scan2.png");
    png_stats s = stats_of(scan);
    assert_int_equal(s.bg[0], 244);
    check_layout(&s, 900, 600, 0.88);
    check_sides(&s);

    /* the same input and options give the same bytes */
    size_t n1 = 0, n2 = 0;
    char *b1 = hk_read_file(scan, &n1), *b2 = hk_read_file(scan2, &n2);
    assert_non_null(b1);
    assert_non_null(b2);
    assert_true(n1 == n2 && memcmp(b1, b2, n1) == 0);
    free(b1);
    free(b2);

    /* scan colours are skin, hair and clothes; segments many distinct hues */
    char *plain = file_in(dir, "plain.png"), *seg = file_in(dir, "seg.png");
    png_stats p = stats_of(plain), g = stats_of(seg);
    check_layout(&p, 900, 600, 0.88);
    check_layout(&g, 900, 600, 0.88);
    print_message("hue bins: scan %d, segments %d\n", p.hues[0], g.hues[0]);
    assert_true(p.c[0][C_RED].count < 50 && p.c[0][C_YELLOW].count < 50);
    assert_true(p.hues[0] <= 2);
    assert_true(g.hues[0] >= 6 && g.hues[2] >= 6);

    /* r_knee's weights: hot on the subject's right leg, around knee height (a quarter of the
     * stature above the floor), cold (zero) on most of the body */
    char *heat = file_in(dir, "heat.png");
    png_stats h = stats_of(heat);
    check_layout(&h, 900, 600, 0.88);
    for (int v = 0; v < 3; v++)
        print_message("heat view %d: hot %ld at (%.0f, %.0f), cold %ld\n", v,
                      h.c[v][C_HOT].count, h.c[v][C_HOT].mx, h.c[v][C_HOT].my,
                      h.c[v][C_COLD].count);
    double bh = h.y1[0] - h.y0[0];
    assert_true(h.c[0][C_HOT].count > 300 && h.c[2][C_HOT].count > 300);
    assert_true(h.c[0][C_HOT].mx < centre(&h, 0)); /* subject's right: image left */
    assert_true(h.c[2][C_HOT].mx > centre(&h, 2));
    for (int v = 0; v < 3; v += 2) {
        double up = (h.y1[v] - h.c[v][C_HOT].my) / bh; /* height above the soles, fraction */
        assert_true(up > 0.1 && up < 0.45);
        assert_true(h.c[v][C_COLD].count > 4 * h.c[v][C_HOT].count);
    }
    free(scan);
    free(scan2);
    free(plain);
    free(seg);
    free(heat);
    hk_tmpdir_remove(dir);
}

/* A body in its scanner frame (Z up, facing -Y) drawn upright: every view taller than wide,
 * the midline landmarks (green: head, neck, sternum, spine) in the upper part of the body, the
 * left ones on the proper side of each view. */
static void check_upright(const png_stats *s)
{
    for (int v = 0; v < 3; v++) {
        int bw = s->x1[v] - s->x0[v] + 1, bh = s->y1[v] - s->y0[v] + 1;
        double up = (s->y1[v] - s->c[v][C_GREEN].my) / bh; /* above the soles, fraction */
        print_message("view %d: %d x %d px, midline landmarks at %.2f of the height, red at "
                      "x %.0f, blue at x %.0f (centre %.0f)\n",
                      v, bw, bh, up, s->c[v][C_RED].mx, s->c[v][C_BLUE].mx, centre(s, v));
        assert_true(bh > 1.3 * bw);
        assert_true(s->c[v][C_GREEN].count > 20);
        assert_true(up > 0.55);
    }
    double wf = s->x1[0] - s->x0[0], wb = s->x1[2] - s->x0[2];
    assert_true(s->c[0][C_RED].mx > centre(s, 0) + 0.1 * wf);
    assert_true(s->c[0][C_BLUE].mx < centre(s, 0) - 0.1 * wf);
    assert_true(s->c[2][C_RED].mx < centre(s, 2) - 0.1 * wb);
    assert_true(s->c[2][C_BLUE].mx > centre(s, 2) + 0.1 * wb);
    assert_true(s->c[1][C_RED].count > 5 * s->c[1][C_BLUE].count);
}

/* up: auto finds the axes of a body never turned into the H-Anim frame from its landmarks;
 * up: z without landmarks uses the rule (left +X, so the front is -Y, the scanner's frame);
 * with neither, the body is drawn +Y up (lying: wider than tall) with a warning. */
static void test_upright(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("render-upright");
    char *yaml = file_in(dir, "p.yaml"), *yaml2 = file_in(dir, "q.yaml");
    assert_int_equal(hk_write_file(yaml,
                                   "hanimkit: 1\n"
                                   "stages:\n"
                                   "  - id: synth.body\n"
                                   "    options: {target_triangles: 30000}\n"
                                   "  - id: render.preview\n"
                                   "    options: {path: auto.png, width: 900, height: 600}\n"
                                   "  - id: write.ply\n"
                                   "    options: {path: mesh.ply}\n"),
                     0);
    hk_cmd_result r = hk_run_hostv("run", yaml, "-o", dir, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "landmark points and ");
    hk_cmd_free(&r);
    char *png = file_in(dir, "auto.png");
    png_stats s = stats_of(png);
    check_layout(&s, 900, 600, 0.88);
    check_upright(&s);
    free(png);

    /* the mesh alone, read back from the PLY: no landmarks, no frame metadata */
    char text[2048];
    char *ply = file_in(dir, "mesh.ply");
    snprintf(text, sizeof text,
             "hanimkit: 1\n"
             "stages:\n"
             "  - id: read.ply\n"
             "    options: {path: \"%s\"}\n"
             "  - id: render.preview\n"
             "    options: {path: z.png, width: 900, height: 600, up: z}\n"
             "  - id: render.preview\n"
             "    label: none\n"
             "    options: {path: none.png, width: 900, height: 600}\n",
             ply);
    assert_int_equal(hk_write_file(yaml2, text), 0);
    r = hk_run_hostv("run", yaml2, "-o", dir, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "up z (option), front from the rule left = +x");
    HK_ASSERT_CONTAINS(r.err, "warning: none: nothing says which way the body is up (no frame "
                              "metadata; no landmarks): drawn +Y up, facing +Z; set option up "
                              "(and front), or run orient.landmarks first");
    hk_cmd_free(&r);
    png = file_in(dir, "z.png");
    s = stats_of(png);
    check_layout(&s, 900, 600, 0.88);
    for (int v = 0; v < 3; v++)
        assert_true(s.y1[v] - s.y0[v] > 1.3 * (s.x1[v] - s.x0[v]));
    /* the rule's front is the scanner's -Y: check_layout found the side view the narrow one */
    free(png);
    png = file_in(dir, "none.png");
    s = stats_of(png);
    print_message("no axes: view 0 %d x %d px\n", s.x1[0] - s.x0[0], s.y1[0] - s.y0[0]);
    assert_true(s.x1[0] - s.x0[0] > s.y1[0] - s.y0[0]);
    free(png);
    free(ply);
    free(yaml);
    free(yaml2);
    hk_tmpdir_remove(dir);
}

/* Runs SYNTH_HEAD (or a mesh-only head) plus one render stage; expects exit 1 with `msg` and no
 * PNG left behind. */
static void expect_failure_in(const char *plugin_dir, const char *head, const char *options,
                              const char *msg)
{
    char *dir = hk_tmpdir("render-bad");
    char *yaml = file_in(dir, "p.yaml"), *png = file_in(dir, "x.png"), text[4096];
    snprintf(text, sizeof text, "%s  - id: render.preview\n    options: {path: x.png, %s}\n",
             head, options);
    assert_int_equal(hk_write_file(yaml, text), 0);
    hk_cmd_result r = plugin_dir
                          ? hk_run_hostv("--plugin-path", plugin_dir, "run", yaml, "-o", dir, NULL)
                          : hk_run_hostv("run", yaml, "-o", dir, NULL);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, msg);
    assert_false(hk_file_exists(png));
    hk_cmd_free(&r);
    free(yaml);
    free(png);
    hk_tmpdir_remove(dir);
}

static void expect_failure(const char *head, const char *options, const char *msg)
{
    expect_failure_in(NULL, head, options, msg);
}

/* The same with the core tests' fixture stages (test.poses) on the plugin path. */
static void expect_failure_fx(const char *head, const char *options, const char *msg)
{
    expect_failure_in(HK_FX_GOOD, head, options, msg);
}

static const char *const MESH_ONLY =
    "hanimkit: 1\n"
    "stages:\n"
    "  - id: synth.body\n"
    "    options: {target_triangles: 4000}\n"
    "  - id: orient.landmarks\n";

static void test_errors(void **state)
{
    (void)state;
    expect_failure(MESH_ONLY, "colour: bogus",
                   "option colour: 'bogus' is not one of scan, segments, "
                   "weights:JOINT, fallback");
    expect_failure(MESH_ONLY, "colour: segments",
                   "colour 'segments' needs a segmentation; run segment.planes "
                   "or segment.nearest before this stage");
    expect_failure(MESH_ONLY, "colour: \"weights:l_knee\"",
                   "colour 'weights:l_knee' needs skin weights");
    expect_failure(SYNTH_HEAD, "colour: \"weights:l_knees\"",
                   "option colour: the skeleton has no joint 'l_knees'; "
                   "expected weights:JOINT with one of: humanoid_root, ");
    expect_failure(MESH_ONLY, "width: 8", "8 is out of range; expected 16 to 8192");
    expect_failure(MESH_ONLY, "colour: fallback",
                   "colour 'fallback' needs skin weights from a stage that records its "
                   "fallback vertices");
    expect_failure(MESH_ONLY, "up: w",
                   "option up: 'w' is not one of auto, x, y, z, +x, +y, +z, -x, -y, -z");
    expect_failure(MESH_ONLY, "up: \"+\"",
                   "option up: '+' is not one of auto, x, y, z, +x, +y, +z, -x, -y, -z");
    expect_failure(MESH_ONLY, "up: z, front: yy",
                   "option front: 'yy' is not one of auto, x, y, z, +x, +y, +z, -x, -y, -z");
    expect_failure(MESH_ONLY, "front: -y", "option front: '-y' needs an up axis too (option up)");
    expect_failure(MESH_ONLY, "up: z, front: -z",
                   "options up 'z' and front '-z' are the same axis");
}

/* colour: fallback. Bone heat with a narrow visibility cone leaves many vertices seeing no
 * bone; the solver's own count (its warning) must be what the picture paints orange ("hot"),
 * and linear weights (no fallback) paint none. */
static void test_fallback(void **state)
{
    (void)state;
    char *dir = hk_tmpdir("render-fallback");
    char *yaml = file_in(dir, "p.yaml");
    assert_int_equal(hk_write_file(yaml,
                                   "hanimkit: 1\n"
                                   "stages:\n"
                                   "  - id: synth.body\n"
                                   "    options: {target_triangles: 30000}\n"
                                   "  - id: orient.landmarks\n"
                                   "  - id: skeleton.landmarks\n"
                                   "  - id: segment.planes\n"
                                   "  - id: weights.heat\n"
                                   "    options: {cone_deg: 40}\n"
                                   "  - id: render.preview\n"
                                   "    options: {path: fb.png, width: 900, height: 600, "
                                   "colour: fallback, landmarks: false, skeleton: false}\n"
                                   "  - id: weights.linear\n"
                                   "  - id: render.preview\n"
                                   "    label: linear\n"
                                   "    options: {path: lin.png, width: 900, height: 600, "
                                   "colour: fallback, landmarks: false, skeleton: false}\n"),
                     0);
    hk_cmd_result r = hk_run_hostv("run", yaml, "-o", dir, NULL);
    HK_ASSERT_EXIT(r, 0);
    unsigned k = 0, n = 0;
    const char *w = strstr(r.err, "weights.heat: ");
    assert_non_null(w);
    assert_int_equal(sscanf(w, "weights.heat: %u of %u vertices see no bone", &k, &n), 2);
    assert_true(k > 100 && k < n / 2);
    char want[160];
    snprintf(want, sizeof want, "render.preview: colour fallback: %u of %u vertices got "
                                "fallback weights", k, n);
    HK_ASSERT_CONTAINS(r.err, want);
    snprintf(want, sizeof want, "linear: colour fallback: 0 of %u vertices", n);
    HK_ASSERT_CONTAINS(r.err, want);
    hk_cmd_free(&r);
    char *fb = file_in(dir, "fb.png"), *lin = file_in(dir, "lin.png");
    png_stats a = stats_of(fb), b = stats_of(lin);
    check_layout(&a, 900, 600, 0.88);
    for (int v = 0; v < 3; v++) {
        print_message("fallback view %d: hot %ld (linear %ld)\n", v, a.c[v][C_HOT].count,
                      b.c[v][C_HOT].count);
        assert_true(a.c[v][C_HOT].count > 200);
        assert_int_equal(b.c[v][C_HOT].count, 0);
    }
    free(fb);
    free(lin);
    free(yaml);
    hk_tmpdir_remove(dir);
}

/* The fixture stage test.poses (tests/core/fixtures) turns the whole mesh 30 degrees about +X
 * through joint 1 (sacroiliac) in its pose bend_030: the head goes forward (+Z), which the left
 * view shows on the image's left, the feet back. Skeleton and landmarks are left out: the
 * fixture moves no joint but joint 1. */
static void test_pose(void **state)
{
    (void)state;
    static const char *const stages =
        "  - id: test.poses\n"
        "    options: {posed: true}\n"
        "  - id: render.preview\n"
        "    options: {path: rest.png, width: 900, height: 600, landmarks: false, "
        "skeleton: false}\n"
        "  - id: render.preview\n"
        "    label: bend\n"
        "    options: {path: bend.png, width: 900, height: 600, landmarks: false, "
        "skeleton: false, pose: bend_030}\n";
    char *dir = run_synth("render-pose", stages, 1, "pose bend_030");
    char *rest = file_in(dir, "rest.png"), *bend = file_in(dir, "bend.png");
    png_stats a = stats_of(rest), b = stats_of(bend);
    assert_int_equal(b.views, 3);
    double ha = a.y1[1] - a.y0[1], hb = b.y1[1] - b.y0[1];
    print_message("left view lean (bottom - top x): rest %.0f of %.0f px, bend_030 %.0f of %.0f\n",
                  a.bottom_x[1] - a.top_x[1], ha, b.bottom_x[1] - b.top_x[1], hb);
    assert_true(fabs(a.bottom_x[1] - a.top_x[1]) < 0.1 * ha);
    assert_true(b.bottom_x[1] - b.top_x[1] > 0.3 * hb);
    /* the lean is about +X: front and back views stay upright and mirror each other */
    assert_true(fabs(b.bottom_x[0] - b.top_x[0]) < 0.05 * hb);
    assert_true(abs((b.x1[0] - b.x0[0]) - (b.x1[2] - b.x0[2])) <= 3);
    free(rest);
    free(bend);
    hk_tmpdir_remove(dir);
}

/* The real thing: pose.test and deform.lbs flex the left elbow 90 degrees, so the forearm
 * points forward (+Z) and widens the left view by about its length. */
static void test_pose_deformed(void **state)
{
    (void)state;
    static const char *const stages =
        "  - id: pose.test\n"
        "  - id: deform.lbs\n"
        "  - id: render.preview\n"
        "    options: {path: rest.png, width: 900, height: 600, landmarks: false, "
        "skeleton: false}\n"
        "  - id: render.preview\n"
        "    label: flex\n"
        "    options: {path: flex.png, width: 900, height: 600, landmarks: false, "
        "skeleton: false, pose: l_elbow_flex_090}\n";
    char *dir = run_synth("render-deform", stages, 0, "pose l_elbow_flex_090");
    char *rest = file_in(dir, "rest.png"), *flex = file_in(dir, "flex.png");
    png_stats a = stats_of(rest), b = stats_of(flex);
    check_layout(&a, 900, 600, 0.88);
    assert_int_equal(b.views, 3);
    double wa = a.x1[1] - a.x0[1], wb = b.x1[1] - b.x0[1], h = a.y1[1] - a.y0[1];
    print_message("left view width: rest %.0f px, l_elbow_flex_090 %.0f px (height %.0f)\n", wa,
                  wb, h);
    assert_true(wb > wa + 0.08 * h);
    free(rest);
    free(flex);
    hk_tmpdir_remove(dir);
}

static void test_pose_errors(void **state)
{
    (void)state;
    char head[2048];
    expect_failure(SYNTH_HEAD, "pose: bend_030",
                   "option pose: 'bend_030': the body has no poses; run "
                   "pose.test or pose.frames and then deform.lbs or deform.dqs before this stage");
    snprintf(head, sizeof head, "%s  - id: test.poses\n", SYNTH_HEAD);
    expect_failure_fx(head, "pose: bend_030",
                      "option pose: 'bend_030' has no posed mesh yet; run "
                      "deform.lbs or deform.dqs before this stage");
    snprintf(head, sizeof head, "%s  - id: test.poses\n    options: {posed: true}\n",
             SYNTH_HEAD);
    expect_failure_fx(head, "pose: bend_31",
                      "option pose: the body has no pose 'bend_31'; expected "
                      "one of: rest, bend_030");
}

static void test_shared(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    assert_non_null(data);
    char mesh[1024], lnd[1024];
    snprintf(mesh, sizeof mesh, "mesh=%s/bodies/avg_male/scan.ply", data);
    snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/avg_male/scan.lnd", data);
    char *dir = hk_tmpdir("render-shared");
    hk_cmd_result r = hk_run_hostv("run", PAPER, "-i", mesh, "-i", lnd, "-o", dir, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "wrote ");
    HK_ASSERT_CONTAINS(r.err, "/preview.png");
    hk_cmd_free(&r);
    char *png = file_in(dir, "preview.png");
    png_stats s = stats_of(png);
    check_layout(&s, 1536, 1024, 0.8); /* the stage's default size */
    check_sides(&s);
    free(png);
    hk_tmpdir_remove(dir);
}

/* fill.yaml keeps the scan in its own frame (Z up) and units; its preview is upright from the
 * landmarks, and from up: z without them. */
static void test_shared_fill(void **state)
{
    (void)state;
    const char *data = hk_shared_data_dir();
    assert_non_null(data);
    char mesh[1024], lnd[1024];
    snprintf(mesh, sizeof mesh, "mesh=%s/bodies/armsdown_female_ascii/scan.ply", data);
    snprintf(lnd, sizeof lnd, "landmarks=%s/bodies/armsdown_female_ascii/scan.lnd", data);
    char *dir = hk_tmpdir("render-fill");
    hk_cmd_result r = hk_run_hostv("run", FILL, "-i", mesh, "-i", lnd, "-o", dir, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "/preview.png");
    HK_ASSERT_CONTAINS(r.err, "landmark points and ");
    hk_cmd_free(&r);
    char *png = file_in(dir, "preview.png");
    png_stats s = stats_of(png);
    check_layout(&s, 1536, 1024, 0.8);
    check_upright(&s);
    free(png);
    char *dir2 = hk_tmpdir("render-fill-z");
    r = hk_run_hostv("run", FILL, "-i", mesh, "-o", dir2, "--set", "render.preview.up=z", NULL);
    HK_ASSERT_EXIT(r, 0);
    hk_cmd_free(&r);
    png = file_in(dir2, "preview.png");
    s = stats_of(png);
    check_layout(&s, 1536, 1024, 0.8);
    for (int v = 0; v < 3; v++)
        assert_true(s.y1[v] - s.y0[v] > 1.3 * (s.x1[v] - s.x0[v]));
    free(png);
    /* the same scan (mm) without its `comment units` line: the units guessed from its size
     * put the .lnd (mm) on it, so the body, not stray landmarks, fills the picture */
    char cmd[4096], nmesh[1200];
    snprintf(cmd, sizeof cmd,
             "grep -av '^comment units' '%s/bodies/armsdown_female_ascii/scan.ply' > '%s/nu.ply'",
             data, dir2);
    hk_cmd_result g = hk_run_shell(cmd);
    HK_ASSERT_EXIT(g, 0);
    hk_cmd_free(&g);
    snprintf(nmesh, sizeof nmesh, "mesh=%s/nu.ply", dir2);
    char *dir3 = hk_tmpdir("render-fill-nu");
    r = hk_run_hostv("run", FILL, "-i", nmesh, "-i", lnd, "-o", dir3, NULL);
    HK_ASSERT_EXIT(r, 0);
    HK_ASSERT_CONTAINS(r.err, "render.preview: the mesh's units are not known: mm, from its size");
    hk_cmd_free(&r);
    png = file_in(dir3, "preview.png");
    s = stats_of(png);
    check_layout(&s, 1536, 1024, 0.8);
    check_upright(&s);
    free(png);
    hk_tmpdir_remove(dir);
    hk_tmpdir_remove(dir2);
    hk_tmpdir_remove(dir3);
}

int main(int argc, char **argv)
{
    hk_cmd_result py = hk_run_shell("python3 -c 'import zlib, struct' 2>&1");
    int have_python = py.exit_code == 0;
    hk_cmd_free(&py);
    if (!have_python) {
        printf("python3 is not installed: skipped\n");
        return 77;
    }
    if (argc > 1 && !strcmp(argv[1], "shared")) {
        if (!hk_shared_data_dir()) {
            printf("no ../shared/data: skipped\n");
            return 77;
        }
        const struct CMUnitTest tests[] = {cmocka_unit_test(test_shared),
                                           cmocka_unit_test(test_shared_fill)};
        return cmocka_run_group_tests(tests, NULL, NULL);
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_synthetic),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_upright),
        cmocka_unit_test(test_fallback),
        cmocka_unit_test(test_pose),
        cmocka_unit_test(test_pose_deformed),
        cmocka_unit_test(test_pose_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
