/* hanimkit view: one self-contained HTML page for a pipeline's output folder (hk_view.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hk_cli.h"
#include "hk_view.h"

static const char *const usage_view =
    "usage: hanimkit view OUTDIR [-o FILE] [--glb FILE] [--rules FILE] [--three DIR]\n"
    "                     [--title TEXT]\n"
    "\n"
    "Writes OUTDIR/view.html: one page that opens from disk with no server, with the body\n"
    "(OUTDIR/body.glb), landmarks and joints with their names on hover, scan / segment /\n"
    "weight colours, motion playback and, when OUTDIR/segmentation.json (segment.planes\n"
    "write_rules) is there, the segmentation-plane editor.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE  the page (default OUTDIR/view.html)\n"
    "  --glb FILE         the body (default OUTDIR/body.glb)\n"
    "  --rules FILE       segment.planes' rules (default OUTDIR/segmentation.json if present)\n"
    "  --three DIR        the npm package three (default $HANIMKIT_THREE, the installed copy,\n"
    "                     or host/viewer/node_modules/three from scripts/setup-node.sh)\n"
    "  --title TEXT       the page title (default: the folder's name)\n";

enum { OPT_GLB = HK_OPT_VERB, OPT_RULES, OPT_THREE, OPT_TITLE };

typedef struct view_args {
    const char *out, *glb, *rules, *three, *title;
} view_args;

static int view_option(void *user, int opt, const char *arg)
{
    view_args *a = user;
    switch (opt) {
    case 'o': a->out = arg; return HK_CLI_GO;
    case OPT_GLB: a->glb = arg; return HK_CLI_GO;
    case OPT_RULES: a->rules = arg; return HK_CLI_GO;
    case OPT_THREE: a->three = arg; return HK_CLI_GO;
    case OPT_TITLE: a->title = arg; return HK_CLI_GO;
    default: return HK_CLI_PASS;
    }
}

int hk_cmd_view(hk_cli *c, int argc, char **argv)
{
    static const struct option longopts[] = {{"output", required_argument, NULL, 'o'},
                                             {"glb", required_argument, NULL, OPT_GLB},
                                             {"rules", required_argument, NULL, OPT_RULES},
                                             {"three", required_argument, NULL, OPT_THREE},
                                             {"title", required_argument, NULL, OPT_TITLE},
                                             {NULL, 0, NULL, 0}};
    view_args a = {0};
    hk_cli_verb verb = {usage_view, "o:", longopts, HK_CLI_HELP | HK_CLI_LOG, view_option, &a,
                        1, 1, "expected one OUTDIR", "expected one OUTDIR", 0};
    int rc = hk_cli_parse(c, &verb, argc, argv);
    if (rc != HK_CLI_GO)
        return rc;
    const char *dir = argv[optind];
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        hk_diag(HK_LOG_ERROR, "%s: not a folder (expected the output folder of a pipeline "
                              "run, e.g. hanimkit run pipelines/paper.yaml -o %s)", dir, dir);
        return HK_EXIT_BAD;
    }
    char *glb = a.glb ? hk_strdup(a.glb) : hk_path_join(dir, "body.glb");
    char *out = a.out ? hk_strdup(a.out) : hk_path_join(dir, "view.html");
    char *rules = a.rules ? hk_strdup(a.rules) : hk_path_join(dir, "segmentation.json");
    if (!a.rules && stat(rules, &st) != 0) {
        hk_diag(HK_LOG_INFO, "%s not found: the page has no plane editor (segment.planes "
                             "write_rules writes it; pipelines/paper.yaml does)", rules);
        free(rules);
        rules = NULL;
    }
    char *title = NULL;
    if (!a.title) {
        char *abs = realpath(dir, NULL);
        const char *base = abs ? strrchr(abs, '/') : NULL;
        title = hk_sprintf("hanimkit: %s", base && base[1] ? base + 1 : dir);
        free(abs);
    }
    hk_view_page page = {glb, rules, a.three, a.title ? a.title : title, out};
    char *err = NULL;
    rc = 0;
    if (hk_view_write(&page, &err)) {
        hk_diag(HK_LOG_ERROR, "%s", err);
        free(err);
        rc = HK_EXIT_BAD;
    } else {
        stat(out, &st);
        hk_diag(HK_LOG_INFO, "wrote %s (%.1f MB%s)", out, (double)st.st_size / 1e6,
                rules ? ", with the plane editor" : "");
    }
    free(glb);
    free(out);
    free(rules);
    free(title);
    return rc;
}
