// smap surfacemap: the identity between a mesh and a refinement of it, as a MapLink.
//
// A refinement (the common subdivision of mesh/intrinsic_triangulation.h) is the same surface cut
// into smaller triangles, each inside one input face, with the input's vertices first. Where a
// sphere map is bijective only on such a refinement, the map is built between the refined
// surfaces and composed with this link at both ends (genus0_map.h): its vertex tables then index
// the meshes the user gave, so MAP.json, transfer and morphing see the input's vertices and faces.
//
// Input to refined: a point of input face f is located among the refined faces inside f (their
// corners' barycentric coordinates in f are fixed when the link is built), and an input vertex
// is the refined vertex of the same index, exactly. Refined to input: the point's coordinates in
// its parent face, composed. Both ways are exact up to rounding; nothing is folded.
#pragma once

#include "mesh/intrinsic_triangulation.h"
#include "surfacemap/surface_map.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace smap::surfacemap {

class RefinementLink : public MapLink {
public:
    // `refinement` must be a refinement of `input` (SMAP_ERROR_SIZE_MISMATCH otherwise).
    RefinementLink(std::shared_ptr<const Mesh> input, std::shared_ptr<const CommonSubdivision> refinement);

    const std::shared_ptr<const Mesh>& mesh_a() const override { return input_; }
    const std::shared_ptr<const Mesh>& mesh_b() const override { return refined_; }
    Location a_to_b(const SurfacePoint& p) const override;
    Location b_to_a(const SurfacePoint& p) const override;
    DomainDiagnostics diagnostics() const override;

    const CommonSubdivision& refinement() const { return *refinement_; }
    // Columns: the barycentric coordinates of refined face g's corners in its parent face.
    const Eigen::Matrix3d& in_parent(int g) const { return in_parent_[size_t(g)]; }

private:
    std::shared_ptr<const Mesh> input_, refined_;
    std::shared_ptr<const CommonSubdivision> refinement_;
    // Per refined face: columns are its corners' barycentric coordinates in the parent face; and
    // the inverse, which turns parent coordinates into the face's own.
    std::vector<Eigen::Matrix3d> in_parent_, from_parent_;
    std::vector<int> child_start_, children_;  // CSR: refined faces per input face
    std::vector<SurfacePoint> refined_vertex_;  // each input vertex on the refined mesh
};

}  // namespace smap::surfacemap
