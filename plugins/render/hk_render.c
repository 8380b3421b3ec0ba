/* Three orthographic views through OSMesa. The shading (a headlight per view) is computed per
 * vertex here and handed to OpenGL as vertex colours, so every draw uses the same unlit,
 * depth-tested pipeline: llvmpipe then compiles one shader variant instead of one per state,
 * which is most of the time of a fresh context. Rasterisation, clipping and depth are GL's. */
#include "hk_render.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Sphere marker tessellation (a UV sphere): enough for a marker a few pixels across. */
#define SPH_STACKS 6
#define SPH_SLICES 10
#define SPH_VERTS ((SPH_STACKS + 1) * SPH_SLICES)
#define SPH_TRIS (2 * SPH_SLICES * (SPH_STACKS - 1))
/* Joint dots: a dark rim disc under a coloured one. */
#define DISC_SEGS 14

typedef struct view_frame {
    double c, s;          /* x' = c x + s z, z' = -s x + c z (a turn about +Y) */
    double x0, x1, z0, z1; /* extents in the view's coordinates */
} view_frame;

/* Front (camera on +Z), subject's left (camera on +X), back (camera on -Z). */
static const double view_angle_deg[HK_RENDER_VIEWS] = {0.0, -90.0, 180.0};

static void view_xz(const view_frame *v, const double p[3], double *x, double *z)
{
    *x = v->c * p[0] + v->s * p[2];
    *z = -v->s * p[0] + v->c * p[2];
}

typedef struct draw_buf {
    float *pos;      /* 3 per vertex, world (mesh + markers) */
    float *nrm;      /* 3 per vertex */
    uint8_t *base;   /* 3 per vertex, unlit colour */
    uint8_t *lit;    /* 3 per vertex, this view's shading */
    uint32_t *idx;   /* 3 per triangle */
    uint32_t nv, nt;
    float *ov_pos;   /* overlay (skeleton), pixel coordinates + depth */
    uint8_t *ov_col;
    uint32_t ov_nv, ov_cap;
} draw_buf;

static void draw_buf_free(draw_buf *b)
{
    free(b->pos);
    free(b->nrm);
    free(b->base);
    free(b->lit);
    free(b->idx);
    free(b->ov_pos);
    free(b->ov_col);
}

static void ov_tri(draw_buf *b, const float a[3], const float c[3], const float d[3],
                   const uint8_t rgb[3])
{
    const float *p[3] = {a, c, d};
    for (int k = 0; k < 3; k++) {
        memcpy(b->ov_pos + 3 * (size_t)b->ov_nv, p[k], 3 * sizeof(float));
        memcpy(b->ov_col + 3 * (size_t)b->ov_nv, rgb, 3);
        b->ov_nv++;
    }
}

static void ov_disc(draw_buf *b, float x, float y, float z, float r, const uint8_t rgb[3])
{
    float c[3] = {x, y, z};
    for (int i = 0; i < DISC_SEGS; i++) {
        double a0 = 2.0 * M_PI * i / DISC_SEGS, a1 = 2.0 * M_PI * (i + 1) / DISC_SEGS;
        float p0[3] = {x + r * (float)cos(a0), y + r * (float)sin(a0), z};
        float p1[3] = {x + r * (float)cos(a1), y + r * (float)sin(a1), z};
        ov_tri(b, c, p0, p1, rgb);
    }
}

/* A bone as a screen-aligned quad of half-width hw pixels. */
static void ov_bone(draw_buf *b, const float a[2], const float c[2], float hw, float z,
                    const uint8_t rgb[3])
{
    float dx = c[0] - a[0], dy = c[1] - a[1];
    float l = sqrtf(dx * dx + dy * dy);
    if (l < 1e-3f)
        return;
    float nx = -dy / l * hw, ny = dx / l * hw;
    float p0[3] = {a[0] + nx, a[1] + ny, z}, p1[3] = {a[0] - nx, a[1] - ny, z};
    float p2[3] = {c[0] - nx, c[1] - ny, z}, p3[3] = {c[0] + nx, c[1] + ny, z};
    ov_tri(b, p0, p1, p2, rgb);
    ov_tri(b, p0, p2, p3, rgb);
}

/* Diffuse headlight from the viewer's upper left, plus ambient. |n.l| lights the inside of a
 * hole seen through it as brightly as the outside (two-sided lighting). */
