/* Biovision BVH reader and writer. The reader is a hand-written tokenizer plus an iterative
 * hierarchy parser (no recursion, so deep files cannot overflow the stack); every allocation is
 * bounded by the file's size, never by a header count. */
#include "hk_motion.h"

#include "hk_file.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

void hkp_motion_free(hk_motion *m)
{
    if (!m)
        return;
    free(m->joints);
    free(m->frames);
    memset(m, 0, sizeof *m);
}

int hkp_motion_clone(const hk_motion *src, hk_motion *dst)
{
    memset(dst, 0, sizeof *dst);
    size_t nj = src->joint_count, nv = (size_t)src->channel_count * src->frame_count;
    dst->joints = malloc((nj ? nj : 1) * sizeof *dst->joints);
    dst->frames = malloc((nv ? nv : 1) * sizeof *dst->frames);
    if (!dst->joints || !dst->frames) {
        hkp_motion_free(dst);
        return -1;
    }
    dst->struct_size = sizeof *dst;
    dst->joint_count = src->joint_count;
    dst->channel_count = src->channel_count;
    dst->frame_count = src->frame_count;
    dst->frame_time = src->frame_time;
    if (nj)
        memcpy(dst->joints, src->joints, nj * sizeof *dst->joints);
    if (nv)
        memcpy(dst->frames, src->frames, nv * sizeof *dst->frames);
    return 0;
}

/* ---- reader ---- */

typedef struct bvh_tok {
    const char *s;
    size_t len; /* 0 at the end of the input */
    unsigned line;
} bvh_tok;

typedef struct bvh_parser {
    const char *buf, *end, *p;
    unsigned line;
    const char *name;
    hkp_diag *diag;
} bvh_parser;

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

static int fail_at(bvh_parser *ps, unsigned line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int fail_at(bvh_parser *ps, unsigned line, const char *fmt, ...)
{
    char *e = ps->diag->err;
    size_t n = sizeof ps->diag->err;
    int k = snprintf(e, n, "%.200s:%u: ", ps->name, line);
    if (k < 0 || (size_t)k >= n)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e + k, n - (size_t)k, fmt, ap);
    va_end(ap);
    return -1;
}

static bvh_tok next_tok(bvh_parser *ps)
{
    while (ps->p < ps->end && is_space(*ps->p)) {
        if (*ps->p == '\n')
            ps->line++;
        ps->p++;
    }
    bvh_tok t = {ps->p, 0, ps->line};
    if (ps->p >= ps->end || *ps->p == '\0')
        return t;
    if (*ps->p == '{' || *ps->p == '}') {
        t.len = 1;
        ps->p++;
        return t;
    }
    while (ps->p < ps->end && !is_space(*ps->p) && *ps->p != '{' && *ps->p != '}' && *ps->p)
        ps->p++;
    t.len = (size_t)(ps->p - t.s);
    return t;
}

static int tok_is(bvh_tok t, const char *word)
{
    size_t n = strlen(word);
    return t.len == n && strncasecmp(t.s, word, n) == 0;
}

/* The token as printable text for messages (truncated, control bytes replaced). */
static const char *tok_text(bvh_tok t, char *buf, size_t n)
{
    if (t.len == 0)
        return "end of file";
    size_t k = t.len < n - 1 ? t.len : n - 1;
    for (size_t i = 0; i < k; i++) {
        unsigned char c = (unsigned char)t.s[i];
        buf[i] = (c < 32 || c > 126) ? '?' : (char)c;
    }
    buf[k] = 0;
    return buf;
}

static int expect_word(bvh_parser *ps, const char *word, const char *where)
{
    bvh_tok t = next_tok(ps);
    if (tok_is(t, word))
        return 0;
    char b[40];
    return fail_at(ps, t.line, "expected '%s' %s, found '%s'", word, where, tok_text(t, b, sizeof b));
}

static int tok_number(bvh_tok t, double *v)
{
    char b[64];
    if (t.len == 0 || t.len >= sizeof b)
        return -1;
    memcpy(b, t.s, t.len);
    b[t.len] = 0;
    char *e;
    errno = 0;
    double x = strtod(b, &e);
    if (*e || e == b || !isfinite(x))
        return -1;
    *v = x;
    return 0;
}

static int read_number(bvh_parser *ps, double *v, const char *what)
{
    bvh_tok t = next_tok(ps);
    if (tok_number(t, v) == 0)
        return 0;
    char b[40];
    return fail_at(ps, t.line, "expected a number for %s, found '%s'", what, tok_text(t, b, sizeof b));
}

