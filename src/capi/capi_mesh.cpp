#include "capi/mesh_object.h"
#include "io/image.h"
#include "io/io.h"
#include "mesh/primitives.h"
#include "mesh/topology_summary.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace smap::capi {

MeshOptions mesh_options_from(const smap_mesh_options* options) {
    MeshOptions o;
    if (!checked_options(options, "smap_mesh_options")) return o;
    o.repair = options->repair;
    if (!(options->weld_tolerance >= 0.0) || !std::isfinite(options->weld_tolerance))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.weld_tolerance must be finite and >= 0");
    if (!(options->area_epsilon >= 0.0) || !std::isfinite(options->area_epsilon))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "options.area_epsilon must be finite and >= 0");
    o.weld_tolerance = options->weld_tolerance;
    if (options->area_epsilon > 0.0) o.area_epsilon = options->area_epsilon;
    return o;
}

smap_mesh* new_mesh_handle(const Mesh& mesh, const MeshOptions& options, const io::LoadReport* load) {
    auto object = std::make_unique<MeshObject>();
    object->mesh = prepare_mesh(mesh, options, &object->repair_report);
    if (load) {
        object->load_report = *load;
        for (const std::string& line : io::load_report_lines(*load)) object->load_report_text += line + "\n";
    }
    return make_handle<smap_mesh>(Kind::Mesh, std::move(object));
}

smap_mesh* new_unchecked_mesh_handle(Mesh mesh) {
    auto object = std::make_unique<MeshObject>();
    object->mesh = std::move(mesh);
    return make_handle<smap_mesh>(Kind::Mesh, std::move(object));
}

}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;

extern "C" {

SMAP_API smap_status smap_mesh_options_default(smap_mesh_options* options) {
    return guarded([&] {
        start_options(options);
        options->repair = SMAP_REPAIR_NONE;
        options->weld_tolerance = 0.0;
        options->area_epsilon = 0.0;
    });
}

SMAP_API smap_status smap_mesh_options_default_sized(smap_mesh_options* options, size_t struct_size) {
    return default_options_sized(options, struct_size, smap_mesh_options_default, "smap_mesh_options");
}

SMAP_API smap_status smap_mesh_create(const double* positions, size_t vertex_count, const int32_t* triangles,
                                      size_t triangle_count, const smap_mesh_options* options, smap_mesh** out_mesh) {
    return guarded([&] {
        require_pointer(out_mesh, "out_mesh");
        if (vertex_count > 0) require_pointer(positions, "positions");
        if (triangle_count > 0) require_pointer(triangles, "triangles");
        if (vertex_count > size_t(INT32_MAX) || triangle_count > size_t(INT32_MAX) / 3)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "mesh too large for 32-bit indices");
        const MeshOptions o = mesh_options_from(options);
        Mesh mesh;
        mesh.positions.resize(vertex_count);
        for (size_t v = 0; v < vertex_count; ++v)
            mesh.positions[v] = Vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        mesh.faces.resize(triangle_count);
        for (size_t f = 0; f < triangle_count; ++f)
            mesh.faces[f] = {triangles[3 * f], triangles[3 * f + 1], triangles[3 * f + 2]};
        *out_mesh = new_mesh_handle(mesh, o);
    });
}

SMAP_API smap_status smap_mesh_clone(const smap_mesh* mesh, smap_mesh** out_mesh) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_mesh, "out_mesh");
        auto object = std::make_unique<MeshObject>();
        object->mesh = m.mesh;
        object->repair_report = m.repair_report;
        object->load_report = m.load_report;
        object->load_report_text = m.load_report_text;
        *out_mesh = make_handle<smap_mesh>(Kind::Mesh, std::move(object));
    });
}

SMAP_API void smap_mesh_destroy(smap_mesh* mesh) { destroy_handle(mesh, Kind::Mesh); }

SMAP_API smap_status smap_mesh_load(const char* path, const smap_mesh_options* options, smap_mesh** out_mesh) {
    return guarded([&] {
        require_pointer(path, "path");
        require_pointer(out_mesh, "out_mesh");
        const MeshOptions o = mesh_options_from(options);
        io::LoadReport load;
        const Mesh mesh = io::load_mesh(path, {}, &load);
        *out_mesh = new_mesh_handle(mesh, o, &load);
    });
}

SMAP_API smap_status smap_mesh_load_memory(const void* data, size_t size, const char* format_hint,
                                           const smap_mesh_options* options, smap_mesh** out_mesh) {
    return guarded([&] {
        if (size > 0) require_pointer(data, "data");
        require_pointer(out_mesh, "out_mesh");
        const MeshOptions o = mesh_options_from(options);
        const auto* bytes = static_cast<const uint8_t*>(data);
        const io::Format format = io::format_from_hint(format_hint ? format_hint : "", bytes, size);
        io::LoadReport load;
        const Mesh mesh = io::load_mesh_memory(bytes, size, format, {}, &load);
        *out_mesh = new_mesh_handle(mesh, o, &load);
    });
}

