#include <dirent.h>
#include <dlfcn.h>
#include <limits.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hanimkit/hanimkit_plugin.h"
#include "hk_core.h"

/* The size of every shared struct as a plugin of each minor was compiled, on this platform: a
 * minor only appends, so each older minor's size is the offset of the first field added after
 * it. A plugin of minor m must match row m exactly (another size means another layout: compiler,
 * packing or a modified header); the host then reads only the fields row m covers. */
typedef struct minor_sizes {
    hk_abi_sizes sizes;
    uint32_t entry, pose, poses; /* pose sizes: 0 before 1.1 */
    uint32_t metric_spec;        /* 0 before 1.2 */
} minor_sizes;

static const minor_sizes abi_minor_sizes[HK_ABI_MINOR + 1] = {
    /* 1.0 */
    {{sizeof(hk_abi_sizes), offsetof(hk_body, poses), sizeof(hk_mesh), sizeof(hk_landmark),
      sizeof(hk_landmarks), sizeof(hk_joint), sizeof(hk_skeleton), sizeof(hk_segment),
      sizeof(hk_segmentation), sizeof(hk_weights), sizeof(hk_motion_joint), sizeof(hk_motion),
      sizeof(hk_option_spec), offsetof(hk_host, poses_new), offsetof(hk_stage, metrics)},
     offsetof(hk_plugin_entry, pose_size),
     0,
     0,
     0},
    /* 1.1 */
    {{sizeof(hk_abi_sizes), sizeof(hk_body), sizeof(hk_mesh), sizeof(hk_landmark),
      sizeof(hk_landmarks), sizeof(hk_joint), sizeof(hk_skeleton), sizeof(hk_segment),
      sizeof(hk_segmentation), sizeof(hk_weights), sizeof(hk_motion_joint), sizeof(hk_motion),
      sizeof(hk_option_spec), sizeof(hk_host), offsetof(hk_stage, metrics)},
     offsetof(hk_plugin_entry, metric_spec_size),
     sizeof(hk_pose),
     sizeof(hk_poses),
     0},
    /* 1.2 */
    {HK_ABI_SIZES_CURRENT, sizeof(hk_plugin_entry), sizeof(hk_pose), sizeof(hk_poses),
     sizeof(hk_metric_spec)},
};

/* A corrupt count is refused rather than allocated. */
#define HK_MAX_DECLARED 65536u

static void free_lib_copies(hk_plugin_lib *lib)
{
    free(lib->stage_copies);
    free(lib->option_copies);
    free(lib->metric_copies);
}

void hk_registry_init(hk_registry *r)
{
    memset(r, 0, sizeof *r);
}

void hk_registry_free(hk_registry *r)
{
    for (size_t i = 0; i < r->lib_count; i++) {
        /* Sanitizers want symbolised stacks for plugin frames at exit: keep them mapped. */
#if !defined(__SANITIZE_ADDRESS__)
        dlclose(r->libs[i]->handle);
#endif
        free(r->libs[i]->path);
        free_lib_copies(r->libs[i]);
        free(r->libs[i]);
    }
    free(r->libs);
    free(r->stages);
    memset(r, 0, sizeof *r);
}

static int valid_id(const char *id)
{
    if (!id || !*id || strlen(id) >= HK_NAME_MAX)
        return 0;
    int dot = 0;
    for (const char *p = id; *p; p++) {
        if (*p == '.')
            dot = 1;
        else if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_'))
            return 0;
    }
    return dot && id[0] != '.' && id[strlen(id) - 1] != '.';
}

