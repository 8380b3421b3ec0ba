/* Test-only readers for the shared body data (the simple layouts of /work/shared/data), so the
 * prep tests do not depend on the io plugin. */
#ifndef PREP_TESTDATA_H
#define PREP_TESTDATA_H

#include "hk_prep.h"

/* A test mesh: its own arrays (td_load_ply, hand-made ones) or, from td_clean, one malloc'd
 * hk_mesh block. normals/colors may be NULL. */
typedef struct td_mesh {
    uint32_t vertex_count, triangle_count;
    double *positions;
    float *normals;
    uint8_t *colors;
    uint32_t *triangles;
    void *block; /* not NULL: everything lives in this one allocation */
} td_mesh;

void td_mesh_free(td_mesh *m);

/* The const hk_mesh view the cores take. */
hk_mesh td_view(const td_mesh *m);

/* hkp_clean_mesh on m, the result in out (malloc'd through hkp_mesh_new_malloc). */
hk_status td_clean(const td_mesh *m, const hkp_clean_params *p, td_mesh *out, hkp_clean_stats *st,
                   hkp_diag *diag);

/* scan.ply / clean.ply: binary_little_endian or ascii, float x y z [uchar red green blue],
 * list uchar int vertex_indices (triangles). Returns 0, or -1 with a message on stderr. */
int td_load_ply(const char *path, td_mesh *out);

/* CAESAR .lnd into the 73 canonical landmarks (canonical order); spelling variants are matched
 * by prefix; rows with 0 0 0 stay absent. Returns the number of present landmarks, -1 on
 * error. */
int td_load_lnd(const char *path, hk_landmark out[73]);

/* <data>/bodies/<body>/<file>, static buffer-free: writes into buf. */
const char *td_body_path(char *buf, size_t n, const char *body, const char *file);

extern const char *const td_bodies[6];

#endif
