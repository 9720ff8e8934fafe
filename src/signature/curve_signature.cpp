#include "signature/curve_signature.h"

#include "conformal/annulus_map.h"
#include "conformal/disk_map.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/numbers.h"
#include "mesh/editing.h"
#include "moebius/moebius.h"
#include "mesh/topology_summary.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <memory>

namespace smap::signature {

namespace {

using Complex = std::complex<double>;
constexpr int kMaxBalanceSteps = 200;
constexpr double kBalanceTolerance = 1e-13;
constexpr double kRemarkRadius = 0.25;

std::string at(size_t position, int vertex) {
    return "curve position " + std::to_string(position) + " (vertex " + std::to_string(vertex) + ")";
}

void check_surface(const Mesh& mesh, const Connectivity& connectivity) {
    const TopologySummary t = summarize_topology(mesh, connectivity);
    if (t.component_count != 1 || t.genus != 0 || t.boundary_loop_count > 1)
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             "curve signatures need one genus-0 component with at most one boundary loop; the mesh has " +
                 std::to_string(t.component_count) + " component(s), genus " + std::to_string(t.genus) + " and " +
                 std::to_string(t.boundary_loop_count) + " boundary loop(s)");
}

// The options' vertices are -1 or vertices of the mesh (of n vertices).
void check_option_vertices(const SignatureOptions& options, int n) {
    for (const auto& [vertex, name] :
         {std::pair{options.marker, "marker"}, std::pair{options.direction_vertex, "direction vertex"},
          std::pair{options.boundary_marker, "boundary marker"}})
        if (vertex < -1 || vertex >= n)
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, std::string(name) + " " + std::to_string(vertex) +
                                                    " is outside the mesh's " + std::to_string(n) + " vertices");
}

// One side of the curve as its own mesh, and where the surface's vertices went.
struct Side {
    Mesh mesh;
    Connectivity connectivity;       // of mesh, built once
    std::vector<int> to_original;    // per side vertex
    std::vector<int> curve;          // side vertex of each curve position
    std::vector<int> from_original;  // per original vertex: the side vertex off the curve, or -1
    bool holds_boundary = false;
};

Side extract_side(const Mesh& surface, const Connectivity& connectivity, const std::vector<int>& faces,
                  const std::vector<int>& curve) {
    SubMesh sub = extract_faces(surface, connectivity, faces);
    Side side;
    side.to_original = std::move(sub.vertex_to_parent);
    std::vector<int> from_surface(size_t(surface.vertex_count()), -1);
    for (size_t v = 0; v < side.to_original.size(); ++v) from_surface[size_t(side.to_original[v])] = int(v);
    side.curve.resize(curve.size());
    for (size_t i = 0; i < curve.size(); ++i) side.curve[i] = from_surface[size_t(curve[i])];
    side.from_original = std::move(from_surface);
    for (int v : curve) side.from_original[size_t(v)] = -1;
    side.mesh = std::move(sub.mesh);
    side.connectivity = Connectivity(side.mesh);
    side.holds_boundary = side.connectivity.boundary_vertex_loops().size() > 1;
    return side;
}

// Angles of the curve's images on the unit circle, lifted along the curve. Where they wind
// clockwise the images are conjugated first (a side whose boundary runs the curve backwards), so
// that both sides increase.
std::vector<double> oriented_angles(std::vector<Complex>& z) {
    std::vector<double> angle(z.size());
    for (int pass = 0; pass < 2; ++pass) {
        angle[0] = std::arg(z[0]);
        for (size_t i = 1; i < z.size(); ++i) angle[i] = angle[i - 1] + std::arg(z[i] * std::conj(z[i - 1]));
        const double winding = angle.back() + std::arg(z[0] * std::conj(z.back())) - angle[0];
        if (std::abs(std::abs(winding) - kTwoPi) > 1e-6)
            fail(SMAP_ERROR_INTERNAL, "the curve's image winds " + std::to_string(winding / kTwoPi) +
                                          " times around the circle instead of once");
        if (winding > 0.0) break;
        for (Complex& w : z) w = std::conj(w);
    }
    return angle;
}

