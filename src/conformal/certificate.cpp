#include "conformal/certificate.h"

#include "core/error.h"
#include "mesh/predicates.h"

#include <algorithm>
#include <string>
#include <type_traits>

namespace smap::conformal {

namespace {

// Raises every edge weight below a hundredth of the median weight to that floor, keeping the
// rows summing to zero. Delaunay weights are non-negative except at edges whose flip would leave
// a vertex of degree 2 (mesh/intrinsic_triangulation.h), at sharp tips; near-zero ones
// (near-cocircular quads) let a degree-3 vertex collapse onto a segment. With every weight
// positive, a harmonic map onto a convex domain embeds (Tutte, Floater); the change is local
// and small against the conformal error of the triangles it touches.
int clamp_weights(SparseMatrix& L) {
    std::vector<double> weights;
    for (int k = 0; k < L.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(L, k); it; ++it)
            if (it.row() < it.col()) weights.push_back(-it.value());
    if (weights.empty()) return 0;
    std::nth_element(weights.begin(), weights.begin() + weights.size() / 2, weights.end());
    const double floor = 0.01 * weights[weights.size() / 2];
    int clamped = 0;
    std::vector<double> raise(size_t(L.rows()), 0.0);
    for (int k = 0; k < L.outerSize(); ++k)
        for (SparseMatrix::InnerIterator it(L, k); it; ++it)
            if (it.row() != it.col() && -it.value() < floor) {
                raise[size_t(it.row())] += floor + it.value();
                it.valueRef() = -floor;
                if (it.row() < it.col()) ++clamped;
            }
    for (Eigen::Index i = 0; i < L.rows(); ++i)
        if (raise[size_t(i)] != 0.0) L.coeffRef(i, i) += raise[size_t(i)];
    return clamped;
}

}  // namespace

LaplaceOperators::LaplaceOperators(const Mesh& mesh, const Connectivity& connectivity, bool intrinsic_delaunay)
    : triangulation(mesh, connectivity) {
    if (intrinsic_delaunay) triangulation.flip_to_delaunay();
    laplacian = triangulation.cotan_laplacian();
    areas = triangulation.vertex_areas();
    if (intrinsic_delaunay) clamped_weights = clamp_weights(laplacian);
}

namespace {

Vec2 carried(const Vec2& v) { return v; }
Vec3 carried(const Vec3& v) { return v.normalized(); }

std::string folds(const DistortionSummary& s, int faces) {
    std::string m = std::to_string(s.flipped_count) + " of " + std::to_string(faces) + " triangles flipped";
    if (s.degenerate_count > 0) m += ", " + std::to_string(s.degenerate_count) + " degenerate";
    if (!s.boundary_injective) m += ", boundary not simple";
    return m;
}

template <class Value>
CertifiedValues<Value> certify_values(const Mesh& mesh, const Connectivity& c, const LaplaceOperators& ops,
                                      std::vector<Value> values, const std::string& what) {
    CertifiedValues<Value> out;
    out.certificate.delaunay_flips = ops.triangulation.flips();
    out.certificate.clamped_weights = ops.clamped_weights;
    DistortionOptions summary_only;
    summary_only.keep_per_face = false;
    const DistortionSummary on_mesh = measure_distortion(mesh, c, values, summary_only).summary;
    out.certificate.mesh_flips = on_mesh.flipped_count + on_mesh.degenerate_count;
    if (on_mesh.bijective) {
        out.values = std::move(values);
        out.certificate.bijective = true;
        return out;
    }
    // The values are exact on the intrinsic triangles; they must embed those first.
    Mesh intrinsic_mesh;
    intrinsic_mesh.positions = mesh.positions;
    intrinsic_mesh.faces = ops.triangulation.faces();
    int intrinsic_flips = 0;
    for (const Face& f : intrinsic_mesh.faces) {
        bool flipped;
        if constexpr (std::is_same<Value, Vec2>::value) {
            const Vec2 a = values[size_t(f[1])] - values[size_t(f[0])], b = values[size_t(f[2])] - values[size_t(f[0])];
            flipped = !(a.x() * b.y() - a.y() * b.x() > 0.0);
        } else {
            flipped = orientation(values[size_t(f[0])], values[size_t(f[1])], values[size_t(f[2])]) <= 0;
        }
        if (flipped) ++intrinsic_flips;
    }
    if (intrinsic_flips > 0)
        fail(SMAP_ERROR_NOT_BIJECTIVE, what + " is not bijective: " + std::to_string(intrinsic_flips) + " of " +
                                           std::to_string(intrinsic_mesh.face_count()) +
                                           " intrinsic Delaunay triangles flipped (on the mesh's own faces: " +
                                           folds(on_mesh, mesh.face_count()) + ")");
    auto refinement = std::make_shared<CommonSubdivision>(common_subdivision(mesh, ops.triangulation));
    std::vector<Value> refined = refinement->interpolate(values);
    for (size_t v = size_t(mesh.vertex_count()); v < refined.size(); ++v) refined[v] = carried(refined[v]);
    for (int v = 0; v < mesh.vertex_count(); ++v) refined[size_t(v)] = values[size_t(v)];
    const Connectivity refined_connectivity(refinement->mesh);
    const DistortionSummary on_refined = measure_distortion(refinement->mesh, refined_connectivity, refined, summary_only).summary;
    if (!on_refined.bijective)
        fail(SMAP_ERROR_NOT_BIJECTIVE, what + " is not bijective on the common subdivision of the mesh and its intrinsic "
                                              "Delaunay triangulation: " + folds(on_refined, refinement->mesh.face_count()) +
                                              " (on the mesh's own faces: " + folds(on_mesh, mesh.face_count()) + ")");
    out.certificate.added_vertices = refinement->added_vertices();
    out.certificate.added_faces = refinement->mesh.face_count() - mesh.face_count();
    out.certificate.bijective = true;
    out.values = std::move(refined);
    out.refinement = std::move(refinement);
    return out;
}

}  // namespace

template <class Value>
bool bijective_values(const Mesh& mesh, const Connectivity& c, const std::vector<Value>& values) {
    DistortionOptions summary_only;
    summary_only.keep_per_face = false;
    return measure_distortion(mesh, c, values, summary_only).summary.bijective;
}

bool bijective_on_mesh(const Mesh& mesh, const Connectivity& c, const std::vector<Vec2>& values) {
    return bijective_values(mesh, c, values);
}

bool bijective_on_mesh(const Mesh& mesh, const Connectivity& c, const std::vector<Vec3>& values) {
    return bijective_values(mesh, c, values);
}

Certificate require_bijective(const Mesh& mesh, const Connectivity& c, const std::vector<Vec2>& values, const std::string& what) {
    DistortionOptions summary_only;
    summary_only.keep_per_face = false;
    const DistortionSummary s = measure_distortion(mesh, c, values, summary_only).summary;
    if (!s.bijective) fail(SMAP_ERROR_NOT_BIJECTIVE, what + " is not bijective: " + folds(s, mesh.face_count()));
    Certificate out;
    out.bijective = true;
    return out;
}

CertifiedValues<Vec2> certify(const Mesh& mesh, const Connectivity& c, const LaplaceOperators& ops, std::vector<Vec2> values,
                              const std::string& what) {
    return certify_values(mesh, c, ops, std::move(values), what);
}

CertifiedValues<Vec3> certify(const Mesh& mesh, const Connectivity& c, const LaplaceOperators& ops, std::vector<Vec3> values,
                              const std::string& what) {
    return certify_values(mesh, c, ops, std::move(values), what);
}

}  // namespace smap::conformal
