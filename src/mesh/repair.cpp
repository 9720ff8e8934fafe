#include "mesh/repair.h"

#include "core/error.h"
#include "mesh/editing.h"
#include "core/disjoint_sets.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <utility>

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

// Classes of bitwise-equal finite positions, numbered in order of first appearance (open
// addressing over the positions themselves: no allocation per vertex). Non-finite positions are
// never merged; validation reports them.
std::vector<int> equal_position_classes(const std::vector<Vec3>& positions, int& class_count) {
    auto hash = [](const Vec3& p) {
        uint64_t bits[3];
        std::memcpy(bits, p.data(), sizeof bits);
        uint64_t h = 0x9E3779B97F4A7C15ull;
        for (uint64_t b : bits) {
            h ^= b;
            h *= 0xFF51AFD7ED558CCDull;
            h ^= h >> 32;
        }
        return h;
    };
    size_t capacity = 16;
    while (capacity < 2 * positions.size()) capacity *= 2;
    std::vector<int> slot(capacity, -1);  // a representative input vertex, or -1
    std::vector<int> class_of(positions.size(), -1);
    class_count = 0;
    for (size_t v = 0; v < positions.size(); ++v) {
        const Vec3& p = positions[v];
        if (!p.allFinite()) {
            class_of[v] = class_count++;
            continue;
        }
        for (size_t i = size_t(hash(p)) & (capacity - 1);; i = (i + 1) & (capacity - 1)) {
            const int r = slot[i];
            if (r < 0) {
                slot[i] = int(v);
                class_of[v] = class_count++;
                break;
            }
            if (std::memcmp(positions[size_t(r)].data(), p.data(), 3 * sizeof(double)) == 0) {
                class_of[v] = class_of[size_t(r)];
                break;
            }
        }
    }
    return class_of;
}

// How the corners of welded vertex x (corners[i] = 3 f + k, cluster[faces[f][k]] == x) should
// be regrouped: empty when x is manifold or cannot be split, else one part label per corner
// (part 0 keeps x). Corners of faces with a second corner in x are left out (label -1).
std::vector<int> split_of_welded_vertex(const Mesh& mesh, const std::vector<int>& cluster, int x,
                                        const std::vector<int>& corners) {
    const size_t count = corners.size();
    std::vector<char> used(count, 1);
    struct Side {
        int neighbour;
        bool outgoing;  // x -> neighbour in this face's winding
        int corner;     // index into corners
    };
    std::vector<Side> sides;
    sides.reserve(2 * count);
    for (size_t i = 0; i < count; ++i) {
        const Face& face = mesh.faces[size_t(corners[i]) / 3];
        const int k = corners[i] % 3;
        const int next = cluster[size_t(face[size_t((k + 1) % 3)])], prev = cluster[size_t(face[size_t((k + 2) % 3)])];
        if (next == x || prev == x || next == prev) {
            used[i] = 0;
            continue;
        }
        sides.push_back({next, true, int(i)});
        sides.push_back({prev, false, int(i)});
    }
    std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
        return a.neighbour != b.neighbour ? a.neighbour < b.neighbour : a.outgoing < b.outgoing;
    });
    // Faces joined across consistent two-face edges; the fan is one set when x is manifold.
    DisjointSets fans(static_cast<int>(count));
    bool manifold = true;
    for (size_t i = 0; i < sides.size();) {
        size_t j = i;
        int outgoing = 0, incoming = 0;
        for (; j < sides.size() && sides[j].neighbour == sides[i].neighbour; ++j) (sides[j].outgoing ? outgoing : incoming)++;
        if (outgoing > 1 || incoming > 1) manifold = false;
        else if (outgoing == 1 && incoming == 1) fans.unite(sides[i].corner, sides[i + 1].corner);
        i = j;
    }
    int fan_count = 0;
    for (size_t i = 0; i < count; ++i) fan_count += used[i] && fans.find(int(i)) == int(i);
    if (manifold && fan_count <= 1) return {};

    // The input vertices at the corners, and a label per corner from `sets`.
    std::vector<std::pair<int, int>> by_vertex;  // (input vertex, corner)
    for (size_t i = 0; i < count; ++i)
        if (used[i]) by_vertex.emplace_back(mesh.faces[size_t(corners[i]) / 3][size_t(corners[i] % 3)], int(i));
    std::sort(by_vertex.begin(), by_vertex.end());
    auto labels_of = [&](DisjointSets& sets, int& part_count) {
        std::vector<int> label(count, -1), label_of_root(count, -1);
        part_count = 0;
        for (const auto& [vertex, i] : by_vertex) {  // ascending vertex: part 0 holds the first
            int& root_label = label_of_root[size_t(sets.find(i))];
            if (root_label < 0) root_label = part_count++;
            label[size_t(i)] = root_label;
        }
        return label;
    };
    // An input vertex stays whole: its corners are one part.
    for (size_t i = 1; i < by_vertex.size(); ++i)
        if (by_vertex[i].first == by_vertex[i - 1].first) fans.unite(by_vertex[i].second, by_vertex[i - 1].second);
    int part_count = 0;
    std::vector<int> label = labels_of(fans, part_count);
    if (part_count > 1) return label;
    // One input vertex joins the sheets (or an odd edge does): fall back to the input's vertices.
    DisjointSets by_input(static_cast<int>(count));
    for (size_t i = 1; i < by_vertex.size(); ++i)
        if (by_vertex[i].first == by_vertex[i - 1].first) by_input.unite(by_vertex[i].second, by_vertex[i - 1].second);
    label = labels_of(by_input, part_count);
    if (part_count > 1) return label;
    return {};  // one input vertex: non-manifold in the input itself
}

}  // namespace

