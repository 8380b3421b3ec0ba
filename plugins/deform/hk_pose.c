/* The test-pose set and the skinning matrices of poses (see hk_deform.h and README.md). */
#include "hk_deform.h"

#include "hk_diag.h"
#include "hk_fk.h"
#include "hk_geom.h"
#include "hk_quat.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HKP_PI 3.14159265358979323846

static int find_joint(const hk_joint *J, uint32_t n, const char *name)
{
    for (uint32_t i = 0; i < n; i++)
        if (!strcmp(J[i].name, name))
            return (int)i;
    return -1;
}

static const struct {
    const char *word;
    uint32_t bits;
} set_words[] = {
    {"all", HKP_FAM_ALL},
    {"bend", HKP_FAM_BEND},
    {"twist", HKP_FAM_TWIST},
    {"rest", HKP_FAM_REST},
    {"elbow", HKP_FAM_ELBOW},
    {"knee", HKP_FAM_KNEE},
    {"shoulder", HKP_FAM_SHOULDER},
    {"hip", HKP_FAM_HIP},
    {"forearm", HKP_FAM_FOREARM},
    {"neck", HKP_FAM_NECK_BEND | HKP_FAM_NECK_TURN},
    {"neck_bend", HKP_FAM_NECK_BEND},
    {"neck_turn", HKP_FAM_NECK_TURN},
};

const char *hkp_next_word(const char *p, size_t *len)
{
    p += strspn(p, " ,");
    *len = strcspn(p, " ,");
    return *len ? p : NULL;
}

int hkp_pose_parse_set(const char *text, uint32_t *families, hkp_diag *diag)
{
    *families = 0;
    size_t len;
    for (const char *p = text; (p = hkp_next_word(p, &len)); p += len) {
        int found = 0;
        for (size_t k = 0; k < sizeof set_words / sizeof set_words[0]; k++)
            if (strlen(set_words[k].word) == len && !strncmp(p, set_words[k].word, len)) {
                *families |= set_words[k].bits;
                found = 1;
            }
        if (!found) {
            hkp_errf(diag, "set: unknown pose family '%.*s' (expected all, bend, twist, rest, elbow, "
                    "knee, shoulder, hip, forearm, neck, neck_bend or neck_turn, "
                    "comma-separated)",
                    (int)(len > 64 ? 64 : len), p);
            return -1;
        }
    }
    if (!*families) {
        hkp_errf(diag, "set: no pose family given");
        return -1;
    }
    return 0;
}

int hkp_body_frame(const hk_joint *J, uint32_t n, double left[3], double up[3], double fwd[3],
                   hkp_diag *diag)
{
    int lh = find_joint(J, n, "l_hip"), rh = find_joint(J, n, "r_hip");
    if (lh < 0 || rh < 0) {
        lh = find_joint(J, n, "l_shoulder");
        rh = find_joint(J, n, "r_shoulder");
    }
    int root = find_joint(J, n, "humanoid_root"), head = find_joint(J, n, "skullbase");
    if (lh < 0 || rh < 0 || root < 0 || head < 0) {
        hkp_errf(diag, "skeleton: the body frame needs humanoid_root, skullbase and l_hip/r_hip (or "
                "l_shoulder/r_shoulder)");
        return -1;
    }
    hkp_v3_sub(left, J[lh].center, J[rh].center);
    hkp_v3_sub(up, J[head].center, J[root].center);
    if (hkp_v3_normalize(left) == 0) {
        hkp_errf(diag, "skeleton: %s and %s coincide", J[lh].name, J[rh].name);
        return -1;
    }
    hkp_v3_madd(up, up, left, -hkp_v3_dot(up, left));
    if (hkp_v3_normalize(up) < 1e-9) {
        hkp_errf(diag, "skeleton: humanoid_root -> skullbase is along the left-right axis");
        return -1;
    }
    hkp_v3_cross(fwd, left, up);
    return 0;
}

typedef struct pose_list {
    hk_pose *p;
    uint32_t count, cap;
    const char *filter;
} pose_list;

static int joint_kept(const char *filter, const char *name)
{
    if (!filter || !*filter)
        return 1;
    size_t len = strlen(name), l;
    for (const char *p = filter; (p = hkp_next_word(p, &l)); p += l)
        if (l == len && !strncmp(p, name, len))
            return 1;
    return 0;
}

