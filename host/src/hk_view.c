/* The viewer page (hk_view.h): the template and app are compiled in (hk_view_assets.c, from
 * host/viewer), three.js is read from its npm package, and everything is inlined as base64 so
 * the page needs no server and nothing beside it. */
#include "hk_view.h"

#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hk_core.h"
#include "hk_glb.h"
#include "hk_jsonp.h"

extern const char hk_view_html[];
extern const char hk_view_js[];

#ifndef HANIMKIT_THREE_INSTALL_DIR
#define HANIMKIT_THREE_INSTALL_DIR ""
#endif
#ifndef HANIMKIT_THREE_SOURCE_DIR
#define HANIMKIT_THREE_SOURCE_DIR ""
#endif

/* The modules in load order; each imports only those before it. */
typedef struct hk_view_module {
    const char *key, *file, *imports; /* imports: JSON, specifier -> key */
} hk_view_module;

static const hk_view_module modules[] = {
    {"three-core", "build/three.core.min.js", "{}"},
    {"three", "build/three.module.min.js", "{\"./three.core.min.js\":\"three-core\"}"},
    {"bgu", "examples/jsm/utils/BufferGeometryUtils.js", "{\"three\":\"three\"}"},
    {"gltf", "examples/jsm/loaders/GLTFLoader.js",
     "{\"three\":\"three\",\"../utils/BufferGeometryUtils.js\":\"bgu\"}"},
    {"orbit", "examples/jsm/controls/OrbitControls.js", "{\"three\":\"three\"}"},
    {"transform", "examples/jsm/controls/TransformControls.js", "{\"three\":\"three\"}"},
    {"app", NULL,
     "{\"three\":\"three\",\"three/addons/loaders/GLTFLoader.js\":\"gltf\","
     "\"three/addons/controls/OrbitControls.js\":\"orbit\","
     "\"three/addons/controls/TransformControls.js\":\"transform\"}"},
};

static int three_ok(const char *dir)
{
    struct stat st;
    const char *need[] = {"package.json", "LICENSE"};
    for (size_t i = 0; i < 2; i++) {
        char *p = hk_path_join(dir, need[i]);
        int ok = stat(p, &st) == 0;
        free(p);
        if (!ok)
            return 0;
    }
    for (size_t i = 0; i < sizeof modules / sizeof modules[0]; i++) {
        if (!modules[i].file)
            continue;
        char *p = hk_path_join(dir, modules[i].file);
        int ok = stat(p, &st) == 0;
        free(p);
        if (!ok)
            return 0;
    }
    return 1;
}

char *hk_view_find_three(const char *given, char **tried)
{
    const char *env = getenv("HANIMKIT_THREE");
    const char *cand[3];
    size_t n = 0;
    if (given && *given)
        cand[n++] = given;
    else {
        if (env && *env)
            cand[n++] = env;
        if (*HANIMKIT_THREE_INSTALL_DIR)
            cand[n++] = HANIMKIT_THREE_INSTALL_DIR;
        if (*HANIMKIT_THREE_SOURCE_DIR)
            cand[n++] = HANIMKIT_THREE_SOURCE_DIR;
    }
    hk_strbuf t = {0};
    hk_sb_add(&t, "");
    for (size_t i = 0; i < n; i++) {
        if (three_ok(cand[i])) {
            hk_sb_free(&t);
            if (tried)
                *tried = NULL;
            return hk_strdup(cand[i]);
        }
        hk_sb_printf(&t, "%s%s", i ? ", " : "", cand[i]);
    }
    if (tried)
        *tried = t.s;
    else
        hk_sb_free(&t);
    return NULL;
}

static void base64(hk_strbuf *b, const unsigned char *d, size_t n)
{
    static const char tab[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    char line[80];
    size_t k = 0;
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)d[i] << 16 | (i + 1 < n ? (unsigned)d[i + 1] << 8 : 0) |
                     (i + 2 < n ? d[i + 2] : 0);
        line[k++] = tab[v >> 18 & 63];
        line[k++] = tab[v >> 12 & 63];
        line[k++] = i + 1 < n ? tab[v >> 6 & 63] : '=';
        line[k++] = i + 2 < n ? tab[v & 63] : '=';
        if (k == 76) {
            line[k++] = '\n';
            hk_sb_addn(b, line, k);
            k = 0;
        }
    }
    hk_sb_addn(b, line, k);
}

