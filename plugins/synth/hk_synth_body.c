#include "hk_synth_body.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hk_isosurface.h"
#include "hk_mesh_topo.h"
#include "hk_normals.h"

#define PI 3.14159265358979323846
#define MAX_PRIMS 96
#define LOFT_LEVELS 10

/* ------------------------------------------------------------------------------------------
 * Small helpers
 * ---------------------------------------------------------------------------------------- */

typedef struct rng {
    uint64_t s;
} rng;

static uint64_t rng_next(rng *r)
{
    /* splitmix64: tiny, good enough, and the same on every platform */
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static double rng_uniform(rng *r) /* [0,1) */
{
    return (double)(rng_next(r) >> 11) * (1.0 / 9007199254740992.0);
}

/* Approximately N(0,1) from the sum of 4 uniforms: only + and *, so bit-identical everywhere. */
static double rng_gauss(rng *r)
{
    double s = rng_uniform(r) + rng_uniform(r) + rng_uniform(r) + rng_uniform(r);
    return (s - 2.0) * 1.7320508075688772;
}

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double len3(const double *a)
{
    return sqrt(dot3(a, a));
}

static void set3(double *o, double x, double y, double z)
{
    o[0] = x;
    o[1] = y;
    o[2] = z;
}

static void norm3(double *a)
{
    double l = len3(a);
    if (l > 0) {
        a[0] /= l;
        a[1] /= l;
        a[2] /= l;
    }
}

static void cross3(const double *a, const double *b, double *o)
{
    double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2],
           z = a[0] * b[1] - a[1] * b[0];
    set3(o, x, y, z);
}

/* o = a + s*b */
static void madd3(double *o, const double *a, double s, const double *b)
{
    set3(o, a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]);
}

static double dist3(const double *a, const double *b)
{
    double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return len3(d);
}

/* Polynomial smooth minimum: blends within k, never above min(a,b). */
static double smin(double a, double b, double k)
{
    double h = k - fabs(a - b);
    if (h <= 0.0)
        return a < b ? a : b;
    h /= k;
    return (a < b ? a : b) - h * h * k * 0.25;
}

/* ------------------------------------------------------------------------------------------
 * Primitives
 * ---------------------------------------------------------------------------------------- */

enum prim_type { PR_LOFT, PR_CONE, PR_ELLIPSOID, PR_BOX };
enum part {
    PART_TORSO,
    PART_BREAST,
    PART_NECK,
    PART_HEAD,
    PART_FACE,
    PART_EAR,
    PART_ARM,
    PART_HAND,
    PART_LEG,
    PART_FOOT
};

typedef struct prim {
    int type, part;
    double k;                /* blend radius with everything before it */
    double a[3], b[3], ra, rb; /* cone a -> b, radii ra, rb */
    double u[3], len, sn, cs;  /* cone: unit axis, length, side slope */
    double c[3], ax[3][3], e[3], round; /* ellipsoid / box: centre, local axes, half sizes */
    double lo[3], hi[3];     /* bounding box */
} prim;

typedef struct model {
    prim p[MAX_PRIMS];
    int np;
    int nl; /* torso loft: elliptical cross sections at heights lz */
    double lz[LOFT_LEVELS], la[LOFT_LEVELS], lb[LOFT_LEVELS], lc[LOFT_LEVELS];
    double floor_contact; /* soles are flat at this height */
    /* skeleton and reference levels (body frame: floor z = 0, spine line y = 0) */
    double H, s;
    int female;
    double z_ankle, z_knee, z_hip, z_crotch, z_asis, z_navel, z_iliac, z_rib10, z_bust,
        z_axilla, z_sh, z_sst, z_c7, z_chin, z_gonion, z_tragion, z_sellion, z_nuchale;
    double sh[3], el[3], wr[3];  /* left shoulder, elbow, wrist joints */
    double ua[3], fa[3];          /* left upper-arm and forearm directions */
    double hand_a[3], hand_w[3], hand_n[3]; /* left hand: along, front, lateral */
    double arm_n[3], fa_n[3];     /* lateral normals of upper arm and forearm */
    double hip[3], knee[3], ankle[3];
    double foot_f[3], foot_side[3];
    double breast_c[3];
    double lm[HK_CAESAR_LANDMARK_COUNT][3]; /* on the implicit surface */
} model;

static void bbox_sphere(prim *q, const double *c, double r)
{
    for (int i = 0; i < 3; i++) {
        q->lo[i] = c[i] - r;
        q->hi[i] = c[i] + r;
    }
}

static prim *add_prim(model *m, int type, int part, double k)
{
    if (m->np >= MAX_PRIMS)
        return NULL;
    prim *q = &m->p[m->np++];
    memset(q, 0, sizeof *q);
    q->type = type;
    q->part = part;
    q->k = k;
    return q;
}

static void add_cone(model *m, int part, double k, const double *a, const double *b, double ra,
                     double rb)
{
    prim *q = add_prim(m, PR_CONE, part, k);
    if (!q)
        return;
    memcpy(q->a, a, sizeof q->a);
    memcpy(q->b, b, sizeof q->b);
    q->ra = ra;
    q->rb = rb;
    double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    q->len = len3(d);
    if (q->len < 1e-9) {
        set3(d, 0, 0, 1);
        q->len = 1e-9;
    }
    set3(q->u, d[0] / q->len, d[1] / q->len, d[2] / q->len);
    q->sn = clampd((ra - rb) / q->len, -0.99, 0.99);
    q->cs = sqrt(1.0 - q->sn * q->sn);
    double r = ra > rb ? ra : rb;
    for (int i = 0; i < 3; i++) {
        q->lo[i] = (a[i] < b[i] ? a[i] : b[i]) - r;
        q->hi[i] = (a[i] > b[i] ? a[i] : b[i]) + r;
    }
}

/* Ellipsoid or rounded box with local axes ax0, ax1 (ax2 = ax0 x ax1). NULL axes = world axes. */
static void add_oriented(model *m, int type, int part, double k, const double *c,
                         const double *ax0, const double *ax1, double e0, double e1, double e2,
                         double round)
{
    prim *q = add_prim(m, type, part, k);
    if (!q)
        return;
    memcpy(q->c, c, sizeof q->c);
    if (ax0 && ax1) {
        memcpy(q->ax[0], ax0, sizeof q->ax[0]);
        memcpy(q->ax[1], ax1, sizeof q->ax[1]);
        norm3(q->ax[0]);
        /* re-orthogonalise ax1 against ax0 */
        double d = dot3(q->ax[1], q->ax[0]);
        madd3(q->ax[1], q->ax[1], -d, q->ax[0]);
        norm3(q->ax[1]);
        cross3(q->ax[0], q->ax[1], q->ax[2]);
    } else {
        set3(q->ax[0], 1, 0, 0);
        set3(q->ax[1], 0, 1, 0);
        set3(q->ax[2], 0, 0, 1);
    }
    set3(q->e, e0, e1, e2);
    q->round = round;
    double r = e0 > e1 ? e0 : e1;
    if (e2 > r)
        r = e2;
    bbox_sphere(q, c, r + round);
}

static void add_ellipsoid(model *m, int part, double k, const double *c, double ex, double ey,
                          double ez)
{
    add_oriented(m, PR_ELLIPSOID, part, k, c, NULL, NULL, ex, ey, ez, 0);
}

/* Approximate signed distance to an ellipse/ellipsoid: exact on the surface, close nearby. */
static double ellipsoid_dist(const double *q, const double *e, int dims)
{
    double k0 = 0, k1 = 0;
    for (int i = 0; i < dims; i++) {
        double t = q[i] / e[i];
        k0 += t * t;
        k1 += t * t / (e[i] * e[i]);
    }
    k0 = sqrt(k0);
    k1 = sqrt(k1);
    if (k1 < 1e-12) {
        double mn = e[0];
        for (int i = 1; i < dims; i++)
            if (e[i] < mn)
                mn = e[i];
        return -mn;
    }
    return k0 * (k0 - 1.0) / k1;
}

