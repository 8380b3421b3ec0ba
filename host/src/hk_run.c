/* Running a plan: the hk_host services, host-owned objects, checks after each stage, atomic
 * outputs and the run report. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdalign.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "hk_core.h"

static volatile sig_atomic_t cancel_flag;
static volatile sig_atomic_t timed_out_flag;
/* Written before and after each stage, read by the crash handler and the watchdog. */
static char running_stage[HK_NAME_MAX];

const char *hk_running_stage(void)
{
    return running_stage;
}

static void set_running_stage(const char *label)
{
    running_stage[0] = '\0';
    if (label) {
        size_t n = strlen(label);
        n = n < sizeof running_stage - 1 ? n : sizeof running_stage - 1;
        memcpy(running_stage, label, n);
        running_stage[n] = '\0';
    }
}

void hk_request_cancel(void)
{
    cancel_flag = 1;
}

int hk_cancel_requested(void)
{
    return cancel_flag != 0;
}

/* ---- host-owned objects ------------------------------------------------------------------ */

enum { OBJ_MESH, OBJ_LANDMARKS, OBJ_SKELETON, OBJ_SEGMENTATION, OBJ_WEIGHTS, OBJ_MOTION, OBJ_POSES };

typedef struct hk_obj {
    struct hk_obj *next;
    int type;
    int mark;
    size_t bytes;
    void *arr[4];  /* the arrays as allocated, to catch a stage swapping in its own memory */
    size_t cap[4]; /* their capacities, in elements */
    alignas(max_align_t) unsigned char payload[];
} hk_obj;

typedef struct hk_output {
    char *final_path;
    char *tmp_path;
    size_t stage;
} hk_output;

typedef struct hk_runstate {
    const hk_plan *plan;
    hk_obj *objects;
    size_t object_bytes;
    hk_kv *meta;
    size_t meta_count, meta_cap;
    hk_output *outputs;
    size_t output_count, output_cap;
    unsigned tmp_serial;
    pthread_mutex_t lock; /* outputs, against the timeout watchdog */
} hk_runstate;

struct hk_ctx {
    hk_runstate *rs;
    const hk_plan_stage *ps;
    size_t stage_index;
    hk_stage_result *result;
    char *error;
    char *bug; /* the stage misused the host API */
    double last_progress;
};

static size_t align_up(size_t n)
{
    return (n + 15) & ~(size_t)15;
}

/* Allocates header + struct + arrays in one zeroed block. sizes[] are array byte sizes. */
static void *obj_new(hk_ctx *ctx, int type, size_t struct_size, const size_t *sizes,
                     void **arrays[], size_t narr, const size_t *caps)
{
    size_t total = align_up(struct_size);
    for (size_t i = 0; i < narr; i++)
        total += align_up(sizes[i]);
    if (total > ((size_t)1 << 40))
        return NULL;
    hk_obj *o = calloc(1, sizeof(hk_obj) + total);
    if (!o)
        return NULL;
    o->type = type;
    o->bytes = total;
    unsigned char *p = o->payload + align_up(struct_size);
    for (size_t i = 0; i < narr; i++) {
        *arrays[i] = sizes[i] ? (void *)p : NULL;
        o->arr[i] = *arrays[i];
        o->cap[i] = caps[i];
        p += align_up(sizes[i]);
    }
    o->next = ctx->rs->objects;
    ctx->rs->objects = o;
    ctx->rs->object_bytes += total;
    return o->payload;
}

static hk_obj *obj_of(const hk_runstate *rs, const void *payload)
{
    for (hk_obj *o = rs->objects; o; o = o->next)
        if ((const void *)o->payload == payload)
            return o;
    return NULL;
}

static hk_mesh *h_mesh_new(hk_ctx *ctx, uint32_t nv, uint32_t nt, uint32_t flags)
{
    hk_mesh tmp = {0};
    void **arrs[4] = {(void **)&tmp.positions, (void **)&tmp.triangles, (void **)&tmp.normals,
                      (void **)&tmp.colors};
    size_t sizes[4] = {3 * sizeof(double) * nv, 3 * sizeof(uint32_t) * nt,
                       (flags & HK_MESH_NORMALS) ? 3 * sizeof(float) * nv : 0,
                       (flags & HK_MESH_COLORS) ? 3 * (size_t)nv : 0};
    size_t caps[4] = {nv, nt, nv, nv};
    hk_mesh *m = obj_new(ctx, OBJ_MESH, sizeof(hk_mesh), sizes, arrs, 4, caps);
    if (!m)
        return NULL;
    tmp.struct_size = sizeof(hk_mesh);
    tmp.flags = flags & (HK_MESH_NORMALS | HK_MESH_COLORS);
    tmp.vertex_count = nv;
    tmp.triangle_count = nt;
    *m = tmp;
    return m;
}

static hk_mesh *h_mesh_copy(hk_ctx *ctx, const hk_mesh *src)
{
    if (!src)
        return NULL;
    hk_mesh *m = h_mesh_new(ctx, src->vertex_count, src->triangle_count, src->flags);
    if (!m)
        return NULL;
    memcpy(m->positions, src->positions, 3 * sizeof(double) * src->vertex_count);
    memcpy(m->triangles, src->triangles, 3 * sizeof(uint32_t) * src->triangle_count);
    if (m->normals && src->normals)
        memcpy(m->normals, src->normals, 3 * sizeof(float) * src->vertex_count);
    if (m->colors && src->colors)
        memcpy(m->colors, src->colors, 3 * (size_t)src->vertex_count);
    return m;
}

static hk_landmarks *h_landmarks_new(hk_ctx *ctx, uint32_t count)
{
    hk_landmarks tmp = {0};
    void **arrs[1] = {(void **)&tmp.items};
    size_t sizes[1] = {sizeof(hk_landmark) * count};
    size_t caps[1] = {count};
    hk_landmarks *l = obj_new(ctx, OBJ_LANDMARKS, sizeof tmp, sizes, arrs, 1, caps);
    if (!l)
        return NULL;
    tmp.struct_size = sizeof tmp;
    tmp.count = count;
    *l = tmp;
    return l;
}

