// smap surfacemap: quality figures of a map f: S1 -> S2 (dissertation section 5.6.1).
//
// The map is measured on its piecewise-linear image: each source triangle against the triangle
// spanned by the images of its corners on S2.
//  - D' per face: the ratio of the larger to the smaller singular value of the triangle's
//    Jacobian (1 for a similarity, infinite for a collapse); mean (area-weighted) and max.
//  - area ratio: total image area / area of S2 (1 when the image covers S2 once), and per face
//    the normalized area distortion max(r, 1/r), r = (image area share) / (source area share).
//  - flipped image triangles: oriented against S2's surface normal there (the normal of the target
//    face that holds all three corner images, where there is one; else the target's vertex
//    normals interpolated at the corner images); degenerate: zero area.
//  - harmonic energy of the image (1/2 the integral of |df|^2 over S1, cotangent formula), and
//    its ratio to the image area, which is >= 1 with equality exactly for a conformal map
//    (|df|^2 / 2 = (s1^2 + s2^2) / 2 >= s1 s2, the area element).
//  - round trip: max over source vertices of |f^-1(f(v)) - v|, relative to S1's bounding-box
//    diagonal.
//  - bijectivity verdict: every link's domain embeddings free of flipped triangles and overlap,
//    every table entry located inside a triangle, no flipped or degenerate image triangle, and a
//    round trip within 1e-6.
#pragma once

#include "surfacemap/surface_map.h"

#include <string>
#include <vector>

namespace smap::surfacemap {

struct MapQuality {
    double mean_dilatation = 1.0;  // D', area-weighted over source faces
    double max_dilatation = 1.0;
    double area_ratio = 1.0;       // image area / target area
    double mean_area_distortion = 1.0;
    double max_area_distortion = 1.0;
    int flipped_triangles = 0;
    int degenerate_triangles = 0;
    double harmonic_energy = 0.0;
    double conformal_energy_ratio = 1.0;  // harmonic energy / image area
    double round_trip_error = 0.0;        // relative to the source's bounding-box diagonal
    int forward_misses = 0;               // table entries not located inside a triangle
    int inverse_misses = 0;
    int domain_flipped_triangles = 0;     // summed over the links' embeddings
    double domain_overlap = 0.0;          // largest over the links' embeddings
    bool bijective = true;
    std::string verdict;                  // one sentence saying why
};

// D' of each face of `mesh` mapped to `image` (one position per vertex, same faces).
std::vector<double> face_dilatations(const Mesh& mesh, const std::vector<Vec3>& image);

MapQuality map_quality(const SurfaceMap& map);

// Source faces whose image triangle is flipped or degenerate, as map_quality counts them.
std::vector<int> folded_image_faces(const SurfaceMap& map);

}  // namespace smap::surfacemap
