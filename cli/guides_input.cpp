#include "guides_input.h"

#include "core/error.h"
#include "io/io.h"

namespace smap::cli {

namespace {

Json read_json_file(const std::string& path) {
    const std::vector<uint8_t> bytes = io::read_file(path);
    try {
        return Json::parse(bytes.begin(), bytes.end());
    } catch (const Json::exception& e) {
        fail(SMAP_ERROR_INVALID_ARGUMENT, path + ": not JSON: " + e.what());
    }
}

}  // namespace

std::vector<pants::DecompositionOptions::Guide> guides_of(const Json& all, const Mesh& mesh, const std::string& where) {
    const auto bad = [&](const std::string& why) { fail(SMAP_ERROR_INVALID_ARGUMENT, where + ": " + why); };
    if (!all.is_array()) bad("expected an array of guides");
    std::vector<pants::DecompositionOptions::Guide> guides;
    for (size_t g = 0; g < all.size(); ++g) {
        const Json& j = all[g];
        const std::string which = "guide " + std::to_string(g);
        if (!j.is_object() || !j.contains("cycle") || !j["cycle"].is_number_integer())
            bad(which + ": needs an integer \"cycle\"");
        pants::DecompositionOptions::Guide guide;
        guide.cycle = j["cycle"].get<int>();
        if (j.contains("vertices")) {
            for (const Json& v : j["vertices"]) {
                if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() >= mesh.vertex_count())
                    bad(which + ": vertex " + v.dump() + " is not one of the mesh's " +
                        std::to_string(mesh.vertex_count()));
                guide.points.push_back(mesh.positions[size_t(v.get<int>())]);
            }
        } else if (j.contains("points")) {
            for (const Json& p : j["points"]) {
                if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
                    bad(which + ": a point is not [x, y, z]");
                guide.points.push_back(Vec3(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()));
            }
        } else {
            bad(which + ": needs \"vertices\" or \"points\"");
        }
        if (j.contains("strength")) guide.strength = j["strength"].get<double>();
        if (j.contains("radius")) guide.radius = j["radius"].get<double>();
        guides.push_back(std::move(guide));
    }
    return guides;
}

std::vector<pants::DecompositionOptions::Guide> read_guides(const std::string& path, const Mesh& mesh) {
    return guides_of(read_json_file(path), mesh, path);
}

void read_map_guides(const std::string& path, const Mesh& source, const Mesh& target, surfacemap::MapOptions& options) {
    const Json all = read_json_file(path);
    if (!all.is_object() || (!all.contains("source") && !all.contains("target")))
        fail(SMAP_ERROR_INVALID_ARGUMENT, path + ": expected {\"source\": [guides], \"target\": [guides]}");
    if (all.contains("source")) options.pants_source_guides = guides_of(all["source"], source, path + ": source");
    if (all.contains("target")) options.pants_target_guides = guides_of(all["target"], target, path + ": target");
}

}  // namespace smap::cli
