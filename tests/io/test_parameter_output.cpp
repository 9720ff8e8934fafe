// Writing parameterizations (io::save_mesh_with_parameters): OBJ carries the parameter points
// themselves, `vt u v` in round-trip double digits, and glTF carries (u, 1 - v) as floats.
// The written text is read back here with strtod, independently of smap's OBJ reader (which
// stores texture coordinates as floats).
#include "conformal/conformal.h"
#include "io/io.h"
#include "mesh/connectivity.h"
#include "mesh/primitives.h"
#include "uniformization/uniformization.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace smap;

namespace {

// The vt point of every corner of an OBJ's faces, in face order (faces must be triangles with
// v/vt corners, as save_obj writes them).
std::vector<Vec2> corner_vt_of_obj(const std::vector<uint8_t>& bytes) {
    std::istringstream in(std::string(bytes.begin(), bytes.end()));
    std::vector<Vec2> vt, corners;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "vt") {
            std::string u, v;
            words >> u >> v;
            vt.emplace_back(std::strtod(u.c_str(), nullptr), std::strtod(v.c_str(), nullptr));
        } else if (keyword == "f") {
            std::string corner;
            while (words >> corner) {
                const size_t slash = corner.find('/');
                REQUIRE(slash != std::string::npos);
                const long index = std::strtol(corner.c_str() + slash + 1, nullptr, 10);
                REQUIRE(index >= 1);
                REQUIRE(size_t(index) <= vt.size());
                corners.push_back(vt[size_t(index - 1)]);
            }
        }
    }
    return corners;
}

double relative_difference(const Vec2& a, const Vec2& b) {
    const double scale = std::max(a.norm(), b.norm());
    return scale > 0.0 ? (a - b).norm() / scale : 0.0;
}

}  // namespace