static void shade(draw_buf *b, const view_frame *v)
{
    const double lc[3] = {-0.35, 0.45, 1.0};
    double ll = sqrt(lc[0] * lc[0] + lc[1] * lc[1] + lc[2] * lc[2]);
    /* the camera-space light in world coordinates: the inverse of the view turn */
    double lw[3] = {(v->c * lc[0] - v->s * lc[2]) / ll, lc[1] / ll,
                    (v->s * lc[0] + v->c * lc[2]) / ll};
    for (uint32_t i = 0; i < b->nv; i++) {
        const float *n = b->nrm + 3 * (size_t)i;
        double d = fabs(n[0] * lw[0] + n[1] * lw[1] + n[2] * lw[2]);
        double f = 0.32 + 0.72 * d;
        for (int k = 0; k < 3; k++) {
            double c = b->base[3 * (size_t)i + k] * f;
            b->lit[3 * (size_t)i + k] = (uint8_t)(c > 255.0 ? 255.0 : c + 0.5);
        }
    }
}

static int fill_mesh(draw_buf *b, const hkp_render_scene *s, double marker_r)
{
    for (uint32_t i = 0; i < s->vertex_count; i++)
        for (int k = 0; k < 3; k++) {
            b->pos[3 * (size_t)i + k] = (float)s->positions[3 * (size_t)i + k];
            b->nrm[3 * (size_t)i + k] = s->normals[3 * (size_t)i + k];
        }
    memcpy(b->base, s->colors, 3 * (size_t)s->vertex_count);
    memcpy(b->idx, s->triangles, 3 * (size_t)s->triangle_count * sizeof(uint32_t));
    uint32_t v = s->vertex_count, t = s->triangle_count;
    for (uint32_t m = 0; m < s->marker_count; m++) {
        const double *c = s->marker_points + 3 * (size_t)m;
        uint32_t first = v;
        for (int i = 0; i <= SPH_STACKS; i++) {
            double th = M_PI * i / SPH_STACKS;
            for (int j = 0; j < SPH_SLICES; j++) {
                double ph = 2.0 * M_PI * j / SPH_SLICES;
                double n[3] = {sin(th) * cos(ph), cos(th), sin(th) * sin(ph)};
                for (int k = 0; k < 3; k++) {
                    b->pos[3 * (size_t)v + k] = (float)(c[k] + marker_r * n[k]);
                    b->nrm[3 * (size_t)v + k] = (float)n[k];
                }
                memcpy(b->base + 3 * (size_t)v, s->marker_colors + 3 * (size_t)m, 3);
                v++;
            }
        }
        for (int i = 0; i < SPH_STACKS; i++)
            for (int j = 0; j < SPH_SLICES; j++) {
                uint32_t a = first + (uint32_t)(i * SPH_SLICES + j);
                uint32_t bb = first + (uint32_t)(i * SPH_SLICES + (j + 1) % SPH_SLICES);
                uint32_t c2 = a + SPH_SLICES, d = bb + SPH_SLICES;
                if (i > 0) { /* the top stack's first triangle would be degenerate */
                    uint32_t *q = b->idx + 3 * (size_t)t++;
                    q[0] = a, q[1] = bb, q[2] = c2;
                }
                if (i < SPH_STACKS - 1) {
                    uint32_t *q = b->idx + 3 * (size_t)t++;
                    q[0] = bb, q[1] = d, q[2] = c2;
                }
            }
    }
    b->nv = v;
    b->nt = t;
    return 0;
}

