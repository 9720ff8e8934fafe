// glTF 2.0 reading (.gltf with external or data-URI buffers, and .glb) through tinygltf.
//
// tinygltf parses the JSON and resolves buffers; it is built here without stb (image.cpp owns
// the only stb implementation) and without its file-system code: our callbacks read external
// files relative to the .gltf file only when loading from a path, and keep images encoded.
// tinygltf trusts some offsets in the file, so the GLB container, image buffer views and every
// accessor are bounds-checked here before any byte is read.
//
// The mesh is every TRIANGLES primitive of every node of the default scene, with node
// transforms applied (normals by the inverse transpose, and winding reversed under a mirroring
// transform so faces keep facing out). glTF duplicates vertices at texture seams; vertices with
// equal transformed positions are welded (weld_coincident_vertices, mesh/repair.h), in order of
// first appearance, so the topology is the surface's, except where welding would make the
// surface non-manifold (distinct sheets that touch): those stay apart, and the LoadReport says
// where. TEXCOORD_0, NORMAL and COLOR_0 become corner channels that keep the seams.
//
// Scenes from modelling tools carry more than one surface can: as viewers do, triangle strips
// and fans are read as their triangles, primitives that draw points or lines (outlines, guides)
// are skipped, and the mesh keeps one texture, the base-color texture (with its sampler's wrap modes) of the first triangle
// primitive whose material has one. Everything skipped or left out is a warning in the
// LoadReport, which also counts the primitives and nodes that were merged.
#include "core/error.h"
#include "io/formats.h"
#include "io/image.h"
#include "mesh/repair.h"

#include <Eigen/Dense>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>  // tinygltf uses std::ofstream even with TINYGLTF_NO_FS
#include <limits>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace smap::io::detail {

namespace {

using Matrix4 = Eigen::Matrix4d;

[[noreturn]] void gltf_fail(smap_status status, const std::string& message) { fail(status, "glTF: " + message); }

// --- GLB container ----------------------------------------------------------------------------

uint32_t read_u32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// Checks the GLB header and chunk table; returns the declared total length.
size_t checked_glb_length(const uint8_t* data, size_t size) {
    if (size < 12) fail(SMAP_ERROR_TRUNCATED, "GLB ends inside its 12-byte header (" + std::to_string(size) + " bytes)");
    if (std::memcmp(data, "glTF", 4) != 0) fail(SMAP_ERROR_PARSE, "not a GLB file (no 'glTF' magic)");
    const uint32_t version = read_u32(data + 4);
    if (version != 2) fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "GLB version " + std::to_string(version) + " (only 2 is supported)");
    const uint64_t length = read_u32(data + 8);
    if (length > size)
        fail(SMAP_ERROR_TRUNCATED, "GLB header declares " + std::to_string(length) + " bytes but the data has " +
                                       std::to_string(size));
    if (length < 20) fail(SMAP_ERROR_PARSE, "GLB declares " + std::to_string(length) + " bytes, too few for a JSON chunk");
    uint64_t offset = 12;
    for (int chunk = 0; offset < length; ++chunk) {
        if (offset + 8 > length) fail(SMAP_ERROR_PARSE, "GLB chunk " + std::to_string(chunk) + " header exceeds the file length");
        const uint64_t chunk_length = read_u32(data + offset);
        const uint32_t type = read_u32(data + offset + 4);
        if (chunk == 0 && type != 0x4E4F534Au) fail(SMAP_ERROR_PARSE, "GLB's first chunk is not JSON");
        if (offset + 8 + chunk_length > length)
            fail(SMAP_ERROR_PARSE, "GLB chunk " + std::to_string(chunk) + " of " + std::to_string(chunk_length) +
                                       " bytes exceeds the declared length " + std::to_string(length));
        offset += 8 + chunk_length;
        // tinygltf reads only the JSON chunk and one BIN chunk after it.
        if (chunk == 1) break;
    }
    return size_t(length);
}

// tinygltf converts "extras" and "extensions" recursively, so deeply nested JSON would
// overflow the stack (found by fuzz_gltf). Real glTF nests a handful of levels.
constexpr int kMaxJsonDepth = 128;

