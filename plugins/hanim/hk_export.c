/* export.x3d (X3D 4.0 XML, H-Anim 2.0) and export.vrml (VRML97 with the H-Anim 1.1 PROTOs). */
#include "hk_anim_export.h"
#include "hk_hanim.h"

#include "hk_geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct hk_ex {
    const hk_export_input *in;
    uint32_t J, S;
    int seg_of_joint[HK_HANIM_MAX_JOINTS]; /* segmentation segment of each joint, or -1 */
    /* per joint: its weights (CSR) */
    uint32_t *off, *idx;
    float *w;
    float *normals; /* 3 * V */
    int *site_joint; /* per landmark: joint whose segment holds the site, -1 = none */
    char (*site_name)[HK_NAME_MAX];
} hk_ex;

static void hk_ex_free(hk_ex *x)
{
    free(x->off);
    free(x->idx);
    free(x->w);
    free(x->normals);
    free(x->site_joint);
    free(x->site_name);
}

static int hk_ex_prepare(hk_ex *x, const hk_export_input *in, hkp_diag *diag)
{
    memset(x, 0, sizeof *x);
    x->in = in;
    const hk_mesh *m = in->mesh;
    const hk_skeleton *sk = in->skel;
    x->J = sk->joint_count;
    uint32_t V = m->vertex_count;
    if (x->J == 0 || x->J > HK_HANIM_MAX_JOINTS * 4) {
        hkp_errf(diag, "the skeleton has %u joints (expected 1..%d)", x->J,
                 HK_HANIM_MAX_JOINTS * 4);
        return -1;
    }
    for (uint32_t j = 0; j < x->J && j < HK_HANIM_MAX_JOINTS; j++)
        x->seg_of_joint[j] = -1;
    if (in->seg)
        for (uint32_t s = 0; s < in->seg->segment_count; s++)
            if (in->seg->segments[s].joint >= 0 &&
                (uint32_t)in->seg->segments[s].joint < x->J &&
                in->seg->segments[s].joint < HK_HANIM_MAX_JOINTS)
                x->seg_of_joint[in->seg->segments[s].joint] = (int)s;
    x->off = calloc((size_t)x->J + 1, sizeof *x->off);
    if (!x->off)
        goto nomem;
    if (in->weights) {
        const hk_weights *w = in->weights;
        uint32_t E = w->entry_count;
        x->idx = malloc((E ? E : 1) * sizeof *x->idx);
        x->w = malloc((E ? E : 1) * sizeof *x->w);
        if (!x->idx || !x->w)
            goto nomem;
        memcpy(x->off, w->joint_offset, ((size_t)x->J + 1) * sizeof *x->off);
        memcpy(x->idx, w->vertex_index, E * sizeof *x->idx);
        memcpy(x->w, w->weight, E * sizeof *x->w);
    } else {
        /* rigid from the segmentation, or everything on the root */
        x->idx = malloc((V ? V : 1) * sizeof *x->idx);
        x->w = malloc((V ? V : 1) * sizeof *x->w);
        uint32_t *jv = malloc((V ? V : 1) * sizeof *jv);
        if (!x->idx || !x->w || !jv) {
            free(jv);
            goto nomem;
        }
        for (uint32_t v = 0; v < V; v++) {
            int j = in->seg ? in->seg->segments[in->seg->vertex_segment[v]].joint : 0;
            jv[v] = j >= 0 && (uint32_t)j < x->J ? (uint32_t)j : 0;
            x->off[jv[v] + 1]++;
        }
        for (uint32_t j = 0; j < x->J; j++)
            x->off[j + 1] += x->off[j];
        uint32_t *fill = calloc((size_t)x->J, sizeof *fill);
        if (!fill) {
            free(jv);
            goto nomem;
        }
        for (uint32_t v = 0; v < V; v++) {
            uint32_t at = x->off[jv[v]] + fill[jv[v]]++;
            x->idx[at] = v;
            x->w[at] = 1.0f;
        }
        free(fill);
        free(jv);
    }
    /* normals: the mesh's, or area-weighted from the faces */
    x->normals = calloc(3 * (size_t)(V ? V : 1), sizeof *x->normals);
    if (!x->normals)
        goto nomem;
    if (m->normals && (m->flags & HK_MESH_NORMALS)) {
        memcpy(x->normals, m->normals, 3 * (size_t)V * sizeof(float));
    } else {
        double *acc = calloc(3 * (size_t)(V ? V : 1), sizeof *acc);
        if (!acc)
            goto nomem;
        for (uint32_t t = 0; t < m->triangle_count; t++) {
            const uint32_t *c = m->triangles + 3 * (size_t)t;
            double nn[3];
            hk_tri_cross(nn, m->positions + 3 * (size_t)c[0], m->positions + 3 * (size_t)c[1],
                         m->positions + 3 * (size_t)c[2]);
            for (int k = 0; k < 3; k++)
                hk_v3_add(acc + 3 * (size_t)c[k], acc + 3 * (size_t)c[k], nn);
        }
        for (uint32_t v = 0; v < V; v++) {
            double *a = acc + 3 * (size_t)v;
            if (hk_v3_normalize(a) == 0)
                hk_v3_set(a, 0, 1, 0);
            for (int k = 0; k < 3; k++)
                x->normals[3 * (size_t)v + k] = (float)a[k];
        }
        free(acc);
    }
    /* sites: the standard segment when the skeleton has it, else the segment of the nearest
     * vertex, else the nearest joint's */
    const hk_landmarks *L = in->landmarks;
    if (L && L->count) {
        x->site_joint = malloc(L->count * sizeof *x->site_joint);
        x->site_name = malloc(L->count * sizeof *x->site_name);
        if (!x->site_joint || !x->site_name)
            goto nomem;
        for (uint32_t i = 0; i < L->count; i++) {
            const hk_landmark *l = &L->items[i];
            x->site_joint[i] = -1;
            if (!(l->flags & HK_LANDMARK_PRESENT) || (l->flags & HK_LANDMARK_DUPLICATE) || !l->name[0])
                continue;
            const char *seg = NULL;
            hk_hanim_site_for(l->name, x->site_name[i], HK_NAME_MAX, &seg);
            for (uint32_t j = 0; j < x->J && seg; j++) {
                int t = hk_hanim_joint_index(sk->joints[j].name);
                if (t >= 0 && !strcmp(hk_hanim_joints[t].segment, seg))
                    x->site_joint[i] = (int)j;
            }
            if (x->site_joint[i] >= 0)
                continue;
            if (in->seg && V) {
                uint32_t bv = 0;
                double bd = INFINITY;
                for (uint32_t v = 0; v < V; v++) {
                    double d = hk_v3_dist2(m->positions + 3 * (size_t)v, l->point);
                    if (d < bd) {
                        bd = d;
                        bv = v;
                    }
                }
                x->site_joint[i] = in->seg->segments[in->seg->vertex_segment[bv]].joint;
            } else {
                double bd = INFINITY;
                for (uint32_t j = 0; j < x->J; j++) {
                    double d = hk_v3_dist2(sk->joints[j].center, l->point);
                    if (d < bd) {
                        bd = d;
                        x->site_joint[i] = (int)j;
                    }
                }
            }
        }
    }
    return 0;
nomem:
    hkp_errf(diag, "out of memory");
    hk_ex_free(x);
    return -1;
}

