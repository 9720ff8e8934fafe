// smap CLI: guiding curves (dissertation 4.4.6) from JSON, for `smap decompose --guides` and
// `smap map|transfer|morph --method pants --guides`.
//
// A guide is {"cycle": C, "vertices": [v, ...]} or {"cycle": C, "points": [[x, y, z], ...]},
// optionally with "strength" and "radius" (pants/pants_decomposition.h's Guide): it steers cycle C
// of the decomposition towards its sketch. SMAP_ERROR_INVALID_ARGUMENT naming the file and the
// guide for anything else.
#pragma once

#include "json_report.h"

#include "mesh/mesh.h"
#include "pants/pants_decomposition.h"
#include "surfacemap/map_surfaces.h"

#include <string>
#include <vector>

namespace smap::cli {

// An array of guides, their vertices read as `mesh`'s positions; `where` names it in messages.
std::vector<pants::DecompositionOptions::Guide> guides_of(const Json& all, const Mesh& mesh, const std::string& where);
// G.json: an array of guides on `mesh`.
std::vector<pants::DecompositionOptions::Guide> read_guides(const std::string& path, const Mesh& mesh);
// G.json for a pants map: {"source": [guides on the source], "target": [guides on the target]}
// (either may be left out), into the map options' pants_source_guides and pants_target_guides.
void read_map_guides(const std::string& path, const Mesh& source, const Mesh& target, surfacemap::MapOptions& options);

}  // namespace smap::cli
