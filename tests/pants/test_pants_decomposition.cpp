#include "mesh/connectivity.h"
#include "conformal/conformal_fixtures.h"
#include "core/numbers.h"
#include "io/io.h"
#include "mesh/editing.h"
#include "mesh/primitives.h"
#include "mesh/topology_summary.h"
#include "pants/pants.h"
#include "test_support.h"

#include <doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace smap;
using namespace smap::pants;
using namespace smap::test;

namespace {

constexpr int kUvResolution = 32;  // 16 bands: ring b (1..15) is vertices 1 + 32 (b - 1) + k

int uv_vertex(int band, int k) { return 1 + kUvResolution * (band - 1) + k; }

std::vector<int> uv_parallel(int band) {
    std::vector<int> ring;
    for (int k = 0; k < kUvResolution; ++k) ring.push_back(uv_vertex(band, k));
    return ring;
}

double polygon_length(const Mesh& mesh, const std::vector<int>& cycle) {
    double total = 0.0;
    for (size_t i = 0; i < cycle.size(); ++i)
        total += (mesh.positions[size_t(cycle[i])] - mesh.positions[size_t(cycle[(i + 1) % cycle.size()])]).norm();
    return total;
}

// The faces reachable from `start` without crossing an edge of `cycle`, counted by hand.
std::set<int> side_of(const Mesh& mesh, int start, const std::vector<int>& cycle) {
    std::set<std::pair<int, int>> barrier;
    for (size_t i = 0; i < cycle.size(); ++i) {
        const int a = cycle[i], b = cycle[(i + 1) % cycle.size()];
        barrier.insert({std::min(a, b), std::max(a, b)});
    }
    std::map<std::pair<int, int>, std::vector<int>> faces_of_edge;
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.faces[f][size_t(k)], b = mesh.faces[f][size_t((k + 1) % 3)];
            faces_of_edge[{std::min(a, b), std::max(a, b)}].push_back(int(f));
        }
    std::set<int> reached{start};
    std::vector<int> stack{start};
    while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        for (int k = 0; k < 3; ++k) {
            const int a = mesh.faces[size_t(f)][size_t(k)], b = mesh.faces[size_t(f)][size_t((k + 1) % 3)];
            const std::pair<int, int> e{std::min(a, b), std::max(a, b)};
            if (barrier.count(e)) continue;
            for (const int g : faces_of_edge[e])
                if (reached.insert(g).second) stack.push_back(g);
        }
    }
    return reached;
}

int a_face_at(const Mesh& mesh, int v) {
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        if (std::count(mesh.faces[f].begin(), mesh.faces[f].end(), v)) return int(f);
    return -1;
}