Complex on_circle(double angle) { return Complex(std::cos(angle), std::sin(angle)); }

// Moves weighted points of the unit circle by the disk automorphism w -> (w - b) / (1 - conj(b) w)
// that puts their weighted mean at the origin (their conformal barycentre, Douady and Earle), and
// returns the point of the disk it sends to the origin. Newton steps: to first order the mean
// moves by b - conj(b) s, s the weighted mean of w^2; steps are capped at |b| = 0.5.
Complex balance_points(std::vector<Complex>& w, const std::vector<double>& weights) {
    double total = 0.0;
    for (double x : weights) total += x;
    Moebius moved = Moebius::identity();
    for (int it = 0; it < kMaxBalanceSteps; ++it) {
        Complex mean = 0.0, square = 0.0;
        for (size_t k = 0; k < w.size(); ++k) {
            mean += weights[k] * w[k];
            square += weights[k] * w[k] * w[k];
        }
        mean /= total;
        square /= total;
        if (std::abs(mean) < kBalanceTolerance) break;
        const double p = square.real(), q = square.imag();
        const double det = 1.0 - p * p - q * q;
        Complex b = det > 1e-12 ? Complex(((1.0 + p) * mean.real() + q * mean.imag()) / det,
                                          (q * mean.real() + (1.0 - p) * mean.imag()) / det)
                                : mean;
        if (std::abs(b) > 0.5) b *= 0.5 / std::abs(b);
        for (Complex& z : w) z = (z - b) / (1.0 - std::conj(b) * z);
        moved = Moebius::disk_recentre(b) * moved;
    }
    return moved.inverse()(Complex(0.0));
}

// The samples' values balanced (uniform weights: the samples are uniform on the + circle) and
// lifted again. Values of one Moebius class all reach the same balanced values up to a rotation,
// so the free side's normalization no longer shows in the samples.
void balance_values(std::vector<double>& samples) {
    std::vector<Complex> w(samples.size());
    for (size_t k = 0; k < w.size(); ++k) w[k] = on_circle(samples[k]);
    balance_points(w, std::vector<double>(w.size(), 1.0));
    double lifted = samples[0] = std::arg(w[0]);
    for (size_t k = 1; k < w.size(); ++k) samples[k] = lifted = lifted + std::arg(w[k] * std::conj(w[k - 1]));
}

}  // namespace

void check_curve(const Mesh& mesh, const Connectivity& connectivity, const std::vector<int>& curve) {
    if (curve.size() < 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "a closed curve needs at least 3 vertices, got " + std::to_string(curve.size()));
    std::vector<int> first_position(size_t(mesh.vertex_count()), -1);
    for (size_t i = 0; i < curve.size(); ++i) {
        const int v = curve[i];
        if (v < 0 || v >= mesh.vertex_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE,
                 at(i, v) + " is outside the mesh's " + std::to_string(mesh.vertex_count()) + " vertices");
        if (first_position[size_t(v)] >= 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, at(i, v) + " repeats curve position " +
                                                  std::to_string(first_position[size_t(v)]) +
                                                  ": the curve must be simple (and the first vertex not repeated)");
        first_position[size_t(v)] = int(i);
        if (connectivity.is_boundary_vertex(v))
            fail(SMAP_ERROR_INVALID_ARGUMENT, at(i, v) + " is on the surface's boundary");
    }
    for (size_t i = 0; i < curve.size(); ++i) {
        const size_t j = (i + 1) % curve.size();
        if (find_edge(connectivity, curve[i], curve[j]) < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 at(i, curve[i]) + " and " + at(j, curve[j]) + " are not joined by an edge");
    }
}

