/* A JSON file, gzip'd or not, read with the io core's hkp_io_slurp and parsed with
 * plugins/common/hkp_json (metrics.weights_reference and metrics.deform_reference read
 * MakeHuman's rig and weights this way). */
#ifndef HKP_METRICS_JSON_H
#define HKP_METRICS_JSON_H

#include "hkp_json.h"

#include <hanimkit/hanimkit_plugin.h>

#include <stddef.h>

/* The options naming the body's clean.ply and MakeHuman's weights and rig (both stages). */
#define HKP_MAKEHUMAN_FILE_OPTIONS                                                             \
    HK_OPTION_PATH("clean", NULL,                                                              \
                   "the body's clean.ply (once subdivided MakeHuman mesh, the scan's frame)"), \
        HK_OPTION_PATH("weights", NULL, "MakeHuman skin_weights.json(.gz) of the base mesh"),  \
        HK_OPTION_STRING("rig", "",                                                            \
                         "MakeHuman rig default_mhskel_joints.json(.gz); empty: the file of "  \
                         "that name beside weights"),

/* 0, or -1 with err naming the file (unreadable, bad gzip, bad JSON); doc is zeroed first. */
int hkp_metrics_json_file(const char *path, hkp_json_doc *doc, char *err, size_t n);

#endif
