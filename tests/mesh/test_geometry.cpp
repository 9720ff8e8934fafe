// Differential geometry of triangle meshes: areas, angles, the cotangent Laplacian, curvature.
#include <doctest.h>

#include "core/error.h"
#include "hand_meshes.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace smap;
using namespace smap::test;

namespace {

Eigen::VectorXd coordinate(const Mesh& m, int axis) {
    Eigen::VectorXd x(m.vertex_count());
    for (int v = 0; v < m.vertex_count(); ++v) x[v] = m.positions[size_t(v)][axis];
    return x;
}

double max_row_sum(const SparseMatrix& L) {
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(L.cols());
    return (L * ones).cwiseAbs().maxCoeff();
}

// A planar mesh with obtuse triangles (negative cotangent weights on some edges): the grid
// sheared so that face (0, 0), (1, 0), (1, 1) has an angle of about 158 degrees at (1, 0).
Mesh obtuse_strip() {
    Mesh m = grid(6, 2);
    for (Vec3& p : m.positions) p.x() += 2.5 * p.y();
    return m;
}

Vec3 area_centroid(const Mesh& m) {
    Vec3 sum = Vec3::Zero();
    double area = 0.0;
    for (int f = 0; f < m.face_count(); ++f) {
        const Face& t = m.faces[size_t(f)];
        const double a = face_area(m, f);
        sum += a * (m.positions[size_t(t[0])] + m.positions[size_t(t[1])] + m.positions[size_t(t[2])]) / 3;
        area += a;
    }
    return sum / area;
}

}  // namespace

TEST_CASE("face_areas_and_corner_angles_of_known_triangles") {
    const Mesh o = octahedron();
    // Equilateral faces of side sqrt(2): area sqrt(3) / 2, angles pi / 3.
    for (double a : face_areas(o)) CHECK(a == doctest::Approx(std::sqrt(3.0) / 2).epsilon(1e-14));
    CHECK(total_area(o) == doctest::Approx(4 * std::sqrt(3.0)).epsilon(1e-14));
    CHECK(std::abs(mean_edge_length(o) - std::sqrt(2.0)) < 1e-15);
    // A unit square in two triangles: sides 1, 1 and the diagonal twice over.
    Mesh square;
    square.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
    square.faces = {{0, 1, 2}, {0, 2, 3}};
    CHECK(std::abs(mean_edge_length(square) - (2.0 + std::sqrt(2.0)) / 3.0) < 1e-15);
    CHECK(mean_edge_length(Mesh{}) == 0.0);
    for (const auto& angles : corner_angles(o))
        for (double a : angles) CHECK(a == doctest::Approx(kPi / 3).epsilon(1e-14));

    const Mesh g = grid(5, 4, 0.2, 5);
    CHECK(total_area(g) == doctest::Approx(20.0).epsilon(1e-13));  // interior jitter keeps the area
    const auto angles = corner_angles(g);
    const auto cot = corner_cotangents(g);
    for (size_t f = 0; f < angles.size(); ++f) {
        CHECK(angles[f][0] + angles[f][1] + angles[f][2] == doctest::Approx(kPi).epsilon(1e-14));
        for (int k = 0; k < 3; ++k)
            CHECK(cot[f][size_t(k)] == doctest::Approx(1.0 / std::tan(angles[f][size_t(k)])).epsilon(1e-12));
    }
    // A right angle has cotangent exactly 0 from the dot-product formula.
    const auto straight = corner_cotangents(grid(1, 1));
    CHECK(straight[0][1] == 0.0);  // corner (1, 0) of face (0, 1, 3)
}

TEST_CASE("face_and_vertex_normals_are_unit_and_point_outward") {
    const Mesh s = subdivided_sphere(2, 1.5);
    const auto fn = face_normals(s);
    for (int f = 0; f < s.face_count(); ++f) {
        CHECK(fn[size_t(f)].norm() == doctest::Approx(1.0).epsilon(1e-14));
        const Face& t = s.faces[size_t(f)];
        const Vec3 centroid = (s.positions[size_t(t[0])] + s.positions[size_t(t[1])] + s.positions[size_t(t[2])]) / 3;
        CHECK(fn[size_t(f)].dot(centroid) > 0.0);
    }
    // By symmetry the octahedron's vertex normals are its vertex directions.
    const Mesh o = octahedron();
    const auto vn = vertex_normals(o);
    for (int v = 0; v < o.vertex_count(); ++v) CHECK((vn[size_t(v)] - o.positions[size_t(v)]).norm() < 1e-15);
    // Degenerate faces get a zero normal rather than NaN.
    Mesh flat;
    flat.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
    flat.faces = {{0, 1, 2}};
    CHECK(face_normals(flat)[0].norm() == 0.0);
    CHECK(corner_cotangents(flat)[0][0] == 0.0);
}

