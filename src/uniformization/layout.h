// smap uniformization: the fundamental domain of a uniformized surface, its deck
// transformations (dissertation 5.3.2, 5.4). Points in the universal cover: location/cover_location.h.
//
// The surface is cut along a system of loops into a topological 4g-gon (topology/cut_to_disk.h)
// and the disk is laid out isometrically, face by face across interior edges, with the
// uniformization metric's edge lengths: in the plane for flat metrics, in the Poincare disk for
// hyperbolic ones (third vertices placed after moving the shared edge to the origin by a disk
// isometry, where hyperbolic placement is exact and well conditioned). The layout is started
// from the face deepest inside the disk so that the domain sits around the origin, where the
// Poincare model is most accurate.
//
// Side s of the polygon is glued to side_partner[s]; the deck transformation T_s is the rigid
// motion taking the partner side onto side s, so T_s(P) is the copy of the domain P across side
// s and T_{partner(s)} = T_s^{-1}. Flat: T_s is the translation between the sides' base-point
// corners (the holonomy of a flat torus has no rotation, so the gluing error measures the whole
// layout error); hyperbolic: the disk isometry matching the two corner pairs. Going around the
// base point, sides k_0 = 0, k_{j+1} = partner(k_j) + 1, the product T_{k_0} T_{k_1} ... of the
// 4g transformations is the identity: the one relation of the surface group, in boundary order.
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"
#include "topology/cut_to_disk.h"
#include "uniformization/poincare_disk.h"
#include "uniformization/ricci_flow.h"

#include <array>
#include <vector>

namespace smap::uniformization {

struct FundamentalDomain {
    Geometry geometry = Geometry::Euclidean;
    topology::DiskCut cut;                 // the polygon (disk vertices index `position`)
    std::vector<Complex> position;         // per disk vertex: the layout (plane or Poincare disk)
    std::vector<int> side_of_halfedge;     // per disk half-edge: its side on the polygon boundary, -1 inside
    std::vector<int> surface_opposite;     // per half-edge: the opposite half-edge on the closed surface
    std::vector<Moebius> deck;             // per side s: T_s, partner side -> side s
    std::vector<double> side_gluing_error; // per side: max |T_s(partner vertex) - vertex| (model coordinates)
    std::vector<int> relation_order;       // k_0 .. k_{4g-1} as above
    double relation_error = 0.0;           // |T_{k_0} ... T_{k_{4g-1}} - identity| (matrix entries)
    double edge_length_error = 0.0;        // max |layout length - metric length| over disk edges
    double max_radius = 0.0;               // hyperbolic: largest |z| of the layout

    int side_count() const { return int(deck.size()); }
    double max_gluing_error() const;
    // Where side s starts on the polygon (its first corner).
    Complex side_start(int side) const;
    // Per face corner of the cut disk (3 per face): its position. A surface vertex on the cut
    // has one position for each side it lies on, so the layout is per corner, not per vertex.
    std::vector<Complex> corner_positions() const;
};

// Lays out `cut` with a metric computed on the cut's surface (SystemOfLoops::mesh: the
// metric's half-edge h is disk half-edge h). Throws SMAP_ERROR_SIZE_MISMATCH if they disagree,
// SMAP_ERROR_NOT_CONVERGED if the metric has degenerate faces.
FundamentalDomain lay_out_fundamental_domain(const topology::DiskCut& cut, const UniformizationMetric& metric,
                                             const Progress& progress = {});

// The period lattice of a flat domain (its deck translations z -> z + w) as a reduced basis
// (Gauss-Lagrange): w1 a shortest period, w2 a shortest one independent of it, oriented so that
// Im(w2 / w1) > 0. The torus is C / (w1 Z + w2 Z); |w1| / |w2| is its modulus. Throws
// SMAP_ERROR_INVALID_ARGUMENT for a hyperbolic domain, SMAP_ERROR_NUMERICAL if the translations
// do not span a lattice.
std::array<Complex, 2> reduced_periods(const FundamentalDomain& domain);

// Isometric layout of a topological disk (or any simply connected face set) from per-half-edge
// lengths, breadth first across interior edges from start_face, whose corner 0 goes to the
// origin and corner 1 onto the positive real axis. Returns per-vertex positions; vertices of
// faces not reached stay NaN.
std::vector<Complex> lay_out_disk(const Mesh& disk, const Connectivity& connectivity, Geometry geometry,
                                  const std::vector<double>& halfedge_length, int start_face);

}  // namespace smap::uniformization