// Everything a pants decomposition must be, measured on the faces and cycles it reports: the
// counts, each pants a sphere with three holes (Euler characteristic -1, three boundary loops,
// counted here; a handle's pants has its two legs glued along its handle cycle, so in the
// surface it is a genus-1 piece with one boundary loop), the caps exactly the markers'
// one-rings, cycles disjoint edge cycles.
void check_decomposition(const Mesh& input, const PantsDecomposition& d, int expected_pants) {
    const int boundaries = d.boundary_count + int(d.markers.size());
    CHECK(int(d.pants.size()) == expected_pants);
    CHECK(int(d.pants.size()) == 2 * d.genus + boundaries - 2);
    // The boundaries, and 3G + B - 3 cycles inside (B counting the punches).
    CHECK(int(d.cycles.size()) == boundaries + 3 * d.genus + boundaries - 3);
    for (int v = 0; v < input.vertex_count(); ++v) REQUIRE(d.mesh.positions[size_t(v)] == input.positions[size_t(v)]);
    REQUIRE(d.face_pants.size() == d.mesh.faces.size());
    for (size_t k = 0; k < d.pants.size(); ++k) {
        std::vector<int> faces;
        std::set<int> vertices;
        std::set<std::pair<int, int>> edges;
        for (size_t f = 0; f < d.mesh.faces.size(); ++f) {
            if (d.face_pants[f] != int(k)) continue;
            faces.push_back(int(f));
            const Face& t = d.mesh.faces[f];
            for (int i = 0; i < 3; ++i) {
                vertices.insert(t[size_t(i)]);
                edges.insert(
                    {std::min(t[size_t(i)], t[size_t((i + 1) % 3)]), std::max(t[size_t(i)], t[size_t((i + 1) % 3)])});
            }
        }
        INFO("pants " << k);
        CHECK(long(vertices.size()) - long(edges.size()) + long(faces.size()) == -1);
        const SubMesh part = extract_faces(d.mesh, faces);
        const bool handle = d.pants[k].cycles[1] == d.pants[k].cycles[2];
        CHECK(Connectivity(part.mesh).boundary_vertex_loops().size() == (handle ? 1u : 3u));
        CHECK(int(faces.size()) == d.pants[k].face_count);
    }
    for (size_t k = 0; k < d.markers.size(); ++k) {
        const int m = d.markers[k];
        for (size_t f = 0; f < d.mesh.faces.size(); ++f) {
            const bool incident = std::count(d.mesh.faces[f].begin(), d.mesh.faces[f].end(), m) > 0;
            if (incident) CHECK(d.face_pants[f] == -1 - int(k));
            if (!incident) CHECK(d.face_pants[f] != -1 - int(k));
        }
    }
    std::vector<int> owner(size_t(d.mesh.vertex_count()), -1);
    const Connectivity c0(d.mesh);
    for (size_t c = 0; c < d.cycles.size(); ++c) {
        const Cycle& cycle = d.cycles[c];
        CHECK(cycle.vertices.size() >= 3);
        for (const int v : cycle.vertices) {
            INFO("cycle " << c << " and cycle " << owner[size_t(v)] << " share vertex " << v);
            CHECK(owner[size_t(v)] < 0);
            owner[size_t(v)] = int(c);
        }
        CHECK(cycle.length == doctest::Approx(polygon_length(d.mesh, cycle.vertices)));
        // The pants on its left really is there: the face of its first half-edge.
        const int h = find_halfedge(c0, cycle.vertices[0], cycle.vertices[1]);
        REQUIRE(h >= 0);
        CHECK(d.face_pants[size_t(Connectivity::face_of(h))] == cycle.left);
        if (cycle.kind == CycleKind::Handle || cycle.kind == CycleKind::Waist || cycle.kind == CycleKind::Cut) {
            const int back = find_halfedge(c0, cycle.vertices[1], cycle.vertices[0]);
            REQUIRE(back >= 0);
            CHECK(d.face_pants[size_t(Connectivity::face_of(back))] == cycle.right);
        }
        if (cycle.kind == CycleKind::Handle) CHECK(cycle.left == cycle.right);
        if (cycle.kind != CycleKind::Handle) CHECK(cycle.left != cycle.right);
    }
}

// The pants graph as labels: per pants its cycles' (kind, origin), per cycle its two sides.
std::vector<std::vector<int>> labelled_graph(const PantsDecomposition& d) {
    std::vector<std::vector<int>> graph;
    for (const Pants& p : d.pants) {
        std::vector<int> row;
        for (const int c : p.cycles) {
            row.push_back(int(d.cycles[size_t(c)].kind));
            row.push_back(d.cycles[size_t(c)].origin);
        }
        graph.push_back(row);
    }
    for (const Cycle& c : d.cycles) graph.push_back({int(c.kind), c.origin, c.left, c.right});
    return graph;
}

}  // namespace

