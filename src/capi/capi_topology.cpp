// smap C ABI: homology bases, systems of loops, cutting to a disk, intersection numbers and
// handle and tunnel loops, a thin layer over src/topology.
#include "capi/mesh_object.h"
#include "topology/cut_to_disk.h"
#include "topology/handle_tunnel_loops.h"
#include "topology/intersection_number.h"
#include "topology/shortest_paths.h"
#include "topology/system_of_loops.h"
#include "topology/tree_cotree.h"

#include <algorithm>
#include <memory>
#include <string>

struct smap_loops;  // opaque in the header; never defined: handles are registry ids

namespace smap::capi {
namespace {

struct LoopsObject {
    int kind = 0;
    int genus = 0;
    int base_vertex = -1;
    topology::SystemOfLoops system;  // mesh, loops and lengths for every kind (the system's own for SYSTEM)
    std::vector<int> roles;
    std::unique_ptr<Connectivity> connectivity;
    bool has_cut = false;
    topology::DiskCut cut;

    const Connectivity& surface_connectivity() {
        if (!connectivity) connectivity = std::make_unique<Connectivity>(system.mesh);
        return *connectivity;
    }
};

LoopsObject& loops_object(const smap_loops* handle) { return resolve<LoopsObject>(handle, Kind::Loops, "loops"); }

size_t require_index(const LoopsObject& o, size_t index, const char* what) {
    if (index >= o.system.loops.size())
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, std::string(what) + ": loop " + std::to_string(index) + " of " +
                                                std::to_string(o.system.loops.size()));
    return index;
}

const std::vector<int>& cut_array(const LoopsObject& o, int array) {
    if (!o.has_cut) fail(SMAP_ERROR_INVALID_ARGUMENT, "loops: call smap_loops_cut_to_disk first");
    switch (array) {
        case SMAP_CUT_DISK_TO_SURFACE: return o.cut.disk_to_surface;
        case SMAP_CUT_BOUNDARY: return o.cut.boundary;
        case SMAP_CUT_CORNERS: return o.cut.corners;
        case SMAP_CUT_SIDE_PARTNER: return o.cut.side_partner;
        case SMAP_CUT_SIDE_LOOP: return o.cut.side_loop;
        case SMAP_CUT_SIDE_SIGN: return o.cut.side_sign;
        default: break;
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT, "loops: unknown cut array " + std::to_string(array));
}

std::vector<int> path_from(const int32_t* p, size_t count, const char* name) {
    if (count > 0) require_pointer(p, name);
    return std::vector<int>(p, p + count);
}

}  // namespace
}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;

extern "C" {

SMAP_API smap_status smap_loops_compute(const smap_mesh* mesh, int32_t kind, int32_t base_vertex,
                                        smap_progress_fn progress, void* user, smap_loops** out_loops) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_loops, "out_loops");
        const Progress p(progress, user);
        auto object = std::make_unique<LoopsObject>();
        object->kind = kind;
        if (kind == SMAP_LOOPS_HOMOLOGY) {
            topology::HomologyOptions o;
            o.root_vertex = base_vertex;
            const topology::HomologyBasis basis = topology::homology_basis(m.mesh, o, p);
            object->genus = basis.genus;
            object->base_vertex = basis.cycles.empty() ? -1 : basis.root_vertex;
            object->system.mesh = m.mesh;
            object->system.loops = basis.cycles;
            object->system.lengths = basis.lengths;
            for (size_t i = 0; i < basis.cycles.size(); ++i)
                object->roles.push_back(int(i) < basis.handle_cycle_count ? SMAP_LOOP_HOMOLOGY : SMAP_LOOP_BOUNDARY_GENERATOR);
        } else if (kind == SMAP_LOOPS_SYSTEM) {
            topology::LoopOptions o;
            o.base_vertex = base_vertex;
            object->system = topology::system_of_loops(m.mesh, o, p);
            object->genus = object->system.genus;
            object->base_vertex = object->system.loops.empty() ? -1 : object->system.base_vertex;
            object->roles.assign(object->system.loops.size(), SMAP_LOOP_SYSTEM);
        } else if (kind == SMAP_LOOPS_HANDLE_TUNNEL) {
            const topology::HandleTunnelLoops ht = topology::handle_tunnel_loops(m.mesh, {}, p);
            object->genus = ht.genus;
            object->system.mesh = m.mesh;
            object->system.loops = ht.handles;
            object->system.loops.insert(object->system.loops.end(), ht.tunnels.begin(), ht.tunnels.end());
            object->system.lengths = ht.handle_lengths;
            object->system.lengths.insert(object->system.lengths.end(), ht.tunnel_lengths.begin(), ht.tunnel_lengths.end());
            object->roles.assign(ht.handles.size(), SMAP_LOOP_HANDLE);
            object->roles.insert(object->roles.end(), ht.tunnels.size(), SMAP_LOOP_TUNNEL);
        } else {
            fail(SMAP_ERROR_INVALID_ARGUMENT, "loops: unknown kind " + std::to_string(kind));
        }
        object->system.base_vertex = object->base_vertex;
        *out_loops = make_handle<smap_loops>(Kind::Loops, std::move(object));
    });
}

SMAP_API void smap_loops_destroy(smap_loops* loops) { destroy_handle(loops, Kind::Loops); }

