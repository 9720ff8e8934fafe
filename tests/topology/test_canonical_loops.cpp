#include "io/io.h"
#include "mesh/editing.h"
#include "mesh/primitives.h"
#include "mesh/topology_summary.h"
#include "test_support.h"
#include "topology/canonical_loops.h"
#include "topology/cut_to_disk.h"
#include "topology/shortest_paths.h"
#include "topology/system_of_loops.h"
#include "topology_fixtures.h"

#include <doctest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

using namespace smap;
using namespace smap::topology;

namespace {

SchemaWord canonical_word(int genus) {
    SchemaWord word;
    for (int i = 0; i < genus; ++i)
        word.insert(word.end(), {{2 * i, +1}, {2 * i + 1, +1}, {2 * i, -1}, {2 * i + 1, -1}});
    return word;
}

// A word of a system of loops drawn uniformly by rejection: a random arrangement of the 2g
// loops' two sides whose corners glue to one point.
SchemaWord random_system_word(int genus, uint64_t& state) {
    auto next = [&](int bound) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return int((state >> 33) % uint64_t(bound));
    };
    for (;;) {
        SchemaWord word;
        for (int loop = 0; loop < 2 * genus; ++loop) word.insert(word.end(), {{loop, +1}, {loop, -1}});
        for (int k = int(word.size()) - 1; k > 0; --k) std::swap(word[size_t(k)], word[size_t(next(k + 1))]);
        if (schema_vertex_count(word) == 1) return word;
    }
}

// The symplectic form J of a_1, b_1, ..., a_g, b_g: a_i . b_i = +1.
std::vector<std::vector<int>> symplectic_form(int genus) {
    std::vector<std::vector<int>> j(size_t(2 * genus), std::vector<int>(size_t(2 * genus), 0));
    for (int i = 0; i < genus; ++i) {
        j[size_t(2 * i)][size_t(2 * i + 1)] = 1;
        j[size_t(2 * i + 1)][size_t(2 * i)] = -1;
    }
    return j;
}

// Everything canonical_system_of_loops promises about `canonical`, built from `input` (a system
// of loops of `surface`).
void check_canonical(const Mesh& surface, const SystemOfLoops& input, const SystemOfLoops& canonical) {
    const int genus = input.genus;
    CHECK(canonical.genus == genus);
    REQUIRE(int(canonical.loops.size()) == 2 * genus);
    CHECK(check_system_of_loops(canonical) == "");
    CHECK(canonical.base_vertex == input.base_vertex);
    CHECK(canonical.split_count >= input.split_count);
    CHECK(canonical.mesh.vertex_count() - input.mesh.vertex_count() == canonical.split_count - input.split_count);
    // The input's vertices first with their positions, its faces first in order (a split face
    // keeps its index for a piece of itself), face_origin on the original surface.
    REQUIRE(canonical.mesh.vertex_count() >= input.mesh.vertex_count());
    bool same_positions = true;
    for (int v = 0; v < input.mesh.vertex_count(); ++v)
        same_positions = same_positions && canonical.mesh.positions[size_t(v)] == input.mesh.positions[size_t(v)];
    CHECK(same_positions);
    REQUIRE(canonical.face_origin.size() == canonical.mesh.faces.size());
    bool origins = true;
    for (size_t f = 0; f < canonical.face_origin.size(); ++f) {
        origins = origins && canonical.face_origin[f] >= 0 && canonical.face_origin[f] < surface.face_count();
        if (f < input.face_origin.size()) origins = origins && canonical.face_origin[f] == input.face_origin[f];
    }
    CHECK(origins);
    REQUIRE(canonical.lengths.size() == canonical.loops.size());
    for (size_t i = 0; i < canonical.loops.size(); ++i)
        CHECK(canonical.lengths[i] == doctest::Approx(path_length(canonical.mesh, canonical.loops[i])));

    // The intersection form, every pair in both orders, is J.
    const Connectivity connectivity(canonical.mesh);
    CHECK(test::full_intersection_matrix(connectivity, canonical.loops) == symplectic_form(genus));

    // The cut is one disk (with the surface's holes) reading a_1 b_1 a_1^-1 b_1^-1 ... from corner 0.
    const DiskCut cut = cut_to_disk(canonical);
    CHECK(test::not_one_disk(surface, cut.disk) == "");
    REQUIRE(int(cut.corners.size()) == 4 * genus);
    std::vector<int> loops, signs, partners;
    for (int i = 0; i < genus; ++i) {
        loops.insert(loops.end(), {2 * i, 2 * i + 1, 2 * i, 2 * i + 1});
        signs.insert(signs.end(), {+1, +1, -1, -1});
        partners.insert(partners.end(), {4 * i + 2, 4 * i + 3, 4 * i, 4 * i + 1});
    }
    CHECK(cut.side_loop == loops);
    CHECK(cut.side_sign == signs);
    CHECK(cut.side_partner == partners);
    CHECK(schema_word(cut) == canonical_word(genus));
}

