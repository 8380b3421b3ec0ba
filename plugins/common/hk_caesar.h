/* The 73 CAESAR standing-pose landmark names, in their canonical spelling and file order. */
#ifndef HK_CAESAR_H
#define HK_CAESAR_H

#include <stddef.h>

#define HK_CAESAR_LANDMARK_COUNT 73

extern const char *const hkp_caesar_landmark_names[HK_CAESAR_LANDMARK_COUNT];

/* Index of a canonical name (exact spelling), or -1. */
int hkp_caesar_landmark_index(const char *canonical_name);

/* Canonical index of a landmark name as spelled in real files, or -1. Tolerant of case,
 * punctuation and spacing ("Lt.Axilla, Ant"), side words (Lt./Left/L., Rt./Right/R.), truncated
 * or abbreviated words ("Epic" for "Epicn", "Post" for "Post.", "Epicondyle"), one-letter slips
 * in long words ("Calcaneus" for "Calcaneous"). Returns -1 when nothing or more than one
 * canonical name fits equally well. */
int hkp_caesar_match(const char *name);

#endif
