/* Animation tracks and their X3D / VRML writers (see hk_anim_export.h). */
#include "hk_anim_export.h"

#include "hk_quat.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const chan_names[6] = {"Xposition", "Yposition", "Zposition",
                                          "Xrotation", "Yrotation", "Zrotation"};

static int motion_ok(const hk_motion *m)
{
    if (!m || !m->joint_count || !m->frame_count || !(m->frame_time > 0))
        return 0;
    for (uint32_t j = 0; j < m->joint_count; j++) {
        const hk_motion_joint *J = &m->joints[j];
        if (J->channel_count > HK_MOTION_MAX_CHANNELS ||
            J->first_channel + J->channel_count > m->channel_count)
            return 0;
        for (uint32_t c = 0; c < J->channel_count; c++)
            if (J->channels[c] > HK_CHANNEL_ZROTATION)
                return 0;
    }
    return 1;
}

static void joint_def(const char *name, const hkp_anim_export_opts *o, char *buf, size_t n)
{
    if (o->def_fn)
        o->def_fn(o->def_user, name, buf, n);
    else
        snprintf(buf, n, "%s%s", o->joint_prefix ? o->joint_prefix : "", name);
}

static int has_rot(const hk_motion_joint *J)
{
    for (uint32_t c = 0; c < J->channel_count; c++)
        if (J->channels[c] >= HK_CHANNEL_XROTATION)
            return 1;
    return 0;
}

static int has_pos(const hk_motion_joint *J)
{
    for (uint32_t c = 0; c < J->channel_count; c++)
        if (J->channels[c] <= HK_CHANNEL_ZPOSITION)
            return 1;
    return 0;
}

/* Local rotation of joint j in frame f, from the channels in their order. */
static void local_rotation(const hk_motion *m, uint32_t f, uint32_t j, double q[4])
{
    const hk_motion_joint *J = &m->joints[j];
    const double *row = m->frames + (size_t)f * m->channel_count + J->first_channel;
    hkp_quat_identity(q);
    for (uint32_t c = 0; c < J->channel_count; c++) {
        if (J->channels[c] < HK_CHANNEL_XROTATION)
            continue;
        double axis[3] = {0, 0, 0}, r[4];
        axis[J->channels[c] - HK_CHANNEL_XROTATION] = 1;
        hkp_quat_from_axis_angle(r, axis, row[c] * (3.14159265358979323846 / 180.0));
        hkp_quat_mul(q, q, r);
    }
    hkp_quat_normalize(q);
}

/* Displacement of joint j in frame f from its position channels. */
static void translation(const hk_motion *m, uint32_t f, uint32_t j, double t[3])
{
    const hk_motion_joint *J = &m->joints[j];
    const double *row = m->frames + (size_t)f * m->channel_count + J->first_channel;
    t[0] = t[1] = t[2] = 0;
    for (uint32_t c = 0; c < J->channel_count; c++)
        if (J->channels[c] <= HK_CHANNEL_ZPOSITION)
            t[J->channels[c]] += row[c];
}

void hkp_anim_free(hkp_anim *a)
{
    for (uint32_t t = 0; a->tracks && t < a->track_count; t++) {
        free(a->tracks[t].rotation);
        free(a->tracks[t].translation);
    }
    free(a->tracks);
    memset(a, 0, sizeof *a);
}

int hkp_anim_build(hkp_anim *a, const hk_motion *m)
{
    memset(a, 0, sizeof *a);
    if (!motion_ok(m))
        return -1;
    a->frame_count = m->frame_count;
    a->frame_time = m->frame_time;
    a->duration = m->frame_count > 1 ? (m->frame_count - 1) * m->frame_time : m->frame_time;
    a->motion = m;
    a->tracks = calloc(m->joint_count, sizeof *a->tracks);
    if (!a->tracks)
        return -1;
    a->track_count = m->joint_count;
    size_t F = m->frame_count;
    for (uint32_t j = 0; j < m->joint_count; j++) {
        hkp_anim_track *t = &a->tracks[j];
        t->name = m->joints[j].name;
        t->joint = -1;
        if (has_rot(&m->joints[j])) {
            if (!(t->rotation = malloc(4 * F * sizeof *t->rotation)))
                goto nomem;
            for (uint32_t f = 0; f < F; f++)
                local_rotation(m, f, j, t->rotation + 4 * (size_t)f);
        }
        if (has_pos(&m->joints[j])) {
            if (!(t->translation = malloc(3 * F * sizeof *t->translation)))
                goto nomem;
            for (uint32_t f = 0; f < F; f++)
                translation(m, f, j, t->translation + 3 * (size_t)f);
        }
    }
    return 0;
nomem:
    hkp_anim_free(a);
    return -1;
}

