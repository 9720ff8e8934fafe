// smap command line: the convergence curve of an iterative map construction as a PNG
// (`smap map|transfer|morph --plot FILE.png`).
//
// The data is the "history" array of the library's report (surfacemap/map_json.h): entry 0 the
// initial map, then one entry per iteration with "energy", "mean_dilatation" and
// "max_dilatation". Two panels share the iteration axis: the harmonic energy above, mean and
// max D' below, each with ticks, numbers and axis labels in a small built-in bitmap font (the
// CLI has no font library).
#pragma once

#include "json_report.h"

#include <cstdint>
#include <vector>

namespace smap::cli {

inline constexpr int kPlotWidth = 800;
inline constexpr int kPlotHeight = 600;

// RGB pixels, kPlotWidth x kPlotHeight, row by row from the top. history needs at least one
// entry (SMAP_ERROR_INVALID_ARGUMENT otherwise); non-finite values are left out of the curves.
std::vector<uint8_t> plot_convergence(const Json& history);

}  // namespace smap::cli
