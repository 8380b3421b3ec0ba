/* bench_weights: every skin-weighting scheme hanimkit has, and Blender's bone heat as the
 * anchor, in one run, on the six shared bodies' clean.ply and on avg_male's scan through the
 * paper pipeline (50k triangles), with --scan also on avg_male's whole scan (cleaned). For
 * each: the weighting stage's time, fallback and unweighted vertices, and the
 * metrics.weights_reference scores against MakeHuman's artist weights.
 *
 *   bench_weights [--only BODY] [--no-blender] [--scan] [--out DIR]
 *
 * Our schemes run through the real host (one pipeline per scheme, times from the run report).
 * Blender (Debian `blender`, bench/weights/blender_heat.py) weights the same mesh with the same
 * joints; its weights are scored here with the same core as metrics.weights_reference
 * (hk_wref.h), against the reference carried onto that mesh the same way. */
#define _POSIX_C_SOURCE 200809L
#include "hk_io.h"
#include "hk_wref.h"
#include "hkp_json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define NJ HK_WREF_LOA1_JOINTS

static const char *const bodies[] = {"avg_female",          "avg_male",
                                     "heavy_male",          "tall_thin_female",
                                     "short_muscular_male", "armsdown_female_ascii"};
/* the last one is post-processing: weights.linear, then weights.smooth where rough, then
 * weights.limit (4 influences) */
#define NS 5
#define POST "weights.linear+smooth+limit"
static const char *const schemes[NS] = {"weights.rigid", "weights.linear", "weights.heat",
                                        "weights.geodesic", POST};

typedef struct row {
    char body[64], scheme[32];
    uint32_t vertices;
    double time_s, cpu_s, l1, agree, leak, leak_pct; /* cpu_s < 0: not reported */
    double fallback, unweighted; /* < 0: not reported */
} row;

static char *slurp_text(const char *path)
{
    uint8_t *d = NULL;
    size_t n = 0;
    hkp_diag dg;
    memset(&dg, 0, sizeof dg);
    if (hkp_io_slurp(path, &d, &n, &dg))
        return NULL;
    return (char *)d;
}

static int run(const char *cmd)
{
    int rc = system(cmd);
    if (rc)
        fprintf(stderr, "bench_weights: failed (%d): %s\n", rc, cmd);
    return rc;
}

/* The report names a metric "label.name". */
static const hkp_json_node *metric_node(const hkp_json_doc *d, const hkp_json_node *stage,
                                        const char *name)
{
    const char *label = hkp_json_string(d, hkp_json_get(d, stage, "label"));
    char key[160];
    snprintf(key, sizeof key, "%s.%s", label ? label : "", name);
    const hkp_json_node *m = hkp_json_get(d, hkp_json_get(d, stage, "metrics"), key);
    return hkp_json_get(d, m, "value");
}

static double metric(const hkp_json_doc *d, const hkp_json_node *stage, const char *name,
                     double dflt)
{
    const hkp_json_node *v = metric_node(d, stage, name);
    return v && v->type == HKP_JSON_NUMBER ? v->number : dflt;
}

static const hkp_json_node *stage_by_label(const hkp_json_doc *d, const char *label)
{
    const hkp_json_node *st = hkp_json_get(d, hkp_json_root(d), "stages");
    for (const hkp_json_node *s = hkp_json_first(d, st); s; s = hkp_json_next(d, s)) {
        const char *l = hkp_json_string(d, hkp_json_get(d, s, "label"));
        if (l && !strcmp(l, label))
            return s;
    }
    return NULL;
}