SMAP_API smap_status smap_loops_count(const smap_loops* loops, size_t* out_count) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        require_pointer(out_count, "out_count");
        *out_count = o.system.loops.size();
    });
}

SMAP_API smap_status smap_loops_genus(const smap_loops* loops, int32_t* out_genus) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        require_pointer(out_genus, "out_genus");
        *out_genus = o.genus;
    });
}

SMAP_API smap_status smap_loops_base_vertex(const smap_loops* loops, int32_t* out_vertex) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        require_pointer(out_vertex, "out_vertex");
        *out_vertex = o.base_vertex;
    });
}

SMAP_API smap_status smap_loops_vertex_count(const smap_loops* loops, size_t index, size_t* out_count) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        require_pointer(out_count, "out_count");
        *out_count = o.system.loops[require_index(o, index, "smap_loops_vertex_count")].size();
    });
}

SMAP_API smap_status smap_loops_copy_loop(const smap_loops* loops, size_t index, int32_t* dst, size_t capacity) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        const std::vector<int>& loop = o.system.loops[require_index(o, index, "smap_loops_copy_loop")];
        require_pointer(dst, "dst");
        require_capacity(capacity, loop.size(), "loop");
        std::copy(loop.begin(), loop.end(), dst);
    });
}

SMAP_API smap_status smap_loops_length(const smap_loops* loops, size_t index, double* out_length) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        require_pointer(out_length, "out_length");
        *out_length = o.system.lengths[require_index(o, index, "smap_loops_length")];
    });
}

SMAP_API smap_status smap_loops_role(const smap_loops* loops, size_t index, int32_t* out_role) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        require_pointer(out_role, "out_role");
        *out_role = o.roles[require_index(o, index, "smap_loops_role")];
    });
}

SMAP_API smap_status smap_loops_mesh(const smap_loops* loops, smap_mesh** out_mesh) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        require_pointer(out_mesh, "out_mesh");
        *out_mesh = new_mesh_handle(o.system.mesh);
    });
}

SMAP_API smap_status smap_loops_intersection(const smap_loops* loops, size_t i, size_t j, int32_t* out_number) {
    return guarded([&] {
        LoopsObject& o = loops_object(loops);
        require_pointer(out_number, "out_number");
        const auto& a = o.system.loops[require_index(o, i, "smap_loops_intersection")];
        const auto& b = o.system.loops[require_index(o, j, "smap_loops_intersection")];
        *out_number = topology::intersection_number(o.surface_connectivity(), a, b);
    });
}

SMAP_API smap_status smap_intersection_number(const smap_mesh* mesh, const int32_t* a, size_t a_count,
                                              const int32_t* b, size_t b_count, int32_t* out_number) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_number, "out_number");
        *out_number = topology::intersection_number(m.connectivity(), path_from(a, a_count, "a"), path_from(b, b_count, "b"));
    });
}

SMAP_API smap_status smap_shortest_path(const smap_mesh* mesh, int32_t from, int32_t to, int32_t* dst, size_t capacity,
                                        size_t* out_count) {
    return guarded([&] {
        const MeshObject& m = mesh_object(mesh);
        require_pointer(out_count, "out_count");
        const auto require_vertex = [&](int32_t v, const char* name) {
            if (v < 0 || v >= m.mesh.vertex_count())
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, std::string("smap_shortest_path: ") + name + " vertex " +
                                                        std::to_string(v) + " is outside the mesh's " +
                                                        std::to_string(m.mesh.vertex_count()) + " vertices");
        };
        require_vertex(from, "from");
        require_vertex(to, "to");
        const Connectivity& c = m.connectivity();
        const std::vector<int> path = topology::shortest_path(c, topology::edge_lengths(m.mesh, c), {from}, {to});
        if (path.empty())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "smap_shortest_path: vertex " + std::to_string(to) +
                                                  " cannot be reached from vertex " + std::to_string(from));
        *out_count = path.size();
        if (!dst) return;
        require_capacity(capacity, path.size(), "dst");
        std::copy(path.begin(), path.end(), dst);
    });
}

SMAP_API smap_status smap_loops_cut_to_disk(smap_loops* loops, smap_progress_fn progress, void* user,
                                            smap_mesh** out_disk) {
    return guarded([&] {
        LoopsObject& o = loops_object(loops);
        require_pointer(out_disk, "out_disk");
        if (o.kind != SMAP_LOOPS_SYSTEM)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "smap_loops_cut_to_disk: needs a system of loops (SMAP_LOOPS_SYSTEM)");
        topology::DiskCut cut = topology::cut_to_disk(o.system, Progress(progress, user));
        smap_mesh* disk = new_mesh_handle(cut.disk);
        o.cut = std::move(cut);
        o.has_cut = true;
        *out_disk = disk;
    });
}

SMAP_API smap_status smap_loops_cut_count(const smap_loops* loops, int32_t array, size_t* out_count) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        require_pointer(out_count, "out_count");
        *out_count = cut_array(o, array).size();
    });
}

SMAP_API smap_status smap_loops_copy_cut(const smap_loops* loops, int32_t array, int32_t* dst, size_t capacity) {
    return guarded([&] {
        const LoopsObject& o = loops_object(loops);
        const std::vector<int>& values = cut_array(o, array);
        require_pointer(dst, "dst");
        require_capacity(capacity, values.size(), "cut array");
        std::copy(values.begin(), values.end(), dst);
    });
}

}  // extern "C"
