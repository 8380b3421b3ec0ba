/* Linear blend and dual quaternion skinning (see hk_deform.h). */
#include "hk_deform.h"

#include "hk_quat.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void hkp_skin_lbs(const double *rest, const hkp_vweights *w, const double *M, double *out)
{
    for (uint32_t v = 0; v < w->vertex_count; v++) {
        const double *p = rest + 3 * (size_t)v;
        double r[3] = {0, 0, 0}, sum = 0;
        for (uint32_t k = w->offset[v]; k < w->offset[v + 1]; k++) {
            const double *m = M + 16 * (size_t)w->joint[k];
            double a = w->weight[k];
            sum += a;
            for (int i = 0; i < 3; i++)
                r[i] += a * (m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i]);
        }
        /* weights sum to 1 only to float precision (the host allows 1e-3): dividing by the
         * sum keeps a vertex of one rigid part exactly rigid instead of scaled about the
         * origin */
        if (sum > 0)
            for (int i = 0; i < 3; i++)
                r[i] /= sum;
        else
            memcpy(r, p, sizeof r);
        memcpy(out + 3 * (size_t)v, r, sizeof r);
    }
}

/* Unit dual quaternion (real q0, dual qe = 1/2 t q0) of a column-major rigid 4x4. */
static void dq_from_m4(double q0[4], double qe[4], const double *m)
{
    double R[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            R[r * 3 + c] = m[c * 4 + r];
    hkp_quat_from_m3(q0, R);
    hkp_quat_normalize(q0);
    double t[4] = {0, m[12], m[13], m[14]};
    hkp_quat_mul(qe, t, q0);
    for (int i = 0; i < 4; i++)
        qe[i] *= 0.5;
}

int hkp_skin_dqs(const double *rest, const hkp_vweights *w, const double *M, uint32_t joint_count,
                 double *out)
{
    double *dq = malloc(((size_t)joint_count * 8 + 1) * sizeof *dq);
    if (!dq)
        return -2;
    for (uint32_t j = 0; j < joint_count; j++)
        dq_from_m4(dq + 8 * (size_t)j, dq + 8 * (size_t)j + 4, M + 16 * (size_t)j);
    for (uint32_t v = 0; v < w->vertex_count; v++) {
        const double *p = rest + 3 * (size_t)v;
        uint32_t b = w->offset[v], e = w->offset[v + 1];
        if (b == e) {
            memcpy(out + 3 * (size_t)v, p, 3 * sizeof *p);
            continue;
        }
        /* antipodality: q and -q are the same rotation; blend every quaternion in the
         * hemisphere of the vertex's dominant joint so the shortest path is interpolated */
        uint32_t piv = b;
        for (uint32_t k = b + 1; k < e; k++)
            if (w->weight[k] > w->weight[piv])
                piv = k;
        const double *qp = dq + 8 * (size_t)w->joint[piv];
        double c0[4] = {0, 0, 0, 0}, ce[4] = {0, 0, 0, 0};
        for (uint32_t k = b; k < e; k++) {
            const double *q = dq + 8 * (size_t)w->joint[k];
            double a = w->weight[k];
            if (q[0] * qp[0] + q[1] * qp[1] + q[2] * qp[2] + q[3] * qp[3] < 0)
                a = -a;
            for (int i = 0; i < 4; i++) {
                c0[i] += a * q[i];
                ce[i] += a * q[4 + i];
            }
        }
        double len = sqrt(c0[0] * c0[0] + c0[1] * c0[1] + c0[2] * c0[2] + c0[3] * c0[3]);
        if (!(len > 1e-12)) { /* weights of opposite rotations cancelled: keep the pivot's */
            memcpy(c0, qp, sizeof c0);
            memcpy(ce, qp + 4, sizeof ce);
            len = 1;
        }
        for (int i = 0; i < 4; i++) {
            c0[i] /= len;
            ce[i] /= len;
        }
        /* Kavan et al. 2007, Algorithm 1: rotation by c0, translation
         * 2 (c0.w ce.vec - ce.w c0.vec + c0.vec x ce.vec) */
        double r[3];
        hkp_quat_rotate(r, c0, p);
        const double *u = c0 + 1, *d = ce + 1;
        double t[3] = {c0[0] * d[0] - ce[0] * u[0] + (u[1] * d[2] - u[2] * d[1]),
                       c0[0] * d[1] - ce[0] * u[1] + (u[2] * d[0] - u[0] * d[2]),
                       c0[0] * d[2] - ce[0] * u[2] + (u[0] * d[1] - u[1] * d[0])};
        for (int i = 0; i < 3; i++)
            out[3 * (size_t)v + (size_t)i] = r[i] + 2 * t[i];
    }
    free(dq);
    return 0;
}
