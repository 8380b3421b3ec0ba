/* Triangle-mesh topology in compact CSR arrays: vertex->triangle incidence, an undirected edge
 * table with the triangles of every edge, triangle neighbours, boundary loops, connected
 * components, non-manifold edges and (bow-tie) vertices, Euler characteristic and genus.
 *
 * Everything is built from (vertex_count, triangles) with a handful of big allocations (no
 * per-element malloc) and is deterministic: ids follow the triangle order of the input.
 *
 * Conventions: triangle t has corners tris[3t+0..2]; its edge k (k = 0, 1, 2) runs from corner k
 * to corner (k+1)%3, so the "half-edge" (t,k) is directed as the triangle is wound. */
#ifndef HK_MESH_TOPO_H
#define HK_MESH_TOPO_H

#include <stddef.h>
#include <stdint.h>

#define HK_TOPO_NONE UINT32_MAX

/* ---- open-addressing hash map uint64 -> uint32 ------------------------------------------- */
/* Linear probing, power-of-two capacity, no deletion. Iteration order (slot order) depends only
 * on the inserted keys, and callers that need insertion order keep their own arrays (as the
 * edge table does), so results never depend on addresses or timing. */
typedef struct hkp_u64map {
    uint64_t *keys;   /* capacity; UINT64_MAX marks an empty slot (so that key is not allowed) */
    uint32_t *values; /* capacity */
    uint32_t capacity, count;
} hkp_u64map;

/* Room for at least expected_count keys at <= 50% load. Returns 0 on success, -1 on no memory. */
int hkp_u64map_init(hkp_u64map *m, size_t expected_count);
void hkp_u64map_free(hkp_u64map *m);
/* Value of key, or HK_TOPO_NONE. */
uint32_t hkp_u64map_get(const hkp_u64map *m, uint64_t key);
/* Inserts key->value unless key exists; returns the value now stored (the old one if it
 * existed). Returns HK_TOPO_NONE when the map is full (init with a larger count). */
uint32_t hkp_u64map_put(hkp_u64map *m, uint64_t key, uint32_t value);

/* ---- union-find over uint32 ids --------------------------------------------------------- */
/* par[i] = i initially. Path halving; the smaller root wins, so a root is its set's lowest id
 * and labellings do not depend on the order of the unions. */
static inline uint32_t hkp_uf_find(uint32_t *par, uint32_t x)
{
    while (par[x] != x) {
        par[x] = par[par[x]];
        x = par[x];
    }
    return x;
}

static inline void hkp_uf_union(uint32_t *par, uint32_t a, uint32_t b)
{
    a = hkp_uf_find(par, a);
    b = hkp_uf_find(par, b);
    if (a < b)
        par[b] = a;
    else if (b < a)
        par[a] = b;
}

/* ---- the topology ------------------------------------------------------------------------ */
enum {
    HK_EDGE_BOUNDARY = 1u << 0,     /* exactly one triangle */
    HK_EDGE_NONMANIFOLD = 1u << 1,  /* more than two triangles */
    HK_EDGE_INCONSISTENT = 1u << 2, /* two triangles that run the edge in the same direction */
};

typedef struct hkp_mesh_topo {
    uint32_t vertex_count, triangle_count, edge_count;
    const uint32_t *tris; /* borrowed: 3 * triangle_count, must outlive the topology */

    /* vertex v is a corner of triangles vt_tri[vt_offset[v] .. vt_offset[v+1]), ascending. */
    uint32_t *vt_offset; /* vertex_count + 1 */
    uint32_t *vt_tri;    /* 3 * triangle_count */

    /* edge e joins edge_v[2e] < edge_v[2e+1]; edge ids in order of first use by a triangle. */
    uint32_t *edge_v; /* 2 * edge_count */
    /* triangles of edge e: et_tri[et_offset[e] .. et_offset[e+1]), ascending triangle id. */
    uint32_t *et_offset; /* edge_count + 1 */
    uint32_t *et_tri;    /* 3 * triangle_count */
    uint8_t *edge_flags; /* edge_count, HK_EDGE_* */

    uint32_t *tri_edge; /* 3 * triangle_count: edge id of edge k of triangle t */
    /* The triangle across edge k of t when that edge has exactly two triangles, else
     * HK_TOPO_NONE (boundary or non-manifold). Inconsistent pairs are neighbours too. */
    uint32_t *tri_nbr; /* 3 * triangle_count */
} hkp_mesh_topo;

/* Builds the topology. Triangles with an index >= vertex_count make it fail (returns -1 and,
 * when bad_triangle is not NULL, sets it to that triangle); -2 on no memory; 0 on success.
 * Triangles with repeated indices are accepted (their zero-length edge is an edge (v,v)). */
int hkp_topo_build(hkp_mesh_topo *t, uint32_t vertex_count, const uint32_t *tris,
                  uint32_t triangle_count, uint32_t *bad_triangle);
void hkp_topo_free(hkp_mesh_topo *t);

static inline uint32_t hkp_topo_edge_valence(const hkp_mesh_topo *t, uint32_t e)
{
    return t->et_offset[e + 1] - t->et_offset[e];
}

