// smap conformal (internal): the harmonic conjugate of a harmonic function on a topological
// annulus, and the exponential map onto a canonical annulus {1 <= |z| <= R}.
//
// u is harmonic with 0 on the inner loop and 1 on the outer one. Its conjugate v, dv = *du, is
// multi-valued: it grows by the period P (the flux of grad u across the annulus) around the
// core loop. Smoothly, v is the function of least Dirichlet energy among those that jump by P
// across a cut from the inner to the outer loop (the energy's natural boundary condition is
// dv/dn = 0, which *du satisfies on level sets of u). Discretely we take that minimizer for the
// same edge weights as u: one solve with the Laplacian u was found with, using only edge
// weights, so it works on an intrinsic triangulation as on the mesh's own. With non-negative
// weights, u and v are two harmonic one-forms of the doubled annulus (a torus), and their map
// to the flat cylinder embeds every triangle (Gortler, Gotsman and Thurston 2006). Then
// z = exp(2 pi (u + i v) / P) is single-valued and conformal.
#pragma once

#include "mesh/geometry.h"
#include "mesh/intrinsic_triangulation.h"

#include <vector>

namespace smap::conformal {

// Shortest path of edges (by length) from a vertex with on_inner set to one with on_outer set,
// through vertices on neither, as half-edges in order. Throws SMAP_ERROR_BAD_GEOMETRY if there
// is none.
std::vector<int> shortest_cut(const IntrinsicTriangulation& triangulation, const std::vector<char>& on_inner,
                              const std::vector<char>& on_outer);

struct Conjugate {
    Eigen::VectorXd v;
    double period = 0.0;    // flux of grad u out through the outer loop (u's Dirichlet energy)
    // |E(v) - E(u)| / E(u): smoothly |grad v| = |grad u| pointwise, so the two energies agree;
    // discretely they differ by the triangulation's departure from conformality, which shrinks
    // under refinement.
    double residual = 0.0;
};

// `laplacian` is the (possibly weight-clamped) cotangent Laplacian of `triangulation` that u
// was solved with. v is oriented so that (u, v) keeps the triangles' orientation.
Conjugate harmonic_conjugate(const IntrinsicTriangulation& triangulation, const SparseMatrix& laplacian,
                             const Eigen::VectorXd& u, const std::vector<char>& on_outer, const std::vector<int>& cut);

// z_i = exp(2 pi (u_i + i v_i) / period).
std::vector<Vec2> exponential_map(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double period);

}  // namespace smap::conformal
