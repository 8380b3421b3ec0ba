/* The format-neutral humanoid model every exporter writes (export.x3d, export.vrml,
 * export.gltf): built once from the body, in the H-Anim frame (metres, +Y up, facing +Z).
 * Joints carry their rest centres (no rest rotations: the H-Anim default pose is the scan's),
 * so a joint's rest transform relative to its parent is the translation between the centres. */
#ifndef HK_MODEL_H
#define HK_MODEL_H

#include "hk_anim_export.h"
#include "hk_diag.h"
#include "hk_hanim.h"

typedef struct hkp_model_joint {
    const char *name;      /* H-Anim 2.0 (the skeleton's) */
    const char *name11;    /* H-Anim 1.1 alias (the 2.0 name when the table has none) */
    const char *segment;   /* its segment's 2.0 and 1.1 names */
    const char *segment11;
    int parent;            /* -1 for the root; parents come before children */
    double center[3];
} hkp_model_joint;

typedef struct hkp_model_site {
    uint32_t landmark;     /* index into the body's landmarks */
    uint32_t joint;        /* the joint whose segment holds it */
    const char *caesar;    /* the landmark's own name */
    char name[HK_NAME_MAX]; /* H-Anim site name (l_acromion_pt) */
    double point[3];
} hkp_model_site;

typedef struct hkp_model_view {
    char name[32];
    double position[3];
    double orientation[4]; /* axis (unit) and angle, from the default view along -Z */
    double center[3];      /* centre of rotation */
    double fov;            /* vertical field of view (radians) */
    int follow;            /* 1: rides on humanoid_root's translation */
} hkp_model_view;

#define HK_MODEL_MAX_VIEWS 8

typedef struct hkp_model {
    const hkp_export_input *in;
    const hk_mesh *mesh;
    uint32_t joint_count, vertex_count, triangle_count, loa;
    hkp_model_joint joints[HK_HANIM_MAX_JOINTS * 4];
    /* skin: per joint, its vertices and weights (CSR) */
    uint32_t *skin_offset; /* joint_count + 1 */
    uint32_t *skin_vertex;
    float *skin_weight;
    float *normals;        /* 3 * vertex_count: the mesh's, or area-weighted from the faces */
    /* segments: the joint whose segment owns each triangle (the segment most of its corners are
     * in, from the segmentation, else each vertex's largest skin weight), and the triangles
     * grouped by joint (CSR) */
    uint32_t *tri_joint;
    uint32_t *joint_tri_offset; /* joint_count + 1 */
    uint32_t *joint_tris;
    uint32_t site_count;
    hkp_model_site *sites;  /* in landmark order */
    int has_anim;
    hkp_anim anim;          /* tracks' joint resolved to model joints */
    double bbox_min[3], bbox_max[3];
    uint32_t view_count;
    hkp_model_view views[HK_MODEL_MAX_VIEWS];
} hkp_model;

/* HK_OK, or HK_ERR_INPUT (a skeleton too large, an unusable motion) / HK_ERR_NOMEM with the
 * message in diag. */
hk_status hkp_model_build(hkp_model *md, const hkp_export_input *in, hkp_diag *diag);
void hkp_model_free(hkp_model *md);

hk_status hkp_export_x3d(FILE *f, const hkp_model *md, hkp_diag *diag);
hk_status hkp_export_vrml(FILE *f, const hkp_model *md, hkp_diag *diag);

#endif