SMAP_API smap_status smap_mesh_save(const smap_mesh* mesh, const char* path) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(path, "path");
        io::save_mesh(m.mesh, path);
    });
}

SMAP_API smap_status smap_mesh_save_memory(const smap_mesh* mesh, const char* format, void* dst, size_t capacity,
                                           size_t* out_size) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(format, "format");
        require_pointer(out_size, "out_size");
        const std::vector<uint8_t> bytes = io::save_mesh_memory(m.mesh, io::format_from_hint(format, nullptr, 0));
        if (dst) {
            require_capacity(capacity, bytes.size(), "dst");
            std::memcpy(dst, bytes.data(), bytes.size());
        }
        *out_size = bytes.size();
    });
}

SMAP_API smap_status smap_mesh_repair_report(const smap_mesh* mesh, const char** out_text) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_text, "out_text");
        *out_text = m.repair_report.c_str();
    });
}

SMAP_API smap_status smap_mesh_load_info(const smap_mesh* mesh, smap_load_info* out_info) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_info, "out_info");
        const io::LoadReport& r = m.load_report;
        smap_load_info info{};
        info.warning_count = r.warnings.size();
        info.file_vertex_count = size_t(r.file_vertices);
        info.welded_vertex_count = size_t(r.welded_vertices);
        info.kept_apart_position_count = r.kept_apart.size();
        for (const std::vector<int>& vertices : r.kept_apart) info.kept_apart_vertex_count += vertices.size();
        *out_info = info;
    });
}

SMAP_API smap_status smap_mesh_load_warning(const smap_mesh* mesh, size_t index, const char** out_text) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_text, "out_text");
        const std::vector<std::string>& warnings = m.load_report.warnings;
        if (index >= warnings.size())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "warning index " + std::to_string(index) + " but the mesh has " +
                                                    std::to_string(warnings.size()) + " load warnings");
        *out_text = warnings[index].c_str();
    });
}

SMAP_API smap_status smap_mesh_load_report(const smap_mesh* mesh, const char** out_text) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_text, "out_text");
        *out_text = m.load_report_text.c_str();
    });
}

SMAP_API smap_status smap_mesh_vertex_count(const smap_mesh* mesh, size_t* out_count) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_count, "out_count");
        *out_count = m.mesh.positions.size();
    });
}

SMAP_API smap_status smap_mesh_triangle_count(const smap_mesh* mesh, size_t* out_count) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_count, "out_count");
        *out_count = m.mesh.faces.size();
    });
}

SMAP_API smap_status smap_mesh_edge_count(const smap_mesh* mesh, size_t* out_count) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_count, "out_count");
        *out_count = size_t(m.connectivity().edge_count());
    });
}

SMAP_API smap_status smap_mesh_copy_positions(const smap_mesh* mesh, double* dst, size_t capacity) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(dst, "dst");
        require_capacity(capacity, 3 * m.mesh.positions.size(), "positions");
        for (size_t v = 0; v < m.mesh.positions.size(); ++v)
            for (int k = 0; k < 3; ++k) dst[3 * v + size_t(k)] = m.mesh.positions[v][k];
    });
}

SMAP_API smap_status smap_mesh_copy_triangles(const smap_mesh* mesh, int32_t* dst, size_t capacity) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(dst, "dst");
        require_capacity(capacity, 3 * m.mesh.faces.size(), "triangles");
        for (size_t f = 0; f < m.mesh.faces.size(); ++f)
            for (int k = 0; k < 3; ++k) dst[3 * f + size_t(k)] = m.mesh.faces[f][size_t(k)];
    });
}

SMAP_API smap_status smap_mesh_set_positions(smap_mesh* mesh, const double* positions, size_t count) {
    return guarded([&] {
        MeshObject& m = mesh_object(mesh);
        require_pointer(positions, "positions");
        const size_t n = m.mesh.positions.size();
        if (count != 3 * n)
            fail(SMAP_ERROR_SIZE_MISMATCH, "positions has " + std::to_string(count) + " values, the mesh needs " +
                                               std::to_string(3 * n));
        for (size_t i = 0; i < count; ++i)
            if (!std::isfinite(positions[i]))
                fail(SMAP_ERROR_NON_FINITE_COORDINATE,
                     "vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
        for (size_t v = 0; v < n; ++v) m.mesh.positions[v] = Vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        m.modified();
    });
}

SMAP_API smap_status smap_mesh_topology(const smap_mesh* mesh, smap_topology_info* out_info) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_info, "out_info");
        const TopologySummary s = summarize_topology(m.mesh, m.connectivity());
        smap_topology_info info;
        info.vertex_count = size_t(s.vertex_count);
        info.edge_count = size_t(s.edge_count);
        info.triangle_count = size_t(s.face_count);
        info.component_count = size_t(s.component_count);
        info.boundary_loop_count = size_t(s.boundary_loop_count);
        info.euler_characteristic = s.euler_characteristic;
        info.genus = s.genus;
        info.orientable = s.orientable ? 1 : 0;
        *out_info = info;
    });
}

