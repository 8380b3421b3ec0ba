/* metrics.anthropometry core (see hk_anthro.h). */
#include "hk_anthro.h"

#include "hk_geom.h"
#include "hk_mesh_topo.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double cross2(const double *o, const double *a, const double *b)
{
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

static int cmp_xz(const void *pa, const void *pb)
{
    const double *a = pa, *b = pb;
    if (a[0] != b[0])
        return a[0] < b[0] ? -1 : 1;
    return (a[1] > b[1]) - (a[1] < b[1]);
}

/* Perimeter of the convex hull of n points (x, z pairs; sorted in place): Andrew's monotone
 * chain. hull has room for 2n + 1 points. */
static double hull_perimeter(double *pts, uint32_t n, double *hull)
{
    if (n < 2)
        return 0;
    qsort(pts, n, 2 * sizeof(double), cmp_xz);
    uint32_t k = 0;
    for (uint32_t i = 0; i < n; i++) {
        while (k >= 2 && cross2(hull + 2 * (k - 2), hull + 2 * (k - 1), pts + 2 * i) <= 0)
            k--;
        memcpy(hull + 2 * k++, pts + 2 * i, 2 * sizeof(double));
    }
    for (uint32_t i = n - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross2(hull + 2 * (k - 2), hull + 2 * (k - 1), pts + 2 * i) <= 0)
            k--;
        memcpy(hull + 2 * k++, pts + 2 * i, 2 * sizeof(double));
    }
    double p = 0; /* the last hull point repeats the first */
    for (uint32_t i = 0; i + 1 < k; i++)
        p += hypot(hull[2 * i + 2] - hull[2 * i], hull[2 * i + 3] - hull[2 * i + 1]);
    return p;
}

/* One Gaussian pass over the closed, evenly sampled polyline in (m points), into out. */
static void gauss_pass(const double *in, double *out, size_t m, const double *ker, size_t w,
                       double norm)
{
    for (size_t k = 0; k < m; k++) {
        double q0 = ker[0] * in[2 * k], q1 = ker[0] * in[2 * k + 1];
        for (size_t j = 1; j <= w; j++) {
            size_t a = (k + j) % m, b = (k + m - j) % m;
            q0 += ker[j] * (in[2 * a] + in[2 * b]);
            q1 += ker[j] * (in[2 * a + 1] + in[2 * b + 1]);
        }
        out[2 * k] = q0 / norm;
        out[2 * k + 1] = q1 / norm;
    }
}

double hkp_smoothed_perimeter(const double *pts, uint32_t n, double sigma)
{
    double total = 0;
    for (uint32_t i = 0; i < n; i++) {
        const double *a = pts + 2 * i, *b = pts + 2 * ((i + 1) % n);
        total += hypot(b[0] - a[0], b[1] - a[1]);
    }
    if (n < 3 || !(total > 0) || !(sigma > 0))
        return total;
    /* samples every ~sigma/4, which resolves the kernel; capped for a tiny sigma */
    double want = ceil(4 * total / sigma);
    size_t m = want < 16 ? 16 : want > (double)(1u << 20) ? (size_t)1 << 20 : (size_t)want;
    double step = total / (double)m;
    size_t w = (size_t)ceil(3 * sigma / step);
    if (2 * w + 1 > m)
        w = (m - 1) / 2;
    double *rs = malloc(sizeof(double) * 6 * m), *ker = malloc(sizeof(double) * (w + 1));
    if (!rs || !ker) {
        free(rs);
        free(ker);
        return NAN;
    }
    double *g1 = rs + 2 * m, *g2 = rs + 4 * m;
    /* even resampling along the arc: sample k at arc length k * step */
    uint32_t seg = 0;
    double seg_start = 0, seg_len = hypot(pts[2] - pts[0], pts[3] - pts[1]);
    for (size_t k = 0; k < m; k++) {
        double s = (double)k * step;
        while (seg + 1 < n && seg_start + seg_len < s) {
            seg_start += seg_len;
            seg++;
            const double *a = pts + 2 * seg, *b = pts + 2 * ((seg + 1) % n);
            seg_len = hypot(b[0] - a[0], b[1] - a[1]);
        }
        const double *a = pts + 2 * seg, *b = pts + 2 * ((seg + 1) % n);
        double f = seg_len > 0 ? (s - seg_start) / seg_len : 0;
        f = f < 0 ? 0 : f > 1 ? 1 : f;
        rs[2 * k] = a[0] + f * (b[0] - a[0]);
        rs[2 * k + 1] = a[1] + f * (b[1] - a[1]);
    }
    double norm = 0;
    for (size_t j = 0; j <= w; j++) {
        double t = (double)j * step / sigma;
        ker[j] = exp(-0.5 * t * t);
        norm += j ? 2 * ker[j] : ker[j];
    }
    /* Tukey's twicing, 2G - G*G: the noise goes as with G, but the response is flat to fourth
     * order at low frequencies, so convex outlines do not shrink as under G alone */
    gauss_pass(rs, g1, m, ker, w, norm);
    gauss_pass(g1, g2, m, ker, w, norm);
    double per = 0;
    for (size_t k = 0; k < m; k++) {
        size_t l = (k + 1) % m;
        per += hypot((2 * g1[2 * l] - g2[2 * l]) - (2 * g1[2 * k] - g2[2 * k]),
                     (2 * g1[2 * l + 1] - g2[2 * l + 1]) - (2 * g1[2 * k + 1] - g2[2 * k + 1]));
    }
    free(rs);
    free(ker);
    return per;
}