void check_json_depth(const uint8_t* json, size_t size) {
    int depth = 0;
    bool in_string = false;
    for (size_t i = 0; i < size; ++i) {
        const uint8_t c = json[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "glTF JSON nests deeper than " + std::to_string(kMaxJsonDepth) +
                                                        " levels (at byte " + std::to_string(i) + ")");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

// --- tinygltf callbacks -------------------------------------------------------------------------

struct FileState {
    const FileContext* context = nullptr;
    smap_status status = SMAP_OK;  // first failure of an external file, reported instead of tinygltf's text
    std::string message;

    void record(smap_status s, const std::string& m) {
        if (status != SMAP_OK) return;
        status = s;
        message = m;
    }
};

bool file_exists(const std::string& path, void* user) {
    auto* state = static_cast<FileState*>(user);
    if (!state->context->from_path) {
        state->record(SMAP_ERROR_UNSUPPORTED_FORMAT, "the file refers to external data '" + path +
                                                         "', which cannot be resolved when loading from memory "
                                                         "(embed it in a .glb or data URI, or load from a path)");
        return false;
    }
    // tinygltf also tries the current directory; only the .gltf file's own directory counts.
    const std::string& directory = state->context->directory;
    if (!directory.empty() && path.compare(0, directory.size(), directory) != 0) return false;
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) {
        state->record(SMAP_ERROR_IO, "cannot open '" + path + "': " + std::strerror(errno));
        return false;
    }
    std::fclose(file);
    return true;
}

std::string expand_file_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* state = static_cast<FileState*>(user);
    if (!state->context->from_path) return false;
    try {
        *out = read_file(path);
        return true;
    } catch (const Error& e) {
        state->record(e.status(), e.what());
        if (err) *err = e.what();
        return false;
    }
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err = "writing is not done through tinygltf";
    return false;
}

struct ImageState {
    const tinygltf::Model* model = nullptr;
};

// Keeps the encoded bytes; decoding happens later, for the one image we use.
bool keep_encoded_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                        const unsigned char* bytes, int size, void* user) {
    const auto* state = static_cast<const ImageState*>(user);
    if (image->bufferView >= 0) {
        // tinygltf forms the pointer from the buffer view without checking it against the buffer.
        const tinygltf::Model& model = *state->model;
        const auto& view = model.bufferViews[size_t(image->bufferView)];
        const auto& buffer = model.buffers[size_t(view.buffer)];
        if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset) {
            if (err) *err += "image " + std::to_string(index) + ": its buffer view exceeds the buffer\n";
            return false;
        }
    }
    if (size < 0) return false;
    image->image.assign(bytes, bytes + size);
    if (image->mimeType.empty()) image->mimeType = sniff_image_mime_type(bytes, size_t(size));
    return true;
}

// --- accessors ----------------------------------------------------------------------------------

size_t component_size(int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

int component_count(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        default: return 0;
    }
}

// A bounds-checked view of an accessor's elements. Elements of an accessor without a buffer
// view are zeros (glTF 2.0 section 3.6.2.1).
struct AccessorView {
    const uint8_t* data = nullptr;  // null: all zeros
    size_t stride = 0;
    size_t count = 0;
    int components = 0;
    int component_type = 0;
    bool normalized = false;

    double component(size_t element, int k) const {
        if (!data) return 0.0;
        const uint8_t* p = data + element * stride + size_t(k) * component_size(component_type);
        switch (component_type) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return double(v); }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : double(p[0]);
            case TINYGLTF_COMPONENT_TYPE_BYTE: { const double v = double(int8_t(p[0])); return normalized ? std::max(v / 127.0, -1.0) : v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : double(v); }
            case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : double(v); }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return double(v); }
            case TINYGLTF_COMPONENT_TYPE_INT: { int32_t v; std::memcpy(&v, p, 4); return double(v); }
            default: return 0.0;
        }
    }
    uint32_t index(size_t element) const {
        if (!data) return 0;
        const uint8_t* p = data + element * stride;
        switch (component_type) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return v; }
            default: { uint32_t v; std::memcpy(&v, p, 4); return v; }
        }
    }
};

const char* component_type_name(int t) {
    switch (t) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        default: return "an unknown component type";
    }
}

