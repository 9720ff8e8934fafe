#include "signature/conformal_representation.h"

#include "core/error.h"
#include "location/sphere_locator.h"
#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/intrinsic_triangulation.h"
#include "mesh/topology_summary.h"

#include <algorithm>
#include <cmath>

namespace smap::signature {

namespace {

constexpr double kSmallestFactor = 1e-300;  // a collapsed image one-ring: log stays finite

SphereGrid make_grid(int rows) {
    SphereGrid g;
    g.rows = rows;
    g.columns = 2 * rows;
    const size_t n = size_t(g.rows) * size_t(g.columns);
    g.centres.resize(n);
    g.weights.resize(n);
    double total = 0.0;
    for (int i = 0; i < g.rows; ++i) {
        const double polar = M_PI * (i + 0.5) / g.rows;
        // Exact cell area: the zone between its latitudes split into `columns` equal parts.
        const double zone = 2.0 * M_PI * (std::cos(M_PI * i / g.rows) - std::cos(M_PI * (i + 1) / g.rows));
        for (int j = 0; j < g.columns; ++j) {
            const double longitude = 2.0 * M_PI * (j + 0.5) / g.columns;
            const size_t c = size_t(i) * size_t(g.columns) + size_t(j);
            g.centres[c] =
                Vec3(std::sin(polar) * std::cos(longitude), std::sin(polar) * std::sin(longitude), std::cos(polar));
            g.weights[c] = zone / g.columns;
            total += g.weights[c];
        }
    }
    for (double& w : g.weights) w *= 4.0 * M_PI / total;
    return g;
}

void fill_grid(SphereGrid& g, const location::SphereLocator& locator, const std::vector<Face>& faces,
               const std::vector<double>& lambda, const std::vector<double>& h, int& outside) {
    g.lambda.resize(g.centres.size());
    g.mean_curvature.resize(g.centres.size());
    for (size_t c = 0; c < g.centres.size(); ++c) {
        const Location at = locator.locate(g.centres[c]);
        if (!at.inside) ++outside;
        const Face& f = faces[size_t(at.point.face)];
        double l = 0.0, m = 0.0;
        for (int k = 0; k < 3; ++k) {
            l += at.point.bary[k] * lambda[size_t(f[size_t(k)])];
            m += at.point.bary[k] * h[size_t(f[size_t(k)])];
        }
        g.lambda[c] = l;
        g.mean_curvature[c] = m;
    }
}

}  // namespace

void SphereGrid::sample(const Vec3& d, double& lambda_value, double& h_value) const {
    const double polar = std::acos(std::clamp(d.z(), -1.0, 1.0));
    double longitude = std::atan2(d.y(), d.x());
    if (longitude < 0.0) longitude += 2.0 * M_PI;
    const double fi = std::clamp(polar / M_PI * rows - 0.5, 0.0, double(rows - 1));
    const double fj = longitude / (2.0 * M_PI) * columns - 0.5;
    const int i0 = std::min(int(fi), rows - 2);
    const double ti = fi - i0;
    const double fj_floor = std::floor(fj);
    const double tj = fj - fj_floor;
    const int j0 = (int(fj_floor) % columns + columns) % columns, j1 = (j0 + 1) % columns;
    const auto at = [&](const std::vector<double>& v, int i, int j) {
        return v[size_t(i) * size_t(columns) + size_t(j)];
    };
    const auto blend = [&](const std::vector<double>& v) {
        return (1.0 - ti) * ((1.0 - tj) * at(v, i0, j0) + tj * at(v, i0, j1)) +
               ti * ((1.0 - tj) * at(v, i0 + 1, j0) + tj * at(v, i0 + 1, j1));
    };
    lambda_value = blend(lambda);
    h_value = blend(mean_curvature);
}

void require_genus0_shape(const Mesh& mesh, const char* what) {
    const TopologySummary t = summarize_topology(mesh, Connectivity(mesh));
    if (t.component_count != 1 || t.genus != 0 || t.boundary_loop_count != 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             std::string(what) +
                 ": shape comparison needs one closed genus-0 component (its canonical domain is "
                 "the sphere; higher genus is not supported yet), but the mesh has genus " +
                 std::to_string(t.genus) + ", " + std::to_string(t.boundary_loop_count) + " boundary loop(s) and " +
                 std::to_string(t.component_count) + " component(s)");
}

ConformalRepresentation conformal_representation(const Mesh& input, const RepresentationOptions& options,
                                                 const Progress& progress) {
    if (options.latitudes < 8 || options.latitudes % 4 != 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "representation latitudes must be a multiple of 4 and >= 8, got " + std::to_string(options.latitudes));
    require_genus0_shape(input, input.name.empty() ? "shape" : input.name.c_str());
    ConformalRepresentation r;
    r.name = input.name;
    r.vertices = input.vertex_count();
    r.faces = input.face_count();
    r.input_area = total_area(input);
    if (!(r.input_area > 0.0)) fail(SMAP_ERROR_BAD_GEOMETRY, "shape comparison: the mesh has zero area");

    Mesh mesh = input;
    mesh.vertex_attributes = {};
    mesh.corner_attributes = {};
    normalize_unit_area(mesh);
    for (Vec3& p : mesh.positions) p *= std::sqrt(4.0 * M_PI);
    const Connectivity connectivity(mesh);
    const conformal::SphereMapResult sphere =
        conformal::sphere_map(mesh, connectivity, options.sphere, progress.sub(0.0, 0.8));
    r.sphere_method = sphere.method;
    r.sphere_converged = sphere.converged;
    // Where the map is bijective only on a refinement, the refinement is the surface it maps.
    const Mesh& surface = sphere.refinement ? sphere.refinement->mesh : mesh;

    const std::vector<double> surface_areas = vertex_areas(surface);
    std::vector<double> sphere_areas(size_t(surface.vertex_count()), 0.0);
    double sphere_total = 0.0;
    for (const Face& f : surface.faces) {
        const Vec3& a = sphere.positions[size_t(f[0])];
        const double area = 0.5 * (sphere.positions[size_t(f[1])] - a).cross(sphere.positions[size_t(f[2])] - a).norm();
        for (int k = 0; k < 3; ++k) sphere_areas[size_t(f[size_t(k)])] += area / 3.0;
        sphere_total += area;
    }
    r.vertex_lambda.resize(size_t(surface.vertex_count()));
    for (size_t v = 0; v < r.vertex_lambda.size(); ++v) {
        const double image = sphere_areas[v] * 4.0 * M_PI / sphere_total;
        r.vertex_lambda[v] = image > 0.0 ? surface_areas[v] / image : 0.0;
    }
    r.vertex_mean_curvature = mean_curvature(surface);
    r.vertex_sphere = sphere.positions;
    progress.report(0.85);

    std::vector<double> factor = r.vertex_lambda;
    if (options.log_conformal_factor)
        for (double& f : factor) f = std::log(std::max(f, kSmallestFactor));
    const location::SphereLocator locator(sphere.positions, surface.faces);
    r.fine = make_grid(options.latitudes);
    r.medium = make_grid(options.latitudes / 2);
    r.coarse = make_grid(options.latitudes / 4);
    fill_grid(r.fine, locator, surface.faces, factor, r.vertex_mean_curvature, r.outside_samples);
    int outside_coarser = 0;  // the same directions' neighbourhoods: counted once, on the fine grid
    fill_grid(r.medium, locator, surface.faces, factor, r.vertex_mean_curvature, outside_coarser);
    fill_grid(r.coarse, locator, surface.faces, factor, r.vertex_mean_curvature, outside_coarser);
    r.frame = surfacemap::sphere_frame(surface, sphere.positions);
    r.axes = surfacemap::principal_axes(surface);
    progress.report(1.0);
    return r;
}

}  // namespace smap::signature
