/* export.gltf writer (see hk_gltf.h). */
#include "hk_gltf.h"

#include "hk_geom.h"
#include "hk_vweights.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum {
    GL_BYTE = 5120,
    GL_UNSIGNED_BYTE = 5121,
    GL_UNSIGNED_SHORT = 5123,
    GL_UNSIGNED_INT = 5125,
    GL_FLOAT = 5126,
    GL_ARRAY_BUFFER = 34962,
    GL_ELEMENT_ARRAY_BUFFER = 34963
};

typedef struct gl_view {
    size_t offset, length;
    uint32_t stride; /* 0: tightly packed */
    int target;      /* 0: none */
} gl_view;

typedef struct gl_accessor {
    uint32_t view, count;
    int ctype, normalized, ncomp;
    const char *type;
    int minmax;
    double min[4], max[4];
} gl_accessor;

typedef struct gl_state {
    hkp_gltf_out *out;
    gl_view *views;
    uint32_t view_count, view_cap;
    gl_accessor *acc;
    uint32_t acc_count, acc_cap;
    int failed;
} gl_state;

/* Appends n bytes to the binary buffer at a 4-byte boundary; returns the offset. */
static size_t bin_add(gl_state *g, const void *data, size_t n)
{
    hkp_gltf_out *o = g->out;
    size_t at = (o->bin_len + 3) & ~(size_t)3;
    if (at + n > o->bin_cap) {
        size_t cap = o->bin_cap ? o->bin_cap : 1 << 16;
        while (at + n > cap)
            cap *= 2;
        unsigned char *nb = realloc(o->bin, cap);
        if (!nb) {
            g->failed = 1;
            return 0;
        }
        o->bin = nb;
        o->bin_cap = cap;
    }
    memset(o->bin + o->bin_len, 0, at - o->bin_len);
    if (n)
        memcpy(o->bin + at, data, n);
    o->bin_len = at + n;
    return at;
}

/* Room for one more item in a growing array; 0, or -1 (and g->failed) on no memory. */
static int grow(gl_state *g, void **items, uint32_t *cap, uint32_t count, size_t size)
{
    if (count < *cap)
        return 0;
    uint32_t nc = *cap ? 2 * *cap : 32;
    void *n = realloc(*items, nc * size);
    if (!n) {
        g->failed = 1;
        return -1;
    }
    *items = n;
    *cap = nc;
    return 0;
}

static uint32_t view_add(gl_state *g, const void *data, size_t n, uint32_t stride, int target)
{
    if (grow(g, (void **)&g->views, &g->view_cap, g->view_count, sizeof *g->views))
        return 0;
    gl_view *v = &g->views[g->view_count];
    v->offset = bin_add(g, data, n);
    v->length = n;
    v->stride = stride;
    v->target = target;
    return g->view_count++;
}

static uint32_t acc_add(gl_state *g, uint32_t view, uint32_t count, int ctype, int normalized,
                        const char *type, int ncomp)
{
    if (grow(g, (void **)&g->acc, &g->acc_cap, g->acc_count, sizeof *g->acc))
        return 0;
    gl_accessor *a = &g->acc[g->acc_count];
    memset(a, 0, sizeof *a);
    a->view = view;
    a->count = count;
    a->ctype = ctype;
    a->normalized = normalized;
    a->type = type;
    a->ncomp = ncomp;
    return g->acc_count++;
}

/* A float accessor over its own view, with min/max of the stored (float) values. */
static uint32_t acc_float(gl_state *g, const float *data, uint32_t count, int ncomp,
                          const char *type, int target, int minmax)
{
    uint32_t v = view_add(g, data, (size_t)count * ncomp * sizeof(float), 0, target);
    uint32_t a = acc_add(g, v, count, GL_FLOAT, 0, type, ncomp);
    if (g->failed || !minmax)
        return a;
    gl_accessor *A = &g->acc[a];
    A->minmax = 1;
    for (int k = 0; k < ncomp; k++) {
        A->min[k] = count ? INFINITY : 0;
        A->max[k] = count ? -INFINITY : 0;
    }
    for (uint32_t i = 0; i < count; i++)
        for (int k = 0; k < ncomp; k++) {
            double x = data[(size_t)i * ncomp + k];
            A->min[k] = x < A->min[k] ? x : A->min[k];
            A->max[k] = x > A->max[k] ? x : A->max[k];
        }
    return a;
}

