// smap C ABI: surface maps (smap_map) and the applications built on them.
#include "capi/mesh_object.h"

#include "apps/attribute_transfer.h"
#include "apps/morph.h"
#include "apps/texture_transfer.h"
#include "surfacemap/connectivity_refinement.h"
#include "surfacemap/map_json.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/map_surfaces.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <optional>

struct smap_map;  // opaque in the header; never defined: handles are registry ids

namespace smap::capi {

namespace {

struct MapObject {
    explicit MapObject(surfacemap::SurfaceMap made, nlohmann::ordered_json how = nullptr)
        : map(std::move(made)), construction(std::move(how)) {}
    surfacemap::SurfaceMap map;
    // How smap_map_create built it (null for inverses and composites), and for genus >= 2 the
    // relaxation's history and the loops the pairing refers to.
    nlohmann::ordered_json construction;
    std::vector<surfacemap::HyperbolicIteration> history;
    std::vector<std::vector<int>> loops[2];
    std::vector<int> face_pants[2];  // maps by pants: per face of the source and of the target
    mutable std::optional<surfacemap::MapQuality> quality;
    PendingBytes pending;  // smap_map_morph_glb between its size query and its copy
    std::string text;      // the last JSON text returned, valid until the next call on the handle

    const surfacemap::MapQuality& measured() const {
        if (!quality) quality = surfacemap::map_quality(map);
        return *quality;
    }
};

MapObject& map_object(const smap_map* handle, const char* argument = "map") {
    return resolve<MapObject>(handle, Kind::Map, argument);
}

smap_map* new_map_handle(surfacemap::SurfaceMap map) {
    return make_handle<smap_map>(Kind::Map, std::make_unique<MapObject>(std::move(map)));
}

std::vector<surfacemap::Landmark> landmarks_of(const smap_map_options& options) {
    std::vector<surfacemap::Landmark> landmarks;
    if (options.landmark_count == 0) return landmarks;
    require_pointer(options.landmarks, "options.landmarks");
    for (size_t i = 0; i < options.landmark_count; ++i)
        landmarks.push_back(surfacemap::Landmark{options.landmarks[2 * i], options.landmarks[2 * i + 1]});
    return landmarks;
}

smap_mesh* mesh_handle_of(const Mesh& mesh) {
    auto object = std::make_unique<MeshObject>();
    object->mesh = mesh;
    return make_handle<smap_mesh>(Kind::Mesh, std::move(object));
}

void copy_points(const std::vector<SurfacePoint>& points, int32_t* triangles, size_t triangles_capacity,
                 double* barycentric, size_t barycentric_capacity) {
    require_pointer(triangles, "triangles");
    require_pointer(barycentric, "barycentric");
    require_capacity(triangles_capacity, points.size(), "triangles");
    require_capacity(barycentric_capacity, 3 * points.size(), "barycentric");
    for (size_t i = 0; i < points.size(); ++i) {
        triangles[i] = points[i].face;
        for (int k = 0; k < 3; ++k) barycentric[3 * i + size_t(k)] = points[i].bary[k];
    }
}

template <class Evaluate>
void evaluate_points(const Mesh& domain, const int32_t* triangles, const double* barycentric, size_t count,
                     int32_t* out_triangles, double* out_barycentric, Evaluate&& evaluate) {
    if (count == 0) return;
    require_pointer(triangles, "triangles");
    require_pointer(barycentric, "barycentric");
    require_pointer(out_triangles, "out_triangles");
    require_pointer(out_barycentric, "out_barycentric");
    // Checked in full before anything is written, so a bad point leaves the outputs untouched.
    std::vector<SurfacePoint> results(count);
    for (size_t i = 0; i < count; ++i) {
        const SurfacePoint p{triangles[i], Vec3(barycentric[3 * i], barycentric[3 * i + 1], barycentric[3 * i + 2])};
        if (p.face < 0 || p.face >= domain.face_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "point " + std::to_string(i) + ": triangle " + std::to_string(p.face) +
                                                    " is not below the mesh's " + std::to_string(domain.face_count()));
        if (!p.bary.allFinite() || p.bary.minCoeff() < -1e-9 || std::abs(p.bary.sum() - 1.0) > 1e-9)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "point " + std::to_string(i) + ": barycentric coordinates must be >= 0 and sum to 1");
        results[i] = evaluate(p);
    }
    copy_points(results, out_triangles, count, out_barycentric, 3 * count);
}

}  // namespace

}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;

