// smap command line: the mesh-reading options every command that takes a mesh accepts.
//
//   --repair               apply every safe repair (SMAP_REPAIR_* in smap.h): drop unreferenced
//                          vertices, weld duplicates, drop degenerate and duplicate faces, orient
//   --weld-tolerance T     absolute distance for welding (default 0: bitwise-equal positions)
//
// Without --repair the mesh is validated strictly, as every library entry point does.
#pragma once

#include "commands.h"
#include "io/io.h"
#include "mesh/validation.h"

#include <string>

namespace smap::cli {

// Removes the options above from args and returns the validation options they ask for.
MeshOptions take_mesh_options(Args& args);

// Usage text of those options, for Command::usage.
inline constexpr const char* kMeshOptionsUsage = "[--repair [--weld-tolerance T]]";

// Loads `path` (format by extension), repairs as asked and validates; throws Error naming the
// file. The repair lines go to *report when given. Load warnings (a missing material library)
// are printed to stderr.
Mesh load_valid_mesh(const std::string& path, const MeshOptions& options, std::string* report = nullptr);

// Prints the load report's warnings to stderr as "smap: warning: PATH: ...".
void print_load_warnings(const std::string& path, const io::LoadReport& load);

}  // namespace smap::cli
