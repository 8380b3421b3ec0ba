/* The humanoid model of the exporters (see hk_model.h). */
#include "hk_model.h"

#include "hk_geom.h"
#include "hk_normals.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void hkp_model_free(hkp_model *x)
{
    free(x->skin_offset);
    free(x->skin_vertex);
    free(x->skin_weight);
    free(x->normals);
    free(x->sites);
    free(x->tri_joint);
    free(x->joint_tri_offset);
    free(x->joint_tris);
    if (x->has_anim)
        hkp_anim_free(&x->anim);
    memset(x, 0, sizeof *x);
}

/* Skin from the weights, else rigid from the segmentation, else everything on the root. */
static int model_skin(hkp_model *x, const hkp_export_input *in)
{
    uint32_t J = x->joint_count, V = x->vertex_count;
    x->skin_offset = calloc((size_t)J + 1, sizeof *x->skin_offset);
    if (!x->skin_offset)
        return -1;
    if (in->weights) {
        const hk_weights *w = in->weights;
        uint32_t E = w->entry_count;
        x->skin_vertex = malloc((E ? E : 1) * sizeof *x->skin_vertex);
        x->skin_weight = malloc((E ? E : 1) * sizeof *x->skin_weight);
        if (!x->skin_vertex || !x->skin_weight)
            return -1;
        memcpy(x->skin_offset, w->joint_offset, ((size_t)J + 1) * sizeof *x->skin_offset);
        memcpy(x->skin_vertex, w->vertex_index, E * sizeof *x->skin_vertex);
        memcpy(x->skin_weight, w->weight, E * sizeof *x->skin_weight);
        return 0;
    }
    x->skin_vertex = malloc((V ? V : 1) * sizeof *x->skin_vertex);
    x->skin_weight = malloc((V ? V : 1) * sizeof *x->skin_weight);
    uint32_t *jv = malloc((V ? V : 1) * sizeof *jv);
    uint32_t *fill = calloc((size_t)J, sizeof *fill);
    if (!x->skin_vertex || !x->skin_weight || !jv || !fill) {
        free(jv);
        free(fill);
        return -1;
    }
    for (uint32_t v = 0; v < V; v++) {
        int j = in->seg ? in->seg->segments[in->seg->vertex_segment[v]].joint : 0;
        jv[v] = j >= 0 && (uint32_t)j < J ? (uint32_t)j : 0;
        x->skin_offset[jv[v] + 1]++;
    }
    for (uint32_t j = 0; j < J; j++)
        x->skin_offset[j + 1] += x->skin_offset[j];
    for (uint32_t v = 0; v < V; v++) {
        uint32_t at = x->skin_offset[jv[v]] + fill[jv[v]]++;
        x->skin_vertex[at] = v;
        x->skin_weight[at] = 1.0f;
    }
    free(fill);
    free(jv);
    return 0;
}

static int model_normals(hkp_model *x, const hk_mesh *m)
{
    uint32_t V = x->vertex_count;
    x->normals = calloc(3 * (size_t)(V ? V : 1), sizeof *x->normals);
    if (!x->normals)
        return -1;
    if (m->normals && (m->flags & HK_MESH_NORMALS)) {
        memcpy(x->normals, m->normals, 3 * (size_t)V * sizeof(float));
        return 0;
    }
    static const double up[3] = {0, 1, 0};
    return hkp_vertex_normals(m->positions, V, m->triangles, m->triangle_count, up, x->normals)
               ? -1
               : 0;
}