namespace {
// smap_map_options of smap 0.1, before the method and relaxation fields, of 0.2 and 0.3, before
// the pairing, and of 0.4, before the feature curves.
constexpr size_t kMapOptionsSize_0_1 = offsetof(smap_map_options, method);
constexpr size_t kMapOptionsSize_0_3 = offsetof(smap_map_options, pairing);
constexpr size_t kMapOptionsSize_0_4 = offsetof(smap_map_options, source_curves);
constexpr size_t kMapOptionsSize_0_5 = offsetof(smap_map_options, surgery);  // before the surgery points
constexpr size_t kMapOptionsSizeBeforePantsRelaxation = offsetof(smap_map_options, pants_relaxation_iterations);
constexpr size_t kMapOptionsSizeBeforeDecompositions = offsetof(smap_map_options, source_decomposition);

// With edge ends given, the curves (their first points, `cycles`) become polylines: point k on the
// edge from cycles' vertex to edge_ends[k] at edge_t[k], or the vertex itself where -1.
void polylines_of(std::vector<std::vector<int>>& cycles, const int32_t* edge_ends, const double* edge_t,
                  std::vector<std::vector<PathPoint>>& polylines, const std::string& what) {
    if (!edge_ends) return;
    size_t k = 0;
    for (const std::vector<int>& cycle : cycles) {
        std::vector<PathPoint> line;
        for (const int v : cycle) {
            PathPoint p{v, edge_ends[k], 0.0};
            if (p.b != -1) {
                if (!edge_t)
                    fail(SMAP_ERROR_INVALID_ARGUMENT, what + "_edge_t is NULL but point " + std::to_string(k) +
                                                          " is on an edge (" + what + "_edge_ends[" +
                                                          std::to_string(k) + "] = " + std::to_string(p.b) + ")");
                p.t = edge_t[k];
            }
            line.push_back(p);
            ++k;
        }
        polylines.push_back(std::move(line));
    }
    cycles.clear();
}

// Curves given as one array of vertices and their lengths.
std::vector<std::vector<int>> curves_of(const int32_t* vertices, const size_t* lengths, size_t count,
                                        const char* what) {
    std::vector<std::vector<int>> curves;
    if (count == 0) return curves;
    require_pointer(lengths, (std::string(what) + "_lengths").c_str());
    size_t total = 0;
    for (size_t i = 0; i < count; ++i) total += lengths[i];
    if (total > 0) require_pointer(vertices, what);
    for (size_t i = 0, at = 0; i < count; at += lengths[i], ++i)
        curves.emplace_back(vertices + at, vertices + at + lengths[i]);
    return curves;
}

const std::vector<std::vector<int>>& loops_of(const MapObject& m, int32_t of_target) {
    if (of_target != 0 && of_target != 1) fail(SMAP_ERROR_INVALID_ARGUMENT, "of_target must be 0 or 1");
    return m.loops[of_target];
}

const std::vector<int>& loop_of(const MapObject& m, int32_t of_target, size_t index) {
    const auto& loops = loops_of(m, of_target);
    if (index >= loops.size())
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "loop " + std::to_string(index) + " of " + std::to_string(loops.size()));
    return loops[index];
}