// `what` names the accessor's use ("mesh 0 primitive 1 POSITION"); the allowed layouts follow
// the glTF specification's table for that attribute.
AccessorView view_accessor(const tinygltf::Model& model, int index, const std::string& what,
                           std::initializer_list<int> allowed_components, std::initializer_list<int> allowed_types,
                           bool need_normalized_integers) {
    if (index < 0 || size_t(index) >= model.accessors.size())
        gltf_fail(SMAP_ERROR_PARSE, what + " refers to accessor " + std::to_string(index) + " of " +
                                        std::to_string(model.accessors.size()));
    const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
    const std::string name = what + " (accessor " + std::to_string(index) + ")";
    if (accessor.sparse.isSparse) gltf_fail(SMAP_ERROR_UNSUPPORTED_FORMAT, name + " is sparse, which is not supported");
    AccessorView view;
    view.components = component_count(accessor.type);
    view.component_type = accessor.componentType;
    view.normalized = accessor.normalized;
    view.count = accessor.count;
    if (std::find(allowed_components.begin(), allowed_components.end(), view.components) == allowed_components.end())
        gltf_fail(SMAP_ERROR_UNSUPPORTED_FORMAT, name + " has an unsupported element type");
    if (std::find(allowed_types.begin(), allowed_types.end(), accessor.componentType) == allowed_types.end())
        gltf_fail(SMAP_ERROR_UNSUPPORTED_FORMAT, name + " has unsupported component type " +
                                                     component_type_name(accessor.componentType));
    if (need_normalized_integers && accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !accessor.normalized)
        gltf_fail(SMAP_ERROR_UNSUPPORTED_FORMAT, name + " has integer components that are not normalized");
    if (accessor.bufferView < 0) return view;
    if (size_t(accessor.bufferView) >= model.bufferViews.size())
        gltf_fail(SMAP_ERROR_PARSE, name + " refers to buffer view " + std::to_string(accessor.bufferView) + " of " +
                                        std::to_string(model.bufferViews.size()));
    const tinygltf::BufferView& bv = model.bufferViews[size_t(accessor.bufferView)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= model.buffers.size())
        gltf_fail(SMAP_ERROR_PARSE, "buffer view " + std::to_string(accessor.bufferView) + " refers to buffer " +
                                        std::to_string(bv.buffer) + " of " + std::to_string(model.buffers.size()));
    const tinygltf::Buffer& buffer = model.buffers[size_t(bv.buffer)];
    if (bv.byteOffset > buffer.data.size() || bv.byteLength > buffer.data.size() - bv.byteOffset)
        gltf_fail(SMAP_ERROR_PARSE, "buffer view " + std::to_string(accessor.bufferView) + " (offset " +
                                        std::to_string(bv.byteOffset) + ", " + std::to_string(bv.byteLength) +
                                        " bytes) exceeds buffer " + std::to_string(bv.buffer) + " of " +
                                        std::to_string(buffer.data.size()) + " bytes");
    const size_t element_size = component_size(accessor.componentType) * size_t(view.components);
    view.stride = bv.byteStride ? bv.byteStride : element_size;
    if (view.stride < element_size)
        gltf_fail(SMAP_ERROR_PARSE, name + ": byteStride " + std::to_string(bv.byteStride) + " is smaller than its " +
                                        std::to_string(element_size) + "-byte elements");
    if (accessor.count > 0) {
        const size_t available = bv.byteLength;
        const bool fits = accessor.byteOffset <= available && element_size <= available - accessor.byteOffset &&
                          (accessor.count - 1) <= (available - accessor.byteOffset - element_size) / view.stride;
        if (!fits)
            gltf_fail(SMAP_ERROR_PARSE, name + ": " + std::to_string(accessor.count) + " elements from offset " +
                                            std::to_string(accessor.byteOffset) + " exceed buffer view " +
                                            std::to_string(accessor.bufferView) + " of " + std::to_string(available) +
                                            " bytes");
    }
    view.data = buffer.data.data() + bv.byteOffset + accessor.byteOffset;
    return view;
}

// --- scene traversal ----------------------------------------------------------------------------

Matrix4 local_transform(const tinygltf::Node& node, int index) {
    const std::string name = "node " + std::to_string(index);
    Matrix4 m = Matrix4::Identity();
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) gltf_fail(SMAP_ERROR_PARSE, name + " has a matrix of " + std::to_string(node.matrix.size()) + " values");
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[size_t(4 * c + r)];  // column-major
        return m;
    }
    if (!node.translation.empty() && node.translation.size() != 3)
        gltf_fail(SMAP_ERROR_PARSE, name + " has a translation of " + std::to_string(node.translation.size()) + " values");
    if (!node.rotation.empty() && node.rotation.size() != 4)
        gltf_fail(SMAP_ERROR_PARSE, name + " has a rotation of " + std::to_string(node.rotation.size()) + " values");
    if (!node.scale.empty() && node.scale.size() != 3)
        gltf_fail(SMAP_ERROR_PARSE, name + " has a scale of " + std::to_string(node.scale.size()) + " values");
    Eigen::Matrix3d rs = Eigen::Matrix3d::Identity();
    if (!node.rotation.empty()) {
        Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        if (!(q.norm() > 0.0)) gltf_fail(SMAP_ERROR_PARSE, name + " has a zero rotation quaternion");
        rs = q.normalized().toRotationMatrix();
    }
    if (!node.scale.empty()) rs = rs * Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]).asDiagonal();
    m.topLeftCorner<3, 3>() = rs;
    if (!node.translation.empty()) m.topRightCorner<3, 1>() = Vec3(node.translation[0], node.translation[1], node.translation[2]);
    return m;
}

struct Instance {
    int mesh;
    Matrix4 transform;
};

