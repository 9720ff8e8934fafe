// smap mesh: generated test and demo surfaces.
//
// Every primitive is manifold and consistently oriented with outward normals; closed ones are
// watertight. `resolution` is the number of segments around the main circle (>= 3); larger is
// finer. Triangles are close to equilateral where the shape allows, since conformal maps and
// Ricci flow are sensitive to slivers. Invalid parameters throw SMAP_ERROR_INVALID_ARGUMENT.
#pragma once

#include "mesh/mesh.h"

namespace smap {

Mesh make_uv_sphere(double radius, int resolution);
Mesh make_icosphere(double radius, int subdivisions);
Mesh make_ellipsoid(double a, double b, double c, int resolution);
// Planar, z = 0, boundary counter-clockwise seen from +z.
Mesh make_disk(double radius, int resolution);
Mesh make_annulus(double inner_radius, double outer_radius, int resolution);
Mesh make_rectangle(double width, double height, int resolution);
// Open at both ends, axis z from 0 to height.
Mesh make_cylinder(double radius, double height, int resolution);
// Torus of revolution around z: major radius R, minor radius r < R.
Mesh make_torus(double major_radius, double minor_radius, int resolution);
// Closed smooth surface of genus g >= 1: g holes in a row through a rounded slab.
Mesh make_genus_surface(int genus, int resolution);

}  // namespace smap