double total_length(const SystemOfLoops& system) {
    double total = 0.0;
    for (double length : system.lengths) total += length;
    return total;
}

void check_surface(const Mesh& surface, int genus, const LoopOptions& options = {}) {
    const SystemOfLoops input = system_of_loops(surface, options);
    REQUIRE(input.genus == genus);
    const SystemOfLoops canonical = canonical_system_of_loops(input);
    check_canonical(surface, input, canonical);
    // Cut-and-paste diagonals cross the polygon, so the loops get longer, but boundedly.
    CAPTURE(total_length(input));
    CAPTURE(total_length(canonical));
    CHECK(total_length(canonical) <= 8.0 * double(genus) * total_length(input));
}

}  // namespace

TEST_SUITE("topology") {
    TEST_CASE("topology_canonical_word_algebra_cut_and_paste_of_a_square") {
        // The torus x y x^-1 y^-1 cut along its diagonal from corner 0 to corner 2 and pasted along x:
        // z y z^-1 y^-1 (z in x's slot), canonical again.
        const SchemaWord square = canonical_word(1);
        const SchemaWord pasted = cut_and_paste(square, 0, 2, 0);
        CHECK(word_rotation(square, pasted) >= 0);
        CHECK(schema_vertex_count(pasted) == 1);
        CHECK(canonical_block_offset(pasted) == 0);
        // A diagonal parallel to a side, pasted along that side's loop, gives the word back, the loop
        // now oriented along that side.
        const SchemaWord genus_two = canonical_word(2);
        for (int s = 0; s < 8; ++s) {
            CAPTURE(s);
            SchemaWord expected = genus_two;
            if (genus_two[size_t(s)].sign < 0)
                for (SchemaSide& side : expected)
                    if (side.loop == genus_two[size_t(s)].loop) side.sign = -side.sign;
            CHECK(word_rotation(expected, cut_and_paste(genus_two, s, (s + 1) % 8, genus_two[size_t(s)].loop)) >= 0);
        }
        // Errors: not a diagonal, not separating, not a system of loops.
        CHECK_THROWS_AS(cut_and_paste(square, 1, 1, 0), Error);
        CHECK_THROWS_AS(cut_and_paste(square, 0, 1, 1), Error);
        CHECK_THROWS_AS(normalization_steps({{0, +1}, {0, -1}, {1, +1}, {1, -1}}), Error);  // corners glue to 3 points
        CHECK_THROWS_AS(normalization_steps({{0, +1}, {0, +1}, {1, +1}, {1, -1}}), Error);
        CHECK(canonical_block_offset({{0, +1}, {1, +1}, {0, -1}, {2, +1}, {1, -1}, {3, +1}, {2, -1}, {3, -1}}) == -1);
    }

    TEST_CASE("topology_canonical_word_algebra_normalizes_random_words_in_at_most_2g_minus_2_steps") {
        uint64_t state = 20240611;
        for (int genus = 1; genus <= 5; ++genus) {
            CAPTURE(genus);
            size_t longest = 0;
            for (int trial = 0; trial < (genus <= 4 ? 400 : 100); ++trial) {
                const SchemaWord word = random_system_word(genus, state);
                CAPTURE(trial);
                const std::vector<CutAndPasteStep> steps = normalization_steps(word);
                REQUIRE(steps.size() <= size_t(2 * (genus - 1)));
                longest = std::max(longest, steps.size());
                SchemaWord current = word;
                bool replayed = true;
                for (const CutAndPasteStep& step : steps) {
                    // Each planned word is the cut-and-paste of the one before and a system of loops.
                    replayed =
                        replayed &&
                        step.word == cut_and_paste(current, step.from_corner, step.to_corner, step.replaced_loop) &&
                        schema_vertex_count(step.word) == 1;
                    current = step.word;
                }
                CHECK(replayed);
                CHECK(canonical_block_offset(current) >= 0);
            }
            CAPTURE(longest);
            if (genus >= 2) CHECK(longest >= 1);
        }
    }

    TEST_CASE("topology_canonical_replace_loop_by_diagonal_reads_the_predicted_word") {
        const Mesh surface = make_genus_surface(2, 30);
        const SystemOfLoops input = system_of_loops(surface);
        const SchemaWord before = schema_word(cut_to_disk(input));
        // Every diagonal from corner 0 and every loop it separates.
        int steps = 0;
        for (int to = 1; to < 8; ++to)
            for (int loop = 0; loop < 4; ++loop) {
                bool separates = true;
                try {
                    cut_and_paste(before, 0, to, loop);
                } catch (const Error&) {
                    separates = false;
                }
                if (!separates || steps >= 6) continue;
                CAPTURE(to);
                CAPTURE(loop);
                ++steps;
                const SystemOfLoops after = replace_loop_by_diagonal(input, 0, to, loop);
                CHECK(check_system_of_loops(after) == "");
                CHECK(word_rotation(cut_and_paste(before, 0, to, loop), schema_word(cut_to_disk(after))) >= 0);
                for (int other = 0; other < 4; ++other)
                    if (other != loop) CHECK(after.loops[size_t(other)] == input.loops[size_t(other)]);
            }
        CHECK(steps == 6);
    }

    TEST_CASE("topology_canonical_system_of_loops_on_tori_and_genus_surfaces") {
        check_surface(make_torus(2.0, 0.7, 32), 1);
        for (int genus = 1; genus <= 4; ++genus)
            for (int resolution : {24, 36}) {
                CAPTURE(genus);
                CAPTURE(resolution);
                check_surface(make_genus_surface(genus, resolution), genus);
            }
    }

    TEST_CASE("topology_canonical_system_of_loops_from_several_base_vertices") {
        const Mesh surface = make_genus_surface(3, 30);
        const Connectivity c(surface);
        int low = 0;
        for (int v = 0; v < surface.vertex_count(); ++v)
            if (c.valence(v) < c.valence(low)) low = v;
        // A low-valence vertex, the first vertex of face 0 (the loops then pass the lowest-numbered
        // faces that decide cut_to_disk's corner 0), and two others.
        for (int base : {low, surface.faces[0][0], surface.vertex_count() / 3, (2 * surface.vertex_count()) / 3}) {
            CAPTURE(base);
            LoopOptions options;
            options.base_vertex = base;
            check_surface(surface, 3, options);
        }
    }

    TEST_CASE("topology_canonical_system_of_loops_with_holes") {
        const Mesh closed = make_genus_surface(2, 30);
        const int f = closed.face_count();
        const Mesh holed = remove_faces(closed, {f / 7, f / 2, (5 * f) / 6}).mesh;
        check_surface(holed, 2);
    }

    TEST_CASE("topology_canonical_system_of_loops_on_corpus_meshes") {
        for (const auto& entry : std::vector<std::pair<std::string, int>>{{"3holes.off", 3}, {"fertility.off", 4}}) {
            const std::string& name = entry.first;
            const int genus = entry.second;
            CAPTURE(name);
            const std::string path = test::corpus_path(name);
            if (path.empty()) {
                MESSAGE("skipped: ../shared/meshes/" << name << " is absent");
                continue;
            }
            check_surface(io::load_mesh(path), genus);
        }
    }

    TEST_CASE("topology_canonical_system_of_loops_refuses_bad_input_and_honours_cancellation") {
        const SystemOfLoops sphere = system_of_loops(make_icosphere(1.0, 2));
        CHECK_THROWS_AS(canonical_system_of_loops(sphere), Error);
        SystemOfLoops broken = system_of_loops(make_genus_surface(2, 24));
        broken.loops[1] = broken.loops[0];
        CHECK_THROWS_AS(canonical_system_of_loops(broken), Error);

        const SystemOfLoops input = system_of_loops(make_genus_surface(2, 24));
        int calls = 0;
        auto cancel_on_second = [](void* user, double) -> int { return ++*static_cast<int*>(user) >= 2; };
        try {
            canonical_system_of_loops(input, Progress(cancel_on_second, &calls));
            FAIL("not cancelled");
        } catch (const Error& e) {
            CHECK(e.status() == SMAP_ERROR_CANCELLED);
        }
        CHECK(calls == 2);
    }

}  // TEST_SUITE
