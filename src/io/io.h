// smap io: reading and writing meshes in OBJ, OFF, PLY and glTF 2.0 (.gltf, .glb).
//
// Loaders return the mesh as the file states it, unvalidated: the caller passes it through
// prepare_mesh (mesh/validation.h), so all entry points validate the same way. Malformed
// content throws Error(SMAP_ERROR_PARSE) and content that ends early Error(SMAP_ERROR_TRUNCATED),
// both with the line, element or byte offset where it happened.
//
// Texture coordinates are corner channels (kChannelUV), so seams survive. glTF stores seams by
// duplicating vertices; the glTF loader welds vertices with equal (transformed) positions
// across the whole file, numbered in order of first appearance, so that the topology is the
// surface's, except where the weld would make the surface non-manifold (sheets of the file
// that touch at a point or along an edge keep their own vertices; LoadReport lists them), and
// the glTF writer splits vertices again where corner data differ,
// emitting each original vertex first, in order, so a write-read round trip keeps vertex and
// face order.
//
// Conventions shared by every format:
//  - UVs follow glTF: u to the right, v down from the top-left of the image (the row order of
//    Image::pixels). OBJ, PLY and OFF put the origin at the bottom-left; their readers and
//    writers flip v in double precision, which keeps float UVs exact through a round trip.
//  - Polygons (OBJ, OFF, PLY) are triangulated as fans from their first corner, exact for the
//    convex polygons exporters write.
//  - Text formats print the shortest decimal that reads back to the same double, so OBJ, OFF and
//    ASCII data round-trip bit for bit; PLY is written binary little-endian with double
//    positions (exact); glTF stores 32-bit floats, as the format requires.
//  - An OBJ whose material library (or its texture) cannot be read loads without the texture,
//    with a warning in the LoadReport, as Blender and three.js do.
//  - OBJ reads the texture of the first used material with a map_Kd, and save_mesh(path) writes
//    <stem>.mtl and <stem>.png (or .jpg) beside the .obj; from memory no other file is touched.
//  - PLY writes per-vertex u, v when no vertex has two UVs, else the per-corner face "texcoord"
//    list (MeshLab's), so seams survive in PLY too. Crease normals (corner normals that differ
//    at a vertex) have no PLY form and are not written.
//  - .gltf files are written self-contained (buffer and texture as data URIs); .glb embeds them.
#pragma once

#include "mesh/mesh.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace smap::io {

enum class Format { Obj, Off, Ply, Gltf, Glb };

// By extension (case-insensitive); throws SMAP_ERROR_UNSUPPORTED_FORMAT.
Format format_from_path(const std::string& path);
// From a hint ("glb", ".obj", "model.ply") or, if the hint is empty, from the content.
Format format_from_hint(const std::string& hint, const uint8_t* data, size_t size);
const char* format_name(Format format);

struct LoadOptions {
    // OBJ: keep only the object or group with this name (empty: merge all objects).
    std::string object;
};

// What loading found besides the mesh: problems it worked around, and how glTF's vertices
// were welded.
struct LoadReport {
    // Problems that did not stop loading (an OBJ's missing material library, glTF warnings).
    std::vector<std::string> warnings;
    // glTF: vertices as the file lists them (per node instance), and how many of them were
    // welded into another vertex at the same position (0 for the other formats).
    int file_vertices = 0;
    int welded_vertices = 0;
    // glTF: the scene's nodes with a mesh and their triangle primitives, merged into one mesh.
    int nodes = 0;
    int primitives = 0;
    // glTF: per position whose file vertices were kept apart because welding them would make
    // the surface non-manifold, the loaded mesh's vertices there (ascending).
    std::vector<std::vector<int>> kept_apart;
    std::vector<Vec3> kept_apart_positions;  // the position of each entry of kept_apart
};

// With `report`, fills it (overwriting what it held).
Mesh load_mesh(const std::string& path, const LoadOptions& options = {}, LoadReport* report = nullptr);
Mesh load_mesh_memory(const uint8_t* data, size_t size, Format format, const LoadOptions& options = {},
                      LoadReport* report = nullptr);
// The report as lines for people: the warnings, what was welded and what was kept apart (the
// first `max_positions` positions kept apart are listed with their vertices). None when
// nothing happened.
std::vector<std::string> load_report_lines(const LoadReport& report, size_t max_positions = 8);

void save_mesh(const Mesh& mesh, const std::string& path);
std::vector<uint8_t> save_mesh_memory(const Mesh& mesh, Format format);

// One mesh of a glTF scene: its own glTF mesh and node, the positions in the node's frame, which
// `matrix` (column vectors: the node's transform) places in the scene; `name` (or the mesh's)
// names both. What modelling tools write, and what the loader merges back into one surface.
struct ScenePart {
    ScenePart() = default;
    ScenePart(const Mesh* part_mesh, const Eigen::Matrix4d& part_matrix, std::string part_name)
        : mesh(part_mesh), matrix(part_matrix), name(std::move(part_name)) {}
    const Mesh* mesh = nullptr;
    Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
    std::string name;
    // Curves to draw on the part, as segments between its vertices: a second primitive of the
    // part's glTF mesh, of glTF LINES, in line_colour (linear RGB in [0, 1], as COLOR_0).
    std::vector<std::array<int, 2>> lines;
    std::array<float, 3> line_colour{0.0f, 0.0f, 0.0f};
};
// A .glb (binary) or .gltf of the parts as root nodes of one scene; parts that share a texture
// image share its material.
std::vector<uint8_t> save_gltf_scene(const std::vector<ScenePart>& parts, bool binary = true);

// Saves `mesh` with parameter coordinates (a disk, annulus or hyperbolic layout, in the plane
// with v up) as its texture coordinates, replacing any it has; corner_uv holds one point per
// corner (3 per face). This is the one path for writing parameterizations: OBJ writes
// `vt u v` exactly as given, in shortest round-trip double digits (OBJ's texture origin is
// bottom-left, like the plane's, so nothing is flipped and nothing is rounded to float); glTF
// stores TEXCOORD_0 = (u, 1 - v) as 32-bit floats (its origin is top-left); PLY and OFF
// write what those floats give back, (u, v) to float precision.
void save_mesh_with_parameters(const Mesh& mesh, const std::vector<Vec2>& corner_uv, const std::string& path);
std::vector<uint8_t> save_mesh_with_parameters_memory(const Mesh& mesh, const std::vector<Vec2>& corner_uv,
                                                      Format format);
// Per-corner points of a per-vertex layout: corner 3 f + k takes vertex_uv[faces[f][k]].
std::vector<Vec2> corner_parameters(const Mesh& mesh, const std::vector<Vec2>& vertex_uv);

// Whole-file helpers with the library's error messages (SMAP_ERROR_IO names the path).
std::vector<uint8_t> read_file(const std::string& path);
void write_file(const std::string& path, const uint8_t* data, size_t size);

}  // namespace smap::io
