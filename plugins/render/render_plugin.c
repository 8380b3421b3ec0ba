/* hanimkit-render: render.preview, a three-view PNG of the body (see README.md). */
#include "hk_render.h"

#include "hk_geom.h"
#include "hk_lmaxes.h"
#include "hk_measure.h"
#include "hk_normals.h"
#include "hk_spatial.h"
#include "hk_wstats.h"

#include <hanimkit/hanimkit_plugin.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Segment colours: distinct hues in an order that keeps neighbouring segment ids apart. */
static const uint8_t segment_palette[][3] = {
    {230, 159, 0},   {86, 180, 233},  {0, 158, 115},   {240, 228, 66},  {0, 114, 178},
    {213, 94, 0},    {204, 121, 167}, {120, 94, 240},  {160, 200, 70},  {250, 130, 130},
    {100, 100, 100}, {60, 200, 200},  {190, 150, 100}, {255, 190, 220}, {150, 40, 90},
    {40, 120, 60},   {250, 200, 130}, {120, 160, 255}, {200, 60, 40},   {180, 180, 40},
    {90, 50, 160},   {130, 220, 170}, {230, 90, 200},  {70, 70, 150},   {200, 200, 200},
};

/* Weight heat map, Blender's weight-paint ramp: 0 blue, cyan, green, yellow, 1 red. */
static void heat(float w, uint8_t rgb[3])
{
    static const float stops[5][3] = {
        {0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}};
    float t = w < 0 ? 0 : w > 1 ? 4 : 4 * w;
    int i = (int)t;
    if (i > 3)
        i = 3;
    float f = t - (float)i;
    for (int k = 0; k < 3; k++)
        rgb[k] = (uint8_t)(stops[i][k] + f * (stops[i + 1][k] - stops[i][k]) + 0.5f);
}

static int joint_index(const hk_skeleton *s, const char *name)
{
    for (uint32_t j = 0; j < s->joint_count; j++)
        if (strcmp(s->joints[j].name, name) == 0)
            return (int)j;
    return -1;
}

/* The colour option into per-vertex colours; returns HK_OK or fails with the reason. */
static hk_status vertex_colours(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                                const char *mode, uint8_t *out)
{
    const hk_mesh *m = body->mesh;
    size_t nv = m->vertex_count;
    if (strcmp(mode, "scan") == 0) {
        if (m->colors && (m->flags & HK_MESH_COLORS)) {
            memcpy(out, m->colors, 3 * nv);
        } else {
            host->log(ctx, HK_LOG_INFO, "the mesh has no colours: drawn in grey");
            memset(out, 200, 3 * nv);
        }
        return HK_OK;
    }
    if (strcmp(mode, "segments") == 0) {
        const hk_segmentation *sg = body->segmentation;
        if (!sg)
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "colour 'segments' needs a segmentation; run "
                    "segment.planes or segment.nearest before this stage");
        uint32_t np = HK_COUNTOF(segment_palette);
        for (size_t v = 0; v < nv; v++)
            memcpy(out + 3 * v, segment_palette[sg->vertex_segment[v] % np], 3);
        return HK_OK;
    }
    if (strncmp(mode, "weights:", 8) == 0) {
        const char *jn = mode + 8;
        const hk_weights *w = body->weights;
        if (!w || !body->skeleton)
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "colour '%s' needs skin weights; run weights.linear or "
                    "weights.rigid before this stage",
                    mode);
        int j = joint_index(body->skeleton, jn);
        if (j < 0) {
            char names[1024] = "";
            size_t len = 0;
            for (uint32_t k = 0; k < body->skeleton->joint_count && len + 70 < sizeof names;
                 k++)
                len += (size_t)snprintf(names + len, sizeof names - len, "%s%s", k ? ", " : "",
                                        body->skeleton->joints[k].name);
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "option colour: the skeleton has no joint '%s'; expected "
                    "weights:JOINT with one of: %s",
                    jn, names);
        }
        for (size_t v = 0; v < nv; v++)
            heat(0.0f, out + 3 * v);
        for (uint32_t k = w->joint_offset[j]; k < w->joint_offset[j + 1]; k++)
            heat(w->weight[k], out + 3 * (size_t)w->vertex_index[k]);
        return HK_OK;
    }
    if (strcmp(mode, "fallback") == 0) {
        /* the weighting stage's record of the vertices it gave fallback weights */
        const char *fb = host->meta_get(ctx, HKP_WFALLBACK_KEY);
        if (!body->weights || !fb)
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "colour 'fallback' needs skin weights from a stage that records its "
                    "fallback vertices (weights.heat, weights.geodesic, weights.linear, "
                    "weights.rigid) before this stage");
        uint8_t *mask = malloc(nv ? nv : 1);
        if (!mask)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %zu vertices", nv);
        long n = hkp_wfallback_decode(fb, m->vertex_count, mask);
        if (n < 0) {
            free(mask);
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "colour 'fallback': the metadata %s was written for another mesh (the "
                    "mesh changed after the weights)",
                    HKP_WFALLBACK_KEY);
        }
        static const uint8_t hit[3] = {255, 120, 0}, rest[3] = {150, 160, 175};
        for (size_t v = 0; v < nv; v++)
            memcpy(out + 3 * v, mask[v] ? hit : rest, 3);
        free(mask);
        host->log(ctx, HK_LOG_INFO, "colour fallback: %ld of %zu vertices got fallback weights",
                  n, nv);
        host->metric(ctx, "fallback_vertices", (double)n, "vertices");
        return HK_OK;
    }
    HK_FAIL(host, ctx, HK_ERR_INPUT,
            "option colour: '%s' is not one of scan, segments, weights:JOINT, fallback",
            mode);
}

