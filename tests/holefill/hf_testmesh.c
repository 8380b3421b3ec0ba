#include "hf_testmesh.h"

#include "hk_mesh_topo.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int hf_icosphere(hk_mesh **out, int levels, double r)
{
    const double t = (1.0 + sqrt(5.0)) / 2.0;
    double v0[12][3] = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    uint32_t f0[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                          {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                          {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                          {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    uint32_t nv = 12, nt = 20;
    size_t vcap = 12, tcap = 20;
    for (int l = 0; l < levels; l++) {
        vcap += 3 * tcap / 2 + 8;
        tcap *= 4;
    }
    double *P = malloc(3 * vcap * sizeof *P);
    uint32_t *T = malloc(3 * tcap * sizeof *T);
    if (!P || !T)
        return -2;
    memcpy(P, v0, sizeof v0);
    memcpy(T, f0, sizeof f0);
    for (int l = 0; l < levels; l++) {
        hkp_u64map mid;
        hkp_u64map_init(&mid, 3 * (size_t)nt);
        uint32_t *T2 = malloc(12 * (size_t)nt * sizeof *T2);
        for (uint32_t f = 0; f < nt; f++) {
            uint32_t c[3];
            for (int k = 0; k < 3; k++) {
                uint32_t a = T[3 * f + k], b = T[3 * f + (k + 1) % 3];
                uint64_t key = a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
                uint32_t got = hkp_u64map_put(&mid, key, nv);
                if (got == nv) {
                    for (int d = 0; d < 3; d++)
                        P[3 * nv + d] = 0.5 * (P[3 * a + d] + P[3 * b + d]);
                    nv++;
                }
                c[k] = got;
            }
            uint32_t a = T[3 * f], b = T[3 * f + 1], d = T[3 * f + 2];
            uint32_t q[12] = {a, c[0], c[2], b, c[1], c[0], d, c[2], c[1], c[0], c[1], c[2]};
            memcpy(T2 + 12 * (size_t)f, q, sizeof q);
        }
        hkp_u64map_free(&mid);
        memcpy(T, T2, 12 * (size_t)nt * sizeof *T);
        free(T2);
        nt *= 4;
    }
    for (uint32_t v = 0; v < nv; v++) {
        double *p = P + 3 * v, l = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        for (int d = 0; d < 3; d++)
            p[d] *= r / l;
    }
    hk_mesh *m = hkp_mesh_new_malloc(NULL, nv, nt, HK_MESH_COLORS);
    if (m) {
        memcpy(m->positions, P, 3 * (size_t)nv * sizeof *P);
        memcpy(m->triangles, T, 3 * (size_t)nt * sizeof *T);
        memset(m->colors, 128, 3 * (size_t)nv);
    }
    free(P);
    free(T);
    *out = m;
    return m ? 0 : -2;
}

int hf_remove_triangles(hk_mesh *m, const unsigned char *drop)
{
    uint32_t *remap = malloc(m->vertex_count * sizeof *remap);
    unsigned char *used = calloc(m->vertex_count, 1);
    uint32_t nt = 0;
    for (uint32_t f = 0; f < m->triangle_count; f++)
        if (!drop[f]) {
            for (int k = 0; k < 3; k++) {
                m->triangles[3 * nt + k] = m->triangles[3 * f + k];
                used[m->triangles[3 * f + k]] = 1;
            }
            nt++;
        }
    uint32_t nv = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        remap[v] = used[v] ? nv : UINT32_MAX;
        if (used[v]) {
            memmove(m->positions + 3 * nv, m->positions + 3 * v, 3 * sizeof(double));
            if (m->flags & HK_MESH_COLORS)
                memmove(m->colors + 3 * nv, m->colors + 3 * v, 3);
            nv++;
        }
    }
    for (uint32_t i = 0; i < 3 * nt; i++)
        m->triangles[i] = remap[m->triangles[i]];
    m->vertex_count = nv;
    m->triangle_count = nt;
    free(remap);
    free(used);
    return 0;
}

int hf_cut_cap(hk_mesh *m, const double dir[3], double h)
{
    double l = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    unsigned char *drop = calloc(m->triangle_count, 1);
    for (uint32_t f = 0; f < m->triangle_count; f++) {
        double c = 0;
        for (int k = 0; k < 3; k++)
            for (int d = 0; d < 3; d++)
                c += m->positions[3 * m->triangles[3 * f + k] + d] * dir[d] / 3;
        drop[f] = c > h * l;
    }
    int rc = hf_remove_triangles(m, drop);
    free(drop);
    return rc;
}

double hf_max_radial_error(const hk_mesh *m, uint32_t first, double r)
{
    double e = 0;
    for (uint32_t v = first; v < m->vertex_count; v++) {
        const double *p = m->positions + 3 * v;
        e = fmax(e, fabs(sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - r));
    }
    return e;
}