TEST_CASE("cotan_laplacian_rows_sum_to_zero_and_it_is_symmetric") {
    for (const Mesh& m : {grid(8, 7, 0.2, 3), subdivided_sphere(3), grid_torus(7, 5), obtuse_strip(), fan(9)}) {
        const SparseMatrix L = cotan_laplacian(m);
        REQUIRE(L.rows() == m.vertex_count());
        CHECK(max_row_sum(L) < 1e-12);
        const SparseMatrix asymmetry = L - SparseMatrix(L.transpose());
        CHECK(asymmetry.norm() == 0.0);
    }
}

TEST_CASE("cotan_laplacian_is_positive_semidefinite_with_the_constants_as_kernel") {
    // The sheared strip has negative edge weights (positive off-diagonal entries), and is still
    // semidefinite: each triangle contributes a semidefinite 3 x 3 block.
    const Eigen::MatrixXd sheared = Eigen::MatrixXd(cotan_laplacian(obtuse_strip()));
    CHECK((sheared - Eigen::MatrixXd(sheared.diagonal().asDiagonal())).maxCoeff() > 0.1);
    for (const Mesh& m : {grid(6, 5, 0.2, 9), subdivided_sphere(2), obtuse_strip(), grid_torus(6, 5)}) {
        const Eigen::MatrixXd L = Eigen::MatrixXd(cotan_laplacian(m));
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(L);
        REQUIRE(eigen.info() == Eigen::Success);
        const Eigen::VectorXd lambda = eigen.eigenvalues();  // ascending
        const double scale = lambda.cwiseAbs().maxCoeff();
        CHECK(lambda[0] >= -1e-12 * scale);
        CHECK(std::abs(lambda[0]) < 1e-12 * scale);
        // A connected mesh has a one-dimensional kernel: the second eigenvalue is clearly positive.
        CHECK(lambda[1] > 1e-3 * scale);
        // Random quadratic forms: x^T L x = sum over edges of w (x_i - x_j)^2 >= 0.
        Jitter random(17);
        for (int trial = 0; trial < 20; ++trial) {
            Eigen::VectorXd x(L.rows());
            for (int i = 0; i < x.size(); ++i) x[i] = random();
            CHECK(x.dot(L * x) >= -1e-12 * scale * x.squaredNorm());
        }
    }
}

TEST_CASE("cotan_laplacian_reproduces_linear_functions_on_an_irregular_planar_grid") {
    const int nx = 9, ny = 8;
    const Mesh g = grid(nx, ny, 0.22, 21);
    const SparseMatrix L = cotan_laplacian(g);
    const Eigen::VectorXd f = 3.0 * coordinate(g, 0) - 2.0 * coordinate(g, 1) + Eigen::VectorXd::Constant(g.vertex_count(), 1.0);
    const Eigen::VectorXd Lf = L * f;
    const Connectivity c(g);
    double interior_max = 0.0, boundary_max = 0.0;
    for (int v = 0; v < g.vertex_count(); ++v)
        (c.is_boundary_vertex(v) ? boundary_max : interior_max) =
            std::max(c.is_boundary_vertex(v) ? boundary_max : interior_max, std::abs(Lf[v]));
    CHECK(interior_max < 1e-10);
    // At the boundary the discrete Laplacian carries the normal derivative: not zero.
    CHECK(boundary_max > 0.1);
    // The Dirichlet energy of a linear function is |grad f|^2 times the area.
    CHECK(f.dot(Lf) == doctest::Approx((9.0 + 4.0) * nx * ny).epsilon(1e-12));
}

