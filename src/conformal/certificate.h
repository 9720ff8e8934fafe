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

// The pipeline every genus-0 map runs: solve(operators) with the intrinsic Delaunay operators;
// where that solution folds the mesh's faces and the mesh is not Delaunay already, solve again
// with the mesh's own operators and keep that solution if it is bijective on the mesh; else
// certify the Delaunay solution (drawn on the common subdivision). `values` names the result's
// per-vertex member; the result must have `refinement` and `certificate` members.
template <class Result, class Value, class Solve>
Result solve_certified(const Mesh& mesh, const Connectivity& connectivity, Solve&& solve,
                       std::vector<Value> Result::*values, const std::string& what) {
    const LaplaceOperators delaunay(mesh, connectivity);
    Result r = solve(delaunay);
    if (delaunay.triangulation.flips() > 0 && !bijective_on_mesh(mesh, connectivity, r.*values)) {
        const LaplaceOperators own(mesh, connectivity, false);
        try {
            Result second = solve(own);
            if (bijective_on_mesh(mesh, connectivity, second.*values)) {
                second.certificate.bijective = true;
                second.certificate.delaunay_flips = 0;
                return second;
            }
        } catch (const Error& e) {
            // The mesh's own weights may be negative, which the methods need not survive; the
            // Delaunay solution stands. Cancellation and resource errors still end the call.
            if (e.status() == SMAP_ERROR_CANCELLED || e.status() == SMAP_ERROR_OUT_OF_MEMORY) throw;
        }
    }
    CertifiedValues<Value> certified = certify(mesh, connectivity, delaunay, std::move(r.*values), what);
    r.*values = std::move(certified.values);
    r.refinement = std::move(certified.refinement);
    r.certificate = certified.certificate;
    return r;
}

// The certificate on the mesh's own faces alone, for maps not solved on the intrinsic
// triangulation (the annulus map, whose harmonic conjugate is fitted on the mesh's faces).
Certificate require_bijective(const Mesh& mesh, const Connectivity& connectivity, const std::vector<Vec2>& values,
                              const std::string& what);

}  // namespace smap::conformal
