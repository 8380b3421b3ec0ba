/*
 * hanimkit_plugin.h - conveniences for plugin authors. Include this (it includes hanimkit.h) in
 * the one file of your plugin that defines the entry, and use the macros so the version and the
 * struct sizes are stamped in by the compiler, never by hand.
 *
 *   static const hk_option_spec opts[] = {
 *       HK_OPTION_INT("target_faces", "50000", 4, 1e9, "faces to keep"),
 *   };
 *   static const hk_stage stages[] = {
 *       HK_STAGE("simplify.qem", "simplify", "1.0.0", "quadric edge collapse", opts,
 *                HK_SLOT_MESH, HK_SLOT_MESH, my_run),
 *   };
 *   HK_PLUGIN_DEFINE("hanimkit-simplify", "1.0.0", stages)
 */
#ifndef HANIMKIT_PLUGIN_H
#define HANIMKIT_PLUGIN_H

#include "hanimkit.h"

#if defined(__GNUC__)
#define HK_EXPORT __attribute__((visibility("default")))
#else
#define HK_EXPORT
#endif

#define HK_COUNTOF(a) ((uint32_t)(sizeof(a) / sizeof((a)[0])))

#define HK_OPTION_(type_, name_, def_, min_, max_, choices_, help_)                             \
    {                                                                                          \
        sizeof(hk_option_spec), (type_), (name_), (def_), (min_), (max_), (choices_), (help_)  \
    }
#define HK_OPTION_BOOL(name, def, help) HK_OPTION_(HK_OPT_BOOL, name, def, 1, 0, NULL, help)
#define HK_OPTION_INT(name, def, min, max, help) HK_OPTION_(HK_OPT_INT, name, def, min, max, NULL, help)
#define HK_OPTION_DOUBLE(name, def, min, max, help)                                           \
    HK_OPTION_(HK_OPT_DOUBLE, name, def, min, max, NULL, help)
#define HK_OPTION_STRING(name, def, help) HK_OPTION_(HK_OPT_STRING, name, def, 1, 0, NULL, help)
#define HK_OPTION_ENUM(name, def, choices, help)                                              \
    HK_OPTION_(HK_OPT_ENUM, name, def, 1, 0, choices, help)
#define HK_OPTION_PATH(name, def, help) HK_OPTION_(HK_OPT_PATH, name, def, 1, 0, NULL, help)
#define HK_OPTION_OUTPUT(name, def, help) HK_OPTION_(HK_OPT_OUTPUT, name, def, 1, 0, NULL, help)

/* A stage with options; use HK_STAGE_NOOPT for one without. */
#define HK_STAGE(id, kind, version, description, options, requires, provides, run)             \
    {                                                                                          \
        sizeof(hk_stage), 0, (id), (kind), (version), (description), (options),                \
            HK_COUNTOF(options), (requires), (provides), 0, NULL, (run), NULL, 0, 0            \
    }
#define HK_STAGE_NOOPT(id, kind, version, description, requires, provides, run)                \
    {                                                                                          \
        sizeof(hk_stage), 0, (id), (kind), (version), (description), NULL, 0, (requires),      \
            (provides), 0, NULL, (run), NULL, 0, 0                                             \
    }
/* A reader stage that `hanimkit info` may use for files ending in one of exts ("ply|ply.gz").
 * It must have an option "path". */
#define HK_STAGE_READER(id, version, description, options, provides, exts, run)                \
    {                                                                                          \
        sizeof(hk_stage), 0, (id), "read", (version), (description), (options),                \
            HK_COUNTOF(options), 0, (provides), 0, (exts), (run), NULL, 0, 0                   \
    }
/* The same stages with the metrics they report (1.2), from a static array of HK_METRIC. */
#define HK_STAGE_M(id, kind, version, description, options, requires, provides, run, metrics)  \
    {                                                                                          \
        sizeof(hk_stage), 0, (id), (kind), (version), (description), (options),                \
            HK_COUNTOF(options), (requires), (provides), 0, NULL, (run), (metrics),            \
            HK_COUNTOF(metrics), 0                                                             \
    }
#define HK_STAGE_NOOPT_M(id, kind, version, description, requires, provides, run, metrics)     \
    {                                                                                          \
        sizeof(hk_stage), 0, (id), (kind), (version), (description), NULL, 0, (requires),      \
            (provides), 0, NULL, (run), (metrics), HK_COUNTOF(metrics), 0                      \
    }
/* One metric declaration: HK_METRIC("rms_mm", LOWER, "mm", "RMS distance to the scan").
 * better is LOWER, HIGHER or UNSAID. */
#define HK_METRIC(name, better, unit, help)                                                    \
    {                                                                                          \
        sizeof(hk_metric_spec), HK_BETTER_##better, (name), (unit), (help)                     \
    }

#define HK_ABI_SIZES_CURRENT                                                                   \
    {                                                                                          \
        sizeof(hk_abi_sizes), sizeof(hk_body), sizeof(hk_mesh), sizeof(hk_landmark),           \
            sizeof(hk_landmarks), sizeof(hk_joint), sizeof(hk_skeleton), sizeof(hk_segment),   \
            sizeof(hk_segmentation), sizeof(hk_weights), sizeof(hk_motion_joint),              \
            sizeof(hk_motion), sizeof(hk_option_spec), sizeof(hk_host), sizeof(hk_stage)       \
    }

/* Defines the single exported entry symbol of a plugin. */
#define HK_PLUGIN_DEFINE(plugin_name, plugin_version, stage_array)                             \
    HK_EXPORT extern const hk_plugin_entry hanimkit_plugin_entry;                              \
    HK_EXPORT const hk_plugin_entry hanimkit_plugin_entry = {                                  \
        sizeof(hk_plugin_entry), HK_ABI_VERSION_CURRENT, HK_ABI_SIZES_CURRENT, (plugin_name),  \
        (plugin_version),        HK_COUNTOF(stage_array), 0, (stage_array),                  \
        sizeof(hk_pose),         sizeof(hk_poses), sizeof(hk_metric_spec), 0};

/* Report a failure and return from a stage in one line:
 *   if (!m) HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %u vertices", n); */
#define HK_FAIL(host, ctx, status, ...)                                                        \
    do {                                                                                       \
        (host)->error((ctx), __VA_ARGS__);                                                     \
        return (status);                                                                       \
    } while (0)

#endif /* HANIMKIT_PLUGIN_H */
