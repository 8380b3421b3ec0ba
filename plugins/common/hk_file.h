/* hk_file.h: the one whole-file reader of the plugins (rule and joint tables, BVH, meshes). */
#ifndef HK_FILE_H
#define HK_FILE_H

#include "hk_diag.h"

#include <stddef.h>
#include <stdint.h>

/* Reads path whole into a malloc'd buffer with a NUL appended (*size excludes it). A regular file
 * is read at its size in one go; anything else (a pipe) in growing chunks. Files larger than max
 * bytes are refused. Returns HK_OK, HK_ERR_INPUT (cannot open, too large, read error) or
 * HK_ERR_NOMEM, with diag->err starting with the path. */
hk_status hkp_read_file(const char *path, size_t max, char **data, size_t *size, hkp_diag *diag);

#endif