static hk_skeleton *h_skeleton_new(hk_ctx *ctx, uint32_t n)
{
    hk_skeleton tmp = {0};
    void **arrs[1] = {(void **)&tmp.joints};
    size_t sizes[1] = {sizeof(hk_joint) * n};
    size_t caps[1] = {n};
    hk_skeleton *s = obj_new(ctx, OBJ_SKELETON, sizeof tmp, sizes, arrs, 1, caps);
    if (!s)
        return NULL;
    tmp.struct_size = sizeof tmp;
    tmp.joint_count = n;
    *s = tmp;
    for (uint32_t i = 0; i < n; i++)
        s->joints[i].parent = i == 0 ? -1 : 0;
    return s;
}

static hk_segmentation *h_segmentation_new(hk_ctx *ctx, uint32_t nv, uint32_t ns)
{
    hk_segmentation tmp = {0};
    void **arrs[2] = {(void **)&tmp.segments, (void **)&tmp.vertex_segment};
    size_t sizes[2] = {sizeof(hk_segment) * ns, sizeof(uint32_t) * nv};
    size_t caps[2] = {ns, nv};
    hk_segmentation *g = obj_new(ctx, OBJ_SEGMENTATION, sizeof tmp, sizes, arrs, 2, caps);
    if (!g)
        return NULL;
    tmp.struct_size = sizeof tmp;
    tmp.vertex_count = nv;
    tmp.segment_count = ns;
    *g = tmp;
    for (uint32_t i = 0; i < ns; i++)
        g->segments[i].joint = -1;
    return g;
}

static hk_weights *h_weights_new(hk_ctx *ctx, uint32_t nj, uint32_t nv, uint32_t ne)
{
    hk_weights tmp = {0};
    void **arrs[3] = {(void **)&tmp.joint_offset, (void **)&tmp.vertex_index,
                      (void **)&tmp.weight};
    size_t sizes[3] = {sizeof(uint32_t) * ((size_t)nj + 1), sizeof(uint32_t) * ne,
                       sizeof(float) * ne};
    size_t caps[3] = {(size_t)nj + 1, ne, ne};
    hk_weights *w = obj_new(ctx, OBJ_WEIGHTS, sizeof tmp, sizes, arrs, 3, caps);
    if (!w)
        return NULL;
    tmp.struct_size = sizeof tmp;
    tmp.joint_count = nj;
    tmp.vertex_count = nv;
    tmp.entry_count = ne;
    *w = tmp;
    return w;
}

static hk_motion *h_motion_new(hk_ctx *ctx, uint32_t nj, uint32_t nc, uint32_t nf)
{
    hk_motion tmp = {0};
    void **arrs[2] = {(void **)&tmp.joints, (void **)&tmp.frames};
    size_t sizes[2] = {sizeof(hk_motion_joint) * nj, sizeof(double) * (size_t)nc * nf};
    size_t caps[2] = {nj, (size_t)nc * nf};
    hk_motion *m = obj_new(ctx, OBJ_MOTION, sizeof tmp, sizes, arrs, 2, caps);
    if (!m)
        return NULL;
    tmp.struct_size = sizeof tmp;
    tmp.joint_count = nj;
    tmp.channel_count = nc;
    tmp.frame_count = nf;
    tmp.frame_time = 1.0 / 30.0;
    *m = tmp;
    for (uint32_t i = 0; i < nj; i++)
        m->joints[i].parent = i == 0 ? -1 : 0;
    return m;
}

static hk_poses *h_poses_new(hk_ctx *ctx, uint32_t np, uint32_t nj, uint32_t nv)
{
    hk_poses tmp = {0};
    void **arrs[3] = {(void **)&tmp.poses, (void **)&tmp.joint_transforms,
                      (void **)&tmp.positions};
    size_t sizes[3] = {sizeof(hk_pose) * np, sizeof(double) * 16 * (size_t)np * nj,
                       sizeof(double) * 3 * (size_t)np * nv};
    size_t caps[3] = {np, 16 * (size_t)np * nj, 3 * (size_t)np * nv};
    hk_poses *p = obj_new(ctx, OBJ_POSES, sizeof tmp, sizes, arrs, 3, caps);
    if (!p)
        return NULL;
    tmp.struct_size = sizeof tmp;
    tmp.pose_count = np;
    tmp.joint_count = nj;
    tmp.vertex_count = nv;
    *p = tmp;
    for (uint32_t i = 0; i < np; i++)
        p->poses[i].joint = -1;
    return p;
}

/* Is `p` a live host object of the right type whose arrays are still its own? */
static char *check_owned(const hk_runstate *rs, const void *p, int type, const char *what)
{
    hk_obj *o = obj_of(rs, p);
    if (!o || o->type != type)
        return hk_sprintf("the %s slot holds memory the host did not allocate (use the hk_host "
                          "*_new services)",
                          what);
    switch (type) {
    case OBJ_MESH: {
        const hk_mesh *m = p;
        if (m->struct_size != sizeof(hk_mesh) || m->positions != o->arr[0] ||
            m->triangles != o->arr[1] || (m->normals && m->normals != o->arr[2]) ||
            (m->colors && m->colors != o->arr[3]))
            return hk_sprintf("%s: an array pointer or struct_size was changed", what);
        if (m->vertex_count > o->cap[0] || m->triangle_count > o->cap[1])
            return hk_sprintf("%s: %u vertices / %u triangles exceed the %zu / %zu allocated",
                              what, m->vertex_count, m->triangle_count, o->cap[0], o->cap[1]);
        break;
    }
    case OBJ_LANDMARKS: {
        const hk_landmarks *l = p;
        if (l->items != o->arr[0] || l->count > o->cap[0])
            return hk_sprintf("%s: count %u exceeds the %zu allocated, or items was changed",
                              what, l->count, o->cap[0]);
        break;
    }
    case OBJ_SKELETON: {
        const hk_skeleton *s = p;
        if (s->joints != o->arr[0] || s->joint_count > o->cap[0])
            return hk_sprintf("%s: joint_count %u exceeds the %zu allocated", what,
                              s->joint_count, o->cap[0]);
        break;
    }
    case OBJ_SEGMENTATION: {
        const hk_segmentation *g = p;
        if (g->segments != o->arr[0] || g->vertex_segment != o->arr[1] ||
            g->segment_count > o->cap[0] || g->vertex_count > o->cap[1])
            return hk_sprintf("%s: counts exceed the allocation", what);
        break;
    }
    case OBJ_WEIGHTS: {
        const hk_weights *w = p;
        if (w->joint_offset != o->arr[0] || w->vertex_index != o->arr[1] ||
            w->weight != o->arr[2] || (size_t)w->joint_count + 1 > o->cap[0] ||
            w->entry_count > o->cap[1])
            return hk_sprintf("%s: counts exceed the allocation", what);
        break;
    }
    case OBJ_MOTION: {
        const hk_motion *m = p;
        if (m->joints != o->arr[0] || m->frames != o->arr[1] || m->joint_count > o->cap[0] ||
            (size_t)m->channel_count * m->frame_count > o->cap[1])
            return hk_sprintf("%s: counts exceed the allocation", what);
        break;
    }
    case OBJ_POSES: {
        const hk_poses *q = p;
        if (q->poses != o->arr[0] || q->joint_transforms != o->arr[1] ||
            q->positions != o->arr[2] || q->pose_count > o->cap[0] ||
            16 * (size_t)q->pose_count * q->joint_count > o->cap[1] ||
            3 * (size_t)q->pose_count * q->vertex_count > o->cap[2])
            return hk_sprintf("%s: counts exceed the allocation, or an array was changed", what);
        break;
    }
    default:
        break;
    }
    return NULL;
}

