/* hk_glb.h - reading a binary glTF 2.0 file (.glb) back: the container, its JSON and its
 * accessors, for `hanimkit info` and `hanimkit view` (export.gltf writes these files). */
#ifndef HK_GLB_H
#define HK_GLB_H

#include <stddef.h>
#include <stdio.h>

#include "hk_jsonp.h"

typedef struct hk_glb {
    unsigned char *data; /* the whole file */
    size_t size;
    hk_jv *json;
    const unsigned char *bin; /* the BIN chunk, or NULL */
    size_t bin_size;
    size_t json_size;
} hk_glb;

/* One accessor, checked against its buffer view and the BIN chunk. */
typedef struct hk_glb_accessor {
    const unsigned char *base;
    size_t count, stride;
    int components, component_type, normalized;
} hk_glb_accessor;

/* Reads and checks the container (header, chunk lengths, JSON). Returns 0, or -1 with *err a
 * malloc'd message naming the file, the byte offset and what was expected. */
int hk_glb_read(const char *path, hk_glb *g, char **err);
/* The same on data[0..size), which g takes over (malloc'd; freed by hk_glb_free, also on
 * failure); path names it in messages. */
int hk_glb_parse(unsigned char *data, size_t size, const char *path, hk_glb *g, char **err);
void hk_glb_free(hk_glb *g);
/* Accessor `index`; 0, or -1 with *err (malloc'd) when it is missing or out of bounds. */
int hk_glb_accessor_get(const hk_glb *g, size_t index, hk_glb_accessor *a, char **err);
/* Component k of element i, normalized integers mapped to [0,1]. */
double hk_glb_value(const hk_glb_accessor *a, size_t i, int k);
/* The humanoid's summary for `hanimkit info`: mesh, skeleton, landmarks, weights, motion,
 * cameras, asset extras. Returns 0, or -1 with *err. */
int hk_glb_print_info(const hk_glb *g, const char *path, FILE *out, char **err);
/* POSITION count of the first mesh primitive, or -1 with *err. */
long hk_glb_vertex_count(const hk_glb *g, char **err);

#endif
