// smap volume: a solid given by its closed boundary surface, with inside tests and distances.
//
// The boundary may have several components (a hollow solid is an outer surface with inner
// surfaces inside it, the inner ones oriented towards the cavity) and any genus. Construction
// checks what a volumetric map needs and throws a specific status otherwise:
//  - the usual mesh validation (finite coordinates, indices, degenerate or duplicate faces,
//    manifoldness, consistent orientation inside each component) with its own status;
//  - a closed surface: boundary loops give SMAP_ERROR_WRONG_TOPOLOGY;
//  - orientation of each component relative to the solid: just behind every component's faces
//    the winding number must be 1 and just in front 0, else SMAP_ERROR_INCONSISTENT_ORIENTATION
//    (a surface oriented inward, or an inner surface of a hollow solid not reversed).
// Inside means winding number > 1/2 (triangle_tree.h), so small gaps do not break the test.
#pragma once

#include "mesh/geometry.h"
#include "mesh/mesh.h"
#include "location/triangle_tree.h"

#include <vector>

namespace smap::volume {

class Solid {
public:
    explicit Solid(const Mesh& boundary);

    const Mesh& boundary() const { return boundary_; }
    const location::TriangleTree& tree() const { return tree_; }
    const BoundingBox& box() const { return box_; }
    // Model size: the bounding-box diagonal. Offsets and tolerances are relative to it.
    double size() const { return box_.diagonal(); }
    // Enclosed volume (divergence theorem over the oriented boundary).
    double volume() const { return volume_; }
    int component_count() const { return component_count_; }
    const std::vector<int>& face_component() const { return face_component_; }

    double winding_number(const Vec3& p) const { return tree_.winding_number(p); }
    bool contains(const Vec3& p) const { return tree_.winding_number(p) > 0.5; }
    // Negative inside, positive outside.
    double signed_distance(const Vec3& p) const;

private:
    Mesh boundary_;  // positions and faces only
    location::TriangleTree tree_;
    BoundingBox box_;
    double volume_ = 0.0;
    int component_count_ = 0;
    std::vector<int> face_component_;
};

// Volume enclosed by a closed oriented surface given as positions and faces (may be negative
// if it is oriented inward).
double enclosed_volume(const std::vector<Vec3>& positions, const std::vector<Face>& faces);

}  // namespace smap::volume
