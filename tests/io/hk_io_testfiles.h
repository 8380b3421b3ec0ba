/* Helpers for the io tests: build PLY files byte by byte and make small meshes. */
#ifndef HK_IO_TESTFILES_H
#define HK_IO_TESTFILES_H

#include <hanimkit/hanimkit.h>

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct bytebuf {
    uint8_t *p;
    size_t n, cap;
} bytebuf;

static inline void bb_add(bytebuf *b, const void *data, size_t n)
{
    if (b->n + n + 1 > b->cap) {
        size_t c = b->cap ? b->cap : 256;
        while (c < b->n + n + 1)
            c *= 2;
        b->p = realloc(b->p, c);
        if (!b->p)
            abort();
        b->cap = c;
    }
    memcpy(b->p + b->n, data, n);
    b->n += n;
    b->p[b->n] = 0; /* the readers want one NUL past the end */
}

static inline void bb_str(bytebuf *b, const char *s)
{
    bb_add(b, s, strlen(s));
}

static inline void bb_printf(bytebuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static inline void bb_printf(bytebuf *b, const char *fmt, ...)
{
    char tmp[4096];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    bb_add(b, tmp, (size_t)n);
}

static inline void bb_free(bytebuf *b)
{
    free(b->p);
    memset(b, 0, sizeof *b);
}

/* PLY type t (0 char .. 7 double) under its old (alias 0) or new (alias 1) name. */
static inline const char *ply_type_name(int t, int alias)
{
    static const char *const names[8][2] = {
        {"char", "int8"}, {"uchar", "uint8"}, {"short", "int16"}, {"ushort", "uint16"},
        {"int", "int32"}, {"uint", "uint32"}, {"float", "float32"}, {"double", "float64"},
    };
    return names[t][alias];
}

/* Appends value v as PLY type t; order 0 ascii (with a trailing space), 1 LE, 2 BE. */
static inline void bb_value(bytebuf *b, int order, int t, double v)
{
    if (order == 0) {
        if (t >= 6)
            bb_printf(b, "%.17g ", v);
        else
            bb_printf(b, "%lld ", (long long)v);
        return;
    }
    uint8_t raw[8];
    size_t n;
    switch (t) {
    case 0: { int8_t x = (int8_t)v; memcpy(raw, &x, 1); n = 1; break; }
    case 1: { uint8_t x = (uint8_t)v; memcpy(raw, &x, 1); n = 1; break; }
    case 2: { int16_t x = (int16_t)v; memcpy(raw, &x, 2); n = 2; break; }
    case 3: { uint16_t x = (uint16_t)v; memcpy(raw, &x, 2); n = 2; break; }
    case 4: { int32_t x = (int32_t)v; memcpy(raw, &x, 4); n = 4; break; }
    case 5: { uint32_t x = (uint32_t)v; memcpy(raw, &x, 4); n = 4; break; }
    case 6: { float x = (float)v; memcpy(raw, &x, 4); n = 4; break; }
    default: memcpy(raw, &v, 8); n = 8; break;
    }
    const uint16_t one = 1;
    uint8_t le;
    memcpy(&le, &one, 1);
    if ((order == 2) == (le == 1))
        for (size_t i = 0; i < n / 2; i++) {
            uint8_t s = raw[i];
            raw[i] = raw[n - 1 - i];
            raw[n - 1 - i] = s;
        }
    bb_add(b, raw, n);
}

/* Sum of unsigned triangle areas. */
static inline double mesh_area(const hk_mesh *m)
{
    double a = 0;
    for (uint32_t i = 0; i < m->triangle_count; i++) {
        const double *p = m->positions + 3 * (size_t)m->triangles[3 * i];
        const double *q = m->positions + 3 * (size_t)m->triangles[3 * i + 1];
        const double *r = m->positions + 3 * (size_t)m->triangles[3 * i + 2];
        double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
        double w[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
        double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                       u[0] * w[1] - u[1] * w[0]};
        a += 0.5 * sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    }
    return a;
}

/* Every triangle counter-clockwise seen from +z (non-degenerate). */
static inline int all_ccw_z(const hk_mesh *m)
{
    for (uint32_t i = 0; i < m->triangle_count; i++) {
        const double *p = m->positions + 3 * (size_t)m->triangles[3 * i];
        const double *q = m->positions + 3 * (size_t)m->triangles[3 * i + 1];
        const double *r = m->positions + 3 * (size_t)m->triangles[3 * i + 2];
        double c = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
        if (!(c > 0))
            return 0;
    }
    return 1;
}

/* A wavy nx*ny grid with normals and colours; positions with non-float-exact values. */
static inline hk_mesh make_grid(uint32_t nx, uint32_t ny, int extras)
{
    hk_mesh m;
    memset(&m, 0, sizeof m);
    m.struct_size = sizeof m;
    m.vertex_count = nx * ny;
    m.triangle_count = 2 * (nx - 1) * (ny - 1);
    m.positions = malloc(3 * sizeof(double) * m.vertex_count);
    m.triangles = malloc(3 * sizeof(uint32_t) * m.triangle_count);
    if (extras) {
        m.normals = malloc(3 * sizeof(float) * m.vertex_count);
        m.colors = malloc(3 * m.vertex_count);
        m.flags = HK_MESH_NORMALS | HK_MESH_COLORS;
    }
    for (uint32_t j = 0; j < ny; j++)
        for (uint32_t i = 0; i < nx; i++) {
            size_t v = (size_t)j * nx + i;
            m.positions[3 * v + 0] = i * 0.0123456789 - 0.1;
            m.positions[3 * v + 1] = j * 0.0198765432 + 1e-7;
            m.positions[3 * v + 2] = 0.01 * sin(i * 0.7) * cos(j * 0.3);
            if (extras) {
                double nxv = 0.3 * cos(i * 0.7), nyv = -0.2 * sin(j * 0.3), l;
                l = sqrt(nxv * nxv + nyv * nyv + 1);
                m.normals[3 * v + 0] = (float)(nxv / l);
                m.normals[3 * v + 1] = (float)(nyv / l);
                m.normals[3 * v + 2] = (float)(1 / l);
                m.colors[3 * v + 0] = (uint8_t)(i * 7);
                m.colors[3 * v + 1] = (uint8_t)(j * 13);
                m.colors[3 * v + 2] = (uint8_t)(v * 3);
            }
        }
    size_t t = 0;
    for (uint32_t j = 0; j + 1 < ny; j++)
        for (uint32_t i = 0; i + 1 < nx; i++) {
            uint32_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
            uint32_t tri[6] = {a, b, d, a, d, c};
            memcpy(m.triangles + 6 * t, tri, sizeof tri);
            t++;
        }
    return m;
}

static inline void free_grid(hk_mesh *m)
{
    free(m->positions);
    free(m->triangles);
    free(m->normals);
    free(m->colors);
    memset(m, 0, sizeof *m);
}

#endif