static char *check_body_ownership(const hk_runstate *rs, const hk_body *b)
{
    char *bad = NULL;
    if (b->struct_size != sizeof(hk_body))
        return hk_sprintf("hk_body.struct_size was changed");
    if (!bad && b->mesh)
        bad = check_owned(rs, b->mesh, OBJ_MESH, "mesh");
    if (!bad && b->reference)
        bad = check_owned(rs, b->reference, OBJ_MESH, "reference mesh");
    if (!bad && b->landmarks)
        bad = check_owned(rs, b->landmarks, OBJ_LANDMARKS, "landmarks");
    if (!bad && b->skeleton)
        bad = check_owned(rs, b->skeleton, OBJ_SKELETON, "skeleton");
    if (!bad && b->segmentation)
        bad = check_owned(rs, b->segmentation, OBJ_SEGMENTATION, "segmentation");
    if (!bad && b->weights)
        bad = check_owned(rs, b->weights, OBJ_WEIGHTS, "weights");
    if (!bad && b->motion)
        bad = check_owned(rs, b->motion, OBJ_MOTION, "motion");
    if (!bad && b->poses)
        bad = check_owned(rs, b->poses, OBJ_POSES, "poses");
    return bad;
}

/* Releases every object the body no longer references. */
static void collect(hk_runstate *rs, const hk_body *b)
{
    const void *live[8] = {b->mesh,         b->reference, b->landmarks, b->skeleton,
                           b->segmentation, b->weights,   b->motion,    b->poses};
    hk_obj **pp = &rs->objects;
    while (*pp) {
        hk_obj *o = *pp;
        int used = 0;
        for (int i = 0; i < 8; i++)
            used |= live[i] == (const void *)o->payload;
        if (used) {
            pp = &o->next;
        } else {
            *pp = o->next;
            rs->object_bytes -= o->bytes;
            free(o);
        }
    }
}

/* ---- the services ------------------------------------------------------------------------- */

__attribute__((format(printf, 3, 4))) static void h_log(hk_ctx *ctx, hk_log_level level,
                                                         const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    hk_vdiag(level > HK_LOG_DEBUG ? HK_LOG_DEBUG : level, ctx->ps->src->label, fmt, ap);
    va_end(ap);
}

__attribute__((format(printf, 2, 3))) static void h_error(hk_ctx *ctx, const char *fmt, ...)
{
    if (ctx->error)
        return; /* the first error is the cause; later ones are consequences */
    va_list ap;
    va_start(ap, fmt);
    va_list aq;
    va_copy(aq, ap);
    int n = vsnprintf(NULL, 0, fmt, aq);
    va_end(aq);
    ctx->error = hk_xmalloc((size_t)(n > 0 ? n : 0) + 1);
    vsnprintf(ctx->error, (size_t)(n > 0 ? n : 0) + 1, fmt, ap);
    va_end(ap);
}

static int h_cancelled(hk_ctx *ctx)
{
    (void)ctx;
    return hk_cancel_requested();
}

static int h_progress(hk_ctx *ctx, double f)
{
    if (f >= ctx->last_progress + 0.1 || f >= 1.0) {
        hk_diag(HK_LOG_DEBUG, "%s: %3.0f%%", ctx->ps->src->label, 100.0 * (f > 1 ? 1 : f));
        ctx->last_progress = f;
    }
    return hk_cancel_requested();
}

static const hk_plan_option *find_opt(hk_ctx *ctx, const char *name, const char *fn)
{
    const hk_stage *sd = ctx->ps->ref->stage;
    for (uint32_t i = 0; i < sd->option_count; i++)
        if (!strcmp(sd->options[i].name, name))
            return &ctx->ps->options[i];
    if (!ctx->bug)
        ctx->bug = hk_sprintf("%s('%s'): the stage declares no such option", fn, name);
    return NULL;
}

static int h_opt_bool(hk_ctx *ctx, const char *name)
{
    const hk_plan_option *o = find_opt(ctx, name, "opt_bool");
    return o ? o->i != 0 : 0;
}

static int64_t h_opt_int(hk_ctx *ctx, const char *name)
{
    const hk_plan_option *o = find_opt(ctx, name, "opt_int");
    return o ? o->i : 0;
}

static double h_opt_double(hk_ctx *ctx, const char *name)
{
    const hk_plan_option *o = find_opt(ctx, name, "opt_double");
    return o ? o->d : 0.0;
}

static const char *h_opt_string(hk_ctx *ctx, const char *name)
{
    const hk_plan_option *o = find_opt(ctx, name, "opt_string");
    return o ? o->value : "";
}

static int h_opt_is_set(hk_ctx *ctx, const char *name)
{
    const hk_plan_option *o = find_opt(ctx, name, "opt_is_set");
    return o ? o->is_set != 0 : 0;
}

static const char *h_meta_get(hk_ctx *ctx, const char *key)
{
    for (size_t i = 0; i < ctx->rs->meta_count; i++)
        if (!strcmp(ctx->rs->meta[i].key, key))
            return ctx->rs->meta[i].value;
    return NULL;
}