// This library's whole smap_map_options.
smap_status full_map_options_default(smap_map_options* options) {
    return guarded([&] {
        start_options(options);
        options->sphere_method = SMAP_SPHERE_AUTO;
        options->sphere_tolerance = 0.0;
        options->sphere_max_iterations = 0;
        options->landmarks = nullptr;
        options->landmark_count = 0;
        options->method = SMAP_MAP_AUTO;
        options->relaxation_tolerance = 0.0;
        options->relaxation_max_iterations = 0;
        options->initial_map = SMAP_INITIAL_AUTO;
        options->handle_shift = -1;
        options->pairing = nullptr;
        options->pairing_count = 0;
        options->source_curves = nullptr;
        options->source_curve_lengths = nullptr;
        options->source_curve_count = 0;
        options->target_curves = nullptr;
        options->target_curve_lengths = nullptr;
        options->target_curve_count = 0;
        options->curve_pairing = nullptr;
        options->source_curve_edge_ends = nullptr;
        options->source_curve_edge_t = nullptr;
        options->target_curve_edge_ends = nullptr;
        options->target_curve_edge_t = nullptr;
        options->surgery = nullptr;
        options->surgery_count = 0;
        options->pants_relaxation_iterations = 0;
        options->source_decomposition = nullptr;
        options->target_decomposition = nullptr;
    });
}

}  // namespace

extern "C" {

// Programs built with headers before 0.3 call this one, with the struct of 0.2 (which 0.3 kept):
// it writes that much and no more, whatever fields later releases add.
SMAP_API smap_status smap_map_options_default(smap_map_options* options) {
    return default_options_sized(options, kMapOptionsSize_0_3, full_map_options_default, "smap_map_options",
                                 {kMapOptionsSize_0_1, kMapOptionsSize_0_3, kMapOptionsSize_0_4, kMapOptionsSize_0_5,
                                  kMapOptionsSizeBeforePantsRelaxation, kMapOptionsSizeBeforeDecompositions});
}

SMAP_API smap_status smap_map_options_default_sized(smap_map_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, full_map_options_default, "smap_map_options",
                                 {kMapOptionsSize_0_1, kMapOptionsSize_0_3, kMapOptionsSize_0_4, kMapOptionsSize_0_5,
                                  kMapOptionsSizeBeforePantsRelaxation, kMapOptionsSizeBeforeDecompositions});
}

