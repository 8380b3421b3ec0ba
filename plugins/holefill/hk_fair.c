/* Fairing of free vertices with fixed surroundings: harmonic (L x = 0 on the free vertices, one
 * fixed ring enters), biharmonic (L M^-1 L x = 0, two fixed rings: the patch continues the
 * surrounding curvature) or triharmonic ((L M^-1)^2 L x = 0, three rings). L is the symmetric
 * cotangent or uniform graph Laplacian, M the lumped (barycentric) vertex areas, normalised to
 * mean 1. The SPD systems go through hk_sparse's fixed-pattern API so that refits with new
 * weights reuse the pattern and the symbolic analysis and only refactorise; x, y, z at once. */
#include "hk_geom.h"
#include "hk_holefill.h"
#include "hk_sparse.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HK_NONE UINT32_MAX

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

/* One fairing system over a fixed triangle set: the Laplacian pattern (rows R = free vertices
 * and their neighbours), the pattern of the SPD matrix (lower triangle, CSC) and its symbolic
 * analysis are built once; each refit only recomputes values and refactorises. */
typedef struct hk_fairsys {
    uint32_t vc, nu, nr;
    uint32_t *col;  /* vc: unknown index or HK_NONE */
    uint32_t *ridx; /* vc: row in R or HK_NONE */
    uint32_t *rowv; /* nr: vertex of row */
    uint32_t *lp, *lj; /* Laplacian CSR over R: columns are vertex ids, sorted */
    double *lw, *mass;
    uint32_t *ap, *ai; /* lower triangle CSC of A: column i holds rows >= i */
    double *work;      /* nu, zero between rows */
    double *b;         /* 3 * nu: right-hand sides, then the solution */
    hk_sparse_pattern *pat; /* A's pattern (ap, ai), its values and factorisation */
} hk_fairsys;

static void hk_fairsys_free(hk_fairsys *s)
{
    hk_sparse_pattern_free(s->pat);
    free(s->col);
    free(s->ridx);
    free(s->rowv);
    free(s->lp);
    free(s->lj);
    free(s->lw);
    free(s->mass);
    free(s->ap);
    free(s->ai);
    free(s->work);
    free(s->b);
}

