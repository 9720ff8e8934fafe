// smap topology: algebraic intersection number of two oriented closed curves on a surface.
//
// Curves are closed vertex paths (front() == back()) along edges of one mesh. They may share
// vertices and whole segments and need not be simple: each pass of `a` through a vertex p is
// a strand with a left and a right side there, and a passage of `b` through p counts half the
// change of side it makes with respect to that strand (0 while it runs along it). Summed over
// a run of `b` along `a` this is +1 if `b` comes from the right of `a` and leaves to its left,
// -1 the other way, 0 if it touches and returns; so the count is the homological intersection
// number, with a . b = +1 when b crosses a from right to left (the frame (a', b') is
// positively oriented, the normal being the one the face orientation gives). Exact integer
// arithmetic; linear time in the curve lengths times vertex valence.
#pragma once

#include "mesh/connectivity.h"

#include <vector>

namespace smap::topology {

// Throws SMAP_ERROR_INVALID_ARGUMENT if a curve is not closed or two consecutive vertices are
// not joined by an edge (naming the curve and the vertices).
int intersection_number(const Connectivity& connectivity, const std::vector<int>& a, const std::vector<int>& b);

// The same count as a 1-cochain: value[e] for edge e of `connectivity`, read along its
// edge_halfedge (from -> to), so that a . b is the sum of value[edge] * (+1 along, -1 against)
// over the edges of b. Non-zero only on edges that touch a; for many curves b against one a.
std::vector<int> intersection_cocycle(const Connectivity& connectivity, const std::vector<int>& a);

// Matrix M[i][j] = curves[i] . curves[j] (antisymmetric).
std::vector<std::vector<int>> intersection_matrix(const Connectivity& connectivity,
                                                  const std::vector<std::vector<int>>& curves);

}  // namespace smap::topology
