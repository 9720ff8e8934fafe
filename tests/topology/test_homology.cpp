#include "mesh/editing.h"
#include "core/numbers.h"
#include "mesh/primitives.h"
#include "topology/intersection_number.h"
#include "topology/system_of_loops.h"
#include "topology/tree_cotree.h"
#include "topology_fixtures.h"

#include <doctest.h>

#include <cmath>
#include <numeric>

using namespace smap;
using namespace smap::topology;

namespace {


// Rank of an integer matrix (Gaussian elimination in doubles; entries are small integers).
int rank(const std::vector<std::vector<int>>& m) {
    std::vector<std::vector<double>> a;
    for (const auto& row : m) a.emplace_back(row.begin(), row.end());
    int r = 0;
    const size_t cols = m.empty() ? 0 : m[0].size();
    for (size_t col = 0; col < cols && r < int(a.size()); ++col) {
        size_t pivot = size_t(r);
        for (size_t i = size_t(r); i < a.size(); ++i)
            if (std::abs(a[i][col]) > std::abs(a[pivot][col])) pivot = i;
        if (std::abs(a[pivot][col]) < 1e-9) continue;
        std::swap(a[pivot], a[size_t(r)]);
        for (size_t i = 0; i < a.size(); ++i)
            if (i != size_t(r)) {
                const double f = a[i][col] / a[size_t(r)][col];
                for (size_t j = col; j < cols; ++j) a[i][j] -= f * a[size_t(r)][j];
            }
        ++r;
    }
    return r;
}

// Closed vertex path along the torus ring nearest to the circle the predicate picks.
bool closed(const std::vector<int>& cycle) { return cycle.size() >= 3 && cycle.front() == cycle.back(); }

}  // namespace

TEST_SUITE("topology") {

TEST_CASE("topology_tree_cotree_basis_has_2g_closed_cycles_with_unimodular_intersection_form") {
    std::vector<std::pair<Mesh, int>> cases;
    cases.push_back({make_torus(2.0, 0.7, 40), 1});
    for (int g = 2; g <= 5; ++g) cases.push_back({make_genus_surface(g, 30), g});
    for (const auto& item : cases) {
        const Mesh& surface = item.first;
        const int genus = item.second;
        CAPTURE(genus);
        const HomologyBasis basis = homology_basis(surface);
        CHECK(basis.genus == genus);
        REQUIRE(int(basis.cycles.size()) == 2 * genus);
        const Connectivity c(surface);
        for (const auto& cycle : basis.cycles) {
            CHECK(closed(cycle));
            CHECK(cycle.front() == basis.root_vertex);
        }
        const auto m = test::full_intersection_matrix(c, basis.cycles);
        CHECK(test::antisymmetric(m));
        CHECK(test::integer_determinant(m) == 1);
        // The greedy system of loops is the shortest system through its base point; the
        // tree-cotree cycles (arbitrary cotree) are never shorter in total.
        LoopOptions options;
        options.base_vertex = basis.root_vertex;
        const SystemOfLoops system = system_of_loops(surface, options);
        const double system_total = std::accumulate(system.lengths.begin(), system.lengths.end(), 0.0);
        const double basis_total = std::accumulate(basis.lengths.begin(), basis.lengths.end(), 0.0);
        CAPTURE(system_total);
        CAPTURE(basis_total);
        CHECK(system_total <= basis_total);
    }
}

TEST_CASE("topology_tree_cotree_on_surfaces_with_holes_adds_boundary_generators") {
    // Punch three holes (single faces far apart) in a genus-2 surface: 2g + b - 1 = 6 cycles,
    // and the intersection form still has rank 2g = 4 (boundary classes meet nothing).
    const Mesh closed_surface = make_genus_surface(2, 30);
    const int f = closed_surface.face_count();
    const Mesh holed = remove_faces(closed_surface, {0, f / 3, (2 * f) / 3}).mesh;
    const HomologyBasis basis = homology_basis(holed);
    CHECK(basis.genus == 2);
    CHECK(basis.boundary_count == 3);
    REQUIRE(basis.cycles.size() == 6);
    const Connectivity c(holed);
    const auto m = test::full_intersection_matrix(c, basis.cycles);
    CHECK(test::antisymmetric(m));
    CHECK(rank(m) == 4);
    for (const auto& cycle : basis.cycles) CHECK(closed(cycle));
}

TEST_CASE("topology_tree_cotree_of_sphere_and_disk_is_empty") {
    CHECK(homology_basis(make_icosphere(1.0, 2)).cycles.empty());
    CHECK(homology_basis(make_disk(1.0, 16)).cycles.empty());
    // An annulus has one boundary generator and no handle.
    const HomologyBasis annulus = homology_basis(make_annulus(1.0, 2.0, 24));
    CHECK(annulus.cycles.size() == 1);
    CHECK(annulus.handle_cycle_count == 0);
}

TEST_CASE("topology_intersection_number_of_torus_meridian_and_longitude_is_one") {
    // On a torus of revolution a ring of vertices at one angle around the axis (a meridian)
    // and the outer equator (a longitude) cross once; each curve meets itself zero times.
    const Mesh torus = make_torus(2.0, 0.7, 40);
    const Connectivity c(torus);
    const HomologyBasis basis = homology_basis(torus);
    const int m01 = intersection_number(c, basis.cycles[0], basis.cycles[1]);
    CHECK(std::abs(m01) == 1);
    CHECK(intersection_number(c, basis.cycles[1], basis.cycles[0]) == -m01);
    CHECK(intersection_number(c, basis.cycles[0], basis.cycles[0]) == 0);
    // Reversing a curve flips the sign.
    std::vector<int> reversed(basis.cycles[1].rbegin(), basis.cycles[1].rend());
    CHECK(intersection_number(c, basis.cycles[0], reversed) == -m01);
    // A curve doubled (traversed twice) counts twice.
    std::vector<int> twice = basis.cycles[1];
    twice.insert(twice.end(), basis.cycles[1].begin() + 1, basis.cycles[1].end());
    CHECK(intersection_number(c, basis.cycles[0], twice) == 2 * m01);
    (void)kPi;
}

}  // TEST_SUITE