SMAP_API smap_status smap_map_create(const smap_mesh* source, const smap_mesh* target, const smap_map_options* options,
                                     smap_progress_fn progress, void* user, smap_map** out_map) {
    return guarded([&] {
        const MeshObject& s = mesh_object(source, "source");
        const MeshObject& t = mesh_object(target, "target");
        require_pointer(out_map, "out_map");
        const smap_map_options given =
            options_or_default(options, full_map_options_default, "smap_map_options",
                               {kMapOptionsSize_0_1, kMapOptionsSize_0_3, kMapOptionsSize_0_4, kMapOptionsSize_0_5,
                                kMapOptionsSizeBeforePantsRelaxation, kMapOptionsSizeBeforeDecompositions});
        surfacemap::MapOptions map_options;
        surfacemap::Genus0Options& o = map_options.genus0;
        o.sphere.method = given.sphere_method == 0
                              ? conformal::SphereMethod::Auto
                              : sphere_method_of_code(given.sphere_method, "options.sphere_method");
        if (given.sphere_tolerance != 0.0) {
            if (!(given.sphere_tolerance > 0.0) || !std::isfinite(given.sphere_tolerance))
                fail(SMAP_ERROR_INVALID_ARGUMENT, "options.sphere_tolerance must be positive");
            o.sphere.tolerance = given.sphere_tolerance;
        }
        if (given.sphere_max_iterations < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "options.sphere_max_iterations must be >= 0");
        if (given.sphere_max_iterations > 0) o.sphere.max_iterations = given.sphere_max_iterations;
        o.landmarks = landmarks_of(given);
        if (given.method < SMAP_MAP_AUTO || given.method > SMAP_MAP_PANTS)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "options.method " + std::to_string(given.method) + " is not a smap_map_method");
        map_options.method = surfacemap::MapMethod(given.method);
        if (given.relaxation_tolerance != 0.0) {
            if (!(given.relaxation_tolerance > 0.0) || !std::isfinite(given.relaxation_tolerance))
                fail(SMAP_ERROR_INVALID_ARGUMENT, "options.relaxation_tolerance must be positive");
            map_options.relaxation_tolerance = given.relaxation_tolerance;
        }
        if (given.relaxation_max_iterations < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "options.relaxation_max_iterations must be >= 0");
        if (given.relaxation_max_iterations > 0)
            map_options.relaxation_max_iterations = given.relaxation_max_iterations;
        if (given.initial_map < SMAP_INITIAL_AUTO || given.initial_map > SMAP_INITIAL_POLYGON)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "options.initial_map " + std::to_string(given.initial_map) + " is not a smap_initial_map");
        map_options.initial_map = surfacemap::InitialMap(given.initial_map);
        map_options.handle_shift = given.handle_shift;
        if (given.pairing_count > 0) {
            require_pointer(given.pairing, "options.pairing");
            map_options.pairing.assign(given.pairing, given.pairing + given.pairing_count);
        }
        map_options.source_curves = curves_of(given.source_curves, given.source_curve_lengths, given.source_curve_count,
                                              "options.source_curves");
        map_options.target_curves = curves_of(given.target_curves, given.target_curve_lengths, given.target_curve_count,
                                              "options.target_curves");
        polylines_of(map_options.source_curves, given.source_curve_edge_ends, given.source_curve_edge_t,
                     map_options.source_curve_points, "options.source_curve");
        polylines_of(map_options.target_curves, given.target_curve_edge_ends, given.target_curve_edge_t,
                     map_options.target_curve_points, "options.target_curve");
        if (given.surgery_count > 0) {
            require_pointer(given.surgery, "options.surgery");
            for (size_t i = 0; i < given.surgery_count; ++i)
                map_options.surgery.push_back({given.surgery[2 * i], given.surgery[2 * i + 1]});
        }
        if (given.pants_relaxation_iterations < -1)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "options.pants_relaxation_iterations must be >= -1, got " +
                                                  std::to_string(given.pants_relaxation_iterations));
        if (given.pants_relaxation_iterations != 0)
            map_options.pants_relaxation_iterations = std::max(0, int(given.pants_relaxation_iterations));
        for (const bool target_side : {false, true}) {
            const smap_decomposition_options* d = target_side ? given.target_decomposition : given.source_decomposition;
            if (!d) continue;
            const char* what = target_side ? "options.target_decomposition" : "options.source_decomposition";
            pants::DecompositionOptions o = decomposition_options_of(d, what);
            if (!o.markers.empty() || !o.order.empty() || !o.handle_order.empty())
                fail(SMAP_ERROR_INVALID_ARGUMENT,
                     std::string(what) +
                         " sets markers, an order or a handle order: the pants map takes only its "
                         "guides (the landmarks are the markers; the map decides the order and the "
                         "handles' pairing)");
            (target_side ? map_options.pants_target_guides : map_options.pants_source_guides) = std::move(o.guides);
        }
        if (given.curve_pairing && given.source_curve_count > 0)
            map_options.curve_pairing.assign(given.curve_pairing, given.curve_pairing + given.source_curve_count);
        surfacemap::BuiltMap built =
            surfacemap::map_surfaces(std::make_shared<const Mesh>(s.mesh), std::make_shared<const Mesh>(t.mesh),
                                     map_options, Progress(progress, user));
        auto object = std::make_unique<MapObject>(std::move(built.map), std::move(built.construction));
        object->history = std::move(built.history);
        object->loops[0] = std::move(built.source_loops);
        object->loops[1] = std::move(built.target_loops);
        object->face_pants[0] = std::move(built.source_face_pants);
        object->face_pants[1] = std::move(built.target_face_pants);
        *out_map = make_handle<smap_map>(Kind::Map, std::move(object));
    });
}

