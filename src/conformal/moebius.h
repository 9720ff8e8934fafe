// smap conformal: eliminating the Moebius ambiguity (dissertation section 3.2.5).
//
// Conformal maps onto the disk, the sphere and the annulus are unique only up to the conformal
// automorphisms of the target. These functions pick one representative:
//  - disk: a marker vertex to the origin, a direction at it to the positive x axis
//    (z -> e^{i theta} (z - a) / (1 - conj(a) z));
//  - sphere: the area-weighted centre of mass at the origin ("balanced"), leaving a rotation,
//    or three marker vertices onto three given points, leaving nothing;
//  - annulus: a boundary marker onto the positive real axis (a rotation).
// The transformations themselves, and stereographic coordinates, are moebius/moebius.h's.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"
#include "moebius/moebius.h"

#include <array>
#include <functional>
#include <vector>

namespace smap::conformal {

using smap::Complex;
using smap::Moebius;

// How the direction at the disk marker is given. A direction vertex q puts the image of q on
// the positive x axis (after the marker is at the origin); a tangent vector t at the marker is
// pushed forward through the face of the marker's fan that contains it. Neither: q is the
// marker's first neighbour in the connectivity's order.
struct DiskNormalization {
    int marker = -1;            // interior vertex to the origin (required here)
    int direction_vertex = -1;  // vertex other than the marker
    Vec3 tangent = Vec3::Zero();
};

// Applies the disk automorphism fixed by `n` (z -> e^{i theta} (z - a) / (1 - conj(a) z)) to uv
// in place and returns it.
Moebius normalize_disk(std::vector<Vec2>& uv, const Mesh& mesh, const Connectivity& connectivity,
                           const DiskNormalization& n);

struct BalanceResult {
    int iterations = 0;
    double residual = 0.0;     // |weighted centroid| at the end
    bool constrained = false;  // stopped short because every further step failed `admissible`
};

// Moves unit vectors by the conformal automorphism of the sphere (a hyperbolic translation of
// the ball) that puts their weighted centroid at the origin. Newton's method on the three
// parameters of the translation; `weights` are the source areas of the vertices, so that the
// pushed-forward area measure is centred.
// `admissible`, when given, must accept every accepted step (the sphere map's guarded balancing
// keeps a bijective start bijective); the balancing stops where no admissible step lowers the
// residual.
BalanceResult balance_on_sphere(std::vector<Vec3>& points, const std::vector<double>& weights,
                                double tolerance = 1e-12, int max_iterations = 100,
                                const std::function<bool(const std::vector<Vec3>&)>& admissible = {});

// The Moebius transformation of the sphere taking the images of three distinct markers to
// three distinct target points (unit vectors), applied to all points.
void three_point_normalize(std::vector<Vec3>& points, const std::array<int, 3>& markers,
                           const std::array<Vec3, 3>& targets);

// Rotates the plane so that uv[marker] lies on the positive real axis.
void rotate_to_positive_real(std::vector<Vec2>& uv, int marker);

}  // namespace smap::conformal
