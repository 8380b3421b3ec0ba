/* hanimkit-x3d: read.x3d, the H-Anim humanoid of an X3D file as export.x3d writes it (see
 * README.md), parsed with libxml2. */
#include <hanimkit/hanimkit_plugin.h>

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
    hk_ctx *ctx;
    const hk_host *host;
    const char *path;
    int failed; /* an error was set */
} rd;

static int fail_at(rd *r, const xmlNode *n, const char *what)
{
    if (!r->failed)
        r->host->error(r->ctx, "%s:%ld: <%s>: %s", r->path, n ? xmlGetLineNo(n) : 0L,
                       n ? (const char *)n->name : "?", what);
    r->failed = 1;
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

/* The animation's length, as metadata: interpolators (TimeSensor cycleInterval, keys of the
 * first interpolator) or an HAnimMotion (frameCount x frameDuration). */
static void animation_meta(rd *r, const xmlNode *root)
{
    const xmlNode *ts = find_elem(root, "TimeSensor");
    const xmlNode *oi = find_elem(root, "OrientationInterpolator");
    const xmlNode *hm = find_elem(root, "HAnimMotion");
    char buf[160];
    if (ts && oi) {
        char *ci = attr(ts, "cycleInterval");
        dvec keys = {0};
        if (!numbers(r, oi, "key", &keys)) {
            snprintf(buf, sizeof buf, "%.6g", ci ? strtod(ci, NULL) : 1.0);
            r->host->meta_set(r->ctx, "x3d.animation_s", buf);
            snprintf(buf, sizeof buf, "%zu", keys.n);
            r->host->meta_set(r->ctx, "x3d.animation_keys", buf);
            r->host->meta_set(r->ctx, "x3d.animation", "interpolators");
        }
        xmlFree(ci);
        free(keys.v);
    } else if (hm) {
        char *fc = attr(hm, "frameCount"), *fd = attr(hm, "frameDuration");
        if (fc && fd) {
            double n = strtod(fc, NULL), d = strtod(fd, NULL);
            snprintf(buf, sizeof buf, "%.6g", n * d);
            r->host->meta_set(r->ctx, "x3d.animation_s", buf);
            snprintf(buf, sizeof buf, "%.0f", n);
            r->host->meta_set(r->ctx, "x3d.animation_keys", buf);
            r->host->meta_set(r->ctx, "x3d.animation", "hanim_motion");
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

static hk_status read_x3d(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    const char *path = host->opt_string(ctx, "path");
    rd r = {ctx, host, path, 0};
    /* the first error is the one to show (later ones follow from it); this context's own
     * handler keeps libxml2's global handlers untouched */
    xml_first first = {0, ""};
    xmlParserCtxt *pc = xmlNewParserCtxt();
    if (!pc)
        HK_FAIL(host, ctx, HK_ERR_NOMEM, "%s: out of memory for the XML parser", path);
    pc->_private = &first;
    pc->sax->serror = on_xml_error;
    xmlDoc *doc = xmlCtxtReadFile(pc, path, NULL, XML_PARSE_NONET | XML_PARSE_HUGE);
    xmlFreeParserCtxt(pc);
    if (!doc || first.line) {
        xmlFreeDoc(doc);
        HK_FAIL(host, ctx, HK_ERR_INPUT, "%s:%d: not well-formed XML: %s", path, first.line,
                first.line ? first.msg : "unreadable");
    }
    hk_status st = HK_ERR_INPUT;
    walk w = {0};
    dvec pts = {0}, idx = {0}, col = {0}, si = {0}, sw = {0};
    wentry *ent = NULL;
    uint32_t *tri = NULL;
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
    if (pts.n % 3 || pts.n / 3 > UINT32_MAX) {
        fail_at(&r, coord, "attribute point: expected x y z triples");
        goto out;
    }
    uint32_t nv = (uint32_t)(pts.n / 3);
    /* faces: fans of each -1-terminated polygon */
    size_t ntri = 0, cap = idx.n + 1;
    tri = malloc(3 * cap * sizeof *tri);
    if (!tri) {
        st = HK_ERR_NOMEM;
        fail_at(&r, ifs, "out of memory");
        goto out;
    }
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
            tri[3 * ntri] = (uint32_t)idx.v[i];
            tri[3 * ntri + 1] = (uint32_t)idx.v[k - 1];
            tri[3 * ntri + 2] = (uint32_t)idx.v[k];
            ntri++;
        }
        i = j + 1;
    }
    const xmlNode *color = find_elem(ifs->children, "Color");
    if (color && numbers(&r, color, "color", &col))
        goto out;
    int colours = color && col.n == pts.n;
    if (collect(hum->children, -1, &w)) {
        st = HK_ERR_NOMEM;
        fail_at(&r, hum, "out of memory");
        goto out;
    }
    if (!w.nj) {
        fail_at(&r, hum, "the humanoid has no HAnimJoint");
        goto out;
    }

    hk_mesh *m = host->mesh_new(ctx, nv, (uint32_t)ntri, colours ? HK_MESH_COLORS : 0);
    hk_skeleton *s = host->skeleton_new(ctx, (uint32_t)w.nj);
    hk_landmarks *L = host->landmarks_new(ctx, (uint32_t)w.ns);
    if (!m || !s || !L) {
        st = HK_ERR_NOMEM;
        fail_at(&r, hum, "out of memory");
        goto out;
    }
    memcpy(m->positions, pts.v, pts.n * sizeof(double));
    memcpy(m->triangles, tri, 3 * ntri * sizeof *tri);
    for (size_t i = 0; colours && i < col.n; i++) {
        double c = col.v[i] < 0 ? 0 : col.v[i] > 1 ? 1 : col.v[i];
        m->colors[i] = (uint8_t)lround(255.0 * c);
    }
    char *loa = attr(hum, "loa");
    s->loa = loa ? (uint32_t)strtoul(loa, NULL, 10) : 0;
    xmlFree(loa);
    /* joints, and their skin weights gathered per joint */
    size_t nent = 0;
    uint32_t *row_len = calloc(w.nj, sizeof *row_len);
    if (!row_len) {
        st = HK_ERR_NOMEM;
        fail_at(&r, hum, "out of memory");
        goto out;
    }
    for (size_t j = 0; j < w.nj; j++) {
        const xmlNode *jn = w.j[j].node;
        char *name = attr(jn, "name");
        if (!name || !*name || strlen(name) >= HK_NAME_MAX) {
            xmlFree(name);
            free(row_len);
            fail_at(&r, jn, "expected a name (1 to 63 characters)");
            goto out;
        }
        snprintf(s->joints[j].name, HK_NAME_MAX, "%s", name);
        xmlFree(name);
        s->joints[j].parent = w.j[j].parent;
        si.n = sw.n = 0;
        if (vec3(&r, jn, "center", s->joints[j].center) ||
            numbers(&r, jn, "skinCoordIndex", &si) || numbers(&r, jn, "skinCoordWeight", &sw)) {
            free(row_len);
            goto out;
        }
        if (si.n != sw.n) {
            free(row_len);
            fail_at(&r, jn, "skinCoordIndex and skinCoordWeight differ in length");
            goto out;
        }
        wentry *grown = realloc(ent, (nent + si.n + 1) * sizeof *ent);
        if (!grown) {
            free(row_len);
            st = HK_ERR_NOMEM;
            fail_at(&r, jn, "out of memory");
            goto out;
        }
        ent = grown;
        for (size_t k = 0; k < si.n; k++) {
            if (si.v[k] < 0 || si.v[k] >= nv || sw.v[k] < 0 || sw.v[k] > 1) {
                free(row_len);
                fail_at(&r, jn, "skinCoordIndex/Weight: a vertex out of range or a weight "
                                "outside [0, 1]");
                goto out;
            }
            ent[nent + k] = (wentry){(uint32_t)si.v[k], (float)sw.v[k]};
        }
        qsort(ent + nent, si.n, sizeof *ent, cmp_wentry);
        for (size_t k = 1; k < si.n; k++)
            if (ent[nent + k].v == ent[nent + k - 1].v) {
                free(row_len);
                fail_at(&r, jn, "skinCoordIndex lists a vertex twice");
                goto out;
            }
        row_len[j] = (uint32_t)si.n;
        nent += si.n;
    }
    body->mesh = m;
    body->skeleton = s;
    if (nent) {
        double *sum = calloc(nv ? nv : 1, sizeof *sum);
        if (!sum) {
            free(row_len);
            st = HK_ERR_NOMEM;
            fail_at(&r, hum, "out of memory");
            goto out;
        }
        for (size_t k = 0; k < nent; k++)
            sum[ent[k].v] += ent[k].w;
        for (uint32_t v = 0; v < nv; v++)
            if (fabs(sum[v] - 1.0) > 1e-3) {
                char msg[160];
                snprintf(msg, sizeof msg,
                         "the skin weights of vertex %u sum to %.6g over the joints' "
                         "skinCoordWeight; expected 1",
                         v, sum[v]);
                free(sum);
                free(row_len);
                fail_at(&r, hum, msg);
                goto out;
            }
        free(sum);
        hk_weights *W = host->weights_new(ctx, (uint32_t)w.nj, nv, (uint32_t)nent);
        if (!W) {
            free(row_len);
            st = HK_ERR_NOMEM;
            fail_at(&r, hum, "out of memory");
            goto out;
        }
        uint32_t off = 0;
        for (size_t j = 0; j < w.nj; j++) {
            W->joint_offset[j] = off;
            off += row_len[j];
        }
        W->joint_offset[w.nj] = off;
        for (size_t k = 0; k < nent; k++) {
            W->vertex_index[k] = ent[k].v;
            W->weight[k] = ent[k].w;
        }
        body->weights = W;
    }
    free(row_len);
    for (size_t i = 0; i < w.ns; i++) {
        const xmlNode *sn = w.sites[i];
        char *d = attr(sn, "description"), *nm = attr(sn, "name");
        const char *label = d && *d ? d : nm ? nm : "";
        hk_landmark *l = L->items + i;
        snprintf(l->name, HK_NAME_MAX, "%s", label);
        snprintf(l->source_name, HK_NAME_MAX, "%s", nm ? nm : "");
        xmlFree(d);
        xmlFree(nm);
        if (vec3(&r, sn, "translation", l->point))
            goto out;
        l->flags = HK_LANDMARK_PRESENT;
    }
    body->landmarks = L;
    animation_meta(&r, root);
    if (r.failed)
        goto out;
    host->meta_set(ctx, "units.mesh", "m");
    host->meta_set(ctx, "units.landmarks", "m");
    host->meta_set(ctx, "frame", "hanim");
    host->log(ctx, HK_LOG_INFO, "%s: %u vertices, %zu triangles, %zu joints, %zu sites, %zu "
              "weights", path, nv, ntri, w.nj, w.ns, nent);
    st = HK_OK;
out:
    free(w.j);
    free(w.sites);
    free(pts.v);
    free(idx.v);
    free(col.v);
    free(si.v);
    free(sw.v);
    free(ent);
    free(tri);
    xmlFreeDoc(doc);
    return st;
}

static const hk_option_spec read_opts[] = {
    HK_OPTION_PATH("path", NULL, "the X3D file (an H-Anim humanoid as export.x3d writes it)"),
};

static const hk_stage stages[] = {
    HK_STAGE_READER("read.x3d", "1.0.0",
                    "the H-Anim humanoid of an X3D file: skin mesh and colours, joints, sites as "
                    "landmarks, skin weights, animation length",
                    read_opts, HK_SLOT_MESH | HK_SLOT_SKELETON | HK_SLOT_LANDMARKS, "x3d",
                    read_x3d),
};

HK_PLUGIN_DEFINE("hanimkit-x3d", "1.0.0", stages)