static void write_pipeline(const char *path, int paper, const char *scheme)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    fprintf(f, "hanimkit: 1\nname: bench-weights\ninputs:\n  mesh: {required: true}\n"
               "  landmarks: {required: true}\n");
    if (scheme)
        fprintf(f, "  clean: {required: true}\n  mhweights: {required: true}\n");
    fprintf(f,
            "outputs:\n  mesh: mesh.ply\n%sstages:\n"
            "  - id: read.ply\n    options: {path: \"${input.mesh}\"}\n"
            "  - id: read.lnd\n    options: {path: \"${input.landmarks}\"}\n"
            "  - id: orient.landmarks\n",
            scheme ? "  joints: joints.tsv\n" : "");
    /* the oriented clean.ply keeps its vertex order: no cleaning */
    if (scheme)
        fprintf(f, "  - id: clean.mesh\n");
    if (paper)
        fprintf(f, "  - id: simplify.qem\n    options: {target_faces: 50000}\n"
                   "  - id: holefill.liepa\n");
    if (scheme && !strcmp(scheme, POST))
        fprintf(f, "  - id: skeleton.landmarks\n  - id: segment.planes\n"
                   "  - id: weights.linear\n  - id: weights.smooth\n    options: {where: rough}\n"
                   "  - id: weights.limit\n"
                   "  - id: metrics.weights_reference\n"
                   "    options: {clean: \"${input.clean}\", weights: \"${input.mhweights}\"}\n"
                   "  - id: write.joints\n    options: {path: \"${output.joints}\"}\n");
    else if (scheme)
        fprintf(f,
                "  - id: skeleton.landmarks\n  - id: segment.planes\n  - id: %s\n"
                "  - id: metrics.weights_reference\n"
                "    options: {clean: \"${input.clean}\", weights: \"${input.mhweights}\"}\n"
                "  - id: write.joints\n    options: {path: \"${output.joints}\"}\n",
                scheme);
    fprintf(f, "  - id: write.ply\n    options: {path: \"${output.mesh}\", format: binary}\n");
    fclose(f);
}

/* Blender's weights (blender.tsv) as dense rows; returns the unweighted count or -1. */
static long read_blender(const char *path, uint32_t nv, double *W, double *time_s,
                         double *cpu_s)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    memset(W, 0, (size_t)nv * NJ * sizeof *W);
    char line[256];
    *time_s = NAN;
    *cpu_s = -1;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#') {
            if (!strncmp(line, "# time_s\t", 9))
                *time_s = atof(line + 9);
            else if (!strncmp(line, "# cpu_s\t", 8))
                *cpu_s = atof(line + 8);
            else if (!strncmp(line, "# vertices\t", 11) && (uint32_t)atol(line + 11) != nv) {
                fprintf(stderr, "%s: %s vertices, the mesh has %u\n", path, line + 11, nv);
                fclose(f);
                return -1;
            }
            continue;
        }
        char name[64];
        unsigned long v;
        double w;
        if (sscanf(line, "%lu\t%63s\t%lf", &v, name, &w) != 3 || v >= nv)
            continue;
        name[strcspn(name, "#")] = 0; /* "sacroiliac#1": another bone of sacroiliac */
        for (int j = 0; j < NJ; j++)
            if (!strcmp(name, hkp_wref_loa1_names[j]))
                W[v * NJ + (size_t)j] += w;
    }
    fclose(f);
    long unweighted = 0;
    for (uint32_t v = 0; v < nv; v++) {
        double s = 0;
        for (int j = 0; j < NJ; j++)
            s += W[(size_t)v * NJ + j];
        if (!(s > 0)) {
            unweighted++;
            continue;
        }
        for (int j = 0; j < NJ; j++)
            W[(size_t)v * NJ + j] /= s;
    }
    return unweighted;
}

static int load_json(const char *path, hkp_json_doc *d)
{
    char *t = slurp_text(path);
    char err[256];
    if (!t || hkp_json_parse(t, strlen(t), d, err, sizeof err)) {
        fprintf(stderr, "%s: %s\n", path, t ? err : "cannot read");
        free(t);
        return -1;
    }
    free(t);
    return 0;
}

