/* hanimkit CLI: the parser of the common options and the helpers every verb uses. */
#include "hk_cli.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct option common_longopts[] = {
    {"help", no_argument, NULL, 'h'},
    {"quiet", no_argument, NULL, 'q'},
    {"verbose", no_argument, NULL, 'v'},
    {"plugin-path", required_argument, NULL, HK_OPT_PLUGIN_PATH},
};

static unsigned common_flag(int val)
{
    return val == 'h' ? HK_CLI_HELP : val == HK_OPT_PLUGIN_PATH ? HK_CLI_PLUGIN_PATH : HK_CLI_LOG;
}

int hk_cli_usage_error(const char *usage, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    hk_vdiag(HK_LOG_ERROR, NULL, fmt, ap);
    va_end(ap);
    fputs(usage, stderr);
    return HK_EXIT_USAGE;
}

static int handle_common(hk_cli *c, const hk_cli_verb *v, int opt, const char *arg)
{
    unsigned has = v->common;
    switch (opt) {
    case 'h':
        if (has & HK_CLI_HELP) {
            fputs(v->usage, stdout);
            return 0;
        }
        break;
    case 'q':
        if (has & HK_CLI_LOG) {
            hk_log_verbosity = HK_LOG_WARN;
            return HK_CLI_GO;
        }
        break;
    case 'v':
        if (has & HK_CLI_LOG) {
            hk_log_verbosity = HK_LOG_DEBUG;
            return HK_CLI_GO;
        }
        break;
    case HK_OPT_PLUGIN_PATH:
        if (has & HK_CLI_PLUGIN_PATH) {
            if (c->plugin_path_count >= 64)
                return hk_cli_usage_error(v->usage, "too many --plugin-path options");
            c->plugin_paths[c->plugin_path_count++] = arg;
            return HK_CLI_GO;
        }
        break;
    }
    return hk_cli_usage_error(v->usage, "unknown option");
}

int hk_cli_parse(hk_cli *c, const hk_cli_verb *v, int argc, char **argv)
{
    size_t nown = 0;
    while (v->longopts && v->longopts[nown].name)
        nown++;
    size_t ncommon = sizeof common_longopts / sizeof common_longopts[0];
    struct option *longopts = hk_xcalloc(nown + ncommon + 1, sizeof *longopts);
    size_t n = 0;
    for (size_t i = 0; i < nown; i++)
        longopts[n++] = v->longopts[i];
    for (size_t i = 0; i < ncommon; i++)
        if (v->common & common_flag(common_longopts[i].val))
            longopts[n++] = common_longopts[i];
    const char *own = v->shortopts ? v->shortopts : "";
    char shortopts[64];
    int plus = *own == '+';
    snprintf(shortopts, sizeof shortopts, "%s%s%s%s", plus ? "+" : "", own + plus,
             v->common & HK_CLI_HELP ? "h" : "", v->common & HK_CLI_LOG ? "qv" : "");
    int rc = HK_CLI_GO, opt;
    optind = 0; /* 0 makes glibc reset its state, including an earlier parse's "+" mode */
    while (rc == HK_CLI_GO && (opt = getopt_long(argc, argv, shortopts, longopts, NULL)) != -1) {
        rc = v->option ? v->option(v->user, opt, optarg) : HK_CLI_PASS;
        if (rc == HK_CLI_PASS)
            rc = handle_common(c, v, opt, optarg);
    }
    free(longopts);
    if (rc != HK_CLI_GO)
        return rc;
    unsigned operands = optind < argc ? (unsigned)(argc - optind) : 0;
    if (operands < v->min_operands)
        return hk_cli_usage_error(v->usage, "%s", v->missing);
    if (operands > v->max_operands)
        return v->extra_names_it ? hk_cli_usage_error(v->usage, "%s '%s'", v->extra,
                                                      argv[optind + v->max_operands])
                                 : hk_cli_usage_error(v->usage, "%s", v->extra);
    return HK_CLI_GO;
}

void hk_cli_discover(hk_cli *c, hk_registry *reg)
{
    hk_registry_init(reg);
    hk_registry_discover(reg, c->plugin_paths, c->plugin_path_count, c->argv0);
}

int hk_cli_split_kv(const char *arg, hk_kv *kv)
{
    const char *eq = strchr(arg, '=');
    if (!eq || eq == arg)
        return -1;
    kv->key = hk_strndup(arg, (size_t)(eq - arg));
    kv->value = hk_strdup(eq + 1);
    return 0;
}

int hk_cli_add_set(const char *usage, const char *what, const char *arg, hk_kv *sets, size_t *n)
{
    if (hk_cli_split_kv(arg, &sets[*n]) != 0 || !strchr(sets[*n].key, '.')) {
        if (sets[*n].key)
            (*n)++; /* so that its copies are freed */
        return hk_cli_usage_error(usage, "--set expects %s=VALUE, got '%s'", what, arg);
    }
    (*n)++;
    return HK_CLI_GO;
}

void hk_cli_free_kvs(hk_kv *kv, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        free(kv[i].key);
        free(kv[i].value);
    }
    free(kv);
}

int hk_cli_parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (!*s || *end || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

int hk_cli_write_report(const char *path, const hk_plan *plan, const hk_run_result *res)
{
    char *json = hk_run_report_json(plan, res);
    int rc = hk_write_file_atomic(path, json, strlen(json));
    if (rc != 0)
        hk_diag(HK_LOG_ERROR, "cannot write the report '%s'", path);
    free(json);
    return rc;
}

void hk_cli_print_metrics(const hk_stage_result *sr)
{
    for (size_t k = 0; k < sr->metric_count; k++)
        printf("%s: %.10g%s%s\n", sr->metrics[k].name, sr->metrics[k].value,
               *sr->metrics[k].unit ? " " : "", sr->metrics[k].unit);
}
