/* Wavefront OBJ reader and writer (geometry only: v, vn, f; the rest is ignored). */
#include "hk_io.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct dvec {
    double *p;
    size_t n, cap; /* in doubles */
} dvec;

static int dvec_push(dvec *v, const double *x, size_t k)
{
    if (v->n + k > v->cap) {
        size_t nc = v->cap ? v->cap * 2 : 3 * 1024;
        while (nc < v->n + k)
            nc *= 2;
        double *q = realloc(v->p, nc * sizeof *q);
        if (!q)
            return -1;
        v->p = q;
        v->cap = nc;
    }
    memcpy(v->p + v->n, x, k * sizeof *x);
    v->n += k;
    return 0;
}

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/* Next word of [*s, end) or NULL; *len gets its length. */
static const char *next_word(const char **s, const char *end, size_t *len)
{
    const char *p = *s;
    while (p < end && is_space(*p))
        p++;
    if (p >= end) {
        *s = p;
        return NULL;
    }
    const char *w = p;
    while (p < end && !is_space(*p))
        p++;
    *len = (size_t)(p - w);
    *s = p;
    return w;
}

static int parse_num(const char *w, size_t len, double *out)
{
    char tmp[64];
    if (len == 0 || len >= sizeof tmp)
        return -1;
    memcpy(tmp, w, len);
    tmp[len] = 0;
    char *e = NULL;
    *out = strtod(tmp, &e);
    return (e == tmp || *e) ? -1 : 0;
}

static int parse_index(const char *w, size_t len, long long *out)
{
    char tmp[32];
    if (len == 0 || len >= sizeof tmp)
        return -1;
    memcpy(tmp, w, len);
    tmp[len] = 0;
    char *e = NULL;
    errno = 0;
    *out = strtoll(tmp, &e, 10);
    return (e == tmp || *e || errno) ? -1 : 0;
}

static void show_word(const char *w, size_t len, char *dst, size_t n)
{
    size_t l = len < n - 1 ? len : n - 1;
    for (size_t i = 0; i < l; i++)
        dst[i] = (w[i] >= 32 && w[i] < 127) ? w[i] : '?';
    dst[l] = 0;
}

