/* The hanim plugin: from landmarks and a prepared mesh to an animatable H-Anim humanoid. */
#include <hanimkit/hanimkit_plugin.h>

#include "hk_cancel_host.h"
#include "hk_file.h"
#include "hk_geom.h"
#include "hk_hanim.h"
#include "hk_gltf.h"
#include "hk_model.h"
#include "hk_wstats.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int hkp_is_hanim_frame(hk_ctx *ctx, const hk_host *host)
{
    const char *fr = host->meta_get(ctx, "frame");
    return fr && !strcmp(fr, "hanim");
}

static char *hkp_slurp(const char *path, hkp_diag *diag)
{
    char *buf;
    size_t len;
    return hkp_read_file(path, (size_t)1 << 26, &buf, &len, diag) ? NULL : buf;
}

/* hkp_skel from the body's skeleton (names must be ones skeleton.landmarks makes). */
static hk_status hkp_skel_from_body(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                                   hkp_skel *s)
{
    const hk_skeleton *k = body->skeleton;
    memset(s, 0, sizeof *s);
    if (k->joint_count > HK_HANIM_MAX_JOINTS)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the skeleton has %u joints, more than the %d this "
                "stage knows (use skeleton.landmarks)", k->joint_count, HK_HANIM_MAX_JOINTS);
    for (uint32_t j = 0; j < k->joint_count; j++) {
        int t = hkp_hanim_joint_index(k->joints[j].name);
        if (t < 0)
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "skeleton joint %u '%s' is not one of the H-Anim joints this stage "
                    "segments (LOA 1 and the LOA-2 spine/clavicle joints)",
                    j, k->joints[j].name);
        hkp_skel_joint *o = &s->joints[j];
        snprintf(o->name, sizeof o->name, "%s", k->joints[j].name);
        o->parent = k->joints[j].parent;
        o->table = t;
        hkp_v3_copy(o->center, k->joints[j].center);
    }
    s->count = k->joint_count;
    s->loa = k->loa;
    double top = 0;
    const hk_mesh *m = body->mesh;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        if (m->positions[3 * (size_t)v + 1] > top)
            top = m->positions[3 * (size_t)v + 1];
    s->stature = top > 0 ? top : 1.7;
    return HK_OK;
}

/* ---- skeleton.landmarks ------------------------------------------------------------------ */
static const hk_option_spec hkp_skel_opts[] = {
    HK_OPTION_STRING("rules", "default",
                     "joint rule file (TSV): 'default' (shipped joints_default.tsv), 'original' "
                     "(joints_original.tsv) or a path"),
    HK_OPTION_BOOL("loa2", "false",
                   "also estimate the LOA-2 spine and shoulder-girdle joints vt10, vt1, vc7, "
                   "l/r_sternoclavicular, l/r_acromioclavicular"),
    HK_OPTION_DOUBLE("inside_margin", "0.01", 0, 0.2,
                     "a joint found outside the body moves this far beneath the surface (m)"),
    HK_OPTION_STRING("reference", "",
                     "reference_joints.tsv to measure the joint error against (empty: none)"),
    HK_OPTION_ENUM("reference_frame", "scanner", "scanner|hanim",
                   "frame of the reference: the scan's (uses orient.transform) or H-Anim"),
};

