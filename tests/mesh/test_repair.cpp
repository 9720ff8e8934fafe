// Safe repairs of input meshes: each does what it says, reports it, and leaves valid meshes alone.
#include <doctest.h>

#include "core/error.h"
#include "hand_meshes.h"
#include "mesh/primitives.h"
#include "mesh/repair.h"
#include "mesh/validation.h"

#include <limits>
#include <string>

using namespace smap;
using namespace smap::test;

namespace {

MeshOptions repairs(uint32_t flags, double weld_tolerance = 0.0) {
    MeshOptions o;
    o.repair = flags;
    o.weld_tolerance = weld_tolerance;
    return o;
}

constexpr uint32_t kAllRepairs = SMAP_REPAIR_REMOVE_UNREFERENCED | SMAP_REPAIR_WELD_DUPLICATES | SMAP_REPAIR_ORIENT |
                                 SMAP_REPAIR_DROP_DEGENERATE | SMAP_REPAIR_DROP_DUPLICATE_FACES;

// A corner channel whose value at corner k of face f is (vertex, f): it shows whether corner
// values travel with their corners when faces are reordered or flipped.
void tag_corners(Mesh& m) {
    Channel& ch = m.corner_attributes.add(kChannelUV, 2, 3 * m.faces.size());
    for (size_t f = 0; f < m.faces.size(); ++f)
        for (size_t k = 0; k < 3; ++k) {
            ch.at(3 * f + k)[0] = float(m.faces[f][k]);
            ch.at(3 * f + k)[1] = float(f);
        }
}

void tag_vertices(Mesh& m) {
    Channel& ch = m.vertex_attributes.add("id", 1, m.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v) ch.values[v] = float(v);
}

}  // namespace

TEST_CASE("valid_meshes_pass_every_repair_unchanged_and_unreported") {
    for (Mesh m : {octahedron(), grid(4, 3, 0.2), grid_torus(6, 5), grid_cylinder(5, 2)}) {
        tag_corners(m);
        tag_vertices(m);
        std::string report;
        const Mesh out = repair_mesh(m, repairs(kAllRepairs, 1e-6), &report);
        CHECK(identical(out, m));
        CHECK(report.empty());
    }
}

TEST_CASE("remove_unreferenced_drops_only_unused_vertices_and_keeps_order") {
    const Mesh o = octahedron();
    Mesh m;
    const std::vector<int> place = {0, 2, 3, 4, 6, 7};  // octahedron vertex -> index here
    m.positions.assign(8, Vec3(9, 9, 9));
    m.positions[5] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);  // unused junk is fine to drop
    for (int v = 0; v < 6; ++v) m.positions[size_t(place[size_t(v)])] = o.positions[size_t(v)];
    for (const Face& t : o.faces) m.faces.push_back({place[size_t(t[0])], place[size_t(t[1])], place[size_t(t[2])]});
    tag_vertices(m);
    std::string report;
    const Mesh out = prepare_mesh(m, repairs(SMAP_REPAIR_REMOVE_UNREFERENCED), &report);
    CHECK(report == "removed 2 unreferenced vertices\n");
    CHECK(same_geometry(out, o));
    CHECK(out.vertex_attributes.find("id")->values == std::vector<float>{0, 2, 3, 4, 6, 7});
}

TEST_CASE("weld_merges_vertices_within_tolerance_and_reports_the_count") {
    // The grid cut at column 2: faces right of it use copies of the column's vertices, moved
    // by up to 1e-8; welding at 1e-6 restores the grid exactly (the originals come first).
    const int nx = 4, ny = 3;
    const Mesh g = grid(nx, ny);
    Mesh split = g;
    std::vector<int> copy_of(g.positions.size(), -1);
    Jitter random(5);
    for (int j = 0; j <= ny; ++j) {
        const int v = j * (nx + 1) + 2;
        copy_of[size_t(v)] = split.vertex_count();
        split.positions.push_back(g.positions[size_t(v)] + 1e-8 * Vec3(random(), random(), random()));
    }
    for (int f = 0; f < g.face_count(); ++f) {
        const int cell_i = (f / 2) % nx;
        if (cell_i < 2) continue;
        for (int& v : split.faces[size_t(f)])
            if (copy_of[size_t(v)] >= 0) v = copy_of[size_t(v)];
    }
    tag_corners(split);
    tag_vertices(split);
    REQUIRE(topology_of(split).component_count == 2);
    std::string report;
    const Mesh out = prepare_mesh(split, repairs(SMAP_REPAIR_WELD_DUPLICATES, 1e-6), &report);
    CHECK(report == "welded 4 duplicate vertices (tolerance 1e-06)\n");
    CHECK(same_geometry(out, g));
    CHECK(topology_of(out).component_count == 1);
    // Corner values are untouched by welding (texture seams survive), vertex values follow.
    CHECK(same_channels(out.corner_attributes, split.corner_attributes));
    REQUIRE(out.vertex_attributes.find("id")->values.size() == g.positions.size());
    for (size_t v = 0; v < g.positions.size(); ++v) CHECK(out.vertex_attributes.find("id")->values[v] == float(v));

    // Copies 2e-6 away stay apart at tolerance 1e-6.
    Mesh apart = split;
    for (int j = 0; j <= ny; ++j) {
        const int v = j * (nx + 1) + 2;
        apart.positions[size_t(copy_of[size_t(v)])] = g.positions[size_t(v)] + Vec3(2e-6, 0, 0);
    }
    std::string none;
    const Mesh kept = repair_mesh(apart, repairs(SMAP_REPAIR_WELD_DUPLICATES, 1e-6), &none);
    CHECK(none.empty());
    CHECK(identical(kept, apart));

    // Tolerance 0 merges exactly equal positions only.
    Mesh exact = split;
    for (int j = 0; j <= ny; ++j) {
        const int v = j * (nx + 1) + 2;
        exact.positions[size_t(copy_of[size_t(v)])] = g.positions[size_t(v)];
    }
    exact.positions[size_t(copy_of[size_t(2)])].x() += 1e-12;  // the bottom copy is not exact
    std::string exact_report;
    const Mesh welded = repair_mesh(exact, repairs(SMAP_REPAIR_WELD_DUPLICATES, 0.0), &exact_report);
    CHECK(exact_report == "welded 3 duplicate vertices (tolerance 0)\n");
    CHECK(welded.vertex_count() == g.vertex_count() + 1);
}

