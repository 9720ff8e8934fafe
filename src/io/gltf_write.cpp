// glTF 2.0 writing of a mesh (.gltf with data URIs, and .glb).
//
// glTF attributes are per vertex, so a vertex whose corners carry different corner data (a
// texture seam, a crease normal) is split: output vertex i < V is original vertex i with the
// data of its first corner in face order, and each further distinct combination is appended
// after the originals. Reading welds bitwise-equal positions back in order of first appearance,
// so a write-read round trip keeps vertex and face order.
//
// Written: POSITION (float, with the exact min/max the specification requires), NORMAL (the
// mesh's, or area-weighted vertex normals when it has none; unit length, as validators demand),
// TEXCOORD_0 and COLOR_0 when present, u16 or u32 indices, and with texture coordinates the
// base-color texture, embedded as a buffer view (GLB) or a data URI (.gltf); the file itself is
// assembled by io/gltf_builder.h. Positions are stored as 32-bit floats, as glTF requires.
// A scene (save_gltf_scene) writes each part so, as its own mesh and node, with one material per
// texture image.
#include "core/error.h"
#include "io/formats.h"
#include "io/gltf_builder.h"
#include "io/io.h"

#include <cmath>
#include <cstring>

namespace smap::io::detail {

namespace {

using Json = GltfBuilder::Json;

// The per-corner data written as vertex attributes, and where each comes from.
struct Layout {
    const Channel* uv = nullptr;  // corner
    const Channel* corner_normal = nullptr;
    const Channel* vertex_normal = nullptr;
    std::vector<Vec3> computed_normals;  // when the mesh has no normals
    const Channel* corner_color = nullptr;
    const Channel* vertex_color = nullptr;
    int color_dimension = 0;

    int uv_offset = -1, normal_offset = 0, color_offset = -1;
    int width = 0;  // floats per corner

    void gather(const Mesh& mesh, size_t corner, float* out) const {
        const size_t v = size_t(mesh.faces[corner / 3][corner % 3]);
        if (uv) std::copy_n(uv->at(corner), 2, out + uv_offset);
        float* n = out + normal_offset;
        if (corner_normal)
            std::copy_n(corner_normal->at(corner), 3, n);
        else if (vertex_normal)
            std::copy_n(vertex_normal->at(v), 3, n);
        else
            for (int k = 0; k < 3; ++k) n[k] = float(computed_normals[v][k]);
        if (corner_color)
            std::copy_n(corner_color->at(corner), color_dimension, out + color_offset);
        else if (vertex_color)
            std::copy_n(vertex_color->at(v), color_dimension, out + color_offset);
    }
};

Layout make_layout(const Mesh& mesh) {
    Layout layout;
    auto usable = [](const Channel* c, int dimension) { return c && c->dimension == dimension ? c : nullptr; };
    layout.uv = usable(mesh.uvs(), 2);
    layout.corner_normal = usable(mesh.corner_attributes.find(kChannelNormal), 3);
    layout.vertex_normal = usable(mesh.vertex_attributes.find(kChannelNormal), 3);
    if (!layout.corner_normal && !layout.vertex_normal) layout.computed_normals = area_weighted_vertex_normals(mesh);
    for (int d : {4, 3}) {
        if (!layout.corner_color) layout.corner_color = usable(mesh.corner_attributes.find(kChannelColor), d);
        if (!layout.vertex_color) layout.vertex_color = usable(mesh.vertex_attributes.find(kChannelColor), d);
    }
    if (layout.corner_color) layout.vertex_color = nullptr;
    if (const Channel* c = layout.corner_color ? layout.corner_color : layout.vertex_color)
        layout.color_dimension = c->dimension;
    int offset = 0;
    if (layout.uv) {
        layout.uv_offset = offset;
        offset += 2;
    }
    layout.normal_offset = offset;
    offset += 3;
    if (layout.color_dimension) {
        layout.color_offset = offset;
        offset += layout.color_dimension;
    }
    layout.width = offset;
    return layout;
}

struct SplitMesh {
    std::vector<int> source;        // original vertex of each output vertex
    std::vector<float> attributes;  // layout.width floats per output vertex
    std::vector<uint32_t> indices;  // per corner
};

SplitMesh split_vertices(const Mesh& mesh, const Layout& layout) {
    const size_t n = mesh.positions.size(), width = size_t(layout.width);
    SplitMesh out;
    out.source.resize(n);
    for (size_t v = 0; v < n; ++v) out.source[v] = int(v);
    out.attributes.assign(n * width, 0.0f);
    out.indices.resize(3 * mesh.faces.size());
    std::vector<char> assigned(n, 0);
    std::vector<int> next_copy(n, -1);  // chain of output vertices made from the same original
    std::vector<float> corner(width);
    for (size_t c = 0; c < out.indices.size(); ++c) {
        const int v = mesh.faces[c / 3][c % 3];
        layout.gather(mesh, c, corner.data());
        if (!assigned[size_t(v)]) {
            assigned[size_t(v)] = 1;
            std::copy(corner.begin(), corner.end(), out.attributes.begin() + std::ptrdiff_t(size_t(v) * width));
            out.indices[c] = uint32_t(v);
            continue;
        }
        int o = v, last = v;
        while (o >= 0 && std::memcmp(&out.attributes[size_t(o) * width], corner.data(), width * sizeof(float)) != 0) {
            last = o;
            o = next_copy[size_t(o)];
        }
        if (o < 0) {
            o = int(out.source.size());
            out.source.push_back(v);
            out.attributes.insert(out.attributes.end(), corner.begin(), corner.end());
            next_copy.push_back(-1);
            next_copy[size_t(last)] = o;
        }
        out.indices[c] = uint32_t(o);
    }
    return out;
}

}  // namespace

namespace {

// The scene's materials: one per texture image (parts that share an image share it).
struct SceneMaterials {
    std::vector<const Image*> images;
    std::vector<int> textures;

