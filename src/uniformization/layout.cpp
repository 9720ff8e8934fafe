#include "uniformization/layout.h"

#include "core/error.h"
#include "topology/guiding_metric.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

namespace smap::uniformization {

namespace {

// The face whose vertices are farthest (in edge hops) from the boundary.
int deepest_face(const Mesh& disk, const Connectivity& connectivity) {
    std::vector<int> boundary;
    for (int v = 0; v < disk.vertex_count(); ++v)
        if (connectivity.is_boundary_vertex(v)) boundary.push_back(v);
    const std::vector<int> depth = topology::hop_distance(connectivity, boundary);
    int best = 0, best_depth = -1;
    for (int f = 0; f < disk.face_count(); ++f) {
        const Face& face = disk.faces[size_t(f)];
        const int d = std::min({depth[size_t(face[0])], depth[size_t(face[1])], depth[size_t(face[2])]});
        if (d > best_depth) best_depth = d, best = f;
    }
    return best;
}

}  // namespace

std::array<Complex, 2> reduced_periods(const FundamentalDomain& domain) {
    if (domain.geometry != Geometry::Euclidean || domain.deck.empty())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "reduced_periods: the domain is not flat");
    // Two independent side translations span the lattice (the others are their inverses).
    Complex a = domain.deck[0].b / domain.deck[0].d, b = 0.0;
    for (size_t s = 1; s < domain.deck.size() && std::abs(b) == 0.0; ++s) {
        const Complex t = domain.deck[s].b / domain.deck[s].d;
        if (std::abs(std::imag(t * std::conj(a))) > 1e-9 * std::norm(a)) b = t;
    }
    if (std::abs(b) == 0.0) fail(SMAP_ERROR_NUMERICAL, "reduced_periods: the deck translations do not span a lattice");
    // Reduced when |w1| <= |w2| <= |w2 - k w1| for every integer k.
    for (int round = 0; round < 200; ++round) {
        if (std::abs(a) > std::abs(b)) std::swap(a, b);
        const double m = std::round(std::real(b * std::conj(a)) / std::norm(a));
        if (m == 0.0) break;
        b -= m * a;
    }
    if (std::abs(a) > std::abs(b)) std::swap(a, b);
    if (std::imag(b / a) < 0.0) b = -b;
    return {a, b};
}

std::vector<Complex> lay_out_disk(const Mesh& disk, const Connectivity& connectivity, Geometry geometry,
                                  const std::vector<double>& halfedge_length, int start_face) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<Complex> position(size_t(disk.vertex_count()), Complex(nan, nan));
    std::vector<char> placed(size_t(disk.vertex_count()), 0), done(size_t(disk.face_count()), 0);
    // Each face in its own frame: corner 0 at the origin, corner 1 on the positive real axis.
    auto own_frame = [&](int f) {
        std::array<double, 3> angle;
        const std::array<double, 3> l = {halfedge_length[size_t(3 * f)], halfedge_length[size_t(3 * f + 1)],
                                         halfedge_length[size_t(3 * f + 2)]};
        triangle_angles(geometry, l, angle);
        const Complex B = geometry == Geometry::Euclidean ? l[0] : disk_radius_of_distance(l[0]);
        return std::array<Complex, 3>{0.0, B, place_third_vertex(geometry, 0.0, B, l[2], angle[0])};
    };
    // The placement of a face is a rigid motion of its own frame, found from its neighbour's
    // motion and the edge they share in the two frames. Placing a vertex from the positions of
    // two others instead would turn their rounding into a direction error of about
    // error / |AB|, which chains of short edges multiply (as in the slivers of a common
    // subdivision); composed motions only add up their rounding.
    std::vector<Moebius> motion(size_t(disk.face_count()));
    auto place = [&](int f) {
        const std::array<Complex, 3> frame = own_frame(f);
        for (int k = 0; k < 3; ++k) {
            const int v = disk.faces[size_t(f)][size_t(k)];
            if (!placed[size_t(v)]) position[size_t(v)] = motion[size_t(f)](frame[size_t(k)]), placed[size_t(v)] = 1;
        }
        done[size_t(f)] = 1;
        return frame;
    };
    std::vector<std::array<Complex, 3>> frames(size_t(disk.face_count()));
    frames[size_t(start_face)] = place(start_face);
    std::deque<int> queue = {start_face};
    while (!queue.empty()) {
        const int f = queue.front();
        queue.pop_front();
        for (int k = 0; k < 3; ++k) {
            const int twin = connectivity.opposite(3 * f + k);
            if (twin < 0) continue;
            const int g = Connectivity::face_of(twin);
            if (done[size_t(g)]) continue;
            // The shared edge runs A -> B in g (corners a, a + 1) and B -> A in f (corners k, k + 1).
            const std::array<Complex, 3> frame_g = own_frame(g);
            const int a = twin % 3;
            const Moebius g_to_f = rigid_motion(geometry, frame_g[size_t(a)], frame_g[size_t((a + 1) % 3)],
                                                frames[size_t(f)][size_t((k + 1) % 3)], frames[size_t(f)][size_t(k)]);
            motion[size_t(g)] = motion[size_t(f)] * g_to_f;
            frames[size_t(g)] = place(g);
            queue.push_back(g);
        }
    }
    return position;
}

