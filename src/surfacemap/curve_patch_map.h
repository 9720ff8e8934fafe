// smap surfacemap: the piecewise map between two genus-0 surfaces cut by corresponding feature
// curves (dissertation section 3.3, segmentation transfer, figure 9).
//
// Input: two closed genus-0 meshes and on each the same number of feature curves, each a simple
// closed vertex cycle (signature/curve_signature.h's rules), no two curves sharing a vertex. The
// curves cut each surface into patches; every patch must be a disk (one curve) or an annulus
// (two curves), which holds for curves that are nested or side by side but not for three curves
// around one patch (a pair of pants: the pants maps of chapter 4 cover those).
//
// Correspondence of the curves: the caller's pairing (per source curve its target curve), or by
// default the least-cost assignment of their signature distances (signature/curve_matching.h,
// each target curve taken in whichever direction is nearer). The patches then correspond through
// the curves: the patch on one side of a source curve goes onto the patch on the matching side of
// its target curve, the sides chosen so that every patch's curves go onto its partner's curves
// (a target curve is reversed where that needs it, which the result reports). With one curve
// pair both ways fit; the signatures' nearer direction is taken, or the curves' own (left onto
// left) for a caller's pairing.
//
// The map, patch by patch: each patch is laid out in its canonical domain with its boundary
// fixed by arc length along the curves, so that a point of a curve has the same position in the
// layouts of both patches it bounds, on both surfaces: the two sides agree and the map is
// continuous across every curve. Corresponding points of two curves are those at equal fractions
// of arc length from the curves' starts, in the directions fixed above. The first source curve's
// first vertex goes onto its partner's first vertex; the partners of the others are turned (by
// default) so that each annulus goes onto its partner without twist: the conformal angle
// (conformal/annulus_map.h) from the start of the annulus's first curve to the start of its
// second is the same on both surfaces, to the nearest vertex. A twist would shear the whole band,
// which, on curves whose first vertices are arbitrary (the boundary of a region, say), is the
// rule and folds thin triangles. With turn_target_curves false every curve's first vertices
// correspond instead.
//  - A disk patch goes onto the unit disk, the curve's first vertex at angle 0, by the harmonic
//    map with the boundary fixed (conformal/harmonic_map.h: cotangent weights, mean-value
//    weights where those fold, which are a bijection onto a convex domain by Floater's theorem).
//  - An annulus goes onto the flat cylinder (R / Z) x [0, 1], its lower-numbered curve at y = 0
//    and the other at y = 1, the position along each curve its arc-length fraction, by the
//    periodic harmonic map (conformal/harmonic_map.h): cut open along the shortest edge path
//    between its curves (a seam), the two curves fixed, the seam free and its two copies one
//    period apart, so the map is harmonic across it and does not depend on where the seam runs
//    but only on its class: the top curve's lift is chosen within half a period of the bottom
//    one's at the seam's ends, so that of the maps fixing the curves, the composite is the one of
//    least twist between the seams.
// On the cylinder a curve is a straight side, so an edge that joins two vertices of one curve off
// it would lay its triangle flat: such edges are split at their midpoints first, and the map is
// built between those refinements; the target's is composed back onto the target as given
// (refinement_link.h), while the source's stays the map's source, its first vertices the input's
// in order (as the genus-0 construction's overlay cells do), since a face of the input with all
// three corners on one curve would have a flat image.
// A point of a patch is carried across by its layout position, located among the partner
// layout's triangles (location/periodic_locator.h); a point on a curve by its arc-length
// fraction, exactly.
//
// Corresponding patches are compared on their common canonical domain (section 3.3.2), the unit
// disk or the cylinder of circumference and height 1: with both surfaces scaled to area 4 pi, the
// conformal factor lambda of a vertex is its one-ring area over the one-ring area of its layout,
// H its mean curvature (mesh/geometry.h), and the matching energy of a patch pair is
//     E = integral over the domain of |log lambda_s - log lambda_t|^2 + beta |H_s - H_t|^2,
// by quadrature at the source patch's vertices (their layout one-ring areas), the target's values
// interpolated where each lies in the target's layout. log lambda, as in the shape comparison
// (signature/conformal_representation.h): bounded where lambda is not. The harmonic layouts are
// conformal only where the patch is (a rotationally symmetric cap, say), so lambda is the layout's
// area density.
// Where straight image triangles still fold (beside curves drawn as jagged region boundaries,
// whose partners bend inside a source face's side along them), those faces are cut into their
// overlay cells with the partner layout (fold_refinement.h, as the genus-0 construction does on
// the sphere): each cell is one source layout triangle's part of one partner layout triangle,
// where the map is linear, and a source side along a curve is cut at the fractions of the
// partner curve's vertices, which go onto those vertices exactly. The cells spread to the
// neighbouring faces whose sides along a curve the partner curve bends; other neighbours are cut
// around the new vertices on their edges. The map's source is then that refinement, the input's
// vertices first (stats.fold_refinement; options.fold_refinement_rounds 0 keeps it as laid out).
//
// Errors (smap::Error): SMAP_ERROR_WRONG_TOPOLOGY for a surface that is not one closed genus-0
// component, or a patch that is neither a disk nor an annulus (naming the patch by its curves);
// SMAP_ERROR_INVALID_ARGUMENT for curves that are not simple vertex cycles (naming the curve and
// its vertex), curves sharing a vertex, different curve counts, a pairing that is not a
// permutation, and curves whose patches cannot correspond (naming the curve); SMAP_ERROR_BAD_GEOMETRY
// for an annulus whose curves no edge path joins.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/surface_map.h"

