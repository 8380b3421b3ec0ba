/* See hk_metrics.h. */
#include "hk_metrics.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Names the first problem of a mesh for the error message, or returns NULL. */
static const char *mesh_problem(const hk_mesh *m, char *buf, size_t n)
{
    if (!m || m->vertex_count == 0 || !m->positions)
        return "has no vertices";
    if (m->triangle_count == 0 || !m->triangles)
        return "has no triangles";
    for (size_t i = 0; i < 3 * (size_t)m->triangle_count; i++)
        if (m->triangles[i] >= m->vertex_count) {
            snprintf(buf, n, "triangle %zu corner %zu references vertex %u, expected an index "
                     "below the vertex count %u", i / 3, i % 3, m->triangles[i], m->vertex_count);
            return buf;
        }
    for (size_t i = 0; i < 3 * (size_t)m->vertex_count; i++)
        if (!isfinite(m->positions[i])) {
            snprintf(buf, n, "vertex %zu has a non-finite coordinate", i / 3);
            return buf;
        }
    return NULL;
}

hk_status hkp_distance_compare(const hk_mesh *a, const hk_mesh *b, const hkp_distance_opts *o,
                        hkp_distance_report *out, hkp_diag *diag)
{
    memset(out, 0, sizeof(*out));
    char buf[200];
    const char *why = mesh_problem(a, buf, sizeof(buf));
    if (why) {
        hkp_errf(diag, "the mesh %s", why);
        return HK_ERR_INPUT;
    }
    why = mesh_problem(b, buf, sizeof(buf));
    if (why) {
        hkp_errf(diag, "the reference %s", why);
        return HK_ERR_INPUT;
    }
    out->mm_per_unit = hkp_measure_mm_scale(o->units, a, &out->units_guessed);
    if (!(out->mm_per_unit > 0.0)) {
        hkp_errf(diag, "units '%s' unknown, expected m or mm",
                 o->units);
        return HK_ERR_INPUT;
    }
    hkp_measure_opts mo = {o->samples, o->seed, out->mm_per_unit, o->cancel};
    int rc = hkp_measure_meshes(a, b, &mo, &out->d);
    if (rc == HK_CORE_CANCELLED)
        return HK_ERR_CANCELLED;
    if (!rc)
        rc = hkp_measure_defects(a, &out->nonmanifold_edges, &out->duplicate_faces);
    if (!rc)
        rc = hkp_measure_angles(a, &out->angles);
    if (rc == -2) {
        hkp_errf(diag, "out of memory");
        return HK_ERR_NOMEM;
    }
    if (rc) {
        hkp_errf(diag, "measurement failed on a bad mesh");
        return HK_ERR_INPUT;
    }
    return HK_OK;
}
