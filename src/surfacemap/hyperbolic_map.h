// smap surfacemap: the globally optimal map between two closed surfaces of genus g >= 2
// (dissertation chapter 5): the harmonic map from the source onto the target under the target's
// hyperbolic uniformization metric, in a given homotopy class.
//
// The target is uniformized (uniformization/uniformize.h): its fundamental domain P in the
// Poincare disk with the deck group that tiles the disk by copies of P. A map is held as its
// lift to the universal cover, equivariantly: per source vertex i a point z_i of P (a target
// face and barycentric coordinates), and per source half-edge i -> j a deck element g_ij, so that
// the image of j next to the image of i is g_ij(z_j). Around every source face the g's compose
// to the identity; around a loop of the source they compose to the image of that loop in the
// target's fundamental group, which is the homotopy class and does not change while the map is
// relaxed.
//
// Energy: E = sum over source edges of w_ij d(z_i, g_ij z_j)^2, d the hyperbolic distance and
// w_ij the source's cotangent weights (negative ones, across edges whose opposite angles sum past
// pi, are clamped to zero so that E stays convex along geodesics; their count is reported). In
// a negatively curved target E has one minimum in each homotopy class (5.2.3, appendix), so
// the result depends on neither the initial map nor the cut. The dissertation's relaxation (each
// vertex moved half its Laplacian in a chart recentred at it, 5.5.2) needs thousands of sweeps;
// here every iteration takes the Riemannian gradient in the tangent plane of each vertex (a
// chart recentred at the vertex, 5.5.1) and solves the source's connection Laplacian (the
// cotangent Laplacian with each edge's turn between the two vertices' frames, plus the curvature
// term of the hyperbolic distance's Hessian) for a Newton-like step, shortened by backtracking
// until E decreases (Armijo), so E never increases. Convergence: the largest step is below
// `tolerance` times the mean image edge length.
//
// Initial maps (InitialMap below): by proximity, the source laid over the target in space
// (spatial_alignment.h), each source vertex sent to its closest target point and each edge's deck
// element read from a shortest face path between its ends' images in the cover, which fixes the
// homotopy class of a deformed, remeshed or moved copy of the target; or the canonical 4g-gon of
// 5.3.2 (polygon_initial_map.h), which needs only the topology and offers the g cyclic shifts of
// the handles as classes; every map is relaxed in the domain of the target's greedy loops, the
// polygon's lift carried there by CoverTransfer (below). A lift whose deck elements do not compose
// to the identity around some face is refused with SMAP_ERROR_NOT_CONVERGED naming how many faces.
//
// Certification: no image triangle flipped or degenerate, the image triangles' hyperbolic areas
// adding up to the target's area 4 pi (g - 1) (degree one), and the image angles around every
// source vertex adding up to 2 pi; only then is the map reported bijective.
#pragma once

