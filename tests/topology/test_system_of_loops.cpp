#include "mesh/editing.h"
#include "mesh/primitives.h"
#include "mesh/topology_summary.h"
#include "topology/cut_to_disk.h"
#include "topology/intersection_number.h"
#include "topology/refinement.h"
#include "topology/system_of_loops.h"
#include "topology_fixtures.h"

#include <doctest.h>

#include <numeric>

using namespace smap;
using namespace smap::topology;

namespace {

// Everything a system of loops must satisfy, and the disk its cut gives.
void check_system_and_cut(const Mesh& surface, int genus, const LoopOptions& options = {}) {
    const SystemOfLoops system = system_of_loops(surface, options);
    CHECK(system.genus == genus);
    REQUIRE(int(system.loops.size()) == 2 * genus);
    CHECK(check_system_of_loops(system) == "");
    // The input's vertices come first and keep their positions.
    REQUIRE(system.mesh.vertex_count() >= surface.vertex_count());
    for (int v = 0; v < surface.vertex_count(); ++v)
        CHECK(system.mesh.positions[size_t(v)] == surface.positions[size_t(v)]);
    const Connectivity connectivity(system.mesh);
    const auto matrix = test::full_intersection_matrix(connectivity, system.loops);
    CHECK(test::antisymmetric(matrix));
    CHECK(test::integer_determinant(matrix) == 1);

    const DiskCut cut = cut_to_disk(system);
    CHECK(test::not_one_disk(surface, cut.disk) == "");
    // The loops stay off the surface's boundary.
    for (const auto& loop : system.loops)
        for (int v : loop) CHECK(!connectivity.is_boundary_vertex(v));
    CHECK(cut.disk.faces.size() == system.mesh.faces.size());
    CHECK(int(cut.corners.size()) == 4 * genus);
    CHECK(cut.disk_to_surface[size_t(cut.boundary[0])] == system.base_vertex);
    for (size_t s = 0; s < cut.corners.size(); ++s) {
        const int partner = cut.side_partner[s];
        CHECK(cut.side_partner[size_t(partner)] == int(s));
        CHECK(cut.side_loop[size_t(partner)] == cut.side_loop[s]);
        CHECK(cut.side_sign[size_t(partner)] == -cut.side_sign[s]);
    }
    // Faces map to the same surface vertices in the same corner order.
    for (size_t f = 0; f < cut.disk.faces.size(); ++f)
        for (int k = 0; k < 3; ++k)
            CHECK(cut.disk_to_surface[size_t(cut.disk.faces[f][size_t(k)])] == system.mesh.faces[f][size_t(k)]);
}

}  // namespace

TEST_SUITE("topology") {

TEST_CASE("topology_system_of_loops_on_torus_of_revolution_cuts_to_a_square") {
    check_system_and_cut(make_torus(2.0, 0.7, 48), 1);
}

TEST_CASE("topology_system_of_loops_on_genus_surfaces_2_to_5_cuts_to_a_4g_gon") {
    for (int genus = 2; genus <= 5; ++genus) {
        CAPTURE(genus);
        check_system_and_cut(make_genus_surface(genus, 30), genus);
    }
}

TEST_CASE("topology_system_of_loops_from_a_low_valence_base_vertex_still_meets_only_there") {
    const Mesh surface = make_genus_surface(3, 30);
    const Connectivity c(surface);
    int low = 0;
    for (int v = 0; v < surface.vertex_count(); ++v)
        if (c.valence(v) < c.valence(low)) low = v;
    CAPTURE(c.valence(low));
    LoopOptions options;
    options.base_vertex = low;
    check_system_and_cut(surface, 3, options);
}

TEST_CASE("topology_system_of_loops_is_close_to_the_raw_greedy_loops_in_length") {
    const Mesh surface = make_genus_surface(2, 40);
    LoopOptions raw;
    raw.separate_loops = false;
    const SystemOfLoops greedy = system_of_loops(surface, raw);
    const SystemOfLoops separated = system_of_loops(surface);
    const double greedy_total = std::accumulate(greedy.lengths.begin(), greedy.lengths.end(), 0.0);
    const double separated_total = std::accumulate(separated.lengths.begin(), separated.lengths.end(), 0.0);
    CAPTURE(greedy_total);
    CAPTURE(separated_total);
    CHECK(separated_total >= greedy_total * 0.999);  // the greedy system is optimal
    CHECK(separated_total <= greedy_total * 1.25);
}

TEST_CASE("topology_system_of_loops_on_genus_surfaces_with_holes_cuts_to_a_4g_gon_with_the_holes") {
    for (int genus : {1, 2, 3}) {
        CAPTURE(genus);
        const Mesh closed = genus == 1 ? make_torus(2.0, 0.7, 40) : make_genus_surface(genus, 30);
        const int f = closed.face_count();
        const Mesh holed = remove_faces(closed, {f / 7, f / 2, (5 * f) / 6}).mesh;
        check_system_and_cut(holed, genus);
        // The raw greedy loops of the capped surface use the input's vertices only.
        LoopOptions raw;
        raw.separate_loops = false;
        const SystemOfLoops greedy = system_of_loops(holed, raw);
        CHECK(int(greedy.loops.size()) == 2 * genus);
        for (const auto& loop : greedy.loops)
            for (int v : loop) CHECK(v < holed.vertex_count());
    }
}

TEST_CASE("topology_system_of_loops_of_sphere_and_disk_is_empty") {
    for (const Mesh& m : {make_icosphere(1.0, 2), make_disk(1.0, 24)}) {
        const SystemOfLoops system = system_of_loops(m);
        CHECK(system.genus == 0);
        CHECK(system.loops.empty());
        CHECK(system.mesh.vertex_count() == m.vertex_count());
    }
}

}  // TEST_SUITE

TEST_SUITE("topology") {

TEST_CASE("topology_system_of_loops_on_an_irregular_jittered_mesh_cuts_to_a_4g_gon") {
    // Irregular connectivity (valences from 3 to well above 6): a coarse genus-3 surface with a
    // random fifth of its edges split, and every vertex moved by up to a tenth of an edge.
    const Mesh coarse = make_genus_surface(3, 30);
    RefinableMesh refined(coarse);
    std::vector<std::pair<int, int>> edges;
    uint64_t state = 12345;
    const Connectivity& c = refined.connectivity();
    for (int e = 0; e < c.edge_count(); ++e) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        if ((state >> 33) % 5 == 0) {
            const int h = c.edge_halfedge(e);
            edges.push_back({c.from(h), c.to(h)});
        }
    }
    refined.split_edges(edges);
    Mesh irregular = refined.to_mesh();
    const double step = 0.1 * 2.0 * 3.14159265358979 / 30.0;
    for (Vec3& p : irregular.positions) {
        for (int k = 0; k < 3; ++k) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            p[k] += step * (double(state >> 11) / double(1ull << 53) - 0.5);
        }
    }
    const Connectivity ic(irregular);
    int min_valence = 100, max_valence = 0;
    for (int v = 0; v < irregular.vertex_count(); ++v) {
        min_valence = std::min(min_valence, ic.valence(v));
        max_valence = std::max(max_valence, ic.valence(v));
    }
    CAPTURE(min_valence);
    CAPTURE(max_valence);
    CHECK(max_valence >= 9);
    check_system_and_cut(irregular, 3);
    // And from the vertex of lowest valence.
    LoopOptions options;
    for (int v = 0; v < irregular.vertex_count(); ++v)
        if (ic.valence(v) == min_valence) options.base_vertex = v;
    check_system_and_cut(irregular, 3, options);
}

}  // TEST_SUITE
