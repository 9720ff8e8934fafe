// smap surfacemap: the homotopy class of a map between closed surfaces of genus g >= 2, read and
// chosen through first homology in the handle and tunnel bases of the two surfaces (dissertation
// 5.3: "consistent homotopy bases"; topology/handle_tunnel_loops.h).
//
// Basis. Each surface's handle loops h_1..h_g (bounding inside the solid) and tunnel loops
// t_1..t_g (bounding outside), in that order, form a symplectic basis of H1: h_i . t_j = delta_ij,
// h_i . h_j = t_i . t_j = 0. A closed walk's coordinates follow from its intersection numbers with
// the basis loops (exact integers, topology/homologous_cycles.h).
//
// Action. The image of a source basis loop under a lifted map (hyperbolic_map.h) is traced in the
// target's universal cover: from the image of each loop vertex to the next one's, the walk through
// the tiling visits a chain of faces; projected to the target's input mesh and turned into a
// vertex walk within those faces (homotopic to the image curve), its coordinates are a column of
// the action matrix M (2g x 2g, target coordinates of the image of source basis vector j). M is
// symplectic and fixed by the homotopy class; relaxation does not change it.
//
// Pairing. Source handle i onto target handle sigma(i) with orientation s_i = +-1 (handle and
// tunnel reversed together, so orientation is kept) is the action h_i -> s_i h_sigma(i),
// t_i -> s_i t_sigma(i). Written for users as one signed, 1-based target handle per source handle:
// "2,-1" sends handle 1 onto handle 2 and handle 2 reversed onto handle 1. The positional pairing
// matches the pairs by the distance of their tunnel loops' centres after the rigid alignment of
// the two shapes (all permutations up to genus 8, greedily above) and orients each by the sign of
// its tunnel's vector area against its partner's. Tunnels, not handles: a tunnel runs round its
// hole, so its centre and vector area (the hole's axis) do not depend on where on the ring the
// loop lies; a handle loop's vector area follows the ring's tangent where it sits, which turns
// over half way round, so two handle loops of one class can point apart.
//
// Choosing a class. Composing a map with a Dehn twist of the source along a simple closed curve c
// changes its action by the transvection T_c: w -> w + (w . c) c. On a lift it is exact and
// combinatorial (twist_lift): the deck element of every edge leaving c to its right is multiplied
// by the deck element of the image of c. Any symplectic change of basis is a product of
// transvections (transvection_factors: the columns are reduced pair by pair by Euclid's algorithm
// with powers of the transvections of the basis vectors and of f_j - e_l), and every primitive
// class has a simple loop, found as the shortest simple walk of the class; so a lift can be
// twisted into the class of any pairing, and relaxation then finds the harmonic map in that
// class. In floating point the twists' deck elements limit how far that goes (twist_into_class).
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"
#include "surfacemap/hyperbolic_map.h"
#include "topology/handle_tunnel_loops.h"
#include "topology/homologous_cycles.h"
#include "topology/integer_lattice.h"

#include <functional>
#include <string>
#include <vector>