static int h_meta_set(hk_ctx *ctx, const char *key, const char *value)
{
    if (!key || !*key)
        return -1;
    hk_runstate *rs = ctx->rs;
    for (size_t i = 0; i < rs->meta_count; i++)
        if (!strcmp(rs->meta[i].key, key)) {
            free(rs->meta[i].value);
            rs->meta[i].value = hk_strdup(value ? value : "");
            return 0;
        }
    hk_grow(&rs->meta, &rs->meta_cap, rs->meta_count, sizeof *rs->meta);
    rs->meta[rs->meta_count].key = hk_strdup(key);
    rs->meta[rs->meta_count].value = hk_strdup(value ? value : "");
    rs->meta_count++;
    return 0;
}

static void h_metric(hk_ctx *ctx, const char *name, double value, const char *unit)
{
    hk_stage_result *r = ctx->result;
    for (size_t i = 0; i < r->metric_count; i++)
        if (!strcmp(r->metrics[i].name, name)) {
            r->metrics[i].value = value;
            return;
        }
    hk_grow(&r->metrics, &r->metric_cap, r->metric_count, sizeof *r->metrics);
    r->metrics[r->metric_count].name = hk_strdup(name);
    r->metrics[r->metric_count].unit = hk_strdup(unit ? unit : "");
    r->metrics[r->metric_count].value = value;
    r->metric_count++;
}

static const char *h_output_path(hk_ctx *ctx, const char *final_path)
{
    hk_runstate *rs = ctx->rs;
    if (!final_path || !*final_path) {
        h_error(ctx, "output_path: an empty path");
        return NULL;
    }
    for (size_t i = 0; i < rs->output_count; i++)
        if (!strcmp(rs->outputs[i].final_path, final_path)) {
            rs->outputs[i].stage = ctx->stage_index;
            return rs->outputs[i].tmp_path;
        }
    char *dir = hk_dirname(final_path);
    if (hk_mkdirs(dir) != 0) {
        h_error(ctx, "cannot create the output folder '%s': %s", dir, strerror(errno));
        free(dir);
        return NULL;
    }
    const char *base = strrchr(final_path, '/');
    base = base ? base + 1 : final_path;
    /* Hidden, in the same folder so rename() is atomic, and unique per process. */
    char *tmp = hk_sprintf("%s/.%s.hk-tmp-%ld-%u", dir, base, (long)getpid(), rs->tmp_serial++);
    free(dir);
    pthread_mutex_lock(&rs->lock);
    hk_grow(&rs->outputs, &rs->output_cap, rs->output_count, sizeof *rs->outputs);
    hk_output *o = &rs->outputs[rs->output_count];
    o->final_path = hk_strdup(final_path);
    o->tmp_path = tmp;
    o->stage = ctx->stage_index;
    rs->output_count++;
    pthread_mutex_unlock(&rs->lock);
    return tmp;
}

static const void *h_get_extension(hk_ctx *ctx, const char *id);

/* Named fields: a member appended in a later minor cannot shift the others. */
static const hk_host host_services = {
    .struct_size = sizeof(hk_host),
    .abi_version = HK_ABI_VERSION_CURRENT,
    .log = h_log,
    .error = h_error,
    .progress = h_progress,
    .cancelled = h_cancelled,
    .opt_bool = h_opt_bool,
    .opt_int = h_opt_int,
    .opt_double = h_opt_double,
    .opt_string = h_opt_string,
    .opt_is_set = h_opt_is_set,
    .mesh_new = h_mesh_new,
    .mesh_copy = h_mesh_copy,
    .landmarks_new = h_landmarks_new,
    .skeleton_new = h_skeleton_new,
    .segmentation_new = h_segmentation_new,
    .weights_new = h_weights_new,
    .motion_new = h_motion_new,
    .meta_get = h_meta_get,
    .meta_set = h_meta_set,
    .metric = h_metric,
    .output_path = h_output_path,
    .poses_new = h_poses_new,
    .get_extension = h_get_extension,
};

/* ---- running -------------------------------------------------------------------------------- */

