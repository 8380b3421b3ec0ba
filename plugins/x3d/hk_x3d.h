/* The H-Anim humanoid of an X3D file as export.x3d writes it, parsed with libxml2 into plain
 * arrays (the read.x3d stage copies them into the body; the fuzz target calls it directly). */
#ifndef HK_X3D_H
#define HK_X3D_H

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

#define HK_X3D_NAME_MAX 64

typedef enum hkp_x3d_animation {
    HK_X3D_ANIM_NONE = 0,
    HK_X3D_ANIM_INTERPOLATORS = 1, /* TimeSensor + interpolators */
    HK_X3D_ANIM_HANIM_MOTION = 2   /* an HAnimMotion node */
} hkp_x3d_animation;

typedef struct hkp_x3d_humanoid {
    uint32_t vertex_count, triangle_count;
    double *positions;        /* 3 * vertex_count */
    uint32_t *triangles;      /* 3 * triangle_count */
    uint8_t *colors;          /* 3 * vertex_count, or NULL */
    uint32_t joint_count, loa;
    char (*joint_names)[HK_X3D_NAME_MAX];
    int32_t *joint_parents;   /* the enclosing joint, -1 for a root; parents come first */
    double *joint_centers;    /* 3 * joint_count */
    uint32_t site_count;
    char (*site_names)[HK_X3D_NAME_MAX];   /* the description (the CAESAR name), else the name */
    char (*site_sources)[HK_X3D_NAME_MAX]; /* the site's name */
    double *site_points;      /* 3 * site_count */
    uint32_t entry_count;     /* skin weights, joint by joint, vertices ascending in a joint */
    uint32_t *joint_entries;  /* joint_count: how many entries each joint has */
    uint32_t *entry_vertex;
    float *entry_weight;
    hkp_x3d_animation animation;
    double animation_s;       /* cycleInterval, or frameCount x frameDuration */
    double animation_keys;    /* keys of the first OrientationInterpolator, or frameCount */
} hkp_x3d_humanoid;

/* Parses the file `path`, or, when buf is not NULL, the len bytes at buf (path then only names
 * it in messages). Returns 0, -1 with "path:line: <element>: what was expected" in d, or -2
 * when out of memory. out must be released with hkp_x3d_free in every case. */
int hkp_x3d_read(const char *path, const char *buf, size_t len, hkp_x3d_humanoid *out,
                hkp_diag *d);
void hkp_x3d_free(hkp_x3d_humanoid *h);

#endif
