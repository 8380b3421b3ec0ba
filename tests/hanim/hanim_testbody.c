#include "hanim_testbody.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int tb_make(tb_body *b, uint32_t tri)
{
    memset(b, 0, sizeof *b);
    hkp_synth_params p;
    hkp_synth_params_default(&p);
    p.target_triangles = tri;
    hkp_diag err = {{0}, NULL, NULL};
    if (hkp_synth_body_generate(&p, &hkp_mesh_malloc, &b->synth, &err)) {
        fprintf(stderr, "synth: %s\n", err.err);
        return -1;
    }
    for (uint32_t v = 0; v < b->synth.mesh->vertex_count; v++) {
        double *q = b->synth.mesh->positions + 3 * (size_t)v;
        double x = q[0], y = q[1], z = q[2];
        q[0] = x;
        q[1] = z - HK_SYNTH_FLOOR_Z_M;
        q[2] = -y;
    }
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++) {
        const double *m = b->synth.landmarks_mm[i];
        snprintf(b->lm[i].name, sizeof b->lm[i].name, "%s", hkp_caesar_landmark_names[i]);
        b->lm[i].point[0] = m[0] * 1e-3;
        b->lm[i].point[1] = m[2] * 1e-3 - HK_SYNTH_FLOOR_Z_M;
        b->lm[i].point[2] = -m[1] * 1e-3;
        b->lm[i].flags = HK_LANDMARK_PRESENT;
    }
    return 0;
}

void tb_free(tb_body *b)
{
    free(b->synth.mesh);
}