TEST_SUITE("io") {

TEST_CASE("parameter_output_obj_disk_boundary_is_the_unit_circle_to_double_precision") {
    const Mesh disk = make_disk(1.7, 12);
    const Connectivity connectivity(disk);
    const conformal::DiskMapResult map = conformal::disk_map(disk, connectivity);
    const std::vector<Vec2> corner_uv = io::corner_parameters(disk, map.uv);
    const std::vector<Vec2> written =
        corner_vt_of_obj(io::save_mesh_with_parameters_memory(disk, corner_uv, io::Format::Obj));
    REQUIRE(written.size() == corner_uv.size());
    double worst_radius_error = 0.0, worst_difference = 0.0;
    int boundary_corners = 0;
    for (size_t c = 0; c < written.size(); ++c) {
        worst_difference = std::max(worst_difference, relative_difference(written[c], corner_uv[c]));
        if (!connectivity.is_boundary_vertex(disk.faces[c / 3][c % 3])) continue;
        ++boundary_corners;
        worst_radius_error = std::max(worst_radius_error, std::abs(written[c].norm() - 1.0));
    }
    MESSAGE("disk: " << boundary_corners << " boundary corners, max ||vt| - 1| " << worst_radius_error
                     << ", max relative difference to the map " << worst_difference);
    CHECK(boundary_corners > 0);
    CHECK(worst_radius_error < 1e-15);
    CHECK(worst_difference == 0.0);  // round-trip digits: the doubles themselves
    // The disk's v is not flipped: the written layout has the map's orientation (positive area).
    const Vec2 a = written[0], b = written[1], c = written[2];
    const double map_area = (corner_uv[1] - corner_uv[0]).x() * (corner_uv[2] - corner_uv[0]).y() -
                            (corner_uv[1] - corner_uv[0]).y() * (corner_uv[2] - corner_uv[0]).x();
    const double written_area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    CHECK(written_area * map_area > 0.0);
}

TEST_CASE("parameter_output_obj_annulus_radii_are_one_and_the_modulus") {
    const Mesh annulus = make_annulus(0.5, 2.0, 24);
    const Connectivity connectivity(annulus);
    const conformal::AnnulusMapResult map = conformal::annulus_map(annulus, connectivity);
    const std::vector<Vec2> written = corner_vt_of_obj(
        io::save_mesh_with_parameters_memory(annulus, io::corner_parameters(annulus, map.uv), io::Format::Obj));
    std::vector<char> inner(size_t(annulus.vertex_count()), 0), outer(inner);
    for (int v : map.inner_loop) inner[size_t(v)] = 1;
    for (int v : map.outer_loop) outer[size_t(v)] = 1;
    double inner_error = 0.0, outer_error = 0.0;
    for (size_t c = 0; c < written.size(); ++c) {
        const size_t v = size_t(annulus.faces[c / 3][c % 3]);
        if (inner[v]) inner_error = std::max(inner_error, std::abs(written[c].norm() - 1.0));
        if (outer[v]) outer_error = std::max(outer_error, std::abs(written[c].norm() / map.modulus - 1.0));
    }
    MESSAGE("annulus: modulus " << map.modulus << ", max inner radius error " << inner_error
                                << ", max relative outer radius error " << outer_error);
    CHECK(!map.inner_loop.empty());
    CHECK(!map.outer_loop.empty());
    CHECK(inner_error < 1e-15);
    CHECK(outer_error < 1e-15);
}

TEST_CASE("parameter_output_obj_keeps_the_digits_of_a_poincare_layout_near_the_rim") {
    const Mesh surface = make_genus_surface(2, 12);
    const uniformization::Uniformization u = uniformization::uniformize(surface);
    REQUIRE(u.metric.converged);
    const uniformization::FundamentalDomain& d = u.domain;
    const Mesh& layout = u.loops.mesh;
    std::vector<Vec2> corner_uv(3 * layout.faces.size());
    double outermost = 0.0;
    for (size_t f = 0; f < layout.faces.size(); ++f)
        for (size_t k = 0; k < 3; ++k) {
            const auto z = d.position[size_t(d.cut.disk.faces[f][k])];
            corner_uv[3 * f + k] = Vec2(z.real(), z.imag());
            outermost = std::max(outermost, std::abs(z));
        }
    const std::vector<Vec2> written =
        corner_vt_of_obj(io::save_mesh_with_parameters_memory(layout, corner_uv, io::Format::Obj));
    REQUIRE(written.size() == corner_uv.size());
    double worst = 0.0, worst_rim_distance = 0.0;
    for (size_t c = 0; c < written.size(); ++c) {
        worst = std::max(worst, relative_difference(written[c], corner_uv[c]));
        // Near the rim what matters is the distance to it, 1 - |z|: it must keep its digits too.
        const double expected = 1.0 - corner_uv[c].norm(), got = 1.0 - written[c].norm();
        worst_rim_distance = std::max(worst_rim_distance, std::abs(got - expected) / expected);
    }
    MESSAGE("Poincare layout: max |z| " << outermost << " (1 - |z| = " << 1.0 - outermost << "), max relative difference "
                                        << worst << ", max relative error of 1 - |z| " << worst_rim_distance);
    CHECK(outermost > 0.9);  // the corners of a genus-2 fundamental domain lie near the rim
    CHECK(worst < 1e-15);
    CHECK(worst_rim_distance < 1e-15);
}

TEST_CASE("parameter_output_gltf_stores_the_texture_convention_and_obj_reads_back_the_same_uvs") {
    const Mesh disk = make_disk(1.0, 6);
    const Connectivity connectivity(disk);
    const std::vector<Vec2> corner_uv = io::corner_parameters(disk, conformal::disk_map(disk, connectivity).uv);
    for (const io::Format format : {io::Format::Glb, io::Format::Obj}) {
        const std::vector<uint8_t> bytes = io::save_mesh_with_parameters_memory(disk, corner_uv, format);
        const Mesh back = io::load_mesh_memory(bytes.data(), bytes.size(), format);
        REQUIRE(back.face_count() == disk.face_count());
        const Channel* uv = back.uvs();
        REQUIRE(uv != nullptr);
        // smap's uv channel follows glTF (v down): (u, 1 - v), to float precision, in both formats.
        double worst = 0.0;
        for (size_t c = 0; c < corner_uv.size(); ++c) {
            worst = std::max(worst, std::abs(double(uv->at(c)[0]) - corner_uv[c].x()));
            worst = std::max(worst, std::abs(double(uv->at(c)[1]) - (1.0 - corner_uv[c].y())));
        }
        MESSAGE(std::string(io::format_name(format)) << ": max |uv - (u, 1 - v)| " << worst);
        CHECK(worst < 1.2e-7);  // float rounding of values in [-1, 2]
    }
}

TEST_CASE("parameter_output_rejects_a_layout_of_the_wrong_size") {
    const Mesh disk = make_disk(1.0, 4);
    const std::vector<Vec2> too_few(size_t(disk.vertex_count()), Vec2::Zero());
    CHECK(test::status_of([&] { io::save_mesh_with_parameters_memory(disk, too_few, io::Format::Obj); }) ==
          SMAP_ERROR_SIZE_MISMATCH);
    CHECK(test::status_of([&] { io::corner_parameters(disk, std::vector<Vec2>(2)); }) == SMAP_ERROR_SIZE_MISMATCH);
}

}  // TEST_SUITE