static hk_status hkp_skel_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    if (!hkp_is_hanim_frame(ctx, host))
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "the body is not in the H-Anim frame (run orient.landmarks "
                "first)");
    const hk_mesh *m = body->mesh;
    const char *rules_opt = host->opt_string(ctx, "rules");
    hkp_diag dg = {{0}, NULL, NULL};
    char *text = NULL;
    const char *src = rules_opt;
    const char *rt;
    if (!strcmp(rules_opt, "default")) {
        rt = hkp_hanim_joints_default_tsv;
        src = "joints_default.tsv";
    } else if (!strcmp(rules_opt, "original")) {
        rt = hkp_hanim_joints_original_tsv;
        src = "joints_original.tsv";
    } else {
        text = hkp_slurp(rules_opt, &dg);
        if (!text)
            HK_FAIL(host, ctx, HK_ERR_INPUT, "rules: %s", dg.err);
        rt = text;
    }
    hkp_rules rules;
    int prc = hkp_rules_parse(rt, src, &rules, &dg);
    free(text);
    if (prc)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    hkp_skel_params p = {host->opt_bool(ctx, "loa2"), host->opt_double(ctx, "inside_margin")};
    hkp_skel s;
    int rc = hkp_skeleton_from_rules(&rules, body->landmarks->items, body->landmarks->count,
                                    m->positions, m->vertex_count, m->triangles,
                                    m->triangle_count, &p, &s, &dg);
    hkp_rules_free(&rules);
    if (rc)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    hk_skeleton *k = host->skeleton_new(ctx, s.count);
    if (!k)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    k->loa = s.loa;
    for (uint32_t j = 0; j < s.count; j++) {
        snprintf(k->joints[j].name, HK_NAME_MAX, "%s", s.joints[j].name);
        k->joints[j].parent = s.joints[j].parent;
        hkp_v3_copy(k->joints[j].center, s.joints[j].center);
        if (s.joints[j].fallback)
            host->log(ctx, HK_LOG_INFO, "%s: fallback rule at %s:%d", s.joints[j].name, src,
                      s.joints[j].rule_line);
        if (s.joints[j].pushed > 0)
            host->log(ctx, HK_LOG_WARN, "%s was outside the body: moved %.1f mm inside",
                      s.joints[j].name, s.joints[j].pushed * 1e3);
    }
    body->skeleton = k;
    host->metric(ctx, "joints", s.count, "joints");
    host->metric(ctx, "loa", s.loa, "");
    host->metric(ctx, "fallback_rules", s.fallbacks, "joints");
    host->metric(ctx, "joints_pushed_inside", s.pushed_count, "joints");
    host->metric(ctx, "push_max_mm", s.pushed_max * 1e3, "mm");
    host->metric(ctx, "stature_m", s.stature, "m");
    host->log(ctx, HK_LOG_INFO, "%u joints (LOA %u) from %s, %u by fallback rules, %u moved "
              "inside", s.count, s.loa, src, s.fallbacks, s.pushed_count);

    const char *ref = host->opt_string(ctx, "reference");
    if (!*ref)
        return HK_OK;
    char names[64][HK_NAME_MAX];
    double pts[64][3];
    int loa[64];
    int nr = hkp_reference_joints_read(ref, names, pts, loa, 64, &dg);
    if (nr < 0)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "reference: %s", dg.err);
    if (!strcmp(host->opt_string(ctx, "reference_frame"), "scanner")) {
        const char *tm = host->meta_get(ctx, "orient.transform");
        const char *sc = host->meta_get(ctx, "orient.scale");
        double M[16], scale = sc ? atof(sc) : 1.0;
        if (!hkp_m4_parse(tm, M) || !(scale > 0))
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "reference_frame scanner needs the metadata "
                    "orient.transform (16 numbers) and orient.scale from orient.landmarks");
        for (int i = 0; i < nr; i++) {
            double q[3];
            hkp_v3_scale(q, pts[i], 1.0 / scale); /* reference metres -> mesh units */
            hkp_m4_mul_point(pts[i], M, q);
        }
    }
    double sum = 0, mx = 0, sum2 = 0;
    int cnt = 0, cnt2 = 0;
    for (uint32_t j = 0; j < k->joint_count; j++)
        for (int i = 0; i < nr; i++) {
            if (strcmp(names[i], k->joints[j].name))
                continue;
            double e = hkp_v3_dist(pts[i], k->joints[j].center) * 1e3;
            char mn[HK_NAME_MAX + 32];
            snprintf(mn, sizeof mn, "joint_error_%s_mm", k->joints[j].name);
            host->metric(ctx, mn, e, "mm");
            if (loa[i] <= 1) {
                sum += e;
                cnt++;
                if (e > mx)
                    mx = e;
            } else {
                sum2 += e;
                cnt2++;
            }
        }
    if (!cnt)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "reference %s names none of the "
                "skeleton's LOA-1 joints", ref);
    host->metric(ctx, "joint_error_mean_mm", sum / cnt, "mm");
    host->metric(ctx, "joint_error_max_mm", mx, "mm");
    host->metric(ctx, "joint_error_count", cnt, "joints");
    if (cnt2)
        host->metric(ctx, "joint_error_loa2_mean_mm", sum2 / cnt2, "mm");
    host->log(ctx, HK_LOG_INFO, "joint error vs %s: mean %.1f mm, max %.1f mm over %d joints",
              ref, sum / cnt, mx, cnt);
    return HK_OK;
}

