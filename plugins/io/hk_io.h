/* hk_io: file-format core of the hanimkit-io plugin (PLY, OBJ, CAESAR .lnd, landmark CSV/TSV).
 * Plain functions with no hk_host dependency, so tests and fuzzers can call
 * them directly. Every reader and writer returns an hk_status with a message in diag->err naming
 * the file and the line/element and what was expected (hk_diag.h). */
#ifndef HK_IO_H
#define HK_IO_H

#include <hanimkit/hanimkit.h>

#include "hk_diag.h"
#include "hk_mesh_alloc.h"

#include <stddef.h>
#include <stdint.h>

/* The mesh readers write into one mesh asked from an hkp_mesh_alloc (a stage: host memory, so
 * nothing is copied into the body; tests, benchmarks and fuzzers: hkp_mesh_malloc, free() it).
 * *out is NULL on failure (a mesh asked for already is given back through the alloc). What a
 * reader learnt beside the mesh goes into info (may be NULL): units is "m", "mm" or "" when the
 * file does not say. */
typedef struct hkp_io_read_info {
    char units[8];
    uint32_t dropped_faces; /* faces with fewer than 3 corners */
    uint32_t polygons;      /* faces with more than 3 corners (triangulated) */
} hkp_io_read_info;

/* Whole file into a malloc'd buffer (NUL-appended), gunzipped when it starts with the gzip
 * magic. Decompressed data is capped at HK_IO_MAX_FILE bytes. */
#define HK_IO_MAX_FILE ((size_t)1 << 31)
hk_status hkp_io_slurp(const char *path, uint8_t **data, size_t *size, hkp_diag *diag);

/* ---- PLY ---- */
typedef struct hkp_ply_read_opts {
    int keep_normals;
    int keep_colors;
} hkp_ply_read_opts;

/* buf must have one readable byte past size (a NUL), as hkp_io_slurp gives; name is for
 * messages. The header's counts size the mesh: the vertices exactly, the triangles as the face
 * count, lowered when short faces are dropped. Only when polygons make more triangles than
 * there are faces is the mesh asked again at the exact count and the vertices copied once. */
hk_status hkp_ply_read_mem(const uint8_t *buf, size_t size, const char *name,
                           const hkp_ply_read_opts *opts, const hkp_mesh_alloc *alloc,
                           hk_mesh **out, hkp_io_read_info *info, hkp_diag *diag);
hk_status hkp_ply_read_file(const char *path, const hkp_ply_read_opts *opts,
                            const hkp_mesh_alloc *alloc, hk_mesh **out, hkp_io_read_info *info,
                            hkp_diag *diag);

typedef struct hkp_ply_write_opts {
    int ascii;        /* else binary_little_endian */
    int normals;      /* write normals when the mesh has them */
    int colors;       /* write colours when the mesh has them */
    int doubles;      /* double positions instead of float */
    const char *units; /* "m"/"mm" written as a comment, or NULL */
} hkp_ply_write_opts;

hk_status hkp_ply_write_file(const char *path, const hk_mesh *mesh, const hkp_ply_write_opts *opts,
                            hkp_diag *diag);

/* ---- OBJ ---- */
/* OBJ states no counts up front, so the vertices grow in a working array while the file is
 * parsed and go into the mesh once, at the end. */
hk_status hkp_obj_read_mem(const uint8_t *buf, size_t size, const char *name,
                           const hkp_mesh_alloc *alloc, hk_mesh **out, hkp_io_read_info *info,
                           hkp_diag *diag);
hk_status hkp_obj_read_file(const char *path, const hkp_mesh_alloc *alloc, hk_mesh **out,
                            hkp_io_read_info *info, hkp_diag *diag);

typedef struct hkp_obj_write_opts {
    int normals;
    int colors;
    int doubles; /* %.17g instead of %.9g */
} hkp_obj_write_opts;

hk_status hkp_obj_write_file(const char *path, const hk_mesh *mesh, const hkp_obj_write_opts *opts,
                            hkp_diag *diag);

/* ---- Landmarks ---- */
/* A working form copied once into the host's landmarks: the count is known only when every row
 * has been matched (unmatched and repeated rows follow the 73 canonical slots), and it is small. */
typedef struct hkp_io_landmarks {
    uint32_t count;
    hk_landmark *items; /* malloc'd */
    char units[8];      /* "mm" or "m" */
    uint32_t unmatched, duplicates, absent;
} hkp_io_landmarks;

void hkp_io_landmarks_free(hkp_io_landmarks *lm);

/* CAESAR .lnd: the 73 canonical landmarks in canonical order (absent ones without
 * HK_LANDMARK_PRESENT), then unmatched and duplicate rows. */
hk_status hkp_lnd_read_mem(const uint8_t *buf, size_t size, const char *name, hkp_io_landmarks *out,
                          hkp_diag *diag);
hk_status hkp_lnd_read_file(const char *path, hkp_io_landmarks *out, hkp_diag *diag);

/* name,x,y,z or name<TAB>x<TAB>y<TAB>z; scale multiplies the coordinates, units names the
 * result ("m"/"mm"). If any name is a CAESAR landmark the result has the canonical layout as
 * above; otherwise the rows in file order. */
hk_status hkp_lmcsv_read_mem(const uint8_t *buf, size_t size, const char *name, double scale,
                            const char *units, hkp_io_landmarks *out, hkp_diag *diag);
hk_status hkp_lmcsv_read_file(const char *path, double scale, const char *units,
                             hkp_io_landmarks *out, hkp_diag *diag);

/* TSV name<TAB>x<TAB>y<TAB>z of every present, non-duplicate landmark, coordinates times scale. */
hk_status hkp_lm_write_tsv(const char *path, const hk_landmark *items, uint32_t count, double scale,
                          hkp_diag *diag);

/* ---- shared helpers (hk_io_util.c) ---- */
void hkp_seterr(hkp_diag *diag, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void hkp_warn(hkp_diag *diag, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Triangle list with deferred polygon triangulation. tri grows (malloc'd), or, with fixed set,
 * is the caller's array of tri_cap triangles, never grown or freed. */
typedef struct hkp_io_faces {
    uint32_t *tri;
    size_t tri_n, tri_cap; /* in triangles */
    int fixed;
    uint32_t *poly;        /* corner indices of polygons with > 3 corners */
    size_t poly_n, poly_cap;
    uint32_t *poly_len;    /* corners per polygon */
    size_t npoly, npoly_cap;
} hkp_io_faces;

int hkp_io_faces_reserve(hkp_io_faces *f, size_t triangles);
int hkp_io_faces_add(hkp_io_faces *f, const uint32_t *idx, uint32_t n);
/* The triangles the faces make: one per triangle, n - 2 per polygon of n corners. */
size_t hkp_io_faces_triangles(const hkp_io_faces *f);
/* Writes them into dst (room for hkp_io_faces_triangles; may be f->tri): the triangles in file
 * order, then the polygons triangulated against positions. */
void hkp_io_faces_write(const hkp_io_faces *f, const double *positions, uint32_t *dst);
void hkp_io_faces_free(hkp_io_faces *f);

/* Triangulates one simple polygon (ear clipping in its best-fit plane, fan fallback); out gets
 * 3*(n-2) indices. */
void hkp_io_triangulate(const double *positions, const uint32_t *idx, uint32_t n, uint32_t *out);

/* Latin-1 to UTF-8, truncated on a character boundary to fit dst_size (with NUL). */
void hkp_io_latin1_to_utf8(const char *src, size_t n, char *dst, size_t dst_size);

#endif
