/* The X3D humanoid reader core (see hk_x3d.h and README.md). */
#include "hk_x3d.h"


#include <libxml/parser.h>
#include <libxml/tree.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct dvec {
    double *v;
    size_t n, cap;
} dvec;

static int dvec_push(dvec *d, double x)
{
    if (d->n == d->cap) {
        size_t cap = d->cap ? 2 * d->cap : 1024;
        double *p = realloc(d->v, cap * sizeof *p);
        if (!p)
            return -1;
        d->v = p;
        d->cap = cap;
    }
    d->v[d->n++] = x;
    return 0;
}

typedef struct rd {
    const char *path;
    hkp_diag *d;
    int failed; /* -1 an error was set, -2 out of memory */
} rd;

static int fail_at(rd *r, const xmlNode *n, const char *what)
{
    if (!r->failed) {
        hkp_errf(r->d, "%s:%ld: <%s>: %s", r->path, n ? xmlGetLineNo(n) : 0L,
                n ? (const char *)n->name : "?", what);
        r->failed = strcmp(what, "out of memory") ? -1 : -2;
    }
    return -1;
}

static int is_elem(const xmlNode *n, const char *name)
{
    return n->type == XML_ELEMENT_NODE && !strcmp((const char *)n->name, name);
}

/* An attribute's text (malloc'd by libxml2), or NULL. */
static char *attr(const xmlNode *n, const char *name)
{
    return (char *)xmlGetProp(n, (const xmlChar *)name);
}

static int has_attr(const xmlNode *n, const char *name)
{
    return xmlHasProp(n, (const xmlChar *)name) != NULL;
}

/* Numbers of an MF field: whitespace and commas separate them. */
static int numbers(rd *r, const xmlNode *n, const char *name, dvec *out)
{
    char *s = attr(n, name);
    if (!s)
        return 0;
    char *p = s;
    int rc = 0;
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == ',')
            p++;
        if (!*p)
            break;
        char *end;
        errno = 0;
        double x = strtod(p, &end);
        if (end == p || !isfinite(x)) {
            char msg[160];
            snprintf(msg, sizeof msg, "attribute %s: expected numbers, found '%.20s'", name, p);
            rc = fail_at(r, n, msg);
            break;
        }
        if (dvec_push(out, x)) {
            rc = fail_at(r, n, "out of memory");
            break;
        }
        p = end;
    }
    xmlFree(s);
    return rc;
}

static int vec3(rd *r, const xmlNode *n, const char *name, double out[3])
{
    dvec d = {0};
    out[0] = out[1] = out[2] = 0;
    int rc = numbers(r, n, name, &d);
    if (!rc && d.n && d.n != 3) {
        char msg[96];
        snprintf(msg, sizeof msg, "attribute %s: expected 3 numbers, found %zu", name, d.n);
        rc = fail_at(r, n, msg);
    }
    if (!rc && d.n == 3)
        memcpy(out, d.v, 3 * sizeof(double));
    free(d.v);
    return rc;
}

static const xmlNode *find_elem(const xmlNode *n, const char *name)
{
    for (; n; n = n->next) {
        if (is_elem(n, name) && !has_attr(n, "USE"))
            return n;
        const xmlNode *c = find_elem(n->children, name);
        if (c)
            return c;
    }
    return NULL;
}

/* A child element of the humanoid with this containerField (the skinCoord, the skin). */
static const xmlNode *field_child(const xmlNode *h, const char *elem, const char *field)
{
    for (const xmlNode *c = h->children; c; c = c->next) {
        if (!is_elem(c, elem) || has_attr(c, "USE"))
            continue;
        char *f = attr(c, "containerField");
        int ok = f && !strcmp(f, field);
        xmlFree(f);
        if (ok)
            return c;
    }
    return NULL;
}

typedef struct jrec {
    const xmlNode *node;
    int32_t parent;
} jrec;

typedef struct walk {
    jrec *j;
    size_t nj, cap_j;
    const xmlNode **sites;
    size_t ns, cap_s;
} walk;

static int push_ptr(void **arr, size_t *n, size_t *cap, size_t size, const void *item)
{
    if (*n == *cap) {
        size_t c = *cap ? 2 * *cap : 64;
        void *p = realloc(*arr, c * size);
        if (!p)
            return -1;
        *arr = p;
        *cap = c;
    }
    memcpy((char *)*arr + *n * size, item, size);
    (*n)++;
    return 0;
}

