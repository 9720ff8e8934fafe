// smap topology: handle and tunnel loops of a closed surface in R^3 (dissertation 4.2.2, 4.4.7).
//
// A handle loop bounds inside the solid I the surface encloses (it is trivial in H1(I)), a
// tunnel loop outside, in O (trivial in H1(O)). For a torus of revolution the handle is a
// meridian and the tunnel the inner equator; for a knotted tube the tunnel is the Seifert
// longitude, which links the core zero times.
//
// Route (Alexander duality), all of it exact over the integers:
//  1. A reference basis gamma_1..gamma_2g of H1 (the greedy loops at one vertex, made simple)
//     and its linking matrix L_ij = lk(gamma_i^-, gamma_j^+), gamma^- and gamma^+ being copies
//     pushed inward and outward along the vertex normals by a fraction of each vertex's shortest
//     edge; each Gauss integral is evaluated exactly for polygons (signed solid angles) and must
//     round to an integer within 0.1.
//  2. z = sum c_i gamma_i is a handle iff it links nothing outside, c^T L = 0, and a tunnel iff
//     L c = 0. Mayer-Vietoris (H1(S) = H1(I) + H1(O)) makes both kernels rank-g direct
//     summands that pair unimodularly; integer bases of them come from a Hermite echelon form
//     (integer_lattice.h), never from a rational rank test.
//  3. Which basis: classes of short loops first. Greedy loops from spread base points give
//     candidate classes; the shortest ones are taken while they stay primitive in their
//     kernel (part of a Z-basis), and a kernel that the candidates do not fill is completed
//     algebraically (a knotted tube's Seifert longitude is never a short sampled loop). Then
//     the partner basis is the dual one: the tunnels t_i with lk(t_i^-, h_j^+) = delta_ij for the
//     chosen handles, or the handles dual to the chosen tunnels, whichever pair of bases is
//     shorter in total; so the loops always form dual bases.
//  4. Each class is realised by a short simple loop, shortened within its integer homology
//     class (homologous_cycles.h, a Dijkstra on the homology cover): a class that a sampled
//     loop has starts from the shortest such loop and is replaced by the shortest closed walk
//     of the class within `band_hops` edges of it, repeatedly around each improvement, and
//     then (on meshes up to global_search_max_vertices) by the shortest one over the whole mesh,
//     a search pruned at the band's length; a class built algebraically (no sampled loop has it)
//     gets the shortest closed walk of the class over the whole mesh at once. What is
//     guaranteed: the loop is in its class exactly and no shorter simple closed edge walk of that
//     class exists in the searched region (the whole mesh, or the band on larger meshes),
//     Euclidean edge lengths; walks that touch themselves at a vertex are passed over, so loops
//     are simple. This is "shortest homologous", not "shortest homotopic": on genus 1 the
//     two agree; on higher genus a loop homologous to another can be shorter than any loop
//     homotopic to it. `shortest` reports whether every search ran to the end within its state
//     budget (otherwise that loop is only the best found).
//  5. Tunnels are oriented so h_i . t_i = +1, the linking matrix lk(t_i^-, h_j^+) of the output
//     loops is measured again from their own push-offs, and the pairs ordered as in 4.4.7: project
//     onto the xy-plane and sort by the angle of each pair's centre about the centroid of the
//     centres. Callers may reorder.
//
// Needs a closed, connected, embedded surface of genus >= 1 (a sphere gives no loops, not an
// error); the sign of the enclosed volume decides which side is inside. Boundaries give
// SMAP_ERROR_WRONG_TOPOLOGY; linking numbers that are not near integers or contradict
// Alexander duality (a self-intersecting or far too coarse surface) SMAP_ERROR_BAD_GEOMETRY.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"

#include <vector>

namespace smap::topology {

struct HandleTunnelOptions {
    int seed_count = 12;       // base points spread by farthest-point sampling
    int refine_seeds = 6;      // base points taken along each best loop in the second round
    double push_fraction = 0.1;  // push-off distance as a fraction of each vertex's shortest edge
    int band_hops = 4;         // step 4: sampled loops are tightened within this many edges of themselves
    long state_budget_per_vertex = 400;  // step 4: homology-cover states per mesh vertex, per class
    // Step 4's search over the whole mesh after the band, on meshes up to this many vertices: its
    // cost grows about as n^1.5 (a start per vertex of a meeting loop, each exploring the cover
    // within half the loop's length), 0.3 to 2 s on the corpus's genus >= 1 meshes but 8 s more
    // on a 50k-vertex genus-4 surface. Above it, each loop is the shortest within its band.
    int global_search_max_vertices = 20000;
};

struct HandleTunnelLoops {
    int genus = 0;
    std::vector<std::vector<int>> handles;  // g closed vertex paths (front() == back()) on the input mesh
    std::vector<std::vector<int>> tunnels;  // g, tunnels[i] paired with handles[i]
    std::vector<double> handle_lengths, tunnel_lengths;
    bool paired = false;   // handles[i] . tunnels[j] = delta_ij (intersection numbers of the output loops)
    bool simple = false;   // every loop visits each vertex once
    bool shortest = false;  // every loop's search (step 4) finished within its state budget
    std::vector<std::vector<int>> linking_matrix;  // L of the reference basis (2g x 2g)
    // lk(tunnels[i]^-, handles[j]^+) of the output loops (g x g) and its determinant (+-1).
    std::vector<std::vector<int>> tunnel_handle_linking;
    long long linking_determinant = 0;
    int completed_classes = 0;  // output classes that no sampled loop had (built algebraically, step 3)
};

HandleTunnelLoops handle_tunnel_loops(const Mesh& surface, const HandleTunnelOptions& options = {},
                                      const Progress& progress = {});

// Linking number of two disjoint closed polygons (vertex positions, front() == back() not
// required: the last point joins the first). Returned as a double; integral up to rounding.
double linking_number(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

// Reorders the pairs of `loops` by `order` (a permutation of 0..g-1): the way a caller
// overrides the default sequence of 4.4.7.
void reorder_pairs(HandleTunnelLoops& loops, const std::vector<int>& order);

}  // namespace smap::topology
