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

}  // namespace

void Connectivity::build(std::vector<Problem>* problems, size_t max_problems) {
    const Reporter report{problems, max_problems};
    const int nf = face_count();
    const int nh = 3 * nf;
    const int nv = vertex_count_;

    bool usable = true;  // false once a face is unusable for the grouping below
    for (int f = 0; f < nf && usable; ++f) {
        const Face& t = faces_[size_t(f)];
        for (int k = 0; k < 3; ++k)
            if (t[size_t(k)] < 0 || t[size_t(k)] >= nv) {
                report(SMAP_ERROR_INDEX_OUT_OF_RANGE, "face " + std::to_string(f) + " has vertex index " +
                                                          std::to_string(t[size_t(k)]) + " outside [0, " +
                                                          std::to_string(nv) + ")");
                usable = false;
                break;
            }
        if (usable && (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])) {
            report(SMAP_ERROR_DEGENERATE_FACE, "face " + std::to_string(f) + " repeats a vertex (" +
                                                   std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                                                   std::to_string(t[2]) + ")");
            usable = false;
        }
    }
    if (!usable) return;

    // Bucket half-edges by their smaller endpoint (counting sort), then group each bucket by
    // the larger endpoint: linear time, and each group is exactly the faces of one edge.
    std::vector<int> offset(size_t(nv) + 1, 0);
    for (int h = 0; h < nh; ++h) ++offset[size_t(std::min(from(h), to(h))) + 1];
    for (int v = 0; v < nv; ++v) offset[size_t(v) + 1] += offset[size_t(v)];
    std::vector<int> bucket(static_cast<size_t>(nh), 0);
    {
        std::vector<int> fill(offset.begin(), offset.end() - 1);
        for (int h = 0; h < nh; ++h) bucket[size_t(fill[size_t(std::min(from(h), to(h)))]++)] = h;
    }

    opposite_.assign(size_t(nh), -1);
    halfedge_edge_.assign(size_t(nh), -1);
    edge_halfedge_.clear();
    edge_halfedge_.reserve(size_t(nh) / 2 + 16);
    bool ok = true;
    for (int v = 0; v < nv && ok; ++v) {
        int* begin = bucket.data() + offset[size_t(v)];
        int* end = bucket.data() + offset[size_t(v) + 1];
        auto larger = [&](int h) { return std::max(from(h), to(h)); };
        std::sort(begin, end, [&](int a, int b) {
            const int la = larger(a), lb = larger(b);
            return la != lb ? la < lb : a < b;
        });
        for (int* run = begin; run != end && ok;) {
            int* run_end = run + 1;
            while (run_end != end && larger(*run_end) == larger(*run)) ++run_end;
            const long count = run_end - run;
            const int e = int(edge_halfedge_.size());
            if (count == 1) {
                halfedge_edge_[size_t(run[0])] = e;
                edge_halfedge_.push_back(run[0]);
            } else if (count == 2) {
                const int h0 = run[0], h1 = run[1];
                if (apex(h0) == apex(h1)) {
                    ok = report(SMAP_ERROR_DUPLICATE_FACE,
                                "faces " + std::to_string(h0 / 3) + " and " + std::to_string(h1 / 3) +
                                    " have the same vertices (" + std::to_string(from(h0)) + ", " +
                                    std::to_string(to(h0)) + ", " + std::to_string(apex(h0)) + ")");
                } else if (from(h0) == from(h1)) {
                    ok = report(SMAP_ERROR_INCONSISTENT_ORIENTATION,
                                "edge " + edge_name(from(h0), to(h0)) + " is traversed in the same direction by faces " +
                                    std::to_string(h0 / 3) + " and " + std::to_string(h1 / 3));
                } else {
                    opposite_[size_t(h0)] = h1;
                    opposite_[size_t(h1)] = h0;
                    halfedge_edge_[size_t(h0)] = halfedge_edge_[size_t(h1)] = e;
                    edge_halfedge_.push_back(h0);
                }
            } else {
                // A face given twice (in either orientation) inside a surface puts a third face
                // on its edges: name it as the duplicate it is, not as a non-manifold edge.
                int duplicate = -1, original = -1;
                for (int* x = run; x != run_end && duplicate < 0; ++x)
                    for (int* y = x + 1; y != run_end; ++y)
                        if (apex(*x) == apex(*y)) {
                            original = *x;
                            duplicate = *y;
                            break;
                        }
                if (duplicate >= 0)
                    ok = report(SMAP_ERROR_DUPLICATE_FACE,
                                "faces " + std::to_string(original / 3) + " and " + std::to_string(duplicate / 3) +
                                    " have the same vertices (" + std::to_string(from(original)) + ", " +
                                    std::to_string(to(original)) + ", " + std::to_string(apex(original)) + ")");
                else
                    ok = report(SMAP_ERROR_NON_MANIFOLD_EDGE, "non-manifold edge " + edge_name(from(run[0]), to(run[0])) +
                                                                  " shared by " + std::to_string(count) + " faces");
            }
            run = run_end;
        }
    }
    if (problems && !problems->empty()) return;

    // Outgoing half-edge per vertex, preferring a boundary one so a ccw rotation sees the fan.
    vertex_halfedge_.assign(size_t(nv), -1);
    std::vector<int> corner_count(size_t(nv), 0);
    for (int h = 0; h < nh; ++h) {
        const int v = from(h);
        ++corner_count[size_t(v)];
        int& slot = vertex_halfedge_[size_t(v)];
        if (slot < 0 || opposite_[size_t(h)] < 0) slot = h;
    }
    for (int v = 0; v < nv; ++v) {
        const int start = vertex_halfedge_[size_t(v)];
        if (start < 0) continue;
        int fan = 0;
        int h = start;
        do {
            ++fan;
            h = rotate_ccw(h);
        } while (h >= 0 && h != start && fan <= corner_count[size_t(v)]);
        if (fan != corner_count[size_t(v)]) {
            if (!report(SMAP_ERROR_NON_MANIFOLD_VERTEX,
                        "non-manifold vertex " + std::to_string(v) + ": its " + std::to_string(corner_count[size_t(v)]) +
                            " faces form more than one fan"))
                return;
        }
    }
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
