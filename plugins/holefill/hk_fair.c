/* Fairing of free vertices with fixed surroundings: harmonic (L x = 0 on the free vertices, one
 * fixed ring enters), biharmonic (L M^-1 L x = 0, two fixed rings: the patch continues the
 * surrounding curvature) or triharmonic ((L M^-1)^2 L x = 0, three rings). L is the symmetric
 * cotangent or uniform graph Laplacian, M the lumped vertex areas (barycentric, or Meyer's mixed
 * Voronoi areas as CGAL's fairing uses), normalised to mean 1. The SPD systems go through hkp_sparse's fixed-pattern API so that refits with new
 * weights reuse the pattern and the symbolic analysis and only refactorise; x, y, z at once. */
#include "hk_geom.h"
#include "hk_holefill.h"
#include "hk_sparse.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HK_NONE UINT32_MAX

static double hkp_cot(const double *o, const double *a, const double *b, int clamp)
{
    double ct = hkp_tri_cot(o, a, b);
    /* Harmonic: obtuse angles would make negative weights and can break definiteness, so clamp.
     * Biharmonic: L_RU^T M^-1 L_RU is positive semi-definite whatever the signs, and the true
     * (negative) cotangents of obtuse angles fit the surface better; only slivers are capped. */
    if (clamp)
        return ct < 1e-3 ? 1e-3 : ct > 1e3 ? 1e3 : ct;
    return ct < -1e3 ? -1e3 : ct > 1e3 ? 1e3 : ct;
}

/* Meyer's mixed Voronoi shares of triangle t's area (hk_geom.h). */
static void hkp_mixed_shares(const double *P, const uint32_t *t, double area, double share[3])
{
    hkp_tri_mixed_areas(P + 3 * (size_t)t[0], P + 3 * (size_t)t[1], P + 3 * (size_t)t[2], area,
                       share);
}

/* One fairing system over a fixed triangle set: the Laplacian pattern (rows R = free vertices
 * and their neighbours), the pattern of the SPD matrix (lower triangle, CSC) and its symbolic
 * analysis are built once; each refit only recomputes values and refactorises. */
typedef struct hkp_fairsys {
    uint32_t vc, nu, nr;
    uint32_t *col;  /* vc: unknown index or HK_NONE */
    uint32_t *ridx; /* vc: row in R or HK_NONE */
    uint32_t *rowv; /* nr: vertex of row */
    uint32_t *lp, *lj; /* Laplacian CSR over R: columns are vertex ids, sorted */
    double *lw, *mass;
    uint32_t *ap, *ai; /* lower triangle CSC of A: column i holds rows >= i */
    double *work;      /* nu, zero between rows */
    double *b;         /* 3 * nu: right-hand sides, then the solution */
    hkp_sparse_pattern *pat; /* A's pattern (ap, ai), its values and factorisation */
    /* curvature targets: the rows R, then the ring outside them (hidx >= nr, known curvature) */
    uint32_t nh;
    uint32_t *hidx;      /* vc: index in R + outer ring or HK_NONE (R rows keep their ridx) */
    double *hnrm, *hlap; /* 3 * nh: area-weighted normal, cotangent Laplacian */
    double *harea;       /* nh: lumped area (not normalised) */
    double *hval;        /* nr: interpolated mean-curvature density, then scratch */
    uint32_t *nbp, *nbv; /* outer ring o: nbp[o + 1] known vertices within HK_CURV_RINGS rings,
                          * at nbv + o * HK_CURV_NB_MAX */
    double *hout;        /* outer ring: its measured mean-curvature density (set once) */
    int have_hout;
    hkp_sparse_factor *hfac; /* uniform Laplace over R, Dirichlet on the outer ring */
} hkp_fairsys;