std::vector<Instance> scene_instances(const tinygltf::Model& model) {
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (size_t(scene) >= model.scenes.size())
            gltf_fail(SMAP_ERROR_PARSE, "default scene " + std::to_string(scene) + " of " + std::to_string(model.scenes.size()));
        roots = model.scenes[size_t(scene)].nodes;
    } else {
        // No scene: every node that is nobody's child is a root.
        std::vector<char> is_child(model.nodes.size(), 0);
        for (const auto& node : model.nodes)
            for (int child : node.children)
                if (child >= 0 && size_t(child) < model.nodes.size()) is_child[size_t(child)] = 1;
        for (size_t n = 0; n < model.nodes.size(); ++n)
            if (!is_child[n]) roots.push_back(int(n));
    }
    std::vector<Instance> instances;
    std::vector<char> visited(model.nodes.size(), 0);
    std::vector<std::pair<int, Matrix4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, Matrix4::Identity());
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        if (index < 0 || size_t(index) >= model.nodes.size())
            gltf_fail(SMAP_ERROR_PARSE, "the scene refers to node " + std::to_string(index) + " of " +
                                            std::to_string(model.nodes.size()));
        // glTF nodes form disjoint trees; a node reached twice is a cycle or a shared child.
        if (visited[size_t(index)])
            gltf_fail(SMAP_ERROR_PARSE, "node " + std::to_string(index) + " is reached twice in the scene hierarchy");
        visited[size_t(index)] = 1;
        const tinygltf::Node& node = model.nodes[size_t(index)];
        const Matrix4 transform = parent * local_transform(node, index);
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model.meshes.size())
                gltf_fail(SMAP_ERROR_PARSE, "node " + std::to_string(index) + " refers to mesh " + std::to_string(node.mesh) +
                                                " of " + std::to_string(model.meshes.size()));
            instances.push_back({node.mesh, transform});
        }
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.emplace_back(*it, transform);
    }
    return instances;
}

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS: return "POINTS";
        case TINYGLTF_MODE_LINE: return "LINES";
        case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
        default: return "unknown";
    }
}

int attribute(const tinygltf::Primitive& primitive, const char* name) {
    const auto it = primitive.attributes.find(name);
    return it == primitive.attributes.end() ? -1 : it->second;
}

std::shared_ptr<const Image> base_color_texture(const tinygltf::Model& model, int material_index, const FileState& files) {
    if (material_index < 0) return nullptr;
    if (size_t(material_index) >= model.materials.size())
        gltf_fail(SMAP_ERROR_PARSE, "a primitive refers to material " + std::to_string(material_index) + " of " +
                                        std::to_string(model.materials.size()));
    const int texture = model.materials[size_t(material_index)].pbrMetallicRoughness.baseColorTexture.index;
    if (texture < 0) return nullptr;
    if (size_t(texture) >= model.textures.size())
        gltf_fail(SMAP_ERROR_PARSE, "material " + std::to_string(material_index) + " refers to texture " +
                                        std::to_string(texture) + " of " + std::to_string(model.textures.size()));
    const int source = model.textures[size_t(texture)].source;
    if (source < 0) return nullptr;  // e.g. only an extension (KTX2, WebP) provides the image
    if (size_t(source) >= model.images.size())
        gltf_fail(SMAP_ERROR_PARSE, "texture " + std::to_string(texture) + " refers to image " + std::to_string(source) +
                                        " of " + std::to_string(model.images.size()));
    const tinygltf::Image& image = model.images[size_t(source)];
    if (image.image.empty()) {
        // An external image: from a path it must be readable; from memory it cannot be resolved
        // and the mesh comes without its texture (like OBJ material libraries from memory).
        if (files.context->from_path)
            gltf_fail(files.status != SMAP_OK ? files.status : SMAP_ERROR_IO,
                      "base-color image '" + image.uri + "' cannot be read" +
                          (files.message.empty() ? std::string() : ": " + files.message));
        return nullptr;
    }
    try {
        return std::make_shared<const Image>(decode_image(image.image));
    } catch (const Error& e) {
        gltf_fail(e.status(), "base-color image " + std::to_string(source) + ": " + e.what());
    }
}

// --- loading ------------------------------------------------------------------------------------

// The byte count to parse: a GLB's declared length, once its container and JSON nesting are checked.
size_t checked_input_size(const uint8_t* data, size_t size, bool binary) {
    if (size == 0) fail(SMAP_ERROR_EMPTY_MESH, std::string(binary ? "GLB" : "glTF") + " data is empty");
    if (binary) {
        size = checked_glb_length(data, size);
        check_json_depth(data + 20, read_u32(data + 12));
    } else {
        check_json_depth(data, size);
    }
    if (size > std::numeric_limits<unsigned int>::max())
        fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "glTF files of 4 GiB or more are not supported");
    return size;
}