static void landmark_colour(const char *name, uint8_t rgb[3])
{
    /* CAESAR names: "Lt. ..." the subject's left, "Rt. ..." the right, the rest midline */
    static const uint8_t left[3] = {225, 30, 30}, right[3] = {35, 85, 235},
                         mid[3] = {20, 175, 70};
    memcpy(rgb, strncmp(name, "Lt.", 3) == 0 ? left : strncmp(name, "Rt.", 3) == 0 ? right : mid,
           3);
}

/* The index of the pose option's pose, or -1 after failing with the reason. */
static int find_pose(hk_ctx *ctx, const hk_host *host, const hk_body *body, const char *name)
{
    const hk_poses *P = body->poses;
    if (!P || !P->pose_count) {
        host->error(ctx,
                    "option pose: '%s': the body has no poses; run pose.test or "
                    "pose.frames and then deform.lbs or deform.dqs before this stage",
                    name);
        return -1;
    }
    for (uint32_t q = 0; q < P->pose_count; q++)
        if (strcmp(P->poses[q].name, name) == 0) {
            if (!P->vertex_count || !P->positions) {
                host->error(ctx,
                            "option pose: '%s' has no posed mesh yet; run "
                            "deform.lbs or deform.dqs before this stage",
                            name);
                return -1;
            }
            return (int)q;
        }
    char names[1024] = "";
    size_t len = 0;
    for (uint32_t q = 0; q < P->pose_count && len + 70 < sizeof names; q++)
        len += (size_t)snprintf(names + len, sizeof names - len, "%s%s", q ? ", " : "",
                                P->poses[q].name);
    host->error(ctx, "option pose: the body has no pose '%s'; expected one of: %s",
                name, names);
    return -1;
}

/* Metres per unit of a units metadata value; 0 when absent or unknown. */
static double units_to_m(const char *u)
{
    if (!u)
        return 0;
    return strcmp(u, "m") == 0 ? 1.0 : strcmp(u, "cm") == 0 ? 0.01 : strcmp(u, "mm") == 0 ? 0.001 : 0;
}

