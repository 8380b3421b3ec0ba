/* hanimkit: the command line. */
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <unistd.h>

#include "hk_batch.h"
#include "hk_experiment.h"
#include "hk_core.h"

enum { EXIT_BAD = 1, EXIT_USAGE = 2 };

typedef struct cli {
    const char *plugin_paths[64];
    size_t plugin_path_count;
    const char *argv0;
} cli;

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
    "  info FILE          counts and bounds of a mesh, landmark, motion or X3D humanoid file\n"
    "  batch PIPELINE     run a pipeline over many bodies, one worker process each\n"
    "  report OUTDIR...   merge batch summaries (e.g. of Slurm shards)\n"
    "  experiment FILE    run pipeline variants over bodies and tabulate their metrics\n"
    "  measure A B        surface distance (Hausdorff, mean, RMS in mm), colour RMS and mesh\n"
    "                     quality of mesh A against mesh B\n"
    "\n"
    "options:\n"
    "  --plugin-path DIRS  extra plugin folders or .so files, colon-separated (repeatable);\n"
    "                      HANIMKIT_PLUGIN_PATH adds more, then the build tree and install dir\n"
    "  -q, --quiet         only warnings and errors\n"
    "  -v, --verbose       also debug messages and progress\n"
    "  --version           print the version and exit\n"
    "  -h, --help          this help; 'hanimkit COMMAND --help' for a command\n";

static const char *const usage_run =
    "usage: hanimkit run PIPELINE [-i NAME=PATH]... [-o OUTDIR] [--set STAGE.OPTION=VALUE]...\n"
    "                    [--report FILE.json] [--timeout SECONDS] [-q|-v] [--plugin-path DIRS]\n"
    "\n"
    "Runs PIPELINE. Outputs go to OUTDIR (default ./out) and appear only when the whole\n"
    "pipeline succeeded; a failed run leaves earlier outputs untouched.\n"
    "\n"
    "  -i, --input NAME=PATH      set a pipeline input (overrides the pipeline's default)\n"
    "  -o, --outdir OUTDIR        output folder (default ./out)\n"
    "  -s, --set STAGE.OPTION=V   override a stage option; STAGE is the label or the id\n"
    "  -r, --report FILE.json     write the run report (times, memory, metrics)\n"
    "      --timeout SECONDS      cancel the run after SECONDS; a stage that does not stop\n"
    "                             within 3 s more is ended (exit 1, no outputs, no temporaries)\n";

static const char *const usage_validate =
    "usage: hanimkit validate PIPELINE [-i NAME=PATH]... [--set STAGE.OPTION=VALUE]...\n"
    "                         [--plugin-path DIRS]\n"
    "\n"
    "Checks PIPELINE against the plugins' option specs without running anything.\n";

static const char *const usage_plugins =
    "usage: hanimkit plugins [--json] [--plugin-path DIRS]\n"
    "\n"
    "Lists every stage: id, kind, version, description and options with their defaults.\n"
    "Exits 1 when a plugin was found but refused.\n";

static const char *const usage_info =
    "usage: hanimkit info FILE [--plugin-path DIRS]\n"
    "\n"
    "Reads FILE with the reader stage for its extension and prints counts and bounds.\n";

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
    "usage: hanimkit experiment EXPERIMENT.yaml -o OUTDIR [-j N] [--timeout SECONDS]\n"
    "                           [--retries K] [--resume] [--shard I/N] [-q]\n"
    "\n"
    "Runs the cross product of the experiment's variant axes over its bodies as one batch,\n"
    "then writes OUTDIR/results.csv and results.md (mean, median and worst of every chosen\n"
    "metric per variant, with the worst body named) and OUTDIR/plots/<metric>.svg.\n";

static const char *const usage_measure =
    "usage: hanimkit measure A B [--report FILE.json] [--set measure.OPTION=VALUE]...\n"
    "                        [--plugin-path DIRS]\n"
    "\n"
    "Reads both meshes with the readers for their extensions and runs metrics.distance on them:\n"
    "the two-sided surface distance (Hausdorff, mean, RMS, in mm) from area-weighted samples and\n"
    "all vertices, colour RMS against the nearest point of the other mesh, and a quality summary\n"
    "of A (minimum-angle histogram, non-manifold edges, duplicate faces). Prints one metric a\n"
    "line.\n";

static const char *const usage_report =
    "usage: hanimkit report OUTDIR... [-o MERGED_DIR]\n"
    "\n"
    "Merges the batch summaries found in the folders (one per shard, or several runs), prints\n"
    "the bodies that never completed and the shards without a completion record, and writes\n"
    "MERGED_DIR/summary.csv and summary.json. Exits 1 when anything never completed.\n";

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

