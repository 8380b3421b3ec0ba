#include "hk_caesar.h"

#include <string.h>

const char *const hkp_caesar_landmark_names[HK_CAESAR_LANDMARK_COUNT] = {
    "Sellion",
    "Rt. Infraorbitale",
    "Lt. Infraorbitale",
    "Supramenton",
    "Rt. Tragion",
    "Rt. Gonion",
    "Lt. Tragion",
    "Lt. Gonion",
    "Nuchale",
    "Rt. Clavicale",
    "Suprasternale",
    "Lt. Clavicale",
    "Rt. Thelion/Bustpoint",
    "Lt. Thelion/Bustpoint",
    "Substernale",
    "Rt. 10th Rib",
    "Rt. ASIS",
    "Lt. 10th Rib",
    "Lt. ASIS",
    "Rt. Iliocristale",
    "Rt. Trochanterion",
    "Lt. Iliocristale",
    "Lt. Trochanterion",
    "Cervicale",
    "10th Rib Midspine",
    "Rt. PSIS",
    "Lt. PSIS",
    "Waist, Preferred, Post.",
    "Rt. Acromion",
    "Rt. Axilla, Ant.",
    "Rt. Radial Styloid",
    "Rt. Axilla, Post.",
    "Rt. Olecranon",
    "Rt. Humeral Lateral Epicn",
    "Rt. Humeral Medial Epicn",
    "Rt. Radiale",
    "Rt. Metacarpal Phal. II",
    "Rt. Dactylion",
    "Rt. Ulnar Styloid",
    "Rt. Metacarpal Phal. V",
    "Lt. Acromion",
    "Lt. Axilla, Ant.",
    "Lt. Radial Styloid",
    "Lt. Axilla, Post.",
    "Lt. Olecranon",
    "Lt. Humeral Lateral Epicn",
    "Lt. Humeral Medial Epicn",
    "Lt. Radiale",
    "Lt. Metacarpal Phal. II",
    "Lt. Dactylion",
    "Lt. Ulnar Styloid",
    "Lt. Metacarpal Phal. V",
    "Rt. Knee Crease",
    "Rt. Femoral Lateral Epicn",
    "Rt. Femoral Medial Epicn",
    "Rt. Metatarsal Phal. V",
    "Rt. Lateral Malleolus",
    "Rt. Medial Malleolus",
    "Rt. Sphyrion",
    "Rt. Metatarsal Phal. I",
    "Rt. Calcaneous, Post.",
    "Rt. Digit II",
    "Lt. Knee Crease",
    "Lt. Femoral Lateral Epicn",
    "Lt. Femoral Medial Epicn",
    "Lt. Metatarsal Phal. V",
    "Lt. Lateral Malleolus",
    "Lt. Medial Malleolus",
    "Lt. Sphyrion",
    "Lt. Metatarsal Phal. I",
    "Lt. Calcaneous, Post.",
    "Lt. Digit II",
    "Crotch",
};

int hkp_caesar_landmark_index(const char *canonical_name)
{
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++)
        if (strcmp(hkp_caesar_landmark_names[i], canonical_name) == 0)
            return i;
    return -1;
}

/* ---- tolerant matching ---- */

#define HK_CM_TOKENS 12
#define HK_CM_TOKLEN 32

typedef struct hkp_cm_tokens {
    int n;
    char t[HK_CM_TOKENS][HK_CM_TOKLEN];
} hkp_cm_tokens;

static int hkp_cm_alnum(unsigned char c)
{
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

/* Lower-case alphanumeric words; side words become "lt"/"rt" and move to the front.
 * Returns -1 when the name has too many or too long words. */
static int hkp_cm_tokenize(const char *s, hkp_cm_tokens *out)
{
    out->n = 0;
    int side = -1;
    char side_tok[3] = "";
    while (*s) {
        while (*s && !hkp_cm_alnum((unsigned char)*s))
            s++;
        if (!*s)
            break;
        char w[HK_CM_TOKLEN];
        int l = 0;
        while (hkp_cm_alnum((unsigned char)*s)) {
            if (l == HK_CM_TOKLEN - 1)
                return -1;
            char c = *s++;
            w[l++] = (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c;
        }
        w[l] = 0;
        const char *sd = NULL;
        if (!strcmp(w, "lt") || !strcmp(w, "left") || !strcmp(w, "l") || !strcmp(w, "lft"))
            sd = "lt";
        else if (!strcmp(w, "rt") || !strcmp(w, "right") || !strcmp(w, "r") || !strcmp(w, "rgt"))
            sd = "rt";
        if (sd && side < 0) {
            side = out->n;
            strcpy(side_tok, sd);
            continue;
        }
        if (out->n == HK_CM_TOKENS - 1)
            return -1;
        strcpy(out->t[out->n++], w);
    }
    if (side >= 0) {
        memmove(out->t[1], out->t[0], (size_t)out->n * HK_CM_TOKLEN);
        strcpy(out->t[0], side_tok);
        out->n++;
    }
    return 0;
}

/* a is a subsequence of b with the same first letter: "epicn" in "epicondyle". */
static int hkp_cm_abbrev(const char *a, const char *b)
{
    if (a[0] != b[0])
        return 0;
    while (*a && *b) {
        if (*a == *b)
            a++;
        b++;
    }
    return *a == 0;
}

static int hkp_cm_edit1(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la < lb) {
        const char *t = a;
        a = b;
        b = t;
        size_t tl = la;
        la = lb;
        lb = tl;
    }
    if (la - lb > 1)
        return 0;
    size_t i = 0;
    while (i < lb && a[i] == b[i])
        i++;
    if (la == lb)
        return strcmp(a + i + 1, b + i + 1) == 0; /* one substitution */
    return strcmp(a + i + 1, b + i) == 0;         /* one insertion */
}

static int hkp_cm_token_score(const char *q, const char *c)
{
    if (!strcmp(q, c))
        return 4;
    size_t lq = strlen(q), lc = strlen(c);
    size_t mn = lq < lc ? lq : lc;
    if (mn < 3)
        return 0; /* short words (II, V, lt) must be exact */
    if ((lq < lc && !strncmp(q, c, lq)) || (lc < lq && !strncmp(q, c, lc)))
        return 3;
    if (lq < lc ? hkp_cm_abbrev(q, c) : hkp_cm_abbrev(c, q))
        return 2;
    if (mn >= 5 && hkp_cm_edit1(q, c))
        return 1;
    return 0;
}

int hkp_caesar_match(const char *name)
{
    if (!name)
        return -1;
    int exact = hkp_caesar_landmark_index(name);
    if (exact >= 0)
        return exact;
    hkp_cm_tokens q, c;
    if (hkp_cm_tokenize(name, &q) || q.n == 0)
        return -1;
    int best = -1, best_score = 0, tie = 0;
    for (int i = 0; i < HK_CAESAR_LANDMARK_COUNT; i++) {
        if (hkp_cm_tokenize(hkp_caesar_landmark_names[i], &c) || c.n != q.n)
            continue;
        int score = 0;
        for (int k = 0; k < q.n; k++) {
            int s = hkp_cm_token_score(q.t[k], c.t[k]);
            if (!s) {
                score = 0;
                break;
            }
            score += s;
        }
        if (score > best_score) {
            best_score = score;
            best = i;
            tie = 0;
        } else if (score && score == best_score) {
            tie = 1;
        }
    }
    return tie ? -1 : best;
}
