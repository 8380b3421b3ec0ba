/* Algorithm cores of the hanim plugin (skeleton from landmarks, segmentation, skin weights,
 * X3D/VRML export) over plain arrays, so the tests call them without a host. Everything works
 * in the H-Anim frame: metres, +Y up, facing +Z, the subject's left +X, feet at y = 0. */
#ifndef HK_HANIM_H
#define HK_HANIM_H

#include <hanimkit/hanimkit.h>

#include "hk_cancel.h"
#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* ---- the H-Anim tables (hk_hanim_tables.c) ------------------------------------------------ */
#define HK_HANIM_MAX_JOINTS 25

typedef struct hkp_hanim_joint_info {
    const char *name;     /* H-Anim 2.0 joint name */
    const char *name11;   /* H-Anim 1.1 name (alias), e.g. "l_ankle" */
    const char *segment;  /* H-Anim 2.0 name of the segment it moves */
    const char *segment11;
    int loa;              /* 0/1: in every skeleton; 2: only with loa2 */
    int parent;           /* index into the table, -1 for humanoid_root */
    double default_center[3]; /* H-Anim 2.0 default position (metres) */
} hkp_hanim_joint_info;

extern const hkp_hanim_joint_info hkp_hanim_joints[HK_HANIM_MAX_JOINTS];
int hkp_hanim_joint_index(const char *name); /* table index or -1 */

/* H-Anim site name (with the 2.0 "_pt" suffix) and standard segment for a CAESAR landmark
 * name; the name is made from the CAESAR name when H-Anim has none. Returns 1 when it is a
 * standard site. */
int hkp_hanim_site_for(const char *caesar, char *site, size_t site_size, const char **segment);

/* ---- skeleton.landmarks (hk_rules.c) ------------------------------------------------------ */
typedef struct hkp_rule_term {
    double w;
    char name[HK_NAME_MAX]; /* landmark name, or a joint name when is_joint */
    int is_joint;
} hkp_rule_term;

#define HK_RULE_MAX_TERMS 8

typedef struct hkp_rule {
    char joint[HK_NAME_MAX];
    int line;
    uint32_t term_count;
    hkp_rule_term terms[HK_RULE_MAX_TERMS];
    int scale_kind; /* 0 number, 1 stature, 2 distance */
    double scale_value;
    hkp_rule_term scale_a, scale_b;
    double off[3]; /* lat, up, ant */
} hkp_rule;

typedef struct hkp_rules {
    uint32_t count;
    hkp_rule *rules;
    char source[256];
} hkp_rules;

/* Parses a rule file's text; source names it in messages. Returns 0, or -1 with err naming the
 * line and what was expected. */
hk_status hkp_rules_parse(const char *text, const char *source, hkp_rules *out, hkp_diag *diag);
void hkp_rules_free(hkp_rules *r);

/* Compiled-in copies of data/joints_default.tsv and data/joints_original.tsv. */
extern const char hkp_hanim_joints_default_tsv[];
extern const char hkp_hanim_joints_original_tsv[];

typedef struct hkp_skel_joint {
    char name[HK_NAME_MAX];
    int parent; /* index into the output, -1 for the root */
    int table;  /* index into hkp_hanim_joints */
    double center[3];
    int rule_line; /* line of the rule used */
    int fallback;  /* 1 when it was not the joint's first rule */
    double pushed; /* distance moved to get inside the body (m) */
} hkp_skel_joint;

typedef struct hkp_skel {
    uint32_t count;
    uint32_t loa;
    hkp_skel_joint joints[HK_HANIM_MAX_JOINTS];
    uint32_t fallbacks;
    uint32_t pushed_count;
    double pushed_max;
    double stature;
} hkp_skel;

typedef struct hkp_skel_params {
    int loa2;
    double inside_margin; /* minimal depth inside the surface after the push (m) */
} hkp_skel_params;

/* Evaluates the rules on the landmarks and the mesh (for the stature and the inside check).
 * Returns 0, or -1 with err naming the joint whose rules all lack a landmark. */
hk_status hkp_skeleton_from_rules(const hkp_rules *rules, const hk_landmark *lm, uint32_t lm_count,
                           const double *positions, uint32_t vertex_count,
                           const uint32_t *tris, uint32_t tri_count, const hkp_skel_params *p,
                           hkp_skel *out, hkp_diag *diag);