/* An axis option ("x", "+x", "-y", ...) as a unit vector; 0 when it is none. */
static int parse_axis(const char *t, double a[3])
{
    double sign = 1;
    if (*t == '+' || *t == '-')
        sign = *t++ == '-' ? -1 : 1;
    if (!t[0] || t[1] || t[0] < 'x' || t[0] > 'z')
        return 0;
    hkp_v3_set(a, 0, 0, 0);
    a[t[0] - 'x'] = sign;
    return 1;
}

/* How the body's frame turns into the drawing frame (H-Anim: +Y up, facing +Z, the subject's
 * left +X): R's rows are the body's left, up and front; mesh_to_m and lm_to_m the units. */
typedef struct view_axes {
    double R[9];
    double mesh_to_m, lm_to_m;
    char why[160];
} view_axes;

/* The axes from, in order: the up/front options; the frame metadata "hanim" (orient.landmarks,
 * read.x3d); the landmarks (hk_lmaxes, as orient.landmarks finds them); else +Y up with a
 * warning. Returns HK_OK or fails with the reason. */
static hk_status find_axes(hk_ctx *ctx, const hk_host *host, const hk_body *body, view_axes *va)
{
    const hk_mesh *m = body->mesh;
    const hk_landmarks *L = body->landmarks;
    const char *upo = host->opt_string(ctx, "up"), *fro = host->opt_string(ctx, "front");
    double up[3] = {0, 1, 0}, front[3] = {0, 0, 1}, left[3];
    int up_given = strcmp(upo, "auto") != 0, front_given = strcmp(fro, "auto") != 0;
    if (up_given && !parse_axis(upo, up))
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "option up: '%s' is not one of auto, x, y, z, +x, +y, +z, -x, -y, -z", upo);
    if (front_given && !parse_axis(fro, front))
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "option front: '%s' is not one of auto, x, y, z, +x, +y, +z, -x, -y, -z", fro);
    if (front_given && !up_given)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "option front: '%s' needs an up axis too (option up)",
                fro);
    if (up_given && front_given && fabs(hkp_v3_dot(up, front)) > 0.5)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "options up '%s' and front '%s' are the same axis",
                upo, fro);

    /* units: drawing in metres keeps pixels_per_metre true, and landmarks from a .lnd (mm) on
     * a mesh in metres */
    const char *frame = host->meta_get(ctx, "frame");
    va->mesh_to_m = units_to_m(host->meta_get(ctx, "units.mesh"));
    va->lm_to_m = units_to_m(host->meta_get(ctx, "units.landmarks"));
    uint32_t present = 0;
    for (uint32_t i = 0; L && i < L->count; i++)
        present += (L->items[i].flags & HK_LANDMARK_PRESENT) != 0;
    if (!va->mesh_to_m) {
        /* the reader did not say: the plugins' one units guess, from the body's size */
        const char *g = hkp_units_guess(m);
        va->mesh_to_m = units_to_m(g);
        host->log(ctx, HK_LOG_INFO, "the mesh's units are not known: %s, from its size",
                  va->mesh_to_m ? g : "taken as metres");
    }
    if (!va->mesh_to_m)
        va->mesh_to_m = 1.0;
    if (!va->lm_to_m)
        va->lm_to_m = va->mesh_to_m;

    hkp_lm_axes ax;
    hkp_diag dg = {"", NULL, NULL};
    int lm_ok = 0;
    if (present && (!up_given || !front_given) && !(frame && strcmp(frame, "hanim") == 0)) {
        hkp_lmset ls = {L->items, L->count, va->lm_to_m};
        lm_ok = hkp_lm_axes_compute(&ls, &ax, &dg) == HK_OK;
        if (lm_ok && ax.front_votes && 2 * ax.front_votes_agree < ax.front_votes)
            host->log(ctx, HK_LOG_WARN,
                      "%u of %u front/back landmark pairs disagree with the front from the "
                      "Lt./Rt. pairs: mirrored landmarks? drawn as the Lt./Rt. pairs say",
                      ax.front_votes - ax.front_votes_agree, ax.front_votes);
    }
    if (up_given && front_given) {
        snprintf(va->why, sizeof va->why, "up %s, front %s (options)", upo, fro);
    } else if (up_given) {
        /* the landmarks' left, made normal to the given up; without them a fixed rule: left +X
         * (+Y when up is along X), so up z gives front -y, the CAESAR scanner's frame */
        if (lm_ok) {
            hkp_v3_copy(left, ax.rotation);
            snprintf(va->why, sizeof va->why, "up %s (option), front from the landmarks", upo);
        } else {
            hkp_v3_set(left, fabs(up[0]) > 0.5 ? 0 : 1, fabs(up[0]) > 0.5 ? 1 : 0, 0);
            snprintf(va->why, sizeof va->why,
                     "up %s (option), front from the rule left = %s", upo,
                     fabs(up[0]) > 0.5 ? "+y" : "+x");
        }
        hkp_v3_madd(left, left, up, -hkp_v3_dot(left, up));
        if (hkp_v3_normalize(left) < 1e-6)
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "option up '%s': the landmarks' left axis runs along it", upo);
        hkp_v3_cross(front, left, up);
    } else if (frame && strcmp(frame, "hanim") == 0) {
        snprintf(va->why, sizeof va->why, "+y up, front +z (frame metadata 'hanim')");
    } else if (lm_ok) {
        memcpy(up, ax.rotation + 3, sizeof up);
        memcpy(front, ax.rotation + 6, sizeof front);
        snprintf(va->why, sizeof va->why,
                 "up (%.2f %.2f %.2f), front (%.2f %.2f %.2f) from %u landmark points and %u "
                 "Lt./Rt. pairs",
                 up[0], up[1], up[2], front[0], front[1], front[2], ax.up_points,
                 ax.left_pairs);
    } else {
        char known[HKP_ERR_MAX + 64];
        snprintf(known, sizeof known, "%s%s%s; %s%s", frame ? "frame metadata '" : "",
                 frame ? frame : "no frame metadata", frame ? "'" : "",
                 present ? "the landmarks do not tell: " : "no landmarks", present ? dg.err : "");
        host->log(ctx, HK_LOG_WARN,
                  "nothing says which way the body is up (%s): drawn +Y up, facing +Z; set "
                  "option up (and front), or run orient.landmarks first",
                  known);
        snprintf(va->why, sizeof va->why, "+y up, front +z (nothing else known)");
    }
    hkp_v3_cross(left, up, front);
    for (int k = 0; k < 3; k++) {
        va->R[k] = left[k];
        va->R[3 + k] = up[k];
        va->R[6 + k] = front[k];
    }
    return HK_OK;
}