TEST_CASE("orient_flips_faces_back_and_their_corner_channels_with_them") {
    const Mesh o = octahedron();
    Mesh m = o;
    tag_corners(m);
    for (int f : {1, 6}) {
        std::swap(m.faces[size_t(f)][1], m.faces[size_t(f)][2]);
        Channel* uv = m.uvs();
        std::swap_ranges(uv->at(size_t(3 * f + 1)), uv->at(size_t(3 * f + 1)) + 2, uv->at(size_t(3 * f + 2)));
    }
    REQUIRE(validate(m)[0].status == SMAP_ERROR_INCONSISTENT_ORIENTATION);
    std::string report;
    const Mesh out = prepare_mesh(m, repairs(SMAP_REPAIR_ORIENT), &report);
    CHECK(report == "flipped 2 faces to orient the mesh consistently\n");
    CHECK(out.faces == o.faces);
    const Channel* uv = out.uvs();
    for (size_t f = 0; f < out.faces.size(); ++f)
        for (size_t k = 0; k < 3; ++k) {
            CHECK(uv->at(3 * f + k)[0] == float(out.faces[f][k]));
            CHECK(uv->at(3 * f + k)[1] == float(f));
        }
}

TEST_CASE("orient_makes_a_sphere_with_a_third_of_its_faces_flipped_valid") {
    const Mesh sphere = subdivided_sphere(3);  // 512 faces
    Mesh m = sphere;
    int flipped = 0;
    for (int f = 0; f < m.face_count(); f += 3, ++flipped) std::swap(m.faces[size_t(f)][1], m.faces[size_t(f)][2]);
    std::string report;
    const Mesh out = prepare_mesh(m, repairs(SMAP_REPAIR_ORIENT), &report);
    CHECK(report == "flipped " + std::to_string(flipped) + " faces to orient the mesh consistently\n");
    CHECK(out.faces == sphere.faces);
    CHECK(signed_volume(out) > 0.0);
    CHECK(topology_of(out).genus == 0);

    // With two thirds flipped the majority wins: the mesh ends up consistently inward.
    Mesh most = sphere;
    int unflipped = 0;
    for (int f = 0; f < most.face_count(); ++f)
        if (f % 3 != 0) std::swap(most.faces[size_t(f)][1], most.faces[size_t(f)][2]);
        else ++unflipped;
    std::string most_report;
    const Mesh inward = prepare_mesh(most, repairs(SMAP_REPAIR_ORIENT), &most_report);
    CHECK(most_report == "flipped " + std::to_string(unflipped) + " faces to orient the mesh consistently\n");
    CHECK(signed_volume(inward) == doctest::Approx(-signed_volume(sphere)).epsilon(1e-12));
}

TEST_CASE("orient_treats_components_separately") {
    Mesh m = octahedron();
    Mesh t = tetrahedron();
    for (Face& f : t.faces) std::swap(f[1], f[2]);  // wholly inward: consistent, left alone
    append_mesh(m, t);
    std::swap(m.faces[0][1], m.faces[0][2]);
    std::string report;
    const Mesh out = prepare_mesh(m, repairs(SMAP_REPAIR_ORIENT), &report);
    CHECK(report == "flipped 1 face to orient the mesh consistently\n");
    CHECK(topology_of(out).component_count == 2);
}