hk_status hkp_obj_read_mem(const uint8_t *buf, size_t size, const char *name,
                           const hkp_mesh_alloc *alloc, hk_mesh **out, hkp_io_read_info *info,
                           hkp_diag *diag)
{
    *out = NULL;
    hkp_io_read_info own;
    if (!info)
        info = &own;
    memset(info, 0, sizeof *info);
    hk_mesh *m = NULL;
    dvec pos = {0}, col = {0}, nrm = {0};
    int32_t *vn_of = NULL; /* normal index of each vertex, -1 when none */
    size_t vn_cap = 0;
    size_t ncolored = 0;
    double cmax = 0;
    hkp_io_faces faces = {0};
    uint32_t *corner = NULL;
    size_t corner_cap = 0;
    size_t unknown = 0, nvt = 0;
    hk_status rc = HK_ERR_INPUT;
    const char *s = (const char *)buf, *end = s + size;
    unsigned long line = 0;
    char shown[48];
    while (s < end) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        const char *le = nl ? nl : end;
        line++;
        const char *p = s;
        s = nl ? nl + 1 : end;
        size_t kl;
        const char *kw = next_word(&p, le, &kl);
        if (!kw || kw[0] == '#')
            continue;
        if (kl == 1 && kw[0] == 'v') {
            double v[7];
            int n = 0;
            size_t wl;
            const char *w;
            while ((w = next_word(&p, le, &wl)) && n < 7) {
                if (parse_num(w, wl, &v[n])) {
                    show_word(w, wl, shown, sizeof shown);
                    hkp_errf(diag, "%s:%lu: expected a number in 'v x y z', found '%s'",
                             name, line, shown);
                    goto done;
                }
                if (!isfinite(v[n])) {
                    hkp_errf(diag, "%s:%lu: vertex coordinate is %s; expected a finite "
                             "number", name, line, isnan(v[n]) ? "NaN" : "infinite");
                    goto done;
                }
                n++;
            }
            if (n < 3) {
                hkp_errf(diag, "%s:%lu: expected 'v x y z', got %d numbers", name, line, n);
                goto done;
            }
            size_t vi = pos.n / 3;
            if (vi >= UINT32_MAX) {
                hkp_errf(diag, "%s:%lu: too many vertices", name, line);
                goto done;
            }
            if (dvec_push(&pos, v, 3))
                goto oom;
            if (n >= 6) {
                /* 'v x y z r g b': pad skipped colours so col stays indexed by vertex. */
                while (col.n < 3 * vi) {
                    double z[3] = {0, 0, 0};
                    if (dvec_push(&col, z, 3))
                        goto oom;
                }
                if (dvec_push(&col, v + 3, 3))
                    goto oom;
                ncolored++;
                for (int k = 3; k < 6; k++)
                    if (v[k] > cmax)
                        cmax = v[k];
            }
            if (vi >= vn_cap) {
                size_t nc = vn_cap ? vn_cap * 2 : 1024;
                int32_t *q = realloc(vn_of, nc * sizeof *q);
                if (!q)
                    goto oom;
                vn_of = q;
                vn_cap = nc;
            }
            vn_of[vi] = -1;
        } else if (kl == 2 && kw[0] == 'v' && kw[1] == 'n') {
            double v[3];
            int n = 0;
            size_t wl;
            const char *w;
            while (n < 3 && (w = next_word(&p, le, &wl))) {
                if (parse_num(w, wl, &v[n]) || !isfinite(v[n])) {
                    show_word(w, wl, shown, sizeof shown);
                    hkp_errf(diag, "%s:%lu: expected a finite number in 'vn x y z', found "
                             "'%s'", name, line, shown);
                    goto done;
                }
                n++;
            }
            if (n < 3) {
                hkp_errf(diag, "%s:%lu: expected 'vn x y z', got %d numbers", name, line, n);
                goto done;
            }
            if (nrm.n / 3 >= INT32_MAX) {
                hkp_errf(diag, "%s:%lu: too many normals", name, line);
                goto done;
            }
            if (dvec_push(&nrm, v, 3))
                goto oom;
        } else if (kl == 1 && kw[0] == 'f') {
            uint32_t n = 0;
            size_t wl;
            const char *w;
            size_t nv = pos.n / 3, nn = nrm.n / 3;
            while ((w = next_word(&p, le, &wl))) {
                /* v, v/vt, v//vn, v/vt/vn */
                const char *sl1 = memchr(w, '/', wl);
                size_t l0 = sl1 ? (size_t)(sl1 - w) : wl;
                long long vi, ni = 0;
                if (parse_index(w, l0, &vi)) {
                    show_word(w, wl, shown, sizeof shown);
                    hkp_errf(diag, "%s:%lu: bad face corner '%s' (expected v, v/vt, v//vn or "
                             "v/vt/vn with integer indices)", name, line, shown);
                    goto done;
                }
                if (sl1) {
                    const char *r = sl1 + 1, *we = w + wl;
                    const char *sl2 = memchr(r, '/', (size_t)(we - r));
                    size_t tl = (size_t)((sl2 ? sl2 : we) - r);
                    long long ti;
                    if (tl && (parse_index(r, tl, &ti) || ti == 0 ||
                               (ti > 0 ? ti > (long long)nvt : -ti > (long long)nvt))) {
                        show_word(w, wl, shown, sizeof shown);
                        hkp_errf(diag, "%s:%lu: bad or out-of-range texture index in face "
                                 "corner '%s' (%zu vt defined so far)", name, line, shown,
                                 nvt);
                        goto done;
                    }
                    if (sl2 && parse_index(sl2 + 1, (size_t)(we - sl2 - 1), &ni)) {
                        show_word(w, wl, shown, sizeof shown);
                        hkp_errf(diag, "%s:%lu: bad normal index in face corner '%s'", name,
                                 line, shown);
                        goto done;
                    }
                }
                long long abs_v = vi < 0 ? (long long)nv + vi : vi - 1;
                if (vi == 0 || abs_v < 0 || abs_v >= (long long)nv) {
                    hkp_errf(diag, "%s:%lu: vertex index %lld out of range (%zu vertices "
                             "defined so far)", name, line, vi, nv);
                    goto done;
                }
                if (ni) {
                    long long abs_n = ni < 0 ? (long long)nn + ni : ni - 1;
                    if (abs_n < 0 || abs_n >= (long long)nn) {
                        hkp_errf(diag, "%s:%lu: normal index %lld out of range (%zu normals "
                                 "defined so far)", name, line, ni, nn);
                        goto done;
                    }
                    vn_of[abs_v] = (int32_t)abs_n;
                }
                if (n == corner_cap) {
                    size_t nc = corner_cap ? corner_cap * 2 : 16;
                    uint32_t *q = realloc(corner, nc * sizeof *q);
                    if (!q)
                        goto oom;
                    corner = q;
                    corner_cap = nc;
                }
                corner[n++] = (uint32_t)abs_v;
            }
            if (n < 3) {
                info->dropped_faces++;
                continue;
            }
            if (n > 3)
                info->polygons++;
            if (hkp_io_faces_add(&faces, corner, n))
                goto oom;
        } else if (kl == 2 && !memcmp(kw, "vt", 2)) {
            nvt++;
        } else if ((kl == 2 && !memcmp(kw, "vp", 2)) ||
                   (kl == 1 && strchr("gosplt", kw[0])) ||
                   (kl == 6 && (!memcmp(kw, "usemtl", 6) || !memcmp(kw, "mtllib", 6)))) {
            continue;
        } else {
            if (!unknown++) {
                show_word(kw, kl, shown, sizeof shown);
                hkp_warn(diag, "%s:%lu: ignoring unknown statement '%s'", name, line, shown);
            }
        }
    }
    size_t nv = pos.n / 3;
    if (unknown > 1)
        hkp_warn(diag, "%s: ignored %zu unknown statements", name, unknown);
    if (info->dropped_faces)
        hkp_warn(diag, "%s: dropped %u faces with fewer than 3 corners", name,
                 info->dropped_faces);
    int with_c = nv && ncolored == nv;
    if (!with_c && ncolored)
        hkp_warn(diag, "%s: only %zu of %zu vertices have colours; colours dropped", name,
                 ncolored, nv);
    size_t with_n = 0;
    for (size_t i = 0; i < nv; i++)
        with_n += vn_of[i] >= 0;
    if (with_n && with_n < nv)
        hkp_warn(diag, "%s: only %zu of %zu vertices have normals; normals dropped", name,
                 with_n, nv);
    size_t nt = hkp_io_faces_triangles(&faces);
    if (nt > UINT32_MAX)
        goto oom;
    m = alloc->mesh_new(alloc->user, (uint32_t)nv, (uint32_t)nt,
                        (with_c ? HK_MESH_COLORS : 0) | (nv && with_n == nv ? HK_MESH_NORMALS : 0));
    if (!m) {
        rc = HK_ERR_NOMEM;
        goto oom;
    }
    /* the one copy: OBJ has no counts up front, so pos grew while the file was parsed */
    if (nv)
        memcpy(m->positions, pos.p, 3 * nv * sizeof(double));
    hkp_io_faces_write(&faces, m->positions, m->triangles);
    if (with_c) {
        /* Colours in 0..1 are the common convention; some tools write 0..255. */
        double sc = cmax > 1.0 ? 1.0 : 255.0;
        for (size_t i = 0; i < 3 * nv; i++) {
            double c = floor(col.p[i] * sc + 0.5);
            m->colors[i] = (uint8_t)(c < 0 ? 0 : c > 255 ? 255 : c);
        }
    }
    if (m->normals) {
        for (size_t i = 0; i < nv; i++) {
            const double *q = nrm.p + 3 * (size_t)vn_of[i];
            double l = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
            if (!(l > 0))
                l = 1;
            for (int k = 0; k < 3; k++)
                m->normals[3 * i + k] = (float)(q[k] / l);
        }
    }
    *out = m;
    rc = HK_OK;
    goto done;
