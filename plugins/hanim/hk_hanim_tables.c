/* H-Anim 2.0 facts used by the plugin (ISO/IEC 19774-1, as tabulated in
 * plugins/hanim/data/hanim_joints.tsv): the LOA-1 joints plus the LOA-2 spine and shoulder
 * girdle joints skeleton.landmarks can estimate, with their segments and H-Anim 1.1 names. */
#include "hk_hanim.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

/* Parents resolve to the nearest ancestor in this table; the LOA-2 joints (vt10, vt1, vc7 and
 * the clavicle joints) are skipped in an LOA-1 skeleton, so e.g. skullbase then hangs off vl5. */
const hkp_hanim_joint_info hkp_hanim_joints[HK_HANIM_MAX_JOINTS] = {
    {"humanoid_root", "HumanoidRoot", "sacrum", "sacrum", 0, -1, {0, 0.8240, 0.0277}},
    {"sacroiliac", "sacroiliac", "pelvis", "pelvis", 1, 0, {0, 0.9149, 0.0016}},
    {"l_hip", "l_hip", "l_thigh", "l_thigh", 1, 1, {0.0961, 0.9124, -0.0001}},
    {"l_knee", "l_knee", "l_calf", "l_calf", 1, 2, {0.1040, 0.4867, 0.0308}},
    {"l_talocrural", "l_ankle", "l_talus", "l_hindfoot", 1, 3, {0.1101, 0.0656, -0.0736}},
    {"l_metatarsophalangeal_2", "l_midtarsal", "l_tarsal_proximal_phalanx_2", "l_middistal", 1,
     4, {0.1086, 0.0001, 0.0368}},
    {"r_hip", "r_hip", "r_thigh", "r_thigh", 1, 1, {-0.0950, 0.9171, 0.0029}},
    {"r_knee", "r_knee", "r_calf", "r_calf", 1, 6, {-0.0867, 0.4913, 0.0318}},
    {"r_talocrural", "r_ankle", "r_talus", "r_hindfoot", 1, 7, {-0.0801, 0.0712, -0.0766}},
    {"r_metatarsophalangeal_2", "r_midtarsal", "r_tarsal_proximal_phalanx_2", "r_middistal", 1,
     8, {-0.0801, 0.0000, 0.0368}},
    {"vl5", "vl5", "l5", "l5", 1, 1, {0.0028, 1.0568, -0.0776}},
    {"vt10", "vt10", "t10", "t10", 2, 10, {0.0056, 1.2848, -0.0822}},
    {"vt1", "vt1", "t1", "t1", 2, 11, {0.0065, 1.4951, -0.0387}},
    {"vc7", "vc7", "c7", "c7", 2, 12, {0.0066, 1.5132, -0.0301}},
    {"skullbase", "skullbase", "skull", "skull", 1, 13, {0.0044, 1.6209, 0.0236}},
    {"l_sternoclavicular", "l_sternoclavicular", "l_clavicle", "l_clavicle", 2, 13,
     {0.0820, 1.4488, -0.0353}},
    {"l_acromioclavicular", "l_acromioclavicular", "l_scapula", "l_scapula", 2, 15,
     {0.0962, 1.4269, -0.0424}},
    {"l_shoulder", "l_shoulder", "l_upperarm", "l_upperarm", 1, 16, {0.2029, 1.4376, -0.0387}},
    {"l_elbow", "l_elbow", "l_forearm", "l_forearm", 1, 17, {0.2014, 1.1357, -0.0682}},
    {"l_radiocarpal", "l_wrist", "l_carpal", "l_hand", 1, 18, {0.1984, 0.8663, -0.0583}},
    {"r_sternoclavicular", "r_sternoclavicular", "r_clavicle", "r_clavicle", 2, 13,
     {-0.0694, 1.4600, -0.0330}},
    {"r_acromioclavicular", "r_acromioclavicular", "r_scapula", "r_scapula", 2, 20,
     {-0.0836, 1.4281, -0.0401}},
    {"r_shoulder", "r_shoulder", "r_upperarm", "r_upperarm", 1, 21, {-0.1907, 1.4407, -0.0325}},
    {"r_elbow", "r_elbow", "r_forearm", "r_forearm", 1, 22, {-0.1949, 1.1388, -0.0620}},
    {"r_radiocarpal", "r_wrist", "r_carpal", "r_hand", 1, 23, {-0.1959, 0.8694, -0.0521}},
};

int hkp_hanim_joint_index(const char *name)
{
    for (int i = 0; i < HK_HANIM_MAX_JOINTS; i++)
        if (!strcmp(hkp_hanim_joints[i].name, name))
            return i;
    return -1;
}

/* CAESAR name (without side) -> H-Anim 2.0 site stem and segment (with "l_" for sided ones).
 * From hanim_sites.tsv; names H-Anim lacks are NULL. */
typedef struct hkp_site_map {
    const char *caesar; /* without "Lt. " / "Rt. " */
    const char *site;   /* without side prefix and "_pt" */
    const char *segment; /* l_ for sided: replaced by the side */
    int sided;
} hkp_site_map;