/* Cubic Hermite through the loft levels, with centred-difference slopes. */
static double loft_interp(const model *m, const double *v, double z)
{
    int n = m->nl, i = 0;
    if (z <= m->lz[0])
        return v[0];
    if (z >= m->lz[n - 1])
        return v[n - 1];
    while (i < n - 2 && z > m->lz[i + 1])
        i++;
    double z0 = m->lz[i], z1 = m->lz[i + 1], hseg = z1 - z0;
    double t = (z - z0) / hseg;
    double d0 = i == 0 ? (v[1] - v[0]) / (m->lz[1] - m->lz[0])
                       : (v[i + 1] - v[i - 1]) / (m->lz[i + 1] - m->lz[i - 1]);
    double d1 = i + 1 == n - 1 ? (v[n - 1] - v[n - 2]) / (m->lz[n - 1] - m->lz[n - 2])
                               : (v[i + 2] - v[i]) / (m->lz[i + 2] - m->lz[i]);
    double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * v[i] + (t3 - 2 * t2 + t) * hseg * d0 +
           (-2 * t3 + 3 * t2) * v[i + 1] + (t3 - t2) * hseg * d1;
}

static double prim_dist(const model *m, const prim *q, const double *p)
{
    switch (q->type) {
    case PR_LOFT: {
        double z = clampd(p[2], m->lz[0], m->lz[m->nl - 1]);
        double e[2] = {loft_interp(m, m->la, z), loft_interp(m, m->lb, z)};
        double xy[2] = {p[0], p[1] - loft_interp(m, m->lc, z)};
        double dx = ellipsoid_dist(xy, e, 2);
        double dz = fmax(m->lz[0] - p[2], p[2] - m->lz[m->nl - 1]);
        double ox = fmax(dx, 0), oz = fmax(dz, 0);
        return fmin(fmax(dx, dz), 0.0) + sqrt(ox * ox + oz * oz);
    }
    case PR_CONE: {
        double pa[3] = {p[0] - q->a[0], p[1] - q->a[1], p[2] - q->a[2]};
        double y = dot3(pa, q->u);
        double x2 = dot3(pa, pa) - y * y;
        double x = x2 > 0 ? sqrt(x2) : 0;
        /* 2-D: sphere centres (0,0) and (0,len); side normal (cs, sn) */
        double s = -x * q->sn + y * q->cs;
        if (s < 0)
            return sqrt(x * x + y * y) - q->ra;
        if (s > q->len * q->cs) {
            double yb = y - q->len;
            return sqrt(x * x + yb * yb) - q->rb;
        }
        return x * q->cs + y * q->sn - q->ra;
    }
    case PR_ELLIPSOID:
    case PR_BOX: {
        double d[3] = {p[0] - q->c[0], p[1] - q->c[1], p[2] - q->c[2]};
        double l[3] = {dot3(d, q->ax[0]), dot3(d, q->ax[1]), dot3(d, q->ax[2])};
        if (q->type == PR_ELLIPSOID)
            return ellipsoid_dist(l, q->e, 3);
        double w[3], o = 0, mx = -1e30;
        for (int i = 0; i < 3; i++) {
            w[i] = fabs(l[i]) - q->e[i];
            if (w[i] > mx)
                mx = w[i];
            if (w[i] > 0)
                o += w[i] * w[i];
        }
        return sqrt(o) + fmin(mx, 0.0) - q->round;
    }
    }
    return 1e30;
}

static double field_list(const model *m, const int *list, int n, const double *p)
{
    double f = 1e30;
    for (int i = 0; i < n; i++) {
        const prim *q = &m->p[list[i]];
        double d = prim_dist(m, q, p);
        f = i == 0 ? d : smin(f, d, q->k);
    }
    /* flat soles resting on the platform */
    return fmax(f, m->floor_contact - p[2]);
}

static double field(const model *m, const double *p)
{
    int list[MAX_PRIMS];
    for (int i = 0; i < m->np; i++)
        list[i] = i;
    return field_list(m, list, m->np, p);
}

static int nearest_part(const model *m, const double *p)
{
    int best = 0;
    double bd = 1e30;
    for (int i = 0; i < m->np; i++) {
        double d = prim_dist(m, &m->p[i], p);
        if (d < bd) {
            bd = d;
            best = i;
        }
    }
    return m->p[best].part;
}

/* ------------------------------------------------------------------------------------------
 * The body model
 * ---------------------------------------------------------------------------------------- */

/* Ramanujan's approximation of an ellipse perimeter with half axes 1 and q. */
static double ellipse_perimeter_unit(double q)
{
    return PI * (3.0 * (1.0 + q) - sqrt((3.0 + q) * (1.0 + 3.0 * q)));
}

static void mirror_prims(model *m, int from, int to)
{
    for (int i = from; i < to && m->np < MAX_PRIMS; i++) {
        prim *q = &m->p[m->np++];
        *q = m->p[i];
        q->a[0] = -q->a[0];
        q->b[0] = -q->b[0];
        q->u[0] = -q->u[0];
        q->c[0] = -q->c[0];
        for (int j = 0; j < 3; j++)
            q->ax[j][0] = -q->ax[j][0];
        double lo = q->lo[0];
        q->lo[0] = -q->hi[0];
        q->hi[0] = -lo;
    }
}

