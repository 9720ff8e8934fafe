// smap topology: handle and tunnel loops by linking numbers, integer kernels and shortest
// homologous cycles.
#include "topology/handle_tunnel_loops.h"

#include "core/numbers.h"
#include "core/parallel.h"
#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/topology_summary.h"
#include "topology/guiding_metric.h"
#include "topology/homologous_cycles.h"
#include "topology/integer_lattice.h"
#include "topology/intersection_number.h"
#include "topology/shortest_paths.h"
#include "topology/system_of_loops.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <tuple>

namespace smap::topology {

namespace {

constexpr int kTighteningRounds = 6;

// Removes the tree tail a greedy loop shares with itself: [x, a, .., c, .., c, .., a, x] -> the
// simple loop from c.
std::vector<int> strip_tail(const std::vector<int>& loop) {
    size_t t = 0;
    const size_t n = loop.size();
    while (t + 1 < n - 1 - t && loop[t + 1] == loop[n - 2 - t]) ++t;
    return std::vector<int>(loop.begin() + long(t), loop.end() - long(t));
}

struct ClassedLoop {
    std::vector<int> loop;
    double length = 0.0;
    IntegerVector coordinates;  // in the reference basis
};

std::string class_text(const IntegerVector& x) {
    std::string text = "(";
    for (long i = 0; i < x.size(); ++i) text += (i ? ", " : "") + std::to_string(x(i));
    return text + ")";
}

// Sign-normalised class (first non-zero entry positive): a loop and its reverse share a key.
std::vector<long long> class_key(const IntegerVector& x) {
    std::vector<long long> key(x.data(), x.data() + x.size());
    for (long long v : key)
        if (v != 0) {
            if (v < 0)
                for (long long& w : key) w = -w;
            break;
        }
    return key;
}

// Each vertex moves along its outward normal by a fraction of its shortest edge, so a push-off
// stays in the vertex's own fan even where triangles are needles or resolution is uneven.
std::vector<Vec3> push_offsets(const Mesh& surface, const Connectivity& c, const std::vector<double>& lengths,
                               double fraction) {
    double volume = 0.0;
    for (const Face& f : surface.faces)
        volume += surface.positions[size_t(f[0])].dot(surface.positions[size_t(f[1])].cross(surface.positions[size_t(f[2])]));
    std::vector<Vec3> offsets = vertex_normals(surface);
    std::vector<double> shortest(size_t(surface.vertex_count()), kUnreachable);
    for (int e = 0; e < c.edge_count(); ++e) {
        const int h = c.edge_halfedge(e);
        for (int v : {c.from(h), c.to(h)}) shortest[size_t(v)] = std::min(shortest[size_t(v)], lengths[size_t(e)]);
    }
    const double sign = volume < 0 ? -1.0 : 1.0;
    for (size_t v = 0; v < offsets.size(); ++v)
        offsets[v] *= shortest[v] < kUnreachable ? sign * fraction * shortest[v] : 0.0;
    return offsets;
}

std::vector<Vec3> pushed(const Mesh& surface, const std::vector<Vec3>& offsets, const std::vector<int>& loop, double sign) {
    std::vector<Vec3> points;
    for (size_t k = 0; k + 1 < loop.size(); ++k) points.push_back(surface.positions[size_t(loop[k])] + sign * offsets[size_t(loop[k])]);
    return points;
}

int integral_linking(const std::vector<Vec3>& inner, const std::vector<Vec3>& outer, const std::string& what) {
    const double lk = linking_number(inner, outer);
    const double rounded = std::round(lk);
    if (!(std::abs(lk - rounded) <= 0.1))
        fail(SMAP_ERROR_BAD_GEOMETRY, "handle_tunnel_loops: linking number " + std::to_string(lk) + " of " + what +
                                          " is not near an integer (self-intersecting surface?)");
    return int(rounded);
}

// The reference basis and what names a class: intersection numbers with the basis (cocycle
// sums) and their inverse under the intersection form.
struct ReferenceFrame {
    std::vector<std::vector<int>> loops;
    IntegerMatrix omega;          // omega(i, j) = gamma_i . gamma_j
    IntegerMatrix omega_inverse;  // exact: the form of a basis is unimodular
    IntersectionCocycles cocycles;
    IntegerMatrix linking;        // L(i, j) = lk(gamma_i^-, gamma_j^+)

