/* Sparse SPD solver: SuiteSparse CHOLMOD supernodal Cholesky. */
#include "hk_sparse.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <suitesparse/cholmod.h>

struct hkp_sparse {
    uint32_t n;
    size_t count, cap;
    uint32_t *row, *col; /* row <= col: the upper triangle */
    double *val;
};

hkp_sparse *hkp_sparse_new(uint32_t n, size_t nnz_hint)
{
    hkp_sparse *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->n = n;
    s->cap = nnz_hint > 16 ? nnz_hint : 16;
    s->row = malloc(s->cap * sizeof *s->row);
    s->col = malloc(s->cap * sizeof *s->col);
    s->val = malloc(s->cap * sizeof *s->val);
    if (!s->row || !s->col || !s->val) {
        hkp_sparse_free(s);
        return NULL;
    }
    return s;
}

void hkp_sparse_free(hkp_sparse *s)
{
    if (!s)
        return;
    free(s->row);
    free(s->col);
    free(s->val);
    free(s);
}

uint32_t hkp_sparse_size(const hkp_sparse *s) { return s->n; }

int hkp_sparse_add(hkp_sparse *s, uint32_t i, uint32_t j, double v)
{
    if (i >= s->n || j >= s->n)
        return -1;
    if (i > j)
        return 0;
    if (s->count == s->cap) {
        size_t nc = s->cap * 2;
        uint32_t *r = realloc(s->row, nc * sizeof *r);
        if (!r)
            return -2;
        s->row = r;
        uint32_t *c = realloc(s->col, nc * sizeof *c);
        if (!c)
            return -2;
        s->col = c;
        double *x = realloc(s->val, nc * sizeof *x);
        if (!x)
            return -2;
        s->val = x;
        s->cap = nc;
    }
    s->row[s->count] = i;
    s->col[s->count] = j;
    s->val[s->count] = v;
    s->count++;
    return 0;
}


struct hkp_sparse_factor {
    uint32_t n;
    cholmod_common c; /* must not move after cholmod_start: the factor is heap-allocated */
    cholmod_factor *L;
};


hkp_sparse_factor *hkp_sparse_factorize(const hkp_sparse *s, hkp_diag *diag)
{
    return hkp_sparse_factorize_ex(s, 0, diag);
}

hkp_sparse_factor *hkp_sparse_factorize_ex(const hkp_sparse *s, unsigned flags, hkp_diag *diag)
{
    hkp_sparse_factor *f = calloc(1, sizeof *f);
    if (!f) {
        hkp_errf(diag, "out of memory");
        return NULL;
    }
    f->n = s->n;
    cholmod_start(&f->c);
    f->c.print = 0; /* we report failures ourselves */
    f->c.supernodal = (flags & HK_SPARSE_SIMPLICIAL) ? CHOLMOD_SIMPLICIAL : CHOLMOD_SUPERNODAL;
    size_t nnz = s->count ? s->count : 1;
    cholmod_triplet *T = cholmod_allocate_triplet(s->n, s->n, nnz, 1, CHOLMOD_REAL, &f->c);
    if (!T) {
        hkp_errf(diag, "out of memory for %zu matrix entries", s->count);
        hkp_sparse_factor_free(f);
        return NULL;
    }
    int *ti = T->i, *tj = T->j;
    double *tx = T->x;
    for (size_t k = 0; k < s->count; k++) {
        ti[k] = (int)s->row[k];
        tj[k] = (int)s->col[k];
        tx[k] = s->val[k];
    }
    T->nnz = s->count;
    cholmod_sparse *A = cholmod_triplet_to_sparse(T, s->count, &f->c);
    cholmod_free_triplet(&T, &f->c);
    if (!A) {
        hkp_errf(diag, "out of memory converting %zu matrix entries", s->count);
        hkp_sparse_factor_free(f);
        return NULL;
    }
    f->L = cholmod_analyze(A, &f->c);
    int ok = f->L && cholmod_factorize(A, f->L, &f->c);
    cholmod_free_sparse(&A, &f->c);
    if (!ok || f->c.status == CHOLMOD_NOT_POSDEF || (f->L && f->L->minor < f->L->n)) {
        if (f->c.status == CHOLMOD_OUT_OF_MEMORY || !f->L)
            hkp_errf(diag, "out of memory factorising a %u x %u matrix", s->n, s->n);
        else
            hkp_errf(diag, "matrix (%u x %u) is not positive definite (column %zu)", s->n,
                     s->n, (size_t)f->L->minor);
        hkp_sparse_factor_free(f);
        return NULL;
    }
    return f;
}

void hkp_sparse_factor_free(hkp_sparse_factor *f)
{
    if (!f)
        return;
    if (f->L)
        cholmod_free_factor(&f->L, &f->c);
    cholmod_finish(&f->c);
    free(f);
}

int hkp_sparse_solve(hkp_sparse_factor *f, const double *b, double *x, uint32_t nrhs)
{
    if (f->n == 0 || nrhs == 0)
        return 0;
    cholmod_dense *B = cholmod_allocate_dense(f->n, nrhs, f->n, CHOLMOD_REAL, &f->c);
    if (!B)
        return -2;
    memcpy(B->x, b, (size_t)f->n * nrhs * sizeof(double));
    cholmod_dense *X = cholmod_solve(CHOLMOD_A, f->L, B, &f->c);
    cholmod_free_dense(&B, &f->c);
    if (!X)
        return -2;
    memcpy(x, X->x, (size_t)f->n * nrhs * sizeof(double));
    cholmod_free_dense(&X, &f->c);
    return 0;
}

