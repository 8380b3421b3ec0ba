/* hanimkit info: counts and bounds of one file, read by the reader stage for its extension. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hk_cli.h"

static const char *const usage_info =
    "usage: hanimkit info FILE [--plugin-path DIRS]\n"
    "\n"
    "Reads FILE with the reader stage for its extension and prints counts and bounds.\n";


static void print_bounds(const double *pts, size_t stride, size_t n, const uint32_t *flags,
                         uint32_t need)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    size_t used = 0;
    for (size_t i = 0; i < n; i++) {
        if (flags && !(flags[i * (stride / sizeof(uint32_t))] & need))
            continue;
        const double *p = (const double *)((const char *)pts + i * stride);
        for (int k = 0; k < 3; k++) {
            lo[k] = p[k] < lo[k] ? p[k] : lo[k];
            hi[k] = p[k] > hi[k] ? p[k] : hi[k];
        }
        used++;
    }
    if (!used)
        return;
    printf("  bounds: min (%.6g %.6g %.6g) max (%.6g %.6g %.6g) size (%.6g %.6g %.6g)\n", lo[0],
           lo[1], lo[2], hi[0], hi[1], hi[2], hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

static void info_inspect(const hk_body *b, const hk_kv *meta, size_t nmeta, void *user)
{
    (void)user;
    if (b->mesh) {
        const hk_mesh *m = b->mesh;
        printf("mesh: %u vertices, %u triangles%s%s\n", m->vertex_count, m->triangle_count,
               m->colors ? ", colours" : "", m->normals ? ", normals" : "");
        print_bounds(m->positions, 3 * sizeof(double), m->vertex_count, NULL, 0);
    }
    if (b->landmarks) {
        const hk_landmarks *l = b->landmarks;
        uint32_t present = 0, unmatched = 0, dup = 0;
        for (uint32_t i = 0; i < l->count; i++) {
            present += (l->items[i].flags & HK_LANDMARK_PRESENT) != 0;
            unmatched += (l->items[i].flags & HK_LANDMARK_UNMATCHED) != 0;
            dup += (l->items[i].flags & HK_LANDMARK_DUPLICATE) != 0;
        }
        printf("landmarks: %u (%u present, %u absent, %u unmatched, %u duplicate)\n", l->count,
               present, l->count - present, unmatched, dup);
        /* Bounds over present landmarks only: points sit inside hk_landmark records. */
        double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (uint32_t i = 0; i < l->count; i++) {
            if (!(l->items[i].flags & HK_LANDMARK_PRESENT))
                continue;
            for (int k = 0; k < 3; k++) {
                double v = l->items[i].point[k];
                lo[k] = v < lo[k] ? v : lo[k];
                hi[k] = v > hi[k] ? v : hi[k];
            }
        }
        if (present)
            printf("  bounds: min (%.6g %.6g %.6g) max (%.6g %.6g %.6g)\n", lo[0], lo[1], lo[2],
                   hi[0], hi[1], hi[2]);
    }
    if (b->skeleton)
        printf("skeleton: %u joints, loa %u\n", b->skeleton->joint_count, b->skeleton->loa);
    if (b->weights) {
        const hk_weights *w = b->weights;
        uint32_t *per = calloc(w->vertex_count ? w->vertex_count : 1, sizeof *per), most = 0;
        for (uint32_t k = 0; per && k < w->entry_count; k++)
            if (++per[w->vertex_index[k]] > most)
                most = per[w->vertex_index[k]];
        free(per);
        printf("weights: %u joints, %u entries (%.2f per vertex, at most %u)\n", w->joint_count,
               w->entry_count, w->vertex_count ? (double)w->entry_count / w->vertex_count : 0.0,
               most);
    }
    if (b->motion) {
        const hk_motion *m = b->motion;
        printf("motion: %u joints, %u channels, %u frames, frame time %.6g s (%.6g Hz), %.3f s\n",
               m->joint_count, m->channel_count, m->frame_count, m->frame_time,
               1.0 / m->frame_time, m->frame_time * m->frame_count);
    }
    for (size_t i = 0; i < nmeta; i++)
        printf("meta: %s = %s\n", meta[i].key, meta[i].value);
}

int hk_cmd_info(hk_cli *c, int argc, char **argv)
{
    hk_cli_verb verb = {usage_info, "", NULL, HK_CLI_ALL, NULL, NULL,
                        1, 1, "expected one FILE", "expected one FILE", 0};
    int rc = hk_cli_parse(c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        return rc;
    const char *file = argv[optind];
    hk_registry reg;
    hk_cli_discover(c, &reg);
    const hk_stage_ref *reader = hk_registry_find_reader(&reg, file, 0);
    rc = 0;
    if (!reader) {
        hk_diag(HK_LOG_ERROR, "%s: no reader stage handles this file's extension "
                              "(`hanimkit plugins` lists the readers)",
                file);
        hk_registry_free(&reg);
        return HK_EXIT_BAD;
    }
    /* The reader with path = FILE, then the mesh summary stage when there is one. */
    hk_pl_option opt_path = {"path", (char *)file, 0, 0};
    hk_pl_stage st[2] = {{(char *)reader->stage->id, (char *)reader->stage->id, NULL, NULL,
                          &opt_path, 1, 0, 0},
                         {"metrics.mesh_info", "mesh", NULL, NULL, NULL, 0, 0, 0}};
    const hk_stage_ref *summary = hk_registry_find(&reg, "metrics.mesh_info");
    hk_pipeline pl = {0};
    pl.path = "(info)";
    pl.dir = ".";
    pl.name = "info";
    pl.stages = st;
    pl.stage_count = summary && (reader->stage->provides & HK_SLOT_MESH) ? 2 : 1;
    hk_plan plan;
    char *err = NULL;
    hk_plan_request req = {NULL, 0, NULL, 0, ".", 1};
    if (hk_plan_build(&plan, &pl, &reg, &req, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        rc = HK_EXIT_BAD;
    } else {
        printf("file: %s\nreader: %s\n", file, reader->stage->id);
        hk_run_options ro = {0, info_inspect, NULL, 0};
        hk_run_result res;
        if (hk_run_plan(&plan, &ro, &res) != 0) {
            hk_diag(HK_LOG_ERROR, "%s", res.error);
            rc = HK_EXIT_BAD;
        } else if (plan.stage_count > 1) {
            const hk_stage_result *sr = &res.stages[1];
            hk_cli_print_metrics(sr);
        }
        hk_run_result_free(&res);
    }
    hk_plan_free(&plan);
    hk_registry_free(&reg);
    return rc;
}