static void hkp_fairsys_free(hkp_fairsys *s)
{
    hkp_sparse_pattern_free(s->pat);
    hkp_sparse_factor_free(s->hfac);
    free(s->nbp);
    free(s->nbv);
    free(s->hout);
    free(s->hidx);
    free(s->hnrm);
    free(s->hlap);
    free(s->harea);
    free(s->hval);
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

static int hkp_u32_cmp(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

/* The Laplacian pattern over R and A's lower pattern (ap, ai); 0, -2 on no memory. */
static int hkp_fairsys_pattern(hkp_fairsys *s, uint32_t vc, const uint32_t *tris, uint32_t tc,
                              const uint8_t *freev, hkp_fair_mode mode)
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
        qsort(s->lj + a, e - a, sizeof *s->lj, hkp_u32_cmp);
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
        qsort(s->ai + s->ap[i], an - s->ap[i], sizeof *s->ai, hkp_u32_cmp);
    }
    s->ap[nu] = (uint32_t)an;
    free(mark);
    return 0;
}

/* Patterns; returns 0, or -2 with a message in err. s->nu == 0: nothing to solve. */
static int hkp_fairsys_build(hkp_fairsys *s, uint32_t vc, const uint32_t *tris, uint32_t tc,
                            const uint8_t *freev, hkp_fair_mode mode, hkp_diag *diag)
{
    memset(s, 0, sizeof *s);
    if (hkp_fairsys_pattern(s, vc, tris, tc, freev, mode)) {
        hkp_errf(diag, "fairing: out of memory");
        return -2;
    }
    if (s->nu == 0)
        return 0;
    hkp_diag sd = {{0}, NULL, NULL};
    s->pat = hkp_sparse_pattern_new(s->nu, s->ap, s->ai, &sd);
    if (!s->pat) {
        hkp_errf(diag, "fairing: %s", sd.err);
        return -2;
    }
    return 0;
}

/* Curvature targets (Schneider & Kobbelt 2001: the mean curvature H, a scalar, is harmonic in
 * the patch). Plain biharmonic fairing makes the Laplacian vector Hn harmonic instead, and
 * across a strongly curved hole (the side of a torso) averaging normals of different
 * directions shrinks |Hn|: the patch comes out too flat. Here H is measured on the ring just
 * outside the rows R (its one-rings are all known), interpolated over R by a uniform Laplace
 * solve, and the biharmonic energy sum_r |(Lx)_r - t_r|^2 / m_r is minimised with the target
 * t_r = area_r H_r n_r along the current normal; refits update n. */
/* The outer ring's curvature comes from a quadric fitted over the known vertices within this
 * many rings, not from its one-ring Laplacian: on a scan (0.7 mm noise at 3-4 mm spacing) the
 * one-ring value's noise is ~20 times the torso's curvature. */
#define HK_CURV_RINGS 3
#define HK_CURV_NB_MAX 96

/* Neighbourhoods of the outer ring (breadth-first over the triangles' edges, free vertices
 * excluded). 0 or -2. */
