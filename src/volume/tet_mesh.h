// smap volume: tetrahedral meshes, their file formats, regular tetrahedral grids, and
// tetrahedral remeshing through a volumetric map (section 8.3).
//
// Formats (ASCII):
//  - MEDIT .mesh (INRIA): "MeshVersionFormatted", "Dimension 3", "Vertices" (x y z ref),
//    "Tetrahedra" (four 1-based indices and a ref), "End". Other sections (Triangles, Edges,
//    Corners, ...) are skipped on reading; writing emits vertices and tetrahedra with their refs.
//  - TetGen .node / .ele: "<points> 3 <attributes> <markers>" then "<index> x y z [attributes]
//    [marker]"; "<tetrahedra> 4 <region flag>" then "<index> a b c d [region]". Indices start at
//    0 or 1 (taken from the first node, as TetGen does); '#' starts a comment. The first node
//    attribute is kept as the vertex label when there is no boundary marker. 10-node
//    (quadratic) tetrahedra are not supported (SMAP_ERROR_UNSUPPORTED_FORMAT).
// Malformed text gives SMAP_ERROR_PARSE with the line, early end SMAP_ERROR_TRUNCATED, and
// references to missing vertices SMAP_ERROR_INDEX_OUT_OF_RANGE.
//
// Grids: every cube is cut into the six Freudenthal tetrahedra around its main diagonal, the
// same way in every cube, so neighbouring cubes share face diagonals and the mesh is
// conforming; all tetrahedra are positively oriented (det(b - a, c - a, d - a) > 0).
#pragma once

#include "volume/harmonic_field.h"
#include "volume/solid.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace smap::volume {

using Tet = std::array<int, 4>;

struct TetMesh {
    std::vector<Vec3> vertices;
    std::vector<Tet> tets;
    std::vector<int> vertex_labels;  // MEDIT refs / TetGen markers; same size as vertices
    std::vector<int> tet_labels;     // MEDIT refs / TetGen regions; same size as tets
};

// Six times the signed volume.
double tet_six_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

struct TetQuality {
    int tet_count = 0;
    int inverted_count = 0;  // signed volume <= 0
    double total_volume = 0.0;
    double min_volume = 0.0;
};
TetQuality tet_quality(const TetMesh& mesh);

TetMesh parse_medit(const std::string& text);
std::string format_medit(const TetMesh& mesh);
TetMesh parse_tetgen(const std::string& node_text, const std::string& ele_text);
// {node text, ele text}, indices from 1.
std::pair<std::string, std::string> format_tetgen(const TetMesh& mesh);

// By extension: ".mesh" (MEDIT), ".node" or ".ele" (TetGen; the other file is found beside it).
TetMesh read_tet_mesh(const std::string& path);
void write_tet_mesh(const TetMesh& mesh, const std::string& path);

// Regular grid of the box [lo, hi]: `resolution` cubes along its longest side.
TetMesh box_tet_grid(const Vec3& lo, const Vec3& hi, int resolution);
// The cubes of a grid over the solid's bounding box whose centres lie inside the solid
// (vertices not used by a kept cube are dropped).
TetMesh voxel_tet_mesh(const Solid& solid, int resolution, int threads = 0);

// Tetrahedral remeshing: every vertex moved to its image under a 3-component field; labels and
// connectivity kept. `quality` (optional) describes the mapped mesh.
TetMesh map_tet_mesh(const TetMesh& mesh, const HarmonicField& map, TetQuality* quality = nullptr, int threads = 0);

}  // namespace smap::volume
