// What a solved volumetric map is used for: viewable exports (PLY samples, PNG cross-sections
// with the documented colour map, .xyz point files), solid texture synthesis, information
// transfer, and deformation energies along a sequence with one factorization.
#include <doctest.h>

#include "test_support.h"
#include "volume_fixtures.h"

#include "io/image.h"
#include "volume/applications.h"
#include "volume/export.h"
#include "volume/measures.h"
#include "volume/mfs_domain.h"
#include "volume/point_file.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <string>

using namespace smap;
using namespace smap::volume;
using namespace smap::test::volume;

namespace {

MfsOptions far_sources() {
    MfsOptions o;
    o.offset_ratio = 0.3;  // accurate for 642 vertices (see test_mfs_maps.cpp)
    return o;
}

}  // namespace

TEST_SUITE("volume") {

TEST_CASE("the colour map runs blue, cyan, green, yellow, red at its five stops") {
    using C = std::array<uint8_t, 3>;
    CHECK(colour_map(0.0) == C{0, 0, 255});
    CHECK(colour_map(0.25) == C{0, 255, 255});
    CHECK(colour_map(0.5) == C{0, 255, 0});
    CHECK(colour_map(0.75) == C{255, 255, 0});
    CHECK(colour_map(1.0) == C{255, 0, 0});
    CHECK(colour_map(0.125) == C{0, 128, 255});  // halfway between the first two (127.5 rounds up)
    CHECK(colour_map(-3.0) == C{0, 0, 255});     // clamped
    CHECK(colour_map(std::nan("")) == C{0, 0, 0});
}

TEST_CASE("PLY point clouds carry their scalar properties as little-endian floats") {
    PointMatrix p(2, 3);
    p << 1, 2, 3, -4, 5.5, 6;
    const std::vector<uint8_t> ply = point_cloud_ply(p, {{"energy", {0.25, 8.0}}});
    const std::string text(ply.begin(), ply.end());
    const size_t end = text.find("end_header\n");
    REQUIRE(end != std::string::npos);
    CHECK(text.find("format binary_little_endian 1.0") != std::string::npos);
    CHECK(text.find("element vertex 2") != std::string::npos);
    CHECK(text.find("property float energy") != std::string::npos);
    const size_t body = end + std::strlen("end_header\n");
    REQUIRE(ply.size() == body + 2 * 4 * 4);
    auto float_at = [&](size_t index) {
        uint32_t bits = 0;
        for (int b = 0; b < 4; ++b) bits |= uint32_t(ply[body + 4 * index + size_t(b)]) << (8 * b);
        float f;
        std::memcpy(&f, &bits, 4);
        return f;
    };
    CHECK(float_at(0) == 1.0f);
    CHECK(float_at(3) == 0.25f);
    CHECK(float_at(5) == 5.5f);
    CHECK(float_at(7) == 8.0f);
    CHECK_THROWS_AS(point_cloud_ply(p, {{"bad name", {1, 2}}}), Error);
    CHECK_THROWS_AS(point_cloud_ply(p, {{"short", {1}}}), Error);
}

TEST_CASE("cross-sections are transparent outside the solid and coloured by the quantity inside") {
    const Mesh ball = make_icosphere(1.0, 3);
    const MfsDomain domain(ball, far_sources());
    // x -> (x, y, 2 z): det J = 2 everywhere, so the determinant slice is one colour.
    const HarmonicField map = domain.solve(mapped_vertices(ball, [](const Vec3& x) { return Vec3(x.x(), x.y(), 2 * x.z()); }));
    ColourRange range;
    const std::vector<uint8_t> png = map_slice_png(domain.solid(), map, central_slice(domain.solid(), 2, 64),
                                                   SliceQuantity::JacobianDeterminant, ElasticMaterial{}, range);
    const Image image = io::decode_image(png);
    CHECK(image.width == 64);
    CHECK(image.height == 64);
    REQUIRE(image.channels == 4);
    CHECK(range.min == doctest::Approx(2.0).epsilon(1e-4));
    CHECK(range.max == doctest::Approx(2.0).epsilon(1e-4));
    auto pixel = [&](int x, int y) { return image.pixels.data() + (size_t(y) * size_t(image.width) + size_t(x)) * 4; };
    CHECK(pixel(0, 0)[3] == 0);    // corner: outside the ball
    CHECK(pixel(32, 32)[3] == 255);  // centre: inside
    // A fixed range puts det J = 2 at t = 1/2: green.
    ColourRange fixed{1.0, 3.0};
    const Image g = io::decode_image(map_slice_png(domain.solid(), map, central_slice(domain.solid(), 2, 64),
                                                   SliceQuantity::JacobianDeterminant, ElasticMaterial{}, fixed));
    const uint8_t* c = g.pixels.data() + (size_t(32) * size_t(g.width) + 32) * 4;
    CHECK(int(c[0]) == 0);
    CHECK(int(c[1]) == 255);
    CHECK(int(c[2]) == 0);
}

TEST_CASE("xyz point files round-trip points and carry Jacobians") {
    const PointMatrix p = parse_xyz("# points\n0.1 0.2 0.3\n\n-1e-3 4 5 # trailing comment\n");
    REQUIRE(p.rows() == 2);
    CHECK(p(1, 0) == -1e-3);
    CHECK(parse_xyz(format_xyz(p)) == p);
    CHECK_THROWS_AS(parse_xyz("1 2\n"), Error);
    CHECK_THROWS_AS(parse_xyz("1 2 3 4\n"), Error);
    CHECK_THROWS_AS(parse_xyz("1 two 3\n"), Error);
    FieldEvaluation e;
    e.values = p;
    for (int j = 0; j < 3; ++j) e.gradient[j] = Eigen::MatrixXd::Constant(2, 3, double(j + 1));
    const std::string line = format_xyz(p, &e).substr(0, format_xyz(p, &e).find('\n'));
    CHECK(line == "0.1 0.2 0.3 1 2 3 1 2 3 1 2 3");
}

TEST_CASE("solid texture synthesis carries surface texture coordinates into the solid") {
    Mesh ball = make_icosphere(1.0, 3);
    // Texture coordinates linear in position, so their harmonic extension is the same linear
    // function: (u, v) = ((x + 1) / 2, (1 - y) / 2), image row 0 at the top.
    Channel& uv = ball.corner_attributes.add(kChannelUV, 2, 3 * ball.faces.size());
    for (int f = 0; f < ball.face_count(); ++f)
        for (int k = 0; k < 3; ++k) {
            const Vec3& x = ball.positions[size_t(ball.faces[size_t(f)][size_t(k)])];
            uv.at(size_t(3 * f + k))[0] = float((x.x() + 1) / 2);
            uv.at(size_t(3 * f + k))[1] = float((1 - x.y()) / 2);
        }
    // A 64 x 64 image whose red channel is the column and green the row, times 4.
    std::vector<uint8_t> pixels(64 * 64 * 3);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            pixels[size_t(3 * (64 * y + x))] = uint8_t(4 * x);
            pixels[size_t(3 * (64 * y + x) + 1)] = uint8_t(4 * y);
            pixels[size_t(3 * (64 * y + x) + 2)] = 0;
        }
    ball.base_color_texture = std::make_shared<const Image>(io::make_png_image(64, 64, 3, pixels));
    const MfsDomain domain(ball, far_sources());
    const SlicePlane plane{2, 0.0, 40};
    const Image slice = io::decode_image(solid_texture_slice_png(domain, ball, plane));
    const SliceSamples samples = slice_samples(domain.solid(), plane);
    int checked = 0;
    for (size_t i = 0; i < samples.pixels.size(); i += 7) {
        const Vec3 p = samples.points.row(Eigen::Index(i)).transpose();
        if (p.norm() > 0.9) continue;  // away from the texture's wrap-around at the border
        const auto expected = sample_texture(*ball.base_color_texture, (p.x() + 1) / 2, (1 - p.y()) / 2);
        const uint8_t* got = slice.pixels.data() + size_t(samples.pixels[i]) * 4;
        CHECK(std::abs(int(got[0]) - int(expected[0])) <= 1);
        CHECK(std::abs(int(got[1]) - int(expected[1])) <= 1);
        CHECK(int(got[3]) == 255);
        ++checked;
    }
    CHECK(checked > 50);
}

