#include "surfacemap/map_json.h"

#include "core/error.h"
#include "surfacemap/refinement_link.h"

#include <cmath>

namespace smap::surfacemap {

namespace {

nlohmann::ordered_json points_json(const std::vector<SurfacePoint>& points) {
    nlohmann::ordered_json faces = nlohmann::ordered_json::array();
    nlohmann::ordered_json bary = nlohmann::ordered_json::array();
    for (const SurfacePoint& p : points) {
        faces.push_back(p.face);
        bary.push_back({p.bary[0], p.bary[1], p.bary[2]});
    }
    nlohmann::ordered_json j;
    j["face"] = std::move(faces);
    j["barycentric"] = std::move(bary);
    return j;
}

int count_of(const nlohmann::json& document, const char* mesh, const char* key) {
    const auto it = document.find(mesh);
    if (it == document.end() || !it->is_object() || !it->contains(key) || !(*it)[key].is_number_integer() ||
        (*it)[key].get<long long>() < 0 || (*it)[key].get<long long>() > INT32_MAX)
        fail(SMAP_ERROR_PARSE, std::string("MAP.json: missing or invalid ") + mesh + "." + key);
    return (*it)[key].get<int>();
}

std::vector<SurfacePoint> parse_points(const nlohmann::json& document, const char* key, int expected, int face_count) {
    const auto it = document.find(key);
    if (it == document.end() || !it->is_object())
        fail(SMAP_ERROR_PARSE, std::string("MAP.json: missing object \"") + key + "\"");
    const nlohmann::json& faces = (*it)["face"];
    const nlohmann::json& bary = (*it)["barycentric"];
    if (!faces.is_array() || !bary.is_array())
        fail(SMAP_ERROR_PARSE, std::string("MAP.json: ") + key + " needs arrays \"face\" and \"barycentric\"");
    if (faces.size() != size_t(expected) || bary.size() != size_t(expected))
        fail(SMAP_ERROR_PARSE, std::string("MAP.json: ") + key + " has " + std::to_string(faces.size()) +
                                   " faces and " + std::to_string(bary.size()) + " coordinates, expected " +
                                   std::to_string(expected));
    std::vector<SurfacePoint> points(static_cast<size_t>(expected));
    for (size_t i = 0; i < points.size(); ++i) {
        const std::string where = std::string("MAP.json: ") + key + " entry " + std::to_string(i);
        if (!faces[i].is_number_integer() || faces[i].get<long long>() < 0 || faces[i].get<long long>() >= face_count)
            fail(SMAP_ERROR_PARSE, where + ": face is not an index below " + std::to_string(face_count));
        points[i].face = faces[i].get<int>();
        if (!bary[i].is_array() || bary[i].size() != 3)
            fail(SMAP_ERROR_PARSE, where + ": barycentric coordinates must be an array of 3 numbers");
        for (size_t k = 0; k < 3; ++k) {
            if (!bary[i][k].is_number()) fail(SMAP_ERROR_PARSE, where + ": barycentric coordinate is not a number");
            points[i].bary[Eigen::Index(k)] = bary[i][k].get<double>();
        }
        if (!points[i].bary.allFinite() || std::abs(points[i].bary.sum() - 1.0) > 1e-6)
            fail(SMAP_ERROR_PARSE, where + ": barycentric coordinates must be finite and sum to 1");
    }
    return points;
}

nlohmann::ordered_json number(double x) {
    return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
}

nlohmann::ordered_json sphere_json(const SphereMapSummary& s) {
    nlohmann::ordered_json j;
    j["method"] = s.method;
    j["iterations"] = s.iterations;
    j["residual"] = number(s.residual);
    j["converged"] = s.converged;
    j["added_vertices"] = s.added_vertices;
    return j;
}

}  // namespace

nlohmann::ordered_json quality_json(const MapQuality& q) {
    nlohmann::ordered_json j;
    j["mean_dilatation"] = number(q.mean_dilatation);
    j["max_dilatation"] = number(q.max_dilatation);
    j["area_ratio"] = number(q.area_ratio);
    j["mean_area_distortion"] = number(q.mean_area_distortion);
    j["max_area_distortion"] = number(q.max_area_distortion);
    j["flipped_triangles"] = q.flipped_triangles;
    j["degenerate_triangles"] = q.degenerate_triangles;
    j["harmonic_energy"] = number(q.harmonic_energy);
    j["conformal_energy_ratio"] = number(q.conformal_energy_ratio);
    j["round_trip_error"] = number(q.round_trip_error);
    j["point_location_misses"] = q.forward_misses + q.inverse_misses;
    j["domain_flipped_triangles"] = q.domain_flipped_triangles;
    j["domain_overlap"] = number(q.domain_overlap);
    j["bijective"] = q.bijective;
    j["verdict"] = q.verdict;
    return j;
}

nlohmann::ordered_json fold_refinement_json(const FoldRefinement& r) {
    return nlohmann::ordered_json{{"folded_before", r.folded_before},
                                  {"folded_after", r.folded_after},
                                  {"rounds", r.rounds},
                                  {"cut_faces", r.cut_faces},
                                  {"added_vertices", r.added_vertices}};
}

nlohmann::ordered_json genus0_json(const Alignment& a, const Genus0Stats& stats, size_t landmark_count) {
    nlohmann::ordered_json alignment;
    alignment["method"] = a.method;
    alignment["landmarks"] = landmark_count;
    if (landmark_count == 0) {
        alignment["principal_axes_used"] = a.principal_axes_used;
        nlohmann::ordered_json rotation = nlohmann::ordered_json::array();
        for (int i = 0; i < 3; ++i) rotation.push_back({a.rotation(i, 0), a.rotation(i, 1), a.rotation(i, 2)});
        alignment["rotation"] = rotation;
        // How the rotation was chosen (alignment.h): the winning candidate, its shape distance,
        // and the best alternative at least 30 degrees away (close scores: a near-symmetric pair).
        const AlignmentChoice& c = a.choice;
        alignment["candidate"] = c.candidate;
        alignment["shape_distance"] = number(c.score);
        alignment["runner_up"] = c.runner_up;
        alignment["runner_up_shape_distance"] = number(c.runner_up_score);
        alignment["candidates"] = c.candidates;
        alignment["refinement_degrees"] = number(c.refinement_degrees);
        alignment["pose_kept"] = c.pose_kept;
        alignment["source_axes"] = c.source_axes;
        alignment["target_axes"] = c.target_axes;
    } else {
        alignment["landmark_rms_residual"] = number(a.landmark_rms_residual);
        alignment["landmark_max_residual"] = number(a.landmark_max_residual);
        alignment["warp_steps"] = a.warp_steps;
    }
    nlohmann::ordered_json j;
    j["alignment"] = alignment;
    j["sphere_maps"] = {{"source", sphere_json(stats.source_sphere)}, {"target", sphere_json(stats.target_sphere)}};
    j["fold_refinement"] = fold_refinement_json(stats.fold_refinement);
    return j;
}

nlohmann::ordered_json torus_json(const TorusMap& map, size_t landmark_count) {
    nlohmann::ordered_json j;
    j["source_modulus"] = number(map.source_modulus);
    j["target_modulus"] = number(map.target_modulus);
    j["conformal_distortion"] = number(map.conformal_distortion);
    j["basis_change"] = {{map.basis_change(0, 0), map.basis_change(0, 1)},
                         {map.basis_change(1, 0), map.basis_change(1, 1)}};
    j["landmarks"] = landmark_count;
    return j;
}

nlohmann::ordered_json curve_patch_json(const CurvePatchMapStats& stats) {
    nlohmann::ordered_json j;
    j["pairing"] = stats.pairing;
    j["pairing_origin"] = stats.pairing_origin;
    if (!stats.cost.empty()) {
        const size_t k = stats.pairing.size();
        nlohmann::ordered_json rows = nlohmann::ordered_json::array();
        for (size_t i = 0; i < k; ++i) {
            nlohmann::ordered_json row = nlohmann::ordered_json::array();
            for (size_t c = 0; c < k; ++c) row.push_back(number(stats.cost[i * k + c]));
            rows.push_back(std::move(row));
        }
        j["signature_distances"] = std::move(rows);
    }
    nlohmann::ordered_json reversed = nlohmann::ordered_json::array();
    for (char r : stats.reversed) reversed.push_back(r != 0);
    j["reversed"] = std::move(reversed);
    nlohmann::ordered_json starts = nlohmann::ordered_json::array();
    for (size_t i = 0; i < stats.pairing.size() && !stats.target_curves.empty(); ++i)
        starts.push_back(stats.target_curves[size_t(stats.pairing[i])].front());
    j["target_starts"] = std::move(starts);
    j["unturned_curves"] = stats.unturned_curves;
    j["split_edges"] = {{"source", stats.source_split_edges}, {"target", stats.target_split_edges}};
    nlohmann::ordered_json patches = nlohmann::ordered_json::array();
    double lambda_energy = 0.0, curvature_energy = 0.0;
    for (const CurvePatch& p : stats.patches) {
        nlohmann::ordered_json patch;
        patch["kind"] = p.kind;
        patch["source_curves"] = p.source_curves;
        patch["source_faces"] = p.source_faces;
        patch["target_faces"] = p.target_faces;
        patch["weights"] = {{"source", p.source_weights}, {"target", p.target_weights}};
        patch["layout_flips"] = {{"source", p.source_layout_flips}, {"target", p.target_layout_flips}};
        if (p.kind == "annulus") patch["twist"] = {{"source", number(p.twist)}, {"target", number(p.target_twist)}};
        patch["matching_energy"] = {{"lambda", number(p.lambda_energy)}, {"curvature", number(p.curvature_energy)}};
        patches.push_back(std::move(patch));
        lambda_energy += p.lambda_energy;
        curvature_energy += p.curvature_energy;
    }
    j["patches"] = std::move(patches);
    j["matching_energy"] = {{"lambda", number(lambda_energy)}, {"curvature", number(curvature_energy)}};
    j["fold_refinement"] = fold_refinement_json(stats.fold_refinement);
    return j;
}

nlohmann::ordered_json hyperbolic_json(const HyperbolicMapStats& stats, size_t landmark_count) {
    nlohmann::ordered_json j;
    j["genus"] = stats.genus;
    j["fold_refinement"] = fold_refinement_json(stats.fold_refinement);
    j["initial_map"] = stats.initial_map;
    if (stats.closest_point_discontinuous_faces > 0)
        j["closest_point_discontinuous_faces"] = stats.closest_point_discontinuous_faces;
    if (stats.handle_shift >= 0) j["handle_shift"] = stats.handle_shift;
    if (!stats.shift_energies.empty()) {
        nlohmann::ordered_json energies = nlohmann::ordered_json::array();
        for (double e : stats.shift_energies) energies.push_back(number(e));
        j["shift_energies"] = std::move(energies);
    }
    j["alignment"] = {{"candidate", stats.alignment.candidate},
                      {"relative_distance", number(stats.alignment.relative_distance)},
                      {"scale", number(stats.alignment.scale)}};
    if (!stats.homology_action.empty()) {
        nlohmann::ordered_json homotopy;
        homotopy["pairing"] =
            stats.pairing.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(stats.pairing);
        homotopy["origin"] = stats.pairing_origin;
        homotopy["positional_pairing"] = stats.positional_pairing;
        homotopy["twists"] = stats.twists;
        homotopy["homology_action"] = stats.homology_action;
        homotopy["source_loop_lengths"] = nlohmann::ordered_json::array();
        for (const auto& loop : stats.source_loops) homotopy["source_loop_lengths"].push_back(loop.size() - 1);
        homotopy["target_loop_lengths"] = nlohmann::ordered_json::array();
        for (const auto& loop : stats.target_loops) homotopy["target_loop_lengths"].push_back(loop.size() - 1);
        j["homotopy_class"] = std::move(homotopy);
    }
    if (!stats.class_failure.empty()) j["homotopy_class_failure"] = stats.class_failure;
    if (!stats.positional_pairing_failure.empty()) j["positional_pairing_failure"] = stats.positional_pairing_failure;
    j["clamped_weights"] = stats.clamped_weights;
    j["iterations"] = stats.iterations;
    j["converged"] = stats.converged;
    j["tolerance"] = number(stats.tolerance);
    j["energy"] = {{"initial", number(stats.history.front().energy)}, {"final", number(stats.history.back().energy)}};
    j["dilatation"] = {{"mean", number(stats.history.back().mean_dilatation)},
                       {"max", number(stats.history.back().max_dilatation)}};
    nlohmann::ordered_json history = nlohmann::ordered_json::array();
    for (const HyperbolicIteration& it : stats.history)
        history.push_back({{"energy", number(it.energy)},
                           {"mean_dilatation", number(it.mean_dilatation)},
                           {"max_dilatation", number(it.max_dilatation)},
                           {"step", number(it.step)}});
    j["history"] = std::move(history);
    j["certificate"] = {{"flipped_triangles", stats.flipped_triangles},
                        {"degenerate_triangles", stats.degenerate_triangles},
                        {"image_area", number(stats.image_area)},
                        {"target_area", number(stats.target_area)},
                        {"vertices_not_wound_once", stats.vertices_not_wound_once},
                        {"bijective", stats.bijective}};
    j["target_refined_vertices"] = stats.target_refined_vertices;
    j["landmarks"] = landmark_count;
    return j;
}

MapTables map_tables(const SurfaceMap& map) {
    MapTables t;
    t.source_vertex_count = map.source().vertex_count();
    t.source_face_count = map.source().face_count();
    t.source_input_vertex_count = t.source_vertex_count;
    const SurfaceMap::Step& first = map.steps().front();
    if (first.reversed)
        if (const auto* refined = dynamic_cast<const RefinementLink*>(first.link.get()))
            t.source_input_vertex_count = refined->mesh_a()->vertex_count();
    t.target_vertex_count = map.target().vertex_count();
    t.target_face_count = map.target().face_count();
    t.target_input_vertex_count = t.target_vertex_count;
    const SurfaceMap::Step& last = map.steps().back();
    if (!last.reversed)
        if (const auto* refined = dynamic_cast<const RefinementLink*>(last.link.get()))
            t.target_input_vertex_count = refined->mesh_a()->vertex_count();
    t.forward = map.forward();
    t.inverse = map.inverse();
    return t;
}

nlohmann::ordered_json map_tables_json(const MapTables& t) {
    nlohmann::ordered_json j;
    j["format"] = "smap-map";
    j["version"] = 1;
    j["source"] = {{"vertex_count", t.source_vertex_count},
                   {"face_count", t.source_face_count},
                   {"input_vertex_count", t.source_input_vertex_count}};
    j["target"] = {{"vertex_count", t.target_vertex_count},
                   {"face_count", t.target_face_count},
                   {"input_vertex_count", t.target_input_vertex_count}};
    j["forward"] = points_json(t.forward);
    j["inverse"] = points_json(t.inverse);
    return j;
}

namespace {

// A side's input_vertex_count: its leading vertices that are the loaded mesh's (all of them when
// the key is absent), never more than its vertex count.
int input_count_of(const nlohmann::json& document, const char* side, int vertex_count) {
    if (!document[side].contains("input_vertex_count")) return vertex_count;
    const int count = count_of(document, side, "input_vertex_count");
    if (count > vertex_count)
        fail(SMAP_ERROR_PARSE, std::string("MAP.json: ") + side + ".input_vertex_count " + std::to_string(count) +
                                   " exceeds " + side + ".vertex_count " + std::to_string(vertex_count));
    return count;
}

}  // namespace

MapTables parse_map_tables(const nlohmann::json& document) {
    if (!document.is_object() || document.value("format", "") != "smap-map")
        fail(SMAP_ERROR_PARSE, "MAP.json: not an smap map (\"format\" must be \"smap-map\")");
    if (!document.contains("version") || !document["version"].is_number_integer() ||
        document["version"].get<int>() != 1)
        fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "MAP.json: unsupported version (this library reads version 1)");
    MapTables t;
    t.source_vertex_count = count_of(document, "source", "vertex_count");
    t.source_face_count = count_of(document, "source", "face_count");
    t.source_input_vertex_count = input_count_of(document, "source", t.source_vertex_count);
    t.target_vertex_count = count_of(document, "target", "vertex_count");
    t.target_face_count = count_of(document, "target", "face_count");
    t.target_input_vertex_count = input_count_of(document, "target", t.target_vertex_count);
    t.forward = parse_points(document, "forward", t.source_vertex_count, t.target_face_count);
    t.inverse = parse_points(document, "inverse", t.target_vertex_count, t.source_face_count);
    return t;
}

std::vector<Landmark> parse_landmarks(const std::string& text) {
    nlohmann::json document;
    try {
        document = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        fail(SMAP_ERROR_PARSE, std::string("landmarks: not valid JSON (") + e.what() + ")");
    }
    if (!document.is_array())
        fail(SMAP_ERROR_PARSE, "landmarks: expected an array of [source_vertex, target_vertex] pairs");
    std::vector<Landmark> landmarks;
    for (size_t i = 0; i < document.size(); ++i) {
        const nlohmann::json& pair = document[i];
        auto index = [&](size_t k) {
            if (!pair[k].is_number_integer() || pair[k].get<long long>() < 0 || pair[k].get<long long>() > INT32_MAX)
                fail(SMAP_ERROR_PARSE, "landmarks: entry " + std::to_string(i) + " needs two vertex indices >= 0");
            return pair[k].get<int>();
        };
        if (!pair.is_array() || pair.size() != 2)
            fail(SMAP_ERROR_PARSE,
                 "landmarks: entry " + std::to_string(i) + " is not a [source_vertex, target_vertex] pair");
        landmarks.push_back(Landmark{index(0), index(1)});
    }
    return landmarks;
}

}  // namespace smap::surfacemap