static void build_model(model *m, const hkp_synth_params *P)
{
    memset(m, 0, sizeof *m);
    rng r = {P->seed * 0x2545f4914f6cdd1dull + 0x1234567ull};
    const int fem = P->female;
    const double H = P->stature_m, s = H / 1.75;
    m->H = H;
    m->s = s;
    m->female = fem;
    m->floor_contact = 0.001;

    /* seeded proportion variations */
    double v_leg = 1.0 + 0.012 * rng_gauss(&r);
    double v_sh = 1.0 + 0.025 * rng_gauss(&r);
    double v_head = 1.0 + 0.02 * rng_gauss(&r);
    double v_arm = 1.0 + 0.015 * rng_gauss(&r);
    double v_limb = 1.0 + 0.03 * rng_gauss(&r);
    double v_g[3] = {1.0 + 0.025 * rng_gauss(&r), 1.0 + 0.025 * rng_gauss(&r),
                     1.0 + 0.025 * rng_gauss(&r)};
    double v_bust = 1.0 + 0.08 * rng_gauss(&r);

    double build = P->build;
    double chest = P->chest_m > 0 ? P->chest_m : (fem ? 0.90 : 1.00) * s * build * v_g[0];
    double waist = P->waist_m > 0 ? P->waist_m : (fem ? 0.72 : 0.85) * s * build * v_g[1];
    double hipg = P->hip_m > 0 ? P->hip_m : (fem ? 0.99 : 0.97) * s * build * v_g[2];
    double lb = sqrt(build) * v_limb; /* limb thickness factor */
    double hipw = hipg / ((fem ? 0.99 : 0.97) * s); /* hip width relative to average */

    /* torso cross sections from the girths (breasts, buttocks and thighs add the rest) */
    double q_ch = fem ? 0.70 : 0.68, q_w = 0.74, q_h = 0.70;
    double a_ch = (chest - (fem ? 0.11 : 0.03) * s) / ellipse_perimeter_unit(q_ch);
    double a_w = waist / ellipse_perimeter_unit(q_w);
    double a_h = (hipg - 0.07 * s) / ellipse_perimeter_unit(q_h);
    double b_ch = q_ch * a_ch, b_w = q_w * a_w, b_h = q_h * a_h;

    /* heights (1.75 m reference, scaled) */
    m->z_ankle = 0.075 * s;
    m->z_knee = 0.495 * s * v_leg;
    m->z_hip = (fem ? 0.905 : 0.91) * s * v_leg;
    m->z_crotch = 0.815 * s * v_leg;
    m->z_asis = 0.957 * s * v_leg;
    m->z_navel = 1.035 * s;
    m->z_iliac = 1.062 * s;
    m->z_rib10 = 1.105 * s;
    m->z_bust = (fem ? 1.27 : 1.285) * s;
    m->z_axilla = 1.33 * s;
    m->z_sh = 1.392 * s;
    m->z_sst = 1.455 * s;
    m->z_c7 = 1.495 * s;
    m->z_chin = H - 0.232 * s * v_head;
    m->z_gonion = m->z_chin + 0.032 * s * v_head;
    m->z_nuchale = m->z_chin + 0.02 * s * v_head;
    m->z_tragion = H - 0.130 * s * v_head;
    m->z_sellion = H - 0.112 * s * v_head;

    /* torso loft */
    double zl[LOFT_LEVELS] = {m->z_crotch - 0.002 * s,
                              m->z_crotch + 0.045 * s,
                              m->z_hip,
                              m->z_asis,
                              m->z_navel,
                              m->z_rib10,
                              m->z_bust,
                              m->z_axilla,
                              m->z_sh + 0.02 * s,
                              m->z_sst - 0.005 * s};
    double al[LOFT_LEVELS] = {0.22 * a_h, 0.78 * a_h, a_h, 0.6 * a_h + 0.4 * a_w, a_w,
                              0.35 * a_w + 0.65 * a_ch, a_ch, 1.02 * a_ch, 0.80 * a_ch,
                              0.52 * a_ch};
    double bl[LOFT_LEVELS] = {0.45 * b_h, 0.9 * b_h, b_h, 0.6 * b_h + 0.4 * b_w, b_w,
                              0.35 * b_w + 0.65 * b_ch, b_ch, 0.97 * b_ch, 0.72 * b_ch,
                              0.6 * b_ch};
    double cl[LOFT_LEVELS] = {0.01, 0.012, 0.014, 0.008, 0.0, -0.004, -0.006, -0.004, 0.0, 0.0};
    m->nl = LOFT_LEVELS;
    for (int i = 0; i < LOFT_LEVELS; i++) {
        m->lz[i] = zl[i];
        m->la[i] = al[i];
        m->lb[i] = bl[i];
        m->lc[i] = cl[i] * s;
    }
    prim *loft = add_prim(m, PR_LOFT, PART_TORSO, 0.0);
    double amax = 0, bmax = 0;
    for (int i = 0; i < LOFT_LEVELS; i++) {
        amax = fmax(amax, al[i]);
        bmax = fmax(bmax, bl[i] + fabs(cl[i] * s));
    }
    set3(loft->lo, -amax, -bmax, zl[0]);
    set3(loft->hi, amax, bmax, zl[LOFT_LEVELS - 1]);

    double c[3], a[3], b[3];
    int first_left, end_left;

    /* --- left-side torso details, mirrored --- */
    first_left = m->np;
    set3(c, 0.066 * s * hipw, 0.5 * b_h + 0.01 * s, m->z_hip - 0.012 * s);
    add_ellipsoid(m, PART_TORSO, 0.04 * s, c, 0.075 * s * hipw, 0.056 * s * build,
                  0.095 * s);
    if (fem) {
        set3(c, 0.55 * a_ch, -0.72 * b_ch, m->z_bust + 0.012 * s);
        double bs = v_bust * sqrt(build);
        add_ellipsoid(m, PART_BREAST, 0.035 * s, c, 0.06 * s * bs, 0.055 * s * bs,
                      0.058 * s * bs);
        memcpy(m->breast_c, c, sizeof c);
    } else {
        set3(c, 0.5 * a_ch, -0.7 * b_ch, m->z_bust + 0.03 * s);
        add_ellipsoid(m, PART_BREAST, 0.04 * s, c, 0.07 * s, 0.035 * s, 0.055 * s);
        set3(m->breast_c, 0.55 * a_ch, -0.6 * b_ch, m->z_bust);
    }
    /* shoulder joint and trapezius slope */
    set3(m->sh, (fem ? 0.165 : 0.19) * s * v_sh, 0.0, m->z_sh);
    set3(a, 0.025 * s, 0.006 * s, m->z_c7 - 0.012 * s);
    set3(b, m->sh[0] - 0.01 * s, 0.0, m->z_sh + 0.022 * s);
    add_cone(m, PART_TORSO, 0.04 * s, a, b, 0.045 * s * lb, 0.038 * s * lb);
    /* deltoid */
    set3(c, m->sh[0] + 0.008 * s, 0.0, m->z_sh - 0.005 * s);
    add_ellipsoid(m, PART_ARM, 0.03 * s, c, 0.05 * s * lb, 0.055 * s * lb, 0.062 * s);
    end_left = m->np;
    mirror_prims(m, first_left, end_left);

    /* --- neck and head (midline) --- */
    double hv = v_head * s;
    set3(a, 0.0, 0.006 * s, m->z_sst - 0.03 * s);
    set3(b, 0.0, -0.006 * s, m->z_chin + 0.05 * s);
    add_cone(m, PART_NECK, 0.03 * s, a, b, (fem ? 0.056 : 0.062) * s * lb,
             (fem ? 0.05 : 0.056) * s * lb);
    double hz = 0.102 * hv;
    set3(c, 0.0, -0.002 * s, H - hz);
    add_ellipsoid(m, PART_HEAD, 0.03 * s, c, 0.074 * hv, 0.092 * hv, hz);
    set3(c, 0.0, -0.045 * hv, m->z_chin + 0.058 * hv);
    add_ellipsoid(m, PART_FACE, 0.03 * s, c, 0.056 * hv, 0.064 * hv, 0.06 * hv);
    set3(c, 0.0, -0.092 * hv, m->z_chin + 0.02 * hv);
    add_ellipsoid(m, PART_FACE, 0.02 * s, c, 0.022 * hv, 0.02 * hv, 0.02 * hv);
    set3(a, 0.0, -0.093 * hv, m->z_sellion - 0.004 * hv);
    set3(b, 0.0, -0.115 * hv, m->z_sellion - 0.045 * hv);
    add_cone(m, PART_FACE, 0.012 * s, a, b, 0.008 * hv, 0.013 * hv);
    set3(a, -0.036 * hv, -0.084 * hv, m->z_sellion + 0.017 * hv);
    set3(b, 0.036 * hv, -0.084 * hv, m->z_sellion + 0.017 * hv);
    add_cone(m, PART_FACE, 0.02 * s, a, b, 0.014 * hv, 0.014 * hv);
    first_left = m->np;
    set3(c, 0.045 * hv, -0.025 * hv, m->z_gonion + 0.015 * hv);
    add_ellipsoid(m, PART_FACE, 0.02 * s, c, 0.018 * hv, 0.03 * hv, 0.035 * hv);
    set3(c, 0.071 * hv, 0.004 * hv, m->z_tragion + 0.004 * hv);
    add_ellipsoid(m, PART_EAR, 0.01 * s, c, 0.012 * hv, 0.02 * hv, 0.032 * hv);
    end_left = m->np;
    mirror_prims(m, first_left, end_left);

    /* --- left arm, mirrored --- */
    double th = P->arm_abduction_deg * PI / 180.0;
    first_left = m->np;
    set3(m->ua, sin(th), 0.0, -cos(th));
    madd3(m->el, m->sh, 0.315 * s * v_arm, m->ua);
    set3(m->fa, sin(th), -0.26, -cos(th));
    norm3(m->fa);
    madd3(m->wr, m->el, 0.255 * s * v_arm, m->fa);
    set3(m->arm_n, cos(th), 0.0, sin(th));
    double yv[3] = {0, 1, 0};
    cross3(m->fa, yv, m->fa_n);
    norm3(m->fa_n);
    add_cone(m, PART_ARM, 0.03 * s, m->sh, m->el, (fem ? 0.043 : 0.048) * s * lb,
             (fem ? 0.035 : 0.039) * s * lb);
    add_cone(m, PART_ARM, 0.02 * s, m->el, m->wr, (fem ? 0.038 : 0.042) * s * lb,
             (fem ? 0.025 : 0.028) * s * lb);
    memcpy(m->hand_a, m->fa, sizeof m->hand_a);
    memcpy(m->hand_n, m->fa_n, sizeof m->hand_n);
    cross3(m->hand_a, m->hand_n, m->hand_w); /* points to the front (-Y) */
    norm3(m->hand_w);
    double hs = s * (fem ? 0.95 : 1.0);
    madd3(c, m->wr, 0.05 * hs, m->hand_a);
    add_oriented(m, PR_BOX, PART_HAND, 0.015 * s, c, m->hand_a, m->hand_w, 0.04 * hs,
                 0.036 * hs, 0.006 * hs, 0.011 * hs);
    madd3(c, m->wr, 0.135 * hs, m->hand_a);
    add_oriented(m, PR_BOX, PART_HAND, 0.012 * s, c, m->hand_a, m->hand_w, 0.045 * hs,
                 0.033 * hs, 0.0025 * hs, 0.0095 * hs);
    madd3(a, m->wr, 0.035 * hs, m->hand_a);
    madd3(a, a, 0.034 * hs, m->hand_w);
    madd3(b, m->wr, 0.095 * hs, m->hand_a);
    madd3(b, b, 0.062 * hs, m->hand_w);
    madd3(b, b, -0.006 * hs, m->hand_n);
    add_cone(m, PART_HAND, 0.015 * s, a, b, 0.0125 * hs, 0.0095 * hs);

    /* --- left leg and foot --- */
    set3(m->hip, (fem ? 0.092 : 0.088) * s * hipw, 0.0, m->z_hip);
    set3(m->knee, 0.100 * s * (0.5 + 0.5 * hipw), -0.015 * s, m->z_knee);
    set3(m->ankle, 0.115 * s, 0.005 * s, m->z_ankle);
    add_cone(m, PART_LEG, 0.05 * s, m->hip, m->knee, (fem ? 0.080 : 0.080) * s * lb * hipw,
             0.05 * s * lb);
    set3(c, m->knee[0], m->knee[1] - 0.008 * s, m->knee[2]);
    add_ellipsoid(m, PART_LEG, 0.03 * s, c, 0.05 * s * lb, 0.05 * s * lb, 0.055 * s);
    add_cone(m, PART_LEG, 0.03 * s, m->knee, m->ankle, 0.047 * s * lb, 0.029 * s * lb);
    for (int i = 0; i < 3; i++)
        c[i] = m->knee[i] + 0.3 * (m->ankle[i] - m->knee[i]);
    c[1] += 0.018 * s;
    add_ellipsoid(m, PART_LEG, 0.04 * s, c, 0.044 * s * lb, 0.046 * s * lb, 0.11 * s);
    set3(c, m->ankle[0] + 0.022 * s, m->ankle[1] + 0.006 * s, m->ankle[2] - 0.006 * s);
    add_ellipsoid(m, PART_FOOT, 0.012 * s, c, 0.013 * s, 0.013 * s, 0.013 * s);
    set3(c, m->ankle[0] - 0.02 * s, m->ankle[1] - 0.002 * s, m->ankle[2] + 0.004 * s);
    add_ellipsoid(m, PART_FOOT, 0.012 * s, c, 0.013 * s, 0.013 * s, 0.013 * s);
    double to = 8.0 * PI / 180.0;
    set3(m->foot_f, sin(to), -cos(to), 0.0);
    set3(m->foot_side, cos(to), sin(to), 0.0);
    madd3(c, m->ankle, -0.012 * s, m->foot_f);
    c[2] = 0.037 * s;
    add_oriented(m, PR_ELLIPSOID, PART_FOOT, 0.02 * s, c, m->foot_side, m->foot_f, 0.032 * s,
                 0.04 * s, 0.036 * s, 0.0);
    madd3(c, m->ankle, 0.06 * s, m->foot_f);
    c[2] = 0.03 * s;
    add_oriented(m, PR_BOX, PART_FOOT, 0.02 * s, c, m->foot_side, m->foot_f, 0.035 * s,
                 0.075 * s, 0.013 * s, 0.016 * s);
    madd3(c, m->ankle, 0.165 * s, m->foot_f);
    madd3(c, c, -0.004 * s, m->foot_side);
    c[2] = 0.018 * s;
    add_oriented(m, PR_BOX, PART_FOOT, 0.015 * s, c, m->foot_side, m->foot_f, 0.038 * s,
                 0.03 * s, 0.004 * s, 0.013 * s);
    madd3(b, m->ankle, 0.06 * s, m->foot_f);
    b[2] = 0.045 * s;
    add_cone(m, PART_FOOT, 0.03 * s, m->ankle, b, 0.03 * s * lb, 0.033 * s);
    end_left = m->np;
    mirror_prims(m, first_left, end_left);
}

