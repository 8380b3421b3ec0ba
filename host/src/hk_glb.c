/* Reading .glb files back (hk_glb.h). */
#include "hk_glb.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hk_core.h"

static uint32_t rd32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

void hk_glb_free(hk_glb *g)
{
    hk_jv_free(g->json);
    free(g->data);
    memset(g, 0, sizeof *g);
}

int hk_glb_read(const char *path, hk_glb *g, char **err)
{
    memset(g, 0, sizeof *g);
    size_t len = 0;
    char *data = hk_read_bytes(path, &len);
    if (!data) {
        *err = errno == EIO ? hk_sprintf("%s: read error", path)
                            : hk_sprintf("%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    return hk_glb_parse((unsigned char *)data, len, path, g, err);
}

int hk_glb_parse(unsigned char *data, size_t size, const char *path, hk_glb *g, char **err)
{
    memset(g, 0, sizeof *g);
    g->data = data;
    g->size = size;
    if (g->size < 20 || memcmp(g->data, "glTF", 4)) {
        *err = hk_sprintf("%s: byte 0: not a binary glTF file (expected the magic 'glTF' of a "
                          ".glb, as export.gltf writes)", path);
        goto bad;
    }
    if (rd32(g->data + 4) != 2) {
        *err = hk_sprintf("%s: byte 4: glTF container version %u (expected 2)", path,
                          rd32(g->data + 4));
        goto bad;
    }
    if (rd32(g->data + 8) != g->size) {
        *err = hk_sprintf("%s: byte 8: the header gives %u bytes, the file has %zu", path,
                          rd32(g->data + 8), g->size);
        goto bad;
    }
    size_t pos = 12;
    while (pos < g->size) {
        if (pos + 8 > g->size) {
            *err = hk_sprintf("%s: byte %zu: truncated chunk header", path, pos);
            goto bad;
        }
        size_t len = rd32(g->data + pos);
        uint32_t type = rd32(g->data + pos + 4);
        if (len > g->size - pos - 8) {
            *err = hk_sprintf("%s: byte %zu: chunk of %zu bytes runs past the end", path, pos,
                              len);
            goto bad;
        }
        const unsigned char *body = g->data + pos + 8;
        if (pos == 12 && type != 0x4E4F534Au) {
            *err = hk_sprintf("%s: byte 16: the first chunk is not JSON", path);
            goto bad;
        }
        if (type == 0x4E4F534Au && !g->json) {
            char *text = hk_strndup((const char *)body, len);
            char *jerr = NULL;
            g->json = hk_jv_parse(text, &jerr);
            free(text);
            if (!g->json) {
                *err = hk_sprintf("%s: JSON chunk: %s", path, jerr);
                free(jerr);
                goto bad;
            }
            g->json_size = len;
        } else if (type == 0x004E4942u && !g->bin) {
            g->bin = body;
            g->bin_size = len;
        }
        pos += 8 + len;
    }
    if (!g->json || g->json->type != HK_JV_OBJECT) {
        *err = hk_sprintf("%s: the JSON chunk is not an object", path);
        goto bad;
    }
    return 0;
bad:
    hk_glb_free(g);
    return -1;
}

/* A JSON number as an index or count: SIZE_MAX unless it is an integer in [0, 2^40]. */
static size_t idx(const hk_jv *v)
{
    double d = hk_jv_num(v, -1);
    return d >= 0 && d <= 1099511627776.0 && d == (double)(size_t)d ? (size_t)d : SIZE_MAX;
}

static size_t idx_or(const hk_jv *v, size_t fallback)
{
    return v ? idx(v) : fallback;
}

static const hk_jv *item(const hk_jv *arr, size_t i)
{
    return arr && arr->type == HK_JV_ARRAY && i < arr->count ? arr->items[i] : NULL;
}

static size_t count_of(const hk_jv *arr)
{
    return arr && arr->type == HK_JV_ARRAY ? arr->count : 0;
}

static int csize(int ct)
{
    return ct == 5120 || ct == 5121 ? 1 : ct == 5122 || ct == 5123 ? 2 : ct == 5125 || ct == 5126 ? 4 : 0;
}

static int ncomp(const char *type)
{
    static const char *const names[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
    static const int n[] = {1, 2, 3, 4, 4, 9, 16};
    for (int i = 0; type && i < 7; i++)
        if (!strcmp(type, names[i]))
            return n[i];
    return 0;
}

int hk_glb_accessor_get(const hk_glb *g, size_t index, hk_glb_accessor *a, char **err)
{
    const hk_jv *acc = item(hk_jv_get(g->json, "accessors"), index);
    if (!acc) {
        *err = hk_sprintf("accessors[%zu]: missing", index);
        return -1;
    }
    a->count = idx(hk_jv_get(acc, "count"));
    size_t ct = idx(hk_jv_get(acc, "componentType"));
    a->component_type = ct < 65536 ? (int)ct : 0;
    a->components = ncomp(hk_jv_str(hk_jv_get(acc, "type")));
    a->normalized = hk_jv_num(hk_jv_get(acc, "normalized"), 0) != 0;
    int cs = csize(a->component_type);
    const hk_jv *bvi = hk_jv_get(acc, "bufferView");
    const hk_jv *bv = bvi ? item(hk_jv_get(g->json, "bufferViews"), idx(bvi)) : NULL;
    if (!cs || !a->components || !bv || !g->bin || a->count == SIZE_MAX) {
        *err = hk_sprintf("accessors[%zu]: expected a componentType, a type and a bufferView "
                          "into the BIN chunk", index);
        return -1;
    }
    size_t voff = idx_or(hk_jv_get(bv, "byteOffset"), 0);
    size_t vlen = idx_or(hk_jv_get(bv, "byteLength"), 0);
    size_t aoff = idx_or(hk_jv_get(acc, "byteOffset"), 0);
    size_t elem = (size_t)cs * (size_t)a->components;
    a->stride = idx_or(hk_jv_get(bv, "byteStride"), 0);
    if (!a->stride)
        a->stride = elem;
    /* all at most 2^40 (idx), so the products below cannot wrap once count <= vlen */
    if (voff > g->bin_size || vlen > g->bin_size - voff || aoff > vlen || a->count > vlen ||
        a->stride > vlen ||
        (a->count && (a->count - 1) * a->stride + elem > vlen - aoff)) {
        *err = hk_sprintf("accessors[%zu]: %zu elements do not fit in its bufferView", index,
                          a->count);
        return -1;
    }
    a->base = g->bin + voff + aoff;
    return 0;
}

double hk_glb_value(const hk_glb_accessor *a, size_t i, int k)
{
    const unsigned char *p = a->base + i * a->stride + (size_t)k * (size_t)csize(a->component_type);
    switch (a->component_type) {
    case 5120:
        return a->normalized ? fmax((int8_t)p[0] / 127.0, -1.0) : (int8_t)p[0];
    case 5121:
        return a->normalized ? p[0] / 255.0 : p[0];
    case 5122: {
        int16_t v = (int16_t)(p[0] | p[1] << 8);
        return a->normalized ? fmax(v / 32767.0, -1.0) : v;
    }
    case 5123: {
        uint16_t v = (uint16_t)(p[0] | p[1] << 8);
        return a->normalized ? v / 65535.0 : v;
    }
    case 5125:
        return rd32(p);
    default: {
        float f;
        uint32_t u = rd32(p);
        memcpy(&f, &u, sizeof f);
        return f;
    }
    }
}

static const hk_jv *first_primitive(const hk_glb *g)
{
    return item(hk_jv_get(item(hk_jv_get(g->json, "meshes"), 0), "primitives"), 0);
}

long hk_glb_vertex_count(const hk_glb *g, char **err)
{
    const hk_jv *pos = hk_jv_get(hk_jv_get(first_primitive(g), "attributes"), "POSITION");
    if (!pos) {
        *err = hk_sprintf("meshes[0].primitives[0] has no POSITION");
        return -1;
    }
    hk_glb_accessor a;
    if (hk_glb_accessor_get(g, idx(pos), &a, err))
        return -1;
    return (long)a.count;
}

static void print_extras(FILE *out, const hk_jv *ex)
{
    for (size_t i = 0; ex && ex->type == HK_JV_OBJECT && i < ex->count; i++) {
        const hk_jv *v = ex->items[i];
        if (v->type == HK_JV_STRING && *v->str)
            fprintf(out, "meta: gltf.%s = %s\n", ex->keys[i], v->str);
        else if (v->type == HK_JV_NUMBER)
            fprintf(out, "meta: gltf.%s = %.10g\n", ex->keys[i], v->num);
    }
}

int hk_glb_print_info(const hk_glb *g, const char *path, FILE *out, char **err)
{
    const hk_jv *asset = hk_jv_get(g->json, "asset");
    const char *gen = hk_jv_str(hk_jv_get(asset, "generator"));
    fprintf(out, "glb: glTF %s%s%s, %zu bytes (JSON %zu, BIN %zu)\n",
            hk_jv_str(hk_jv_get(asset, "version")) ? hk_jv_str(hk_jv_get(asset, "version")) : "?",
            gen ? ", generator " : "", gen ? gen : "", g->size, g->json_size, g->bin_size);
    const hk_jv *prim = first_primitive(g);
    const hk_jv *attr = hk_jv_get(prim, "attributes");
    if (!prim || !hk_jv_get(attr, "POSITION")) {
        *err = hk_sprintf("%s: meshes[0].primitives[0]: expected a mesh with POSITION", path);
        return -1;
    }
    hk_glb_accessor pos, ia;
    char *e = NULL;
    if (hk_glb_accessor_get(g, idx(hk_jv_get(attr, "POSITION")), &pos, &e))
        goto bad;
    size_t tris = 0;
    const hk_jv *ind = hk_jv_get(prim, "indices");
    if (ind) {
        if (hk_glb_accessor_get(g, idx(ind), &ia, &e))
            goto bad;
        tris = ia.count / 3;
    } else {
        tris = pos.count / 3;
    }
    fprintf(out, "mesh: %zu vertices, %zu triangles%s%s\n", pos.count, tris,
            hk_jv_get(attr, "COLOR_0") ? ", colours" : "", hk_jv_get(attr, "NORMAL") ? ", normals" : "");
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < pos.count && pos.components == 3; i++)
        for (int k = 0; k < 3; k++) {
            double v = hk_glb_value(&pos, i, k);
            lo[k] = v < lo[k] ? v : lo[k];
            hi[k] = v > hi[k] ? v : hi[k];
        }
    if (pos.count && pos.components == 3)
        fprintf(out, "  bounds: min (%.6g %.6g %.6g) max (%.6g %.6g %.6g) size (%.6g %.6g %.6g)\n",
                lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], hi[0] - lo[0], hi[1] - lo[1],
                hi[2] - lo[2]);
    const hk_jv *nodes = hk_jv_get(g->json, "nodes");
    const hk_jv *skin = item(hk_jv_get(g->json, "skins"), 0);
    const hk_jv *joints = hk_jv_get(skin, "joints");
    if (skin) {
        const hk_jv *ex = hk_jv_get(asset, "extras");
        fprintf(out, "skeleton: %zu joints", count_of(joints));
        if (idx(hk_jv_get(ex, "loa")) < 100)
            fprintf(out, ", loa %zu", idx(hk_jv_get(ex, "loa")));
        fputc('\n', out);
        fprintf(out, "  joints:");
        for (size_t i = 0; i < count_of(joints); i++) {
            const char *nm = hk_jv_str(hk_jv_get(item(nodes, idx(item(joints, i))), "name"));
            fprintf(out, " %s", nm ? nm : "?");
        }
        fputc('\n', out);
    }
    size_t sites = 0;
    for (size_t i = 0; i < count_of(nodes); i++)
        sites += hk_jv_str(hk_jv_get(hk_jv_get(item(nodes, i), "extras"), "landmark")) != NULL;
    fprintf(out, "sites: %zu (landmarks)\n", sites);
    const hk_jv *wi = hk_jv_get(attr, "WEIGHTS_0");
    if (wi) {
        hk_glb_accessor w;
        if (hk_glb_accessor_get(g, idx(wi), &w, &e))
            goto bad;
        size_t entries = 0, most = 0, unweighted = 0;
        for (size_t i = 0; i < w.count; i++) {
            size_t n = 0;
            for (int k = 0; k < w.components; k++)
                n += hk_glb_value(&w, i, k) > 0;
            entries += n;
            most = n > most ? n : most;
            unweighted += n == 0;
        }
        fprintf(out, "weights: %zu entries (%.2f per vertex, at most %zu), %zu vertices "
                     "without weight\n",
                entries, w.count ? (double)entries / (double)w.count : 0.0, most, unweighted);
    }
    /* export.gltf's record of the weighting stage's fallback vertices */
    const hk_jv *nfb = hk_jv_get(hk_jv_get(prim, "extras"), "fallback_vertices");
    if (nfb) {
        size_t n = 0;
        const hk_jv *fa = hk_jv_get(attr, "_HK_FALLBACK");
        if (fa) {
            hk_glb_accessor f;
            if (hk_glb_accessor_get(g, idx(fa), &f, &e))
                goto bad;
            for (size_t i = 0; i < f.count; i++)
                n += hk_glb_value(&f, i, 0) > 0.5;
        }
        fprintf(out, "  fallback: %zu vertices got fallback weights (_HK_FALLBACK)\n", n);
    }
    const hk_jv *anims = hk_jv_get(g->json, "animations");
    for (size_t a = 0; a < count_of(anims); a++) {
        const hk_jv *an = item(anims, a);
        const hk_jv *samplers = hk_jv_get(an, "samplers");
        double len = 0;
        size_t keys = 0;
        for (size_t s = 0; s < count_of(samplers); s++) {
            size_t in = idx(hk_jv_get(item(samplers, s), "input"));
            hk_glb_accessor t;
            if (hk_glb_accessor_get(g, in, &t, &e))
                goto bad;
            for (size_t i = 0; i < t.count; i++)
                len = fmax(len, hk_glb_value(&t, i, 0));
            keys = t.count > keys ? t.count : keys;
        }
        const char *nm = hk_jv_str(hk_jv_get(an, "name"));
        fprintf(out, "motion: '%s', %.3f s, %zu keys, %zu channels\n", nm ? nm : "", len, keys,
                count_of(hk_jv_get(an, "channels")));
    }
    const hk_jv *cams = hk_jv_get(g->json, "cameras");
    if (count_of(cams)) {
        fprintf(out, "cameras:");
        for (size_t i = 0; i < count_of(cams); i++) {
            const char *nm = hk_jv_str(hk_jv_get(item(cams, i), "name"));
            fprintf(out, " %s", nm ? nm : "?");
        }
        fputc('\n', out);
    }
    print_extras(out, hk_jv_get(asset, "extras"));
    return 0;
bad:
    *err = hk_sprintf("%s: %s", path, e);
    free(e);
    return -1;
}
