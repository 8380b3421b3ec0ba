/* bench_simplify: for each shared scan, simplify to 50k triangles with simplify.qem's core and
 * with meshoptimizer's meshopt_simplify in the same run, and compare time (best of 3) and
 * quality against the original scan (two-sided distances and colour, hk_measure) plus
 * non-manifold edges and duplicate faces. Prints a Markdown table.
 *
 * usage: bench_simplify [--runs N] [--samples N] [--target N] [--color-weight W]
 *                       [--boundary-weight W] [--no-lock] [--hash] [--qem-only]
 *                       [--strategy greedy|passes|both] [scan.ply ...]
 * Without files it uses every bodies/<name>/scan.ply of the shared data. */
#include "hk_io.h"
#include "hk_measure.h"
#include "hk_mesh_topo.h"
#include "hk_simplify.h"

#include <meshoptimizer.h>

#include <dirent.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

typedef struct row {
    const char *method;
    uint32_t faces;
    double time;
    hk_measure_result m;
    uint32_t nm_edges, dup_faces;
    long long euler;
    uint32_t loops, comps;
} row;

static void topo_of(const hk_mesh *m, row *r)
{
    hk_mesh_topo t;
    hk_topo_summary s;
    r->euler = 0;
    r->loops = r->comps = 0;
    if (hk_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL))
        return;
    if (!hk_topo_summarize(&t, &s)) {
        r->euler = (long long)s.euler;
        r->loops = s.boundary_loops;
        r->comps = s.components_by_edge;
    }
    hk_topo_free(&t);
}

static void print_row(const char *body, const row *r)
{
    printf("| %s | %s | %u | %.3f | %.4f | %.3f | %.4f | %.2f | %u | %u | %lld / %u / %u |\n", body,
           r->method, r->faces, r->time, r->m.rms, r->m.hausdorff, r->m.mean, r->m.color_rms,
           r->nm_edges, r->dup_faces, r->euler, r->loops, r->comps);
    fflush(stdout);
}

/* FNV-1a over the whole result, to check run-to-run (and change-to-change) identity. */
static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        h ^= b[i];
        h *= 1099511628211ull;
    }
    return h;
}

static uint64_t result_hash(const hk_simplify_result *r)
{
    uint64_t h = 14695981039346656037ull;
    h = fnv(h, r->positions, 3 * (size_t)r->vertex_count * sizeof(double));
    if (r->colors)
        h = fnv(h, r->colors, 3 * (size_t)r->vertex_count);
    h = fnv(h, r->triangles, 3 * (size_t)r->triangle_count * sizeof(uint32_t));
    h = fnv(h, r->source_vertex, (size_t)r->vertex_count * sizeof(uint32_t));
    return h;
}