SMAP_API smap_status smap_map_refined_image(const smap_map* map, double tolerance, int32_t max_rounds,
                                            double max_growth, smap_mesh** out_mesh,
                                            smap_refined_image_info* out_info) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_mesh, "out_mesh");
        surfacemap::ConnectivityRefinementOptions options;
        options.tolerance = tolerance;
        options.max_rounds = max_rounds;
        options.max_growth = max_growth;
        const surfacemap::RefinedImage r = surfacemap::refine_connectivity(m.map, options);
        if (out_info) {
            out_info->added_vertices = r.added_vertices;
            out_info->rounds = r.rounds;
            out_info->initial_deviation = r.initial_deviation;
            out_info->final_deviation = r.final_deviation;
            out_info->reached = r.reached ? 1 : 0;
        }
        *out_mesh = mesh_handle_of(r.mesh);
    });
}

SMAP_API smap_status smap_map_history_count(const smap_map* map, size_t* out_count) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_count, "out_count");
        *out_count = m.history.size();
    });
}

SMAP_API smap_status smap_map_copy_history(const smap_map* map, double* dst, size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(dst, "dst");
        require_capacity(capacity, 4 * m.history.size(), "dst");
        for (const surfacemap::HyperbolicIteration& it : m.history) {
            *dst++ = it.energy;
            *dst++ = it.mean_dilatation;
            *dst++ = it.max_dilatation;
            *dst++ = it.step;
        }
    });
}

SMAP_API smap_status smap_map_loop_count(const smap_map* map, int32_t of_target, size_t* out_count) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_count, "out_count");
        *out_count = loops_of(m, of_target).size();
    });
}

SMAP_API smap_status smap_map_loop_length(const smap_map* map, int32_t of_target, size_t index, size_t* out_length) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_length, "out_length");
        *out_length = loop_of(m, of_target, index).size();
    });
}

SMAP_API smap_status smap_map_copy_loop(const smap_map* map, int32_t of_target, size_t index, int32_t* dst,
                                        size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(dst, "dst");
        const std::vector<int>& loop = loop_of(m, of_target, index);
        require_capacity(capacity, loop.size(), "dst");
        std::copy(loop.begin(), loop.end(), dst);
    });
}

SMAP_API smap_status smap_map_copy_face_pants(const smap_map* map, int32_t of_target, int32_t* dst, size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(dst, "dst");
        const std::vector<int>& labels = m.face_pants[of_target ? 1 : 0];
        if (labels.empty())
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "the map was not made by pants decompositions (its construction: " +
                     std::string(m.construction.is_object() ? m.construction.value("construction", "none")
                                                            : "none, an inverse or composite") +
                     ")");
        require_capacity(capacity, labels.size(), "dst");
        std::copy(labels.begin(), labels.end(), dst);
    });
}

SMAP_API void smap_map_destroy(smap_map* map) { destroy_handle(map, Kind::Map); }

SMAP_API smap_status smap_map_invert(const smap_map* map, smap_map** out_map) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_map, "out_map");
        *out_map = new_map_handle(m.map.inverted());
    });
}

SMAP_API smap_status smap_map_compose(const smap_map* first, const smap_map* second, smap_map** out_map) {
    return guarded([&] {
        const MapObject& a = map_object(first, "first");
        const MapObject& b = map_object(second, "second");
        require_pointer(out_map, "out_map");
        *out_map = new_map_handle(surfacemap::compose(a.map, b.map));
    });
}

SMAP_API smap_status smap_map_source(const smap_map* map, smap_mesh** out_mesh) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_mesh, "out_mesh");
        *out_mesh = mesh_handle_of(m.map.source());
    });
}

SMAP_API smap_status smap_map_target(const smap_map* map, smap_mesh** out_mesh) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_mesh, "out_mesh");
        *out_mesh = mesh_handle_of(m.map.target());
    });
}

#define SMAP_MAP_COUNT(name, expression)                            \
    SMAP_API smap_status name(const smap_map* map, size_t* out_count) { \
        return guarded([&] {                                        \
            const MapObject& m = map_object(map);                   \
            require_pointer(out_count, "out_count");                \
            *out_count = size_t(expression);                        \
        });                                                         \
    }