/* Vertex -> edge incidence in CSR: the edges at v are edges[offset[v] .. offset[v+1]), in
 * ascending edge id (so neighbour lists are deterministic); the neighbour across edge e is
 * edge_v[2e] + edge_v[2e+1] - v. Zero-length edges (v,v) are left out. Both arrays are
 * malloc'd (offset: vertex_count + 1). Returns 0, or -2 on no memory (both NULL). */
int hkp_topo_vertex_edges(const hkp_mesh_topo *t, uint32_t **offset, uint32_t **edges);

/* Which edge k of triangle tri runs a->b or b->a; -1 if none. */
int hkp_topo_tri_edge_index(const hkp_mesh_topo *t, uint32_t tri, uint32_t a, uint32_t b);

/* ---- boundary loops ---------------------------------------------------------------------- */
/* Ordered loops of boundary edges, each walked in the direction of its triangles' winding. At a
 * pinched vertex (several boundary fans meet) the walk turns around the vertex through its own
 * fan, so a loop may legitimately pass one vertex twice. Loops are reported from the boundary
 * edge with the lowest id; a loop that cannot be closed (non-manifold surroundings) is still
 * reported, with closed = 0. */
typedef struct hkp_topo_loops {
    uint32_t count;
    uint32_t *offset;   /* count + 1 */
    uint32_t *vertices; /* loop i: vertices[offset[i] .. offset[i+1]), first not repeated */
    uint32_t *edges;    /* same layout: edges[j] joins vertices[j] and the next vertex */
    uint8_t *closed;    /* count */
} hkp_topo_loops;

int hkp_topo_boundary_loops(const hkp_mesh_topo *t, hkp_topo_loops *loops); /* 0, or -2 no mem */
void hkp_topo_loops_free(hkp_topo_loops *loops);

/* ---- components -------------------------------------------------------------------------- */
typedef enum hkp_topo_connectivity {
    HK_TOPO_BY_EDGE = 0,   /* triangles sharing an edge (any edge, manifold or not) */
    HK_TOPO_BY_VERTEX = 1, /* triangles sharing a vertex */
} hkp_topo_connectivity;

/* Labels every triangle with its component, numbered 0.. in order of each component's lowest
 * triangle id. tri_component has triangle_count entries. Returns the component count, or
 * HK_TOPO_NONE on no memory. */
uint32_t hkp_topo_components(const hkp_mesh_topo *t, hkp_topo_connectivity mode,
                            uint32_t *tri_component);

typedef struct hkp_topo_component {
    uint32_t triangles, vertices, edges, boundary_edges, boundary_loops;
    uint32_t nonmanifold_edges;
    int64_t euler;  /* V - E + F */
    int64_t genus;  /* (2 - euler - boundary_loops) / 2, meaningful for manifold components */
    double area;    /* when positions were given, else 0 */
    uint32_t first_triangle;
} hkp_topo_component;

/* Per-component statistics for a labelling from hkp_topo_components (edge mode: each edge lies in
 * one component; vertex mode counts an edge in the component of its first triangle). loops may
 * be NULL (boundary_loops then 0 and genus computed as if closed); positions may be NULL.
 * out has component_count entries. Returns 0, or -2 on no memory. */
int hkp_topo_component_stats(const hkp_mesh_topo *t, const uint32_t *tri_component,
                            uint32_t component_count, const hkp_topo_loops *loops,
                            const double *positions, hkp_topo_component *out);

/* ---- non-manifold vertices --------------------------------------------------------------- */
/* Splits the triangles around v into fans: triangles connected through edges incident to v.
 * fan_of[k] receives the fan (0.., numbered by first appearance in v's ascending triangle list)
 * of the k-th triangle of v (vt_tri[vt_offset[v] + k]). scratch needs as many entries as v has
 * triangles. Returns the number of fans (0 for an unreferenced vertex). */
uint32_t hkp_topo_vertex_fans(const hkp_mesh_topo *t, uint32_t v, uint32_t *fan_of,
                             uint32_t *scratch);
/* Marks (flags[v] = 1) every vertex with more than one fan (a bow-tie: the surface pinches
 * there), flags may be NULL. Returns the count, or HK_TOPO_NONE on no memory. */
uint32_t hkp_topo_nonmanifold_vertices(const hkp_mesh_topo *t, uint8_t *flags);

/* ---- summary ----------------------------------------------------------------------------- */
typedef struct hkp_topo_summary {
    uint32_t vertices, referenced_vertices, triangles, edges;
    uint32_t boundary_edges, nonmanifold_edges, inconsistent_edges, nonmanifold_vertices;
    uint32_t degenerate_triangles; /* repeated corner index */
    uint32_t boundary_loops, components_by_edge, components_by_vertex;
    int64_t euler; /* V(referenced) - E + F over the whole mesh */
    int edge_manifold;   /* no non-manifold edge */
    int oriented;        /* no inconsistent edge */
    int closed;          /* no boundary edge */
} hkp_topo_summary;

int hkp_topo_summarize(const hkp_mesh_topo *t, hkp_topo_summary *s); /* 0, or -2 on no memory */

#endif
