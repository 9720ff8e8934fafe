#include "volume/reproduction.h"

#include "core/error.h"
#include "volume/measures.h"

#include <algorithm>
#include <cmath>

namespace smap::volume {

namespace {

// Coordinates of p relative to the box centre, in units of the model size.
Vec3 normalized(const Solid& solid, const Vec3& p) { return (p - solid.box().center()) / solid.size(); }

template <class Map>
Eigen::MatrixXd mapped(const PointMatrix& points, Map map) {
    Eigen::MatrixXd out(points.rows(), 3);
    for (Eigen::Index i = 0; i < points.rows(); ++i) out.row(i) = map(Vec3(points.row(i).transpose())).transpose();
    return out;
}

// The boundary map is given exactly at the collocation points (a per-vertex map would add the
// error of its linear interpolation, 1e-2 of the polynomial's displacement on a mesh of 500
// vertices, which no harmonic extension can remove).
template <class Map>
ReproductionError reproduction_error(const MfsDomain& domain, const PointMatrix& interior, Map map, bool displacement) {
    const HarmonicField field = domain.solve_collocation_values(mapped(domain.collocation_points(), map));
    const Eigen::MatrixXd expected = mapped(interior, map);
    ReproductionError e;
    e.scale = domain.solid().size();
    if (displacement) e.scale = (expected - Eigen::MatrixXd(interior)).rowwise().norm().maxCoeff();
    auto max_error = [&](const PointMatrix& points, const Eigen::MatrixXd& exact) {
        return (field.map_points(points, domain.threads()) - exact).rowwise().norm().maxCoeff() / e.scale;
    };
    const Eigen::VectorXd inside = (field.map_points(interior, domain.threads()) - expected).rowwise().norm();
    e.interior_max = inside.maxCoeff() / e.scale;
    e.interior_rms = std::sqrt(inside.squaredNorm() / double(inside.size())) / e.scale;
    e.held_out_max = max_error(domain.held_out_points(), mapped(domain.held_out_points(), map));
    e.collocation_max = max_error(domain.collocation_points(), mapped(domain.collocation_points(), map));
    return e;
}

}  // namespace

Vec3 check_affine_map(const Solid& solid, const Vec3& p) {
    Eigen::Matrix3d a;
    a << 1.1, 0.2, -0.1, 0.05, 0.9, 0.15, -0.1, 0.1, 1.2;
    return a * p + solid.size() * Vec3(0.3, -0.2, 0.1);
}

Vec3 check_polynomial_map(const Solid& solid, const Vec3& p) {
    const Vec3 u = normalized(solid, p);
    const double x = u.x(), y = u.y(), z = u.z();
    // Each component is harmonic: x^2 - y^2, x^3 - 3 x y^2, and y z + x^2 - z^2.
    const Vec3 harmonic(x * x - y * y, x * x * x - 3.0 * x * y * y, y * z + x * x - z * z);
    return p + 0.2 * solid.size() * harmonic;
}

ReproductionCheck reproduction_check(const MfsDomain& domain, int grid_resolution) {
    const Solid& solid = domain.solid();
    const SolidGrid grid = solid_grid(solid, grid_resolution, domain.threads());
    if (grid.points.rows() == 0)
        fail(SMAP_ERROR_BAD_GEOMETRY, "no cell centre of the " + std::to_string(grid_resolution) +
                                          "-cell grid lies inside the solid; use a finer grid");
    ReproductionCheck check;
    check.interior_points = int(grid.points.rows());
    check.affine = reproduction_error(domain, grid.points, [&](const Vec3& p) { return check_affine_map(solid, p); }, false);
    check.harmonic_polynomial =
        reproduction_error(domain, grid.points, [&](const Vec3& p) { return check_polynomial_map(solid, p); }, true);
    return check;
}

}  // namespace smap::volume
