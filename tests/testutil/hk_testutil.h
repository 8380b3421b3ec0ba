/* Shared helpers for hanimkit's cmocka tests: run the real `hanimkit` binary, make scratch
 * folders, read files. Include after <setjmp.h>, <stdarg.h>, <stddef.h> and <cmocka.h>. */
#ifndef HK_TESTUTIL_H
#define HK_TESTUTIL_H

#include <stddef.h>

typedef struct hk_cmd_result {
    int exit_code;   /* exit status, or 128 + signal number */
    char *out;       /* everything written to stdout, NUL-terminated */
    char *err;       /* everything written to stderr */
} hk_cmd_result;

/* Runs HK_TEST_HOST with the given arguments (NULL-terminated) and the build's plugin folder on
 * --plugin-path (unless no_plugin_path), capturing both streams. */
hk_cmd_result hk_run_host(const char *const *args);
hk_cmd_result hk_run_hostv(const char *first, ...); /* args..., NULL */
/* As hk_run_host, and sends the process SIGINT once its stderr contains `when` (run it with -v
 * and wait for "running stage 'LABEL'" to interrupt a given stage). */
hk_cmd_result hk_run_host_interrupted(const char *when, const char *const *args);
/* Writes PIPELINE (YAML text) into a scratch folder and runs it with -v, a report, `extra`
 * arguments (NULL-terminated, may be NULL) and an OUTDIR already holding an earlier `output`;
 * sends SIGINT once stage `label` has started, and checks what a stage that polls cancelled()
 * must give: exit 1, "hanimkit: error: stage 'LABEL' was cancelled", the stage's own status
 * "cancelled" in the report (not "ok" followed by the host's check between stages), the
 * earlier output as it was and nothing else in OUTDIR. The stage must run long enough (some
 * 100 ms) for the signal to arrive while it works. */
void hk_assert_cancel_polled(const char *tag, const char *pipeline, const char *label,
                             const char *output, const char *const *extra);
/* The status ("ok", "cancelled", "not run", ...) of the stage labelled `label` in a run report's
 * JSON text; -1 when there is none. */
int hk_report_stage_status(const char *report, const char *label, char *status, size_t n);
/* Runs any program through /bin/sh -c. */
hk_cmd_result hk_run_shell(const char *command);
void hk_cmd_free(hk_cmd_result *r);

/* A fresh, empty scratch folder under the build tree, removed by hk_tmpdir_remove. The returned
 * string is malloc'd. */
char *hk_tmpdir(const char *tag);
void hk_tmpdir_remove(char *dir);
/* dir + "/" + name, malloc'd. */
char *hk_path(const char *dir, const char *name);

/* Whole file into a malloc'd NUL-terminated buffer; NULL when it cannot be read. */
char *hk_read_file(const char *path, size_t *size);
int hk_write_file(const char *path, const char *text);
int hk_file_exists(const char *path);

/* The shared test data folder (../shared/data), or NULL when it is not there, in which case the
 * caller skips: outside CI a user's checkout has no ../shared. */
const char *hk_shared_data_dir(void);
/* The volume of a shared body's closed clean.ply as the data's own checker measured it
 * (checks.json: "clean" "volume_m3"), or -1. */
double hk_shared_body_volume_m3(const char *body);

/* Skips the running test and remembers it: cmocka's skip() alone leaves the binary's exit code
 * 0, so ctest would show Passed for a test that checked nothing. main() returns
 * hk_test_result(cmocka_run_group_tests(...)), which is 77 (ctest's SKIP_RETURN_CODE, set by
 * hk_add_test) when a test skipped and none failed. */
extern int hk_test_skips;
#define HK_SKIP(why)                                                                       \
    do {                                                                                   \
        print_message("SKIPPED: %s\n", (why));                                             \
        hk_test_skips++;                                                                   \
        skip();                                                                            \
    } while (0)
#define HK_SKIP_NO_SHARED() HK_SKIP("../shared/data is absent")
int hk_test_result(int failed);

/* The value of metric `name` (the full key, "label.metric") in a run report's JSON text; NAN
 * when it is not there. */
double hk_report_metric(const char *report, const char *name);

/* Fails the test (with both streams printed) unless the result has the given exit code. */
#define HK_ASSERT_EXIT(r, code)                                                            \
    do {                                                                                   \
        if ((r).exit_code != (code)) {                                                     \
            print_error("exit %d, expected %d\n--- stdout\n%s\n--- stderr\n%s\n",          \
                        (r).exit_code, (code), (r).out, (r).err);                          \
            fail();                                                                        \
        }                                                                                  \
    } while (0)

/* Fails unless haystack contains needle. */
#define HK_ASSERT_CONTAINS(haystack, needle)                                               \
    do {                                                                                   \
        if (!strstr((haystack), (needle))) {                                               \
            print_error("expected to find \"%s\" in:\n%s\n", (needle), (haystack));        \
            fail();                                                                        \
        }                                                                                  \
    } while (0)

#endif
