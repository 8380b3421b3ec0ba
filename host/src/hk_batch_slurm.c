/* hanimkit batch --slurm: a job array of --shard runs. */
#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hk_batch_int.h"

static void sh_quote(hk_strbuf *b, const char *s)
{
    hk_sb_add(b, "'");
    for (; *s; s++) {
        if (*s == '\'')
            hk_sb_add(b, "'\\''");
        else
            hk_sb_addn(b, s, 1);
    }
    hk_sb_add(b, "'");
}

static char *absolute(const char *p)
{
    char buf[PATH_MAX];
    if (realpath(p, buf))
        return hk_strdup(buf);
    char cwd[PATH_MAX];
    if (!hk_path_is_absolute(p) && getcwd(cwd, sizeof cwd))
        return hk_sprintf("%s/%s", cwd, p);
    return hk_strdup(p);
}

int hk_batch_write_slurm(const hk_batch_opts *o, int shards, int submit)
{
    if (hk_mkdirs(o->outdir) != 0) {
        hk_diag(HK_LOG_ERROR, "cannot create the output folder '%s': %s", o->outdir,
                strerror(errno));
        return 1;
    }
    char *out = absolute(o->outdir);
    char *logdir = hk_sprintf("%s/slurm", out);
    hk_mkdirs(logdir);
    hk_strbuf s = {0};
    hk_sb_add(&s, "#!/bin/sh\n# Written by hanimkit batch --slurm: one array task per shard. Each "
                  "task resumes,\n# so resubmitting after a failure or cancel only runs what is "
                  "missing.\n# Merge the shards with: hanimkit report ");
    sh_quote(&s, out);
    hk_sb_printf(&s, "\n#SBATCH --job-name=hanimkit\n#SBATCH --array=0-%d\n"
                     "#SBATCH --cpus-per-task=%d\n#SBATCH --output=%s/shard-%%a.log\n",
                 shards - 1, o->jobs, logdir);
    hk_sb_add(&s, "set -eu\nexec ");
    char *self = absolute(o->self_exe);
    sh_quote(&s, self);
    free(self);
    for (size_t i = 0; i < o->plugin_path_count; i++) {
        hk_sb_add(&s, " --plugin-path ");
        char *p = absolute(o->plugin_paths[i]);
        sh_quote(&s, p);
        free(p);
    }
    hk_sb_add(&s, " batch ");
    char *pl = absolute(o->pipeline);
    sh_quote(&s, pl);
    free(pl);
    if (o->manifest) {
        hk_sb_add(&s, " --manifest ");
        char *m = absolute(o->manifest);
        sh_quote(&s, m);
        free(m);
    } else {
        hk_sb_add(&s, " --glob ");
        char cwd[PATH_MAX] = ".";
        if (o->glob[0] != '/' && !getcwd(cwd, sizeof cwd))
            snprintf(cwd, sizeof cwd, ".");
        char *g = o->glob[0] == '/' ? hk_strdup(o->glob) : hk_sprintf("%s/%s", cwd, o->glob);
        sh_quote(&s, g);
        free(g);
    }
    hk_sb_add(&s, " -o ");
    sh_quote(&s, out);
    hk_sb_add(&s, " -j \"${SLURM_CPUS_PER_TASK:-1}\" --resume -q");
    if (o->timeout > 0)
        hk_sb_printf(&s, " --timeout %g", o->timeout);
    if (o->retries)
        hk_sb_printf(&s, " --retries %d", o->retries);
    for (size_t i = 0; i < o->set_count; i++) {
        hk_sb_add(&s, " --set ");
        char *kv = hk_sprintf("%s=%s", o->sets[i].key, o->sets[i].value);
        sh_quote(&s, kv);
        free(kv);
    }
    hk_sb_printf(&s, " --shard \"$SLURM_ARRAY_TASK_ID/%d\"\n", shards);
    char *script = hk_sprintf("%s/batch.sbatch", logdir);
    int rc = 0;
    if (hk_write_file_atomic(script, s.s, s.len) != 0) {
        hk_diag(HK_LOG_ERROR, "cannot write '%s'", script);
        rc = 1;
    } else {
        chmod(script, 0755);
        printf("%s\n", script);
        if (submit) {
            hk_strbuf cmd = {0};
            hk_sb_add(&cmd, "sbatch --parsable ");
            sh_quote(&cmd, script);
            fflush(stdout);
            int st = system(cmd.s);
            if (st != 0) {
                hk_diag(HK_LOG_ERROR, "sbatch failed (status %d) for '%s'", st, script);
                rc = 1;
            }
            hk_sb_free(&cmd);
        }
    }
    free(script);
    hk_sb_free(&s);
    free(logdir);
    free(out);
    return rc;
}
