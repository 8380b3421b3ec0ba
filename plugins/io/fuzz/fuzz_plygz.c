/* libFuzzer target: the gzip path of the PLY reader (hkp_ply_read_file -> hkp_io_slurp -> zlib).
 * An input that starts with the gzip magic is read as it is (corrupt, truncated or bomb-like
 * streams); any other input is gzip-compressed first, so mutations of a PLY reach the parser
 * through a valid stream. The bytes go through a memfd so the file path is the real one. */
#define _GNU_SOURCE
#include "fuzz_check.h"
#include "hk_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>
#include <zlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static uint8_t *gzip_bytes(const uint8_t *data, size_t size, size_t *out_size)
{
    z_stream z;
    memset(&z, 0, sizeof z);
    if (deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        return NULL;
    size_t cap = deflateBound(&z, (uLong)size) + 32;
    uint8_t *out = malloc(cap);
    if (!out) {
        deflateEnd(&z);
        return NULL;
    }
    z.next_in = (Bytef *)data;
    z.avail_in = (uInt)size;
    z.next_out = out;
    z.avail_out = (uInt)cap;
    int rc = deflate(&z, Z_FINISH);
    *out_size = z.total_out;
    deflateEnd(&z);
    if (rc != Z_STREAM_END) {
        free(out);
        return NULL;
    }
    return out;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    int gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
    size_t n = size;
    uint8_t *bytes = gz ? NULL : gzip_bytes(data, size, &n);
    if (!gz && !bytes)
        return 0;
    int fd = memfd_create("fuzz.ply.gz", 0);
    if (fd < 0)
        abort();
    const uint8_t *p = gz ? data : bytes;
    size_t done = 0;
    while (done < n) {
        ssize_t w = write(fd, p + done, n - done);
        if (w <= 0)
            abort();
        done += (size_t)w;
    }
    char path[64];
    snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
    hkp_ply_read_opts o = {1, 1};
    hk_mesh *m;
    hkp_diag d = {{0}, NULL, NULL};
    fuzz_check_mesh(hkp_ply_read_file(path, &o, &hkp_mesh_malloc, &m, NULL, &d), m, &d);
    close(fd);
    free(bytes);
    return 0;
}
