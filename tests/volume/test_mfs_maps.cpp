// Harmonic volumetric maps by the method of fundamental solutions, against known answers.
//
// Sizes: the tests use icospheres of 642 vertices and tori and genus-3 solids of about a
// thousand, so that the whole file runs in about a second natively. At that size, 0.6 sources
// per vertex on the default offset (0.1 of the model size) resolve smooth data to 2e-4 to 2e-3
// (largest relative error inside, harmonic polynomials of degree 2 and 3, and a point source);
// tests that need 1e-6 place the sources farther out (offset 0.3), which the MFS theory and
// figure 41 predict to be more accurate (the error decays like (R / rho)^k with the source
// radius rho) at the price of a larger condition number, still far from the rank tolerance.
#include <doctest.h>

#include "volume_fixtures.h"

#include "volume/measures.h"
#include "volume/mfs_domain.h"

#include <cmath>
#include <functional>
#include <string>

using namespace smap;
using namespace smap::volume;
using namespace smap::test::volume;
using smap::test::status_of;

namespace {

// The dissertation's method as these tests study it: fixed ratios, the plain least-squares
// solution (the default regularized solve and refinement of coarse meshes are tested on real
// meshes in test_corpus_volmap.cpp and in test_least_squares.cpp).
MfsOptions options_with(double offset, double source_ratio = 0.6, double collocation_ratio = 0.8) {
    MfsOptions o;
    o.placement = SourcePlacement::OffsetSurface;
    o.method = LeastSquaresMethod::HouseholderQr;
    o.refine = false;
    o.held_out_tolerance = 0.0;
    o.offset_ratio = offset;
    o.source_ratio = source_ratio;
    o.collocation_ratio = collocation_ratio;
    return o;
}

Eigen::Matrix3d rotation(double angle, const Vec3& axis) { return Eigen::AngleAxisd(angle, axis.normalized()).matrix(); }

// Max error of an affine boundary map reproduced at interior points, relative to the image size.
double affine_interior_error(const Mesh& boundary, const MfsOptions& options, int samples = 400) {
    const Affine f = test_affine();
    const MfsDomain domain(boundary, options);
    const HarmonicField map = domain.solve(mapped_vertices(boundary, f));
    const PointMatrix p = interior_points(domain.solid(), samples);
    return relative_max_error(map.map_points(p), mapped_points(p, f));
}

}  // namespace

