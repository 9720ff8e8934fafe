// smap C ABI: uniformization metric, fundamental domain layout and deck transformations, a thin
// layer over src/uniformization.
#include "capi/mesh_object.h"
#include "location/cover_location.h"
#include "uniformization/uniformization.h"

#include <cmath>
#include <string>

struct smap_layout;  // opaque in the header; never defined: handles are registry ids

namespace smap::capi {
namespace {

using namespace smap::uniformization;

struct LayoutObject {
    Uniformization result;
};

const LayoutObject& layout_object(const smap_layout* handle) {
    return resolve<LayoutObject>(handle, Kind::Layout, "layout");
}

UniformizeOptions options_from(const smap_uniformization_options* options) {
    const smap_uniformization_options o =
        options_or_default(options, smap_uniformization_options_default, "smap_uniformization_options");
    UniformizeOptions u;
    if (o.solver == SMAP_METRIC_NEWTON)
        u.metric.solver = MetricSolver::Newton;
    else if (o.solver == SMAP_METRIC_GRADIENT_FLOW)
        u.metric.solver = MetricSolver::GradientFlow;
    else
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.solver " + std::to_string(o.solver) + " is not a metric solver");
    if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.tolerance must be positive and finite");
    if (!(o.gradient_step > 0.0) || !std::isfinite(o.gradient_step))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.gradient_step must be positive and finite");
    if (o.max_iterations < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "options.max_iterations is negative");
    if (o.flips == SMAP_FLIPS_AUTO)
        u.metric.flips = FlipPolicy::Auto;
    else if (o.flips == SMAP_FLIPS_NEVER)
        u.metric.flips = FlipPolicy::Never;
    else if (o.flips == SMAP_FLIPS_ALWAYS)
        u.metric.flips = FlipPolicy::Always;
    else
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.flips " + std::to_string(o.flips) + " is not a flip policy");
    if (o.max_refinements < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "options.max_refinements is negative");
    u.max_refinements = o.max_refinements;
    u.metric.tolerance = o.tolerance;
    u.metric.max_iterations = o.max_iterations;
    u.metric.gradient_step = o.gradient_step;
    u.loops.base_vertex = o.base_vertex;
    u.accept_unconverged = o.accept_unconverged != 0;
    return u;
}

smap_uniformization_info metric_info(const UniformizationMetric& m, size_t vertices, size_t faces) {
    smap_uniformization_info info{};
    info.genus = m.genus;
    info.boundary_loops = m.boundary_loops;
    info.geometry = m.geometry == Geometry::Euclidean ? SMAP_GEOMETRY_FLAT : SMAP_GEOMETRY_HYPERBOLIC;
    info.iterations = m.iterations;
    info.converged = m.converged ? 1 : 0;
    info.residual = m.residual;
    info.degenerate_faces = m.degenerate_faces;
    info.flips = m.flips;
    info.inexact_edges = int32_t(m.inexact_edges.size());
    info.total_area = m.total_area;
    info.seconds = m.seconds;
    info.vertex_count = vertices;
    info.face_count = faces;
    return info;
}

void copy_optional(const std::vector<double>& values, double* out, size_t capacity, const char* what) {
    if (!out) return;
    require_capacity(capacity, values.size(), what);
    std::copy(values.begin(), values.end(), out);
}

}  // namespace
}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;
using namespace smap::uniformization;

extern "C" {

SMAP_API smap_status smap_uniformization_options_default(smap_uniformization_options* options) {
    return guarded([&] {
        start_options(options);
        const MetricOptions d;
        options->solver = SMAP_METRIC_NEWTON;
        options->tolerance = d.tolerance;
        options->max_iterations = d.max_iterations;
        options->gradient_step = d.gradient_step;
        options->base_vertex = -1;
        options->accept_unconverged = 0;
        options->flips = SMAP_FLIPS_AUTO;
        options->max_refinements = UniformizeOptions().max_refinements;
    });
}

SMAP_API smap_status smap_uniformization_options_default_sized(smap_uniformization_options* options,
                                                               size_t struct_size) {
    return default_options_sized(options, struct_size, smap_uniformization_options_default,
                                 "smap_uniformization_options");
}

SMAP_API smap_status smap_uniformization_metric(const smap_mesh* mesh, const smap_uniformization_options* options,
                                                smap_progress_fn progress, void* user, double* u_out,
                                                size_t u_capacity, double* lengths_out, size_t lengths_capacity,
                                                smap_uniformization_info* info) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(u_out, "u_out");
        require_capacity(u_capacity, m.mesh.positions.size(), "u_out");
        if (lengths_out) require_capacity(lengths_capacity, 3 * m.mesh.faces.size(), "lengths_out");
        const UniformizeOptions o = options_from(options);
        const UniformizationMetric metric = uniformization_metric(m.mesh, o.metric, Progress(progress, user));
        std::copy(metric.u.begin(), metric.u.end(), u_out);
        copy_optional(metric.halfedge_length, lengths_out, lengths_capacity, "lengths_out");
        if (info) *info = metric_info(metric, m.mesh.positions.size(), m.mesh.faces.size());
        if (!metric.converged)
            fail(SMAP_ERROR_NOT_CONVERGED, "uniformization metric: residual " + std::to_string(metric.residual) +
                                               " after " + std::to_string(metric.iterations) + " iterations, " +
                                               std::to_string(metric.degenerate_faces) + " degenerate faces, " +
                                               std::to_string(metric.inexact_edges.size()) +
                                               " edges with no straight realization (the best metric was returned)");
    });
}