// A failure of an external file is reported as itself, not as tinygltf's text about it.
[[noreturn]] void fail_parse(const FileState& files, const std::string& err) {
    if (files.status != SMAP_OK) gltf_fail(files.status, files.message);
    std::string message = err.substr(0, err.find('\n'));
    if (message.empty()) message = "malformed file";
    const bool truncated = err.find("unexpected end of input") != std::string::npos;
    gltf_fail(truncated ? SMAP_ERROR_TRUNCATED : SMAP_ERROR_PARSE, message);
}

void check_required_extensions(const tinygltf::Model& model) {
    if (model.extensionsRequired.empty()) return;
    std::string names;
    for (const auto& e : model.extensionsRequired) names += (names.empty() ? "" : ", ") + e;
    gltf_fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "the file requires extensions smap does not support: " + names);
}

// `files` keeps what the callbacks learnt, which the base-color texture needs later.
void parse_model(tinygltf::Model& model, const uint8_t* data, size_t size, bool binary, FileState& files) {
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(tinygltf::FsCallbacks{&file_exists, &expand_file_path, &read_whole_file, &refuse_write, &files});
    ImageState images{&model};
    loader.SetImageLoader(&keep_encoded_image, &images);
    const std::string& directory = files.context->directory;
    std::string err, warn;
    bool ok = false;
    try {
        ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(size), directory,
                                                  tinygltf::REQUIRE_VERSION)
                    : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(data),
                                                 unsigned(size), directory, tinygltf::REQUIRE_VERSION);
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        // tinygltf lets some std::vector::at and JSON conversion errors escape on malformed input.
        gltf_fail(SMAP_ERROR_PARSE, std::string("malformed file (") + e.what() + ")");
    }
    if (!ok) fail_parse(files, err);
    check_required_extensions(model);
}

// What the scene's primitives carry, gathered before any is read so that each channel is made once.
struct SceneChannels {
    bool uv = false;
    bool normal = false;
    int color_dimension = 0;
    size_t expected_vertices = 0;  // bounded by the file size, as a reservation
};

int mode_of(const tinygltf::Primitive& primitive) {
    return primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
}

// Triangle lists, strips and fans make faces; points and lines do not.
bool is_triangles(const tinygltf::Primitive& primitive) {
    const int mode = mode_of(primitive);
    return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
           mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

SceneChannels scene_channels(const tinygltf::Model& model, const std::vector<Instance>& instances, size_t size) {
    SceneChannels channels;
    for (const Instance& instance : instances)
        for (const auto& primitive : model.meshes[size_t(instance.mesh)].primitives) {
            if (!is_triangles(primitive)) continue;
            channels.uv = channels.uv || attribute(primitive, "TEXCOORD_0") >= 0;
            channels.normal = channels.normal || attribute(primitive, "NORMAL") >= 0;
            const int color = attribute(primitive, "COLOR_0");
            if (color >= 0 && size_t(color) < model.accessors.size())
                channels.color_dimension = std::max(channels.color_dimension,
                                                    component_count(model.accessors[size_t(color)].type) == 4 ? 4 : 3);
            const int position = attribute(primitive, "POSITION");
            if (position >= 0 && size_t(position) < model.accessors.size())
                channels.expected_vertices += std::min<size_t>(model.accessors[size_t(position)].count, size);
        }
    return channels;
}

// An instance's transform, with what it does to normals and to the winding of faces.
struct Placement {
    Matrix4 transform;
    Eigen::Matrix3d normal_matrix;  // the inverse transpose of the linear part
    bool mirrored = false;
};

Placement placement_of(const Matrix4& transform) {
    const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3>();
    return {transform, linear.inverse().transpose(), linear.determinant() < 0.0};
}

// The vertex attributes of one primitive; an attribute it lacks has no components.
struct PrimitiveViews {
    AccessorView positions, uv, normal, color;
};

// A primitive's corners: through its index accessor, or its vertices in order; a list of
// triangles, or a strip or fan read as the specification orders its triangles' corners.
struct PrimitiveCorners {
    bool indexed = false;
    AccessorView indices;
    size_t count = 0;
    int mode = TINYGLTF_MODE_TRIANGLES;

    size_t vertex(size_t corner) const { return indexed ? size_t(indices.index(corner)) : corner; }
    size_t triangle_count() const {
        if (mode == TINYGLTF_MODE_TRIANGLES) return count / 3;
        return count >= 3 ? count - 2 : 0;
    }
    // Position in the index stream of corner k of triangle t.
    size_t stream_position(size_t t, int k) const {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            // {v_t, v_t+1, v_t+2} for even t, {v_t+1, v_t, v_t+2} for odd t: every face keeps the winding.
            const size_t odd = t % 2;
            return t + (k == 0 ? odd : k == 1 ? 1 - odd : 2);
        }
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) return k == 2 ? 0 : t + 1 + size_t(k);
        return 3 * t + size_t(k);
    }
};

