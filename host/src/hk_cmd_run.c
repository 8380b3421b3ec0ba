/* hanimkit run and validate: one pipeline, in this process. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hk_cli.h"
#include "hk_role.h"

static const char *const usage_run =
    "usage: hanimkit run PIPELINE [-i NAME=PATH]... [-o OUTDIR] [--set STAGE.OPTION=VALUE]...\n"
    "                    [--stage ROLE=STAGE_ID]... [--report FILE.json] [--timeout SECONDS]\n"
    "                    [-q|-v] [--plugin-path DIRS]\n"
    "\n"
    "Runs PIPELINE. Outputs go to OUTDIR (default ./out) and appear only when the whole\n"
    "pipeline succeeded; a failed run leaves earlier outputs untouched.\n"
    "\n"
    "  -i, --input NAME=PATH      set a pipeline input (overrides the pipeline's default)\n"
    "  -o, --outdir OUTDIR        output folder (default ./out)\n"
    "  -s, --set STAGE.OPTION=V   override a stage option; STAGE is the label or the id\n"
    "      --stage ROLE=STAGE_ID  run STAGE_ID in the slot of the stage with that role (its\n"
    "                             label, else its kind, e.g. weights=weights.heat); options\n"
    "                             the new stage does not declare are dropped, and its\n"
    "                             metrics are named ROLE.metric\n"
    "  -r, --report FILE.json     write the run report (times, memory, metrics)\n"
    "      --timeout SECONDS      cancel the run after SECONDS; a stage that does not stop\n"
    "                             within 3 s more is ended (exit 1, no outputs, no temporaries)\n";

static const char *const usage_validate =
    "usage: hanimkit validate PIPELINE [-i NAME=PATH]... [--set STAGE.OPTION=VALUE]...\n"
    "                         [--stage ROLE=STAGE_ID]... [--plugin-path DIRS]\n"
    "\n"
    "Checks PIPELINE against the plugins' option specs without running anything.\n";


static void on_signal(int sig)
{
    (void)sig;
    hk_request_cancel();
}

static void write_str(const char *t)
{
    size_t n = strlen(t);
    while (n) {
        ssize_t w = write(2, t, n);
        if (w <= 0)
            return;
        t += w;
        n -= (size_t)w;
    }
}

/* A plugin that crashes takes the host with it; say which stage it was (write(2) only: the
 * heap may be what broke), then die of the same signal so the exit status tells it too. */