static const hkp_site_map hkp_site_table[] = {
    {"Sellion", "sellion", "skull", 0},
    {"Infraorbitale", "infraorbitale", "skull", 1},
    {"Supramenton", "supramenton", "skull", 0},
    {"Tragion", "tragion", "skull", 1},
    {"Gonion", "gonion", "skull", 1},
    {"Nuchale", "nuchale", "skull", 0},
    {"Clavicale", "clavicle", "l_clavicle", 1},
    {"Suprasternale", "suprasternale", "t1", 0},
    {"Thelion/Bustpoint", "thelion", "t9", 1},
    {"Substernale", "substernale", "t10", 0},
    {"10th Rib", "rib10", "l2", 1},
    {"ASIS", "asis", "pelvis", 1},
    {"Iliocristale", "iliocristale", "pelvis", 1},
    {"Trochanterion", "trochanterion", "pelvis", 1},
    {"Cervicale", "cervicale", "t1", 0},
    {"10th Rib Midspine", NULL, "t10", 0},
    {"PSIS", "psis", "pelvis", 1},
    {"Waist, Preferred, Post.", "waist_preferred_posterior", "l2", 0},
    {"Acromion", "acromion", "l_clavicle", 1},
    {"Axilla, Ant.", "axilla_proximal", "l_clavicle", 1},
    {"Axilla, Post.", "axilla_distal", "l_clavicle", 1},
    {"Radial Styloid", "radial_styloid", "l_forearm", 1},
    {"Olecranon", "olecranon", "l_forearm", 1},
    {"Humeral Lateral Epicn", "humeral_lateral_epicondyle", "l_upperarm", 1},
    {"Humeral Medial Epicn", "humeral_medial_epicondyle", "l_forearm", 1},
    {"Radiale", "radiale", "l_forearm", 1},
    {"Metacarpal Phal. II", "metacarpal_phalanx_2", "l_carpal", 1},
    {"Dactylion", "dactylion", "l_carpal", 1},
    {"Ulnar Styloid", "ulnar_styloid", "l_carpal", 1},
    {"Metacarpal Phal. V", "metacarpal_phalanx_5", "l_carpal", 1},
    {"Knee Crease", "knee_crease", "l_thigh", 1},
    {"Femoral Lateral Epicn", "femoral_lateral_epicondyle", "l_thigh", 1},
    {"Femoral Medial Epicn", "femoral_medial_epicondyle", "l_thigh", 1},
    {"Metatarsal Phal. V", "metatarsal_phalanx_5", "l_tarsal_proximal_phalanx_2", 1},
    {"Lateral Malleolus", "lateral_malleolus", "l_calf", 1},
    {"Medial Malleolus", "medial_malleolus", "l_calf", 1},
    {"Sphyrion", "sphyrion", "l_talus", 1},
    {"Metatarsal Phal. I", "metatarsal_phalanx_1", "l_tarsal_proximal_phalanx_2", 1},
    {"Calcaneous, Post.", "calcaneus_posterior", "l_talus", 1},
    /* In this project's data "Digit II" is the index fingertip (see shared/data/README.md). */
    {"Digit II", "carpal_distal_phalanx_2", "l_carpal", 1},
    {"Crotch", "crotch", "pelvis", 0},
};

int hkp_hanim_site_for(const char *caesar, char *site, size_t site_size, const char **segment)
{
    char side = 0;
    const char *stem = caesar;
    if (!strncmp(caesar, "Lt. ", 4)) {
        side = 'l';
        stem = caesar + 4;
    } else if (!strncmp(caesar, "Rt. ", 4)) {
        side = 'r';
        stem = caesar + 4;
    }
    static const char *const seg_names[2][12] = {
        {"l_clavicle", "l_forearm", "l_upperarm", "l_carpal", "l_thigh",
         "l_tarsal_proximal_phalanx_2", "l_calf", "l_talus", NULL},
        {"r_clavicle", "r_forearm", "r_upperarm", "r_carpal", "r_thigh",
         "r_tarsal_proximal_phalanx_2", "r_calf", "r_talus", NULL}};
    for (size_t i = 0; i < sizeof hkp_site_table / sizeof hkp_site_table[0]; i++) {
        const hkp_site_map *m = &hkp_site_table[i];
        if (strcmp(m->caesar, stem) || (m->sided && !side) || (!m->sided && side))
            continue;
        const char *seg = m->segment;
        if (side == 'r')
            for (int k = 0; seg_names[0][k]; k++)
                if (!strcmp(seg, seg_names[0][k]))
                    seg = seg_names[1][k];
        if (segment)
            *segment = seg;
        if (m->site) {
            if (side)
                snprintf(site, site_size, "%c_%s_pt", side, m->site);
            else
                snprintf(site, site_size, "%s_pt", m->site);
            return 1;
        }
        break;
    }
    if (segment && !side && strcmp(stem, "10th Rib Midspine"))
        *segment = NULL;
    /* not standard: a name made from the CAESAR one, same "_pt" convention */
    size_t o = 0;
    if (side && o + 2 < site_size) {
        site[o++] = side;
        site[o++] = '_';
    }
    int under = 1;
    for (const char *c = stem; *c && o + 4 < site_size; c++) {
        if (isalnum((unsigned char)*c)) {
            site[o++] = (char)tolower((unsigned char)*c);
            under = 0;
        } else if (!under) {
            site[o++] = '_';
            under = 1;
        }
    }
    while (o > 0 && site[o - 1] == '_')
        o--;
    snprintf(site + o, site_size - o, "_pt");
    return 0;
}
