// smap location: point location, the one home for finding where a point lies on a mesh's
// domain. A query in a domain (the unit sphere, the flat torus, the universal cover) is answered
// with a face and barycentric coordinates (mesh/surface_point.h), and whether a face contained
// it. Maps carry points across with these (surfacemap/), and so do texture transfer and
// morphing (apps/) through the maps.
//
//   sphere_locator.h    a triangulated unit sphere (a genus-0 sphere map): cube-map grid,
//                       O(1) expected per query, containment by exact predicates
//   periodic_locator.h  a periodic triangulation of the plane (a flat torus in lattice
//                       coordinates): uniform grid over the unit cell, O(1) expected
//   cover_location.h    the universal cover of a fundamental domain (genus >= 1): cover
//                       points, positions in copies of the domain, walking across edges
//   disk_walk.h         walking to a point through a triangulation of the plane or the
//                       Poincare disk given face by face in frames (the cover, a map's image)
//   triangle_tree.h     a bounding-volume hierarchy over triangles in space: closest points
//                       and generalized winding numbers (the solids of volume/, projections)
#pragma once

#include "location/cover_location.h"
#include "location/disk_walk.h"
#include "location/periodic_locator.h"
#include "location/sphere_locator.h"
#include "location/triangle_tree.h"
