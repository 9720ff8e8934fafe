#include "uniformization/charts.h"

#include "core/error.h"
#include "mesh/connectivity.h"
#include "uniformization/layout.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>
#include <unordered_map>

namespace smap::uniformization {

Chart build_chart(const Mesh& surface, const UniformizationMetric& metric, const std::vector<int>& faces,
                  int centre_face, const std::array<double, 3>& centre) {
    if (metric.halfedge_length.size() != 3 * surface.faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "chart: the metric does not belong to this surface");
    if (faces.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "chart: no faces");
    Chart chart;
    chart.geometry = metric.geometry;
    chart.faces = faces;
    std::unordered_map<int, int> local_of;
    std::vector<char> seen(surface.faces.size(), 0);
    std::vector<double> lengths;
    int local_centre = -1;
    for (size_t i = 0; i < faces.size(); ++i) {
        const int f = faces[i];
        if (f < 0 || f >= surface.face_count())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "chart: face " + std::to_string(f) + " out of range");
        if (seen[size_t(f)]) fail(SMAP_ERROR_INVALID_ARGUMENT, "chart: face " + std::to_string(f) + " given twice");
        seen[size_t(f)] = 1;
        if (f == centre_face) local_centre = int(i);
        Face local;
        for (int k = 0; k < 3; ++k) {
            const int v = surface.faces[size_t(f)][size_t(k)];
            auto it = local_of.find(v);
            if (it == local_of.end()) {
                it = local_of.emplace(v, int(chart.vertices.size())).first;
                chart.vertices.push_back(v);
            }
            local[size_t(k)] = it->second;
            lengths.push_back(metric.halfedge_length[size_t(3 * f + k)]);
        }
        chart.local_faces.push_back(local);
    }
    if (local_centre < 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "chart: centre face " + std::to_string(centre_face) + " is not in the face set");
    Mesh patch;
    patch.faces = chart.local_faces;
    patch.positions.resize(chart.vertices.size());
    for (size_t i = 0; i < chart.vertices.size(); ++i) patch.positions[i] = surface.positions[size_t(chart.vertices[i])];
    const Connectivity connectivity(patch);
    std::vector<int> component;
    const int components = connectivity.face_components(component);
    const int loops = int(connectivity.boundary_loops().size());
    const int chi = connectivity.vertex_count() - connectivity.edge_count() + connectivity.face_count();
    if (components != 1 || loops != 1 || chi != 1)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "chart: the face set is not a topological disk (" + std::to_string(components) +
                                            " components, " + std::to_string(loops) + " boundary loops, Euler characteristic " +
                                            std::to_string(chi) + ")");
    chart.position = lay_out_disk(patch, connectivity, metric.geometry, lengths, local_centre);
    const Face& c = chart.local_faces[size_t(local_centre)];
    const Complex origin = barycentric_point(
        metric.geometry, {chart.position[size_t(c[0])], chart.position[size_t(c[1])], chart.position[size_t(c[2])]}, centre);
    chart.recentring = metric.geometry == Geometry::Euclidean ? Moebius::translation(-origin) : Moebius::disk_recentre(origin);
    for (Complex& z : chart.position) z = chart.recentring(z);
    for (int h = 0; h < connectivity.halfedge_count(); ++h) {
        const Complex p = chart.position[size_t(connectivity.from(h))], q = chart.position[size_t(connectivity.to(h))];
        const double laid = metric.geometry == Geometry::Euclidean ? std::abs(p - q) : disk_distance(p, q);
        chart.edge_length_error = std::max(chart.edge_length_error, std::abs(laid - lengths[size_t(h)]));
    }
    return chart;
}

std::vector<int> grow_disk_face_set(const Mesh& surface, int centre_face, int face_count) {
    if (centre_face < 0 || centre_face >= surface.face_count())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "disk face set: centre face " + std::to_string(centre_face) + " out of range");
    const Connectivity connectivity(surface);
    auto centroid = [&](int f) {
        const Face& face = surface.faces[size_t(f)];
        return (surface.positions[size_t(face[0])] + surface.positions[size_t(face[1])] + surface.positions[size_t(face[2])]) / 3.0;
    };
    const Vec3 middle = centroid(centre_face);
    std::vector<int> faces_at(size_t(surface.vertex_count()), 0), chosen_at(size_t(surface.vertex_count()), 0);
    for (const Face& face : surface.faces)
        for (int v : face) ++faces_at[size_t(v)];
    std::vector<char> in_set(surface.faces.size(), 0);
    std::vector<int> result;
    using Candidate = std::pair<double, int>;
    std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue;
    auto add = [&](int f) {
        in_set[size_t(f)] = 1;
        result.push_back(f);
        for (int v : surface.faces[size_t(f)]) ++chosen_at[size_t(v)];
        for (int k = 0; k < 3; ++k) {
            const int twin = connectivity.opposite(3 * f + k);
            if (twin >= 0 && !in_set[size_t(Connectivity::face_of(twin))])
                queue.emplace((centroid(Connectivity::face_of(twin)) - middle).norm(), Connectivity::face_of(twin));
        }
    };
    // Adding a face keeps a disk a disk iff it shares one edge and brings a new apex, or shares
    // two edges whose common vertex it closes (every other face there is already chosen).
    auto keeps_disk = [&](int f) {
        int shared = 0, lone = -1;
        for (int k = 0; k < 3; ++k) {
            const int twin = connectivity.opposite(3 * f + k);
            if (twin >= 0 && in_set[size_t(Connectivity::face_of(twin))]) ++shared;
            else lone = k;
        }
        if (shared == 1) {
            for (int k = 0; k < 3; ++k) {
                const int twin = connectivity.opposite(3 * f + k);
                if (twin >= 0 && in_set[size_t(Connectivity::face_of(twin))])
                    return chosen_at[size_t(connectivity.apex(3 * f + k))] == 0;
            }
        }
        if (shared == 2) {
            const int closed = connectivity.apex(3 * f + lone);  // the vertex between the two shared edges
            return chosen_at[size_t(closed)] == faces_at[size_t(closed)] - 1;
        }
        return false;
    };
    add(centre_face);
    while (int(result.size()) < face_count && !queue.empty()) {
        const int f = queue.top().second;
        queue.pop();
        if (!in_set[size_t(f)] && keeps_disk(f)) add(f);
    }
    return result;
}

}  // namespace smap::uniformization
