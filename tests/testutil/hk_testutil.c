#include "hk_testutil.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

typedef struct buf {
    char *p;
    size_t n, cap;
} buf;

static void buf_add(buf *b, const char *s, size_t n)
{
    if (b->n + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->n + n + 1)
            cap *= 2;
        char *p = realloc(b->p, cap);
        if (!p)
            abort();
        b->p = p;
        b->cap = cap;
    }
    memcpy(b->p + b->n, s, n);
    b->n += n;
    b->p[b->n] = 0;
}

static hk_cmd_result run_argv(char *const *argv, const char *interrupt_on)
{
    int interrupted = 0;
    hk_cmd_result r = {0};
    int po[2], pe[2];
    if (pipe(po) || pipe(pe))
        abort();
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0)
        abort();
    if (pid == 0) {
        dup2(po[1], 1);
        dup2(pe[1], 2);
        close(po[0]);
        close(pe[0]);
        close(po[1]);
        close(pe[1]);
        int devnull = open("/dev/null", O_RDONLY);
        if (devnull >= 0)
            dup2(devnull, 0);
        execv(argv[0], argv);
        fprintf(stderr, "cannot exec %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    close(po[1]);
    close(pe[1]);
    buf bo = {0}, be = {0};
    buf_add(&bo, "", 0);
    buf_add(&be, "", 0);
    struct pollfd fds[2] = {{po[0], POLLIN, 0}, {pe[0], POLLIN, 0}};
    int open_fds = 2;
    char tmp[65536];
    while (open_fds > 0) {
        if (poll(fds, 2, -1) < 0) {
            if (errno == EINTR)
                continue;
            abort();
        }
        for (int i = 0; i < 2; i++) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR)))
                continue;
            ssize_t k = read(fds[i].fd, tmp, sizeof tmp);
            if (k <= 0) {
                close(fds[i].fd);
                fds[i].fd = -1;
                open_fds--;
            } else {
                buf_add(i == 0 ? &bo : &be, tmp, (size_t)k);
                if (interrupt_on && !interrupted && strstr(be.p, interrupt_on)) {
                    kill(pid, SIGINT);
                    interrupted = 1;
                }
            }
        }
    }
    int st = 0;
    while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
    r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    r.out = bo.p;
    r.err = be.p;
    return r;
}

hk_cmd_result hk_run_host(const char *const *args)
{
    const char *argv[256];
    size_t n = 0;
    argv[n++] = HK_TEST_HOST;
    for (size_t i = 0; args[i] && n < 250; i++)
        argv[n++] = args[i];
    argv[n] = NULL;
    return run_argv((char *const *)argv, NULL);
}

hk_cmd_result hk_run_host_interrupted(const char *when, const char *const *args)
{
    const char *argv[256];
    size_t n = 0;
    argv[n++] = HK_TEST_HOST;
    for (size_t i = 0; args[i] && n < 250; i++)
        argv[n++] = args[i];
    argv[n] = NULL;
    return run_argv((char *const *)argv, when);
}

hk_cmd_result hk_run_hostv(const char *first, ...)
{
    const char *args[250];
    size_t n = 0;
    va_list ap;
    va_start(ap, first);
    for (const char *a = first; a && n < 248; a = va_arg(ap, const char *))
        args[n++] = a;
    va_end(ap);
    args[n] = NULL;
    return hk_run_host(args);
}

hk_cmd_result hk_run_shell(const char *command)
{
    const char *argv[] = {"/bin/sh", "-c", command, NULL};
    return run_argv((char *const *)argv, NULL);
}

void hk_cmd_free(hk_cmd_result *r)
{
    free(r->out);
    free(r->err);
    r->out = r->err = NULL;
}

char *hk_path(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (!p)
        abort();
    snprintf(p, n, "%s/%s", dir, name);
    return p;
}

static void remove_tree(const char *path)
{
    struct stat st;
    if (lstat(path, &st) != 0)
        return;
    if (S_ISDIR(st.st_mode)) {
        DIR *d = opendir(path);
        if (d) {
            struct dirent *e;
            while ((e = readdir(d))) {
                if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                    continue;
                char *sub = hk_path(path, e->d_name);
                remove_tree(sub);
                free(sub);
            }
            closedir(d);
        }
        rmdir(path);
    } else {
        unlink(path);
    }
}

char *hk_tmpdir(const char *tag)
{
    char *base = hk_path(HK_TEST_BINARY_DIR, "test-tmp");
    mkdir(base, 0777);
    size_t n = strlen(base) + strlen(tag) + 32;
    char *p = malloc(n);
    if (!p)
        abort();
    snprintf(p, n, "%s/%s-XXXXXX", base, tag);
    free(base);
    if (!mkdtemp(p))
        abort();
    return p;
}

void hk_tmpdir_remove(char *dir)
{
    if (dir)
        remove_tree(dir);
    free(dir);
}

char *hk_read_file(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    buf b = {0};
    buf_add(&b, "", 0);
    char tmp[65536];
    size_t k;
    while ((k = fread(tmp, 1, sizeof tmp, f)) > 0)
        buf_add(&b, tmp, k);
    fclose(f);
    if (size)
        *size = b.n;
    return b.p;
}