/* Into the drawing frame: metres, H-Anim axes. */
static void to_view(const view_axes *va, double unit, const double p[3], double out[3])
{
    double q[3];
    hkp_v3_scale(q, p, unit);
    hkp_m3_mul_v3(out, va->R, q);
}

/* M (column-major 4x4) times p. */
static void transform_point(const double *M, const double p[3], double out[3])
{
    for (int r = 0; r < 3; r++)
        out[r] = M[r] * p[0] + M[4 + r] * p[1] + M[8 + r] * p[2] + M[12 + r];
}

static hk_status run_preview(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_mesh *m = body->mesh;
    const char *mode = host->opt_string(ctx, "colour");
    uint32_t width = (uint32_t)host->opt_int(ctx, "width");
    uint32_t height = (uint32_t)host->opt_int(ctx, "height");
    view_axes va;
    hk_status ast = find_axes(ctx, host, body, &va);
    if (ast != HK_OK)
        return ast;
    static const double eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    int turn = memcmp(va.R, eye, sizeof eye) != 0 || va.mesh_to_m != 1.0 || va.lm_to_m != 1.0;

    /* a pose: the deformer's posed vertices, joints moved by their skinning matrices, each
     * landmark by its nearest rest vertex's displacement */
    const char *pose_name = host->opt_string(ctx, "pose");
    int pose = -1;
    if (pose_name[0] && (pose = find_pose(ctx, host, body, pose_name)) < 0)
        return HK_ERR_INPUT;
    const hk_poses *P = body->poses;
    size_t nv = m->vertex_count;
    const double *pos =
        pose >= 0 ? P->positions + (size_t)pose * nv * 3 : m->positions;

    hk_status st = HK_OK;
    uint8_t *colours = malloc(3 * (nv ? nv : 1));
    float *normals = NULL;
    double *turned = NULL;
    double *mk_pts = NULL, *jt_pts = NULL;
    uint8_t *mk_rgb = NULL, *rgb = NULL;
    int32_t *jt_par = NULL;
    hkp_point_index *rest_ix = NULL;
    if (!colours)
        goto nomem;
    st = vertex_colours(ctx, host, body, mode, colours);
    if (st != HK_OK)
        goto done;
    if (turn) {
        if (!(turned = malloc(3 * (nv ? nv : 1) * sizeof *turned)))
            goto nomem;
        for (size_t v = 0; v < nv; v++)
            to_view(&va, va.mesh_to_m, pos + 3 * v, turned + 3 * v);
        pos = turned;
    }
    const float *nrm = m->normals;
    if (pose >= 0 || turn || !(m->normals && (m->flags & HK_MESH_NORMALS))) {
        static const double up[3] = {0, 1, 0};
        normals = malloc(3 * (nv ? nv : 1) * sizeof *normals);
        if (!normals ||
            hkp_vertex_normals(pos, m->vertex_count, m->triangles, m->triangle_count, up, normals))
            goto nomem;
        nrm = normals;
    }
    hkp_render_scene sc = {m->vertex_count, m->triangle_count, pos, nrm, colours,
                          m->triangles, 0, NULL, NULL, 0, NULL, NULL};
    const hk_landmarks *L = body->landmarks;
    if (L && host->opt_bool(ctx, "landmarks")) {
        mk_pts = malloc(3 * (L->count + 1) * sizeof *mk_pts);
        mk_rgb = malloc(3 * (L->count + 1));
        if (!mk_pts || !mk_rgb)
            goto nomem;
        for (uint32_t i = 0; i < L->count; i++) {
            const hk_landmark *l = L->items + i;
            if (!(l->flags & HK_LANDMARK_PRESENT))
                continue;
            double *q = mk_pts + 3 * (size_t)sc.marker_count;
            /* in the mesh's units and frame first, where the poses are */
            hkp_v3_scale(q, l->point, va.lm_to_m / va.mesh_to_m);
            if (pose >= 0) {
                if (!rest_ix && !(rest_ix = hkp_point_index_build(m->positions, m->vertex_count)))
                    goto nomem;
                double r[3];
                hkp_v3_copy(r, q);
                uint32_t v = hkp_point_index_nearest(rest_ix, r, INFINITY, NULL);
                if (v != HK_SPATIAL_NONE)
                    for (int k = 0; k < 3; k++)
                        q[k] += P->positions[((size_t)pose * nv + v) * 3 + k] -
                                m->positions[3 * (size_t)v + k];
            }
            if (turn)
                to_view(&va, va.mesh_to_m, q, q);
            landmark_colour(l->name, mk_rgb + 3 * (size_t)sc.marker_count);
            sc.marker_count++;
        }
        sc.marker_points = mk_pts;
        sc.marker_colors = mk_rgb;
    }
    const hk_skeleton *S = body->skeleton;
    if (S && host->opt_bool(ctx, "skeleton")) {
        jt_pts = malloc(3 * (S->joint_count + 1) * sizeof *jt_pts);
        jt_par = malloc((S->joint_count + 1) * sizeof *jt_par);
        if (!jt_pts || !jt_par)
            goto nomem;
        for (uint32_t j = 0; j < S->joint_count; j++) {
            if (pose >= 0)
                transform_point(P->joint_transforms + ((size_t)pose * P->joint_count + j) * 16,
                                S->joints[j].center, jt_pts + 3 * (size_t)j);
            else
                memcpy(jt_pts + 3 * (size_t)j, S->joints[j].center, sizeof S->joints[j].center);
            if (turn)
                to_view(&va, va.mesh_to_m, jt_pts + 3 * (size_t)j, jt_pts + 3 * (size_t)j);
            jt_par[j] = S->joints[j].parent;
        }
        sc.joint_count = S->joint_count;
        sc.joint_points = jt_pts;
        sc.joint_parents = jt_par;
    }

    rgb = malloc((size_t)width * height * 3);
    if (!rgb)
        goto nomem;
    hkp_render_layout lay;
    hkp_diag dg = {"", NULL, NULL};
    int rc = hkp_render_three_views(&sc, width, height, rgb, &lay, &dg);
    if (rc == -2)
        goto nomem;
    if (rc) {
        host->error(ctx, "%s", dg.err);
        st = HK_ERR_FAILED;
        goto done;
    }
    const char *final = host->opt_string(ctx, "path");
    const char *tmp = host->output_path(ctx, final);
    if (!tmp) {
        st = HK_ERR_INPUT;
        goto done;
    }
    if (hkp_png_write_rgb(tmp, rgb, width, height, &dg)) {
        host->error(ctx, "%s", dg.err);
        st = HK_ERR_INPUT;
        goto done;
    }
    host->metric(ctx, "pixels_per_metre", lay.scale, "px/m");
    host->metric(ctx, "landmarks_drawn", sc.marker_count, "");
    host->metric(ctx, "joints_drawn", sc.joint_count, "");
    host->log(ctx, HK_LOG_INFO,
              "%s: %ux%u, front | left | back at %.0f px/m, colour %s, pose %s, %s (%s)", final,
              width, height, lay.scale, mode, pose >= 0 ? pose_name : "rest", va.why,
              lay.renderer);
    goto done;
nomem:
    host->error(ctx, "out of memory for a %ux%u image of %u vertices", width,
                height, m->vertex_count);
    st = HK_ERR_NOMEM;
done:
    free(colours);
    free(normals);
    free(turned);
    free(mk_pts);
    free(mk_rgb);
    free(jt_pts);
    free(jt_par);
    free(rgb);
    hkp_point_index_free(rest_ix);
    return st;
}

