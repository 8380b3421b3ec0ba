/* bench_simplify: for each shared body, simplify to 50k triangles with simplify.qem's core and
 * with meshoptimizer's meshopt_simplify in the same run, and compare time (best of 3) and
 * quality against the input (two-sided distances and colour, hk_measure) plus non-manifold
 * edges and duplicate faces. Prints a Markdown table.
 *
 * usage: bench_simplify [--runs N] [--samples N] [--target N] [--color-weight W]
 *                       [--boundary-weight W] [--no-lock] [--hash] [--qem-only]
 *                       [--strategy greedy|passes|both] [--input scan|smooth|both]
 *                       [--face-weight sqrt_area|area|uniform]
 *                       [--write-smooth DIR] [scan.ply ...]
 * Without files it uses every bodies/<name>/scan.ply of the shared data.
 *
 * --input picks what is simplified (default scan):
 *   scan    the scan itself (~415k triangles, N(0, 0.7 mm) position and sigma-3 colour noise,
 *           so its distances mostly measure the noise);
 *   smooth  a noise-free, closed, coloured body of ~428k triangles: the body's clean.ply (the
 *           ground truth beside the scan) after one Loop subdivision step (hkp_loop_subdivide),
 *           coloured from the scan by a bilateral average of the scan vertex colours around the
 *           nearest scan vertex (see smooth_colors), i.e. the "300k -> 50k on a
 *           body-shaped mesh" case;
 *   both    scan rows, then smooth rows, per body.
 * --write-smooth DIR also writes each smooth input to DIR/<body>_smooth.ply (binary, the
 * body's units) for other tools.
 * Measuring uses every vertex plus --samples area-weighted samples per side, so where vertex
 * density is uneven (the smooth input's face, hands and feet are denser) the RMS leans towards
 * the dense parts unless --samples is well above the vertex count (214k for smooth): docs use
 * --samples 2000000 for the smooth rows. Hausdorff is a maximum over those points, so it can
 * only grow with more samples. */
#include "hk_clock.h"
#include "hk_io.h"
#include "hk_measure.h"
#include "hk_mesh_topo.h"
#include "hk_simplify.h"
#include "hk_spatial.h"
#include "hk_subdivide.h"

#include <meshoptimizer.h>

#include <dirent.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>


static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

typedef struct row {
    const char *method;
    uint32_t faces;
    double time;
    hkp_measure_result m;
    uint32_t nm_edges, dup_faces;
    long long euler;
    uint32_t loops, comps;
} row;

static void topo_of(const hk_mesh *m, row *r)
{
    hkp_mesh_topo t;
    hkp_topo_summary s;
    r->euler = 0;
    r->loops = r->comps = 0;
    if (hkp_topo_build(&t, m->vertex_count, m->triangles, m->triangle_count, NULL))
        return;
    if (!hkp_topo_summarize(&t, &s)) {
        r->euler = (long long)s.euler;
        r->loops = s.boundary_loops;
        r->comps = s.components_by_edge;
    }
    hkp_topo_free(&t);
}

