// smap C ABI: volumetric maps (the volume section of include/smap.h) over src/volume.
#include "capi/mesh_object.h"
#include "volume/applications.h"
#include "volume/export.h"
#include "volume/measures.h"
#include "volume/mfs_domain.h"
#include "volume/tet_mesh.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

struct smap_volmap;  // opaque in the header; never defined: handles are registry ids

namespace smap::capi {
namespace {

struct VolMapObject {
    std::unique_ptr<volume::MfsDomain> domain;
    volume::HarmonicField field;      // last solution
    Eigen::MatrixXd boundary_values;  // its boundary condition (vertex count x dimension)
    uint64_t solution = 0;            // counts solutions, so that a pending product knows its own
    mutable PendingBytes pending;     // a slice or point cloud between its size query and its copy
};

VolMapObject& volmap_object(const smap_volmap* handle, const char* argument = "map") {
    return resolve<VolMapObject>(handle, Kind::VolMap, argument);
}

const VolMapObject& solved(const smap_volmap* handle) {
    const VolMapObject& m = volmap_object(handle);
    if (m.field.dimension() == 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "map has no boundary condition yet: call smap_volmap_solve first");
    return m;
}

const VolMapObject& solved_map(const smap_volmap* handle) {
    const VolMapObject& m = solved(handle);
    if (m.field.dimension() != 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "the last boundary condition has " + std::to_string(m.field.dimension()) +
                                              " components; this call needs target positions (3)");
    return m;
}

volume::MfsOptions mfs_options_from(const smap_volmap_options* o) {
    volume::MfsOptions out;
    if (!checked_options(o, "smap_volmap_options")) return out;
    if (o->placement < SMAP_VOLMAP_OFFSET_SURFACE || o->placement > SMAP_VOLMAP_FEATURE_ADAPTIVE)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.placement: unknown value " + std::to_string(o->placement));
    if (o->method < SMAP_VOLMAP_QR || o->method > SMAP_VOLMAP_REGULARIZED_QR)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.method: unknown value " + std::to_string(o->method));
    if (o->threads < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "options.threads must be >= 0");
    out.placement = volume::SourcePlacement(o->placement);
    out.offset_ratio = o->offset_ratio;
    out.sphere_radius_ratio = o->sphere_radius_ratio;
    out.source_ratio = o->source_ratio;
    out.collocation_ratio = o->collocation_ratio;
    out.source_count = o->source_count;
    out.collocation_count = o->collocation_count;
    out.method = volume::LeastSquaresMethod(o->method);
    if (out.method == volume::LeastSquaresMethod::RegularizedQr) {
        if (o->rank_tolerance != 0.0) out.regularization = o->rank_tolerance;
    } else {
        out.rank_tolerance = o->rank_tolerance;
    }
    out.allow_rank_deficient = o->allow_rank_deficient != 0;
    out.threads = o->threads;
    out.seed = o->seed;
    return out;
}

volume::GridOptions grid_options_from(const smap_volmap_measure_options* o) {
    volume::GridOptions g;
    if (!checked_options(o, "smap_volmap_measure_options")) return g;
    if (!std::isfinite(o->lambda) || !std::isfinite(o->mu))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.lambda and options.mu must be finite");
    g.resolution = o->grid_resolution;
    g.material.lambda = o->lambda;
    g.material.mu = o->mu;
    return g;
}

volume::PointMatrix points_from(const double* points, size_t count) {
    volume::PointMatrix p(Eigen::Index(count), 3);
    for (size_t i = 0; i < count; ++i)
        for (int c = 0; c < 3; ++c) p(Eigen::Index(i), c) = points[3 * i + size_t(c)];
    return p;
}

smap_volmap* create(const smap_mesh* boundary, volume::MfsOptions options, smap_progress_fn progress, void* user) {
    const MeshObject& mesh = mesh_object(boundary, "boundary");
    auto object = std::make_unique<VolMapObject>();
    object->domain = std::make_unique<volume::MfsDomain>(mesh.mesh, options, Progress(progress, user));
    return make_handle<smap_volmap>(Kind::VolMap, std::move(object));
}

void set_solution(VolMapObject& m, Eigen::MatrixXd values) {
    volume::HarmonicField field = m.domain->solve(values);
    m.field = std::move(field);
    m.boundary_values = std::move(values);
    ++m.solution;
}

void copy_points(const volume::PointMatrix& p, double* dst, size_t capacity, const char* what) {
    require_pointer(dst, "dst");
    require_capacity(capacity, 3 * size_t(p.rows()), what);
    for (Eigen::Index i = 0; i < p.rows(); ++i)
        for (int c = 0; c < 3; ++c) dst[3 * size_t(i) + size_t(c)] = p(i, c);
}


// The key of a pending product: the call, the solution it was made from, and its
// arguments' bytes (options by value), so that any change makes it anew.
struct PendingKey {
    std::string text;
    PendingKey(const char* call, const VolMapObject& m) : text(std::string(call) + "#" + std::to_string(m.solution)) {}
    template <class T>
    PendingKey& operator<<(const T& value) {
        text.append(reinterpret_cast<const char*>(&value), sizeof(T));
        return *this;
    }
    // By field: the struct's padding bytes are not part of the options.
    PendingKey& operator<<(const smap_volmap_measure_options* options) {
        text += options ? "+" : "-";
        return options ? *this << options->grid_resolution << options->lambda << options->mu : *this;
    }
};

volume::SlicePlane slice_plane(int32_t axis, double coordinate, int32_t width) {
    if (axis < 0 || axis > 2) fail(SMAP_ERROR_INVALID_ARGUMENT, "axis must be 0, 1 or 2, got " + std::to_string(axis));
    return volume::SlicePlane{axis, coordinate, width};
}

}  // namespace
}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;

