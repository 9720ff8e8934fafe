#include "apps/morph.h"

#include "core/error.h"
#include "io/gltf_builder.h"
#include "io/io.h"
#include "mesh/geometry.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace smap::apps {

using surfacemap::SurfaceMap;

namespace {

using Json = io::GltfBuilder::Json;

std::vector<Vec3> unit_normals(const Mesh& mesh) {
    std::vector<Vec3> n = vertex_normals(mesh);
    for (Vec3& v : n) {
        const double length = v.norm();
        v = length > 0.0 && std::isfinite(length) ? Vec3(v / length) : Vec3::UnitZ();
    }
    return n;
}

}  // namespace

std::vector<Vec3> morph_positions(const SurfaceMap& map, double t) {
    if (!std::isfinite(t)) fail(SMAP_ERROR_INVALID_ARGUMENT, "morph parameter must be finite");
    const std::vector<Vec3> image = map.image_positions();
    std::vector<Vec3> out(image.size());
    for (size_t v = 0; v < out.size(); ++v) out[v] = (1.0 - t) * map.source().positions[v] + t * image[v];
    return out;
}

std::vector<uint8_t> morph_glb(const SurfaceMap& map, const MorphGlbOptions& options) {
    if (!(options.seconds > 0.0) || !std::isfinite(options.seconds))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "morph animation length must be positive");
    const Mesh& source = map.source();
    Mesh image_mesh = source;
    image_mesh.positions = map.image_positions();
    const std::vector<Vec3> base_normals = unit_normals(source);
    const std::vector<Vec3> image_normals = unit_normals(image_mesh);
    const Channel* uv = source.uvs();

    // glTF attributes are per vertex: a source vertex becomes one glTF vertex per distinct
    // texture coordinate among its corners.
    std::map<std::tuple<int, float, float>, uint32_t> gltf_vertex;
    std::vector<int> original;
    std::vector<float> uvs;
    std::vector<uint32_t> indices;
    indices.reserve(3 * source.faces.size());
    for (int c = 0; c < 3 * source.face_count(); ++c) {
        const int v = source.faces[size_t(c / 3)][size_t(c % 3)];
        const float u0 = uv ? uv->at(size_t(c))[0] : 0.0f, u1 = uv ? uv->at(size_t(c))[1] : 0.0f;
        auto [it, inserted] = gltf_vertex.emplace(std::make_tuple(v, u0, u1), uint32_t(original.size()));
        if (inserted) {
            original.push_back(v);
            uvs.push_back(u0);
            uvs.push_back(u1);
        }
        indices.push_back(it->second);
    }
    std::vector<float> positions, normals, delta_positions, delta_normals;
    for (int v : original) {
        for (int k = 0; k < 3; ++k) {
            positions.push_back(float(source.positions[size_t(v)][k]));
            normals.push_back(float(base_normals[size_t(v)][k]));
            delta_positions.push_back(float(image_mesh.positions[size_t(v)][k] - source.positions[size_t(v)][k]));
            delta_normals.push_back(float(image_normals[size_t(v)][k] - base_normals[size_t(v)][k]));
        }
    }

    io::GltfBuilder glb;
    auto& doc = glb.document();
    doc["asset"] = {{"version", "2.0"}, {"generator", "smap morph"}};
    Json attributes;
    attributes["POSITION"] = glb.add_float_accessor(positions, 3, true);
    attributes["NORMAL"] = glb.add_float_accessor(normals, 3, false);
    if (uv) attributes["TEXCOORD_0"] = glb.add_float_accessor(uvs, 2, false);
    Json target;
    target["POSITION"] = glb.add_float_accessor(delta_positions, 3, true);
    target["NORMAL"] = glb.add_float_accessor(delta_normals, 3, false);
    Json primitive;
    primitive["attributes"] = attributes;
    primitive["indices"] = glb.add_index_accessor(indices, uint32_t(original.size()));
    primitive["mode"] = 4;
    primitive["targets"] = Json::array({target});

    Json material;
    material["name"] = "morph";
    Json pbr = {{"metallicFactor", 0.0}, {"roughnessFactor", 0.8}};
    if (source.base_color_texture && uv && !source.base_color_texture->encoded.empty()) {
        const auto& image = *source.base_color_texture;
        pbr["baseColorTexture"] = {
            {"index", glb.add_texture(image.encoded, image.mime_type.empty() ? "image/png" : image.mime_type,
                                      image.wrap_s, image.wrap_t)}};
    }
    material["pbrMetallicRoughness"] = pbr;
    doc["materials"] = Json::array({material});
    primitive["material"] = 0;

    Json mesh;
    mesh["name"] = source.name.empty() ? "morph" : source.name + "_morph";
    mesh["primitives"] = Json::array({primitive});
    mesh["weights"] = {0.0};
    mesh["extras"] = {{"targetNames", {"image"}}};
    doc["meshes"] = Json::array({mesh});
    doc["nodes"] = Json::array({{{"mesh", 0}, {"name", "morph"}}});
    doc["scenes"] = Json::array({{{"nodes", {0}}}});
    doc["scene"] = 0;

    const float half = float(options.seconds / 2.0);
    const int times = glb.add_float_accessor({0.0f, half, 2.0f * half}, 1, true, 0);
    const int weights = glb.add_float_accessor({0.0f, 1.0f, 0.0f}, 1, false, 0);
    Json animation;
    animation["name"] = "morph";
    animation["samplers"] = Json::array({{{"input", times}, {"output", weights}, {"interpolation", "LINEAR"}}});
    animation["channels"] = Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}});
    doc["animations"] = Json::array({animation});
    return glb.bytes();
}

std::vector<std::string> write_morph_obj_frames(const SurfaceMap& map, int frames, const std::string& path_prefix) {
    if (frames < 2 || frames > 10000)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "morph frames must be in [2, 10000], got " + std::to_string(frames));
    const std::vector<Vec3> image = map.image_positions();
    Mesh frame = map.source();
    frame.corner_attributes.remove(kChannelNormal);  // the source's normals do not fit the moved frames
    frame.vertex_attributes.remove(kChannelNormal);
    std::vector<std::string> paths;
    for (int i = 0; i < frames; ++i) {
        const double t = double(i) / double(frames - 1);
        for (size_t v = 0; v < image.size(); ++v) frame.positions[v] = (1.0 - t) * map.source().positions[v] + t * image[v];
        char suffix[32];
        std::snprintf(suffix, sizeof suffix, "_%03d.obj", i);
        paths.push_back(path_prefix + suffix);
        io::save_mesh(frame, paths.back());
    }
    return paths;
}

}  // namespace smap::apps