    // Coordinates x of a closed walk: its numbers are k = (gamma_j . walk)_j = omega x.
    IntegerVector coordinates(const Connectivity& c, const std::vector<int>& walk) const {
        const std::vector<int> k = cocycles.numbers(c, walk);
        IntegerVector v(long(k.size()));
        for (size_t j = 0; j < k.size(); ++j) v(long(j)) = k[j];
        return omega_inverse * v;
    }
    std::vector<int> numbers(const IntegerVector& x) const {
        const IntegerVector k = omega * x;
        return std::vector<int>(k.data(), k.data() + k.size());
    }
    long long intersection(const IntegerVector& a, const IntegerVector& b) const { return a.dot(omega * b); }
};

ReferenceFrame reference_frame(const Mesh& surface, const Connectivity& c, const std::vector<double>& lengths,
                               const std::vector<Vec3>& offsets) {
    ReferenceFrame frame;
    for (const auto& loop : greedy_loops(c, lengths, c.faces()[0][0])) frame.loops.push_back(strip_tail(loop));
    const long n2 = long(frame.loops.size());
    frame.omega.resize(n2, n2);
    frame.linking.resize(n2, n2);
    for (long i = 0; i < n2; ++i) {
        const std::vector<Vec3> inner = pushed(surface, offsets, frame.loops[size_t(i)], -1.0);
        for (long j = 0; j < n2; ++j) {
            frame.omega(i, j) = intersection_number(c, frame.loops[size_t(i)], frame.loops[size_t(j)]);
            frame.linking(i, j) = integral_linking(inner, pushed(surface, offsets, frame.loops[size_t(j)], +1.0),
                                                   "reference loops " + std::to_string(i) + " and " + std::to_string(j));
        }
    }
    if (std::llabs(integer_determinant(frame.omega)) != 1)
        fail(SMAP_ERROR_INTERNAL, "handle_tunnel_loops: the reference loops are not a homology basis");
    frame.omega_inverse = unimodular_inverse(frame.omega);
    frame.cocycles = IntersectionCocycles(c, frame.loops);
    return frame;
}

// Integer bases of the handle lattice {c : c^T L = 0} and the tunnel lattice {c : L c = 0};
// Alexander duality says each has rank g and they pair unimodularly.
struct KernelLattices {
    IntegerMatrix handles, tunnels;  // columns: classes in the reference basis
};

KernelLattices kernel_lattices(const ReferenceFrame& frame, int g) {
    KernelLattices lattices;
    lattices.handles = integer_kernel(frame.linking.transpose());
    lattices.tunnels = integer_kernel(frame.linking);
    if (lattices.handles.cols() != g || lattices.tunnels.cols() != g)
        fail(SMAP_ERROR_BAD_GEOMETRY,
             "handle_tunnel_loops: the linking matrix of the reference loops has kernels of rank " +
                 std::to_string(lattices.handles.cols()) + " and " + std::to_string(lattices.tunnels.cols()) +
                 ", not the genus " + std::to_string(g) +
                 " (the push-offs cross the surface: self-intersecting or too coarse?)");
    const long long det = integer_determinant(lattices.tunnels.transpose() * frame.linking * lattices.handles);
    if (std::llabs(det) != 1)
        fail(SMAP_ERROR_BAD_GEOMETRY, "handle_tunnel_loops: handle and tunnel classes pair with determinant " +
                                          std::to_string(det) + ", not +-1 (the push-offs cross the surface?)");
    return lattices;
}

// Candidate loops: the simple greedy loops through spread base points, sorted into the two
// kernels and kept once per class (the shortest).
class CandidatePools {
public:
    std::vector<ClassedLoop> handles, tunnels, all;