static const char *hk_seg_name(const hk_ex *x, uint32_t j, int v11)
{
    int t = hk_hanim_joint_index(x->in->skel->joints[j].name);
    if (t >= 0)
        return v11 ? hk_hanim_joints[t].segment11 : hk_hanim_joints[t].segment;
    return x->in->skel->joints[j].name;
}

static const char *hk_joint_name(const hk_ex *x, uint32_t j, int v11)
{
    int t = hk_hanim_joint_index(x->in->skel->joints[j].name);
    if (t >= 0 && v11)
        return hk_hanim_joints[t].name11;
    return x->in->skel->joints[j].name;
}

/* XML attribute text: escape the five specials. */
static void hk_xml(FILE *f, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '\'': fputs("&apos;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*s, f);
        }
    }
}

static void hk_ind(FILE *f, int d)
{
    for (int i = 0; i < d; i++)
        fputs("  ", f);
}

/* ---- X3D --------------------------------------------------------------------------------- */
static void hk_x3d_joint(FILE *f, const hk_ex *x, uint32_t j, int d)
{
    const hk_skeleton *sk = x->in->skel;
    const hk_joint *J = &sk->joints[j];
    hk_ind(f, d);
    fprintf(f, "<HAnimJoint %sDEF='hanim_%s' name='%s' center='%.5f %.5f %.5f'",
            J->parent < 0 ? "containerField='skeleton' " : "", J->name, J->name, J->center[0],
            J->center[1], J->center[2]);
    if (x->off[j + 1] > x->off[j]) {
        fputs("\n", f);
        hk_ind(f, d + 2);
        fputs("skinCoordIndex='", f);
        for (uint32_t k = x->off[j]; k < x->off[j + 1]; k++)
            fprintf(f, "%s%u", k > x->off[j] ? ((k - x->off[j]) % 16 ? " " : "\n") : "",
                    x->idx[k]);
        fputs("'\n", f);
        hk_ind(f, d + 2);
        fputs("skinCoordWeight='", f);
        for (uint32_t k = x->off[j]; k < x->off[j + 1]; k++)
            fprintf(f, "%s%.5g", k > x->off[j] ? ((k - x->off[j]) % 16 ? " " : "\n") : "",
                    (double)x->w[k]);
        fputs("'", f);
    }
    fputs(">\n", f);
    /* the joint's segment, with its sites and the viewing aids */
    hk_ind(f, d + 1);
    fprintf(f, "<HAnimSegment DEF='hanim_%s' name='%s'>\n", hk_seg_name(x, j, 0),
            hk_seg_name(x, j, 0));
    if (x->in->aids) {
        hk_ind(f, d + 2);
        fprintf(f,
                "<Transform translation='%.5f %.5f %.5f'><Shape><Appearance><Material "
                "diffuseColor='1 1 0'/></Appearance><Box size='0.018 0.018 0.018'/></Shape>"
                "</Transform>\n",
                J->center[0], J->center[1], J->center[2]);
    }
    const hk_landmarks *L = x->in->landmarks;
    for (uint32_t i = 0; L && x->site_joint && i < L->count; i++) {
        if (x->site_joint[i] != (int)j)
            continue;
        const hk_landmark *l = &L->items[i];
        hk_ind(f, d + 2);
        fprintf(f, "<HAnimSite DEF='hanim_%s' name='%s' description='", x->site_name[i],
                x->site_name[i]);
        hk_xml(f, l->name);
        fprintf(f, "' translation='%.5f %.5f %.5f'", l->point[0], l->point[1], l->point[2]);
        if (x->in->aids) {
            fputs(">\n", f);
            hk_ind(f, d + 3);
            fputs("<Group><TouchSensor description='", f);
            hk_xml(f, l->name);
            fprintf(f, " (%s): %.4f %.4f %.4f m'/>", x->site_name[i], l->point[0],
                    l->point[1], l->point[2]);
            fputs("<Shape><Appearance><Material diffuseColor='0 0.8 0'/></Appearance>"
                  "<Sphere radius='0.006'/></Shape></Group>\n",
                  f);
            hk_ind(f, d + 2);
            fputs("</HAnimSite>\n", f);
        } else {
            fputs("/>\n", f);
        }
    }
    hk_ind(f, d + 1);
    fputs("</HAnimSegment>\n", f);
    for (uint32_t k = j + 1; k < sk->joint_count; k++)
        if (sk->joints[k].parent == (int)j)
            hk_x3d_joint(f, x, k, d + 1);
    hk_ind(f, d);
    fputs("</HAnimJoint>\n", f);
}

