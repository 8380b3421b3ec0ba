/* hk_io: file-format core of the hanimkit-io plugin (PLY, OBJ, CAESAR .lnd, landmark CSV/TSV).
 * Plain functions over malloc'd arrays with no hk_host dependency, so tests and fuzzers can call
 * them directly. Every reader and writer returns an hk_status with a message in diag->err naming
 * the file and the line/element and what was expected (hk_diag.h). */
#ifndef HK_IO_H
#define HK_IO_H

#include <hanimkit/hanimkit.h>

#include "hk_diag.h"
#include "hk_mesh_alloc.h"

#include <stddef.h>
#include <stdint.h>

/* What a mesh reader learnt beside the mesh. units is "m", "mm" or "" when the file does not
 * say. */
typedef struct hkp_io_read_info {
    char units[8];
    uint32_t dropped_faces; /* faces with fewer than 3 corners */
    uint32_t polygons;      /* faces with more than 3 corners (triangulated) */
} hkp_io_read_info;

/* A reader's working form, arrays malloc'd one by one (free with hkp_io_mesh_free): the counts
 * are known only once the whole file is read (polygons are triangulated, short faces dropped,
 * OBJ grows as it reads). m.flags tells which of normals/colors are set. The *_mem and *_file
 * readers give this form (tests, benchmarks, fuzzers); the *_into readers copy it once into a
 * mesh asked from an hkp_mesh_alloc (a stage: host memory) and free it. */
typedef struct hkp_io_mesh {
    hk_mesh m;
    char units[8];
    uint32_t dropped_faces;
    uint32_t polygons;
} hkp_io_mesh;

void hkp_io_mesh_free(hkp_io_mesh *mesh);

/* Moves a working form into one mesh from alloc (*out; info may be NULL) and frees it, also
 * on failure (HK_ERR_NOMEM, with diag naming `name`). */
hk_status hkp_io_mesh_deliver(hkp_io_mesh *work, const hkp_mesh_alloc *alloc, hk_mesh **out,
                             hkp_io_read_info *info, const char *name, hkp_diag *diag);

/* Whole file into a malloc'd buffer (NUL-appended), gunzipped when it starts with the gzip
 * magic. Decompressed data is capped at HK_IO_MAX_FILE bytes. */
#define HK_IO_MAX_FILE ((size_t)1 << 31)
hk_status hkp_io_slurp(const char *path, uint8_t **data, size_t *size, hkp_diag *diag);

/* ---- PLY ---- */
typedef struct hkp_ply_read_opts {
    int keep_normals;
    int keep_colors;
} hkp_ply_read_opts;

/* buf must have one readable byte past size (a NUL), as hkp_io_slurp gives; name is for messages. */
hk_status hkp_ply_read_mem(const uint8_t *buf, size_t size, const char *name,
                          const hkp_ply_read_opts *opts, hkp_io_mesh *out, hkp_diag *diag);
hk_status hkp_ply_read_file(const char *path, const hkp_ply_read_opts *opts, hkp_io_mesh *out,
                           hkp_diag *diag);
hk_status hkp_ply_read_file_into(const char *path, const hkp_ply_read_opts *opts,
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
hk_status hkp_obj_read_mem(const uint8_t *buf, size_t size, const char *name, hkp_io_mesh *out,
                          hkp_diag *diag);
hk_status hkp_obj_read_file(const char *path, hkp_io_mesh *out, hkp_diag *diag);
hk_status hkp_obj_read_file_into(const char *path, const hkp_mesh_alloc *alloc, hk_mesh **out,
                                hkp_io_read_info *info, hkp_diag *diag);

typedef struct hkp_obj_write_opts {
    int normals;
    int colors;
    int doubles; /* %.17g instead of %.9g */
} hkp_obj_write_opts;

hk_status hkp_obj_write_file(const char *path, const hk_mesh *mesh, const hkp_obj_write_opts *opts,
                            hkp_diag *diag);

/* ---- Landmarks ---- */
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

/* Growing triangle list with deferred polygon triangulation. */
typedef struct hkp_io_faces {
    uint32_t *tri;
    size_t tri_n, tri_cap; /* in triangles */
    uint32_t *poly;        /* corner indices of polygons with > 3 corners */
    size_t poly_n, poly_cap;
    uint32_t *poly_len;    /* corners per polygon */
    size_t npoly, npoly_cap;
} hkp_io_faces;

int hkp_io_faces_reserve(hkp_io_faces *f, size_t triangles);
int hkp_io_faces_add(hkp_io_faces *f, const uint32_t *idx, uint32_t n);
/* Triangulates the polygons against positions and appends them; the triangles move to *tri. */
int hkp_io_faces_finish(hkp_io_faces *f, const double *positions, uint32_t **tri, uint32_t *count);
void hkp_io_faces_free(hkp_io_faces *f);

/* Triangulates one simple polygon (ear clipping in its best-fit plane, fan fallback); out gets
 * 3*(n-2) indices. */
void hkp_io_triangulate(const double *positions, const uint32_t *idx, uint32_t n, uint32_t *out);

/* Latin-1 to UTF-8, truncated on a character boundary to fit dst_size (with NUL). */
void hkp_io_latin1_to_utf8(const char *src, size_t n, char *dst, size_t dst_size);

#endif