TEST_CASE("information transfer samples target fields at the images of source points") {
    const Mesh ball = make_icosphere(1.0, 3);
    const MfsDomain domain(ball, far_sources());
    const HarmonicField doubled = domain.solve(mapped_vertices(ball, [](const Vec3& x) { return Vec3(2.0 * x); }));
    // g(q) = q_x + 2 q_y - 3 q_z on a grid over [-2, 2]^3: trilinear interpolation is exact.
    ScalarGrid grid;
    grid.origin = Vec3::Constant(-2.0);
    grid.spacing = Vec3::Constant(0.5);
    grid.dims[0] = grid.dims[1] = grid.dims[2] = 9;
    for (int k = 0; k < 9; ++k)
        for (int j = 0; j < 9; ++j)
            for (int i = 0; i < 9; ++i) {
                const Vec3 q = grid.origin + 0.5 * Vec3(i, j, k);
                grid.values.push_back(q.x() + 2 * q.y() - 3 * q.z());
            }
    const PointMatrix p = interior_points(domain.solid(), 100);
    const std::vector<double> values = transfer_grid(doubled, p, grid);
    for (Eigen::Index i = 0; i < p.rows(); ++i)
        CHECK(values[size_t(i)] == doctest::Approx(2 * (p(i, 0) + 2 * p(i, 1) - 3 * p(i, 2))).epsilon(1e-6).scale(0));
    CHECK(std::isnan(grid.sample(Vec3(3, 0, 0))));
    // The distance field of the target (the ball of radius 2) at f(p) = 2p: the map's error is
    // about 1e-7 and distances are 1-Lipschitz.
    Mesh big = ball;
    for (Vec3& x : big.positions) x *= 2.0;
    const Solid target(big);
    const std::vector<double> distance = transfer_distance(doubled, p, target);
    for (Eigen::Index i = 0; i < p.rows(); ++i)
        CHECK(std::abs(distance[size_t(i)] - target.signed_distance(2.0 * p.row(i).transpose())) < 1e-6);
}

