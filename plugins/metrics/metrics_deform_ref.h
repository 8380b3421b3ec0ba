/* metrics.deform_reference's options and run function, for the stage table in
 * metrics_plugin.c. */
#ifndef HKP_METRICS_DEFORM_REF_H
#define HKP_METRICS_DEFORM_REF_H

#include <hanimkit/hanimkit_plugin.h>

#define HKP_DEFORM_REF_OPT_COUNT 6
extern const hk_option_spec hkp_deform_ref_opts[HKP_DEFORM_REF_OPT_COUNT];
hk_status hkp_deform_ref_run(hk_ctx *ctx, const hk_host *host, hk_body *body);

#endif
