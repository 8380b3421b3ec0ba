/* Sparse SPD solver: SuiteSparse CHOLMOD supernodal Cholesky. */
#include "hk_sparse.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <suitesparse/cholmod.h>

struct hk_sparse {
    uint32_t n;
    size_t count, cap;
    uint32_t *row, *col; /* row <= col: the upper triangle */
    double *val;
};

hk_sparse *hk_sparse_new(uint32_t n, size_t nnz_hint)
{
    hk_sparse *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->n = n;
    s->cap = nnz_hint > 16 ? nnz_hint : 16;
    s->row = malloc(s->cap * sizeof *s->row);
    s->col = malloc(s->cap * sizeof *s->col);
    s->val = malloc(s->cap * sizeof *s->val);
    if (!s->row || !s->col || !s->val) {
        hk_sparse_free(s);
        return NULL;
    }
    return s;
}

void hk_sparse_free(hk_sparse *s)
{
    if (!s)
        return;
    free(s->row);
    free(s->col);
    free(s->val);
    free(s);
}

uint32_t hk_sparse_size(const hk_sparse *s) { return s->n; }

int hk_sparse_add(hk_sparse *s, uint32_t i, uint32_t j, double v)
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


struct hk_sparse_factor {
    uint32_t n;
    cholmod_common c; /* must not move after cholmod_start: the factor is heap-allocated */
    cholmod_factor *L;
};


hk_sparse_factor *hk_sparse_factorize(const hk_sparse *s, char *err, size_t errlen)
{
    hk_sparse_factor *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    f->n = s->n;
    cholmod_start(&f->c);
    f->c.print = 0; /* we report failures ourselves */
    f->c.supernodal = CHOLMOD_SUPERNODAL;
    size_t nnz = s->count ? s->count : 1;
    cholmod_triplet *T = cholmod_allocate_triplet(s->n, s->n, nnz, 1, CHOLMOD_REAL, &f->c);
    if (!T) {
        snprintf(err, errlen, "out of memory for %zu matrix entries", s->count);
        hk_sparse_factor_free(f);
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
        snprintf(err, errlen, "out of memory converting %zu matrix entries", s->count);
        hk_sparse_factor_free(f);
        return NULL;
    }
    f->L = cholmod_analyze(A, &f->c);
    int ok = f->L && cholmod_factorize(A, f->L, &f->c);
    cholmod_free_sparse(&A, &f->c);
    if (!ok || f->c.status == CHOLMOD_NOT_POSDEF || (f->L && f->L->minor < f->L->n)) {
        if (f->c.status == CHOLMOD_OUT_OF_MEMORY || !f->L)
            snprintf(err, errlen, "out of memory factorising a %u x %u matrix", s->n, s->n);
        else
            snprintf(err, errlen, "matrix (%u x %u) is not positive definite (column %zu)", s->n,
                     s->n, (size_t)f->L->minor);
        hk_sparse_factor_free(f);
        return NULL;
    }
    return f;
}

void hk_sparse_factor_free(hk_sparse_factor *f)
{
    if (!f)
        return;
    if (f->L)
        cholmod_free_factor(&f->L, &f->c);
    cholmod_finish(&f->c);
    free(f);
}

int hk_sparse_solve(hk_sparse_factor *f, const double *b, double *x, uint32_t nrhs)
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