    void consider(const Mesh& surface, const Connectivity& c, const ReferenceFrame& frame, const std::vector<std::vector<int>>& loops) {
        for (const auto& loop : loops) {
            ClassedLoop candidate;
            candidate.loop = loop;
            candidate.length = path_length(surface, loop);
            candidate.coordinates = frame.coordinates(c, loop);
            if (candidate.coordinates.isZero()) continue;
            const std::vector<long long> key = class_key(candidate.coordinates);
            auto it = best_.find(key);
            if (it != best_.end() && all[it->second].length <= candidate.length) continue;
            if (it == best_.end()) {
                best_.emplace(key, all.size());
                all.push_back(candidate);
            } else {
                all[it->second] = candidate;
            }
        }
    }
    void classify(const ReferenceFrame& frame) {
        handles.clear();
        tunnels.clear();
        for (const ClassedLoop& candidate : all) {
            if ((candidate.coordinates.transpose() * frame.linking).isZero()) handles.push_back(candidate);
            if ((frame.linking * candidate.coordinates).isZero()) tunnels.push_back(candidate);
        }
        auto by_length = [](const ClassedLoop& a, const ClassedLoop& b) { return a.length < b.length; };
        std::stable_sort(handles.begin(), handles.end(), by_length);
        std::stable_sort(tunnels.begin(), tunnels.end(), by_length);
    }

private:
    std::map<std::vector<long long>, size_t> best_;
};

// The shortest candidate classes that stay part of a basis of the lattice, completed
// algebraically when the candidates run out. Columns: classes in the reference basis.
IntegerMatrix select_basis(const std::vector<ClassedLoop>& pool, const IntegerMatrix& lattice) {
    const long g = lattice.cols();
    IntegerMatrix chosen(g, 0);
    for (const ClassedLoop& candidate : pool) {
        if (chosen.cols() == g) break;
        IntegerVector y;
        if (!lattice_coordinates(lattice, candidate.coordinates, y))
            fail(SMAP_ERROR_INTERNAL, "handle_tunnel_loops: class " + class_text(candidate.coordinates) + " is not in its kernel");
        IntegerMatrix trial(g, chosen.cols() + 1);
        trial << chosen, y;
        if (is_primitive(trial)) chosen = trial;
    }
    if (chosen.cols() < g) {
        const IntegerMatrix rest = complete_to_basis(chosen);
        IntegerMatrix full(g, g);
        full << chosen, rest;
        chosen = full;
    }
    return lattice * chosen;
}

}  // namespace

double linking_number(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double total = 0.0;
    const size_t na = a.size(), nb = b.size();
    for (size_t i = 0; i < na; ++i) {
        const Vec3& p1 = a[i];
        const Vec3& p2 = a[(i + 1) % na];
        const Vec3 r12 = p2 - p1;
        if (r12.squaredNorm() == 0.0) continue;
        for (size_t j = 0; j < nb; ++j) {
            const Vec3& p3 = b[j];
            const Vec3& p4 = b[(j + 1) % nb];
            const Vec3 r13 = p3 - p1, r14 = p4 - p1, r23 = p3 - p2, r24 = p4 - p2, r34 = p4 - p3;
            const Vec3 c1 = r13.cross(r14), c2 = r14.cross(r24), c3 = r24.cross(r23), c4 = r23.cross(r13);
            const double l1 = c1.norm(), l2 = c2.norm(), l3 = c3.norm(), l4 = c4.norm();
            if (l1 == 0.0 || l2 == 0.0 || l3 == 0.0 || l4 == 0.0) continue;  // coplanar: no solid angle
            const Vec3 n1 = c1 / l1, n2 = c2 / l2, n3 = c3 / l3, n4 = c4 / l4;
            auto asin_clamped = [](double x) { return std::asin(std::clamp(x, -1.0, 1.0)); };
            const double omega = asin_clamped(n1.dot(n2)) + asin_clamped(n2.dot(n3)) + asin_clamped(n3.dot(n4)) +
                                 asin_clamped(n4.dot(n1));
            const double orientation = r34.cross(r12).dot(r13);
            total += orientation > 0 ? omega : orientation < 0 ? -omega : 0.0;
        }
    }
    return total / (4.0 * kPi);
}

void reorder_pairs(HandleTunnelLoops& loops, const std::vector<int>& order) {
    const size_t g = loops.handles.size();
    std::vector<char> seen(g, 0);
    if (order.size() != g) fail(SMAP_ERROR_SIZE_MISMATCH, "reorder_pairs: the order must list every pair once");
    for (int i : order) {
        if (i < 0 || size_t(i) >= g || seen[size_t(i)])
            fail(SMAP_ERROR_INVALID_ARGUMENT, "reorder_pairs: " + std::to_string(i) + " is not a pair index or repeats");
        seen[size_t(i)] = 1;
    }
    HandleTunnelLoops r = loops;
    for (size_t k = 0; k < g; ++k) {
        const size_t i = size_t(order[k]);
        r.handles[k] = loops.handles[i];
        r.tunnels[k] = loops.tunnels[i];
        r.handle_lengths[k] = loops.handle_lengths[i];
        r.tunnel_lengths[k] = loops.tunnel_lengths[i];
    }
    loops = std::move(r);
}


namespace {

// The classes' shortest representatives (step 4), cached by class.
class ClassRealizer {
public:
    ClassRealizer(const Connectivity& c, const std::vector<double>& lengths, const ReferenceFrame& frame,
                  const CandidatePools& pools, long state_budget, int band_hops, bool global_search)
        : c_(c),
          lengths_(lengths),
          frame_(frame),
          pools_(pools),
          state_budget_(state_budget),
          band_hops_(band_hops),
          global_search_(global_search) {
        for (size_t j = 0; j < frame.loops.size(); ++j) {
            ClassedLoop reference;
            reference.loop = frame.loops[j];
            reference.coordinates = IntegerVector::Unit(long(frame.loops.size()), long(j));
            known_.push_back(reference);
        }
        known_.insert(known_.end(), pools.all.begin(), pools.all.end());
    }