#include "core/progress.h"
#include "location/cover_location.h"
#include "mesh/connectivity.h"
#include "mesh/intrinsic_triangulation.h"
#include "mesh/mesh.h"
#include "surfacemap/alignment.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/spatial_alignment.h"
#include "surfacemap/surface_map.h"
#include "uniformization/uniformize.h"

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace smap::surfacemap {

// A closed surface of genus >= 2 uniformized in the Poincare disk: the mesh the domain is laid
// out on (the input's vertices first; the system of loops splits edges, and the metric may need
// a common subdivision, both recorded in refinement()), the fundamental domain and its tiling.
class HyperbolicSurface {
public:
    HyperbolicSurface(std::shared_ptr<const Mesh> input, const uniformization::UniformizeOptions& options,
                      const Progress& progress = {});
    // The tiling points into the domain it holds: shared, never copied.
    HyperbolicSurface(const HyperbolicSurface&) = delete;
    HyperbolicSurface& operator=(const HyperbolicSurface&) = delete;
    const std::shared_ptr<const Mesh>& input() const { return input_; }
    const std::shared_ptr<const Mesh>& mesh() const { return mesh_; }
    // How mesh() lies in the input's faces; null when mesh() is the input.
    const std::shared_ptr<const CommonSubdivision>& refinement() const { return refinement_; }
    const uniformization::FundamentalDomain& domain() const { return uniformization_.domain; }
    const uniformization::Uniformization& uniformization() const { return uniformization_; }
    const location::DomainTiling& tiling() const { return tiling_; }
    int genus() const { return genus_; }
    // Hyperbolic area of the laid-out triangles (Gauss-Bonnet: 4 pi (g - 1)).
    double area() const { return area_; }
    // Where a point of the disk lies: walking from `face` in copy `copy`.
    location::WalkResult locate(Complex z, int face, const Moebius& copy) const;
    // Position in P of a point of mesh().
    Complex position(const SurfacePoint& p) const;

private:
    std::shared_ptr<const Mesh> input_, mesh_;
    std::shared_ptr<const CommonSubdivision> refinement_;
    uniformization::Uniformization uniformization_;
    location::DomainTiling tiling_;
    int genus_ = 0;
    double area_ = 0.0;
};

// Where the relaxation starts (see the top of this header and polygon_initial_map.h).
//  - ClosestPoint: the source laid over the target in space, each vertex at its closest point.
//  - Polygon: the source's canonical 4g-gon onto the target's canonical fundamental polygon
//    (dissertation 5.3.2), the two systems of loops grown from corresponding base points (the
//    source's default base vertex and the target vertex nearest to it after the spatial
//    alignment); the homotopy class is one of the g cyclic shifts of the handles.
//  - Auto: the closest points where they are continuous (they then fix the class of a moved,
//    deformed or remeshed copy), else the polygon.
enum class InitialMap { Auto = 0, ClosestPoint = 1, Polygon = 2 };
const char* initial_map_name(InitialMap initial);  // "auto", "closest-point", "polygon"
// The initial map of a name; SMAP_ERROR_INVALID_ARGUMENT naming `what` and the known names.
InitialMap initial_map_named(const std::string& name, const std::string& what = "initial map");

struct HyperbolicMapOptions {
    uniformization::UniformizeOptions uniformize;
    // Source vertices whose images are held at target vertices through the relaxation.
    std::vector<Landmark> landmarks;
    double tolerance = 1e-6;  // largest step / mean image edge length
    int max_iterations = 200;
    InitialMap initial_map = InitialMap::Auto;
    // Polygon: the handle shift r (source handle i onto target handle (i + r) mod g), or -1 to
    // relax every shift and keep the one of least harmonic energy (the homotopy class whose
    // optimal map stretches least, as the flat tori choose theirs).
    int handle_shift = -1;
    // The homotopy class by a pairing of handles (homotopy_class.h): per source handle its signed,
    // 1-based target handle ("2,-1" is {2, -1}). Empty: the closest points' class where they are
    // continuous, else the positional pairing. A pairing the initial map does not have is reached
    // by Dehn twists of the initial lift before relaxation.
    std::vector<int> pairing;
    // Measure the class in the handle and tunnel bases and report it (costs the two surfaces'
    // handle and tunnel loops); needed, and forced, when a pairing is given or chosen by position.
    bool report_class = true;
    // Rounds of refine_where_folded (fold_refinement.h) on the source where straight 3D image
    // triangles fold although the map is certified in the disk; 0 keeps the source as given.
    int fold_refinement_rounds = 6;
};

struct HyperbolicIteration {
    double energy = 0.0;
    double mean_dilatation = 0.0;  // D' = larger / smaller singular value, area-weighted mean
    double max_dilatation = 0.0;
    double step = 0.0;          // the step length accepted by the line search (1: full step)
    double largest_move = 0.0;  // largest vertex move / mean image edge length
};

struct HyperbolicMapStats {
    int genus = 0;
    std::string initial_map;  // "closest point" or "4g-gon"
    // Auto: source faces where the closest points were not continuous (why the polygon was used).
    int closest_point_discontinuous_faces = 0;
    int handle_shift = -1;               // the polygon's shift (-1: closest points)
    std::vector<double> shift_energies;  // polygon, shift chosen by energy: each shift's
                                         // relaxed energy (NaN where it failed its certificate)
    SpatialAlignment alignment;
    // The class (when measured): the action on H1 in the handle and tunnel bases (2g x 2g, column j
    // the target coordinates of the image of source basis loop j: handles, then tunnels), the
    // pairing it is ("" if the action is not a signed permutation of handles, with twists), where
    // the class came from ("closest point", "caller", "positional", "least energy") and the Dehn
    // twists applied to reach it. The loops are the two surfaces' basis loops (closed vertex paths
    // on the input meshes, handles then tunnels).
    std::vector<std::vector<long long>> homology_action;
    std::string pairing, pairing_origin;
    std::string positional_pairing;  // the handles paired by position after the alignment, for comparison
    int twists = 0;
    std::string class_failure;               // why the class was not measured (only reported, so the map stands)
    std::string positional_pairing_failure;  // why the positional pairing was not used (then least energy)
    std::vector<std::vector<int>> source_loops, target_loops;
    int clamped_weights = 0;                   // source edges whose cotangent weight was negative
    std::vector<HyperbolicIteration> history;  // [0]: the initial map, then one per iteration
    int iterations = 0;
    bool converged = false;
    double tolerance = 0.0;
    // Certificate of the final map.
    int flipped_triangles = 0;
    int degenerate_triangles = 0;
    double image_area = 0.0;          // signed hyperbolic area of the image triangles
    double target_area = 0.0;         // 4 pi (g - 1) from the target's metric
    int vertices_not_wound_once = 0;  // source vertices whose image angles do not sum to 2 pi
    bool bijective = false;
    int target_refined_vertices = 0;  // vertices the target's uniformization added
    // The source cut into its overlay cells with the target where straight image triangles folded
    // (the map's source() is then that refinement, the input's vertices first).
    FoldRefinement fold_refinement;
    double fold_refinement_seconds = 0.0;
    double uniformization_seconds = 0.0, initial_map_seconds = 0.0, relaxation_seconds = 0.0;
    double class_seconds = 0.0;  // the two homology bases and the class measurements
    double seconds = 0.0;
};

struct HyperbolicLift;
struct HyperbolicMap {
    SurfaceMap map;
    HyperbolicMapStats stats;
    // The relaxed lift into the target's cover, and the target it is in.
    std::shared_ptr<const HyperbolicLift> lift;
    std::shared_ptr<const HyperbolicSurface> surface;
};

// A map's lift into the target's cover (see the top of this header).
struct HyperbolicLift {
    std::vector<Complex> z;  // per source vertex: its image in P (the copy of the identity)
    std::vector<int> face;   // the face of target.mesh() holding it
    std::vector<Vec3> bary;  // and its barycentric coordinates there
    std::vector<Moebius> g;  // per source half-edge tail -> head: head's image next to tail's is g(z_head)
};

// Deck elements of every source edge from the images of its ends: the nearest copies, found
// across the cover breadth first (right where the images of neighbours are much closer than
// the target's shortest loop). SMAP_ERROR_NOT_CONVERGED if two images are not within reach.
void assign_nearest_transitions(const Connectivity& source, const HyperbolicSurface& target, HyperbolicLift& lift);
// Every edge's deck element re-read as the copy of the tiling in which it puts the head's image:
// a walk from the tail's face to g(z_head) ends in the head's face, in the frame of the exact
// product of side transformations along the way. Long products of deck elements (a Dehn twist's,
// a long path's) drift from the group by rounding; this brings them back, the class unchanged, as
// long as the drift is far below the distance between copies. A walk that ends next to the
// head's face (the head on an edge or corner) goes on to it; one that fails keeps the edge's.
void snap_transitions(const Connectivity& source, const HyperbolicSurface& target, HyperbolicLift& lift);
// Whether the deck elements around source face f compose to the identity (their composition
// moves the image of f's corner 0 by less than 1e-5 hyperbolic units).
bool face_closes(const Connectivity& source, const HyperbolicLift& lift, int f);
// Source faces around which the deck elements do not compose to the identity (0 for a
// continuous lift).
int discontinuous_faces(const Connectivity& source, const HyperbolicLift& lift);

// Paths of one uniformization `from` followed through the cover of another, `to`, of the same
// input mesh (another cut and layout). The canonical 4g-gon's domain of genus >= 3 has its
// corners within 1e-4 of the disk's rim, where products of its deck elements lose 1e-5 to
// rounding; the greedy loops' domain is far better conditioned. A face path walked in `from`'s
// cover is a sequence of faces, each sharing an edge with the next, and is carried face by face
// (at their centroids, far closer than any loop of the target) as nearest copies in `to`: the
// homotopy class of the path is kept exactly, whatever the rounding of `from`'s matrices.
class RefinementLink;
class CoverTransfer {
public:
    // SMAP_ERROR_INVALID_ARGUMENT if the two surfaces are not uniformizations of one mesh.
    CoverTransfer(const HyperbolicSurface& from, const HyperbolicSurface& to);
    ~CoverTransfer();
    // A point of from.mesh() on to.mesh().
    SurfacePoint point(const SurfacePoint& on_from) const;
    // The copy of `to`'s face `end` (relative to the copy of face `start`) reached along the
    // faces of `from` in `path`; nullopt if two consecutive faces are not within reach.
    std::optional<Moebius> follow(int start, const std::vector<int>& path, int end);

private:
    const HyperbolicSurface& to_;
    std::unique_ptr<RefinementLink> from_link_, to_link_;
    std::vector<int> to_face_;  // per face of from.mesh(): the face of to.mesh() under its centroid
    std::vector<int> stamp_;
    int stamp_value_ = 0;
    std::deque<std::pair<int, Moebius>> queue_;
};

// The relaxation and certificate above, from a given continuous lift, whose homotopy class the
// map keeps; `initial_map` names it in the report. Errors as map_hyperbolic.
HyperbolicMap relax_hyperbolic(std::shared_ptr<const Mesh> source, std::shared_ptr<const HyperbolicSurface> target,
                               HyperbolicLift initial, std::string initial_map,
                               const HyperbolicMapOptions& options = {}, const Progress& progress = {});

// Closed surfaces of the same genus >= 2; errors name the surface ("source: ..." / "target:
// ..."). A map that fails its certificate is refused with SMAP_ERROR_NOT_BIJECTIVE and the
// figures in the message.
HyperbolicMap map_hyperbolic(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                             const HyperbolicMapOptions& options = {}, const Progress& progress = {});

}  // namespace smap::surfacemap
