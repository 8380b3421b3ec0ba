// holefill.liepa's core (hkp_liepa_fill) against CGAL::Polygon_mesh_processing::
// triangulate_refine_and_fair_hole, side by side in one run.
//
// Part 1, accuracy: holes of radius 2.5/5/10/20 cm around a back point (largest y at 70 % of
// the height, the subject faces -y) are cut into a truth surface (every triangle whose three
// corners lie in the ball is removed) and filled by both; deviation = distance of each new
// vertex to the truth surface (max / RMS, mm). Two truths per body:
//   - "clean": the shared ground-truth clean.ply itself (~1 cm edges: few boundary edges);
//   - "loop2": clean.ply after two Loop subdivision steps (CGAL::Subdivision_method_3), ~2.5 mm
//     edges, so a hole has about as many boundary edges as on a real scan (the project's
//     reference figures: 100 / 230 / 500 edges at 5 / 10 / 20 cm). Loop subdivision keeps the
//     truth smooth and noise-free (it converges to a C2 surface away from extraordinary
//     vertices), so the deviation measures the filler, not scan noise; the subdivided mesh is
//     both the holed input and the truth.
// To keep the per-hole cost local (and equal for both) the input is the shell of triangles
// within R + 5 cm of the centre; only the loops inside the ball are filled (ours: loops wider
// than 2R stay open; CGAL: the border cycles whose vertices all lie in the ball).
//
// Each row also gives our figures with fair_curvature toggled (on, unless HF_CURV=1 made it the
// run's setting).
//
// Part 2, whole body: scan.ply -> hkp_clean_mesh (the clean.mesh core, default parameters) ->
// every hole filled by hkp_liepa_fill (one call) and by CGAL (one call per border cycle); time,
// hole count, and the new vertices' deviation from clean.ply (includes the scan's ~0.7 mm noise).
//
// usage: bench_holefill DATA_DIR [body...]
// Environment knobs for experiments: HF_FAIR (0/1/2), HF_W (0 uniform, 1 cotangent), HF_D
// (density), HF_DP (dp_max), HF_EXACT (exact_max), HF_HOPS (delaunay_hops), HF_FIT
// (fair_iterations), HF_FTOL (fair_tolerance, mesh units), HF_CURV (fair_curvature 0/1), HF_AREA
// (fair_areas: 0 barycentric, 1 mixed) change our options; HF_DENSE_ONLY, HF_CLEAN_ONLY, HF_NO_WHOLE, HF_WHOLE_ONLY pick
// parts. HF_BINS prints (stderr) where each hole's error sits. HF_ORACLE also prints (stderr) what fairing does to the true mesh's own hole vertices
// started at their true positions: the error floor of the energy, whatever the triangulation.
// HF_XFAIR prints (stderr) our fairing (the run's options) applied to CGAL's filled patch, its
// new vertices free and started where CGAL left them: our energy on CGAL's connectivity.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>

extern "C" {
#include "hk_holefill.h"
#include "hk_io.h"
#include "hk_prep.h"
#include "hk_spatial.h"
}

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <queue>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> SM;
namespace PMP = CGAL::Polygon_mesh_processing;

// hkp_liepa_fill's outputs: one malloc'd block each, released with free()
static const hkp_mesh_alloc liepa_out = {hkp_mesh_new_malloc, nullptr};

static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Dev { double max = 0, rms = 0; size_t n = 0; };

static Dev deviation(const hkp_tri_index *ix, const std::vector<double> &pts, double scale) {
    Dev d; double s2 = 0;
    for (size_t i = 0; i < pts.size() / 3; i++) {
        hkp_closest c;
        if (!hkp_tri_index_closest(ix, &pts[3 * i], INFINITY, &c)) continue;
        d.max = std::fmax(d.max, c.distance * scale); s2 += c.distance * c.distance * scale * scale;
        d.n++;
    }
    d.rms = d.n ? std::sqrt(s2 / d.n) : 0;
    return d;
}

struct Mesh { std::vector<double> P; std::vector<uint32_t> T; };

static void loop_subdivide(Mesh &m, int steps) {
    SM sm; std::vector<SM::Vertex_index> vi(m.P.size() / 3);
    for (size_t v = 0; v < vi.size(); v++) vi[v] = sm.add_vertex(K::Point_3(m.P[3*v], m.P[3*v+1], m.P[3*v+2]));
    for (size_t f = 0; f < m.T.size() / 3; f++) sm.add_face(vi[m.T[3*f]], vi[m.T[3*f+1]], vi[m.T[3*f+2]]);
    CGAL::Subdivision_method_3::Loop_subdivision(sm, CGAL::parameters::number_of_iterations(steps));
    m.P.clear(); m.T.clear();
    for (auto v : sm.vertices()) { auto p = sm.point(v); m.P.push_back(p.x()); m.P.push_back(p.y()); m.P.push_back(p.z()); }
    for (auto f : sm.faces())
        for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) m.T.push_back((uint32_t)v.idx());
}

