#include "hk_tritri.h"

#include "hk_geom.h"

#include <math.h>

/* Signed distances of a triangle's corners to the plane n.x + d = 0, snapped to 0 within eps
 * (a scale-relative tolerance, so nearly coplanar corners count as on the plane). Returns 1
 * when all three are strictly on one side. */
static int plane_side(const double n[3], double d, const double *a, const double *b,
                      const double *c, double eps, double out[3])
{
    out[0] = hkp_v3_dot(n, a) + d;
    out[1] = hkp_v3_dot(n, b) + d;
    out[2] = hkp_v3_dot(n, c) + d;
    for (int i = 0; i < 3; i++)
        if (fabs(out[i]) < eps)
            out[i] = 0;
    return (out[0] * out[1] > 0) && (out[0] * out[2] > 0);
}

/* The interval the other plane cuts on the line, in projected coordinates p; 0 if the
 * triangle lies in the plane. */
static int interval(const double p[3], const double d[3], double out[2])
{
    int lone;
    if (d[0] * d[1] > 0)
        lone = 2;
    else if (d[0] * d[2] > 0)
        lone = 1;
    else if (d[1] * d[2] > 0 || d[0] != 0)
        lone = 0;
    else if (d[1] != 0)
        lone = 1;
    else if (d[2] != 0)
        lone = 2;
    else
        return 0;
    int a = (lone + 1) % 3, b = (lone + 2) % 3;
    double x = p[lone] + (p[a] - p[lone]) * d[lone] / (d[lone] - d[a]);
    double y = p[lone] + (p[b] - p[lone]) * d[lone] / (d[lone] - d[b]);
    out[0] = x < y ? x : y;
    out[1] = x < y ? y : x;
    return 1;
}

static double orient2(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

static int seg_seg_2d(const double *a, const double *b, const double *c, const double *d)
{
    double o1 = orient2(a, b, c), o2 = orient2(a, b, d), o3 = orient2(c, d, a),
           o4 = orient2(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return 1;
    /* collinear touching cases */
    double lo0 = fmin(a[0], b[0]), hi0 = fmax(a[0], b[0]), lo1 = fmin(a[1], b[1]),
           hi1 = fmax(a[1], b[1]);
    double clo0 = fmin(c[0], d[0]), chi0 = fmax(c[0], d[0]), clo1 = fmin(c[1], d[1]),
           chi1 = fmax(c[1], d[1]);
    if (o1 == 0 && c[0] >= lo0 && c[0] <= hi0 && c[1] >= lo1 && c[1] <= hi1)
        return 1;
    if (o2 == 0 && d[0] >= lo0 && d[0] <= hi0 && d[1] >= lo1 && d[1] <= hi1)
        return 1;
    if (o3 == 0 && a[0] >= clo0 && a[0] <= chi0 && a[1] >= clo1 && a[1] <= chi1)
        return 1;
    if (o4 == 0 && b[0] >= clo0 && b[0] <= chi0 && b[1] >= clo1 && b[1] <= chi1)
        return 1;
    return 0;
}

static int point_in_tri_2d(const double *p, const double *a, const double *b, const double *c)
{
    double d1 = orient2(a, b, p), d2 = orient2(b, c, p), d3 = orient2(c, a, p);
    int neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
    return !(neg && pos);
}

static int coplanar(const double n[3], const double *V[3], const double *U[3])
{
    /* drop the axis along which the normal is largest */
    int i0 = 0, i1 = 1;
    double ax = fabs(n[0]), ay = fabs(n[1]), az = fabs(n[2]);
    if (ax >= ay && ax >= az) {
        i0 = 1;
        i1 = 2;
    } else if (ay >= az) {
        i0 = 0;
        i1 = 2;
    }
    double v[3][2], u[3][2];
    for (int k = 0; k < 3; k++) {
        v[k][0] = V[k][i0];
        v[k][1] = V[k][i1];
        u[k][0] = U[k][i0];
        u[k][1] = U[k][i1];
    }
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            if (seg_seg_2d(v[a], v[(a + 1) % 3], u[b], u[(b + 1) % 3]))
                return 1;
    return point_in_tri_2d(v[0], u[0], u[1], u[2]) || point_in_tri_2d(u[0], v[0], v[1], v[2]);
}

int hkp_tri_tri_intersect(const double v0[3], const double v1[3], const double v2[3],
                         const double u0[3], const double u1[3], const double u2[3])
{
    double n1[3], n2[3], dv[3], du[3];
    hkp_tri_cross(n1, v0, v1, v2);
    hkp_tri_cross(n2, u0, u1, u2);
    double l1 = hkp_v3_len(n1), l2 = hkp_v3_len(n2);
    /* tolerance: a distance of 1e-12 of the triangles' size, times the normal's length */
    double s = sqrt(fmax(fmax(hkp_v3_dist2(v0, v1), hkp_v3_dist2(v0, v2)),
                         fmax(hkp_v3_dist2(u0, u1), hkp_v3_dist2(u0, u2))));
    if (plane_side(n1, -hkp_v3_dot(n1, v0), u0, u1, u2, 1e-12 * l1 * s, du))
        return 0;
    if (plane_side(n2, -hkp_v3_dot(n2, u0), v0, v1, v2, 1e-12 * l2 * s, dv))
        return 0;
    const double *V[3] = {v0, v1, v2}, *U[3] = {u0, u1, u2};
    double dir[3];
    hkp_v3_cross(dir, n1, n2);
    int ax = 0;
    for (int k = 1; k < 3; k++)
        if (fabs(dir[k]) > fabs(dir[ax]))
            ax = k;
    double pv[3] = {v0[ax], v1[ax], v2[ax]}, pu[3] = {u0[ax], u1[ax], u2[ax]};
    double iv[2], iu[2];
    if (!interval(pv, dv, iv) || !interval(pu, du, iu))
        return l1 > 0 ? coplanar(n1, V, U) : (l2 > 0 ? coplanar(n2, V, U) : 0);
    return !(iv[1] < iu[0] || iu[1] < iv[0]);
}
