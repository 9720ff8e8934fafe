// smap conformal (internal): the harmonic conjugate of a harmonic function on a topological
// annulus, and the exponential map onto a canonical annulus {1 <= |z| <= R}.
//
// u is harmonic with constant values on the two boundary loops (0 inside, 1 outside for an
// annulus; minus the Green's function for a punctured disk). Its conjugate v, dv = *du, is
// multi-valued: it grows by the period P (the flux of grad u across the annulus) around the
// core loop. We cut the annulus along a shortest edge path from the inner to the outer loop and
// find v as the least-squares fit of grad v to the rotated gradient n x grad u, with the values
// on one side of the cut raised by P (one sparse solve with the cotangent Laplacian). Then
// z = exp(2 pi (u + i v) / P) is single-valued and conformal.
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include "mesh/geometry.h"

#include <vector>

namespace smap::conformal {

// Shortest edge path (by 3D length) from a vertex with on_inner set to one with on_outer set,
// through vertices on neither. Throws SMAP_ERROR_BAD_GEOMETRY if there is none.
std::vector<int> shortest_cut(const Mesh& mesh, const Connectivity& connectivity, const std::vector<char>& on_inner,
                              const std::vector<char>& on_outer);

struct Conjugate {
    Eigen::VectorXd v;
    double period = 0.0;    // flux of grad u out through the outer loop
    double residual = 0.0;  // relative L2 misfit |grad v - n x grad u| / |grad u|
};

Conjugate harmonic_conjugate(const Mesh& mesh, const Connectivity& connectivity, const SparseMatrix& laplacian,
                             const Eigen::VectorXd& u, const std::vector<char>& on_outer, const std::vector<int>& cut);

// z_i = exp(2 pi (u_i + i v_i) / period).
std::vector<Vec2> exponential_map(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double period);

}  // namespace smap::conformal
