// smap mesh: the triangle mesh every module works on.
//
// A Mesh is plain data: positions, triangles, and named float channels on vertices and on
// corners (corner c = 3 * face + k is the k-th corner of a face). Corner channels carry what
// may be discontinuous across edges (texture coordinates at seams), so positions can be welded
// for topology while seams stay intact. Connectivity (mesh/connectivity.h) is derived from the
// faces and rebuilt after edits; it is never stored inside the Mesh, so a Mesh is cheap to copy
// and always consistent.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // Vec3::cross is declared by Core but defined here

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace smap {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Face = std::array<int, 3>;

// Well-known channel names.
inline constexpr const char* kChannelUV = "uv";          // corner, dimension 2 (TEXCOORD_0)
inline constexpr const char* kChannelNormal = "normal";  // vertex or corner, dimension 3
inline constexpr const char* kChannelColor = "color";    // vertex or corner, dimension 3 or 4

struct Channel {
    std::string name;
    int dimension = 1;
    std::vector<float> values;  // element_count * dimension, element-major

    float* at(size_t element) { return values.data() + element * size_t(dimension); }
    const float* at(size_t element) const { return values.data() + element * size_t(dimension); }
};

// Named float channels over one kind of element (vertices or corners).
class Attributes {
public:
    // Adds (or replaces) a channel sized for element_count elements, filled with zeros.
    Channel& add(const std::string& name, int dimension, size_t element_count);
    Channel* find(const std::string& name);
    const Channel* find(const std::string& name) const;
    void remove(const std::string& name);
    bool empty() const { return channels_.empty(); }

    // Builds the channels for a new element set: new element i copies old element source[i].
    Attributes gathered(const std::vector<int>& source) const;
    // Appends one element to every channel, copied from old element `source` (or zeros if -1).
    void append_copy(int source);

    std::vector<Channel>& channels() { return channels_; }
    const std::vector<Channel>& channels() const { return channels_; }

private:
    std::vector<Channel> channels_;
};

// An image as it came from (or goes to) a file: the encoded bytes are kept so that textures
// round-trip byte for byte; pixels are decoded on demand by io/image.h.
struct Image {
    std::vector<uint8_t> encoded;  // PNG or JPEG file bytes
    std::string mime_type;         // "image/png" or "image/jpeg"
    int width = 0;
    int height = 0;
    int channels = 0;              // of `pixels`, 8 bits each
    std::vector<uint8_t> pixels;   // row-major, top row first; may be empty until decoded
    // How texture coordinates outside [0, 1] read it, as glTF's sampler says: kWrapRepeat,
    // kWrapClampToEdge or kWrapMirroredRepeat, along u (s) and v (t).
    static constexpr int kWrapRepeat = 10497;
    static constexpr int kWrapClampToEdge = 33071;
    static constexpr int kWrapMirroredRepeat = 33648;
    int wrap_s = kWrapRepeat;
    int wrap_t = kWrapRepeat;
};

struct Mesh {
    std::vector<Vec3> positions;
    std::vector<Face> faces;
    Attributes vertex_attributes;  // element count == positions.size()
    Attributes corner_attributes;  // element count == 3 * faces.size()
    std::shared_ptr<const Image> base_color_texture;  // shared: copies of a mesh share the image
    std::string name;

    int vertex_count() const { return int(positions.size()); }
    int face_count() const { return int(faces.size()); }

    const Channel* uvs() const { return corner_attributes.find(kChannelUV); }
    Channel* uvs() { return corner_attributes.find(kChannelUV); }
};

// Appends `other` to `mesh` (vertex indices offset; channels present in both are concatenated,
// channels present in only one are padded with zeros).
void append_mesh(Mesh& mesh, const Mesh& other);

}  // namespace smap
