// smap C ABI: conformal maps (disk, sphere, annulus, fixed-boundary harmonic) and map
// distortion, a thin layer over src/conformal.
#include "capi/mesh_object.h"
#include "conformal/conformal.h"

#include <cmath>
#include <string>

namespace smap::capi {
namespace {

smap_distortion to_c(const conformal::DistortionSummary& s) {
    smap_distortion d;
    d.mean_dilatation = s.mean_dilatation;
    d.max_dilatation = s.max_dilatation;
    d.mean_angle_error = s.mean_angle_error;
    d.max_angle_error = s.max_angle_error;
    d.mean_area_distortion = s.mean_area_distortion;
    d.max_area_distortion = s.max_area_distortion;
    d.harmonic_energy = s.harmonic_energy;
    d.flipped_count = size_t(s.flipped_count);
    d.degenerate_count = size_t(s.degenerate_count);
    d.boundary_injective = s.boundary_injective ? 1 : 0;
    d.bijective = s.bijective ? 1 : 0;
    return d;
}

smap_conformal_report empty_report() {
    smap_conformal_report r{};
    r.converged = 1;
    r.marker = -1;
    return r;
}

void require_finite(double value, const char* name) {
    if (!std::isfinite(value)) fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(name) + " is not finite");
}

void require_output(const double* out, size_t capacity, size_t needed) {
    require_pointer(out, "output buffer");
    require_capacity(capacity, needed, "output buffer");
}

// A genus-0 map as the library returned it: points per vertex of the input, or of its
// refinement (conformal/certificate.h), and the report measured on that surface.
struct ConformalRun {
    std::vector<double> points;  // `dimension` per vertex
    int dimension = 2;
    std::shared_ptr<const CommonSubdivision> refinement;
    int added_vertices = 0;
    smap_conformal_report report = empty_report();
};

template <class Point>
ConformalRun conformal_run(const MeshObject& m, const std::vector<Point>& points,
                           const std::shared_ptr<const CommonSubdivision>& refinement, const conformal::Certificate& certificate,
                           smap_conformal_report report) {
    ConformalRun run;
    run.dimension = int(Point::RowsAtCompileTime);
    run.points.reserve(points.size() * size_t(run.dimension));
    for (const Point& p : points)
        for (int k = 0; k < run.dimension; ++k) run.points.push_back(p[k]);
    run.refinement = refinement;
    run.added_vertices = certificate.added_vertices;
    if (refinement) {
        const Mesh& surface = refinement->mesh;
        report.distortion = to_c(conformal::measure_distortion(surface, Connectivity(surface), points).summary);
    } else {
        report.distortion = to_c(conformal::measure_distortion(m.mesh, m.connectivity(), points).summary);
    }
    run.report = report;
    return run;
}

void report_convergence(const smap_conformal_report& r) {
    if (!r.converged)
        fail(SMAP_ERROR_NOT_CONVERGED, "did not reach the tolerance in " + std::to_string(r.iterations) +
                                           " iterations; best residual " + std::to_string(r.residual) +
                                           " (the best result was returned)");
}

// Writes the per-vertex points and the report; then reports non-convergence as its own status,
// the best result having been delivered.
void deliver(const ConformalRun& run, double* out, size_t capacity, smap_conformal_report* report) {
    // The per-vertex buffers hold the input's vertices only; a map bijective only on the common
    // subdivision has more points and is not delivered half.
    if (run.refinement)
        fail(SMAP_ERROR_NOT_BIJECTIVE, "the map is bijective only on a refinement of the mesh (" +
                                           std::to_string(run.added_vertices) +
                                           " vertices added by the common subdivision with its intrinsic Delaunay "
                                           "triangulation), which a per-vertex buffer cannot hold; the *_map_refined "
                                           "call returns that surface and the map on it");
    require_output(out, capacity, run.points.size());
    std::copy(run.points.begin(), run.points.end(), out);
    if (report) *report = run.report;
    report_convergence(run.report);
}

// The surface the map is certified on and its image, as two new handles.
void deliver_refined(const MeshObject& m, const ConformalRun& run, smap_mesh** surface_out, smap_mesh** image_out,
                     smap_conformal_report* report) {
    Mesh surface = run.refinement ? run.refinement->mesh : m.mesh;
    Mesh image;
    image.faces = surface.faces;
    image.positions.resize(surface.positions.size());
    for (size_t v = 0; v < image.positions.size(); ++v)
        image.positions[v] = Vec3(run.points[size_t(run.dimension) * v], run.points[size_t(run.dimension) * v + 1],
                                  run.dimension == 3 ? run.points[3 * v + 2] : 0.0);
    smap_mesh* image_handle = new_unchecked_mesh_handle(std::move(image));
    smap_mesh* surface_handle = nullptr;
    try {
        surface_handle = new_unchecked_mesh_handle(std::move(surface));
    } catch (...) {
        smap_mesh_destroy(image_handle);  // both handles or neither
        throw;
    }
    *image_out = image_handle;
    *surface_out = surface_handle;
    if (report) *report = run.report;
    report_convergence(run.report);
}

// The two forms of each genus-0 map: the arguments checked before run(mesh object) computes it,
// then the result delivered into a per-vertex buffer, or as the surface and image handles.
template <class Run>
smap_status buffer_call(const smap_mesh* mesh, int dimension, double* out, size_t capacity, smap_conformal_report* report,
                        Run&& run) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_output(out, capacity, size_t(dimension) * m.mesh.positions.size());
        deliver(run(m), out, capacity, report);
    });
}