static double cpu_seconds(void)
{
    struct rusage ru;
    if (getrusage(RUSAGE_SELF, &ru) != 0)
        return 0;
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

static void discard_outputs(hk_runstate *rs)
{
    for (size_t i = 0; i < rs->output_count; i++)
        unlink(rs->outputs[i].tmp_path);
}

static int commit_outputs(hk_runstate *rs, hk_run_result *res)
{
    for (size_t i = 0; i < rs->output_count; i++) {
        hk_output *o = &rs->outputs[i];
        struct stat st;
        if (stat(o->tmp_path, &st) != 0) {
            res->error = hk_sprintf("stage %zu asked to write '%s' but wrote nothing", o->stage + 1,
                                    o->final_path);
            discard_outputs(rs);
            return -1;
        }
    }
    for (size_t i = 0; i < rs->output_count; i++) {
        hk_output *o = &rs->outputs[i];
        if (rename(o->tmp_path, o->final_path) != 0) {
            res->error = hk_sprintf("cannot move the output into place as '%s': %s",
                                    o->final_path, strerror(errno));
            discard_outputs(rs);
            return -1;
        }
        res->outputs = hk_xrealloc(res->outputs, (res->output_count + 1) * sizeof *res->outputs);
        res->outputs[res->output_count++] = hk_strdup(o->final_path);
    }
    return 0;
}

static void free_runstate(hk_runstate *rs)
{
    while (rs->objects) {
        hk_obj *o = rs->objects;
        rs->objects = o->next;
        free(o);
    }
    for (size_t i = 0; i < rs->meta_count; i++) {
        free(rs->meta[i].key);
        free(rs->meta[i].value);
    }
    free(rs->meta);
    for (size_t i = 0; i < rs->output_count; i++) {
        free(rs->outputs[i].final_path);
        free(rs->outputs[i].tmp_path);
    }
    free(rs->outputs);
}

/* When a stage replaced the mesh or skeleton, data tied to the old one no longer fits. */
/* nv/nj: the mesh's vertex and the skeleton's joint count before the stage, which may have
 * lowered them in place. */
static void drop_stale(hk_body *b, const hk_body *before, uint32_t nv, uint32_t nj,
                       const hk_plan_stage *ps)
{
    int mesh_changed = b->mesh != before->mesh || (b->mesh && b->mesh->vertex_count != nv);
    int skel_changed = b->skeleton != before->skeleton ||
                       (b->skeleton && b->skeleton->joint_count != nj);
    if (mesh_changed && b->segmentation && b->segmentation == before->segmentation) {
        hk_diag(HK_LOG_DEBUG, "%s: the mesh changed, dropping the old segmentation",
                ps->src->label);
        b->segmentation = NULL;
    }
    if ((mesh_changed || skel_changed) && b->weights && b->weights == before->weights) {
        hk_diag(HK_LOG_DEBUG, "%s: the mesh or skeleton changed, dropping the old weights",
                ps->src->label);
        b->weights = NULL;
    }
    /* Unposed poses (vertex_count 0) depend only on the skeleton. */
    if ((skel_changed || (mesh_changed && b->poses && b->poses->vertex_count)) && b->poses &&
        b->poses == before->poses) {
        hk_diag(HK_LOG_DEBUG, "%s: the mesh or skeleton changed, dropping the old poses",
                ps->src->label);
        b->poses = NULL;
    }
}

/* ---- extensions ------------------------------------------------------------------------------ */

/* hanimkit.mesh_reader/1: runs the reader stage for the file's extension inside the calling
 * stage, on a scratch body and metadata, and hands the mesh over to the caller's run. */
static char *check_not_empty(const hk_body *b);

static hk_mesh *h_read_mesh(hk_ctx *ctx, const char *path)
{
    if (!path || !*path) {
        h_error(ctx, "read_mesh: an empty path");
        return NULL;
    }
    const hk_registry *reg = ctx->rs->plan ? ctx->rs->plan->reg : NULL;
    const hk_stage_ref *reader = reg ? hk_registry_find_reader(reg, path, HK_SLOT_MESH) : NULL;
    if (!reader) {
        h_error(ctx, "%s: no reader stage that provides a mesh handles this file's extension "
                     "(`hanimkit plugins` lists the readers)",
                path);
        return NULL;
    }
    struct stat sb;
    errno = 0;
    if (stat(path, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        h_error(ctx, "cannot read '%s': %s", path, errno ? strerror(errno) : "not a regular file");
        return NULL;
    }
    const hk_stage *rd = reader->stage;
    hk_plan_option *opts = hk_xcalloc(rd->option_count + 1, sizeof *opts);
    char *label = hk_sprintf("%s/%s", ctx->ps->src->label, rd->id);
    hk_mesh *mesh = NULL;
    int ready = 1;
    for (uint32_t i = 0; i < rd->option_count && ready; i++) {
        const hk_option_spec *sp = &rd->options[i];
        int is_path = !strcmp(sp->name, "path");
        opts[i].spec = sp;
        opts[i].is_set = is_path;
        opts[i].value = hk_strdup(is_path ? path : sp->default_value ? sp->default_value : "");
        char *bad = NULL;
        if (!is_path && !sp->default_value)
            bad = hk_sprintf("its option '%s' has no default", sp->name);
        else
            bad = hk_option_check(sp, opts[i].value, &opts[i].i, &opts[i].d);
        if (bad) {
            h_error(ctx, "cannot read '%s' with %s: %s", path, rd->id, bad);
            free(bad);
            ready = 0;
        }
    }
    if (ready) {
        hk_pl_stage src = {0};
        src.id = (char *)rd->id;
        src.label = label;
        hk_plan_stage ps = {0};
        ps.src = &src;
        ps.ref = reader;
        ps.active = 1;
        ps.options = opts;
        hk_runstate sub = {0};
        sub.plan = ctx->rs->plan;
        hk_stage_result sr = {0};
        hk_ctx rc = {0};
        rc.rs = &sub;
        rc.ps = &ps;
        rc.stage_index = ctx->stage_index;
        rc.result = &sr;
        hk_body scratch = {0};
        scratch.struct_size = sizeof scratch;
        hk_status st = rd->run(&rc, &host_services, &scratch);
        char *bad = NULL;
        if (rc.bug)
            bad = hk_sprintf("the reader misused the host API: %s", rc.bug);
        else if (st != HK_OK)
            bad = hk_sprintf("%s (%s)", rc.error ? rc.error : "the reader gave no reason",
                             hk_status_string(st));
        else if (!scratch.mesh)
            bad = hk_sprintf("the reader returned success but no mesh");
        else if (!(bad = check_owned(&sub, scratch.mesh, OBJ_MESH, "mesh"))) {
            hk_body only = {0};
            only.struct_size = sizeof only;
            only.mesh = scratch.mesh;
            bad = hk_body_check(&only);
            if (!bad)
                bad = check_not_empty(&only);
        }
        if (bad) {
            h_error(ctx, "cannot read '%s' with %s: %s", path, rd->id, bad);
            free(bad);
        } else {
            /* Move the mesh's object into the caller's run; the rest of the scratch run goes. */
            for (hk_obj **pp = &sub.objects; *pp; pp = &(*pp)->next)
                if ((void *)(*pp)->payload == (void *)scratch.mesh) {
                    hk_obj *o = *pp;
                    *pp = o->next;
                    sub.object_bytes -= o->bytes;
                    o->next = ctx->rs->objects;
                    ctx->rs->objects = o;
                    ctx->rs->object_bytes += o->bytes;
                    mesh = scratch.mesh;
                    break;
                }
        }
        for (size_t k = 0; k < sr.metric_count; k++) {
            free(sr.metrics[k].name);
            free(sr.metrics[k].unit);
        }
        free(sr.metrics);
        free(rc.error);
        free(rc.bug);
        discard_outputs(&sub);
        free_runstate(&sub);
    }
    for (uint32_t i = 0; i < rd->option_count; i++)
        free(opts[i].value);
    free(opts);
    free(label);
    return mesh;
}

static const hk_ext_mesh_reader mesh_reader_ext = {sizeof(hk_ext_mesh_reader), 0, h_read_mesh};

static const void *h_get_extension(hk_ctx *ctx, const char *id)
{
    (void)ctx;
    if (id && !strcmp(id, HK_EXT_MESH_READER))
        return &mesh_reader_ext;
    return NULL;
}

/* ---- leftovers and the timeout ------------------------------------------------------------ */

/* The process id in a temporary's name (NAME.hk-tmp-PID or NAME.hk-tmp-PID-N), or -1. */
static long tmp_owner(const char *name)
{
    const char *p = strstr(name, ".hk-tmp-");
    if (!p)
        return -1;
    p += strlen(".hk-tmp-");
    char *end;
    long pid = strtol(p, &end, 10);
    if (end == p || pid <= 0 || *p == '-' || *p == '+')
        return -1;
    if (*end == '-') {
        const char *q = end + 1;
        if (!*q)
            return -1;
        while (*q >= '0' && *q <= '9')
            q++;
        end = (char *)q;
    }
    return *end ? -1 : pid;
}

size_t hk_remove_dead_temporaries(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    size_t n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        long pid = tmp_owner(e->d_name);
        /* kill(pid, 0) fails with ESRCH only when no such process exists (EPERM: it lives) */
        if (pid <= 0 || pid == (long)getpid() || kill((pid_t)pid, 0) == 0 || errno != ESRCH)
            continue;
        char *p = hk_path_join(dir, e->d_name);
        if (unlink(p) == 0) {
            hk_diag(HK_LOG_INFO, "removed '%s', left by process %ld, which is gone", p, pid);
            n++;
        }
        free(p);
    }
    closedir(d);
    return n;
}

typedef struct watchdog {
    pthread_mutex_t mu;
    pthread_cond_t cv;
    int done;
    double timeout_s;
    hk_runstate *rs;
    pthread_t thread;
} watchdog;

static int wait_until(watchdog *w, double seconds)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    double whole = floor(seconds);
    ts.tv_sec += (time_t)whole;
    ts.tv_nsec += (long)((seconds - whole) * 1e9);
    if (ts.tv_nsec >= 1000000000L) {
        ts.tv_sec++;
        ts.tv_nsec -= 1000000000L;
    }
    pthread_mutex_lock(&w->mu);
    while (!w->done && pthread_cond_timedwait(&w->cv, &w->mu, &ts) == 0)
        ;
    int done = w->done;
    pthread_mutex_unlock(&w->mu);
    return done;
}

