// smap conformal: harmonic map of a disk-topology mesh with a fixed boundary onto the unit
// circle or a convex polygon (Tutte-Floater embedding).
//
// The boundary loop goes to the target by arc length: around the whole circle, or, with corner
// vertices and their positions, along each polygon side between consecutive corners. Interior
// vertices solve the discrete Laplace equation. Cotangent weights give the discrete harmonic
// map, but on meshes with obtuse angles they can be negative and fold the result; Automatic
// weights then fall back to mean-value weights, which are positive and so give a bijection onto
// any convex target (Floater 2003). The result says which weights were used.
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <string>
#include <vector>

namespace smap::conformal {

enum class HarmonicWeights { Automatic, Cotangent, MeanValue };

struct HarmonicMapOptions {
    HarmonicWeights weights = HarmonicWeights::Automatic;
    // Polygon target: boundary vertices in the boundary loop's (counter-clockwise) order and the
    // convex polygon's vertices in the same order. Empty: the unit circle.
    std::vector<int> corners;
    std::vector<Vec2> corner_positions;
    // Circle target: the boundary vertex placed at (1, 0); -1: the loop's first vertex.
    int start_vertex = -1;
};

struct HarmonicMapResult {
    std::vector<Vec2> uv;
    std::string weights;      // "cotangent" or "mean-value"
    int cotangent_flips = 0;  // flipped triangles of the cotangent solution (if it was tried)
};

// Throws SMAP_ERROR_WRONG_TOPOLOGY unless the mesh is a topological disk, and
// SMAP_ERROR_INVALID_ARGUMENT for corners that are not boundary vertices in loop order or a
// polygon that is not strictly convex and counter-clockwise.
HarmonicMapResult harmonic_map(const Mesh& mesh, const Connectivity& connectivity, const HarmonicMapOptions& options = {},
                               const Progress& progress = {});

// The boundary loop of a disk mapped to the unit circle by arc length, starting at `start`
// (-1: the loop's first vertex). Returns the loop and fills uv at its vertices.
std::vector<int> circle_boundary(const Mesh& mesh, const Connectivity& connectivity, int start, std::vector<Vec2>& uv);

// Number of faces of a planar map with non-positive signed area.
int count_flips(const Mesh& mesh, const std::vector<Vec2>& uv);

}  // namespace smap::conformal
