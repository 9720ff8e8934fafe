// smap surfacemap: the map between two closed surfaces of the same genus, whatever the genus.
//
// The one place that chooses the construction: genus 0 through the conformal sphere maps
// (genus0_map.h), genus 1 through the flat tori (torus_map.h). Two closed surfaces of different
// genus are refused naming both genera, a source of genus >= 2 naming its genus. Otherwise the
// source decides: a closed torus goes to the flat tori, anything else (genus 0, boundaries,
// several components) to the genus-0 construction, and their checks name what is wrong with
// which surface. The CLI, the C ABI and the JS wrapper call this and print what it says: how the map
// was made (the report's construction section, and one line for people) and what each stage
// took.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/surface_map.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace smap::surfacemap {

struct BuiltMap {
    SurfaceMap map;
    // {"construction": "sphere", "alignment", "sphere_maps", "fold_refinement"} (map_json.h's
    // genus0_json) or {"construction": "flat-torus", ...torus_json}.
    nlohmann::ordered_json construction;
    std::string summary;             // e.g. "principal-axes alignment: ..." or "flat-torus map, ..."
    nlohmann::ordered_json timings;  // seconds per stage, by stage name
};

// options.sphere and options.fold_refinement_rounds apply to genus 0; the landmarks to both
// (genus 1: only the translation is fitted to them).
BuiltMap map_surfaces(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                      const Genus0Options& options = {}, const Progress& progress = {});

}  // namespace smap::surfacemap
