/* skeleton.landmarks: joint centres from a TSV rule file (see data/joints_default.tsv for the
 * format), then a check that every joint lies inside the body. */
#include "hk_hanim.h"

#include "hk_caesar.h"
#include "hk_geom.h"
#include "hk_spatial.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static void hkp_trim(char *s)
{
    size_t n = strlen(s);
    while (n && isspace((unsigned char)s[n - 1]))
        s[--n] = 0;
    size_t k = 0;
    while (s[k] && isspace((unsigned char)s[k]))
        k++;
    if (k)
        memmove(s, s + k, n - k + 1);
}

static int hkp_parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    if (end == s || errno || !isfinite(*v))
        return -1;
    while (isspace((unsigned char)*end))
        end++;
    return *end ? -1 : 0;
}

/* A point name: "@joint" or a landmark (canonical, or a spelling hkp_caesar_match accepts). */
static int hkp_parse_point(char *s, hkp_rule_term *t, const char *src, int line, hkp_diag *diag)
{
    hkp_trim(s);
    if (s[0] == '@') {
        if (hkp_hanim_joint_index(s + 1) < 0) {
            hkp_errf(diag, "%s:%d: '%s' is not a joint skeleton.landmarks estimates", src,
                     line, s);
            return -1;
        }
        t->is_joint = 1;
        snprintf(t->name, sizeof t->name, "%s", s + 1);
        return 0;
    }
    int idx = hkp_caesar_match(s);
    if (idx < 0) {
        hkp_errf(diag, "%s:%d: '%s' is not a CAESAR landmark name (expected e.g. 'Lt. ASIS')",
                 src, line, s);
        return -1;
    }
    t->is_joint = 0;
    snprintf(t->name, sizeof t->name, "%s", hkp_caesar_landmark_names[idx]);
    return 0;
}

hk_status hkp_rules_parse(const char *text, const char *source, hkp_rules *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    snprintf(out->source, sizeof out->source, "%s", source);
    uint32_t cap = 16;
    out->rules = malloc(cap * sizeof *out->rules);
    if (!out->rules) {
        hkp_errf(diag, "out of memory");
        return HK_ERR_INPUT;
    }
    int line = 0;
    const char *p = text;
    while (*p) {
        line++;
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) : strlen(p);
        char buf[1024];
        if (len >= sizeof buf) {
            hkp_errf(diag, "%s:%d: line longer than %zu characters", source, line,
                     sizeof buf - 1);
            goto fail;
        }
        memcpy(buf, p, len);
        buf[len] = 0;
        p = eol ? eol + 1 : p + len;
        if (len && buf[len - 1] == '\r')
            buf[--len] = 0;
        char probe[1024];
        snprintf(probe, sizeof probe, "%s", buf);
        hkp_trim(probe);
        if (!probe[0] || probe[0] == '#' || !strncmp(buf, "joint\t", 6))
            continue;
        char *col[7];
        int nc = 0;
        char *c = buf;
        while (nc < 7) {
            col[nc++] = c;
            char *tab = strchr(c, '\t');
            if (!tab)
                break;
            *tab = 0;
            c = tab + 1;
        }
        if (nc != 6) {
            hkp_errf(diag, "%s:%d: expected 6 tab-separated columns (joint, landmarks, scale, lat, "
                     "up, ant), found %d",
                     source, line, nc);
            goto fail;
        }
        if (out->count == cap) {
            cap *= 2;
            hkp_rule *nr = realloc(out->rules, cap * sizeof *nr);
            if (!nr) {
                hkp_errf(diag, "out of memory");
                goto fail;
            }
            out->rules = nr;
        }
        hkp_rule *r = &out->rules[out->count];
        memset(r, 0, sizeof *r);
        r->line = line;
        hkp_trim(col[0]);
        if (hkp_hanim_joint_index(col[0]) < 0) {
            hkp_errf(diag, "%s:%d: '%s' is not a joint skeleton.landmarks estimates", source,
                     line, col[0]);
            goto fail;
        }
        /* A known joint name fits; copying by length says so to GCC's -Wformat-truncation. */
        size_t jlen = strlen(col[0]);
        if (jlen >= sizeof r->joint) {
            hkp_errf(diag, "%s:%d: joint name too long", source, line);
            goto fail;
        }
        memcpy(r->joint, col[0], jlen + 1);
        /* terms "w Name + w Name" */
        char *s = col[1];
        double wsum = 0;
        while (s) {
            char *plus = strstr(s, " + ");
            if (plus)
                *plus = 0;
            hkp_trim(s);
            char *sp = s;
            while (*sp && !isspace((unsigned char)*sp))
                sp++;
            if (!*sp) {
                hkp_errf(diag, "%s:%d: term '%s': expected 'weight name'", source, line, s);
                goto fail;
            }
            *sp = 0;
            if (r->term_count == HK_RULE_MAX_TERMS) {
                hkp_errf(diag, "%s:%d: more than %d terms", source, line, HK_RULE_MAX_TERMS);
                goto fail;
            }
            hkp_rule_term *t = &r->terms[r->term_count];
            if (hkp_parse_double(s, &t->w)) {
                hkp_errf(diag, "%s:%d: term weight '%s' is not a number", source, line, s);
                goto fail;
            }
            if (hkp_parse_point(sp + 1, t, source, line, diag))
                goto fail;
            wsum += t->w;
            r->term_count++;
            s = plus ? plus + 3 : NULL;
        }
        if (fabs(wsum - 1.0) > 1e-3) {
            hkp_errf(diag, "%s:%d: the weights of '%s' sum to %g, expected 1", source, line,
                     r->joint, wsum);
            goto fail;
        }
        hkp_trim(col[2]);
        char *bar = strchr(col[2], '|');
        if (!strcmp(col[2], "stature")) {
            r->scale_kind = 1;
        } else if (bar) {
            *bar = 0;
            r->scale_kind = 2;
            if (hkp_parse_point(col[2], &r->scale_a, source, line, diag) ||
                hkp_parse_point(bar + 1, &r->scale_b, source, line, diag))
                goto fail;
        } else if (hkp_parse_double(col[2], &r->scale_value) == 0 && r->scale_value > 0) {
            r->scale_kind = 0;
        } else {
            hkp_errf(diag, "%s:%d: scale '%s': expected 'stature', a positive number (metres) or "
                     "'A | B'",
                     source, line, col[2]);
            goto fail;
        }
        for (int k = 0; k < 3; k++) {
            hkp_trim(col[3 + k]);
            if (hkp_parse_double(col[3 + k], &r->off[k])) {
                static const char *const what[3] = {"lat", "up", "ant"};
                hkp_errf(diag, "%s:%d: %s offset '%s' is not a number", source, line,
                         what[k], col[3 + k]);
                goto fail;
            }
        }
        out->count++;
    }
    if (!out->count) {
        hkp_errf(diag, "%s: no rules", source);
        goto fail;
    }
    return HK_OK;