/* ---- segmentation ------------------------------------------------------------------------ */
static hk_status hkp_seg_store(hk_ctx *ctx, const hk_host *host, hk_body *body,
                              hkp_seg_result *r)
{
    uint32_t V = body->mesh->vertex_count;
    hk_segmentation *sg = host->segmentation_new(ctx, V, r->segment_count);
    if (!sg) {
        hkp_seg_result_free(r);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the segmentation");
    }
    for (uint32_t s = 0; s < r->segment_count; s++) {
        snprintf(sg->segments[s].name, HK_NAME_MAX, "%s", r->names[s]);
        sg->segments[s].joint = r->joint[s];
    }
    memcpy(sg->vertex_segment, r->vertex_segment, V * sizeof(uint32_t));
    body->segmentation = sg;
    uint32_t *cnt = calloc(r->segment_count, sizeof *cnt);
    uint32_t *pieces = calloc(r->segment_count, sizeof *pieces);
    if (cnt && pieces) {
        for (uint32_t v = 0; v < V; v++)
            cnt[r->vertex_segment[v]]++;
        uint32_t empty = 0, multi = 0;
        for (uint32_t s = 0; s < r->segment_count; s++) {
            empty += cnt[s] == 0;
            char mn[HK_NAME_MAX + 16];
            snprintf(mn, sizeof mn, "vertices_%s", r->names[s]);
            host->metric(ctx, mn, cnt[s], "vertices");
        }
        if (!hkp_segment_pieces(body->mesh->triangles, body->mesh->triangle_count, V,
                               r->segment_count, r->vertex_segment, pieces))
            for (uint32_t s = 0; s < r->segment_count; s++)
                multi += pieces[s] > 1;
        host->metric(ctx, "empty_segments", empty, "segments");
        host->metric(ctx, "segments_in_several_pieces", multi, "segments");
    }
    free(cnt);
    free(pieces);
    host->metric(ctx, "segments", r->segment_count, "segments");
    host->metric(ctx, "stray_pieces_moved", r->pieces_moved, "pieces");
    host->metric(ctx, "stray_vertices_moved", r->strays_moved, "vertices");
    hkp_seg_result_free(r);
    return HK_OK;
}

static const hk_option_spec hkp_planes_opts[] = {
    HK_OPTION_STRING("planes", "",
                     "per-body YAML plane file: replaces planes of the same name, adds others "
                     "(empty: none)"),
    HK_OPTION_STRING("write_planes", "",
                     "write the planes used to this YAML file, as a starting file to edit "
                     "(empty: none)"),
    HK_OPTION_STRING("write_rules", "",
                     "write the planes, the plane rules (a decision tree) and the segmentation "
                     "to this JSON file, for hanimkit view's plane editor (empty: none)"),
};

/* The rules the run used, rebuilt from the same skeleton, with the result, as JSON. */
static hk_status hkp_planes_write_rules(hk_ctx *ctx, const hk_host *host, const char *path,
                                       const hkp_skel *s, const hkp_planes *pl,
                                       const hkp_seg_result *r, uint32_t vertex_count)
{
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_seg_tree tree;
    hkp_seg_result names;
    hkp_seg_names(s, &names);
    if (hkp_seg_tree_build(&names, &tree, &dg))
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s", dg.err);
    size_t len = 0;
    char *js = hkp_seg_rules_json(pl, &tree, r, vertex_count, &len);
    if (!js)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %s", path);
    const char *tmp = host->output_path(ctx, path);
    if (!tmp) {
        free(js);
        return HK_ERR_INPUT;
    }
    FILE *f = fopen(tmp, "wb");
    if (!f) {
        free(js);
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
    }
    int bad = fwrite(js, 1, len, f) != len;
    bad |= fclose(f) != 0;
    free(js);
    if (bad)
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s: write error", path);
    return HK_OK;
}