struct CgalRun {
    double seconds = 0, build_seconds = 0; uint32_t cycles = 0, edges = 0, failed = 0; std::vector<double> newp;
    std::vector<double> allp; std::vector<uint32_t> allt, newi; // HF_XFAIR: the filled mesh
};

// Fills the border cycles of (P, T) accepted by keep (all cycles when null) with CGAL.
template <class Keep>
static CgalRun cgal_fill(const double *P, uint32_t nv, const std::vector<uint32_t> &T, Keep keep) {
    CgalRun r;
    double tb = now();
    SM sm; std::vector<SM::Vertex_index> vi(nv);
    for (uint32_t v = 0; v < nv; v++) vi[v] = sm.add_vertex(K::Point_3(P[3*v], P[3*v+1], P[3*v+2]));
    for (size_t f = 0; f < T.size() / 3; f++)
        if (sm.add_face(vi[T[3*f]], vi[T[3*f+1]], vi[T[3*f+2]]) == SM::null_face()) r.failed++;
    std::vector<SM::Halfedge_index> starts;
    std::vector<bool> seen(sm.number_of_halfedges(), false);
    for (auto h : sm.halfedges()) {
        if (!sm.is_border(h) || seen[h.idx()]) continue;
        bool ok = true; uint32_t n = 0;
        for (auto g : CGAL::halfedges_around_face(h, sm)) {
            seen[g.idx()] = true; n++;
            ok = ok && keep(sm.target(g).idx());
        }
        if (ok) { starts.push_back(h); r.edges += n; }
    }
    r.build_seconds = now() - tb; // the halfedge structure from arrays, as ours builds its topology
    std::vector<SM::Vertex_index> newv; std::vector<SM::Face_index> newf;
    double t0 = now();
    for (auto h : starts) { PMP::triangulate_refine_and_fair_hole(sm, h, std::back_inserter(newf), std::back_inserter(newv)); r.cycles++; }
    r.seconds = now() - t0;
    for (auto v : newv) { auto p = sm.point(v); r.newp.push_back(p.x()); r.newp.push_back(p.y()); r.newp.push_back(p.z()); }
    if (getenv("HF_XFAIR")) {
        for (auto v : sm.vertices()) { auto p = sm.point(v); r.allp.push_back(p.x()); r.allp.push_back(p.y()); r.allp.push_back(p.z()); }
        for (auto f : sm.faces()) for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) r.allt.push_back((uint32_t)v.idx());
        for (auto v : newv) r.newi.push_back((uint32_t)v.idx());
    }
    return r;
}

// Edge-path (Dijkstra) distance from the vertex nearest to centre: the hole is a geodesic disk,
// so a 20 cm hole on the back is one loop and not a ball that also cuts the arms apart.
static std::vector<double> geodesic(const Mesh &m, const double centre[3]) {
    size_t nv = m.P.size() / 3;
    std::vector<std::vector<uint32_t>> adj(nv);
    for (size_t f = 0; f < m.T.size() / 3; f++)
        for (int k = 0; k < 3; k++) adj[m.T[3*f+k]].push_back(m.T[3*f+(k+1)%3]), adj[m.T[3*f+(k+1)%3]].push_back(m.T[3*f+k]);
    auto dist = [&](size_t a, size_t b) {
        double s = 0; for (int c = 0; c < 3; c++) s += (m.P[3*a+c] - m.P[3*b+c]) * (m.P[3*a+c] - m.P[3*b+c]);
        return std::sqrt(s);
    };
    size_t s0 = 0; double best = INFINITY;
    for (size_t v = 0; v < nv; v++) {
        double s = 0; for (int c = 0; c < 3; c++) s += (m.P[3*v+c] - centre[c]) * (m.P[3*v+c] - centre[c]);
        if (s < best) { best = s; s0 = v; }
    }
    std::vector<double> g(nv, INFINITY);
    typedef std::pair<double, uint32_t> QE;
    std::priority_queue<QE, std::vector<QE>, std::greater<QE>> q;
    g[s0] = 0; q.push({0, (uint32_t)s0});
    while (!q.empty()) {
        QE e = q.top(); q.pop();
        if (e.first > g[e.second]) continue;
        for (uint32_t w : adj[e.second]) {
            double d = e.first + dist(e.second, w);
            if (d < g[w]) { g[w] = d; q.push({d, w}); }
        }
    }
    return g;
}

