#include "volume/offset_surface.h"

#include "core/disjoint_sets.h"
#include "core/error.h"
#include "mesh/implicit_surface.h"
#include "volume/messages.h"

#include <cmath>
#include <string>

namespace smap::volume {

namespace {

class OffsetField : public ScalarField {
public:
    OffsetField(const Solid& solid, double distance, double cap) : solid_(solid), distance_(distance), cap_(cap) {}

    double value(const Vec3& p) const override {
        const location::ClosestPoint c = solid_.tree().closest(p, cap_);
        const double unsigned_distance = c.face >= 0 ? c.distance : cap_;
        // Below the offset the sign is negative on both sides of the boundary; only farther
        // points need the inside test, and there the value only has to carry the sign.
        if (unsigned_distance < distance_) return unsigned_distance - distance_;
        return solid_.contains(p) ? -(unsigned_distance + distance_) : unsigned_distance - distance_;
    }

private:
    const Solid& solid_;
    double distance_, cap_;
};

}  // namespace

OffsetSurface offset_surface(const Solid& solid, double distance, const Progress& progress, int max_cells) {
    if (!(distance > 0.0) || !std::isfinite(distance))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "offset distance must be positive and finite");
    OffsetSurface out;
    out.distance = distance;
    out.cell_size = 0.5 * distance;
    const Vec3 margin = Vec3::Constant(distance + 2.0 * out.cell_size);
    const Vec3 lo = solid.box().min - margin, hi = solid.box().max + margin;
    const double cells = std::ceil((hi - lo).maxCoeff() / out.cell_size);
    if (cells > max_cells)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "offset distance " + message_number(distance) + " is too small for the model (size " +
                 message_number(solid.size()) + "): the offset grid would need " + std::to_string(int64_t(cells)) +
                 " cells along an axis, more than the limit of " + std::to_string(max_cells));
    const OffsetField field(solid, distance, distance + 2.0 * out.cell_size);
    out.mesh = polygonize(field, lo, hi, out.cell_size, progress);

    DisjointSets vertices(out.mesh.vertex_count());
    for (const Face& f : out.mesh.faces)
        for (int k = 1; k < 3; ++k) vertices.unite(f[0], f[size_t(k)]);
    std::vector<int> label(size_t(out.mesh.vertex_count()), -1);
    out.face_component.resize(out.mesh.faces.size());
    for (size_t f = 0; f < out.mesh.faces.size(); ++f) {
        const int root = vertices.find(out.mesh.faces[f][0]);
        if (label[size_t(root)] < 0) label[size_t(root)] = out.component_count++;
        out.face_component[f] = label[size_t(root)];
    }
    return out;
}

}  // namespace smap::volume
