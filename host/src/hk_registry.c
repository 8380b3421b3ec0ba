#include <dirent.h>
#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hanimkit/hanimkit_plugin.h"
#include "hk_core.h"

/* Struct sizes of ABI 1.0, as this host was built. A later minor appends fields, so a plugin of
 * minor m must match the sizes the host recorded for m; only minor 0 exists so far. */
static const hk_abi_sizes host_sizes_1_0 = HK_ABI_SIZES_CURRENT;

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

static int valid_option_name(const char *n)
{
    if (!n || !*n)
        return 0;
    for (const char *p = n; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_'))
            return 0;
    return 1;
}

const char *hk_check_entry(const hk_plugin_entry *e)
{
    if (e->struct_size < sizeof(hk_plugin_entry))
        return "entry struct_size is smaller than the ABI 1.0 hk_plugin_entry";
    uint32_t major = HK_ABI_VERSION_MAJOR(e->abi_version);
    uint32_t minor = HK_ABI_VERSION_MINOR(e->abi_version);
    if (major != HK_ABI_MAJOR)
        return NULL; /* reported with numbers by the caller */
    if (minor > HK_ABI_MINOR)
        return NULL;
    if (memcmp(&e->sizes, &host_sizes_1_0, sizeof host_sizes_1_0) != 0)
        return "struct sizes differ from this host's ABI (built with another compiler, packing "
               "or a modified header?)";
    if (!e->name || !e->stages || e->stage_count == 0)
        return "entry has no name or no stages";
    return NULL;
}

static char *check_stage(const hk_stage *s)
{
    if (s->struct_size != sizeof(hk_stage))
        return hk_sprintf("a stage's struct_size is %u, expected %zu", s->struct_size,
                          sizeof(hk_stage));
    if (!valid_id(s->id))
        return hk_sprintf("stage id '%s' is not of the form kind.name ([a-z0-9_.])",
                          s->id ? s->id : "(null)");
    if (!s->run || !s->kind || !s->version || !s->description)
        return hk_sprintf("stage '%s' lacks run, kind, version or description", s->id);
    if (s->option_count && !s->options)
        return hk_sprintf("stage '%s' declares %u options but no table", s->id, s->option_count);
    for (uint32_t i = 0; i < s->option_count; i++) {
        const hk_option_spec *o = &s->options[i];
        if (o->struct_size != sizeof(hk_option_spec))
            return hk_sprintf("stage '%s' option %u has struct_size %u, expected %zu", s->id, i,
                              o->struct_size, sizeof(hk_option_spec));
        if (!valid_option_name(o->name))
            return hk_sprintf("stage '%s' option %u has an invalid name", s->id, i);
        if (o->type > HK_OPT_OUTPUT)
            return hk_sprintf("stage '%s' option '%s' has unknown type %u", s->id, o->name,
                              o->type);
        if (o->type == HK_OPT_ENUM && (!o->choices || !*o->choices))
            return hk_sprintf("stage '%s' enum option '%s' has no choices", s->id, o->name);
        for (uint32_t k = 0; k < i; k++)
            if (!strcmp(s->options[k].name, o->name))
                return hk_sprintf("stage '%s' declares option '%s' twice", s->id, o->name);
        if (o->default_value) {
            int64_t iv;
            double dv;
            char *bad = hk_option_check(o, o->default_value, &iv, &dv);
            if (bad) {
                char *m = hk_sprintf("stage '%s' option '%s' has a bad default: %s", s->id,
                                     o->name, bad);
                free(bad);
                return m;
            }
        }
    }
    return NULL;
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
    const char *bad = hk_check_entry(e);
    uint32_t major = HK_ABI_VERSION_MAJOR(e->abi_version);
    uint32_t minor = HK_ABI_VERSION_MINOR(e->abi_version);
    if (!bad && major != HK_ABI_MAJOR)
        *why = hk_sprintf("refusing plugin '%s': it was built for ABI %u.%u, this host has ABI "
                          "%d.%d (the major version must match)",
                          path, major, minor, HK_ABI_MAJOR, HK_ABI_MINOR);
    else if (!bad && minor > HK_ABI_MINOR)
        *why = hk_sprintf("refusing plugin '%s': it needs ABI %u.%u, newer than this host's %d.%d",
                          path, major, minor, HK_ABI_MAJOR, HK_ABI_MINOR);
    else if (bad)
        *why = hk_sprintf("refusing plugin '%s': %s", path, bad);
    for (uint32_t i = 0; !*why && i < e->stage_count; i++) {
        char *sbad = check_stage(&e->stages[i]);
        if (sbad) {
            *why = hk_sprintf("refusing plugin '%s': %s", path, sbad);
            free(sbad);
        }
    }
    if (*why) {
        dlclose(h);
        return -1;
    }
    hk_plugin_lib *lib = hk_xcalloc(1, sizeof *lib);
    lib->path = hk_strdup(path);
    lib->handle = h;
    lib->entry = e;
    hk_grow(&r->libs, &r->lib_cap, r->lib_count, sizeof *r->libs);
    r->libs[r->lib_count++] = lib;
    for (uint32_t i = 0; i < e->stage_count; i++) {
        const hk_stage *s = &e->stages[i];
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

const char *hk_option_type_name(uint32_t type)
{
    static const char *const names[] = {"bool", "int", "double", "string", "enum", "path", "output"};
    return type <= HK_OPT_OUTPUT ? names[type] : "unknown";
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