// Where the error sits (stderr): per tenth of R (geodesic distance of the closest truth point
// from the centre), max and mean signed error (+ = outside the truth), and the worst vertex's
// offset from the centre.
static void radial_bins(const char *body, const char *truth_name, double rcm, const Mesh &m,
                        const hkp_tri_index *ix, const std::vector<double> &geo,
                        const std::vector<double> &pts, double R, double scale, const double centre[3]) {
    double bmax[10] = {0}, bsum[10] = {0}, worst = 0, wsd = 0; size_t bn[10] = {0}, wi = 0;
    for (size_t i = 0; i < pts.size() / 3; i++) {
        hkp_closest c;
        if (!hkp_tri_index_closest(ix, &pts[3 * i], INFINITY, &c)) continue;
        const uint32_t *t = &m.T[3 * (size_t)c.triangle];
        const double *a = &m.P[3 * (size_t)t[0]], *b = &m.P[3 * (size_t)t[1]], *d = &m.P[3 * (size_t)t[2]];
        double u[3], v[3], n[3], off = 0, g = 0;
        for (int k = 0; k < 3; k++) { u[k] = b[k] - a[k]; v[k] = d[k] - a[k]; }
        n[0] = u[1] * v[2] - u[2] * v[1]; n[1] = u[2] * v[0] - u[0] * v[2]; n[2] = u[0] * v[1] - u[1] * v[0];
        for (int k = 0; k < 3; k++) { off += (pts[3 * i + k] - c.point[k]) * n[k]; g += c.bary[k] * geo[t[k]]; }
        double e = c.distance * scale, sd = off >= 0 ? e : -e;
        int bin = (int)(g / R * 10); bin = bin < 0 ? 0 : bin > 9 ? 9 : bin;
        bmax[bin] = std::fmax(bmax[bin], e); bsum[bin] += sd; bn[bin]++;
        if (e > worst) { worst = e; wsd = sd; wi = i; }
    }
    std::fprintf(stderr, "bins %s %s %.1f cm: worst %+.2f mm at (%+.0f, %+.0f, %+.0f) mm from the centre; r/R max/mean:", body,
                 truth_name, rcm, wsd, (pts[3 * wi] - centre[0]) * scale, (pts[3 * wi + 1] - centre[1]) * scale,
                 (pts[3 * wi + 2] - centre[2]) * scale);
    for (int bin = 0; bin < 10; bin++)
        if (bn[bin]) std::fprintf(stderr, " %.2f: %.1f/%+.1f", (bin + 0.5) / 10, bmax[bin], bsum[bin] / bn[bin]);
    std::fprintf(stderr, "\n");
}

