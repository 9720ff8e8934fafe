// The volume section of the C ABI, called as a C program would: the handle lifecycle, solve
// and evaluate with Jacobians, measures, sequences, exports, remeshing and transfer; bad
// handles, NULL pointers, short buffers and bad input get their documented statuses, and
// nothing the caller owns changes on failure.
#include <doctest.h>

#include "test_support.h"

#include "io/image.h"

#include <smap.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

struct Ball {
    smap_mesh* mesh = nullptr;
    std::vector<double> positions;
    size_t vertices = 0;

    explicit Ball(int subdivisions = 2) {
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, subdivisions, 1.0, 0, 0, &mesh) == SMAP_OK);
        REQUIRE(smap_mesh_vertex_count(mesh, &vertices) == SMAP_OK);
        positions.resize(3 * vertices);
        REQUIRE(smap_mesh_copy_positions(mesh, positions.data(), positions.size()) == SMAP_OK);
    }
    ~Ball() { smap_mesh_destroy(mesh); }
};

smap_volmap_options far_options() {
    smap_volmap_options o;
    smap_volmap_options_default(&o);
    o.offset_ratio = 0.3;
    return o;
}

// x -> A x + t
void affine(const double* x, double* y) {
    y[0] = 1.2 * x[0] + 0.3 * x[1] - 0.1 * x[2] + 0.5;
    y[1] = 0.2 * x[0] + 0.9 * x[1] + 0.4 * x[2] - 0.2;
    y[2] = -0.3 * x[0] + 0.1 * x[1] + 1.1 * x[2] + 0.3;
}

}  // namespace

