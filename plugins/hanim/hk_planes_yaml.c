/* The per-body plane file of segment.planes (YAML, read with libyaml, written with fprintf):
 *
 *   planes:
 *     - name: l_elbow            # replaces the computed plane of that name
 *       point: [0.37, 1.05, -0.02]
 *       normal: [0.3, -0.95, 0]
 *     - name: fix_left_hand      # an added plane: vertices on its positive side ...
 *       point: [0.3, 0.8, 0]
 *       normal: [1, 0, 0]
 *       radius: 0.12             # ... within this distance of point (optional) ...
 *       only: [l_thigh, pelvis]  # ... now in one of these segments (optional) ...
 *       assign: l_carpal         # ... move to this segment
 */
#include "hk_hanim.h"

#include "hk_geom.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

static const char *hkp_scalar(yaml_document_t *d, yaml_node_t *nd)
{
    (void)d;
    return nd && nd->type == YAML_SCALAR_NODE ? (const char *)nd->data.scalar.value : NULL;
}

static int hkp_num(const char *s, double *v)
{
    if (!s)
        return -1;
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end == s || *end || errno || !isfinite(*v) ? -1 : 0;
}

static int hkp_vec3(yaml_document_t *d, yaml_node_t *nd, double out[3])
{
    if (!nd || nd->type != YAML_SEQUENCE_NODE ||
        nd->data.sequence.items.top - nd->data.sequence.items.start != 3)
        return -1;
    for (int k = 0; k < 3; k++)
        if (hkp_num(hkp_scalar(d, yaml_document_get_node(d, nd->data.sequence.items.start[k])),
                   &out[k]))
            return -1;
    return 0;
}