template <class Run>
smap_status refined_call(const smap_mesh* mesh, smap_mesh** surface_out, smap_mesh** image_out,
                         smap_conformal_report* report, Run&& run) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(surface_out, "surface_out");
        require_pointer(image_out, "image_out");
        deliver_refined(m, run(m), surface_out, image_out, report);
    });
}

}  // namespace
}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;

namespace smap::capi {

namespace {

struct SphereMethodCode {
    conformal::SphereMethod method;
    int code;
};
constexpr SphereMethodCode kSphereMethodCodes[] = {{conformal::SphereMethod::Auto, SMAP_SPHERE_AUTO},
                                                   {conformal::SphereMethod::Fast, SMAP_SPHERE_FAST},
                                                   {conformal::SphereMethod::HeatFlow, SMAP_SPHERE_HEAT_FLOW},
                                                   {conformal::SphereMethod::Punctured, SMAP_SPHERE_PUNCTURED}};

}  // namespace

conformal::SphereMethod sphere_method_of_code(int code, const char* what) {
    std::string known;
    for (const SphereMethodCode& m : kSphereMethodCodes) {
        if (m.code == code) return m.method;
        known += std::string(known.empty() ? "" : ", ") + std::to_string(m.code) + " (" + conformal::sphere_method_name(m.method) + ")";
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(what) + " " + std::to_string(code) + " is not a sphere method: " + known);
}

int sphere_method_code(const std::string& method_name) {
    const conformal::SphereMethod method = conformal::sphere_method_named(method_name);
    for (const SphereMethodCode& m : kSphereMethodCodes)
        if (m.method == method) return m.code;
    return SMAP_SPHERE_AUTO;
}

namespace {

ConformalRun run_disk_map(const MeshObject& m, const smap_disk_map_options* options, const Progress& progress) {
    const smap_disk_map_options o = options_or_default(options, smap_disk_map_options_default, "smap_disk_map_options");
    conformal::DiskMapOptions d;
    if (o.method == SMAP_DISK_FAST)
        d.method = conformal::DiskMethod::Fast;
    else if (o.method == SMAP_DISK_DOUBLE_COVER)
        d.method = conformal::DiskMethod::DoubleCover;
    else
        fail(SMAP_ERROR_INVALID_ARGUMENT, "disk map method " + std::to_string(o.method) + " is not a disk method");
    for (int k = 0; k < 3; ++k) require_finite(o.tangent[k], "options.tangent");
    require_finite(o.tolerance, "options.tolerance");
    d.marker = o.marker;
    d.direction_vertex = o.direction_vertex;
    d.tangent = Vec3(o.tangent[0], o.tangent[1], o.tangent[2]);
    d.tolerance = o.tolerance;
    d.max_iterations = o.max_iterations;
    const conformal::DiskMapResult r = conformal::disk_map(m.mesh, m.connectivity(), d, progress);
    smap_conformal_report rep = empty_report();
    rep.method = r.method == "fast" ? SMAP_DISK_FAST : SMAP_DISK_DOUBLE_COVER;
    rep.iterations = r.iterations;
    rep.residual = r.residual;
    rep.converged = r.converged ? 1 : 0;
    rep.marker = r.marker;
    return conformal_run(m, r.uv, r.refinement, r.certificate, rep);
}

ConformalRun run_sphere_map(const MeshObject& m, const smap_sphere_map_options* options, const Progress& progress) {
    const smap_sphere_map_options o =
        options_or_default(options, smap_sphere_map_options_default, "smap_sphere_map_options");
    conformal::SphereMapOptions s;
    s.method = sphere_method_of_code(o.method, "options.method");
    require_finite(o.tolerance, "options.tolerance");
    require_finite(o.time_step, "options.time_step");
    s.tolerance = o.tolerance;
    s.max_iterations = o.max_iterations;
    s.time_step = o.time_step;
    s.puncture_face = o.puncture_face;
    if (o.markers[0] >= 0 || o.markers[1] >= 0 || o.markers[2] >= 0) {
        for (int k = 0; k < 3; ++k) {
            s.markers[size_t(k)] = o.markers[k];
            for (int j = 0; j < 3; ++j) require_finite(o.targets[3 * k + j], "options.targets");
            s.targets[size_t(k)] = Vec3(o.targets[3 * k], o.targets[3 * k + 1], o.targets[3 * k + 2]);
        }
    }
    const conformal::SphereMapResult r = conformal::sphere_map(m.mesh, m.connectivity(), s, progress);
    smap_conformal_report rep = empty_report();
    rep.method = sphere_method_code(r.method);  // the one that ran
    rep.iterations = r.iterations;
    rep.residual = r.residual;
    rep.converged = r.converged ? 1 : 0;
    return conformal_run(m, r.positions, r.refinement, r.certificate, rep);
}

ConformalRun run_annulus_map(const MeshObject& m, const smap_annulus_map_options* options, const Progress& progress) {
    conformal::AnnulusMapOptions a;
    if (checked_options(options, "smap_annulus_map_options")) {
        a.inner_vertex = options->inner_vertex;
        a.marker = options->marker;
    }
    const conformal::AnnulusMapResult r = conformal::annulus_map(m.mesh, m.connectivity(), a, progress);
    smap_conformal_report rep = empty_report();
    rep.method = SMAP_ANNULUS_CONJUGATE;
    rep.residual = r.conjugate_residual;
    rep.modulus = r.modulus;
    rep.marker = r.marker;
    return conformal_run(m, r.uv, r.refinement, r.certificate, rep);
}

}  // namespace

}  // namespace smap::capi

