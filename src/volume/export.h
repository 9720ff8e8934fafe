// smap volume: per-point fields of a volumetric map in viewable files.
//
//  - Point clouds as binary little-endian PLY: x y z as float, then one float property per
//    named scalar field (MeshLab, CloudCompare and ParaView colour by any of them).
//  - Planar cross-sections as PNG: an axis-aligned plane through the solid, one pixel per grid
//    step, pixels outside the solid transparent, inside coloured by a scalar with the colour
//    map below (the dissertation's convention: blue for the minimum, red for the maximum).
//
// Colour map ("rainbow", piecewise linear in RGB through five stops):
//     t = 0     blue   (0, 0, 255)
//     t = 1/4   cyan   (0, 255, 255)
//     t = 1/2   green  (0, 255, 0)
//     t = 3/4   yellow (255, 255, 0)
//     t = 1     red    (255, 0, 0)
// with t = (value - min) / (max - min) clamped to [0, 1]; a constant field maps to t = 0, and a
// non-finite value to opaque black.
#pragma once

#include "volume/harmonic_field.h"
#include "volume/measures.h"
#include "volume/solid.h"

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace smap::volume {

std::array<uint8_t, 3> colour_map(double t);

struct ScalarProperty {
    std::string name;
    std::vector<double> values;  // one per point
};

// PLY file bytes for a point cloud with scalar properties (names: letters, digits, '_').
std::vector<uint8_t> point_cloud_ply(const PointMatrix& points, const std::vector<ScalarProperty>& properties);

// An axis-aligned cross-section of the solid's bounding box (slightly enlarged), sampled at
// pixel centres.
struct SlicePlane {
    int axis = 2;             // normal axis: 0 = x, 1 = y, 2 = z
    double coordinate = 0.0;  // position of the plane along that axis
    int width = 256;          // pixels along the longer in-plane side of the box
};

struct SliceSamples {
    int width = 0, height = 0;
    PointMatrix points;        // centres of the pixels inside the solid
    std::vector<int> pixels;   // their indices, row * width + column (row 0 at the top)
};

// Throws SMAP_ERROR_INVALID_ARGUMENT for a bad axis or width (1..8192).
SliceSamples slice_samples(const Solid& solid, const SlicePlane& plane, int threads = 0);
// The plane through the centre of the solid's box, normal to `axis`.
SlicePlane central_slice(const Solid& solid, int axis, int width = 256);

// Value range used for colouring; if min >= max on input it is taken from the values.
struct ColourRange {
    double min = 0.0;
    double max = 0.0;
};

// RGBA pixels: inside pixels coloured by values (one per sample), the rest transparent.
std::vector<uint8_t> colour_slice(const SliceSamples& samples, const std::vector<double>& values, ColourRange& range);

enum class SliceQuantity {
    HarmonicDensity = 0,      // |J|_F^2
    ElasticDensity = 1,       // eta
    JacobianDeterminant = 2,  // det J
    StrainNorm = 3,           // |J^T J - I|_F
    Displacement = 4          // |f(p) - p|
};
const char* quantity_name(SliceQuantity quantity);

// PNG of a quantity of a 3-component map over a cross-section; `range` in/out as above.
std::vector<uint8_t> map_slice_png(const Solid& solid, const HarmonicField& field, const SlicePlane& plane,
                                   SliceQuantity quantity, const ElasticMaterial& material, ColourRange& range,
                                   int threads = 0);

}  // namespace smap::volume
