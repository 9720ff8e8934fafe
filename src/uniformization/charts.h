// smap uniformization: local charts of a uniformized surface (dissertation 5.5.1).
//
// A chart is a face set homeomorphic to a disk, embedded isometrically with the global
// uniformization metric (not re-parameterized: every chart is a piece of the same universal
// cover, so neighbouring charts agree up to a rigid motion) and moved by a rigid motion so that
// a chosen point sits at the origin. In the hyperbolic case that motion is the disk isometry
// z -> (z - z0) / (1 - conj(z0) z), after which the Poincare metric near the chart is the
// Euclidean one up to the factor 2 (5.2.4), which is what the relaxation of 5.5.2 relies on.
// Embedding each chart locally, rather than cutting it out of the global layout, keeps it
// accurate however far from the origin its copy of the domain would lie.
#pragma once

#include "mesh/mesh.h"
#include "uniformization/poincare_disk.h"
#include "uniformization/ricci_flow.h"

#include <array>
#include <vector>

namespace smap::uniformization {

struct Chart {
    Geometry geometry = Geometry::Euclidean;
    std::vector<int> faces;            // surface faces, as given
    std::vector<int> vertices;         // chart vertex -> surface vertex
    std::vector<Face> local_faces;     // per chart face: chart vertices
    std::vector<Complex> position;     // per chart vertex
    Moebius recentring;                // applied after the layout: centre point -> 0
    double edge_length_error = 0.0;    // max |chart length - metric length|
};

// Builds the chart of `faces` (surface face ids) of `surface` under `metric` (computed on
// `surface`), with the point at barycentric coordinates `centre` of face `centre_face` (one of
// `faces`) at the origin. Throws SMAP_ERROR_WRONG_TOPOLOGY if the face set is not a disk,
// SMAP_ERROR_INVALID_ARGUMENT for an unknown or repeated face.
Chart build_chart(const Mesh& surface, const UniformizationMetric& metric, const std::vector<int>& faces,
                  int centre_face, const std::array<double, 3>& centre = {1.0 / 3, 1.0 / 3, 1.0 / 3});

// A disk face set around `centre_face`: faces added breadth first by the Euclidean distance of
// their centroids to the centre face's (the dissertation's priority), each only if the set stays
// a topological disk, until `face_count` faces (or no face can be added).
std::vector<int> grow_disk_face_set(const Mesh& surface, int centre_face, int face_count);

}  // namespace smap::uniformization
