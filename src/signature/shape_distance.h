// smap signature: the conformal shape distance of dissertation section 7.4 between two closed
// genus-0 shapes, from their conformal representations (conformal_representation.h).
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
#pragma once

#include "signature/conformal_representation.h"

#include <Eigen/Core>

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
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // first shape's sphere to the second's
    int evaluations = 0;
};

// SMAP_ERROR_INVALID_ARGUMENT for a negative or non-finite beta or grids of different sizes.
ShapeDistance shape_distance(const ConformalRepresentation& first, const ConformalRepresentation& second,
                             const ShapeDistanceOptions& options = {});

// Where two shapes differ (figure 10): per vertex of the first shape (its input vertices first,
// then those of its sphere map's refinement, if any), the integrand of E at the vertex's sphere
// point x, |f1(x) - f2(R x)|^2 + beta |H1(x) - H2(R x)|^2, with R the distance's rotation and
// both shapes' values interpolated from their fine grids as E's quadrature takes them; beta = 0
// gives the bending-invariant field. Its integral over the sphere is E.
std::vector<double> difference_field(const ConformalRepresentation& first, const ConformalRepresentation& second,
                                     const ShapeDistance& distance, double beta);

}  // namespace smap::signature