static int bench_file(const char *path, int runs, uint32_t samples, uint32_t target,
                      const hk_qem_opts *qopts, int strategies, int print_hash, int qem_only)
{
    hk_io_diag diag = {{0}, NULL, NULL};
    hk_io_mesh io;
    hk_ply_read_opts ro = {0, 1};
    if (hk_ply_read_file(path, &ro, &io, &diag)) {
        fprintf(stderr, "bench_simplify: %s\n", diag.err);
        return -1;
    }
    const hk_mesh *in = &io.m;
    /* Figures in mm: the scans are in metres except the ones that say mm. */
    double scale = strcmp(io.units, "mm") == 0 ? 1.0 : 1000.0;
    if (!io.units[0] && strstr(path, "ascii"))
        scale = 1.0;
    char body[128];
    {
        const char *e = strrchr(path, '/');
        const char *b = path;
        size_t n = strlen(path);
        if (e) {
            const char *p = e;
            while (p > path && p[-1] != '/')
                p--;
            b = p;
            n = (size_t)(e - p);
        }
        if (n >= sizeof(body))
            n = sizeof(body) - 1;
        memcpy(body, b, n);
        body[n] = 0;
    }
    hk_measure_opts mo = {samples, 12345u, scale};
    row in_row;
    memset(&in_row, 0, sizeof(in_row));
    in_row.method = "input";
    in_row.faces = in->triangle_count;
    hk_measure_defects(in, &in_row.nm_edges, &in_row.dup_faces);
    topo_of(in, &in_row);
    memset(&in_row.m, 0, sizeof(in_row.m));
    print_row(body, &in_row);

    /* simplify.qem, once per requested strategy */
    for (int st = 0; st < 2; st++) {
        if (!(strategies & (1 << st)))
            continue;
        hk_qem_opts qo = *qopts;
        qo.target_faces = target;
        qo.strategy = st == 0 ? HK_QEM_GREEDY : HK_QEM_PASSES;
        const char *sname = st == 0 ? "greedy" : "passes";
        hk_simplify_result res = {0};
        row q;
        memset(&q, 0, sizeof(q));
        q.method = st == 0 ? "simplify.qem greedy" : "simplify.qem passes";
        q.time = INFINITY;
        char err[HK_SIMPLIFY_ERR_MAX];
        for (int r = 0; r < runs; r++) {
            hk_simplify_result_free(&res);
            double t0 = now_s();
            if (hk_qem_simplify(in->positions, in->colors, in->vertex_count, in->triangles,
                                in->triangle_count, &qo, &res, err, sizeof(err))) {
                fprintf(stderr, "bench_simplify: %s: %s\n", path, err);
                hk_io_mesh_free(&io);
                return -1;
            }
            double dt = now_s() - t0;
            q.time = dt < q.time ? dt : q.time;
        }
        if (qem_only)
            printf("%s qem %s time %.3f s (best of %d)\n", body, sname, q.time, runs);
        if (print_hash)
            printf("%s qem %s output hash %016llx (%u vertices, %u triangles, %u collapses)\n",
                   body, sname, (unsigned long long)result_hash(&res), res.vertex_count,
                   res.triangle_count, res.collapses);
        if (!qem_only) {
            hk_mesh qm = {sizeof(hk_mesh), res.colors ? HK_MESH_COLORS : 0, res.vertex_count,
                          res.triangle_count, res.positions, NULL, res.colors, res.triangles};
            q.faces = res.triangle_count;
            hk_measure_meshes(in, &qm, &mo, &q.m);
            hk_measure_defects(&qm, &q.nm_edges, &q.dup_faces);
            topo_of(&qm, &q);
            print_row(body, &q);
        }
        hk_simplify_result_free(&res);
    }
    if (qem_only) {
        hk_io_mesh_free(&io);
        return 0;
    }

    /* meshoptimizer on the same triangles (float positions, as it requires). */
    size_t nv = in->vertex_count, ni = 3 * (size_t)in->triangle_count;
    float *fp = malloc(nv * 3 * sizeof(float));
    unsigned int *dst = malloc(ni * sizeof(unsigned int));
    if (!fp || !dst) {
        free(fp);
        free(dst);
        hk_io_mesh_free(&io);
        return -1;
    }
    for (size_t i = 0; i < 3 * nv; i++)
        fp[i] = (float)in->positions[i];
    row mr;
    memset(&mr, 0, sizeof(mr));
    mr.method = "meshopt_simplify";
    mr.time = INFINITY;
    size_t nout = 0;
    for (int r = 0; r < runs; r++) {
        double t0 = now_s();
        nout = meshopt_simplify(dst, in->triangles, ni, fp, nv, 3 * sizeof(float),
                                3 * (size_t)target, FLT_MAX, 0, NULL);
        double dt = now_s() - t0;
        mr.time = dt < mr.time ? dt : mr.time;
    }
    hk_mesh mm = {sizeof(hk_mesh), in->flags & HK_MESH_COLORS, in->vertex_count,
                  (uint32_t)(nout / 3), in->positions, NULL, in->colors, dst};
    mr.faces = mm.triangle_count;
    hk_measure_meshes(in, &mm, &mo, &mr.m);
    hk_measure_defects(&mm, &mr.nm_edges, &mr.dup_faces);
    topo_of(&mm, &mr);
    print_row(body, &mr);
    free(fp);
    free(dst);
    hk_io_mesh_free(&io);
    return 0;
}

