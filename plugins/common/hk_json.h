/* A small streaming JSON writer into a growing memory buffer, for files plugins write (glTF).
 * Commas and nesting are tracked for the caller; strings are escaped; numbers that are not
 * finite are written as null. An allocation failure sets `failed` and later calls do nothing,
 * so the caller checks once at the end. */
#ifndef HK_JSON_H
#define HK_JSON_H

#include <stddef.h>

#define HKP_JSON_MAX_DEPTH 32

typedef struct hkp_jsonw {
    char *buf;
    size_t len, cap;
    int depth;
    int failed;
    int after_key;
    unsigned char first[HKP_JSON_MAX_DEPTH + 1];
} hkp_jsonw;

void hkp_jsonw_init(hkp_jsonw *j);
void hkp_jsonw_free(hkp_jsonw *j);
void hkp_jsonw_begin_object(hkp_jsonw *j);
void hkp_jsonw_end_object(hkp_jsonw *j);
void hkp_jsonw_begin_array(hkp_jsonw *j);
void hkp_jsonw_end_array(hkp_jsonw *j);
void hkp_jsonw_key(hkp_jsonw *j, const char *key);
void hkp_jsonw_string(hkp_jsonw *j, const char *s); /* NULL writes null */
void hkp_jsonw_number(hkp_jsonw *j, double v);      /* shortest of %.9g that reads back as float */
void hkp_jsonw_double(hkp_jsonw *j, double v);      /* %.17g: reads back as the same double */
void hkp_jsonw_uint(hkp_jsonw *j, unsigned long long v);
void hkp_jsonw_bool(hkp_jsonw *j, int v);
/* Helpers for the common "key": value pairs. */
void hkp_jsonw_kv_string(hkp_jsonw *j, const char *key, const char *s);
void hkp_jsonw_kv_uint(hkp_jsonw *j, const char *key, unsigned long long v);
void hkp_jsonw_kv_number(hkp_jsonw *j, const char *key, double v);

#endif
