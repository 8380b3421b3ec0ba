/* hanimkit-io: the stage wrappers around the format core in hk_io.h. */
#include "hk_io.h"

#include <hanimkit/hanimkit_plugin.h>

#include <string.h>

/* The mesh a reader wrote straight into host memory goes into the body, with its reference
 * copy. */
static hk_status store_mesh(hk_ctx *ctx, const hk_host *host, hk_body *body, hk_mesh *m,
                            const hkp_io_read_info *io)
{
    /* A few faces with 0-2 corners are scanner noise; many mean the file is not what it claims. */
    double share = io->dropped_faces
                       ? (double)io->dropped_faces / ((double)io->dropped_faces + m->triangle_count)
                       : 0.0;
    host->metric(ctx, "dropped_faces", (double)io->dropped_faces, "faces");
    double max_share = host->opt_double(ctx, "max_dropped_face_share");
    if (share > max_share)
        HK_FAIL(host, ctx, HK_ERR_INPUT,
                "%s: %u faces have fewer than 3 corners, %.2f%% of the %u faces read, more than "
                "max_dropped_face_share = %g%%",
                host->opt_string(ctx, "path"), io->dropped_faces, 100.0 * share,
                io->dropped_faces + m->triangle_count, 100.0 * max_share);
    body->mesh = m;
    if (!body->reference) {
        body->reference = host->mesh_copy(ctx, m);
        if (!body->reference)
            HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for the reference mesh copy");
    }
    if (io->units[0])
        host->meta_set(ctx, "units.mesh", io->units);
    host->metric(ctx, "vertices", (double)m->vertex_count, "");
    host->metric(ctx, "triangles", (double)m->triangle_count, "");
    host->log(ctx, HK_LOG_INFO, "%u vertices, %u triangles%s%s%s%s", m->vertex_count,
              m->triangle_count, (m->flags & HK_MESH_NORMALS) ? ", normals" : "",
              (m->flags & HK_MESH_COLORS) ? ", colours" : "", io->units[0] ? ", units " : "",
              io->units);
    return HK_OK;
}

static hk_status run_read_ply(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_host_ref w = {ctx, host};
    hkp_diag diag = {{0}, hkp_warn_to_host, &w};
    hkp_ply_read_opts o = {host->opt_bool(ctx, "keep_normals"), host->opt_bool(ctx, "keep_colors")};
    hkp_mesh_alloc alloc = {hkp_mesh_new_host, &w, NULL};
    hk_mesh *m;
    hkp_io_read_info io;
    hk_status rc = hkp_ply_read_file(host->opt_string(ctx, "path"), &o, &alloc, &m, &io, &diag);
    if (rc)
        HK_FAIL(host, ctx, rc == HK_ERR_NOMEM ? HK_ERR_NOMEM : HK_ERR_INPUT, "%s", diag.err);
    hk_status s = store_mesh(ctx, host, body, m, &io);
    /* the scan the body came from, for exporters (a later reference read keeps the first) */
    if (s == HK_OK && !host->meta_get(ctx, "source"))
        host->meta_set(ctx, "source", host->opt_string(ctx, "path"));
    return s;
}

static hk_status run_read_obj(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_host_ref w = {ctx, host};
    hkp_diag diag = {{0}, hkp_warn_to_host, &w};
    hkp_mesh_alloc alloc = {hkp_mesh_new_host, &w, NULL};
    hk_mesh *m;
    hkp_io_read_info io;
    hk_status rc = hkp_obj_read_file(host->opt_string(ctx, "path"), &alloc, &m, &io, &diag);
    if (rc)
        HK_FAIL(host, ctx, rc == HK_ERR_NOMEM ? HK_ERR_NOMEM : HK_ERR_INPUT, "%s", diag.err);
    return store_mesh(ctx, host, body, m, &io);
}

