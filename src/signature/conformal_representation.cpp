#include "signature/conformal_representation.h"

#include "core/error.h"
#include "core/fourier.h"
#include "location/sphere_locator.h"
#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/intrinsic_triangulation.h"
#include "mesh/topology_summary.h"
#include "location/triangle_tree.h"
#include "mesh/primitives.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/map_surfaces.h"
#include "surfacemap/torus_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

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

// Mean curvature at the vertices of a refinement of `input` whose first vertices are the input's
// and whose faces lie in input faces (parent_face): the input's values, interpolated
// barycentrically in the parent face at each added vertex.
std::vector<double> refined_mean_curvature(const Mesh& input, const CommonSubdivision& refinement) {
    std::vector<double> h = mean_curvature(input);
    const Mesh& fine = refinement.mesh;
    h.resize(size_t(fine.vertex_count()), std::numeric_limits<double>::quiet_NaN());
    for (int f = 0; f < fine.face_count(); ++f)
        for (const int v : fine.faces[size_t(f)]) {
            if (!std::isnan(h[size_t(v)])) continue;
            const Face& parent = input.faces[size_t(refinement.parent_face[size_t(f)])];
            const Vec3 w = barycentric_in_plane(fine.positions[size_t(v)], input.positions[size_t(parent[0])],
                                                input.positions[size_t(parent[1])], input.positions[size_t(parent[2])]);
            h[size_t(v)] = w[0] * h[size_t(parent[0])] + w[1] * h[size_t(parent[1])] + w[2] * h[size_t(parent[2])];
        }
    return h;
}

// The genus-1 representation (see the header) of `mesh`, already scaled to area 4 pi.
void represent_on_flat_torus(std::shared_ptr<const Mesh> mesh, const RepresentationOptions& options,
                             const Progress& progress, ConformalRepresentation& r) {
    const surfacemap::FlatTorus torus(mesh, options.uniformize, progress.sub(0.0, 0.85));
    const Mesh& surface = *torus.mesh();
    r.sphere_method = "uniformization";
    r.sphere_converged = torus.flipped_triangles() == 0;
    r.modulus = torus.modulus();

    const std::vector<double> surface_areas = vertex_areas(surface);
    std::vector<double> domain_areas(size_t(surface.vertex_count()), 0.0);
    double domain_total = 0.0, surface_total = 0.0;
    for (int f = 0; f < surface.face_count(); ++f) {
        const auto& q = torus.face_coordinates(f);
        const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
        const double area = 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
        for (const int v : surface.faces[size_t(f)]) domain_areas[size_t(v)] += area / 3.0;
        domain_total += area;
    }
    for (const double a : surface_areas) surface_total += a;
    r.vertex_lambda.resize(size_t(surface.vertex_count()));
    for (size_t v = 0; v < r.vertex_lambda.size(); ++v) {
        const double image = domain_areas[v] / domain_total;
        r.vertex_lambda[v] = image > 0.0 ? surface_areas[v] / surface_total / image : 0.0;
    }
    r.vertex_mean_curvature =
        torus.refinement() ? refined_mean_curvature(*mesh, *torus.refinement()) : mean_curvature(surface);
    r.vertex_torus = torus.vertex_coordinates();
    progress.report(0.9);

    std::vector<double> factor = r.vertex_lambda;
    if (options.log_conformal_factor)
        for (double& f : factor) f = std::log(std::max(f, kSmallestFactor));
    TorusGrid& g = r.torus;
    g.size = 2 * options.latitudes;
    const size_t n = size_t(g.size) * size_t(g.size);
    g.lambda.resize(n);
    g.mean_curvature.resize(n);
    for (int i = 0; i < g.size; ++i)
        for (int j = 0; j < g.size; ++j) {
            const Location at = torus.locate(Eigen::Vector2d(double(j) / g.size, double(i) / g.size));
            if (!at.inside) ++r.outside_samples;
            const Face& f = surface.faces[size_t(at.point.face)];
            double l = 0.0, m = 0.0;
            for (int k = 0; k < 3; ++k) {
                l += at.point.bary[k] * factor[size_t(f[size_t(k)])];
                m += at.point.bary[k] * r.vertex_mean_curvature[size_t(f[size_t(k)])];
            }
            const size_t c = size_t(i) * size_t(g.size) + size_t(j);
            g.lambda[c] = l;
            g.mean_curvature[c] = m;
        }
    g.lambda_spectrum = fourier_coefficients_2d({g.lambda.begin(), g.lambda.end()}, g.size);
    g.mean_curvature_spectrum = fourier_coefficients_2d({g.mean_curvature.begin(), g.mean_curvature.end()}, g.size);
    progress.report(1.0);
}