static int accuracy(const char *body, const char *truth_name, const Mesh &m, double scale,
                    const double centre[3]) {
    uint32_t nv = (uint32_t)(m.P.size() / 3), nt = (uint32_t)(m.T.size() / 3);
    const double *P = m.P.data();
    hkp_tri_index *ix = hkp_tri_index_build(P, nv, m.T.data(), nt);
    if (!ix) return 1;
    std::vector<double> geo = geodesic(m, centre);
    for (double rcm : {2.5, 5.0, 10.0, 20.0}) {
        double R = rcm / 100.0 * 1000.0 / scale, Ro = R + 5.0 / 100.0 * 1000.0 / scale;
        std::vector<uint32_t> tris;
        for (uint32_t f = 0; f < nt; f++) {
            bool in = true, near = true;
            for (int k = 0; k < 3; k++) {
                double d = geo[m.T[3*f+k]];
                in = in && d < R; near = near && d < Ro;
            }
            if (near && !in) for (int k = 0; k < 3; k++) tris.push_back(m.T[3*f+k]);
        }
        hk_mesh hm = {sizeof(hk_mesh), 0, nv, (uint32_t)(tris.size() / 3), const_cast<double *>(P), nullptr, nullptr, tris.data()};
        hkp_liepa_opts o; hkp_liepa_opts_default(&o); o.island_fraction = 0;
        std::vector<uint8_t> mask(nv);
        for (uint32_t v = 0; v < nv; v++) mask[v] = geo[v] < R;
        o.fill_mask = mask.data();
        if (getenv("HF_FAIR")) o.fairing = (hkp_fair_mode)atoi(getenv("HF_FAIR"));
        if (getenv("HF_W")) o.weights = (hkp_weight_mode)atoi(getenv("HF_W"));
        if (getenv("HF_D")) o.density = atof(getenv("HF_D"));
        if (getenv("HF_DP")) o.dp_max = (uint32_t)atoi(getenv("HF_DP"));
        if (getenv("HF_EXACT")) o.exact_max = (uint32_t)atoi(getenv("HF_EXACT"));
    if (getenv("HF_HOPS")) o.delaunay_hops = (uint32_t)atoi(getenv("HF_HOPS"));
    if (getenv("HF_FIT")) o.fair_iterations = (uint32_t)atoi(getenv("HF_FIT"));
    if (getenv("HF_FTOL")) o.fair_tolerance = atof(getenv("HF_FTOL"));
        if (getenv("HF_CURV")) o.fair_curvature = atoi(getenv("HF_CURV"));
        if (getenv("HF_AREA")) o.fair_areas = (hkp_area_mode)atoi(getenv("HF_AREA"));
        hk_mesh *out = nullptr; hkp_liepa_stats st; hkp_diag err = {{0}, NULL, NULL};
        double t0 = now();
        if (hkp_liepa_fill(&hm, &o, &liepa_out, &out, nullptr, &st, &err)) { std::fprintf(stderr, "%s\n", err.err); return 1; }
        double th = now() - t0;
        std::vector<double> hp(out->positions + 3 * (size_t)st.first_new_vertex, out->positions + 3 * (size_t)out->vertex_count);
        Dev dh = deviation(ix, hp, scale);
        if (getenv("HF_BINS")) radial_bins(body, truth_name, rcm, m, ix, geo, hp, R, scale, centre);
        free(out);
        // the same options with fair_curvature toggled, for the option's column
        o.fair_curvature = !o.fair_curvature;
        hkp_liepa_stats st2;
        if (hkp_liepa_fill(&hm, &o, &liepa_out, &out, nullptr, &st2, &err)) { std::fprintf(stderr, "%s\n", err.err); return 1; }
        std::vector<double> hp2(out->positions + 3 * (size_t)st2.first_new_vertex, out->positions + 3 * (size_t)out->vertex_count);
        Dev dh2 = deviation(ix, hp2, scale);
        free(out);
        if (getenv("HF_ORACLE")) {
            // The hole's true vertices, faired from their true positions on the true mesh: what
            // the energy itself does to the truth, free of triangulation and refinement.
            std::vector<double> Q(m.P);
            std::vector<uint32_t> sub;
            for (uint32_t f = 0; f < nt; f++) {
                bool near = true;
                for (int k = 0; k < 3; k++) near = near && geo[m.T[3*f+k]] < Ro;
                if (near) for (int k = 0; k < 3; k++) sub.push_back(m.T[3*f+k]);
            }
            for (int curv = 0; curv <= 1; curv++) {
                Q = m.P;
                hkp_fair_params fp = {o.fairing, o.weights, o.fair_iterations, 0, curv, o.fair_areas};
                if (hkp_fair_vertices_ex(Q.data(), nv, sub.data(), (uint32_t)(sub.size() / 3), mask.data(), &fp, nullptr, &err)) { std::fprintf(stderr, "%s\n", err.err); return 1; }
                std::vector<double> qp;
                for (uint32_t v = 0; v < nv; v++) if (mask[v]) for (int k = 0; k < 3; k++) qp.push_back(Q[3*v+k]);
                Dev dq = deviation(ix, qp, scale);
                std::fprintf(stderr, "oracle %s %s %.1f cm (true mesh faired from the truth, fair_curvature %d): max %.2f / RMS %.2f mm\n", body, truth_name, rcm, curv, dq.max, dq.rms);
            }
        }
        CgalRun cr = cgal_fill(P, nv, tris, [&](uint32_t v) { return geo[v] < R; });
        Dev dc = deviation(ix, cr.newp, scale);
        if (getenv("HF_XFAIR")) {
            // CGAL's connectivity, our energy: which of the two makes a difference
            uint32_t xv = (uint32_t)(cr.allp.size() / 3);
            std::vector<uint8_t> fm(xv, 0);
            for (uint32_t v : cr.newi) fm[v] = 1;
            hkp_fair_params fp = {o.fairing, o.weights, o.fair_iterations, 0, 0, o.fair_areas};
            std::vector<double> X = cr.allp;
            if (hkp_fair_vertices_ex(X.data(), xv, cr.allt.data(), (uint32_t)(cr.allt.size() / 3), fm.data(), &fp, nullptr, &err)) { std::fprintf(stderr, "%s\n", err.err); return 1; }
            std::vector<double> xp;
            for (uint32_t v : cr.newi) for (int k = 0; k < 3; k++) xp.push_back(X[3*v+k]);
            Dev dx = deviation(ix, xp, scale);
            std::fprintf(stderr, "xfair %s %s %.1f cm: our fairing on CGAL's patch %.2f / %.2f (CGAL %.2f / %.2f, ours %.2f / %.2f)\n", body, truth_name, rcm, dx.max, dx.rms, dc.max, dc.rms, dh.max, dh.rms);
        }
        std::printf("| %s | %s | %.1f cm | %u / %u | %u | %u / %zu | %.3f | %.2f / %.2f | %.2f / %.2f | %.3f | %.2f / %.2f |\n",
                    body, truth_name, rcm, st.holes_filled, cr.cycles, cr.edges, st.new_vertices,
                    cr.newp.size() / 3, th, dh.max, dh.rms, dh2.max, dh2.rms, cr.seconds, dc.max, dc.rms);
        std::fflush(stdout);
    }
    hkp_tri_index_free(ix);
    return 0;
}