/* Checks the rules file is segment.planes' and fits the body; NULL or a message. */
static char *check_rules(const char *path, const char *text, long vertices)
{
    char *jerr = NULL;
    hk_jv *j = hk_jv_parse(text, &jerr);
    if (!j) {
        char *m = hk_sprintf("%s: %s", path, jerr);
        free(jerr);
        return m;
    }
    char *m = NULL;
    const char *fmt = hk_jv_str(hk_jv_get(j, "format"));
    const hk_jv *vs = hk_jv_get(j, "vertex_segment");
    const hk_jv *tree = hk_jv_get(j, "tree");
    if (!fmt || strcmp(fmt, "hanimkit segment.planes rules 1"))
        m = hk_sprintf("%s: format is not \"hanimkit segment.planes rules 1\" (expected the "
                       "write_rules file of segment.planes)", path);
    else if (!tree || tree->type != HK_JV_ARRAY || !tree->count)
        m = hk_sprintf("%s: expected a non-empty \"tree\" array", path);
    else if (!vs || vs->type != HK_JV_ARRAY || (long)vs->count != vertices)
        m = hk_sprintf("%s: vertex_segment has %zu vertices, the body %ld (the rules of "
                       "another run?)", path, vs && vs->type == HK_JV_ARRAY ? vs->count : 0,
                       vertices);
    hk_jv_free(j);
    return m;
}

static const char *json_version(const char *pkg_text)
{
    static char v[32];
    const char *p = strstr(pkg_text, "\"version\"");
    v[0] = 0;
    if (p && (p = strchr(p + 9, '"'))) {
        size_t k = 0;
        for (p++; *p && *p != '"' && k + 1 < sizeof v; p++)
            v[k++] = *p;
        v[k] = 0;
    }
    return v;
}

static void stamp_file(hk_strbuf *b, const char *path)
{
    struct stat st;
    if (path && stat(path, &st) == 0)
        hk_sb_printf(b, "%s %lld %lld.%09ld\n", path, (long long)st.st_size,
                     (long long)st.st_mtim.tv_sec, (long)st.st_mtim.tv_nsec);
    else
        hk_sb_printf(b, "%s -\n", path ? path : "-");
}

char *hk_view_stamp(const hk_view_page *p, const char *three_dir)
{
    uint64_t h = hk_fnv1a(HK_FNV1A_BASIS, hk_view_html, strlen(hk_view_html));
    h = hk_fnv1a(h, hk_view_js, strlen(hk_view_js)); /* the template and the app */
    hk_strbuf b = {0};
    hk_sb_printf(&b, "hanimkit view page 1 %016llx\ntitle %s\nthree %s\n",
                 (unsigned long long)h, p->title ? p->title : "", three_dir ? three_dir : "-");
    stamp_file(&b, p->glb_path);
    stamp_file(&b, p->rules_path);
    char *pkg = three_dir ? hk_path_join(three_dir, "package.json") : NULL;
    stamp_file(&b, pkg);
    free(pkg);
    return b.s;
}

