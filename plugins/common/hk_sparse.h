/* Sparse symmetric positive-definite systems: triplet assembly, then a Cholesky factorisation
 * (SuiteSparse CHOLMOD, supernodal, when hk_common was built with it; otherwise a Jacobi
 * preconditioned conjugate-gradient fallback with the same interface), then solves for any
 * number of right-hand sides (e.g. x, y, z or r, g, b at once).
 *
 * Usage: b = hk_sparse_new(n, hint); hk_sparse_add(b, i, j, v)...; f = hk_sparse_factor(b, ...);
 * hk_sparse_solve(f, rhs, x, 3); hk_sparse_factor_free(f); hk_sparse_free(b).
 * No global state: every factor owns its own CHOLMOD workspace. */
#ifndef HK_SPARSE_H
#define HK_SPARSE_H

#include <stddef.h>
#include <stdint.h>

typedef struct hk_sparse hk_sparse;               /* triplet builder */
typedef struct hk_sparse_factor hk_sparse_factor; /* factorised matrix */

/* An n x n builder with room for about nnz_hint entries (it grows). NULL on no memory. */
hk_sparse *hk_sparse_new(uint32_t n, size_t nnz_hint);
void hk_sparse_free(hk_sparse *s);
/* A[i][j] += v. Give the FULL symmetric matrix (both (i,j) and (j,i)); entries below the
 * diagonal are ignored, so assembling both halves naturally is right. Repeated entries sum.
 * Returns 0, -1 when i or j >= n, -2 on no memory. */
int hk_sparse_add(hk_sparse *s, uint32_t i, uint32_t j, double v);
uint32_t hk_sparse_size(const hk_sparse *s);

/* Factorises A (symmetric positive definite). NULL with a message in err when A is not
 * positive definite or on no memory. The builder may be freed afterwards. */
hk_sparse_factor *hk_sparse_factorize(const hk_sparse *s, char *err, size_t errlen);
void hk_sparse_factor_free(hk_sparse_factor *f);
/* Solves A x = b for nrhs right-hand sides; b and x are column-major n x nrhs (x may alias b).
 * Returns 0, or -2 on no memory. */
int hk_sparse_solve(hk_sparse_factor *f, const double *b, double *x, uint32_t nrhs);

#endif
