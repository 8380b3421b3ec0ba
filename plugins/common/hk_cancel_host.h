/* The stage wrapper's side of hk_cancel.h: an hkp_cancel that asks host->cancelled(). */
#ifndef HK_CANCEL_HOST_H
#define HK_CANCEL_HOST_H

#include <hanimkit/hanimkit.h>

#include "hk_cancel.h"

typedef struct hkp_cancel_host {
    hkp_cancel cancel;
    const hk_host *host;
    hk_ctx *ctx;
} hkp_cancel_host;

static inline int hkp_cancel_host_fn(void *user)
{
    const hkp_cancel_host *h = (const hkp_cancel_host *)user;
    return h->host->cancelled(h->ctx) != 0;
}

static inline const hkp_cancel *hkp_cancel_from_host(hkp_cancel_host *h, const hk_host *host,
                                                   hk_ctx *ctx)
{
    h->cancel.fn = hkp_cancel_host_fn;
    h->cancel.user = h;
    h->host = host;
    h->ctx = ctx;
    return &h->cancel;
}

#endif