static int add_pose(pose_list *L, const char *name, uint32_t kind, int joint, double angle,
                    const double axis[3])
{
    if (L->count == L->cap) {
        uint32_t cap = L->cap ? 2 * L->cap : 64;
        hk_pose *np = realloc(L->p, cap * sizeof *np);
        if (!np)
            return -2;
        L->p = np;
        L->cap = cap;
    }
    hk_pose *p = &L->p[L->count++];
    memset(p, 0, sizeof *p);
    snprintf(p->name, sizeof p->name, "%s", name);
    p->kind = kind;
    p->joint = joint;
    p->angle = angle;
    if (axis)
        hkp_v3_copy(p->axis, axis);
    return 0;
}

/* The joint's index, or -1 with the error set. */
static int req_joint(const hk_joint *J, uint32_t n, const char *name, hkp_diag *diag)
{
    int j = find_joint(J, n, name);
    if (j < 0)
        hkp_errf(diag, "skeleton: pose.test needs joint %s (H-Anim LOA 1), which is missing",
                name);
    return j;
}

static int unit_dir(double d[3], const hk_joint *J, int from, int to, hkp_diag *diag)
{
    hkp_v3_sub(d, J[to].center, J[from].center);
    if (hkp_v3_normalize(d) < 1e-9) {
        hkp_errf(diag, "skeleton: joints %s and %s coincide", J[from].name, J[to].name);
        return -1;
    }
    return 0;
}

static int unit_cross(double r[3], const double a[3], const double b[3], const char *what,
                      hkp_diag *diag)
{
    hkp_v3_cross(r, a, b);
    if (hkp_v3_normalize(r) < 1e-6) {
        hkp_errf(diag, "skeleton: %s is parallel to the body's forward axis", what);
        return -1;
    }
    return 0;
}

#define HKP_TRY(x)                                                                               \
    do {                                                                                         \
        int rc_ = (x);                                                                           \
        if (rc_)                                                                                 \
            return rc_;                                                                          \
    } while (0)

/* The pose.test limb families, in the order they are listed. The bone u runs from joint `from`
 * to joint `to` of the side; the rotation axis is made from it (see limb_axis). */
enum { HKP_AX_U_X_F, HKP_AX_F_X_U, HKP_AX_ABDUCT, HKP_AX_BONE };
static const struct limb_family {
    uint32_t family;
    const char *moving, *from, *to, *what;
    int axis;
    const char *bone; /* for the message when u is parallel to forward */
    int step, first, last; /* default step, first multiple and last angle (degrees) */
} limb_families[] = {
    /* flexion brings the forearm forward: the axis is perpendicular to the upper arm and to
     * the body's forward axis */
    {HKP_FAM_ELBOW, "elbow", "shoulder", "elbow", "elbow_flex", HKP_AX_U_X_F, "the upper arm",
     15, 1, 150},
    {HKP_FAM_SHOULDER, "shoulder", "shoulder", "elbow", "shoulder_abd", HKP_AX_ABDUCT, NULL, 30,
     0, 90},
    {HKP_FAM_FOREARM, "radiocarpal", "elbow", "radiocarpal", "forearm_twist", HKP_AX_BONE, NULL,
     0, 0, 0},
    {HKP_FAM_HIP, "hip", "hip", "knee", "hip_flex", HKP_AX_U_X_F, "the thigh", 30, 1, 120},
    /* knee flexion takes the shank backward */
    {HKP_FAM_KNEE, "knee", "hip", "knee", "knee_flex", HKP_AX_F_X_U, "the thigh", 30, 1, 150},
};

/* The family's moving joint *j and bone direction u of side s; 1 when the joints filter skips
 * the family, 0 when found, -1 on an error. */
static int family_bone(const hk_joint *J, uint32_t n, const pose_list *L, const char *s,
                       const struct limb_family *f, int *j, double u[3], hkp_diag *diag)
{
    char nm[HK_NAME_MAX], fa[HK_NAME_MAX], fb[HK_NAME_MAX];
    snprintf(nm, sizeof nm, "%s_%s", s, f->moving);
    if (!joint_kept(L->filter, nm))
        return 1;
    snprintf(fa, sizeof fa, "%s_%s", s, f->from);
    snprintf(fb, sizeof fb, "%s_%s", s, f->to);
    int a, b;
    if ((*j = req_joint(J, n, nm, diag)) < 0 || (a = req_joint(J, n, fa, diag)) < 0 ||
        (b = req_joint(J, n, fb, diag)) < 0)
        return -1;
    return unit_dir(u, J, a, b, diag);
}