extern "C" {

SMAP_API smap_status smap_volmap_options_default(smap_volmap_options* options) {
    return guarded([&] {
        start_options(options);
        const volume::MfsOptions d;
        options->placement = int32_t(d.placement);
        options->offset_ratio = d.offset_ratio;
        options->sphere_radius_ratio = d.sphere_radius_ratio;
        options->source_ratio = d.source_ratio;
        options->collocation_ratio = d.collocation_ratio;
        options->source_count = d.source_count;
        options->collocation_count = d.collocation_count;
        options->method = int32_t(d.method);
        options->rank_tolerance = d.rank_tolerance;
        options->allow_rank_deficient = d.allow_rank_deficient ? 1 : 0;
        options->threads = d.threads;
        options->seed = d.seed;
    });
}

SMAP_API smap_status smap_volmap_options_default_sized(smap_volmap_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, smap_volmap_options_default, "smap_volmap_options");
}

SMAP_API smap_status smap_volmap_create(const smap_mesh* boundary, const smap_volmap_options* options,
                                        smap_progress_fn progress, void* user, smap_volmap** out_map) {
    return guarded([&] {
        require_pointer(out_map, "out_map");
        *out_map = create(boundary, mfs_options_from(options), progress, user);
    });
}

SMAP_API smap_status smap_volmap_create_with_sources(const smap_mesh* boundary, const double* sources,
                                                     size_t source_count, const smap_volmap_options* options,
                                                     smap_progress_fn progress, void* user, smap_volmap** out_map) {
    return guarded([&] {
        require_pointer(out_map, "out_map");
        require_pointer(sources, "sources");
        if (source_count == 0 || source_count > size_t(INT32_MAX))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "source_count must be in [1, 2^31)");
        volume::MfsOptions o = mfs_options_from(options);
        o.sources.resize(source_count);
        for (size_t i = 0; i < source_count; ++i) o.sources[i] = Vec3(sources[3 * i], sources[3 * i + 1], sources[3 * i + 2]);
        *out_map = create(boundary, std::move(o), progress, user);
    });
}

SMAP_API void smap_volmap_destroy(smap_volmap* map) { destroy_handle(map, Kind::VolMap); }

