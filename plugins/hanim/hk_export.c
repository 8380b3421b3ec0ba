/* export.x3d (X3D 4.0 XML, H-Anim 2.0) and export.vrml (VRML97 with the H-Anim 1.1 PROTOs),
 * writers over the humanoid model (hk_model.h). */
#include "hk_model.h"

#include "hk_geom.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* XML attribute text: escape the five specials. */
static void hkp_xml(FILE *f, const char *s)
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

static void hkp_ind(FILE *f, int d)
{
    for (int i = 0; i < d; i++)
        fputs("  ", f);
}

/* ---- X3D --------------------------------------------------------------------------------- */
static void hkp_write_skin(FILE *f, const hkp_model *x, uint32_t j, int d, int vrml)
{
    const uint32_t *off = x->skin_offset;
    hkp_ind(f, d);
    fputs(vrml ? "skinCoordIndex [" : "skinCoordIndex='", f);
    for (uint32_t k = off[j]; k < off[j + 1]; k++)
        fprintf(f, "%s%u", k > off[j] ? ((k - off[j]) % 16 ? " " : "\n") : "",
                x->skin_vertex[k]);
    fputs(vrml ? "]\n" : "'\n", f);
    hkp_ind(f, d);
    fputs(vrml ? "skinCoordWeight [" : "skinCoordWeight='", f);
    for (uint32_t k = off[j]; k < off[j + 1]; k++)
        fprintf(f, "%s%.5g", k > off[j] ? ((k - off[j]) % 16 ? " " : "\n") : "",
                (double)x->skin_weight[k]);
    fputs(vrml ? "]\n" : "'", f);
}

static void hkp_x3d_joint(FILE *f, const hkp_model *x, uint32_t j, int d)
{
    const hkp_model_joint *J = &x->joints[j];
    hkp_ind(f, d);
    fprintf(f, "<HAnimJoint %sDEF='hanim_%s' name='%s' center='%.5f %.5f %.5f'",
            J->parent < 0 ? "containerField='skeleton' " : "", J->name, J->name, J->center[0],
            J->center[1], J->center[2]);
    if (x->skin_offset[j + 1] > x->skin_offset[j]) {
        fputs("\n", f);
        hkp_write_skin(f, x, j, d + 2, 0);
    }
    fputs(">\n", f);
    /* the joint's segment, with its sites and the viewing aids */
    hkp_ind(f, d + 1);
    fprintf(f, "<HAnimSegment DEF='hanim_%s' name='%s'>\n", J->segment,
            J->segment);
    if (x->in->aids) {
        hkp_ind(f, d + 2);
        fprintf(f,
                "<Transform translation='%.5f %.5f %.5f'><Shape><Appearance><Material "
                "diffuseColor='1 1 0'/></Appearance><Box size='0.018 0.018 0.018'/></Shape>"
                "</Transform>\n",
                J->center[0], J->center[1], J->center[2]);
    }
    for (uint32_t i = 0; i < x->site_count; i++) {
        const hkp_model_site *l = &x->sites[i];
        if (l->joint != j)
            continue;
        hkp_ind(f, d + 2);
        fprintf(f, "<HAnimSite DEF='hanim_%s' name='%s' description='", l->name, l->name);
        hkp_xml(f, l->caesar);
        fprintf(f, "' translation='%.5f %.5f %.5f'", l->point[0], l->point[1], l->point[2]);
        if (x->in->aids) {
            fputs(">\n", f);
            hkp_ind(f, d + 3);
            fputs("<Group><TouchSensor description='", f);
            hkp_xml(f, l->caesar);
            fprintf(f, " (%s): %.4f %.4f %.4f m'/>", l->name, l->point[0],
                    l->point[1], l->point[2]);
            fputs("<Shape><Appearance><Material diffuseColor='0 0.8 0'/></Appearance>"
                  "<Sphere radius='0.006'/></Shape></Group>\n",
                  f);
            hkp_ind(f, d + 2);
            fputs("</HAnimSite>\n", f);
        } else {
            fputs("/>\n", f);
        }
    }
    hkp_ind(f, d + 1);
    fputs("</HAnimSegment>\n", f);
    for (uint32_t k = j + 1; k < x->joint_count; k++)
        if (x->joints[k].parent == (int)j)
            hkp_x3d_joint(f, x, k, d + 1);
    hkp_ind(f, d);
    fputs("</HAnimJoint>\n", f);
}

