/* Cancellation for the plugin cores, which know nothing of the host: the stage wrapper hands
 * its host->cancelled() down through an hk_cancel, and a core polls it in its main loops (every
 * few thousand items, a few ms of work) and stops with HK_CORE_CANCELLED (int-returning cores)
 * or HK_ERR_CANCELLED. A NULL hk_cancel never cancels, so tools and tests pass nothing. */
#ifndef HK_CANCEL_H
#define HK_CANCEL_H

#define HK_CORE_CANCELLED (-3)

typedef struct hk_cancel {
    int (*fn)(void *user);
    void *user;
} hk_cancel;

static inline int hk_cancel_now(const hk_cancel *c)
{
    return c && c->fn && c->fn(c->user);
}

#endif
