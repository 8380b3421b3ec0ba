/* metrics.anthropometry's options and run function, for the stage table in metrics_plugin.c. */
#ifndef HK_METRICS_ANTHRO_STAGE_H
#define HK_METRICS_ANTHRO_STAGE_H

#include <hanimkit/hanimkit_plugin.h>

#define HK_METRICS_ANTHRO_OPT_COUNT 2
extern const hk_option_spec hkp_metrics_anthro_opts[HK_METRICS_ANTHRO_OPT_COUNT];
hk_status hkp_metrics_anthro_run(hk_ctx *ctx, const hk_host *host, hk_body *body);

#endif