static const hk_option_spec preview_opts[] = {
    HK_OPTION_OUTPUT("path", "preview.png", "the PNG to write"),
    HK_OPTION_STRING("colour", "scan",
                     "scan (the mesh's colours), segments (one colour per segment), "
                     "weights:JOINT (that joint's skin weights as a heat map, blue 0 to red 1) "
                     "or fallback (orange: the vertices the weighting stage gave fallback "
                     "weights)"),
    HK_OPTION_INT("width", "1536", 16, 8192, "image width in pixels (all three views)"),
    HK_OPTION_INT("height", "1024", 16, 8192, "image height in pixels"),
    HK_OPTION_BOOL("landmarks", "true",
                   "draw the landmarks: left red, right blue, midline green"),
    HK_OPTION_BOOL("skeleton", "true", "draw the joints as dots and the bones as lines"),
    HK_OPTION_STRING("up", "auto",
                     "the body's up axis: auto (the frame metadata 'hanim', else the "
                     "landmarks, else +y) or x, y, z, -x, -y, -z"),
    HK_OPTION_STRING("front", "auto",
                     "the way the subject faces, with an up axis: auto (the landmarks, else "
                     "the rule left = +x) or x, y, z, -x, -y, -z"),
    HK_OPTION_STRING("pose", "",
                     "draw this pose of the body's poses (a test pose or motion frame, after a "
                     "deformer); empty: the rest pose"),
};

static const hk_stage stages[] = {
    HK_STAGE("render.preview", "render", "1.0.0",
             "a PNG of the body from the front, the subject's left and the back (orthographic, "
             "OSMesa), with landmarks and skeleton",
             preview_opts, HK_SLOT_MESH, 0, run_preview),
};

HK_PLUGIN_DEFINE("hanimkit-render", "1.0.0", stages)
