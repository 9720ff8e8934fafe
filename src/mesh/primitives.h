// smap mesh: generated test and demo surfaces.
//
// Every primitive is manifold and consistently oriented with outward normals; closed ones are
// watertight. Triangles are close to equilateral where the shape allows, since conformal maps
// and Ricci flow are sensitive to slivers. `resolution` (>= 3) is the number of edges around
// the main circle, as stated per function; vertex counts grow with its square. Output is
// deterministic. Invalid parameters (non-positive or non-finite sizes, resolution below 3,
// r >= R, r1 >= r2, genus outside [1, 64], or a mesh above 2^25 vertices) throw
// Error(SMAP_ERROR_INVALID_ARGUMENT) naming the parameter.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"

#include <vector>

namespace smap {

// Latitude-longitude sphere about the origin: `resolution` vertices on each of
// round(resolution / 2) - 1 parallels, alternate parallels staggered by half a step, and one
// vertex at each pole joined to the nearest parallel by a fan (no degenerate faces). The
// triangles near the poles are thin by the nature of the grid; prefer the icosphere for
// conformal work.
Mesh make_uv_sphere(double radius, int resolution);
// Icosahedron whose faces are split into four, `subdivisions` times (in [0, 8]), each new
// vertex an edge midpoint pushed onto the sphere: 10 * 4^s + 2 vertices.
Mesh make_icosphere(double radius, int subdivisions);
// Ellipsoid with semi-axes a, b, c along x, y, z: the level set contoured and relaxed (see
// mesh/implicit_surface.h) to near-uniform edges of length P / resolution, P the perimeter of
// the principal ellipse through the two largest semi-axes. Edges are also kept below about a
// quarter of the smallest semi-axis so the thinnest part is resolved.
Mesh make_ellipsoid(double a, double b, double c, int resolution, const Progress& progress = {});
// Planar, z = 0, normal +z, boundary counter-clockwise seen from +z.
// Disk about the origin: `resolution` boundary edges, a boundary vertex at (radius, 0, 0);
// concentric rings one equilateral height apart, ring i of m with about resolution * i / m
// vertices, around a centre vertex at the origin.
Mesh make_disk(double radius, int resolution);
// Annulus about the origin: `resolution` vertices on every ring, rings in geometric
// progression (about resolution * ln(r2 / r1) / (sqrt(3) pi) bands) so that every triangle
// is near equilateral; two boundary loops.
Mesh make_annulus(double inner_radius, double outer_radius, int resolution);
// [0, width] x [0, height] as a grid of near-square cells, `resolution` along the width, each
// cell split along alternating diagonals.
Mesh make_rectangle(double width, double height, int resolution);
// Open at both ends, axis z from 0 to height: `resolution` vertices per ring, rings one
// equilateral height apart and staggered by half a step.
Mesh make_cylinder(double radius, double height, int resolution);
// Torus of revolution around z: major radius R, minor radius r < R. `resolution` edges around
// the core circle (radius R); about 2 resolution r / (sqrt(3) R) minor rings (an even number),
// each with as many vertices as keeps its edges near 2 pi R / resolution.
Mesh make_torus(double major_radius, double minor_radius, int resolution);
// Closed smooth surface of genus g in [1, 64]: g tori of revolution (major radius 1, minor
// radius 0.5, axis z) with centres 2 apart along x, fused by a C2 smooth minimum of their
// distance functions, i.e. a rounded slab 1 thick with g round holes of radius 0.5 in a row,
// centred at the origin. `resolution` is the number of edges around each hole's core circle
// (radius 1); resolutions up to 30 all give the coarsest mesh that still resolves the handles.
// About 0.5 * g * resolution^2 vertices (g = 3, resolution 265: 102k). Minimum angles are
// typically 24-30 degrees, maximum angles 100-116. About 0.35 s of CPU per 100k vertices.
Mesh make_genus_surface(int genus, int resolution, const Progress& progress = {});

// One ring of make_ring_chain_surface: a torus of revolution about the vertical line through
// (x, y), its core circle of radius core_radius.
struct HandleRing {
    double x = 0.0, y = 0.0;
    double core_radius = 1.0;
};
// Closed smooth surface of genus rings.size() (in [1, 64]): the rings' tori, all of minor radius
// tube_radius (< every core radius), fused by the same smooth minimum as make_genus_surface. It
// generalizes that slab to holes of different sizes and placements, for pairs of different shapes
// of one genus. The rings must form a chain: each one's core circle meeting the next one's
// (centre distance at most the sum of the core radii), and rings that are not neighbours in the
// list kept apart (else they close extra holes; SMAP_ERROR_INTERNAL then says the topology was
// not reached). `resolution` is the number of edges around a circle of radius 1; as
// make_genus_surface, coarser than the tube is not resolved.
Mesh make_ring_chain_surface(const std::vector<HandleRing>& rings, double tube_radius, int resolution,
                             const Progress& progress = {});

}  // namespace smap

namespace smap {

// Tube of radius `tube_radius` (in (0, 0.5]) about the trefoil knot
// (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t): a knotted genus-1 surface, whose tunnel loop
// is the Seifert longitude (linking the core curve zero times). The strands of that core stay
// more than 1.2 apart and it bends no tighter than radius 1.28, so the tube is embedded.
// `resolution` (rounded up to even) rings along the knot, each with as many vertices as keeps
// the cells near square; rings follow a rotation-minimising frame, its holonomy spread evenly
// so the tube closes without a seam.
Mesh make_trefoil_tube(double tube_radius, int resolution);

// Point t in [0, 2 pi) of the trefoil core curve of make_trefoil_tube.
Vec3 trefoil_core_point(double t);

}  // namespace smap