static void on_crash(int sig)
{
    const char *what = sig == SIGSEGV   ? "SIGSEGV (segmentation fault)"
                       : sig == SIGBUS  ? "SIGBUS (bus error)"
                       : sig == SIGFPE  ? "SIGFPE (arithmetic error)"
                       : sig == SIGILL  ? "SIGILL (illegal instruction)"
                                        : "SIGABRT (abort)";
    const char *stage = hk_running_stage();
    if (*stage) {
        write_str("hanimkit: error: stage '");
        write_str(stage);
        write_str("' crashed with ");
    } else {
        write_str("hanimkit: error: crashed outside any stage with ");
    }
    write_str(what);
    write_str("\n");
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install_crash_handlers(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_crash;
    sa.sa_flags = SA_RESETHAND | SA_NODEFER;
    sigemptyset(&sa.sa_mask);
    const int sigs[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaction(sigs[i], &sa, NULL);
}

static void install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    /* Repeated signals only repeat the request (`timeout` and shells may send two); the run
     * stops at the next progress check and removes its temporaries. SIGKILL still works. */
    sa.sa_flags = 0;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

enum { OPT_TIMEOUT = HK_OPT_VERB, OPT_STAGE };

typedef struct run_args {
    const char *usage;
    int validate_only;
    double timeout;
    hk_kv *inputs, *sets, *swaps;
    size_t ni, ns, nswap;
    const char *outdir, *report;
} run_args;

static int run_option(void *user, int opt, const char *arg)
{
    run_args *a = user;
    switch (opt) {
    case 'i':
        if (hk_cli_split_kv(arg, &a->inputs[a->ni]) != 0)
            return hk_cli_usage_error(a->usage, "-i expects NAME=PATH, got '%s'", arg);
        a->ni++;
        return HK_CLI_GO;
    case 's': return hk_cli_add_set(a->usage, "STAGE.OPTION", arg, a->sets, &a->ns);
    case OPT_STAGE:
        if (hk_cli_split_kv(arg, &a->swaps[a->nswap]) != 0)
            return hk_cli_usage_error(a->usage, "--stage expects ROLE=STAGE_ID, got '%s'", arg);
        if (!*a->swaps[a->nswap++].value) /* counted, so that its copies are freed */
            return hk_cli_usage_error(a->usage, "--stage expects ROLE=STAGE_ID, got '%s'", arg);
        return HK_CLI_GO;
    case 'o': a->outdir = arg; return HK_CLI_GO;
    case 'r': a->report = arg; return HK_CLI_GO;
    case OPT_TIMEOUT: {
        char *end;
        a->timeout = strtod(arg, &end);
        if (a->validate_only || end == arg || *end || !(a->timeout > 0) || a->timeout > 1e9)
            return hk_cli_usage_error(a->usage, a->validate_only
                                                    ? "validate takes no --timeout"
                                                    : "--timeout expects seconds > 0, got '%s'",
                                      arg);
        return HK_CLI_GO;
    }
    default: return HK_CLI_PASS;
    }
}

/* run and validate share their argument handling. */
int hk_cmd_run(hk_cli *c, int argc, char **argv, int validate_only)
{
    static const struct option longopts[] = {
        {"input", required_argument, NULL, 'i'},   {"outdir", required_argument, NULL, 'o'},
        {"set", required_argument, NULL, 's'},     {"report", required_argument, NULL, 'r'},
        {"timeout", required_argument, NULL, OPT_TIMEOUT},
        {"stage", required_argument, NULL, OPT_STAGE},
        {NULL, 0, NULL, 0}};
    run_args a = {0};
    a.usage = validate_only ? usage_validate : usage_run;
    a.validate_only = validate_only;
    a.inputs = hk_xcalloc((size_t)argc + 1, sizeof *a.inputs);
    a.sets = hk_xcalloc((size_t)argc + 1, sizeof *a.sets);
    a.swaps = hk_xcalloc((size_t)argc + 1, sizeof *a.swaps);
    a.outdir = "out";
    const char *usage = a.usage;
    hk_cli_verb verb = {usage, "i:o:s:r:", longopts, HK_CLI_ALL, run_option, &a,
                        1, 1, "missing the PIPELINE file",
                        "expected one PIPELINE file, got also", 1};
    int rc = hk_cli_parse(c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        goto done;
    rc = 0;
    const char *path = argv[optind];
    hk_pipeline pl;
    char *err = NULL;
    if (hk_pipeline_load(path, &pl, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        hk_pipeline_free(&pl);
        rc = HK_EXIT_BAD;
        goto done;
    }
    hk_registry reg;
    hk_cli_discover(c, &reg);
    hk_plan plan;
    memset(&plan, 0, sizeof plan);
    rc = 0;
    for (size_t k = 0; k < a.nswap && !rc; k++) {
        char *dropped = NULL;
        if (hk_pipeline_swap_stage(&pl, &reg, a.swaps[k].key, a.swaps[k].value, &dropped,
                                   &err) != 0) {
            hk_diag(HK_LOG_ERROR, "--stage %s=%s: %s", a.swaps[k].key, a.swaps[k].value, err);
            free(err);
            rc = HK_EXIT_BAD;
        } else if (*dropped) {
            hk_diag(HK_LOG_INFO, "--stage %s=%s: dropped the options %s that %s does not declare",
                    a.swaps[k].key, a.swaps[k].value, dropped, a.swaps[k].value);
        }
        free(dropped);
    }
    hk_plan_request req = {a.inputs, a.ni, a.sets, a.ns, a.outdir, 1};
    if (rc) {
        /* reported above */
    } else if ((rc = hk_plan_build(&plan, &pl, &reg, &req, &err)) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
    } else if (validate_only) {
        size_t active = 0;
        for (size_t i = 0; i < plan.stage_count; i++)
            active += plan.stages[i].active != 0;
        printf("%s: ok (%zu stages, %zu would run)\n", path, plan.stage_count, active);
    } else {
        install_signals();
        install_crash_handlers();
        hk_run_result res;
        hk_run_options ro = {0};
        ro.timeout_s = a.timeout;
        hk_run_plan(&plan, &ro, &res);
        if (!res.ok) {
            hk_diag(HK_LOG_ERROR, "%s", res.error ? res.error : "the pipeline failed");
            rc = HK_EXIT_BAD;
        } else {
            for (size_t i = 0; i < res.output_count; i++)
                hk_diag(HK_LOG_INFO, "wrote %s", res.outputs[i]);
            hk_diag(HK_LOG_INFO, "done in %.2f s", res.wall_s);
        }
        if (a.report && hk_cli_write_report(a.report, &plan, &res) != 0)
            rc = HK_EXIT_BAD;
        hk_run_result_free(&res);
    }
    hk_plan_free(&plan);
    hk_registry_free(&reg);
    hk_pipeline_free(&pl);
done:
    hk_cli_free_kvs(a.inputs, a.ni);
    hk_cli_free_kvs(a.sets, a.ns);
    hk_cli_free_kvs(a.swaps, a.nswap);
    return rc;
}
