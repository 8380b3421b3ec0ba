/* hk_errbuf.h: formatting into a caller's fixed-size error buffer, the way the algorithm cores
 * report what went wrong (the stage wrapper passes the text on to host->fail). */
#ifndef HK_ERRBUF_H
#define HK_ERRBUF_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

/* err may be NULL or n 0: then nothing is written. The text is cut to fit. */
static inline void hk_errf(char *err, size_t n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static inline void hk_errf(char *err, size_t n, const char *fmt, ...)
{
    if (!err || !n)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
}

#endif