char *hk_check_entry(const hk_plugin_entry *e, uint32_t *minor_out)
{
    uint32_t major = HK_ABI_VERSION_MAJOR(e->abi_version);
    uint32_t minor = HK_ABI_VERSION_MINOR(e->abi_version);
    if (major != HK_ABI_MAJOR)
        return hk_sprintf("it was built for ABI %u.%u, this host has ABI %d.%d (the major "
                          "version must match)",
                          major, minor, HK_ABI_MAJOR, HK_ABI_MINOR);
    if (minor > HK_ABI_MINOR)
        return hk_sprintf("it needs ABI %u.%u, newer than this host's ABI %d.%d (update "
                          "hanimkit, or build the plugin against this host's SDK)",
                          major, minor, HK_ABI_MAJOR, HK_ABI_MINOR);
    const minor_sizes *want = &abi_minor_sizes[minor];
    if (e->struct_size < want->entry)
        return hk_sprintf("its hk_plugin_entry has struct_size %u, below the %u bytes of an "
                          "ABI %u.%u entry",
                          e->struct_size, want->entry, major, minor);
    static const char *const names[] = {
        "hk_abi_sizes",    "hk_body",    "hk_mesh",         "hk_landmark",    "hk_landmarks",
        "hk_joint",        "hk_skeleton", "hk_segment",     "hk_segmentation", "hk_weights",
        "hk_motion_joint", "hk_motion",  "hk_option_spec",  "hk_host",        "hk_stage"};
    const uint32_t *have = &e->sizes.struct_size, *need = &want->sizes.struct_size;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (have[i] != need[i])
            return hk_sprintf("struct sizes differ from this host's ABI %u.%u: %s is %u bytes in "
                              "the plugin, %u here (built with another compiler, packing or a "
                              "modified header?)",
                              major, minor, names[i], have[i], need[i]);
    if (minor >= 1 && (e->pose_size != want->pose || e->poses_size != want->poses))
        return hk_sprintf("struct sizes differ from this host's ABI %u.%u: hk_pose/hk_poses are "
                          "%u/%u bytes in the plugin, %u/%u here",
                          major, minor, e->pose_size, e->poses_size, want->pose, want->poses);
    if (minor >= 2 && e->metric_spec_size != want->metric_spec)
        return hk_sprintf("struct sizes differ from this host's ABI %u.%u: hk_metric_spec is %u "
                          "bytes in the plugin, %u here",
                          major, minor, e->metric_spec_size, want->metric_spec);
    if (!e->name || !e->stages || e->stage_count == 0)
        return hk_sprintf("entry has no name or no stages");
    if (e->stage_count > HK_MAX_DECLARED)
        return hk_sprintf("entry declares %u stages, more than %u", e->stage_count,
                          HK_MAX_DECLARED);
    if (minor_out)
        *minor_out = minor;
    return NULL;
}

/* Is `kind` one of the '|'-separated words of HK_STAGE_KINDS? */
static int known_kind(const char *kind)
{
    size_t n = strlen(kind);
    for (const char *p = HK_STAGE_KINDS; *p;) {
        const char *bar = strchr(p, '|');
        size_t len = bar ? (size_t)(bar - p) : strlen(p);
        if (len == n && !strncmp(p, kind, n))
            return 1;
        p += len + (bar != NULL);
    }
    return 0;
}

/* Checks a stage as normalised into the host's layout. */
static char *check_stage(const hk_stage *s)
{
    if (!valid_id(s->id))
        return hk_sprintf("stage id '%s' is not of the form kind.name ([a-z0-9_.])",
                          s->id ? s->id : "(null)");
    if (!s->run || !s->kind || !s->version || !s->description)
        return hk_sprintf("stage '%s' lacks run, kind, version or description", s->id);
    if (!known_kind(s->kind))
        return hk_sprintf("stage '%s' has kind '%s'; expected one of %s", s->id, s->kind,
                          HK_STAGE_KINDS);
    return hk_stage_options_check(s);
}

static int valid_metric_pattern(const char *s)
{
    if (!s || !*s || strlen(s) >= HK_NAME_MAX)
        return 0;
    int stars = 0;
    for (; *s; s++) {
        if (*s == '*')
            stars++;
        else if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_'))
            return 0;
    }
    return stars <= 1;
}

/* The metric declarations (1.2): copied with the plugin's element size as stride, like the
 * options; a plugin of an older minor declares none. */