    struct Realized {
        ClassedLoop loop;      // empty when the search ran out of budget and no loop was sampled
        bool simple = false;
        bool sampled = false;  // a sampled loop had the class (else it was built algebraically)
        bool searched = false;  // the search finished: no shorter walk of the class in its region
    };

    Realized realize(const IntegerVector& x) {
        const std::vector<long long> key = class_key(x);
        auto it = cache_.find(key);
        if (it == cache_.end()) it = cache_.emplace(key, search(class_key_vector(key))).first;
        Realized r = it->second;
        if (r.loop.coordinates != x) {  // the opposite orientation
            std::reverse(r.loop.loop.begin(), r.loop.loop.end());
            r.loop.coordinates = x;
        }
        return r;
    }

private:
    static IntegerVector class_key_vector(const std::vector<long long>& key) {
        IntegerVector x(long(key.size()));
        for (size_t i = 0; i < key.size(); ++i) x(long(i)) = key[i];
        return x;
    }

    // The loop with the fewest vertices that class x meets algebraically: every closed walk of
    // the class passes through one of its vertices.
    const ClassedLoop& meeting_loop(const IntegerVector& x) const {
        const ClassedLoop* meeting = nullptr;
        for (const ClassedLoop& k : known_)
            if (frame_.intersection(k.coordinates, x) != 0 && (!meeting || k.loop.size() < meeting->loop.size())) meeting = &k;
        if (!meeting) fail(SMAP_ERROR_INTERNAL, "handle_tunnel_loops: no loop meets class " + class_text(x));
        return *meeting;
    }