TEST_CASE("lumped_mass_distributes_the_area_to_the_vertices") {
    const Mesh s = subdivided_sphere(2);
    const SparseMatrix M = lumped_mass(s);
    CHECK(M.nonZeros() == s.vertex_count());
    const auto areas = vertex_areas(s);
    double sum = 0.0;
    for (int v = 0; v < s.vertex_count(); ++v) {
        CHECK(M.coeff(v, v) == areas[size_t(v)]);
        sum += areas[size_t(v)];
    }
    CHECK(sum == doctest::Approx(total_area(s)).epsilon(1e-14));
    // Mixed Voronoi areas also partition the area, obtuse triangles included.
    for (const Mesh& m : {s, obtuse_strip(), grid(5, 5, 0.2, 1)}) {
        double voronoi = 0.0;
        for (double a : voronoi_areas(m)) {
            CHECK(a > 0.0);
            voronoi += a;
        }
        CHECK(voronoi == doctest::Approx(total_area(m)).epsilon(1e-13));
    }
}

TEST_CASE("gauss_bonnet_angle_defects_sum_to_two_pi_chi") {
    struct Case {
        Mesh mesh;
        int chi;
    };
    const Case cases[] = {{octahedron(), 2},          {tetrahedron(), 2},       {subdivided_sphere(3), 2},
                          {grid(7, 6, 0.2, 4), 1},    {fan(11), 1},             {grid_torus(8, 6), 0},
                          {grid_cylinder(9, 3), 0},   {obtuse_strip(), 1}};
    for (const Case& k : cases) {
        const Connectivity c(k.mesh);
        const auto defects = angle_defects(k.mesh, c);
        double sum = 0.0;
        for (double d : defects) sum += d;
        CHECK(std::abs(sum - 2 * kPi * k.chi) < 1e-9);
        CHECK(summarize_topology(k.mesh, c).euler_characteristic == k.chi);
    }
    // The octahedron's defect at each vertex is 2 pi - 4 pi / 3.
    const Mesh o = octahedron();
    for (double d : angle_defects(o, Connectivity(o))) CHECK(d == doctest::Approx(2 * kPi / 3).epsilon(1e-14));
    // A flat interior vertex has no defect; a straight boundary vertex has none either.
    const Mesh g = grid(3, 3, 0.2, 8);
    const auto flat = angle_defects(g, Connectivity(g));
    CHECK(std::abs(flat[5]) < 1e-14);  // interior
    CHECK(std::abs(flat[1]) < 1e-14);  // middle of the bottom side
    CHECK(flat[0] == doctest::Approx(kPi / 2).epsilon(1e-14));  // a corner turns by pi / 2
}

TEST_CASE("gauss_bonnet_holds_on_generated_primitives") {
    struct Case {
        Mesh mesh;
        int chi;
    };
    const Case cases[] = {{make_icosphere(1.0, 2), 2},         {make_annulus(0.5, 1.0, 24), 0},
                          {make_cylinder(1.0, 2.0, 12), 0},    {make_torus(2.0, 0.6, 24), 0},
                          {make_genus_surface(2, 12), -2},     {make_genus_surface(3, 12), -4}};
    for (const Case& k : cases) {
        const Connectivity c(k.mesh);
        double sum = 0.0;
        for (double d : angle_defects(k.mesh, c)) sum += d;
        CHECK(std::abs(sum - 2 * kPi * k.chi) < 1e-9);
    }
}

TEST_CASE("angle_defects_reject_a_connectivity_of_another_mesh") {
    const Mesh o = octahedron();
    const Connectivity other(tetrahedron());
    CHECK_THROWS_WITH_AS(angle_defects(o, other), doctest::Contains("not built from this mesh"), Error);
}

TEST_CASE("mean_curvature_is_zero_on_planes_and_one_over_r_on_spheres") {
    const Mesh g = grid(6, 6, 0.2, 13);
    const Connectivity c(g);
    const auto Hp = mean_curvature(g);
    for (int v = 0; v < g.vertex_count(); ++v)
        if (!c.is_boundary_vertex(v)) CHECK(std::abs(Hp[size_t(v)]) < 1e-10);

    // Sphere of radius 2: H = 1 / 2 with outward normals. With mixed Voronoi areas the estimate
    // converges at second order, also at the valence-4 vertices of the subdivided octahedron:
    // the worst relative error falls by about 4 per level (measured 6e-4, then 1.5e-4).
    const double R = 2.0;
    double error[2];
    for (int i = 0; i < 2; ++i) {
        const Mesh s = subdivided_sphere(3 + i, R);
        const auto H = mean_curvature(s);
        double worst = 0.0;
        for (double h : H) worst = std::max(worst, std::abs(h - 1.0 / R) * R);
        error[i] = worst;
    }
    CHECK(error[0] < 2e-3);
    CHECK(error[1] < 0.35 * error[0]);
    // Flipping every face flips the sign.
    Mesh inside = subdivided_sphere(3, R);
    for (Face& t : inside.faces) std::swap(t[1], t[2]);
    for (double h : mean_curvature(inside)) CHECK(h < 0.0);
}

