// smap C ABI: the object behind an smap_mesh handle, shared by every src/capi file that takes
// a mesh. Modules never see it; they take smap::Mesh.
#pragma once

#include "capi/capi_internal.h"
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
    mutable std::unique_ptr<Connectivity> connectivity_cache;

    const Connectivity& connectivity() const {
        if (!connectivity_cache) connectivity_cache = std::make_unique<Connectivity>(mesh);
        return *connectivity_cache;
    }
    void modified() { connectivity_cache.reset(); }
};

inline MeshObject& mesh_object(const smap_mesh* handle, const char* argument = "mesh") {
    return resolve<MeshObject>(handle, Kind::Mesh, argument);
}

// Validates `mesh` with `options` and returns a new caller-owned handle.
smap_mesh* new_mesh_handle(const Mesh& mesh, const MeshOptions& options = {});

MeshOptions mesh_options_from(const smap_mesh_options* options);

}  // namespace smap::capi
