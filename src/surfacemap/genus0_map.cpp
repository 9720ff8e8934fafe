#include "surfacemap/genus0_map.h"

#include "core/error.h"
#include "mesh/connectivity.h"

#include <chrono>

namespace smap::surfacemap {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

conformal::SphereMapResult sphere_map_of(const Mesh& mesh, const char* which, const conformal::SphereMapOptions& options,
                                         const Progress& progress) {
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

Genus0Map map_genus0(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target, const Genus0Options& options,
                     const Progress& progress) {
    if (!source || !target) fail(SMAP_ERROR_INVALID_ARGUMENT, "genus-0 map: missing mesh");
    Genus0Stats stats;
    auto start = std::chrono::steady_clock::now();
    conformal::SphereMapResult s1 = sphere_map_of(*source, "source", options.sphere, progress.sub(0.0, 0.45));
    conformal::SphereMapResult s2 = sphere_map_of(*target, "target", options.sphere, progress.sub(0.45, 0.9));
    stats.sphere_map_seconds = seconds_since(start);
    stats.source_sphere = summary_of(s1);
    stats.target_sphere = summary_of(s2);
    // Where a sphere map is bijective only on the common subdivision, that refined surface (the
    // same shape, carrying the input's channels and texture) is what the map joins.
    if (s1.refinement) source = std::make_shared<const Mesh>(s1.refinement->mesh);
    if (s2.refinement) target = std::make_shared<const Mesh>(s2.refinement->mesh);

    start = std::chrono::steady_clock::now();
    Alignment alignment = align_sphere_maps(*source, std::move(s1.positions), *target, s2.positions, options.landmarks);
    stats.alignment_seconds = seconds_since(start);
    progress.report(0.93);

    start = std::chrono::steady_clock::now();
    auto link = std::make_shared<SphericalLink>(source, alignment.source_sphere, target, std::move(s2.positions));
    SurfaceMap map(link);
    stats.point_location_seconds = seconds_since(start);
    progress.report(1.0);
    return Genus0Map{std::move(map), std::move(alignment), stats};
}

}  // namespace smap::surfacemap
