/* Cancellation for the plugin cores, which know nothing of the host: the stage wrapper hands
 * its host->cancelled() down through an hkp_cancel, and a core polls it in its main loops (every
 * few thousand items, a few ms of work) and stops with HK_CORE_CANCELLED (int-returning cores)
 * or HK_ERR_CANCELLED. A NULL hkp_cancel never cancels, so tools and tests pass nothing. */
#ifndef HK_CANCEL_H
#define HK_CANCEL_H

#define HK_CORE_CANCELLED (-3)

typedef struct hkp_cancel {
    int (*fn)(void *user);
    void *user;
} hkp_cancel;

static inline int hkp_cancel_now(const hkp_cancel *c)
{
    return c && c->fn && c->fn(c->user);
}

#endif
