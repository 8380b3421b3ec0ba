/* export.gltf: the humanoid model (hk_model.h) as glTF 2.0. One skinned mesh (POSITION,
 * NORMAL, COLOR_0, JOINTS_0, WEIGHTS_0 with at most 4 influences, quantised so each vertex's
 * weights sum exactly to the integer maximum), a joint node tree with the H-Anim names and
 * inverseBindMatrices, the sites as named nodes under their joints, the motion as one
 * animation (LINEAR translation/rotation samplers), the viewpoints as camera nodes; with the
 * weighting stage's record, which vertices got fallback weights (_HK_FALLBACK). */
#ifndef HK_GLTF_H
#define HK_GLTF_H

#include "hk_json.h"
#include "hk_model.h"

typedef struct hkp_gltf_opts {
    int weight_bits;      /* 8 (UNSIGNED_BYTE) or 16 (UNSIGNED_SHORT), normalized */
    int byte_normals;     /* normals as normalized BYTE (KHR_mesh_quantization), else FLOAT */
    const char *bin_uri;  /* NULL: one .glb buffer; else the external buffer's file name */
    const char *source;   /* extras: the scan the body came from ("" when unknown) */
    const char *pipeline; /* extras: the pipeline that made it */
    /* the weighting stage's fallback vertices (hk_wstats.h): NULL when it recorded none; else
     * vertex_count flags, written as the primitive's extras.fallback_vertices (their number)
     * and, when there are any, the application-specific attribute _HK_FALLBACK (FLOAT, 1 for
     * a fallback vertex, 0 else) for hanimkit view's fallback colour mode */
    const unsigned char *fallback;
} hkp_gltf_opts;

typedef struct hkp_gltf_out {
    hkp_jsonw json;
    unsigned char *bin;
    size_t bin_len, bin_cap;
    uint32_t vertices_over_4; /* vertices that had more than 4 influences (4 largest kept) */
    uint32_t max_influences;  /* before the limit */
} hkp_gltf_out;

/* HK_OK, or HK_ERR_NOMEM with the message in diag. */
hk_status hkp_gltf_build(const hkp_model *md, const hkp_gltf_opts *o, hkp_gltf_out *out,
                        hkp_diag *diag);
/* JOINTS_0 / WEIGHTS_0 of every vertex: at most 4 (joint, weight) pairs, largest first, the
 * weights integers (bits 8 or 16) summing exactly to 255 / 65535; unused slots are (0, 0).
 * joints holds 4 bytes per vertex (4 uint16 when the skeleton has more than 256 joints),
 * weights 4 uint8 or uint16. Counts vertices over 4 influences in out. Returns 0, -1 on no
 * memory. */
int hkp_gltf_skin(const hkp_model *md, int bits, void *joints, void *weights, hkp_gltf_out *out);
/* The .glb container: header, JSON chunk (space-padded), BIN chunk (zero-padded). */
int hkp_gltf_write_glb(FILE *f, const hkp_gltf_out *out);
void hkp_gltf_out_free(hkp_gltf_out *out);

#endif
