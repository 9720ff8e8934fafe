// smap location: points in the universal cover of a uniformized surface (dissertation 5.4, 5.5).
//
// The fundamental domain P (uniformization/layout.h) tiles the universal cover (the plane for a
// flat torus, the Poincare disk for genus >= 2) by its copies M(P), M a product of the deck
// transformations. A point of the cover is a point of the surface (a face of the cut disk and
// barycentric coordinates) and the copy it lies in. Walking across an edge stays in the copy
// inside the domain and composes with T_s across side s of the cut: the walk a map's point
// location takes through the cover, one face at a time.
#pragma once

#include "location/disk_walk.h"
#include "uniformization/layout.h"

#include <array>

namespace smap::location {

// Position of the point with barycentric coordinates w in face f of the domain (hyperboloid-model
// barycentric coordinates in the hyperbolic case, see poincare_disk.h).
Complex domain_point(const uniformization::FundamentalDomain& domain, int face, const std::array<double, 3>& w);

// A point of the universal cover: a point of the domain, in the copy copy(P) of the domain.
struct CoverPoint {
    int face = -1;
    std::array<double, 3> barycentric = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    uniformization::Moebius copy;  // identity: the domain itself
};
Complex cover_position(const uniformization::FundamentalDomain& domain, const CoverPoint& point);

// The face across edge `corner` (corner k to k + 1) of face `face` in copy `copy` of the domain:
// the surface's neighbouring face and the copy in which it is adjacent. Inside the domain the
// copy is unchanged; across side s of the cut it becomes copy * T_s.
struct CoverFace {
    int face = -1;
    uniformization::Moebius copy;
};
CoverFace cross_edge(const uniformization::FundamentalDomain& domain, int face, int corner,
                     const uniformization::Moebius& copy);

// The universal cover as a DiskTiling: face f of the cut disk at its layout positions, crossing
// into copy T_s across side s. walk_to on it locates any point of the model: the result's frame
// is the copy the point lies in (a CoverPoint's `copy`).
class DomainTiling : public DiskTiling {
public:
    explicit DomainTiling(const uniformization::FundamentalDomain& domain) : domain_(&domain) {}
    Geometry geometry() const override { return domain_->geometry; }
    int face_count() const override { return domain_->cut.disk.face_count(); }
    std::array<Complex, 3> corners(int face) const override;
    TilingCrossing cross(int face, int corner) const override;

private:
    const uniformization::FundamentalDomain* domain_;
};

// Moves a position from the domain P into its neighbouring copy T_s(P) across side s
// (and, with T_{partner(s)}, back).
Complex to_neighbouring_copy(const uniformization::FundamentalDomain& domain, int side, Complex z);

}  // namespace smap::location
