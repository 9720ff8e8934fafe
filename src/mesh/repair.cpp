#include "mesh/repair.h"

#include "core/error.h"
#include "mesh/editing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace smap {

namespace {

bool repeats_vertex(const Face& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

// Keeps the faces whose flag is set, in order, with their corners.
void keep_faces(Mesh& mesh, const std::vector<char>& keep) {
    std::vector<Face> faces;
    std::vector<int> corners;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        if (!keep[f]) continue;
        faces.push_back(mesh.faces[f]);
        for (int k = 0; k < 3; ++k) corners.push_back(int(3 * f) + k);
    }
    mesh.faces = std::move(faces);
    mesh.corner_attributes = mesh.corner_attributes.gathered(corners);
}

std::string count_of(size_t n, const char* singular, const char* plural) {
    return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

int weld(Mesh& mesh, double tolerance) {
    WeldResult welded = weld_vertices(mesh, tolerance);
    if (welded.welded_count > 0) mesh = std::move(welded.mesh);
    return welded.welded_count;
}

int drop_degenerate(Mesh& mesh, double area_epsilon) {
    // Same threshold as validation: area relative to the squared bounding-box diagonal. Faces
    // touching a non-finite vertex are left for validation to report, not silently dropped.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec3& p : mesh.positions)
        if (p.allFinite()) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    const double floor = lo.allFinite() ? area_epsilon * (hi - lo).squaredNorm() : 0.0;
    std::vector<char> keep(mesh.faces.size(), 1);
    int dropped = 0;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        bool degenerate = repeats_vertex(t);
        if (!degenerate) {
            const Vec3& a = mesh.positions[size_t(t[0])];
            const double area =
                0.5 * (mesh.positions[size_t(t[1])] - a).cross(mesh.positions[size_t(t[2])] - a).norm();
            degenerate = std::isfinite(area) && area <= floor;
        }
        if (degenerate) {
            keep[f] = 0;
            ++dropped;
        }
    }
    if (dropped > 0) keep_faces(mesh, keep);
    return dropped;
}

// A face is a duplicate of an earlier one with the same three vertices, in either orientation
// (validation rejects both); the first occurrence is kept. Faces are bucketed by their smallest
// vertex (counting sort), and each small bucket is sorted by the other two: linear time.
int drop_duplicate_faces(Mesh& mesh) {
    const int nf = mesh.face_count();
    const int nv = mesh.vertex_count();
    std::vector<Face> sorted(mesh.faces.size());
    for (size_t f = 0; f < sorted.size(); ++f) {
        sorted[f] = mesh.faces[f];
        std::sort(sorted[f].begin(), sorted[f].end());
    }
    std::vector<int> offset(size_t(nv) + 1, 0);
    for (const Face& t : sorted) ++offset[size_t(t[0]) + 1];
    for (int v = 0; v < nv; ++v) offset[size_t(v) + 1] += offset[size_t(v)];
    std::vector<int> bucket(static_cast<size_t>(nf));
    {
        std::vector<int> fill(offset.begin(), offset.end() - 1);
        for (int f = 0; f < nf; ++f) bucket[size_t(fill[size_t(sorted[size_t(f)][0])]++)] = f;
    }
    std::vector<char> keep(mesh.faces.size(), 1);
    int dropped = 0;
    for (int v = 0; v < nv; ++v) {
        int* begin = bucket.data() + offset[size_t(v)];
        int* end = bucket.data() + offset[size_t(v) + 1];
        if (end - begin < 2) continue;
        std::sort(begin, end, [&](int a, int b) {
            const Face& x = sorted[size_t(a)];
            const Face& y = sorted[size_t(b)];
            return x[1] != y[1] ? x[1] < y[1] : x[2] != y[2] ? x[2] < y[2] : a < b;
        });
        for (int* it = begin + 1; it != end; ++it)
            if (sorted[size_t(*it)] == sorted[size_t(*(it - 1))]) {
                keep[size_t(*it)] = 0;
                ++dropped;
            }
    }
    if (dropped > 0) keep_faces(mesh, keep);
    return dropped;
}

int remove_unreferenced(Mesh& mesh) {
    std::vector<int> new_index(mesh.positions.size(), -1);
    for (const Face& t : mesh.faces)
        for (int v : t) new_index[size_t(v)] = 0;
    std::vector<int> kept;
    for (size_t v = 0; v < new_index.size(); ++v)
        if (new_index[v] == 0) {
            new_index[v] = int(kept.size());
            kept.push_back(int(v));
        }
    const int removed = mesh.vertex_count() - int(kept.size());
    if (removed == 0) return 0;
    std::vector<Vec3> positions;
    positions.reserve(kept.size());
    for (int v : kept) positions.push_back(mesh.positions[size_t(v)]);
    mesh.positions = std::move(positions);
    mesh.vertex_attributes = mesh.vertex_attributes.gathered(kept);
    for (Face& t : mesh.faces)
        for (int& v : t) v = new_index[size_t(v)];
    return removed;
}

// Orientation by breadth-first search over faces through edges with exactly two faces: a
// neighbour that runs the shared edge in the same direction must be flipped relative to its
// parent. A conflict proves the surface non-orientable (the tree path plus that edge is an
// orientation-reversing loop). Each component then keeps the orientation of the majority of
// its faces, so a mostly consistent mesh changes as little as possible.
int orient(Mesh& mesh) {
    const int nf = mesh.face_count();
    const int nv = mesh.vertex_count();
    const int nh = 3 * nf;
    auto from = [&](int h) { return mesh.faces[size_t(h / 3)][size_t(h % 3)]; };
    auto to = [&](int h) { return mesh.faces[size_t(h / 3)][size_t((h % 3 + 1) % 3)]; };
    auto lower = [&](int h) { return std::min(from(h), to(h)); };
    auto upper = [&](int h) { return std::max(from(h), to(h)); };

    // Group half-edges by undirected edge: counting sort on the lower endpoint, then sort each
    // (small) bucket by the upper one. Faces with a repeated vertex take no part.
    std::vector<int> offset(size_t(nv) + 1, 0);
    std::vector<int> halfedges;
    for (int h = 0; h < nh; ++h)
        if (!repeats_vertex(mesh.faces[size_t(h / 3)])) ++offset[size_t(lower(h)) + 1];
    for (int v = 0; v < nv; ++v) offset[size_t(v) + 1] += offset[size_t(v)];
    halfedges.resize(size_t(offset[size_t(nv)]));
    {
        std::vector<int> fill(offset.begin(), offset.end() - 1);
        for (int h = 0; h < nh; ++h)
            if (!repeats_vertex(mesh.faces[size_t(h / 3)])) halfedges[size_t(fill[size_t(lower(h))]++)] = h;
    }
    std::vector<int> partner(size_t(nh), -1);
    for (int v = 0; v < nv; ++v) {
        int* begin = halfedges.data() + offset[size_t(v)];
        int* end = halfedges.data() + offset[size_t(v) + 1];
        std::sort(begin, end, [&](int a, int b) { return upper(a) != upper(b) ? upper(a) < upper(b) : a < b; });
        for (int* run = begin; run != end;) {
            int* run_end = run + 1;
            while (run_end != end && upper(*run_end) == upper(*run)) ++run_end;
            if (run_end - run == 2) {
                partner[size_t(run[0])] = run[1];
                partner[size_t(run[1])] = run[0];
            }
            run = run_end;
        }
    }

    std::vector<int8_t> flip(size_t(nf), -1);
    std::vector<int> component;
    int flipped_total = 0;
    for (int seed = 0; seed < nf; ++seed) {
        if (flip[size_t(seed)] >= 0) continue;
        component.clear();
        flip[size_t(seed)] = 0;
        component.push_back(seed);
        for (size_t next = 0; next < component.size(); ++next) {
            const int f = component[next];
            for (int k = 0; k < 3; ++k) {
                const int h = 3 * f + k, p = partner[size_t(h)];
                if (p < 0) continue;
                const int g = p / 3;
                const int8_t required = int8_t(flip[size_t(f)] ^ (from(h) == from(p) ? 1 : 0));
                if (flip[size_t(g)] < 0) {
                    flip[size_t(g)] = required;
                    component.push_back(g);
                } else if (flip[size_t(g)] != required) {
                    fail(SMAP_ERROR_NON_ORIENTABLE,
                         "the mesh is not orientable: faces " + std::to_string(f) + " and " + std::to_string(g) +
                             " cannot be oriented consistently across edge (" + std::to_string(lower(h)) + ", " +
                             std::to_string(upper(h)) + ")");
                }
            }
        }
        size_t flipped = 0;
        for (int f : component) flipped += size_t(flip[size_t(f)]);
        if (2 * flipped > component.size()) {
            for (int f : component) flip[size_t(f)] = int8_t(1 - flip[size_t(f)]);
            flipped = component.size() - flipped;
        }
        flipped_total += int(flipped);
    }
    if (flipped_total == 0) return 0;

    // Flipping swaps corners 1 and 2, so corner 0 and every corner's own values stay put.
    for (int f = 0; f < nf; ++f) {
        if (!flip[size_t(f)]) continue;
        std::swap(mesh.faces[size_t(f)][1], mesh.faces[size_t(f)][2]);
        for (Channel& ch : mesh.corner_attributes.channels())
            std::swap_ranges(ch.at(size_t(3 * f + 1)), ch.at(size_t(3 * f + 1)) + ch.dimension, ch.at(size_t(3 * f + 2)));
    }
    return flipped_total;
}

}  // namespace

