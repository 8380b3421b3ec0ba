/* hanimkit plugins: every stage found, as text or JSON. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hk_cli.h"

static const char *const usage_plugins =
    "usage: hanimkit plugins [--json] [--plugin-path DIRS]\n"
    "\n"
    "Lists every stage: id, kind, version, description and options with their defaults.\n"
    "Exits 1 when a plugin was found but refused.\n";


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
    for (uint32_t k = 0; k < s->metric_count; k++) {
        const hk_metric_spec *m = &s->metrics[k];
        printf("%s%s (%s%s%s)", k ? ", " : "    metrics: ", m->name,
               m->better == HK_BETTER_LOWER ? "lower is better" :
               m->better == HK_BETTER_HIGHER ? "higher is better" : "no direction",
               m->unit && *m->unit ? ", " : "", m->unit ? m->unit : "");
    }
    if (s->metric_count)
        printf("\n");
}

enum { OPT_JSON = HK_OPT_VERB };

static int plugins_option(void *user, int opt, const char *arg)
{
    (void)arg;
    if (opt != OPT_JSON)
        return HK_CLI_PASS;
    *(int *)user = 1;
    return HK_CLI_GO;
}

int hk_cmd_plugins(hk_cli *c, int argc, char **argv)
{
    static const struct option longopts[] = {{"json", no_argument, NULL, OPT_JSON},
                                             {NULL, 0, NULL, 0}};
    int json = 0;
    hk_cli_verb verb = {usage_plugins, "", longopts, HK_CLI_ALL, plugins_option, &json,
                        0, 0, NULL, "unexpected argument", 1};
    int rc = hk_cli_parse(c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        return rc;
    hk_registry reg;
    hk_cli_discover(c, &reg);
    if (json) {
        hk_json j = {0};
        j.pretty = 1;
        hk_json_begin_object(&j);
        hk_json_kv_string(&j, "hanimkit", HANIMKIT_VERSION);
        hk_json_key(&j, "abi");
        char abi[32];
        snprintf(abi, sizeof abi, "%d.%d", HK_ABI_MAJOR, HK_ABI_MINOR);
        hk_json_string(&j, abi);
        hk_json_key(&j, "plugins");
        hk_json_begin_array(&j);
        for (size_t i = 0; i < reg.lib_count; i++) {
            hk_json_begin_object(&j);
            hk_json_kv_string(&j, "name", reg.libs[i]->entry->name);
            hk_json_kv_string(&j, "version", reg.libs[i]->entry->version);
            hk_json_kv_string(&j, "file", reg.libs[i]->path);
            hk_json_end_object(&j);
        }
        hk_json_end_array(&j);
        hk_json_key(&j, "stages");
        hk_json_begin_array(&j);
        for (size_t i = 0; i < reg.stage_count; i++) {
            const hk_stage *s = reg.stages[i].stage;
            char b1[128];
            hk_json_begin_object(&j);
            hk_json_kv_string(&j, "id", s->id);
            hk_json_kv_string(&j, "kind", s->kind);
            hk_json_kv_string(&j, "version", s->version);
            hk_json_kv_string(&j, "description", s->description);
            hk_json_kv_string(&j, "plugin", reg.stages[i].lib->entry->name);
            hk_json_kv_string(&j, "requires", hk_slot_names(s->requires, b1, sizeof b1));
            hk_json_kv_string(&j, "provides", hk_slot_names(s->provides, b1, sizeof b1));
            hk_json_kv_string(&j, "extensions", s->extensions);
            hk_json_key(&j, "options");
            hk_json_begin_array(&j);
            for (uint32_t k = 0; k < s->option_count; k++) {
                const hk_option_spec *o = &s->options[k];
                hk_json_begin_object(&j);
                hk_json_kv_string(&j, "name", o->name);
                hk_json_kv_string(&j, "type", hk_option_type_name(o->type));
                hk_json_kv_string(&j, "default", o->default_value);
                hk_json_kv_bool(&j, "required", o->default_value == NULL);
                if ((o->type == HK_OPT_INT || o->type == HK_OPT_DOUBLE) && o->min <= o->max) {
                    hk_json_kv_number(&j, "min", o->min);
                    hk_json_kv_number(&j, "max", o->max);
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
                hk_json_kv_string(&j, "help", o->help);
                hk_json_end_object(&j);
            }
            hk_json_end_array(&j);
            /* ABI 1.2: the metrics the stage declares ([] when it declares none) */
            hk_json_key(&j, "metrics");
            hk_json_begin_array(&j);
            for (uint32_t k = 0; k < s->metric_count; k++) {
                const hk_metric_spec *m = &s->metrics[k];
                hk_json_begin_object(&j);
                hk_json_kv_string(&j, "name", m->name);
                hk_json_kv_string(&j, "better", m->better == HK_BETTER_LOWER    ? "lower"
                                                : m->better == HK_BETTER_HIGHER ? "higher"
                                                                                : "unsaid");
                hk_json_kv_string(&j, "unit", m->unit);
                hk_json_kv_string(&j, "help", m->help);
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
    rc = reg.refused ? HK_EXIT_BAD : 0;
    hk_registry_free(&reg);
    return rc;
}
