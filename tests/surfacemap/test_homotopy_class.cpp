// The homotopy class of maps between genus >= 2 surfaces, read in the handle and tunnel bases:
// the identity between two triangulations of one surface has the identity pairing; a Dehn twist
// of the lift changes the action by exactly the transvection of the twisted loop and survives
// relaxation; the symmetries of the genus-2 slab are the harmonic maps of the classes they induce,
// so mapping in such a class by a pairing reproduces the symmetry; symplectic matrices factor into
// transvections.
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "surfacemap/homotopy_class.h"
#include "surfacemap/hyperbolic_map.h"
#include "test_support.h"
#include "topology/integer_lattice.h"

#include <doctest.h>

#include <algorithm>
#include <random>
#include <string>

using namespace smap;
using namespace smap::surfacemap;
using smap::topology::IntegerMatrix;
using smap::topology::IntegerVector;

namespace {

std::shared_ptr<const Mesh> slab_surface(int genus, int resolution) {
    return std::make_shared<const Mesh>(make_genus_surface(genus, resolution));
}

// A random symplectic matrix: a product of random transvections.
IntegerMatrix random_symplectic(int genus, int factors, std::mt19937& random) {
    std::uniform_int_distribution<int> entry(-1, 1), power(0, 1);
    IntegerMatrix m = IntegerMatrix::Identity(2 * genus, 2 * genus);
    for (int k = 0; k < factors; ++k) {
        IntegerVector v(2 * genus);
        for (long i = 0; i < v.size(); ++i) v(i) = entry(random);
        m = m * transvection_matrix({v, 2 * power(random) - 1});
    }
    return m;
}

double largest_image_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double worst = 0.0;
    for (size_t v = 0; v < a.size(); ++v) worst = std::max(worst, (a[v] - b[v]).norm());
    return worst;
}

}  // namespace