static hk_status hkp_planes_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    if (!hkp_is_hanim_frame(ctx, host))
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the body is not in the H-Anim frame");
    hkp_skel s;
    hk_status st = hkp_skel_from_body(ctx, host, body, &s);
    if (st)
        return st;
    const hk_mesh *m = body->mesh;
    hkp_cancel_host ch;
    hkp_seg_input in = {m->positions, m->vertex_count, m->triangles, m->triangle_count, &s,
                       body->landmarks->items, body->landmarks->count,
                       hkp_cancel_from_host(&ch, host, ctx)};
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_planes pl;
    if (hkp_planes_compute(&in, &pl, &dg))
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    const char *po = host->opt_string(ctx, "planes");
    if (*po) {
        hkp_planes over;
        if (hkp_planes_read_yaml(po, &over, &dg))
            HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
        hkp_planes_merge(&pl, &over);
        host->metric(ctx, "override_planes", over.count, "planes");
    }
    const char *wp = host->opt_string(ctx, "write_planes");
    if (*wp) {
        const char *tmp = host->output_path(ctx, wp);
        if (!tmp)
            return HK_ERR_INPUT;
        FILE *f = fopen(tmp, "w");
        if (!f)
            HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: cannot write: %s", wp,
                    strerror(errno));
        int bad = hkp_planes_write_yaml(f, &pl);
        if (fclose(f) || bad)
            HK_FAIL(host, ctx, HK_ERR_FAILED, "%s: write error", wp);
    }
    hkp_seg_result r;
    st = hkp_segment_planes(&in, &pl, &r, &dg);
    if (st == HK_ERR_CANCELLED)
        return st;
    if (st)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    host->metric(ctx, "planes", pl.count, "planes");
    host->metric(ctx, "override_vertices", r.override_moved, "vertices");
    const char *wr = host->opt_string(ctx, "write_rules");
    if (*wr) {
        st = hkp_planes_write_rules(ctx, host, wr, &s, &pl, &r, m->vertex_count);
        if (st) {
            hkp_seg_result_free(&r);
            return st;
        }
    }
    st = hkp_seg_store(ctx, host, body, &r);
    /* the piece count in hkp_seg_store walks the edges once more */
    return st == HK_OK && host->cancelled(ctx) ? HK_ERR_CANCELLED : st;
}

static hk_status hkp_nearest_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_skel s;
    hk_status st = hkp_skel_from_body(ctx, host, body, &s);
    if (st)
        return st;
    const hk_mesh *m = body->mesh;
    hkp_seg_input in = {m->positions, m->vertex_count, m->triangles, m->triangle_count, &s,
                       body->landmarks ? body->landmarks->items : NULL,
                       body->landmarks ? body->landmarks->count : 0, NULL};
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_seg_result r;
    if (hkp_segment_nearest(&in, &r, &dg))
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s", dg.err);
    return hkp_seg_store(ctx, host, body, &r);
}

/* ---- weights ----------------------------------------------------------------------------- */
/* Host weights with room for max_inf entries per vertex; the core lowers entry_count. */
static hk_weights *hkp_weights_room(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                                   uint32_t max_inf)
{
    uint32_t V = body->mesh->vertex_count;
    uint64_t cap = (uint64_t)V * max_inf;
    if (cap > UINT32_MAX)
        return NULL;
    return host->weights_new(ctx, body->skeleton->joint_count, V, (uint32_t)cap);
}

/* The metrics every weighting stage reports (hkp_wstats); these schemes weight every vertex
 * from its segment, so none is a fallback. */
static hk_status hkp_weights_report(hk_ctx *ctx, const hk_host *host, const hk_weights *w,
                                   double solve_s)
{
    if (hkp_wstats_report(ctx, host, w, 0, solve_s) ||
        hkp_wfallback_store(ctx, host, NULL, w->vertex_count))
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the weight metrics");
    return HK_OK;
}

static hk_status hkp_seg_joints(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                               int *seg_joint)
{
    const hk_segmentation *sg = body->segmentation;
    if (sg->vertex_count != body->mesh->vertex_count)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the segmentation has %u vertices, the mesh %u (did a "
                "stage change the mesh after segmenting?)", sg->vertex_count,
                body->mesh->vertex_count);
    if (sg->segment_count > HK_HANIM_MAX_JOINTS)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%u segments, more than %d", sg->segment_count,
                HK_HANIM_MAX_JOINTS);
    for (uint32_t s = 0; s < sg->segment_count; s++) {
        seg_joint[s] = sg->segments[s].joint;
        if (seg_joint[s] < 0 || (uint32_t)seg_joint[s] >= body->skeleton->joint_count)
            HK_FAIL(host, ctx, HK_ERR_INPUT, "segment %u '%s' has no skeleton joint", s,
                    sg->segments[s].name);
    }
    return HK_OK;
}

