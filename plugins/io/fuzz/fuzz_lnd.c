/* libFuzzer target: the CAESAR .lnd reader, the CSV/TSV landmark reader and the name matcher. */
#include "hk_caesar.h"
#include "hk_io.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    uint8_t *buf = malloc(size + 1);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    buf[size] = 0;
    hkp_io_landmarks l;
    hkp_diag d = {{0}, NULL, NULL};
    if (hkp_lnd_read_mem(buf, size, "fuzz.lnd", &l, &d) == 0) {
        if (l.count < HK_CAESAR_LANDMARK_COUNT)
            abort();
        for (uint32_t i = 0; i < l.count; i++)
            if (!memchr(l.items[i].name, 0, HK_NAME_MAX) ||
                !memchr(l.items[i].source_name, 0, HK_NAME_MAX))
                abort();
        hkp_io_landmarks_free(&l);
    } else if (!d.err[0]) {
        abort();
    }
    if (hkp_lmcsv_read_mem(buf, size, "fuzz.csv", 1.0, "m", &l, &d) == 0)
        hkp_io_landmarks_free(&l);
    /* The matcher on the first line as a name. */
    char name[256];
    size_t n = 0;
    while (n < size && n < sizeof name - 1 && buf[n] != '\n')
        n++;
    memcpy(name, buf, n);
    name[n] = 0;
    int idx = hkp_caesar_match(name);
    if (idx < -1 || idx >= HK_CAESAR_LANDMARK_COUNT)
        abort();
    free(buf);
    return 0;
}