static void hk_write_mesh_arrays(FILE *f, const hk_mesh *m, const float *nrm, int vrml,
                                 int what)
{
    uint32_t V = m->vertex_count;
    if (what == 0)
        for (uint32_t v = 0; v < V; v++)
            fprintf(f, "%s%.5f %.5f %.5f", v ? (v % 4 ? (vrml ? ", " : " ") : (vrml ? ",\n" : "\n")) : "",
                    m->positions[3 * (size_t)v], m->positions[3 * (size_t)v + 1],
                    m->positions[3 * (size_t)v + 2]);
    else if (what == 1)
        for (uint32_t v = 0; v < V; v++)
            fprintf(f, "%s%.4f %.4f %.4f", v ? (v % 4 ? (vrml ? ", " : " ") : (vrml ? ",\n" : "\n")) : "",
                    (double)nrm[3 * (size_t)v], (double)nrm[3 * (size_t)v + 1],
                    (double)nrm[3 * (size_t)v + 2]);
    else if (what == 2)
        for (uint32_t v = 0; v < V; v++)
            fprintf(f, "%s%.3f %.3f %.3f", v ? (v % 4 ? (vrml ? ", " : " ") : (vrml ? ",\n" : "\n")) : "",
                    m->colors[3 * (size_t)v] / 255.0, m->colors[3 * (size_t)v + 1] / 255.0,
                    m->colors[3 * (size_t)v + 2] / 255.0);
    else
        for (uint32_t t = 0; t < m->triangle_count; t++)
            fprintf(f, "%s%u %u %u -1", t ? (t % 6 ? (vrml ? ", " : " ") : (vrml ? ",\n" : "\n")) : "",
                    m->triangles[3 * (size_t)t], m->triangles[3 * (size_t)t + 1],
                    m->triangles[3 * (size_t)t + 2]);
}