// Gathers every primitive of the scene's instances into one mesh with per-corner channels.
class SceneMeshBuilder {
public:
    SceneMeshBuilder(const tinygltf::Model& model, const SceneChannels& channels, size_t size)
        : model_(model), channels_(channels) {
        mesh_.positions.reserve(
            std::min(channels.expected_vertices, size / 12 + 16));  // grows if instancing needs more
    }

    void add_instance(const Instance& instance);
    Mesh finish();
    // Primitives that are not triangles, named with their mode; and how many were read.
    const std::vector<std::string>& skipped() const { return skipped_; }
    int merged_primitives() const { return merged_primitives_; }

private:
    void add_primitive(const tinygltf::Primitive& primitive, const std::string& name, const Placement& placement);
    PrimitiveViews view_attributes(const tinygltf::Primitive& primitive, const std::string& name) const;
    void add_vertices(const AccessorView& positions, const Matrix4& transform);
    PrimitiveCorners view_corners(const tinygltf::Primitive& primitive, const std::string& name,
                                  size_t vertex_count) const;
    void add_triangles(const std::string& name, const PrimitiveViews& views, const PrimitiveCorners& corners,
                       const Placement& placement);
    void add_corner_channels(size_t v, const PrimitiveViews& views, const Eigen::Matrix3d& normal_matrix);

    const tinygltf::Model& model_;
    const SceneChannels channels_;
    Mesh mesh_;
    std::vector<float> uvs_, normals_, colors_;  // per corner
    std::vector<int> remap_;                     // the current primitive's vertices in mesh_
    std::vector<std::string> skipped_;
    int merged_primitives_ = 0;
};

void SceneMeshBuilder::add_instance(const Instance& instance) {
    const tinygltf::Mesh& source = model_.meshes[size_t(instance.mesh)];
    if (mesh_.name.empty()) mesh_.name = source.name;
    const Placement placement = placement_of(instance.transform);
    for (size_t p = 0; p < source.primitives.size(); ++p)
        add_primitive(source.primitives[p], "mesh " + std::to_string(instance.mesh) + " primitive " + std::to_string(p),
                      placement);
}

void SceneMeshBuilder::add_primitive(const tinygltf::Primitive& primitive, const std::string& name,
                                     const Placement& placement) {
    if (!is_triangles(primitive)) {
        skipped_.push_back(name + " (mode " + std::to_string(primitive.mode) + ", " + mode_name(primitive.mode) + ")");
        return;
    }
    ++merged_primitives_;
    const PrimitiveViews views = view_attributes(primitive, name);
    add_vertices(views.positions, placement.transform);
    add_triangles(name, views, view_corners(primitive, name, views.positions.count), placement);
}

PrimitiveViews SceneMeshBuilder::view_attributes(const tinygltf::Primitive& primitive, const std::string& name) const {
    const int position_index = attribute(primitive, "POSITION");
    if (position_index < 0) gltf_fail(SMAP_ERROR_PARSE, name + " has no POSITION attribute");
    PrimitiveViews views;
    views.positions =
        view_accessor(model_, position_index, name + " POSITION", {3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false);
    // Without a buffer view every position is zero; such a count is not backed by data.
    if (!views.positions.data && views.positions.count > 0)
        gltf_fail(SMAP_ERROR_PARSE, name + " POSITION has no buffer view");
    const std::initializer_list<int> unorm_types = {
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
    const int uv_index = attribute(primitive, "TEXCOORD_0");
    const int normal_index = attribute(primitive, "NORMAL");
    const int color_index = attribute(primitive, "COLOR_0");
    if (uv_index >= 0) views.uv = view_accessor(model_, uv_index, name + " TEXCOORD_0", {2}, unorm_types, true);
    if (normal_index >= 0)
        views.normal =
            view_accessor(model_, normal_index, name + " NORMAL", {3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false);
    if (color_index >= 0)
        views.color = view_accessor(model_, color_index, name + " COLOR_0", {3, 4}, unorm_types, true);
    for (const auto* view : {&views.uv, &views.normal, &views.color})
        if (view->components > 0 && view->count != views.positions.count)
            gltf_fail(SMAP_ERROR_PARSE, name + " has " + std::to_string(view->count) + " values of an attribute but " +
                                            std::to_string(views.positions.count) + " positions");
    return views;
}

// The primitive's vertices as the file lists them; welding happens once the scene is complete.
void SceneMeshBuilder::add_vertices(const AccessorView& positions, const Matrix4& transform) {
    if (positions.count > size_t(INT32_MAX) - mesh_.positions.size())
        gltf_fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "the scene has more vertices than 32-bit indices can address");
    remap_.resize(positions.count);
    for (size_t i = 0; i < positions.count; ++i) {
        const Eigen::Vector4d local(positions.component(i, 0), positions.component(i, 1), positions.component(i, 2),
                                    1.0);
        remap_[i] = int(mesh_.positions.size());
        mesh_.positions.push_back((transform * local).head<3>());
    }
}

PrimitiveCorners SceneMeshBuilder::view_corners(const tinygltf::Primitive& primitive, const std::string& name,
                                                size_t vertex_count) const {
    PrimitiveCorners corners;
    corners.count = vertex_count;
    corners.mode = mode_of(primitive);
    if (primitive.indices >= 0) {
        corners.indexed = true;
        corners.indices = view_accessor(model_, primitive.indices, name + " indices", {1},
                                        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                        false);
        corners.count = corners.indices.count;
        if (!corners.indices.data && corners.count > 0)
            gltf_fail(SMAP_ERROR_PARSE, name + " indices have no buffer view");
    }
    if (corners.mode == TINYGLTF_MODE_TRIANGLES && corners.count % 3 != 0)
        gltf_fail(SMAP_ERROR_PARSE, name + " has " + std::to_string(corners.count) + " corners, not a multiple of 3");
    if (corners.triangle_count() > size_t(INT32_MAX / 3) - mesh_.faces.size())
        gltf_fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "the scene has more triangles than 32-bit corner indices can address");
    return corners;
}

void SceneMeshBuilder::add_triangles(const std::string& name, const PrimitiveViews& views,
                                     const PrimitiveCorners& corners, const Placement& placement) {
    const int order[2][3] = {{0, 1, 2}, {0, 2, 1}};
    const bool listed = corners.mode == TINYGLTF_MODE_TRIANGLES;
    for (size_t t = 0; t < corners.triangle_count(); ++t) {
        size_t corner_vertex[3];
        for (int k = 0; k < 3; ++k) {
            const size_t c = corners.stream_position(t, order[placement.mirrored][k]);
            const size_t v = corners.vertex(c);
            if (v >= views.positions.count)
                gltf_fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, name + " index " + std::to_string(c) + " is " +
                                                             std::to_string(v) + ", but there are " +
                                                             std::to_string(views.positions.count) + " vertices");
            corner_vertex[k] = v;
        }
        // Strips join their runs by repeating an index; those joints are not faces.
        if (!listed && (corner_vertex[0] == corner_vertex[1] || corner_vertex[1] == corner_vertex[2] ||
                        corner_vertex[0] == corner_vertex[2]))
            continue;
        mesh_.faces.push_back({remap_[corner_vertex[0]], remap_[corner_vertex[1]], remap_[corner_vertex[2]]});
        for (size_t v : corner_vertex) add_corner_channels(v, views, placement.normal_matrix);
    }
}

// A primitive without a channel another one has fills it: zero uv and normal, opaque white.
void SceneMeshBuilder::add_corner_channels(size_t v, const PrimitiveViews& views,
                                           const Eigen::Matrix3d& normal_matrix) {
    if (channels_.uv)
        for (int k = 0; k < 2; ++k) uvs_.push_back(views.uv.components ? float(views.uv.component(v, k)) : 0.0f);
    if (channels_.normal) {
        Vec3 n = Vec3::Zero();
        if (views.normal.components) {
            n = normal_matrix *
                Vec3(views.normal.component(v, 0), views.normal.component(v, 1), views.normal.component(v, 2));
            const double length = n.norm();
            if (length > 0.0) n /= length;
        }
        for (int k = 0; k < 3; ++k) normals_.push_back(float(n[k]));
    }
    for (int k = 0; k < channels_.color_dimension; ++k)
        colors_.push_back(k < views.color.components ? float(views.color.component(v, k)) : 1.0f);
}

Mesh SceneMeshBuilder::finish() {
    if (channels_.uv) mesh_.corner_attributes.add(kChannelUV, 2, 0).values = std::move(uvs_);
    if (channels_.normal) mesh_.corner_attributes.add(kChannelNormal, 3, 0).values = std::move(normals_);
    if (channels_.color_dimension > 0)
        mesh_.corner_attributes.add(kChannelColor, channels_.color_dimension, 0).values = std::move(colors_);
    return std::move(mesh_);
}