SMAP_API smap_status smap_volmap_get_info(const smap_volmap* map, smap_volmap_info* out_info) {
    return guarded([&] {
        const VolMapObject& m = volmap_object(map);
        require_pointer(out_info, "out_info");
        const volume::MfsInfo& i = m.domain->info();
        smap_volmap_info info;
        info.boundary_vertex_count = size_t(i.boundary_vertex_count);
        info.source_count = size_t(i.source_count);
        info.collocation_count = size_t(i.collocation_count);
        info.rank = size_t(i.factorization.rank);
        info.dimension = size_t(m.field.dimension());
        info.method = int32_t(i.factorization.method);
        info.condition_is_estimate = i.factorization.condition_is_estimate ? 1 : 0;
        info.condition_number = i.factorization.condition_number;
        info.rank_tolerance = i.factorization.rank_tolerance;
        info.model_size = i.model_size;
        info.offset_distance = i.offset_distance;
        info.sphere_radius = i.sphere_radius;
        info.min_source_distance = i.min_source_distance;
        info.placement_seconds = i.placement_seconds;
        info.factorization_seconds = i.factorization.seconds;
        *out_info = info;
    });
}

SMAP_API smap_status smap_volmap_get_fit(const smap_volmap* map, smap_volmap_fit* out_fit) {
    return guarded([&] {
        const VolMapObject& m = volmap_object(map);
        require_pointer(out_fit, "out_fit");
        const volume::MfsInfo& i = m.domain->info();
        smap_volmap_fit fit;
        fit.effective_rank = i.factorization.effective_rank;
        fit.regularization = i.factorization.regularization;
        fit.collocation_error = i.probe.collocation_max;
        fit.held_out_error = i.probe.held_out_max;
        fit.held_out_tolerance = i.held_out_tolerance;
        *out_fit = fit;
    });
}

SMAP_API smap_status smap_volmap_copy_sources(const smap_volmap* map, double* dst, size_t capacity) {
    return guarded([&] { copy_points(volmap_object(map).domain->sources(), dst, capacity, "sources"); });
}

SMAP_API smap_status smap_volmap_copy_collocation_points(const smap_volmap* map, double* dst, size_t capacity) {
    return guarded(
        [&] { copy_points(volmap_object(map).domain->collocation_points(), dst, capacity, "collocation points"); });
}

SMAP_API smap_status smap_volmap_solve(smap_volmap* map, const double* targets, size_t count) {
    return guarded([&] {
        VolMapObject& m = volmap_object(map);
        require_pointer(targets, "targets");
        const size_t n = size_t(m.domain->info().boundary_vertex_count);
        if (count != 3 * n)
            fail(SMAP_ERROR_SIZE_MISMATCH, "targets has " + std::to_string(count) + " values, the boundary needs " +
                                               std::to_string(3 * n) + " (3 per vertex)");
        Eigen::MatrixXd values(Eigen::Index(n), 3);
        for (size_t v = 0; v < n; ++v)
            for (int c = 0; c < 3; ++c) values(Eigen::Index(v), c) = targets[3 * v + size_t(c)];
        set_solution(m, std::move(values));
    });
}

SMAP_API smap_status smap_volmap_solve_mesh(smap_volmap* map, const smap_mesh* target) {
    return guarded([&] {
        VolMapObject& m = volmap_object(map);
        const Mesh& t = mesh_object(target, "target").mesh;
        const Mesh& source = m.domain->solid().boundary();
        if (t.vertex_count() != source.vertex_count())
            fail(SMAP_ERROR_SIZE_MISMATCH, "target mesh has " + std::to_string(t.vertex_count()) +
                                               " vertices, the source boundary " + std::to_string(source.vertex_count()));
        if (t.face_count() != source.face_count())
            fail(SMAP_ERROR_SIZE_MISMATCH, "target mesh has " + std::to_string(t.face_count()) +
                                               " triangles, the source boundary " + std::to_string(source.face_count()));
        for (int f = 0; f < t.face_count(); ++f)
            if (t.faces[size_t(f)] != source.faces[size_t(f)])
                fail(SMAP_ERROR_INVALID_ARGUMENT, "target triangle " + std::to_string(f) +
                                                      " differs from the source's: the meshes must share connectivity");
        Eigen::MatrixXd values(t.vertex_count(), 3);
        for (int v = 0; v < t.vertex_count(); ++v) values.row(v) = t.positions[size_t(v)].transpose();
        set_solution(m, std::move(values));
    });
}

