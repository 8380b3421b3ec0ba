/* Sparse symmetric positive-definite systems, solved by a supernodal Cholesky factorisation
 * (SuiteSparse CHOLMOD; the only place in the plugins that calls it), for any number of
 * right-hand sides (e.g. x, y, z or r, g, b at once). Two front ends:
 *
 * One-off systems, assembled from triplets:
 *   b = hkp_sparse_new(n, hint); hkp_sparse_add(b, i, j, v)...; f = hkp_sparse_factorize(b, ...);
 *   hkp_sparse_solve(f, rhs, x, 3); hkp_sparse_factor_free(f); hkp_sparse_free(b).
 *
 * Systems re-solved with new values on a fixed sparsity pattern (iterative refits): the pattern
 * is given once in compressed columns and the symbolic analysis (fill-reducing ordering,
 * supernodes) is done once; each refit only fills the values and refactorises numerically:
 *   p = hkp_sparse_pattern_new(n, col_ptr, row_idx, ...);
 *   loop { fill hkp_sparse_pattern_values(p); hkp_sparse_pattern_factorize(p, ...);
 *          hkp_sparse_pattern_solve(p, rhs, x, 3); }
 *   hkp_sparse_pattern_free(p).
 *
 * No global state: every factor and pattern owns its own CHOLMOD workspace. */
#ifndef HK_SPARSE_H
#define HK_SPARSE_H

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

typedef struct hkp_sparse hkp_sparse;               /* triplet builder */
typedef struct hkp_sparse_factor hkp_sparse_factor; /* factorised matrix */

/* An n x n builder with room for about nnz_hint entries (it grows). NULL on no memory. */
hkp_sparse *hkp_sparse_new(uint32_t n, size_t nnz_hint);
void hkp_sparse_free(hkp_sparse *s);
/* A[i][j] += v. Give the FULL symmetric matrix (both (i,j) and (j,i)); entries below the
 * diagonal are ignored, so assembling both halves naturally is right. Repeated entries sum.
 * Returns 0, -1 when i or j >= n, -2 on no memory. */
int hkp_sparse_add(hkp_sparse *s, uint32_t i, uint32_t j, double v);
uint32_t hkp_sparse_size(const hkp_sparse *s);

/* Factorises A (symmetric positive definite). NULL with a message in err when A is not
 * positive definite or on no memory. The builder may be freed afterwards. */
hkp_sparse_factor *hkp_sparse_factorize(const hkp_sparse *s, hkp_diag *diag);
/* The same with options: HK_SPARSE_SIMPLICIAL factorises column by column (LDL') instead of by
 * supernodes; with the reference BLAS that is faster for surface meshes (measured on the bone
 * heat system: factorisation and solves about twice as fast at 30k vertices). */
enum { HK_SPARSE_SIMPLICIAL = 1u << 0 };
hkp_sparse_factor *hkp_sparse_factorize_ex(const hkp_sparse *s, unsigned flags, hkp_diag *diag);
void hkp_sparse_factor_free(hkp_sparse_factor *f);
/* Solves A x = b for nrhs right-hand sides; b and x are column-major n x nrhs (x may alias b).
 * Returns 0, or -2 on no memory. */
int hkp_sparse_solve(hkp_sparse_factor *f, const double *b, double *x, uint32_t nrhs);

typedef struct hkp_sparse_pattern hkp_sparse_pattern; /* fixed pattern, reusable factorisation */

/* An n x n symmetric matrix given by its LOWER triangle (diagonal included) in compressed
 * columns: column j holds the rows row_idx[col_ptr[j] .. col_ptr[j + 1] - 1], each >= j and
 * < n, strictly increasing; col_ptr has n + 1 entries starting at 0. The arrays are copied.
 * NULL with a message in err (naming the offending column) when the pattern is malformed or
 * too large (more than INT_MAX entries), or on no memory. */
hkp_sparse_pattern *hkp_sparse_pattern_new(uint32_t n, const uint32_t *col_ptr,
                                         const uint32_t *row_idx, hkp_diag *diag);
void hkp_sparse_pattern_free(hkp_sparse_pattern *p);
uint32_t hkp_sparse_pattern_size(const hkp_sparse_pattern *p);
/* The col_ptr[n] values, parallel to row_idx, that the caller fills before each factorisation
 * (zero at creation; they are kept between factorisations). */
double *hkp_sparse_pattern_values(hkp_sparse_pattern *p);
/* Factorises the matrix with the current values: the symbolic analysis on the first call, only
 * the numeric factorisation afterwards. Returns 0; -1 with a message in err when the matrix is
 * not positive definite (the pattern stays usable: fill new values and call again); -2 on no
 * memory. */
int hkp_sparse_pattern_factorize(hkp_sparse_pattern *p, hkp_diag *diag);
/* Solves A x = b with the last successful factorisation, as hkp_sparse_solve (column-major
 * n x nrhs, x may alias b). Returns 0, -1 when the last factorisation failed or there was
 * none, -2 on no memory. */
int hkp_sparse_pattern_solve(hkp_sparse_pattern *p, const double *b, double *x, uint32_t nrhs);

#endif
