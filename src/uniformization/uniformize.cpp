#include "uniformization/uniformize.h"

#include "core/error.h"
#include "core/numbers.h"
#include "core/timing.h"
#include "mesh/editing.h"
#include "topology/canonical_loops.h"
#include "topology/cut_to_disk.h"
#include "topology/refinement.h"
#include "uniformization/metric_subdivision.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace smap::uniformization {

namespace {

// The same loops on a refinement of their mesh: each of their edges runs through the refined
// vertices inside it.
topology::SystemOfLoops loops_on(const topology::SystemOfLoops& loops, const CommonSubdivision& refinement) {
    const Connectivity connectivity(loops.mesh);
    topology::SystemOfLoops out = loops;
    out.mesh = refinement.mesh;
    out.face_origin.clear();
    for (int parent : refinement.parent_face) out.face_origin.push_back(loops.face_origin[size_t(parent)]);
    for (std::vector<int>& loop : out.loops) {
        std::vector<int> path = {loop.front()};
        for (size_t i = 0; i + 1 < loop.size(); ++i) {
            const int along = find_halfedge(connectivity, loop[i], loop[i + 1]);
            if (along < 0)
                fail(SMAP_ERROR_NUMERICAL, "uniformize: loop vertices " + std::to_string(loop[i]) + " and " +
                                               std::to_string(loop[i + 1]) + " are not joined by an edge");
            for (int v : refinement.halfedge_points[size_t(along)]) path.push_back(v);
            path.push_back(loop[i + 1]);
        }
        loop = std::move(path);
    }
    return out;
}

}  // namespace

Uniformization uniformize(const Mesh& surface, const UniformizeOptions& options, const Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    Uniformization result;
    // The metric's checks (closed, connected, genus >= 1) come first: they give the clearest
    // message for the inputs this pipeline refuses.
    closed_surface_genus(surface);
    if (options.max_refinements < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "uniformize: max_refinements is negative");
    Mesh refined;
    const Mesh* base = &surface;
    std::vector<int> base_origin(surface.faces.size());  // per face of *base: the input face it lies in
    for (size_t f = 0; f < base_origin.size(); ++f) base_origin[f] = int(f);
    for (int attempt = 0;; ++attempt) {
        const double begin = 0.8 * attempt / (options.max_refinements + 1.0);
        const double end = 0.8 * (attempt + 1.0) / (options.max_refinements + 1.0);
        const Progress part = progress.sub(begin, end);
        result.loops = topology::system_of_loops(*base, options.loops, part.sub(0.0, 0.2));
        if (options.canonical_loops)
            result.loops = topology::canonical_system_of_loops(result.loops, part.sub(0.2, 0.25));
        // The loops live on a refined mesh (edge splits); its metric is the one the cut needs.
        result.metric = uniformization_metric(result.loops.mesh, options.metric, part.sub(0.25, 1.0));
        if (result.metric.inexact_edges.empty() || attempt == options.max_refinements) break;
        // The inexact lengths leave curvature at the vertices around them. Split the base's
        // edges joining two such vertices (the loops' mesh starts with the base's vertices):
        // each new vertex gets its own scale factor, which gives the metric room there.
        const std::vector<double> sums = vertex_angle_sums(result.loops.mesh, result.metric.geometry,
                                                           result.metric.halfedge_length);
        std::vector<char> curved(size_t(base->vertex_count()), 0);
        for (int v = 0; v < base->vertex_count(); ++v)
            curved[size_t(v)] = std::abs(sums[size_t(v)] - 2.0 * kPi) > options.metric.tolerance;
        topology::RefinableMesh refinable(*base);
        std::vector<std::pair<int, int>> edges;
        const Connectivity& connectivity = refinable.connectivity();
        for (int e = 0; e < connectivity.edge_count(); ++e) {
            const int h = connectivity.edge_halfedge(e), a = connectivity.from(h), b = connectivity.to(h);
            if (curved[size_t(a)] && curved[size_t(b)]) edges.push_back({a, b});
        }
        if (edges.empty()) break;
        const int before = refinable.vertex_count();
        refinable.split_edges(edges);
        result.refined_edges += refinable.vertex_count() - before;
        refined = refinable.to_mesh();
        std::vector<int> origin;
        for (int f = 0; f < int(refinable.faces().size()); ++f) origin.push_back(base_origin[size_t(refinable.face_origin(f))]);
        base_origin = std::move(origin);
        base = &refined;
    }
    for (int& f : result.loops.face_origin) f = base_origin[size_t(f)];
    // Solved on the Delaunay triangulation but not straight on the mesh's triangles: draw it on
    // the common subdivision of the two, where it is exact.
    if (!result.metric.converged && !result.metric.flip_sequence.empty() &&
        result.metric.solver_residual <= options.metric.tolerance) {
        MetricSubdivision drawn = subdivide_for_metric(result.loops.mesh, result.metric, options.metric.tolerance);
        result.loops = loops_on(result.loops, drawn.refinement);
        result.metric = std::move(drawn.metric);
        result.subdivision_vertices = drawn.refinement.added_vertices();
    }
    if (!result.metric.converged && !options.accept_unconverged) {
        char text[256];
        std::snprintf(text, sizeof text,
                      "uniformization metric did not converge: residual %.3g after %d iterations, %d faces beyond the "
                      "triangle inequality, %d edges with no straight realization",
                      result.metric.residual, result.metric.iterations, result.metric.degenerate_faces,
                      int(result.metric.inexact_edges.size()));
        fail(SMAP_ERROR_NOT_CONVERGED, text);
    }
    const topology::DiskCut cut = topology::cut_to_disk(result.loops, progress.sub(0.8, 0.9));
    result.domain = lay_out_fundamental_domain(cut, result.metric, progress.sub(0.9, 1.0));
    result.seconds = seconds_since(start);
    return result;
}

}  // namespace smap::uniformization
