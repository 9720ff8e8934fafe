#include "json_report.h"

#include "core/error.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace smap::cli {

void write_json(const Json& report, const std::string& destination) {
    // Invalid UTF-8 in a message (a file name, a line quoted from a broken file) must not turn
    // a report into an exception, so such bytes are replaced.
    const std::string text = report.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
    if (destination.empty() || destination == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fflush(stdout);
        return;
    }
    std::ofstream out(destination, std::ios::binary);
    if (!out) fail(SMAP_ERROR_IO, "cannot open " + destination + " for writing");
    out.write(text.data(), std::streamsize(text.size()));
    out.close();
    if (!out) fail(SMAP_ERROR_IO, "cannot write " + destination);
}

Json status_json(smap_status status) {
    Json j;
    j["code"] = int(status);
    j["status"] = smap_status_string(status);
    return j;
}

Json problem_json(smap_status status, const std::string& message) {
    Json j = status_json(status);
    j["message"] = message;
    return j;
}

Json problems_json(const std::vector<Problem>& problems) {
    Json list = Json::array();
    for (const Problem& p : problems) list.push_back(problem_json(p.status, p.message));
    return list;
}

Json number_json(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json vec3_json(const Vec3& v) { return Json::array({number_json(v.x()), number_json(v.y()), number_json(v.z())}); }

Json bounding_box_json(const BoundingBox& box) {
    Json j;
    j["min"] = vec3_json(box.min);
    j["max"] = vec3_json(box.max);
    j["diagonal"] = number_json(box.diagonal());
    return j;
}

}  // namespace smap::cli
