// smap command line: JSON reports (`--json` output of info and later commands).
//
// Reports are nlohmann::ordered_json so keys print in the order a command adds them, which
// keeps the output readable by people as well as by scripts. The helpers below turn the
// library's common values into JSON the same way in every command.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/geometry.h"

#include <nlohmann/json.hpp>

#include <smap.h>

#include <string>
#include <vector>

namespace smap::cli {

using Json = nlohmann::ordered_json;

// Writes `report` indented, followed by a newline. destination "-" or "" is stdout; anything
// else is a file path (SMAP_ERROR_IO if it cannot be written).
void write_json(const Json& report, const std::string& destination = "-");

// {"code": 25, "status": "non-manifold edge"}
Json status_json(smap_status status);
// {"code": ..., "status": ..., "message": ...}
Json problem_json(smap_status status, const std::string& message);
Json problems_json(const std::vector<Problem>& problems);

// Non-finite values become null, since JSON has no NaN or infinity.
Json number_json(double value);
Json vec3_json(const Vec3& v);
// {"min": [x, y, z], "max": [x, y, z], "diagonal": d}
Json bounding_box_json(const BoundingBox& box);

}  // namespace smap::cli
