/* The three-view preview renderer: front, subject's left and back, orthographic, drawn through
 * OSMesa (Mesa's off-screen OpenGL, software rasterised by llvmpipe; no display needed), and
 * the PNG writer (libpng). */
#ifndef HK_RENDER_H
#define HK_RENDER_H

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

#define HK_RENDER_VIEWS 3

/* What to draw, in the H-Anim frame: metres, +Y up, the subject facing +Z, subject's left +X. */
typedef struct hkp_render_scene {
    uint32_t vertex_count;
    uint32_t triangle_count;
    const double *positions;  /* 3 * vertex_count */
    const float *normals;     /* 3 * vertex_count, unit */
    const uint8_t *colors;    /* 3 * vertex_count, sRGB */
    const uint32_t *triangles; /* 3 * triangle_count */
    uint32_t marker_count;    /* landmarks: small lit spheres, hidden behind the body */
    const double *marker_points; /* 3 * marker_count */
    const uint8_t *marker_colors; /* 3 * marker_count */
    uint32_t joint_count;     /* joints (dots) and bones (lines to the parent), drawn on top */
    const double *joint_points; /* 3 * joint_count */
    const int32_t *joint_parents; /* joint_count, -1 for a root */
} hkp_render_scene;

/* Where each view landed, in pixels (x from the image's left, y from its top). */
typedef struct hkp_render_layout {
    double scale;             /* pixels per metre, the same in every view */
    uint32_t slot_x[HK_RENDER_VIEWS]; /* each view's column band: [slot_x, slot_x + slot_w) */
    uint32_t slot_w[HK_RENDER_VIEWS];
    char renderer[96];        /* GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" */
} hkp_render_layout;

/* Background of the image (sRGB). */
#define HK_RENDER_BG_R 244
#define HK_RENDER_BG_G 244
#define HK_RENDER_BG_B 246

/* Renders the three views side by side into rgb (width * height * 3, top row first). The views
 * share one scale: the body fills the height unless the three widths need a smaller one.
 * Returns 0, -1 with a message in d (nothing to draw, OpenGL failure), -2 out of memory. */
int hkp_render_three_views(const hkp_render_scene *s, uint32_t width, uint32_t height,
                          uint8_t *rgb, hkp_render_layout *layout, hkp_diag *d);

/* Writes an 8-bit RGB PNG (rgb top row first). Returns 0, or -1 with a message in d. */
int hkp_png_write_rgb(const char *path, const uint8_t *rgb, uint32_t width, uint32_t height,
                     hkp_diag *d);

#endif
