// smap core: the error type every module throws and the C ABI turns into a status code.
//
// Modules report failure by throwing smap::Error with a status from include/smap.h and a
// message that names the offending element ("non-manifold edge (12, 40) shared by 3 faces").
// Nothing below the C ABI catches it; src/capi maps it to a status and the thread-local message.
#pragma once

#include "smap.h"

#include <stdexcept>
#include <string>

namespace smap {

class Error : public std::runtime_error {
public:
    Error(smap_status status, const std::string& message)
        : std::runtime_error(message), status_(status) {}
    smap_status status() const { return status_; }

private:
    smap_status status_;
};

[[noreturn]] inline void fail(smap_status status, const std::string& message) {
    throw Error(status, message);
}

}  // namespace smap
