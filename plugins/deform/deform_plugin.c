/* hanimkit-deform: pose.test, pose.frames (poses slot from the skeleton or the motion) and
 * deform.lbs, deform.dqs (posed meshes in the poses slot). */
#include "hk_deform.h"

#include <hanimkit/hanimkit_plugin.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static hk_status fail_rc(const hk_host *host, hk_ctx *ctx, int rc, const char *err)
{
    if (rc == -2)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", err);
}

/* A poses slot for n poses without meshes; on failure frees scratch (the caller's buffer). */
static hk_status new_pose_slot(hk_ctx *ctx, const hk_host *host, uint32_t n, uint32_t nj,
                               void *scratch, hk_poses **out)
{
    *out = host->poses_new(ctx, n, nj, 0);
    if (*out)
        return HK_OK;
    free(scratch);
    HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %u poses", n);
}

static hk_status run_pose_test(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_skeleton *sk = body->skeleton;
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_pose_opts o = {0, 1, 1, host->opt_double(ctx, "step"), host->opt_string(ctx, "joints")};
    if (hkp_pose_parse_set(host->opt_string(ctx, "set"), &o.families, &dg))
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    const char *sides = host->opt_string(ctx, "sides");
    o.left = strcmp(sides, "right") != 0;
    o.right = strcmp(sides, "left") != 0;
    hk_pose *P;
    uint32_t n;
    int rc = hkp_pose_test(sk->joints, sk->joint_count, &o, &P, &n, &dg);
    if (rc)
        return fail_rc(host, ctx, rc, dg.err);
    hk_poses *ps;
    hk_status st = new_pose_slot(ctx, host, n, sk->joint_count, P, &ps);
    if (st != HK_OK)
        return st;
    memcpy(ps->poses, P, (size_t)n * sizeof *P);
    free(P);
    for (uint32_t i = 0; i < n; i++)
        hkp_pose_transforms(sk->joints, sk->joint_count, &ps->poses[i],
                            ps->joint_transforms + (size_t)i * sk->joint_count * 16);
    body->poses = ps;
    host->metric(ctx, "poses", n, "");
    host->log(ctx, HK_LOG_INFO, "%u test poses", n);
    return HK_OK;
}

/* Frame list: "1, 20, 300" (frames option) or every Nth frame. */
static int parse_frames(const char *text, uint32_t frame_count, uint32_t **out, uint32_t *n,
                        hkp_diag *diag)
{
    size_t cap = 16, cnt = 0;
    uint32_t *f = malloc(cap * sizeof *f);
    if (!f)
        return -2;
    size_t len;
    for (const char *p = text; (p = hkp_next_word(p, &len)); p += len) {
        char *end;
        errno = 0;
        long long v = strtoll(p, &end, 10);
        if (end != p + len || errno || v < 0) {
            hkp_errf(diag, "frames: '%.*s' is not a frame index (expected non-negative "
                                "integers separated by commas)", (int)(len > 20 ? 20 : len), p);
            free(f);
            return -1;
        }
        if ((unsigned long long)v >= frame_count) {
            hkp_errf(diag, "frames: frame %lld requested, the motion has %u frames", v,
                     frame_count);
            free(f);
            return -1;
        }
        if (cnt == cap) {
            uint32_t *nf = realloc(f, 2 * cap * sizeof *nf);
            if (!nf) {
                free(f);
                return -2;
            }
            f = nf;
            cap *= 2;
        }
        f[cnt++] = (uint32_t)v;
    }
    *out = f;
    *n = (uint32_t)cnt;
    return 0;
}

static hk_status run_pose_frames(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_skeleton *sk = body->skeleton;
    const hk_motion *m = body->motion;
    hkp_diag dg = {{0}, NULL, NULL};
    uint32_t *fr = NULL, nf = 0;
    int rc = parse_frames(host->opt_string(ctx, "frames"), m->frame_count, &fr, &nf, &dg);
    if (rc)
        return fail_rc(host, ctx, rc, dg.err);
    if (nf == 0) { /* every Nth frame */
        free(fr);
        uint32_t every = (uint32_t)host->opt_int(ctx, "every");
        nf = m->frame_count ? (m->frame_count - 1) / every + 1 : 0;
        fr = malloc(((size_t)nf + 1) * sizeof *fr);
        if (!fr)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
        for (uint32_t i = 0; i < nf; i++)
            fr[i] = i * every;
    }
    int rest = host->opt_bool(ctx, "rest");
    uint32_t n = nf + (rest ? 1 : 0);
    if (n == 0) {
        free(fr);
        HK_FAIL(host, ctx, HK_ERR_INPUT, "the motion has no frames");
    }
    hk_poses *ps;
    hk_status st = new_pose_slot(ctx, host, n, sk->joint_count, fr, &ps);
    if (st != HK_OK)
        return st;
    uint32_t i = 0;
    if (rest) {
        memset(&ps->poses[0], 0, sizeof ps->poses[0]);
        snprintf(ps->poses[0].name, sizeof ps->poses[0].name, "rest");
        ps->poses[0].kind = HK_POSE_REST;
        ps->poses[0].joint = -1;
        hkp_pose_transforms(sk->joints, sk->joint_count, &ps->poses[0], ps->joint_transforms);
        i = 1;
    }
    for (uint32_t k = 0; k < nf; k++, i++) {
        hk_pose *p = &ps->poses[i];
        memset(p, 0, sizeof *p);
        snprintf(p->name, sizeof p->name, "frame_%06u", fr[k]);
        p->kind = HK_POSE_FRAME;
        p->joint = -1;
        p->frame = fr[k];
        rc = hkp_frame_transforms(m, sk->joints, sk->joint_count, fr[k],
                                  ps->joint_transforms + (size_t)i * sk->joint_count * 16, &dg);
        if (rc) {
            free(fr);
            return fail_rc(host, ctx, rc, dg.err);
        }
    }
    free(fr);
    body->poses = ps;
    host->metric(ctx, "poses", n, "");
    host->log(ctx, HK_LOG_INFO, "%u poses from %u motion frames", n, nf);
    return HK_OK;
}