static char *normalise_metrics(hk_plugin_lib *lib, const hk_plugin_entry *e, uint32_t minor)
{
    if (minor < 2) {
        for (uint32_t i = 0; i < e->stage_count; i++) {
            lib->stage_copies[i].metrics = NULL;
            lib->stage_copies[i].metric_count = 0;
        }
        return NULL;
    }
    size_t total = 0;
    for (uint32_t i = 0; i < e->stage_count; i++) {
        const hk_stage *s = &lib->stage_copies[i];
        if (s->metric_count > HK_MAX_DECLARED || (s->metric_count && !s->metrics))
            return hk_sprintf("stage '%s' declares %u metrics but no table (or too many)", s->id,
                              s->metric_count);
        total += s->metric_count;
    }
    lib->metric_copies = hk_xcalloc(total + 1, sizeof *lib->metric_copies);
    hk_metric_spec *next = lib->metric_copies;
    uint32_t stride = e->metric_spec_size;
    for (uint32_t i = 0; i < e->stage_count; i++) {
        hk_stage *s = &lib->stage_copies[i];
        const unsigned char *raw = (const unsigned char *)s->metrics;
        for (uint32_t k = 0; k < s->metric_count; k++) {
            uint32_t size;
            memcpy(&size, raw + (size_t)k * stride, sizeof size);
            if (size < sizeof(hk_metric_spec) || size > stride)
                return hk_sprintf("stage '%s' metric %u has struct_size %u; an ABI %d.%u "
                                  "hk_metric_spec has %u bytes",
                                  s->id, k, size, HK_ABI_MAJOR, minor,
                                  (unsigned)sizeof(hk_metric_spec));
            memcpy(&next[k], raw + (size_t)k * stride, sizeof(hk_metric_spec));
            const hk_metric_spec *m = &next[k];
            if (!valid_metric_pattern(m->name))
                return hk_sprintf("stage '%s' metric %u: name '%s' is not [a-z0-9_] with at "
                                  "most one '*'",
                                  s->id, k, m->name ? m->name : "(null)");
            if (m->better > HK_BETTER_HIGHER)
                return hk_sprintf("stage '%s' metric '%s': better is %u; expected "
                                  "HK_BETTER_UNSAID, _LOWER or _HIGHER",
                                  s->id, m->name, m->better);
            for (uint32_t q = 0; q < k; q++)
                if (!strcmp(next[q].name, m->name))
                    return hk_sprintf("stage '%s' declares the metric '%s' twice", s->id,
                                      m->name);
        }
        s->metrics = s->metric_count ? next : NULL;
        next += s->metric_count;
    }
    return NULL;
}

/* Copies the plugin's entry, stages and options into the host's own layout, zero-filling the
 * fields the plugin's minor does not have. The arrays are walked with the plugin's element
 * size as stride, and each element's struct_size must reach its minor's minimum. */
static char *normalise(hk_plugin_lib *lib, const hk_plugin_entry *e, uint32_t minor)
{
    const minor_sizes *want = &abi_minor_sizes[minor];
    memcpy(&lib->entry_copy, e,
           e->struct_size < sizeof lib->entry_copy ? e->struct_size : sizeof lib->entry_copy);
    lib->entry = &lib->entry_copy;
    uint32_t n = e->stage_count, stride = e->sizes.stage;
    size_t nopt = 0;
    lib->stage_copies = hk_xcalloc(n, sizeof *lib->stage_copies);
    for (uint32_t i = 0; i < n; i++) {
        const unsigned char *raw = (const unsigned char *)e->stages + (size_t)i * stride;
        uint32_t size;
        memcpy(&size, raw, sizeof size);
        if (size < want->sizes.stage || size > stride)
            return hk_sprintf("stage %u has struct_size %u; an ABI %d.%u hk_stage has %u bytes",
                              i, size, HK_ABI_MAJOR, minor, want->sizes.stage);
        memcpy(&lib->stage_copies[i], raw, size < sizeof(hk_stage) ? size : sizeof(hk_stage));
        if (lib->stage_copies[i].option_count > HK_MAX_DECLARED)
            return hk_sprintf("stage %u declares %u options, more than %u", i,
                              lib->stage_copies[i].option_count, HK_MAX_DECLARED);
        nopt += lib->stage_copies[i].option_count;
    }
    lib->option_copies = hk_xcalloc(nopt + 1, sizeof *lib->option_copies);
    hk_option_spec *next = lib->option_copies;
    uint32_t ostride = e->sizes.option_spec;
    for (uint32_t i = 0; i < n; i++) {
        hk_stage *s = &lib->stage_copies[i];
        const unsigned char *raw = (const unsigned char *)s->options;
        if (s->option_count && !raw)
            return hk_sprintf("stage '%s' declares %u options but no table",
                              s->id ? s->id : "(null)", s->option_count);
        for (uint32_t k = 0; k < s->option_count; k++) {
            uint32_t size;
            memcpy(&size, raw + (size_t)k * ostride, sizeof size);
            if (size < want->sizes.option_spec || size > ostride)
                return hk_sprintf("stage '%s' option %u has struct_size %u; an ABI %d.%u "
                                  "hk_option_spec has %u bytes",
                                  s->id ? s->id : "(null)", k, size, HK_ABI_MAJOR, minor,
                                  want->sizes.option_spec);
            memcpy(&next[k], raw + (size_t)k * ostride,
                   size < sizeof(hk_option_spec) ? size : sizeof(hk_option_spec));
        }
        s->options = s->option_count ? next : NULL;
        next += s->option_count;
        char *bad = check_stage(s);
        if (bad)
            return bad;
    }
    lib->entry_copy.stages = lib->stage_copies;
    return normalise_metrics(lib, e, minor);
}