/* The joint name: the rest of the line (names may hold spaces), up to a '{'. */
static int read_name(bvh_parser *ps, char name[HK_NAME_MAX], const char *kw)
{
    while (ps->p < ps->end && (*ps->p == ' ' || *ps->p == '\t'))
        ps->p++;
    const char *s = ps->p;
    while (ps->p < ps->end && *ps->p != '\n' && *ps->p != '\r' && *ps->p != '{' && *ps->p)
        ps->p++;
    const char *e = ps->p;
    while (e > s && is_space(e[-1]))
        e--;
    if (e == s)
        return fail_at(ps, ps->line, "expected a joint name after %s", kw);
    if ((size_t)(e - s) >= HK_NAME_MAX)
        return fail_at(ps, ps->line, "joint name longer than %d characters", HK_NAME_MAX - 1);
    for (const char *c = s; c < e; c++)
        if ((unsigned char)*c < 32)
            return fail_at(ps, ps->line, "control character in a joint name");
    memcpy(name, s, (size_t)(e - s));
    name[e - s] = 0;
    return 0;
}

static int parse_channel(bvh_tok t, uint32_t *ch)
{
    static const char *const names[6] = {"Xposition", "Yposition", "Zposition",
                                         "Xrotation", "Yrotation", "Zrotation"};
    for (uint32_t i = 0; i < 6; i++)
        if (tok_is(t, names[i])) {
            *ch = i;
            return 0;
        }
    return -1;
}

/* "{ OFFSET x y z CHANNELS n c1 .. cn" of a ROOT or JOINT. */
static int parse_joint_head(bvh_parser *ps, hk_motion *m, hk_motion_joint *j)
{
    if (expect_word(ps, "{", "after the joint name") || expect_word(ps, "OFFSET", "in a joint"))
        return -1;
    for (int k = 0; k < 3; k++)
        if (read_number(ps, &j->offset[k], "OFFSET"))
            return -1;
    if (expect_word(ps, "CHANNELS", "after OFFSET"))
        return -1;
    bvh_tok t = next_tok(ps);
    double n;
    if (tok_number(t, &n) || n != floor(n) || n < 0 || n > HK_MOTION_MAX_CHANNELS) {
        char b[40];
        return fail_at(ps, t.line, "expected a channel count from 0 to 6, found '%s'",
                       tok_text(t, b, sizeof b));
    }
    j->channel_count = (uint32_t)n;
    j->first_channel = m->channel_count;
    unsigned seen = 0;
    for (uint32_t c = 0; c < j->channel_count; c++) {
        t = next_tok(ps);
        uint32_t ch;
        if (parse_channel(t, &ch)) {
            char b[40];
            return fail_at(ps, t.line,
                           "expected a channel name (Xposition .. Zrotation) in joint '%s', "
                           "found '%s'", j->name, tok_text(t, b, sizeof b));
        }
        if (seen & (1u << ch))
            return fail_at(ps, t.line, "channel listed twice in joint '%s'", j->name);
        seen |= 1u << ch;
        j->channels[c] = ch;
    }
    m->channel_count += j->channel_count;
    return 0;
}

static int add_joint(bvh_parser *ps, hk_motion *m, uint32_t *cap, int32_t parent, unsigned line)
{
    if (m->joint_count >= HK_BVH_MAX_JOINTS)
        return fail_at(ps, line, "more than %d joints", HK_BVH_MAX_JOINTS);
    if (m->joint_count == *cap) {
        uint32_t nc = *cap ? 2 * *cap : 32;
        hk_motion_joint *nj = realloc(m->joints, nc * sizeof *nj);
        if (!nj)
            return fail_at(ps, line, "out of memory for %u joints", nc);
        m->joints = nj;
        *cap = nc;
    }
    hk_motion_joint *j = &m->joints[m->joint_count++];
    memset(j, 0, sizeof *j);
    j->parent = parent;
    return 0;
}