hk_status hk_export_x3d(FILE *f, const hk_export_input *in, hkp_diag *diag)
{
    hk_ex x;
    if (hk_ex_prepare(&x, in, diag))
        return HK_ERR_FAILED;
    const hk_mesh *m = in->mesh;
    const hk_skeleton *sk = in->skel;
    const char *title = in->title ? in->title : "body";
    fputs("<?xml version='1.0' encoding='UTF-8'?>\n"
          "<!DOCTYPE X3D PUBLIC 'ISO//Web3D//DTD X3D 4.0//EN' "
          "'https://www.web3d.org/specifications/x3d-4.0.dtd'>\n"
          "<X3D profile='Immersive' version='4.0' "
          "xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance' "
          "xsd:noNamespaceSchemaLocation='https://www.web3d.org/specifications/x3d-4.0.xsd'>\n"
          "  <head>\n    <component name='HAnim' level='1'/>\n    <meta name='title' content='",
          f);
    hk_xml(f, title);
    fprintf(f, "'/>\n    <meta name='generator' content='hanimkit export.x3d'/>\n"
               "    <meta name='description' content='H-Anim 2.0 LOA %u humanoid made from a "
               "3D body scan and its landmarks'/>\n  </head>\n  <Scene>\n",
            sk->loa);
    fputs("    <WorldInfo title='", f);
    hk_xml(f, title);
    fputs("'/>\n    <NavigationInfo type='\"EXAMINE\" \"ANY\"'/>\n", f);
    double top = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        if (m->positions[3 * (size_t)v + 1] > top)
            top = m->positions[3 * (size_t)v + 1];
    fprintf(f,
            "    <Viewpoint description='Front' position='0 %.3f %.3f' "
            "centerOfRotation='0 %.3f 0'/>\n",
            0.55 * top, 2.4 * top, 0.5 * top);
    fprintf(f,
            "    <HAnimHumanoid DEF='hanim_humanoid' name='humanoid' version='2.0' loa='%u' "
            "info='\"humanoidVersion=2.0\" \"generator=hanimkit\"'>\n",
            sk->loa);
    for (uint32_t j = 0; j < sk->joint_count; j++)
        if (sk->joints[j].parent < 0)
            hk_x3d_joint(f, &x, j, 3);
    fputs("      <Coordinate DEF='hanim_skin_coord' containerField='skinCoord' point='", f);
    hk_write_mesh_arrays(f, m, x.normals, 0, 0);
    fputs("'/>\n      <Normal DEF='hanim_skin_normal' containerField='skinNormal' vector='", f);
    hk_write_mesh_arrays(f, m, x.normals, 0, 1);
    fputs("'/>\n      <Shape containerField='skin'>\n        <Appearance><Material "
          "diffuseColor='0.8 0.65 0.55'/></Appearance>\n"
          "        <IndexedFaceSet solid='false' colorPerVertex='true' normalPerVertex='true' "
          "coordIndex='",
          f);
    hk_write_mesh_arrays(f, m, x.normals, 0, 3);
    fputs("'>\n          <Coordinate USE='hanim_skin_coord'/>\n"
          "          <Normal USE='hanim_skin_normal'/>\n",
          f);
    if (m->colors && (m->flags & HK_MESH_COLORS)) {
        fputs("          <Color color='", f);
        hk_write_mesh_arrays(f, m, x.normals, 0, 2);
        fputs("'/>\n", f);
    }
    fputs("        </IndexedFaceSet>\n      </Shape>\n", f);
    for (uint32_t j = 0; j < sk->joint_count; j++)
        fprintf(f, "      <HAnimJoint USE='hanim_%s' containerField='joints'/>\n",
                sk->joints[j].name);
    for (uint32_t j = 0; j < sk->joint_count; j++)
        fprintf(f, "      <HAnimSegment USE='hanim_%s' containerField='segments'/>\n",
                hk_seg_name(&x, j, 0));
    const hk_landmarks *L = in->landmarks;
    for (uint32_t i = 0; L && x.site_joint && i < L->count; i++)
        if (x.site_joint[i] >= 0)
            fprintf(f, "      <HAnimSite USE='hanim_%s' containerField='sites'/>\n",
                    x.site_name[i]);
    hk_anim_export_opts ao = {"hanim_", NULL, NULL, "hanim_motion", in->loop, 6};
    if (in->motion && in->anim == HK_ANIM_HANIM_MOTION &&
        hk_anim_x3d_hanim_motion(f, in->motion, &ao) != 0) {
        hkp_errf(diag, "cannot write the HAnimMotion");
        hk_ex_free(&x);
        return HK_ERR_FAILED;
    }
    fputs("    </HAnimHumanoid>\n", f);
    ao.indent = 4;
    /* ROUTEs name the joints' DEFs, so the interpolators follow the humanoid. */
    if (in->motion && in->anim == HK_ANIM_INTERPOLATORS &&
        hk_anim_x3d_interpolators(f, in->motion, &ao) != 0) {
        hkp_errf(diag, "cannot write the animation interpolators");
        hk_ex_free(&x);
        return HK_ERR_FAILED;
    }
    fputs("  </Scene>\n</X3D>\n", f);
    hk_ex_free(&x);
    return ferror(f) ? -1 : 0;
}