/* A thread, not an alarm handler: ending a deaf stage means walking the outputs list and
 * printing, which a signal handler may not do. */
static void *watchdog_main(void *arg)
{
    watchdog *w = arg;
    if (wait_until(w, w->timeout_s))
        return NULL;
    timed_out_flag = 1;
    hk_request_cancel();
    if (wait_until(w, HK_TIMEOUT_GRACE_S))
        return NULL;
    /* the stage ignores cancellation: end the process, leaving nothing behind */
    pthread_mutex_lock(&w->rs->lock);
    for (size_t i = 0; i < w->rs->output_count; i++)
        unlink(w->rs->outputs[i].tmp_path);
    fprintf(stderr, "hanimkit: error: stage '%s' timed out after %g s and did not stop within "
                    "%g s of being cancelled; ended\n",
            running_stage, w->timeout_s, HK_TIMEOUT_GRACE_S);
    fflush(stderr);
    _exit(1);
}

/* The folder an output goes to must be one the run can write, and that is known before the
 * first stage: a folder that is a file, or not writable, would otherwise surface only when
 * the outputs are committed, after all the work. Missing folders are created at commit time,
 * so for them the nearest existing ancestor is checked; a probe file shows writability
 * (access() says yes to root on a folder a mount makes read-only to it). */
static char *check_output_folder(const char *dir)
{
    char *d = hk_strdup(dir);
    struct stat st;
    for (;;) {
        if (stat(d, &st) == 0)
            break;
        char *up = hk_dirname(d);
        int top = !strcmp(up, d);
        free(d);
        d = up;
        if (top)
            break;
    }
    char *err = NULL;
    if (stat(d, &st) != 0) {
        err = hk_sprintf("the output folder '%s' cannot be created: no part of it exists", dir);
    } else if (!S_ISDIR(st.st_mode)) {
        err = !strcmp(d, dir) ? hk_sprintf("the output folder '%s' is a file, not a folder", dir)
                              : hk_sprintf("the output folder '%s' cannot be created: '%s' is a "
                                           "file, not a folder", dir, d);
    } else {
        char *probe = hk_sprintf("%s/.hanimkit-probe-%ld", d, (long)getpid());
        int fd = open(probe, O_WRONLY | O_CREAT | O_EXCL, 0600);
        if (fd < 0)
            err = !strcmp(d, dir)
                      ? hk_sprintf("the output folder '%s' is not writable: %s", dir,
                                   strerror(errno))
                      : hk_sprintf("the output folder '%s' cannot be created: '%s' is not "
                                   "writable: %s", dir, d, strerror(errno));
        else {
            close(fd);
            unlink(probe);
        }
        free(probe);
    }
    free(d);
    return err;
}

static char *check_output_folders(const hk_plan *plan)
{
    char *checked = NULL;
    for (size_t i = 0; i < plan->stage_count; i++) {
        const hk_plan_stage *ps = &plan->stages[i];
        const hk_stage *sd = ps->ref->stage;
        if (!ps->active)
            continue;
        for (uint32_t k = 0; k < sd->option_count; k++) {
            if (sd->options[k].type != HK_OPT_OUTPUT || !ps->options[k].value ||
                !*ps->options[k].value)
                continue;
            char *dir = hk_dirname(ps->options[k].value);
            char *err = NULL;
            if (!checked || strcmp(checked, dir)) {
                err = check_output_folder(dir);
                if (!err)
                    hk_remove_dead_temporaries(dir);
            }
            free(checked);
            checked = dir;
            if (err) {
                free(checked);
                return err;
            }
        }
    }
    free(checked);
    return NULL;
}

/* A mesh without a single triangle of non-zero area is no surface, and no later stage can use
 * it: a reader, cleaner or simplifier that ends there failed, whatever it returned. (Tiny but
 * real meshes, a lone triangle or a quad, are left alone.) */
/* Triangles of non-zero area, counted up to limit (the scan stops there). */
static uint32_t count_proper_triangles(const hk_mesh *m, uint32_t limit)
{
    uint32_t n = 0;
    for (uint32_t t = 0; t < m->triangle_count && n < limit; t++) {
        const double *a = m->positions + 3 * (size_t)m->triangles[3 * (size_t)t];
        const double *b = m->positions + 3 * (size_t)m->triangles[3 * (size_t)t + 1];
        const double *c = m->positions + 3 * (size_t)m->triangles[3 * (size_t)t + 2];
        double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
               z = u[0] * v[1] - u[1] * v[0];
        n += x != 0 || y != 0 || z != 0;
    }
    return n;
}