fail:
    hkp_rules_free(out);
    return HK_ERR_INPUT;
}

void hkp_rules_free(hkp_rules *r)
{
    free(r->rules);
    r->rules = NULL;
    r->count = 0;
}

typedef struct hkp_eval {
    const double *lm[HK_CAESAR_LANDMARK_COUNT];
    int have_joint[HK_HANIM_MAX_JOINTS];
    double joint[HK_HANIM_MAX_JOINTS][3];
} hkp_eval;

static const double *hkp_eval_point(const hkp_eval *e, const hkp_rule_term *t)
{
    if (t->is_joint) {
        int j = hkp_hanim_joint_index(t->name);
        return j >= 0 && e->have_joint[j] ? e->joint[j] : NULL;
    }
    int i = hkp_caesar_landmark_index(t->name);
    return i >= 0 ? e->lm[i] : NULL;
}

double hkp_winding_number(const double *positions, const uint32_t *tris, uint32_t tri_count,
                         const double q[3])
{
    /* Van Oosterom-Strackee solid angle per triangle. */
    double total = 0;
    for (uint32_t t = 0; t < tri_count; t++) {
        double a[3], b[3], c[3];
        hkp_v3_sub(a, positions + 3 * (size_t)tris[3 * t], q);
        hkp_v3_sub(b, positions + 3 * (size_t)tris[3 * t + 1], q);
        hkp_v3_sub(c, positions + 3 * (size_t)tris[3 * t + 2], q);
        double la = hkp_v3_len(a), lb = hkp_v3_len(b), lc = hkp_v3_len(c);
        double bc[3];
        hkp_v3_cross(bc, b, c);
        double num = hkp_v3_dot(a, bc);
        double den = la * lb * lc + hkp_v3_dot(a, b) * lc + hkp_v3_dot(a, c) * lb +
                     hkp_v3_dot(b, c) * la;
        total += 2.0 * atan2(num, den);
    }
    return total / (4.0 * M_PI);
}

