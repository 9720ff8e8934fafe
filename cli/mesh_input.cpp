#include "mesh_input.h"

#include "core/error.h"
#include "io/io.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace smap::cli {

MeshOptions take_mesh_options(Args& args) {
    MeshOptions options;
    const bool repair = take_flag(args, "--repair");
    const std::string tolerance = take_option(args, "--weld-tolerance");
    if (!tolerance.empty()) {
        if (!repair) fail(SMAP_ERROR_INVALID_ARGUMENT, "--weld-tolerance needs --repair");
        char* end = nullptr;
        const double t = std::strtod(tolerance.c_str(), &end);
        if (end == tolerance.c_str() || *end != '\0' || !std::isfinite(t) || t < 0.0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "--weld-tolerance must be a finite number >= 0, got '" + tolerance + "'");
        options.weld_tolerance = t;
    }
    if (repair)
        options.repair = SMAP_REPAIR_REMOVE_UNREFERENCED | SMAP_REPAIR_WELD_DUPLICATES | SMAP_REPAIR_ORIENT |
                         SMAP_REPAIR_DROP_DEGENERATE | SMAP_REPAIR_DROP_DUPLICATE_FACES;
    return options;
}

void print_load_warnings(const std::string& path, const io::LoadReport& load) {
    for (const std::string& warning : load.warnings) std::fprintf(stderr, "smap: warning: %s: %s\n", path.c_str(), warning.c_str());
}

Mesh load_valid_mesh(const std::string& path, const MeshOptions& options, std::string* report) {
    try {
        io::LoadReport load;
        Mesh mesh = io::load_mesh(path, {}, &load);
        print_load_warnings(path, load);
        return prepare_mesh(mesh, options, report);
    } catch (const Error& e) {
        const std::string message = e.what();
        // Loader messages usually name the file already; validation messages name elements only.
        if (message.find(path) != std::string::npos) throw;
        throw Error(e.status(), path + ": " + message);
    }
}

}  // namespace smap::cli