/* ------------------------------------------------------------------------------------------
 * Sampling the field on a grid (narrow band by blocks) and meshing
 * ---------------------------------------------------------------------------------------- */

#define BLOCK 8

/* The body's surface at spacing h into a mesh from alloc (normals and colours to fill), or, with
 * alloc NULL, only its triangle count in *count. */
static int mesh_model(const model *m, double h, const hkp_mesh_alloc *alloc, hk_mesh **out,
                      uint32_t *count, hkp_diag *diag)
{
    double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
    for (int i = 0; i < m->np; i++)
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], m->p[i].lo[a]);
            hi[a] = fmax(hi[a], m->p[i].hi[a]);
        }
    hkp_iso_grid g;
    size_t n[3];
    for (int a = 0; a < 3; a++) {
        g.origin[a] = lo[a] - 2 * h;
        n[a] = (size_t)ceil((hi[a] - lo[a] + 4 * h) / h) + 1;
        g.n[a] = (uint32_t)n[a];
        g.spacing[a] = h;
    }
    size_t total = n[0] * n[1] * n[2];
    float *v = malloc(total * sizeof *v);
    if (!v) {
        hkp_errf(diag, "out of memory for a %zux%zux%zu grid", n[0], n[1],
                 n[2]);
        return -1;
    }
    /* Lipschitz safety: the ellipsoid and loft distances are approximate */
    const double L = 1.6;
    double r = sqrt(3.0) * (BLOCK - 1) * 0.5 * h;
    int list[MAX_PRIMS];
    double dc[MAX_PRIMS];
    for (size_t bk = 0; bk < n[2]; bk += BLOCK)
        for (size_t bj = 0; bj < n[1]; bj += BLOCK)
            for (size_t bi = 0; bi < n[0]; bi += BLOCK) {
                double cc[3] = {g.origin[0] + h * ((double)bi + (BLOCK - 1) * 0.5),
                                g.origin[1] + h * ((double)bj + (BLOCK - 1) * 0.5),
                                g.origin[2] + h * ((double)bk + (BLOCK - 1) * 0.5)};
                double mn = 1e30, kmax = 0;
                for (int i = 0; i < m->np; i++) {
                    dc[i] = prim_dist(m, &m->p[i], cc);
                    mn = fmin(mn, dc[i]);
                    kmax = fmax(kmax, m->p[i].k);
                }
                size_t ei = bi + BLOCK < n[0] ? bi + BLOCK : n[0];
                size_t ej = bj + BLOCK < n[1] ? bj + BLOCK : n[1];
                size_t ek = bk + BLOCK < n[2] ? bk + BLOCK : n[2];
                double band = L * r + 2 * h;
                double fc = fmax(mn, m->floor_contact - cc[2]);
                if (fc > band || fc < -band - kmax) {
                    float fill = (float)(fc > 0 ? fmax(fc - L * r, h) : fmin(fc + L * r, -h));
                    for (size_t k = bk; k < ek; k++)
                        for (size_t j = bj; j < ej; j++)
                            for (size_t i = bi; i < ei; i++)
                                v[(k * n[1] + j) * n[0] + i] = fill;
                    continue;
                }
                int nl = 0;
                for (int i = 0; i < m->np; i++)
                    if (dc[i] - L * r <= mn + L * r + m->p[i].k)
                        list[nl++] = i;
                for (size_t k = bk; k < ek; k++)
                    for (size_t j = bj; j < ej; j++)
                        for (size_t i = bi; i < ei; i++) {
                            double p[3] = {g.origin[0] + h * (double)i,
                                           g.origin[1] + h * (double)j,
                                           g.origin[2] + h * (double)k};
                            v[(k * n[1] + j) * n[0] + i] = (float)field_list(m, list, nl, p);
                        }
            }
    g.values = v;
    uint32_t nv;
    hk_status st = alloc ? hkp_isosurface_extract(&g, 0.0f, alloc, HK_MESH_NORMALS | HK_MESH_COLORS,
                                                  out, diag)
                         : hkp_isosurface_count(&g, 0.0f, &nv, count, diag);
    free(v);
    return st == HK_OK ? 0 : -1;
}

/* ------------------------------------------------------------------------------------------
 * Landmarks on the implicit surface
 * ---------------------------------------------------------------------------------------- */

/* First surface crossing from the inside point o along d (bisection). An anchor that is not
 * inside is kept as is: the final closest-point projection puts it on the mesh anyway. */
