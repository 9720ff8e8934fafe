#include "mesh/editing.h"
#include "core/numbers.h"
#include "mesh/hand_meshes.h"
#include "mesh/primitives.h"
#include "topology/guiding_metric.h"
#include "topology/handle_tunnel_loops.h"
#include "topology/slice.h"
#include "topology/homotopic_cycles.h"
#include "topology/refinement.h"
#include "topology/shortest_paths.h"

#include <doctest.h>

#include <cmath>

using namespace smap;
using namespace smap::topology;

namespace {

constexpr double kWaistZ = 2.0;

// A tube of radius 1 along z in [0, 4] pinched to radius 0.5 at z = 2 (a Gaussian waist).
Mesh waisted_tube(int resolution) {
    Mesh m = make_cylinder(1.0, 4.0, resolution);
    for (Vec3& p : m.positions) {
        const double r = 1.0 - 0.5 * std::exp(-std::pow((p.z() - kWaistZ) / 0.4, 2.0));
        p.x() *= r;
        p.y() *= r;
    }
    return m;
}

// Boundary loop whose mean satisfies the predicate best (lowest score).
template <class Score>
int boundary_by(const Mesh& m, const Connectivity& c, Score score) {
    const auto loops = c.boundary_vertex_loops();
    int best = -1;
    double best_score = 1e300;
    for (size_t i = 0; i < loops.size(); ++i) {
        Vec3 mean = Vec3::Zero();
        for (int v : loops[i]) mean += m.positions[size_t(v)];
        mean /= double(loops[i].size());
        if (score(mean) < best_score) {
            best_score = score(mean);
            best = int(i);
        }
    }
    return best;
}

double extreme_z(const Mesh& m, const std::vector<int>& cycle, double sign) {
    double z = -1e300;
    for (int v : cycle) z = std::max(z, sign * m.positions[size_t(v)].z());
    return sign * z;
}

double mean_z(const Mesh& m, const std::vector<int>& cycle) {
    double z = 0.0;
    for (size_t k = 1; k < cycle.size(); ++k) z += m.positions[size_t(cycle[k])].z();
    return z / double(cycle.size() - 1);
}

bool is_closed_edge_path(const Connectivity& c, const std::vector<int>& cycle) {
    if (cycle.size() < 4 || cycle.front() != cycle.back()) return false;
    for (size_t k = 1; k < cycle.size(); ++k)
        if (find_edge(c, cycle[k - 1], cycle[k]) < 0) return false;
    return true;
}

// A tube with a hole punched through its side at height z (the faces within 0.25 of a vertex).
Mesh tube_with_hole(const Mesh& tube, double z) {
    int centre = 0;
    for (int v = 0; v < tube.vertex_count(); ++v)
        if ((tube.positions[size_t(v)] - Vec3(1, 0, z)).norm() < (tube.positions[size_t(centre)] - Vec3(1, 0, z)).norm())
            centre = v;
    std::vector<int> faces;
    for (int f = 0; f < tube.face_count(); ++f)
        for (int k : tube.faces[size_t(f)])
            if ((tube.positions[size_t(k)] - tube.positions[size_t(centre)]).norm() < 0.25) {
                faces.push_back(f);
                break;
            }
    return remove_faces(tube, faces).mesh;
}

// The closed polygon through the ring of vertices nearest to height z (by angle around the
// axis): a candidate of the tube's boundary class, so a shortest cycle is at most this long.
double ring_length(const Mesh& m, double z) {
    double nearest = INFINITY;
    for (const Vec3& p : m.positions) nearest = std::min(nearest, std::abs(p.z() - z));
    // One ring: the vertices at the height of the first nearest one (two rings may be as near).
    double height = z;
    for (const Vec3& p : m.positions)
        if (std::abs(std::abs(p.z() - z) - nearest) < 1e-12) {
            height = p.z();
            break;
        }
    std::vector<Vec3> ring;
    for (const Vec3& p : m.positions)
        if (std::abs(p.z() - height) < 1e-12) ring.push_back(p);
    std::sort(ring.begin(), ring.end(),
              [](const Vec3& a, const Vec3& b) { return std::atan2(a.y(), a.x()) < std::atan2(b.y(), b.x()); });
    double length = 0.0;
    for (size_t i = 0; i < ring.size(); ++i) length += (ring[(i + 1) % ring.size()] - ring[i]).norm();
    return length;
}

}  // namespace