static hk_status hkp_rigid_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_skel s;
    int sj[HK_HANIM_MAX_JOINTS];
    hk_status st = hkp_skel_from_body(ctx, host, body, &s);
    if (st || (st = hkp_seg_joints(ctx, host, body, sj)))
        return st;
    hk_weights *w = hkp_weights_room(ctx, host, body, 1);
    if (!w)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the weights of %u vertices",
                body->mesh->vertex_count);
    hkp_diag dg = {{0}, NULL, NULL};
    double t0 = hkp_wstats_now();
    st = hkp_weights_rigid(&s, body->mesh->vertex_count, body->segmentation->vertex_segment, sj,
                          w, &dg);
    if (st)
        HK_FAIL(host, ctx, st, "%s", dg.err);
    body->weights = w;
    host->metric(ctx, "entries", w->entry_count, "weights");
    return hkp_weights_report(ctx, host, w, hkp_wstats_now() - t0);
}

static const hk_option_spec hkp_linear_opts[] = {
    HK_OPTION_DOUBLE("region", "0.5", 0, 2,
                     "deformable region around a joint, as a fraction of its segment's length"),
    HK_OPTION_INT("max_influences", "4", 1, 8, "joints per vertex kept (largest, renormalised)"),
};

static hk_status hkp_linear_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_skel s;
    int sj[HK_HANIM_MAX_JOINTS];
    hk_status st = hkp_skel_from_body(ctx, host, body, &s);
    if (st || (st = hkp_seg_joints(ctx, host, body, sj)))
        return st;
    const hk_mesh *m = body->mesh;
    uint32_t max_inf = (uint32_t)host->opt_int(ctx, "max_influences");
    hk_weights *w = hkp_weights_room(ctx, host, body, max_inf);
    if (!w)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the weights of %u vertices",
                m->vertex_count);
    uint32_t blended = 0;
    hkp_diag dg = {{0}, NULL, NULL};
    double t0 = hkp_wstats_now();
    hkp_cancel_host ch;
    st = hkp_weights_linear(&s, m->positions, m->vertex_count, m->triangles, m->triangle_count,
                           body->segmentation->vertex_segment, body->segmentation->segment_count,
                           sj, host->opt_double(ctx, "region"), max_inf, w, &blended,
                           hkp_cancel_from_host(&ch, host, ctx), &dg);
    if (st == HK_ERR_CANCELLED)
        return st;
    if (st)
        HK_FAIL(host, ctx, st, "%s", dg.err);
    host->metric(ctx, "blended_vertices", blended, "vertex-joint pairs");
    body->weights = w;
    host->metric(ctx, "entries", w->entry_count, "weights");
    return hkp_weights_report(ctx, host, w, hkp_wstats_now() - t0);
}

/* ---- export ------------------------------------------------------------------------------ */
static const hk_option_spec hkp_x3d_opts[] = {
    HK_OPTION_OUTPUT("path", NULL, "X3D file to write"),
    HK_OPTION_BOOL("aids", "true",
                   "viewing aids: landmarks as green spheres (name and coordinates on "
                   "mouse-over), joints as yellow boxes"),
    HK_OPTION_STRING("title", "hanimkit body", "title in the file's head"),
    HK_OPTION_ENUM("animation", "auto", "auto|none|interpolators|hanim_motion",
                   "with a motion: TimeSensor + OrientationInterpolator ROUTEs, or an "
                   "HAnimMotion node; auto = interpolators when there is a motion"),
    HK_OPTION_BOOL("loop", "true", "loop the animation"),
};

/* The export input from the body: a segmentation or weights that no longer match the mesh
 * are left out; a motion must drive this body's joints. */
static hk_status hkp_export_input_from(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                                      const char *stage, hkp_export_input *in)
{
    const hk_segmentation *sg = body->segmentation;
    if (sg && sg->vertex_count != body->mesh->vertex_count)
        sg = NULL;
    const hk_weights *w = body->weights;
    if (w && (w->vertex_count != body->mesh->vertex_count ||
              w->joint_count != body->skeleton->joint_count))
        w = NULL;
    const char *anim = host->opt_string(ctx, "animation");
    const hk_motion *mo = strcmp(anim, "none") ? body->motion : NULL;
    if (mo) {
        /* The joints the motion drives must be this body's: motion.retarget makes them so. */
        for (uint32_t j = 0; j < mo->joint_count; j++) {
            uint32_t k = 0;
            while (k < body->skeleton->joint_count &&
                   strcmp(body->skeleton->joints[k].name, mo->joints[j].name))
                k++;
            if (k == body->skeleton->joint_count)
                HK_FAIL(host, ctx, HK_ERR_INPUT,
                        "the motion's joint '%s' is not in the body's skeleton: put "
                        "motion.retarget before %s, or set animation: none",
                        mo->joints[j].name, stage);
        }
    }
    hkp_export_input e = {body->mesh,
                         body->skeleton,
                         sg,
                         w,
                         body->landmarks,
                         strcmp(stage, "export.gltf") && host->opt_bool(ctx, "aids"),
                         host->opt_string(ctx, "title"),
                         mo,
                         !mo                                 ? HK_ANIM_NONE
                         : !strcmp(anim, "hanim_motion")     ? HK_ANIM_HANIM_MOTION
                                                             : HK_ANIM_INTERPOLATORS,
                         strcmp(stage, "export.gltf") && host->opt_bool(ctx, "loop"),
                         0};
    *in = e;
    return HK_OK;
}

