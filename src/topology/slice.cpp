// smap topology: slicing along a path with the two sides reported.
#include "topology/slice.h"

#include "mesh/editing.h"

namespace smap::topology {

Slice slice_along_path(const Mesh& mesh, const std::vector<int>& path, bool closed) {
    const Connectivity connectivity(mesh);
    MeshEdit edit = cut_along_path(mesh, connectivity, path, closed);
    Slice slice;
    slice.left = path;
    slice.right = path;
    std::vector<int> first_copy(size_t(mesh.vertex_count()), -1);
    for (int v = mesh.vertex_count(); v < edit.mesh.vertex_count(); ++v) {
        const int original = edit.vertex_to_original[size_t(v)];
        if (original >= 0 && first_copy[size_t(original)] < 0) first_copy[size_t(original)] = v;
    }
    for (size_t i = 0; i < path.size(); ++i)
        if (first_copy[size_t(path[i])] >= 0) slice.right[i] = first_copy[size_t(path[i])];
    slice.mesh = std::move(edit.mesh);
    slice.vertex_to_original = std::move(edit.vertex_to_original);
    return slice;
}

}  // namespace smap::topology
