/* MakeHuman default rig (default.mhskel, 163 bones) -> H-Anim joints, for
 * metrics.weights_reference. The data table of docs/metrics.md ("Reference weights").
 *
 * Rule: a bone's skin belongs to the H-Anim joint at the bone's head, the joint that moves it
 * (upperarm01.L starts at the shoulder: l_shoulder). Only the bones that start a new H-Anim
 * joint are listed; every other bone takes the joint of its nearest listed ancestor in the rig
 * (upperarm02.L -> upperarm01.L -> l_shoulder; breast.L -> spine02 -> vt10; all face, jaw,
 * tongue and eye bones -> head -> skullbase; metacarpals and fingers -> wrist -> radiocarpal).
 * The joint positions agree with shared/data/README.md ("Joint mapping"): humanoid_root is the
 * root tail = spine05 head, sacroiliac the spine04 head, vl5 the spine03 head, and so on.
 *
 * When the body's skeleton lacks a joint (LOA 1 has no vt10, vt1, vc7 or clavicle joints) the
 * weights go to its H-Anim parent, from the second table (vt10 -> vl5, l_acromioclavicular ->
 * l_sternoclavicular -> vc7 -> vt1 -> vt10 -> vl5), so an LOA-1 body gets the skin of the whole
 * chest, neck and shoulder girdle on vl5, as segment.planes gives it. */
#include "hk_wref.h"

const hkp_wref_anchor hkp_wref_anchors[] = {
    {"root", "humanoid_root"}, /* with pelvis.L/R and spine05 (they start at the pelvis centre) */
    {"spine04", "sacroiliac"},
    {"spine03", "vl5"},
    {"spine02", "vt10"},
    {"spine01", "vt1"},
    {"neck01", "vc7"},
    {"head", "skullbase"},
    {"clavicle.L", "l_sternoclavicular"},
    {"shoulder01.L", "l_acromioclavicular"},
    {"upperarm01.L", "l_shoulder"},
    {"lowerarm01.L", "l_elbow"},
    {"wrist.L", "l_radiocarpal"},
    {"upperleg01.L", "l_hip"},
    {"lowerleg01.L", "l_knee"},
    {"foot.L", "l_talocrural"},
    /* all five toes bend at the ball of the foot, where H-Anim LOA 1 has one joint */
    {"toe1-1.L", "l_metatarsophalangeal_2"},
    {"toe2-1.L", "l_metatarsophalangeal_2"},
    {"toe3-1.L", "l_metatarsophalangeal_2"},
    {"toe4-1.L", "l_metatarsophalangeal_2"},
    {"toe5-1.L", "l_metatarsophalangeal_2"},
    {"clavicle.R", "r_sternoclavicular"},
    {"shoulder01.R", "r_acromioclavicular"},
    {"upperarm01.R", "r_shoulder"},
    {"lowerarm01.R", "r_elbow"},
    {"wrist.R", "r_radiocarpal"},
    {"upperleg01.R", "r_hip"},
    {"lowerleg01.R", "r_knee"},
    {"foot.R", "r_talocrural"},
    {"toe1-1.R", "r_metatarsophalangeal_2"},
    {"toe2-1.R", "r_metatarsophalangeal_2"},
    {"toe3-1.R", "r_metatarsophalangeal_2"},
    {"toe4-1.R", "r_metatarsophalangeal_2"},
    {"toe5-1.R", "r_metatarsophalangeal_2"},
};
const uint32_t hkp_wref_anchor_count = sizeof hkp_wref_anchors / sizeof hkp_wref_anchors[0];

/* H-Anim 2.0 parents (ISO/IEC 19774-1) of the LOA-2 joints above. */
const hkp_wref_parent hkp_wref_parents[] = {
    {"vt10", "vl5"},
    {"vt1", "vt10"},
    {"vc7", "vt1"},
    {"l_sternoclavicular", "vc7"},
    {"l_acromioclavicular", "l_sternoclavicular"},
    {"r_sternoclavicular", "vc7"},
    {"r_acromioclavicular", "r_sternoclavicular"},
};
const uint32_t hkp_wref_parent_count = sizeof hkp_wref_parents / sizeof hkp_wref_parents[0];

const char *const hkp_wref_loa1_names[HK_WREF_LOA1_JOINTS] = {
    "humanoid_root", "sacroiliac", "l_hip", "l_knee", "l_talocrural", "l_metatarsophalangeal_2",
    "r_hip", "r_knee", "r_talocrural", "r_metatarsophalangeal_2", "vl5", "skullbase",
    "l_shoulder", "l_elbow", "l_radiocarpal", "r_shoulder", "r_elbow", "r_radiocarpal"};
const int32_t hkp_wref_loa1_parents[HK_WREF_LOA1_JOINTS] = {-1, 0, 1,  2,  3,  4,  1,  6,  7,
                                                            8,  1, 10, 10, 12, 13, 10, 15, 16};