static hk_status run_deform(hk_ctx *ctx, const hk_host *host, hk_body *body, int dqs)
{
    const hk_mesh *mesh = body->mesh;
    const hk_poses *in = body->poses;
    const hk_weights *w = body->weights;
    if (in->joint_count != body->skeleton->joint_count || w->joint_count != in->joint_count)
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "poses: %u joints, weights %u, skeleton %u: they must agree (run the weights "
                "stage and pose.test on the same skeleton)",
                in->joint_count, w->joint_count, body->skeleton->joint_count);
    hkp_vweights vw;
    if (hkp_vweights_build(w, &vw))
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    hk_poses *out = host->poses_new(ctx, in->pose_count, in->joint_count, mesh->vertex_count);
    if (!out) {
        hkp_vweights_free(&vw);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %u posed meshes of %u vertices",
                in->pose_count, mesh->vertex_count);
    }
    memcpy(out->poses, in->poses, (size_t)in->pose_count * sizeof *in->poses);
    size_t nm = (size_t)in->pose_count * in->joint_count * 16;
    memcpy(out->joint_transforms, in->joint_transforms, nm * sizeof(double));
    for (uint32_t i = 0; i < in->pose_count; i++) {
        if (host->progress(ctx, (double)i / in->pose_count)) {
            hkp_vweights_free(&vw);
            return HK_ERR_CANCELLED;
        }
        const double *M = out->joint_transforms + (size_t)i * in->joint_count * 16;
        double *P = out->positions + (size_t)i * mesh->vertex_count * 3;
        if (dqs) {
            if (hkp_skin_dqs(mesh->positions, &vw, M, in->joint_count, P)) {
                hkp_vweights_free(&vw);
                HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
            }
        } else {
            hkp_skin_lbs(mesh->positions, &vw, M, P);
        }
    }
    hkp_vweights_free(&vw);
    body->poses = out;
    host->meta_set(ctx, "poses.deformer", dqs ? "dqs" : "lbs");
    host->metric(ctx, "poses", in->pose_count, "");
    return HK_OK;
}

static hk_status run_lbs(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    return run_deform(ctx, host, body, 0);
}

static hk_status run_dqs(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    return run_deform(ctx, host, body, 1);
}

static const hk_option_spec pose_test_opts[] = {
    HK_OPTION_STRING("set", "all",
                     "pose families, comma-separated: all, bend, twist, rest, elbow, knee, "
                     "shoulder, hip, forearm, neck, neck_bend, neck_turn"),
    HK_OPTION_STRING("joints", "", "only poses of these joints (comma-separated H-Anim names); "
                                   "empty: all"),
    HK_OPTION_ENUM("sides", "both", "both|left|right", "which side of the paired joints"),
    HK_OPTION_DOUBLE("step", "0", 0, 90,
                     "angle step (deg) of every bend series; 0: elbow 15, knee 30, hip 30, "
                     "shoulder 30"),
};

static const hk_option_spec pose_frames_opts[] = {
    HK_OPTION_STRING("frames", "", "frame indices (0-based, comma-separated); empty: every Nth"),
    HK_OPTION_INT("every", "30", 1, 1e9, "with frames empty: frames 0, N, 2N, ..."),
    HK_OPTION_BOOL("rest", "true", "put the rest pose first"),
};

static const hk_stage stages[] = {
    HK_STAGE("pose.test", "pose", "1.0.0",
             "the documented test poses (elbow, knee, hip flexion, shoulder abduction, forearm "
             "twist, neck bend and turn) from the skeleton",
             pose_test_opts, HK_SLOT_SKELETON, HK_SLOT_POSES, run_pose_test),
    HK_STAGE("pose.frames", "pose", "1.0.0",
             "poses from frames of the motion slot (a motion retargeted onto the skeleton)",
             pose_frames_opts, HK_SLOT_SKELETON | HK_SLOT_MOTION, HK_SLOT_POSES, run_pose_frames),
    HK_STAGE_NOOPT("deform.lbs", "deform", "1.0.0",
                   "linear blend skinning: one posed copy of the mesh per pose",
                   HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS | HK_SLOT_POSES,
                   HK_SLOT_POSES, run_lbs),
    HK_STAGE_NOOPT("deform.dqs", "deform", "1.0.0",
                   "dual quaternion skinning (Kavan et al. 2007, antipodality handled): one "
                   "posed copy of the mesh per pose",
                   HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_WEIGHTS | HK_SLOT_POSES,
                   HK_SLOT_POSES, run_dqs),
};

HK_PLUGIN_DEFINE("hanimkit-deform", "1.0.0", stages)