int hkp_render_three_views(const hkp_render_scene *s, uint32_t width, uint32_t height,
                          uint8_t *rgb, hkp_render_layout *layout, hkp_diag *d)
{
    memset(layout, 0, sizeof *layout);
    if (!s->vertex_count || !s->triangle_count) {
        hkp_errf(d, "the mesh has no triangles to draw");
        return -1;
    }
    if (width < 16 || height < 16) {
        hkp_errf(d, "image %ux%u is too small (16x16 at least)", width, height);
        return -1;
    }
    /* extents over the mesh, the landmarks and the joints, per view */
    view_frame vf[HK_RENDER_VIEWS];
    double y0 = INFINITY, y1 = -INFINITY;
    for (int v = 0; v < HK_RENDER_VIEWS; v++) {
        vf[v].c = cos(view_angle_deg[v] * M_PI / 180.0);
        vf[v].s = sin(view_angle_deg[v] * M_PI / 180.0);
        vf[v].x0 = vf[v].z0 = INFINITY;
        vf[v].x1 = vf[v].z1 = -INFINITY;
    }
    const double *sets[3] = {s->positions, s->marker_points, s->joint_points};
    uint32_t counts[3] = {s->vertex_count, s->marker_count, s->joint_count};
    for (int k = 0; k < 3; k++)
        for (uint32_t i = 0; i < counts[k]; i++) {
            const double *p = sets[k] + 3 * (size_t)i;
            y0 = fmin(y0, p[1]);
            y1 = fmax(y1, p[1]);
            for (int v = 0; v < HK_RENDER_VIEWS; v++) {
                double x, z;
                view_xz(&vf[v], p, &x, &z);
                vf[v].x0 = fmin(vf[v].x0, x);
                vf[v].x1 = fmax(vf[v].x1, x);
                vf[v].z0 = fmin(vf[v].z0, z);
                vf[v].z1 = fmax(vf[v].z1, z);
            }
        }
    double yspan = y1 - y0;
    if (!(yspan > 0.0) || !isfinite(yspan)) {
        hkp_errf(d, "the body has no height to draw (y extent %g)", yspan);
        return -1;
    }
    /* one scale for all views: fill the height between margins, unless the widths (with gaps
     * between and beside the views) need less */
    double W = width, H = height;
    double marker_px = fmax(2.5, H / 200.0);
    double margin = fmax(marker_px + 2.0, 0.025 * H), gap = fmax(marker_px + 2.0, 0.02 * W);
    double xsum = 0.0;
    for (int v = 0; v < HK_RENDER_VIEWS; v++)
        xsum += fmax(vf[v].x1 - vf[v].x0, 1e-3 * yspan);
    double scale = fmin((H - 2.0 * margin) / yspan, (W - (HK_RENDER_VIEWS + 1) * gap) / xsum);
    if (!(scale > 0.0)) {
        hkp_errf(d, "image %ux%u leaves no room for the views", width, height);
        return -1;
    }
    double extra = (W - xsum * scale) / (HK_RENDER_VIEWS + 1); /* gap after widening */
    layout->scale = scale;
    double xpos = extra;
    uint32_t prev_end = 0;
    for (int v = 0; v < HK_RENDER_VIEWS; v++) {
        double w = fmax(vf[v].x1 - vf[v].x0, 1e-3 * yspan) * scale;
        double end = v == HK_RENDER_VIEWS - 1 ? W : xpos + w + 0.5 * extra;
        uint32_t e = (uint32_t)lround(end);
        layout->slot_x[v] = prev_end;
        layout->slot_w[v] = e > prev_end ? e - prev_end : 1;
        prev_end = e;
        xpos += w + extra;
    }

    double marker_r = marker_px / scale;
    uint32_t nv = s->vertex_count + s->marker_count * SPH_VERTS;
    uint32_t nt = s->triangle_count + s->marker_count * SPH_TRIS;
    draw_buf b = {0};
    b.pos = malloc(3 * (size_t)nv * sizeof *b.pos);
    b.nrm = malloc(3 * (size_t)nv * sizeof *b.nrm);
    b.base = malloc(3 * (size_t)nv);
    b.lit = malloc(3 * (size_t)nv);
    b.idx = malloc(3 * (size_t)nt * sizeof *b.idx);
    uint32_t nbones = 0;
    for (uint32_t j = 0; j < s->joint_count; j++)
        nbones += s->joint_parents[j] >= 0;
    b.ov_cap = HK_RENDER_VIEWS * 3 * (2 * nbones + 2 * DISC_SEGS * s->joint_count);
    b.ov_pos = malloc(3 * (size_t)(b.ov_cap ? b.ov_cap : 1) * sizeof *b.ov_pos);
    b.ov_col = malloc(3 * (size_t)(b.ov_cap ? b.ov_cap : 1));
    uint8_t *img = malloc((size_t)width * height * 4);
    if (!b.pos || !b.nrm || !b.base || !b.lit || !b.idx || !b.ov_pos || !b.ov_col || !img) {
        draw_buf_free(&b);
        free(img);
        return -2;
    }
    fill_mesh(&b, s, marker_r);

    /* the skeleton in pixel coordinates (GL's: y up from the bottom row) */
    const uint8_t bone_rgb[3] = {255, 196, 0}, rim_rgb[3] = {30, 30, 30},
                  dot_rgb[3] = {255, 236, 80};
    float bone_hw = (float)fmax(1.0, H / 640.0), dot_r = (float)fmax(2.0, H / 220.0);
    for (int v = 0; v < HK_RENDER_VIEWS; v++) {
        double cx = 0.5 * (vf[v].x0 + vf[v].x1), cy = 0.5 * (y0 + y1);
        double px0 = layout->slot_x[v] + 0.5 * layout->slot_w[v];
        for (uint32_t j = 0; j < s->joint_count; j++) {
            int32_t p = s->joint_parents[j];
            if (p < 0)
                continue;
            float a[2], c[2];
            double x, z;
            view_xz(&vf[v], s->joint_points + 3 * (size_t)j, &x, &z);
            a[0] = (float)(px0 + (x - cx) * scale);
            a[1] = (float)(0.5 * H + (s->joint_points[3 * (size_t)j + 1] - cy) * scale);
            view_xz(&vf[v], s->joint_points + 3 * (size_t)p, &x, &z);
            c[0] = (float)(px0 + (x - cx) * scale);
            c[1] = (float)(0.5 * H + (s->joint_points[3 * (size_t)p + 1] - cy) * scale);
            ov_bone(&b, a, c, bone_hw, 0.2f, bone_rgb);
        }
        for (uint32_t j = 0; j < s->joint_count; j++) {
            double x, z;
            view_xz(&vf[v], s->joint_points + 3 * (size_t)j, &x, &z);
            float px = (float)(px0 + (x - cx) * scale);
            float py = (float)(0.5 * H + (s->joint_points[3 * (size_t)j + 1] - cy) * scale);
            ov_disc(&b, px, py, 0.4f, dot_r + 1.5f, rim_rgb);
            ov_disc(&b, px, py, 0.6f, dot_r, dot_rgb);
        }
    }

    int rc = 0;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) {
        hkp_errf(d, "OSMesa could not create an off-screen OpenGL context");
        rc = -1;
        goto out;
    }
    if (!OSMesaMakeCurrent(ctx, img, GL_UNSIGNED_BYTE, (GLsizei)width, (GLsizei)height)) {
        hkp_errf(d, "OSMesa could not bind a %ux%u image (too large?)", width,
                height);
        rc = -1;
        goto out;
    }
    const char *r = (const char *)glGetString(GL_RENDERER);
    snprintf(layout->renderer, sizeof layout->renderer, "%s", r ? r : "?");
    glClearColor(HK_RENDER_BG_R / 255.0f, HK_RENDER_BG_G / 255.0f, HK_RENDER_BG_B / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnable(GL_SCISSOR_TEST);
    for (int v = 0; v < HK_RENDER_VIEWS; v++) {
        shade(&b, &vf[v]);
        double half_w = 0.5 * layout->slot_w[v] / scale, half_h = 0.5 * H / scale;
        double cx = 0.5 * (vf[v].x0 + vf[v].x1), cy = 0.5 * (y0 + y1);
        double zpad = 0.05 * (vf[v].z1 - vf[v].z0) + 2.0 * marker_r + 0.01;
        glViewport((GLint)layout->slot_x[v], 0, (GLsizei)layout->slot_w[v], (GLsizei)height);
        glScissor((GLint)layout->slot_x[v], 0, (GLsizei)layout->slot_w[v], (GLsizei)height);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(cx - half_w, cx + half_w, cy - half_h, cy + half_h, -(vf[v].z1 + zpad),
                -(vf[v].z0 - zpad));
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotated(view_angle_deg[v], 0.0, 1.0, 0.0);
        glVertexPointer(3, GL_FLOAT, 0, b.pos);
        glColorPointer(3, GL_UNSIGNED_BYTE, 0, b.lit);
        glDrawRangeElements(GL_TRIANGLES, 0, b.nv - 1, (GLsizei)(3 * b.nt), GL_UNSIGNED_INT,
                            b.idx);
    }
    if (b.ov_nv) {
        /* the skeleton shows through the body: a fresh depth buffer, pixel coordinates */
        glDisable(GL_SCISSOR_TEST);
        glClear(GL_DEPTH_BUFFER_BIT);
        glViewport(0, 0, (GLsizei)width, (GLsizei)height);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glVertexPointer(3, GL_FLOAT, 0, b.ov_pos);
        glColorPointer(3, GL_UNSIGNED_BYTE, 0, b.ov_col);
        glDrawArrays(GL_TRIANGLES, 0, (GLsizei)b.ov_nv);
    }
    glFinish();
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        hkp_errf(d, "OpenGL error 0x%04x while drawing", (unsigned)e);
        rc = -1;
        goto out;
    }
    /* OSMesa's rows run bottom-up */
    for (uint32_t y = 0; y < height; y++) {
        const uint8_t *src = img + (size_t)(height - 1 - y) * width * 4;
        uint8_t *dst = rgb + (size_t)y * width * 3;
        for (uint32_t x = 0; x < width; x++) {
            dst[3 * x] = src[4 * x];
            dst[3 * x + 1] = src[4 * x + 1];
            dst[3 * x + 2] = src[4 * x + 2];
        }
    }
out:
    if (ctx)
        OSMesaDestroyContext(ctx);
    draw_buf_free(&b);
    free(img);
    return rc;
}
