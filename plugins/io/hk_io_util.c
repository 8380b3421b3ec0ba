#include "hk_io.h"

#include "hk_file.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

void hkp_io_landmarks_free(hkp_io_landmarks *lm)
{
    if (!lm)
        return;
    free(lm->items);
    memset(lm, 0, sizeof *lm);
}

static int slurp_gz(const char *path, uint8_t **data, size_t *size, hkp_diag *diag)
{
    gzFile gz = gzopen(path, "rb");
    if (!gz) {
        hkp_errf(diag, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    gzbuffer(gz, 1u << 17);
    size_t cap = 1u << 20, n = 0;
    uint8_t *p = malloc(cap + 1);
    if (!p) {
        gzclose(gz);
        hkp_errf(diag, "%s: out of memory", path);
        return -1;
    }
    for (;;) {
        if (n == cap) {
            /* Grow only as data arrives, so a lying header or a gzip bomb cannot make us
             * allocate more than what is really there (up to the cap). */
            if (cap >= HK_IO_MAX_FILE) {
                free(p);
                gzclose(gz);
                hkp_errf(diag, "%s: decompressed data larger than %zu bytes", path,
                         (size_t)HK_IO_MAX_FILE);
                return -1;
            }
            size_t ncap = cap * 2;
            uint8_t *q = realloc(p, ncap + 1);
            if (!q) {
                free(p);
                gzclose(gz);
                hkp_errf(diag, "%s: out of memory", path);
                return -1;
            }
            p = q;
            cap = ncap;
        }
        size_t want = cap - n;
        if (want > (1u << 30))
            want = 1u << 30;
        int got = gzread(gz, p + n, (unsigned)want);
        if (got < 0) {
            int zerr = 0;
            const char *msg = gzerror(gz, &zerr);
            hkp_errf(diag, "%s: gzip data is corrupt: %s", path, msg ? msg : "error");
            free(p);
            gzclose(gz);
            return -1;
        }
        if (got == 0)
            break;
        n += (size_t)got;
    }
    /* gzread() returns 0 at a truncated stream too; tell that apart from a clean end. */
    int zerr = 0;
    const char *msg = gzerror(gz, &zerr);
    if (zerr != Z_OK && zerr != Z_STREAM_END) {
        hkp_errf(diag, "%s: gzip data is corrupt or truncated: %s", path,
                 msg ? msg : "error");
        free(p);
        gzclose(gz);
        return -1;
    }
    gzclose(gz);
    p[n] = 0;
    *data = p;
    *size = n;
    return 0;
}

hk_status hkp_io_slurp(const char *path, uint8_t **data, size_t *size, hkp_diag *diag)
{
    *data = NULL;
    *size = 0;
    FILE *f = fopen(path, "rb");
    if (!f) {
        hkp_errf(diag, "%s: cannot open: %s", path, strerror(errno));
        return HK_ERR_INPUT;
    }
    unsigned char magic[2] = {0, 0};
    size_t nm = fread(magic, 1, 2, f);
    fclose(f);
    if (nm == 2 && magic[0] == 0x1f && magic[1] == 0x8b)
        return slurp_gz(path, data, size, diag) ? HK_ERR_INPUT : HK_OK;
    char *buf;
    hk_status st = hkp_read_file(path, HK_IO_MAX_FILE, &buf, size, diag);
    *data = (uint8_t *)buf;
    return st;
}

/* ---- faces ---- */

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 0;
    size_t nc = *cap ? *cap : 64;
    while (nc < need) {
        if (nc > SIZE_MAX / 2 / elem)
            return -1;
        nc *= 2;
    }
    void *q = realloc(*p, nc * elem);
    if (!q)
        return -1;
    *p = q;
    *cap = nc;
    return 0;
}

int hkp_io_faces_reserve(hkp_io_faces *f, size_t triangles)
{
    if (f->fixed)
        return triangles <= f->tri_cap ? 0 : -1;
    void *p = f->tri;
    int r = grow(&p, &f->tri_cap, triangles, 3 * sizeof(uint32_t));
    f->tri = p;
    return r;
}

int hkp_io_faces_add(hkp_io_faces *f, const uint32_t *idx, uint32_t n)
{
    if (n == 3) {
        if (f->tri_n == f->tri_cap && hkp_io_faces_reserve(f, f->tri_n + 1))
            return -1;
        memcpy(f->tri + 3 * f->tri_n, idx, 3 * sizeof(uint32_t));
        f->tri_n++;
        return 0;
    }
    void *p = f->poly;
    if (grow(&p, &f->poly_cap, f->poly_n + n, sizeof(uint32_t)))
        return -1;
    f->poly = p;
    p = f->poly_len;
    if (grow(&p, &f->npoly_cap, f->npoly + 1, sizeof(uint32_t)))
        return -1;
    f->poly_len = p;
    memcpy(f->poly + f->poly_n, idx, n * sizeof(uint32_t));
    f->poly_n += n;
    f->poly_len[f->npoly++] = n;
    return 0;
}

size_t hkp_io_faces_triangles(const hkp_io_faces *f)
{
    size_t extra = 0;
    for (size_t i = 0; i < f->npoly; i++)
        extra += f->poly_len[i] - 2;
    return f->tri_n + extra;
}

void hkp_io_faces_write(const hkp_io_faces *f, const double *positions, uint32_t *dst)
{
    if (dst != f->tri && f->tri_n)
        memcpy(dst, f->tri, 3 * f->tri_n * sizeof(uint32_t));
    size_t at = 0, n = f->tri_n;
    for (size_t i = 0; i < f->npoly; i++) {
        hkp_io_triangulate(positions, f->poly + at, f->poly_len[i], dst + 3 * n);
        n += f->poly_len[i] - 2;
        at += f->poly_len[i];
    }
}

void hkp_io_faces_free(hkp_io_faces *f)
{
    if (!f->fixed)
        free(f->tri);
    free(f->poly);
    free(f->poly_len);
    memset(f, 0, sizeof *f);
}

/* ---- triangulation ---- */

static double cross2(const double *a, const double *b, const double *c)
{
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

static void fan(const uint32_t *idx, uint32_t n, uint32_t *out)
{
    for (uint32_t i = 1; i + 1 < n; i++) {
        out[0] = idx[0];
        out[1] = idx[i];
        out[2] = idx[i + 1];
        out += 3;
    }
}

/* Ear clipping is O(n^2)..O(n^3); bigger polygons (rare in scans) are fanned. */
#define HK_IO_EAR_MAX 64

void hkp_io_triangulate(const double *pos, const uint32_t *idx, uint32_t n, uint32_t *out)
{
    if (n < 3)
        return;
    if (n == 3 || n > HK_IO_EAR_MAX || !pos) {
        fan(idx, n, out);
        return;
    }
    /* Newell normal gives the best-fit plane; project onto the two axes it is least along. */
    double nrm[3] = {0, 0, 0};
    for (uint32_t i = 0; i < n; i++) {
        const double *a = pos + 3 * (size_t)idx[i], *b = pos + 3 * (size_t)idx[(i + 1) % n];
        nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
        nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
        nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    int ax = 0;
    if (fabs(nrm[1]) > fabs(nrm[ax]))
        ax = 1;
    if (fabs(nrm[2]) > fabs(nrm[ax]))
        ax = 2;
    if (!(fabs(nrm[ax]) > 0)) {
        fan(idx, n, out);
        return;
    }
    int u = (ax + 1) % 3, v = (ax + 2) % 3;
    double sign = nrm[ax] > 0 ? 1.0 : -1.0;
    double p2[HK_IO_EAR_MAX][2];
    uint32_t rem[HK_IO_EAR_MAX];
    for (uint32_t i = 0; i < n; i++) {
        p2[i][0] = pos[3 * (size_t)idx[i] + u];
        p2[i][1] = pos[3 * (size_t)idx[i] + v] * sign;
        rem[i] = i;
    }
    uint32_t m = n, written = 0, guard = 0;
    uint32_t i = 0;
    while (m > 3 && guard < 2 * m) {
        uint32_t a = rem[(i + m - 1) % m], b = rem[i % m], c = rem[(i + 1) % m];
        int ear = cross2(p2[a], p2[b], p2[c]) > 0;
        for (uint32_t k = 0; ear && k < m; k++) {
            uint32_t q = rem[k];
            if (q == a || q == b || q == c)
                continue;
            if (cross2(p2[a], p2[b], p2[q]) >= 0 && cross2(p2[b], p2[c], p2[q]) >= 0 &&
                cross2(p2[c], p2[a], p2[q]) >= 0)
                ear = 0;
        }
        if (ear) {
            out[3 * written + 0] = idx[a];
            out[3 * written + 1] = idx[b];
            out[3 * written + 2] = idx[c];
            written++;
            memmove(rem + i % m, rem + i % m + 1, (m - i % m - 1) * sizeof(uint32_t));
            m--;
            guard = 0;
            if (i >= m)
                i = 0;
        } else {
            i = (i + 1) % m;
            guard++;
        }
    }
    if (m > 3) {
        /* Self-intersecting or degenerate: finish the rest as a fan. */
        for (uint32_t k = 1; k + 1 < m; k++) {
            out[3 * written + 0] = idx[rem[0]];
            out[3 * written + 1] = idx[rem[k]];
            out[3 * written + 2] = idx[rem[k + 1]];
            written++;
        }
    } else {
        out[3 * written + 0] = idx[rem[0]];
        out[3 * written + 1] = idx[rem[1]];
        out[3 * written + 2] = idx[rem[2]];
    }
}

void hkp_io_latin1_to_utf8(const char *src, size_t n, char *dst, size_t dst_size)
{
    size_t o = 0;
    for (size_t i = 0; i < n && src[i]; i++) {
        unsigned char c = (unsigned char)src[i];
        if (c < 0x80) {
            if (o + 1 >= dst_size)
                break;
            dst[o++] = (char)c;
        } else {
            if (o + 2 >= dst_size)
                break;
            dst[o++] = (char)(0xC0 | (c >> 6));
            dst[o++] = (char)(0x80 | (c & 0x3F));
        }
    }
    if (dst_size)
        dst[o] = 0;
}
