// smap volume: harmonic volumetric maps between solids by the method of fundamental solutions
// (dissertation chapter 6) and their applications (chapter 8).
//
// What the module offers, one header each:
//   solid.h             a solid from its closed boundary (any genus, hollow solids), inside test
//                       (winding number, location/triangle_tree.h), signed distance, and the checks
//                       that a boundary bounds one
//   offset_surface.h    the outer offset surface {dist = d} where the sources live
//   sampling.h          area sampling, farthest-point subsets, Fibonacci spheres
//   least_squares.h     the dense factorization computed once (blocked QR, COD, truncated SVD)
//   mfs_domain.h        source and collocation placement and the factorized system of a solid;
//                       solve() turns any per-vertex boundary condition into a field
//   harmonic_field.h    f(x) = sum w_j / (4 pi |x - s_j|), evaluated in batches with Jacobians
//   measures.h          C-Error, harmonic and deformation energy on a grid, strain, stress,
//                       fold-overs
//   export.h            PLY point clouds with scalar fields, PNG cross-sections (colour map)
//   tet_mesh.h          MEDIT / TetGen tetrahedral meshes, regular tet grids, remeshing
//   applications.h      solid textures, information transfer, deformation-sequence energies
//   point_file.h        .xyz point files for the command line
//   reproduction.h      known-answer checks: affine and harmonic polynomial maps reproduced inside
//
// Typical use:
//   MfsDomain domain(source_boundary);                 // places points, factorizes once
//   HarmonicField map = domain.solve(target_positions); // one multiplication per boundary map
//   FieldEvaluation e = map.evaluate(points, true);     // images and Jacobians
//   EnergyReport energy = map_energies(domain, map, target_positions, {});
#pragma once

#include "volume/applications.h"
#include "volume/export.h"
#include "volume/harmonic_field.h"
#include "volume/least_squares.h"
#include "volume/measures.h"
#include "volume/mfs_domain.h"
#include "volume/offset_surface.h"
#include "volume/point_file.h"
#include "volume/reproduction.h"
#include "volume/sampling.h"
#include "volume/solid.h"
#include "volume/tet_mesh.h"
