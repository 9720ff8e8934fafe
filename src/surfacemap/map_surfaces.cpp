#include "surfacemap/map_surfaces.h"

#include "core/error.h"
#include "core/timing.h"
#include "mesh/connectivity.h"
#include "mesh/topology_summary.h"
#include "surfacemap/curve_patch_map.h"
#include "surfacemap/map_json.h"
#include "surfacemap/pants_map.h"
#include "surfacemap/hyperbolic_map.h"
#include "surfacemap/torus_map.h"

#include <algorithm>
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

std::string counted(int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "; source cut into overlay cells where its image folded (...)", or nothing when it was not.
std::string fold_refinement_summary(const FoldRefinement& folds) {
    if (folds.added_vertices == 0) return "";
    return "; source cut into overlay cells where its image folded (" + std::to_string(folds.folded_before) +
           " triangles folded, " + std::to_string(folds.cut_faces) + " faces cut, +" +
           std::to_string(folds.added_vertices) + " vertices in " + std::to_string(folds.rounds) +
           (folds.rounds == 1 ? " round" : " rounds") +
           (folds.folded_after > 0 ? ", " + std::to_string(folds.folded_after) + " still folded" : "") + ")";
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
    summary += fold_refinement_summary(r.stats.fold_refinement);
    for (const auto* sphere : {&r.stats.source_sphere, &r.stats.target_sphere})
        if (sphere->added_vertices > 0)
            summary += std::string(sphere == &r.stats.source_sphere ? "; source" : "; target") +
                       " sphere map on a refinement (+" + std::to_string(sphere->added_vertices) + " vertices)";
    return summary;
}

BuiltMap sphere_construction(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                             const Genus0Options& options, const Progress& progress) {
    Genus0Map r = map_genus0(std::move(source), std::move(target), options, progress);
    BuiltMap built{std::move(r.map),
                   nlohmann::ordered_json::object(),
                   genus0_summary(r),
                   nlohmann::ordered_json::object(),
                   {},
                   {},
                   {},
                   {},
                   {}};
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
    BuiltMap built{std::move(r.map),
                   nlohmann::ordered_json::object(),
                   format("flat-torus map, conformal distortion %.4f", r.conformal_distortion),
                   nlohmann::ordered_json::object(),
                   {},
                   {},
                   {},
                   {},
                   {}};
    built.construction["construction"] = "flat-torus";
    built.construction.update(torus_json(r, options.landmarks.size()));
    built.timings["flat_torus_map"] = r.seconds;
    return built;
}

BuiltMap hyperbolic_construction(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                                 const MapOptions& options, const Progress& progress) {
    HyperbolicMapOptions hyperbolic;
    hyperbolic.landmarks = options.genus0.landmarks;
    hyperbolic.tolerance = options.relaxation_tolerance;
    hyperbolic.max_iterations = options.relaxation_max_iterations;
    hyperbolic.initial_map = options.initial_map;
    hyperbolic.handle_shift = options.handle_shift;
    hyperbolic.pairing = options.pairing;
    hyperbolic.fold_refinement_rounds = options.genus0.fold_refinement_rounds;
    HyperbolicMap r = map_hyperbolic(std::move(source), std::move(target), hyperbolic, progress);
    const HyperbolicMapStats& s = r.stats;
    BuiltMap built{
        std::move(r.map),
        nlohmann::ordered_json::object(),
        "hyperbolic harmonic map, genus " + std::to_string(s.genus) + ", from the " + s.initial_map +
            (s.handle_shift >= 0 ? " (handle shift " + std::to_string(s.handle_shift) + ")" : "") + " initial map, " +
            std::to_string(s.iterations) + " iterations" + format(", mean D' %.4f", s.history.back().mean_dilatation) +
            format(", max D' %.4f", s.history.back().max_dilatation) + (s.converged ? "" : " (not converged)") +
            (s.pairing.empty() ? "" : ", pairing " + s.pairing + " (" + s.pairing_origin + ")"),
        nlohmann::ordered_json::object(),
        s.history,
        s.source_loops,
        s.target_loops,
        {},
        {}};
    built.construction["construction"] = "hyperbolic";
    built.construction.update(hyperbolic_json(s, options.genus0.landmarks.size()));
    built.timings["uniformization"] = s.uniformization_seconds;
    built.timings["initial_map"] = s.initial_map_seconds;
    built.timings["relaxation"] = s.relaxation_seconds;
    built.timings["homotopy_class"] = s.class_seconds;
    return built;
}

BuiltMap curve_construction(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                            const MapOptions& options, const Progress& progress) {
    if (!options.genus0.landmarks.empty())
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "the map by feature curves takes no landmarks: the curves and where they start fix the correspondence");
    // Polylines are laid into their surface first; the map is then between the split surfaces.
    int laid_vertices[2] = {0, 0};
    const auto lay_in = [](std::shared_ptr<const Mesh>& mesh, const std::vector<std::vector<int>>& cycles,
                           const std::vector<std::vector<PathPoint>>& polylines, const char* name, int& added) {
        if (polylines.empty()) return cycles;
        if (!cycles.empty())
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 std::string(name) + ": feature curves are given both as vertex cycles and as polylines");
        PathsSplit split;
        try {
            split = split_along_closed_paths(*mesh, polylines);
        } catch (const Error& e) {
            throw Error(e.status(), std::string(name) + " " + e.what());
        }
        added = split.added_vertices;
        auto laid = std::make_shared<Mesh>(std::move(split.mesh));
        laid->name = mesh->name;
        mesh = std::move(laid);
        return split.cycles;
    };
    const int options_source_vertices = source->vertex_count();
    CurvePatchMapOptions curves;
    curves.source_curves =
        lay_in(source, options.source_curves, options.source_curve_points, "source", laid_vertices[0]);
    curves.target_curves =
        lay_in(target, options.target_curves, options.target_curve_points, "target", laid_vertices[1]);
    curves.pairing = options.curve_pairing;
    curves.turn_target_curves = options.turn_target_curves;
    curves.fold_refinement_rounds = options.genus0.fold_refinement_rounds;
    CurvePatchMap r = map_by_curves(std::move(source), std::move(target), curves, progress);
    const CurvePatchMapStats& s = r.stats;
    int disks = 0;
    for (const CurvePatch& p : s.patches) disks += p.kind == "disk";
    // The curves as loops (first vertex repeated), the target's in the source's order and run
    // the way they were matched, so loop i of both surfaces is one pair.
    std::vector<std::vector<int>> source_loops, target_loops;
    for (size_t i = 0; i < s.pairing.size(); ++i) {
        source_loops.push_back(curves.source_curves[i]);
        std::vector<int> partner = s.target_curves[size_t(s.pairing[i])];
        if (s.reversed[i]) std::reverse(partner.begin() + 1, partner.end());
        target_loops.push_back(std::move(partner));
    }
    for (auto* loops : {&source_loops, &target_loops})
        for (std::vector<int>& loop : *loops) loop.push_back(loop.front());
    BuiltMap built{std::move(r.map),
                   nlohmann::ordered_json::object(),
                   "piecewise map by " + std::to_string(s.pairing.size()) + " feature curves (" +
                       counted(disks, "disk", "disks") + ", " +
                       counted(int(s.patches.size()) - disks, "annulus", "annuli") + "), curves paired by " +
                       s.pairing_origin + fold_refinement_summary(s.fold_refinement),
                   nlohmann::ordered_json::object(),
                   {},
                   std::move(source_loops),
                   std::move(target_loops),
                   {},
                   {}};
    const size_t given = size_t(options_source_vertices);
    built.source_lambda_difference.assign(s.lambda_difference.begin(), s.lambda_difference.begin() + ptrdiff_t(given));
    built.source_curvature_difference.assign(s.curvature_difference.begin(),
                                             s.curvature_difference.begin() + ptrdiff_t(given));
    built.construction["construction"] = "curves";
    built.construction.update(curve_patch_json(s));
    built.construction["polyline_vertices"] = {{"source", laid_vertices[0]}, {"target", laid_vertices[1]}};
    built.timings["signatures"] = s.signature_seconds;
    built.timings["patch_layouts"] = s.layout_seconds;
    built.timings["point_location"] = s.table_seconds;
    built.timings["fold_refinement"] = s.fold_refinement_seconds;
    return built;
}