SMAP_MAP_COUNT(smap_map_source_vertex_count, m.map.source().vertex_count())
SMAP_MAP_COUNT(smap_map_target_vertex_count, m.map.target().vertex_count())
SMAP_MAP_COUNT(smap_map_source_triangle_count, m.map.source().face_count())
SMAP_MAP_COUNT(smap_map_target_triangle_count, m.map.target().face_count())
#undef SMAP_MAP_COUNT

SMAP_API smap_status smap_map_copy_forward(const smap_map* map, int32_t* triangles, size_t triangles_capacity,
                                           double* barycentric, size_t barycentric_capacity) {
    return guarded([&] {
        copy_points(map_object(map).map.forward(), triangles, triangles_capacity, barycentric, barycentric_capacity);
    });
}

SMAP_API smap_status smap_map_copy_inverse(const smap_map* map, int32_t* triangles, size_t triangles_capacity,
                                           double* barycentric, size_t barycentric_capacity) {
    return guarded([&] {
        copy_points(map_object(map).map.inverse(), triangles, triangles_capacity, barycentric, barycentric_capacity);
    });
}

SMAP_API smap_status smap_map_copy_image_positions(const smap_map* map, double* dst, size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(dst, "dst");
        const std::vector<Vec3> image = m.map.image_positions();
        require_capacity(capacity, 3 * image.size(), "dst");
        for (size_t v = 0; v < image.size(); ++v)
            for (int k = 0; k < 3; ++k) dst[3 * v + size_t(k)] = image[v][k];
    });
}

SMAP_API smap_status smap_map_evaluate(const smap_map* map, const int32_t* triangles, const double* barycentric,
                                       size_t count, int32_t* out_triangles, double* out_barycentric) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        evaluate_points(m.map.source(), triangles, barycentric, count, out_triangles, out_barycentric,
                        [&](const SurfacePoint& p) { return m.map.evaluate(p); });
    });
}

SMAP_API smap_status smap_map_evaluate_inverse(const smap_map* map, const int32_t* triangles,
                                               const double* barycentric, size_t count, int32_t* out_triangles,
                                               double* out_barycentric) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        evaluate_points(m.map.target(), triangles, barycentric, count, out_triangles, out_barycentric,
                        [&](const SurfacePoint& p) { return m.map.evaluate_inverse(p); });
    });
}

SMAP_API smap_status smap_map_quality(const smap_map* map, smap_map_quality_info* out_quality) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_quality, "out_quality");
        const surfacemap::MapQuality& q = m.measured();
        smap_map_quality_info info;
        info.mean_dilatation = q.mean_dilatation;
        info.max_dilatation = q.max_dilatation;
        info.area_ratio = q.area_ratio;
        info.mean_area_distortion = q.mean_area_distortion;
        info.max_area_distortion = q.max_area_distortion;
        info.harmonic_energy = q.harmonic_energy;
        info.conformal_energy_ratio = q.conformal_energy_ratio;
        info.round_trip_error = q.round_trip_error;
        info.flipped_triangles = q.flipped_triangles;
        info.degenerate_triangles = q.degenerate_triangles;
        info.point_location_misses = q.forward_misses + q.inverse_misses;
        info.domain_flipped_triangles = q.domain_flipped_triangles;
        info.bijective = q.bijective ? 1 : 0;
        *out_quality = info;
    });
}

SMAP_API smap_status smap_map_triangle_dilatation(const smap_map* map, int32_t of_target, double* dst, size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(dst, "dst");
        if (of_target != 0 && of_target != 1) fail(SMAP_ERROR_INVALID_ARGUMENT, "of_target must be 0 or 1");
        const surfacemap::SurfaceMap inverse = of_target ? m.map.inverted() : m.map;
        const std::vector<double> d = surfacemap::face_dilatations(inverse.source(), inverse.image_positions());
        require_capacity(capacity, d.size(), "dst");
        std::copy(d.begin(), d.end(), dst);
    });
}

SMAP_API smap_status smap_map_tables_json(const smap_map* map, const char** out_json) {
    return guarded([&] {
        MapObject& m = map_object(map);
        require_pointer(out_json, "out_json");
        m.text = surfacemap::map_tables_json(surfacemap::map_tables(m.map)).dump();
        *out_json = m.text.c_str();
    });
}