namespace smap::surfacemap {

// The handle and tunnel loops of a surface as a symplectic basis of H1 (see the top).
struct HomologyBasis {
    int genus = 0;
    topology::HandleTunnelLoops loops;
    std::vector<std::vector<int>> loop_paths;  // h_1..h_g, t_1..t_g (closed vertex paths)
    topology::IntersectionCocycles cocycles;
    // Coordinates of a closed vertex walk on the surface.
    topology::IntegerVector coordinates(const Connectivity& connectivity, const std::vector<int>& walk) const;
    // Intersection numbers (b_j . x)_j of the class with coordinates x.
    topology::IntegerVector intersections(const topology::IntegerVector& x) const;
};
// SMAP_ERROR_BAD_GEOMETRY (from handle_tunnel_loops, or when the loops are not a symplectic basis).
HomologyBasis homology_basis(const Mesh& surface, const Connectivity& connectivity, const Progress& progress = {});

// The action matrix of a continuous lift (see the top). `target_input` is the connectivity of
// target.input(). SMAP_ERROR_INTERNAL if an image cannot be walked to.
topology::IntegerMatrix homology_action(const Connectivity& source, const HomologyBasis& source_basis,
                                        const HyperbolicLift& lift, const HyperbolicSurface& target,
                                        const Connectivity& target_input, const HomologyBasis& target_basis);

struct HandlePairing {
    std::vector<int> handle;  // per source handle: its target handle (0-based)
    std::vector<int> sign;    // +1 or -1
};
topology::IntegerMatrix pairing_action(const HandlePairing& pairing);
// The pairing an action is, if it is one (a signed permutation of the pairs).
bool action_pairing(const topology::IntegerMatrix& action, HandlePairing& pairing);
// "2,-1" (see the top) and back; SMAP_ERROR_INVALID_ARGUMENT unless it names every target handle
// once.
std::string pairing_text(const HandlePairing& pairing);
HandlePairing pairing_from_signed(const std::vector<int>& signed_handles, int genus);
// "2,-1" -> {2, -1}: the text's signed handles, checked against a genus by pairing_from_signed.
// SMAP_ERROR_INVALID_ARGUMENT naming the entry that is not an integer.
std::vector<int> signed_handles_of(const std::string& text);
HandlePairing positional_pairing(const Mesh& source, const HomologyBasis& source_basis, const Mesh& target,
                                 const HomologyBasis& target_basis, const SpatialAlignment& alignment);

// Per vertex of `vertices`, the handle (0-based) whose handle and tunnel loops are nearest along
// the mesh's edges, or -1 where another handle's loops are less than twice as far: a point of the
// body between two handles lies on neither.
std::vector<int> nearest_handles(const Mesh& surface, const Connectivity& connectivity, const HomologyBasis& basis,
                                 const std::vector<int>& vertices);
// Landmarks and a class (dissertation 5.6.3: a landmark pair must not contradict the pairing):
// SMAP_ERROR_INVALID_ARGUMENT naming the first pair whose source vertex lies on a handle that
// `pairing` (named by `origin`: "caller", "positional", ...) sends to another target handle than
// the one its target vertex lies on. Handles per landmark as nearest_handles gives them.
void check_landmark_handles(const std::vector<Landmark>& landmarks, const std::vector<int>& source_handles,
                            const std::vector<int>& target_handles, const HandlePairing& pairing,
                            const std::string& origin);

// w -> w + power (w . v) v with the standard form of the basis above.
struct Transvection {
    topology::IntegerVector v;
    int power = 1;
};
topology::IntegerMatrix transvection_matrix(const Transvection& t);
// A = T_1 T_2 ... T_m for a symplectic A (SMAP_ERROR_INVALID_ARGUMENT if it is not). The pairs are
// reduced in the order first_pair, first_pair + 1, ... (cyclically): each order gives another
// product, and so another path of intermediate classes for twist_into_class.
std::vector<Transvection> transvection_factors(const topology::IntegerMatrix& a, int first_pair = 0);

// Composes the lift's map with `power` Dehn twists of the source along the simple closed vertex
// path `cycle` (front() == back()); the lift stays continuous. The action changes by
// transvection_matrix({class of cycle, power}) on the right.
void twist_lift(const Connectivity& source, const std::vector<int>& cycle, int power, HyperbolicLift& lift);

// Twists `lift` from its class (action `current`) into the class of action `wanted`, one
// transvection at a time, calling `settle` after each twist; returns the number of twists. A
// twisted lift's images lie a loop apart in the cover, and compositions of several such deck
// elements exceed double precision in the disk (entries grow as e^(length / 2)); `settle` relaxes
// the lift until images are near again and re-reads short deck elements from the tiling
// (map_hyperbolic's), so that every twist starts from a precise lift. SMAP_ERROR_INTERNAL if a
// class has no simple loop within the search budget.
int twist_into_class(const Mesh& source, const Connectivity& source_connectivity, const HomologyBasis& source_basis,
                     const topology::IntegerMatrix& current, const topology::IntegerMatrix& wanted,
                     HyperbolicLift& lift, const std::function<void(HyperbolicLift&)>& settle, int first_pair = 0);

}  // namespace smap::surfacemap