    Realized search(const IntegerVector& x) {
        const ClassedLoop& meeting = meeting_loop(x);
        const ClassedLoop* sampled = nullptr;
        for (const ClassedLoop& candidate : pools_.all)
            if (class_key(candidate.coordinates) == class_key(x)) sampled = &candidate;
        Realized r;
        r.loop.coordinates = x;
        r.sampled = sampled != nullptr;
        if (sampled) {
            r.loop.loop = sampled->loop;
            if (sampled->coordinates != x) std::reverse(r.loop.loop.begin(), r.loop.loop.end());
            r.loop.length = sampled->length;
            r.simple = true;  // a sampled loop is a pair of tree paths
        }
        // Tighten: the shortest walk of the class within a few edges of the loop so far, again
        // around the result while it gets shorter; with no sampled loop, over the whole mesh.
        for (int round = 0; round < kTighteningRounds; ++round) {
            std::vector<char> band;
            if (!r.loop.loop.empty()) {
                const std::vector<int> hops = hop_distance(c_, r.loop.loop);
                band.assign(hops.size(), 0);
                for (size_t v = 0; v < hops.size(); ++v) band[v] = hops[v] >= 0 && hops[v] <= band_hops_;
            }
            std::vector<int> starts;
            for (size_t k = 0; k + 1 < meeting.loop.size(); ++k)
                if (band.empty() || band[size_t(meeting.loop[k])]) starts.push_back(meeting.loop[k]);
            CycleSearch local;
            local.state_budget = state_budget_;
            local.allowed = std::move(band);
            const HomologousCycle cycle =
                shortest_homologous_cycle(c_, lengths_, frame_.cocycles, frame_.numbers(x), starts, local);
            // The loop so far is one of the walks searched, so a result is never longer (up to rounding).
            const bool better = !cycle.cycle.empty() && (r.loop.loop.empty() || (cycle.simple && cycle.length < r.loop.length * (1.0 - 1e-12)));
            if (!cycle.cycle.empty() && (cycle.simple || r.loop.loop.empty())) r.searched = cycle.shortest;
            if (!better) break;
            r.loop.loop = cycle.cycle;
            r.loop.length = cycle.length;
            r.simple = cycle.simple;
        }
        // The band holds the best walk near the loop, not necessarily the best of the class:
        // one search over the whole mesh, pruned at the loop's length, from every vertex of the
        // meeting loop (which every walk of the class passes through) makes it the global one.
        if (global_search_ && !r.loop.loop.empty() && r.simple) {
            std::vector<int> starts(meeting.loop.begin(), meeting.loop.end() - 1);
            CycleSearch global;
            global.state_budget = state_budget_;
            global.upper_bound = r.loop.length;
            const HomologousCycle cycle =
                shortest_homologous_cycle(c_, lengths_, frame_.cocycles, frame_.numbers(x), starts, global);
            if (cycle.simple && !cycle.cycle.empty() && cycle.length < r.loop.length) {
                r.loop.loop = cycle.cycle;
                r.loop.length = cycle.length;
            }
            r.searched = cycle.shortest;
        }
        if (!r.loop.loop.empty()) known_.push_back(r.loop);
        return r;
    }

