#include "io/gltf_builder.h"

#include "core/error.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace smap::io {

namespace {

using Json = GltfBuilder::Json;

constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;

const char* type_name(int components) {
    switch (components) {
        case 1: return "SCALAR";
        case 2: return "VEC2";
        case 3: return "VEC3";
        case 4: return "VEC4";
    }
    fail(SMAP_ERROR_INTERNAL, "glTF writer: unsupported component count " + std::to_string(components));
}

std::string base64(const uint8_t* data, size_t size) {
    static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((size + 2) / 3 * 4);
    for (size_t i = 0; i < size; i += 3) {
        const uint32_t b0 = data[i], b1 = i + 1 < size ? data[i + 1] : 0, b2 = i + 2 < size ? data[i + 2] : 0;
        const uint32_t triple = b0 << 16 | b1 << 8 | b2;
        out += kAlphabet[(triple >> 18) & 63];
        out += kAlphabet[(triple >> 12) & 63];
        out += i + 1 < size ? kAlphabet[(triple >> 6) & 63] : '=';
        out += i + 2 < size ? kAlphabet[triple & 63] : '=';
    }
    return out;
}

Json& array_member(Json& document, const char* name) {
    Json& member = document[name];
    if (member.is_null()) member = Json::array();
    return member;
}

void append_u32(std::vector<uint8_t>& out, uint32_t x) {
    for (int k = 0; k < 4; ++k) out.push_back(uint8_t(x >> (8 * k)));
}

}  // namespace

int GltfBuilder::add_view(const void* data, size_t size, int target) {
    while (buffer_.size() % 4 != 0) buffer_.push_back(0);
    const size_t offset = buffer_.size();
    buffer_.resize(offset + size);
    if (size > 0) std::memcpy(buffer_.data() + offset, data, size);
    Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (target != 0) view["target"] = target;
    Json& views = array_member(document_, "bufferViews");
    views.push_back(view);
    return int(views.size()) - 1;
}

int GltfBuilder::add_float_accessor(const std::vector<float>& values, int components, bool bounds, int target) {
    const size_t count = values.size() / size_t(components);
    Json accessor;
    accessor["bufferView"] = add_view(values.data(), values.size() * sizeof(float), target);
    accessor["componentType"] = kFloat;
    accessor["count"] = count;
    accessor["type"] = type_name(components);
    if (bounds) {
        std::vector<float> lo(size_t(components), std::numeric_limits<float>::max());
        std::vector<float> hi(size_t(components), std::numeric_limits<float>::lowest());
        for (size_t i = 0; i < count; ++i)
            for (int k = 0; k < components; ++k) {
                lo[size_t(k)] = std::min(lo[size_t(k)], values[i * size_t(components) + size_t(k)]);
                hi[size_t(k)] = std::max(hi[size_t(k)], values[i * size_t(components) + size_t(k)]);
            }
        accessor["min"] = lo;
        accessor["max"] = hi;
    }
    Json& accessors = array_member(document_, "accessors");
    accessors.push_back(accessor);
    return int(accessors.size()) - 1;
}

int GltfBuilder::add_index_accessor(const std::vector<uint32_t>& indices, uint32_t vertex_count) {
    Json accessor;
    if (vertex_count <= 65535) {
        const std::vector<uint16_t> small(indices.begin(), indices.end());
        accessor["bufferView"] = add_view(small.data(), small.size() * sizeof(uint16_t), kElementArrayBuffer);
        accessor["componentType"] = kUnsignedShort;
    } else {
        accessor["bufferView"] = add_view(indices.data(), indices.size() * sizeof(uint32_t), kElementArrayBuffer);
        accessor["componentType"] = kUnsignedInt;
    }
    accessor["count"] = indices.size();
    accessor["type"] = "SCALAR";
    Json& accessors = array_member(document_, "accessors");
    accessors.push_back(accessor);
    return int(accessors.size()) - 1;
}

int GltfBuilder::add_texture(const std::vector<uint8_t>& encoded, const std::string& mime_type, int wrap_s,
                             int wrap_t) {
    Json image;
    if (binary_) {
        image["bufferView"] = add_view(encoded.data(), encoded.size());
        image["mimeType"] = mime_type;
    } else {
        image["uri"] = "data:" + mime_type + ";base64," + base64(encoded.data(), encoded.size());
    }
    // One member at a time: adding a member to the ordered document moves the others.
    array_member(document_, "images").push_back(image);
    const int source = int(document_["images"].size()) - 1;
    array_member(document_, "samplers")
        .push_back({{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", wrap_s}, {"wrapT", wrap_t}});
    const int sampler = int(document_["samplers"].size()) - 1;
    array_member(document_, "textures").push_back({{"sampler", sampler}, {"source", source}});
    return int(document_["textures"].size()) - 1;
}

std::vector<uint8_t> GltfBuilder::bytes() {
    while (buffer_.size() % 4 != 0) buffer_.push_back(0);
    if (!buffer_.empty()) {
        Json buffer = {{"byteLength", buffer_.size()}};
        if (!binary_) buffer["uri"] = "data:application/octet-stream;base64," + base64(buffer_.data(), buffer_.size());
        document_["buffers"] = Json::array({buffer});
    }
    // Names come from other files and may not be UTF-8, which JSON requires: bad bytes are replaced.
    std::string json = document_.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (!binary_) return std::vector<uint8_t>(json.begin(), json.end());

    // GLB: 12-byte header, JSON chunk padded with spaces, BIN chunk (already aligned).
    while (json.size() % 4 != 0) json.push_back(' ');
    const size_t total = 12 + 8 + json.size() + (buffer_.empty() ? 0 : 8 + buffer_.size());
    if (total > std::numeric_limits<uint32_t>::max()) fail(SMAP_ERROR_INVALID_ARGUMENT, "too large for a GLB file (4 GiB limit)");
    std::vector<uint8_t> out;
    out.reserve(total);
    append_u32(out, 0x46546C67u);  // "glTF"
    append_u32(out, 2);
    append_u32(out, uint32_t(total));
    append_u32(out, uint32_t(json.size()));
    append_u32(out, 0x4E4F534Au);  // "JSON"
    out.insert(out.end(), json.begin(), json.end());
    if (!buffer_.empty()) {
        append_u32(out, uint32_t(buffer_.size()));
        append_u32(out, 0x004E4942u);  // "BIN\0"
        out.insert(out.end(), buffer_.begin(), buffer_.end());
    }
    return out;
}

}  // namespace smap::io