hk_status hkp_planes_read_yaml(const char *path, hkp_planes *out, hkp_diag *diag)
{
    memset(out, 0, sizeof *out);
    FILE *f = fopen(path, "rb");
    if (!f) {
        hkp_errf(diag, "%s: cannot open: %s", path, strerror(errno));
        return HK_ERR_INPUT;
    }
    yaml_parser_t parser;
    yaml_document_t doc;
    int rc = -1;
    if (!yaml_parser_initialize(&parser)) {
        fclose(f);
        hkp_errf(diag, "%s: cannot start the YAML parser", path);
        return HK_ERR_INPUT;
    }
    yaml_parser_set_input_file(&parser, f);
    if (!yaml_parser_load(&parser, &doc)) {
        hkp_errf(diag, "%s:%zu: YAML error: %s", path, parser.problem_mark.line + 1,
                 parser.problem ? parser.problem : "unknown");
        yaml_parser_delete(&parser);
        fclose(f);
        return HK_ERR_INPUT;
    }
    yaml_node_t *root = yaml_document_get_root_node(&doc);
    yaml_node_t *list = NULL;
    if (root && root->type == YAML_MAPPING_NODE) {
        for (yaml_node_pair_t *p = root->data.mapping.pairs.start;
             p < root->data.mapping.pairs.top; p++) {
            const char *k = hkp_scalar(&doc, yaml_document_get_node(&doc, p->key));
            if (k && !strcmp(k, "planes"))
                list = yaml_document_get_node(&doc, p->value);
        }
    }
    if (!list || list->type != YAML_SEQUENCE_NODE) {
        hkp_errf(diag, "%s:%zu: expected a mapping with 'planes:' holding a list of planes",
                 path, root ? root->start_mark.line + 1 : 1);
        goto done;
    }
    for (yaml_node_item_t *it = list->data.sequence.items.start;
         it < list->data.sequence.items.top; it++) {
        yaml_node_t *pn = yaml_document_get_node(&doc, *it);
        size_t line = pn ? pn->start_mark.line + 1 : 0;
        if (!pn || pn->type != YAML_MAPPING_NODE) {
            hkp_errf(diag, "%s:%zu: expected a plane (name, point, normal)", path, line);
            goto done;
        }
        if (out->count >= sizeof out->items / sizeof out->items[0]) {
            hkp_errf(diag, "%s:%zu: more than %zu planes", path, line,
                     sizeof out->items / sizeof out->items[0]);
            goto done;
        }
        hkp_plane *pl = &out->items[out->count];
        memset(pl, 0, sizeof *pl);
        int have_point = 0, have_normal = 0;
        for (yaml_node_pair_t *p = pn->data.mapping.pairs.start; p < pn->data.mapping.pairs.top;
             p++) {
            yaml_node_t *kn = yaml_document_get_node(&doc, p->key);
            yaml_node_t *vn = yaml_document_get_node(&doc, p->value);
            const char *k = hkp_scalar(&doc, kn);
            size_t kl = kn ? kn->start_mark.line + 1 : line;
            const char *v = hkp_scalar(&doc, vn);
            if (!k) {
                hkp_errf(diag, "%s:%zu: expected a key", path, kl);
                goto done;
            }
            if (!strcmp(k, "name") || !strcmp(k, "assign")) {
                if (!v || !*v || strlen(v) >= HK_NAME_MAX) {
                    hkp_errf(diag, "%s:%zu: %s: expected a name", path, kl, k);
                    goto done;
                }
                snprintf(k[0] == 'n' ? pl->name : pl->assign, HK_NAME_MAX, "%s", v);
            } else if (!strcmp(k, "point") || !strcmp(k, "normal")) {
                if (hkp_vec3(&doc, vn, k[0] == 'p' ? pl->point : pl->normal)) {
                    hkp_errf(diag, "%s:%zu: %s: expected [x, y, z] (three numbers)", path, kl,
                             k);
                    goto done;
                }
                if (k[0] == 'p')
                    have_point = 1;
                else
                    have_normal = 1;
            } else if (!strcmp(k, "radius")) {
                if (hkp_num(v, &pl->radius) || pl->radius < 0) {
                    hkp_errf(diag, "%s:%zu: radius: expected a number >= 0 (metres)", path,
                             kl);
                    goto done;
                }
            } else if (!strcmp(k, "only")) {
                if (!vn || vn->type != YAML_SEQUENCE_NODE) {
                    hkp_errf(diag, "%s:%zu: only: expected a list of segment names", path,
                             kl);
                    goto done;
                }
                for (yaml_node_item_t *o = vn->data.sequence.items.start;
                     o < vn->data.sequence.items.top; o++) {
                    const char *sn = hkp_scalar(&doc, yaml_document_get_node(&doc, *o));
                    if (!sn || pl->only_count >= 8 || strlen(sn) >= HK_NAME_MAX) {
                        hkp_errf(diag, "%s:%zu: only: expected up to 8 segment names", path,
                                 kl);
                        goto done;
                    }
                    snprintf(pl->only[pl->only_count++], HK_NAME_MAX, "%s", sn);
                }
            } else {
                hkp_errf(diag, "%s:%zu: unknown key '%s' (expected name, point, normal, assign, "
                         "radius, only)",
                         path, kl, k);
                goto done;
            }
        }
        if (!pl->name[0] || !have_point || !have_normal) {
            hkp_errf(diag, "%s:%zu: a plane needs name, point and normal", path, line);
            goto done;
        }
        if (hkp_v3_normalize(pl->normal) == 0) {
            hkp_errf(diag, "%s:%zu: plane '%s': the normal is zero", path, line, pl->name);
            goto done;
        }
        out->count++;
    }
    rc = 0;
done:
    yaml_document_delete(&doc);
    yaml_parser_delete(&parser);
    fclose(f);
    return hkp_status_of(rc, HK_ERR_INPUT);
}

int hkp_planes_write_yaml(FILE *f, const hkp_planes *p)
{
    fprintf(f, "# hanimkit segment.planes: separation planes in the H-Anim frame (metres).\n"
               "# A vertex is on a plane's child side when (vertex - point) . normal > 0.\n"
               "# Edit a plane and pass this file as the planes option to override it; add\n"
               "# planes with assign/radius/only to move vertices by hand.\n"
               "planes:\n");
    for (uint32_t i = 0; i < p->count; i++) {
        const hkp_plane *pl = &p->items[i];
        fprintf(f, "  - name: %s\n    point: [%.6f, %.6f, %.6f]\n    normal: [%.6f, %.6f, %.6f]\n",
                pl->name, pl->point[0], pl->point[1], pl->point[2], pl->normal[0],
                pl->normal[1], pl->normal[2]);
        if (pl->assign[0])
            fprintf(f, "    assign: %s\n", pl->assign);
        if (pl->radius > 0)
            fprintf(f, "    radius: %.6f\n", pl->radius);
        if (pl->only_count) {
            fprintf(f, "    only: [");
            for (uint32_t k = 0; k < pl->only_count; k++)
                fprintf(f, "%s%s", k ? ", " : "", pl->only[k]);
            fprintf(f, "]\n");
        }
    }
    return ferror(f) ? -1 : 0;
}