static char *check_not_empty(const hk_body *b)
{
    const hk_mesh *m[2] = {b->mesh, b->reference};
    const char *what[2] = {"mesh", "reference mesh"};
    for (int k = 0; k < 2; k++) {
        if (!m[k])
            continue;
        if (m[k]->triangle_count == 0)
            return hk_sprintf("left an empty %s (%u vertices, 0 triangles)", what[k],
                              m[k]->vertex_count);
        if (count_proper_triangles(m[k], 1) == 0)
            return hk_sprintf("left a %s with no surface: none of its %u triangles has a "
                              "non-zero area",
                              what[k], m[k]->triangle_count);
    }
    return NULL;
}

int hk_run_plan(const hk_plan *plan, const hk_run_options *opts, hk_run_result *res)
{
    memset(res, 0, sizeof *res);
    hk_runstate rs = {0};
    rs.plan = plan;
    hk_body body = {0};
    body.struct_size = sizeof body;
    double t0 = hk_now();
    res->stages = hk_xcalloc(plan->stage_count + 1, sizeof *res->stages);
    res->stage_count = plan->stage_count;
    int ok = 1;
    pthread_mutex_init(&rs.lock, NULL);
    timed_out_flag = 0;
    watchdog wd = {.done = 0, .rs = &rs};
    int wd_running = 0;
    if (opts && opts->timeout_s > 0) {
        pthread_mutex_init(&wd.mu, NULL);
        pthread_cond_init(&wd.cv, NULL);
        wd.timeout_s = opts->timeout_s;
        wd_running = pthread_create(&wd.thread, NULL, watchdog_main, &wd) == 0;
    }
    for (size_t i = 0; i < plan->stage_count; i++) {
        res->stages[i].label = hk_strdup(plan->stages[i].src->label);
        res->stages[i].id = hk_strdup(plan->stages[i].src->id);
    }
    res->error = check_output_folders(plan);
    if (res->error)
        ok = 0;
    for (size_t i = 0; i < plan->stage_count && ok; i++) {
        const hk_plan_stage *ps = &plan->stages[i];
        hk_stage_result *sr = &res->stages[i];
        if (!ps->active)
            continue;
        if (hk_cancel_requested()) {
            res->error = timed_out_flag
                             ? hk_sprintf("timed out after %g s, before stage '%s'",
                                          opts->timeout_s, ps->src->label)
                             : hk_sprintf("cancelled before stage '%s'", ps->src->label);
            ok = 0;
            break;
        }
        hk_diag(HK_LOG_DEBUG, "running stage '%s' (%s)", ps->src->label, ps->src->id);
        hk_ctx ctx = {&rs, ps, i, sr, NULL, NULL, 0};
        hk_body before = body;
        uint32_t nv_before = body.mesh ? body.mesh->vertex_count : 0;
        uint32_t nj_before = body.skeleton ? body.skeleton->joint_count : 0;
        double w0 = hk_now(), c0 = cpu_seconds();
        set_running_stage(ps->src->label);
        hk_status st = ps->ref->stage->run(&ctx, &host_services, &body);
        set_running_stage(NULL);
        sr->wall_s = hk_now() - w0;
        sr->cpu_s = cpu_seconds() - c0;
        sr->peak_rss_kb = hk_peak_rss_kb();
        sr->ran = 1;
        sr->status = st;
        if (ctx.bug) {
            res->error = hk_sprintf("stage '%s' misused the host API: %s", ps->src->label,
                                    ctx.bug);
            ok = 0;
        } else if (st != HK_OK || hk_cancel_requested()) {
            /* a signal during a stage that did not poll still stops the run: a stage may have
             * finished on half of its work, and nothing may be committed after a signal */
            if (timed_out_flag)
                res->error = hk_sprintf("stage '%s' timed out after %g s", ps->src->label,
                                        opts->timeout_s);
            else if (st == HK_ERR_CANCELLED || hk_cancel_requested())
                res->error = hk_sprintf("stage '%s' was cancelled", ps->src->label);
            else
                res->error = hk_sprintf("stage '%s' failed (%s): %s", ps->src->label,
                                        hk_status_string(st),
                                        ctx.error ? ctx.error : "the stage gave no reason");
            ok = 0;
        } else {
            drop_stale(&body, &before, nv_before, nj_before, ps);
            char *bad = check_body_ownership(&rs, &body);
            if (!bad)
                bad = hk_body_check(&body);
            if (bad) {
                res->error = hk_sprintf("stage '%s' wrote invalid data: %s", ps->src->label, bad);
                free(bad);
                ok = 0;
            }
            if (ok && (bad = check_not_empty(&body))) {
                res->error = hk_sprintf("stage '%s' %s", ps->src->label, bad);
                free(bad);
                ok = 0;
            }
            uint32_t missing = 0;
            const uint32_t slots[8] = {HK_SLOT_MESH,         HK_SLOT_REFERENCE, HK_SLOT_LANDMARKS,
                                       HK_SLOT_SKELETON,     HK_SLOT_SEGMENTATION,
                                       HK_SLOT_WEIGHTS,      HK_SLOT_MOTION,    HK_SLOT_POSES};
            const void *now[8] = {body.mesh,         body.reference, body.landmarks,
                                  body.skeleton,     body.segmentation, body.weights,
                                  body.motion,       body.poses};
            for (int k = 0; k < 8; k++)
                if ((ps->ref->stage->provides & slots[k]) && !now[k])
                    missing |= slots[k];
            if (ok && missing) {
                char b1[128];
                res->error = hk_sprintf("stage '%s' returned success but did not provide %s",
                                        ps->src->label, hk_slot_names(missing, b1, sizeof b1));
                ok = 0;
            }
            /* Every output option of the stage must have been written. */
            const hk_stage *sd = ps->ref->stage;
            for (uint32_t k = 0; ok && k < sd->option_count; k++) {
                if (sd->options[k].type != HK_OPT_OUTPUT || !*ps->options[k].value)
                    continue;
                int found = 0;
                for (size_t m = 0; m < rs.output_count; m++)
                    found |= !strcmp(rs.outputs[m].final_path, ps->options[k].value);
                if (!found) {
                    res->error = hk_sprintf("stage '%s' returned success but did not write its "
                                            "output '%s' (%s)",
                                            ps->src->label, sd->options[k].name,
                                            ps->options[k].value);
                    ok = 0;
                }
            }
        }
        free(ctx.error);
        free(ctx.bug);
        collect(&rs, &body);
        if (!ok)
            hk_diag(HK_LOG_DEBUG, "stage '%s' stopped the run", ps->src->label);
    }
    if (wd_running) {
        pthread_mutex_lock(&wd.mu);
        wd.done = 1;
        pthread_cond_signal(&wd.cv);
        pthread_mutex_unlock(&wd.mu);
        pthread_join(wd.thread, NULL);
    }
    if (opts && opts->timeout_s > 0) {
        pthread_mutex_destroy(&wd.mu);
        pthread_cond_destroy(&wd.cv);
    }
    if (ok && opts && opts->inspect)
        opts->inspect(&body, rs.meta, rs.meta_count, opts->user);
    if (ok && hk_cancel_requested()) {
        res->error = hk_sprintf("cancelled before the outputs were committed");
        ok = 0;
    }
    if (ok)
        ok = commit_outputs(&rs, res) == 0;
    else
        discard_outputs(&rs);
    res->ok = ok;
    res->wall_s = hk_now() - t0;
    res->peak_rss_kb = hk_peak_rss_kb();
    free_runstate(&rs);
    pthread_mutex_destroy(&rs.lock);
    return ok ? 0 : 1;
}

