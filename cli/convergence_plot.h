// smap command line: the PNG plots of the CLI, drawn with one small rasterizer (lines, filled
// boxes, a built-in 5 x 7 bitmap font; the CLI has no font library):
//  - the convergence curve of an iterative map construction (`smap map|transfer|morph --plot`);
//  - curve signatures, psi over one period (`smap signature --plot`);
//  - a distance matrix as a heat map with the shapes' names (`smap compare-all --plot`; names are
//    drawn in lower case, at most 16 characters).
//
// The data is the "history" array of the library's report (surfacemap/map_json.h): entry 0 the
// initial map, then one entry per iteration with "energy", "mean_dilatation" and
// "max_dilatation". Two panels share the iteration axis: the harmonic energy above, mean and
// max D' below, each with ticks, numbers and axis labels in a small built-in bitmap font (the
// CLI has no font library).
#pragma once

#include "json_report.h"

#include <cstdint>
#include <string>
#include <array>
#include <vector>

namespace smap::cli {

inline constexpr int kPlotWidth = 800;
inline constexpr int kPlotHeight = 600;

// RGB pixels, kPlotWidth x kPlotHeight, row by row from the top. history needs at least one
// entry (SMAP_ERROR_INVALID_ARGUMENT otherwise); non-finite values are left out of the curves.
std::vector<uint8_t> plot_convergence(const Json& history);

// RGB pixels, kPlotWidth x kPlotHeight: each signature's samples over [0, 2 pi).
std::vector<uint8_t> plot_signatures(const std::vector<std::vector<double>>& signatures);

// The project's colour map at t in [0, 1] (clamped): blue - cyan - green - yellow - red.
std::array<uint8_t, 3> heat_colour(double t);

struct HeatMap {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;  // RGB, row by row from the top
};
// matrix is n x n, row-major, for n names; non-finite entries are drawn grey.
HeatMap plot_heat_map(const std::vector<std::string>& names, const std::vector<double>& matrix);

}  // namespace smap::cli
