// smap mesh: triangle meshes of implicit surfaces.
//
// A ScalarField f describes the surface {f = 0} with f < 0 inside. polygonize() samples f on
// a cubic grid and contours it by marching tetrahedra over the Freudenthal subdivision of
// each cube: every cube is cut into six tetrahedra along its main diagonal, the same way in
// every cube, so neighbouring cubes agree on their shared face diagonals and a tetrahedron has
// no ambiguous sign configuration. The result is therefore watertight, manifold and oriented
// (outward, towards increasing f) by construction, whatever the field. Its triangles are
// poorly shaped, so relax_on_surface() then evens them out while keeping every vertex on the
// level set: edge flips that bring valences towards 6, tangential Laplacian smoothing, and a
// Newton projection back onto f = 0 after every move.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"

namespace smap {

class ScalarField {
public:
    virtual ~ScalarField() = default;
    virtual double value(const Vec3& p) const = 0;
    // Central differences by default; override where the exact gradient is cheap.
    virtual Vec3 gradient(const Vec3& p) const;
    // Both at once; override when they share most of their work.
    virtual double value_and_gradient(const Vec3& p, Vec3& gradient) const;
};

// Contours f = 0 inside the box [lo, hi] with cubes of edge cell_size (the box is enlarged to
// a whole number of cubes). Grid points on the box's outer layer count as outside, so the
// output is closed even if the surface reaches the box. Runs one y-z slice of the grid at a
// time: memory is proportional to the output plus two slices, time to the number of grid
// points. Throws SMAP_ERROR_INVALID_ARGUMENT for a bad box or cell size (or a grid above 2^31
// points, or 2^25 in a slice) and SMAP_ERROR_NUMERICAL if f is not finite at a grid point.
Mesh polygonize(const ScalarField& field, const Vec3& lo, const Vec3& hi, double cell_size,
                const Progress& progress = {});

// Moves p onto f = 0 by Newton steps along the gradient, p -= f grad f / |grad f|^2.
// `gradient`, if given, receives the gradient at the last step (a normal for the tangent plane).
Vec3 project_to_surface(const ScalarField& field, Vec3 p, int steps = 3, Vec3* gradient = nullptr);

struct RelaxOptions {
    int rounds = 4;               // each round: one flip pass, then smoothing_steps smoothings
    int smoothing_steps = 3;
    bool flip_edges = true;       // off keeps the connectivity as given
    double step = 0.5;            // fraction of the way to the neighbours' centroid per smoothing
};

// Improves triangle shape of a closed mesh whose vertices lie near f = 0 (as polygonize
// leaves them); vertices end on the level set to Newton accuracy. Deterministic. Throws
// SMAP_ERROR_WRONG_TOPOLOGY, before changing anything, if the mesh has a boundary.
void relax_on_surface(Mesh& mesh, const ScalarField& field, const RelaxOptions& options = {},
                      const Progress& progress = {});

}  // namespace smap