/* Moeller-Trumbore: does the ray q + t d (t > 0) cross triangle abc? */
static int hkp_ray_hits(const double q[3], const double d[3], const double *a, const double *b,
                       const double *c)
{
    double e1[3], e2[3], pv[3], tv[3], qv[3];
    hkp_v3_sub(e1, b, a);
    hkp_v3_sub(e2, c, a);
    hkp_v3_cross(pv, d, e2);
    double det = hkp_v3_dot(e1, pv);
    if (fabs(det) < 1e-15)
        return 0;
    double inv = 1.0 / det;
    hkp_v3_sub(tv, q, a);
    double u = hkp_v3_dot(tv, pv) * inv;
    if (u < 0 || u > 1)
        return 0;
    hkp_v3_cross(qv, tv, e1);
    double v = hkp_v3_dot(d, qv) * inv;
    if (v < 0 || u + v > 1)
        return 0;
    return hkp_v3_dot(e2, qv) * inv > 0;
}

/* Ray parity in 14 directions, majority vote: a hole (sole, crotch) spoils only the rays that
 * leave through it, where the winding number drops for every direction at once. */
static int hkp_ray_parity_inside(const double *pos, const uint32_t *tris, uint32_t tri_count,
                                const double q[3])
{
    static const double dirs[14][3] = {
        {1, 0.013, 0.007},  {-1, 0.011, 0.005}, {0.009, 1, 0.012}, {0.006, -1, 0.01},
        {0.01, 0.008, 1},   {0.012, 0.007, -1}, {1, 1, 1},         {-1, 1, 1},
        {1, -1, 1},         {1, 1, -1},         {-1, -1, 1},       {-1, 1, -1},
        {1, -1, -1},        {-1, -1, -1}};
    int odd = 0;
    for (int k = 0; k < 14; k++) {
        uint32_t hits = 0;
        for (uint32_t t = 0; t < tri_count; t++)
            hits += (uint32_t)hkp_ray_hits(q, dirs[k], pos + 3 * (size_t)tris[3 * t],
                                          pos + 3 * (size_t)tris[3 * t + 1],
                                          pos + 3 * (size_t)tris[3 * t + 2]);
        odd += (int)(hits & 1u);
    }
    return odd > 7;
}

