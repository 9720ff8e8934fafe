// smap surfacemap: the map between two closed surfaces of the same genus, whatever the genus.
//
// The one place that chooses the construction: genus 0 through the conformal sphere maps
// (genus0_map.h), genus 1 through the flat tori (torus_map.h), genus >= 2 through the harmonic
// map under the target's hyperbolic metric (hyperbolic_map.h). Two closed surfaces of different
// genus are refused naming both genera. Feature curves given on both surfaces choose the
// piecewise map by curves (curve_patch_map.h, genus 0). The pants map (pants_map.h) is made
// when it is asked for, with the landmarks as its markers. Otherwise the source decides: a closed torus goes to
// the flat tori, a closed surface of higher genus to the hyperbolic map, anything else (genus 0,
// boundaries, several components) to the genus-0 construction, and their checks name what is
// wrong with which surface. The CLI, the C ABI and the JS wrapper call this and print what it says: how the map
// was made (the report's construction section, and one line for people) and what each stage
// took.
#pragma once

#include "core/progress.h"
#include "mesh/editing.h"
#include "mesh/mesh.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/hyperbolic_map.h"
#include "surfacemap/pants_map.h"
#include "surfacemap/surface_map.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace smap::surfacemap {

struct BuiltMap {
    SurfaceMap map;
    // {"construction": "sphere", "alignment", "sphere_maps", "fold_refinement"} (map_json.h's
    // genus0_json) or {"construction": "flat-torus", ...torus_json}.
    nlohmann::ordered_json construction;
    std::string summary;             // e.g. "principal-axes alignment: ..." or "flat-torus map, ..."
    nlohmann::ordered_json timings;  // seconds per stage, by stage name
    // Genus >= 2: the relaxation's record per iteration ([0]: the initial map) and the two
    // surfaces' homology basis loops (handles, then tunnels; closed vertex paths on the inputs).
    // Curves: the feature curves as loops, the target's in the order and direction they were
    // matched to the source's.
    std::vector<HyperbolicIteration> history;
    std::vector<std::vector<int>> source_loops, target_loops;
    // Curves: per vertex of the source as given, the two terms of the patches' matching-energy
    // integrand (curve_patch_map.h), the difference field of figure 10.
    std::vector<double> source_lambda_difference, source_curvature_difference;
    // Pants: per face of the map's source and target, its pants (pants_map.h).
    std::vector<int> source_face_pants, target_face_pants;
};

// The construction: by genus (Auto), or the one named, which then refuses surfaces of another
// genus with its own checks.
enum class MapMethod { Auto = 0, Sphere = 1, FlatTorus = 2, Hyperbolic = 3, Curves = 4, Pants = 5 };
const char* map_method_name(MapMethod method);
// "auto", "sphere", "torus" (or "flat-torus"), "hyperbolic", "curves", "pants"; SMAP_ERROR_INVALID_ARGUMENT naming
// `what` and the known names otherwise.
MapMethod map_method_named(const std::string& name, const std::string& what = "map method");

struct MapOptions {
    MapMethod method = MapMethod::Auto;
    // genus0.sphere and genus0.fold_refinement_rounds apply to genus 0 (the rounds to the maps by
    // curves and by pants as well); genus0.landmarks to every construction (genus 1: only the translation is
    // fitted to them; genus >= 2: held fixed).
    Genus0Options genus0;
    // The relaxation of genus >= 2 (hyperbolic_map.h).
    double relaxation_tolerance = 1e-6;
    int relaxation_max_iterations = 200;
    InitialMap initial_map = InitialMap::Auto;
    int handle_shift = -1;
    std::vector<int> pairing;  // genus >= 2: signed 1-based target handle per source handle (homotopy_class.h)
    // Feature curves (closed vertex cycles) on both surfaces: given, Auto makes the piecewise map
    // by curves (curve_patch_map.h); curve_pairing: per source curve its target curve, or empty
    // for the signatures' assignment.
    std::vector<std::vector<int>> source_curves, target_curves;
    // Or the curves as closed polylines of surface points (points on edges allowed, mesh/editing.h's
    // PathPoint), in place of the vertex cycles of that surface: the surface is split along them
    // first (split_along_closed_paths), and the map is between the split surfaces, whose first
    // vertices are the input's.
    std::vector<std::vector<PathPoint>> source_curve_points, target_curve_points;
    std::vector<int> curve_pairing;
    bool turn_target_curves = true;  // curve_patch_map.h
    // Pants: the decompositions' queue order (pants/pants_decomposition.h); the markers are
    // genus0.landmarks.
    std::vector<int> pants_order;
    // Pants: surgery points (pants_map.h), pairs of source vertices, one per target handle the
    // source lacks; given, Auto makes the pants map, and the genera may differ by their number.
    std::vector<std::pair<int, int>> surgery;
    // Pants: guiding curves of each surface's decomposition (pants_map.h).
    std::vector<pants::DecompositionOptions::Guide> pants_source_guides, pants_target_guides;
    // Pants: the relaxation of each hexagon (pants_map.h), at most this many steps; 0: none.
    int pants_relaxation_iterations = kPantsRelaxationIterations;
};

BuiltMap map_surfaces(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                      const MapOptions& options = {}, const Progress& progress = {});

}  // namespace smap::surfacemap