/* ---- VRML97 / H-Anim 1.1 ----------------------------------------------------------------- */
static const char hk_vrml_protos[] =
    "PROTO Joint [\n"
    "  exposedField SFVec3f center 0 0 0\n"
    "  exposedField MFNode children []\n"
    "  exposedField MFFloat llimit []\n"
    "  exposedField SFRotation limitOrientation 0 0 1 0\n"
    "  exposedField SFString name \"\"\n"
    "  exposedField SFRotation rotation 0 0 1 0\n"
    "  exposedField SFVec3f scale 1 1 1\n"
    "  exposedField SFRotation scaleOrientation 0 0 1 0\n"
    "  exposedField MFFloat stiffness [0 0 0]\n"
    "  exposedField SFVec3f translation 0 0 0\n"
    "  exposedField MFFloat ulimit []\n"
    "  exposedField MFInt32 skinCoordIndex []\n"
    "  exposedField MFFloat skinCoordWeight []\n"
    "  eventIn MFNode addChildren\n"
    "  eventIn MFNode removeChildren\n"
    "] {\n"
    "  Transform {\n"
    "    children IS children\n    translation IS translation\n    rotation IS rotation\n"
    "    scale IS scale\n    scaleOrientation IS scaleOrientation\n    center IS center\n"
    "    addChildren IS addChildren\n    removeChildren IS removeChildren\n"
    "  }\n"
    "}\n\n"
    "PROTO Segment [\n"
    "  field SFVec3f bboxCenter 0 0 0\n"
    "  field SFVec3f bboxSize -1 -1 -1\n"
    "  exposedField SFVec3f centerOfMass 0 0 0\n"
    "  exposedField MFNode children []\n"
    "  exposedField SFNode coord NULL\n"
    "  exposedField MFNode displacers []\n"
    "  exposedField SFFloat mass 0\n"
    "  exposedField MFFloat momentsOfInertia [0 0 0 0 0 0 0 0 0]\n"
    "  exposedField SFString name \"\"\n"
    "  eventIn MFNode addChildren\n"
    "  eventIn MFNode removeChildren\n"
    "] {\n"
    "  Group {\n"
    "    children IS children\n    bboxCenter IS bboxCenter\n    bboxSize IS bboxSize\n"
    "    addChildren IS addChildren\n    removeChildren IS removeChildren\n"
    "  }\n"
    "}\n\n"
    "PROTO Site [\n"
    "  exposedField MFNode children []\n"
    "  exposedField SFString name \"\"\n"
    "  exposedField SFVec3f translation 0 0 0\n"
    "  exposedField SFRotation rotation 0 0 1 0\n"
    "  exposedField SFVec3f center 0 0 0\n"
    "  exposedField SFVec3f scale 1 1 1\n"
    "  exposedField SFRotation scaleOrientation 0 0 1 0\n"
    "  eventIn MFNode addChildren\n"
    "  eventIn MFNode removeChildren\n"
    "] {\n"
    "  Transform {\n"
    "    children IS children\n    translation IS translation\n    rotation IS rotation\n"
    "    center IS center\n    scale IS scale\n    scaleOrientation IS scaleOrientation\n"
    "    addChildren IS addChildren\n    removeChildren IS removeChildren\n"
    "  }\n"
    "}\n\n"
    "PROTO Humanoid [\n"
    "  field SFVec3f bboxCenter 0 0 0\n"
    "  field SFVec3f bboxSize -1 -1 -1\n"
    "  exposedField SFVec3f center 0 0 0\n"
    "  exposedField MFString info []\n"
    "  exposedField MFNode joints []\n"
    "  exposedField SFString name \"\"\n"
    "  exposedField SFRotation rotation 0 0 1 0\n"
    "  exposedField SFVec3f scale 1 1 1\n"
    "  exposedField SFRotation scaleOrientation 0 0 1 0\n"
    "  exposedField MFNode segments []\n"
    "  exposedField MFNode sites []\n"
    "  exposedField MFNode skeleton []\n"
    "  exposedField MFNode skin []\n"
    "  exposedField SFNode skinCoord NULL\n"
    "  exposedField SFNode skinNormal NULL\n"
    "  exposedField SFVec3f translation 0 0 0\n"
    "  exposedField SFString version \"1.1\"\n"
    "  exposedField MFNode viewpoints []\n"
    "] {\n"
    "  Transform {\n"
    "    bboxCenter IS bboxCenter\n    bboxSize IS bboxSize\n    center IS center\n"
    "    rotation IS rotation\n    scale IS scale\n    scaleOrientation IS scaleOrientation\n"
    "    translation IS translation\n"
    "    children [\n"
    "      Group { children IS viewpoints }\n"
    "      Group { children IS skeleton }\n"
    "      Group { children IS skin }\n"
    "    ]\n"
    "  }\n"
    "}\n\n";