TEST_CASE("deformation energies along a sequence match frame-by-frame solves, with one factorization") {
    const Mesh ball = make_icosphere(1.0, 2);
    MfsOptions o;
    o.offset_ratio = 0.3;
    const MfsDomain domain(ball, o);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Vec3(0, 1, 1).normalized()).matrix();
    std::vector<Eigen::MatrixXd> frames;
    for (int f = 0; f < 20; ++f) {
        const double s = 1.0 + 0.01 * f;  // stretching along x, growing over the sequence
        frames.push_back(mapped_vertices(ball, [&](const Vec3& x) { return Vec3(r * Vec3(s * x.x(), x.y(), x.z())); }));
    }
    GridOptions grid;
    grid.resolution = 12;
    const std::vector<FrameEnergy> sequence = sequence_energies(domain, frames, grid);
    REQUIRE(sequence.size() == frames.size());
    // s = 1 is a rotation; 162 vertices fit to about 1e-5, leaving strains near 1e-4.
    CHECK(sequence[0].energy.deformation_energy < 1e-6);
    for (size_t f = 0; f < frames.size(); f += 7) {
        const EnergyReport single = map_energies(domain, domain.solve(frames[f]), frames[f], grid);
        CHECK(sequence[f].energy.deformation_energy == doctest::Approx(single.deformation_energy).epsilon(1e-9));
        CHECK(sequence[f].energy.normalized_harmonic_energy ==
              doctest::Approx(single.normalized_harmonic_energy).epsilon(1e-9));
    }
    for (size_t f = 1; f < frames.size(); ++f)  // more stretch, more energy
        CHECK(sequence[f].energy.deformation_energy > sequence[f - 1].energy.deformation_energy);
    // A stretch by s along x: eps = diag(s^2 - 1, 0, 0), eta = (lambda / 2 + mu)(s^2 - 1)^2.
    const double s = 1.19, e = s * s - 1;
    const ElasticMaterial m;
    CHECK(sequence.back().energy.deformation_energy ==
          doctest::Approx((m.lambda / 2 + m.mu) * e * e * sequence.back().energy.grid_volume).epsilon(1e-4).scale(0));
}

}  // TEST_SUITE
