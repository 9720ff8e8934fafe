// smap uniformization: flat and hyperbolic uniformization of closed surfaces of genus >= 1
// (dissertation 5.2.1, 5.2.4, 5.4, 5.5.1).
//
//   poincare_disk.h  the plane and the Poincare disk: Moebius rigid motions, hyperbolic
//                    distance, triangle placement, barycentric points (hyperboloid model)
//   penner_flips.h   triangulations in Penner coordinates and their Ptolemy flips
//   ricci_flow.h     the uniformization metric: discrete conformal vertex scaling solved by
//                    Newton's method (or the gradient flow du/dt = -K, for comparison)
//   metric_subdivision.h  the metric drawn exactly on the common subdivision of the mesh and
//                    the Delaunay triangulation it was solved on
//   layout.h         the fundamental 4g-gon laid out isometrically, its deck transformations
//                    and the group relation (points in its universal cover: location/)
//   charts.h         local isometric charts of disk face sets, recentred at a point
//   uniformize.h     the pipeline: loops, metric, cut, layout
#pragma once

#include "uniformization/charts.h"
#include "uniformization/layout.h"
#include "uniformization/metric_subdivision.h"
#include "uniformization/penner_flips.h"
#include "uniformization/poincare_disk.h"
#include "uniformization/ricci_flow.h"
#include "uniformization/uniformize.h"
