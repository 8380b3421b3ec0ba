/* Quaternion and Euler helpers (see hk_quat.h). */
#include "hk_quat.h"

#include <math.h>

#define HK_PI 3.14159265358979323846

void hkp_quat_identity(double q[4])
{
    q[0] = 1;
    q[1] = q[2] = q[3] = 0;
}

void hkp_quat_mul(double r[4], const double a[4], const double b[4])
{
    double w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    double x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    double y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    double z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    r[0] = w;
    r[1] = x;
    r[2] = y;
    r[3] = z;
}

void hkp_quat_conj(double r[4], const double a[4])
{
    r[0] = a[0];
    r[1] = -a[1];
    r[2] = -a[2];
    r[3] = -a[3];
}

void hkp_quat_normalize(double q[4])
{
    double l = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (l > 0) {
        for (int i = 0; i < 4; i++)
            q[i] /= l;
    } else {
        hkp_quat_identity(q);
    }
}

void hkp_quat_rotate(double r[3], const double q[4], const double v[3])
{
    /* v + 2 u x (u x v + w v), u = vector part */
    const double *u = q + 1;
    double t[3] = {u[1] * v[2] - u[2] * v[1] + q[0] * v[0], u[2] * v[0] - u[0] * v[2] + q[0] * v[1],
                   u[0] * v[1] - u[1] * v[0] + q[0] * v[2]};
    double c[3] = {u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]};
    r[0] = v[0] + 2 * c[0];
    r[1] = v[1] + 2 * c[1];
    r[2] = v[2] + 2 * c[2];
}

void hkp_quat_from_axis_angle(double q[4], const double axis[3], double radians)
{
    double l = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    if (l == 0) {
        hkp_quat_identity(q);
        return;
    }
    double s = sin(0.5 * radians) / l;
    q[0] = cos(0.5 * radians);
    q[1] = axis[0] * s;
    q[2] = axis[1] * s;
    q[3] = axis[2] * s;
}

void hkp_quat_to_axis_angle(const double q[4], double axis[3], double *radians)
{
    double w = q[0], x = q[1], y = q[2], z = q[3];
    if (w < 0) { /* the same rotation, angle <= pi */
        w = -w;
        x = -x;
        y = -y;
        z = -z;
    }
    double s = sqrt(x * x + y * y + z * z);
    if (s < 1e-12) {
        axis[0] = axis[1] = 0;
        axis[2] = 1;
        *radians = 0;
        return;
    }
    axis[0] = x / s;
    axis[1] = y / s;
    axis[2] = z / s;
    *radians = 2 * atan2(s, w);
}

void hkp_quat_from_to(double q[4], const double a[3], const double b[3])
{
    double la = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    double lb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if (la == 0 || lb == 0) {
        hkp_quat_identity(q);
        return;
    }
    double u[3] = {a[0] / la, a[1] / la, a[2] / la}, v[3] = {b[0] / lb, b[1] / lb, b[2] / lb};
    double d = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    if (d < -1 + 1e-12) { /* opposite: any axis perpendicular to u */
        double p[3] = {0, -u[2], u[1]};
        if (p[1] * p[1] + p[2] * p[2] < 1e-6) {
            p[0] = u[2];
            p[1] = 0;
            p[2] = -u[0];
        }
        hkp_quat_from_axis_angle(q, p, HK_PI);
        return;
    }
    /* half-way quaternion: (1 + d, u x v), normalised */
    q[0] = 1 + d;
    q[1] = u[1] * v[2] - u[2] * v[1];
    q[2] = u[2] * v[0] - u[0] * v[2];
    q[3] = u[0] * v[1] - u[1] * v[0];
    hkp_quat_normalize(q);
}

void hkp_quat_slerp(double r[4], const double a[4], const double b[4], double t)
{
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    double bb[4] = {b[0], b[1], b[2], b[3]};
    if (d < 0) {
        d = -d;
        for (int i = 0; i < 4; i++)
            bb[i] = -bb[i];
    }
    double wa, wb;
    if (d > 1 - 1e-9) { /* nearly equal: linear is exact enough and avoids 0/0 */
        wa = 1 - t;
        wb = t;
    } else {
        double th = acos(d), s = sin(th);
        wa = sin((1 - t) * th) / s;
        wb = sin(t * th) / s;
    }
    for (int i = 0; i < 4; i++)
        r[i] = wa * a[i] + wb * bb[i];
    hkp_quat_normalize(r);
}

