#include "mesh/geometry.h"
#include "core/numbers.h"
#include "mesh/primitives.h"
#include "location/cover_location.h"
#include "uniformization/uniformization.h"
#include "test_support.h"

#include <doctest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

using namespace smap;
using namespace smap::uniformization;
using namespace smap::location;

namespace {


double max_gluing_error(const FundamentalDomain& d) {
    return *std::max_element(d.side_gluing_error.begin(), d.side_gluing_error.end());
}

// Gauss-Bonnet from a hyperbolic layout itself: each disk triangle's hyperbolic side lengths from
// its Poincare-disk corners, d(z, w) = 2 artanh |z - w| / |1 - conj(w) z|, and its area by
// L'Huilier's formula, summed over the fundamental domain.
double hyperbolic_layout_area(const FundamentalDomain& d) {
    double area = 0.0;
    for (const Face& f : d.cut.disk.faces) {
        double side[3];
        for (int k = 0; k < 3; ++k) {
            const Complex z = d.position[size_t(f[size_t(k)])], w = d.position[size_t(f[size_t((k + 1) % 3)])];
            side[k] = 2.0 * std::atanh(std::abs(z - w) / std::abs(1.0 - std::conj(w) * z));
        }
        const double s = 0.5 * (side[0] + side[1] + side[2]);
        area += 4.0 * std::atan(std::sqrt(std::max(0.0, std::tanh(s / 2) * std::tanh((s - side[0]) / 2) *
                                                            std::tanh((s - side[1]) / 2) * std::tanh((s - side[2]) / 2))));
    }
    return area;
}

// Layout triangles that are clockwise in the plane or the disk (the disk model is conformal, so
// its orientation is the plane's).
int clockwise_layout_triangles(const FundamentalDomain& d) {
    int count = 0;
    for (const Face& f : d.cut.disk.faces) {
        const Complex a = d.position[size_t(f[0])], b = d.position[size_t(f[1])], c = d.position[size_t(f[2])];
        count += std::imag(std::conj(b - a) * (c - a)) <= 0.0;
    }
    return count;
}

// Ratio of the shortest to the second shortest independent period, and the cosine of the angle
// between them.
std::pair<double, double> reduced_lattice_shape(const FundamentalDomain& d) {
    const auto w = reduced_periods(d);
    return {std::abs(w[0]) / std::abs(w[1]), std::real(w[0] * std::conj(w[1])) / (std::abs(w[0]) * std::abs(w[1]))};
}

double torus_modulus_error(double R, double r, int resolution, const UniformizeOptions& options = {}) {
    const Uniformization u = uniformize(make_torus(R, r, resolution), options);
    REQUIRE(u.metric.converged);
    const double modulus = r / std::sqrt(R * R - r * r);
    const double expected = std::min(modulus, 1.0 / modulus);
    const auto shape = reduced_lattice_shape(u.domain);
    CHECK(std::abs(shape.second) < 2e-3);  // rectangular
    return std::abs(shape.first / expected - 1.0);
}

}  // namespace