static void ray_hit(const model *m, const double *o, const double *dir, double *out)
{
    double d[3] = {dir[0], dir[1], dir[2]};
    norm3(d);
    memcpy(out, o, 3 * sizeof *out);
    if (field(m, o) >= 0)
        return;
    double step = 0.001 * m->s, t0 = 0, t1 = -1;
    for (double t = step; t < 0.6; t += step) {
        double p[3];
        madd3(p, o, t, d);
        if (field(m, p) >= 0) {
            t1 = t;
            break;
        }
        t0 = t;
    }
    if (t1 < 0)
        return;
    for (int it = 0; it < 40; it++) {
        double tm = 0.5 * (t0 + t1), p[3];
        madd3(p, o, tm, d);
        if (field(m, p) >= 0)
            t1 = tm;
        else
            t0 = tm;
    }
    madd3(out, o, 0.5 * (t0 + t1), d);
}

static void lm_one(model *m, const char *name, const double *o, const double *d)
{
    int i = hkp_caesar_landmark_index(name);
    if (i >= 0)
        ray_hit(m, o, d, m->lm[i]);
}

/* "Lt. X" from (o, d) and "Rt. X" from its mirror image. */
static void lm_pair(model *m, const char *base, const double *o, const double *d)
{
    char nm[96];
    snprintf(nm, sizeof nm, "Lt. %s", base);
    lm_one(m, nm, o, d);
    double om[3] = {-o[0], o[1], o[2]}, dm[3] = {-d[0], d[1], d[2]};
    snprintf(nm, sizeof nm, "Rt. %s", base);
    lm_one(m, nm, om, dm);
}

static void place_landmarks(model *m)
{
    const double s = m->s;
    const double X[3] = {1, 0, 0}, mX[3] = {-1, 0, 0}, Y[3] = {0, 1, 0}, mY[3] = {0, -1, 0},
                 Z[3] = {0, 0, 1}, mZ[3] = {0, 0, -1};
    double o[3], d[3];
    /* midline */
    set3(o, 0, -0.04 * s, m->z_sellion);
    lm_one(m, "Sellion", o, mY);
    set3(o, 0, -0.05 * s, m->z_chin + 0.032 * s);
    lm_one(m, "Supramenton", o, mY);
    set3(o, 0, 0, m->z_nuchale);
    lm_one(m, "Nuchale", o, Y);
    set3(o, 0, 0, m->z_sst);
    lm_one(m, "Suprasternale", o, mY);
    set3(o, 0, 0, m->z_bust);
    lm_one(m, "Substernale", o, mY);
    set3(o, 0, 0, m->z_c7);
    lm_one(m, "Cervicale", o, Y);
    set3(o, 0, 0, m->z_rib10);
    lm_one(m, "10th Rib Midspine", o, Y);
    set3(o, 0, 0, m->z_navel);
    lm_one(m, "Waist, Preferred, Post.", o, Y);
    set3(o, 0, 0.005 * s, m->z_crotch + 0.05 * s);
    lm_one(m, "Crotch", o, mZ);
    /* head */
    set3(o, 0.032 * s, -0.04 * s, m->z_sellion - 0.018 * s);
    lm_pair(m, "Infraorbitale", o, mY);
    set3(o, 0.04 * s, -0.02 * s, m->z_tragion);
    lm_pair(m, "Tragion", o, X);
    set3(o, 0.02 * s, -0.03 * s, m->z_gonion);
    set3(d, 1, 0.2, -0.35);
    lm_pair(m, "Gonion", o, d);
    /* trunk */
    set3(o, 0.022 * s, 0, m->z_sst - 0.01 * s);
    lm_pair(m, "Clavicale", o, mY);
    set3(o, m->breast_c[0], 0, m->breast_c[2]);
    lm_pair(m, "Thelion/Bustpoint", o, mY);
    set3(o, 0, loft_interp(m, m->lc, m->z_rib10), m->z_rib10);
    lm_pair(m, "10th Rib", o, X);
    set3(o, 0.68 * loft_interp(m, m->la, m->z_asis), 0, m->z_asis);
    lm_pair(m, "ASIS", o, mY);
    set3(o, 0, loft_interp(m, m->lc, m->z_iliac), m->z_iliac);
    lm_pair(m, "Iliocristale", o, X);
    set3(o, m->hip[0], 0, m->z_hip - 0.01 * s);
    lm_pair(m, "Trochanterion", o, X);
    set3(o, 0.047 * s, 0, m->z_asis);
    lm_pair(m, "PSIS", o, Y);
    /* shoulder and arm */
    set3(o, m->sh[0] + 0.01 * s, 0, m->z_sh);
    lm_pair(m, "Acromion", o, Z);
    set3(o, 0.92 * loft_interp(m, m->la, m->z_axilla), 0, m->z_axilla);
    lm_pair(m, "Axilla, Ant.", o, mY);
    lm_pair(m, "Axilla, Post.", o, Y);
    madd3(o, m->wr, -0.01 * s, m->hand_a);
    lm_pair(m, "Radial Styloid", o, m->hand_w);
    double mw[3] = {-m->hand_w[0], -m->hand_w[1], -m->hand_w[2]};
    lm_pair(m, "Ulnar Styloid", o, mw);
    lm_pair(m, "Olecranon", m->el, Y);
    madd3(o, m->el, -0.01 * s, m->ua);
    lm_pair(m, "Humeral Lateral Epicn", o, m->arm_n);
    double man[3] = {-m->arm_n[0], -m->arm_n[1], -m->arm_n[2]};
    lm_pair(m, "Humeral Medial Epicn", o, man);
    madd3(o, m->el, 0.02 * s, m->fa);
    lm_pair(m, "Radiale", o, m->fa_n);
    madd3(o, m->wr, 0.088 * s, m->hand_a);
    lm_pair(m, "Metacarpal Phal. II", o, m->hand_w);
    lm_pair(m, "Metacarpal Phal. V", o, mw);
    madd3(o, m->wr, 0.15 * s, m->hand_a);
    madd3(o, o, -0.004 * s, m->hand_w);
    lm_pair(m, "Dactylion", o, m->hand_a);
    madd3(o, m->wr, 0.14 * s, m->hand_a);
    madd3(o, o, 0.022 * s, m->hand_w);
    lm_pair(m, "Digit II", o, m->hand_a);
    /* leg and foot */
    set3(o, m->knee[0], m->knee[1], m->knee[2] - 0.005 * s);
    lm_pair(m, "Knee Crease", o, Y);
    set3(o, m->knee[0], m->knee[1], m->knee[2] + 0.01 * s);
    lm_pair(m, "Femoral Lateral Epicn", o, X);
    lm_pair(m, "Femoral Medial Epicn", o, mX);
    set3(o, m->ankle[0], m->ankle[1] + 0.006 * s, m->ankle[2] - 0.006 * s);
    lm_pair(m, "Lateral Malleolus", o, X);
    set3(o, m->ankle[0], m->ankle[1], m->ankle[2] + 0.005 * s);
    lm_pair(m, "Medial Malleolus", o, mX);
    set3(o, m->ankle[0], m->ankle[1], m->ankle[2] - 0.01 * s);
    lm_pair(m, "Sphyrion", o, mX);
    double ms[3] = {-m->foot_side[0], -m->foot_side[1], 0};
    madd3(o, m->ankle, 0.145 * s, m->foot_f);
    o[2] = 0.02 * s;
    lm_pair(m, "Metatarsal Phal. I", o, ms);
    madd3(o, m->ankle, 0.13 * s, m->foot_f);
    o[2] = 0.02 * s;
    lm_pair(m, "Metatarsal Phal. V", o, m->foot_side);
    set3(o, m->ankle[0], m->ankle[1], 0.035 * s);
    double mf[3] = {-m->foot_f[0], -m->foot_f[1], 0};
    lm_pair(m, "Calcaneous, Post.", o, mf);
}

/* ------------------------------------------------------------------------------------------
 * Mesh utilities
 * ---------------------------------------------------------------------------------------- */

