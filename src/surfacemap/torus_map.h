// smap surfacemap: the globally optimal map between two closed genus-1 surfaces (dissertation
// chapter 5 for genus 1).
//
// Each surface is uniformized to a flat torus C / Lambda (uniformization/uniformize.h). Between
// flat tori, every homotopy class of maps holds exactly one harmonic map up to translation, and
// it is affine: z -> M z + t, with the real-linear M taking a basis of Lambda_a to the
// corresponding basis of Lambda_b. So there is nothing left to relax: the optimum is exact. In
// the coordinates (s, t) of the two bases (z = s w1 + t w2) the map is a translation, and a point
// is carried across by adding it and locating the result in the target's periodic triangulation.
//
// The homotopy class: both lattices are reduced (shortest basis, Gauss-Lagrange), and among the
// bases of Lambda_b reachable from its reduced basis by the small unimodular changes (entries in
// {-1, 0, 1}, determinant 1), the one whose affine map has the least conformal distortion
// (ratio of M's singular values) is matched with Lambda_a's reduced basis. For two tori of
// revolution with moduli below 1 that matches meridian to meridian and longitude to longitude.
// The translation: landmarks (pairs of source and target vertices) fix it as the circular mean
// of their offsets; without them vertex 0 goes to vertex 0.
#pragma once

#include "core/progress.h"
#include "location/periodic_locator.h"
#include "mesh/intrinsic_triangulation.h"
#include "mesh/mesh.h"
#include "surfacemap/alignment.h"
#include "surfacemap/surface_map.h"
#include "uniformization/uniformize.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <memory>
#include <vector>

namespace smap::surfacemap {

// A mesh of a closed genus-1 surface laid out on its flat torus: per vertex its lattice
// coordinates (s, t) in [0, 1)^2 with respect to the reduced basis (w1, w2) of the periods
// (positively oriented, |w1| <= |w2|), and a point locator for the periodic triangulation.
class FlatTorus {
public:
    // Where the flat metric cannot be drawn on the mesh's own triangles, the torus is the common
    // subdivision the uniformization lays out (uniformization/metric_subdivision.h): mesh() is
    // then that refinement, and refinement() says how it lies in the input's faces.
    FlatTorus(std::shared_ptr<const Mesh> mesh, const uniformization::UniformizeOptions& options,
              const Progress& progress = {});

    const std::shared_ptr<const Mesh>& mesh() const { return mesh_; }
    // Null when the torus is the input mesh itself.
    const std::shared_ptr<const CommonSubdivision>& refinement() const { return refinement_; }
    std::array<std::complex<double>, 2> basis() const { return basis_; }
    double modulus() const { return std::abs(basis_[0]) / std::abs(basis_[1]); }
    // Lattice coordinates of the corners of face f, unwrapped into one copy (corner 0 in [0, 1)^2).
    const std::array<Eigen::Vector2d, 3>& face_coordinates(int face) const { return locator_.face(face); }
    const std::vector<Eigen::Vector2d>& vertex_coordinates() const { return coordinates_; }
    // The point at lattice coordinates c (any copy).
    Location locate(const Eigen::Vector2d& c) const { return locator_.locate(c); }
    int flipped_triangles() const { return flipped_; }
    double area_error() const { return area_error_; }
    const uniformization::UniformizationMetric& metric() const { return metric_; }

private:
    std::shared_ptr<const Mesh> mesh_;
    std::shared_ptr<const CommonSubdivision> refinement_;
    std::array<std::complex<double>, 2> basis_;
    std::array<Eigen::Vector2d, 3> unwrapped_face(int face) const;

    std::vector<Eigen::Vector2d> coordinates_;
    location::PeriodicLocator locator_;  // over the faces unwrapped into one copy each
    uniformization::UniformizationMetric metric_;
    int flipped_ = 0;
    double area_error_ = 0.0;
};

// The flat-torus link: lattice coordinates of a, times the basis change, plus the translation.
class FlatTorusLink : public MapLink {
public:
    // `change` maps a's lattice coordinates to b's (an integer unimodular matrix), `shift` is
    // added after it.
    FlatTorusLink(std::shared_ptr<const FlatTorus> a, std::shared_ptr<const FlatTorus> b, const Eigen::Matrix2d& change,
                  const Eigen::Vector2d& shift);

    const std::shared_ptr<const Mesh>& mesh_a() const override { return a_->mesh(); }
    const std::shared_ptr<const Mesh>& mesh_b() const override { return b_->mesh(); }
    Location a_to_b(const SurfacePoint& p) const override;
    Location b_to_a(const SurfacePoint& p) const override;
    DomainDiagnostics diagnostics() const override;

private:
    std::shared_ptr<const FlatTorus> a_, b_;
    Eigen::Matrix2d change_, inverse_;
    Eigen::Vector2d shift_;
};

// The 20 integer matrices of determinant 1 with entries in {-1, 0, 1}: the basis changes between
// two reduced lattice bases that the torus map and the shape comparison on flat tori search.
std::vector<Eigen::Matrix2d> small_unimodular_changes();

struct TorusMapOptions {
    uniformization::UniformizeOptions uniformize;
    std::vector<Landmark> landmarks;  // only the translation is fitted to them
};

struct TorusMap {
    SurfaceMap map;
    double source_modulus = 0.0, target_modulus = 0.0;  // |w1| / |w2| of the reduced bases
    Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();        // M: source layout -> target layout
    double conformal_distortion = 1.0;  // sigma_max / sigma_min of M (1: the tori are similar)
    Eigen::Matrix2d basis_change = Eigen::Matrix2d::Identity();  // source -> target lattice coordinates
    double seconds = 0.0;
};

// Errors name the surface ("source: ..." / "target: ...") for anything but a closed genus-1 mesh.
TorusMap map_genus1(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                    const TorusMapOptions& options = {}, const Progress& progress = {});

}  // namespace smap::surfacemap