static int parse_hierarchy(bvh_parser *ps, hk_motion *m)
{
    uint32_t cap = 0;
    if (expect_word(ps, "HIERARCHY", "at the start of a BVH file"))
        return -1;
    bvh_tok t = next_tok(ps);
    if (!tok_is(t, "ROOT")) {
        char b[40];
        return fail_at(ps, t.line, "expected 'ROOT', found '%s'", tok_text(t, b, sizeof b));
    }
    if (add_joint(ps, m, &cap, -1, t.line) || read_name(ps, m->joints[0].name, "ROOT") ||
        parse_joint_head(ps, m, &m->joints[0]))
        return -1;
    /* stack of open joints: a chain of parents, so its depth is at most the joint count */
    int32_t *stack = malloc(HK_BVH_MAX_JOINTS * sizeof *stack);
    if (!stack)
        return fail_at(ps, t.line, "out of memory");
    uint32_t depth = 0;
    stack[depth++] = 0;
    int rc = 0;
    while (depth > 0) {
        t = next_tok(ps);
        int32_t top = stack[depth - 1];
        char b[40];
        if (tok_is(t, "}")) {
            depth--;
        } else if (tok_is(t, "JOINT")) {
            if (add_joint(ps, m, &cap, top, t.line)) {
                rc = -1;
                break;
            }
            hk_motion_joint *j = &m->joints[m->joint_count - 1];
            if (read_name(ps, j->name, "JOINT") || parse_joint_head(ps, m, j)) {
                rc = -1;
                break;
            }
            stack[depth++] = (int32_t)(m->joint_count - 1);
        } else if (tok_is(t, "End")) {
            hk_motion_joint *j = &m->joints[top];
            if (expect_word(ps, "Site", "after 'End'") ||
                expect_word(ps, "{", "after 'End Site'") ||
                expect_word(ps, "OFFSET", "in an End Site")) {
                rc = -1;
                break;
            }
            if (j->has_end) {
                rc = fail_at(ps, t.line, "a second End Site in joint '%s'", j->name);
                break;
            }
            for (int k = 0; k < 3 && rc == 0; k++)
                rc = read_number(ps, &j->end_offset[k], "the End Site OFFSET");
            if (rc || expect_word(ps, "}", "closing the End Site")) {
                rc = -1;
                break;
            }
            j->has_end = 1;
        } else if (tok_is(t, "ROOT")) {
            rc = fail_at(ps, t.line, "a second ROOT: only one skeleton per file is supported");
            break;
        } else {
            rc = fail_at(ps, t.line, "expected JOINT, End Site or '}' in joint '%s', found '%s'",
                         m->joints[top].name, tok_text(t, b, sizeof b));
            break;
        }
    }
    free(stack);
    if (rc == 0 && m->channel_count == 0)
        rc = fail_at(ps, ps->line, "the hierarchy has no channels");
    return rc;
}

/* One data row per line; returns the number of values on the line (0 for a blank line). */
static int parse_row(bvh_parser *ps, double *row, uint32_t want, uint32_t *got)
{
    *got = 0;
    unsigned line = ps->line;
    while (ps->p < ps->end && *ps->p) {
        while (ps->p < ps->end && (*ps->p == ' ' || *ps->p == '\t' || *ps->p == '\r'))
            ps->p++;
        if (ps->p >= ps->end || *ps->p == '\n' || !*ps->p)
            break;
        bvh_tok t = {ps->p, 0, line};
        while (ps->p < ps->end && !is_space(*ps->p) && *ps->p)
            ps->p++;
        t.len = (size_t)(ps->p - t.s);
        double v;
        if (tok_number(t, &v)) {
            char b[40];
            return fail_at(ps, line, "expected a number in frame data, found '%s'",
                           tok_text(t, b, sizeof b));
        }
        if (*got < want)
            row[*got] = v;
        (*got)++;
    }
    if (ps->p < ps->end && *ps->p == '\n') {
        ps->p++;
        ps->line++;
    }
    if (*got != 0 && *got != want)
        return fail_at(ps, line, "%u values in a frame row, expected %u (the channels of the hierarchy)",
                       *got, want);
    return 0;
}