int hk_registry_load(hk_registry *r, const char *path, char **why)
{
    *why = NULL;
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        *why = hk_sprintf("cannot load plugin '%s': %s", path, dlerror());
        return -1;
    }
    const hk_plugin_entry *e = (const hk_plugin_entry *)dlsym(h, HK_PLUGIN_ENTRY_SYMBOL);
    if (!e) {
        *why = hk_sprintf("refusing plugin '%s': it does not export the entry symbol '%s' "
                          "(define it with HK_PLUGIN_DEFINE)",
                          path, HK_PLUGIN_ENTRY_SYMBOL);
        dlclose(h);
        return -1;
    }
    uint32_t minor = 0;
    char *bad = hk_check_entry(e, &minor);
    hk_plugin_lib *lib = NULL;
    if (!bad) {
        lib = hk_xcalloc(1, sizeof *lib);
        bad = normalise(lib, e, minor);
    }
    if (bad) {
        *why = hk_sprintf("refusing plugin '%s': %s", path, bad);
        free(bad);
        if (lib)
            free_lib_copies(lib);
        free(lib);
        dlclose(h);
        return -1;
    }
    lib->path = hk_strdup(path);
    lib->handle = h;
    hk_grow(&r->libs, &r->lib_cap, r->lib_count, sizeof *r->libs);
    r->libs[r->lib_count++] = lib;
    for (uint32_t i = 0; i < lib->entry_copy.stage_count; i++) {
        const hk_stage *s = &lib->stage_copies[i];
        const hk_stage_ref *prev = hk_registry_find(r, s->id);
        if (prev) {
            hk_diag(HK_LOG_DEBUG, "stage '%s' from '%s' is shadowed by '%s'", s->id, path,
                    prev->lib->path);
            continue;
        }
        hk_grow(&r->stages, &r->stage_cap, r->stage_count, sizeof *r->stages);
        r->stages[r->stage_count].stage = s;
        r->stages[r->stage_count].lib = lib;
        r->stage_count++;
    }
    return 0;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int already_loaded(const hk_registry *r, const char *real)
{
    for (size_t i = 0; i < r->lib_count; i++) {
        char buf[PATH_MAX];
        if (realpath(r->libs[i]->path, buf) && !strcmp(buf, real))
            return 1;
    }
    return 0;
}

void hk_registry_load_dir(hk_registry *r, const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) {
        hk_diag(HK_LOG_DEBUG, "plugin folder '%s' is not there", dir);
        return;
    }
    char **names = NULL;
    size_t n = 0, cap = 0;
    struct dirent *de;
    while ((de = readdir(d))) {
        size_t len = strlen(de->d_name);
        if (len > 3 && !strcmp(de->d_name + len - 3, ".so")) {
            hk_grow(&names, &cap, n, sizeof *names);
            names[n++] = hk_strdup(de->d_name);
        }
    }
    closedir(d);
    if (n)
        qsort(names, n, sizeof *names, cmp_str);
    for (size_t i = 0; i < n; i++) {
        char *path = hk_sprintf("%s/%s", dir, names[i]);
        char real[PATH_MAX];
        if (realpath(path, real) && !already_loaded(r, real)) {
            char *why = NULL;
            if (hk_registry_load(r, path, &why) != 0) {
                hk_diag(HK_LOG_WARN, "%s", why);
                r->refused++;
            } else {
                hk_diag(HK_LOG_DEBUG, "loaded plugin '%s'", path);
            }
            free(why);
        }
        free(path);
        free(names[i]);
    }
    free(names);
}

