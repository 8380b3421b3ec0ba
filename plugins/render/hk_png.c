/* PNG output through libpng. zlib level 1 with the Up filter: a preview is mostly flat
 * background and smooth shading, where that is within a few per cent of the default's size at
 * a fraction of its time. */
#include "hk_render.h"

#include <png.h>

#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

typedef struct png_err {
    char msg[200];
} png_err;

static void on_error(png_structp png, png_const_charp msg)
{
    png_err *e = png_get_error_ptr(png);
    snprintf(e->msg, sizeof e->msg, "%s", msg);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

int hkp_png_write_rgb(const char *path, const uint8_t *rgb, uint32_t width, uint32_t height,
                     hkp_diag *d)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        hkp_errf(d, "%s: cannot create the PNG: %s", path, strerror(errno));
        return -1;
    }
    png_err pe = {""};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &pe, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_write_struct(&png, NULL);
        fclose(f);
        hkp_errf(d, "%s: out of memory for the PNG writer", path);
        return -1;
    }
    /* volatile: read after a longjmp back here */
    volatile int failed = 0;
    if (setjmp(png_jmpbuf(png))) {
        failed = 1;
    } else {
        png_init_io(png, f);
        png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_set_compression_level(png, 1);
        png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
        png_write_info(png, info);
        for (uint32_t y = 0; y < height; y++)
            png_write_row(png, rgb + (size_t)y * width * 3);
        png_write_end(png, NULL);
    }
    png_destroy_write_struct(&png, &info);
    int close_failed = fclose(f) != 0;
    if (failed || close_failed) {
        hkp_errf(d, "%s: cannot write the PNG: %s", path,
                failed ? pe.msg : strerror(errno));
        return -1;
    }
    return 0;
}