/* Clips the closed polygon p (n points, x z pairs, room for 2n) to the side of the line
 * through a and b that holds c (Sutherland-Hodgman); returns the new count. */
static uint32_t clip_half(double *p, uint32_t n, double *tmp, const double a[2],
                          const double b[2], const double c[2], uint32_t *removed)
{
    double nx = -(b[1] - a[1]), nz = b[0] - a[0];
    double sc = nx * (c[0] - a[0]) + nz * (c[1] - a[1]);
    if (sc < 0) {
        nx = -nx;
        nz = -nz;
    }
    uint32_t m = 0;
    for (uint32_t i = 0; i < n; i++) {
        const double *u = p + 2 * i, *v = p + 2 * ((i + 1) % n);
        double du = nx * (u[0] - a[0]) + nz * (u[1] - a[1]);
        double dv = nx * (v[0] - a[0]) + nz * (v[1] - a[1]);
        if (du >= 0) {
            tmp[2 * m] = u[0];
            tmp[2 * m + 1] = u[1];
            m++;
        } else
            (*removed)++;
        if ((du >= 0) != (dv >= 0)) {
            double t = du / (du - dv);
            tmp[2 * m] = u[0] + t * (v[0] - u[0]);
            tmp[2 * m + 1] = u[1] + t * (v[1] - u[1]);
            m++;
        }
    }
    memcpy(p, tmp, 2 * (size_t)m * sizeof *p);
    return m;
}

/* Whether c lies inside the polygon of p's points i, i+1, ..., j (cyclically, n points) closed
 * by the chord j -> i. */
static int inside_arc(const double *p, uint32_t n, uint32_t i, uint32_t j, const double c[2])
{
    int in = 0;
    for (uint32_t q = i;; q = (q + 1) % n) {
        const double *a = p + 2 * q, *b = p + 2 * (q == j ? i : (q + 1) % n);
        if ((a[1] > c[1]) != (b[1] > c[1]) &&
            c[0] < a[0] + (c[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]))
            in = !in;
        if (q == j)
            break;
    }
    return in;
}

/* The arm's neck: the shortest chord p_i p_j of the loop p (n points) that separates the loop's
 * point k farthest beyond the armpit line a b from the centre c (the arc without k, closed by
 * the chord, holds c: not a chord across the mouth of a gap between arm and torso), whose
 * ends lie within |a - b| of that line and whose two arcs are each at least twice its length
 * (so not a pair of neighbours). The loop becomes that arc plus the chord. Returns
 * the new count, n when nothing lies beyond the line, 0 when no chord qualifies. arc: n + 1. */