int main(int argc, char **argv)
{
    int runs = 3, print_hash = 0, qem_only = 0, strategies = 1;
    hk_qem_opts qo;
    hk_qem_opts_default(&qo);
    uint32_t samples = 200000, target = 50000;
    char *files[64];
    int nf = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--samples") && i + 1 < argc)
            samples = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--target") && i + 1 < argc)
            target = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--color-weight") && i + 1 < argc)
            qo.color_weight = atof(argv[++i]);
        else if (!strcmp(argv[i], "--boundary-weight") && i + 1 < argc)
            qo.boundary_weight = atof(argv[++i]);
        else if (!strcmp(argv[i], "--strategy") && i + 1 < argc) {
            const char *v = argv[++i];
            if (!strcmp(v, "greedy"))
                strategies = 1;
            else if (!strcmp(v, "passes"))
                strategies = 2;
            else if (!strcmp(v, "both"))
                strategies = 3;
            else {
                fprintf(stderr, "bench_simplify: --strategy %s: expected greedy, passes or both\n", v);
                return 2;
            }
        }
        else if (!strcmp(argv[i], "--no-lock"))
            qo.lock_boundary = 0;
        else if (!strcmp(argv[i], "--hash"))
            print_hash = 1;
        else if (!strcmp(argv[i], "--qem-only"))
            qem_only = print_hash = 1;
        else if (!strcmp(argv[i], "--help")) {
            printf("usage: bench_simplify [--runs N] [--samples N] [--target N] [--color-weight W]\n"
                   "                      [--boundary-weight W] [--no-lock] [--hash] [--qem-only]\n"
                   "                      [--strategy greedy|passes|both] [scan.ply ...]\n"
                   "--hash prints a hash of the qem output; --qem-only runs only simplify.qem\n"
                   "(no measuring, no meshoptimizer) and prints its time and hash.\n");
            return 0;
        }
        else if (nf < 64)
            files[nf++] = argv[i];
    }
    char *owned[64];
    int no = 0;
    if (nf == 0) {
        char dir[1024];
        snprintf(dir, sizeof(dir), "%s/bodies", HK_BENCH_SHARED_DIR);
        DIR *d = opendir(dir);
        if (!d) {
            fprintf(stderr, "bench_simplify: no shared data at %s; pass scan files\n", dir);
            return 0;
        }
        struct dirent *e;
        while ((e = readdir(d)) && no < 64) {
            if (e->d_name[0] == '.')
                continue;
            size_t n = strlen(dir) + strlen(e->d_name) + 16;
            char *p = malloc(n);
            if (!p)
                break;
            snprintf(p, n, "%s/%s/scan.ply", dir, e->d_name);
            FILE *f = fopen(p, "rb");
            if (!f) {
                free(p);
                continue;
            }
            fclose(f);
            owned[no++] = p;
        }
        closedir(d);
        qsort(owned, (size_t)no, sizeof(char *), cmp_str);
        for (int i = 0; i < no; i++)
            files[nf++] = owned[i];
    }
    printf("Target %u triangles; time = best of %d; distances in mm against the original scan, "
           "two-sided, all vertices + %u area-weighted samples per side; colour RMS in /255.\n\n",
           target, runs, samples);
    printf("| body | method | faces | time s | RMS mm | Hausdorff mm | mean mm | colour RMS | "
           "non-manifold edges | duplicate faces | Euler / loops / components |\n");
    printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    int rc = 0;
    for (int i = 0; i < nf; i++)
        if (bench_file(files[i], runs, samples, target, &qo, strategies, print_hash, qem_only))
            rc = 1;
    for (int i = 0; i < no; i++)
        free(owned[i]);
    return rc;
}
