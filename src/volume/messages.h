// smap volume: numbers in error messages, short and readable ("1.2e-13", not "0.000000").
#pragma once

#include <cstdio>
#include <string>

namespace smap::volume {

inline std::string message_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", value);
    return text;
}

}  // namespace smap::volume
