#include "surfacemap/genus0_map.h"

#include "core/error.h"
#include "core/timing.h"
#include "mesh/connectivity.h"
#include "surfacemap/refinement_link.h"

#include <chrono>

namespace smap::surfacemap {

namespace {

conformal::SphereMapResult sphere_map_of(const Mesh& mesh, const char* which,
                                         const conformal::SphereMapOptions& options, const Progress& progress) {
    try {
        const Connectivity connectivity(mesh);
        return conformal::sphere_map(mesh, connectivity, options, progress);
    } catch (const Error& e) {
        if (e.status() == SMAP_ERROR_CANCELLED) throw;
        throw Error(e.status(), std::string(which) + ": " + e.what());
    }
}

SphereMapSummary summary_of(const conformal::SphereMapResult& r) {
    return SphereMapSummary{r.method, r.iterations, r.residual, r.converged, r.certificate.added_vertices};
}

}  // namespace

Genus0Map map_genus0(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                     const Genus0Options& options, const Progress& progress) {
    if (!source || !target) fail(SMAP_ERROR_INVALID_ARGUMENT, "genus-0 map: missing mesh");
    check_landmarks(options.landmarks, source->vertex_count(), target->vertex_count());
    Genus0Stats stats;
    auto start = std::chrono::steady_clock::now();
    conformal::SphereMapResult s1 = sphere_map_of(*source, "source", options.sphere, progress.sub(0.0, 0.45));
    conformal::SphereMapResult s2 = sphere_map_of(*target, "target", options.sphere, progress.sub(0.45, 0.9));
    stats.sphere_map_seconds = seconds_since(start);
    stats.source_sphere = summary_of(s1);
    stats.target_sphere = summary_of(s2);
    // Where a sphere map is bijective only on the common subdivision, the sphere maps are joined
    // between the refined surfaces (the same shapes), and refinement links at both ends express
    // the map on the input meshes.
    std::vector<SurfaceMap::Step> steps;
    std::shared_ptr<const Mesh> source_surface = source, target_surface = target;
    if (s1.refinement) {
        auto link = std::make_shared<RefinementLink>(source, s1.refinement);
        source_surface = link->mesh_b();
        steps.push_back({link, false});
    }
    std::shared_ptr<RefinementLink> target_link;
    if (s2.refinement) {
        target_link = std::make_shared<RefinementLink>(target, s2.refinement);
        target_surface = target_link->mesh_b();
    }

    start = std::chrono::steady_clock::now();
    // Landmarks name input vertices, which the refined meshes keep first and in order.
    Alignment alignment =
        align_sphere_maps(*source_surface, std::move(s1.positions), *target_surface, s2.positions, options.landmarks);
    stats.alignment_seconds = seconds_since(start);
    progress.report(0.93);

    start = std::chrono::steady_clock::now();
    steps.push_back({std::make_shared<SphericalLink>(source_surface, alignment.source_sphere, target_surface,
                                                     std::move(s2.positions)),
                     false});
    if (target_link) steps.push_back({target_link, true});
    SurfaceMap map = SurfaceMap::chain(std::move(steps));
    stats.point_location_seconds = seconds_since(start);
    progress.report(0.96);

    start = std::chrono::steady_clock::now();
    map = refine_where_folded(map, options.fold_refinement_rounds, &stats.fold_refinement);
    stats.fold_refinement_seconds = seconds_since(start);
    progress.report(1.0);
    return Genus0Map{std::move(map), std::move(alignment), stats};
}

}  // namespace smap::surfacemap