static int model_segments(hkp_model *x, const hkp_export_input *in)
{
    uint32_t V = x->vertex_count, T = x->triangle_count, J = x->joint_count;
    uint32_t *vj = malloc((V ? V : 1) * sizeof *vj);
    float *best = NULL;
    x->tri_joint = malloc((T ? T : 1) * sizeof *x->tri_joint);
    x->joint_tri_offset = calloc((size_t)J + 1, sizeof *x->joint_tri_offset);
    x->joint_tris = malloc((T ? T : 1) * sizeof *x->joint_tris);
    if (!vj || !x->tri_joint || !x->joint_tri_offset || !x->joint_tris)
        goto fail;
    if (in->seg) {
        for (uint32_t v = 0; v < V; v++) {
            int j = in->seg->segments[in->seg->vertex_segment[v]].joint;
            vj[v] = j >= 0 && (uint32_t)j < J ? (uint32_t)j : 0;
        }
    } else {
        if (!(best = calloc(V ? V : 1, sizeof *best)))
            goto fail;
        memset(vj, 0, (V ? V : 1) * sizeof *vj);
        for (uint32_t j = 0; j < J; j++)
            for (uint32_t k = x->skin_offset[j]; k < x->skin_offset[j + 1]; k++)
                if (x->skin_weight[k] > best[x->skin_vertex[k]]) {
                    best[x->skin_vertex[k]] = x->skin_weight[k];
                    vj[x->skin_vertex[k]] = j;
                }
    }
    for (uint32_t t = 0; t < T; t++) {
        const uint32_t *c = x->mesh->triangles + 3 * (size_t)t;
        uint32_t a = vj[c[0]], b = vj[c[1]], d = vj[c[2]];
        x->tri_joint[t] = (b == d) ? b : a;
        x->joint_tri_offset[x->tri_joint[t] + 1]++;
    }
    for (uint32_t j = 0; j < J; j++)
        x->joint_tri_offset[j + 1] += x->joint_tri_offset[j];
    free(vj);
    vj = calloc((size_t)J + 1, sizeof *vj); /* fill count per joint */
    if (!vj)
        goto fail;
    for (uint32_t t = 0; t < T; t++) {
        uint32_t j = x->tri_joint[t];
        x->joint_tris[x->joint_tri_offset[j] + vj[j]++] = t;
    }
    free(vj);
    free(best);
    return 0;
fail:
    free(vj);
    free(best);
    return -1;
}

/* Sites: the standard segment when the skeleton has it, else the segment of the nearest
 * vertex, else the nearest joint's. */
static int model_sites(hkp_model *x, const hkp_export_input *in)
{
    const hk_landmarks *L = in->landmarks;
    const hk_mesh *m = in->mesh;
    const hk_skeleton *sk = in->skel;
    uint32_t J = x->joint_count, V = x->vertex_count;
    if (!L || !L->count)
        return 0;
    x->sites = malloc(L->count * sizeof *x->sites);
    if (!x->sites)
        return -1;
    for (uint32_t i = 0; i < L->count; i++) {
        const hk_landmark *l = &L->items[i];
        if (!(l->flags & HK_LANDMARK_PRESENT) || (l->flags & HK_LANDMARK_DUPLICATE) || !l->name[0])
            continue;
        hkp_model_site *s = &x->sites[x->site_count];
        int sj = -1;
        const char *seg = NULL;
        hkp_hanim_site_for(l->name, s->name, HK_NAME_MAX, &seg);
        for (uint32_t j = 0; j < J && seg; j++) {
            int t = hkp_hanim_joint_index(sk->joints[j].name);
            if (t >= 0 && !strcmp(hkp_hanim_joints[t].segment, seg))
                sj = (int)j;
        }
        if (sj < 0 && in->seg && V) {
            uint32_t bv = 0;
            double bd = INFINITY;
            for (uint32_t v = 0; v < V; v++) {
                double d = hkp_v3_dist2(m->positions + 3 * (size_t)v, l->point);
                if (d < bd) {
                    bd = d;
                    bv = v;
                }
            }
            sj = in->seg->segments[in->seg->vertex_segment[bv]].joint;
        } else if (sj < 0) {
            double bd = INFINITY;
            for (uint32_t j = 0; j < J; j++) {
                double d = hkp_v3_dist2(sk->joints[j].center, l->point);
                if (d < bd) {
                    bd = d;
                    sj = (int)j;
                }
            }
        }
        if (sj < 0)
            continue;
        s->landmark = i;
        s->joint = (uint32_t)sj;
        s->caesar = l->name;
        hkp_v3_copy(s->point, l->point);
        x->site_count++;
    }
    return 0;
}

static void view_set(hkp_model_view *v, const char *name, const double pos[3],
                     const double center[3], double yaw, double fov, int follow)
{
    snprintf(v->name, sizeof v->name, "%s", name);
    hkp_v3_copy(v->position, pos);
    hkp_v3_copy(v->center, center);
    /* about +Y: the default view looks along -Z */
    hkp_v3_set(v->orientation, 0, 1, 0);
    v->orientation[3] = yaw;
    v->fov = fov;
    v->follow = follow;
}

/* Front, side (the subject's left) and back, looking at the bounding box's centre from far
 * enough that its height fills 80 % of a vertical field of view of 45 degrees at the centre
 * (the silhouette is near the centre plane, not at the box's face: a side view from the box's
 * face would shrink the body by the arm span); with a motion, a front view that rides on
 * humanoid_root's translation, placed relative to the root's rest centre. */