static hk_status run_write_ply(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const char *tmp = host->output_path(ctx, host->opt_string(ctx, "path"));
    if (!tmp)
        return HK_ERR_INPUT;
    hkp_ply_write_opts o = {0};
    o.ascii = strcmp(host->opt_string(ctx, "format"), "ascii") == 0;
    o.normals = host->opt_bool(ctx, "normals");
    o.colors = host->opt_bool(ctx, "colors");
    o.doubles = strcmp(host->opt_string(ctx, "precision"), "double") == 0;
    o.units = host->meta_get(ctx, "units.mesh");
    hk_mesh posed = *body->mesh;
    const char *pose = host->opt_string(ctx, "pose");
    if (*pose) {
        /* the same triangles and colours over a deformer's posed vertices; the rest normals
         * would be wrong there, so none are written */
        const hk_poses *ps = body->poses;
        if (!ps || ps->vertex_count != posed.vertex_count)
            HK_FAIL(host, ctx, HK_ERR_INPUT,
                    "pose '%s' asked for, but the body has no posed meshes (run "
                    "pose.test or pose.frames, then deform.lbs or deform.dqs)",
                    pose);
        uint32_t i = 0;
        while (i < ps->pose_count && strcmp(ps->poses[i].name, pose))
            i++;
        if (i == ps->pose_count)
            HK_FAIL(host, ctx, HK_ERR_INPUT, "no pose named '%s' among the %u poses",
                    pose, ps->pose_count);
        posed.positions = ps->positions + (size_t)i * posed.vertex_count * 3;
        posed.normals = NULL;
        posed.flags &= ~(uint32_t)HK_MESH_NORMALS;
    }
    hkp_diag diag = {{0}, NULL, NULL};
    if (hkp_ply_write_file(tmp, &posed, &o, &diag))
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s", diag.err);
    return HK_OK;
}

static hk_status run_write_obj(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const char *tmp = host->output_path(ctx, host->opt_string(ctx, "path"));
    if (!tmp)
        return HK_ERR_INPUT;
    hkp_obj_write_opts o = {host->opt_bool(ctx, "normals"), host->opt_bool(ctx, "colors"),
                           strcmp(host->opt_string(ctx, "precision"), "double") == 0};
    hkp_diag diag = {{0}, NULL, NULL};
    if (hkp_obj_write_file(tmp, body->mesh, &o, &diag))
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s", diag.err);
    return HK_OK;
}

static hk_status store_landmarks(hk_ctx *ctx, const hk_host *host, hk_body *body,
                                 hkp_io_landmarks *io)
{
    hk_landmarks *l = host->landmarks_new(ctx, io->count);
    if (!l)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "out of memory for %u landmarks", io->count);
    memcpy(l->items, io->items, io->count * sizeof(hk_landmark));
    body->landmarks = l;
    host->meta_set(ctx, "units.landmarks", io->units);
    uint32_t present = 0;
    for (uint32_t i = 0; i < io->count; i++)
        present += (io->items[i].flags & HK_LANDMARK_PRESENT) != 0;
    host->metric(ctx, "landmarks_present", present, "");
    host->metric(ctx, "landmarks_unmatched", io->unmatched, "");
    host->log(ctx, HK_LOG_INFO, "%u landmarks (%u present, %u unmatched, %u duplicates), %s",
              io->count, present, io->unmatched, io->duplicates, io->units);
    return HK_OK;
}

static hk_status run_read_lnd(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_host_ref w = {ctx, host};
    hkp_diag diag = {{0}, hkp_warn_to_host, &w};
    hkp_io_landmarks io;
    if (hkp_lnd_read_file(host->opt_string(ctx, "path"), &io, &diag))
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", diag.err);
    hk_status s = store_landmarks(ctx, host, body, &io);
    hkp_io_landmarks_free(&io);
    return s;
}

static hk_status run_read_landmarks(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    hkp_host_ref w = {ctx, host};
    hkp_diag diag = {{0}, hkp_warn_to_host, &w};
    const char *u = host->opt_string(ctx, "units");
    double scale = strcmp(u, "cm") == 0 ? 10.0 : 1.0;
    const char *units = strcmp(u, "m") == 0 ? "m" : "mm";
    hkp_io_landmarks io;
    if (hkp_lmcsv_read_file(host->opt_string(ctx, "path"), scale, units, &io, &diag))
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s", diag.err);
    hk_status s = store_landmarks(ctx, host, body, &io);
    hkp_io_landmarks_free(&io);
    return s;
}

static hk_status run_write_landmarks(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const char *tmp = host->output_path(ctx, host->opt_string(ctx, "path"));
    if (!tmp)
        return HK_ERR_INPUT;
    const char *u = host->meta_get(ctx, "units.landmarks");
    double scale = 1.0;
    if (u && strcmp(u, "mm") == 0)
        scale = 0.001;
    else if (!u || strcmp(u, "m") != 0)
        host->log(ctx, HK_LOG_WARN, "landmark units %s%s%s; writing the values as metres",
                  u ? "'" : "not set", u ? u : "", u ? "' unknown" : "");
    hkp_diag diag = {{0}, NULL, NULL};
    if (hkp_lm_write_tsv(tmp, body->landmarks->items, body->landmarks->count, scale, &diag))
        HK_FAIL(host, ctx, HK_ERR_FAILED, "%s", diag.err);
    return HK_OK;
}

