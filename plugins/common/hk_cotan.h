/* Cotangent weights of a triangle mesh: for edge e with opposite angles alpha, beta (one for a
 * boundary edge, more for a non-manifold one), c_e = (cot alpha + cot beta) / 2. The cotangent
 * Laplacian is L_ik = -c_ik, L_ii = sum_k c_ik, so u^T L u = sum_e c_e (u_a - u_b)^2, the
 * Dirichlet energy 2 * (1/2) int |grad u|^2 of the piecewise-linear u (exact per triangle). */
#ifndef HK_COTAN_H
#define HK_COTAN_H

#include "hk_mesh_topo.h"

/* w: t->edge_count values. Degenerate corners (hkp_tri_cot: |cross| <= 1e-300) add nothing. */
void hkp_cotan_edge_weights(const hkp_mesh_topo *t, const double *positions, double *w);

/* u^T L u = sum_e c_e (u[a] - u[b])^2 over the edges of t, for one value per vertex. */
double hkp_cotan_quadratic(const hkp_mesh_topo *t, const double *c, const double *u);

#endif