static int hkp_fairsys_curv_nbhd(hkp_fairsys *s, const uint32_t *tris, uint32_t tc)
{
    uint32_t vc = s->vc, no = s->nh - s->nr;
    uint32_t *ap = calloc((size_t)vc + 2, sizeof *ap), *aj = NULL, *stamp = NULL, *dist = NULL;
    s->nbp = calloc((size_t)no + 1, sizeof *s->nbp);
    s->nbv = malloc(((size_t)no * HK_CURV_NB_MAX + 1) * sizeof *s->nbv);
    s->hout = malloc(((size_t)no + 1) * sizeof *s->hout);
    int rc = -2;
    if (!ap || !s->nbp || !s->nbv || !s->hout)
        goto out;
    for (uint32_t f = 0; f < tc; f++)
        for (int k = 0; k < 3; k++)
            ap[tris[3 * (size_t)f + k] + 2] += 2;
    for (uint32_t v = 0; v <= vc; v++)
        ap[v + 1] += ap[v];
    aj = malloc(((size_t)ap[vc + 1] + 1) * sizeof *aj);
    stamp = malloc(((size_t)vc + 1) * sizeof *stamp);
    dist = malloc(((size_t)vc + 1) * sizeof *dist);
    if (!aj || !stamp || !dist)
        goto out;
    for (uint32_t f = 0; f < tc; f++)
        for (int k = 0; k < 3; k++) {
            uint32_t a = tris[3 * (size_t)f + k];
            aj[ap[a + 1]++] = tris[3 * (size_t)f + (k + 1) % 3];
            aj[ap[a + 1]++] = tris[3 * (size_t)f + (k + 2) % 3];
        }
    for (uint32_t v = 0; v < vc; v++)
        stamp[v] = HK_NONE;
    for (uint32_t v = 0; v < vc; v++) {
        uint32_t h = s->hidx[v];
        if (h == HK_NONE || h < s->nr)
            continue;
        /* the list itself is the queue */
        uint32_t *q = s->nbv + (size_t)(h - s->nr) * HK_CURV_NB_MAX, qn = 0;
        q[qn++] = v;
        stamp[v] = h;
        dist[v] = 0;
        for (uint32_t qi = 0; qi < qn; qi++) {
            uint32_t a = q[qi];
            if (dist[a] >= HK_CURV_RINGS)
                continue;
            for (uint32_t e = ap[a]; e < ap[a + 1] && qn < HK_CURV_NB_MAX; e++) {
                uint32_t b = aj[e];
                if (stamp[b] == h || s->col[b] != HK_NONE)
                    continue;
                stamp[b] = h;
                dist[b] = dist[a] + 1;
                q[qn++] = b;
            }
        }
        s->nbp[h - s->nr + 1] = qn;
    }
    rc = 0;
out:
    free(ap);
    free(aj);
    free(stamp);
    free(dist);
    return rc;
}

/* Mean-curvature density (2H, the sign of Lx . n: negative where convex) at p from a quadric
 * height field z = c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2 over the frame (p, normal n)
 * fitted to the points q. Returns 0, or -1 when the fit is degenerate. */
static int hkp_quadric_curv(const double *P, const uint32_t *q, uint32_t nq, const double p[3],
                           const double n[3], double *out)
{
    if (nq < 8)
        return -1;
    double e1[3], e2[3], t[3] = {1, 0, 0};
    if (fabs(n[0]) > 0.8)
        hkp_v3_set(t, 0, 1, 0);
    hkp_v3_cross(e1, n, t);
    if (hkp_v3_normalize(e1) <= 0)
        return -1;
    hkp_v3_cross(e2, n, e1);
    double A[36] = {0}, b[6] = {0}, scale2 = 0;
    for (uint32_t i = 0; i < nq; i++)
        scale2 += hkp_v3_dist2(P + 3 * (size_t)q[i], p);
    double sc = sqrt(scale2 / nq); /* coordinates in units of the neighbourhood size */
    if (!(sc > 0))
        return -1;
    for (uint32_t i = 0; i < nq; i++) {
        double d[3];
        hkp_v3_sub(d, P + 3 * (size_t)q[i], p);
        double x = hkp_v3_dot(d, e1) / sc, y = hkp_v3_dot(d, e2) / sc, z = hkp_v3_dot(d, n) / sc;
        double m[6] = {1, x, y, x * x, x * y, y * y};
        for (int r = 0; r < 6; r++) {
            for (int c = 0; c < 6; c++)
                A[6 * r + c] += m[r] * m[c];
            b[r] += m[r] * z;
        }
    }
    for (int r = 0; r < 6; r++)
        A[7 * r] += 1e-9 * (A[7 * r] + 1);
    /* Cholesky, in place */
    for (int j = 0; j < 6; j++) {
        double dsum = A[7 * j];
        for (int k = 0; k < j; k++)
            dsum -= A[6 * j + k] * A[6 * j + k];
        if (!(dsum > 0))
            return -1;
        A[7 * j] = sqrt(dsum);
        for (int i = j + 1; i < 6; i++) {
            double v = A[6 * i + j];
            for (int k = 0; k < j; k++)
                v -= A[6 * i + k] * A[6 * j + k];
            A[6 * i + j] = v / A[7 * j];
        }
    }
    for (int i = 0; i < 6; i++) {
        for (int k = 0; k < i; k++)
            b[i] -= A[6 * i + k] * b[k];
        b[i] /= A[7 * i];
    }
    for (int i = 5; i >= 0; i--) {
        for (int k = i + 1; k < 6; k++)
            b[i] -= A[6 * k + i] * b[k];
        b[i] /= A[7 * i];
    }
    double fx = b[1], fy = b[2], fxx = 2 * b[3], fxy = b[4], fyy = 2 * b[5];
    double g = 1 + fx * fx + fy * fy;
    double h2 = ((1 + fy * fy) * fxx - 2 * fx * fy * fxy + (1 + fx * fx) * fyy) / (g * sqrt(g));
    *out = h2 / sc;
    return isfinite(*out) ? 0 : -1;
}

