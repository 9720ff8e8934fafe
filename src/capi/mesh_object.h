// smap C ABI: the object behind an smap_mesh handle, shared by every src/capi file that takes
// a mesh. Modules never see it; they take smap::Mesh.
#pragma once

#include "capi/capi_internal.h"
#include "io/io.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"
#include "mesh/validation.h"

#include <memory>
#include <string>

struct smap_mesh;  // opaque in the header; never defined: handles are registry ids

namespace smap::capi {

struct MeshObject {
    Mesh mesh;                     // always valid (passed prepare_mesh)
    std::string repair_report;
    io::LoadReport load_report;     // from the file it was loaded from (empty otherwise)
    std::string load_report_text;   // io::load_report_lines, one per line
    mutable std::unique_ptr<Connectivity> connectivity_cache;
    uint64_t revision = 0;  // counts edits (smap_mesh_set_*), so that products made from the mesh know their own

    const Connectivity& connectivity() const {
        if (!connectivity_cache) connectivity_cache = std::make_unique<Connectivity>(mesh);
        return *connectivity_cache;
    }
    void modified() {
        connectivity_cache.reset();
        ++revision;
    }
};

inline MeshObject& mesh_object(const smap_mesh* handle, const char* argument = "mesh") {
    return resolve<MeshObject>(handle, Kind::Mesh, argument);
}

// Validates `mesh` with `options` and returns a new caller-owned handle; `load` is what loading
// the mesh reported, if it was loaded.
smap_mesh* new_mesh_handle(const Mesh& mesh, const MeshOptions& options = {}, const io::LoadReport* load = nullptr);

// A new caller-owned handle for a mesh the library made and vouches for without validating it
// again (a refinement of a valid mesh, whose cells can be far smaller than its triangles, or a
// map's image on the same faces).
smap_mesh* new_unchecked_mesh_handle(Mesh mesh);

MeshOptions mesh_options_from(const smap_mesh_options* options);

}  // namespace smap::capi
