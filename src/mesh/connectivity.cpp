#include "mesh/connectivity.h"

#include "core/error.h"

#include <algorithm>
#include <numeric>

namespace smap {

Connectivity::Connectivity(const std::vector<Face>& faces, int vertex_count)
    : vertex_count_(vertex_count), faces_(faces) {
    build(nullptr, 0);
}

Connectivity Connectivity::build_collecting(const std::vector<Face>& faces, int vertex_count,
                                            std::vector<Problem>& problems, size_t max_problems) {
    Connectivity c;
    c.vertex_count_ = vertex_count;
    c.faces_ = faces;
    c.build(&problems, max_problems);
    return c;
}

namespace {

struct Reporter {
    std::vector<Problem>* problems;
    size_t max_problems;
    // Returns false when collection is full (the caller stops looking).
    bool operator()(smap_status status, std::string message) const {
        if (!problems) fail(status, message);
        if (problems->size() < max_problems) problems->push_back({status, std::move(message)});
        return problems->size() < max_problems;
    }
};

std::string edge_name(int a, int b) {
    return "(" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
}

std::string same_vertices_message(const Connectivity& c, int h0, int h1) {
    return "faces " + std::to_string(h0 / 3) + " and " + std::to_string(h1 / 3) + " have the same vertices (" +
           std::to_string(c.from(h0)) + ", " + std::to_string(c.to(h0)) + ", " + std::to_string(c.apex(h0)) + ")";
}

// False at the first face that the grouping of pair_halfedges cannot take.
bool check_faces(const std::vector<Face>& faces, int nv, const Reporter& report) {
    for (size_t f = 0; f < faces.size(); ++f) {
        const Face& t = faces[f];
        for (int k = 0; k < 3; ++k)
            if (t[size_t(k)] < 0 || t[size_t(k)] >= nv) {
                report(SMAP_ERROR_INDEX_OUT_OF_RANGE, "face " + std::to_string(f) + " has vertex index " +
                                                          std::to_string(t[size_t(k)]) + " outside [0, " +
                                                          std::to_string(nv) + ")");
                return false;
            }
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            report(SMAP_ERROR_DEGENERATE_FACE, "face " + std::to_string(f) + " repeats a vertex (" +
                                                   std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                                                   std::to_string(t[2]) + ")");
            return false;
        }
    }
    return true;
}

// Half-edges bucketed by their smaller endpoint (a counting sort): bucket v is
// halfedges[offset[v]] up to halfedges[offset[v + 1]].
struct HalfedgeBuckets {
    std::vector<int> offset, halfedges;
};

HalfedgeBuckets bucket_by_smaller_end(const Connectivity& c) {
    const int nh = c.halfedge_count(), nv = c.vertex_count();
    HalfedgeBuckets b;
    b.offset.assign(size_t(nv) + 1, 0);
    for (int h = 0; h < nh; ++h) ++b.offset[size_t(std::min(c.from(h), c.to(h))) + 1];
    for (int v = 0; v < nv; ++v) b.offset[size_t(v) + 1] += b.offset[size_t(v)];
    b.halfedges.assign(size_t(nh), 0);
    std::vector<int> fill(b.offset.begin(), b.offset.end() - 1);
    for (int h = 0; h < nh; ++h) b.halfedges[size_t(fill[size_t(std::min(c.from(h), c.to(h)))]++)] = h;
    return b;
}

// The tables that pairing fills: the Connectivity's own, which it reads faces from meanwhile.
struct EdgeTables {
    std::vector<int>& opposite;
    std::vector<int>& halfedge_edge;
    std::vector<int>& edge_halfedge;
};

// A face given twice (in either orientation) inside a surface puts a third face on its edges:
// name it as the duplicate it is, not as a non-manifold edge.
bool report_crowded_edge(const Connectivity& c, const Reporter& report, const int* run, const int* run_end) {
    for (const int* x = run; x != run_end; ++x)
        for (const int* y = x + 1; y != run_end; ++y)
            if (c.apex(*x) == c.apex(*y)) return report(SMAP_ERROR_DUPLICATE_FACE, same_vertices_message(c, *x, *y));
    return report(SMAP_ERROR_NON_MANIFOLD_EDGE, "non-manifold edge " + edge_name(c.from(run[0]), c.to(run[0])) +
                                                    " shared by " + std::to_string(run_end - run) + " faces");
}

// The edge of the half-edges [run, run_end), which share both endpoints; false when the
// reporter is full.
bool add_edge(const Connectivity& c, const Reporter& report, const int* run, const int* run_end, EdgeTables& t) {
    const int e = int(t.edge_halfedge.size());
    if (run_end - run == 1) {
        t.halfedge_edge[size_t(run[0])] = e;
        t.edge_halfedge.push_back(run[0]);
        return true;
    }
    if (run_end - run > 2) return report_crowded_edge(c, report, run, run_end);
    const int h0 = run[0], h1 = run[1];
    if (c.apex(h0) == c.apex(h1)) return report(SMAP_ERROR_DUPLICATE_FACE, same_vertices_message(c, h0, h1));
    if (c.from(h0) == c.from(h1))
        return report(SMAP_ERROR_INCONSISTENT_ORIENTATION,
                      "edge " + edge_name(c.from(h0), c.to(h0)) + " is traversed in the same direction by faces " +
                          std::to_string(h0 / 3) + " and " + std::to_string(h1 / 3));
    t.opposite[size_t(h0)] = h1;
    t.opposite[size_t(h1)] = h0;
    t.halfedge_edge[size_t(h0)] = t.halfedge_edge[size_t(h1)] = e;
    t.edge_halfedge.push_back(h0);
    return true;
}

// Groups each bucket of half-edges by the larger endpoint: linear time, and each group is
// exactly the faces of one edge.
void pair_halfedges(const Connectivity& c, const Reporter& report, EdgeTables t) {
    HalfedgeBuckets buckets = bucket_by_smaller_end(c);
    t.opposite.assign(size_t(c.halfedge_count()), -1);
    t.halfedge_edge.assign(size_t(c.halfedge_count()), -1);
    t.edge_halfedge.clear();
    t.edge_halfedge.reserve(size_t(c.halfedge_count()) / 2 + 16);
    bool ok = true;
    for (int v = 0; v < c.vertex_count() && ok; ++v) {
        int* begin = buckets.halfedges.data() + buckets.offset[size_t(v)];
        int* end = buckets.halfedges.data() + buckets.offset[size_t(v) + 1];
        auto larger = [&](int h) { return std::max(c.from(h), c.to(h)); };
        std::sort(begin, end, [&](int a, int b) {
            const int la = larger(a), lb = larger(b);
            return la != lb ? la < lb : a < b;
        });
        for (int* run = begin; run != end && ok;) {
            int* run_end = run + 1;
            while (run_end != end && larger(*run_end) == larger(*run)) ++run_end;
            ok = add_edge(c, report, run, run_end, t);
            run = run_end;
        }
    }
}

// A vertex whose rotation does not visit all its faces has more than one fan.
void check_vertex_fans(const Connectivity& c, const Reporter& report, const std::vector<int>& corner_count) {
    for (int v = 0; v < c.vertex_count(); ++v) {
        const int start = c.vertex_halfedge(v);
        if (start < 0) continue;
        int fan = 0;
        int h = start;
        do {
            ++fan;
            h = c.rotate_ccw(h);
        } while (h >= 0 && h != start && fan <= corner_count[size_t(v)]);
        if (fan != corner_count[size_t(v)]) {
            if (!report(SMAP_ERROR_NON_MANIFOLD_VERTEX,
                        "non-manifold vertex " + std::to_string(v) + ": its " + std::to_string(corner_count[size_t(v)]) +
                            " faces form more than one fan"))
                return;
        }
    }
}

}  // namespace

