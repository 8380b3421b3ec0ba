/* hk_view.h - the self-contained viewer page of `hanimkit view` (host/viewer/view.html and
 * view.js with three.js, the .glb and segment.planes' rules inlined). A function, so other
 * verbs (e.g. a gallery of many bodies) write one page per body the same way. */
#ifndef HK_VIEW_H
#define HK_VIEW_H

typedef struct hk_view_page {
    const char *glb_path;   /* export.gltf's .glb (required) */
    const char *rules_path; /* segment.planes' write_rules JSON, or NULL: no plane editor */
    const char *three_dir;  /* the npm package `three`, or NULL: hk_view_find_three(NULL) */
    const char *title;      /* the page's title (NULL: "hanimkit body") */
    const char *out_path;   /* the page; written atomically */
} hk_view_page;

/* Writes the page. Returns 0, or -1 with *err (malloc'd) naming the file and the problem. */
int hk_view_write(const hk_view_page *p, char **err);

/* A line that changes whenever the page hk_view_write would write changes: the size and mtime
 * of the .glb, the rules and three's package.json, the three.js folder, the title and a hash of
 * the compiled-in viewer. A caller writing many pages (hanimkit library) keeps it beside each
 * page and rewrites only the pages whose stamp differs. Malloc'd. */
char *hk_view_stamp(const hk_view_page *p, const char *three_dir);

/* The three.js package folder: `given` when set, else $HANIMKIT_THREE, else the installed
 * copy (<datadir>/hanimkit/three), else the source tree's host/viewer/node_modules/three
 * (scripts/setup-node.sh). NULL when none holds the files the page needs; *tried (malloc'd)
 * lists the folders looked at. */
char *hk_view_find_three(const char *given, char **tried);

#endif