/* One family's poses on side s (out: the side's outward direction). */
static int limb_family_poses(pose_list *L, const struct limb_family *f, const char *s, int j,
                             const double u[3], double step, const double out[3],
                             const double up[3], const double fwd[3], hkp_diag *diag)
{
    char nm[HK_NAME_MAX];
    double ax[3], offset = 0;
    switch (f->axis) {
    case HKP_AX_U_X_F:
        HKP_TRY(unit_cross(ax, u, fwd, f->bone, diag));
        break;
    case HKP_AX_F_X_U:
        HKP_TRY(unit_cross(ax, fwd, u, f->bone, diag));
        break;
    case HKP_AX_ABDUCT:
        /* anatomical abduction: the upper arm's angle in the frontal plane from straight
         * down, positive away from the midline; the rotation axis is out x up (forward for
         * the left arm, backward for the right) and the rotation is the target angle minus
         * the rest angle */
        offset = atan2(hkp_v3_dot(u, out), -hkp_v3_dot(u, up)) * 180.0 / HKP_PI;
        hkp_v3_cross(ax, out, up);
        break;
    default: { /* the twists about the bone itself */
        static const int tw[4] = {90, -90, 180, -180};
        for (int k = 0; k < 4; k++) {
            snprintf(nm, sizeof nm, "%s_%s_%c%03d", s, f->what, tw[k] < 0 ? 'm' : 'p',
                     abs(tw[k]));
            HKP_TRY(add_pose(L, nm, HK_POSE_TWIST, j, tw[k], u));
        }
        return 0;
    }
    }
    if (!(step > 0))
        step = f->step;
    for (int k = f->first; k * step <= f->last + 1e-9; k++) {
        snprintf(nm, sizeof nm, "%s_%s_%03d", s, f->what, (int)lround(k * step));
        HKP_TRY(add_pose(L, nm, HK_POSE_BEND, j, k * step - offset, ax));
    }
    return 0;
}

/* One side's limb families. s: "l" or "r"; out: the side's outward direction. */
static int limb_poses(const hk_joint *J, uint32_t n, const hkp_pose_opts *o, pose_list *L,
                      const char *s, const double out[3], const double up[3],
                      const double fwd[3], hkp_diag *diag)
{
    for (size_t i = 0; i < sizeof limb_families / sizeof limb_families[0]; i++) {
        const struct limb_family *f = &limb_families[i];
        if (!(o->families & f->family))
            continue;
        double u[3];
        int j, rc = family_bone(J, n, L, s, f, &j, u, diag);
        if (rc < 0)
            return rc;
        if (rc == 0)
            HKP_TRY(limb_family_poses(L, f, s, j, u, o->step_deg, out, up, fwd, diag));
    }
    return 0;
}

int hkp_pose_test(const hk_joint *J, uint32_t n, const hkp_pose_opts *o, hk_pose **out,
                  uint32_t *count, hkp_diag *diag)
{
    *out = NULL;
    *count = 0;
    double left[3], up[3], fwd[3];
    if (hkp_body_frame(J, n, left, up, fwd, diag))
        return -1;
    pose_list L = {NULL, 0, 0, o->joints};
    int rc = 0;
    if (o->families & HKP_FAM_REST)
        rc = add_pose(&L, "rest", HK_POSE_REST, -1, 0, NULL);
    double right[3];
    hkp_v3_scale(right, left, -1.0);
    if (!rc && o->left)
        rc = limb_poses(J, n, o, &L, "l", left, up, fwd, diag);
    if (!rc && o->right)
        rc = limb_poses(J, n, o, &L, "r", right, up, fwd, diag);
    if (!rc && (o->families & (HKP_FAM_NECK_BEND | HKP_FAM_NECK_TURN))) {
        /* the neck joint: vc7 at LOA 2 and above, else skullbase */
        const char *neck = find_joint(J, n, "vc7") >= 0 ? "vc7" : "skullbase";
        int j = joint_kept(L.filter, neck) ? req_joint(J, n, neck, diag) : -2;
        if (j == -1)
            rc = -1;
        /* flexion: up towards forward = about +left; lateral bend to the left: up towards
         * left = about -forward; turn left: forward towards left = about +up */
        double back[3];
        hkp_v3_scale(back, fwd, -1.0);
        const double *axes[3] = {left, back, up};
        static const struct {
            const char *name;
            uint32_t family, kind;
            int angle, axis; /* axis: index into axes */
        } neck_poses[] = {
            {"neck_flex_030", HKP_FAM_NECK_BEND, HK_POSE_BEND, 30, 0},
            {"neck_ext_030", HKP_FAM_NECK_BEND, HK_POSE_BEND, -30, 0},
            {"neck_bend_l_030", HKP_FAM_NECK_BEND, HK_POSE_BEND, 30, 1},
            {"neck_bend_r_030", HKP_FAM_NECK_BEND, HK_POSE_BEND, -30, 1},
            {"neck_turn_l_060", HKP_FAM_NECK_TURN, HK_POSE_TWIST, 60, 2},
            {"neck_turn_r_060", HKP_FAM_NECK_TURN, HK_POSE_TWIST, -60, 2},
        };
        for (size_t k = 0; j >= 0 && !rc && k < sizeof neck_poses / sizeof neck_poses[0]; k++)
            if (o->families & neck_poses[k].family)
                rc = add_pose(&L, neck_poses[k].name, neck_poses[k].kind, j, neck_poses[k].angle,
                              axes[neck_poses[k].axis]);
    }
    if (rc) {
        free(L.p);
        return rc;
    }
    if (L.count == 0) {
        free(L.p);
        hkp_errf(diag, "the set and joints options leave no pose");
        return -1;
    }
    *out = L.p;
    *count = L.count;
    return 0;
}

