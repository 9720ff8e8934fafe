// smap conformal: genus-0 conformal maps and their distortion (dissertation chapter 3.2).
//
//   harmonic_map.h  fixed-boundary harmonic map onto the circle or a convex polygon
//   disk_map.h      conformal map of a topological disk onto the unit disk
//   sphere_map.h    conformal map of a closed genus-0 surface onto the unit sphere
//   annulus_map.h   conformal map of a topological annulus onto {1 <= |z| <= R}
//   moebius.h       Moebius normalization of disk, sphere and annulus maps
//   distortion.h    per-face and per-map distortion of any piecewise-linear map
//   distortion_relaxation.h  lowering a fixed-boundary map's conformal distortion into a laid-out surface
//   certificate.h   the intrinsic Delaunay operators the maps use, and the bijectivity certificate
#pragma once

#include "conformal/annulus_map.h"
#include "conformal/certificate.h"
#include "conformal/disk_map.h"
#include "conformal/distortion.h"
#include "conformal/harmonic_map.h"
#include "conformal/moebius.h"
#include "conformal/sphere_map.h"