FundamentalDomain lay_out_fundamental_domain(const topology::DiskCut& cut, const UniformizationMetric& metric,
                                             const Progress& progress) {
    const Mesh& disk = cut.disk;
    if (metric.halfedge_length.size() != 3 * disk.faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "fundamental domain: the metric has " +
                                           std::to_string(metric.halfedge_length.size() / 3) + " faces, the cut " +
                                           std::to_string(disk.faces.size()));
    if (metric.degenerate_faces > 0)
        fail(SMAP_ERROR_NOT_CONVERGED, "fundamental domain: the metric has " + std::to_string(metric.degenerate_faces) +
                                           " faces violating the triangle inequality");
    const int sides = int(cut.corners.size());
    if (sides < 4 || int(cut.side_partner.size()) != sides)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "fundamental domain: the cut has " + std::to_string(sides) + " corners and " +
                                              std::to_string(cut.side_partner.size()) + " side pairs");
    FundamentalDomain domain;
    domain.geometry = metric.geometry;
    domain.cut = cut;
    const Connectivity connectivity(disk);
    progress.report(0.0);
    domain.position = lay_out_disk(disk, connectivity, metric.geometry, metric.halfedge_length,
                                   deepest_face(disk, connectivity));
    for (const Complex& z : domain.position)
        if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "fundamental domain: the cut is not connected");
    if (metric.geometry == Geometry::Hyperbolic) {
        // Centre the polygon's corners around the origin: the deck transformations' matrices
        // then have the smallest entries, and their products (the relation) lose least to
        // rounding.
        std::vector<Complex> corner_points;
        for (int c : cut.corners) corner_points.push_back(domain.position[size_t(cut.boundary[size_t(c)])]);
        const Moebius centring = Moebius::disk_recentre(disk_centroid(corner_points));
        for (Complex& z : domain.position) z = centring(z);
    }
    progress.report(0.6);

    for (int h = 0; h < connectivity.halfedge_count(); ++h) {
        const double laid = model_distance(metric.geometry, domain.position[size_t(connectivity.from(h))],
                                           domain.position[size_t(connectivity.to(h))]);
        domain.edge_length_error = std::max(domain.edge_length_error, std::abs(laid - metric.halfedge_length[size_t(h)]));
    }
    for (const Complex& z : domain.position) domain.max_radius = std::max(domain.max_radius, std::abs(z));

    // Sides of the boundary half-edges.
    const int nb = int(cut.boundary.size());
    domain.side_of_halfedge.assign(size_t(connectivity.halfedge_count()), -1);
    for (int s = 0; s < sides; ++s) {
        const int end = s + 1 < sides ? cut.corners[size_t(s + 1)] : cut.corners[0] + nb;
        for (int i = cut.corners[size_t(s)]; i < end; ++i) {
            const int v = cut.boundary[size_t(i % nb)], w = cut.boundary[size_t((i + 1) % nb)];
            const int h = connectivity.vertex_halfedge(v);
            if (h < 0 || !connectivity.is_boundary_halfedge(h) || connectivity.to(h) != w)
                fail(SMAP_ERROR_INTERNAL, "fundamental domain: boundary vertices " + std::to_string(v) + ", " +
                                              std::to_string(w) + " are not a boundary edge of the disk");
            domain.side_of_halfedge[size_t(h)] = s;
        }
    }

    // The closed surface's connectivity, for walking across the cut.
    std::vector<Face> surface_faces = disk.faces;
    int surface_vertices = 0;
    for (Face& face : surface_faces)
        for (int& v : face) {
            v = cut.disk_to_surface[size_t(v)];
            surface_vertices = std::max(surface_vertices, v + 1);
        }
    const Connectivity surface(surface_faces, surface_vertices);
    domain.surface_opposite.resize(size_t(surface.halfedge_count()));
    for (int h = 0; h < surface.halfedge_count(); ++h) domain.surface_opposite[size_t(h)] = surface.opposite(h);

    // Deck transformations.
    auto side_vertices = [&](int s) {
        const int end = s + 1 < sides ? cut.corners[size_t(s + 1)] : cut.corners[0] + nb;
        std::vector<int> out;
        for (int i = cut.corners[size_t(s)]; i <= end; ++i) out.push_back(cut.boundary[size_t(i % nb)]);
        return out;
    };
    domain.deck.resize(size_t(sides));
    domain.side_gluing_error.assign(size_t(sides), 0.0);
    for (int s = 0; s < sides; ++s) {
        const std::vector<int> here = side_vertices(s), there = side_vertices(cut.side_partner[size_t(s)]);
        if (here.size() != there.size())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "fundamental domain: side " + std::to_string(s) + " has " +
                                                  std::to_string(here.size()) + " vertices, its partner " +
                                                  std::to_string(there.size()));
        const size_t m = here.size() - 1;
        for (size_t k = 0; k <= m; ++k)
            if (cut.disk_to_surface[size_t(here[k])] != cut.disk_to_surface[size_t(there[m - k])])
                fail(SMAP_ERROR_INVALID_ARGUMENT, "fundamental domain: side " + std::to_string(s) +
                                                      " and its partner are not copies of one loop (vertex " +
                                                      std::to_string(k) + ")");
        const Complex p0 = domain.position[size_t(here.front())], p1 = domain.position[size_t(here.back())];
        const Complex q0 = domain.position[size_t(there.back())], q1 = domain.position[size_t(there.front())];
        const Moebius T = metric.geometry == Geometry::Euclidean ? Moebius::translation(p0 - q0)
                                                                 : rigid_motion(metric.geometry, q0, q1, p0, p1);
        domain.deck[size_t(s)] = T;
        for (size_t k = 0; k <= m; ++k)
            domain.side_gluing_error[size_t(s)] =
                std::max(domain.side_gluing_error[size_t(s)],
                         std::abs(T(domain.position[size_t(there[m - k])]) - domain.position[size_t(here[k])]));
    }

    // The relation around the base point.
    Moebius product;
    int k = 0;
    do {
        domain.relation_order.push_back(k);
        product = product * domain.deck[size_t(k)];
        k = (cut.side_partner[size_t(k)] + 1) % sides;
    } while (k != 0 && int(domain.relation_order.size()) <= sides);
    if (int(domain.relation_order.size()) != sides)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "fundamental domain: the corners are not one vertex cycle (" +
                                              std::to_string(domain.relation_order.size()) + " of " +
                                              std::to_string(sides) + ")");
    domain.relation_error = product.distance(Moebius::identity());
    progress.report(1.0);
    return domain;
}

double FundamentalDomain::max_gluing_error() const {
    double worst = 0.0;
    for (double e : side_gluing_error) worst = std::max(worst, e);
    return worst;
}

Complex FundamentalDomain::side_start(int side) const {
    return position[size_t(cut.boundary[size_t(cut.corners[size_t(side)])])];
}

std::vector<Complex> FundamentalDomain::corner_positions() const {
    std::vector<Complex> corners(3 * cut.disk.faces.size());
    for (size_t f = 0; f < cut.disk.faces.size(); ++f)
        for (size_t k = 0; k < 3; ++k) corners[3 * f + k] = position[size_t(cut.disk.faces[f][k])];
    return corners;
}

}  // namespace smap::uniformization