extern "C" {

SMAP_API smap_status smap_disk_map_options_default(smap_disk_map_options* options) {
    return guarded([&] {
        start_options(options);
        const conformal::DiskMapOptions d;
        options->method = SMAP_DISK_FAST;
        options->marker = -1;
        options->direction_vertex = -1;
        options->tolerance = d.tolerance;
        options->max_iterations = d.max_iterations;
    });
}

SMAP_API smap_status smap_disk_map_options_default_sized(smap_disk_map_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, smap_disk_map_options_default, "smap_disk_map_options");
}

SMAP_API smap_status smap_sphere_map_options_default(smap_sphere_map_options* options) {
    return guarded([&] {
        start_options(options);
        const conformal::SphereMapOptions d;
        options->method = SMAP_SPHERE_AUTO;
        options->tolerance = d.tolerance;
        options->max_iterations = d.max_iterations;
        options->time_step = 0.0;
        options->puncture_face = -1;
        for (int k = 0; k < 3; ++k) {
            options->markers[k] = -1;
            for (int j = 0; j < 3; ++j) options->targets[3 * k + j] = d.targets[size_t(k)][j];
        }
    });
}

SMAP_API smap_status smap_sphere_map_options_default_sized(smap_sphere_map_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, smap_sphere_map_options_default, "smap_sphere_map_options");
}

