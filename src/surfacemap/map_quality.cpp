#include "surfacemap/map_quality.h"

#include "conformal/distortion.h"
#include "mesh/geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace smap::surfacemap {

namespace {

constexpr double kRoundTripTolerance = 1e-6;

// Target surface normal at the image of each source face: the target's vertex normals
// interpolated at the images of the face's corners, summed.
std::vector<Vec3> image_reference_normals(const SurfaceMap& map) {
    const Mesh& target = map.target();
    const std::vector<Vec3> normals = vertex_normals(target);
    std::vector<Vec3> at_vertex(map.forward().size());
    for (size_t v = 0; v < at_vertex.size(); ++v) {
        const SurfacePoint& p = map.forward()[v];
        at_vertex[v] = interpolate(normals, target.faces[size_t(p.face)], p.bary);
    }
    std::vector<Vec3> out(map.source().faces.size());
    for (size_t f = 0; f < out.size(); ++f) {
        const Face& t = map.source().faces[f];
        out[f] = at_vertex[size_t(t[0])] + at_vertex[size_t(t[1])] + at_vertex[size_t(t[2])];
    }
    return out;
}

}  // namespace

std::vector<double> face_dilatations(const Mesh& mesh, const std::vector<Vec3>& image) {
    const Connectivity connectivity(mesh);
    const conformal::DistortionReport report = conformal::measure_distortion(mesh, connectivity, image);
    std::vector<double> out(report.faces.size());
    for (size_t f = 0; f < out.size(); ++f) out[f] = report.faces[f].dilatation;
    return out;
}

MapQuality map_quality(const SurfaceMap& map) {
    const Mesh& source = map.source();
    const Mesh& target = map.target();
    const std::vector<Vec3> image = map.image_positions();

    conformal::DistortionOptions options;
    options.reference_normals = image_reference_normals(map);
    options.keep_per_face = false;
    const Connectivity connectivity(source);
    const conformal::DistortionSummary s = conformal::measure_distortion(source, connectivity, image, options).summary;

    MapQuality q;
    q.mean_dilatation = s.mean_dilatation;
    q.max_dilatation = s.max_dilatation;
    q.mean_area_distortion = s.mean_area_distortion;
    q.max_area_distortion = s.max_area_distortion;
    q.flipped_triangles = s.flipped_count;
    q.degenerate_triangles = s.degenerate_count;
    q.harmonic_energy = s.harmonic_energy;

    double image_area = 0.0;
    for (const Face& f : source.faces)
        image_area += 0.5 * (image[size_t(f[1])] - image[size_t(f[0])]).cross(image[size_t(f[2])] - image[size_t(f[0])]).norm();
    q.area_ratio = image_area / total_area(target);
    q.conformal_energy_ratio = image_area > 0.0 ? q.harmonic_energy / image_area : INFINITY;

    const double diagonal = bounding_box(source).diagonal();
    double worst = 0.0;
    for (int v = 0; v < source.vertex_count(); ++v) {
        const SurfacePoint back = map.evaluate_inverse(map.forward()[size_t(v)]);
        worst = std::max(worst, (position_of(source, back) - source.positions[size_t(v)]).norm());
    }
    q.round_trip_error = diagonal > 0.0 ? worst / diagonal : worst;

    q.forward_misses = map.forward_misses();
    q.inverse_misses = map.inverse_misses();
    for (const auto& step : map.steps()) {
        const DomainDiagnostics d = step.link->diagnostics();
        q.domain_flipped_triangles += d.a_flipped_triangles + d.b_flipped_triangles;
        q.domain_overlap = std::max({q.domain_overlap, d.a_area_error, d.b_area_error});
    }

    std::ostringstream why;
    if (q.domain_flipped_triangles > 0)
        why << q.domain_flipped_triangles << " triangles are flipped in the common domain; ";
    if (q.domain_overlap > 1e-9) why << "the domain embeddings overlap by " << q.domain_overlap << "; ";
    if (q.forward_misses + q.inverse_misses > 0)
        why << q.forward_misses + q.inverse_misses << " vertices fell outside every domain triangle; ";
    if (q.flipped_triangles > 0) why << q.flipped_triangles << " image triangles are flipped; ";
    if (q.degenerate_triangles > 0) why << q.degenerate_triangles << " image triangles are degenerate; ";
    if (!(q.round_trip_error <= kRoundTripTolerance)) why << "the round trip errs by " << q.round_trip_error << "; ";
    const std::string problems = why.str();
    q.bijective = problems.empty();
    q.verdict = q.bijective ? "bijective: embeddings without flips or overlap, no flipped image triangle, round trip "
                              "within 1e-6"
                            : "not bijective: " + problems.substr(0, problems.size() - 2);
    return q;
}

}  // namespace smap::surfacemap