void Connectivity::build(std::vector<Problem>* problems, size_t max_problems) {
    const Reporter report{problems, max_problems};
    if (!check_faces(faces_, vertex_count_, report)) return;
    pair_halfedges(*this, report, {opposite_, halfedge_edge_, edge_halfedge_});
    if (problems && !problems->empty()) return;

    // Outgoing half-edge per vertex, preferring a boundary one so a ccw rotation sees the fan.
    vertex_halfedge_.assign(size_t(vertex_count_), -1);
    std::vector<int> corner_count(size_t(vertex_count_), 0);
    for (int h = 0; h < halfedge_count(); ++h) {
        const int v = from(h);
        ++corner_count[size_t(v)];
        int& slot = vertex_halfedge_[size_t(v)];
        if (slot < 0 || opposite_[size_t(h)] < 0) slot = h;
    }
    check_vertex_fans(*this, report, corner_count);
}

int Connectivity::valence(int v) const {
    int n = 0;
    for_each_neighbor(v, [&](int) { ++n; });
    return n;
}

int Connectivity::next_boundary(int h) const {
    int g = next(h);
    while (opposite_[size_t(g)] >= 0) g = next(opposite_[size_t(g)]);
    return g;
}

std::vector<std::vector<int>> Connectivity::boundary_loops() const {
    std::vector<std::vector<int>> loops;
    std::vector<char> seen(size_t(halfedge_count()), 0);
    for (int h = 0; h < halfedge_count(); ++h) {
        if (opposite_[size_t(h)] >= 0 || seen[size_t(h)]) continue;
        std::vector<int> loop;
        int g = h;
        do {
            seen[size_t(g)] = 1;
            loop.push_back(g);
            g = next_boundary(g);
        } while (g != h && !seen[size_t(g)]);
        loops.push_back(std::move(loop));
    }
    return loops;
}

std::vector<std::vector<int>> Connectivity::boundary_vertex_loops() const {
    std::vector<std::vector<int>> loops;
    for (const auto& loop : boundary_loops()) {
        std::vector<int> vs;
        vs.reserve(loop.size());
        for (int h : loop) vs.push_back(from(h));
        loops.push_back(std::move(vs));
    }
    return loops;
}

int Connectivity::face_components(std::vector<int>& component_of_face) const {
    component_of_face.assign(size_t(face_count()), -1);
    int count = 0;
    std::vector<int> stack;
    for (int f0 = 0; f0 < face_count(); ++f0) {
        if (component_of_face[size_t(f0)] >= 0) continue;
        component_of_face[size_t(f0)] = count;
        stack.push_back(f0);
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                const int o = opposite_[size_t(3 * f + k)];
                if (o < 0) continue;
                const int g = o / 3;
                if (component_of_face[size_t(g)] < 0) {
                    component_of_face[size_t(g)] = count;
                    stack.push_back(g);
                }
            }
        }
        ++count;
    }
    return count;
}

}  // namespace smap
