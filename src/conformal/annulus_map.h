// smap conformal: conformal map of a topological annulus onto the canonical annulus
// {1 <= |z| <= R} (dissertation section 3.2.4).
//
// u is the harmonic function equal to 0 on the inner loop and 1 on the outer one; its conjugate
// comes through the period of *du across a cut (conformal/conjugate.h), and z = exp(2 pi (u + iv)
// / P) maps onto the canonical annulus. R = exp(2 pi / P) is the surface's conformal modulus, an
// output. Normalization (section 3.2.5): a boundary marker goes to the positive real axis, so
// a marker on the outer loop lands on R and one on the inner loop on 1. Both functions are
// solved with the intrinsic Delaunay Laplacian and the map certified like the disk and sphere
// maps (conformal/certificate.h).
#pragma once

#include "conformal/certificate.h"

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <memory>
#include <vector>

namespace smap::conformal {

struct AnnulusMapOptions {
    int inner_vertex = -1;  // a vertex of the loop that goes to |z| = 1; -1: the shorter loop
    int marker = -1;        // boundary vertex to the positive real axis; -1: the outer loop's
                            // lowest-numbered vertex
};

struct AnnulusMapResult {
    std::vector<Vec2> uv;
    double modulus = 1.0;             // R, outer radius of the canonical annulus
    int marker = -1;                  // the boundary vertex on the positive real axis
    double period = 0.0;              // flux of grad u (the discrete Dirichlet energy of u)
    double conjugate_residual = 0.0;  // |E(v) - E(u)| / E(u), conjugate.h
    std::vector<int> inner_loop, outer_loop;
    // Set when the map is bijective only on the common subdivision of the input and its
    // intrinsic Delaunay triangulation; uv then holds one point per vertex of refinement->mesh
    // (the input's vertices first, in order).
    std::shared_ptr<const CommonSubdivision> refinement;
    Certificate certificate;
};

// Throws SMAP_ERROR_WRONG_TOPOLOGY unless the mesh is one genus-0 component with two boundary
// loops; SMAP_ERROR_INVALID_ARGUMENT for an inner vertex or marker that is not on the boundary;
// SMAP_ERROR_NOT_BIJECTIVE, with the counts, when the map folds a face.
AnnulusMapResult annulus_map(const Mesh& mesh, const Connectivity& connectivity, const AnnulusMapOptions& options = {},
                             const Progress& progress = {});

}  // namespace smap::conformal