static int usage_error(const char *usage, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static int usage_error(const char *usage, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    hk_vdiag(HK_LOG_ERROR, NULL, fmt, ap);
    va_end(ap);
    fputs(usage, stderr);
    return EXIT_USAGE;
}

static int add_plugin_path(cli *c, const char *p)
{
    if (c->plugin_path_count >= 64)
        return -1;
    c->plugin_paths[c->plugin_path_count++] = p;
    return 0;
}

static void discover(cli *c, hk_registry *reg)
{
    hk_registry_init(reg);
    hk_registry_discover(reg, c->plugin_paths, c->plugin_path_count, c->argv0);
}

static int split_kv(const char *arg, hk_kv *kv)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg)
        return -1;
    kv->key = hk_strndup(arg, (size_t)(eq - arg));
    kv->value = hk_strdup(eq + 1);
    return 0;
}

static void free_kvs(hk_kv *kv, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        free(kv[i].key);
        free(kv[i].value);
    }
    free(kv);
}

enum {
    OPT_PLUGIN_PATH = 1000,
    OPT_JSON,
    OPT_VERSION,
    OPT_MANIFEST,
    OPT_GLOB,
    OPT_TIMEOUT,
    OPT_RETRIES,
    OPT_RESUME,
    OPT_SHARD,
    OPT_SLURM,
    OPT_SUBMIT
};

static int write_report(const char *path, const hk_plan *plan, const hk_run_result *res)
{
    char *json = hk_run_report_json(plan, res);
    int rc = hk_write_file_atomic(path, json, strlen(json));
    if (rc != 0)
        hk_diag(HK_LOG_ERROR, "cannot write the report '%s'", path);
    free(json);
    return rc;
}

/* One metric a line on stdout: "name: value unit". */
static void print_metrics(const hk_stage_result *sr)
{
    for (size_t k = 0; k < sr->metric_count; k++)
        printf("%s: %.10g%s%s\n", sr->metrics[k].name, sr->metrics[k].value,
               *sr->metrics[k].unit ? " " : "", sr->metrics[k].unit);
}