static void load_list(hk_registry *r, const char *list)
{
    char *copy = hk_strdup(list);
    char *save = NULL;
    for (char *tok = strtok_r(copy, ":", &save); tok; tok = strtok_r(NULL, ":", &save)) {
        struct stat st;
        if (stat(tok, &st) == 0 && S_ISREG(st.st_mode)) {
            char *why = NULL;
            if (hk_registry_load(r, tok, &why) != 0) {
                hk_diag(HK_LOG_WARN, "%s", why);
                r->refused++;
            }
            free(why);
        } else {
            hk_registry_load_dir(r, tok);
        }
    }
    free(copy);
}

void hk_registry_discover(hk_registry *r, const char *const *extra, size_t extra_count,
                          const char *argv0)
{
    for (size_t i = 0; i < extra_count; i++)
        load_list(r, extra[i]);
    const char *env = getenv("HANIMKIT_PLUGIN_PATH");
    if (env && *env)
        load_list(r, env);
    /* The build tree's plugins, only for the build tree's own binary. */
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
        exe[n] = 0;
        char *dir = hk_dirname(exe);
        char bindir[PATH_MAX];
        if (realpath(HANIMKIT_BUILD_BIN_DIR, bindir) && !strcmp(bindir, dir))
            hk_registry_load_dir(r, HANIMKIT_BUILD_PLUGIN_DIR);
        /* A relocated install: <prefix>/bin/hanimkit and <prefix>/lib/hanimkit/plugins. */
        char *rel = hk_sprintf("%s/%s", dir, HANIMKIT_REL_PLUGIN_DIR);
        hk_registry_load_dir(r, rel);
        free(rel);
        free(dir);
    }
    (void)argv0;
    hk_registry_load_dir(r, HANIMKIT_INSTALL_PLUGIN_DIR);
}

const hk_stage_ref *hk_registry_find(const hk_registry *r, const char *id)
{
    for (size_t i = 0; i < r->stage_count; i++)
        if (!strcmp(r->stages[i].stage->id, id))
            return &r->stages[i];
    return NULL;
}

const char *hk_registry_suggest(const hk_registry *r, const char *id)
{
    const char **names = hk_xmalloc((r->stage_count + 1) * sizeof *names);
    for (size_t i = 0; i < r->stage_count; i++)
        names[i] = r->stages[i].stage->id;
    const char *s = hk_suggest(id, names, r->stage_count);
    free(names);
    return s;
}

static int ends_with_ci(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a > b && s[a - b - 1] == '.' && !strcasecmp(s + a - b, suffix);
}

const hk_stage_ref *hk_registry_find_reader(const hk_registry *r, const char *file,
                                            uint32_t provides)
{
    const hk_stage_ref *best = NULL;
    size_t best_len = 0;
    for (size_t i = 0; i < r->stage_count; i++) {
        const hk_stage *s = r->stages[i].stage;
        if ((s->provides & provides) != provides)
            continue;
        const char *exts = s->extensions;
        while (exts && *exts) {
            const char *bar = strchr(exts, '|');
            size_t len = bar ? (size_t)(bar - exts) : strlen(exts);
            char *ext = hk_strndup(exts, len);
            if (ends_with_ci(file, ext) && len > best_len) {
                best = &r->stages[i];
                best_len = len;
            }
            free(ext);
            exts = bar ? bar + 1 : exts + len;
        }
    }
    return best;
}

const char *hk_slot_names(uint32_t slots, char *buf, size_t n)
{
    static const char *const names[] = {"mesh",         "reference", "landmarks", "skeleton",
                                        "segmentation", "weights",   "motion",    "poses"};
    buf[0] = 0;
    size_t len = 0;
    for (int i = 0; i < (int)(sizeof names / sizeof names[0]); i++) {
        if (slots & (1u << i)) {
            int k = snprintf(buf + len, n - len, "%s%s", len ? ", " : "", names[i]);
            if (k < 0 || (size_t)k >= n - len)
                break;
            len += (size_t)k;
        }
    }
    return buf;
}