/* The reference rows on mesh (H-Anim frame) from clean_h (clean.ply in the same frame). */
static double *reference_on(const hk_mesh *clean_h, const hk_mesh *mesh,
                            const hkp_json_doc *rig, const hkp_json_doc *mw, double *dmax)
{
    hkp_wref_bonemap map;
    char err[512];
    const char *nm[NJ];
    for (int j = 0; j < NJ; j++)
        nm[j] = hkp_wref_loa1_names[j];
    if (hkp_wref_map_bones(rig, nm, NJ, &map, err, sizeof err)) {
        fprintf(stderr, "rig: %s\n", err);
        return NULL;
    }
    uint32_t cv = clean_h->vertex_count, nv = mesh->vertex_count;
    double *Wb = malloc((size_t)HK_WREF_BASE_VERTICES * NJ * sizeof *Wb);
    double *Wc = malloc((size_t)cv * NJ * sizeof *Wc);
    double *R = malloc((size_t)nv * NJ * sizeof *R);
    double dmean;
    int ok = Wb && Wc && R && !hkp_wref_base_weights(mw, "weights", &map, NJ, Wb, err, sizeof err) &&
             !hkp_wref_subdivided(Wb, HK_WREF_BASE_VERTICES, NJ, cv, clean_h->triangles,
                                 clean_h->triangle_count, Wc, err, sizeof err) &&
             !hkp_wref_transfer(Wc, NJ, clean_h->positions, cv, clean_h->triangles,
                               clean_h->triangle_count, mesh->positions, nv, R, dmax,
                               &dmean, NULL);
    hkp_wref_bonemap_free(&map);
    free(Wb);
    free(Wc);
    if (!ok) {
        fprintf(stderr, "reference: %s\n", err);
        free(R);
        return NULL;
    }
    return R;
}

