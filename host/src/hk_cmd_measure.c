/* hanimkit measure: metrics.distance of mesh A against mesh B. */
#include <stdio.h>
#include <stdlib.h>

#include "hk_cli.h"

static const char *const usage_measure =
    "usage: hanimkit measure A B [--report FILE.json] [--set measure.OPTION=VALUE]...\n"
    "                        [--plugin-path DIRS]\n"
    "\n"
    "Reads both meshes with the readers for their extensions and runs metrics.distance on them:\n"
    "the two-sided surface distance (Hausdorff, mean, RMS, in mm) from area-weighted samples and\n"
    "all vertices, colour RMS against the nearest point of the other mesh, and a quality summary\n"
    "of A (minimum-angle histogram, non-manifold edges, duplicate faces). Prints one metric a\n"
    "line.\n";


typedef struct measure_args {
    const char *report;
    hk_kv *sets;
    size_t ns;
} measure_args;

static int measure_option(void *user, int opt, const char *arg)
{
    measure_args *a = user;
    switch (opt) {
    case 'r': a->report = arg; return HK_CLI_GO;
    case 's': return hk_cli_add_set(usage_measure, "measure.OPTION", arg, a->sets, &a->ns);
    default: return HK_CLI_PASS;
    }
}

int hk_cmd_measure(hk_cli *c, int argc, char **argv)
{
    static const struct option longopts[] = {{"report", required_argument, NULL, 'r'},
                                             {"set", required_argument, NULL, 's'},
                                             {NULL, 0, NULL, 0}};
    measure_args m = {0};
    m.sets = hk_xcalloc((size_t)argc + 1, sizeof *m.sets);
    hk_cli_verb verb = {usage_measure, "r:s:", longopts, HK_CLI_ALL, measure_option, &m,
                        2, 2, "expected two mesh files, A and B",
                        "expected two mesh files, A and B", 0};
    int rc = hk_cli_parse(c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        goto done;
    rc = 0;
    const char *a = argv[optind], *b = argv[optind + 1];
    hk_registry reg;
    hk_cli_discover(c, &reg);
    const hk_stage_ref *ra = hk_registry_find_reader(&reg, a, 0),
                       *rb = hk_registry_find_reader(&reg, b, 0);
    const hk_stage_ref *dist = hk_registry_find(&reg, "metrics.distance");
    if (!ra || !rb || !dist) {
        if (!ra || !rb)
            hk_diag(HK_LOG_ERROR, "%s: no reader stage handles this file's extension "
                                  "(`hanimkit plugins` lists the readers)",
                    !ra ? a : b);
        else
            hk_diag(HK_LOG_ERROR, "no metrics.distance stage is installed (plugins/metrics)");
        hk_registry_free(&reg);
        rc = HK_EXIT_BAD;
        goto done;
    }
    /* Reading B first makes it the reference (readers set it only when empty); A is the mesh. */
    hk_pl_option pa = {"path", (char *)a, 0, 0}, pb = {"path", (char *)b, 0, 0};
    hk_pl_stage st[3] = {{(char *)rb->stage->id, "read_b", NULL, NULL, &pb, 1, 0, 0},
                         {(char *)ra->stage->id, "read_a", NULL, NULL, &pa, 1, 0, 0},
                         {"metrics.distance", "measure", NULL, NULL, NULL, 0, 0, 0}};
    hk_pipeline pl = {0};
    pl.path = "(measure)";
    pl.dir = ".";
    pl.name = "measure";
    pl.stages = st;
    pl.stage_count = 3;
    hk_plan plan;
    char *err = NULL;
    hk_plan_request req = {NULL, 0, m.sets, m.ns, ".", 1};
    int prc = hk_plan_build(&plan, &pl, &reg, &req, &err);
    if (prc != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        rc = prc;
    } else {
        hk_run_result res;
        if (hk_run_plan(&plan, NULL, &res) != 0) {
            hk_diag(HK_LOG_ERROR, "%s", res.error);
            rc = HK_EXIT_BAD;
        } else {
            const hk_stage_result *sr = &res.stages[2];
            hk_cli_print_metrics(sr);
        }
        if (m.report && hk_cli_write_report(m.report, &plan, &res) != 0)
            rc = HK_EXIT_BAD;
        hk_run_result_free(&res);
    }
    hk_plan_free(&plan);
    hk_registry_free(&reg);
done:
    hk_cli_free_kvs(m.sets, m.ns);
    return rc;
}
