/* bench_render [--runs N] [--triangles N] [--out FILE.png]: the three-view preview of the
 * synthetic body (turned into the H-Anim frame, its 73 landmarks as markers) at 1024x1024 and
 * at the stage's default 1536x1024. Each run is what render.preview does per body: vertex
 * normals, a fresh OSMesa context, the draw, the read-back and the PNG file. Prints the best
 * and mean wall time of each part, and of the whole also the first run's, which pays what a
 * fresh process pays (Mesa's LLVM set-up and shader compiles): a batch starts one per body. */
#include "hk_normals.h"
#include "hk_render.h"
#include "hk_synth_body.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

static double cpu(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec +
           (double)u.ru_stime.tv_sec + 1e-6 * (double)u.ru_stime.tv_usec;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct stat3 {
    double first, best, sum;
    int n;
} stat3;

static void add(stat3 *s, double v)
{
    if (!s->n++)
        s->first = v;
    if (v < s->best)
        s->best = v;
    s->sum += v;
}

int main(int argc, char **argv)
{
    int runs = 10;
    uint32_t tris = 50000;
    const char *out = "bench_render.png";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--triangles") && i + 1 < argc)
            tris = (uint32_t)atol(argv[++i]);
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else {
            fprintf(stderr, "usage: bench_render [--runs N] [--triangles N] [--out FILE.png]\n");
            return 2;
        }
    }
    if (runs < 1)
        runs = 1;
    hkp_synth_params p;
    hkp_synth_params_default(&p);
    p.target_triangles = tris;
    hkp_synth_body b;
    hkp_diag dg = {"", NULL, NULL};
    if (hkp_synth_body_generate(&p, &hkp_mesh_malloc, &b, &dg) != HK_OK) {
        fprintf(stderr, "bench_render: %s\n", dg.err);
        free(b.mesh);
        return 1;
    }
    /* scanner frame (Z up, facing -Y) to H-Anim (Y up, facing +Z), feet at y = 0 */
    for (uint32_t v = 0; v < b.mesh->vertex_count; v++) {
        double *q = b.mesh->positions + 3 * (size_t)v;
        double x = q[0], y = q[1], z = q[2];
        q[0] = x, q[1] = z - HK_SYNTH_FLOOR_Z_M, q[2] = -y;
    }
    double lm[HK_CAESAR_LANDMARK_COUNT * 3];
    uint8_t lrgb[HK_CAESAR_LANDMARK_COUNT * 3];
    for (int l = 0; l < HK_CAESAR_LANDMARK_COUNT; l++) {
        const double *q = b.landmarks_mm[l];
        lm[3 * l] = q[0] / 1000.0, lm[3 * l + 1] = q[2] / 1000.0 - HK_SYNTH_FLOOR_Z_M;
        lm[3 * l + 2] = -q[1] / 1000.0;
        lrgb[3 * l] = 220, lrgb[3 * l + 1] = 30, lrgb[3 * l + 2] = 30;
    }
    float *nrm = malloc(3 * (size_t)b.mesh->vertex_count * sizeof *nrm);
    static const uint32_t sizes[2][2] = {{1024, 1024}, {1536, 1024}};
    uint8_t *rgb = malloc((size_t)1536 * 1024 * 3);
    if (!nrm || !rgb) {
        fprintf(stderr, "bench_render: out of memory\n");
        return 1;
    }
    printf("body: %u vertices, %u triangles, %d landmarks; %d runs per size\n",
           b.mesh->vertex_count, b.mesh->triangle_count, HK_CAESAR_LANDMARK_COUNT, runs);
    for (int si = 0; si < 2; si++) {
        uint32_t w = sizes[si][0], h = sizes[si][1];
        stat3 sn = {0, INFINITY, 0, 0}, sr = sn, sp = sn, st = sn, sc_ = sn;
        hkp_render_layout lay;
        for (int r = 0; r < runs; r++) {
            double t0 = now(), c0 = cpu();
            static const double up[3] = {0, 1, 0};
            if (hkp_vertex_normals(b.mesh->positions, b.mesh->vertex_count, b.mesh->triangles,
                                   b.mesh->triangle_count, up, nrm))
                return 1;
            double t1 = now();
            hkp_render_scene sc = {b.mesh->vertex_count,
                                   b.mesh->triangle_count,
                                   b.mesh->positions,
                                   nrm,
                                   b.mesh->colors,
                                   b.mesh->triangles,
                                   HK_CAESAR_LANDMARK_COUNT,
                                   lm,
                                   lrgb,
                                   0,
                                   NULL,
                                   NULL};
            if (hkp_render_three_views(&sc, w, h, rgb, &lay, &dg)) {
                fprintf(stderr, "bench_render: %s\n", dg.err);
                return 1;
            }
            double t2 = now();
            if (hkp_png_write_rgb(out, rgb, w, h, &dg)) {
                fprintf(stderr, "bench_render: %s\n", dg.err);
                return 1;
            }
            double t3 = now();
            add(&sn, t1 - t0);
            add(&sr, t2 - t1);
            add(&sp, t3 - t2);
            add(&st, t3 - t0);
            add(&sc_, cpu() - c0);
        }
        printf("%ux%u (%s): normals best %.1f ms mean %.1f | context+draw+read best %.1f ms "
               "mean %.1f | png best %.1f ms mean %.1f | total first %.1f ms best %.1f mean %.1f "
               "| cpu (all threads) first %.1f ms best %.1f mean %.1f\n",
               w, h, lay.renderer, 1e3 * sn.best, 1e3 * sn.sum / runs, 1e3 * sr.best,
               1e3 * sr.sum / runs, 1e3 * sp.best, 1e3 * sp.sum / runs, 1e3 * st.first,
               1e3 * st.best, 1e3 * st.sum / runs, 1e3 * sc_.first, 1e3 * sc_.best,
               1e3 * sc_.sum / runs);
    }
    free(nrm);
    free(rgb);
    free(b.mesh);
    return 0;
}