static uint32_t cut_neck(double *p, uint32_t n, double *tmp, double *arc, const double a[2],
                         const double b[2], const double c[2])
{
    double nx = -(b[1] - a[1]), nz = b[0] - a[0], len = hypot(nx, nz);
    if (!(len > 0))
        return 0;
    nx /= len;
    nz /= len;
    if (nx * (c[0] - a[0]) + nz * (c[1] - a[1]) < 0) {
        nx = -nx;
        nz = -nz;
    }
    uint32_t k = 0;
    double dk = INFINITY;
    arc[0] = 0;
    for (uint32_t i = 0; i < n; i++) {
        double d = nx * (p[2 * i] - a[0]) + nz * (p[2 * i + 1] - a[1]);
        if (d < dk) {
            dk = d;
            k = i;
        }
        arc[i + 1] = arc[i] + hypot(p[2 * ((i + 1) % n)] - p[2 * i],
                                    p[2 * ((i + 1) % n) + 1] - p[2 * i + 1]);
    }
    if (dk >= 0)
        return n;
    const double per = arc[n];
    double best = INFINITY;
    uint32_t bi = 0, bj = 0;
    for (uint32_t i = 0; i < n; i++) {
        const double *u = p + 2 * i;
        if (fabs(nx * (u[0] - a[0]) + nz * (u[1] - a[1])) > len)
            continue;
        for (uint32_t j = i + 1; j < n; j++) {
            const double *v = p + 2 * j;
            double d = hypot(v[0] - u[0], v[1] - u[1]), a1 = arc[j] - arc[i];
            if (d >= best || a1 < 2 * d || per - a1 < 2 * d ||
                fabs(nx * (v[0] - a[0]) + nz * (v[1] - a[1])) > len)
                continue;
            int k_in = i <= k && k <= j;
            if (!(k_in ? inside_arc(p, n, j, i, c) : inside_arc(p, n, i, j, c)))
                continue;
            best = d;
            bi = i;
            bj = j;
        }
    }
    if (!isfinite(best))
        return 0;
    /* keep the arc without k: j .. n-1, 0 .. i when k is between i and j, else i .. j */
    uint32_t m = 0;
    if (bi <= k && k <= bj) {
        for (uint32_t q = bj; q != bi; q = (q + 1) % n)
            memcpy(tmp + 2 * m++, p + 2 * q, 2 * sizeof *p);
        memcpy(tmp + 2 * m++, p + 2 * bi, 2 * sizeof *p);
    } else
        for (uint32_t q = bi; q <= bj; q++)
            memcpy(tmp + 2 * m++, p + 2 * q, 2 * sizeof *p);
    memcpy(p, tmp, 2 * (size_t)m * sizeof *p);
    return m;
}

hk_status hkp_section_girth(const double *pos, const uint32_t *tris, uint32_t nt, double h,
                            double cx, double sigma, hkp_girth *out)
{
    return hkp_section_girth_cut(pos, tris, nt, h, cx, sigma, NULL, 0, out);
}