static void model_views(hkp_model *x)
{
    const double fov = 0.785398163397448, fill = 0.8;
    double c[3], ext[3];
    for (int k = 0; k < 3; k++) {
        c[k] = 0.5 * (x->bbox_min[k] + x->bbox_max[k]);
        ext[k] = x->bbox_max[k] - x->bbox_min[k];
    }
    double h = ext[1] > 0 ? ext[1] : 1.0;
    double d = h / (2.0 * fill * tan(0.5 * fov));
    double p[3];
    hkp_v3_set(p, c[0], c[1], c[2] + d);
    view_set(&x->views[x->view_count++], "Front", p, c, 0, fov, 0);
    hkp_v3_set(p, c[0] + d, c[1], c[2]);
    view_set(&x->views[x->view_count++], "Side", p, c, 0.5 * 3.14159265358979323846, fov, 0);
    hkp_v3_set(p, c[0], c[1], c[2] - d);
    view_set(&x->views[x->view_count++], "Back", p, c, 3.14159265358979323846, fov, 0);
    if (x->has_anim) {
        const double *r = x->joints[0].center;
        double rc[3], rp[3];
        /* relative to the root's rest centre; the root's translation track moves it */
        hkp_v3_sub(rc, c, r);
        hkp_v3_set(rp, rc[0], rc[1], rc[2] + d);
        view_set(&x->views[x->view_count++], "Follow", rp, rc, 0, fov, 1);
    }
}

hk_status hkp_model_build(hkp_model *x, const hkp_export_input *in, hkp_diag *diag)
{
    memset(x, 0, sizeof *x);
    x->in = in;
    x->mesh = in->mesh;
    const hk_mesh *m = in->mesh;
    const hk_skeleton *sk = in->skel;
    x->joint_count = sk->joint_count;
    x->vertex_count = m->vertex_count;
    x->triangle_count = m->triangle_count;
    x->loa = sk->loa;
    uint32_t J = x->joint_count;
    if (J == 0 || J > HK_HANIM_MAX_JOINTS * 4) {
        return hkp_fail(diag, HK_ERR_INPUT, "the skeleton has %u joints (expected 1..%d)", J,
                        HK_HANIM_MAX_JOINTS * 4);
    }
    for (uint32_t j = 0; j < J; j++) {
        hkp_model_joint *o = &x->joints[j];
        const hk_joint *k = &sk->joints[j];
        int t = hkp_hanim_joint_index(k->name);
        o->name = k->name;
        o->name11 = t >= 0 ? hkp_hanim_joints[t].name11 : k->name;
        o->segment = t >= 0 ? hkp_hanim_joints[t].segment : k->name;
        o->segment11 = t >= 0 ? hkp_hanim_joints[t].segment11 : k->name;
        o->parent = k->parent;
        hkp_v3_copy(o->center, k->center);
    }
    for (int k = 0; k < 3; k++) {
        x->bbox_min[k] = m->vertex_count ? INFINITY : 0;
        x->bbox_max[k] = m->vertex_count ? -INFINITY : 0;
    }
    for (uint32_t v = 0; v < m->vertex_count; v++)
        for (int k = 0; k < 3; k++) {
            double p = m->positions[3 * (size_t)v + k];
            x->bbox_min[k] = p < x->bbox_min[k] ? p : x->bbox_min[k];
            x->bbox_max[k] = p > x->bbox_max[k] ? p : x->bbox_max[k];
        }
    if (model_skin(x, in) || model_normals(x, m) || model_sites(x, in) ||
        model_segments(x, in))
        goto nomem;
    if (in->motion && in->anim != HK_ANIM_NONE) {
        if (hkp_anim_build(&x->anim, in->motion)) {
            hkp_errf(diag, "the motion cannot be written (no frames, joints or time step, "
                     "bad channels, or out of memory)");
            hkp_model_free(x);
            return HK_ERR_INPUT;
        }
        x->has_anim = 1;
        for (uint32_t t = 0; t < x->anim.track_count; t++)
            for (uint32_t j = 0; j < J; j++)
                if (!strcmp(x->anim.tracks[t].name, x->joints[j].name))
                    x->anim.tracks[t].joint = (int)j;
    }
    model_views(x);
    return HK_OK;
nomem:
    hkp_model_free(x);
    return hkp_fail(diag, HK_ERR_NOMEM, "out of memory for the export model");
}