/* VRML joints carry their H-Anim 1.1 names (l_ankle), the motion the 2.0 ones. */
static void hk_vrml_def(void *user, const hk_motion *m, uint32_t j, char *buf, size_t n)
{
    (void)user;
    int t = hk_hanim_joint_index(m->joints[j].name);
    snprintf(buf, n, "hanim_%s", t >= 0 ? hk_hanim_joints[t].name11 : m->joints[j].name);
}

static void hk_vrml_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void hk_vrml_joint(FILE *f, const hk_ex *x, uint32_t j, int d)
{
    const hk_skeleton *sk = x->in->skel;
    const hk_joint *J = &sk->joints[j];
    const char *jn = hk_joint_name(x, j, 1);
    hk_ind(f, d);
    fprintf(f, "DEF hanim_%s Joint {\n", jn);
    hk_ind(f, d + 1);
    fprintf(f, "name \"%s\"\n", jn);
    hk_ind(f, d + 1);
    fprintf(f, "center %.5f %.5f %.5f\n", J->center[0], J->center[1], J->center[2]);
    if (x->off[j + 1] > x->off[j]) {
        hk_ind(f, d + 1);
        fputs("skinCoordIndex [", f);
        for (uint32_t k = x->off[j]; k < x->off[j + 1]; k++)
            fprintf(f, "%s%u", k > x->off[j] ? ((k - x->off[j]) % 16 ? " " : "\n") : "",
                    x->idx[k]);
        fputs("]\n", f);
        hk_ind(f, d + 1);
        fputs("skinCoordWeight [", f);
        for (uint32_t k = x->off[j]; k < x->off[j + 1]; k++)
            fprintf(f, "%s%.5g", k > x->off[j] ? ((k - x->off[j]) % 16 ? " " : "\n") : "",
                    (double)x->w[k]);
        fputs("]\n", f);
    }
    hk_ind(f, d + 1);
    fputs("children [\n", f);
    const char *sn = hk_seg_name(x, j, 1);
    hk_ind(f, d + 2);
    fprintf(f, "DEF hanim_%s Segment {\n", sn);
    hk_ind(f, d + 3);
    fprintf(f, "name \"%s\"\n", sn);
    hk_ind(f, d + 3);
    fputs("children [\n", f);
    if (x->in->aids) {
        hk_ind(f, d + 4);
        fprintf(f,
                "Transform { translation %.5f %.5f %.5f children Shape { appearance "
                "Appearance { material Material { diffuseColor 1 1 0 } } geometry Box { size "
                "0.018 0.018 0.018 } } }\n",
                J->center[0], J->center[1], J->center[2]);
    }
    const hk_landmarks *L = x->in->landmarks;
    for (uint32_t i = 0; L && x->site_joint && i < L->count; i++) {
        if (x->site_joint[i] != (int)j)
            continue;
        const hk_landmark *l = &L->items[i];
        hk_ind(f, d + 4);
        fprintf(f, "DEF hanim_%s Site { name \"%s\" translation %.5f %.5f %.5f", x->site_name[i],
                x->site_name[i], l->point[0], l->point[1], l->point[2]);
        if (x->in->aids) {
            char desc[256];
            snprintf(desc, sizeof desc, "%s (%s): %.4f %.4f %.4f m", l->name, x->site_name[i],
                     l->point[0], l->point[1], l->point[2]);
            fputs(" children [ Anchor { description ", f);
            hk_vrml_str(f, desc);
            fputs(" children Shape { appearance Appearance { material Material { diffuseColor "
                  "0 0.8 0 } } geometry Sphere { radius 0.006 } } } ]",
                  f);
        }
        fputs(" }\n", f);
    }
    hk_ind(f, d + 3);
    fputs("]\n", f);
    hk_ind(f, d + 2);
    fputs("}\n", f);
    for (uint32_t k = j + 1; k < sk->joint_count; k++)
        if (sk->joints[k].parent == (int)j)
            hk_vrml_joint(f, x, k, d + 2);
    hk_ind(f, d + 1);
    fputs("]\n", f);
    hk_ind(f, d);
    fputs("}\n", f);
}