static const hk_option_spec read_ply_opts[] = {
    HK_OPTION_PATH("path", NULL, "PLY file to read (.ply or gzip-compressed .ply.gz)"),
    HK_OPTION_DOUBLE("max_dropped_face_share", "0.01", 0, 1,
                     "fail when more than this share of the faces have fewer than 3 corners"),
    HK_OPTION_BOOL("keep_normals", "true", "keep per-vertex normals nx/ny/nz when present"),
    HK_OPTION_BOOL("keep_colors", "true", "keep per-vertex colours when present"),
};
static const hk_option_spec write_ply_opts[] = {
    HK_OPTION_OUTPUT("path", NULL, "PLY file to write"),
    HK_OPTION_ENUM("format", "binary", "binary|ascii", "binary (little endian) or ascii"),
    HK_OPTION_BOOL("normals", "true", "write normals when the mesh has them"),
    HK_OPTION_BOOL("colors", "true", "write colours when the mesh has them"),
    HK_OPTION_ENUM("precision", "float", "float|double", "type of the written positions"),
    HK_OPTION_STRING("pose", "", "write this pose's posed mesh (from deform.lbs/dqs) instead "
                                 "of the rest mesh; empty: the rest mesh"),
};
static const hk_option_spec read_obj_opts[] = {
    HK_OPTION_PATH("path", NULL, "Wavefront OBJ file to read"),
    HK_OPTION_DOUBLE("max_dropped_face_share", "0.01", 0, 1,
                     "fail when more than this share of the faces have fewer than 3 corners"),
};
static const hk_option_spec write_obj_opts[] = {
    HK_OPTION_OUTPUT("path", NULL, "Wavefront OBJ file to write"),
    HK_OPTION_BOOL("normals", "true", "write vn lines when the mesh has normals"),
    HK_OPTION_BOOL("colors", "true", "write 'v x y z r g b' (0..1) when the mesh has colours"),
    HK_OPTION_ENUM("precision", "float", "float|double", "digits: float (9) or double (17)"),
};
static const hk_option_spec read_lnd_opts[] = {
    HK_OPTION_PATH("path", NULL, "CAESAR landmark file (.lnd, latin-1, mm)"),
};
static const hk_option_spec read_landmarks_opts[] = {
    HK_OPTION_PATH("path", NULL, "landmark table: name,x,y,z (CSV) or tab-separated"),
    HK_OPTION_ENUM("units", "m", "m|mm|cm", "units of the coordinates in the file"),
};
static const hk_option_spec write_landmarks_opts[] = {
    HK_OPTION_OUTPUT("path", NULL, "TSV file: name<TAB>x<TAB>y<TAB>z in metres"),
};

static const hk_stage stages[] = {
    HK_STAGE_READER("read.ply", "1.0.0", "read a PLY mesh (ascii/binary, .ply.gz)", read_ply_opts,
                    HK_SLOT_MESH | HK_SLOT_REFERENCE, "ply|ply.gz", run_read_ply),
    HK_STAGE("write.ply", "write", "1.0.0", "write the mesh as PLY (binary or ascii)",
             write_ply_opts, HK_SLOT_MESH, 0, run_write_ply),
    HK_STAGE_READER("read.obj", "1.0.0", "read a Wavefront OBJ mesh", read_obj_opts,
                    HK_SLOT_MESH | HK_SLOT_REFERENCE, "obj", run_read_obj),
    HK_STAGE("write.obj", "write", "1.0.0", "write the mesh as Wavefront OBJ", write_obj_opts,
             HK_SLOT_MESH, 0, run_write_obj),
    HK_STAGE_READER("read.lnd", "1.0.0", "read CAESAR landmarks (.lnd)", read_lnd_opts,
                    HK_SLOT_LANDMARKS, "lnd", run_read_lnd),
    HK_STAGE_READER("read.landmarks", "1.0.0", "read landmarks from CSV/TSV name,x,y,z",
                    read_landmarks_opts, HK_SLOT_LANDMARKS, "csv|tsv", run_read_landmarks),
    HK_STAGE("write.landmarks", "write", "1.0.0", "write landmarks as TSV in metres",
             write_landmarks_opts, HK_SLOT_LANDMARKS, 0, run_write_landmarks),
};

HK_PLUGIN_DEFINE("hanimkit-io", "1.0.0", stages)