SMAP_API smap_status smap_mesh_has_uvs(const smap_mesh* mesh, int32_t* out_has) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_has, "out_has");
        *out_has = m.mesh.uvs() ? 1 : 0;
    });
}

SMAP_API smap_status smap_mesh_copy_uvs(const smap_mesh* mesh, float* dst, size_t capacity) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(dst, "dst");
        const Channel* uv = m.mesh.uvs();
        if (!uv) fail(SMAP_ERROR_INVALID_ARGUMENT, "mesh has no texture coordinates");
        require_capacity(capacity, uv->values.size(), "uvs");
        std::copy(uv->values.begin(), uv->values.end(), dst);
    });
}

SMAP_API smap_status smap_mesh_set_uvs(smap_mesh* mesh, const float* uvs, size_t count) {
    return guarded([&] {
        MeshObject& m = mesh_object(mesh);
        require_pointer(uvs, "uvs");
        const size_t needed = 6 * m.mesh.faces.size();
        if (count != needed)
            fail(SMAP_ERROR_SIZE_MISMATCH, "uvs has " + std::to_string(count) + " values, the mesh needs " +
                                               std::to_string(needed) + " (2 per corner)");
        for (size_t i = 0; i < count; ++i)
            if (!std::isfinite(uvs[i]))
                fail(SMAP_ERROR_NON_FINITE_COORDINATE, "uv of corner " + std::to_string(i / 2) + " is not finite");
        Channel& c = m.mesh.corner_attributes.add(kChannelUV, 2, 3 * m.mesh.faces.size());
        std::copy(uvs, uvs + count, c.values.begin());
        m.modified();
    });
}

SMAP_API smap_status smap_mesh_texture_size(const smap_mesh* mesh, size_t* out_size) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_size, "out_size");
        *out_size = m.mesh.base_color_texture ? m.mesh.base_color_texture->encoded.size() : 0;
    });
}

SMAP_API smap_status smap_mesh_copy_texture(const smap_mesh* mesh, uint8_t* dst, size_t capacity) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(dst, "dst");
        if (!m.mesh.base_color_texture) fail(SMAP_ERROR_INVALID_ARGUMENT, "mesh has no texture");
        const auto& bytes = m.mesh.base_color_texture->encoded;
        require_capacity(capacity, bytes.size(), "texture");
        std::copy(bytes.begin(), bytes.end(), dst);
    });
}

SMAP_API smap_status smap_mesh_set_texture(smap_mesh* mesh, const uint8_t* data, size_t size) {
    return guarded([&] {
        MeshObject& m = mesh_object(mesh);
        require_pointer(data, "data");
        auto image = std::make_shared<Image>(io::decode_image(std::vector<uint8_t>(data, data + size)));
        m.mesh.base_color_texture = std::move(image);
        m.modified();
    });
}

SMAP_API smap_status smap_mesh_texture_wrap(const smap_mesh* mesh, int32_t* out_wrap_s, int32_t* out_wrap_t) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_wrap_s, "out_wrap_s");
        require_pointer(out_wrap_t, "out_wrap_t");
        const Image* image = m.mesh.base_color_texture.get();
        *out_wrap_s = image ? image->wrap_s : Image::kWrapRepeat;
        *out_wrap_t = image ? image->wrap_t : Image::kWrapRepeat;
    });
}

SMAP_API smap_status smap_mesh_primitive(int32_t kind, int32_t resolution, double p0, double p1, double p2,
                                         smap_mesh** out_mesh) {
    return guarded([&] {
        require_pointer(out_mesh, "out_mesh");
        Mesh mesh;
        switch (kind) {
            case SMAP_PRIMITIVE_UV_SPHERE: mesh = make_uv_sphere(p0, resolution); break;
            case SMAP_PRIMITIVE_ICOSPHERE: mesh = make_icosphere(p0, resolution); break;
            case SMAP_PRIMITIVE_DISK: mesh = make_disk(p0, resolution); break;
            case SMAP_PRIMITIVE_ANNULUS: mesh = make_annulus(p0, p1, resolution); break;
            case SMAP_PRIMITIVE_CYLINDER: mesh = make_cylinder(p0, p1, resolution); break;
            case SMAP_PRIMITIVE_ELLIPSOID: mesh = make_ellipsoid(p0, p1, p2, resolution); break;
            case SMAP_PRIMITIVE_TORUS: mesh = make_torus(p0, p1, resolution); break;
            case SMAP_PRIMITIVE_GENUS_G: {
                if (!(p0 >= 1.0 && p0 <= 64.0) || p0 != std::floor(p0))
                    fail(SMAP_ERROR_INVALID_ARGUMENT, "genus must be an integer in [1, 64]");
                mesh = make_genus_surface(int(p0), resolution);
                break;
            }
            case SMAP_PRIMITIVE_RECTANGLE: mesh = make_rectangle(p0, p1, resolution); break;
            default: fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown primitive kind " + std::to_string(int(kind)));
        }
        *out_mesh = new_mesh_handle(mesh);
    });
}

}  // extern "C"