TEST_CASE("orienting_a_moebius_strip_fails_as_non_orientable_naming_an_edge") {
    const Mesh m = moebius_strip(9);
    bool threw = false;
    try {
        (void)repair_mesh(m, repairs(SMAP_REPAIR_ORIENT), nullptr);
    } catch (const Error& e) {
        threw = true;
        CHECK(e.status() == SMAP_ERROR_NON_ORIENTABLE);
        const std::string message = e.what();
        CHECK(message.find("not orientable") != std::string::npos);
        CHECK(message.find("edge (") != std::string::npos);
    }
    CHECK(threw);
}

TEST_CASE("drop_degenerate_removes_flat_and_repeated_vertex_faces") {
    const Mesh g = grid(3, 3);
    Mesh m = g;
    m.faces.push_back({0, 1, 2});  // along the bottom side: zero area
    m.faces.push_back({5, 5, 6});  // repeated vertex
    tag_corners(m);
    std::string report;
    const Mesh out = prepare_mesh(m, repairs(SMAP_REPAIR_DROP_DEGENERATE), &report);
    CHECK(report == "dropped 2 degenerate faces (repeated vertex or zero area)\n");
    CHECK(same_geometry(out, g));
    const Channel* uv = out.uvs();
    REQUIRE(uv->values.size() == 6 * g.faces.size());
    for (size_t f = 0; f < g.faces.size(); ++f) CHECK(uv->at(3 * f)[1] == float(f));
}

TEST_CASE("drop_duplicate_faces_keeps_the_first_of_each_vertex_set") {
    const Mesh o = octahedron();
    Mesh m = o;
    m.faces.push_back(o.faces[3]);
    m.faces.push_back({o.faces[0][1], o.faces[0][2], o.faces[0][0]});  // rotated
    m.faces.push_back({o.faces[5][0], o.faces[5][2], o.faces[5][1]});  // reversed
    std::string report;
    const Mesh out = prepare_mesh(m, repairs(SMAP_REPAIR_DROP_DUPLICATE_FACES), &report);
    CHECK(report == "dropped 3 duplicate faces\n");
    CHECK(same_geometry(out, o));
}

TEST_CASE("a_polygon_soup_becomes_a_valid_sphere_with_one_line_per_repair") {
    // Every face with its own three vertices (as in STL), two faces flipped, one stray vertex.
    const Mesh o = octahedron();
    Mesh soup;
    for (const Face& t : o.faces) {
        const int base = soup.vertex_count();
        for (int v : t) soup.positions.push_back(o.positions[size_t(v)]);
        soup.faces.push_back({base, base + 1, base + 2});
    }
    soup.positions.emplace_back(3, 3, 3);
    std::swap(soup.faces[2][1], soup.faces[2][2]);
    std::swap(soup.faces[7][1], soup.faces[7][2]);
    std::string report;
    const Mesh out = prepare_mesh(soup, repairs(kAllRepairs, 1e-9), &report);
    CHECK(report ==
          "welded 18 duplicate vertices (tolerance 1e-09)\n"
          "removed 1 unreferenced vertex\n"
          "flipped 2 faces to orient the mesh consistently\n");
    const auto s = topology_of(out);
    CHECK(s.vertex_count == 6);
    CHECK(s.face_count == 8);
    CHECK(s.euler_characteristic == 2);
    CHECK(signed_volume(out) > 0.0);
}

TEST_CASE("repair_refuses_out_of_range_indices") {
    Mesh m = octahedron();
    m.faces[4][2] = 17;
    CHECK_THROWS_WITH_AS((void)repair_mesh(m, repairs(kAllRepairs), nullptr), doctest::Contains("face 4"), Error);
    try {
        (void)repair_mesh(m, repairs(SMAP_REPAIR_REMOVE_UNREFERENCED), nullptr);
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_INDEX_OUT_OF_RANGE);
    }
}

TEST_CASE("a_genus_two_surface_given_as_a_soup_with_random_flips_is_repaired_to_genus_two") {
    const Mesh surface = make_genus_surface(2, 12);
    Mesh soup;
    Jitter random(3);
    int flipped = 0;
    for (const Face& t : surface.faces) {
        const int base = soup.vertex_count();
        for (int v : t) soup.positions.push_back(surface.positions[size_t(v)]);
        soup.faces.push_back({base, base + 1, base + 2});
        if (random() > 0.4) {  // about 30% of the faces
            std::swap(soup.faces.back()[1], soup.faces.back()[2]);
            ++flipped;
        }
    }
    std::string report;
    const Mesh out = prepare_mesh(soup, repairs(kAllRepairs, 1e-9), &report);
    CHECK(report == "welded " + std::to_string(soup.vertex_count() - surface.vertex_count()) +
                        " duplicate vertices (tolerance 1e-09)\n"
                        "flipped " + std::to_string(flipped) + " faces to orient the mesh consistently\n");
    const auto s = topology_of(out);
    CHECK(s.vertex_count == surface.vertex_count());
    CHECK(s.face_count == surface.face_count());
    CHECK(s.genus == 2);
    CHECK(signed_volume(out) == doctest::Approx(signed_volume(surface)).epsilon(1e-12));
}
