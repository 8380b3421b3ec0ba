/*
 * hanimkit.h - the public, versioned C ABI between the hanimkit host and its stage plugins.
 *
 * Rules of this ABI (see docs/abi.md for the long form):
 *  - HK_ABI_MAJOR changes only on a breaking change; the host refuses a plugin of another major.
 *  - A minor version only appends: new fields go at the END of a struct, new functions at the END
 *    of hk_host, new enum values after the last one. Every struct that crosses the boundary starts
 *    with a uint32_t struct_size, so either side can tell which fields the other side knows.
 *  - The host owns every data buffer in hk_body. A stage allocates new data only through the
 *    hk_host *_new() services and never frees anything it did not malloc itself. Objects the body
 *    no longer references after a stage returns are released by the host.
 *  - Threading: the host calls a stage from one thread; hk_host services may be called only from
 *    the thread that called the stage, except hk_host.cancelled(), which is [thread-safe].
 *  - Enums are pinned to 32 bits.
 *  - Declarations added after 1.0 say "added in 1.x". A plugin built for an older minor never
 *    sees a field it does not know: it reads only what its own header declares.
 */
#ifndef HANIMKIT_H
#define HANIMKIT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HK_ABI_MAJOR 1
#define HK_ABI_MINOR 2
#define HK_ABI_VERSION(major, minor) (((uint32_t)(major) << 16) | (uint32_t)(minor))
#define HK_ABI_VERSION_CURRENT HK_ABI_VERSION(HK_ABI_MAJOR, HK_ABI_MINOR)
#define HK_ABI_VERSION_MAJOR(v) ((uint32_t)(v) >> 16)
#define HK_ABI_VERSION_MINOR(v) ((uint32_t)(v)&0xffffu)

/* The one data symbol every plugin exports (see HK_PLUGIN_DEFINE in hanimkit_plugin.h). */
#define HK_PLUGIN_ENTRY_SYMBOL "hanimkit_plugin_entry"

/* Fixed name length, including the terminating NUL, for landmarks, joints and segments. */
#define HK_NAME_MAX 64

typedef enum hk_status {
    HK_OK = 0,
    HK_ERR_INPUT = 1,     /* bad input data or file: the user's fault, a clear message is set */
    HK_ERR_FAILED = 2,    /* the algorithm could not produce a result */
    HK_ERR_CANCELLED = 3, /* hk_host.cancelled() said stop */
    HK_ERR_NOMEM = 4,
    HK_ERR_INTERNAL = 5, /* a bug */
    HK_STATUS_FORCE32 = 0x7fffffff
} hk_status;

/* A short English name for a status, for messages: "ok", "bad input", "failed", ... Inline, so
 * a plugin needs nothing to link (added in 1.1). */
static inline const char *hk_status_string(hk_status status)
{
    switch (status) {
    case HK_OK: return "ok";
    case HK_ERR_INPUT: return "bad input";
    case HK_ERR_FAILED: return "failed";
    case HK_ERR_CANCELLED: return "cancelled";
    case HK_ERR_NOMEM: return "out of memory";
    case HK_ERR_INTERNAL: return "internal error";
    default: return "unknown status";
    }
}

typedef enum hk_log_level {
    HK_LOG_ERROR = 0,
    HK_LOG_WARN = 1,
    HK_LOG_INFO = 2,
    HK_LOG_DEBUG = 3,
    HK_LOG_FORCE32 = 0x7fffffff
} hk_log_level;

/* ---------------------------------------------------------------------------------------------
 * Data. All arrays are owned by the host; counts sit beside every array.
 * Coordinates are whatever frame and units the pipeline is in at that point (hk_host.meta_get
 * "units" and "frame" tell, when a stage set them); the H-Anim frame is metres, +Y up, facing +Z.
 * ------------------------------------------------------------------------------------------- */

typedef enum hk_mesh_flags {
    HK_MESH_NORMALS = 1u << 0, /* normals != NULL */
    HK_MESH_COLORS = 1u << 1,  /* colors != NULL */
    HK_MESH_FLAGS_FORCE32 = 0x7fffffff
} hk_mesh_flags;

typedef struct hk_mesh {
    uint32_t struct_size;
    uint32_t flags;          /* hk_mesh_flags */
    uint32_t vertex_count;
    uint32_t triangle_count;
    double *positions;       /* 3 * vertex_count */
    float *normals;          /* 3 * vertex_count, unit length, or NULL */
    uint8_t *colors;         /* 3 * vertex_count, sRGB 0..255, or NULL */
    uint32_t *triangles;     /* 3 * triangle_count, counter-clockwise seen from outside */
} hk_mesh;