CoincidentWeld weld_coincident_vertices(const Mesh& mesh) {
    require_face_indices(mesh, "weld_coincident_vertices");
    require_channel_sizes(mesh, "weld_coincident_vertices");
    int position_count = 0;
    const std::vector<int> position_class = equal_position_classes(mesh.positions, position_count);
    const bool any_shared = size_t(position_count) < mesh.positions.size();
    std::vector<int> cluster = position_class;  // the welded vertex of each input vertex
    int cluster_count = position_count;
    const size_t corner_total = 3 * mesh.faces.size();
    std::vector<int> offsets, incident, corners;
    for (;;) {
        offsets.assign(size_t(cluster_count) + 1, 0);
        for (const Face& face : mesh.faces)
            for (int v : face) ++offsets[size_t(cluster[size_t(v)]) + 1];
        for (size_t x = 0; x < size_t(cluster_count); ++x) offsets[x + 1] += offsets[x];
        incident.resize(corner_total);
        std::vector<int> cursor(offsets.begin(), offsets.end() - 1);
        for (size_t c = 0; c < corner_total; ++c)
            incident[size_t(cursor[size_t(cluster[size_t(mesh.faces[c / 3][c % 3])])]++)] = int(c);

        // Splits are decided on this pass's welding and applied together.
        std::vector<std::pair<int, int>> moves;  // (input vertex, new welded vertex)
        int next_cluster = cluster_count;
        for (int x = 0; x < cluster_count; ++x) {
            const int begin = offsets[size_t(x)], end = offsets[size_t(x) + 1];
            if (end - begin < 2 || !any_shared) continue;
            corners.assign(incident.begin() + begin, incident.begin() + end);
            const std::vector<int> label = split_of_welded_vertex(mesh, cluster, x, corners);
            if (label.empty()) continue;
            const int base = next_cluster - 1;  // part p > 0 becomes base + p
            int parts = 0;
            for (size_t i = 0; i < corners.size(); ++i) {
                if (label[i] <= 0) continue;
                parts = std::max(parts, label[i]);
                moves.emplace_back(mesh.faces[size_t(corners[i]) / 3][size_t(corners[i] % 3)], base + label[i]);
            }
            next_cluster += parts;
        }
        if (moves.empty()) break;
        for (const auto& [vertex, target] : moves) cluster[size_t(vertex)] = target;
        cluster_count = next_cluster;
    }

    // Number the welded vertices by their first input vertex.
    const size_t n = mesh.positions.size();
    CoincidentWeld out;
    out.old_to_new.assign(n, -1);
    std::vector<int> new_of_cluster(size_t(cluster_count), -1), source;
    for (size_t v = 0; v < n; ++v) {
        int& id = new_of_cluster[size_t(cluster[v])];
        if (id < 0) {
            id = int(source.size());
            source.push_back(int(v));
        }
        out.old_to_new[v] = id;
    }
    out.welded_count = int(n - source.size());
    out.mesh.positions.reserve(source.size());
    for (int v : source) out.mesh.positions.push_back(mesh.positions[size_t(v)]);
    out.mesh.vertex_attributes = mesh.vertex_attributes.gathered(source);
    out.mesh.faces = mesh.faces;
    for (Face& face : out.mesh.faces)
        for (int& v : face) v = out.old_to_new[size_t(v)];
    out.mesh.corner_attributes = mesh.corner_attributes;
    out.mesh.base_color_texture = mesh.base_color_texture;
    out.mesh.name = mesh.name;

    // Positions with more than one output vertex, by their first output vertex.
    std::vector<std::vector<int>> at_position(static_cast<size_t>(position_count));
    for (size_t w = 0; w < source.size(); ++w) at_position[size_t(position_class[size_t(source[w])])].push_back(int(w));
    for (std::vector<int>& vertices : at_position)
        if (vertices.size() > 1) out.kept_apart.push_back(std::move(vertices));
    std::sort(out.kept_apart.begin(), out.kept_apart.end());
    return out;
}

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
