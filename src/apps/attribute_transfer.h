// smap apps: carrying per-vertex and per-corner data, and labels, from S1 to S2 through a map.
//
// Everything is pulled back: each target element looks up its preimage on the source (the
// map's inverse table, or the inverse map evaluated at a face centre) and interpolates there.
//
// Corner channels may be discontinuous (texture coordinates at seams, hard normals). The source
// faces are grouped into charts, maximal face sets across whose shared edges the channel is
// continuous. Each target face takes all three of its corner values from one chart: the chart in
// which most of its corners' preimages can be expressed (inside it or on its seams), the chart
// of the preimage of the face's centre on a tie. So a target triangle never interpolates across
// a seam:
//  - a corner whose preimage lies on the closure of the reference face (the face of the centre's
//    preimage when it is in that chart) takes that face's value: a target face inside one source
//    face, as the cells of the overlay are, gets exactly that face's values;
//  - a corner whose preimage lies in that chart interpolates it directly, unless its value is
//    further from the reference face's affine continuation than twice the size of the triangle
//    that continuation spans (a chart meeting itself across a seam, as the periodic coordinates
//    of a torus or a hyperbolic fundamental polygon do): it then takes the continuation;
//  - a corner whose preimage lies on a seam edge or vertex of that chart takes the value of the
//    chart's own face corner there (the "right face corner");
//  - a corner whose preimage lies beyond the chart (the target triangle straddles the seam) takes
//    the continuation of the chart's affine function from a reference face of the chart (the
//    centre's face, or a corner's).
// The target's vertices are thereby split along the transferred seams: corners of one vertex in
// faces of different charts carry different values, and writers duplicate such vertices.
#pragma once

#include "mesh/connectivity.h"
#include "surfacemap/surface_map.h"

#include <vector>

namespace smap::apps {

struct CornerTransferStats {
    int charts = 0;                // of the source channel
    int direct_corners = 0;        // target corners interpolated inside the reference chart
    int seam_corners = 0;          // taken from the chart's face corner on a seam
    int extrapolated_corners = 0;  // continued beyond the chart's seam
    int split_vertices = 0;        // target vertices whose corners got different values
};

// Chart id per face of `mesh` for the corner channel (see above); returns the chart count.
int corner_channel_charts(const Mesh& mesh, const Connectivity& connectivity, const Channel& channel,
                          std::vector<int>& chart_of_face);

// A channel over the target's corners from one over the source's corners.
Channel transfer_corner_channel(const surfacemap::SurfaceMap& map, const Channel& source_channel,
                                CornerTransferStats* stats = nullptr);
// A channel over the target's vertices from one over the source's vertices.
Channel transfer_vertex_channel(const surfacemap::SurfaceMap& map, const Channel& source_channel);
// The same for plain values: `dimension` numbers per source vertex in, per target vertex out.
std::vector<double> transfer_vertex_values(const surfacemap::SurfaceMap& map, const std::vector<double>& values,
                                           int dimension);

// Per target vertex: the label of the source vertex nearest its preimage (largest barycentric
// weight). Per target face: the label of the source face holding the preimage of its centre.
std::vector<int> transfer_vertex_labels(const surfacemap::SurfaceMap& map, const std::vector<int>& source_labels);
std::vector<int> transfer_face_labels(const surfacemap::SurfaceMap& map, const std::vector<int>& source_labels);

// A copy of the target with every vertex and corner channel of the source transferred (a
// target channel of the same name is replaced). The texture image is not touched. `stats` adds up
// the figures of all corner channels.
Mesh transfer_attributes(const surfacemap::SurfaceMap& map, CornerTransferStats* stats = nullptr);

}  // namespace smap::apps