TEST_CASE("bounding_box_and_normalization") {
    Mesh m = grid_torus(8, 8, 3.0, 1.0);
    for (Vec3& p : m.positions) p += Vec3(10, -4, 2);
    const BoundingBox box = bounding_box(m);
    CHECK(box.min.z() == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(box.max.z() == doctest::Approx(3.0).epsilon(1e-12));
    CHECK(box.diagonal() == doctest::Approx((box.max - box.min).norm()).epsilon(1e-15));

    Mesh unit_box = m;
    const double box_scale = normalize_unit_box(unit_box);
    const BoundingBox b = bounding_box(unit_box);
    CHECK((b.max - b.min).maxCoeff() == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(b.center().norm() < 1e-14);
    CHECK(box_scale == doctest::Approx(1.0 / (box.max - box.min).maxCoeff()).epsilon(1e-14));

    Mesh unit_area = m;
    const double area_before = total_area(m);
    const double area_scale = normalize_unit_area(unit_area);
    CHECK(total_area(unit_area) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(area_scale == doctest::Approx(1.0 / std::sqrt(area_before)).epsilon(1e-14));
    CHECK((area_centroid(unit_area) - area_centroid(m)).norm() < 1e-12);

    Mesh point;
    point.positions = {Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1)};
    point.faces = {{0, 1, 2}};
    CHECK_THROWS_AS(normalize_unit_area(point), Error);
    CHECK_THROWS_AS(normalize_unit_box(point), Error);
}

TEST_CASE("assemble_laplacian_sums_repeated_pairs_cancels_self_pairs_and_stores_every_diagonal") {
    // Pairs (0, 1) w = 1 and (1, 0) w = 2 (one pair, 3 in all), (2, 2) w = 5 (cancels), (1, 3)
    // w = 0.5; vertex 4 has no pair. By hand: L = [[3, -3, 0, 0, 0], [-3, 3.5, 0, -0.5, 0],
    // [0, 0, 0, 0, 0], [0, -0.5, 0, 0.5, 0], [0, 0, 0, 0, 0]].
    const SparseMatrix L = assemble_laplacian(5, [](auto&& emit) {
        emit(0, 1, 1.0);
        emit(2, 2, 5.0);
        emit(1, 3, 0.5);
        emit(1, 0, 2.0);
    });
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(5, 5);
    expected(0, 0) = 3.0;
    expected(0, 1) = expected(1, 0) = -3.0;
    expected(1, 1) = 3.5;
    expected(1, 3) = expected(3, 1) = -0.5;
    expected(3, 3) = 0.5;
    CHECK(L.isCompressed());
    CHECK((Eigen::MatrixXd(L) - expected).norm() == 0.0);
    CHECK(L.nonZeros() == 5 + 4);  // every diagonal, and the two off-diagonal pairs
    for (int c = 0; c < 5; ++c) {
        int previous = -1;
        for (SparseMatrix::InnerIterator it(L, c); it; ++it) {
            CHECK(it.row() > previous);  // rows sorted, no repeat
            previous = int(it.row());
        }
    }
    // The mesh Laplacian agrees with the triplet assembly of its corner cotangents.
    const Mesh m = grid(4, 3, 0.2, 7);
    const auto cot = corner_cotangents(m);
    std::vector<Eigen::Triplet<double>> t;
    for (int f = 0; f < m.face_count(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int i = m.faces[size_t(f)][size_t((k + 1) % 3)], j = m.faces[size_t(f)][size_t((k + 2) % 3)];
            const double w = 0.5 * cot[size_t(f)][size_t(k)];
            t.emplace_back(i, j, -w);
            t.emplace_back(j, i, -w);
            t.emplace_back(i, i, w);
            t.emplace_back(j, j, w);
        }
    SparseMatrix reference(m.vertex_count(), m.vertex_count());
    reference.setFromTriplets(t.begin(), t.end());
    CHECK((Eigen::MatrixXd(cotan_laplacian(m)) - Eigen::MatrixXd(reference)).cwiseAbs().maxCoeff() < 1e-14);
}
