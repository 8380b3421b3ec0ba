/* Test-only readers for the shared body data (the simple layouts of /work/shared/data), so the
 * prep tests do not depend on the io plugin. */
#ifndef PREP_TESTDATA_H
#define PREP_TESTDATA_H

#include "hk_prep.h"

/* scan.ply / clean.ply: binary_little_endian or ascii, float x y z [uchar red green blue],
 * list uchar int vertex_indices (triangles). Returns 0, or -1 with a message on stderr. */
int td_load_ply(const char *path, hk_prep_mesh *out);

/* CAESAR .lnd into the 73 canonical landmarks (canonical order); spelling variants are matched
 * by prefix; rows with 0 0 0 stay absent. Returns the number of present landmarks, -1 on
 * error. */
int td_load_lnd(const char *path, hk_landmark out[73]);

/* <data>/bodies/<body>/<file>, static buffer-free: writes into buf. */
const char *td_body_path(char *buf, size_t n, const char *body, const char *file);

extern const char *const td_bodies[6];

#endif
