// smap C ABI: curve signatures, curve matching and the conformal shape distance, a thin layer
// over src/signature.
#include "capi/mesh_object.h"
#include "signature/signature.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

struct smap_signature;  // opaque in the header; never defined: handles are registry ids

namespace smap::capi {
namespace {

// The struct before `metric` was added (the first 0.4 header with signatures).
constexpr size_t kSignatureDistanceOptionsSize_0_4_0 = offsetof(smap_signature_distance_options, metric);

struct SignatureObject {
    signature::CurveSignature signature;
    int closed_surface = -1;  // -1: made from samples
};

const SignatureObject& signature_object(const smap_signature* handle, const char* argument) {
    return resolve<SignatureObject>(handle, Kind::Signature, argument);
}

signature::SignatureOptions signature_options(const smap_signature_options* options) {
    const smap_signature_options o =
        options_or_default(options, smap_signature_options_default, "smap_signature_options");
    signature::SignatureOptions s;
    s.samples = o.samples;
    s.marker = o.marker;
    s.direction_vertex = o.direction_vertex;
    s.boundary_marker = o.boundary_marker;
    return s;
}

// This library's whole smap_signature_distance_options.
smap_status full_signature_distance_options_default(smap_signature_distance_options* options) {
    return guarded([&] {
        start_options(options);
        const signature::SignatureDistanceOptions d;
        options->starts = d.starts;
        options->max_iterations = d.max_iterations;
        options->tolerance = d.tolerance;
        options->fit_rotation = d.fit_rotation ? 1 : 0;
        options->symmetric = d.symmetric ? 1 : 0;
        options->metric = SMAP_SIGNATURE_METRIC_L2;
    });
}

signature::SignatureDistanceOptions distance_options(const smap_signature_distance_options* options) {
    const smap_signature_distance_options o =
        options_or_default(options, full_signature_distance_options_default, "smap_signature_distance_options",
                           {kSignatureDistanceOptionsSize_0_4_0});
    if (!std::isfinite(o.tolerance)) fail(SMAP_ERROR_INVALID_ARGUMENT, "options.tolerance is not finite");
    signature::SignatureDistanceOptions d;
    d.starts = o.starts;
    d.max_iterations = o.max_iterations;
    d.tolerance = o.tolerance;
    d.fit_rotation = o.fit_rotation != 0;
    d.symmetric = o.symmetric != 0;
    if (o.metric == SMAP_SIGNATURE_METRIC_L2)
        d.metric = signature::SignatureMetric::MoebiusL2;
    else if (o.metric == SMAP_SIGNATURE_METRIC_WEIL_PETERSSON)
        d.metric = signature::SignatureMetric::WeilPetersson;
    else
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.metric " + std::to_string(o.metric) +
                                              " is not an smap_signature_metric (0: L2, 1: Weil-Petersson)");
    return d;
}

smap_signature_fit to_c(const signature::SignatureDistance& d) {
    smap_signature_fit f{};
    f.distance = d.distance;
    f.centre[0] = d.a.real();
    f.centre[1] = d.a.imag();
    f.rotation = d.rotation;
    f.domain_shift = d.domain_shift;
    f.iterations = d.iterations;
    f.converged = d.converged ? 1 : 0;
    return f;
}

std::vector<std::vector<double>> samples_of(const smap_signature* const* handles, size_t count, const char* name) {
    if (count > 0) require_pointer(handles, name);
    std::vector<std::vector<double>> out;
    for (size_t i = 0; i < count; ++i) {
        const std::string argument = std::string(name) + "[" + std::to_string(i) + "]";
        out.push_back(signature_object(handles[i], argument.c_str()).signature.samples);
    }
    return out;
}

void copy_out(const std::vector<double>& values, double* out, size_t capacity) {
    require_pointer(out, "out");
    require_capacity(capacity, values.size(), "out");
    std::copy(values.begin(), values.end(), out);
}

}  // namespace
}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;

namespace {

signature::RepresentationOptions representation_options(const smap_shape_distance_options& o) {
    signature::RepresentationOptions r;
    r.latitudes = o.latitudes;
    r.log_conformal_factor = o.log_conformal_factor != 0;
    r.sphere.method = sphere_method_of_code(o.sphere_method, "options.sphere_method");
    return r;
}

smap_shape_distance_report distance_report(const signature::ConformalRepresentation& a,
                                           const signature::ConformalRepresentation& b,
                                           const smap_shape_distance_options& o) {
    signature::ShapeDistanceOptions d;
    d.beta = o.beta;
    d.spread_rotations = o.spread_rotations;
    d.refined = o.refined;
    const signature::ShapeDistance s = signature::shape_distance(a, b, d);
    smap_shape_distance_report report{};
    report.distance = s.distance;
    report.energy = s.energy;
    report.lambda_energy = s.lambda_energy;
    report.curvature_energy = s.curvature_energy;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) report.rotation[3 * i + j] = s.rotation(i, j);
    report.converged = a.sphere_converged && b.sphere_converged ? 1 : 0;
    return report;
}