int hk_view_write(const hk_view_page *p, char **err)
{
    *err = NULL;
    hk_glb g;
    if (hk_glb_read(p->glb_path, &g, err))
        return -1;
    char *e = NULL;
    long nv = hk_glb_vertex_count(&g, &e);
    if (nv < 0 || !hk_jv_get(g.json, "skins")) {
        *err = nv < 0 ? hk_sprintf("%s: %s", p->glb_path, e)
                      : hk_sprintf("%s: no skin (expected a humanoid from export.gltf)",
                                   p->glb_path);
        free(e);
        hk_glb_free(&g);
        return -1;
    }
    char *rules = NULL;
    size_t rules_len = 0;
    if (p->rules_path) {
        rules = hk_read_bytes(p->rules_path, &rules_len);
        if (!rules) {
            *err = hk_sprintf("%s: cannot read: %s", p->rules_path, strerror(errno));
            hk_glb_free(&g);
            return -1;
        }
        if ((*err = check_rules(p->rules_path, rules, nv))) {
            free(rules);
            hk_glb_free(&g);
            return -1;
        }
    }
    char *tried = NULL;
    char *three = hk_view_find_three(p->three_dir, &tried);
    if (!three) {
        *err = hk_sprintf("three.js not found (looked in: %s); run scripts/setup-node.sh, or "
                          "give --three DIR (the npm package 'three')",
                          tried && *tried ? tried : "nowhere");
        free(tried);
        free(rules);
        hk_glb_free(&g);
        return -1;
    }
    hk_strbuf mods = {0}, out = {0};
    hk_sb_add(&mods, "");
    hk_sb_add(&out, "");
    int rc = -1;
    char *pkg_path = hk_path_join(three, "package.json"), *lic_path = hk_path_join(three, "LICENSE");
    char *pkg = hk_read_text(pkg_path), *lic = hk_read_text(lic_path);
    if (!pkg || !lic) {
        *err = hk_sprintf("%s: cannot read: %s", pkg ? lic_path : pkg_path, strerror(errno));
        goto done;
    }
    for (size_t i = 0; i < sizeof modules / sizeof modules[0]; i++) {
        const hk_view_module *m = &modules[i];
        size_t n = 0;
        unsigned char *src;
        if (m->file) {
            char *fp = hk_path_join(three, m->file);
            src = (unsigned char *)hk_read_bytes(fp, &n);
            if (!src) {
                *err = hk_sprintf("%s: cannot read: %s", fp, strerror(errno));
                free(fp);
                goto done;
            }
            free(fp);
        } else {
            src = (unsigned char *)hk_strdup(hk_view_js);
            n = strlen(hk_view_js);
        }
        hk_sb_printf(&mods, "<script type=\"application/octet-stream\" id=\"hk-mod-%s\" "
                            "data-module=\"%s\" data-imports='%s'>\n",
                     m->key, m->key, m->imports);
        base64(&mods, src, n);
        hk_sb_add(&mods, "\n</script>\n");
        free(src);
    }
    /* the licence sits in an HTML comment, which "--" would end early */
    hk_strbuf licc = {0};
    hk_sb_add(&licc, "");
    for (const char *s = lic; *s; s++) {
        hk_sb_addn(&licc, s, 1);
        if (s[0] == '-' && s[1] == '-')
            hk_sb_add(&licc, " ");
    }
    const char *title = p->title && *p->title ? p->title : "hanimkit body";
    for (const char *t = hk_view_html; *t;) {
        const char *at = strstr(t, "@@");
        if (!at) {
            hk_sb_add(&out, t);
            break;
        }
        hk_sb_addn(&out, t, (size_t)(at - t));
        const char *end = strstr(at + 2, "@@");
        size_t kl = end ? (size_t)(end - at - 2) : 0;
        const char *key = at + 2;
        if (end && kl == 5 && !strncmp(key, "TITLE", 5))
            hk_sb_add_html(&out, title);
        else if (end && kl == 3 && !strncmp(key, "GLB", 3))
            base64(&out, g.data, g.size);
        else if (end && kl == 5 && !strncmp(key, "RULES", 5))
            base64(&out, (const unsigned char *)(rules ? rules : ""), rules_len);
        else if (end && kl == 7 && !strncmp(key, "MODULES", 7))
            hk_sb_add(&out, mods.s);
        else if (end && kl == 13 && !strncmp(key, "THREE_LICENSE", 13))
            hk_sb_add(&out, licc.s);
        else if (end && kl == 13 && !strncmp(key, "THREE_VERSION", 13))
            hk_sb_add_html(&out, json_version(pkg));
        else {
            hk_sb_addn(&out, at, 2); /* not a placeholder */
            t = at + 2;
            continue;
        }
        t = end + 2;
    }
    hk_sb_free(&licc);
    if (hk_write_file_atomic(p->out_path, out.s, out.len)) {
        *err = hk_sprintf("%s: cannot write: %s", p->out_path, strerror(errno));
        goto done;
    }
    rc = 0;
done:
    free(pkg_path);
    free(lic_path);
    free(pkg);
    free(lic);
    free(three);
    free(rules);
    hk_sb_free(&mods);
    hk_sb_free(&out);
    hk_glb_free(&g);
    return rc;
}
