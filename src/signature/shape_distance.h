// smap signature: the conformal shape distance of dissertation section 7.4 between two closed
// shapes of one genus, 0 or 1, from their conformal representations on the canonical domain of
// that genus (conformal_representation.h).
//
// Genus 0, on the sphere:
//
//     E(S1, S2) = min over rotations R of  integral over S^2 of
//                 |lambda1(x) - lambda2(R x)|^2 + beta |H1(x) - H2(R x)|^2 dx
//
// Each representation is a centred conformal sphere map, unique up to a rotation of the sphere,
// so the rotation is the whole freedom left: the Moebius part is fixed by the centring (the
// pushed-forward area measure has its centre of mass at the origin), the same gauge the genus-0
// surface map aligns in (surfacemap/alignment.h). Both shapes are scaled to area 4 pi, so E is
// invariant to rigid motion and uniform scale, and zero (to discretization) for a re-triangulated
// copy. `distance` = sqrt(E) is the quotient of an L2 distance by the rotations, which act on
// L2(S^2) isometrically: it is symmetric and obeys the triangle inequality whenever the search
// finds the global minimum. E itself (a squared distance) does not.
//
// Search: candidate rotations built from the shapes' sphere frames and principal axes (the 24
// axis correspondences of the default alignment) and `spread_rotations` rotations spread over
// SO(3), all scored on the coarse grids; the best `refined` candidates at least 30 degrees apart
// are refined by pattern search (surfacemap::pattern_search_rotation) on the coarse grid from 8
// down to 1 degree, and the best of them on the medium grid down to 0.1 degree (at most 60
// evaluations per stage); the integral is the fine grid's quadrature (cell areas, bilinear
// interpolation of the second shape) at that rotation. The pair is always
// evaluated in one canonical order, so d(S1, S2) == d(S2, S1) exactly.
//
// Genus 1, on the unit torus T = R^2 / Z^2 of lattice coordinates (area 4 pi):
//
//     E(S1, S2) = min over C, t of  integral over T of
//                 |lambda1(x) - lambda2(C x + t)|^2 + beta |H1(x) - H2(C x + t)|^2 dx
//
// over the translations t of the torus and the basis changes C in SL(2, Z): each representation
// is fixed up to those (the harmonic maps between flat tori are affine, unique up to translation
// in each homotopy class), and each acts on L2(T) isometrically, so sqrt(E) is again a quotient
// distance. C ranges over the 20 changes with entries in {-1, 0, 1} (surfacemap/torus_map.h):
// both representations use reduced bases, so the class of least distortion, and every symmetry
// of a reduced basis (the sign, and the square and hexagonal lattices' turns), is among them. For
// each C every translation of the grid is scored at once as a cross-correlation by the 2D FFT
// (C permutes the grid's nodes exactly, so the changed grid's coefficients are the stored ones
// permuted by C^-T: one inverse transform per C); the best translation is refined between nodes
// by a parabola through its neighbours, and the best `refined` (C, t) are evaluated by the
// quadrature with the second shape bilinearly interpolated.
//
// Genus g >= 2, on the canonical surface C of that genus (area 4 pi):
//
//     E(S1, S2) = min over the symmetries s of C of  sum over vertices v of C of
//                 A(v) (|lambda1(v) - lambda2(s v)|^2 + beta |H1(v) - H2(s v)|^2)
//
// with A(v) C's vertex areas and the second shape's values interpolated where s takes v; the
// symmetries are the four half turns of C (conformal_representation.h), which act on L2(C)
// isometrically up to the mesh's asymmetry.
// Different genera: SMAP_ERROR_WRONG_TOPOLOGY naming both.
#pragma once

#include "signature/conformal_representation.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace smap::signature {

struct ShapeDistanceOptions {
    double beta = 1.0;  // weight of the mean-curvature term
    int spread_rotations = 300;
    int refined = 3;
};

struct ShapeDistance {
    double energy = 0.0;                                     // E at the chosen rotation
    double distance = 0.0;                                   // sqrt(E)
    double lambda_energy = 0.0;                              // the conformal-factor part of E
    double curvature_energy = 0.0;                           // the mean-curvature part (before beta)
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // genus 0: first shape's sphere to the second's
    // Genus 1: the first shape's lattice coordinates x go to the second's at C x + t.
    Eigen::Matrix2d lattice_change = Eigen::Matrix2d::Identity();
    Eigen::Vector2d translation = Eigen::Vector2d::Zero();
    int symmetry = 0;  // genus >= 2: the symmetry of C (0 the identity, 1-3 the half turns about x, y, z)
    int evaluations = 0;
};

// SMAP_ERROR_INVALID_ARGUMENT for a negative or non-finite beta or grids of different sizes.
ShapeDistance shape_distance(const ConformalRepresentation& first, const ConformalRepresentation& second,
                             const ShapeDistanceOptions& options = {});

// Where two shapes differ (figure 10): per vertex of the first shape (its input vertices first,
// then those of its domain map's refinement, if any), the integrand of E at the vertex's domain
// point x, |f1(x) - f2(R x)|^2 + beta |H1(x) - H2(R x)|^2, with R the distance's rotation (genus
// 1: x -> C x + t) and
// both shapes' values interpolated from their fine grids as E's quadrature takes them; beta = 0
// gives the bending-invariant field. Its integral over the domain is E.
std::vector<double> difference_field(const ConformalRepresentation& first, const ConformalRepresentation& second,
                                     const ShapeDistance& distance, double beta);

// The report of a comparison: distance, energy and its terms, beta, the genus and domain, the
// conformal-factor term used, the alignment found (genus 0 `rotation`; genus 1 `lattice_change`
// and `translation`; genus >= 2 `symmetry` and each shape's `pairing` onto the canonical
// surface), and whether both domain maps met their tolerance (`domain_maps_converged`).
nlohmann::ordered_json shape_distance_json(const ConformalRepresentation& first, const ConformalRepresentation& second,
                                           const ShapeDistance& distance, double beta, bool log_conformal_factor);

}  // namespace smap::signature