    int material_for(GltfBuilder& out, const Mesh& mesh) {
        const Image* image = mesh.base_color_texture.get();
        for (size_t m = 0; m < images.size(); ++m)
            if (images[m] == image) return int(m);
        std::vector<uint8_t> texture;
        std::string mime;
        if (!texture_for_writing(mesh, texture, mime)) return -1;
        images.push_back(image);
        textures.push_back(out.add_texture(texture, mime, image->wrap_s, image->wrap_t));
        return int(images.size()) - 1;
    }

    void write(GltfBuilder& out) const {
        if (textures.empty()) return;
        Json& list = out.document()["materials"];
        list = Json::array();
        for (int texture : textures)
            list.push_back(Json{
                {"pbrMetallicRoughness",
                 {{"baseColorTexture", {{"index", texture}}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}});
    }
};

// One glTF mesh of one primitive: the mesh's vertices split where corner data differ.
Json mesh_primitive(GltfBuilder& out, const Mesh& mesh, SceneMaterials& materials) {
    if (mesh.faces.empty()) fail(SMAP_ERROR_EMPTY_MESH, "cannot write a mesh without faces as glTF");
    const Layout layout = make_layout(mesh);
    const SplitMesh split = split_vertices(mesh, layout);
    const size_t count = split.source.size(), width = size_t(layout.width);

    std::vector<float> positions(3 * count), normals(3 * count), uvs, colors;
    if (layout.uv) uvs.resize(2 * count);
    if (layout.color_dimension) colors.resize(size_t(layout.color_dimension) * count);
    for (size_t o = 0; o < count; ++o) {
        const Vec3& p = mesh.positions[size_t(split.source[o])];
        const float* a = &split.attributes[o * width];
        for (int k = 0; k < 3; ++k) {
            const float x = float(p[k]);
            if (!std::isfinite(x))
                fail(SMAP_ERROR_INVALID_ARGUMENT, "vertex " + std::to_string(split.source[o]) + " has coordinate " +
                                                      std::to_string(p[k]) +
                                                      ", outside the 32-bit float range glTF stores");
            positions[3 * o + size_t(k)] = x;
        }
        Vec3 n(a[layout.normal_offset], a[layout.normal_offset + 1], a[layout.normal_offset + 2]);
        const double length = n.norm();
        n = length > 0.0 && std::isfinite(length) ? Vec3(n / length) : Vec3(0.0, 0.0, 1.0);
        for (int k = 0; k < 3; ++k) normals[3 * o + size_t(k)] = float(n[k]);
        if (layout.uv) std::copy_n(a + layout.uv_offset, 2, &uvs[2 * o]);
        if (layout.color_dimension)
            std::copy_n(a + layout.color_offset, layout.color_dimension, &colors[size_t(layout.color_dimension) * o]);
    }

    Json attributes;
    attributes["POSITION"] = out.add_float_accessor(positions, 3, true);
    attributes["NORMAL"] = out.add_float_accessor(normals, 3, false);
    if (layout.uv) attributes["TEXCOORD_0"] = out.add_float_accessor(uvs, 2, false);
    if (layout.color_dimension) attributes["COLOR_0"] = out.add_float_accessor(colors, layout.color_dimension, false);
    Json primitive = {
        {"attributes", attributes}, {"indices", out.add_index_accessor(split.indices, uint32_t(count))}, {"mode", 4}};
    // A texture needs texture coordinates to be sampled (validators reject it otherwise).
    if (layout.uv) {
        const int material = materials.material_for(out, mesh);
        if (material >= 0) primitive["material"] = material;
    }
    return primitive;
}

// A part's curves as a LINES primitive over the vertices they use, each segment's two ends.
Json line_primitive(GltfBuilder& out, const ScenePart& part) {
    const Mesh& mesh = *part.mesh;
    std::vector<int> index_of(size_t(mesh.vertex_count()), -1);
    std::vector<float> positions, colours;
    std::vector<uint32_t> indices;
    for (const std::array<int, 2>& segment : part.lines)
        for (const int v : segment) {
            if (v < 0 || v >= mesh.vertex_count())
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "a line of the scene ends at vertex " + std::to_string(v) +
                                                        ", outside the mesh's " + std::to_string(mesh.vertex_count()));
            if (index_of[size_t(v)] < 0) {
                index_of[size_t(v)] = int(positions.size() / 3);
                for (int k = 0; k < 3; ++k) {
                    positions.push_back(float(mesh.positions[size_t(v)][k]));
                    colours.push_back(part.line_colour[size_t(k)]);
                }
            }
            indices.push_back(uint32_t(index_of[size_t(v)]));
        }
    Json attributes;
    attributes["POSITION"] = out.add_float_accessor(positions, 3, true);
    attributes["COLOR_0"] = out.add_float_accessor(colours, 3, false);
    return {{"attributes", attributes},
            {"indices", out.add_index_accessor(indices, uint32_t(positions.size() / 3))},
            {"mode", 1}};
}

}  // namespace

}  // namespace smap::io::detail

namespace smap::io {

std::vector<uint8_t> save_gltf_scene(const std::vector<ScenePart>& parts, bool binary) {
    if (parts.empty()) fail(SMAP_ERROR_EMPTY_MESH, "cannot write a glTF scene without meshes");
    GltfBuilder out(binary);
    Json& gltf = out.document();
    gltf["asset"] = {{"version", "2.0"}, {"generator", "smap"}};
    detail::SceneMaterials materials;
    Json meshes = Json::array(), nodes = Json::array(), roots = Json::array();
    for (size_t i = 0; i < parts.size(); ++i) {
        const ScenePart& part = parts[i];
        if (!part.mesh) fail(SMAP_ERROR_INVALID_ARGUMENT, "scene part " + std::to_string(i) + " has no mesh");
        Json mesh_json = Json::object();
        Json node = {{"mesh", i}};
        const std::string& name = part.name.empty() ? part.mesh->name : part.name;
        if (!name.empty()) {
            node["name"] = name;
            mesh_json["name"] = name;
        }
        if (!part.matrix.isIdentity(0.0)) {
            if (!part.matrix.allFinite() || part.matrix.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
                fail(SMAP_ERROR_INVALID_ARGUMENT,
                     "scene part " + std::to_string(i) + "'s matrix is not a finite affine transform");
            Json matrix = Json::array();
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) matrix.push_back(part.matrix(r, c));  // column-major
            node["matrix"] = matrix;
        }
        mesh_json["primitives"] = Json::array({detail::mesh_primitive(out, *part.mesh, materials)});
        if (!part.lines.empty()) mesh_json["primitives"].push_back(detail::line_primitive(out, part));
        meshes.push_back(mesh_json);
        nodes.push_back(node);
        roots.push_back(i);
    }
    materials.write(out);
    gltf["meshes"] = meshes;
    gltf["nodes"] = nodes;
    gltf["scenes"] = Json::array({Json{{"nodes", roots}}});
    gltf["scene"] = 0;
    return out.bytes();
}

}  // namespace smap::io

namespace smap::io::detail {

std::vector<uint8_t> save_gltf(const Mesh& mesh, bool binary) {
    return save_gltf_scene({ScenePart(&mesh, Eigen::Matrix4d::Identity(), {})}, binary);
}

}  // namespace smap::io::detail