SMAP_API smap_status smap_volmap_solve_surface_map(smap_volmap* map, const smap_map* surface_map) {
    return guarded([&] {
        VolMapObject& m = volmap_object(map);
        // Through the surface-map section's own entry points: they check the handle.
        auto check = [](smap_status status) {
            if (status != SMAP_OK) fail(status, smap_last_error());
        };
        const Mesh& boundary = m.domain->solid().boundary();
        smap_mesh* source_handle = nullptr;
        check(smap_map_source(surface_map, &source_handle));
        const std::unique_ptr<smap_mesh, void (*)(smap_mesh*)> source(source_handle, smap_mesh_destroy);
        const Mesh& source_mesh = mesh_object(source.get(), "surface_map source").mesh;
        if (source_mesh.vertex_count() != boundary.vertex_count())
            fail(SMAP_ERROR_SIZE_MISMATCH, "the surface map's source has " + std::to_string(source_mesh.vertex_count()) +
                                               " vertices, the boundary " + std::to_string(boundary.vertex_count()));
        if (source_mesh.faces != boundary.faces)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "the surface map's source has other triangles than the boundary");
        std::vector<double> images(3 * size_t(boundary.vertex_count()));
        check(smap_map_copy_image_positions(surface_map, images.data(), images.size()));
        Eigen::MatrixXd values(boundary.vertex_count(), 3);
        for (int v = 0; v < boundary.vertex_count(); ++v)
            for (int c = 0; c < 3; ++c) values(v, c) = images[3 * size_t(v) + size_t(c)];
        set_solution(m, std::move(values));
    });
}

SMAP_API smap_status smap_volmap_solve_values(smap_volmap* map, const double* values, size_t vertex_count,
                                              size_t dimension) {
    return guarded([&] {
        VolMapObject& m = volmap_object(map);
        require_pointer(values, "values");
        if (dimension == 0 || dimension > 4096) fail(SMAP_ERROR_INVALID_ARGUMENT, "dimension must be in [1, 4096]");
        if (vertex_count != size_t(m.domain->info().boundary_vertex_count))
            fail(SMAP_ERROR_SIZE_MISMATCH, "values for " + std::to_string(vertex_count) + " vertices, the boundary has " +
                                               std::to_string(m.domain->info().boundary_vertex_count));
        Eigen::MatrixXd v(static_cast<Eigen::Index>(vertex_count), static_cast<Eigen::Index>(dimension));
        for (size_t i = 0; i < vertex_count; ++i)
            for (size_t c = 0; c < dimension; ++c) v(Eigen::Index(i), Eigen::Index(c)) = values[i * dimension + c];
        set_solution(m, std::move(v));
    });
}

SMAP_API smap_status smap_volmap_evaluate(const smap_volmap* map, const double* points, size_t point_count,
                                          double* values, size_t values_capacity, double* jacobians,
                                          size_t jacobians_capacity) {
    return guarded([&] {
        const VolMapObject& m = solved(map);
        const size_t k = size_t(m.field.dimension());
        if (point_count > 0) require_pointer(points, "points");
        require_pointer(values, "values");
        require_capacity(values_capacity, k * point_count, "values");
        if (jacobians) require_capacity(jacobians_capacity, 3 * k * point_count, "jacobians");
        const volume::FieldEvaluation e =
            m.field.evaluate(points_from(points, point_count), jacobians != nullptr, m.domain->threads());
        for (size_t i = 0; i < point_count; ++i)
            for (size_t c = 0; c < k; ++c) {
                values[i * k + c] = e.values(Eigen::Index(i), Eigen::Index(c));
                if (jacobians)
                    for (int j = 0; j < 3; ++j)
                        jacobians[3 * k * i + 3 * c + size_t(j)] = e.gradient[j](Eigen::Index(i), Eigen::Index(c));
            }
    });
}

SMAP_API smap_status smap_volmap_measure_options_default(smap_volmap_measure_options* options) {
    return guarded([&] {
        start_options(options);
        const volume::GridOptions d;
        options->grid_resolution = d.resolution;
        options->lambda = d.material.lambda;
        options->mu = d.material.mu;
    });
}

SMAP_API smap_status smap_volmap_measure_options_default_sized(smap_volmap_measure_options* options,
                                                               size_t struct_size) {
    return default_options_sized(options, struct_size, smap_volmap_measure_options_default,
                                 "smap_volmap_measure_options");
}

