/* Fairing of free vertices with fixed surroundings: harmonic (L x = 0 on the free vertices, one
 * fixed ring enters) or biharmonic (L M^-1 L x = 0, so the fixed ring and the ring beyond it
 * enter and the patch continues the surrounding curvature). L is the symmetric cotangent or
 * uniform graph Laplacian, M the lumped (barycentric) vertex areas, normalised to mean 1; both
 * systems are symmetric positive definite and go to hk_sparse (CHOLMOD) with x, y, z at once. */
#include "hk_geom.h"
#include "hk_holefill.h"
#include "hk_sparse.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HK_NONE UINT32_MAX

typedef struct hk_trip {
    uint32_t r, c;
    double w;
} hk_trip;

static int hk_trip_cmp(const void *a, const void *b)
{
    const hk_trip *x = a, *y = b;
    if (x->r != y->r)
        return x->r < y->r ? -1 : 1;
    if (x->c != y->c)
        return x->c < y->c ? -1 : 1;
    return 0;
}

static double hk_cot(const double *o, const double *a, const double *b, int clamp)
{
    double u[3], v[3], c[3];
    hk_v3_sub(u, a, o);
    hk_v3_sub(v, b, o);
    hk_v3_cross(c, u, v);
    double s = hk_v3_len(c);
    if (s <= 1e-300)
        return 0;
    double ct = hk_v3_dot(u, v) / s;
    /* Harmonic: obtuse angles would make negative weights and can break definiteness, so clamp.
     * Biharmonic: L_RU^T M^-1 L_RU is positive semi-definite whatever the signs, and the true
     * (negative) cotangents of obtuse angles fit the surface better; only slivers are capped. */
    if (clamp)
        return ct < 1e-3 ? 1e-3 : ct > 1e3 ? 1e3 : ct;
    return ct < -1e3 ? -1e3 : ct > 1e3 ? 1e3 : ct;
}

/* Per-corner share of a triangle's area: a third each (barycentric), or Meyer et al.'s mixed
 * Voronoi areas (Voronoi cell for non-obtuse triangles; half / quarter when obtuse). */
static void hk_mixed_areas(double va[3], const double *p0, const double *p1, const double *p2,
                           double area, int voronoi)
{
    const double *p[3] = {p0, p1, p2};
    if (!voronoi || !(area > 0)) {
        va[0] = va[1] = va[2] = area / 3;
        return;
    }
    double d[3]; /* dot at each corner */
    for (int k = 0; k < 3; k++) {
        double u[3], w[3];
        hk_v3_sub(u, p[(k + 1) % 3], p[k]);
        hk_v3_sub(w, p[(k + 2) % 3], p[k]);
        d[k] = hk_v3_dot(u, w);
    }
    for (int k = 0; k < 3; k++)
        if (d[k] < 0) {
            for (int j = 0; j < 3; j++)
                va[j] = j == k ? area / 2 : area / 4;
            return;
        }
    for (int k = 0; k < 3; k++) {
        /* 1/8 (|pk pj|^2 cot(angle at pl) + |pk pl|^2 cot(angle at pj)), cot = dot / (2 area) */
        int j = (k + 1) % 3, l = (k + 2) % 3;
        double ej = hk_v3_dist2(p[k], p[j]), el = hk_v3_dist2(p[k], p[l]);
        va[k] = (ej * d[l] + el * d[j]) / (16 * area);
    }
}