int main(int argc, char **argv)
{
    const char *only = NULL, *out = "bench-weights";
    /* paths are bounded: --out longer than 256 characters is refused below */
    int blender = 1, full_scan = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--only") && i + 1 < argc)
            only = argv[++i];
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--no-blender"))
            blender = 0;
        else if (!strcmp(argv[i], "--scan"))
            full_scan = 1;
        else {
            fprintf(stderr, "usage: %s [--only BODY] [--no-blender] [--scan] [--out DIR]\n",
                    argv[0]);
            return 2;
        }
    }
    const char *shared = HK_BENCH_SHARED_DIR "/data";
    char mw_path[512], rig_path[512], cmd[16384], path[2048];
    snprintf(mw_path, sizeof mw_path, "%s/makehuman/skin_weights.json.gz", shared);
    snprintf(rig_path, sizeof rig_path, "%s/makehuman/default_mhskel_joints.json", shared);
    struct stat sb;
    if (stat(mw_path, &sb)) {
        fprintf(stderr, "bench_weights: %s not found (the shared data)\n", mw_path);
        return 1;
    }
    if (blender && run("blender --version > /dev/null 2>&1")) {
        fprintf(stderr, "bench_weights: blender not found (apt-get install blender), or pass "
                        "--no-blender\n");
        return 1;
    }
    if (strlen(out) > 256) {
        fprintf(stderr, "bench_weights: --out: at most 256 characters\n");
        return 2;
    }
    mkdir(out, 0777);
    /* which schemes this build has */
    int have[NS] = {0};
    snprintf(cmd, sizeof cmd, "%s --plugin-path %s plugins > %s/plugins.txt", HK_BENCH_HOST,
             HK_BENCH_PLUGIN_DIR, out);
    if (run(cmd))
        return 1;
    snprintf(path, sizeof path, "%s/plugins.txt", out);
    char *plist = slurp_text(path);
    for (int s = 0; s < NS - 1; s++)
        have[s] = plist && strstr(plist, schemes[s]) != NULL;
    have[NS - 1] =
        have[1] && plist && strstr(plist, "weights.smooth") && strstr(plist, "weights.limit");
    free(plist);
    hkp_json_doc rig, mw;
    if (load_json(rig_path, &rig) || load_json(mw_path, &mw))
        return 1;
    char load0[128] = "", load1[128] = "";
    FILE *lf = fopen("/proc/loadavg", "r");
    if (lf) {
        if (!fgets(load0, sizeof load0, lf))
            load0[0] = 0;
        fclose(lf);
    }
    row rows[64];
    int nrows = 0;
    /* 0-5: the clean.ply of each body; 6: avg_male's scan through the paper pipeline's stages;
     * 7 (--scan): avg_male's whole scan after clean.mesh (about 208k vertices) */
    for (int c = 0; c < 8; c++) {
        int paper = c == 6, scan = c == 7;
        const char *body = c >= 6 ? "avg_male" : bodies[c];
        if ((only && strcmp(only, body)) || (scan && !full_scan))
            continue;
        char dir[512], bdir[512], label[64];
        snprintf(label, sizeof label, "%s%s", body,
                 paper ? " (paper, scan)" : scan ? " (scan)" : "");
        snprintf(bdir, sizeof bdir, "%s/bodies/%s", shared, body);
        snprintf(dir, sizeof dir, "%s/%s%s", out, body, paper ? "-paper" : scan ? "-scan" : "");
        mkdir(dir, 0777);
        char ins[4096];
        snprintf(ins, sizeof ins,
                 "-i mesh=%s/%s -i landmarks=%s/scan.lnd -i clean=%s/clean.ply -i mhweights=%s",
                 bdir, c >= 6 ? "scan.ply" : "clean.ply", bdir, bdir, mw_path);
        /* clean.ply in the frame orient.landmarks gives (it uses the landmarks alone) */
        snprintf(path, sizeof path, "%s/orient.yaml", dir);
        write_pipeline(path, 0, NULL);
        snprintf(cmd, sizeof cmd,
                 "%s -q --plugin-path %s run %s -i mesh=%s/clean.ply -i landmarks=%s/scan.lnd "
                 "-o %s/clean_h",
                 HK_BENCH_HOST, HK_BENCH_PLUGIN_DIR, path, bdir, bdir, dir);
        if (run(cmd))
            return 1;
        for (int s = 0; s < NS; s++) {
            if (!have[s])
                continue;
            snprintf(path, sizeof path, "%s/%s.yaml", dir, schemes[s]);
            write_pipeline(path, paper, schemes[s]);
            snprintf(cmd, sizeof cmd,
                     "%s -q --plugin-path %s run %s %s -o %s/%s --report %s/%s.json", HK_BENCH_HOST,
                     HK_BENCH_PLUGIN_DIR, path, ins, dir, schemes[s], dir, schemes[s]);
            if (run(cmd))
                return 1;
            snprintf(path, sizeof path, "%s/%s.json", dir, schemes[s]);
            hkp_json_doc rep;
            if (load_json(path, &rep))
                return 1;
            int post = !strcmp(schemes[s], POST);
            const hkp_json_node *ws = stage_by_label(&rep, post ? "weights.linear" : schemes[s]);
            const hkp_json_node *ms = stage_by_label(&rep, "metrics.weights_reference");
            row *r = &rows[nrows++];
            memset(r, 0, sizeof *r);
            snprintf(r->body, sizeof r->body, "%s", label);
            snprintf(r->scheme, sizeof r->scheme, "%s", schemes[s]);
            const hkp_json_node *t = hkp_json_get(&rep, ws, "wall_s");
            r->time_s = t ? t->number : NAN;
            r->cpu_s = post ? -1 : metric(&rep, ws, "cpu_s", -1);
            for (int k = 0; post && k < 2; k++) {
                const char *lb = k ? "weights.limit" : "weights.smooth";
                t = hkp_json_get(&rep, stage_by_label(&rep, lb), "wall_s");
                r->time_s += t ? t->number : NAN;
            }
            r->fallback = metric(&rep, ws, "fallback_vertices", -1);
            r->unweighted = metric(&rep, ws, "unweighted_vertices", -1);
            r->vertices = (uint32_t)metric(&rep, ms, "vertices", 0);
            r->l1 = metric(&rep, ms, "l1_mean", NAN);
            r->agree = metric(&rep, ms, "dominant_agreement_pct", NAN);
            r->leak = metric(&rep, ms, "leakage_mean", NAN);
            r->leak_pct = metric(&rep, ms, "leakage_vertices_pct", NAN);
            hkp_json_free(&rep);
            fprintf(stderr, "%s %s: %.3f s, L1 %.4f, agree %.2f %%\n", label, schemes[s], r->time_s,
                    r->l1, r->agree);
        }
        if (!blender)
            continue;
        /* Blender on the mesh and joints the first scheme's run wrote */
        int first = 0;
        while (first < NS && !have[first])
            first++;
        char mesh_path[1200], joints_path[1200], tsv[1200];
        snprintf(mesh_path, sizeof mesh_path, "%s/%s/mesh.ply", dir, schemes[first]);
        snprintf(joints_path, sizeof joints_path, "%s/%s/joints.tsv", dir, schemes[first]);
        snprintf(tsv, sizeof tsv, "%s/blender.tsv", dir);
        snprintf(cmd, sizeof cmd,
                 "blender -b --factory-startup --python %s/bench/weights/blender_heat.py -- %s %s "
                 "%s > %s/blender.log 2>&1",
                 HK_BENCH_SOURCE_DIR, mesh_path, joints_path, tsv, dir);
        if (run(cmd))
            return 1;
        hk_mesh *mesh, *clean_h;
        hkp_io_read_info mesh_info, clean_h_info;
        hkp_diag dg;
        memset(&dg, 0, sizeof dg);
        hkp_ply_read_opts po = {0, 0};
        char ch_path[1200];
        snprintf(ch_path, sizeof ch_path, "%s/clean_h/mesh.ply", dir);
        if (hkp_ply_read_file(mesh_path, &po, &hkp_mesh_malloc, &mesh, &mesh_info, &dg) ||
            hkp_ply_read_file(ch_path, &po, &hkp_mesh_malloc, &clean_h, &clean_h_info, &dg)) {
            fprintf(stderr, "%s\n", dg.err);
            return 1;
        }
        uint32_t nv = mesh->vertex_count;
        double *W = malloc((size_t)nv * NJ * sizeof *W), bt, bcpu, dmax;
        long unw = W ? read_blender(tsv, nv, W, &bt, &bcpu) : -1;
        double *R = unw >= 0 ? reference_on(clean_h, mesh, &rig, &mw, &dmax) : NULL;
        if (!R)
            return 1;
        uint8_t part[NJ];
        hkp_wref_parts(hkp_wref_loa1_names, hkp_wref_loa1_parents, NJ, part);
        hkp_wref_scores sc;
        hkp_wref_score(W, R, nv, NJ, part, &sc, NULL);
        row *r = &rows[nrows++];
        memset(r, 0, sizeof *r);
        snprintf(r->body, sizeof r->body, "%s", label);
        snprintf(r->scheme, sizeof r->scheme, "Blender 3.4 bone heat");
        r->time_s = bt;
        r->cpu_s = bcpu;
        r->vertices = nv;
        r->fallback = -1;
        r->unweighted = (double)unw;
        r->l1 = sc.l1_mean;
        r->agree = 100 * sc.dominant_agree;
        r->leak = sc.leakage_mean;
        r->leak_pct = 100 * sc.leakage_share;
        fprintf(stderr,
                "%s blender: %.3f s, %ld unweighted, L1 %.4f, agree %.2f %% (carried "
                "%.2g m at most)\n",
                label, bt, unw, r->l1, r->agree, dmax);
        free(W);
        free(R);
        free(mesh);
        free(clean_h);
    }
    lf = fopen("/proc/loadavg", "r");
    if (lf) {
        if (!fgets(load1, sizeof load1, lf))
            load1[0] = 0;
        fclose(lf);
    }
    load0[strcspn(load0, "\n")] = 0;
    load1[strcspn(load1, "\n")] = 0;
    printf("load average at start: %s; at the end: %s\n\n", load0, load1);
    printf("| body | vertices | scheme | time s | CPU s | fallback | unweighted | L1 / vertex | "
           "dominant agrees | leakage mean | vertices leaking > 0.1 |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < nrows; i++) {
        char fb[32], uw[32], cpu[32];
        if (rows[i].cpu_s < 0)
            snprintf(cpu, sizeof cpu, "-");
        else
            snprintf(cpu, sizeof cpu, "%.3f", rows[i].cpu_s);
        if (rows[i].fallback < 0)
            snprintf(fb, sizeof fb, "-");
        else
            snprintf(fb, sizeof fb, "%.0f", rows[i].fallback);
        if (rows[i].unweighted < 0)
            snprintf(uw, sizeof uw, "0");
        else
            snprintf(uw, sizeof uw, "%.0f", rows[i].unweighted);
        printf("| %s | %u | %s | %.3f | %s | %s | %s | %.4f | %.2f %% | %.4f | %.2f %% |\n",
               rows[i].body, rows[i].vertices, rows[i].scheme, rows[i].time_s, cpu, fb, uw,
               rows[i].l1, rows[i].agree, rows[i].leak, rows[i].leak_pct);
    }
    hkp_json_free(&rig);
    hkp_json_free(&mw);
    return 0;
}