struct WholeRow { std::string body; uint32_t faces, loops, maxloop; double th, tc, tcb; Dev dh, dc; uint32_t hleft, cfailed; };

static int whole_body(const std::string &dir, const std::string &b, const hkp_tri_index *truth, double scale, WholeRow &row) {
    std::string path = dir + "/bodies/" + b + "/scan.ply";
    hkp_ply_read_opts po = {0, 0}; hk_mesh *im; hkp_io_read_info im_info; hkp_diag dg = {};
    if (hkp_ply_read_file(path.c_str(), &po, &hkp_mesh_malloc, &im, &im_info, &dg)) { std::fprintf(stderr, "%s\n", dg.err); return 1; }
    hk_mesh pin = *im; pin.flags = 0; // positions and triangles only
    hkp_clean_params cp; hkp_clean_params_default(&cp);
    hkp_mesh_alloc alloc = {hkp_mesh_new_malloc, nullptr};
    hk_mesh *pm = nullptr; hkp_clean_stats cs; hkp_diag err = {{0}, NULL, NULL};
    if (hkp_clean_mesh(&pin, &cp, &alloc, &pm, &cs, &err) != HK_OK) { std::fprintf(stderr, "%s: %s\n", path.c_str(), err.err); return 1; }
    std::free(im);
    hk_mesh hm = *pm;
    hkp_liepa_opts o; hkp_liepa_opts_default(&o); o.island_fraction = 0; // CGAL keeps islands too
    if (getenv("HF_EXACT")) o.exact_max = (uint32_t)atoi(getenv("HF_EXACT"));
    if (getenv("HF_HOPS")) o.delaunay_hops = (uint32_t)atoi(getenv("HF_HOPS"));
    if (getenv("HF_FIT")) o.fair_iterations = (uint32_t)atoi(getenv("HF_FIT"));
    if (getenv("HF_FTOL")) o.fair_tolerance = atof(getenv("HF_FTOL"));
    if (getenv("HF_CURV")) o.fair_curvature = atoi(getenv("HF_CURV"));
    if (getenv("HF_AREA")) o.fair_areas = (hkp_area_mode)atoi(getenv("HF_AREA"));
    hk_mesh *out = nullptr; hkp_liepa_stats st;
    double t0 = now();
    if (hkp_liepa_fill(&hm, &o, &liepa_out, &out, nullptr, &st, &err)) { std::fprintf(stderr, "%s\n", err.err); return 1; }
    row.th = now() - t0;
    std::fprintf(stderr, "%s whole body: topology %.3f s, triangulation %.3f, refinement %.3f, fairing %.3f (%u solves), restricted %u, fallbacks %u\n",
                 b.c_str(), st.seconds_topology, st.seconds_triangulation, st.seconds_refinement, st.seconds_fairing, st.fair_solves, st.restricted_loops, st.restricted_fallbacks);
    std::vector<double> hp(out->positions + 3 * (size_t)st.first_new_vertex, out->positions + 3 * (size_t)out->vertex_count);
    row.dh = deviation(truth, hp, scale);
    free(out);
    std::vector<uint32_t> T(pm->triangles, pm->triangles + 3 * (size_t)pm->triangle_count);
    CgalRun cr = cgal_fill(pm->positions, pm->vertex_count, T, [](uint32_t) { return true; });
    row.tc = cr.seconds; row.tcb = cr.build_seconds; row.dc = deviation(truth, cr.newp, scale);
    row.body = b; row.faces = pm->triangle_count; row.loops = st.holes_filled; row.maxloop = st.max_patch_edges;
    row.hleft = st.holes_left; row.cfailed = cr.cycles;
    free(pm);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 2) { std::fprintf(stderr, "usage: %s DATA_DIR [body...]\n", argv[0]); return 2; }
    std::vector<std::string> bodies;
    for (int i = 2; i < argc; i++) bodies.push_back(argv[i]);
    if (bodies.empty()) bodies = {"avg_female", "avg_male", "heavy_male"};
    std::printf("| body | truth | hole radius | loops filled (ours / CGAL) | boundary edges | new vertices (ours / CGAL) | hanimkit time s | hanimkit max / RMS mm | hanimkit, fair_curvature toggled, max / RMS mm | CGAL time s | CGAL max / RMS mm |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<WholeRow> rows;
    for (auto &b : bodies) {
        std::string path = std::string(argv[1]) + "/bodies/" + b + "/clean.ply";
        hkp_ply_read_opts po = {0, 0}; hk_mesh *im; hkp_io_read_info im_info; hkp_diag dg = {};
        if (hkp_ply_read_file(path.c_str(), &po, &hkp_mesh_malloc, &im, &im_info, &dg)) { std::fprintf(stderr, "%s\n", dg.err); return 1; }
        double scale = std::string(im_info.units) == "mm" ? 1.0 : 1000.0; // to mm
        Mesh m;
        m.P.assign(im->positions, im->positions + 3 * (size_t)im->vertex_count);
        m.T.assign(im->triangles, im->triangles + 3 * (size_t)im->triangle_count);
        uint32_t nv = im->vertex_count;
        const double *P = m.P.data();
        double zlo = INFINITY, zhi = -INFINITY;
        for (uint32_t v = 0; v < nv; v++) { zlo = std::fmin(zlo, P[3*v+2]); zhi = std::fmax(zhi, P[3*v+2]); }
        double zc = zlo + 0.7 * (zhi - zlo), best = -INFINITY; uint32_t bv = 0;
        for (uint32_t v = 0; v < nv; v++)
            if (std::fabs(P[3*v+2] - zc) < 0.02 * (zhi - zlo) && std::fabs(P[3*v]) < 0.05 * (zhi - zlo) && P[3*v+1] > best) { best = P[3*v+1]; bv = v; }
        double centre[3] = {P[3*bv], P[3*bv+1], P[3*bv+2]};
        bool whole_only = getenv("HF_WHOLE_ONLY") != nullptr;
        if (!whole_only && !getenv("HF_DENSE_ONLY") && accuracy(b.c_str(), "clean", m, scale, centre)) return 1;
        if (!whole_only && !getenv("HF_CLEAN_ONLY")) {
            Mesh d = m;
            loop_subdivide(d, 2);
            if (accuracy(b.c_str(), "loop2", d, scale, centre)) return 1;
        }
        hkp_tri_index *ix = hkp_tri_index_build(m.P.data(), nv, m.T.data(), (uint32_t)(m.T.size() / 3));
        WholeRow row;
        if (getenv("HF_NO_WHOLE")) { hkp_tri_index_free(ix); std::free(im); continue; }
        if (!ix || whole_body(argv[1], b, ix, scale, row)) return 1;
        rows.push_back(row);
        hkp_tri_index_free(ix);
        std::free(im);
    }
    std::printf("\nWhole body: scan.ply after hk_clean_mesh, every hole filled (ours: one hk_liepa_fill call; CGAL: one call per border cycle); deviation of the new vertices from clean.ply (includes scan noise).\n\n");
    std::printf("| body | faces after clean | holes ours / CGAL | largest loop (edges) | hanimkit time s (whole call) | hanimkit max / RMS mm | CGAL time s: fills / + Surface_mesh build | CGAL max / RMS mm |\n|---|---|---|---|---|---|---|---|\n");
    for (auto &r : rows)
        std::printf("| %s | %u | %u / %u | %u | %.2f | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f |\n", r.body.c_str(), r.faces,
                    r.loops, r.cfailed, r.maxloop, r.th, r.dh.max, r.dh.rms, r.tc, r.tc + r.tcb, r.dc.max, r.dc.rms);
    return 0;
}