static int hkp_fairsys_curv_setup(hkp_fairsys *s, const uint32_t *tris, uint32_t tc, hkp_diag *diag)
{
    uint32_t nr = s->nr;
    s->hidx = malloc(((size_t)s->vc + 1) * sizeof *s->hidx);
    s->hval = malloc(((size_t)nr + 1) * sizeof *s->hval);
    if (!s->hidx || !s->hval)
        goto nomem;
    for (uint32_t v = 0; v < s->vc; v++)
        s->hidx[v] = s->ridx[v];
    uint32_t nh = nr;
    for (uint32_t f = 0; f < tc; f++) {
        const uint32_t *t = tris + 3 * (size_t)f;
        if (s->ridx[t[0]] == HK_NONE && s->ridx[t[1]] == HK_NONE && s->ridx[t[2]] == HK_NONE)
            continue;
        for (int k = 0; k < 3; k++)
            if (s->hidx[t[k]] == HK_NONE)
                s->hidx[t[k]] = nh++;
    }
    s->nh = nh;
    if (hkp_fairsys_curv_nbhd(s, tris, tc))
        goto nomem;
    s->hnrm = malloc(3 * ((size_t)nh + 1) * sizeof *s->hnrm);
    s->hlap = malloc(3 * ((size_t)nh + 1) * sizeof *s->hlap);
    s->harea = malloc(((size_t)nh + 1) * sizeof *s->harea);
    hkp_sparse *A = hkp_sparse_new(nr, (size_t)s->lp[nr] + nr);
    if (!s->hnrm || !s->hlap || !s->harea || !A) {
        hkp_sparse_free(A);
        goto nomem;
    }
    int bad = 0;
    for (uint32_t r = 0; r < nr && !bad; r++) {
        double deg = 0;
        for (uint32_t q = s->lp[r]; q < s->lp[r + 1] && !bad; q++) {
            uint32_t j = s->lj[q];
            if (j == s->rowv[r])
                continue;
            deg += 1;
            if (s->ridx[j] != HK_NONE)
                bad = hkp_sparse_add(A, r, s->ridx[j], -1.0) != 0;
        }
        /* a component with no outer ring gets H = 0 (plain biharmonic) instead of a singular
         * system */
        bad = bad || hkp_sparse_add(A, r, r, deg * (1 + 1e-9) + 1e-12) != 0;
    }
    hkp_diag sd = {"out of memory", NULL, NULL};
    s->hfac = bad ? NULL : hkp_sparse_factorize(A, &sd);
    hkp_sparse_free(A);
    if (!s->hfac) {
        hkp_errf(diag, "fairing (curvature): %s", sd.err);
        return -2;
    }
    return 0;
nomem:
    hkp_errf(diag, "fairing: out of memory");
    return -2;
}

/* Normals, Laplacians and areas on R and its outer ring, the interpolated H over R, and the
 * targets t_r (left in hlap[r] for the rows). Returns 0 or -2. */