BuiltMap pants_construction(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                            const MapOptions& options, const Progress& progress) {
    const Clock::time_point start = Clock::now();
    PantsMapOptions pants;
    for (const Landmark& l : options.genus0.landmarks) pants.markers.push_back({l.source_vertex, l.target_vertex});
    pants.order = options.pants_order;
    pants.pairing = options.pairing;
    pants.surgery = options.surgery;
    pants.fold_refinement_rounds = options.genus0.fold_refinement_rounds;
    pants.relaxation_iterations = options.pants_relaxation_iterations;
    pants.source_guides = options.pants_source_guides;
    pants.target_guides = options.pants_target_guides;
    PantsMap r = map_by_pants(*source, *target, pants, progress);
    int cuts = 0;  // cycles inside the surface: cuts, waists, handle cycles
    for (const pants::Cycle& c : r.source.cycles)
        cuts += c.kind != pants::CycleKind::Boundary && c.kind != pants::CycleKind::Punch;
    BuiltMap built{std::move(r.map),
                   nlohmann::ordered_json::object(),
                   "pants map: " + std::to_string(r.source.pants.size()) + " pants and " + std::to_string(cuts) +
                       " cycles between them per surface, " + std::to_string(pants.markers.size()) + " markers, " +
                       std::to_string(2 * r.source.pants.size()) + " hexagons on each",
                   nlohmann::ordered_json::object(),
                   {},
                   {},
                   {},
                   {},
                   {}};
    built.construction["construction"] = "pants";
    built.construction.update(r.report);
    built.source_loops = std::move(r.source_cycles);
    built.target_loops = std::move(r.target_cycles);
    built.source_face_pants = std::move(r.source_face_pants);
    built.target_face_pants = std::move(r.target_face_pants);
    for (auto* loops : {&built.source_loops, &built.target_loops})
        for (std::vector<int>& loop : *loops) loop.push_back(loop.front());
    built.timings["pants_map"] = seconds_since(start);
    return built;
}

