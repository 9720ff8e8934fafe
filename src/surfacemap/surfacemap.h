// smap surfacemap: maps between two surfaces, f: S1 -> S2 (dissertation chapters 5.6-5.7, 7).
// Points on meshes are mesh/surface_point.h; the point location the maps use is location/.
//
//   surface_map.h     the map object: vertex tables both ways, evaluation of f and f^-1 anywhere,
//                     composition and inversion; MapLink, the interface map constructions
//                     implement (SphericalLink: both meshes embedded on the unit sphere)
//   refinement_link.h the identity between a mesh and a refinement of it (a common subdivision),
//                     so maps built on refined surfaces are expressed on the input meshes
//   moebius.h         the least-squares Moebius fit of point pairs on the sphere
//   alignment.h       aligning two sphere maps: landmarks (Moebius fit and an exact warp) or
//                     centring and principal axes
//   genus0_map.h      the genus-0 construction: sphere maps, alignment, point location
//   curve_patch_map.h the piecewise map through matched feature curves: patches onto the disk
//                     and the flat cylinder (segmentation transfer)
//   pants_map.h       the piecewise map through consistent pants decompositions (chapter 4):
//                     any genus and boundaries, across a change of genus by surgery points
//   torus_map.h       the genus-1 construction: flat tori, the affine harmonic map between them
//                     (least-distortion homotopy class)
//   map_quality.h     D', area ratio, flips, harmonic energy, round trip, bijectivity verdict
//   map_json.h        the MAP.json and landmark file formats, and report sections
//   fold_refinement.h cutting a map's source into the overlay cells of the two meshes where its
//                     straight image triangles fold (overlay_cells.h: what a link offers)
#pragma once

#include "surfacemap/alignment.h"
#include "surfacemap/curve_patch_map.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/map_json.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/moebius.h"
#include "surfacemap/pants_map.h"
#include "surfacemap/refinement_link.h"
#include "surfacemap/surface_map.h"
#include "surfacemap/torus_map.h"
