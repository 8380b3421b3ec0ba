/* hk_diag.h: the one error convention of the algorithm cores.
 *
 * A core returns the SDK's hk_status (HK_OK; HK_ERR_INPUT for bad data, naming the element;
 * HK_ERR_FAILED when the algorithm found no result; HK_ERR_NOMEM) and on failure leaves one
 * message in diag->err. Messages never start with a stage id: the host prefixes the stage's
 * label once. Warnings (skipped rows, dropped faces) go to diag->warn when it is set. diag may
 * be NULL: then nothing is written. The stage wrappers hand err to host->fail and route warn to
 * host->log. */
#ifndef HK_DIAG_H
#define HK_DIAG_H

#include <hanimkit/hanimkit.h>

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#define HKP_ERR_MAX 512

typedef void (*hkp_warn_fn)(void *user, const char *msg);

typedef struct hkp_diag {
    char err[HKP_ERR_MAX];
    hkp_warn_fn warn; /* may be NULL */
    void *warn_user;
} hkp_diag;

/* Sets the message, cut to fit. */
static inline void hkp_errf(hkp_diag *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static inline void hkp_errf(hkp_diag *d, const char *fmt, ...)
{
    if (d) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(d->err, sizeof d->err, fmt, ap);
        va_end(ap);
    }
}

/* The same, returning status, so a core can `return hkp_fail(...)`. */
static inline hk_status hkp_fail(hkp_diag *d, hk_status status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static inline hk_status hkp_fail(hkp_diag *d, hk_status status, const char *fmt, ...)
{
    if (d) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(d->err, sizeof d->err, fmt, ap);
        va_end(ap);
    }
    return status;
}

static inline void hkp_warn(hkp_diag *d, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static inline void hkp_warn(hkp_diag *d, const char *fmt, ...)
{
    if (!d || !d->warn)
        return;
    char msg[HKP_ERR_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    d->warn(d->warn_user, msg);
}

/* The older cores' internal int codes (0, -1 bad input or no result, -2 no memory, -3
 * HK_CORE_CANCELLED) at their public boundary; failed says which status -1 means there. An
 * hk_status passes unchanged. */
static inline hk_status hkp_status_of(int rc, hk_status failed)
{
    return rc == 0    ? HK_OK
           : rc == -2 ? HK_ERR_NOMEM
           : rc == -3 ? HK_ERR_CANCELLED
           : rc > 0   ? (hk_status)rc
                      : failed;
}

/* The calling stage, for callbacks into the host: the stage wrappers' warning route
 * (diag.warn = hkp_warn_to_host, diag.warn_user = &ref) and output allocation (hk_mesh_alloc.h). */
typedef struct hkp_host_ref {
    hk_ctx *ctx;
    const hk_host *host;
} hkp_host_ref;

static inline void hkp_warn_to_host(void *user, const char *msg)
{
    const hkp_host_ref *w = (const hkp_host_ref *)user;
    w->host->log(w->ctx, HK_LOG_WARN, "%s", msg);
}

#endif
