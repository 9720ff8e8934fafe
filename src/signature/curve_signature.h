// smap signature: the signature of a simple closed curve on a genus-0 surface (dissertation
// sections 3.2.1 and 3.2.5).
//
// Input: a mesh that is one genus-0 component, closed or with one boundary loop, and a curve
// given as a closed cycle of its vertices (consecutive vertices joined by an edge, the last one
// joined to the first, no vertex twice, none on the surface's boundary).
//
// The surface is split along the curve into its two sides (the faces on either side, extracted
// with mesh/editing.h; no cut is needed since each side is one patch bounded by the curve) and each side is
// mapped conformally (src/conformal):
//  - closed surface: both sides are disks (disk_map.h, the fast Riemann map). The + side is the
//    one holding the marker p; its map sends p to the origin and the direction vertex onto the
//    positive x axis (section 3.2.5), which fixes it. The - side is normalized the same way by
//    its own marker, but that choice does not matter: it is the Moebius freedom that equation (3)
//    divides out (signature_distance.h).
//  - one boundary: the side holding the boundary is an annulus (annulus_map.h) with the curve on
//    the inner circle |z| = 1 and a boundary marker on R (section 3.2.5: fixed by the surface);
//    that is the + side, the disk on the other side the - side.
// The curve's vertices land on the unit circle of both maps. Both sides' angles are taken along
// the curve and oriented so that they increase (the - side is conjugated: its boundary runs the
// curve the other way). The signature Psi is the map from the + circle to the - circle that
// takes a point of the curve, seen on the + side, to the same point seen on the - side: between
// two curve vertices both maps are linear along the edge (the image of an edge is a chord), so
// a point at fraction s of an edge is at fraction s of both chords ("arc-length consistent").
// Psi is sampled at N angles theta_k = 2 pi k / N of the + circle, lifted to a monotone real
// function with Psi(theta + 2 pi) = Psi(theta) + 2 pi, samples[0] in [0, 2 pi); its derivative
// (the fingerprint density, > 0) is the periodic central difference of the samples.
//
// The - side's normalization is what equation (3) divides out. Its disk map starts from the - side's
// deepest vertex; where the + side's measure carried over the curve is far from balanced there
// (conformal barycentre beyond 0.25), it is redone from the vertex nearest that barycentre, since
// from a marker far from the conformal centre a long side's far end is crowded onto arcs the map
// cannot resolve (a perturbation of 1% then moved the signature by 10%). The stored samples are
// the class's balanced representative: the values moved by the disk automorphism that puts the mean
// of the points e^{i Psi(theta_k)} at the origin (their conformal barycentre, Douady and Earle;
// unique up to a rotation). It does not depend on the - side's marker, spreads the values the
// marker could have crowded, and lets the distance's fit start next to its optimum.
//
// The dissertation's open-surface signature runs from the disk to the annulus; here both cases
// run from the normalized (+) side to the free (-) side, so the Moebius freedom always acts on
// the values: Psi ~ tau o Psi for every disk automorphism tau.
//
// Discretization: the conformal maps are piecewise linear, so Psi converges as the mesh is
// refined (tests/signature: a circle on a sphere, whose exact signature is a Moebius map, is
// matched to about 1e-3 rad at 2.5k vertices and the error falls under refinement).
//
// Errors (smap::Error): SMAP_ERROR_WRONG_TOPOLOGY for a surface that is not one genus-0
// component with at most one boundary loop (naming the genus, components and boundaries);
// SMAP_ERROR_INDEX_OUT_OF_RANGE for a curve vertex outside the mesh; SMAP_ERROR_INVALID_ARGUMENT
// for a curve of fewer than 3 vertices, a repeated vertex, consecutive vertices not joined by an
// edge, a vertex on the surface's boundary (each naming the position and vertex), a marker on
// the curve or on the wrong side, or fewer than 8 samples; SMAP_ERROR_BAD_GEOMETRY for a side
// without an interior vertex (refine the mesh); the conformal maps' own errors otherwise.
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/mesh.h"

#include <string>
#include <vector>