static void hkp_export_metrics(hk_ctx *ctx, const hk_host *host, const hk_body *body,
                              const hkp_export_input *in)
{
    host->metric(ctx, "vertices", body->mesh->vertex_count, "vertices");
    host->metric(ctx, "joints", body->skeleton->joint_count, "joints");
    if (in->motion)
        host->metric(ctx, "animation_frames", in->motion->frame_count, "frames");
}

static hk_status hkp_export_run(hk_ctx *ctx, const hk_host *host, hk_body *body, int vrml)
{
    const char *path = host->opt_string(ctx, "path");
    hkp_export_input in;
    hk_status st =
        hkp_export_input_from(ctx, host, body, vrml ? "export.vrml" : "export.x3d", &in);
    if (st)
        return st;
    in.skin_segments = vrml && !strcmp(host->opt_string(ctx, "skin"), "segments");
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_model md;
    if ((st = hkp_model_build(&md, &in, &dg)))
        HK_FAIL(host, ctx, st, "%s: %s", path, dg.err);
    const char *tmp = host->output_path(ctx, path);
    if (!tmp) {
        hkp_model_free(&md);
        return HK_ERR_INPUT;
    }
    FILE *f = fopen(tmp, "w");
    if (!f) {
        hkp_model_free(&md);
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
    }
    hk_status rc = vrml ? hkp_export_vrml(f, &md, &dg) : hkp_export_x3d(f, &md, &dg);
    hkp_model_free(&md);
    if (fclose(f) || rc)
        HK_FAIL(host, ctx, rc ? rc : HK_ERR_FAILED, "%s: %s", path,
                dg.err[0] ? dg.err : "write error");
    hkp_export_metrics(ctx, host, body, &in);
    return HK_OK;
}

static const hk_option_spec hkp_gltf_option_specs[] = {
    HK_OPTION_OUTPUT("path", NULL, "glTF file to write (.glb, or .gltf with a .bin beside it)"),
    HK_OPTION_ENUM("format", "auto", "auto|glb|gltf",
                   "glb: one binary file; gltf: JSON plus an external .bin of the same base "
                   "name; auto: gltf when the path ends in .gltf, else glb"),
    HK_OPTION_ENUM("weights", "u8", "u8|u16",
                   "skin weights as normalized UNSIGNED_BYTE (u8) or UNSIGNED_SHORT (u16); "
                   "each vertex's sum is exact"),
    HK_OPTION_ENUM("normals", "byte", "byte|float",
                   "normals as normalized bytes (KHR_mesh_quantization, required by the file) "
                   "or floats (core glTF only)"),
    HK_OPTION_STRING("title", "hanimkit body", "title in the asset's extras"),
    HK_OPTION_STRING("source", "",
                     "source scan named in the asset's extras (empty: the body's 'source' "
                     "metadata, if any)"),
    HK_OPTION_STRING("pipeline", "", "pipeline named in the asset's extras"),
    HK_OPTION_ENUM("animation", "auto", "auto|none",
                   "with a motion: one glTF animation (auto), or none"),
};