/* The 4 largest are kept and rescaled, then largest-remainder rounding (see hk_gltf.h). */
/* One sampler (channels = 0) or channel of the animation; sampler i drives channel i. */
static void gl_anim_entry(hkp_jsonw *js, int channels, uint32_t input, uint32_t output,
                          uint32_t sampler, uint32_t node, const char *path)
{
    hkp_jsonw_begin_object(js);
    if (!channels) {
        hkp_jsonw_kv_uint(js, "input", input);
        hkp_jsonw_kv_string(js, "interpolation", "LINEAR");
        hkp_jsonw_kv_uint(js, "output", output);
    } else {
        hkp_jsonw_kv_uint(js, "sampler", sampler);
        hkp_jsonw_key(js, "target");
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_uint(js, "node", node);
        hkp_jsonw_kv_string(js, "path", path);
        hkp_jsonw_end_object(js);
    }
    hkp_jsonw_end_object(js);
}

/* The animation's "samplers" (channels = 0) or "channels", both in one order: per track its
 * rotation, then its translation, where sampled (accessor + 1, 0: none); last, when follow is
 * an accessor + 1, the view rig's translation (no rotation: the view stays level). */
static void gl_anim_list(hkp_jsonw *js, int channels, const hkp_anim *an, uint32_t a_time,
                         const uint32_t *a_rot, const uint32_t *a_tra, uint32_t follow,
                         uint32_t n_rig)
{
    uint32_t ns = 0;
    hkp_jsonw_key(js, channels ? "channels" : "samplers");
    hkp_jsonw_begin_array(js);
    for (uint32_t t = 0; t < an->track_count; t++)
        for (int r = 0; r < 2; r++) {
            uint32_t a = r ? a_tra[t] : a_rot[t];
            if (a)
                gl_anim_entry(js, channels, a_time, a - 1, ns++, (uint32_t)an->tracks[t].joint,
                              r ? "translation" : "rotation");
        }
    if (follow)
        gl_anim_entry(js, channels, a_time, follow - 1, ns, n_rig, "translation");
    hkp_jsonw_end_array(js);
}

int hkp_gltf_skin(const hkp_model *md, int bits, void *joints, void *weights, hkp_gltf_out *out)
{
    uint32_t V = md->vertex_count, J = md->joint_count;
    /* the model's joint rows as an hk_weights view, turned per vertex */
    hk_weights rows = {sizeof rows, J, V, md->skin_offset[J], md->skin_offset,
                       md->skin_vertex, md->skin_weight};
    hkp_vweights pv;
    if (hkp_vweights_build(&rows, &pv))
        return -1;
    uint32_t *cnt = pv.offset, *vj = pv.joint;
    double *vw = pv.weight;
    for (uint32_t v = 0; v < V; v++) {
        uint32_t n = 0;
        for (uint32_t k = cnt[v]; k < cnt[v + 1]; k++)
            n += vw[k] > 0;
        if (n > out->max_influences)
            out->max_influences = n;
        out->vertices_over_4 += n > 4;
    }
    const double full = bits == 8 ? 255.0 : 65535.0;
    for (uint32_t v = 0; v < V; v++) {
        uint32_t b = cnt[v], e = cnt[v + 1];
        /* largest first (insertion sort: a handful of entries) */
        for (uint32_t i = b + 1; i < e; i++)
            for (uint32_t k = i; k > b && vw[k] > vw[k - 1]; k--) {
                double tw = vw[k];
                vw[k] = vw[k - 1];
                vw[k - 1] = tw;
                uint32_t tj = vj[k];
                vj[k] = vj[k - 1];
                vj[k - 1] = tj;
            }
        uint32_t m = e - b < 4 ? e - b : 4;
        double sum = 0, q[4], fr[4];
        uint32_t qi[4] = {0, 0, 0, 0}, jj[4] = {0, 0, 0, 0};
        for (uint32_t i = 0; i < m; i++)
            sum += vw[b + i];
        if (!(sum > 0)) {
            m = 1;
            qi[0] = (uint32_t)full; /* no weight: on the root */
        } else {
            uint32_t total = 0;
            for (uint32_t i = 0; i < m; i++) {
                q[i] = vw[b + i] / sum * full;
                qi[i] = (uint32_t)floor(q[i]);
                fr[i] = q[i] - qi[i];
                total += qi[i];
                jj[i] = vj[b + i];
            }
            while (total < (uint32_t)full) {
                uint32_t best = 0;
                for (uint32_t i = 1; i < m; i++)
                    if (fr[i] > fr[best])
                        best = i;
                qi[best]++;
                fr[best] = -1;
                total++;
            }
        }
        for (uint32_t i = 0; i < 4; i++) {
            uint32_t w = i < m ? qi[i] : 0, jn = w ? jj[i] : 0;
            if (bits == 8) {
                ((unsigned char *)weights)[4 * (size_t)v + i] = (unsigned char)w;
            } else {
                ((uint16_t *)weights)[4 * (size_t)v + i] = (uint16_t)w;
            }
            if (J <= 256)
                ((unsigned char *)joints)[4 * (size_t)v + i] = (unsigned char)jn;
            else
                ((uint16_t *)joints)[4 * (size_t)v + i] = (uint16_t)jn;
        }
    }
    hkp_vweights_free(&pv);
    return 0;
}