static int hkp_fairsys_curv_targets(hkp_fairsys *s, const double *P, const uint32_t *tris,
                                   uint32_t tc)
{
    uint32_t nh = s->nh, nr = s->nr;
    memset(s->hnrm, 0, 3 * (size_t)nh * sizeof *s->hnrm);
    memset(s->hlap, 0, 3 * (size_t)nh * sizeof *s->hlap);
    memset(s->harea, 0, (size_t)nh * sizeof *s->harea);
    for (uint32_t f = 0; f < tc; f++) {
        const uint32_t *t = tris + 3 * (size_t)f;
        uint32_t h3[3] = {s->hidx[t[0]], s->hidx[t[1]], s->hidx[t[2]]};
        if (h3[0] == HK_NONE && h3[1] == HK_NONE && h3[2] == HK_NONE)
            continue;
        const double *p0 = P + 3 * (size_t)t[0], *p1 = P + 3 * (size_t)t[1],
                     *p2 = P + 3 * (size_t)t[2];
        double n[3];
        hkp_tri_cross(n, p0, p1, p2);
        double area = 0.5 * hkp_v3_len(n);
        for (int k = 0; k < 3; k++) {
            uint32_t hk = h3[k], hc = h3[(k + 1) % 3];
            const double *pa = P + 3 * (size_t)t[k], *pc = P + 3 * (size_t)t[(k + 1) % 3],
                         *po = P + 3 * (size_t)t[(k + 2) % 3];
            if (hk != HK_NONE) {
                hkp_v3_add(s->hnrm + 3 * (size_t)hk, s->hnrm + 3 * (size_t)hk, n);
                s->harea[hk] += area / 3;
            }
            double w = 0.5 * hkp_cot(po, pa, pc, 0), d[3];
            hkp_v3_sub(d, pc, pa);
            if (hk != HK_NONE)
                hkp_v3_madd(s->hlap + 3 * (size_t)hk, s->hlap + 3 * (size_t)hk, d, w);
            if (hc != HK_NONE)
                hkp_v3_madd(s->hlap + 3 * (size_t)hc, s->hlap + 3 * (size_t)hc, d, -w);
        }
    }
    for (uint32_t h = 0; h < nh; h++)
        hkp_v3_normalize(s->hnrm + 3 * (size_t)h);
    /* Dirichlet data on the outer ring, fixed vertices only, so measured once: the quadric's
     * value, else (too few known neighbours) the one-ring Lx . n / area */
    for (uint32_t v = 0; !s->have_hout && v < s->vc; v++) {
        uint32_t h = s->hidx[v];
        if (h == HK_NONE || h < nr)
            continue;
        uint32_t o = h - nr;
        const double *nv = s->hnrm + 3 * (size_t)h;
        double val;
        if (hkp_quadric_curv(P, s->nbv + (size_t)o * HK_CURV_NB_MAX, s->nbp[o + 1], P + 3 * (size_t)v,
                            nv, &val))
            val = s->harea[h] > 0 ? hkp_v3_dot(s->hlap + 3 * (size_t)h, nv) / s->harea[h] : 0;
        s->hout[o] = val;
    }
    s->have_hout = 1;
    for (uint32_t r = 0; r < nr; r++) {
        double b = 0;
        for (uint32_t q = s->lp[r]; q < s->lp[r + 1]; q++) {
            uint32_t h = s->hidx[s->lj[q]];
            if (h >= nr)
                b += s->hout[h - nr];
        }
        s->hval[r] = b;
    }
    if (hkp_sparse_solve(s->hfac, s->hval, s->hval, 1))
        return -2;
    for (uint32_t r = 0; r < nr; r++) {
        double hv = isfinite(s->hval[r]) ? s->hval[r] : 0;
        hkp_v3_scale(s->hlap + 3 * (size_t)r, s->hnrm + 3 * (size_t)r, s->harea[r] * hv);
    }
    return 0;
}

/* Values from the current positions, factorisation (analysis on the first call) and solve;
 * the free vertices move. Returns 0, -1 not positive definite, -2. */
/* Adds c * x_j to row i of the system: into the matrix (upper triangle, accumulated in work)
 * when vertex j is unknown, else, with j fixed at P[j], onto the right-hand side. */
