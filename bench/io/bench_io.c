/* bench_io [N] [DATA_DIR]: best-of-N wall time of reading PLY files through the io core:
 * every shared scan (bodies/ * /scan.ply) and a generated 500k-triangle binary file
 * (float xyz + uchar rgb, uchar/int faces) written with hkp_ply_write_file. */
#include "hk_clock.h"
#include "hk_io.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifndef HK_BENCH_SHARED_DIR
#define HK_BENCH_SHARED_DIR "../shared/data"
#endif


static int bench_file(const char *label, const char *path, int n)
{
    static const hkp_ply_read_opts opts = {1, 1};
    double best = 1e30, sum = 0;
    uint32_t nv = 0, nt = 0;
    for (int i = 0; i < n; i++) {
        hk_mesh *m;
        hkp_io_read_info m_info;
        hkp_diag d = {{0}, NULL, NULL};
        double t0 = hkp_now();
        if (hkp_ply_read_file(path, &opts, &hkp_mesh_malloc, &m, &m_info, &d)) {
            fprintf(stderr, "%s\n", d.err);
            return -1;
        }
        double t = hkp_now() - t0;
        nv = m->vertex_count;
        nt = m->triangle_count;
        free(m);
        best = t < best ? t : best;
        sum += t;
    }
    printf("%-28s %8u V %8u T   best %7.1f ms   mean %7.1f ms   %6.1f Mtri/s\n", label, nv, nt,
           best * 1e3, sum / n * 1e3, nt / best * 1e-6);
    return 0;
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 5;
    if (n < 1)
        n = 1;
    const char *data = argc > 2 ? argv[2] : HK_BENCH_SHARED_DIR;
    printf("read.ply benchmark, best of %d\n", n);

    /* A 501x501 grid: 251001 vertices, 500000 triangles. */
    uint32_t g = 501;
    hk_mesh m;
    memset(&m, 0, sizeof m);
    m.vertex_count = g * g;
    m.triangle_count = 2 * (g - 1) * (g - 1);
    m.positions = malloc(3 * sizeof(double) * m.vertex_count);
    m.colors = malloc(3 * (size_t)m.vertex_count);
    m.triangles = malloc(3 * sizeof(uint32_t) * m.triangle_count);
    m.flags = HK_MESH_COLORS;
    if (!m.positions || !m.colors || !m.triangles)
        return 1;
    for (uint32_t j = 0; j < g; j++)
        for (uint32_t i = 0; i < g; i++) {
            size_t v = (size_t)j * g + i;
            m.positions[3 * v] = i * 0.002;
            m.positions[3 * v + 1] = j * 0.002;
            m.positions[3 * v + 2] = 0.01 * sin(i * 0.1);
            m.colors[3 * v] = (uint8_t)i;
            m.colors[3 * v + 1] = (uint8_t)j;
            m.colors[3 * v + 2] = 128;
        }
    size_t t = 0;
    for (uint32_t j = 0; j + 1 < g; j++)
        for (uint32_t i = 0; i + 1 < g; i++) {
            uint32_t a = j * g + i, b = a + 1, c = a + g, d = c + 1;
            uint32_t tri[6] = {a, b, d, a, d, c};
            memcpy(m.triangles + 3 * t, tri, sizeof tri);
            t += 2;
        }
    char tmpl[] = "/tmp/hk_bench_io_XXXXXX";
    int fd = mkstemp(tmpl);
    if (fd < 0)
        return 1;
    close(fd);
    hkp_ply_write_opts wo = {0, 0, 1, 0, "m"};
    hkp_diag d = {{0}, NULL, NULL};
    double t0 = hkp_now();
    if (hkp_ply_write_file(tmpl, &m, &wo, &d)) {
        fprintf(stderr, "%s\n", d.err);
        return 1;
    }
    printf("%-28s write %.1f ms\n", "generated 500k (binary)", (hkp_now() - t0) * 1e3);
    int rc = bench_file("generated 500k (binary)", tmpl, n);
    wo.ascii = 1;
    if (hkp_ply_write_file(tmpl, &m, &wo, &d) == 0)
        rc |= bench_file("generated 500k (ascii)", tmpl, n > 3 ? 3 : n);
    unlink(tmpl);
    free(m.positions);
    free(m.colors);
    free(m.triangles);

    char bodies[1024];
    snprintf(bodies, sizeof bodies, "%s/bodies", data);
    DIR *dir = opendir(bodies);
    if (!dir) {
        printf("(no shared data at %s: scans skipped)\n", bodies);
        return rc ? 1 : 0;
    }
    char names[32][256];
    int nn = 0;
    struct dirent *e;
    while ((e = readdir(dir)) && nn < 32)
        if (e->d_name[0] != '.')
            if (snprintf(names[nn], sizeof names[0], "%s", e->d_name) < (int)sizeof names[0])
                nn++;
    closedir(dir);
    for (int i = 0; i < nn; i++)
        for (int k = i + 1; k < nn; k++)
            if (strcmp(names[i], names[k]) > 0) {
                char tmp[256];
                memcpy(tmp, names[i], sizeof tmp);
                memcpy(names[i], names[k], sizeof tmp);
                memcpy(names[k], tmp, sizeof tmp);
            }
    for (int i = 0; i < nn; i++) {
        char p[2048];
        if (snprintf(p, sizeof p, "%s/%s/scan.ply", bodies, names[i]) < (int)sizeof p &&
            access(p, R_OK) == 0)
            rc |= bench_file(names[i], p, n);
    }
    return rc ? 1 : 0;
}