TEST_SUITE("pants") {
    TEST_CASE("a_sphere_with_k_markers_is_cut_into_k_minus_2_pants_of_euler_characteristic_minus_1") {
        const Mesh sphere = make_icosphere(1.0, 3);
        // Six well-separated vertices: the icosahedron's own vertices 0..5.
        for (int k = 3; k <= 6; ++k) {
            DecompositionOptions o;
            for (int m = 0; m < k; ++m) o.markers.push_back(m);
            const PantsDecomposition d = decompose_into_pants(sphere, o);
            INFO(k << " markers");
            check_decomposition(sphere, d, k - 2);
            CHECK(d.genus == 0);
            CHECK(d.boundary_count == 0);
            int cuts = 0;
            for (const Cycle& c : d.cycles) cuts += c.kind == CycleKind::Cut;
            CHECK(cuts == k - 3);
            const nlohmann::json r = decomposition_json(d, true);
            CHECK(r["pants_count"] == k - 2);
            CHECK(r["cut_count"] == k - 3);
            // The pants graph of a sphere is a tree: k - 3 cuts join k - 2 pants, each cut two
            // pants whose cycle lists hold it.
            REQUIRE(r["adjacency"].size() == size_t(k - 3));
            for (const auto& edge : r["adjacency"]) {
                const int cycle = edge["cycle"], a = edge["pants"][0], b = edge["pants"][1];
                CHECK(a != b);
                for (const int p : {a, b}) {
                    const auto& c = d.pants[size_t(p)].cycles;
                    CHECK(std::find(c.begin(), c.end(), cycle) != c.end());
                }
            }
            CHECK(r["face_pants"].size() == size_t(d.mesh.face_count()));
            CHECK(r["face_pants"].get<std::vector<int>>() == d.face_pants);
            CHECK_FALSE(decomposition_json(d).contains("face_pants"));
        }
    }

    TEST_CASE("the_queue_order_chooses_which_markers_a_cut_separates_and_the_cut_is_shortest") {
        // Two markers near the north pole of a UV sphere and two near the south pole.
        const Mesh sphere = make_uv_sphere(1.0, kUvResolution);
        const std::vector<int> markers{uv_vertex(3, 0), uv_vertex(3, 16), uv_vertex(13, 0), uv_vertex(13, 16)};
        DecompositionOptions poles;
        poles.markers = markers;
        const PantsDecomposition d = decompose_into_pants(sphere, poles);
        check_decomposition(sphere, d, 2);
        const Cycle& cut = d.cycles.back();
        REQUIRE(cut.kind == CycleKind::Cut);
        // The cut separates the north pair from the south pair (measured by a flood fill here).
        const std::set<int> north = side_of(d.mesh, a_face_at(d.mesh, markers[0]), cut.vertices);
        CHECK(north.count(a_face_at(d.mesh, markers[1])) == 1);
        CHECK(north.count(a_face_at(d.mesh, markers[2])) == 0);
        CHECK(north.count(a_face_at(d.mesh, markers[3])) == 0);
        // Shortest: no longer than parallel 5, a separating cycle clear of both north one-rings
        // (bands 2 to 4), and far shorter than the equator.
        const double parallel = polygon_length(sphere, uv_parallel(5));
        const double equator = polygon_length(sphere, uv_parallel(8));
        CHECK(cut.length <= parallel + 1e-12);
        CHECK(cut.length < 0.85 * equator);

        // The order (0, 2, 1, 3) joins a north marker with a south one: the cut passes between
        // the two north markers and between the two south ones, so it is at least twice the
        // distance between those pairs' segments, and it separates {0, 2} from {1, 3}.
        DecompositionOptions across = poles;
        across.order = {0, 2, 1, 3};
        const PantsDecomposition e = decompose_into_pants(sphere, across);
        check_decomposition(sphere, e, 2);
        const Cycle& long_cut = e.cycles.back();
        const std::set<int> side = side_of(e.mesh, a_face_at(e.mesh, markers[0]), long_cut.vertices);
        CHECK(side.count(a_face_at(e.mesh, markers[2])) == 1);
        CHECK(side.count(a_face_at(e.mesh, markers[1])) == 0);
        CHECK(side.count(a_face_at(e.mesh, markers[3])) == 0);
        const double gap =
            sphere.positions[size_t(uv_vertex(3, 0))].z() - sphere.positions[size_t(uv_vertex(13, 0))].z();
        CHECK(long_cut.length >= 2.0 * gap);
        CHECK(long_cut.length > cut.length);
        CHECK(e.pants[0].cycles == std::array<int, 3>{0, 2, 4});
    }

    TEST_CASE("a_guide_draws_its_cut_onto_the_sketch_within_the_same_homotopy_class") {
        // The cut separating two markers near each pole of a UV sphere is shortest just below the
        // north pair; sketched along the equator, it follows the equator, and still separates
        // the north pair from the south pair (flood fills here).
        const Mesh sphere = make_uv_sphere(1.0, kUvResolution);
        DecompositionOptions o;
        o.markers = {uv_vertex(3, 0), uv_vertex(3, 16), uv_vertex(13, 0), uv_vertex(13, 16)};
        const auto off_equator = [&](const PantsDecomposition& d) {
            double worst = 0.0;
            for (const int v : d.cycles.back().vertices)
                worst = std::max(worst, std::abs(d.mesh.positions[size_t(v)].z()));
            return worst;
        };
        const PantsDecomposition plain = decompose_into_pants(sphere, o);
        DecompositionOptions::Guide guide;
        guide.cycle = 4;  // the one cut, after the four punches
        for (const int v : uv_parallel(8)) guide.points.push_back(sphere.positions[size_t(v)]);
        // The sketch need not be closed, nor run all the way round: a half of the equator.
        guide.points.resize(guide.points.size() / 2);
        o.guides = {guide};
        const PantsDecomposition guided = decompose_into_pants(sphere, o);
        check_decomposition(sphere, guided, 2);
        const double band =
            sphere.positions[size_t(uv_vertex(8, 0))].z() - sphere.positions[size_t(uv_vertex(9, 0))].z();
        MESSAGE("the cut's largest |z|: " << off_equator(plain) << " unguided, " << off_equator(guided)
                                          << " guided along half the equator (a band is " << band << ")");
        CHECK(off_equator(plain) > 0.5);
        CHECK(off_equator(guided) < off_equator(plain));
        // Along the sketched half the cut is on the equator's band.
        int near = 0, sketched = 0;
        for (const int v : guided.cycles.back().vertices) {
            const Vec3& p = guided.mesh.positions[size_t(v)];
            if (p.y() < 0.0) continue;
            ++sketched;
            near += std::abs(p.z()) <= band + 1e-9;
        }
        CHECK(sketched > 0);
        CHECK(near == sketched);
        const std::set<int> north =
            side_of(guided.mesh, a_face_at(guided.mesh, o.markers[0]), guided.cycles.back().vertices);
        CHECK(north.count(a_face_at(guided.mesh, o.markers[1])) == 1);
        CHECK(north.count(a_face_at(guided.mesh, o.markers[2])) == 0);
        CHECK(north.count(a_face_at(guided.mesh, o.markers[3])) == 0);
        // A guide on a punch, or beyond the cycles, is refused by name.
        std::string message;
        o.guides[0].cycle = 2;
        CHECK(status_of([&] { decompose_into_pants(sphere, o); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("guide 0 steers cycle 2; the traced cycles are 4 to 4") != std::string::npos);
        o.guides[0].cycle = 4;
        o.guides[0].strength = 1.5;
        CHECK(status_of([&] { decompose_into_pants(sphere, o); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("strength must be in (0, 1)") != std::string::npos);
    }

    TEST_CASE("surfaces_with_boundaries_need_fewer_markers_and_keep_their_boundaries") {
        // A disk with 2 markers and an annulus with 1 are each one pants; an annulus with 3
        // markers is three.
        const Mesh disk = make_disk(1.0, 48);
        DecompositionOptions two;
        two.markers = {nearest_vertex(disk, Vec3(0.5, 0.0, 0.0)), nearest_vertex(disk, Vec3(-0.5, 0.0, 0.0))};
        const PantsDecomposition d = decompose_into_pants(disk, two);
        check_decomposition(disk, d, 1);
        CHECK(d.boundary_count == 1);
        CHECK(d.cycles[0].kind == CycleKind::Boundary);
        CHECK(d.cycles[0].right == -1);

        const Mesh annulus = make_annulus(0.5, 1.0, 32);
        DecompositionOptions three;
        for (const double angle : {0.0, 2.1, 4.2})
            three.markers.push_back(nearest_vertex(annulus, Vec3(0.75 * std::cos(angle), 0.75 * std::sin(angle), 0.0)));
        check_decomposition(annulus, decompose_into_pants(annulus, three), 3);
        DecompositionOptions one;
        one.markers = {three.markers[0]};
        check_decomposition(annulus, decompose_into_pants(annulus, one), 1);
    }

    TEST_CASE("the_cut_around_a_tube_of_radius_r_is_2_pi_r_long_within_1_percent_falling_under_refinement") {
        // An open cylinder with a marker near each end: the cut joining one end's boundary and
        // marker goes round the tube between the markers. Its length, measured from its vertices'
        // positions, against the circumference 2 pi r: an inscribed n-gon's 2 n r sin(pi / n).
        const double r = 0.5, height = 3.0;
        double previous = 1.0;
        for (const int n : {16, 32, 64}) {
            INFO("resolution " << n);
            const Mesh tube = make_cylinder(r, height, n);
            DecompositionOptions o;
            o.markers = {nearest_vertex(tube, Vec3(r, 0.0, 0.25 * height)),
                         nearest_vertex(tube, Vec3(-r, 0.0, 0.75 * height))};
            o.order = {0, 2, 1, 3};  // the boundary at z = 0 with the marker near it
            const PantsDecomposition d = decompose_into_pants(tube, o);
            check_decomposition(tube, d, 2);
            int cut = -1;
            for (size_t c = 0; c < d.cycles.size(); ++c)
                if (d.cycles[c].kind == CycleKind::Cut) cut = int(c);
            REQUIRE(cut >= 0);
            const double error =
                std::abs(polygon_length(d.mesh, d.cycles[size_t(cut)].vertices) / (2.0 * kPi * r) - 1.0);
            MESSAGE("tube of radius 0.5 at " << n << " vertices a ring: its cut is off 2 pi r by " << 100.0 * error
                                             << "%");
            CHECK(error < 0.01);
            CHECK(error < previous);
            previous = error;
            // It goes round between the markers.
            for (const int v : d.cycles[size_t(cut)].vertices) {
                const double z = d.mesh.positions[size_t(v)].z();
                CHECK(z > d.mesh.positions[size_t(o.markers[0])].z());
                CHECK(z < d.mesh.positions[size_t(o.markers[1])].z());
            }
        }
    }

    TEST_CASE("markers_whose_one_rings_are_joined_by_edges_get_those_edges_split") {
        // Markers two edges apart on a coarse sphere: their links are joined by edges, which a
        // cycle cannot pass between until they are split.
        const Mesh sphere = make_icosphere(1.0, 2);
        const Connectivity c(sphere);
        // Vertex 0 and a vertex three edges from it (their links are then joined by an edge),
        // and two far ones.
        std::vector<int> hops(size_t(sphere.vertex_count()), -1);
        std::vector<int> frontier{0};
        hops[0] = 0;
        for (int level = 1; level <= 3; ++level) {
            std::vector<int> next;
            for (const int v : frontier)
                c.for_each_neighbor(v, [&](int u) {
                    if (hops[size_t(u)] < 0) {
                        hops[size_t(u)] = level;
                        next.push_back(u);
                    }
                });
            frontier = next;
        }
        REQUIRE(!frontier.empty());
        const int second = frontier.front();
        int far = 0, farther = 0;
        for (int v = 0; v < sphere.vertex_count(); ++v) {
            if (sphere.positions[size_t(v)].dot(sphere.positions[0]) <
                sphere.positions[size_t(far)].dot(sphere.positions[0]))
                far = v;
        }
        for (int v = 0; v < sphere.vertex_count(); ++v)
            if (std::abs(sphere.positions[size_t(v)].dot(sphere.positions[0])) <
                std::abs(sphere.positions[size_t(farther)].dot(sphere.positions[0])))
                farther = v;
        DecompositionOptions o;
        o.markers = {0, far, second, farther};
        const PantsDecomposition d = decompose_into_pants(sphere, o);
        check_decomposition(sphere, d, 2);
        CHECK(d.dangerous_splits > 0);
        CHECK(d.mesh.vertex_count() == sphere.vertex_count() + d.dangerous_splits + d.room_splits);
    }

    TEST_CASE("real_meshes_with_three_or_more_boundaries_are_cut_into_b_minus_2_pants") {
        // The corpus's genus-0 meshes with holes (its README: halftunnel 3 boundaries, the bunny
        // 5, the beetle 11) need no markers.
        struct Case {
            const char* file;
            int boundaries;
        };
        for (const Case& k : {Case{"halftunnel.off", 3}, Case{"stanford-bunny.obj", 5}, Case{"beetle.off", 11}}) {
            const std::string path = test::corpus_path(k.file);
            if (path.empty()) {
                MESSAGE("skipped: ../shared/meshes/" << k.file << " not found");
                continue;
            }
            CAPTURE(k.file);
            const Mesh m = io::load_mesh(path);
            const PantsDecomposition d = decompose_into_pants(m);
            CHECK(d.boundary_count == k.boundaries);
            check_decomposition(m, d, k.boundaries - 2);
        }
    }

    TEST_CASE("bad_markers_orders_and_surfaces_are_refused_with_the_element_named") {
        const Mesh sphere = make_icosphere(1.0, 2);
        std::string message;
        DecompositionOptions few;
        few.markers = {0, 1};
        CHECK(status_of([&] { decompose_into_pants(sphere, few); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("chi = 0; give 1 more marker") != std::string::npos);
        DecompositionOptions outside;
        outside.markers = {0, 1, 9999};
        CHECK(status_of([&] { decompose_into_pants(sphere, outside); }, &message) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
        CHECK(message.find("marker 2 (vertex 9999)") != std::string::npos);
        DecompositionOptions twice;
        twice.markers = {0, 1, 0};
        CHECK(status_of([&] { decompose_into_pants(sphere, twice); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("marker 2 (vertex 0) repeats marker 0") != std::string::npos);
        const Connectivity c(sphere);
        const int neighbour = c.to(c.vertex_halfedge(0));
        DecompositionOptions close;
        close.markers = {0, 1, neighbour};
        CHECK(status_of([&] { decompose_into_pants(sphere, close); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("the one-rings of marker 0 (vertex 0) and marker 2 (vertex " + std::to_string(neighbour) +
                           ")") != std::string::npos);
        DecompositionOptions order;
        order.markers = {0, 1, 2};
        order.order = {0, 1, 1};
        CHECK(status_of([&] { decompose_into_pants(sphere, order); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("lists marker 1 (vertex 1) twice") != std::string::npos);
        order.order = {0, 1};
        CHECK(status_of([&] { decompose_into_pants(sphere, order); }) == SMAP_ERROR_INVALID_ARGUMENT);

        const Mesh disk = make_disk(1.0, 12);
        const Connectivity dc(disk);
        int edge_vertex = 0;
        while (!dc.is_boundary_vertex(edge_vertex)) ++edge_vertex;
        DecompositionOptions on_boundary;
        on_boundary.markers = {edge_vertex, 0};
        CHECK(status_of([&] { decompose_into_pants(disk, on_boundary); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("is on the boundary") != std::string::npos);

        // A closed torus needs one marker; a torus with a hole needs none, and refuses one on
        // its boundary.
        const Mesh torus = make_torus(2.0, 0.5, 24);
        CHECK(status_of([&] { decompose_into_pants(torus); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("give 1 more marker") != std::string::npos);
        std::vector<int> most;
        for (int f = 1; f < torus.face_count(); ++f) most.push_back(f);
        const Mesh holed = extract_faces(torus, most).mesh;
        DecompositionOptions rim;
        rim.markers = {torus.faces[0][0]};  // a corner of the removed face, so on the hole's rim
        CHECK(status_of([&] { decompose_into_pants(holed, rim); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("is on the boundary") != std::string::npos);
    }

    TEST_CASE("surfaces_of_genus_1_to_3_with_boundaries_keep_them_as_cycles_and_are_cut_into_2g_plus_b_minus_2_pants") {
        struct Case {
            const char* name;
            Mesh mesh;
            std::vector<Vec3> holes;
            std::vector<Vec3> markers;
        };
        std::vector<Case> cases;
        cases.push_back({"torus, 1 hole", make_torus(2.0, 0.5, 24), {{2.5, 0.0, 0.0}}, {}});
        cases.push_back({"torus, 2 holes and a marker",
                         make_torus(2.0, 0.5, 24),
                         {{2.5, 0.0, 0.0}, {-2.5, 0.0, 0.0}},
                         {{0.0, 2.5, 0.0}}});
        cases.push_back({"genus 2, 1 hole", make_genus_surface(2, 24), {{-2.0, 0.0, 0.5}}, {}});
        cases.push_back({"genus 2, 3 holes",
                         make_genus_surface(2, 24),
                         {{-2.0, 0.0, 0.5}, {2.0, 0.0, -0.5}, {-1.0, 1.0, 0.5}},
                         {}});
        cases.push_back({"genus 3, 2 holes", make_genus_surface(3, 24), {{-3.0, 0.0, 0.5}, {3.0, 0.0, 0.5}}, {}});
        for (const Case& k : cases) {
            INFO(k.name);
            const Mesh mesh = with_holes_at(k.mesh, k.holes);
            const Connectivity c(mesh);
            const std::vector<std::vector<int>> rims = c.boundary_vertex_loops();
            REQUIRE(rims.size() == k.holes.size());
            DecompositionOptions o;
            for (const Vec3& p : k.markers) o.markers.push_back(nearest_vertex(mesh, p));
            const PantsDecomposition d = decompose_into_pants(mesh, o);
            const int genus = int(summarize_topology(mesh, c).genus);
            CHECK(d.genus == genus);
            CHECK(d.boundary_count == int(rims.size()));
            check_decomposition(mesh, d, 2 * genus + int(rims.size() + o.markers.size()) - 2);
            CHECK(d.input_vertex_count == mesh.vertex_count());
            const Connectivity refined_c(d.mesh);
            // The decomposition's mesh is the input refined: its boundary loops are the input's
            // (with split vertices between theirs), in the same order, each a boundary cycle.
            const std::vector<std::vector<int>> refined = refined_c.boundary_vertex_loops();
            REQUIRE(refined.size() == rims.size());
            for (size_t b = 0; b < rims.size(); ++b) {
                const Cycle& cycle = d.cycles[b];
                CHECK(cycle.kind == CycleKind::Boundary);
                CHECK(cycle.origin == int(b));
                CHECK(cycle.right == -1);
                CHECK(std::set<int>(cycle.vertices.begin(), cycle.vertices.end()) ==
                      std::set<int>(refined[b].begin(), refined[b].end()));
                for (const int v : rims[b]) CHECK(std::count(cycle.vertices.begin(), cycle.vertices.end(), v) == 1);
            }
            for (const Cycle& cycle : d.cycles)
                if (cycle.kind != CycleKind::Boundary)
                    for (const int v : cycle.vertices) CHECK(!refined_c.is_boundary_vertex(v));
            int handles = 0;
            for (const Cycle& cycle : d.cycles) handles += cycle.kind == CycleKind::Handle;
            CHECK(handles == genus);
        }
    }

    TEST_CASE("closed_surfaces_of_genus_1_to_4_are_cut_around_their_handles_into_2g_plus_markers_minus_2_pants") {
        struct Case {
            const char* name;
            Mesh mesh;
            std::vector<int> markers;
        };
        std::vector<Case> cases;
        cases.push_back({"torus, 1 marker", make_torus(2.0, 0.5, 24), {0}});
        cases.push_back({"torus, 2 markers", make_torus(2.0, 0.5, 24), {0, 70}});
        cases.push_back({"genus 2", make_genus_surface(2, 24), {}});
        cases.push_back({"genus 3", make_genus_surface(3, 24), {}});
        cases.push_back({"genus 3, 1 marker", make_genus_surface(3, 24), {5}});
        cases.push_back({"genus 4", make_genus_surface(4, 24), {}});
        for (const Case& k : cases) {
            INFO(k.name);
            DecompositionOptions o;
            o.markers = k.markers;
            const PantsDecomposition d = decompose_into_pants(k.mesh, o);
            const int genus = d.genus;
            check_decomposition(k.mesh, d, 2 * genus + int(k.markers.size()) - 2);
            REQUIRE(int(d.handles.size()) == genus);
            int waists = 0, handles = 0;
            for (const Cycle& c : d.cycles) {
                waists += c.kind == CycleKind::Waist;
                handles += c.kind == CycleKind::Handle;
                // A waist splits the surface in two; a handle cycle does not (flood fills).
                if (c.kind != CycleKind::Waist && c.kind != CycleKind::Handle) continue;
                const int h = find_halfedge(Connectivity(d.mesh), c.vertices[0], c.vertices[1]);
                const size_t reached = side_of(d.mesh, Connectivity::face_of(h), c.vertices).size();
                if (c.kind == CycleKind::Waist) CHECK(reached < d.mesh.faces.size());
                if (c.kind == CycleKind::Handle) CHECK(reached == d.mesh.faces.size());
            }
            CHECK(handles == genus);
            CHECK(waists == (genus + int(k.markers.size()) >= 3 ? genus : genus - 1));
            // Each handle's pants holds its pair of loops, and no other pants does.
            for (int i = 0; i < genus; ++i) {
                const int pants = 2 * genus + int(k.markers.size()) - 2 - genus + i;
                for (const int v : d.handles[size_t(i)].a) {
                    const int f = a_face_at(d.mesh, v);
                    CHECK(d.face_pants[size_t(f)] == pants);
                }
            }
        }
    }

    TEST_CASE("the_waist_between_the_two_handles_of_a_symmetric_genus_2_surface_lies_on_its_symmetry_plane") {
        // make_genus_surface(2) is symmetric about x = 0, its holes centred at x = -1 and 1.
        // Edge paths zigzag about the plane by up to about an edge; the holes' rims are 0.5 from it.
        for (const int resolution : {24, 32, 48}) {
            INFO("resolution " << resolution);
            const Mesh surface = make_genus_surface(2, resolution);
            const PantsDecomposition d = decompose_into_pants(surface);
            const Cycle* waist = nullptr;
            for (const Cycle& c : d.cycles)
                if (c.kind == CycleKind::Waist) waist = &c;
            REQUIRE(waist != nullptr);
            double edge = 0.0, off_plane = 0.0;
            for (size_t i = 0; i < waist->vertices.size(); ++i) {
                const Vec3& p = d.mesh.positions[size_t(waist->vertices[i])];
                off_plane = std::max(off_plane, std::abs(p.x()));
                edge = std::max(
                    edge, (p - d.mesh.positions[size_t(waist->vertices[(i + 1) % waist->vertices.size()])]).norm());
            }
            MESSAGE("waist: " << waist->vertices.size() << " vertices, length " << waist->length << ", furthest "
                              << off_plane << " off x = 0 (longest edge " << edge << ")");
            CHECK(off_plane <= 1.5 * edge);
            CHECK(off_plane < 0.4);
            // Both handle pants border the one waist, each on one side of x = 0.
            REQUIRE(d.pants.size() == 2);
            for (size_t k = 0; k < 2; ++k) {
                double x = 0.0;
                int count = 0;
                for (size_t f = 0; f < d.mesh.faces.size(); ++f)
                    if (d.face_pants[f] == int(k)) {
                        x += d.mesh.positions[size_t(d.mesh.faces[f][0])].x();
                        ++count;
                    }
                CHECK(std::abs(x / count) > 0.5);
            }
            CHECK(d.face_pants.size() == d.mesh.faces.size());
        }
    }

    TEST_CASE("the_handle_order_chooses_which_handle_is_handle_0") {
        // make_genus_surface(2): one hole at x = -1, the other at x = 1.
        const Mesh surface = make_genus_surface(2, 24);
        const auto side = [&](const PantsDecomposition& d, int handle) {
            double x = 0.0;
            for (const int v : d.handles[size_t(handle)].a) x += d.mesh.positions[size_t(v)].x();
            return x > 0.0 ? 1 : -1;
        };
        const PantsDecomposition as_found = decompose_into_pants(surface);
        DecompositionOptions swapped;
        swapped.handle_order = {1, 0};
        const PantsDecomposition other = decompose_into_pants(surface, swapped);
        CHECK(side(as_found, 0) == -side(as_found, 1));
        CHECK(side(other, 0) == side(as_found, 1));
        CHECK(side(other, 1) == side(as_found, 0));
        check_decomposition(surface, other, 2);
        std::string message;
        swapped.handle_order = {1, 1};
        CHECK(status_of([&] { decompose_into_pants(surface, swapped); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("handle order must list each of the 2 handles once") != std::string::npos);
    }

    TEST_CASE("two_shapes_of_one_genus_get_decompositions_isomorphic_as_labelled_graphs") {
        // Genus 3 as the even slab and as a chain of rings of different sizes, each at two resolutions.
        const std::vector<HandleRing> rings = {{-2.2, 0.0, 1.2}, {0.0, 0.3, 0.9}, {1.9, 0.0, 1.1}};
        const PantsDecomposition first = decompose_into_pants(make_genus_surface(3, 24));
        for (const Mesh& other : {make_genus_surface(3, 32), make_ring_chain_surface(rings, 0.45, 24)}) {
            const PantsDecomposition second = decompose_into_pants(other);
            check_decomposition(other, second, 4);
            CHECK(labelled_graph(first) == labelled_graph(second));
        }
    }
}
