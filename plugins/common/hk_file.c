#include "hk_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static hk_status read_stream(FILE *f, const char *path, size_t max, char **data, size_t *size,
                             hkp_diag *diag)
{
    size_t cap = 1u << 16, len = 0;
    char *buf = malloc(cap + 1);
    if (!buf)
        return hkp_fail(diag, HK_ERR_NOMEM, "%s: out of memory", path);
    for (;;) {
        size_t got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (len > max) {
            free(buf);
            return hkp_fail(diag, HK_ERR_INPUT, "%s: larger than %zu bytes", path, max);
        }
        if (got == 0)
            break;
        if (len == cap) {
            /* grow only as data arrives, so a stream cannot make us allocate more than it has */
            char *nb = realloc(buf, 2 * cap + 1);
            if (!nb) {
                free(buf);
                return hkp_fail(diag, HK_ERR_NOMEM, "%s: out of memory", path);
            }
            buf = nb;
            cap *= 2;
        }
    }
    if (ferror(f)) {
        free(buf);
        return hkp_fail(diag, HK_ERR_INPUT, "%s: read error", path);
    }
    buf[len] = 0;
    *data = buf;
    *size = len;
    return HK_OK;
}

hk_status hkp_read_file(const char *path, size_t max, char **data, size_t *size, hkp_diag *diag)
{
    *data = NULL;
    *size = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return hkp_fail(diag, HK_ERR_INPUT, "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fileno(f), &st) != 0 || S_ISDIR(st.st_mode)) {
        fclose(f);
        return hkp_fail(diag, HK_ERR_INPUT, "%s: not a regular file", path);
    }
    if (!S_ISREG(st.st_mode)) {
        hk_status s = read_stream(f, path, max, data, size, diag);
        fclose(f);
        return s;
    }
    if ((uint64_t)st.st_size > (uint64_t)max) {
        fclose(f);
        return hkp_fail(diag, HK_ERR_INPUT, "%s: larger than %zu bytes", path, max);
    }
    size_t n = (size_t)st.st_size;
    char *p = malloc(n + 1);
    if (!p) {
        fclose(f);
        return hkp_fail(diag, HK_ERR_NOMEM, "%s: out of memory for %zu bytes", path, n);
    }
    size_t got = n ? fread(p, 1, n, f) : 0;
    int bad = ferror(f);
    fclose(f);
    if (bad || got != n) {
        free(p);
        return hkp_fail(diag, HK_ERR_INPUT, "%s: read error", path);
    }
    p[n] = 0;
    *data = p;
    *size = n;
    return HK_OK;
}