struct NamedMethod {
    MapMethod method;
    const char* name;
};
constexpr NamedMethod kMethods[] = {{MapMethod::Auto, "auto"},       {MapMethod::Sphere, "sphere"},
                                    {MapMethod::FlatTorus, "torus"}, {MapMethod::Hyperbolic, "hyperbolic"},
                                    {MapMethod::Curves, "curves"},   {MapMethod::Pants, "pants"}};

}  // namespace

const char* map_method_name(MapMethod method) {
    for (const NamedMethod& m : kMethods)
        if (m.method == method) return m.name;
    return "unknown";
}

MapMethod map_method_named(const std::string& name, const std::string& what) {
    if (name == "flat-torus") return MapMethod::FlatTorus;
    std::string known;
    for (const NamedMethod& m : kMethods) {
        if (name == m.name) return m.method;
        known += std::string(known.empty() ? "" : ", ") + m.name;
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown " + what + " '" + name + "': " + known);
}

BuiltMap map_surfaces(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target, const MapOptions& options,
                      const Progress& progress) {
    if (!source || !target) fail(SMAP_ERROR_INVALID_ARGUMENT, "map_surfaces: missing mesh");
    if (!options.surgery.empty() && (options.method == MapMethod::Auto || options.method == MapMethod::Pants))
        return pants_construction(std::move(source), std::move(target), options, progress);
    const std::optional<long> source_genus = closed_genus(*source), target_genus = closed_genus(*target);
    if (source_genus && target_genus && *source_genus != *target_genus)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has genus " + std::to_string(*source_genus) +
                                            " and the target genus " + std::to_string(*target_genus) +
                                            ": a map between closed surfaces needs the same genus on both");
    switch (options.method) {
        case MapMethod::Sphere:
            return sphere_construction(std::move(source), std::move(target), options.genus0, progress);
        case MapMethod::FlatTorus:
            return flat_torus_construction(std::move(source), std::move(target), options.genus0, progress);
        case MapMethod::Hyperbolic:
            return hyperbolic_construction(std::move(source), std::move(target), options, progress);
        case MapMethod::Curves:
            return curve_construction(std::move(source), std::move(target), options, progress);
        case MapMethod::Pants:
            return pants_construction(std::move(source), std::move(target), options, progress);
        case MapMethod::Auto:
            break;
    }
    if (!options.source_curves.empty() || !options.target_curves.empty() || !options.source_curve_points.empty() ||
        !options.target_curve_points.empty())
        return curve_construction(std::move(source), std::move(target), options, progress);
    // A closed torus source goes to the flat tori, a closed surface of higher genus to the
    // hyperbolic map; their checks name what is wrong with the target.
    if (source_genus && *source_genus == 1)
        return flat_torus_construction(std::move(source), std::move(target), options.genus0, progress);
    if (source_genus && *source_genus >= 2)
        return hyperbolic_construction(std::move(source), std::move(target), options, progress);
    return sphere_construction(std::move(source), std::move(target), options.genus0, progress);
}

}  // namespace smap::surfacemap
