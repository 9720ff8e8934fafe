// smap signature: curve signatures, curve matching and conformal shape comparison
// (dissertation chapter 3, sections 3.1 to 3.3, and section 7.4).
//
//   curve_signature.h          the signature of a simple closed vertex cycle on a genus-0 mesh:
//                              the diffeomorphism of the unit circle induced by the conformal maps
//                              of the two sides the curve cuts the surface into
//   signature_distance.h       L2 distance between two signatures modulo the Moebius
//                              transformations of the disk (the equivalence of equation (3))
//   assignment.h               optimal one-to-one assignment of a cost matrix (Hungarian algorithm)
//   curve_matching.h           matching two sets of curves by signature distance
//   plane_section.h            a ready-made curve: the section by a plane through the centroid
//                              normal to a principal axis, as a simple vertex cycle
//   conformal_representation.h a closed genus-0 shape's conformal factor and mean curvature on the
//                              unit sphere, resampled on a fixed grid
//   shape_distance.h           the matching energy E(S1, S2) of section 7.4 between two
//                              representations, minimized over the rotations of the sphere
#pragma once

#include "signature/assignment.h"
#include "signature/conformal_representation.h"
#include "signature/curve_matching.h"
#include "signature/curve_signature.h"
#include "signature/plane_section.h"
#include "signature/shape_distance.h"
#include "signature/signature_distance.h"
