// smap apps: a small builder for glTF 2.0 binary files with features the plain mesh writer of
// io/ does not offer (morph targets, animations).
//
// Buffer views are laid out one after another in the single binary chunk, each aligned to
// 4 bytes (glTF's rule for float and uint32 data); accessors get the min/max bounds the
// specification requires for POSITION and for animation inputs.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace smap::apps {

class GlbBuilder {
public:
    using Json = nlohmann::ordered_json;

    // Appends bytes as a new buffer view; target 0 for none, else 34962 (vertices) or 34963
    // (indices). Returns the view index.
    int add_view(const void* data, size_t size, int target = 0);
    // A float accessor over `count` elements of `components` (1 "SCALAR", 2 "VEC2", 3 "VEC3",
    // 4 "VEC4") with optional min/max; returns the accessor index.
    int add_float_accessor(const std::vector<float>& values, int components, bool bounds, int target = 34962);
    // Triangle indices as uint16 when they fit, else uint32.
    int add_index_accessor(const std::vector<uint32_t>& indices, uint32_t vertex_count);

    Json& document() { return document_; }
    // The finished file.
    std::vector<uint8_t> bytes();

private:
    Json document_ = Json::object();
    std::vector<uint8_t> binary_;
};

}  // namespace smap::apps