/* run and validate share their argument handling. */
static int cmd_run_or_validate(cli *c, int argc, char **argv, int validate_only)
{
    static const struct option longopts[] = {
        {"input", required_argument, NULL, 'i'},   {"outdir", required_argument, NULL, 'o'},
        {"set", required_argument, NULL, 's'},     {"report", required_argument, NULL, 'r'},
        {"quiet", no_argument, NULL, 'q'},         {"verbose", no_argument, NULL, 'v'},
        {"help", no_argument, NULL, 'h'},          {"plugin-path", required_argument, NULL, OPT_PLUGIN_PATH},
        {"timeout", required_argument, NULL, OPT_TIMEOUT},
        {NULL, 0, NULL, 0}};
    const char *usage = validate_only ? usage_validate : usage_run;
    double timeout = 0;
    hk_kv *inputs = hk_xcalloc((size_t)argc + 1, sizeof *inputs);
    hk_kv *sets = hk_xcalloc((size_t)argc + 1, sizeof *sets);
    size_t ni = 0, ns = 0;
    const char *outdir = "out", *report = NULL;
    int rc = 0, opt;
    optind = 0; /* 0 makes glibc reset its state, including the main parse's "+" mode */
    while ((opt = getopt_long(argc, argv, "i:o:s:r:qvh", longopts, NULL)) != -1) {
        switch (opt) {
        case 'i':
            if (split_kv(optarg, &inputs[ni]) != 0) {
                rc = usage_error(usage, "-i expects NAME=PATH, got '%s'", optarg);
                goto done;
            }
            ni++;
            break;
        case 's':
            if (split_kv(optarg, &sets[ns]) != 0 || !strchr(sets[ns].key, '.')) {
                if (sets[ns].key)
                    ns++;
                rc = usage_error(usage, "--set expects STAGE.OPTION=VALUE, got '%s'", optarg);
                goto done;
            }
            ns++;
            break;
        case 'o': outdir = optarg; break;
        case 'r': report = optarg; break;
        case OPT_TIMEOUT: {
            char *end;
            timeout = strtod(optarg, &end);
            if (validate_only || end == optarg || *end || !(timeout > 0) || timeout > 1e9) {
                rc = usage_error(usage, validate_only ? "validate takes no --timeout"
                                                      : "--timeout expects seconds > 0, got '%s'",
                                 optarg);
                goto done;
            }
            break;
        }
        case 'q': hk_log_verbosity = HK_LOG_WARN; break;
        case 'v': hk_log_verbosity = HK_LOG_DEBUG; break;
        case 'h': fputs(usage, stdout); goto done;
        case OPT_PLUGIN_PATH:
            if (add_plugin_path(c, optarg)) {
                rc = usage_error(usage, "too many --plugin-path options");
                goto done;
            }
            break;
        default: rc = usage_error(usage, "unknown option"); goto done;
        }
    }
    if (optind != argc - 1) {
        if (optind >= argc)
            rc = usage_error(usage, "missing the PIPELINE file");
        else
            rc = usage_error(usage, "expected one PIPELINE file, got also '%s'", argv[optind + 1]);
        goto done;
    }
    const char *path = argv[optind];
    hk_pipeline pl;
    char *err = NULL;
    if (hk_pipeline_load(path, &pl, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        hk_pipeline_free(&pl);
        rc = EXIT_BAD;
        goto done;
    }
    hk_registry reg;
    discover(c, &reg);
    hk_plan plan;
    hk_plan_request req = {inputs, ni, sets, ns, outdir, 1};
    rc = hk_plan_build(&plan, &pl, &reg, &req, &err);
    if (rc != 0) {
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
        ro.timeout_s = timeout;
        hk_run_plan(&plan, &ro, &res);
        if (!res.ok) {
            hk_diag(HK_LOG_ERROR, "%s", res.error ? res.error : "the pipeline failed");
            rc = EXIT_BAD;
        } else {
            for (size_t i = 0; i < res.output_count; i++)
                hk_diag(HK_LOG_INFO, "wrote %s", res.outputs[i]);
            hk_diag(HK_LOG_INFO, "done in %.2f s", res.wall_s);
        }
        if (report && write_report(report, &plan, &res) != 0)
            rc = EXIT_BAD;
        hk_run_result_free(&res);
    }
    hk_plan_free(&plan);
    hk_registry_free(&reg);
    hk_pipeline_free(&pl);
done:
    free_kvs(inputs, ni);
    free_kvs(sets, ns);
    return rc;
}

static void print_options_text(const hk_stage *s)
{
    for (uint32_t k = 0; k < s->option_count; k++) {
        const hk_option_spec *o = &s->options[k];
        printf("    %-22s %-7s", o->name, hk_option_type_name(o->type));
        if (o->default_value)
            printf(" default %s", *o->default_value ? o->default_value : "\"\"");
        else
            printf(" required");
        if ((o->type == HK_OPT_INT || o->type == HK_OPT_DOUBLE) && o->min <= o->max)
            printf(", %g..%g", o->min, o->max);
        if (o->type == HK_OPT_ENUM)
            printf(", one of %s", o->choices);
        printf("\n      %s\n", o->help ? o->help : "");
    }
}

static int cmd_plugins(cli *c, int argc, char **argv)
{
    static const struct option longopts[] = {{"json", no_argument, NULL, OPT_JSON},
                                             {"help", no_argument, NULL, 'h'},
                                             {"plugin-path", required_argument, NULL, OPT_PLUGIN_PATH},
                                             {"quiet", no_argument, NULL, 'q'},
                                             {"verbose", no_argument, NULL, 'v'},
                                             {NULL, 0, NULL, 0}};
    int json = 0, opt;
    optind = 0; /* 0 makes glibc reset its state, including the main parse's "+" mode */
    while ((opt = getopt_long(argc, argv, "hqv", longopts, NULL)) != -1) {
        switch (opt) {
        case OPT_JSON: json = 1; break;
        case 'h': fputs(usage_plugins, stdout); return 0;
        case 'q': hk_log_verbosity = HK_LOG_WARN; break;
        case 'v': hk_log_verbosity = HK_LOG_DEBUG; break;
        case OPT_PLUGIN_PATH:
            if (add_plugin_path(c, optarg))
                return usage_error(usage_plugins, "too many --plugin-path options");
            break;
        default: return usage_error(usage_plugins, "unknown option");
        }
    }
    if (optind != argc)
        return usage_error(usage_plugins, "unexpected argument '%s'", argv[optind]);
    hk_registry reg;
    discover(c, &reg);
    if (json) {
        hk_json j = {0};
        j.pretty = 1;
        hk_json_begin_object(&j);
        hk_json_key(&j, "hanimkit");
        hk_json_string(&j, HANIMKIT_VERSION);
        hk_json_key(&j, "abi");
        char abi[32];
        snprintf(abi, sizeof abi, "%d.%d", HK_ABI_MAJOR, HK_ABI_MINOR);
        hk_json_string(&j, abi);
        hk_json_key(&j, "plugins");
        hk_json_begin_array(&j);
        for (size_t i = 0; i < reg.lib_count; i++) {
            hk_json_begin_object(&j);
            hk_json_key(&j, "name");
            hk_json_string(&j, reg.libs[i]->entry->name);
            hk_json_key(&j, "version");
            hk_json_string(&j, reg.libs[i]->entry->version);
            hk_json_key(&j, "file");
            hk_json_string(&j, reg.libs[i]->path);
            hk_json_end_object(&j);
        }
        hk_json_end_array(&j);
        hk_json_key(&j, "stages");
        hk_json_begin_array(&j);
        for (size_t i = 0; i < reg.stage_count; i++) {
            const hk_stage *s = reg.stages[i].stage;
            char b1[128];
            hk_json_begin_object(&j);
            hk_json_key(&j, "id");
            hk_json_string(&j, s->id);
            hk_json_key(&j, "kind");
            hk_json_string(&j, s->kind);
            hk_json_key(&j, "version");
            hk_json_string(&j, s->version);
            hk_json_key(&j, "description");
            hk_json_string(&j, s->description);
            hk_json_key(&j, "plugin");
            hk_json_string(&j, reg.stages[i].lib->entry->name);
            hk_json_key(&j, "requires");
            hk_json_string(&j, hk_slot_names(s->requires, b1, sizeof b1));
            hk_json_key(&j, "provides");
            hk_json_string(&j, hk_slot_names(s->provides, b1, sizeof b1));
            hk_json_key(&j, "extensions");
            hk_json_string(&j, s->extensions);
            hk_json_key(&j, "options");
            hk_json_begin_array(&j);
            for (uint32_t k = 0; k < s->option_count; k++) {
                const hk_option_spec *o = &s->options[k];
                hk_json_begin_object(&j);
                hk_json_key(&j, "name");
                hk_json_string(&j, o->name);
                hk_json_key(&j, "type");
                hk_json_string(&j, hk_option_type_name(o->type));
                hk_json_key(&j, "default");
                hk_json_string(&j, o->default_value);
                hk_json_key(&j, "required");
                hk_json_bool(&j, o->default_value == NULL);
                if ((o->type == HK_OPT_INT || o->type == HK_OPT_DOUBLE) && o->min <= o->max) {
                    hk_json_key(&j, "min");
                    hk_json_number(&j, o->min);
                    hk_json_key(&j, "max");
                    hk_json_number(&j, o->max);
                }
                if (o->type == HK_OPT_ENUM) {
                    hk_json_key(&j, "choices");
                    hk_json_begin_array(&j);
                    const char *p = o->choices;
                    while (*p) {
                        const char *bar = strchr(p, '|');
                        size_t len = bar ? (size_t)(bar - p) : strlen(p);
                        char *one = hk_strndup(p, len);
                        hk_json_string(&j, one);
                        free(one);
                        p = bar ? bar + 1 : p + len;
                    }
                    hk_json_end_array(&j);
                }
                hk_json_key(&j, "help");
                hk_json_string(&j, o->help);
                hk_json_end_object(&j);
            }
            hk_json_end_array(&j);
            hk_json_end_object(&j);
        }
        hk_json_end_array(&j);
        hk_json_end_object(&j);
        fputs(j.out.s, stdout);
        fputc('\n', stdout);
        hk_sb_free(&j.out);
    } else {
        for (size_t i = 0; i < reg.stage_count; i++) {
            const hk_stage *s = reg.stages[i].stage;
            printf("%-24s %-9s %-8s %s\n", s->id, s->kind, s->version, s->description);
            print_options_text(s);
        }
        if (reg.stage_count == 0)
            hk_diag(HK_LOG_WARN, "no plugins found; use --plugin-path or HANIMKIT_PLUGIN_PATH");
    }
    int rc = reg.refused ? EXIT_BAD : 0;
    hk_registry_free(&reg);
    return rc;
}

/* ---- info ---------------------------------------------------------------------------------- */

static void print_bounds(const double *pts, size_t stride, size_t n, const uint32_t *flags,
                         uint32_t need)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    size_t used = 0;
    for (size_t i = 0; i < n; i++) {
        if (flags && !(flags[i * (stride / sizeof(uint32_t))] & need))
            continue;
        const double *p = (const double *)((const char *)pts + i * stride);
        for (int k = 0; k < 3; k++) {
            lo[k] = p[k] < lo[k] ? p[k] : lo[k];
            hi[k] = p[k] > hi[k] ? p[k] : hi[k];
        }
        used++;
    }
    if (!used)
        return;
    printf("  bounds: min (%.6g %.6g %.6g) max (%.6g %.6g %.6g) size (%.6g %.6g %.6g)\n", lo[0],
           lo[1], lo[2], hi[0], hi[1], hi[2], hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

static void info_inspect(const hk_body *b, const hk_kv *meta, size_t nmeta, void *user)
{
    (void)user;
    if (b->mesh) {
        const hk_mesh *m = b->mesh;
        printf("mesh: %u vertices, %u triangles%s%s\n", m->vertex_count, m->triangle_count,
               m->colors ? ", colours" : "", m->normals ? ", normals" : "");
        print_bounds(m->positions, 3 * sizeof(double), m->vertex_count, NULL, 0);
    }
    if (b->landmarks) {
        const hk_landmarks *l = b->landmarks;
        uint32_t present = 0, unmatched = 0, dup = 0;
        for (uint32_t i = 0; i < l->count; i++) {
            present += (l->items[i].flags & HK_LANDMARK_PRESENT) != 0;
            unmatched += (l->items[i].flags & HK_LANDMARK_UNMATCHED) != 0;
            dup += (l->items[i].flags & HK_LANDMARK_DUPLICATE) != 0;
        }
        printf("landmarks: %u (%u present, %u absent, %u unmatched, %u duplicate)\n", l->count,
               present, l->count - present, unmatched, dup);
        /* Bounds over present landmarks only: points sit inside hk_landmark records. */
        double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (uint32_t i = 0; i < l->count; i++) {
            if (!(l->items[i].flags & HK_LANDMARK_PRESENT))
                continue;
            for (int k = 0; k < 3; k++) {
                double v = l->items[i].point[k];
                lo[k] = v < lo[k] ? v : lo[k];
                hi[k] = v > hi[k] ? v : hi[k];
            }
        }
        if (present)
            printf("  bounds: min (%.6g %.6g %.6g) max (%.6g %.6g %.6g)\n", lo[0], lo[1], lo[2],
                   hi[0], hi[1], hi[2]);
    }
    if (b->skeleton)
        printf("skeleton: %u joints, loa %u\n", b->skeleton->joint_count, b->skeleton->loa);
    if (b->weights) {
        const hk_weights *w = b->weights;
        uint32_t *per = calloc(w->vertex_count ? w->vertex_count : 1, sizeof *per), most = 0;
        for (uint32_t k = 0; per && k < w->entry_count; k++)
            if (++per[w->vertex_index[k]] > most)
                most = per[w->vertex_index[k]];
        free(per);
        printf("weights: %u joints, %u entries (%.2f per vertex, at most %u)\n", w->joint_count,
               w->entry_count, w->vertex_count ? (double)w->entry_count / w->vertex_count : 0.0,
               most);
    }
    if (b->motion) {
        const hk_motion *m = b->motion;
        printf("motion: %u joints, %u channels, %u frames, frame time %.6g s (%.6g Hz), %.3f s\n",
               m->joint_count, m->channel_count, m->frame_count, m->frame_time,
               1.0 / m->frame_time, m->frame_time * m->frame_count);
    }
    for (size_t i = 0; i < nmeta; i++)
        printf("meta: %s = %s\n", meta[i].key, meta[i].value);
}

static int cmd_info(cli *c, int argc, char **argv)
{
    static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                             {"plugin-path", required_argument, NULL, OPT_PLUGIN_PATH},
                                             {"quiet", no_argument, NULL, 'q'},
                                             {"verbose", no_argument, NULL, 'v'},
                                             {NULL, 0, NULL, 0}};
    int opt;
    optind = 0; /* 0 makes glibc reset its state, including the main parse's "+" mode */
    while ((opt = getopt_long(argc, argv, "hqv", longopts, NULL)) != -1) {
        switch (opt) {
        case 'h': fputs(usage_info, stdout); return 0;
        case 'q': hk_log_verbosity = HK_LOG_WARN; break;
        case 'v': hk_log_verbosity = HK_LOG_DEBUG; break;
        case OPT_PLUGIN_PATH:
            if (add_plugin_path(c, optarg))
                return usage_error(usage_info, "too many --plugin-path options");
            break;
        default: return usage_error(usage_info, "unknown option");
        }
    }
    if (optind != argc - 1)
        return usage_error(usage_info, "expected one FILE");
    const char *file = argv[optind];
    hk_registry reg;
    discover(c, &reg);
    const hk_stage_ref *reader = hk_registry_find_reader(&reg, file, 0);
    int rc = 0;
    if (!reader) {
        hk_diag(HK_LOG_ERROR, "%s: no reader stage handles this file's extension "
                              "(`hanimkit plugins` lists the readers)",
                file);
        hk_registry_free(&reg);
        return EXIT_BAD;
    }
    /* The reader with path = FILE, then the mesh summary stage when there is one. */
    hk_pl_option opt_path = {"path", (char *)file, 0, 0};
    hk_pl_stage st[2] = {{(char *)reader->stage->id, (char *)reader->stage->id, NULL, NULL,
                          &opt_path, 1, 0, 0},
                         {"metrics.mesh_info", "mesh", NULL, NULL, NULL, 0, 0, 0}};
    const hk_stage_ref *summary = hk_registry_find(&reg, "metrics.mesh_info");
    hk_pipeline pl = {0};
    pl.path = "(info)";
    pl.dir = ".";
    pl.name = "info";
    pl.stages = st;
    pl.stage_count = summary && (reader->stage->provides & HK_SLOT_MESH) ? 2 : 1;
    hk_plan plan;
    char *err = NULL;
    hk_plan_request req = {NULL, 0, NULL, 0, ".", 1};
    if (hk_plan_build(&plan, &pl, &reg, &req, &err) != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        rc = EXIT_BAD;
    } else {
        printf("file: %s\nreader: %s\n", file, reader->stage->id);
        hk_run_options ro = {0, info_inspect, NULL, 0};
        hk_run_result res;
        if (hk_run_plan(&plan, &ro, &res) != 0) {
            hk_diag(HK_LOG_ERROR, "%s", res.error);
            rc = EXIT_BAD;
        } else if (plan.stage_count > 1) {
            const hk_stage_result *sr = &res.stages[1];
            print_metrics(sr);
        }
        hk_run_result_free(&res);
    }
    hk_plan_free(&plan);
    hk_registry_free(&reg);
    return rc;
}

static int parse_int(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (!*s || *end || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int cmd_batch(cli *c, int argc, char **argv, int experiment)
{
    const char *usage_batch_or_exp = experiment ? usage_experiment : usage_batch;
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
        {"set", required_argument, NULL, 's'},
        {"quiet", no_argument, NULL, 'q'},
        {"verbose", no_argument, NULL, 'v'},
        {"help", no_argument, NULL, 'h'},
        {"plugin-path", required_argument, NULL, OPT_PLUGIN_PATH},
        {NULL, 0, NULL, 0}};
    hk_batch_opts o = {0};
    long nproc = sysconf(_SC_NPROCESSORS_ONLN);
    o.jobs = nproc > 0 ? (int)nproc : 1;
    o.shard_n = 1;
    hk_kv *sets = hk_xcalloc((size_t)argc + 1, sizeof *sets);
    size_t ns = 0;
    int rc = 0, opt, slurm = 0, submit = 0;
    long v;
    optind = 0;
    while ((opt = getopt_long(argc, argv, "o:j:s:qvh", longopts, NULL)) != -1) {
        switch (opt) {
        case OPT_SLURM:
            if (experiment || parse_int(optarg, 1, 100000, &v)) {
                rc = usage_error(usage_batch_or_exp, "--slurm expects a number of shards, got '%s'",
                                 optarg);
                goto done;
            }
            slurm = (int)v;
            break;
        case OPT_SUBMIT: submit = 1; break;
        case OPT_MANIFEST: o.manifest = optarg; break;
        case OPT_GLOB: o.glob = optarg; break;
        case 'o': o.outdir = optarg; break;
        case 'j':
            if (parse_int(optarg, 1, 1024, &v)) {
                rc = usage_error(usage_batch_or_exp, "-j expects a number of workers, got '%s'", optarg);
                goto done;
            }
            o.jobs = (int)v;
            break;
        case OPT_TIMEOUT: {
            char *end;
            o.timeout = strtod(optarg, &end);
            if (*end || !(o.timeout > 0)) {
                rc = usage_error(usage_batch_or_exp, "--timeout expects seconds, got '%s'", optarg);
                goto done;
            }
            break;
        }
        case OPT_RETRIES:
            if (parse_int(optarg, 0, 100, &v)) {
                rc = usage_error(usage_batch_or_exp, "--retries expects 0..100, got '%s'", optarg);
                goto done;
            }
            o.retries = (int)v;
            break;
        case OPT_RESUME: o.resume = 1; break;
        case OPT_SHARD: {
            long si, sn;
            char *slash = strchr(optarg, '/');
            char *a = slash ? hk_strndup(optarg, (size_t)(slash - optarg)) : NULL;
            int bad = !slash || parse_int(a, 0, 1000000, &si) || parse_int(slash + 1, 1, 1000000, &sn) ||
                      si >= sn;
            free(a);
            if (bad) {
                rc = usage_error(usage_batch_or_exp, "--shard expects I/N with 0 <= I < N, got '%s'",
                                 optarg);
                goto done;
            }
            o.shard_i = (int)si;
            o.shard_n = (int)sn;
            break;
        }
        case 's':
            if (split_kv(optarg, &sets[ns]) != 0 || !strchr(sets[ns].key, '.')) {
                if (sets[ns].key)
                    ns++;
                rc = usage_error(usage_batch_or_exp, "--set expects STAGE.OPTION=VALUE, got '%s'", optarg);
                goto done;
            }
            ns++;
            break;
        case 'q': o.quiet = 1; hk_log_verbosity = HK_LOG_WARN; break;
        case 'v': hk_log_verbosity = HK_LOG_DEBUG; break;
        case 'h': fputs(usage_batch_or_exp, stdout); goto done;
        case OPT_PLUGIN_PATH:
            if (add_plugin_path(c, optarg)) {
                rc = usage_error(usage_batch_or_exp, "too many --plugin-path options");
                goto done;
            }
            break;
        default: rc = usage_error(usage_batch_or_exp, "unknown option"); goto done;
        }
    }
    if (optind != argc - 1) {
        rc = usage_error(usage_batch_or_exp, optind >= argc ? "missing the file argument"
                                                            : "expected one file argument");
        goto done;
    }
    if (!experiment && !o.manifest == !o.glob) {
        rc = usage_error(usage_batch_or_exp, "give exactly one of --manifest and --glob");
        goto done;
    }
    if (experiment && (o.manifest || o.glob)) {
        rc = usage_error(usage_batch_or_exp, "the experiment file names its bodies; no "
                                             "--manifest or --glob");
        goto done;
    }
    if (!o.outdir) {
        rc = usage_error(usage_batch_or_exp, "-o OUTDIR is required");
        goto done;
    }
    static char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) {
        hk_diag(HK_LOG_ERROR, "cannot find the hanimkit binary for the workers");
        rc = EXIT_BAD;
        goto done;
    }
    self[n] = 0;
    o.pipeline = argv[optind];
    o.sets = sets;
    o.set_count = ns;
    o.plugin_paths = c->plugin_paths;
    o.plugin_path_count = c->plugin_path_count;
    o.self_exe = self;
    o.tty = isatty(2);
    if (submit && !slurm) {
        rc = usage_error(usage_batch_or_exp, "--submit goes with --slurm N");
        goto done;
    }
    if (slurm)
        rc = hk_batch_write_slurm(&o, slurm, submit);
    else
        rc = experiment ? hk_experiment_run(&o, argv[optind]) : hk_batch_run(&o);
done:
    free_kvs(sets, ns);
    return rc;
}

static int cmd_report(cli *c, int argc, char **argv)
{
    (void)c;
    static const struct option longopts[] = {{"outdir", required_argument, NULL, 'o'},
                                             {"help", no_argument, NULL, 'h'},
                                             {NULL, 0, NULL, 0}};
    const char *out = NULL;
    int opt;
    optind = 0;
    while ((opt = getopt_long(argc, argv, "o:h", longopts, NULL)) != -1) {
        switch (opt) {
        case 'o': out = optarg; break;
        case 'h': fputs(usage_report, stdout); return 0;
        default: return usage_error(usage_report, "unknown option");
        }
    }
    if (optind >= argc)
        return usage_error(usage_report, "expected at least one OUTDIR");
    return hk_batch_report((const char *const *)argv + optind, (size_t)(argc - optind), out);
}

static int cmd_measure(cli *c, int argc, char **argv)
{
    static const struct option longopts[] = {{"help", no_argument, NULL, 'h'},
                                             {"report", required_argument, NULL, 'r'},
                                             {"set", required_argument, NULL, 's'},
                                             {"plugin-path", required_argument, NULL, OPT_PLUGIN_PATH},
                                             {"quiet", no_argument, NULL, 'q'},
                                             {"verbose", no_argument, NULL, 'v'},
                                             {NULL, 0, NULL, 0}};
    const char *report = NULL;
    hk_kv *sets = hk_xcalloc((size_t)argc + 1, sizeof *sets);
    size_t ns = 0;
    int opt, rc = 0;
    optind = 0;
    while ((opt = getopt_long(argc, argv, "hr:s:qv", longopts, NULL)) != -1) {
        switch (opt) {
        case 'h': fputs(usage_measure, stdout); goto done;
        case 'r': report = optarg; break;
        case 's':
            if (split_kv(optarg, &sets[ns]) != 0 || !strchr(sets[ns].key, '.')) {
                if (sets[ns].key)
                    ns++;
                rc = usage_error(usage_measure, "--set expects measure.OPTION=VALUE, got '%s'",
                                 optarg);
                goto done;
            }
            ns++;
            break;
        case 'q': hk_log_verbosity = HK_LOG_WARN; break;
        case 'v': hk_log_verbosity = HK_LOG_DEBUG; break;
        case OPT_PLUGIN_PATH:
            if (add_plugin_path(c, optarg)) {
                rc = usage_error(usage_measure, "too many --plugin-path options");
                goto done;
            }
            break;
        default: rc = usage_error(usage_measure, "unknown option"); goto done;
        }
    }
    if (optind != argc - 2) {
        rc = usage_error(usage_measure, "expected two mesh files, A and B");
        goto done;
    }
    const char *a = argv[optind], *b = argv[optind + 1];
    hk_registry reg;
    discover(c, &reg);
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
        rc = EXIT_BAD;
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
    hk_plan_request req = {NULL, 0, sets, ns, ".", 1};
    int prc = hk_plan_build(&plan, &pl, &reg, &req, &err);
    if (prc != 0) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        rc = prc;
    } else {
        hk_run_result res;
        if (hk_run_plan(&plan, NULL, &res) != 0) {
            hk_diag(HK_LOG_ERROR, "%s", res.error);
            rc = EXIT_BAD;
        } else {
            const hk_stage_result *sr = &res.stages[2];
            print_metrics(sr);
        }
        if (report && write_report(report, &plan, &res) != 0)
            rc = EXIT_BAD;
        hk_run_result_free(&res);
    }
    hk_plan_free(&plan);
    hk_registry_free(&reg);
done:
    free_kvs(sets, ns);
    return rc;
}

