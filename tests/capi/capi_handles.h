// Owners of C ABI handles for the C ABI tests: each destroys its handle when it goes out of scope,
// as a C++ caller of the ABI would.
#pragma once

#include <smap.h>

namespace smap::test {

struct MeshHandle {
    smap_mesh* mesh = nullptr;
    ~MeshHandle() { smap_mesh_destroy(mesh); }
};

struct MapHandle {
    smap_map* map = nullptr;
    ~MapHandle() { smap_map_destroy(map); }
};

struct LoopsHandle {
    smap_loops* loops = nullptr;
    ~LoopsHandle() { smap_loops_destroy(loops); }
};

struct SignatureHandle {
    smap_signature* signature = nullptr;
    ~SignatureHandle() { smap_signature_destroy(signature); }
};

struct LayoutHandle {
    smap_layout* layout = nullptr;
    ~LayoutHandle() { smap_layout_destroy(layout); }
};

// A progress callback that cancels at its first report.
inline int cancel_at_once(void*, double) { return 1; }

}  // namespace smap::test
