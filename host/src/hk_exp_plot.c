/* Experiment plots (hk_exp.h): SVG written here, PNG rendered from it through librsvg. */
#include <cairo.h>
#include <librsvg/rsvg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hk_exp.h"
#include "hk_stats.h"

/* Text widths for layout: DejaVu Sans (what fontconfig gives "sans-serif" on Debian) averages
 * about 0.6 em per character; overestimating keeps labels inside the canvas. */
#define FONT_PX 13
static double text_w(const char *s, double px)
{
    return 0.62 * px * (double)strlen(s);
}

typedef struct axis_x {
    double lo, hi;  /* data range shown */
    double x0, x1;  /* pixels */
    double step;    /* tick step */
} axis_x;

static double nice_step(double range, int target)
{
    double raw = range / target;
    double mag = pow(10, floor(log10(raw)));
    double f = raw / mag;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

static axis_x make_axis(double lo, double hi, double x0, double x1)
{
    axis_x a = {lo, hi, x0, x1, 1};
    if (!isfinite(lo) || !isfinite(hi)) {
        a.lo = 0;
        a.hi = 1;
    }
    if (a.hi - a.lo <= 1e-12 * (fabs(a.hi) + fabs(a.lo) + 1e-300)) {
        double w = fabs(a.lo) > 0 ? 0.1 * fabs(a.lo) : 1;
        a.lo -= w;
        a.hi += w;
    }
    a.step = nice_step(a.hi - a.lo, 5);
    a.lo = floor(a.lo / a.step) * a.step;
    a.hi = ceil(a.hi / a.step) * a.step;
    return a;
}

static double ax_px(const axis_x *a, double v)
{
    return a->x0 + (a->x1 - a->x0) * (v - a->lo) / (a->hi - a->lo);
}

static void fmt_tick(char *buf, size_t n, double v, double step)
{
    if (fabs(v) < step * 1e-9)
        v = 0;
    /* whole numbers in full (16000, not 1.6e+04) up to a million */
    if (step >= 1 && fabs(v) < 1e6)
        snprintf(buf, n, "%.0f", v);
    else
        snprintf(buf, n, "%.4g", v);
}

static void draw_x_axis(hk_strbuf *b, const axis_x *a, double y_top, double y_axis,
                        const char *title)
{
    char t[64];
    for (double v = a->lo; v <= a->hi + a->step * 1e-6; v += a->step) {
        double x = ax_px(a, v);
        fmt_tick(t, sizeof t, v, a->step);
        hk_sb_printf(b,
                     "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e3e3e3\"/>\n"
                     "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>\n"
                     "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n",
                     x, y_top, x, y_axis, x, y_axis, x, y_axis + 5, x, y_axis + 19, t);
    }
    hk_sb_printf(b,
                 "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>\n"
                 "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\" font-weight=\"bold\">",
                 a->x0, y_axis, a->x1, y_axis, 0.5 * (a->x0 + a->x1), y_axis + 40);
    hk_sb_add_html(b, title);
    hk_sb_add(b, "</text>\n");
}

static int cmp_double(const void *x, const void *y)
{
    double a = *(const double *)x, c = *(const double *)y;
    return a < c ? -1 : a > c;
}

static const char *direction_text(int better)
{
    return better > 0 ? "higher is better" : better < 0 ? "lower is better"
                                                        : "direction not declared";
}

static char *axis_title(const hk_exp_metric *m, const char *prefix)
{
    return *m->unit ? hk_sprintf("%s%s (%s)", prefix, m->name, m->unit)
                    : hk_sprintf("%s%s", prefix, m->name);
}

static void svg_head(hk_strbuf *b, double w, double h, const char *title, const char *sub)
{
    hk_sb_printf(b,
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                 "viewBox=\"0 0 %.0f %.0f\" font-family=\"DejaVu Sans, sans-serif\" "
                 "font-size=\"%d\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
                 "<text x=\"12\" y=\"22\" font-size=\"15\" font-weight=\"bold\">",
                 w, h, w, h, FONT_PX);
    hk_sb_add_html(b, title);
    hk_sb_add(b, "</text>\n<text x=\"12\" y=\"40\" fill=\"#555\">");
    hk_sb_add_html(b, sub);
    hk_sb_add(b, "</text>\n");
}

char *hk_exp_svg_strip(const hk_exp_data *d, size_t m)
{
    const hk_exp_metric *met = &d->metrics[m];
    double lo = INFINITY, hi = -INFINITY, label_w = 0;
    for (size_t v = 0; v < d->nv; v++) {
        double w = text_w(d->variants[v], FONT_PX);
        label_w = w > label_w ? w : label_w;
        for (size_t b = 0; b < d->nb; b++) {
            double x = hk_exp_value(d, m, v, b);
            if (isfinite(x)) {
                lo = x < lo ? x : lo;
                hi = x > hi ? x : hi;
            }
        }
    }
    const double row_h = 44, top = 56, plot_w = 560, right = 90;
    double left = 20 + label_w;
    double width = left + plot_w + right, height = top + row_h * (double)d->nv + 78;
    axis_x ax = make_axis(lo, hi, left, left + plot_w);
    hk_strbuf b = {0};
    char *sub = hk_sprintf("%s; %zu bodies per variant%s", direction_text(met->better), d->nb,
                           met->is_time && d->repeats > 1 ? ", each the median of its repeats"
                                                          : "");
    svg_head(&b, width, height, met->name, sub);
    free(sub);
    double y_axis = top + row_h * (double)d->nv + 4;
    char *title = axis_title(met, "");
    draw_x_axis(&b, &ax, top, y_axis, title);
    free(title);
    double *vals = hk_xcalloc(d->nb + 1, sizeof *vals);
    for (size_t v = 0; v < d->nv; v++) {
        double cy = top + row_h * ((double)v + 0.5);
        size_t n = 0, missing = 0;
        for (size_t bd = 0; bd < d->nb; bd++) {
            double x = hk_exp_value(d, m, v, bd);
            if (isfinite(x))
                vals[n++] = x;
            else
                missing++;
        }
        hk_sb_printf(&b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">", left - 10, cy + 4);
        hk_sb_add_html(&b, d->variants[v]);
        hk_sb_add(&b, "</text>\n");
        if (v % 2 == 0)
            hk_sb_printf(&b,
                         "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                         "fill=\"#f6f8fb\"/>\n",
                         left, cy - row_h / 2, plot_w, row_h);
        if (n) {
            qsort(vals, n, sizeof *vals, cmp_double);
            double q1 = hk_quantile_sorted(vals, n, 0.25), med = hk_quantile_sorted(vals, n, 0.5);
            double q3 = hk_quantile_sorted(vals, n, 0.75);
            double xmin = ax_px(&ax, vals[0]), xmax = ax_px(&ax, vals[n - 1]);
            /* whiskers: the range, with end ticks */
            const double seg[3][4] = {{xmin, cy, xmax, cy},
                                      {xmin, cy - 7, xmin, cy + 7},
                                      {xmax, cy - 7, xmax, cy + 7}};
            for (int k = 0; k < 3; k++)
                hk_sb_printf(&b,
                             "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                             "stroke=\"#777\"/>\n",
                             seg[k][0], seg[k][1], seg[k][2], seg[k][3]);
            hk_sb_printf(&b,
                         "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"24\" "
                         "fill=\"#cfe0f5\" stroke=\"#4a78b0\"/>\n"
                         "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#c0392b\" "
                         "stroke-width=\"3\"/>\n",
                         ax_px(&ax, q1), cy - 12, fmax(ax_px(&ax, q3) - ax_px(&ax, q1), 1), 
                         ax_px(&ax, med), cy - 12, ax_px(&ax, med), cy + 12);
        }
        for (size_t bd = 0, k = 0; bd < d->nb; bd++) {
            double x = hk_exp_value(d, m, v, bd);
            if (!isfinite(x))
                continue;
            /* Spread the dots vertically by body, so equal values stay visible. */
            double dy = ((double)(k++ % 5) - 2.0) * 4.0;
            hk_sb_printf(&b,
                         "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"#1f4e8c\" "
                         "fill-opacity=\"0.8\"><title>",
                         ax_px(&ax, x), cy + dy);
            hk_sb_add_html(&b, d->bodies[bd]);
            hk_sb_printf(&b, ": %.6g</title></circle>\n", x);
        }
        if (missing)
            hk_sb_printf(&b, "<text x=\"%.1f\" y=\"%.1f\" fill=\"#b03a2e\">%zu missing</text>\n",
                         left + plot_w + 8, cy + 4, missing);
    }
    free(vals);
    hk_sb_printf(&b,
                 "<text x=\"12\" y=\"%.1f\" fill=\"#555\">dots: bodies; box: quartiles; red: "
                 "median; whiskers: range</text>\n</svg>\n",
                 height - 10);
    return b.s;
}

char *hk_exp_svg_diff(const hk_exp_data *d, size_t m, const hk_exp_pair *pairs, size_t np)
{
    if (d->baseline < 0 || !np)
        return NULL;
    const hk_exp_metric *met = &d->metrics[m];
    size_t base = (size_t)d->baseline;
    double lo = 0, hi = 0, label_w = 0;
    for (size_t i = 0; i < np; i++) {
        double w = text_w(d->variants[pairs[i].a], FONT_PX);
        label_w = w > label_w ? w : label_w;
        if (isfinite(pairs[i].lo))
            lo = fmin(lo, pairs[i].lo), hi = fmax(hi, pairs[i].hi);
        for (size_t bd = 0; bd < d->nb; bd++) {
            double x = hk_exp_value(d, m, pairs[i].a, bd) - hk_exp_value(d, m, base, bd);
            if (isfinite(x))
                lo = fmin(lo, x), hi = fmax(hi, x);
        }
    }
    const double row_h = 44, top = 56, plot_w = 560, right = 30;
    double left = 20 + label_w;
    double width = left + plot_w + right, height = top + row_h * (double)np + 96;
    axis_x ax = make_axis(lo, hi, left, left + plot_w);
    hk_strbuf b = {0};
    char *head = hk_sprintf("%s: paired difference to %s", met->name, d->variants[base]);
    char *sub = hk_sprintf("per body: variant - %s; diamond: mean, bar: %.0f %% bootstrap "
                           "interval",
                           d->variants[base], 100 * d->level);
    svg_head(&b, width, height, head, sub);
    free(head);
    free(sub);
    double y_axis = top + row_h * (double)np + 4;
    char *prefix = hk_sprintf("difference to %s in ", d->variants[base]);
    char *title = axis_title(met, prefix);
    draw_x_axis(&b, &ax, top, y_axis, title);
    free(prefix);
    free(title);
    double x0 = ax_px(&ax, 0);
    hk_sb_printf(&b,
                 "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\" "
                 "stroke-dasharray=\"4 3\"/>\n",
                 x0, top, x0, y_axis);
    if (met->better) {
        int left_better = met->better < 0; /* lower is better: better lies to the left */
        hk_sb_printf(&b,
                     "<text x=\"%.1f\" y=\"%.1f\" fill=\"%s\">&#8592; %s</text>\n"
                     "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\" fill=\"%s\">%s "
                     "&#8594;</text>\n",
                     left + 4, height - 30, left_better ? "#2e7d32" : "#b03a2e",
                     left_better ? "better" : "worse", left + plot_w - 4, height - 30,
                     left_better ? "#b03a2e" : "#2e7d32", left_better ? "worse" : "better");
    }
    for (size_t i = 0; i < np; i++) {
        const hk_exp_pair *p = &pairs[i];
        double cy = top + row_h * ((double)i + 0.5);
        if (i % 2 == 0)
            hk_sb_printf(&b,
                         "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                         "fill=\"#f6f8fb\"/>\n",
                         left, cy - row_h / 2, plot_w, row_h);
        hk_sb_printf(&b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">", left - 10, cy + 4);
        hk_sb_add_html(&b, d->variants[p->a]);
        hk_sb_add(&b, "</text>\n");
        for (size_t bd = 0, k = 0; bd < d->nb; bd++) {
            double x = hk_exp_value(d, m, p->a, bd) - hk_exp_value(d, m, base, bd);
            if (!isfinite(x))
                continue;
            double dy = ((double)(k++ % 5) - 2.0) * 4.0;
            hk_sb_printf(&b,
                         "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"#1f4e8c\" "
                         "fill-opacity=\"0.6\"><title>",
                         ax_px(&ax, x), cy + dy);
            hk_sb_add_html(&b, d->bodies[bd]);
            hk_sb_printf(&b, ": %.6g</title></circle>\n", x);
        }
        if (!p->n)
            hk_sb_printf(&b, "<text x=\"%.1f\" y=\"%.1f\" fill=\"#b03a2e\">no body with "
                             "values from both</text>\n",
                         left + 8, cy + 4);
        if (isfinite(p->lo))
            hk_sb_printf(&b,
                         "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#c0392b\" "
                         "stroke-width=\"4\" stroke-opacity=\"0.8\"/>\n",
                         ax_px(&ax, p->lo), cy, ax_px(&ax, p->hi), cy);
        if (isfinite(p->mean)) {
            double x = ax_px(&ax, p->mean);
            hk_sb_printf(&b,
                         "<path d=\"M %.1f %.1f l 7 7 l -7 7 l -7 -7 z\" fill=\"#c0392b\" "
                         "stroke=\"white\"/>\n",
                         x, cy - 7);
        }
    }
    hk_sb_printf(&b,
                 "<text x=\"12\" y=\"%.1f\" fill=\"#555\">dots: bodies (variant - %s); diamond: "
                 "mean difference; red bar: its interval</text>\n</svg>\n",
                 height - 10, d->variants[base]);
    return b.s;
}

int hk_exp_svg_to_png(const char *svg, const char *png_path, char **err)
{
    *err = NULL;
    GError *gerr = NULL;
    RsvgHandle *h = rsvg_handle_new_from_data((const guint8 *)svg, strlen(svg), &gerr);
    if (!h) {
        *err = hk_sprintf("cannot parse the plot's SVG: %s", gerr ? gerr->message : "?");
        if (gerr)
            g_error_free(gerr);
        return -1;
    }
    gdouble w = 0, hgt = 0;
    if (!rsvg_handle_get_intrinsic_size_in_pixels(h, &w, &hgt) || w < 1 || hgt < 1) {
        g_object_unref(h);
        *err = hk_strdup("the plot's SVG has no size");
        return -1;
    }
    /* Twice the SVG's pixel size, so the picture stays sharp on a high-density screen. */
    const double scale = 2;
    cairo_surface_t *surf = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, (int)ceil(w * scale),
                                                       (int)ceil(hgt * scale));
    cairo_t *cr = cairo_create(surf);
    RsvgRectangle vp = {0, 0, w * scale, hgt * scale};
    int rc = 0;
    if (!rsvg_handle_render_document(h, cr, &vp, &gerr)) {
        *err = hk_sprintf("cannot render the plot: %s", gerr ? gerr->message : "?");
        if (gerr)
            g_error_free(gerr);
        rc = -1;
    }
    cairo_destroy(cr);
    g_object_unref(h);
    if (!rc) {
        char *tmp = hk_sprintf("%s.hk-tmp-%ld", png_path, (long)getpid());
        if (cairo_surface_write_to_png(surf, tmp) != CAIRO_STATUS_SUCCESS ||
            rename(tmp, png_path) != 0) {
            *err = hk_sprintf("cannot write '%s'", png_path);
            remove(tmp);
            rc = -1;
        }
        free(tmp);
    }
    cairo_surface_destroy(surf);
    return rc;
}
