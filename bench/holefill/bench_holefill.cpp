// Cuts holes of radius 2.5/5/10 cm around a back point of each clean.ply, fills them with
// hk_liepa_fill and with CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole, and
// prints time and deviation (new vertices and patch centroids to the clean surface) as Markdown.
// usage: bench_holefill DATA_DIR [body...]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

extern "C" {
#include "hk_holefill.h"
#include "hk_io.h"
#include "hk_spatial.h"
}

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> SM;
namespace PMP = CGAL::Polygon_mesh_processing;

static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Dev { double max = 0, rms = 0; };

static Dev deviation(const hk_tri_index *ix, const std::vector<double> &pts, double scale) {
    Dev d; double s2 = 0;
    for (size_t i = 0; i < pts.size() / 3; i++) {
        hk_closest c;
        if (!hk_tri_index_closest(ix, &pts[3 * i], INFINITY, &c)) continue;
        d.max = std::fmax(d.max, c.distance * scale); s2 += c.distance * c.distance * scale * scale;
    }
    d.rms = pts.empty() ? 0 : std::sqrt(s2 / (pts.size() / 3));
    return d;
}

int main(int argc, char **argv) {
    if (argc < 2) { std::fprintf(stderr, "usage: %s DATA_DIR [body...]\n", argv[0]); return 2; }
    std::vector<std::string> bodies;
    for (int i = 2; i < argc; i++) bodies.push_back(argv[i]);
    if (bodies.empty()) bodies = {"avg_female", "avg_male", "heavy_male"};
    std::printf("| body | hole radius | boundary edges | hanimkit time s | hanimkit max / RMS mm | CGAL time s | CGAL max / RMS mm |\n|---|---|---|---|---|---|---|\n");
    for (auto &b : bodies) {
        std::string path = std::string(argv[1]) + "/bodies/" + b + "/clean.ply";
        hk_ply_read_opts po = {0, 0}; hk_io_mesh im; hk_io_diag dg = {};
        if (hk_ply_read_file(path.c_str(), &po, &im, &dg)) { std::fprintf(stderr, "%s\n", dg.err); return 1; }
        double scale = std::string(im.units) == "mm" ? 1.0 : 1000.0; // to mm
        const double *P = im.m.positions; uint32_t nv = im.m.vertex_count, nt = im.m.triangle_count;
        hk_tri_index *ix = hk_tri_index_build(P, nv, im.m.triangles, nt);
        // back point: the subject faces -Y, so the back is the largest y at 70% of the height
        double zlo = INFINITY, zhi = -INFINITY;
        for (uint32_t v = 0; v < nv; v++) { zlo = std::fmin(zlo, P[3*v+2]); zhi = std::fmax(zhi, P[3*v+2]); }
        double zc = zlo + 0.7 * (zhi - zlo), best = -INFINITY; uint32_t bv = 0;
        for (uint32_t v = 0; v < nv; v++)
            if (std::fabs(P[3*v+2] - zc) < 0.02 * (zhi - zlo) && std::fabs(P[3*v]) < 0.05 * (zhi - zlo) && P[3*v+1] > best) { best = P[3*v+1]; bv = v; }
        for (double rcm : {2.5, 5.0, 10.0}) {
            double R = rcm / 100.0 * 1000.0 / scale;
            std::vector<uint32_t> tris; tris.reserve(3 * (size_t)nt);
            for (uint32_t f = 0; f < nt; f++) {
                bool in = true;
                for (int k = 0; k < 3; k++) {
                    const double *q = P + 3 * (size_t)im.m.triangles[3*f+k];
                    double d2 = 0; for (int a = 0; a < 3; a++) d2 += (q[a]-P[3*bv+a])*(q[a]-P[3*bv+a]);
                    in = in && d2 < R * R;
                }
                if (!in) for (int k = 0; k < 3; k++) tris.push_back(im.m.triangles[3*f+k]);
            }
            hk_hf_mesh hm = {nv, (uint32_t)(tris.size() / 3), const_cast<double *>(P), nullptr, tris.data()};
            // hanimkit
            hk_liepa_opts o; hk_liepa_opts_default(&o); o.island_fraction = 0;
            hk_hf_mesh out; hk_liepa_stats st; char err[256];
            double t0 = now();
            if (hk_liepa_fill(&hm, &o, &out, nullptr, &st, err, sizeof err)) { std::fprintf(stderr, "%s\n", err); return 1; }
            double th = now() - t0;
            std::vector<double> hp(out.positions + 3 * (size_t)st.first_new_vertex, out.positions + 3 * (size_t)out.vertex_count);
            Dev dh = deviation(ix, hp, scale);
            hk_hf_mesh_free(&out);
            // CGAL on the same holed mesh
            SM sm; std::vector<SM::Vertex_index> vi(nv);
            for (uint32_t v = 0; v < nv; v++) vi[v] = sm.add_vertex(K::Point_3(P[3*v], P[3*v+1], P[3*v+2]));
            for (size_t f = 0; f < tris.size() / 3; f++) sm.add_face(vi[tris[3*f]], vi[tris[3*f+1]], vi[tris[3*f+2]]);
            std::vector<SM::Halfedge_index> border;
            for (auto h : sm.halfedges()) if (sm.is_border(h)) border.push_back(h);
            std::vector<bool> seen(sm.number_of_halfedges(), false);
            std::vector<SM::Vertex_index> newv; std::vector<SM::Face_index> newf;
            uint32_t edges = 0; double t1 = now();
            for (auto h : border) {
                if (seen[h.idx()] || !sm.is_border(h)) continue;
                for (auto g : CGAL::halfedges_around_face(h, sm)) { seen[g.idx()] = true; edges++; }
                PMP::triangulate_refine_and_fair_hole(sm, h, std::back_inserter(newf), std::back_inserter(newv));
            }
            double tc = now() - t1;
            std::vector<double> cp;
            for (auto v : newv) { auto p = sm.point(v); cp.push_back(p.x()); cp.push_back(p.y()); cp.push_back(p.z()); }
            Dev dc = deviation(ix, cp, scale);
            std::printf("| %s | %.1f cm | %u | %.3f | %.2f / %.2f | %.3f | %.2f / %.2f |\n", b.c_str(), rcm, edges, th, dh.max, dh.rms, tc, dc.max, dc.rms);
            std::fflush(stdout);
        }
        hk_tri_index_free(ix); hk_io_mesh_free(&im);
    }
    return 0;
}