static void json_vec(hkp_jsonw *j, const char *key, const double *v, int n)
{
    hkp_jsonw_key(j, key);
    hkp_jsonw_begin_array(j);
    for (int k = 0; k < n; k++)
        hkp_jsonw_number(j, v[k]);
    hkp_jsonw_end_array(j);
}

/* glTF quaternions are {x, y, z, w}. */
static void quat_xyzw_from_axis_angle(double r[4], const double aa[4])
{
    double s = sin(0.5 * aa[3]);
    r[0] = aa[0] * s;
    r[1] = aa[1] * s;
    r[2] = aa[2] * s;
    r[3] = cos(0.5 * aa[3]);
}

hk_status hkp_gltf_build(const hkp_model *md, const hkp_gltf_opts *o, hkp_gltf_out *out,
                        hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    hkp_jsonw_init(&out->json);
    gl_state g = {out, NULL, 0, 0, NULL, 0, 0, 0};
    const hk_mesh *m = md->mesh;
    uint32_t V = md->vertex_count, T = md->triangle_count, J = md->joint_count;
    int bits = o->weight_bits == 8 ? 8 : 16;
    float *fbuf = NULL;
    void *jbuf = NULL, *wbuf = NULL;
    size_t big = (size_t)(V ? V : 1) * 4;
    if (md->has_anim && (size_t)md->anim.frame_count * 4 > big)
        big = (size_t)md->anim.frame_count * 4;
    if (16 * (size_t)J > big)
        big = 16 * (size_t)J;
    fbuf = malloc(big * sizeof *fbuf);
    jbuf = malloc((size_t)(V ? V : 1) * 4 * (J <= 256 ? 1 : 2));
    wbuf = malloc((size_t)(V ? V : 1) * 4 * (bits == 8 ? 1 : 2));
    if (!fbuf || !jbuf || !wbuf)
        goto nomem;

    /* ---- the mesh's attributes ---- */
    for (size_t i = 0; i < 3 * (size_t)V; i++)
        fbuf[i] = (float)m->positions[i];
    uint32_t a_pos = acc_float(&g, fbuf, V, 3, "VEC3", GL_ARRAY_BUFFER, 1);
    for (uint32_t v = 0; v < V; v++) {
        /* unit length as float, as the validator checks */
        double nn[3] = {md->normals[3 * (size_t)v], md->normals[3 * (size_t)v + 1],
                        md->normals[3 * (size_t)v + 2]};
        if (!(hkp_v3_normalize(nn) > 0))
            hkp_v3_set(nn, 0, 1, 0);
        for (int k = 0; k < 3; k++) {
            if (o->byte_normals) /* 4-byte stride: vertex attributes are 4-byte aligned */
                ((signed char *)fbuf)[4 * (size_t)v + k] = (signed char)lrint(127.0 * nn[k]);
            else
                fbuf[3 * (size_t)v + k] = (float)nn[k];
        }
        if (o->byte_normals)
            ((signed char *)fbuf)[4 * (size_t)v + 3] = 0;
    }
    uint32_t a_nrm;
    if (o->byte_normals) {
        uint32_t vn = view_add(&g, fbuf, 4 * (size_t)V, 4, GL_ARRAY_BUFFER);
        a_nrm = acc_add(&g, vn, V, GL_BYTE, 1, "VEC3", 3);
    } else {
        a_nrm = acc_float(&g, fbuf, V, 3, "VEC3", GL_ARRAY_BUFFER, 0);
    }
    int has_color = m->colors && (m->flags & HK_MESH_COLORS);
    uint32_t a_col = 0;
    if (has_color) {
        /* RGB bytes, each vertex on a 4-byte stride as vertex attributes must be aligned */
        unsigned char *c = (unsigned char *)fbuf;
        for (uint32_t v = 0; v < V; v++) {
            c[4 * (size_t)v] = m->colors[3 * (size_t)v];
            c[4 * (size_t)v + 1] = m->colors[3 * (size_t)v + 1];
            c[4 * (size_t)v + 2] = m->colors[3 * (size_t)v + 2];
            c[4 * (size_t)v + 3] = 0;
        }
        uint32_t vw = view_add(&g, c, 4 * (size_t)V, 4, GL_ARRAY_BUFFER);
        a_col = acc_add(&g, vw, V, GL_UNSIGNED_BYTE, 1, "VEC3", 3);
    }
    uint32_t a_fb = 0, n_fb = 0;
    for (uint32_t v = 0; o->fallback && v < V; v++)
        n_fb += o->fallback[v] != 0;
    if (n_fb) {
        for (uint32_t v = 0; v < V; v++)
            fbuf[v] = o->fallback[v] ? 1.0f : 0.0f;
        a_fb = acc_float(&g, fbuf, V, 1, "SCALAR", GL_ARRAY_BUFFER, 0);
    }
    if (hkp_gltf_skin(md, bits, jbuf, wbuf, out))
        goto nomem;
    uint32_t vj = view_add(&g, jbuf, (size_t)V * 4 * (J <= 256 ? 1 : 2), 0, GL_ARRAY_BUFFER);
    uint32_t a_jnt = acc_add(&g, vj, V, J <= 256 ? GL_UNSIGNED_BYTE : GL_UNSIGNED_SHORT, 0,
                             "VEC4", 4);
    uint32_t vwt = view_add(&g, wbuf, (size_t)V * 4 * (bits == 8 ? 1 : 2), 0, GL_ARRAY_BUFFER);
    uint32_t a_wgt =
        acc_add(&g, vwt, V, bits == 8 ? GL_UNSIGNED_BYTE : GL_UNSIGNED_SHORT, 1, "VEC4", 4);
    uint32_t a_idx;
    if (V <= 65535) {
        uint16_t *ib = malloc((3 * (size_t)T + 1) * sizeof *ib);
        if (!ib)
            goto nomem;
        for (size_t i = 0; i < 3 * (size_t)T; i++)
            ib[i] = (uint16_t)m->triangles[i];
        uint32_t vi = view_add(&g, ib, 3 * (size_t)T * sizeof *ib, 0, GL_ELEMENT_ARRAY_BUFFER);
        free(ib);
        a_idx = acc_add(&g, vi, 3 * T, GL_UNSIGNED_SHORT, 0, "SCALAR", 1);
    } else {
        uint32_t vi = view_add(&g, m->triangles, 3 * (size_t)T * sizeof(uint32_t), 0,
                               GL_ELEMENT_ARRAY_BUFFER);
        a_idx = acc_add(&g, vi, 3 * T, GL_UNSIGNED_INT, 0, "SCALAR", 1);
    }
    /* inverse bind matrices: joints have no rest rotation, so each is a translation by -centre
     * (column-major) */
    for (uint32_t j = 0; j < J; j++) {
        float *M = fbuf + 16 * (size_t)j;
        memset(M, 0, 16 * sizeof *M);
        M[0] = M[5] = M[10] = M[15] = 1;
        for (int k = 0; k < 3; k++)
            M[12 + k] = (float)-md->joints[j].center[k];
    }
    uint32_t a_ibm = acc_float(&g, fbuf, J, 16, "MAT4", 0, 0);

    /* ---- animation data ---- */
    const hkp_anim *an = md->has_anim ? &md->anim : NULL;
    uint32_t a_time = 0, *a_rot = NULL, *a_tra = NULL;
    int root = -1;
    for (uint32_t j = 0; j < J && root < 0; j++)
        if (md->joints[j].parent < 0)
            root = (int)j;
    int root_track = -1;
    if (an) {
        a_rot = calloc(an->track_count + 1, sizeof *a_rot);
        a_tra = calloc(an->track_count + 1, sizeof *a_tra);
        if (!a_rot || !a_tra) {
            free(a_rot);
            free(a_tra);
            goto nomem;
        }
        uint32_t F = an->frame_count;
        for (uint32_t f = 0; f < F; f++)
            fbuf[f] = (float)(f * an->frame_time);
        a_time = acc_float(&g, fbuf, F, 1, "SCALAR", 0, 1);
        for (uint32_t t = 0; t < an->track_count; t++) {
            const hkp_anim_track *tr = &an->tracks[t];
            if (tr->joint < 0)
                continue;
            if (tr->joint == root)
                root_track = (int)t;
            if (tr->rotation) {
                double prev[4] = {0, 0, 0, 1};
                for (uint32_t f = 0; f < F; f++) {
                    const double *q = tr->rotation + 4 * (size_t)f; /* w x y z */
                    double r[4] = {q[1], q[2], q[3], q[0]};
                    double len = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
                    double d = 0;
                    for (int k = 0; k < 4; k++) {
                        r[k] /= len > 0 ? len : 1;
                        d += r[k] * prev[k];
                    }
                    /* the same hemisphere as the previous key, so LINEAR takes the short way */
                    if (d < 0)
                        for (int k = 0; k < 4; k++)
                            r[k] = -r[k];
                    for (int k = 0; k < 4; k++) {
                        prev[k] = r[k];
                        fbuf[4 * (size_t)f + k] = (float)r[k];
                    }
                }
                a_rot[t] = acc_float(&g, fbuf, F, 4, "VEC4", 0, 0) + 1;
            }
            if (tr->translation) {
                const hkp_model_joint *mj = &md->joints[tr->joint];
                double rest[3];
                if (mj->parent >= 0)
                    hkp_v3_sub(rest, mj->center, md->joints[mj->parent].center);
                else
                    hkp_v3_copy(rest, mj->center);
                for (uint32_t f = 0; f < F; f++)
                    for (int k = 0; k < 3; k++)
                        fbuf[3 * (size_t)f + k] =
                            (float)(rest[k] + tr->translation[3 * (size_t)f + k]);
                a_tra[t] = acc_float(&g, fbuf, F, 3, "VEC3", 0, 0) + 1;
            }
        }
    }
    if (g.failed) {
        free(a_rot);
        free(a_tra);
        goto nomem;
    }

    /* ---- the JSON ---- */
    hkp_jsonw *js = &out->json;
    hkp_jsonw_begin_object(js);
    hkp_jsonw_key(js, "asset");
    hkp_jsonw_begin_object(js);
    hkp_jsonw_kv_string(js, "version", "2.0");
    hkp_jsonw_kv_string(js, "generator", "hanimkit export.gltf");
    hkp_jsonw_key(js, "extras");
    hkp_jsonw_begin_object(js);
    hkp_jsonw_kv_string(js, "title", md->in->title ? md->in->title : "");
    hkp_jsonw_kv_string(js, "hanim_version", "2.0");
    hkp_jsonw_kv_uint(js, "loa", md->loa);
    hkp_jsonw_kv_string(js, "source", o->source ? o->source : "");
    hkp_jsonw_kv_string(js, "pipeline", o->pipeline ? o->pipeline : "");
    hkp_jsonw_kv_string(js, "units", "metres, +Y up, facing +Z");
    hkp_jsonw_end_object(js);
    hkp_jsonw_end_object(js);
    if (o->byte_normals) {
        /* byte normals are only legal with it, and a loader without it cannot read them */
        for (int k = 0; k < 2; k++) {
            hkp_jsonw_key(js, k ? "extensionsRequired" : "extensionsUsed");
            hkp_jsonw_begin_array(js);
            hkp_jsonw_string(js, "KHR_mesh_quantization");
            hkp_jsonw_end_array(js);
        }
    }

    /* nodes: joints 0..J-1, sites, the skinned mesh, then the views (and their rig) */
    uint32_t n_site0 = J, n_mesh = J + md->site_count, n_view0 = n_mesh + 1;
    int has_follow = 0;
    for (uint32_t i = 0; i < md->view_count; i++)
        has_follow |= md->views[i].follow && root_track >= 0 && a_tra[root_track];
    uint32_t n_rig = n_view0 + md->view_count; /* follows the root's translation */
    hkp_jsonw_kv_uint(js, "scene", 0);
    hkp_jsonw_key(js, "scenes");
    hkp_jsonw_begin_array(js);
    hkp_jsonw_begin_object(js);
    hkp_jsonw_kv_string(js, "name", "humanoid");
    hkp_jsonw_key(js, "nodes");
    hkp_jsonw_begin_array(js);
    for (uint32_t j = 0; j < J; j++)
        if (md->joints[j].parent < 0)
            hkp_jsonw_uint(js, j);
    hkp_jsonw_uint(js, n_mesh);
    for (uint32_t i = 0; i < md->view_count; i++)
        if (!(md->views[i].follow && has_follow))
            hkp_jsonw_uint(js, n_view0 + i);
    if (has_follow)
        hkp_jsonw_uint(js, n_rig);
    hkp_jsonw_end_array(js);
    hkp_jsonw_end_object(js);
    hkp_jsonw_end_array(js);

    hkp_jsonw_key(js, "nodes");
    hkp_jsonw_begin_array(js);
    for (uint32_t j = 0; j < J; j++) {
        const hkp_model_joint *mj = &md->joints[j];
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_string(js, "name", mj->name);
        double t[3];
        if (mj->parent >= 0)
            hkp_v3_sub(t, mj->center, md->joints[mj->parent].center);
        else
            hkp_v3_copy(t, mj->center);
        json_vec(js, "translation", t, 3);
        int any = 0;
        for (uint32_t k = j + 1; k < J; k++)
            if (md->joints[k].parent == (int)j) {
                if (!any++) {
                    hkp_jsonw_key(js, "children");
                    hkp_jsonw_begin_array(js);
                }
                hkp_jsonw_uint(js, k);
            }
        for (uint32_t i = 0; i < md->site_count; i++)
            if (md->sites[i].joint == j) {
                if (!any++) {
                    hkp_jsonw_key(js, "children");
                    hkp_jsonw_begin_array(js);
                }
                hkp_jsonw_uint(js, n_site0 + i);
            }
        if (any)
            hkp_jsonw_end_array(js);
        hkp_jsonw_key(js, "extras");
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_string(js, "hanim", "joint");
        hkp_jsonw_kv_string(js, "segment", mj->segment);
        json_vec(js, "center", mj->center, 3);
        hkp_jsonw_end_object(js);
        hkp_jsonw_end_object(js);
    }
    for (uint32_t i = 0; i < md->site_count; i++) {
        const hkp_model_site *s = &md->sites[i];
        double t[3];
        hkp_v3_sub(t, s->point, md->joints[s->joint].center);
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_string(js, "name", s->name);
        json_vec(js, "translation", t, 3);
        hkp_jsonw_key(js, "extras");
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_string(js, "hanim", "site");
        hkp_jsonw_kv_string(js, "landmark", s->caesar);
        json_vec(js, "point", s->point, 3);
        hkp_jsonw_end_object(js);
        hkp_jsonw_end_object(js);
    }
    hkp_jsonw_begin_object(js);
    hkp_jsonw_kv_string(js, "name", "skin");
    hkp_jsonw_kv_uint(js, "mesh", 0);
    hkp_jsonw_kv_uint(js, "skin", 0);
    hkp_jsonw_end_object(js);
    for (uint32_t i = 0; i < md->view_count; i++) {
        const hkp_model_view *vw = &md->views[i];
        double q[4], p[3];
        quat_xyzw_from_axis_angle(q, vw->orientation);
        hkp_v3_copy(p, vw->position);
        if (vw->follow && !has_follow) /* no root track: a fixed view where the root rests */
            hkp_v3_add(p, p, md->joints[root >= 0 ? root : 0].center);
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_string(js, "name", vw->name);
        hkp_jsonw_kv_uint(js, "camera", i);
        json_vec(js, "translation", p, 3);
        if (vw->orientation[3] != 0)
            json_vec(js, "rotation", q, 4);
        hkp_jsonw_end_object(js);
    }
    if (has_follow) {
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_string(js, "name", "follow_humanoid_root");
        json_vec(js, "translation", md->joints[root].center, 3);
        hkp_jsonw_key(js, "children");
        hkp_jsonw_begin_array(js);
        for (uint32_t i = 0; i < md->view_count; i++)
            if (md->views[i].follow)
                hkp_jsonw_uint(js, n_view0 + i);
        hkp_jsonw_end_array(js);
        hkp_jsonw_end_object(js);
    }
    hkp_jsonw_end_array(js);

    hkp_jsonw_key(js, "cameras");
    hkp_jsonw_begin_array(js);
    for (uint32_t i = 0; i < md->view_count; i++) {
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_string(js, "name", md->views[i].name);
        hkp_jsonw_kv_string(js, "type", "perspective");
        hkp_jsonw_key(js, "perspective");
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_number(js, "yfov", md->views[i].fov);
        hkp_jsonw_kv_number(js, "znear", 0.01);
        hkp_jsonw_kv_number(js, "zfar", 100);
        hkp_jsonw_end_object(js);
        hkp_jsonw_end_object(js);
    }
    hkp_jsonw_end_array(js);

    hkp_jsonw_key(js, "materials");
    hkp_jsonw_begin_array(js);
    hkp_jsonw_begin_object(js);
    hkp_jsonw_kv_string(js, "name", "skin");
    hkp_jsonw_key(js, "pbrMetallicRoughness");
    hkp_jsonw_begin_object(js);
    double base[4] = {0.8, 0.65, 0.55, 1};
    if (has_color)
        base[0] = base[1] = base[2] = 1; /* COLOR_0 multiplies it */
    json_vec(js, "baseColorFactor", base, 4);
    hkp_jsonw_kv_number(js, "metallicFactor", 0);
    hkp_jsonw_kv_number(js, "roughnessFactor", 0.8);
    hkp_jsonw_end_object(js);
    hkp_jsonw_key(js, "doubleSided");
    hkp_jsonw_bool(js, 1);
    hkp_jsonw_end_object(js);
    hkp_jsonw_end_array(js);

    hkp_jsonw_key(js, "meshes");
    hkp_jsonw_begin_array(js);
    hkp_jsonw_begin_object(js);
    hkp_jsonw_kv_string(js, "name", "skin");
    hkp_jsonw_key(js, "primitives");
    hkp_jsonw_begin_array(js);
    hkp_jsonw_begin_object(js);
    hkp_jsonw_key(js, "attributes");
    hkp_jsonw_begin_object(js);
    hkp_jsonw_kv_uint(js, "POSITION", a_pos);
    hkp_jsonw_kv_uint(js, "NORMAL", a_nrm);
    if (has_color)
        hkp_jsonw_kv_uint(js, "COLOR_0", a_col);
    hkp_jsonw_kv_uint(js, "JOINTS_0", a_jnt);
    hkp_jsonw_kv_uint(js, "WEIGHTS_0", a_wgt);
    if (n_fb)
        hkp_jsonw_kv_uint(js, "_HK_FALLBACK", a_fb);
    hkp_jsonw_end_object(js);
    if (o->fallback) {
        hkp_jsonw_key(js, "extras");
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_uint(js, "fallback_vertices", n_fb);
        hkp_jsonw_end_object(js);
    }
    hkp_jsonw_kv_uint(js, "indices", a_idx);
    hkp_jsonw_kv_uint(js, "material", 0);
    hkp_jsonw_kv_uint(js, "mode", 4);
    hkp_jsonw_end_object(js);
    hkp_jsonw_end_array(js);
    hkp_jsonw_end_object(js);
    hkp_jsonw_end_array(js);

    hkp_jsonw_key(js, "skins");
    hkp_jsonw_begin_array(js);
    hkp_jsonw_begin_object(js);
    hkp_jsonw_kv_string(js, "name", "humanoid");
    hkp_jsonw_kv_uint(js, "inverseBindMatrices", a_ibm);
    if (root >= 0)
        hkp_jsonw_kv_uint(js, "skeleton", (uint32_t)root);
    hkp_jsonw_key(js, "joints");
    hkp_jsonw_begin_array(js);
    for (uint32_t j = 0; j < J; j++)
        hkp_jsonw_uint(js, j);
    hkp_jsonw_end_array(js);
    hkp_jsonw_end_object(js);
    hkp_jsonw_end_array(js);

    if (an) {
        hkp_jsonw_key(js, "animations");
        hkp_jsonw_begin_array(js);
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_string(js, "name", "motion");
        for (int channels = 0; channels < 2; channels++)
            gl_anim_list(js, channels, an, a_time, a_rot, a_tra,
                         has_follow ? a_tra[root_track] : 0, n_rig);
        hkp_jsonw_end_object(js);
        hkp_jsonw_end_array(js);
    }
    hkp_jsonw_key(js, "buffers");
    hkp_jsonw_begin_array(js);
    hkp_jsonw_begin_object(js);
    size_t bin_len = (out->bin_len + 3) & ~(size_t)3;
    hkp_jsonw_kv_uint(js, "byteLength", bin_len);
    if (o->bin_uri)
        hkp_jsonw_kv_string(js, "uri", o->bin_uri);
    hkp_jsonw_end_object(js);
    hkp_jsonw_end_array(js);

    hkp_jsonw_key(js, "bufferViews");
    hkp_jsonw_begin_array(js);
    for (uint32_t i = 0; i < g.view_count; i++) {
        const gl_view *v = &g.views[i];
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_uint(js, "buffer", 0);
        hkp_jsonw_kv_uint(js, "byteOffset", v->offset);
        hkp_jsonw_kv_uint(js, "byteLength", v->length);
        if (v->stride)
            hkp_jsonw_kv_uint(js, "byteStride", v->stride);
        if (v->target)
            hkp_jsonw_kv_uint(js, "target", (unsigned)v->target);
        hkp_jsonw_end_object(js);
    }
    hkp_jsonw_end_array(js);

    hkp_jsonw_key(js, "accessors");
    hkp_jsonw_begin_array(js);
    for (uint32_t i = 0; i < g.acc_count; i++) {
        const gl_accessor *a = &g.acc[i];
        hkp_jsonw_begin_object(js);
        hkp_jsonw_kv_uint(js, "bufferView", a->view);
        hkp_jsonw_kv_uint(js, "componentType", (unsigned)a->ctype);
        if (a->normalized) {
            hkp_jsonw_key(js, "normalized");
            hkp_jsonw_bool(js, 1);
        }
        hkp_jsonw_kv_uint(js, "count", a->count);
        hkp_jsonw_kv_string(js, "type", a->type);
        if (a->minmax) {
            json_vec(js, "min", a->min, a->ncomp);
            json_vec(js, "max", a->max, a->ncomp);
        }
        hkp_jsonw_end_object(js);
    }
    hkp_jsonw_end_array(js);
    hkp_jsonw_end_object(js);

    free(a_rot);
    free(a_tra);
    free(g.views);
    free(g.acc);
    free(fbuf);
    free(jbuf);
    free(wbuf);
    if (js->failed) {
        hkp_gltf_out_free(out);
        return hkp_fail(diag, HK_ERR_NOMEM, "out of memory for the glTF JSON");
    }
    /* the buffer ends on a 4-byte boundary */
    bin_add(&g, NULL, 0);
    if (out->bin_len < bin_len)
        out->bin_len = bin_len;
    return HK_OK;
nomem:
    free(g.views);
    free(g.acc);
    free(fbuf);
    free(jbuf);
    free(wbuf);
    hkp_gltf_out_free(out);
    return hkp_fail(diag, HK_ERR_NOMEM, "out of memory for the glTF buffers");
}

