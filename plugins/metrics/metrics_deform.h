/* metrics.deform's options and run function, for the stage table in metrics_plugin.c. */
#ifndef HK_METRICS_DEFORM_STAGE_H
#define HK_METRICS_DEFORM_STAGE_H

#include <hanimkit/hanimkit_plugin.h>

#define HK_METRICS_DEFORM_OPT_COUNT 3
extern const hk_option_spec hkp_metrics_deform_opts[HK_METRICS_DEFORM_OPT_COUNT];
hk_status hkp_metrics_deform_run(hk_ctx *ctx, const hk_host *host, hk_body *body);

/* The checks both deformation metrics make: posed meshes present, and poses, mesh, weights and
 * skeleton of one size. HK_OK or the failure (reported). */
hk_status hkp_posed_body_check(hk_ctx *ctx, const hk_host *host, const hk_body *body);

#endif
