/* hanimkit-x3d: read.x3d, the H-Anim humanoid of an X3D file as export.x3d writes it (see
 * README.md); the parsing is hk_x3d.c. */
#include "hk_x3d.h"

#include <hanimkit/hanimkit_plugin.h>

#include <stdio.h>
#include <string.h>

static hk_status read_x3d(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const char *path = host->opt_string(ctx, "path");
    hkp_x3d_humanoid h;
    hkp_diag dg = {"", NULL, NULL};
    int rc = hkp_x3d_read(path, NULL, 0, &h, &dg);
    if (rc) {
        hkp_x3d_free(&h);
        HK_FAIL(host, ctx, rc == -2 ? HK_ERR_NOMEM : HK_ERR_INPUT, "%s", dg.err);
    }
    hk_mesh *m = host->mesh_new(ctx, h.vertex_count, h.triangle_count,
                                h.colors ? HK_MESH_COLORS : 0);
    hk_skeleton *s = host->skeleton_new(ctx, h.joint_count);
    hk_landmarks *L = host->landmarks_new(ctx, h.site_count);
    hk_weights *W =
        h.entry_count ? host->weights_new(ctx, h.joint_count, h.vertex_count, h.entry_count)
                      : NULL;
    if (!m || !s || !L || (h.entry_count && !W)) {
        hkp_x3d_free(&h);
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "%s: out of memory for the humanoid", path);
    }
    memcpy(m->positions, h.positions, 3 * (size_t)h.vertex_count * sizeof(double));
    memcpy(m->triangles, h.triangles, 3 * (size_t)h.triangle_count * sizeof(uint32_t));
    if (h.colors)
        memcpy(m->colors, h.colors, 3 * (size_t)h.vertex_count);
    s->loa = h.loa;
    for (uint32_t j = 0; j < h.joint_count; j++) {
        memcpy(s->joints[j].name, h.joint_names[j], HK_NAME_MAX);
        s->joints[j].parent = h.joint_parents[j];
        memcpy(s->joints[j].center, h.joint_centers + 3 * (size_t)j, 3 * sizeof(double));
    }
    for (uint32_t i = 0; i < h.site_count; i++) {
        hk_landmark *l = L->items + i;
        memcpy(l->name, h.site_names[i], HK_NAME_MAX);
        memcpy(l->source_name, h.site_sources[i], HK_NAME_MAX);
        memcpy(l->point, h.site_points + 3 * (size_t)i, 3 * sizeof(double));
        l->flags = HK_LANDMARK_PRESENT;
    }
    if (W) {
        uint32_t off = 0;
        for (uint32_t j = 0; j < h.joint_count; j++) {
            W->joint_offset[j] = off;
            off += h.joint_entries[j];
        }
        W->joint_offset[h.joint_count] = off;
        memcpy(W->vertex_index, h.entry_vertex, h.entry_count * sizeof(uint32_t));
        memcpy(W->weight, h.entry_weight, h.entry_count * sizeof(float));
        body->weights = W;
    }
    body->mesh = m;
    body->skeleton = s;
    body->landmarks = L;
    if (h.animation != HK_X3D_ANIM_NONE) {
        char buf[64];
        host->meta_set(ctx, "x3d.animation",
                       h.animation == HK_X3D_ANIM_INTERPOLATORS ? "interpolators"
                                                                : "hanim_motion");
        snprintf(buf, sizeof buf, "%.6g", h.animation_s);
        host->meta_set(ctx, "x3d.animation_s", buf);
        snprintf(buf, sizeof buf, "%.0f", h.animation_keys);
        host->meta_set(ctx, "x3d.animation_keys", buf);
    }
    host->meta_set(ctx, "units.mesh", "m");
    host->meta_set(ctx, "units.landmarks", "m");
    host->meta_set(ctx, "frame", "hanim");
    host->log(ctx, HK_LOG_INFO,
              "%s: %u vertices, %u triangles, %u joints, %u sites, %u weights", path,
              h.vertex_count, h.triangle_count, h.joint_count, h.site_count, h.entry_count);
    hkp_x3d_free(&h);
    return HK_OK;
}

static const hk_option_spec read_opts[] = {
    HK_OPTION_PATH("path", NULL, "the X3D file (an H-Anim humanoid as export.x3d writes it)"),
};

static const hk_stage stages[] = {
    HK_STAGE_READER("read.x3d", "1.0.0",
                    "the H-Anim humanoid of an X3D file: skin mesh and colours, joints, sites as "
                    "landmarks, skin weights, animation length",
                    read_opts, HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_LANDMARKS, "x3d",
                    read_x3d),
};

HK_PLUGIN_DEFINE("hanimkit-x3d", "1.0.0", stages)