static void tri_centroid_normal(const hk_mesh *mesh, uint32_t t, double *c, double *nrm)
{
    const uint32_t *v = mesh->triangles + 3 * (size_t)t;
    const double *a = mesh->positions + 3 * (size_t)v[0], *b = mesh->positions + 3 * (size_t)v[1],
                 *cc = mesh->positions + 3 * (size_t)v[2];
    for (int i = 0; i < 3; i++)
        c[i] = (a[i] + b[i] + cc[i]) / 3.0;
    double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double e2[3] = {cc[0] - a[0], cc[1] - a[1], cc[2] - a[2]};
    cross3(e1, e2, nrm);
    norm3(nrm);
}

/* Vertex -> kept-triangle lists (CSR). */
static int build_vt(const hk_mesh *mesh, const uint8_t *removed, uint32_t **off_out,
                    uint32_t **list_out)
{
    uint32_t nv = mesh->vertex_count, nt = mesh->triangle_count;
    uint32_t *off = calloc((size_t)nv + 1, sizeof *off);
    uint32_t *list = malloc((size_t)nt * 3 * sizeof *list + 1);
    if (!off || !list) {
        free(off);
        free(list);
        return -1;
    }
    for (uint32_t t = 0; t < nt; t++)
        if (!removed[t])
            for (int k = 0; k < 3; k++)
                off[mesh->triangles[3 * (size_t)t + k] + 1]++;
    for (uint32_t v = 0; v < nv; v++)
        off[v + 1] += off[v];
    uint32_t *fill = malloc((size_t)nv * sizeof *fill + 1);
    if (!fill) {
        free(off);
        free(list);
        return -1;
    }
    memcpy(fill, off, (size_t)nv * sizeof *fill);
    for (uint32_t t = 0; t < nt; t++)
        if (!removed[t])
            for (int k = 0; k < 3; k++)
                list[fill[mesh->triangles[3 * (size_t)t + k]]++] = t;
    free(fill);
    *off_out = off;
    *list_out = list;
    return 0;
}

static int share_edge_at(const uint32_t *a, const uint32_t *b, uint32_t v)
{
    for (int i = 0; i < 3; i++) {
        if (a[i] == v)
            continue;
        for (int j = 0; j < 3; j++)
            if (b[j] == a[i])
                return 1;
    }
    return 0;
}

/* Removes bow-tie fans (keeps the largest fan at each vertex) and every component but the
 * largest, so the remaining mesh is one edge-manifold, vertex-manifold component. */
static int cleanup_after_removal(const hk_mesh *mesh, uint8_t *removed)
{
    uint32_t nv = mesh->vertex_count, nt = mesh->triangle_count;
    for (;;) {
        uint32_t *off, *list;
        if (build_vt(mesh, removed, &off, &list))
            return -1;
        int changed = 0;
        for (uint32_t v = 0; v < nv; v++) {
            uint32_t deg = off[v + 1] - off[v];
            if (deg < 2 || deg > 64)
                continue;
            const uint32_t *L = list + off[v];
            int stale = 0;
            for (uint32_t i = 0; i < deg; i++)
                stale |= removed[L[i]];
            if (stale) /* a neighbour changed this pass: look again next pass */
                continue;
            uint32_t par[64], cnt[64] = {0};
            for (uint32_t i = 0; i < deg; i++)
                par[i] = i;
            for (uint32_t i = 0; i < deg; i++)
                for (uint32_t j = i + 1; j < deg; j++)
                    if (share_edge_at(mesh->triangles + 3 * (size_t)L[i],
                                      mesh->triangles + 3 * (size_t)L[j], v))
                        hkp_uf_union(par, i, j);
            uint32_t groups = 0, best = 0;
            for (uint32_t i = 0; i < deg; i++)
                if (cnt[hkp_uf_find(par, i)]++ == 0)
                    groups++;
            if (groups < 2)
                continue;
            for (uint32_t i = 0; i < deg; i++)
                if (cnt[i] > cnt[best])
                    best = i;
            for (uint32_t i = 0; i < deg; i++)
                if (hkp_uf_find(par, i) != best)
                    removed[L[i]] = 1;
            changed = 1;
        }
        if (changed) {
            free(off);
            free(list);
            continue;
        }
        /* no bow-ties left: keep the largest component */
        uint32_t *tp = malloc((size_t)nt * sizeof *tp + 1);
        uint32_t *sz = calloc((size_t)nt + 1, sizeof *sz);
        if (!tp || !sz) {
            free(tp);
            free(sz);
            free(off);
            free(list);
            return -1;
        }
        for (uint32_t t = 0; t < nt; t++)
            tp[t] = t;
        for (uint32_t v = 0; v < nv; v++)
            for (uint32_t i = off[v] + 1; i < off[v + 1]; i++)
                hkp_uf_union(tp, list[off[v]], list[i]);
        uint32_t best = UINT32_MAX;
        for (uint32_t t = 0; t < nt; t++)
            if (!removed[t]) {
                uint32_t rt = hkp_uf_find(tp, t);
                sz[rt]++;
                if (best == UINT32_MAX || sz[rt] > sz[best])
                    best = rt;
            }
        for (uint32_t t = 0; t < nt; t++)
            if (!removed[t] && hkp_uf_find(tp, t) != best)
                removed[t] = 1;
        free(tp);
        free(sz);
        free(off);
        free(list);
        return 0;
    }
}

/* ------------------------------------------------------------------------------------------
 * Scanner-like holes
 * ---------------------------------------------------------------------------------------- */

/* The armpit apex: from the gap between the torso side and the hanging arm, straight up to the
 * first skin. Returns 0 when the arm touches the torso there (no gap). */
static int armpit_apex(const model *m, double *apex)
{
    double zg = m->z_axilla - 0.06 * m->s, step = 0.001 * m->s;
    double x1 = -1, x2 = -1;
    int inside = 1;
    for (double x = 0; x < m->sh[0] + 0.15 * m->s; x += step) {
        double p[3] = {x, 0, zg};
        int in = field(m, p) < 0;
        if (inside && !in)
            x1 = x;
        if (!inside && in && x1 >= 0) {
            x2 = x;
            break;
        }
        inside = in;
    }
    if (x1 < 0 || x2 < 0)
        return 0;
    double p[3] = {0.5 * (x1 + x2), 0, zg};
    for (double z = zg; z < m->z_sh; z += step) {
        p[2] = z;
        if (field(m, p) < 0) {
            memcpy(apex, p, sizeof p);
            return 1;
        }
    }
    return 0;
}

