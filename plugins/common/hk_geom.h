/* Small vector and triangle helpers on double[3], all static inline (no state, no allocation). */
#ifndef HK_GEOM_H
#define HK_GEOM_H

#include <math.h>
#include <stdlib.h>

static inline void hkp_v3_set(double r[3], double x, double y, double z)
{
    r[0] = x;
    r[1] = y;
    r[2] = z;
}
static inline void hkp_v3_copy(double r[3], const double a[3])
{
    r[0] = a[0];
    r[1] = a[1];
    r[2] = a[2];
}
static inline void hkp_v3_add(double r[3], const double a[3], const double b[3])
{
    r[0] = a[0] + b[0];
    r[1] = a[1] + b[1];
    r[2] = a[2] + b[2];
}
static inline void hkp_v3_sub(double r[3], const double a[3], const double b[3])
{
    r[0] = a[0] - b[0];
    r[1] = a[1] - b[1];
    r[2] = a[2] - b[2];
}
static inline void hkp_v3_scale(double r[3], const double a[3], double s)
{
    r[0] = a[0] * s;
    r[1] = a[1] * s;
    r[2] = a[2] * s;
}
/* r = a + s * b */
static inline void hkp_v3_madd(double r[3], const double a[3], const double b[3], double s)
{
    r[0] = a[0] + s * b[0];
    r[1] = a[1] + s * b[1];
    r[2] = a[2] + s * b[2];
}
static inline double hkp_v3_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static inline void hkp_v3_cross(double r[3], const double a[3], const double b[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    r[0] = x;
    r[1] = y;
    r[2] = z;
}
static inline double hkp_v3_len2(const double a[3]) { return hkp_v3_dot(a, a); }
static inline double hkp_v3_len(const double a[3]) { return sqrt(hkp_v3_dot(a, a)); }
static inline double hkp_v3_dist2(const double a[3], const double b[3])
{
    double d[3];
    hkp_v3_sub(d, a, b);
    return hkp_v3_dot(d, d);
}
static inline double hkp_v3_dist(const double a[3], const double b[3])
{
    return sqrt(hkp_v3_dist2(a, b));
}
/* Normalises in place; returns the old length (0 leaves the vector untouched). */
static inline double hkp_v3_normalize(double a[3])
{
    double l = hkp_v3_len(a);
    if (l > 0.0)
        hkp_v3_scale(a, a, 1.0 / l);
    return l;
}

/* (b - a) x (c - a): twice the area, along the counter-clockwise normal. */
static inline void hkp_tri_cross(double r[3], const double a[3], const double b[3],
                                const double c[3])
{
    double e1[3], e2[3];
    hkp_v3_sub(e1, b, a);
    hkp_v3_sub(e2, c, a);
    hkp_v3_cross(r, e1, e2);
}
static inline double hkp_tri_area(const double a[3], const double b[3], const double c[3])
{
    double n[3];
    hkp_tri_cross(n, a, b, c);
    return 0.5 * hkp_v3_len(n);
}
/* Unit normal; returns twice the area (0: degenerate, n set to 0). */
static inline double hkp_tri_normal(double n[3], const double a[3], const double b[3],
                                   const double c[3])
{
    hkp_tri_cross(n, a, b, c);
    double l = hkp_v3_normalize(n);
    if (l == 0.0)
        hkp_v3_set(n, 0, 0, 0);
    return l;
}
/* Signed volume of the tetrahedron (o, a, b, c): positive when abc is counter-clockwise seen
 * from outside a closed surface around o. */
static inline double hkp_tet_volume(const double o[3], const double a[3], const double b[3],
                                   const double c[3])
{
    double u[3], v[3], w[3], x[3];
    hkp_v3_sub(u, a, o);
    hkp_v3_sub(v, b, o);
    hkp_v3_sub(w, c, o);
    hkp_v3_cross(x, v, w);
    return hkp_v3_dot(u, x) / 6.0;
}

/* Squared distance from p to the segment ab (a point when a == b). */
static inline double hkp_seg_dist2(const double p[3], const double a[3], const double b[3])
{
    double ab[3], ap[3], q[3];
    hkp_v3_sub(ab, b, a);
    hkp_v3_sub(ap, p, a);
    double l2 = hkp_v3_len2(ab), t = l2 > 0 ? hkp_v3_dot(ap, ab) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    hkp_v3_madd(q, a, ab, t);
    return hkp_v3_dist2(p, q);
}

/* Cotangent of the angle at o in the triangle (o, a, b); 0 for a degenerate corner. */
static inline double hkp_tri_cot(const double o[3], const double a[3], const double b[3])
{
    double u[3], v[3], c[3];
    hkp_v3_sub(u, a, o);
    hkp_v3_sub(v, b, o);
    hkp_v3_cross(c, u, v);
    double s = hkp_v3_len(c);
    if (s <= 1e-300)
        return 0;
    return hkp_v3_dot(u, v) / s;
}

/* Meyer et al.'s mixed Voronoi shares of a triangle's area at its corners p0, p1, p2: the
 * Voronoi cell when no angle is obtuse, else half to the obtuse corner and a quarter to each
 * other. share is left untouched for a degenerate non-obtuse triangle (area <= 0). */
static inline void hkp_tri_mixed_areas(const double *p0, const double *p1, const double *p2,
                                      double area, double share[3])
{
    const double *p[3] = {p0, p1, p2};
    double d[3];
    for (int k = 0; k < 3; k++) {
        double u[3], v[3];
        hkp_v3_sub(u, p[(k + 1) % 3], p[k]);
        hkp_v3_sub(v, p[(k + 2) % 3], p[k]);
        d[k] = hkp_v3_dot(u, v);
    }
    for (int k = 0; k < 3; k++)
        if (d[k] < 0) {
            for (int j = 0; j < 3; j++)
                share[j] = j == k ? area / 2 : area / 4;
            return;
        }
    if (!(area > 0))
        return;
    /* corner k: (|k k+1|^2 cot(k+2) + |k k+2|^2 cot(k+1)) / 8, cot(j) = d_j / (2 area) */
    for (int k = 0; k < 3; k++) {
        int a = (k + 1) % 3, b = (k + 2) % 3;
        double lka = hkp_v3_dist2(p[k], p[a]), lkb = hkp_v3_dist2(p[k], p[b]);
        share[k] = (lka * d[b] + lkb * d[a]) / (16 * area);
    }
}

/* 3x3 row-major matrix times vector. */
static inline void hkp_m3_mul_v3(double r[3], const double m[9], const double v[3])
{
    double x = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
    double y = m[3] * v[0] + m[4] * v[1] + m[5] * v[2];
    double z = m[6] * v[0] + m[7] * v[1] + m[8] * v[2];
    r[0] = x;
    r[1] = y;
    r[2] = z;
}
/* 4x4 row-major affine transform of a point (the last row is assumed 0 0 0 1). */
static inline void hkp_m4_mul_point(double r[3], const double m[16], const double p[3])
{
    double x = m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3];
    double y = m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7];
    double z = m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11];
    r[0] = x;
    r[1] = y;
    r[2] = z;
}

/* 16 numbers separated by spaces or commas (the metadata orient.transform) into m; returns 1
 * when all 16 were there. */
static inline int hkp_m4_parse(const char *text, double m[16])
{
    const char *c = text;
    for (int k = 0; k < 16; k++) {
        char *end;
        if (!c)
            return 0;
        m[k] = strtod(c, &end);
        if (end == c)
            return 0;
        c = end;
        while (*c == ' ' || *c == ',')
            c++;
    }
    return 1;
}

#endif