TEST_SUITE("volume") {

TEST_CASE("C ABI: a volmap is created, solved, evaluated with Jacobians and destroyed") {
    Ball ball;
    smap_volmap_options o = far_options();
    smap_volmap* map = nullptr;
    REQUIRE(smap_volmap_create(ball.mesh, &o, nullptr, nullptr, &map) == SMAP_OK);
    smap_volmap_info info;
    REQUIRE(smap_volmap_get_info(map, &info) == SMAP_OK);
    CHECK(info.boundary_vertex_count == ball.vertices);
    // 0.6 and 0.8 points per vertex, doubled while the identity misses the held-out points by
    // more than 1e-5 of the model size (a coarse ball of a few hundred vertices).
    const double refinement = double(info.source_count) / std::lround(0.6 * double(ball.vertices));
    CHECK(std::abs(std::log2(refinement) - std::round(std::log2(refinement))) < 0.01);
    CHECK(double(info.collocation_count) / double(info.source_count) == doctest::Approx(0.8 / 0.6).epsilon(0.01));
    CHECK(info.method == SMAP_VOLMAP_REGULARIZED_QR);
    CHECK(info.rank == info.source_count);
    smap_volmap_fit fit;
    REQUIRE(smap_volmap_get_fit(map, &fit) == SMAP_OK);
    CHECK(fit.regularization == 1e-8);
    CHECK(fit.effective_rank > 0.0);
    CHECK(fit.effective_rank <= double(info.source_count));
    CHECK(fit.held_out_error <= fit.held_out_tolerance);
    CHECK(fit.collocation_error <= fit.held_out_error * 10.0);
    CHECK(smap_volmap_get_fit(map, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_volmap_get_fit(nullptr, &fit) == SMAP_ERROR_INVALID_HANDLE);
    CHECK(info.dimension == 0);
    CHECK(info.offset_distance == doctest::Approx(0.3 * info.model_size));
    std::vector<double> sources(3 * info.source_count);
    CHECK(smap_volmap_copy_sources(map, sources.data(), sources.size()) == SMAP_OK);
    for (size_t i = 0; i < info.source_count; ++i)
        CHECK(std::sqrt(sources[3 * i] * sources[3 * i] + sources[3 * i + 1] * sources[3 * i + 1] +
                        sources[3 * i + 2] * sources[3 * i + 2]) > 1.0);

    double point[3] = {0.1, -0.2, 0.3}, value[3] = {7, 7, 7};
    CHECK(smap_volmap_evaluate(map, point, 1, value, 3, nullptr, 0) == SMAP_ERROR_INVALID_ARGUMENT);  // not solved
    CHECK(value[0] == 7);

    std::vector<double> targets(ball.positions.size());
    for (size_t v = 0; v < ball.vertices; ++v) affine(&ball.positions[3 * v], &targets[3 * v]);
    REQUIRE(smap_volmap_solve(map, targets.data(), targets.size()) == SMAP_OK);
    double jacobian[9];
    REQUIRE(smap_volmap_evaluate(map, point, 1, value, 3, jacobian, 9) == SMAP_OK);
    double expected[3];
    affine(point, expected);
    // 642-vertex accuracy is 1e-7 with far sources; 162 vertices give about 1e-5.
    for (int c = 0; c < 3; ++c) CHECK(value[c] == doctest::Approx(expected[c]).epsilon(1e-4).scale(0));
    CHECK(jacobian[0] == doctest::Approx(1.2).epsilon(1e-3).scale(0));
    CHECK(jacobian[5] == doctest::Approx(0.4).epsilon(1e-3).scale(0));  // d f_1 / d z
    CHECK(jacobian[6] == doctest::Approx(-0.3).epsilon(1e-3).scale(0)); // d f_2 / d x
    REQUIRE(smap_volmap_get_info(map, &info) == SMAP_OK);
    CHECK(info.dimension == 3);

    smap_volmap_measures m;
    REQUIRE(smap_volmap_measure(map, nullptr, &m) == SMAP_OK);
    CHECK(m.grid_sample_count > 1000);
    CHECK(m.folded_count == 0);
    CHECK(m.target_volume == doctest::Approx(1.009 * m.source_volume).epsilon(1e-12));  // det A = 1.009
    CHECK(m.c_error >= 0.0);
    smap_volmap_destroy(map);
    smap_volmap_destroy(nullptr);  // harmless
    CHECK(smap_volmap_get_info(map, &info) == SMAP_ERROR_INVALID_HANDLE);  // destroyed
}

TEST_CASE("C ABI: volmap entry points refuse bad handles, NULL pointers, short buffers and bad input") {
    Ball ball;
    smap_volmap_options o = far_options();
    smap_volmap* map = nullptr;
    CHECK(smap_volmap_create(nullptr, &o, nullptr, nullptr, &map) == SMAP_ERROR_INVALID_HANDLE);
    CHECK(smap_volmap_create(ball.mesh, &o, nullptr, nullptr, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    smap_volmap_options bad = o;
    bad.method = 9;
    CHECK(smap_volmap_create(ball.mesh, &bad, nullptr, nullptr, &map) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(map == nullptr);
    auto cancel = [](void*, double) { return 1; };
    CHECK(smap_volmap_create(ball.mesh, &o, cancel, nullptr, &map) == SMAP_ERROR_CANCELLED);
    CHECK(map == nullptr);

    // A mesh handle is not a volmap handle.
    smap_volmap_info info;
    CHECK(smap_volmap_get_info(reinterpret_cast<smap_volmap*>(ball.mesh), &info) == SMAP_ERROR_INVALID_HANDLE);
    CHECK(std::string(smap_last_error()).find("smap_mesh") != std::string::npos);

    REQUIRE(smap_volmap_create(ball.mesh, &o, nullptr, nullptr, &map) == SMAP_OK);
    CHECK(smap_volmap_solve(map, ball.positions.data(), ball.positions.size() - 3) == SMAP_ERROR_SIZE_MISMATCH);
    CHECK(smap_volmap_solve(map, nullptr, 0) == SMAP_ERROR_INVALID_ARGUMENT);
    REQUIRE(smap_volmap_solve(map, ball.positions.data(), ball.positions.size()) == SMAP_OK);  // identity
    std::vector<double> small(5, -1.0);
    CHECK(smap_volmap_copy_sources(map, small.data(), small.size()) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(small[0] == -1.0);
    double points[6] = {0, 0, 0, 0.1, 0.1, 0.1}, values[6] = {}, jac[9] = {};
    CHECK(smap_volmap_evaluate(map, points, 2, values, 5, nullptr, 0) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(smap_volmap_evaluate(map, points, 1, values, 3, jac, 8) == SMAP_ERROR_BUFFER_TOO_SMALL);

    // A target mesh with other connectivity or size.
    smap_mesh* other = nullptr;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 1, 1.0, 0, 0, &other) == SMAP_OK);
    CHECK(smap_volmap_solve_mesh(map, other) == SMAP_ERROR_SIZE_MISMATCH);
    smap_mesh_destroy(other);
    CHECK(smap_volmap_solve_mesh(map, ball.mesh) == SMAP_OK);

    // Texture coordinates are data like any other: a 2-component solution, not a map.
    std::vector<double> uv(2 * ball.vertices);
    for (size_t v = 0; v < ball.vertices; ++v) {
        uv[2 * v] = ball.positions[3 * v];
        uv[2 * v + 1] = ball.positions[3 * v + 1];
    }
    REQUIRE(smap_volmap_solve_values(map, uv.data(), ball.vertices, 2) == SMAP_OK);
    CHECK(smap_volmap_evaluate(map, points, 1, values, 2, nullptr, 0) == SMAP_OK);
    CHECK(values[0] == doctest::Approx(0.0).epsilon(1e-4));
    smap_volmap_measures m;
    CHECK(smap_volmap_measure(map, nullptr, &m) == SMAP_ERROR_INVALID_ARGUMENT);  // needs a map
    smap_volmap_destroy(map);

    // An open boundary and an inward one.
    std::vector<int32_t> triangles;
    size_t triangle_count = 0;
    REQUIRE(smap_mesh_triangle_count(ball.mesh, &triangle_count) == SMAP_OK);
    triangles.resize(3 * triangle_count);
    REQUIRE(smap_mesh_copy_triangles(ball.mesh, triangles.data(), triangles.size()) == SMAP_OK);
    smap_mesh* open = nullptr;
    REQUIRE(smap_mesh_create(ball.positions.data(), ball.vertices, triangles.data(), triangle_count - 1, nullptr, &open) ==
            SMAP_OK);
    CHECK(smap_volmap_create(open, &o, nullptr, nullptr, &map) == SMAP_ERROR_WRONG_TOPOLOGY);
    smap_mesh_destroy(open);
    for (size_t f = 0; f < triangle_count; ++f) std::swap(triangles[3 * f + 1], triangles[3 * f + 2]);
    smap_mesh* inward = nullptr;
    REQUIRE(smap_mesh_create(ball.positions.data(), ball.vertices, triangles.data(), triangle_count, nullptr, &inward) ==
            SMAP_OK);
    CHECK(smap_volmap_create(inward, &o, nullptr, nullptr, &map) == SMAP_ERROR_INCONSISTENT_ORIENTATION);
    smap_mesh_destroy(inward);

    // Given sources: one inside the ball, or two that coincide.
    double inside[12] = {3, 0, 0, 0, 3, 0, 0, 0, 3, 0.1, 0.1, 0.1};
    CHECK(smap_volmap_create_with_sources(ball.mesh, inside, 4, &o, nullptr, nullptr, &map) == SMAP_ERROR_BAD_GEOMETRY);
    double twice[12] = {3, 0, 0, 0, 3, 0, 0, 0, 3, 3, 0, 0};
    o.method = SMAP_VOLMAP_QR;  // the plain least squares reports rank deficiency
    CHECK(smap_volmap_create_with_sources(ball.mesh, twice, 4, &o, nullptr, nullptr, &map) == SMAP_ERROR_RANK_DEFICIENT);
    CHECK(std::string(smap_last_error()).find("rank 3 of 4") != std::string::npos);
}

TEST_CASE("C ABI: a surface map from the boundary gives the volmap its boundary condition") {
    Ball ball, small(1);
    smap_mesh* big = nullptr;  // the ball scaled by 2: same connectivity, other geometry
    std::vector<double> doubled(ball.positions);
    for (double& x : doubled) x *= 2.0;
    std::vector<int32_t> triangles;
    size_t triangle_count = 0;
    REQUIRE(smap_mesh_triangle_count(ball.mesh, &triangle_count) == SMAP_OK);
    triangles.resize(3 * triangle_count);
    REQUIRE(smap_mesh_copy_triangles(ball.mesh, triangles.data(), triangles.size()) == SMAP_OK);
    REQUIRE(smap_mesh_create(doubled.data(), ball.vertices, triangles.data(), triangle_count, nullptr, &big) == SMAP_OK);
    smap_map* surface = nullptr;
    REQUIRE(smap_map_create(ball.mesh, big, nullptr, nullptr, nullptr, &surface) == SMAP_OK);
    smap_volmap_options o = far_options();
    smap_volmap* map = nullptr;
    REQUIRE(smap_volmap_create(ball.mesh, &o, nullptr, nullptr, &map) == SMAP_OK);
    REQUIRE(smap_volmap_solve_surface_map(map, surface) == SMAP_OK);
    // The boundary condition is the map's image of every vertex, whatever the map is.
    std::vector<double> images(ball.positions.size()), mapped(ball.positions.size());
    REQUIRE(smap_map_copy_image_positions(surface, images.data(), images.size()) == SMAP_OK);
    REQUIRE(smap_volmap_evaluate(map, ball.positions.data(), ball.vertices, mapped.data(), mapped.size(), nullptr, 0) ==
            SMAP_OK);
    double error = 0.0;
    for (size_t i = 0; i < images.size(); ++i) error = std::max(error, std::abs(mapped[i] - images[i]));
    // The fit at the vertices of a 162-vertex boundary, with the far sources: 1.2e-5 measured.
    CHECK(error < 5e-5);
    smap_map* other = nullptr;  // a map from another mesh
    REQUIRE(smap_map_create(small.mesh, big, nullptr, nullptr, nullptr, &other) == SMAP_OK);
    CHECK(smap_volmap_solve_surface_map(map, other) == SMAP_ERROR_SIZE_MISMATCH);
    CHECK(smap_volmap_solve_surface_map(map, nullptr) == SMAP_ERROR_INVALID_HANDLE);
    smap_map_destroy(other);
    smap_map_destroy(surface);
    smap_mesh_destroy(big);
    smap_volmap_destroy(map);
}

TEST_CASE("C ABI: sequences, slices, sample clouds, remeshing and transfer") {
    Ball ball;
    smap_volmap_options o = far_options();
    smap_volmap* map = nullptr;
    REQUIRE(smap_volmap_create(ball.mesh, &o, nullptr, nullptr, &map) == SMAP_OK);
    smap_volmap_measure_options mo;
    REQUIRE(smap_volmap_measure_options_default(&mo) == SMAP_OK);
    CHECK(mo.grid_resolution == 32);
    CHECK(mo.lambda == 0.0335);
    CHECK(mo.mu == 0.0224);
    mo.grid_resolution = 12;

    // Two frames: the identity and a uniform stretch by 1.1.
    std::vector<double> frames(2 * ball.positions.size());
    for (size_t i = 0; i < ball.positions.size(); ++i) {
        frames[i] = ball.positions[i];
        frames[ball.positions.size() + i] = 1.1 * ball.positions[i];
    }
    double energy[2] = {-1, -1}, harmonic[2] = {-1, -1};
    CHECK(smap_volmap_sequence_energies(map, frames.data(), frames.size(), 2, &mo, nullptr, nullptr, energy, harmonic,
                                        1) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(energy[0] == -1);
    REQUIRE(smap_volmap_sequence_energies(map, frames.data(), frames.size(), 2, &mo, nullptr, nullptr, energy, harmonic,
                                          2) == SMAP_OK);
    // 162 vertices fit to about 1e-5, so strains of 1e-4 and densities of 1e-9 remain.
    CHECK(energy[0] < 1e-6);
    // A uniform stretch by 1.1 has the constant density eta = (3 / 2)(3 lambda + 2 mu)(1.1^2 - 1)^2
    // (0.0096); the energy is eta times the volume the grid measures (12 cells a side), a few
    // percent above the ball's polyhedral volume, computed here from the boundary.
    size_t triangle_count = 0;
    REQUIRE(smap_mesh_triangle_count(ball.mesh, &triangle_count) == SMAP_OK);
    std::vector<int32_t> corners(3 * triangle_count);
    REQUIRE(smap_mesh_copy_triangles(ball.mesh, corners.data(), corners.size()) == SMAP_OK);
    double volume = 0.0;
    for (size_t t = 0; t < triangle_count; ++t) {
        const double* a = &ball.positions[3 * size_t(corners[3 * t])];
        const double* b = &ball.positions[3 * size_t(corners[3 * t + 1])];
        const double* c = &ball.positions[3 * size_t(corners[3 * t + 2])];
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                   a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
    }
    const double eta = 1.5 * (3.0 * mo.lambda + 2.0 * mo.mu) * std::pow(1.1 * 1.1 - 1.0, 2);
    CAPTURE(energy[1]);
    CAPTURE(eta * volume);
    CHECK(std::abs(energy[1] / (eta * volume) - 1.0) < 0.06);  // measured 4.3% (the grid's volume)
    // A uniform scaling does not change the normalized harmonic energy.
    CHECK(harmonic[1] == doctest::Approx(harmonic[0]).epsilon(1e-4).scale(0));

    size_t size = 0;
    CHECK(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_HARMONIC_DENSITY, 32, &mo, nullptr, 0, &size) ==
          SMAP_ERROR_INVALID_ARGUMENT);  // no solution yet
    REQUIRE(smap_volmap_solve(map, frames.data() + ball.positions.size(), ball.positions.size()) == SMAP_OK);
    REQUIRE(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_HARMONIC_DENSITY, 32, &mo, nullptr, 0, &size) == SMAP_OK);
    std::vector<uint8_t> png(size);
    CHECK(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_HARMONIC_DENSITY, 32, &mo, png.data(), size - 1, &size) ==
          SMAP_ERROR_BUFFER_TOO_SMALL);
    REQUIRE(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_HARMONIC_DENSITY, 32, &mo, png.data(), png.size(), &size) ==
            SMAP_OK);
    const smap::Image image = smap::io::decode_image(png);
    CHECK(image.width == 32);
    // The size query keeps its product for the copy; a copy without one, or after other
    // arguments or another solution, makes the product it is asked for.
    std::vector<uint8_t> direct(png.size() + 64);
    size_t direct_size = 0;
    REQUIRE(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_HARMONIC_DENSITY, 32, &mo, direct.data(), direct.size(),
                                  &direct_size) == SMAP_OK);
    CHECK(std::equal(png.begin(), png.end(), direct.begin(), direct.begin() + std::ptrdiff_t(direct_size)));
    REQUIRE(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_HARMONIC_DENSITY, 32, &mo, nullptr, 0, &size) == SMAP_OK);
    size_t other_size = 0;
    REQUIRE(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_DISPLACEMENT, 48, &mo, nullptr, 0, &other_size) == SMAP_OK);
    std::vector<uint8_t> other(other_size);
    REQUIRE(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_DISPLACEMENT, 48, &mo, other.data(), other.size(), &other_size) ==
            SMAP_OK);
    CHECK(smap::io::decode_image(other).width == 48);
    REQUIRE(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_DISPLACEMENT, 48, &mo, nullptr, 0, &size) == SMAP_OK);
    REQUIRE(smap_volmap_solve(map, frames.data(), ball.positions.size()) == SMAP_OK);  // the identity: no displacement
    std::vector<uint8_t> after(size + 4096);
    size_t after_size = 0;
    REQUIRE(smap_volmap_slice_png(map, 2, 0.0, SMAP_VOLMAP_DISPLACEMENT, 48, &mo, after.data(), after.size(), &after_size) ==
            SMAP_OK);
    after.resize(after_size);
    CHECK(after != other);  // made from the new solution, not the size query's
    REQUIRE(smap_volmap_solve(map, frames.data() + ball.positions.size(), ball.positions.size()) == SMAP_OK);
    CHECK(smap_volmap_slice_png(map, 3, 0.0, SMAP_VOLMAP_HARMONIC_DENSITY, 32, &mo, nullptr, 0, &size) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_volmap_slice_png(map, 0, 0.0, 17, 32, &mo, nullptr, 0, &size) == SMAP_ERROR_INVALID_ARGUMENT);

    REQUIRE(smap_volmap_samples_ply(map, &mo, nullptr, 0, &size) == SMAP_OK);
    std::vector<uint8_t> ply(size);
    REQUIRE(smap_volmap_samples_ply(map, &mo, ply.data(), ply.size(), &size) == SMAP_OK);
    CHECK(std::string(ply.begin(), ply.begin() + 3) == "ply");

    // Remesh a one-tetrahedron MEDIT file through x -> 1.1 x: volume grows by 1.331.
    const std::string in = smap::test::scratch_path("capi_volume_in.mesh"), out = smap::test::scratch_path("capi_volume_out.node");
    FILE* file = std::fopen(in.c_str(), "w");
    REQUIRE(file);
    std::fputs("MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n0.5 0 0 0\n0 0.5 0 0\n0 0 0.5 0\n"
               "Tetrahedra\n1\n1 2 3 4 0\nEnd\n",
               file);
    std::fclose(file);
    size_t inverted = 99;
    REQUIRE(smap_volmap_remesh_file(map, in.c_str(), out.c_str(), &inverted) == SMAP_OK);
    CHECK(inverted == 0);
    CHECK(smap_volmap_remesh_file(map, smap::test::scratch_path("missing.mesh").c_str(), out.c_str(), nullptr) ==
          SMAP_ERROR_IO);

    // Transfer: a grid holding g(q) = q_z over [-2, 2]^3 sampled at f(p) = 1.1 p.
    const int32_t dims[3] = {3, 3, 3};
    const double origin[3] = {-2, -2, -2}, spacing[3] = {2, 2, 2};
    std::vector<double> grid;
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) grid.push_back(-2.0 + 2.0 * k);
    const double p[3] = {0.1, 0.2, 0.3};
    double transferred = 0;
    REQUIRE(smap_volmap_transfer_grid(map, p, 1, grid.data(), dims, origin, spacing, &transferred, 1) == SMAP_OK);
    CHECK(transferred == doctest::Approx(0.33).epsilon(1e-4).scale(0));
    smap_volmap_destroy(map);
}

}  // TEST_SUITE
