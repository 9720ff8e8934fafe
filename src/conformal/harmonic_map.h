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

// The harmonic map of a disk onto a periodic domain of the plane, such as an annulus cut open
// along a seam onto the flat cylinder (R / Z) x [0, 1]: vertices with fixed[i] take values[i];
// a vertex with translate_of[i] = j >= 0 is the copy of j across the seam, placed at
// uv[j] + period (so the seam itself is free, and the map is harmonic across it); every other
// vertex solves the discrete Laplace equation, with the copies' rows summed so that a seam
// vertex is balanced by its neighbours on both sides. Weights as harmonic_map's: cotangent, and
// mean-value where those fold (positive weights, so the lift of the map to the periodic strip is
// a Tutte embedding onto a convex domain). SMAP_ERROR_INVALID_ARGUMENT for sizes that disagree
// or a translate that is fixed or itself a translate.
HarmonicMapResult periodic_harmonic_map(const Mesh& mesh, const std::vector<char>& fixed,
                                        const std::vector<Vec2>& values, const std::vector<int>& translate_of,
                                        const Vec2& period, HarmonicWeights weights = HarmonicWeights::Automatic);

// Number of faces of a planar map with non-positive signed area.
int count_flips(const Mesh& mesh, const std::vector<Vec2>& uv);

}  // namespace smap::conformal