SMAP_API smap_status smap_map_report_json(const smap_map* map, const char** out_json) {
    return guarded([&] {
        MapObject& m = map_object(map);
        require_pointer(out_json, "out_json");
        nlohmann::ordered_json report;
        report["source"] = {{"vertices", m.map.source().vertex_count()}, {"faces", m.map.source().face_count()}};
        report["target"] = {{"vertices", m.map.target().vertex_count()}, {"faces", m.map.target().face_count()}};
        if (!m.construction.is_null()) report.update(m.construction);
        report["quality"] = surfacemap::quality_json(m.measured());
        m.text = report.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
        *out_json = m.text.c_str();
    });
}

SMAP_API smap_status smap_map_transfer_texture(const smap_map* map, smap_mesh** out_mesh) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_mesh, "out_mesh");
        *out_mesh = mesh_handle_of(apps::transfer_texture(m.map));
    });
}

SMAP_API smap_status smap_map_bake_texture(const smap_map* map, int32_t size, smap_progress_fn progress, void* user,
                                           smap_mesh** out_mesh) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(out_mesh, "out_mesh");
        *out_mesh = mesh_handle_of(apps::bake_texture(m.map, size, Progress(progress, user)));
    });
}

SMAP_API smap_status smap_map_transfer_vertex_values(const smap_map* map, const double* values, size_t count,
                                                     size_t dimension, double* dst, size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(values, "values");
        require_pointer(dst, "dst");
        if (dimension < 1 || dimension > 64) fail(SMAP_ERROR_INVALID_ARGUMENT, "dimension must be in [1, 64]");
        const size_t n = size_t(m.map.source().vertex_count());
        if (count != n)
            fail(SMAP_ERROR_SIZE_MISMATCH, "values has " + std::to_string(count) + " vertices, the source has " + std::to_string(n));
        require_capacity(capacity, size_t(m.map.target().vertex_count()) * dimension, "dst");
        const std::vector<double> out =
            apps::transfer_vertex_values(m.map, std::vector<double>(values, values + count * dimension), int(dimension));
        std::copy(out.begin(), out.end(), dst);
    });
}

SMAP_API smap_status smap_map_transfer_vertex_labels(const smap_map* map, const int32_t* labels, size_t count,
                                                     int32_t* dst, size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(labels, "labels");
        require_pointer(dst, "dst");
        const std::vector<int> out = apps::transfer_vertex_labels(m.map, std::vector<int>(labels, labels + count));
        require_capacity(capacity, out.size(), "dst");
        std::copy(out.begin(), out.end(), dst);
    });
}

SMAP_API smap_status smap_map_transfer_triangle_labels(const smap_map* map, const int32_t* labels, size_t count,
                                                       int32_t* dst, size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(labels, "labels");
        require_pointer(dst, "dst");
        const std::vector<int> out = apps::transfer_face_labels(m.map, std::vector<int>(labels, labels + count));
        require_capacity(capacity, out.size(), "dst");
        std::copy(out.begin(), out.end(), dst);
    });
}

SMAP_API smap_status smap_map_morph_positions(const smap_map* map, double t, double* dst, size_t capacity) {
    return guarded([&] {
        const MapObject& m = map_object(map);
        require_pointer(dst, "dst");
        const std::vector<Vec3> p = apps::morph_positions(m.map, t);
        require_capacity(capacity, 3 * p.size(), "dst");
        for (size_t v = 0; v < p.size(); ++v)
            for (int k = 0; k < 3; ++k) dst[3 * v + size_t(k)] = p[v][k];
    });
}

SMAP_API smap_status smap_map_morph_glb(const smap_map* map, void* dst, size_t capacity, size_t* out_size) {
    return guarded([&] {
        MapObject& m = map_object(map);
        deliver_pending(m.pending, "morph_glb", [&] { return apps::morph_glb(m.map); }, dst, capacity, out_size);
    });
}

}  // extern "C"