Mesh repair_mesh(const Mesh& mesh, const MeshOptions& options, std::string* report) {
    // Nothing is safe to repair in a mesh whose faces point outside its vertices.
    require_face_indices(mesh, "repair");
    require_channel_sizes(mesh, "repair");
    auto say = [&](const std::string& line) {
        if (report) *report += line + "\n";
    };
    Mesh out = mesh;
    const uint32_t r = options.repair;
    // Welding first lets the face repairs see the faces it collapses or makes coincide;
    // unreferenced vertices are removed after faces are dropped; orientation comes last, on
    // the final set of faces.
    if (r & SMAP_REPAIR_WELD_DUPLICATES) {
        if (const int n = weld(out, options.weld_tolerance)) {
            char tolerance[32];
            std::snprintf(tolerance, sizeof tolerance, "%g", options.weld_tolerance);
            say("welded " + count_of(size_t(n), "duplicate vertex", "duplicate vertices") + " (tolerance " + tolerance + ")");
        }
    }
    if (r & SMAP_REPAIR_DROP_DEGENERATE)
        if (const int n = drop_degenerate(out, options.area_epsilon))
            say("dropped " + count_of(size_t(n), "degenerate face", "degenerate faces") + " (repeated vertex or zero area)");
    if (r & SMAP_REPAIR_DROP_DUPLICATE_FACES)
        if (const int n = drop_duplicate_faces(out))
            say("dropped " + count_of(size_t(n), "duplicate face", "duplicate faces"));
    if (r & SMAP_REPAIR_REMOVE_UNREFERENCED)
        if (const int n = remove_unreferenced(out))
            say("removed " + count_of(size_t(n), "unreferenced vertex", "unreferenced vertices"));
    if (r & SMAP_REPAIR_ORIENT)
        if (const int n = orient(out))
            say("flipped " + count_of(size_t(n), "face", "faces") + " to orient the mesh consistently");
    return out;
}

}  // namespace smap