static int hk_u32_cmp(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

/* The Laplacian pattern over R and A's lower pattern (ap, ai); 0, -2 on no memory. */
static int hk_fairsys_pattern(hk_fairsys *s, uint32_t vc, const uint32_t *tris, uint32_t tc,
                              const uint8_t *freev, hk_fair_mode mode)
{
    s->vc = vc;
    s->col = malloc(((size_t)vc + 1) * sizeof *s->col);
    s->ridx = malloc(((size_t)vc + 1) * sizeof *s->ridx);
    if (!s->col || !s->ridx)
        return -2;
    uint32_t nu = 0;
    for (uint32_t v = 0; v < vc; v++) {
        s->col[v] = freev[v] ? nu++ : HK_NONE;
        s->ridx[v] = HK_NONE;
    }
    s->nu = nu;
    if (nu == 0)
        return 0;
    /* R: the free vertices and their neighbours; triharmonic: and theirs (ridx = level 1..) */
    for (uint32_t v = 0; v < vc; v++)
        if (freev[v])
            s->ridx[v] = 1;
    uint32_t levels = mode == HK_FAIR_TRIHARMONIC ? 2 : 1;
    for (uint32_t lev = 1; lev <= levels; lev++)
        for (uint32_t f = 0; f < tc; f++) {
            const uint32_t *t = tris + 3 * (size_t)f;
            int touch = 0;
            for (int k = 0; k < 3; k++)
                touch |= s->ridx[t[k]] != HK_NONE && s->ridx[t[k]] <= lev;
            if (touch)
                for (int k = 0; k < 3; k++)
                    if (s->ridx[t[k]] == HK_NONE)
                        s->ridx[t[k]] = lev + 1;
        }
    uint32_t nr = 0;
    for (uint32_t v = 0; v < vc; v++)
        if (s->ridx[v] != HK_NONE)
            s->ridx[v] = nr++;
    s->nr = nr;
    s->rowv = malloc(((size_t)nr + 1) * sizeof *s->rowv);
    s->lp = calloc((size_t)nr + 2, sizeof *s->lp);
    s->mass = malloc(((size_t)nr + 1) * sizeof *s->mass);
    if (!s->rowv || !s->lp || !s->mass)
        return -2;
    for (uint32_t v = 0; v < vc; v++)
        if (s->ridx[v] != HK_NONE)
            s->rowv[s->ridx[v]] = v;
    /* Laplacian rows: the vertex itself and its neighbours through the triangles touching R
     * (2 candidates per corner, then sorted and made unique per row) */
    for (uint32_t f = 0; f < tc; f++) {
        const uint32_t *t = tris + 3 * (size_t)f;
        for (int k = 0; k < 3; k++)
            if (s->ridx[t[k]] != HK_NONE)
                s->lp[s->ridx[t[k]] + 1] += 2;
    }
    for (uint32_t r = 0; r < nr; r++)
        s->lp[r + 1] += s->lp[r] + 1; /* + the diagonal */
    size_t cap = s->lp[nr];
    s->lj = malloc((cap + 1) * sizeof *s->lj);
    uint32_t *cur = malloc(((size_t)nr + 1) * sizeof *cur);
    if (!s->lj || !cur) {
        free(cur);
        return -2;
    }
    for (uint32_t r = 0; r < nr; r++) {
        s->lj[s->lp[r]] = s->rowv[r];
        cur[r] = s->lp[r] + 1;
    }
    for (uint32_t f = 0; f < tc; f++) {
        const uint32_t *t = tris + 3 * (size_t)f;
        for (int k = 0; k < 3; k++) {
            uint32_t r = s->ridx[t[k]];
            if (r != HK_NONE) {
                s->lj[cur[r]++] = t[(k + 1) % 3];
                s->lj[cur[r]++] = t[(k + 2) % 3];
            }
        }
    }
    free(cur);
    size_t w = 0;
    for (uint32_t r = 0; r < nr; r++) {
        uint32_t a = s->lp[r], e = s->lp[r + 1];
        qsort(s->lj + a, e - a, sizeof *s->lj, hk_u32_cmp);
        s->lp[r] = (uint32_t)w;
        for (uint32_t q = a; q < e; q++)
            if (q == a || s->lj[q] != s->lj[q - 1])
                s->lj[w++] = s->lj[q];
    }
    s->lp[nr] = (uint32_t)w;
    s->lw = malloc((w + 1) * sizeof *s->lw);
    s->work = calloc((size_t)nu + 1, sizeof *s->work);
    s->b = malloc(3 * (size_t)nu * sizeof *s->b);
    s->ap = calloc((size_t)nu + 1, sizeof *s->ap);
    uint32_t *mark = malloc(((size_t)nu + 1) * sizeof *mark);
    size_t acap = (size_t)nu * (mode == HK_FAIR_HARMONIC ? 4 : 16) + 16, an = 0;
    s->ai = malloc(acap * sizeof *s->ai);
    if (!s->lw || !s->work || !s->b || !s->ap || !mark || !s->ai) {
        free(mark);
        return -2;
    }
    for (uint32_t i = 0; i < nu; i++)
        mark[i] = HK_NONE;
    /* A's lower pattern, column by column (= row i's unknowns >= i, A symmetric) */
    for (uint32_t v = 0; v < vc; v++) {
        uint32_t i = s->col[v];
        if (i == HK_NONE)
            continue;
        s->ap[i] = (uint32_t)an;
        uint32_t r = s->ridx[v];
        /* reach: j (harmonic), j's row (biharmonic), rows of j's row (triharmonic) */
        for (uint32_t q = s->lp[r]; q < s->lp[r + 1]; q++) {
            uint32_t j = s->lj[q];
            uint32_t lo = q, hi = q + 1, mlo = 0, mhi = 1;
            if (mode != HK_FAIR_HARMONIC) {
                lo = s->lp[s->ridx[j]];
                hi = s->lp[s->ridx[j] + 1];
            }
            for (uint32_t x = lo; x < hi; x++) {
                if (mode == HK_FAIR_TRIHARMONIC) {
                    mlo = s->lp[s->ridx[s->lj[x]]];
                    mhi = s->lp[s->ridx[s->lj[x]] + 1];
                }
                for (uint32_t y = mlo; y < mhi; y++) {
                    uint32_t c = s->col[s->lj[mode == HK_FAIR_TRIHARMONIC ? y : x]];
                    if (c == HK_NONE || c < i || mark[c] == i)
                        continue;
                    mark[c] = i;
                    if (an == acap) {
                        acap *= 2;
                        uint32_t *g = realloc(s->ai, acap * sizeof *g);
                        if (!g) {
                            free(mark);
                            return -2;
                        }
                        s->ai = g;
                    }
                    s->ai[an++] = c;
                }
            }
        }
        qsort(s->ai + s->ap[i], an - s->ap[i], sizeof *s->ai, hk_u32_cmp);
    }
    s->ap[nu] = (uint32_t)an;
    free(mark);
    return 0;
}

/* Patterns; returns 0, or -2 with a message in err. s->nu == 0: nothing to solve. */
static int hk_fairsys_build(hk_fairsys *s, uint32_t vc, const uint32_t *tris, uint32_t tc,
                            const uint8_t *freev, hk_fair_mode mode, char *err, size_t errlen)
{
    memset(s, 0, sizeof *s);
    if (hk_fairsys_pattern(s, vc, tris, tc, freev, mode)) {
        snprintf(err, errlen, "fairing: out of memory");
        return -2;
    }
    if (s->nu == 0)
        return 0;
    char msg[200];
    s->pat = hk_sparse_pattern_new(s->nu, s->ap, s->ai, msg, sizeof msg);
    if (!s->pat) {
        snprintf(err, errlen, "fairing: %s", msg);
        return -2;
    }
    return 0;
}

/* Values from the current positions, factorisation (analysis on the first call) and solve;
 * the free vertices move. Returns 0, -1 not positive definite, -2. */
static int hk_fairsys_solve(hk_fairsys *s, double *P, const uint32_t *tris, uint32_t tc,
                            hk_fair_mode mode, hk_weight_mode wmode, int clamp, char *err,
                            size_t errlen)
{
    uint32_t nu = s->nu, nr = s->nr;
    memset(s->lw, 0, (size_t)s->lp[nr] * sizeof *s->lw);
    memset(s->mass, 0, (size_t)nr * sizeof *s->mass);
    for (uint32_t f = 0; f < tc; f++) {
        const uint32_t *t = tris + 3 * (size_t)f;
        uint32_t r3[3] = {s->ridx[t[0]], s->ridx[t[1]], s->ridx[t[2]]};
        if (r3[0] == HK_NONE && r3[1] == HK_NONE && r3[2] == HK_NONE)
            continue;
        double area = hk_tri_area(P + 3 * (size_t)t[0], P + 3 * (size_t)t[1], P + 3 * (size_t)t[2]);
        for (int k = 0; k < 3; k++) {
            uint32_t a = t[k], c = t[(k + 1) % 3], o = t[(k + 2) % 3];
            uint32_t ra = r3[k], rc = r3[(k + 1) % 3];
            if (ra != HK_NONE)
                s->mass[ra] += area / 3;
            if ((ra == HK_NONE && rc == HK_NONE) || a == c)
                continue; /* a zero-length edge adds +w and -w to the same entry */
            double w = wmode == HK_WEIGHTS_COTANGENT
                           ? 0.5 * hk_cot(P + 3 * (size_t)o, P + 3 * (size_t)a,
                                          P + 3 * (size_t)c, clamp)
                           : 0.5;
            for (int side = 0; side < 2; side++) {
                uint32_t r = side ? rc : ra, other = side ? a : c;
                if (r == HK_NONE)
                    continue;
                /* lj[lp[r]] is the diagonal only when it sorts first: search both */
                for (uint32_t q = s->lp[r]; q < s->lp[r + 1]; q++) {
                    if (s->lj[q] == other)
                        s->lw[q] += w;
                    else if (s->lj[q] == s->rowv[r])
                        s->lw[q] -= w;
                }
            }
        }
    }
    double msum = 0;
    for (uint32_t r = 0; r < nr; r++)
        msum += s->mass[r];
    double mmean = nr ? msum / nr : 1;
    for (uint32_t r = 0; r < nr; r++) {
        if (wmode == HK_WEIGHTS_UNIFORM || !(s->mass[r] > 0) || !(mmean > 0))
            s->mass[r] = 1;
        else
            s->mass[r] /= mmean;
    }
    memset(s->b, 0, 3 * (size_t)nu * sizeof *s->b);
    double *Ax = hk_sparse_pattern_values(s->pat);
    for (uint32_t v = 0; v < s->vc; v++) {
        uint32_t i = s->col[v];
        if (i == HK_NONE)
            continue;
        uint32_t r = s->ridx[v];
        for (uint32_t q = s->lp[r]; q < s->lp[r + 1]; q++) {
            uint32_t j = s->lj[q];
            double lij = s->lw[q];
            if (mode == HK_FAIR_HARMONIC) {
                /* -L_UU x_U = L_UK x_K */
                if (s->col[j] != HK_NONE) {
                    if (s->col[j] >= i)
                        s->work[s->col[j]] -= lij;
                } else {
                    for (int d = 0; d < 3; d++)
                        s->b[(size_t)d * nu + i] += lij * P[3 * (size_t)j + d];
                }
                continue;
            }
            uint32_t rj = s->ridx[j];
            double sc = lij / s->mass[rj];
            if (mode == HK_FAIR_TRIHARMONIC) {
                /* -L M^-1 L M^-1 L: PSD whenever -L is (clamped weights); with signed ones
                 * usually, and a failed factorisation falls back to clamped */
                for (uint32_t x = s->lp[rj]; x < s->lp[rj + 1]; x++) {
                    uint32_t l = s->lj[x], rl = s->ridx[l];
                    double sl = -sc * s->lw[x] / s->mass[rl];
                    for (uint32_t y = s->lp[rl]; y < s->lp[rl + 1]; y++) {
                        uint32_t kk = s->lj[y], ck = s->col[kk];
                        double c = sl * s->lw[y];
                        if (ck != HK_NONE) {
                            if (ck >= i)
                                s->work[ck] += c;
                        } else {
                            for (int d = 0; d < 3; d++)
                                s->b[(size_t)d * nu + i] -= c * P[3 * (size_t)kk + d];
                        }
                    }
                }
                continue;
            }
            for (uint32_t x = s->lp[rj]; x < s->lp[rj + 1]; x++) {
                uint32_t kk = s->lj[x], ck = s->col[kk];
                double c = sc * s->lw[x];
                if (ck != HK_NONE) {
                    if (ck >= i)
                        s->work[ck] += c;
                } else {
                    for (int d = 0; d < 3; d++)
                        s->b[(size_t)d * nu + i] -= c * P[3 * (size_t)kk + d];
                }
            }
        }
        for (uint32_t q = s->ap[i]; q < s->ap[i + 1]; q++) {
            Ax[q] = s->work[s->ai[q]];
            s->work[s->ai[q]] = 0;
        }
    }
    char msg[200];
    int rc = hk_sparse_pattern_factorize(s->pat, msg, sizeof msg);
    if (rc) {
        snprintf(err, errlen, "fairing: %s", msg);
        return rc;
    }
    if (hk_sparse_pattern_solve(s->pat, s->b, s->b, 3)) {
        snprintf(err, errlen, "fairing: out of memory solving a %u x %u system", nu, nu);
        return -2;
    }
    const double *x = s->b;
    for (uint32_t v = 0; v < s->vc; v++) {
        uint32_t i = s->col[v];
        if (i == HK_NONE)
            continue;
        double p[3] = {x[i], x[(size_t)nu + i], x[2 * (size_t)nu + i]};
        if (isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]))
            hk_v3_copy(P + 3 * (size_t)v, p);
    }
    return 0;
}