int main(int argc, char **argv)
{
    static const struct option longopts[] = {
        {"plugin-path", required_argument, NULL, OPT_PLUGIN_PATH},
        {"quiet", no_argument, NULL, 'q'},
        {"verbose", no_argument, NULL, 'v'},
        {"version", no_argument, NULL, OPT_VERSION},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    cli c = {{0}, 0, argv[0]};
    int opt;
    while ((opt = getopt_long(argc, argv, "+qvh", longopts, NULL)) != -1) {
        switch (opt) {
        case OPT_PLUGIN_PATH:
            if (add_plugin_path(&c, optarg))
                return usage_error(usage_main, "too many --plugin-path options");
            break;
        case 'q': hk_log_verbosity = HK_LOG_WARN; break;
        case 'v': hk_log_verbosity = HK_LOG_DEBUG; break;
        case OPT_VERSION:
            printf("hanimkit %s (plugin ABI %d.%d)\n", HANIMKIT_VERSION, HK_ABI_MAJOR,
                   HK_ABI_MINOR);
            return 0;
        case 'h': fputs(usage_main, stdout); return 0;
        default: return usage_error(usage_main, "unknown option");
        }
    }
    if (optind >= argc)
        return usage_error(usage_main, "missing a COMMAND");
    const char *cmd = argv[optind];
    int sub_argc = argc - optind;
    char **sub_argv = argv + optind;
    if (!strcmp(cmd, "run"))
        return cmd_run_or_validate(&c, sub_argc, sub_argv, 0);
    if (!strcmp(cmd, "validate"))
        return cmd_run_or_validate(&c, sub_argc, sub_argv, 1);
    if (!strcmp(cmd, "plugins"))
        return cmd_plugins(&c, sub_argc, sub_argv);
    if (!strcmp(cmd, "info"))
        return cmd_info(&c, sub_argc, sub_argv);
    if (!strcmp(cmd, "batch"))
        return cmd_batch(&c, sub_argc, sub_argv, 0);
    if (!strcmp(cmd, "experiment"))
        return cmd_batch(&c, sub_argc, sub_argv, 1);
    if (!strcmp(cmd, "measure"))
        return cmd_measure(&c, sub_argc, sub_argv);
    if (!strcmp(cmd, "report"))
        return cmd_report(&c, sub_argc, sub_argv);
    static const char *const cmds[] = {"run",    "validate",   "plugins", "info",
                                       "batch",  "report",     "experiment", "measure"};
    const char *s = hk_suggest(cmd, cmds, 8);
    if (s)
        return usage_error(usage_main, "unknown command '%s' (did you mean '%s'?)", cmd, s);
    return usage_error(usage_main, "unknown command '%s'", cmd);
}

#if defined(__SANITIZE_ADDRESS__)
/* LeakSanitizer reads these at start-up. OSMesa (render.preview) keeps one allocation, made on
 * its first context, for the life of the process; it is the library's, not a plugin's. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void) { return "leak:libOSMesa.so\n"; }
const char *__lsan_default_options(void);
const char *__lsan_default_options(void) { return "print_suppressions=0"; }
#endif