typedef enum hk_landmark_flags {
    HK_LANDMARK_PRESENT = 1u << 0,   /* point is valid; absent landmarks keep their name */
    HK_LANDMARK_UNMATCHED = 1u << 1, /* name matched no canonical landmark name */
    HK_LANDMARK_DUPLICATE = 1u << 2, /* another row already had this canonical name */
    HK_LANDMARK_FLAGS_FORCE32 = 0x7fffffff
} hk_landmark_flags;

typedef struct hk_landmark {
    char name[HK_NAME_MAX];        /* canonical CAESAR name, e.g. "Lt. Acromion" */
    char source_name[HK_NAME_MAX]; /* the spelling found in the file ("" when generated) */
    double point[3];
    uint32_t flags; /* hk_landmark_flags */
    uint32_t reserved;
} hk_landmark;

typedef struct hk_landmarks {
    uint32_t struct_size;
    uint32_t count;
    hk_landmark *items;
} hk_landmarks;

typedef struct hk_joint {
    char name[HK_NAME_MAX]; /* H-Anim joint name, e.g. "l_elbow" */
    int32_t parent;         /* index of the parent joint (< own index), -1 for the root */
    uint32_t reserved;
    double center[3];
} hk_joint;

typedef struct hk_skeleton {
    uint32_t struct_size;
    uint32_t joint_count;
    uint32_t loa;           /* H-Anim level of articulation */
    uint32_t reserved;
    hk_joint *joints;       /* parents come before their children */
} hk_skeleton;

typedef struct hk_segment {
    char name[HK_NAME_MAX]; /* H-Anim segment name, e.g. "l_forearm" */
    int32_t joint;          /* index of the skeleton joint that moves this segment */
    uint32_t reserved;
} hk_segment;

typedef struct hk_segmentation {
    uint32_t struct_size;
    uint32_t vertex_count;  /* equals the mesh's vertex_count */
    uint32_t segment_count;
    uint32_t reserved;
    hk_segment *segments;   /* segment_count */
    uint32_t *vertex_segment; /* vertex_count: the segment of each vertex, < segment_count */
} hk_segmentation;

/* Skin weights in compressed-row form, one row per joint:
 * joint j influences vertex_index[k] with weight[k] for k in [joint_offset[j], joint_offset[j+1]). */
typedef struct hk_weights {
    uint32_t struct_size;
    uint32_t joint_count;   /* equals the skeleton's joint_count */
    uint32_t vertex_count;  /* equals the mesh's vertex_count */
    uint32_t entry_count;
    uint32_t *joint_offset; /* joint_count + 1, joint_offset[joint_count] == entry_count */
    uint32_t *vertex_index; /* entry_count, strictly increasing within a joint's row */
    float *weight;          /* entry_count, in [0,1]; each vertex's weights sum to 1 */
} hk_weights;

typedef enum hk_channel {
    HK_CHANNEL_XPOSITION = 0,
    HK_CHANNEL_YPOSITION = 1,
    HK_CHANNEL_ZPOSITION = 2,
    HK_CHANNEL_XROTATION = 3, /* degrees, applied in the order the channels are listed */
    HK_CHANNEL_YROTATION = 4,
    HK_CHANNEL_ZROTATION = 5,
    HK_CHANNEL_FORCE32 = 0x7fffffff
} hk_channel;

#define HK_MOTION_MAX_CHANNELS 6

typedef struct hk_motion_joint {
    char name[HK_NAME_MAX];
    int32_t parent;                           /* < own index, -1 for the root */
    uint32_t channel_count;                   /* 0..HK_MOTION_MAX_CHANNELS */
    uint32_t first_channel;                   /* column of its first channel in a frame row */
    uint32_t channels[HK_MOTION_MAX_CHANNELS]; /* hk_channel, in file order */
    uint32_t has_end;                         /* an end site follows this joint */
    double offset[3];                         /* rest offset from the parent */
    double end_offset[3];                     /* end site offset, when has_end */
} hk_motion_joint;

typedef struct hk_motion {
    uint32_t struct_size;
    uint32_t joint_count;
    uint32_t channel_count; /* columns per frame */
    uint32_t frame_count;
    double frame_time;      /* seconds, > 0 */
    hk_motion_joint *joints;
    double *frames;         /* frame_count * channel_count, row-major */
} hk_motion;