TEST_SUITE("uniformization") {

TEST_CASE("uniformization_flat_torus_has_the_modulus_of_the_torus_of_revolution") {
    for (auto Rr : {std::array<double, 2>{1.0, 0.5}, {1.0, 0.3}, {2.0, 1.2}}) {
        const double coarse = torus_modulus_error(Rr[0], Rr[1], 64);
        const double fine = torus_modulus_error(Rr[0], Rr[1], 128);
        MESSAGE("R " << Rr[0] << " r " << Rr[1] << ": modulus relative error " << coarse << " (64), " << fine << " (128)");
        CHECK(fine < 1e-3);
        CHECK(fine < coarse);
    }
}

TEST_CASE("uniformization_flat_layout_is_congruent_and_its_deck_translations_glue_the_sides") {
    const Mesh torus = make_torus(1.0, 0.4, 40);
    const Uniformization u = uniformize(torus);
    const FundamentalDomain& d = u.domain;
    CHECK(d.geometry == Geometry::Euclidean);
    CHECK(d.side_count() == 4);
    MESSAGE("flat: edge error " << d.edge_length_error << ", gluing " << max_gluing_error(d) << ", relation " << d.relation_error);
    CHECK(d.edge_length_error < 1e-10);
    CHECK(max_gluing_error(d) < 1e-8);
    CHECK(d.relation_error < 1e-8);
    for (int s = 0; s < 4; ++s) CHECK(d.deck[size_t(s)].distance(d.deck[size_t(d.cut.side_partner[size_t(s)])].inverse()) < 1e-8);
}

TEST_CASE("uniformization_hyperbolic_layout_glues_sides_by_disk_isometries_and_satisfies_the_relation") {
    for (int g : {2, 3}) {
        const Uniformization u = uniformize(make_genus_surface(g, 24));
        const FundamentalDomain& d = u.domain;
        INFO("genus " << g);
        MESSAGE("genus " << g << ": " << u.metric.iterations << " iterations, edge error " << d.edge_length_error << ", gluing "
                         << max_gluing_error(d) << ", relation " << d.relation_error << ", max |z| " << d.max_radius);
        CHECK(d.geometry == Geometry::Hyperbolic);
        CHECK(d.side_count() == 4 * g);
        CHECK(d.max_radius < 1.0);
        CHECK(d.edge_length_error < 1e-9);
        CHECK(max_gluing_error(d) < 1e-8);
        CHECK(d.relation_error < 1e-8);
        CHECK(metric_area(u.loops.mesh, Geometry::Hyperbolic, u.metric.halfedge_length) ==
              doctest::Approx(4 * kPi * (g - 1)).epsilon(1e-6));
        // Gauss-Bonnet from the layout itself (hyperbolic_layout_area).
        const double layout_area = hyperbolic_layout_area(d);
        CAPTURE(layout_area);
        CHECK(std::abs(layout_area / (4 * kPi * (g - 1)) - 1.0) < 1e-8);
        for (const Moebius& T : d.deck) {
            CHECK(T.disk_isometry_defect() < 1e-10);
            // Deck transformations are hyperbolic (no fixed point inside): |trace| > 2.
            CHECK(std::abs(T.a + T.d) > 2.0);
        }
    }
}

TEST_CASE("uniformization_walking_across_every_edge_meets_the_same_points_in_the_universal_cover") {
    for (int g : {1, 2}) {
        const Uniformization u = uniformize(g == 1 ? make_torus(1.0, 0.45, 30) : make_genus_surface(2, 20));
        const FundamentalDomain& d = u.domain;
        const Mesh& surface = u.loops.mesh;
        double worst = 0.0;
        int crossings = 0;
        for (int f = 0; f < surface.face_count(); ++f)
            for (int k = 0; k < 3; ++k) {
                const CoverFace next = cross_edge(d, f, k, Moebius::identity());
                if (!(next.copy.distance(Moebius::identity()) < 1e-12)) ++crossings;
                // The shared edge's endpoints seen from both faces.
                const int a = surface.faces[size_t(f)][size_t(k)], b = surface.faces[size_t(f)][size_t((k + 1) % 3)];
                for (int corner = 0; corner < 3; ++corner) {
                    const int v = surface.faces[size_t(next.face)][size_t(corner)];
                    if (v != a && v != b) continue;
                    std::array<double, 3> here = {0, 0, 0}, there = {0, 0, 0};
                    here[size_t(v == a ? k : (k + 1) % 3)] = 1.0;
                    there[size_t(corner)] = 1.0;
                    const Complex p = cover_position(d, {f, here, Moebius::identity()});
                    const Complex q = cover_position(d, {next.face, there, next.copy});
                    worst = std::max(worst, std::abs(p - q));
                }
            }
        MESSAGE("genus " << g << ": " << crossings << " half-edges cross the cut, worst mismatch " << worst);
        CHECK(crossings > 0);
        CHECK(worst < 1e-8);
        // A point moved into the neighbouring copy and back returns.
        const Complex z = domain_point(d, 0, {0.2, 0.3, 0.5});
        const Complex there = to_neighbouring_copy(d, 0, z);
        CHECK(std::abs(to_neighbouring_copy(d, d.cut.side_partner[0], there) - z) < 1e-10);
    }
}

TEST_CASE("uniformization_local_charts_across_the_cut_agree_with_the_universal_cover_up_to_a_rigid_motion") {
    for (int g : {1, 2}) {
        const Uniformization u = uniformize(g == 1 ? make_torus(1.0, 0.45, 30) : make_genus_surface(2, 20));
        const FundamentalDomain& d = u.domain;
        const Mesh& surface = u.loops.mesh;
        // A chart around a face on the cut, so that it spans two copies of the domain.
        int centre = -1;
        for (int h = 0; h < 3 * surface.face_count() && centre < 0; ++h)
            if (d.side_of_halfedge[size_t(h)] >= 0) centre = h / 3;
        const std::vector<int> faces = grow_disk_face_set(surface, centre, 120);
        const Chart chart = build_chart(surface, u.metric, faces, centre);
        // The same faces walked in the universal cover from the centre face (breadth first
        // through cross_edge, staying inside the face set).
        std::vector<int> local_face(size_t(surface.face_count()), -1);
        for (size_t i = 0; i < faces.size(); ++i) local_face[size_t(faces[i])] = int(i);
        std::vector<Moebius> copy(faces.size());
        std::vector<char> reached(faces.size(), 0);
        std::vector<int> queue = {centre};
        reached[size_t(local_face[size_t(centre)])] = 1;
        int crossed = 0;
        for (size_t q = 0; q < queue.size(); ++q) {
            const int f = queue[q];
            for (int k = 0; k < 3; ++k) {
                const CoverFace next = cross_edge(d, f, k, copy[size_t(local_face[size_t(f)])]);
                const int i = local_face[size_t(next.face)];
                if (i < 0 || reached[size_t(i)]) continue;
                reached[size_t(i)] = 1;
                copy[size_t(i)] = next.copy;
                crossed += d.side_of_halfedge[size_t(3 * f + k)] >= 0;
                queue.push_back(next.face);
            }
        }
        REQUIRE(queue.size() == faces.size());
        CHECK(crossed > 0);
        // The rigid motion taking the centre face's cover positions onto the chart.
        const Face& lc = chart.local_faces[0];
        const Complex p0 = cover_position(d, {centre, {1, 0, 0}, Moebius::identity()});
        const Complex p1 = cover_position(d, {centre, {0, 1, 0}, Moebius::identity()});
        const Moebius M = rigid_motion(d.geometry, p0, p1, chart.position[size_t(lc[0])], chart.position[size_t(lc[1])]);
        double worst = 0.0;
        for (size_t i = 0; i < faces.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                std::array<double, 3> w = {0, 0, 0};
                w[size_t(k)] = 1.0;
                const Complex in_cover = cover_position(d, {faces[i], w, copy[i]});
                worst = std::max(worst, std::abs(M(in_cover) - chart.position[size_t(chart.local_faces[i][size_t(k)])]));
            }
        MESSAGE("genus " << g << ": chart of " << faces.size() << " faces, " << crossed << " cut crossings, worst mismatch " << worst);
        CHECK(worst < 1e-9);
    }
}

TEST_CASE("uniformization_isometric_inputs_give_the_same_closed_geodesic_lengths") {
    // The translation length 2 acosh(|tr T| / 2) of a deck transformation is the length of the
    // closed geodesic in its homotopy class: an invariant of the metric.
    const Mesh surface = make_genus_surface(2, 20);
    Mesh moved = surface;
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    for (Vec3& p : moved.positions) p = 2.5 * (rotation * p) + Vec3(1, -2, 0.5);
    const Uniformization a = uniformize(surface), b = uniformize(moved);
    REQUIRE(a.domain.side_count() == b.domain.side_count());
    for (int s = 0; s < a.domain.side_count(); ++s) {
        const double la = 2 * std::acosh(std::abs(a.domain.deck[size_t(s)].a + a.domain.deck[size_t(s)].d) / 2);
        const double lb = 2 * std::acosh(std::abs(b.domain.deck[size_t(s)].a + b.domain.deck[size_t(s)].d) / 2);
        CHECK(la == doctest::Approx(lb).epsilon(1e-8));
    }
}

TEST_CASE("uniformization_retriangulated_surface_has_the_same_shortest_geodesic_lengths") {
    // Basis-independent invariants: the shortest translation lengths among the deck
    // transformations and their products of two (words of length <= 2 in the generators and
    // their inverses), which on these surfaces include the systole.
    auto shortest = [](const FundamentalDomain& d) {
        std::vector<double> lengths;
        std::vector<Moebius> words = d.deck;
        for (const Moebius& A : d.deck)
            for (const Moebius& B : d.deck) words.push_back(A * B);
        for (const Moebius& W : words) {
            const double trace = std::abs(W.a + W.d);
            if (trace > 2.0 + 1e-9) lengths.push_back(2 * std::acosh(trace / 2));
        }
        std::sort(lengths.begin(), lengths.end());
        return lengths;
    };
    // Two triangulations of the surface (polygonized at 64 and 96 cells per unit): invariants
    // within 1e-3, and closer than those of a coarser one (40), as refinement converges.
    const auto coarse = shortest(uniformize(make_genus_surface(2, 40)).domain);
    const auto medium = shortest(uniformize(make_genus_surface(2, 64)).domain);
    const auto fine = shortest(uniformize(make_genus_surface(2, 96)).domain);
    MESSAGE("shortest closed geodesics (40, 64, 96): " << coarse[0] << ", " << medium[0] << ", " << fine[0] << "; "
                                                       << coarse[2] << ", " << medium[2] << ", " << fine[2]);
    for (size_t k : {size_t(0), size_t(2)}) {
        CHECK(medium[k] == doctest::Approx(fine[k]).epsilon(1e-3));
        CHECK(std::abs(medium[k] - fine[k]) < std::abs(coarse[k] - medium[k]));
    }
}

TEST_CASE("uniformization_delaunay_flipped_metric_lays_out_the_torus_with_the_same_modulus") {
    // Solving on the intrinsic Delaunay triangulation and carrying the metric back to the mesh
    // discretizes the same conformal structure as the mesh's own triangulation.
    UniformizeOptions always;
    always.metric.flips = FlipPolicy::Always;
    const Uniformization u = uniformize(make_torus(1.0, 0.5, 64), always);
    CHECK(u.metric.converged);
    CHECK(u.metric.flips > 0);
    CHECK(max_gluing_error(u.domain) < 1e-8);
    CHECK(u.domain.edge_length_error < 1e-8);
    const double error = torus_modulus_error(1.0, 0.5, 64, always);
    MESSAGE("modulus relative error with Delaunay flips " << error << " (64)");
    CHECK(error < 2e-3);
}

TEST_CASE("uniformization_of_a_torus_with_uneven_resolution_keeps_the_modulus_on_the_common_subdivision") {
    // Half the torus refined by three rounds of centroid insertion (needles and fans of slivers
    // beside untouched cells): solved with flips, the metric has no straight realization on
    // these triangles and is drawn on the common subdivision. The lattice must still be the
    // torus of revolution's, the layout must cover the input's area once (the flat metric keeps
    // the area) with every triangle counter-clockwise.
    const double R = 1.0, r = 0.5;
    Mesh torus = make_torus(R, r, 48);
    for (int round = 0; round < 3; ++round) {
        std::vector<Face> faces;
        for (const Face& f : torus.faces) {
            const Vec3 centre = (torus.positions[size_t(f[0])] + torus.positions[size_t(f[1])] + torus.positions[size_t(f[2])]) / 3.0;
            if (centre.x() <= 0.0) {
                faces.push_back(f);
                continue;
            }
            const int c = torus.vertex_count();
            torus.positions.push_back(centre);
            faces.push_back({f[0], f[1], c});
            faces.push_back({f[1], f[2], c});
            faces.push_back({f[2], f[0], c});
        }
        torus.faces = faces;
    }
    UniformizeOptions always;
    always.metric.flips = FlipPolicy::Always;
    const Uniformization u = uniformize(torus, always);
    const double modulus = r / std::sqrt(R * R - r * r);
    const auto shape = reduced_lattice_shape(u.domain);
    const double error = std::abs(shape.first / std::min(modulus, 1.0 / modulus) - 1.0);
    double layout_area = 0.0;
    for (const Face& f : u.domain.cut.disk.faces) {
        const Complex a = u.domain.position[size_t(f[0])], b = u.domain.position[size_t(f[1])], c = u.domain.position[size_t(f[2])];
        layout_area += 0.5 * std::imag(std::conj(b - a) * (c - a));
    }
    MESSAGE("uneven torus: " << u.metric.flips << " flips, " << u.subdivision_vertices << " vertices added, modulus error "
                             << error << ", angle " << shape.second << ", area ratio " << layout_area / total_area(torus));
    CHECK(u.subdivision_vertices > 0);
    CHECK(u.metric.converged);
    CHECK(clockwise_layout_triangles(u.domain) == 0);
    CHECK(std::abs(layout_area / total_area(torus) - 1.0) < 1e-9);
    CHECK(max_gluing_error(u.domain) < 1e-8);
    CHECK(u.domain.edge_length_error < 1e-10);
    // Vertex scaling gives each inserted vertex its own scale factor, a discrete conformal class
    // that differs from the smooth torus's by about 1% on this mesh (the mesh's discretization,
    // not the drawing's, which the checks above measure exactly).
    CHECK(std::abs(shape.second) < 1e-3);
    CHECK(error < 0.02);
}

TEST_CASE("uniformization_lays_out_jittered_tori_with_angles_near_180_degrees_on_their_own_mesh") {
    // The metric comes from the intrinsic Delaunay triangulation (the mesh's own has none), and
    // the layout is still drawn on the mesh: congruent triangles, sides glued by translations.
    double worst_gluing = 0.0, worst_edge = 0.0;
    for (int aspect : {1, 3})
        for (unsigned seed = 0; seed < 4; ++seed) {
            const Mesh torus = smap::test::jittered_torus(1.0, 0.4, 20 * aspect, 20, 0.49, seed);
            const Uniformization u = uniformize(torus);
            INFO("aspect " << aspect << " seed " << seed);
            CHECK(u.metric.converged);
            CHECK(u.domain.side_count() == 4);
            worst_gluing = std::max(worst_gluing, max_gluing_error(u.domain));
            worst_edge = std::max(worst_edge, u.domain.edge_length_error);
        }
    MESSAGE("jittered tori: worst gluing error " << worst_gluing << ", worst edge length error " << worst_edge);
    CHECK(worst_gluing < 1e-8);
    CHECK(worst_edge < 1e-8);
}

TEST_CASE("uniformization_splits_mesh_edges_the_delaunay_metric_cannot_straighten_and_solves_again") {
    // On this genus-3 surface, solved on the intrinsic Delaunay triangulation, a few quads of the
    // loops' mesh (split vertices with straight angles) are not convex in the new metric, so
    // their mesh edges have no straight realization. Asked to, the pipeline splits them (the
    // shape stays) and solves again; the result is exact on the refined mesh.
    const Mesh surface = make_genus_surface(3, 40);
    UniformizeOptions splits;
    splits.metric.flips = FlipPolicy::Always;
    splits.max_refinements = 3;
    const Uniformization u = uniformize(surface, splits);
    CHECK(u.refined_edges > 0);
    CHECK(u.subdivision_vertices == 0);
    CHECK(u.metric.converged);
    CHECK(u.metric.inexact_edges.empty());
    CHECK(u.metric.total_area == doctest::Approx(8 * kPi).epsilon(1e-6));
    CHECK(max_gluing_error(u.domain) < 1e-8);
    CHECK(u.domain.relation_error < 1e-8);
    REQUIRE(u.loops.mesh.vertex_count() > surface.vertex_count());
    for (int v = 0; v < surface.vertex_count(); ++v)
        REQUIRE(u.loops.mesh.positions[size_t(v)] == surface.positions[size_t(v)]);
}

TEST_CASE("uniformization_draws_the_delaunay_metric_exactly_on_the_common_subdivision_with_the_mesh") {
    // The same surface without splits: the metric is drawn on the common subdivision of the
    // mesh and the Delaunay triangulation it was solved on. Checked from the layout alone: area
    // 4 pi (g - 1) from its own hyperbolic triangles (Gauss-Bonnet), no clockwise triangle, the
    // sides glued by isometries that satisfy the group relation; and the refined surface is the
    // input's (its vertices first, every added one on the face it came from).
    const Mesh surface = make_genus_surface(3, 40);
    UniformizeOptions options;
    options.metric.flips = FlipPolicy::Always;
    const Uniformization u = uniformize(surface, options);
    MESSAGE("genus 3: " << u.metric.flips << " flips, " << u.subdivision_vertices << " vertices added, residual "
                        << u.metric.residual << ", edge error " << u.domain.edge_length_error);
    CHECK(u.refined_edges == 0);
    CHECK(u.subdivision_vertices > 0);
    CHECK(u.metric.converged);
    CHECK(u.metric.residual < 1e-9);
    CHECK(u.metric.degenerate_faces == 0);
    CHECK(std::abs(hyperbolic_layout_area(u.domain) / (8 * kPi) - 1.0) < 1e-8);
    CHECK(clockwise_layout_triangles(u.domain) == 0);
    CHECK(u.domain.edge_length_error < 1e-9);
    CHECK(max_gluing_error(u.domain) < 1e-8);
    CHECK(u.domain.relation_error < 1e-8);
    const Mesh& refined = u.loops.mesh;
    CHECK(refined.vertex_count() == topology::system_of_loops(surface).mesh.vertex_count() + u.subdivision_vertices);
    for (int v = 0; v < surface.vertex_count(); ++v)
        REQUIRE(refined.positions[size_t(v)] == surface.positions[size_t(v)]);
    const TopologySummary topology = smap::test::topology_of(refined);
    CHECK(topology.genus == 3);
    CHECK(std::abs(total_area(refined) / total_area(surface) - 1.0) < 1e-12);
}

TEST_CASE("uniformize_refuses_genus_zero_pointing_to_the_sphere_map") {
    try {
        uniformize(make_icosphere(1.0, 2));
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).find("sphere map") != std::string::npos);
    }
}

}  // TEST_SUITE