double hkp_quat_angle(const double a[4], const double b[4])
{
    double d = fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
    if (d > 1)
        d = 1;
    return 2 * acos(d);
}

void hkp_quat_to_m3(double m[9], const double q[4])
{
    double w = q[0], x = q[1], y = q[2], z = q[3];
    m[0] = 1 - 2 * (y * y + z * z);
    m[1] = 2 * (x * y - w * z);
    m[2] = 2 * (x * z + w * y);
    m[3] = 2 * (x * y + w * z);
    m[4] = 1 - 2 * (x * x + z * z);
    m[5] = 2 * (y * z - w * x);
    m[6] = 2 * (x * z - w * y);
    m[7] = 2 * (y * z + w * x);
    m[8] = 1 - 2 * (x * x + y * y);
}

void hkp_quat_from_m3(double q[4], const double m[9])
{
    double tr = m[0] + m[4] + m[8];
    if (tr > 0) {
        double s = 2 * sqrt(tr + 1);
        q[0] = 0.25 * s;
        q[1] = (m[7] - m[5]) / s;
        q[2] = (m[2] - m[6]) / s;
        q[3] = (m[3] - m[1]) / s;
    } else if (m[0] > m[4] && m[0] > m[8]) {
        double s = 2 * sqrt(1 + m[0] - m[4] - m[8]);
        q[0] = (m[7] - m[5]) / s;
        q[1] = 0.25 * s;
        q[2] = (m[1] + m[3]) / s;
        q[3] = (m[2] + m[6]) / s;
    } else if (m[4] > m[8]) {
        double s = 2 * sqrt(1 + m[4] - m[0] - m[8]);
        q[0] = (m[2] - m[6]) / s;
        q[1] = (m[1] + m[3]) / s;
        q[2] = 0.25 * s;
        q[3] = (m[5] + m[7]) / s;
    } else {
        double s = 2 * sqrt(1 + m[8] - m[0] - m[4]);
        q[0] = (m[3] - m[1]) / s;
        q[1] = (m[2] + m[6]) / s;
        q[2] = (m[5] + m[7]) / s;
        q[3] = 0.25 * s;
    }
    hkp_quat_normalize(q);
}

void hkp_quat_from_euler_deg(double q[4], const unsigned axes[3], const double deg[3])
{
    hkp_quat_identity(q);
    for (int i = 0; i < 3; i++) {
        double axis[3] = {0, 0, 0}, r[4];
        axis[axes[i] % 3] = 1;
        hkp_quat_from_axis_angle(r, axis, deg[i] * (HK_PI / 180.0));
        hkp_quat_mul(q, q, r);
    }
}

int hkp_quat_to_euler_deg(double deg[3], const unsigned axes[3], const double q[4])
{
    unsigned i = axes[0], j = axes[1], k = axes[2];
    if (i > 2 || j > 2 || k > 2 || i == j || j == k || i == k)
        return -1;
    /* R = R_i(a) R_j(b) R_k(c); s = +1 for the cyclic orders XYZ, YZX, ZXY */
    double s = ((j + 3 - i) % 3 == 1) ? 1.0 : -1.0;
    double m[9];
    hkp_quat_to_m3(m, q);
#define M(r, c) m[3 * (r) + (c)]
    double sb = s * M(i, k);
    if (sb > 1)
        sb = 1;
    if (sb < -1)
        sb = -1;
    double a, b = asin(sb), c;
    if (fabs(sb) < 1 - 1e-10) {
        a = atan2(-s * M(j, k), M(k, k));
        c = atan2(-s * M(i, j), M(i, i));
    } else { /* gimbal lock: only a + c (or a - c) is defined; put it all in a */
        c = 0;
        a = atan2(s * M(k, j), M(j, j));
    }
#undef M
    deg[0] = a * (180.0 / HK_PI);
    deg[1] = b * (180.0 / HK_PI);
    deg[2] = c * (180.0 / HK_PI);
    return 0;
}