hk_status hkp_section_girth_cut(const double *pos, const uint32_t *tris, uint32_t nt, double h,
                                double cx, double sigma, const double (*cuts)[4], uint32_t ncuts,
                                hkp_girth *out)
{
    memset(out, 0, sizeof *out);
    out->height = h;
    /* A vertex on the plane counts as above, so every crossed edge has one end strictly below:
     * each crossed triangle has exactly two crossed edges and the points are edge-keyed. */
    uint32_t nseg = 0;
    for (uint32_t t = 0; t < nt; t++) {
        int above = 0;
        for (int c = 0; c < 3; c++)
            above += pos[3 * tris[3 * t + c] + 1] >= h;
        nseg += above == 1 || above == 2;
    }
    if (!nseg)
        return HK_OK;
    hkp_u64map map;
    if (hkp_u64map_init(&map, 2 * (size_t)nseg))
        return HK_ERR_NOMEM;
    double *pt = malloc(sizeof(double) * 2 * 2 * nseg);
    uint32_t *nb = malloc(sizeof(uint32_t) * 2 * 2 * nseg); /* two neighbours per point */
    uint32_t *deg = calloc(2 * (size_t)nseg, sizeof(uint32_t));
    uint32_t *loop = malloc(sizeof(uint32_t) * 2 * nseg);
    /* the chosen loop (up to 2 nseg points); each of the (at most two) cuts can double it */
    size_t cap = 2 * (size_t)nseg * (ncuts ? 4 : 1) + 4;
    double *hp = malloc(sizeof(double) * 2 * cap);
    double *tmp = malloc(sizeof(double) * 2 * cap);
    double *arc = malloc(sizeof(double) * (cap + 1));
    double *hull = malloc(sizeof(double) * 2 * (2 * cap + 1));
    uint8_t *seen = calloc(2 * (size_t)nseg, 1);
    hk_status rc = HK_ERR_NOMEM;
    uint32_t best_n = 0;
    if (!pt || !nb || !deg || !loop || !hp || !tmp || !arc || !hull || !seen)
        goto done;
    uint32_t np = 0;
    double zmin = INFINITY, zmax = -INFINITY;
    for (uint32_t t = 0; t < nt; t++) {
        uint32_t ends[2], ne = 0;
        for (int c = 0; c < 3; c++) {
            uint32_t a = tris[3 * t + c], b = tris[3 * t + (c + 1) % 3];
            const double *pa = pos + 3 * a, *pb = pos + 3 * b;
            if ((pa[1] >= h) == (pb[1] >= h))
                continue;
            uint64_t key = a < b ? ((uint64_t)a << 32 | b) : ((uint64_t)b << 32 | a);
            uint32_t id = hkp_u64map_put(&map, key, np);
            if (id == HK_TOPO_NONE)
                goto done;
            if (id == np) {
                double s = (h - pa[1]) / (pb[1] - pa[1]);
                pt[2 * np] = pa[0] + s * (pb[0] - pa[0]);
                pt[2 * np + 1] = pa[2] + s * (pb[2] - pa[2]);
                np++;
            }
            ends[ne++] = id;
        }
        if (ne != 2)
            continue;
        for (int e = 0; e < 2; e++) {
            uint32_t p = ends[e], q = ends[1 - e];
            if (deg[p] < 2)
                nb[2 * p + deg[p]] = q;
            deg[p]++; /* > 2: a non-manifold edge; its chains are left open */
        }
        const double *a = pt + 2 * ends[0], *b = pt + 2 * ends[1];
        if ((a[0] - cx) * (b[0] - cx) <= 0 && a[0] != b[0]) {
            double z = a[1] + (cx - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
            zmin = fmin(zmin, z);
            zmax = fmax(zmax, z);
        }
    }
    rc = HK_OK;
    int centred = zmin <= zmax; /* else no loop can hold the centre; loops are still counted */
    double cz = centred ? 0.5 * (zmin + zmax) : 0, best = -1;
    for (uint32_t s = 0; s < np; s++) {
        if (seen[s])
            continue;
        uint32_t n = 0, prev = HK_TOPO_NONE, cur = s;
        int closed = 0, bad = 0;
        for (;;) {
            seen[cur] = 1;
            loop[n++] = cur;
            if (deg[cur] != 2)
                bad = 1;
            uint32_t next = HK_TOPO_NONE;
            for (uint32_t k = 0; k < deg[cur] && k < 2; k++)
                if (nb[2 * cur + k] != prev) {
                    next = nb[2 * cur + k];
                    break;
                }
            if (next == HK_TOPO_NONE && deg[cur] == 2)
                next = prev; /* a two-point loop */
            if (next == s) {
                closed = 1;
                break;
            }
            if (next == HK_TOPO_NONE || seen[next])
                break;
            prev = cur;
            cur = next;
        }
        if (!closed || bad) {
            out->open++;
            continue;
        }
        out->loops++;
        double per = 0, area2 = 0;
        int inside = 0;
        for (uint32_t i = 0; i < n; i++) {
            const double *a = pt + 2 * loop[i], *b = pt + 2 * loop[(i + 1) % n];
            per += hypot(b[0] - a[0], b[1] - a[1]);
            area2 += a[0] * b[1] - b[0] * a[1];
            if ((a[1] > cz) != (b[1] > cz) &&
                cx < a[0] + (cz - a[1]) / (b[1] - a[1]) * (b[0] - a[0]))
                inside = !inside;
        }
        double area = 0.5 * fabs(area2);
        if (!centred || !inside || area <= best)
            continue;
        best = area;
        for (uint32_t i = 0; i < n; i++)
            memcpy(hp + 2 * i, pt + 2 * loop[i], 2 * sizeof(double));
        best_n = n;
    }
    if (best_n) {
        uint32_t n = best_n;
        const double c[2] = {cx, cz};
        /* cuts (an arm fused to the torso): at the arm's neck by that armpit line, else only
         * the torso's side of the line */
        for (uint32_t k = 0; k < ncuts && k < 2 && n >= 3; k++) {
            uint32_t n2 = cut_neck(hp, n, tmp, arc, cuts[k], cuts[k] + 2, c);
            if (n2 == n)
                continue; /* nothing beyond the line */
            out->cut++;
            if (n2) {
                out->neck++;
                n = n2;
            } else {
                uint32_t removed = 0;
                n = clip_half(hp, n, tmp, cuts[k], cuts[k] + 2, c, &removed);
            }
        }
        if (n >= 3) {
            double per = 0, area2 = 0;
            for (uint32_t i = 0; i < n; i++) {
                const double *a = hp + 2 * i, *b = hp + 2 * ((i + 1) % n);
                per += hypot(b[0] - a[0], b[1] - a[1]);
                area2 += a[0] * b[1] - b[0] * a[1];
            }
            out->ok = 1;
            out->loop_exact = out->loop = per;
            if (sigma > 0) {
                out->loop = hkp_smoothed_perimeter(hp, n, sigma);
                if (isnan(out->loop)) {
                    rc = HK_ERR_NOMEM;
                    goto done;
                }
            }
            out->area = 0.5 * fabs(area2);
            out->xmin = INFINITY;
            out->xmax = -INFINITY;
            for (uint32_t i = 0; i < n; i++) {
                out->xmin = fmin(out->xmin, hp[2 * i]);
                out->xmax = fmax(out->xmax, hp[2 * i]);
            }
            out->hull = hull_perimeter(hp, n, hull);
        }
    }
done:
    hkp_u64map_free(&map);
    free(pt);
    free(nb);
    free(deg);
    free(loop);
    free(hp);
    free(tmp);
    free(arc);
    free(hull);
    free(seen);
    return rc;
}

static const double *find(const hk_landmarks *lm, const char *name)
{
    for (uint32_t i = 0; lm && i < lm->count; i++)
        if ((lm->items[i].flags & HK_LANDMARK_PRESENT) && !strcmp(lm->items[i].name, name))
            return lm->items[i].point;
    return NULL;
}

/* Mean height and x of a right / left pair (either one alone when the other is absent). */
static int pair(const hk_landmarks *lm, const char *rt, const char *lt, double *y, double *x)
{
    const double *a = find(lm, rt), *b = find(lm, lt);
    if (!a && !b)
        return 0;
    if (!a || !b) {
        const double *p = a ? a : b;
        *y = p[1];
        *x = p[0];
        return 1;
    }
    *y = 0.5 * (a[1] + b[1]);
    *x = 0.5 * (a[0] + b[0]);
    return 2;
}

static hk_status girth(const hk_mesh *m, double h, double cx, double sigma, hkp_girth *g)
{
    return hkp_section_girth(m->positions, m->triangles, m->triangle_count, h, cx, sigma, g);
}

hk_status hkp_anthro_compute(const hk_mesh *m, const hk_landmarks *lm, double loop_sigma,
                             hkp_anthro_result *r, hkp_diag *diag)
{
    memset(r, 0, sizeof *r);
    r->arm_length[0] = r->arm_length[1] = r->crotch_height = NAN;
    if (!m || !m->triangle_count)
        return hkp_fail(diag, HK_ERR_INPUT, "the mesh has no triangles");
    r->floor_y = INFINITY;
    r->top_y = -INFINITY;
    for (uint32_t t = 0; t < m->triangle_count; t++) {
        const double *p[3];
        for (int c = 0; c < 3; c++) {
            uint32_t v = m->triangles[3 * t + c];
            if (v >= m->vertex_count)
                return hkp_fail(diag, HK_ERR_INPUT,
                                "triangle %u corner %d references vertex %u, past the end (%u "
                                "vertices)",
                                t, c, v, m->vertex_count);
            p[c] = m->positions + 3 * (size_t)v;
            if (!isfinite(p[c][0]) || !isfinite(p[c][1]) || !isfinite(p[c][2]))
                return hkp_fail(diag, HK_ERR_INPUT, "vertex %u has a non-finite coordinate", v);
            r->floor_y = fmin(r->floor_y, p[c][1]);
            r->top_y = fmax(r->top_y, p[c][1]);
        }
        static const double o[3] = {0, 0, 0};
        r->volume += hkp_tet_volume(o, p[0], p[1], p[2]);
        r->area += hkp_tri_area(p[0], p[1], p[2]);
    }
    r->stature = r->top_y - r->floor_y;
    double h, x;
    if (pair(lm, "Rt. Thelion/Bustpoint", "Lt. Thelion/Bustpoint", &h, &x) &&
        girth(m, h, x, loop_sigma, &r->chest))
        return HK_ERR_NOMEM;
    /* At the bust points the torso is narrower than the shoulders; a loop wider than the
     * acromions has an arm in it. */
    const double *ar = find(lm, "Rt. Acromion"), *al = find(lm, "Lt. Acromion");
    if (r->chest.ok && ar && al)
        r->chest_wide = r->chest.xmin < fmin(ar[0], al[0]) || r->chest.xmax > fmax(ar[0], al[0]);
    /* Then keep the torso's side of each armpit line (Axilla Ant. to Axilla Post. of a side,
     * projected on the plane): the tape passes under the arm there. */
    if (r->chest_wide) {
        static const char *const ax[2][2] = {{"Rt. Axilla, Ant.", "Rt. Axilla, Post."},
                                             {"Lt. Axilla, Ant.", "Lt. Axilla, Post."}};
        double cuts[2][4];
        uint32_t nc = 0;
        /* only the side whose arm is in the loop (x is the body's left) */
        const int wide[2] = {r->chest.xmin < ar[0], r->chest.xmax > al[0]};
        for (int s = 0; s < 2; s++) {
            const double *a = find(lm, ax[s][0]), *b = find(lm, ax[s][1]);
            if (wide[s] && a && b && (a[0] != b[0] || a[2] != b[2])) {
                const double c[4] = {a[0], a[2], b[0], b[2]};
                memcpy(cuts[nc++], c, sizeof c);
            }
        }
        if (nc) {
            hkp_girth cut;
            if (hkp_section_girth_cut(m->positions, m->triangles, m->triangle_count, h, x,
                                      loop_sigma, (const double (*)[4])cuts, nc, &cut))
                return HK_ERR_NOMEM;
            if (cut.ok) {
                r->chest = cut;
                r->chest_arm_cut = cut.cut ? (int)nc : 0;
            }
        }
    }
    const double *w = find(lm, "Waist, Preferred, Post.");
    if (w) {
        r->waist_from_preferred = 1;
        if (girth(m, w[1], w[0], loop_sigma, &r->waist))
            return HK_ERR_NOMEM;
    } else {
        double hr, xr, hi, xi;
        if (pair(lm, "Rt. 10th Rib", "Lt. 10th Rib", &hr, &xr) &&
            pair(lm, "Rt. Iliocristale", "Lt. Iliocristale", &hi, &xi) &&
            girth(m, 0.5 * (hr + hi), 0.5 * (xr + xi), loop_sigma, &r->waist))
            return HK_ERR_NOMEM;
    }
    if (pair(lm, "Rt. Trochanterion", "Lt. Trochanterion", &h, &x) && girth(m, h, x, loop_sigma, &r->hip))
        return HK_ERR_NOMEM;
    static const char *const arm[2][3] = {
        {"Rt. Acromion", "Rt. Radiale", "Rt. Radial Styloid"},
        {"Lt. Acromion", "Lt. Radiale", "Lt. Radial Styloid"}};
    for (int s = 0; s < 2; s++) {
        const double *a = find(lm, arm[s][0]), *b = find(lm, arm[s][1]), *c = find(lm, arm[s][2]);
        if (a && b && c)
            r->arm_length[s] = hkp_v3_dist(a, b) + hkp_v3_dist(b, c);
    }
    const double *cr = find(lm, "Crotch");
    if (cr)
        r->crotch_height = cr[1] - r->floor_y;
    return HK_OK;
}
