/* hanimkit-motion: read.bvh, write.bvh and motion.retarget, thin wrappers around hk_motion.h. */
#include "hk_cancel_host.h"
#include "hk_motion.h"

#include <hanimkit/hanimkit_plugin.h>

#include <stdlib.h>
#include <string.h>

static hk_status run_read_bvh(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_host_ref w = {ctx, host};
    hkp_diag d = {{0}, hkp_warn_to_host, &w};
    hkp_motion_alloc alloc = {hkp_motion_new_host, &w};
    hk_motion *m;
    if (hkp_bvh_read_file(host->opt_string(ctx, "path"), &alloc, &m, &d))
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", d.err);
    body->motion = m;
    host->metric(ctx, "joints", m->joint_count, "");
    host->metric(ctx, "frames", m->frame_count, "");
    host->metric(ctx, "fps", 1.0 / m->frame_time, "Hz");
    host->log(ctx, HK_LOG_INFO, "%u joints, %u channels, %u frames at %.6g Hz (%.2f s)",
              m->joint_count, m->channel_count, m->frame_count, 1.0 / m->frame_time,
              m->frame_count * m->frame_time);
    return HK_OK;
}

static hk_status run_write_bvh(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const char *tmp = host->output_path(ctx, host->opt_string(ctx, "path"));
    if (!tmp)
        return HK_ERR_INPUT;
    hkp_diag d = {{0}, NULL, NULL};
    if (hkp_bvh_write_file(tmp, body->motion, (int)host->opt_int(ctx, "decimals"), &d))
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s", d.err);
    return HK_OK;
}

static hk_status run_retarget(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const hk_skeleton *sk = body->skeleton;
    const char *frame = host->meta_get(ctx, "frame");
    if (frame && strcmp(frame, "hanim") != 0)
        host->log(ctx, HK_LOG_WARN, "the body's frame is '%s'; motion.retarget expects the "
                  "skeleton in the H-Anim frame (+Y up, facing +Z, metres)", frame);
    hkp_diag dg = {{0}, NULL, NULL};
    hkp_map map;
    if (hkp_map_resolve(host->opt_string(ctx, "map"), body->motion, &map, &dg))
        HK_FAIL(host, ctx, HK_ERR_INPUT, "map: %s", dg.err);
    hkp_cancel_host ch;
    hkp_retarget_params p = {host->opt_int(ctx, "first_frame"), host->opt_int(ctx, "last_frame"),
                            host->opt_double(ctx, "fps"), host->opt_double(ctx, "time_scale"),
                            strcmp(host->opt_string(ctx, "root_xz"), "absolute") == 0,
                            hkp_cancel_from_host(&ch, host, ctx)};
    hkp_host_ref ref = {ctx, host};
    hkp_motion_alloc alloc = {hkp_motion_new_host, &ref};
    hk_motion *out;
    hkp_retarget_info *info = malloc(sizeof *info);
    if (!info) {
        hkp_map_free(&map);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory");
    }
    hk_status rs = hkp_retarget(body->motion, sk->joints, sk->joint_count, &map, &p, &alloc, &out,
                               info, &dg);
    if (rs) {
        hkp_map_free(&map);
        free(info);
        if (rs == HK_ERR_CANCELLED)
            return rs;
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", dg.err);
    }
    host->log(ctx, HK_LOG_INFO,
              "table '%s': %u of %u skeleton joints mapped; scale %.5g; %u frames -> %u at "
              "%.6g Hz", map.name, info->mapped, sk->joint_count, info->scale, info->frames_in,
              info->frames_out, 1.0 / out->frame_time);
    host->metric(ctx, "mapped_joints", info->mapped, "");
    host->metric(ctx, "scale", info->scale, "");
    host->metric(ctx, "frames", info->frames_out, "");
    double mean, max;
    uint32_t bones;
    if (info->frames_out == info->frames_in &&
        hkp_retarget_bone_angles(body->motion, out, info, p.first_frame, &mean, &max, &bones) == 0 &&
        bones) {
        host->metric(ctx, "bone_angle_mean_deg", mean, "deg");
        host->metric(ctx, "bone_angle_max_deg", max, "deg");
    }
    hkp_map_free(&map);
    free(info);
    /* the bone angles above walk every frame once more; the host frees the unused motion */
    if (host->cancelled(ctx))
        return HK_ERR_CANCELLED;
    body->motion = out;
    host->meta_set(ctx, "units.motion", "m");
    return HK_OK;
}

static const hk_option_spec read_bvh_opts[] = {
    HK_OPTION_PATH("path", NULL, "Biovision BVH file to read"),
};
static const hk_option_spec write_bvh_opts[] = {
    HK_OPTION_OUTPUT("path", NULL, "BVH file to write"),
    HK_OPTION_INT("decimals", "6", 1, 12, "digits after the point for offsets and channels"),
};
static const hk_option_spec retarget_opts[] = {
    HK_OPTION_STRING("map", "auto",
                     "joint-name table: auto|cmu|makehuman|biovision|mixamo or a .tsv path"),
    HK_OPTION_INT("first_frame", "0", 0, 2147483647, "first source frame (0-based)"),
    HK_OPTION_INT("last_frame", "-1", -1, 2147483647, "last source frame, -1 for the last"),
    HK_OPTION_DOUBLE("fps", "0", 0, 1000, "output frame rate (0 keeps the source's)"),
    HK_OPTION_DOUBLE("time_scale", "1", 0.01, 100, "playback duration factor (2 = half speed)"),
    HK_OPTION_ENUM("root_xz", "first", "first|absolute",
                   "first: the clip starts where the skeleton stands; absolute: mocap floor "
                   "position, scaled"),
};

static const hk_stage stages[] = {
    HK_STAGE_READER("read.bvh", "1.0.0", "Biovision BVH motion capture file", read_bvh_opts,
                    HK_SLOT_MOTION, "bvh", run_read_bvh),
    HK_STAGE("write.bvh", "write", "1.0.0", "writes the motion as BVH", write_bvh_opts,
             HK_SLOT_MOTION, 0, run_write_bvh),
    HK_STAGE("motion.retarget", "motion", "1.0.0",
             "mocap motion onto the body's H-Anim skeleton by bone directions", retarget_opts,
             HK_SLOT_MOTION | HK_SLOT_SKELETON, HK_SLOT_MOTION, run_retarget),
};

HK_PLUGIN_DEFINE("hanimkit-motion", "1.0.0", stages)