static hk_status hkp_gltf_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const char *path = host->opt_string(ctx, "path");
    const char *fmt = host->opt_string(ctx, "format");
    size_t pl = strlen(path);
    int gltf = !strcmp(fmt, "gltf") ||
               (!strcmp(fmt, "auto") && pl >= 5 && !strcmp(path + pl - 5, ".gltf"));
    hkp_export_input in;
    hk_status st = hkp_export_input_from(ctx, host, body, "export.gltf", &in);
    if (st)
        return st;
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_model md;
    if ((st = hkp_model_build(&md, &in, &dg)))
        HK_FAIL(host, ctx, st, "%s: %s", path, dg.err);
    /* the external buffer: the path's base name with .bin */
    char bin_path[4096] = "", bin_uri[512] = "";
    if (gltf) {
        const char *slash = strrchr(path, '/');
        const char *base = slash ? slash + 1 : path;
        const char *dot = strrchr(base, '.');
        size_t stem = dot && dot > base ? (size_t)(dot - path) : pl;
        if (stem + 5 >= sizeof bin_path || strlen(base) + 5 >= sizeof bin_uri) {
            hkp_model_free(&md);
            HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: path too long", path);
        }
        snprintf(bin_path, sizeof bin_path, "%.*s.bin", (int)stem, path);
        snprintf(bin_uri, sizeof bin_uri, "%s", bin_path + (base - path));
    }
    const char *src = host->opt_string(ctx, "source");
    if (!*src) {
        const char *ms = host->meta_get(ctx, "source");
        src = ms ? ms : "";
    }
    /* the weighting stage's fallback vertices, for the viewer's fallback colour mode */
    uint8_t *fallback = NULL;
    const char *fbt = host->meta_get(ctx, HKP_WFALLBACK_KEY);
    if (fbt) {
        if (!(fallback = malloc(md.vertex_count ? md.vertex_count : 1))) {
            hkp_model_free(&md);
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %u vertices", md.vertex_count);
        }
        if (hkp_wfallback_decode(fbt, md.vertex_count, fallback) < 0) {
            host->log(ctx, HK_LOG_WARN,
                      "%s: the metadata %s was written for another mesh (the mesh changed "
                      "after the weights): no fallback vertices in the file",
                      path, HKP_WFALLBACK_KEY);
            free(fallback);
            fallback = NULL;
        }
    }
    hkp_gltf_opts go = {!strcmp(host->opt_string(ctx, "weights"), "u8") ? 8 : 16,
                       !strcmp(host->opt_string(ctx, "normals"), "byte"),
                       gltf ? bin_uri : NULL, src, host->opt_string(ctx, "pipeline"), fallback};
    hkp_gltf_out out;
    hk_status rc = hkp_gltf_build(&md, &go, &out, &dg);
    hkp_model_free(&md);
    free(fallback);
    if (rc)
        HK_FAIL(host, ctx, rc, "%s: %s", path, dg.err);
    if (out.vertices_over_4)
        host->log(ctx, HK_LOG_INFO,
                  "%u vertices have more than 4 joint influences (up to %u): glTF keeps the 4 "
                  "largest of each, renormalised (weights.limit does this before export)",
                  out.vertices_over_4, out.max_influences);
    const char *tmp = host->output_path(ctx, path);
    const char *tmpb = tmp && gltf ? host->output_path(ctx, bin_path) : NULL;
    if (!tmp || (gltf && !tmpb)) {
        hkp_gltf_out_free(&out);
        return HK_ERR_INPUT;
    }
    FILE *f = fopen(tmp, "wb");
    if (!f) {
        hkp_gltf_out_free(&out);
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
    }
    int bad;
    if (gltf) {
        bad = fwrite(out.json.buf, 1, out.json.len, f) != out.json.len;
        bad |= fclose(f) != 0;
        FILE *b = bad ? NULL : fopen(tmpb, "wb");
        if (!bad && !b) {
            hkp_gltf_out_free(&out);
            HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: cannot write: %s", bin_path, strerror(errno));
        }
        if (b) {
            bad |= fwrite(out.bin, 1, out.bin_len, b) != out.bin_len;
            bad |= fclose(b) != 0;
        }
    } else {
        bad = hkp_gltf_write_glb(f, &out) != 0;
        bad |= fclose(f) != 0;
    }
    size_t bytes = out.json.len + out.bin_len;
    hkp_gltf_out_free(&out);
    if (bad)
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s: write error", path);
    hkp_export_metrics(ctx, host, body, &in);
    host->metric(ctx, "bytes", (double)bytes, "bytes");
    host->metric(ctx, "vertices_over_4_influences", out.vertices_over_4, "vertices");
    return HK_OK;
}

static hk_status hkp_x3d_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    return hkp_export_run(ctx, host, body, 0);
}

static hk_status hkp_vrml_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    return hkp_export_run(ctx, host, body, 1);
}