struct hkp_sparse_pattern {
    uint32_t n;
    int factored;     /* the last factorisation succeeded: L may be used for solves */
    cholmod_common c; /* must not move after cholmod_start: the pattern is heap-allocated */
    cholmod_sparse *A; /* lower triangle (stype -1), sorted, packed; x is the caller's values */
    cholmod_factor *L; /* NULL until the first analysis */
};

hkp_sparse_pattern *hkp_sparse_pattern_new(uint32_t n, const uint32_t *col_ptr,
                                         const uint32_t *row_idx, hkp_diag *diag)
{
    /* CHOLMOD's int interface: n and every offset must fit an int */
    if (n > (uint32_t)INT_MAX) {
        hkp_errf(diag, "sparse pattern: %u columns, at most %d supported", n, INT_MAX);
        return NULL;
    }
    if (col_ptr[0] != 0) {
        hkp_errf(diag, "sparse pattern: col_ptr[0] is %u, expected 0", col_ptr[0]);
        return NULL;
    }
    for (uint32_t j = 0; j < n; j++) {
        if (col_ptr[j + 1] < col_ptr[j] || col_ptr[j + 1] > (uint32_t)INT_MAX) {
            hkp_errf(diag, "sparse pattern: column %u: col_ptr %u -> %u, expected non-decreasing and "
                     "at most %d",
                     j, col_ptr[j], col_ptr[j + 1], INT_MAX);
            return NULL;
        }
        for (uint32_t q = col_ptr[j]; q < col_ptr[j + 1]; q++) {
            uint32_t r = row_idx[q];
            if (r < j || r >= n || (q > col_ptr[j] && r <= row_idx[q - 1])) {
                hkp_errf(diag, "sparse pattern: column %u entry %u: row %u, expected rows in [%u, %u) "
                         "strictly increasing (lower triangle)",
                         j, q - col_ptr[j], r, j, n);
                return NULL;
            }
        }
    }
    hkp_sparse_pattern *p = calloc(1, sizeof *p);
    if (!p) {
        hkp_errf(diag, "out of memory");
        return NULL;
    }
    p->n = n;
    cholmod_start(&p->c);
    p->c.print = 0; /* we report failures ourselves */
    p->c.supernodal = CHOLMOD_SUPERNODAL;
    size_t nnz = col_ptr[n];
    p->A = cholmod_allocate_sparse(n, n, nnz ? nnz : 1, 1, 1, -1, CHOLMOD_REAL, &p->c);
    if (!p->A) {
        hkp_errf(diag, "out of memory for a %u x %u matrix with %zu entries", n, n, nnz);
        hkp_sparse_pattern_free(p);
        return NULL;
    }
    int *Ap = p->A->p, *Ai = p->A->i;
    for (uint32_t j = 0; j <= n; j++)
        Ap[j] = (int)col_ptr[j];
    for (size_t k = 0; k < nnz; k++)
        Ai[k] = (int)row_idx[k];
    memset(p->A->x, 0, (nnz ? nnz : 1) * sizeof(double));
    return p;
}

void hkp_sparse_pattern_free(hkp_sparse_pattern *p)
{
    if (!p)
        return;
    if (p->L)
        cholmod_free_factor(&p->L, &p->c);
    if (p->A)
        cholmod_free_sparse(&p->A, &p->c);
    cholmod_finish(&p->c);
    free(p);
}

uint32_t hkp_sparse_pattern_size(const hkp_sparse_pattern *p) { return p->n; }

double *hkp_sparse_pattern_values(hkp_sparse_pattern *p) { return p->A->x; }

int hkp_sparse_pattern_factorize(hkp_sparse_pattern *p, hkp_diag *diag)
{
    p->factored = 0;
    if (p->n == 0) {
        p->factored = 1;
        return 0;
    }
    if (!p->L) {
        p->L = cholmod_analyze(p->A, &p->c);
        if (!p->L) {
            hkp_errf(diag, "out of memory analysing a %u x %u matrix", p->n, p->n);
            return -2;
        }
    }
    int ok = cholmod_factorize(p->A, p->L, &p->c);
    if (!ok && p->c.status == CHOLMOD_OUT_OF_MEMORY) {
        hkp_errf(diag, "out of memory factorising a %u x %u matrix", p->n, p->n);
        return -2;
    }
    if (!ok || p->c.status == CHOLMOD_NOT_POSDEF || p->L->minor < p->L->n) {
        hkp_errf(diag, "matrix (%u x %u) is not positive definite (column %zu)", p->n,
                 p->n, (size_t)p->L->minor);
        return -1;
    }
    p->factored = 1;
    return 0;
}

int hkp_sparse_pattern_solve(hkp_sparse_pattern *p, const double *b, double *x, uint32_t nrhs)
{
    if (!p->factored)
        return -1;
    if (p->n == 0 || nrhs == 0)
        return 0;
    cholmod_dense *B = cholmod_allocate_dense(p->n, nrhs, p->n, CHOLMOD_REAL, &p->c);
    if (!B)
        return -2;
    memcpy(B->x, b, (size_t)p->n * nrhs * sizeof(double));
    cholmod_dense *X = cholmod_solve(CHOLMOD_A, p->L, B, &p->c);
    cholmod_free_dense(&B, &p->c);
    if (!X)
        return -2;
    memcpy(x, X->x, (size_t)p->n * nrhs * sizeof(double));
    cholmod_free_dense(&X, &p->c);
    return 0;
}