static inline void hkp_fairsys_add(hkp_fairsys *s, uint32_t i, uint32_t j, double c, const double *P)
{
    uint32_t cj = s->col[j], nu = s->nu;
    if (cj != HK_NONE) {
        if (cj >= i)
            s->work[cj] += c;
    } else {
        for (int d = 0; d < 3; d++)
            s->b[(size_t)d * nu + i] -= c * P[3 * (size_t)j + d];
    }
}

static int hkp_fairsys_solve(hkp_fairsys *s, double *P, const uint32_t *tris, uint32_t tc,
                            hkp_fair_mode mode, hkp_weight_mode wmode, hkp_area_mode amode,
                            int clamp, int curv, hkp_diag *diag)
{
    uint32_t nu = s->nu, nr = s->nr;
    if (curv && hkp_fairsys_curv_targets(s, P, tris, tc)) {
        hkp_errf(diag, "fairing: out of memory");
        return -2;
    }
    memset(s->lw, 0, (size_t)s->lp[nr] * sizeof *s->lw);
    memset(s->mass, 0, (size_t)nr * sizeof *s->mass);
    for (uint32_t f = 0; f < tc; f++) {
        const uint32_t *t = tris + 3 * (size_t)f;
        uint32_t r3[3] = {s->ridx[t[0]], s->ridx[t[1]], s->ridx[t[2]]};
        if (r3[0] == HK_NONE && r3[1] == HK_NONE && r3[2] == HK_NONE)
            continue;
        double area = hkp_tri_area(P + 3 * (size_t)t[0], P + 3 * (size_t)t[1], P + 3 * (size_t)t[2]);
        double share[3] = {area / 3, area / 3, area / 3};
        if (amode == HK_AREAS_MIXED)
            hkp_mixed_shares(P, t, area, share);
        for (int k = 0; k < 3; k++) {
            uint32_t a = t[k], c = t[(k + 1) % 3], o = t[(k + 2) % 3];
            uint32_t ra = r3[k], rc = r3[(k + 1) % 3];
            if (ra != HK_NONE)
                s->mass[ra] += share[k];
            if ((ra == HK_NONE && rc == HK_NONE) || a == c)
                continue; /* a zero-length edge adds +w and -w to the same entry */
            double w = wmode == HK_WEIGHTS_COTANGENT
                           ? 0.5 * hkp_cot(P + 3 * (size_t)o, P + 3 * (size_t)a,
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
    double *Ax = hkp_sparse_pattern_values(s->pat);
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
                hkp_fairsys_add(s, i, j, -lij, P);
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
                    for (uint32_t y = s->lp[rl]; y < s->lp[rl + 1]; y++)
                        hkp_fairsys_add(s, i, s->lj[y], sl * s->lw[y], P);
                }
                continue;
            }
            for (uint32_t x = s->lp[rj]; x < s->lp[rj + 1]; x++)
                hkp_fairsys_add(s, i, s->lj[x], sc * s->lw[x], P);
        }
        for (uint32_t q = s->ap[i]; q < s->ap[i + 1]; q++) {
            Ax[q] = s->work[s->ai[q]];
            s->work[s->ai[q]] = 0;
        }
        /* + sum_r L_ri t_r / m_r: the targets' share of the gradient */
        for (uint32_t q = s->lp[r]; curv && q < s->lp[r + 1]; q++) {
            uint32_t rj = s->ridx[s->lj[q]];
            for (int d = 0; d < 3; d++)
                s->b[(size_t)d * nu + i] += s->lw[q] * s->hlap[3 * (size_t)rj + d] / s->mass[rj];
        }
    }
    hkp_diag sd = {{0}, NULL, NULL};
    int rc = hkp_sparse_pattern_factorize(s->pat, &sd);
    if (rc) {
        hkp_errf(diag, "fairing: %s", sd.err);
        return rc;
    }
    if (hkp_sparse_pattern_solve(s->pat, s->b, s->b, 3)) {
        hkp_errf(diag, "fairing: out of memory solving a %u x %u system", nu, nu);
        return -2;
    }
    const double *x = s->b;
    for (uint32_t v = 0; v < s->vc; v++) {
        uint32_t i = s->col[v];
        if (i == HK_NONE)
            continue;
        double p[3] = {x[i], x[(size_t)nu + i], x[2 * (size_t)nu + i]};
        if (isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]))
            hkp_v3_copy(P + 3 * (size_t)v, p);
    }
    return 0;
}

