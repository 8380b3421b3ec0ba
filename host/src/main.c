/* hanimkit: the command line. Each verb lives in its own hk_cmd_NAME.c (hk_cli.h). */
#include <stdio.h>
#include <string.h>

#include "hk_cli.h"

static const char *const usage_main =
    "usage: hanimkit [--plugin-path DIRS] [-q|-v] COMMAND [ARGS]\n"
    "\n"
    "Turns body scans into animated H-Anim humanoids by running YAML pipelines of plugin "
    "stages.\n"
    "\n"
    "commands:\n"
    "  run PIPELINE       run a pipeline\n"
    "  validate PIPELINE  check a pipeline without running it\n"
    "  plugins            list the stages of every plugin found\n"
    "  info FILE          counts and bounds of a mesh, landmark, motion, X3D or glb humanoid file\n"
    "  batch PIPELINE     run a pipeline over many bodies, one worker process each\n"
    "  report OUTDIR...   merge batch summaries (e.g. of Slurm shards)\n"
    "  experiment FILE    run pipeline variants over bodies and tabulate their metrics\n"
    "  measure A B        surface distance (Hausdorff, mean, RMS in mm), colour RMS and mesh\n"
    "                     quality of mesh A against mesh B\n"
    "  view OUTDIR        one self-contained HTML page (three.js) of a run's body: landmarks,\n"
    "                     weights, motion and the segmentation-plane editor\n"
    "  library RUNDIR     a static web site of a batch: every body, its preview and its\n"
    "                     measurements\n"
    "\n"
    "options:\n"
    "  --plugin-path DIRS  extra plugin folders or .so files, colon-separated (repeatable);\n"
    "                      HANIMKIT_PLUGIN_PATH adds more, then the build tree and install dir\n"
    "  -q, --quiet         only warnings and errors\n"
    "  -v, --verbose       also debug messages and progress\n"
    "  --version           print the version and exit\n"
    "  -h, --help          this help; 'hanimkit COMMAND --help' for a command\n";


#ifdef HANIMKIT_SANITIZER_BUILD
/* Sanitizer builds only. Before GCC 14 and LLVM 17, the runtime's __tls_get_addr hook takes a
 * dynamic-TLS block that malloc placed at page offset 16 for one with glibc 2.19's long-gone
 * header, and reads the ASan chunk header in front of it as the block's address and size;
 * LeakSanitizer scans that garbage range at exit and dies ("Tracer caught signal 11 ...
 * LeakSanitizer has encountered a fatal error", google/sanitizers#1322). render.preview's Mesa
 * and LLVM give the main thread such a block, so whether a run died depended on where that one
 * 17-32 byte allocation landed: 1 in 256 places, moved by anything (a longer path) allocated
 * before it; llvmpipe's threads have already exited by then and play no part. Without the hook
 * LeakSanitizer still sees what dynamic TLS points to (the blocks are heap chunks reachable
 * from the thread's static TLS). ASAN_OPTIONS still applies on top of this. */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
    return "intercept_tls_get_addr=0";
}
#endif

enum { OPT_VERSION = HK_OPT_VERB };

static int main_option(void *user, int opt, const char *arg)
{
    (void)user;
    (void)arg;
    if (opt != OPT_VERSION)
        return HK_CLI_PASS;
    printf("hanimkit %s (plugin ABI %d.%d)\n", HANIMKIT_VERSION, HK_ABI_MAJOR, HK_ABI_MINOR);
    return 0;
}

int main(int argc, char **argv)
{
    static const struct option longopts[] = {{"version", no_argument, NULL, OPT_VERSION},
                                             {NULL, 0, NULL, 0}};
    hk_cli c = {{0}, 0, argv[0]};
    hk_cli_verb verb = {usage_main, "+", longopts, HK_CLI_ALL, main_option, NULL,
                        1, HK_CLI_ANY, "missing a COMMAND", NULL, 0};
    int rc = hk_cli_parse(&c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        return rc;
    const char *cmd = argv[optind];
    int sub_argc = argc - optind;
    char **sub_argv = argv + optind;
    if (!strcmp(cmd, "run"))
        return hk_cmd_run(&c, sub_argc, sub_argv, 0);
    if (!strcmp(cmd, "validate"))
        return hk_cmd_run(&c, sub_argc, sub_argv, 1);
    if (!strcmp(cmd, "plugins"))
        return hk_cmd_plugins(&c, sub_argc, sub_argv);
    if (!strcmp(cmd, "info"))
        return hk_cmd_info(&c, sub_argc, sub_argv);
    if (!strcmp(cmd, "batch"))
        return hk_cmd_batch(&c, sub_argc, sub_argv, 0);
    if (!strcmp(cmd, "experiment"))
        return hk_cmd_batch(&c, sub_argc, sub_argv, 1);
    if (!strcmp(cmd, "measure"))
        return hk_cmd_measure(&c, sub_argc, sub_argv);
    if (!strcmp(cmd, "report"))
        return hk_cmd_report(&c, sub_argc, sub_argv);
    if (!strcmp(cmd, "view"))
        return hk_cmd_view(&c, sub_argc, sub_argv);
    if (!strcmp(cmd, "library"))
        return hk_cmd_library(&c, sub_argc, sub_argv);
    static const char *const cmds[] = {"run",    "validate",   "plugins", "info",
                                       "batch",  "report",     "experiment", "measure",
                                       "view",   "library"};
    const char *s = hk_suggest(cmd, cmds, sizeof cmds / sizeof cmds[0]);
    if (s)
        return hk_cli_usage_error(usage_main, "unknown command '%s' (did you mean '%s'?)", cmd, s);
    return hk_cli_usage_error(usage_main, "unknown command '%s'", cmd);
}

#if defined(__SANITIZE_ADDRESS__)
/* LeakSanitizer reads these at start-up. OSMesa (render.preview) keeps one allocation, made on
 * its first context, for the life of the process; it is the library's, not a plugin's. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void) { return "leak:libOSMesa.so\n"; }
const char *__lsan_default_options(void);
const char *__lsan_default_options(void) { return "print_suppressions=0"; }
#endif
