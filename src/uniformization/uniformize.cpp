#include "uniformization/uniformize.h"

#include "core/error.h"
#include "topology/cut_to_disk.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace smap::uniformization {

Uniformization uniformize(const Mesh& surface, const UniformizeOptions& options, const Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    Uniformization result;
    // The metric's checks (closed, connected, genus >= 1) come first: they give the clearest
    // message for the inputs this pipeline refuses.
    closed_surface_genus(surface);
    result.loops = topology::system_of_loops(surface, options.loops, progress.sub(0.0, 0.2));
    // The loops live on a refined mesh (edge splits); its metric is the one the cut needs.
    result.metric = uniformization_metric(result.loops.mesh, options.metric, progress.sub(0.2, 0.8));
    if (!result.metric.converged && !options.accept_unconverged) {
        char text[160];
        std::snprintf(text, sizeof text, "uniformization metric did not converge: residual %.3g after %d iterations",
                      result.metric.residual, result.metric.iterations);
        fail(SMAP_ERROR_NOT_CONVERGED, text);
    }
    const topology::DiskCut cut = topology::cut_to_disk(result.loops, progress.sub(0.8, 0.9));
    result.domain = lay_out_fundamental_domain(cut, result.metric, progress.sub(0.9, 1.0));
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace smap::uniformization
