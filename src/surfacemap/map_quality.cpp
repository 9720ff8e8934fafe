#include "surfacemap/map_quality.h"

#include "conformal/distortion.h"
#include "mesh/geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <optional>
#include <sstream>

namespace smap::surfacemap {

namespace {

constexpr double kRoundTripTolerance = 1e-6;
constexpr double kOnEdge = 1e-12;

// Faces of `mesh` whose closure holds p: p's face, and where p is on an edge or at a corner (zero
// coordinates, up to kOnEdge: a map that is the identity up to rounding), every face around that
// edge or corner.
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
            if (p.bary[k] > kOnEdge) corners[count++] = face[size_t(k)];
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

// Orientation of three surface points of which some lie in face f and the rest in a face g that
// shares an edge with f: g unfolded about that edge into f's plane, which is an isometry of the
// two faces, so the sign is that of the points on the surface itself (+1 counter-clockwise, -1
// clockwise, 0 degenerate). nullopt for points in other configurations (more faces, or faces
// sharing only a vertex, around which unfolding depends on the way taken).
std::optional<int> orientation_across_edge(const Mesh& mesh, const Connectivity& c, const SurfacePoint* p[3]) {
    const int f = p[0]->face;
    int g = -1;
    for (int i = 1; i < 3; ++i)
        if (p[i]->face != f) {
            if (g >= 0 && p[i]->face != g) return std::nullopt;
            g = p[i]->face;
        }
    if (g < 0) return std::nullopt;
    int shared = -1;  // half-edge of f whose opposite is in g
    for (int k = 0; k < 3; ++k) {
        const int o = c.opposite(3 * f + k);
        if (o >= 0 && Connectivity::face_of(o) == g) shared = k;
    }
    if (shared < 0) return std::nullopt;
    // f in its plane: corner k at the origin, corner k + 1 on the x axis.
    const Face& t = mesh.faces[size_t(f)];
    const Vec3& a = mesh.positions[size_t(t[size_t(shared)])];
    const Vec3& b = mesh.positions[size_t(t[size_t((shared + 1) % 3)])];
    const Vec3& apex = mesh.positions[size_t(t[size_t((shared + 2) % 3)])];
    const double length = (b - a).norm();
    const Vec3 normal = (b - a).cross(apex - a);
    if (!(length > 0.0) || !(normal.norm() > 0.0)) return std::nullopt;
    const Vec3 x = (b - a) / length, y = normal.cross(x).normalized();
    std::array<Vec2, 3> in_f;
    for (int k = 0; k < 3; ++k) {
        const Vec3 d = mesh.positions[size_t(t[size_t(k)])] - a;
        in_f[size_t(k)] = Vec2(d.dot(x), d.dot(y));
    }
    // g's apex (across the edge) goes below the x axis, at its distances from a and b.
    const int o = c.opposite(3 * f + shared);
    const Face& u = mesh.faces[size_t(g)];
    const Vec3& far = mesh.positions[size_t(u[size_t((o % 3 + 2) % 3)])];
    const double da = (far - a).norm(), db = (far - b).norm();
    const double along = (da * da - db * db + length * length) / (2.0 * length);
    std::array<Vec2, 3> in_g;
    in_g[size_t(o % 3)] = in_f[size_t((shared + 1) % 3)];  // o runs b -> a
    in_g[size_t((o % 3 + 1) % 3)] = in_f[size_t(shared)];
    in_g[size_t((o % 3 + 2) % 3)] = Vec2(along, -std::sqrt(std::max(da * da - along * along, 0.0)));
    Vec2 q[3];
    for (int i = 0; i < 3; ++i) {
        const std::array<Vec2, 3>& corners = p[i]->face == f ? in_f : in_g;
        q[i] = p[i]->bary[0] * corners[0] + p[i]->bary[1] * corners[1] + p[i]->bary[2] * corners[2];
    }
    const Vec2 d1 = q[1] - q[0], d2 = q[2] - q[0];
    const double area = d1.x() * d2.y() - d1.y() * d2.x();
    return area > 0.0 ? 1 : (area < 0.0 ? -1 : 0);
}

// Target surface orientation at the image of each source face, as the reference normal that
// measure_distortion compares the image triangle's normal with:
//  - the images of the face's corners in one target face (its closure: the map is the identity
//    there, or a refinement): the image triangle lies in that face, whose normal decides;
//  - else, in two target faces that share an edge: the image triangle's own normal, turned to
//    agree with the orientation of the corner images on the target surface itself (the two
//    faces unfolded about the edge), so a small image triangle that straddles a sharp crease is
//    judged on the surface, not by its chord;
//  - else (the image spans more target faces): the target's vertex normals interpolated at the
//    corner images, summed.
std::vector<Vec3> image_reference_normals(const SurfaceMap& map, const Connectivity& target_connectivity) {
    const Mesh& target = map.target();
    const std::vector<Vec3> normals = vertex_normals(target);
    const std::vector<Vec3> target_face_normals = face_normals(target);
    const std::vector<Vec3> image = map.image_positions();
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
        const SurfacePoint* corners[3] = {&p0, &p1, &p2};
        if (const std::optional<int> sign = orientation_across_edge(target, target_connectivity, corners)) {
            const Vec3 chord =
                (image[size_t(t[1])] - image[size_t(t[0])]).cross(image[size_t(t[2])] - image[size_t(t[0])]);
            out[f] = *sign > 0 ? chord : Vec3(-chord);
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

std::vector<int> folded_image_faces(const SurfaceMap& map) {
    const Mesh& source = map.source();
    conformal::DistortionOptions options;
    options.reference_normals = image_reference_normals(map, Connectivity(map.target()));
    options.keep_per_face = true;
    const conformal::DistortionReport report =
        conformal::measure_distortion(source, Connectivity(source), map.image_positions(), options);
    std::vector<int> out;
    for (size_t f = 0; f < report.faces.size(); ++f)
        if (report.faces[f].flipped || report.faces[f].degenerate) out.push_back(int(f));
    return out;
}

MapQuality map_quality(const SurfaceMap& map) {
    const Mesh& source = map.source();
    const Mesh& target = map.target();
    const std::vector<Vec3> image = map.image_positions();

    conformal::DistortionOptions options;
    options.reference_normals = image_reference_normals(map, Connectivity(map.target()));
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
        image_area +=
            0.5 * (image[size_t(f[1])] - image[size_t(f[0])]).cross(image[size_t(f[2])] - image[size_t(f[0])]).norm();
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