const signature::ConformalRepresentation& representation_object(const smap_representation* handle,
                                                                const char* argument) {
    return resolve<signature::ConformalRepresentation>(handle, Kind::Representation, argument);
}

}  // namespace

extern "C" {

SMAP_API smap_status smap_signature_options_default(smap_signature_options* options) {
    return guarded([&] {
        start_options(options);
        const signature::SignatureOptions d;
        options->samples = d.samples;
        options->marker = d.marker;
        options->direction_vertex = d.direction_vertex;
        options->boundary_marker = d.boundary_marker;
    });
}

SMAP_API smap_status smap_signature_options_default_sized(smap_signature_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, smap_signature_options_default, "smap_signature_options");
}

// The plain call writes the struct as first released (0.4.0), as the other plain calls do theirs.
SMAP_API smap_status smap_signature_distance_options_default(smap_signature_distance_options* options) {
    return default_options_sized(options, kSignatureDistanceOptionsSize_0_4_0, full_signature_distance_options_default,
                                 "smap_signature_distance_options", {kSignatureDistanceOptionsSize_0_4_0});
}

SMAP_API smap_status smap_signature_distance_options_default_sized(smap_signature_distance_options* options,
                                                                   size_t struct_size) {
    return default_options_sized(options, struct_size, full_signature_distance_options_default,
                                 "smap_signature_distance_options", {kSignatureDistanceOptionsSize_0_4_0});
}

SMAP_API smap_status smap_shape_distance_options_default(smap_shape_distance_options* options) {
    return guarded([&] {
        start_options(options);
        const signature::ShapeDistanceOptions d;
        const signature::RepresentationOptions r;
        options->beta = d.beta;
        options->latitudes = r.latitudes;
        options->spread_rotations = d.spread_rotations;
        options->refined = d.refined;
        options->sphere_method = SMAP_SPHERE_AUTO;
        options->log_conformal_factor = r.log_conformal_factor ? 1 : 0;
    });
}

SMAP_API smap_status smap_shape_distance_options_default_sized(smap_shape_distance_options* options,
                                                               size_t struct_size) {
    return default_options_sized(options, struct_size, smap_shape_distance_options_default,
                                 "smap_shape_distance_options");
}

SMAP_API smap_status smap_signature_compute(const smap_mesh* mesh, const int32_t* curve, size_t curve_count,
                                            const smap_signature_options* options, smap_progress_fn progress,
                                            void* user, smap_signature** out_signature) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_signature, "out_signature");
        if (curve_count > 0) require_pointer(curve, "curve");
        const std::vector<int> vertices(curve, curve + curve_count);
        auto object = std::make_unique<SignatureObject>();
        object->signature =
            signature::curve_signature(m.mesh, vertices, signature_options(options), Progress(progress, user));
        object->closed_surface = object->signature.closed_surface ? 1 : 0;
        *out_signature = make_handle<smap_signature>(Kind::Signature, std::move(object));
    });
}

SMAP_API smap_status smap_signature_create_polyline(const smap_mesh* mesh, const int32_t* point_a,
                                                    const int32_t* point_b, const double* point_t, size_t point_count,
                                                    const smap_signature_options* options, smap_progress_fn progress,
                                                    void* user, smap_signature** out_signature) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_signature, "out_signature");
        if (point_count > 0) require_pointer(point_a, "point_a");
        std::vector<PathPoint> points(point_count);
        for (size_t i = 0; i < point_count; ++i) {
            points[i].a = point_a[i];
            points[i].b = point_b ? point_b[i] : -1;
            if (points[i].b != -1) {
                if (!point_t)
                    fail(SMAP_ERROR_INVALID_ARGUMENT, "point_t is NULL but point " + std::to_string(i) +
                                                          " is on an edge (point_b[" + std::to_string(i) +
                                                          "] = " + std::to_string(points[i].b) + ")");
                points[i].t = point_t[i];
            }
        }
        auto object = std::make_unique<SignatureObject>();
        object->signature =
            signature::polyline_signature(m.mesh, points, signature_options(options), Progress(progress, user));
        object->closed_surface = object->signature.closed_surface ? 1 : 0;
        *out_signature = make_handle<smap_signature>(Kind::Signature, std::move(object));
    });
}

