/* The body's axes (the subject's left, up and front) from its CAESAR landmarks alone, never
 * from the file's axes: orient.landmarks turns the body with them, render.preview draws a body
 * that was never turned. */
#ifndef HK_LMAXES_H
#define HK_LMAXES_H

#include "hk_diag.h"

#include <hanimkit/hanimkit.h>

#include <stddef.h>
#include <stdint.h>

typedef struct hkp_lmset {
    const hk_landmark *lm;
    uint32_t count;
    double scale; /* landmark units -> metres */
} hkp_lmset;

/* Landmark by canonical name, in metres; 0 when absent. */
int hkp_lm(const hkp_lmset *s, const char *name, double out[3]);
/* "Lt. BASE" and "Rt. BASE", in metres; 0 unless both are present. */
int hkp_lm_pair(const hkp_lmset *s, const char *base, double lt[3], double rt[3]);
/* Mean (metres) of the present midline points and of the midpoints of complete Lt./Rt. pairs;
 * returns the number of points used (0: c is zero). */
uint32_t hkp_lm_centre(const hkp_lmset *s, const char *const *mid, size_t nmid,
                       const char *const *pairs, size_t npairs, double c[3]);

/* The foot pairs (bases of "Lt. X"/"Rt. X") that make the feet's centre. */
#define HKP_LM_FOOT_PAIRS 6
extern const char *const hkp_lm_foot_pairs[HKP_LM_FOOT_PAIRS];

typedef struct hkp_lm_axes {
    double rotation[9];  /* row-major: rows are the subject's left, up and front (unit) */
    double head[3];      /* metres: the head (or neck) centre and the feet (or knees) centre */
    double foot[3];
    uint32_t up_points;  /* head and foot points that made the up axis */
    uint32_t left_pairs; /* Lt./Rt. pairs that made the left axis */
    uint32_t front_votes, front_votes_agree; /* front/back pairs, and those agreeing with front */
    double tilt_deg;     /* angle between the raw left axis and the plane normal to up */
} hkp_lm_axes;

/* Up: feet to head; left: the mean of every complete Lt./Rt. pair's direction, made normal to
 * up; front: left x up (right-handed). The front/back pairs (Sellion/Nuchale, ...) only vote:
 * front_votes_agree < front_votes / 2 means mirrored landmarks, which the caller judges.
 * Returns HK_OK, or HK_ERR_INPUT with the reason in d (no head or foot landmarks, no pair, head
 * and feet under 0.3 m apart, pairs along the up axis). */
hk_status hkp_lm_axes_compute(const hkp_lmset *s, hkp_lm_axes *r, hkp_diag *d);

#endif