hk_status hkp_skeleton_from_rules(const hkp_rules *rules, const hk_landmark *lm, uint32_t lm_count,
                           const double *positions, uint32_t vertex_count,
                           const uint32_t *tris, uint32_t tri_count, const hkp_skel_params *p,
                           hkp_skel *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    hkp_eval e;
    memset(&e, 0, sizeof e);
    double top = -INFINITY;
    for (uint32_t i = 0; i < lm_count; i++) {
        if (!(lm[i].flags & HK_LANDMARK_PRESENT))
            continue;
        int k = hkp_caesar_landmark_index(lm[i].name);
        if (k >= 0 && !e.lm[k])
            e.lm[k] = lm[i].point;
        if (lm[i].point[1] > top)
            top = lm[i].point[1];
    }
    for (uint32_t v = 0; v < vertex_count; v++)
        if (positions[3 * (size_t)v + 1] > top)
            top = positions[3 * (size_t)v + 1];
    if (!isfinite(top) || top <= 0) {
        hkp_errf(diag, "cannot measure the stature: no mesh vertex or landmark above the "
                         "floor (is the body in the H-Anim frame? run orient.landmarks first)");
        return HK_ERR_FAILED;
    }
    out->stature = top;
    int used_line[HK_HANIM_MAX_JOINTS] = {0};
    int first_line[HK_HANIM_MAX_JOINTS] = {0};
    for (uint32_t r = 0; r < rules->count; r++) {
        const hkp_rule *ru = &rules->rules[r];
        int j = hkp_hanim_joint_index(ru->joint);
        if (!first_line[j])
            first_line[j] = ru->line;
        if (e.have_joint[j] || (hkp_hanim_joints[j].loa >= 2 && !p->loa2))
            continue;
        const double *pts[HK_RULE_MAX_TERMS];
        int ok = 1;
        for (uint32_t k = 0; k < ru->term_count && ok; k++)
            ok = (pts[k] = hkp_eval_point(&e, &ru->terms[k])) != NULL;
        if (!ok)
            continue;
        double s = ru->scale_value;
        if (ru->scale_kind == 1) {
            s = out->stature;
        } else if (ru->scale_kind == 2) {
            const double *a = hkp_eval_point(&e, &ru->scale_a), *b = hkp_eval_point(&e, &ru->scale_b);
            if (!a || !b)
                continue;
            s = hkp_v3_dist(a, b);
        }
        double c[3] = {0, 0, 0};
        for (uint32_t k = 0; k < ru->term_count; k++)
            hkp_v3_madd(c, c, pts[k], ru->terms[k].w);
        double lat = ru->joint[0] == 'r' && ru->joint[1] == '_' ? -1.0 : 1.0;
        c[0] += lat * ru->off[0] * s;
        c[1] += ru->off[1] * s;
        c[2] += ru->off[2] * s;
        hkp_v3_copy(e.joint[j], c);
        e.have_joint[j] = 1;
        used_line[j] = ru->line;
    }
    for (int j = 0; j < HK_HANIM_MAX_JOINTS; j++) {
        if (hkp_hanim_joints[j].loa <= 1 && !e.have_joint[j]) {
            if (!first_line[j])
                hkp_errf(diag, "%s: no rule for joint '%s'", rules->source,
                         hkp_hanim_joints[j].name);
            else
                hkp_errf(diag, "%s: every rule for joint '%s' (first at line %d) needs a landmark "
                         "this body lacks",
                         rules->source, hkp_hanim_joints[j].name, first_line[j]);
            return HK_ERR_FAILED;
        }
    }
    /* The skeleton in table order (parents first); absent LOA-2 joints are skipped and their
     * children attach to the nearest present ancestor. */
    int out_index[HK_HANIM_MAX_JOINTS];
    int any2 = 0;
    for (int j = 0; j < HK_HANIM_MAX_JOINTS; j++) {
        out_index[j] = -1;
        if (!e.have_joint[j])
            continue;
        hkp_skel_joint *o = &out->joints[out->count];
        snprintf(o->name, sizeof o->name, "%s", hkp_hanim_joints[j].name);
        int par = hkp_hanim_joints[j].parent;
        while (par >= 0 && out_index[par] < 0)
            par = hkp_hanim_joints[par].parent;
        o->parent = par >= 0 ? out_index[par] : -1;
        o->table = j;
        hkp_v3_copy(o->center, e.joint[j]);
        o->rule_line = used_line[j];
        o->fallback = used_line[j] != first_line[j];
        out->fallbacks += (uint32_t)o->fallback;
        if (hkp_hanim_joints[j].loa >= 2)
            any2 = 1;
        out_index[j] = (int)out->count++;
    }
    out->loa = any2 ? 2 : 1;
    /* Inside check: the scan is open, so the winding number is only roughly 1 inside; 0.5 is
     * the parity threshold. A joint outside moves to just beneath its closest surface point. */
    if (tri_count) {
        hkp_tri_index *ix = hkp_tri_index_build(positions, vertex_count, tris, tri_count);
        if (!ix) {
            hkp_errf(diag, "out of memory for the triangle index");
            return HK_ERR_FAILED;
        }
        for (uint32_t j = 0; j < out->count; j++) {
            hkp_skel_joint *o = &out->joints[j];
            if (hkp_winding_number(positions, tris, tri_count, o->center) >= 0.5 ||
                hkp_ray_parity_inside(positions, tris, tri_count, o->center))
                continue;
            hkp_closest cl;
            if (!hkp_tri_index_closest(ix, o->center, INFINITY, &cl))
                continue;
            const uint32_t *t = tris + 3 * (size_t)cl.triangle;
            double nrm[3];
            hkp_tri_normal(nrm, positions + 3 * (size_t)t[0], positions + 3 * (size_t)t[1],
                          positions + 3 * (size_t)t[2]);
            double target[3];
            hkp_v3_madd(target, cl.point, nrm, -p->inside_margin);
            o->pushed = hkp_v3_dist(target, o->center);
            hkp_v3_copy(o->center, target);
            out->pushed_count++;
            if (o->pushed > out->pushed_max)
                out->pushed_max = o->pushed;
        }
        hkp_tri_index_free(ix);
    }
    return HK_OK;
}

int hkp_reference_joints_read(const char *path, char (*names)[HK_NAME_MAX], double (*points)[3],
                             int *loa, int cap, hkp_diag *diag)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        hkp_errf(diag, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    char line[1024];
    int count = 0, ln = 0;
    while (fgets(line, sizeof line, f)) {
        ln++;
        if (line[0] == '#' || line[0] == '\n' || line[0] == '\r' || !strncmp(line, "name\t", 5))
            continue;
        char name[HK_NAME_MAX];
        double x, y, z;
        int l = 1;
        int got = sscanf(line, "%63s %lf %lf %lf %d", name, &x, &y, &z, &l);
        if (got < 4) {
            hkp_errf(diag, "%s:%d: expected 'name x y z [loa ...]'", path, ln);
            fclose(f);
            return -1;
        }
        if (count < cap) {
            snprintf(names[count], HK_NAME_MAX, "%s", name);
            hkp_v3_set(points[count], x, y, z);
            loa[count] = got >= 5 ? l : 1;
            count++;
        }
    }
    fclose(f);
    return count;
}