oom:
    hkp_errf(diag, "%s:%lu: out of memory", name, line);
done:
    free(pos.p);
    free(col.p);
    free(nrm.p);
    free(vn_of);
    free(corner);
    hkp_io_faces_free(&faces);
    return rc;
}

hk_status hkp_obj_read_file(const char *path, const hkp_mesh_alloc *alloc, hk_mesh **out,
                            hkp_io_read_info *info, hkp_diag *diag)
{
    uint8_t *buf;
    size_t size;
    *out = NULL;
    if (info)
        memset(info, 0, sizeof *info);
    if (hkp_io_slurp(path, &buf, &size, diag))
        return HK_ERR_INPUT;
    hk_status r = hkp_obj_read_mem(buf, size, path, alloc, out, info, diag);
    free(buf);
    return r;
}

hk_status hkp_obj_write_file(const char *path, const hk_mesh *m, const hkp_obj_write_opts *o,
                            hkp_diag *diag)
{
    int wn = o->normals && m->normals && (m->flags & HK_MESH_NORMALS);
    int wc = o->colors && m->colors && (m->flags & HK_MESH_COLORS);
    FILE *f = fopen(path, "w");
    if (!f) {
        hkp_errf(diag, "%s: cannot write: %s", path, strerror(errno));
        return HK_ERR_FAILED;
    }
    char *vb = malloc(1 << 20);
    if (vb)
        setvbuf(f, vb, _IOFBF, 1 << 20);
    fprintf(f, "# written by hanimkit: %u vertices, %u triangles\n", m->vertex_count,
            m->triangle_count);
    for (uint32_t i = 0; i < m->vertex_count; i++) {
        const double *p = m->positions + 3 * (size_t)i;
        if (o->doubles)
            fprintf(f, "v %.17g %.17g %.17g", p[0], p[1], p[2]);
        else
            fprintf(f, "v %.9g %.9g %.9g", (double)(float)p[0], (double)(float)p[1],
                    (double)(float)p[2]);
        if (wc) {
            const uint8_t *c = m->colors + 3 * (size_t)i;
            fprintf(f, " %.6g %.6g %.6g", c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
        }
        fputc('\n', f);
    }
    if (wn)
        for (uint32_t i = 0; i < m->vertex_count; i++) {
            const float *n = m->normals + 3 * (size_t)i;
            fprintf(f, "vn %.9g %.9g %.9g\n", (double)n[0], (double)n[1], (double)n[2]);
        }
    for (uint32_t i = 0; i < m->triangle_count; i++) {
        const uint32_t *t = m->triangles + 3 * (size_t)i;
        if (wn)
            fprintf(f, "f %u//%u %u//%u %u//%u\n", t[0] + 1, t[0] + 1, t[1] + 1, t[1] + 1,
                    t[2] + 1, t[2] + 1);
        else
            fprintf(f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    int ok = !ferror(f);
    if (fclose(f))
        ok = 0;
    free(vb);
    if (!ok) {
        hkp_errf(diag, "%s: write error: %s", path, strerror(errno));
        return HK_ERR_FAILED;
    }
    return HK_OK;
}
