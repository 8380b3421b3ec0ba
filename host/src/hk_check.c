/* What the host checks in a body after every stage: counts, index ranges, finite numbers,
 * weight ranges, pose kinds. Each message names the object and the element. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hk_core.h"

static int name_ok(const char *name)
{
    return memchr(name, 0, HK_NAME_MAX) != NULL;
}

static char *check_mesh(const hk_mesh *m, const char *what)
{
    if (!!(m->flags & HK_MESH_NORMALS) != !!m->normals)
        return hk_sprintf("%s: the normals flag and the normals array disagree", what);
    if (!!(m->flags & HK_MESH_COLORS) != !!m->colors)
        return hk_sprintf("%s: the colours flag and the colours array disagree", what);
    if ((m->vertex_count && !m->positions) || (m->triangle_count && !m->triangles))
        return hk_sprintf("%s: an array is missing", what);
    for (size_t i = 0; i < 3 * (size_t)m->vertex_count; i++)
        if (!isfinite(m->positions[i]))
            return hk_sprintf("%s: vertex %zu has a non-finite coordinate (%g)", what, i / 3,
                              m->positions[i]);
    if (m->normals)
        for (size_t i = 0; i < 3 * (size_t)m->vertex_count; i++)
            if (!isfinite(m->normals[i]))
                return hk_sprintf("%s: normal %zu is not finite", what, i / 3);
    for (size_t i = 0; i < 3 * (size_t)m->triangle_count; i++)
        if (m->triangles[i] >= m->vertex_count)
            return hk_sprintf("%s: triangle %zu uses vertex %u, but there are only %u vertices",
                              what, i / 3, m->triangles[i], m->vertex_count);
    return NULL;
}

static char *check_landmarks(const hk_landmarks *l)
{
    for (uint32_t i = 0; i < l->count; i++) {
        const hk_landmark *p = &l->items[i];
        if (!name_ok(p->name) || !name_ok(p->source_name))
            return hk_sprintf("landmark %u: the name is not NUL-terminated", i);
        if (!(p->flags & HK_LANDMARK_PRESENT))
            continue;
        for (int k = 0; k < 3; k++)
            if (!isfinite(p->point[k]))
                return hk_sprintf("landmark %u ('%s'): a coordinate is not finite", i, p->name);
    }
    return NULL;
}

static char *check_skeleton(const hk_skeleton *s)
{
    for (uint32_t i = 0; i < s->joint_count; i++) {
        const hk_joint *j = &s->joints[i];
        if (!name_ok(j->name) || !j->name[0])
            return hk_sprintf("joint %u: the name is empty or not NUL-terminated", i);
        if (i == 0 ? j->parent != -1 : (j->parent < 0 || (uint32_t)j->parent >= i))
            return hk_sprintf("joint %u ('%s'): parent %d; expected -1 for joint 0 and an "
                              "earlier joint otherwise",
                              i, j->name, j->parent);
        for (int k = 0; k < 3; k++)
            if (!isfinite(j->center[k]))
                return hk_sprintf("joint %u ('%s'): the centre is not finite", i, j->name);
        for (uint32_t k = 0; k < i; k++)
            if (!strcmp(s->joints[k].name, j->name))
                return hk_sprintf("joint %u: the name '%s' is used twice", i, j->name);
    }
    return NULL;
}

static char *check_segmentation(const hk_segmentation *g, const hk_body *b)
{
    if (b->mesh && g->vertex_count != b->mesh->vertex_count)
        return hk_sprintf("segmentation: %u vertices, but the mesh has %u", g->vertex_count,
                          b->mesh->vertex_count);
    for (uint32_t i = 0; i < g->segment_count; i++) {
        const hk_segment *s = &g->segments[i];
        if (!name_ok(s->name) || !s->name[0])
            return hk_sprintf("segment %u: the name is empty or not NUL-terminated", i);
        if (s->joint < -1 || (b->skeleton && s->joint >= (int32_t)b->skeleton->joint_count))
            return hk_sprintf("segment %u ('%s'): joint %d is out of range", i, s->name,
                              s->joint);
    }
    for (uint32_t v = 0; v < g->vertex_count; v++)
        if (g->vertex_segment[v] >= g->segment_count)
            return hk_sprintf("segmentation: vertex %u is in segment %u, but there are only %u "
                              "segments",
                              v, g->vertex_segment[v], g->segment_count);
    return NULL;
}

static char *check_weights(const hk_weights *w, const hk_body *b)
{
    if (b->mesh && w->vertex_count != b->mesh->vertex_count)
        return hk_sprintf("weights: %u vertices, but the mesh has %u", w->vertex_count,
                          b->mesh->vertex_count);
    if (b->skeleton && w->joint_count != b->skeleton->joint_count)
        return hk_sprintf("weights: %u joints, but the skeleton has %u", w->joint_count,
                          b->skeleton->joint_count);
    if (w->joint_offset[0] != 0 || w->joint_offset[w->joint_count] != w->entry_count)
        return hk_sprintf("weights: joint_offset must start at 0 and end at entry_count (%u)",
                          w->entry_count);
    float *sum = calloc(w->vertex_count ? w->vertex_count : 1, sizeof *sum);
    if (!sum)
        return hk_sprintf("weights: out of memory while checking");
    char *bad = NULL;
    for (uint32_t j = 0; j < w->joint_count && !bad; j++) {
        uint32_t a = w->joint_offset[j], e = w->joint_offset[j + 1];
        if (a > e || e > w->entry_count) {
            bad = hk_sprintf("weights: joint %u's row [%u,%u) is not ordered", j, a, e);
            break;
        }
        for (uint32_t k = a; k < e; k++) {
            uint32_t v = w->vertex_index[k];
            float x = w->weight[k];
            if (v >= w->vertex_count) {
                bad = hk_sprintf("weights: joint %u names vertex %u, but there are only %u", j, v,
                                 w->vertex_count);
                break;
            }
            if (k > a && v <= w->vertex_index[k - 1]) {
                bad = hk_sprintf("weights: joint %u's vertex indices are not strictly increasing "
                                 "at entry %u",
                                 j, k);
                break;
            }
            if (!isfinite(x) || x < 0.0f || x > 1.0f) {
                bad = hk_sprintf("weights: joint %u vertex %u has weight %g, outside [0,1]", j, v,
                                 (double)x);
                break;
            }
            sum[v] += x;
        }
    }
    for (uint32_t v = 0; v < w->vertex_count && !bad; v++)
        if (fabsf(sum[v] - 1.0f) > 1e-3f)
            bad = hk_sprintf("weights: the weights of vertex %u sum to %g, expected 1", v,
                             (double)sum[v]);
    free(sum);
    return bad;
}

static char *check_motion(const hk_motion *m)
{
    if (!(m->frame_time > 0) || !isfinite(m->frame_time))
        return hk_sprintf("motion: frame time %g; expected a positive number of seconds",
                          m->frame_time);
    uint32_t col = 0;
    for (uint32_t i = 0; i < m->joint_count; i++) {
        const hk_motion_joint *j = &m->joints[i];
        if (!name_ok(j->name) || !j->name[0])
            return hk_sprintf("motion joint %u: the name is empty or not NUL-terminated", i);
        if (i == 0 ? j->parent != -1 : (j->parent < 0 || (uint32_t)j->parent >= i))
            return hk_sprintf("motion joint %u ('%s'): bad parent %d", i, j->name, j->parent);
        if (j->channel_count > HK_MOTION_MAX_CHANNELS || j->first_channel != col)
            return hk_sprintf("motion joint %u ('%s'): channels must follow each other "
                              "(first_channel %u, expected %u)",
                              i, j->name, j->first_channel, col);
        for (uint32_t c = 0; c < j->channel_count; c++)
            if (j->channels[c] > HK_CHANNEL_ZROTATION)
                return hk_sprintf("motion joint %u ('%s'): unknown channel type %u", i, j->name,
                                  j->channels[c]);
        for (int k = 0; k < 3; k++)
            if (!isfinite(j->offset[k]) || !isfinite(j->end_offset[k]))
                return hk_sprintf("motion joint %u ('%s'): offset not finite", i, j->name);
        col += j->channel_count;
    }
    if (col != m->channel_count)
        return hk_sprintf("motion: the joints have %u channels, the frames %u", col,
                          m->channel_count);
    size_t n = (size_t)m->frame_count * m->channel_count;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(m->frames[i]))
            return hk_sprintf("motion: frame %zu channel %zu is not finite", i / m->channel_count,
                              i % m->channel_count);
    return NULL;
}

static char *check_poses(const hk_poses *p, const hk_body *b)
{
    if (!b->skeleton)
        return hk_sprintf("poses: %u poses, but the body has no skeleton", p->pose_count);
    if (p->joint_count != b->skeleton->joint_count)
        return hk_sprintf("poses: %u joints, but the skeleton has %u", p->joint_count,
                          b->skeleton->joint_count);
    if (p->vertex_count && (!b->mesh || p->vertex_count != b->mesh->vertex_count))
        return hk_sprintf("poses: %u posed vertices, but the mesh has %u; expected 0 or the "
                          "mesh's count",
                          p->vertex_count, b->mesh ? b->mesh->vertex_count : 0);
    for (uint32_t i = 0; i < p->pose_count; i++) {
        const hk_pose *q = &p->poses[i];
        if (!name_ok(q->name))
            return hk_sprintf("pose %u: the name is not NUL-terminated", i);
        if (q->kind > HK_POSE_FRAME)
            return hk_sprintf("pose %u ('%s'): unknown kind %u; expected 0..%d (rest, bend, "
                              "twist, frame)",
                              i, q->name, q->kind, HK_POSE_FRAME);
        if (q->joint < -1 || q->joint >= (int32_t)p->joint_count)
            return hk_sprintf("pose %u ('%s'): joint %d; expected -1 or a joint below %u", i,
                              q->name, q->joint, p->joint_count);
        if (!isfinite(q->angle) || !isfinite(q->axis[0]) || !isfinite(q->axis[1]) ||
            !isfinite(q->axis[2]))
            return hk_sprintf("pose %u ('%s'): the angle or axis is not finite", i, q->name);
    }
    size_t nt = (size_t)p->pose_count * p->joint_count * 16;
    for (size_t i = 0; i < nt; i++)
        if (!isfinite(p->joint_transforms[i]))
            return hk_sprintf("poses: pose %zu joint %zu: the transform is not finite",
                              i / ((size_t)p->joint_count * 16), i / 16 % p->joint_count);
    size_t np = (size_t)p->pose_count * p->vertex_count * 3;
    for (size_t i = 0; i < np; i++)
        if (!isfinite(p->positions[i]))
            return hk_sprintf("poses: pose %zu vertex %zu has a non-finite coordinate (%g)",
                              i / ((size_t)p->vertex_count * 3), i / 3 % p->vertex_count,
                              p->positions[i]);
    return NULL;
}

char *hk_body_check(const hk_body *b)
{
    char *bad = NULL;
    if (!bad && b->mesh)
        bad = check_mesh(b->mesh, "mesh");
    if (!bad && b->reference)
        bad = check_mesh(b->reference, "reference mesh");
    if (!bad && b->landmarks)
        bad = check_landmarks(b->landmarks);
    if (!bad && b->skeleton)
        bad = check_skeleton(b->skeleton);
    if (!bad && b->segmentation)
        bad = check_segmentation(b->segmentation, b);
    if (!bad && b->weights)
        bad = check_weights(b->weights, b);
    if (!bad && b->motion)
        bad = check_motion(b->motion);
    if (!bad && b->poses)
        bad = check_poses(b->poses, b);
    return bad;
}
