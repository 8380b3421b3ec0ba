/* Bone heat (Baran & Popovic, "Automatic rigging and animation of 3D characters", 2007):
 * each joint's weights solve (-L + H) w_j = H p_j on the surface, L the cotangent Laplacian
 * with Meyer's mixed Voronoi areas, H_v = c k / d_v^2 for the k bones tied nearest among those
 * vertex v sees (c = heat_weight), p_j(v) the share of those bones that joint j moves.
 * Multiplied by the areas M the system is symmetric, (C + M H) w_j = M H p_j with C the
 * cotangent stiffness matrix, so one CHOLMOD factorisation serves every joint. C is
 * dimensionless and M H too, so the weights do not depend on the units.
 *
 * A vertex that sees no bone within search_ratio of its nearest one (between the toes, inside
 * the mouth, a loose island, a closed inner surface) takes its heat from the nearest bone
 * through space instead, and is counted. Every
 * vertex then has H > 0, and the edge weights are kept positive (see below), so the system is
 * positive definite on open meshes and any number of components. */
#include "hk_wbind.h"

#include "hk_diag.h"
#include "hk_geom.h"
#include "hk_mesh_topo.h"
#include "hk_sparse.h"
#include "hk_spatial.h"
#include "hk_wstats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define HK_HEAT_MAX_BONES 64
#define HK_HEAT_PI 3.14159265358979323846

/* M_v H_v for k bones at distance d (floored, so a vertex on a bone stays finite) */
static double hkp_heat_mh(const hkp_heat_opts *o, double mass, double mass_floor, double d,
                         double dmin, uint32_t k)
{
    double dd = d > dmin ? d : dmin;
    double m = mass > mass_floor ? mass : mass_floor;
    return o->heat_weight * m * (double)k / (dd * dd);
}