hk_status hk_export_vrml(FILE *f, const hk_export_input *in, hkp_diag *diag)
{
    hk_ex x;
    if (hk_ex_prepare(&x, in, diag))
        return HK_ERR_FAILED;
    const hk_mesh *m = in->mesh;
    const hk_skeleton *sk = in->skel;
    fputs("#VRML V2.0 utf8\n# H-Anim 1.1 humanoid written by hanimkit export.vrml\n\n", f);
    fputs(hk_vrml_protos, f);
    fputs("WorldInfo { title ", f);
    hk_vrml_str(f, in->title ? in->title : "body");
    fputs(" }\nNavigationInfo { type [\"EXAMINE\" \"ANY\"] }\n", f);
    fputs("DEF hanim_humanoid Humanoid {\n  name \"humanoid\"\n  version \"1.1\"\n"
          "  info [\"humanoidVersion=1.1\" \"generator=hanimkit\"]\n  skeleton [\n",
          f);
    for (uint32_t j = 0; j < sk->joint_count; j++)
        if (sk->joints[j].parent < 0)
            hk_vrml_joint(f, &x, j, 2);
    fputs("  ]\n  skinCoord DEF hanim_skin_coord Coordinate { point [\n", f);
    hk_write_mesh_arrays(f, m, x.normals, 1, 0);
    fputs("\n  ] }\n  skinNormal DEF hanim_skin_normal Normal { vector [\n", f);
    hk_write_mesh_arrays(f, m, x.normals, 1, 1);
    fputs("\n  ] }\n  skin [\n    Shape {\n      appearance Appearance { material Material { "
          "diffuseColor 0.8 0.65 0.55 } }\n      geometry IndexedFaceSet {\n"
          "        solid FALSE\n        coord USE hanim_skin_coord\n"
          "        normal USE hanim_skin_normal\n",
          f);
    if (m->colors && (m->flags & HK_MESH_COLORS)) {
        fputs("        color Color { color [\n", f);
        hk_write_mesh_arrays(f, m, x.normals, 1, 2);
        fputs("\n        ] }\n", f);
    }
    fputs("        coordIndex [\n", f);
    hk_write_mesh_arrays(f, m, x.normals, 1, 3);
    fputs("\n        ]\n      }\n    }\n  ]\n  joints [\n", f);
    for (uint32_t j = 0; j < sk->joint_count; j++)
        fprintf(f, "    USE hanim_%s\n", hk_joint_name(&x, j, 1));
    fputs("  ]\n  segments [\n", f);
    for (uint32_t j = 0; j < sk->joint_count; j++)
        fprintf(f, "    USE hanim_%s\n", hk_seg_name(&x, j, 1));
    fputs("  ]\n  sites [\n", f);
    const hk_landmarks *L = in->landmarks;
    for (uint32_t i = 0; L && x.site_joint && i < L->count; i++)
        if (x.site_joint[i] >= 0)
            fprintf(f, "    USE hanim_%s\n", x.site_name[i]);
    fputs("  ]\n}\n", f);
    hk_anim_export_opts ao = {NULL, hk_vrml_def, NULL, "hanim_motion", in->loop, 0};
    if (in->motion && in->anim != HK_ANIM_NONE &&
        hk_anim_vrml_interpolators(f, in->motion, &ao) != 0) {
        hkp_errf(diag, "cannot write the animation interpolators");
        hk_ex_free(&x);
        return HK_ERR_FAILED;
    }
    hk_ex_free(&x);
    return ferror(f) ? -1 : 0;
}
