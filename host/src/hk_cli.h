/* hanimkit CLI: what every verb file (hk_cmd_*.c) shares. One parser takes the common options
 * (-q, -v, -h/--help, --plugin-path); each verb passes only its own options and a callback. */
#ifndef HK_CLI_H
#define HK_CLI_H

#include <getopt.h>
#include <stddef.h>

#include "hk_core.h"

enum { HK_EXIT_BAD = 1, HK_EXIT_USAGE = 2 };

typedef struct hk_cli {
    const char *plugin_paths[64];
    size_t plugin_path_count;
    const char *argv0;
} hk_cli;

/* getopt codes of long-only options; verbs add theirs after HK_OPT_VERB. */
enum { HK_OPT_PLUGIN_PATH = 1000, HK_OPT_VERB };

/* Which common options a verb takes (report takes only --help). */
enum { HK_CLI_HELP = 1, HK_CLI_LOG = 2, HK_CLI_PLUGIN_PATH = 4, HK_CLI_ALL = 7 };

/* Parse results and callback answers: go on, or (callback only) leave the option to the
 * common handling. Any value >= 0 is an exit code: stop and return it. */
enum { HK_CLI_GO = -1, HK_CLI_PASS = -2 };

typedef int (*hk_cli_option_fn)(void *user, int opt, const char *arg);

typedef struct hk_cli_verb {
    const char *usage;             /* printed by --help (stdout) and after a usage error (stderr) */
    const char *shortopts;         /* the verb's own; "+" first stops at the first operand */
    const struct option *longopts; /* the verb's own, NULL-terminated; may be NULL */
    unsigned common;               /* HK_CLI_* */
    hk_cli_option_fn option;       /* sees every option first; may be NULL */
    void *user;
    /* The operands after the options: at least min_operands, at most max_operands
     * (HK_CLI_ANY: no limit). Too few is the usage error `missing`, too many `extra`, followed
     * by the first operand too many in quotes when extra_names_it. */
    unsigned min_operands, max_operands;
    const char *missing, *extra;
    int extra_names_it;
} hk_cli_verb;

#define HK_CLI_ANY 0xffffffffu

/* Parses argv from argv[1] (optind is reset) and checks the operand count; leaves optind at
 * the first operand. Returns HK_CLI_GO, or an exit code: 0 after --help, HK_EXIT_USAGE after a
 * usage error. */
int hk_cli_parse(hk_cli *c, const hk_cli_verb *v, int argc, char **argv);

int hk_cli_usage_error(const char *usage, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

void hk_cli_discover(hk_cli *c, hk_registry *reg);
/* "KEY=VALUE" into kv (both copied); -1 without '=' or without a key. */
int hk_cli_split_kv(const char *arg, hk_kv *kv);
/* -s STAGE.OPTION=VALUE into sets[*n]; a usage error naming `what` when malformed. */
int hk_cli_add_set(const char *usage, const char *what, const char *arg, hk_kv *sets, size_t *n);
void hk_cli_free_kvs(hk_kv *kv, size_t n);
int hk_cli_parse_long(const char *s, long lo, long hi, long *out);
int hk_cli_write_report(const char *path, const hk_plan *plan, const hk_run_result *res);
/* One metric a line on stdout: "name: value unit". */
void hk_cli_print_metrics(const hk_stage_result *sr);

/* The verbs: argv[0] is the verb's name. */
int hk_cmd_run(hk_cli *c, int argc, char **argv, int validate_only);
int hk_cmd_plugins(hk_cli *c, int argc, char **argv);
int hk_cmd_info(hk_cli *c, int argc, char **argv);
int hk_cmd_batch(hk_cli *c, int argc, char **argv, int experiment);
int hk_cmd_report(hk_cli *c, int argc, char **argv);
int hk_cmd_measure(hk_cli *c, int argc, char **argv);
int hk_cmd_library(hk_cli *c, int argc, char **argv);

#endif