/* Joints in document order (parents first) with the nearest enclosing joint as parent; sites. */
static int collect(const xmlNode *n, int32_t parent, walk *w)
{
    for (; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE)
            continue;
        int32_t here = parent;
        if (!has_attr(n, "USE")) {
            if (is_elem(n, "HAnimJoint")) {
                jrec j = {n, parent};
                if (push_ptr((void **)&w->j, &w->nj, &w->cap_j, sizeof j, &j))
                    return -1;
                here = (int32_t)(w->nj - 1);
            } else if (is_elem(n, "HAnimSite")) {
                if (push_ptr((void **)&w->sites, &w->ns, &w->cap_s, sizeof n, &n))
                    return -1;
            }
        }
        if (collect(n->children, here, w))
            return -1;
    }
    return 0;
}

typedef struct wentry {
    uint32_t v;
    float w;
} wentry;

static int cmp_wentry(const void *a, const void *b)
{
    uint32_t x = ((const wentry *)a)->v, y = ((const wentry *)b)->v;
    return x < y ? -1 : x > y;
}

/* The animation's length: interpolators (TimeSensor cycleInterval, keys of the first
 * interpolator) or an HAnimMotion (frameCount x frameDuration). */
static void animation_length(rd *r, const xmlNode *root, hkp_x3d_humanoid *h)
{
    const xmlNode *ts = find_elem(root, "TimeSensor");
    const xmlNode *oi = find_elem(root, "OrientationInterpolator");
    const xmlNode *hm = find_elem(root, "HAnimMotion");
    if (ts && oi) {
        char *ci = attr(ts, "cycleInterval");
        dvec keys = {0};
        if (!numbers(r, oi, "key", &keys)) {
            h->animation = HK_X3D_ANIM_INTERPOLATORS;
            h->animation_s = ci ? strtod(ci, NULL) : 1.0;
            h->animation_keys = (double)keys.n;
        }
        xmlFree(ci);
        free(keys.v);
    } else if (hm) {
        char *fc = attr(hm, "frameCount"), *fd = attr(hm, "frameDuration");
        if (fc && fd) {
            h->animation = HK_X3D_ANIM_HANIM_MOTION;
            h->animation_keys = strtod(fc, NULL);
            h->animation_s = h->animation_keys * strtod(fd, NULL);
        }
        xmlFree(fc);
        xmlFree(fd);
    }
}

typedef struct xml_first {
    int line;
    char msg[200];
} xml_first;

static void on_xml_error(void *user, xmlError *e)
{
    xml_first *f = ((xmlParserCtxt *)user)->_private;
    if (f->line || !e || e->level < XML_ERR_ERROR)
        return;
    f->line = e->line > 0 ? e->line : 1;
    snprintf(f->msg, sizeof f->msg, "%s", e->message ? e->message : "error");
    size_t n = strlen(f->msg);
    while (n && (f->msg[n - 1] == '\n' || f->msg[n - 1] == ' '))
        f->msg[--n] = 0;
}

void hkp_x3d_free(hkp_x3d_humanoid *h)
{
    free(h->positions);
    free(h->triangles);
    free(h->colors);
    free(h->joint_names);
    free(h->joint_parents);
    free(h->joint_centers);
    free(h->site_names);
    free(h->site_sources);
    free(h->site_points);
    free(h->joint_entries);
    free(h->entry_vertex);
    free(h->entry_weight);
    memset(h, 0, sizeof *h);
}

#define OOM(node)                                                                              \
    do {                                                                                       \
        fail_at(&r, (node), "out of memory");                                                  \
        goto out;                                                                              \
    } while (0)

