/* hanimkit batch and experiment: many bodies, one worker process each (hk_batch.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hk_batch.h"
#include "hk_cli.h"
#include "hk_experiment.h"

static const char *const usage_batch =
    "usage: hanimkit batch PIPELINE (--manifest FILE | --glob PATTERN) -o OUTDIR [-j N]\n"
    "                      [--timeout SECONDS] [--retries K] [--resume] [--shard I/N]\n"
    "                      [--set STAGE.OPTION=VALUE]... [-q] [--plugin-path DIRS]\n"
    "\n"
    "Runs PIPELINE once per body, each in its own worker process, N at a time. A body that\n"
    "fails, crashes or times out is recorded and the others still finish. Outputs go to\n"
    "OUTDIR/<id>/; OUTDIR/summary.csv and summary.json have one row per body.\n"
    "\n"
    "  --manifest FILE   TSV with a header 'id<TAB>input...' (e.g. id, mesh, landmarks)\n"
    "  --glob PATTERN    mesh files; landmarks pair by stem (a.ply.gz with a.lnd)\n"
    "  -j, --jobs N      workers at a time (default: the number of cores)\n"
    "  --timeout S       kill a body's worker after S seconds (status timeout)\n"
    "  --retries K       run a crashed or timed-out body up to K more times\n"
    "  --resume          skip bodies already complete with the same pipeline, options, inputs\n"
    "  --shard I/N       only bodies whose index mod N is I (Slurm array tasks); the summary\n"
    "                    is then summary.shard-I-of-N.*\n"
    "  --slurm N         write OUTDIR/slurm/batch.sbatch, an N-task job array of --shard runs\n"
    "                    (-j becomes --cpus-per-task), instead of running\n"
    "  --submit          with --slurm: also submit it with sbatch\n";

static const char *const usage_experiment =
    "usage: hanimkit experiment EXPERIMENT.yaml -o OUTDIR [--data DIR] [-j N]\n"
    "                           [--timeout SECONDS] [--retries K] [--resume] [--shard I/N]\n"
    "                           [--set STAGE.OPTION=VALUE]... [-q]\n"
    "\n"
    "Runs the experiment's variants (the cross product of its axes, or its list) over its\n"
    "bodies as one batch, each repeat a seeded random order of every variant x body\n"
    "(OUTDIR/order.tsv). Then writes OUTDIR/results.md, results.csv and results.json (per\n"
    "variant and metric: median, quartiles, range, worst body; per pair of variants: the\n"
    "paired difference over bodies with a bootstrap interval, a Wilcoxon signed-rank\n"
    "p-value and who is better on how many bodies), OUTDIR/plots/*.svg and *.png, and\n"
    "OUTDIR/report.html, all of it on one page.\n"
    "\n"
    "  --data DIR    the folder ${data} stands for in the experiment's bodies (overrides\n"
    "                the file's 'data')\n";


enum {
    OPT_MANIFEST = HK_OPT_VERB,
    OPT_GLOB,
    OPT_TIMEOUT,
    OPT_RETRIES,
    OPT_RESUME,
    OPT_SHARD,
    OPT_SLURM,
    OPT_SUBMIT,
    OPT_DATA
};

typedef struct batch_args {
    const char *usage;
    int experiment, slurm, submit;
    hk_batch_opts o;
    hk_kv *sets;
    size_t ns;
} batch_args;

static int batch_option(void *user, int opt, const char *arg)
{
    batch_args *a = user;
    const char *usage = a->usage;
    long v;
    switch (opt) {
    case OPT_SLURM:
        if (a->experiment || hk_cli_parse_long(arg, 1, 100000, &v))
            return hk_cli_usage_error(usage, "--slurm expects a number of shards, got '%s'", arg);
        a->slurm = (int)v;
        return HK_CLI_GO;
    case OPT_SUBMIT: a->submit = 1; return HK_CLI_GO;
    case OPT_DATA:
        if (!a->experiment)
            return hk_cli_usage_error(usage, "--data goes with hanimkit experiment");
        a->o.data = arg;
        return HK_CLI_GO;
    case OPT_MANIFEST: a->o.manifest = arg; return HK_CLI_GO;
    case OPT_GLOB: a->o.glob = arg; return HK_CLI_GO;
    case 'o': a->o.outdir = arg; return HK_CLI_GO;
    case 'j':
        if (hk_cli_parse_long(arg, 1, 1024, &v))
            return hk_cli_usage_error(usage, "-j expects a number of workers, got '%s'", arg);
        a->o.jobs = (int)v;
        return HK_CLI_GO;
    case OPT_TIMEOUT: {
        char *end;
        a->o.timeout = strtod(arg, &end);
        if (*end || !(a->o.timeout > 0))
            return hk_cli_usage_error(usage, "--timeout expects seconds, got '%s'", arg);
        return HK_CLI_GO;
    }
    case OPT_RETRIES:
        if (hk_cli_parse_long(arg, 0, 100, &v))
            return hk_cli_usage_error(usage, "--retries expects 0..100, got '%s'", arg);
        a->o.retries = (int)v;
        return HK_CLI_GO;
    case OPT_RESUME: a->o.resume = 1; return HK_CLI_GO;
    case OPT_SHARD: {
        long si, sn;
        const char *slash = strchr(arg, '/');
        char *first = slash ? hk_strndup(arg, (size_t)(slash - arg)) : NULL;
        int bad = !slash || hk_cli_parse_long(first, 0, 1000000, &si) ||
                  hk_cli_parse_long(slash + 1, 1, 1000000, &sn) || si >= sn;
        free(first);
        if (bad)
            return hk_cli_usage_error(usage, "--shard expects I/N with 0 <= I < N, got '%s'", arg);
        a->o.shard_i = (int)si;
        a->o.shard_n = (int)sn;
        return HK_CLI_GO;
    }
    case 's': return hk_cli_add_set(usage, "STAGE.OPTION", arg, a->sets, &a->ns);
    case 'q': a->o.quiet = 1; return HK_CLI_PASS; /* and the common handling sets the log level */
    default: return HK_CLI_PASS;
    }
}

