// smap volume: the volumetric-map applications of chapter 8 that build on a solved map.
//
//  - Solid texture synthesis (8.4): the boundary condition is the surface's texture
//    coordinates instead of target positions; the harmonic field carries (u, v) into the solid
//    and a cross-section is coloured by sampling the surface texture there. Texture coordinates
//    are per corner in smap (seams); a harmonic field is continuous, so a vertex takes the mean
//    of its corners' coordinates, and the texture is blurred across seams rather than torn.
//    smap's texture convention is glTF's: (0, 0) is the image's top-left corner; lookups
//    repeat the image and interpolate bilinearly.
//  - Information transfer (8.1): a field defined on M2 (a 3D image on a regular grid, or the
//    signed distance to M2's boundary, the "colour-coded distance field transfer" of figure 42)
//    sampled at the images f(p) of points of M1.
//  - Deformation energy along a sequence (8.2, figure 54): one source solid, N boundary
//    conditions, one factorization; frames are solved together in batches (one multiplication
//    for the whole batch) and evaluated on one grid with one kernel evaluation per batch.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "volume/export.h"
#include "volume/measures.h"
#include "volume/mfs_domain.h"

#include <array>
#include <cstdint>
#include <vector>

namespace smap::volume {

// Per-vertex mean of the corner texture coordinates (vertex_count x 2). Throws
// SMAP_ERROR_INVALID_ARGUMENT if the mesh has none.
Eigen::MatrixXd vertex_texture_coordinates(const Mesh& mesh);

// Bilinear, repeating lookup of a decoded image (any channel count) as RGBA.
std::array<uint8_t, 4> sample_texture(const Image& image, double u, double v);

// PNG of the synthesized solid texture over a cross-section. `textured` is the source boundary
// (same vertices, in the same order, as the domain's) with texture coordinates and a
// base-colour texture.
std::vector<uint8_t> solid_texture_slice_png(const MfsDomain& domain, const Mesh& textured, const SlicePlane& plane);

// A scalar field on a regular grid: values[i + dims[0] * (j + dims[1] * k)] at
// origin + (i, j, k) * spacing; trilinear in between, NaN outside the grid's box.
struct ScalarGrid {
    Vec3 origin = Vec3::Zero();
    Vec3 spacing = Vec3::Ones();
    int dims[3] = {0, 0, 0};
    std::vector<double> values;

    double sample(const Vec3& p) const;
};

// grid sampled at map(points) (one value per point).
std::vector<double> transfer_grid(const HarmonicField& map, const PointMatrix& points, const ScalarGrid& grid,
                                  int threads = 0);
// Signed distance to the target solid's boundary at map(points) (negative inside M2).
std::vector<double> transfer_distance(const HarmonicField& map, const PointMatrix& points, const Solid& target,
                                      int threads = 0);

struct FrameEnergy {
    EnergyReport energy;
    FitError collocation;
};

// One entry per frame; each frame is vertex_count x 3 target positions.
std::vector<FrameEnergy> sequence_energies(const MfsDomain& domain, const std::vector<Eigen::MatrixXd>& frames,
                                           const GridOptions& options, const Progress& progress = {});

}  // namespace smap::volume