static void m4_identity(double *M)
{
    memset(M, 0, 16 * sizeof *M);
    M[0] = M[5] = M[10] = M[15] = 1;
}

/* Column-major rigid transform from a row-major rotation and translation. */
static void m4_from_rt(double *M, const double R[9], const double t[3])
{
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++)
            M[c * 4 + r] = R[r * 3 + c];
        M[12 + r] = t[r];
        M[r * 4 + 3] = 0;
    }
    M[15] = 1;
}

void hkp_pose_transforms(const hk_joint *J, uint32_t n, const hk_pose *p, double *M)
{
    for (uint32_t k = 0; k < n; k++)
        m4_identity(M + 16 * (size_t)k);
    if (p->kind == HK_POSE_REST || p->joint < 0 || (uint32_t)p->joint >= n)
        return;
    double q[4], R[9], t[3], Rc[3];
    hkp_quat_from_axis_angle(q, p->axis, p->angle * HKP_PI / 180.0);
    hkp_quat_to_m3(R, q);
    const double *c = J[p->joint].center;
    hkp_m3_mul_v3(Rc, R, c);
    hkp_v3_sub(t, c, Rc); /* x -> R (x - c) + c */
    /* parents come before children, so one pass marks the subtree */
    unsigned char *in = calloc(n, 1);
    for (uint32_t k = (uint32_t)p->joint; k < n; k++) {
        int moved = k == (uint32_t)p->joint;
        if (!moved && J[k].parent >= 0) {
            if (in)
                moved = in[J[k].parent];
            else /* no memory for the marks: walk up instead */
                for (int a = J[k].parent; a >= 0 && !moved; a = J[a].parent)
                    moved = a == p->joint;
        }
        if (in)
            in[k] = (unsigned char)moved;
        if (moved)
            m4_from_rt(M + 16 * (size_t)k, R, t);
    }
    free(in);
}

int hkp_frame_transforms(const hk_motion *m, const hk_joint *J, uint32_t n, uint32_t f, double *M,
                         hkp_diag *diag)
{
    if (m->joint_count != n) {
        hkp_errf(diag, "motion: %u joints, the skeleton has %u: run motion.retarget before pose.frames",
                m->joint_count, n);
        return -1;
    }
    for (uint32_t k = 0; k < n; k++)
        if (strcmp(m->joints[k].name, J[k].name) || m->joints[k].parent != J[k].parent) {
            hkp_errf(diag, "motion: joint %u is '%s' (parent %d), the skeleton's is '%s' (parent %d): "
                    "run motion.retarget before pose.frames",
                    k, m->joints[k].name, m->joints[k].parent, J[k].name, J[k].parent);
            return -1;
        }
    if (f >= m->frame_count) {
        hkp_errf(diag, "motion: frame %u requested, the motion has %u frames", f,
                m->frame_count);
        return -1;
    }
    double *wq = malloc((size_t)n * 7 * sizeof *wq);
    if (!wq)
        return -2;
    double *pos = wq + 4 * (size_t)n;
    hkp_motion_fk(m, f, wq, pos, NULL);
    for (uint32_t k = 0; k < n; k++) {
        /* posed world x rest world^-1 : x -> R (x - c) + p, with the rest rotation identity
         * (a retargeted motion's zero pose is the skeleton's rest) */
        double R[9], Rc[3], t[3];
        hkp_quat_to_m3(R, wq + 4 * (size_t)k);
        hkp_m3_mul_v3(Rc, R, J[k].center);
        hkp_v3_sub(t, pos + 3 * (size_t)k, Rc);
        m4_from_rt(M + 16 * (size_t)k, R, t);
    }
    free(wq);
    return 0;
}