SMAP_API smap_status smap_annulus_map_options_default(smap_annulus_map_options* options) {
    return guarded([&] {
        start_options(options);
        options->inner_vertex = -1;
        options->marker = -1;
    });
}

SMAP_API smap_status smap_annulus_map_options_default_sized(smap_annulus_map_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, smap_annulus_map_options_default, "smap_annulus_map_options");
}

SMAP_API smap_status smap_harmonic_map_options_default(smap_harmonic_map_options* options) {
    return guarded([&] {
        start_options(options);
        options->weights = SMAP_HARMONIC_AUTOMATIC;
        options->start_vertex = -1;
    });
}

SMAP_API smap_status smap_harmonic_map_options_default_sized(smap_harmonic_map_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, smap_harmonic_map_options_default, "smap_harmonic_map_options");
}

SMAP_API smap_status smap_disk_map(const smap_mesh* mesh, const smap_disk_map_options* options, smap_progress_fn progress,
                                   void* user, double* uv_out, size_t capacity, smap_conformal_report* report) {
    return buffer_call(mesh, 2, uv_out, capacity, report, [&](const MeshObject& m) {
        return run_disk_map(m, options, Progress(progress, user));
    });
}

SMAP_API smap_status smap_disk_map_refined(const smap_mesh* mesh, const smap_disk_map_options* options,
                                           smap_progress_fn progress, void* user, smap_mesh** surface_out,
                                           smap_mesh** image_out, smap_conformal_report* report) {
    return refined_call(mesh, surface_out, image_out, report, [&](const MeshObject& m) {
        return run_disk_map(m, options, Progress(progress, user));
    });
}

SMAP_API smap_status smap_sphere_map(const smap_mesh* mesh, const smap_sphere_map_options* options,
                                     smap_progress_fn progress, void* user, double* xyz_out, size_t capacity,
                                     smap_conformal_report* report) {
    return buffer_call(mesh, 3, xyz_out, capacity, report, [&](const MeshObject& m) {
        return run_sphere_map(m, options, Progress(progress, user));
    });
}

SMAP_API smap_status smap_sphere_map_refined(const smap_mesh* mesh, const smap_sphere_map_options* options,
                                             smap_progress_fn progress, void* user, smap_mesh** surface_out,
                                             smap_mesh** image_out, smap_conformal_report* report) {
    return refined_call(mesh, surface_out, image_out, report, [&](const MeshObject& m) {
        return run_sphere_map(m, options, Progress(progress, user));
    });
}

SMAP_API smap_status smap_annulus_map(const smap_mesh* mesh, const smap_annulus_map_options* options,
                                      smap_progress_fn progress, void* user, double* uv_out, size_t capacity,
                                      smap_conformal_report* report) {
    return buffer_call(mesh, 2, uv_out, capacity, report, [&](const MeshObject& m) {
        return run_annulus_map(m, options, Progress(progress, user));
    });
}

SMAP_API smap_status smap_annulus_map_refined(const smap_mesh* mesh, const smap_annulus_map_options* options,
                                              smap_progress_fn progress, void* user, smap_mesh** surface_out,
                                              smap_mesh** image_out, smap_conformal_report* report) {
    return refined_call(mesh, surface_out, image_out, report, [&](const MeshObject& m) {
        return run_annulus_map(m, options, Progress(progress, user));
    });
}

