/* A synthetic body in the H-Anim frame for the hanim core tests. */
#ifndef HANIM_TESTBODY_H
#define HANIM_TESTBODY_H

#include "hk_hanim.h"
#include "hk_synth_body.h"

typedef struct tb_body {
    hkp_synth_body synth;
    hk_landmark lm[HK_CAESAR_LANDMARK_COUNT];
} tb_body;

/* Makes the default synthetic body (about tri triangles) and moves it into the H-Anim frame
 * (synth frame: Z up, facing -Y, floor at z = -0.7 m). Returns 0. */
int tb_make(tb_body *b, uint32_t tri);
void tb_free(tb_body *b);

#endif