/* Winding number of the closed-ish surface around q (about 1 inside, 0 outside). */
double hkp_winding_number(const double *positions, const uint32_t *tris, uint32_t tri_count,
                         const double q[3]);

/* Reference joints (reference_joints.tsv: name x y z [loa ...]); returns the number of rows,
 * -1 with err on a bad file. Names and points go into names/points (cap rows). */
int hkp_reference_joints_read(const char *path, char (*names)[HK_NAME_MAX], double (*points)[3],
                             int *loa, int cap, hkp_diag *diag);

/* ---- segmentation (hk_segment.c) ---------------------------------------------------------- */
typedef struct hkp_plane {
    char name[HK_NAME_MAX];
    double point[3];
    double normal[3]; /* unit */
    /* for added planes: vertices on the positive side (within radius of point when radius > 0)
     * currently in one of `only` (all when only_count is 0) move to segment `assign` */
    char assign[HK_NAME_MAX];
    double radius;
    uint32_t only_count;
    char only[8][HK_NAME_MAX];
    int from_file; /* came from the planes option's file (hkp_planes_merge) */
} hkp_plane;

typedef struct hkp_planes {
    uint32_t count;
    hkp_plane items[64];
} hkp_planes;

typedef struct hkp_seg_input {
    const double *positions;
    uint32_t vertex_count;
    const uint32_t *tris;
    uint32_t tri_count;
    const hkp_skel *skel;
    const hk_landmark *lm;
    uint32_t lm_count;
    const hkp_cancel *cancel; /* segment.planes polls it over the vertices; NULL: never */
} hkp_seg_input;

typedef struct hkp_seg_result {
    uint32_t segment_count;
    char names[HK_HANIM_MAX_JOINTS][HK_NAME_MAX];
    int joint[HK_HANIM_MAX_JOINTS];   /* skeleton joint of each segment */
    uint32_t *vertex_segment;         /* malloc'd, vertex_count */
    uint32_t strays_moved;            /* vertices moved by the connectivity pass */
    uint32_t pieces_moved;
    uint32_t override_moved;          /* vertices moved by added planes */
} hkp_seg_result;

/* The planes segment.planes uses (joint planes and the extra armpit/crotch/head planes). */
hk_status hkp_planes_compute(const hkp_seg_input *in, hkp_planes *out, hkp_diag *diag);
/* Replaces planes of the same name and appends the others. */
void hkp_planes_merge(hkp_planes *base, const hkp_planes *over);
hk_status hkp_planes_read_yaml(const char *path, hkp_planes *out, hkp_diag *diag);
int hkp_planes_write_yaml(FILE *f, const hkp_planes *p);

/* The plane rules as data: a binary decision tree over the sides of named planes, built for
 * one skeleton (branches for LOA-2 segments only when it has them). segment.planes evaluates it
 * per vertex, and write_rules hands the same tree to hanimkit view's plane editor, so the page
 * applies these rules instead of a copy of them. A test node goes to `yes` when the vertex is
 * on the plane's positive side (distance > 0, or >= 0 with `ge`), to `no` otherwise and when
 * no plane of that name exists; a node with an empty plane name tests x >= 0 (the subject's
 * left). A leaf names its segment. */
typedef struct hkp_seg_node {
    char plane[HK_NAME_MAX];
    int ge;
    int yes, no;
    int segment; /* leaf: index into the result's names; -1 for a test node */
} hkp_seg_node;

typedef struct hkp_seg_tree {
    uint32_t count;
    hkp_seg_node nodes[96];
} hkp_seg_tree;

/* Builds the tree for the segments of r (hkp_segment_planes fills r's names first). */
hk_status hkp_seg_tree_build(const hkp_seg_result *r, hkp_seg_tree *t, hkp_diag *diag);
/* The segment of point p (the root is node 0). */
int hkp_seg_tree_classify(const hkp_seg_tree *t, const hkp_planes *pl, const double p[3]);

/* Segments every vertex by the tree, the added (assign) planes and the connectivity pass.
 * HK_OK, HK_ERR_CANCELLED (in->cancel said stop; out is freed) or HK_ERR_FAILED with diag. */
