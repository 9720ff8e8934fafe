// smap topology: algebraic intersection numbers by signed half-crossings.
#include "topology/intersection_number.h"

#include "core/error.h"
#include "mesh/editing.h"

#include <string>
#include <unordered_map>

namespace smap::topology {

namespace {

void require_closed_path(const Connectivity& c, const std::vector<int>& curve, const char* name) {
    if (curve.size() < 2 || curve.front() != curve.back())
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string("intersection_number: curve ") + name +
                                              " is not closed (front() must equal back())");
    for (size_t k = 0; k < curve.size(); ++k) {
        const int v = curve[k];
        if (v < 0 || v >= c.vertex_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, std::string("intersection_number: curve ") + name + " vertex " +
                                                    std::to_string(v) + " is out of range");
        if (k > 0 && find_edge(c, curve[k - 1], v) < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, std::string("intersection_number: curve ") + name + " has no edge (" +
                                                  std::to_string(curve[k - 1]) + ", " + std::to_string(v) + ")");
    }
}

struct Strand {
    int previous, next;
};

// The passes of curve `a` through each of its vertices, and how many of them have a given
// neighbour strictly on their left: the left wedge runs counter-clockwise from the pass's next
// vertex to its previous one (all of the ring but the next vertex when `a` turns back at p).
class LeftPasses {
public:
    LeftPasses(const Connectivity& c, const std::vector<int>& a) : c_(c) {
        const size_t na = a.size() - 1;  // distinct positions along the closed curve
        for (size_t k = 0; k < na; ++k) strands_[a[k]].push_back({a[(k + na - 1) % na], a[(k + 1) % na]});
    }
    int operator()(int p, int w) {
        auto it = strands_.find(p);
        if (it == strands_.end()) return 0;
        ring_.clear();
        c_.for_each_neighbor(p, [&](int u) { ring_.push_back(u); });
        const int n = int(ring_.size());
        auto position = [&](int u) {
            for (int i = 0; i < n; ++i)
                if (ring_[size_t(i)] == u) return i;
            return -1;
        };
        const int pw = position(w);
        int count = 0;
        for (const Strand& s : it->second) {
            const int pn = position(s.next), pp = position(s.previous);
            const int offset = ((pw - pn) % n + n) % n;
            const int span = s.next == s.previous ? n : ((pp - pn) % n + n) % n;
            if (offset > 0 && offset < span) ++count;
        }
        return count;
    }
    const std::unordered_map<int, std::vector<Strand>>& strands() const { return strands_; }

private:
    const Connectivity& c_;
    std::unordered_map<int, std::vector<Strand>> strands_;
    std::vector<int> ring_;
};

}  // namespace

int intersection_number(const Connectivity& c, const std::vector<int>& a, const std::vector<int>& b) {
    require_closed_path(c, a, "a");
    require_closed_path(c, b, "b");
    LeftPasses left_passes(c, a);
    int total = 0;
    for (size_t k = 1; k < b.size(); ++k) total += left_passes(b[k - 1], b[k]) - left_passes(b[k], b[k - 1]);
    return total;
}

std::vector<int> intersection_cocycle(const Connectivity& c, const std::vector<int>& a) {
    require_closed_path(c, a, "a");
    LeftPasses left_passes(c, a);
    std::vector<int> cocycle(size_t(c.edge_count()), 0);
    for (const auto& entry : left_passes.strands()) {
        const int p = entry.first;
        c.for_each_neighbor(p, [&](int q) {
            // w(p -> q) = left(p, q) - left(q, p): each end on `a` adds its own term.
            const int e = find_edge(c, p, q);
            const int along = c.from(c.edge_halfedge(e)) == p ? 1 : -1;
            cocycle[size_t(e)] += along * left_passes(p, q);
        });
    }
    return cocycle;
}

std::vector<std::vector<int>> intersection_matrix(const Connectivity& c, const std::vector<std::vector<int>>& curves) {
    const size_t n = curves.size();
    std::vector<std::vector<int>> m(n, std::vector<int>(n, 0));
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
            m[i][j] = intersection_number(c, curves[i], curves[j]);
            m[j][i] = -m[i][j];
        }
    return m;
}

}  // namespace smap::topology