static double key_of(const hkp_anim *a, uint32_t f)
{
    return a->frame_count > 1 ? (double)f / (a->frame_count - 1) : 0.0;
}

/* keys: "0 k1 .. 1"; a single frame is held from 0 to 1 */
static void write_keys(FILE *f, const hkp_anim *a)
{
    for (uint32_t k = 0; k < a->frame_count; k++)
        fprintf(f, k ? " %.7g" : "%.7g", key_of(a, k));
    if (a->frame_count == 1)
        fputs(" 1", f);
}

static void write_values(FILE *f, const hkp_anim *a, const hkp_anim_track *t, int rot,
                         const char *sep)
{
    uint32_t n = a->frame_count == 1 ? 2 : a->frame_count;
    for (uint32_t k = 0; k < n; k++) {
        uint32_t fr = k < a->frame_count ? k : 0;
        if (k)
            fputs(sep, f);
        if (rot) {
            double aa[4];
            hkp_quat_to_axis_angle(t->rotation + 4 * (size_t)fr, aa, &aa[3]);
            fprintf(f, "%.6f %.6f %.6f %.6f", aa[0], aa[1], aa[2], aa[3]);
        } else {
            const double *v = t->translation + 3 * (size_t)fr;
            fprintf(f, "%.6f %.6f %.6f", v[0], v[1], v[2]);
        }
    }
}

static void pad(FILE *f, int n)
{
    for (int i = 0; i < n; i++)
        fputc(' ', f);
}

static int anim_ok(const hkp_anim *a)
{
    return a && a->frame_count && a->track_count && a->tracks;
}

int hkp_anim_x3d_interpolators(FILE *f, const hkp_anim *a, const hkp_anim_export_opts *o)
{
    if (!anim_ok(a))
        return -1;
    const char *nm = o->name ? o->name : "Motion";
    int in = o->indent;
    char def[2 * HK_NAME_MAX + 64];
    pad(f, in);
    fprintf(f, "<TimeSensor DEF='%s_Clock' cycleInterval='%.9g' loop='%s'/>\n", nm,
            a->duration, o->loop ? "true" : "false");
    for (uint32_t j = 0; j < a->track_count; j++) {
        const hkp_anim_track *T = &a->tracks[j];
        for (int rot = 1; rot >= 0; rot--) {
            if (rot ? !T->rotation : !T->translation)
                continue;
            pad(f, in);
            fprintf(f, "<%s DEF='%s_%s_%s' key='", rot ? "OrientationInterpolator"
                                                       : "PositionInterpolator",
                    nm, T->name, rot ? "rotation" : "translation");
            write_keys(f, a);
            fputs("' keyValue='", f);
            write_values(f, a, T, rot, ", ");
            fputs("'/>\n", f);
        }
    }
    for (uint32_t j = 0; j < a->track_count; j++) {
        const hkp_anim_track *T = &a->tracks[j];
        joint_def(T->name, o, def, sizeof def);
        for (int rot = 1; rot >= 0; rot--) {
            if (rot ? !T->rotation : !T->translation)
                continue;
            const char *field = rot ? "rotation" : "translation";
            pad(f, in);
            fprintf(f, "<ROUTE fromNode='%s_Clock' fromField='fraction_changed' "
                    "toNode='%s_%s_%s' toField='set_fraction'/>\n", nm, nm, T->name, field);
            pad(f, in);
            fprintf(f, "<ROUTE fromNode='%s_%s_%s' fromField='value_changed' toNode='%s' "
                    "toField='set_%s'/>\n", nm, T->name, field, def, field);
        }
    }
    return ferror(f) ? -1 : 0;
}