static void put_u32(FILE *f, uint32_t v)
{
    unsigned char b[4] = {(unsigned char)v, (unsigned char)(v >> 8), (unsigned char)(v >> 16),
                          (unsigned char)(v >> 24)};
    fwrite(b, 1, 4, f);
}

int hkp_gltf_write_glb(FILE *f, const hkp_gltf_out *out)
{
    size_t jl = out->json.len, jp = (jl + 3) & ~(size_t)3;
    size_t bl = out->bin_len, bp = (bl + 3) & ~(size_t)3;
    size_t total = 12 + 8 + jp + (bl ? 8 + bp : 0);
    if (total > 0xffffffffu)
        return -1;
    put_u32(f, 0x46546C67u); /* "glTF" */
    put_u32(f, 2);
    put_u32(f, (uint32_t)total);
    put_u32(f, (uint32_t)jp);
    put_u32(f, 0x4E4F534Au); /* "JSON" */
    fwrite(out->json.buf, 1, jl, f);
    for (size_t i = jl; i < jp; i++)
        fputc(' ', f);
    if (bl) {
        put_u32(f, (uint32_t)bp);
        put_u32(f, 0x004E4942u); /* "BIN\0" */
        fwrite(out->bin, 1, bl, f);
        for (size_t i = bl; i < bp; i++)
            fputc(0, f);
    }
    return ferror(f) ? -1 : 0;
}

void hkp_gltf_out_free(hkp_gltf_out *out)
{
    hkp_jsonw_free(&out->json);
    free(out->bin);
    out->bin = NULL;
    out->bin_len = out->bin_cap = 0;
}