hk_status hkp_segment_planes(const hkp_seg_input *in, const hkp_planes *planes, hkp_seg_result *out,
                      hkp_diag *diag);
/* The write_rules JSON (hk_seg_json.c): segments, planes, the tree and r's vertex_segment;
 * malloc'd, NULL when out of memory. */
char *hkp_seg_rules_json(const hkp_planes *pl, const hkp_seg_tree *t, const hkp_seg_result *r,
                        uint32_t vertex_count, size_t *len);
/* The names of the segments of the skeleton, as hkp_segment_planes gives them (no vertices). */
void hkp_seg_names(const hkp_skel *s, hkp_seg_result *out);
hk_status hkp_segment_nearest(const hkp_seg_input *in, hkp_seg_result *out, hkp_diag *diag);
void hkp_seg_result_free(hkp_seg_result *r);

/* Moves every piece of a segment but its largest (over mesh edges) to the neighbouring segment
 * it shares most edges with, until each segment is one piece per mesh component. */
int hkp_segment_make_connected(const uint32_t *tris, uint32_t tri_count, uint32_t vertex_count,
                              uint32_t segment_count, uint32_t *vertex_segment,
                              uint32_t *pieces_moved, uint32_t *vertices_moved);
/* Number of pieces (edge-connected vertex sets) of each segment; counts has segment_count. */
int hkp_segment_pieces(const uint32_t *tris, uint32_t tri_count, uint32_t vertex_count,
                      uint32_t segment_count, const uint32_t *vertex_segment, uint32_t *counts);

/* Binary min-heap of (key, v, s) for the Dijkstra-like passes (hk_segment.c): push returns -1
 * on no memory; pop needs n > 0. Free a with free(). */
typedef struct hkp_heap_item {
    double key;
    uint32_t v, s;
} hkp_heap_item;
typedef struct hkp_heap {
    hkp_heap_item *a;
    size_t n, cap;
} hkp_heap;
int hkp_heap_push(hkp_heap *h, hkp_heap_item it);
hkp_heap_item hkp_heap_pop(hkp_heap *h);

/* ---- weights (hk_weights.c) --------------------------------------------------------------- */
/* Both write into weights the caller allocated for the skeleton's joints and the mesh's
 * vertices with room for vertex_count x max_influences entries (rigid: 1 per vertex), and lower
 * entry_count to the entries made. */

/* seg_joint[s]: the skeleton joint of segment s. */
hk_status hkp_weights_rigid(const hkp_skel *skel, uint32_t vertex_count,
                           const uint32_t *vertex_segment, const int *seg_joint, hk_weights *out,
                           hkp_diag *diag);
/* cancel (may be NULL) is polled per joint: HK_ERR_CANCELLED. */
hk_status hkp_weights_linear(const hkp_skel *skel, const double *positions, uint32_t vertex_count,
                            const uint32_t *tris, uint32_t tri_count,
                            const uint32_t *vertex_segment, uint32_t segment_count,
                            const int *seg_joint, double region, uint32_t max_influences,
                            hk_weights *out, uint32_t *blended, const hkp_cancel *cancel,
                            hkp_diag *diag);

/* ---- export (hk_model.c, hk_export.c, hk_gltf.c) ------------------------------------------ */
typedef struct hkp_export_input {
    const hk_mesh *mesh;
    const hk_skeleton *skel;
    const hk_segmentation *seg;    /* may be NULL */
    const hk_weights *weights;     /* may be NULL: rigid from seg, or all on the root */
    const hk_landmarks *landmarks; /* may be NULL */
    int aids;
    const char *title;
    /* Animation: a motion on this skeleton (motion.retarget's output), or NULL. */
    const hk_motion *motion;
    int anim; /* HK_ANIM_* */
    int loop;
    /* VRML: each Segment carries its own triangles (rigid per segment, animates in every
     * VRML97 browser), instead of one skin deformed by skinCoordWeight */
    int skin_segments;
} hkp_export_input;

enum { HK_ANIM_NONE = 0, HK_ANIM_INTERPOLATORS = 1, HK_ANIM_HANIM_MOTION = 2 };

/* The exporters build an hkp_model from this and write it (hk_model.h). */

#endif