static const hk_option_spec hkp_vrml_opts[] = {
    HK_OPTION_OUTPUT("path", NULL, "VRML97 file to write"),
    HK_OPTION_BOOL("aids", "true", "viewing aids: landmark spheres and joint boxes"),
    HK_OPTION_STRING("title", "hanimkit body", "world title"),
    HK_OPTION_ENUM("animation", "auto", "auto|none|interpolators",
                   "with a motion: TimeSensor + interpolators ROUTEd to the joints"),
    HK_OPTION_BOOL("loop", "true", "loop the animation"),
    HK_OPTION_ENUM("skin", "segments", "segments|seamless",
                   "segments: each Segment carries its own triangles and moves rigidly with its "
                   "joint (animates in every VRML97 browser); seamless: one skin deformed by "
                   "skinCoordWeight (only browsers with H-Anim skinning deform it)"),
};

static const hk_option_spec hkp_joints_opts[] = {
    HK_OPTION_OUTPUT("path", NULL, "TSV file to write: name, x, y, z (metres)"),
};

static hk_status hkp_joints_run(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const char *path = host->opt_string(ctx, "path");
    const char *tmp = host->output_path(ctx, path);
    if (!tmp)
        return HK_ERR_INPUT;
    FILE *f = fopen(tmp, "w");
    if (!f)
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s: cannot write: %s", path, strerror(errno));
    const hk_skeleton *k = body->skeleton;
    const char *fr = host->meta_get(ctx, "frame");
    fprintf(f, "# joint centres, metres, %s frame\n", fr ? fr : "unknown");
    for (uint32_t j = 0; j < k->joint_count; j++)
        fprintf(f, "%s\t%.6f\t%.6f\t%.6f\n", k->joints[j].name, k->joints[j].center[0],
                k->joints[j].center[1], k->joints[j].center[2]);
    if (fclose(f))
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s: write error", path);
    return HK_OK;
}

static const hk_stage hkp_hanim_stages[] = {
    HK_STAGE("skeleton.landmarks", "skeleton", "1.0.0",
             "H-Anim 2.0 LOA-1 (optionally LOA-2 spine) joint centres from landmark rules",
             hkp_skel_opts, HK_SLOT_MESH | HK_SLOT_LANDMARKS, HK_SLOT_SKELETON, hkp_skel_run),
    HK_STAGE("segment.planes", "segment", "1.0.0",
             "H-Anim segments from joint separation planes plus armpit/crotch/head planes",
             hkp_planes_opts, HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_LANDMARKS,
             HK_SLOT_SEGMENTATION, hkp_planes_run),
    HK_STAGE_NOOPT("segment.nearest", "segment", "1.0.0",
                   "H-Anim segments by nearest bone, grown over the mesh so gaps are respected",
                   HK_SLOT_MESH | HK_SLOT_SKELETON, HK_SLOT_SEGMENTATION, hkp_nearest_run),
    HK_STAGE_NOOPT("weights.rigid", "weights", "1.0.0",
                   "skin weights: 1 for the joint of each vertex's segment",
                   HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_SEGMENTATION, HK_SLOT_WEIGHTS,
                   hkp_rigid_run),
    HK_STAGE("weights.linear", "weights", "1.0.0",
             "skin weights blended linearly across each joint's separation",
             hkp_linear_opts, HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_SEGMENTATION,
             HK_SLOT_WEIGHTS, hkp_linear_run),
    HK_STAGE("export.x3d", "export", "1.0.0", "X3D 4.0 HAnimHumanoid (H-Anim 2.0)", hkp_x3d_opts,
             HK_SLOT_MESH | HK_SLOT_SKELETON, 0, hkp_x3d_run),
    HK_STAGE("export.vrml", "export", "1.0.0", "VRML97 humanoid with the H-Anim 1.1 PROTOs",
             hkp_vrml_opts, HK_SLOT_MESH | HK_SLOT_SKELETON, 0, hkp_vrml_run),
    HK_STAGE("export.gltf", "export", "1.0.0",
             "glTF 2.0 skinned humanoid (.glb or .gltf + .bin) with the motion as an animation",
             hkp_gltf_option_specs, HK_SLOT_MESH | HK_SLOT_SKELETON, 0, hkp_gltf_run),
    HK_STAGE("write.joints", "write", "1.0.0", "joint centres as TSV (name x y z, metres)",
             hkp_joints_opts, HK_SLOT_SKELETON, 0, hkp_joints_run),
};

HK_PLUGIN_DEFINE("hanimkit-hanim", "1.0.0", hkp_hanim_stages)