int hkp_anim_x3d_hanim_motion(FILE *f, const hk_motion *m, const hkp_anim_export_opts *o)
{
    if (!motion_ok(m))
        return -1;
    const char *nm = o->name ? o->name : "Motion";
    int in = o->indent;
    pad(f, in);
    fprintf(f, "<HAnimMotion DEF='%s' containerField='motions' description='%s' enabled='true' "
            "loop='%s' frameDuration='%.9g' frameCount='%u' endFrame='%u'\n", nm, nm,
            o->loop ? "true" : "false", m->frame_time, m->frame_count, m->frame_count - 1);
    pad(f, in + 2);
    fputs("joints='", f);
    for (uint32_t j = 0; j < m->joint_count; j++)
        fprintf(f, j ? " %s" : "%s", m->joints[j].name);
    fputs("'\n", f);
    pad(f, in + 2);
    fputs("channels='", f);
    for (uint32_t j = 0; j < m->joint_count; j++) {
        const hk_motion_joint *J = &m->joints[j];
        fprintf(f, j ? " %u" : "%u", J->channel_count);
        for (uint32_t c = 0; c < J->channel_count; c++)
            fprintf(f, " %s", chan_names[J->channels[c]]);
    }
    fputs("'\n", f);
    pad(f, in + 2);
    fputs("values='", f);
    for (uint32_t k = 0; k < m->frame_count; k++) {
        const double *row = m->frames + (size_t)k * m->channel_count;
        if (k) {
            fputc('\n', f);
            pad(f, in + 4);
        }
        /* in joint order, which is how X_ITE consumes them */
        int first = 1;
        for (uint32_t j = 0; j < m->joint_count; j++)
            for (uint32_t c = 0; c < m->joints[j].channel_count; c++) {
                fprintf(f, first ? "%.6f" : " %.6f", row[m->joints[j].first_channel + c]);
                first = 0;
            }
    }
    fputs("'/>\n", f);
    return ferror(f) ? -1 : 0;
}

int hkp_anim_vrml_interpolators(FILE *f, const hkp_anim *a, const hkp_anim_export_opts *o)
{
    if (!anim_ok(a))
        return -1;
    const char *nm = o->name ? o->name : "Motion";
    int in = o->indent;
    char def[2 * HK_NAME_MAX + 64];
    pad(f, in);
    fprintf(f, "DEF %s_Clock TimeSensor { cycleInterval %.9g loop %s }\n", nm, a->duration,
            o->loop ? "TRUE" : "FALSE");
    for (uint32_t j = 0; j < a->track_count; j++) {
        const hkp_anim_track *T = &a->tracks[j];
        for (int rot = 1; rot >= 0; rot--) {
            if (rot ? !T->rotation : !T->translation)
                continue;
            pad(f, in);
            fprintf(f, "DEF %s_%s_%s %s {\n", nm, T->name, rot ? "rotation" : "translation",
                    rot ? "OrientationInterpolator" : "PositionInterpolator");
            pad(f, in + 2);
            fputs("key [ ", f);
            write_keys(f, a);
            fputs(" ]\n", f);
            pad(f, in + 2);
            fputs("keyValue [ ", f);
            write_values(f, a, T, rot, ", ");
            fputs(" ]\n", f);
            pad(f, in);
            fputs("}\n", f);
        }
    }
    for (uint32_t j = 0; j < a->track_count; j++) {
        const hkp_anim_track *T = &a->tracks[j];
        joint_def(T->name, o, def, sizeof def);
        for (int rot = 1; rot >= 0; rot--) {
            if (rot ? !T->rotation : !T->translation)
                continue;
            const char *field = rot ? "rotation" : "translation";
            pad(f, in);
            fprintf(f, "ROUTE %s_Clock.fraction_changed TO %s_%s_%s.set_fraction\n", nm, nm,
                    T->name, field);
            pad(f, in);
            fprintf(f, "ROUTE %s_%s_%s.value_changed TO %s.set_%s\n", nm, T->name, field, def,
                    field);
        }
    }
    return ferror(f) ? -1 : 0;
}
