#include "conformal/topology_check.h"

#include "core/error.h"
#include "mesh/topology_summary.h"

namespace smap::conformal {

static std::string plural(long count, const char* singular, const char* plural_form) {
    return std::to_string(count) + " " + (count == 1 ? singular : plural_form);
}

void require_topology(const Mesh& mesh, const Connectivity& connectivity, int genus, int boundary_loops,
                      const std::string& what) {
    const TopologySummary s = summarize_topology(mesh, connectivity);
    if (s.component_count == 1 && s.genus == genus && s.boundary_loop_count == boundary_loops &&
        s.isolated_vertex_count == 0)
        return;
    std::string found = "got ";
    if (s.component_count == 1)
        found += "genus " + std::to_string(s.genus) + ", ";
    found += plural(s.boundary_loop_count, "boundary loop", "boundary loops") + ", " +
             plural(s.component_count, "component", "components");
    if (s.isolated_vertex_count > 0)
        found += ", " + plural(s.isolated_vertex_count, "vertex", "vertices") + " used by no face";
    fail(SMAP_ERROR_WRONG_TOPOLOGY, what + "; " + found);
}

}  // namespace smap::conformal