static int make_holes(const model *m, double h, uint64_t seed, hk_mesh *mesh,
                      uint32_t *holes_made)
{
    const uint32_t nt = mesh->triangle_count, nv = mesh->vertex_count;
    const double s = m->s;
    uint8_t *removed = calloc((size_t)nt + 1, 1), *prot = calloc((size_t)nv + 1, 1);
    double *cen = malloc((size_t)nt * 3 * sizeof *cen + 1);
    double *nrm = malloc((size_t)nt * 3 * sizeof *nrm + 1);
    if (!removed || !prot || !cen || !nrm) {
        free(removed);
        free(prot);
        free(cen);
        free(nrm);
        return -1;
    }
    for (uint32_t t = 0; t < nt; t++)
        tri_centroid_normal(mesh, t, cen + 3 * (size_t)t, nrm + 3 * (size_t)t);
    /* sticker patches stay (as on real scans, where the markers were placed on visible skin) */
    double pr = fmax(0.015, 1.5 * h);
    for (uint32_t v = 0; v < nv; v++)
        for (int l = 0; l < HK_CAESAR_LANDMARK_COUNT; l++)
            if (dist3(mesh->positions + 3 * (size_t)v, m->lm[l]) < pr) {
                prot[v] = 1;
                break;
            }
    uint8_t *cand = calloc((size_t)nt + 1, 1);
    if (!cand) {
        free(removed);
        free(prot);
        free(cen);
        free(nrm);
        return -1;
    }
    uint32_t made = 0;
    double apex[2][3];
    int have_apex = armpit_apex(m, apex[0]);
    if (have_apex) {
        memcpy(apex[1], apex[0], sizeof apex[0]);
        apex[1][0] = -apex[1][0];
        made += 2;
    }
    made += 2 + 1 + 2; /* inner thighs, crown, soles */
    double crown_z = m->H - 0.006 * s;
    for (uint32_t t = 0; t < nt; t++) {
        const double *c = cen + 3 * (size_t)t, *n = nrm + 3 * (size_t)t;
        int hole = 0;
        if (c[2] > crown_z)
            hole = 1; /* crown: the scanner heads look sideways */
        if (c[2] < m->floor_contact + 0.003 * s && n[2] < -0.7)
            hole = 1; /* soles rest on the platform */
        if (c[2] < m->z_crotch + 0.005 * s && c[2] > m->z_crotch - 0.09 * s &&
            fabs(c[0]) > 0.018 * s && fabs(c[0]) < m->hip[0] &&
            n[0] * (c[0] > 0 ? -1.0 : 1.0) > 0.5)
            hole = 1; /* inner upper thighs, occluded by the other leg */
        if (have_apex)
            for (int sd = 0; sd < 2; sd++)
                if (dist3(c, apex[sd]) < 0.032 * s)
                    hole = 1; /* under the arms */
        cand[t] = (uint8_t)hole;
    }
    /* a few seeded dropout specks away from the landmarks */
    rng r = {seed ^ 0xd1b54a32d192ed03ull};
    uint32_t want = 4 + (uint32_t)(rng_next(&r) % 4), got = 0;
    for (int attempt = 0; attempt < 200 && got < want; attempt++) {
        uint32_t t0 = (uint32_t)(rng_next(&r) % nt);
        double rad = h * (1.3 + 0.9 * rng_uniform(&r));
        const double *c0 = cen + 3 * (size_t)t0;
        if (cand[t0])
            continue;
        int near = 0;
        for (int l = 0; l < HK_CAESAR_LANDMARK_COUNT && !near; l++)
            near = dist3(c0, m->lm[l]) < 0.05 * s;
        for (int sd = 0; sd < 2 && have_apex && !near; sd++)
            near = dist3(c0, apex[sd]) < 0.08 * s;
        if (near || c0[2] > m->H - 0.05 * s || c0[2] < 0.03 * s ||
            (c0[2] < m->z_crotch + 0.03 * s && c0[2] > m->z_crotch - 0.12 * s &&
             fabs(c0[0]) < m->hip[0] + 0.02 * s))
            continue;
        uint32_t cut = 0;
        for (uint32_t t = 0; t < nt; t++)
            if (dist3(cen + 3 * (size_t)t, c0) < rad) {
                cand[t] = 2;
                cut++;
            }
        if (cut) {
            got++;
            made++;
        }
    }
    for (uint32_t t = 0; t < nt; t++) {
        if (!cand[t])
            continue;
        const uint32_t *v = mesh->triangles + 3 * (size_t)t;
        if (!prot[v[0]] && !prot[v[1]] && !prot[v[2]])
            removed[t] = 1;
    }
    free(cand);
    free(cen);
    free(nrm);
    free(prot);
    int rc = cleanup_after_removal(mesh, removed);
    if (rc == 0) {
        /* compact: keep vertex order, drop unreferenced vertices */
        uint32_t *map = malloc((size_t)nv * sizeof *map + 1);
        if (!map) {
            free(removed);
            return -1;
        }
        for (uint32_t v = 0; v < nv; v++)
            map[v] = UINT32_MAX;
        uint32_t nt2 = 0;
        for (uint32_t t = 0; t < nt; t++)
            if (!removed[t]) {
                for (int k = 0; k < 3; k++) {
                    uint32_t v = mesh->triangles[3 * (size_t)t + k];
                    map[v] = 0;
                    mesh->triangles[3 * (size_t)nt2 + k] = v;
                }
                nt2++;
            }
        uint32_t nv2 = 0;
        for (uint32_t v = 0; v < nv; v++)
            if (map[v] == 0) {
                map[v] = nv2;
                memmove(mesh->positions + 3 * (size_t)nv2, mesh->positions + 3 * (size_t)v,
                        3 * sizeof(double));
                nv2++;
            }
        for (size_t i = 0; i < 3 * (size_t)nt2; i++)
            mesh->triangles[i] = map[mesh->triangles[i]];
        mesh->triangle_count = nt2;
        mesh->vertex_count = nv2;
        free(map);
    }
    free(removed);
    *holes_made = made;
    return rc;
}

/* ------------------------------------------------------------------------------------------
 * Closest point on the mesh (landmark projection)
 * ---------------------------------------------------------------------------------------- */

static void closest_on_triangle(const double *p, const double *a, const double *b,
                                const double *c, double *out)
{
    double ab[3], ac[3], ap[3];
    for (int i = 0; i < 3; i++) {
        ab[i] = b[i] - a[i];
        ac[i] = c[i] - a[i];
        ap[i] = p[i] - a[i];
    }
    double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
    if (d1 <= 0 && d2 <= 0) {
        memcpy(out, a, 3 * sizeof *out);
        return;
    }
    double bp[3] = {p[0] - b[0], p[1] - b[1], p[2] - b[2]};
    double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
    if (d3 >= 0 && d4 <= d3) {
        memcpy(out, b, 3 * sizeof *out);
        return;
    }
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        madd3(out, a, d1 / (d1 - d3), ab);
        return;
    }
    double cp[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
    if (d6 >= 0 && d5 <= d6) {
        memcpy(out, c, 3 * sizeof *out);
        return;
    }
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        madd3(out, a, d2 / (d2 - d6), ac);
        return;
    }
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        double bc[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
        madd3(out, b, w, bc);
        return;
    }
    double den = 1.0 / (va + vb + vc), v = vb * den, w = vc * den;
    for (int i = 0; i < 3; i++)
        out[i] = a[i] + ab[i] * v + ac[i] * w;
}

static void project_to_mesh(const hk_mesh *mesh, const double *p, double *out)
{
    double best = 1e30;
    memcpy(out, p, 3 * sizeof *out);
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        const uint32_t *v = mesh->triangles + 3 * (size_t)t;
        const double *a = mesh->positions + 3 * (size_t)v[0];
        const double *b = mesh->positions + 3 * (size_t)v[1];
        const double *c = mesh->positions + 3 * (size_t)v[2];
        /* cheap reject: distance to a vertex minus the longest edge */
        double da = dist3(p, a), e = fmax(dist3(a, b), dist3(a, c));
        if (da - e > best)
            continue;
        double q[3];
        closest_on_triangle(p, a, b, c, q);
        double d = dist3(p, q);
        if (d < best) {
            best = d;
            memcpy(out, q, sizeof q);
        }
    }
}

/* ------------------------------------------------------------------------------------------
 * Colours
 * ---------------------------------------------------------------------------------------- */

static uint8_t to_u8(double v)
{
    v = clampd(v, 0.0, 255.0);
    return (uint8_t)(v + 0.5);
}

