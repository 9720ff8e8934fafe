// smap io internals: one reader and one writer per format, dispatched by io.cpp.
//
// Readers take the whole file as bytes. A FileContext says whether the bytes came from a path,
// and so whether files they refer to (OBJ material libraries and textures, glTF external
// buffers and images) may be read, relative to the directory of that path.
#pragma once

#include "io/io.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace smap::io::detail {

struct FileContext {
    bool from_path = false;
    std::string directory;  // of the file being loaded ("" is the current directory)
};

// `report` is never null here (io.cpp passes a scratch report when the caller gives none).
Mesh load_obj(const uint8_t* data, size_t size, const LoadOptions& options, const FileContext& context,
              LoadReport* report);
Mesh load_off(const uint8_t* data, size_t size);
Mesh load_ply(const uint8_t* data, size_t size);
Mesh load_gltf(const uint8_t* data, size_t size, bool binary, const FileContext& context, LoadReport* report);

// OBJ text; with a material library name, also "mtllib" and "usemtl" lines for `material`.
// With exact_uv (one point per corner, v up), vt lines hold those doubles instead of the
// mesh's float uv channel (see io::save_mesh_with_parameters).
std::vector<uint8_t> save_obj(const Mesh& mesh, const std::string& mtllib = "", const std::string& material = "",
                              const std::vector<Vec2>* exact_uv = nullptr);
std::vector<uint8_t> save_off(const Mesh& mesh);
std::vector<uint8_t> save_ply(const Mesh& mesh);
std::vector<uint8_t> save_gltf(const Mesh& mesh, bool binary);

// Shared helpers.
std::string directory_of(const std::string& path);
std::string join_path(const std::string& directory, const std::string& relative);
// "image/png" or "image/jpeg" from the leading bytes, "" if neither.
std::string sniff_image_mime_type(const uint8_t* data, size_t size);
// Reads and decodes a texture file (for OBJ map_Kd and glTF external images).
std::shared_ptr<const Image> load_texture_file(const std::string& path);
// The corner channel kChannelUV from texture coordinates given per vertex (2 each, OFF and PLY);
// a corner whose vertex index is out of range stays zero.
void add_vertex_uv_as_corners(Mesh& mesh, const std::vector<float>& vertex_uv);
// Area-weighted unit vertex normals (zero where no face with area touches the vertex).
std::vector<Vec3> area_weighted_vertex_normals(const Mesh& mesh);
// The texture to write: its encoded bytes (PNG-encoding decoded pixels if needed) and MIME type.
bool texture_for_writing(const Mesh& mesh, std::vector<uint8_t>& bytes, std::string& mime_type);

}  // namespace smap::io::detail