int hkp_x3d_read(const char *path, const char *buf, size_t len, hkp_x3d_humanoid *h, hkp_diag *d)
{
    memset(h, 0, sizeof *h);
    rd r = {path, d, 0};
    /* the first error is the one to show (later ones follow from it); this context's own
     * handler keeps libxml2's global handlers untouched */
    xml_first first = {0, ""};
    xmlParserCtxt *pc = xmlNewParserCtxt();
    if (!pc) {
        hkp_errf(d, "%s: out of memory for the XML parser", path);
        return -2;
    }
    pc->_private = &first;
    pc->sax->serror = on_xml_error;
    int flags = XML_PARSE_NONET | XML_PARSE_HUGE;
    xmlDoc *doc = buf ? xmlCtxtReadMemory(pc, buf, len > INT32_MAX ? INT32_MAX : (int)len, path,
                                          NULL, flags)
                      : xmlCtxtReadFile(pc, path, NULL, flags);
    xmlFreeParserCtxt(pc);
    if (!doc || first.line) {
        xmlFreeDoc(doc);
        hkp_errf(d, "%s:%d: not well-formed XML: %s", path, first.line,
                first.line ? first.msg : "unreadable");
        return -1;
    }
    walk w = {0};
    dvec pts = {0}, idx = {0}, col = {0}, si = {0}, sw = {0};
    wentry *ent = NULL;
    const xmlNode *root = xmlDocGetRootElement(doc);
    if (!root || !is_elem(root, "X3D")) {
        fail_at(&r, root, "expected an X3D document (root element <X3D>)");
        goto out;
    }
    const xmlNode *hum = find_elem(root, "HAnimHumanoid");
    if (!hum) {
        fail_at(&r, root, "no HAnimHumanoid: read.x3d reads the humanoids export.x3d writes");
        goto out;
    }
    const xmlNode *coord = field_child(hum, "Coordinate", "skinCoord");
    const xmlNode *shape = field_child(hum, "Shape", "skin");
    const xmlNode *ifs = shape ? find_elem(shape->children, "IndexedFaceSet") : NULL;
    if (!coord || !ifs) {
        fail_at(&r, hum,
                "expected a skinCoord <Coordinate> and a skin <Shape> with an IndexedFaceSet");
        goto out;
    }
    if (numbers(&r, coord, "point", &pts) || numbers(&r, ifs, "coordIndex", &idx))
        goto out;
    if (pts.n % 3 || pts.n / 3 >= UINT32_MAX) {
        fail_at(&r, coord, "attribute point: expected x y z triples");
        goto out;
    }
    uint32_t nv = (uint32_t)(pts.n / 3);
    /* faces: fans of each -1-terminated polygon */
    size_t ntri = 0;
    h->triangles = malloc(3 * (idx.n + 1) * sizeof *h->triangles);
    if (!h->triangles)
        OOM(ifs);
    for (size_t i = 0; i < idx.n;) {
        size_t j = i;
        while (j < idx.n && idx.v[j] != -1.0)
            j++;
        for (size_t k = i; k < j; k++)
            if (idx.v[k] < 0 || idx.v[k] >= nv || idx.v[k] != floor(idx.v[k])) {
                char msg[128];
                snprintf(msg, sizeof msg, "coordIndex %.0f (entry %zu) is not a vertex (0..%u)",
                         idx.v[k], k, nv ? nv - 1 : 0);
                fail_at(&r, ifs, msg);
                goto out;
            }
        for (size_t k = i + 2; k < j; k++) {
            uint32_t *t = h->triangles + 3 * ntri++;
            t[0] = (uint32_t)idx.v[i];
            t[1] = (uint32_t)idx.v[k - 1];
            t[2] = (uint32_t)idx.v[k];
        }
        i = j + 1;
    }
    if (ntri >= UINT32_MAX) {
        fail_at(&r, ifs, "too many faces");
        goto out;
    }
    h->vertex_count = nv;
    h->triangle_count = (uint32_t)ntri;
    h->positions = pts.v;
    pts.v = NULL;
    const xmlNode *color = find_elem(ifs->children, "Color");
    if (color && numbers(&r, color, "color", &col))
        goto out;
    if (color && col.n == 3 * (size_t)nv && nv) {
        h->colors = malloc(col.n);
        if (!h->colors)
            OOM(color);
        for (size_t i = 0; i < col.n; i++) {
            double c = col.v[i] < 0 ? 0 : col.v[i] > 1 ? 1 : col.v[i];
            h->colors[i] = (uint8_t)lround(255.0 * c);
        }
    }
    if (collect(hum->children, -1, &w))
        OOM(hum);
    if (!w.nj || w.nj >= UINT32_MAX || w.ns >= UINT32_MAX) {
        fail_at(&r, hum, "the humanoid has no HAnimJoint");
        goto out;
    }
    char *loa = attr(hum, "loa");
    h->loa = loa ? (uint32_t)strtoul(loa, NULL, 10) : 0;
    xmlFree(loa);
    h->joint_count = (uint32_t)w.nj;
    h->joint_names = calloc(w.nj, sizeof *h->joint_names);
    h->joint_parents = malloc(w.nj * sizeof *h->joint_parents);
    h->joint_centers = malloc(3 * w.nj * sizeof *h->joint_centers);
    h->joint_entries = calloc(w.nj, sizeof *h->joint_entries);
    if (!h->joint_names || !h->joint_parents || !h->joint_centers || !h->joint_entries)
        OOM(hum);
    /* joints, and their skin weights gathered per joint */
    size_t nent = 0;
    for (size_t j = 0; j < w.nj; j++) {
        const xmlNode *jn = w.j[j].node;
        char *name = attr(jn, "name");
        if (!name || !*name || strlen(name) >= HK_X3D_NAME_MAX) {
            xmlFree(name);
            fail_at(&r, jn, "expected a name (1 to 63 characters)");
            goto out;
        }
        snprintf(h->joint_names[j], HK_X3D_NAME_MAX, "%s", name);
        xmlFree(name);
        h->joint_parents[j] = w.j[j].parent;
        si.n = sw.n = 0;
        if (vec3(&r, jn, "center", h->joint_centers + 3 * j) ||
            numbers(&r, jn, "skinCoordIndex", &si) || numbers(&r, jn, "skinCoordWeight", &sw))
            goto out;
        if (si.n != sw.n) {
            fail_at(&r, jn, "skinCoordIndex and skinCoordWeight differ in length");
            goto out;
        }
        if (nent + si.n >= UINT32_MAX) {
            fail_at(&r, jn, "too many skin weights");
            goto out;
        }
        wentry *grown = realloc(ent, (nent + si.n + 1) * sizeof *ent);
        if (!grown)
            OOM(jn);
        ent = grown;
        for (size_t k = 0; k < si.n; k++) {
            if (!(si.v[k] >= 0 && si.v[k] < nv && si.v[k] == floor(si.v[k]) && sw.v[k] >= 0 &&
                  sw.v[k] <= 1)) {
                fail_at(&r, jn, "skinCoordIndex/Weight: a vertex out of range or a weight "
                                "outside [0, 1]");
                goto out;
            }
            ent[nent + k] = (wentry){(uint32_t)si.v[k], (float)sw.v[k]};
        }
        qsort(ent + nent, si.n, sizeof *ent, cmp_wentry);
        for (size_t k = 1; k < si.n; k++)
            if (ent[nent + k].v == ent[nent + k - 1].v) {
                fail_at(&r, jn, "skinCoordIndex lists a vertex twice");
                goto out;
            }
        h->joint_entries[j] = (uint32_t)si.n;
        nent += si.n;
    }
    if (nent) {
        double *sum = calloc(nv ? nv : 1, sizeof *sum);
        h->entry_vertex = malloc(nent * sizeof *h->entry_vertex);
        h->entry_weight = malloc(nent * sizeof *h->entry_weight);
        if (!sum || !h->entry_vertex || !h->entry_weight) {
            free(sum);
            OOM(hum);
        }
        for (size_t k = 0; k < nent; k++) {
            sum[ent[k].v] += ent[k].w;
            h->entry_vertex[k] = ent[k].v;
            h->entry_weight[k] = ent[k].w;
        }
        for (uint32_t v = 0; v < nv; v++)
            if (fabs(sum[v] - 1.0) > 1e-3) {
                char msg[160];
                snprintf(msg, sizeof msg,
                         "the skin weights of vertex %u sum to %.6g over the joints' "
                         "skinCoordWeight; expected 1",
                         v, sum[v]);
                free(sum);
                fail_at(&r, hum, msg);
                goto out;
            }
        free(sum);
        h->entry_count = (uint32_t)nent;
    }
    h->site_count = (uint32_t)w.ns;
    h->site_names = calloc(w.ns + 1, sizeof *h->site_names);
    h->site_sources = calloc(w.ns + 1, sizeof *h->site_sources);
    h->site_points = malloc(3 * (w.ns + 1) * sizeof *h->site_points);
    if (!h->site_names || !h->site_sources || !h->site_points)
        OOM(hum);
    for (size_t i = 0; i < w.ns; i++) {
        const xmlNode *sn = w.sites[i];
        char *desc = attr(sn, "description"), *nm = attr(sn, "name");
        snprintf(h->site_names[i], HK_X3D_NAME_MAX, "%s", desc && *desc ? desc : nm ? nm : "");
        snprintf(h->site_sources[i], HK_X3D_NAME_MAX, "%s", nm ? nm : "");
        xmlFree(desc);
        xmlFree(nm);
        if (vec3(&r, sn, "translation", h->site_points + 3 * i))
            goto out;
    }
    animation_length(&r, root, h);
out:
    free(w.j);
    free(w.sites);
    free(pts.v);
    free(idx.v);
    free(col.v);
    free(si.v);
    free(sw.v);
    free(ent);
    xmlFreeDoc(doc);
    return r.failed;
}