static int colour_mesh(const model *m, const hk_mesh *mesh, double h, uint64_t seed,
                       const double (*lm)[3], uint8_t *rgb)
{
    rng r = {seed ^ 0x6a09e667f3bcc909ull};
    const double light[3] = {236, 200, 172}, dark[3] = {120, 82, 60};
    double tone = rng_uniform(&r);
    double skin[3], hair[3];
    for (int i = 0; i < 3; i++)
        skin[i] = light[i] + tone * (dark[i] - light[i]);
    double hd = 0.6 + 0.6 * rng_uniform(&r);
    set3(hair, 48 * hd, 34 * hd, 26 * hd);
    const double shorts[3] = {118, 120, 126}, top[3] = {38, 40, 52}, white[3] = {246, 246, 244};
    double ph[3] = {6.283 * rng_uniform(&r), 6.283 * rng_uniform(&r), 6.283 * rng_uniform(&r)};
    const double s = m->s;
    double sticker = fmax(0.004, 0.6 * h);
    double hair_front = m->z_sellion + 0.045 * s, hair_back = m->z_tragion - 0.045 * s;
    for (uint32_t v = 0; v < mesh->vertex_count; v++) {
        const double *p = mesh->positions + 3 * (size_t)v;
        int part = nearest_part(m, p);
        const double *col = skin;
        double z = p[2];
        if (part == PART_HEAD) {
            double t = clampd((p[1] + 0.06 * s) / (0.09 * s), 0.0, 1.0);
            if (z > hair_front + t * (hair_back - hair_front))
                col = hair;
        }
        if ((part == PART_TORSO || part == PART_LEG) && z < m->z_navel - 0.025 * s &&
            z > m->z_crotch - 0.11 * s)
            col = shorts;
        if (m->female && (part == PART_TORSO || part == PART_BREAST)) {
            if (z > m->z_bust - 0.085 * s && z < m->z_axilla + 0.01 * s)
                col = top;
            if (z >= m->z_axilla && z < m->z_c7 && fabs(fabs(p[0]) - 0.07 * s) < 0.011 * s)
                col = top; /* straps */
        }
        double c[3];
        /* low-frequency variation (+-3.5 %) and per-vertex noise */
        double lf = 1.0 + 0.035 * sin(p[0] * 9.0 + ph[0]) * cos(p[1] * 7.0 + ph[1]) *
                              sin(p[2] * 5.0 + ph[2]);
        for (int i = 0; i < 3; i++)
            c[i] = col[i] * (col == skin ? lf : 1.0) + 3.0 * rng_gauss(&r);
        for (int l = 0; l < HK_CAESAR_LANDMARK_COUNT; l++)
            if (dist3(p, lm[l]) < sticker) {
                for (int i = 0; i < 3; i++)
                    c[i] = white[i] + 2.0 * rng_gauss(&r);
                break;
            }
        for (int i = 0; i < 3; i++)
            rgb[3 * (size_t)v + i] = to_u8(c[i]);
    }
    /* at least the vertex nearest to each landmark carries its sticker */
    for (int l = 0; l < HK_CAESAR_LANDMARK_COUNT; l++) {
        uint32_t best = 0;
        double bd = 1e30;
        for (uint32_t v = 0; v < mesh->vertex_count; v++) {
            double d = dist3(mesh->positions + 3 * (size_t)v, lm[l]);
            if (d < bd) {
                bd = d;
                best = v;
            }
        }
        for (int i = 0; i < 3; i++)
            rgb[3 * (size_t)best + i] = to_u8(white[i]);
    }
    return 0;
}

/* ------------------------------------------------------------------------------------------
 * Public entry
 * ---------------------------------------------------------------------------------------- */

void hkp_synth_params_default(hkp_synth_params *p)
{
    memset(p, 0, sizeof *p);
    p->seed = 1;
    p->stature_m = 1.75;
    p->build = 1.0;
    p->female = 1;
    p->arm_abduction_deg = 20.0;
    p->target_triangles = 100000;
    p->holes = 1;
    p->units_mm = 0;
    p->yaw_deg = 0.0;
}

static int bad(hkp_diag *diag, const char *what, double v, const char *expected)
{
    hkp_errf(diag, "option %s = %g is out of range (expected %s)", what, v,
             expected);
    return -1;
}

hk_status hkp_synth_body_generate(const hkp_synth_params *P, const hkp_mesh_alloc *alloc,
                                  hkp_synth_body *out, hkp_diag *diag)
{
    if (diag)
        diag->err[0] = '\0';
    memset(out, 0, sizeof *out);
    if (!(P->stature_m >= 1.0 && P->stature_m <= 2.3))
        return bad(diag, "stature", P->stature_m, "1.0..2.3 m");
    if (!(P->build >= 0.6 && P->build <= 1.6))
        return bad(diag, "build", P->build, "0.6..1.6");
    const double girth[3] = {P->chest_m, P->waist_m, P->hip_m};
    const char *gname[3] = {"chest", "waist", "hip"};
    for (int i = 0; i < 3; i++)
        if (!(girth[i] == 0.0 || (girth[i] >= 0.35 * P->stature_m &&
                                  girth[i] <= 1.1 * P->stature_m)))
            return bad(diag, gname[i], girth[i], "0 (default) or 0.35..1.1 x stature");
    if (!(P->arm_abduction_deg >= 5.0 && P->arm_abduction_deg <= 60.0))
        return bad(diag, "arm_abduction", P->arm_abduction_deg, "5..60 degrees");
    if (P->target_triangles < 2000 || P->target_triangles > 1000000)
        return bad(diag, "target_triangles", (double)P->target_triangles,
                   "2000..1000000");
    if (!isfinite(P->yaw_deg) || fabs(P->yaw_deg) > 360.0)
        return bad(diag, "yaw", P->yaw_deg, "-360..360 degrees");

    model *m = malloc(sizeof *m);
    if (!m) {
        hkp_errf(diag, "out of memory");
        return HK_ERR_INPUT;
    }
    build_model(m, P);
    place_landmarks(m);

    /* grid spacing: triangles scale as 1/h^2, so one coarse pass calibrates the constant */
    double target = (double)P->target_triangles * (P->holes ? 1.03 : 1.0);
    double area = 0.58 * P->stature_m * P->stature_m * sqrt(P->build);
    double hc = fmin(sqrt(3.2 * area / target) * 1.7, 0.03 * m->s);
    uint32_t coarse = 0;
    if (mesh_model(m, hc, NULL, NULL, &coarse, diag)) {
        free(m);
        return HK_ERR_INPUT;
    }
    double h = hc * sqrt((double)coarse / target);
    if (hkp_cancel_now(P->cancel)) {
        free(m);
        return hkp_fail(diag, HK_ERR_CANCELLED, "cancelled");
    }
    if (h < 0.0015)
        h = 0.0015;
    hk_mesh *mesh = NULL;
    if (mesh_model(m, h, alloc, &mesh, NULL, diag)) {
        free(m);
        return HK_ERR_INPUT;
    }
    if (hkp_cancel_now(P->cancel)) {
        hkp_mesh_release(alloc, mesh);
        free(m);
        return hkp_fail(diag, HK_ERR_CANCELLED, "cancelled");
    }
    out->grid_spacing_m = h;
    out->triangles_before_holes = mesh->triangle_count;
    uint64_t seed = P->seed;
    if (P->holes && make_holes(m, h, seed, mesh, &out->holes_made)) {
        hkp_errf(diag, "out of memory while cutting holes");
        hkp_mesh_release(alloc, mesh);
        free(m);
        return HK_ERR_INPUT;
    }
    /* landmarks onto the final mesh (body frame) */
    double lmb[HK_CAESAR_LANDMARK_COUNT][3];
    for (int l = 0; l < HK_CAESAR_LANDMARK_COUNT; l++)
        project_to_mesh(mesh, m->lm[l], lmb[l]);

    uint32_t nv = mesh->vertex_count, nt = mesh->triangle_count;
    colour_mesh(m, mesh, h, seed, (const double(*)[3])lmb, mesh->colors);

    /* scanner frame: yaw about Z, a small seeded offset, platform at z = -0.700 m */
    rng r = {seed ^ 0xbb67ae8584caa73bull};
    double offx = 0.02 * (2.0 * rng_uniform(&r) - 1.0);
    double offy = 0.02 * (2.0 * rng_uniform(&r) - 1.0);
    double yaw = P->yaw_deg * PI / 180.0, cy = cos(yaw), sy = sin(yaw);
    double unit = P->units_mm ? 1000.0 : 1.0;
    for (uint32_t v = 0; v < nv; v++) {
        double *p = mesh->positions + 3 * (size_t)v;
        double x = cy * p[0] - sy * p[1] + offx, y = sy * p[0] + cy * p[1] + offy;
        double z = p[2] + HK_SYNTH_FLOOR_Z_M;
        set3(p, x * unit, y * unit, z * unit);
    }
    for (int l = 0; l < HK_CAESAR_LANDMARK_COUNT; l++) {
        const double *p = lmb[l];
        double x = cy * p[0] - sy * p[1] + offx, y = sy * p[0] + cy * p[1] + offy;
        set3(out->landmarks_mm[l], x * 1000.0, y * 1000.0, (p[2] + HK_SYNTH_FLOOR_Z_M) * 1000.0);
    }
    /* area-weighted; a vertex on degenerate faces only faces +Z */
    static const double up_z[3] = {0, 0, 1};
    if (hkp_vertex_normals(mesh->positions, nv, mesh->triangles, nt, up_z, mesh->normals)) {
        hkp_mesh_release(alloc, mesh);
        free(m);
        hkp_errf(diag, "out of memory for %u vertices", nv);
        return HK_ERR_NOMEM;
    }
    out->mesh = mesh;
    free(m);
    return HK_OK;
}
