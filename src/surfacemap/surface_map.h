// smap surfacemap: maps between two triangle meshes, f: S1 -> S2.
//
// A SurfaceMap stores, for each vertex of S1 (the source), its image on S2 (the target) as a
// SurfacePoint, and for each vertex of S2 its preimage on S1; both tables are in the meshes'
// vertex order. It also evaluates f and f^-1 at any SurfacePoint, so texture transfer, attribute
// transfer and morphing work from the map alone, whatever built it.
//
// What builds a map is a MapLink: any bijection between two meshes that can be evaluated both
// ways. The genus-0 construction (genus0_map.h) is a SphericalLink, both meshes embedded on the
// unit sphere (a common parameter domain) and points carried across by point location on the
// sphere; maps built from other canonical domains (pants decompositions, the uniformization
// metric) implement MapLink the same way and get composition, inversion, the quality figures,
// transfer and morphing unchanged. A SurfaceMap is a chain of links: composition appends,
// inversion reverses, and nothing is resampled along the way, so composites stay exact.
#pragma once

#include "mesh/mesh.h"
#include "location/sphere_locator.h"
#include "mesh/surface_point.h"
#include "surfacemap/overlay_cells.h"

#include <memory>
#include <string>
#include <vector>

namespace smap::surfacemap {

// Diagnostics of a link's common domain: how far each mesh's embedding is from a bijection.
struct DomainDiagnostics {
    std::string domain;           // "sphere"
    int a_flipped_triangles = 0;  // of mesh a's embedding (inverted or degenerate)
    int b_flipped_triangles = 0;
    double a_area_error = 0.0;  // |embedded area - domain area| / domain area
    double b_area_error = 0.0;
};

class MapLink {
public:
    virtual ~MapLink() = default;
    virtual const std::shared_ptr<const Mesh>& mesh_a() const = 0;
    virtual const std::shared_ptr<const Mesh>& mesh_b() const = 0;
    // Location of the image on b of a point of a, and the other way round. `inside` reports
    // whether the point location found a containing triangle (false only for folded domains).
    virtual Location a_to_b(const SurfacePoint& p) const = 0;
    virtual Location b_to_a(const SurfacePoint& p) const = 0;
    virtual DomainDiagnostics diagnostics() const = 0;
    // The overlay cells of each face of mesh a against mesh b (of mesh b against mesh a when
    // b_side), where the link's construction knows them (fold_refinement.h cuts folded faces into
    // them); empty otherwise. The function refers to the link and is used while it lives.
    virtual OverlayCells overlay_cells(bool b_side) const {
        (void)b_side;
        return {};
    }
};

// Both meshes embedded on the unit sphere (one unit vector per vertex); a point of one mesh maps
// to the central projection of its interpolated embedding onto the other's spherical triangles.
class SphericalLink : public MapLink {
public:
    SphericalLink(std::shared_ptr<const Mesh> a, std::vector<Vec3> a_sphere, std::shared_ptr<const Mesh> b,
                  std::vector<Vec3> b_sphere);

    const std::shared_ptr<const Mesh>& mesh_a() const override { return a_; }
    const std::shared_ptr<const Mesh>& mesh_b() const override { return b_; }
    Location a_to_b(const SurfacePoint& p) const override;
    Location b_to_a(const SurfacePoint& p) const override;
    DomainDiagnostics diagnostics() const override;
    // A face cut by the other mesh's faces on the sphere (sphere_overlay.cpp).
    OverlayCells overlay_cells(bool b_side) const override;

    const std::vector<Vec3>& a_sphere() const { return a_sphere_; }
    const std::vector<Vec3>& b_sphere() const { return b_sphere_; }

private:
    std::shared_ptr<const Mesh> a_, b_;
    std::vector<Vec3> a_sphere_, b_sphere_;
    location::SphereLocator a_locator_, b_locator_;
};

class SurfaceMap {
public:
    // The map a -> b of a link (computes both vertex tables).
    explicit SurfaceMap(std::shared_ptr<const MapLink> link);

    const Mesh& source() const { return *source_; }
    const Mesh& target() const { return *target_; }
    const std::shared_ptr<const Mesh>& source_ptr() const { return source_; }
    const std::shared_ptr<const Mesh>& target_ptr() const { return target_; }

    // Per source vertex: its image on the target. Per target vertex: its preimage on the source.
    const std::vector<SurfacePoint>& forward() const { return forward_; }
    const std::vector<SurfacePoint>& inverse() const { return inverse_; }
    // Table entries whose point location found no containing triangle (0 for bijective links).
    int forward_misses() const { return forward_misses_; }
    int inverse_misses() const { return inverse_misses_; }

    SurfacePoint evaluate(const SurfacePoint& on_source) const;
    SurfacePoint evaluate_inverse(const SurfacePoint& on_target) const;

    // f^-1: S2 -> S1.
    SurfaceMap inverted() const;
    // 3D position of the image of each source vertex.
    std::vector<Vec3> image_positions() const;

    struct Step {
        std::shared_ptr<const MapLink> link;
        bool reversed = false;  // evaluated b -> a
    };
    const std::vector<Step>& steps() const { return steps_; }

    // The map along a chain of links, each step's target mesh the next step's source (the same
    // object; else SMAP_ERROR_SIZE_MISMATCH); computes both vertex tables once.
    static SurfaceMap chain(std::vector<Step> steps);

private:
    explicit SurfaceMap(std::vector<Step> steps);
    void build_tables();

    std::vector<Step> steps_;
    std::shared_ptr<const Mesh> source_, target_;
    std::vector<SurfacePoint> forward_, inverse_;
    int forward_misses_ = 0, inverse_misses_ = 0;

    friend SurfaceMap compose(const SurfaceMap& first, const SurfaceMap& second);
};

// second after first: S1 -> S2 -> S3. first's target and second's source must be the same mesh
// (same object, or equal vertex positions and faces); else SMAP_ERROR_SIZE_MISMATCH.
SurfaceMap compose(const SurfaceMap& first, const SurfaceMap& second);

}  // namespace smap::surfacemap
