#include "surfacemap/map_surfaces.h"

#include "core/error.h"
#include "mesh/connectivity.h"
#include "mesh/topology_summary.h"
#include "surfacemap/map_json.h"
#include "surfacemap/torus_map.h"

#include <cstdio>
#include <optional>
#include <string>

namespace smap::surfacemap {

namespace {

// The genus of a closed connected surface; nothing for anything else.
std::optional<long> closed_genus(const Mesh& mesh) {
    if (mesh.faces.empty()) return std::nullopt;
    const TopologySummary t = summarize_topology(mesh, Connectivity(mesh));
    if (t.component_count != 1 || t.boundary_loop_count != 0) return std::nullopt;
    return t.genus;
}

std::string format(const char* pattern, double value) {
    char text[96];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string genus0_summary(const Genus0Map& r) {
    std::string summary = r.alignment.method + " alignment";
    const AlignmentChoice& choice = r.alignment.choice;
    if (!choice.candidate.empty()) {
        // Near-symmetric shapes make the choice close: the runner-up's distance says how close.
        summary += ": " + choice.candidate + format(" (shape distance %.4g", choice.score);
        if (!choice.runner_up.empty())
            summary += format("; runner-up %.4g, ", choice.runner_up_score) + choice.runner_up;
        summary += ")";
    }
    const FoldRefinement& folds = r.stats.fold_refinement;
    if (folds.added_vertices > 0)
        summary += "; source cut into overlay cells where its image folded (" + std::to_string(folds.folded_before) +
                   " triangles folded, " + std::to_string(folds.cut_faces) + " faces cut, +" +
                   std::to_string(folds.added_vertices) + " vertices in " + std::to_string(folds.rounds) +
                   (folds.rounds == 1 ? " round" : " rounds") +
                   (folds.folded_after > 0 ? ", " + std::to_string(folds.folded_after) + " still folded" : "") + ")";
    for (const auto* sphere : {&r.stats.source_sphere, &r.stats.target_sphere})
        if (sphere->added_vertices > 0)
            summary += std::string(sphere == &r.stats.source_sphere ? "; source" : "; target") +
                       " sphere map on a refinement (+" + std::to_string(sphere->added_vertices) + " vertices)";
    return summary;
}

BuiltMap sphere_construction(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                             const Genus0Options& options, const Progress& progress) {
    Genus0Map r = map_genus0(std::move(source), std::move(target), options, progress);
    BuiltMap built{std::move(r.map), nlohmann::ordered_json::object(), genus0_summary(r),
                   nlohmann::ordered_json::object()};
    built.construction["construction"] = "sphere";
    built.construction.update(genus0_json(r.alignment, r.stats, options.landmarks.size()));
    built.timings["sphere_maps"] = r.stats.sphere_map_seconds;
    built.timings["alignment"] = r.stats.alignment_seconds;
    built.timings["point_location"] = r.stats.point_location_seconds;
    built.timings["fold_refinement"] = r.stats.fold_refinement_seconds;
    return built;
}

BuiltMap flat_torus_construction(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                                 const Genus0Options& options, const Progress& progress) {
    TorusMapOptions torus;
    torus.landmarks = options.landmarks;
    TorusMap r = map_genus1(std::move(source), std::move(target), torus, progress);
    BuiltMap built{std::move(r.map), nlohmann::ordered_json::object(),
                   format("flat-torus map, conformal distortion %.4f", r.conformal_distortion),
                   nlohmann::ordered_json::object()};
    built.construction["construction"] = "flat-torus";
    built.construction.update(torus_json(r, options.landmarks.size()));
    built.timings["flat_torus_map"] = r.seconds;
    return built;
}

}  // namespace

BuiltMap map_surfaces(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                      const Genus0Options& options, const Progress& progress) {
    if (!source || !target) fail(SMAP_ERROR_INVALID_ARGUMENT, "map_surfaces: missing mesh");
    const std::optional<long> source_genus = closed_genus(*source), target_genus = closed_genus(*target);
    if (source_genus && target_genus && *source_genus != *target_genus)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has genus " + std::to_string(*source_genus) +
                                            " and the target genus " + std::to_string(*target_genus) +
                                            ": a map between closed surfaces needs the same genus on both");
    // A closed torus source goes to the flat tori, whose checks name what is wrong with the
    // target; anything else but genus 0 has no construction yet.
    if (source_genus && *source_genus == 1)
        return flat_torus_construction(std::move(source), std::move(target), options, progress);
    if (source_genus && *source_genus >= 2)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has genus " + std::to_string(*source_genus) +
                                            ": maps between closed surfaces of genus 2 or more are not in yet "
                                            "(genus 0 and 1 are)");
    return sphere_construction(std::move(source), std::move(target), options, progress);
}

}  // namespace smap::surfacemap