static int hk_fair_once(double *P, uint32_t vc, const uint32_t *tris, uint32_t tc,
                        const uint8_t *freev, hk_fair_mode mode, hk_weight_mode wmode, int clamp,
                        char *err, size_t errlen)
{
    if (mode == HK_FAIR_NONE)
        return 0;
    uint32_t *col = malloc(((size_t)vc + 1) * sizeof *col);   /* unknown index */
    uint32_t *ridx = malloc(((size_t)vc + 1) * sizeof *ridx); /* row index in R */
    uint8_t *inR = calloc((size_t)vc + 1, 1);
    hk_trip *tr = NULL;
    uint32_t *rowptr = NULL, *rowv = NULL;
    double *mass = NULL, *b = NULL;
    hk_sparse *A = NULL;
    hk_sparse_factor *F = NULL;
    int rc = -2;
    if (!col || !ridx || !inR)
        goto done;
    uint32_t nu = 0;
    for (uint32_t v = 0; v < vc; v++) {
        col[v] = freev[v] ? nu++ : HK_NONE;
        ridx[v] = HK_NONE;
    }
    if (nu == 0) {
        rc = 0;
        goto done;
    }
    /* R: the free vertices and their neighbours (rows of L we need). */
    for (uint32_t f = 0; f < tc; f++) {
        const uint32_t *t = tris + 3 * (size_t)f;
        if (freev[t[0]] || freev[t[1]] || freev[t[2]])
            inR[t[0]] = inR[t[1]] = inR[t[2]] = 1;
    }
    uint32_t nr = 0;
    for (uint32_t v = 0; v < vc; v++)
        if (inR[v])
            ridx[v] = nr++;
    rowv = malloc(((size_t)nr + 1) * sizeof *rowv);
    mass = calloc((size_t)nr + 1, sizeof *mass);
    if (!rowv || !mass)
        goto done;
    for (uint32_t v = 0; v < vc; v++)
        if (inR[v])
            rowv[ridx[v]] = v;
    /* Laplacian triplets of the rows in R: off-diagonal +w, diagonal -sum w. */
    size_t ntr = 0, cap = 0;
    for (uint32_t f = 0; f < tc; f++) {
        const uint32_t *t = tris + 3 * (size_t)f;
        if (!inR[t[0]] && !inR[t[1]] && !inR[t[2]])
            continue;
        if (ntr + 12 > cap) {
            cap = cap ? 2 * cap : 4096;
            hk_trip *n2 = realloc(tr, cap * sizeof *n2);
            if (!n2)
                goto done;
            tr = n2;
        }
        double area = hk_tri_area(P + 3 * (size_t)t[0], P + 3 * (size_t)t[1], P + 3 * (size_t)t[2]);
        double va[3];
        hk_mixed_areas(va, P + 3 * (size_t)t[0], P + 3 * (size_t)t[1], P + 3 * (size_t)t[2], area,
                       0);
        for (int k = 0; k < 3; k++) {
            uint32_t a = t[k], c = t[(k + 1) % 3], o = t[(k + 2) % 3];
            if (inR[a])
                mass[ridx[a]] += va[k];
            double w = wmode == HK_WEIGHTS_COTANGENT
                           ? 0.5 * hk_cot(P + 3 * (size_t)o, P + 3 * (size_t)a,
                                          P + 3 * (size_t)c, clamp)
                           : 0.5;
            if (inR[a]) {
                tr[ntr++] = (hk_trip){ridx[a], c, w};
                tr[ntr++] = (hk_trip){ridx[a], a, -w};
            }
            if (inR[c]) {
                tr[ntr++] = (hk_trip){ridx[c], a, w};
                tr[ntr++] = (hk_trip){ridx[c], c, -w};
            }
        }
    }
    qsort(tr, ntr, sizeof *tr, hk_trip_cmp);
    size_t m = 0;
    for (size_t k = 0; k < ntr; k++) {
        if (m && tr[m - 1].r == tr[k].r && tr[m - 1].c == tr[k].c)
            tr[m - 1].w += tr[k].w;
        else
            tr[m++] = tr[k];
    }
    rowptr = calloc((size_t)nr + 2, sizeof *rowptr);
    if (!rowptr)
        goto done;
    for (size_t k = 0; k < m; k++)
        rowptr[tr[k].r + 1]++;
    for (uint32_t r = 0; r < nr; r++)
        rowptr[r + 1] += rowptr[r];
    double msum = 0;
    for (uint32_t r = 0; r < nr; r++)
        msum += mass[r];
    double mmean = nr ? msum / nr : 1;
    for (uint32_t r = 0; r < nr; r++) {
        if (wmode == HK_WEIGHTS_UNIFORM || !(mass[r] > 0) || !(mmean > 0))
            mass[r] = 1;
        else
            mass[r] /= mmean;
    }

    A = hk_sparse_new(nu, (size_t)nu * (mode == HK_FAIR_BIHARMONIC ? 40 : 8));
    b = calloc(3 * (size_t)nu, sizeof *b);
    if (!A || !b)
        goto done;
    for (uint32_t v = 0; v < vc; v++) {
        if (col[v] == HK_NONE)
            continue;
        uint32_t i = col[v], r = ridx[v];
        for (uint32_t k = rowptr[r]; k < rowptr[r + 1]; k++) {
            uint32_t j = tr[k].c;
            double lij = tr[k].w;
            if (mode == HK_FAIR_HARMONIC) {
                /* -L_UU x_U = L_UK x_K */
                if (col[j] != HK_NONE) {
                    if (hk_sparse_add(A, i, col[j], -lij))
                        goto done;
                } else {
                    for (int d = 0; d < 3; d++)
                        b[(size_t)d * nu + i] += lij * P[3 * (size_t)j + d];
                }
                continue;
            }
            uint32_t rj = ridx[j];
            double s = lij / mass[rj];
            for (uint32_t q = rowptr[rj]; q < rowptr[rj + 1]; q++) {
                uint32_t kk = tr[q].c;
                double c = s * tr[q].w;
                if (col[kk] != HK_NONE) {
                    if (hk_sparse_add(A, i, col[kk], c))
                        goto done;
                } else {
                    for (int d = 0; d < 3; d++)
                        b[(size_t)d * nu + i] -= c * P[3 * (size_t)kk + d];
                }
            }
        }
    }
    char e2[200] = "";
    F = hk_sparse_factorize(A, e2, sizeof e2);
    if (!F) {
        snprintf(err, errlen, "fairing: %s", e2);
        rc = -1;
        goto done;
    }
    if (hk_sparse_solve(F, b, b, 3))
        goto done;
    for (uint32_t v = 0; v < vc; v++)
        if (col[v] != HK_NONE) {
            double x[3];
            for (int d = 0; d < 3; d++)
                x[d] = b[(size_t)d * nu + col[v]];
            if (isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]))
                hk_v3_copy(P + 3 * (size_t)v, x);
        }
    rc = 0;
done:
    if (rc == -2)
        snprintf(err, errlen, "fairing: out of memory");
    hk_sparse_factor_free(F);
    hk_sparse_free(A);
    free(b);
    free(rowptr);
    free(rowv);
    free(mass);
    free(tr);
    free(inR);
    free(ridx);
    free(col);
    return rc;
}

int hk_fair_vertices(double *P, uint32_t vc, const uint32_t *tris, uint32_t tc,
                     const uint8_t *freev, hk_fair_mode mode, hk_weight_mode wmode, char *err,
                     size_t errlen)
{
    int clamp = mode != HK_FAIR_BIHARMONIC;
    int rc = hk_fair_once(P, vc, tris, tc, freev, mode, wmode, clamp, err, errlen);
    if (rc == -1 && !clamp) /* singular (degenerate patch): the clamped weights are definite */
        rc = hk_fair_once(P, vc, tris, tc, freev, mode, wmode, 1, err, errlen);
    return rc;
}