    const Connectivity& c_;
    const std::vector<double>& lengths_;
    const ReferenceFrame& frame_;
    const CandidatePools& pools_;
    long state_budget_;
    int band_hops_;
    bool global_search_;  // after the band, over the whole mesh
    std::vector<ClassedLoop> known_;
    std::map<std::vector<long long>, Realized> cache_;
};

struct LoopBases {
    std::vector<ClassedLoop> handles, tunnels;
    bool found = true;  // every class has a loop
    bool simple = true, searched = true;
    int unsampled = 0;  // classes no sampled loop had
    double total_length = 0.0;
};

LoopBases realize_bases(ClassRealizer& realizer, const IntegerMatrix& handles, const IntegerMatrix& tunnels) {
    LoopBases bases;
    for (const auto* classes : {&handles, &tunnels})
        for (long i = 0; i < classes->cols(); ++i) {
            const ClassRealizer::Realized r = realizer.realize(classes->col(i));
            (classes == &handles ? bases.handles : bases.tunnels).push_back(r.loop);
            bases.found = bases.found && !r.loop.loop.empty();
            bases.simple = bases.simple && r.simple;
            bases.searched = bases.searched && r.searched;
            bases.unsampled += r.sampled ? 0 : 1;
            bases.total_length += r.loop.length;
        }
    return bases;
}

std::vector<int> default_pair_order(const Mesh& surface, const HandleTunnelLoops& loops) {
    const size_t g = loops.handles.size();
    std::vector<Vec2> centres(g);
    Vec2 centroid = Vec2::Zero();
    for (size_t i = 0; i < g; ++i) {
        Vec2 sum = Vec2::Zero();
        int count = 0;
        for (const auto* loop : {&loops.handles[i], &loops.tunnels[i]})
            for (int v : *loop) {
                sum += surface.positions[size_t(v)].head<2>();
                ++count;
            }
        centres[i] = sum / double(count);
        centroid += centres[i] / double(g);
    }
    std::vector<int> order(g);
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> angle(g);
    for (size_t i = 0; i < g; ++i) {
        const Vec2 d = centres[i] - centroid;
        angle[i] = std::atan2(d.y(), d.x());
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return angle[size_t(a)] < angle[size_t(b)]; });
    return order;
}

std::vector<std::vector<int>> int_table(const IntegerMatrix& m) {
    std::vector<std::vector<int>> table(size_t(m.rows()), std::vector<int>(size_t(m.cols())));
    for (long i = 0; i < m.rows(); ++i)
        for (long j = 0; j < m.cols(); ++j) table[size_t(i)][size_t(j)] = int(m(i, j));
    return table;
}

// The genus of a closed connected surface, after checking that it is one and that the options
// make sense.
int checked_genus(const Mesh& surface, const Connectivity& c, const HandleTunnelOptions& options) {
    const TopologySummary topology = summarize_topology(surface, c);
    if (topology.component_count != 1 || topology.boundary_loop_count != 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "handle_tunnel_loops: needs one closed surface (got " +
                                            std::to_string(topology.component_count) + " components, " +
                                            std::to_string(topology.boundary_loop_count) + " boundary loops)");
    if (!(options.push_fraction > 0.0 && options.push_fraction < 0.5))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "handle_tunnel_loops: push_fraction must be in (0, 0.5), got " +
                                              std::to_string(options.push_fraction));
    return int(topology.genus);
}

// Farthest-point sampling (Euclidean) from the first face's first vertex.
std::vector<int> spread_seeds(const Mesh& surface, const Connectivity& c, int seed_count) {
    std::vector<int> seeds{c.faces()[0][0]};
    std::vector<double> distance(size_t(surface.vertex_count()), kUnreachable);
    for (int round = 0; round + 1 < std::max(1, seed_count); ++round) {
        const Vec3 p = surface.positions[size_t(seeds.back())];
        int far = seeds.back();
        for (int v = 0; v < surface.vertex_count(); ++v) {
            if (c.is_isolated(v)) continue;
            distance[size_t(v)] = std::min(distance[size_t(v)], (surface.positions[size_t(v)] - p).squaredNorm());
            if (distance[size_t(v)] > distance[size_t(far)]) far = v;
        }
        seeds.push_back(far);
    }
    return seeds;
}

