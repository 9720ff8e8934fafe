#include "surfacemap/map_quality.h"

#include "conformal/distortion.h"
#include "mesh/geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

namespace smap::surfacemap {

namespace {

constexpr double kRoundTripTolerance = 1e-6;

// Faces of `mesh` whose closure holds p: p's face, and where p is on an edge or at a corner (zero
// coordinates), every face around that edge or corner.
class FaceSupport {
public:
    explicit FaceSupport(const Mesh& mesh) : mesh_(mesh), start_(size_t(mesh.vertex_count()) + 1, 0) {
        for (const Face& f : mesh.faces)
            for (int v : f) ++start_[size_t(v) + 1];
        for (size_t v = 1; v < start_.size(); ++v) start_[v] += start_[v - 1];
        faces_.resize(size_t(start_.back()));
        std::vector<int> fill(start_.begin(), start_.end() - 1);
        for (int f = 0; f < mesh.face_count(); ++f)
            for (int v : mesh.faces[size_t(f)]) faces_[size_t(fill[size_t(v)]++)] = f;
    }

    // The faces holding p, sorted, in *out.
    void of(const SurfacePoint& p, std::vector<int>* out) const {
        out->clear();
        const Face& face = mesh_.faces[size_t(p.face)];
        int corners[3], count = 0;
        for (int k = 0; k < 3; ++k)
            if (p.bary[k] != 0.0) corners[count++] = face[size_t(k)];
        if (count == 3 || count == 0) {
            out->push_back(p.face);
            return;
        }
        for (int i = start_[size_t(corners[0])]; i < start_[size_t(corners[0]) + 1]; ++i) {
            const int f = faces_[size_t(i)];
            const Face& t = mesh_.faces[size_t(f)];
            if (count == 1 || std::find(t.begin(), t.end(), corners[1]) != t.end()) out->push_back(f);
        }
        std::sort(out->begin(), out->end());
    }

private:
    const Mesh& mesh_;
    std::vector<int> start_, faces_;
};

// Target surface orientation at the image of each source face. Where the images of the face's
// corners lie in one target face (its closure: the map is the identity there, or a refinement of
// it), the image triangle lies in that face's plane and that face's normal decides. Elsewhere the
// image triangle spans target faces and leaves the surface; it is compared with the target's
// vertex normals interpolated at the images of its corners, summed.
std::vector<Vec3> image_reference_normals(const SurfaceMap& map) {
    const Mesh& target = map.target();
    const std::vector<Vec3> normals = vertex_normals(target);
    const std::vector<Vec3> target_face_normals = face_normals(target);
    const FaceSupport support(target);
    std::vector<int> s0, s1, s2, common01, common;
    std::vector<Vec3> out(map.source().faces.size());
    for (size_t f = 0; f < out.size(); ++f) {
        const Face& t = map.source().faces[f];
        const SurfacePoint &p0 = map.forward()[size_t(t[0])], &p1 = map.forward()[size_t(t[1])],
                           &p2 = map.forward()[size_t(t[2])];
        support.of(p0, &s0);
        support.of(p1, &s1);
        support.of(p2, &s2);
        common01.clear();
        common.clear();
        std::set_intersection(s0.begin(), s0.end(), s1.begin(), s1.end(), std::back_inserter(common01));
        std::set_intersection(common01.begin(), common01.end(), s2.begin(), s2.end(), std::back_inserter(common));
        if (!common.empty() && target_face_normals[size_t(common.front())] != Vec3::Zero()) {
            out[f] = target_face_normals[size_t(common.front())];
            continue;
        }
        out[f] = interpolate(normals, target.faces[size_t(p0.face)], p0.bary) +
                 interpolate(normals, target.faces[size_t(p1.face)], p1.bary) +
                 interpolate(normals, target.faces[size_t(p2.face)], p2.bary);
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
