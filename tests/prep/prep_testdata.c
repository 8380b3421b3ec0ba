#include "prep_testdata.h"

#include "hk_caesar.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "hk_testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const td_bodies[6] = {"avg_female",        "avg_male",
                                  "heavy_male",        "tall_thin_female",
                                  "short_muscular_male", "armsdown_female_ascii"};

const char *td_body_path(char *buf, size_t n, const char *body, const char *file)
{
    const char *d = hk_shared_data_dir();
    if (!d)
        return NULL;
    snprintf(buf, n, "%s/bodies/%s/%s", d, body, file);
    return buf;
}

void td_mesh_free(td_mesh *m)
{
    if (m->block) {
        free(m->block);
    } else {
        free(m->positions);
        free(m->normals);
        free(m->colors);
        free(m->triangles);
    }
    memset(m, 0, sizeof *m);
}

hk_mesh td_view(const td_mesh *m)
{
    uint32_t flags = (m->normals ? HK_MESH_NORMALS : 0) | (m->colors ? HK_MESH_COLORS : 0);
    hk_mesh v = {sizeof(hk_mesh), flags,         m->vertex_count, m->triangle_count,
                 m->positions,    m->normals,    m->colors,       m->triangles};
    return v;
}

hk_status td_clean(const td_mesh *m, const hkp_clean_params *p, td_mesh *out, hkp_clean_stats *st,
                   hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    hk_mesh in = td_view(m), *o = NULL;
    hkp_mesh_alloc alloc = {hkp_mesh_new_malloc, NULL, hkp_mesh_release_malloc};
    hk_status rc = hkp_clean_mesh(&in, p, &alloc, &o, st, diag);
    if (rc != HK_OK)
        return rc;
    td_mesh r = {o->vertex_count, o->triangle_count, o->positions, o->normals, o->colors,
                 o->triangles, o};
    *out = r;
    return HK_OK;
}

int td_load_ply(const char *path, td_mesh *out)
{
    memset(out, 0, sizeof *out);
    size_t size = 0;
    char *data = hk_read_file(path, &size);
    if (!data) {
        fprintf(stderr, "%s: cannot read\n", path);
        return -1;
    }
    char *end = strstr(data, "end_header\n");
    if (!end) {
        fprintf(stderr, "%s: no end_header\n", path);
        free(data);
        return -1;
    }
    *end = '\0';
    int ascii = strstr(data, "format ascii") != NULL;
    int colors = strstr(data, "property uchar red") != NULL;
    const char *ev = strstr(data, "element vertex "), *ef = strstr(data, "element face ");
    if (!ev || !ef) {
        fprintf(stderr, "%s: missing element lines\n", path);
        free(data);
        return -1;
    }
    uint32_t nv = (uint32_t)strtoul(ev + 15, NULL, 10), nf = (uint32_t)strtoul(ef + 13, NULL, 10);
    out->vertex_count = nv;
    out->triangle_count = nf;
    out->positions = malloc(3 * (size_t)nv * sizeof(double));
    out->colors = colors ? malloc(3 * (size_t)nv) : NULL;
    out->triangles = malloc(3 * (size_t)nf * sizeof(uint32_t));
    char *p = end + strlen("end_header\n");
    if (ascii) {
        for (uint32_t i = 0; i < nv; i++) {
            for (int k = 0; k < 3; k++)
                out->positions[3 * (size_t)i + (uint32_t)k] = strtod(p, &p);
            if (colors)
                for (int k = 0; k < 3; k++)
                    out->colors[3 * (size_t)i + (uint32_t)k] = (uint8_t)strtoul(p, &p, 10);
        }
        for (uint32_t f = 0; f < nf; f++) {
            unsigned long n = strtoul(p, &p, 10);
            if (n != 3) {
                fprintf(stderr, "%s: face %u has %lu corners\n", path, f, n);
                free(data);
                td_mesh_free(out);
                return -1;
            }
            for (int k = 0; k < 3; k++)
                out->triangles[3 * (size_t)f + (uint32_t)k] = (uint32_t)strtoul(p, &p, 10);
        }
    } else {
        size_t vs = 12 + (colors ? 3 : 0);
        if ((size_t)(p - data) + vs * nv + 13 * (size_t)nf > size) {
            fprintf(stderr, "%s: truncated\n", path);
            free(data);
            td_mesh_free(out);
            return -1;
        }
        for (uint32_t i = 0; i < nv; i++, p += vs) {
            float xyz[3];
            memcpy(xyz, p, 12);
            for (int k = 0; k < 3; k++)
                out->positions[3 * (size_t)i + (uint32_t)k] = xyz[k];
            if (colors)
                memcpy(out->colors + 3 * (size_t)i, p + 12, 3);
        }
        for (uint32_t f = 0; f < nf; f++, p += 13) {
            int32_t idx[3];
            if ((uint8_t)p[0] != 3) {
                fprintf(stderr, "%s: face %u is not a triangle\n", path, f);
                free(data);
                td_mesh_free(out);
                return -1;
            }
            memcpy(idx, p + 1, 12);
            for (int k = 0; k < 3; k++)
                out->triangles[3 * (size_t)f + (uint32_t)k] = (uint32_t)idx[k];
        }
    }
    free(data);
    return 0;
}

int td_load_lnd(const char *path, hk_landmark out[73])
{
    memset(out, 0, 73 * sizeof *out);
    for (int i = 0; i < 73; i++)
        snprintf(out[i].name, HK_NAME_MAX, "%s", hkp_caesar_landmark_names[i]);
    char *data = hk_read_file(path, NULL);
    if (!data)
        return -1;
    int present = 0;
    for (char *line = strtok(data, "\n"); line; line = strtok(NULL, "\n")) {
        size_t len = strlen(line);
        while (len && (line[len - 1] == '\r' || line[len - 1] == ' '))
            line[--len] = '\0';
        int idx, a, b, used = 0;
        double q, x, y, z;
        if (sscanf(line, "%d %d %d %lf %lf %lf %lf %n", &idx, &a, &b, &q, &x, &y, &z, &used) != 7 ||
            used == 0)
            continue;
        const char *name = line + used;
        int found = -1;
        for (int i = 0; i < 73 && found < 0; i++)
            if (strcmp(hkp_caesar_landmark_names[i], name) == 0)
                found = i;
        for (int i = 0; i < 73 && found < 0; i++)
            if (strncmp(hkp_caesar_landmark_names[i], name, strlen(name)) == 0)
                found = i;
        if (found < 0) {
            fprintf(stderr, "%s: unknown landmark \"%s\"\n", path, name);
            continue;
        }
        snprintf(out[found].source_name, HK_NAME_MAX, "%s", name);
        out[found].point[0] = x;
        out[found].point[1] = y;
        out[found].point[2] = z;
        if (x != 0 || y != 0 || z != 0) {
            out[found].flags = HK_LANDMARK_PRESENT;
            present++;
        }
    }
    free(data);
    return present;
}