/* Poses (added in 1.1): named test poses or motion frames of the current skeleton and, once a
 * deformer ran, the posed mesh of each. */
typedef enum hk_pose_kind {
    HK_POSE_REST = 0,  /* the rest pose itself */
    HK_POSE_BEND = 1,  /* flexion/abduction of `joint` about `axis` by `angle` */
    HK_POSE_TWIST = 2, /* rotation of `joint` about its bone axis by `angle` */
    HK_POSE_FRAME = 3, /* a frame of the motion slot; `frame` says which */
    HK_POSE_KIND_FORCE32 = 0x7fffffff
} hk_pose_kind;

typedef struct hk_pose {
    char name[HK_NAME_MAX]; /* e.g. "l_elbow_flex_090", "frame_000120" */
    uint32_t kind;          /* hk_pose_kind */
    int32_t joint;          /* skeleton joint the pose exercises, -1 for a whole-body pose */
    double angle;           /* degrees (0 for REST and FRAME) */
    double axis[3];         /* unit rotation axis in the rest (world) frame; 0 for REST/FRAME */
    uint32_t frame;         /* motion frame index for FRAME, else 0 */
    uint32_t reserved;
} hk_pose;

/* A set of poses of the current skeleton and, once a deformer ran, the posed mesh of each. */
typedef struct hk_poses {
    uint32_t struct_size;
    uint32_t pose_count;
    uint32_t joint_count;     /* equals the skeleton's joint_count */
    uint32_t vertex_count;    /* 0 before a deformer ran; else equals the mesh's vertex_count */
    hk_pose *poses;           /* pose_count */
    double *joint_transforms; /* pose_count * joint_count * 16: for each pose and joint the
                                 world skinning matrix (posed world transform times inverse
                                 rest world transform), column-major 4x4 */
    double *positions;        /* pose_count * vertex_count * 3 posed vertices; NULL when
                                 vertex_count == 0 */
} hk_poses;

/* Everything that flows through a pipeline. A NULL slot is simply absent. */
typedef struct hk_body {
    uint32_t struct_size;
    uint32_t reserved;
    hk_mesh *mesh;
    hk_mesh *reference;         /* untouched copy of the scan, for colour transfer and metrics */
    hk_landmarks *landmarks;
    hk_skeleton *skeleton;
    hk_segmentation *segmentation;
    hk_weights *weights;
    hk_motion *motion;
    hk_poses *poses; /* added in 1.1 */
} hk_body;

/* Slot bits for hk_stage.requires / hk_stage.provides. */
typedef enum hk_slot {
    HK_SLOT_MESH = 1u << 0,
    HK_SLOT_REFERENCE = 1u << 1,
    HK_SLOT_LANDMARKS = 1u << 2,
    HK_SLOT_SKELETON = 1u << 3,
    HK_SLOT_SEGMENTATION = 1u << 4,
    HK_SLOT_WEIGHTS = 1u << 5,
    HK_SLOT_MOTION = 1u << 6,
    HK_SLOT_POSES = 1u << 7, /* added in 1.1 */
    HK_SLOT_FORCE32 = 0x7fffffff
} hk_slot;

/* ---------------------------------------------------------------------------------------------
 * Options. A stage declares its options; the host checks a pipeline's values against the spec
 * (type, range, choices) before anything runs and fills in defaults, so hk_host.opt_*() always
 * answer for a declared option.
 * ------------------------------------------------------------------------------------------- */

typedef enum hk_option_type {
    HK_OPT_BOOL = 0,
    HK_OPT_INT = 1,    /* int64; min/max apply */
    HK_OPT_DOUBLE = 2, /* finite double; min/max apply */
    HK_OPT_STRING = 3,
    HK_OPT_ENUM = 4,   /* one of choices */
    HK_OPT_PATH = 5,   /* a file to read; the host checks it exists before the run */
    HK_OPT_OUTPUT = 6, /* a file to write; use hk_host.output_path() to get where to write it */
    HK_OPT_TYPE_FORCE32 = 0x7fffffff
} hk_option_type;

typedef struct hk_option_spec {
    uint32_t struct_size;
    uint32_t type;              /* hk_option_type */
    const char *name;           /* [a-z0-9_]+ */
    const char *default_value;  /* text form, as in YAML; NULL means the option is required */
    double min, max;            /* for INT and DOUBLE; min > max means unbounded */
    const char *choices;        /* for ENUM: "a|b|c" */
    const char *help;           /* one line */
} hk_option_spec;

