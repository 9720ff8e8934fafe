// smap apps: the bundled demo and test models (data/, `smap make-samples`).
//
// All are closed genus-0 "cube spheres": a cube whose faces carry n x n grids, pushed onto a
// surface (equal-angle projection onto the sphere, so cells are nearly square, then optionally
// displaced along the radius). Each cube face is one texture chart, laid out in a 3 x 2 atlas,
// so every model has 12 UV seams along the cube edges: a real test of seam handling.
//  - checker source: the unit sphere with a labelled checkerboard texture (each chart its own
//    colour pair, a digit 1-6 naming the chart, and grid lines), the texture that shows a map;
//  - targets: an ellipsoid, a bumpy sphere and a two-lobed blob, each with its own UV atlas
//    (for --bake) and a different resolution from the source.
#pragma once

#include "mesh/mesh.h"

#include <functional>

namespace smap::apps {

// Radius as a function of the unit direction; 1 everywhere gives the sphere.
using RadialShape = std::function<double(const Vec3& direction)>;

// Cube sphere with `cells` grid cells along each cube edge (>= 1), vertices at
// radius(direction) * direction, corner UVs of the 3 x 2 atlas (each chart inset by a margin).
// Throws SMAP_ERROR_INVALID_ARGUMENT.
Mesh make_cube_sphere(int cells, const RadialShape& radius = {});

// The 3 x 2 atlas texture: per chart a checkerboard of `squares` x `squares`, grid lines and
// the chart's digit; the margins around each chart carry the neighbouring charts' pattern as it
// continues across the chart's edges on the surface (the bleed of a texture atlas). RGBA,
// size x size pixels, PNG-encoded.
Image make_checker_atlas(int size, int squares = 8);

Mesh make_checker_sphere(int cells, int texture_size);

// A torus of revolution (radii R > r, `resolution` as make_torus) with the periodic texture
// coordinates (u / 2 pi, v / 2 pi) of its two angles, unwrapped per face across the seams (so
// they run past 1 there; the texture repeats), and a tileable checkerboard of 12 x 4 squares
// whose hue turns once around the core circle: the source of the genus-1 demo.
Mesh make_checker_torus(double major_radius, double minor_radius, int resolution, int texture_size);

// `mesh` (any closed surface) with the checker atlas of make_checker_atlas projected onto it
// like a box: each triangle to the chart of its normal's largest axis (so no triangle spans two
// charts; seams run where that axis changes), scaled to the mesh's bounding box. The source of
// the genus >= 2 demos, whose charts are too irregular for the cube sphere's layout.
Mesh make_box_checker(Mesh mesh, int texture_size);

// A scene as modelling tools write one, for the loaders and the demo: a standing figure (a cube
// sphere of `cells`, stretched along y, a neck and a head) with the checker atlas as a JPEG, cut
// into a body and a head. The head's positions are in the frame of its node, whose matrix turns
// them a quarter turn about y and scales by 2, exactly in floating point, so the file's two
// meshes weld back along the neck into one closed surface.
struct FigureScene {
    Mesh body;
    Mesh head;                    // in its node's frame
    Eigen::Matrix4d head_matrix;  // the node's transform
};
FigureScene make_figure_scene(int cells, int texture_size);

// Shapes for the targets (all star-shaped around the origin, so valid genus-0 surfaces).
double ellipsoid_radius(const Vec3& d, double a, double b, double c);
double bumpy_radius(const Vec3& d);  // 1 + bumps of amplitude 0.12
double blob_radius(const Vec3& d);   // two lobes along x, a dent along z

}  // namespace smap::apps