int hk_cmd_batch(hk_cli *c, int argc, char **argv, int experiment)
{
    static const struct option longopts[] = {
        {"manifest", required_argument, NULL, OPT_MANIFEST},
        {"glob", required_argument, NULL, OPT_GLOB},
        {"outdir", required_argument, NULL, 'o'},
        {"jobs", required_argument, NULL, 'j'},
        {"timeout", required_argument, NULL, OPT_TIMEOUT},
        {"retries", required_argument, NULL, OPT_RETRIES},
        {"resume", no_argument, NULL, OPT_RESUME},
        {"shard", required_argument, NULL, OPT_SHARD},
        {"slurm", required_argument, NULL, OPT_SLURM},
        {"submit", no_argument, NULL, OPT_SUBMIT},
        {"data", required_argument, NULL, OPT_DATA},
        {"set", required_argument, NULL, 's'},
        {NULL, 0, NULL, 0}};
    batch_args a = {0};
    a.usage = experiment ? usage_experiment : usage_batch;
    a.experiment = experiment;
    hk_batch_opts *o = &a.o;
    long nproc = sysconf(_SC_NPROCESSORS_ONLN);
    o->jobs = nproc > 0 ? (int)nproc : 1;
    o->shard_n = 1;
    a.sets = hk_xcalloc((size_t)argc + 1, sizeof *a.sets);
    const char *usage = a.usage;
    hk_cli_verb verb = {usage, "o:j:s:", longopts, HK_CLI_ALL, batch_option, &a,
                        1, 1, "missing the file argument", "expected one file argument", 0};
    int rc = hk_cli_parse(c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        goto done;
    rc = 0;
    if (!experiment && !o->manifest == !o->glob) {
        rc = hk_cli_usage_error(usage, "give exactly one of --manifest and --glob");
        goto done;
    }
    if (experiment && (o->manifest || o->glob)) {
        rc = hk_cli_usage_error(usage, "the experiment file names its bodies; no "
                                       "--manifest or --glob");
        goto done;
    }
    if (!o->outdir) {
        rc = hk_cli_usage_error(usage, "-o OUTDIR is required");
        goto done;
    }
    static char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) {
        hk_diag(HK_LOG_ERROR, "cannot find the hanimkit binary for the workers");
        rc = HK_EXIT_BAD;
        goto done;
    }
    self[n] = 0;
    o->pipeline = argv[optind];
    o->sets = a.sets;
    o->set_count = a.ns;
    o->plugin_paths = c->plugin_paths;
    o->plugin_path_count = c->plugin_path_count;
    o->self_exe = self;
    o->tty = isatty(2);
    if (a.submit && !a.slurm) {
        rc = hk_cli_usage_error(usage, "--submit goes with --slurm N");
        goto done;
    }
    if (a.slurm)
        rc = hk_batch_write_slurm(o, a.slurm, a.submit);
    else
        rc = experiment ? hk_experiment_run(o, argv[optind]) : hk_batch_run(o);
done:
    hk_cli_free_kvs(a.sets, a.ns);
    return rc;
}