SMAP_API smap_status smap_signature_curve_point_count(const smap_signature* handle, size_t* out_count) {
    return guarded([&] {
        const SignatureObject& o = signature_object(handle, "signature");
        require_pointer(out_count, "out_count");
        *out_count = o.signature.plus_angles.size();
    });
}

SMAP_API smap_status smap_signature_curve_angles(const smap_signature* handle, double* plus_out, double* minus_out,
                                                 size_t capacity) {
    return guarded([&] {
        const signature::CurveSignature& s = signature_object(handle, "signature").signature;
        if (plus_out || minus_out)
            require_capacity(capacity, s.plus_angles.size(), plus_out ? "plus_out" : "minus_out");
        if (plus_out) std::copy(s.plus_angles.begin(), s.plus_angles.end(), plus_out);
        if (minus_out) std::copy(s.minus_angles.begin(), s.minus_angles.end(), minus_out);
    });
}

SMAP_API smap_status smap_signature_from_samples(const double* samples, size_t count, smap_signature** out_signature) {
    return guarded([&] {
        require_pointer(out_signature, "out_signature");
        require_pointer(samples, "samples");
        std::vector<double> values(samples, samples + count);
        signature::check_signature_samples(values, "samples");
        auto object = std::make_unique<SignatureObject>();
        object->signature.density = signature::signature_density(values);
        object->signature.samples = std::move(values);
        *out_signature = make_handle<smap_signature>(Kind::Signature, std::move(object));
    });
}

SMAP_API void smap_signature_destroy(smap_signature* signature) { destroy_handle(signature, Kind::Signature); }

SMAP_API smap_status smap_signature_get_info(const smap_signature* handle, smap_signature_info* out) {
    return guarded([&] {
        const SignatureObject& o = signature_object(handle, "signature");
        require_pointer(out, "out");
        const signature::CurveSignature& s = o.signature;
        smap_signature_info info{};
        info.sample_count = s.samples.size();
        info.closed_surface = o.closed_surface;
        info.plus_side_left = s.plus_side == "left" ? 1 : 0;
        info.marker = s.marker;
        info.minus_marker = s.minus_marker;
        info.boundary_marker = s.boundary_marker;
        info.modulus = s.modulus;
        info.plus_vertices = size_t(s.plus_vertices);
        info.minus_vertices = size_t(s.minus_vertices);
        *out = info;
    });
}

SMAP_API smap_status smap_signature_samples(const smap_signature* handle, double* out, size_t capacity) {
    return guarded([&] { copy_out(signature_object(handle, "signature").signature.samples, out, capacity); });
}

SMAP_API smap_status smap_signature_density(const smap_signature* handle, double* out, size_t capacity) {
    return guarded([&] { copy_out(signature_object(handle, "signature").signature.density, out, capacity); });
}

SMAP_API smap_status smap_signature_distance(const smap_signature* first, const smap_signature* second,
                                             const smap_signature_distance_options* options, smap_signature_fit* out) {
    return guarded([&] {
        const SignatureObject& a = signature_object(first, "first");
        const SignatureObject& b = signature_object(second, "second");
        require_pointer(out, "out");
        *out = to_c(signature::signature_distance(a.signature.samples, b.signature.samples, distance_options(options)));
    });
}

SMAP_API smap_status smap_plane_section(const smap_mesh* mesh, int32_t axis, int32_t* dst, size_t capacity,
                                        size_t* out_count) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_count, "out_count");
        const std::vector<int> cycle = signature::plane_section_cycle(m.mesh, axis);
        *out_count = cycle.size();
        if (!dst) return;
        require_capacity(capacity, cycle.size(), "dst");
        std::copy(cycle.begin(), cycle.end(), dst);
    });
}

SMAP_API smap_status smap_signature_distance_samples(const double* first, const double* second, size_t count,
                                                     const smap_signature_distance_options* options,
                                                     smap_signature_fit* out) {
    return guarded([&] {
        require_pointer(first, "first");
        require_pointer(second, "second");
        require_pointer(out, "out");
        const std::vector<double> a(first, first + count), b(second, second + count);
        *out = to_c(signature::signature_distance(a, b, distance_options(options)));
    });
}

