/* X3D / VRML animation writers (see hk_anim_export.h). */
#include "hk_anim_export.h"

#include "hk_quat.h"

#include <math.h>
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

static void joint_def(const hk_motion *m, uint32_t j, const hk_anim_export_opts *o, char *buf,
                      size_t n)
{
    if (o->def_fn)
        o->def_fn(o->def_user, m, j, buf, n);
    else
        snprintf(buf, n, "%s%s", o->joint_prefix ? o->joint_prefix : "", m->joints[j].name);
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

/* Local rotation of joint j in frame f as axis-angle, from the channels in their order. */
static void local_rotation(const hk_motion *m, uint32_t f, uint32_t j, double aa[4])
{
    const hk_motion_joint *J = &m->joints[j];
    const double *row = m->frames + (size_t)f * m->channel_count + J->first_channel;
    double q[4];
    hk_quat_identity(q);
    for (uint32_t c = 0; c < J->channel_count; c++) {
        if (J->channels[c] < HK_CHANNEL_XROTATION)
            continue;
        double axis[3] = {0, 0, 0}, r[4];
        axis[J->channels[c] - HK_CHANNEL_XROTATION] = 1;
        hk_quat_from_axis_angle(r, axis, row[c] * (3.14159265358979323846 / 180.0));
        hk_quat_mul(q, q, r);
    }
    hk_quat_normalize(q);
    hk_quat_to_axis_angle(q, aa, &aa[3]);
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

static double clip_length(const hk_motion *m)
{
    return m->frame_count > 1 ? (m->frame_count - 1) * m->frame_time : m->frame_time;
}

static double key_of(const hk_motion *m, uint32_t f)
{
    return m->frame_count > 1 ? (double)f / (m->frame_count - 1) : 0.0;
}

/* keys: "0 k1 .. 1"; a single frame is held from 0 to 1 */
static void write_keys(FILE *f, const hk_motion *m)
{
    for (uint32_t k = 0; k < m->frame_count; k++)
        fprintf(f, k ? " %.7g" : "%.7g", key_of(m, k));
    if (m->frame_count == 1)
        fputs(" 1", f);
}

static void write_values(FILE *f, const hk_motion *m, uint32_t j, int rot, const char *sep)
{
    uint32_t n = m->frame_count == 1 ? 2 : m->frame_count;
    for (uint32_t k = 0; k < n; k++) {
        uint32_t fr = k < m->frame_count ? k : 0;
        if (k)
            fputs(sep, f);
        if (rot) {
            double aa[4];
            local_rotation(m, fr, j, aa);
            fprintf(f, "%.6f %.6f %.6f %.6f", aa[0], aa[1], aa[2], aa[3]);
        } else {
            double t[3];
            translation(m, fr, j, t);
            fprintf(f, "%.6f %.6f %.6f", t[0], t[1], t[2]);
        }
    }
}

static void pad(FILE *f, int n)
{
    for (int i = 0; i < n; i++)
        fputc(' ', f);
}

int hk_anim_x3d_interpolators(FILE *f, const hk_motion *m, const hk_anim_export_opts *o)
{
    if (!motion_ok(m))
        return -1;
    const char *nm = o->name ? o->name : "Motion";
    int in = o->indent;
    char def[2 * HK_NAME_MAX + 64];
    pad(f, in);
    fprintf(f, "<TimeSensor DEF='%s_Clock' cycleInterval='%.9g' loop='%s'/>\n", nm,
            clip_length(m), o->loop ? "true" : "false");
    for (uint32_t j = 0; j < m->joint_count; j++) {
        const hk_motion_joint *J = &m->joints[j];
        for (int rot = 1; rot >= 0; rot--) {
            if (rot ? !has_rot(J) : !has_pos(J))
                continue;
            pad(f, in);
            fprintf(f, "<%s DEF='%s_%s_%s' key='", rot ? "OrientationInterpolator"
                                                       : "PositionInterpolator",
                    nm, J->name, rot ? "rotation" : "translation");
            write_keys(f, m);
            fputs("' keyValue='", f);
            write_values(f, m, j, rot, rot ? ", " : ", ");
            fputs("'/>\n", f);
        }
    }
    for (uint32_t j = 0; j < m->joint_count; j++) {
        const hk_motion_joint *J = &m->joints[j];
        joint_def(m, j, o, def, sizeof def);
        for (int rot = 1; rot >= 0; rot--) {
            if (rot ? !has_rot(J) : !has_pos(J))
                continue;
            const char *field = rot ? "rotation" : "translation";
            pad(f, in);
            fprintf(f, "<ROUTE fromNode='%s_Clock' fromField='fraction_changed' "
                    "toNode='%s_%s_%s' toField='set_fraction'/>\n", nm, nm, J->name, field);
            pad(f, in);
            fprintf(f, "<ROUTE fromNode='%s_%s_%s' fromField='value_changed' toNode='%s' "
                    "toField='set_%s'/>\n", nm, J->name, field, def, field);
        }
    }
    return ferror(f) ? -1 : 0;
}

int hk_anim_x3d_hanim_motion(FILE *f, const hk_motion *m, const hk_anim_export_opts *o)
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

int hk_anim_vrml_interpolators(FILE *f, const hk_motion *m, const hk_anim_export_opts *o)
{
    if (!motion_ok(m))
        return -1;
    const char *nm = o->name ? o->name : "Motion";
    int in = o->indent;
    char def[2 * HK_NAME_MAX + 64];
    pad(f, in);
    fprintf(f, "DEF %s_Clock TimeSensor { cycleInterval %.9g loop %s }\n", nm, clip_length(m),
            o->loop ? "TRUE" : "FALSE");
    for (uint32_t j = 0; j < m->joint_count; j++) {
        const hk_motion_joint *J = &m->joints[j];
        for (int rot = 1; rot >= 0; rot--) {
            if (rot ? !has_rot(J) : !has_pos(J))
                continue;
            pad(f, in);
            fprintf(f, "DEF %s_%s_%s %s {\n", nm, J->name, rot ? "rotation" : "translation",
                    rot ? "OrientationInterpolator" : "PositionInterpolator");
            pad(f, in + 2);
            fputs("key [ ", f);
            write_keys(f, m);
            fputs(" ]\n", f);
            pad(f, in + 2);
            fputs("keyValue [ ", f);
            write_values(f, m, j, rot, ", ");
            fputs(" ]\n", f);
            pad(f, in);
            fputs("}\n", f);
        }
    }
    for (uint32_t j = 0; j < m->joint_count; j++) {
        const hk_motion_joint *J = &m->joints[j];
        joint_def(m, j, o, def, sizeof def);
        for (int rot = 1; rot >= 0; rot--) {
            if (rot ? !has_rot(J) : !has_pos(J))
                continue;
            const char *field = rot ? "rotation" : "translation";
            pad(f, in);
            fprintf(f, "ROUTE %s_Clock.fraction_changed TO %s_%s_%s.set_fraction\n", nm, nm,
                    J->name, field);
            pad(f, in);
            fprintf(f, "ROUTE %s_%s_%s.value_changed TO %s.set_%s\n", nm, J->name, field, def,
                    field);
        }
    }
    return ferror(f) ? -1 : 0;
}
