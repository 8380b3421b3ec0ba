/* Unit quaternions for joint rotations, q = {w, x, y, z}, and Euler angles in BVH's convention:
 * axes[0..2] (0 = X, 1 = Y, 2 = Z) listed in file order give R = R(axes[0]) R(axes[1]) R(axes[2]),
 * so a vector in the joint's frame maps to the parent's frame as R v. No state, no allocation. */
#ifndef HK_QUAT_H
#define HK_QUAT_H

void hkp_quat_identity(double q[4]);
void hkp_quat_mul(double r[4], const double a[4], const double b[4]);
void hkp_quat_conj(double r[4], const double a[4]);
void hkp_quat_normalize(double q[4]);
/* r = q v q* */
void hkp_quat_rotate(double r[3], const double q[4], const double v[3]);
void hkp_quat_from_axis_angle(double q[4], const double axis[3], double radians);
/* Axis is unit; angle in [0, pi]; the identity gives axis (0, 0, 1) and angle 0. */
void hkp_quat_to_axis_angle(const double q[4], double axis[3], double *radians);
/* Smallest rotation taking direction a to direction b (neither needs to be unit; a zero vector
 * gives the identity). */
void hkp_quat_from_to(double q[4], const double a[3], const double b[3]);
/* Shortest-path spherical interpolation, t in [0, 1]. */
void hkp_quat_slerp(double r[4], const double a[4], const double b[4], double t);
/* Angle of the rotation a^-1 b, in [0, pi]. */
double hkp_quat_angle(const double a[4], const double b[4]);
/* Row-major 3x3 matrices. */
void hkp_quat_to_m3(double m[9], const double q[4]);
void hkp_quat_from_m3(double q[4], const double m[9]);

/* Euler angles in degrees, axes as described above. to_euler needs the three axes distinct;
 * at gimbal lock the last angle is 0. Returns -1 when the axes are not a permutation. */
void hkp_quat_from_euler_deg(double q[4], const unsigned axes[3], const double deg[3]);
int hkp_quat_to_euler_deg(double deg[3], const unsigned axes[3], const double q[4]);

#endif
