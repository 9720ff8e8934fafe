#include "apps/glb_builder.h"

#include "core/error.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace smap::apps {

namespace {

void append_u32(std::vector<uint8_t>& out, uint32_t x) {
    for (int k = 0; k < 4; ++k) out.push_back(uint8_t(x >> (8 * k)));
}

const char* type_name(int components) {
    switch (components) {
        case 1: return "SCALAR";
        case 2: return "VEC2";
        case 3: return "VEC3";
        case 4: return "VEC4";
    }
    fail(SMAP_ERROR_INTERNAL, "glb builder: unsupported component count " + std::to_string(components));
}

}  // namespace

int GlbBuilder::add_view(const void* data, size_t size, int target) {
    while (binary_.size() % 4 != 0) binary_.push_back(0);
    const size_t offset = binary_.size();
    binary_.resize(offset + size);
    if (size > 0) std::memcpy(binary_.data() + offset, data, size);
    Json view;
    view["buffer"] = 0;
    view["byteOffset"] = offset;
    view["byteLength"] = size;
    if (target != 0) view["target"] = target;
    Json& views = document_["bufferViews"];
    if (views.is_null()) views = Json::array();
    views.push_back(view);
    return int(views.size()) - 1;
}

int GlbBuilder::add_float_accessor(const std::vector<float>& values, int components, bool bounds, int target) {
    const size_t count = values.size() / size_t(components);
    Json accessor;
    accessor["bufferView"] = add_view(values.data(), values.size() * sizeof(float), target);
    accessor["componentType"] = 5126;  // FLOAT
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
    Json& accessors = document_["accessors"];
    if (accessors.is_null()) accessors = Json::array();
    accessors.push_back(accessor);
    return int(accessors.size()) - 1;
}

int GlbBuilder::add_index_accessor(const std::vector<uint32_t>& indices, uint32_t vertex_count) {
    Json accessor;
    if (vertex_count <= 65535) {
        std::vector<uint16_t> small(indices.begin(), indices.end());
        accessor["bufferView"] = add_view(small.data(), small.size() * sizeof(uint16_t), 34963);
        accessor["componentType"] = 5123;  // UNSIGNED_SHORT
    } else {
        accessor["bufferView"] = add_view(indices.data(), indices.size() * sizeof(uint32_t), 34963);
        accessor["componentType"] = 5125;  // UNSIGNED_INT
    }
    accessor["count"] = indices.size();
    accessor["type"] = "SCALAR";
    Json& accessors = document_["accessors"];
    if (accessors.is_null()) accessors = Json::array();
    accessors.push_back(accessor);
    return int(accessors.size()) - 1;
}

std::vector<uint8_t> GlbBuilder::bytes() {
    while (binary_.size() % 4 != 0) binary_.push_back(0);
    document_["buffers"] = Json::array({Json{{"byteLength", binary_.size()}}});
    std::string json = document_.dump();
    while (json.size() % 4 != 0) json.push_back(' ');
    const size_t total = 12 + 8 + json.size() + (binary_.empty() ? 0 : 8 + binary_.size());
    if (total > std::numeric_limits<uint32_t>::max()) fail(SMAP_ERROR_INVALID_ARGUMENT, "glb builder: file exceeds 4 GB");
    std::vector<uint8_t> out;
    out.reserve(total);
    append_u32(out, 0x46546C67u);  // "glTF"
    append_u32(out, 2);
    append_u32(out, uint32_t(total));
    append_u32(out, uint32_t(json.size()));
    append_u32(out, 0x4E4F534Au);  // "JSON"
    out.insert(out.end(), json.begin(), json.end());
    if (!binary_.empty()) {
        append_u32(out, uint32_t(binary_.size()));
        append_u32(out, 0x004E4942u);  // "BIN\0"
        out.insert(out.end(), binary_.begin(), binary_.end());
    }
    return out;
}

}  // namespace smap::apps
