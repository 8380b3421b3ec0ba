/* hk_clock.h: the one wall clock of the plugins, their benchmarks and tests (monotonic seconds,
 * for stage statistics; the host times whole stages itself). */
#ifndef HK_CLOCK_H
#define HK_CLOCK_H

#include <time.h>

static inline double hkp_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif
