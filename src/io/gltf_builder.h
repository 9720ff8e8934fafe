// smap io: the one glTF 2.0 writer. Buffer views in a single buffer (each 4-byte aligned, as
// glTF requires for float and uint32 data), accessors with the min/max bounds the
// specification requires for POSITION and animation inputs, and a base-colour texture; the
// finished document as a .glb (JSON and BIN chunks) or as a .gltf whose buffer and images are
// data URIs. The mesh writer (save_gltf) and the apps' files with morph targets and animations
// (apps/morph.h) are both made with it.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace smap::io {

class GltfBuilder {
public:
    using Json = nlohmann::ordered_json;
    static constexpr int kArrayBuffer = 34962;         // bufferView target of vertex attributes
    static constexpr int kElementArrayBuffer = 34963;  // of indices

    // binary: the document will be a .glb (images as buffer views), else a .gltf (data URIs).
    explicit GltfBuilder(bool binary = true) : binary_(binary) {}

    // Appends bytes as a new buffer view; target 0 for none. Returns the view index.
    int add_view(const void* data, size_t size, int target = 0);
    // A float accessor over values.size() / components elements of `components` (1 "SCALAR",
    // 2 "VEC2", 3 "VEC3", 4 "VEC4") with optional min/max; returns the accessor index.
    int add_float_accessor(const std::vector<float>& values, int components, bool bounds, int target = kArrayBuffer);
    // Triangle indices, as uint16 when every index fits below 65535 (the reserved restart
    // value), else uint32; returns the accessor index.
    int add_index_accessor(const std::vector<uint32_t>& indices, uint32_t vertex_count);
    // An encoded image (PNG or JPEG) as the source of a linearly filtered texture with the
    // sampler's wrap modes (glTF's codes; 10497 is REPEAT); returns the texture index, for a
    // material's baseColorTexture.
    int add_texture(const std::vector<uint8_t>& encoded, const std::string& mime_type, int wrap_s = 10497,
                    int wrap_t = 10497);

    Json& document() { return document_; }
    // The finished file: a .glb, or the .gltf's JSON text, as the constructor chose.
    std::vector<uint8_t> bytes();

private:
    bool binary_;
    Json document_ = Json::object();
    std::vector<uint8_t> buffer_;
};

}  // namespace smap::io
