// The C ABI of pants decompositions (smap.h section "Pants decompositions").
#include "capi/capi_internal.h"
#include "capi/mesh_object.h"
#include "pants/pants.h"

#include <algorithm>
#include <string>

namespace smap::capi {
namespace {

struct DecompositionObject {
    pants::PantsDecomposition decomposition;
    std::string text;  // the last report_json
};

DecompositionObject& decomposition_object(const smap_decomposition* handle) {
    return resolve<DecompositionObject>(handle, Kind::Decomposition, "decomposition");
}

size_t checked_index(size_t index, size_t count, const char* what) {
    if (index >= count)
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE,
             std::string(what) + " " + std::to_string(index) + " is out of range (" + std::to_string(count) + ")");
    return index;
}

std::vector<int> int_list(const int32_t* values, size_t count, const char* what) {
    if (count > 0 && !values) fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(what) + " is NULL with a count");
    return std::vector<int>(values, values + count);
}

}  // namespace
}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;

extern "C" {

namespace {
// smap_decomposition_options of the first pants release, before the handle order.
constexpr size_t kDecompositionOptionsSize_0_5 = offsetof(smap_decomposition_options, handle_order);
// And of the release that added the handle order, before the guiding curves.
constexpr size_t kDecompositionOptionsSizeBeforeGuides = offsetof(smap_decomposition_options, guide_cycles);

smap_status full_decomposition_options_default(smap_decomposition_options* options) {
    return guarded([&] {
        start_options(options);
        options->markers = nullptr;
        options->marker_count = 0;
        options->order = nullptr;
        options->order_count = 0;
        options->handle_order = nullptr;
        options->handle_order_count = 0;
        options->guide_cycles = nullptr;
        options->guide_point_counts = nullptr;
        options->guide_points = nullptr;
        options->guide_strengths = nullptr;
        options->guide_radii = nullptr;
        options->guide_count = 0;
    });
}
}  // namespace

SMAP_API smap_status smap_decomposition_options_default(smap_decomposition_options* options) {
    return default_options_sized(options, kDecompositionOptionsSize_0_5, full_decomposition_options_default,
                                 "smap_decomposition_options",
                                 {kDecompositionOptionsSize_0_5, kDecompositionOptionsSizeBeforeGuides});
}

SMAP_API smap_status smap_decomposition_options_default_sized(smap_decomposition_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, full_decomposition_options_default, "smap_decomposition_options",
                                 {kDecompositionOptionsSize_0_5, kDecompositionOptionsSizeBeforeGuides});
}

SMAP_API smap_status smap_decomposition_create(const smap_mesh* mesh, const smap_decomposition_options* options,
                                               smap_progress_fn progress, void* user,
                                               smap_decomposition** out_decomposition) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh, "mesh");
        require_pointer(out_decomposition, "out_decomposition");
        const pants::DecompositionOptions d = decomposition_options_of(options, "options");
        auto object = std::make_unique<DecompositionObject>();
        object->decomposition = pants::decompose_into_pants(m.mesh, d, Progress(progress, user));
        *out_decomposition = make_handle<smap_decomposition>(Kind::Decomposition, std::move(object));
    });
}

SMAP_API void smap_decomposition_destroy(smap_decomposition* decomposition) {
    destroy_handle(decomposition, Kind::Decomposition);
}

SMAP_API smap_status smap_decomposition_pants_count(const smap_decomposition* decomposition, size_t* out_count) {
    return guarded([&] {
        const DecompositionObject& o = decomposition_object(decomposition);
        require_pointer(out_count, "out_count");
        *out_count = o.decomposition.pants.size();
    });
}

SMAP_API smap_status smap_decomposition_cycle_count(const smap_decomposition* decomposition, size_t* out_count) {
    return guarded([&] {
        const DecompositionObject& o = decomposition_object(decomposition);
        require_pointer(out_count, "out_count");
        *out_count = o.decomposition.cycles.size();
    });
}

SMAP_API smap_status smap_decomposition_cycle_info(const smap_decomposition* decomposition, size_t index,
                                                   smap_cycle_info* out_info) {
    return guarded([&] {
        const DecompositionObject& o = decomposition_object(decomposition);
        require_pointer(out_info, "out_info");
        const pants::Cycle& c = o.decomposition.cycles[checked_index(index, o.decomposition.cycles.size(), "cycle")];
        out_info->kind = int32_t(c.kind);
        out_info->origin = c.origin;
        out_info->left = c.left;
        out_info->right = c.right;
        out_info->length = c.length;
        out_info->vertex_count = c.vertices.size();
    });
}

