// smap surfacemap: the MAP.json and landmark file formats.
//
// MAP.json (format version 1; stable, new keys may be added but none removed or changed):
//   {
//     "format": "smap-map", "version": 1,
//     "source": {"vertex_count": V1, "face_count": F1, "input_vertex_count": N1},
//     "target": {"vertex_count": V2, "face_count": F2, "input_vertex_count": N2},
//     "forward": {"face": [f, ...], "barycentric": [[b0, b1, b2], ...]},
//     "inverse": {"face": [f, ...], "barycentric": [[b0, b1, b2], ...]},
//     "quality": {...}                         (optional, as in the report)
//   }
// forward has one entry per source vertex, in the source's vertex order: the face of the
// TARGET holding its image and the barycentric coordinates there (weights of that face's
// corners 0, 1, 2). inverse has one entry per target vertex: a face of the SOURCE and
// coordinates. Faces are 0-based indices into the meshes' face lists as loaded; where the map
// refined its source (fold_refinement.h), into the refined source's, whose first N1 vertices are
// the loaded source's, in order (N1 = V1 otherwise; a document without the key means N1 = V1);
// the same for N2 where the target is such a refinement (the inverse of a refined map).
//
// Landmarks L.json: [[source_vertex, target_vertex], ...], 0-based vertex indices.
#pragma once

#include "surfacemap/alignment.h"
#include "surfacemap/curve_patch_map.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/hyperbolic_map.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/torus_map.h"
#include "mesh/surface_point.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace smap::surfacemap {

struct MapTables {
    int source_vertex_count = 0, source_face_count = 0;
    int source_input_vertex_count = 0;  // leading source vertices that are the loaded mesh's
    int target_vertex_count = 0, target_face_count = 0;
    int target_input_vertex_count = 0;  // leading target vertices that are the loaded mesh's
    std::vector<SurfacePoint> forward;  // per source vertex, on the target
    std::vector<SurfacePoint> inverse;  // per target vertex, on the source
};

nlohmann::ordered_json map_tables_json(const MapTables& tables);
// Parses and checks a MAP.json document (counts, face ranges, coordinates finite and summing
// to 1 within 1e-6); SMAP_ERROR_PARSE naming the offending entry.
MapTables parse_map_tables(const nlohmann::json& document);

// The report sections shared by the CLI and the C ABI (non-finite numbers become null).
nlohmann::ordered_json quality_json(const MapQuality& quality);
// {"alignment": {...}, "sphere_maps": {"source": {...}, "target": {...}}, "fold_refinement":
// {"folded_before", "folded_after", "rounds", "cut_faces", "added_vertices"}}; without landmarks the
// alignment has the rotation and how it was chosen (AlignmentChoice: "candidate",
// "shape_distance", "runner_up", "runner_up_shape_distance" (null when there was no search),
// "candidates", "refinement_degrees", "pose_kept", "source_axes", "target_axes").
// {"folded_before", "folded_after", "rounds", "cut_faces", "added_vertices"}.
nlohmann::ordered_json fold_refinement_json(const FoldRefinement& refinement);
nlohmann::ordered_json genus0_json(const Alignment& alignment, const Genus0Stats& stats, size_t landmark_count);
// {"source_modulus", "target_modulus", "conformal_distortion", "basis_change" (2 x 2, source to
// target lattice coordinates), "landmarks"}.
nlohmann::ordered_json torus_json(const TorusMap& map, size_t landmark_count);

// {"genus", "initial_map" ("closest point" or "4g-gon"), "closest_point_discontinuous_faces" (why
// the 4g-gon was used, when it was), "handle_shift" (the 4g-gon's), "shift_energies" (the relaxed
// energy of every shift, when the least one was chosen), "alignment": {"candidate", "relative_distance", "scale"},
// "clamped_weights", "iterations", "converged", "tolerance", "energy": {"initial", "final"},
// "dilatation": {"mean", "max"} (D' of the final map), "history": [{"energy", "mean_dilatation",
// "max_dilatation", "step"}, ...] (entry 0: the initial map), "certificate": {"flipped_triangles",
// "degenerate_triangles", "image_area", "target_area", "vertices_not_wound_once", "bijective"},
// "target_refined_vertices", "landmarks"}.
nlohmann::ordered_json hyperbolic_json(const HyperbolicMapStats& stats, size_t landmark_count);
// {"pairing" (per source curve its target curve), "pairing_origin" ("caller" or "signatures"),
// "signature_distances" (the cost matrix, rows the source's curves; signatures only),
// "reversed" (per source curve: its target curve runs the other way), "target_starts" (per
// source curve, the target vertex its first vertex goes onto), "split_edges": {"source",
// "target"} (edges split before the layouts), "patches": [{"kind"
// ("disk" or "annulus"), "source_curves", "source_faces", "target_faces", "weights": {"source",
// "target"}, "layout_flips": {"source", "target"}, "twist": {"source", "target"} (annuli)}, ...],
// "fold_refinement": {"folded_before", "folded_after", "rounds", "cut_faces", "added_vertices"} (the
// source cut into overlay cells where its straight image triangles folded)}.
nlohmann::ordered_json curve_patch_json(const CurvePatchMapStats& stats);
// The tables of a map.
MapTables map_tables(const SurfaceMap& map);

// Parses the landmark file's text; SMAP_ERROR_PARSE naming the offending entry.
std::vector<Landmark> parse_landmarks(const std::string& text);

}  // namespace smap::surfacemap