SMAP_API smap_status smap_volmap_measure(const smap_volmap* map, const smap_volmap_measure_options* options,
                                         smap_volmap_measures* out_measures) {
    return guarded([&] {
        const VolMapObject& m = solved_map(map);
        require_pointer(out_measures, "out_measures");
        const volume::GridOptions g = grid_options_from(options);
        const volume::BoundaryFit fit = volume::boundary_fit(*m.domain, m.field, m.boundary_values);
        const volume::EnergyReport e = volume::map_energies(*m.domain, m.field, m.boundary_values, g);
        smap_volmap_measures r;
        r.c_error = fit.collocation.sum_squared;
        r.c_error_rms = fit.collocation.rms;
        r.c_error_max = fit.collocation.max;
        r.held_out_rms = fit.held_out.rms;
        r.held_out_max = fit.held_out.max;
        r.harmonic_energy = e.harmonic_energy;
        r.normalized_harmonic_energy = e.normalized_harmonic_energy;
        r.deformation_energy = e.deformation_energy;
        r.max_strain = e.max_strain;
        r.min_jacobian_determinant = e.min_jacobian_determinant;
        r.fold_fraction = e.fold_fraction;
        r.grid_volume = e.grid_volume;
        r.source_volume = e.source_volume;
        r.target_volume = e.target_volume;
        r.grid_sample_count = size_t(e.sample_count);
        r.folded_count = size_t(e.folded_count);
        *out_measures = r;
    });
}

SMAP_API smap_status smap_volmap_sequence_energies(const smap_volmap* map, const double* frames, size_t count,
                                                   size_t frame_count, const smap_volmap_measure_options* options,
                                                   smap_progress_fn progress, void* user,
                                                   double* deformation_energies, double* normalized_harmonic,
                                                   size_t capacity) {
    return guarded([&] {
        const VolMapObject& m = volmap_object(map);
        require_pointer(deformation_energies, "deformation_energies");
        if (frame_count > 0) require_pointer(frames, "frames");
        const size_t n = size_t(m.domain->info().boundary_vertex_count);
        if (count != frame_count * 3 * n)
            fail(SMAP_ERROR_SIZE_MISMATCH, "frames has " + std::to_string(count) + " values, " +
                                               std::to_string(frame_count) + " frames need " +
                                               std::to_string(frame_count * 3 * n));
        require_capacity(capacity, frame_count, "energies");
        std::vector<Eigen::MatrixXd> list(frame_count, Eigen::MatrixXd(Eigen::Index(n), 3));
        for (size_t f = 0; f < frame_count; ++f)
            for (size_t v = 0; v < n; ++v)
                for (int c = 0; c < 3; ++c) list[f](Eigen::Index(v), c) = frames[(f * n + v) * 3 + size_t(c)];
        const auto energies =
            volume::sequence_energies(*m.domain, list, grid_options_from(options), Progress(progress, user));
        for (size_t f = 0; f < frame_count; ++f) {
            deformation_energies[f] = energies[f].energy.deformation_energy;
            if (normalized_harmonic) normalized_harmonic[f] = energies[f].energy.normalized_harmonic_energy;
        }
    });
}

SMAP_API smap_status smap_volmap_slice_png(const smap_volmap* map, int32_t axis, double coordinate, int32_t quantity,
                                           int32_t width, const smap_volmap_measure_options* options, void* dst,
                                           size_t capacity, size_t* out_size) {
    return guarded([&] {
        const VolMapObject& m = solved_map(map);
        require_pointer(out_size, "out_size");
        if (quantity < SMAP_VOLMAP_HARMONIC_DENSITY || quantity > SMAP_VOLMAP_DISPLACEMENT)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown quantity " + std::to_string(quantity));
        const volume::SlicePlane plane = slice_plane(axis, coordinate, width);
        const auto material = grid_options_from(options).material;
        const PendingKey key = PendingKey("slice_png", m) << axis << coordinate << quantity << width << options;
        deliver_pending(m.pending, key.text, [&] {
            volume::ColourRange range;
            return volume::map_slice_png(m.domain->solid(), m.field, plane, volume::SliceQuantity(quantity), material, range,
                                         m.domain->threads());
        }, dst, capacity, out_size);
    });
}

