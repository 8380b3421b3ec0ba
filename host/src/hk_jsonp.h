/* hk_jsonp.h - reading JSON back (run reports and batch summaries). */
#ifndef HK_JSONP_H
#define HK_JSONP_H

#include <stddef.h>

typedef enum { HK_JV_NULL, HK_JV_BOOL, HK_JV_NUMBER, HK_JV_STRING, HK_JV_ARRAY, HK_JV_OBJECT } hk_jv_type;

typedef struct hk_jv {
    hk_jv_type type;
    double num;
    char *str;
    struct hk_jv **items; /* arrays and objects */
    char **keys;          /* objects */
    size_t count, cap;
} hk_jv;

hk_jv *hk_jv_parse(const char *text, char **err);
void hk_jv_free(hk_jv *v);
const hk_jv *hk_jv_get(const hk_jv *obj, const char *key);
const char *hk_jv_str(const hk_jv *v);
double hk_jv_num(const hk_jv *v, double fallback);

#endif