static void print_row(const char *body, const char *input, const row *r)
{
    printf("| %s | %s | %s | %u | %.3f | %.4f | %.3f | %.4f | %.2f | %u | %u | %lld / %u / %u |\n",
           body, input, r->method, r->faces, r->time, r->m.rms, r->m.hausdorff, r->m.mean,
           r->m.color_rms, r->nm_edges, r->dup_faces, r->euler, r->loops, r->comps);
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

/* A simplification result in the benchmark's own buffers (room for the input's counts). */
typedef struct bench_result {
    hk_mesh m;
    uint32_t *source_vertex;
    hkp_simplify_stats st;
} bench_result;

static int result_alloc(bench_result *r, const hk_mesh *in)
{
    memset(r, 0, sizeof(*r));
    size_t nv = in->vertex_count ? in->vertex_count : 1;
    size_t nt = in->triangle_count ? in->triangle_count : 1;
    int col = (in->flags & HK_MESH_COLORS) && in->colors;
    r->m = (hk_mesh){sizeof(hk_mesh), col ? HK_MESH_COLORS : 0, in->vertex_count,
                     in->triangle_count, malloc(nv * 3 * sizeof(double)), NULL,
                     col ? malloc(nv * 3) : NULL, malloc(nt * 3 * sizeof(uint32_t))};
    r->source_vertex = malloc(nv * sizeof(uint32_t));
    return r->m.positions && r->m.triangles && r->source_vertex && (!col || r->m.colors) ? 0 : -1;
}

static void result_free(bench_result *r)
{
    free(r->m.positions);
    free(r->m.colors);
    free(r->m.triangles);
    free(r->source_vertex);
    memset(r, 0, sizeof(*r));
}

static uint64_t result_hash(const bench_result *br)
{
    const hk_mesh *r = &br->m;
    uint64_t h = 14695981039346656037ull;
    h = fnv(h, r->positions, 3 * (size_t)r->vertex_count * sizeof(double));
    if (r->colors)
        h = fnv(h, r->colors, 3 * (size_t)r->vertex_count);
    h = fnv(h, r->triangles, 3 * (size_t)r->triangle_count * sizeof(uint32_t));
    h = fnv(h, br->source_vertex, (size_t)r->vertex_count * sizeof(uint32_t));
    return h;
}

typedef struct bench_opts {
    int runs, strategies, print_hash, qem_only, inputs; /* inputs: bit 0 scan, bit 1 smooth */
    uint32_t samples, target;
    hkp_qem_opts qo;
    const char *write_dir;
} bench_opts;

/* Simplifies in with every requested method and prints one row each (after the input's row). */
static int bench_mesh(const char *body, const char *input, const hk_mesh *in, double scale,
                      const bench_opts *o)
{
    hkp_measure_opts mo = {o->samples, 12345u, scale, NULL};
    uint32_t target = o->target;
    int runs = o->runs, qem_only = o->qem_only;
    row in_row;
    memset(&in_row, 0, sizeof(in_row));
    in_row.method = "input";
    in_row.faces = in->triangle_count;
    hkp_measure_defects(in, &in_row.nm_edges, &in_row.dup_faces);
    topo_of(in, &in_row);
    memset(&in_row.m, 0, sizeof(in_row.m));
    print_row(body, input, &in_row);

    /* simplify.qem, once per requested strategy */
    for (int st = 0; st < 2; st++) {
        if (!(o->strategies & (1 << st)))
            continue;
        hkp_qem_opts qo = o->qo;
        qo.target_faces = target;
        qo.strategy = st == 0 ? HK_QEM_GREEDY : HK_QEM_PASSES;
        const char *sname = st == 0 ? "greedy" : "passes";
        bench_result res = {0};
        row q;
        memset(&q, 0, sizeof(q));
        q.method = st == 0 ? "simplify.qem greedy" : "simplify.qem passes";
        q.time = INFINITY;
        hkp_diag err = {{0}, NULL, NULL};
        for (int r = 0; r < runs; r++) {
            result_free(&res);
            if (result_alloc(&res, in)) {
                fprintf(stderr, "bench_simplify: out of memory\n");
                result_free(&res);
                return -1;
            }
            double t0 = hkp_now();
            if (hkp_qem_simplify(in, &qo, &res.m, res.source_vertex, &res.st, &err)) {
                fprintf(stderr, "bench_simplify: %s (%s): %s\n", body, input, err.err);
                result_free(&res);
                return -1;
            }
            double dt = hkp_now() - t0;
            q.time = dt < q.time ? dt : q.time;
        }
        if (qem_only)
            printf("%s %s qem %s time %.3f s (best of %d)\n", body, input, sname, q.time, runs);
        if (o->print_hash)
            printf("%s %s qem %s output hash %016llx (%u vertices, %u triangles, %u collapses)\n",
                   body, input, sname, (unsigned long long)result_hash(&res), res.m.vertex_count,
                   res.m.triangle_count, res.st.collapses);
        if (!qem_only) {
            const hk_mesh qm = res.m;
            q.faces = res.m.triangle_count;
            hkp_measure_meshes(in, &qm, &mo, &q.m);
            hkp_measure_defects(&qm, &q.nm_edges, &q.dup_faces);
            topo_of(&qm, &q);
            print_row(body, input, &q);
        }
        result_free(&res);
    }
    if (qem_only)
        return 0;

    /* meshoptimizer on the same triangles (float positions, as it requires). */
    size_t nv = in->vertex_count, ni = 3 * (size_t)in->triangle_count;
    float *fp = malloc(nv * 3 * sizeof(float));
    unsigned int *dst = malloc(ni * sizeof(unsigned int));
    if (!fp || !dst) {
        free(fp);
        free(dst);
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
        double t0 = hkp_now();
        nout = meshopt_simplify(dst, in->triangles, ni, fp, nv, 3 * sizeof(float),
                                3 * (size_t)target, FLT_MAX, 0, NULL);
        double dt = hkp_now() - t0;
        mr.time = dt < mr.time ? dt : mr.time;
    }
    hk_mesh mm = {sizeof(hk_mesh), in->flags & HK_MESH_COLORS, in->vertex_count,
                  (uint32_t)(nout / 3), in->positions, NULL, in->colors, dst};
    mr.faces = mm.triangle_count;
    hkp_measure_meshes(in, &mm, &mo, &mr.m);
    hkp_measure_defects(&mm, &mr.nm_edges, &mr.dup_faces);
    topo_of(&mm, &mr);
    print_row(body, input, &mr);
    free(fp);
    free(dst);
    return 0;
}

/* Colour of every point of pts from the scan: a bilateral average of the scan vertex colours
 * within SMOOTH_RADIUS of the scan vertex nearest to the point (so points over a scan hole take
 * the colour of the hole's nearest border). The spatial Gaussian (sigma 4 mm, about one scan
 * vertex spacing) averages ~20 vertices in effect, which takes the sigma-3 per-vertex noise down
 * to ~0.7 levels; the range Gaussian (sigma 15 levels of RGB distance; two noisy samples of one
 * colour differ by ~7) keeps that averaging but gives a sticker, clothes or hair edge (tens to
 * hundreds of levels) almost no weight, so those boundaries stay as sharp as the scan's vertex
 * spacing. What remains is a smooth signal (skin tone variation, shading) plus the real sharp
 * boundaries, which is what a simplifier has to keep (avg_male: median colour step along an edge
 * 3 levels on the scan, 0 on the smooth input; the RMS step, which the boundaries carry, 8.7 and
 * 8.2). mm_to_mesh converts mm to the mesh's units. */
#define SMOOTH_SIGMA_MM 4.0
#define SMOOTH_RADIUS_MM 10.0
#define SMOOTH_SIGMA_RGB 15.0
static int smooth_colors(const hk_mesh *scan, double mm_to_mesh, const double *pts, uint32_t n,
                         uint8_t *rgb)
{
    hkp_point_index *ix = hkp_point_index_build(scan->positions, scan->vertex_count);
    uint32_t cap = 1024;
    uint32_t *nb = malloc(cap * sizeof(uint32_t));
    if (!ix || !nb) {
        hkp_point_index_free(ix);
        free(nb);
        return -1;
    }
    double rad = SMOOTH_RADIUS_MM * mm_to_mesh, sig = SMOOTH_SIGMA_MM * mm_to_mesh;
    for (uint32_t i = 0; i < n; i++) {
        uint32_t c = hkp_point_index_nearest(ix, pts + 3 * (size_t)i, INFINITY, NULL);
        const double *pc = scan->positions + 3 * (size_t)c;
        const uint8_t *cc = scan->colors + 3 * (size_t)c;
        uint32_t k = hkp_point_index_radius(ix, pc, rad, nb, cap);
        if (k > cap) {
            uint32_t *nn = realloc(nb, k * sizeof(uint32_t));
            if (!nn) {
                hkp_point_index_free(ix);
                free(nb);
                return -1;
            }
            nb = nn;
            cap = k;
            k = hkp_point_index_radius(ix, pc, rad, nb, cap);
        }
        double acc[3] = {0, 0, 0}, wsum = 0;
        for (uint32_t j = 0; j < k; j++) {
            const double *pj = scan->positions + 3 * (size_t)nb[j];
            const uint8_t *cj = scan->colors + 3 * (size_t)nb[j];
            double d2 = 0, e2 = 0;
            for (int a = 0; a < 3; a++) {
                d2 += (pj[a] - pc[a]) * (pj[a] - pc[a]);
                e2 += ((double)cj[a] - cc[a]) * ((double)cj[a] - cc[a]);
            }
            double w = exp(-0.5 * d2 / (sig * sig) -
                           0.5 * e2 / (SMOOTH_SIGMA_RGB * SMOOTH_SIGMA_RGB));
            for (int a = 0; a < 3; a++)
                acc[a] += w * cj[a];
            wsum += w;
        }
        for (int a = 0; a < 3; a++) {
            double v = wsum > 0 ? acc[a] / wsum : cc[a];
            rgb[3 * (size_t)i + a] = (uint8_t)lround(v < 0 ? 0 : v > 255 ? 255 : v);
        }
    }
    hkp_point_index_free(ix);
    free(nb);
    return 0;
}

/* The smooth input of the body whose scan is scan_path: clean.ply beside it, once Loop
 * subdivided, coloured from the scan. Returns 0, 1 when there is no clean.ply, -1 on error. */
/* outputs of the cores: one malloc'd block each, released with free() */
static const hkp_mesh_alloc sd_alloc = {hkp_mesh_new_malloc, NULL, hkp_mesh_release_malloc};

static int make_smooth(const char *scan_path, const hk_mesh *scan, double scale,
                       hk_mesh **sd_out, uint8_t **rgb)
{
    char path[1024];
    const char *e = strrchr(scan_path, '/');
    int dl = e ? (int)(e - scan_path) : 1;
    snprintf(path, sizeof(path), "%.*s/clean.ply", dl, e ? scan_path : ".");
    FILE *f = fopen(path, "rb");
    if (!f)
        return 1;
    fclose(f);
    hkp_diag diag = {{0}, NULL, NULL};
    hk_mesh *clean;
    hkp_io_read_info clean_info;
    hkp_ply_read_opts ro = {0, 0};
    if (hkp_ply_read_file(path, &ro, &hkp_mesh_malloc, &clean, &clean_info, &diag)) {
        fprintf(stderr, "bench_simplify: %s\n", diag.err);
        return -1;
    }
    int rc = hkp_loop_subdivide(clean->positions, clean->vertex_count, clean->triangles,
                               clean->triangle_count, &sd_alloc, sd_out);
    free(clean);
    if (rc) {
        fprintf(stderr, "bench_simplify: %s: Loop subdivision failed (%d)\n", path, rc);
        return -1;
    }
    hk_mesh *sd = *sd_out;
    *rgb = malloc(3 * (size_t)sd->vertex_count + 1);
    if (!*rgb || !scan->colors ||
        smooth_colors(scan, 1.0 / scale, sd->positions, sd->vertex_count, *rgb)) {
        fprintf(stderr, "bench_simplify: %s: no colours for the smooth input\n", path);
        free(*rgb);
        *rgb = NULL;
        free(sd);
        *sd_out = NULL;
        return -1;
    }
    return 0;
}

static int bench_file(const char *path, const bench_opts *o)
{
    hkp_diag diag = {{0}, NULL, NULL};
    hk_mesh *io;
    hkp_io_read_info io_info;
    hkp_ply_read_opts ro = {0, 1};
    if (hkp_ply_read_file(path, &ro, &hkp_mesh_malloc, &io, &io_info, &diag)) {
        fprintf(stderr, "bench_simplify: %s\n", diag.err);
        return -1;
    }
    const hk_mesh *in = io;
    /* Figures in mm: the scans are in metres except the ones that say mm. */
    double scale = strcmp(io_info.units, "mm") == 0 ? 1.0 : 1000.0;
    if (!io_info.units[0] && strstr(path, "ascii"))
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
    int rc = 0;
    if (o->inputs & 1)
        rc = bench_mesh(body, "scan", in, scale, o);
    if (!rc && (o->inputs & 2)) {
        hk_mesh *sd = NULL;
        uint8_t *rgb = NULL;
        int mk = make_smooth(path, in, scale, &sd, &rgb);
        if (mk == 1)
            fprintf(stderr, "bench_simplify: %s: no clean.ply beside it, no smooth input\n", path);
        else if (mk)
            rc = -1;
        else {
            hk_mesh sm = {sizeof(hk_mesh), HK_MESH_COLORS, sd->vertex_count, sd->triangle_count,
                          sd->positions, NULL, rgb, sd->triangles};
            if (o->write_dir) {
                char out[1024];
                snprintf(out, sizeof(out), "%s/%s_smooth.ply", o->write_dir, body);
                hkp_ply_write_opts wo = {0, 0, 1, 0, scale == 1.0 ? "mm" : "m"};
                if (hkp_ply_write_file(out, &sm, &wo, &diag))
                    fprintf(stderr, "bench_simplify: %s\n", diag.err);
            }
            rc = bench_mesh(body, "smooth", &sm, scale, o);
            free(sd);
            free(rgb);
        }
    }
    free(io);
    return rc;
}

int main(int argc, char **argv)
{
    bench_opts o;
    memset(&o, 0, sizeof(o));
    o.runs = 3;
    o.strategies = 1;
    o.inputs = 1;
    o.samples = 200000;
    o.target = 50000;
    hkp_qem_opts_default(&o.qo);
    char *files[64];
    int nf = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--runs") && i + 1 < argc)
            o.runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--samples") && i + 1 < argc)
            o.samples = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--target") && i + 1 < argc)
            o.target = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--color-weight") && i + 1 < argc)
            o.qo.color_weight = atof(argv[++i]);
        else if (!strcmp(argv[i], "--boundary-weight") && i + 1 < argc)
            o.qo.boundary_weight = atof(argv[++i]);
        else if (!strcmp(argv[i], "--strategy") && i + 1 < argc) {
            const char *v = argv[++i];
            if (!strcmp(v, "greedy"))
                o.strategies = 1;
            else if (!strcmp(v, "passes"))
                o.strategies = 2;
            else if (!strcmp(v, "both"))
                o.strategies = 3;
            else {
                fprintf(stderr, "bench_simplify: --strategy %s: expected greedy, passes or both\n", v);
                return 2;
            }
        }
        else if (!strcmp(argv[i], "--input") && i + 1 < argc) {
            const char *v = argv[++i];
            if (!strcmp(v, "scan"))
                o.inputs = 1;
            else if (!strcmp(v, "smooth"))
                o.inputs = 2;
            else if (!strcmp(v, "both"))
                o.inputs = 3;
            else {
                fprintf(stderr, "bench_simplify: --input %s: expected scan, smooth or both\n", v);
                return 2;
            }
        }
        else if (!strcmp(argv[i], "--face-weight") && i + 1 < argc) {
            const char *v = argv[++i];
            if (!strcmp(v, "sqrt_area"))
                o.qo.face_weight = HK_QEM_WEIGHT_SQRT_AREA;
            else if (!strcmp(v, "area"))
                o.qo.face_weight = HK_QEM_WEIGHT_AREA;
            else if (!strcmp(v, "uniform"))
                o.qo.face_weight = HK_QEM_WEIGHT_UNIFORM;
            else {
                fprintf(stderr, "bench_simplify: --face-weight %s: expected sqrt_area, area or "
                                "uniform\n", v);
                return 2;
            }
        }
        else if (!strcmp(argv[i], "--write-smooth") && i + 1 < argc)
            o.write_dir = argv[++i];
        else if (!strcmp(argv[i], "--no-lock"))
            o.qo.lock_boundary = 0;
        else if (!strcmp(argv[i], "--hash"))
            o.print_hash = 1;
        else if (!strcmp(argv[i], "--qem-only"))
            o.qem_only = o.print_hash = 1;
        else if (!strcmp(argv[i], "--help")) {
            printf("usage: bench_simplify [--runs N] [--samples N] [--target N] [--color-weight W]\n"
                   "                      [--boundary-weight W] [--no-lock] [--hash] [--qem-only]\n"
                   "                      [--strategy greedy|passes|both]\n"
                   "                      [--input scan|smooth|both]\n"
                   "                      [--face-weight sqrt_area|area|uniform]\n"
                   "                      [--write-smooth DIR] [scan.ply ...]\n"
                   "--hash prints a hash of the qem output; --qem-only runs only simplify.qem\n"
                   "(no measuring, no meshoptimizer) and prints its time and hash.\n"
                   "--input smooth simplifies the body's clean.ply after one Loop subdivision\n"
                   "step, coloured from the scan (noise-free); both: scan and smooth rows.\n"
                   "--write-smooth DIR writes each smooth input to DIR/<body>_smooth.ply.\n");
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
    printf("Target %u triangles; time = best of %d; distances in mm against the input (scan: the "
           "original scan; smooth: clean.ply Loop-subdivided once, coloured from the scan), "
           "two-sided, all vertices + %u area-weighted samples per side; colour RMS in /255.\n\n",
           o.target, o.runs, o.samples);
    printf("| body | input | method | faces | time s | RMS mm | Hausdorff mm | mean mm "
           "| colour RMS | non-manifold edges | duplicate faces | Euler / loops / components |\n");
    printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    int rc = 0;
    for (int i = 0; i < nf; i++)
        if (bench_file(files[i], &o))
            rc = 1;
    for (int i = 0; i < no; i++)
        free(owned[i]);
    return rc;
}