static void hkp_write_mesh_arrays(FILE *f, const hk_mesh *m, const float *nrm, int vrml,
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

/* The model's viewpoints: fixed ones at the top level; the following one inside a Transform
 * that the root's translation interpolator drives (hkp_write_follow_route), so it keeps the
 * walking body in frame. Without interpolators there is nothing to follow: it is left out. */
static int hkp_follows(const hkp_model *x)
{
    if (!x->has_anim || x->in->anim != HK_ANIM_INTERPOLATORS)
        return -1;
    for (uint32_t t = 0; t < x->anim.track_count; t++)
        if (x->anim.tracks[t].joint >= 0 && x->joints[x->anim.tracks[t].joint].parent < 0 &&
            x->anim.tracks[t].translation)
            return x->anim.tracks[t].joint;
    return -1;
}

static void hkp_write_views(FILE *f, const hkp_model *x, int vrml)
{
    int follow = hkp_follows(x);
    for (uint32_t i = 0; i < x->view_count; i++) {
        const hkp_model_view *v = &x->views[i];
        if (v->follow && follow < 0)
            continue;
        double p[3], c[3];
        hkp_v3_copy(p, v->position);
        hkp_v3_copy(c, v->center);
        if (v->follow) {
            /* the Transform adds the root's displacement to its rest centre */
            hkp_v3_add(p, p, x->joints[follow].center);
            hkp_v3_add(c, c, x->joints[follow].center);
        }
        if (vrml)
            fprintf(f, "%sViewpoint { description \"%s\" position %.4f %.4f %.4f orientation "
                    "%.4f %.4f %.4f %.6f fieldOfView %.6f }%s\n",
                    v->follow ? "DEF hanim_follow Transform { children " : "", v->name, p[0],
                    p[1], p[2], v->orientation[0], v->orientation[1], v->orientation[2],
                    v->orientation[3], v->fov, v->follow ? " }" : "");
        else
            fprintf(f, "    %s<Viewpoint description='%s' position='%.4f %.4f %.4f' "
                    "orientation='%.4f %.4f %.4f %.6f' centerOfRotation='%.4f %.4f %.4f' "
                    "fieldOfView='%.6f'/>%s\n",
                    v->follow ? "<Transform DEF='hanim_follow'>" : "", v->name, p[0], p[1],
                    p[2], v->orientation[0], v->orientation[1], v->orientation[2],
                    v->orientation[3], c[0], c[1], c[2], v->fov,
                    v->follow ? "</Transform>" : "");
    }
}

static void hkp_write_follow_route(FILE *f, const hkp_model *x, const char *anim, int vrml)
{
    int r = hkp_follows(x);
    if (r < 0)
        return;
    const char *root = x->joints[r].name;
    if (vrml)
        fprintf(f, "ROUTE %s_%s_translation.value_changed TO hanim_follow.set_translation\n",
                anim, root);
    else
        fprintf(f, "    <ROUTE fromNode='%s_%s_translation' fromField='value_changed' "
                "toNode='hanim_follow' toField='set_translation'/>\n", anim, root);
}

hk_status hkp_export_x3d(FILE *f, const hkp_model *x, hkp_diag *diag)
{
    const hkp_export_input *in = x->in;
    const hk_mesh *m = x->mesh;
    const char *title = in->title ? in->title : "body";
    fputs("<?xml version='1.0' encoding='UTF-8'?>\n"
          "<!DOCTYPE X3D PUBLIC 'ISO//Web3D//DTD X3D 4.0//EN' "
          "'https://www.web3d.org/specifications/x3d-4.0.dtd'>\n"
          "<X3D profile='Immersive' version='4.0' "
          "xmlns:xsd='http://www.w3.org/2001/XMLSchema-instance' "
          "xsd:noNamespaceSchemaLocation='https://www.web3d.org/specifications/x3d-4.0.xsd'>\n"
          "  <head>\n    <component name='HAnim' level='1'/>\n    <meta name='title' content='",
          f);
    hkp_xml(f, title);
    fprintf(f, "'/>\n    <meta name='generator' content='hanimkit export.x3d'/>\n"
               "    <meta name='description' content='H-Anim 2.0 LOA %u humanoid made from a "
               "3D body scan and its landmarks'/>\n  </head>\n  <Scene>\n",
            x->loa);
    fputs("    <WorldInfo title='", f);
    hkp_xml(f, title);
    fputs("'/>\n    <NavigationInfo type='\"EXAMINE\" \"ANY\"'/>\n", f);
    hkp_write_views(f, x, 0);
    fprintf(f,
            "    <HAnimHumanoid DEF='hanim_humanoid' name='humanoid' version='2.0' loa='%u' "
            "info='\"humanoidVersion=2.0\" \"generator=hanimkit\"'>\n",
            x->loa);
    for (uint32_t j = 0; j < x->joint_count; j++)
        if (x->joints[j].parent < 0)
            hkp_x3d_joint(f, x, j, 3);
    fputs("      <Coordinate DEF='hanim_skin_coord' containerField='skinCoord' point='", f);
    hkp_write_mesh_arrays(f, m, x->normals, 0, 0);
    fputs("'/>\n      <Normal DEF='hanim_skin_normal' containerField='skinNormal' vector='", f);
    hkp_write_mesh_arrays(f, m, x->normals, 0, 1);
    fputs("'/>\n      <Shape containerField='skin'>\n        <Appearance><Material "
          "diffuseColor='0.8 0.65 0.55'/></Appearance>\n"
          "        <IndexedFaceSet solid='false' colorPerVertex='true' normalPerVertex='true' "
          "coordIndex='",
          f);
    hkp_write_mesh_arrays(f, m, x->normals, 0, 3);
    fputs("'>\n          <Coordinate USE='hanim_skin_coord'/>\n"
          "          <Normal USE='hanim_skin_normal'/>\n",
          f);
    if (m->colors && (m->flags & HK_MESH_COLORS)) {
        fputs("          <Color color='", f);
        hkp_write_mesh_arrays(f, m, x->normals, 0, 2);
        fputs("'/>\n", f);
    }
    fputs("        </IndexedFaceSet>\n      </Shape>\n", f);
    for (uint32_t j = 0; j < x->joint_count; j++)
        fprintf(f, "      <HAnimJoint USE='hanim_%s' containerField='joints'/>\n",
                x->joints[j].name);
    for (uint32_t j = 0; j < x->joint_count; j++)
        fprintf(f, "      <HAnimSegment USE='hanim_%s' containerField='segments'/>\n",
                x->joints[j].segment);
    for (uint32_t i = 0; i < x->site_count; i++)
        fprintf(f, "      <HAnimSite USE='hanim_%s' containerField='sites'/>\n",
                x->sites[i].name);
    hkp_anim_export_opts ao = {"hanim_", NULL, NULL, "hanim_motion", in->loop, 6};
    if (x->has_anim && in->anim == HK_ANIM_HANIM_MOTION &&
        hkp_anim_x3d_hanim_motion(f, x->anim.motion, &ao) != 0) {
        return hkp_fail(diag, HK_ERR_FAILED, "cannot write the HAnimMotion");
    }
    fputs("    </HAnimHumanoid>\n", f);
    ao.indent = 4;
    /* ROUTEs name the joints' DEFs, so the interpolators follow the humanoid. */
    if (x->has_anim && in->anim == HK_ANIM_INTERPOLATORS &&
        hkp_anim_x3d_interpolators(f, &x->anim, &ao) != 0) {
        return hkp_fail(diag, HK_ERR_FAILED, "cannot write the animation interpolators");
    }
    hkp_write_follow_route(f, x, "hanim_motion", 0);
    fputs("  </Scene>\n</X3D>\n", f);
    return ferror(f) ? hkp_fail(diag, HK_ERR_FAILED, "write error") : HK_OK;
}

/* ---- VRML97 / H-Anim 1.1 ----------------------------------------------------------------- */
static const char hkp_vrml_protos[] =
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
static void hkp_vrml_def(void *user, const char *joint, char *buf, size_t n)
{
    (void)user;
    int t = hkp_hanim_joint_index(joint);
    snprintf(buf, n, "hanim_%s", t >= 0 ? hkp_hanim_joints[t].name11 : joint);
}

static void hkp_vrml_str(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

/* A Segment's own piece of the skin: the triangles its joint owns, with every vertex they use
 * copied in (vertices on a segment border appear in both pieces, so at rest the surface is
 * closed), in the joint's frame (H-Anim 1.1 Joints have no rest rotation, so the joint's frame
 * at rest is the body's). local is a vertex_count scratch array of UINT32_MAX. */
static void hkp_vrml_segment_skin(FILE *f, const hkp_model *x, uint32_t j, int d, uint32_t *local,
                                 uint32_t *verts)
{
    const hk_mesh *m = x->mesh;
    uint32_t b = x->joint_tri_offset[j], e = x->joint_tri_offset[j + 1], nv = 0;
    if (b == e)
        return;
    for (uint32_t k = b; k < e; k++)
        for (int c = 0; c < 3; c++) {
            uint32_t v = m->triangles[3 * (size_t)x->joint_tris[k] + c];
            if (local[v] == UINT32_MAX) {
                local[v] = nv;
                verts[nv++] = v;
            }
        }
    hkp_ind(f, d);
    fputs("Shape {\n", f);
    hkp_ind(f, d + 1);
    fputs("appearance Appearance { material Material { diffuseColor 0.8 0.65 0.55 } }\n", f);
    hkp_ind(f, d + 1);
    fputs("geometry IndexedFaceSet {\n", f);
    hkp_ind(f, d + 2);
    fputs("solid FALSE\n", f);
    hkp_ind(f, d + 2);
    fputs("coord Coordinate { point [\n", f);
    for (uint32_t i = 0; i < nv; i++) {
        const double *p = m->positions + 3 * (size_t)verts[i];
        fprintf(f, "%s%.5f %.5f %.5f", i ? (i % 4 ? ", " : ",\n") : "", p[0], p[1], p[2]);
    }
    fputs(" ] }\n", f);
    hkp_ind(f, d + 2);
    fputs("normal Normal { vector [\n", f);
    for (uint32_t i = 0; i < nv; i++) {
        const float *q = x->normals + 3 * (size_t)verts[i];
        fprintf(f, "%s%.4f %.4f %.4f", i ? (i % 4 ? ", " : ",\n") : "", (double)q[0],
                (double)q[1], (double)q[2]);
    }
    fputs(" ] }\n", f);
    if (m->colors && (m->flags & HK_MESH_COLORS)) {
        hkp_ind(f, d + 2);
        fputs("color Color { color [\n", f);
        for (uint32_t i = 0; i < nv; i++) {
            const uint8_t *c = m->colors + 3 * (size_t)verts[i];
            fprintf(f, "%s%.3f %.3f %.3f", i ? (i % 4 ? ", " : ",\n") : "", c[0] / 255.0,
                    c[1] / 255.0, c[2] / 255.0);
        }
        fputs(" ] }\n", f);
    }
    hkp_ind(f, d + 2);
    fputs("coordIndex [\n", f);
    for (uint32_t k = b; k < e; k++) {
        const uint32_t *c = m->triangles + 3 * (size_t)x->joint_tris[k];
        fprintf(f, "%s%u %u %u -1", k > b ? ((k - b) % 6 ? ", " : ",\n") : "", local[c[0]],
                local[c[1]], local[c[2]]);
    }
    fputs(" ]\n", f);
    hkp_ind(f, d + 1);
    fputs("}\n", f);
    hkp_ind(f, d);
    fputs("}\n", f);
    for (uint32_t i = 0; i < nv; i++)
        local[verts[i]] = UINT32_MAX;
}

static void hkp_vrml_joint(FILE *f, const hkp_model *x, uint32_t j, int d, uint32_t *local,
                          uint32_t *verts)
{
    const hkp_model_joint *J = &x->joints[j];
    const char *jn = J->name11;
    hkp_ind(f, d);
    fprintf(f, "DEF hanim_%s Joint {\n", jn);
    hkp_ind(f, d + 1);
    fprintf(f, "name \"%s\"\n", jn);
    hkp_ind(f, d + 1);
    fprintf(f, "center %.5f %.5f %.5f\n", J->center[0], J->center[1], J->center[2]);
    if (!local && x->skin_offset[j + 1] > x->skin_offset[j])
        hkp_write_skin(f, x, j, d + 1, 1);
    hkp_ind(f, d + 1);
    fputs("children [\n", f);
    const char *sn = J->segment11;
    hkp_ind(f, d + 2);
    fprintf(f, "DEF hanim_%s Segment {\n", sn);
    hkp_ind(f, d + 3);
    fprintf(f, "name \"%s\"\n", sn);
    hkp_ind(f, d + 3);
    fputs("children [\n", f);
    if (x->in->aids) {
        hkp_ind(f, d + 4);
        fprintf(f,
                "Transform { translation %.5f %.5f %.5f children Shape { appearance "
                "Appearance { material Material { diffuseColor 1 1 0 } } geometry Box { size "
                "0.018 0.018 0.018 } } }\n",
                J->center[0], J->center[1], J->center[2]);
    }
    if (local)
        hkp_vrml_segment_skin(f, x, j, d + 4, local, verts);
    for (uint32_t i = 0; i < x->site_count; i++) {
        const hkp_model_site *l = &x->sites[i];
        if (l->joint != j)
            continue;
        hkp_ind(f, d + 4);
        fprintf(f, "DEF hanim_%s Site { name \"%s\" translation %.5f %.5f %.5f", l->name,
                l->name, l->point[0], l->point[1], l->point[2]);
        if (x->in->aids) {
            char desc[256];
            snprintf(desc, sizeof desc, "%s (%s): %.4f %.4f %.4f m", l->caesar, l->name,
                     l->point[0], l->point[1], l->point[2]);
            fputs(" children [ Anchor { description ", f);
            hkp_vrml_str(f, desc);
            fputs(" children Shape { appearance Appearance { material Material { diffuseColor "
                  "0 0.8 0 } } geometry Sphere { radius 0.006 } } } ]",
                  f);
        }
        fputs(" }\n", f);
    }
    hkp_ind(f, d + 3);
    fputs("]\n", f);
    hkp_ind(f, d + 2);
    fputs("}\n", f);
    for (uint32_t k = j + 1; k < x->joint_count; k++)
        if (x->joints[k].parent == (int)j)
            hkp_vrml_joint(f, x, k, d + 2, local, verts);
    hkp_ind(f, d + 1);
    fputs("]\n", f);
    hkp_ind(f, d);
    fputs("}\n", f);
}

/* One skin over all joints, deformed by the joints' skinCoordIndex/skinCoordWeight (only
 * browsers that implement H-Anim skinning deform it). */
static void hkp_vrml_seamless_skin(FILE *f, const hkp_model *x)
{
    const hk_mesh *m = x->mesh;
    fputs("  ]\n  skinCoord DEF hanim_skin_coord Coordinate { point [\n", f);
    hkp_write_mesh_arrays(f, m, x->normals, 1, 0);
    fputs("\n  ] }\n  skinNormal DEF hanim_skin_normal Normal { vector [\n", f);
    hkp_write_mesh_arrays(f, m, x->normals, 1, 1);
    fputs("\n  ] }\n  skin [\n    Shape {\n      appearance Appearance { material Material { "
          "diffuseColor 0.8 0.65 0.55 } }\n      geometry IndexedFaceSet {\n"
          "        solid FALSE\n        coord USE hanim_skin_coord\n"
          "        normal USE hanim_skin_normal\n",
          f);
    if (m->colors && (m->flags & HK_MESH_COLORS)) {
        fputs("        color Color { color [\n", f);
        hkp_write_mesh_arrays(f, m, x->normals, 1, 2);
        fputs("\n        ] }\n", f);
    }
    fputs("        coordIndex [\n", f);
    hkp_write_mesh_arrays(f, m, x->normals, 1, 3);
    fputs("\n        ]\n      }\n    }\n  ]\n", f);
}

hk_status hkp_export_vrml(FILE *f, const hkp_model *x, hkp_diag *diag)
{
    const hkp_export_input *in = x->in;
    fputs("#VRML V2.0 utf8\n# H-Anim 1.1 humanoid written by hanimkit export.vrml\n\n", f);
    fputs(hkp_vrml_protos, f);
    fputs("WorldInfo { title ", f);
    hkp_vrml_str(f, in->title ? in->title : "body");
    fputs(" }\nNavigationInfo { type [\"EXAMINE\" \"ANY\"] }\n", f);
    hkp_write_views(f, x, 1);
    fputs("DEF hanim_humanoid Humanoid {\n  name \"humanoid\"\n  version \"1.1\"\n"
          "  info [\"humanoidVersion=1.1\" \"generator=hanimkit\"]\n  skeleton [\n",
          f);
    uint32_t *local = NULL, *verts = NULL;
    if (in->skin_segments) {
        size_t V = x->vertex_count ? x->vertex_count : 1;
        local = malloc(V * sizeof *local);
        verts = malloc(V * sizeof *verts);
        if (!local || !verts) {
            free(local);
            free(verts);
            return hkp_fail(diag, HK_ERR_NOMEM, "out of memory for the segment pieces");
        }
        memset(local, 0xff, V * sizeof *local);
    }
    for (uint32_t j = 0; j < x->joint_count; j++)
        if (x->joints[j].parent < 0)
            hkp_vrml_joint(f, x, j, 2, local, verts);
    free(local);
    free(verts);
    if (in->skin_segments)
        fputs("  ]\n", f);
    else
        hkp_vrml_seamless_skin(f, x);
    fputs("  joints [\n", f);
    for (uint32_t j = 0; j < x->joint_count; j++)
        fprintf(f, "    USE hanim_%s\n", x->joints[j].name11);
    fputs("  ]\n  segments [\n", f);
    for (uint32_t j = 0; j < x->joint_count; j++)
        fprintf(f, "    USE hanim_%s\n", x->joints[j].segment11);
    fputs("  ]\n  sites [\n", f);
    for (uint32_t i = 0; i < x->site_count; i++)
        fprintf(f, "    USE hanim_%s\n", x->sites[i].name);
    fputs("  ]\n}\n", f);
    hkp_anim_export_opts ao = {NULL, hkp_vrml_def, NULL, "hanim_motion", in->loop, 0};
    if (x->has_anim && hkp_anim_vrml_interpolators(f, &x->anim, &ao) != 0) {
        return hkp_fail(diag, HK_ERR_FAILED, "cannot write the animation interpolators");
    }
    hkp_write_follow_route(f, x, "hanim_motion", 1);
    return ferror(f) ? hkp_fail(diag, HK_ERR_FAILED, "write error") : HK_OK;
}
