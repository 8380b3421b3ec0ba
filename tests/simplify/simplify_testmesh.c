#include "simplify_testmesh.h"

#include "hk_mesh_topo.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void stm_free(stm_mesh *m)
{
    free(m->pos);
    free(m->col);
    free(m->tri);
    memset(m, 0, sizeof(*m));
}

static uint32_t midpoint(hkp_u64map *map, double *pos, uint32_t *nv, uint32_t a, uint32_t b)
{
    uint64_t key = a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
    uint32_t got = hkp_u64map_put(map, key, *nv);
    if (got != *nv)
        return got;
    double *p = pos + 3 * (size_t)*nv;
    double l = 0;
    for (int k = 0; k < 3; k++) {
        p[k] = 0.5 * (pos[3 * (size_t)a + k] + pos[3 * (size_t)b + k]);
        l += p[k] * p[k];
    }
    l = sqrt(l);
    for (int k = 0; k < 3; k++)
        p[k] /= l;
    return (*nv)++;
}

int stm_icosphere(stm_mesh *m, int level)
{
    memset(m, 0, sizeof(*m));
    const double t = (1.0 + sqrt(5.0)) / 2.0;
    const double v0[12][3] = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0},
                              {0, -1, t}, {0, 1, t},  {0, -1, -t}, {0, 1, -t},
                              {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    const uint32_t f0[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    size_t ntf = 20;
    for (int i = 0; i < level; i++)
        ntf *= 4;
    size_t nvf = ntf / 2 + 2;
    m->pos = malloc(nvf * 3 * sizeof(double));
    m->tri = malloc(ntf * 3 * sizeof(uint32_t));
    uint32_t *tmp = malloc(ntf * 3 * sizeof(uint32_t));
    if (!m->pos || !m->tri || !tmp) {
        free(tmp);
        stm_free(m);
        return -1;
    }
    for (int i = 0; i < 12; i++) {
        double l = sqrt(v0[i][0] * v0[i][0] + v0[i][1] * v0[i][1] + v0[i][2] * v0[i][2]);
        for (int k = 0; k < 3; k++)
            m->pos[3 * i + k] = v0[i][k] / l;
    }
    m->nv = 12;
    m->nt = 20;
    memcpy(m->tri, f0, sizeof(f0));
    for (int lv = 0; lv < level; lv++) {
        hkp_u64map map;
        if (hkp_u64map_init(&map, 3 * (size_t)m->nt)) {
            free(tmp);
            stm_free(m);
            return -1;
        }
        uint32_t n = 0;
        for (uint32_t f = 0; f < m->nt; f++) {
            uint32_t a = m->tri[3 * f], b = m->tri[3 * f + 1], c = m->tri[3 * f + 2];
            uint32_t ab = midpoint(&map, m->pos, &m->nv, a, b);
            uint32_t bc = midpoint(&map, m->pos, &m->nv, b, c);
            uint32_t ca = midpoint(&map, m->pos, &m->nv, c, a);
            uint32_t q[4][3] = {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}};
            memcpy(tmp + 3 * (size_t)n, q, sizeof(q));
            n += 4;
        }
        hkp_u64map_free(&map);
        memcpy(m->tri, tmp, 3 * (size_t)n * sizeof(uint32_t));
        m->nt = n;
    }
    free(tmp);
    return 0;
}

int stm_plane(stm_mesh *m, int n)
{
    memset(m, 0, sizeof(*m));
    m->nv = (uint32_t)((n + 1) * (n + 1));
    m->nt = (uint32_t)(2 * n * n);
    m->pos = malloc(3 * (size_t)m->nv * sizeof(double));
    m->tri = malloc(3 * (size_t)m->nt * sizeof(uint32_t));
    if (!m->pos || !m->tri) {
        stm_free(m);
        return -1;
    }
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++) {
            double *p = m->pos + 3 * (size_t)(j * (n + 1) + i);
            p[0] = -1.0 + 2.0 * i / n;
            p[1] = -1.0 + 2.0 * j / n;
            p[2] = 0.0;
        }
    uint32_t t = 0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            uint32_t a = (uint32_t)(j * (n + 1) + i), b = a + 1, c = a + (uint32_t)n + 1, d = c + 1;
            uint32_t *q = m->tri + 3 * (size_t)t;
            if ((i + j) & 1) {
                uint32_t x[6] = {a, b, d, a, d, c};
                memcpy(q, x, sizeof(x));
            } else {
                uint32_t x[6] = {a, b, c, b, d, c};
                memcpy(q, x, sizeof(x));
            }
            t += 2;
        }
    return 0;
}

int stm_cut_holes(stm_mesh *m, const double *dirs, int k, double rad)
{
    double cr = cos(rad);
    uint32_t nt = 0;
    for (uint32_t f = 0; f < m->nt; f++) {
        double c[3] = {0, 0, 0};
        for (int j = 0; j < 3; j++)
            for (int a = 0; a < 3; a++)
                c[a] += m->pos[3 * (size_t)m->tri[3 * f + j] + a] / 3.0;
        double l = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        int cut = 0;
        for (int h = 0; h < k && !cut; h++)
            cut = (c[0] * dirs[3 * h] + c[1] * dirs[3 * h + 1] + c[2] * dirs[3 * h + 2]) / l > cr;
        if (!cut) {
            memmove(m->tri + 3 * (size_t)nt, m->tri + 3 * (size_t)f, 3 * sizeof(uint32_t));
            nt++;
        }
    }
    m->nt = nt;
    uint32_t *remap = malloc((size_t)m->nv * sizeof(uint32_t));
    if (!remap)
        return -1;
    for (uint32_t i = 0; i < m->nv; i++)
        remap[i] = UINT32_MAX;
    for (size_t i = 0; i < 3 * (size_t)nt; i++)
        remap[m->tri[i]] = 0;
    uint32_t nv = 0;
    for (uint32_t i = 0; i < m->nv; i++)
        if (remap[i] == 0) {
            remap[i] = nv;
            memmove(m->pos + 3 * (size_t)nv, m->pos + 3 * (size_t)i, 3 * sizeof(double));
            if (m->col)
                memmove(m->col + 3 * (size_t)nv, m->col + 3 * (size_t)i, 3);
            nv++;
        }
    for (size_t i = 0; i < 3 * (size_t)nt; i++)
        m->tri[i] = remap[m->tri[i]];
    m->nv = nv;
    free(remap);
    return 0;
}

int stm_append(stm_mesh *a, const stm_mesh *b, const double off[3])
{
    double *p = realloc(a->pos, 3 * (size_t)(a->nv + b->nv) * sizeof(double));
    if (!p)
        return -1;
    a->pos = p;
    uint32_t *t = realloc(a->tri, 3 * (size_t)(a->nt + b->nt) * sizeof(uint32_t));
    if (!t)
        return -1;
    a->tri = t;
    if (a->col) {
        uint8_t *c = realloc(a->col, 3 * (size_t)(a->nv + b->nv));
        if (!c)
            return -1;
        a->col = c;
        for (size_t i = 0; i < 3 * (size_t)b->nv; i++)
            a->col[3 * (size_t)a->nv + i] = b->col ? b->col[i] : 128;
    }
    for (size_t i = 0; i < b->nv; i++)
        for (int k = 0; k < 3; k++)
            a->pos[3 * (a->nv + i) + k] = b->pos[3 * i + k] + off[k];
    for (size_t i = 0; i < 3 * (size_t)b->nt; i++)
        a->tri[3 * (size_t)a->nt + i] = b->tri[i] + a->nv;
    a->nv += b->nv;
    a->nt += b->nt;
    return 0;
}
