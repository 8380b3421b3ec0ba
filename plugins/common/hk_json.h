/* A small streaming JSON writer into a growing memory buffer, for files plugins write (glTF).
 * Commas and nesting are tracked for the caller; strings are escaped; numbers that are not
 * finite are written as null. An allocation failure sets `failed` and later calls do nothing,
 * so the caller checks once at the end. */
#ifndef HK_JSON_H
#define HK_JSON_H

#include <stddef.h>

#define HKP_JSON_MAX_DEPTH 32

typedef struct hkp_json {
    char *buf;
    size_t len, cap;
    int depth;
    int failed;
    int after_key;
    unsigned char first[HKP_JSON_MAX_DEPTH + 1];
} hkp_json;

void hkp_json_init(hkp_json *j);
void hkp_json_free(hkp_json *j);
void hkp_json_begin_object(hkp_json *j);
void hkp_json_end_object(hkp_json *j);
void hkp_json_begin_array(hkp_json *j);
void hkp_json_end_array(hkp_json *j);
void hkp_json_key(hkp_json *j, const char *key);
void hkp_json_string(hkp_json *j, const char *s); /* NULL writes null */
void hkp_json_number(hkp_json *j, double v);      /* shortest of %.9g that reads back as float */
void hkp_json_double(hkp_json *j, double v);      /* %.17g: reads back as the same double */
void hkp_json_uint(hkp_json *j, unsigned long long v);
void hkp_json_bool(hkp_json *j, int v);
/* Helpers for the common "key": value pairs. */
void hkp_json_kv_string(hkp_json *j, const char *key, const char *s);
void hkp_json_kv_uint(hkp_json *j, const char *key, unsigned long long v);
void hkp_json_kv_number(hkp_json *j, const char *key, double v);

#endif