// About refine_seeds points along each of the g shortest loops of either pool.
std::vector<int> seeds_along_best_loops(const CandidatePools& pools, int g, int refine_seeds) {
    std::vector<int> seeds;
    for (const auto* pool : {&pools.handles, &pools.tunnels})
        for (size_t i = 0; i < std::min(pool->size(), size_t(g)); ++i) {
            const std::vector<int>& loop = (*pool)[i].loop;
            const size_t m = loop.size() - 1;
            const size_t step = std::max<size_t>(1, m / size_t(std::max(1, refine_seeds)));
            for (size_t k = 0; k < m; k += step) seeds.push_back(loop[k]);
        }
    return seeds;
}

// Step 3's candidate classes: greedy loops at spread base points, then at points along the best
// loops (the shortest loop of a class crosses the shortest loops of the others).
CandidatePools sample_candidates(const Mesh& surface, const Connectivity& c, const std::vector<double>& lengths,
                                 const ReferenceFrame& frame, int g, const HandleTunnelOptions& options,
                                 const Progress& progress) {
    CandidatePools pools;
    pools.consider(surface, c, frame, frame.loops);
    // The greedy systems of the bases are independent: they are computed on all threads, then
    // considered in base order, so the pools are the same however many threads ran.
    auto consider_bases = [&](const std::vector<int>& bases, double begin, double span) {
        std::vector<std::vector<std::vector<int>>> systems(bases.size());
        parallel_for(std::ptrdiff_t(bases.size()), resolve_threads(0), 1, [&](std::ptrdiff_t from, std::ptrdiff_t to) {
            for (std::ptrdiff_t k = from; k < to; ++k)
                for (const auto& loop : greedy_loops(c, lengths, bases[size_t(k)]))
                    systems[size_t(k)].push_back(strip_tail(loop));
        });
        for (size_t k = 0; k < bases.size(); ++k) {
            pools.consider(surface, c, frame, systems[k]);
            progress.report(begin + span * double(k + 1) / double(bases.size()));
        }
        pools.classify(frame);
    };
    consider_bases(spread_seeds(surface, c, options.seed_count), 0.1, 0.3);
    consider_bases(seeds_along_best_loops(pools, g, options.refine_seeds), 0.4, 0.2);
    return pools;
}

// Step 4 on both pairs of dual bases, short handles with the tunnels dual to them and short
// tunnels with the handles dual to them; returns the better pair.
LoopBases shortest_dual_bases(const Connectivity& c, const std::vector<double>& lengths, const ReferenceFrame& frame,
                              const CandidatePools& pools, const KernelLattices& lattices,
                              const HandleTunnelOptions& options, const Progress& progress) {
    const IntegerMatrix short_handles = select_basis(pools.handles, lattices.handles);
    const IntegerMatrix short_tunnels = select_basis(pools.tunnels, lattices.tunnels);
    // Dual partners: lk(t_i^-, h_j^+) = (T^T L H)_ij = delta_ij.
    const IntegerMatrix dual_tunnels =
        lattices.tunnels * unimodular_inverse(lattices.tunnels.transpose() * frame.linking * short_handles).transpose();
    const IntegerMatrix dual_handles =
        lattices.handles * unimodular_inverse(short_tunnels.transpose() * frame.linking * lattices.handles);

    ClassRealizer realizer(c, lengths, frame, pools, options.state_budget_per_vertex * long(c.vertex_count()),
                           options.band_hops, c.vertex_count() <= options.global_search_max_vertices);
    const LoopBases by_handles = realize_bases(realizer, short_handles, dual_tunnels);
    progress.report(0.8);
    const LoopBases by_tunnels = realize_bases(realizer, dual_handles, short_tunnels);
    progress.report(0.95);
    if (!by_handles.found && !by_tunnels.found)
        fail(SMAP_ERROR_INTERNAL, "handle_tunnel_loops: a class built algebraically has no closed walk within the search "
                                  "budget (raise state_budget_per_vertex)");
    // Found beats missing, simple beats touching itself, then the shorter pair of bases.
    auto rank = [](const LoopBases& b) { return std::make_tuple(!b.found, !b.simple, b.total_length); };
    return rank(by_handles) <= rank(by_tunnels) ? by_handles : by_tunnels;
}

