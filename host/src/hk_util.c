#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>

#include "hk_core.h"

void *hk_xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) {
        fputs("hanimkit: out of memory\n", stderr);
        abort();
    }
    return p;
}

void *hk_xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size ? size : 1);
    if (!p) {
        fputs("hanimkit: out of memory\n", stderr);
        abort();
    }
    return p;
}

void *hk_xrealloc(void *p, size_t n)
{
    void *q = realloc(p, n ? n : 1);
    if (!q) {
        fputs("hanimkit: out of memory\n", stderr);
        abort();
    }
    return q;
}

void hk_grow(void *arr, size_t *cap, size_t need, size_t size)
{
    void **a = (void **)arr;
    if (need < *cap)
        return;
    size_t c = *cap ? *cap : 8;
    while (c <= need)
        c *= 2;
    *a = hk_xrealloc(*a, c * size);
    memset((char *)*a + *cap * size, 0, (c - *cap) * size);
    *cap = c;
}

char *hk_strdup(const char *s)
{
    return s ? hk_strndup(s, strlen(s)) : NULL;
}

char *hk_strndup(const char *s, size_t n)
{
    char *p = hk_xmalloc(n + 1);
    memcpy(p, s, n);
    p[n] = 0;
    return p;
}

__attribute__((format(printf, 1, 0))) static char *vformat(const char *fmt, va_list ap)
{
    va_list aq;
    va_copy(aq, ap);
    int n = vsnprintf(NULL, 0, fmt, aq);
    va_end(aq);
    if (n < 0)
        n = 0;
    char *p = hk_xmalloc((size_t)n + 1);
    vsnprintf(p, (size_t)n + 1, fmt, ap);
    return p;
}

char *hk_sprintf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *p = vformat(fmt, ap);
    va_end(ap);
    return p;
}

void hk_sb_addn(hk_strbuf *b, const char *s, size_t n)
{
    if (b->len + n + 1 > b->cap) {
        size_t c = b->cap ? b->cap : 256;
        while (c < b->len + n + 1)
            c *= 2;
        b->s = hk_xrealloc(b->s, c);
        b->cap = c;
    }
    memcpy(b->s + b->len, s, n);
    b->len += n;
    b->s[b->len] = 0;
}

void hk_sb_add(hk_strbuf *b, const char *s)
{
    hk_sb_addn(b, s, strlen(s));
}

void hk_sb_printf(hk_strbuf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *p = vformat(fmt, ap);
    va_end(ap);
    hk_sb_add(b, p);
    free(p);
}

void hk_sb_free(hk_strbuf *b)
{
    free(b->s);
    b->s = NULL;
    b->len = b->cap = 0;
}

void hk_sb_add_html(hk_strbuf *b, const char *s)
{
    for (; s && *s; s++) {
        switch (*s) {
        case '&': hk_sb_add(b, "&amp;"); break;
        case '<': hk_sb_add(b, "&lt;"); break;
        case '>': hk_sb_add(b, "&gt;"); break;
        case '"': hk_sb_add(b, "&quot;"); break;
        case '\'': hk_sb_add(b, "&#39;"); break; /* single-quoted attributes too */
        default: hk_sb_addn(b, s, 1);
        }
    }
}

char *hk_read_bytes(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    hk_strbuf s = {0};
    hk_sb_add(&s, "");
    char buf[65536];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, f)) > 0)
        hk_sb_addn(&s, buf, k);
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        hk_sb_free(&s);
        errno = EIO;
        return NULL;
    }
    *len = s.len;
    return s.s;
}

char *hk_read_text(const char *path)
{
    size_t len;
    return hk_read_bytes(path, &len);
}

static size_t edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 64 || lb > 64)
        return (size_t)-1;
    size_t row[65];
    for (size_t j = 0; j <= lb; j++)
        row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            size_t v = diag + cost;
            if (row[j] + 1 < v)
                v = row[j] + 1;
            if (row[j - 1] + 1 < v)
                v = row[j - 1] + 1;
            row[j] = v;
            diag = up;
        }
    }
    return row[lb];
}

const char *hk_suggest(const char *word, const char *const *candidates, size_t n)
{
    const char *best = NULL;
    size_t best_d = (size_t)-1;
    size_t limit = strlen(word) / 3 + 2;
    for (size_t i = 0; i < n; i++) {
        size_t d = edit_distance(word, candidates[i]);
        if (d < best_d) {
            best_d = d;
            best = candidates[i];
        }
    }
    /* A candidate that contains the word (e.g. "qem" in "simplify.qem") is also close. */
    if (best_d > limit) {
        best = NULL;
        for (size_t i = 0; i < n && !best; i++)
            if (strlen(word) >= 3 && strstr(candidates[i], word))
                best = candidates[i];
    }
    return best;
}

int hk_mkdirs(const char *path)
{
    char *p = hk_strdup(path);
    for (char *s = p + 1; *s; s++) {
        if (*s == '/') {
            *s = 0;
            if (mkdir(p, 0777) != 0 && errno != EEXIST) {
                free(p);
                return -1;
            }
            *s = '/';
        }
    }
    int rc = mkdir(p, 0777) != 0 && errno != EEXIST ? -1 : 0;
    struct stat st;
    if (rc == 0 && (stat(p, &st) != 0 || !S_ISDIR(st.st_mode)))
        rc = -1;
    free(p);
    return rc;
}

char *hk_dirname(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return hk_strdup(".");
    if (slash == path)
        return hk_strdup("/");
    return hk_strndup(path, (size_t)(slash - path));
}

int hk_path_is_absolute(const char *p)
{
    return p[0] == '/';
}

char *hk_path_join(const char *dir, const char *rel)
{
    if (hk_path_is_absolute(rel) || !dir || !*dir || !strcmp(dir, "."))
        return hk_strdup(rel);
    return hk_sprintf("%s/%s", dir, rel);
}

double hk_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

long hk_peak_rss_kb(void)
{
    struct rusage ru;
    if (getrusage(RUSAGE_SELF, &ru) != 0)
        return 0;
    return ru.ru_maxrss;
}

int hk_log_verbosity = HK_LOG_INFO;

void hk_vdiag(hk_log_level level, const char *prefix, const char *fmt, va_list ap)
{
    if ((int)level > hk_log_verbosity)
        return;
    static const char *const names[] = {"error", "warning", "info", "debug"};
    hk_strbuf b = {0};
    hk_sb_add(&b, "hanimkit: ");
    if (level <= HK_LOG_WARN) {
        hk_sb_add(&b, names[level]);
        hk_sb_add(&b, ": ");
    }
    if (prefix) {
        hk_sb_add(&b, prefix);
        hk_sb_add(&b, ": ");
    }
    char *msg = vformat(fmt, ap);
    hk_sb_add(&b, msg);
    free(msg);
    if (b.len == 0 || b.s[b.len - 1] != '\n')
        hk_sb_add(&b, "\n");
    fputs(b.s, stderr);
    hk_sb_free(&b);
}

void hk_diag(hk_log_level level, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    hk_vdiag(level, NULL, fmt, ap);
    va_end(ap);
}

uint64_t hk_fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}