static int parse_motion(bvh_parser *ps, hk_motion *m)
{
    bvh_tok t = next_tok(ps);
    char b[40];
    if (!tok_is(t, "MOTION"))
        return fail_at(ps, t.line, "expected 'MOTION' after the hierarchy, found '%s'",
                       tok_text(t, b, sizeof b));
    t = next_tok(ps);
    if (tok_is(t, "Frames")) {
        if (expect_word(ps, ":", "after 'Frames'"))
            return -1;
    } else if (!tok_is(t, "Frames:")) {
        return fail_at(ps, t.line, "expected 'Frames:', found '%s'", tok_text(t, b, sizeof b));
    }
    t = next_tok(ps);
    double frames;
    if (tok_number(t, &frames) || frames < 0 || frames != floor(frames))
        return fail_at(ps, t.line, "expected a frame count (a whole number >= 0), found '%s'",
                       tok_text(t, b, sizeof b));
    unsigned frames_line = t.line;
    if (expect_word(ps, "Frame", "(Frame Time:)"))
        return -1;
    t = next_tok(ps);
    if (tok_is(t, "Time")) {
        if (expect_word(ps, ":", "after 'Frame Time'"))
            return -1;
    } else if (!tok_is(t, "Time:")) {
        return fail_at(ps, t.line, "expected 'Time:' after 'Frame', found '%s'",
                       tok_text(t, b, sizeof b));
    }
    t = next_tok(ps);
    if (tok_number(t, &m->frame_time) || !(m->frame_time > 0))
        return fail_at(ps, t.line, "expected a frame time in seconds (> 0), found '%s'",
                       tok_text(t, b, sizeof b));
    /* the rest of the Frame Time line must be empty */
    uint32_t got;
    double dummy;
    if (parse_row(ps, &dummy, 0, &got))
        return -1;
    if (got)
        return fail_at(ps, t.line, "unexpected text after the frame time");

    uint32_t nc = m->channel_count;
    size_t cap = 0, rows = 0;
    for (;;) {
        if (ps->p >= ps->end || !*ps->p)
            break;
        if (rows == cap) {
            size_t ncap = cap ? 2 * cap : 64;
            /* a row needs at least 2 bytes per value, so the file size bounds the rows */
            size_t max_rows = (size_t)(ps->end - ps->buf) / (2 * (size_t)nc) + 2;
            if (ncap > max_rows)
                ncap = max_rows;
            if (ncap <= rows || ncap > UINT32_MAX / 2)
                return fail_at(ps, ps->line, "too many frame rows");
            double *nf = realloc(m->frames, ncap * nc * sizeof *nf);
            if (!nf)
                return fail_at(ps, ps->line, "out of memory for %zu frames", ncap);
            m->frames = nf;
            cap = ncap;
        }
        if (parse_row(ps, m->frames + rows * nc, nc, &got))
            return -1;
        if (got)
            rows++;
    }
    if (rows == 0 && frames > 0)
        return fail_at(ps, ps->line, "no frame data after 'Frames: %.0f'", frames);
    if ((double)rows != frames)
        hkp_warn(ps->diag, "%s:%u: 'Frames: %.0f' but %zu data rows follow; using the %zu rows",
                 ps->name, frames_line, frames, rows, rows);
    m->frame_count = (uint32_t)rows;
    return 0;
}

hk_status hkp_bvh_read_mem(const char *buf, size_t size, const char *name,
                          const hkp_motion_alloc *alloc, hk_motion **out, hkp_diag *diag)
{
    *out = NULL;
    diag->err[0] = 0;
    /* parsed into arrays of its own first: the joint and row counts are known only at the end
     * (the rows win over the "Frames:" line) */
    hk_motion w = {0};
    bvh_parser ps = {buf, buf + size, buf, 1, name ? name : "(memory)", diag};
    /* a UTF-8 byte order mark is harmless */
    if (size >= 3 && (unsigned char)buf[0] == 0xef && (unsigned char)buf[1] == 0xbb &&
        (unsigned char)buf[2] == 0xbf)
        ps.p += 3;
    w.struct_size = sizeof w;
    if (parse_hierarchy(&ps, &w) || parse_motion(&ps, &w)) {
        hkp_motion_free(&w);
        return HK_ERR_INPUT;
    }
    hk_motion *m = alloc->motion_new(alloc->user, w.joint_count, w.channel_count, w.frame_count);
    if (!m) {
        hkp_motion_free(&w);
        hkp_errf(diag, "%s: out of memory", ps.name);
        return HK_ERR_INPUT;
    }
    m->frame_time = w.frame_time;
    memcpy(m->joints, w.joints, w.joint_count * sizeof *m->joints);
    if (w.frame_count)
        memcpy(m->frames, w.frames, (size_t)w.channel_count * w.frame_count * sizeof *m->frames);
    hkp_motion_free(&w);
    *out = m;
    return HK_OK;
}