SMAP_API smap_status smap_match_curves(const smap_signature* const* a, size_t a_count, const smap_signature* const* b,
                                       size_t b_count, const smap_signature_distance_options* options, double* cost_out,
                                       size_t cost_capacity, int32_t* assignment_out, size_t assignment_capacity,
                                       double* out_total_cost) {
    return guarded([&] {
        const auto first = samples_of(a, a_count, "a");
        const auto second = samples_of(b, b_count, "b");
        require_pointer(cost_out, "cost_out");
        require_capacity(cost_capacity, a_count * b_count, "cost_out");
        require_pointer(assignment_out, "assignment_out");
        require_capacity(assignment_capacity, a_count, "assignment_out");
        const signature::CurveMatching m = signature::match_curves(first, second, distance_options(options));
        std::copy(m.cost.begin(), m.cost.end(), cost_out);
        for (size_t i = 0; i < a_count; ++i) assignment_out[i] = m.assignment.column_of_row[i];
        if (out_total_cost) *out_total_cost = m.assignment.total_cost;
    });
}

SMAP_API smap_status smap_assignment_solve(const double* cost, size_t rows, size_t columns, int32_t* assignment_out,
                                           size_t capacity, double* out_total_cost) {
    return guarded([&] {
        if (rows > size_t(INT32_MAX) || columns > size_t(INT32_MAX) || (rows > 0 && columns > SIZE_MAX / rows))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "assignment: the matrix is too large");
        if (rows * columns > 0) require_pointer(cost, "cost");
        require_pointer(assignment_out, "assignment_out");
        require_capacity(capacity, rows, "assignment_out");
        const std::vector<double> c(cost, cost + rows * columns);
        const signature::Assignment r = signature::solve_assignment(c, int(rows), int(columns));
        for (size_t i = 0; i < rows; ++i) assignment_out[i] = r.column_of_row[i];
        if (out_total_cost) *out_total_cost = r.total_cost;
    });
}

SMAP_API smap_status smap_shape_distance(const smap_mesh* first, const smap_mesh* second,
                                         const smap_shape_distance_options* options, smap_progress_fn progress,
                                         void* user, smap_shape_distance_report* out) {
    return guarded([&] {
        const MeshObject& a = mesh_object(first, "first");
        const MeshObject& b = mesh_object(second, "second");
        require_pointer(out, "out");
        const smap_shape_distance_options o =
            options_or_default(options, smap_shape_distance_options_default, "smap_shape_distance_options");
        const signature::RepresentationOptions r = representation_options(o);
        const Progress p(progress, user);
        const signature::ConformalRepresentation ra = signature::conformal_representation(a.mesh, r, p.sub(0.0, 0.45));
        const signature::ConformalRepresentation rb = signature::conformal_representation(b.mesh, r, p.sub(0.45, 0.9));
        const smap_shape_distance_report report = distance_report(ra, rb, o);
        p.report(1.0);
        *out = report;
    });
}

SMAP_API smap_status smap_representation_create(const smap_mesh* mesh, const smap_shape_distance_options* options,
                                                smap_progress_fn progress, void* user,
                                                smap_representation** out_representation) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh, "mesh");
        require_pointer(out_representation, "out_representation");
        const smap_shape_distance_options o =
            options_or_default(options, smap_shape_distance_options_default, "smap_shape_distance_options");
        auto object = std::make_unique<signature::ConformalRepresentation>(
            signature::conformal_representation(m.mesh, representation_options(o), Progress(progress, user)));
        *out_representation = make_handle<smap_representation>(Kind::Representation, std::move(object));
    });
}

SMAP_API void smap_representation_destroy(smap_representation* representation) {
    destroy_handle(representation, Kind::Representation);
}

SMAP_API smap_status smap_representation_genus(const smap_representation* representation, int32_t* out_genus) {
    return guarded([&] {
        const signature::ConformalRepresentation& r = representation_object(representation, "representation");
        require_pointer(out_genus, "out_genus");
        *out_genus = r.genus;
    });
}

SMAP_API smap_status smap_representation_distance(const smap_representation* first, const smap_representation* second,
                                                  const smap_shape_distance_options* options,
                                                  smap_shape_distance_report* out) {
    return guarded([&] {
        const signature::ConformalRepresentation& a = representation_object(first, "first");
        const signature::ConformalRepresentation& b = representation_object(second, "second");
        require_pointer(out, "out");
        const smap_shape_distance_options o =
            options_or_default(options, smap_shape_distance_options_default, "smap_shape_distance_options");
        *out = distance_report(a, b, o);
    });
}

}  // extern "C"
