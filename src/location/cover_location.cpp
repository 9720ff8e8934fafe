#include "location/cover_location.h"

#include "core/error.h"

#include <string>

namespace smap::location {

Complex domain_point(const uniformization::FundamentalDomain& domain, int face, const std::array<double, 3>& w) {
    if (face < 0 || face >= domain.cut.disk.face_count())
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "domain point: face " + std::to_string(face) + " out of range");
    const Face& f = domain.cut.disk.faces[size_t(face)];
    return uniformization::barycentric_point(
        domain.geometry, {domain.position[size_t(f[0])], domain.position[size_t(f[1])], domain.position[size_t(f[2])]},
        w);
}

Complex cover_position(const uniformization::FundamentalDomain& domain, const CoverPoint& point) {
    return point.copy(domain_point(domain, point.face, point.barycentric));
}

CoverFace cross_edge(const uniformization::FundamentalDomain& domain, int face, int corner,
                     const uniformization::Moebius& copy) {
    if (face < 0 || face >= domain.cut.disk.face_count() || corner < 0 || corner > 2)
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE,
             "cross edge: face " + std::to_string(face) + " corner " + std::to_string(corner) + " out of range");
    const int h = 3 * face + corner;
    CoverFace next;
    next.face = Connectivity::face_of(domain.surface_opposite[size_t(h)]);
    const int side = domain.side_of_halfedge[size_t(h)];
    next.copy = side < 0 ? copy : copy * domain.deck[size_t(side)];
    return next;
}

std::array<Complex, 3> DomainTiling::corners(int face) const {
    const Face& f = domain_->cut.disk.faces[size_t(face)];
    return {domain_->position[size_t(f[0])], domain_->position[size_t(f[1])], domain_->position[size_t(f[2])]};
}

TilingCrossing DomainTiling::cross(int face, int corner) const {
    const int h = 3 * face + corner;
    TilingCrossing next;
    next.face = Connectivity::face_of(domain_->surface_opposite[size_t(h)]);
    const int side = domain_->side_of_halfedge[size_t(h)];
    if (side >= 0) next.change = domain_->deck[size_t(side)];
    return next;
}

Complex to_neighbouring_copy(const uniformization::FundamentalDomain& domain, int side, Complex z) {
    if (side < 0 || side >= domain.side_count())
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "side " + std::to_string(side) + " out of range");
    return domain.deck[size_t(side)](z);
}

}  // namespace smap::location