TEST_SUITE("surfacemap") {
    TEST_CASE("symplectic_matrices_factor_into_transvections") {
        std::mt19937 random(7);
        for (int genus = 1; genus <= 3; ++genus)
            for (int trial = 0; trial < 20; ++trial) {
                const IntegerMatrix a = random_symplectic(genus, 2 + trial % 5, random);
                const std::vector<Transvection> factors = transvection_factors(a);
                IntegerMatrix product = IntegerMatrix::Identity(a.rows(), a.cols());
                for (const Transvection& t : factors) product = product * transvection_matrix(t);
                REQUIRE(product == a);
            }
        // Every signed permutation of the handles of genus 2 to 4 (the classes pairings ask for).
        for (int genus = 2; genus <= 4; ++genus) {
            std::vector<int> order(static_cast<size_t>(genus));
            for (int i = 0; i < genus; ++i) order[size_t(i)] = i;
            do {
                for (int signs = 0; signs < (1 << genus); ++signs) {
                    HandlePairing p{order, {}};
                    for (int i = 0; i < genus; ++i) p.sign.push_back(signs >> i & 1 ? -1 : 1);
                    const IntegerMatrix s = pairing_action(p);
                    IntegerMatrix product = IntegerMatrix::Identity(2 * genus, 2 * genus);
                    std::vector<Transvection> factors;
                    CHECK_NOTHROW_MESSAGE(factors = transvection_factors(s), pairing_text(p));
                    for (const Transvection& t : factors) product = product * transvection_matrix(t);
                    CHECK_MESSAGE(product == s, pairing_text(p));
                    CHECK_MESSAGE(factors.size() <= size_t(7 * genus), pairing_text(p), ": ", factors.size(),
                                  " factors");
                }
            } while (std::next_permutation(order.begin(), order.end()));
        }
        IntegerMatrix not_symplectic = IntegerMatrix::Identity(4, 4);
        not_symplectic(0, 0) = -1;
        CHECK(smap::test::status_of([&] { transvection_factors(not_symplectic); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("pairings_read_and_write_as_signed_handles") {
        const HandlePairing p = pairing_from_signed({2, -1}, 2);
        CHECK(p.handle == std::vector<int>{1, 0});
        CHECK(p.sign == std::vector<int>{1, -1});
        CHECK(pairing_text(p) == "2,-1");
        CHECK(signed_handles_of("2,-1") == std::vector<int>{2, -1});
        CHECK(smap::test::status_of([] { signed_handles_of("2,x"); }) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(smap::test::status_of([] { signed_handles_of("1,,2"); }) == SMAP_ERROR_INVALID_ARGUMENT);
        HandlePairing back;
        REQUIRE(action_pairing(pairing_action(p), back));
        CHECK(pairing_text(back) == "2,-1");
        IntegerMatrix twisted = pairing_action(p) * transvection_matrix({IntegerVector::Unit(4, 0), 1});
        CHECK_FALSE(action_pairing(twisted, back));
        CHECK(smap::test::status_of([] { pairing_from_signed({1, 1}, 2); }) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(smap::test::status_of([] { pairing_from_signed({3, 1}, 2); }) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(smap::test::status_of([] { pairing_from_signed({1}, 2); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("the_identity_between_two_triangulations_has_the_identity_pairing_and_a_twist_is_its_transvection") {
        const auto source = slab_surface(2, 40), target = slab_surface(2, 56);
        const HyperbolicMap identity = map_hyperbolic(source, target);
        MESSAGE("identity: pairing " << identity.stats.pairing << " (" << identity.stats.pairing_origin << "), energy "
                                     << identity.stats.history.back().energy);
        const Connectivity c(*source), tc(*target);
        const HomologyBasis source_basis = homology_basis(*source, c), target_basis = homology_basis(*target, tc);
        CHECK(identity.stats.pairing ==
              pairing_text(positional_pairing(*source, source_basis, *target, target_basis, identity.stats.alignment)));
        CHECK(identity.stats.pairing_origin == "closest point");
        CHECK(identity.stats.twists == 0);
        REQUIRE(identity.stats.source_loops.size() == 4);

        // One twist along the first handle loop of the source, then relaxation in that class.
        HyperbolicLift lift = *identity.lift;
        const IntegerMatrix before = homology_action(c, source_basis, lift, *identity.surface, tc, target_basis);
        HandlePairing identity_pairing;
        REQUIRE(action_pairing(before, identity_pairing));
        CHECK(identity_pairing.handle == std::vector<int>{0, 1});
        twist_lift(c, source_basis.loop_paths[0], 1, lift);
        CHECK(discontinuous_faces(c, lift) == 0);
        const IntegerMatrix twisted = homology_action(c, source_basis, lift, *identity.surface, tc, target_basis);
        CHECK(twisted == before * transvection_matrix({IntegerVector::Unit(4, 0), 1}));
        const HyperbolicMap relaxed = relax_hyperbolic(source, identity.surface, lift, "twisted");
        MESSAGE("twisted along handle 1: energy " << relaxed.stats.history.front().energy << " -> "
                                                  << relaxed.stats.history.back().energy << " in "
                                                  << relaxed.stats.iterations << " iterations");
        CHECK(relaxed.stats.bijective);
        CHECK(relaxed.stats.history.back().energy > 1.02 * identity.stats.history.back().energy);
        // A different map: the twisted class's harmonic map moves vertices around the handle.
        const double moved = largest_image_distance(relaxed.map.image_positions(), identity.map.image_positions()) /
                             bounding_box(*source).diagonal();
        MESSAGE("twisted map differs from the identity by up to " << moved << " of the diagonal");
        CHECK(moved > 0.05);
        CHECK(homology_action(c, source_basis, *relaxed.lift, *identity.surface, tc, target_basis) == twisted);
    }

    TEST_CASE("the_class_of_a_genus_4_identity_is_measured_though_its_far_copies_crowd_the_rim") {
        // The images of genus-4 basis loops pass copies whose deck elements have entries near 1e3;
        // their walks through the cover closed only to 1e-6 in matrix entries, so the class was
        // not measured. It is the positional pairing (the identity between two triangulations),
        // and its action preserves the intersection form (A^T J A = J).
        const auto source = slab_surface(4, 26), target = slab_surface(4, 32);
        const HyperbolicMap m = map_hyperbolic(source, target);
        MESSAGE("genus 4 identity: pairing " << m.stats.pairing << " (" << m.stats.pairing_origin << "), positional "
                                             << m.stats.positional_pairing);
        CHECK(m.stats.class_failure.empty());
        CHECK(m.stats.bijective);
        CHECK(m.stats.pairing == m.stats.positional_pairing);
        REQUIRE(m.stats.homology_action.size() == 8);
        IntegerMatrix a(8, 8), j = IntegerMatrix::Zero(8, 8);
        for (int r = 0; r < 8; ++r)
            for (int c = 0; c < 8; ++c) a(r, c) = m.stats.homology_action[size_t(r)][size_t(c)];
        for (int i = 0; i < 4; ++i) {
            j(i, 4 + i) = 1;
            j(4 + i, i) = -1;
        }
        CHECK(IntegerMatrix(a.transpose() * j * a) == j);
    }

    TEST_CASE("a_pairing_that_a_symmetry_induces_is_mapped_to_that_symmetry") {
        // The slab's half turn about z swaps its two handles. Its class, read in the source's own
        // basis (the closest-point lift of the turned copy lives on the same connectivity), is a
        // pairing; mapping the source in that class by the pairing gives the half turn (the
        // harmonic map in its class, as an isometry), reached from the identity's closest points
        // by twists alone.
        const auto source = slab_surface(2, 40), target = slab_surface(2, 56);
        Mesh turned = *source;
        for (Vec3& p : turned.positions) p = Vec3(-p.x(), -p.y(), p.z());
        HyperbolicMapOptions unmeasured;
        unmeasured.report_class = false;
        const HyperbolicMap half_turn = map_hyperbolic(smap::test::shared_mesh(std::move(turned)), target, unmeasured);
        const Connectivity c(*source), tc(*target);
        const HomologyBasis source_basis = homology_basis(*source, c), target_basis = homology_basis(*target, tc);
        HandlePairing induced;
        REQUIRE(action_pairing(homology_action(c, source_basis, *half_turn.lift, *half_turn.surface, tc, target_basis),
                               induced));
        MESSAGE("the half turn's pairing: " << pairing_text(induced));
        CHECK(induced.handle == std::vector<int>{1, 0});

        HyperbolicMapOptions options;
        options.pairing = signed_handles_of(pairing_text(induced));
        const HyperbolicMap paired = map_hyperbolic(source, target, options);
        MESSAGE("by the pairing: " << paired.stats.twists << " twists from the " << paired.stats.initial_map
                                   << " (shift " << paired.stats.handle_shift << "), energy "
                                   << paired.stats.history.front().energy << " -> "
                                   << paired.stats.history.back().energy << " in " << paired.stats.iterations
                                   << " iterations");
        CHECK(paired.stats.pairing_origin == "caller");
        CHECK(paired.stats.pairing == pairing_text(induced));
        CHECK(paired.stats.twists > 0);
        CHECK(paired.stats.bijective);
        const double error = largest_image_distance(paired.map.image_positions(), half_turn.map.image_positions()) /
                             bounding_box(*source).diagonal();
        MESSAGE("half turn reproduced to " << error << " of the diagonal (largest)");
        CHECK(error < 1e-2);
    }
}