CurveSignature curve_signature(const Mesh& mesh, const std::vector<int>& curve, const SignatureOptions& options,
                               const Progress& progress) {
    if (options.samples < 8)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "a signature needs at least 8 samples, got " + std::to_string(options.samples));
    const Connectivity connectivity(mesh);
    check_surface(mesh, connectivity);
    check_curve(mesh, connectivity, curve);
    const int n = mesh.vertex_count();
    check_option_vertices(options, n);

    // On a surface with a boundary the curve is the inner circle of the annulus map, and an
    // interior edge between two of its vertices (a chord) would be drawn inside that circle,
    // outside the annulus: such edges are split first (new vertices are appended, so the curve,
    // the markers and every reported index still refer to the input).
    const Mesh* surface = &mesh;
    Mesh split;
    if (!connectivity.boundary_vertex_loops().empty()) {
        std::vector<int> position(size_t(n), -1);
        for (size_t i = 0; i < curve.size(); ++i) position[size_t(curve[i])] = int(i);
        std::vector<std::pair<int, int>> chords;
        const int m = int(curve.size());
        for (int i = 0; i < m; ++i)
            connectivity.for_each_neighbor(curve[size_t(i)], [&](int u) {
                const int j = position[size_t(u)];
                if (j > i && j != i + 1 && !(i == 0 && j == m - 1)) chords.push_back({curve[size_t(i)], u});
            });
        if (!chords.empty()) {
            split = mesh;
            for (const auto& chord : chords) split = split_edge(split, chord.first, chord.second, 0.5).mesh;
            surface = &split;
        }
    }
    std::unique_ptr<Connectivity> split_connectivity;
    if (surface != &mesh) split_connectivity = std::make_unique<Connectivity>(*surface);
    const Connectivity& around = split_connectivity ? *split_connectivity : connectivity;
    // The two sides: the faces reached from the face left of the curve's first edge without
    // crossing the curve, and the rest. Each side's faces, extracted, are one patch bounded by
    // the curve (every curve vertex is in one fan of each side), so no cut is needed.
    std::vector<char> crossing(size_t(around.edge_count()), 0);
    for (size_t i = 0; i < curve.size(); ++i)
        crossing[size_t(find_edge(around, curve[i], curve[(i + 1) % curve.size()]))] = 1;
    const int first_edge = find_halfedge(around, curve[0], curve[1]);
    std::vector<char> on_left(size_t(surface->face_count()), 0);
    std::vector<int> stack = {Connectivity::face_of(first_edge)};
    on_left[size_t(stack[0])] = 1;
    while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        for (int k = 0; k < 3; ++k) {
            const int o = around.opposite(3 * f + k);
            if (o < 0 || crossing[size_t(around.edge_of(3 * f + k))]) continue;
            const int g = Connectivity::face_of(o);
            if (!on_left[size_t(g)]) {
                on_left[size_t(g)] = 1;
                stack.push_back(g);
            }
        }
    }
    std::vector<int> left_faces, right_faces;
    for (int f = 0; f < surface->face_count(); ++f) (on_left[size_t(f)] ? left_faces : right_faces).push_back(f);
    if (right_faces.empty()) fail(SMAP_ERROR_INTERNAL, "the curve does not separate the surface");
    // The two sides are independent until the - side's balancing: each is extracted and mapped
    // on its own thread where there are two (core/parallel.h; progress is reported from the
    // calling thread only).
    Side left, right;
    parallel_team(2, [&](int member, int team, TeamBarrier&) {
        if (member == 0) left = extract_side(*surface, around, left_faces, curve);
        if (member == 1 || team == 1) right = extract_side(*surface, around, right_faces, curve);
    });
    progress.report(0.1);

    CurveSignature r;
    r.closed_surface = !left.holds_boundary && !right.holds_boundary;
    const Side* plus = &left;
    const Side* minus = &right;
    std::vector<Complex> plus_z(curve.size()), minus_z(curve.size());
    const auto no_interior_vertex = [&](const Side& s, const char* which) {
        if (s.to_original.size() > s.curve.size()) return;  // the curve's vertices are distinct
        fail(SMAP_ERROR_BAD_GEOMETRY,
             std::string("the ") + which + " side of the curve has no vertex off the curve; refine the mesh there");
    };
    std::function<void()> map_plus;  // the + side's map, set by the case below
    if (r.closed_surface) {
        if (options.marker >= 0) {
            if (right.from_original[size_t(options.marker)] >= 0)
                std::swap(plus, minus);
            else if (left.from_original[size_t(options.marker)] < 0)
                fail(SMAP_ERROR_INVALID_ARGUMENT,
                     "marker " + std::to_string(options.marker) + " is on the curve; it must lie on one side of it");
        }
        r.plus_side = plus == &left ? "left" : "right";
        no_interior_vertex(*plus, "+");
        no_interior_vertex(*minus, "-");
        conformal::DiskMapOptions plus_options;
        if (options.marker >= 0) plus_options.marker = plus->from_original[size_t(options.marker)];
        if (options.direction_vertex >= 0) {
            int d = plus->from_original[size_t(options.direction_vertex)];
            if (d < 0)  // a vertex of the curve: its copy on the + side
                for (size_t i = 0; i < curve.size(); ++i)
                    if (curve[i] == options.direction_vertex) d = plus->curve[i];
            if (d < 0)
                fail(SMAP_ERROR_INVALID_ARGUMENT, "direction vertex " + std::to_string(options.direction_vertex) +
                                                      " is not on the marker's side of the curve");
            plus_options.direction_vertex = d;
        }
        map_plus = [&, plus_options] {
            const conformal::DiskMapResult pm =
                conformal::disk_map(plus->mesh, plus->connectivity, plus_options, progress.sub(0.1, 0.45));
            for (size_t i = 0; i < curve.size(); ++i) {
                const Vec2& p = pm.uv[size_t(plus->curve[i])];
                plus_z[i] = Complex(p.x(), p.y());
            }
            r.marker = plus->to_original[size_t(pm.marker)];
            r.direction_vertex = options.direction_vertex;
        };
    } else {
        if (right.holds_boundary) std::swap(plus, minus);  // + is the annulus
        r.plus_side = plus == &left ? "left" : "right";
        no_interior_vertex(*minus, "disk");
        conformal::AnnulusMapOptions annulus_options;
        annulus_options.inner_vertex = plus->curve[0];
        if (options.boundary_marker >= 0) {
            const int b = plus->from_original[size_t(options.boundary_marker)];
            if (b < 0 || !connectivity.is_boundary_vertex(options.boundary_marker))
                fail(SMAP_ERROR_INVALID_ARGUMENT, "boundary marker " + std::to_string(options.boundary_marker) +
                                                      " is not on the surface's boundary");
            annulus_options.marker = b;
        } else {
            int lowest = -1;
            for (size_t v = 0; v < plus->to_original.size(); ++v)
                if (plus->to_original[v] < n && connectivity.is_boundary_vertex(plus->to_original[v]) &&
                    (lowest < 0 || plus->to_original[v] < plus->to_original[size_t(lowest)]))
                    lowest = int(v);
            annulus_options.marker = lowest;
        }
        map_plus = [&, annulus_options] {
            const conformal::AnnulusMapResult am =
                conformal::annulus_map(plus->mesh, plus->connectivity, annulus_options, progress.sub(0.1, 0.45));
            for (size_t i = 0; i < curve.size(); ++i) {
                const Vec2& p = am.uv[size_t(plus->curve[i])];
                plus_z[i] = Complex(p.x(), p.y()) / std::abs(Complex(p.x(), p.y()));
            }
            r.boundary_marker = plus->to_original[size_t(am.marker)];
            r.modulus = am.modulus;
        };
    }
    // The - side's first disk map does not depend on the + side's.
    const Connectivity& minus_c = minus->connectivity;
    conformal::DiskMapOptions minus_options;
    conformal::DiskMapResult mm;
    parallel_team(2, [&](int member, int team, TeamBarrier&) {
        if (member == 0) map_plus();
        if (member == 1 || team == 1) mm = conformal::disk_map(minus->mesh, minus_c, minus_options, Progress());
    });
    progress.report(0.7);
    r.plus_angles = oriented_angles(plus_z);

    // The - side: a disk map from its deepest vertex, then, where the + side's measure seen
    // through it is far from balanced (its conformal barycentre beyond kRemarkRadius), again from
    // the vertex nearest that barycentre. From a marker far from the conformal centre a long
    // side's far end is crowded onto arcs the map cannot resolve; the + side's measure, carried
    // over the curve, says where the centre is.
    const size_t m = curve.size();
    std::vector<double> plus_arcs(m);
    for (size_t i = 0; i < m; ++i) {
        const double next = i + 1 < m ? r.plus_angles[i + 1] : r.plus_angles[0] + kTwoPi;
        const double previous = i > 0 ? r.plus_angles[i - 1] : r.plus_angles[m - 1] - kTwoPi;
        plus_arcs[i] = 0.5 * (next - previous);
    }
    const auto take_minus = [&] {
        for (size_t i = 0; i < m; ++i) {
            const Vec2& q = mm.uv[size_t(minus->curve[i])];
            minus_z[i] = Complex(q.x(), q.y());
        }
    };
    take_minus();
    std::vector<Complex> carried = minus_z;
    const Complex centre = balance_points(carried, plus_arcs);
    if (options.balance && std::abs(centre) > kRemarkRadius) {
        int nearest = -1;
        std::vector<char> on_curve(size_t(minus->mesh.vertex_count()), 0);
        for (int v : minus->curve) on_curve[size_t(v)] = 1;
        for (int v = 0; v < minus->mesh.vertex_count(); ++v)
            if (!on_curve[size_t(v)] &&
                (nearest < 0 || std::abs(Complex(mm.uv[size_t(v)].x(), mm.uv[size_t(v)].y()) - centre) <
                                    std::abs(Complex(mm.uv[size_t(nearest)].x(), mm.uv[size_t(nearest)].y()) - centre)))
                nearest = v;
        minus_options.marker = nearest;
        mm = conformal::disk_map(minus->mesh, minus_c, minus_options, progress.sub(0.7, 0.95));
        take_minus();
    }
    const int minus_marker = minus->to_original[size_t(mm.marker)];
    r.minus_marker = minus_marker < n ? minus_marker : -1;  // -1: a vertex a chord split added
    r.plus_vertices = plus->mesh.vertex_count();
    r.minus_vertices = minus->mesh.vertex_count();

    // Orient both sides to increase along the curve; conjugating a side's points keeps them on
    // the chords the maps draw.
    r.minus_angles = oriented_angles(minus_z);
    const double plus_base = std::floor(r.plus_angles[0] / kTwoPi) * kTwoPi;
    for (double& a : r.plus_angles) a -= plus_base;
    const double minus_base = std::floor(r.minus_angles[0] / kTwoPi) * kTwoPi;
    for (double& a : r.minus_angles) a -= minus_base;

    // Sample: for each angle, the + chord its ray crosses, the fraction s along it, and the point
    // at fraction s of the - chord. The lifted + angles cover [start, start + 2 pi): the samples
    // are visited in that order, from the first angle at or after `start`.
    const int N = options.samples;
    r.samples.resize(size_t(N));
    const double start = r.plus_angles[0];
    const int first = int(std::ceil(start / kTwoPi * N)) % N;
    size_t edge = 0;  // the chord from vertex edge to edge + 1 (vertex m is vertex 0, a turn later)
    const auto plus_angle = [&](size_t i) { return i < m ? r.plus_angles[i] : r.plus_angles[0] + kTwoPi; };
    for (int step = 0; step < N; ++step) {
        const int k = (first + step) % N;
        const bool wrapped = kTwoPi * k / N < start;
        const double theta = kTwoPi * k / N + (wrapped ? kTwoPi : 0.0);
        while (edge + 1 < m && plus_angle(edge + 1) <= theta) ++edge;
        const size_t i = edge, j = (edge + 1) % m;
        const Complex e = on_circle(theta);
        const Complex zi = plus_z[i], d = plus_z[j] - plus_z[i];
        const double denominator = (std::conj(e) * d).imag();
        double s = denominator != 0.0 ? -(std::conj(e) * zi).imag() / denominator : 0.0;
        s = std::clamp(s, 0.0, 1.0);
        const Complex w = (1.0 - s) * minus_z[i] + s * minus_z[j];
        r.samples[size_t(k)] = r.minus_angles[i] + std::arg(w * std::conj(minus_z[i])) - (wrapped ? kTwoPi : 0.0);
    }
    if (options.balance) balance_values(r.samples);
    const double sample_base = std::floor(r.samples[0] / kTwoPi) * kTwoPi;
    for (double& v : r.samples) v -= sample_base;
    r.density = signature_density(r.samples);
    progress.report(1.0);
    return r;
}