namespace smap::signature {

constexpr int kDefaultSamples = 512;

struct SignatureOptions {
    int samples = kDefaultSamples;  // N >= 8
    // Closed surfaces: the + side's marker (an input vertex not on the curve; -1: the interior
    // vertex of the curve's left side farthest from the curve, by edge-path length) and its
    // direction vertex (a vertex of the + side other than the marker; -1: the marker's first
    // neighbour). The side of the marker is the + side.
    int marker = -1;
    int direction_vertex = -1;
    // Surfaces with a boundary: the boundary vertex sent to R (-1: the lowest-numbered one).
    int boundary_marker = -1;
    // Store the balanced representative of the signature's Moebius class (below); false keeps
    // the values of the - side's own normalization (its deepest vertex to the origin).
    bool balance = true;
};

struct CurveSignature {
    std::vector<double> samples;  // Psi(theta_k), lifted, monotone increasing
    std::vector<double> density;  // Psi'(theta_k), the fingerprint density
    // Per curve vertex, in the curve's order: its angle on the + circle and on the - circle,
    // lifted and increasing (the + angles of the first vertex in [0, 2 pi)).
    std::vector<double> plus_angles, minus_angles;
    bool closed_surface = true;
    std::string plus_side;                      // "left" or "right" of the curve's direction
    int marker = -1;                            // closed: the + marker (input vertex); open: -1
    int direction_vertex = -1;                  // closed: the + direction vertex (input vertex, -1: the default)
    int minus_marker = -1;                      // closed: the - side's marker (input vertex)
    int boundary_marker = -1;                   // open: the boundary vertex on R (input vertex)
    double modulus = 0.0;                       // open: R, the annulus's outer radius; closed: 0
    int plus_vertices = 0, minus_vertices = 0;  // vertices of the two sides (curve included)
};

// The signature of a curve given as a closed polyline of surface points (mesh/editing.h's
// PathPoint: a vertex, or a point at parameter t of an edge, consecutive points in a common face,
// the first point not repeated). The mesh is split along the polyline (split_along_path: each
// point on an edge becomes a vertex, appended after the input's, and each face a segment crosses
// is re-triangulated so that the polyline is a vertex cycle), and the signature is that cycle's
// on the split mesh. Results are reported on the input: markers are input vertices (the split
// adds vertices on the curve only, which no marker rule picks; a vertex the open-surface chord
// splits add is reported as -1), and plus_angles / minus_angles hold one angle per polyline
// point, in its order. A polyline of vertices only leaves the mesh as it is (the split adds
// nothing), so its signature is the vertex cycle's bit for bit. The caller's mesh is not modified. Errors: those of curve_signature, the polyline's
// own (split_along_path: a vertex outside the mesh, a point on no edge, t outside (0, 1),
// consecutive points sharing no face, a polyline that repeats a point or crosses itself), and
// SMAP_ERROR_INVALID_ARGUMENT for a point on the surface's boundary; each names the point as
// "point i (vertex v)" or "point i (edge (a, b) at t = ...)".
CurveSignature polyline_signature(const Mesh& mesh, const std::vector<PathPoint>& curve,
                                  const SignatureOptions& options = {}, const Progress& progress = {});

// Checks that `curve` is a simple closed vertex cycle of `mesh` off its boundary (errors above).
void check_curve(const Mesh& mesh, const Connectivity& connectivity, const std::vector<int>& curve);

CurveSignature curve_signature(const Mesh& mesh, const std::vector<int>& curve, const SignatureOptions& options = {},
                               const Progress& progress = {});

// Psi at any angle (periodic linear interpolation of the samples), and its derivative.
double evaluate_signature(const std::vector<double>& samples, double theta);
double evaluate_density(const std::vector<double>& density, double theta);

// Finite-difference density of a sampled signature (what curve_signature stores).
std::vector<double> signature_density(const std::vector<double>& samples);

// Checks a sampled signature given by a caller (C ABI): at least 8 finite samples, strictly
// increasing, spanning less than 2 pi from the first to the last (SMAP_ERROR_INVALID_ARGUMENT
// naming the sample otherwise).
void check_signature_samples(const std::vector<double>& samples, const char* what);

}  // namespace smap::signature
