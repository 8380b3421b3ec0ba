/* segment.planes' write_rules file: the planes, the decision tree and the segmentation as
 * JSON, for hanimkit view's plane editor (docs/looking.md). */
#include "hk_hanim.h"

#include "hk_json.h"

#include <stdlib.h>
#include <string.h>

static void hkp_vec(hkp_jsonw *j, const char *key, const double v[3])
{
    hkp_jsonw_key(j, key);
    hkp_jsonw_begin_array(j);
    for (int k = 0; k < 3; k++)
        hkp_jsonw_double(j, v[k]);
    hkp_jsonw_end_array(j);
}

char *hkp_seg_rules_json(const hkp_planes *pl, const hkp_seg_tree *t, const hkp_seg_result *r,
                        uint32_t vertex_count, size_t *len)
{
    hkp_jsonw j;
    hkp_jsonw_init(&j);
    hkp_jsonw_begin_object(&j);
    hkp_jsonw_kv_string(&j, "format", "hanimkit segment.planes rules 1");
    hkp_jsonw_key(&j, "segments");
    hkp_jsonw_begin_array(&j);
    for (uint32_t s = 0; s < r->segment_count; s++)
        hkp_jsonw_string(&j, r->names[s]);
    hkp_jsonw_end_array(&j);
    hkp_jsonw_key(&j, "planes");
    hkp_jsonw_begin_array(&j);
    for (uint32_t i = 0; i < pl->count; i++) {
        const hkp_plane *p = &pl->items[i];
        hkp_jsonw_begin_object(&j);
        hkp_jsonw_kv_string(&j, "name", p->name);
        hkp_vec(&j, "point", p->point);
        hkp_vec(&j, "normal", p->normal);
        if (p->assign[0]) {
            hkp_jsonw_kv_string(&j, "assign", p->assign);
            hkp_jsonw_key(&j, "radius");
            hkp_jsonw_double(&j, p->radius);
            hkp_jsonw_key(&j, "only");
            hkp_jsonw_begin_array(&j);
            for (uint32_t k = 0; k < p->only_count; k++)
                hkp_jsonw_string(&j, p->only[k]);
            hkp_jsonw_end_array(&j);
        }
        hkp_jsonw_key(&j, "from_file");
        hkp_jsonw_bool(&j, p->from_file);
        hkp_jsonw_end_object(&j);
    }
    hkp_jsonw_end_array(&j);
    hkp_jsonw_key(&j, "tree");
    hkp_jsonw_begin_array(&j);
    for (uint32_t i = 0; i < t->count; i++) {
        const hkp_seg_node *n = &t->nodes[i];
        hkp_jsonw_begin_object(&j);
        if (n->segment >= 0) {
            hkp_jsonw_kv_string(&j, "segment", r->names[n->segment]);
        } else {
            if (n->plane[0])
                hkp_jsonw_kv_string(&j, "plane", n->plane);
            else
                hkp_jsonw_kv_string(&j, "test", "x>=0");
            hkp_jsonw_key(&j, "ge");
            hkp_jsonw_bool(&j, n->ge);
            hkp_jsonw_kv_uint(&j, "yes", (unsigned long long)n->yes);
            hkp_jsonw_kv_uint(&j, "no", (unsigned long long)n->no);
        }
        hkp_jsonw_end_object(&j);
    }
    hkp_jsonw_end_array(&j);
    hkp_jsonw_key(&j, "vertex_segment");
    hkp_jsonw_begin_array(&j);
    for (uint32_t v = 0; v < vertex_count; v++)
        hkp_jsonw_uint(&j, r->vertex_segment[v]);
    hkp_jsonw_end_array(&j);
    hkp_jsonw_end_object(&j);
    if (j.failed) {
        hkp_jsonw_free(&j);
        return NULL;
    }
    *len = j.len;
    return j.buf;
}