SMAP_API smap_status smap_volmap_texture_slice_png(const smap_volmap* map, const smap_mesh* textured, int32_t axis,
                                                   double coordinate, int32_t width, void* dst, size_t capacity,
                                                   size_t* out_size) {
    return guarded([&] {
        const VolMapObject& m = volmap_object(map);
        const MeshObject& t = mesh_object(textured, "textured");
        const volume::SlicePlane plane = slice_plane(axis, coordinate, width);
        const PendingKey key = PendingKey("texture_slice_png", m) << textured << t.revision << axis << coordinate << width;
        deliver_pending(m.pending, key.text, [&] { return volume::solid_texture_slice_png(*m.domain, t.mesh, plane); }, dst,
                        capacity, out_size);
    });
}

SMAP_API smap_status smap_volmap_samples_ply(const smap_volmap* map, const smap_volmap_measure_options* options,
                                             void* dst, size_t capacity, size_t* out_size) {
    return guarded([&] {
        const VolMapObject& m = solved_map(map);
        const volume::GridOptions grid_options = grid_options_from(options);
        deliver_pending(m.pending, (PendingKey("samples_ply", m) << options).text, [&] {
            std::vector<volume::PointMeasures> per_point;
            volume::SolidGrid grid;
            volume::map_energies(*m.domain, m.field, m.boundary_values, grid_options, &per_point, &grid);
            std::vector<volume::ScalarProperty> properties = {
                {"harmonic", {}}, {"deformation", {}}, {"jacobian", {}}, {"strain", {}}};
            for (const auto& p : per_point) {
                properties[0].values.push_back(p.harmonic_density);
                properties[1].values.push_back(p.elastic_density);
                properties[2].values.push_back(p.jacobian_determinant);
                properties[3].values.push_back(p.strain_norm);
            }
            return volume::point_cloud_ply(grid.points, properties);
        }, dst, capacity, out_size);
    });
}

SMAP_API smap_status smap_volmap_remesh_file(const smap_volmap* map, const char* input_path, const char* output_path,
                                             size_t* out_inverted) {
    return guarded([&] {
        const VolMapObject& m = solved_map(map);
        require_pointer(input_path, "input_path");
        require_pointer(output_path, "output_path");
        volume::TetQuality quality;
        const volume::TetMesh mapped =
            volume::map_tet_mesh(volume::read_tet_mesh(input_path), m.field, &quality, m.domain->threads());
        volume::write_tet_mesh(mapped, output_path);
        if (out_inverted) *out_inverted = size_t(quality.inverted_count);
    });
}

SMAP_API smap_status smap_volmap_transfer_grid(const smap_volmap* map, const double* points, size_t point_count,
                                               const double* grid_values, const int32_t dims[3], const double origin[3],
                                               const double spacing[3], double* out, size_t capacity) {
    return guarded([&] {
        const VolMapObject& m = solved_map(map);
        if (point_count > 0) require_pointer(points, "points");
        require_pointer(grid_values, "grid_values");
        require_pointer(dims, "dims");
        require_pointer(origin, "origin");
        require_pointer(spacing, "spacing");
        require_pointer(out, "out");
        require_capacity(capacity, point_count, "out");
        volume::ScalarGrid grid;
        size_t total = 1;
        for (int a = 0; a < 3; ++a) {
            if (dims[a] < 1) fail(SMAP_ERROR_INVALID_ARGUMENT, "grid dims must be >= 1");
            if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]) || !std::isfinite(origin[a]))
                fail(SMAP_ERROR_INVALID_ARGUMENT, "grid spacing must be positive and finite, origin finite");
            grid.dims[a] = dims[a];
            grid.origin[a] = origin[a];
            grid.spacing[a] = spacing[a];
            total *= size_t(dims[a]);
        }
        grid.values.assign(grid_values, grid_values + total);
        const std::vector<double> v =
            volume::transfer_grid(m.field, points_from(points, point_count), grid, m.domain->threads());
        std::copy(v.begin(), v.end(), out);
    });
}

}  // extern "C"
