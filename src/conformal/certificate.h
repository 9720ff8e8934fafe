// smap conformal: the intrinsic Delaunay operators the genus-0 maps are solved with, and the
// certificate every map passes before it is returned.
//
// Why Delaunay: the mesh's own cotangent weights are negative across edges whose opposite angles
// sum past pi, and real meshes (scans, decimations) have many; a harmonic map with negative
// weights folds. The cotangent Laplacian of the intrinsic Delaunay triangulation of the same
// surface (mesh/intrinsic_triangulation.h) has non-negative weights and the same conformal
// limit, so a disk map built on it embeds every intrinsic triangle.
//
// The certificate: the map's values at the vertices, drawn on the mesh's own triangles, must
// be bijective (no flipped or degenerate face, degree one: conformal/distortion.h). Where the
// mesh's triangles fold although the intrinsic ones do not, the map is drawn exactly on the
// common subdivision of the two triangulations (the refined mesh: input vertices first, the
// added ones after), and that drawing is checked again. A map that fails the check on the
// intrinsic triangles, or on the refined mesh, is an SMAP_ERROR_NOT_BIJECTIVE error with the
// counts, never a result.
#pragma once

#include "conformal/distortion.h"
#include "core/error.h"
#include "mesh/intrinsic_triangulation.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace smap::conformal {

// The operators a map is solved with: of the intrinsic Delaunay triangulation (the default), or
// of the mesh's own triangulation (`intrinsic_delaunay` false), which the maps try second when
// the Delaunay solution folds the mesh's faces, before refining (a map drawn on the input's own
// triangles is what most users want).
struct LaplaceOperators {
    LaplaceOperators(const Mesh& mesh, const Connectivity& connectivity, bool intrinsic_delaunay = true);
    IntrinsicTriangulation triangulation;
    SparseMatrix laplacian;     // intrinsic Delaunay cotangent Laplacian
    std::vector<double> areas;  // lumped vertex areas (a third of each incident triangle)
    int clamped_weights = 0;    // edges whose weight was raised to the positive floor (see .cpp)
};

struct Certificate {
    int delaunay_flips = 0;   // edge flips from the mesh to its intrinsic Delaunay triangulation
    int clamped_weights = 0;  // Laplacian weights raised to stay positive (a few, at sharp tips)
    int mesh_flips = 0;       // mesh faces folded when the map is drawn on them
    int added_vertices = 0;   // by the common subdivision (0: drawn on the mesh itself)
    int added_faces = 0;
    bool bijective = false;   // true for every returned map
};

// A certified map: values per vertex of `mesh()` (the input, or the refined mesh when
// `refinement` is set).
template <class Value>
struct CertifiedValues {
    std::vector<Value> values;
    std::shared_ptr<const CommonSubdivision> refinement;
    Certificate certificate;
};

// Checks `values` (per input vertex) on the input's faces and, where they fold, on the common
// subdivision with `operators.triangulation`. `on_sphere` renormalizes the values carried to
// added vertices onto the unit sphere. `what` names the map in messages ("disk map").
CertifiedValues<Vec2> certify(const Mesh& mesh, const Connectivity& connectivity, const LaplaceOperators& operators,
                              std::vector<Vec2> values, const std::string& what);
CertifiedValues<Vec3> certify(const Mesh& mesh, const Connectivity& connectivity, const LaplaceOperators& operators,
                              std::vector<Vec3> values, const std::string& what);

// Whether the values are bijective on the mesh's own faces (no flip or degenerate face, degree one).
bool bijective_on_mesh(const Mesh& mesh, const Connectivity& connectivity, const std::vector<Vec2>& values);
bool bijective_on_mesh(const Mesh& mesh, const Connectivity& connectivity, const std::vector<Vec3>& values);

// The pipeline every genus-0 map runs. solve(operators, k) runs method k of `methods` (in order
// of preference) and returns its values, or nothing when the method found no map (it may also
// throw SMAP_ERROR_NOT_BIJECTIVE for that). Method by method, the first map bijective on the
// mesh's own faces wins, solved with the intrinsic Delaunay operators or, where the mesh is not
// Delaunay already, with the mesh's own; else the first Delaunay map that passes the
// certificate on the common subdivision. `values` names the result's per-vertex member; the
// result must have `refinement` and `certificate` members.
template <class Result, class Value, class Solve>
Result solve_certified(const Mesh& mesh, const Connectivity& connectivity, int methods, Solve&& solve,
                       std::vector<Value> Result::*values, const std::string& what) {
    auto attempt = [&](const LaplaceOperators& ops, int k, std::string& failure) -> std::optional<Result> {
        try {
            return solve(ops, k);
        } catch (const Error& e) {
            if (e.status() != SMAP_ERROR_NOT_BIJECTIVE) throw;
            failure = e.what();
            return std::nullopt;
        }
    };
    const LaplaceOperators delaunay(mesh, connectivity);
    std::vector<Result> delaunay_results;
    std::string failure = what + " found no map to certify";
    std::unique_ptr<LaplaceOperators> own;
    for (int k = 0; k < methods; ++k) {
        std::optional<Result> r = attempt(delaunay, k, failure);
        if (r && bijective_on_mesh(mesh, connectivity, (*r).*values)) {
            r->certificate.bijective = true;
            r->certificate.delaunay_flips = delaunay.triangulation.flips();
            r->certificate.clamped_weights = delaunay.clamped_weights;
            return std::move(*r);
        }
        if (r) delaunay_results.push_back(std::move(*r));
        // The same method with the mesh's own weights before the next method: a preferred
        // method's map certified on the mesh's faces beats a later one's, and the second solve
        // of a method can start from the first's answer (the solver's state, captured by solve).
        if (delaunay.triangulation.flips() > 0) {
            if (!own) own = std::make_unique<LaplaceOperators>(mesh, connectivity, false);
            // The mesh's own weights may be negative, which a method need not survive: any
            // failure here only means this attempt found nothing.
            std::optional<Result> o;
            try {
                o = solve(*own, k);
            } catch (const Error& e) {
                if (e.status() == SMAP_ERROR_CANCELLED) throw;
            }
            if (o && bijective_on_mesh(mesh, connectivity, (*o).*values)) {
                o->certificate.bijective = true;
                return std::move(*o);
            }
        }
    }
    for (Result& r : delaunay_results) {
        try {
            CertifiedValues<Value> certified = certify(mesh, connectivity, delaunay, std::move(r.*values), what);
            r.*values = std::move(certified.values);
            r.refinement = std::move(certified.refinement);
            r.certificate = certified.certificate;
            return std::move(r);
        } catch (const Error& e) {
            if (e.status() != SMAP_ERROR_NOT_BIJECTIVE) throw;
            failure = e.what();
        }
    }
    fail(SMAP_ERROR_NOT_BIJECTIVE, failure);
}

// The certificate on the mesh's own faces alone, for maps not solved on the intrinsic
// triangulation (the annulus map, whose harmonic conjugate is fitted on the mesh's faces).
Certificate require_bijective(const Mesh& mesh, const Connectivity& connectivity, const std::vector<Vec2>& values,
                              const std::string& what);

}  // namespace smap::conformal
