/* The stage wrapper's side of hk_cancel.h: an hk_cancel that asks host->cancelled(). */
#ifndef HK_CANCEL_HOST_H
#define HK_CANCEL_HOST_H

#include <hanimkit/hanimkit.h>

#include "hk_cancel.h"

typedef struct hk_cancel_host {
    hk_cancel cancel;
    const hk_host *host;
    hk_ctx *ctx;
} hk_cancel_host;

static inline int hk_cancel_host_fn(void *user)
{
    const hk_cancel_host *h = (const hk_cancel_host *)user;
    return h->host->cancelled(h->ctx) != 0;
}

static inline const hk_cancel *hk_cancel_from_host(hk_cancel_host *h, const hk_host *host,
                                                   hk_ctx *ctx)
{
    h->cancel.fn = hk_cancel_host_fn;
    h->cancel.user = h;
    h->host = host;
    h->ctx = ctx;
    return &h->cancel;
}

#endif