SMAP_API smap_status smap_uniformize(const smap_mesh* mesh, const smap_uniformization_options* options,
                                     smap_progress_fn progress, void* user, smap_layout** out) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out, "out");
        auto object = std::make_unique<LayoutObject>();
        object->result = uniformize(m.mesh, options_from(options), Progress(progress, user));
        *out = make_handle<smap_layout>(Kind::Layout, std::move(object));
    });
}

SMAP_API void smap_layout_destroy(smap_layout* layout) { destroy_handle(layout, Kind::Layout); }

SMAP_API smap_status smap_layout_info(const smap_layout* layout, smap_uniformization_info* out) {
    return guarded([&] {
        const Uniformization& u = layout_object(layout).result;
        require_pointer(out, "out");
        smap_uniformization_info info = metric_info(u.metric, u.loops.mesh.positions.size(), u.loops.mesh.faces.size());
        info.seconds = u.seconds;
        info.refined_edges = u.refined_edges;
        info.side_count = size_t(u.domain.side_count());
        info.max_gluing_error = u.domain.max_gluing_error();
        info.relation_error = u.domain.relation_error;
        info.edge_length_error = u.domain.edge_length_error;
        *out = info;
    });
}

SMAP_API smap_status smap_layout_copy_surface(const smap_layout* layout, double* positions, size_t position_capacity,
                                              int32_t* faces, size_t face_capacity) {
    return guarded([&] {
        const Mesh& mesh = layout_object(layout).result.loops.mesh;
        if (positions) require_capacity(position_capacity, 3 * mesh.positions.size(), "positions");
        if (faces) require_capacity(face_capacity, 3 * mesh.faces.size(), "faces");
        if (positions)
            for (size_t v = 0; v < mesh.positions.size(); ++v)
                for (int k = 0; k < 3; ++k) positions[3 * v + size_t(k)] = mesh.positions[v][k];
        if (faces)
            for (size_t f = 0; f < mesh.faces.size(); ++f)
                for (int k = 0; k < 3; ++k) faces[3 * f + size_t(k)] = mesh.faces[f][size_t(k)];
    });
}

SMAP_API smap_status smap_layout_copy_metric(const smap_layout* layout, double* u, size_t u_capacity, double* lengths,
                                             size_t lengths_capacity) {
    return guarded([&] {
        const UniformizationMetric& metric = layout_object(layout).result.metric;
        if (u) require_capacity(u_capacity, metric.u.size(), "u");
        if (lengths) require_capacity(lengths_capacity, metric.halfedge_length.size(), "lengths");
        copy_optional(metric.u, u, u_capacity, "u");
        copy_optional(metric.halfedge_length, lengths, lengths_capacity, "lengths");
    });
}

SMAP_API smap_status smap_layout_copy_corner_positions(const smap_layout* layout, double* uv, size_t capacity) {
    return guarded([&] {
        const FundamentalDomain& d = layout_object(layout).result.domain;
        require_pointer(uv, "uv");
        require_capacity(capacity, 6 * d.cut.disk.faces.size(), "uv");
        const std::vector<Complex> corners = d.corner_positions();
        for (size_t c = 0; c < corners.size(); ++c) {
            uv[2 * c] = corners[c].real();
            uv[2 * c + 1] = corners[c].imag();
        }
    });
}

SMAP_API smap_status smap_layout_copy_sides(const smap_layout* layout, double* corner_positions, size_t corner_capacity,
                                            int32_t* partners, size_t partner_capacity, double* deck,
                                            size_t deck_capacity) {
    return guarded([&] {
        const FundamentalDomain& d = layout_object(layout).result.domain;
        const size_t sides = size_t(d.side_count());
        if (corner_positions) require_capacity(corner_capacity, 2 * sides, "corner_positions");
        if (partners) require_capacity(partner_capacity, sides, "partners");
        if (deck) require_capacity(deck_capacity, 8 * sides, "deck");
        for (size_t s = 0; s < sides; ++s) {
            if (corner_positions) {
                const Complex z = d.side_start(int(s));
                corner_positions[2 * s] = z.real();
                corner_positions[2 * s + 1] = z.imag();
            }
            if (partners) partners[s] = d.cut.side_partner[s];
            if (deck) {
                const Moebius& T = d.deck[s];
                const Complex c[4] = {T.a, T.b, T.c, T.d};
                for (int k = 0; k < 4; ++k) {
                    deck[8 * s + size_t(2 * k)] = c[k].real();
                    deck[8 * s + size_t(2 * k) + 1] = c[k].imag();
                }
            }
        }
    });
}

SMAP_API smap_status smap_layout_copy_edge_sides(const smap_layout* layout, int32_t* sides, size_t capacity) {
    return guarded([&] {
        const FundamentalDomain& d = layout_object(layout).result.domain;
        require_pointer(sides, "sides");
        require_capacity(capacity, d.side_of_halfedge.size(), "sides");
        std::copy(d.side_of_halfedge.begin(), d.side_of_halfedge.end(), sides);
    });
}

SMAP_API smap_status smap_layout_locate(const smap_layout* layout, int32_t face, const double* w, double* position) {
    return guarded([&] {
        const FundamentalDomain& d = layout_object(layout).result.domain;
        require_pointer(w, "w");
        require_pointer(position, "position");
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(w[k])) fail(SMAP_ERROR_INVALID_ARGUMENT, "barycentric coordinates are not finite");
        const Complex z = location::domain_point(d, face, {w[0], w[1], w[2]});
        position[0] = z.real();
        position[1] = z.imag();
    });
}

}  // extern "C"