CurveSignature polyline_signature(const Mesh& mesh, const std::vector<PathPoint>& curve,
                                  const SignatureOptions& options, const Progress& progress) {
    if (options.samples < 8)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "a signature needs at least 8 samples, got " + std::to_string(options.samples));
    const Connectivity connectivity(mesh);
    check_surface(mesh, connectivity);
    if (curve.size() < 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "a closed curve needs at least 3 points, got " + std::to_string(curve.size()));
    const PathSplit split = split_along_path(mesh, connectivity, curve, true);
    for (size_t i = 0; i < curve.size(); ++i) {
        const PathPoint& p = curve[i];
        const bool on_boundary = p.b == -1 ? connectivity.is_boundary_vertex(p.a)
                                           : connectivity.is_boundary_edge(find_edge(connectivity, p.a, p.b));
        if (on_boundary) fail(SMAP_ERROR_INVALID_ARGUMENT, describe_path_point(i, p) + " is on the surface's boundary");
    }
    const int n = mesh.vertex_count();
    check_option_vertices(options, n);
    CurveSignature r = curve_signature(split.mesh, split.path_vertices, options, progress);
    for (int* v : {&r.marker, &r.direction_vertex, &r.minus_marker, &r.boundary_marker})
        if (*v >= n) *v = -1;
    return r;
}