// Step 5's orientation h_i . t_i = +1, in the default order of 4.4.7.
void set_oriented_pairs(HandleTunnelLoops& result, const Mesh& surface, const Connectivity& c, const LoopBases& bases) {
    for (size_t i = 0; i < bases.handles.size(); ++i) {
        result.handles.push_back(bases.handles[i].loop);
        result.handle_lengths.push_back(bases.handles[i].length);
        std::vector<int> tunnel = bases.tunnels[i].loop;
        if (intersection_number(c, result.handles.back(), tunnel) < 0) std::reverse(tunnel.begin(), tunnel.end());
        result.tunnels.push_back(tunnel);
        result.tunnel_lengths.push_back(bases.tunnels[i].length);
    }
    reorder_pairs(result, default_pair_order(surface, result));
}

// What the output loops themselves satisfy: their intersection numbers and the linking matrix
// of their own push-offs.
void measure_pairing(HandleTunnelLoops& result, const Mesh& surface, const Connectivity& c,
                     const std::vector<Vec3>& offsets) {
    const int g = int(result.handles.size());
    result.paired = true;
    IntegerMatrix measured(g, g);
    for (int i = 0; i < g; ++i) {
        const std::vector<Vec3> inner = pushed(surface, offsets, result.tunnels[size_t(i)], -1.0);
        for (int j = 0; j < g; ++j) {
            result.paired = result.paired &&
                            intersection_number(c, result.handles[size_t(j)], result.tunnels[size_t(i)]) == (i == j ? 1 : 0);
            measured(i, j) = integral_linking(inner, pushed(surface, offsets, result.handles[size_t(j)], +1.0),
                                              "tunnel " + std::to_string(i) + " and handle " + std::to_string(j));
        }
    }
    result.tunnel_handle_linking = int_table(measured);
    result.linking_determinant = integer_determinant(measured);
}

}  // namespace

HandleTunnelLoops handle_tunnel_loops(const Mesh& surface, const HandleTunnelOptions& options,
                                      const Progress& progress) {
    if (surface.face_count() == 0) fail(SMAP_ERROR_EMPTY_MESH, "handle_tunnel_loops: the mesh has no faces");
    const Connectivity c(surface);
    HandleTunnelLoops result;
    result.genus = checked_genus(surface, c, options);
    if (result.genus == 0) {
        // No loops: every statement about them holds, and an empty matrix has determinant 1.
        result.paired = result.simple = result.shortest = true;
        result.linking_determinant = 1;
        return result;
    }
    const int g = result.genus;
    const std::vector<double> lengths = edge_lengths(surface, c);
    const std::vector<Vec3> offsets = push_offsets(surface, c, lengths, options.push_fraction);

    // 1-2. Reference basis, linking matrix, the two kernel lattices.
    const ReferenceFrame frame = reference_frame(surface, c, lengths, offsets);
    const KernelLattices lattices = kernel_lattices(frame, g);
    result.linking_matrix = int_table(frame.linking);
    progress.report(0.1);

    // 3-4. Candidate classes, then shortest representatives of dual bases.
    const CandidatePools pools = sample_candidates(surface, c, lengths, frame, g, options, progress);
    const LoopBases bases = shortest_dual_bases(c, lengths, frame, pools, lattices, options, progress);
    result.completed_classes = bases.unsampled;
    result.simple = bases.simple;
    result.shortest = bases.searched;

    // 5. Orientation, the default order, the output's own linking matrix.
    set_oriented_pairs(result, surface, c, bases);
    measure_pairing(result, surface, c, offsets);
    progress.report(1.0);
    return result;
}

}  // namespace smap::topology