int hk_write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    size_t n = strlen(text);
    int ok = fwrite(text, 1, n, f) == n;
    return (fclose(f) == 0 && ok) ? 0 : -1;
}

int hk_file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

const char *hk_shared_data_dir(void)
{
    static char path[4096];
    /* HANIMKIT_TEST_SHARED points the tests elsewhere (a missing folder shows what skips) */
    const char *env = getenv("HANIMKIT_TEST_SHARED");
    snprintf(path, sizeof path, "%s/data", env && *env ? env : HK_TEST_SHARED_DIR);
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode) ? path : NULL;
}

int hk_test_skips;

int hk_test_result(int failed)
{
    if (failed)
        return failed;
    return hk_test_skips ? 77 : 0;
}

double hk_shared_body_volume_m3(const char *body)
{
    char path[4096], key[256];
    const char *d = hk_shared_data_dir();
    if (!d)
        return -1;
    snprintf(path, sizeof path, "%s/checks.json", d);
    char *js = hk_read_file(path, NULL);
    if (!js)
        return -1;
    snprintf(key, sizeof key, "\"folder\": \"bodies/%s\"", body);
    double v = -1;
    const char *p = strstr(js, key);
    const char *q = p ? strstr(p, "\"volume_m3\": ") : NULL;
    if (q)
        v = strtod(q + strlen("\"volume_m3\": "), NULL);
    free(js);
    return v;
}

int hk_report_stage_status(const char *report, const char *label, char *status, size_t n)
{
    char key[256];
    snprintf(key, sizeof key, "\"label\": \"%s\"", label);
    const char *p = strstr(report, key);
    const char *q = p ? strstr(p, "\"status\": \"") : NULL;
    if (!q)
        return -1;
    q += strlen("\"status\": \"");
    size_t k = 0;
    while (q[k] && q[k] != '"' && k + 1 < n) {
        status[k] = q[k];
        k++;
    }
    status[k] = 0;
    return 0;
}

double hk_report_metric(const char *report, const char *name)
{
    char key[256];
    snprintf(key, sizeof key, "\"%s\"", name);
    const char *p = strstr(report, key);
    if (!p)
        return NAN;
    p = strstr(p, "\"value\"");
    if (!p)
        return NAN;
    p = strchr(p, ':');
    return p ? strtod(p + 1, NULL) : NAN;
}

/* cmocka's assertions, for hk_assert_cancel_polled only (the rest of this file reports to its
 * caller) */
#include <setjmp.h>
#include <stddef.h>
#include <cmocka.h>

static int dir_entries(const char *path, char *first, size_t n)
{
    DIR *d = opendir(path);
    if (!d)
        return 0;
    int count = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            if (!count)
                snprintf(first, n, "%s", e->d_name);
            count++;
        }
    closedir(d);
    return count;
}

void hk_assert_cancel_polled(const char *tag, const char *pipeline, const char *label,
                             const char *output, const char *const *extra)
{
    char *dir = hk_tmpdir(tag);
    char *pl = hk_path(dir, "p.yaml"), *rep = hk_path(dir, "report.json");
    char *out = hk_path(dir, "out");
    assert_int_equal(hk_write_file(pl, pipeline), 0);
    /* an earlier run's output, which a cancelled run must leave as it was */
    assert_int_equal(mkdir(out, 0755), 0);
    char *old = hk_path(out, output);
    assert_int_equal(hk_write_file(old, "earlier output\n"), 0);
    const char *args[64] = {"run", pl, "-v", "-o", out, "--report", rep};
    size_t n = 7;
    for (size_t i = 0; extra && extra[i] && n < 62; i++)
        args[n++] = extra[i];
    args[n] = NULL;
    char when[256], want[256];
    snprintf(when, sizeof when, "running stage '%s'", label);
    snprintf(want, sizeof want, "hanimkit: error: stage '%s' was cancelled\n", label);
    hk_cmd_result r = hk_run_host_interrupted(when, args);
    HK_ASSERT_EXIT(r, 1);
    HK_ASSERT_CONTAINS(r.err, want);
    hk_cmd_free(&r);
    char *js = hk_read_file(rep, NULL);
    assert_non_null(js);
    char st[32];
    assert_int_equal(hk_report_stage_status(js, label, st, sizeof st), 0);
    if (strcmp(st, "cancelled"))
        print_error("stage '%s' ended '%s': it did not poll cancelled() (or finished before the "
                    "signal)\n", label, st);
    assert_string_equal(st, "cancelled");
    free(js);
    char *text = hk_read_file(old, NULL);
    assert_non_null(text);
    assert_string_equal(text, "earlier output\n");
    free(text);
    char first[256] = "";
    int entries = dir_entries(out, first, sizeof first);
    if (entries != 1)
        print_error("%d entries in OUTDIR after the cancelled run (one is '%s')\n", entries,
                    first);
    assert_int_equal(entries, 1);
    free(old);
    free(pl);
    free(rep);
    free(out);
    hk_tmpdir_remove(dir);
}