hk_status hkp_fair_vertices_ex(double *P, uint32_t vc, const uint32_t *tris, uint32_t tc,
                        const uint8_t *freev, const hkp_fair_params *fp, uint32_t *solves,
                        hkp_diag *diag)
{
    hkp_fair_mode mode = fp->mode;
    hkp_weight_mode wmode = fp->weights;
    uint32_t iterations = fp->iterations;
    double tolerance = fp->tolerance;
    int curv = fp->curvature && mode == HK_FAIR_BIHARMONIC && wmode == HK_WEIGHTS_COTANGENT;
    if (solves)
        *solves = 0;
    if (mode == HK_FAIR_NONE)
        return HK_OK;
    hkp_fairsys s;
    int rc = hkp_fairsys_build(&s, vc, tris, tc, freev, mode, diag);
    if (rc == 0 && s.nu && curv)
        rc = hkp_fairsys_curv_setup(&s, tris, tc, diag);
    double *prev = NULL;
    if (rc == 0 && s.nu && iterations > 1 && tolerance > 0) {
        prev = malloc(3 * (size_t)s.nu * sizeof *prev);
        if (!prev) {
            rc = -2;
            hkp_errf(diag, "fairing: out of memory");
        }
    }
    for (uint32_t it = 0; rc == 0 && s.nu && it < (iterations ? iterations : 1); it++) {
        if (prev)
            for (uint32_t v = 0; v < vc; v++)
                if (s.col[v] != HK_NONE)
                    hkp_v3_copy(prev + 3 * (size_t)s.col[v], P + 3 * (size_t)v);
        /* signed cotangents where they are allowed to be (biharmonic: always PSD; triharmonic:
         * usually, and it fits 9 of 12 benchmark holes better than clamped), else clamped */
        int clamp = mode == HK_FAIR_HARMONIC;
        /* the first solve is plain biharmonic: the flat triangulation's normals would steer
         * the targets the wrong way */
        int cv = curv && it > 0;
        rc = hkp_fairsys_solve(&s, P, tris, tc, mode, wmode, fp->areas, clamp, cv, diag);
        if (rc == -1 && !clamp) /* singular (degenerate patch): clamped weights are definite */
            rc = hkp_fairsys_solve(&s, P, tris, tc, mode, wmode, fp->areas, 1, cv, diag);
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
                dmax = fmax(dmax, hkp_v3_dist(prev + 3 * (size_t)s.col[v], P + 3 * (size_t)v));
        if (dmax < tolerance)
            break;
    }
    free(prev);
    hkp_fairsys_free(&s);
    return hkp_status_of(rc, HK_ERR_FAILED);
}

hk_status hkp_fair_vertices_refit(double *P, uint32_t vc, const uint32_t *tris, uint32_t tc,
                           const uint8_t *freev, hkp_fair_mode mode, hkp_weight_mode wmode,
                           uint32_t iterations, double tolerance, uint32_t *solves, hkp_diag *diag)
{
    hkp_fair_params fp = {mode, wmode, iterations, tolerance, 0, HK_AREAS_BARYCENTRIC};
    return hkp_status_of(hkp_fair_vertices_ex(P, vc, tris, tc, freev, &fp, solves, diag), HK_ERR_FAILED);
}

hk_status hkp_fair_vertices(double *P, uint32_t vc, const uint32_t *tris, uint32_t tc,
                     const uint8_t *freev, hkp_fair_mode mode, hkp_weight_mode wmode, hkp_diag *diag)
{
    return hkp_status_of(hkp_fair_vertices_refit(P, vc, tris, tc, freev, mode, wmode, 1, 0, NULL, diag), HK_ERR_FAILED);
}