hk_status hkp_bvh_read_file(const char *path, const hkp_motion_alloc *alloc, hk_motion **out,
                           hkp_diag *diag)
{
    *out = NULL;
    char *buf;
    size_t len;
    hk_status st = hkp_read_file(path, HK_BVH_MAX_FILE, &buf, &len, diag);
    if (st)
        return st;
    int rc = hkp_bvh_read_mem(buf, len, path, alloc, out, diag);
    free(buf);
    return hkp_status_of(rc, HK_ERR_INPUT);
}

/* ---- writer ---- */

static const char *const channel_names[6] = {"Xposition", "Yposition", "Zposition",
                                             "Xrotation", "Yrotation", "Zrotation"};

static void indent(FILE *f, int depth)
{
    for (int i = 0; i < depth; i++)
        fputc('\t', f);
}

/* Writes the hierarchy in depth-first order (children in index order) and records that order,
 * which the data rows then follow. */
static void write_joint(FILE *f, const hk_motion *m, uint32_t j, int depth, int dec,
                        uint32_t *order, uint32_t *n)
{
    const hk_motion_joint *J = &m->joints[j];
    order[(*n)++] = j;
    indent(f, depth);
    fprintf(f, "%s %s\n", J->parent < 0 ? "ROOT" : "JOINT", J->name);
    indent(f, depth);
    fputs("{\n", f);
    indent(f, depth + 1);
    fprintf(f, "OFFSET %.*f %.*f %.*f\n", dec, J->offset[0], dec, J->offset[1], dec, J->offset[2]);
    indent(f, depth + 1);
    fprintf(f, "CHANNELS %u", J->channel_count);
    for (uint32_t c = 0; c < J->channel_count; c++)
        fprintf(f, " %s", channel_names[J->channels[c] % 6]);
    fputc('\n', f);
    for (uint32_t k = j + 1; k < m->joint_count; k++)
        if (m->joints[k].parent == (int32_t)j)
            write_joint(f, m, k, depth + 1, dec, order, n);
    if (J->has_end) {
        indent(f, depth + 1);
        fputs("End Site\n", f);
        indent(f, depth + 1);
        fputs("{\n", f);
        indent(f, depth + 2);
        fprintf(f, "OFFSET %.*f %.*f %.*f\n", dec, J->end_offset[0], dec, J->end_offset[1], dec,
                J->end_offset[2]);
        indent(f, depth + 1);
        fputs("}\n", f);
    }
    indent(f, depth);
    fputs("}\n", f);
}

int hkp_bvh_write(FILE *f, const hk_motion *m, int decimals)
{
    if (!m->joint_count || m->joint_count > HK_BVH_MAX_JOINTS || m->joints[0].parent != -1)
        return -1;
    for (uint32_t j = 1; j < m->joint_count; j++)
        if (m->joints[j].parent < 0 || m->joints[j].parent >= (int32_t)j)
            return -1; /* one root, parents first */
    uint32_t *order = malloc(m->joint_count * sizeof *order);
    if (!order)
        return -1;
    uint32_t n = 0;
    fputs("HIERARCHY\n", f);
    write_joint(f, m, 0, 0, decimals, order, &n);
    fprintf(f, "MOTION\nFrames: %u\nFrame Time: %.9g\n", m->frame_count, m->frame_time);
    for (uint32_t fr = 0; fr < m->frame_count; fr++) {
        const double *row = m->frames + (size_t)fr * m->channel_count;
        int first = 1;
        for (uint32_t k = 0; k < n; k++) {
            const hk_motion_joint *J = &m->joints[order[k]];
            for (uint32_t c = 0; c < J->channel_count; c++) {
                fprintf(f, first ? "%.*f" : " %.*f", decimals, row[J->first_channel + c]);
                first = 0;
            }
        }
        fputc('\n', f);
    }
    free(order);
    return ferror(f) ? -1 : 0;
}

hk_status hkp_bvh_write_file(const char *path, const hk_motion *m, int decimals, hkp_diag *diag)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        hkp_errf(diag, "%s: cannot write: %s", path, strerror(errno));
        return HK_ERR_FAILED;
    }
    int rc = hkp_bvh_write(f, m, decimals);
    if (fclose(f) != 0)
        rc = -1;
    if (rc)
        hkp_errf(diag, "%s: writing failed (a motion needs one root with parents before children, "
                 "at most %d joints, or the disk is full)", path, HK_BVH_MAX_JOINTS);
    return hkp_status_of(rc, HK_ERR_FAILED);
}