SMAP_API smap_status smap_decomposition_copy_cycle(const smap_decomposition* decomposition, size_t index, int32_t* dst,
                                                   size_t capacity) {
    return guarded([&] {
        const DecompositionObject& o = decomposition_object(decomposition);
        const pants::Cycle& c = o.decomposition.cycles[checked_index(index, o.decomposition.cycles.size(), "cycle")];
        require_pointer(dst, "dst");
        require_capacity(capacity, c.vertices.size(), "cycle");
        std::copy(c.vertices.begin(), c.vertices.end(), dst);
    });
}

SMAP_API smap_status smap_decomposition_pants_cycles(const smap_decomposition* decomposition, size_t index,
                                                     int32_t out_cycles[3]) {
    return guarded([&] {
        const DecompositionObject& o = decomposition_object(decomposition);
        require_pointer(out_cycles, "out_cycles");
        const pants::Pants& p = o.decomposition.pants[checked_index(index, o.decomposition.pants.size(), "pants")];
        std::copy(p.cycles.begin(), p.cycles.end(), out_cycles);
    });
}

SMAP_API smap_status smap_decomposition_copy_face_pants(const smap_decomposition* decomposition, int32_t* dst,
                                                        size_t capacity) {
    return guarded([&] {
        const DecompositionObject& o = decomposition_object(decomposition);
        require_pointer(dst, "dst");
        require_capacity(capacity, o.decomposition.face_pants.size(), "face pants");
        std::copy(o.decomposition.face_pants.begin(), o.decomposition.face_pants.end(), dst);
    });
}

SMAP_API smap_status smap_decomposition_mesh(const smap_decomposition* decomposition, smap_mesh** out_mesh) {
    return guarded([&] {
        const DecompositionObject& o = decomposition_object(decomposition);
        require_pointer(out_mesh, "out_mesh");
        *out_mesh = new_unchecked_mesh_handle(o.decomposition.mesh);
    });
}

SMAP_API smap_status smap_decomposition_report_json(const smap_decomposition* decomposition, const char** out_json) {
    return guarded([&] {
        DecompositionObject& o = decomposition_object(decomposition);
        require_pointer(out_json, "out_json");
        o.text = pants::decomposition_json(o.decomposition).dump(2);
        *out_json = o.text.c_str();
    });
}

}  // extern "C"

namespace smap::capi {

pants::DecompositionOptions decomposition_options_of(const smap_decomposition_options* options, const char* what) {
    const smap_decomposition_options o =
        options_or_default(options, full_decomposition_options_default, "smap_decomposition_options",
                           {kDecompositionOptionsSize_0_5, kDecompositionOptionsSizeBeforeGuides});
    const std::string prefix = std::string(what) + ".";
    pants::DecompositionOptions d;
    d.markers = int_list(o.markers, o.marker_count, (prefix + "markers").c_str());
    d.order = int_list(o.order, o.order_count, (prefix + "order").c_str());
    d.handle_order = int_list(o.handle_order, o.handle_order_count, (prefix + "handle_order").c_str());
    if (o.guide_count > 0) {
        require_pointer(o.guide_cycles, (prefix + "guide_cycles").c_str());
        require_pointer(o.guide_point_counts, (prefix + "guide_point_counts").c_str());
        size_t at = 0;
        for (size_t g = 0; g < o.guide_count; ++g) {
            pants::DecompositionOptions::Guide guide;
            guide.cycle = o.guide_cycles[g];
            if (o.guide_point_counts[g] > 0) require_pointer(o.guide_points, (prefix + "guide_points").c_str());
            for (size_t i = 0; i < o.guide_point_counts[g]; ++i, ++at)
                guide.points.push_back(
                    Vec3(o.guide_points[3 * at], o.guide_points[3 * at + 1], o.guide_points[3 * at + 2]));
            if (o.guide_strengths && o.guide_strengths[g] != 0.0) guide.strength = o.guide_strengths[g];
            if (o.guide_radii) guide.radius = o.guide_radii[g];
            d.guides.push_back(std::move(guide));
        }
    }
    return d;
}

}  // namespace smap::capi