int hkp_heat_weights(const double *P, uint32_t V, const uint32_t *T, uint32_t TC,
                    const hkp_bones *bones, const hkp_heat_opts *o, double *W, hkp_heat_stats *st,
                    hkp_diag *diag)
{
    memset(st, 0, sizeof *st);
    double t0 = hkp_wstats_now();
    const uint32_t J = bones->joint_count, B = bones->count;
    double lo[3], hi[3];
    if (hkp_wbind_check_mesh(P, V, T, TC, lo, hi, diag))
        return -1;
    if (B == 0 || B > HK_HEAT_MAX_BONES) {
        hkp_errf(diag, "%u bones: between 1 and %d are supported", B, HK_HEAT_MAX_BONES);
        return -1;
    }
    if (!(o->heat_weight > 0) || !isfinite(o->heat_weight)) {
        hkp_errf(diag, "heat_weight %g: expected a positive number", o->heat_weight);
        return -1;
    }
    if (!(o->search_ratio >= 1)) {
        hkp_errf(diag, "search_ratio %g: expected at least 1", o->search_ratio);
        return -1;
    }
    double extent = hkp_v3_dist(lo, hi);
    const double dmin = 1e-6 * extent; /* a vertex on a bone: heat stays finite */

    hkp_mesh_topo t;
    uint32_t bad = 0;
    int rc = hkp_topo_build(&t, V, T, TC, &bad);
    if (rc == -1) {
        hkp_errf(diag, "triangle %u has a vertex index >= %u", bad, V);
        return -1;
    }
    if (rc)
        return -2;
    hkp_tri_index *bvh = hkp_tri_index_build(P, V, T, TC);
    double *nrm = calloc(3 * (size_t)V, sizeof *nrm);
    double *mass = calloc(V, sizeof *mass);
    double *ecot = calloc((size_t)t.edge_count + 1, sizeof *ecot);
    double *mh = malloc((size_t)V * sizeof *mh);   /* M_v H_v */
    double *rhs = calloc((size_t)V * J, sizeof *rhs); /* column j: M H p_j */
    uint8_t *has_bone = calloc(J, 1);
    uint8_t *seen = calloc(V, 1);
    hkp_sparse *A = NULL;
    hkp_sparse_factor *F = NULL;
    rc = -2;
    if (!bvh || !nrm || !mass || !ecot || !mh || !rhs || !has_bone || !seen)
        goto done;
    for (uint32_t b = 0; b < B; b++)
        has_bone[bones->items[b].joint] = 1;

    /* normals (area weighted), mixed areas, cotangent edge weights */
    double area_sum = 0;
    for (uint32_t f = 0; f < TC; f++) {
        const uint32_t *c = T + 3 * (size_t)f;
        const double *p0 = P + 3 * (size_t)c[0], *p1 = P + 3 * (size_t)c[1],
                     *p2 = P + 3 * (size_t)c[2];
        double cr[3];
        hkp_tri_cross(cr, p0, p1, p2);
        double area = 0.5 * hkp_v3_len(cr);
        area_sum += area;
        double sh[3] = {0, 0, 0};
        hkp_tri_mixed_areas(p0, p1, p2, area, sh);
        const double *pk[3] = {p0, p1, p2};
        for (int k = 0; k < 3; k++) {
            hkp_v3_add(nrm + 3 * (size_t)c[k], nrm + 3 * (size_t)c[k], cr);
            mass[c[k]] += sh[k];
            if (c[k] == c[(k + 1) % 3])
                continue;
            /* edge k runs corner k -> k+1, opposite corner k+2; slivers capped as in hk_fair */
            double ct = hkp_tri_cot(pk[(k + 2) % 3], pk[k], pk[(k + 1) % 3]);
            ct = ct < -1e3 ? -1e3 : ct > 1e3 ? 1e3 : ct;
            ecot[t.tri_edge[3 * (size_t)f + (size_t)k]] += 0.5 * ct;
        }
    }
    const double mass_floor = 1e-12 * area_sum / V;

    /* heat: the nearest visible bones of every vertex */
    double tv = hkp_wstats_now();
    const double cos_cone = cos(o->cone_deg * HK_HEAT_PI / 180.0);
    for (uint32_t v = 0; v < V; v++) {
        if ((v & 4095) == 0 && hkp_cancel_now(o->cancel)) {
            rc = HK_CORE_CANCELLED;
            goto done;
        }
        const double *p = P + 3 * (size_t)v;
        double nv[3];
        hkp_v3_copy(nv, nrm + 3 * (size_t)v);
        int has_normal = hkp_v3_normalize(nv) > 0;
        double d[HK_HEAT_MAX_BONES], q[HK_HEAT_MAX_BONES][3];
        uint32_t ord[HK_HEAT_MAX_BONES];
        for (uint32_t b = 0; b < B; b++) {
            d[b] = hkp_bone_closest(&bones->items[b], p, q[b]);
            uint32_t i = b;
            while (i > 0 && d[ord[i - 1]] > d[b]) { /* stable: ties keep bone order */
                ord[i] = ord[i - 1];
                i--;
            }
            ord[i] = b;
        }
        const uint32_t *skip = t.vt_tri + t.vt_offset[v];
        uint32_t nskip = t.vt_offset[v + 1] - t.vt_offset[v];
        uint32_t vis[HK_HEAT_MAX_BONES], k = 0;
        double dbest = 0;
        for (uint32_t i = 0; i < B; i++) {
            uint32_t b = ord[i];
            if (k > 0 && d[b] > dbest * (1 + o->tie))
                break;
            if (d[b] > o->search_ratio * d[ord[0]])
                break; /* sees none of the bones near it: the nearest through space, below */
            if (d[b] > dmin && has_normal) {
                double u[3];
                hkp_v3_sub(u, q[b], p);
                if (-hkp_v3_dot(u, nv) < cos_cone * d[b])
                    continue; /* outside the cone around the inward normal */
                st->rays++;
                if (hkp_tri_index_segment_hit(bvh, p, q[b], 1e-9, skip, nskip))
                    continue;
            }
            if (k == 0)
                dbest = d[b];
            vis[k++] = b;
        }
        if (k == 0) {
            seen[v] = 0;
            st->fallback++;
            if (o->fallback)
                o->fallback[v] = 1;
            continue;
        }
        seen[v] = 1;
        mh[v] = hkp_heat_mh(o, mass[v], mass_floor, dbest, dmin, k);
        for (uint32_t i = 0; i < k; i++)
            rhs[(size_t)bones->items[vis[i]].joint * V + v] += mh[v] / k;
    }

    st->visibility_s = hkp_wstats_now() - tv;
    /* Vertices that see no bone (inside the mouth, between the toes and fingers, behind the
     * eyelids, loose islands, closed inner surfaces) take their heat from the nearest bones
     * through space. Diffusing their weights from their neighbours instead (H = 0, as the
     * paper, Pinocchio and Blender do) lets a cavity's rim decide for the whole cavity: the
     * mouth of the MakeHuman mesh, whose lips see mostly the neck bone, came out the neck's;
     * and an island with no visible bone would make the system singular. */
    for (uint32_t v = 0; v < V; v++) {
        if (seen[v])
            continue;
        const double *p = P + 3 * (size_t)v;
        double d[HK_HEAT_MAX_BONES], q[3], dbest = INFINITY;
        for (uint32_t b = 0; b < B; b++) {
            d[b] = hkp_bone_closest(&bones->items[b], p, q);
            dbest = d[b] < dbest ? d[b] : dbest;
        }
        uint32_t k = 0;
        for (uint32_t b = 0; b < B; b++)
            k += d[b] <= dbest * (1 + o->tie);
        mh[v] = hkp_heat_mh(o, mass[v], mass_floor, dbest, dmin, k);
        for (uint32_t b = 0; b < B; b++)
            if (d[b] <= dbest * (1 + o->tie))
                rhs[(size_t)bones->items[b].joint * V + v] += mh[v] / k;
    }

    A = hkp_sparse_new(V, (size_t)t.edge_count + V);
    if (!A)
        goto done;
    double *cdiag = mass; /* reuse: the stiffness diagonal */
    memset(cdiag, 0, (size_t)V * sizeof *cdiag);
    for (uint32_t e = 0; e < t.edge_count; e++) {
        uint32_t a = t.edge_v[2 * e], b = t.edge_v[2 * e + 1];
        if (a == b)
            continue;
        /* The exact cotangent matrix is positive semi-definite, but the capped cotangents of
         * slivers are not, and scans have slivers: an edge weight below zero (a non-Delaunay
         * edge) is raised to a small positive one, which keeps the matrix a weighted graph
         * Laplacian (semi-definite) and every component connected. */
        if (ecot[e] < 1e-6)
            ecot[e] = 1e-6;
        if (hkp_sparse_add(A, a, b, -ecot[e]))
            goto done;
        cdiag[a] += ecot[e];
        cdiag[b] += ecot[e];
    }
    for (uint32_t v = 0; v < V; v++)
        if (hkp_sparse_add(A, v, v, cdiag[v] + mh[v]))
            goto done;
    if (hkp_cancel_now(o->cancel)) {
        rc = HK_CORE_CANCELLED;
        goto done;
    }
    double t1 = hkp_wstats_now();
    hkp_diag fd = {{0}, NULL, NULL};
    F = hkp_sparse_factorize_ex(A, HK_SPARSE_SIMPLICIAL, &fd);
    st->factor_s = hkp_wstats_now() - t1;
    if (!F) {
        hkp_errf(diag, "the heat system (%u vertices) could not be factorised: %s", V, fd.err);
        rc = -1;
        goto done;
    }
    hkp_sparse_free(A);
    A = NULL;
    /* only the joints that move a bone have a right-hand side; the others stay 0 */
    uint32_t nj = 0;
    for (uint32_t j = 0; j < J; j++)
        if (has_bone[j]) {
            if (nj != j)
                memcpy(rhs + (size_t)nj * V, rhs + (size_t)j * V, (size_t)V * sizeof *rhs);
            nj++;
        }
    if (hkp_cancel_now(o->cancel)) {
        rc = HK_CORE_CANCELLED;
        goto done;
    }
    t1 = hkp_wstats_now();
    if (hkp_sparse_solve(F, rhs, rhs, nj))
        goto done;
    st->solve_s = hkp_wstats_now() - t1;
    memset(W, 0, (size_t)V * J * sizeof *W);
    for (uint32_t j = 0, c = 0; j < J; j++) {
        if (!has_bone[j])
            continue;
        const double *x = rhs + (size_t)c++ * V;
        for (uint32_t v = 0; v < V; v++) {
            double w = x[v];
            W[(size_t)v * J + j] = w < 0 ? 0 : w > 1 ? 1 : w;
        }
    }
    hkp_wbind_drop(W, V, J, o->drop);
    rc = 0;
done:
    hkp_sparse_factor_free(F);
    hkp_sparse_free(A);
    hkp_tri_index_free(bvh);
    hkp_topo_free(&t);
    free(nrm);
    free(mass);
    free(ecot);
    free(mh);
    free(rhs);
    free(has_bone);
    free(seen);
    st->total_s = hkp_wstats_now() - t0;
    return rc;
}