TEST_SUITE("topology") {

TEST_CASE("topology_shortest_cycle_homotopic_to_tube_end_runs_through_the_narrow_waist") {
    const Mesh tube = waisted_tube(96);
    const Connectivity c(tube);
    const int bottom = boundary_by(tube, c, [](const Vec3& p) { return p.z(); });
    const HomotopicCycle w = shortest_cycle_homotopic_to_boundary(tube, bottom);
    CHECK(is_closed_edge_path(c, w.cycle));
    const double circumference = 2.0 * kPi * 0.5;
    CAPTURE(w.length);
    CAPTURE(w.slice_points);
    CAPTURE(w.settled_vertices);
    // The mesh ring at the waist is a candidate (1.0048 times the smooth waist's circumference):
    // the shortest cycle is at most that long, and within 0.1% of it.
    const double waist_ring = ring_length(tube, kWaistZ);
    CHECK(w.length <= waist_ring * (1.0 + 1e-12));
    CHECK(w.length > waist_ring * (1.0 - 1e-3));
    CHECK(std::abs(mean_z(tube, w.cycle) - kWaistZ) < 0.15);
    // Divide and conquer: one search per slice point, but far fewer settled vertices than k
    // full searches (each level of the recursion covers the disk about once).
    CHECK(w.dijkstra_runs == w.slice_points);
    CHECK(double(w.settled_vertices) < 0.5 * double(w.slice_points) * double(tube.vertex_count()));
    // The top end gives the same waist.
    const int top = boundary_by(tube, c, [](const Vec3& p) { return -p.z(); });
    const HomotopicCycle w_top = shortest_cycle_homotopic_to_boundary(tube, top);
    CHECK(std::abs(w_top.length / circumference - 1.0) < 0.05);
}

TEST_CASE("topology_guiding_metric_pulls_the_homotopic_cycle_onto_the_sketch") {
    const Mesh tube = waisted_tube(96);
    const Connectivity c(tube);
    const int bottom = boundary_by(tube, c, [](const Vec3& p) { return p.z(); });
    // The guide: the ring of vertices nearest to z = 3.
    double best = 1e9;
    for (const Vec3& p : tube.positions) best = std::min(best, std::abs(p.z() - 3.0));
    std::vector<int> guide;
    for (int v = 0; v < tube.vertex_count(); ++v)
        if (std::abs(tube.positions[size_t(v)].z() - 3.0) < best + 1e-9) guide.push_back(v);
    REQUIRE(guide.size() >= 90);
    const std::vector<double> metric = guiding_metric(tube, c, guide, 6.0, 2.0);
    const HomotopicCycle guided = shortest_cycle_homotopic_to_boundary(tube, bottom, metric);
    CAPTURE(mean_z(tube, guided.cycle));
    CHECK(std::abs(mean_z(tube, guided.cycle) - 3.0) < 0.1);
    CHECK(guided.length < 1e-9);  // the guide itself costs nothing
    // The repelling metric keeps paths off the guide: a path between the tube ends weighs more
    // where it crosses near the curve, and edges far away keep their length.
    const std::vector<double> repel = repelling_metric(tube, c, guide, 4.0, 1.0, 3.0);
    const std::vector<double> lengths = edge_lengths(tube, c);
    for (int e = 0; e < c.edge_count(); ++e) CHECK(repel[size_t(e)] >= lengths[size_t(e)] - 1e-12);
}

TEST_CASE("topology_shortest_cycle_homotopic_to_product_of_two_boundaries_separates_them_from_the_third") {
    // Pants: a straight tube of radius 1 (z in [0, 4]) with a hole of radius 0.25 at z = 1.
    // bottom * hole ~ top: the shortest such cycle is a horizontal circle above the hole, length
    // 2 pi; top * hole ~ bottom: a circle below it (tilted circles are longer).
    const Mesh pants = tube_with_hole(make_cylinder(1.0, 4.0, 96), 1.0);
    const Connectivity c(pants);
    REQUIRE(c.boundary_vertex_loops().size() == 3);
    const int bottom = boundary_by(pants, c, [](const Vec3& p) { return p.z(); });
    const int top = boundary_by(pants, c, [](const Vec3& p) { return -p.z(); });
    const int hole = boundary_by(pants, c, [](const Vec3& p) { return -p.x(); });
    REQUIRE(hole != bottom);
    REQUIRE(hole != top);
    const HomotopicCycle upper = shortest_cycle_homotopic_to_boundary_product(pants, bottom, hole);
    CHECK(is_closed_edge_path(c, upper.cycle));
    CAPTURE(upper.length);
    // A horizontal ring of the cylinder above the hole is a candidate (0.99982 times 2 pi).
    const double ring = ring_length(pants, 2.0);
    CHECK(upper.length <= ring * (1.0 + 1e-12));
    CHECK(upper.length > ring * (1.0 - 1e-3));
    CHECK(extreme_z(pants, upper.cycle, -1.0) > 1.2);
    const HomotopicCycle lower = shortest_cycle_homotopic_to_boundary_product(pants, top, hole);
    CAPTURE(lower.length);
    CHECK(lower.length <= ring * (1.0 + 1e-12));
    CHECK(lower.length > ring * (1.0 - 1e-3));
    CHECK(extreme_z(pants, lower.cycle, 1.0) < 0.8);
    // The cycle around the hole alone is about the hole's circumference, 2 pi 0.25.
    const HomotopicCycle around_hole = shortest_cycle_homotopic_to_boundary(pants, hole);
    CAPTURE(around_hole.length);
    // Cycles keep off every boundary's vertices, so the hole's own polygon (1.25 times the
    // circumference) is no candidate; the cycle found is 1.5 times it on this coarse mesh.
    CHECK(around_hole.length > 2.0 * kPi * 0.25);
    CHECK(around_hole.length < 2.0 * kPi * 0.25 * 2.0);
}

TEST_CASE("topology_shortest_homotopic_cycle_rejects_closed_and_higher_genus_surfaces") {
    CHECK_THROWS_AS(shortest_cycle_homotopic_to_boundary(make_torus(2.0, 0.7, 24), 0), Error);
    CHECK_THROWS_AS(shortest_cycle_homotopic_to_boundary(waisted_tube(24), 5), Error);
}

TEST_CASE("topology_paths_never_touch_blocked_vertices") {
    const Mesh g = test::grid(20, 20, 0.2, 7);
    const Connectivity c(g);
    const std::vector<double> w = edge_lengths(g, c);
    // A wall x = 10 with one gap at the top row.
    std::vector<char> blocked(size_t(g.vertex_count()), 0);
    for (int j = 0; j < 20; ++j) blocked[size_t(j * 21 + 10)] = 1;
    const int source = 10 * 21 + 2, target = 10 * 21 + 18;
    const std::vector<int> free_path = shortest_path(c, w, {source}, {target});
    const std::vector<int> path = shortest_path(c, w, {source}, {target}, blocked);
    REQUIRE(!path.empty());
    for (int v : path) CHECK(!blocked[size_t(v)]);
    CHECK(path_length(g, path) > path_length(g, free_path) + 10.0);  // around the wall's end
    // Several sources and targets: the nearest pair wins.
    DijkstraOptions options;
    options.targets = {0, 440};
    const ShortestPathTree tree = dijkstra(c, w, {1, 439}, options);
    CHECK(tree.source[0] == 0);
    CHECK(tree.source[440] == 1);
    // A custom metric: doubling every weight doubles every distance.
    std::vector<double> doubled = w;
    for (double& x : doubled) x *= 2.0;
    const ShortestPathTree a = dijkstra(c, w, {0});
    const ShortestPathTree b = dijkstra(c, doubled, {0});
    CHECK(b.distance[440] == doctest::Approx(2.0 * a.distance[440]).epsilon(1e-12));
    // Bad metric.
    std::vector<double> negative = w;
    negative[3] = -1.0;
    CHECK_THROWS_AS(dijkstra(c, negative, {0}), Error);
}

TEST_CASE("topology_dangerous_edge_splitting_opens_a_path_between_close_boundaries") {
    // A strip one cell high: every vertex but the two ends is blocked (two "boundaries" one
    // edge apart), so no vertex path can get from one end to the other until the edges that
    // span the two rows are split.
    const Mesh strip = test::grid(12, 1);
    const Connectivity c(strip);
    std::vector<char> blocked(size_t(strip.vertex_count()), 1);
    const int source = 0, target = 2 * 13 - 1;
    blocked[size_t(source)] = blocked[size_t(target)] = 0;
    CHECK(shortest_path(c, edge_lengths(strip, c), {source}, {target}, blocked).empty());
    const DangerousSplit split = split_dangerous_edges(strip, blocked);
    CHECK(split.split_count > 0);
    CHECK(split.mesh.vertex_count() == strip.vertex_count() + split.split_count);
    const Connectivity c2(split.mesh);
    const std::vector<int> path = shortest_path(c2, edge_lengths(split.mesh, c2), {source}, {target}, split.blocked);
    REQUIRE(!path.empty());
    for (size_t k = 1; k + 1 < path.size(); ++k) CHECK(!split.blocked[size_t(path[k])]);
    for (int v = 0; v < strip.vertex_count(); ++v) CHECK(split.mesh.positions[size_t(v)] == strip.positions[size_t(v)]);
}

}  // TEST_SUITE

