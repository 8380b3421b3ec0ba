/* A plugin as a third party built it against the ABI 1.1 SDK (the frozen headers in
 * tests/core/abi_1_1): it must load and run unchanged in a 1.2 host, which sees no metric
 * declarations for it. */
#include "hanimkit/hanimkit_plugin.h"

#if HK_ABI_MINOR != 1
#error "fx_abi11 must be built against the frozen ABI 1.1 headers"
#endif

static hk_status fill(hk_ctx *ctx, const hk_host *host, hk_body *body)
{
    host->metric(ctx, "error_mm", body->mesh->positions[3] + 2, "mm");
    host->metric(ctx, "plugin_abi_minor", HK_ABI_MINOR, "");
    host->metric(ctx, "host_abi_minor", HK_ABI_VERSION_MINOR(host->abi_version), "");
    return HK_OK;
}

static const hk_option_spec opts[] = {
    HK_OPTION_INT("level", "1", 0, 9, "an option"),
};
static const hk_stage stages[] = {
    HK_STAGE("abi11.fill", "holefill", "1.0.0", "a 1.1 stage: error = seed + 2", opts,
             HK_SLOT_MESH, 0, fill),
};
HK_PLUGIN_DEFINE("hanimkit-test-abi11", "1.1.0", stages)