void hk_run_result_free(hk_run_result *res)
{
    for (size_t i = 0; i < res->stage_count; i++) {
        hk_stage_result *s = &res->stages[i];
        free(s->label);
        free(s->id);
        for (size_t k = 0; k < s->metric_count; k++) {
            free(s->metrics[k].name);
            free(s->metrics[k].unit);
        }
        free(s->metrics);
    }
    free(res->stages);
    for (size_t i = 0; i < res->output_count; i++)
        free(res->outputs[i]);
    free(res->outputs);
    free(res->error);
    memset(res, 0, sizeof *res);
}

char *hk_run_report_json(const hk_plan *plan, const hk_run_result *res)
{
    hk_json j = {0};
    j.pretty = 1;
    hk_json_begin_object(&j);
    hk_json_kv_string(&j, "hanimkit", HANIMKIT_VERSION);
    hk_json_kv_string(&j, "pipeline", plan->pl->path);
    hk_json_kv_string(&j, "name", plan->pl->name);
    hk_json_kv_string(&j, "status", res->ok ? "ok" : "failed");
    hk_json_kv_string(&j, "error", res->ok ? NULL : res->error);
    hk_json_kv_number(&j, "wall_s", res->wall_s);
    hk_json_kv_int(&j, "peak_rss_kb", res->peak_rss_kb);
    hk_json_key(&j, "inputs");
    hk_json_begin_object(&j);
    for (size_t i = 0; i < plan->input_count; i++)
        hk_json_kv_string(&j, plan->inputs[i].key, plan->inputs[i].value);
    hk_json_end_object(&j);
    hk_json_key(&j, "outputs");
    hk_json_begin_array(&j);
    for (size_t i = 0; i < res->output_count; i++)
        hk_json_string(&j, res->outputs[i]);
    hk_json_end_array(&j);
    hk_json_key(&j, "stages");
    hk_json_begin_array(&j);
    for (size_t i = 0; i < res->stage_count; i++) {
        const hk_stage_result *s = &res->stages[i];
        const hk_plan_stage *ps = &plan->stages[i];
        hk_json_begin_object(&j);
        hk_json_kv_string(&j, "label", s->label);
        hk_json_kv_string(&j, "id", s->id);
        hk_json_kv_string(&j, "version", ps->ref ? ps->ref->stage->version : NULL);
        hk_json_kv_string(&j, "status", !ps->active            ? "skipped"
                                        : !s->ran              ? "not run"
                                        : s->status == HK_OK ? "ok"
                                                             : hk_status_string(s->status));
        hk_json_key(&j, "options");
        hk_json_begin_object(&j);
        if (ps->ref)
            for (uint32_t k = 0; k < ps->ref->stage->option_count; k++)
                hk_json_kv_string(&j, ps->ref->stage->options[k].name, ps->options[k].value);
        hk_json_end_object(&j);
        if (s->ran) {
            hk_json_kv_number(&j, "wall_s", s->wall_s);
            hk_json_kv_number(&j, "cpu_s", s->cpu_s);
            hk_json_kv_int(&j, "peak_rss_kb", s->peak_rss_kb);
        }
        hk_json_key(&j, "metrics");
        hk_json_begin_object(&j);
        for (size_t k = 0; k < s->metric_count; k++) {
            char *name = hk_sprintf("%s.%s", s->label, s->metrics[k].name);
            hk_json_key(&j, name);
            free(name);
            hk_json_begin_object(&j);
            hk_json_kv_number(&j, "value", s->metrics[k].value);
            hk_json_kv_string(&j, "unit", s->metrics[k].unit);
            hk_json_end_object(&j);
        }
        hk_json_end_object(&j);
        hk_json_end_object(&j);
    }
    hk_json_end_array(&j);
    hk_json_end_object(&j);
    hk_sb_add(&j.out, "\n");
    return j.out.s;
}

int hk_write_file_atomic(const char *path, const char *text, size_t len)
{
    char *dir = hk_dirname(path);
    if (hk_mkdirs(dir) != 0) {
        free(dir);
        return -1;
    }
    free(dir);
    char *tmp = hk_sprintf("%s.hk-tmp-%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "wb");
    int ok = f != NULL;
    if (f) {
        ok = fwrite(text, 1, len, f) == len;
        ok = (fflush(f) == 0) && ok;
        ok = (fsync(fileno(f)) == 0 || errno == EINVAL) && ok;
        ok = (fclose(f) == 0) && ok;
    }
    if (ok)
        ok = rename(tmp, path) == 0;
    if (!ok)
        unlink(tmp);
    free(tmp);
    return ok ? 0 : -1;
}
