// Shared helpers for the doctest suite (native and under Node).
#pragma once

#include <string>

#ifndef SMAP_SOURCE_DIR
#define SMAP_SOURCE_DIR "."
#endif

namespace smap::test {

// Path of a file in the source tree, e.g. source_path("data/checker_sphere.glb").
inline std::string source_path(const std::string& relative) { return std::string(SMAP_SOURCE_DIR) + "/" + relative; }

// A scratch directory for files a test writes (created on first use; shared by all tests).
std::string scratch_dir();
inline std::string scratch_path(const std::string& name) { return scratch_dir() + "/" + name; }

}  // namespace smap::test