std::vector<double> signature_density(const std::vector<double>& samples) {
    const size_t N = samples.size();
    std::vector<double> density(N);
    const double h = kTwoPi / double(N);
    for (size_t k = 0; k < N; ++k) {
        const double next = k + 1 < N ? samples[k + 1] : samples[0] + kTwoPi;
        const double previous = k > 0 ? samples[k - 1] : samples[N - 1] - kTwoPi;
        density[k] = (next - previous) / (2.0 * h);
    }
    return density;
}

double evaluate_signature(const std::vector<double>& samples, double theta) {
    const size_t N = samples.size();
    const double h = kTwoPi / double(N);
    const double turns = std::floor(theta / kTwoPi);
    const double t = (theta - turns * kTwoPi) / h;
    size_t k = size_t(t);
    if (k >= N) k = N - 1;
    const double f = t - double(k);
    const double a = samples[k], b = k + 1 < N ? samples[k + 1] : samples[0] + kTwoPi;
    return (1.0 - f) * a + f * b + turns * kTwoPi;
}

double evaluate_density(const std::vector<double>& density, double theta) {
    const size_t N = density.size();
    const double h = kTwoPi / double(N);
    const double t = (theta - std::floor(theta / kTwoPi) * kTwoPi) / h;
    size_t k = size_t(t);
    if (k >= N) k = N - 1;
    const double f = t - double(k);
    return (1.0 - f) * density[k] + f * density[(k + 1) % N];
}

void check_signature_samples(const std::vector<double>& samples, const char* what) {
    if (samples.size() < 8)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             std::string(what) + " needs at least 8 samples, got " + std::to_string(samples.size()));
    for (size_t k = 0; k < samples.size(); ++k) {
        if (!std::isfinite(samples[k]))
            fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(what) + " sample " + std::to_string(k) + " is not finite");
        if (k > 0 && !(samples[k] > samples[k - 1]))
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 std::string(what) + " sample " + std::to_string(k) + " does not increase: a signature is monotone");
    }
    if (!(samples.back() < samples.front() + kTwoPi))
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             std::string(what) + " spans 2 pi or more from its first sample to its last: one turn is at most 2 pi");
}

}  // namespace smap::signature