int hk_fair_vertices_refit(double *P, uint32_t vc, const uint32_t *tris, uint32_t tc,
                           const uint8_t *freev, hk_fair_mode mode, hk_weight_mode wmode,
                           uint32_t iterations, double tolerance, uint32_t *solves, char *err,
                           size_t errlen)
{
    if (solves)
        *solves = 0;
    if (mode == HK_FAIR_NONE)
        return 0;
    hk_fairsys s;
    int rc = hk_fairsys_build(&s, vc, tris, tc, freev, mode, err, errlen);
    double *prev = NULL;
    if (rc == 0 && s.nu && iterations > 1 && tolerance > 0) {
        prev = malloc(3 * (size_t)s.nu * sizeof *prev);
        if (!prev) {
            rc = -2;
            snprintf(err, errlen, "fairing: out of memory");
        }
    }
    for (uint32_t it = 0; rc == 0 && s.nu && it < (iterations ? iterations : 1); it++) {
        if (prev)
            for (uint32_t v = 0; v < vc; v++)
                if (s.col[v] != HK_NONE)
                    hk_v3_copy(prev + 3 * (size_t)s.col[v], P + 3 * (size_t)v);
        /* signed cotangents where they are allowed to be (biharmonic: always PSD; triharmonic:
         * usually, and it fits 9 of 12 benchmark holes better than clamped), else clamped */
        int clamp = mode == HK_FAIR_HARMONIC;
        rc = hk_fairsys_solve(&s, P, tris, tc, mode, wmode, clamp, err, errlen);
        if (rc == -1 && !clamp) /* singular (degenerate patch): clamped weights are definite */
            rc = hk_fairsys_solve(&s, P, tris, tc, mode, wmode, 1, err, errlen);
        if (rc)
            break;
        if (solves)
            (*solves)++;
        if (!prev || it == 0)
            continue;
        /* converged: the refit moved no vertex by more than tolerance */
        double dmax = 0;
        for (uint32_t v = 0; v < vc; v++)
            if (s.col[v] != HK_NONE)
                dmax = fmax(dmax, hk_v3_dist(prev + 3 * (size_t)s.col[v], P + 3 * (size_t)v));
        if (dmax < tolerance)
            break;
    }
    free(prev);
    hk_fairsys_free(&s);
    return rc;
}

int hk_fair_vertices(double *P, uint32_t vc, const uint32_t *tris, uint32_t tc,
                     const uint8_t *freev, hk_fair_mode mode, hk_weight_mode wmode, char *err,
                     size_t errlen)
{
    return hk_fair_vertices_refit(P, vc, tris, tc, freev, mode, wmode, 1, 0, NULL, err, errlen);
}