// The genus >= 2 representation (see the header) of `shape`, already scaled to area 4 pi.
void represent_on_canonical_surface(std::shared_ptr<const Mesh> shape, const RepresentationOptions& options,
                                    const Progress& progress, ConformalRepresentation& r) {
    Mesh canonical = make_genus_surface(r.genus, options.canonical_resolution);
    canonical.name = "canonical genus-" + std::to_string(r.genus) + " surface";
    // Scaled about the origin, its centre of symmetry.
    const double scale = std::sqrt(4.0 * M_PI / total_area(canonical));
    for (Vec3& p : canonical.positions) p *= scale;
    const auto domain = std::make_shared<const Mesh>(std::move(canonical));
    const surfacemap::BuiltMap built = surfacemap::map_surfaces(domain, shape, {}, progress.sub(0.0, 0.9));
    const surfacemap::SurfaceMap& map = built.map;
    const Mesh& C = *domain;
    const Mesh& target = map.target();
    const int n = C.vertex_count();
    r.sphere_method = built.summary;
    r.sphere_converged = surfacemap::map_quality(map).bijective;
    CanonicalSurfaceValues& values = r.canonical;
    values.resolution = options.canonical_resolution;
    values.vertex_count = n;
    values.faces = C.faces;
    values.weights = vertex_areas(C);
    const auto homotopy = built.construction.find("homotopy_class");
    if (homotopy != built.construction.end() && homotopy->contains("pairing") && (*homotopy)["pairing"].is_string())
        values.pairing = (*homotopy)["pairing"].get<std::string>();

    // lambda: the shape's area around each vertex's image over C's, both of total 4 pi.
    std::vector<Vec3> image(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) image[size_t(v)] = position_of(target, map.forward()[size_t(v)]);
    std::vector<double> image_areas(size_t(n), 0.0);
    double image_total = 0.0;
    for (const Face& f : C.faces) {
        const Vec3& a = image[size_t(f[0])];
        const double area = 0.5 * (image[size_t(f[1])] - a).cross(image[size_t(f[2])] - a).norm();
        for (const int v : f) image_areas[size_t(v)] += area / 3.0;
        image_total += area;
    }
    // H: the cotangent mean curvature is not pointwise convergent on irregular meshes, but its
    // integrals are, so each vertex of C takes the mean of H over the shape's area that the map
    // gives it: every shape vertex's H times its area goes to the corners of its preimage's face
    // of C by barycentric weight. Where C is finer than the shape and a vertex gets (almost)
    // nothing, H is interpolated at its image instead.
    const std::vector<double> target_h = mean_curvature(target), target_areas = vertex_areas(target);
    std::vector<double> h_sum(size_t(n), 0.0), area_sum(size_t(n), 0.0);
    for (size_t w = 0; w < map.inverse().size(); ++w) {
        const SurfacePoint& at = map.inverse()[w];
        const Face& f = C.faces[size_t(at.face)];
        for (int k = 0; k < 3; ++k) {
            h_sum[size_t(f[size_t(k)])] += at.bary[k] * target_areas[w] * target_h[w];
            area_sum[size_t(f[size_t(k)])] += at.bary[k] * target_areas[w];
        }
    }
    values.lambda.resize(size_t(n));
    values.mean_curvature.resize(size_t(n));
    for (int v = 0; v < n; ++v) {
        const double density = image_areas[size_t(v)] * 4.0 * M_PI / image_total / values.weights[size_t(v)];
        values.lambda[size_t(v)] =
            options.log_conformal_factor ? std::log(std::max(density, kSmallestFactor)) : density;
        // Both surfaces have area 4 pi, so the shape area a vertex of C should receive is its own times the density.
        if (area_sum[size_t(v)] >= 0.5 * values.weights[size_t(v)] * density) {
            values.mean_curvature[size_t(v)] = h_sum[size_t(v)] / area_sum[size_t(v)];
        } else {
            const SurfacePoint& at = map.forward()[size_t(v)];
            const Face& f = target.faces[size_t(at.face)];
            values.mean_curvature[size_t(v)] = at.bary[0] * target_h[size_t(f[0])] +
                                               at.bary[1] * target_h[size_t(f[1])] +
                                               at.bary[2] * target_h[size_t(f[2])];
        }
    }
    // Per vertex of the shape: its values (lambda as the density at its point of C) and its point of C.
    const int shape_vertices = shape->vertex_count();
    r.vertex_canonical.assign(map.inverse().begin(), map.inverse().begin() + shape_vertices);
    r.vertex_mean_curvature.assign(target_h.begin(), target_h.begin() + shape_vertices);
    r.vertex_lambda.resize(size_t(shape_vertices));
    for (int w = 0; w < shape_vertices; ++w) {
        const SurfacePoint& at = r.vertex_canonical[size_t(w)];
        const Face& f = C.faces[size_t(at.face)];
        double l = 0.0;
        for (int k = 0; k < 3; ++k) l += at.bary[k] * values.lambda[size_t(f[size_t(k)])];
        r.vertex_lambda[size_t(w)] = options.log_conformal_factor ? std::exp(l) : l;
    }
    progress.report(0.95);

    // C's symmetries: each vertex turned, and the point of C closest to where it lands.
    const location::TriangleTree tree(C.positions, C.faces);
    const std::array<Eigen::Matrix3d, 4> turns = {Eigen::Matrix3d::Identity(),
                                                  Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(),
                                                  Eigen::Vector3d(-1, 1, -1).asDiagonal().toDenseMatrix(),
                                                  Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix()};
    for (const Eigen::Matrix3d& turn : turns) {
        std::vector<SurfacePoint> where(static_cast<size_t>(n));
        for (int v = 0; v < n; ++v) {
            const location::ClosestPoint c = tree.closest(turn * C.positions[size_t(v)]);
            const Face& f = C.faces[size_t(c.face)];
            where[size_t(v)] = {c.face, barycentric_in_plane(c.point, C.positions[size_t(f[0])],
                                                             C.positions[size_t(f[1])], C.positions[size_t(f[2])])};
        }
        values.symmetries.push_back(std::move(where));
    }
    progress.report(1.0);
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

int comparable_shape_genus(const Mesh& mesh, const char* what) {
    const TopologySummary t = summarize_topology(mesh, Connectivity(mesh));
    if (t.component_count != 1 || t.boundary_loop_count != 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             std::string(what) +
                 ": shape comparison needs one closed component (compared on the canonical domain of its "
                 "genus), but the mesh has genus " +
                 std::to_string(t.genus) + ", " + std::to_string(t.boundary_loop_count) + " boundary loop(s) and " +
                 std::to_string(t.component_count) + " component(s)");
    return t.genus;
}

void TorusGrid::sample(const Eigen::Vector2d& c, double& lambda_value, double& h_value) const {
    const double fj = c.x() * size, fi = c.y() * size;
    const double j_floor = std::floor(fj), i_floor = std::floor(fi);
    const double tj = fj - j_floor, ti = fi - i_floor;
    const auto wrap = [n = size](double k) { return int(((long long)(k) % n + n) % n); };
    const int j0 = wrap(j_floor), j1 = (j0 + 1) % size, i0 = wrap(i_floor), i1 = (i0 + 1) % size;
    const auto blend = [&](const std::vector<double>& v) {
        const auto at = [&](int i, int j) { return v[size_t(i) * size_t(size) + size_t(j)]; };
        return (1.0 - ti) * ((1.0 - tj) * at(i0, j0) + tj * at(i0, j1)) +
               ti * ((1.0 - tj) * at(i1, j0) + tj * at(i1, j1));
    };
    lambda_value = blend(lambda);
    h_value = blend(mean_curvature);
}

ConformalRepresentation conformal_representation(const Mesh& input, const RepresentationOptions& options,
                                                 const Progress& progress) {
    if (options.latitudes < 8 || options.latitudes % 4 != 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "representation latitudes must be a multiple of 4 and >= 8, got " + std::to_string(options.latitudes));
    ConformalRepresentation r;
    r.genus = comparable_shape_genus(input, input.name.empty() ? "shape" : input.name.c_str());
    r.domain = r.genus == 0   ? "sphere"
               : r.genus == 1 ? "flat torus"
                              : "canonical genus-" + std::to_string(r.genus) + " surface";
    if (r.genus >= 2 && options.canonical_resolution < 16)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "representation canonical_resolution must be >= 16, got " + std::to_string(options.canonical_resolution));
    r.name = input.name;
    r.log_conformal_factor = options.log_conformal_factor;
    r.vertices = input.vertex_count();
    r.faces = input.face_count();
    r.input_area = total_area(input);
    if (!(r.input_area > 0.0)) fail(SMAP_ERROR_BAD_GEOMETRY, "shape comparison: the mesh has zero area");

    Mesh mesh = input;
    mesh.vertex_attributes = {};
    mesh.corner_attributes = {};
    normalize_unit_area(mesh);
    for (Vec3& p : mesh.positions) p *= std::sqrt(4.0 * M_PI);
    if (r.genus == 1) {
        represent_on_flat_torus(std::make_shared<const Mesh>(std::move(mesh)), options, progress, r);
        return r;
    }
    if (r.genus >= 2) {
        represent_on_canonical_surface(std::make_shared<const Mesh>(std::move(mesh)), options, progress, r);
        return r;
    }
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