TEST_SUITE("volume") {

TEST_CASE("an affine boundary map is reproduced inside the solid to 1e-6") {
    // Affine maps are harmonic and linear on every triangle, so the boundary data is exact
    // everywhere on the boundary; all that remains is the MFS approximation error.
    const Mesh ball = make_icosphere(1.0, 3);
    const Affine f = test_affine();
    const MfsDomain domain(ball, options_with(0.3));
    const HarmonicField map = domain.solve(mapped_vertices(ball, f));
    const PointMatrix p = interior_points(domain.solid(), 500);
    const FieldEvaluation e = map.evaluate(p, true);
    CHECK(relative_max_error(e.values, mapped_points(p, f)) < 1e-6);
    // The Jacobian of an affine map is its matrix, everywhere (one derivative costs accuracy
    // near the boundary, where the error oscillates between collocation points).
    double jacobian_error = 0.0;
    for (Eigen::Index i = 0; i < p.rows(); ++i)
        if (p.row(i).norm() < 0.8) jacobian_error = std::max(jacobian_error, (e.jacobian(i) - f.a).norm());
    CHECK(jacobian_error < 1e-5 * f.a.norm());
}

TEST_CASE("analytic Jacobians match central differences of the field") {
    const Mesh ball = make_icosphere(1.0, 2);
    const MfsDomain domain(ball, options_with(0.2));
    const HarmonicField field = domain.solve(vertex_values(
        ball, {[](const Vec3& x) { return x.x() * x.y() * x.z(); }, [](const Vec3& x) { return x.x() * x.x() - x.z() * x.z(); },
               [](const Vec3& x) { return 1.0 / (x - Vec3(2, 1, 0)).norm(); }}));
    const PointMatrix p = interior_points(domain.solid(), 50);
    const FieldEvaluation e = field.evaluate(p, true);
    const double h = 1e-5;
    for (int axis = 0; axis < 3; ++axis) {
        PointMatrix plus = p, minus = p;
        plus.col(axis).array() += h;
        minus.col(axis).array() -= h;
        const Eigen::MatrixXd difference = (field.evaluate(plus, false).values - field.evaluate(minus, false).values) / (2 * h);
        // Central differences: O(h^2 f''') truncation plus O(eps |f| / h) rounding, about 1e-9.
        CHECK((difference - e.gradient[axis]).cwiseAbs().maxCoeff() < 1e-7);
    }
}

TEST_CASE("the identity boundary map gives zero strain, zero deformation energy and harmonic energy 3") {
    const Mesh ball = make_icosphere(1.0, 3);
    const MfsDomain domain(ball, options_with(0.3));
    const Eigen::MatrixXd identity = mapped_vertices(ball, [](const Vec3& x) { return x; });
    const HarmonicField map = domain.solve(identity);
    GridOptions grid;
    grid.resolution = 20;
    const EnergyReport e = map_energies(domain, map, identity, grid);
    REQUIRE(e.sample_count > 3000);
    // Values are exact to about 1e-7; one derivative divides that by the collocation spacing
    // (about 0.1), and the error grows towards the boundary where it oscillates.
    CHECK(e.max_strain < 1e-4);
    CHECK(e.deformation_energy < 1e-12);
    CHECK(e.folded_count == 0);
    // |J|^2 = 3 at every sample, so the normalized energy is 3 * grid volume / volume exactly;
    // the grid volume approximates the solid's to the grid's resolution.
    CHECK(e.normalized_harmonic_energy == doctest::Approx(3.0 * e.grid_volume / e.source_volume).epsilon(1e-6).scale(0));
    CHECK(e.grid_volume == doctest::Approx(e.source_volume).epsilon(0.05).scale(0));
}

TEST_CASE("a rigid motion costs no deformation energy and a uniform stretch costs the elastic one") {
    const Mesh ball = make_icosphere(1.0, 3);
    const MfsDomain domain(ball, options_with(0.3));
    const Eigen::Matrix3d r = rotation(0.7, Vec3(1, 2, 3));
    const Vec3 t(0.4, -1.0, 2.0);
    const Eigen::MatrixXd rigid = mapped_vertices(ball, [&](const Vec3& x) { return Vec3(r * x + t); });
    GridOptions grid;
    grid.resolution = 16;
    const EnergyReport moved = map_energies(domain, domain.solve(rigid), rigid, grid);
    CHECK(moved.deformation_energy < 1e-12);
    CHECK(moved.max_strain < 1e-4);
    // Uniform stretch by s: eps = (s^2 - 1) I, sigma = (3 lambda + 2 mu) eps, so
    // eta = (3 / 2)(3 lambda + 2 mu)(s^2 - 1)^2 at every point.
    const double s = 1.1;
    const Eigen::MatrixXd stretch = mapped_vertices(ball, [&](const Vec3& x) { return Vec3(s * (r * x) + t); });
    const EnergyReport stretched = map_energies(domain, domain.solve(stretch), stretch, grid);
    const ElasticMaterial m;
    const double eta = 1.5 * (3 * m.lambda + 2 * m.mu) * (s * s - 1) * (s * s - 1);
    CHECK(stretched.deformation_energy == doctest::Approx(eta * stretched.grid_volume).epsilon(1e-5).scale(0));
}

TEST_CASE("the normalized harmonic energy of an affine map is |A|^2 / det(A)^(2/3)") {
    const Mesh ball = make_icosphere(1.0, 3);
    const MfsDomain domain(ball, options_with(0.3));
    const Affine f = test_affine();
    const Eigen::MatrixXd targets = mapped_vertices(ball, f);
    GridOptions grid;
    grid.resolution = 16;
    const EnergyReport e = map_energies(domain, domain.solve(targets), targets, grid);
    // vol(M2) = det(A) vol(M1) exactly for the mapped polyhedron.
    CHECK(e.target_volume == doctest::Approx(f.a.determinant() * e.source_volume).epsilon(1e-12));
    const double expected = f.a.squaredNorm() / std::pow(f.a.determinant(), 2.0 / 3.0) * e.grid_volume / e.source_volume;
    CHECK(e.normalized_harmonic_energy == doctest::Approx(expected).epsilon(1e-6).scale(0));
}

TEST_CASE("harmonic polynomials and a point-source potential are reproduced, better with more sources") {
    const Mesh ball = make_icosphere(1.0, 3);
    const Vec3 a(2.0, 0.5, -0.3);  // outside the ball: 1/|x - a| is harmonic inside
    const std::vector<ScalarFunction> functions = {
        [](const Vec3& x) { return x.x() * x.x() - x.y() * x.y(); }, [](const Vec3& x) { return x.x() * x.y(); },
        [](const Vec3& x) { return x.x() * x.y() * x.z(); }, [&](const Vec3& x) { return 1.0 / (x - a).norm(); }};
    const Eigen::MatrixXd data = vertex_values(ball, functions);
    // Collocation points are vertices (cRatio <= 1), where the data is exact.
    const PointMatrix p = interior_points(Solid(ball), 400);
    const Eigen::MatrixXd expected = function_values(p, functions);
    Eigen::VectorXd previous = Eigen::VectorXd::Constant(4, 1e300);
    for (double ratio : {0.15, 0.3, 0.6}) {
        const MfsDomain domain(ball, options_with(0.1, ratio));
        const Eigen::MatrixXd values = domain.solve(data).evaluate(p, false).values;
        for (int c = 0; c < 4; ++c) {
            const double error = (values.col(c) - expected.col(c)).cwiseAbs().maxCoeff() / expected.col(c).cwiseAbs().maxCoeff();
            CAPTURE(ratio);
            CAPTURE(c);
            CAPTURE(error);
            if (previous(c) < 1e300) CHECK(error < previous(c));
            previous(c) = error;
        }
    }
    // 385 sources at the default offset: largest relative errors inside 1.8e-3 (x^2 - y^2),
    // 3.8e-4, 7.7e-4 and 1.6e-4 (the point source), measured; 3e-3 allowed.
    CHECK(previous.maxCoeff() < 3e-3);
}

TEST_CASE("sources on the offset surface fit better than as many on a bounding sphere") {
    // A torus, and boundary data singular in its hole. MFS converges fast only if the data
    // continues harmonically up to the source surface: the offset torus keeps the singularity
    // outside, the bounding sphere swallows it.
    const Mesh torus = make_torus(1.0, 0.4, 32);
    const std::vector<ScalarFunction> potential = {[](const Vec3& x) { return 1.0 / (x - Vec3(0.1, 0, 0.1)).norm(); }};
    const Eigen::MatrixXd data = vertex_values(torus, potential);
    MfsOptions offset = options_with(0.1, 0.4);
    MfsOptions sphere = offset;
    sphere.placement = SourcePlacement::BoundingSphere;  // radius: farthest vertex + the offset distance
    const MfsDomain on_offset(torus, offset), on_sphere(torus, sphere);
    REQUIRE(on_offset.info().source_count == on_sphere.info().source_count);
    const BoundaryFit a = boundary_fit(on_offset, on_offset.solve(data), data);
    const BoundaryFit b = boundary_fit(on_sphere, on_sphere.solve(data), data);
    CAPTURE(a.collocation.sum_squared);
    CAPTURE(b.collocation.sum_squared);
    CHECK(a.collocation.sum_squared < 0.1 * b.collocation.sum_squared);
    CHECK(a.held_out.rms < b.held_out.rms);
}

TEST_CASE("sources in front of a thin part fit data singular near it better than the offset surface alone") {
    // A torus whose tube (radius r = 0.06) is thinner than a third of the offset (0.3): the
    // feature-adaptive placement puts up to a quarter of the sources 3 r from it, the offset
    // surface's are 5 r away. The data, a point source 2 r above the tube, varies on the scale
    // of r, which sources 5 r away resolve only by cancellation. Measured with 1.2 sources per
    // vertex: 3.5e-4 against 1.1e-3 of the data's largest value (0.6 per vertex: 5.1e-3 against
    // 7.6e-3, where the whole tube is thin and a quarter of the sources cannot cover it).
    const double tube = 0.06;
    const Mesh torus = make_torus(1.0, tube, 160);
    const Vec3 pole(1.0, 0.0, 3.0 * tube);
    const std::vector<ScalarFunction> potential = {[&](const Vec3& x) { return 1.0 / (x - pole).norm(); }};
    MfsOptions adaptive;
    adaptive.refine = false;
    adaptive.held_out_tolerance = 0.0;
    adaptive.source_ratio = 1.2;
    adaptive.collocation_ratio = 1.6;
    MfsOptions uniform = adaptive;
    uniform.placement = SourcePlacement::OffsetSurface;
    const MfsDomain near(torus, adaptive), far(torus, uniform);
    REQUIRE(near.info().source_count == far.info().source_count);
    CHECK(near.info().near_source_count > 0);
    CHECK(near.info().near_source_count <= near.info().source_count / 4);
    CHECK(far.info().near_source_count == 0);
    // The nearest sources sit 3 r from the tube (within the polygon's inset), the offset's 5 r.
    CHECK(std::abs(near.info().min_source_distance - 3.0 * tube) < 0.5 * tube);
    CHECK(far.info().min_source_distance > 4.5 * tube);
    // Exact values at the collocation points, errors at the held-out ones (face centroids),
    // where a harmonic field's error is largest, relative to the data's largest value.
    const auto held_out_error = [&](const MfsDomain& domain) {
        const Eigen::MatrixXd fitted =
            domain.solve_collocation_values(function_values(domain.collocation_points(), potential))
                .evaluate(domain.held_out_points(), false, 1)
                .values;
        const Eigen::MatrixXd exact = function_values(domain.held_out_points(), potential);
        return (fitted - exact).cwiseAbs().maxCoeff() / exact.maxCoeff();
    };
    const double with_near = held_out_error(near), offset_only = held_out_error(far);
    CAPTURE(with_near);
    CAPTURE(offset_only);
    CHECK(with_near < 0.5 * offset_only);
    // Smooth data loses nothing that matters: the affine map still comes back to 1e-5.
    const Affine f = test_affine();
    const PointMatrix inside = interior_points(near.solid(), 400);
    const double affine =
        relative_max_error(near.solve(mapped_vertices(torus, f)).map_points(inside), mapped_points(inside, f));
    CAPTURE(affine);
    CHECK(affine < 1e-5);
}

TEST_CASE("the boundary error falls as the source and collocation ratios grow") {
    // Figure 41(d). The error over every boundary vertex (collocation points and the vertices
    // left out) measures the fit of the boundary map itself.
    const Mesh ball = make_icosphere(1.0, 3);
    const std::vector<ScalarFunction> functions = {[](const Vec3& x) { return x.x() * x.y() * x.z(); },
                                                   [](const Vec3& x) { return 1.0 / (x - Vec3(1.6, 0, 0.4)).norm(); }};
    const Eigen::MatrixXd data = vertex_values(ball, functions);
    PointMatrix vertices(ball.vertex_count(), 3);
    for (int v = 0; v < ball.vertex_count(); ++v) vertices.row(v) = ball.positions[size_t(v)].transpose();
    auto vertex_error = [&](double s, double c) {
        const MfsDomain domain(ball, options_with(0.1, s, c));
        return (domain.solve(data).evaluate(vertices, false).values - data).squaredNorm();
    };
    const double e1 = vertex_error(0.15, 0.4), e2 = vertex_error(0.3, 0.4), e3 = vertex_error(0.3, 0.8),
                 e4 = vertex_error(0.6, 0.8);
    CAPTURE(e1);
    CAPTURE(e2);
    CAPTURE(e3);
    CAPTURE(e4);
    CHECK(e2 < e1);  // more sources
    CHECK(e3 < e2);  // more collocation points
    CHECK(e4 < e3);
}

TEST_CASE("sources too close to the boundary destabilize the harmonic energy") {
    // Figure 41(c): the identity's normalized energy is 3 * grid volume / volume; sources very
    // near the surface fit the collocation points but ripple between them.
    const Mesh ball = make_icosphere(1.0, 2);
    const Eigen::MatrixXd identity = mapped_vertices(ball, [](const Vec3& x) { return x; });
    GridOptions grid;
    grid.resolution = 16;
    auto energy_error = [&](double offset) {
        const MfsDomain domain(ball, options_with(offset, 0.6, 1.0));
        const EnergyReport e = map_energies(domain, domain.solve(identity), identity, grid);
        return std::abs(e.normalized_harmonic_energy / (3.0 * e.grid_volume / e.source_volume) - 1.0);
    };
    const double close = energy_error(0.03), standard = energy_error(0.1);
    CAPTURE(close);
    CAPTURE(standard);
    CHECK(close > 10.0 * standard);
}

TEST_CASE("reusing the factorization for a new boundary condition equals a fresh solve") {
    const Mesh ball = make_icosphere(1.0, 2);
    const MfsOptions o = options_with(0.1);
    const MfsDomain first(ball, o);
    const Eigen::MatrixXd bc1 = mapped_vertices(ball, test_affine());
    const Eigen::MatrixXd bc2 = mapped_vertices(ball, [](const Vec3& x) {
        return Vec3(x.x() + 0.3 * x.y() * x.y(), std::sin(x.y()) + x.z(), x.z() * (1.0 + 0.2 * x.x()));
    });
    first.solve(bc1);
    const HarmonicField reused = first.solve(bc2);
    const MfsDomain second(ball, o);  // same seed: same points, same matrix
    const HarmonicField fresh = second.solve(bc2);
    CHECK((reused.weights() - fresh.weights()).norm() / fresh.weights().norm() < 1e-10);
    const PointMatrix p = interior_points(first.solid(), 100);
    CHECK(relative_max_error(reused.map_points(p), fresh.map_points(p)) < 1e-10);
}

TEST_CASE("maps a genus-1 solid") {
    const Mesh torus = make_torus(1.0, 0.4, 48);
    CHECK(affine_interior_error(torus, options_with(0.2, 0.4)) < 1e-4);
}

TEST_CASE("maps a genus-3 solid") {
    const Mesh body = make_genus_surface(3, 10);
    CHECK(affine_interior_error(body, options_with(0.15, 0.4)) < 1e-4);
}

TEST_CASE("maps a hollow solid with two boundary components") {
    const Mesh shell = hollow_sphere(1.0, 0.6, 3, 2);
    const MfsOptions o = options_with(0.1, 0.6);
    const MfsDomain domain(shell, o);
    CHECK(domain.info().boundary_component_count == 2);
    // Sources in the cavity too: some lie inside the inner sphere.
    int inside_cavity = 0;
    for (Eigen::Index i = 0; i < domain.sources().rows(); ++i) inside_cavity += domain.sources().row(i).norm() < 0.6;
    CHECK(inside_cavity > 0);
    // Sources this close to the surfaces (offset 0.1, for the cavity) leave about 1e-3 between
    // collocation points near the boundary, where the worst of 400 samples lies (measured 1.1e-3).
    CHECK(affine_interior_error(shell, o) < 2e-3);
    // Boundary data singular in the cavity needs those cavity sources.
    const Vec3 a(0.1, 0.0, 0.05);
    const std::vector<ScalarFunction> potential = {[&](const Vec3& x) { return 1.0 / (x - a).norm(); }};
    const PointMatrix p = interior_points(domain.solid(), 300);
    const double error = relative_max_error(domain.solve(vertex_values(shell, potential)).evaluate(p, false).values,
                                            function_values(p, potential));
    CHECK(error < 2e-3);
}

TEST_CASE("bad boundary conditions and bad source points get specific statuses") {
    const Mesh ball = make_icosphere(1.0, 2);
    const MfsDomain domain(ball, options_with(0.2));
    CHECK(status_of([&] { domain.solve(Eigen::MatrixXd::Zero(ball.vertex_count() - 1, 3)); }) == SMAP_ERROR_SIZE_MISMATCH);
    Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(ball.vertex_count(), 3);
    bad(5, 1) = std::nan("");
    CHECK(status_of([&] { domain.solve(bad); }) == SMAP_ERROR_NON_FINITE_COORDINATE);

    std::string message;
    MfsOptions inside = options_with(0.2);
    inside.sources = {Vec3(3, 0, 0), Vec3(0, 3, 0), Vec3(0.1, 0.2, 0.1), Vec3(0, 0, 3)};
    CHECK(status_of([&] { MfsDomain d(ball, inside); }, &message) == SMAP_ERROR_BAD_GEOMETRY);
    CHECK(message.find("source point 2") != std::string::npos);
    MfsOptions small_sphere = options_with(0.2);
    small_sphere.placement = SourcePlacement::BoundingSphere;
    small_sphere.sphere_radius_ratio = 0.2;  // radius 0.69 < 1: inside the ball
    CHECK(status_of([&] { MfsDomain d(ball, small_sphere); }) == SMAP_ERROR_BAD_GEOMETRY);

    MfsOptions duplicated = options_with(0.2);
    duplicated.sources = fibonacci_sphere(40, Vec3::Zero(), 2.0);
    duplicated.sources.push_back(duplicated.sources[7]);  // one source twice: rank 40 of 41
    CHECK(status_of([&] { MfsDomain d(ball, duplicated); }, &message) == SMAP_ERROR_RANK_DEFICIENT);
    CHECK(message.find("rank 40 of 41") != std::string::npos);
    duplicated.allow_rank_deficient = true;
    const MfsDomain tolerated(ball, duplicated);
    CHECK(tolerated.info().factorization.rank == 40);

    MfsOptions few_points = options_with(0.2, 0.8, 0.5);
    CHECK(status_of([&] { MfsDomain d(ball, few_points); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { MfsDomain d(ball, options_with(-0.1)); }) == SMAP_ERROR_INVALID_ARGUMENT);
    auto cancel = [](void*, double fraction) { return fraction > 0.5 ? 1 : 0; };
    CHECK(status_of([&] { MfsDomain d(ball, options_with(0.2), Progress(cancel, nullptr)); }) == SMAP_ERROR_CANCELLED);
}

}  // TEST_SUITE