/* ---------------------------------------------------------------------------------------------
 * Host services. Passed to every stage call; valid only during that call.
 * ------------------------------------------------------------------------------------------- */

typedef struct hk_ctx hk_ctx; /* opaque, one per stage call */

typedef struct hk_host {
    uint32_t struct_size;
    uint32_t abi_version;

    /* Logging and errors. error() sets the message the host shows when the stage returns a
     * non-HK_OK status; call it once, name the file and element or line, and say what was
     * expected. */
    void (*log)(hk_ctx *ctx, hk_log_level level, const char *fmt, ...)
        __attribute__((format(printf, 3, 4)));
    void (*error)(hk_ctx *ctx, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

    /* Progress in [0,1]; returns non-zero when the run is cancelled (then return
     * HK_ERR_CANCELLED). cancelled() is the same check without a report. [thread-safe] */
    int (*progress)(hk_ctx *ctx, double fraction);
    int (*cancelled)(hk_ctx *ctx);

    /* Options, already checked against the spec. Unknown names are a bug and abort the stage. */
    int (*opt_bool)(hk_ctx *ctx, const char *name);
    int64_t (*opt_int)(hk_ctx *ctx, const char *name);
    double (*opt_double)(hk_ctx *ctx, const char *name);
    const char *(*opt_string)(hk_ctx *ctx, const char *name); /* also ENUM, PATH, OUTPUT */
    int (*opt_is_set)(hk_ctx *ctx, const char *name); /* given by the pipeline, not defaulted */

    /* Host-owned data. Each returns a zero-filled object with its arrays allocated (NULL on
     * out-of-memory), which the stage then stores in an hk_body slot. An object that no slot
     * references when the stage returns is released. */
    hk_mesh *(*mesh_new)(hk_ctx *ctx, uint32_t vertex_count, uint32_t triangle_count,
                         uint32_t flags);
    hk_mesh *(*mesh_copy)(hk_ctx *ctx, const hk_mesh *mesh);
    hk_landmarks *(*landmarks_new)(hk_ctx *ctx, uint32_t count);
    hk_skeleton *(*skeleton_new)(hk_ctx *ctx, uint32_t joint_count);
    hk_segmentation *(*segmentation_new)(hk_ctx *ctx, uint32_t vertex_count,
                                         uint32_t segment_count);
    hk_weights *(*weights_new)(hk_ctx *ctx, uint32_t joint_count, uint32_t vertex_count,
                               uint32_t entry_count);
    hk_motion *(*motion_new)(hk_ctx *ctx, uint32_t joint_count, uint32_t channel_count,
                             uint32_t frame_count);

    /* Free key/value metadata that travels with the body (e.g. "units" = "m",
     * "orient.transform" = 16 numbers). Returned strings stay valid until the key is set again. */
    const char *(*meta_get)(hk_ctx *ctx, const char *key);
    int (*meta_set)(hk_ctx *ctx, const char *key, const char *value);

    /* A named measurement for the run report, e.g. ("rms_mm", 0.03, "mm"). The host prefixes
     * the stage's label: "simplify.qem.rms_mm". */
    void (*metric)(hk_ctx *ctx, const char *name, double value, const char *unit);

    /* Output files are written atomically: ask for the path to write to, write it completely,
     * and return HK_OK. The host renames every output into place only after the whole pipeline
     * succeeds, and removes them otherwise. final_path is the option's value. Returns NULL with
     * the error set when the directory cannot be written. */
    const char *(*output_path)(hk_ctx *ctx, const char *final_path);

    /* ---- added in 1.1 ---- */

    /* Like the other *_new services (every pose's joint starts at -1); positions is allocated
     * only when vertex_count > 0. */
    hk_poses *(*poses_new)(hk_ctx *ctx, uint32_t pose_count, uint32_t joint_count,
                           uint32_t vertex_count);

    /* Optional services by id "hanimkit.NAME/N" (N is the extension's own version): a pointer
     * to a struct the host keeps for the whole run, or NULL when this host does not offer it.
     * Check struct_size before using a member. */
    const void *(*get_extension)(hk_ctx *ctx, const char *id);
} hk_host;

/* ---------------------------------------------------------------------------------------------
 * Extensions (hk_host.get_extension).
 * ------------------------------------------------------------------------------------------- */

/* "hanimkit.mesh_reader/1" (added in 1.1): read a mesh file through the registered reader
 * stages, chosen by the file's extension as `hanimkit info` chooses them. */
#define HK_EXT_MESH_READER "hanimkit.mesh_reader/1"

typedef struct hk_ext_mesh_reader {
    uint32_t struct_size;
    uint32_t reserved;
    /* Returns a host-owned mesh, released when the calling stage returns unless the stage
     * stores it in a body slot; NULL with the error set (naming the file) on failure. */
    hk_mesh *(*read_mesh)(hk_ctx *ctx, const char *path);
} hk_ext_mesh_reader;

/* ---------------------------------------------------------------------------------------------
 * Plugin side.
 * ------------------------------------------------------------------------------------------- */

/* The stage kinds, in pipeline order, '|'-separated. "orient" and "colour" were used by 1.0
 * stages; "pose", "deform" and "render" were added in 1.1. New kinds are appended. */
#define HK_STAGE_KINDS                                                                         \
    "source|read|orient|clean|simplify|holefill|colour|skeleton|segment|weights|motion|pose|"  \
    "deform|export|write|render|metrics"

typedef hk_status (*hk_stage_run_fn)(hk_ctx *ctx, const hk_host *host, hk_body *body);

/* Which way a metric improves (added in 1.2). */
typedef enum hk_better {
    HK_BETTER_UNSAID = 0, /* neither: a count or a size that is not a quality */
    HK_BETTER_LOWER = 1,  /* an error, a time, a count of defects */
    HK_BETTER_HIGHER = 2, /* a ratio of what is right, a boolean that is 1 when right */
    HK_BETTER_FORCE32 = 0x7fffffff
} hk_better;

/* A metric a stage reports through hk_host.metric (added in 1.2), so experiments can check a
 * metric's name before anything runs and sort its values the right way. */
typedef struct hk_metric_spec {
    uint32_t struct_size;
    uint32_t better;   /* hk_better */
    const char *name;  /* as passed to hk_host.metric, [a-z0-9_]; one '*' matches any run of
                          [a-z0-9_] ("patch*_rms_mm" covers patch1_rms_mm, patch2_rms_mm ...) */
    const char *unit;  /* as passed to hk_host.metric, "" for none */
    const char *help;  /* one line */
} hk_metric_spec;

typedef struct hk_stage {
    uint32_t struct_size;
    uint32_t reserved;
    const char *id;          /* stable id "kind.name", e.g. "simplify.qem" */
    const char *kind;        /* one of HK_STAGE_KINDS; the host refuses any other */
    const char *version;     /* the stage's own version, "1.0.0" */
    const char *description; /* one line */
    const hk_option_spec *options;
    uint32_t option_count;
    uint32_t requires;       /* hk_slot bits that must be present before the stage runs */
    uint32_t provides;       /* hk_slot bits the stage sets */
    uint32_t reserved2;
    const char *extensions;  /* for readers: "ply|ply.gz", used by `hanimkit info`; else NULL */
    hk_stage_run_fn run;
    /* added in 1.2: the metrics the stage reports (NULL, 0: not declared) */
    const hk_metric_spec *metrics;
    uint32_t metric_count;
    uint32_t reserved3;
} hk_stage;

/* The sizes, as the plugin was compiled, of every struct the ABI shares. The host refuses a
 * plugin whose sizes differ from its own for the plugin's minor version. */
typedef struct hk_abi_sizes {
    uint32_t struct_size;
    uint32_t body, mesh, landmark, landmarks, joint, skeleton, segment, segmentation, weights,
        motion_joint, motion, option_spec, host, stage;
} hk_abi_sizes;

typedef struct hk_plugin_entry {
    uint32_t struct_size;
    uint32_t abi_version;   /* HK_ABI_VERSION_CURRENT at the plugin's build */
    hk_abi_sizes sizes;
    const char *name;        /* the plugin's name, e.g. "hanimkit-io" */
    const char *version;     /* the plugin's version */
    uint32_t stage_count;
    uint32_t reserved;
    const hk_stage *stages;  /* stage_count, static for the life of the library */
    /* added in 1.1: sizes of the structs 1.1 added (hk_abi_sizes sits inside this struct and
     * cannot grow, so later sizes follow here) */
    uint32_t pose_size, poses_size;
    /* added in 1.2: sizeof(hk_metric_spec) */
    uint32_t metric_spec_size, reserved4;
} hk_plugin_entry;

#ifdef __cplusplus
}
#endif

#endif /* HANIMKIT_H */
