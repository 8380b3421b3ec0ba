/* hanimkit report: merges batch summaries (hk_batch.c). */
#include <stdio.h>

#include "hk_batch.h"
#include "hk_cli.h"

static const char *const usage_report =
    "usage: hanimkit report OUTDIR... [-o MERGED_DIR]\n"
    "\n"
    "Merges the batch summaries found in the folders (one per shard, or several runs), prints\n"
    "the bodies that never completed and the shards without a completion record, and writes\n"
    "MERGED_DIR/summary.csv and summary.json. Exits 1 when anything never completed.\n";


static int report_option(void *user, int opt, const char *arg)
{
    if (opt != 'o')
        return HK_CLI_PASS;
    *(const char **)user = arg;
    return HK_CLI_GO;
}

int hk_cmd_report(hk_cli *c, int argc, char **argv)
{
    static const struct option longopts[] = {{"outdir", required_argument, NULL, 'o'},
                                             {NULL, 0, NULL, 0}};
    const char *out = NULL;
    hk_cli_verb verb = {usage_report, "o:", longopts, HK_CLI_HELP, report_option, &out,
                        1, HK_CLI_ANY, "expected at least one OUTDIR", NULL, 0};
    int rc = hk_cli_parse(c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        return rc;
    return hk_batch_report((const char *const *)argv + optind, (size_t)(argc - optind), out);
}