TEST_SUITE("topology") {

TEST_CASE("topology_slicing_a_torus_along_its_handle_loop_gives_a_cylinder_that_glues_back") {
    const Mesh torus = make_torus(2.0, 0.7, 48);
    const std::vector<int> handle = handle_tunnel_loops(torus).handles[0];  // a simple meridian
    std::vector<int> cycle(handle.begin(), handle.end() - 1);  // cut_along_path does not repeat the first vertex
    const Slice slice = slice_along_path(torus, cycle, true);
    const Connectivity c(slice.mesh);
    CHECK(c.boundary_vertex_loops().size() == 2);
    CHECK(slice.mesh.vertex_count() == torus.vertex_count() + int(cycle.size()));
    CHECK(slice.left == cycle);
    for (size_t i = 0; i < cycle.size(); ++i) {
        CHECK(slice.right[i] >= torus.vertex_count());
        CHECK(slice.vertex_to_original[size_t(slice.right[i])] == cycle[i]);
    }
    const GlueResult glued = glue_boundary_loops(slice.mesh, slice.left, slice.right);
    CHECK(glued.mesh.vertex_count() == torus.vertex_count());
    CHECK(glued.mesh.face_count() == torus.face_count());
}

}  // TEST_SUITE

TEST_SUITE("topology") {

TEST_CASE("topology_shortest_paths_between_boundaries_and_from_a_point_to_a_loop_follow_the_tube") {
    // A straight tube of radius 1 and height 4: the ends are 4 apart along a generator, and a
    // vertex at height z is z from the bottom end. The rings are staggered by half a step and
    // one equilateral height apart, so an edge path along a generator zigzags: every edge of
    // length s rises s sqrt(3) / 2, and the shortest edge path is exactly 2 / sqrt(3) longer.
    const Mesh tube = make_cylinder(1.0, 4.0, 64);
    const Connectivity c(tube);
    const int bottom = boundary_by(tube, c, [](const Vec3& p) { return p.z(); });
    const int top = boundary_by(tube, c, [](const Vec3& p) { return -p.z(); });
    const std::vector<int> across = shortest_path_between_boundaries(tube, c, bottom, top);
    REQUIRE(across.size() >= 2);
    CHECK(c.is_boundary_vertex(across.front()));
    CHECK(c.is_boundary_vertex(across.back()));
    for (size_t k = 1; k + 1 < across.size(); ++k) CHECK(!c.is_boundary_vertex(across[k]));
    const double zigzag = 2.0 / std::sqrt(3.0);
    CHECK(path_length(tube, across) == doctest::Approx(4.0 * zigzag).epsilon(0.01));
    int middle = 0;
    for (int v = 0; v < tube.vertex_count(); ++v)
        if (std::abs(tube.positions[size_t(v)].z() - 3.0) < std::abs(tube.positions[size_t(middle)].z() - 3.0)) middle = v;
    const std::vector<int> down = shortest_path_to_curve(tube, c, middle, c.boundary_vertex_loops()[size_t(bottom)]);
    REQUIRE(!down.empty());
    CHECK(down.front() == middle);
    CHECK(path_length(tube, down) == doctest::Approx(tube.positions[size_t(middle)].z() * zigzag).epsilon(0.01));
}

}  // TEST_SUITE