#include <memory>
#include <string>
#include <vector>

namespace smap::surfacemap {

struct CurvePatchMapOptions {
    std::vector<std::vector<int>> source_curves, target_curves;
    // Per source curve its target curve (0-based); empty: the signatures' assignment.
    std::vector<int> pairing;
    // Where the target's curves start (below): turned so that the annuli go onto their partners
    // without twist (true), or as given (false: every curve's first vertices correspond).
    bool turn_target_curves = true;
    // Rounds of refine_where_folded (fold_refinement.h) on the source, cut into its overlay cells
    // with the partner layouts where straight image triangles fold; 0 keeps the source as laid out.
    int fold_refinement_rounds = 6;
};

struct CurvePatch {
    std::string kind;                // "disk" or "annulus"
    std::vector<int> source_curves;  // bounding it (one or two, ascending)
    int source_faces = 0, target_faces = 0;
    std::string source_weights, target_weights;  // "cotangent" or "mean-value"
    int source_layout_flips = 0, target_layout_flips = 0;
    double twist = 0.0;  // annulus: b - a of the source layout, then of the target's (|.| <= 1/2)
    double target_twist = 0.0;
    // The patches compared on their common canonical domain (below): the two terms of the matching
    // energy, E = lambda_energy + beta curvature_energy.
    double lambda_energy = 0.0, curvature_energy = 0.0;
};

struct CurvePatchMapStats {
    std::vector<int> pairing;    // per source curve its target curve
    std::string pairing_origin;  // "caller" or "signatures"
    std::vector<double> cost;    // signatures only: the distance matrix, row-major, source rows
    std::vector<char> reversed;  // per source curve: its target curve runs the other way
    // The target's curves as the map uses them (in the target's order and direction, each started
    // at the vertex the source curve's first vertex goes onto).
    std::vector<std::vector<int>> target_curves;
    int unturned_curves = 0;  // target curves left as given because an annulus's conformal map failed
    std::vector<CurvePatch> patches;
    // Edges joining two vertices of one curve off it, split at their midpoints before the layouts
    // (the source's refinement is the map's source; the target's is composed back onto it).
    int source_split_edges = 0, target_split_edges = 0;
    // Per vertex of the laid-out source (the map's source before the fold refinement, whose
    // vertices come first in the map's source): the integrand of each term of the matching energy
    // at its domain point, the difference field of figure 10.
    std::vector<double> lambda_difference, curvature_difference;
    FoldRefinement fold_refinement;  // of the source, where its straight image triangles folded
    double signature_seconds = 0.0, layout_seconds = 0.0, table_seconds = 0.0, fold_refinement_seconds = 0.0;
};

struct CurvePatchMap {
    SurfaceMap map;
    CurvePatchMapStats stats;
};

CurvePatchMap map_by_curves(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                            const CurvePatchMapOptions& options, const Progress& progress = {});

}  // namespace smap::surfacemap