SMAP_API smap_status smap_harmonic_map(const smap_mesh* mesh, const smap_harmonic_map_options* options,
                                       smap_progress_fn progress, void* user, double* uv_out, size_t capacity,
                                       smap_conformal_report* report) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_output(uv_out, capacity, 2 * m.mesh.positions.size());
        const smap_harmonic_map_options o =
            options_or_default(options, smap_harmonic_map_options_default, "smap_harmonic_map_options");
        conformal::HarmonicMapOptions h;
        if (o.weights == SMAP_HARMONIC_AUTOMATIC)
            h.weights = conformal::HarmonicWeights::Automatic;
        else if (o.weights == SMAP_HARMONIC_COTANGENT)
            h.weights = conformal::HarmonicWeights::Cotangent;
        else if (o.weights == SMAP_HARMONIC_MEAN_VALUE)
            h.weights = conformal::HarmonicWeights::MeanValue;
        else
            fail(SMAP_ERROR_INVALID_ARGUMENT, "harmonic map weights " + std::to_string(o.weights) + " are not a weight choice");
        if (o.corner_count > 0) {
            require_pointer(o.corners, "options.corners");
            require_pointer(o.corner_positions, "options.corner_positions");
            for (size_t k = 0; k < o.corner_count; ++k) {
                h.corners.push_back(o.corners[k]);
                require_finite(o.corner_positions[2 * k], "options.corner_positions");
                require_finite(o.corner_positions[2 * k + 1], "options.corner_positions");
                h.corner_positions.push_back(Vec2(o.corner_positions[2 * k], o.corner_positions[2 * k + 1]));
            }
        }
        h.start_vertex = o.start_vertex;
        const conformal::HarmonicMapResult r = conformal::harmonic_map(m.mesh, m.connectivity(), h, Progress(progress, user));
        smap_conformal_report rep = empty_report();
        rep.method = r.weights == "cotangent" ? SMAP_HARMONIC_COTANGENT : SMAP_HARMONIC_MEAN_VALUE;
        rep.cotangent_flips = r.cotangent_flips;
        deliver(conformal_run(m, r.uv, nullptr, conformal::Certificate{}, rep), uv_out, capacity, report);
    });
}

SMAP_API smap_status smap_mesh_image_distortion(const smap_mesh* mesh, const double* image, int32_t dimension,
                                                size_t count, smap_distortion* out) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(image, "image");
        require_pointer(out, "out");
        if (dimension != 2 && dimension != 3)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "dimension must be 2 or 3, got " + std::to_string(dimension));
        const size_t n = m.mesh.positions.size();
        if (count != size_t(dimension) * n)
            fail(SMAP_ERROR_SIZE_MISMATCH, "image has " + std::to_string(count) + " values, the mesh needs " +
                                               std::to_string(size_t(dimension) * n));
        for (size_t i = 0; i < count; ++i)
            if (!std::isfinite(image[i]))
                fail(SMAP_ERROR_NON_FINITE_COORDINATE, "image of vertex " + std::to_string(i / size_t(dimension)) + " is not finite");
        conformal::DistortionOptions o;
        o.keep_per_face = false;
        if (dimension == 2) {
            std::vector<Vec2> p(n);
            for (size_t i = 0; i < n; ++i) p[i] = Vec2(image[2 * i], image[2 * i + 1]);
            *out = to_c(conformal::measure_distortion(m.mesh, m.connectivity(), p, o).summary);
        } else {
            std::vector<Vec3> p(n);
            for (size_t i = 0; i < n; ++i) p[i] = Vec3(image[3 * i], image[3 * i + 1], image[3 * i + 2]);
            *out = to_c(conformal::measure_distortion(m.mesh, m.connectivity(), p, o).summary);
        }
    });
}

}  // extern "C"