// The mesh has one texture: that of the first triangle primitive, in scene order, whose material
// has a base-color texture with an image; what that leaves out is said in `warnings`.
std::shared_ptr<const Image> first_base_color_texture(const tinygltf::Model& model,
                                                      const std::vector<Instance>& instances, const FileState& files,
                                                      std::vector<std::string>& warnings) {
    std::shared_ptr<Image> chosen;
    int chosen_texture = -1;
    std::string chosen_name;
    for (const Instance& instance : instances) {
        const auto& primitives = model.meshes[size_t(instance.mesh)].primitives;
        for (size_t p = 0; p < primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = primitives[p];
            if (!is_triangles(primitive) || primitive.material < 0) continue;
            const std::string name = "mesh " + std::to_string(instance.mesh) + " primitive " + std::to_string(p);
            std::shared_ptr<const Image> image = base_color_texture(model, primitive.material, files);
            if (!image) continue;
            const tinygltf::TextureInfo& info =
                model.materials[size_t(primitive.material)].pbrMetallicRoughness.baseColorTexture;
            if (chosen) {
                if (info.index != chosen_texture &&
                    model.textures[size_t(info.index)].source != model.textures[size_t(chosen_texture)].source)
                    warnings.push_back(name + "'s base-color texture (texture " + std::to_string(info.index) +
                                       ") is not used: the surface keeps one texture, " + chosen_name + "'s");
                continue;
            }
            chosen = std::make_shared<Image>(*image);
            chosen_texture = info.index;
            chosen_name = name;
            const int sampler = model.textures[size_t(info.index)].sampler;
            if (sampler >= 0 && size_t(sampler) < model.samplers.size()) {
                const auto known = [](int wrap) {
                    return wrap == Image::kWrapRepeat || wrap == Image::kWrapClampToEdge ||
                           wrap == Image::kWrapMirroredRepeat;
                };
                const tinygltf::Sampler& modes = model.samplers[size_t(sampler)];
                if (known(modes.wrapS) && known(modes.wrapT)) {
                    chosen->wrap_s = modes.wrapS;
                    chosen->wrap_t = modes.wrapT;
                } else {
                    warnings.push_back("sampler " + std::to_string(sampler) + " has an unknown wrap mode (" +
                                       std::to_string(modes.wrapS) + ", " + std::to_string(modes.wrapT) +
                                       "); REPEAT is used");
                }
            }
            if (info.texCoord != 0)
                warnings.push_back(name + "'s base-color texture reads TEXCOORD_" + std::to_string(info.texCoord) +
                                   "; smap reads TEXCOORD_0");
            if (info.extensions.count("KHR_texture_transform"))
                warnings.push_back(name + "'s base-color texture has a KHR_texture_transform, which is ignored");
        }
    }
    return chosen;
}

Mesh welded_with_report(const Mesh& mesh, LoadReport* report) {
    CoincidentWeld welded = weld_coincident_vertices(mesh);
    report->file_vertices = mesh.vertex_count();
    report->welded_vertices = welded.welded_count;
    for (const std::vector<int>& vertices : welded.kept_apart)
        report->kept_apart_positions.push_back(welded.mesh.positions[size_t(vertices[0])]);
    report->kept_apart = std::move(welded.kept_apart);
    return std::move(welded.mesh);
}

}  // namespace

Mesh load_gltf(const uint8_t* data, size_t size, bool binary, const FileContext& context, LoadReport* report) {
    size = checked_input_size(data, size, binary);
    tinygltf::Model model;
    FileState files;
    files.context = &context;
    parse_model(model, data, size, binary, files);
    const std::vector<Instance> instances = scene_instances(model);
    SceneMeshBuilder builder(model, scene_channels(model, instances, size), size);
    for (const Instance& instance : instances) builder.add_instance(instance);
    Mesh mesh = builder.finish();
    if (mesh.faces.empty() && !builder.skipped().empty())
        gltf_fail(SMAP_ERROR_UNSUPPORTED_FORMAT,
                  "the scene has no surface: every primitive draws points or lines (" + builder.skipped().front() +
                      (builder.skipped().size() > 1 ? ", and " + std::to_string(builder.skipped().size() - 1) + " more"
                                                    : "") +
                      "); only TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN make faces");
    for (const std::string& name : builder.skipped())
        report->warnings.push_back(name + " is skipped: it draws points or lines, not a surface");
    mesh.base_color_texture = first_base_color_texture(model, instances, files, report->warnings);
    if (!model.extensionsUsed.empty()) {
        std::string names;
        for (const auto& e : model.extensionsUsed) names += (names.empty() ? "" : ", ") + e;
        report->warnings.push_back("extensions used by the file are ignored: " + names);
    }
    report->nodes = int(instances.size());
    report->primitives = builder.merged_primitives();
    return welded_with_report(mesh, report);
}

}  // namespace smap::io::detail
