/* See metrics_json.h. */
#include "metrics_json.h"

#include "hk_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int hkp_metrics_json_file(const char *path, hkp_json_doc *doc, char *err, size_t n)
{
    uint8_t *data = NULL;
    size_t size = 0;
    hkp_diag dg;
    memset(&dg, 0, sizeof dg);
    memset(doc, 0, sizeof *doc);
    if (hkp_io_slurp(path, &data, &size, &dg)) {
        snprintf(err, n, "%s", dg.err);
        return -1;
    }
    char e[256];
    int rc = hkp_json_parse((const char *)data, size, doc, e, sizeof e);
    free(data);
    if (rc)
        snprintf(err, n, "%s: %s", path, e);
    return rc;
}
